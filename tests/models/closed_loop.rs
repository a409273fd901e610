//! The paper's loop of two FMUs (ArmController and ArmPlant) through the C ABI, in every FMI
//! version: the FMI layer adds nothing to the core's numbers, a state saved at 5 s replays bit
//! for bit, a reset instance replays a fresh one, parallel pairs equal sequential ones, and every
//! version runs the same loop; and the paper's closed loop in one FMU (ArmClosedLoop).

use crate::host::{closed_loop, Host, Pair, Version, ERROR, OK};
use ftc_fmu::core::arm2::TwoLinkArm;
use ftc_fmu::core::closed_loop as core_loop;
use ftc_fmu::core::control::{ControlLaw, Controller};
use ftc_fmu::core::plant::{ArmState, Plant};
use ftc_fmu::core::trajectory::PaperTrajectory;
use ftc_fmu::core::uncertainty::{PaperFault, PaperUncertainty};
use ftc_fmu::core::Vector;
use ftc_fmu::models::plant::MAX_SUBSTEP;

/// Every sample of q and tau of the paper's loop, 1 ms apart, from the instances' time `t0`.
fn run(controller: &dyn Host, plant: &dyn Host, t0: f64, steps: usize) -> Vec<[f64; 4]> {
    let mut out = Vec::new();
    closed_loop(controller, plant, t0, 1e-3, steps, |_, q, tau| out.push([q[0], q[1], tau[0], tau[1]]));
    out
}

/// The paper's controller and plant in one version, configured before initialisation by
/// `configure` and initialised.
fn pair_of(version: Version, tag: &str, configure: impl Fn(&dyn Host, &dyn Host)) -> (Box<dyn Host>, Box<dyn Host>) {
    let controller = Pair::of(version, "ArmController").instantiate(&format!("{tag}-controller"));
    let plant = Pair::of(version, "ArmPlant").instantiate(&format!("{tag}-plant"));
    configure(&*controller, &*plant);
    controller.initialise();
    plant.initialise();
    (controller, plant)
}

fn abrupt(_: &dyn Host, plant: &dyn Host) {
    assert_eq!(plant.set_i32(&["fault"], &[2]), OK);
}

#[test]
fn fmus_through_the_c_abi_equal_the_core_loop_bit_for_bit() {
    let (h, steps) = (1e-3, 12_000); // past the abrupt fault at 10 s
    for version in Version::ALL {
        for (law, code) in [(ControlLaw::Ctc, 1), (ControlLaw::CtcEso, 2), (ControlLaw::Proposed, 3)] {
            let (controller, plant) = pair_of(version, &format!("abi-{code}"), |c, p| {
                assert_eq!(c.set_i32(&["law"], &[code]), OK);
                abrupt(c, p);
            });
            let mut via_fmus = Vec::new();
            closed_loop(&*controller, &*plant, 0.0, h, steps, |_, q, tau| via_fmus.push([q[0], q[1], tau[0], tau[1]]));

            let core_plant = Plant {
                arm: TwoLinkArm::PAPER,
                uncertainty: PaperUncertainty::new(PaperFault::ABRUPT),
                max_substep: MAX_SUBSTEP,
            };
            let core_controller = Controller::paper(law);
            let start = ArmState { q: Vector::<2>::zeros(), qdot: Vector::<2>::zeros() };
            let mut via_core = Vec::new();
            core_loop::run(&core_plant, &core_controller, &PaperTrajectory, start, h, steps, |s| {
                via_core.push([s.plant.q[0], s.plant.q[1], s.torque[0], s.torque[1]])
            })
            .unwrap();
            assert_eq!(via_fmus.len(), via_core.len());
            for (k, (a, b)) in via_fmus.iter().zip(&via_core).enumerate() {
                assert_eq!(a, b, "{version} {law:?}: sample {k} differs");
            }
        }
    }
}

#[test]
fn every_version_runs_the_same_loop_bit_for_bit() {
    let runs: Vec<Vec<[f64; 4]>> = Version::ALL
        .into_iter()
        .map(|version| {
            let (controller, plant) = pair_of(version, "versions", abrupt);
            run(&*controller, &*plant, 0.0, 3000)
        })
        .collect();
    for (version, r) in Version::ALL.iter().zip(&runs).skip(1) {
        assert_eq!(r, &runs[0], "{version} differs from {}", Version::ALL[0]);
    }
}

