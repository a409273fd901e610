//! An interface declared once, as a list of entries (a scalar, one per joint, or a short vector),
//! and crossed with what a model variant knows of its arm into the variables of a
//! [`ModelDescription`]. The same walk over the entries gives, at compile time, the slot of every
//! variable (`Declaration::slot` is a `const fn`), so that a model reads its values through
//! constants and the code cannot name a variable that its declaration does not declare.

use super::description::{Causality, Dependencies, Header, Kind, ModelDescription, Scalar, Variability, Variable};
use std::collections::BTreeSet;

/// How an entry repeats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    Scalar,
    /// One per joint: `base[1]` … `base[n]`; "{i}" in the description is the joint's number.
    PerJoint,
    /// A fixed count; the description and the unit may give one text per element, split by '|'.
    Vector(usize),
}

/// Every model variant an entry can belong to (bits of [`Entry::variants`]).
pub const ALL_VARIANTS: u8 = u8::MAX;

/// One line of a declaration. Built with the `const fn` methods below, so that a declaration is
/// a `const` table.
#[derive(Debug, Clone, Copy)]
pub struct Entry {
    pub base: &'static str,
    pub shape: Shape,
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Variability,
    /// The start value, or one per element; the last one repeats.
    pub start: &'static [f64],
    /// A start that the arm supplies (see [`Facts::joint_start`] and [`Facts::vector_start`]),
    /// where it has one.
    pub start_from: Option<&'static str>,
    pub min: f64,
    pub max: f64,
    pub unit: &'static str,
    pub description: &'static str,
    /// For an output (or calculated parameter): what its value depends on directly, by name or
    /// base name — inputs, parameters, outputs declared before it (standing for what they depend
    /// on), "time", "parameters" (all of them), and `base[i]` for the element of `base` with the
    /// same index as this one.
    pub depends_on: &'static [&'static str],
    /// The same in Initialization Mode, where it differs (a state's start is a parameter there).
    pub initially: Option<&'static [&'static str]>,
    /// The model variants (bits) this entry belongs to.
    pub variants: u8,
}

impl Entry {
    const fn new(base: &'static str, kind: Kind) -> Entry {
        Entry {
            base,
            shape: Shape::Scalar,
            kind,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            start: &[0.0],
            start_from: None,
            min: f64::NEG_INFINITY,
            max: f64::INFINITY,
            unit: "",
            description: "",
            depends_on: &[],
            initially: None,
            variants: ALL_VARIANTS,
        }
    }
    pub const fn real(base: &'static str) -> Entry {
        Entry::new(base, Kind::Real)
    }
    pub const fn integer(base: &'static str) -> Entry {
        Entry::new(base, Kind::Integer)
    }
    pub const fn boolean(base: &'static str) -> Entry {
        Entry::new(base, Kind::Boolean)
    }
    pub const fn per_joint(self) -> Entry {
        Entry { shape: Shape::PerJoint, ..self }
    }
    pub const fn vector(self, n: usize) -> Entry {
        Entry { shape: Shape::Vector(n), ..self }
    }
    pub const fn input(self) -> Entry {
        Entry { causality: Causality::Input, variability: Variability::Continuous, ..self }
    }
    pub const fn output(self) -> Entry {
        Entry { causality: Causality::Output, variability: Variability::Continuous, start: &[], ..self }
    }
    /// A fixed parameter; `.tunable()` makes it tunable.
    pub const fn parameter(self) -> Entry {
        Entry { causality: Causality::Parameter, variability: Variability::Fixed, ..self }
    }
    pub const fn calculated(self) -> Entry {
        Entry { causality: Causality::CalculatedParameter, variability: Variability::Tunable, start: &[], ..self }
    }
    pub const fn tunable(self) -> Entry {
        Entry { variability: Variability::Tunable, ..self }
    }
    pub const fn discrete(self) -> Entry {
        Entry { variability: Variability::Discrete, ..self }
    }
    pub const fn start(self, start: &'static [f64]) -> Entry {
        Entry { start, ..self }
    }
    pub const fn start_from(self, key: &'static str) -> Entry {
        Entry { start_from: Some(key), ..self }
    }
    pub const fn range(self, min: f64, max: f64) -> Entry {
        Entry { min, max, ..self }
    }
    pub const fn min(self, min: f64) -> Entry {
        Entry { min, ..self }
    }
    pub const fn unit(self, unit: &'static str) -> Entry {
        Entry { unit, ..self }
    }
    pub const fn describe(self, description: &'static str) -> Entry {
        Entry { description, ..self }
    }
    pub const fn depends_on(self, depends_on: &'static [&'static str]) -> Entry {
        Entry { depends_on, ..self }
    }
    pub const fn initially(self, initially: &'static [&'static str]) -> Entry {
        Entry { initially: Some(initially), ..self }
    }
    pub const fn only(self, variants: u8) -> Entry {
        Entry { variants, ..self }
    }
}

