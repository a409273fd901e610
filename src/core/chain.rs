//! Rigid-body dynamics of any serial chain of N revolute or prismatic joints, in Featherstone's
//! spatial algebra (Rigid Body Dynamics Algorithms, 2008): the bias torque C(q, q̇) q̇ + G(q) by
//! the recursive Newton–Euler algorithm (ch. 5, Table 5.1) and M(q) by the composite-rigid-body
//! algorithm (ch. 6, Table 6.2). Fixed-size, no allocation: the arm of a URDF, behind the same
//! `Manipulator` contract as the paper's closed-form 2-DOF arm.
//!
//! Spatial motion vectors are [ω; v], force vectors [n; f]; a transform X from a parent frame to a
//! child frame is [E 0; −E r̃ E], with E rotating parent coordinates into child ones and r the
//! child origin in parent coordinates. No 6×6 matrix is formed: transforms are kept as (E, r) and
//! inertias as (m, h, Ī) (Featherstone §2.8–2.13), and each link's frame is turned, once, so that
//! its joint moves about or along z, which makes the motion subspace S a unit vector.

use super::manipulator::{Manipulator, Matrix, Vector};
use nalgebra::{Matrix3, Matrix6, Unit, Vector3};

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

/// A rigid body's spatial inertia about its frame's origin: mass m, first moment h = m c and
/// rotational inertia Ī = I_c + m c̃ c̃ᵀ about the origin (Featherstone eq. 2.63, as rbi(m, h, Ī)).
#[derive(Debug, Clone, Copy, PartialEq)]
struct BodyInertia {
    mass: f64,
    first_moment: Vector3<f64>,
    rotational: Matrix3<f64>,
}

/// A spatial motion vector [ω; v].
#[derive(Debug, Clone, Copy, PartialEq)]
struct Motion {
    angular: Vector3<f64>,
    linear: Vector3<f64>,
}

/// A spatial force vector [n; f].
#[derive(Debug, Clone, Copy, PartialEq)]
struct Force {
    moment: Vector3<f64>,
    force: Vector3<f64>,
}

/// X = plx(E, r): from a parent frame to a child frame.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Transform {
    rotation: Matrix3<f64>,
    translation: Vector3<f64>,
}

impl BodyInertia {
    fn of(link: &MassProperties, frame: &Matrix3<f64>) -> BodyInertia {
        // In the turned frame: c' = Aᵀ c, I' = Aᵀ I A for the frame's axes A.
        let centre = frame.tr_mul(&link.centre);
        let c = centre.cross_matrix();
        let about_centre = frame.tr_mul(&(link.inertia * frame));
        BodyInertia {
            mass: link.mass,
            first_moment: centre * link.mass,
            rotational: about_centre + c * c.transpose() * link.mass,
        }
    }

    /// I v = [Ī ω + h × v; m v − h × ω].
    fn times(&self, v: &Motion) -> Force {
        let h = &self.first_moment;
        Force {
            moment: self.rotational * v.angular + h.cross(&v.linear),
            force: v.linear * self.mass - h.cross(&v.angular),
        }
    }

    /// I S for a joint that moves about (revolute) or along (prismatic) z: one column of I.
    fn times_subspace(&self, kind: JointKind) -> Force {
        let h = &self.first_moment;
        match kind {
            // [Ī ẑ; −h × ẑ]
            JointKind::Revolute => {
                Force { moment: self.rotational.column(2).into_owned(), force: Vector3::new(-h.y, h.x, 0.0) }
            }
            // [h × ẑ; m ẑ]
            JointKind::Prismatic => {
                Force { moment: Vector3::new(h.y, -h.x, 0.0), force: Vector3::new(0.0, 0.0, self.mass) }
            }
        }
    }

