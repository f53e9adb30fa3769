//! Reproducible draws for the crate's tests: a 64-bit LCG (Knuth's MMIX
//! constants), the same sequence every run, without a dependency for it.

/// The generator's successive 64-bit states from `seed`.
pub(crate) fn lcg(mut seed: u64) -> impl FnMut() -> u64 {
    move || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        seed
    }
}

/// Uniform draws in [0, 1): the top 53 bits of each state.
pub(crate) fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut next = lcg(seed);
    move || (next() >> 11) as f64 / (1u64 << 53) as f64
}
