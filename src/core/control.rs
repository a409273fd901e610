//! The computed-torque laws: two baselines and the proposed compensator (eq. 16, Appendix A).
//!
//! With z1 = x1 − xd and z2 = x̂2 − ẋd (the velocity estimate replaces the unmeasured velocity):
//!   u0 = M(x1) (ẍd − kv z2 − kp z1) + V(x1, x̂2) x̂2 + G(x1)
//!   CTC:      u = u0
//!   CTC-ESO:  u = u0 − M(x1) ζ̂                       (Appendix A)
//!   proposed: u = u0 − M(x1) [a2 (x1 − x̂1) + ζ̂]       (eq. 16)
//!
//! With joint friction in the nominal model (docs/equations.md §11), u0 gains F̂(x̂2) and every
//! M(x1) that multiplies an acceleration becomes the sampled inertia M_h (friction.rs); without
//! it the laws are the paper's, bit for bit.

use super::arm2::TwoLinkArm;
use super::eso::{EsoGains, EsoState, ExactStep, ObserverStep};
use super::friction::{NominalFriction, SampledInertia};
use super::manipulator::{Manipulator, Vector};
use super::num::Num;
use super::sensor::clip;
use super::trajectory::Reference;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ControlLaw {
    Ctc,
    CtcEso,
    Proposed,
}

/// Gains of the computed-torque law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackingGains {
    pub kp: f64,
    pub kv: f64,
}

impl TrackingGains {
    /// kp and kv as given: non-negative and finite.
    pub fn new(kp: f64, kv: f64) -> Result<TrackingGains, String> {
        if !(kp >= 0.0 && kp.is_finite() && kv >= 0.0 && kv.is_finite()) {
            return Err(format!("kp = {} and kv = {} must be non-negative and finite", Num(kp), Num(kv)));
        }
        Ok(TrackingGains { kp, kv })
    }

    /// kp = ω², kv = 2ω: a critically damped double pole at −ω.
    pub fn bandwidth(omega: f64) -> Result<TrackingGains, String> {
        if !(omega > 0.0 && omega.is_finite() && (omega * omega).is_finite()) {
            return Err(format!("omega_c = {} must be positive, with omega_c^2 a finite number", Num(omega)));
        }
        Ok(TrackingGains { kp: omega * omega, kv: 2.0 * omega })
    }
}

/// The first-order low-pass on the proposed law's a2 (x1 − x̂1) term, exactly discretised:
/// at sample k, w_k = w_k−1 + α (v_k − w_k−1) with α = 1 − exp(−h/τ_f), h the step that led
/// to sample k, and w_0 = 0 (α starts at 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LowPass<const N: usize> {
    /// w_k−1.
    pub previous: Vector<N>,
    /// α of the step that led to the current sample.
    pub alpha: f64,
}

impl<const N: usize> LowPass<N> {
    pub fn start() -> Self {
        LowPass { previous: Vector::<N>::zeros(), alpha: 0.0 }
    }

    fn filtered(&self, v: &Vector<N>) -> Vector<N> {
        self.previous + (v - self.previous) * self.alpha
    }

    /// After the step of size h from the sample where `command` was decided. Without a filter
    /// (time constant 0) the state is never read, and α stays 0.
    pub fn advance(&self, command: &Command<N>, h: f64, time_constant: f64) -> Self {
        let alpha = if time_constant > 0.0 { -(-h / time_constant).exp_m1() } else { 0.0 };
        LowPass { previous: command.filtered, alpha }
    }
}

/// Everything a law needs besides the measurement: the controller's nominal arm model and gains.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Controller<const N: usize, A> {
    pub arm: A,
    pub law: ControlLaw,
    pub tracking: TrackingGains,
    pub observer: EsoGains,
    /// τ_f of the proposed law's low-pass; 0 for none (the paper).
    pub filter_time_constant: f64,
    /// Per-joint torque limits, if the command is clipped; the observer sees the clipped torque.
    pub torque_limit: Option<Vector<N>>,
    /// The joint friction the nominal model knows (none: the paper's controller).
    pub friction: NominalFriction<N>,
    /// The sample period the controller runs at and how its observer steps.
    pub sampling: Sampling,
}

