//! The serial chain of a compiled MuJoCo model, as our controller and plant take it (a
//! `urdf::Robot`): the hinge and slide joints from a base body to a tip body, each moving the
//! bodies up to the next joint and whatever hangs off them (merged by the parallel-axis theorem),
//! with the same defaults and refusals as for a URDF, and MuJoCo's own on top.
//!
//! MuJoCo measures a hinge from its reference (qpos0): the chain's q = 0 is the model's drawn pose.
//! The joints the chain holds (on and above its base) or locks (hanging off its moving bodies) are
//! welded by compiling again without them ([`load_chain`]): then MuJoCo's model and the chain are
//! the same robot.

use super::engine::ChainDof;
use super::model::{CompileOptions, Model, BALL, FREE, HINGE, SLIDE};
use super::{Library, MujocoError};
use crate::core::chain::{Chain, ChainJoint, JointKind, MassProperties};
use crate::core::manipulator::{Manipulator, Vector};
use crate::urdf::{self, combine, moved, Ends, Pose, Robot, RobotJoint, MAX_JOINTS};
use nalgebra::{DMatrix, Matrix3, Quaternion, Unit, UnitQuaternion, Vector3};
use std::path::Path;
use std::sync::Arc;

const WORLD: usize = 0;
/// How many names a message lists.
const LISTED: usize = 8;
const MJ_OBJ_BODY: i32 = 1;
const MJ_OBJ_XBODY: i32 = 2;
const MJ_OBJ_SITE: i32 = 6;
const MJ_EQ_CONNECT: i32 = 0;
const MJ_EQ_WELD: i32 = 1;
const MJ_EQ_JOINT: i32 = 2;
const MJ_EQ_TENDON: i32 = 3;
const MJ_WRAP_JOINT: i32 = 1;
const MJ_TRN_JOINT: i32 = 0;
const MJ_TRN_JOINTINPARENT: i32 = 1;

/// The chain read off a model.
#[derive(Debug, Clone, PartialEq)]
pub struct MjChain {
    pub robot: Robot,
    /// Where each chain joint is in MuJoCo's vectors.
    pub dofs: Vec<ChainDof>,
    /// The joints held (on and above the base) and locked (off the path): the model is the
    /// chain's only once they are welded.
    pub weld: Vec<String>,
    /// The base and tip bodies' ids.
    pub base: usize,
    pub tip: usize,
}

/// A model compiled with the chain's other joints welded, and its chain.
#[derive(Debug)]
pub struct LoadedChain {
    pub model: Model,
    pub chain: MjChain,
}

/// Compiles `path` (MJCF or URDF) with MuJoCo's compiler, reads the chain between `ends`, and
/// compiles again with the held and locked joints welded where there are any.
pub fn load_chain(
    library: &Arc<Library>,
    path: &Path,
    ends: Ends,
    drop_meshes: bool,
) -> Result<LoadedChain, MujocoError> {
    let mut options = CompileOptions { drop_meshes, weld: Vec::new() };
    let model = Model::compile(library, path, &options)?;
    let first = derive(&model, ends)?;
    if first.weld.is_empty() {
        return Ok(LoadedChain { model, chain: first });
    }
    options.weld = first.weld.clone();
    let model = Model::compile(library, path, &options)?;
    // Deleting joints keeps every body and its id.
    let mut chain = derive_between(&model, first.base, first.tip)?;
    if !chain.weld.is_empty() || chain.robot.joints.len() != first.robot.joints.len() {
        return Err(MujocoError::Model {
            file: model.file().to_string(),
            why: format!("welding {} changed the chain", urdf::shown(&first.weld.join(", "))),
        });
    }
    chain.robot.held = first.robot.held;
    chain.robot.locked = first.robot.locked;
    chain.robot.notes = first.robot.notes;
    chain.weld = first.weld;
    Ok(LoadedChain { model, chain })
}

/// The chain of `model` between `ends`: the base by default the world's child on the way to the
/// tip (the world itself if that child moves by a hinge or a slide), the tip by default the leaf
/// reached through the most hinge and slide joints.
pub fn derive(model: &Model, ends: Ends) -> Result<MjChain, MujocoError> {
    let reader = Reader::new(model);
    let base = ends.base.map(|name| reader.named("base", name)).transpose()?;
    let tip = match ends.tip {
        Some(name) => reader.named("tip", name)?,
        None => reader.default_tip(base.unwrap_or(WORLD))?,
    };
    let base = match base {
        Some(base) => base,
        None => reader.default_base(tip),
    };
    reader.assemble(base, tip)
}

