//! Stack high-water mark of one call, by painting: fill the free stack below
//! the current stack pointer with a pattern, make the call, and find the
//! lowest word that no longer holds the pattern.

use core::arch::asm;

/// How far below the stack pointer the stack is painted, bytes. A call that
/// reaches the bottom of this window is reported as a failure, not a figure.
const WINDOW: usize = 4096;
const PAINT: u32 = 0xdead_beef;

/// Runs `f` and returns its result with the most stack it used, in bytes
/// below the stack pointer at the call (frames of `f` and all it calls).
#[inline(always)]
pub fn measure<R>(f: impl FnOnce() -> R) -> (R, usize) {
    let sp: usize;
    // SAFETY: reads the stack pointer into a register; no memory is touched.
    unsafe { asm!("mov {}, sp", out(reg) sp, options(nomem, nostack, preserves_flags)) };
    let bottom = sp - WINDOW;
    // SAFETY: the words in [sp − WINDOW, sp) are free stack (below the live
    // frames; no interrupts are enabled, so nothing else uses it), inside the
    // 4 MiB RAM region, and word-aligned because the AAPCS keeps sp 8-aligned.
    // The loop is inline and makes no calls, so it does not move sp itself.
    unsafe {
        let mut a = bottom;
        while a < sp {
            core::ptr::write_volatile(a as *mut u32, PAINT);
            a += 4;
        }
    }
    let result = f();
    let mut lowest = sp;
    // SAFETY: the same words as above, read back after the call.
    unsafe {
        let mut a = bottom;
        while a < sp {
            if core::ptr::read_volatile(a as *const u32) != PAINT {
                lowest = a;
                break;
            }
            a += 4;
        }
    }
    assert!(
        lowest > bottom,
        "the call used the whole {WINDOW}-byte window"
    );
    (result, sp - lowest)
}
