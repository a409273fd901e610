//! FMU states on every (version, model) pair: a state saved mid-run replays bit for bit in the
//! same instance and in a fresh one; a state saved through one version (or FMI 3.0 description)
//! restores in every other version of the model; truncated, corrupted, foreign and crafted states
//! are refused with a message and leave the instance recoverable.

use super::conformance::run;
use crate::host::state_bytes::Crafted;
use crate::host::{pairs, Host, Pair, State, ERROR, OK};

#[test]
fn a_state_saved_mid_run_replays_bit_identically_in_the_same_and_a_fresh_instance() {
    for pair in pairs() {
        let f = pair.ready("state");
        run(&*f, 0.0, 1e-3, 200, 1);
        let saved = f.get_state();
        let bytes = f.serialize(saved);
        let first = run(&*f, 0.2, 1e-3, 200, 2);
        assert_eq!(f.set_state(saved), OK, "{pair}: {}", f.last_message());
        assert_eq!(run(&*f, 0.2, 1e-3, 200, 2), first, "{pair}: same instance, in-memory state");
        let fresh = pair.instantiate("state-fresh");
        let (status, s) = fresh.deserialize(&bytes);
        assert_eq!(status, OK, "{pair}: {}", fresh.last_message());
        assert_eq!(fresh.set_state(s), OK);
        assert_eq!(fresh.state(), State::StepComplete, "{pair}");
        fresh.free_state(s);
        assert_eq!(run(&*fresh, 0.2, 1e-3, 200, 2), first, "{pair}: fresh instance, deserialized state");
        f.free_state(saved);
    }
}

#[test]
fn a_state_serialized_in_one_version_continues_in_every_other_and_its_states_map_onto_theirs() {
    for pair in pairs() {
        for other in pair.others() {
            let f = pair.ready("from");
            run(&*f, 0.0, 1e-3, 100, 1);
            let bytes = f.saved_bytes();
            let g = other.instantiate("to");
            let (status, s) = g.deserialize(&bytes);
            assert_eq!(status, OK, "{pair} to {other}: {}", g.last_message());
            assert_eq!(g.set_state(s), OK, "{pair} to {other}: {}", g.last_message());
            g.free_state(s);
            assert_eq!(g.state(), State::StepComplete, "{pair} to {other}");
            // The same run from there, in both: the outputs by element name.
            let (a, b) = (run(&*f, 0.1, 1e-3, 50, 4), run(&*g, 0.1, 1e-3, 50, 4));
            let flat = |runs: Vec<Vec<f64>>| runs.concat();
            assert_eq!(flat(a).len(), flat(b.clone()).len(), "{pair} to {other}");
            let (a, b) = (run(&*f, 0.15, 1e-3, 50, 5), run(&*g, 0.15, 1e-3, 50, 5));
            assert!(
                a.concat().iter().zip(&b.concat()).all(|(x, y)| x.to_bits() == y.to_bits()),
                "{pair} to {other}: the runs part"
            );
            // A state saved where an Error left the instance restores as the other version has it
            // (FMI 2.0's Error is FMI 3.0's Terminated).
            assert_eq!(f.step(7.0, 0.5), ERROR);
            assert_eq!(f.state(), f.after_error());
            let bytes = f.saved_bytes();
            let (status, s) = g.deserialize(&bytes);
            assert_eq!(status, OK, "{pair} to {other}: {}", g.last_message());
            assert_eq!(g.set_state(s), OK);
            assert_eq!(g.state(), g.restored(f.after_error()), "{pair} to {other}");
            g.free_state(s);
        }
    }
}

/// A pair of the same version with another model, for foreign states.
fn other_model(pair: Pair) -> Pair {
    pairs().find(|p| p.version == pair.version && !std::ptr::eq(p.model, pair.model)).expect("two models")
}

