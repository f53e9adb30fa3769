#![cfg_attr(not(test), no_std)]
#![deny(missing_docs)]
#![doc = include_str!("../README.md")]

pub mod activation;
pub mod controller;
pub mod coordination;
pub mod defaults;
pub mod error;
pub mod limits;
pub mod linalg;
mod names;
pub mod paper;
pub mod prelude;
pub mod real;
pub mod robot;
pub mod scan;
pub mod sim;
pub mod task;

pub use nalgebra;

pub use controller::{Controller, Slot};
pub use coordination::{Scheme, Tuning};
pub use error::{Error, Param};
pub use real::Real;
