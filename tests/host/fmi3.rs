//! The host through the FMI 3.0 C ABI (the exported fmi3* functions), in the description with
//! arrays or the one where every element is its own scalar: the instantiationToken of the
//! description read tells the instance which. FMI 3.0's logMessage callback is a plain C function,
//! written here; each instance's environment is a pointer to its name, which tells the messages
//! of the instances apart.

use super::{Call, FmuState, Host, Kind, Logged, Pair, Raw, State, Status, Stepped, Version};
use fmi_sys::fmi3::*;
use ftc_fmu::fmi3::state as table;
use ftc_fmu::fmi3::*;
use std::ffi::{c_char, CStr, CString};
use std::ptr;

// The C header's constant names.
#[allow(non_upper_case_globals)]
pub fn status(s: fmi3Status) -> Status {
    match s {
        fmi3Status_fmi3OK => Status::Ok,
        fmi3Status_fmi3Warning => Status::Warning,
        fmi3Status_fmi3Discard => Status::Discard,
        fmi3Status_fmi3Error => Status::Error,
        fmi3Status_fmi3Fatal => Status::Fatal,
        other => panic!("fmi3Status {other} is none of the standard's"),
    }
}

/// The logMessage callback: the environment is a `*const CString` naming the instance.
pub unsafe extern "C" fn log_message(
    environment: fmi3InstanceEnvironment,
    s: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let text =
        |p: fmi3String| if p.is_null() { String::new() } else { CStr::from_ptr(p).to_string_lossy().into_owned() };
    let instance =
        (environment as *const CString).as_ref().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    super::record(&instance, Logged { status: status(s), category: Some(text(category)), message: text(message) });
}

/// fmi3InstantiateCoSimulation as the tests call it (no intermediate update); `environment` must
/// outlive the instance.
///
/// # Safety
/// The pointers are valid or NULL.
pub unsafe fn instantiate(
    name: *const c_char,
    token: *const c_char,
    resources: *const c_char,
    event_mode_used: bool,
    environment: *const CString,
    logger: fmi3LogMessageCallback,
) -> fmi3Instance {
    fmi3InstantiateCoSimulation(
        name,
        token,
        resources,
        false,
        false,
        event_mode_used,
        false,
        ptr::null(),
        0,
        environment as fmi3InstanceEnvironment,
        logger,
        None,
    )
}

/// A resource path as FMI 3.0 passes it: a plain path with a trailing separator.
pub fn resource_path(dir: &std::path::Path) -> CString {
    CString::new(format!("{}/", dir.display())).unwrap()
}

/// The functions both versions have, by their neutral names.
const NEUTRAL: [(Call, Function); 22] = [
    (Call::SetDebugLogging, Function::SetDebugLogging),
    (Call::FreeInstance, Function::FreeInstance),
    (Call::EnterInitializationMode, Function::EnterInitializationMode),
    (Call::ExitInitializationMode, Function::ExitInitializationMode),
    (Call::Terminate, Function::Terminate),
    (Call::Reset, Function::Reset),
    (Call::GetFloat64, Function::GetFloat64),
    (Call::SetFloat64, Function::SetFloat64),
    (Call::GetInt32, Function::GetInt32),
    (Call::SetInt32, Function::SetInt32),
    (Call::GetBoolean, Function::GetBoolean),
    (Call::SetBoolean, Function::SetBoolean),
    (Call::GetString, Function::GetString),
    (Call::SetString, Function::SetString),
    (Call::GetFMUState, Function::GetFMUState),
    (Call::SetFMUState, Function::SetFMUState),
    (Call::FreeFMUState, Function::FreeFMUState),
    (Call::SerializedFMUStateSize, Function::SerializedFMUStateSize),
    (Call::SerializeFMUState, Function::SerializeFMUState),
    (Call::DeserializeFMUState, Function::DeserializeFMUState),
    (Call::GetDirectionalDerivative, Function::GetDirectionalDerivative),
    (Call::DoStep, Function::DoStep),
];

