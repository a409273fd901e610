//! The dependencies every description declares (its ModelStructure, as a host reads it) are what
//! the code computes, on every (version, model) pair: each known (input or parameter) element is
//! perturbed through the C ABI, and every output that moves must list it, at communication
//! points (Outputs) and in Initialization Mode (InitialUnknowns). A host builds its evaluation
//! order and finds algebraic loops from these lists; one that left out a real dependency would
//! make it read stale values, one that listed a false input dependency makes it see loops that
//! are not there (OMSimulator iterated the two-FMU loop on ArmPlant's).

use crate::host::models::loops;
use crate::host::{pairs, Causality, Host, Kind, Pair, Variability, Variable, OK};

/// A nearby value `v` accepts, other than `x`.
fn perturbed(v: &Variable, x: f64) -> Option<f64> {
    match v.kind {
        Kind::Boolean => Some(if x != 0.0 { 0.0 } else { 1.0 }),
        Kind::Int32 => [x + 1.0, x - 1.0].into_iter().find(|y| *y >= v.min && *y <= v.max),
        Kind::Float64 => {
            let y = x + 1e-3 * x.abs().max(1e-2);
            let y = if y <= v.max { y } else { x - 1e-3 * x.abs().max(1e-2) };
            (y >= v.min && y <= v.max && y != x).then_some(y)
        }
    }
}

/// Every element of the variables `unknowns` picks, with its value (as bits).
fn read_all(f: &dyn Host, unknowns: &dyn Fn(&Variable) -> bool) -> Vec<(u32, u64)> {
    f.description()
        .interface()
        .filter(|v| unknowns(v))
        .flat_map(|v| v.elements.iter().map(move |e| (v.value_reference, e)))
        .map(|(vr, e)| (vr, f.get_number(e).to_bits()))
        .collect()
}

/// The unknowns that move when each settable known element moves, from the state `f` is in:
/// (known, unknown) value references of the variables. `unknowns` says which variables count;
/// `settable` which knowns this state lets a host set.
fn observed(
    f: &dyn Host,
    unknowns: &dyn Fn(&Variable) -> bool,
    settable: &dyn Fn(&Variable) -> bool,
) -> Vec<(u32, u32)> {
    let d = f.description();
    let mut moved = Vec::new();
    for known in d.interface().filter(|v| v.causality.known() && settable(v)) {
        for element in &known.elements {
            let before = read_all(f, unknowns);
            let x = f.get_number(element);
            let Some(y) = perturbed(known, x) else { continue };
            // A value the model refuses (a gain beyond its limit) says nothing about dependencies.
            if f.set_number(element, y) != OK {
                continue;
            }
            for ((vr, a), (_, b)) in before.iter().zip(read_all(f, unknowns)) {
                if *a != b {
                    moved.push((known.value_reference, *vr));
                }
            }
            assert_eq!(f.set_number(element, x), OK, "{}: restoring {element}", f.pair());
            // Read once more after the last set, as a Gauss-Seidel master does.
            read_all(f, unknowns);
        }
    }
    moved
}

/// The configurations each model is checked in: its start values, and each of these where the
/// model has all the variables named (the paths the outputs take differ with the reference, a
/// ramp, the delay, a fault, noise and the monitor's window).
const CONFIGURATIONS: &[&[(&str, f64)]] = &[
    &[("reference", 2.0), ("ramp_time", 0.5)],
    &[("input_delay", 1.0), ("tau_f", 0.02), ("saturate", 1.0)],
    &[("ramp_time", 0.5)],
    &[("controller.reference", 2.0), ("controller.ramp_time", 0.5), ("plant.fault", 2.0), ("monitor.start", 0.0)],
    &[("fault", 2.0), ("abrupt.Tf[1]", 0.0), ("sensor.noise_std[1]", 1e-3)],
    &[("fault", 1.0), ("incipient.Tf[1]", 0.0), ("incipient.theta[1]", 2.0)],
    &[("controller.ramp_time", 0.5), ("plant.fault", 1.0), ("plant.incipient.Tf[1]", 0.0), ("monitor.start", 0.0)],
    // Without the ramp q_des(0) is q_ref(0): the window's first sample, and so its largest error,
    // moves with the reference at the first communication point.
    &[("controller.ramp_time", 0.0), ("monitor.start", 0.0)],
];

fn configurations(pair: Pair) -> Vec<Vec<(&'static str, f64)>> {
    let d = pair.description();
    let mut out = vec![vec![]];
    out.extend(
        CONFIGURATIONS.iter().filter(|c| c.iter().all(|(name, _)| d.resolve(name).is_some())).map(|c| c.to_vec()),
    );
    out
}

