//! The paper's controller (ArmController) through the C ABI, in every FMI version it is written
//! for: a sampled system (its own period whatever the host's step, the held command between
//! ticks, the first-sample rule, the detection of a Jacobi master, the delay option, the tick
//! counter in the FMU state), the values it refuses and why, and the findings of the adversarial
//! round on it.

use crate::host::state_bytes::{slot, Crafted};
use crate::host::{models, Host, Pair, Version, DISCARD, ERROR, OK};

/// The controller in each version it is written for.
fn controllers() -> impl Iterator<Item = Pair> {
    let model = models::model("ArmController");
    model.versions.iter().map(move |&version| Pair { version, model })
}

fn tau(f: &dyn Host) -> Vec<f64> {
    f.get_f64(&["tau[1]", "tau[2]"])
}

// The sampled system -----------------------------------------------------------------------------

#[test]
fn any_step_is_taken_and_a_step_off_the_tick_grid_is_logged_once_and_returns_ok() {
    for pair in controllers() {
        let f = pair.ready("grid");
        assert_eq!(f.step(0.0, 0.032), OK, "{pair}: 32 ticks in one step: {}", f.last_message());
        assert_eq!(f.step(0.032, 1.5e-3), OK);
        let m = f.last_message();
        assert!(
            m.contains("does not run from tick to tick of sample_period = 0.001 s") && m.contains("zero-order hold"),
            "{pair}: {m}"
        );
        let logged = f.messages().len();
        assert_eq!(f.step(0.0335, 1.5e-3), OK);
        assert_eq!(f.messages().len(), logged, "{pair}: the advice is given once");
        assert!(f.get_f64(&["q_hat[1]", "qdot_hat[1]", "zeta_hat[1]", "tau[1]"]).iter().all(|x| x.is_finite()));
    }
}

#[test]
fn between_ticks_the_command_of_the_last_tick_is_held() {
    for pair in controllers() {
        let f = pair.ready("hold");
        assert_eq!(f.set_f64(&["q[1]", "q[2]"], &[0.1, 0.05]), OK);
        let at_tick = tau(&*f);
        assert_eq!(f.step(0.0, 0.25e-3), OK);
        for k in 1..4 {
            // A new q between ticks reaches no output until the next tick.
            assert_eq!(f.set_f64(&["q[1]", "q[2]"], &[0.1 + 1e-3 * k as f64, 0.05]), OK);
            assert_eq!(tau(&*f), at_tick, "{pair} at {} ms", 0.25 * k as f64);
            assert_eq!(f.step(0.25e-3 * k as f64, 0.25e-3), OK);
        }
        // At the next tick the law acts on the q set there.
        let next = tau(&*f);
        assert_ne!(next, at_tick, "{pair}");
        assert_eq!(f.set_f64(&["q[1]"], &[0.2]), OK);
        assert_ne!(tau(&*f), next, "{pair}: direct feedthrough at a tick");
    }
}

#[test]
fn a_long_step_runs_one_observer_tick_per_sample_with_q_and_the_received_torque_held() {
    use ftc_fmu::core::control::{ControlLaw, Controller, LowPass};
    use ftc_fmu::core::eso::EsoState;
    use ftc_fmu::core::trajectory::{PaperTrajectory, Trajectory};
    use ftc_fmu::core::Vector;
    for pair in controllers() {
        let f = pair.ready("ticks");
        let q = [0.1, -0.05];
        assert_eq!(f.set_f64(&["q[1]", "q[2]"], &q), OK);
        let torque = tau(&*f);
        assert_eq!(f.step(0.0, 0.01), OK);
        // The same ten ticks on the core: forward Euler at 1 ms, fed q and the torque read at t = 0.
        let core = Controller::paper(ControlLaw::Proposed);
        let x1 = Vector::<2>::new(q[0], q[1]);
        let mut eso = EsoState::start(&x1);
        let mut low_pass = LowPass::start();
        let first = core.command(&eso, &x1, &PaperTrajectory.at(0.0), &low_pass).unwrap();
        assert_eq!(first.torque.as_slice(), torque.as_slice(), "{pair}");
        let received = first.torque;
        for _ in 0..10 {
            let command = core.applied(&eso, &x1, &received, &low_pass).unwrap();
            eso = core.observe(&eso, &x1, &command, 1e-3);
            low_pass = low_pass.advance(&command, 1e-3, 0.0);
        }
        let fmu = f.get_f64(&["q_hat[1]", "q_hat[2]", "qdot_hat[1]", "qdot_hat[2]", "zeta_hat[1]", "zeta_hat[2]"]);
        let expected = [
            eso.position[0],
            eso.position[1],
            eso.velocity[0],
            eso.velocity[1],
            eso.unknown_input[0],
            eso.unknown_input[1],
        ];
        assert_eq!(fmu, expected.to_vec(), "{pair}");
    }
}

