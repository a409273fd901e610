//! Random call sequences with random arguments on every (version, model) pair: nothing crashes,
//! and every status and every state change agrees with the version's calling-sequence table.
//! The operations are those both versions have, plus each version's own (FMI 2.0's experiment
//! setup, status queries and step cancelling; FMI 3.0's Event Mode, Configuration Mode and the
//! types these FMUs lack), skipped where the version has no such function.

use crate::host::state_bytes::{counts, Crafted};
use crate::host::{pairs, Call, FmuState, Host, Pair, Raw, State, Status, DISCARD, ERROR, OK};
use fmi_sys::fmi3::fmi3Status;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

#[derive(Debug, Clone)]
enum Op {
    EnterInit(f64),
    ExitInit,
    Terminate,
    Reset,
    /// A value reference and how many values more (or fewer) than it holds (FMI 3.0).
    GetFloat64(u32, i8),
    SetFloat64(u32, f64, i8),
    SetInt32(u32, i32),
    SetBoolean(u32, bool),
    DoStep(f64, f64),
    SaveState,
    RestoreState,
    Serialize,
    /// Deserializes the saved state with one field rewritten and its checksum recomputed; when
    /// accepted, it becomes the saved state.
    Craft(Patch),
    /// FMI 2.0: fmi2SetupExperiment from this time.
    Setup(f64),
    /// FMI 2.0: fmi2GetRealStatus(fmi2LastSuccessfulTime); fmi2CancelStep.
    Status,
    CancelStep,
    /// FMI 3.0: functions of modes these FMUs do not have, and of a type they lack.
    EnterEventMode,
    UpdateDiscreteStates,
    EnterConfigurationMode,
    GetFloat32(u32),
}

#[derive(Debug, Clone)]
enum Patch {
    State(u16),
    Real(usize, f64),
    Integer(usize, i32),
    StopTime(f64),
}

fn patch() -> impl Strategy<Value = Patch> {
    prop_oneof![
        (0u32..11).prop_map(|bit| Patch::State(if bit == 10 { 0 } else { 1 << bit })),
        (0usize..40, prop_oneof![value(), Just(-1e3), Just(1e308), Just(1e-103), Just(5e-324)])
            .prop_map(|(k, v)| Patch::Real(k, v)),
        (0usize..6, -2..9i32).prop_map(|(k, v)| Patch::Integer(k, v)),
        prop_oneof![Just(f64::NAN), Just(-1.0), Just(1e300), 0.0..2.0f64].prop_map(Patch::StopTime),
    ]
}

fn value() -> impl Strategy<Value = f64> {
    prop_oneof![-2.0..2.0f64, Just(f64::NAN), Just(f64::INFINITY), Just(0.0), Just(1e6), Just(-1.0)]
}

fn op() -> impl Strategy<Value = Op> {
    // 0 is no variable in FMI 2.0 and FMI 3.0's time in FMI 3.0; 999 none.
    let vr = prop_oneof![0u32..40, Just(999u32)];
    let off = prop_oneof![4 => Just(0i8), 1 => -2..3i8];
    prop_oneof![
        (0.0..1.0f64).prop_map(Op::EnterInit),
        Just(Op::ExitInit),
        Just(Op::Terminate),
        Just(Op::Reset),
        (vr.clone(), off.clone()).prop_map(|(r, d)| Op::GetFloat64(r, d)),
        (vr.clone(), value(), off).prop_map(|(r, v, d)| Op::SetFloat64(r, v, d)),
        (vr.clone(), -1..5i32).prop_map(|(r, v)| Op::SetInt32(r, v)),
        (vr.clone(), any::<bool>()).prop_map(|(r, v)| Op::SetBoolean(r, v)),
        (
            prop_oneof![Just(0.0), Just(1e-9), -1e-3..1e-3f64],
            prop_oneof![Just(1e-3), Just(0.02), Just(0.0), -1e-3..5e-3f64]
        )
            .prop_map(|(dt, h)| Op::DoStep(dt, h)),
        Just(Op::SaveState),
        Just(Op::RestoreState),
        Just(Op::Serialize),
        patch().prop_map(Op::Craft),
        (0.0..1.0f64).prop_map(Op::Setup),
        Just(Op::Status),
        Just(Op::CancelStep),
        Just(Op::EnterEventMode),
        Just(Op::UpdateDiscreteStates),
        Just(Op::EnterConfigurationMode),
        vr.prop_map(Op::GetFloat32),
    ]
}

