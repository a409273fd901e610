//! Finding a model's variables by name in its description, and moving per-joint values between
//! a store and the core's vectors. Models resolve their slots once, when they are configured,
//! so that one model file serves an arm of any number of joints.

use crate::core::Vector;
use crate::fmu::description::ModelDescription;

/// A description to look variables up in.
pub(crate) struct Names(pub &'static ModelDescription);

impl Names {
    /// The store slot of the variable `name`.
    pub fn slot(&self, name: &str) -> Result<usize, String> {
        self.0
            .variables
            .iter()
            .find(|v| v.name == name)
            .map(|v| v.slot)
            .ok_or_else(|| format!("the model description of {} has no variable {name}", self.0.model_identifier))
    }

    /// The slots of `base[1]` … `base[N]`.
    pub fn joints<const N: usize>(&self, base: &str) -> Result<[usize; N], String> {
        let mut slots = [0; N];
        for (i, slot) in slots.iter_mut().enumerate() {
            *slot = self.slot(&format!("{base}[{}]", i + 1))?;
        }
        Ok(slots)
    }
}

/// The values at these slots, as a vector.
pub(crate) fn read<const N: usize>(values: &[f64], slots: &[usize; N]) -> Vector<N> {
    Vector::<N>::from_fn(|i, _| values[slots[i]])
}

/// Writes a vector to these slots.
pub(crate) fn write<const N: usize>(values: &mut [f64], slots: &[usize; N], vector: &Vector<N>) {
    for (&slot, &x) in slots.iter().zip(vector.iter()) {
        values[slot] = x;
    }
}
