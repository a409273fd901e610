//! What only the FMI 3.0 C ABI has, on every FMI 3.0 pair (both descriptions): its
//! instantiation functions and their refusals, the functions of modes and types these FMUs do
//! not have, arrays and nValues, the NULL pointers only it takes, and the instantiationToken
//! that tells the two descriptions apart.

use crate::host::fmi3::{instantiate, log_message, resource_path, status, Fmi3};
use crate::host::{last_message, messages, pairs, unique, Causality, Host, Kind, Pair, State, Version, ERROR, OK};
use fmi_sys::fmi3::*;
use ftc_fmu::fmi3::*;
use std::ffi::CString;
use std::ptr;

fn fmi3_pairs() -> impl Iterator<Item = Pair> {
    pairs().filter(|p| p.version.is_fmi3())
}

/// The first Float64 variable of this causality, preferring the largest (an array).
fn float64(f: &dyn Host, causality: Causality) -> &'static crate::host::Variable {
    let d = f.pair().description();
    d.interface().filter(|v| v.kind == Kind::Float64 && v.causality == causality).max_by_key(|v| v.size()).unwrap()
}

#[test]
fn instantiation_refuses_what_it_cannot_serve_and_logs_why() {
    for pair in fmi3_pairs() {
        let label = unique("instantiate");
        let env = Box::new(CString::new(label.as_str()).unwrap());
        let name = env.as_c_str().to_owned();
        let token = CString::new(pair.description().token.as_str()).unwrap();
        let resources = pair.model.resources().map(|r| resource_path(&r));
        let at = resources.as_ref().map_or(ptr::null(), |r| r.as_ptr());
        let environment = &*env as *const CString as fmi3InstanceEnvironment;
        unsafe {
            let me = fmi3InstantiateModelExchange(
                name.as_ptr(),
                token.as_ptr(),
                at,
                false,
                false,
                environment,
                Some(log_message),
            );
            assert!(me.is_null());
            assert!(
                last_message(&label).contains("fmi3InstantiateModelExchange: these FMUs are co-simulation only"),
                "{pair}: {}",
                last_message(&label)
            );
            let se = fmi3InstantiateScheduledExecution(
                name.as_ptr(),
                token.as_ptr(),
                at,
                false,
                false,
                environment,
                Some(log_message),
                None,
                None,
                None,
            );
            assert!(se.is_null());
            assert!(
                last_message(&label).contains("fmi3InstantiateScheduledExecution: these FMUs are co-simulation only")
            );
            // Without a logger there is nobody to tell, and nothing breaks.
            assert!(fmi3InstantiateModelExchange(
                name.as_ptr(),
                token.as_ptr(),
                at,
                false,
                false,
                ptr::null_mut(),
                None
            )
            .is_null());
            let wrong = CString::new("{not-our-guid}").unwrap();
            assert!(instantiate(name.as_ptr(), wrong.as_ptr(), at, false, &*env, Some(log_message)).is_null());
            // The GUIDs it knows name the model (every entry of the table, or a robot's roles).
            let m = last_message(&label);
            assert!(
                m.contains("fmi3InstantiateCoSimulation: instantiationToken: GUID {not-our-guid} is none of ")
                    && m.contains(&format!("{}'s", pair.model.identifier)),
                "{pair}: {m}"
            );
            assert!(instantiate(name.as_ptr(), token.as_ptr(), at, true, &*env, Some(log_message)).is_null());
            assert!(last_message(&label).contains("eventModeUsed = true, but these FMUs have no Event Mode"));
            assert!(instantiate(name.as_ptr(), ptr::null(), at, false, &*env, Some(log_message)).is_null());
            assert!(last_message(&label).contains("the instantiationToken is NULL"));
            let intermediate = fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                at,
                false,
                false,
                false,
                true,
                [1u32].as_ptr(),
                1,
                environment,
                Some(log_message),
                None,
            );
            assert!(intermediate.is_null());
            assert!(last_message(&label).contains("providesIntermediateUpdate=\"false\""));
            let blank = CString::new("  ").unwrap();
            assert!(instantiate(blank.as_ptr(), token.as_ptr(), at, false, &*env, Some(log_message)).is_null());
            assert!(last_message(&label).contains("the instance name is NULL, empty or blank"));

            // A NULL logMessage is allowed in FMI 3.0: the instance works, its messages are dropped.
            let c = instantiate(name.as_ptr(), token.as_ptr(), at, false, ptr::null(), None);
            assert!(!c.is_null(), "{pair}");
            let n = messages(&label).len();
            assert_eq!(status(fmi3DoStep(c, 0.0, 1e-3, true, &mut false, &mut false, &mut false, &mut 0.0)), ERROR);
            assert_eq!(messages(&label).len(), n);
            fmi3FreeInstance(c);
            // earlyReturnAllowed is accepted (and the FMU never returns early).
            let c = fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                at,
                true,
                true,
                false,
                true,
                ptr::null(),
                0,
                environment,
                Some(log_message),
                None,
            );
            assert!(!c.is_null(), "{pair}: {}", last_message(&label));
            fmi3FreeInstance(c);
        }
        // A resource path is passed on as a plain path, even one that names nothing.
        if pair.model.resources().is_none() {
            let resources = CString::new("/tmp/some fmu/resources/").unwrap();
            let c = unsafe {
                instantiate(name.as_ptr(), token.as_ptr(), resources.as_ptr(), false, &*env, Some(log_message))
            };
            assert!(!c.is_null(), "{pair}: {}", last_message(&label));
            unsafe { fmi3FreeInstance(c) };
        }
    }
}

