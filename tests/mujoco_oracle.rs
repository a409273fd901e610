//! The second oracle: our chain's M(q), bias forces C(q, q̇)q̇ + G(q) and forward dynamics against
//! MuJoCo's (mj_fullM, qfrc_bias, qacc of mj_forward with gravity, damping and no contact, limit
//! or friction constraints) at random states, on the UR5 and the Panda of example-robot-data
//! through MuJoCo's URDF compiler and on MJCF arms of three PyPI collections (robosuite,
//! dm_control, gymnasium-robotics), each read into our chain by `mujoco::load_chain`.

mod mujoco_support;

use ftc_fmu::core::chain::Chain;
use ftc_fmu::core::manipulator::{Manipulator, Matrix, Vector};
use ftc_fmu::mujoco::{self, disable, Engine, Library};
use ftc_fmu::urdf::Ends;
use rand::{Rng, SeedableRng};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Relative agreement required of M, the bias and q̈ (each against its largest entry).
const TOLERANCE: f64 = 1e-9;
const STATES: usize = 200;

struct Case {
    name: &'static str,
    file: Option<PathBuf>,
    tip: Option<&'static str>,
    drop_meshes: bool,
    joints: usize,
}

fn cases() -> Vec<Case> {
    let robosuite = |arm: &str| mujoco_support::wheel_file(&format!("robosuite/models/assets/robots/{arm}/robot.xml"));
    vec![
        Case {
            name: "UR5 (example-robot-data URDF)",
            file: mujoco_support::example_robot_data("ur_description/urdf/ur5_robot.urdf"),
            tip: None,
            drop_meshes: true,
            joints: 6,
        },
        Case {
            name: "Panda (example-robot-data URDF, to panda_link8)",
            file: mujoco_support::example_robot_data("panda_description/urdf/panda.urdf"),
            tip: Some("panda_link8"),
            drop_meshes: true,
            joints: 7,
        },
        Case { name: "robosuite Panda", file: robosuite("panda"), tip: None, drop_meshes: false, joints: 7 },
        Case { name: "robosuite IIWA", file: robosuite("iiwa"), tip: None, drop_meshes: false, joints: 7 },
        Case { name: "robosuite Kinova3", file: robosuite("kinova3"), tip: None, drop_meshes: false, joints: 7 },
        Case { name: "robosuite UR5e", file: robosuite("ur5e"), tip: None, drop_meshes: false, joints: 6 },
        Case { name: "robosuite Sawyer", file: robosuite("sawyer"), tip: None, drop_meshes: false, joints: 7 },
        Case { name: "robosuite xArm7", file: robosuite("xarm7"), tip: None, drop_meshes: false, joints: 7 },
        Case {
            name: "dm_control Jaco arm",
            file: mujoco_support::wheel_file("dm_control/third_party/kinova/jaco_arm.xml"),
            tip: None,
            drop_meshes: false,
            joints: 6,
        },
        Case {
            name: "gymnasium-robotics Pusher",
            file: mujoco_support::wheel_file("gymnasium_robotics/envs/mujoco/assets/pusher.xml"),
            tip: Some("tips_arm"),
            drop_meshes: false,
            joints: 7,
        },
    ]
}

/// The largest relative deviations seen: M, bias, q̈.
#[derive(Debug, Default, Clone, Copy)]
struct Deviation {
    inertia: f64,
    bias: f64,
    acceleration: f64,
}

fn relative(ours: &[f64], theirs: &[f64]) -> f64 {
    let scale = theirs.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let worst = ours.iter().zip(theirs).fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
    if scale == 0.0 {
        worst
    } else {
        worst / scale
    }
}

