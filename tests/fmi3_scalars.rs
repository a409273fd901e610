//! The FMI 3.0 FMUs without arrays (target/fmu3/scalars/): the same library, told by the
//! instantiationToken that the host read the description in which every element is its own
//! scalar. An instance in that flavour gives what the array flavour gives, value for value, one
//! value reference per element; it names elements by their own value references in its messages;
//! and a count that fits the other flavour's layout is refused, not misread.

mod common;
mod common3;

use common3::*;
use ftc_fmu::fmi3::*;
use ftc_fmu::fmu::description::{Causality, Kind};
use ftc_fmu::fmu::edition::Flavour;

/// Instantiated in this flavour and initialised from t = 0: in Step Mode.
fn ready(which: Which, flavour: Flavour, name: &str) -> Fmu {
    let f = Fmu::new_in(which, flavour, name);
    assert_eq!(f.enter(0.0, None), OK, "{}", last_message(name));
    assert_eq!(f.exit(), OK, "{}", last_message(name));
    f
}

/// The scalar flavour's Float64 variables of this causality, by name (elements as `q[1]`).
fn reals(which: Which, causality: Causality) -> Vec<String> {
    which
        .layout_in(Flavour::Scalars)
        .variables
        .iter()
        .filter(|v| v.causality() == causality && v.kind() == Kind::Real)
        .map(|v| v.name.to_string())
        .collect()
}

/// The names of the array flavour that hold the same values, whole variables once each, in the
/// order of the scalars (elements of an array are consecutive).
fn holders(which: Which, scalars: &[String]) -> Vec<String> {
    let layout = which.layout();
    let mut names: Vec<String> = Vec::new();
    for scalar in scalars {
        let holder = layout
            .variables
            .iter()
            .find(|v| v.elements.iter().any(|e| e.name == *scalar))
            .unwrap_or_else(|| panic!("{scalar} is in no variable of the array flavour"));
        if names.last().map(String::as_str) != Some(holder.name) {
            names.push(holder.name.to_string());
        }
    }
    names
}

#[test]
fn every_model_gives_the_same_values_in_both_flavours() {
    for which in Which::EVERY {
        let (inputs, outputs) = (reals(which, Causality::Input), reals(which, Causality::Output));
        let input_names: Vec<&str> = inputs.iter().map(String::as_str).collect();
        let output_names: Vec<&str> = outputs.iter().map(String::as_str).collect();
        let (array_inputs, array_outputs) = (holders(which, &inputs), holders(which, &outputs));
        let array_input_names: Vec<&str> = array_inputs.iter().map(String::as_str).collect();
        let array_output_names: Vec<&str> = array_outputs.iter().map(String::as_str).collect();
        let scalar = ready(which, Flavour::Scalars, &format!("scalars-{which:?}"));
        let arrays = ready(which, Flavour::Arrays, &format!("arrays-{which:?}"));
        assert!(
            scalar.layout.variables.iter().all(|v| v.size() == 1),
            "{which:?}: no variable of the scalar flavour holds more than one value"
        );
        let mut first: Option<Vec<f64>> = None;
        let mut moved = false;
        for k in 0..200 {
            let x: Vec<f64> = (0..inputs.len()).map(|i| 0.1 * ((k / 20 + i) % 5) as f64).collect();
            assert_eq!(scalar.set_f64(&input_names, &x), OK, "{}", last_message(&scalar.name));
            assert_eq!(arrays.set_f64(&array_input_names, &x), OK, "{}", last_message(&arrays.name));
            let got = scalar.get_f64(&output_names);
            let want = arrays.get_f64(&array_output_names);
            assert_eq!(got.len(), outputs.len());
            assert!(
                got.iter().zip(&want).all(|(a, b)| a.to_bits() == b.to_bits()),
                "{which:?} at step {k}: {got:?} in the scalar flavour, {want:?} with arrays"
            );
            let first = first.get_or_insert_with(|| got.clone());
            moved |= got != *first;
            for f in [&scalar, &arrays] {
                assert_eq!(f.step(k as f64 * 1e-3, 1e-3), OK, "{}", last_message(&f.name));
            }
        }
        assert!(moved, "{which:?}: the outputs change over the run");
    }
}