    /// Xᵀ I X: this child body's inertia in its parent's frame. With h' = Eᵀ h:
    /// rbi(m, h' + m r, Eᵀ Ī E − r̃ h̃' − (h' + m r)~ r̃) (Featherstone Table 2.8). The skew
    /// products, by ũ ṽ = v uᵀ − (u·v) 1 and u = h' + m r / 2, are u rᵀ + r uᵀ − 2 (r·u) 1; the
    /// result is symmetric, so only its upper triangle is computed.
    #[inline]
    fn to_parent(self, x: &Transform) -> BodyInertia {
        let (e, r, m) = (&x.rotation, &x.translation, self.mass);
        let h = e.tr_mul(&self.first_moment);
        let u = h + r * (0.5 * m);
        let diagonal = 2.0 * r.dot(&u);
        let t = self.rotational * e;
        // (Eᵀ Ī E)_ij = E_iᵀ T_j over columns.
        let entry = |i: usize, j: usize| e.column(i).dot(&t.column(j)) - (u[i] * r[j] + r[i] * u[j]);
        let (a01, a02, a12) = (entry(0, 1), entry(0, 2), entry(1, 2));
        let (a00, a11, a22) = (entry(0, 0) + diagonal, entry(1, 1) + diagonal, entry(2, 2) + diagonal);
        BodyInertia {
            mass: m,
            first_moment: h + r * m,
            rotational: Matrix3::new(a00, a01, a02, a01, a11, a12, a02, a12, a22),
        }
    }

    fn add(&mut self, other: &BodyInertia) {
        self.mass += other.mass;
        self.first_moment += other.first_moment;
        self.rotational += other.rotational;
    }
}

impl Motion {
    const ZERO: Motion = Motion { angular: Vector3::new(0.0, 0.0, 0.0), linear: Vector3::new(0.0, 0.0, 0.0) };

    /// This motion plus S ṡ for a joint about or along z.
    fn plus_joint(&self, kind: JointKind, rate: f64) -> Motion {
        let mut m = *self;
        match kind {
            JointKind::Revolute => m.angular.z += rate,
            JointKind::Prismatic => m.linear.z += rate,
        }
        m
    }

    /// v ×m (S q̇) for a joint about or along z (Featherstone eq. 2.31 with S = ẑ).
    fn cross_joint(&self, kind: JointKind, rate: f64) -> Motion {
        // u × ẑ = (u_y, −u_x, 0).
        let times_z = |u: &Vector3<f64>| Vector3::new(u.y * rate, -u.x * rate, 0.0);
        match kind {
            JointKind::Revolute => Motion { angular: times_z(&self.angular), linear: times_z(&self.linear) },
            JointKind::Prismatic => Motion { angular: Vector3::zeros(), linear: times_z(&self.angular) },
        }
    }

    /// v ×* f = [ω × n + v × f; ω × f] (Featherstone eq. 2.32).
    fn cross_force(&self, f: &Force) -> Force {
        Force {
            moment: self.angular.cross(&f.moment) + self.linear.cross(&f.force),
            force: self.angular.cross(&f.force),
        }
    }

    fn plus(&self, other: &Motion) -> Motion {
        Motion { angular: self.angular + other.angular, linear: self.linear + other.linear }
    }
}

impl Force {
    fn add(&mut self, other: &Force) {
        self.moment += other.moment;
        self.force += other.force;
    }

    /// Sᵀ f for a joint about or along z.
    fn along_joint(&self, kind: JointKind) -> f64 {
        match kind {
            JointKind::Revolute => self.moment.z,
            JointKind::Prismatic => self.force.z,
        }
    }
}

impl Transform {
    /// X v = [E ω; E (v − r × ω)].
    fn motion(&self, v: &Motion) -> Motion {
        Motion {
            angular: self.rotation * v.angular,
            linear: self.rotation * (v.linear - self.translation.cross(&v.angular)),
        }
    }

    /// Xᵀ f = [Eᵀ n + r × Eᵀ f; Eᵀ f]: a child's force in its parent's frame.
    fn force_to_parent(&self, f: &Force) -> Force {
        let force = self.rotation.tr_mul(&f.force);
        Force { moment: self.rotation.tr_mul(&f.moment) + self.translation.cross(&force), force }
    }
}

/// Orthonormal axes A with A ẑ = `axis`: a link frame turned by A moves about or along its z.
/// Exact (entries 0 and ±1) for an axis along a coordinate axis, as URDF axes usually are.
fn frame_along(axis: &Unit<Vector3<f64>>) -> Matrix3<f64> {
    let a = axis.into_inner();
    // The coordinate axis least aligned with `axis` keeps the cross product well conditioned.
    let helper = Vector3::ith(a.iamin(), 1.0);
    let x = helper.cross(&a).normalize();
    Matrix3::from_columns(&[x, a.cross(&x), a])
}

