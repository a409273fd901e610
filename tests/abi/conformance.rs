//! The conformance rules of the FMI shells, through the exported C functions, each written once
//! and checked on every (version, model) pair: the calling-sequence table (every function in
//! every state the FMUs reach), illegal calls, Fatal, NULL arguments, unknown references and
//! wrong types, what cannot be set, refused values, absurd steps and times, logging, the start
//! values, resets and parallel instances. Each asserts the status, the logged message, and how
//! the instance behaves afterwards; where the versions differ, the host says how.

use crate::host::state_bytes::Crafted;
use crate::host::{pairs, Call, Causality, Host, Kind, Pair, State, Variability, DISCARD, ERROR, FATAL, OK};
use ftc_fmu::core::num::Num;
use std::ffi::CString;

/// An instance of `pair` brought into `state` (StepFailed: by restoring a state saved there;
/// Error: by an illegal call; Fatal: by a panic inside a call).
fn in_state(pair: Pair, label: &str, state: State) -> Box<dyn Host> {
    let f = pair.instantiate(label);
    match state {
        State::Instantiated => {}
        State::InitializationMode => assert_eq!(f.enter(0.0, None), OK),
        State::StepComplete => f.initialise(),
        State::Terminated => {
            f.initialise();
            assert_eq!(f.terminate(), OK);
        }
        State::StepFailed => {
            f.initialise();
            let bytes = Crafted::open(f.saved_bytes()).state_code(State::StepFailed as u16).seal();
            let (status, s) = f.deserialize(&bytes);
            assert_eq!(status, OK, "{pair}: {}", f.last_message());
            assert_eq!(f.set_state(s), OK);
            f.free_state(s);
        }
        State::Error => assert_eq!(f.step(0.0, 1e-3), ERROR),
        State::Fatal => assert_eq!(f.panic_inside(Call::Reset, &|| panic!("into Fatal")), FATAL),
        other => panic!("{other:?} does not occur here"),
    }
    assert_eq!(f.state(), state, "{pair}");
    f
}

/// The Real parameters and inputs of a description, element by element.
fn known_reals(f: &dyn Host) -> Vec<String> {
    f.description()
        .interface()
        .filter(|v| v.kind == Kind::Float64 && v.causality.known())
        .flat_map(|v| v.elements.clone())
        .collect()
}

// The table -------------------------------------------------------------------------------------

#[test]
fn every_function_in_every_state_follows_the_calling_sequence_table() {
    for pair in pairs() {
        let probe = pair.instantiate("table-probe");
        let (table, states) = (probe.table(), probe.states());
        drop(probe);
        for call in table {
            for &state in states {
                let mut f = in_state(pair, &format!("table-{call:?}-{state:?}"), state);
                let before = f.messages().len();
                let status = f.invoke(call).expect("every function of the table can be called");
                let new: Vec<String> = f.messages().split_off(before);
                let what = format!("{pair}: {call:?} in {state:?}");
                if f.allowed(call, state) {
                    assert!(new.iter().all(|m| !m.contains("illegal call")), "{what}: {new:?}");
                    if call != Call::FreeInstance {
                        assert_ne!(f.state(), State::Fatal, "{what}");
                    }
                } else {
                    assert_eq!(status, ERROR, "{what}");
                    assert_eq!(new, vec![f.illegal(call, state)], "{what}");
                    // An illegal call is an Error; nothing leads out of Fatal.
                    let after = if state == State::Fatal { State::Fatal } else { f.after_error() };
                    assert_eq!(f.state(), after, "{what}");
                }
            }
        }
    }
}

