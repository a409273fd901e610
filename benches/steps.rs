//! Each step of the core beside the same step through the FMU's C ABI, in one run, and the
//! paper's 30 s closed loop on the core. `bash scripts/bench.sh` turns the medians into
//! bench/RESULTS.md.

#[path = "../tests/host/mod.rs"]
mod host;

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use fmi_sys::fmi2::*;
use ftc_fmu::core::arm2::TwoLinkArm;
use ftc_fmu::core::chain::Chain;
use ftc_fmu::core::closed_loop;
use ftc_fmu::core::control::{ControlLaw, Controller, LowPass};
use ftc_fmu::core::eso::EsoState;
use ftc_fmu::core::plant::{ArmState, Plant};
use ftc_fmu::core::trajectory::{PaperTrajectory, Trajectory};
use ftc_fmu::core::uncertainty::{JointFault, JointUncertainty, PaperFault, PaperUncertainty, Uncertainty};
use ftc_fmu::core::{Manipulator, Vector};
use ftc_fmu::fmi2::*;
use ftc_fmu::fmu::model::FixedModel;
use ftc_fmu::models::controller::ArmController;
use ftc_fmu::models::plant::{ArmPlant, MAX_SUBSTEP};
use host::fmi2::callbacks;
use std::ffi::CString;
use std::path::PathBuf;

const H: f64 = 1e-3;

fn controller_core() -> Controller<2, TwoLinkArm> {
    Controller::paper(ControlLaw::Proposed)
}

fn plant_core() -> Plant<2, TwoLinkArm, PaperUncertainty> {
    Plant { arm: TwoLinkArm::PAPER, uncertainty: PaperUncertainty::new(PaperFault::ABRUPT), max_substep: MAX_SUBSTEP }
}

/// Measured positions near the trajectory (so the observer stays in its working range),
/// precomputed: neither side of a comparison pays for them, nor shares their trigonometry with
/// the reference the controller evaluates.
struct Measurements(Vec<Vector<2>>);

impl Measurements {
    fn new() -> Self {
        Measurements(
            (0..4096).map(|k| PaperTrajectory.at(k as f64 * H).position + Vector::<2>::new(1e-4, -1e-4)).collect(),
        )
    }
    fn at(&self, k: usize) -> Vector<2> {
        self.0[k % self.0.len()]
    }
}

/// A stabilising torque on the true state, the same on both sides of a plant comparison.
fn pd(arm: &TwoLinkArm, t: f64, q: &Vector<2>, qdot: &Vector<2>) -> Vector<2> {
    let r = PaperTrajectory.at(t);
    arm.gravity(q) + (r.position - q) * 400.0 + (r.velocity - qdot) * 40.0
}

fn instantiate(guid: &str, name: &str, callbacks: &fmi2CallbackFunctions) -> fmi2Component {
    let (guid, name) = (CString::new(guid).unwrap(), CString::new(name).unwrap());
    unsafe {
        let c =
            fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), callbacks, 0, 0);
        assert!(!c.is_null());
        fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(c);
        fmi2ExitInitializationMode(c);
        c
    }
}

fn vr(d: &ftc_fmu::fmu::description::ModelDescription, names: &[&str]) -> Vec<u32> {
    names.iter().map(|n| d.scalars.iter().find(|v| v.name == *n).unwrap().value_reference).collect()
}

/// The core step's arithmetic for the paper's arm written out by hand: scalars, no traits, no
/// nalgebra, the parameters read at run time as the core's are. Same operations in the same
/// order as the core (the 2×2 Cholesky factorisation and solve of `Cholesky::solve`, the bias
/// as C(q, q̇) q̇ + G(q)), so that both give the same bits — checked before they are timed — and
/// the ratio core / plain is the cost of the abstractions alone.
mod plain {
    use super::*;

    #[derive(Clone, Copy)]
    pub struct Observer {
        pub position: [f64; 2],
        pub velocity: [f64; 2],
        pub unknown_input: [f64; 2],
    }

    /// √x where x > 0, as a Cholesky pivot must be.
    fn positive_sqrt(x: f64) -> Option<f64> {
        (x > 0.0).then(|| x.sqrt())
    }

