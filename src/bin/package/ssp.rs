//! The closed loop as a system: target/ssp/ArmLoop.ssp, an SSP 1.0 package (a zip) holding
//!
//! - `SystemStructure.ssd`: the system `ArmLoop` of the components `controller`
//!   (resources/ArmController.fmu) and `plant` (resources/ArmPlant.fmu), their connectors, the
//!   four connections plant.q[i] → controller.q[i] and controller.tau[i] → plant.tau[i], the
//!   default experiment 0–30 s with libcosim's fixed-step annotation of 1 ms, and OMSimulator's
//!   annotation naming its fixed-step master (1 ms) on the system;
//! - the two FMUs as `package` wrote them to target/fmu;
//! - parameter sets under resources/, names component-qualified (`plant.fault`,
//!   `controller.law`): `case1`, `case2`, `case2_jacobi` and one `preset_<name>` per
//!   presets/<name>.ssv, not bound: run as it is, the system has the models' start values.
//!
//! and, per set, target/ssp/ArmLoop_<set>.ssp: the same system and FMUs with the set bound,
//! split by component into resources/<set>/<component>.ssv (names relative to the component,
//! the ssv:ParameterSet named after the set). One archive per set, because the masters disagree
//! on what a binding means: SSP 1.0, OMSimulator and libcosim apply bindings without being
//! asked (all of them; the first of each component), ecos applies only the set named in
//! `init(parameter_set=...)`, and fmpy's SSP master none (python/ftc/ssp.py hands it the set).
//! A single archive binding every set would apply them all, or the first, in the first two.
//!
//! The system itself is ftc_fmu::models::system's (the loop's wires between the two FMUs).
//! The files are written by ftc_fmu::fmu::xml::ssp from the models' descriptions, which check
//! every connector, connection and parameter before anything is written, with fixed timestamps,
//! so that each archive is reproducible; each holds the FMUs of the same run (not what the FMU
//! folder holds by then: another run may be writing there). The packager writes them through
//! output.rs as one set per loop, so that a later run removes an archive of a set it no longer
//! makes, and nothing else.
//!
//! A robot packaged from a URDF gets the same: `<NAME>Loop.ssp` of its controller and plant
//! FMUs, with the paper's cases as its sets (`<NAME>Loop_<set>.ssp`).

use ftc_fmu::fmu::xml::ssp::{
    check_parameter, parameter_set, system_structure, Binding, Parameter, ParameterSet, System, Value,
};
use ftc_fmu::models::presets::PRESETS;
use std::io::Write as _;
use zip::write::SimpleFileOptions;

pub use ftc_fmu::models::system::Loop;

fn integer(name: &str, value: i32) -> Parameter {
    Parameter { name: name.into(), value: Value::Integer(value), unit: None }
}

/// The paper's cases, and case 2 for Jacobi masters.
fn case_sets() -> Vec<ParameterSet> {
    vec![
        ParameterSet {
            name: "case1".into(),
            description:
                "The paper's case 1: the incipient actuator fault (plant.fault = 1); the controller keeps its \
                          start values (the proposed law)"
                    .into(),
            parameters: vec![integer("plant.fault", 1)],
        },
        ParameterSet {
            name: "case2".into(),
            description: "The paper's case 2: the abrupt actuator fault (plant.fault = 2); the controller keeps its \
                          start values (the proposed law). For a master that hands q to the controller before reading \
                          its torque (Gauss-Seidel: OMSimulator's oms-ma)"
                .into(),
            parameters: vec![integer("plant.fault", 2)],
        },
        ParameterSet {
            name: "case2_jacobi".into(),
            description: "Case 2 for a master that hands over connected values after stepping every component \
                          (Jacobi: libcosim, ecos, fmpy's SSP master): the q the controller holds when its torque is \
                          read is one sample old, and controller.input_delay = 1 compensates"
                .into(),
            parameters: vec![integer("plant.fault", 2), integer("controller.input_delay", 1)],
        },
    ]
}

