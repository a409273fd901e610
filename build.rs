//! Reads the hand-written `modelDescription/*.xml`, checks that each file is a consistent FMI 2.0
//! co-simulation description, and generates the Rust variable tables of each model into OUT_DIR.
//! The XML is the single source of truth: the code cannot name a variable the XML does not declare,
//! and any change to the XML changes the GUID (a hash of the file's content).

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;
use sha2::{Digest, Sha256};
use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::fmt::Write as _;
use std::path::Path;

const MODELS: &[&str] = &["ArmController", "ArmPlant", "PassThrough"];
const GUID_PLACEHOLDER: &str = "@GUID@";
/// Categories every description must declare: the FMI layer logs through them.
const REQUIRED_LOG_CATEGORIES: &[&str] =
    &["logStatusWarning", "logStatusDiscard", "logStatusError", "logStatusFatal", "logCalls", "logAll"];

#[derive(Debug, Clone)]
struct Variable {
    name: String,
    value_reference: u32,
    description: Option<String>,
    causality: String,
    variability: String,
    initial: Option<String>,
    kind: String,
    declared_type: Option<String>,
    unit: Option<String>,
    start: Option<String>,
    min: Option<String>,
    max: Option<String>,
}

#[derive(Default)]
struct Description {
    attributes: HashMap<String, String>,
    co_simulation: HashMap<String, String>,
    units: BTreeSet<String>,
    /// Enumeration type name -> item values.
    enumerations: BTreeMap<String, Vec<i32>>,
    log_categories: Vec<String>,
    default_experiment: HashMap<String, String>,
    variables: Vec<Variable>,
    /// (index, dependencies) of ModelStructure/Outputs and InitialUnknowns.
    outputs: Vec<(usize, Option<Vec<usize>>)>,
    initial_unknowns: Vec<(usize, Option<Vec<usize>>)>,
}

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=modelDescription");
    let out_dir = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    // The FMU binary exports the FMI functions and nothing else: fmi-sys carries a #[no_mangle]
    // helper of its own (callback_log) that would otherwise leak into the dynamic symbol table.
    let exports = Path::new(&out_dir).join("exports.map");
    std::fs::write(&exports, "{\n  global: fmi2*;\n  local: callback_log; *;\n};\n").expect("OUT_DIR is writable");
    println!("cargo:rustc-cdylib-link-arg=-Wl,--version-script={}", exports.display());
    for model in MODELS {
        let path = format!("modelDescription/{model}.xml");
        println!("cargo:rerun-if-changed={path}");
        let text = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| fail(&path, &format!("cannot read the file: {e}")));
        let description = parse(&path, &text);
        check(&path, model, &description);
        let guid = guid_of(&text);
        let code = generate(model, &description, &text.replace(GUID_PLACEHOLDER, &guid), &guid);
        let out = Path::new(&out_dir).join(format!("{model}_variables.rs"));
        std::fs::write(&out, code).unwrap_or_else(|e| fail(&path, &format!("cannot write {out:?}: {e}")));
    }
}

fn fail(path: &str, message: &str) -> ! {
    eprintln!("error: {path}: {message}");
    std::process::exit(1);
}

fn guid_of(text: &str) -> String {
    let h = Sha256::digest(text.as_bytes());
    let x: String = h.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!("{{{}-{}-{}-{}-{}}}", &x[0..8], &x[8..12], &x[12..16], &x[16..20], &x[20..32])
}

fn attributes(path: &str, e: &BytesStart) -> HashMap<String, String> {
    e.attributes()
        .map(|a| {
            let a = a.unwrap_or_else(|err| fail(path, &format!("malformed attribute: {err}")));
            let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
            let value = a
                .unescape_value()
                .unwrap_or_else(|err| fail(path, &format!("malformed value of {key}: {err}")))
                .into_owned();
            (key, value)
        })
        .collect()
}

fn indices(path: &str, list: &str) -> Vec<usize> {
    list.split_whitespace()
        .map(|s| s.parse().unwrap_or_else(|_| fail(path, &format!("dependency index '{s}' is not an integer"))))
        .collect()
}

