//! The contract between a model and the FMI layers: what a model does, whatever FMI version
//! calls it ([`Model`]), and what a step says ([`StepRefusal`], [`StepWarning`], [`Exchange`]).

use super::codec::{StateReader, StateWriter};
use super::description::ModelDescription;
use super::store::{Values, ValuesMut};

/// Why a model refused a step; the model is left at its last good state.
#[derive(Debug, Clone, PartialEq)]
pub enum StepRefusal {
    /// This step cannot be taken, but a smaller one could (fmi2Discard).
    Discard(String),
    /// The model cannot continue from here (fmi2Error).
    Error(String),
}

/// What a step that succeeded wants the user to know: advice, logged once (status Warning,
/// category logStatusWarning) while the step itself returns OK, because hosts abort on
/// anything else and the step's result is valid.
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
    /// An input changed after the outputs were last read at this point: the outputs the master
    /// holds were computed from other inputs than those the step starts from — a Jacobi master,
    /// which reads every output after the step and only then hands over new inputs. A master
    /// that iterates (set, read, set, read, step) ends on a read and is not one.
    pub inputs_changed_since_read: bool,
}

impl Exchange {
    /// An input was set; `changed` if it got another value than it had.
    pub fn record_input(&mut self, changed: bool) {
        self.inputs_set = true;
        self.inputs_changed_since_read |= changed && self.outputs_read;
    }

    /// Outputs were read, computed from the inputs as they are now.
    pub fn record_read(&mut self) {
        self.outputs_read = true;
        self.inputs_changed_since_read = false;
    }
}

/// What the FMI layers need of a model: the contract every model implements, whatever FMI
/// version calls it.
///
/// The values of its variables live in the instance's store; the model keeps what it builds from
/// them (the core objects) and its dynamic state. It reads and writes the values through a view
/// of slices ([`Values`], [`ValuesMut`]), indexed with the slot constants of its declaration; a
/// composite hands each part the sub-slices of its own values that its layout gives the part
/// (crate::fmu::compose::Layout). The instance checks every value a host sets before a model
/// sees it (kind, range, causality) and keeps sets transactional: a model is asked on a copy,
/// and only what it accepts is committed.
pub trait Model: Clone + Send + 'static {
    /// What an instance is made from besides its values, found once when it is instantiated:
    /// nothing (`()`) for the paper's models, a robot's arm read from the FMU's resources/.
    type Resources: Copy + Send + 'static;

    /// Why these values cannot be simulated, if they cannot. Called on a tentative copy of the
    /// values before a set is committed, so that a rejected call stores nothing.
    fn check(resources: Self::Resources, values: Values) -> Result<(), String>;
    /// The model in its initial state for these values at `time`, or why there is none. It may
    /// write what it computes on the way (a composite: the inputs it wires inside); the outputs
    /// are computed by `update_outputs` before anyone reads them.
    fn initial(resources: Self::Resources, values: ValuesMut, time: f64) -> Result<Self, String>;
    /// Tunable parameters changed between steps: take them, keep the dynamic state; or say why
    /// they cannot be taken (and change nothing).
    fn retune(&mut self, values: Values) -> Result<(), String>;
    /// Writes the outputs at `time` from the dynamic state and the current inputs.
    fn update_outputs(&self, values: ValuesMut, time: f64, exchange: &Exchange);
    /// Advances the dynamic state from `time` to `time + h`, inputs held; the outputs in
    /// `values` are those at `time`. It may overwrite outputs as it goes (a composite: its parts'
    /// outputs and the inputs it wires inside); the instance recomputes them before they are
    /// read, after a refused step too. A refused step leaves the model as it was.
    fn do_step(
        &mut self,
        values: ValuesMut,
        time: f64,
        h: f64,
        exchange: &Exchange,
    ) -> Result<Option<StepWarning>, StepRefusal>;
    /// Writes the dynamic state (everything not derived from the values), for serialization.
    fn save_state(&self, out: &mut StateWriter);
    /// A model with these values and the dynamic state `save_state` wrote, at `time`; refuses a
    /// state that could not have been saved there (it is the host's bytes).
    fn restore_state(
        resources: Self::Resources,
        values: Values,
        time: f64,
        input: &mut StateReader,
    ) -> Result<Self, String>;
}

/// A model whose interface is fixed at compile time (the models of crate::models::registry's
/// table): one description for every instance, and nothing else to be made from.
pub trait FixedModel: Model<Resources: Default> {
    fn description() -> &'static ModelDescription;
}
