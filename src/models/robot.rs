//! Any serial arm from a URDF as a controller FMU, a plant FMU and the closed loop of both. The
//! parts' interfaces are the declarations of models/declaration.rs crossed with the arm's n
//! joints (units per joint type: rad or m, N·m or N, starts from the URDF's limits and dynamics):
//! what the paper's FMUs have per joint, without the paper arm's own parameters, with a chain's
//! (payload, gravity vector, URDF friction, a constant fault size); the loop's is composed from
//! theirs as the paper's ArmClosedLoop is (models/closed_loop.rs). The same declarations serve
//! the packager, which writes the XML, and the instance, which rebuilds it from the FMU's
//! resources and checks the GUID.

use super::closed_loop::{self, ClosedLoop, Wiring};
use super::controller::{NominalArm, SampledController};
use super::declaration::{ArmFacts, JointFacts, CHAIN, CONTROLLER, PLANT};
use super::joints::read;
use super::plant::{SimulatedArm, TrueArm};
use crate::core::chain::{Chain, JointKind, MassProperties};
use crate::core::num::Num;
use crate::core::trajectory::Reference;
use crate::core::uncertainty::{FaultTiming, JointFault, JointUncertainty};
use crate::fmu::compose::compose;
use crate::fmu::declaration::Declaration;
use crate::fmu::description::{Experiment, Header, ModelDescription};
use crate::fmu::store::Values;
use crate::resources::{self, settings};
use crate::urdf::{self, Ends, Robot};
use nalgebra::{Matrix3, Vector3};
use std::path::Path;
use std::sync::Mutex;

/// Calls `$m!` with every joint count a robot FMU may have: each is its own compiled model, and
/// this list is the one place that says which.
macro_rules! joint_counts {
    ($m:ident) => {
        $m!(1 2 3 4 5 6 7 8 9 10 11 12)
    };
}
pub(crate) use joint_counts;

macro_rules! largest {
    ($($n:literal)*) => { [$($n),*][[$($n),*].len() - 1] };
}

/// The largest number of joints a robot FMU may have.
pub const MAX_JOINTS: usize = joint_counts!(largest);
// The reader refuses longer chains with a message; every chain it accepts has its model.
const _: () = assert!(MAX_JOINTS == urdf::MAX_JOINTS);

/// The files a robot FMU carries in `resources/`.
pub const URDF_RESOURCE: &str = "arm.urdf";
pub const SETTINGS_RESOURCE: &str = "arm.ini";

/// The keys of arm.ini, in the order written.
const SETTINGS_KEYS: [&str; 4] = ["name", "file", "base", "tip"];

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    Controller,
    Plant,
    /// Both wired in one FMU.
    ClosedLoop,
}

impl Role {
    /// The two FMUs a closed loop is made of.
    pub const PARTS: [Role; 2] = [Role::Controller, Role::Plant];
    pub const ALL: [Role; 3] = [Role::Controller, Role::Plant, Role::ClosedLoop];

    fn suffix(self) -> &'static str {
        match self {
            Role::Controller => "Controller",
            Role::Plant => "Plant",
            Role::ClosedLoop => "ClosedLoop",
        }
    }

    /// The variables this role declares itself, for a chain of `joints` joints: all of a part's;
    /// a closed loop's own (its monitor), its parts' being composed in.
    pub const fn declaration(self, joints: usize) -> Declaration {
        let entries = match self {
            Role::Controller => CONTROLLER,
            Role::Plant => PLANT,
            Role::ClosedLoop => return closed_loop::monitor(joints),
        };
        Declaration { entries, variant: CHAIN, joints }
    }
}

/// A robot's FMU as the packager names it: the arm, its name and where it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotSpec {
    pub name: String,
    /// The URDF's file name, for messages and the documentation.
    pub file: String,
    pub urdf: String,
    /// The chain, with its base and tip links as found (`robot.base`, `robot.tip`: what arm.ini
    /// records, so that an instance rebuilds the same chain whether or not they were given).
    pub robot: Robot,
}

