//! The host through the FMI 2.0 C ABI (the exported fmi2* functions). fmi2CallbackLogger is
//! C-variadic, which stable Rust cannot write: fmi-sys's C shim formats each message and hands it
//! to the `log` crate, where [`Capture`] records it under the instance name.

use super::{Call, FmuState, Host, Kind, Logged, Pair, Raw, State, Status, Stepped};
use fmi_sys::fmi2::logger::callback_logger_handler;
use fmi_sys::fmi2::*;
use ftc_fmu::fmi2::*;
use std::ffi::{c_char, CString};
use std::ptr;
use std::sync::Once;

// The C header's constant names.
#[allow(non_upper_case_globals)]
pub fn status(s: fmi2Status) -> Status {
    match s {
        fmi2Status_fmi2OK => Status::Ok,
        fmi2Status_fmi2Warning => Status::Warning,
        fmi2Status_fmi2Discard => Status::Discard,
        fmi2Status_fmi2Error => Status::Error,
        fmi2Status_fmi2Fatal => Status::Fatal,
        fmi2Status_fmi2Pending => Status::Pending,
        other => panic!("fmi2Status {other} is none of the standard's"),
    }
}

/// fmi-sys's logger forwards to `log`, with the instance name as the target.
struct Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        let status = match record.level() {
            log::Level::Info => Status::Ok,
            log::Level::Warn => Status::Warning,
            log::Level::Trace => Status::Discard,
            // fmi2Error and fmi2Fatal alike.
            _ => Status::Error,
        };
        super::record(record.target(), Logged { status, category: None, message: record.args().to_string() });
    }
    fn flush(&self) {}
}

/// The callbacks every FMI 2.0 instance of the tests gets: the logger, nothing else.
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
        componentEnvironment: ptr::null_mut(),
    }
}

/// A resource location as FMI 2.0 passes it: a file URI.
pub fn location(dir: &std::path::Path) -> CString {
    CString::new(format!("file://{}", dir.display())).unwrap()
}

/// The functions both versions have, by their neutral names.
const NEUTRAL: [(Call, Function); 22] = [
    (Call::SetDebugLogging, Function::SetDebugLogging),
    (Call::FreeInstance, Function::FreeInstance),
    (Call::EnterInitializationMode, Function::EnterInitializationMode),
    (Call::ExitInitializationMode, Function::ExitInitializationMode),
    (Call::Terminate, Function::Terminate),
    (Call::Reset, Function::Reset),
    (Call::GetFloat64, Function::GetReal),
    (Call::SetFloat64, Function::SetReal),
    (Call::GetInt32, Function::GetInteger),
    (Call::SetInt32, Function::SetInteger),
    (Call::GetBoolean, Function::GetBoolean),
    (Call::SetBoolean, Function::SetBoolean),
    (Call::GetString, Function::GetString),
    (Call::SetString, Function::SetString),
    (Call::GetFMUState, Function::GetFMUstate),
    (Call::SetFMUState, Function::SetFMUstate),
    (Call::FreeFMUState, Function::FreeFMUstate),
    (Call::SerializedFMUStateSize, Function::SerializedFMUstateSize),
    (Call::SerializeFMUState, Function::SerializeFMUstate),
    (Call::DeserializeFMUState, Function::DeSerializeFMUstate),
    (Call::GetDirectionalDerivative, Function::GetDirectionalDerivative),
    (Call::DoStep, Function::DoStep),
];

/// Calls with a NULL instance (freeing one is a no-op).
pub fn null_instance_calls() -> Vec<(&'static str, Status)> {
    let c = ptr::null_mut();
    let mut v = [0.0];
    unsafe {
        fmi2FreeInstance(c);
        vec![
            ("fmi2GetReal", status(fmi2GetReal(c, [1u32].as_ptr(), 1, v.as_mut_ptr()))),
            ("fmi2DoStep", status(fmi2DoStep(c, 0.0, 1e-3, 0))),
            ("fmi2Reset", status(fmi2Reset(c))),
        ]
    }
}

/// An FMI 2.0 co-simulation instance, freed on drop.
pub struct Fmi2 {
    pub c: fmi2Component,
    pub pair: Pair,
    name: String,
    /// The callbacks must outlive the instance.
    _callbacks: Box<fmi2CallbackFunctions>,
}

unsafe impl Send for Fmi2 {}

impl Fmi2 {
    /// Instantiated with the GUID and the resources its FMU carries; named `label` made unique.
    pub fn new(pair: Pair, label: &str) -> Fmi2 {
        Fmi2::try_new(pair, label).unwrap_or_else(|why| panic!("{pair}: instantiate failed: {why}"))
    }

