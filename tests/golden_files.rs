//! Every file written from the declarations, checked in: the FMI 2.0 and FMI 3.0 (both flavours)
//! modelDescription.xml of every model (the closed loop's too) under modelDescription/, the
//! same for the three FMUs of a robot from a URDF (tests/urdf/three_joint_arm.urdf) under
//! modelDescription/robots/, the documentation/index.html of one FMU of each kind under
//! modelDescription/html/, ArmLoop.ssp's SystemStructure.ssd under modelDescription/ssp/, and the
//! controller's presets under presets/. The interface stays reviewable, and a change to it shows
//! in the diff. With UPDATE_GOLDEN=1 the test rewrites them instead.

use ftc_fmu::fmu::description::ModelDescription;
use ftc_fmu::fmu::edition::{Edition, Flavour, FmiVersion};
use ftc_fmu::fmu::xml::html::{self, Loop, Page};
use ftc_fmu::fmu::xml::{fmi2, fmi3, ssp};
use ftc_fmu::models::closed_loop::{PARTS, WIRES};
use ftc_fmu::models::presets::PRESETS;
use ftc_fmu::models::registry::MODELS;
use ftc_fmu::models::robot::{self, RobotSpec, Role};
use ftc_fmu::models::{controller, system};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).to_path_buf()
}

/// Compares (or, with UPDATE_GOLDEN=1, rewrites) one golden file; returns a complaint if it differs.
fn golden(path: &Path, generated: &str) -> Option<String> {
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, generated).unwrap();
        return None;
    }
    let checked_in = std::fs::read_to_string(path).unwrap_or_default();
    (checked_in != generated).then(|| format!("{} differs from what the declarations generate", path.display()))
}

/// The folder under `top` of an edition's file: `top`, `top/fmi3`, `top/fmi3/scalars`.
fn folder(top: &str, edition: Edition) -> String {
    match edition {
        Edition::Fmi2 => top.to_string(),
        Edition::Fmi3(Flavour::Arrays) => format!("{top}/fmi3"),
        Edition::Fmi3(Flavour::Scalars) => format!("{top}/fmi3/scalars"),
    }
}

fn model_description(edition: Edition, d: &ModelDescription) -> String {
    match edition {
        Edition::Fmi2 => fmi2::model_description(d),
        Edition::Fmi3(flavour) => fmi3::model_description(d, flavour),
    }
}

/// The robot of the golden files: three joints (revolute, revolute, prismatic).
fn robot() -> RobotSpec {
    let urdf = include_str!("urdf/three_joint_arm.urdf");
    RobotSpec::new("three_joint_arm.urdf", urdf, Some("ThreeJoint"), None).expect("the test URDF is valid")
}

/// Every golden file (its path under the repository) and what the code writes into it.
fn files() -> Vec<(String, String)> {
    let mut files = Vec::new();
    for entry in MODELS {
        let d = (entry.description)();
        for &edition in entry.versions.iter().flat_map(|&v| Edition::of(v)) {
            let path = format!("{}/{}.xml", folder("modelDescription", edition), d.model_identifier);
            files.push((path, model_description(edition, d)));
        }
    }
    let spec = robot();
    for role in Role::ALL {
        let d = &robot::interface(role, &spec).description;
        for edition in Edition::ALL {
            let path = format!("{}/{}.xml", folder("modelDescription/robots", edition), d.model_identifier);
            files.push((path, model_description(edition, d)));
        }
    }
    // The documentation as the packager writes it, with both platforms built.
    let platforms = ["linux64".to_string(), "win64".to_string()];
    let page = |overview| Page { overview, sections: String::new(), platforms: &platforms };
    let wiring = Loop { parts: &PARTS, wires: &WIRES };
    let folders = |edition: Edition| match edition.version() {
        FmiVersion::Fmi2 => vec!["linux64", "win64"],
        FmiVersion::Fmi3 => vec!["x86_64-linux", "x86_64-windows"],
    };
    let mut documented: Vec<(Edition, &ModelDescription, &str)> = Vec::new();
    for entry in MODELS {
        documented.push((Edition::Fmi2, (entry.description)(), entry.overview));
    }
    // The controller in every edition: the FMI 3.0 pages number and wire it otherwise.
    for edition in &Edition::ALL[1..] {
        documented.push((*edition, &controller::DESCRIPTION, controller::ENTRY.overview));
    }
    // A robot's controller: the wiring for its three joints.
    let robot_controller = &robot::interface(Role::Controller, &spec).description;
    documented.push((Edition::Fmi2, robot_controller, "A controller for the three-joint test arm."));
    for (edition, d, overview) in documented {
        let path = format!("{}/{}.html", folder("modelDescription/html", edition), d.model_identifier);
        files.push((path, html::index(edition, d, &page(overview), &folders(edition), &wiring)));
    }
    let ssd = ssp::system_structure(&system::Loop::paper().system()).expect("the paper's system is valid");
    files.push(("modelDescription/ssp/ArmLoop.ssd".into(), ssd));
    for preset in PRESETS {
        let set = preset.parameter_set(&controller::DESCRIPTION, "", preset.name).unwrap();
        files.push((format!("presets/{}.ssv", preset.name), ssp::parameter_set(&set)));
    }
    files
}

#[test]
fn the_checked_in_files_are_what_the_declarations_generate() {
    let complaints: Vec<String> =
        files().into_iter().filter_map(|(path, text)| golden(&root().join(path), &text)).collect();
    assert!(
        complaints.is_empty(),
        "{}\nrun `UPDATE_GOLDEN=1 cargo test --test golden_files` and review the diff",
        complaints.join("\n")
    );
}

/// The files below `dir`, as paths relative to the repository.
fn below(dir: &Path, out: &mut Vec<String>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            below(&path, out);
        } else {
            out.push(path.strip_prefix(root()).unwrap().to_string_lossy().into_owned());
        }
    }
}

#[test]
fn every_golden_file_belongs_to_a_model() {
    // A model that was renamed or removed must not leave its old files behind.
    let expected: Vec<String> = files().into_iter().map(|(path, _)| path).collect();
    let mut found = Vec::new();
    below(&root().join("modelDescription"), &mut found);
    for path in found {
        assert!(expected.contains(&path), "{path} belongs to no model of the registry");
    }
}

/// Whether `xml` has a `<UnitDefinitions>` element with no `<Unit>` inside.
fn empty_unit_definitions(xml: &str) -> bool {
    xml.match_indices("<UnitDefinitions>")
        .any(|(at, open)| xml[at + open.len()..].trim_start().starts_with("</UnitDefinitions>"))
}

#[test]
fn no_model_description_has_an_empty_unit_definitions() {
    // The schema wants at least one Unit inside, and fmusim (v0.0.39) refuses PassThrough's FMU
    // with an empty element: a model without units has none.
    assert!(empty_unit_definitions("<a>\n  <UnitDefinitions>\n  </UnitDefinitions>\n</a>"));
    for (path, xml) in files().iter().filter(|(path, _)| path.ends_with(".xml")) {
        assert!(!empty_unit_definitions(xml), "{path} has an empty <UnitDefinitions>");
    }
    let pass_through = MODELS.iter().map(|entry| (entry.description)()).find(|d| d.model_identifier == "PassThrough");
    let fmi2 = fmi2::model_description(pass_through.expect("PassThrough is in the model table"));
    assert!(!fmi2.contains("UnitDefinitions"), "PassThrough's variables have no unit:\n{fmi2}");
}
