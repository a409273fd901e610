//! Random FMI 3.0 call sequences with random arguments: nothing crashes, and every status and
//! every state change agrees with the FMI 3.0 calling-sequence table (src/fmi3/state.rs).

mod common;
mod common3;
use common3::*;
use fmi_sys::fmi3::*;
use ftc_fmu::fmi3::state::{self as table};
use ftc_fmu::fmi3::*;
use ftc_fmu::fmu::description::Kind;
use proptest::prelude::*;
use std::ptr;

#[derive(Debug, Clone)]
enum Op {
    EnterInit(f64),
    ExitInit,
    Terminate,
    Reset,
    /// A value reference and how many values more (or fewer) than it holds.
    GetFloat64(u32, i8),
    SetFloat64(u32, f64, i8),
    SetInt32(u32, i32),
    SetBoolean(u32, bool),
    GetFloat32(u32),
    DoStep(f64, f64),
    SaveState,
    RestoreState,
    Serialize,
    EnterEventMode,
    UpdateDiscreteStates,
    EnterConfigurationMode,
    /// Deserializes the saved state with one field rewritten and its checksum recomputed; when
    /// accepted, it becomes the saved state.
    Craft(Patch),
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
    // 0 is time; element references of arrays (2, 4, …) are unknown in FMI 3.0.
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
        vr.prop_map(Op::GetFloat32),
        (
            prop_oneof![Just(0.0), Just(1e-9), -1e-3..1e-3f64],
            prop_oneof![Just(1e-3), Just(0.02), Just(0.0), -1e-3..5e-3f64]
        )
            .prop_map(|(dt, h)| Op::DoStep(dt, h)),
        Just(Op::SaveState),
        Just(Op::RestoreState),
        Just(Op::Serialize),
        Just(Op::EnterEventMode),
        Just(Op::UpdateDiscreteStates),
        Just(Op::EnterConfigurationMode),
        patch().prop_map(Op::Craft),
    ]
}

fn function_of(op: &Op) -> Function {
    match op {
        Op::EnterInit(_) => Function::EnterInitializationMode,
        Op::ExitInit => Function::ExitInitializationMode,
        Op::Terminate => Function::Terminate,
        Op::Reset => Function::Reset,
        Op::GetFloat64(..) => Function::GetFloat64,
        Op::SetFloat64(..) => Function::SetFloat64,
        Op::SetInt32(..) => Function::SetInt32,
        Op::SetBoolean(..) => Function::SetBoolean,
        Op::GetFloat32(_) => Function::GetFloat32,
        Op::DoStep(..) => Function::DoStep,
        Op::SaveState => Function::GetFMUState,
        Op::RestoreState => Function::SetFMUState,
        Op::Serialize => Function::SerializedFMUStateSize,
        Op::EnterEventMode => Function::EnterEventMode,
        Op::UpdateDiscreteStates => Function::UpdateDiscreteStates,
        Op::EnterConfigurationMode => Function::EnterConfigurationMode,
        Op::Craft(_) => Function::DeserializeFMUState,
    }
}

/// The state an allowed call that returned OK (or a step's warning) leads to.
fn after_ok(op: &Op, before: State, saved: Option<State>) -> State {
    match op {
        Op::EnterInit(_) => State::InitializationMode,
        Op::ExitInit => State::StepComplete,
        Op::Terminate => State::Terminated,
        Op::Reset => State::Instantiated,
        Op::DoStep(..) => State::StepComplete,
        Op::RestoreState => table::from_saved(saved.expect("restored a saved state")),
        _ => before,
    }
}

/// How many values a value reference holds in FMI 3.0 (1 for unknown ones and time).
fn size(which: Which, vr: u32) -> usize {
    which.layout().get(vr).map_or(1, |v| v.size())
}

/// The saved state's bytes with `patch` applied and the checksum recomputed, and the instance
/// state they claim; serialized through `helper`, another instance of the same model.
fn crafted(helper: &Fmu, saved: fmi3FMUState, saved_state: State, patch: &Patch) -> (Vec<u8>, Option<State>) {
    let bytes = common::Crafted::open(serialize(helper, saved));
    let count = |kind: Kind| helper.which.description().scalars.iter().filter(|v| v.kind == kind).count();
    let integers = count(Kind::Integer);
    match *patch {
        Patch::State(code) => (bytes.state_code(code).seal(), State::ALL.into_iter().find(|s| *s as u16 == code)),
        Patch::Real(k, x) => (bytes.real(k % count(Kind::Real), x).seal(), Some(saved_state)),
        Patch::Integer(k, x) => (bytes.integer(k % integers, x).seal(), Some(saved_state)),
        Patch::StopTime(t) => (bytes.stop_time(Some(t)).seal(), Some(saved_state)),
    }
}

