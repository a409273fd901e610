//! The extended state observer (eq. 5): from positions alone it estimates the velocity x̂2 and
//! the lumped unknown input ζ̂ (disturbance and fault), per joint, with y = x1 − x̂1:
//!
//!   x̂̇1 = a1 y + x̂2
//!   x̂̇2 = Σ(x1, x̂2) + M⁻¹(x1) u + a2 y + ζ̂,   Σ(x1, v) = −M⁻¹(x1) [V(x1, v) v + G(x1)]
//!   ζ̂̇  = a3 y

use super::manipulator::{Manipulator, Vector};
use super::num::{Num, Nums};
use nalgebra::{Cholesky, Const};

/// a1 = γ1/ε, a2 = γ2/ε², a3 = γ3/ε³.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EsoGains {
    pub a1: f64,
    pub a2: f64,
    pub a3: f64,
}

impl EsoGains {
    /// The paper's parameterisation; checks that s³ + γ1 s² + γ2 s + γ3 is Hurwitz, 0 < ε < 1,
    /// and that the gains are finite numbers.
    pub fn from_gammas(gamma: [f64; 3], epsilon: f64) -> Result<EsoGains, String> {
        let [g1, g2, g3] = gamma;
        if !(epsilon > 0.0 && epsilon < 1.0) {
            return Err(format!("epsilon = {} must lie in (0, 1)", Num(epsilon)));
        }
        // Routh–Hurwitz for a monic cubic; an overflowing γ1γ2 does exceed a finite γ3.
        if !(g1 > 0.0 && g3 > 0.0 && g1.is_finite() && g2.is_finite() && g3.is_finite() && g1 * g2 > g3) {
            return Err(format!(
                "s^3 + {} s^2 + {} s + {} is not Hurwitz: the observer would diverge \
                 (need gamma1 > 0, gamma3 > 0 and gamma1*gamma2 > gamma3)",
                Num(g1),
                Num(g2),
                Num(g3)
            ));
        }
        EsoGains { a1: g1 / epsilon, a2: g2 / (epsilon * epsilon), a3: g3 / (epsilon * epsilon * epsilon) }
            .finite(&format!("with gamma = ({}, {}, {}) and epsilon = {}", Num(g1), Num(g2), Num(g3), Num(epsilon)))
    }

    /// The bandwidth parameterisation: a1 = 3ω, a2 = 3ω², a3 = ω³, all poles at −ω.
    pub fn bandwidth(omega: f64) -> Result<EsoGains, String> {
        if !(omega > 0.0 && omega.is_finite()) {
            return Err(format!("omega_o = {} must be positive and finite", Num(omega)));
        }
        EsoGains { a1: 3.0 * omega, a2: 3.0 * omega * omega, a3: omega * omega * omega }
            .finite(&format!("with omega_o = {}", Num(omega)))
    }

    /// These gains, if every one is a positive finite number.
    fn finite(self, from: &str) -> Result<EsoGains, String> {
        let gains = [self.a1, self.a2, self.a3];
        if gains.iter().all(|a| a.is_finite() && *a > 0.0) {
            return Ok(self);
        }
        Err(format!("the observer gains a1, a2, a3 = {} {from} are not positive finite numbers", Nums(&gains)))
    }