    /// Law (eq. 16, no filter, no torque limit) and one forward-Euler step of the ESO (eq. 5):
    /// the torque, and the observer at the next sample; `None` where M(x1) is not positive definite.
    #[inline(never)]
    pub fn step(
        c: &Controller<2, TwoLinkArm>,
        eso: &Observer,
        q: [f64; 2],
        t: f64,
        h: f64,
    ) -> Option<([f64; 2], Observer)> {
        let TwoLinkArm { m1, m2, l1, r1, r2, i1, i2, g, .. } = c.arm;
        let (kp, kv) = (c.tracking.kp, c.tracking.kv);
        let (a1, a2, a3) = (c.observer.a1, c.observer.a2, c.observer.a3);
        // The paper's reference (PaperTrajectory).
        let (w1, w2) = (std::f64::consts::PI / 6.0, std::f64::consts::PI / 7.0);
        let (s1, c1) = (w1 * t).sin_cos();
        let (s2, c2) = (w2 * t + std::f64::consts::PI / 2.0).sin_cos();
        let xd = [1.15 * c1 - 1.0, 1.1 * s2 - 1.0];
        let vd = [-1.15 * w1 * s1, 1.1 * w2 * c2];
        let ad = [-1.15 * w1 * w1 * c1, -1.1 * w2 * w2 * s2];
        // The arm at x1: one sine and three cosines.
        let (sq2, cq2) = q[1].sin_cos();
        let m11 = m1 * r1 * r1 + m2 * (l1 * l1 + r2 * r2 + 2.0 * l1 * r2 * cq2) + i1 + i2;
        let m12 = m2 * r2 * r2 + m2 * l1 * r2 * cq2 + i2;
        let m22 = m2 * r2 * r2 + i2;
        // Cholesky factor of M, lower triangle, refused where M is not positive definite.
        let l11 = positive_sqrt(m11)?;
        let l21 = m12 / l11;
        let l22 = positive_sqrt(m22 - l21 * l21)?;
        let (cq1, cq12) = (q[0].cos(), (q[0] + q[1]).cos());
        let hc = m2 * l1 * r2 * sq2;
        let v = eso.velocity;
        let coriolis = [-hc * v[1] * v[0] + -hc * (v[0] + v[1]) * v[1], hc * v[0] * v[0] + 0.0 * v[1]];
        let gravity = [m1 * g * r1 * cq1 + m2 * g * (l1 * cq1 + r2 * cq12), m2 * g * r2 * cq12];
        let bias = [coriolis[0] + gravity[0], coriolis[1] + gravity[1]];
        let mut tau = [0.0; 2];
        let mut innovation = [0.0; 2];
        let mut outer = [0.0; 2];
        for i in 0..2 {
            let (z1, z2) = (q[i] - xd[i], v[i] - vd[i]);
            innovation[i] = q[i] - eso.position[i];
            let compensation = innovation[i] * a2 + eso.unknown_input[i];
            outer[i] = ad[i] - z2 * kv - z1 * kp - compensation;
        }
        tau[0] = m11 * outer[0] + m12 * outer[1] + bias[0];
        tau[1] = m12 * outer[0] + m22 * outer[1] + bias[1];
        // M⁻¹ (τ − bias): forward, then backward substitution.
        let b = [tau[0] - bias[0], tau[1] - bias[1]];
        let y0 = b[0] / l11;
        let y1 = (b[1] - y0 * l21) / l22;
        let x1 = y1 / l22;
        let x0 = (y0 - (0.0 + l21 * x1)) / l11;
        let rigid = [x0, x1];
        let mut next = *eso;
        for i in 0..2 {
            let e = innovation[i];
            next.position[i] = eso.position[i] + (e * a1 + v[i]) * h;
            next.velocity[i] = v[i] + (rigid[i] + e * a2 + eso.unknown_input[i]) * h;
            next.unknown_input[i] = eso.unknown_input[i] + e * a3 * h;
        }
        Some((tau, next))
    }
}

/// The plain step gives the core's bits, on the benchmark's own measurements.
fn check_plain_equals_core(core: &Controller<2, TwoLinkArm>, measurements: &Measurements) {
    let mut eso = EsoState::start(&measurements.at(0));
    let mut plain_eso = plain::Observer { position: eso.position.into(), velocity: [0.0; 2], unknown_input: [0.0; 2] };
    for k in 0..8192 {
        let (q, t) = (measurements.at(k), k as f64 * H);
        let command = core.command(&eso, &q, &PaperTrajectory.at(t), &LowPass::start()).unwrap();
        eso = core.observe(&eso, &q, &command, H);
        let (tau, next) = plain::step(core, &plain_eso, q.into(), t, H).unwrap();
        plain_eso = next;
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(command.torque.as_slice()), bits(&tau), "torque at sample {k}");
        for (ours, theirs) in [
            (eso.position, plain_eso.position),
            (eso.velocity, plain_eso.velocity),
            (eso.unknown_input, plain_eso.unknown_input),
        ] {
            assert_eq!(bits(ours.as_slice()), bits(&theirs), "observer at sample {k}");
        }
    }
}

