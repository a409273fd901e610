//! documentation/index.html of an FMU, for either FMI version: what the model is, the paper, the
//! platforms, every variable, the FMI 3.0 arrays, and how to wire the two FMUs.

use ftc_fmu::fmu::description::{Causality, Kind, ModelDescription, TIME, TIME_NAME};
use ftc_fmu::fmu::edition::{Edition, Flavour, FmiVersion};
use ftc_fmu::fmu::xml::{self, escape, fmi3};

pub const PAPER: &str = "D. T. Tran, T. V. Nguyen, Q. D. Le, H.-J. Kang, \
    <em>Observer-Based Fault-Tolerant Control for Uncertain Robot Manipulators without Velocity Measurements</em>, \
    Actuators 2024, 13, 207";

/// The project's documents every FMU carries beside its index.html.
pub const DOCUMENTS: [(&str, &str); 2] = [
    ("equations.md", include_str!("../../../docs/equations.md")),
    ("architecture.md", include_str!("../../../docs/architecture.md")),
];

const WIRING_FMI2: &str = "\
At every communication point t_k (h = 1 ms reproduces the paper):
  q   = plant.get(q[1], q[2])
  controller.set(q[1], q[2]) = q
  tau = controller.get(tau[1], tau[2])     # computed from this q: direct feedthrough
  plant.set(tau[1], tau[2]) = tau
  controller.doStep(t_k, h); plant.doStep(t_k, h)

With fmpy:
  from fmpy import simulate_fmu            # each FMU alone
  simulate_fmu('ArmPlant.fmu', start_values={'fault': 2})
  # closed loop: see python/ftc_master.py in the ftc-fmu repository";

const WIRING_FMI3: &str = "\
At every communication point t_k (h = 1 ms reproduces the paper), with the arrays' value references:
  q   = plant.getFloat64([q], nValues=2)
  controller.setFloat64([q], q)
  tau = controller.getFloat64([tau], nValues=2)   # computed from this q: direct feedthrough
  plant.setFloat64([tau], tau)
  controller.doStep(t_k, h); plant.doStep(t_k, h)

These FMUs allow the get after the set in Step Mode that the closed loop needs (the standard lets
an FMU refuse it). With fmpy:
  from fmpy import simulate_fmu
  simulate_fmu('ArmPlant.fmu', start_values={'fault': 2})
  # closed loop: python/ftc_master.py of the ftc-fmu repository takes these FMUs as well";

const WIRING_FMI3_SCALARS: &str = "\
At every communication point t_k (h = 1 ms reproduces the paper), one value reference per joint,
as in FMI 2.0 (each variable is a scalar here; target/fmu3/ has the same FMU with arrays):
  q   = plant.getFloat64([q[1], q[2]], nValues=2)
  controller.setFloat64([q[1], q[2]], q)
  tau = controller.getFloat64([tau[1], tau[2]], nValues=2)   # computed from this q: direct feedthrough
  plant.setFloat64([tau[1], tau[2]], tau)
  controller.doStep(t_k, h); plant.doStep(t_k, h)

These FMUs allow the get after the set in Step Mode that the closed loop needs (the standard lets
an FMU refuse it).";

/// What an FMU's documentation says beyond its variables.
pub struct Page<'a> {
    pub overview: &'a str,
    /// Further HTML sections (a robot's joints and links).
    pub sections: String,
    /// The platforms as the packager built them (and what it skipped, and why).
    pub platforms: &'a [String],
}

fn kind_name(version: FmiVersion, kind: Kind) -> &'static str {
    match version {
        FmiVersion::Fmi2 => match kind {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
        },
        FmiVersion::Fmi3 => fmi3::type_name(kind),
    }
}

pub fn index(edition: Edition, d: &ModelDescription, page: &Page, folders: &[&str]) -> String {
    let version = edition.version();
    let mut rows = String::new();
    let mut arrays = String::new();
    let (standard, token, time) = match version {
        FmiVersion::Fmi2 => ("FMI 2.0", "GUID", String::new()),
        FmiVersion::Fmi3 => (
            "FMI 3.0",
            "instantiationToken",
            format!("<p>The independent variable is <code>{}</code> (value reference {}).</p>\n", TIME_NAME, TIME),
        ),
    };
    let references = d.references(edition);
    for (vr, t) in references.iter().filter(|(_, t)| t.causality != Causality::Independent) {
        let elements = &d.scalars[t.scalars()];
        let first = &elements[0];
        let type_text = if t.array {
            format!("{}[{}]", kind_name(version, t.kind), t.count)
        } else {
            kind_name(version, t.kind).to_string()
        };
        let start = if t.causality.computed() {
            String::new()
        } else {
            elements.iter().map(|e| xml::value(e.kind, e.start)).collect::<Vec<_>>().join(" ")
        };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{vr}</td><td>{} ({})</td><td>{type_text}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(d.name_of(t)),
            xml::causality_name(first.causality),
            xml::variability_name(first.variability),
            escape(&first.unit),
            escape(&start),
            escape(d.description_of(t))
        ));
        if t.array {
            let elements: Vec<String> =
                elements.iter().map(|e| format!("<code>{}</code> ({})", escape(&e.name), e.value_reference)).collect();
            arrays.push_str(&format!(
                "<tr><td><code>{}</code></td><td>{vr}</td><td>{}</td></tr>\n",
                escape(d.name_of(t)),
                elements.join(", ")
            ));
        }
    }
    let arrays = if arrays.is_empty() {
        String::new()
    } else {
        format!(
            "<h2>Arrays</h2>\n<p>The per-joint signals of the FMI 2.0 FMU, <code>q[1]</code> … <code>q[n]</code>, are here one \
             array <code>q</code>. Its value reference is that of its first element in FMI 2.0; the FMI 2.0 value references of \
             the other elements are not used. A get or set of the array's value reference moves all its values, element 1 \
             first, and <code>nValues</code> must count them all.</p>\n\
             <table><tr><th>array</th><th>value reference</th><th>elements in FMI 2.0 (value reference there)</th></tr>\n{arrays}</table>\n"
        )
    };
    let binaries: String = folders
        .iter()
        .map(|p| {
            let extension = if p.contains("win") { "dll" } else { "so" };
            format!("<li><code>binaries/{p}/{}.{extension}</code></li>", escape(&d.model_identifier))
        })
        .collect();
    let (wiring, overview) = match edition {
        Edition::Fmi2 => (WIRING_FMI2, page.overview.to_string()),
        Edition::Fmi3(Flavour::Arrays) => (WIRING_FMI3, page.overview.replace("fmi2DoStep", "fmi3DoStep")),
        Edition::Fmi3(Flavour::Scalars) => (WIRING_FMI3_SCALARS, page.overview.replace("fmi2DoStep", "fmi3DoStep")),
    };
    let guid = match edition {
        Edition::Fmi2 => d.guid.clone(),
        Edition::Fmi3(flavour) => flavour.token(&d.guid),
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
         {arrays}<h2>Wiring the two FMUs</h2>\n<pre>{wiring}</pre>\n</body></html>\n",
        id = escape(&d.model_identifier),
        guid = escape(&guid),
        stop = xml::number(d.experiment.stop),
        step = xml::number(d.experiment.step),
        platforms = escape(&page.platforms.join("; ")),
        sections = page.sections,
        wiring = escape(wiring),
    )
}