/// Every set, checked against the components' descriptions.
fn sets(l: &Loop) -> Result<Vec<ParameterSet>, String> {
    let models = [("controller", l.controller), ("plant", l.plant)];
    let mut sets = case_sets();
    for preset in PRESETS.iter().filter(|_| l.presets) {
        sets.push(preset.parameter_set(l.controller, "controller.", &format!("preset_{}", preset.name))?);
    }
    for (i, set) in sets.iter().enumerate() {
        if sets[..i].iter().any(|s| s.name == set.name) {
            return Err(format!("two parameter sets are named {:?}", set.name));
        }
        for p in &set.parameters {
            check_parameter(&models, p).map_err(|why| format!("parameter set {:?}: {why}", set.name))?;
        }
    }
    Ok(sets)
}

/// The system with `set` bound: each component gets the set's parameters that name it, under
/// their names in the component, in resources/<set>/<component>.ssv of the same name.
fn bound<'d>(l: &Loop<'d>, set: &ParameterSet) -> Result<System<'d>, String> {
    let mut system = l.system();
    let components: Vec<&str> = system.components.iter().map(|c| c.name).collect();
    for p in &set.parameters {
        if !p.name.split_once('.').is_some_and(|(element, _)| components.contains(&element)) {
            return Err(format!("parameter set {:?}: {:?} names no component of {}", set.name, p.name, l.name));
        }
    }
    for c in &mut system.components {
        let prefix = format!("{}.", c.name);
        let parameters: Vec<Parameter> = set
            .parameters
            .iter()
            .filter_map(|p| p.name.strip_prefix(&prefix).map(|name| Parameter { name: name.into(), ..p.clone() }))
            .collect();
        if !parameters.is_empty() {
            c.bindings.push(Binding {
                source: format!("resources/{}/{}.ssv", set.name, c.name),
                set: ParameterSet {
                    name: set.name.clone(),
                    description: format!("{} (the part of component {})", set.description, c.name),
                    parameters,
                },
            });
        }
    }
    system.description = format!("{} with the parameter set {:?} bound: {}", l.what, set.name, set.description);
    Ok(system)
}

/// What an archive holds besides the FMUs: the SSD and the .ssv files under their paths.
struct Contents {
    ssd: String,
    sets: Vec<(String, String)>,
}

/// ArmLoop.ssp's contents: every set unbound, under resources/<name>.ssv.
fn unbound(l: &Loop, sets: &[ParameterSet]) -> Result<Contents, String> {
    Ok(Contents {
        ssd: system_structure(&l.system())?,
        sets: sets.iter().map(|s| (format!("resources/{}.ssv", s.name), parameter_set(s))).collect(),
    })
}

/// ArmLoop_<set>.ssp's contents: the SSD binding the set, and its files per component.
fn with_bound(l: &Loop, set: &ParameterSet) -> Result<Contents, String> {
    let system = bound(l, set)?;
    let ssd = system_structure(&system)?;
    let sets = system.components.iter().flat_map(|c| &c.bindings).map(|b| (b.source.clone(), parameter_set(&b.set)));
    Ok(Contents { ssd, sets: sets.collect() })
}

fn archive(contents: &Contents, fmus: &[(String, &[u8]); 2]) -> Result<Vec<u8>, String> {
    let io = |e: zip::result::ZipError| e.to_string();
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    // Fixed timestamps keep the archive reproducible; FMUs are zips already, stored as they are.
    let text = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    let stored = text.compression_method(zip::CompressionMethod::Stored);
    zip.start_file("SystemStructure.ssd", text).map_err(io)?;
    zip.write_all(contents.ssd.as_bytes()).map_err(|e| e.to_string())?;
    for (name, bytes) in fmus {
        zip.start_file(format!("resources/{name}"), stored).map_err(io)?;
        zip.write_all(bytes).map_err(|e| e.to_string())?;
    }
    for (name, ssv) in &contents.sets {
        zip.start_file(name.as_str(), text).map_err(io)?;
        zip.write_all(ssv.as_bytes()).map_err(|e| e.to_string())?;
    }
    Ok(zip.finish().map_err(io)?.into_inner())
}

