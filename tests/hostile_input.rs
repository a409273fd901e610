//! Hostile input: every call returns in bounded time, an OK never hands out a non-finite value,
//! and a crafted FMU state is validated as strictly as a set of the same values. One test per
//! finding of the adversarial round, then proptest over extreme floats for every parameter.

mod common;
mod extremes;
use common::*;
use extremes::{extreme, returns_within, LIVENESS};
use fmi_sys::fmi2::*;
use ftc_fmu::fmi2::testing;
use ftc_fmu::fmi2::*;
use ftc_fmu::fmu::description::{Causality, Kind};
use proptest::prelude::*;

fn init(f: &Fmu) -> (fmi2Status, fmi2Status) {
    unsafe { (fmi2EnterInitializationMode(f.c), fmi2ExitInitializationMode(f.c)) }
}

/// Every Real of the model, read at once.
fn all_reals(f: &Fmu) -> (fmi2Status, Vec<f64>) {
    let names: Vec<&str> =
        f.which.description().scalars.iter().filter(|v| v.kind == Kind::Real).map(|v| v.name.as_str()).collect();
    f.try_get_real(&names)
}

fn assert_no_garbage(f: &Fmu, context: &str) {
    let (status, values) = all_reals(f);
    assert!(status != OK || values.iter().all(|x| x.is_finite()), "{context}: OK with {values:?}");
}

// 1. Observer gains that overflow ---------------------------------------------------------

const OVERFLOWING_GAINS: [&[(&str, f64)]; 3] =
    [&[("epsilon", 1e-103)], &[("gamma3", 1e303)], &[("gamma1", 1e303), ("gamma2", 1e305)]];

#[test]
fn observer_gains_that_overflow_are_refused_in_every_state_without_hanging() {
    returns_within(LIVENESS, || {
        for (k, values) in OVERFLOWING_GAINS.iter().enumerate() {
            let names: Vec<&str> = values.iter().map(|v| v.0).collect();
            let numbers: Vec<f64> = values.iter().map(|v| v.1).collect();
            for phase in 0..3 {
                let name = format!("gains-{k}-{phase}");
                let f = Fmu::new(Which::Controller, &name);
                assert_eq!(f.setup(0.0, None), OK);
                if phase >= 1 {
                    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
                }
                if phase == 2 {
                    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
                }
                assert_eq!(f.set_real(&names, &numbers), ERROR, "{values:?} in phase {phase}");
                let m = last_message(&name);
                assert!(m.contains("not positive finite numbers") || m.contains("Hurwitz"), "{m}");
            }
        }
    });
}

#[test]
fn observer_gains_that_overflow_are_refused_in_a_deserialized_state() {
    returns_within(LIVENESS, || {
        let f = Fmu::ready(Which::Controller, "gains-state");
        let saved = get_state(&f);
        let bytes = serialize(&f, saved);
        for values in OVERFLOWING_GAINS {
            let mut crafted = Crafted::open(bytes.clone());
            for (name, x) in values.iter() {
                crafted = crafted.real(Which::Controller.variable(name).slot, *x);
            }
            let (status, state) = deserialize(&f, &crafted.seal());
            assert_eq!(status, ERROR, "{values:?}");
            assert!(state.is_null());
            assert!(last_message("gains-state").contains("the serialized FMU state holds values this model rejects"));
            assert_eq!(unsafe { fmi2SetFMUstate(f.c, saved) }, OK, "the instance recovers from a state of its own");
        }
        free_state(&f, saved);
    });
}

// 2. Huge plant steps -----------------------------------------------------------------------

#[test]
fn a_plant_step_longer_than_its_work_cap_is_discarded_naming_the_largest_step() {
    returns_within(LIVENESS, || {
        let f = Fmu::ready(Which::Plant, "huge-step");
        let before = f.get_real(&["q[1]", "q[2]"]);
        for h in [1e6, 1e300, f64::MAX] {
            assert_eq!(f.step(0.0, h), DISCARD, "h = {h:e}");
            let m = last_message("huge-step");
            assert!(m.contains("take steps of at most 1000 s"), "{m}");
            assert_eq!(state(&f), State::StepFailed);
            assert_eq!(f.get_real(&["q[1]", "q[2]"]), before, "the state is kept");
            unsafe { fmi2Reset(f.c) };
            let (enter, exit) = init(&f);
            assert_eq!((enter, exit), (OK, OK));
        }
        // The cap itself is accepted.
        assert_eq!(f.step(0.0, 1000.0), OK, "{}", last_message("huge-step"));
    });
}

