//! The sampled closed loop linearised at a pose (docs/equations.md §13): the controller's own
//! law and observer step (control.rs, eso.rs) on an arm frozen at M(q), and the plant
//! M q̈ + D q̇ = u over each sample with u held, integrated exactly in the modes of M⁻¹D. The loop
//! from one sample to the next is then a linear map T of (q, q̇, x̂1, x̂2, ζ̂[, w]); it is stable
//! iff its spectral radius ρ(T) < 1. Configuration time only: this allocates.
//!
//! What the linearisation leaves out, and why that is sound: gravity and the Coriolis torque,
//! which the law cancels with the measured q at every sample (their change over one sample is of
//! order |M⁻¹ ∂G/∂q| T², 10⁻⁵ for an arm); the Coulomb parts of both frictions, which are
//! constant while a joint slides (their slopes vanish away from rest, and at rest the plant's
//! stiction is not a linear element); and the torque limits.

use super::control::{ControlLaw, Controller, LowPass};
use super::eso::{EsoGains, EsoState, PolePair};
use super::exponential::DampingModes;
use super::friction::NominalFriction;
use super::manipulator::{Manipulator, Matrix, Vector};
use super::phi::phi;
use super::plant::ArmState;
use super::spd::Cholesky;
use super::trajectory::Reference;
use nalgebra::DMatrix;

/// The arm at one pose: M fixed, no gravity, no Coriolis torque.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrozenArm<const N: usize> {
    pub inertia: Matrix<N>,
}

impl<const N: usize> Manipulator<N> for FrozenArm<N> {
    fn inertia(&self, _: &Vector<N>) -> Matrix<N> {
        self.inertia
    }

    fn coriolis(&self, _: &Vector<N>, _: &Vector<N>) -> Vector<N> {
        Vector::<N>::zeros()
    }

    fn gravity(&self, _: &Vector<N>) -> Vector<N> {
        Vector::<N>::zeros()
    }
}

/// The plant M q̈ + D q̇ = u over one sample with u held, exactly (in the modes of M⁻¹D).
struct SampledPlant<const N: usize> {
    factor: Cholesky<N>,
    modes: DampingModes<N>,
    /// φ0, φ1, φ2 of −λ_j T per mode.
    phi: [Vector<N>; 3],
    period: f64,
}

impl<const N: usize> SampledPlant<N> {
    fn new(inertia: &Matrix<N>, damping: &Vector<N>, period: f64) -> Option<Self> {
        let factor = Cholesky::new(inertia)?;
        let modes = DampingModes::new(&factor, damping);
        let table = modes.rates.map(|rate| phi(-rate * period));
        let phi = std::array::from_fn(|k| table.map(|p| p[k]));
        Some(SampledPlant { factor, modes, phi, period })
    }

    fn advance(&self, x: &ArmState<N>, u: &Vector<N>) -> ArmState<N> {
        let (p, inverse, h) = (&self.modes.basis, &self.modes.inverse, self.period);
        let velocity = inverse * x.qdot;
        let input = inverse * self.factor.solve(u);
        let [phi0, phi1, phi2] = &self.phi;
        ArmState {
            q: x.q + p * (phi1.component_mul(&velocity) * h + phi2.component_mul(&input) * (h * h)),
            qdot: p * (phi0.component_mul(&velocity) + phi1.component_mul(&input) * h),
        }
    }
}

/// The loop's state at a sample, and the map from one sample to the next.
#[derive(Debug, Clone, Copy)]
struct LoopState<const N: usize> {
    plant: ArmState<N>,
    eso: EsoState<N>,
    filter: Vector<N>,
}