#[test]
fn until_the_first_step_the_observer_follows_the_q_set_last() {
    let start = [-std::f64::consts::FRAC_PI_2, 0.0];
    for pair in controllers() {
        // The plant's start set during initialisation, or only after it: the same first torque.
        let during = pair.instantiate("first-during");
        assert_eq!(during.enter(0.0, None), OK);
        assert_eq!(during.set_f64(&["q[1]", "q[2]"], &start), OK);
        assert_eq!(during.exit(), OK);
        let after = pair.ready("first-after");
        assert_eq!(after.set_f64(&["q[1]", "q[2]"], &start), OK);
        let names = ["tau[1]", "tau[2]", "q_hat[1]", "q_hat[2]"];
        assert_eq!(during.get_f64(&names), after.get_f64(&names), "{pair}");
        assert_eq!(after.get_f64(&["q_hat[1]", "q_hat[2]"]), start.to_vec());
        // With a ramp the reference starts there too: hanging at rest, the arm needs no torque
        // (the a2 (q − x̂1) term alone, with x̂1 left at 0, would have asked for ~10⁶ N·m).
        let ramped = pair.instantiate("first-ramped");
        assert_eq!(ramped.set_f64(&["ramp_time"], &[1.0]), OK);
        ramped.initialise();
        assert_eq!(ramped.set_f64(&["q[1]", "q[2]"], &start), OK);
        let torque = tau(&*ramped);
        assert!(torque.iter().all(|x| x.abs() < 1e-9), "{pair}: {torque:?}");
        assert_eq!(ramped.step(0.0, 1e-3), OK);
        // One tick into a 1 s quintic ramp the reference has barely left the q of the first tick.
        assert!((ramped.get_f64(&["q_des[1]"])[0] - start[0]).abs() < 1e-7, "{pair}");
    }
}

#[test]
fn the_ramp_blends_from_the_first_measured_q_into_an_external_reference() {
    for pair in controllers() {
        let f = pair.instantiate("ramp-external");
        assert_eq!(f.set_i32(&["reference"], &[2]), OK);
        assert_eq!(f.set_f64(&["ramp_time", "q_ref[1]", "q_ref[2]"], &[0.5, 0.4, -0.3]), OK);
        f.initialise();
        assert_eq!(f.set_f64(&["q[1]", "q[2]"], &[0.1, 0.2]), OK);
        assert_eq!(f.get_f64(&["q_des[1]", "q_des[2]"]), vec![0.1, 0.2], "{pair}: starts at the measured q");
        let mut t = 0.0;
        for _ in 0..600 {
            assert_eq!(f.step(t, 1e-3), OK);
            t += 1e-3;
        }
        assert_eq!(
            f.get_f64(&["q_des[1]", "q_des[2]"]),
            vec![0.4, -0.3],
            "{pair}: the external reference after the ramp"
        );
    }
}

