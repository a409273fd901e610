//! The values of an instance's variables, and the views a model reads and writes them through.
//!
//! An instance owns one [`Store`]: per kind (Real, Integer, Boolean) a slice of slots, each
//! variable at the slot its description gives. A model never sees the store, only a view of it:
//! [`Values`] (read) or [`ValuesMut`] (read and write), three slices it indexes with the slot
//! constants of its declaration. A composite hands each part the sub-slices its layout gives the
//! part (crate::fmu::compose::Layout), so a part reads and writes the composite's own store.

use super::description::{Kind, ModelDescription};

/// An instance's values, a slot per variable (and per input a composite wires inside it).
#[derive(Debug, Clone, PartialEq)]
pub struct Store {
    pub real: Vec<f64>,
    pub integer: Vec<i32>,
    pub boolean: Vec<bool>,
}

impl Store {
    /// The declared start values of `d`'s scalars, each at its slot, and of the slots no variable
    /// names; a computed scalar (which has no start) holds 0 until the model computes it.
    pub fn start(d: &ModelDescription) -> Store {
        let mut store = Store {
            real: vec![0.0; d.count(Kind::Real)],
            integer: vec![0; d.count(Kind::Integer)],
            boolean: vec![false; d.count(Kind::Boolean)],
        };
        let starts = d.scalars.iter().map(|s| (s.kind, s.slot, s.start));
        for (kind, slot, start) in starts.chain(d.unnamed_starts().iter().copied()) {
            match kind {
                Kind::Real => store.real[slot] = start,
                Kind::Integer => store.integer[slot] = start as i32,
                Kind::Boolean => store.boolean[slot] = start != 0.0,
            }
        }
        store
    }

    pub fn values(&self) -> Values<'_> {
        Values { real: &self.real, integer: &self.integer, boolean: &self.boolean }
    }

    pub fn values_mut(&mut self) -> ValuesMut<'_> {
        ValuesMut { real: &mut self.real, integer: &mut self.integer, boolean: &mut self.boolean }
    }
}

/// A model's values, to read: its slots of each kind.
#[derive(Debug, Clone, Copy, Default)]
pub struct Values<'a> {
    pub real: &'a [f64],
    pub integer: &'a [i32],
    pub boolean: &'a [bool],
}

/// A model's values, to read and write: its slots of each kind.
#[derive(Debug, Default)]
pub struct ValuesMut<'a> {
    pub real: &'a mut [f64],
    pub integer: &'a mut [i32],
    pub boolean: &'a mut [bool],
}

impl<'a> Values<'a> {
    /// The first `counts` slots of each kind (Real, Integer, Boolean): a model's own, of its
    /// declaration's sizes, so that the compiler knows their lengths and indexes them at the
    /// model's constant slots without a bounds check each.
    #[inline]
    pub fn sized(self, [r, i, b]: [usize; 3]) -> Values<'a> {
        Values { real: &self.real[..r], integer: &self.integer[..i], boolean: &self.boolean[..b] }
    }

    /// The first `counts` slots of each kind (Real, Integer, Boolean), and the rest.
    pub fn split_at(self, [r, i, b]: [usize; 3]) -> (Values<'a>, Values<'a>) {
        let ((r0, r1), (i0, i1), (b0, b1)) =
            (self.real.split_at(r), self.integer.split_at(i), self.boolean.split_at(b));
        (Values { real: r0, integer: i0, boolean: b0 }, Values { real: r1, integer: i1, boolean: b1 })
    }
}

impl<'a> ValuesMut<'a> {
    /// As [`Values::sized`].
    #[inline]
    pub fn sized(self, [r, i, b]: [usize; 3]) -> ValuesMut<'a> {
        ValuesMut { real: &mut self.real[..r], integer: &mut self.integer[..i], boolean: &mut self.boolean[..b] }
    }

    /// The same values, to read.
    pub fn as_values(&self) -> Values<'_> {
        Values { real: self.real, integer: self.integer, boolean: self.boolean }
    }

    /// A shorter-lived view of the same values, to hand to a call and use again after it.
    pub fn reborrow(&mut self) -> ValuesMut<'_> {
        ValuesMut { real: self.real, integer: self.integer, boolean: self.boolean }
    }

    /// The first `counts` slots of each kind (Real, Integer, Boolean), and the rest.
    pub fn split_at(self, [r, i, b]: [usize; 3]) -> (ValuesMut<'a>, ValuesMut<'a>) {
        let (r0, r1) = self.real.split_at_mut(r);
        let (i0, i1) = self.integer.split_at_mut(i);
        let (b0, b1) = self.boolean.split_at_mut(b);
        (ValuesMut { real: r0, integer: i0, boolean: b0 }, ValuesMut { real: r1, integer: i1, boolean: b1 })
    }
}
