//! documentation/index.html of an FMU, for any edition, written from the model's description:
//! what the model is, the paper, the platforms, every variable as the edition numbers it, the
//! FMI 3.0 arrays, and how the FMU is wired with the others of its loop (for the joints it has).

use super::{causality_name, escape, number, value, variability_name};
use crate::fmu::compose::Wire;
use crate::fmu::description::{Causality, Kind, ModelDescription, TIME, TIME_NAME};
use crate::fmu::edition::{Edition, Flavour};
use std::fmt::Write;

pub const PAPER: &str = "D. T. Tran, T. V. Nguyen, Q. D. Le, H.-J. Kang, \
    <em>Observer-Based Fault-Tolerant Control for Uncertain Robot Manipulators without Velocity Measurements</em>, \
    Actuators 2024, 13, 207";

/// What an FMU's documentation says beyond its description.
pub struct Page<'a> {
    /// What the model is, as HTML, in terms of no FMI version.
    pub overview: &'a str,
    /// Further HTML sections (a robot's joints and links).
    pub sections: String,
    /// The platforms as the packager built them (and what it skipped, and why).
    pub platforms: &'a [String],
}

/// The loop the FMUs of a model family are wired into: its parts' names (as a composite prefixes
/// their variables) and the wires between them (crate::models::closed_loop).
pub struct Loop<'a> {
    pub parts: &'a [&'a str],
    pub wires: &'a [Wire],
}

/// The type names of a version.
fn type_name(edition: Edition, kind: Kind) -> &'static str {
    match (edition, kind) {
        (Edition::Fmi2, Kind::Real) => "Real",
        (Edition::Fmi2, Kind::Integer) => "Integer",
        (Edition::Fmi2, Kind::Boolean) => "Boolean",
        (Edition::Fmi3(_), kind) => super::fmi3::type_name(kind),
    }
}

/// The scalar names of a variable, joined: `q[1], q[2]`.
fn elements(d: &ModelDescription, variable: &str) -> String {
    let v = d.variable_named(variable).expect("wired variables exist");
    d.scalars[v.scalars.clone()].iter().map(|s| s.name.as_str()).collect::<Vec<_>>().join(", ")
}

/// The part of `l` this FMU is (the controller, the plant): the one whose wired inputs and
/// outputs it has, by name.
fn part_of(d: &ModelDescription, l: &Loop) -> Option<usize> {
    let has = |name: &str, causality: Causality| {
        d.variable_named(name).is_some_and(|v| d.scalars[v.scalars.start].causality == causality)
    };
    (0..l.parts.len()).find(|&p| {
        let mut wired = l.wires.iter().filter(|w| w.to == p || w.from == p).peekable();
        wired.peek().is_some()
            && l.wires.iter().all(|w| {
                (w.to != p || has(w.input, Causality::Input)) && (w.from != p || has(w.output, Causality::Output))
            })
    })
}

/// How a host wires this FMU with the other parts of its loop, in the calls of `edition`, or
/// how the loop inside this FMU is wired, if it is the composite; None for an FMU of no loop.
fn wiring(edition: Edition, d: &ModelDescription, l: &Loop) -> Option<String> {
    let step = number(d.experiment.step);
    if let Some(p) = part_of(d, l) {
        let (get, set) = match edition {
            Edition::Fmi2 => ("getReal", "setReal"),
            Edition::Fmi3(_) => ("getFloat64", "setFloat64"),
        };
        // Each wire's values, as this edition names them: its elements, or the array.
        let names = |variable: &str| {
            let n = d.variable_named(variable).expect("wired").scalars.len();
            match edition {
                Edition::Fmi3(Flavour::Arrays) => (format!("[{variable}]"), format!(", nValues={n}")),
                Edition::Fmi3(Flavour::Scalars) => (format!("[{}]", elements(d, variable)), format!(", nValues={n}")),
                Edition::Fmi2 => (format!("[{}]", elements(d, variable)), String::new()),
            }
        };
        let mut text = format!("At every communication point t_k (h = {step} s, the default experiment's step):\n");
        for w in l.wires {
            let (from, to) = (l.parts[w.from], l.parts[w.to]);
            // The wire's variable in this FMU names the elements (the other part has the same).
            let ours = if w.from == p { w.output } else { w.input };
            let (references, count) = names(ours);
            // An output of this FMU that depends on an input a wire feeds it.
            let fed: Vec<u32> = l
                .wires
                .iter()
                .filter(|into| into.to == p)
                .filter_map(|into| d.variable_named(into.input))
                .flat_map(|v| d.scalars[v.scalars.clone()].iter().map(|s| s.value_reference))
                .collect();
            let feeds_through = w.from == p
                && d.variable_named(w.output).is_some_and(|v| {
                    d.scalars[v.scalars.clone()].iter().any(|s| s.dependencies.knowns.iter().any(|k| fed.contains(k)))
                });
            let note = if feeds_through { "   # computed from the values set before: direct feedthrough" } else { "" };
            writeln!(text, "  {} = {from}.{get}({references}{count}){note}", w.output).unwrap();
            writeln!(text, "  {to}.{set}({references}, {})", w.output).unwrap();
        }
        let parts: Vec<String> = l.parts.iter().map(|part| format!("{part}.doStep(t_k, h)")).collect();
        writeln!(text, "  {}", parts.join("; ")).unwrap();
        if edition != Edition::Fmi2 {
            text.push_str(
                "\nThese FMUs allow the get after the set in Step Mode that the loop needs (the standard lets an FMU \
                 refuse it).",
            );
        }
        if edition == Edition::Fmi3(Flavour::Scalars) {
            text.push_str(" Every element is its own variable here; target/fmu3/ has the same FMU with arrays.");
        }
        return Some(text);
    }
    // The composite: each wire joins its parts inside, where no host sees the wired inputs.
    let inside: Vec<String> = l
        .wires
        .iter()
        .filter(|w| d.variable_named(&format!("{}.{}", l.parts[w.from], w.output)).is_some())
        .map(|w| format!("  {}.{} -> {}.{}", l.parts[w.from], w.output, l.parts[w.to], w.input))
        .collect();
    if inside.len() != l.wires.len() {
        return None;
    }
    let inputs: Vec<&str> = d
        .variables
        .iter()
        .filter(|v| d.scalars[v.scalars.start].causality == Causality::Input)
        .map(|v| v.name.as_str())
        .collect();
    Some(format!(
        "Inside this FMU, at every tick of its parts' loop (every element of each):\n{}\n\nIts inputs: {}.",
        inside.join("\n"),
        if inputs.is_empty() { "none".to_string() } else { inputs.join(", ") }
    ))
}

