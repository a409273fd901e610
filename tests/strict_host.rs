//! A host as strict as fmusim and OMSimulator: any status but OK from a call that was valid ends
//! the run. Every FMU, in both FMI versions (FMI 3.0 in both flavours), runs through the step patterns real masters use:
//! 1 ms, 1.5 ms and 0.5 ms steps, communication points that are a running sum of the step (so
//! they drift from the tick grid by rounding), and a closing step of 1e-13 s to reach the stop
//! time (OMSimulator's after 2000 sums of 1 ms). The master exchanges like OMSimulator writing
//! results: it reads the outputs after each step, hands over new inputs, reads them again.

mod common;
mod common3;

use ftc_fmu::fmu::description::{Causality, Kind, ModelDescription};

/// The step patterns: (step, steps, stop time). The running sum of 2000 steps of 1 ms ends at
/// 1.9999999999998905, and the master closes with the 1.1e-13 s left to the stop time 2.
const PATTERNS: [(f64, usize, f64); 4] = [(1e-3, 2000, 2.0), (1.5e-3, 200, 0.3), (0.5e-3, 400, 0.2), (0.1, 20, 2.0)];

/// Inputs to hand over at step k: small, different at every step (a controller sees its q move).
fn inputs(d: &ModelDescription, k: usize) -> Vec<(u32, f64)> {
    d.scalars
        .iter()
        .filter(|v| v.causality == Causality::Input && v.kind == Kind::Real)
        .enumerate()
        .map(|(i, v)| (v.value_reference, 1e-3 * ((k + i) % 7) as f64))
        .collect()
}

fn outputs(d: &ModelDescription) -> Vec<u32> {
    d.scalars
        .iter()
        .filter(|v| v.causality == Causality::Output && v.kind == Kind::Real)
        .map(|v| v.value_reference)
        .collect()
}

#[test]
fn every_fmi2_fmu_runs_every_step_pattern_with_ok_only() {
    use common::*;
    use fmi_sys::fmi2::*;
    use ftc_fmu::fmi2::*;
    for which in Which::ALL {
        let d = which.description();
        let outs = outputs(d);
        for (p, &(h, steps, stop)) in PATTERNS.iter().enumerate() {
            let name = format!("strict2-{which:?}-{p}");
            let f = Fmu::new(which, &name);
            let ok = |status: fmi2Status, what: &str| {
                assert_eq!(status, OK, "{which:?} pattern {p} {what}: {:?}", messages(&name));
            };
            ok(f.setup(0.0, Some(stop)), "setup");
            ok(unsafe { fmi2EnterInitializationMode(f.c) }, "enter");
            ok(unsafe { fmi2ExitInitializationMode(f.c) }, "exit");
            let mut values = vec![0.0; outs.len()];
            let mut t = 0.0;
            for k in 0..=steps {
                // Read (results), hand over, read again (the exchange), step.
                ok(unsafe { fmi2GetReal(f.c, outs.as_ptr(), outs.len(), values.as_mut_ptr()) }, "get");
                let (vr, x): (Vec<u32>, Vec<f64>) = inputs(d, k).into_iter().unzip();
                ok(unsafe { fmi2SetReal(f.c, vr.as_ptr(), vr.len(), x.as_ptr()) }, "set");
                ok(unsafe { fmi2GetReal(f.c, outs.as_ptr(), outs.len(), values.as_mut_ptr()) }, "get");
                assert!(values.iter().all(|x| x.is_finite()), "{which:?} pattern {p} at t = {t}: {values:?}");
                let step = if k == steps { stop - t } else { h };
                if step <= 0.0 {
                    break;
                }
                ok(f.step(t, step), &format!("step {k} from t = {t} by {step}"));
                t += step;
            }
        }
    }
}

#[test]
fn every_fmi3_fmu_in_both_flavours_runs_every_step_pattern_with_ok_only() {
    use common3::*;
    use fmi_sys::fmi3::*;
    use ftc_fmu::fmi3::*;
    use ftc_fmu::fmu::edition::Flavour;
    for (which, flavour) in Which::EVERY.into_iter().flat_map(|w| [(w, Flavour::Arrays), (w, Flavour::Scalars)]) {
        let layout = which.layout_in(flavour);
        let reals = |c: Causality| {
            let vars: Vec<_> =
                layout.variables.iter().filter(|v| v.causality() == c && v.kind() == Kind::Real).collect();
            (vars.iter().map(|v| v.value_reference).collect::<Vec<u32>>(), vars.iter().map(|v| v.size()).sum::<usize>())
        };
        let (outs, n_outs) = reals(Causality::Output);
        let (ins, n_ins) = reals(Causality::Input);
        for (p, &(h, steps, stop)) in PATTERNS.iter().enumerate() {
            let name = format!("strict3-{which:?}-{flavour:?}-{p}");
            let f = Fmu::new_in(which, flavour, &name);
            let ok = |status: fmi3Status, what: &str| {
                assert_eq!(status, OK, "{which:?} {flavour:?} pattern {p} {what}: {:?}", messages(&name));
            };
            ok(f.enter(0.0, Some(stop)), "enter");
            ok(f.exit(), "exit");
            let mut values = vec![0.0; n_outs];
            let mut t = 0.0;
            for k in 0..=steps {
                ok(unsafe { fmi3GetFloat64(f.c, outs.as_ptr(), outs.len(), values.as_mut_ptr(), n_outs) }, "get");
                let x: Vec<f64> = (0..n_ins).map(|i| 1e-3 * ((k + i) % 7) as f64).collect();
                ok(unsafe { fmi3SetFloat64(f.c, ins.as_ptr(), ins.len(), x.as_ptr(), n_ins) }, "set");
                ok(unsafe { fmi3GetFloat64(f.c, outs.as_ptr(), outs.len(), values.as_mut_ptr(), n_outs) }, "get");
                assert!(values.iter().all(|x| x.is_finite()), "{which:?} pattern {p} at t = {t}: {values:?}");
                let step = if k == steps { stop - t } else { h };
                if step <= 0.0 {
                    break;
                }
                ok(f.step(t, step), &format!("step {k} from t = {t} by {step}"));
                t += step;
            }
        }
    }
}
