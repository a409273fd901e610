//! `cargo run --release --bin package`: writes an FMU per model of the registry
//! (ftc_fmu::models::registry::MODELS) and FMI version: target/fmu/ArmController.fmu,
//! target/fmu/ArmPlant.fmu and target/fmu/ArmClosedLoop.fmu (FMI 2.0), the same names under
//! target/fmu3/ (FMI 3.0, per-joint signals as arrays) and target/fmu3/scalars/ (FMI 3.0, every
//! element a scalar, for hosts that read no arrays), and the benchmarks' PassThrough.fmu under
//! target/fmu/bench/. Each holds
//! its modelDescription.xml, the shared library under binaries/linux64/<modelIdentifier>.so and,
//! cross-built with MinGW, binaries/win64/<modelIdentifier>.dll (FMI 3.0: x86_64-linux,
//! x86_64-windows), and documentation/; the controller also carries the tuning presets under
//! resources/presets/. Then the closed loop of the controller and the plant as SSP 1.0 systems,
//! target/ssp/ArmLoop.ssp and one target/ssp/ArmLoop_<set>.ssp per parameter set (see ssp.rs).
//! With --urdf, a robot's three FMUs and its <NAME>Loop SSPs instead (see robot.rs).
//!
//! linux64 is always built. win64 is built when its toolchain is there (the Rust target
//! x86_64-pc-windows-gnu and MinGW's x86_64-w64-mingw32-gcc; scripts/setup.sh installs both);
//! without it the packager says which part is missing and packs linux64 alone, and a failed win64
//! build with the toolchain present is an error.
//!
//! That is the packager started from the build tree. Installed (`cargo install --path .`), it packs
//! the library it carries instead and needs neither cargo nor the source (library.rs). `--out DIR`
//! takes the place of target/ (DIR/fmu, DIR/fmu3, DIR/ssp); without it the packager writes to the
//! checkout's target/ when started inside the checkout, else to the current folder.

mod documentation;
mod fmu;
mod library;
mod output;
mod robot;
mod ssp;

use documentation::Page;
use fmu::{Archive, Binary, Edition};
use ftc_fmu::models::entry::ModelEntry;
use ftc_fmu::models::registry::MODELS;
use ftc_fmu::models::robot::RobotSpec;
use ftc_fmu::urdf::Ends;
use output::Out;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Where the SSPs go under the output folder.
const SSP_FOLDER: &str = "ssp";

const WIN64_TARGET: &str = "x86_64-pc-windows-gnu";
const MINGW_GCC: &str = "x86_64-w64-mingw32-gcc";

/// `cargo build --lib` of the FMU library, in the profile of this binary (release for
/// `cargo run --release`), for the host or for `target`.
fn cargo_build(release: bool, target: Option<&str>, env: &[(&str, String)]) -> std::io::Result<bool> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut build = std::process::Command::new(cargo);
    build.args(["build", "--lib", "--manifest-path", concat!(env!("CARGO_MANIFEST_DIR"), "/Cargo.toml")]);
    if release {
        build.arg("--release");
    }
    if let Some(target) = target {
        build.args(["--target", target]);
    }
    // From the project's folder, where cargo finds .cargo/config.toml, whatever the caller's.
    build.current_dir(env!("CARGO_MANIFEST_DIR")).envs(env.iter().map(|(k, v)| (k, v)));
    Ok(build.status()?.success())
}

