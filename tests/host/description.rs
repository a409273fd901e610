//! A modelDescription.xml as a host reads it: the variables with their value references, types,
//! causalities, ranges, start values and array sizes, and the ModelStructure's dependencies. The
//! tests learn a model's interface from the file its FMU carries (written by the crate's XML
//! writers), not from the crate's tables, so they see what every host sees.

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

/// A variable's type, as both versions have it (FMI 2.0's Real, Integer, Boolean).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Float64,
    Int32,
    Boolean,
}

impl Kind {
    pub const ALL: [Kind; 3] = [Kind::Float64, Kind::Int32, Kind::Boolean];
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

impl Causality {
    /// What a host may set: parameters and inputs.
    pub fn known(self) -> bool {
        matches!(self, Causality::Parameter | Causality::Input)
    }
    /// What the FMU computes.
    pub fn computed(self) -> bool {
        matches!(self, Causality::Output | Causality::CalculatedParameter | Causality::Local)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// One variable of the file: a scalar, or in FMI 3.0 an array of `elements.len()` values.
#[derive(Debug, Clone)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Variability,
    pub unit: String,
    /// The declared range; ±inf where the file declares none (booleans: [0, 1]).
    pub min: f64,
    pub max: f64,
    /// The start value of each element (booleans as 0 and 1); empty where there is none.
    pub start: Vec<f64>,
    /// The name of each element: `q[1]`, `q[2]` for an array `q`, the name itself for a scalar.
    pub elements: Vec<String>,
    /// The ModelStructure's dependencies as value references, at communication points (an
    /// Output) and in Initialization Mode (an InitialUnknown): None where the variable is not
    /// listed, Some(None) where it is without a dependencies attribute (on every known).
    pub dependencies: Option<Option<Vec<u32>>>,
    pub initial_dependencies: Option<Option<Vec<u32>>>,
}

impl Variable {
    pub fn size(&self) -> usize {
        self.elements.len()
    }
    /// Whether a host may set it in Step Mode (an input, or a tunable parameter).
    pub fn settable_between_steps(&self) -> bool {
        self.causality == Causality::Input
            || (self.causality == Causality::Parameter && self.variability == Variability::Tunable)
    }
}

/// One element of a variable: the variable's position in `Description::variables` and the
/// element's position in it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Element {
    pub variable: usize,
    pub offset: usize,
}

/// A modelDescription.xml of either version.
#[derive(Debug, Clone)]
pub struct Description {
    /// "2.0" or "3.0".
    pub fmi_version: String,
    pub model_identifier: String,
    /// The guid (FMI 2.0) or instantiationToken (FMI 3.0) a host passes to instantiate.
    pub token: String,
    pub variables: Vec<Variable>,
    /// The DefaultExperiment's step size, and the FMI 3.0 fixedInternalStepSize if declared.
    pub step_size: Option<f64>,
    pub fixed_internal_step_size: Option<f64>,
    /// The LogCategories a host may switch on.
    pub log_categories: Vec<String>,
}

fn attribute(e: &BytesStart, name: &str) -> Option<String> {
    e.attributes()
        .map(|a| a.expect("a well-formed attribute"))
        .find(|a| a.key.as_ref() == name.as_bytes())
        .map(|a| a.unescape_value().expect("a well-formed value").into_owned())
}

fn number(text: &str) -> f64 {
    match text {
        "true" => 1.0,
        "false" => 0.0,
        t => t.parse().unwrap_or_else(|_| panic!("{t:?} is not a number")),
    }
}

fn list(text: &str) -> Vec<f64> {
    text.split_whitespace().map(number).collect()
}

fn references(text: &str) -> Vec<u32> {
    text.split_whitespace().map(|r| r.parse().expect("a value reference")).collect()
}

fn causality(text: Option<&str>) -> Causality {
    match text.unwrap_or("local") {
        "parameter" => Causality::Parameter,
        "calculatedParameter" => Causality::CalculatedParameter,
        "input" => Causality::Input,
        "output" => Causality::Output,
        "local" => Causality::Local,
        "independent" => Causality::Independent,
        other => panic!("causality {other:?}"),
    }
}

fn variability(text: Option<&str>) -> Variability {
    match text.unwrap_or("continuous") {
        "constant" => Variability::Constant,
        "fixed" => Variability::Fixed,
        "tunable" => Variability::Tunable,
        "discrete" => Variability::Discrete,
        "continuous" => Variability::Continuous,
        other => panic!("variability {other:?}"),
    }
}

fn kind(element: &[u8]) -> Option<Kind> {
    match element {
        b"Real" | b"Float64" => Some(Kind::Float64),
        b"Integer" | b"Int32" => Some(Kind::Int32),
        b"Boolean" => Some(Kind::Boolean),
        _ => None,
    }
}

/// The type attributes (unit, min, max, start) of a variable, from its own element (FMI 3.0) or
/// its type child (FMI 2.0).
fn typed(variable: &mut Variable, e: &BytesStart) {
    if let Some(unit) = attribute(e, "unit") {
        variable.unit = unit;
    }
    if let Some(min) = attribute(e, "min") {
        variable.min = number(&min);
    }
    if let Some(max) = attribute(e, "max") {
        variable.max = number(&max);
    }
    if let Some(start) = attribute(e, "start") {
        variable.start = list(&start);
    }
}

fn new_variable(e: &BytesStart, kind: Kind) -> Variable {
    let (min, max) = if kind == Kind::Boolean { (0.0, 1.0) } else { (f64::NEG_INFINITY, f64::INFINITY) };
    let name = attribute(e, "name").expect("a variable has a name");
    Variable {
        elements: vec![name.clone()],
        name,
        value_reference: attribute(e, "valueReference").expect("a value reference").parse().unwrap(),
        kind,
        causality: causality(attribute(e, "causality").as_deref()),
        variability: variability(attribute(e, "variability").as_deref()),
        unit: String::new(),
        min,
        max,
        start: Vec::new(),
        dependencies: None,
        initial_dependencies: None,
    }
}

impl Description {
    /// Reads a modelDescription.xml of FMI 2.0 or FMI 3.0.
    pub fn parse(xml: &str) -> Description {
        let mut reader = Reader::from_str(xml);
        let mut d = Description {
            fmi_version: String::new(),
            model_identifier: String::new(),
            token: String::new(),
            variables: Vec::new(),
            step_size: None,
            fixed_internal_step_size: None,
            log_categories: Vec::new(),
        };
        // FMI 2.0's ScalarVariable in progress (its type is a child element).
        let mut scalar: Option<BytesStart<'static>> = None;
        // FMI 2.0's ModelStructure lists by index (1-based position in ModelVariables).
        let mut structure: Option<&'static str> = None;
        let mut by_index: Vec<(bool, usize, Option<Vec<usize>>)> = Vec::new();
        loop {
            let event =
                reader.read_event().unwrap_or_else(|e| panic!("not well-formed at {}: {e}", reader.error_position()));
            let e = match event {
                Event::Eof => break,
                Event::Start(e) | Event::Empty(e) => e.into_owned(),
                Event::End(e) => {
                    match e.name().as_ref() {
                        b"ScalarVariable" => scalar = None,
                        b"Outputs" | b"InitialUnknowns" => structure = None,
                        _ => {}
                    }
                    continue;
                }
                _ => continue,
            };
            let tag = e.name().as_ref().to_vec();
            match tag.as_slice() {
                b"fmiModelDescription" => {
                    d.fmi_version = attribute(&e, "fmiVersion").expect("fmiVersion");
                    d.token = attribute(&e, "guid").or_else(|| attribute(&e, "instantiationToken")).expect("a token");
                }
                b"CoSimulation" => {
                    d.model_identifier = attribute(&e, "modelIdentifier").expect("modelIdentifier");
                    d.fixed_internal_step_size = attribute(&e, "fixedInternalStepSize").map(|s| number(&s));
                }
                b"DefaultExperiment" => d.step_size = attribute(&e, "stepSize").map(|s| number(&s)),
                b"ScalarVariable" => scalar = Some(e.clone()),
                b"Category" => d.log_categories.push(attribute(&e, "name").expect("a category has a name")),
                b"Dimension" => {
                    let v = d.variables.last_mut().expect("a Dimension belongs to a variable");
                    let n: usize = attribute(&e, "start").expect("a fixed dimension").parse().unwrap();
                    v.elements = (1..=n).map(|k| format!("{}[{k}]", v.name)).collect();
                }
                b"Outputs" | b"InitialUnknowns" => {
                    structure = Some(if tag == b"Outputs" { "outputs" } else { "initial" })
                }
                b"Unknown" => {
                    let index: usize = attribute(&e, "index").expect("an index").parse().unwrap();
                    // No dependencies attribute: it depends on every known.
                    let dependencies: Option<Vec<usize>> = attribute(&e, "dependencies")
                        .map(|t| t.split_whitespace().map(|i| i.parse().unwrap()).collect());
                    by_index.push((structure == Some("outputs"), index, dependencies));
                }
                b"Output" | b"InitialUnknown" => {
                    let vr: u32 = attribute(&e, "valueReference").expect("a value reference").parse().unwrap();
                    let dependencies = attribute(&e, "dependencies").map(|t| references(&t));
                    let v = d.variables.iter_mut().find(|v| v.value_reference == vr).expect("a known unknown");
                    let listed = if tag == b"Output" { &mut v.dependencies } else { &mut v.initial_dependencies };
                    *listed = Some(dependencies);
                }
                t => {
                    if let Some(kind) = kind(t) {
                        match &scalar {
                            // FMI 2.0: the type child of a ScalarVariable.
                            Some(s) => {
                                let mut v = new_variable(s, kind);
                                typed(&mut v, &e);
                                d.variables.push(v);
                            }
                            // FMI 3.0: the variable itself.
                            None => {
                                let mut v = new_variable(&e, kind);
                                typed(&mut v, &e);
                                d.variables.push(v);
                            }
                        }
                    }
                }
            }
        }
        for (outputs, index, dependencies) in by_index {
            let vrs: Option<Vec<u32>> =
                dependencies.map(|ds| ds.iter().map(|&i| d.variables[i - 1].value_reference).collect());
            let v = &mut d.variables[index - 1];
            let listed = if outputs { &mut v.dependencies } else { &mut v.initial_dependencies };
            *listed = Some(vrs);
        }
        d
    }

