//! What only the FMI 2.0 C ABI has, on every FMI 2.0 pair: the functions these FMUs do not
//! provide and the status queries, fmi2Instantiate's refusals, and the resource location as the
//! URI the standard says it is.

use crate::host::fmi2::{callbacks, location, status, Fmi2};
use crate::host::{last_message, messages, pairs, unique, Host, State, DISCARD, ERROR, OK};
use fmi_sys::fmi2::*;
use ftc_fmu::fmi2::*;
use std::ffi::CString;
use std::ptr;

fn fmi2_pairs() -> impl Iterator<Item = crate::host::Pair> {
    pairs().filter(|p| !p.version.is_fmi3())
}

#[test]
fn functions_that_do_not_apply_say_why_and_status_queries_answer_what_applies() {
    for pair in fmi2_pairs() {
        let f = Fmi2::new(pair, "not-applying");
        f.initialise();
        let vr = [1u32];
        let order = [1i32];
        let mut value = [0.0];
        let s =
            status(unsafe { fmi2GetRealOutputDerivatives(f.c, vr.as_ptr(), 1, order.as_ptr(), value.as_mut_ptr()) });
        assert_eq!(s, ERROR, "{pair}");
        assert!(
            f.last_message().contains("fmi2GetRealOutputDerivatives: output derivatives are not provided"),
            "{pair}"
        );
        assert_eq!(f.reset(), OK);
        let s = status(unsafe { fmi2SetRealInputDerivatives(f.c, vr.as_ptr(), 1, order.as_ptr(), value.as_ptr()) });
        assert_eq!(s, ERROR);
        assert!(f.last_message().contains("canInterpolateInputs"), "{pair}: {}", f.last_message());
        assert_eq!(f.reset(), OK);
        assert_eq!(status(unsafe { fmi2CancelStep(f.c) }), ERROR);
        assert!(f.last_message().contains("fmi2CancelStep: illegal call in state Instantiated"), "{pair}");

        let f = Fmi2::new(pair, "status-queries");
        f.initialise();
        assert_eq!(f.step(0.0, 0.25), OK);
        let mut t = 0.0;
        assert_eq!(status(unsafe { fmi2GetRealStatus(f.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) }), OK);
        assert_eq!(t, 0.25, "{pair}");
        let mut terminated = 1;
        assert_eq!(status(unsafe { fmi2GetBooleanStatus(f.c, fmi2StatusKind_fmi2Terminated, &mut terminated) }), OK);
        assert_eq!(terminated, 0, "{pair}");
        let mut s = 0;
        assert_eq!(status(unsafe { fmi2GetStatus(f.c, fmi2StatusKind_fmi2DoStepStatus, &mut s) }), DISCARD);
        let mut i = 0;
        assert_eq!(
            status(unsafe { fmi2GetIntegerStatus(f.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut i) }),
            DISCARD
        );
        let mut text: fmi2String = ptr::null();
        assert_eq!(status(unsafe { fmi2GetStringStatus(f.c, fmi2StatusKind_fmi2PendingStatus, &mut text) }), DISCARD);
        assert_eq!(status(unsafe { fmi2GetRealStatus(f.c, fmi2StatusKind_fmi2Terminated, &mut t) }), DISCARD);
        assert!(f.last_message().contains("fmi2Terminated cannot be queried with fmi2GetRealStatus"), "{pair}");
        // A Discard from a status query leaves the instance stepping.
        assert_eq!(f.state(), State::StepComplete);
        assert_eq!(f.step(0.25, 0.25), OK);
        let mut d = 0.0;
        let s = status(unsafe { fmi2GetDirectionalDerivative(f.c, vr.as_ptr(), 1, vr.as_ptr(), 1, &d, &mut d) });
        assert_eq!(s, ERROR);
        assert!(f.last_message().contains("providesDirectionalDerivative"), "{pair}: {}", f.last_message());
        // There are no strings.
        assert_eq!(f.reset(), OK);
        f.initialise();
        let mut s: fmi2String = ptr::null();
        assert_eq!(status(unsafe { fmi2GetString(f.c, [1u32].as_ptr(), 1, &mut s) }), ERROR);
        assert!(f.last_message().contains("no String variables"), "{pair}: {}", f.last_message());
    }
}

