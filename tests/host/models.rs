//! The models the tests run: every entry of the library's model table
//! (`ftc_fmu::models::registry::MODELS`), in the FMI versions it declares, and the FMUs of the
//! test robots (tests/urdf/three_joint_arm.urdf, robots/paper_arm.urdf) in every role and
//! version, as the packager writes them. A new entry of MODELS is here with no edit to the tests.

use super::description::Description;
use ftc_fmu::fmu::edition::Flavour;
use ftc_fmu::fmu::edition::FmiVersion;
use ftc_fmu::models::entry::ModelEntry;
use ftc_fmu::models::registry::MODELS;
use ftc_fmu::models::robot::{self, RobotSpec, Role};
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::{LazyLock, OnceLock};

/// The FMI versions (and FMI 3.0's two descriptions) an FMU can be written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Version {
    Fmi2,
    /// FMI 3.0 with the per-joint signals as arrays (target/fmu3/).
    Fmi3,
    /// FMI 3.0 with every element its own scalar (target/fmu3/scalars/).
    Fmi3Scalars,
}

impl Version {
    pub const ALL: [Version; 3] = [Version::Fmi2, Version::Fmi3, Version::Fmi3Scalars];

    pub fn is_fmi3(self) -> bool {
        self != Version::Fmi2
    }

    fn of(version: FmiVersion) -> &'static [Version] {
        match version {
            FmiVersion::Fmi2 => &[Version::Fmi2],
            FmiVersion::Fmi3 => &[Version::Fmi3, Version::Fmi3Scalars],
        }
    }
}

impl fmt::Display for Version {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(match self {
            Version::Fmi2 => "FMI 2.0",
            Version::Fmi3 => "FMI 3.0",
            Version::Fmi3Scalars => "FMI 3.0 (scalars)",
        })
    }
}

/// A URDF the tests package as robot FMUs.
#[derive(Debug)]
pub struct TestRobot {
    pub name: &'static str,
    pub file: &'static str,
    pub urdf: &'static str,
}

/// A small spatial arm (revolute, revolute, prismatic) and the paper's arm through the generic
/// chain.
pub const ROBOTS: [TestRobot; 2] = [
    TestRobot { name: "ThreeJoint", file: "three_joint_arm.urdf", urdf: include_str!("../urdf/three_joint_arm.urdf") },
    TestRobot { name: "PaperUrdf", file: "paper_arm.urdf", urdf: include_str!("../../robots/paper_arm.urdf") },
];

impl TestRobot {
    /// The robot as the packager makes it.
    pub fn spec(&self) -> RobotSpec {
        RobotSpec::new(self.file, self.urdf, Some(self.name), None).expect("the test URDF is valid")
    }

    /// A resources folder holding the robot as its FMUs carry it, written once per process.
    pub fn resources(&self) -> &'static Path {
        static WRITTEN: OnceLock<Vec<PathBuf>> = OnceLock::new();
        let dirs = WRITTEN.get_or_init(|| {
            ROBOTS
                .iter()
                .map(|r| {
                    let dir = super::scratch_root().join(format!("ftc-fmu-robot-{}-{}", r.name, std::process::id()));
                    std::fs::create_dir_all(&dir).unwrap();
                    let spec = r.spec();
                    std::fs::write(dir.join(robot::URDF_RESOURCE), &spec.urdf).unwrap();
                    std::fs::write(dir.join(robot::SETTINGS_RESOURCE), spec.settings()).unwrap();
                    dir
                })
                .collect()
        });
        &dirs[ROBOTS.iter().position(|r| std::ptr::eq(r, self)).expect("one of ROBOTS")]
    }
}

