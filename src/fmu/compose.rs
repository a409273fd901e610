//! A model composed of parts wired together, described from its parts' descriptions: every
//! variable of each part under the part's prefix (`controller.kp`), except the inputs that a wire
//! feeds from another part's output, which become internal; then the composite's own variables.
//! Its store is laid out by its [`Layout`]: the parts' slots one after the other, then its own; a
//! part's slots are offset, never renumbered, so that a part reads its values with its own
//! constants, through a view of the composite's store that the same layout cuts.

use super::declaration::{resolve_dependencies, Declaration, Facts};
use super::description::{Dependencies, Header, Kind, ModelDescription, Scalar, Variable};
use super::store::{Values, ValuesMut};
use std::collections::BTreeSet;

/// Where a composite's values sit in its store: per kind, each part's slots one after the
/// other, then the composite's own. The one statement of that order: [`compose`] places the
/// parts' variables by it, and the composite's model cuts its values by it into its parts' views.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout<const P: usize> {
    /// Slots per kind (Real, Integer, Boolean) of each part, in order.
    pub parts: [[usize; 3]; P],
}

impl<const P: usize> Layout<P> {
    pub const fn new(parts: [[usize; 3]; P]) -> Self {
        Layout { parts }
    }

    /// The first slot per kind of part `k`; of the composite's own variables for `k` = P.
    pub const fn offset(&self, k: usize) -> [usize; 3] {
        let mut at = [0; 3];
        let mut p = 0;
        while p < k {
            let mut kind = 0;
            while kind < 3 {
                at[kind] += self.parts[p][kind];
                kind += 1;
            }
            p += 1;
        }
        at
    }

    /// The parts' values and the composite's own, to read.
    pub fn split<'a>(&self, values: Values<'a>) -> ([Values<'a>; P], Values<'a>) {
        let mut rest = values;
        let parts = std::array::from_fn(|k| {
            let (part, after) = rest.split_at(self.parts[k]);
            rest = after;
            part
        });
        (parts, rest)
    }

    /// The parts' values and the composite's own, to read and write.
    pub fn split_mut<'a>(&self, values: ValuesMut<'a>) -> ([ValuesMut<'a>; P], ValuesMut<'a>) {
        let mut rest = values;
        let parts = std::array::from_fn(|k| {
            let (part, after) = std::mem::take(&mut rest).split_at(self.parts[k]);
            rest = after;
            part
        });
        (parts, rest)
    }
}

/// One part: the prefix of its variables and its description.
pub struct Part<'d> {
    pub prefix: &'static str,
    pub description: &'d ModelDescription,
}

/// Element-wise wiring of an output to an input: `parts[to].input[k]` ← `parts[from].output[k]`.
pub struct Wire {
    pub from: usize,
    pub output: &'static str,
    pub to: usize,
    pub input: &'static str,
}

