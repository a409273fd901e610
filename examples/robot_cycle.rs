//! The UR5's controller and plant: one core step beside one FMU cycle through the C ABI (the
//! robot FMU, in process, its resources written from the URDF), as bench/robot_cycle.py reports.
//!
//! `cargo run --release --example robot_cycle -- ur5_robot.urdf [TIP]` prints one JSON line:
//! the median ns per controller / plant core step and FMU cycle, and their ratios.

#[path = "../tests/host/mod.rs"]
mod host;

use fmi_sys::fmi2::*;
use ftc_fmu::core::chain::Chain;
use ftc_fmu::core::control::{ControlLaw, Controller, LowPass, Sampling, TrackingGains};
use ftc_fmu::core::eso::{EsoGains, EsoState};
use ftc_fmu::core::friction::NominalFriction;
use ftc_fmu::core::plant::{ArmState, Plant};
use ftc_fmu::core::trajectory::Reference;
use ftc_fmu::core::uncertainty::{JointFault, JointUncertainty};
use ftc_fmu::core::{Manipulator, Vector};
use ftc_fmu::fmi2::*;
use ftc_fmu::models::plant::MAX_SUBSTEP;
use ftc_fmu::models::robot::{self, RobotSpec, Role};
use std::ffi::CString;
use std::hint::black_box;
use std::time::Instant;

const N: usize = 6;
const H: f64 = 1e-3;
const STEPS: usize = 20_000;
const REPEATS: usize = 7;

fn median_ns(mut f: impl FnMut()) -> f64 {
    let mut times: Vec<f64> = (0..REPEATS)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..STEPS {
                f();
            }
            start.elapsed().as_nanos() as f64 / STEPS as f64
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[REPEATS / 2]
}

fn reference(t: f64, q0: &Vector<N>) -> Reference<N> {
    let w = 2.0 * std::f64::consts::PI / 4.0;
    let s = Vector::<N>::from_fn(|i, _| (w * t + 0.7 * i as f64).sin());
    let c = Vector::<N>::from_fn(|i, _| (w * t + 0.7 * i as f64).cos());
    Reference { position: q0 + s * 0.3, velocity: c * (0.3 * w), acceleration: s * (-0.3 * w * w) }
}

fn instantiate(guid: &str, name: &str, resources: &str, callbacks: &fmi2CallbackFunctions) -> fmi2Component {
    let (guid, name, resources) =
        (CString::new(guid).unwrap(), CString::new(name).unwrap(), CString::new(resources).unwrap());
    let c = unsafe {
        fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), resources.as_ptr(), callbacks, 0, 0)
    };
    assert!(!c.is_null(), "instantiation refused");
    c
}

fn vrs(d: &ftc_fmu::fmu::description::ModelDescription, names: &[String]) -> Vec<u32> {
    names
        .iter()
        .map(|n| d.scalars.iter().find(|v| v.name == *n).unwrap_or_else(|| panic!("{n}")).value_reference)
        .collect()
}

