//! The FMI 3.0 co-simulation modelDescription.xml of a model: the same library behind it as
//! behind the FMI 2.0 one (instantiationToken = the GUID, the same modelIdentifier), per-joint
//! signals and vectors as arrays (or, in the scalar flavour, as FMI 2.0's scalars, the token then
//! marked), and the independent variable `time`. Value references are the
//! 1-based positions in ModelVariables, `time` first: hosts that read ModelStructure's value
//! references as positions (OMSimulator 2.x does) then read them right too.
//!
//! ModelStructure lists, per output and per initial unknown, the whole variables it depends on
//! (FMI 3.0 lists dependencies between whole array variables): the inputs, the parameters and
//! `time` among its knowns, each of kind "dependent".

use super::{base_unit_attributes, causality_name, escape, number, value, variability_name};
use super::{AUTHOR, GENERATION_TOOL, VERSION};
use crate::fmu::description::{Causality, Dependencies, Kind, ModelDescription, Variable};
use crate::fmu::edition::Flavour;
use crate::fmu::logger::CATEGORIES;
use crate::fmu::units::distinct;
use std::collections::BTreeSet;
use std::fmt::Write;

/// The value reference of FMI 3.0's independent variable: the first in ModelVariables.
pub const TIME: u32 = 1;
pub const TIME_NAME: &str = "time";

/// The FMI 3.0 type of a kind.
pub fn type_name(kind: Kind) -> &'static str {
    match kind {
        Kind::Real => "Float64",
        Kind::Integer => "Int32",
        Kind::Boolean => "Boolean",
    }
}

/// One FMI 3.0 variable: a scalar, or an array of the scalars `elements`.
#[derive(Debug)]
pub struct Fmi3Variable<'d> {
    pub name: &'d str,
    pub value_reference: u32,
    pub description: &'d str,
    pub elements: Vec<&'d Variable>,
    pub array: bool,
}

impl<'d> Fmi3Variable<'d> {
    pub fn first(&self) -> &'d Variable {
        self.elements[0]
    }
    pub fn kind(&self) -> Kind {
        self.first().kind
    }
    pub fn causality(&self) -> Causality {
        self.first().causality
    }
    /// Computed by the FMU, so without a start value: an output or a calculated parameter.
    pub fn computed(&self) -> bool {
        self.causality().computed()
    }
    /// How many values a get or set of this variable moves.
    pub fn size(&self) -> usize {
        self.elements.len()
    }
    pub fn type_name(&self) -> &'static str {
        type_name(self.kind())
    }
}

/// The variables as FMI 3.0 shows them in this flavour, in order (without `time`), each with its
/// value reference: its position in ModelVariables.
pub fn variables(d: &ModelDescription, flavour: Flavour) -> Vec<Fmi3Variable<'_>> {
    let mut out = Vec::new();
    for v in &d.variables {
        let value_reference = TIME + 1 + out.len() as u32;
        match v.array.filter(|_| flavour == Flavour::Arrays) {
            Some(a) => {
                let array = &d.arrays[a];
                if array.elements[0] != (v.value_reference - 1) as usize {
                    continue;
                }
                out.push(Fmi3Variable {
                    name: &array.name,
                    value_reference,
                    description: &array.description,
                    elements: array.elements.iter().map(|&p| &d.variables[p]).collect(),
                    array: true,
                });
            }
            None => out.push(Fmi3Variable {
                name: &v.name,
                value_reference,
                description: &v.description,
                elements: vec![v],
                array: false,
            }),
        }
    }
    out
}

/// The FMI 3.0 value reference of the variable that holds each scalar (by the scalar's value
/// reference in the neutral description).
fn holders(variables: &[Fmi3Variable]) -> std::collections::HashMap<u32, u32> {
    variables.iter().flat_map(|v| v.elements.iter().map(move |e| (e.value_reference, v.value_reference))).collect()
}

