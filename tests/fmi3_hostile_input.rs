//! Hostile input through the FMI 3.0 C ABI, the counterpart of the extreme-value property test of
//! tests/hostile_input.rs: extreme floats for every Real parameter and input of the paper's three
//! FMUs, set through fmi3SetFloat64 in Instantiated, InitializationMode or Step Mode, then stepped
//! with fmi3DoStep. Whatever the statuses, every call returns in bounded time and every fmi3OK
//! read of the Float64 variables is finite.
//!
//! The values are picked among the FMI 2.0 scalars; an element of an array is set by setting the
//! whole array (its value reference is its first element's), with its current values (read where
//! fmi3GetFloat64 is allowed, the start values otherwise) and that element replaced.

mod common3;
mod extremes;
use common3::*;
use extremes::{extreme, returns_within, LIVENESS};
use fmi_sys::fmi3::*;
use ftc_fmu::fmi3::{fmi3GetFloat64, fmi3SetFloat64, Function, State};
use ftc_fmu::fmu::description::{Causality, Kind, Scalar, Variability};
use proptest::prelude::*;

/// Every Float64 variable of the model (arrays whole), read at once, unless the state forbids
/// the read (which would end the instance).
fn assert_no_garbage(f: &Fmu, layout: &Layout, context: &str) {
    if !Function::GetFloat64.allowed_in(f.state()) {
        return;
    }
    let variables: Vec<_> = layout.variables.iter().filter(|v| v.kind() == Kind::Real).collect();
    let vr: Vec<u32> = variables.iter().map(|v| v.value_reference).collect();
    let n: usize = variables.iter().map(|v| v.size()).sum();
    let mut values = vec![f64::NAN; n];
    let status = unsafe { fmi3GetFloat64(f.c, vr.as_ptr(), vr.len(), values.as_mut_ptr(), n) };
    if status == OK {
        let mut k = 0;
        for v in &variables {
            for element in &v.elements {
                assert!(
                    values[k].is_finite(),
                    "{context}: OK with {} = {:e} ({})",
                    element.name,
                    values[k],
                    last_message(&f.name)
                );
                k += 1;
            }
        }
    }
}

/// The Real parameters and inputs of the FMI 2.0 description: the scalars the values go to.
fn settable(which: Which) -> Vec<&'static Scalar> {
    which
        .description()
        .scalars
        .iter()
        .filter(|v| v.kind == Kind::Real && matches!(v.causality, Causality::Parameter | Causality::Input))
        .collect()
}

/// Whether a variable can still change in Step Mode: an input or a tunable parameter (setting a
/// fixed parameter there is refused with fmi3Error and ends the instance, so the steps after it
/// would test nothing).
fn settable_in_step_mode(v: &Scalar) -> bool {
    v.causality == Causality::Input || v.variability == Variability::Tunable
}

/// 1–3 (FMI 2.0 value reference, value) pairs, the phase (0 Instantiated, 1 InitializationMode,
/// 2 Step Mode; in Step Mode only variables that can change there) and 0–3 step sizes.
fn case(which: Which) -> impl Strategy<Value = (Vec<(u32, f64)>, u8, Vec<f64>)> {
    (0u8..3).prop_flat_map(move |phase| {
        let variables: Vec<&'static Scalar> =
            settable(which).into_iter().filter(|v| phase < 2 || settable_in_step_mode(v)).collect();
        assert!(!variables.is_empty(), "{which:?} has nothing to set in phase {phase}");
        let assignment = (0..variables.len()).prop_flat_map(move |i| {
            let v = variables[i];
            extreme(v.min, v.max).prop_map(move |x| (v.value_reference, x))
        });
        let steps = prop::collection::vec(
            prop_oneof![Just(1e-3), Just(0.02), Just(0.5), Just(1e6), Just(1e300), Just(5e-324)],
            0..4,
        );
        (prop::collection::vec(assignment, 1..4), Just(phase), steps)
    })
}

/// The one fmi3SetFloat64 of the values: each FMI 3.0 variable they touch once, an array with
/// all its elements (the current values where they can be read, else the start values).
fn set(f: &Fmu, layout: &Layout, values: &[(u32, f64)]) -> fmi3Status {
    let readable = Function::GetFloat64.allowed_in(f.state());
    let mut vrs: Vec<u32> = Vec::new();
    let mut blocks: Vec<Vec<f64>> = Vec::new();
    for &(scalar, x) in values {
        let (variable, k) = layout
            .variables
            .iter()
            .find_map(|v| v.elements.iter().position(|e| e.value_reference == scalar).map(|k| (v, k)))
            .expect("every FMI 2.0 scalar is in an FMI 3.0 variable");
        let i = match vrs.iter().position(|&r| r == variable.value_reference) {
            Some(i) => i,
            None => {
                let mut current: Vec<f64> = variable.elements.iter().map(|e| e.start).collect();
                if readable {
                    let mut read = vec![f64::NAN; variable.size()];
                    let status =
                        unsafe { fmi3GetFloat64(f.c, &variable.value_reference, 1, read.as_mut_ptr(), read.len()) };
                    if status == OK {
                        current = read;
                    }
                }
                vrs.push(variable.value_reference);
                blocks.push(current);
                vrs.len() - 1
            }
        };
        blocks[i][k] = x;
    }
    let flat: Vec<f64> = blocks.concat();
    unsafe { fmi3SetFloat64(f.c, vrs.as_ptr(), vrs.len(), flat.as_ptr(), flat.len()) }
}

/// Sets the values in the phase given, finishes initialisation and steps; whatever the statuses,
/// every OK read is finite.
fn run_case(which: Which, values: Vec<(u32, f64)>, phase: u8, steps: Vec<f64>) {
    let f = Fmu::new(which, &format!("fmi3-extreme-{which:?}"));
    let layout = which.layout();
    if phase == 0 {
        set(&f, &layout, &values);
    }
    if f.enter(0.0, None) != OK {
        return;
    }
    if phase == 1 {
        set(&f, &layout, &values);
    }
    assert_no_garbage(&f, &layout, "initialisation");
    if f.exit() != OK {
        return;
    }
    if phase == 2 {
        set(&f, &layout, &values);
    }
    assert_no_garbage(&f, &layout, "after initialisation");
    let mut t = 0.0;
    for h in steps {
        if f.step(t, h) == OK {
            t += h;
        }
        assert_no_garbage(&f, &layout, &format!("after a step of {h:e}"));
        if f.state() != State::StepComplete {
            return;
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 150, ..ProptestConfig::default() })]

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
}

/// The set helper addresses arrays as FMI 3.0 does: one element replaced, the others kept.
#[test]
fn setting_one_element_keeps_the_others_of_its_array() {
    let f = Fmu::new(Which::Plant, "fmi3-extreme-one-element");
    let layout = Which::Plant.layout();
    assert_eq!(f.enter(0.0, None), OK);
    let q0 = f.get_f64(&["q0"]);
    let second = Which::Plant.description().scalars.iter().find(|v| v.name == "q0[2]").unwrap();
    assert_eq!(set(&f, &layout, &[(second.value_reference, 0.25)]), OK, "{}", last_message(&f.name));
    assert_eq!(f.get_f64(&["q0"]), vec![q0[0], 0.25]);
}