#[test]
fn an_illegal_call_is_an_error_after_which_values_read_a_saved_state_restores_and_reset_recovers() {
    for pair in pairs() {
        let mut f = pair.instantiate("illegal");
        assert_eq!(f.step(0.0, 1e-3), ERROR);
        assert_eq!(f.last_message(), f.illegal(Call::DoStep, State::Instantiated), "{pair}");
        assert_eq!(f.state(), f.after_error(), "{pair}");
        // After an Error only reading, state restoring, reset and free remain.
        assert_eq!(f.invoke(Call::EnterInitializationMode), Some(ERROR));
        assert_eq!(f.last_message(), f.illegal(Call::EnterInitializationMode, f.after_error()), "{pair}");
        assert_eq!(f.reset(), OK);
        assert_eq!(f.state(), State::Instantiated);
        // Fully usable again.
        f.initialise();
        assert_eq!(f.step(0.0, 1e-3), OK, "{pair}: {}", f.last_message());

        // A refused value is an Error too: values read, nothing is set or stepped, a state saved
        // before brings the instance back, and so does a reset.
        let f = pair.ready("refused-value");
        let saved = f.get_state();
        assert_eq!(f.step(0.0, 1e-3), OK);
        let element = known_reals(&*f).into_iter().find(|e| {
            f.description()
                .resolve(e)
                .is_some_and(|r| f.description().variables[r[0].variable].settable_between_steps())
        });
        let element = element.unwrap_or_else(|| panic!("{pair} has nothing to set between steps"));
        let before = f.get_f64(&[&element]);
        assert_eq!(f.set_f64(&[&element], &[f64::NAN]), ERROR);
        let m = f.last_message();
        assert!(m.contains(&format!("{} = NaN is not a finite number", f.named(&element))), "{pair}: {m}");
        assert_eq!(f.state(), f.after_error(), "{pair}");
        assert_eq!(f.get_f64(&[&element]), before, "{pair}: values can be read after an Error");
        assert_eq!(f.set_f64(&[&element], &[0.0]), ERROR);
        assert_eq!(f.last_message(), f.illegal(Call::SetFloat64, f.after_error()), "{pair}");
        assert_eq!(f.step(1e-3, 1e-3), ERROR);
        assert_eq!(f.set_state(saved), OK, "{pair}: {}", f.last_message());
        assert_eq!(f.state(), State::StepComplete, "{pair}");
        assert_eq!(f.step(0.0, 1e-3), OK, "{pair}: back where it was saved, at t = 0");
        f.free_state(saved);
        assert_eq!(f.terminate(), OK);
        assert_eq!(f.reset(), OK);
        assert_eq!(f.state(), State::Instantiated);
        f.initialise();
        assert_eq!(f.step(0.0, 1e-3), OK);
    }
}

#[test]
fn a_panic_is_caught_logged_and_returned_as_fatal_and_leaves_other_instances_alone() {
    for pair in pairs() {
        let f = pair.ready("panic");
        let other = pair.ready("panic-bystander");
        let status = f.panic_inside(Call::GetFloat64, &|| panic!("index out of range at 100%"));
        assert_eq!(status, FATAL, "{pair}");
        // The message and where it was raised reach the host's logger (and nothing its stderr).
        let last = f.logged().pop().unwrap();
        let expected = format!(
            "{}: internal error, the instance is unusable: index out of range at 100% (at tests/abi/conformance.rs:",
            f.name_of(Call::GetFloat64)
        );
        assert!(last.message.starts_with(&expected), "{pair}: {last:?}");
        if let Some(category) = &last.category {
            assert_eq!((last.status, category.as_str()), (FATAL, "logStatusFatal"), "{pair}");
        }
        assert_eq!(f.state(), State::Fatal);
        assert_eq!(f.step(0.0, 1e-3), ERROR, "{pair}: a fatal instance refuses work");
        assert_eq!(f.last_message(), f.illegal(Call::DoStep, State::Fatal));
        assert_eq!(f.reset(), ERROR);
        assert_eq!(f.last_message(), f.illegal(Call::Reset, State::Fatal));
        assert_eq!(f.state(), State::Fatal);
        // A panic in a step, too.
        let g = pair.ready("panic-in-step");
        assert_eq!(g.panic_inside(Call::DoStep, &|| panic!("injected")), FATAL);
        assert_eq!(g.state(), State::Fatal);
        assert_eq!(other.step(0.0, 1e-3), OK, "{pair}: {}", other.last_message());
    }
}

// Bad arguments ---------------------------------------------------------------------------------