/// The one-sample map T of the linearised loop, in coordinates scaled to position units (q̇ and
/// x̂2 by T, ζ̂ by T²), so that its entries are of order one whatever the gains.
fn loop_matrix<const N: usize>(
    controller: &Controller<N, FrozenArm<N>>,
    plant: &SampledPlant<N>,
    filtered: bool,
) -> DMatrix<f64> {
    let h = controller.sampling.period;
    let blocks = if filtered { 6 } else { 5 };
    let n = blocks * N;
    let scale = [1.0, h, 1.0, h, h * h, 1.0];
    let alpha = if filtered { -(-h / controller.filter_time_constant).exp_m1() } else { 0.0 };
    let rest = Reference {
        position: Vector::<N>::zeros(),
        velocity: Vector::<N>::zeros(),
        acceleration: Vector::<N>::zeros(),
    };
    let unpack = |x: &[f64]| {
        let part = |b: usize| Vector::<N>::from_fn(|i, _| x[b * N + i] / scale[b]);
        LoopState {
            plant: ArmState { q: part(0), qdot: part(1) },
            eso: EsoState { position: part(2), velocity: part(3), unknown_input: part(4) },
            filter: if filtered { part(5) } else { Vector::<N>::zeros() },
        }
    };
    let mut t = DMatrix::<f64>::zeros(n, n);
    for j in 0..n {
        let mut unit = vec![0.0; n];
        unit[j] = 1.0;
        let s = unpack(&unit);
        let low_pass = LowPass { previous: s.filter, alpha };
        let Some(command) = controller.command(&s.eso, &s.plant.q, &rest, &low_pass) else {
            return DMatrix::from_element(n, n, f64::NAN);
        };
        let eso = controller.observe(&s.eso, &s.plant.q, &command, h);
        let next = plant.advance(&s.plant, &command.torque);
        let parts = [next.q, next.qdot, eso.position, eso.velocity, eso.unknown_input, command.filtered];
        for b in 0..blocks {
            for i in 0..N {
                t[(b * N + i, j)] = parts[b][i] * scale[b];
            }
        }
    }
    t
}

/// The controller's law, gains, friction model and sampling on the arm frozen at M, with `law`,
/// without the Coulomb part of its friction model and without torque limits.
fn frozen<const N: usize, A>(
    controller: &Controller<N, A>,
    inertia: &Matrix<N>,
    law: ControlLaw,
) -> Controller<N, FrozenArm<N>> {
    Controller {
        arm: FrozenArm { inertia: *inertia },
        law,
        tracking: controller.tracking,
        observer: controller.observer,
        filter_time_constant: controller.filter_time_constant,
        torque_limit: None,
        friction: NominalFriction { coulomb: Vector::<N>::zeros(), ..controller.friction },
        sampling: controller.sampling,
    }
}

/// ρ(T), the spectral radius of the loop's one-sample map with the controller's law; `None`
/// where M is not positive definite or the eigenvalue iteration does not converge (never seen;
/// bounded either way).
pub fn spectral_radius<const N: usize, A>(
    controller: &Controller<N, A>,
    inertia: &Matrix<N>,
    plant_damping: &Vector<N>,
) -> Option<f64> {
    radius_with(controller, controller.law, inertia, plant_damping)
}

fn radius_with<const N: usize, A>(
    controller: &Controller<N, A>,
    law: ControlLaw,
    inertia: &Matrix<N>,
    plant_damping: &Vector<N>,
) -> Option<f64> {
    let plant = SampledPlant::new(inertia, plant_damping, controller.sampling.period)?;
    let t = loop_matrix(&frozen(controller, inertia, law), &plant, controller.filter_time_constant > 0.0);
    if !t.iter().all(|x| x.is_finite()) {
        return None;
    }
    let schur = nalgebra::linalg::Schur::try_new(t, f64::EPSILON, 10_000)?;
    Some(schur.complex_eigenvalues().iter().map(|z| z.norm()).fold(0.0, f64::max))
}

/// The slowest decay rate the continuous design asks for, in 1/s: the slower root of
/// s² + kv s + kp and the slowest real part among the observer's poles.
pub fn slowest_design_rate(kp: f64, kv: f64, observer: &EsoGains) -> f64 {
    let discriminant = kv * kv - 4.0 * kp;
    let tracking = if discriminant >= 0.0 { 2.0 * kp / (kv + discriminant.sqrt()) } else { 0.5 * kv };
    let poles = observer.error_poles();
    let pair = match poles.pair {
        PolePair::Complex { re, .. } => -re,
        PolePair::Real(big, small) => (-big).min(-small),
    };
    tracking.min(-poles.real).min(pair)
}

/// ρ(T) of one damping mode: with the plant's damping a multiple of the model's (D = s B), the
/// loop decouples in the modes of M⁻¹B (the observer and the tracking law act alike on every
/// coordinate, and M_h, M⁻¹B, M⁻¹D share those modes), each a loop of one joint with M = 1 and
/// the mode's rate λ; ρ(T) of the arm is the largest over its modes.
pub fn mode_radius<const N: usize, A>(
    controller: &Controller<N, A>,
    law: ControlLaw,
    rate: f64,
    damping_scale: f64,
) -> Option<f64> {
    let one = Controller {
        arm: FrozenArm { inertia: Matrix::<1>::identity() },
        law,
        tracking: controller.tracking,
        observer: controller.observer,
        filter_time_constant: controller.filter_time_constant,
        torque_limit: None,
        friction: NominalFriction {
            viscous: Vector::<1>::new(rate),
            coulomb: Vector::<1>::zeros(),
            width: controller.friction.width,
        },
        sampling: controller.sampling,
    };
    radius_with(&one, law, &Matrix::<1>::identity(), &Vector::<1>::new(rate * damping_scale))
}

