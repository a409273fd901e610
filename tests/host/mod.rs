//! One test host for every FMU of the library, in every FMI version it is written for: the
//! [`Host`] trait (instantiate, initialise, get and set by variable name and element, step, FMU
//! states, reset, terminate, free, the messages logged, the status as one [`Status`]),
//! implemented once per C ABI ([`fmi2::Fmi2`]; [`fmi3::Fmi3`], in the FMI 3.0 description with
//! arrays or the one without), over the models' table ([`models`]: every entry of
//! `ftc_fmu::models::registry::MODELS` and the test robots). A host learns a model's variables
//! from the modelDescription.xml its FMU carries ([`description`]), as every host does.
//!
//! Where the two C ABIs differ in what a test can observe (FMI 2.0's Error state is FMI 3.0's
//! Terminated, a discarded step leaves FMI 2.0 in StepFailed and FMI 3.0 in Step Mode, messages
//! name value references each in its version's terms), the difference is a method of the host.
#![allow(dead_code)]

pub mod description;
pub mod extremes;
pub mod fmi2;
pub mod fmi3;
pub mod models;
pub mod state_bytes;

pub use description::{Causality, Description, Element, Kind, Variability, Variable};
pub use ftc_fmu::fmu::lifecycle::State;
#[allow(unused_imports)]
pub use models::{all, pairs, Model, Pair, Version};

use std::collections::HashMap;
use std::sync::{LazyLock, Mutex};

/// The status of a call, whichever version made it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
}

// Each test binary uses some of them.
#[allow(unused_imports)]
pub use Status::{Discard as DISCARD, Error as ERROR, Fatal as FATAL, Ok as OK};

/// One message an instance logged. FMI 2.0's logger reaches the tests through fmi-sys, which
/// keeps no category and folds fmi2Fatal into the level of fmi2Error.
#[derive(Debug, Clone)]
pub struct Logged {
    pub status: Status,
    pub category: Option<String>,
    pub message: String,
}

/// Everything every instance logged, by instance name (unique per instance: see [`unique`]).
static LOGGED: LazyLock<Mutex<HashMap<String, Vec<Logged>>>> = LazyLock::new(Default::default);

pub fn record(instance: &str, logged: Logged) {
    LOGGED.lock().unwrap().entry(instance.to_string()).or_default().push(logged);
}

/// What the instance of this name logged so far.
pub fn logged(instance: &str) -> Vec<Logged> {
    LOGGED.lock().unwrap().get(instance).cloned().unwrap_or_default()
}

pub fn messages(instance: &str) -> Vec<String> {
    logged(instance).into_iter().map(|l| l.message).collect()
}

pub fn last_message(instance: &str) -> String {
    messages(instance).pop().unwrap_or_default()
}

/// An instance name of its own for `label`: tests run in parallel in one process and each
/// reads the messages of its instances by name.
pub fn unique(label: &str) -> String {
    static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    format!("{label} #{}", NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed))
}

/// The functions that take an instance called with a NULL one, and their statuses.
pub fn null_instance_calls(version: Version) -> Vec<(&'static str, Status)> {
    match version {
        Version::Fmi2 => fmi2::null_instance_calls(),
        Version::Fmi3 | Version::Fmi3Scalars => fmi3::null_instance_calls(),
    }
}

/// The longest step a Discard message names ("take steps of at most X s").
pub fn longest_step(message: &str) -> f64 {
    let at = message.find("take steps of at most ").expect("a Discard names the longest step") + 22;
    message[at..].split_whitespace().next().unwrap().parse().unwrap()
}

/// Where tests write their files: cargo's folder for them under target/ (gone with `cargo
/// clean`), or the system's for the examples and benches that share this module.
pub fn scratch_root() -> std::path::PathBuf {
    option_env!("CARGO_TARGET_TMPDIR").map_or_else(std::env::temp_dir, std::path::PathBuf::from)
}

