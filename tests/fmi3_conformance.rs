//! The conformance rules of the FMI 3.0 shell, through the exported C functions: one test per row
//! of the state table (each function in each state: allowed, or fmi3Error "illegal call in state
//! …" and Terminated), then one test per rule of the shell, each asserting the status, the logged
//! message, and how the instance behaves afterwards.

mod common3;
use common3::*;
use fmi_sys::fmi3::*;
use ftc_fmu::fmi3::state::{self as table, STATES};
use ftc_fmu::fmi3::testing;
use ftc_fmu::fmi3::*;
use std::ffi::CString;
use std::ptr;

/// One call on an instance, for the tables of cases below.
type Call = fn(fmi3Instance) -> fmi3Status;

/// An instance of the plant brought into `state` (Fatal: by a panic inside a call).
fn in_state(name: &str, state: State) -> Fmu {
    let f = Fmu::new(Which::Plant, name);
    match state {
        State::Instantiated => {}
        State::InitializationMode => assert_eq!(f.enter(0.0, None), OK),
        State::StepComplete => {
            assert_eq!(f.enter(0.0, None), OK);
            assert_eq!(f.exit(), OK);
        }
        State::Terminated => {
            assert_eq!(f.enter(0.0, None), OK);
            assert_eq!(f.exit(), OK);
            assert_eq!(unsafe { fmi3Terminate(f.c) }, OK);
        }
        State::Fatal => assert_eq!(unsafe { testing::guarded(f.c, Function::Reset, || panic!("into Fatal")) }, FATAL),
        other => panic!("{other:?} does not occur in FMI 3.0 here"),
    }
    assert_eq!(f.state(), state);
    f
}

/// Calls `function` with harmless arguments (no value references, valid output pointers). A
/// freed instance's pointer is cleared.
fn invoke(f: &mut Fmu, function: Function) -> fmi3Status {
    let c = f.c;
    let (vr, mut size, mut b, mut x) = ([0u32; 0], 0usize, false, 0.0f64);
    let (mut b2, mut b3, mut b4, mut b5) = (false, false, false, false);
    let mut state: fmi3FMUState = ptr::null_mut();
    let (mut kind, mut qualifier, mut counter, mut resolution) =
        (0 as fmi3DependencyKind, 0 as fmi3IntervalQualifier, 0u64, 0u64);
    let (mut i32v, mut i64v, mut f32v) = (0i32, 0i64, 0f32);
    unsafe {
        match function {
            Function::SetDebugLogging => fmi3SetDebugLogging(c, true, 0, ptr::null()),
            Function::FreeInstance => {
                fmi3FreeInstance(c);
                f.c = ptr::null_mut();
                OK
            }
            Function::EnterInitializationMode => fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            Function::ExitInitializationMode => fmi3ExitInitializationMode(c),
            Function::EnterEventMode => fmi3EnterEventMode(c),
            Function::Terminate => fmi3Terminate(c),
            Function::Reset => fmi3Reset(c),
            Function::GetFloat32 => fmi3GetFloat32(c, vr.as_ptr(), 0, &mut f32v, 0),
            Function::GetFloat64 => fmi3GetFloat64(c, vr.as_ptr(), 0, &mut x, 0),
            Function::GetInt8 => fmi3GetInt8(c, vr.as_ptr(), 0, ptr::null_mut(), 0),
            Function::GetUInt8 => fmi3GetUInt8(c, vr.as_ptr(), 0, ptr::null_mut(), 0),
            Function::GetInt16 => fmi3GetInt16(c, vr.as_ptr(), 0, ptr::null_mut(), 0),
            Function::GetUInt16 => fmi3GetUInt16(c, vr.as_ptr(), 0, ptr::null_mut(), 0),
            Function::GetInt32 => fmi3GetInt32(c, vr.as_ptr(), 0, &mut i32v, 0),
            Function::GetUInt32 => fmi3GetUInt32(c, vr.as_ptr(), 0, ptr::null_mut(), 0),
            Function::GetInt64 => fmi3GetInt64(c, vr.as_ptr(), 0, &mut i64v, 0),
            Function::GetUInt64 => fmi3GetUInt64(c, vr.as_ptr(), 0, ptr::null_mut(), 0),
            Function::GetBoolean => fmi3GetBoolean(c, vr.as_ptr(), 0, &mut b, 0),
            Function::GetString => fmi3GetString(c, vr.as_ptr(), 0, ptr::null_mut(), 0),
            Function::GetBinary => fmi3GetBinary(c, vr.as_ptr(), 0, ptr::null_mut(), ptr::null_mut(), 0),
            Function::GetClock => fmi3GetClock(c, vr.as_ptr(), 0, ptr::null_mut()),
            Function::SetFloat32 => fmi3SetFloat32(c, vr.as_ptr(), 0, ptr::null(), 0),
            Function::SetFloat64 => fmi3SetFloat64(c, vr.as_ptr(), 0, ptr::null(), 0),
            Function::SetInt8 => fmi3SetInt8(c, vr.as_ptr(), 0, ptr::null(), 0),
            Function::SetUInt8 => fmi3SetUInt8(c, vr.as_ptr(), 0, ptr::null(), 0),
            Function::SetInt16 => fmi3SetInt16(c, vr.as_ptr(), 0, ptr::null(), 0),
            Function::SetUInt16 => fmi3SetUInt16(c, vr.as_ptr(), 0, ptr::null(), 0),
            Function::SetInt32 => fmi3SetInt32(c, vr.as_ptr(), 0, ptr::null(), 0),
            Function::SetUInt32 => fmi3SetUInt32(c, vr.as_ptr(), 0, ptr::null(), 0),
            Function::SetInt64 => fmi3SetInt64(c, vr.as_ptr(), 0, ptr::null(), 0),
            Function::SetUInt64 => fmi3SetUInt64(c, vr.as_ptr(), 0, ptr::null(), 0),
            Function::SetBoolean => fmi3SetBoolean(c, vr.as_ptr(), 0, ptr::null(), 0),
            Function::SetString => fmi3SetString(c, vr.as_ptr(), 0, ptr::null(), 0),
            Function::SetBinary => fmi3SetBinary(c, vr.as_ptr(), 0, ptr::null(), ptr::null(), 0),
            Function::SetClock => fmi3SetClock(c, vr.as_ptr(), 0, ptr::null()),
            Function::GetNumberOfVariableDependencies => fmi3GetNumberOfVariableDependencies(c, 3, &mut size),
            Function::GetVariableDependencies => {
                fmi3GetVariableDependencies(c, 3, &mut size, &mut 0, &mut 0, &mut kind, 0)
            }
            Function::GetFMUState => {
                let status = fmi3GetFMUState(c, &mut state);
                if status == OK {
                    assert_eq!(fmi3FreeFMUState(c, &mut state), OK);
                }
                status
            }
            Function::SetFMUState => fmi3SetFMUState(c, ptr::null_mut()),
            Function::FreeFMUState => fmi3FreeFMUState(c, &mut state),
            Function::SerializedFMUStateSize => fmi3SerializedFMUStateSize(c, ptr::null_mut(), &mut size),
            Function::SerializeFMUState => fmi3SerializeFMUState(c, ptr::null_mut(), ptr::null_mut(), 0),
            Function::DeserializeFMUState => fmi3DeserializeFMUState(c, ptr::null(), 0, &mut state),
            Function::GetDirectionalDerivative => {
                fmi3GetDirectionalDerivative(c, vr.as_ptr(), 0, vr.as_ptr(), 0, ptr::null(), 0, &mut x, 0)
            }
            Function::GetAdjointDerivative => {
                fmi3GetAdjointDerivative(c, vr.as_ptr(), 0, vr.as_ptr(), 0, ptr::null(), 0, &mut x, 0)
            }
            Function::EnterConfigurationMode => fmi3EnterConfigurationMode(c),
            Function::ExitConfigurationMode => fmi3ExitConfigurationMode(c),
            Function::GetIntervalDecimal => fmi3GetIntervalDecimal(c, vr.as_ptr(), 0, &mut x, &mut qualifier),
            Function::GetIntervalFraction => {
                fmi3GetIntervalFraction(c, vr.as_ptr(), 0, &mut counter, &mut resolution, &mut qualifier)
            }
            Function::GetShiftDecimal => fmi3GetShiftDecimal(c, vr.as_ptr(), 0, &mut x),
            Function::GetShiftFraction => fmi3GetShiftFraction(c, vr.as_ptr(), 0, &mut counter, &mut resolution),
            Function::SetIntervalDecimal => fmi3SetIntervalDecimal(c, vr.as_ptr(), 0, ptr::null()),
            Function::SetIntervalFraction => fmi3SetIntervalFraction(c, vr.as_ptr(), 0, ptr::null(), ptr::null()),
            Function::SetShiftDecimal => fmi3SetShiftDecimal(c, vr.as_ptr(), 0, ptr::null()),
            Function::SetShiftFraction => fmi3SetShiftFraction(c, vr.as_ptr(), 0, ptr::null(), ptr::null()),
            Function::EvaluateDiscreteStates => fmi3EvaluateDiscreteStates(c),
            Function::UpdateDiscreteStates => {
                fmi3UpdateDiscreteStates(c, &mut b, &mut b2, &mut b3, &mut b4, &mut b5, &mut x)
            }
            Function::EnterContinuousTimeMode => fmi3EnterContinuousTimeMode(c),
            Function::CompletedIntegratorStep => fmi3CompletedIntegratorStep(c, true, &mut b, &mut b2),
            Function::SetTime => fmi3SetTime(c, 0.0),
            Function::SetContinuousStates => fmi3SetContinuousStates(c, ptr::null(), 0),
            Function::GetContinuousStateDerivatives => fmi3GetContinuousStateDerivatives(c, &mut x, 0),
            Function::GetEventIndicators => fmi3GetEventIndicators(c, &mut x, 0),
            Function::GetContinuousStates => fmi3GetContinuousStates(c, &mut x, 0),
            Function::GetNominalsOfContinuousStates => fmi3GetNominalsOfContinuousStates(c, &mut x, 0),
            Function::GetNumberOfEventIndicators => fmi3GetNumberOfEventIndicators(c, &mut size),
            Function::GetNumberOfContinuousStates => fmi3GetNumberOfContinuousStates(c, &mut size),
            Function::EnterStepMode => fmi3EnterStepMode(c),
            Function::GetOutputDerivatives => fmi3GetOutputDerivatives(c, vr.as_ptr(), 0, ptr::null(), &mut x, 0),
            Function::DoStep => fmi3DoStep(c, 0.0, 1e-3, true, &mut b, &mut b2, &mut b3, &mut x),
            Function::ActivateModelPartition => fmi3ActivateModelPartition(c, 0, 0.0),
        }
    }
}

