//! A host as strict as fmusim and OMSimulator: any status but OK from a call that was valid ends
//! the run. Every (version, model) pair runs through the step patterns real masters use: 1 ms,
//! 1.5 ms and 0.5 ms steps, communication points that are a running sum of the step (so they
//! drift from the tick grid by rounding), and a closing step of 1e-13 s to reach the stop time
//! (OMSimulator's after 2000 sums of 1 ms). The master exchanges like OMSimulator writing
//! results: it reads the outputs after each step, hands over new inputs, reads them again.

use crate::host::{pairs, Causality, Host, Kind, Status, OK};

/// The step patterns: (step, steps, stop time). The running sum of 2000 steps of 1 ms ends at
/// 1.9999999999998905, and the master closes with the 1.1e-13 s left to the stop time 2.
const PATTERNS: [(f64, usize, f64); 4] = [(1e-3, 2000, 2.0), (1.5e-3, 200, 0.3), (0.5e-3, 400, 0.2), (0.1, 20, 2.0)];

/// The Real variables of this causality (whole), their value references and values' count.
fn reals(f: &dyn Host, causality: Causality) -> (Vec<u32>, usize) {
    let vars: Vec<_> =
        f.description().interface().filter(|v| v.causality == causality && v.kind == Kind::Float64).collect();
    (vars.iter().map(|v| v.value_reference).collect(), vars.iter().map(|v| v.size()).sum())
}

#[test]
fn every_fmu_in_every_version_runs_every_step_pattern_with_ok_only() {
    for pair in pairs() {
        for (p, &(h, steps, stop)) in PATTERNS.iter().enumerate() {
            let f = pair.instantiate(&format!("strict-{p}"));
            let ok = |status: Status, what: &str| {
                assert_eq!(status, OK, "{pair} pattern {p} {what}: {:?}", f.messages());
            };
            let (outs, n_outs) = reals(&*f, Causality::Output);
            let (ins, n_ins) = reals(&*f, Causality::Input);
            ok(f.enter(0.0, Some(stop)), "enter");
            ok(f.exit(), "exit");
            let mut values = vec![0.0; n_outs];
            let mut t = 0.0;
            for k in 0..=steps {
                // Read (results), hand over, read again (the exchange), step.
                ok(f.get_f64_ptr(outs.as_ptr(), outs.len(), values.as_mut_ptr(), n_outs), "get");
                let x: Vec<f64> = (0..n_ins).map(|i| 1e-3 * ((k + i) % 7) as f64).collect();
                ok(f.set_f64_ptr(ins.as_ptr(), ins.len(), x.as_ptr(), n_ins), "set");
                ok(f.get_f64_ptr(outs.as_ptr(), outs.len(), values.as_mut_ptr(), n_outs), "get");
                assert!(values.iter().all(|x| x.is_finite()), "{pair} pattern {p} at t = {t}: {values:?}");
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