fn check_sequence(which: Which, ops: Vec<Op>) -> Result<(), TestCaseError> {
    let f = Fmu::new(which, &format!("proptest3-{which:?}"));
    let helper = Fmu::new(which, &format!("proptest3-helper-{which:?}"));
    let mut saved: Option<(fmi3FMUState, State)> = None;
    let mut time = 0.0f64;
    for op in &ops {
        let before = f.state();
        let status = unsafe {
            match *op {
                Op::EnterInit(t) => f.enter(t, None),
                Op::ExitInit => fmi3ExitInitializationMode(f.c),
                Op::Terminate => fmi3Terminate(f.c),
                Op::Reset => fmi3Reset(f.c),
                Op::GetFloat64(vr, off) => {
                    let n = (size(which, vr) as isize + off as isize).max(0) as usize;
                    let mut v = vec![0.0; n];
                    let s = fmi3GetFloat64(f.c, &vr, 1, v.as_mut_ptr(), n);
                    prop_assert!(s != OK || v.iter().all(|x| x.is_finite()), "read back {v:?}");
                    prop_assert!(s != OK || off == 0, "accepted {n} values for value reference {vr}");
                    s
                }
                Op::SetFloat64(vr, x, off) => {
                    let n = (size(which, vr) as isize + off as isize).max(0) as usize;
                    let v = vec![x; n];
                    let s = fmi3SetFloat64(f.c, &vr, 1, v.as_ptr(), n);
                    prop_assert!(s != OK || off == 0, "accepted {n} values for value reference {vr}");
                    s
                }
                Op::SetInt32(vr, x) => {
                    let v = vec![x; size(which, vr)];
                    fmi3SetInt32(f.c, &vr, 1, v.as_ptr(), v.len())
                }
                Op::SetBoolean(vr, x) => {
                    let v = vec![x; size(which, vr)];
                    fmi3SetBoolean(f.c, &vr, 1, v.as_ptr(), v.len())
                }
                Op::GetFloat32(vr) => {
                    let mut v = [0f32; 2];
                    fmi3GetFloat32(f.c, &vr, 1, v.as_mut_ptr(), 1)
                }
                Op::DoStep(dt, h) => {
                    let (status, event, terminate, early, last) = f.step_outputs(time + dt, h);
                    // Written whenever the step ran (an illegal call does not get that far).
                    prop_assert!(!Function::DoStep.allowed_in(before) || (!event && !terminate && !early));
                    if status == OK {
                        prop_assert_eq!(last, time + dt + h);
                    }
                    status
                }
                Op::SaveState => {
                    let mut s = saved.map_or(ptr::null_mut(), |(s, _)| s);
                    let status = fmi3GetFMUState(f.c, &mut s);
                    if status == OK {
                        saved = Some((s, before));
                    }
                    status
                }
                Op::RestoreState => fmi3SetFMUState(f.c, saved.map_or(ptr::null_mut(), |(s, _)| s)),
                Op::Serialize => {
                    let mut size = 0;
                    fmi3SerializedFMUStateSize(f.c, saved.map_or(ptr::null_mut(), |(s, _)| s), &mut size)
                }
                Op::EnterEventMode => fmi3EnterEventMode(f.c),
                Op::UpdateDiscreteStates => {
                    let (mut a, mut b, mut c, mut d, mut e, mut t) = (false, false, false, false, false, 0.0);
                    fmi3UpdateDiscreteStates(f.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t)
                }
                Op::EnterConfigurationMode => fmi3EnterConfigurationMode(f.c),
                Op::Craft(ref patch) => match saved {
                    None => deserialize(&f, &[]).0,
                    Some((old, saved_state)) => {
                        let (bytes, claimed) = crafted(&helper, old, saved_state, patch);
                        let (status, new) = deserialize(&f, &bytes);
                        if status == OK {
                            let claimed = claimed.expect("an accepted state claims a known instance state");
                            prop_assert!(claimed.can_be_saved(), "accepted a state claiming {claimed:?}");
                            free_state(&helper, old);
                            saved = Some((new, claimed));
                        }
                        status
                    }
                },
            }
        };
        let after = f.state();
        let function = function_of(op);
        if !function.allowed_in(before) {
            prop_assert_eq!(status, ERROR, "{:?} in {:?}", op, before);
            let expected = if before == State::Fatal { State::Fatal } else { State::Terminated };
            prop_assert_eq!(after, expected);
            let message = last_message(&f.name);
            let prefix = format!("{}: illegal call in state {}", function.name(), table::name(before));
            prop_assert!(message.starts_with(&prefix), "{} does not start with {}", message, prefix);
        } else {
            // A valid step returns OK (advice goes to the logger), or is discarded (too many ticks
            // or substeps for one call); Warning is never returned.
            let stepping = function == Function::DoStep;
            prop_assert!(
                status == OK || status == ERROR || (stepping && status == DISCARD),
                "{:?} returned {}",
                op,
                status
            );
            let expected = match status {
                s if s == OK => after_ok(op, before, saved.map(|(_, s)| s)),
                s if s == DISCARD => before,
                _ => State::Terminated,
            };
            prop_assert_eq!(after, expected, "{:?} from {:?} returned {}", op, before, status);
        }
        if status == OK {
            match op {
                Op::EnterInit(t) => time = *t,
                Op::Reset => time = 0.0,
                Op::DoStep(dt, h) => time = time + dt + h,
                _ => {}
            }
        }
        if let (Op::RestoreState, true) = (op, status == OK) {
            // The restored time is the one to continue from.
            time = f.get_f64(&["time"])[0];
        }
    }
    if let Some((mut s, _)) = saved {
        unsafe { fmi3FreeFMUState(f.c, &mut s) };
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: if cfg!(feature = "slow-tests") { 400 } else { 60 }, ..ProptestConfig::default() })]

    #[test]
    fn random_controller_sequences_follow_the_fmi3_table(ops in prop::collection::vec(op(), 1..40)) {
        check_sequence(Which::Controller, ops)?;
    }

    #[test]
    fn random_plant_sequences_follow_the_fmi3_table(ops in prop::collection::vec(op(), 1..40)) {
        check_sequence(Which::Plant, ops)?;
    }

    #[test]
    fn random_closed_loop_sequences_follow_the_fmi3_table(ops in prop::collection::vec(op(), 1..40)) {
        check_sequence(Which::ClosedLoop, ops)?;
    }
}