/// The rule of one row of the table, in every state that occurs.
fn check_row(function: Function) {
    for state in STATES {
        let name = format!("table-{}-{}", function.name(), state.name());
        let mut f = in_state(&name, state);
        let before = messages(&name).len();
        let status = invoke(&mut f, function);
        let new: Vec<String> = messages(&name).split_off(before);
        if function.allowed_in(state) {
            assert!(
                new.iter().all(|m| !m.contains("illegal call")),
                "{} in {}: {new:?}",
                function.name(),
                state.name()
            );
            if !f.c.is_null() {
                assert_ne!(f.state(), State::Fatal, "{} in {}", function.name(), state.name());
            }
        } else {
            assert_eq!(status, ERROR, "{} in {}", function.name(), state.name());
            let mut expected = format!("{}: illegal call in state {}", function.name(), table::name(state));
            if !function.only_elsewhere().is_empty() {
                expected += &format!(" ({})", function.only_elsewhere());
            }
            assert_eq!(new, vec![expected]);
            // An fmi3Error leads to Terminated; nothing leads out of Fatal.
            let after = if state == State::Fatal { State::Fatal } else { State::Terminated };
            assert_eq!(f.state(), after, "{} in {}", function.name(), state.name());
        }
    }
}

macro_rules! table_rows {
    ($($test:ident: $function:ident,)*) => {
        $(
            #[test]
            fn $test() {
                check_row(Function::$function);
            }
        )*

        #[test]
        fn every_row_of_the_table_has_its_test() {
            let tested = [$(Function::$function),*];
            for f in Function::all() {
                assert!(tested.contains(&f), "{} has no test", f.name());
            }
        }
    };
}

