//! Each step of the core beside the same step through the FMU's C ABI, in one run, and the
//! paper's 30 s closed loop on the core. `bash scripts/bench.sh` turns the medians into
//! bench/RESULTS.md.

#[path = "../tests/common/mod.rs"]
mod common;

use common::callbacks;
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use fmi_sys::fmi2::*;
use ftc_fmu::core::arm2::TwoLinkArm;
use ftc_fmu::core::closed_loop;
use ftc_fmu::core::control::{ControlLaw, Controller, LowPass};
use ftc_fmu::core::eso::EsoState;
use ftc_fmu::core::plant::{ArmState, Plant};
use ftc_fmu::core::trajectory::{PaperTrajectory, Trajectory};
use ftc_fmu::core::uncertainty::{PaperFault, PaperUncertainty};
use ftc_fmu::core::{Manipulator, Vector};
use ftc_fmu::fmi2::*;
use ftc_fmu::models::controller::ArmController;
use ftc_fmu::models::plant::{ArmPlant, MAX_SUBSTEP};
use std::ffi::CString;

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
        Measurements((0..4096).map(|k| PaperTrajectory.at(k as f64 * H).position + Vector::<2>::new(1e-4, -1e-4)).collect())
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
        let c = fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), callbacks, 0, 0);
        assert!(!c.is_null());
        fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(c);
        fmi2ExitInitializationMode(c);
        c
    }
}

fn vr(d: &ftc_fmu::fmu::description::ModelDescription, names: &[&str]) -> Vec<u32> {
    names.iter().map(|n| d.variables.iter().find(|v| v.name == *n).unwrap().value_reference).collect()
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
    let callbacks = callbacks();
    let fmu = instantiate(ArmController::DESCRIPTION.guid, "bench-controller", &callbacks);
    let (vr_q, vr_tau) = (vr(ArmController::DESCRIPTION, &["q[1]", "q[2]"]), vr(ArmController::DESCRIPTION, &["tau[1]", "tau[2]"]));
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
    let fmu = instantiate(ArmPlant::DESCRIPTION.guid, "bench-plant", &callbacks);
    unsafe { fmi2Reset(fmu) };
    let fault = vr(ArmPlant::DESCRIPTION, &["fault"]);
    unsafe {
        fmi2SetInteger(fmu, fault.as_ptr(), 1, [2].as_ptr());
        fmi2SetupExperiment(fmu, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(fmu);
        fmi2ExitInitializationMode(fmu);
    }
    let vr_tau = vr(ArmPlant::DESCRIPTION, &["tau[1]", "tau[2]"]);
    let vr_out = vr(ArmPlant::DESCRIPTION, &["q[1]", "q[2]", "qdot[1]", "qdot[2]"]);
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

fn closed_loop_30s(c: &mut Criterion) {
    let mut g = c.benchmark_group("closed_loop");
    g.sample_size(10);
    let controller = black_box(controller_core());
    for (name, fault) in [("core_30s_case1", PaperFault::INCIPIENT), ("core_30s_case2", PaperFault::ABRUPT)] {
        let plant = black_box(Plant { uncertainty: PaperUncertainty::new(fault), ..plant_core() });
        g.bench_function(name, |b| {
            b.iter(|| black_box(closed_loop::tracking_rmse(&plant, &controller, &PaperTrajectory, H, 30.0, 3.0).unwrap()))
        });
    }
    g.finish();
}

criterion_group!(benches, controller, plant, closed_loop_30s);
criterion_main!(benches);
