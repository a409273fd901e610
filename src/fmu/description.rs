//! A model's interface: the one neutral description that every FMI call is checked against and
//! that every file format is written from (FMI 2.0 and FMI 3.0 XML, SSP, the documentation).
//! Nothing recovers it from XML text or from names: the paper's models and a robot from a URDF
//! alike build it from their declaration ([`super::declaration`]), a composed model from its
//! parts' ([`super::compose`]).
//!
//! It is shaped like FMI 3.0: a model has [`Variable`]s, each a scalar or an array of elements
//! (one per joint, a short vector), and every element is a [`Scalar`] with its own slot, start,
//! unit and dependencies (FMI 2.0's ScalarVariable). How value references number them is a
//! matter of the edition the host loaded ([`References`]): FMI 2.0 numbers the scalars, FMI 3.0
//! the variables (an array is one) or, in its scalar flavour, the scalars again, after `time`.

use super::edition::{Edition, Flavour};
use std::collections::BTreeSet;
use std::ops::Range;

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
    /// FMI 3.0's independent variable `time`: numbered by the FMI 3.0 editions, never declared.
    Independent,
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

/// The knowns an unknown depends on directly: inputs and parameters by their scalars' FMI 2.0
/// value references, and the independent variable.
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

/// One scalar: a variable of its own, or one element of an array (FMI 2.0's ScalarVariable).
#[derive(Debug, Clone, PartialEq)]
pub struct Scalar {
    /// `kp`, or `q[2]` for element 2 of `q`.
    pub name: String,
    /// Its FMI 2.0 value reference: its 1-based position in [`ModelDescription::scalars`].
    pub value_reference: u32,
    /// The variable it belongs to (in [`ModelDescription::variables`]) and its place in it
    /// (0 for element 1).
    pub variable: usize,
    pub element: usize,
    pub kind: Kind,
    /// Index into the store's slots of this kind.
    pub slot: usize,
    pub causality: Causality,
    pub variability: Variability,
    /// Declared bounds; infinite where there are none.
    pub min: f64,
    pub max: f64,
    /// The start value (a Boolean as 0 or 1, an Integer as its value); computed scalars have none.
    pub start: f64,
    pub unit: String,
    pub description: String,
    /// For an output: the knowns its value at a communication point depends on.
    pub dependencies: Dependencies,
    /// For an output or a calculated parameter: the knowns it depends on in Initialization Mode.
    pub initial_dependencies: Dependencies,
    /// An input that some output depends on directly: setting it recomputes the outputs.
    pub feeds_through: bool,
}

/// One variable as declared: a scalar, or elements (one per joint, a short vector) that FMI 3.0
/// shows as one array variable where they are alike.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// `kp`, `q`, `controller.q_des`.
    pub name: String,
    /// Of the whole (an array's, in FMI 3.0); each scalar has its own.
    pub description: String,
    /// Its scalars in [`ModelDescription::scalars`], element 1 first, at consecutive slots.
    pub scalars: Range<usize>,
    /// Declared with elements (per joint, a vector): its scalars are `name[1]` … `name[n]`.
    pub dimensioned: bool,
    /// FMI 3.0 shows it as one array variable (`<Dimension>`): elements of one unit.
    pub array: bool,
}

/// The value reference of FMI 3.0's independent variable, the first in its ModelVariables.
pub const TIME: u32 = 1;
pub const TIME_NAME: &str = "time";

/// What one value reference names in one edition: `count` scalars from `first` (an array's
/// elements, or a single scalar), or the independent variable; with what a get or a set needs of
/// them, in one small entry, so that the lookup on every call touches nothing else.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Target {
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Variability,
    /// An input that some output depends on directly (through any element).
    pub feeds_through: bool,
    /// One FMI 3.0 array variable.
    pub array: bool,
    /// The first scalar (in [`ModelDescription::scalars`]); the others follow it.
    pub first: u32,
    pub count: u32,
    /// The first scalar's slot; the others follow it.
    pub slot: u32,
    pub min: f64,
    pub max: f64,
}

impl Target {
    /// The independent variable.
    const TIME: Target = Target {
        kind: Kind::Real,
        causality: Causality::Independent,
        variability: Variability::Continuous,
        feeds_through: false,
        array: false,
        first: u32::MAX,
        count: 1,
        slot: u32::MAX,
        min: f64::NEG_INFINITY,
        max: f64::INFINITY,
    };