table_rows! {
    row_set_debug_logging: SetDebugLogging,
    row_free_instance: FreeInstance,
    row_enter_initialization_mode: EnterInitializationMode,
    row_exit_initialization_mode: ExitInitializationMode,
    row_enter_event_mode: EnterEventMode,
    row_terminate: Terminate,
    row_reset: Reset,
    row_get_float32: GetFloat32,
    row_get_float64: GetFloat64,
    row_get_int8: GetInt8,
    row_get_uint8: GetUInt8,
    row_get_int16: GetInt16,
    row_get_uint16: GetUInt16,
    row_get_int32: GetInt32,
    row_get_uint32: GetUInt32,
    row_get_int64: GetInt64,
    row_get_uint64: GetUInt64,
    row_get_boolean: GetBoolean,
    row_get_string: GetString,
    row_get_binary: GetBinary,
    row_get_clock: GetClock,
    row_set_float32: SetFloat32,
    row_set_float64: SetFloat64,
    row_set_int8: SetInt8,
    row_set_uint8: SetUInt8,
    row_set_int16: SetInt16,
    row_set_uint16: SetUInt16,
    row_set_int32: SetInt32,
    row_set_uint32: SetUInt32,
    row_set_int64: SetInt64,
    row_set_uint64: SetUInt64,
    row_set_boolean: SetBoolean,
    row_set_string: SetString,
    row_set_binary: SetBinary,
    row_set_clock: SetClock,
    row_get_number_of_variable_dependencies: GetNumberOfVariableDependencies,
    row_get_variable_dependencies: GetVariableDependencies,
    row_get_fmu_state: GetFMUState,
    row_set_fmu_state: SetFMUState,
    row_free_fmu_state: FreeFMUState,
    row_serialized_fmu_state_size: SerializedFMUStateSize,
    row_serialize_fmu_state: SerializeFMUState,
    row_deserialize_fmu_state: DeserializeFMUState,
    row_get_directional_derivative: GetDirectionalDerivative,
    row_get_adjoint_derivative: GetAdjointDerivative,
    row_enter_configuration_mode: EnterConfigurationMode,
    row_exit_configuration_mode: ExitConfigurationMode,
    row_get_interval_decimal: GetIntervalDecimal,
    row_get_interval_fraction: GetIntervalFraction,
    row_get_shift_decimal: GetShiftDecimal,
    row_get_shift_fraction: GetShiftFraction,
    row_set_interval_decimal: SetIntervalDecimal,
    row_set_interval_fraction: SetIntervalFraction,
    row_set_shift_decimal: SetShiftDecimal,
    row_set_shift_fraction: SetShiftFraction,
    row_evaluate_discrete_states: EvaluateDiscreteStates,
    row_update_discrete_states: UpdateDiscreteStates,
    row_enter_continuous_time_mode: EnterContinuousTimeMode,
    row_completed_integrator_step: CompletedIntegratorStep,
    row_set_time: SetTime,
    row_set_continuous_states: SetContinuousStates,
    row_get_continuous_state_derivatives: GetContinuousStateDerivatives,
    row_get_event_indicators: GetEventIndicators,
    row_get_continuous_states: GetContinuousStates,
    row_get_nominals_of_continuous_states: GetNominalsOfContinuousStates,
    row_get_number_of_event_indicators: GetNumberOfEventIndicators,
    row_get_number_of_continuous_states: GetNumberOfContinuousStates,
    row_enter_step_mode: EnterStepMode,
    row_get_output_derivatives: GetOutputDerivatives,
    row_do_step: DoStep,
    row_activate_model_partition: ActivateModelPartition,
}

// The life cycle -----------------------------------------------------------------------------

/// Every sample of q and tau of the paper's loop, 1 ms apart, from the instances' time `t0`.
fn run(controller: &Fmu, plant: &Fmu, t0: f64, steps: usize) -> Vec<[f64; 4]> {
    let mut out = Vec::new();
    closed_loop(controller, plant, t0, 1e-3, steps, |_, q, tau| out.push([q[0], q[1], tau[0], tau[1]]));
    out
}

fn abrupt_pair(tag: &str) -> (Fmu, Fmu) {
    let controller = Fmu::new(Which::Controller, &format!("{tag}-controller"));
    let plant = Fmu::new(Which::Plant, &format!("{tag}-plant"));
    assert_eq!(plant.set_i32(&["fault"], &[2]), OK);
    for f in [&controller, &plant] {
        assert_eq!(f.enter(0.0, None), OK);
        assert_eq!(f.exit(), OK);
    }
    (controller, plant)
}

#[test]
fn a_step_reports_no_event_no_stop_no_early_return_and_the_time_it_reached() {
    let f = Fmu::ready(Which::Plant, "step-outputs");
    assert_eq!(f.step_outputs(0.0, 0.25), (OK, false, false, false, 0.25));
    assert_eq!(f.step_outputs(0.25, 0.5), (OK, false, false, false, 0.75));
    // A refused step reports the time the FMU kept.
    assert_eq!(f.step_outputs(0.75, -1.0), (ERROR, false, false, false, 0.75));
    assert_eq!(f.state(), State::Terminated);
    // The time is the independent variable, readable like any Float64.
    assert_eq!(f.get_f64(&["time"]), vec![0.75]);
}

#[test]
fn the_fmi3_loop_equals_the_fmi2_loop_bit_for_bit() {
    let (controller, plant) = abrupt_pair("fmi3-vs-fmi2");
    let fmi3 = run(&controller, &plant, 0.0, 3000);
    // The same loop through fmi2* on the same library.
    use fmi_sys::fmi2::*;
    use ftc_fmu::fmi2::*;
    let callbacks = fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: ptr::null_mut(),
    };
    let new = |which: Which, name: &str| unsafe {
        let (name, guid) = (CString::new(name).unwrap(), CString::new(which.guid()).unwrap());
        fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), ptr::null(), &callbacks, 0, 0)
    };
    let (c, p) = (new(Which::Controller, "fmi2-c"), new(Which::Plant, "fmi2-p"));
    let mut fmi2 = Vec::new();
    unsafe {
        // FMI 2.0's value reference (the scalar's in the description), not FMI 3.0's.
        let fault = Which::Plant.description().scalar_named("fault").unwrap().value_reference;
        fmi2SetInteger(p, [fault].as_ptr(), 1, [2].as_ptr());
        for x in [c, p] {
            fmi2SetupExperiment(x, 0, 0.0, 0.0, 0, 0.0);
            fmi2EnterInitializationMode(x);
            fmi2ExitInitializationMode(x);
        }
        let (q_c, tau_c, q_p, tau_p) = ([1u32, 2], [9u32, 10], [3u32, 4], [1u32, 2]);
        let mut t = 0.0;
        for k in 0..=3000 {
            let (mut q, mut tau) = ([0.0; 2], [0.0; 2]);
            fmi2GetReal(p, q_p.as_ptr(), 2, q.as_mut_ptr());
            fmi2SetReal(c, q_c.as_ptr(), 2, q.as_ptr());
            fmi2GetReal(c, tau_c.as_ptr(), 2, tau.as_mut_ptr());
            fmi2.push([q[0], q[1], tau[0], tau[1]]);
            if k == 3000 {
                break;
            }
            fmi2SetReal(p, tau_p.as_ptr(), 2, tau.as_ptr());
            assert_eq!(fmi2DoStep(c, t, 1e-3, 1), fmi2Status_fmi2OK);
            assert_eq!(fmi2DoStep(p, t, 1e-3, 1), fmi2Status_fmi2OK);
            t += 1e-3;
        }
        fmi2FreeInstance(c);
        fmi2FreeInstance(p);
    }
    assert_eq!(fmi3, fmi2);
}

#[test]
fn an_error_leads_to_terminated_where_values_can_be_read_then_reset_or_a_saved_state_recovers() {
    let f = Fmu::ready(Which::Controller, "error-terminated");
    let saved = get_state(&f);
    assert_eq!(f.step(0.0, 1e-3), OK);
    assert_eq!(f.set_f64(&["kp"], &[-1.0]), ERROR);
    // Named by its FMI 3.0 value reference, the one the host passed.
    let kp =
        format!("kp (value reference {}) = -1 lies outside its declared range [0, inf]", Which::Controller.vr("kp"));
    assert!(last_message("error-terminated").contains(&kp), "{}", last_message("error-terminated"));
    assert_eq!(f.state(), State::Terminated);
    // Terminated: values can be read (for debugging), not set, and there is no step.
    assert_eq!(f.get_f64(&["kp"]), vec![500.0]);
    assert_eq!(f.set_f64(&["kp"], &[1.0]), ERROR);
    assert_eq!(last_message("error-terminated"), "fmi3SetFloat64: illegal call in state Terminated");
    assert_eq!(f.step(1e-3, 1e-3), ERROR);
    // A saved state brings it back to where it was saved, Step Mode at t = 0.
    assert_eq!(unsafe { fmi3SetFMUState(f.c, saved) }, OK);
    assert_eq!(f.state(), State::StepComplete);
    assert_eq!(f.step(0.0, 1e-3), OK);
    free_state(&f, saved);
    // And a reset to Instantiated, fully usable again.
    assert_eq!(unsafe { fmi3Terminate(f.c) }, OK);
    assert_eq!(unsafe { fmi3Reset(f.c) }, OK);
    assert_eq!(f.state(), State::Instantiated);
    assert_eq!(f.enter(0.0, None), OK);
    assert_eq!(f.exit(), OK);
    assert_eq!(f.step(0.0, 1e-3), OK);
}