fn call_of(op: &Op) -> Call {
    use ftc_fmu::fmi2::Function as F2;
    use ftc_fmu::fmi3::Function as F3;
    match op {
        Op::EnterInit(_) => Call::EnterInitializationMode,
        Op::ExitInit => Call::ExitInitializationMode,
        Op::Terminate => Call::Terminate,
        Op::Reset => Call::Reset,
        Op::GetFloat64(..) => Call::GetFloat64,
        Op::SetFloat64(..) => Call::SetFloat64,
        Op::SetInt32(..) => Call::SetInt32,
        Op::SetBoolean(..) => Call::SetBoolean,
        Op::DoStep(..) => Call::DoStep,
        Op::SaveState => Call::GetFMUState,
        Op::RestoreState => Call::SetFMUState,
        Op::Serialize => Call::SerializedFMUStateSize,
        Op::Craft(_) => Call::DeserializeFMUState,
        Op::Setup(_) => Call::Fmi2(F2::SetupExperiment),
        Op::Status => Call::Fmi2(F2::GetRealStatus),
        Op::CancelStep => Call::Fmi2(F2::CancelStep),
        Op::EnterEventMode => Call::Fmi3(F3::EnterEventMode),
        Op::UpdateDiscreteStates => Call::Fmi3(F3::UpdateDiscreteStates),
        Op::EnterConfigurationMode => Call::Fmi3(F3::EnterConfigurationMode),
        Op::GetFloat32(_) => Call::Fmi3(F3::GetFloat32),
    }
}

/// The state an allowed call that returned OK leads to.
fn after_ok(f: &dyn Host, op: &Op, before: State, saved: Option<State>) -> State {
    match op {
        Op::EnterInit(_) => State::InitializationMode,
        Op::ExitInit => State::StepComplete,
        Op::Terminate => State::Terminated,
        Op::Reset => State::Instantiated,
        Op::DoStep(..) => State::StepComplete,
        Op::RestoreState => f.restored(saved.expect("restored a saved state")),
        _ => before,
    }
}

/// How many values a value reference holds (1 for unknown ones).
fn size(pair: Pair, vr: u32) -> usize {
    pair.description().by_reference(vr).map_or(1, |v| v.size())
}

/// The saved state's bytes with `patch` applied and the checksum recomputed, and the instance
/// state they claim; serialized through `helper`, another instance of the same model.
fn crafted(helper: &dyn Host, saved: FmuState, saved_state: State, patch: &Patch) -> (Vec<u8>, Option<State>) {
    let bytes = Crafted::open(helper.serialize(saved));
    let (reals, integers) = counts(helper.pair().model);
    match *patch {
        Patch::State(code) => (bytes.state_code(code).seal(), State::ALL.into_iter().find(|s| *s as u16 == code)),
        Patch::Real(k, x) => (bytes.real(k % reals, x).seal(), Some(saved_state)),
        Patch::Integer(k, x) if integers > 0 => (bytes.integer(k % integers, x).seal(), Some(saved_state)),
        Patch::Integer(..) => (bytes.seal(), Some(saved_state)),
        Patch::StopTime(t) => (bytes.stop_time(Some(t)).seal(), Some(saved_state)),
    }
}