#[test]
fn instantiate_refuses_what_it_cannot_serve_and_logs_why() {
    for pair in fmi2_pairs() {
        let callbacks = callbacks();
        let guid = CString::new(pair.description().token.as_str()).unwrap();
        let resources = pair.model.resources().map(|r| location(&r));
        let at = resources.as_ref().map_or(ptr::null(), |r| r.as_ptr());
        let inst = |name: &CString, kind, guid: &CString, cb: *const fmi2CallbackFunctions| unsafe {
            fmi2Instantiate(name.as_ptr(), kind, guid.as_ptr(), at, cb, 0, 0)
        };
        let label = unique("instantiate");
        let name = CString::new(label.as_str()).unwrap();
        assert!(inst(&name, fmi2Type_fmi2ModelExchange, &guid, &callbacks).is_null());
        assert!(last_message(&label).contains("fmuType 0 is not fmi2CoSimulation"), "{pair}: {}", last_message(&label));
        let wrong = CString::new("{not-our-guid}").unwrap();
        assert!(inst(&name, fmi2Type_fmi2CoSimulation, &wrong, &callbacks).is_null());
        // The GUIDs it knows name the model (every entry of the table, or a robot's roles).
        let m = last_message(&label);
        assert!(m.starts_with("fmi2Instantiate: "), "{pair}: {m}");
        assert!(
            m.contains("GUID {not-our-guid} is none of ") && m.contains(&format!("{}'s", pair.model.identifier)),
            "{pair}: {m}"
        );
        assert!(inst(&name, fmi2Type_fmi2CoSimulation, &guid, ptr::null()).is_null());
        let no_logger = fmi2CallbackFunctions { logger: None, ..callbacks };
        assert!(inst(&name, fmi2Type_fmi2CoSimulation, &guid, &no_logger).is_null());
        let before = messages("").len();
        let empty = CString::new("").unwrap();
        assert!(inst(&empty, fmi2Type_fmi2CoSimulation, &guid, &callbacks).is_null());
        assert!(messages("").len() > before && last_message("").contains("the instance name is NULL or empty"));
        let c = unsafe { fmi2Instantiate(ptr::null(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), at, &callbacks, 0, 0) };
        assert!(c.is_null());
        // And a correct call still works.
        let c = inst(&name, fmi2Type_fmi2CoSimulation, &guid, &callbacks);
        assert!(!c.is_null(), "{pair}: {}", last_message(&label));
        unsafe { fmi2FreeInstance(c) };
    }
}

/// fmi2Instantiate reads the resource location as the URI the standard says it is.
#[test]
fn resource_locations_are_read_as_file_uris() {
    use ftc_fmu::fmi2::testing::resource_path;
    use std::path::PathBuf;
    assert_eq!(resource_path("file:///tmp/fmu/resources"), Some(PathBuf::from("/tmp/fmu/resources")));
    assert_eq!(resource_path("file:/tmp/fmu/resources/"), Some(PathBuf::from("/tmp/fmu/resources/")));
    assert_eq!(resource_path("file://localhost/tmp/a%20b"), Some(PathBuf::from("/tmp/a b")));
    assert_eq!(resource_path("file:///C:/Temp/fmu"), Some(PathBuf::from("C:/Temp/fmu")));
    assert_eq!(resource_path("file:///C%3A/Temp/fmu"), Some(PathBuf::from("C:/Temp/fmu")));
    assert_eq!(resource_path("file://localhost.example/r"), None);
    assert_eq!(resource_path("/tmp/fmu/resources"), Some(PathBuf::from("/tmp/fmu/resources")));
    assert_eq!(resource_path("relative/resources"), None);
    assert_eq!(resource_path("http://example.com/r"), None);
}