fn state(f: &Fmu) -> State {
    unsafe { testing::state(f.c) }
}

// 3. Values whose outputs are non-finite -----------------------------------------------------

#[test]
fn a_resolution_below_the_reading_precision_gives_finite_readings() {
    let f = Fmu::new(Which::Plant, "tiny-resolution");
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.set_real(&["sensor.resolution[1]", "q0[1]"], &[1e-320, 0.1]), OK);
    assert_eq!(init(&f), (OK, OK));
    assert_eq!(f.get_real(&["q[1]"]), vec![0.1]);
    assert_eq!(f.step(0.0, 1e-3), OK);
    assert!(f.get_real(&["q[1]"])[0].is_finite());
}

#[test]
fn values_set_while_instantiated_are_checked_again_when_initialisation_starts() {
    let cases: [(Which, &[(&str, f64)]); 2] =
        [(Which::Plant, &[("q0[1]", 1e308)]), (Which::Controller, &[("q_ref[1]", 1e308), ("kp", 1e10)])];
    for (k, (which, values)) in cases.iter().enumerate() {
        let name = format!("late-check-{k}");
        let f = Fmu::new(*which, &name);
        assert_eq!(f.setup(0.0, None), OK);
        if *which == Which::Controller {
            assert_eq!(f.set_integer(&["reference"], &[2]), OK);
        }
        let names: Vec<&str> = values.iter().map(|v| v.0).collect();
        let numbers: Vec<f64> = values.iter().map(|v| v.1).collect();
        assert_eq!(f.set_real(&names, &numbers), OK, "in Instantiated, outputs do not exist yet");
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, ERROR, "{values:?}");
        let m = last_message(&name);
        assert!(m.contains("would be") && (m.contains("NaN") || m.contains("inf")), "{m}");
        assert_eq!(state(&f), State::Error);
    }
}

/// A model, the parameters set together, and what the refusal must name.
type OverflowCase = (Which, &'static [(&'static str, f64)], &'static str);

