//! The FMI-version-neutral framework: what an FMU instance is, whatever FMI version calls it.
//! The shells in [`crate::fmi2`] (and FMI 3.0 beside it) only translate the C ABI onto it.
//!
//! - [`model`]: the contract a model implements (configure, step, save), and what a step says.
//! - [`description`]: typed variables and the value store that holds them.
//! - [`instance`]: checks and transactional sets, the step and time policy, snapshots.
//! - [`lifecycle`]: the states of an instance; [`status`]: the status of a call.
//! - [`serialize`], [`codec`]: the FMU state as versioned, checked bytes.
//! - [`logger`]: the host's logger by category; [`panics`]: nothing unwinds into the host.

pub mod c_arrays;
pub mod codec;
pub mod description;
pub mod instance;
pub mod lifecycle;
pub mod logger;
pub mod model;
pub mod panics;
pub mod serialize;
pub mod status;