impl RobotSpec {
    /// Parses `urdf` (named `file`) from its root to `tip`; the name defaults to the URDF's robot
    /// name.
    pub fn new(file: &str, urdf: &str, name: Option<&str>, tip: Option<&str>) -> Result<RobotSpec, String> {
        RobotSpec::choose(file, urdf, name, Ends { base: None, tip })
    }

    /// Parses `urdf` (named `file`) between `ends`; the name defaults to the URDF's robot name
    /// with its first letter capitalised.
    pub fn choose(file: &str, urdf: &str, name: Option<&str>, ends: Ends) -> Result<RobotSpec, String> {
        // The file name is written into modelDescription.xml and the documentation.
        if let Some(c) = urdf::not_xml(file) {
            return Err(format!(
                "the URDF file name {} holds the character U+{:04X}, which XML 1.0 cannot carry: rename the file",
                urdf::shown(file),
                c as u32
            ));
        }
        let robot = urdf::parse(file, urdf, ends).map_err(|e| e.to_string())?;
        let name = match name {
            Some(n) => n.to_string(),
            None => {
                let mut chars = robot.name.chars();
                chars.next().map(|c| c.to_uppercase().chain(chars).collect()).unwrap_or_default()
            }
        };
        let valid = name.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
            && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !valid {
            return Err(format!(
                "the FMU name {} must start with a letter and hold only letters, digits and _ (give one with --name)",
                urdf::shown(&name)
            ));
        }
        // ArmController.fmu and ArmPlant.fmu are the paper's: a robot must not overwrite them.
        if name == "Arm" {
            return Err(format!("the FMU name \"{name}\" would give the paper's FMUs' names ({name}Controller, {name}Plant): choose another with --name"));
        }
        Ok(RobotSpec { name, file: file.to_string(), urdf: urdf.to_string(), robot })
    }

    /// Reads the URDF at `path` as [`crate::resources::read_text`] does (a regular file, at most
    /// 64 MiB, UTF-8) and parses it between `ends`. Its file name must be UTF-8: it is written
    /// into the FMUs.
    pub fn from_file(path: &Path, name: Option<&str>, ends: Ends) -> Result<RobotSpec, String> {
        let file = match path.file_name().map(|f| f.to_str()) {
            Some(Some(f)) => f.to_string(),
            Some(None) => {
                return Err(format!("the URDF file name of {} is not UTF-8: rename the file", path.display()))
            }
            None => return Err(format!("{} names no file", path.display())),
        };
        RobotSpec::choose(&file, &resources::read_text(path)?, name, ends)
    }

    /// resources/arm.ini: what, besides the URDF, rebuilds this spec (the chain's base and tip
    /// as found, so that defaults need not be found again). Every value round-trips (see
    /// resources::settings).
    pub fn settings(&self) -> String {
        let r = &self.robot;
        settings::write(&[("name", &self.name), ("file", &self.file), ("base", &r.base), ("tip", &r.tip)])
    }

    /// The spec an FMU's resources folder holds, both files read as [`crate::resources::read_text`]
    /// does.
    pub fn from_resources(resources: &Path) -> Result<RobotSpec, String> {
        let ini = resources.join(SETTINGS_RESOURCE);
        let [name, file, base, tip] =
            settings::read(&ini.display().to_string(), &resources::read_text(&ini)?, SETTINGS_KEYS)?;
        let urdf = resources::read_text(&resources.join(URDF_RESOURCE))?;
        RobotSpec::choose(&file, &urdf, Some(&name), Ends { base: Some(&base), tip: Some(&tip) })
    }

    /// The name, file, base and tip an arm.ini holds (the packager compares them with an FMU it
    /// would overwrite).
    pub fn settings_of(file: &str, text: &str) -> Result<[String; 4], String> {
        settings::read(file, text, SETTINGS_KEYS)
    }

    pub fn model_identifier(&self, role: Role) -> String {
        format!("{}{}", self.name, role.suffix())
    }
}

