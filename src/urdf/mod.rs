//! URDF in, a serial chain out: the links and joints from a base link (the root by default) to
//! a tip, with fixed joints merged into their parent link (mass properties moved by the
//! parallel-axis theorem), what hangs off the chain's moving links carried rigidly, and the joints
//! above the base held at zero, read when an arm's FMUs are packaged and when they are
//! instantiated. Three passes, each linear in the file and none recursive: `read` (the XML),
//! `tree` (links and joints by index), `chain` (the chain, checked where it moves). Every refusal
//! names the file, the element and why.

mod chain;
mod mass;
mod names;
mod pose;
mod read;
mod singular;
mod tree;

use crate::core::chain::{Chain, ChainJoint};
use nalgebra::Vector3;
use std::fmt;

pub use chain::ROOT_GRAVITY;
pub use mass::{combine, moved, MASSLESS};
pub use names::{listed, not_xml, shown};
pub use pose::Pose;
pub use singular::{configurations, SINGULAR};

/// The longest chain read: 8-joint arms on a torso joint exist (TIAGo), and a 12th joint leaves
/// room for a mobile base's.
pub const MAX_JOINTS: usize = 12;

#[derive(Debug, Clone, PartialEq)]
pub struct UrdfError {
    pub file: String,
    pub element: String,
    pub why: String,
}

impl fmt::Display for UrdfError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}: {}", self.file, self.element, self.why)
    }
}

impl std::error::Error for UrdfError {}

/// One movable joint of the chain, with the link it moves and the URDF's limits and dynamics.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotJoint {
    pub name: String,
    pub child_link: String,
    /// "revolute", "continuous" or "prismatic", as the URDF says.
    pub urdf_type: &'static str,
    pub joint: ChainJoint,
    /// `<limit effort>`, if given and positive (0 is taken as not given).
    pub effort: Option<f64>,
    /// `<limit lower upper>`; none for a continuous joint.
    pub limits: Option<(f64, f64)>,
    /// `<dynamics damping friction>`, 0 where absent.
    pub damping: f64,
    pub friction: f64,
    /// Rotor inertia reflected through the joint's drive (MuJoCo's armature; a URDF has none).
    pub armature: f64,
}

/// The chain of a URDF from a base link to a tip.
#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    pub name: String,
    /// The URDF's root link.
    pub root: String,
    /// Where the chain starts: the frame of its dynamics (the root unless chosen).
    pub base: String,
    pub tip: String,
    pub joints: Vec<RobotJoint>,
    /// The tip link's frame in the frame of the last moving link (fixed joints between them).
    pub tip_pose: Pose,
    /// Free fall in the base's frame: the URDF's (0, 0, −9.81) of the root frame, rotated by
    /// the joints from the root to the base held at zero.
    pub gravity: Vector3<f64>,
    /// The movable joints between the root and the base, held at zero.
    pub held: Vec<String>,
    /// The movable joints that hang off the chain's moving links, locked at zero.
    pub locked: Vec<String>,
    /// What the packager tells the user about the reading (joints held or locked, links not
    /// checked, point masses).
    pub notes: Vec<String>,
}

impl Robot {
    /// The chain as a fixed-size model of N joints, under `gravity` (in the base frame; the
    /// URDF's is [`Robot::gravity`]); `None` if the chain has another number of joints.
    pub fn chain<const N: usize>(&self, gravity: Vector3<f64>) -> Option<Chain<N>> {
        let joints: [ChainJoint; N] = self.joints.iter().map(|j| j.joint).collect::<Vec<_>>().try_into().ok()?;
        let armature: [f64; N] = self.joints.iter().map(|j| j.armature).collect::<Vec<_>>().try_into().ok()?;
        Some(Chain::new(joints, gravity).with_armature(armature))
    }

