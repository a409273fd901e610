//! SSP 1.0 files from model descriptions: a system's SystemStructure.ssd (its components, their
//! connectors, parameter bindings and connections, units, the default experiment, the masters'
//! annotations) and parameter sets (.ssv). Every connector, connection and bound parameter is
//! checked against the components' descriptions, so that a file names nothing its FMUs do not
//! have.

use super::{base_unit_attributes, escape, number};
use crate::fmu::description::{Causality, Kind, ModelDescription, Scalar};
use crate::fmu::units::distinct;
use std::fmt::Write as _;

pub const SSD_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
pub const SSC_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
pub const SSV_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
/// libcosim matches the prefixed tag names literally (`osp:Algorithm`), so the prefix is fixed too.
pub const OSP_NS: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";
/// OMSimulator's vendor annotations, matched literally too (`oms:Annotations`).
pub const OMS_NS: &str = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd";

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl Value {
    pub fn kind(&self) -> Kind {
        match self {
            Value::Real(_) => Kind::Real,
            Value::Integer(_) => Kind::Integer,
            Value::Boolean(_) => Kind::Boolean,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// As the set's user names it: a variable, or `component.variable` in a system's set.
    pub name: String,
    pub value: Value,
    /// The variable's unit, for Reals that have one.
    pub unit: Option<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ParameterSet {
    pub name: String,
    pub description: String,
    pub parameters: Vec<Parameter>,
}

/// One FMU of a system: its name there, its description, where the SSP holds it, the variables
/// that get a connector, and the parameter sets bound to it.
pub struct Component<'d> {
    pub name: &'static str,
    pub model: &'d ModelDescription,
    pub source: String,
    pub connectors: Vec<String>,
    /// Applied in this order (SSP 1.0 applies every binding of an element); names relative to
    /// the component, as every master that reads component-level bindings expects.
    pub bindings: Vec<Binding>,
}

/// A parameter set bound to a component: the .ssv file at `source` in the archive holds `set`.
pub struct Binding {
    pub source: String,
    pub set: ParameterSet,
}

/// An output feeding an input: (element, connector) → (element, connector).
pub struct Connection {
    pub from: (&'static str, String),
    pub to: (&'static str, String),
}

pub struct System<'d> {
    pub name: String,
    pub description: String,
    pub components: Vec<Component<'d>>,
    pub connections: Vec<Connection>,
    /// The fixed step of masters that need one (libcosim's OSP annotation, OMSimulator's).
    pub step: f64,
    pub stop: f64,
}

fn kind_name(kind: Kind) -> &'static str {
    match kind {
        Kind::Real => "Real",
        Kind::Integer => "Integer",
        Kind::Boolean => "Boolean",
    }
}

/// The variable of `models` a parameter names, checked: a parameter of that type, its value
/// inside the declared range. With one model the name is the variable's; with several it is
/// `component.variable`.
pub fn check_parameter<'d>(models: &[(&str, &'d ModelDescription)], p: &Parameter) -> Result<&'d Scalar, String> {
    let (model, name) = match models {
        [(_, only)] => (*only, p.name.as_str()),
        _ => {
            let names = models.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ");
            let (element, name) = p
                .name
                .split_once('.')
                .ok_or_else(|| format!("{:?} is not component-qualified (the components are {names})", p.name))?;
            let model = models
                .iter()
                .find(|(n, _)| *n == element)
                .map(|(_, m)| *m)
                .ok_or_else(|| format!("{:?}: no component {element:?} (the components are {names})", p.name))?;
            (model, name)
        }
    };
    let v = model
        .scalar_named(name)
        .ok_or_else(|| format!("{:?}: {} has no variable {name:?}", p.name, model.model_identifier))?;
    if v.causality != Causality::Parameter {
        return Err(format!("{:?} is not a parameter of {}", p.name, model.model_identifier));
    }
    if v.kind != p.value.kind() {
        return Err(format!("{:?} is {}, the set gives ssv:{}", p.name, kind_name(v.kind), kind_name(p.value.kind())));
    }
    let x = match p.value {
        Value::Real(x) => x,
        Value::Integer(i) => f64::from(i),
        Value::Boolean(_) => return Ok(v),
    };
    if !(x.is_finite() && x >= v.min && x <= v.max) {
        return Err(format!("{:?} = {} lies outside [{}, {}]", p.name, number(x), number(v.min), number(v.max)));
    }
    Ok(v)
}

