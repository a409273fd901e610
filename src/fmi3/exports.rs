//! The exported FMI 3.0 functions: the C signatures, each a thin shell around
//! [`shell::call`](crate::fmu::shell::call), which holds the state machine, logging and panic
//! containment for both FMI versions. Here: the argument checks and the calls into the neutral
//! layer, whose get and set are FMI 3.0's (value references, values, nValues), and the functions
//! these FMUs refuse, written by macro. Their safety contract is the FMI 3.0 standard's: pointers
//! as the standard defines them.
#![allow(clippy::missing_safety_doc)]

use super::logger::Fmi3Sink;
use super::state::{self, Function, State};
use crate::fmu::c_arrays::{list, CArray, CArrayMut};
use crate::fmu::description::Causality;
use crate::fmu::edition::{Edition, Flavour};
use crate::fmu::instance::{Booleans, BooleansMut, Component, Dialect, Failure, Host, Named, Outcome, Slave};
use crate::fmu::logger::{LogSink, Logger, CATEGORIES};
use crate::fmu::panics;
use crate::fmu::shell::{self, StateNames};
use crate::fmu::status::Status;
use crate::fmu::xml::fmi3::type_name;
use crate::models::registry;
use fmi_sys::fmi3::*;
use std::ffi::{c_char, CStr};
use std::path::PathBuf;
use std::ptr;
use std::sync::Arc;

/// FMI 3.0 names an array's element by its place in the array and the array's value reference,
/// and any other scalar by its own.
fn scalar(n: &Named) -> String {
    if n.array {
        format!("{} (element {} of {}, value reference {})", n.name, n.element, n.variable, n.value_reference)
    } else {
        format!("{} (value reference {})", n.name, n.value_reference)
    }
}

const FMI3: Dialect = Dialect {
    prefix: "fmi3",
    types: ["Float64", "Int32", "Boolean"],
    sets_stop_time: "fmi3EnterInitializationMode",
    scalar,
    unknown: "; in FMI 3.0 an array is one variable, with one value reference for all its elements",
};
const STATE_NAMES: StateNames = StateNames { argument: "FMUState", token: "instantiationToken" };

/// One FMI 3.0 call on an instance (see [`shell::call`]).
///
/// # Safety
/// `instance` is NULL or a pointer returned by `fmi3InstantiateCoSimulation` and not yet freed.
unsafe fn call(
    instance: fmi3Instance,
    function: Function,
    describe: impl FnOnce() -> String,
    body: impl FnOnce(&mut dyn Slave) -> Outcome,
) -> fmi3Status {
    shell::call::<Component, Function>(instance, function, describe, |c| body(&mut **c)) as fmi3Status
}

/// An output argument, refusing NULL.
unsafe fn out<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T, Failure> {
    p.as_mut().ok_or_else(|| Failure::error(format!("{what} is NULL")))
}

fn not_supported(what: &str) -> Outcome {
    Err(Failure::error(what.to_string()))
}

/// The body of a function the table allows nowhere (it never runs).
fn allowed_nowhere(function: Function) -> Outcome {
    not_supported(function.only_elsewhere())
}

// ---------------------------------------------------------------------------------------------
// Value references

/// The host's value references, refused unread where they are more than any list of this model's
/// variables (the independent variable too) needs.
unsafe fn references<'a>(s: &dyn Slave, vr: *const u32, n: usize) -> Result<&'a [u32], Failure> {
    list(vr, n, s.references().len(), "this model's variables", "valueReferences[]")
}

/// The accessors of the types these models have no variables of: a no-op without value
/// references, else an error naming the first. The host's values are never touched.
fn no_such_type(s: &dyn Slave, type_: &str, vrs: &[u32], n_values: usize) -> Outcome {
    if let Some(&vr) = vrs.first() {
        let what = if let Some(target) = s.references().get(vr) {
            let (name, t) = (s.description().name_of(target), type_name(target.kind));
            let use_ = match target.causality {
                // The independent variable is only read.
                Causality::Independent => format!("fmi3Get{t}"),
                _ => format!("fmi3Get{t}/fmi3Set{t}"),
            };
            format!(
                "value reference {vr} ({name}) is of type {t}, and these models have no {type_} variables (use {use_} for it)"
            )
        } else {
            format!("unknown value reference {vr}: these models have no {type_} variables")
        };
        return Err(Failure::error(what));
    }
    if n_values != 0 {
        return Err(Failure::error(format!("expects 0 values for these value references, got {n_values}")));
    }
    Ok(Status::Ok)
}