    /// How fast the URDF's viscous damping acts on this chain: the largest eigenvalue of
    /// M(q)⁻¹ D (D the joints' `<dynamics damping>`) at q = 0 and a few spreads inside the
    /// limits, in 1/s, with the joint whose damping dominates there (largest d_i / M_ii). A rate
    /// far above the plant's and the controller's sample rates makes the arm stiff.
    pub fn damping_rate(&self) -> (f64, Option<&RobotJoint>) {
        let chain: Vec<ChainJoint> = self.joints.iter().map(|j| j.joint).collect();
        let damping: Vec<f64> = self.joints.iter().map(|j| j.damping).collect();
        let limits: Vec<_> = self.joints.iter().map(|j| j.limits).collect();
        let (rate, q) = singular::damping_rate(&chain, &damping, &limits);
        let diagonal = singular::inertia(&chain, &q).diagonal();
        let dominant = (0..self.joints.len())
            .filter(|&i| damping[i] > 0.0)
            .max_by(|&a, &b| (damping[a] / diagonal[a]).total_cmp(&(damping[b] / diagonal[b])));
        (rate, dominant.map(|i| &self.joints[i]))
    }
}

/// Where the chain starts and ends; `None` for the defaults (the root; the leaf reached through
/// the most movable joints).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Ends<'a> {
    pub base: Option<&'a str>,
    pub tip: Option<&'a str>,
}