    /// Whether `value` is finite and inside the declared range (see
    /// [`super::simulation::check_value`] for the message when not).
    #[inline]
    pub fn admits(&self, value: f64) -> bool {
        value.is_finite() && value >= self.min && value <= self.max
    }

    /// Its scalars (none for the independent variable).
    pub fn scalars(&self) -> Range<usize> {
        match self.causality {
            Causality::Independent => 0..0,
            _ => self.first as usize..(self.first + self.count) as usize,
        }
    }
}

/// How one edition numbers a model's variables: per value reference (from 1), what it names,
/// and per scalar, the value reference that holds it. Built once per description and edition;
/// the instance indexes it on every get and set, and the writers number their files by it.
#[derive(Debug, Clone, PartialEq)]
pub struct References {
    pub edition: Edition,
    /// The target of value reference k + 1.
    targets: Vec<Target>,
    /// The value reference of the target each scalar belongs to.
    holders: Vec<u32>,
}

impl References {
    fn number(scalars: &[Scalar], variables: &[Variable], edition: Edition) -> References {
        let mut targets = Vec::new();
        let mut holders = vec![0; scalars.len()];
        if edition != Edition::Fmi2 {
            targets.push(Target::TIME);
        }
        let mut hold = |targets: &mut Vec<Target>, range: Range<usize>, array: bool| {
            let first = &scalars[range.start];
            targets.push(Target {
                kind: first.kind,
                causality: first.causality,
                variability: first.variability,
                feeds_through: scalars[range.clone()].iter().any(|s| s.feeds_through),
                array,
                first: range.start as u32,
                count: range.len() as u32,
                slot: first.slot as u32,
                min: first.min,
                max: first.max,
            });
            let reference = targets.len() as u32;
            range.for_each(|k| holders[k] = reference);
        };
        for v in variables {
            if edition == Edition::Fmi3(Flavour::Arrays) && v.array {
                hold(&mut targets, v.scalars.clone(), true);
            } else {
                v.scalars.clone().for_each(|k| hold(&mut targets, k..k + 1, false));
            }
        }
        References { edition, targets, holders }
    }

    /// What value reference `vr` names, if anything.
    #[inline]
    pub fn get(&self, vr: u32) -> Option<&Target> {
        self.targets.get(vr.wrapping_sub(1) as usize)
    }

    /// The value reference that holds scalar `k`.
    pub fn holder(&self, k: usize) -> u32 {
        self.holders[k]
    }

    /// How many value references there are (`time` too).
    pub fn len(&self) -> usize {
        self.targets.len()
    }

    pub fn is_empty(&self) -> bool {
        self.targets.is_empty()
    }