/// The functions of the two C ABIs that take an instance, by one name for both where both have
/// them (FMI 2.0's fmi2GetReal is `GetFloat64`), and the version's own where only one has it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetFloat64,
    SetFloat64,
    GetInt32,
    SetInt32,
    GetBoolean,
    SetBoolean,
    GetString,
    SetString,
    GetFMUState,
    SetFMUState,
    FreeFMUState,
    SerializedFMUStateSize,
    SerializeFMUState,
    DeserializeFMUState,
    GetDirectionalDerivative,
    DoStep,
    /// A function only FMI 2.0 has.
    Fmi2(ftc_fmu::fmi2::Function),
    /// A function only FMI 3.0 has.
    Fmi3(ftc_fmu::fmi3::Function),
}

/// An FMU state a host holds (fmi2FMUstate, fmi3FMUState).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FmuState(pub *mut std::ffi::c_void);

unsafe impl Send for FmuState {}

impl FmuState {
    pub const NULL: FmuState = FmuState(std::ptr::null_mut());
    pub fn is_null(self) -> bool {
        self.0.is_null()
    }
}

/// The raw instance of either C ABI, for the tests of what only one version has.
#[derive(Debug, Clone, Copy)]
pub enum Raw {
    Fmi2(fmi_sys::fmi2::fmi2Component),
    Fmi3(fmi_sys::fmi3::fmi3Instance),
}

/// What fmi3DoStep says besides its status; FMI 2.0's fmi2DoStep says nothing more.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stepped {
    pub status: Status,
    /// eventHandlingNeeded, terminateSimulation, earlyReturn (FMI 3.0).
    pub flags: Option<(bool, bool, bool)>,
    /// lastSuccessfulTime (FMI 3.0).
    pub last_successful_time: Option<f64>,
}

/// An FMU instance through one version's C ABI, freed on drop.
pub trait Host: Send {
    fn pair(&self) -> Pair;
    /// The instance name it was instantiated with (and its messages are logged under).
    fn name(&self) -> &str;
    fn raw(&self) -> Raw;

    // The life cycle.
    /// fmi3EnterInitializationMode with the experiment; FMI 2.0: fmi2SetupExperiment, then
    /// fmi2EnterInitializationMode if that was OK.
    fn enter(&self, start: f64, stop: Option<f64>) -> Status;
    fn exit(&self) -> Status;
    fn do_step(&self, t: f64, h: f64) -> Stepped;
    fn terminate(&self) -> Status;
    fn reset(&self) -> Status;
    /// Frees the instance now (the drop then does nothing).
    fn free(&mut self);
    /// The instance's state, as the library holds it.
    fn state(&self) -> State;
    /// The instance's time: fmi2GetRealStatus(fmi2LastSuccessfulTime) or `time`, where the state
    /// allows reading it.
    fn time(&self) -> Option<f64>;

    // Values by the value references of this version's description, as the C functions take
    // them: FMI 2.0 has one count (`n_values` is not passed), FMI 3.0 two.
    fn get_f64_ptr(&self, vr: *const u32, n_vr: usize, values: *mut f64, n_values: usize) -> Status;
    fn set_f64_ptr(&self, vr: *const u32, n_vr: usize, values: *const f64, n_values: usize) -> Status;
    fn get_i32_ptr(&self, vr: *const u32, n_vr: usize, values: *mut i32, n_values: usize) -> Status;
    fn set_i32_ptr(&self, vr: *const u32, n_vr: usize, values: *const i32, n_values: usize) -> Status;
    /// Booleans as the bytes (FMI 3.0's bool) or ints (FMI 2.0's fmi2Boolean) of the version are
    /// converted from and to `bool` buffers of the count given.
    fn get_bool_ptr(&self, vr: *const u32, n_vr: usize, values: *mut bool, n_values: usize) -> Status;
    fn set_bool_ptr(&self, vr: *const u32, n_vr: usize, values: *const bool, n_values: usize) -> Status;

    /// Values of `kind` in the bytes of this version's C type for it (fmi2Boolean is an int,
    /// fmi3Boolean a bool), for the tests that watch a buffer byte by byte.
    fn get_bytes(&self, kind: Kind, vr: *const u32, n_vr: usize, values: *mut u8, n_values: usize) -> Status;
    fn set_bytes(&self, kind: Kind, vr: *const u32, n_vr: usize, values: *const u8, n_values: usize) -> Status;
    /// The size of one value of `kind` in this version's C type.
    fn value_size(&self, kind: Kind) -> usize;