#[test]
fn a_state_saved_at_5_s_replays_bit_identically_in_the_same_and_a_fresh_instance() {
    for version in Version::ALL {
        let (controller, plant) = pair_of(version, "state", abrupt);
        run(&*controller, &*plant, 0.0, 5000);
        let saved = [controller.get_state(), plant.get_state()];
        let bytes = [controller.serialize(saved[0]), plant.serialize(saved[1])];
        let first = run(&*controller, &*plant, 5.0, 5000); // to 10 s, across the fault onset

        for (f, s) in [(&controller, saved[0]), (&plant, saved[1])] {
            assert_eq!(f.set_state(s), OK);
        }
        assert_eq!(run(&*controller, &*plant, 5.0, 5000), first, "{version}: same instance, in-memory state");

        let fresh_controller = Pair::of(version, "ArmController").instantiate("state-fresh-c");
        let fresh_plant = Pair::of(version, "ArmPlant").instantiate("state-fresh-p");
        for (f, b) in [(&fresh_controller, &bytes[0]), (&fresh_plant, &bytes[1])] {
            let (status, s) = f.deserialize(b);
            assert_eq!(status, OK, "{version}: {}", f.last_message());
            assert_eq!(f.set_state(s), OK);
            assert_eq!(f.state(), ftc_fmu::fmu::lifecycle::State::StepComplete);
            f.free_state(s);
        }
        assert_eq!(
            run(&*fresh_controller, &*fresh_plant, 5.0, 5000),
            first,
            "{version}: fresh instance, deserialized state"
        );
        controller.free_state(saved[0]);
        plant.free_state(saved[1]);
    }
}

#[test]
fn a_reset_pair_replays_bit_identically_to_a_fresh_one() {
    for version in Version::ALL {
        let (controller, plant) = pair_of(version, "reset", abrupt);
        let reference = run(&*controller, &*plant, 0.0, 2000);
        // Change everything that can change, then reset.
        assert_eq!(controller.set_f64(&["kp"], &[42.0]), OK);
        run(&*controller, &*plant, 2.0, 100);
        for f in [&controller, &plant] {
            assert_eq!(f.reset(), OK);
            assert_eq!(f.state(), ftc_fmu::fmu::lifecycle::State::Instantiated);
        }
        abrupt(&*controller, &*plant);
        controller.initialise();
        plant.initialise();
        assert_eq!(controller.get_f64(&["kp"]), vec![500.0], "{version}: start values are back");
        assert_eq!(run(&*controller, &*plant, 0.0, 2000), reference, "{version}");
    }
}

#[test]
fn eight_parallel_instance_pairs_equal_sequential_runs_bit_for_bit() {
    for version in Version::ALL {
        let run_pair = |k: usize| {
            // Different parameters per pair, so that shared state would show.
            let (controller, plant) = pair_of(version, &format!("threads-{k}"), |c, p| {
                assert_eq!(c.set_i32(&["law"], &[1 + (k % 3) as i32]), OK);
                assert_eq!(c.set_f64(&["kp"], &[400.0 + 20.0 * k as f64]), OK);
                assert_eq!(p.set_i32(&["fault"], &[(k % 3) as i32]), OK);
            });
            run(&*controller, &*plant, 0.0, 3000)
        };
        let sequential: Vec<_> = (0..8).map(run_pair).collect();
        let parallel: Vec<_> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..8).map(|k| s.spawn(move || run_pair(k))).collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        assert_eq!(parallel, sequential, "{version}");
        assert_ne!(sequential[0], sequential[1], "{version}");
    }
}

#[test]
fn the_closed_loop_refuses_a_delay_it_does_not_have() {
    for version in Version::ALL {
        let f = Pair::of(version, "ArmClosedLoop").instantiate("loop-delay");
        assert_eq!(f.set_i32(&["controller.input_delay"], &[1]), ERROR);
        assert!(f.last_message().contains("no delay to compensate"), "{version}: {}", f.last_message());
    }
}
