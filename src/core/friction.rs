//! Joint friction in the controller's nominal model (docs/equations.md §11): per joint a viscous
//! b and a Coulomb level Fc, regularised so that the law and the observer can evaluate it at the
//! velocity estimate,
//!
//!   F̂(v) = b v + Fc tanh(v / w),
//!
//! and the sampled inertia M_h that the law and the observer use with it: the torque held over
//! one sample that changes the velocity of the nominal damped arm M v̇ + B v = u by h a is M_h a,
//!
//!   M_h = M φ1(−M⁻¹B h)⁻¹,   M_h⁻¹ = φ1(−M⁻¹B h) M⁻¹,   φ1(z) = (e^z − 1)/z,
//!
//! which is M where B = 0 and tends to B h where the damping acts within a fraction of the
//! sample (a velocity servo).

use super::exponential::DampingModes;
use super::manipulator::{Matrix, Vector};
use super::num::{Num, Nums};
use super::spd::Cholesky;

/// The tanh width the robot controllers use by default, in rad/s (m/s on a prismatic joint): at
/// 10⁻³ the model's Coulomb torque reaches 76 % of Fc at 1 mrad/s, so that a joint reversing
/// under a reference of a few rad/s² crosses the band within a few samples; at 0.1 rad/s the
/// model under-compensates the friction for 0.1 s around every reversal and the joint sticks
/// (issue 22: 4.5e-3 to 3.6e-2 rad).
pub const DEFAULT_WIDTH: f64 = 1e-3;

/// b and Fc per joint and the tanh width w: the friction the controller knows of its arm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NominalFriction<const N: usize> {
    /// b ≥ 0 in N·m·s/rad (N·s/m on a prismatic joint).
    pub viscous: Vector<N>,
    /// Fc ≥ 0 in N·m (N).
    pub coulomb: Vector<N>,
    /// w > 0 in rad/s (m/s).
    pub width: f64,
}

impl<const N: usize> NominalFriction<N> {
    /// No friction in the model: the paper's controller (its plant's friction is unknown to it by
    /// design). A controller with it computes exactly what it computed before friction existed.
    pub fn none() -> Self {
        NominalFriction { viscous: Vector::<N>::zeros(), coulomb: Vector::<N>::zeros(), width: DEFAULT_WIDTH }
    }

    /// b and Fc as given (non-negative, finite) and w > 0.
    pub fn new(viscous: Vector<N>, coulomb: Vector<N>, width: f64) -> Result<Self, String> {
        let bad = |v: &Vector<N>| v.iter().any(|x| !(x.is_finite() && *x >= 0.0));
        if bad(&viscous) || bad(&coulomb) {
            return Err(format!(
                "the friction model's viscous {} and Coulomb {} coefficients must be non-negative and finite",
                Nums(viscous.as_slice()),
                Nums(coulomb.as_slice())
            ));
        }
        if !(width > 0.0 && width.is_finite()) {
            return Err(format!("the friction model's tanh width {} must be positive and finite", Num(width)));
        }
        Ok(NominalFriction { viscous, coulomb, width })
    }

    /// Whether the model has no friction at all: then the controller takes the paper's path.
    pub fn is_none(&self) -> bool {
        self.viscous.iter().chain(self.coulomb.iter()).all(|&c| c == 0.0)
    }

    /// F̂(v) = b v + Fc tanh(v / w).
    pub fn torque(&self, velocity: &Vector<N>) -> Vector<N> {
        Vector::<N>::from_fn(|i, _| self.viscous[i] * velocity[i] + self.coulomb[i] * (velocity[i] / self.width).tanh())
    }

    /// b v + Fc sign(v), sign(0) = 0: the friction a joint of the URDF feels while it slides,
    /// what the regularised model tends to away from rest.
    pub fn kinetic(&self, velocity: &Vector<N>) -> Vector<N> {
        Vector::<N>::from_fn(|i, _| {
            let v = velocity[i];
            let sign = if v > 0.0 {
                1.0
            } else if v < 0.0 {
                -1.0
            } else {
                0.0
            };
            self.viscous[i] * v + self.coulomb[i] * sign
        })
    }

    /// dF̂/dv = b + (Fc / w) (1 − tanh²(v / w)) per joint: the damping the model acts with at v.
    pub fn slope(&self, velocity: &Vector<N>) -> Vector<N> {
        Vector::<N>::from_fn(|i, _| {
            let t = (velocity[i] / self.width).tanh();
            self.viscous[i] + self.coulomb[i] / self.width * (1.0 - t * t)
        })
    }

    /// This model with b and Fc multiplied by `scale` (a plant whose friction is off by a factor).
    pub fn scaled(&self, scale: f64) -> Self {
        NominalFriction { viscous: self.viscous * scale, coulomb: self.coulomb * scale, width: self.width }
    }
}

/// ψ(z) = z / (1 − e^{−z}) = 1/φ1(−z) for z ≥ 0: 1 at 0, 1 + z/2 near it, z for a large z.
pub fn psi(z: f64) -> f64 {
    if z < 1e-8 {
        1.0 + 0.5 * z
    } else {
        z / -(-z).exp_m1()
    }
}

/// M_h and M_h⁻¹ at one pose, from the factor of M(q), the viscous B and the sample period.
/// Over one sample with the torque held, M v̇ = u − B v changes v by h M_h⁻¹ (u − B v₀) exactly
/// (docs/equations.md §11); M_h is symmetric positive definite, ≥ M.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampledInertia<const N: usize> {
    inertia: Matrix<N>,
    factor: Cholesky<N>,
    modes: DampingModes<N>,
    /// ψ(λ_j h) per damping mode.
    gain: Vector<N>,
    /// φ1(−λ_j h) = 1/ψ per mode.
    response: Vector<N>,
}