    /// The roots of s³ + a1 s² + a2 s + a3, the observer's error poles: the real root r and the
    /// quadratic s² + B s + C of the other two. In closed form on the scaled cubic, so that it
    /// takes the same few operations for any positive finite gains (no eigenvalue iteration on
    /// user input).
    pub fn error_poles(&self) -> ErrorPoles {
        // s = σ x with σ the coefficients' scale: x³ + c1 x² + c2 x + c3 has |c_i| ≤ 1 and all
        // its roots in |x| ≤ 2, where one real root is found without overflow.
        let sigma = self.a1.max(self.a2.sqrt()).max(self.a3.cbrt());
        let (c1, c2, c3) = (self.a1 / sigma, self.a2 / sigma / sigma, self.a3 / sigma / sigma / sigma);
        let p = |x: f64| ((x + c1) * x + c2) * x + c3;
        // Positive coefficients: p(−2) < 0 < p(0), so a real root lies in (−2, 0). Bisection to
        // the last bit takes at most ~1100 halvings; in practice about 60.
        let (mut lo, mut hi) = (-2.0f64, 0.0f64);
        for _ in 0..1100 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if p(mid) < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        // The other two roots, of s² + B s + C = (s³ + a1 s² + a2 s + a3) / (s − r), from
        // Vieta's relations in whichever form does not cancel (the roots may span many decades).
        let real = 0.5 * (lo + hi) * sigma;
        // A small root may have few exact bits (when a3 ≪ σ³): then no division by it.
        let (b, c) = if real.abs() <= 0.5 * self.a1 {
            let b = self.a1 + real;
            (b, self.a2 + real * b)
        } else {
            let c = -self.a3 / real;
            ((c - self.a2) / real, c)
        };
        let tau = b.abs().max(c.abs().sqrt());
        let (bs, cs) = (b / tau, c / tau / tau);
        let discriminant = bs * bs - 4.0 * cs;
        let pair = if discriminant < 0.0 {
            PolePair::Complex { re: -0.5 * b, im: 0.5 * (-discriminant).sqrt() * tau }
        } else {
            // The root of larger magnitude first, the other from the product C (no cancellation).
            let big = -0.5 * (bs + bs.signum() * discriminant.sqrt()) * tau;
            let small = if big != 0.0 { c / big } else { 0.0 };
            PolePair::Real(big, small)
        };
        ErrorPoles { real, b, c, pair }
    }

    /// The largest step h for which one forward-Euler step of the observer's linear error
    /// dynamics is stable: |1 + h λ| < 1 for every root λ of s³ + a1 s² + a2 s + a3, i.e.
    /// h < −2 Re λ / |λ|².
    pub fn euler_step_limit(&self) -> f64 {
        let poles = self.error_poles();
        let (b, c) = (poles.b, poles.c);
        let bound = |root: f64| if root < 0.0 { -2.0 / root } else { 0.0 };
        let pair = match poles.pair {
            // Complex pair −B/2 ± i√(4C − B²)/2: −2 Re λ/|λ|² = B/C.
            PolePair::Complex { .. } => {
                if b > 0.0 && c > 0.0 {
                    b / c
                } else {
                    0.0
                }
            }
            PolePair::Real(big, small) => bound(big).min(bound(small)),
        };
        bound(poles.real).min(pair)
    }
}

/// The other two error poles of the observer: a complex pair re ± i im or two real roots.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PolePair {
    Complex { re: f64, im: f64 },
    Real(f64, f64),
}

/// The roots of s³ + a1 s² + a2 s + a3: `real`, and the pair of s² + b s + c.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ErrorPoles {
    pub real: f64,
    pub b: f64,
    pub c: f64,
    pub pair: PolePair,
}

/// How the observer advances from one sample to the next (docs/equations.md §12).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ObserverStep {
    /// One forward-Euler step of eq. 5 (the paper's digital observer): stable only below
    /// [`EsoGains::euler_step_limit`].
    ForwardEuler,
    /// The exact sampled observer: the error poles are e^{λ h} for the poles λ of eq. 5,
    /// stable for any gains at any period.
    Exact(ExactStep),
}

/// The exact sampled observer's innovation gains l1, l2, l3 for one sample period h: with the
/// acceleration held over the sample (its zero-order hold),
///
///   x̂1+ = x̂1 + h x̂2 + h²/2 (r + ζ̂) + l1 y
///   x̂2+ = x̂2 + h (r + ζ̂) + l2 y
///   ζ̂+  = ζ̂ + l3 y
///
/// is the observer of the exactly sampled chain x1, x2, ζ whose error matrix has the
/// eigenvalues e^{λ_i h}, λ_i the roots of s³ + a1 s² + a2 s + a3 (the error modes of eq. 5,
/// sampled). As h → 0 the gains tend to h (a1, a2, a3), the forward-Euler step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExactStep {
    pub period: f64,
    pub gain: [f64; 3],
}

