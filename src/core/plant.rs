//! The simulated arm: q̈ = M(q)⁻¹ [τ − V(q, q̇) q̇ − G(q) − Fr(q̇) − τd(q, t)] + Φ(q, q̇, t)
//! (eqs. 1–3), integrated over substeps of a bounded size: by classical RK4 where Fr is smooth
//! (the paper's arm, and any arm without viscous or Coulomb friction), by the exponential step
//! with stick-slip of integrator.rs where it has either.

pub use super::arm_state::{ArmState, PlantError};
use super::integrator;
use super::manipulator::{Manipulator, Vector};
use super::uncertainty::Uncertainty;
use super::work::Work;

/// Evaluations of the dynamics (core::work) in an RK4 substep: its four stages.
pub const RK4_EVALUATIONS: u64 = 4;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plant<const N: usize, A, U> {
    pub arm: A,
    pub uncertainty: U,
    /// Largest substep; a communication step is split into equal substeps no larger than this.
    pub max_substep: f64,
}

impl<const N: usize, A: Manipulator<N>, U: Uncertainty<N>> Plant<N, A, U> {
    /// q̈ under the torque τ (eq. 1 with eqs. 2–3), with Fr in full and sign(0) = 0: the
    /// acceleration while every joint with Coulomb friction moves.
    pub fn acceleration(&self, t: f64, x: &ArmState<N>, tau: &Vector<N>) -> Option<Vector<N>> {
        let u = &self.uncertainty;
        let rhs = tau
            - self.arm.coriolis(&x.q, &x.qdot)
            - self.arm.gravity(&x.q)
            - u.friction(&x.qdot)
            - u.disturbance(&x.q, t);
        Some(self.arm.solve_inertia(&x.q, &rhs)? + u.fault(&x.q, &x.qdot, t))
    }

    /// The lumped unknown input ζ = D + Φ, D = −M⁻¹(q) [Fr + τd]: what the observer estimates.
    pub fn lumped_input(&self, t: f64, x: &ArmState<N>) -> Option<Vector<N>> {
        let u = &self.uncertainty;
        let d = -self.arm.solve_inertia(&x.q, &(u.friction(&x.qdot) + u.disturbance(&x.q, t)))?;
        Some(d + u.fault(&x.q, &x.qdot, t))
    }

    /// ζ = q̈ − M⁻¹(q)[τ − V q̇ − G] under τ, with the joints at rest settled: where static
    /// friction holds a joint, the friction it takes is part of ζ (`lumped_input` counts only
    /// the kinetic friction).
    pub fn lumped_input_under(&self, t: f64, x: &ArmState<N>, tau: &Vector<N>) -> Option<Vector<N>> {
        let rigid = self.arm.solve_inertia(&x.q, &(tau - self.arm.bias(&x.q, &x.qdot)))?;
        let actual = if self.friction_is_smooth() {
            self.acceleration(t, x, tau)?
        } else {
            integrator::acceleration(&self.arm, &self.uncertainty, t, x, tau).ok()?
        };
        Some(actual - rigid)
    }

    /// Whether Fr has no viscous and no Coulomb part: then RK4 integrates it as it always did.
    fn friction_is_smooth(&self) -> bool {
        let u = &self.uncertainty;
        u.viscous().iter().chain(u.coulomb().iter()).all(|&c| c == 0.0)
    }

    fn derivative(&self, t: f64, x: &ArmState<N>, tau: &Vector<N>) -> Result<ArmState<N>, PlantError> {
        let qddot = self.acceleration(t, x, tau).ok_or(PlantError::SingularInertia { t })?;
        Ok(ArmState { q: x.qdot, qdot: qddot })
    }

    fn rk4(&self, t: f64, h: f64, x: &ArmState<N>, tau: &Vector<N>) -> Result<ArmState<N>, PlantError> {
        let k1 = self.derivative(t, x, tau)?;
        let k2 = self.derivative(t + h / 2.0, &x.plus(h / 2.0, &k1), tau)?;
        let k3 = self.derivative(t + h / 2.0, &x.plus(h / 2.0, &k2), tau)?;
        let k4 = self.derivative(t + h, &x.plus(h, &k3), tau)?;
        Ok(ArmState {
            q: x.q + (k1.q + (k2.q + k3.q) * 2.0 + k4.q) * (h / 6.0),
            qdot: x.qdot + (k1.qdot + (k2.qdot + k3.qdot) * 2.0 + k4.qdot) * (h / 6.0),
        })
    }