    // FMU states.
    fn get_state_into(&self, state: &mut FmuState) -> Status;
    fn set_state(&self, state: FmuState) -> Status;
    fn free_state_raw(&self, state: &mut FmuState) -> Status;
    fn serialized_size(&self, state: FmuState, size: &mut usize) -> Status;
    fn serialize_into(&self, state: FmuState, bytes: &mut [u8], size: usize) -> Status;
    fn deserialize_raw(&self, bytes: &[u8], size: usize, state: &mut FmuState) -> Status;

    // Logging.
    /// fmi2SetDebugLogging, fmi3SetDebugLogging with `n` categories at `categories`.
    fn set_debug_logging_ptr(&self, on: bool, n: usize, categories: *const *const std::ffi::c_char) -> Status;
    /// A panic raised inside the wrapper every exported function runs its body in, as `call`
    /// would raise it.
    fn panic_inside(&self, call: Call, body: &dyn Fn()) -> Status;

    // What differs between the versions.
    fn function(&self, call: Call) -> Option<&'static str>;
    fn allowed(&self, call: Call, state: State) -> bool;
    /// The state an Error leaves an instance in: FMI 2.0's Error, FMI 3.0's Terminated.
    fn after_error(&self) -> State;
    /// The state a discarded step leaves it in: FMI 2.0's StepFailed, FMI 3.0's Step Mode.
    fn after_discarded_step(&self) -> State;
    /// The state an FMU state saved in `saved` restores (FMI 3.0 has no Error and no StepFailed).
    fn restored(&self, saved: State) -> State;
    /// A state as this version's messages name it.
    fn state_name(&self, state: State) -> &'static str;
    /// How this version's messages name an element or a scalar, e.g. "q[2] (value reference 2)"
    /// or "q[2] (element 2 of q, value reference 2)".
    fn named(&self, element: &str) -> String;
    /// The function whose experiment sets the stop time (fmi2SetupExperiment,
    /// fmi3EnterInitializationMode).
    fn sets_stop_time(&self) -> &'static str;
    /// How this version's messages name the arguments: the value references, the values, the
    /// FMU state (FMI 2.0 "vr[]", "value[]", "FMUstate").
    fn arguments(&self) -> [&'static str; 3];
    /// The states of this version's table an instance of these FMUs can be brought into.
    fn states(&self) -> &'static [State];
    /// Whether the ModelStructure's Outputs of this version list dependencies on `known`: FMI 2.0's
    /// knowns of an output are the inputs; FMI 3.0's also the tunable parameters.
    fn output_known(&self, known: &Variable) -> bool;
    /// A type as this version names it (Real or Float64).
    fn kind_name(&self, kind: Kind) -> &'static str;
    /// What a message makes of `text` passed through the logger (FMI 3.0 doubles '#').
    fn logged_text(&self, text: &str) -> String;
    /// Every function of this version's table, as a [`Call`].
    fn table(&self) -> Vec<Call>;
    /// Where the standard would allow a function that is allowed nowhere here; empty otherwise.
    fn only_elsewhere(&self, call: Call) -> &'static str;
    /// `call` with harmless arguments (no value references, valid output pointers); None if
    /// this version has no such function. Freeing clears the instance.
    fn invoke(&mut self, call: Call) -> Option<Status>;

    // Provided, the same for every version.

    fn description(&self) -> &'static Description {
        self.pair().description()
    }
    fn version(&self) -> Version {
        self.pair().version
    }
    fn messages(&self) -> Vec<String> {
        messages(self.name())
    }
    fn logged(&self) -> Vec<Logged> {
        logged(self.name())
    }
    fn last_message(&self) -> String {
        last_message(self.name())
    }
    fn set_debug_logging(&self, on: bool, categories: &[*const std::ffi::c_char]) -> Status {
        self.set_debug_logging_ptr(on, categories.len(), categories.as_ptr())
    }
    fn step(&self, t: f64, h: f64) -> Status {
        self.do_step(t, h).status
    }
    /// Initialised from t = 0 without a stop time: in Step Mode.
    fn initialise(&self) {
        assert_eq!(self.enter(0.0, None), OK, "{}: {}", self.pair(), self.last_message());
        assert_eq!(self.exit(), OK, "{}: {}", self.pair(), self.last_message());
    }
    /// The function's name in this version (which must have it).
    fn name_of(&self, call: Call) -> &'static str {
        self.function(call).unwrap_or_else(|| panic!("{} has no {call:?}", self.version()))
    }

    fn get_f64_raw(&self, vr: &[u32], values: &mut [f64]) -> Status {
        one_count(self, vr.len(), values.len());
        self.get_f64_ptr(vr.as_ptr(), vr.len(), values.as_mut_ptr(), values.len())
    }
    fn set_f64_raw(&self, vr: &[u32], values: &[f64]) -> Status {
        one_count(self, vr.len(), values.len());
        self.set_f64_ptr(vr.as_ptr(), vr.len(), values.as_ptr(), values.len())
    }
    fn get_i32_raw(&self, vr: &[u32], values: &mut [i32]) -> Status {
        one_count(self, vr.len(), values.len());
        self.get_i32_ptr(vr.as_ptr(), vr.len(), values.as_mut_ptr(), values.len())
    }
    fn set_i32_raw(&self, vr: &[u32], values: &[i32]) -> Status {
        one_count(self, vr.len(), values.len());
        self.set_i32_ptr(vr.as_ptr(), vr.len(), values.as_ptr(), values.len())
    }
    fn get_bool_raw(&self, vr: &[u32], values: &mut [bool]) -> Status {
        one_count(self, vr.len(), values.len());
        self.get_bool_ptr(vr.as_ptr(), vr.len(), values.as_mut_ptr(), values.len())
    }
    fn set_bool_raw(&self, vr: &[u32], values: &[bool]) -> Status {
        one_count(self, vr.len(), values.len());
        self.set_bool_ptr(vr.as_ptr(), vr.len(), values.as_ptr(), values.len())
    }

    fn try_get_f64(&self, names: &[&str]) -> (Status, Vec<f64>) {
        read(self, names, f64::NAN, |h, vr, v| h.get_f64_raw(vr, v))
    }
    fn get_f64(&self, names: &[&str]) -> Vec<f64> {
        let (status, values) = self.try_get_f64(names);
        assert_eq!(status, OK, "{} get {names:?}: {}", self.pair(), self.last_message());
        values
    }
    fn set_f64(&self, names: &[&str], values: &[f64]) -> Status {
        write(self, names, values, f64::NAN, |v| v, |h, vr, v| h.get_f64_raw(vr, v), |h, vr, v| h.set_f64_raw(vr, v))
    }
    fn try_get_i32(&self, names: &[&str]) -> (Status, Vec<i32>) {
        read(self, names, i32::MIN, |h, vr, v| h.get_i32_raw(vr, v))
    }
    fn get_i32(&self, names: &[&str]) -> Vec<i32> {
        let (status, values) = self.try_get_i32(names);
        assert_eq!(status, OK, "{} get {names:?}: {}", self.pair(), self.last_message());
        values
    }
    fn set_i32(&self, names: &[&str], values: &[i32]) -> Status {
        write(self, names, values, 0, |v| v as i32, |h, vr, v| h.get_i32_raw(vr, v), |h, vr, v| h.set_i32_raw(vr, v))
    }
    fn try_get_bool(&self, names: &[&str]) -> (Status, Vec<bool>) {
        read(self, names, false, |h, vr, v| h.get_bool_raw(vr, v))
    }
    fn get_bool(&self, names: &[&str]) -> Vec<bool> {
        let (status, values) = self.try_get_bool(names);
        assert_eq!(status, OK, "{} get {names:?}: {}", self.pair(), self.last_message());
        values
    }
    fn set_bool(&self, names: &[&str], values: &[bool]) -> Status {
        write(
            self,
            names,
            values,
            false,
            |v| v != 0.0,
            |h, vr, v| h.get_bool_raw(vr, v),
            |h, vr, v| h.set_bool_raw(vr, v),
        )
    }
    /// Sets one element of any type from an f64 (integers and booleans as numbers).
    fn set_number(&self, name: &str, x: f64) -> Status {
        match self.kind_of(name) {
            Kind::Float64 => self.set_f64(&[name], &[x]),
            Kind::Int32 => self.set_i32(&[name], &[x as i32]),
            Kind::Boolean => self.set_bool(&[name], &[x != 0.0]),
        }
    }
    /// Reads one element of any type as an f64.
    fn get_number(&self, name: &str) -> f64 {
        match self.kind_of(name) {
            Kind::Float64 => self.get_f64(&[name])[0],
            Kind::Int32 => self.get_i32(&[name])[0] as f64,
            Kind::Boolean => self.get_bool(&[name])[0] as i32 as f64,
        }
    }
    fn kind_of(&self, name: &str) -> Kind {
        let elements =
            self.description().resolve(name).unwrap_or_else(|| panic!("{}: no variable {name}", self.pair()));
        self.description().variables[elements[0].variable].kind
    }
    /// The value references of the variables that hold these names (each once) and how many
    /// values they hold together.
    fn references(&self, names: &[&str]) -> (Vec<u32>, usize) {
        let plan = Plan::of(self.description(), names);
        (plan.vr, plan.total)
    }

    fn get_state(&self) -> FmuState {
        let mut s = FmuState::NULL;
        assert_eq!(self.get_state_into(&mut s), OK, "{}: {}", self.pair(), self.last_message());
        s
    }
    fn serialize(&self, s: FmuState) -> Vec<u8> {
        let mut size = 0;
        assert_eq!(self.serialized_size(s, &mut size), OK, "{}: {}", self.pair(), self.last_message());
        let mut bytes = vec![0u8; size];
        assert_eq!(self.serialize_into(s, &mut bytes, size), OK, "{}: {}", self.pair(), self.last_message());
        bytes
    }
    fn deserialize(&self, bytes: &[u8]) -> (Status, FmuState) {
        let mut s = FmuState::NULL;
        let status = self.deserialize_raw(bytes, bytes.len(), &mut s);
        (status, s)
    }
    fn free_state(&self, mut s: FmuState) {
        assert_eq!(self.free_state_raw(&mut s), OK, "{}: {}", self.pair(), self.last_message());
        assert!(s.is_null());
    }
    /// The state serialized now.
    fn saved_bytes(&self) -> Vec<u8> {
        let s = self.get_state();
        let bytes = self.serialize(s);
        self.free_state(s);
        bytes
    }
    /// The message of an illegal call of `call` in `state`.
    fn illegal(&self, call: Call, state: State) -> String {
        let mut m = format!("{}: illegal call in state {}", self.name_of(call), self.state_name(state));
        if !self.only_elsewhere(call).is_empty() {
            m += &format!(" ({})", self.only_elsewhere(call));
        }
        m
    }
}