impl ExactStep {
    /// The gains for `gains` at the sample period h > 0 (finite).
    pub fn new(gains: &EsoGains, period: f64) -> Result<ExactStep, String> {
        if !(period > 0.0 && period.is_finite()) {
            return Err(format!("the sample period {} s must be positive and finite", Num(period)));
        }
        let poles = gains.error_poles();
        // σ = e^{λh} − 1 per pole, without cancellation for a small λh.
        let sigma_real = (poles.real * period).exp_m1();
        // (s − σa)(s − σb) = s² + q1 s + q0.
        let (q1, q0) = match poles.pair {
            PolePair::Complex { re, im } => {
                let (growth, angle) = ((re * period).exp_m1(), im * period);
                let half = (0.5 * angle).sin();
                // e^{αh} cos ωh − 1 = (e^{αh} − 1) cos ωh − 2 sin²(ωh/2).
                let real_part = growth * angle.cos() - 2.0 * half * half;
                let imaginary = (re * period).exp() * angle.sin();
                (-2.0 * real_part, real_part * real_part + imaginary * imaginary)
            }
            PolePair::Real(big, small) => {
                let (sa, sb) = ((big * period).exp_m1(), (small * period).exp_m1());
                (-(sa + sb), sa * sb)
            }
        };
        // p(z) in s = z − 1: s³ + d2 s² + d1 s + d0; with A_d the sampled chain, the error
        // polynomial of A_d − l C is s³ + l1 s² + (h l2 + h² l3 / 2) s + h² l3.
        let (d2, d1, d0) = (q1 - sigma_real, q0 - sigma_real * q1, -sigma_real * q0);
        let gain = [d2, (d1 - 0.5 * d0) / period, d0 / (period * period)];
        if !gain.iter().all(|g| g.is_finite()) {
            return Err(format!(
                "the exact observer's gains {} for a1, a2, a3 = {}, {}, {} at {} s are not finite",
                Nums(&gain),
                Num(gains.a1),
                Num(gains.a2),
                Num(gains.a3),
                Num(period)
            ));
        }
        Ok(ExactStep { period, gain })
    }

    /// The gain of the proposed law's innovation term, l2 / h: with it the sampled velocity
    /// estimate follows x̂2+ = x̂2 + h (ẍd − kv z2 − kp z1), Theorem 2's identity at the samples.
    pub fn compensator_gain(&self) -> f64 {
        self.gain[1] / self.period
    }
}

/// x̂1, x̂2, ζ̂.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EsoState<const N: usize> {
    pub position: Vector<N>,
    pub velocity: Vector<N>,
    pub unknown_input: Vector<N>,
}

impl<const N: usize> EsoState<N> {
    /// x̂1(0) = q(0), x̂2(0) = 0, ζ̂(0) = 0.
    pub fn start(q0: &Vector<N>) -> Self {
        EsoState { position: *q0, velocity: Vector::<N>::zeros(), unknown_input: Vector::<N>::zeros() }
    }

    pub fn is_finite(&self) -> bool {
        self.position.iter().chain(self.velocity.iter()).chain(self.unknown_input.iter()).all(|x| x.is_finite())
    }

    /// Σ(x1, x̂2) + M⁻¹(x1) u = M⁻¹(x1) [u − (V(x1, x̂2) x̂2 + G(x1))]: the acceleration the
    /// rigid-body model predicts under the torque u, given M(x1) factorised and the bias
    /// V(x1, x̂2) x̂2 + G(x1). Every path computes it this one way, so all agree to the bit.
    pub fn rigid_acceleration(inertia: &Cholesky<f64, Const<N>>, bias: &Vector<N>, u: &Vector<N>) -> Vector<N> {
        inertia.solve(&(u - bias))
    }