#[test]
fn null_instances_and_null_arrays_are_errors_and_no_references_with_null_arrays_is_a_no_op() {
    for version in crate::host::Version::ALL {
        for (call, status) in crate::host::null_instance_calls(version) {
            assert_eq!(status, ERROR, "{version}: {call} with a NULL instance");
        }
    }
    for pair in pairs() {
        let f = pair.ready("null");
        let [references, values, state] = f.arguments();
        let d = f.description();
        let v = d.interface().find(|v| v.kind == Kind::Float64 && v.causality.known()).unwrap();
        let mut buffer = vec![0.0; v.size()];
        let vr = [v.value_reference];
        assert_eq!(f.get_f64_ptr(std::ptr::null(), 1, buffer.as_mut_ptr(), v.size()), ERROR);
        assert_eq!(
            f.last_message(),
            format!("{}: {references} is NULL but 1 elements were announced", f.name_of(Call::GetFloat64)),
            "{pair}"
        );
        assert_eq!(f.reset(), OK);
        f.initialise();
        assert_eq!(f.set_f64_ptr(vr.as_ptr(), 1, std::ptr::null(), v.size()), ERROR);
        assert_eq!(
            f.last_message(),
            format!("{}: {values} is NULL but {} elements were announced", f.name_of(Call::SetFloat64), v.size()),
            "{pair}"
        );
        assert_eq!(f.reset(), OK);
        f.initialise();
        assert_eq!(f.set_state(crate::host::FmuState::NULL), ERROR);
        assert_eq!(f.last_message(), format!("{}: {state} is NULL", f.name_of(Call::SetFMUState)), "{pair}");
        assert_eq!(f.reset(), OK);
        f.initialise();
        assert_eq!(f.set_debug_logging(true, &[std::ptr::null()]), ERROR);
        assert_eq!(
            f.last_message(),
            format!("{}: a category name is NULL", f.name_of(Call::SetDebugLogging)),
            "{pair}"
        );
        assert_eq!(f.reset(), OK);
        f.initialise();
        // No value references with NULL arrays is a legal no-op, in every type.
        assert_eq!(f.set_f64_ptr(std::ptr::null(), 0, std::ptr::null(), 0), OK, "{pair}: {}", f.last_message());
        assert_eq!(f.get_f64_ptr(std::ptr::null(), 0, std::ptr::null_mut(), 0), OK);
        assert_eq!(f.set_i32_ptr(std::ptr::null(), 0, std::ptr::null(), 0), OK);
        assert_eq!(f.get_bool_ptr(std::ptr::null(), 0, std::ptr::null_mut(), 0), OK);
        assert_eq!(f.state(), State::StepComplete, "{pair}");
    }
}

#[test]
fn unknown_references_and_wrong_types_are_named_and_the_instance_reads_fine_after_a_reset() {
    for pair in pairs() {
        let f = pair.ready("references");
        let d = f.description();
        let mut v = [0.0];
        assert_eq!(f.get_f64_raw(&[999], &mut v), ERROR);
        let m = f.last_message();
        let expected = format!(
            "{}: unknown value reference 999 (the model {} has no such variable",
            f.name_of(Call::GetFloat64),
            d.model_identifier
        );
        assert!(m.starts_with(&expected), "{pair}: {m}");
        // A scalar of each type the model has, read and set as each other type.
        for have in Kind::ALL {
            let Some(v) = d.interface().find(|v| v.kind == have && v.size() == 1 && v.causality.known()) else {
                continue;
            };
            for asked in Kind::ALL.into_iter().filter(|&k| k != have) {
                let (get, set) = match asked {
                    Kind::Float64 => (Call::GetFloat64, Call::SetFloat64),
                    Kind::Int32 => (Call::GetInt32, Call::SetInt32),
                    Kind::Boolean => (Call::GetBoolean, Call::SetBoolean),
                };
                let (get_have, set_have) = match have {
                    Kind::Float64 => (Call::GetFloat64, Call::SetFloat64),
                    Kind::Int32 => (Call::GetInt32, Call::SetInt32),
                    Kind::Boolean => (Call::GetBoolean, Call::SetBoolean),
                };
                let refusal = |function: Call| {
                    format!(
                        "{}: value reference {} ({}) is of type {}, not {}: use {}/{} for it",
                        f.name_of(function),
                        v.value_reference,
                        v.name,
                        f.kind_name(have),
                        f.kind_name(asked),
                        f.name_of(get_have),
                        f.name_of(set_have)
                    )
                };
                let mut bytes = [0u64; 1];
                let vr = [v.value_reference];
                let status = f.get_bytes(asked, vr.as_ptr(), 1, bytes.as_mut_ptr() as *mut u8, 1);
                assert_eq!(status, ERROR, "{pair}: {} as {asked:?}", v.name);
                assert!(f.last_message().contains(&refusal(get)), "{pair}: {}", f.last_message());
                assert_eq!(f.reset(), OK);
                f.initialise();
                let status = f.set_bytes(asked, vr.as_ptr(), 1, bytes.as_ptr() as *const u8, 1);
                assert_eq!(status, ERROR, "{pair}: {} set as {asked:?}", v.name);
                assert!(f.last_message().contains(&refusal(set)), "{pair}: {}", f.last_message());
                assert_eq!(f.reset(), OK);
                f.initialise();
            }
        }
        // The instance reads fine after a reset: the start values.
        assert_eq!(f.reset(), OK);
        assert_eq!(f.enter(0.0, None), OK);
        let first = d.interface().find(|v| v.kind == Kind::Float64 && v.causality.known()).unwrap();
        assert_eq!(f.get_f64(&[&first.name]), first.start, "{pair}");
    }
}