/// The sample period a controller was configured for, and how its observer advances over it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sampling {
    /// T in s: the friction model's sampled inertia and the exact observer are made for it.
    pub period: f64,
    pub observer: ObserverStep,
}

impl Sampling {
    /// The paper's digital observer: one forward-Euler step of eq. 5 per sample.
    pub fn euler(period: f64) -> Sampling {
        Sampling { period, observer: ObserverStep::ForwardEuler }
    }

    /// The exact sampled observer (eso.rs, `ExactStep`) for these gains at this period.
    pub fn exact(gains: &EsoGains, period: f64) -> Result<Sampling, String> {
        Ok(Sampling { period, observer: ObserverStep::Exact(ExactStep::new(gains, period)?) })
    }
}

impl Controller<2, TwoLinkArm> {
    /// The paper's controller: Table 1's nominal arm, kp = 500, kv = 200, γ = (8, 28, 7),
    /// ε = 0.01, no filter, no torque limit.
    pub fn paper(law: ControlLaw) -> Self {
        Controller {
            arm: TwoLinkArm::PAPER,
            law,
            tracking: TrackingGains { kp: 500.0, kv: 200.0 },
            observer: EsoGains::from_gammas([8.0, 28.0, 7.0], 0.01).expect("the paper's gains are Hurwitz"),
            filter_time_constant: 0.0,
            torque_limit: None,
            friction: NominalFriction::none(),
            sampling: Sampling::euler(1e-3),
        }
    }
}

/// What a law decides at one sample: the torque, and the rigid-body acceleration the observer
/// predicts under it (eq. 5), computed from the same M(x1), V and G, so that the step that
/// follows needs no second evaluation of the model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command<const N: usize> {
    pub torque: Vector<N>,
    pub rigid_acceleration: Vector<N>,
    /// w_k of the low-pass (the unfiltered term when there is no filter).
    pub filtered: Vector<N>,
}

impl<const N: usize, A: Manipulator<N>> Controller<N, A> {
    /// The torque at a sample from the measured position x1, the observer state there, the
    /// reference and the low-pass state. `None` if M(x1) is not positive definite (a
    /// non-physical model).
    pub fn command(
        &self,
        eso: &EsoState<N>,
        x1: &Vector<N>,
        reference: &Reference<N>,
        low_pass: &LowPass<N>,
    ) -> Option<Command<N>> {
        let z1 = x1 - reference.position;
        let z2 = eso.velocity - reference.velocity;
        let (m, bias) = self.arm.inertia_and_bias(x1, &eso.velocity);
        let v = reference.acceleration - z2 * self.tracking.kv - z1 * self.tracking.kp;
        let filtered = self.filtered_innovation(eso, x1, low_pass);
        let compensation = match self.law {
            ControlLaw::Ctc => Vector::<N>::zeros(),
            ControlLaw::CtcEso => eso.unknown_input,
            ControlLaw::Proposed => filtered + eso.unknown_input,
        };
        if self.friction.is_none() {
            let inertia = m.cholesky()?;
            let unclipped = m * (v - compensation) + bias;
            let torque = self.clipped(unclipped);
            return Some(Command {
                torque,
                rigid_acceleration: EsoState::rigid_acceleration(&inertia, &bias, &torque),
                filtered,
            });
        }
        // With friction (§11): u = M_h (v − compensation) + bias + F̂(x̂2). The observer is
        // told the acceleration the law asked for, exactly, plus the sampled response to what the
        // limits took away: F̂ cancels inside its update, whatever M⁻¹B h.
        let inertia = SampledInertia::new(&m, &self.friction.viscous, self.sampling.period)?;
        let wanted = v - compensation;
        let unclipped = inertia.times(&wanted) + bias + self.friction.torque(&eso.velocity);
        let torque = self.clipped(unclipped);
        Some(Command { torque, rigid_acceleration: wanted + inertia.solve(&(torque - unclipped)), filtered })
    }

