//! The third pass: the serial chain from a base link to a tip link, as the dynamics see it.
//! Joints above the base are held at zero (they place the base, and so gravity in its frame);
//! everything that hangs off the chain's moving links rides along rigidly, with its joints
//! locked at zero, as a reduced model locks the joints it leaves out; what does not move with
//! the chain is not the chain's, and is not checked.

use super::mass::{self, combine, moved, Inertial, MASSLESS};
use super::names::{listed, shown};
use super::pose::{unit_axis, Pose};
use super::read::JointType;
use super::singular::singular_at;
use super::tree::Tree;
use super::{Robot, RobotJoint, UrdfError, MAX_JOINTS};
use crate::core::chain::{ChainJoint, JointKind, MassProperties};
use crate::core::num::Num;
use nalgebra::Vector3;

/// Free fall in the root link's frame, by the URDF convention.
pub const ROOT_GRAVITY: Vector3<f64> = Vector3::new(0.0, 0.0, -9.81);

/// How many names a note or a refusal lists before "and N more".
const LISTED: usize = 8;

struct Assembly<'t, 'd> {
    file: &'t str,
    tree: &'t Tree<'d>,
}

impl Assembly<'_, '_> {
    fn fail<T>(&self, element: impl Into<String>, why: impl Into<String>) -> Result<T, UrdfError> {
        Err(UrdfError { file: self.file.to_string(), element: element.into(), why: why.into() })
    }

    fn joint_element(&self, k: usize) -> String {
        format!("joint {}", shown(self.tree.joint_name(k)))
    }

    /// A floating or planar joint has no place in a chain nor in what it carries: locking a
    /// free body at zero would change the arm's physics (one above the base is held at zero).
    fn supported(&self, k: usize, place: &str) -> Result<(), UrdfError> {
        match self.tree.doc.joints[k].kind {
            kind @ (JointType::Floating | JointType::Planar) => self.fail(
                self.joint_element(k),
                format!(
                    "type {} is not supported {place}: a chain and what it carries have revolute, continuous, prismatic and fixed joints \
                     (one above the base is held at zero: choose the chain with --base and --tip)",
                    kind.word()
                ),
            ),
            _ => Ok(()),
        }
    }

    fn origin(&self, k: usize) -> Result<Pose, UrdfError> {
        Pose::of(&self.tree.doc.joints[k].origin).or_else(|why| self.fail(self.joint_element(k), why))
    }
}

/// The leaf reached from `base` through the most movable joints; leaves that hang by fixed joints
/// off the same last moving link count as one, and that link is the tip.
pub fn default_tip(file: &str, tree: &Tree, base: usize) -> Result<usize, UrdfError> {
    let fail = |why: String| Err(UrdfError { file: file.to_string(), element: "robot".into(), why });
    let order = tree.subtree(base);
    // Per link of the subtree: movable joints from the base, and the last link one of them moves.
    let mut depth = vec![(0usize, None::<usize>); tree.doc.links.len()];
    let mut best: (usize, Vec<usize>) = (0, Vec::new());
    let mut candidate = vec![false; tree.doc.links.len()];
    for &link in &order {
        let (count, last) = depth[link];
        let mut leaf = true;
        for k in tree.children(link) {
            leaf = false;
            let child = tree.joint_child[k];
            depth[child] = if tree.doc.joints[k].kind.movable() { (count + 1, Some(child)) } else { (count, last) };
        }
        let Some(last) = last.filter(|_| leaf) else { continue };
        // A link's count is its own: each enters the candidates once at most, and leaves them
        // once when a longer chain is found.
        if count > best.0 {
            best.1.iter().for_each(|&l| candidate[l] = false);
            best = (count, vec![last]);
            candidate[last] = true;
        } else if count == best.0 && !candidate[last] {
            best.1.push(last);
            candidate[last] = true;
        }
    }
    match best.1.as_slice() {
        [] => fail(format!("no movable joint lies below the base {}", shown(tree.link_name(base)))),
        [one] => Ok(*one),
        many => fail(format!(
            "the tip is ambiguous: {} links end a chain of {} movable joints from {} ({}); choose one with --tip (and where the arm starts with --base)",
            many.len(),
            best.0,
            shown(tree.link_name(base)),
            listed(many.iter().map(|&l| tree.link_name(l)), LISTED)
        )),
    }
}

