//! The PassThrough FMU: y[i] = u[(i − 1) mod 2 + 1]. It does no work, so a master that drives two
//! of them in the arm loop's call pattern (2 inputs, 8 or 12 outputs read per step) measures its
//! own overhead (bench/closed_loop.py). Packaged under target/fmu/bench/.

use super::entry::ModelEntry;
use crate::fmu::codec::{StateReader, StateWriter};
use crate::fmu::declaration::{Declaration, Entry, NoFacts, ALL_VARIANTS};
use crate::fmu::description::{Experiment, Header, ModelDescription};
use crate::fmu::edition::FmiVersion;
use crate::fmu::model::{Exchange, FixedModel, Model, StepRefusal, StepWarning};
use crate::fmu::store::{Values, ValuesMut};
use std::sync::LazyLock;

#[rustfmt::skip]
const VARIABLES: &[Entry] = &[
    Entry::real("u").vector(2).input().describe("First input|Second input"),
    Entry::real("y").vector(12).output().depends_on(&["u"]).describe("Copy of u[1]|Copy of u[2]|Copy of u[1]|Copy of u[2]|Copy of u[1]|Copy of u[2]|Copy of u[1]|Copy of u[2]|Copy of u[1]|Copy of u[2]|Copy of u[1]|Copy of u[2]"),
];

const DECLARATION: Declaration = Declaration { entries: VARIABLES, variant: ALL_VARIANTS, joints: 0 };
const U: [usize; 2] = DECLARATION.slots("u");
const Y: [usize; 12] = DECLARATION.slots("y");

/// The interface, built and sealed once per process.
pub static DESCRIPTION: LazyLock<ModelDescription> = LazyLock::new(|| {
    let header = Header {
        model_identifier: "PassThrough".into(),
        description: "Benchmark helper: copies its two inputs to twelve outputs".into(),
        experiment: Experiment { start: 0.0, stop: 30.0, step: 0.001 },
        fixed_internal_step_size: None,
    };
    DECLARATION.describe(header, &NoFacts).seal(&[]).expect("the declaration passes its checks")
});

#[derive(Debug, Clone, PartialEq)]
pub struct PassThrough;

impl Model for PassThrough {
    type Resources = ();

    fn check(_: (), _: Values) -> Result<(), String> {
        Ok(())
    }
    fn initial(_: (), _: ValuesMut, _: f64) -> Result<Self, String> {
        Ok(PassThrough)
    }
    fn retune(&mut self, _: Values) -> Result<(), String> {
        Ok(())
    }
    fn update_outputs(&self, values: ValuesMut, _: f64, _: &Exchange) {
        for (k, &slot) in Y.iter().enumerate() {
            values.real[slot] = values.real[U[k % 2]];
        }
    }
    fn do_step(&mut self, _: ValuesMut, _: f64, _: f64, _: &Exchange) -> Result<Option<StepWarning>, StepRefusal> {
        Ok(None)
    }
    fn save_state(&self, _: &mut StateWriter) {}
    fn restore_state(_: (), _: Values, _: f64, _: &mut StateReader) -> Result<Self, String> {
        Ok(PassThrough)
    }
}

impl FixedModel for PassThrough {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }
}

/// The FMU's overview in its documentation.
const OVERVIEW: &str = "A benchmark helper that copies its two inputs to twelve outputs and does nothing else: \
            driving two of them in the arm loop's call pattern measures a master's own overhead.";

/// Only for the benchmarks' FMI 2.0 masters, apart from the FMUs users take.
pub const ENTRY: ModelEntry =
    ModelEntry { versions: &[FmiVersion::Fmi2], folder: "bench", ..ModelEntry::of::<PassThrough>(OVERVIEW) };
