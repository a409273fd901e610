//! A tiny host for the integration tests: instantiates the FMUs through the exported C functions
//! and captures what they log.
#![allow(dead_code)]

use fmi_sys::fmi2::logger::callback_logger_handler;
use fmi_sys::fmi2::*;
use ftc_fmu::fmi2::*;
use ftc_fmu::fmu::model::FixedModel;
use ftc_fmu::models::closed_loop::ArmClosedLoop;
use ftc_fmu::models::controller::ArmController;
use ftc_fmu::models::plant::ArmPlant;
use ftc_fmu::models::robot::{self, RobotSpec, Role};
use std::ffi::CString;
use std::path::PathBuf;
use std::sync::{Mutex, Once};

pub const OK: fmi2Status = fmi2Status_fmi2OK;
pub const WARNING: fmi2Status = fmi2Status_fmi2Warning;
pub const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;
pub const FATAL: fmi2Status = fmi2Status_fmi2Fatal;

/// (instance name, level, message) of everything logged, by every test thread.
static MESSAGES: Mutex<Vec<(String, log::Level, String)>> = Mutex::new(Vec::new());

struct Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        MESSAGES.lock().unwrap().push((record.target().to_string(), record.level(), record.args().to_string()));
    }
    fn flush(&self) {}
}

pub fn callbacks() -> fmi2CallbackFunctions {
    static INIT: Once = Once::new();
    INIT.call_once(|| {
        log::set_logger(&Capture).unwrap();
        log::set_max_level(log::LevelFilter::Trace);
    });
    fmi2CallbackFunctions {
        logger: Some(callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

/// Messages logged so far by the instance with this name.
pub fn messages(instance: &str) -> Vec<String> {
    MESSAGES.lock().unwrap().iter().filter(|(n, _, _)| n == instance).map(|(_, _, m)| m.clone()).collect()
}

pub fn last_message(instance: &str) -> String {
    messages(instance).pop().unwrap_or_default()
}

/// The longest step a Discard message names ("take steps of at most X s").
pub fn longest_step(message: &str) -> f64 {
    let at = message.find("take steps of at most ").expect("a Discard names the longest step") + 22;
    message[at..].split_whitespace().next().unwrap().parse().unwrap()
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Which {
    Controller,
    Plant,
    ClosedLoop,
    /// The robot FMUs of tests/urdf/three_joint_arm.urdf (revolute, revolute, prismatic).
    RobotController,
    RobotPlant,
    RobotClosedLoop,
    /// The robot FMUs of robots/paper_arm.urdf: the paper's arm through the generic chain.
    PaperUrdfController,
    PaperUrdfPlant,
}

/// The test robots: (name, file, URDF).
const TEST_ROBOT: (&str, &str, &str) =
    ("ThreeJoint", "three_joint_arm.urdf", include_str!("../urdf/three_joint_arm.urdf"));
const PAPER_URDF: (&str, &str, &str) = ("PaperUrdf", "paper_arm.urdf", include_str!("../../robots/paper_arm.urdf"));

/// A robot as the packager makes it.
pub fn robot_spec((name, file, urdf): (&str, &str, &str)) -> RobotSpec {
    RobotSpec::new(file, urdf, Some(name), None).expect("the test URDF is valid")
}

/// Where tests write their files: cargo's folder for them under target/ (gone with `cargo
/// clean`), or the system's for the examples and benches that share this module.
pub fn scratch_root() -> PathBuf {
    option_env!("CARGO_TARGET_TMPDIR").map_or_else(std::env::temp_dir, PathBuf::from)
}

/// A resources folder holding the robot, as its FMUs carry it.
pub fn robot_resources(robot: (&str, &str, &str)) -> PathBuf {
    let dir = scratch_root().join(format!("ftc-fmu-test-{}-{}", robot.0, std::process::id()));
    static WRITTEN: Mutex<Vec<String>> = Mutex::new(Vec::new());
    let mut written = WRITTEN.lock().unwrap();
    if !written.contains(&robot.0.to_string()) {
        std::fs::create_dir_all(&dir).unwrap();
        let spec = robot_spec(robot);
        std::fs::write(dir.join(robot::URDF_RESOURCE), &spec.urdf).unwrap();
        std::fs::write(dir.join(robot::SETTINGS_RESOURCE), spec.settings()).unwrap();
        written.push(robot.0.to_string());
    }
    dir
}

impl Which {
    pub const ALL: [Which; 8] = [
        Which::Controller,
        Which::Plant,
        Which::ClosedLoop,
        Which::RobotController,
        Which::RobotPlant,
        Which::RobotClosedLoop,
        Which::PaperUrdfController,
        Which::PaperUrdfPlant,
    ];

    fn robot(self) -> Option<(Role, (&'static str, &'static str, &'static str))> {
        match self {
            Which::RobotController => Some((Role::Controller, TEST_ROBOT)),
            Which::RobotPlant => Some((Role::Plant, TEST_ROBOT)),
            Which::RobotClosedLoop => Some((Role::ClosedLoop, TEST_ROBOT)),
            Which::PaperUrdfController => Some((Role::Controller, PAPER_URDF)),
            Which::PaperUrdfPlant => Some((Role::Plant, PAPER_URDF)),
            _ => None,
        }
    }

    pub fn guid(self) -> &'static str {
        &self.description().guid
    }

    /// The resource location to instantiate with (a file URI), if the model needs one.
    pub fn resource_location(self) -> Option<CString> {
        self.robot().map(|(_, robot)| CString::new(format!("file://{}", robot_resources(robot).display())).unwrap())
    }
    /// Value reference by variable name.
    pub fn vr(self, name: &str) -> u32 {
        self.variable(name).value_reference
    }
}

/// An instance, freed on drop.
pub struct Fmu {
    pub c: fmi2Component,
    pub name: String,
    pub which: Which,
    _callbacks: Box<fmi2CallbackFunctions>,
}

unsafe impl Send for Fmu {}

impl Fmu {
    pub fn new(which: Which, name: &str) -> Fmu {
        let callbacks = Box::new(callbacks());
        let cname = CString::new(name).unwrap();
        let guid = CString::new(which.guid()).unwrap();
        let resources = which.resource_location();
        let location = resources.as_ref().map_or(std::ptr::null(), |r| r.as_ptr());
        let c = unsafe {
            fmi2Instantiate(cname.as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), location, &*callbacks, 0, 0)
        };
        assert!(!c.is_null(), "instantiate failed: {:?}", messages(name));
        Fmu { c, name: name.to_string(), which, _callbacks: callbacks }
    }

    /// Instantiated, set up at t = 0 and initialised: ready to step.
    pub fn ready(which: Which, name: &str) -> Fmu {
        let f = Fmu::new(which, name);
        assert_eq!(f.setup(0.0, None), OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
        f
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> fmi2Status {
        unsafe { fmi2SetupExperiment(self.c, 0, 0.0, start, stop.is_some() as i32, stop.unwrap_or(0.0)) }
    }

    pub fn set_real(&self, names: &[&str], values: &[f64]) -> fmi2Status {
        let vr: Vec<u32> = names.iter().map(|n| self.which.vr(n)).collect();
        unsafe { fmi2SetReal(self.c, vr.as_ptr(), vr.len(), values.as_ptr()) }
    }

    pub fn set_integer(&self, names: &[&str], values: &[i32]) -> fmi2Status {
        let vr: Vec<u32> = names.iter().map(|n| self.which.vr(n)).collect();
        unsafe { fmi2SetInteger(self.c, vr.as_ptr(), vr.len(), values.as_ptr()) }
    }

    pub fn set_boolean(&self, names: &[&str], values: &[bool]) -> fmi2Status {
        let vr: Vec<u32> = names.iter().map(|n| self.which.vr(n)).collect();
        let v: Vec<i32> = values.iter().map(|&b| b as i32).collect();
        unsafe { fmi2SetBoolean(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }

    /// The status of a read and the values it wrote.
    pub fn try_get_real(&self, names: &[&str]) -> (fmi2Status, Vec<f64>) {
        let vr: Vec<u32> = names.iter().map(|n| self.which.vr(n)).collect();
        let mut out = vec![f64::NAN; vr.len()];
        let status = unsafe { fmi2GetReal(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        (status, out)
    }

    pub fn get_real(&self, names: &[&str]) -> Vec<f64> {
        let vr: Vec<u32> = names.iter().map(|n| self.which.vr(n)).collect();
        let mut out = vec![f64::NAN; vr.len()];
        let status = unsafe { fmi2GetReal(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        assert_eq!(status, OK, "{:?}", last_message(&self.name));
        out
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}

/// The paper's loop through the C ABI from the instances' time `start`: get q, set q, get tau,
/// set tau, step both; `each` sees samples 0..=steps (the last one is not stepped).
pub fn closed_loop(
    controller: &Fmu,
    plant: &Fmu,
    start: f64,
    h: f64,
    steps: usize,
    mut each: impl FnMut(usize, &[f64], &[f64]),
) {
    let mut t = start;
    for k in 0..=steps {
        let q = plant.get_real(&["q[1]", "q[2]"]);
        assert_eq!(controller.set_real(&["q[1]", "q[2]"], &q), OK);
        let tau = controller.get_real(&["tau[1]", "tau[2]"]);
        each(k, &q, &tau);
        if k == steps {
            break;
        }
        assert_eq!(plant.set_real(&["tau[1]", "tau[2]"], &tau), OK);
        assert_eq!(controller.step(t, h), OK, "{}", last_message(&controller.name));
        assert_eq!(plant.step(t, h), OK, "{}", last_message(&plant.name));
        t += h;
    }
}

// FMU states --------------------------------------------------------------------------------

pub fn get_state(f: &Fmu) -> fmi2FMUstate {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, OK);
    s
}

pub fn serialize(f: &Fmu, s: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(f.c, s, &mut size) }, OK);
    let mut bytes = vec![0u8; size];
    assert_eq!(unsafe { fmi2SerializeFMUstate(f.c, s, bytes.as_mut_ptr() as *mut fmi2Byte, size) }, OK);
    bytes
}

pub fn deserialize(f: &Fmu, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let status = unsafe { fmi2DeSerializeFMUstate(f.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s) };
    (status, s)
}

pub fn free_state(f: &Fmu, mut s: fmi2FMUstate) {
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut s) }, OK);
    assert!(s.is_null());
}

/// A serialized FMU state opened for tampering, the way an attacker with the layout would:
/// fields rewritten, then the checksum recomputed so that only the validation can refuse it.
pub struct Crafted {
    pub bytes: Vec<u8>,
    payload: usize,
    reals: usize,
    integers: usize,
}

impl Crafted {
    pub fn open(bytes: Vec<u8>) -> Crafted {
        let guid_len = u16::from_le_bytes([bytes[10], bytes[11]]) as usize;
        let payload = 12 + guid_len + 4;
        // state u16, time f64, stop flag u8, stop f64, outputs-stale u8, exchange u8, then the Real count.
        let real_count_at = payload + 2 + 8 + 1 + 8 + 1 + 1;
        let n_reals = u32::from_le_bytes(bytes[real_count_at..real_count_at + 4].try_into().unwrap()) as usize;
        let reals = real_count_at + 4;
        let integers = reals + 8 * n_reals + 4;
        Crafted { bytes, payload, reals, integers }
    }
    pub fn state_code(mut self, code: u16) -> Self {
        self.bytes[self.payload..self.payload + 2].copy_from_slice(&code.to_le_bytes());
        self
    }
    pub fn time(mut self, t: f64) -> Self {
        self.bytes[self.payload + 2..self.payload + 10].copy_from_slice(&t.to_le_bytes());
        self
    }
    pub fn stop_time(mut self, t: Option<f64>) -> Self {
        self.bytes[self.payload + 10] = t.is_some() as u8;
        self.bytes[self.payload + 11..self.payload + 19].copy_from_slice(&t.unwrap_or(0.0).to_le_bytes());
        self
    }
    pub fn real(mut self, slot: usize, x: f64) -> Self {
        let at = self.reals + 8 * slot;
        self.bytes[at..at + 8].copy_from_slice(&x.to_le_bytes());
        self
    }
    pub fn integer(mut self, slot: usize, x: i32) -> Self {
        let at = self.integers + 4 * slot;
        self.bytes[at..at + 4].copy_from_slice(&x.to_le_bytes());
        self
    }
    /// Where the model's own (dynamic) state starts: after the Integers, the Booleans and the
    /// dynamic state's length.
    fn dynamic(&self) -> usize {
        let count = |at: usize| u32::from_le_bytes(self.bytes[at..at + 4].try_into().unwrap()) as usize;
        let booleans = self.integers + 4 * count(self.integers - 4);
        booleans + 4 + count(booleans) + 4
    }
    /// The `index`-th f64 of the model's dynamic state (a controller's: x̂1, x̂2, ζ̂, the
    /// low-pass's previous, per joint; then α, the ramp's start per joint, the clock start, the
    /// held command per joint).
    pub fn dynamic_f64(mut self, index: usize, x: f64) -> Self {
        let at = self.dynamic() + 8 * index;
        self.bytes[at..at + 8].copy_from_slice(&x.to_le_bytes());
        self
    }
    /// A u64 of the dynamic state after `f64s` f64s (a controller's tick count).
    pub fn dynamic_u64(mut self, f64s: usize, x: u64) -> Self {
        let at = self.dynamic() + 8 * f64s;
        self.bytes[at..at + 8].copy_from_slice(&x.to_le_bytes());
        self
    }
    /// The bytes with a valid checksum.
    pub fn seal(mut self) -> Vec<u8> {
        let n = self.bytes.len() - 4;
        let checksum = crc32fast::hash(&self.bytes[..n]);
        self.bytes[n..].copy_from_slice(&checksum.to_le_bytes());
        self.bytes
    }
}

impl Which {
    /// The variable of this name (its store slot, kind, range).
    pub fn variable(self, name: &str) -> &'static ftc_fmu::fmu::description::Scalar {
        self.description().scalars.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}"))
    }
    pub fn description(self) -> &'static ftc_fmu::fmu::description::ModelDescription {
        match self {
            Which::Controller => ArmController::description(),
            Which::Plant => ArmPlant::description(),
            Which::ClosedLoop => ArmClosedLoop::description(),
            _ => {
                let (role, robot) = self.robot().expect("a robot");
                &robot::interface(role, &robot_spec(robot)).description
            }
        }
    }
}