#[test]
fn outputs_fixed_parameters_and_the_independent_variable_cannot_be_set_and_the_rest_can_between_steps() {
    for pair in pairs() {
        let d = pair.description();
        for v in d.interface().filter(|v| v.kind == Kind::Float64 && v.causality.computed()) {
            let f = pair.ready("set-output");
            assert_eq!(f.set_f64(&[&v.name], &vec![1.0; v.size()]), ERROR, "{pair}: {}", v.name);
            let m = f.last_message();
            assert!(
                m.contains(&format!("cannot set {}: it is computed by the FMU", f.named(&v.elements[0]))),
                "{pair}: {m}"
            );
            if v.size() == 1 {
                assert!(!m.contains("element"), "{pair}: a scalar is no element: {m}");
            }
        }
        for v in d.interface().filter(|v| v.causality == Causality::Parameter && v.variability == Variability::Fixed) {
            let f = pair.ready("set-fixed");
            let status = f.set_number(&v.elements[0], v.start.first().copied().unwrap_or(0.0));
            assert_eq!(status, ERROR, "{pair}: {}", v.name);
            let m = f.last_message();
            assert!(
                m.contains(&f.named(&v.elements[0]))
                    && m.contains("a fixed parameter cannot change after initialisation"),
                "{pair}: {m}"
            );
        }
        for v in d.variables.iter().filter(|v| v.causality == Causality::Independent) {
            let f = pair.ready("set-time");
            assert_eq!(f.set_f64(&[&v.name], &[1.0]), ERROR);
            let m = f.last_message();
            assert!(
                m.contains(&format!("cannot set {}: it is the independent variable", f.named(&v.name))),
                "{pair}: {m}"
            );
        }
        // Inputs and tunable parameters take their values again between steps.
        let f = pair.ready("set-between-steps");
        assert_eq!(f.step(0.0, 1e-3), OK);
        for v in d.interface().filter(|v| v.settable_between_steps()) {
            for element in &v.elements {
                let x = f.get_number(element);
                assert_eq!(f.set_number(element, x), OK, "{pair}: {element}: {}", f.last_message());
            }
        }
        assert_eq!(f.step(1e-3, 1e-3), OK, "{pair}: {}", f.last_message());
    }
}

#[test]
fn non_finite_and_out_of_range_values_are_refused_naming_the_element_and_nothing_is_stored() {
    for pair in pairs() {
        let d = pair.description();
        let f = pair.instantiate("values");
        assert_eq!(f.enter(0.0, None), OK);
        let again = |f: &dyn Host| {
            assert_eq!(f.reset(), OK);
            assert_eq!(f.enter(0.0, None), OK);
        };
        for v in d.interface().filter(|v| v.causality.known() && v.kind != Kind::Boolean) {
            for (k, element) in v.elements.iter().enumerate() {
                let before = f.get_number(element);
                let mut bad: Vec<(f64, String)> = Vec::new();
                if v.kind == Kind::Float64 {
                    bad.push((f64::NAN, "NaN is not a finite number".into()));
                    bad.push((f64::INFINITY, "inf is not a finite number".into()));
                    bad.push((f64::NEG_INFINITY, "-inf is not a finite number".into()));
                }
                let range = format!("lies outside its declared range [{}, {}]", Num(v.min), Num(v.max));
                if v.min.is_finite() {
                    let below = if v.kind == Kind::Int32 { v.min - 1.0 } else { v.min - 1.0_f64.max(v.min.abs()) };
                    bad.push((below, format!("{} {range}", Num(below))));
                }
                if v.max.is_finite() {
                    let above = if v.kind == Kind::Int32 { v.max + 1.0 } else { v.max + 1.0_f64.max(v.max.abs()) };
                    bad.push((above, format!("{} {range}", Num(above))));
                }
                for (x, why) in bad {
                    let what = format!("{pair}: {element} = {x}");
                    assert_eq!(f.set_number(element, x), ERROR, "{what}");
                    let m = f.last_message();
                    let set = if v.kind == Kind::Float64 { Call::SetFloat64 } else { Call::SetInt32 };
                    assert!(m.starts_with(&format!("{}: ", f.name_of(set))), "{what}: {m}");
                    assert!(m.contains(&format!("{} = {why}", f.named(element))), "{what}: {m}");
                    assert_eq!(f.get_number(element), before, "{what}: nothing stored");
                    if v.size() > 1 {
                        // The other elements of the array were not touched either.
                        let others: Vec<f64> = v.elements.iter().map(|e| f.get_number(e)).collect();
                        assert_eq!(others[k], before);
                    }
                    again(&*f);
                }
            }
        }
        for (start, stop, expected) in
            [(f64::NAN, None, "startTime = NaN is not finite"), (0.0, Some(f64::NAN), "stopTime = NaN must be finite")]
        {
            assert_eq!(f.reset(), OK);
            assert_eq!(f.enter(start, stop), ERROR, "{pair}");
            assert!(f.last_message().contains(expected), "{pair}: {}", f.last_message());
        }
    }
}