/// The chain from `base` down to `tip`.
pub fn assemble(file: &str, tree: &Tree, name: String, base: usize, tip: usize) -> Result<Robot, UrdfError> {
    let a = Assembly { file, tree };
    let doc = tree.doc;
    let Some(path) = tree.path(base, tip) else {
        let above = tree.path(tree.root, tip).expect("every link is below the root");
        return a.fail(
            format!("tip {}", shown(tree.link_name(tip))),
            format!(
                "is not below the base {}: from the root {} it is reached through {}",
                shown(tree.link_name(base)),
                shown(tree.link_name(tree.root)),
                listed(above.iter().map(|&k| tree.joint_name(k)), LISTED)
            ),
        );
    };
    for &k in &path {
        a.supported(k, "between the base and the tip")?;
    }
    let moving: Vec<usize> = path.iter().copied().filter(|&k| doc.joints[k].kind.movable()).collect();
    let Some(&first) = moving.first() else {
        return a.fail(
            format!("tip {}", shown(tree.link_name(tip))),
            format!("is reached from the base {} through no movable joint", shown(tree.link_name(base))),
        );
    };
    if moving.len() > MAX_JOINTS {
        return a.fail(
            "robot",
            format!(
                "the chain from {} to {} has {} movable joints ({}); robot FMUs have 1 to {MAX_JOINTS}: choose a shorter chain with --base and --tip",
                shown(tree.link_name(base)),
                shown(tree.link_name(tip)),
                moving.len(),
                listed(moving.iter().map(|&k| tree.joint_name(k)), 12)
            ),
        );
    }

    // Above the base: the joints held at zero place it in the root's frame.
    let mut base_pose = Pose::IDENTITY;
    let mut held = Vec::new();
    for k in tree.path(tree.root, base).expect("every link is below the root") {
        base_pose = base_pose.then(&a.origin(k)?);
        if doc.joints[k].kind != JointType::Fixed {
            held.push(tree.joint_name(k).to_string());
        }
    }
    let gravity = base_pose.rotation.transpose() * ROOT_GRAVITY;

    // What moves with the chain: everything below the first moving joint. Each link's body is
    // its own inertial and all that hangs off it beside the path, folded bottom-up.
    let order = tree.subtree(tree.joint_child[first]);
    let mut on_path = vec![false; doc.joints.len()];
    path.iter().for_each(|&k| on_path[k] = true);
    let mut slot = vec![usize::MAX; doc.links.len()];
    order.iter().enumerate().for_each(|(s, &l)| slot[l] = s);
    let mut bodies: Vec<MassProperties> = vec![MASSLESS; order.len()];
    let mut kinds = vec![Inertial::Massless; order.len()];
    for (s, &link) in order.iter().enumerate().rev() {
        let mut body = match &doc.links[link].inertial {
            None => MASSLESS,
            Some(raw) => {
                let (properties, kind) =
                    mass::inertial(raw).or_else(|why| a.fail(format!("link {}", shown(tree.link_name(link))), why))?;
                kinds[s] = kind;
                properties
            }
        };
        for k in tree.children(link).filter(|&k| !on_path[k]) {
            a.supported(k, "on what the chain carries")?;
            body = combine(&body, &moved(&bodies[slot[tree.joint_child[k]]], &a.origin(k)?));
        }
        bodies[s] = body;
    }
    let locked: Vec<&str> = order
        .iter()
        .flat_map(|&l| tree.children(l))
        .filter(|&k| !on_path[k] && doc.joints[k].kind != JointType::Fixed)
        .map(|k| tree.joint_name(k))
        .collect();
    let with =
        |kind: Inertial| order.iter().zip(&kinds).filter(move |(_, &k)| k == kind).map(|(&l, _)| tree.link_name(l));

    // Along the path: fixed joints fold into the pose of the next moving joint and carry their
    // link's body into the last moving one.
    let mut joints: Vec<RobotJoint> = Vec::new();
    let mut pending = Pose::IDENTITY;
    for &k in &path {
        let j = &doc.joints[k];
        let child = tree.joint_child[k];
        pending = pending.then(&a.origin(k)?);
        if j.kind == JointType::Fixed {
            if let Some(last) = joints.last_mut() {
                last.joint.link = combine(&last.joint.link, &moved(&bodies[slot[child]], &pending));
            }
            continue;
        }
        let element = a.joint_element(k);
        let axis = unit_axis(&j.axis).or_else(|why| a.fail(&element, why))?;
        let limits = match (j.kind, j.lower, j.upper) {
            (JointType::Continuous, _, _) | (_, None, _) | (_, _, None) => None,
            (_, Some(lo), Some(hi)) if !(lo.is_finite() && hi.is_finite() && lo <= hi) => {
                return a.fail(
                    element,
                    format!("limit lower = {} and upper = {} must be finite with lower <= upper", Num(lo), Num(hi)),
                )
            }
            (_, Some(lo), Some(hi)) => Some((lo, hi)),
        };
        if let Some(e) = j.effort.filter(|e| !(e.is_finite() && *e >= 0.0)) {
            return a.fail(
                element,
                format!(
                    "limit effort = {} must be finite and not negative (0 or none: tau_max starts at its default)",
                    Num(e)
                ),
            );
        }
        let (damping, friction) = (j.damping.unwrap_or(0.0), j.friction.unwrap_or(0.0));
        // Negative friction would feed energy into the arm.
        if !(damping.is_finite() && damping >= 0.0 && friction.is_finite() && friction >= 0.0) {
            return a.fail(
                element,
                format!(
                    "dynamics damping = {} and friction = {} must not be negative, and must be finite",
                    Num(damping),
                    Num(friction)
                ),
            );
        }
        let kind = if j.kind == JointType::Prismatic { JointKind::Prismatic } else { JointKind::Revolute };
        joints.push(RobotJoint {
            name: j.name.clone(),
            child_link: tree.link_name(child).to_string(),
            urdf_type: j.kind.word(),
            joint: ChainJoint {
                kind,
                rotation: pending.rotation,
                translation: pending.translation,
                axis,
                link: bodies[slot[child]],
            },
            effort: j.effort.filter(|&e| e > 0.0),
            limits,
            damping,
            friction,
            armature: 0.0,
        });
        pending = Pose::IDENTITY;
    }
    refuse_singular(&a, &joints)?;

    let mut notes = Vec::new();
    if !held.is_empty() {
        notes.push(format!(
            "held at zero above the base {}: {} (the base frame, and gravity in it ({}, {}, {}) m/s2, follow from them)",
            shown(tree.link_name(base)),
            listed(held.iter().map(String::as_str), LISTED),
            Num(gravity.x), Num(gravity.y), Num(gravity.z)
        ));
    }
    if !locked.is_empty() {
        notes.push(format!(
            "locked at zero and carried rigidly by the chain (off its path): {}",
            listed(locked.iter().copied(), LISTED)
        ));
    }
    // The base itself, which never moves, goes without saying.
    let still = doc.links.len() - order.len();
    if still > 1 {
        let names = (0..doc.links.len()).filter(|&l| slot[l] == usize::MAX && l != base).map(|l| tree.link_name(l));
        notes.push(format!("not checked, since they do not move with the chain (above the base, fixed to it or in other branches): {} ({} in all)", listed(names, LISTED), still - 1));
    }
    if with(Inertial::PointMass).next().is_some() {
        notes.push(format!(
            "point masses (a mass, no rotational inertia), taken as pinocchio takes them: {}",
            listed(with(Inertial::PointMass), LISTED)
        ));
    }
    if with(Inertial::MasslessInertia).next().is_some() {
        notes.push(format!(
            "rotational inertia without mass, taken as pinocchio takes it: {}",
            listed(with(Inertial::MasslessInertia), LISTED)
        ));
    }
    Ok(Robot {
        name,
        root: tree.link_name(tree.root).to_string(),
        base: tree.link_name(base).to_string(),
        tip: tree.link_name(tip).to_string(),
        joints,
        tip_pose: pending,
        gravity,
        held,
        locked: locked.iter().map(|s| s.to_string()).collect(),
        notes,
    })
}