#[test]
fn parameters_whose_derived_quantities_overflow_are_refused_with_their_names() {
    let cases: [OverflowCase; 6] = [
        (Which::Plant, &[("m1", 5e-324), ("m2", 5e-324), ("I1", 5e-324), ("I2", 5e-324)], "positive definite"),
        (Which::Controller, &[("m1", 1e308)], "overflow"),
        (Which::Controller, &[("omega_c", 1e200)], "omega_c"),
        (Which::Controller, &[("omega_o", 1e103)], "omega_o = 1e103"),
        (Which::Controller, &[("kp", 1e308), ("kv", f64::MAX)], ""),
        (Which::Controller, &[("gamma3", 1e303)], "1e303"),
    ];
    for (k, (which, values, named)) in cases.iter().enumerate() {
        let name = format!("derived-{k}");
        // In initialisation mode, where fixed parameters can still be set and the model is built.
        let f = Fmu::new(*which, &name);
        assert_eq!(f.setup(0.0, None), OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
        if *which == Which::Controller {
            assert_eq!(
                f.set_integer(
                    &["observer_form", "gain_form"],
                    &[if values[0].0 == "omega_o" { 2 } else { 1 }, if values[0].0 == "omega_c" { 2 } else { 1 }]
                ),
                OK
            );
        }
        let names: Vec<&str> = values.iter().map(|v| v.0).collect();
        let numbers: Vec<f64> = values.iter().map(|v| v.1).collect();
        let status = f.set_real(&names, &numbers);
        if named.is_empty() {
            // kp = 1e308 is a valid gain; what it yields must never be read back as inf with OK.
            if status == OK {
                assert_eq!(f.set_real(&["q[1]"], &[10.0]), ERROR, "{}", last_message(&name));
            }
            continue;
        }
        assert_eq!(status, ERROR, "{values:?}");
        let m = last_message(&name);
        assert!(m.contains(named), "{m}");
        // Messages show numbers short: no run of 20 digits.
        assert!(!m.as_bytes().windows(20).any(|w| w.iter().all(u8::is_ascii_digit)), "{m}");
    }
}

#[test]
fn a_gain_that_passes_where_the_error_is_zero_refuses_the_input_that_would_overflow() {
    let f = Fmu::ready(Which::Controller, "kp-late");
    // At q = q_des(0) the tracking error is zero, so the outputs are finite when kp is set.
    let q_des = f.get_real(&["q_des[1]", "q_des[2]"]);
    assert_eq!(f.set_real(&["q[1]", "q[2]"], &q_des), OK);
    assert_eq!(f.set_real(&["kp"], &[f64::MAX]), OK);
    // Where kp (q − q_des) would overflow, the measurement is refused and nothing is stored.
    assert_eq!(f.set_real(&["q[1]"], &[q_des[0] + 0.5]), ERROR);
    assert!(last_message("kp-late").contains("the output tau[1] would be"), "{}", last_message("kp-late"));
    unsafe { fmi2Reset(f.c) };
    assert_eq!(init(&f), (OK, OK));
    assert_eq!(f.set_real(&["q[1]", "q[2]"], &q_des), OK);
    assert_eq!(f.set_real(&["kp"], &[f64::MAX]), OK);
    assert_eq!(f.step(0.0, 1e-3), OK);
    assert_no_garbage(&f, "a step later");
}

#[test]
fn a_crafted_state_whose_outputs_would_overflow_is_refused() {
    let f = Fmu::ready(Which::Controller, "crafted-outputs");
    let saved = get_state(&f);
    let c = Which::Controller;
    let bytes = Crafted::open(serialize(&f, saved))
        .real(c.variable("kp").slot, 1e308)
        .real(c.variable("q[1]").slot, 2.0)
        .seal();
    assert_eq!(deserialize(&f, &bytes).0, ERROR);
    assert!(last_message("crafted-outputs").contains("would be"), "{}", last_message("crafted-outputs"));
    free_state(&f, saved);
}

#[test]
fn a_ramp_of_one_subnormal_second_gives_finite_references() {
    let f = Fmu::new(Which::Controller, "tiny-ramp");
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.set_real(&["ramp_time"], &[5e-324]), OK);
    assert_eq!(init(&f), (OK, OK));
    assert!(f.get_real(&["tau[1]", "tau[2]", "q_des[1]"]).iter().all(|x| x.is_finite()));
}

// 4. Crafted FMU states ------------------------------------------------------------------------

