//! What both FMI shells do around every call, written once: check the instance pointer, contain
//! panics, log the call, consult the version's calling-sequence table, run the body, and turn
//! its outcome into a status, a log message and the next state; and the FMU states a host holds.
//! A shell supplies only its table ([`Table`]) and what its instance handle holds ([`Hosted`]).

use super::instance::{Component, Failure, Outcome, Slave};
use super::lifecycle::State;
use super::logger::Category;
use super::panics;
use super::status::Status;
use std::any::Any;
use std::ffi::c_void;
use std::ptr;

/// An FMI version's calling-sequence table and failure rules, as its function type knows them.
pub trait Table: Copy + PartialEq + 'static {
    fn name(self) -> &'static str;
    fn allowed_in(self, state: State) -> bool;
    /// Where the standard allows a function that these FMUs allow nowhere; empty otherwise.
    fn only_elsewhere(self) -> &'static str {
        ""
    }
    /// A state as the version names it in messages.
    fn state_name(state: State) -> &'static str;
    /// The state an instance is in after this call failed with `status` in `state` (never left
    /// once Fatal).
    fn after_failure(self, status: Status, state: State) -> State;
}

/// What a shell's instance handle holds.
pub trait Hosted {
    fn slave(&mut self) -> &mut dyn Slave;
}

/// What an `fmi2Component` and an `fmi3Instance` point to.
impl Hosted for Component {
    fn slave(&mut self) -> &mut dyn Slave {
        &mut **self
    }
}

/// Runs one FMI call on an instance: the single place where the state machine, logging and
/// panic containment live.
///
/// # Safety
/// `instance` is NULL or a pointer to an `H` that the shell's instantiate returned and that is
/// not yet freed.
pub unsafe fn call<H: Hosted, F: Table>(
    instance: *mut c_void,
    function: F,
    describe: impl FnOnce() -> String,
    body: impl FnOnce(&mut H) -> Outcome,
) -> Status {
    if instance.is_null() {
        // No instance, so no logger to tell: the status is all the host gets.
        return Status::Error;
    }
    let hosted = &mut *(instance as *mut H);
    let outcome = panics::contain(|| {
        let slave = hosted.slave();
        let state = slave.state();
        if slave.logger().enabled(Category::Calls) {
            let text = format!("{} {} in state {}", function.name(), describe(), F::state_name(state));
            slave.logger().log(Status::Ok, Category::Calls, &text);
        }
        if !function.allowed_in(state) {
            let mut message = format!("illegal call in state {}", F::state_name(state));
            if !function.only_elsewhere().is_empty() {
                message += &format!(" ({})", function.only_elsewhere());
            }
            return Err(Failure::error(message));
        }
        body(hosted)
    });
    let slave = hosted.slave();
    match outcome {
        Ok(Ok(status)) => status,
        Ok(Err(failure)) => {
            let category = Category::of_status(failure.status);
            slave.logger().log(failure.status, category, &format!("{}: {}", function.name(), failure.message));
            let state = slave.state();
            if state != State::Fatal {
                slave.set_state(function.after_failure(failure.status, state));
            }
            failure.status
        }
        Err(panic) => {
            slave.set_state(State::Fatal);
            let text = format!("{}: internal error, the instance is unusable: {panic}", function.name());
            // The logger is the host's code; if it panics too, only the status is left.
            let _ = panics::contain(|| slave.logger().log(Status::Fatal, Category::StatusFatal, &text));
            Status::Fatal
        }
    }
}

// ---------------------------------------------------------------------------------------------
// FMU states: what an fmi2FMUstate / fmi3FMUState points to

/// How a version names the FMU state argument and the model's token in its messages.
pub struct StateNames {
    /// "FMUstate" (FMI 2.0), "FMUState" (FMI 3.0).
    pub argument: &'static str,
    /// "GUID", "instantiationToken".
    pub token: &'static str,
}

struct SavedState {
    /// The model it belongs to.
    guid: &'static str,
    simulation: Box<dyn Any + Send>,
}