/// What the win64 cross-build needs beyond cargo's defaults, or why it cannot be done here.
fn win64_toolchain() -> Result<Vec<(&'static str, String)>, String> {
    let install = "scripts/setup.sh installs both";
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let libdir = std::process::Command::new(&rustc)
        .args(["--print", "target-libdir", "--target", WIN64_TARGET])
        .output()
        .map_err(|e| format!("cannot run {rustc}: {e}"))?;
    let libdir = PathBuf::from(String::from_utf8_lossy(&libdir.stdout).trim());
    let has_std = std::fs::read_dir(&libdir)
        .map(|entries| entries.flatten().any(|e| e.file_name().to_string_lossy().starts_with("libstd-")))
        .unwrap_or(false);
    if !has_std {
        return Err(format!(
            "the Rust target {WIN64_TARGET} is not installed (`rustup target add {WIN64_TARGET}`; {install})"
        ));
    }
    let include = match std::process::Command::new(MINGW_GCC).arg("-print-file-name=include").output() {
        Ok(out) if out.status.success() => PathBuf::from(String::from_utf8_lossy(&out.stdout).trim()),
        Ok(out) => {
            return Err(format!(
                "{MINGW_GCC} -print-file-name=include failed: {}",
                String::from_utf8_lossy(&out.stderr).trim()
            ))
        }
        Err(e) => {
            return Err(format!(
            "the MinGW linker {MINGW_GCC} is missing ({e}; Debian: `apt-get install gcc-mingw-w64-x86-64`; {install})"
        ))
        }
    };
    // bindgen in fmi-sys parses the FMI headers for the target with libclang, which does not
    // find MinGW's compiler headers (mm_malloc.h) by itself.
    if !include.join("mm_malloc.h").is_file() {
        return Err(format!("{MINGW_GCC} names no include directory with mm_malloc.h (it answered {include:?})"));
    }
    let mut clang_args = format!("-I{}", include.display());
    if let Ok(extra) = std::env::var("BINDGEN_EXTRA_CLANG_ARGS_x86_64_pc_windows_gnu") {
        clang_args = format!("{extra} {clang_args}");
    }
    let linker = Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts").join("win64-gcc");
    Ok(vec![
        ("BINDGEN_EXTRA_CLANG_ARGS_x86_64_pc_windows_gnu", clang_args),
        // The export-trimming linker of .cargo/config.toml, named outright (see scripts/win64-gcc).
        ("CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER", linker.display().to_string()),
    ])
}

/// What the command line asks for: the paper's FMUs, or a robot's from a URDF.
struct Arguments {
    urdf: Option<PathBuf>,
    name: Option<String>,
    base: Option<String>,
    tip: Option<String>,
    /// Read the URDF and say what chain it gives, write nothing.
    check: bool,
    /// The folder that gets fmu/, fmu3/ (with fmu3/scalars/) and ssp/.
    out: Option<PathBuf>,
    help: bool,
}

const USAGE: &str =
    "usage: package [--out DIR] [--urdf FILE [--name NAME] [--base LINK] [--tip LINK] [--check]] | --help";

const HELP: &str = "\
Writes FMI 2.0 and FMI 3.0 co-simulation FMUs of the paper's fault-tolerant arm controller, or of a robot's
from its URDF.

  (no --urdf)    the paper's ArmController, ArmPlant and ArmClosedLoop into DIR/fmu/ (FMI 2.0),
                 DIR/fmu3/ (FMI 3.0, arrays) and DIR/fmu3/scalars/ (FMI 3.0, scalars only), and their
                 closed loop as SSP systems in DIR/ssp/ (ArmLoop.ssp)
  --urdf FILE    the robot of FILE as NAMEController.fmu, NAMEPlant.fmu and NAMEClosedLoop.fmu into
                 DIR/fmu/, DIR/fmu3/ and DIR/fmu3/scalars/, and its loop as NAMELoop.ssp (and NAMELoop_<case>.ssp) in DIR/ssp/;
                 an FMU there of another robot (other URDF text from another file, or another chain)
                 is not overwritten
  --name NAME    the FMUs' name; default: the URDF's robot name, capitalised
  --base LINK    the chain's first link; default: the URDF's root
  --tip LINK     the chain's last link; default: the leaf reached through the most movable joints
  --check        read FILE and print the chain it gives and the reader's notes; write nothing
  --out DIR      where to write; default: the checkout's target/ when started inside the source tree
                 the packager was built from, else the current folder
  --help         this text

Started from the build tree (cargo run --release --bin package), the packager builds the FMU library
with cargo, for linux64 and, with the MinGW toolchain (scripts/setup.sh), win64. Installed
(cargo install --path .), it packs the linux64 library it carries and needs no cargo or source tree.
Exit status: 0 done, 1 refused or failed (the message says why), 2 a wrong command line.";

