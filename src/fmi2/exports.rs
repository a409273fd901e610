//! The exported FMI 2.0 co-simulation functions. Each is a thin shell around [`call`]: catch
//! panics, check the instance pointer and the calling-sequence table, check the arguments,
//! dispatch to the instance, and turn the result into a status, a log message and a state.
//! Their safety contract is the FMI 2.0 standard's: pointers as the standard defines them.
#![allow(clippy::missing_safety_doc)]

use super::logger::Fmi2Sink;
use super::state::{Function, State};
use crate::fmu::c_arrays::{list, slice, slice_mut, CArray, CArrayMut};
use crate::fmu::edition::Edition;
use crate::fmu::instance::{Booleans, BooleansMut, Component, Dialect, Failure, Host, Named, Outcome, Slave};
use crate::fmu::logger::{Logger, CATEGORIES};
use crate::fmu::panics;
use crate::fmu::shell::{self, StateNames};
use crate::fmu::status::Status;
use crate::models::registry;
use fmi_sys::fmi2::*;
use std::ffi::{c_char, CStr};
use std::ptr;
use std::sync::Arc;

/// FMI 2.0 names every scalar by its own value reference.
fn scalar(n: &Named) -> String {
    format!("{} (value reference {})", n.name, n.value_reference)
}

const FMI2: Dialect = Dialect {
    prefix: "fmi2",
    types: ["Real", "Integer", "Boolean"],
    sets_stop_time: "fmi2SetupExperiment",
    scalar,
    unknown: "",
};
const STATE_NAMES: StateNames = StateNames { argument: "FMUstate", token: "GUID" };

/// One FMI 2.0 call on an instance (see [`shell::call`]).
///
/// # Safety
/// `c` is NULL or a pointer returned by `fmi2Instantiate` and not yet freed.
unsafe fn call(
    c: fmi2Component,
    function: Function,
    describe: impl FnOnce() -> String,
    body: impl FnOnce(&mut dyn Slave) -> Outcome,
) -> fmi2Status {
    shell::call::<Component, Function>(c, function, describe, |component| body(&mut **component)) as fmi2Status
}

fn not_supported(what: &str) -> Outcome {
    Err(Failure::error(what.to_string()))
}

// ---------------------------------------------------------------------------------------------
// Inquiry, instantiation, logging

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// The folder a resource location names. FMI 2.0 gives it as a URI (`file:///a/b`, `file:/a/b`,
/// `file://localhost/a/b`, percent-escaped; on Windows `file:///C:/a`, a share as
/// `file://server/share`); some hosts pass a plain absolute path, taken as it is. The bytes are
/// decoded as they come (a path need not be UTF-8). None for other schemes and relative paths.
fn resource_path(location: &[u8]) -> Option<std::path::PathBuf> {
    let Some(rest) = location.strip_prefix(b"file:") else {
        let plain = bytes_to_path(location.to_vec())?;
        let windows_drive = matches!(location, [drive, b':', b'\\' | b'/', ..] if drive.is_ascii_alphabetic());
        return (plain.is_absolute() || windows_drive).then_some(plain);
    };
    let mut decoded = Vec::with_capacity(rest.len());
    let mut i = 0;
    while i < rest.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        match (rest[i], rest.get(i + 1).and_then(|&b| hex(b)), rest.get(i + 2).and_then(|&b| hex(b))) {
            (b'%', Some(hi), Some(lo)) => {
                decoded.push((hi * 16 + lo) as u8);
                i += 3;
            }
            (b, _, _) => {
                decoded.push(b);
                i += 1;
            }
        }
    }
    let path: &[u8] = &decoded;
    let path = match path.strip_prefix(b"//") {
        // An authority: empty or localhost is this machine; another host is a network share.
        Some(after) => {
            let (host, local) = after.split_at(after.iter().position(|&b| b == b'/').unwrap_or(after.len()));
            if host.is_empty() || host.eq_ignore_ascii_case(b"localhost") {
                local.to_vec()
            } else if cfg!(windows) {
                [b"\\\\".as_slice(), host, local].concat()
            } else {
                return None;
            }
        }
        None => path.to_vec(),
    };
    // "/C:/dir" is the path "C:/dir".
    let path = match path.as_slice() {
        [b'/', drive, b':', ..] if drive.is_ascii_alphabetic() => path[1..].to_vec(),
        _ => path,
    };
    bytes_to_path(path)
}

#[cfg(unix)]
fn bytes_to_path(bytes: Vec<u8>) -> Option<std::path::PathBuf> {
    use std::os::unix::ffi::OsStringExt;
    Some(std::path::PathBuf::from(std::ffi::OsString::from_vec(bytes)))
}

