//! The FMI-version-neutral layer, shaped like FMI 3.0: what an FMU instance is, whatever FMI
//! version calls it. The shells in [`crate::fmi2`] and [`crate::fmi3`] only translate their C
//! ABIs onto it.
//!
//! - [`model`]: the contract a model implements (configure, step, save), and what a step says;
//!   [`store`]: an instance's values and the views a model reads and writes them through.
//! - [`description`]: a model's interface (variables, their scalars, and how each edition
//!   numbers them), the one neutral form every file is written from; [`declaration`] declares
//!   one per model, [`compose`] composes one from parts (and lays out their values), [`xml`]
//!   writes the FMI 2.0, FMI 3.0, SSP and HTML files of it. [`guid`]: the GUID as a hash of what
//!   defines the model; [`units`]: the units' base units.
//! - [`edition`]: the FMI versions and the editions of a model (FMI 2.0, FMI 3.0 with arrays or
//!   scalars).
//! - [`shell`]: what both shells do around every call (the state machine, logging, panic
//!   containment) and the FMU states a host holds.
//! - [`instance`]: get and set by value references and nValues, checks and transactional sets,
//!   the step and time policy, snapshots; [`simulation`]: what an instance simulates and an FMU
//!   state saves.
//! - [`lifecycle`]: the states of an instance; [`status`]: the status of a call.
//! - [`serialize`], [`codec`]: the FMU state as versioned, checked bytes.
//! - [`logger`]: the host's logger by category; [`panics`]: nothing unwinds into the host;
//!   [`c_arrays`]: a host's C arrays, checked before they become slices.

pub mod c_arrays;
pub mod codec;
pub mod compose;
pub mod declaration;
pub mod description;
pub mod edition;
pub mod guid;
pub mod instance;
pub mod lifecycle;
pub mod logger;
pub mod model;
pub mod panics;
pub mod serialize;
pub mod shell;
pub mod simulation;
pub mod status;
pub mod store;
pub mod units;
pub mod xml;
