//! The exponential Runge–Kutta step of the plant: Cox & Matthews' ETDRK4 (J. Comput. Phys. 176,
//! 2002, 430–455) for q̇ = v, v̇ = −M⁻¹D v + n(q, v), in which the viscous flow with M frozen at
//! the step's start is integrated exactly and only the remainder n is sampled, at four stages.
//! The kinematics q̇ = v belong to that exact linear flow too, so that the position integrates
//! a velocity that decays within a fraction of the step exactly. However stiff the damping
//! (tested to h·D/m = 10⁴: 10⁴ N·m·s/rad on 10⁻³ kg·m² at 1 ms), the step stays stable and a
//! decaying mode decays as it should; for any damping, zero included, it is of fourth order.

use super::arm_state::ArmState;
use super::manipulator::{Matrix, Vector};
use super::phi::phi;
use super::spd::{symmetric_eigen, unit, Cholesky};

/// The viscous flow v̇ = −M⁻¹D v in its modes: M⁻¹D = P Λ P⁻¹ with Λ = diag(rates) ≥ 0. With
/// M = L Lᵀ, L⁻¹ D L⁻ᵀ = U Λ Uᵀ is symmetric, so P = L⁻ᵀ U and P⁻¹ = Uᵀ Lᵀ, and the rates are
/// real and non-negative for any non-negative D.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampingModes<const N: usize> {
    pub basis: Matrix<N>,
    pub inverse: Matrix<N>,
    pub rates: Vector<N>,
}

impl<const N: usize> DampingModes<N> {
    /// No damping: every mode at rate 0 in the joint coordinates themselves.
    pub fn undamped() -> Self {
        DampingModes { basis: Matrix::<N>::identity(), inverse: Matrix::<N>::identity(), rates: Vector::<N>::zeros() }
    }

    /// The modes of M⁻¹D for the factor of M and the diagonal D ≥ 0.
    pub fn new(inertia: &Cholesky<N>, damping: &Vector<N>) -> Self {
        if damping.iter().all(|&d| d == 0.0) {
            return Self::undamped();
        }
        // B = L⁻¹ D^½ column by column; L⁻¹ D L⁻ᵀ = B Bᵀ is symmetric by construction.
        let mut b = Matrix::<N>::zeros();
        for k in 0..N {
            if damping[k] > 0.0 {
                let column = inertia.forward(&unit(k, damping[k].sqrt()));
                b.set_column(k, &column);
            }
        }
        let (rates, u) = symmetric_eigen(&(b * b.transpose()));
        let mut basis = Matrix::<N>::zeros();
        for k in 0..N {
            basis.set_column(k, &inertia.backward(&u.column(k).into_owned()));
        }
        // Rounding can leave a zero rate at −1e-30; a mode never grows.
        DampingModes { basis, inverse: u.transpose() * inertia.l.transpose(), rates: rates.map(|r| r.max(0.0)) }
    }

    /// M⁻¹D v from v's modal coordinates P⁻¹ v, without forming D v (which may be huge where
    /// λ·(P⁻¹v) is not).
    pub fn damping_acceleration(&self, modal_velocity: &Vector<N>) -> Vector<N> {
        self.basis * self.rates.component_mul(modal_velocity)
    }
}

/// φ_0 … φ_4 of −θλ per mode, and φ_0 … φ_2 of −θλ/2: what one ETDRK4 step of size θ needs.
struct PhiTable<const N: usize> {
    half: [Vector<N>; 3],
    full: [Vector<N>; 5],
}

impl<const N: usize> PhiTable<N> {
    fn new(rates: &Vector<N>, theta: f64) -> Self {
        let mut half = [Vector::<N>::zeros(); 3];
        let mut full = [Vector::<N>::zeros(); 5];
        for j in 0..N {
            let (h, f) = (phi(-0.5 * theta * rates[j]), phi(-theta * rates[j]));
            for k in 0..5 {
                full[k][j] = f[k];
            }
            for k in 0..3 {
                half[k][j] = h[k];
            }
        }
        PhiTable { half, full }
    }
}

/// What a stage hands to the remainder: the stage's time as a fraction of the step, its state,
/// and its velocity in modal coordinates.
pub struct Stage<'a, const N: usize> {
    pub fraction: f64,
    pub state: &'a ArmState<N>,
    pub modal_velocity: &'a Vector<N>,
}