/// A command line that is not one [`arguments`] understands (exit status 2, with the usage).
struct Usage(String);

fn arguments(args: impl IntoIterator<Item = std::ffi::OsString>) -> Result<Arguments, Usage> {
    let mut parsed = Arguments { urdf: None, name: None, base: None, tip: None, check: false, out: None, help: false };
    let mut args = args.into_iter();
    while let Some(arg) = args.next() {
        let Some(flag) = arg.to_str() else { return Err(Usage(format!("unknown argument {arg:?}"))) };
        let mut value = |flag: &str| args.next().ok_or_else(|| Usage(format!("{flag} needs a value")));
        match flag {
            // The URDF's and the output folder's paths may be any the system allows; link and
            // FMU names are text.
            "--urdf" | "--out" => {
                let path = PathBuf::from(value(flag)?);
                // An empty path would be the current folder without saying so.
                if path.as_os_str().is_empty() {
                    let what = if flag == "--out" { "folder (--out . is the current one)" } else { "file" };
                    return Err(Usage(format!("{flag} \"\" names no {what}")));
                }
                let slot = if flag == "--urdf" { &mut parsed.urdf } else { &mut parsed.out };
                if slot.replace(path).is_some() {
                    return Err(Usage(format!("{flag} is given twice")));
                }
            }
            "--check" => parsed.check = true,
            "--help" | "-h" => parsed.help = true,
            "--name" | "--base" | "--tip" => {
                let text = value(flag)?.into_string().map_err(|v| Usage(format!("{flag} {v:?} is not UTF-8 text")))?;
                let slot = match flag {
                    "--name" => &mut parsed.name,
                    "--base" => &mut parsed.base,
                    _ => &mut parsed.tip,
                };
                if slot.replace(text).is_some() {
                    return Err(Usage(format!("{flag} is given twice")));
                }
            }
            other => return Err(Usage(format!("unknown argument {other:?}"))),
        }
    }
    if parsed.urdf.is_none() && (parsed.name.is_some() || parsed.base.is_some() || parsed.tip.is_some() || parsed.check)
    {
        return Err(Usage("--name, --base, --tip and --check go with --urdf FILE".into()));
    }
    Ok(parsed)
}

fn main() {
    let args = match arguments(std::env::args_os().skip(1)) {
        Ok(args) => args,
        Err(Usage(why)) => {
            eprintln!("package: {why}; {USAGE}\n(package --help says what each option does)");
            std::process::exit(2);
        }
    };
    if args.help {
        println!("{USAGE}\n\n{HELP}");
        return;
    }
    if let Err(e) = run(args) {
        eprintln!("package: {e}");
        std::process::exit(1);
    }
}

/// The FMU library for each platform this run packs, and the platforms line of the documentation.
fn libraries() -> Result<(Vec<Binary>, Vec<String>), Box<dyn std::error::Error>> {
    let Some(profile_dir) = library::build_tree() else {
        let (binary, skipped) = library::embedded()?;
        let platforms = vec![binary.platform.to_string(), skipped];
        return Ok((vec![binary], platforms));
    };
    // Cargo builds the cdylib only when asked for the library itself; do so, in the same profile
    // directory as this binary.
    let release = profile_dir.ends_with("release");
    match cargo_build(release, None, &[]) {
        Ok(true) => {}
        Ok(false) => return Err("building the FMU library failed".into()),
        // A build tree without cargo on the PATH: the library built with this packager.
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            eprintln!("package: cargo is not there ({e}): packing the library this packager carries");
            let (binary, skipped) = library::embedded()?;
            let platforms = vec![binary.platform.to_string(), skipped];
            return Ok((vec![binary], platforms));
        }
        Err(e) => return Err(format!("cannot run cargo to build the FMU library: {e}").into()),
    }
    let read = |path: PathBuf| std::fs::read(&path).map_err(|e| format!("cannot read {}: {e}", path.display()));
    let mut binaries =
        vec![Binary { platform: "linux64", extension: "so", library: read(profile_dir.join("libftc_fmu.so"))?.into() }];
    let mut platforms = vec!["linux64".to_string()];
    match win64_toolchain() {
        Ok(env) => {
            if !cargo_build(release, Some(WIN64_TARGET), &env)? {
                return Err(format!("building the win64 FMU library (cargo build --lib --target {WIN64_TARGET}) failed, with its toolchain present").into());
            }
            let profile = profile_dir.file_name().ok_or("no profile directory")?;
            let target_dir = profile_dir.parent().ok_or("no target directory")?;
            let library = read(target_dir.join(WIN64_TARGET).join(profile).join("ftc_fmu.dll"))?;
            binaries.push(Binary { platform: "win64", extension: "dll", library: library.into() });
            platforms.push("win64".into());
        }
        Err(why) => {
            eprintln!("package: SKIPPING win64 (binaries/win64/*.dll): {why}");
            platforms.push(format!("win64 SKIPPED: {why}"));
        }
    }
    Ok((binaries, platforms))
}