#[test]
fn absurd_steps_and_times_are_refused_and_a_master_that_adds_up_its_steps_lands_on_the_stop_time() {
    for pair in pairs() {
        let f = pair.instantiate("absurd-steps");
        let init = |f: &dyn Host| {
            assert_eq!(f.enter(0.0, Some(1.0)), OK);
            assert_eq!(f.exit(), OK);
        };
        init(&*f);
        let stop = format!("passes the stop time 1 set by {}", f.sets_stop_time());
        for (t, h, expected) in [
            (0.0, 0.0, "communicationStepSize = 0 must be positive and finite".to_string()),
            (0.0, -1e-3, "communicationStepSize = -0.001 must be positive".to_string()),
            (0.0, f64::NAN, "communicationStepSize = NaN".to_string()),
            (0.0, f64::INFINITY, "communicationStepSize = inf".to_string()),
            (0.0, 1.5, format!("a step to t = 1.5 {stop}")),
            (0.0, 1e300, format!("a step to t = 1e300 {stop}")),
            (0.5, 1e-3, "currentCommunicationPoint = 0.5 differs from the FMU's time 0".to_string()),
            (f64::NAN, 1e-3, "currentCommunicationPoint = NaN".to_string()),
        ] {
            let stepped = f.do_step(t, h);
            assert_eq!(stepped.status, ERROR, "{pair}: {t} {h}");
            let m = f.last_message();
            assert!(m.starts_with(&format!("{}: ", f.name_of(Call::DoStep))) && m.contains(&expected), "{pair}: {m}");
            if let Some(last) = stepped.last_successful_time {
                assert_eq!(last, 0.0, "{pair}: a refused step reports the time kept");
            }
            assert_eq!(f.reset(), OK);
            init(&*f);
        }
        // Rounding of t + h is tolerated; landing on the stop time after ten rounded additions is
        // allowed, past it is not.
        let mut t = 0.0;
        for _ in 0..10 {
            assert_eq!(f.step(t, 0.1), OK, "{pair}: {}", f.last_message());
            t += 0.1; // 0.9999999999999999 after ten additions
        }
        assert_eq!(f.step(t, 1e-3), ERROR, "{pair}");
        // A step below the time resolution at t.
        let g = pair.instantiate("absurd-small");
        assert_eq!(g.enter(1e6, None), OK);
        assert_eq!(g.exit(), OK);
        assert_eq!(g.step(1e6, 1e-12), ERROR);
        assert!(
            g.last_message().contains("does not advance the time in double precision"),
            "{pair}: {}",
            g.last_message()
        );
        let g = pair.instantiate("no-advance");
        assert_eq!(g.enter(1e16, None), OK);
        assert_eq!(g.exit(), OK);
        assert_eq!(g.step(1e16, 1e-3), ERROR);
        assert!(g.last_message().contains("does not advance the time"), "{pair}: {}", g.last_message());
        // A master ahead by most of a second at large times is refused; one rounding of t + h is
        // no mismatch.
        let g = pair.instantiate("far-time");
        assert_eq!(g.enter(1e9, None), OK);
        assert_eq!(g.exit(), OK);
        assert_eq!(g.step(1e9 + 0.99, 1e-3), ERROR);
        assert!(g.last_message().contains("differs from the FMU's time 1000000000:"), "{pair}: {}", g.last_message());
        assert_eq!(g.reset(), OK);
        assert_eq!(g.enter(1e9, None), OK);
        assert_eq!(g.exit(), OK);
        assert_eq!(g.step(1e9, 1e-3), OK, "{pair}: {}", g.last_message());
        assert_eq!(g.step(1e9 + 2e-3 - 1e-3, 1e-3), OK, "{pair}: {}", g.last_message());
    }
}

