//! A model's interface: its variables and what the FMI layers need to know of them. The paper's
//! models get theirs from build.rs (static tables); a robot from a URDF builds its own at
//! instantiation, of the same types.

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    Enumeration,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Input,
    Output,
    Parameter,
    CalculatedParameter,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// One ScalarVariable of a model description.
#[derive(Debug)]
pub struct Variable {
    pub name: &'static str,
    pub value_reference: u32,
    pub kind: Kind,
    /// Index into the store's array of this kind (Enumeration values live with the Integers).
    pub slot: usize,
    pub causality: Causality,
    pub variability: Variability,
    /// Declared bounds (for an Enumeration: its smallest and largest item).
    pub min: f64,
    pub max: f64,
    /// An Enumeration's item values; empty for other kinds.
    pub items: &'static [i32],
    /// An input that some output depends on directly (ModelStructure/Outputs).
    pub feeds_through: bool,
    /// The start value (a Boolean as 0 or 1, an Integer or Enumeration as its value).
    pub start: f64,
    pub unit: &'static str,
    pub description: &'static str,
}

/// A variable of an interface built at run time, before it has a value reference and a slot:
/// what an XML generator and [`Variable`] need.
#[derive(Debug, Clone, PartialEq)]
pub struct Declared {
    pub name: String,
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Variability,
    pub min: f64,
    pub max: f64,
    pub start: f64,
    pub unit: String,
    pub description: String,
    /// For an output: the positions (in the declaration) of the inputs it depends on directly.
    pub depends_on: Vec<usize>,
}

/// Everything about a model that its XML says.
#[derive(Debug)]
pub struct ModelDescription {
    pub model_identifier: &'static str,
    pub guid: &'static str,
    /// The modelDescription.xml to ship, with its GUID filled in.
    pub xml: &'static str,
    pub variables: &'static [Variable],
    /// Per value reference, the position of its variable in `variables` (u32::MAX: none).
    pub positions: &'static [u32],
    /// Store slots of the Reals the model computes: outputs and calculated parameters.
    pub computed_reals: &'static [usize],
    pub log_categories: &'static [&'static str],
    pub default_stop_time: f64,
    pub default_step_size: f64,
}

impl ModelDescription {
    /// The variable with this value reference, if any.
    pub fn variable(&self, value_reference: u32) -> Option<&'static Variable> {
        let position = *self.positions.get(value_reference as usize)?;
        self.variables.get(position as usize)
    }
}

/// Typed slices of a model's generated value store, for the model-independent FMI layer.
pub trait ValueStore: Clone + Send + 'static {
    /// The interface these values belong to.
    fn description(&self) -> &'static ModelDescription;
    fn real(&self) -> &[f64];
    fn real_mut(&mut self) -> &mut [f64];
    fn integer(&self) -> &[i32];
    fn integer_mut(&mut self) -> &mut [i32];
    fn boolean(&self) -> &[bool];
    fn boolean_mut(&mut self) -> &mut [bool];
}