/// What a joint contributes to the kinematics, precomputed: the joint frame at q = 0 in its
/// parent's coordinates, turned so that the joint acts about or along z.
#[derive(Debug, Clone, Copy, PartialEq)]
struct JointGeometry {
    kind: JointKind,
    /// E of the joint frame at q = 0: rotates the parent's turned coordinates into the child's.
    rotation: Matrix3<f64>,
    /// The joint frame's origin in (turned) parent coordinates.
    translation: Vector3<f64>,
    /// The axis in (turned) parent coordinates: a prismatic joint's direction of travel.
    axis_in_parent: Vector3<f64>,
}

impl JointGeometry {
    /// X_i(q) = X_J(q) X_T: about z by q, or along z by q.
    fn at(&self, q: f64) -> Transform {
        match self.kind {
            JointKind::Revolute => {
                // Rz(q)ᵀ E_T: only the first two rows mix.
                let (s, c) = q.sin_cos();
                let t = &self.rotation;
                let rotation = Matrix3::from_fn(|i, j| match i {
                    0 => c * t[(0, j)] + s * t[(1, j)],
                    1 => c * t[(1, j)] - s * t[(0, j)],
                    _ => t[(2, j)],
                });
                Transform { rotation, translation: self.translation }
            }
            JointKind::Prismatic => {
                Transform { rotation: self.rotation, translation: self.translation + self.axis_in_parent * q }
            }
        }
    }
}

/// A serial chain from a fixed base; gravity is the acceleration of free fall in base coordinates
/// (the URDF convention: (0, 0, −9.81)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Chain<const N: usize> {
    /// The chain as described; `new` precomputes the dynamics from it.
    pub joints: [ChainJoint; N],
    pub gravity: Vector3<f64>,
    geometry: [JointGeometry; N],
    /// The links' inertias in their turned frames.
    bodies: [BodyInertia; N],
    /// Rotor inertia reflected through each joint's drive (MuJoCo's armature), added to M(q)'s
    /// diagonal; zero unless set with [`Chain::with_armature`].
    armature: [f64; N],
}

impl<const N: usize> Chain<N> {
    pub fn new(joints: [ChainJoint; N], gravity: Vector3<f64>) -> Self {
        let frames = joints.map(|j| frame_along(&j.axis));
        let geometry = std::array::from_fn(|i| {
            let j = &joints[i];
            // The pose in the parent's turned frame (the base is not turned).
            let parent = if i == 0 { Matrix3::identity() } else { frames[i - 1] };
            let rotation = parent.tr_mul(&j.rotation);
            JointGeometry {
                kind: j.kind,
                rotation: (rotation * frames[i]).transpose(),
                translation: parent.tr_mul(&j.translation),
                axis_in_parent: rotation * j.axis.into_inner(),
            }
        });
        let bodies = std::array::from_fn(|i| BodyInertia::of(&joints[i].link, &frames[i]));
        Chain { joints, gravity, geometry, bodies, armature: [0.0; N] }
    }

    /// This chain with rotor inertias `armature` (kg·m² or kg per joint): M(q) + diag(armature).
    pub fn with_armature(mut self, armature: [f64; N]) -> Self {
        self.armature = armature;
        self
    }

    pub fn armature(&self) -> &[f64; N] {
        &self.armature
    }

    /// The transforms from each parent link's frame to its child's, at q.
    fn transforms(&self, q: &Vector<N>) -> [Transform; N] {
        std::array::from_fn(|i| self.geometry[i].at(q[i]))
    }

    /// Inverse dynamics by RNEA: the torques that give q̈ at (q, q̇) under gravity.
    pub fn inverse_dynamics(&self, q: &Vector<N>, qdot: &Vector<N>, qddot: &Vector<N>) -> Vector<N> {
        self.rnea(&self.transforms(q), qdot, qddot)
    }