/// Where a loop check was made: a law, a pose and a factor on the plant's damping.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopCase {
    pub law: ControlLaw,
    pub pose: usize,
    pub damping_scale: f64,
    pub radius: f64,
}

/// The check of a configuration: the largest ρ(T) over the cases, against the bound
/// ρ ≤ exp(−½ σ T), σ the slowest design rate: every mode of the sampled loop decays at least
/// half as fast as the slowest the continuous design asks for.
#[derive(Debug, Clone, PartialEq)]
pub struct LoopCheck {
    pub worst: LoopCase,
    pub bound: f64,
    pub slowest_design_rate: f64,
    pub cases: usize,
}

impl LoopCheck {
    pub fn passes(&self) -> bool {
        self.worst.radius <= self.bound
    }

    /// The margin in decay rate: the slowest mode's rate −ln ρ / T as a fraction of σ.
    pub fn margin(&self, period: f64) -> f64 {
        -self.worst.radius.ln() / period / self.slowest_design_rate
    }
}

/// ρ(T) for every law, at every pose (M(q) of the controller's arm there) and with the plant's
/// viscous damping the controller's times each of `damping_scales`, by the modes of M⁻¹B
/// ([`mode_radius`]); the worst case and the bound. `None` if M is not positive definite at a
/// pose.
pub fn check_loop<const N: usize, A: Manipulator<N>>(
    controller: &Controller<N, A>,
    poses: &[Vector<N>],
    damping_scales: &[f64],
) -> Option<LoopCheck> {
    let mut worst: Option<LoopCase> = None;
    let mut cases = 0;
    let rates: Vec<Vector<N>> = poses
        .iter()
        .map(|q| {
            Some(DampingModes::new(&Cholesky::new(&controller.arm.inertia(q))?, &controller.friction.viscous).rates)
        })
        .collect::<Option<_>>()?;
    for law in [ControlLaw::Ctc, ControlLaw::CtcEso, ControlLaw::Proposed] {
        for (pose, modes) in rates.iter().enumerate() {
            for &damping_scale in damping_scales {
                let mut radius = 0.0f64;
                let mut seen: Vec<f64> = Vec::new();
                for &rate in modes.iter() {
                    if seen.iter().any(|&r| (r - rate).abs() <= 1e-12 * r.abs()) {
                        continue;
                    }
                    seen.push(rate);
                    // A loop whose eigenvalues cannot be had counts as unstable.
                    let r = mode_radius(controller, law, rate, damping_scale).unwrap_or(f64::INFINITY);
                    radius = if r.is_nan() { f64::INFINITY } else { radius.max(r) };
                }
                cases += 1;
                if worst.is_none_or(|w| !(radius <= w.radius)) {
                    worst = Some(LoopCase { law, pose, damping_scale, radius });
                }
            }
        }
    }
    let sigma = slowest_design_rate(controller.tracking.kp, controller.tracking.kv, &controller.observer);
    Some(LoopCheck {
        worst: worst?,
        bound: (-0.5 * sigma * controller.sampling.period).exp(),
        slowest_design_rate: sigma,
        cases,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::arm2::TwoLinkArm;
    use crate::core::control::{Sampling, TrackingGains};
    use crate::core::eso::EsoGains;
    use crate::core::plant::Plant;
    use crate::core::uncertainty::{JointFault, JointUncertainty};

    fn robot(epsilon: f64, viscous: Vector<2>, exact: bool) -> Controller<2, TwoLinkArm> {
        let observer = EsoGains::from_gammas([8.0, 28.0, 7.0], epsilon).unwrap();
        Controller {
            friction: NominalFriction::new(viscous, Vector::<2>::zeros(), 1e-3).unwrap(),
            sampling: if exact { Sampling::exact(&observer, 1e-3).unwrap() } else { Sampling::euler(1e-3) },
            observer,
            ..Controller::paper(ControlLaw::Proposed)
        }
    }

    /// The linear map is the loop: T applied to a small state equals one sample of the core's own
    /// closed loop (law, observer step, the plant's exponential integrator) on the frozen arm.
    #[test]
    fn the_loop_matrix_is_one_sample_of_the_core_loop() {
        let c = robot(0.002, Vector::<2>::new(3.0, 0.4), true);
        let m = TwoLinkArm::PAPER.inertia(&Vector::<2>::new(0.3, -0.5));
        let frozen = frozen(&c, &m, ControlLaw::Proposed);
        let damping = Vector::<2>::new(2.7, 0.44);
        let sampled = SampledPlant::new(&m, &damping, 1e-3).unwrap();
        let t = loop_matrix(&frozen, &sampled, false);
        let x0 = [1e-3, -2e-3, 0.01 * 1e-3, 0.02 * 1e-3, 1.1e-3, -1.9e-3, -0.01 * 1e-3, 0.03 * 1e-3, 0.5e-6, -0.2e-6];
        let mapped = &t * nalgebra::DVector::from_column_slice(&x0);
        let h = 1e-3;
        let plant = Plant {
            arm: FrozenArm { inertia: m },
            uncertainty: JointUncertainty { viscous: damping, coulomb: Vector::<2>::zeros(), fault: JointFault::None },
            max_substep: h,
        };
        let x = ArmState { q: Vector::<2>::new(x0[0], x0[1]), qdot: Vector::<2>::new(x0[2], x0[3]) / h };
        let eso = EsoState {
            position: Vector::<2>::new(x0[4], x0[5]),
            velocity: Vector::<2>::new(x0[6], x0[7]) / h,
            unknown_input: Vector::<2>::new(x0[8], x0[9]) / (h * h),
        };
        let rest = Reference {
            position: Vector::<2>::zeros(),
            velocity: Vector::<2>::zeros(),
            acceleration: Vector::<2>::zeros(),
        };
        let command = frozen.command(&eso, &x.q, &rest, &LowPass::start()).unwrap();
        let next_eso = frozen.observe(&eso, &x.q, &command, h);
        let next = plant.advance(0.0, h, &x, &command.torque).unwrap();
        let expected = [
            next.q[0],
            next.q[1],
            next.qdot[0] * h,
            next.qdot[1] * h,
            next_eso.position[0],
            next_eso.position[1],
            next_eso.velocity[0] * h,
            next_eso.velocity[1] * h,
            next_eso.unknown_input[0] * h * h,
            next_eso.unknown_input[1] * h * h,
        ];
        for (k, (a, b)) in mapped.iter().zip(expected).enumerate() {
            assert!((a - b).abs() <= 1e-9 * 1e-3, "entry {k}: {a:e} vs {b:e}");
        }
    }

    /// The loop of a coupled arm decouples in the damping modes: ρ of the full 10×10 map equals
    /// the largest of its modes' 5×5 ones, for each law and a plant damping 10 % off.
    #[test]
    fn the_modes_give_the_arms_spectral_radius() {
        let c = robot(0.003, Vector::<2>::new(4.0, 0.3), true);
        let m = TwoLinkArm::PAPER.inertia(&Vector::<2>::new(0.2, 1.1));
        let rates = DampingModes::new(&Cholesky::new(&m).unwrap(), &c.friction.viscous).rates;
        for law in [ControlLaw::Ctc, ControlLaw::CtcEso, ControlLaw::Proposed] {
            for scale in [1.0, 0.9] {
                let full = radius_with(&c, law, &m, &(c.friction.viscous * scale)).unwrap();
                let modes = rates.iter().map(|&r| mode_radius(&c, law, r, scale).unwrap()).fold(0.0, f64::max);
                assert!((full - modes).abs() < 1e-9, "{law:?} ×{scale}: {full} vs {modes}");
            }
        }
    }

    /// The check catches an unstable choice: forward Euler at ε = 0.002 is beyond its step
    /// limit at 1 ms (ρ > 1); the exact observer at the same ε is stable, as is the paper's
    /// configuration, whose slowest mode is the tracking pole at −2.5 1/s.
    #[test]
    fn the_spectral_radius_check_catches_an_unstable_choice() {
        let poses = [Vector::<2>::zeros(), Vector::<2>::new(0.8, -1.2)];
        let paper = check_loop(&Controller::paper(ControlLaw::Proposed), &poses, &[1.0]).unwrap();
        assert!(paper.passes(), "{paper:?}");
        let expected =
            (-slowest_design_rate(500.0, 200.0, &Controller::paper(ControlLaw::Proposed).observer) * 1e-3).exp();
        assert!((paper.worst.radius - expected).abs() < 1e-4, "{} vs {expected}", paper.worst.radius);
        let euler = check_loop(&robot(0.002, Vector::<2>::zeros(), false), &poses, &[1.0]).unwrap();
        assert!(euler.worst.radius > 1.0 && !euler.passes(), "{euler:?}");
        let exact = check_loop(&robot(0.002, Vector::<2>::zeros(), true), &poses, &[1.0]).unwrap();
        assert!(exact.passes(), "{exact:?}");
    }

    /// With the friction in the nominal model, the loop stays stable however fast the damping
    /// acts against the sample period (M⁻¹B T from 0 to 10⁴): the friction cancels inside the
    /// observer's update and the plant's damping is integrated exactly, and the plant's damping
    /// 10 % off does not change that.
    #[test]
    fn friction_in_the_model_is_stable_for_any_damping_rate() {
        let m = Matrix::<2>::new(1.0, 0.0, 0.0, 1.0);
        for rate in [0.0, 1.0, 10.0, 1e2, 1e3, 1e4, 1e5, 1e7] {
            let c = robot(0.01, Vector::<2>::new(rate, 0.5 * rate), true);
            for scale in [0.9, 1.0, 1.1] {
                let radius = spectral_radius(&c, &m, &(c.friction.viscous * scale)).unwrap();
                assert!(radius < 1.0, "M⁻¹B = {rate}, scale {scale}: ρ = {radius}");
            }
        }
    }

    /// Where the limits clip the torque, the law no longer cancels the friction in the observer:
    /// eq. 5 stepped as written (the friction in the model's bias, M⁻¹ on the clipped torque)
    /// then has x̂2+ = (1 − T M⁻¹B) x̂2 + …, divergent beyond M⁻¹B T = 2; the sampled inertia gives
    /// the damped arm's own e^{−M⁻¹B T} and settles.
    #[test]
    fn a_clipped_torque_does_not_destabilise_the_observer() {
        #[derive(Clone, Copy)]
        struct Damped(f64);
        impl Manipulator<1> for Damped {
            fn inertia(&self, _: &Vector<1>) -> Matrix<1> {
                Matrix::<1>::new(1.0)
            }
            fn coriolis(&self, _: &Vector<1>, qdot: &Vector<1>) -> Vector<1> {
                qdot * self.0
            }
            fn gravity(&self, _: &Vector<1>) -> Vector<1> {
                Vector::<1>::zeros()
            }
        }
        let (b, h) = (3e3, 1e-3);
        let observer = EsoGains::from_gammas([8.0, 28.0, 7.0], 0.01).unwrap();
        let base = Controller {
            arm: Damped(0.0),
            law: ControlLaw::Proposed,
            tracking: TrackingGains::new(500.0, 200.0).unwrap(),
            observer,
            filter_time_constant: 0.0,
            torque_limit: Some(Vector::<1>::new(0.5)),
            friction: NominalFriction::new(Vector::<1>::new(b), Vector::<1>::zeros(), 1e-3).unwrap(),
            sampling: Sampling::euler(h),
        };
        let as_written = Controller { arm: Damped(b), friction: NominalFriction::none(), ..base };
        let target = Reference {
            position: Vector::<1>::new(1.0),
            velocity: Vector::<1>::zeros(),
            acceleration: Vector::<1>::zeros(),
        };
        let settle = |c: &Controller<1, Damped>| {
            let mut eso = EsoState::start(&Vector::<1>::zeros());
            for _ in 0..200 {
                let command = c.command(&eso, &Vector::<1>::zeros(), &target, &LowPass::start()).unwrap();
                eso = c.observe(&eso, &Vector::<1>::zeros(), &command, h);
            }
            eso.velocity[0]
        };
        let (ours, written) = (settle(&base), settle(&as_written));
        assert!(ours.is_finite() && ours.abs() < 1.0, "sampled inertia: x̂2 = {ours:e}");
        assert!(!(written.abs() < 1e6), "eq. 5 as written: x̂2 = {written:e}");
    }

    #[test]
    fn the_slowest_design_rate_is_the_tracking_pole_for_the_paper() {
        let paper = EsoGains::from_gammas([8.0, 28.0, 7.0], 0.01).unwrap();
        let rate = slowest_design_rate(500.0, 200.0, &paper);
        assert!((rate - (100.0 - (10_000.0f64 - 500.0).sqrt())).abs() < 1e-9, "{rate}");
        let _ = TrackingGains::new(500.0, 200.0).unwrap();
    }
}