/// Where a model comes from.
pub enum Source {
    Entry(&'static ModelEntry),
    Robot(&'static TestRobot, Role),
    /// A robot of a test's own, with the resources its FMUs carry (or whatever a test put there).
    Spec(Box<RobotSpec>, Role, Option<PathBuf>),
    /// An unpacked FMU (its modelDescription.xml and resources/).
    Unpacked(PathBuf),
}

/// A model as the tests know it: its modelDescription.xml in each version it is written for, and
/// the resources folder its FMUs carry.
pub struct Model {
    pub identifier: String,
    pub source: Source,
    pub versions: Vec<Version>,
    descriptions: [OnceLock<Description>; 3],
}

impl fmt::Debug for Model {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(&self.identifier)
    }
}

impl Model {
    fn new(identifier: String, source: Source, versions: Vec<Version>) -> Model {
        Model { identifier, source, versions, descriptions: Default::default() }
    }

    /// The modelDescription.xml of this version, as the FMU carries it.
    pub fn xml(&self, version: Version) -> String {
        assert!(self.versions.contains(&version), "{} is not written for {version}", self.identifier);
        let neutral = match &self.source {
            Source::Entry(entry) => (entry.description)(),
            Source::Robot(r, role) => &robot::interface(*role, &r.spec()).description,
            Source::Spec(spec, role, _) => &robot::interface(*role, spec).description,
            Source::Unpacked(dir) => return std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap(),
        };
        match version {
            Version::Fmi2 => ftc_fmu::fmu::xml::fmi2::model_description(neutral),
            Version::Fmi3 => ftc_fmu::fmu::xml::fmi3::model_description(neutral, Flavour::Arrays),
            Version::Fmi3Scalars => ftc_fmu::fmu::xml::fmi3::model_description(neutral, Flavour::Scalars),
        }
    }

    /// The description of this version, read from its XML once.
    pub fn description(&self, version: Version) -> &Description {
        let k = Version::ALL.iter().position(|&v| v == version).unwrap();
        self.descriptions[k].get_or_init(|| Description::parse(&self.xml(version)))
    }

    /// The resources folder to instantiate with, if the FMU carries one the model reads.
    pub fn resources(&self) -> Option<PathBuf> {
        match &self.source {
            Source::Entry(_) => None,
            Source::Robot(r, _) => Some(r.resources().to_path_buf()),
            Source::Spec(_, _, dir) => dir.clone(),
            Source::Unpacked(dir) => Some(dir.join("resources")),
        }
    }

    /// The robot role, for a robot's FMU.
    pub fn role(&self) -> Option<Role> {
        match &self.source {
            Source::Robot(_, role) | Source::Spec(_, role, _) => Some(*role),
            _ => None,
        }
    }

    /// The serial chain's joint count of a robot or paper model, from its `q`.
    pub fn joints(&self) -> usize {
        let d = self.description(self.versions[0]);
        ["q", "plant.q", "controller.q_hat"].iter().find_map(|n| d.resolve(n)).map_or(0, |e| e.len())
    }

    /// The model's variables in the neutral description the crate writes its files from (the
    /// store slots the FMU states hold them in, which no modelDescription.xml tells).
    pub fn neutral(&self) -> &'static ftc_fmu::fmu::description::ModelDescription {
        match &self.source {
            Source::Entry(entry) => (entry.description)(),
            Source::Robot(r, role) => &robot::interface(*role, &r.spec()).description,
            Source::Spec(spec, role, _) => &robot::interface(*role, spec).description,
            Source::Unpacked(_) => panic!("an unpacked FMU has no neutral description here"),
        }
    }

    /// The FMU of `role` of a robot of a test's own, instantiated with the resources in `dir`
    /// (the spec's as its FMUs carry them, what the test made of them, or none), in every
    /// version.
    pub fn of_robot(spec: RobotSpec, role: Role, dir: Option<&Path>) -> &'static Model {
        let identifier = spec.model_identifier(role);
        let source = Source::Spec(Box::new(spec), role, dir.map(Path::to_path_buf));
        Box::leak(Box::new(Model::new(identifier, source, Version::ALL.to_vec())))
    }

    /// An FMU unpacked into `dir`, in the version its modelDescription.xml declares.
    pub fn unpacked(dir: &Path) -> &'static Model {
        let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap();
        let d = Description::parse(&xml);
        let version = if !d.is_fmi3() {
            Version::Fmi2
        } else if Flavour::of_token(&d.token).1 == Flavour::Scalars {
            Version::Fmi3Scalars
        } else {
            Version::Fmi3
        };
        Box::leak(Box::new(Model::new(d.model_identifier.clone(), Source::Unpacked(dir.to_path_buf()), vec![version])))
    }
}