#[test]
fn a_discarded_step_leaves_the_instance_in_step_mode_as_it_was() {
    let f = Fmu::ready(Which::Controller, "discard");
    assert_eq!(f.step(0.0, 1e-3), OK);
    let before = f.get_f64(&["q_hat", "qdot_hat", "tau"]);
    // More ticks than one call takes (10⁶): fmi3Discard, a smaller step would do.
    let (status, _, _, _, last) = f.step_outputs(1e-3, 2000.0);
    assert_eq!(status, DISCARD);
    assert!(last_message("discard").starts_with("fmi3DoStep: "), "{}", last_message("discard"));
    assert_eq!(last, 1e-3, "lastSuccessfulTime is the time kept");
    assert_eq!(f.state(), State::StepComplete);
    assert_eq!(f.get_f64(&["q_hat", "qdot_hat", "tau"]), before);
    assert_eq!(f.step(1e-3, 1e-3), OK);
}

#[test]
fn outputs_follow_inputs_set_in_step_mode_before_the_next_step() {
    // The standard lets an FMU refuse a get after a set in Step Mode; these allow it, as the
    // controller's direct feedthrough (set q, read tau) needs.
    let f = Fmu::ready(Which::Controller, "feedthrough");
    let tau0 = f.get_f64(&["tau"]);
    assert_eq!(f.set_f64(&["q"], &[0.1, -0.1]), OK);
    let tau1 = f.get_f64(&["tau"]);
    assert_ne!(tau0, tau1);
    assert_eq!(f.set_f64(&["q"], &[0.0, 0.0]), OK);
    assert_eq!(f.get_f64(&["tau"]), tau0);
}

#[test]
fn start_values_can_be_read_in_instantiated_but_computed_values_not_yet() {
    let f = Fmu::new(Which::Controller, "instantiated-get");
    assert_eq!(f.get_f64(&["q", "kp", "tau_max"]), vec![0.0, 0.0, 500.0, 150.0, 150.0]);
    assert_eq!(f.get_i32(&["law"]), vec![3]);
    assert_eq!(f.get_bool(&["saturate"]), vec![false]);
    assert_eq!(f.set_f64(&["kp"], &[400.0]), OK);
    assert_eq!(f.get_f64(&["kp"]), vec![400.0]);
    assert_eq!(f.try_get_f64(&["tau"]).0, ERROR);
    let m = last_message("instantiated-get");
    let tau = f.which.vr("tau");
    assert!(
        m.contains(&format!(
            "tau (value reference {tau}) has no value before fmi3EnterInitializationMode: it is computed by the FMU (Output)"
        )),
        "{m}"
    );
}

#[test]
fn a_reset_instance_replays_bit_identically_to_a_fresh_one() {
    let (controller, plant) = abrupt_pair("reset");
    let reference = run(&controller, &plant, 0.0, 2000);
    assert_eq!(controller.set_f64(&["kp"], &[42.0]), OK);
    run(&controller, &plant, 2.0, 100);
    for f in [&controller, &plant] {
        assert_eq!(unsafe { fmi3Reset(f.c) }, OK);
        assert_eq!(f.state(), State::Instantiated);
    }
    assert_eq!(plant.set_i32(&["fault"], &[2]), OK);
    for f in [&controller, &plant] {
        assert_eq!(f.enter(0.0, None), OK);
        assert_eq!(f.exit(), OK);
    }
    assert_eq!(controller.get_f64(&["kp"]), vec![500.0], "start values are back");
    assert_eq!(run(&controller, &plant, 0.0, 2000), reference);
}

// Arrays and value references -----------------------------------------------------------------

#[test]
fn an_array_value_reference_moves_all_its_values_in_order() {
    let f = Fmu::ready(Which::Plant, "arrays");
    assert_eq!(f.set_f64(&["tau"], &[1.0, -2.0]), OK);
    assert_eq!(f.get_f64(&["tau"]), vec![1.0, -2.0]);
    assert_eq!(f.step(0.0, 0.5), OK);
    // Arrays and scalars mixed, the independent variable among them: values concatenated.
    let (vr, n) = f.vrs(&["q", "time", "tau"]);
    assert_eq!(n, 5);
    let mut out = vec![f64::NAN; n];
    assert_eq!(unsafe { fmi3GetFloat64(f.c, vr.as_ptr(), 3, out.as_mut_ptr(), n) }, OK);
    assert_eq!(out[2..], [0.5, 1.0, -2.0]);
    assert_eq!(out[..2], f.get_f64(&["q"])[..]);
    assert!(out[..2].iter().all(|x| x.is_finite() && *x != 0.0), "the torque moved the arm: {out:?}");
    // Int32 scalars go the same way (fault is fixed: set before initialisation).
    let g = Fmu::new(Which::Plant, "arrays-int32");
    assert_eq!(g.set_i32(&["fault"], &[1]), OK);
    assert_eq!(g.get_i32(&["fault"]), vec![1]);
}

#[test]
fn n_values_must_count_every_element_and_a_refused_set_stores_nothing() {
    let f = Fmu::ready(Which::Controller, "n-values");
    let q = f.which.vr("q");
    for (values, n) in [(&[0.5][..], 1), (&[0.5, 0.5, 0.5][..], 3)] {
        assert_eq!(unsafe { fmi3SetFloat64(f.c, [q].as_ptr(), 1, values.as_ptr(), n) }, ERROR);
        let m = last_message("n-values");
        assert_eq!(m, format!("fmi3SetFloat64: expects 2 values for these value references, got {n} (an array counts all its elements: q has 2)"));
        assert_eq!(f.state(), State::Terminated);
        assert_eq!(f.get_f64(&["q"]), vec![0.0, 0.0], "nothing stored");
        assert_eq!(unsafe { fmi3Reset(f.c) }, OK);
        assert_eq!(f.enter(0.0, None), OK);
        assert_eq!(f.exit(), OK);
    }
    // A get with too few values for the array is refused before anything is written.
    let mut out = [7.0];
    assert_eq!(unsafe { fmi3GetFloat64(f.c, [q].as_ptr(), 1, out.as_mut_ptr(), 1) }, ERROR);
    assert_eq!(out, [7.0]);
    assert!(last_message("n-values").contains("expects 2 values for these value references, got 1"));
}

