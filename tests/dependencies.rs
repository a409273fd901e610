//! The dependencies every description declares are what the code computes: each known (input or
//! parameter) is perturbed through the C ABI, and every output that moves must list it, at
//! communication points (Outputs) and in Initialization Mode (InitialUnknowns). A host builds its
//! evaluation order and finds algebraic loops from these lists; one that left out a real
//! dependency would make it read stale values, one that listed a false input dependency makes it
//! see loops that are not there (OMSimulator iterated the two-FMU loop on ArmPlant's).

mod common;
use common::*;
use fmi_sys::fmi2::*;
use ftc_fmu::fmi2::*;
use ftc_fmu::fmu::description::{Causality, Kind, Scalar, Variability};

/// A nearby value `v` accepts, other than `x`.
fn perturbed(v: &Scalar, x: f64) -> Option<f64> {
    match v.kind {
        Kind::Boolean => Some(if x != 0.0 { 0.0 } else { 1.0 }),
        Kind::Integer => [x + 1.0, x - 1.0].into_iter().find(|y| *y >= v.min && *y <= v.max),
        Kind::Real => {
            let y = x + 1e-3 * x.abs().max(1e-2);
            let y = if y <= v.max { y } else { x - 1e-3 * x.abs().max(1e-2) };
            (y >= v.min && y <= v.max && y != x).then_some(y)
        }
    }
}

fn set(f: &Fmu, v: &Scalar, x: f64) -> fmi2Status {
    let name = [v.name.as_str()];
    match v.kind {
        Kind::Real => f.set_real(&name, &[x]),
        Kind::Integer => f.set_integer(&name, &[x as i32]),
        Kind::Boolean => f.set_boolean(&name, &[x != 0.0]),
    }
}

fn get(f: &Fmu, v: &Scalar) -> f64 {
    let vr = [v.value_reference];
    unsafe {
        match v.kind {
            Kind::Real => {
                let mut x = 0.0;
                assert_eq!(fmi2GetReal(f.c, vr.as_ptr(), 1, &mut x), OK, "{}", last_message(&f.name));
                x
            }
            Kind::Integer => {
                let mut x = 0;
                assert_eq!(fmi2GetInteger(f.c, vr.as_ptr(), 1, &mut x), OK);
                x as f64
            }
            Kind::Boolean => {
                let mut x = 0;
                assert_eq!(fmi2GetBoolean(f.c, vr.as_ptr(), 1, &mut x), OK);
                (x != 0) as i32 as f64
            }
        }
    }
}

/// The unknowns that move when each settable known moves, from the state `f` is in: (known,
/// unknown) value references. `unknowns` says which variables count; `settable` which knowns
/// this state lets a host set.
fn observed(f: &Fmu, unknowns: impl Fn(&Scalar) -> bool, settable: impl Fn(&Scalar) -> bool) -> Vec<(u32, u32)> {
    let d = f.which.description();
    let read_all =
        || d.scalars.iter().filter(|v| unknowns(v)).map(|v| (v.value_reference, get(f, v))).collect::<Vec<_>>();
    let mut moved = Vec::new();
    for known in d.scalars.iter().filter(|v| v.causality.known() && settable(v)) {
        let before = read_all();
        let x = get(f, known);
        let Some(y) = perturbed(known, x) else { continue };
        // A value the model refuses (a gain beyond its limit) says nothing about dependencies.
        if set(f, known, y) != OK {
            continue;
        }
        for ((vr, a), (_, b)) in before.iter().zip(read_all()) {
            if a.to_bits() != b.to_bits() {
                moved.push((known.value_reference, *vr));
            }
        }
        assert_eq!(set(f, known, x), OK, "restoring {}", known.name);
        // Read once more after the last set, as a Gauss-Seidel master does.
        read_all();
    }
    moved
}

/// The configurations each model is checked in: its start values, and with the external
/// reference and a ramp (the paths the outputs take differ).
fn configurations(which: Which) -> Vec<Vec<(&'static str, f64)>> {
    let mut out = vec![vec![]];
    match which {
        Which::Controller => {
            out.push(vec![("reference", 2.0), ("ramp_time", 0.5)]);
            out.push(vec![("input_delay", 1.0), ("tau_f", 0.02), ("saturate", 1.0)]);
        }
        Which::ClosedLoop => out.push(vec![
            ("controller.reference", 2.0),
            ("controller.ramp_time", 0.5),
            ("plant.fault", 2.0),
            ("monitor.start", 0.0),
        ]),
        Which::Plant => out.push(vec![("fault", 2.0), ("abrupt.Tf[1]", 0.0), ("sensor.noise_std[1]", 1e-3)]),
        Which::RobotClosedLoop => {
            out.push(vec![
                ("controller.ramp_time", 0.5),
                ("plant.fault", 1.0),
                ("plant.incipient.Tf[1]", 0.0),
                ("monitor.start", 0.0),
            ]);
            // Without the ramp q_des(0) is q_ref(0): the window's first sample, and so its largest
            // error, moves with the reference at the first communication point.
            out.push(vec![("controller.ramp_time", 0.0), ("monitor.start", 0.0)]);
        }
        Which::RobotPlant | Which::PaperUrdfPlant => {
            out.push(vec![("fault", 1.0), ("incipient.Tf[1]", 0.0), ("incipient.theta[1]", 2.0)])
        }
        _ => out.push(vec![("ramp_time", 0.5)]),
    }
    out
}

