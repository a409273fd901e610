//! A model's interface: the one neutral description that every FMI call is checked against and
//! that every file format is written from (FMI 2.0 and FMI 3.0 XML, SSP, the documentation).
//! Nothing recovers it from XML text: the paper's models and a robot from a URDF alike build it
//! from their declaration ([`super::declaration`]), a composed model from its parts'
//! ([`super::compose`]).

use std::collections::BTreeSet;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
}

impl Kind {
    pub const ALL: [Kind; 3] = [Kind::Real, Kind::Integer, Kind::Boolean];
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Input,
    Output,
    Parameter,
    CalculatedParameter,
}

impl Causality {
    /// Values the FMU computes (and a host cannot set).
    pub fn computed(self) -> bool {
        matches!(self, Causality::Output | Causality::CalculatedParameter)
    }

    /// The knowns of the standards' ModelStructure: what a host sets.
    pub fn known(self) -> bool {
        matches!(self, Causality::Input | Causality::Parameter)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// The knowns an unknown depends on directly: inputs and parameters by value reference, and
/// the independent variable.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Dependencies {
    pub knowns: BTreeSet<u32>,
    pub time: bool,
}

impl Dependencies {
    pub fn extend(&mut self, other: &Dependencies) {
        self.knowns.extend(other.knowns.iter().copied());
        self.time |= other.time;
    }
}

/// One scalar variable. Value references are 1-based positions in the variable list, so that
/// FMI 2.0's ModelStructure indices read like them; FMI 3.0 numbers its own (fmi3::layout: `time` is 1).
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub kind: Kind,
    /// Index into the store's array of this kind.
    pub slot: usize,
    pub causality: Causality,
    pub variability: Variability,
    /// Declared bounds; infinite where there are none.
    pub min: f64,
    pub max: f64,
    /// The start value (a Boolean as 0 or 1, an Integer as its value); computed variables have none.
    pub start: f64,
    pub unit: String,
    pub description: String,
    /// The FMI 3.0 array this scalar is an element of (an index into `ModelDescription::arrays`).
    pub array: Option<usize>,
    /// For an output: the knowns its value at a communication point depends on.
    pub dependencies: Dependencies,
    /// For an output or a calculated parameter: the knowns it depends on in Initialization Mode.
    pub initial_dependencies: Dependencies,
    /// An input that some output depends on directly: setting it recomputes the outputs.
    pub feeds_through: bool,
}

/// What a get or a set needs of a variable, packed apart from the rest so that the lookup of a
/// value reference on every call touches one small entry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Access {
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Variability,
    pub feeds_through: bool,
    pub slot: u32,
    pub min: f64,
    pub max: f64,
}

impl Access {
    fn of(v: &Variable) -> Access {
        Access {
            kind: v.kind,
            causality: v.causality,
            variability: v.variability,
            feeds_through: v.feeds_through,
            slot: v.slot as u32,
            min: v.min,
            max: v.max,
        }
    }

    /// Whether `value` is finite and inside the declared range (see
    /// [`super::simulation::check_value`] for the message when not).
    #[inline]
    pub fn admits(&self, value: f64) -> bool {
        value.is_finite() && value >= self.min && value <= self.max
    }
}

/// Scalars that FMI 3.0 shows as one array variable: per-joint signals and vectors.
#[derive(Debug, Clone, PartialEq)]
pub struct Array {
    pub name: String,
    pub description: String,
    /// Positions in `ModelDescription::variables`, element 1 first.
    pub elements: Vec<usize>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
}

/// Everything a host and a file format need to know of a model.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelDescription {
    pub model_name: String,
    pub model_identifier: String,
    pub description: String,
    /// The FMI 2.0 GUID, also FMI 3.0's instantiationToken: a hash of the interface (and of what
    /// else defines the model, such as a URDF), set by [`ModelDescription::seal`].
    pub guid: String,
    pub variables: Vec<Variable>,
    pub arrays: Vec<Array>,
    pub experiment: Experiment,
    /// The period of the model's own ticks, if it has a fixed one (FMI 3.0 fixedInternalStepSize).
    pub fixed_internal_step_size: Option<f64>,
    /// Per value reference, the position of its variable in `variables` (u32::MAX: none).
    positions: Vec<u32>,
    /// Per value reference, what a get or set needs of it (None: no such variable). Built by
    /// [`ModelDescription::seal`], after which the variables do not change.
    access: Vec<Option<Access>>,
    /// Store slots of the Reals the model computes (outputs and calculated parameters), as runs
    /// of adjacent slots: checking them finite after a set is a scan of a few slices.
    computed_reals: Vec<std::ops::Range<usize>>,
    /// Slots no variable names, with their start values: a composite's inputs that a wire feeds
    /// inside it (crate::fmu::compose), which hold their part's start until the first exchange.
    unnamed: Vec<(Kind, usize, f64)>,
}

