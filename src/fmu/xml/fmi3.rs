//! The FMI 3.0 co-simulation modelDescription.xml of a model: the same library behind it as
//! behind the FMI 2.0 one (instantiationToken = the GUID, the same modelIdentifier), per-joint
//! signals and vectors as arrays (or, in the scalar flavour, an option of this writer, as FMI
//! 2.0's scalars, the token then marked), and the independent variable `time`. The variables and
//! their value references are the edition's ([`References`]): the 1-based positions in
//! ModelVariables, `time` first, so that hosts that read ModelStructure's value references as
//! positions (OMSimulator 2.x does) read them right too.
//!
//! ModelStructure lists, per output and per initial unknown, the whole variables it depends on
//! (FMI 3.0 lists dependencies between whole array variables): the inputs, the parameters and
//! `time` among its knowns, each of kind "dependent".

use super::{base_unit_attributes, causality_name, escape, number, value, variability_name};
use super::{AUTHOR, GENERATION_TOOL, VERSION};
use crate::fmu::description::{Causality, Dependencies, Kind, ModelDescription, References, Target, TIME, TIME_NAME};
use crate::fmu::edition::{Edition, Flavour};
use crate::fmu::logger::CATEGORIES;
use crate::fmu::units::distinct;
use std::collections::BTreeSet;
use std::fmt::Write;

/// The FMI 3.0 type of a kind.
pub fn type_name(kind: Kind) -> &'static str {
    match kind {
        Kind::Real => "Float64",
        Kind::Integer => "Int32",
        Kind::Boolean => "Boolean",
    }
}

/// The FMI 3.0 value references of the knowns of `deps` (an array's for its elements), and of
/// `time` if they depend on it.
fn dependency_attributes(references: &References, deps: &Dependencies) -> String {
    let mut knowns: BTreeSet<u32> = deps.knowns.iter().map(|&k| references.holder((k - 1) as usize)).collect();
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

/// The union of the elements' dependencies (FMI 3.0 lists them per whole variable).
fn whole(d: &ModelDescription, t: &Target, initial: bool) -> Dependencies {
    let mut deps = Dependencies::default();
    for s in &d.scalars[t.scalars()] {
        deps.extend(if initial { &s.initial_dependencies } else { &s.dependencies });
    }
    deps
}

pub fn model_description(d: &ModelDescription, flavour: Flavour) -> String {
    let references = d.references(Edition::Fmi3(flavour));
    let variables = || references.iter().filter(|(_, t)| t.causality != Causality::Independent);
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
    // `s` for the independent variable: never an empty element (which fmusim v0.0.39 refuses; the
    // FMI 2.0 writer omits it where no variable has a unit).
    let units = distinct(d.scalars.iter().map(|v| v.unit.as_str()).chain(["s"]));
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
    for (vr, t) in variables() {
        let elements = &d.scalars[t.scalars()];
        let first = &elements[0];
        let mut a = format!("name=\"{}\" valueReference=\"{vr}\"", escape(d.name_of(t)));
        let description = d.description_of(t);
        if !description.is_empty() {
            write!(a, " description=\"{}\"", escape(description)).unwrap();
        }
        write!(a, " causality=\"{}\" variability=\"{}\"", causality_name(t.causality), variability_name(t.variability))
            .unwrap();
        let computed = t.causality.computed();
        if computed {
            a.push_str(" initial=\"calculated\"");
        }
        if t.kind == Kind::Real && !first.unit.is_empty() {
            write!(a, " unit=\"{}\"", escape(&first.unit)).unwrap();
        }
        if t.kind != Kind::Boolean {
            // An Int32's bounds cannot lie beyond its type's.
            let (lo, hi) = match t.kind {
                Kind::Real => (f64::MIN, f64::MAX),
                _ => (i32::MIN as f64, i32::MAX as f64),
            };
            if t.min.is_finite() && t.min >= lo {
                write!(a, " min=\"{}\"", value(t.kind, t.min)).unwrap();
            }
            if t.max.is_finite() && t.max <= hi {
                write!(a, " max=\"{}\"", value(t.kind, t.max)).unwrap();
            }
        }
        if !computed {
            let starts: Vec<String> = elements.iter().map(|e| value(t.kind, e.start)).collect();
            write!(a, " start=\"{}\"", starts.join(" ")).unwrap();
        }
        let type_ = type_name(t.kind);
        if t.array {
            writeln!(w, "    <{type_} {a}>\n      <Dimension start=\"{}\"/>\n    </{type_}>", t.count).unwrap();
        } else {
            writeln!(w, "    <{type_} {a}/>").unwrap();
        }
    }
    writeln!(w, "  </ModelVariables>\n").unwrap();

    writeln!(w, "  <ModelStructure>").unwrap();
    for (vr, t) in variables().filter(|(_, t)| t.causality == Causality::Output) {
        let deps = dependency_attributes(references, &whole(d, t, false));
        writeln!(w, "    <Output valueReference=\"{vr}\"{deps}/>").unwrap();
    }
    for (vr, t) in variables().filter(|(_, t)| t.causality.computed()) {
        let deps = dependency_attributes(references, &whole(d, t, true));
        writeln!(w, "    <InitialUnknown valueReference=\"{vr}\"{deps}/>").unwrap();
    }
    writeln!(w, "  </ModelStructure>\n").unwrap();
    writeln!(w, "</fmiModelDescription>").unwrap();
    x
}