    /// RNEA on transforms already evaluated at q (Featherstone Table 5.1); gravity enters as
    /// the base accelerating upwards.
    fn rnea(&self, x: &[Transform; N], qdot: &Vector<N>, qddot: &Vector<N>) -> Vector<N> {
        let mut forces = [Force { moment: Vector3::zeros(), force: Vector3::zeros() }; N];
        let (mut v, mut a) = (Motion::ZERO, Motion { angular: Vector3::zeros(), linear: -self.gravity });
        for i in 0..N {
            let kind = self.geometry[i].kind;
            v = x[i].motion(&v).plus_joint(kind, qdot[i]);
            a = x[i].motion(&a).plus_joint(kind, qddot[i]).plus(&v.cross_joint(kind, qdot[i]));
            let body = &self.bodies[i];
            forces[i] = body.times(&a);
            forces[i].add(&v.cross_force(&body.times(&v)));
        }
        let mut tau = Vector::<N>::zeros();
        for i in (0..N).rev() {
            tau[i] = forces[i].along_joint(self.geometry[i].kind);
            if i > 0 {
                let to_parent = x[i].force_to_parent(&forces[i]);
                forces[i - 1].add(&to_parent);
            }
        }
        tau
    }

    /// CRBA on transforms already evaluated at q (Featherstone Table 6.2): the composite
    /// inertias from the tip down, then H_ij = S_iᵀ (X… Ic_j S_j).
    fn crba(&self, x: &[Transform; N]) -> Matrix<N> {
        let mut composite = self.bodies;
        for i in (1..N).rev() {
            let folded = composite[i].to_parent(&x[i]);
            composite[i - 1].add(&folded);
        }
        let mut m = Matrix::<N>::zeros();
        for i in 0..N {
            let mut f = composite[i].times_subspace(self.geometry[i].kind);
            m[(i, i)] = f.along_joint(self.geometry[i].kind) + self.armature[i];
            let mut j = i;
            while j > 0 {
                f = x[j].force_to_parent(&f);
                j -= 1;
                m[(i, j)] = f.along_joint(self.geometry[j].kind);
                m[(j, i)] = m[(i, j)];
            }
        }
        m
    }

    /// Forward dynamics: q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − G(q)), by CRBA, RNEA on the same transforms
    /// and a Cholesky solve. `None` when M(q) is not positive definite.
    pub fn forward_dynamics(&self, q: &Vector<N>, qdot: &Vector<N>, tau: &Vector<N>) -> Option<Vector<N>> {
        let (m, bias) = self.inertia_and_bias(q, qdot);
        solve_positive_definite(&m, &(tau - bias))
    }
}

/// M⁻¹ b by Cholesky, M = L Lᵀ, for a symmetric M of which the lower triangle is read: one
/// division per pivot (its reciprocal multiplies the rest), where a generic factorisation divides
/// at every entry. `None` unless every pivot is positive, i.e. unless M is positive definite.
fn solve_positive_definite<const N: usize>(m: &Matrix<N>, b: &Vector<N>) -> Option<Vector<N>> {
    let mut l = *m;
    let mut reciprocal = [0.0; N];
    for j in 0..N {
        let mut pivot = l[(j, j)];
        for k in 0..j {
            pivot -= l[(j, k)] * l[(j, k)];
        }
        if !(pivot > 0.0) {
            return None;
        }
        reciprocal[j] = 1.0 / pivot.sqrt();
        for i in j + 1..N {
            let mut below = l[(i, j)];
            for k in 0..j {
                below -= l[(i, k)] * l[(j, k)];
            }
            l[(i, j)] = below * reciprocal[j];
        }
    }
    // L y = b, then Lᵀ x = y, in place.
    let mut x = *b;
    for i in 0..N {
        for k in 0..i {
            x[i] -= l[(i, k)] * x[k];
        }
        x[i] *= reciprocal[i];
    }
    for i in (0..N).rev() {
        for k in i + 1..N {
            x[i] -= l[(k, i)] * x[k];
        }
        x[i] *= reciprocal[i];
    }
    Some(x)
}

