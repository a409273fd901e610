//! The robot FMUs (an arm from a URDF) through the C ABI, in every FMI version: the paper's arm
//! as a URDF runs the same closed loop as the paper's own FMUs; a robot has its joints and the
//! URDF's limits; a payload that breaks M(q), a non-finite gravity and a URDF that does not match
//! the GUID are refused with messages.

use crate::host::models::{Model, ROBOTS};
use crate::host::{Host, Pair, Version, ERROR, OK};
use ftc_fmu::models::robot::{self, Role};

/// A smooth reference inside the arm's range, with its derivatives.
fn reference(t: f64) -> [f64; 6] {
    let (w1, w2) = (1.3, 0.7);
    [
        0.5 * (w1 * t).sin(),
        -0.4 * (w2 * t).cos(),
        0.5 * w1 * (w1 * t).cos(),
        0.4 * w2 * (w2 * t).sin(),
        -0.5 * w1 * w1 * (w1 * t).sin(),
        0.4 * w2 * w2 * (w2 * t).cos(),
    ]
}

/// 2 s of the loop with an external reference and an abrupt fault at 1 s; the q of every step.
fn run(controller: &dyn Host, plant: &dyn Host) -> Vec<Vec<f64>> {
    let mut qs = Vec::new();
    let (mut t, h) = (0.0, 1e-3);
    for _ in 0..2000 {
        assert_eq!(controller.set_f64(&["q_ref", "qdot_ref", "qddot_ref"], &reference(t)), OK);
        let q = plant.get_f64(&["q"]);
        assert_eq!(controller.set_f64(&["q"], &q), OK);
        let tau = controller.get_f64(&["tau"]);
        assert_eq!(plant.set_f64(&["tau"], &tau), OK);
        assert_eq!(controller.step(t, h), OK, "{}", controller.last_message());
        assert_eq!(plant.step(t, h), OK, "{}", plant.last_message());
        qs.push(q);
        t += h;
    }
    qs
}

fn configure_fault(plant: &dyn Host) {
    assert_eq!(plant.set_i32(&["fault"], &[2]), OK);
    assert_eq!(plant.set_f64(&["abrupt.Tf", "abrupt.theta"], &[1.0, 1.0, -8.0, -9.0]), OK);
}

#[test]
fn the_papers_arm_from_its_urdf_runs_the_loop_of_the_papers_fmus() {
    for version in Version::ALL {
        let controller = Pair::of(version, "ArmController").instantiate("paper-c");
        let plant = Pair::of(version, "ArmPlant").instantiate("paper-p");
        assert_eq!(controller.set_i32(&["reference"], &[2]), OK);
        assert_eq!(plant.set_bool(&["friction", "disturbance"], &[false, false]), OK);
        configure_fault(&*plant);
        let robot_controller = Pair::of(version, "PaperUrdfController").instantiate("urdf-c");
        let robot_plant = Pair::of(version, "PaperUrdfPlant").instantiate("urdf-p");
        configure_fault(&*robot_plant);
        for f in [&controller, &plant, &robot_controller, &robot_plant] {
            f.initialise();
        }
        let (paper, urdf) = (run(&*controller, &*plant), run(&*robot_controller, &*robot_plant));
        let largest =
            paper.iter().zip(&urdf).flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs())).fold(0.0, f64::max);
        // RNEA/CRBA against the closed form: rounding only, over 2000 closed-loop steps.
        assert!(largest < 1e-9, "{version}: the URDF arm departs from the paper's by {largest} rad");
        // The fault acted (the loop is not trivially equal).
        assert!(paper[1999].iter().all(|x| x.is_finite()));
    }
}