/// The SSV file of a parameter set, its units defined in the set itself.
pub fn parameter_set(set: &ParameterSet) -> String {
    let mut xml = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssv:ParameterSet xmlns:ssv=\"{SSV_NS}\" xmlns:ssc=\"{SSC_NS}\" version=\"1.0\" \
         name=\"{}\" description=\"{}\" generationTool=\"{}\">\n  <ssv:Parameters>\n",
        escape(&set.name),
        escape(&set.description),
        super::GENERATION_TOOL
    );
    for p in &set.parameters {
        let typed = match p.value {
            Value::Real(x) => match &p.unit {
                Some(u) => format!("<ssv:Real value=\"{}\" unit=\"{}\"/>", number(x), escape(u)),
                None => format!("<ssv:Real value=\"{}\"/>", number(x)),
            },
            Value::Integer(i) => format!("<ssv:Integer value=\"{i}\"/>"),
            Value::Boolean(b) => format!("<ssv:Boolean value=\"{b}\"/>"),
        };
        writeln!(xml, "    <ssv:Parameter name=\"{}\">{typed}</ssv:Parameter>", escape(&p.name)).unwrap();
    }
    xml.push_str("  </ssv:Parameters>\n");
    let units = distinct(set.parameters.iter().filter_map(|p| p.unit.as_deref()));
    if !units.is_empty() {
        xml.push_str("  <ssv:Units>\n");
        for unit in units {
            writeln!(
                xml,
                "    <ssc:Unit name=\"{}\"><ssc:BaseUnit {}/></ssc:Unit>",
                escape(unit),
                base_unit_attributes(unit)
            )
            .unwrap();
        }
        xml.push_str("  </ssv:Units>\n");
    }
    xml.push_str("</ssv:ParameterSet>\n");
    xml
}