#[test]
fn a_master_that_hands_over_q_after_reading_tau_is_told_to_set_input_delay() {
    for pair in controllers() {
        for delay in [0, 1] {
            let f = pair.instantiate(&format!("jacobi-{delay}"));
            assert_eq!(f.set_i32(&["input_delay"], &[delay]), OK);
            f.initialise();
            let mut warned = false;
            let mut t = 0.0;
            for k in 0..5 {
                // Jacobi: step, read every output, then hand over the new q.
                assert_eq!(f.step(t, 1e-3), OK);
                t += 1e-3;
                let _ = f.get_f64(&["tau[1]", "tau[2]", "q_hat[1]"]);
                assert_eq!(f.set_f64(&["q[1]", "q[2]"], &[1e-4 * k as f64, 0.0]), OK);
                warned |= f.last_message().contains("set input_delay = 1 to compensate");
            }
            assert_eq!(warned, delay == 0, "{pair}: input_delay = {delay}: {:?}", f.messages());
        }
    }
}

#[test]
fn a_master_that_iterates_q_and_tau_before_stepping_is_gauss_seidel_and_never_flagged() {
    // OMSimulator with a result file: after the step it reads tau (for the file), sets the new q,
    // reads tau again, maybe iterates once more, then steps. The last read follows the last set.
    for pair in controllers() {
        let f = pair.ready("iterating");
        let mut t = 0.0;
        for k in 0..20 {
            let _ = tau(&*f);
            assert_eq!(f.set_f64(&["q[1]", "q[2]"], &[1e-4 * k as f64, 0.0]), OK);
            let _ = tau(&*f);
            assert_eq!(f.set_f64(&["q[1]", "q[2]"], &[1e-4 * k as f64 + 1e-6, 0.0]), OK);
            let _ = tau(&*f);
            assert_eq!(f.step(t, 1e-3), OK);
            t += 1e-3;
        }
        assert!(f.messages().iter().all(|m| !m.contains("Jacobi")), "{pair}: {:?}", f.messages());
        // Ending on a set instead (the last tau read was computed from another q) is Jacobi: the
        // step still returns OK, and the advice is logged once.
        let _ = f.get_f64(&["tau[1]"]);
        assert_eq!(f.set_f64(&["q[1]"], &[0.5]), OK);
        assert_eq!(f.step(t, 1e-3), OK);
        assert_eq!(f.messages().iter().filter(|m| m.contains("Jacobi")).count(), 1, "{pair}: {:?}", f.messages());
    }
}

#[test]
fn a_closing_step_of_rounding_size_takes_no_tick_and_logs_nothing() {
    // A master that adds up 1 ms steps reaches 1.9999999999998905 after 2000 of them and closes
    // with a 1.1e-13 s step to its stop time (OMSimulator does).
    for pair in controllers() {
        let f = pair.instantiate("closing");
        assert_eq!(f.enter(0.0, Some(2.0)), OK);
        assert_eq!(f.exit(), OK);
        let mut t = 0.0;
        for _ in 0..2000 {
            assert_eq!(f.step(t, 1e-3), OK);
            t += 1e-3;
        }
        assert!(t < 2.0 && 2.0 - t < 1e-12, "{t}");
        let estimates = ["q_hat[1]", "q_hat[2]", "qdot_hat[1]", "qdot_hat[2]", "zeta_hat[1]", "zeta_hat[2]"];
        let before = f.get_f64(&estimates);
        assert_eq!(f.step(t, 2.0 - t), OK, "{pair}: {:?}", f.messages());
        assert_eq!(f.get_f64(&estimates), before, "{pair}: no tick in a rounding step: the observer did not move");
        assert!(f.messages().is_empty(), "{pair}: {:?}", f.messages());
    }
}

#[test]
fn with_input_delay_tau_published_after_a_step_does_not_follow_a_later_q() {
    // A Jacobi master reads right after the step: with input_delay = 1 it gets the command the
    // step computed from the q it had, whatever q it hands over next.
    for pair in controllers() {
        let f = pair.instantiate("delay-read");
        assert_eq!(f.set_i32(&["input_delay"], &[1]), OK);
        f.initialise();
        assert_eq!(f.step(0.0, 1e-3), OK);
        let published = tau(&*f);
        assert_eq!(tau(&*f), published);
        // A Gauss-Seidel master sets the new q first: the command is predicted from it.
        assert_eq!(f.set_f64(&["q[1]"], &[0.05]), OK);
        assert_ne!(tau(&*f), published, "{pair}");
    }
}