    /// The instance, or the last message of the refusal.
    pub fn try_new(pair: Pair, label: &str) -> Result<Fmi2, String> {
        let name = super::unique(label);
        let callbacks = Box::new(callbacks());
        let c = Fmi2::instantiate(pair, &name, &callbacks);
        if c.is_null() {
            return Err(super::last_message(&name));
        }
        Ok(Fmi2 { c, pair, name, _callbacks: callbacks })
    }

    /// fmi2Instantiate of this pair's FMU as its description and resources say; NULL if refused.
    pub fn instantiate(pair: Pair, name: &str, callbacks: &fmi2CallbackFunctions) -> fmi2Component {
        let cname = CString::new(name).unwrap();
        let guid = CString::new(pair.description().token.as_str()).unwrap();
        let resources = pair.model.resources().map(|r| location(&r));
        unsafe {
            fmi2Instantiate(
                cname.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                resources.as_ref().map_or(ptr::null(), |r| r.as_ptr()),
                callbacks,
                0,
                0,
            )
        }
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> Status {
        status(unsafe { fmi2SetupExperiment(self.c, 0, 0.0, start, stop.is_some() as i32, stop.unwrap_or(0.0)) })
    }

    fn function_of(call: Call) -> Option<Function> {
        match call {
            Call::Fmi2(f) => Some(f),
            Call::Fmi3(_) => None,
            neutral => NEUTRAL.iter().find(|(c, _)| *c == neutral).map(|&(_, f)| f),
        }
    }

    /// The neutral name of one of this version's functions.
    fn call_of(function: Function) -> Call {
        NEUTRAL.iter().find(|(_, f)| *f == function).map_or(Call::Fmi2(function), |&(c, _)| c)
    }
}

impl Drop for Fmi2 {
    fn drop(&mut self) {
        self.free();
    }
}

impl Host for Fmi2 {
    fn pair(&self) -> Pair {
        self.pair
    }
    fn name(&self) -> &str {
        &self.name
    }
    fn raw(&self) -> Raw {
        Raw::Fmi2(self.c)
    }

    fn enter(&self, start: f64, stop: Option<f64>) -> Status {
        match self.setup(start, stop) {
            Status::Ok => status(unsafe { fmi2EnterInitializationMode(self.c) }),
            refused => refused,
        }
    }
    fn exit(&self) -> Status {
        status(unsafe { fmi2ExitInitializationMode(self.c) })
    }
    fn do_step(&self, t: f64, h: f64) -> Stepped {
        Stepped { status: status(unsafe { fmi2DoStep(self.c, t, h, 1) }), flags: None, last_successful_time: None }
    }
    fn terminate(&self) -> Status {
        status(unsafe { fmi2Terminate(self.c) })
    }
    fn reset(&self) -> Status {
        status(unsafe { fmi2Reset(self.c) })
    }
    fn free(&mut self) {
        if !self.c.is_null() {
            unsafe { fmi2FreeInstance(self.c) };
            self.c = ptr::null_mut();
        }
    }
    fn state(&self) -> State {
        unsafe { testing::state(self.c) }
    }
    fn time(&self) -> Option<f64> {
        let mut t = 0.0;
        (Function::GetRealStatus.allowed_in(self.state())
            && unsafe { fmi2GetRealStatus(self.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) } == fmi2Status_fmi2OK)
            .then_some(t)
    }

    fn get_f64_ptr(&self, vr: *const u32, n: usize, values: *mut f64, _: usize) -> Status {
        status(unsafe { fmi2GetReal(self.c, vr, n, values) })
    }
    fn set_f64_ptr(&self, vr: *const u32, n: usize, values: *const f64, _: usize) -> Status {
        status(unsafe { fmi2SetReal(self.c, vr, n, values) })
    }
    fn get_i32_ptr(&self, vr: *const u32, n: usize, values: *mut i32, _: usize) -> Status {
        status(unsafe { fmi2GetInteger(self.c, vr, n, values) })
    }
    fn set_i32_ptr(&self, vr: *const u32, n: usize, values: *const i32, _: usize) -> Status {
        status(unsafe { fmi2SetInteger(self.c, vr, n, values) })
    }
    fn get_bool_ptr(&self, vr: *const u32, n: usize, values: *mut bool, n_values: usize) -> Status {
        // fmi2Boolean is an int: a buffer of the host's own, copied out on success.
        let mut ints = vec![0 as fmi2Boolean; n_values];
        let out = if values.is_null() { ptr::null_mut() } else { ints.as_mut_ptr() };
        let s = status(unsafe { fmi2GetBoolean(self.c, vr, n, out) });
        if s == Status::Ok && !values.is_null() {
            for (k, i) in ints.into_iter().enumerate() {
                unsafe { *values.add(k) = i != 0 };
            }
        }
        s
    }
    fn set_bool_ptr(&self, vr: *const u32, n: usize, values: *const bool, n_values: usize) -> Status {
        let ints: Vec<fmi2Boolean> = (0..if values.is_null() { 0 } else { n_values })
            .map(|k| unsafe { *values.add(k) } as fmi2Boolean)
            .collect();
        let given = if values.is_null() { ptr::null() } else { ints.as_ptr() };
        status(unsafe { fmi2SetBoolean(self.c, vr, n, given) })
    }

