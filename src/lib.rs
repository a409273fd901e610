//! ftc-fmu: the observer-based fault-tolerant controller of Tran, Nguyen, Le and Kang,
//! "Observer-Based Fault-Tolerant Control for Uncertain Robot Manipulators without Velocity
//! Measurements", Actuators 2024, 13, 207, and the paper's 2-DOF arm, as FMI 2.0 co-simulation FMUs.
//!
//! - [`core`]: the pure algorithm (arm model, faults, observer, control laws, trajectory); no FMI.
//! - [`models`]: one small file per FMU, mapping its generated variable table onto the core.
//! - [`fmi2`]: the C ABI, written once for both FMUs: state machine, argument checks, logging.

pub mod core;
pub mod fmu;
pub mod fmi2;
pub mod models;
pub mod urdf;