#[test]
fn a_crafted_state_is_validated_like_a_set_of_its_values() {
    let f = Fmu::ready(Which::Controller, "crafted");
    let p = Fmu::ready(Which::Plant, "crafted-plant");
    let (saved, saved_plant) = (get_state(&f), get_state(&p));
    let (bytes, plant_bytes) = (serialize(&f, saved), serialize(&p, saved_plant));
    let controller = Which::Controller;
    let cases: Vec<(&str, &Fmu, Vec<u8>, &str)> = vec![
        ("StartAndEnd", &f, Crafted::open(bytes.clone()).state_code(State::StartAndEnd as u16).seal(), "StartAndEnd"),
        ("Fatal", &f, Crafted::open(bytes.clone()).state_code(State::Fatal as u16).seal(), "Fatal"),
        (
            "StepInProgress",
            &f,
            Crafted::open(bytes.clone()).state_code(State::StepInProgress as u16).seal(),
            "StepInProgress",
        ),
        (
            "observer_form = 7",
            &f,
            Crafted::open(bytes.clone()).integer(controller.variable("observer_form").slot, 7).seal(),
            "observer_form",
        ),
        ("law = 0", &f, Crafted::open(bytes.clone()).integer(controller.variable("law").slot, 0).seal(), "law"),
        ("kp = -1000", &f, Crafted::open(bytes.clone()).real(controller.variable("kp").slot, -1000.0).seal(), "kp"),
        ("stop NaN", &f, Crafted::open(bytes.clone()).stop_time(Some(f64::NAN)).seal(), "stop time"),
        ("time inf", &f, Crafted::open(bytes.clone()).time(f64::INFINITY).seal(), "time"),
        (
            "noise_std = -5",
            &p,
            Crafted::open(plant_bytes.clone()).real(Which::Plant.variable("sensor.noise_std[1]").slot, -5.0).seal(),
            "sensor.noise_std[1]",
        ),
    ];
    for (what, fmu, crafted, named) in cases {
        let (status, state) = deserialize(fmu, &crafted);
        assert_eq!(status, ERROR, "{what}");
        assert!(state.is_null(), "{what}");
        let m = last_message(&fmu.name);
        assert!(m.contains(named), "{what}: {m}");
        assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    }
    // Stored outputs are not trusted: a state whose tau was crafted is recomputed before use.
    let (status, s) =
        deserialize(&f, &Crafted::open(bytes.clone()).real(controller.variable("tau[1]").slot, f64::NAN).seal());
    assert_eq!(status, OK);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, OK);
    assert!(f.get_real(&["tau[1]", "tau[2]"]).iter().all(|x| x.is_finite()));
    free_state(&f, s);
    // A state saved in Error can be restored, and leaves the instance resettable and freeable.
    let in_error = Crafted::open(bytes.clone()).state_code(State::Error as u16).seal();
    let (status, s) = deserialize(&f, &in_error);
    assert_eq!(status, OK);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, OK);
    assert_eq!(state(&f), State::Error);
    free_state(&f, s);
    free_state(&f, saved);
    free_state(&p, saved_plant);
}

// 5. Debug logging with an absurd count -------------------------------------------------------

#[test]
fn an_absurd_category_count_is_refused_without_allocating_it() {
    let f = Fmu::ready(Which::Controller, "categories");
    let name = c"logAll".as_ptr();
    let status = unsafe { fmi2SetDebugLogging(f.c, 1, usize::MAX / 2, &name) };
    assert_eq!(status, ERROR);
    let expected = "elements announced, but no list of the log categories needs more than";
    assert!(last_message("categories").contains(expected), "{}", last_message("categories"));
}

// 6. Time ---------------------------------------------------------------------------------------

#[test]
fn a_master_ahead_by_most_of_a_second_at_large_times_is_refused() {
    let f = Fmu::new(Which::Plant, "far-time");
    assert_eq!(f.setup(1e9, None), OK);
    assert_eq!(init(&f), (OK, OK));
    assert_eq!(f.step(1e9 + 0.99, 1e-3), ERROR);
    assert!(
        last_message("far-time").contains("differs from the FMU's time 1000000000:"),
        "{}",
        last_message("far-time")
    );
    // One rounding of t + h is no mismatch.
    unsafe { fmi2Reset(f.c) };
    assert_eq!(f.setup(1e9, None), OK);
    assert_eq!(init(&f), (OK, OK));
    assert_eq!(f.step(1e9, 1e-3), OK);
    assert_eq!(f.step(1e9 + 2e-3 - 1e-3, 1e-3), OK, "{}", last_message("far-time"));
}

#[test]
fn a_step_that_does_not_advance_the_time_is_refused() {
    for which in [Which::Controller, Which::Plant] {
        let name = format!("no-advance-{which:?}");
        let f = Fmu::new(which, &name);
        assert_eq!(f.setup(1e16, None), OK);
        assert_eq!(init(&f), (OK, OK));
        assert_eq!(f.step(1e16, 1e-3), ERROR);
        assert!(last_message(&name).contains("does not advance the time"), "{}", last_message(&name));
    }
}

// 7. Panics print nothing on the host's stderr --------------------------------------------------

#[test]
#[ignore = "run by the test below in a child process, whose stderr it reads"]
fn panic_in_a_call() {
    let f = Fmu::ready(Which::Controller, "panic-child");
    let status = unsafe { testing::guarded(f.c, Function::GetReal, || panic!("a bug inside the FMU")) };
    assert_eq!(status, FATAL);
    assert!(last_message("panic-child").contains("a bug inside the FMU (at tests/hostile_input.rs:"));
    println!("child done");
}