/// The SystemStructure.ssd of a system; refuses connectors and connections its components'
/// descriptions do not support.
pub fn system_structure(system: &System) -> Result<String, String> {
    let connector = |element: &str, name: &str| -> Result<&Scalar, String> {
        let c =
            system.components.iter().find(|c| c.name == element).ok_or_else(|| format!("no component {element:?}"))?;
        if !c.connectors.iter().any(|n| n == name) {
            return Err(format!("{element}.{name} has no connector"));
        }
        c.model
            .scalar_named(name)
            .ok_or_else(|| format!("component {element:?} ({}) has no variable {name:?}", c.model.model_identifier))
    };
    let mut xml = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
         <ssd:SystemStructureDescription xmlns:ssd=\"{SSD_NS}\" xmlns:ssc=\"{SSC_NS}\" xmlns:osp=\"{OSP_NS}\" \
         xmlns:oms=\"{OMS_NS}\" version=\"1.0\" name=\"{name}\" generationTool=\"{tool}\" description=\"{}\">\n",
        escape(&system.description),
        name = escape(&system.name),
        tool = super::GENERATION_TOOL,
    );
    writeln!(xml, "  <ssd:System name=\"{}\">\n    <ssd:Elements>", escape(&system.name)).unwrap();
    let mut units = Vec::new();
    for c in &system.components {
        writeln!(
            xml,
            "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"{}\" \
             implementation=\"CoSimulation\">\n        <ssd:Connectors>",
            escape(c.name),
            escape(&c.source)
        )
        .unwrap();
        for name in &c.connectors {
            let v = connector(c.name, name)?;
            let kind = match v.causality {
                Causality::Input => "input",
                Causality::Output => "output",
                _ => return Err(format!("connector {}.{name} is neither an input nor an output", c.name)),
            };
            let typed = match v.kind {
                Kind::Real if v.unit.is_empty() => "<ssc:Real/>".to_string(),
                Kind::Real => {
                    units.push(v.unit.as_str());
                    format!("<ssc:Real unit=\"{}\"/>", escape(&v.unit))
                }
                Kind::Integer => "<ssc:Integer/>".into(),
                Kind::Boolean => "<ssc:Boolean/>".into(),
            };
            writeln!(
                xml,
                "          <ssd:Connector name=\"{}\" kind=\"{kind}\" description=\"{}\">{typed}</ssd:Connector>",
                escape(name),
                escape(&v.description)
            )
            .unwrap();
        }
        xml.push_str("        </ssd:Connectors>\n");
        if !c.bindings.is_empty() {
            xml.push_str("        <ssd:ParameterBindings>\n");
            for b in &c.bindings {
                for p in &b.set.parameters {
                    check_parameter(&[(c.name, c.model)], p)
                        .map_err(|why| format!("component {:?}, parameter set {:?}: {why}", c.name, b.set.name))?;
                }
                writeln!(xml, "          <ssd:ParameterBinding source=\"{}\"/>", escape(&b.source)).unwrap();
            }
            xml.push_str("        </ssd:ParameterBindings>\n");
        }
        xml.push_str("      </ssd:Component>\n");
    }
    xml.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for Connection { from: (a, out), to: (b, input) } in &system.connections {
        let (o, i) = (connector(a, out)?, connector(b, input)?);
        if o.causality != Causality::Output || i.causality != Causality::Input {
            return Err(format!("connection {a}.{out} -> {b}.{input}: not from an output to an input"));
        }
        if o.kind != i.kind || o.unit != i.unit {
            return Err(format!("connection {a}.{out} -> {b}.{input}: types or units differ"));
        }
        writeln!(
            xml,
            "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"/>",
            escape(a),
            escape(out),
            escape(b),
            escape(input)
        )
        .unwrap();
    }
    // OMSimulator imports a system only if this annotation names its master (without it the system
    // has no type and the import aborts); oms-ma is its fixed-step master. The tolerances are
    // OMSimulator's defaults; a fixed-step master does not use them.
    write!(
        xml,
        "    </ssd:Connections>\n    <ssd:Annotations>\n      <ssc:Annotation type=\"org.openmodelica\">\
         <oms:Annotations><oms:SimulationInformation><oms:FixedStepMaster description=\"oms-ma\" stepSize=\"{}\" \
         absoluteTolerance=\"0.0001\" relativeTolerance=\"0.0001\"/></oms:SimulationInformation></oms:Annotations>\
         </ssc:Annotation>\n    </ssd:Annotations>\n  </ssd:System>\n  <ssd:Units>\n",
        number(system.step)
    )
    .unwrap();
    for unit in distinct(units) {
        writeln!(
            xml,
            "    <ssc:Unit name=\"{}\"><ssc:BaseUnit {}/></ssc:Unit>",
            escape(unit),
            base_unit_attributes(unit)
        )
        .unwrap();
    }
    // SSP 1.0 has no step size of its own: libcosim reads OSP's fixed-step annotation (and has no
    // master algorithm without it).
    write!(
        xml,
        "  </ssd:Units>\n  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"{}\">\n    <ssd:Annotations>\n      \
         <ssc:Annotation type=\"com.opensimulationplatform\"><osp:Algorithm><osp:FixedStepAlgorithm baseStepSize=\"{}\"/>\
         </osp:Algorithm></ssc:Annotation>\n    </ssd:Annotations>\n  </ssd:DefaultExperiment>\n\
         </ssd:SystemStructureDescription>\n",
        number(system.stop),
        number(system.step)
    )
    .unwrap();
    Ok(xml)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::{controller, plant};

    fn loop_with(bindings: Vec<Binding>) -> System<'static> {
        System {
            name: "Loop".into(),
            description: "test".into(),
            components: vec![
                Component {
                    name: "controller",
                    model: &controller::DESCRIPTION,
                    source: "resources/ArmController.fmu".into(),
                    connectors: vec!["q[1]".into()],
                    bindings,
                },
                Component {
                    name: "plant",
                    model: &plant::DESCRIPTION,
                    source: "resources/ArmPlant.fmu".into(),
                    connectors: vec!["q[1]".into()],
                    bindings: Vec::new(),
                },
            ],
            connections: vec![Connection { from: ("plant", "q[1]".into()), to: ("controller", "q[1]".into()) }],
            step: 0.001,
            stop: 30.0,
        }
    }

    fn binding(parameter: &str, value: Value) -> Binding {
        Binding {
            source: "resources/set/controller.ssv".into(),
            set: ParameterSet {
                name: "set".into(),
                description: String::new(),
                parameters: vec![Parameter { name: parameter.into(), value, unit: None }],
            },
        }
    }

    #[test]
    fn a_bound_set_names_the_component_variables_plainly_after_its_connectors() {
        let ssd = system_structure(&loop_with(vec![binding("input_delay", Value::Integer(1))])).unwrap();
        let connectors = ssd.find("</ssd:Connectors>").unwrap();
        let bindings = ssd.find("<ssd:ParameterBindings>").unwrap();
        assert!(connectors < bindings && bindings < ssd.find("</ssd:Component>").unwrap(), "{ssd}");
        assert!(ssd.contains("<ssd:ParameterBinding source=\"resources/set/controller.ssv\"/>"));
        assert_eq!(ssd.matches("<ssd:ParameterBindings>").count(), 1, "the plant binds nothing");
    }

    #[test]
    fn a_bound_parameter_the_component_lacks_or_refuses_is_an_error_naming_it() {
        let unknown = system_structure(&loop_with(vec![binding("controller.input_delay", Value::Integer(1))]));
        let err = unknown.unwrap_err();
        assert!(
            err.contains("\"controller\"") && err.contains("\"set\"") && err.contains("controller.input_delay"),
            "{err}"
        );
        let out_of_range = system_structure(&loop_with(vec![binding("input_delay", Value::Integer(2))])).unwrap_err();
        assert!(out_of_range.contains("lies outside [0, 1]"), "{out_of_range}");
        let wrong_type = system_structure(&loop_with(vec![binding("input_delay", Value::Real(1.0))])).unwrap_err();
        assert!(wrong_type.contains("is Integer"), "{wrong_type}");
    }

    #[test]
    fn omsimulator_finds_its_fixed_step_master_as_the_last_child_of_the_system() {
        let ssd = system_structure(&loop_with(Vec::new())).unwrap();
        let annotation = ssd.find("<ssc:Annotation type=\"org.openmodelica\">").unwrap();
        assert!(ssd.find("</ssd:Connections>").unwrap() < annotation);
        assert!(annotation < ssd.find("</ssd:System>").unwrap());
        assert!(ssd.contains("<oms:FixedStepMaster description=\"oms-ma\" stepSize=\"0.001\""), "{ssd}");
        assert!(ssd.contains(&format!("xmlns:oms=\"{OMS_NS}\"")));
    }
}