    pub fn is_fmi3(&self) -> bool {
        self.fmi_version.starts_with('3')
    }

    /// The variable of this name.
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The variable with this value reference.
    pub fn by_reference(&self, vr: u32) -> Option<&Variable> {
        self.variables.iter().find(|v| v.value_reference == vr)
    }

    /// What a name addresses, element by element, whatever the version: a variable (all its
    /// elements), an element of an FMI 3.0 array (`q[2]` of `q`), or the scalars `name[1]`,
    /// `name[2]`, … that FMI 2.0 (and FMI 3.0 without arrays) makes of an array.
    pub fn resolve(&self, name: &str) -> Option<Vec<Element>> {
        if let Some(i) = self.variables.iter().position(|v| v.name == name) {
            return Some((0..self.variables[i].size()).map(|offset| Element { variable: i, offset }).collect());
        }
        if let Some((base, rest)) = name.split_once('[') {
            let k: Option<usize> = rest.strip_suffix(']').and_then(|k| k.parse().ok());
            if let (Some(k), Some(i)) = (k, self.variables.iter().position(|v| v.name == base)) {
                if k >= 1 && k <= self.variables[i].size() && self.variables[i].size() > 1 {
                    return Some(vec![Element { variable: i, offset: k - 1 }]);
                }
            }
        }
        let prefix = format!("{name}[");
        let scalars: Vec<Element> = self
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.size() == 1 && v.name.starts_with(&prefix))
            .map(|(variable, _)| Element { variable, offset: 0 })
            .collect();
        (!scalars.is_empty()).then_some(scalars)
    }

    /// Every element by name, in the order of the file (elements of an array in order).
    pub fn elements(&self) -> impl Iterator<Item = (&str, &Variable)> {
        self.variables.iter().flat_map(|v| v.elements.iter().map(move |e| (e.as_str(), v)))
    }

    /// The variables a host sets and reads, without FMI 3.0's independent variable.
    pub fn interface(&self) -> impl Iterator<Item = &Variable> {
        self.variables.iter().filter(|v| v.causality != Causality::Independent)
    }
}