    /// The state at t + h, with τ held over [t, t + h]. Fault onsets inside the interval become
    /// substep boundaries, so that no substep straddles the kink of κ.
    pub fn advance(&self, t: f64, h: f64, x: &ArmState<N>, tau: &Vector<N>) -> Result<ArmState<N>, PlantError> {
        self.advance_within(t, h, x, tau, &mut Work::unlimited(t))
    }

    /// `advance` with its evaluations charged to `work`: where they would pass its limit, the
    /// step stops with `PlantError::OutOfWork`, naming how far it got and the step that fits.
    pub fn advance_within(
        &self,
        t: f64,
        h: f64,
        x: &ArmState<N>,
        tau: &Vector<N>,
        work: &mut Work,
    ) -> Result<ArmState<N>, PlantError> {
        let smooth = self.friction_is_smooth();
        let end = t + h;
        let mut state = *x;
        let mut from = t;
        while from < end {
            let to =
                self.uncertainty.breakpoints().iter().copied().filter(|&b| b > from && b < end).fold(end, f64::min);
            // (t + h) − t exceeds h by a rounding about every other step at t of seconds; RK4
            // then takes two half substeps, which Table 2 was computed with and keeps. The
            // exponential step takes one where a rounding is all the excess.
            let pieces = (to - from) / self.max_substep;
            let substeps = if smooth { pieces } else { pieces * (1.0 - 4.0 * f64::EPSILON) }.ceil().max(1.0);
            let dt = (to - from) / substeps;
            let count = substeps as usize;
            for k in 0..count {
                let at = from + dt * k as f64;
                state = if smooth {
                    work.charge(RK4_EVALUATIONS)?;
                    self.rk4(at, dt, &state, tau)?
                } else {
                    integrator::substep(&self.arm, &self.uncertainty, at, dt, &state, tau, work)?
                };
                work.reach(if k + 1 == count { to } else { from + dt * (k + 1) as f64 });
            }
            if !state.is_finite() {
                return Err(PlantError::NonFinite { t: to });
            }
            from = to;
        }
        Ok(state)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::arm2::TwoLinkArm;
    use crate::core::uncertainty::{JointFault, JointUncertainty, PaperFault, PaperUncertainty};

    fn energy(arm: &TwoLinkArm, x: &ArmState<2>) -> f64 {
        let kinetic = 0.5 * x.qdot.dot(&(arm.inertia(&x.q) * x.qdot));
        let (c1, c12) = (x.q[0].sin(), (x.q[0] + x.q[1]).sin());
        // G = ∂P/∂q with P the potential energy of the two centres of mass.
        let potential = arm.g * (arm.m1 * arm.r1 * c1 + arm.m2 * (arm.l1 * c1 + arm.r2 * c12));
        kinetic + potential
    }

    #[test]
    fn frictionless_unforced_arm_conserves_energy() {
        let uncertainty =
            PaperUncertainty { friction: false, disturbance: false, ..PaperUncertainty::new(PaperFault::None) };
        let plant = Plant { arm: TwoLinkArm::PAPER, uncertainty, max_substep: 1e-4 };
        let mut x = ArmState { q: Vector::<2>::new(0.4, -0.7), qdot: Vector::<2>::new(1.5, -2.0) };
        let e0 = energy(&plant.arm, &x);
        for k in 0..10_000 {
            x = plant.advance(k as f64 * 1e-3, 1e-3, &x, &Vector::<2>::zeros()).unwrap();
        }
        let drift = (energy(&plant.arm, &x) - e0).abs() / e0.abs();
        assert!(drift < 1e-9, "relative energy drift {drift:e} over 10 s");
    }

    #[test]
    fn one_step_equals_many_short_steps() {
        let plant =
            Plant { arm: TwoLinkArm::PAPER, uncertainty: PaperUncertainty::new(PaperFault::ABRUPT), max_substep: 1e-4 };
        let x0 = ArmState { q: Vector::<2>::new(0.1, 0.2), qdot: Vector::<2>::new(0.0, 0.5) };
        let tau = Vector::<2>::new(30.0, 5.0);
        // Crosses the fault onset at 10 s.
        let once = plant.advance(9.995, 0.01, &x0, &tau).unwrap();
        let mut many = x0;
        for k in 0..10 {
            many = plant.advance(9.995 + k as f64 * 1e-3, 1e-3, &many, &tau).unwrap();
        }
        assert!((once.q - many.q).abs().max() < 1e-12, "{:?} vs {:?}", once.q, many.q);
    }

    #[test]
    fn lumped_input_is_the_acceleration_the_rigid_model_misses() {
        let plant = Plant {
            arm: TwoLinkArm::PAPER,
            uncertainty: PaperUncertainty::new(PaperFault::INCIPIENT),
            max_substep: 1e-4,
        };
        let x = ArmState { q: Vector::<2>::new(0.3, -0.4), qdot: Vector::<2>::new(0.7, 0.1) };
        let (t, tau) = (25.0, Vector::<2>::new(12.0, -3.0));
        let arm = &plant.arm;
        let rigid = arm.solve_inertia(&x.q, &(tau - arm.coriolis(&x.q, &x.qdot) - arm.gravity(&x.q))).unwrap();
        let zeta = plant.lumped_input(t, &x).unwrap();
        assert!((plant.acceleration(t, &x, &tau).unwrap() - rigid - zeta).abs().max() < 1e-12);
    }

    /// Held by static friction, the arm does not accelerate: ζ is then all that the rigid model
    /// would have it do, reversed. Moving, ζ is the kinetic friction's, as `lumped_input` says.
    #[test]
    fn at_rest_the_lumped_input_counts_the_friction_that_holds() {
        let uncertainty = JointUncertainty {
            viscous: Vector::<2>::new(0.5, 0.2),
            coulomb: Vector::<2>::new(60.0, 8.0),
            fault: JointFault::None,
        };
        let plant = Plant { arm: TwoLinkArm::PAPER, uncertainty, max_substep: 1e-3 };
        let arm = &plant.arm;
        let tau = Vector::<2>::new(10.0, 3.0);
        let rest = ArmState { q: Vector::<2>::new(0.2, 0.4), qdot: Vector::<2>::zeros() };
        let rigid = arm.solve_inertia(&rest.q, &(tau - arm.bias(&rest.q, &rest.qdot))).unwrap();
        let zeta = plant.lumped_input_under(0.0, &rest, &tau).unwrap();
        assert!((zeta + rigid).abs().max() < 1e-12, "{zeta} vs {}", -rigid);
        assert!((plant.lumped_input(0.0, &rest).unwrap()).abs().max() == 0.0, "kinetic friction only");
        let moving = ArmState { qdot: Vector::<2>::new(0.3, -0.2), ..rest };
        let (under, kinetic) =
            (plant.lumped_input_under(0.0, &moving, &tau).unwrap(), plant.lumped_input(0.0, &moving).unwrap());
        assert!((under - kinetic).abs().max() < 1e-12, "{under} vs {kinetic}");
    }

    /// With negligible damping the exponential step agrees with RK4, both of fourth order.
    #[test]
    fn with_negligible_damping_the_step_agrees_with_rk4() {
        let arm = TwoLinkArm::PAPER;
        let exponential = Plant {
            arm,
            uncertainty: JointUncertainty {
                viscous: Vector::<2>::repeat(1e-300),
                coulomb: Vector::<2>::zeros(),
                fault: JointFault::None,
            },
            max_substep: 1e-3,
        };
        let classical = Plant {
            uncertainty: JointUncertainty { viscous: Vector::<2>::zeros(), ..exponential.uncertainty },
            ..exponential
        };
        let (mut a, mut b) = (
            ArmState { q: Vector::<2>::new(0.1, 0.2), qdot: Vector::<2>::new(-1.0, 2.0) },
            ArmState { q: Vector::<2>::new(0.1, 0.2), qdot: Vector::<2>::new(-1.0, 2.0) },
        );
        for k in 0..1000 {
            let t = k as f64 * 1e-3;
            let tau = Vector::<2>::new(30.0 * t.sin(), 5.0);
            a = exponential.advance(t, 1e-3, &a, &tau).unwrap();
            b = classical.advance(t, 1e-3, &b, &tau).unwrap();
        }
        assert!((a.q - b.q).abs().max() < 1e-11, "{:?} vs {:?}", a.q, b.q);
    }
}