#[test]
fn truncated_corrupted_and_foreign_serialized_states_are_refused_and_a_good_one_recovers() {
    for pair in pairs() {
        let f = pair.ready("bad-state");
        run(&*f, 0.0, 1e-3, 10, 0);
        let s = f.get_state();
        let good = f.serialize(s);
        assert_eq!(f.deserialize(&good).0, OK);
        let mut corrupted = good.clone();
        corrupted[good.len() / 2] ^= 0x40;
        let other = other_model(pair).ready("foreign");
        let foreign_state = other.get_state();
        let foreign = other.serialize(foreign_state);
        let cases: [(&[u8], &str); 5] = [
            (&good[..good.len() - 9], "truncated"),
            (&corrupted, "corrupted (checksum mismatch)"),
            (&foreign, "belongs to another model"),
            (b"not a state at all", "bad magic"),
            (&[], "bad magic"),
        ];
        for (bytes, expected) in cases {
            let (status, out) = f.deserialize(bytes);
            assert_eq!(status, ERROR, "{pair}: {expected}");
            assert!(out.is_null());
            assert!(f.last_message().contains(expected), "{pair}: {}", f.last_message());
            assert_eq!(f.state(), f.after_error(), "{pair}");
            assert_eq!(f.set_state(s), OK, "{pair}: restoring a good state recovers from the error");
            assert_eq!(f.state(), State::StepComplete, "{pair}");
        }
        // A state of another model cannot be set either.
        assert_eq!(f.set_state(foreign_state), ERROR, "{pair}");
        assert!(f.last_message().contains("belongs to the model with"), "{pair}: {}", f.last_message());
        other.free_state(foreign_state);
        f.free_state(s);
    }
}

#[test]
fn crafted_states_are_validated_before_they_are_accepted() {
    for pair in pairs() {
        let f = pair.ready("crafted");
        run(&*f, 0.0, 1e-3, 10, 0);
        let bytes = f.saved_bytes();
        let cases: [(&str, Vec<u8>, &str); 5] = [
            ("StartAndEnd", Crafted::open(bytes.clone()).state_code(State::StartAndEnd as u16).seal(), "StartAndEnd"),
            ("Fatal", Crafted::open(bytes.clone()).state_code(State::Fatal as u16).seal(), "Fatal"),
            (
                "StepInProgress",
                Crafted::open(bytes.clone()).state_code(State::StepInProgress as u16).seal(),
                "StepInProgress",
            ),
            ("stop NaN", Crafted::open(bytes.clone()).stop_time(Some(f64::NAN)).seal(), "stop time"),
            ("time inf", Crafted::open(bytes.clone()).time(f64::INFINITY).seal(), "time"),
        ];
        for (what, crafted, named) in cases {
            let (status, state) = f.deserialize(&crafted);
            assert_eq!(status, ERROR, "{pair}: {what}");
            assert!(state.is_null(), "{pair}: {what}");
            assert!(f.last_message().contains(named), "{pair}: {what}: {}", f.last_message());
            assert_eq!(f.reset(), OK);
            f.initialise();
        }
        // A state saved in Error (FMI 2.0's) restores, and leaves the instance resettable.
        let in_error = Crafted::open(bytes.clone()).state_code(State::Error as u16).seal();
        let (status, s) = f.deserialize(&in_error);
        assert_eq!(status, OK, "{pair}: {}", f.last_message());
        assert_eq!(f.set_state(s), OK);
        assert_eq!(f.state(), f.restored(State::Error), "{pair}");
        f.free_state(s);
        assert_eq!(f.reset(), OK);
        assert_eq!(f.state(), State::Instantiated);
    }
}

#[test]
fn fmu_states_are_copies_that_outlive_changes_to_the_instance_and_can_be_overwritten() {
    for pair in pairs() {
        let f: Box<dyn Host> = pair.ready("copies");
        let mut s = f.get_state();
        run(&*f, 0.0, 1e-3, 20, 0);
        // Saving into an existing state overwrites it.
        assert_eq!(f.get_state_into(&mut s), OK);
        let expected = run(&*f, 0.02, 1e-3, 20, 1);
        assert_eq!(f.set_state(s), OK);
        assert_eq!(run(&*f, 0.02, 1e-3, 20, 1), expected, "{pair}");
        f.free_state(s);
    }
}