/// Every entry of MODELS in each of its editions, with the folder under the output folder its
/// archive goes to (PassThrough's fmu/bench/).
fn paper_editions() -> impl Iterator<Item = (&'static ModelEntry, Edition, String)> {
    MODELS.iter().copied().flat_map(|entry| {
        entry.versions.iter().flat_map(|&version| Edition::of(version)).map(move |&edition| {
            let folder = match entry.folder {
                "" => edition.folder().to_string(),
                folder => format!("{}/{folder}", edition.folder()),
            };
            (entry, edition, folder)
        })
    })
}

/// The paper's FMUs, in the order of [`paper_editions`].
fn paper_fmus(binaries: &[Binary], platforms: &[String]) -> Result<Vec<Archive>, Box<dyn std::error::Error>> {
    let mut fmus = Vec::new();
    for (entry, edition, folder) in paper_editions() {
        let d = (entry.description)();
        let page = Page { overview: entry.overview, sections: String::new(), platforms };
        let bytes = fmu::archive(edition, d, &page, binaries, &(entry.resources)())?;
        fmus.push(Archive { folder, name: fmu::file_name(d), bytes });
    }
    Ok(fmus)
}

fn run(args: Arguments) -> Result<(), Box<dyn std::error::Error>> {
    // A robot's URDF is checked before anything is built: a refused file writes no FMU.
    let spec = match &args.urdf {
        Some(path) => Some(RobotSpec::from_file(
            path,
            args.name.as_deref(),
            Ends { base: args.base.as_deref(), tip: args.tip.as_deref() },
        )?),
        None => None,
    };
    if let (true, Some(spec)) = (args.check, &spec) {
        print!("{}", robot::describe(spec));
        return Ok(());
    }
    let out = Out::new(match args.out {
        Some(dir) => dir,
        None if library::inside_checkout() => Path::new(library::CHECKOUT).join("target"),
        None => std::env::current_dir()?,
    })?;
    let robot = match (spec, &args.urdf) {
        (Some(spec), Some(urdf)) => Some((robot::Source::of(urdf)?, spec)),
        _ => None,
    };
    let system = robot.as_ref().map_or_else(ssp::Loop::paper, |(_, spec)| robot::system(spec));
    // So is what the run would write over: nothing but regular files at its names, and no
    // FMU of another robot under the same name, before the libraries are built.
    let mut names: Vec<(String, String)> = match &robot {
        Some((_, spec)) => robot::targets(spec).into_iter().map(|(folder, name)| (folder.to_string(), name)).collect(),
        None => paper_editions().map(|(entry, _, folder)| (folder, fmu::file_name((entry.description)()))).collect(),
    };
    names.extend(ssp::names(&system)?.into_iter().map(|name| (SSP_FOLDER.to_string(), name)));
    names.push((SSP_FOLDER.to_string(), output::record_name(&system.name)));
    for (folder, name) in &names {
        out.folder(folder)?.check(name)?;
    }
    if let Some((source, spec)) = &robot {
        robot::refuse_overwriting(spec, source, &out)?;
    }
    // Every folder, made and tried now: one the packager may not write into fails the run here.
    let mut folders = BTreeMap::new();
    for (folder, _) in &names {
        if !folders.contains_key(folder) {
            folders.insert(folder.clone(), out.make(folder)?);
        }
    }
    let (binaries, platforms) = libraries()?;
    let fmus = match &robot {
        Some((source, spec)) => {
            print!("{}", robot::describe(spec));
            robot::fmus(spec, source, &binaries, &platforms)?
        }
        None => paper_fmus(&binaries, &platforms)?,
    };
    // The loop's archives carry the FMI 2.0 controller and plant of this run.
    let fmi2 = |d: &ftc_fmu::fmu::description::ModelDescription| {
        let name = fmu::file_name(d);
        let found = fmus.iter().find(|fmu| fmu.folder == Edition::Fmi2.folder() && fmu.name == name);
        found.map(|fmu| fmu.bytes.as_slice()).ok_or_else(|| format!("this run writes no FMI 2.0 {name}"))
    };
    let ssp_folder = &folders[SSP_FOLDER];
    let archives = ssp::archives(&system, fmi2(system.controller)?, fmi2(system.plant)?).map_err(|e| {
        format!("could not write the SSP {}: {e}", ssp_folder.path().join(format!("{}.ssp", system.name)).display())
    })?;
    // Everything is written to temporary files first: a run that fails before the end replaces
    // nothing.
    let mut staged = Vec::new();
    for fmu in &fmus {
        staged.push(folders[&fmu.folder].stage(&fmu.name, &fmu.bytes)?);
    }
    let mut staged_archives = Vec::new();
    for (name, bytes) in &archives {
        staged_archives.push(ssp_folder.stage(name, bytes)?);
    }
    // Another packager may have written a robot's FMU under the name meanwhile.
    if let Some((source, spec)) = &robot {
        robot::refuse_overwriting(spec, source, &out)?;
    }
    for file in staged {
        println!("wrote {}", file.commit()?.display());
    }
    for path in ssp_folder.replace_set(&system.name, staged_archives)? {
        println!("wrote {}", path.display());
    }
    println!("platforms: {}", platforms.join("; "));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(args: &[&str]) -> Result<Arguments, String> {
        arguments(args.iter().map(std::ffi::OsString::from)).map_err(|Usage(why)| why)
    }

    #[test]
    fn every_option_is_in_the_help_and_the_usage() {
        for option in ["--urdf", "--name", "--base", "--tip", "--check", "--out", "--help"] {
            assert!(HELP.contains(&format!("  {option} ")), "{option} in the help");
            assert!(USAGE.contains(option), "{option} in the usage");
        }
    }

    #[test]
    fn the_command_line_is_read_as_before_and_with_out() {
        let a = parse(&["--urdf", "r.urdf", "--tip", "t", "--base", "b", "--name", "N", "--out", "o"]).unwrap();
        assert_eq!(
            (a.urdf, a.tip, a.base, a.name, a.out, a.check, a.help),
            (
                Some("r.urdf".into()),
                Some("t".into()),
                Some("b".into()),
                Some("N".into()),
                Some("o".into()),
                false,
                false
            )
        );
        assert!(parse(&[]).unwrap().urdf.is_none());
        assert!(parse(&["--out", "o"]).unwrap().out.is_some());
        assert!(parse(&["--help"]).unwrap().help);
        for (args, why) in [
            (&["--bogus"][..], "unknown argument \"--bogus\""),
            (&["--out"], "--out needs a value"),
            (&["--out", "a", "--out", "b"], "--out is given twice"),
            (&["--check"], "go with --urdf FILE"),
            (&["--out", ""], "--out \"\" names no folder (--out . is the current one)"),
            (&["--urdf", ""], "--urdf \"\" names no file"),
        ] {
            assert!(parse(args).err().is_some_and(|e| e.contains(why)), "{args:?}");
        }
    }
}
