//! The FMI 2.0 co-simulation modelDescription.xml of a model.
//!
//! ModelStructure lists, per output, the inputs it depends on at a communication point (FMI 2.0
//! counts inputs and states among the knowns there, not parameters), and per initial unknown
//! (outputs and calculated parameters) the inputs and parameters (`initial="exact"`) it depends
//! on in Initialization Mode; every listed dependency is of kind "dependent".

use super::{base_unit_attributes, causality_name, escape, number, value, variability_name};
use super::{AUTHOR, GENERATION_TOOL, VERSION};
use crate::fmu::description::{Causality, Dependencies, Kind, ModelDescription};
use crate::fmu::logger::CATEGORIES;
use crate::fmu::units::distinct;
use std::fmt::Write;

/// `dependencies="…" dependenciesKind="…"` for the knowns of `deps` that `listed` admits.
fn dependency_attributes(d: &ModelDescription, deps: &Dependencies, listed: impl Fn(Causality) -> bool) -> String {
    let knowns: Vec<String> = deps
        .knowns
        .iter()
        .filter(|&&k| d.scalar(k).is_some_and(|v| listed(v.causality)))
        .map(|k| k.to_string())
        .collect();
    if knowns.is_empty() {
        return r#" dependencies="""#.to_string();
    }
    let kinds = vec!["dependent"; knowns.len()];
    format!(r#" dependencies="{}" dependenciesKind="{}""#, knowns.join(" "), kinds.join(" "))
}

pub fn model_description(d: &ModelDescription) -> String {
    let mut x = String::new();
    writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#).unwrap();
    writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{}" description="{}" author="{AUTHOR}" version="{VERSION}" generationTool="{GENERATION_TOOL}" variableNamingConvention="structured" numberOfEventIndicators="0">"#,
        escape(&d.model_name),
        escape(&d.guid),
        escape(&d.description),
    )
    .unwrap();
    writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#,
        escape(&d.model_identifier)
    )
    .unwrap();
    // No element where no variable has a unit: the schema wants at least one Unit inside, and
    // fmusim (v0.0.39) refuses an FMU with an empty one.
    let units = distinct(d.scalars.iter().map(|v| v.unit.as_str()));
    if !units.is_empty() {
        writeln!(x, "  <UnitDefinitions>").unwrap();
        for unit in units {
            writeln!(x, r#"    <Unit name="{}"><BaseUnit {}/></Unit>"#, escape(unit), base_unit_attributes(unit))
                .unwrap();
        }
        writeln!(x, "  </UnitDefinitions>").unwrap();
    }
    writeln!(x, "  <LogCategories>").unwrap();
    for c in &CATEGORIES {
        writeln!(x, r#"    <Category name="{}" description="{}"/>"#, c.name, escape(&c.description("fmi2"))).unwrap();
    }
    writeln!(x, "  </LogCategories>").unwrap();
    let e = &d.experiment;
    writeln!(
        x,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}" stepSize="{}"/>"#,
        number(e.start),
        number(e.stop),
        number(e.step)
    )
    .unwrap();
    writeln!(x, "  <ModelVariables>").unwrap();
    for v in &d.scalars {
        let mut attributes = String::new();
        if !v.unit.is_empty() {
            write!(attributes, r#" unit="{}""#, escape(&v.unit)).unwrap();
        }
        if v.kind != Kind::Boolean {
            if v.min.is_finite() {
                write!(attributes, r#" min="{}""#, value(v.kind, v.min)).unwrap();
            }
            if v.max.is_finite() {
                write!(attributes, r#" max="{}""#, value(v.kind, v.max)).unwrap();
            }
        }
        // Outputs and calculated parameters are computed: FMI 2.0 allows them no start.
        let computed = v.causality.computed();
        if !computed {
            write!(attributes, r#" start="{}""#, value(v.kind, v.start)).unwrap();
        }
        let element = match v.kind {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
        };
        let initial = if computed { r#" initial="calculated""# } else { "" };
        writeln!(
            x,
            r#"    <ScalarVariable name="{}" valueReference="{}" causality="{}" variability="{}"{initial} description="{}"><{element}{attributes}/></ScalarVariable>"#,
            escape(&v.name),
            v.value_reference,
            causality_name(v.causality),
            variability_name(v.variability),
            escape(&v.description)
        )
        .unwrap();
    }
    writeln!(x, "  </ModelVariables>").unwrap();
    writeln!(x, "  <ModelStructure>").unwrap();
    writeln!(x, "    <Outputs>").unwrap();
    for v in d.scalars.iter().filter(|v| v.causality == Causality::Output) {
        let deps = dependency_attributes(d, &v.dependencies, |c| c == Causality::Input);
        writeln!(x, r#"      <Unknown index="{}"{deps}/>"#, v.value_reference).unwrap();
    }
    writeln!(x, "    </Outputs>").unwrap();
    writeln!(x, "    <InitialUnknowns>").unwrap();
    for v in d.initial_unknowns() {
        let deps = dependency_attributes(d, &v.initial_dependencies, Causality::known);
        writeln!(x, r#"      <Unknown index="{}"{deps}/>"#, v.value_reference).unwrap();
    }
    writeln!(x, "    </InitialUnknowns>").unwrap();
    writeln!(x, "  </ModelStructure>").unwrap();
    writeln!(x, "</fmiModelDescription>").unwrap();
    x
}