    /// Every value reference and what it names, in order.
    pub fn iter(&self) -> impl Iterator<Item = (u32, &Target)> {
        self.targets.iter().enumerate().map(|(k, t)| (k as u32 + 1, t))
    }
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
    /// Every scalar, in FMI 2.0's order.
    pub scalars: Vec<Scalar>,
    /// The variables as declared; their scalars follow each other in `scalars`.
    pub variables: Vec<Variable>,
    pub experiment: Experiment,
    /// The period of the model's own ticks, if it has a fixed one (FMI 3.0 fixedInternalStepSize).
    pub fixed_internal_step_size: Option<f64>,
    /// How each edition numbers the variables (by [`Edition::index`]); built by
    /// [`ModelDescription::seal`], after which the variables do not change.
    references: Vec<References>,
    /// Store slots of the Reals the model computes (outputs and calculated parameters), as runs
    /// of adjacent slots: checking them finite after a set is a scan of a few slices.
    computed_reals: Vec<Range<usize>>,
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
    /// A description of these scalars and variables (value references and slots assigned) and
    /// of the slots no variable names (`unnamed`: kind, slot, start), not yet sealed with a GUID.
    pub fn new(
        header: Header,
        scalars: Vec<Scalar>,
        variables: Vec<Variable>,
        unnamed: Vec<(Kind, usize, f64)>,
    ) -> ModelDescription {
        let mut slots: Vec<usize> =
            scalars.iter().filter(|s| s.kind == Kind::Real && s.causality.computed()).map(|s| s.slot).collect();
        slots.sort_unstable();
        let mut computed_reals: Vec<Range<usize>> = Vec::new();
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
            scalars,
            variables,
            experiment: header.experiment,
            fixed_internal_step_size: header.fixed_internal_step_size,
            references: Vec::new(),
            computed_reals,
            unnamed,
        }
    }

    /// Numbers the variables in every edition and sets the GUID to the hash of the canonical
    /// encoding of the interface and of `extra`, whatever else defines the model (a robot's URDF
    /// and settings); refuses a description that breaks its invariants.
    pub fn seal(mut self, extra: &[&str]) -> Result<ModelDescription, String> {
        self.check()?;
        self.references =
            Edition::ALL.iter().map(|&edition| References::number(&self.scalars, &self.variables, edition)).collect();
        self.check_names()?;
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
    /// "ftc-fmu interface 2" · model name · model identifier · description ·
    /// experiment start, stop, step · fixed internal step (flag + value) ·
    /// scalars (count, then each: name, variable, element, kind, causality, variability, min,
    ///   max, start, unit, description, slot, dependencies, initial dependencies, feeds-through) ·
    /// variables (count, then each: name, description, first scalar, scalar count, dimensioned,
    ///   array) · unnamed slots (count, then each: kind, slot, start)
    /// ```
    /// Texts are a u32 byte count and the UTF-8 bytes, numbers their little-endian bits, counts
    /// and indices a u32, enums and flags a u8 (enums in declaration order), dependencies the time
    /// flag and the sorted value references.
    pub fn canonical(&self) -> Vec<u8> {
        let mut bytes = Vec::new();
        let mut out = Canonical(&mut bytes);
        out.text("ftc-fmu interface 2");
        out.text(&self.model_name);
        out.text(&self.model_identifier);
        out.text(&self.description);
        let e = &self.experiment;
        [e.start, e.stop, e.step].into_iter().for_each(|x| out.number(x));
        out.byte(self.fixed_internal_step_size.is_some() as u8);
        out.number(self.fixed_internal_step_size.unwrap_or(0.0));
        out.count(self.scalars.len());
        for s in &self.scalars {
            out.text(&s.name);
            out.count(s.variable);
            out.count(s.element);
            out.byte(s.kind as u8);
            out.byte(s.causality as u8);
            out.byte(s.variability as u8);
            [s.min, s.max, s.start].into_iter().for_each(|x| out.number(x));
            out.text(&s.unit);
            out.text(&s.description);
            out.count(s.slot);
            out.dependencies(&s.dependencies);
            out.dependencies(&s.initial_dependencies);
            out.byte(s.feeds_through as u8);
        }
        out.count(self.variables.len());
        for v in &self.variables {
            out.text(&v.name);
            out.text(&v.description);
            out.count(v.scalars.start);
            out.count(v.scalars.len());
            out.byte(v.dimensioned as u8);
            out.byte(v.array as u8);
        }
        out.count(self.unnamed.len());
        for &(kind, slot, start) in &self.unnamed {
            out.byte(kind as u8);
            out.count(slot);
            out.number(start);
        }
        bytes
    }

    /// How `edition` numbers the variables (a sealed description's).
    #[inline]
    pub fn references(&self, edition: Edition) -> &References {
        &self.references[edition.index()]
    }

    /// The scalar with this FMI 2.0 value reference, if any.
    pub fn scalar(&self, value_reference: u32) -> Option<&Scalar> {
        self.scalars.get(value_reference.wrapping_sub(1) as usize)
    }

    /// The scalar with this name (`kp`, `q[2]`), if any.
    pub fn scalar_named(&self, name: &str) -> Option<&Scalar> {
        self.scalars.iter().find(|s| s.name == name)
    }

    /// The variable with this name (`kp`, `q`), if any.
    pub fn variable_named(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The name of what a value reference names: an array's (`q`), a scalar's (`q[2]`), `time`.
    pub fn name_of(&self, t: &Target) -> &str {
        match t.causality {
            Causality::Independent => TIME_NAME,
            _ if t.array => &self.variables[self.scalars[t.first as usize].variable].name,
            _ => &self.scalars[t.first as usize].name,
        }
    }

    /// The description of what a value reference names.
    pub fn description_of(&self, t: &Target) -> &str {
        match t.causality {
            Causality::Independent => "Simulation time",
            _ if t.array => &self.variables[self.scalars[t.first as usize].variable].description,
            _ => &self.scalars[t.first as usize].description,
        }
    }

    /// The store slots of the computed Reals, as runs of adjacent slots.
    pub fn computed_reals(&self) -> &[Range<usize>] {
        &self.computed_reals
    }

    /// How many store slots of `kind` the model has: its scalars' and the unnamed ones.
    pub fn count(&self, kind: Kind) -> usize {
        let named = self.scalars.iter().filter(|s| s.kind == kind).map(|s| s.slot);
        let unnamed = self.unnamed.iter().filter(|u| u.0 == kind).map(|u| u.1);
        named.chain(unnamed).map(|slot| slot + 1).max().unwrap_or(0)
    }

    /// The slots no variable names (kind, slot, start): the inputs a composite wires inside it.
    pub fn unnamed_starts(&self) -> &[(Kind, usize, f64)] {
        &self.unnamed
    }

    /// The unknowns of ModelStructure in Initialization Mode: outputs and calculated parameters.
    pub fn initial_unknowns(&self) -> impl Iterator<Item = &Scalar> {
        self.scalars.iter().filter(|s| s.causality.computed())
    }

    /// Why this description is not one a host could load, if it is not: unique names and value
    /// references, starts inside their ranges, dependencies on knowns only, variables that cover
    /// the scalars in order, arrays of alike scalars at consecutive slots.
    pub fn check(&self) -> Result<(), String> {
        let refuse = |why: String| Err(format!("the description of {}: {why}", self.model_identifier));
        let mut names = BTreeSet::new();
        for (k, s) in self.scalars.iter().enumerate() {
            // The writers rely on it: FMI 2.0's ModelStructure indices are value references.
            if s.value_reference as usize != k + 1 {
                return refuse(format!(
                    "{} has value reference {}, not its position {}",
                    s.name,
                    s.value_reference,
                    k + 1
                ));
            }
            if !names.insert(s.name.as_str()) {
                return refuse(format!("two variables are named {}", s.name));
            }
            if s.description.is_empty() {
                return refuse(format!("{} has no description", s.name));
            }
            if s.causality == Causality::Independent {
                return refuse(format!("{} is declared independent: only FMI 3.0's time is", s.name));
            }
            if !s.causality.computed() && !(s.min..=s.max).contains(&s.start) {
                return refuse(format!("{}: start {} lies outside [{}, {}]", s.name, s.start, s.min, s.max));
            }
            if !s.unit.is_empty() && super::units::base_unit(&s.unit).is_none() {
                return refuse(format!(
                    "{} uses the unit {:?}, which has no base unit in fmu/units.rs",
                    s.name, s.unit
                ));
            }
            for deps in [&s.dependencies, &s.initial_dependencies] {
                for &known in &deps.knowns {
                    match self.scalar(known) {
                        Some(k) if k.causality.known() => {}
                        _ => {
                            return refuse(format!(
                                "{} depends on value reference {known}, which is no input or parameter",
                                s.name
                            ))
                        }
                    }
                }
            }
        }
        let mut next = 0;
        for (p, v) in self.variables.iter().enumerate() {
            if v.scalars.start != next || v.scalars.is_empty() {
                return refuse(format!("the variable {} does not own the scalars after the previous one's", v.name));
            }
            next = v.scalars.end;
            let first = &self.scalars[v.scalars.start];
            for (k, s) in self.scalars[v.scalars.clone()].iter().enumerate() {
                if s.variable != p || s.element != k {
                    return refuse(format!("{} is not element {} of {}", s.name, k + 1, v.name));
                }
                let alike = s.kind == first.kind
                    && s.causality == first.causality
                    && s.variability == first.variability
                    && s.min == first.min
                    && s.max == first.max
                    && s.slot == first.slot + k;
                if !alike || (v.array && s.unit != first.unit) {
                    return refuse(format!(
                        "the variable {} mixes unlike elements ({} and {})",
                        v.name, first.name, s.name
                    ));
                }
            }
        }
        if next != self.scalars.len() {
            return refuse("some scalars belong to no variable".into());
        }
        Ok(())
    }

    /// Why some edition would name two of its variables alike, if one would.
    fn check_names(&self) -> Result<(), String> {
        for edition in Edition::ALL {
            let mut names = BTreeSet::new();
            for (_, t) in self.references(edition).iter() {
                if !names.insert(self.name_of(t)) {
                    return Err(format!(
                        "the description of {}: {edition:?} would name two variables {}",
                        self.model_identifier,
                        self.name_of(t)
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
