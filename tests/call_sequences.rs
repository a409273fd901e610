//! Random FMI call sequences with random arguments: nothing crashes, and every status and every
//! state change agrees with the standard's calling-sequence table.

mod common;
use common::*;
use fmi_sys::fmi2::*;
use ftc_fmu::fmi2::testing;
use ftc_fmu::fmi2::*;
use ftc_fmu::fmu::description::Kind;
use proptest::prelude::*;
use std::ptr;

#[derive(Debug, Clone)]
enum Op {
    Setup(f64),
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    GetReal(u32),
    SetReal(u32, f64),
    SetInteger(u32, i32),
    DoStep(f64, f64),
    SaveState,
    RestoreState,
    Serialize,
    Status,
    CancelStep,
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
    let vr = prop_oneof![1u32..40, Just(999u32), Just(0u32)];
    prop_oneof![
        (0.0..1.0f64).prop_map(Op::Setup),
        Just(Op::EnterInit),
        Just(Op::ExitInit),
        Just(Op::Terminate),
        Just(Op::Reset),
        vr.clone().prop_map(Op::GetReal),
        (vr.clone(), value()).prop_map(|(r, v)| Op::SetReal(r, v)),
        (vr, -1..5i32).prop_map(|(r, v)| Op::SetInteger(r, v)),
        (
            prop_oneof![Just(0.0), Just(1e-9), -1e-3..1e-3f64],
            prop_oneof![Just(1e-3), Just(0.02), Just(0.0), -1e-3..5e-3f64]
        )
            .prop_map(|(dt, h)| Op::DoStep(dt, h)),
        Just(Op::SaveState),
        Just(Op::RestoreState),
        Just(Op::Serialize),
        Just(Op::Status),
        Just(Op::CancelStep),
        patch().prop_map(Op::Craft),
    ]
}

fn function_of(op: &Op) -> Function {
    match op {
        Op::Setup(_) => Function::SetupExperiment,
        Op::EnterInit => Function::EnterInitializationMode,
        Op::ExitInit => Function::ExitInitializationMode,
        Op::Terminate => Function::Terminate,
        Op::Reset => Function::Reset,
        Op::GetReal(_) => Function::GetReal,
        Op::SetReal(..) => Function::SetReal,
        Op::SetInteger(..) => Function::SetInteger,
        Op::DoStep(..) => Function::DoStep,
        Op::SaveState => Function::GetFMUstate,
        Op::RestoreState => Function::SetFMUstate,
        Op::Serialize => Function::SerializedFMUstateSize,
        Op::Status => Function::GetRealStatus,
        Op::CancelStep => Function::CancelStep,
        Op::Craft(_) => Function::DeSerializeFMUstate,
    }
}

/// The state an allowed call that returned OK leads to.
fn after_ok(op: &Op, before: State, saved: Option<State>) -> State {
    match op {
        Op::EnterInit => State::InitializationMode,
        Op::ExitInit => State::StepComplete,
        Op::Terminate => State::Terminated,
        Op::Reset => State::Instantiated,
        Op::DoStep(..) => State::StepComplete,
        Op::RestoreState => saved.expect("restored a saved state"),
        _ => before,
    }
}