/// documentation/index.html of the FMU of `d` in `edition`, with binaries in `folders`.
pub fn index(edition: Edition, d: &ModelDescription, page: &Page, folders: &[&str], l: &Loop) -> String {
    let (standard, token, time) = match edition {
        Edition::Fmi2 => ("FMI 2.0", "GUID", String::new()),
        Edition::Fmi3(_) => (
            "FMI 3.0",
            "instantiationToken",
            format!("<p>The independent variable is <code>{TIME_NAME}</code> (value reference {TIME}).</p>\n"),
        ),
    };
    let (mut rows, mut arrays) = (String::new(), String::new());
    for (vr, t) in d.references(edition).iter().filter(|(_, t)| t.causality != Causality::Independent) {
        let elements = &d.scalars[t.scalars()];
        let first = &elements[0];
        let type_text = match t.array {
            true => format!("{}[{}]", type_name(edition, t.kind), t.count),
            false => type_name(edition, t.kind).to_string(),
        };
        let start = match t.causality.computed() {
            true => String::new(),
            false => elements.iter().map(|e| value(e.kind, e.start)).collect::<Vec<_>>().join(" "),
        };
        writeln!(
            rows,
            "<tr><td><code>{}</code></td><td>{vr}</td><td>{} ({})</td><td>{type_text}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(d.name_of(t)),
            causality_name(t.causality),
            variability_name(t.variability),
            escape(&first.unit),
            escape(&start),
            escape(d.description_of(t))
        )
        .unwrap();
        if t.array {
            let named: Vec<String> =
                elements.iter().map(|e| format!("<code>{}</code> ({})", escape(&e.name), e.value_reference)).collect();
            writeln!(
                arrays,
                "<tr><td><code>{}</code></td><td>{vr}</td><td>{}</td></tr>",
                escape(d.name_of(t)),
                named.join(", ")
            )
            .unwrap();
        }
    }
    let arrays = match arrays.is_empty() {
        true => String::new(),
        false => format!(
            "<h2>Arrays</h2>\n<p>The per-joint signals and vectors that the FMI 2.0 FMU has as scalars, \
             <code>q[1]</code> … <code>q[n]</code>, are here one array each, <code>q</code>, with one value reference. \
             A get or set of it moves all its values, element 1 first, and <code>nValues</code> must count them all.</p>\n\
             <table><tr><th>array</th><th>value reference</th><th>elements (their value reference in FMI 2.0)</th></tr>\n{arrays}</table>\n"
        ),
    };
    let binaries: String = folders
        .iter()
        .map(|p| {
            let extension = if p.contains("win") { "dll" } else { "so" };
            format!("<li><code>binaries/{p}/{}.{extension}</code></li>", escape(&d.model_identifier))
        })
        .collect();
    let wiring = match wiring(edition, d, l) {
        Some(text) => format!("<h2>Wiring</h2>\n<pre>{}</pre>\n", escape(&text)),
        None => String::new(),
    };
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{id} ({standard})</title>\
         <style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}td,th{{border-bottom:1px solid #ccc;padding:.2em .5em;text-align:left}}</style></head><body>\n\
         <h1>{id}</h1>\n<p>{overview}</p>\n<p>Paper: {PAPER}.</p>\n\
         <p>{standard} co-simulation, {token} <code>{guid}</code> (one library serves the FMI 2.0 FMU and the FMI 3.0 FMUs, \
         with and without arrays, of a model, which share it). Default experiment: 0 to {stop} s with a {step} s step.</p>\n\
         <h2>Platforms</h2>\n<ul>{binaries}</ul>\n<p>As packaged: {platforms}.</p>\n\
         <p>The model, the laws, the discretisation and the conventions (joint zero, signs, gravity): \
         <a href=\"equations.md\">equations.md</a>; from an FMI call down to the core: \
         <a href=\"architecture.md\">architecture.md</a> (both in this folder).</p>\n{sections}\
         <h2>Variables</h2>\n{time}<table><tr><th>name</th><th>value reference</th><th>causality (variability)</th><th>type</th><th>unit</th><th>start</th><th>description</th></tr>\n{rows}</table>\n\
         {arrays}{wiring}</body></html>\n",
        id = escape(&d.model_identifier),
        overview = page.overview,
        guid = escape(&edition.token(&d.guid)),
        stop = number(d.experiment.stop),
        step = number(d.experiment.step),
        platforms = escape(&page.platforms.join("; ")),
        sections = page.sections,
    )
}