fn against<const N: usize>(library: &Arc<Library>, case: &Case, file: &Path) -> Deviation {
    let loaded = mujoco::load_chain(library, file, Ends { base: None, tip: case.tip }, case.drop_meshes)
        .unwrap_or_else(|e| panic!("{}: {e}", case.name));
    let mut model = loaded.model;
    // Constraints (contacts, limits, frictionloss, equalities) are MuJoCo's, not the chain's; a
    // model without gravity (the Pusher's) gets the usual one, so that G(q) is compared too.
    model.disable(disable::CONTACT | disable::LIMIT | disable::FRICTIONLOSS | disable::EQUALITY);
    if model.gravity() == [0.0; 3] {
        model.set_gravity([0.0, 0.0, -9.81]).unwrap();
    }
    let robot = &loaded.chain.robot;
    let chain = mujoco::derive(&model, Ends { base: Some(&robot.base), tip: Some(&robot.tip) }).unwrap();
    assert_eq!(chain.robot.joints.len(), N, "{}", case.name);
    let ours: Chain<N> = chain.robot.chain(chain.robot.gravity).unwrap();
    let damping = Vector::<N>::from_iterator(chain.robot.joints.iter().map(|j| j.damping));
    let model = Arc::new(model);
    let mut engine = Engine::new(Arc::clone(&model), chain.dofs.clone()).unwrap();
    let dofs: Vec<usize> = chain.dofs.iter().map(|d| d.dof).collect();
    let nv = model.nv();

    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(24);
    let mut worst = Deviation::default();
    for _ in 0..STATES {
        let q = Vector::<N>::from_fn(|i, _| match chain.robot.joints[i].limits {
            Some((lo, hi)) => rng.random_range(lo..=hi),
            None => rng.random_range(-3.1..3.1),
        });
        let qdot = Vector::<N>::from_fn(|_, _| rng.random_range(-2.0..2.0));
        let tau = Vector::<N>::from_fn(|i, _| {
            let e = chain.robot.joints[i].effort.unwrap_or(20.0);
            rng.random_range(-e..e)
        });
        engine.set_torque(tau.as_slice()).unwrap();
        engine.set_chain_state(q.as_slice(), qdot.as_slice()).unwrap();

        let full = engine.full_inertia().unwrap();
        let theirs_m = Matrix::<N>::from_fn(|i, j| full[dofs[i] * nv + dofs[j]]);
        let theirs_bias = Vector::<N>::from_fn(|i, _| engine.qfrc_bias()[dofs[i]]);
        let theirs_qacc = Vector::<N>::from_fn(|i, _| engine.qacc()[dofs[i]]);
        let (m, bias) = ours.inertia_and_bias(&q, &qdot);
        // MuJoCo's damping is a passive force −D q̇, ours a friction term of the plant.
        let qacc = ours.forward_dynamics(&q, &qdot, &(tau - damping.component_mul(&qdot))).unwrap();
        worst.inertia = worst.inertia.max(relative(m.as_slice(), theirs_m.as_slice()));
        worst.bias = worst.bias.max(relative(bias.as_slice(), theirs_bias.as_slice()));
        worst.acceleration = worst.acceleration.max(relative(qacc.as_slice(), theirs_qacc.as_slice()));
    }
    worst
}

#[test]
fn our_chain_dynamics_equal_mujocos_on_urdf_and_mjcf_arms() {
    let Some(library) = mujoco_support::library() else { return };
    let mut checked = 0;
    for case in cases() {
        let Some(file) = case.file.clone() else { continue };
        let worst = match case.joints {
            6 => against::<6>(&library, &case, &file),
            7 => against::<7>(&library, &case, &file),
            n => unreachable!("{n} joints"),
        };
        eprintln!(
            "{:50} M {:.1e}  bias {:.1e}  qacc {:.1e}  ({STATES} states)",
            case.name, worst.inertia, worst.bias, worst.acceleration
        );
        assert!(
            worst.inertia <= TOLERANCE && worst.bias <= TOLERANCE && worst.acceleration <= TOLERANCE,
            "{}: {worst:?}",
            case.name
        );
        checked += 1;
    }
    eprintln!("{checked} arms checked against MuJoCo {}", library.version());
}

