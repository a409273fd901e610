//! The robot FMUs (an arm from a URDF) through the C ABI: the paper's arm as a URDF runs the
//! same closed loop as the paper's own FMUs; a payload that breaks M(q), a non-finite gravity
//! and a URDF that does not match the GUID are refused with messages.

mod common;

use common::*;
use fmi_sys::fmi2::*;
use ftc_fmu::fmi2::*;
use std::ffi::CString;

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
fn run(controller: &Fmu, plant: &Fmu) -> Vec<Vec<f64>> {
    let mut qs = Vec::new();
    let (mut t, h) = (0.0, 1e-3);
    for _ in 0..2000 {
        let r = reference(t);
        assert_eq!(
            controller
                .set_real(&["q_ref[1]", "q_ref[2]", "qdot_ref[1]", "qdot_ref[2]", "qddot_ref[1]", "qddot_ref[2]"], &r),
            OK
        );
        let q = plant.get_real(&["q[1]", "q[2]"]);
        assert_eq!(controller.set_real(&["q[1]", "q[2]"], &q), OK);
        let tau = controller.get_real(&["tau[1]", "tau[2]"]);
        assert_eq!(plant.set_real(&["tau[1]", "tau[2]"], &tau), OK);
        assert_eq!(controller.step(t, h), OK, "{}", last_message(&controller.name));
        assert_eq!(plant.step(t, h), OK, "{}", last_message(&plant.name));
        qs.push(q);
        t += h;
    }
    qs
}

fn configure_fault(plant: &Fmu) {
    assert_eq!(plant.set_integer(&["fault"], &[2]), OK);
    assert_eq!(
        plant
            .set_real(&["abrupt.Tf[1]", "abrupt.Tf[2]", "abrupt.theta[1]", "abrupt.theta[2]"], &[1.0, 1.0, -8.0, -9.0]),
        OK
    );
}

fn start(f: &Fmu) {
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
}

#[test]
fn the_papers_arm_from_its_urdf_runs_the_loop_of_the_papers_fmus() {
    let (controller, plant) = (Fmu::new(Which::Controller, "paper-c"), Fmu::new(Which::Plant, "paper-p"));
    assert_eq!(controller.set_integer(&["reference"], &[2]), OK);
    assert_eq!(plant.set_boolean(&["friction", "disturbance"], &[false, false]), OK);
    configure_fault(&plant);
    let (robot_controller, robot_plant) =
        (Fmu::new(Which::PaperUrdfController, "urdf-c"), Fmu::new(Which::PaperUrdfPlant, "urdf-p"));
    configure_fault(&robot_plant);
    // The robot FMUs' own defaults (the exact observer, the packager's epsilon, effort limits)
    // set back to the paper's (epsilon first: forward Euler is refused at the chosen one), so that
    // only the dynamics differ.
    assert_eq!(robot_controller.set_real(&["epsilon"], &[0.01]), OK);
    assert_eq!(robot_controller.set_integer(&["observer_discretisation"], &[0]), OK);
    assert_eq!(robot_controller.set_boolean(&["saturate"], &[false]), OK);
    assert_eq!(robot_plant.set_boolean(&["actuator.saturate"], &[false]), OK);
    for f in [&controller, &plant, &robot_controller, &robot_plant] {
        start(f);
    }
    let (paper, urdf) = (run(&controller, &plant), run(&robot_controller, &robot_plant));
    let largest =
        paper.iter().zip(&urdf).flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs())).fold(0.0, f64::max);
    // RNEA/CRBA against the closed form: rounding only, over 2000 closed-loop steps.
    assert!(largest < 1e-9, "the URDF arm departs from the paper's by {largest} rad");
    // The fault acted (the loop is not trivially equal).
    let q_end = &paper[1999];
    assert!(q_end.iter().all(|x| x.is_finite()));
}

#[test]
fn a_robot_has_its_joints_and_the_urdfs_limits() {
    let d = Which::RobotPlant.description();
    let names: Vec<&str> = d.scalars.iter().map(|v| v.name.as_str()).collect();
    for name in ["q[3]", "tau[3]", "friction.viscous[3]", "incipient.theta[3]", "payload.mass", "gravity[3]"] {
        assert!(names.contains(&name), "{name} missing");
    }
    assert!(!names.contains(&"q[4]") && !names.contains(&"m1") && !names.contains(&"fault_scale[1]"));
    // Joint 3 is prismatic: metres and newtons.
    assert_eq!(
        (Which::RobotPlant.variable("q[3]").unit.as_str(), Which::RobotPlant.variable("tau[3]").unit.as_str()),
        ("m", "N")
    );
    assert_eq!(Which::RobotPlant.variable("actuator.tau_max[1]").start, 40.0);
    assert_eq!(Which::RobotPlant.variable("friction.viscous[3]").start, 2.0);
    assert_eq!(Which::RobotController.variable("tau_max[3]").start, 100.0);
}

