//! What an instance simulates, apart from how a host talks to it: the state-machine state, the
//! values, the model and its time. This is what an FMU state saves and a serialized one holds.

use super::description::{Kind, Scalar};
use super::lifecycle::State;
use super::model::{Exchange, Model};
use super::store::Store;
use crate::core::num::Num;

/// Why `value` is not a value `v` can hold (finite, inside its declared range): the same check
/// for a set and for a deserialized state. The refusal is what follows the scalar's name in a
/// message (" = NaN is not a finite number"), which names it as the host's FMI version does.
/// Messages are built only on refusal: an accepted value allocates nothing.
pub fn check_value(v: &Scalar, value: f64) -> Result<(), String> {
    let refuse = |why: String| Err(why);
    if !value.is_finite() {
        return refuse(format!(" = {} is not a finite number", Num(value)));
    }
    if value < v.min || value > v.max {
        // A selector's description lists its codes: the allowed values, with their meaning.
        let codes = if v.kind == Kind::Integer { format!(" ({})", v.description) } else { String::new() };
        return refuse(format!(
            " = {} lies outside its declared range [{}, {}]{codes}",
            Num(value),
            Num(v.min),
            Num(v.max)
        ));
    }
    Ok(())
}

/// Everything an FMU state snapshot holds: all but the logger.
#[derive(Debug, Clone, PartialEq)]
pub struct Simulation<M: Model> {
    pub state: State,
    pub store: Store,
    pub model: M,
    pub time: f64,
    pub stop_time: Option<f64>,
    /// Outputs are recomputed on the next get after an input, parameter or step changed them.
    pub outputs_stale: bool,
    /// The master's sets and reads since the last step.
    pub exchange: Exchange,
}

impl<M: Model> Simulation<M> {
    /// A new instance holding the start values `store`, or why they are no valid model.
    pub fn instantiated(resources: M::Resources, mut store: Store) -> Result<Self, String> {
        let model = M::initial(resources, store.values_mut(), 0.0)?;
        Ok(Simulation {
            state: State::Instantiated,
            model,
            store,
            time: 0.0,
            stop_time: None,
            outputs_stale: true,
            exchange: Exchange::default(),
        })
    }
}