#[test]
fn unknown_references_element_references_and_wrong_types_are_named() {
    let f = Fmu::ready(Which::Controller, "references");
    let mut v = [0.0; 2];
    assert_eq!(unsafe { fmi3GetFloat64(f.c, [999u32].as_ptr(), 1, v.as_mut_ptr(), 1) }, ERROR);
    assert!(
        last_message("references")
            .starts_with("fmi3GetFloat64: unknown value reference 999 (the model ArmController has no such variable"),
        "{}",
        last_message("references")
    );
    unsafe { fmi3Reset(f.c) };
    let law = f.which.vr("law");
    assert_eq!(unsafe { fmi3GetFloat64(f.c, [law].as_ptr(), 1, v.as_mut_ptr(), 1) }, ERROR);
    assert_eq!(
        last_message("references"),
        format!(
            "fmi3GetFloat64: value reference {law} (law) is of type Int32, not Float64: use fmi3GetInt32/fmi3SetInt32 for it"
        )
    );
    unsafe { fmi3Reset(f.c) };
    assert_eq!(f.set_bool(&["kp"], &[true]), ERROR);
    assert!(last_message("references").contains("(kp) is of type Float64, not Boolean"));
    unsafe { fmi3Reset(f.c) };
    assert_eq!(f.set_f64(&["time"], &[1.0]), ERROR);
    assert!(last_message("references").contains("cannot set time (value reference 1): it is the independent variable"));
    unsafe { fmi3Reset(f.c) };
    assert_eq!(f.set_f64(&["tau"], &[1.0, 1.0]), ERROR);
    assert!(
        last_message("references").contains(&format!(
            "cannot set tau[1] (element 1 of tau, value reference {}): it is computed by the FMU",
            f.which.vr("tau")
        )),
        "{}",
        last_message("references")
    );
}

#[test]
fn types_these_models_lack_are_a_no_op_without_references_and_an_error_naming_one() {
    let name = "no-such-type";
    let f = Fmu::ready(Which::Plant, name);
    unsafe {
        assert_eq!(fmi3GetFloat32(f.c, ptr::null(), 0, ptr::null_mut(), 0), OK);
        assert_eq!(fmi3SetInt64(f.c, ptr::null(), 0, ptr::null(), 0), OK);
        assert_eq!(fmi3GetBinary(f.c, ptr::null(), 0, ptr::null_mut(), ptr::null_mut(), 0), OK);
        assert_eq!(fmi3GetClock(f.c, ptr::null(), 0, ptr::null_mut()), OK);
        assert_eq!(
            fmi3GetIntervalDecimal(f.c, ptr::null(), 0, ptr::null_mut(), ptr::null_mut()),
            ERROR,
            "Initialization Mode only"
        );
    }
    let cases: [(Call, &str); 7] = [
        (
            |c| unsafe { fmi3GetFloat32(c, [2u32].as_ptr(), 1, [0f32; 2].as_mut_ptr(), 2) },
            "fmi3GetFloat32: value reference 2 (tau) is of type Float64, and these models have no Float32 variables (use fmi3GetFloat64/fmi3SetFloat64 for it)",
        ),
        (|c| unsafe { fmi3SetInt8(c, [999u32].as_ptr(), 1, [1i8].as_ptr(), 1) }, "fmi3SetInt8: unknown value reference 999: these models have no Int8 variables"),
        (|c| unsafe { fmi3GetUInt64(c, [999u32].as_ptr(), 1, [0u64].as_mut_ptr(), 1) }, "fmi3GetUInt64: unknown value reference 999: these models have no UInt64 variables"),
        (|c| unsafe { fmi3GetString(c, [999u32].as_ptr(), 1, [ptr::null()].as_mut_ptr(), 1) }, "fmi3GetString: unknown value reference 999: these models have no String variables"),
        (
            |c| unsafe { fmi3SetClock(c, [2u32].as_ptr(), 1, [true].as_ptr()) },
            "fmi3SetClock: value reference 2 (tau) is of type Float64, and these models have no Clock variables (use fmi3GetFloat64/fmi3SetFloat64 for it)",
        ),
        (|c| unsafe { fmi3GetFloat32(c, ptr::null(), 0, [0f32].as_mut_ptr(), 1) }, "fmi3GetFloat32: expects 0 values for these value references, got 1"),
        (|c| unsafe { fmi3GetInt16(c, [1u32].as_ptr(), 1, [0i16].as_mut_ptr(), 1) }, "fmi3GetInt16: value reference 1 (time) is of type Float64, and these models have no Int16 variables (use fmi3GetFloat64 for it)"),
    ];
    for (call, expected) in cases {
        assert_eq!(unsafe { fmi3Reset(f.c) }, OK);
        assert_eq!(f.enter(0.0, None), OK);
        assert_eq!(call(f.c), ERROR, "{expected}");
        assert_eq!(last_message(name), expected);
        assert_eq!(f.state(), State::Terminated);
    }
    // Clocks' intervals and shifts, in Initialization Mode: none.
    unsafe {
        fmi3Reset(f.c);
        assert_eq!(f.enter(0.0, None), OK);
        assert_eq!(fmi3GetShiftDecimal(f.c, ptr::null(), 0, ptr::null_mut()), OK);
        assert_eq!(fmi3SetIntervalDecimal(f.c, [3u32].as_ptr(), 1, [1.0].as_ptr()), ERROR);
        assert_eq!(
            last_message(name),
            "fmi3SetIntervalDecimal: value reference 3 (q) is no Clock: these models have no Clocks"
        );
    }
}

#[test]
fn functions_that_do_not_apply_say_why() {
    let cases: [(&str, Call, &str); 8] = [
        (
            "fmi3EnterEventMode",
            |c| unsafe { fmi3EnterEventMode(c) },
            "these FMUs have no Event Mode (hasEventMode=\"false\"",
        ),
        ("fmi3EnterConfigurationMode", |c| unsafe { fmi3EnterConfigurationMode(c) }, "no structural parameters"),
        (
            "fmi3GetOutputDerivatives",
            |c| unsafe { fmi3GetOutputDerivatives(c, [3u32].as_ptr(), 1, [1].as_ptr(), [0.0; 2].as_mut_ptr(), 2) },
            "maxOutputDerivativeOrder=\"0\"",
        ),
        (
            "fmi3GetDirectionalDerivative",
            |c| unsafe {
                fmi3GetDirectionalDerivative(c, ptr::null(), 0, ptr::null(), 0, ptr::null(), 0, ptr::null_mut(), 0)
            },
            "providesDirectionalDerivatives=\"false\"",
        ),
        (
            "fmi3GetAdjointDerivative",
            |c| unsafe {
                fmi3GetAdjointDerivative(c, ptr::null(), 0, ptr::null(), 0, ptr::null(), 0, ptr::null_mut(), 0)
            },
            "providesAdjointDerivatives=\"false\"",
        ),
        (
            "fmi3GetNumberOfVariableDependencies",
            |c| unsafe { fmi3GetNumberOfVariableDependencies(c, 3, &mut 0) },
            "providesPerElementDependencies=\"false\"",
        ),
        (
            "fmi3SetTime",
            |c| unsafe { fmi3SetTime(c, 1.0) },
            "illegal call in state Step Mode (a Model Exchange function: these FMUs are co-simulation only",
        ),
        (
            "fmi3UpdateDiscreteStates",
            |c| unsafe {
                fmi3UpdateDiscreteStates(c, &mut false, &mut false, &mut false, &mut false, &mut false, &mut 0.0)
            },
            "illegal call in state Step Mode (allowed only in Event Mode",
        ),
    ];
    for (function, call, expected) in cases {
        let name = format!("not-applying-{function}");
        let f = Fmu::ready(Which::Plant, &name);
        assert_eq!(call(f.c), ERROR, "{function}");
        let m = last_message(&name);
        assert!(m.starts_with(&format!("{function}: ")) && m.contains(expected), "{m}");
        // Never an abort: the instance is Terminated and can be reset.
        assert_eq!(f.state(), State::Terminated);
        assert_eq!(unsafe { fmi3Reset(f.c) }, OK);
    }
}