#[test]
fn a_token_of_neither_description_is_refused() {
    for pair in fmi3_pairs().filter(|p| p.version == Version::Fmi3) {
        let label = unique("bad-token");
        let env = Box::new(CString::new(label.as_str()).unwrap());
        let token = CString::new(format!("{}+arrays", pair.description().token)).unwrap();
        let resources = pair.model.resources().map(|r| resource_path(&r));
        let at = resources.as_ref().map_or(ptr::null(), |r| r.as_ptr());
        let c = unsafe { instantiate(env.as_ptr(), token.as_ptr(), at, false, &*env, Some(log_message)) };
        assert!(c.is_null(), "{pair}");
        assert!(last_message(&label).contains("instantiationToken"), "{pair}: {}", last_message(&label));
    }
}

/// One call on an instance, for the tables of cases below.
type Raw = Box<dyn Fn(fmi3Instance) -> fmi3Status>;

#[test]
fn functions_that_do_not_apply_say_why_and_leave_a_resettable_instance() {
    for pair in fmi3_pairs() {
        let probe = Fmi3::new(pair, "probe");
        let output = float64(&probe, Causality::Output);
        let (vr, n) = (output.value_reference, output.size());
        let cases: [(&str, Raw, &str); 8] = [
            (
                "fmi3EnterEventMode",
                Box::new(|c| unsafe { fmi3EnterEventMode(c) }),
                "these FMUs have no Event Mode (hasEventMode=\"false\"",
            ),
            (
                "fmi3EnterConfigurationMode",
                Box::new(|c| unsafe { fmi3EnterConfigurationMode(c) }),
                "no structural parameters",
            ),
            (
                "fmi3GetOutputDerivatives",
                Box::new(move |c| unsafe {
                    fmi3GetOutputDerivatives(c, [vr].as_ptr(), 1, [1].as_ptr(), vec![0.0; n].as_mut_ptr(), n)
                }),
                "maxOutputDerivativeOrder=\"0\"",
            ),
            (
                "fmi3GetDirectionalDerivative",
                Box::new(|c| unsafe {
                    fmi3GetDirectionalDerivative(c, ptr::null(), 0, ptr::null(), 0, ptr::null(), 0, ptr::null_mut(), 0)
                }),
                "providesDirectionalDerivatives=\"false\"",
            ),
            (
                "fmi3GetAdjointDerivative",
                Box::new(|c| unsafe {
                    fmi3GetAdjointDerivative(c, ptr::null(), 0, ptr::null(), 0, ptr::null(), 0, ptr::null_mut(), 0)
                }),
                "providesAdjointDerivatives=\"false\"",
            ),
            (
                "fmi3GetNumberOfVariableDependencies",
                Box::new(move |c| unsafe { fmi3GetNumberOfVariableDependencies(c, vr, &mut 0) }),
                "providesPerElementDependencies=\"false\"",
            ),
            (
                "fmi3SetTime",
                Box::new(|c| unsafe { fmi3SetTime(c, 1.0) }),
                "illegal call in state Step Mode (a Model Exchange function: these FMUs are co-simulation only",
            ),
            (
                "fmi3UpdateDiscreteStates",
                Box::new(|c| unsafe {
                    fmi3UpdateDiscreteStates(c, &mut false, &mut false, &mut false, &mut false, &mut false, &mut 0.0)
                }),
                "illegal call in state Step Mode (allowed only in Event Mode",
            ),
        ];
        for (function, call, expected) in cases {
            let f = Fmi3::new(pair, &format!("not-applying-{function}"));
            f.initialise();
            assert_eq!(status(call(f.c)), ERROR, "{pair}: {function}");
            let m = f.last_message();
            assert!(m.starts_with(&format!("{function}: ")) && m.contains(expected), "{pair}: {m}");
            // Never an abort: the instance is Terminated and can be reset.
            assert_eq!(f.state(), State::Terminated);
            assert_eq!(f.reset(), OK);
        }
    }
}