/// Calls with a NULL instance (freeing one is a no-op).
pub fn null_instance_calls() -> Vec<(&'static str, Status)> {
    let c = ptr::null_mut();
    let mut v = [0.0; 2];
    let (mut b, mut t) = (false, 0.0);
    unsafe {
        fmi3FreeInstance(c);
        vec![
            ("fmi3GetFloat64", status(fmi3GetFloat64(c, [1u32].as_ptr(), 1, v.as_mut_ptr(), 2))),
            ("fmi3DoStep", status(fmi3DoStep(c, 0.0, 1e-3, true, &mut b, &mut b, &mut b, &mut t))),
            ("fmi3Reset", status(fmi3Reset(c))),
        ]
    }
}

/// Instantiations this pair's FMU refuses, with a logger that reads every message: Model
/// Exchange, and a token of no model. They log and leave nothing behind.
pub fn refused_instantiations(pair: Pair) {
    let name = CString::new("refused").unwrap();
    let token = CString::new(pair.description().token.as_str()).unwrap();
    unsafe {
        let me = fmi3InstantiateModelExchange(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
            false,
            false,
            ptr::null_mut(),
            Some(log_message),
        );
        assert!(me.is_null(), "{pair}");
        let wrong = CString::new("{wrong}").unwrap();
        let refused = instantiate(name.as_ptr(), wrong.as_ptr(), ptr::null(), false, ptr::null(), Some(log_message));
        assert!(refused.is_null(), "{pair}");
    }
}

/// An FMI 3.0 co-simulation instance, freed on drop.
pub struct Fmi3 {
    pub c: fmi3Instance,
    pub pair: Pair,
    /// The instance environment: the name, at a stable address.
    env: Box<CString>,
    name: String,
}

unsafe impl Send for Fmi3 {}

impl Fmi3 {
    /// Instantiated with the instantiationToken and resources of its FMU; named `label` made
    /// unique.
    pub fn new(pair: Pair, label: &str) -> Fmi3 {
        Fmi3::try_new(pair, label).unwrap_or_else(|why| panic!("{pair}: instantiate failed: {why}"))
    }

    /// The instance, or the last message of the refusal.
    pub fn try_new(pair: Pair, label: &str) -> Result<Fmi3, String> {
        assert!(pair.version.is_fmi3(), "{pair} is no FMI 3.0 FMU");
        let name = super::unique(label);
        let env = Box::new(CString::new(name.clone()).unwrap());
        let token = CString::new(pair.description().token.as_str()).unwrap();
        let resources = pair.model.resources().map(|r| resource_path(&r));
        let c = unsafe {
            instantiate(
                env.as_ptr(),
                token.as_ptr(),
                resources.as_ref().map_or(ptr::null(), |r| r.as_ptr()),
                false,
                &*env,
                Some(log_message),
            )
        };
        if c.is_null() {
            return Err(super::last_message(&name));
        }
        Ok(Fmi3 { c, pair, env, name })
    }

    fn function_of(call: Call) -> Option<Function> {
        match call {
            Call::Fmi3(f) => Some(f),
            Call::Fmi2(_) => None,
            neutral => NEUTRAL.iter().find(|(c, _)| *c == neutral).map(|&(_, f)| f),
        }
    }

    /// The neutral name of one of this version's functions.
    fn call_of(function: Function) -> Call {
        NEUTRAL.iter().find(|(_, f)| *f == function).map_or(Call::Fmi3(function), |&(c, _)| c)
    }

    /// A variable's value reference and element count in this description (`time` too).
    pub fn vr(&self, name: &str) -> u32 {
        self.description().variable(name).unwrap_or_else(|| panic!("{}: no variable {name}", self.pair)).value_reference
    }
}

impl Drop for Fmi3 {
    fn drop(&mut self) {
        self.free();
        let _ = &self.env;
    }
}

impl Host for Fmi3 {
    fn pair(&self) -> Pair {
        self.pair
    }
    fn name(&self) -> &str {
        &self.name
    }
    fn raw(&self) -> Raw {
        Raw::Fmi3(self.c)
    }

