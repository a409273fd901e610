//! Our plant (src/core/plant.rs: RK4, or the exponential step where there is damping) against
//! MuJoCo stepping the same chain in free swing (no torque, gravity, no contact, limit or friction
//! constraint) at MuJoCo's timestep, with its RK4 and its implicit integrators: without damping,
//! then with the model's. The deviation is the largest |q_ours − q_MuJoCo| over the swing; each
//! is also measured against the truth (our plant at a sixteenth of the timestep), so that the
//! bound says whose error it is. The bounds asserted are the ones measured here (MuJoCo 4.2.0),
//! rounded up to the next power of ten.

mod mujoco_support;

use ftc_fmu::core::manipulator::Vector;
use ftc_fmu::core::plant::{ArmState, Plant};
use ftc_fmu::core::uncertainty::{JointFault, JointUncertainty};
use ftc_fmu::mujoco::{self, disable, Engine, Integrator};
use ftc_fmu::urdf::Ends;
use std::path::Path;
use std::sync::Arc;

const SECONDS: f64 = 1.0;

#[derive(Clone, Copy)]
enum Bound {
    Rad(f64),
    OfSwing(f64),
}

#[derive(Clone, Copy, PartialEq)]
enum Damping {
    Off,
    Model,
}

/// The largest deviation of MuJoCo from our plant, of MuJoCo from the truth, of our plant from
/// the truth, and the largest excursion of the swing, in rad.
fn swing<const N: usize>(
    file: &Path,
    tip: Option<&str>,
    drop_meshes: bool,
    integrator: Integrator,
    damping: Damping,
) -> (f64, f64, f64, f64) {
    let library = mujoco_support::library().expect("checked by the caller");
    let loaded = mujoco::load_chain(&library, file, Ends { base: None, tip }, drop_meshes).unwrap();
    let mut model = loaded.model;
    let mut off = disable::CONTACT | disable::LIMIT | disable::FRICTIONLOSS | disable::EQUALITY;
    if damping == Damping::Off {
        off |= disable::DAMPER;
    }
    model.disable(off);
    model.set_integrator(integrator);
    let h = model.timestep();
    assert_eq!(h, 0.002, "the bounds are for MuJoCo's default timestep");
    let robot = &loaded.chain.robot;
    let chain = robot.chain::<N>(robot.gravity).unwrap();
    let viscous = match damping {
        Damping::Off => Vector::<N>::zeros(),
        Damping::Model => Vector::<N>::from_iterator(robot.joints.iter().map(|j| j.damping)),
    };
    let uncertainty = JointUncertainty { viscous, coulomb: Vector::<N>::zeros(), fault: JointFault::None };
    let plant = Plant { arm: chain, uncertainty, max_substep: h };
    let truth = Plant { max_substep: h / 16.0, ..plant };
    // From a pose away from the limits and singularities, at rest.
    let q0 = Vector::<N>::from_fn(|i, _| match robot.joints[i].limits {
        Some((lo, hi)) => 0.5 * (lo + hi) + 0.3 * (hi - lo) * (0.7 * i as f64 + 0.4).sin(),
        None => 0.6 * (0.7 * i as f64 + 0.4).sin(),
    });
    let mut engine = Engine::new(Arc::new(model), loaded.chain.dofs.clone()).unwrap();
    engine.set_chain_state(q0.as_slice(), &[0.0; N]).unwrap();
    let (mut ours, mut exact) =
        (ArmState { q: q0, qdot: Vector::<N>::zeros() }, ArmState { q: q0, qdot: Vector::<N>::zeros() });
    let zero = Vector::<N>::zeros();
    let mut q = [0.0; N];
    let (mut apart, mut mujoco_error, mut our_error, mut travel) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
    let steps = (SECONDS / h).round() as usize;
    for k in 0..steps {
        // Nothing depends on time (no fault): each step from t = 0, so that (t + h) − t is h
        // exactly and our plant takes one substep of h, as MuJoCo does.
        let _ = k;
        ours = plant.advance(0.0, h, &ours, &zero).unwrap();
        exact = truth.advance(0.0, h, &exact, &zero).unwrap();
        engine.step(&[0.0; N], 1).unwrap();
        engine.q(&mut q);
        let theirs = Vector::<N>::from_column_slice(&q);
        apart = apart.max((theirs - ours.q).abs().max());
        mujoco_error = mujoco_error.max((theirs - exact.q).abs().max());
        our_error = our_error.max((ours.q - exact.q).abs().max());
        travel = travel.max((exact.q - q0).abs().max());
    }
    (apart, mujoco_error, our_error, travel)
}

#[test]
fn our_plant_and_mujoco_agree_in_free_swing_within_what_mujocos_integrator_allows() {
    let Some(_) = mujoco_support::library() else { return };
    // Each at its model's timestep: 2 ms (MuJoCo's default) for all three.
    let arms = [
        ("UR5 (URDF)", mujoco_support::example_robot_data("ur_description/urdf/ur5_robot.urdf"), None, true),
        ("robosuite Panda", mujoco_support::wheel_file("robosuite/models/assets/robots/panda/robot.xml"), None, false),
        ("dm_control Jaco", mujoco_support::wheel_file("dm_control/third_party/kinova/jaco_arm.xml"), None, false),
    ];
    // (integrator, damping, bound on |q_ours − q_MuJoCo| in rad, or as a share of the swing).
    // RK4 is RK4 on the same dynamics: only rounding parts them (1.6e-14 rad measured). With
    // damping our plant takes its exponential step, MuJoCo RK4: both within 6e-9 of the truth
    // (7.1e-9 apart measured). MuJoCo's implicit integrators are first order: 1.1 %, 2.6 % and
    // 0.2 % of the swing apart (0.12, 0.11, 1.5e-3 rad), all of it MuJoCo's error.
    let runs = [
        (Integrator::Rk4, Damping::Off, Bound::Rad(1e-13)),
        (Integrator::Rk4, Damping::Model, Bound::Rad(1e-8)),
        (Integrator::Implicit, Damping::Off, Bound::OfSwing(0.05)),
        (Integrator::Implicit, Damping::Model, Bound::OfSwing(0.05)),
        (Integrator::ImplicitFast, Damping::Model, Bound::OfSwing(0.05)),
    ];
    for (name, file, tip, drop_meshes) in arms {
        let Some(file) = file else { continue };
        for (integrator, damping, bound) in runs {
            let (apart, mujoco_error, our_error, travel) = match name {
                "UR5 (URDF)" | "dm_control Jaco" => swing::<6>(&file, tip, drop_meshes, integrator, damping),
                _ => swing::<7>(&file, tip, drop_meshes, integrator, damping),
            };
            let damped = if damping == Damping::Off { "undamped" } else { "damped" };
            eprintln!(
                "{name:16} {integrator:?} {damped:9}: |ours - MuJoCo| {apart:.1e} rad; from the truth: MuJoCo {mujoco_error:.1e}, ours {our_error:.1e} (swing {travel:.2} rad, {SECONDS} s)"
            );
            let bound = match bound {
                Bound::Rad(rad) => rad,
                Bound::OfSwing(share) => share * travel,
            };
            assert!(apart <= bound, "{name} {integrator:?} {damped}: {apart:e} > {bound:e}");
        }
    }
}