/// One ETDRK4 step of size θ from `start` with the modes of the step's start. `remainder_start`
/// is n at `start`; `remainder(stage)` evaluates n (a joint acceleration) at the three later
/// stages. Each step costs three calls of `remainder` beyond the one at the start, which a
/// caller reuses across steps of different θ from the same start.
pub fn etdrk4<const N: usize, E>(
    modes: &DampingModes<N>,
    start: &ArmState<N>,
    remainder_start: &Vector<N>,
    theta: f64,
    mut remainder: impl FnMut(Stage<N>) -> Result<Vector<N>, E>,
) -> Result<ArmState<N>, E> {
    let phi = PhiTable::new(&modes.rates, theta);
    let (p, p_inv) = (&modes.basis, &modes.inverse);
    let h2 = 0.5 * theta;
    let v0 = p_inv * start.qdot;
    let n_u = p_inv * remainder_start;
    // From (q, ṽ) over θ/2 under the modal forcing ñ: e^{L θ/2} (q, ṽ) + θ/2 φ_1(L θ/2) (0, ñ),
    // L = [[0, P], [0, −Λ]] in these coordinates.
    let half_step = |q: &Vector<N>, v: &Vector<N>, forcing: &Vector<N>| {
        let modal_v = phi.half[0].component_mul(v) + phi.half[1].component_mul(forcing) * h2;
        let moved = phi.half[1].component_mul(v) * h2 + phi.half[2].component_mul(forcing) * (h2 * h2);
        (ArmState { q: q + p * moved, qdot: p * modal_v }, modal_v)
    };
    let mut stage = |fraction: f64, state: &ArmState<N>, modal_velocity: &Vector<N>| -> Result<Vector<N>, E> {
        Ok(p_inv * remainder(Stage { fraction, state, modal_velocity })?)
    };
    let (a, v_a) = half_step(&start.q, &v0, &n_u);
    let n_a = stage(0.5, &a, &v_a)?;
    let (b, v_b) = half_step(&start.q, &v0, &n_a);
    let n_b = stage(0.5, &b, &v_b)?;
    let (c, v_c) = half_step(&a.q, &v_a, &(n_b * 2.0 - n_u));
    let n_c = stage(1.0, &c, &v_c)?;
    // u₁ = e^{Lθ} u + θ [(φ1 − 3φ2 + 4φ3) ñ_u + (2φ2 − 4φ3)(ñ_a + ñ_b) + (4φ3 − φ2) ñ_c] (Cox &
    // Matthews eq. 26); the position row carries each φ_k one index up.
    let f = &phi.full;
    let n_ab = n_a + n_b;
    let weigh = |k: usize| f[k] - f[k + 1] * 3.0 + f[k + 2] * 4.0;
    let middle = |k: usize| (f[k + 1] - f[k + 2] * 2.0) * 2.0;
    let last = |k: usize| f[k + 2] * 4.0 - f[k + 1];
    let forcing =
        |k: usize| weigh(k).component_mul(&n_u) + middle(k).component_mul(&n_ab) + last(k).component_mul(&n_c);
    let modal_v = f[0].component_mul(&v0) + forcing(1) * theta;
    let moved = f[1].component_mul(&v0) * theta + forcing(2) * (theta * theta);
    Ok(ArmState { q: start.q + p * moved, qdot: p * modal_v })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::convert::Infallible;

    fn modes_of(m: &Matrix<3>, d: &Vector<3>) -> DampingModes<3> {
        DampingModes::new(&Cholesky::new(m).unwrap(), d)
    }

    #[test]
    fn the_modes_diagonalise_m_inverse_d() {
        let m = Matrix::<3>::new(2.0, 0.3, 0.01, 0.3, 0.05, 0.001, 0.01, 0.001, 1e-3);
        for d in [Vector::<3>::new(1.0, 0.0, 2.0), Vector::<3>::new(0.0, 0.0, 1e4), Vector::<3>::new(1e-3, 5.0, 0.5)] {
            let modes = modes_of(&m, &d);
            let a = m.try_inverse().unwrap() * Matrix::<3>::from_diagonal(&d);
            let rebuilt = modes.basis * Matrix::<3>::from_diagonal(&modes.rates) * modes.inverse;
            assert!((rebuilt - a).abs().max() <= 1e-12 * a.abs().max(), "{rebuilt} vs {a}");
            assert!((modes.basis * modes.inverse - Matrix::<3>::identity()).abs().max() < 1e-12);
            let v = Vector::<3>::new(0.3, -1.0, 2.0);
            assert!(
                (modes.damping_acceleration(&(modes.inverse * v)) - a * v).abs().max() <= 1e-12 * (a * v).abs().max()
            );
        }
        assert_eq!(modes_of(&m, &Vector::<3>::zeros()), DampingModes::undamped());
    }

    /// v̇ = −λ v + c on one mode (M = 1, D = λ), n = c constant: exact whatever λθ.
    #[test]
    fn a_linear_damped_joint_under_constant_torque_is_exact() {
        for (lambda, theta) in [(0.0, 0.3), (0.5, 1.0), (30.0, 1e-3), (1e4, 1e-3), (1e7, 1e-3)] {
            let modes = DampingModes::new(&Cholesky::new(&Matrix::<1>::new(1.0)).unwrap(), &Vector::<1>::new(lambda));
            let (c, v0, q0) = (3.0, -2.0, 0.25);
            let start = ArmState { q: Vector::<1>::new(q0), qdot: Vector::<1>::new(v0) };
            let force = Vector::<1>::new(c);
            let end = etdrk4(&modes, &start, &force, theta, |_| Ok::<_, Infallible>(force)).unwrap();
            let (v, q) = if lambda == 0.0 {
                (v0 + c * theta, q0 + v0 * theta + 0.5 * c * theta * theta)
            } else {
                // The settled velocity c/λ plus the decaying rest.
                let (settled, gone) = (c / lambda, -(-lambda * theta).exp_m1());
                (settled + (v0 - settled) * (1.0 - gone), q0 + settled * theta + (v0 - settled) * gone / lambda)
            };
            assert!((end.qdot[0] - v).abs() <= 1e-13 * (v.abs() + v0.abs()), "λ = {lambda}: v {} vs {v}", end.qdot[0]);
            assert!((end.q[0] - q).abs() <= 1e-13 * (q.abs() + 1.0), "λ = {lambda}: q {} vs {q}", end.q[0]);
        }
    }

    /// Fourth order with damping from none to stiff: halving θ divides the error by about 16.
    #[test]
    fn the_step_is_of_fourth_order() {
        for damping in [0.0, 2.0, 20.0, 50.0] {
            // A pendulum on a second joint, with a state-dependent "inertia" coupling via n.
            let m = Matrix::<2>::new(1.0, 0.2, 0.2, 0.5);
            let modes = DampingModes::new(&Cholesky::new(&m).unwrap(), &Vector::<2>::new(damping, 0.5 * damping));
            let a = m.try_inverse().unwrap() * Matrix::<2>::from_diagonal(&Vector::<2>::new(damping, 0.5 * damping));
            // n = the full acceleration + M⁻¹D v: what remains beside the frozen viscous flow.
            let n = |x: &ArmState<2>| {
                Vector::<2>::new(-3.0 * x.q[0].sin() + x.qdot[1] * x.qdot[1], -x.q[1] + 0.5 * x.q[0] * x.qdot[0])
            };
            let run = |steps: usize| {
                let (h, mut x) =
                    (0.4 / steps as f64, ArmState { q: Vector::<2>::new(0.4, -0.2), qdot: Vector::<2>::new(1.0, 0.5) });
                for _ in 0..steps {
                    x = etdrk4(&modes, &x, &n(&x), h, |s| Ok::<_, Infallible>(n(s.state))).unwrap();
                }
                x
            };
            // The frozen flow is exact here (constant M), so the reference is the same ODE
            // finely integrated: q̈ = n − A q̇.
            let mut reference = ArmState { q: Vector::<2>::new(0.4, -0.2), qdot: Vector::<2>::new(1.0, 0.5) };
            let fine = 20_000;
            let h = 0.4 / fine as f64;
            let f = |x: &ArmState<2>| ArmState { q: x.qdot, qdot: n(x) - a * x.qdot };
            let plus =
                |x: &ArmState<2>, k: &ArmState<2>, s: f64| ArmState { q: x.q + k.q * s, qdot: x.qdot + k.qdot * s };
            for _ in 0..fine {
                let k1 = f(&reference);
                let k2 = f(&plus(&reference, &k1, h / 2.0));
                let k3 = f(&plus(&reference, &k2, h / 2.0));
                let k4 = f(&plus(&reference, &k3, h));
                reference = ArmState {
                    q: reference.q + (k1.q + (k2.q + k3.q) * 2.0 + k4.q) * (h / 6.0),
                    qdot: reference.qdot + (k1.qdot + (k2.qdot + k3.qdot) * 2.0 + k4.qdot) * (h / 6.0),
                };
            }
            let error = |x: ArmState<2>| (x.q - reference.q).abs().max().max((x.qdot - reference.qdot).abs().max());
            let (coarse, finer) = (error(run(32)), error(run(64)));
            let ratio = coarse / finer;
            assert!((12.0..22.0).contains(&ratio), "damping {damping}: errors {coarse:e}, {finer:e}, ratio {ratio}");
        }
    }
}