/// Runs a version's own operation; None where the version has no such function.
fn own(f: &dyn Host, op: &Op) -> Option<Status> {
    use crate::host::{fmi2, fmi3};
    use ftc_fmu::fmi2::*;
    use ftc_fmu::fmi3::*;
    let fmi3_status = |s: fmi3Status| fmi3::status(s);
    match (f.raw(), op) {
        (Raw::Fmi2(c), Op::EnterInit(_)) => Some(fmi2::status(unsafe { fmi2EnterInitializationMode(c) })),
        (Raw::Fmi2(c), Op::Setup(t)) => Some(fmi2::status(unsafe { fmi2SetupExperiment(c, 0, 0.0, *t, 0, 0.0) })),
        (Raw::Fmi2(c), Op::Status) => {
            let mut t = 0.0;
            Some(fmi2::status(unsafe {
                fmi2GetRealStatus(c, fmi_sys::fmi2::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t)
            }))
        }
        (Raw::Fmi2(c), Op::CancelStep) => Some(fmi2::status(unsafe { fmi2CancelStep(c) })),
        (Raw::Fmi3(c), Op::EnterEventMode) => Some(fmi3_status(unsafe { fmi3EnterEventMode(c) })),
        (Raw::Fmi3(c), Op::UpdateDiscreteStates) => {
            let (mut a, mut b, mut d, mut e, mut g, mut t) = (false, false, false, false, false, 0.0);
            Some(fmi3_status(unsafe { fmi3UpdateDiscreteStates(c, &mut a, &mut b, &mut d, &mut e, &mut g, &mut t) }))
        }
        (Raw::Fmi3(c), Op::EnterConfigurationMode) => Some(fmi3_status(unsafe { fmi3EnterConfigurationMode(c) })),
        (Raw::Fmi3(c), Op::GetFloat32(vr)) => {
            let mut v = [0f32; 2];
            Some(fmi3_status(unsafe { fmi3GetFloat32(c, vr, 1, v.as_mut_ptr(), 1) }))
        }
        _ => None,
    }
}

