//! The FMI 3.0 co-simulation C ABI: a thin shell over [`crate::fmu`], written once for all
//! models, beside the FMI 2.0 one in [`crate::fmi2`]. Both live in the same library: a host
//! loads it from an FMI 3.0 FMU (binaries/x86_64-linux, binaries/x86_64-windows) and calls
//! fmi3InstantiateCoSimulation with the same GUID as FMI 2.0's fmi2Instantiate.
//!
//! - [`state`]: the calling-sequence table of FMI 3.0 co-simulation.
//! - [`logger`]: the host's logMessage callback.

mod exports;
pub mod logger;
pub mod state;

pub use exports::*;
pub use state::{Function, State};