    fn enter(&self, start: f64, stop: Option<f64>) -> Status {
        status(unsafe { fmi3EnterInitializationMode(self.c, false, 0.0, start, stop.is_some(), stop.unwrap_or(0.0)) })
    }
    fn exit(&self) -> Status {
        status(unsafe { fmi3ExitInitializationMode(self.c) })
    }
    fn do_step(&self, t: f64, h: f64) -> Stepped {
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        let s = unsafe { fmi3DoStep(self.c, t, h, true, &mut event, &mut terminate, &mut early, &mut last) };
        Stepped { status: status(s), flags: Some((event, terminate, early)), last_successful_time: Some(last) }
    }
    fn terminate(&self) -> Status {
        status(unsafe { fmi3Terminate(self.c) })
    }
    fn reset(&self) -> Status {
        status(unsafe { fmi3Reset(self.c) })
    }
    fn free(&mut self) {
        if !self.c.is_null() {
            unsafe { fmi3FreeInstance(self.c) };
            self.c = ptr::null_mut();
        }
    }
    fn state(&self) -> State {
        unsafe { testing::state(self.c) }
    }
    fn time(&self) -> Option<f64> {
        let mut t = [f64::NAN];
        (Function::GetFloat64.allowed_in(self.state()) && self.get_f64_raw(&[self.vr("time")], &mut t) == Status::Ok)
            .then_some(t[0])
    }

    fn get_f64_ptr(&self, vr: *const u32, n_vr: usize, values: *mut f64, n_values: usize) -> Status {
        status(unsafe { fmi3GetFloat64(self.c, vr, n_vr, values, n_values) })
    }
    fn set_f64_ptr(&self, vr: *const u32, n_vr: usize, values: *const f64, n_values: usize) -> Status {
        status(unsafe { fmi3SetFloat64(self.c, vr, n_vr, values, n_values) })
    }
    fn get_i32_ptr(&self, vr: *const u32, n_vr: usize, values: *mut i32, n_values: usize) -> Status {
        status(unsafe { fmi3GetInt32(self.c, vr, n_vr, values, n_values) })
    }
    fn set_i32_ptr(&self, vr: *const u32, n_vr: usize, values: *const i32, n_values: usize) -> Status {
        status(unsafe { fmi3SetInt32(self.c, vr, n_vr, values, n_values) })
    }
    fn get_bool_ptr(&self, vr: *const u32, n_vr: usize, values: *mut bool, n_values: usize) -> Status {
        status(unsafe { fmi3GetBoolean(self.c, vr, n_vr, values, n_values) })
    }
    fn set_bool_ptr(&self, vr: *const u32, n_vr: usize, values: *const bool, n_values: usize) -> Status {
        status(unsafe { fmi3SetBoolean(self.c, vr, n_vr, values, n_values) })
    }

    fn get_bytes(&self, kind: Kind, vr: *const u32, n_vr: usize, values: *mut u8, n_values: usize) -> Status {
        status(unsafe {
            match kind {
                Kind::Float64 => fmi3GetFloat64(self.c, vr, n_vr, values as *mut f64, n_values),
                Kind::Int32 => fmi3GetInt32(self.c, vr, n_vr, values as *mut i32, n_values),
                Kind::Boolean => fmi3GetBoolean(self.c, vr, n_vr, values as *mut bool, n_values),
            }
        })
    }
    fn set_bytes(&self, kind: Kind, vr: *const u32, n_vr: usize, values: *const u8, n_values: usize) -> Status {
        status(unsafe {
            match kind {
                Kind::Float64 => fmi3SetFloat64(self.c, vr, n_vr, values as *const f64, n_values),
                Kind::Int32 => fmi3SetInt32(self.c, vr, n_vr, values as *const i32, n_values),
                Kind::Boolean => fmi3SetBoolean(self.c, vr, n_vr, values as *const bool, n_values),
            }
        })
    }
    fn value_size(&self, kind: Kind) -> usize {
        match kind {
            Kind::Float64 => 8,
            Kind::Int32 => 4,
            Kind::Boolean => 1,
        }
    }

    fn get_state_into(&self, state: &mut FmuState) -> Status {
        status(unsafe { fmi3GetFMUState(self.c, &mut state.0) })
    }
    fn set_state(&self, state: FmuState) -> Status {
        status(unsafe { fmi3SetFMUState(self.c, state.0) })
    }
    fn free_state_raw(&self, state: &mut FmuState) -> Status {
        status(unsafe { fmi3FreeFMUState(self.c, &mut state.0) })
    }
    fn serialized_size(&self, state: FmuState, size: &mut usize) -> Status {
        status(unsafe { fmi3SerializedFMUStateSize(self.c, state.0, size) })
    }
    fn serialize_into(&self, state: FmuState, bytes: &mut [u8], size: usize) -> Status {
        status(unsafe { fmi3SerializeFMUState(self.c, state.0, bytes.as_mut_ptr(), size) })
    }
    fn deserialize_raw(&self, bytes: &[u8], size: usize, state: &mut FmuState) -> Status {
        status(unsafe { fmi3DeserializeFMUState(self.c, bytes.as_ptr(), size, &mut state.0) })
    }