#[test]
fn types_these_models_lack_are_a_no_op_without_references_and_an_error_naming_one() {
    for pair in fmi3_pairs() {
        let f = Fmi3::new(pair, "no-such-type");
        f.initialise();
        let c = f.c;
        unsafe {
            assert_eq!(status(fmi3GetFloat32(c, ptr::null(), 0, ptr::null_mut(), 0)), OK);
            assert_eq!(status(fmi3SetInt64(c, ptr::null(), 0, ptr::null(), 0)), OK);
            assert_eq!(status(fmi3GetBinary(c, ptr::null(), 0, ptr::null_mut(), ptr::null_mut(), 0)), OK);
            assert_eq!(status(fmi3GetClock(c, ptr::null(), 0, ptr::null_mut())), OK);
            assert_eq!(
                status(fmi3GetIntervalDecimal(c, ptr::null(), 0, ptr::null_mut(), ptr::null_mut())),
                ERROR,
                "{pair}: Initialization Mode only"
            );
        }
        let known = f.description().interface().find(|v| v.kind == Kind::Float64 && v.causality.known()).unwrap();
        let (vr, name) = (known.value_reference, known.name.clone());
        let time = f.vr("time");
        let cases: [(Raw, String); 7] = [
            (
                Box::new(move |c| unsafe { fmi3GetFloat32(c, [vr].as_ptr(), 1, [0f32; 2].as_mut_ptr(), 2) }),
                format!("fmi3GetFloat32: value reference {vr} ({name}) is of type Float64, and these models have no Float32 variables (use fmi3GetFloat64/fmi3SetFloat64 for it)"),
            ),
            (Box::new(|c| unsafe { fmi3SetInt8(c, [999u32].as_ptr(), 1, [1i8].as_ptr(), 1) }), "fmi3SetInt8: unknown value reference 999: these models have no Int8 variables".into()),
            (Box::new(|c| unsafe { fmi3GetUInt64(c, [999u32].as_ptr(), 1, [0u64].as_mut_ptr(), 1) }), "fmi3GetUInt64: unknown value reference 999: these models have no UInt64 variables".into()),
            (Box::new(|c| unsafe { fmi3GetString(c, [999u32].as_ptr(), 1, [ptr::null()].as_mut_ptr(), 1) }), "fmi3GetString: unknown value reference 999: these models have no String variables".into()),
            (
                Box::new(move |c| unsafe { fmi3SetClock(c, [vr].as_ptr(), 1, [true].as_ptr()) }),
                format!("fmi3SetClock: value reference {vr} ({name}) is of type Float64, and these models have no Clock variables (use fmi3GetFloat64/fmi3SetFloat64 for it)"),
            ),
            (Box::new(|c| unsafe { fmi3GetFloat32(c, ptr::null(), 0, [0f32].as_mut_ptr(), 1) }), "fmi3GetFloat32: expects 0 values for these value references, got 1".into()),
            (
                Box::new(move |c| unsafe { fmi3GetInt16(c, [time].as_ptr(), 1, [0i16].as_mut_ptr(), 1) }),
                format!("fmi3GetInt16: value reference {time} (time) is of type Float64, and these models have no Int16 variables (use fmi3GetFloat64 for it)"),
            ),
        ];
        for (call, expected) in cases {
            assert_eq!(f.reset(), OK);
            assert_eq!(f.enter(0.0, None), OK);
            assert_eq!(status(call(f.c)), ERROR, "{pair}: {expected}");
            assert_eq!(f.last_message(), expected, "{pair}");
            assert_eq!(f.state(), State::Terminated);
        }
        // Clocks' intervals and shifts, in Initialization Mode: none.
        let output = float64(&f, Causality::Output);
        assert_eq!(f.reset(), OK);
        assert_eq!(f.enter(0.0, None), OK);
        unsafe {
            assert_eq!(status(fmi3GetShiftDecimal(f.c, ptr::null(), 0, ptr::null_mut())), OK);
            assert_eq!(
                status(fmi3SetIntervalDecimal(f.c, [output.value_reference].as_ptr(), 1, [1.0].as_ptr())),
                ERROR
            );
        }
        assert_eq!(
            f.last_message(),
            format!(
                "fmi3SetIntervalDecimal: value reference {} ({}) is no Clock: these models have no Clocks",
                output.value_reference, output.name
            ),
            "{pair}"
        );
    }
}