fn names(base: &str) -> Vec<String> {
    (1..=N).map(|i| format!("{base}[{i}]")).collect()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let path = args.get(1).expect("usage: robot_cycle URDF [TIP]");
    let text = std::fs::read_to_string(path).unwrap();
    let spec = RobotSpec::new("ur5_robot.urdf", &text, Some("UR5"), args.get(2).map(String::as_str)).unwrap();
    let chain: Chain<N> = spec.robot.chain::<N>(nalgebra::Vector3::new(0.0, 0.0, -9.81)).expect("a 6-joint arm");
    let q0 = Vector::<N>::from_column_slice(&[0.0, -1.2, 1.2, -1.5, -1.5, 0.0]);

    // The FMU's resources folder, as an importer unzips it.
    let dir = std::env::temp_dir().join(format!("robot_cycle_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(robot::URDF_RESOURCE), &spec.urdf).unwrap();
    std::fs::write(dir.join(robot::SETTINGS_RESOURCE), spec.settings()).unwrap();
    let uri = format!("file://{}", dir.display());
    let callbacks = host::fmi2::callbacks();

    // Controller: the paper's gains (the FMU's defaults), proposed law, on the URDF's chain.
    let core = black_box(Controller {
        arm: chain,
        law: ControlLaw::Proposed,
        tracking: TrackingGains { kp: 500.0, kv: 200.0 },
        observer: EsoGains::from_gammas([8.0, 28.0, 7.0], 0.01).unwrap(),
        filter_time_constant: 0.0,
        torque_limit: None,
        friction: NominalFriction::none(),
        sampling: Sampling::euler(H),
    });
    let measured = |k: usize| reference((k % 4096) as f64 * H, &q0).position.add_scalar(1e-4);
    let (mut eso, mut t, mut k) = (EsoState::start(&q0), 0.0, 0usize);
    let controller_core = median_ns(|| {
        let q = measured(k);
        let command = core.command(&eso, &q, &reference(t, &q0), &LowPass::start()).unwrap();
        eso = core.observe(&eso, &q, black_box(&command), H);
        t += H;
        k += 1;
        black_box(&eso);
    });
    let d = &robot::interface(Role::Controller, &spec).description;
    let c = instantiate(&d.guid, "bench-controller", &uri, &callbacks);
    let (vr_q, vr_tau) = (vrs(d, &names("q")), vrs(d, &names("tau")));
    let vr_ref: Vec<u32> = ["q_ref", "qdot_ref", "qddot_ref"].iter().flat_map(|b| vrs(d, &names(b))).collect();
    let reference_vr = vrs(d, &["reference".to_string()]);
    unsafe {
        fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
        fmi2SetInteger(c, reference_vr.as_ptr(), 1, [2].as_ptr());
        fmi2EnterInitializationMode(c);
        fmi2SetReal(c, vr_q.as_ptr(), N, q0.as_ptr());
        fmi2ExitInitializationMode(c);
    }
    // A master hands over q and the reference in one fmi2SetReal (the law is evaluated once,
    // for the outputs the set makes current), or in two (then twice): both are measured.
    let vr_inputs: Vec<u32> = vr_q.iter().chain(&vr_ref).copied().collect();
    let cycle = |one_call: bool| {
        let (mut t, mut k, mut tau) = (0.0, 0usize, [0.0; N]);
        unsafe { fmi2Reset(c) };
        unsafe {
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
            fmi2SetInteger(c, reference_vr.as_ptr(), 1, [2].as_ptr());
            fmi2EnterInitializationMode(c);
            fmi2SetReal(c, vr_q.as_ptr(), N, q0.as_ptr());
            fmi2ExitInitializationMode(c);
        }
        median_ns(|| unsafe {
            let q = measured(k);
            let r = reference(t, &q0);
            let mut inputs = [0.0; 4 * N];
            inputs[..N].copy_from_slice(q.as_slice());
            inputs[N..2 * N].copy_from_slice(r.position.as_slice());
            inputs[2 * N..3 * N].copy_from_slice(r.velocity.as_slice());
            inputs[3 * N..].copy_from_slice(r.acceleration.as_slice());
            if one_call {
                fmi2SetReal(c, vr_inputs.as_ptr(), 4 * N, inputs.as_ptr());
            } else {
                fmi2SetReal(c, vr_q.as_ptr(), N, inputs.as_ptr());
                fmi2SetReal(c, vr_ref.as_ptr(), 3 * N, inputs[N..].as_ptr());
            }
            fmi2GetReal(c, vr_tau.as_ptr(), N, tau.as_mut_ptr());
            assert_eq!(fmi2DoStep(c, t, H, 1), fmi2Status_fmi2OK);
            t += H;
            k += 1;
            black_box(&tau);
        })
    };
    let controller_fmu = cycle(true);
    let controller_fmu_two_sets = cycle(false);
    unsafe { fmi2FreeInstance(c) };

    // Plant: the URDF's chain, no friction (the UR5's URDF gives none), no fault; a PD + gravity
    // torque on the state read back, the same on both sides.
    let plant = black_box(Plant {
        arm: chain,
        uncertainty: JointUncertainty {
            viscous: Vector::<N>::zeros(),
            coulomb: Vector::<N>::zeros(),
            fault: JointFault::None,
        },
        max_substep: MAX_SUBSTEP,
    });
    let pd = |t: f64, q: &Vector<N>, qdot: &Vector<N>| {
        let r = reference(t, &q0);
        chain.gravity(q) + (r.position - q) * 50.0 + (r.velocity - qdot) * 10.0
    };
    let (mut x, mut t) = (ArmState { q: q0, qdot: Vector::<N>::zeros() }, 0.0);
    let plant_core = median_ns(|| {
        let tau = pd(t, &x.q, &x.qdot);
        x = plant.advance(t, H, &x, &tau).unwrap();
        t += H;
        black_box(&x);
    });
    let d = &robot::interface(Role::Plant, &spec).description;
    let p = instantiate(&d.guid, "bench-plant", &uri, &callbacks);
    let vr_tau = vrs(d, &names("tau"));
    let vr_out: Vec<u32> = vrs(d, &names("q")).into_iter().chain(vrs(d, &names("qdot"))).collect();
    let vr_q0 = vrs(d, &names("q0"));
    unsafe {
        fmi2SetupExperiment(p, 0, 0.0, 0.0, 0, 0.0);
        fmi2SetReal(p, vr_q0.as_ptr(), N, q0.as_ptr());
        fmi2EnterInitializationMode(p);
        fmi2ExitInitializationMode(p);
    }
    let (mut t, mut y) = (0.0, [0.0; 2 * N]);
    unsafe { fmi2GetReal(p, vr_out.as_ptr(), 2 * N, y.as_mut_ptr()) };
    let plant_fmu = median_ns(|| unsafe {
        let tau = pd(t, &Vector::<N>::from_column_slice(&y[..N]), &Vector::<N>::from_column_slice(&y[N..]));
        fmi2SetReal(p, vr_tau.as_ptr(), N, tau.as_ptr());
        assert_eq!(fmi2DoStep(p, t, H, 1), fmi2Status_fmi2OK);
        fmi2GetReal(p, vr_out.as_ptr(), 2 * N, y.as_mut_ptr());
        t += H;
        black_box(&y);
    });
    unsafe { fmi2FreeInstance(p) };
    let _ = std::fs::remove_dir_all(&dir);
    println!(
        "{{\"robot\": \"UR5\", \"controller_core_ns\": {controller_core:.1}, \"controller_fmu_ns\": {controller_fmu:.1}, \"controller_ratio\": {:.3}, \
         \"controller_fmu_two_sets_ns\": {controller_fmu_two_sets:.1}, \"controller_two_sets_ratio\": {:.3}, \
         \"plant_core_ns\": {plant_core:.1}, \"plant_fmu_ns\": {plant_fmu:.1}, \"plant_ratio\": {:.3}}}",
        controller_fmu / controller_core,
        controller_fmu_two_sets / controller_core,
        plant_fmu / plant_core
    );
}