// Bad input ------------------------------------------------------------------------------------

#[test]
fn null_instances_and_null_arrays_are_errors() {
    let mut v = [0.0; 2];
    let (mut b, mut t) = (false, 0.0);
    unsafe {
        assert_eq!(fmi3GetFloat64(ptr::null_mut(), [1u32].as_ptr(), 1, v.as_mut_ptr(), 2), ERROR);
        assert_eq!(fmi3DoStep(ptr::null_mut(), 0.0, 1e-3, true, &mut b, &mut b, &mut b, &mut t), ERROR);
        assert_eq!(fmi3Reset(ptr::null_mut()), ERROR);
        fmi3FreeInstance(ptr::null_mut());
    }
    let f = Fmu::ready(Which::Controller, "null");
    let cases: [(Call, &str); 7] = [
        (
            |c| unsafe { fmi3GetFloat64(c, ptr::null(), 1, [0.0; 2].as_mut_ptr(), 2) },
            "fmi3GetFloat64: valueReferences[] is NULL but 1 elements were announced",
        ),
        (
            |c| unsafe { fmi3SetFloat64(c, [2u32].as_ptr(), 1, ptr::null(), 2) },
            "fmi3SetFloat64: values[] is NULL but 2 elements were announced",
        ),
        (
            // The count is checked against the variables before the buffer is touched.
            |c| unsafe { fmi3GetFloat64(c, [2u32].as_ptr(), 1, [0.0; 2].as_mut_ptr(), usize::MAX) },
            "fmi3GetFloat64: expects 2 values for these value references, got 18446744073709551615 (an array counts all its elements: q has 2)",
        ),
        (
            |c| unsafe { fmi3DoStep(c, 0.0, 1e-3, true, &mut false, &mut false, &mut false, ptr::null_mut()) },
            "fmi3DoStep: lastSuccessfulTime is NULL",
        ),
        (|c| unsafe { fmi3GetFMUState(c, ptr::null_mut()) }, "fmi3GetFMUState: FMUState is NULL"),
        (|c| unsafe { fmi3SetFMUState(c, ptr::null_mut()) }, "fmi3SetFMUState: FMUState is NULL"),
        (
            |c| unsafe { fmi3SetDebugLogging(c, true, 1, [ptr::null()].as_ptr()) },
            "fmi3SetDebugLogging: a category name is NULL",
        ),
    ];
    for (call, expected) in cases {
        assert_eq!(call(f.c), ERROR, "{expected}");
        assert_eq!(last_message("null"), expected);
        unsafe { fmi3Reset(f.c) };
        assert_eq!(f.enter(0.0, None), OK);
        assert_eq!(f.exit(), OK);
    }
    // Nothing was stepped by the refused step.
    assert_eq!(f.get_f64(&["time"]), vec![0.0]);
    // No value references with NULL arrays is a legal no-op.
    assert_eq!(unsafe { fmi3SetFloat64(f.c, ptr::null(), 0, ptr::null(), 0) }, OK);
}

#[test]
fn instantiation_refuses_what_it_cannot_serve_and_logs_why() {
    let env = Box::new(CString::new("instantiate").unwrap());
    let name = env.as_c_str().to_owned();
    let token = CString::new(Which::Plant.guid()).unwrap();
    let environment = &*env as *const CString as fmi3InstanceEnvironment;
    unsafe {
        let me = fmi3InstantiateModelExchange(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
            false,
            false,
            environment,
            Some(log_message),
        );
        assert!(me.is_null());
        assert!(
            last_message("instantiate").contains("fmi3InstantiateModelExchange: these FMUs are co-simulation only"),
            "{}",
            last_message("instantiate")
        );
        let se = fmi3InstantiateScheduledExecution(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
            false,
            false,
            environment,
            Some(log_message),
            None,
            None,
            None,
        );
        assert!(se.is_null());
        assert!(last_message("instantiate")
            .contains("fmi3InstantiateScheduledExecution: these FMUs are co-simulation only"));
        // Without a logger there is nobody to tell, and nothing breaks.
        assert!(fmi3InstantiateModelExchange(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
            false,
            false,
            ptr::null_mut(),
            None
        )
        .is_null());

        assert!(instantiate(&name, "{not-our-guid}", false, &*env, Some(log_message)).is_null());
        assert!(last_message("instantiate").contains(
            "fmi3InstantiateCoSimulation: instantiationToken: GUID {not-our-guid} is none of ArmController's"
        ));
        assert!(instantiate(&name, Which::Plant.guid(), true, &*env, Some(log_message)).is_null());
        assert!(last_message("instantiate").contains("eventModeUsed = true, but these FMUs have no Event Mode"));
        let null_token = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            ptr::null(),
            ptr::null(),
            false,
            false,
            false,
            false,
            ptr::null(),
            0,
            environment,
            Some(log_message),
            None,
        );
        assert!(null_token.is_null());
        assert!(last_message("instantiate").contains("the instantiationToken is NULL"));
        let intermediate = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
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
        assert!(last_message("instantiate").contains("providesIntermediateUpdate=\"false\""));
        let blank = CString::new("  ").unwrap();
        assert!(instantiate(&blank, Which::Plant.guid(), false, &*env, Some(log_message)).is_null());
        assert!(last_message("instantiate").contains("the instance name is NULL, empty or blank"));

        // A NULL logMessage is allowed in FMI 3.0: the instance works, its messages are dropped.
        let c = instantiate(&name, Which::Plant.guid(), false, ptr::null(), None);
        assert!(!c.is_null());
        let n = messages("instantiate").len();
        assert_eq!(fmi3DoStep(c, 0.0, 1e-3, true, &mut false, &mut false, &mut false, &mut 0.0), ERROR);
        assert_eq!(messages("instantiate").len(), n);
        fmi3FreeInstance(c);
        // earlyReturnAllowed is accepted (and the FMU never returns early); a resource path is
        // passed on as a plain path.
        let resources = CString::new("/tmp/some fmu/resources/").unwrap();
        let c = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            resources.as_ptr(),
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
        assert!(!c.is_null());
        fmi3FreeInstance(c);
    }
}