fn derive_between(model: &Model, base: usize, tip: usize) -> Result<MjChain, MujocoError> {
    Reader::new(model).assemble(base, tip)
}

struct Reader<'m> {
    model: &'m Model,
    children: Vec<Vec<usize>>,
}

fn pose_of(position: &[f64], quaternion: &[f64]) -> Pose {
    let q =
        UnitQuaternion::from_quaternion(Quaternion::new(quaternion[0], quaternion[1], quaternion[2], quaternion[3]));
    Pose {
        rotation: *q.to_rotation_matrix().matrix(),
        translation: Vector3::new(position[0], position[1], position[2]),
    }
}

fn listed(names: impl IntoIterator<Item = String>) -> String {
    let names: Vec<String> = names.into_iter().collect();
    urdf::listed(names.iter().map(String::as_str), LISTED)
}

impl<'m> Reader<'m> {
    fn new(model: &'m Model) -> Reader<'m> {
        let mut children = vec![Vec::new(); model.body_count()];
        for (b, &parent) in model.body_parentid().iter().enumerate().skip(1) {
            children[parent as usize].push(b);
        }
        Reader { model, children }
    }

    fn fail<T>(&self, why: String) -> Result<T, MujocoError> {
        Err(MujocoError::Model { file: self.model.file().to_string(), why })
    }

    fn named(&self, role: &str, name: &str) -> Result<usize, MujocoError> {
        self.model.body_named(name).map_or_else(
            || {
                self.fail(format!(
                    "{role} {}: is not a body of the model (it has {} bodies: {})",
                    urdf::shown(name),
                    self.model.body_count(),
                    listed((0..self.model.body_count()).map(|b| self.model.body_label(b)))
                ))
            },
            Ok,
        )
    }

    fn joints(&self, body: usize) -> std::ops::Range<usize> {
        let start = self.model.body_jntadr()[body].max(0) as usize;
        start..start + self.model.body_jntnum()[body] as usize
    }

    fn scalar(&self, joint: usize) -> bool {
        matches!(self.model.jnt_type()[joint], HINGE | SLIDE)
    }

    fn body_pose(&self, body: usize) -> Pose {
        let (p, q) = (self.model.body_pos(), self.model.body_quat());
        pose_of(&p[3 * body..3 * body + 3], &q[4 * body..4 * body + 4])
    }

    /// The bodies from `top` (exclusive) down to `bottom`, or None if `bottom` is not below `top`.
    fn path(&self, top: usize, bottom: usize) -> Option<Vec<usize>> {
        let parents = self.model.body_parentid();
        let mut path = Vec::new();
        let mut b = bottom;
        while b != top {
            if b == WORLD {
                return None;
            }
            path.push(b);
            b = parents[b] as usize;
        }
        path.reverse();
        Some(path)
    }

    /// As for a URDF: the leaf below `start` reached through the most hinge and slide joints;
    /// leaves hanging off the same last moving body count as one, and that body is the tip.
    fn default_tip(&self, start: usize) -> Result<usize, MujocoError> {
        // Bodies are numbered parents first, so one forward pass counts every path.
        let n = self.model.body_count();
        let mut depth = vec![(0usize, None::<usize>); n];
        let mut below = vec![false; n];
        below[start] = true;
        let mut best: (usize, Vec<usize>) = (0, Vec::new());
        for b in 0..n {
            if b != start {
                let parent = self.model.body_parentid()[b] as usize;
                if !below[parent] {
                    continue;
                }
                below[b] = true;
                let moving = self.joints(b).filter(|&j| self.scalar(j)).count();
                let (count, last) = depth[parent];
                depth[b] = if moving > 0 { (count + moving, Some(b)) } else { (count, last) };
            }
            let (count, last) = depth[b];
            let Some(last) = last.filter(|_| self.children[b].is_empty()) else { continue };
            if count > best.0 {
                best = (count, vec![last]);
            } else if count == best.0 && !best.1.contains(&last) {
                best.1.push(last);
            }
        }
        match best.1.as_slice() {
            [] => self.fail(format!(
                "no hinge or slide joint lies below {}",
                urdf::shown(&self.model.body_label(start))
            )),
            [one] => Ok(*one),
            many => self.fail(format!(
                "the tip is ambiguous: {} bodies end a chain of {} hinge and slide joints ({}); choose one with --tip (and where the arm starts with --base)",
                many.len(),
                best.0,
                listed(many.iter().map(|&b| self.model.body_label(b)))
            )),
        }
    }

    /// The world's child on the way to `tip`, unless a hinge or slide moves it (then the world).
    fn default_base(&self, tip: usize) -> usize {
        let path = self.path(WORLD, tip).expect("every body is below the world");
        let child = path[0];
        if self.joints(child).any(|j| self.scalar(j)) {
            WORLD
        } else {
            child
        }
    }

    fn joint_element(&self, joint: usize) -> String {
        format!(
            "joint {} of body {}",
            urdf::shown(&self.model.joint_label(joint)),
            urdf::shown(&self.model.body_label(self.model.jnt_bodyid()[joint] as usize))
        )
    }

    /// The mass properties of a body in its own frame.
    fn own_mass(&self, body: usize) -> MassProperties {
        let m = self.model;
        let (ipos, iquat, inertia) = (m.body_ipos(), m.body_iquat(), m.body_inertia());
        let principal = pose_of(&ipos[3 * body..3 * body + 3], &iquat[4 * body..4 * body + 4]);
        let diagonal =
            Matrix3::from_diagonal(&Vector3::new(inertia[3 * body], inertia[3 * body + 1], inertia[3 * body + 2]));
        MassProperties {
            mass: m.body_mass()[body],
            centre: principal.translation,
            inertia: principal.rotation * diagonal * principal.rotation.transpose(),
        }
    }

    /// The joints below `body` (its subtree, itself included).
    fn subtree(&self, body: usize) -> Vec<usize> {
        let mut out = Vec::new();
        let mut stack = vec![body];
        while let Some(b) = stack.pop() {
            out.push(b);
            stack.extend(self.children[b].iter().rev());
        }
        out
    }

    fn assemble(&self, base: usize, tip: usize) -> Result<MjChain, MujocoError> {
        let m = self.model;
        let Some(path) = self.path(base, tip) else {
            return self.fail(format!(
                "tip {}: is not below the base {}",
                urdf::shown(&m.body_label(tip)),
                urdf::shown(&m.body_label(base))
            ));
        };
        // Joints on the base and above it hold it in place; those of the chain's bodies move it.
        let mut held = Vec::new();
        let mut base_pose = Pose::IDENTITY;
        for b in self.path(WORLD, base).expect("every body is below the world") {
            base_pose = base_pose.then(&self.body_pose(b));
            held.extend(self.joints(b));
        }
        let gravity_world = Vector3::from(m.gravity());
        let gravity = base_pose.rotation.transpose() * gravity_world;

        let mut chain_joints: Vec<usize> = Vec::new();
        for &b in &path {
            for j in self.joints(b) {
                match m.jnt_type()[j] {
                    FREE | BALL => {
                        return self.fail(format!(
                            "{}: a {} joint is not supported between the base and the tip: a chain has hinge and slide joints (choose the chain with --base and --tip)",
                            self.joint_element(j),
                            if m.jnt_type()[j] == FREE { "free" } else { "ball" }
                        ))
                    }
                    _ => chain_joints.push(j),
                }
            }
        }
        let Some(&first) = chain_joints.first() else {
            return self.fail(format!(
                "tip {}: is reached from the base {} through no hinge or slide joint",
                urdf::shown(&m.body_label(tip)),
                urdf::shown(&m.body_label(base))
            ));
        };
        if chain_joints.len() > MAX_JOINTS {
            return self.fail(format!(
                "the chain from {} to {} has {} hinge and slide joints ({}); robot FMUs have 1 to {MAX_JOINTS}: choose a shorter chain with --base and --tip",
                urdf::shown(&m.body_label(base)),
                urdf::shown(&m.body_label(tip)),
                chain_joints.len(),
                listed(chain_joints.iter().map(|&j| m.joint_label(j)))
            ));
        }
        let first_body = m.jnt_bodyid()[first] as usize;
        let on_path: Vec<bool> = (0..m.body_count()).map(|b| path.contains(&b)).collect();
        let moving_path = &path[path.iter().position(|&b| b == first_body).expect("on the path")..];
        // Whatever hangs off a moving body beside the path is carried: its joints are locked.
        let mut carried = Vec::new();
        for &b in moving_path {
            for &c in self.children[b].iter().filter(|&&c| !on_path[c]) {
                carried.extend(self.subtree(c));
            }
        }
        let mut locked = Vec::new();
        for &b in &carried {
            for j in self.joints(b) {
                if !self.scalar(j) {
                    return self.fail(format!(
                        "{}: a {} joint on what the chain carries would be locked: a free body cannot ride on a chain",
                        self.joint_element(j),
                        if m.jnt_type()[j] == FREE { "free" } else { "ball" }
                    ));
                }
                locked.push(j);
            }
        }
        let moving: Vec<usize> = moving_path.iter().chain(&carried).copied().collect();
        self.refuse_what_the_chain_cannot_model(&chain_joints, &locked, &moving)?;

        // Mass properties of every body with what hangs below it, in its own frame; bodies are
        // numbered parents first, so a backward pass folds children into parents.
        let n = m.body_count();
        let mut folded: Vec<MassProperties> = (0..n).map(|b| self.own_mass(b)).collect();
        for b in (1..n).rev() {
            if !on_path[b] {
                let parent = m.body_parentid()[b] as usize;
                folded[parent] = combine(&folded[parent], &moved(&folded[b], &self.body_pose(b)));
            }
        }

        let mut joints: Vec<RobotJoint> = Vec::new();
        let mut dofs = Vec::new();
        let mut frame = Pose::IDENTITY;
        for &b in &path {
            frame = frame.then(&self.body_pose(b));
            for j in self.joints(b) {
                let anchor = Vector3::new(m.jnt_pos()[3 * j], m.jnt_pos()[3 * j + 1], m.jnt_pos()[3 * j + 2]);
                let axis = Vector3::new(m.jnt_axis()[3 * j], m.jnt_axis()[3 * j + 1], m.jnt_axis()[3 * j + 2]);
                let joint_frame = frame.then(&Pose { rotation: Matrix3::identity(), translation: anchor });
                joints.push(self.robot_joint(j, b, &joint_frame, axis)?);
                let (qpos, dof) = (m.jnt_qposadr()[j] as usize, m.jnt_dofadr()[j] as usize);
                dofs.push(ChainDof { joint: j, qpos, dof, qpos0: m.qpos0()[qpos] });
                frame = Pose { rotation: Matrix3::identity(), translation: -anchor };
            }
            if let Some(last) = joints.last_mut() {
                last.joint.link = combine(&last.joint.link, &moved(&folded[b], &frame));
            }
        }
        self.refuse_singular(&joints)?;

        let label = |j: &usize| m.joint_label(*j);
        let mut notes = Vec::new();
        if !held.is_empty() {
            notes.push(format!(
                "held at their reference (welded) on and above the base {}: {} (the base frame, and gravity in it ({}, {}, {}) m/s2, follow from them)",
                urdf::shown(&m.body_label(base)),
                listed(held.iter().map(label)),
                crate::core::num::Num(gravity.x),
                crate::core::num::Num(gravity.y),
                crate::core::num::Num(gravity.z)
            ));
        }
        if !locked.is_empty() {
            notes.push(format!(
                "locked at their reference (welded) and carried rigidly by the chain (off its path): {}",
                listed(locked.iter().map(label))
            ));
        }
        if joints.iter().any(|j| j.friction > 0.0) {
            notes.push(
                "MuJoCo's frictionloss is a soft constraint; our plant takes it as Coulomb friction (friction.coulomb) with stick-slip"
                    .to_string(),
            );
        }
        let weld: Vec<usize> = held.iter().chain(&locked).copied().collect();
        if let Some(&j) = weld.iter().find(|&&j| m.joint_name(j).is_empty()) {
            return self.fail(format!(
                "{}: has no name, and MuJoCo welds joints by name: name it, or choose the chain with --base and --tip",
                self.joint_element(j)
            ));
        }
        let name = match m.name() {
            "" => "robot".to_string(),
            name => name.to_string(),
        };
        Ok(MjChain {
            robot: Robot {
                name,
                root: m.body_label(WORLD),
                base: m.body_label(base),
                tip: m.body_label(tip),
                joints,
                tip_pose: frame,
                gravity,
                held: held.iter().map(label).collect(),
                locked: locked.iter().map(label).collect(),
                notes,
            },
            dofs,
            weld: weld.iter().map(label).collect(),
            base,
            tip,
        })
    }

    fn robot_joint(&self, j: usize, body: usize, frame: &Pose, axis: Vector3<f64>) -> Result<RobotJoint, MujocoError> {
        let m = self.model;
        let Some(axis) = Unit::try_new(axis, 0.0) else {
            return self.fail(format!("{}: the axis is zero", self.joint_element(j)));
        };
        let dof = m.jnt_dofadr()[j] as usize;
        let qpos0 = m.qpos0()[m.jnt_qposadr()[j] as usize];
        let hinge = m.jnt_type()[j] == HINGE;
        let limits =
            (m.jnt_limited()[j] != 0).then(|| (m.jnt_range()[2 * j] - qpos0, m.jnt_range()[2 * j + 1] - qpos0));
        Ok(RobotJoint {
            name: m.joint_label(j),
            child_link: m.body_label(body),
            urdf_type: match (hinge, limits.is_some()) {
                (true, true) => "revolute",
                (true, false) => "continuous",
                (false, _) => "prismatic",
            },
            joint: ChainJoint {
                kind: if hinge { JointKind::Revolute } else { JointKind::Prismatic },
                rotation: frame.rotation,
                translation: frame.translation,
                axis,
                link: urdf::MASSLESS,
            },
            effort: self.effort(j),
            limits,
            damping: m.dof_damping()[dof],
            friction: m.dof_frictionloss()[dof],
            armature: m.dof_armature()[dof],
        })
    }

    /// The torque or force a joint's drive can give: the least of its actuator force range, the
    /// force ranges of the actuators on it and, for plain motors, gain × control range × gear.
    fn effort(&self, j: usize) -> Option<f64> {
        let m = self.model;
        let bound = |lo: f64, hi: f64| lo.abs().min(hi.abs());
        let mut efforts = Vec::new();
        if m.jnt_actfrclimited()[j] != 0 {
            efforts.push(bound(m.jnt_actfrcrange()[2 * j], m.jnt_actfrcrange()[2 * j + 1]));
        }
        for a in (0..m.actuator_count()).filter(|&a| self.drives(a, j)) {
            if m.actuator_forcelimited()[a] != 0 {
                efforts.push(bound(m.actuator_forcerange()[2 * a], m.actuator_forcerange()[2 * a + 1]));
            } else if m.actuator_gaintype()[a] == 0 && m.actuator_biastype()[a] == 0 && m.actuator_dyntype()[a] == 0 {
                if let (Some((lo, hi)), Some(gear)) = (m.actuator_control_range(a), m.actuator_gear(a)) {
                    efforts.push(m.actuator_gain(a).abs() * bound(lo, hi) * gear.abs());
                }
            }
        }
        efforts.into_iter().filter(|e| e.is_finite() && *e > 0.0).reduce(f64::min)
    }

    fn drives(&self, actuator: usize, joint: usize) -> bool {
        let m = self.model;
        matches!(m.actuator_trntype()[actuator], MJ_TRN_JOINT | MJ_TRN_JOINTINPARENT)
            && m.actuator_trnid()[2 * actuator] == joint as i32
    }

    /// What MuJoCo simulates but our chain does not model, on the chain: refused, so that the
    /// chain and MuJoCo's model stay the same robot.
    fn refuse_what_the_chain_cannot_model(
        &self,
        chain: &[usize],
        locked: &[usize],
        moving: &[usize],
    ) -> Result<(), MujocoError> {
        let m = self.model;
        for &j in chain {
            let dof = m.jnt_dofadr()[j] as usize;
            if m.jnt_stiffness()[j] != 0.0 {
                return self.fail(format!(
                    "{}: stiffness {} (a joint spring) is not modelled by the chain",
                    self.joint_element(j),
                    m.jnt_stiffness()[j]
                ));
            }
            if m.dof_damping_poly(dof).iter().any(|&c| c != 0.0) {
                return self
                    .fail(format!("{}: polynomial damping is not modelled by the chain", self.joint_element(j)));
            }
            if let Some(a) = (0..m.actuator_count())
                .find(|&a| self.drives(a, j) && (m.actuator_armature()[a] != 0.0 || m.actuator_damping()[a] != 0.0))
            {
                return self.fail(format!(
                    "{}: actuator #{a} adds armature or damping, which the chain takes from the joint only",
                    self.joint_element(j)
                ));
            }
        }
        if let Some(&b) = moving.iter().find(|&&b| m.body_gravcomp()[b] != 0.0) {
            return self.fail(format!(
                "body {}: gravity compensation (gravcomp) is not modelled by the chain",
                urdf::shown(&m.body_label(b))
            ));
        }
        let (wind, density, viscosity) = m.medium();
        if density != 0.0 || viscosity != 0.0 || wind.iter().any(|&w| w != 0.0) {
            return self.fail(
                "option density, viscosity or wind: MuJoCo's fluid forces are not modelled by the chain".to_string(),
            );
        }
        let is_moving = |b: i32| b >= 0 && moving.contains(&(b as usize));
        let body_of = |objtype: i32, id: i32| match objtype {
            MJ_OBJ_BODY | MJ_OBJ_XBODY => id,
            MJ_OBJ_SITE if id >= 0 => m.site_bodyid()[id as usize],
            _ => -1,
        };
        let in_chain = |id: i32| id >= 0 && chain.contains(&(id as usize));
        let in_or_on_chain = |id: i32| in_chain(id) || (id >= 0 && locked.contains(&(id as usize)));
        let tendon_touches = |t: i32| {
            if t < 0 {
                return false;
            }
            let (start, count) = (m.tendon_adr()[t as usize] as usize, m.tendon_num()[t as usize] as usize);
            (start..start + count).any(|w| m.wrap_type()[w] == MJ_WRAP_JOINT && in_or_on_chain(m.wrap_objid()[w]))
        };
        for e in (0..m.equality_count()).filter(|&e| m.eq_active0()[e] != 0) {
            let (a, b, kind) = (m.eq_obj1id()[e], m.eq_obj2id()[e], m.eq_objtype()[e]);
            let couples = match m.eq_type()[e] {
                MJ_EQ_CONNECT | MJ_EQ_WELD => is_moving(body_of(kind, a)) || is_moving(body_of(kind, b)),
                // One on a locked joint (a URDF's mimicking fingers) goes with the weld.
                MJ_EQ_JOINT => in_chain(a) || in_chain(b),
                MJ_EQ_TENDON => tendon_touches(a) || tendon_touches(b),
                _ => false,
            };
            if couples {
                return self.fail(format!(
                    "equality constraint #{e} couples the chain (a closed loop, or a coupled joint): a chain is open and its joints independent",
                ));
            }
        }
        for t in 0..m.tendon_count() {
            let passive = m.tendon_stiffness()[t] != 0.0
                || m.tendon_damping()[t] != 0.0
                || m.tendon_frictionloss()[t] != 0.0
                || m.tendon_limited()[t] != 0;
            if passive && tendon_touches(t as i32) {
                return self.fail(format!(
                    "tendon #{t} acts on the chain's joints (stiffness, damping, friction or limits), which the chain does not model"
                ));
            }
        }
        Ok(())
    }

    /// A chain whose M(q) + armature is singular has no forward dynamics.
    fn refuse_singular(&self, joints: &[RobotJoint]) -> Result<(), MujocoError> {
        let limits: Vec<_> = joints.iter().map(|j| j.limits).collect();
        for q in urdf::configurations(&limits) {
            let m = inertia_of(joints, &q);
            let eigenvalues = m.symmetric_eigenvalues();
            let (least, largest) = (eigenvalues.min(), eigenvalues.max());
            if !(least > urdf::SINGULAR * largest) {
                return self.fail(format!(
                    "M(q) of the chain is singular at q = ({}) (eigenvalues {}): the moving bodies carry no inertia about or along some joint's axis",
                    q.iter().map(|x| format!("{x:.3}")).collect::<Vec<_>>().join(", "),
                    eigenvalues.iter().map(|x| format!("{x:.3e}")).collect::<Vec<_>>().join(", ")
                ));
            }
        }
        Ok(())
    }
}

/// M(q) + diag(armature) of the joints, for 1 to MAX_JOINTS of them.
fn inertia_of(joints: &[RobotJoint], q: &[f64]) -> DMatrix<f64> {
    macro_rules! each {
        ($($n:literal)*) => {
            match joints.len() {
                $($n => {
                    let chain: [ChainJoint; $n] = std::array::from_fn(|i| joints[i].joint);
                    let armature: [f64; $n] = std::array::from_fn(|i| joints[i].armature);
                    let m = Chain::<$n>::new(chain, Vector3::zeros())
                        .with_armature(armature)
                        .inertia(&Vector::<$n>::from_column_slice(q));
                    DMatrix::from_column_slice($n, $n, m.as_slice())
                })*
                n => unreachable!("a chain of {n} joints: at most {MAX_JOINTS} are read"),
            }
        };
    }
    each!(1 2 3 4 5 6 7 8 9 10 11 12)
}