/// What a model variant knows of its arm beyond the entries: per-joint units, starts and names.
pub trait Facts {
    /// A name to show beside joint i's number (a URDF joint's name).
    fn joint_label(&self, _i: usize) -> Option<&str> {
        None
    }
    /// The unit of joint i's entry declared in `unit` (a prismatic joint's is linear).
    fn joint_unit<'a>(&self, _i: usize, unit: &'a str) -> &'a str {
        unit
    }
    /// The start value of joint i that `key` names, if the arm has one.
    fn joint_start(&self, _i: usize, _key: &str) -> Option<f64> {
        None
    }
    /// Element k of a vector's start that `key` names, if the arm has one.
    fn vector_start(&self, _k: usize, _key: &str) -> Option<f64> {
        None
    }
    /// The text with the arm's placeholders ({tip}, {base}) filled in.
    fn place(&self, text: &str) -> String {
        text.to_string()
    }
}

/// A model without joints of its own to describe.
pub struct NoFacts;
impl Facts for NoFacts {}

/// A declaration for one model variant and joint count.
#[derive(Debug, Clone, Copy)]
pub struct Declaration {
    pub entries: &'static [Entry],
    pub variant: u8,
    pub joints: usize,
}

const fn same(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

const fn nth(values: &[f64], i: usize) -> f64 {
    if values.is_empty() {
        0.0
    } else if i < values.len() {
        values[i]
    } else {
        values[values.len() - 1]
    }
}

impl Declaration {
    pub const fn includes(&self, e: &Entry) -> bool {
        e.variants & self.variant != 0
    }

    /// How many scalars the entry gives.
    pub const fn size(&self, e: &Entry) -> usize {
        match e.shape {
            Shape::Scalar => 1,
            Shape::PerJoint => self.joints,
            Shape::Vector(n) => n,
        }
    }

    /// How many store slots of `kind` the variables take.
    pub const fn count(&self, kind: Kind) -> usize {
        let mut n = 0;
        let mut k = 0;
        while k < self.entries.len() {
            let e = &self.entries[k];
            if self.includes(e) && e.kind as u8 == kind as u8 {
                n += self.size(e);
            }
            k += 1;
        }
        n
    }

    /// The slots of each kind (Real, Integer, Boolean).
    pub const fn counts(&self) -> [usize; 3] {
        [self.count(Kind::Real), self.count(Kind::Integer), self.count(Kind::Boolean)]
    }

    /// The store slot of element `element` (0-based) of `base`; a compile error where a constant
    /// names a variable the declaration does not have.
    pub const fn slot(&self, base: &str, element: usize) -> usize {
        let mut taken = [0usize; 3];
        let mut k = 0;
        while k < self.entries.len() {
            let e = &self.entries[k];
            if self.includes(e) {
                let size = self.size(e);
                if same(e.base, base) {
                    assert!(element < size, "element beyond the entry's size");
                    return taken[e.kind as usize] + element;
                }
                taken[e.kind as usize] += size;
            }
            k += 1;
        }
        panic!("no such variable in the declaration")
    }

    /// The declared start of element `element` (0-based) of `base`.
    pub const fn start(&self, base: &str, element: usize) -> f64 {
        let mut k = 0;
        while k < self.entries.len() {
            let e = &self.entries[k];
            if self.includes(e) && same(e.base, base) {
                return nth(e.start, element);
            }
            k += 1;
        }
        panic!("no such variable in the declaration")
    }

    /// The slots of `base[1]` … `base[N]`.
    pub const fn slots<const N: usize>(&self, base: &str) -> [usize; N] {
        let mut out = [0; N];
        let mut i = 0;
        while i < N {
            out[i] = self.slot(base, i);
            i += 1;
        }
        out
    }

    /// The scalars (value references from 1, slots as [`Declaration::slot`] gives them), the
    /// variables they form (one per entry), and the dependency tokens of each scalar, to be
    /// resolved with [`resolve_dependencies`].
    pub fn variables(&self, facts: &dyn Facts) -> (Vec<Scalar>, Vec<Variable>, Vec<Tokens>) {
        let (mut scalars, mut variables, mut tokens) = (Vec::new(), Vec::new(), Vec::new());
        let mut taken = [0usize; 3];
        for e in self.entries.iter().filter(|e| self.includes(e)) {
            let size = self.size(e);
            let (units, texts): (Vec<&str>, Vec<&str>) =
                (e.unit.split('|').collect(), e.description.split('|').collect());
            let each = |list: &[&'static str], k: usize| list.get(k).or(list.last()).copied().unwrap_or_default();
            let first = scalars.len();
            for k in 0..size {
                let (name, unit, description, start) = match e.shape {
                    Shape::Scalar => (e.base.to_string(), e.unit, facts.place(e.description), nth(e.start, 0)),
                    Shape::Vector(_) => (
                        format!("{}[{}]", e.base, k + 1),
                        each(&units, k),
                        facts.place(each(&texts, k)),
                        e.start_from.and_then(|key| facts.vector_start(k, key)).unwrap_or(nth(e.start, k)),
                    ),
                    Shape::PerJoint => {
                        let mut text = facts.place(&e.description.replace("{i}", &(k + 1).to_string()));
                        if let Some(label) = facts.joint_label(k) {
                            text = format!("{text} ({label})");
                        }
                        let start = e.start_from.and_then(|key| facts.joint_start(k, key)).unwrap_or(nth(e.start, k));
                        (format!("{}[{}]", e.base, k + 1), facts.joint_unit(k, e.unit), text, start)
                    }
                };
                let computed = e.causality.computed();
                scalars.push(Scalar {
                    name,
                    value_reference: scalars.len() as u32 + 1,
                    variable: variables.len(),
                    element: k,
                    kind: e.kind,
                    slot: taken[e.kind as usize] + k,
                    causality: e.causality,
                    variability: e.variability,
                    min: e.min,
                    max: e.max,
                    start: if computed { 0.0 } else { start },
                    unit: unit.to_string(),
                    description,
                    dependencies: Dependencies::default(),
                    initial_dependencies: Dependencies::default(),
                    feeds_through: false,
                });
                tokens.push(Tokens { depends_on: e.depends_on, initially: e.initially });
            }
            taken[e.kind as usize] += size;
            let elements = &scalars[first..];
            let one_unit = elements.iter().all(|s| s.unit == elements[0].unit);
            let description = match e.shape {
                Shape::Scalar => elements[0].description.clone(),
                _ if texts.len() > 1 => {
                    elements.iter().map(|s| format!("{}: {}", s.name, s.description)).collect::<Vec<_>>().join("; ")
                }
                _ => {
                    let mut text = facts.place(&e.description.replace("{i}", "i"));
                    let labels: Vec<&str> = (0..size).filter_map(|k| facts.joint_label(k)).collect();
                    if labels.len() == size && size > 0 {
                        text = format!("{text}; i = 1 … {size}: {}", labels.join(", "));
                    }
                    text
                }
            };
            let dimensioned = e.shape != Shape::Scalar;
            variables.push(Variable {
                name: e.base.to_string(),
                description,
                scalars: first..scalars.len(),
                dimensioned,
                array: dimensioned && one_unit,
            });
        }
        (scalars, variables, tokens)
    }

    /// The model description of this declaration for an arm described by `facts`.
    pub fn describe(&self, header: Header, facts: &dyn Facts) -> ModelDescription {
        let (mut scalars, variables, tokens) = self.variables(facts);
        // A name of an entry that another variant has (a paper arm's mass) is no dependency here.
        let elsewhere = |token: &str| self.entries.iter().any(|e| e.base == token && !self.includes(e));
        resolve_dependencies(&mut scalars, &variables, &tokens, 0, &elsewhere);
        ModelDescription::new(header, scalars, variables, Vec::new())
    }
}

/// The dependency names of one scalar, as its entry declares them.
#[derive(Debug, Clone, Copy)]
pub struct Tokens {
    pub depends_on: &'static [&'static str],
    pub initially: Option<&'static [&'static str]>,
}