#[test]
fn a_step_reports_no_event_no_stop_no_early_return_and_the_time_it_reached() {
    for pair in pairs() {
        let f = pair.ready("step-outputs");
        for (t, h) in [(0.0, 0.25), (0.25, 0.5)] {
            let stepped = f.do_step(t, h);
            assert_eq!(stepped.status, OK, "{pair}: {}", f.last_message());
            if let Some(flags) = stepped.flags {
                assert_eq!(flags, (false, false, false), "{pair}");
            }
            if let Some(last) = stepped.last_successful_time {
                assert_eq!(last, t + h, "{pair}");
            }
            assert_eq!(f.time(), Some(t + h), "{pair}: the time is readable");
        }
        // A refused step reports the time the FMU kept.
        let stepped = f.do_step(0.75, -1.0);
        assert_eq!(stepped.status, ERROR);
        if let Some(flags) = stepped.flags {
            assert_eq!(flags, (false, false, false), "{pair}");
        }
        if let Some(last) = stepped.last_successful_time {
            assert_eq!(last, 0.75, "{pair}");
        }
        assert_eq!(f.state(), f.after_error());
        if let Some(t) = f.time() {
            assert_eq!(t, 0.75, "{pair}");
        }
    }
}

#[test]
fn a_discarded_step_names_a_step_that_succeeds_and_leaves_the_instance_as_it_was() {
    for pair in pairs() {
        let f = pair.ready("discard");
        assert_eq!(f.step(0.0, 1e-3), OK);
        let outputs: Vec<&str> = f
            .description()
            .interface()
            .filter(|v| v.causality == Causality::Output && v.kind == Kind::Float64)
            .map(|v| v.name.as_str())
            .collect();
        let before = f.get_f64(&outputs);
        let saved = f.get_state();
        // Far more work than one call takes (ticks, substeps or their cost): a smaller step would do.
        let stepped = f.do_step(1e-3, 5000.0);
        if stepped.status == OK {
            // A model with no work per step (PassThrough) takes any step.
            f.free_state(saved);
            continue;
        }
        assert_eq!(stepped.status, DISCARD, "{pair}: {}", f.last_message());
        let m = f.last_message();
        assert!(m.starts_with(&format!("{}: ", f.name_of(Call::DoStep))), "{pair}: {m}");
        let longest = crate::host::longest_step(&m);
        assert!(longest > 0.0 && longest < 5000.0, "{pair}: {longest}");
        if let Some(last) = stepped.last_successful_time {
            assert_eq!(last, 1e-3, "{pair}: lastSuccessfulTime is the time kept");
        }
        assert_eq!(f.state(), f.after_discarded_step(), "{pair}");
        // Outputs as they were, wherever the state lets them be read.
        assert_eq!(f.get_f64(&outputs), before, "{pair}");
        // A discarded step leaves the instance at its last good state: restore and retry. The
        // step named is all one call may take (seconds of work): the fast tier retries it in
        // one version of each model of the library's table, the full tier everywhere.
        assert_eq!(f.set_state(saved), OK);
        let retry = pair.version == pair.model.versions[0] && pair.model.role().is_none();
        if retry || cfg!(feature = "slow-tests") {
            assert_eq!(f.step(1e-3, longest), OK, "{pair}: {}", f.last_message());
        }
        f.free_state(saved);
    }
}

// Logging ---------------------------------------------------------------------------------------

