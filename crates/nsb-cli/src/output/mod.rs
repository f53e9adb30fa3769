//! What `nsb run` writes: the per-step CSV, the results table (text, CSV,
//! JSON), for one robot, a team ([`team`]) or a swarm ([`swarm`]), all
//! written together or not at all ([`write_all`]).

mod atomic;
pub mod csv;
pub mod swarm;
pub mod table;
pub mod team;

pub use atomic::{WriteError, write_all};