/// FMI 2.0 passes one value per value reference.
fn one_count<H: Host + ?Sized>(host: &H, n_vr: usize, n_values: usize) {
    assert!(host.version().is_fmi3() || n_vr == n_values, "FMI 2.0 has one value per value reference");
}

/// How names become one call: the value references passed (each variable once, unless every
/// variable is a scalar, when the names pass through as given, repeats and all) and where each
/// named element sits in the values of that call.
struct Plan {
    vr: Vec<u32>,
    /// The variables of the call, in order (positions in the description).
    variables: Vec<usize>,
    total: usize,
    /// The position of each named element among the values of the call.
    picks: Vec<usize>,
    /// Whether the call's values are the named ones, in order.
    direct: bool,
}

impl Plan {
    fn of(d: &Description, names: &[&str]) -> Plan {
        let elements: Vec<Element> = names
            .iter()
            .flat_map(|n| d.resolve(n).unwrap_or_else(|| panic!("{}: no variable {n}", d.model_identifier)))
            .collect();
        if elements.iter().all(|e| d.variables[e.variable].size() == 1) {
            let variables: Vec<usize> = elements.iter().map(|e| e.variable).collect();
            return Plan {
                vr: variables.iter().map(|&v| d.variables[v].value_reference).collect(),
                total: variables.len(),
                picks: (0..variables.len()).collect(),
                variables,
                direct: true,
            };
        }
        let mut variables: Vec<usize> = Vec::new();
        for e in &elements {
            if !variables.contains(&e.variable) {
                variables.push(e.variable);
            }
        }
        let mut at = Vec::new();
        let mut total = 0;
        for &v in &variables {
            at.push(total);
            total += d.variables[v].size();
        }
        let picks: Vec<usize> =
            elements.iter().map(|e| at[variables.iter().position(|&v| v == e.variable).unwrap()] + e.offset).collect();
        let direct = picks == (0..total).collect::<Vec<_>>();
        Plan {
            vr: variables.iter().map(|&v| d.variables[v].value_reference).collect(),
            variables,
            total,
            picks,
            direct,
        }
    }
}

