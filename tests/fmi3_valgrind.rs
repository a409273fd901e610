//! The FMI 3.0 life cycle under valgrind memcheck, as tests/valgrind.rs does for FMI 2.0: no leak,
//! no invalid access over 1000 instantiate/free cycles of each FMU with array gets and sets,
//! steps, FMU-state copies, serialization and refused calls in between, through the exported
//! fmi3* functions. The test runs its own binary under valgrind, restricted to the ignored
//! workload test below.

use fmi_sys::fmi3::*;
use ftc_fmu::fmi3::*;
use ftc_fmu::fmu::description::ModelDescription;
use ftc_fmu::fmu::edition::{Edition, Flavour};
use ftc_fmu::fmu::model::FixedModel;
use ftc_fmu::models::closed_loop::ArmClosedLoop;
use ftc_fmu::models::controller::ArmController;
use ftc_fmu::models::plant::ArmPlant;
use std::ffi::CString;
use std::process::Command;
use std::ptr;

fn check(status: fmi3Status, what: &str) {
    assert_eq!(status, fmi3Status_fmi3OK, "{what}");
}

/// A logger that reads every message, so that valgrind sees the strings handed to the host.
unsafe extern "C" fn log_message(_: fmi3InstanceEnvironment, _: fmi3Status, category: fmi3String, message: fmi3String) {
    let _ = std::ffi::CStr::from_ptr(category).to_bytes().len() + std::ffi::CStr::from_ptr(message).to_bytes().len();
}

/// One life of an instance: `output` and `input` are the FMI 3.0 value references of an output
/// and an input array of two values each.
unsafe fn cycle(guid: &CString, name: &CString, output: u32, input: u32) {
    let c = fmi3InstantiateCoSimulation(
        name.as_ptr(),
        guid.as_ptr(),
        ptr::null(),
        false,
        false,
        false,
        false,
        ptr::null(),
        0,
        ptr::null_mut(),
        Some(log_message),
        None,
    );
    assert!(!c.is_null());
    check(fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0), "enter");
    check(fmi3ExitInitializationMode(c), "exit");
    let (output, input) = ([output], [input]);
    let mut out = [0.0; 2];
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
    let mut t = 0.0;
    for _ in 0..10 {
        check(fmi3GetFloat64(c, output.as_ptr(), 1, out.as_mut_ptr(), 2), "get");
        check(fmi3SetFloat64(c, input.as_ptr(), 1, [0.01, -0.01].as_ptr(), 2), "set");
        // Setting q after reading tau is a Jacobi exchange: the controller warns, once.
        let status = fmi3DoStep(c, t, 1e-3, false, &mut event, &mut terminate, &mut early, &mut last);
        assert_eq!(status, fmi3Status_fmi3OK, "step");
        t += 1e-3;
    }
    let mut state: fmi3FMUState = ptr::null_mut();
    check(fmi3GetFMUState(c, &mut state), "get state");
    check(fmi3GetFMUState(c, &mut state), "overwrite state");
    let mut size = 0;
    check(fmi3SerializedFMUStateSize(c, state, &mut size), "size");
    let mut bytes = vec![0u8; size];
    check(fmi3SerializeFMUState(c, state, bytes.as_mut_ptr(), size), "serialize");
    let mut copy: fmi3FMUState = ptr::null_mut();
    check(fmi3DeserializeFMUState(c, bytes.as_ptr(), size, &mut copy), "deserialize");
    check(fmi3SetFMUState(c, copy), "set state");
    // Refused calls (an unknown reference, a wrong count, one of a type that does not exist)
    // allocate their messages and must free them too.
    let bad = [999u32];
    assert_eq!(fmi3GetFloat64(c, bad.as_ptr(), 1, out.as_mut_ptr(), 1), fmi3Status_fmi3Error);
    check(fmi3SetFMUState(c, state), "recover");
    assert_eq!(fmi3GetFloat64(c, output.as_ptr(), 1, out.as_mut_ptr(), 1), fmi3Status_fmi3Error);
    assert_eq!(fmi3GetInt8(c, bad.as_ptr(), 1, [0i8].as_mut_ptr(), 1), fmi3Status_fmi3Error);
    check(fmi3SetFMUState(c, state), "recover");
    check(fmi3FreeFMUState(c, &mut state), "free state");
    check(fmi3FreeFMUState(c, &mut copy), "free copy");
    check(fmi3Terminate(c), "terminate");
    check(fmi3Reset(c), "reset");
    fmi3FreeInstance(c);
    // Refused instantiations log and leave nothing behind.
    assert!(fmi3InstantiateModelExchange(
        name.as_ptr(),
        guid.as_ptr(),
        ptr::null(),
        false,
        false,
        ptr::null_mut(),
        Some(log_message)
    )
    .is_null());
    let wrong = CString::new("{wrong}").unwrap();
    let refused = fmi3InstantiateCoSimulation(
        name.as_ptr(),
        wrong.as_ptr(),
        ptr::null(),
        false,
        false,
        false,
        false,
        ptr::null(),
        0,
        ptr::null_mut(),
        Some(log_message),
        None,
    );
    assert!(refused.is_null());
}

/// The workload valgrind watches; ignored in ordinary runs (it is slow under valgrind only).
#[test]
#[ignore]
fn fmi3_lifecycle_cycles() {
    // References looked up by name, as a host reads them from the modelDescription.xml.
    let model = |d: &'static ModelDescription, name: &str, output: &str, input: &str| {
        let references = d.references(Edition::Fmi3(Flavour::Arrays));
        let reference = |variable: &str| references.iter().find(|(_, t)| d.name_of(t) == variable).expect(variable).0;
        (CString::new(d.guid.as_str()).unwrap(), CString::new(name).unwrap(), reference(output), reference(input))
    };
    let models = [
        model(ArmController::description(), "stress-controller", "tau", "q"),
        model(ArmPlant::description(), "stress-plant", "q", "tau"),
        model(ArmClosedLoop::description(), "stress-closed-loop", "controller.tau", "controller.q_ref"),
    ];
    let rounds: usize = std::env::var("LIFECYCLE_ROUNDS").ok().and_then(|s| s.parse().ok()).unwrap_or(1000);
    for _ in 0..rounds {
        for (guid, name, output, input) in &models {
            unsafe { cycle(guid, name, *output, *input) };
        }
    }
    println!("{rounds} FMI 3.0 instantiate/free cycles of each FMU completed");
}

#[test]
#[cfg_attr(not(feature = "slow-tests"), ignore = "slow tier: cargo test --features slow-tests")]
fn fmi3_lifecycle_under_valgrind_has_no_leak_and_no_invalid_access() {
    let output = Command::new("valgrind")
        .args([
            "--tool=memcheck",
            "--leak-check=full",
            "--show-leak-kinds=definite,indirect",
            "--errors-for-leak-kinds=definite,indirect",
            "--error-exitcode=99",
        ])
        .arg(std::env::current_exe().unwrap())
        .args(["--ignored", "--exact", "fmi3_lifecycle_cycles", "--nocapture", "--test-threads=1"])
        .output()
        .expect("valgrind must be installed (scripts/setup.sh installs Debian's valgrind)");
    let report = String::from_utf8_lossy(&output.stderr);
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "valgrind found problems:\n{report}\n{stdout}");
    assert!(stdout.contains("1000 FMI 3.0 instantiate/free cycles of each FMU completed"), "{stdout}");
    assert!(report.contains("ERROR SUMMARY: 0 errors"), "{report}");
    assert!(report.contains("definitely lost: 0 bytes") || report.contains("All heap blocks were freed"), "{report}");
}