#[test]
fn a_panic_inside_a_call_reaches_the_logger_and_not_stderr() {
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--ignored", "--exact", "panic_in_a_call", "--nocapture", "--test-threads=1"])
        .output()
        .unwrap();
    let (stdout, stderr) = (String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success() && stdout.contains("child done"), "{stdout}\n{stderr}");
    assert!(!stderr.contains("panicked") && !stderr.contains("a bug inside the FMU"), "stderr: {stderr}");
}

#[test]
fn a_panic_outside_any_call_still_reaches_the_previous_hook() {
    let _f = Fmu::ready(Which::Controller, "hook-chain");
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--ignored", "--exact", "panic_outside_a_call", "--nocapture", "--test-threads=1"])
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&out.stderr).contains("the host's own panic"), "{out:?}");
}

#[test]
#[ignore = "run by the test above in a child process"]
fn panic_outside_a_call() {
    let _f = Fmu::ready(Which::Controller, "hook-child");
    panic!("the host's own panic");
}

// Extreme floats for every parameter and input of every model ------------------------------------

fn settable(which: Which) -> Vec<&'static ftc_fmu::fmu::description::Scalar> {
    which
        .description()
        .scalars
        .iter()
        .filter(|v| v.kind == Kind::Real && matches!(v.causality, Causality::Parameter | Causality::Input))
        .collect()
}

fn case(which: Which) -> impl Strategy<Value = (Vec<(u32, f64)>, u8, Vec<f64>)> {
    let variables = settable(which);
    let assignment = (0..variables.len()).prop_flat_map(move |i| {
        let v = variables[i];
        extreme(v.min, v.max).prop_map(move |x| (v.value_reference, x))
    });
    let steps = prop::collection::vec(
        prop_oneof![Just(1e-3), Just(0.02), Just(0.5), Just(1e6), Just(1e300), Just(5e-324)],
        0..4,
    );
    (prop::collection::vec(assignment, 1..4), 0u8..3, steps)
}