#[cfg(not(unix))]
fn bytes_to_path(bytes: Vec<u8>) -> Option<std::path::PathBuf> {
    String::from_utf8(bytes).ok().map(std::path::PathBuf::from)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    panics::install_hook();
    let created = panics::contain(|| {
        // Without callbacks or a logger there is nobody to tell why.
        let functions = functions.as_ref()?;
        functions.logger?;
        let name = if instance_name.is_null() { c"" } else { CStr::from_ptr(instance_name) };
        let sink = Fmi2Sink { callback: functions.logger, environment: functions.componentEnvironment };
        let logger = Logger::new(Some(Arc::new(sink)), name, logging_on != 0);
        let refuse = |why: String| {
            logger.error(&format!("fmi2Instantiate: {why}"));
            None
        };
        if name.is_empty() {
            return refuse("the instance name is NULL or empty".into());
        }
        if fmu_type != fmi2Type_fmi2CoSimulation {
            return refuse(format!(
                "fmuType {fmu_type} is not fmi2CoSimulation: these FMUs provide co-simulation only"
            ));
        }
        if fmu_guid.is_null() {
            return refuse("the GUID is NULL".into());
        }
        let guid = CStr::from_ptr(fmu_guid).to_string_lossy();
        let resources = (!fmu_resource_location.is_null())
            .then(|| CStr::from_ptr(fmu_resource_location).to_bytes())
            .and_then(resource_path);
        let host = Host { logger: logger.clone(), dialect: &FMI2, edition: Edition::Fmi2 };
        match registry::instantiate(&guid, resources.as_deref(), host) {
            Ok(component) => Some(Box::into_raw(Box::new(component)) as fmi2Component),
            Err(why) => refuse(why),
        }
    });
    created.ok().flatten().unwrap_or(ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let status = call(c, Function::FreeInstance, String::new, |_| Ok(Status::Ok));
    if status == fmi2Status_fmi2OK {
        // The host's logger and environment may be gone now: dropping logs nothing.
        let _ = panics::contain(|| drop(Box::from_raw(c as *mut Component)));
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    call(
        c,
        Function::SetDebugLogging,
        || format!("(loggingOn={logging_on}, nCategories={n})"),
        |s| {
            let names = list(categories, n, CATEGORIES.len(), "the log categories", "categories[]")?;
            // Not reserved from n: a host's absurd count must not become an allocation.
            let mut texts = Vec::new();
            for &p in names {
                if p.is_null() {
                    return Err(Failure::error("a category name is NULL"));
                }
                texts.push(CStr::from_ptr(p).to_string_lossy().into_owned());
            }
            s.logger_mut()
                .set_debug_logging(logging_on != 0, texts.iter().map(String::as_str))
                .map_err(Failure::error)?;
            Ok(Status::Ok)
        },
    )
}

// ---------------------------------------------------------------------------------------------
// Life cycle

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    call(
        c,
        Function::SetupExperiment,
        || format!("(startTime={start_time}, stopTimeDefined={stop_time_defined}, stopTime={stop_time})"),
        |s| s.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time)),
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    call(c, Function::EnterInitializationMode, String::new, |s| s.enter_initialization_mode())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    call(c, Function::ExitInitializationMode, String::new, |s| s.exit_initialization_mode())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    call(c, Function::Terminate, String::new, |s| s.terminate())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    call(c, Function::Reset, String::new, |s| s.reset())
}

// ---------------------------------------------------------------------------------------------
// Getting and setting values

/// The host's value references, refused unread where they are more than any list of this model's
/// variables needs (n counts the values too).
unsafe fn references<'a>(s: &dyn Slave, vr: *const u32, n: usize) -> Result<&'a [u32], Failure> {
    list(vr, n, s.references().len(), "this model's variables", "vr[]")
}

/// fmi2Get{Real, Integer, Boolean} and fmi2Set{…}: FMI 2.0's calls are the neutral layer's with
/// one value per value reference (`nvr` of each); `$wrap` makes the neutral layer's argument of
/// the host's array.
macro_rules! accessors {
    ($($get:ident, $set:ident: $t:ty, $get_fn:ident, $set_fn:ident, $slave_get:ident, $slave_set:ident,
       $wrap_mut:path, $wrap:path;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $get(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut $t) -> fmi2Status {
            call(c, Function::$get_fn, || format!("(nvr={n})"), |s| {
                let vr = references(s, vr, n)?;
                s.$slave_get(vr, $wrap_mut(CArrayMut::new(value, n, "value[]")))
            })
        }

        #[no_mangle]
        pub unsafe extern "C" fn $set(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const $t) -> fmi2Status {
            call(c, Function::$set_fn, || format!("(nvr={n})"), |s| {
                let vr = references(s, vr, n)?;
                s.$slave_set(vr, $wrap(CArray::new(value, n, "value[]")))
            })
        }
    )*};
}