/// The composite's description (not yet sealed), its store laid out by `layout`.
pub fn compose<const P: usize>(
    header: Header,
    parts: &[Part; P],
    layout: &Layout<P>,
    wires: &[Wire],
    own: &Declaration,
    facts: &dyn Facts,
) -> ModelDescription {
    for (k, part) in parts.iter().enumerate() {
        let counts = Kind::ALL.map(|kind| part.description.count(kind));
        assert_eq!(counts, layout.parts[k], "the layout gives part {} its slots", part.prefix);
    }
    let offsets: [[usize; 3]; P] = std::array::from_fn(|k| layout.offset(k));
    let own_offset = layout.offset(P);
    // Which parts' variables stay (all but the inputs a wire feeds), and their scalars' composite
    // value references.
    let wire_into = |p: usize, v: &Variable| wires.iter().find(|w| w.to == p && w.input == v.name);
    let mut index: Vec<Vec<Option<u32>>> = Vec::new();
    let mut next = 1u32;
    for (p, part) in parts.iter().enumerate() {
        let d = part.description;
        let kept = |s: &Scalar| wire_into(p, &d.variables[s.variable]).is_none();
        index.push(
            d.scalars
                .iter()
                .map(|s| {
                    kept(s).then(|| {
                        next += 1;
                        next - 1
                    })
                })
                .collect(),
        );
    }
    // A part's known in composite terms: itself, or, for a wired input, what its source (the same
    // element of the wire's output) depends on.
    fn known_deps(
        parts: &[Part],
        wires: &[Wire],
        index: &[Vec<Option<u32>>],
        (p, vr): (usize, u32),
        initial: bool,
        visiting: &mut BTreeSet<(usize, u32)>,
    ) -> Dependencies {
        let d = parts[p].description;
        let s = d.scalar(vr).expect("a known of the part");
        if let Some(own) = index[p][(vr - 1) as usize] {
            return Dependencies { knowns: [own].into(), time: false };
        }
        let input = &d.variables[s.variable].name;
        let wire = wires.iter().find(|w| w.to == p && w.input == *input).expect("a wired input");
        let source = parts[wire.from].description;
        let output = source.variable_named(wire.output).expect("the wire's source output exists");
        let source_scalar = &source.scalars[output.scalars.start + s.element];
        assert!(visiting.insert((p, vr)), "the wiring forms an algebraic loop through {}", s.name);
        let deps = if initial { &source_scalar.initial_dependencies } else { &source_scalar.dependencies };
        let mut out = Dependencies { knowns: BTreeSet::new(), time: deps.time };
        for &k in &deps.knowns {
            out.extend(&known_deps(parts, wires, index, (wire.from, k), initial, visiting));
        }
        visiting.remove(&(p, vr));
        out
    }
    let (mut scalars, mut variables) = (Vec::new(), Vec::new());
    // The slots of the wired inputs hold their part's starts, though no variable names them.
    let mut unnamed = Vec::new();
    for (p, part) in parts.iter().enumerate() {
        let d = part.description;
        let offset = |kind: Kind, slot: usize| slot + offsets[p][kind as usize];
        for v in &d.variables {
            if wire_into(p, v).is_some() {
                unnamed.extend(d.scalars[v.scalars.clone()].iter().map(|s| (s.kind, offset(s.kind, s.slot), s.start)));
                continue;
            }
            let first = scalars.len();
            for s in &d.scalars[v.scalars.clone()] {
                let remap = |deps: &Dependencies, initial: bool| {
                    let mut out = Dependencies { knowns: BTreeSet::new(), time: deps.time };
                    for &k in &deps.knowns {
                        out.extend(&known_deps(parts, wires, &index, (p, k), initial, &mut BTreeSet::new()));
                    }
                    out
                };
                scalars.push(Scalar {
                    name: format!("{}.{}", part.prefix, s.name),
                    value_reference: index[p][(s.value_reference - 1) as usize].expect("kept"),
                    variable: variables.len(),
                    slot: offset(s.kind, s.slot),
                    dependencies: remap(&s.dependencies, false),
                    initial_dependencies: remap(&s.initial_dependencies, true),
                    ..s.clone()
                });
            }
            variables.push(Variable {
                name: format!("{}.{}", part.prefix, v.name),
                scalars: first..scalars.len(),
                ..v.clone()
            });
        }
        unnamed.extend(d.unnamed_starts().iter().map(|&(kind, slot, start)| (kind, offset(kind, slot), start)));
    }
    // The composite's own variables, after the parts'.
    let (from, first_variable) = (scalars.len(), variables.len());
    let (own_scalars, own_variables, tokens) = own.variables(facts);
    for mut s in own_scalars {
        s.value_reference += from as u32;
        s.slot += own_offset[s.kind as usize];
        s.variable += first_variable;
        scalars.push(s);
    }
    for mut v in own_variables {
        v.scalars = v.scalars.start + from..v.scalars.end + from;
        variables.push(v);
    }
    resolve_dependencies(&mut scalars, &variables, &tokens, from, &|_| false);
    ModelDescription::new(header, scalars, variables, unnamed)
}