/// The part of a description that the variables do not give.
#[derive(Debug, Clone)]
pub struct Header {
    pub model_identifier: String,
    pub description: String,
    pub experiment: Experiment,
    pub fixed_internal_step_size: Option<f64>,
}

impl ModelDescription {
    /// A description of these variables (value references and slots assigned, arrays built) and
    /// of the slots no variable names (`unnamed`: kind, slot, start), not yet sealed with a GUID.
    pub fn new(
        header: Header,
        variables: Vec<Variable>,
        arrays: Vec<Array>,
        unnamed: Vec<(Kind, usize, f64)>,
    ) -> ModelDescription {
        let largest = variables.iter().map(|v| v.value_reference).max().unwrap_or(0) as usize;
        let mut positions = vec![u32::MAX; largest + 1];
        for (k, v) in variables.iter().enumerate() {
            positions[v.value_reference as usize] = k as u32;
        }
        let mut slots: Vec<usize> =
            variables.iter().filter(|v| v.kind == Kind::Real && v.causality.computed()).map(|v| v.slot).collect();
        slots.sort_unstable();
        let mut computed_reals: Vec<std::ops::Range<usize>> = Vec::new();
        for slot in slots {
            match computed_reals.last_mut() {
                Some(run) if run.end == slot => run.end += 1,
                _ => computed_reals.push(slot..slot + 1),
            }
        }
        ModelDescription {
            model_name: header.model_identifier.clone(),
            model_identifier: header.model_identifier,
            description: header.description,
            guid: String::new(),
            variables,
            arrays,
            experiment: header.experiment,
            fixed_internal_step_size: header.fixed_internal_step_size,
            positions,
            access: Vec::new(),
            computed_reals,
            unnamed,
        }
    }

    /// Sets the GUID to the hash of the canonical encoding of the interface and of `extra`,
    /// whatever else defines the model (a robot's URDF and settings); refuses a description that
    /// breaks its invariants.
    pub fn seal(mut self, extra: &[&str]) -> Result<ModelDescription, String> {
        self.check()?;
        self.access = self.positions.iter().map(|&p| self.variables.get(p as usize).map(Access::of)).collect();
        let mut bytes = self.canonical();
        for part in extra {
            Canonical(&mut bytes).text(part);
        }
        self.guid = super::guid::of(&bytes);
        Ok(self)
    }

    /// Every field that defines the interface, in a fixed order, as bytes: the GUID is their hash,
    /// so that it changes exactly when the interface does (and not when a writer's layout does).
    ///
    /// ```text
    /// "ftc-fmu interface 1" · model name · model identifier · description ·
    /// experiment start, stop, step · fixed internal step (flag + value) ·
    /// variables (count, then each: name, kind, causality, variability, min, max, start, unit,
    ///   description, slot, array (or u32::MAX), dependencies, initial dependencies,
    ///   feeds-through) · arrays (count, then each: name, description, its elements) ·
    /// unnamed slots (count, then each: kind, slot, start)
    /// ```
    /// Texts are a u32 byte count and the UTF-8 bytes, numbers their little-endian bits, enums a
    /// u8 in declaration order, dependencies the time flag and the sorted value references.
    pub fn canonical(&self) -> Vec<u8> {
        let mut bytes = Vec::new();
        let mut out = Canonical(&mut bytes);
        out.text("ftc-fmu interface 1");
        out.text(&self.model_name);
        out.text(&self.model_identifier);
        out.text(&self.description);
        let e = &self.experiment;
        [e.start, e.stop, e.step].into_iter().for_each(|x| out.number(x));
        out.byte(self.fixed_internal_step_size.is_some() as u8);
        out.number(self.fixed_internal_step_size.unwrap_or(0.0));
        out.count(self.variables.len());
        for v in &self.variables {
            out.text(&v.name);
            out.byte(v.kind as u8);
            out.byte(v.causality as u8);
            out.byte(v.variability as u8);
            [v.min, v.max, v.start].into_iter().for_each(|x| out.number(x));
            out.text(&v.unit);
            out.text(&v.description);
            out.count(v.slot);
            out.count(v.array.unwrap_or(u32::MAX as usize));
            out.dependencies(&v.dependencies);
            out.dependencies(&v.initial_dependencies);
            out.byte(v.feeds_through as u8);
        }
        out.count(self.arrays.len());
        for a in &self.arrays {
            out.text(&a.name);
            out.text(&a.description);
            out.count(a.elements.len());
            a.elements.iter().for_each(|&e| out.count(e));
        }
        out.count(self.unnamed.len());
        for &(kind, slot, start) in &self.unnamed {
            out.byte(kind as u8);
            out.count(slot);
            out.number(start);
        }
        bytes
    }

