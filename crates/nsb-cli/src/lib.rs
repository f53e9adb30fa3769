#![doc = include_str!("../README.md")]
#![deny(missing_docs)]

#[cfg(feature = "cli")]
pub mod cli;
#[cfg(feature = "cli")]
mod console;
pub mod output;
#[cfg(feature = "plot")]
pub mod plot;
pub mod sweep;
