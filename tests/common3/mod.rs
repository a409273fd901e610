//! A tiny FMI 3.0 host for the integration tests: instantiates the FMUs through the exported
//! fmi3* functions and captures what they log. FMI 3.0's logMessage callback is a plain C
//! function (no format string), so it is written here; the instance environment each instance
//! gets is a pointer to its name, which tells the messages of the instances apart.
#![allow(dead_code)]

use fmi_sys::fmi3::*;
use ftc_fmu::fmi3::*;
use ftc_fmu::fmu::description::{Causality, Kind, ModelDescription, Scalar, TIME, TIME_NAME};
use ftc_fmu::fmu::edition::{Edition, Flavour};
use ftc_fmu::fmu::model::FixedModel;
use ftc_fmu::models::closed_loop::ArmClosedLoop;
use ftc_fmu::models::controller::ArmController;
use ftc_fmu::models::plant::ArmPlant;
use ftc_fmu::models::robot::{self, RobotSpec, Role};
use std::ffi::{CStr, CString};
use std::sync::Mutex;

pub const OK: fmi3Status = fmi3Status_fmi3OK;
pub const WARNING: fmi3Status = fmi3Status_fmi3Warning;
pub const DISCARD: fmi3Status = fmi3Status_fmi3Discard;
pub const ERROR: fmi3Status = fmi3Status_fmi3Error;
pub const FATAL: fmi3Status = fmi3Status_fmi3Fatal;

/// One logged message.
#[derive(Debug, Clone)]
pub struct Logged {
    pub instance: String,
    pub status: fmi3Status,
    pub category: String,
    pub message: String,
}

/// Everything logged, by every test thread.
static MESSAGES: Mutex<Vec<Logged>> = Mutex::new(Vec::new());

/// The FMI 3.0 logMessage callback: the environment is a `*const CString` naming the instance.
pub unsafe extern "C" fn log_message(
    environment: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let text =
        |p: fmi3String| if p.is_null() { String::new() } else { CStr::from_ptr(p).to_string_lossy().into_owned() };
    let instance =
        (environment as *const CString).as_ref().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    MESSAGES.lock().unwrap().push(Logged { instance, status, category: text(category), message: text(message) });
}

pub fn logged(instance: &str) -> Vec<Logged> {
    MESSAGES.lock().unwrap().iter().filter(|m| m.instance == instance).cloned().collect()
}

/// Messages logged so far by the instance with this name.
pub fn messages(instance: &str) -> Vec<String> {
    logged(instance).into_iter().map(|m| m.message).collect()
}

pub fn last_message(instance: &str) -> String {
    messages(instance).pop().unwrap_or_default()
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
}

const TEST_ROBOT: (&str, &str, &str) =
    ("ThreeJoint", "three_joint_arm.urdf", include_str!("../urdf/three_joint_arm.urdf"));

fn robot_spec() -> RobotSpec {
    RobotSpec::new(TEST_ROBOT.1, TEST_ROBOT.2, Some(TEST_ROBOT.0), None).expect("the test URDF is valid")
}

/// The resources folder of the test robot's FMUs, written once per process, as a plain path with
/// the trailing separator FMI 3.0 passes.
fn robot_resources() -> &'static CString {
    static DIR: std::sync::OnceLock<CString> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!(
            "ftc-fmu-test3-{}-{}",
            TEST_ROBOT.0,
            std::process::id()
        ));
        std::fs::create_dir_all(&dir).unwrap();
        let spec = robot_spec();
        std::fs::write(dir.join(robot::URDF_RESOURCE), &spec.urdf).unwrap();
        std::fs::write(dir.join(robot::SETTINGS_RESOURCE), spec.settings()).unwrap();
        CString::new(format!("{}/", dir.display())).unwrap()
    })
}

impl Which {
    /// The paper's models (the tests that know their variables by name).
    pub const ALL: [Which; 3] = [Which::Controller, Which::Plant, Which::ClosedLoop];
    /// Every kind of model, robots too.
    pub const EVERY: [Which; 6] = [
        Which::Controller,
        Which::Plant,
        Which::ClosedLoop,
        Which::RobotController,
        Which::RobotPlant,
        Which::RobotClosedLoop,
    ];