impl<const N: usize> SampledInertia<N> {
    /// `None` if M is not positive definite.
    pub fn new(inertia: &Matrix<N>, viscous: &Vector<N>, period: f64) -> Option<Self> {
        let factor = Cholesky::new(inertia)?;
        let modes = DampingModes::new(&factor, viscous);
        let gain = modes.rates.map(|rate| psi(rate * period));
        Some(SampledInertia { inertia: *inertia, factor, modes, gain, response: gain.map(|g| 1.0 / g) })
    }

    /// M_h a = M P diag(ψ) P⁻¹ a.
    pub fn times(&self, a: &Vector<N>) -> Vector<N> {
        self.inertia * (self.modes.basis * self.gain.component_mul(&(self.modes.inverse * a)))
    }

    /// M_h⁻¹ u = P diag(φ1) P⁻¹ M⁻¹ u.
    pub fn solve(&self, u: &Vector<N>) -> Vector<N> {
        self.modes.basis * self.response.component_mul(&(self.modes.inverse * self.factor.solve(u)))
    }

    /// The largest rate λ of M⁻¹B here, in 1/s.
    pub fn fastest_rate(&self) -> f64 {
        self.modes.rates.max()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plant_velocity_after(m: &Matrix<2>, b: &Vector<2>, u: &Vector<2>, h: f64) -> Vector<2> {
        // M v̇ = u − B v from rest by RK4 on 20 000 substeps: the reference for M_h.
        let n = 20_000;
        let dt = h / n as f64;
        let f = |v: &Vector<2>| m.cholesky().unwrap().solve(&(u - b.component_mul(v)));
        let mut v = Vector::<2>::zeros();
        for _ in 0..n {
            let k1 = f(&v);
            let k2 = f(&(v + k1 * (dt / 2.0)));
            let k3 = f(&(v + k2 * (dt / 2.0)));
            let k4 = f(&(v + k3 * dt));
            v += (k1 + (k2 + k3) * 2.0 + k4) * (dt / 6.0);
        }
        v
    }

    #[test]
    fn the_sampled_inertia_is_the_torque_that_gives_the_velocity_change_over_a_sample() {
        let m = Matrix::<2>::new(2.0, 0.3, 0.3, 0.05);
        let h = 1e-3;
        for b in [Vector::<2>::zeros(), Vector::<2>::new(0.5, 0.02), Vector::<2>::new(30.0, 5.0)] {
            let s = SampledInertia::new(&m, &b, h).unwrap();
            let a = Vector::<2>::new(3.0, -7.0);
            let u = s.times(&a);
            let v = plant_velocity_after(&m, &b, &u, h);
            assert!((v - a * h).abs().max() < 1e-9 * (a * h).abs().max(), "b = {b}: {v} vs {}", a * h);
            assert!((s.solve(&u) - a).abs().max() < 1e-9 * a.abs().max());
            // Symmetric and at least M.
            let mh = Matrix::<2>::from_columns(&[s.times(&Vector::<2>::x()), s.times(&Vector::<2>::y())]);
            assert!((mh - mh.transpose()).abs().max() < 1e-9 * mh.abs().max());
            assert!((mh - m).symmetric_eigenvalues().min() > -1e-12);
        }
        // Without damping it is M itself, to rounding.
        let s = SampledInertia::new(&m, &Vector::<2>::zeros(), h).unwrap();
        assert_eq!(s.times(&Vector::<2>::new(1.0, 2.0)), m * Vector::<2>::new(1.0, 2.0));
        // A velocity servo: b h / m = 1000 on joint 2, M_h ≈ B h there.
        let servo =
            SampledInertia::new(&Matrix::<2>::new(1.0, 0.0, 0.0, 1e-4), &Vector::<2>::new(0.0, 100.0), h).unwrap();
        let mh22 = servo.times(&Vector::<2>::y())[1];
        assert!((mh22 / (100.0 * h) - 1.0).abs() < 2e-3, "{mh22}");
        assert!((servo.fastest_rate() - 1e6).abs() < 1e-6 * 1e6);
    }

    #[test]
    fn the_model_torque_is_viscous_plus_regularised_coulomb() {
        let f = NominalFriction::new(Vector::<2>::new(2.0, 0.0), Vector::<2>::new(1.0, 3.0), 1e-3).unwrap();
        let v = Vector::<2>::new(0.5, -1e-3);
        let t = f.torque(&v);
        assert!((t[0] - (1.0 + 1.0 * (500.0f64).tanh())).abs() < 1e-15);
        assert!((t[1] - 3.0 * (-1.0f64).tanh()).abs() < 1e-15);
        // The slope is the derivative.
        let d = 1e-9;
        let numeric = (f.torque(&(v + Vector::<2>::repeat(d))) - f.torque(&(v - Vector::<2>::repeat(d)))) / (2.0 * d);
        assert!((numeric - f.slope(&v)).abs().max() < 1e-4 * f.slope(&v).abs().max());
        assert!(NominalFriction::<2>::none().is_none() && !f.is_none());
        assert!(NominalFriction::new(Vector::<2>::new(-1.0, 0.0), Vector::<2>::zeros(), 1e-3)
            .unwrap_err()
            .contains("viscous"));
        assert!(NominalFriction::new(Vector::<2>::zeros(), Vector::<2>::zeros(), 0.0).unwrap_err().contains("width"));
        assert!(
            (psi(0.0) - 1.0).abs() < 1e-15
                && (psi(1e3) - 1e3).abs() < 1e-9
                && (psi(1e-3) - (1.0 + 5e-4 + 1e-6 / 12.0)).abs() < 1e-12
        );
    }
}