fn controller(c: &mut Criterion) {
    let mut g = c.benchmark_group("controller");
    // Parameters arrive at run time in any real use (the FMU reads them from its store); kept
    // opaque here too, so that the optimiser cannot fold the paper's constants into the core.
    let core = black_box(controller_core());
    let measurements = Measurements::new();
    // Time and state live outside the closures: criterion calls them several times.
    let (mut eso, mut t, mut k) = (EsoState::start(&measurements.at(0)), 0.0, 0);
    g.bench_function("core_step", |b| {
        b.iter(|| {
            let q = measurements.at(k);
            k += 1;
            let command = core.command(&eso, &q, &PaperTrajectory.at(t), &LowPass::start()).unwrap();
            eso = core.observe(&eso, &q, black_box(&command), H);
            t += H;
            black_box(&eso);
        })
    });
    check_plain_equals_core(&core, &measurements);
    let (mut plain_eso, mut t, mut k) =
        (plain::Observer { position: measurements.at(0).into(), velocity: [0.0; 2], unknown_input: [0.0; 2] }, 0.0, 0);
    g.bench_function("plain_step", |b| {
        b.iter(|| {
            let q = measurements.at(k);
            k += 1;
            let (tau, next) = plain::step(&core, &plain_eso, q.into(), t, H).unwrap();
            plain_eso = black_box(next);
            t += H;
            black_box(&tau);
        })
    });
    let callbacks = callbacks();
    let fmu = instantiate(&ArmController::description().guid, "bench-controller", &callbacks);
    let (vr_q, vr_tau) =
        (vr(ArmController::description(), &["q[1]", "q[2]"]), vr(ArmController::description(), &["tau[1]", "tau[2]"]));
    let (mut t, mut tau, mut k) = (0.0, [0.0; 2], 0);
    g.bench_function("fmu_cycle", |b| {
        b.iter(|| unsafe {
            let q = measurements.at(k);
            k += 1;
            fmi2SetReal(fmu, vr_q.as_ptr(), 2, q.as_ptr());
            fmi2GetReal(fmu, vr_tau.as_ptr(), 2, tau.as_mut_ptr());
            assert_eq!(fmi2DoStep(fmu, t, H, 1), fmi2Status_fmi2OK);
            t += H;
            black_box(&tau);
        })
    });
    unsafe { fmi2FreeInstance(fmu) };
    g.finish();
}