    pub fn description(self) -> &'static ModelDescription {
        match self {
            Which::Controller => ArmController::description(),
            Which::Plant => ArmPlant::description(),
            Which::ClosedLoop => ArmClosedLoop::description(),
            Which::RobotController => &robot::interface(Role::Controller, &robot_spec()).description,
            Which::RobotPlant => &robot::interface(Role::Plant, &robot_spec()).description,
            Which::RobotClosedLoop => &robot::interface(Role::ClosedLoop, &robot_spec()).description,
        }
    }

    /// The resource path to instantiate with, if the model needs one.
    pub fn resources(self) -> Option<&'static CString> {
        matches!(self, Which::RobotController | Which::RobotPlant | Which::RobotClosedLoop).then(robot_resources)
    }
    pub fn guid(self) -> &'static str {
        &self.description().guid
    }
    pub fn layout(self) -> Layout {
        self.layout_in(Flavour::Arrays)
    }
    /// Its variables as the description of this flavour declares them.
    pub fn layout_in(self, flavour: Flavour) -> Layout {
        Layout::new(self.description(), flavour)
    }
    /// The instantiationToken of its description in this flavour.
    pub fn token(self, flavour: Flavour) -> String {
        flavour.token(self.guid())
    }
    /// The FMI 3.0 value reference of a variable (an array's name or a scalar's).
    pub fn vr(self, name: &str) -> u32 {
        find(&self.layout(), name).0
    }
    /// How many values the variable holds.
    pub fn size(self, name: &str) -> usize {
        find(&self.layout(), name).1
    }
}

/// One FMI 3.0 variable as a host reads it from the description of a flavour: its name, value
/// reference and scalars.
#[derive(Debug)]
pub struct Fmi3Variable {
    pub name: &'static str,
    pub value_reference: u32,
    pub elements: Vec<&'static Scalar>,
    pub array: bool,
}

impl Fmi3Variable {
    pub fn kind(&self) -> Kind {
        self.elements[0].kind
    }
    pub fn causality(&self) -> Causality {
        self.elements[0].causality
    }
    /// How many values a get or set of it moves.
    pub fn size(&self) -> usize {
        self.elements.len()
    }
}

/// A model's FMI 3.0 variables in one flavour (`time` left out), as its edition numbers them.
#[derive(Debug)]
pub struct Layout {
    pub variables: Vec<Fmi3Variable>,
}

impl Layout {
    pub fn new(d: &'static ModelDescription, flavour: Flavour) -> Layout {
        let references = d.references(Edition::Fmi3(flavour));
        let variables = references
            .iter()
            .filter(|(_, t)| t.causality != Causality::Independent)
            .map(|(vr, t)| Fmi3Variable {
                name: d.name_of(t),
                value_reference: vr,
                elements: d.scalars[t.scalars()].iter().collect(),
                array: t.array,
            })
            .collect();
        Layout { variables }
    }
    pub fn get(&self, vr: u32) -> Option<&Fmi3Variable> {
        self.variables.iter().find(|v| v.value_reference == vr)
    }
    pub fn by_name(&self, name: &str) -> Option<&Fmi3Variable> {
        self.variables.iter().find(|v| v.name == name)
    }
}

/// A variable's value reference and how many values it holds, `time` too, as `layout` declares it.
fn find(layout: &Layout, name: &str) -> (u32, usize) {
    if name == TIME_NAME {
        return (TIME, 1);
    }
    let v = layout.by_name(name).unwrap_or_else(|| panic!("no FMI 3.0 variable {name}"));
    (v.value_reference, v.size())
}

/// Instantiates through fmi3InstantiateCoSimulation; `environment` must outlive the instance.
pub unsafe fn instantiate(
    name: &CString,
    token: &str,
    event_mode_used: bool,
    environment: *const CString,
    logger: fmi3LogMessageCallback,
) -> fmi3Instance {
    instantiate_with(name, token, None, event_mode_used, environment, logger)
}