impl<const N: usize> Manipulator<N> for Chain<N> {
    fn inertia(&self, q: &Vector<N>) -> Matrix<N> {
        self.crba(&self.transforms(q))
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

    fn solve_inertia(&self, q: &Vector<N>, rhs: &Vector<N>) -> Option<Vector<N>> {
        solve_positive_definite(&self.inertia(q), rhs)
    }

    /// One evaluation of the joint transforms for both.
    fn inertia_and_bias(&self, q: &Vector<N>, qdot: &Vector<N>) -> (Matrix<N>, Vector<N>) {
        let x = self.transforms(q);
        (self.crba(&x), self.rnea(&x, qdot, &Vector::<N>::zeros()))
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
        let link = |m: f64, r: f64, i: f64| MassProperties {
            mass: m,
            centre: Vector3::new(r, 0.0, 0.0),
            inertia: Matrix3::from_diagonal(&Vector3::new(i, i, i)),
        };
        Chain::new(
            [
                ChainJoint {
                    kind: JointKind::Revolute,
                    rotation: Matrix3::identity(),
                    translation: Vector3::zeros(),
                    axis,
                    link: link(arm.m1, arm.r1, arm.i1),
                },
                ChainJoint {
                    kind: JointKind::Revolute,
                    rotation: Matrix3::identity(),
                    translation: Vector3::new(arm.l1, 0.0, 0.0),
                    axis,
                    link: link(arm.m2, arm.r2, arm.i2),
                },
            ],
            Vector3::new(0.0, 0.0, -arm.g),
        )
    }

    /// The textbook algorithms with dense 6×6 matrices in the link frames as the URDF gives them
    /// (no turned frames): the reference for the structured implementation.
    mod dense {
        use super::*;
        use nalgebra::{Rotation3, Vector6};

        fn transform(rotation_child_to_parent: &Matrix3<f64>, origin_in_parent: &Vector3<f64>) -> Matrix6<f64> {
            let e = rotation_child_to_parent.transpose();
            let mut x = Matrix6::zeros();
            x.fixed_view_mut::<3, 3>(0, 0).copy_from(&e);
            x.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-e * origin_in_parent.cross_matrix()));
            x.fixed_view_mut::<3, 3>(3, 3).copy_from(&e);
            x
        }

        fn motion_cross(v: &Vector6<f64>) -> Matrix6<f64> {
            let mut x = Matrix6::zeros();
            x.fixed_view_mut::<3, 3>(0, 0).copy_from(&Vector3::new(v[0], v[1], v[2]).cross_matrix());
            x.fixed_view_mut::<3, 3>(3, 0).copy_from(&Vector3::new(v[3], v[4], v[5]).cross_matrix());
            x.fixed_view_mut::<3, 3>(3, 3).copy_from(&Vector3::new(v[0], v[1], v[2]).cross_matrix());
            x
        }

        fn subspace(j: &ChainJoint) -> Vector6<f64> {
            let a = j.axis;
            match j.kind {
                JointKind::Revolute => Vector6::new(a.x, a.y, a.z, 0.0, 0.0, 0.0),
                JointKind::Prismatic => Vector6::new(0.0, 0.0, 0.0, a.x, a.y, a.z),
            }
        }

        fn transforms<const N: usize>(chain: &Chain<N>, q: &Vector<N>) -> [Matrix6<f64>; N] {
            std::array::from_fn(|i| {
                let j = &chain.joints[i];
                match j.kind {
                    JointKind::Revolute => {
                        transform(&(j.rotation * Rotation3::from_axis_angle(&j.axis, q[i]).matrix()), &j.translation)
                    }
                    JointKind::Prismatic => {
                        transform(&j.rotation, &(j.translation + j.rotation * j.axis.into_inner() * q[i]))
                    }
                }
            })
        }

        pub fn inverse_dynamics<const N: usize>(
            chain: &Chain<N>,
            q: &Vector<N>,
            qdot: &Vector<N>,
            qddot: &Vector<N>,
        ) -> Vector<N> {
            let x = transforms(chain, q);
            let mut forces = [Vector6::<f64>::zeros(); N];
            let g = chain.gravity;
            let (mut v, mut a) = (Vector6::zeros(), Vector6::new(0.0, 0.0, 0.0, -g.x, -g.y, -g.z));
            for i in 0..N {
                let (s, inertia) = (subspace(&chain.joints[i]), chain.joints[i].link.spatial());
                v = x[i] * v + s * qdot[i];
                a = x[i] * a + s * qddot[i] + motion_cross(&v) * s * qdot[i];
                forces[i] = inertia * a - motion_cross(&v).transpose() * (inertia * v);
            }
            let mut tau = Vector::<N>::zeros();
            for i in (0..N).rev() {
                tau[i] = subspace(&chain.joints[i]).dot(&forces[i]);
                if i > 0 {
                    let to_parent = x[i].transpose() * forces[i];
                    forces[i - 1] += to_parent;
                }
            }
            tau
        }

