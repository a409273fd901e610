//! Desired trajectories: position, velocity and acceleration at a time.

use super::manipulator::Vector;
use std::f64::consts::PI;

/// What a control law tracks at one instant: xd, ẋd, ẍd.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference<const N: usize> {
    pub position: Vector<N>,
    pub velocity: Vector<N>,
    pub acceleration: Vector<N>,
}

pub trait Trajectory<const N: usize> {
    fn at(&self, t: f64) -> Reference<N>;
}

/// The paper's desired trajectory, xd = [1.15 cos(πt/6) − 1; 1.1 sin(πt/7 + π/2) − 1], with its
/// analytic derivatives; t is the time since the start of the simulation.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PaperTrajectory;

impl Trajectory<2> for PaperTrajectory {
    fn at(&self, t: f64) -> Reference<2> {
        let (w1, w2) = (PI / 6.0, PI / 7.0);
        let (s1, c1) = (w1 * t).sin_cos();
        let (s2, c2) = (w2 * t + PI / 2.0).sin_cos();
        Reference {
            position: Vector::<2>::new(1.15 * c1 - 1.0, 1.1 * s2 - 1.0),
            velocity: Vector::<2>::new(-1.15 * w1 * s1, 1.1 * w2 * c2),
            acceleration: Vector::<2>::new(-1.15 * w1 * w1 * c1, -1.1 * w2 * w2 * s2),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_match_finite_differences() {
        let d = 1e-5;
        for k in 0..30 {
            let t = k as f64 * 1.03;
            let (a, b, r) = (PaperTrajectory.at(t - d), PaperTrajectory.at(t + d), PaperTrajectory.at(t));
            assert!(((b.position - a.position) / (2.0 * d) - r.velocity).abs().max() < 1e-8);
            assert!(((b.velocity - a.velocity) / (2.0 * d) - r.acceleration).abs().max() < 1e-8);
        }
        assert!((PaperTrajectory.at(0.0).position - Vector::<2>::new(0.15, 0.1)).abs().max() < 1e-15);
    }
}
