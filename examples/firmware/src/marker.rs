//! Instruction-count markers: empty functions with fixed symbol names that
//! bracket the code to be counted, so that a QEMU execution trace
//! (`count-instructions.sh`) can count what runs between them.
//!
//! Each marker is a `nop; bx lr` that is never inlined; the calibration pair
//! ([`calibrate`]) measures what the markers themselves add.

use core::arch::asm;

macro_rules! marker {
    ($($(#[$doc:meta])* $name:ident;)*) => {$(
        $(#[$doc])*
        #[unsafe(no_mangle)]
        #[inline(never)]
        pub extern "C" fn $name() {
            // SAFETY: a `nop` touches neither memory, registers nor flags. It gives
            // the call a side effect, so it is not removed; the comment with the
            // marker's name makes each body distinct, so they are not merged.
            unsafe {
                asm!(
                    concat!("nop @ ", stringify!($name)),
                    options(nomem, nostack, preserves_flags)
                )
            }
        }
    )*};
}

marker! {
    /// A new scheme's run starts (LCS, MSC, NSB in that order).
    nsb_mark_scheme;
    /// Just before `Simulation::step`.
    nsb_mark_sim_begin;
    /// Just after `Simulation::step`.
    nsb_mark_sim_end;
    /// Just before `Controller::step`.
    nsb_mark_control_begin;
    /// Just after `Controller::step`.
    nsb_mark_control_end;
}

/// An empty begin/end pair of each kind: the markers' own cost, which the
/// counting script subtracts.
pub fn calibrate() {
    nsb_mark_sim_begin();
    nsb_mark_sim_end();
    nsb_mark_control_begin();
    nsb_mark_control_end();
}
