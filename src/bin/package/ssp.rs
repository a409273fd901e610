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
//! The system itself is ftc_fmu::models::system's (the loop's wires between the two FMUs). The
//! files are written by ftc_fmu::fmu::xml::ssp from the models' descriptions, which check
//! every connector, connection and parameter before anything is written; each archive is written
//! to a temporary file and renamed, with fixed timestamps, so that it is reproducible and never
//! left half-written (nor stale: a run removes every archive of the run before first, and a
//! failed run those it wrote).
//!
//! A robot packaged from a URDF gets the same: `<NAME>Loop.ssp` of its controller and plant
//! FMUs, with the paper's cases as its sets (`<NAME>Loop_<set>.ssp`).

use ftc_fmu::fmu::xml::ssp::{
    check_parameter, parameter_set, system_structure, Binding, Parameter, ParameterSet, System, Value,
};
use ftc_fmu::models::presets::PRESETS;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;

pub use ftc_fmu::models::system::{Loop, SYSTEM};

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

fn archive(path: &Path, contents: &Contents, fmus: &[(String, Vec<u8>)]) -> Result<(), String> {
    let io = |e: &dyn std::fmt::Display| format!("writing {}: {e}", path.display());
    let mut zip = zip::ZipWriter::new(std::fs::File::create(path).map_err(|e| io(&e))?);
    // Fixed timestamps keep the archive reproducible; FMUs are zips already, stored as they are.
    let text = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    let stored = text.compression_method(zip::CompressionMethod::Stored);
    zip.start_file("SystemStructure.ssd", text).map_err(|e| io(&e))?;
    zip.write_all(contents.ssd.as_bytes()).map_err(|e| io(&e))?;
    for (name, bytes) in fmus {
        zip.start_file(format!("resources/{name}"), stored).map_err(|e| io(&e))?;
        zip.write_all(bytes).map_err(|e| io(&e))?;
    }
    for (name, ssv) in &contents.sets {
        zip.start_file(name.as_str(), text).map_err(|e| io(&e))?;
        zip.write_all(ssv.as_bytes()).map_err(|e| io(&e))?;
    }
    zip.finish().map_err(|e| io(&e))?;
    Ok(())
}

/// `<out_dir>/<name>.ssp`, written through a temporary file and renamed.
fn write_archive(
    out_dir: &Path,
    name: &str,
    contents: &Contents,
    fmus: &[(String, Vec<u8>)],
) -> Result<PathBuf, String> {
    let path = out_dir.join(format!("{name}.ssp"));
    let partial = out_dir.join(format!(".{name}.ssp.partial"));
    if let Err(e) = archive(&partial, contents, fmus) {
        let _ = std::fs::remove_file(&partial);
        return Err(e);
    }
    std::fs::rename(&partial, &path)
        .map_err(|e| format!("renaming {} to {}: {e}", partial.display(), path.display()))?;
    Ok(path)
}

/// The archives of an earlier run in `out_dir`: ArmLoop.ssp and every ArmLoop_<set>.ssp.
fn earlier_archives(l: &Loop, out_dir: &Path) -> Result<Vec<PathBuf>, String> {
    let entries = match std::fs::read_dir(out_dir) {
        Ok(entries) => entries,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(format!("reading {}: {e}", out_dir.display())),
    };
    let mut paths = Vec::new();
    for entry in entries {
        let path = entry.map_err(|e| format!("reading {}: {e}", out_dir.display()))?.path();
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or_default();
        let system = &l.name;
        if name == format!("{system}.ssp") || (name.starts_with(&format!("{system}_")) && name.ends_with(".ssp")) {
            paths.push(path);
        }
    }
    Ok(paths)
}

/// Writes `<out_dir>/<name>.ssp` and `<out_dir>/<name>_<set>.ssp` for every set from the FMUs
/// in `fmu_dir`, printing each per-set archive's path, and returns `<name>.ssp`'s. On failure no
/// archive is left behind, not even one of an earlier run (its FMUs would be stale).
pub fn write(l: &Loop, fmu_dir: &Path, out_dir: &Path) -> Result<PathBuf, String> {
    for path in earlier_archives(l, out_dir)? {
        std::fs::remove_file(&path).map_err(|e| format!("removing the old {}: {e}", path.display()))?;
    }
    let sets = sets(l)?;
    let main = unbound(l, &sets)?;
    let per_set = sets
        .iter()
        .map(|s| Ok((format!("{}_{}", l.name, s.name), with_bound(l, s)?)))
        .collect::<Result<Vec<_>, String>>()?;
    let mut fmus = Vec::new();
    for c in &l.system().components {
        let name = format!("{}.fmu", c.model.model_identifier);
        let path = fmu_dir.join(&name);
        let bytes =
            std::fs::read(&path).map_err(|e| format!("reading {} (package writes it first): {e}", path.display()))?;
        fmus.push((name, bytes));
    }
    std::fs::create_dir_all(out_dir).map_err(|e| format!("creating {}: {e}", out_dir.display()))?;
    let mut written = Vec::new();
    let result = (|| {
        for (name, contents) in &per_set {
            written.push(write_archive(out_dir, name, contents, &fmus)?);
            println!("wrote {}", written.last().unwrap().display());
        }
        write_archive(out_dir, &l.name, &main, &fmus)
    })();
    if result.is_err() {
        for path in &written {
            let _ = std::fs::remove_file(path);
        }
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An empty folder of its own under the system's temporary directory.
    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("ftc_ssp_{}_{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn names(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> =
            std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
        names.sort();
        names
    }

    #[test]
    fn a_failed_run_leaves_no_archive_not_even_one_of_an_earlier_run() {
        let out = scratch("failed");
        for name in ["ArmLoop.ssp", "ArmLoop_case1.ssp", "ArmLoop_dropped_set.ssp", "notes.txt"] {
            std::fs::write(out.join(name), b"earlier").unwrap();
        }
        let err = write(&Loop::paper(), &out.join("no_fmus"), &out).unwrap_err();
        assert!(err.contains("ArmController.fmu") && err.contains("package writes it first"), "{err}");
        assert_eq!(names(&out), ["notes.txt"]);
    }

    #[test]
    fn every_set_gets_an_archive_of_the_system_and_that_set_split_by_component() {
        let (fmus, out) = (scratch("fmus"), scratch("sets"));
        std::fs::write(fmus.join("ArmController.fmu"), b"controller").unwrap();
        std::fs::write(fmus.join("ArmPlant.fmu"), b"plant").unwrap();
        assert_eq!(write(&Loop::paper(), &fmus, &out).unwrap(), out.join("ArmLoop.ssp"));
        let mut expected: Vec<String> =
            sets(&Loop::paper()).unwrap().iter().map(|s| format!("ArmLoop_{}.ssp", s.name)).collect();
        expected.push("ArmLoop.ssp".into());
        expected.sort();
        assert_eq!(names(&out), expected, "no partial file left");
        let mut zip = zip::ZipArchive::new(std::fs::File::open(out.join("ArmLoop_case2_jacobi.ssp")).unwrap()).unwrap();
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
        let mut ssv = String::new();
        std::io::Read::read_to_string(&mut zip.by_name("resources/case2_jacobi/controller.ssv").unwrap(), &mut ssv)
            .unwrap();
        assert!(ssv.contains("name=\"case2_jacobi\"") && ssv.contains("<ssv:Parameter name=\"input_delay\">"), "{ssv}");
    }
}
