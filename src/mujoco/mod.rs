//! MuJoCo under the FMUs, without depending on it: libmujoco is loaded at run time from a path
//! (an FMU's resources/, or the mujoco-core wheel's folder when packaging), through a small C
//! shim (shim.c) that build.rs compiles against the wheel's headers, where they are. A build
//! without them has no MuJoCo support and says how to get it ([`HOW_TO_GET`]); the FMU library
//! loads either way.
//!
//! - [`Library`]: one loaded libmujoco, its version checked against the headers'.
//! - [`Model`]: an MJCF or URDF through MuJoCo's compiler, or a compiled model (MJB).
//! - [`Engine`]: mj_step under a torque held on the chain's dofs, state save and restore, and
//!   MuJoCo's errors and warnings as refused steps.
//! - [`load_chain`], [`derive`]: the serial chain of our `urdf::Robot` read off a compiled model,
//!   between a base body and a tip body, with the joints off the chain welded by a recompile.

mod chain;
mod engine;
mod ffi;
mod library;
mod model;

pub use chain::{derive, load_chain, LoadedChain, MjChain};
pub use engine::{ChainDof, Engine, EngineState};
pub use library::{Library, HOW_TO_GET, LIBRARY_VARIABLE};
pub use model::{disable, CompileOptions, Integrator, Model};

use std::fmt;

#[derive(Debug, Clone, PartialEq)]
pub enum MujocoError {
    /// This build was made without MuJoCo's headers.
    NotBuilt,
    /// libmujoco could not be loaded, or is another version than the build's.
    Library(String),
    /// MuJoCo refused the model, or the model is not a chain we take (the file and why).
    Model { file: String, why: String },
    /// MuJoCo raised an error (mju_error) during a call; the engine went back to where it was.
    Error(String),
    /// MuJoCo warned (instability, mjWARN_BADQACC, …) or the state became non-finite: the step
    /// was refused and the engine went back to where it was.
    Warning(String),
    /// A bad argument: a length, a value, a state of another model.
    Invalid(String),
}

impl fmt::Display for MujocoError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MujocoError::NotBuilt => write!(f, "this build of ftc-fmu has no MuJoCo support. {HOW_TO_GET}"),
            MujocoError::Library(why) => write!(f, "MuJoCo: {why}"),
            MujocoError::Model { file, why } => write!(f, "{file}: {why}"),
            MujocoError::Error(why) => write!(f, "MuJoCo error: {why}"),
            MujocoError::Warning(why) => write!(f, "MuJoCo: {why}"),
            MujocoError::Invalid(why) => write!(f, "{why}"),
        }
    }
}

impl std::error::Error for MujocoError {}
