//! The packager as a user installs it: `package --help`, its usage errors, the refusal to
//! overwrite another robot's FMUs of the same name, and (slow tier) `cargo install --path .` of it,
//! run from an empty folder with no cargo on the PATH and no source tree to build from.

mod host;

use host::{models::Model, Pair, OK};
use sha2::{Digest, Sha256};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const PACKAGER: &str = env!("CARGO_BIN_EXE_package");
const CHECKOUT: &str = env!("CARGO_MANIFEST_DIR");

/// A new, empty folder of this test's own under the system's temporary folder.
fn scratch(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ftc-fmu-{test}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The files under `dir`, in its subfolders too.
fn files(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            found.extend(files(&path));
        } else {
            found.push(path);
        }
    }
    found
}

fn prismatic() -> PathBuf {
    Path::new(CHECKOUT).join("tests/urdf/pitfalls/prismatic.urdf")
}

fn text(out: &Output) -> String {
    format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr))
}

#[test]
fn help_says_what_every_option_does_and_exits_0() {
    let out = Command::new(PACKAGER).arg("--help").output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", text(&out));
    let help = String::from_utf8(out.stdout).unwrap();
    for option in ["--urdf FILE", "--name NAME", "--base LINK", "--tip LINK", "--check", "--out DIR", "--help"] {
        assert!(help.contains(&format!("\n  {option} ")), "{option} has its line in:\n{help}");
    }
    assert!(help.contains("current folder"), "the default output folder outside the checkout:\n{help}");
}

#[test]
fn a_wrong_command_line_exits_2_with_the_usage() {
    for args in [&["--bogus"][..], &["--out"], &["--check"], &["--urdf", "a.urdf", "--urdf", "b.urdf"]] {
        let out = Command::new(PACKAGER).args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", text(&out));
        assert!(
            String::from_utf8_lossy(&out.stderr).contains("usage: package [--out DIR]"),
            "{args:?}: {}",
            text(&out)
        );
    }
}

/// What a packager records of a URDF at another path than the test's.
const ELSEWHERE: &str = "sha256:0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef";

/// An FMU of another robot as an earlier run wrote it, holding only what the refusal reads: its
/// arm.ini, its URDF (the test's with another mass) and, when given, what it recorded of the URDF
/// it was packaged from.
fn earlier_fmu(path: &Path, file: &str, source: Option<&str>) -> Vec<u8> {
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let options = zip::write::SimpleFileOptions::default();
    zip.start_file("resources/arm.ini", options).unwrap();
    write!(zip, "name=Prism\nfile={file}\nbase=base\ntip=l2\n").unwrap();
    let urdf = std::fs::read_to_string(prismatic()).unwrap();
    assert!(urdf.contains("<mass value=\"1.5\"/>"));
    zip.start_file("resources/arm.urdf", options).unwrap();
    zip.write_all(urdf.replace("<mass value=\"1.5\"/>", "<mass value=\"1.6\"/>").as_bytes()).unwrap();
    if let Some(source) = source {
        zip.start_file("resources/arm.source", options).unwrap();
        zip.write_all(source.as_bytes()).unwrap();
    }
    let bytes = zip.finish().unwrap().into_inner();
    std::fs::write(path, &bytes).unwrap();
    bytes
}