#[test]
fn null_pointers_only_fmi3_takes_are_errors_and_nothing_is_stepped() {
    for pair in fmi3_pairs() {
        let f = Fmi3::new(pair, "null3");
        f.initialise();
        let input = float64(&f, Causality::Input);
        let (vr, n) = (input.value_reference, input.size());
        let count = if input.size() > 1 {
            format!(
                "fmi3GetFloat64: expects {n} values for these value references, got 18446744073709551615 (an array counts all its elements: {} has {n})",
                input.name
            )
        } else {
            format!("fmi3GetFloat64: expects {n} values for these value references, got 18446744073709551615")
        };
        let cases: [(Raw, String); 3] = [
            // The count is checked against the variables before the buffer is touched.
            (
                Box::new(move |c| unsafe {
                    fmi3GetFloat64(c, [vr].as_ptr(), 1, vec![0.0; n].as_mut_ptr(), usize::MAX)
                }),
                count,
            ),
            (
                Box::new(|c| unsafe {
                    fmi3DoStep(c, 0.0, 1e-3, true, &mut false, &mut false, &mut false, ptr::null_mut())
                }),
                "fmi3DoStep: lastSuccessfulTime is NULL".into(),
            ),
            (Box::new(|c| unsafe { fmi3GetFMUState(c, ptr::null_mut()) }), "fmi3GetFMUState: FMUState is NULL".into()),
        ];
        for (call, expected) in cases {
            assert_eq!(status(call(f.c)), ERROR, "{pair}: {expected}");
            assert!(f.last_message().starts_with(&expected), "{pair}: {}", f.last_message());
            assert_eq!(f.reset(), OK);
            f.initialise();
        }
        // Nothing was stepped by the refused step.
        assert_eq!(f.get_f64(&["time"]), vec![0.0], "{pair}");
    }
}

/// The first Float64 input array of a description with arrays.
fn input_array(f: &dyn Host) -> Option<&'static crate::host::Variable> {
    f.pair()
        .description()
        .interface()
        .find(|v| v.kind == Kind::Float64 && v.causality == Causality::Input && v.size() > 1)
}

