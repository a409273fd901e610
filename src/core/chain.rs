//! Rigid-body dynamics of any serial chain of N revolute or prismatic joints, in Featherstone's
//! spatial algebra (Rigid Body Dynamics Algorithms, 2008): the bias torque C(q, q̇) q̇ + G(q) by
//! the recursive Newton–Euler algorithm (ch. 5) and M(q) by the composite-rigid-body algorithm
//! (ch. 6). Fixed-size, no allocation: the arm of a URDF, behind the same `Manipulator` contract
//! as the paper's closed-form 2-DOF arm.
//!
//! Spatial motion vectors are [ω; v], force vectors [n; f]; a transform X from a parent frame to a
//! child frame is [E 0; −E r̃ E], with E rotating parent coordinates into child ones and r the
//! child origin in parent coordinates.

use super::manipulator::{Manipulator, Matrix, Vector};
use nalgebra::{Matrix3, Matrix6, Rotation3, Unit, Vector3, Vector6};

/// How a joint moves its child link: about or along its axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    Revolute,
    Prismatic,
}

/// A link's mass properties: mass, centre of mass and rotational inertia about it, both in the
/// link's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    pub mass: f64,
    pub centre: Vector3<f64>,
    pub inertia: Matrix3<f64>,
}

impl MassProperties {
    /// The spatial inertia about the frame's origin (Featherstone eq. 2.63).
    pub fn spatial(&self) -> Matrix6<f64> {
        let c = self.centre.cross_matrix();
        let mut s = Matrix6::zeros();
        s.fixed_view_mut::<3, 3>(0, 0).copy_from(&(self.inertia + c * c.transpose() * self.mass));
        s.fixed_view_mut::<3, 3>(0, 3).copy_from(&(c * self.mass));
        s.fixed_view_mut::<3, 3>(3, 0).copy_from(&(c.transpose() * self.mass));
        s.fixed_view_mut::<3, 3>(3, 3).copy_from(&(Matrix3::identity() * self.mass));
        s
    }
}

/// One joint and the link it moves: where the joint sits in its parent link's frame (at q = 0),
/// its axis in its own frame, and the child link's mass properties in the child's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChainJoint {
    pub kind: JointKind,
    /// The joint frame's axes in parent coordinates (the URDF origin's rpy).
    pub rotation: Matrix3<f64>,
    /// The joint frame's origin in parent coordinates (the URDF origin's xyz).
    pub translation: Vector3<f64>,
    /// Unit axis in the joint frame.
    pub axis: Unit<Vector3<f64>>,
    pub link: MassProperties,
}

/// A serial chain from a fixed base; gravity is the acceleration of free fall in base coordinates
/// (the URDF convention: (0, 0, −9.81)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Chain<const N: usize> {
    pub joints: [ChainJoint; N],
    pub gravity: Vector3<f64>,
    /// The links' spatial inertias, precomputed from `joints`.
    inertias: [Matrix6<f64>; N],
}

fn transform(rotation_child_to_parent: &Matrix3<f64>, origin_in_parent: &Vector3<f64>) -> Matrix6<f64> {
    let e = rotation_child_to_parent.transpose();
    let mut x = Matrix6::zeros();
    x.fixed_view_mut::<3, 3>(0, 0).copy_from(&e);
    x.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-e * origin_in_parent.cross_matrix()));
    x.fixed_view_mut::<3, 3>(3, 3).copy_from(&e);
    x
}

/// v ×m (Featherstone eq. 2.31).
fn motion_cross(v: &Vector6<f64>) -> Matrix6<f64> {
    let w = Vector3::new(v[0], v[1], v[2]).cross_matrix();
    let l = Vector3::new(v[3], v[4], v[5]).cross_matrix();
    let mut x = Matrix6::zeros();
    x.fixed_view_mut::<3, 3>(0, 0).copy_from(&w);
    x.fixed_view_mut::<3, 3>(3, 0).copy_from(&l);
    x.fixed_view_mut::<3, 3>(3, 3).copy_from(&w);
    x
}

impl<const N: usize> Chain<N> {
    pub fn new(joints: [ChainJoint; N], gravity: Vector3<f64>) -> Self {
        Chain { joints, gravity, inertias: joints.map(|j| j.link.spatial()) }
    }

    /// The joint's motion subspace S (a unit twist in the child frame).
    fn subspace(&self, i: usize) -> Vector6<f64> {
        let a = self.joints[i].axis;
        match self.joints[i].kind {
            JointKind::Revolute => Vector6::new(a.x, a.y, a.z, 0.0, 0.0, 0.0),
            JointKind::Prismatic => Vector6::new(0.0, 0.0, 0.0, a.x, a.y, a.z),
        }
    }

    /// The transforms from each parent link's frame to its child's, at q.
    fn transforms(&self, q: &Vector<N>) -> [Matrix6<f64>; N] {
        std::array::from_fn(|i| {
            let j = &self.joints[i];
            match j.kind {
                JointKind::Revolute => {
                    let turned = j.rotation * Rotation3::from_axis_angle(&j.axis, q[i]).matrix();
                    transform(&turned, &j.translation)
                }
                JointKind::Prismatic => transform(&j.rotation, &(j.translation + j.rotation * j.axis.into_inner() * q[i])),
            }
        })
    }