#[test]
fn input_delay_and_selectors_outside_their_codes_are_refused_naming_the_codes() {
    for pair in controllers() {
        let f = pair.instantiate("codes");
        for (name, bad, codes) in
            [("input_delay", 2, "0 = the q set"), ("law", 4, "1 = CTC"), ("observer_form", 0, "2 = bandwidth")]
        {
            assert_eq!(f.set_i32(&[name], &[bad]), ERROR);
            let m = f.last_message();
            assert!(
                m.contains(&format!("{} = {bad} lies outside its declared range", f.named(name))) && m.contains(codes),
                "{pair}: {m}"
            );
            assert_eq!(f.reset(), OK);
        }
    }
}

#[test]
fn a_step_longer_than_a_million_ticks_is_discarded_naming_the_longest() {
    for pair in controllers() {
        let f = pair.ready("tick-cap");
        assert_eq!(f.step(0.0, 2000.0), DISCARD, "{pair}");
        assert!(f.last_message().contains("take steps of at most 1000 s"), "{pair}: {}", f.last_message());
    }
}

#[test]
fn the_tick_counter_is_part_of_the_fmu_state() {
    for pair in controllers() {
        let f = pair.ready("ticks-state");
        let mut t = 0.0;
        for h in [1.5e-3, 0.7e-3, 2e-3] {
            assert_eq!(f.step(t, h), OK);
            t += h;
        }
        let saved = f.get_state();
        let bytes = f.serialize(saved);
        let run = |f: &dyn Host| {
            let mut out = Vec::new();
            let mut t = 4.2e-3;
            for h in [0.3e-3, 1.1e-3, 1e-3, 0.6e-3] {
                assert_eq!(f.step(t, h), OK);
                t += h;
                out.extend(f.get_f64(&["tau[1]", "q_hat[1]", "qdot_hat[2]"]));
            }
            out
        };
        let first = run(&*f);
        let fresh = pair.instantiate("ticks-state-fresh");
        let (status, s) = fresh.deserialize(&bytes);
        assert_eq!(status, OK);
        assert_eq!(fresh.set_state(s), OK);
        assert_eq!(run(&*fresh), first, "{pair}");
        fresh.free_state(s);
        f.free_state(saved);
    }
}

#[test]
fn a_master_whose_time_drifts_from_the_tick_grid_keeps_the_controller_on_it() {
    // Steps a hair longer than the period, as a master's added-up times drift: after 20 000 of
    // them the points lie 2 periods·1e-3 off k·T, beyond the tick tolerance, yet every point
    // stays a tick (the grid follows the master) and no step warns.
    for pair in controllers() {
        let f = pair.ready("drift");
        let h = 1e-3 * (1.0 + 1e-7);
        let mut t = 0.0;
        for k in 0..20_000 {
            assert_eq!(f.set_f64(&["q[1]"], &[1e-6 * (k % 7) as f64]), OK);
            assert_eq!(f.step(t, h), OK, "{pair} step {k}: {}", f.last_message());
            t += h;
        }
    }
}

#[test]
fn outputs_follow_inputs_set_in_step_mode_before_the_next_step() {
    // The standard lets an FMU refuse a get after a set in Step Mode; these allow it, as the
    // controller's direct feedthrough (set q, read tau) needs.
    for pair in controllers() {
        let f = pair.ready("feedthrough");
        let tau0 = f.get_f64(&["tau"]);
        assert_eq!(f.set_f64(&["q"], &[0.1, -0.1]), OK);
        let tau1 = f.get_f64(&["tau"]);
        assert_ne!(tau0, tau1, "{pair}");
        assert_eq!(f.set_f64(&["q"], &[0.0, 0.0]), OK);
        assert_eq!(f.get_f64(&["tau"]), tau0, "{pair}");
    }
}