/// Hands `saved` to the host through `*slot`: a non-NULL `*slot` is a state of ours to
/// overwrite (the standard's reuse rule), NULL gets a new one.
unsafe fn put(slot: *mut *mut c_void, saved: SavedState, names: &StateNames) -> Outcome {
    let slot = slot.as_mut().ok_or_else(|| Failure::error(format!("{} is NULL", names.argument)))?;
    match (*slot as *mut SavedState).as_mut() {
        Some(existing) if existing.guid == saved.guid => *existing = saved,
        Some(_) => {
            return Err(Failure::error(format!(
                "*{} holds a state of another model; pass NULL to get a new one",
                names.argument
            )))
        }
        None => *slot = Box::into_raw(Box::new(saved)) as *mut c_void,
    }
    Ok(Status::Ok)
}

unsafe fn saved<'a>(s: &dyn Slave, state: *mut c_void, names: &StateNames) -> Result<&'a SavedState, Failure> {
    let saved =
        (state as *const SavedState).as_ref().ok_or_else(|| Failure::error(format!("{} is NULL", names.argument)))?;
    if saved.guid != s.guid() {
        return Err(Failure::error(format!(
            "the FMU state belongs to the model with {} {}, not this one",
            names.token, saved.guid
        )));
    }
    Ok(saved)
}

/// Get FMU state: the instance's state into `*slot`.
///
/// # Safety
/// The pointers are the host's, as the standard defines them: NULL or valid, and an FMU state
/// one that this library made.
pub unsafe fn save_state(s: &dyn Slave, slot: *mut *mut c_void, names: &StateNames) -> Outcome {
    put(slot, SavedState { guid: s.guid(), simulation: s.snapshot() }, names)
}

/// Set FMU state.
///
/// # Safety
/// The pointers are the host's, as the standard defines them: NULL or valid, and an FMU state
/// one that this library made.
pub unsafe fn restore_state(s: &mut dyn Slave, state: *mut c_void, names: &StateNames) -> Outcome {
    let saved = saved(s, state, names)?;
    s.restore(&*saved.simulation)
}

/// Free FMU state: frees `*slot` (if not NULL) and sets it NULL.
///
/// # Safety
/// The pointers are the host's, as the standard defines them: NULL or valid, and an FMU state
/// one that this library made.
pub unsafe fn free_state(s: &dyn Slave, slot: *mut *mut c_void, names: &StateNames) -> Outcome {
    let slot = slot.as_mut().ok_or_else(|| Failure::error(format!("{} is NULL", names.argument)))?;
    if slot.is_null() {
        return Ok(Status::Ok);
    }
    saved(s, *slot, names)?;
    drop(Box::from_raw(*slot as *mut SavedState));
    *slot = ptr::null_mut();
    Ok(Status::Ok)
}

/// The serialized form of a saved state.
///
/// # Safety
/// The pointers are the host's, as the standard defines them: NULL or valid, and an FMU state
/// one that this library made.
pub unsafe fn serialized(s: &dyn Slave, state: *mut c_void, names: &StateNames) -> Result<Vec<u8>, Failure> {
    s.serialize(&*saved(s, state, names)?.simulation)
}

/// Serialize into the host's buffer of `size` bytes; `ask` names the size function.
///
/// # Safety
/// The pointers are the host's, as the standard defines them: NULL or valid, and an FMU state
/// one that this library made.
pub unsafe fn serialize_into(
    s: &dyn Slave,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
    names: &StateNames,
    ask: &str,
) -> Outcome {
    let encoded = serialized(s, state, names)?;
    if size < encoded.len() {
        return Err(Failure::error(format!(
            "the buffer holds {size} bytes, the state needs {} (ask {ask})",
            encoded.len()
        )));
    }
    let out = super::c_arrays::slice_mut(bytes, encoded.len(), "serializedState[]")?;
    out.copy_from_slice(&encoded);
    Ok(Status::Ok)
}

/// Deserialize `size` bytes into `*slot`.
///
/// # Safety
/// The pointers are the host's, as the standard defines them: NULL or valid, and an FMU state
/// one that this library made.
pub unsafe fn deserialize_into(
    s: &dyn Slave,
    bytes: *const u8,
    size: usize,
    slot: *mut *mut c_void,
    names: &StateNames,
) -> Outcome {
    let input = super::c_arrays::slice(bytes, size, "serializedState[]")?;
    put(slot, SavedState { guid: s.guid(), simulation: s.deserialize(input)? }, names)
}
