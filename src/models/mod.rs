//! One small file per FMU. A model declares nothing its XML does not: its variables come from the
//! tables build.rs generates, and it only maps them onto the core.

pub mod closed_loop;
pub mod codec;
pub mod controller;
pub mod description;
pub mod pass_through;
pub mod plant;

use crate::core::arm2::TwoLinkArm;
use crate::core::num::Nums;
use crate::core::Vector;
use codec::{StateReader, StateWriter};
use description::{ModelDescription, ValueStore};

/// The two Reals at these store slots (a per-joint parameter or signal).
pub(crate) fn pair(reals: &[f64], slots: [usize; 2]) -> Vector<2> {
    Vector::<2>::new(reals[slots[0]], reals[slots[1]])
}

/// The 2-DOF arm whose m1, m2, l1, l2, r1, r2, I1, I2, g sit at these store slots, checked.
pub(crate) fn two_link_arm(reals: &[f64], [m1, m2, l1, l2, r1, r2, i1, i2, g]: [usize; 9]) -> Result<TwoLinkArm, String> {
    let arm = TwoLinkArm {
        m1: reals[m1], m2: reals[m2], l1: reals[l1], l2: reals[l2], r1: reals[r1],
        r2: reals[r2], i1: reals[i1], i2: reals[i2], g: reals[g],
    };
    arm.check()?;
    Ok(arm)
}

/// Per-joint torque limits when `enabled`; `name` is the limit's variable, for the message.
pub(crate) fn torque_limit(enabled: bool, limit: Vector<2>, name: &str) -> Result<Option<Vector<2>>, String> {
    if !enabled {
        return Ok(None);
    }
    if limit.iter().any(|&l| !(l > 0.0)) {
        return Err(format!("{name} = {} must be positive to saturate", Nums(limit.as_slice())));
    }
    Ok(Some(limit))
}

/// Why a model refused a step; the model is left at its last good state.
#[derive(Debug, Clone, PartialEq)]
pub enum StepRefusal {
    /// This step cannot be taken, but a smaller one could (fmi2Discard).
    Discard(String),
    /// The model cannot continue from here (fmi2Error).
    Error(String),
}

/// What a step that succeeded wants the user to know (returned as fmi2Warning, once).
#[derive(Debug, Clone, PartialEq)]
pub struct StepWarning(pub String);

/// What the FMI layer saw of the master's calls since the last step. Most models ignore it; a
/// controller whose outputs depend on the order of sets and reads (input_delay) needs it.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Exchange {
    /// An input was set since the last step (or since initialisation).
    pub inputs_set: bool,
    /// Outputs were read at this communication point.
    pub outputs_read: bool,
    /// An input changed after outputs were read at this point: a Jacobi master, which reads
    /// every output after the step and only then hands over new inputs.
    pub input_changed_after_read: bool,
}

impl Exchange {
    /// An input was set; `changed` if it got another value than it had.
    pub fn record_input(&mut self, changed: bool) {
        self.inputs_set = true;
        self.input_changed_after_read |= changed && self.outputs_read;
    }
}

/// What the FMI layer needs of a model. Parameters and inputs live in the generated `Store`; the
/// model keeps the core objects built from them and its dynamic state.
pub trait Model: Clone + Send + 'static {
    type Store: ValueStore;
    const DESCRIPTION: &'static ModelDescription;

    /// Why these values cannot be simulated, if they cannot. Called on a tentative copy of the
    /// store before a set is committed, so that a rejected call stores nothing.
    fn check(store: &Self::Store) -> Result<(), String>;
    /// The model in its initial state for these values at `time`, or why there is none.
    fn initial(store: &Self::Store, time: f64) -> Result<Self, String>;
    /// Tunable parameters changed between steps: take them, keep the dynamic state; or say why
    /// they cannot be taken (and change nothing).
    fn retune(&mut self, store: &Self::Store) -> Result<(), String>;
    /// Writes the outputs at `time` from the dynamic state and the current inputs.
    fn update_outputs(&self, store: &mut Self::Store, time: f64, exchange: &Exchange);
    /// Advances the dynamic state from `time` to `time + h`, inputs held; the store's outputs
    /// are those at `time`.
    fn do_step(&mut self, store: &Self::Store, time: f64, h: f64, exchange: &Exchange) -> Result<Option<StepWarning>, StepRefusal>;
    /// Writes the dynamic state (everything not derived from the store), for serialization.
    fn save_state(&self, out: &mut StateWriter);
    /// A model with these values and the dynamic state `save_state` wrote.
    fn restore_state(store: &Self::Store, input: &mut StateReader) -> Result<Self, String>;
}