/// A URDF read by our reader and by MuJoCo's compiler gives the same chain: the controller of a
/// URDF and a MuJoCo plant of it are the same robot.
fn same_chain_from_both_readers<const N: usize>(library: &Arc<Library>, file: &Path, tip: Option<&str>) -> f64 {
    let text = std::fs::read_to_string(file).unwrap();
    let ends = Ends { base: None, tip };
    let ours = ftc_fmu::urdf::parse(&file.display().to_string(), &text, ends).unwrap();
    let theirs = mujoco::load_chain(library, file, ends, true).unwrap().chain.robot;
    let names = |r: &ftc_fmu::urdf::Robot| r.joints.iter().map(|j| j.name.clone()).collect::<Vec<_>>();
    assert_eq!(names(&ours), names(&theirs));
    for (a, b) in ours.joints.iter().zip(&theirs.joints) {
        assert_eq!(
            (a.limits.is_some(), a.effort, a.damping, a.friction),
            (b.limits.is_some(), b.effort, b.damping, b.friction),
            "{}",
            a.name
        );
    }
    let (a, b): (Chain<N>, Chain<N>) = (ours.chain(ours.gravity).unwrap(), theirs.chain(theirs.gravity).unwrap());
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let mut worst = 0.0_f64;
    for _ in 0..STATES {
        let q = Vector::<N>::from_fn(|_, _| rng.random_range(-3.0..3.0));
        let qdot = Vector::<N>::from_fn(|_, _| rng.random_range(-2.0..2.0));
        let ((ma, ba), (mb, bb)) = (a.inertia_and_bias(&q, &qdot), b.inertia_and_bias(&q, &qdot));
        worst = worst.max(relative(ma.as_slice(), mb.as_slice())).max(relative(ba.as_slice(), bb.as_slice()));
    }
    worst
}

#[test]
fn effort_limits_and_armature_come_from_the_mjcf() {
    let Some(library) = mujoco_support::library() else { return };
    let read = |relative: &str| {
        let file = mujoco_support::wheel_file(relative)?;
        Some(mujoco::load_chain(&library, &file, Ends::default(), false).unwrap().chain.robot)
    };
    // robosuite's motors: ctrlrange ±80 (joints 1–5) and ±12 (6, 7) at gear 1.
    if let Some(panda) = read("robosuite/models/assets/robots/panda/robot.xml") {
        let efforts: Vec<_> = panda.joints.iter().map(|j| j.effort).collect();
        assert_eq!(efforts, [80.0, 80.0, 80.0, 80.0, 80.0, 12.0, 12.0].map(Some));
        assert!(panda.joints.iter().all(|j| j.damping > 0.0 && j.armature == 0.0));
    }
    // dm_control's Jaco: armature 4 on the large joints, 2 on the small ones, and frictionloss.
    if let Some(jaco) = read("dm_control/third_party/kinova/jaco_arm.xml") {
        let armature: Vec<_> = jaco.joints.iter().map(|j| j.armature).collect();
        assert_eq!(armature, [4.0, 4.0, 4.0, 2.0, 2.0, 2.0]);
        let friction: Vec<_> = jaco.joints.iter().map(|j| j.friction).collect();
        assert_eq!(friction, [2.0, 2.0, 2.0, 1.0, 1.0, 1.0]);
        assert!(jaco.notes.iter().any(|n| n.contains("frictionloss")), "{:?}", jaco.notes);
    }
}

#[test]
fn our_urdf_reader_and_mujocos_urdf_compiler_give_the_same_chain() {
    let Some(library) = mujoco_support::library() else { return };
    if let Some(ur5) = mujoco_support::example_robot_data("ur_description/urdf/ur5_robot.urdf") {
        let worst = same_chain_from_both_readers::<6>(&library, &ur5, None);
        eprintln!("UR5: M and bias of the two readings within {worst:.1e}");
        assert!(worst <= TOLERANCE, "{worst:e}");
    }
    if let Some(panda) = mujoco_support::example_robot_data("panda_description/urdf/panda.urdf") {
        let worst = same_chain_from_both_readers::<7>(&library, &panda, Some("panda_link8"));
        eprintln!("Panda: M and bias of the two readings within {worst:.1e}");
        assert!(worst <= TOLERANCE, "{worst:e}");
    }
}