#[test]
fn tunable_parameters_act_at_once_and_start_values_can_be_set_before_initialisation() {
    for pair in controllers() {
        let f = pair.instantiate("tunable");
        assert_eq!(f.set_f64(&["kp"], &[400.0]), OK);
        // FMI 3.0 reads start values in Instantiated too.
        if f.allowed(crate::host::Call::GetFloat64, f.state()) {
            assert_eq!(f.get_f64(&["kp"]), vec![400.0], "{pair}");
        }
        assert_eq!(f.enter(0.0, None), OK);
        assert_eq!(f.get_f64(&["kp"]), vec![400.0], "{pair}");
        assert_eq!(f.reset(), OK);
        f.initialise();
        assert_eq!(f.step(0.0, 1e-3), OK);
        let before = f.get_f64(&["tau[1]"]);
        assert_eq!(f.set_i32(&["law"], &[1]), OK);
        assert_eq!(f.set_f64(&["kp", "kv"], &[100.0, 20.0]), OK);
        assert_ne!(f.get_f64(&["tau[1]"]), before, "{pair}: the retuned law must act at once");
        assert_eq!(f.step(1e-3, 1e-3), OK);
    }
}

// What the controller refuses --------------------------------------------------------------------

#[test]
fn meaningless_gains_and_masses_are_refused_naming_the_rule_and_nothing_is_stored() {
    for pair in controllers() {
        let f = pair.instantiate("meaningless");
        let cases: [(&[&str], &[f64], &str); 5] = [
            (&["epsilon"], &[1.0], "epsilon = 1 must lie in (0, 1)"),
            (&["gamma1", "gamma2"], &[1.0, 1.0], "is not Hurwitz"),
            (&["m2"], &[0.0], "m2 = 0 must be positive and finite"),
            // The first value is fine, the second is not: neither may be stored.
            (&["kv", "I1"], &[150.0, 0.0], "I1 = 0 must be positive"),
            (&["kp"], &[-1.0], &format!("{} = -1 lies outside its declared range [0, inf]", f.named("kp"))),
        ];
        for (names, values, expected) in cases {
            assert_eq!(f.set_f64(names, values), ERROR, "{pair}: {names:?}");
            let m = f.last_message();
            assert!(
                m.starts_with(&format!("{}: ", f.name_of(crate::host::Call::SetFloat64))) && m.contains(expected),
                "{pair}: {m}"
            );
            // Read where the Error left the instance: the start values hold.
            assert_eq!(f.get_f64(&["kv", "kp"]), vec![200.0, 500.0], "{pair}: nothing stored");
            assert_eq!(f.reset(), OK);
        }
        // A finite input whose torque would overflow is refused too.
        assert_eq!(f.enter(0.0, None), OK);
        assert_eq!(f.set_f64(&["q[1]"], &[1e306]), ERROR);
        assert!(f.last_message().contains("the output tau[1] would be"), "{pair}: {}", f.last_message());
        // Between steps too, where inputs are written in place and rolled back.
        let f = pair.ready("in-place");
        let before = f.get_f64(&["q[1]", "q[2]", "tau[1]"]);
        assert_eq!(f.set_f64(&["q[2]", "q[1]", "q[2]"], &[0.3, 1e306, 0.4]), ERROR);
        assert!(f.last_message().contains("the output tau[1] would be"), "{pair}: {}", f.last_message());
        assert_eq!(f.get_f64(&["q[1]", "q[2]", "tau[1]"]), before, "{pair}");
    }
}

#[test]
fn a_sample_period_beyond_the_observers_euler_limit_is_refused_naming_the_limit() {
    for pair in controllers() {
        let f = pair.instantiate("euler");
        for bad in [0.005, 0.003, 1.0] {
            assert_eq!(f.set_f64(&["sample_period"], &[bad]), ERROR, "{pair}: {bad}");
            let m = f.last_message();
            assert!(
                m.contains("is not below the forward-Euler stability limit 0.00298")
                    && m.contains(" s of the observer"),
                "{pair}: {m}"
            );
            assert_eq!(f.reset(), OK);
        }
        for bad in [0.0, -1e-3, f64::NAN, 1e-9] {
            assert_eq!(f.set_f64(&["sample_period"], &[bad]), ERROR, "{pair}: {bad}");
            assert_eq!(f.reset(), OK);
        }
        // Inside the limit, any communication step is taken: the controller runs its own ticks.
        assert_eq!(f.set_f64(&["sample_period"], &[0.002]), OK);
        f.initialise();
        assert_eq!(f.step(0.0, 0.032), OK, "{pair}: {}", f.last_message());
        assert_eq!(f.step(0.032, 1.0), OK, "{pair}: {}", f.last_message());
    }
}

