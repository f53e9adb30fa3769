//! Software prefetch: the robot a step reaches a few robots from now is
//! asked for early.
//!
//! A step walks the robots in order, but a robot is about 1.2 KB of which a
//! step reads the first few hundred bytes (its body, goal and command, then
//! its levels in use), so the hardware's stream prefetcher, which follows
//! runs of lines, loses the run at every robot. Once the robots no longer
//! fit the caches each step then waits on memory at its robot's first line.
//! Asking for the head of the robot [`AHEAD`] places on (by its address: no
//! load, nothing waits) hides that wait behind the steps in between.
//! Measured (`circle` runs, one thread, five rounds interleaved; the table
//! is in the crate README, "Beyond the caches"): with huge pages, 5.4 → 9.1
//! M robot-steps a second at 64 000 robots; without them 4.7 → 7.8 M; 7.5
//! → 10.1 M at 4 000 robots. Asking for more lines (16) was slower: they
//! crowd out lines in use.

/// How many robots ahead of the one stepping the prefetch asks for.
pub(crate) const AHEAD: usize = 8;

/// The lines asked for: a robot's head (about 240 bytes) and its first
/// levels; the stream prefetcher follows on from there.
const LINES: usize = 6;

/// A cache line on x86-64.
const LINE: usize = 64;

/// Asks the caches for the [`LINES`] lines from `at`. A hint: it never
/// faults, whatever the address (null, freed or unmapped), never changes
/// memory and never orders anything, so it needs no valid pointer. A no-op
/// off x86-64.
#[inline(always)]
pub(crate) fn ask(at: *const u8) {
    #[cfg(target_arch = "x86_64")]
    for l in 0..LINES {
        prefetch_line(at.wrapping_add(l * LINE));
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = at;
}

#[cfg(target_arch = "x86_64")]
#[inline(always)]
#[allow(unsafe_code)]
fn prefetch_line(at: *const u8) {
    use std::arch::x86_64::{_MM_HINT_T0, _mm_prefetch};
    // SAFETY: `prefetch` (SSE, part of x86-64's baseline) reads no memory
    // the program can observe and raises no fault on any address; the
    // intrinsic is `unsafe` only because it takes a raw pointer.
    unsafe { _mm_prefetch::<_MM_HINT_T0>(at.cast()) }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Any address, valid or not, is only a hint (a load would fault here).
    #[test]
    fn asking_for_any_address_is_harmless() {
        let v = vec![1u8; 1000];
        ask(v.as_ptr());
        ask(v.as_ptr().wrapping_add(1 << 40));
        ask(std::ptr::null());
        ask(usize::MAX as *const u8);
        assert!(v.iter().all(|&x| x == 1));
    }
}