#[test]
fn the_scalar_flavour_names_an_element_by_its_own_value_reference() {
    let f = ready(Which::Controller, Flavour::Scalars, "scalars-message");
    let tau2 = f.layout.by_name("tau[2]").unwrap().value_reference;
    assert_eq!(f.set_f64(&["tau[2]"], &[1.0]), ERROR);
    let said = last_message(&f.name);
    assert!(said.contains(&format!("tau[2] (value reference {tau2})")), "{said}");
    assert!(!said.contains("element"), "no array in this flavour: {said}");
}

#[test]
fn a_count_of_the_other_flavour_is_refused() {
    // A host that read the array flavour's description but passed the scalar token (or the other
    // way round) hands over counts that do not fit: refused with the count expected, never read.
    let scalar = ready(Which::Plant, Flavour::Scalars, "scalars-count");
    let q1 = scalar.layout.by_name("q[1]").unwrap().value_reference;
    let mut two = [f64::NAN; 2];
    let status = unsafe { fmi3GetFloat64(scalar.c, &q1, 1, two.as_mut_ptr(), 2) };
    assert_eq!(status, ERROR, "two values for one scalar");
    assert!(last_message(&scalar.name).contains("expects 1"), "{}", last_message(&scalar.name));
    assert!(two.iter().all(|x| x.is_nan()), "nothing written: {two:?}");
    let arrays = ready(Which::Plant, Flavour::Arrays, "arrays-count");
    let q = arrays.layout.by_name("q").unwrap().value_reference;
    let mut one = [f64::NAN; 1];
    let status = unsafe { fmi3GetFloat64(arrays.c, &q, 1, one.as_mut_ptr(), 1) };
    assert_eq!(status, ERROR, "one value for the array q of two");
    assert!(last_message(&arrays.name).contains("an array counts all its elements"), "{}", last_message(&arrays.name));
}

#[test]
fn a_token_of_neither_flavour_is_refused() {
    let env = std::ffi::CString::new("bad-token").unwrap();
    let token = format!("{}+arrays", Which::Controller.guid());
    let c = unsafe { instantiate(&env, &token, false, &env, Some(log_message)) };
    assert!(c.is_null());
    assert!(last_message("bad-token").contains("instantiationToken"), "{}", last_message("bad-token"));
}

#[test]
fn a_state_serialized_in_one_flavour_restores_in_the_other() {
    // The state is the model's, not the layout's: a host may save it from either FMU of a model.
    let scalar = ready(Which::Plant, Flavour::Scalars, "scalars-state");
    let arrays = ready(Which::Plant, Flavour::Arrays, "arrays-state");
    assert_eq!(scalar.set_f64(&["tau[1]", "tau[2]"], &[40.0, 5.0]), OK);
    for k in 0..100 {
        assert_eq!(scalar.step(k as f64 * 1e-3, 1e-3), OK, "{}", last_message(&scalar.name));
    }
    let saved = get_state(&scalar);
    let bytes = serialize(&scalar, saved);
    free_state(&scalar, saved);
    let (status, restored) = deserialize(&arrays, &bytes);
    assert_eq!(status, OK, "{}", last_message(&arrays.name));
    assert_eq!(unsafe { fmi3SetFMUState(arrays.c, restored) }, OK, "{}", last_message(&arrays.name));
    free_state(&arrays, restored);
    for k in 100..150 {
        let (q_scalars, q_arrays) = (scalar.get_f64(&["q[1]", "q[2]"]), arrays.get_f64(&["q"]));
        assert_eq!(q_scalars, q_arrays, "at step {k}");
        assert!(q_scalars.iter().all(|q| *q != 0.0), "the arm has moved");
        for f in [&scalar, &arrays] {
            assert_eq!(f.step(k as f64 * 1e-3, 1e-3), OK, "{}", last_message(&f.name));
        }
    }
}
