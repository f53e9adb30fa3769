//! The semihosting command line: QEMU's `-kernel` path and `-append` words.

use cortex_m_semihosting::{nr, syscall1};

/// Whether the command line the host gives (SYS_GET_CMDLINE) has the word
/// `word`; `false` when there is none or it does not fit 256 bytes.
pub fn has_word(word: &str) -> bool {
    let mut buf = [0u8; 256];
    // The call's parameter block: the buffer and its size; the host writes the
    // command line into the buffer and its length over the size.
    let mut block = [buf.as_mut_ptr() as usize, buf.len()];
    // SAFETY: the host writes at most `buf.len()` bytes to `buf` and one word
    // to `block[1]`, both live and writable for the whole call.
    let status = unsafe { syscall1(nr::GET_CMDLINE, block.as_mut_ptr() as usize) };
    if status != 0 {
        return false;
    }
    let len = block[1].min(buf.len());
    buf[..len]
        .split(|&b| b == b' ' || b == 0)
        .any(|w| w == word.as_bytes())
}