/// Parses a URDF and extracts the chain between `ends`: from the base (default the root) to the
/// tip (default: the leaf reached through the most movable joints; leaves hanging by fixed joints
/// off the same last movable link count as one, and that link is the tip).
pub fn parse(file: &str, text: &str, ends: Ends) -> Result<Robot, UrdfError> {
    let doc = read::document(file, text)?;
    let tree = tree::Tree::new(file, &doc)?;
    let find = |role: &str, name: &str| {
        tree.link(name).ok_or_else(|| UrdfError {
            file: file.to_string(),
            element: format!("{role} {}", shown(name)),
            why: format!(
                "is not a link of the file (it has {} links: {})",
                doc.links.len(),
                names::listed(doc.links.iter().map(|l| l.name.as_str()), 12)
            ),
        })
    };
    let base = match ends.base {
        Some(name) => find("base", name)?,
        None => tree.root,
    };
    let tip = match ends.tip {
        Some(name) => find("tip", name)?,
        None => chain::default_tip(file, &tree, base)?,
    };
    let name = doc.robot_name.clone().unwrap_or_else(|| "robot".into());
    chain::assemble(file, &tree, name, base, tip)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::arm2::TwoLinkArm;
    use crate::core::manipulator::{Manipulator, Vector};

    const PAPER_ARM: &str = include_str!("../../robots/paper_arm.urdf");

    #[test]
    fn the_papers_urdf_gives_the_closed_form_arm() {
        let robot = parse("paper_arm.urdf", PAPER_ARM, Ends::default()).unwrap();
        assert_eq!((robot.root.as_str(), robot.tip.as_str()), ("base", "link2"));
        assert_eq!(robot.joints.iter().map(|j| j.name.as_str()).collect::<Vec<_>>(), ["joint1", "joint2"]);
        assert_eq!((robot.joints[1].effort, robot.joints[0].limits), (Some(150.0), None));
        let chain = robot.chain::<2>(Vector3::new(0.0, 0.0, -9.81)).unwrap();
        let arm = TwoLinkArm::PAPER;
        for k in 0..1000 {
            let s = k as f64;
            let q = Vector::<2>::new((0.37 * s).sin() * 3.0, (0.91 * s + 0.2).cos() * 3.0);
            let qd = Vector::<2>::new((1.3 * s).cos() * 4.0, (0.57 * s).sin() * 5.0);
            assert!((chain.inertia(&q) - arm.inertia(&q)).abs().max() <= 1e-12 * 4.0);
            let bias = arm.coriolis(&q, &qd) + arm.gravity(&q);
            assert!((chain.bias(&q, &qd) - bias).abs().max() <= 1e-12 * (1.0 + bias.abs().max()));
        }
    }

    #[test]
    fn fixed_joints_merge_their_links_by_the_parallel_axis_theorem() {
        // A point mass of 1 kg at 0.5 m on link 2, added through a fixed joint, must act as if it
        // were part of link 2.
        let with_payload = PAPER_ARM.replace(
            "<link name=\"tool\"/>",
            "<link name=\"tool\"><inertial><origin xyz=\"-0.3 0 0\"/><mass value=\"1\"/><inertia ixx=\"1e-6\" ixy=\"0\" ixz=\"0\" iyy=\"1e-6\" iyz=\"0\" izz=\"1e-6\"/></inertial></link>",
        );
        let robot = parse("payload.urdf", &with_payload, Ends::default()).unwrap();
        let link = robot.joints[1].joint.link;
        assert!((link.mass - 2.3).abs() < 1e-12);
        assert!((link.centre.x - (1.3 * 0.4 + 1.0 * 0.5) / 2.3).abs() < 1e-12);
        let chain = robot.chain::<2>(Vector3::new(0.0, 0.0, -9.81)).unwrap();
        // Gravity on joint 2 at q = 0: g (m2 r2 + 1 · 0.5).
        let g = chain.gravity(&Vector::<2>::zeros());
        assert!((g[1] - 9.81 * (1.3 * 0.4 + 0.5)).abs() < 1e-9, "{g:?}");
    }

    #[test]
    fn what_is_not_a_serial_chain_is_refused_with_the_element_and_why() {
        let cases = [
            (
                PAPER_ARM.replace("type=\"revolute\"", "type=\"floating\""),
                "joint joint2: type floating is not supported between the base and the tip",
            ),
            (
                PAPER_ARM.replace("type=\"revolute\"", "type=\"planar\""),
                "joint joint2: type planar is not supported between the base and the tip",
            ),
            (
                PAPER_ARM.replace("<mass value=\"1.3\"/>", "<mass value=\"-1.3\"/>"),
                "link link2: mass -1.3 must be finite and not negative",
            ),
            (PAPER_ARM.replace("ixx=\"0.8\"", "ixx=\"-0.8\""), "link link2: the inertia"),
            (
                PAPER_ARM.replace("<child link=\"link2\"/>", "<child link=\"nowhere\"/>"),
                "joint joint2: names the child link nowhere",
            ),
            (
                PAPER_ARM
                    .replace("<parent link=\"link2\"/>", "<parent link=\"link1\"/>")
                    .replace("<child link=\"tool\"/>", "<child link=\"link2\"/>"),
                "link link2: is the child of both joint joint2 and joint tool_joint",
            ),
            (
                PAPER_ARM.replace("<origin xyz=\"1 0 0\"/>", "<origin xyz=\"1 0\"/>"),
                "joint joint2: xyz = \"1 0\" must be 3 numbers",
            ),
        ];
        // To the tool, so that a floating joint2 is on the chain rather than locked beside it.
        let to_tool = Ends { tip: Some("tool"), ..Ends::default() };
        for (text, expected) in cases {
            let err = parse("bad.urdf", &text, to_tool).unwrap_err().to_string();
            assert!(err.starts_with("bad.urdf: ") && err.contains(expected), "{err}");
        }
        let two_tips = PAPER_ARM.replace(
            "<link name=\"tool\"/>",
            "<link name=\"tool\"/><joint name=\"finger\" type=\"prismatic\"><parent link=\"link1\"/><child link=\"finger\"/><axis xyz=\"1 0 0\"/><limit effort=\"1\" lower=\"0\" upper=\"1\" velocity=\"1\"/></joint><link name=\"finger\"><inertial><mass value=\"0.1\"/><inertia ixx=\"1e-4\" ixy=\"0\" ixz=\"0\" iyy=\"1e-4\" iyz=\"0\" izz=\"1e-4\"/></inertial></link>",
        );
        let err = parse("two.urdf", &two_tips, Ends::default()).unwrap_err().to_string();
        assert!(err.contains("the tip is ambiguous") && err.contains("finger") && err.contains("link2"), "{err}");
        assert_eq!(
            parse("two.urdf", &two_tips, Ends { tip: Some("finger"), ..Ends::default() }).unwrap().joints.len(),
            2
        );
    }
}
