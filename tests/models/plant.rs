//! The paper's plant (ArmPlant) and the robots' plants through the C ABI, in every FMI version:
//! a step that would blow up, one longer than its work cap, values whose derived quantities
//! overflow, crafted states, and outputs that depend on no input (no algebraic loop in a
//! two-FMU loop).

use crate::host::state_bytes::{slot, Crafted};
use crate::host::{all, models, Causality, Pair, Version, DISCARD, ERROR, OK};

/// The paper's plant in each version it is written for.
fn plants() -> impl Iterator<Item = Pair> {
    let model = models::model("ArmPlant");
    model.versions.iter().map(move |&version| Pair { version, model })
}

#[test]
fn a_plant_step_that_would_blow_up_is_refused_and_the_state_kept() {
    for pair in plants() {
        let f = pair.ready("blow-up");
        assert_eq!(f.set_f64(&["tau[1]"], &[1e300]), OK);
        let before = f.get_f64(&["q[1]", "q[2]", "qdot[1]", "qdot[2]"]);
        assert_eq!(f.step(0.0, 1e-3), ERROR);
        assert!(f.last_message().contains("would become non-finite"), "{pair}: {}", f.last_message());
        let after = f.get_f64(&["q[1]", "q[2]", "qdot[1]", "qdot[2]", "zeta[1]", "kappa[1]"]);
        assert_eq!(&after[..4], &before[..], "{pair}");
        assert!(after.iter().all(|x| x.is_finite()), "{pair}");
    }
}

#[test]
fn a_plant_step_longer_than_its_work_cap_is_discarded_naming_the_largest_step() {
    for pair in plants() {
        let f = pair.ready("huge-step");
        let before = f.get_f64(&["q[1]", "q[2]"]);
        for h in [1e6, 1e300, f64::MAX] {
            assert_eq!(f.step(0.0, h), DISCARD, "{pair}: h = {h:e}");
            let m = f.last_message();
            assert!(m.contains("take steps of at most 1000 s"), "{pair}: {m}");
            assert_eq!(f.state(), f.after_discarded_step(), "{pair}");
            assert_eq!(f.get_f64(&["q[1]", "q[2]"]), before, "{pair}: the state is kept");
            assert_eq!(f.reset(), OK);
            f.initialise();
        }
        // The cap itself is accepted (a million substeps: once in the fast tier).
        if pair.version == Version::Fmi2 || cfg!(feature = "slow-tests") {
            assert_eq!(f.step(0.0, 1000.0), OK, "{pair}: {}", f.last_message());
        }
    }
}

#[test]
fn a_resolution_below_the_reading_precision_gives_finite_readings() {
    for pair in plants() {
        let f = pair.instantiate("tiny-resolution");
        assert_eq!(f.set_f64(&["sensor.resolution[1]", "q0[1]"], &[1e-320, 0.1]), OK);
        f.initialise();
        assert_eq!(f.get_f64(&["q[1]"]), vec![0.1], "{pair}");
        assert_eq!(f.step(0.0, 1e-3), OK);
        assert!(f.get_f64(&["q[1]"])[0].is_finite(), "{pair}");
    }
}

#[test]
fn values_set_while_instantiated_are_checked_again_when_initialisation_starts() {
    for pair in plants() {
        let f = pair.instantiate("late-check");
        assert_eq!(f.set_f64(&["q0[1]"], &[1e308]), OK, "{pair}: in Instantiated, outputs do not exist yet");
        assert_eq!(f.enter(0.0, None), ERROR, "{pair}");
        let m = f.last_message();
        assert!(m.contains("would be") && (m.contains("NaN") || m.contains("inf")), "{pair}: {m}");
        assert_eq!(f.state(), f.after_error());
    }
}

#[test]
fn masses_whose_inertia_matrix_is_not_positive_definite_are_refused() {
    for pair in plants() {
        let f = pair.instantiate("derived");
        assert_eq!(f.enter(0.0, None), OK);
        let status = f.set_f64(&["m1", "m2", "I1", "I2"], &[5e-324; 4]);
        assert_eq!(status, ERROR, "{pair}");
        let m = f.last_message();
        assert!(m.contains("positive definite"), "{pair}: {m}");
        assert!(!m.as_bytes().windows(20).any(|w| w.iter().all(u8::is_ascii_digit)), "{pair}: {m}");
    }
}

#[test]
fn a_crafted_state_with_a_negative_noise_is_refused_naming_it() {
    for pair in plants() {
        let f = pair.ready("crafted-plant");
        let bytes = f.saved_bytes();
        let crafted = Crafted::open(bytes).real(slot(pair.model, "sensor.noise_std[1]"), -5.0).seal();
        let (status, state) = f.deserialize(&crafted);
        assert_eq!(status, ERROR, "{pair}");
        assert!(state.is_null());
        assert!(f.last_message().contains("sensor.noise_std[1]"), "{pair}: {}", f.last_message());
    }
}

#[test]
fn a_master_that_adds_up_its_steps_reaches_its_stop_time() {
    for pair in plants() {
        let f = pair.instantiate("stop");
        assert_eq!(f.enter(9999.0, Some(10_000.0)), OK);
        assert_eq!(f.exit(), OK);
        let mut t = 9999.0;
        for _ in 0..1000 {
            assert_eq!(f.step(t, 1e-3), OK, "{pair}: {}", f.last_message());
            t += 1e-3;
        }
        assert!((t - 10_000.0).abs() < 1e-8);
    }
}

#[test]
fn a_plants_outputs_depend_on_no_input_so_a_two_fmu_loop_has_no_algebraic_loop() {
    let plants =
        all().iter().filter(|m| m.identifier == "ArmPlant" || m.role() == Some(ftc_fmu::models::robot::Role::Plant));
    for model in plants {
        for &version in &model.versions {
            let d = model.description(version);
            for v in d.interface().filter(|v| v.causality.computed()) {
                // Listed (an output is), with its dependencies given.
                let inputs = |deps: &Option<Option<Vec<u32>>>| {
                    let deps = deps.as_ref().map(|d| d.as_ref().expect("dependencies listed"));
                    deps.into_iter()
                        .flatten()
                        .filter(|&&k| d.by_reference(k).unwrap().causality == Causality::Input)
                        .count()
                };
                if v.causality == Causality::Output {
                    assert!(
                        v.dependencies.is_some() && v.initial_dependencies.is_some(),
                        "{version} {model:?} {}",
                        v.name
                    );
                }
                assert_eq!(
                    inputs(&v.dependencies) + inputs(&v.initial_dependencies),
                    0,
                    "{version} {model:?} {}",
                    v.name
                );
            }
        }
    }
}
