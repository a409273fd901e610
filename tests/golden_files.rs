//! Every file written from the declarations, checked in: the FMI 2.0 and FMI 3.0 (both flavours)
//! modelDescription.xml of every model (the closed loop's too) under modelDescription/, and the
//! controller's presets under presets/. The interface stays reviewable, and a change to it shows
//! in the diff. With UPDATE_GOLDEN=1 the test rewrites them instead.

use ftc_fmu::fmu::edition::{Flavour, FmiVersion};
use ftc_fmu::fmu::xml::{fmi2, fmi3, ssp};
use ftc_fmu::models::controller;
use ftc_fmu::models::presets::PRESETS;
use ftc_fmu::models::registry::MODELS;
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

#[test]
fn the_checked_in_files_are_what_the_declarations_generate() {
    let mut complaints = Vec::new();
    for entry in MODELS {
        let d = (entry.description)();
        for &version in entry.versions {
            let files = match version {
                FmiVersion::Fmi2 => vec![("modelDescription", fmi2::model_description(d))],
                FmiVersion::Fmi3 => vec![
                    ("modelDescription/fmi3", fmi3::model_description(d, Flavour::Arrays)),
                    ("modelDescription/fmi3/scalars", fmi3::model_description(d, Flavour::Scalars)),
                ],
            };
            for (folder, text) in files {
                complaints.extend(golden(&root().join(folder).join(format!("{}.xml", d.model_identifier)), &text));
            }
        }
    }
    for preset in PRESETS {
        let set = preset.parameter_set(&controller::DESCRIPTION, "", preset.name).unwrap();
        complaints
            .extend(golden(&root().join("presets").join(format!("{}.ssv", preset.name)), &ssp::parameter_set(&set)));
    }
    assert!(
        complaints.is_empty(),
        "{}\nrun `UPDATE_GOLDEN=1 cargo test --test golden_files` and review the diff",
        complaints.join("\n")
    );
}

#[test]
fn every_golden_file_belongs_to_a_model() {
    // A model that was renamed or removed must not leave its old description behind.
    let expected: Vec<String> = MODELS
        .iter()
        .flat_map(|e| {
            let id = (e.description)().model_identifier.clone();
            e.versions.iter().flat_map(move |v| match v {
                FmiVersion::Fmi2 => vec![format!("{id}.xml")],
                FmiVersion::Fmi3 => vec![format!("fmi3/{id}.xml"), format!("fmi3/scalars/{id}.xml")],
            })
        })
        .collect();
    for folder in ["modelDescription", "modelDescription/fmi3", "modelDescription/fmi3/scalars"] {
        for entry in std::fs::read_dir(root().join(folder)).unwrap() {
            let path = entry.unwrap().path();
            if path.is_file() {
                let relative =
                    path.strip_prefix(root().join("modelDescription")).unwrap().to_string_lossy().into_owned();
                assert!(expected.contains(&relative), "{} belongs to no model of the registry", path.display());
            }
        }
    }
}