fn read<H: Host + ?Sized, T: Copy>(
    host: &H,
    names: &[&str],
    unset: T,
    get: impl Fn(&H, &[u32], &mut [T]) -> Status,
) -> (Status, Vec<T>) {
    let plan = Plan::of(host.description(), names);
    let mut values = vec![unset; plan.total];
    let status = get(host, &plan.vr, &mut values);
    (status, plan.picks.iter().map(|&k| values[k]).collect())
}

/// One set of the named elements. Of an FMI 3.0 array only some elements named: the array is
/// set whole, with its other elements as they are (read first where the variable can be set,
/// else its start values).
fn write<H: Host + ?Sized, T: Copy>(
    host: &H,
    names: &[&str],
    values: &[T],
    unset: T,
    from_start: impl Fn(f64) -> T,
    get: impl Fn(&H, &[u32], &mut [T]) -> Status,
    set: impl Fn(&H, &[u32], &[T]) -> Status,
) -> Status {
    let d = host.description();
    let plan = Plan::of(d, names);
    assert_eq!(plan.picks.len(), values.len(), "{}: {} values for {names:?}", host.pair(), values.len());
    if plan.direct {
        return set(host, &plan.vr, values);
    }
    let mut whole: Vec<T> = plan
        .variables
        .iter()
        .flat_map(|&v| {
            let v = &d.variables[v];
            (0..v.size()).map(|k| v.start.get(k).map_or(unset, |&s| from_start(s))).collect::<Vec<T>>()
        })
        .collect();
    if plan.variables.iter().all(|&v| d.variables[v].causality.known()) {
        let mut current = whole.clone();
        if get(host, &plan.vr, &mut current) == OK {
            whole = current;
        }
    }
    for (&k, &x) in plan.picks.iter().zip(values) {
        whole[k] = x;
    }
    set(host, &plan.vr, &whole)
}