#[test]
fn a_bandwidth_observer_beyond_its_euler_limit_names_the_bound_on_omega_o() {
    for pair in controllers() {
        let f = pair.ready("bandwidth");
        assert_eq!(f.set_i32(&["observer_form"], &[2]), OK);
        assert_eq!(f.set_f64(&["omega_o"], &[1999.0]), OK);
        assert_eq!(f.get_f64(&["eso_gain[1]"]), vec![5997.0], "{pair}");
        assert_eq!(f.set_f64(&["omega_o"], &[2500.0]), ERROR);
        let m = f.last_message();
        assert!(
            m.contains("stability limit 0.0008 s")
                && m.contains("omega_o must stay below 2/sample_period = 2000 rad/s"),
            "{pair}: {m}"
        );
    }
}

// Findings of the adversarial round --------------------------------------------------------------

const OVERFLOWING_GAINS: [&[(&str, f64)]; 3] =
    [&[("epsilon", 1e-103)], &[("gamma3", 1e303)], &[("gamma1", 1e303), ("gamma2", 1e305)]];

#[test]
fn observer_gains_that_overflow_are_refused_in_every_state_and_in_a_deserialized_state() {
    for pair in controllers() {
        for (k, values) in OVERFLOWING_GAINS.iter().enumerate() {
            let names: Vec<&str> = values.iter().map(|v| v.0).collect();
            let numbers: Vec<f64> = values.iter().map(|v| v.1).collect();
            for phase in 0..3 {
                let f = pair.instantiate(&format!("gains-{k}-{phase}"));
                if phase >= 1 {
                    assert_eq!(f.enter(0.0, None), OK);
                }
                if phase == 2 {
                    assert_eq!(f.exit(), OK);
                }
                assert_eq!(f.set_f64(&names, &numbers), ERROR, "{pair}: {values:?} in phase {phase}");
                let m = f.last_message();
                assert!(m.contains("not positive finite numbers") || m.contains("Hurwitz"), "{pair}: {m}");
            }
        }
        let f = pair.ready("gains-state");
        let saved = f.get_state();
        let bytes = f.serialize(saved);
        for values in OVERFLOWING_GAINS {
            let mut crafted = Crafted::open(bytes.clone());
            for (name, x) in values.iter() {
                crafted = crafted.real(slot(pair.model, name), *x);
            }
            let (status, state) = f.deserialize(&crafted.seal());
            assert_eq!(status, ERROR, "{pair}: {values:?}");
            assert!(state.is_null());
            assert!(f.last_message().contains("the serialized FMU state holds values this model rejects"), "{pair}");
            assert_eq!(f.set_state(saved), OK, "{pair}: the instance recovers from a state of its own");
        }
        f.free_state(saved);
    }
}

#[test]
fn values_set_while_instantiated_are_checked_again_when_initialisation_starts() {
    for pair in controllers() {
        let f = pair.instantiate("late-check");
        assert_eq!(f.set_i32(&["reference"], &[2]), OK);
        assert_eq!(
            f.set_f64(&["q_ref[1]", "kp"], &[1e308, 1e10]),
            OK,
            "{pair}: in Instantiated, outputs do not exist yet"
        );
        assert_eq!(f.enter(0.0, None), ERROR, "{pair}");
        let m = f.last_message();
        assert!(m.contains("would be") && (m.contains("NaN") || m.contains("inf")), "{pair}: {m}");
        assert_eq!(f.state(), f.after_error());
    }
}

