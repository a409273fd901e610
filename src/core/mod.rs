//! The algorithm core: pure Rust, no FMI, no I/O, no allocation in a step. Everything is generic
//! over the number of joints `N`; the paper's 2-DOF arm is one [`Manipulator`] implementation.

pub mod arm2;
pub mod arm_state;
pub mod chain;
pub mod closed_loop;
pub mod control;
pub mod eso;
pub mod exponential;
pub mod feasibility;
pub mod friction;
pub mod integrator;
pub mod manipulator;
pub mod monitor;
pub mod num;
pub mod phi;
pub mod plant;
pub mod sampled;
pub mod sensor;
pub mod spd;
pub mod stability;
pub mod stick_slip;
pub mod trajectory;
pub mod tuning;
pub mod uncertainty;
pub mod work;

pub use manipulator::{Manipulator, Matrix, Vector};