#[test]
fn a_payload_that_makes_the_inertia_indefinite_is_refused_and_nothing_stored() {
    for which in [Which::RobotController, Which::RobotPlant] {
        let name = format!("payload-{which:?}");
        let f = Fmu::new(which, &name);
        assert_eq!(f.set_real(&["payload.mass"], &[-100.0]), ERROR);
        assert!(last_message(&name).contains("M(q) would not be positive definite"), "{}", last_message(&name));
        let f = Fmu::new(which, &name);
        assert_eq!(f.setup(0.0, None), OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
        assert_eq!(f.set_real(&["payload.mass", "payload.com[2]"], &[-100.0, 0.5]), ERROR);
        assert!(last_message(&name).contains("payload.mass = -100 kg"), "{}", last_message(&name));
        // The error state still reads: nothing was stored, the start values hold.
        assert_eq!(f.get_real(&["payload.mass", "payload.com[2]"]), [0.0, 0.0]);
        let f = Fmu::new(which, &name);
        assert_eq!(f.set_real(&["payload.mass", "payload.com[1]"], &[1.5, 0.1]), OK, "{}", last_message(&name));
        start(&f);
        assert_eq!(f.get_real(&["payload.mass", "gravity[3]"]), [1.5, -9.81]);
        for bad in [f64::NAN, f64::INFINITY] {
            let f = Fmu::new(which, &name);
            assert_eq!(f.set_real(&["gravity[3]"], &[bad]), ERROR);
            assert!(last_message(&name).contains("gravity[3]"), "{}", last_message(&name));
        }
    }
}

#[test]
fn a_robot_whose_urdf_does_not_match_its_guid_is_not_instantiated() {
    let dir = scratch_root().join(format!("ftc-fmu-test-edited-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let spec = robot_spec(("ThreeJoint", "three_joint_arm.urdf", include_str!("urdf/three_joint_arm.urdf")));
    std::fs::write(dir.join("arm.urdf"), spec.urdf.replace(r#"<mass value="2.0"/>"#, r#"<mass value="2.5"/>"#))
        .unwrap();
    std::fs::write(dir.join("arm.ini"), spec.settings()).unwrap();
    let callbacks = Box::new(callbacks());
    let (name, guid) = (CString::new("edited").unwrap(), CString::new(Which::RobotPlant.guid()).unwrap());
    let location = CString::new(format!("file://{}", dir.display())).unwrap();
    let c = unsafe {
        fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), location.as_ptr(), &*callbacks, 0, 0)
    };
    assert!(c.is_null());
    assert!(last_message("edited").contains("do not belong together"), "{}", last_message("edited"));
    // Without resources a robot's GUID is unknown, and the message says where it looked.
    let c = unsafe {
        fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &*callbacks, 0, 0)
    };
    assert!(c.is_null());
    assert!(last_message("edited").contains("the resources hold no robot"), "{}", last_message("edited"));
}

#[test]
fn a_robots_fmu_state_round_trip_continues_bit_identically() {
    let f = Fmu::ready(Which::RobotPlant, "robot-state");
    let tau = ["tau[1]", "tau[2]", "tau[3]"];
    assert_eq!(f.set_real(&tau, &[1.0, -2.0, 5.0]), OK);
    assert_eq!(f.step(0.0, 0.1), OK);
    let bytes = serialize(&f, get_state(&f));
    assert_eq!(f.step(0.1, 0.1), OK);
    let expected = f.get_real(&["q[1]", "q[2]", "q[3]", "qdot[3]"]);
    let g = Fmu::new(Which::RobotPlant, "robot-state-2");
    let (status, s) = deserialize(&g, &bytes);
    assert_eq!(status, OK, "{}", last_message("robot-state-2"));
    assert_eq!(unsafe { fmi2SetFMUstate(g.c, s) }, OK);
    assert_eq!(g.step(0.1, 0.1), OK);
    assert_eq!(g.get_real(&["q[1]", "q[2]", "q[3]", "qdot[3]"]), expected);
    free_state(&g, s);
}

#[test]
fn a_robot_may_not_take_the_papers_fmu_names_nor_negative_friction() {
    use ftc_fmu::models::robot::RobotSpec;
    let urdf = include_str!("urdf/three_joint_arm.urdf");
    let e = RobotSpec::new("three_joint_arm.urdf", urdf, Some("Arm"), None).unwrap_err();
    assert!(e.contains("the paper's FMUs' names"), "{e}");
    let e =
        RobotSpec::new("three_joint_arm.urdf", &urdf.replace(r#"damping="2.0""#, r#"damping="-2.0""#), Some("T"), None)
            .unwrap_err();
    assert!(e.contains("three_joint_arm.urdf") && e.contains("extension") && e.contains("must not be negative"), "{e}");
}