fn plant(c: &mut Criterion) {
    let mut g = c.benchmark_group("plant");
    let core = black_box(plant_core());
    let arm = TwoLinkArm::PAPER;
    let (mut x, mut t) = (ArmState { q: Vector::<2>::zeros(), qdot: Vector::<2>::zeros() }, 0.0);
    g.bench_function("core_step", |b| {
        b.iter(|| {
            let tau = pd(&arm, t, &x.q, &x.qdot);
            x = core.advance(t, H, &x, &tau).unwrap();
            t += H;
            black_box(&x);
        })
    });
    let callbacks = callbacks();
    let fmu = instantiate(&ArmPlant::description().guid, "bench-plant", &callbacks);
    unsafe { fmi2Reset(fmu) };
    let fault = vr(ArmPlant::description(), &["fault"]);
    unsafe {
        fmi2SetInteger(fmu, fault.as_ptr(), 1, [2].as_ptr());
        fmi2SetupExperiment(fmu, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(fmu);
        fmi2ExitInitializationMode(fmu);
    }
    let vr_tau = vr(ArmPlant::description(), &["tau[1]", "tau[2]"]);
    let vr_out = vr(ArmPlant::description(), &["q[1]", "q[2]", "qdot[1]", "qdot[2]"]);
    let (mut t, mut y) = (0.0, [0.0; 4]);
    g.bench_function("fmu_cycle", |b| {
        b.iter(|| unsafe {
            let tau = pd(&arm, t, &Vector::<2>::new(y[0], y[1]), &Vector::<2>::new(y[2], y[3]));
            fmi2SetReal(fmu, vr_tau.as_ptr(), 2, tau.as_ptr());
            assert_eq!(fmi2DoStep(fmu, t, H, 1), fmi2Status_fmi2OK);
            fmi2GetReal(fmu, vr_out.as_ptr(), 4, y.as_mut_ptr());
            t += H;
            black_box(&y);
        })
    });
    unsafe { fmi2FreeInstance(fmu) };
    g.finish();
}

/// The plant's integrator before damping was integrated exactly (commit 042c550), as it was:
/// RK4 substeps of at most `max_substep`, split at fault onsets. The baseline of the UR5 step
/// without damping, which must cost no more than 1.2 times this (issue 17); checked to give the
/// same bits as `Plant::advance` before it is timed.
mod rk4_before {
    use super::*;

    fn derivative<const N: usize, A: Manipulator<N>, U: Uncertainty<N>>(
        p: &Plant<N, A, U>,
        t: f64,
        x: &ArmState<N>,
        tau: &Vector<N>,
    ) -> ArmState<N> {
        ArmState { q: x.qdot, qdot: p.acceleration(t, x, tau).unwrap() }
    }

    fn plus<const N: usize>(x: &ArmState<N>, h: f64, d: &ArmState<N>) -> ArmState<N> {
        ArmState { q: x.q + d.q * h, qdot: x.qdot + d.qdot * h }
    }

    pub fn advance<const N: usize, A: Manipulator<N>, U: Uncertainty<N>>(
        p: &Plant<N, A, U>,
        t: f64,
        h: f64,
        x: &ArmState<N>,
        tau: &Vector<N>,
    ) -> ArmState<N> {
        let end = t + h;
        let mut state = *x;
        let mut from = t;
        while from < end {
            let to = p.uncertainty.breakpoints().iter().copied().filter(|&b| b > from && b < end).fold(end, f64::min);
            let substeps = ((to - from) / p.max_substep).ceil().max(1.0);
            let dt = (to - from) / substeps;
            for k in 0..substeps as usize {
                let t = from + dt * k as f64;
                let k1 = derivative(p, t, &state, tau);
                let k2 = derivative(p, t + dt / 2.0, &plus(&state, dt / 2.0, &k1), tau);
                let k3 = derivative(p, t + dt / 2.0, &plus(&state, dt / 2.0, &k2), tau);
                let k4 = derivative(p, t + dt, &plus(&state, dt, &k3), tau);
                state = ArmState {
                    q: state.q + (k1.q + (k2.q + k3.q) * 2.0 + k4.q) * (dt / 6.0),
                    qdot: state.qdot + (k1.qdot + (k2.qdot + k3.qdot) * 2.0 + k4.qdot) * (dt / 6.0),
                };
            }
            from = to;
        }
        state
    }
}

/// example-robot-data's URDFs, installed by scripts/setup.sh beside pinocchio in .venv.
fn robot_chain<const N: usize>(relative: &str) -> Chain<N> {
    let lib = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(".venv/lib");
    let share = "site-packages/cmeel.prefix/share/example-robot-data/robots";
    let dir = std::fs::read_dir(&lib)
        .ok()
        .into_iter()
        .flatten()
        .filter_map(|entry| Some(entry.ok()?.path().join(share)))
        .find(|dir| dir.is_dir())
        .unwrap_or_else(|| {
            panic!("example-robot-data is not under {}: run `source scripts/setup.sh` first", lib.display())
        });
    let file = dir.join(relative);
    let text = std::fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
    let robot =
        ftc_fmu::urdf::parse(&file.to_string_lossy(), &text, ftc_fmu::urdf::Ends { base: None, tip: None }).unwrap();
    robot
        .chain::<N>(nalgebra::Vector3::new(0.0, 0.0, -9.81))
        .unwrap_or_else(|| panic!("{relative} has {} joints, not {N}", robot.joints.len()))
}

/// A PD + gravity torque on the arm's own state towards a slow sine about q0, with the gains of
/// tests/python/test_robot_plant_oracle.py (10 rad/s, damping ratio 0.7, scaled by M_ii(q0)), so
/// that the sampled loop is stable on light wrist links too.
fn pd_law<const N: usize>(arm: &Chain<N>, q0: Vector<N>) -> impl Fn(f64, &ArmState<N>) -> Vector<N> + '_ {
    let scale = arm.inertia(&q0).diagonal();
    move |t: f64, x: &ArmState<N>| {
        let target = q0.add_scalar(0.3 * (t * 1.5).sin());
        arm.gravity(&x.q) + (target - x.q).component_mul(&scale) * 100.0 - x.qdot.component_mul(&scale) * 14.0
    }
}