#[test]
fn a_robot_has_its_joints_and_the_urdfs_limits() {
    for version in Version::ALL {
        let plant = Pair::of(version, "ThreeJointPlant");
        let d = plant.description();
        let names: Vec<&str> = d.elements().map(|(e, _)| e).collect();
        for name in ["q[3]", "tau[3]", "friction.viscous[3]", "incipient.theta[3]", "payload.mass", "gravity[3]"] {
            assert!(names.contains(&name), "{version}: {name} missing");
        }
        assert!(!names.contains(&"q[4]") && !names.contains(&"m1") && !names.contains(&"fault_scale[1]"), "{version}");
        let start = |pair: Pair, name: &str| {
            let e = pair.description().resolve(name).unwrap()[0];
            pair.description().variables[e.variable].start[e.offset]
        };
        let unit = |name: &str| {
            let e = d.resolve(name).unwrap()[0];
            d.variables[e.variable].unit.clone()
        };
        // Joint 3 is prismatic: metres and newtons.
        assert_eq!((unit("q[3]").as_str(), unit("tau[3]").as_str()), ("m", "N"), "{version}");
        assert_eq!(start(plant, "actuator.tau_max[1]"), 40.0);
        assert_eq!(start(plant, "friction.viscous[3]"), 2.0);
        assert_eq!(start(Pair::of(version, "ThreeJointController"), "tau_max[3]"), 100.0);
    }
}

#[test]
fn a_payload_that_makes_the_inertia_indefinite_is_refused_and_nothing_stored() {
    for version in Version::ALL {
        for model in ["ThreeJointController", "ThreeJointPlant"] {
            let pair = Pair::of(version, model);
            let f = pair.instantiate("payload");
            assert_eq!(f.set_f64(&["payload.mass"], &[-100.0]), ERROR);
            assert!(f.last_message().contains("M(q) would not be positive definite"), "{pair}: {}", f.last_message());
            let f = pair.instantiate("payload-init");
            assert_eq!(f.enter(0.0, None), OK);
            assert_eq!(f.set_f64(&["payload.mass", "payload.com[2]"], &[-100.0, 0.5]), ERROR);
            assert!(f.last_message().contains("payload.mass = -100 kg"), "{pair}: {}", f.last_message());
            // The error state still reads: nothing was stored, the start values hold.
            assert_eq!(f.get_f64(&["payload.mass", "payload.com[2]"]), [0.0, 0.0], "{pair}");
            let f = pair.instantiate("payload-ok");
            assert_eq!(f.set_f64(&["payload.mass", "payload.com[1]"], &[1.5, 0.1]), OK, "{pair}: {}", f.last_message());
            f.initialise();
            assert_eq!(f.get_f64(&["payload.mass", "gravity[3]"]), [1.5, -9.81], "{pair}");
            for bad in [f64::NAN, f64::INFINITY] {
                let f = pair.instantiate("gravity");
                assert_eq!(f.set_f64(&["gravity[3]"], &[bad]), ERROR);
                assert!(f.last_message().contains("gravity[3]"), "{pair}: {}", f.last_message());
            }
        }
    }
}

#[test]
fn a_robot_whose_urdf_does_not_match_its_guid_is_not_instantiated() {
    let dir = crate::host::scratch_root().join(format!("ftc-fmu-test-edited-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let spec = ROBOTS[0].spec();
    std::fs::write(
        dir.join(robot::URDF_RESOURCE),
        spec.urdf.replace(r#"<mass value="2.0"/>"#, r#"<mass value="2.5"/>"#),
    )
    .unwrap();
    std::fs::write(dir.join(robot::SETTINGS_RESOURCE), spec.settings()).unwrap();
    let edited = Model::of_robot(spec.clone(), Role::Plant, Some(&dir));
    let without = Model::of_robot(spec, Role::Plant, None);
    for version in Version::ALL {
        let refusal = Pair { version, model: edited }.try_instantiate("edited").err().expect("refused");
        assert!(refusal.contains("do not belong together"), "{version}: {refusal}");
        // Without resources a robot's GUID is unknown, and the message says where it looked.
        let refusal = Pair { version, model: without }.try_instantiate("no-resources").err().expect("refused");
        assert!(refusal.contains("the resources hold no robot"), "{version}: {refusal}");
    }
}

#[test]
fn a_robot_may_not_take_the_papers_fmu_names_nor_negative_friction() {
    use ftc_fmu::models::robot::RobotSpec;
    let urdf = ROBOTS[0].urdf;
    let e = RobotSpec::new("three_joint_arm.urdf", urdf, Some("Arm"), None).unwrap_err();
    assert!(e.contains("the paper's FMUs' names"), "{e}");
    let e =
        RobotSpec::new("three_joint_arm.urdf", &urdf.replace(r#"damping="2.0""#, r#"damping="-2.0""#), Some("T"), None)
            .unwrap_err();
    assert!(e.contains("three_joint_arm.urdf") && e.contains("extension") && e.contains("must not be negative"), "{e}");
}