    /// The right-hand side of eq. 5 for the measured position x1, given the rigid-body
    /// acceleration under the applied torque.
    pub fn derivative_with(&self, gains: &EsoGains, x1: &Vector<N>, rigid: &Vector<N>) -> EsoState<N> {
        let y = x1 - self.position;
        EsoState {
            position: y * gains.a1 + self.velocity,
            velocity: rigid + y * gains.a2 + self.unknown_input,
            unknown_input: y * gains.a3,
        }
    }

    /// The right-hand side of eq. 5 for the measured position x1 and the applied torque u.
    pub fn derivative<A: Manipulator<N>>(
        &self,
        arm: &A,
        gains: &EsoGains,
        x1: &Vector<N>,
        u: &Vector<N>,
    ) -> Option<EsoState<N>> {
        let (m, bias) = arm.inertia_and_bias(x1, &self.velocity);
        let rigid = Self::rigid_acceleration(&m.cholesky()?, &bias, u);
        Some(self.derivative_with(gains, x1, &rigid))
    }

    /// One forward-Euler step of size h (the paper's digital observer), given the rigid-body
    /// acceleration under the applied torque.
    pub fn euler_step_with(&self, gains: &EsoGains, x1: &Vector<N>, rigid: &Vector<N>, h: f64) -> EsoState<N> {
        let d = self.derivative_with(gains, x1, rigid);
        EsoState {
            position: self.position + d.position * h,
            velocity: self.velocity + d.velocity * h,
            unknown_input: self.unknown_input + d.unknown_input * h,
        }
    }

    /// One step of the exact sampled observer ([`ExactStep`]), given the rigid-body acceleration
    /// r under the applied torque, held over the sample.
    pub fn exact_step_with(&self, step: &ExactStep, x1: &Vector<N>, rigid: &Vector<N>) -> EsoState<N> {
        let (y, h, [l1, l2, l3]) = (x1 - self.position, step.period, step.gain);
        let acceleration = rigid + self.unknown_input;
        EsoState {
            position: self.position + self.velocity * h + acceleration * (0.5 * h * h) + y * l1,
            velocity: self.velocity + acceleration * h + y * l2,
            unknown_input: self.unknown_input + y * l3,
        }
    }