/// Fills in the dependencies of `scalars[from..]` from their tokens (`tokens[k]` belongs to
/// `scalars[from + k]`): a variable's name stands for all its scalars — a known for itself, an
/// earlier output for what it depends on —, `base[i]` for the element of `base` with the same
/// place as this scalar's in its own variable, "time" for the independent variable,
/// "parameters" for every parameter; names for which `elsewhere` holds belong to another variant
/// and are skipped. Then marks the inputs some output depends on. A token that names nothing is
/// a mistake in a declaration: it panics, and a test builds every description.
pub fn resolve_dependencies(
    scalars: &mut [Scalar],
    variables: &[Variable],
    tokens: &[Tokens],
    from: usize,
    elsewhere: &dyn Fn(&str) -> bool,
) {
    for (k, t) in tokens.iter().enumerate() {
        let at = from + k;
        let resolve = |names: &[&str], initial: bool| {
            let mut deps = Dependencies::default();
            for &token in names {
                if token == "time" {
                    deps.time = true;
                    continue;
                }
                if token == "parameters" {
                    deps.knowns.extend(
                        scalars.iter().filter(|s| s.causality == Causality::Parameter).map(|s| s.value_reference),
                    );
                    continue;
                }
                // "base[i]": the element of base with this scalar's own place.
                let (base, element) = match token.strip_suffix("[i]") {
                    Some(base) => {
                        let own = &variables[scalars[at].variable];
                        assert!(own.dimensioned, "{}: a scalar cannot depend on {token}", scalars[at].name);
                        (base, Some(scalars[at].element))
                    }
                    None => (token, None),
                };
                let Some(v) = variables.iter().find(|v| v.name == base) else {
                    assert!(
                        elsewhere(base),
                        "{}: depends on {token}, which the declaration does not have",
                        scalars[at].name
                    );
                    continue;
                };
                let named = match element {
                    Some(e) => {
                        assert!(
                            v.dimensioned && e < v.scalars.len(),
                            "{}: {base} has no element {}",
                            scalars[at].name,
                            e + 1
                        );
                        v.scalars.start + e..v.scalars.start + e + 1
                    }
                    None => v.scalars.clone(),
                };
                for p in named {
                    let s = &scalars[p];
                    if s.causality.known() {
                        deps.knowns.insert(s.value_reference);
                    } else {
                        assert!(
                            p < at,
                            "{}: the output {token} it depends on must be declared before it",
                            scalars[at].name
                        );
                        deps.extend(if initial { &s.initial_dependencies } else { &s.dependencies });
                    }
                }
            }
            deps
        };
        let dependencies = resolve(t.depends_on, false);
        let initial_dependencies = resolve(t.initially.unwrap_or(t.depends_on), true);
        let s = &mut scalars[at];
        if s.causality == Causality::Output {
            s.dependencies = dependencies;
        }
        if s.causality.computed() {
            s.initial_dependencies = initial_dependencies;
        }
    }
    let fed: BTreeSet<u32> = scalars
        .iter()
        .filter(|s| s.causality == Causality::Output)
        .flat_map(|s| s.dependencies.knowns.iter().copied())
        .collect();
    for s in scalars.iter_mut().filter(|s| s.causality == Causality::Input) {
        s.feeds_through = fed.contains(&s.value_reference);
    }
}