    fn set_debug_logging_ptr(&self, on: bool, n: usize, categories: *const *const c_char) -> Status {
        status(unsafe { fmi3SetDebugLogging(self.c, on, n, categories) })
    }
    fn panic_inside(&self, call: Call, body: &dyn Fn()) -> Status {
        let function = Fmi3::function_of(call).expect("an FMI 3.0 function");
        status(unsafe {
            testing::guarded(self.c, function, || {
                body();
                unreachable!("the body panics")
            })
        })
    }

    fn function(&self, call: Call) -> Option<&'static str> {
        Fmi3::function_of(call).map(Function::name)
    }
    fn allowed(&self, call: Call, state: State) -> bool {
        Fmi3::function_of(call).is_some_and(|f| f.allowed_in(state))
    }
    fn after_error(&self) -> State {
        State::Terminated
    }
    fn after_discarded_step(&self) -> State {
        State::StepComplete
    }
    /// FMI 3.0 has no Error state (an fmi3Error leads to Terminated) and no StepFailed or
    /// StepCanceled (a discarded step leaves the FMU in Step Mode): a state FMI 2.0 saved there
    /// restores into those.
    fn restored(&self, saved: State) -> State {
        match saved {
            State::Error => State::Terminated,
            State::StepFailed | State::StepCanceled => State::StepComplete,
            other => other,
        }
    }
    fn state_name(&self, state: State) -> &'static str {
        table::name(state)
    }
    fn named(&self, element: &str) -> String {
        let d = self.description();
        let e = d
            .resolve(element)
            .filter(|e| e.len() == 1)
            .unwrap_or_else(|| panic!("{}: no element {element}", self.pair));
        let v = &d.variables[e[0].variable];
        if v.size() > 1 {
            format!("{element} (element {} of {}, value reference {})", e[0].offset + 1, v.name, v.value_reference)
        } else {
            format!("{element} (value reference {})", v.value_reference)
        }
    }
    fn sets_stop_time(&self) -> &'static str {
        "fmi3EnterInitializationMode"
    }
    fn arguments(&self) -> [&'static str; 3] {
        ["valueReferences[]", "values[]", "FMUState"]
    }
    fn states(&self) -> &'static [State] {
        &table::STATES
    }
    fn output_known(&self, known: &super::Variable) -> bool {
        known.causality == super::Causality::Input
            || (known.causality == super::Causality::Parameter && known.variability == super::Variability::Tunable)
    }
    fn kind_name(&self, kind: Kind) -> &'static str {
        match kind {
            Kind::Float64 => "Float64",
            Kind::Int32 => "Int32",
            Kind::Boolean => "Boolean",
        }
    }
    fn logged_text(&self, text: &str) -> String {
        text.replace('#', "##")
    }
    fn table(&self) -> Vec<Call> {
        Function::all().map(Fmi3::call_of).collect()
    }
    fn only_elsewhere(&self, call: Call) -> &'static str {
        Fmi3::function_of(call).map_or("", Function::only_elsewhere)
    }
    fn invoke(&mut self, call: Call) -> Option<Status> {
        let function = Fmi3::function_of(call)?;
        let c = self.c;
        let (vr, mut size, mut b, mut x) = ([0u32; 0], 0usize, false, 0.0f64);
        let (mut b2, mut b3, mut b4, mut b5) = (false, false, false, false);
        let mut state: fmi3FMUState = ptr::null_mut();
        let (mut kind, mut qualifier, mut counter, mut resolution) =
            (0 as fmi3DependencyKind, 0 as fmi3IntervalQualifier, 0u64, 0u64);
        let (mut i32v, mut i64v, mut f32v) = (0i32, 0i64, 0f32);
        let raw = unsafe {
            match function {
                Function::SetDebugLogging => fmi3SetDebugLogging(c, true, 0, ptr::null()),
                Function::FreeInstance => {
                    self.free();
                    fmi3Status_fmi3OK
                }
                Function::EnterInitializationMode => fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
                Function::ExitInitializationMode => fmi3ExitInitializationMode(c),
                Function::EnterEventMode => fmi3EnterEventMode(c),
                Function::Terminate => fmi3Terminate(c),
                Function::Reset => fmi3Reset(c),
                Function::GetFloat32 => fmi3GetFloat32(c, vr.as_ptr(), 0, &mut f32v, 0),
                Function::GetFloat64 => fmi3GetFloat64(c, vr.as_ptr(), 0, &mut x, 0),
                Function::GetInt8 => fmi3GetInt8(c, vr.as_ptr(), 0, ptr::null_mut(), 0),
                Function::GetUInt8 => fmi3GetUInt8(c, vr.as_ptr(), 0, ptr::null_mut(), 0),
                Function::GetInt16 => fmi3GetInt16(c, vr.as_ptr(), 0, ptr::null_mut(), 0),
                Function::GetUInt16 => fmi3GetUInt16(c, vr.as_ptr(), 0, ptr::null_mut(), 0),
                Function::GetInt32 => fmi3GetInt32(c, vr.as_ptr(), 0, &mut i32v, 0),
                Function::GetUInt32 => fmi3GetUInt32(c, vr.as_ptr(), 0, ptr::null_mut(), 0),
                Function::GetInt64 => fmi3GetInt64(c, vr.as_ptr(), 0, &mut i64v, 0),
                Function::GetUInt64 => fmi3GetUInt64(c, vr.as_ptr(), 0, ptr::null_mut(), 0),
                Function::GetBoolean => fmi3GetBoolean(c, vr.as_ptr(), 0, &mut b, 0),
                Function::GetString => fmi3GetString(c, vr.as_ptr(), 0, ptr::null_mut(), 0),
                Function::GetBinary => fmi3GetBinary(c, vr.as_ptr(), 0, ptr::null_mut(), ptr::null_mut(), 0),
                Function::GetClock => fmi3GetClock(c, vr.as_ptr(), 0, ptr::null_mut()),
                Function::SetFloat32 => fmi3SetFloat32(c, vr.as_ptr(), 0, ptr::null(), 0),
                Function::SetFloat64 => fmi3SetFloat64(c, vr.as_ptr(), 0, ptr::null(), 0),
                Function::SetInt8 => fmi3SetInt8(c, vr.as_ptr(), 0, ptr::null(), 0),
                Function::SetUInt8 => fmi3SetUInt8(c, vr.as_ptr(), 0, ptr::null(), 0),
                Function::SetInt16 => fmi3SetInt16(c, vr.as_ptr(), 0, ptr::null(), 0),
                Function::SetUInt16 => fmi3SetUInt16(c, vr.as_ptr(), 0, ptr::null(), 0),
                Function::SetInt32 => fmi3SetInt32(c, vr.as_ptr(), 0, ptr::null(), 0),
                Function::SetUInt32 => fmi3SetUInt32(c, vr.as_ptr(), 0, ptr::null(), 0),
                Function::SetInt64 => fmi3SetInt64(c, vr.as_ptr(), 0, ptr::null(), 0),
                Function::SetUInt64 => fmi3SetUInt64(c, vr.as_ptr(), 0, ptr::null(), 0),
                Function::SetBoolean => fmi3SetBoolean(c, vr.as_ptr(), 0, ptr::null(), 0),
                Function::SetString => fmi3SetString(c, vr.as_ptr(), 0, ptr::null(), 0),
                Function::SetBinary => fmi3SetBinary(c, vr.as_ptr(), 0, ptr::null(), ptr::null(), 0),
                Function::SetClock => fmi3SetClock(c, vr.as_ptr(), 0, ptr::null()),
                Function::GetNumberOfVariableDependencies => fmi3GetNumberOfVariableDependencies(c, 3, &mut size),
                Function::GetVariableDependencies => {
                    fmi3GetVariableDependencies(c, 3, &mut size, &mut 0, &mut 0, &mut kind, 0)
                }
                Function::GetFMUState => {
                    let s = fmi3GetFMUState(c, &mut state);
                    if s == fmi3Status_fmi3OK {
                        assert_eq!(fmi3FreeFMUState(c, &mut state), fmi3Status_fmi3OK);
                    }
                    s
                }
                Function::SetFMUState => fmi3SetFMUState(c, ptr::null_mut()),
                Function::FreeFMUState => fmi3FreeFMUState(c, &mut state),
                Function::SerializedFMUStateSize => fmi3SerializedFMUStateSize(c, ptr::null_mut(), &mut size),
                Function::SerializeFMUState => fmi3SerializeFMUState(c, ptr::null_mut(), ptr::null_mut(), 0),
                Function::DeserializeFMUState => fmi3DeserializeFMUState(c, ptr::null(), 0, &mut state),
                Function::GetDirectionalDerivative => {
                    fmi3GetDirectionalDerivative(c, vr.as_ptr(), 0, vr.as_ptr(), 0, ptr::null(), 0, &mut x, 0)
                }
                Function::GetAdjointDerivative => {
                    fmi3GetAdjointDerivative(c, vr.as_ptr(), 0, vr.as_ptr(), 0, ptr::null(), 0, &mut x, 0)
                }
                Function::EnterConfigurationMode => fmi3EnterConfigurationMode(c),
                Function::ExitConfigurationMode => fmi3ExitConfigurationMode(c),
                Function::GetIntervalDecimal => fmi3GetIntervalDecimal(c, vr.as_ptr(), 0, &mut x, &mut qualifier),
                Function::GetIntervalFraction => {
                    fmi3GetIntervalFraction(c, vr.as_ptr(), 0, &mut counter, &mut resolution, &mut qualifier)
                }
                Function::GetShiftDecimal => fmi3GetShiftDecimal(c, vr.as_ptr(), 0, &mut x),
                Function::GetShiftFraction => fmi3GetShiftFraction(c, vr.as_ptr(), 0, &mut counter, &mut resolution),
                Function::SetIntervalDecimal => fmi3SetIntervalDecimal(c, vr.as_ptr(), 0, ptr::null()),
                Function::SetIntervalFraction => fmi3SetIntervalFraction(c, vr.as_ptr(), 0, ptr::null(), ptr::null()),
                Function::SetShiftDecimal => fmi3SetShiftDecimal(c, vr.as_ptr(), 0, ptr::null()),
                Function::SetShiftFraction => fmi3SetShiftFraction(c, vr.as_ptr(), 0, ptr::null(), ptr::null()),
                Function::EvaluateDiscreteStates => fmi3EvaluateDiscreteStates(c),
                Function::UpdateDiscreteStates => {
                    fmi3UpdateDiscreteStates(c, &mut b, &mut b2, &mut b3, &mut b4, &mut b5, &mut x)
                }
                Function::EnterContinuousTimeMode => fmi3EnterContinuousTimeMode(c),
                Function::CompletedIntegratorStep => fmi3CompletedIntegratorStep(c, true, &mut b, &mut b2),
                Function::SetTime => fmi3SetTime(c, 0.0),
                Function::SetContinuousStates => fmi3SetContinuousStates(c, ptr::null(), 0),
                Function::GetContinuousStateDerivatives => fmi3GetContinuousStateDerivatives(c, &mut x, 0),
                Function::GetEventIndicators => fmi3GetEventIndicators(c, &mut x, 0),
                Function::GetContinuousStates => fmi3GetContinuousStates(c, &mut x, 0),
                Function::GetNominalsOfContinuousStates => fmi3GetNominalsOfContinuousStates(c, &mut x, 0),
                Function::GetNumberOfEventIndicators => fmi3GetNumberOfEventIndicators(c, &mut size),
                Function::GetNumberOfContinuousStates => fmi3GetNumberOfContinuousStates(c, &mut size),
                Function::EnterStepMode => fmi3EnterStepMode(c),
                Function::GetOutputDerivatives => fmi3GetOutputDerivatives(c, vr.as_ptr(), 0, ptr::null(), &mut x, 0),
                Function::DoStep => fmi3DoStep(c, 0.0, 1e-3, true, &mut b, &mut b2, &mut b3, &mut x),
                Function::ActivateModelPartition => fmi3ActivateModelPartition(c, 0, 0.0),
            }
        };
        Some(status(raw))
    }
}

impl Version {
    /// The FMI 3.0 flavour of this version's description (None for FMI 2.0).
    pub fn flavour(self) -> Option<ftc_fmu::fmu::edition::Flavour> {
        use ftc_fmu::fmu::edition::Flavour;
        match self {
            Version::Fmi2 => None,
            Version::Fmi3 => Some(Flavour::Arrays),
            Version::Fmi3Scalars => Some(Flavour::Scalars),
        }
    }
}
