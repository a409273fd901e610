//! The paper's controller FMU cycle through the C ABI, run long enough to profile:
//! `valgrind --tool=callgrind target/release/examples/paper_cycle`.

use fmi_sys::fmi2::*;
use ftc_fmu::fmi2::*;
use ftc_fmu::fmu::model::FixedModel;
use ftc_fmu::models::controller::ArmController;
use std::ffi::CString;
use std::hint::black_box;

fn main() {
    let steps: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(200_000);
    let callbacks = fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let d = ArmController::description();
    let (name, guid) = (CString::new("profile").unwrap(), CString::new(d.guid.as_str()).unwrap());
    let c = unsafe {
        fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &callbacks, 0, 0)
    };
    let vr = |n: &str| d.scalar_named(n).unwrap().value_reference;
    let (q, tau) = ([vr("q[1]"), vr("q[2]")], [vr("tau[1]"), vr("tau[2]")]);
    unsafe {
        fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(c);
        fmi2ExitInitializationMode(c);
        let (mut t, mut out) = (0.0, [0.0; 2]);
        let start = std::time::Instant::now();
        for k in 0..steps {
            let x = [0.1 * (k as f64 * 1e-3).sin(), -0.05];
            fmi2SetReal(c, q.as_ptr(), 2, x.as_ptr());
            fmi2GetReal(c, tau.as_ptr(), 2, out.as_mut_ptr());
            fmi2DoStep(c, t, 1e-3, 1);
            t += 1e-3;
            black_box(&out);
        }
        println!("{:.1} ns per cycle", start.elapsed().as_nanos() as f64 / steps as f64);
        fmi2FreeInstance(c);
    }
}