/// The same with a resource path.
pub unsafe fn instantiate_with(
    name: &CString,
    token: &str,
    resources: Option<&CString>,
    event_mode_used: bool,
    environment: *const CString,
    logger: fmi3LogMessageCallback,
) -> fmi3Instance {
    let token = CString::new(token).unwrap();
    fmi3InstantiateCoSimulation(
        name.as_ptr(),
        token.as_ptr(),
        resources.map_or(std::ptr::null(), |r| r.as_ptr()),
        false,
        false,
        event_mode_used,
        false,
        std::ptr::null(),
        0,
        environment as fmi3InstanceEnvironment,
        logger,
        None,
    )
}

/// An instance, freed on drop.
pub struct Fmu {
    pub c: fmi3Instance,
    pub name: String,
    pub which: Which,
    /// The variables as the host read them (the description of the flavour it was instantiated in).
    pub layout: Layout,
    /// The instance environment: the name, at a stable address.
    env: Box<CString>,
}

unsafe impl Send for Fmu {}

impl Fmu {
    pub fn new(which: Which, name: &str) -> Fmu {
        Fmu::new_in(which, Flavour::Arrays, name)
    }

    /// Instantiated with the instantiationToken of the description of this flavour.
    pub fn new_in(which: Which, flavour: Flavour, name: &str) -> Fmu {
        let env = Box::new(CString::new(name).unwrap());
        let token = which.token(flavour);
        let c = unsafe { instantiate_with(&env, &token, which.resources(), false, &*env, Some(log_message)) };
        assert!(!c.is_null(), "instantiate failed: {:?}", messages(name));
        Fmu { c, name: name.to_string(), which, layout: which.layout_in(flavour), env }
    }

    /// Instantiated and initialised from t = 0: in Step Mode.
    pub fn ready(which: Which, name: &str) -> Fmu {
        let f = Fmu::new(which, name);
        assert_eq!(f.enter(0.0, None), OK, "{}", last_message(name));
        assert_eq!(f.exit(), OK, "{}", last_message(name));
        f
    }

    pub fn state(&self) -> State {
        unsafe { testing::state(self.c) }
    }

    pub fn enter(&self, start: f64, stop: Option<f64>) -> fmi3Status {
        unsafe { fmi3EnterInitializationMode(self.c, false, 0.0, start, stop.is_some(), stop.unwrap_or(0.0)) }
    }

    pub fn exit(&self) -> fmi3Status {
        unsafe { fmi3ExitInitializationMode(self.c) }
    }

    /// The value references of the variables (`time` too) and how many values they hold.
    pub fn vrs(&self, names: &[&str]) -> (Vec<u32>, usize) {
        let found: Vec<(u32, usize)> = names.iter().map(|n| find(&self.layout, n)).collect();
        (found.iter().map(|f| f.0).collect(), found.iter().map(|f| f.1).sum())
    }

    pub fn set_f64(&self, names: &[&str], values: &[f64]) -> fmi3Status {
        let (vr, _) = self.vrs(names);
        unsafe { fmi3SetFloat64(self.c, vr.as_ptr(), vr.len(), values.as_ptr(), values.len()) }
    }

    pub fn set_i32(&self, names: &[&str], values: &[i32]) -> fmi3Status {
        let (vr, _) = self.vrs(names);
        unsafe { fmi3SetInt32(self.c, vr.as_ptr(), vr.len(), values.as_ptr(), values.len()) }
    }

    pub fn set_bool(&self, names: &[&str], values: &[bool]) -> fmi3Status {
        let (vr, _) = self.vrs(names);
        unsafe { fmi3SetBoolean(self.c, vr.as_ptr(), vr.len(), values.as_ptr(), values.len()) }
    }