/// An instance in this configuration, with inputs off their starts so that they matter.
fn configured(which: Which, name: &str, configuration: &[(&str, f64)]) -> Fmu {
    let f = Fmu::new(which, name);
    assert_eq!(f.setup(0.0, None), OK);
    for &(variable, x) in configuration {
        assert_eq!(set(&f, which.variable(variable), x), OK, "{variable}: {}", last_message(name));
    }
    f
}

fn inputs_off_start(f: &Fmu) {
    for (k, v) in f.which.description().scalars.iter().filter(|v| v.causality == Causality::Input).enumerate() {
        assert_eq!(set(f, v, 0.1 + 0.01 * k as f64), OK);
    }
}

#[test]
fn outputs_move_only_with_the_knowns_they_declare() {
    for which in Which::ALL {
        let d = which.description();
        let mut seen_inputs = Vec::new();
        for (c, configuration) in configurations(which).iter().enumerate() {
            let name = format!("deps-{which:?}-{c}");
            let f = configured(which, &name, configuration);
            assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
            inputs_off_start(&f);
            // Initialization Mode: every parameter can still be set; the initial unknowns are read.
            for (known, unknown) in observed(&f, |v| v.causality.computed(), |_| true) {
                let u = d.scalar(unknown).unwrap();
                assert!(
                    u.initial_dependencies.knowns.contains(&known),
                    "{which:?} {configuration:?}: the initial {} moves with {}, which its InitialUnknowns entry does not list",
                    u.name,
                    d.scalar(known).unwrap().name
                );
            }
            assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
            // At communication points: the first one (before any step: a controller's estimate
            // still follows q there), and one after a few steps. Inputs and tunable parameters.
            let settable = |v: &Scalar| v.causality == Causality::Input || v.variability == Variability::Tunable;
            let mut at_points = observed(&f, |v| v.causality == Causality::Output, settable);
            for k in 0..60 {
                assert_eq!(f.step(k as f64 * 1e-3, 1e-3), OK, "{}", last_message(&name));
            }
            at_points.extend(observed(&f, |v| v.causality == Causality::Output, settable));
            for (known, unknown) in at_points {
                let (u, k) = (d.scalar(unknown).unwrap(), d.scalar(known).unwrap());
                assert!(
                    u.dependencies.knowns.contains(&known),
                    "{which:?} {configuration:?}: {} moves with {} at a communication point, which its Outputs entry does not list",
                    u.name,
                    k.name
                );
                if k.causality == Causality::Input {
                    seen_inputs.push((known, unknown));
                }
            }
        }
        // The other way for inputs, which decide the algebraic loops a host sees: every input a
        // variable is declared to depend on moves some element of it in some configuration. By
        // base name: a chain's M(q) may decouple two joints structurally, which no declaration
        // made before the URDF is read can know. Not checked for outputs that move in steps only
        // where a threshold is crossed (the monitor's divergence flag and recovery time).
        let base = |name: &str| name.split('[').next().unwrap_or(name).to_string();
        let seen: Vec<(String, String)> = seen_inputs
            .iter()
            .map(|&(k, u)| (base(&d.scalar(k).unwrap().name), base(&d.scalar(u).unwrap().name)))
            .collect();
        let thresholds = ["monitor.diverged", "monitor.recovery_time"];
        for u in d
            .scalars
            .iter()
            .filter(|v| v.causality == Causality::Output && !thresholds.iter().any(|t| v.name.starts_with(t)))
        {
            for &known in u.dependencies.knowns.iter() {
                let k = d.scalar(known).unwrap();
                if k.causality == Causality::Input {
                    assert!(
                        seen.contains(&(base(&k.name), base(&u.name))),
                        "{which:?}: {} declares a dependency on the input {} that no configuration shows",
                        u.name,
                        k.name
                    );
                }
            }
        }
    }
}

#[test]
fn the_plants_outputs_depend_on_no_input_so_a_two_fmu_loop_has_no_algebraic_loop() {
    for which in [Which::Plant, Which::RobotPlant] {
        let d = which.description();
        for v in d.scalars.iter().filter(|v| v.causality.computed()) {
            let inputs = |deps: &ftc_fmu::fmu::description::Dependencies| {
                deps.knowns.iter().filter(|&&k| d.scalar(k).unwrap().causality == Causality::Input).count()
            };
            assert_eq!(inputs(&v.dependencies) + inputs(&v.initial_dependencies), 0, "{which:?} {}", v.name);
        }
    }
}