/// An instance in this configuration, with inputs off their starts so that they matter.
fn configured(pair: Pair, label: &str, configuration: &[(&str, f64)]) -> Box<dyn Host> {
    let f = pair.instantiate(label);
    for &(variable, x) in configuration {
        assert_eq!(f.set_number(variable, x), OK, "{pair} {variable}: {}", f.last_message());
    }
    f
}

fn inputs_off_start(f: &dyn Host) {
    let inputs: Vec<String> = f
        .description()
        .interface()
        .filter(|v| v.causality == Causality::Input)
        .flat_map(|v| v.elements.clone())
        .collect();
    for (k, element) in inputs.iter().enumerate() {
        assert_eq!(f.set_number(element, 0.1 + 0.01 * k as f64), OK, "{}: {element}", f.pair());
    }
}

/// Whether the listed dependencies (None: on every known) hold `known`.
fn lists(dependencies: &Option<Option<Vec<u32>>>, known: u32) -> bool {
    match dependencies {
        Some(Some(knowns)) => knowns.contains(&known),
        Some(None) => true,
        None => false,
    }
}

#[test]
fn outputs_move_only_with_the_knowns_they_declare() {
    for pair in pairs() {
        let d = pair.description();
        let name = |vr: u32| d.by_reference(vr).unwrap().name.clone();
        let mut seen_inputs = Vec::new();
        for (c, configuration) in configurations(pair).iter().enumerate() {
            let f = configured(pair, &format!("deps-{c}"), configuration);
            assert_eq!(f.enter(0.0, None), OK, "{pair} {configuration:?}: {}", f.last_message());
            inputs_off_start(&*f);
            // Initialization Mode: every parameter can still be set; the initial unknowns are read.
            for (known, unknown) in observed(&*f, &|v| v.causality.computed(), &|_| true) {
                let u = d.by_reference(unknown).unwrap();
                assert!(
                    lists(&u.initial_dependencies, known),
                    "{pair} {configuration:?}: the initial {} moves with {}, which its InitialUnknowns entry does not list",
                    u.name,
                    name(known)
                );
            }
            assert_eq!(f.exit(), OK, "{pair} {configuration:?}: {}", f.last_message());
            // At communication points: the first one (before any step: a controller's estimate
            // still follows q there), and one after a few steps. Inputs and tunable parameters.
            let settable = |v: &Variable| v.causality == Causality::Input || v.variability == Variability::Tunable;
            let outputs = |v: &Variable| v.causality == Causality::Output;
            let mut at_points = observed(&*f, &outputs, &settable);
            for k in 0..60 {
                assert_eq!(f.step(k as f64 * 1e-3, 1e-3), OK, "{pair}: {}", f.last_message());
            }
            at_points.extend(observed(&*f, &outputs, &settable));
            for (known, unknown) in at_points {
                let (u, k) = (d.by_reference(unknown).unwrap(), d.by_reference(known).unwrap());
                if !f.output_known(k) {
                    // This version's Outputs cannot list it (FMI 2.0's tunable parameters).
                    continue;
                }
                assert!(
                    lists(&u.dependencies, known),
                    "{pair} {configuration:?}: {} moves with {} at a communication point, which its Outputs entry does not list",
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
        let seen: Vec<(String, String)> = seen_inputs.iter().map(|&(k, u)| (base(&name(k)), base(&name(u)))).collect();
        let thresholds = ["monitor.diverged", "monitor.recovery_time"];
        for u in d
            .interface()
            .filter(|v| v.causality == Causality::Output && !thresholds.iter().any(|t| v.name.starts_with(t)))
        {
            let Some(Some(knowns)) = &u.dependencies else { continue };
            for &known in knowns {
                let k = d.by_reference(known).unwrap();
                if k.causality == Causality::Input {
                    assert!(
                        seen.contains(&(base(&k.name), base(&u.name))),
                        "{pair}: {} declares a dependency on the input {} that no configuration shows",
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
    for (_, plant) in loops() {
        for &version in &plant.versions {
            let pair = Pair { version, model: plant };
            let d = pair.description();
            let inputs = |deps: &Option<Option<Vec<u32>>>| match deps {
                None => 0,
                // Listed without a dependencies attribute: on every known, the inputs too.
                Some(None) => d.interface().filter(|k| k.causality == Causality::Input).count(),
                Some(Some(knowns)) => knowns
                    .iter()
                    .filter(|&&k| d.by_reference(k).expect("a known of the file").causality == Causality::Input)
                    .count(),
            };
            for v in d.interface().filter(|v| v.dependencies.is_some() || v.initial_dependencies.is_some()) {
                assert_eq!(inputs(&v.dependencies) + inputs(&v.initial_dependencies), 0, "{pair}: {}", v.name);
            }
        }
    }
}
