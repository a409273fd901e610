//! The FMI 2.0 co-simulation C ABI, written once for both models.

mod exports;
pub mod instance;
pub mod logger;
mod panics;
mod serialize;
pub mod state;

pub use exports::*;
pub use state::{Function, State};
