//! A model composed of parts wired together, described from its parts' descriptions: every
//! variable of each part under the part's prefix (`controller.kp`), except the inputs that a wire
//! feeds from another part's output, which become internal; then the composite's own variables.
//! Its store is laid out by its [`Layout`]: the parts' slots one after the other, then its own; a
//! part's slots are offset, never renumbered, so that a part reads its values with its own
//! constants, through a view of the composite's store that the same layout cuts.

use super::declaration::{resolve_dependencies, Declaration, Facts};
use super::description::{Array, Dependencies, Header, Kind, ModelDescription, Variable};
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

/// The element suffix of a name that `base` starts: "[2]" for base "q" and name "q[2]".
fn suffix<'n>(name: &'n str, base: &str) -> Option<&'n str> {
    let rest = name.strip_prefix(base)?;
    (rest.is_empty() || rest.starts_with('[')).then_some(rest)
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
    // Which part variables stay, and their composite value references.
    let wired = |p: usize, v: &Variable| wires.iter().any(|w| w.to == p && suffix(&v.name, w.input).is_some());
    let mut index = Vec::new();
    let mut next = 1u32;
    for (p, part) in parts.iter().enumerate() {
        let mut map = Vec::new();
        for v in &part.description.variables {
            map.push((!wired(p, v)).then(|| {
                next += 1;
                next - 1
            }));
        }
        index.push(map);
    }
    // A part's known in composite terms: itself, or, for a wired input, what its source depends on.
    fn known_deps(
        parts: &[Part],
        wires: &[Wire],
        index: &[Vec<Option<u32>>],
        p: usize,
        vr: u32,
        initial: bool,
        visiting: &mut BTreeSet<(usize, u32)>,
    ) -> Dependencies {
        let d = parts[p].description;
        let v = d.variable(vr).expect("a known of the part");
        let position = (vr - 1) as usize;
        if let Some(own) = index[p][position] {
            return Dependencies { knowns: [own].into(), time: false };
        }
        let wire = wires.iter().find(|w| w.to == p && suffix(&v.name, w.input).is_some()).expect("a wired input");
        let source_name = format!("{}{}", wire.output, suffix(&v.name, wire.input).expect("matched"));
        let source = parts[wire.from].description.by_name(&source_name).expect("the wire's source output exists");
        assert!(visiting.insert((p, vr)), "the wiring forms an algebraic loop through {}", v.name);
        let deps = if initial { &source.initial_dependencies } else { &source.dependencies };
        let mut out = Dependencies { knowns: BTreeSet::new(), time: deps.time };
        for &k in &deps.knowns {
            out.extend(&known_deps(parts, wires, index, wire.from, k, initial, visiting));
        }
        visiting.remove(&(p, vr));
        out
    }
    let mut variables = Vec::new();
    let mut arrays: Vec<Array> = Vec::new();
    // The slots of the wired inputs hold their part's starts, though no variable names them.
    let mut unnamed = Vec::new();
    for (p, part) in parts.iter().enumerate() {
        let d = part.description;
        let offset = |kind: Kind, slot: usize| slot + offsets[p][kind as usize];
        let wired_starts =
            d.variables.iter().filter(|v| wired(p, v)).map(|v| (v.kind, offset(v.kind, v.slot), v.start));
        unnamed.extend(
            wired_starts.chain(d.unnamed_starts().iter().map(|&(kind, slot, start)| (kind, offset(kind, slot), start))),
        );
        let array_base = arrays.len();
        for a in &d.arrays {
            arrays.push(Array {
                name: format!("{}.{}", part.prefix, a.name),
                description: a.description.clone(),
                elements: Vec::new(),
            });
        }
        for (position, v) in d.variables.iter().enumerate() {
            let Some(vr) = index[p][position] else { continue };
            let remap = |deps: &Dependencies, initial: bool| {
                let mut out = Dependencies { knowns: BTreeSet::new(), time: deps.time };
                for &k in &deps.knowns {
                    out.extend(&known_deps(parts, wires, &index, p, k, initial, &mut BTreeSet::new()));
                }
                out
            };
            if let Some(a) = v.array {
                arrays[array_base + a].elements.push(variables.len());
            }
            variables.push(Variable {
                name: format!("{}.{}", part.prefix, v.name),
                value_reference: vr,
                slot: v.slot + offsets[p][v.kind as usize],
                array: v.array.map(|a| array_base + a),
                dependencies: remap(&v.dependencies, false),
                initial_dependencies: remap(&v.initial_dependencies, true),
                ..v.clone()
            });
        }
    }
    // An array of which a wire took elements keeps none of them.
    let kept: Vec<bool> = arrays.iter().map(|a| !a.elements.is_empty()).collect();
    let mut count = 0;
    let renumber: Vec<Option<usize>> = kept
        .iter()
        .map(|&k| {
            count += k as usize;
            k.then(|| count - 1)
        })
        .collect();
    arrays.retain(|a| !a.elements.is_empty());
    for v in &mut variables {
        v.array = v.array.and_then(|a| renumber[a]);
    }
    // The composite's own variables, after the parts'.
    let from = variables.len();
    let (own_variables, own_arrays, tokens) = own.variables(facts);
    for mut v in own_variables {
        v.value_reference += from as u32;
        v.slot += own_offset[v.kind as usize];
        v.array = v.array.map(|a| a + arrays.len());
        variables.push(v);
    }
    for mut a in own_arrays {
        a.elements.iter_mut().for_each(|e| *e += from);
        arrays.push(a);
    }
    resolve_dependencies(&mut variables, &tokens, from, &|_| false);
    ModelDescription::new(header, variables, arrays, unnamed)
}