    fn get_bytes(&self, kind: Kind, vr: *const u32, n: usize, values: *mut u8, _: usize) -> Status {
        status(unsafe {
            match kind {
                Kind::Float64 => fmi2GetReal(self.c, vr, n, values as *mut f64),
                Kind::Int32 => fmi2GetInteger(self.c, vr, n, values as *mut i32),
                Kind::Boolean => fmi2GetBoolean(self.c, vr, n, values as *mut fmi2Boolean),
            }
        })
    }
    fn set_bytes(&self, kind: Kind, vr: *const u32, n: usize, values: *const u8, _: usize) -> Status {
        status(unsafe {
            match kind {
                Kind::Float64 => fmi2SetReal(self.c, vr, n, values as *const f64),
                Kind::Int32 => fmi2SetInteger(self.c, vr, n, values as *const i32),
                Kind::Boolean => fmi2SetBoolean(self.c, vr, n, values as *const fmi2Boolean),
            }
        })
    }
    fn value_size(&self, kind: Kind) -> usize {
        match kind {
            Kind::Float64 => 8,
            Kind::Int32 | Kind::Boolean => 4,
        }
    }

    fn get_state_into(&self, state: &mut FmuState) -> Status {
        status(unsafe { fmi2GetFMUstate(self.c, &mut state.0) })
    }
    fn set_state(&self, state: FmuState) -> Status {
        status(unsafe { fmi2SetFMUstate(self.c, state.0) })
    }
    fn free_state_raw(&self, state: &mut FmuState) -> Status {
        status(unsafe { fmi2FreeFMUstate(self.c, &mut state.0) })
    }
    fn serialized_size(&self, state: FmuState, size: &mut usize) -> Status {
        status(unsafe { fmi2SerializedFMUstateSize(self.c, state.0, size) })
    }
    fn serialize_into(&self, state: FmuState, bytes: &mut [u8], size: usize) -> Status {
        status(unsafe { fmi2SerializeFMUstate(self.c, state.0, bytes.as_mut_ptr() as *mut fmi2Byte, size) })
    }
    fn deserialize_raw(&self, bytes: &[u8], size: usize, state: &mut FmuState) -> Status {
        status(unsafe { fmi2DeSerializeFMUstate(self.c, bytes.as_ptr() as *const fmi2Byte, size, &mut state.0) })
    }

    fn set_debug_logging_ptr(&self, on: bool, n: usize, categories: *const *const c_char) -> Status {
        status(unsafe { fmi2SetDebugLogging(self.c, on as i32, n, categories) })
    }
    fn panic_inside(&self, call: Call, body: &dyn Fn()) -> Status {
        let function = Fmi2::function_of(call).expect("an FMI 2.0 function");
        status(unsafe {
            testing::guarded(self.c, function, || {
                body();
                unreachable!("the body panics")
            })
        })
    }