/// What the declaration needs of this arm.
fn facts(spec: &RobotSpec) -> ArmFacts {
    let r = &spec.robot;
    let joints = r
        .joints
        .iter()
        .map(|j| JointFacts {
            name: Some(j.name.clone()),
            prismatic: j.joint.kind == JointKind::Prismatic,
            effort: j.effort,
            damping: j.damping,
            friction: j.friction,
        })
        .collect();
    ArmFacts { joints, tip: r.tip.clone(), base: r.base.clone(), gravity: r.gravity.into() }
}

/// The interface of `role` for this arm: the declaration crossed with its joints (for the closed
/// loop, the parts' composed with its monitor's), sealed with a GUID that hashes the URDF and its
/// settings too. The XML names no mass, length or inertia: an FMU whose resources/arm.urdf was
/// edited (other dynamics behind the same interface) is refused at instantiation rather than
/// simulating an arm its description does not document.
pub fn describe(role: Role, spec: &RobotSpec) -> ModelDescription {
    let r = &spec.robot;
    let n = r.joints.len();
    let arm = format!("the {n}-joint arm {} ({}, chain {} to {})", r.name, spec.file, r.root, r.tip);
    let description = match role {
        Role::Controller => format!("Extended state observer and computed-torque fault-tolerant controller (Tran et al., Actuators 2024, 13, 207) for {arm}"),
        Role::Plant => format!("Rigid-body model with friction and injected actuator faults for {arm}"),
        Role::ClosedLoop => format!(
            "The {} and the {} of {arm} wired in one FMU (plant q to controller q, controller tau to plant tau), \
             stepped together at the controller's sample period inside each communication step",
            spec.model_identifier(Role::Controller),
            spec.model_identifier(Role::Plant)
        ),
    };
    let controller_period = Role::Controller.declaration(n).start("sample_period", 0);
    let header = Header {
        model_identifier: spec.model_identifier(role),
        description,
        experiment: Experiment { start: 0.0, stop: 30.0, step: 0.001 },
        fixed_internal_step_size: (role != Role::Plant).then_some(controller_period),
    };
    let facts = facts(spec);
    let unsealed = match role {
        Role::ClosedLoop => {
            let (controller, plant) = (describe(Role::Controller, spec), describe(Role::Plant, spec));
            let parts = closed_loop::parts(&controller, &plant);
            let layout = closed_loop::layout(&Role::Controller.declaration(n), &Role::Plant.declaration(n));
            // The monitor's per-joint units follow the joints (m for a prismatic one).
            compose(header, &parts, &layout, &closed_loop::WIRES, &role.declaration(n), &facts)
        }
        _ => role.declaration(n).describe(header, &facts),
    };
    unsealed.seal(&[&spec.urdf, &spec.settings()]).expect("a robot's declaration passes its checks")
}

/// One robot FMU's interface, built once per process and kept for its lifetime (an instance's
/// description is `&'static`; a process holds a handful of robots).
#[derive(Debug)]
pub struct RobotInterface {
    pub role: Role,
    pub spec: RobotSpec,
    pub description: ModelDescription,
}

/// The robot interfaces built so far in this process.
static INTERFACES: Mutex<Vec<&'static RobotInterface>> = Mutex::new(Vec::new());

/// The interface of `role` for this arm, built on first use.
pub fn interface(role: Role, spec: &RobotSpec) -> &'static RobotInterface {
    let find = || {
        let built = INTERFACES.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        built.iter().copied().find(|i| i.role == role && i.spec == *spec)
    };
    if let Some(found) = find() {
        return found;
    }
    // Built without the lock held: describing a robot takes a while.
    let description = describe(role, spec);
    let mut built = INTERFACES.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    // Another thread may have built it meanwhile: one interface per role and arm.
    if let Some(found) = built.iter().copied().find(|i| i.role == role && i.spec == *spec) {
        return found;
    }
    let made: &'static RobotInterface = Box::leak(Box::new(RobotInterface { role, spec: spec.clone(), description }));
    built.push(made);
    made
}

/// Where a chain's nominal or true model sits in its values: gravity and payload.
#[derive(Debug, Clone, Copy)]
struct ChainSlots {
    gravity: [usize; 3],
    payload_mass: usize,
    payload_com: [usize; 3],
}