#[test]
fn parameters_whose_derived_quantities_overflow_are_refused_with_their_names() {
    for pair in controllers() {
        let cases: [(&[(&str, f64)], &str); 5] = [
            (&[("m1", 1e308)], "overflow"),
            (&[("omega_c", 1e200)], "omega_c"),
            (&[("omega_o", 1e103)], "omega_o = 1e103"),
            (&[("kp", 1e308), ("kv", f64::MAX)], ""),
            (&[("gamma3", 1e303)], "1e303"),
        ];
        for (k, (values, named)) in cases.iter().enumerate() {
            // In initialisation mode, where fixed parameters can still be set and the model is built.
            let f = pair.instantiate(&format!("derived-{k}"));
            assert_eq!(f.enter(0.0, None), OK);
            let forms = [if values[0].0 == "omega_o" { 2 } else { 1 }, if values[0].0 == "omega_c" { 2 } else { 1 }];
            assert_eq!(f.set_i32(&["observer_form", "gain_form"], &forms), OK);
            let names: Vec<&str> = values.iter().map(|v| v.0).collect();
            let numbers: Vec<f64> = values.iter().map(|v| v.1).collect();
            let status = f.set_f64(&names, &numbers);
            if named.is_empty() {
                // kp = 1e308 is a valid gain; what it yields must never be read back as inf with OK.
                if status == OK {
                    assert_eq!(f.set_f64(&["q[1]"], &[10.0]), ERROR, "{pair}: {}", f.last_message());
                }
                continue;
            }
            assert_eq!(status, ERROR, "{pair}: {values:?}");
            let m = f.last_message();
            assert!(m.contains(named), "{pair}: {m}");
            // Messages show numbers short: no run of 20 digits.
            assert!(!m.as_bytes().windows(20).any(|w| w.iter().all(u8::is_ascii_digit)), "{pair}: {m}");
        }
    }
}

#[test]
fn a_gain_that_passes_where_the_error_is_zero_refuses_the_input_that_would_overflow() {
    for pair in controllers() {
        let f = pair.ready("kp-late");
        // At q = q_des(0) the tracking error is zero, so the outputs are finite when kp is set.
        let q_des = f.get_f64(&["q_des[1]", "q_des[2]"]);
        assert_eq!(f.set_f64(&["q[1]", "q[2]"], &q_des), OK);
        assert_eq!(f.set_f64(&["kp"], &[f64::MAX]), OK);
        // Where kp (q − q_des) would overflow, the measurement is refused and nothing is stored.
        assert_eq!(f.set_f64(&["q[1]"], &[q_des[0] + 0.5]), ERROR);
        assert!(f.last_message().contains("the output tau[1] would be"), "{pair}: {}", f.last_message());
        assert_eq!(f.reset(), OK);
        f.initialise();
        assert_eq!(f.set_f64(&["q[1]", "q[2]"], &q_des), OK);
        assert_eq!(f.set_f64(&["kp"], &[f64::MAX]), OK);
        assert_eq!(f.step(0.0, 1e-3), OK);
        crate::host::assert_no_garbage(&*f, "a step later");
    }
}

#[test]
fn a_ramp_of_one_subnormal_second_gives_finite_references() {
    for pair in controllers() {
        let f = pair.instantiate("tiny-ramp");
        assert_eq!(f.set_f64(&["ramp_time"], &[5e-324]), OK);
        f.initialise();
        assert!(f.get_f64(&["tau[1]", "tau[2]", "q_des[1]"]).iter().all(|x| x.is_finite()), "{pair}");
    }
}

