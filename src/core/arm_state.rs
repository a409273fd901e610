//! What every integrator of the plant shares: the state of the arm's motion and why a step of it
//! is refused. A leaf: plant.rs (which steps) and integrator.rs, exponential.rs (which it steps
//! with) build on it, and none of them on each other's callers.

use super::manipulator::Vector;

/// Positions and velocities of the joints.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmState<const N: usize> {
    pub q: Vector<N>,
    pub qdot: Vector<N>,
}

impl<const N: usize> ArmState<N> {
    pub fn is_finite(&self) -> bool {
        self.q.iter().chain(self.qdot.iter()).all(|x| x.is_finite())
    }

    /// The state moved by h along the derivative d (an explicit Euler stage).
    pub fn plus(&self, h: f64, d: &ArmState<N>) -> ArmState<N> {
        ArmState { q: self.q + d.q * h, qdot: self.qdot + d.qdot * h }
    }
}

/// Why a plant step was refused; the state it started from is untouched.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PlantError {
    /// M(q) lost positive definiteness at this time (non-physical parameters or a runaway state).
    SingularInertia { t: f64 },
    /// The state became NaN or infinite at this time.
    NonFinite { t: f64 },
    /// The step's budget of work (core::work) ran out after it had got to `reached`; a step to
    /// `fits` took at most half of it.
    OutOfWork { reached: f64, fits: f64 },
}
