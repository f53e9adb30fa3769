//! Umbrella crate of the nsb workspace: re-exports [`nsb_core`], and owns the
//! workspace's top-level `tests/` and `benches/`.
#![no_std]

pub use nsb_core::*;
