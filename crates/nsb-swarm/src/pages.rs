//! Huge pages for the robots' array.
//!
//! A robot is about 1.2 KB and a step walks the robots in order, so with the
//! usual 4 KiB pages every third robot is on a page the TLB has not seen:
//! 64 000 robots span 19 000 pages, far more than a core's TLB holds, and
//! each miss is a page walk (a nested one in a virtual machine). Backed by
//! 2 MiB pages the same array is about 40 pages. Measured (`circle` runs,
//! one thread, interleaved; the table is in the crate README, "Beyond the
//! caches"): 4.7 → 5.4 M robot-steps a second at 64 000 robots without the
//! prefetch, 7.8 → 9.1 M with it; no change at 4 000 robots, whose 5 MB the
//! TLB covers.
//!
//! Linux only (`madvise(MADV_HUGEPAGE)`, honoured when transparent huge
//! pages are `madvise` or `always`, the distributions' defaults); a no-op
//! elsewhere and whenever the kernel declines. Results never depend on it.

/// A buffer of fixed length on huge pages where the kernel allows: the
/// robots' array. It never grows (a reallocation would lose the advice),
/// and a clone is advised too (a derived `Clone` of a `Vec` would not be).
#[derive(Debug)]
pub(crate) struct Huge<T>(Vec<T>);

impl<T> Huge<T> {
    /// `n` elements `make(0), make(1), …`, or the first error.
    pub(crate) fn try_from_fn<E>(
        n: usize,
        mut make: impl FnMut(usize) -> Result<T, E>,
    ) -> Result<Self, E> {
        let mut v = Vec::with_capacity(n);
        advise_huge(&v);
        for i in 0..n {
            v.push(make(i)?);
        }
        Ok(Self(v))
    }

    /// The elements held room for.
    pub(crate) fn capacity(&self) -> usize {
        self.0.capacity()
    }
}

impl<T: Clone> Clone for Huge<T> {
    fn clone(&self) -> Self {
        let mut v = Vec::with_capacity(self.0.len());
        advise_huge(&v);
        v.extend_from_slice(&self.0);
        Self(v)
    }
}

impl<T> std::ops::Deref for Huge<T> {
    type Target = [T];
    fn deref(&self) -> &[T] {
        &self.0
    }
}

impl<T> std::ops::DerefMut for Huge<T> {
    fn deref_mut(&mut self) -> &mut [T] {
        &mut self.0
    }
}

impl<'a, T> IntoIterator for &'a Huge<T> {
    type Item = &'a T;
    type IntoIter = std::slice::Iter<'a, T>;
    fn into_iter(self) -> Self::IntoIter {
        self.0.iter()
    }
}

impl<'a, T> IntoIterator for &'a mut Huge<T> {
    type Item = &'a mut T;
    type IntoIter = std::slice::IterMut<'a, T>;
    fn into_iter(self) -> Self::IntoIter {
        self.0.iter_mut()
    }
}

/// A huge page: 2 MiB on x86-64 and on arm64 with 4 KiB base pages.
const HUGE: usize = 2 << 20;

/// Below this a buffer spans too few huge pages to matter.
const AT_LEAST: usize = 4 << 20;

/// Asks the kernel to back the whole huge pages inside `v`'s buffer (its
/// capacity, used or not) with huge pages. Call it before the buffer is
/// filled: pages already touched are only merged later, in the background.
fn advise_huge<T>(v: &Vec<T>) {
    let bytes = v.capacity() * size_of::<T>();
    if let Some((addr, len)) = whole_pages(v.as_ptr() as usize, bytes) {
        madvise_huge(addr, len);
    }
}

/// The whole huge pages within `[start, start + bytes)`, as an address and
/// a length, if the range is long enough to be worth advising.
fn whole_pages(start: usize, bytes: usize) -> Option<(usize, usize)> {
    if bytes < AT_LEAST {
        return None;
    }
    let first = start.checked_next_multiple_of(HUGE)?;
    let end = start.checked_add(bytes)? / HUGE * HUGE;
    (end > first).then(|| (first, end - first))
}

/// `madvise(addr, len, MADV_HUGEPAGE)`; the advice is all that can fail,
/// and a declined advice changes nothing, so its result is not read.
#[cfg(target_os = "linux")]
#[allow(unsafe_code)]
fn madvise_huge(addr: usize, len: usize) {
    // SAFETY: `[addr, addr + len)` lies within one live heap allocation (the
    // caller's buffer, rounded inwards to huge-page boundaries).
    // MADV_HUGEPAGE changes neither the contents nor the protection or the
    // lifetime of the mapping: the kernel may back it with larger pages,
    // holding the same bytes, or decline; no Rust reference is invalidated.
    unsafe {
        libc::madvise(addr as *mut libc::c_void, len, libc::MADV_HUGEPAGE);
    }
}

#[cfg(not(target_os = "linux"))]
fn madvise_huge(_addr: usize, _len: usize) {}

#[cfg(test)]
mod tests {
    use super::*;

    const M: usize = 1 << 20;

    #[test]
    fn only_whole_huge_pages_inside_the_buffer_are_advised() {
        assert_eq!(whole_pages(4096, 3 * M), None, "too short to be worth it");
        assert_eq!(whole_pages(2 * M, 4 * M), Some((2 * M, 4 * M)));
        assert_eq!(whole_pages(2 * M + 16, 4 * M), Some((4 * M, 2 * M)));
        assert_eq!(whole_pages(M, 4 * M), Some((2 * M, 2 * M)));
        assert_eq!(whole_pages(M + 1, 4 * M), Some((2 * M, 2 * M)));
        assert_eq!(whole_pages(usize::MAX - M, 8 * M), None, "no overflow");
    }

    /// The kernel records the advice on the buffer's pages (`hg` among the
    /// mapping's flags in `/proc/self/smaps`, whether or not it finds huge
    /// pages to back them), and the buffer reads what was written.
    #[cfg(target_os = "linux")]
    #[test]
    fn the_kernel_records_the_advice() {
        if !std::path::Path::new("/sys/kernel/mm/transparent_hugepage/enabled").exists() {
            eprintln!("no transparent huge pages in this kernel: nothing to check");
            return;
        }
        let n = 16 * M / 8;
        let mut v: Vec<u64> = Vec::with_capacity(n);
        advise_huge(&v);
        v.extend(0..n as u64);
        assert!(v.iter().enumerate().all(|(i, &x)| x == i as u64));
        let (addr, _) = whole_pages(v.as_ptr() as usize, n * 8).expect("16 MiB spans huge pages");
        let smaps = std::fs::read_to_string("/proc/self/smaps").expect("/proc/self/smaps");
        let flags = mapping_flags(&smaps, addr).expect("the buffer's mapping");
        assert!(
            flags.split_whitespace().any(|f| f == "hg"),
            "flags: {flags}"
        );
    }

    /// The `VmFlags` line of the mapping of `smaps` that holds `addr`.
    #[cfg(target_os = "linux")]
    fn mapping_flags(smaps: &str, addr: usize) -> Option<&str> {
        let mut inside = false;
        for line in smaps.lines() {
            let range = line
                .split_whitespace()
                .next()
                .and_then(|r| r.split_once('-'));
            if let Some((lo, hi)) = range
                && let (Ok(lo), Ok(hi)) =
                    (usize::from_str_radix(lo, 16), usize::from_str_radix(hi, 16))
            {
                inside = (lo..hi).contains(&addr);
            } else if inside && let Some(flags) = line.strip_prefix("VmFlags:") {
                return Some(flags);
            }
        }
        None
    }
}