    /// The variable with this value reference, if any.
    pub fn variable(&self, value_reference: u32) -> Option<&Variable> {
        let position = *self.positions.get(value_reference as usize)?;
        self.variables.get(position as usize)
    }

    /// What a get or set needs of the variable with this value reference, if any (a sealed
    /// description's).
    #[inline]
    pub fn access(&self, value_reference: u32) -> Option<&Access> {
        self.access.get(value_reference as usize)?.as_ref()
    }

    /// The variable with this name, if any.
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The store slots of the computed Reals, as runs of adjacent slots.
    pub fn computed_reals(&self) -> &[std::ops::Range<usize>] {
        &self.computed_reals
    }

    /// How many store slots of `kind` the model has: its variables' and the unnamed ones.
    pub fn count(&self, kind: Kind) -> usize {
        let named = self.variables.iter().filter(|v| v.kind == kind).map(|v| v.slot);
        let unnamed = self.unnamed.iter().filter(|u| u.0 == kind).map(|u| u.1);
        named.chain(unnamed).map(|slot| slot + 1).max().unwrap_or(0)
    }

    /// The slots no variable names (kind, slot, start): the inputs a composite wires inside it.
    pub fn unnamed_starts(&self) -> &[(Kind, usize, f64)] {
        &self.unnamed
    }

    /// The unknowns of ModelStructure in Initialization Mode: outputs and calculated parameters.
    pub fn initial_unknowns(&self) -> impl Iterator<Item = &Variable> {
        self.variables.iter().filter(|v| v.causality.computed())
    }

    /// Why this description is not one a host could load, if it is not: unique names and value
    /// references, starts inside their ranges, dependencies on knowns only, arrays of alike scalars.
    pub fn check(&self) -> Result<(), String> {
        let refuse = |why: String| Err(format!("the description of {}: {why}", self.model_identifier));
        let mut names = BTreeSet::new();
        let mut references = BTreeSet::new();
        for (k, v) in self.variables.iter().enumerate() {
            // The writers rely on it: FMI 2.0's ModelStructure indices are value references.
            if v.value_reference as usize != k + 1 {
                return refuse(format!(
                    "{} has value reference {}, not its position {}",
                    v.name,
                    v.value_reference,
                    k + 1
                ));
            }
            if !names.insert(v.name.as_str()) {
                return refuse(format!("two variables are named {}", v.name));
            }
            if v.value_reference == 0 || !references.insert(v.value_reference) {
                return refuse(format!("{}: value reference {} is 0 or taken", v.name, v.value_reference));
            }
            if v.description.is_empty() {
                return refuse(format!("{} has no description", v.name));
            }
            if !v.causality.computed() && !(v.min..=v.max).contains(&v.start) {
                return refuse(format!("{}: start {} lies outside [{}, {}]", v.name, v.start, v.min, v.max));
            }
            if !v.unit.is_empty() && super::units::base_unit(&v.unit).is_none() {
                return refuse(format!(
                    "{} uses the unit {:?}, which has no base unit in fmu/units.rs",
                    v.name, v.unit
                ));
            }
            for deps in [&v.dependencies, &v.initial_dependencies] {
                for &known in &deps.knowns {
                    match self.variable(known) {
                        Some(k) if k.causality.known() => {}
                        _ => {
                            return refuse(format!(
                                "{} depends on value reference {known}, which is no input or parameter",
                                v.name
                            ))
                        }
                    }
                }
            }
        }
        for a in &self.arrays {
            let first = &self.variables[a.elements[0]];
            for &e in &a.elements {
                let v = &self.variables[e];
                let alike = v.kind == first.kind
                    && v.causality == first.causality
                    && v.variability == first.variability
                    && v.unit == first.unit
                    && v.min == first.min
                    && v.max == first.max
                    && v.array == first.array;
                if !alike {
                    return refuse(format!(
                        "the array {} mixes unlike elements ({} and {})",
                        a.name, first.name, v.name
                    ));
                }
            }
        }
        Ok(())
    }
}

/// The writer of [`ModelDescription::canonical`].
struct Canonical<'a>(&'a mut Vec<u8>);

impl Canonical<'_> {
    fn byte(&mut self, b: u8) {
        self.0.push(b);
    }
    fn count(&mut self, n: usize) {
        self.0.extend((n as u32).to_le_bytes());
    }
    fn number(&mut self, x: f64) {
        self.0.extend(x.to_bits().to_le_bytes());
    }
    fn text(&mut self, text: &str) {
        self.count(text.len());
        self.0.extend(text.as_bytes());
    }
    fn dependencies(&mut self, deps: &Dependencies) {
        self.byte(deps.time as u8);
        self.count(deps.knowns.len());
        deps.knowns.iter().for_each(|&k| self.count(k as usize));
    }
}