#[test]
fn debug_logging_honours_categories_and_refuses_unknown_ones_and_errors_are_logged_always() {
    for pair in pairs() {
        let f = pair.ready("logging");
        let n = f.messages().len();
        assert_eq!(f.step(0.0, 1e-3), OK);
        assert_eq!(f.messages().len(), n, "{pair}: calls are not logged by default");
        let calls = CString::new("logCalls").unwrap();
        assert_eq!(f.set_debug_logging(true, &[calls.as_ptr()]), OK);
        assert_eq!(f.step(1e-3, 1e-3), OK);
        let last = f.logged().pop().unwrap();
        assert!(
            last.message.starts_with(&format!("{} (currentCommunicationPoint=0.001", f.name_of(Call::DoStep)))
                && last.message.ends_with(&format!("in state {}", f.state_name(State::StepComplete))),
            "{pair}: {last:?}"
        );
        if let Some(category) = &last.category {
            assert_eq!((last.status, category.as_str()), (OK, "logCalls"), "{pair}");
        }
        assert_eq!(f.set_debug_logging(false, &[]), OK);
        let n = f.messages().len();
        assert_eq!(f.step(2e-3, 1e-3), OK);
        assert_eq!(f.messages().len(), n, "{pair}");
        // An unknown name is refused, and reaches the host intact ('%' too; FMI 3.0 doubles '#').
        let bogus = CString::new("log#1 100%Things").unwrap();
        assert_eq!(f.set_debug_logging(true, &[bogus.as_ptr()]), ERROR);
        let last = f.logged().pop().unwrap();
        let named = format!("unknown log category \"{}\"", f.logged_text("log#1 100%Things"));
        assert!(last.message.contains(&named), "{pair}: {last:?}");
        if let Some(category) = &last.category {
            assert_eq!((last.status, category.as_str()), (ERROR, "logStatusError"), "{pair}");
        }
        // Errors are logged with logging switched off.
        assert_eq!(f.reset(), OK);
        assert_eq!(f.step(0.0, 1e-3), ERROR);
        assert_eq!(f.last_message(), f.illegal(Call::DoStep, State::Instantiated), "{pair}");
    }
}

// Start values, resets, threads ------------------------------------------------------------------

#[test]
fn every_model_starts_with_the_start_values_of_its_description_and_steps_with_them() {
    for pair in pairs() {
        let f = pair.instantiate("start");
        let d = f.description();
        // FMI 3.0 reads start values in Instantiated; FMI 2.0 from Initialization Mode on.
        if !f.allowed(Call::GetFloat64, State::Instantiated) {
            assert_eq!(f.enter(0.0, None), OK);
        }
        for v in d.interface().filter(|v| v.causality.known()) {
            for (element, &start) in v.elements.iter().zip(&v.start) {
                assert_eq!(f.get_number(element).to_bits(), start.to_bits(), "{pair}: {element}");
            }
        }
        if f.state() == State::Instantiated {
            // What the FMU computes has no value yet.
            for v in d.interface().filter(|v| v.causality == Causality::Output && v.kind == Kind::Float64) {
                let (status, _) = f.try_get_f64(&[&v.name]);
                assert_eq!(status, ERROR, "{pair}: {}", v.name);
                let m = f.last_message();
                let expected = format!(
                    "{} (value reference {}) has no value before {}: it is computed by the FMU (Output)",
                    v.name,
                    v.value_reference,
                    f.name_of(Call::EnterInitializationMode)
                );
                assert!(m.contains(&expected), "{pair}: {m}");
                assert_eq!(f.reset(), OK);
            }
            assert_eq!(f.enter(0.0, None), OK);
        }
        assert_eq!(f.exit(), OK);
        assert_eq!(f.step(0.0, 0.1), OK, "{pair}: {}", f.last_message());
        for v in d.interface().filter(|v| v.kind == Kind::Float64) {
            let values = f.get_f64(&[&v.name]);
            assert!(values.len() == v.size() && values.iter().all(|x| x.is_finite()), "{pair}: {}: {values:?}", v.name);
        }
    }
}

/// The inputs of a pair, element by element, and values for them at step k that differ by `seed`.
fn inputs(f: &dyn Host) -> Vec<String> {
    f.description()
        .interface()
        .filter(|v| v.causality == Causality::Input && v.kind == Kind::Float64)
        .flat_map(|v| v.elements.clone())
        .collect()
}