fn parse(path: &str, text: &str) -> Description {
    let mut reader = Reader::from_str(text);
    let mut d = Description::default();
    let mut stack: Vec<String> = Vec::new();
    let mut current_enumeration: Option<String> = None;
    loop {
        let event = reader
            .read_event()
            .unwrap_or_else(|e| fail(path, &format!("XML error at byte {}: {e}", reader.buffer_position())));
        let (e, empty) = match &event {
            Event::Start(e) => (e.clone(), false),
            Event::Empty(e) => (e.clone(), true),
            Event::End(_) => {
                if stack.pop().as_deref() == Some("SimpleType") {
                    current_enumeration = None;
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let tag = String::from_utf8_lossy(e.name().as_ref()).into_owned();
        let a = attributes(path, &e);
        let parent = stack.last().map(String::as_str).unwrap_or("");
        match (parent, tag.as_str()) {
            ("", "fmiModelDescription") => d.attributes = a,
            ("fmiModelDescription", "CoSimulation") => d.co_simulation = a,
            ("fmiModelDescription", "ModelExchange") => fail(path, "only co-simulation is provided"),
            ("UnitDefinitions", "Unit") => {
                d.units.insert(a.get("name").cloned().unwrap_or_else(|| fail(path, "a Unit has no name")));
            }
            ("TypeDefinitions", "SimpleType") => {
                current_enumeration = a.get("name").cloned();
            }
            ("SimpleType", "Enumeration") => {
                let name = current_enumeration.clone().unwrap_or_else(|| fail(path, "a SimpleType has no name"));
                d.enumerations.insert(name, Vec::new());
            }
            ("Enumeration", "Item") => {
                let name = current_enumeration.clone().unwrap_or_default();
                let value: i32 = a
                    .get("value")
                    .and_then(|v| v.parse().ok())
                    .unwrap_or_else(|| fail(path, &format!("an Item of {name} has no integer value")));
                d.enumerations.entry(name).or_default().push(value);
            }
            ("LogCategories", "Category") => {
                d.log_categories.push(a.get("name").cloned().unwrap_or_else(|| fail(path, "a Category has no name")));
            }
            ("fmiModelDescription", "DefaultExperiment") => d.default_experiment = a,
            ("ModelVariables", "ScalarVariable") => {
                let name = a.get("name").cloned().unwrap_or_else(|| fail(path, "a ScalarVariable has no name"));
                let value_reference = a
                    .get("valueReference")
                    .and_then(|v| v.parse().ok())
                    .unwrap_or_else(|| fail(path, &format!("{name}: valueReference missing or not an integer")));
                d.variables.push(Variable {
                    name,
                    value_reference,
                    description: a.get("description").cloned(),
                    causality: a.get("causality").cloned().unwrap_or_else(|| "local".into()),
                    variability: a.get("variability").cloned().unwrap_or_else(|| "continuous".into()),
                    initial: a.get("initial").cloned(),
                    kind: String::new(),
                    declared_type: None,
                    unit: None,
                    start: None,
                    min: None,
                    max: None,
                });
            }
            ("ScalarVariable", kind @ ("Real" | "Integer" | "Boolean" | "Enumeration" | "String")) => {
                let v = d.variables.last_mut().expect("inside a ScalarVariable");
                v.kind = kind.to_string();
                v.declared_type = a.get("declaredType").cloned();
                v.unit = a.get("unit").cloned();
                v.start = a.get("start").cloned();
                v.min = a.get("min").cloned();
                v.max = a.get("max").cloned();
            }
            ("Outputs" | "InitialUnknowns", "Unknown") => {
                let index = a
                    .get("index")
                    .and_then(|v| v.parse().ok())
                    .unwrap_or_else(|| fail(path, &format!("an Unknown in {parent} has no integer index")));
                let deps = a.get("dependencies").map(|s| indices(path, s));
                if parent == "Outputs" {
                    d.outputs.push((index, deps));
                } else {
                    d.initial_unknowns.push((index, deps));
                }
            }
            _ => {}
        }
        if !empty {
            stack.push(tag);
        }
    }
    d
}

fn check(path: &str, model: &str, d: &Description) {
    let attr = |k: &str| d.attributes.get(k).map(String::as_str);
    if attr("fmiVersion") != Some("2.0") {
        fail(path, "fmiVersion must be \"2.0\"");
    }
    if attr("guid") != Some(GUID_PLACEHOLDER) {
        fail(path, &format!("guid must be the placeholder \"{GUID_PLACEHOLDER}\": the build derives it from the content"));
    }
    if attr("variableNamingConvention") != Some("structured") {
        fail(path, "variableNamingConvention must be \"structured\"");
    }
    if d.co_simulation.get("modelIdentifier").map(String::as_str) != Some(model) {
        fail(path, &format!("CoSimulation modelIdentifier must be \"{model}\" (the file's name)"));
    }
    for key in ["startTime", "stopTime", "stepSize"] {
        if d.default_experiment.get(key).and_then(|v| v.parse::<f64>().ok()).is_none() {
            fail(path, &format!("DefaultExperiment needs a numeric {key}"));
        }
    }
    for category in REQUIRED_LOG_CATEGORIES {
        if !d.log_categories.iter().any(|c| c == category) {
            fail(path, &format!("LogCategories must declare {category}"));
        }
    }
    let mut references: HashMap<u32, &str> = HashMap::new();
    let mut names = BTreeSet::new();
    let mut identifiers = HashMap::new();
    for v in &d.variables {
        let n = &v.name;
        if !names.insert(n.clone()) {
            fail(path, &format!("duplicate variable name {n}"));
        }
        if let Some(other) = references.insert(v.value_reference, n) {
            fail(path, &format!("duplicate valueReference {} ({other} and {n})", v.value_reference));
        }
        if let Some(other) = identifiers.insert(identifier(n), n) {
            fail(path, &format!("{other} and {n} map to the same Rust name {}", identifier(n)));
        }
        if v.description.as_deref().map_or(true, |s| s.trim().is_empty()) {
            fail(path, &format!("{n} has no description"));
        }
        match v.kind.as_str() {
            "Real" | "Integer" | "Boolean" | "Enumeration" => {}
            "" => fail(path, &format!("{n} has no type element")),
            k => fail(path, &format!("{n}: type {k} is not supported by the FMI layer")),
        }
        if let Some(unit) = &v.unit {
            if !d.units.contains(unit) {
                fail(path, &format!("{n} uses unit \"{unit}\", which UnitDefinitions does not declare"));
            }
        }
        if v.kind == "Enumeration" {
            let t = v.declared_type.as_deref().unwrap_or_else(|| fail(path, &format!("{n}: an Enumeration needs a declaredType")));
            let items = d.enumerations.get(t).unwrap_or_else(|| fail(path, &format!("{n}: declaredType {t} is not declared")));
            let start: i32 = v.start.as_deref().and_then(|s| s.parse().ok()).unwrap_or_else(|| fail(path, &format!("{n} needs an integer start")));
            if !items.contains(&start) {
                fail(path, &format!("{n}: start {start} is not an item of {t}"));
            }
        }
        match (v.causality.as_str(), v.variability.as_str()) {
            ("input", "continuous" | "discrete") | ("parameter", "fixed" | "tunable") => {
                if v.start.is_none() {
                    fail(path, &format!("{n}: an {} needs a start value", v.causality));
                }
            }
            ("output", "continuous" | "discrete") => {
                if v.initial.as_deref() == Some("calculated") && v.start.is_some() {
                    fail(path, &format!("{n}: a calculated output must not have a start value"));
                }
            }
            ("calculatedParameter", "fixed" | "tunable") => {}
            (c, var) => fail(path, &format!("{n}: causality {c} with variability {var} is not supported")),
        }
        if v.kind == "Real" {
            let num = |s: &Option<String>, what: &str| {
                s.as_deref().map(|s| s.parse::<f64>().unwrap_or_else(|_| fail(path, &format!("{n}: {what} \"{s}\" is not a number"))))
            };
            let (start, min, max) = (num(&v.start, "start"), num(&v.min, "min"), num(&v.max, "max"));
            if let Some(s) = start {
                if min.is_some_and(|m| s < m) || max.is_some_and(|m| s > m) {
                    fail(path, &format!("{n}: start {s} lies outside [min, max]"));
                }
            }
        }
        if v.kind == "Boolean" && v.start.is_some() && !matches!(v.start.as_deref(), Some("true" | "false")) {
            fail(path, &format!("{n}: a Boolean start must be true or false"));
        }
    }
    let var_at = |index: usize, list: &str| -> &Variable {
        d.variables
            .get(index.wrapping_sub(1))
            .unwrap_or_else(|| fail(path, &format!("ModelStructure/{list}: index {index} refers to no variable")))
    };
    let listed: BTreeSet<usize> = d.outputs.iter().map(|(i, _)| *i).collect();
    for (index, deps) in &d.outputs {
        let v = var_at(*index, "Outputs");
        if v.causality != "output" {
            fail(path, &format!("ModelStructure/Outputs lists {} (index {index}), which is not an output", v.name));
        }
        for dep in deps.iter().flatten() {
            let dv = var_at(*dep, "Outputs dependencies");
            if dv.causality != "input" {
                fail(path, &format!("output {} depends on {}, which is not an input", v.name, dv.name));
            }
        }
    }
    let initial: BTreeSet<usize> = d.initial_unknowns.iter().map(|(i, _)| *i).collect();
    for (k, v) in d.variables.iter().enumerate() {
        let index = k + 1;
        if v.causality == "output" && !listed.contains(&index) {
            fail(path, &format!("output {} (index {index}) is missing from ModelStructure/Outputs", v.name));
        }
        let needs_initial = (v.causality == "output" && v.initial.as_deref() != Some("exact"))
            || v.causality == "calculatedParameter";
        if needs_initial != initial.contains(&index) {
            fail(path, &format!("{} (index {index}) must {}be listed in ModelStructure/InitialUnknowns", v.name, if needs_initial { "" } else { "not " }));
        }
    }
}

/// `incipient.Tf[1]` -> `INCIPIENT_TF_1`.
fn identifier(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c.to_ascii_uppercase() } else { '_' })
        .collect();
    while s.ends_with('_') {
        s.pop();
    }
    s
}

/// `q[2]` -> Some(("Q", 2)).
fn array_element(name: &str) -> Option<(String, usize)> {
    let open = name.rfind('[')?;
    let index = name[open + 1..].strip_suffix(']')?.parse().ok()?;
    Some((identifier(&name[..open]), index))
}

fn rust_str(s: &str) -> String {
    format!("{s:?}")
}

fn f64_literal(s: &str) -> String {
    let v: f64 = s.parse().expect("checked");
    format!("{v:?}_f64")
}

fn generate(model: &str, d: &Description, xml: &str, guid: &str) -> String {
    let mut code = String::new();
    let w = &mut code;
    writeln!(w, "// Generated by build.rs from modelDescription/{model}.xml. Do not edit.").unwrap();
    writeln!(w, "pub const MODEL_IDENTIFIER: &str = {};", rust_str(model)).unwrap();
    writeln!(w, "pub const GUID: &str = {};", rust_str(guid)).unwrap();
    writeln!(w, "pub const MODEL_DESCRIPTION_XML: &str = {};", rust_str(xml)).unwrap();
    writeln!(w, "pub const LOG_CATEGORIES: &[&str] = &{:?};", d.log_categories).unwrap();
    let stop: f64 = d.default_experiment["stopTime"].parse().unwrap();
    let step: f64 = d.default_experiment["stepSize"].parse().unwrap();
    writeln!(w, "pub const DEFAULT_STOP_TIME: f64 = {stop:?};").unwrap();
    writeln!(w, "pub const DEFAULT_STEP_SIZE: f64 = {step:?};").unwrap();

    let mut slots: HashMap<&str, usize> = HashMap::new();
    let mut modules: BTreeMap<&str, String> = BTreeMap::new();
    let mut arrays: BTreeMap<(&str, String), BTreeMap<usize, usize>> = BTreeMap::new();
    let mut starts: BTreeMap<&str, Vec<String>> = BTreeMap::new();
    // Inputs some output depends on directly (ModelStructure/Outputs dependencies; an output
    // without the attribute depends on everything).
    let mut feeds_through = BTreeSet::new();
    for (_, deps) in &d.outputs {
        match deps {
            Some(deps) => feeds_through.extend(deps.iter().copied()),
            None => feeds_through.extend(1..=d.variables.len()),
        }
    }
    let mut table = String::new();
    for (k, v) in d.variables.iter().enumerate() {
        let direct = v.causality == "input" && feeds_through.contains(&(k + 1));
        let store = match v.kind.as_str() {
            "Real" => "real",
            "Boolean" => "boolean",
            _ => "integer",
        };
        let slot = *slots.entry(store).and_modify(|s| *s += 1).or_insert(0);
        writeln!(modules.entry(store).or_default(), "    pub const {}: usize = {slot};", identifier(&v.name)).unwrap();
        if let Some((base, i)) = array_element(&v.name) {
            arrays.entry((store, base)).or_default().insert(i, slot);
        }
        let start = match (store, &v.start) {
            ("real", Some(s)) => f64_literal(s),
            ("real", None) => "0.0_f64".into(),
            ("boolean", Some(s)) => (s == "true").to_string(),
            ("boolean", None) => "false".into(),
            (_, Some(s)) => s.clone(),
            (_, None) => "0".into(),
        };
        starts.entry(store).or_default().push(start);
        let bound = |s: &Option<String>, default: &str| s.as_deref().map(f64_literal).unwrap_or_else(|| default.into());
        let (min, max, items) = if v.kind == "Enumeration" {
            let items = &d.enumerations[v.declared_type.as_deref().unwrap()];
            let lo = *items.iter().min().unwrap() as f64;
            let hi = *items.iter().max().unwrap() as f64;
            (format!("{lo:?}_f64"), format!("{hi:?}_f64"), format!("&{items:?}"))
        } else {
            (bound(&v.min, "f64::NEG_INFINITY"), bound(&v.max, "f64::INFINITY"), "&[]".into())
        };
        let causality = match v.causality.as_str() {
            "input" => "Input",
            "output" => "Output",
            "parameter" => "Parameter",
            _ => "CalculatedParameter",
        };
        let variability = match v.variability.as_str() {
            "fixed" => "Fixed",
            "tunable" => "Tunable",
            "discrete" => "Discrete",
            _ => "Continuous",
        };
        let kind = match v.kind.as_str() {
            "Real" => "Real",
            "Boolean" => "Boolean",
            "Integer" => "Integer",
            _ => "Enumeration",
        };
        writeln!(
            table,
            "    Variable {{ name: {}, value_reference: {}, kind: Kind::{kind}, slot: {slot}, causality: Causality::{causality}, variability: Variability::{variability}, min: {min}, max: {max}, items: {items}, feeds_through: {direct}, unit: {}, description: {} }},",
            rust_str(&v.name),
            v.value_reference,
            rust_str(v.unit.as_deref().unwrap_or("")),
            rust_str(v.description.as_deref().unwrap_or("")),
        )
        .unwrap();
    }
    for ((store, base), elements) in &arrays {
        let n = elements.len();
        let contiguous = elements.keys().copied().eq(1..=n);
        if contiguous {
            let list: Vec<String> = elements.values().map(|s| s.to_string()).collect();
            writeln!(modules.entry(store).or_default(), "    pub const {base}: [usize; {n}] = [{}];", list.join(", ")).unwrap();
        }
    }
    for store in ["real", "integer", "boolean"] {
        let n = slots.get(store).map_or(0, |s| s + 1);
        let upper = store.to_uppercase();
        let ty = match store {
            "real" => "f64",
            "integer" => "i32",
            _ => "bool",
        };
        writeln!(w, "pub const N_{upper}: usize = {n};").unwrap();
        let values = starts.get(store).map(|v| v.join(", ")).unwrap_or_default();
        writeln!(w, "pub const START_{upper}: [{ty}; {n}] = [{values}];").unwrap();
        writeln!(w, "/// Slots of the {store} variables in the value store, by name.").unwrap();
        writeln!(w, "#[allow(dead_code)]\npub mod {store} {{\n{}}}", modules.get(store).map(String::as_str).unwrap_or("")).unwrap();
    }
    writeln!(w, "pub const VARIABLES: &[Variable] = &[\n{table}];").unwrap();
    writeln!(w, "/// Every variable's current value, by type; starts at the XML's start values.").unwrap();
    writeln!(w, "#[derive(Debug, Clone, PartialEq)]\npub struct Store {{ pub real: [f64; N_REAL], pub integer: [i32; N_INTEGER], pub boolean: [bool; N_BOOLEAN] }}").unwrap();
    writeln!(w, "impl Default for Store {{ fn default() -> Self {{ Store {{ real: START_REAL, integer: START_INTEGER, boolean: START_BOOLEAN }} }} }}").unwrap();
    writeln!(w, "impl ValueStore for Store {{").unwrap();
    writeln!(w, "    fn real(&self) -> &[f64] {{ &self.real }}\n    fn real_mut(&mut self) -> &mut [f64] {{ &mut self.real }}").unwrap();
    writeln!(w, "    fn integer(&self) -> &[i32] {{ &self.integer }}\n    fn integer_mut(&mut self) -> &mut [i32] {{ &mut self.integer }}").unwrap();
    writeln!(w, "    fn boolean(&self) -> &[bool] {{ &self.boolean }}\n    fn boolean_mut(&mut self) -> &mut [bool] {{ &mut self.boolean }}\n}}").unwrap();
    writeln!(w, "pub const DESCRIPTION: ModelDescription = ModelDescription {{ model_identifier: MODEL_IDENTIFIER, guid: GUID, xml: MODEL_DESCRIPTION_XML, variables: VARIABLES, variable, log_categories: LOG_CATEGORIES, default_stop_time: DEFAULT_STOP_TIME, default_step_size: DEFAULT_STEP_SIZE }};").unwrap();
    writeln!(w, "/// The variable with this value reference, if any.").unwrap();
    writeln!(w, "pub fn variable(value_reference: u32) -> Option<&'static Variable> {{\n    match value_reference {{").unwrap();
    for (k, v) in d.variables.iter().enumerate() {
        writeln!(w, "        {} => Some(&VARIABLES[{k}]),", v.value_reference).unwrap();
    }
    writeln!(w, "        _ => None,\n    }}\n}}").unwrap();
    code
}