impl ChainSlots {
    const fn of(d: &Declaration) -> Self {
        ChainSlots {
            gravity: d.slots("gravity"),
            payload_mass: d.slot("payload.mass", 0),
            payload_com: d.slots("payload.com"),
        }
    }
}

/// The URDF's chain under `gravity[1..3]`, with `payload.mass` at `payload.com` on its last link.
fn chain<const N: usize>(robot: &Robot, values: Values, slots: &ChainSlots) -> Result<Chain<N>, String> {
    let r = values.real;
    let gravity = Vector3::from(read(r, &slots.gravity).into_owned());
    let mass = r[slots.payload_mass];
    let centre = Vector3::from(read(r, &slots.payload_com).into_owned());
    let mut chain =
        robot.chain::<N>(gravity).ok_or_else(|| format!("the arm has {} joints, not {N}", robot.joints.len()))?;
    if mass != 0.0 {
        // payload.com is given in the tip link's frame; the chain's last link frame is the last
        // moving link's.
        let tip = &robot.tip_pose;
        let centre = tip.translation + tip.rotation * centre;
        let last = &mut chain.joints[N - 1];
        let with_payload = urdf::combine(&last.link, &MassProperties { mass, centre, inertia: Matrix3::zeros() });
        // A negative payload can remove no more than the link has: M(q) must stay positive definite.
        let inertia_ok = with_payload.inertia.symmetric_eigenvalues().iter().all(|&l| l >= 0.0);
        if !(with_payload.mass > 0.0 && inertia_ok) {
            return Err(format!(
                "payload.mass = {} kg at payload.com = ({}, {}, {}) m leaves the last link {} with mass {} kg{}: M(q) would not be positive definite",
                Num(mass),
                Num(centre.x),
                Num(centre.y),
                Num(centre.z),
                robot.joints[N - 1].child_link,
                Num(with_payload.mass),
                if inertia_ok { "" } else { " and an indefinite inertia" }
            ));
        }
        last.link = with_payload;
        chain = Chain::new(chain.joints, gravity);
    }
    Ok(chain)
}

/// Where a chain plant's friction and faults sit in its values.
#[derive(Debug, Clone, Copy)]
struct JointSlots<const N: usize> {
    fault: usize,
    incipient: [[usize; N]; 3],
    abrupt: [[usize; N]; 3],
    viscous: [usize; N],
    coulomb: [usize; N],
}

impl<const N: usize> JointSlots<N> {
    const fn of(d: &Declaration) -> Self {
        JointSlots {
            fault: d.slot("fault", 0),
            incipient: [d.slots("incipient.Tf"), d.slots("incipient.rate"), d.slots("incipient.theta")],
            abrupt: [d.slots("abrupt.Tf"), d.slots("abrupt.rate"), d.slots("abrupt.theta")],
            viscous: d.slots("friction.viscous"),
            coulomb: d.slots("friction.coulomb"),
        }
    }
}

/// An arm from a URDF with N joints.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UrdfArm<const N: usize>;

impl<const N: usize> UrdfArm<N> {
    const NOMINAL: ChainSlots = ChainSlots::of(&Role::Controller.declaration(N));
    const TRUE: ChainSlots = ChainSlots::of(&Role::Plant.declaration(N));
    const JOINTS: JointSlots<N> = JointSlots::of(&Role::Plant.declaration(N));
}

/// N³ for the costs of the chain's dynamics (CRBA, RNEA and a Cholesky solve dominate).
const fn cubed(n: usize) -> f64 {
    (n * n * n) as f64
}

impl<const N: usize> NominalArm<N> for UrdfArm<N> {
    const VARIANT: u8 = CHAIN;
    // 0.8 µs at 6 joints, 1.0 µs at 7 (UR5, Panda).
    const TICK_NS: f64 = 200.0 + 4.0 * cubed(N);
    type Resources = &'static Robot;
    type Arm = Chain<N>;

    fn nominal(robot: &'static Robot, values: Values) -> Result<Chain<N>, String> {
        chain(robot, values, &Self::NOMINAL)
    }