/// Every Real output at every step of a run: inputs that vary with k and `seed`, steps of `h`.
pub fn run(f: &dyn Host, t0: f64, h: f64, steps: usize, seed: usize) -> Vec<Vec<f64>> {
    let inputs = inputs(f);
    let names: Vec<&str> = inputs.iter().map(String::as_str).collect();
    let outputs: Vec<String> = f
        .description()
        .interface()
        .filter(|v| v.causality == Causality::Output && v.kind == Kind::Float64)
        .map(|v| v.name.clone())
        .collect();
    let outputs: Vec<&str> = outputs.iter().map(String::as_str).collect();
    let mut out = Vec::new();
    let mut t = t0;
    for k in 0..steps {
        let x: Vec<f64> = (0..names.len()).map(|i| 0.05 * (((k / 7 + i + seed) % 5) as f64 - 2.0)).collect();
        assert_eq!(f.set_f64(&names, &x), OK, "{}: {}", f.pair(), f.last_message());
        out.push(f.get_f64(&outputs));
        assert_eq!(f.step(t, h), OK, "{}: {}", f.pair(), f.last_message());
        t += h;
    }
    out
}

#[test]
fn a_reset_instance_replays_bit_identically_to_a_fresh_one_with_its_start_values_back() {
    for pair in pairs() {
        let f = pair.ready("reset");
        let reference = run(&*f, 0.0, 1e-3, 300, 0);
        // Change what can change, then reset.
        run(&*f, 0.3, 2e-3, 50, 3);
        assert_eq!(f.reset(), OK);
        assert_eq!(f.state(), State::Instantiated);
        assert_eq!(f.enter(0.0, None), OK);
        let d = f.description();
        for v in d.interface().filter(|v| v.causality.known()) {
            for (element, &start) in v.elements.iter().zip(&v.start) {
                assert_eq!(f.get_number(element).to_bits(), start.to_bits(), "{pair}: {element} is back at its start");
            }
        }
        assert_eq!(f.exit(), OK);
        assert_eq!(run(&*f, 0.0, 1e-3, 300, 0), reference, "{pair}");
    }
}

#[test]
fn parallel_instances_equal_sequential_runs_bit_for_bit() {
    for pair in pairs() {
        // Other inputs and steps per instance, so that shared state would show.
        let run_one = |k: usize| {
            let f = pair.ready(&format!("threads-{k}"));
            run(&*f, 0.0, 1e-3 * (1.0 + k as f64 / 8.0), 500, k)
        };
        let sequential: Vec<_> = (0..4).map(run_one).collect();
        let parallel: Vec<_> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..4).map(|k| s.spawn(move || run_one(k))).collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        assert_eq!(parallel, sequential, "{pair}");
        assert_ne!(sequential[0], sequential[1], "{pair}");
    }
}

// Panics print nothing on the host's stderr -------------------------------------------------------

#[test]
#[ignore = "run by the test below in a child process, whose stderr it reads"]
fn panic_in_a_call() {
    for pair in pairs() {
        let f = pair.ready("panic-child");
        assert_eq!(f.panic_inside(Call::GetFloat64, &|| panic!("a bug inside the FMU")), FATAL);
        assert!(f.last_message().contains("a bug inside the FMU (at tests/abi/conformance.rs:"), "{pair}");
    }
    println!("child done");
}

/// This binary run again on one ignored test of this file, with its stdout and stderr.
fn child(test: &str) -> std::process::Output {
    std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--ignored", "--exact", &format!("abi::conformance::{test}"), "--nocapture", "--test-threads=1"])
        .output()
        .unwrap()
}

#[test]
fn a_panic_inside_a_call_reaches_the_logger_and_not_stderr() {
    let out = child("panic_in_a_call");
    let (stdout, stderr) = (String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success() && stdout.contains("child done"), "{stdout}\n{stderr}");
    assert!(!stderr.contains("panicked") && !stderr.contains("a bug inside the FMU"), "stderr: {stderr}");
}

#[test]
#[ignore = "run by the test below in a child process"]
fn panic_outside_a_call() {
    // Each version's instantiation installs the FMU's panic hook.
    let _instances: Vec<Box<dyn Host>> = crate::host::Version::ALL
        .iter()
        .filter_map(|&v| pairs().find(|p| p.version == v))
        .map(|p| p.ready("hook-child"))
        .collect();
    panic!("the host's own panic");
}

#[test]
fn a_panic_outside_any_call_still_reaches_the_previous_hook() {
    let _f = pairs().next().unwrap().ready("hook-chain");
    let out = child("panic_outside_a_call");
    assert!(String::from_utf8_lossy(&out.stderr).contains("the host's own panic"), "{out:?}");
}