/// The Clock functions: a no-op without value references, else an error naming the first.
fn no_clocks(s: &dyn Slave, vrs: &[u32]) -> Outcome {
    match vrs.first() {
        None => Ok(Status::Ok),
        Some(&vr) => match s.references().get(vr) {
            Some(t) => Err(Failure::error(format!(
                "value reference {vr} ({}) is no Clock: these models have no Clocks",
                s.description().name_of(t)
            ))),
            None => Err(Failure::error(format!("unknown value reference {vr}: these models have no Clocks"))),
        },
    }
}

// ---------------------------------------------------------------------------------------------
// Inquiry, instantiation, logging

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// The logger of an instance being created: the host's callback (FMI 3.0 allows none).
fn logger_for(
    name: &CStr,
    logging_on: bool,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> Logger {
    let sink = log_message.map(|_| Arc::new(Fmi3Sink { callback: log_message, environment }) as Arc<dyn LogSink>);
    Logger::new(sink, name, logging_on)
}

unsafe fn name_of<'a>(instance_name: fmi3String) -> &'a CStr {
    if instance_name.is_null() {
        c""
    } else {
        CStr::from_ptr(instance_name)
    }
}

/// The resource folder FMI 3.0 passes as a plain path (with a trailing separator), or none.
unsafe fn resource_folder(resource_path: fmi3String) -> Option<PathBuf> {
    if resource_path.is_null() {
        return None;
    }
    let bytes = CStr::from_ptr(resource_path).to_bytes();
    if bytes.is_empty() {
        return None;
    }
    #[cfg(unix)]
    let path = PathBuf::from(<std::ffi::OsStr as std::os::unix::ffi::OsStrExt>::from_bytes(bytes));
    #[cfg(not(unix))]
    let path = PathBuf::from(String::from_utf8_lossy(bytes).into_owned());
    Some(path)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required_intermediate_variables: *const fmi3ValueReference,
    n_required_intermediate_variables: usize,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    panics::install_hook();
    let created = panics::contain(|| {
        let name = name_of(instance_name);
        let logger = logger_for(name, logging_on, instance_environment, log_message);
        let refuse = |why: String| {
            logger.error(&format!("fmi3InstantiateCoSimulation: {why}"));
            None
        };
        if name.to_string_lossy().trim().is_empty() {
            return refuse("the instance name is NULL, empty or blank".into());
        }
        if instantiation_token.is_null() {
            return refuse("the instantiationToken is NULL".into());
        }
        if event_mode_used {
            return refuse("eventModeUsed = true, but these FMUs have no Event Mode (hasEventMode=\"false\"): instantiate with eventModeUsed = false".into());
        }
        if n_required_intermediate_variables > 0 {
            return refuse(format!(
                "{n_required_intermediate_variables} requiredIntermediateVariables were given, but these FMUs provide no intermediate update (providesIntermediateUpdate=\"false\")"
            ));
        }
        // earlyReturnAllowed is read and ignored: fmi3DoStep never returns early; the
        // intermediateUpdate callback is never called.
        let token = CStr::from_ptr(instantiation_token).to_string_lossy();
        let (guid, flavour) = Flavour::of_token(&token);
        let resources = resource_folder(resource_path);
        let host = Host { logger: logger.clone(), dialect: &FMI3, edition: Edition::Fmi3(flavour) };
        match registry::instantiate(guid, resources.as_deref(), host) {
            Ok(component) => Some(Box::into_raw(Box::new(component)) as fmi3Instance),
            Err(why) => refuse(format!("instantiationToken: {why}")),
        }
    });
    created.ok().flatten().unwrap_or(ptr::null_mut())
}

/// Model Exchange and Scheduled Execution are refused, with the reason for the host.
unsafe fn refuse_interface(
    function: &str,
    instance_name: fmi3String,
    logging_on: bool,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    interface: &str,
) -> fmi3Instance {
    panics::install_hook();
    let _ = panics::contain(|| {
        let logger = logger_for(name_of(instance_name), logging_on, environment, log_message);
        logger.error(&format!(
            "{function}: these FMUs are co-simulation only: their modelDescription.xml has no <{interface}> (use fmi3InstantiateCoSimulation)"
        ));
    });
    ptr::null_mut()
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instance_name: fmi3String,
    _instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    refuse_interface(
        "fmi3InstantiateModelExchange",
        instance_name,
        logging_on,
        instance_environment,
        log_message,
        "ModelExchange",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instance_name: fmi3String,
    _instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _clock_update: fmi3ClockUpdateCallback,
    _lock_preemption: fmi3LockPreemptionCallback,
    _unlock_preemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    refuse_interface(
        "fmi3InstantiateScheduledExecution",
        instance_name,
        logging_on,
        instance_environment,
        log_message,
        "ScheduledExecution",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    if instance.is_null() {
        return;
    }
    let status = call(instance, Function::FreeInstance, String::new, |_| Ok(Status::Ok));
    if status == fmi3Status_fmi3OK {
        // The host's logger and environment may be gone now: dropping logs nothing.
        let _ = panics::contain(|| drop(Box::from_raw(instance as *mut Component)));
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    call(
        instance,
        Function::SetDebugLogging,
        || format!("(loggingOn={logging_on}, nCategories={n_categories})"),
        |s| {
            let names = list(categories, n_categories, CATEGORIES.len(), "the log categories", "categories[]")?;
            // Not reserved from n: a host's absurd count must not become an allocation.
            let mut texts = Vec::new();
            for &p in names {
                if p.is_null() {
                    return Err(Failure::error("a category name is NULL"));
                }
                texts.push(CStr::from_ptr(p).to_string_lossy().into_owned());
            }
            s.logger_mut().set_debug_logging(logging_on, texts.iter().map(String::as_str)).map_err(Failure::error)?;
            Ok(Status::Ok)
        },
    )
}

// ---------------------------------------------------------------------------------------------
// Life cycle

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    let describe = || {
        format!("(toleranceDefined={tolerance_defined}, tolerance={tolerance}, startTime={start_time}, stopTimeDefined={stop_time_defined}, stopTime={stop_time})")
    };
    call(instance, Function::EnterInitializationMode, describe, |s| {
        // The tolerance is ignored, as a co-simulation FMU may: the plant's RK4 substeps and the
        // controller's ticks have fixed sizes.
        s.setup_experiment(start_time, stop_time_defined.then_some(stop_time))?;
        s.enter_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    call(instance, Function::ExitInitializationMode, String::new, |s| s.exit_initialization_mode())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    call(instance, Function::Terminate, String::new, |s| s.terminate())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    call(instance, Function::Reset, String::new, |s| s.reset())
}

// ---------------------------------------------------------------------------------------------
// Getting and setting values: Float64, Int32 and Boolean variables exist

/// The getters and setters of the types these models have variables of: the neutral layer's own
/// calls; `$wrap` makes its argument of the host's array.
macro_rules! variables_of_type {
    ($($get:ident / $get_fn:ident, $set:ident / $set_fn:ident: $t:ty as $c:ty,
       $getter:ident <- $wrap_mut:path, $setter:ident <- $wrap:path;)*) => {$(
        #[no_mangle]
        // The cast is to the type itself except for Boolean, where it is the point.
        #[allow(clippy::unnecessary_cast)]
        pub unsafe extern "C" fn $get(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            n: usize,
            values: *mut $t,
            n_values: usize,
        ) -> fmi3Status {
            call(instance, Function::$get_fn, || format!("(nValueReferences={n}, nValues={n_values})"), |s| {
                let vr = references(s, vr, n)?;
                s.$getter(vr, $wrap_mut(CArrayMut::new(values as *mut $c, n_values, "values[]")))
            })
        }

        #[no_mangle]
        #[allow(clippy::unnecessary_cast)]
        pub unsafe extern "C" fn $set(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            n: usize,
            values: *const $t,
            n_values: usize,
        ) -> fmi3Status {
            call(instance, Function::$set_fn, || format!("(nValueReferences={n}, nValues={n_values})"), |s| {
                let vr = references(s, vr, n)?;
                s.$setter(vr, $wrap(CArray::new(values as *const $c, n_values, "values[]")))
            })
        }
    )*};
}

/// The array itself, for the kinds whose host type is the neutral layer's.
fn same<T>(array: T) -> T {
    array
}

variables_of_type! {
    fmi3GetFloat64 / GetFloat64, fmi3SetFloat64 / SetFloat64: fmi3Float64 as f64, get_real <- same, set_real <- same;
    fmi3GetInt32 / GetInt32, fmi3SetInt32 / SetInt32: fmi3Int32 as i32, get_integer <- same, set_integer <- same;
    // fmi3Boolean is C's bool: written as bytes 0 or 1, read as bytes with any non-zero one true
    // (a C bool from a careless host is no Rust bool).
    fmi3GetBoolean / GetBoolean, fmi3SetBoolean / SetBoolean: fmi3Boolean as u8,
        get_boolean <- BooleansMut::Byte, set_boolean <- Booleans::Byte;
}

/// The getters and setters of the types these models have no variables of: a no-op without
/// value references, else an error naming the first; the host's values are never touched.
macro_rules! no_variables_of_type {
    ($($get:ident / $get_fn:ident, $set:ident / $set_fn:ident: $t:ty, $name:literal;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            n: usize,
            _values: *mut $t,
            n_values: usize,
        ) -> fmi3Status {
            call(instance, Function::$get_fn, || format!("(nValueReferences={n}, nValues={n_values})"), |s| {
                no_such_type(s, $name, references(s, vr, n)?, n_values)
            })
        }

        #[no_mangle]
        pub unsafe extern "C" fn $set(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            n: usize,
            _values: *const $t,
            n_values: usize,
        ) -> fmi3Status {
            call(instance, Function::$set_fn, || format!("(nValueReferences={n}, nValues={n_values})"), |s| {
                no_such_type(s, $name, references(s, vr, n)?, n_values)
            })
        }
    )*};
}

no_variables_of_type! {
    fmi3GetFloat32 / GetFloat32, fmi3SetFloat32 / SetFloat32: fmi3Float32, "Float32";
    fmi3GetInt8 / GetInt8, fmi3SetInt8 / SetInt8: fmi3Int8, "Int8";
    fmi3GetUInt8 / GetUInt8, fmi3SetUInt8 / SetUInt8: fmi3UInt8, "UInt8";
    fmi3GetInt16 / GetInt16, fmi3SetInt16 / SetInt16: fmi3Int16, "Int16";
    fmi3GetUInt16 / GetUInt16, fmi3SetUInt16 / SetUInt16: fmi3UInt16, "UInt16";
    fmi3GetUInt32 / GetUInt32, fmi3SetUInt32 / SetUInt32: fmi3UInt32, "UInt32";
    fmi3GetInt64 / GetInt64, fmi3SetInt64 / SetInt64: fmi3Int64, "Int64";
    fmi3GetUInt64 / GetUInt64, fmi3SetUInt64 / SetUInt64: fmi3UInt64, "UInt64";
    fmi3GetString / GetString, fmi3SetString / SetString: fmi3String, "String";
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    _value_sizes: *mut usize,
    _values: *mut fmi3Binary,
    n_values: usize,
) -> fmi3Status {
    call(
        instance,
        Function::GetBinary,
        || format!("(nValueReferences={n}, nValues={n_values})"),
        |s| no_such_type(s, "Binary", references(s, vr, n)?, n_values),
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    _value_sizes: *const usize,
    _values: *const fmi3Binary,
    n_values: usize,
) -> fmi3Status {
    call(
        instance,
        Function::SetBinary,
        || format!("(nValueReferences={n}, nValues={n_values})"),
        |s| no_such_type(s, "Binary", references(s, vr, n)?, n_values),
    )
}

// Clocks: none. A Clock value has no count of its own (one per reference): with no reference,
// nothing is touched; any reference is refused.

#[no_mangle]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    _values: *mut fmi3Clock,
) -> fmi3Status {
    call(
        instance,
        Function::GetClock,
        || format!("(nValueReferences={n})"),
        |s| no_such_type(s, "Clock", references(s, vr, n)?, 0),
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    _values: *const fmi3Clock,
) -> fmi3Status {
    call(
        instance,
        Function::SetClock,
        || format!("(nValueReferences={n})"),
        |s| no_such_type(s, "Clock", references(s, vr, n)?, 0),
    )
}

/// The Clock interval and shift functions: refused for any reference (these models have none).
macro_rules! no_clock_functions {
    ($($name:ident / $function:ident ($($arg:ident: $ty:ty),*);)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, vr: *const fmi3ValueReference, n: usize, $($arg: $ty),*) -> fmi3Status {
            call(instance, Function::$function, || format!("(nValueReferences={n})"), |s| {
                no_clocks(s, references(s, vr, n)?)
            })
        }
    )*};
}

no_clock_functions! {
    fmi3GetIntervalDecimal / GetIntervalDecimal(_intervals: *mut fmi3Float64, _qualifiers: *mut fmi3IntervalQualifier);
    fmi3GetIntervalFraction / GetIntervalFraction(_counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64, _qualifiers: *mut fmi3IntervalQualifier);
    fmi3GetShiftDecimal / GetShiftDecimal(_shifts: *mut fmi3Float64);
    fmi3GetShiftFraction / GetShiftFraction(_counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64);
    fmi3SetIntervalDecimal / SetIntervalDecimal(_intervals: *const fmi3Float64);
    fmi3SetIntervalFraction / SetIntervalFraction(_counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64);
    fmi3SetShiftDecimal / SetShiftDecimal(_shifts: *const fmi3Float64);
    fmi3SetShiftFraction / SetShiftFraction(_counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64);
}

// ---------------------------------------------------------------------------------------------
// FMU state

#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(instance: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    call(instance, Function::GetFMUState, String::new, |s| shell::save_state(s, state, &STATE_NAMES))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(instance: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    call(instance, Function::SetFMUState, String::new, |s| {
        shell::restore_state(s, state, &STATE_NAMES)?;
        // A state serialized by the FMI 2.0 interface of the same model may hold an FMI 2.0 state.
        let restored = s.state();
        s.set_state(state::from_saved(restored));
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(instance: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    call(instance, Function::FreeFMUState, String::new, |s| shell::free_state(s, state, &STATE_NAMES))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    call(instance, Function::SerializedFMUStateSize, String::new, |s| {
        let size = out(size, "size")?;
        *size = shell::serialized(s, state, &STATE_NAMES)?.len();
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    call(
        instance,
        Function::SerializeFMUState,
        || format!("(size={size})"),
        |s| shell::serialize_into(s, state, bytes, size, &STATE_NAMES, "fmi3SerializedFMUStateSize"),
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    call(
        instance,
        Function::DeserializeFMUState,
        || format!("(size={size})"),
        |s| shell::deserialize_into(s, bytes, size, state, &STATE_NAMES),
    )
}

// ---------------------------------------------------------------------------------------------
// Functions these FMUs refuse: the capability flags or the table say so

/// Exported functions whose body is a refusal; each ignores its arguments but the instance.
macro_rules! refused {
    ($($name:ident / $function:ident ($($arg:ident: $ty:ty),*) => $why:expr;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, $($arg: $ty),*) -> fmi3Status {
            call(instance, Function::$function, String::new, |_| $why)
        }
    )*};
}

const NO_PER_ELEMENT_DEPENDENCIES: &str = "per-element dependencies are not provided (providesPerElementDependencies=\"false\"): the ModelStructure of modelDescription.xml lists them per variable";

refused! {
    fmi3EnterEventMode / EnterEventMode() => not_supported(
        "these FMUs have no Event Mode (hasEventMode=\"false\"; fmi3InstantiateCoSimulation refuses eventModeUsed = true)");
    fmi3GetNumberOfVariableDependencies / GetNumberOfVariableDependencies(
        _value_reference: fmi3ValueReference, _n_dependencies: *mut usize) => not_supported(NO_PER_ELEMENT_DEPENDENCIES);
    fmi3GetVariableDependencies / GetVariableDependencies(
        _dependent: fmi3ValueReference, _element_indices_of_dependent: *mut usize, _independents: *mut fmi3ValueReference,
        _element_indices_of_independents: *mut usize, _dependency_kinds: *mut fmi3DependencyKind, _n_dependencies: usize
    ) => not_supported(NO_PER_ELEMENT_DEPENDENCIES);
    fmi3GetDirectionalDerivative / GetDirectionalDerivative(
        _unknowns: *const fmi3ValueReference, _n_unknowns: usize, _knowns: *const fmi3ValueReference, _n_knowns: usize,
        _seed: *const fmi3Float64, _n_seed: usize, _sensitivity: *mut fmi3Float64, _n_sensitivity: usize
    ) => not_supported("directional derivatives are not provided (providesDirectionalDerivatives=\"false\")");
    fmi3GetAdjointDerivative / GetAdjointDerivative(
        _unknowns: *const fmi3ValueReference, _n_unknowns: usize, _knowns: *const fmi3ValueReference, _n_knowns: usize,
        _seed: *const fmi3Float64, _n_seed: usize, _sensitivity: *mut fmi3Float64, _n_sensitivity: usize
    ) => not_supported("adjoint derivatives are not provided (providesAdjointDerivatives=\"false\")");
    fmi3EnterConfigurationMode / EnterConfigurationMode() => not_supported(
        "these FMUs have no structural parameters, so no Configuration Mode or Reconfiguration Mode to enter");
    fmi3ExitConfigurationMode / ExitConfigurationMode() => allowed_nowhere(Function::ExitConfigurationMode);
    fmi3EvaluateDiscreteStates / EvaluateDiscreteStates() => allowed_nowhere(Function::EvaluateDiscreteStates);
    fmi3UpdateDiscreteStates / UpdateDiscreteStates(
        _discrete_states_need_update: *mut fmi3Boolean, _terminate_simulation: *mut fmi3Boolean,
        _nominals_of_continuous_states_changed: *mut fmi3Boolean, _values_of_continuous_states_changed: *mut fmi3Boolean,
        _next_event_time_defined: *mut fmi3Boolean, _next_event_time: *mut fmi3Float64
    ) => allowed_nowhere(Function::UpdateDiscreteStates);
    fmi3EnterContinuousTimeMode / EnterContinuousTimeMode() => allowed_nowhere(Function::EnterContinuousTimeMode);
    fmi3CompletedIntegratorStep / CompletedIntegratorStep(
        _no_set_fmu_state_prior_to_current_point: fmi3Boolean, _enter_event_mode: *mut fmi3Boolean,
        _terminate_simulation: *mut fmi3Boolean
    ) => allowed_nowhere(Function::CompletedIntegratorStep);
    fmi3SetTime / SetTime(_time: fmi3Float64) => allowed_nowhere(Function::SetTime);
    fmi3SetContinuousStates / SetContinuousStates(_continuous_states: *const fmi3Float64, _n: usize)
        => allowed_nowhere(Function::SetContinuousStates);
    fmi3GetContinuousStateDerivatives / GetContinuousStateDerivatives(_derivatives: *mut fmi3Float64, _n: usize)
        => allowed_nowhere(Function::GetContinuousStateDerivatives);
    fmi3GetEventIndicators / GetEventIndicators(_event_indicators: *mut fmi3Float64, _n: usize)
        => allowed_nowhere(Function::GetEventIndicators);
    fmi3GetContinuousStates / GetContinuousStates(_continuous_states: *mut fmi3Float64, _n: usize)
        => allowed_nowhere(Function::GetContinuousStates);
    fmi3GetNominalsOfContinuousStates / GetNominalsOfContinuousStates(_nominals: *mut fmi3Float64, _n: usize)
        => allowed_nowhere(Function::GetNominalsOfContinuousStates);
    fmi3GetNumberOfEventIndicators / GetNumberOfEventIndicators(_n_event_indicators: *mut usize)
        => allowed_nowhere(Function::GetNumberOfEventIndicators);
    fmi3GetNumberOfContinuousStates / GetNumberOfContinuousStates(_n_continuous_states: *mut usize)
        => allowed_nowhere(Function::GetNumberOfContinuousStates);
    fmi3EnterStepMode / EnterStepMode() => allowed_nowhere(Function::EnterStepMode);
    fmi3GetOutputDerivatives / GetOutputDerivatives(
        _vr: *const fmi3ValueReference, _n: usize, _orders: *const fmi3Int32, _values: *mut fmi3Float64, _n_values: usize
    ) => not_supported("output derivatives are not provided (maxOutputDerivativeOrder=\"0\")");
    fmi3ActivateModelPartition / ActivateModelPartition(_clock_reference: fmi3ValueReference, _activation_time: fmi3Float64)
        => allowed_nowhere(Function::ActivateModelPartition);
}

// ---------------------------------------------------------------------------------------------
// Co-simulation

#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    let (t, h) = (current_communication_point, communication_step_size);
    call(
        instance,
        Function::DoStep,
        || format!("(currentCommunicationPoint={t}, communicationStepSize={h})"),
        |s| {
            let event = out(event_handling_needed, "eventHandlingNeeded")?;
            let terminate = out(terminate_simulation, "terminateSimulation")?;
            let early = out(early_return, "earlyReturn")?;
            let last = out(last_successful_time, "lastSuccessfulTime")?;
            let outcome = s.do_step(t, h);
            // No events, no request to stop, never early; the FMU's time: t + h after a step, the
            // time it kept (t) after a refused one.
            (*event, *terminate, *early, *last) = (false, false, false, s.time());
            outcome
        },
    )
}

// The signatures above are those of the standard's headers, checked by the compiler.
const _: () = {
    let _: fmi3GetVersionTYPE = Some(fmi3GetVersion);
    let _: fmi3SetDebugLoggingTYPE = Some(fmi3SetDebugLogging);
    let _: fmi3InstantiateModelExchangeTYPE = Some(fmi3InstantiateModelExchange);
    let _: fmi3InstantiateCoSimulationTYPE = Some(fmi3InstantiateCoSimulation);
    let _: fmi3InstantiateScheduledExecutionTYPE = Some(fmi3InstantiateScheduledExecution);
    let _: fmi3FreeInstanceTYPE = Some(fmi3FreeInstance);
    let _: fmi3EnterInitializationModeTYPE = Some(fmi3EnterInitializationMode);
    let _: fmi3ExitInitializationModeTYPE = Some(fmi3ExitInitializationMode);
    let _: fmi3EnterEventModeTYPE = Some(fmi3EnterEventMode);
    let _: fmi3TerminateTYPE = Some(fmi3Terminate);
    let _: fmi3ResetTYPE = Some(fmi3Reset);
    let _: fmi3GetFloat32TYPE = Some(fmi3GetFloat32);
    let _: fmi3GetFloat64TYPE = Some(fmi3GetFloat64);
    let _: fmi3GetInt8TYPE = Some(fmi3GetInt8);
    let _: fmi3GetUInt8TYPE = Some(fmi3GetUInt8);
    let _: fmi3GetInt16TYPE = Some(fmi3GetInt16);
    let _: fmi3GetUInt16TYPE = Some(fmi3GetUInt16);
    let _: fmi3GetInt32TYPE = Some(fmi3GetInt32);
    let _: fmi3GetUInt32TYPE = Some(fmi3GetUInt32);
    let _: fmi3GetInt64TYPE = Some(fmi3GetInt64);
    let _: fmi3GetUInt64TYPE = Some(fmi3GetUInt64);
    let _: fmi3GetBooleanTYPE = Some(fmi3GetBoolean);
    let _: fmi3GetStringTYPE = Some(fmi3GetString);
    let _: fmi3GetBinaryTYPE = Some(fmi3GetBinary);
    let _: fmi3GetClockTYPE = Some(fmi3GetClock);
    let _: fmi3SetFloat32TYPE = Some(fmi3SetFloat32);
    let _: fmi3SetFloat64TYPE = Some(fmi3SetFloat64);
    let _: fmi3SetInt8TYPE = Some(fmi3SetInt8);
    let _: fmi3SetUInt8TYPE = Some(fmi3SetUInt8);
    let _: fmi3SetInt16TYPE = Some(fmi3SetInt16);
    let _: fmi3SetUInt16TYPE = Some(fmi3SetUInt16);
    let _: fmi3SetInt32TYPE = Some(fmi3SetInt32);
    let _: fmi3SetUInt32TYPE = Some(fmi3SetUInt32);
    let _: fmi3SetInt64TYPE = Some(fmi3SetInt64);
    let _: fmi3SetUInt64TYPE = Some(fmi3SetUInt64);
    let _: fmi3SetBooleanTYPE = Some(fmi3SetBoolean);
    let _: fmi3SetStringTYPE = Some(fmi3SetString);
    let _: fmi3SetBinaryTYPE = Some(fmi3SetBinary);
    let _: fmi3SetClockTYPE = Some(fmi3SetClock);
    let _: fmi3GetNumberOfVariableDependenciesTYPE = Some(fmi3GetNumberOfVariableDependencies);
    let _: fmi3GetVariableDependenciesTYPE = Some(fmi3GetVariableDependencies);
    let _: fmi3GetFMUStateTYPE = Some(fmi3GetFMUState);
    let _: fmi3SetFMUStateTYPE = Some(fmi3SetFMUState);
    let _: fmi3FreeFMUStateTYPE = Some(fmi3FreeFMUState);
    let _: fmi3SerializedFMUStateSizeTYPE = Some(fmi3SerializedFMUStateSize);
    let _: fmi3SerializeFMUStateTYPE = Some(fmi3SerializeFMUState);
    let _: fmi3DeserializeFMUStateTYPE = Some(fmi3DeserializeFMUState);
    let _: fmi3GetDirectionalDerivativeTYPE = Some(fmi3GetDirectionalDerivative);
    let _: fmi3GetAdjointDerivativeTYPE = Some(fmi3GetAdjointDerivative);
    let _: fmi3EnterConfigurationModeTYPE = Some(fmi3EnterConfigurationMode);
    let _: fmi3ExitConfigurationModeTYPE = Some(fmi3ExitConfigurationMode);
    let _: fmi3GetIntervalDecimalTYPE = Some(fmi3GetIntervalDecimal);
    let _: fmi3GetIntervalFractionTYPE = Some(fmi3GetIntervalFraction);
    let _: fmi3GetShiftDecimalTYPE = Some(fmi3GetShiftDecimal);
    let _: fmi3GetShiftFractionTYPE = Some(fmi3GetShiftFraction);
    let _: fmi3SetIntervalDecimalTYPE = Some(fmi3SetIntervalDecimal);
    let _: fmi3SetIntervalFractionTYPE = Some(fmi3SetIntervalFraction);
    let _: fmi3SetShiftDecimalTYPE = Some(fmi3SetShiftDecimal);
    let _: fmi3SetShiftFractionTYPE = Some(fmi3SetShiftFraction);
    let _: fmi3EvaluateDiscreteStatesTYPE = Some(fmi3EvaluateDiscreteStates);
    let _: fmi3UpdateDiscreteStatesTYPE = Some(fmi3UpdateDiscreteStates);
    let _: fmi3EnterContinuousTimeModeTYPE = Some(fmi3EnterContinuousTimeMode);
    let _: fmi3CompletedIntegratorStepTYPE = Some(fmi3CompletedIntegratorStep);
    let _: fmi3SetTimeTYPE = Some(fmi3SetTime);
    let _: fmi3SetContinuousStatesTYPE = Some(fmi3SetContinuousStates);
    let _: fmi3GetContinuousStateDerivativesTYPE = Some(fmi3GetContinuousStateDerivatives);
    let _: fmi3GetEventIndicatorsTYPE = Some(fmi3GetEventIndicators);
    let _: fmi3GetContinuousStatesTYPE = Some(fmi3GetContinuousStates);
    let _: fmi3GetNominalsOfContinuousStatesTYPE = Some(fmi3GetNominalsOfContinuousStates);
    let _: fmi3GetNumberOfEventIndicatorsTYPE = Some(fmi3GetNumberOfEventIndicators);
    let _: fmi3GetNumberOfContinuousStatesTYPE = Some(fmi3GetNumberOfContinuousStates);
    let _: fmi3EnterStepModeTYPE = Some(fmi3EnterStepMode);
    let _: fmi3GetOutputDerivativesTYPE = Some(fmi3GetOutputDerivatives);
    let _: fmi3DoStepTYPE = Some(fmi3DoStep);
    let _: fmi3ActivateModelPartitionTYPE = Some(fmi3ActivateModelPartition);
};

/// Seams for the Rust tests. Nothing here is exported from the shared library (no
/// `#[no_mangle]`), so hosts never see it.
#[doc(hidden)]
pub mod testing {
    use super::*;

    /// The state-machine state of an instance.
    ///
    /// # Safety
    /// `instance` is a live pointer from `fmi3InstantiateCoSimulation`.
    pub unsafe fn state(instance: fmi3Instance) -> State {
        (*(instance as *mut Component)).state()
    }

    /// Runs `body` inside the wrapper every exported function uses, as `function` would.
    ///
    /// # Safety
    /// `instance` is NULL or a live pointer from `fmi3InstantiateCoSimulation`.
    pub unsafe fn guarded(instance: fmi3Instance, function: Function, body: impl FnOnce() -> Status) -> fmi3Status {
        call(instance, function, String::new, |_| Ok(body()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmu::instance::Instance;
    use crate::fmu::model::FixedModel;
    use crate::models::controller::ArmController;

    /// An ArmController instance as a host of `flavour` loads it, and a value reference by name.
    fn controller(flavour: Flavour) -> (Instance<ArmController>, impl Fn(&str) -> u32) {
        let (d, edition) = (ArmController::description(), Edition::Fmi3(flavour));
        let host = Host { logger: Logger::new(None, c"rendering", false), dialect: &FMI3, edition };
        let instance = Instance::<ArmController>::new(host, d, ()).unwrap();
        let references = d.references(edition);
        let vr = move |name: &str| references.iter().find(|(_, t)| d.name_of(t) == name).unwrap().0;
        (instance, vr)
    }

    fn refusal(instance: &mut Instance<ArmController>, vrs: &[u32], values: &[f64]) -> String {
        instance.set_real(vrs, CArray::from(values)).unwrap_err().message
    }

    #[test]
    fn refusals_name_an_array_element_by_its_place_and_the_arrays_value_reference() {
        let (mut f, vr) = controller(Flavour::Arrays);
        assert_eq!(
            refusal(&mut f, &[vr("q")], &[0.0, f64::NAN]),
            format!("q[2] (element 2 of q, value reference {}) = NaN is not a finite number", vr("q"))
        );
        assert_eq!(
            refusal(&mut f, &[vr("kp")], &[-1.0]),
            format!("kp (value reference {}) = -1 lies outside its declared range [0, inf]", vr("kp"))
        );
    }

    #[test]
    fn refusals_in_the_scalar_flavour_name_each_element_by_its_own_value_reference() {
        let (mut f, vr) = controller(Flavour::Scalars);
        assert_eq!(
            refusal(&mut f, &[vr("q[1]"), vr("q[2]")], &[0.0, f64::NAN]),
            format!("q[2] (value reference {}) = NaN is not a finite number", vr("q[2]"))
        );
        assert_eq!(vr("q[2]"), vr("q[1]") + 1, "every element its own value reference");
    }
}