    /// Inverse dynamics by RNEA: the torques that give q̈ at (q, q̇) under gravity.
    pub fn inverse_dynamics(&self, q: &Vector<N>, qdot: &Vector<N>, qddot: &Vector<N>) -> Vector<N> {
        let x = self.transforms(q);
        let mut forces = [Vector6::<f64>::zeros(); N];
        let (mut v, mut a) = (Vector6::zeros(), Vector6::new(0.0, 0.0, 0.0, -self.gravity.x, -self.gravity.y, -self.gravity.z));
        for i in 0..N {
            let s = self.subspace(i);
            v = x[i] * v + s * qdot[i];
            a = x[i] * a + s * qddot[i] + motion_cross(&v) * s * qdot[i];
            let momentum = self.inertias[i] * v;
            // v ×f (I v) = −(v ×m)ᵀ I v.
            forces[i] = self.inertias[i] * a - motion_cross(&v).transpose() * momentum;
        }
        let mut tau = Vector::<N>::zeros();
        for i in (0..N).rev() {
            tau[i] = self.subspace(i).dot(&forces[i]);
            if i > 0 {
                let to_parent = x[i].transpose() * forces[i];
                forces[i - 1] += to_parent;
            }
        }
        tau
    }
}

impl<const N: usize> Manipulator<N> for Chain<N> {
    /// CRBA: the composite inertias from the tip down, then H_ij = S_iᵀ (X… Ic_j) S_j.
    fn inertia(&self, q: &Vector<N>) -> Matrix<N> {
        let x = self.transforms(q);
        let mut composite = self.inertias;
        for i in (1..N).rev() {
            let folded = x[i].transpose() * composite[i] * x[i];
            composite[i - 1] += folded;
        }
        let mut m = Matrix::<N>::zeros();
        for i in 0..N {
            let mut f = composite[i] * self.subspace(i);
            m[(i, i)] = self.subspace(i).dot(&f);
            let mut j = i;
            while j > 0 {
                f = x[j].transpose() * f;
                j -= 1;
                m[(i, j)] = f.dot(&self.subspace(j));
                m[(j, i)] = m[(i, j)];
            }
        }
        m
    }

    fn coriolis(&self, q: &Vector<N>, qdot: &Vector<N>) -> Vector<N> {
        self.bias(q, qdot) - self.gravity(q)
    }

    fn gravity(&self, q: &Vector<N>) -> Vector<N> {
        self.inverse_dynamics(q, &Vector::<N>::zeros(), &Vector::<N>::zeros())
    }

    fn bias(&self, q: &Vector<N>, qdot: &Vector<N>) -> Vector<N> {
        self.inverse_dynamics(q, qdot, &Vector::<N>::zeros())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::arm2::TwoLinkArm;

    /// The paper's arm as a chain: links along x, joints about −y, so that q = 0 is horizontal,
    /// positive q lifts the arm against gravity along −z, and joint 2 sits at l1 on link 1.
    pub fn paper_arm_as_chain(arm: &TwoLinkArm) -> Chain<2> {
        let axis = Unit::new_normalize(Vector3::new(0.0, -1.0, 0.0));
        let link = |m: f64, r: f64, i: f64| MassProperties { mass: m, centre: Vector3::new(r, 0.0, 0.0), inertia: Matrix3::from_diagonal(&Vector3::new(i, i, i)) };
        Chain::new(
            [
                ChainJoint { kind: JointKind::Revolute, rotation: Matrix3::identity(), translation: Vector3::zeros(), axis, link: link(arm.m1, arm.r1, arm.i1) },
                ChainJoint { kind: JointKind::Revolute, rotation: Matrix3::identity(), translation: Vector3::new(arm.l1, 0.0, 0.0), axis, link: link(arm.m2, arm.r2, arm.i2) },
            ],
            Vector3::new(0.0, 0.0, -arm.g),
        )
    }

    #[test]
    fn the_chain_of_the_papers_arm_equals_its_closed_form() {
        let arm = TwoLinkArm::PAPER;
        let chain = paper_arm_as_chain(&arm);
        for k in 0..1000 {
            let s = k as f64;
            let q = Vector::<2>::new((0.37 * s).sin() * 3.0, (0.91 * s + 0.2).cos() * 3.0);
            let qd = Vector::<2>::new((1.3 * s).cos() * 4.0, (0.57 * s).sin() * 5.0);
            let scale = 1.0 + arm.inertia(&q).abs().max();
            assert!((chain.inertia(&q) - arm.inertia(&q)).abs().max() <= 1e-12 * scale, "M at {q:?}");
            let bias = arm.coriolis(&q, &qd) + arm.gravity(&q);
            assert!((chain.bias(&q, &qd) - bias).abs().max() <= 1e-12 * (1.0 + bias.abs().max()), "bias at {q:?}, {qd:?}");
            assert!((chain.gravity(&q) - arm.gravity(&q)).abs().max() <= 1e-12 * (1.0 + arm.gravity(&q).abs().max()));
        }
    }

    /// A prismatic joint carrying a mass: M is the mass, the bias its weight along the axis.
    #[test]
    fn a_vertical_prismatic_joint_lifts_its_weight() {
        let link = MassProperties { mass: 2.0, centre: Vector3::new(0.1, 0.0, 0.0), inertia: Matrix3::identity() * 0.01 };
        let up = Unit::new_normalize(Vector3::new(0.0, 0.0, 1.0));
        let chain = Chain::new([ChainJoint { kind: JointKind::Prismatic, rotation: Matrix3::identity(), translation: Vector3::zeros(), axis: up, link }], Vector3::new(0.0, 0.0, -9.81));
        let q = Vector::<1>::new(0.3);
        assert!((chain.inertia(&q)[(0, 0)] - 2.0).abs() < 1e-12);
        assert!((chain.bias(&q, &Vector::<1>::new(1.5))[0] - 2.0 * 9.81).abs() < 1e-12);
    }
}
