//! ftc-fmu: the observer-based fault-tolerant controller of Tran, Nguyen, Le and Kang,
//! "Observer-Based Fault-Tolerant Control for Uncertain Robot Manipulators without Velocity
//! Measurements", Actuators 2024, 13, 207, and the paper's 2-DOF arm, as FMI 2.0 and FMI 3.0
//! co-simulation FMUs.
//!
//! - [`core`]: the pure algorithm, generic over the joint count (arm models, friction, faults,
//!   observer, control laws, trajectories, the plant's integrators, the monitor); no FMI.
//! - [`models`]: one small file per FMU, mapping its declared variables onto the core, and the
//!   one table of the models (models::registry).
//! - [`fmu`]: the FMI-version-neutral framework: the interface model every file is written from,
//!   the state machine around every call, checks, transactional sets, steps, FMU states.
//! - [`fmi2`], [`fmi3`]: the C ABIs, thin shells written once for all FMUs: the exported
//!   functions, argument checks, each version's calling-sequence table and logger callback.
//! - [`urdf`]: a URDF read into a checked serial chain; [`resources`]: the files a user or an
//!   FMU's resources/ hands over, read without trusting them.

pub mod core;
pub mod fmi2;
pub mod fmi3;
pub mod fmu;
pub mod models;
pub mod mujoco;
pub mod resources;
pub mod urdf;