/// The array itself, for the kinds whose host type is the neutral layer's.
fn same<T>(array: T) -> T {
    array
}

accessors! {
    fmi2GetReal, fmi2SetReal: fmi2Real, GetReal, SetReal, get_real, set_real, same, same;
    fmi2GetInteger, fmi2SetInteger: fmi2Integer, GetInteger, SetInteger, get_integer, set_integer, same, same;
    // fmi2Boolean is a C int: any non-zero one is fmi2True.
    fmi2GetBoolean, fmi2SetBoolean: fmi2Boolean, GetBoolean, SetBoolean, get_boolean, set_boolean, BooleansMut::Int, Booleans::Int;
}

/// The models have no String variables: no reference is one.
fn no_strings(vr: &[u32]) -> Outcome {
    match vr.first() {
        None => Ok(Status::Ok),
        Some(r) => Err(Failure::error(format!("unknown value reference {r}: these models have no String variables"))),
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    call(
        c,
        Function::GetString,
        || format!("(nvr={n})"),
        |s| {
            let vr = references(s, vr, n)?;
            slice_mut(value, n, "value[]")?;
            no_strings(vr)
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    call(
        c,
        Function::SetString,
        || format!("(nvr={n})"),
        |s| {
            let vr = references(s, vr, n)?;
            slice(value, n, "value[]")?;
            no_strings(vr)
        },
    )
}

// ---------------------------------------------------------------------------------------------
// FMU state

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    call(c, Function::GetFMUstate, String::new, |s| shell::save_state(s, state, &STATE_NAMES))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    call(c, Function::SetFMUstate, String::new, |s| shell::restore_state(s, state, &STATE_NAMES))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    call(c, Function::FreeFMUstate, String::new, |s| shell::free_state(s, state, &STATE_NAMES))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    call(c, Function::SerializedFMUstateSize, String::new, |s| {
        let size = size.as_mut().ok_or_else(|| Failure::error("size is NULL"))?;
        *size = shell::serialized(s, state, &STATE_NAMES)?.len();
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    call(
        c,
        Function::SerializeFMUstate,
        || format!("(size={size})"),
        |s| shell::serialize_into(s, state, bytes as *mut u8, size, &STATE_NAMES, "fmi2SerializedFMUstateSize"),
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    call(
        c,
        Function::DeSerializeFMUstate,
        || format!("(size={size})"),
        |s| shell::deserialize_into(s, bytes as *const u8, size, state, &STATE_NAMES),
    )
}

// ---------------------------------------------------------------------------------------------
// Functions these FMUs do not provide (their capability flags say so)

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _unknown: *const fmi2ValueReference,
    _n_unknown: usize,
    _known: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    call(c, Function::GetDirectionalDerivative, String::new, |_| {
        not_supported("directional derivatives are not provided (providesDirectionalDerivative=\"false\")")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _n: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    call(c, Function::SetRealInputDerivatives, String::new, |_| {
        not_supported(
            "inputs are held constant over a step and cannot be interpolated (canInterpolateInputs=\"false\")",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _n: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    call(c, Function::GetRealOutputDerivatives, String::new, |_| {
        not_supported("output derivatives are not provided (maxOutputDerivativeOrder=\"0\")")
    })
}

// ---------------------------------------------------------------------------------------------
// Stepping and its status

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_state_prior: fmi2Boolean,
) -> fmi2Status {
    call(
        c,
        Function::DoStep,
        || format!("(currentCommunicationPoint={t}, communicationStepSize={h})"),
        |s| s.do_step(t, h),
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // fmi2DoStep never returns fmi2Pending, so no step is ever in progress to cancel; the state
    // table refuses every call.
    call(c, Function::CancelStep, String::new, |_| {
        not_supported("steps complete synchronously; there is nothing to cancel")
    })
}

fn status_kind_name(kind: fmi2StatusKind) -> String {
    match kind {
        k if k == fmi2StatusKind_fmi2DoStepStatus => "fmi2DoStepStatus".into(),
        k if k == fmi2StatusKind_fmi2PendingStatus => "fmi2PendingStatus".into(),
        k if k == fmi2StatusKind_fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime".into(),
        k if k == fmi2StatusKind_fmi2Terminated => "fmi2Terminated".into(),
        k => format!("unknown status kind {k}"),
    }
}

/// The status kinds that do not apply to a getter answer fmi2Discard, as the standard says.
fn status_does_not_apply(kind: fmi2StatusKind, getter: &str) -> Outcome {
    Err(Failure::discard(format!("{} cannot be queried with {getter}", status_kind_name(kind))))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, kind: fmi2StatusKind, _value: *mut fmi2Status) -> fmi2Status {
    call(
        c,
        Function::GetStatus,
        || format!("({})", status_kind_name(kind)),
        |_| {
            // fmi2DoStepStatus and fmi2PendingStatus only exist for asynchronous steps.
            status_does_not_apply(kind, "fmi2GetStatus: steps complete synchronously, so")
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    call(
        c,
        Function::GetRealStatus,
        || format!("({})", status_kind_name(kind)),
        |s| {
            if kind != fmi2StatusKind_fmi2LastSuccessfulTime {
                return status_does_not_apply(kind, "fmi2GetRealStatus");
            }
            *value.as_mut().ok_or_else(|| Failure::error("value is NULL"))? = s.time();
            Ok(Status::Ok)
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    call(
        c,
        Function::GetIntegerStatus,
        || format!("({})", status_kind_name(kind)),
        |_| status_does_not_apply(kind, "fmi2GetIntegerStatus"),
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    call(
        c,
        Function::GetBooleanStatus,
        || format!("({})", status_kind_name(kind)),
        |_| {
            if kind != fmi2StatusKind_fmi2Terminated {
                return status_does_not_apply(kind, "fmi2GetBooleanStatus");
            }
            // The models never ask the master to end the simulation.
            *value.as_mut().ok_or_else(|| Failure::error("value is NULL"))? = 0;
            Ok(Status::Ok)
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    call(
        c,
        Function::GetStringStatus,
        || format!("({})", status_kind_name(kind)),
        |_| status_does_not_apply(kind, "fmi2GetStringStatus"),
    )
}

// The signatures above are those of the standard's headers, checked by the compiler.
const _: () = {
    let _: fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
    let _: fmi2GetVersionTYPE = Some(fmi2GetVersion);
    let _: fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
    let _: fmi2InstantiateTYPE = Some(fmi2Instantiate);
    let _: fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
    let _: fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
    let _: fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
    let _: fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
    let _: fmi2TerminateTYPE = Some(fmi2Terminate);
    let _: fmi2ResetTYPE = Some(fmi2Reset);
    let _: fmi2GetRealTYPE = Some(fmi2GetReal);
    let _: fmi2GetIntegerTYPE = Some(fmi2GetInteger);
    let _: fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
    let _: fmi2GetStringTYPE = Some(fmi2GetString);
    let _: fmi2SetRealTYPE = Some(fmi2SetReal);
    let _: fmi2SetIntegerTYPE = Some(fmi2SetInteger);
    let _: fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
    let _: fmi2SetStringTYPE = Some(fmi2SetString);
    let _: fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
    let _: fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
    let _: fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
    let _: fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
    let _: fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
    let _: fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
    let _: fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
    let _: fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
    let _: fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
    let _: fmi2DoStepTYPE = Some(fmi2DoStep);
    let _: fmi2CancelStepTYPE = Some(fmi2CancelStep);
    let _: fmi2GetStatusTYPE = Some(fmi2GetStatus);
    let _: fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
    let _: fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
    let _: fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
    let _: fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
};

/// Seams for the Rust tests. Nothing here is exported from the shared library (no
/// `#[no_mangle]`), so hosts never see it.
#[doc(hidden)]
pub mod testing {
    use super::*;

    /// The folder of a resource-location URI, as fmi2Instantiate reads it.
    pub fn resource_path(uri: &str) -> Option<std::path::PathBuf> {
        super::resource_path(uri.as_bytes())
    }

    /// The state-machine state of an instance.
    ///
    /// # Safety
    /// `c` is a live pointer from `fmi2Instantiate`.
    pub unsafe fn state(c: fmi2Component) -> State {
        (*(c as *mut Component)).state()
    }

    /// Runs `body` inside the wrapper every exported function uses, as `function` would.
    ///
    /// # Safety
    /// `c` is NULL or a live pointer from `fmi2Instantiate`.
    pub unsafe fn guarded(c: fmi2Component, function: Function, body: impl FnOnce() -> Status) -> fmi2Status {
        call(c, function, String::new, |_| Ok(body()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmu::instance::Instance;
    use crate::fmu::model::FixedModel;
    use crate::models::controller::ArmController;

    #[test]
    fn refusals_name_a_scalar_by_its_fmi2_value_reference() {
        let d = ArmController::description();
        let host = Host { logger: Logger::new(None, c"rendering", false), dialect: &FMI2, edition: Edition::Fmi2 };
        let mut f = Instance::<ArmController>::new(host, d, ()).unwrap();
        let q2 = d.scalar_named("q[2]").unwrap().value_reference;
        let refusal = f.set_real(&[q2], CArray::from(&[f64::NAN][..])).unwrap_err().message;
        assert_eq!(refusal, format!("q[2] (value reference {q2}) = NaN is not a finite number"));
    }
}