/// The file names of the loop's archives, in the order [`archives`] makes them:
/// `<name>_<set>.ssp` for every set, then `<name>.ssp`.
pub fn names(l: &Loop) -> Result<Vec<String>, String> {
    let mut names: Vec<String> = sets(l)?.iter().map(|s| format!("{}_{}.ssp", l.name, s.name)).collect();
    names.push(format!("{}.ssp", l.name));
    Ok(names)
}

/// Every archive of the loop, as (file name, bytes) in the order of [`names`], each holding
/// `controller` and `plant`: the loop's FMI 2.0 FMUs as this run writes them.
pub fn archives(l: &Loop, controller: &[u8], plant: &[u8]) -> Result<Vec<(String, Vec<u8>)>, String> {
    let sets = sets(l)?;
    let mut contents = sets.iter().map(|s| with_bound(l, s)).collect::<Result<Vec<_>, String>>()?;
    contents.push(unbound(l, &sets)?);
    // As the components' sources name them (see `Loop::system`).
    let fmus = [
        (format!("{}.fmu", l.controller.model_identifier), controller),
        (format!("{}.fmu", l.plant.model_identifier), plant),
    ];
    names(l)?
        .into_iter()
        .zip(&contents)
        .map(|(name, contents)| {
            let bytes = archive(contents, &fmus).map_err(|e| format!("making {name}: {e}"))?;
            Ok((name, bytes))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_set_gets_an_archive_of_the_system_and_that_set_split_by_component() {
        let l = Loop::paper();
        let archives = archives(&l, b"controller", b"plant").unwrap();
        let mut expected: Vec<String> = sets(&l).unwrap().iter().map(|s| format!("ArmLoop_{}.ssp", s.name)).collect();
        expected.push("ArmLoop.ssp".into());
        assert_eq!(archives.iter().map(|(name, _)| name.clone()).collect::<Vec<_>>(), expected);
        assert_eq!(names(&l).unwrap(), expected);
        let (_, bytes) = archives.iter().find(|(name, _)| name == "ArmLoop_case2_jacobi.ssp").unwrap();
        let mut zip = zip::ZipArchive::new(std::io::Cursor::new(bytes)).unwrap();
        let entries: Vec<String> = zip.file_names().map(String::from).collect();
        assert_eq!(
            entries,
            [
                "SystemStructure.ssd",
                "resources/ArmController.fmu",
                "resources/ArmPlant.fmu",
                "resources/case2_jacobi/controller.ssv",
                "resources/case2_jacobi/plant.ssv"
            ]
        );
        let read = |zip: &mut zip::ZipArchive<_>, name: &str| {
            let mut bytes = Vec::new();
            std::io::Read::read_to_end(&mut zip.by_name(name).unwrap(), &mut bytes).unwrap();
            bytes
        };
        assert_eq!(read(&mut zip, "resources/ArmController.fmu"), b"controller", "the run's own FMUs");
        assert_eq!(read(&mut zip, "resources/ArmPlant.fmu"), b"plant");
        let ssv = String::from_utf8(read(&mut zip, "resources/case2_jacobi/controller.ssv")).unwrap();
        assert!(ssv.contains("name=\"case2_jacobi\"") && ssv.contains("<ssv:Parameter name=\"input_delay\">"), "{ssv}");
    }

    #[test]
    fn the_archives_are_the_same_bytes_every_run() {
        let l = Loop::paper();
        assert_eq!(archives(&l, b"c", b"p").unwrap(), archives(&l, b"c", b"p").unwrap());
    }
}