/// Every Float64 variable of the model (arrays whole), read at once, unless the state forbids
/// the read (which would move the instance on): an OK read is finite.
pub fn assert_no_garbage(f: &dyn Host, context: &str) {
    if !f.allowed(Call::GetFloat64, f.state()) {
        return;
    }
    let names: Vec<&str> =
        f.description().interface().filter(|v| v.kind == Kind::Float64).map(|v| v.name.as_str()).collect();
    let (status, values) = f.try_get_f64(&names);
    if status == OK {
        let elements: Vec<&str> = f
            .description()
            .interface()
            .filter(|v| v.kind == Kind::Float64)
            .flat_map(|v| v.elements.iter().map(String::as_str))
            .collect();
        for (element, x) in elements.iter().zip(&values) {
            assert!(x.is_finite(), "{} {context}: OK with {element} = {x:e} ({})", f.pair(), f.last_message());
        }
    }
}

/// The paper's loop (or any arm's) through the C ABI from the instances' time `start`: get q,
/// set q, get tau, set tau, step both; `each` sees samples 0..=steps (the last one is not
/// stepped).
pub fn closed_loop(
    controller: &dyn Host,
    plant: &dyn Host,
    start: f64,
    h: f64,
    steps: usize,
    mut each: impl FnMut(usize, &[f64], &[f64]),
) {
    let mut t = start;
    for k in 0..=steps {
        let q = plant.get_f64(&["q"]);
        assert_eq!(controller.set_f64(&["q"], &q), OK, "{}", controller.last_message());
        let tau = controller.get_f64(&["tau"]);
        each(k, &q, &tau);
        if k == steps {
            break;
        }
        assert_eq!(plant.set_f64(&["tau"], &tau), OK, "{}", plant.last_message());
        assert_eq!(controller.step(t, h), OK, "{}", controller.last_message());
        assert_eq!(plant.step(t, h), OK, "{}", plant.last_message());
        t += h;
    }
}
