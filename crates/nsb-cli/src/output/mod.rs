//! What `nsb run` writes: the per-step CSV, the results table (text, CSV,
//! JSON), all through atomic writes.

mod atomic;
pub mod csv;
pub mod table;

pub use atomic::write_atomic;