        pub fn inertia<const N: usize>(chain: &Chain<N>, q: &Vector<N>) -> Matrix<N> {
            let x = transforms(chain, q);
            let mut composite = chain.joints.map(|j| j.link.spatial());
            for i in (1..N).rev() {
                let folded = x[i].transpose() * composite[i] * x[i];
                composite[i - 1] += folded;
            }
            Matrix::<N>::from_fn(|i, j| {
                let (low, high) = (i.min(j), i.max(j));
                let mut f = composite[high] * subspace(&chain.joints[high]);
                for k in (low + 1..=high).rev() {
                    f = x[k].transpose() * f;
                }
                f.dot(&subspace(&chain.joints[low]))
            })
        }
    }

    /// Chains of revolute and prismatic joints on arbitrary axes, poses and mass properties.
    fn random_chain<const N: usize>(seed: u64) -> Chain<N> {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let mut vector = |scale: f64| {
            Vector3::new(
                rng.random_range(-scale..scale),
                rng.random_range(-scale..scale),
                rng.random_range(-scale..scale),
            )
        };
        let joints = std::array::from_fn(|i| {
            let rotation = *Rotation3::new(vector(3.0)).matrix();
            let (translation, axis, centre) = (vector(0.5), Unit::new_normalize(vector(1.0)), vector(0.3));
            let spread = Rotation3::new(vector(3.0));
            let principal = Matrix3::from_diagonal(&(vector(0.05) + Vector3::repeat(0.06)));
            let link = MassProperties {
                mass: 0.5 + vector(1.0).x.abs() * 3.0,
                centre,
                inertia: spread.matrix() * principal * spread.matrix().transpose(),
            };
            let kind = if i % 3 == 2 { JointKind::Prismatic } else { JointKind::Revolute };
            ChainJoint { kind, rotation, translation, axis, link }
        });
        Chain::new(joints, Vector3::new(0.0, 0.0, -9.81))
    }
    use nalgebra::Rotation3;

    #[test]
    fn structured_algorithms_equal_the_dense_textbook_ones() {
        for seed in 0..20 {
            let chain = random_chain::<7>(seed);
            for k in 0..50 {
                let s = (k + 1) as f64;
                let q = Vector::<7>::from_fn(|i, _| (0.37 * s + i as f64).sin() * 3.0);
                let qd = Vector::<7>::from_fn(|i, _| (1.3 * s - i as f64).cos() * 4.0);
                let qdd = Vector::<7>::from_fn(|i, _| (0.7 * s * i as f64).sin() * 10.0);
                let (m, expected_m) = (chain.inertia(&q), dense::inertia(&chain, &q));
                assert!(
                    (m - expected_m).abs().max() <= 1e-12 * expected_m.abs().max(),
                    "M, seed {seed}, state {k}:\n{m}\n{expected_m}"
                );
                assert_eq!(m, m.transpose());
                let (tau, expected_tau) =
                    (chain.inverse_dynamics(&q, &qd, &qdd), dense::inverse_dynamics(&chain, &q, &qd, &qdd));
                assert!(
                    (tau - expected_tau).abs().max() <= 1e-12 * expected_tau.abs().max(),
                    "τ, seed {seed}, state {k}: {tau} vs {expected_tau}"
                );
                let (shared_m, shared_bias) = chain.inertia_and_bias(&q, &qd);
                assert_eq!((shared_m, shared_bias), (m, chain.bias(&q, &qd)));
                // Forward dynamics inverts inverse dynamics.
                let back = chain.forward_dynamics(&q, &qd, &tau).unwrap();
                assert!(
                    (back - qdd).abs().max() <= 1e-8 * (1.0 + qdd.abs().max()),
                    "q̈, seed {seed}, state {k}: {back} vs {qdd}"
                );
            }
        }
    }

    #[test]
    fn cholesky_solve_agrees_with_nalgebras_and_refuses_what_is_not_positive_definite() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        for _ in 0..200 {
            let a = Matrix::<7>::from_fn(|_, _| rng.random_range(-1.0..1.0));
            let m = a * a.transpose() + Matrix::<7>::identity() * 1e-3;
            let b = Vector::<7>::from_fn(|_, _| rng.random_range(-10.0..10.0));
            let (ours, theirs) = (solve_positive_definite(&m, &b).unwrap(), m.cholesky().unwrap().solve(&b));
            assert!((ours - theirs).abs().max() <= 1e-9 * theirs.abs().max(), "{ours} vs {theirs}");
            assert!((m * ours - b).abs().max() <= 1e-9 * b.abs().max());
        }
        let mut indefinite = Matrix::<3>::identity();
        indefinite[(2, 2)] = -1e-9;
        assert_eq!(solve_positive_definite(&indefinite, &Vector::<3>::zeros()), None);
        assert_eq!(solve_positive_definite(&Matrix::<2>::repeat(f64::NAN), &Vector::<2>::zeros()), None);
        // Singular: the second pivot is exactly 0.
        assert_eq!(solve_positive_definite(&Matrix::<2>::repeat(1.0), &Vector::<2>::zeros()), None);
    }

    #[test]
    fn turned_frames_are_exact_for_coordinate_axes_and_orthonormal_for_any() {
        for (axis, columns) in [
            (Vector3::z(), [Vector3::new(0.0, -1.0, 0.0), Vector3::x(), Vector3::z()]),
            (-Vector3::y(), [-Vector3::z(), Vector3::x(), -Vector3::y()]),
        ] {
            assert_eq!(frame_along(&Unit::new_normalize(axis)), Matrix3::from_columns(&columns));
        }
        let axis = Unit::new_normalize(Vector3::new(0.3, -2.0, 0.7));
        let a = frame_along(&axis);
        assert!((a.transpose() * a - Matrix3::identity()).abs().max() < 1e-15);
        assert!((a.determinant() - 1.0).abs() < 1e-15 && (a.column(2) - axis.into_inner()).abs().max() < 1e-16);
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
            assert!(
                (chain.bias(&q, &qd) - bias).abs().max() <= 1e-12 * (1.0 + bias.abs().max()),
                "bias at {q:?}, {qd:?}"
            );
            assert!((chain.gravity(&q) - arm.gravity(&q)).abs().max() <= 1e-12 * (1.0 + arm.gravity(&q).abs().max()));
        }
    }

    #[test]
    fn armature_adds_to_the_diagonal_of_m_and_nothing_else() {
        let chain = random_chain::<7>(11);
        let armature = [0.5, 0.0, 1e-3, 2.0, 0.0, 0.25, 7.0];
        let driven = chain.with_armature(armature);
        assert_eq!(chain.armature(), &[0.0; 7]);
        for k in 0..20 {
            let s = k as f64;
            let q = Vector::<7>::from_fn(|i, _| (0.3 * s + i as f64).sin() * 2.0);
            let qd = Vector::<7>::from_fn(|i, _| (0.9 * s - i as f64).cos());
            let expected = chain.inertia(&q) + Matrix::<7>::from_diagonal(&Vector::<7>::from_row_slice(&armature));
            assert_eq!(driven.inertia(&q), expected);
            assert_eq!(driven.bias(&q, &qd), chain.bias(&q, &qd));
            // Forward dynamics sees the added inertia: τ = (M + A) q̈ + bias.
            let qdd = Vector::<7>::from_fn(|i, _| (1.7 * s + i as f64).sin());
            let tau = expected * qdd + chain.bias(&q, &qd);
            let back = driven.forward_dynamics(&q, &qd, &tau).unwrap();
            assert!((back - qdd).abs().max() <= 1e-9, "{back} vs {qdd}");
        }
    }

    /// A prismatic joint carrying a mass: M is the mass, the bias its weight along the axis.
    #[test]
    fn a_vertical_prismatic_joint_lifts_its_weight() {
        let link =
            MassProperties { mass: 2.0, centre: Vector3::new(0.1, 0.0, 0.0), inertia: Matrix3::identity() * 0.01 };
        let up = Unit::new_normalize(Vector3::new(0.0, 0.0, 1.0));
        let chain = Chain::new(
            [ChainJoint {
                kind: JointKind::Prismatic,
                rotation: Matrix3::identity(),
                translation: Vector3::zeros(),
                axis: up,
                link,
            }],
            Vector3::new(0.0, 0.0, -9.81),
        );
        let q = Vector::<1>::new(0.3);
        assert!((chain.inertia(&q)[(0, 0)] - 2.0).abs() < 1e-12);
        assert!((chain.bias(&q, &Vector::<1>::new(1.5))[0] - 2.0 * 9.81).abs() < 1e-12);
    }
}