    fn clipped(&self, torque: Vector<N>) -> Vector<N> {
        self.torque_limit.as_ref().map_or(torque, |limit| clip(&torque, limit))
    }

    /// The command for a torque decided elsewhere (or restored): what the observer and the
    /// low-pass need when `torque` is applied at x1. Equal, bit for bit, to what `command`
    /// returns for its own torque.
    pub fn applied(
        &self,
        eso: &EsoState<N>,
        x1: &Vector<N>,
        torque: &Vector<N>,
        low_pass: &LowPass<N>,
    ) -> Option<Command<N>> {
        let (m, bias) = self.arm.inertia_and_bias(x1, &eso.velocity);
        let filtered = self.filtered_innovation(eso, x1, low_pass);
        let rigid_acceleration = if self.friction.is_none() {
            EsoState::rigid_acceleration(&m.cholesky()?, &bias, torque)
        } else {
            // The sampled response of the nominal damped arm to what the torque leaves after the
            // bias and the friction at x̂2 (§11); for the law's own torque, what it asked for.
            let inertia = SampledInertia::new(&m, &self.friction.viscous, self.sampling.period)?;
            inertia.solve(&(torque - bias - self.friction.torque(&eso.velocity)))
        };
        Some(Command { torque: *torque, rigid_acceleration, filtered })
    }

    /// a2 (x1 − x̂1), through the low-pass when there is one: w_k.
    fn filtered_innovation(&self, eso: &EsoState<N>, x1: &Vector<N>, low_pass: &LowPass<N>) -> Vector<N> {
        let innovation = (x1 - eso.position) * self.compensator_gain();
        if self.filter_time_constant > 0.0 {
            low_pass.filtered(&innovation)
        } else {
            innovation
        }
    }

    /// The torque alone.
    pub fn torque(&self, eso: &EsoState<N>, x1: &Vector<N>, reference: &Reference<N>) -> Vector<N> {
        self.command(eso, x1, reference, &LowPass::start()).map_or_else(|| Vector::<N>::repeat(f64::NAN), |c| c.torque)
    }

    /// The gain of the proposed law's innovation term: a2 (eq. 16) with the forward-Euler
    /// observer, l2 / T with the exact one, so that with either the sampled velocity estimate
    /// follows x̂2+ = x̂2 + T (ẍd − kv z2 − kp z1), Theorem 2's identity at the samples.
    pub fn compensator_gain(&self) -> f64 {
        match &self.sampling.observer {
            ObserverStep::ForwardEuler => self.observer.a2,
            ObserverStep::Exact(step) => step.compensator_gain(),
        }
    }