    fn function(&self, call: Call) -> Option<&'static str> {
        Fmi2::function_of(call).map(Function::name)
    }
    fn allowed(&self, call: Call, state: State) -> bool {
        Fmi2::function_of(call).is_some_and(|f| f.allowed_in(state))
    }
    fn after_error(&self) -> State {
        State::Error
    }
    fn after_discarded_step(&self) -> State {
        State::StepFailed
    }
    fn restored(&self, saved: State) -> State {
        saved
    }
    fn state_name(&self, state: State) -> &'static str {
        state.name()
    }
    fn named(&self, element: &str) -> String {
        let v = self.description().variable(element).unwrap_or_else(|| panic!("{}: no scalar {element}", self.pair));
        format!("{element} (value reference {})", v.value_reference)
    }
    fn sets_stop_time(&self) -> &'static str {
        "fmi2SetupExperiment"
    }
    fn arguments(&self) -> [&'static str; 3] {
        ["vr[]", "value[]", "FMUstate"]
    }
    fn states(&self) -> &'static [State] {
        &[
            State::Instantiated,
            State::InitializationMode,
            State::StepComplete,
            State::StepFailed,
            State::Terminated,
            State::Error,
            State::Fatal,
        ]
    }
    fn output_known(&self, known: &super::Variable) -> bool {
        known.causality == super::Causality::Input
    }
    fn kind_name(&self, kind: Kind) -> &'static str {
        match kind {
            Kind::Float64 => "Real",
            Kind::Int32 => "Integer",
            Kind::Boolean => "Boolean",
        }
    }
    fn logged_text(&self, text: &str) -> String {
        text.to_string()
    }
    fn table(&self) -> Vec<Call> {
        Function::all().map(Fmi2::call_of).collect()
    }
    fn only_elsewhere(&self, _: Call) -> &'static str {
        ""
    }
    fn invoke(&mut self, call: Call) -> Option<Status> {
        let function = Fmi2::function_of(call)?;
        let c = self.c;
        let vr = [0u32; 0];
        let (mut size, mut x, mut i, mut b) = (0usize, 0.0f64, 0i32, 0i32);
        let mut s: fmi2String = ptr::null();
        let mut state: fmi2FMUstate = ptr::null_mut();
        let mut kind: fmi2Status = 0;
        let raw = unsafe {
            match function {
                Function::SetDebugLogging => fmi2SetDebugLogging(c, 1, 0, ptr::null()),
                Function::FreeInstance => {
                    self.free();
                    fmi2Status_fmi2OK
                }
                Function::SetupExperiment => fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
                Function::EnterInitializationMode => fmi2EnterInitializationMode(c),
                Function::ExitInitializationMode => fmi2ExitInitializationMode(c),
                Function::Terminate => fmi2Terminate(c),
                Function::Reset => fmi2Reset(c),
                Function::GetReal => fmi2GetReal(c, vr.as_ptr(), 0, &mut x),
                Function::GetInteger => fmi2GetInteger(c, vr.as_ptr(), 0, &mut i),
                Function::GetBoolean => fmi2GetBoolean(c, vr.as_ptr(), 0, &mut b),
                Function::GetString => fmi2GetString(c, vr.as_ptr(), 0, &mut s),
                Function::SetReal => fmi2SetReal(c, vr.as_ptr(), 0, ptr::null()),
                Function::SetInteger => fmi2SetInteger(c, vr.as_ptr(), 0, ptr::null()),
                Function::SetBoolean => fmi2SetBoolean(c, vr.as_ptr(), 0, ptr::null()),
                Function::SetString => fmi2SetString(c, vr.as_ptr(), 0, ptr::null()),
                Function::GetFMUstate => {
                    let status = fmi2GetFMUstate(c, &mut state);
                    if status == fmi2Status_fmi2OK {
                        assert_eq!(fmi2FreeFMUstate(c, &mut state), fmi2Status_fmi2OK);
                    }
                    status
                }
                Function::SetFMUstate => fmi2SetFMUstate(c, ptr::null_mut()),
                Function::FreeFMUstate => fmi2FreeFMUstate(c, &mut state),
                Function::SerializedFMUstateSize => fmi2SerializedFMUstateSize(c, ptr::null_mut(), &mut size),
                Function::SerializeFMUstate => fmi2SerializeFMUstate(c, ptr::null_mut(), ptr::null_mut(), 0),
                Function::DeSerializeFMUstate => fmi2DeSerializeFMUstate(c, ptr::null(), 0, &mut state),
                Function::GetDirectionalDerivative => {
                    fmi2GetDirectionalDerivative(c, vr.as_ptr(), 0, vr.as_ptr(), 0, ptr::null(), &mut x)
                }
                Function::SetRealInputDerivatives => {
                    fmi2SetRealInputDerivatives(c, vr.as_ptr(), 0, ptr::null(), ptr::null())
                }
                Function::GetRealOutputDerivatives => {
                    fmi2GetRealOutputDerivatives(c, vr.as_ptr(), 0, ptr::null(), &mut x)
                }
                Function::DoStep => fmi2DoStep(c, 0.0, 1e-3, 1),
                Function::CancelStep => fmi2CancelStep(c),
                Function::GetStatus => fmi2GetStatus(c, fmi2StatusKind_fmi2DoStepStatus, &mut kind),
                Function::GetRealStatus => fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut x),
                Function::GetIntegerStatus => fmi2GetIntegerStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut i),
                Function::GetBooleanStatus => fmi2GetBooleanStatus(c, fmi2StatusKind_fmi2Terminated, &mut b),
                Function::GetStringStatus => fmi2GetStringStatus(c, fmi2StatusKind_fmi2PendingStatus, &mut s),
            }
        };
        Some(status(raw))
    }
}