#[test]
fn absurd_steps_and_times_are_refused() {
    let name = "absurd-steps";
    let f = Fmu::new(Which::Plant, name);
    let init = |f: &Fmu| {
        assert_eq!(f.enter(0.0, Some(1.0)), OK);
        assert_eq!(f.exit(), OK);
    };
    init(&f);
    for (t, h, expected) in [
        (0.0, 0.0, "communicationStepSize = 0 must be positive and finite"),
        (0.0, -1e-3, "communicationStepSize = -0.001 must be positive"),
        (0.0, f64::NAN, "communicationStepSize = NaN"),
        (0.0, f64::INFINITY, "communicationStepSize = inf"),
        (0.0, 1e300, "a step to t = 1e300 passes the stop time 1 set by fmi3EnterInitializationMode"),
        (0.5, 1e-3, "currentCommunicationPoint = 0.5 differs from the FMU's time 0"),
        (f64::NAN, 1e-3, "currentCommunicationPoint = NaN"),
    ] {
        let (status, _, _, _, last) = f.step_outputs(t, h);
        assert_eq!(status, ERROR, "{t} {h}");
        let m = last_message(name);
        assert!(m.starts_with("fmi3DoStep: ") && m.contains(expected), "{m}");
        assert_eq!(last, 0.0);
        assert_eq!(unsafe { fmi3Reset(f.c) }, OK);
        init(&f);
    }
    // A step below the time resolution at t.
    let g = Fmu::new(Which::Plant, "absurd-small");
    assert_eq!(g.enter(1e6, None), OK);
    assert_eq!(g.exit(), OK);
    assert_eq!(g.step(1e6, 1e-12), ERROR);
    assert!(last_message("absurd-small").contains("does not advance the time in double precision"));
    // Landing on the stop time after ten rounded additions is allowed; past it is not.
    let mut t = 0.0;
    for _ in 0..10 {
        assert_eq!(f.step(t, 0.1), OK, "{}", last_message(name));
        t += 0.1;
    }
    assert_eq!(f.step(t, 1e-3), ERROR);
}

#[test]
fn nan_and_out_of_range_values_are_refused_naming_the_element_and_nothing_is_stored() {
    let name = "nan-values";
    let f = Fmu::ready(Which::Controller, name);
    let cases: [(&str, [f64; 2], &str); 3] = [
        ("q", [f64::NAN, 0.0], "q[1] (element 1 of q, value reference 2) = NaN is not a finite number"),
        ("q", [0.0, f64::INFINITY], "q[2] (element 2 of q, value reference 2) = inf is not a finite number"),
        (
            "tau_max",
            [1.0, -1.0],
            "tau_max[2] (element 2 of tau_max, value reference 35) = -1 lies outside its declared range [0, inf]",
        ),
    ];
    for (variable, values, expected) in cases {
        let before = f.get_f64(&[variable]);
        assert_eq!(f.set_f64(&[variable], &values), ERROR);
        let m = last_message(name);
        assert!(m.starts_with("fmi3SetFloat64: ") && m.contains(expected), "{m}");
        assert_eq!(f.get_f64(&[variable]), before, "nothing stored");
        unsafe { fmi3Reset(f.c) };
        assert_eq!(f.enter(0.0, None), OK);
        assert_eq!(f.exit(), OK);
    }
    unsafe { fmi3Reset(f.c) };
    for (start, stop, expected) in
        [(f64::NAN, None, "startTime = NaN is not finite"), (0.0, Some(f64::NAN), "stopTime = NaN must be finite")]
    {
        assert_eq!(f.enter(start, stop), ERROR);
        assert!(last_message(name).contains(expected), "{}", last_message(name));
        unsafe { fmi3Reset(f.c) };
    }
    assert_eq!(f.set_i32(&["law"], &[4]), ERROR);
    let law =
        format!("law (value reference {}) = 4 lies outside its declared range [1, 3]", Which::Controller.vr("law"));
    assert!(last_message(name).contains(&law), "{}", last_message(name));
}

#[test]
fn debug_logging_honours_categories_and_escapes_hashes() {
    let name = "logging";
    let f = Fmu::ready(Which::Plant, name);
    let n = messages(name).len();
    assert_eq!(f.step(0.0, 1e-3), OK);
    assert_eq!(messages(name).len(), n, "calls are not logged by default");
    let calls = CString::new("logCalls").unwrap();
    assert_eq!(unsafe { fmi3SetDebugLogging(f.c, true, 1, [calls.as_ptr()].as_ptr()) }, OK);
    assert_eq!(f.step(1e-3, 1e-3), OK);
    let last = logged(name).pop().unwrap();
    assert!(
        last.message.starts_with("fmi3DoStep (currentCommunicationPoint=0.001")
            && last.message.ends_with("in state Step Mode"),
        "{last:?}"
    );
    assert_eq!((last.status, last.category.as_str()), (OK, "logCalls"));
    assert_eq!(unsafe { fmi3SetDebugLogging(f.c, false, 0, ptr::null()) }, OK);
    let n = messages(name).len();
    assert_eq!(f.step(2e-3, 1e-3), OK);
    assert_eq!(messages(name).len(), n);
    // An unknown name is refused; its '#' reaches the host escaped ("##"), its '%' intact.
    let bogus = CString::new("log#1 100%").unwrap();
    assert_eq!(unsafe { fmi3SetDebugLogging(f.c, true, 1, [bogus.as_ptr()].as_ptr()) }, ERROR);
    let last = logged(name).pop().unwrap();
    assert!(last.message.contains("unknown log category \"log##1 100%\""), "{last:?}");
    assert_eq!((last.status, last.category.as_str()), (ERROR, "logStatusError"));
}

// FMU states ------------------------------------------------------------------------------------

#[test]
fn a_state_saved_at_5_s_replays_bit_identically_in_the_same_and_a_fresh_instance() {
    let (controller, plant) = abrupt_pair("state");
    run(&controller, &plant, 0.0, 5000);
    let saved = [get_state(&controller), get_state(&plant)];
    let bytes = [serialize(&controller, saved[0]), serialize(&plant, saved[1])];
    let first = run(&controller, &plant, 5.0, 5000); // to 10 s, across the fault onset

    for (f, s) in [(&controller, saved[0]), (&plant, saved[1])] {
        assert_eq!(unsafe { fmi3SetFMUState(f.c, s) }, OK);
    }
    assert_eq!(run(&controller, &plant, 5.0, 5000), first, "same instance, in-memory state");

    let (fresh_c, fresh_p) = (Fmu::new(Which::Controller, "state-fresh-c"), Fmu::new(Which::Plant, "state-fresh-p"));
    for (f, b) in [(&fresh_c, &bytes[0]), (&fresh_p, &bytes[1])] {
        let (status, s) = deserialize(f, b);
        assert_eq!(status, OK, "{}", last_message(&f.name));
        assert_eq!(unsafe { fmi3SetFMUState(f.c, s) }, OK);
        assert_eq!(f.state(), State::StepComplete);
        free_state(f, s);
    }
    assert_eq!(run(&fresh_c, &fresh_p, 5.0, 5000), first, "fresh instance, deserialized state");
    free_state(&controller, saved[0]);
    free_state(&plant, saved[1]);
}