    /// The observer state at the next sample, after `command` was applied at x1. The forward-Euler
    /// observer steps by h; the exact one by the period it was made for, which h must be.
    pub fn observe(&self, eso: &EsoState<N>, x1: &Vector<N>, command: &Command<N>, h: f64) -> EsoState<N> {
        match &self.sampling.observer {
            ObserverStep::ForwardEuler => eso.euler_step_with(&self.observer, x1, &command.rigid_acceleration, h),
            ObserverStep::Exact(step) => {
                debug_assert!(
                    (h - step.period).abs() <= 1e-9 * step.period,
                    "an exact step of {h} s made for {}",
                    step.period
                );
                eso.exact_step_with(step, x1, &command.rigid_acceleration)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::trajectory::{PaperTrajectory, Trajectory};

    fn controller(law: ControlLaw) -> Controller<2, TwoLinkArm> {
        Controller::paper(law)
    }

    /// The property Theorem 2's proof rests on.
    #[test]
    fn proposed_law_makes_the_velocity_estimate_follow_the_tracking_dynamics() {
        let c = controller(ControlLaw::Proposed);
        for k in 0..20 {
            let t = k as f64 * 0.7;
            let r = PaperTrajectory.at(t);
            let eso = EsoState {
                position: Vector::<2>::new(0.1 * t.sin(), -0.2),
                velocity: Vector::<2>::new(0.3, (t * 0.3).cos()),
                unknown_input: Vector::<2>::new(2.0, -1.0 + t * 0.1),
            };
            let x1 = eso.position + Vector::<2>::new(1e-4, -3e-4) * (t + 1.0);
            let u = c.torque(&eso, &x1, &r);
            let d = eso.derivative(&c.arm, &c.observer, &x1, &u).unwrap();
            let expected = r.acceleration - (eso.velocity - r.velocity) * 200.0 - (x1 - r.position) * 500.0;
            assert!(
                (d.velocity - expected).abs().max() < 1e-8 * expected.abs().max().max(1.0),
                "{d:?} vs {expected:?}"
            );
        }
    }

    /// With the friction in the model, the friction at the estimate cancels inside the observer's
    /// update exactly, however stiff (b/M up to 10⁶ 1/s): the observer is told the acceleration
    /// the law asked for, bit for bit, and with the exact observer the proposed law keeps
    /// Theorem 2's identity at the samples, x̂2+ = x̂2 + T (ẍd − kv z2 − kp z1).
    #[test]
    fn the_model_friction_cancels_in_the_observer_for_any_damping() {
        let r = PaperTrajectory.at(1.3);
        let eso = EsoState {
            position: Vector::<2>::new(0.1, -0.2),
            velocity: Vector::<2>::new(0.4, -0.3),
            unknown_input: Vector::<2>::new(2.0, -1.0),
        };
        let x1 = eso.position + Vector::<2>::new(2e-5, -1e-5);
        for b in [0.1, 10.0, 1e3, 1e6] {
            let observer = EsoGains::from_gammas([8.0, 28.0, 7.0], 0.002).unwrap();
            let c = Controller {
                friction: NominalFriction::new(Vector::<2>::new(b, 0.5 * b), Vector::<2>::new(1.0, 0.3), 1e-3).unwrap(),
                sampling: Sampling::exact(&observer, 1e-3).unwrap(),
                observer,
                ..controller(ControlLaw::Proposed)
            };
            let command = c.command(&eso, &x1, &r, &LowPass::start()).unwrap();
            let v = r.acceleration - (eso.velocity - r.velocity) * 200.0 - (x1 - r.position) * 500.0;
            let wanted = v - ((x1 - eso.position) * c.compensator_gain() + eso.unknown_input);
            assert_eq!(command.rigid_acceleration, wanted, "b = {b}");
            let next = c.observe(&eso, &x1, &command, 1e-3);
            assert!((next.velocity - (eso.velocity + v * 1e-3)).abs().max() < 1e-12, "b = {b}: {}", next.velocity);
            // The torque decided elsewhere but equal to the law's gives the same, to rounding.
            let applied = c.applied(&eso, &x1, &command.torque, &LowPass::start()).unwrap();
            assert!((applied.rigid_acceleration - wanted).abs().max() < 1e-6 * wanted.abs().max(), "b = {b}");
        }
    }

    #[test]
    fn laws_differ_only_by_their_compensation() {
        let r = PaperTrajectory.at(1.0);
        let eso = EsoState {
            position: Vector::<2>::new(0.1, 0.0),
            velocity: Vector::<2>::zeros(),
            unknown_input: Vector::<2>::new(1.0, 2.0),
        };
        let x1 = Vector::<2>::new(0.1001, 0.0);
        let m = TwoLinkArm::PAPER.inertia(&x1);
        let ctc = controller(ControlLaw::Ctc).torque(&eso, &x1, &r);
        let eso_law = controller(ControlLaw::CtcEso).torque(&eso, &x1, &r);
        let proposed = controller(ControlLaw::Proposed).torque(&eso, &x1, &r);
        assert!((ctc - eso_law - m * eso.unknown_input).abs().max() < 1e-9);
        let innovation = (x1 - eso.position) * 2.8e5;
        assert!((eso_law - proposed - m * innovation).abs().max() < 1e-6);
    }
}