#[test]
fn an_array_value_reference_moves_all_its_values_in_order_and_time_among_them() {
    for pair in fmi3_pairs().filter(|p| p.version == Version::Fmi3) {
        let f = Fmi3::new(pair, "arrays");
        f.initialise();
        let Some(a) = input_array(&f) else { continue };
        let values: Vec<f64> = (0..a.size()).map(|k| (1.0 + k as f64) * if k % 2 == 0 { 1.0 } else { -1.0 }).collect();
        assert_eq!(f.set_f64(&[&a.name], &values), OK, "{pair}: {}", f.last_message());
        assert_eq!(f.get_f64(&[&a.name]), values);
        assert_eq!(f.step(0.0, 0.5), OK, "{pair}: {}", f.last_message());
        // Arrays and scalars mixed, the independent variable among them: values concatenated.
        let o = float64(&f, Causality::Output);
        let (vr, n) = f.references(&[&o.name, "time", &a.name]);
        assert_eq!(n, o.size() + 1 + a.size());
        let mut out = vec![f64::NAN; n];
        assert_eq!(f.get_f64_ptr(vr.as_ptr(), 3, out.as_mut_ptr(), n), OK);
        assert_eq!(out[o.size()], 0.5, "{pair}: the time");
        assert_eq!(out[o.size() + 1..], values[..], "{pair}");
        assert_eq!(out[..o.size()], f.get_f64(&[&o.name])[..], "{pair}");
    }
}

#[test]
fn n_values_must_count_every_element_and_a_refused_set_stores_nothing() {
    for pair in fmi3_pairs().filter(|p| p.version == Version::Fmi3) {
        let f = Fmi3::new(pair, "n-values");
        f.initialise();
        let Some(a) = input_array(&f) else { continue };
        let (vr, size) = (a.value_reference, a.size());
        let before = f.get_f64(&[&a.name]);
        for n in [size - 1, size + 1] {
            let values = vec![0.5; n];
            assert_eq!(f.set_f64_ptr(&vr, 1, values.as_ptr(), n), ERROR);
            assert_eq!(
                f.last_message(),
                format!(
                    "fmi3SetFloat64: expects {size} values for these value references, got {n} (an array counts all its elements: {} has {size})",
                    a.name
                ),
                "{pair}"
            );
            assert_eq!(f.state(), State::Terminated);
            assert_eq!(f.get_f64(&[&a.name]), before, "{pair}: nothing stored");
            assert_eq!(f.reset(), OK);
            f.initialise();
        }
        // A get with too few values for the array is refused before anything is written.
        let mut out = vec![7.0; size - 1];
        assert_eq!(f.get_f64_ptr(&vr, 1, out.as_mut_ptr(), size - 1), ERROR);
        assert!(out.iter().all(|&x| x == 7.0), "{pair}");
        assert!(f
            .last_message()
            .contains(&format!("expects {size} values for these value references, got {}", size - 1)));
    }
}

#[test]
fn a_count_that_fits_the_other_description_is_refused_not_misread() {
    // A host that read one description but passed the other's token hands over counts that do
    // not fit: refused with the count expected, never read.
    for model in crate::host::all().iter().filter(|m| m.versions.contains(&Version::Fmi3Scalars)) {
        let arrays = Fmi3::new(Pair { version: Version::Fmi3, model }, "arrays-count");
        arrays.initialise();
        let Some(q) = arrays
            .description()
            .interface()
            .find(|v| v.kind == Kind::Float64 && v.causality == Causality::Output && v.size() > 1)
        else {
            continue;
        };
        let scalar = Fmi3::new(Pair { version: Version::Fmi3Scalars, model }, "scalars-count");
        scalar.initialise();
        let first = scalar.vr(&q.elements[0]);
        let mut two = vec![f64::NAN; q.size()];
        assert_eq!(
            scalar.get_f64_ptr(&first, 1, two.as_mut_ptr(), q.size()),
            ERROR,
            "{model:?}: {} values for one scalar",
            q.size()
        );
        assert!(scalar.last_message().contains("expects 1"), "{}", scalar.last_message());
        assert!(two.iter().all(|x| x.is_nan()), "nothing written: {two:?}");
        let mut one = [f64::NAN; 1];
        assert_eq!(
            arrays.get_f64_ptr(&q.value_reference, 1, one.as_mut_ptr(), 1),
            ERROR,
            "{model:?}: one value for the array {}",
            q.name
        );
        assert!(arrays.last_message().contains("an array counts all its elements"), "{}", arrays.last_message());
        assert!(one[0].is_nan());
    }
}