/// Sets the values in the phase given (0 Instantiated, 1 InitializationMode, 2 StepComplete),
/// finishes initialisation and steps; whatever the statuses, every OK read is finite.
fn run_case(which: Which, values: Vec<(u32, f64)>, phase: u8, steps: Vec<f64>) {
    let f = Fmu::new(which, &format!("extreme-{which:?}"));
    assert_eq!(f.setup(0.0, None), OK);
    let (vr, x): (Vec<u32>, Vec<f64>) = values.iter().copied().unzip();
    let set = |f: &Fmu| unsafe { fmi2SetReal(f.c, vr.as_ptr(), vr.len(), x.as_ptr()) };
    if phase == 0 {
        set(&f);
    }
    if unsafe { fmi2EnterInitializationMode(f.c) } != OK {
        return;
    }
    if phase == 1 {
        set(&f);
    }
    assert_no_garbage(&f, "initialisation");
    if unsafe { fmi2ExitInitializationMode(f.c) } != OK {
        return;
    }
    if phase == 2 {
        set(&f);
    }
    assert_no_garbage(&f, "after initialisation");
    let mut t = 0.0;
    for h in steps {
        if f.step(t, h) == OK {
            t += h;
        }
        assert_no_garbage(&f, &format!("after a step of {h:e}"));
        if state(&f) != State::StepComplete {
            return;
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn extreme_controller_values_never_hang_or_yield_garbage((values, phase, steps) in case(Which::Controller)) {
        returns_within(LIVENESS, move || run_case(Which::Controller, values, phase, steps));
    }

    #[test]
    fn extreme_plant_values_never_hang_or_yield_garbage((values, phase, steps) in case(Which::Plant)) {
        returns_within(LIVENESS, move || run_case(Which::Plant, values, phase, steps));
    }

    #[test]
    fn extreme_closed_loop_values_never_hang_or_yield_garbage((values, phase, steps) in case(Which::ClosedLoop)) {
        returns_within(LIVENESS, move || run_case(Which::ClosedLoop, values, phase, steps));
    }

    #[test]
    fn extreme_robot_controller_values_never_hang_or_yield_garbage((values, phase, steps) in case(Which::RobotController)) {
        returns_within(LIVENESS, move || run_case(Which::RobotController, values, phase, steps));
    }

    #[test]
    fn extreme_robot_plant_values_never_hang_or_yield_garbage((values, phase, steps) in case(Which::RobotPlant)) {
        returns_within(LIVENESS, move || run_case(Which::RobotPlant, values, phase, steps));
    }
}

// 6. Restored clocks and the Discard promise -------------------------------------------------

/// A controller (or the closed loop) at t = 0.5 s, its state serialized.
fn state_at_half_a_second(which: Which, name: &str) -> (Fmu, Vec<u8>) {
    let f = Fmu::ready(which, name);
    let mut t = 0.0;
    for _ in 0..500 {
        assert_eq!(f.step(t, 1e-3), OK);
        t += 1e-3;
    }
    let saved = get_state(&f);
    let bytes = serialize(&f, saved);
    free_state(&f, saved);
    (f, bytes)
}

#[test]
fn a_restored_clock_that_disagrees_with_the_states_time_is_refused_naming_it() {
    // The controller's dynamic state: 2 x 4 per-joint f64s, the low-pass factor, the ramp's start
    // (2), then the clock start (index 11), the held command (2), then the tick count (u64).
    const CLOCK_START: usize = 11;
    const TICKS_AFTER: usize = 14;
    for which in [Which::Controller, Which::ClosedLoop] {
        let name = format!("clock-{which:?}");
        let (f, bytes) = state_at_half_a_second(which, &name);
        assert_eq!(deserialize(&f, &bytes).0, OK, "the honest state");
        let cases: [(&str, Vec<u8>, &str); 4] = [
            // One 1 ms step would run ~999 000 catch-up ticks on a torque the plant never got.
            (
                "start -999 s",
                Crafted::open(bytes.clone()).dynamic_f64(CLOCK_START, -999.0).seal(),
                "clock start -999 s",
            ),
            // The controller would never tick again while the plant runs on.
            ("start +1e6 s", Crafted::open(bytes.clone()).dynamic_f64(CLOCK_START, 1e6).seal(), "clock start 1000000"),
            (
                "start -5000 s",
                Crafted::open(bytes.clone()).dynamic_f64(CLOCK_START, -5000.0).seal(),
                "not within one sample_period",
            ),
            // 2^53 ticks: tick instants lose integers.
            (
                "ticks 2^53",
                Crafted::open(bytes.clone()).dynamic_u64(TICKS_AFTER, 1 << 53).seal(),
                "tick count 9007199254740992",
            ),
        ];
        for (what, crafted, expected) in cases {
            let (status, _) = deserialize(&f, &crafted);
            assert_eq!(status, ERROR, "{which:?} {what}");
            let m = last_message(&name);
            assert!(m.contains(expected), "{which:?} {what}: {m}");
            assert!(what.starts_with("ticks") || m.contains("of the state's time 0.5"), "{which:?} {what}: {m}");
            unsafe { fmi2Reset(f.c) };
        }
    }
}

#[test]
fn every_discard_is_followed_by_success_with_the_step_it_names() {
    for which in [Which::Controller, Which::Plant, Which::ClosedLoop] {
        let name = format!("discard-{which:?}");
        let f = Fmu::ready(which, &name);
        let saved = get_state(&f);
        assert_eq!(f.step(0.0, 5000.0), DISCARD, "{which:?}");
        let longest = longest_step(&last_message(&name));
        assert!(longest > 0.0 && longest < 5000.0, "{which:?}: {longest}");
        // A discarded step leaves the instance at its last good state: restore and retry.
        assert_eq!(unsafe { fmi2SetFMUstate(f.c, saved) }, OK);
        assert_eq!(f.step(0.0, longest), OK, "{which:?}: {}", last_message(&name));
        free_state(&f, saved);
    }
}