fn check_sequence(pair: Pair, ops: &[Op]) -> Result<(), TestCaseError> {
    let f = pair.instantiate("sequence");
    let helper = pair.instantiate("sequence-helper");
    let mut saved: Option<(FmuState, State)> = None;
    let mut time = 0.0f64;
    for op in ops {
        let before = f.state();
        let status = match *op {
            // FMI 2.0 enters without a time (fmi2SetupExperiment sets it).
            Op::EnterInit(t) if pair.version.is_fmi3() => f.enter(t, None),
            Op::ExitInit => f.exit(),
            Op::Terminate => f.terminate(),
            Op::Reset => f.reset(),
            Op::GetFloat64(vr, off) => {
                let off = if pair.version.is_fmi3() { off } else { 0 };
                let n = (size(pair, vr) as isize + off as isize).max(0) as usize;
                let mut v = vec![0.0; n];
                let s = f.get_f64_ptr(&vr, 1, v.as_mut_ptr(), n);
                prop_assert!(s != OK || v.iter().all(|x| x.is_finite()), "{pair}: read back {v:?}");
                prop_assert!(s != OK || off == 0, "{pair}: accepted {n} values for value reference {vr}");
                s
            }
            Op::SetFloat64(vr, x, off) => {
                let off = if pair.version.is_fmi3() { off } else { 0 };
                let n = (size(pair, vr) as isize + off as isize).max(0) as usize;
                let v = vec![x; n];
                let s = f.set_f64_ptr(&vr, 1, v.as_ptr(), n);
                prop_assert!(s != OK || off == 0, "{pair}: accepted {n} values for value reference {vr}");
                s
            }
            Op::SetInt32(vr, x) => {
                let v = vec![x; size(pair, vr)];
                f.set_i32_ptr(&vr, 1, v.as_ptr(), v.len())
            }
            Op::SetBoolean(vr, x) => {
                let v = vec![x; size(pair, vr)];
                f.set_bool_ptr(&vr, 1, v.as_ptr(), v.len())
            }
            Op::DoStep(dt, h) => {
                let stepped = f.do_step(time + dt, h);
                // Written whenever the step ran (an illegal call does not get that far).
                if let (Some(flags), true) = (stepped.flags, f.allowed(Call::DoStep, before)) {
                    prop_assert_eq!(flags, (false, false, false));
                }
                if let (Some(last), OK) = (stepped.last_successful_time, stepped.status) {
                    prop_assert_eq!(last, time + dt + h);
                }
                stepped.status
            }
            Op::SaveState => {
                let mut s = saved.map_or(FmuState::NULL, |(s, _)| s);
                let status = f.get_state_into(&mut s);
                if status == OK {
                    saved = Some((s, before));
                }
                status
            }
            Op::RestoreState => f.set_state(saved.map_or(FmuState::NULL, |(s, _)| s)),
            Op::Serialize => {
                let mut size = 0;
                f.serialized_size(saved.map_or(FmuState::NULL, |(s, _)| s), &mut size)
            }
            Op::Craft(ref patch) => match saved {
                None => f.deserialize(&[]).0,
                Some((old, saved_state)) => {
                    let (bytes, claimed) = crafted(&*helper, old, saved_state, patch);
                    let (status, new) = f.deserialize(&bytes);
                    if status == OK {
                        let claimed = claimed.expect("an accepted state claims a known instance state");
                        // A state restores where this version could have saved it.
                        prop_assert!(
                            f.allowed(Call::GetFMUState, f.restored(claimed)),
                            "{pair}: accepted a state claiming {claimed:?}"
                        );
                        helper.free_state(old);
                        saved = Some((new, claimed));
                    }
                    status
                }
            },
            _ => match own(&*f, op) {
                Some(status) => status,
                None => continue,
            },
        };
        let after = f.state();
        let call = call_of(op);
        if !f.allowed(call, before) {
            prop_assert_eq!(status, ERROR, "{}: {:?} in {:?}", pair, op, before);
            let expected = if before == State::Fatal { State::Fatal } else { f.after_error() };
            prop_assert_eq!(after, expected, "{}: {:?} in {:?}", pair, op, before);
            let message = f.last_message();
            let prefix = format!("{}: illegal call in state {}", f.name_of(call), f.state_name(before));
            prop_assert!(message.starts_with(&prefix), "{}: {} does not start with {}", pair, message, prefix);
        } else {
            // A valid step returns OK (advice goes to the logger), or is discarded (too many ticks
            // or substeps for one call); Warning is never returned.
            let stepping = call == Call::DoStep;
            prop_assert!(
                status == OK || status == ERROR || (status == DISCARD && (stepping || !pair.version.is_fmi3())),
                "{}: {:?} returned {:?}",
                pair,
                op,
                status
            );
            let expected = match status {
                OK => after_ok(&*f, op, before, saved.map(|(_, s)| s)),
                DISCARD if stepping => f.after_discarded_step(),
                DISCARD => before,
                _ => f.after_error(),
            };
            prop_assert_eq!(after, expected, "{}: {:?} from {:?} returned {:?}", pair, op, before, status);
        }
        if status == OK {
            match op {
                Op::EnterInit(t) if pair.version.is_fmi3() => time = *t,
                Op::Setup(t) => time = *t,
                Op::Reset => time = 0.0,
                Op::DoStep(dt, h) => time = time + dt + h,
                _ => {}
            }
        }
        if let (Op::RestoreState, true) = (op, status == OK) {
            // The restored time is the one to continue from.
            if let Some(t) = f.time() {
                time = t;
            }
        }
    }
    if let Some((mut s, _)) = saved {
        let _ = f.free_state_raw(&mut s);
    }
    Ok(())
}

fn ops() -> impl Strategy<Value = Vec<Op>> {
    prop::collection::vec(op(), 1..40)
}

#[test]
fn random_call_sequences_follow_the_calling_sequence_table() {
    let cases = if cfg!(feature = "slow-tests") { 400 } else { 60 };
    for pair in pairs() {
        let mut runner = TestRunner::new(Config { cases, failure_persistence: None, ..Config::default() });
        if let Err(e) = runner.run(&ops(), |ops| check_sequence(pair, &ops)) {
            panic!("{pair}: {e}");
        }
    }
}

#[test]
fn a_sequence_proptest_once_shrank_to_follows_the_table() {
    // A step of an odd size right after initialisation.
    for pair in pairs() {
        check_sequence(pair, &[Op::EnterInit(0.0), Op::ExitInit, Op::DoStep(0.0, 0.0019525641715104698)]).unwrap();
    }
}
