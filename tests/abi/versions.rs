//! One library, several descriptions: every model gives the same values, bit for bit, through
//! every FMI version (and FMI 3.0 description) it is written for, element by element; and each
//! description is what its version says (FMI 3.0 without arrays has none).

use crate::host::{all, Causality, Host, Kind, Pair, Version, OK};

/// The elements of the Real variables of this causality, by name (the same in every version).
fn elements(f: &dyn Host, causality: Causality) -> Vec<String> {
    f.description()
        .interface()
        .filter(|v| v.causality == causality && v.kind == Kind::Float64)
        .flat_map(|v| v.elements.clone())
        .collect()
}

#[test]
fn every_model_gives_the_same_values_in_every_version_it_is_written_for() {
    for model in all().iter().filter(|m| m.versions.len() > 1) {
        let instances: Vec<Box<dyn Host>> =
            model.versions.iter().map(|&version| Pair { version, model }.ready("versions")).collect();
        let (inputs, outputs) =
            (elements(&*instances[0], Causality::Input), elements(&*instances[0], Causality::Output));
        for f in &instances[1..] {
            assert_eq!(elements(&**f, Causality::Input), inputs, "{}", f.pair());
            assert_eq!(elements(&**f, Causality::Output), outputs, "{}", f.pair());
        }
        let input_names: Vec<&str> = inputs.iter().map(String::as_str).collect();
        let output_names: Vec<&str> = outputs.iter().map(String::as_str).collect();
        let mut first: Option<Vec<f64>> = None;
        let mut moved = false;
        for k in 0..200 {
            let x: Vec<f64> = (0..inputs.len()).map(|i| 0.1 * ((k / 20 + i) % 5) as f64).collect();
            let mut got: Vec<Vec<f64>> = Vec::new();
            for f in &instances {
                assert_eq!(f.set_f64(&input_names, &x), OK, "{}: {}", f.pair(), f.last_message());
                got.push(f.get_f64(&output_names));
            }
            for (f, values) in instances.iter().zip(&got).skip(1) {
                assert!(
                    values.iter().zip(&got[0]).all(|(a, b)| a.to_bits() == b.to_bits()),
                    "{} at step {k}: {values:?}, {}: {:?}",
                    f.pair(),
                    instances[0].pair(),
                    got[0]
                );
            }
            let first = first.get_or_insert_with(|| got[0].clone());
            moved |= got[0] != *first;
            for f in &instances {
                assert_eq!(f.step(k as f64 * 1e-3, 1e-3), OK, "{}: {}", f.pair(), f.last_message());
            }
        }
        assert!(moved, "{model:?}: the outputs change over the run");
    }
}

#[test]
fn fmi3_without_arrays_has_no_variable_of_more_than_one_value_and_with_arrays_the_same_elements() {
    for model in all().iter().filter(|m| m.versions.contains(&Version::Fmi3Scalars)) {
        let scalars = model.description(Version::Fmi3Scalars);
        assert!(scalars.variables.iter().all(|v| v.size() == 1), "{model:?}");
        let arrays = model.description(Version::Fmi3);
        let names = |d: &crate::host::Description| d.elements().map(|(e, _)| e.to_string()).collect::<Vec<_>>();
        assert_eq!(names(scalars), names(arrays), "{model:?}: the same elements in the same order");
        assert_eq!(scalars.token, format!("{}+scalars", arrays.token), "{model:?}");
    }
}