/// A robot's 1 ms plant step on the core, under `pd_law` on its own state.
fn robot_plant_step<const N: usize>(
    g: &mut criterion::BenchmarkGroup<criterion::measurement::WallTime>,
    name: &str,
    plant: Plant<N, Chain<N>, JointUncertainty<N>>,
    q0: Vector<N>,
    advance: impl Fn(&Plant<N, Chain<N>, JointUncertainty<N>>, f64, &ArmState<N>, &Vector<N>) -> ArmState<N>,
) {
    let plant = black_box(plant);
    let pd = pd_law(&plant.arm, q0);
    let (mut x, mut t) = (ArmState { q: q0, qdot: Vector::<N>::zeros() }, 0.0);
    g.bench_function(name, |b| {
        b.iter(|| {
            let tau = pd(t, &x);
            x = advance(&plant, t, &x, &tau);
            t += H;
            black_box(&x);
        })
    });
}

/// UR5 without damping (its URDF has none): today's step against the RK4 before this change,
/// in one run; xarm7 with its URDF's damping (2 to 10 N·m·s/rad), with and without Coulomb
/// friction, for the cost of the exponential step.
fn robot_plant(c: &mut Criterion) {
    let mut g = c.benchmark_group("robot_plant");
    let ur5 = Plant {
        arm: robot_chain::<6>("ur_description/urdf/ur5_robot.urdf"),
        uncertainty: JointUncertainty {
            viscous: Vector::<6>::zeros(),
            coulomb: Vector::<6>::zeros(),
            fault: JointFault::None,
        },
        max_substep: MAX_SUBSTEP,
    };
    let ur5_q0 = Vector::<6>::from_column_slice(&[0.0, -1.2, 1.2, -1.5, -1.5, 0.0]);
    // Same bits before timing: the undamped path is the old integrator.
    let (mut now, mut before) =
        (ArmState { q: ur5_q0, qdot: Vector::<6>::zeros() }, ArmState { q: ur5_q0, qdot: Vector::<6>::zeros() });
    let pd = pd_law(&ur5.arm, ur5_q0);
    for k in 0..2000 {
        let tau = pd(k as f64 * H, &now);
        now = ur5.advance(k as f64 * H, H, &now, &tau).unwrap();
        before = rk4_before::advance(&ur5, k as f64 * H, H, &before, &tau);
        assert_eq!(now, before, "UR5 step {k}: the undamped plant must be the RK4 it was");
    }
    robot_plant_step(&mut g, "ur5_undamped_core_step", ur5, ur5_q0, |p, t, x, tau| p.advance(t, H, x, tau).unwrap());
    robot_plant_step(&mut g, "ur5_undamped_rk4_before", ur5, ur5_q0, |p, t, x, tau| {
        rk4_before::advance(p, t, H, x, tau)
    });
    let xarm = robot_chain::<7>("xarm_description/urdf/xarm7.urdf");
    let damping = Vector::<7>::from_column_slice(&[10.0, 10.0, 5.0, 5.0, 5.0, 2.0, 2.0]);
    let xarm_q0 = Vector::<7>::from_column_slice(&[0.0, 0.3, 0.0, 0.8, 0.0, 0.5, 0.0]);
    for (name, coulomb) in [("xarm7_damped_core_step", 0.0), ("xarm7_damped_coulomb_core_step", 1.0)] {
        let uncertainty =
            JointUncertainty { viscous: damping, coulomb: Vector::<7>::repeat(coulomb), fault: JointFault::None };
        robot_plant_step(
            &mut g,
            name,
            Plant { arm: xarm, uncertainty, max_substep: MAX_SUBSTEP },
            xarm_q0,
            |p, t, x, tau| p.advance(t, H, x, tau).unwrap(),
        );
    }
    g.finish();
}

fn closed_loop_30s(c: &mut Criterion) {
    let mut g = c.benchmark_group("closed_loop");
    g.sample_size(10);
    let controller = black_box(controller_core());
    for (name, fault) in [("core_30s_case1", PaperFault::INCIPIENT), ("core_30s_case2", PaperFault::ABRUPT)] {
        let plant = black_box(Plant { uncertainty: PaperUncertainty::new(fault), ..plant_core() });
        g.bench_function(name, |b| {
            b.iter(|| {
                black_box(closed_loop::tracking_rmse(&plant, &controller, &PaperTrajectory, H, 30.0, 3.0).unwrap())
            })
        });
    }
    g.finish();
}

criterion_group!(benches, controller, plant, robot_plant, closed_loop_30s);
criterion_main!(benches);