    /// The status of a read and the values it wrote (all the variables' values, in order).
    pub fn try_get_f64(&self, names: &[&str]) -> (fmi3Status, Vec<f64>) {
        let (vr, n) = self.vrs(names);
        let mut out = vec![f64::NAN; n];
        let status = unsafe { fmi3GetFloat64(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr(), n) };
        (status, out)
    }

    pub fn get_f64(&self, names: &[&str]) -> Vec<f64> {
        let (status, out) = self.try_get_f64(names);
        assert_eq!(status, OK, "{:?}", last_message(&self.name));
        out
    }

    pub fn get_i32(&self, names: &[&str]) -> Vec<i32> {
        let (vr, n) = self.vrs(names);
        let mut out = vec![i32::MIN; n];
        assert_eq!(
            unsafe { fmi3GetInt32(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr(), n) },
            OK,
            "{}",
            last_message(&self.name)
        );
        out
    }

    pub fn get_bool(&self, names: &[&str]) -> Vec<bool> {
        let (vr, n) = self.vrs(names);
        let mut out = vec![false; n];
        assert_eq!(
            unsafe { fmi3GetBoolean(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr(), n) },
            OK,
            "{}",
            last_message(&self.name)
        );
        out
    }

    /// fmi3DoStep with all its outputs: (status, eventHandlingNeeded, terminateSimulation,
    /// earlyReturn, lastSuccessfulTime).
    pub fn step_outputs(&self, t: f64, h: f64) -> (fmi3Status, bool, bool, bool, f64) {
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        let status = unsafe { fmi3DoStep(self.c, t, h, true, &mut event, &mut terminate, &mut early, &mut last) };
        (status, event, terminate, early, last)
    }

    pub fn step(&self, t: f64, h: f64) -> fmi3Status {
        self.step_outputs(t, h).0
    }

    /// Frees the instance now (the drop then does nothing).
    pub fn free(&mut self) {
        if !self.c.is_null() {
            unsafe { fmi3FreeInstance(self.c) };
            self.c = std::ptr::null_mut();
        }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        self.free();
        let _ = &self.env;
    }
}

/// The paper's loop through the FMI 3.0 C ABI from the instances' time `start`: get q, set q,
/// get tau, set tau, step both; `each` sees samples 0..=steps (the last one is not stepped).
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
        let q = plant.get_f64(&["q"]);
        assert_eq!(controller.set_f64(&["q"], &q), OK);
        let tau = controller.get_f64(&["tau"]);
        each(k, &q, &tau);
        if k == steps {
            break;
        }
        assert_eq!(plant.set_f64(&["tau"], &tau), OK);
        assert_eq!(controller.step(t, h), OK, "{}", last_message(&controller.name));
        assert_eq!(plant.step(t, h), OK, "{}", last_message(&plant.name));
        t += h;
    }
}

// FMU states --------------------------------------------------------------------------------

pub fn get_state(f: &Fmu) -> fmi3FMUState {
    let mut s: fmi3FMUState = std::ptr::null_mut();
    assert_eq!(unsafe { fmi3GetFMUState(f.c, &mut s) }, OK, "{}", last_message(&f.name));
    s
}

pub fn serialize(f: &Fmu, s: fmi3FMUState) -> Vec<u8> {
    let mut size = 0;
    assert_eq!(unsafe { fmi3SerializedFMUStateSize(f.c, s, &mut size) }, OK);
    let mut bytes = vec![0u8; size];
    assert_eq!(unsafe { fmi3SerializeFMUState(f.c, s, bytes.as_mut_ptr(), size) }, OK);
    bytes
}

pub fn deserialize(f: &Fmu, bytes: &[u8]) -> (fmi3Status, fmi3FMUState) {
    let mut s: fmi3FMUState = std::ptr::null_mut();
    let status = unsafe { fmi3DeserializeFMUState(f.c, bytes.as_ptr(), bytes.len(), &mut s) };
    (status, s)
}

pub fn free_state(f: &Fmu, mut s: fmi3FMUState) {
    assert_eq!(unsafe { fmi3FreeFMUState(f.c, &mut s) }, OK);
    assert!(s.is_null());
}