#[test]
fn a_crafted_state_is_validated_like_a_set_of_its_values_and_its_outputs_are_recomputed() {
    for pair in controllers() {
        let f = pair.ready("crafted");
        let saved = f.get_state();
        let bytes = f.serialize(saved);
        let model = pair.model;
        let cases: [(&str, Vec<u8>, &str); 4] = [
            (
                "observer_form = 7",
                Crafted::open(bytes.clone()).integer(slot(model, "observer_form"), 7).seal(),
                "observer_form",
            ),
            ("law = 0", Crafted::open(bytes.clone()).integer(slot(model, "law"), 0).seal(), "law"),
            ("kp = -1000", Crafted::open(bytes.clone()).real(slot(model, "kp"), -1000.0).seal(), "kp"),
            (
                "outputs that overflow",
                Crafted::open(bytes.clone()).real(slot(model, "kp"), 1e308).real(slot(model, "q[1]"), 2.0).seal(),
                "would be",
            ),
        ];
        for (what, crafted, named) in cases {
            let (status, state) = f.deserialize(&crafted);
            assert_eq!(status, ERROR, "{pair}: {what}");
            assert!(state.is_null(), "{pair}: {what}");
            assert!(f.last_message().contains(named), "{pair}: {what}: {}", f.last_message());
            assert_eq!(f.reset(), OK);
        }
        // Stored outputs are not trusted: a state whose tau was crafted is recomputed before use.
        let (status, s) = f.deserialize(&Crafted::open(bytes.clone()).real(slot(model, "tau[1]"), f64::NAN).seal());
        assert_eq!(status, OK, "{pair}: {}", f.last_message());
        assert_eq!(f.set_state(s), OK);
        assert!(tau(&*f).iter().all(|x| x.is_finite()), "{pair}");
        f.free_state(s);
        f.free_state(saved);
    }
}

#[test]
fn at_times_too_large_to_tell_ticks_apart_a_step_is_refused_not_hung() {
    for model in ["ArmController", "ArmClosedLoop"] {
        for version in Version::ALL {
            let pair = Pair::of(version, model);
            let f = pair.instantiate("far");
            assert_eq!(f.enter(5e12, None), OK);
            assert_eq!(f.exit(), OK);
            assert_eq!(f.step(5e12, 0.5), ERROR);
            assert!(f.last_message().contains("cannot tell its ticks apart"), "{pair}: {}", f.last_message());
        }
    }
}

/// A controller (or the closed loop) at t = 0.5 s, its state serialized.
fn state_at_half_a_second(pair: Pair) -> (Box<dyn Host>, Vec<u8>) {
    let f = pair.ready("clock");
    let mut t = 0.0;
    for _ in 0..500 {
        assert_eq!(f.step(t, 1e-3), OK);
        t += 1e-3;
    }
    let bytes = f.saved_bytes();
    (f, bytes)
}

#[test]
fn a_restored_clock_that_disagrees_with_the_states_time_is_refused_naming_it() {
    // The controller's dynamic state: 2 x 4 per-joint f64s, the low-pass factor, the ramp's start
    // (2), then the clock start (index 11), the held command (2), then the tick count (u64).
    const CLOCK_START: usize = 11;
    const TICKS_AFTER: usize = 14;
    for model in ["ArmController", "ArmClosedLoop"] {
        for version in Version::ALL {
            let pair = Pair::of(version, model);
            let (f, bytes) = state_at_half_a_second(pair);
            assert_eq!(f.deserialize(&bytes).0, OK, "{pair}: the honest state");
            let cases: [(&str, Vec<u8>, &str); 4] = [
                // One 1 ms step would run ~999 000 catch-up ticks on a torque the plant never got.
                (
                    "start -999 s",
                    Crafted::open(bytes.clone()).dynamic_f64(CLOCK_START, -999.0).seal(),
                    "clock start -999 s",
                ),
                // The controller would never tick again while the plant runs on.
                (
                    "start +1e6 s",
                    Crafted::open(bytes.clone()).dynamic_f64(CLOCK_START, 1e6).seal(),
                    "clock start 1000000",
                ),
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
                let (status, _) = f.deserialize(&crafted);
                assert_eq!(status, ERROR, "{pair}: {what}");
                let m = f.last_message();
                assert!(m.contains(expected), "{pair}: {what}: {m}");
                assert!(what.starts_with("ticks") || m.contains("of the state's time 0.5"), "{pair}: {what}: {m}");
                assert_eq!(f.reset(), OK);
            }
        }
    }
}