    fn trajectory(_: f64) -> Option<Reference<N>> {
        None
    }
}

impl<const N: usize> TrueArm<N> for UrdfArm<N> {
    const VARIANT: u8 = CHAIN;
    // 1.6 µs at 2 joints, 9.4 at 6, 14.3 at 7 (Prism, UR5, Panda; the exponential step of a damped
    // arm costs no more: 9.9 µs for the xArm7).
    const SUBSTEP_NS: f64 = 1200.0 + 40.0 * cubed(N);
    type Resources = &'static Robot;
    type Arm = Chain<N>;
    type Uncertainty = JointUncertainty<N>;

    fn arm(robot: &'static Robot, values: Values) -> Result<Chain<N>, String> {
        chain(robot, values, &Self::TRUE)
    }

    fn uncertainty(_: &'static Robot, values: Values) -> Result<JointUncertainty<N>, String> {
        let (s, r) = (&Self::JOINTS, values.real);
        let profile = |[tf, rate, theta]: &[[usize; N]; 3]| JointFault::Active {
            timing: FaultTiming { onset: read(r, tf), rate: read(r, rate) },
            theta: read(r, theta),
        };
        let fault = match values.integer[s.fault] {
            0 => JointFault::None,
            1 => profile(&s.incipient),
            2 => profile(&s.abrupt),
            other => return Err(format!("fault = {other} is not none (0), incipient (1) or abrupt (2)")),
        };
        Ok(JointUncertainty { viscous: read(r, &s.viscous), coulomb: read(r, &s.coulomb), fault })
    }
}

impl<const N: usize> Wiring<N> for UrdfArm<N> {
    type Controller = UrdfArm<N>;
    type Plant = UrdfArm<N>;
}

pub type RobotController<const N: usize> = SampledController<N, UrdfArm<N>>;
pub type RobotPlant<const N: usize> = SimulatedArm<N, UrdfArm<N>>;
pub type RobotClosedLoop<const N: usize> = ClosedLoop<N, UrdfArm<N>>;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::Manipulator;
    use crate::fmu::store::Store;

    const ARM: &str = include_str!("../../tests/urdf/three_joint_arm.urdf");

    /// The chain of `spec` with a payload of `mass` at `com`, as the plant FMU builds it.
    fn loaded(spec: &RobotSpec, mass: f64, com: [f64; 3]) -> Chain<3> {
        let mut store = Store::start(&interface(Role::Plant, spec).description);
        let slots = UrdfArm::<3>::TRUE;
        store.real[slots.payload_mass] = mass;
        for (slot, x) in slots.payload_com.into_iter().zip(com) {
            store.real[slot] = x;
        }
        chain::<3>(&spec.robot, store.values(), &slots).unwrap()
    }

    #[test]
    fn the_payload_centre_is_in_the_tip_links_frame() {
        // The tool sits 0.25 m along x of the forearm (a fixed joint): a payload at the tool's
        // origin is one 0.25 m out on the forearm.
        let to_tool = RobotSpec::new("three_joint_arm.urdf", ARM, Some("T"), Some("tool")).unwrap();
        let to_forearm = RobotSpec::new("three_joint_arm.urdf", ARM, Some("F"), None).unwrap();
        assert_eq!(to_forearm.robot.tip, "forearm");
        let (a, b) = (loaded(&to_tool, 1.2, [0.0, 0.0, 0.0]), loaded(&to_forearm, 1.2, [0.25, 0.0, 0.0]));
        let unloaded = loaded(&to_forearm, 0.0, [0.0; 3]);
        let (q, qd) = (crate::core::Vector::<3>::new(0.3, -0.7, 0.1), crate::core::Vector::<3>::new(0.5, 1.0, -0.2));
        assert!((a.inertia(&q) - b.inertia(&q)).abs().max() < 1e-12);
        assert!((a.bias(&q, &qd) - b.bias(&q, &qd)).abs().max() < 1e-12);
        assert!((a.inertia(&q) - unloaded.inertia(&q)).abs().max() > 1e-2, "the payload must matter");
    }
}