static ALL: LazyLock<Vec<Model>> = LazyLock::new(|| {
    let entries = MODELS.iter().map(|&entry| {
        let versions = entry.versions.iter().flat_map(|&v| Version::of(v).iter().copied()).collect();
        Model::new((entry.description)().model_identifier.clone(), Source::Entry(entry), versions)
    });
    let robots = ROBOTS.iter().flat_map(|r| {
        Role::ALL.into_iter().map(move |role| {
            let identifier = r.spec().model_identifier(role);
            Model::new(identifier, Source::Robot(r, role), Version::ALL.to_vec())
        })
    });
    entries.chain(robots).collect()
});

/// Every model the tests run.
pub fn all() -> &'static [Model] {
    &ALL
}

/// The model with this identifier.
pub fn model(identifier: &str) -> &'static Model {
    all().iter().find(|m| m.identifier == identifier).unwrap_or_else(|| panic!("no model {identifier}"))
}

/// The controllers with the plants they are made for, whose two FMUs a host wires into a loop:
/// the paper's, and each test robot's.
pub fn loops() -> Vec<(&'static Model, &'static Model)> {
    let mut found = vec![(model("ArmController"), model("ArmPlant"))];
    for r in &ROBOTS {
        let spec = r.spec();
        found.push((model(&spec.model_identifier(Role::Controller)), model(&spec.model_identifier(Role::Plant))));
    }
    found
}

/// A model in one of its versions: what a test instantiates.
#[derive(Clone, Copy)]
pub struct Pair {
    pub version: Version,
    pub model: &'static Model,
}

impl fmt::Display for Pair {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "{} {}", self.version, self.model.identifier)
    }
}

impl fmt::Debug for Pair {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

impl PartialEq for Pair {
    fn eq(&self, other: &Pair) -> bool {
        self.version == other.version && std::ptr::eq(self.model, other.model)
    }
}

/// Every (version, model) pair: each model in each version it is written for.
pub fn pairs() -> impl Iterator<Item = Pair> {
    all().iter().flat_map(|model| model.versions.iter().map(move |&version| Pair { version, model }))
}

impl Pair {
    pub fn of(version: Version, identifier: &str) -> Pair {
        Pair { version, model: model(identifier) }
    }

    pub fn description(&self) -> &'static Description {
        self.model.description(self.version)
    }

    /// An instance through this version's C ABI, named after `label` (and made unique).
    pub fn instantiate(&self, label: &str) -> Box<dyn super::Host> {
        self.try_instantiate(label).unwrap_or_else(|why| panic!("{self}: instantiate failed: {why}"))
    }

    /// An instance, or the messages of the refusal.
    pub fn try_instantiate(&self, label: &str) -> Result<Box<dyn super::Host>, String> {
        Ok(match self.version {
            Version::Fmi2 => Box::new(super::fmi2::Fmi2::try_new(*self, label)?),
            Version::Fmi3 | Version::Fmi3Scalars => Box::new(super::fmi3::Fmi3::try_new(*self, label)?),
        })
    }

    /// Instantiated and initialised from t = 0: ready to step.
    pub fn ready(&self, label: &str) -> Box<dyn super::Host> {
        let f = self.instantiate(label);
        f.initialise();
        f
    }

    /// The same model in its other versions.
    pub fn others(&self) -> impl Iterator<Item = Pair> + '_ {
        self.model
            .versions
            .iter()
            .filter(move |&&v| v != self.version)
            .map(|&version| Pair { version, model: self.model })
    }
}
