//! The rigid-body model of a serial manipulator, M(q) q̈ + C(q, q̇) q̇ + G(q) = τ (eq. 1).

use nalgebra::{SMatrix, SVector};

pub type Vector<const N: usize> = SVector<f64, N>;
pub type Matrix<const N: usize> = SMatrix<f64, N, N>;

/// What the observer, the control laws and the plant need to know of an arm with `N` joints.
pub trait Manipulator<const N: usize> {
    /// The inertia matrix M(q): symmetric positive definite.
    fn inertia(&self, q: &Vector<N>) -> Matrix<N>;
    /// The Coriolis/centripetal torque V(q, q̇) q̇ = C(q, q̇) q̇.
    fn coriolis(&self, q: &Vector<N>, qdot: &Vector<N>) -> Vector<N>;
    /// The gravity torque G(q).
    fn gravity(&self, q: &Vector<N>) -> Vector<N>;

    /// The bias torque V(q, q̇) q̇ + G(q): what holds the arm at (q, q̇) with q̈ = 0.
    fn bias(&self, q: &Vector<N>, qdot: &Vector<N>) -> Vector<N> {
        self.coriolis(q, qdot) + self.gravity(q)
    }

    /// M(q) and the bias V(q, q̇) q̇ + G(q) at once: what a control law and the observer need at
    /// each sample (eqs. 5, 16). An arm whose terms share work (the trigonometry of q) overrides
    /// this; the result must equal `(self.inertia(q), self.bias(q, qdot))` bit for bit.
    fn inertia_and_bias(&self, q: &Vector<N>, qdot: &Vector<N>) -> (Matrix<N>, Vector<N>) {
        (self.inertia(q), self.bias(q, qdot))
    }

    /// M(q)⁻¹ rhs, by Cholesky factorisation (no inverse is formed). `None` when M(q) is not
    /// positive definite, which a physical parameter set never produces.
    fn solve_inertia(&self, q: &Vector<N>, rhs: &Vector<N>) -> Option<Vector<N>> {
        self.inertia(q).cholesky().map(|c| c.solve(rhs))
    }
}
