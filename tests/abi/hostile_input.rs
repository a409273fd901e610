//! Hostile input on every (version, model) pair: extreme floats for every Real parameter and
//! input, set in Instantiated, Initialization Mode or Step Mode, then stepped with extreme step
//! sizes. Whatever the statuses, every call returns in bounded time and every OK read of the
//! Float64 variables is finite.

use crate::host::extremes::{extreme, returns_within, LIVENESS};
use crate::host::{assert_no_garbage, pairs, Host, Kind, Pair, State, OK};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

/// The Real parameters and inputs, element by element, and whether each can be set in Step Mode.
fn settable(pair: Pair) -> Vec<(String, f64, f64, bool)> {
    pair.description()
        .interface()
        .filter(|v| v.kind == Kind::Float64 && v.causality.known())
        .flat_map(|v| v.elements.iter().map(move |e| (e.clone(), v.min, v.max, v.settable_between_steps())))
        .collect()
}

/// The phase (0 Instantiated, 1 Initialization Mode, 2 Step Mode with what can change there,
/// 3 Step Mode with any parameter), 1–3 (element, value) pairs and 0–3 step sizes.
fn case(pair: Pair) -> impl Strategy<Value = (u8, Vec<(String, f64)>, Vec<f64>)> {
    (0u8..4).prop_flat_map(move |phase| {
        let variables: Vec<(String, f64, f64, bool)> =
            settable(pair).into_iter().filter(|v| phase != 2 || v.3).collect();
        assert!(!variables.is_empty(), "{pair} has nothing to set in phase {phase}");
        let assignment = (0..variables.len()).prop_flat_map(move |i| {
            let (name, min, max, _) = variables[i].clone();
            extreme(min, max).prop_map(move |x| (name.clone(), x))
        });
        let steps = prop::collection::vec(
            prop_oneof![Just(1e-3), Just(0.02), Just(0.5), Just(1e6), Just(1e300), Just(5e-324)],
            0..4,
        );
        (Just(phase), prop::collection::vec(assignment, 1..4), steps)
    })
}

/// Sets the values in the phase given, finishes initialisation and steps; whatever the statuses,
/// every OK read is finite.
fn run_case(pair: Pair, phase: u8, values: Vec<(String, f64)>, steps: Vec<f64>) {
    let f = pair.instantiate("extreme");
    let names: Vec<&str> = values.iter().map(|v| v.0.as_str()).collect();
    let numbers: Vec<f64> = values.iter().map(|v| v.1).collect();
    let set = |f: &dyn Host| f.set_f64(&names, &numbers);
    if phase == 0 {
        set(&*f);
    }
    if f.enter(0.0, None) != OK {
        return;
    }
    if phase == 1 {
        set(&*f);
    }
    assert_no_garbage(&*f, "in initialisation");
    if f.exit() != OK {
        return;
    }
    if phase >= 2 {
        set(&*f);
    }
    assert_no_garbage(&*f, "after initialisation");
    let mut t = 0.0;
    for h in steps {
        if f.step(t, h) == OK {
            t += h;
        }
        assert_no_garbage(&*f, &format!("after a step of {h:e}"));
        if f.state() != State::StepComplete {
            return;
        }
    }
}

#[test]
fn extreme_values_of_every_parameter_and_input_never_hang_or_yield_garbage() {
    for pair in pairs() {
        // The full tier runs as many cases per pair as the earlier suites ran per model in each
        // version (300 in FMI 2.0, 150 in FMI 3.0), the fast tier a third of them.
        let cases = if pair.version.is_fmi3() { 150 } else { 300 } / if cfg!(feature = "slow-tests") { 1 } else { 3 };
        let mut runner = TestRunner::new(Config { cases, failure_persistence: None, ..Config::default() });
        let result = runner.run(&case(pair), |(phase, values, steps)| {
            returns_within(LIVENESS, move || run_case(pair, phase, values, steps));
            Ok(())
        });
        if let Err(e) = result {
            panic!("{pair}: {e}");
        }
    }
}