fn dependency_attributes(holder: &std::collections::HashMap<u32, u32>, deps: &Dependencies) -> String {
    let mut knowns: BTreeSet<u32> = deps.knowns.iter().map(|k| holder[k]).collect();
    if deps.time {
        knowns.insert(TIME);
    }
    if knowns.is_empty() {
        return r#" dependencies="""#.to_string();
    }
    let list: Vec<String> = knowns.iter().map(u32::to_string).collect();
    let kinds = vec!["dependent"; list.len()];
    format!(r#" dependencies="{}" dependenciesKind="{}""#, list.join(" "), kinds.join(" "))
}

/// The union of the elements' dependencies.
fn whole(v: &Fmi3Variable, pick: impl Fn(&Variable) -> &Dependencies) -> Dependencies {
    let mut deps = Dependencies::default();
    for e in &v.elements {
        deps.extend(pick(e));
    }
    deps
}

pub fn model_description(d: &ModelDescription, flavour: Flavour) -> String {
    let fmi3 = variables(d, flavour);
    let holder = holders(&fmi3);
    let mut x = String::new();
    let w = &mut x;
    writeln!(w, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>").unwrap();
    writeln!(w, "<fmiModelDescription").unwrap();
    writeln!(w, "  fmiVersion=\"3.0\"").unwrap();
    writeln!(w, "  modelName=\"{}\"", escape(&d.model_name)).unwrap();
    writeln!(w, "  instantiationToken=\"{}\"", escape(&flavour.token(&d.guid))).unwrap();
    writeln!(w, "  description=\"{}\"", escape(&d.description)).unwrap();
    writeln!(w, "  author=\"{AUTHOR}\"\n  version=\"{VERSION}\"\n  generationTool=\"{GENERATION_TOOL}\"").unwrap();
    writeln!(w, "  variableNamingConvention=\"structured\">\n").unwrap();

    writeln!(w, "  <CoSimulation").unwrap();
    writeln!(w, "    modelIdentifier=\"{}\"", escape(&d.model_identifier)).unwrap();
    for (key, value) in [
        ("needsExecutionTool", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canGetAndSetFMUState", "true"),
        ("canSerializeFMUState", "true"),
        ("providesDirectionalDerivatives", "false"),
        ("providesAdjointDerivatives", "false"),
        ("providesPerElementDependencies", "false"),
        ("canHandleVariableCommunicationStepSize", "true"),
    ] {
        writeln!(w, "    {key}=\"{value}\"").unwrap();
    }
    if let Some(step) = d.fixed_internal_step_size {
        writeln!(w, "    fixedInternalStepSize=\"{}\"", number(step)).unwrap();
    }
    writeln!(
        w,
        "    maxOutputDerivativeOrder=\"0\"\n    providesIntermediateUpdate=\"false\"\n    mightReturnEarlyFromDoStep=\"false\"\n    \
         canReturnEarlyAfterIntermediateUpdate=\"false\"\n    hasEventMode=\"false\"\n    providesEvaluateDiscreteStates=\"false\"/>\n"
    )
    .unwrap();

    writeln!(w, "  <UnitDefinitions>").unwrap();
    // `s` for the independent variable.
    let units = distinct(d.variables.iter().map(|v| v.unit.as_str()).chain(["s"]));
    for unit in units {
        writeln!(w, "    <Unit name=\"{}\"><BaseUnit {}/></Unit>", escape(unit), base_unit_attributes(unit)).unwrap();
    }
    writeln!(w, "  </UnitDefinitions>\n").unwrap();

    writeln!(w, "  <LogCategories>").unwrap();
    for c in &CATEGORIES {
        writeln!(w, "    <Category name=\"{}\" description=\"{}\"/>", c.name, escape(&c.description("fmi3"))).unwrap();
    }
    writeln!(w, "  </LogCategories>\n").unwrap();
    let e = &d.experiment;
    writeln!(
        w,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"/>\n",
        number(e.start),
        number(e.stop),
        number(e.step)
    )
    .unwrap();

    writeln!(w, "  <ModelVariables>").unwrap();
    writeln!(
        w,
        "    <Float64 name=\"{TIME_NAME}\" valueReference=\"{TIME}\" causality=\"independent\" variability=\"continuous\" unit=\"s\" description=\"Simulation time\"/>"
    )
    .unwrap();
    for v in &fmi3 {
        let first = v.first();
        let mut a = format!("name=\"{}\" valueReference=\"{}\"", escape(v.name), v.value_reference);
        if !v.description.is_empty() {
            write!(a, " description=\"{}\"", escape(v.description)).unwrap();
        }
        write!(
            a,
            " causality=\"{}\" variability=\"{}\"",
            causality_name(first.causality),
            variability_name(first.variability)
        )
        .unwrap();
        let computed = first.causality.computed();
        if computed {
            a.push_str(" initial=\"calculated\"");
        }
        if first.kind == Kind::Real && !first.unit.is_empty() {
            write!(a, " unit=\"{}\"", escape(&first.unit)).unwrap();
        }
        if first.kind != Kind::Boolean {
            // An Int32's bounds cannot lie beyond its type's.
            let (lo, hi) = match first.kind {
                Kind::Real => (f64::MIN, f64::MAX),
                _ => (i32::MIN as f64, i32::MAX as f64),
            };
            if first.min.is_finite() && first.min >= lo {
                write!(a, " min=\"{}\"", value(first.kind, first.min)).unwrap();
            }
            if first.max.is_finite() && first.max <= hi {
                write!(a, " max=\"{}\"", value(first.kind, first.max)).unwrap();
            }
        }
        if !computed {
            let starts: Vec<String> = v.elements.iter().map(|e| value(first.kind, e.start)).collect();
            write!(a, " start=\"{}\"", starts.join(" ")).unwrap();
        }
        let t = type_name(first.kind);
        if v.array {
            writeln!(w, "    <{t} {a}>\n      <Dimension start=\"{}\"/>\n    </{t}>", v.elements.len()).unwrap();
        } else {
            writeln!(w, "    <{t} {a}/>").unwrap();
        }
    }
    writeln!(w, "  </ModelVariables>\n").unwrap();

    writeln!(w, "  <ModelStructure>").unwrap();
    for v in fmi3.iter().filter(|v| v.first().causality == Causality::Output) {
        let deps = dependency_attributes(&holder, &whole(v, |e| &e.dependencies));
        writeln!(w, "    <Output valueReference=\"{}\"{deps}/>", v.value_reference).unwrap();
    }
    for v in fmi3.iter().filter(|v| v.first().causality.computed()) {
        let deps = dependency_attributes(&holder, &whole(v, |e| &e.initial_dependencies));
        writeln!(w, "    <InitialUnknown valueReference=\"{}\"{deps}/>", v.value_reference).unwrap();
    }
    writeln!(w, "  </ModelStructure>\n").unwrap();
    writeln!(w, "</fmiModelDescription>").unwrap();
    x
}