#[test]
fn a_state_serialized_through_fmi2_continues_in_fmi3_and_its_fmi2_states_map_onto_fmi3_ones() {
    use fmi_sys::fmi2::*;
    use ftc_fmu::fmi2::*;
    let callbacks = fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: ptr::null_mut(),
    };
    let (name, guid) = (CString::new("fmi2-source").unwrap(), CString::new(Which::Plant.guid()).unwrap());
    let serialized = |error: bool| unsafe {
        let c = fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), ptr::null(), &callbacks, 0, 0);
        fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(c);
        fmi2ExitInitializationMode(c);
        fmi2SetReal(c, [1u32, 2].as_ptr(), 2, [3.0, -1.0].as_ptr());
        assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), fmi2Status_fmi2OK);
        if error {
            assert_eq!(fmi2DoStep(c, 7.0, 0.5, 1), fmi2Status_fmi2Error); // FMI 2.0's Error state
        }
        let mut s: fmi2FMUstate = ptr::null_mut();
        fmi2GetFMUstate(c, &mut s);
        let mut size = 0;
        fmi2SerializedFMUstateSize(c, s, &mut size);
        let mut bytes = vec![0u8; size];
        fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr() as *mut fmi2Byte, size);
        fmi2DoStep(c, 0.5, 0.5, 1);
        let mut q = [0.0; 2];
        fmi2GetReal(c, [3u32, 4].as_ptr(), 2, q.as_mut_ptr());
        fmi2FreeFMUstate(c, &mut s);
        fmi2FreeInstance(c);
        (bytes, q)
    };
    let (bytes, q_fmi2) = serialized(false);
    let f = Fmu::new(Which::Plant, "fmi2-to-fmi3");
    let (status, s) = deserialize(&f, &bytes);
    assert_eq!(status, OK, "{}", last_message("fmi2-to-fmi3"));
    assert_eq!(unsafe { fmi3SetFMUState(f.c, s) }, OK);
    assert_eq!(f.state(), State::StepComplete);
    assert_eq!(f.step(0.5, 0.5), OK);
    assert_eq!(f.get_f64(&["q"]), q_fmi2);
    // An FMI 2.0 instance saved in its Error state is Terminated in FMI 3.0.
    let (bytes, _) = serialized(true);
    let (status, s2) = deserialize(&f, &bytes);
    assert_eq!(status, OK);
    assert_eq!(unsafe { fmi3SetFMUState(f.c, s2) }, OK);
    assert_eq!(f.state(), State::Terminated);
    free_state(&f, s);
    free_state(&f, s2);
}

#[test]
fn truncated_corrupted_and_foreign_serialized_states_are_refused() {
    let (controller, plant) = abrupt_pair("bad-state");
    run(&controller, &plant, 0.0, 10);
    let s = get_state(&plant);
    let good = serialize(&plant, s);
    assert_eq!(deserialize(&plant, &good).0, OK);
    let mut corrupted = good.clone();
    corrupted[good.len() / 2] ^= 0x40;
    let c_state = get_state(&controller);
    let foreign = serialize(&controller, c_state);
    let cases: [(&[u8], &str); 5] = [
        (&good[..good.len() - 9], "truncated"),
        (&corrupted, "corrupted (checksum mismatch)"),
        (&foreign, "belongs to another model"),
        (b"not a state at all", "bad magic"),
        (&[], "bad magic"),
    ];
    for (bytes, expected) in cases {
        let (status, out) = deserialize(&plant, bytes);
        assert_eq!(status, ERROR, "{expected}");
        assert!(out.is_null());
        assert!(last_message("bad-state-plant").contains(expected), "{}", last_message("bad-state-plant"));
        assert_eq!(plant.state(), State::Terminated);
        assert_eq!(unsafe { fmi3SetFMUState(plant.c, s) }, OK, "restoring a good state recovers from the error");
        assert_eq!(plant.state(), State::StepComplete);
    }
    // A state of the other model cannot be set either.
    assert_eq!(unsafe { fmi3SetFMUState(plant.c, c_state) }, ERROR);
    assert!(last_message("bad-state-plant").contains("belongs to the model with instantiationToken"));
    free_state(&controller, c_state);
    free_state(&plant, s);
}

// Panics and threads -----------------------------------------------------------------------------

#[test]
fn a_panic_is_caught_logged_and_returned_as_fatal_and_leaves_other_instances_alone() {
    let f = Fmu::ready(Which::Controller, "panic");
    let other = Fmu::ready(Which::Controller, "panic-bystander");
    let status = unsafe { testing::guarded(f.c, Function::GetFloat64, || panic!("index out of range at 100%")) };
    assert_eq!(status, FATAL);
    let last = logged("panic").pop().unwrap();
    assert!(
        last.message.starts_with("fmi3GetFloat64: internal error, the instance is unusable: index out of range at 100% (at tests/fmi3_conformance.rs:"),
        "{last:?}"
    );
    assert_eq!((last.status, last.category.as_str()), (FATAL, "logStatusFatal"));
    assert_eq!(f.state(), State::Fatal);
    assert_eq!(f.step(0.0, 1e-3), ERROR, "a fatal instance refuses work");
    assert_eq!(last_message("panic"), "fmi3DoStep: illegal call in state Fatal");
    assert_eq!(unsafe { fmi3Reset(f.c) }, ERROR);
    assert_eq!(f.state(), State::Fatal);
    assert_eq!(other.step(0.0, 1e-3), OK);
}

#[test]
fn eight_parallel_instance_pairs_equal_sequential_runs_bit_for_bit() {
    let run_pair = |k: usize| {
        let controller = Fmu::new(Which::Controller, &format!("threads-c{k}"));
        let plant = Fmu::new(Which::Plant, &format!("threads-p{k}"));
        // Different parameters per pair, so that shared state would show.
        assert_eq!(controller.set_i32(&["law"], &[1 + (k % 3) as i32]), OK);
        assert_eq!(controller.set_f64(&["kp"], &[400.0 + 20.0 * k as f64]), OK);
        assert_eq!(plant.set_i32(&["fault"], &[(k % 3) as i32]), OK);
        for f in [&controller, &plant] {
            assert_eq!(f.enter(0.0, None), OK);
            assert_eq!(f.exit(), OK);
        }
        run(&controller, &plant, 0.0, 3000)
    };
    let sequential: Vec<_> = (0..8).map(run_pair).collect();
    let parallel: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..8).map(|k| s.spawn(move || run_pair(k))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(parallel, sequential);
    assert_ne!(sequential[0], sequential[1]);
}

#[test]
fn every_model_instantiates_initialises_and_steps_with_its_start_values() {
    for which in Which::ALL {
        let name = format!("start-{which:?}");
        let f = Fmu::ready(which, &name);
        assert_eq!(f.step(0.0, 0.1), OK, "{}", last_message(&name));
        let layout = which.layout();
        for v in layout.variables.iter().filter(|v| v.kind() == ftc_fmu::fmu::description::Kind::Real) {
            let values = f.get_f64(&[v.name]);
            assert!(values.len() == v.size() && values.iter().all(|x| x.is_finite()), "{}: {values:?}", v.name);
        }
    }
}