/// The saved state's bytes with `patch` applied and the checksum recomputed, and the instance
/// state they claim; serialized through `helper`, another instance of the same model.
fn crafted(helper: &Fmu, saved: fmi2FMUstate, saved_state: State, patch: &Patch) -> (Vec<u8>, Option<State>) {
    let bytes = Crafted::open(serialize(helper, saved));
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
    let f = Fmu::new(which, &format!("proptest-{which:?}"));
    let helper = Fmu::new(which, &format!("proptest-helper-{which:?}"));
    let mut saved: Option<(fmi2FMUstate, State)> = None;
    let mut time = 0.0f64;
    for op in &ops {
        let before = unsafe { testing::state(f.c) };
        let status = unsafe {
            match *op {
                Op::Setup(t) => f.setup(t, None),
                Op::EnterInit => fmi2EnterInitializationMode(f.c),
                Op::ExitInit => fmi2ExitInitializationMode(f.c),
                Op::Terminate => fmi2Terminate(f.c),
                Op::Reset => fmi2Reset(f.c),
                Op::GetReal(vr) => {
                    let mut v = 0.0;
                    let s = fmi2GetReal(f.c, &vr, 1, &mut v);
                    prop_assert!(s != OK || v.is_finite(), "an output read back as {v}");
                    s
                }
                Op::SetReal(vr, v) => fmi2SetReal(f.c, &vr, 1, &v),
                Op::SetInteger(vr, v) => fmi2SetInteger(f.c, &vr, 1, &v),
                Op::DoStep(dt, h) => fmi2DoStep(f.c, time + dt, h, 0),
                Op::SaveState => {
                    let mut s = saved.map_or(ptr::null_mut(), |(s, _)| s);
                    let status = fmi2GetFMUstate(f.c, &mut s);
                    if status == OK {
                        saved = Some((s, before));
                    }
                    status
                }
                Op::RestoreState => match saved {
                    Some((s, _)) => fmi2SetFMUstate(f.c, s),
                    None => fmi2SetFMUstate(f.c, ptr::null_mut()),
                },
                Op::Serialize => {
                    let mut size = 0;
                    fmi2SerializedFMUstateSize(f.c, saved.map_or(ptr::null_mut(), |(s, _)| s), &mut size)
                }
                Op::Status => {
                    let mut t = 0.0;
                    fmi2GetRealStatus(f.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t)
                }
                Op::CancelStep => fmi2CancelStep(f.c),
                Op::Craft(ref patch) => match saved {
                    None => deserialize(&f, &[]).0,
                    Some((old, saved_state)) => {
                        let (bytes, claimed) = crafted(&helper, old, saved_state, patch);
                        let (status, new) = deserialize(&f, &bytes);
                        if status == OK {
                            let claimed = claimed.expect("an accepted state claims a known instance state");
                            prop_assert!(
                                Function::GetFMUstate.allowed_in(claimed),
                                "accepted a state claiming {claimed:?}"
                            );
                            free_state(&helper, old);
                            saved = Some((new, claimed));
                        }
                        status
                    }
                },
            }
        };
        let after = unsafe { testing::state(f.c) };
        let function = function_of(op);
        if !function.allowed_in(before) {
            prop_assert_eq!(status, ERROR, "{:?} in {:?}", op, before);
            let expected = if before == State::Fatal { State::Fatal } else { State::Error };
            prop_assert_eq!(after, expected);
            prop_assert_eq!(
                last_message(&f.name),
                format!("{}: illegal call in state {}", function.name(), before.name())
            );
        } else {
            // A valid step returns OK (advice goes to the logger); Warning is never returned.
            prop_assert!(status == OK || status == DISCARD || status == ERROR, "{:?} returned {}", op, status);
            let expected = match status {
                s if s == OK => after_ok(op, before, saved.map(|(_, s)| s)),
                s if s == DISCARD && function == Function::DoStep => State::StepFailed,
                s if s == DISCARD => before,
                _ => State::Error,
            };
            prop_assert_eq!(after, expected, "{:?} from {:?} returned {}", op, before, status);
        }
        if status == OK {
            match op {
                Op::Setup(t) => time = *t,
                Op::Reset => time = 0.0,
                Op::DoStep(dt, h) => time = time + dt + h,
                _ => {}
            }
        }
        if let (Op::RestoreState, true) = (op, status == OK) {
            let mut t = 0.0;
            // The restored time is the one to continue from.
            if fmi2_time(&f, &mut t) {
                time = t;
            }
        }
    }
    if let Some((mut s, _)) = saved {
        unsafe { fmi2FreeFMUstate(f.c, &mut s) };
    }
    Ok(())
}

/// The instance's time where the status query is allowed.
fn fmi2_time(f: &Fmu, t: &mut f64) -> bool {
    let state = unsafe { testing::state(f.c) };
    if !Function::GetRealStatus.allowed_in(state) {
        return false;
    }
    unsafe { fmi2GetRealStatus(f.c, fmi2StatusKind_fmi2LastSuccessfulTime, t) == OK }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: if cfg!(feature = "slow-tests") { 400 } else { 60 }, ..ProptestConfig::default() })]

    #[test]
    fn random_controller_sequences_follow_the_table(ops in prop::collection::vec(op(), 1..40)) {
        check_sequence(Which::Controller, ops)?;
    }

    #[test]
    fn random_plant_sequences_follow_the_table(ops in prop::collection::vec(op(), 1..40)) {
        check_sequence(Which::Plant, ops)?;
    }

    #[test]
    fn random_robot_controller_sequences_follow_the_table(ops in prop::collection::vec(op(), 1..40)) {
        check_sequence(Which::RobotController, ops)?;
    }

    #[test]
    fn random_robot_plant_sequences_follow_the_table(ops in prop::collection::vec(op(), 1..40)) {
        check_sequence(Which::RobotPlant, ops)?;
    }

    #[test]
    fn random_closed_loop_sequences_follow_the_table(ops in prop::collection::vec(op(), 1..40)) {
        check_sequence(Which::ClosedLoop, ops)?;
    }
}