    /// One forward-Euler step of size h under the applied torque u.
    pub fn euler_step<A: Manipulator<N>>(
        &self,
        arm: &A,
        gains: &EsoGains,
        x1: &Vector<N>,
        u: &Vector<N>,
        h: f64,
    ) -> Option<EsoState<N>> {
        let (m, bias) = arm.inertia_and_bias(x1, &self.velocity);
        let rigid = Self::rigid_acceleration(&m.cholesky()?, &bias, u);
        Some(self.euler_step_with(gains, x1, &rigid, h))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::arm2::TwoLinkArm;
    use crate::core::plant::{ArmState, Plant};
    use crate::core::uncertainty::{PaperFault, PaperUncertainty};

    const PAPER: [f64; 3] = [8.0, 28.0, 7.0];

    #[test]
    fn paper_gains_and_their_checks() {
        let g = EsoGains::from_gammas(PAPER, 0.01).unwrap();
        assert!((g.a1 - 800.0).abs() < 1e-9 && (g.a2 - 2.8e5).abs() < 1e-6 && (g.a3 - 7e6).abs() < 1e-3);
        assert!(EsoGains::from_gammas(PAPER, 1.0).unwrap_err().contains("epsilon"));
        assert!(EsoGains::from_gammas([1.0, 1.0, 7.0], 0.01).unwrap_err().contains("Hurwitz"));
        // The paper's 1 ms step is inside the limit, a 5 ms step is not.
        let limit = g.euler_step_limit();
        assert!(limit > 1e-3 && limit < 5e-3, "limit {limit}");
    }

    /// The closed form agrees with the eigenvalues of the companion matrix where those converge,
    /// and returns at once for gains of any finite size.
    #[test]
    fn closed_form_euler_limit_matches_the_companion_eigenvalues() {
        let eigen_limit = |g: &EsoGains| {
            let companion = nalgebra::Matrix3::new(-g.a1, 1.0, 0.0, -g.a2, 0.0, 1.0, -g.a3, 0.0, 0.0);
            companion
                .complex_eigenvalues()
                .iter()
                .map(|l| if l.re < 0.0 { -2.0 * l.re / l.norm_sqr() } else { 0.0 })
                .fold(f64::INFINITY, f64::min)
        };
        let mut checked = 0;
        for (k, gamma) in
            [PAPER, [3.0, 3.5, 1.0], [6.0, 11.0, 6.0], [1.0, 2.0, 1.5], [20.0, 5.0, 0.1], [2.0, 100.0, 1.0]]
                .iter()
                .enumerate()
        {
            let unit = EsoGains::from_gammas(*gamma, 0.5).unwrap();
            let (closed, eigen) = (unit.euler_step_limit(), eigen_limit(&unit));
            assert!((closed - eigen).abs() <= 1e-9 * eigen, "case {k}: {closed:e} vs {eigen:e}");
            // The roots scale with 1/ε, so the limit scales with ε: exactly, where the
            // eigenvalue iteration loses digits on the large gains.
            for epsilon in [0.01, 1e-4, 1e-50] {
                let limit = EsoGains::from_gammas(*gamma, epsilon).unwrap().euler_step_limit();
                assert!(
                    (limit / epsilon - closed / 0.5).abs() <= 1e-12 * closed / 0.5,
                    "case {k}, eps {epsilon:e}: {limit:e}"
                );
                checked += 1;
            }
        }
        assert_eq!(checked, 18);
        // s³ + 1e300 (s² + s + 1): a root near −1e300 and the pair of s² + s + 1, whose limit is 1 s.
        let wide = EsoGains { a1: 1e300, a2: 1e300, a3: 1e300 };
        assert!((wide.euler_step_limit() - 2e-300).abs() < 1e-312, "{:e}", wide.euler_step_limit());
        assert!(EsoGains::from_gammas([8.0, 28.0, 7.0], 1e-103).unwrap_err().contains("not positive finite"));
        // A vanishing γ3: the cubic is s (s² + 16 s + 112) up to 1e-320, limit 16/112.
        let tiny = EsoGains::from_gammas([8.0, 28.0, 1.25e-321], 0.5).unwrap();
        assert!((tiny.euler_step_limit() - 16.0 / 112.0).abs() < 1e-12, "{}", tiny.euler_step_limit());
        assert!(EsoGains::bandwidth(1e103).unwrap_err().contains("not positive finite"));
    }

    #[test]
    fn euler_limit_separates_stable_from_unstable_steps() {
        let g = EsoGains::from_gammas(PAPER, 0.01).unwrap();
        let limit = g.euler_step_limit();
        let arm = TwoLinkArm { g: 0.0, ..TwoLinkArm::PAPER };
        for (h, stable) in [(0.95 * limit, true), (1.05 * limit, false)] {
            let mut s = EsoState::start(&Vector::<2>::zeros());
            s.position[0] = 1e-3;
            for _ in 0..20_000 {
                s = s.euler_step(&arm, &g, &Vector::<2>::zeros(), &Vector::<2>::zeros(), h).unwrap();
            }
            assert_eq!(s.position.norm() < 1e-3, stable, "h = {h:e}, limit = {limit:e}");
        }
    }

    /// The exact sampled observer's error matrix has the eigenvalues e^{λh} of the sampled error
    /// modes of eq. 5, for gains from the paper's to ε = 10⁻⁵ and periods from 10 µs to 10 ms;
    /// for a short period its gains are the forward-Euler step's, h (a1, a2, a3).
    #[test]
    fn the_exact_observer_samples_the_error_modes_of_eq_5() {
        for (gamma, epsilon) in [(PAPER, 0.01), (PAPER, 1e-3), ([3.0, 3.0, 1.0], 0.02), ([20.0, 5.0, 0.1], 0.05)] {
            let gains = EsoGains::from_gammas(gamma, epsilon).unwrap();
            let continuous = nalgebra::Matrix3::new(-gains.a1, 1.0, 0.0, -gains.a2, 0.0, 1.0, -gains.a3, 0.0, 0.0)
                .complex_eigenvalues();
            for h in [1e-5, 1e-3, 1e-2] {
                let step = ExactStep::new(&gains, h).unwrap();
                let [l1, l2, l3] = step.gain;
                let sampled = nalgebra::Matrix3::new(1.0 - l1, h, h * h / 2.0, -l2, 1.0, h, -l3, 0.0, 1.0);
                // Compared by the characteristic polynomials of the matrix less the identity, in
                // s = z − 1: near-deadbeat poles coincide (a double root's eigenvalues are only
                // √ε-conditioned), and near 1 the coefficients in z would cancel.
                let sigma: Vec<_> = continuous
                    .iter()
                    .map(|l| {
                        let (a, b) = (l.re * h, l.im * h);
                        let half = (0.5 * b).sin();
                        nalgebra::Complex::new(a.exp_m1() * b.cos() - 2.0 * half * half, a.exp() * b.sin())
                    })
                    .collect();
                let expected = [
                    -(sigma[0] + sigma[1] + sigma[2]).re,
                    (sigma[0] * sigma[1] + sigma[0] * sigma[2] + sigma[1] * sigma[2]).re,
                    -(sigma[0] * sigma[1] * sigma[2]).re,
                ];
                let shifted = sampled - nalgebra::Matrix3::identity();
                let trace = shifted.trace();
                let ours = [-trace, 0.5 * (trace * trace - (shifted * shifted).trace()), -shifted.determinant()];
                for (a, b) in ours.iter().zip(expected) {
                    assert!(
                        (a - b).abs() <= 1e-9 * b.abs().max(1e-300),
                        "gamma {gamma:?} eps {epsilon} h {h}: {ours:?} vs {expected:?}"
                    );
                }
            }
            let tiny = 1e-8;
            let limit = ExactStep::new(&gains, tiny).unwrap().gain;
            for (l, a) in limit.iter().zip([gains.a1, gains.a2, gains.a3]) {
                assert!((l / tiny / a - 1.0).abs() < 1e-3, "gamma {gamma:?} eps {epsilon}: {l:e} vs h {a:e}");
            }
        }
        assert!(ExactStep::new(&EsoGains::from_gammas(PAPER, 0.01).unwrap(), 0.0).is_err());
    }

    /// Against the solution of eq. 5 as a continuous system fed the true position: on a short
    /// period the sampled observer's estimates stay within O(h) of it; and on a motion whose
    /// acceleration is held over each sample (what the exact step assumes), at ε = 0.001 and
    /// h = 1 ms, where forward Euler diverges, the estimates are exact at the samples once the
    /// error modes have decayed.
    #[test]
    fn the_exact_observer_follows_the_continuous_one_and_is_exact_for_held_accelerations() {
        let gains = EsoGains::from_gammas(PAPER, 0.01).unwrap();
        let motion = |t: f64| (0.3 * (2.0 * t).sin(), 0.6 * (2.0 * t).cos(), -1.2 * (2.0 * t).sin());
        // Continuous: RK4 at 1 µs with the position measured continuously, no torque model (the
        // acceleration is all ζ).
        let f = |x: &nalgebra::Vector3<f64>, t: f64| {
            let y = motion(t).0 - x[0];
            nalgebra::Vector3::new(gains.a1 * y + x[1], gains.a2 * y + x[2], gains.a3 * y)
        };
        let (dt, mut x, mut t) = (1e-6, nalgebra::Vector3::new(0.0, 0.0, 0.0), 0.0);
        let h = 1e-5;
        let step = ExactStep::new(&gains, h).unwrap();
        let mut sampled = EsoState::<1>::start(&Vector::<1>::zeros());
        let mut worst = 0.0f64;
        for k in 0..20_000 {
            for _ in 0..10 {
                let k1 = f(&x, t);
                let k2 = f(&(x + k1 * (dt / 2.0)), t + dt / 2.0);
                let k3 = f(&(x + k2 * (dt / 2.0)), t + dt / 2.0);
                let k4 = f(&(x + k3 * dt), t + dt);
                x += (k1 + (k2 + k3) * 2.0 + k4) * (dt / 6.0);
                t += dt;
            }
            let q = Vector::<1>::new(motion(k as f64 * h).0);
            sampled = sampled.exact_step_with(&step, &q, &Vector::<1>::zeros());
            if k > 5_000 {
                worst = worst
                    .max((sampled.velocity[0] - x[1]).abs() / 0.6)
                    .max((sampled.unknown_input[0] - x[2]).abs() / 1.2);
            }
        }
        assert!(worst < 0.05, "relative distance to the continuous observer {worst:e}");
        // A held acceleration: q̈ = a over each sample; ζ = a (no model).
        let fast = EsoGains::from_gammas(PAPER, 1e-3).unwrap();
        let h = 1e-3;
        assert!(fast.euler_step_limit() < h);
        let step = ExactStep::new(&fast, h).unwrap();
        let (mut q, mut v) = (0.1, -0.2);
        let mut exact = EsoState::<1>::start(&Vector::<1>::new(q));
        let mut euler = exact;
        for k in 0..2000 {
            let a = 2.5;
            if k > 200 {
                let (dv, dz) = (exact.velocity[0] - v, exact.unknown_input[0] - a);
                assert!(dv.abs() < 1e-9 && dz.abs() < 1e-9, "k = {k}: {dv:e}, {dz:e}");
            }
            let measured = Vector::<1>::new(q);
            exact = exact.exact_step_with(&step, &measured, &Vector::<1>::zeros());
            euler = euler.euler_step_with(&fast, &measured, &Vector::<1>::zeros(), h);
            q += v * h + 0.5 * a * h * h;
            v += a * h;
        }
        assert!(!(euler.position[0].abs() < 1e3), "forward Euler at 1 ms diverges at eps = 0.001: {:?}", euler);
    }

    /// On a plant driven by a known smooth torque, the estimates converge to the true velocity and
    /// lumped input.
    #[test]
    fn observer_converges_on_a_known_trajectory() {
        let plant =
            Plant { arm: TwoLinkArm::PAPER, uncertainty: PaperUncertainty::new(PaperFault::None), max_substep: 1e-4 };
        let gains = EsoGains::from_gammas(PAPER, 0.01).unwrap();
        let h = 1e-3;
        let mut x = ArmState { q: Vector::<2>::new(0.2, -0.1), qdot: Vector::<2>::zeros() };
        let mut eso = EsoState::start(&x.q);
        let mut worst = (0.0f64, 0.0f64);
        for k in 0..5000 {
            let t = k as f64 * h;
            // Gravity compensation plus a slow excitation keeps the arm moving but bounded.
            let tau = plant.arm.gravity(&x.q) + Vector::<2>::new(3.0 * t.sin(), 1.5 * (0.7 * t).cos()) - x.qdot * 2.0;
            if t > 2.0 {
                let zeta = plant.lumped_input(t, &x).unwrap();
                worst.0 = worst.0.max((eso.velocity - x.qdot).abs().max());
                worst.1 = worst.1.max((eso.unknown_input - zeta).abs().max());
            }
            eso = eso.euler_step(&plant.arm, &gains, &x.q, &tau, h).unwrap();
            x = plant.advance(t, h, &x, &tau).unwrap();
        }
        assert!(worst.0 < 0.02, "velocity estimate error {}", worst.0);
        assert!(worst.1 < 0.5, "unknown-input estimate error {}", worst.1);
    }
}