/// A chain whose M(q) is singular has no forward dynamics: refused, naming what carries no mass.
fn refuse_singular(a: &Assembly, joints: &[RobotJoint]) -> Result<(), UrdfError> {
    let chain: Vec<ChainJoint> = joints.iter().map(|j| j.joint).collect();
    let limits: Vec<_> = joints.iter().map(|j| j.limits).collect();
    let Some((q, eigenvalues, diagonal)) = singular_at(&chain, &limits) else { return Ok(()) };
    let massless = joints
        .iter()
        .filter(|j| j.joint.link.mass == 0.0 && j.joint.link.inertia.iter().all(|&x| x == 0.0))
        .map(|j| j.child_link.as_str());
    let largest = diagonal.iter().fold(0.0_f64, |m, &x| m.max(x));
    let idle = joints
        .iter()
        .zip(&diagonal)
        .filter(|(_, &d)| !(d > super::singular::SINGULAR * largest))
        .map(|(j, _)| j.name.as_str());
    let massless = listed(massless, LISTED);
    let why = if massless.is_empty() {
        "the links they move carry no inertia about or along their axes (point masses on the axis, or bodies that cancel)".to_string()
    } else {
        format!("the moving links {massless} carry no mass (no <inertial>, or mass 0 and inertia 0): give them their <inertial>")
    };
    a.fail(
        "robot",
        format!(
            "M(q) of the chain is singular at q = ({}) (eigenvalues {}): {}{}",
            q.iter().map(|&x| format!("{x:.3}")).collect::<Vec<_>>().join(", "),
            eigenvalues.iter().map(|x| format!("{x:.3e}")).collect::<Vec<_>>().join(", "),
            match listed(idle, LISTED) {
                names if names.is_empty() => String::new(),
                names => format!("the joints {names} move nothing with inertia about their axes; "),
            },
            why
        ),
    )
}