#[test]
fn an_fmu_of_another_urdf_file_under_the_same_name_is_refused_naming_both() {
    let dir = scratch("collision");
    let urdf = prismatic().canonicalize().unwrap();
    // Other URDF text from a file of the same name in another folder (recorded as a digest, or as
    // the path by earlier packagers), or from another file name in an FMU of a packager that did
    // not record the path yet: another robot.
    for (fmu, file, source, named) in [
        (
            "fmu/PrismController.fmu",
            "prismatic.urdf",
            Some(ELSEWHERE),
            "another file named prismatic.urdf (in another folder)",
        ),
        ("fmu/PrismController.fmu", "prismatic.urdf", Some("/elsewhere/prismatic.urdf"), "/elsewhere/prismatic.urdf"),
        ("fmu3/PrismPlant.fmu", "ur5_gripper.urdf", None, "ur5_gripper.urdf"),
    ] {
        let path = dir.join(fmu);
        let before = earlier_fmu(&path, file, source);
        // Refused before any library is built (no cargo runs): quick.
        let out = Command::new(PACKAGER)
            .args(["--urdf".as_ref(), urdf.as_os_str(), "--name".as_ref(), "Prism".as_ref()])
            .arg("--out")
            .arg(&dir)
            .output()
            .unwrap();
        let said = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{}", text(&out));
        for part in [named, &urdf.display().to_string(), &path.display().to_string(), "--name"] {
            assert!(said.contains(part), "{part} in: {said}");
        }
        assert_eq!(std::fs::read(&path).unwrap(), before, "{fmu} is left as it was");
        assert_eq!(files(&dir), vec![path.clone()], "nothing else is written");
        std::fs::remove_file(&path).unwrap();
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The PATH without its folders that hold a cargo.
fn path_without_cargo() -> std::ffi::OsString {
    let path = std::env::var_os("PATH").unwrap_or_default();
    std::env::join_paths(std::env::split_paths(&path).filter(|dir| !dir.join("cargo").exists())).unwrap()
}

fn entry(fmu: &Path, name: &str) -> Vec<u8> {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut bytes = Vec::new();
    zip.by_name(name).unwrap_or_else(|e| panic!("{name} in {}: {e}", fmu.display())).read_to_end(&mut bytes).unwrap();
    bytes
}

/// The names of the files in the archive `fmu`.
fn entries(fmu: &Path) -> Vec<String> {
    let zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    zip.file_names().map(str::to_string).collect()
}

/// Instantiates the FMU `fmu` through the library, as a host does: unpacked into `dir`, with its
/// own modelDescription.xml and resources, and takes a step.
fn instantiate(fmu: &Path, dir: &Path) {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    zip.extract(dir).unwrap();
    let model = Model::unpacked(dir);
    let f = Pair { version: model.versions[0], model }.ready("installed");
    assert_eq!(f.step(0.0, 1e-3), OK, "{} steps: {:?}", fmu.display(), f.messages());
}

#[test]
#[cfg_attr(not(feature = "slow-tests"), ignore = "slow tier: cargo test --features slow-tests")]
fn the_installed_packager_runs_from_any_folder_without_cargo_or_the_source_tree() {
    let dir = scratch("install");
    let root = dir.join("root");
    // The checkout's own target folder: the install is the release build that `cargo run
    // --release --bin package` makes too, so the tiers build it once between them.
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let install = Command::new(cargo)
        .args(["install", "--locked", "--quiet", "--path", CHECKOUT, "--root"])
        .arg(&root)
        .env("CARGO_TARGET_DIR", Path::new(CHECKOUT).join("target"))
        .output()
        .unwrap();
    assert!(install.status.success(), "cargo install: {}", text(&install));
    let packager = root.join("bin/package");
    // An empty folder elsewhere, a PATH without cargo, no variable of cargo's.
    let empty = dir.join("empty");
    std::fs::create_dir(&empty).unwrap();
    let run = |args: &[&std::ffi::OsStr]| {
        Command::new(&packager)
            .args(args)
            .current_dir(&empty)
            .env_clear()
            .env("PATH", path_without_cargo())
            .output()
            .unwrap()
    };
    let help = run(&["--help".as_ref()]);
    assert_eq!(help.status.code(), Some(0), "{}", text(&help));

    let urdf = prismatic().canonicalize().unwrap();
    let out = dir.join("out");
    let package = |urdf: &Path| {
        run(&[
            "--urdf".as_ref(),
            urdf.as_os_str(),
            "--name".as_ref(),
            "Prism".as_ref(),
            "--out".as_ref(),
            out.as_os_str(),
        ])
    };
    let packaged = package(&urdf);
    assert!(packaged.status.success(), "{}", text(&packaged));
    assert!(text(&packaged).contains("win64 SKIPPED"), "the platform it does not carry is named: {}", text(&packaged));
    assert_eq!(files(&empty), Vec::<PathBuf>::new(), "with --out nothing goes to the current folder");
    for (folder, binary) in
        [("fmu", "binaries/linux64"), ("fmu3", "binaries/x86_64-linux"), ("fmu3/scalars", "binaries/x86_64-linux")]
    {
        for model in ["PrismController", "PrismPlant"] {
            let fmu = out.join(folder).join(format!("{model}.fmu"));
            let library = entry(&fmu, &format!("{binary}/{model}.so"));
            assert!(library.starts_with(b"\x7fELF"), "{}: an ELF library", fmu.display());
            assert!(library.windows(15).any(|w| w == b"fmi2Instantiate"), "{}: the FMI functions", fmu.display());
            assert_eq!(entry(&fmu, "resources/arm.urdf"), std::fs::read(&urdf).unwrap());
            // A digest of the path: the FMU does not tell where the packager's user keeps files.
            let digest: String =
                Sha256::digest(urdf.as_os_str().as_encoded_bytes()).iter().map(|b| format!("{b:02x}")).collect();
            assert_eq!(entry(&fmu, "resources/arm.source"), format!("sha256:{digest}").into_bytes());
            let folder_name = urdf.parent().unwrap().to_str().unwrap().as_bytes();
            for name in entries(&fmu) {
                assert!(
                    !entry(&fmu, &name).windows(folder_name.len()).any(|w| w == folder_name),
                    "{name} names the URDF's folder"
                );
            }
        }
    }
    for (k, folder) in ["fmu", "fmu3", "fmu3/scalars"].into_iter().enumerate() {
        for model in ["PrismController", "PrismPlant"] {
            instantiate(&out.join(folder).join(format!("{model}.fmu")), &dir.join(format!("unpacked-{k}-{model}")));
        }
    }

    // The same file again replaces its FMUs, and so does a copy of it elsewhere; a file of the same
    // name elsewhere with other text is refused.
    let again = package(&urdf);
    assert!(again.status.success(), "{}", text(&again));
    let copy = |folder: &str, text: &str| {
        std::fs::create_dir(dir.join(folder)).unwrap();
        std::fs::write(dir.join(folder).join("prismatic.urdf"), text).unwrap();
        dir.join(folder).join("prismatic.urdf").canonicalize().unwrap()
    };
    let original = std::fs::read_to_string(&urdf).unwrap();
    let copied = package(&copy("copied", &original));
    assert!(copied.status.success(), "{}", text(&copied));
    let other = copy("elsewhere", &original.replace("<mass value=\"1.5\"/>", "<mass value=\"1.6\"/>"));
    let refused = package(&other);
    assert_eq!(refused.status.code(), Some(1), "{}", text(&refused));
    // The FMUs hold a digest of the copy's path, not the path: the message names its file and
    // says it lay elsewhere.
    let said = String::from_utf8_lossy(&refused.stderr);
    assert!(
        said.contains("another file named prismatic.urdf (in another folder)")
            && said.contains(&*other.to_string_lossy())
            && said.contains("--name"),
        "{said}"
    );

    // Without --out, outside the checkout: the current folder.
    let here = run(&["--urdf".as_ref(), urdf.as_os_str(), "--name".as_ref(), "Prism".as_ref()]);
    assert!(here.status.success(), "{}", text(&here));
    assert!(
        empty.join("fmu/PrismPlant.fmu").is_file() && empty.join("fmu3/PrismPlant.fmu").is_file(),
        "{}",
        text(&here)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
