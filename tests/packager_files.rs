//! The packager's own files (issue 23 items 2–7, issue 25 item 7), run as a user runs it: it
//! writes only regular files of its own inside `--out`, never through a symbolic link or into a
//! FIFO; through a temporary file and a rename, so that a run that dies, or runs beside another,
//! leaves every earlier FMU and SSP whole; it removes only archives it wrote for that robot; a bad
//! `--out` is refused naming it and the fix; and a robot's FMUs are replaced by the same robot
//! (the same URDF text and chain, from any copy of the file) but not by another.
//!
//! Refusals come before any library is built, so those tests run the packager cargo built for
//! the tests. Full runs (slow tier) run a copy of target/release/package outside the build tree,
//! which packs the library it carries, as an installed packager does.

use std::collections::BTreeMap;
use std::io::Read;
use std::os::unix::fs::{symlink, PermissionsExt};
use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::sync::{mpsc, OnceLock};
use std::time::Duration;

const PACKAGER: &str = env!("CARGO_BIN_EXE_package");
const CHECKOUT: &str = env!("CARGO_MANIFEST_DIR");
/// Refusals are immediate; a packager still running after this hangs.
const REFUSAL: Duration = Duration::from_secs(60);
const FULL_RUN: Duration = Duration::from_secs(600);

/// A new, empty folder of this test's own, on the file system of the build tree (so that the
/// packager's copy can be a hard link).
fn scratch(test: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("packager_files-{test}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn prismatic() -> PathBuf {
    Path::new(CHECKOUT).join("tests/urdf/pitfalls/prismatic.urdf")
}

/// The same robot with another mass: another robot under the same name.
fn edited(urdf: &Path) -> String {
    let text = std::fs::read_to_string(urdf).unwrap();
    assert!(text.contains("<mass value=\"1.5\"/>"));
    text.replace("<mass value=\"1.5\"/>", "<mass value=\"1.6\"/>")
}

fn text(out: &Output) -> String {
    format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr))
}

/// Runs `command` to its end, or kills it after `limit` and fails the test: a packager that hangs
/// (on a FIFO, say) fails its test instead of hanging the suite.
fn finish(command: &mut Command, limit: Duration) -> Output {
    let child = command.stdin(Stdio::null()).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
    let pid = child.id();
    let (done, result) = mpsc::channel();
    std::thread::spawn(move || done.send(child.wait_with_output()));
    match result.recv_timeout(limit) {
        Ok(output) => output.unwrap(),
        Err(_) => {
            let _ = Command::new("kill").args(["-KILL", &pid.to_string()]).status();
            panic!("{command:?} still ran after {limit:?} (killed)");
        }
    }
}

/// `package --urdf urdf --name name --out out` through `packager`.
fn robot_command(packager: &Path, urdf: &Path, name: &str, out: &Path) -> Command {
    let mut command = Command::new(packager);
    command.arg("--urdf").arg(urdf).args(["--name", name]).arg("--out").arg(out);
    command
}

/// Runs the packager with `args`, expects it to refuse (exit 1) and returns what it said.
fn refusal(command: &mut Command) -> String {
    let out = finish(command, REFUSAL);
    assert_eq!(out.status.code(), Some(1), "{command:?} refuses: {}", text(&out));
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn assert_says(said: &str, parts: &[&str]) {
    for part in parts {
        assert!(said.contains(part), "{part:?} in: {said}");
    }
}

/// Every regular file under `dir`, links not followed, with its bytes, by its path under `dir`.
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut found = BTreeMap::new();
    let mut folders = vec![dir.to_path_buf()];
    while let Some(folder) = folders.pop() {
        for entry in std::fs::read_dir(&folder).unwrap() {
            let path = entry.unwrap().path();
            let kind = std::fs::symlink_metadata(&path).unwrap().file_type();
            if kind.is_dir() {
                folders.push(path);
            } else if kind.is_file() {
                found.insert(path.strip_prefix(dir).unwrap().to_path_buf(), std::fs::read(&path).unwrap());
            }
        }
    }
    found
}

/// The files of `snapshot` whose name says they are temporary (a packager's `.partial` files).
fn temporaries(snapshot: &BTreeMap<PathBuf, Vec<u8>>) -> Vec<&PathBuf> {
    snapshot.keys().filter(|p| p.to_string_lossy().ends_with(".partial")).collect()
}

fn is_link(path: &Path) -> bool {
    std::fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink())
}

fn mkfifo(path: &Path) {
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    let made = Command::new("mkfifo").arg(path).status().unwrap();
    assert!(made.success(), "mkfifo {}", path.display());
}

/// Every entry of the archive at `path` reads whole (the zip reader checks each CRC-32).
fn assert_whole(path: &Path) {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(path).unwrap())
        .unwrap_or_else(|e| panic!("{} is a zip: {e}", path.display()));
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i).unwrap();
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).unwrap_or_else(|e| panic!("{} in {}: {e}", entry.name(), path.display()));
    }
}

/// The names of a robot's nine FMUs under `out`.
fn robot_fmus(name: &str) -> Vec<String> {
    let mut names = Vec::new();
    for folder in ["fmu", "fmu3", "fmu3/scalars"] {
        for role in ["Controller", "Plant", "ClosedLoop"] {
            names.push(format!("{folder}/{name}{role}.fmu"));
        }
    }
    names
}

fn entry(fmu: &Path, name: &str) -> Vec<u8> {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut bytes = Vec::new();
    zip.by_name(name).unwrap_or_else(|e| panic!("{name} in {}: {e}", fmu.display())).read_to_end(&mut bytes).unwrap();
    bytes
}

#[test]
fn a_link_at_a_name_the_packager_writes_is_refused_and_nothing_goes_through_it() {
    let dir = scratch("links");
    let (out, elsewhere) = (dir.join("out"), dir.join("elsewhere"));
    std::fs::create_dir_all(&elsewhere).unwrap();
    for name in
        ["fmu/PrismController.fmu", "fmu3/scalars/PrismPlant.fmu", "ssp/PrismLoop.ssp", "ssp/PrismLoop_case2.ssp"]
    {
        // A dangling link (the packager wrote 1.7 MB to its target), and one to a file of the user's.
        for precious in [None, Some(&b"the user's file"[..])] {
            let link = out.join(name);
            let target = elsewhere.join("target");
            if let Some(bytes) = precious {
                std::fs::write(&target, bytes).unwrap();
            }
            std::fs::create_dir_all(link.parent().unwrap()).unwrap();
            symlink(&target, &link).unwrap();
            let said = refusal(&mut robot_command(Path::new(PACKAGER), &prismatic(), "Prism", &out));
            assert_says(&said, &[&link.display().to_string(), "symbolic link", "remove it", "--out"]);
            assert_eq!(std::fs::read(&target).ok().as_deref(), precious, "{name}: nothing is written through the link");
            assert!(is_link(&link), "{name}: the link is left as it was");
            assert_eq!(snapshot(&out), BTreeMap::new(), "{name}: nothing is written");
            std::fs::remove_file(&link).unwrap();
            let _ = std::fs::remove_file(&target);
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_link_or_a_file_where_the_packager_keeps_a_folder_is_refused() {
    let dir = scratch("folders");
    let (out, elsewhere) = (dir.join("out"), dir.join("elsewhere"));
    std::fs::create_dir_all(&elsewhere).unwrap();
    std::fs::create_dir_all(&out).unwrap();
    // fmu/ a link to a folder outside --out: the FMUs went there.
    let link = out.join("fmu");
    symlink(&elsewhere, &link).unwrap();
    let said = refusal(&mut robot_command(Path::new(PACKAGER), &prismatic(), "Prism", &out));
    assert_says(&said, &[&link.display().to_string(), "symbolic link", "--out"]);
    assert_eq!(snapshot(&elsewhere), BTreeMap::new(), "nothing is written through the link");
    std::fs::remove_file(&link).unwrap();
    // fmu3/ a file: "File exists (os error 17)", naming nothing.
    let file = out.join("fmu3");
    std::fs::write(&file, b"notes").unwrap();
    let said = refusal(&mut robot_command(Path::new(PACKAGER), &prismatic(), "Prism", &out));
    assert_says(&said, &[&file.display().to_string(), "a regular file", "--out"]);
    assert_eq!(std::fs::read(&file).unwrap(), b"notes");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_fifo_in_the_way_is_refused_at_once() {
    let dir = scratch("fifo");
    let out = dir.join("out");
    // The check of what the packager would overwrite opened the FMU name and waited for a writer.
    for name in ["fmu/PrismController.fmu", "fmu3/PrismClosedLoop.fmu", "ssp/PrismLoop.ssp", "fmu3/scalars"] {
        let fifo = out.join(name);
        mkfifo(&fifo);
        let said = refusal(&mut robot_command(Path::new(PACKAGER), &prismatic(), "Prism", &out));
        assert_says(&said, &[&fifo.display().to_string(), "a FIFO", "remove it"]);
        std::fs::remove_file(&fifo).unwrap();
    }
    let fifo = dir.join("fifo");
    mkfifo(&fifo);
    let said = refusal(&mut robot_command(Path::new(PACKAGER), &prismatic(), "Prism", &fifo));
    assert_says(&said, &[&fifo.display().to_string(), "a FIFO", "not a folder", "--out"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Whether this test runs as root, who may write into any folder: the file it makes is its own.
fn root() -> bool {
    let probe = scratch("whoami").join("probe");
    std::fs::write(&probe, b"").unwrap();
    let uid = std::os::unix::fs::MetadataExt::uid(&std::fs::metadata(&probe).unwrap());
    std::fs::remove_dir_all(probe.parent().unwrap()).unwrap();
    uid == 0
}

#[test]
fn a_bad_out_is_refused_naming_it_and_the_fix() {
    let dir = scratch("out");
    let package = |out: &Path| robot_command(Path::new(PACKAGER), &prismatic(), "Prism", out);
    // A file: "Not a directory (os error 20)".
    let file = dir.join("a-file");
    std::fs::write(&file, b"notes").unwrap();
    let said = refusal(&mut package(&file));
    assert_says(&said, &[&file.display().to_string(), "a regular file", "not a folder", "--out"]);
    // Below a file.
    let below = file.join("fmus");
    let said = refusal(&mut package(&below));
    assert_says(&said, &[&below.display().to_string(), "--out"]);
    assert_eq!(std::fs::read(&file).unwrap(), b"notes");
    // A dangling link: "File exists (os error 17)".
    let (link, missing) = (dir.join("a-link"), dir.join("missing"));
    symlink(&missing, &link).unwrap();
    let said = refusal(&mut package(&link));
    assert_says(&said, &[&link.display().to_string(), &missing.display().to_string(), "does not exist", "--out"]);
    assert!(!missing.exists() && is_link(&link));
    // A folder the packager may not write into: "Permission denied (os error 13)". Root writes
    // anywhere, so as root the packager runs as nobody.
    let locked = dir.join("locked");
    std::fs::create_dir(&locked).unwrap();
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o555)).unwrap();
    let mut command = package(&locked);
    if root() {
        command.uid(65534).gid(65534);
    }
    let said = refusal(&mut command);
    assert_says(&said, &[&locked.display().to_string(), "Permission denied", "--out"]);
    // `--out ""` wrote into the current folder.
    let here = dir.join("here");
    std::fs::create_dir(&here).unwrap();
    let out = finish(
        Command::new(PACKAGER).arg("--urdf").arg(prismatic()).args(["--name", "Prism", "--out", ""]).current_dir(&here),
        REFUSAL,
    );
    assert_eq!(out.status.code(), Some(2), "a wrong command line: {}", text(&out));
    assert_says(&String::from_utf8_lossy(&out.stderr), &["--out \"\"", "--out ."]);
    assert_eq!(snapshot(&here), BTreeMap::new(), "nothing is written into the current folder");
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o755)).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
}

// --- Full runs (slow tier) ------------------------------------------------------------------

/// A copy of target/release/package (built first, so that it is this checkout's) in a folder of
/// its own: outside the build tree it packs the library it carries and runs no cargo.
fn installed() -> &'static Path {
    static PACKAGER: OnceLock<PathBuf> = OnceLock::new();
    PACKAGER.get_or_init(|| {
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let build = Command::new(cargo)
            .args(["build", "--release", "--quiet", "--bin", "package", "--manifest-path"])
            .arg(Path::new(CHECKOUT).join("Cargo.toml"))
            .env("CARGO_TARGET_DIR", Path::new(CHECKOUT).join("target"))
            .output()
            .unwrap();
        assert!(build.status.success(), "cargo build --release --bin package: {}", text(&build));
        let copy = scratch("installed").join("package");
        let built = Path::new(CHECKOUT).join("target/release/package");
        if std::fs::hard_link(&built, &copy).is_err() {
            std::fs::copy(&built, &copy).unwrap();
        }
        copy
    })
}

fn packaged(command: &mut Command) -> String {
    let out = finish(command, FULL_RUN);
    assert!(out.status.success(), "{command:?}: {}", text(&out));
    text(&out)
}

#[test]
#[cfg_attr(not(feature = "slow-tests"), ignore = "slow tier: cargo test --features slow-tests")]
fn a_run_that_dies_writing_leaves_the_earlier_files_whole_and_the_next_run_cleans_up() {
    let dir = scratch("killed");
    let out = dir.join("out");
    let package = || robot_command(installed(), &prismatic(), "Prism", &out);
    packaged(&mut package());
    let earlier = snapshot(&out);
    // A file-size limit far below an FMU's: the first FMU written hits it. SIGXFSZ kills the
    // packager (as a signal or a full disk would), or, ignored, the write fails with EFBIG.
    for (shell, killed) in
        [("ulimit -f 256 && exec \"$0\" \"$@\"", true), ("trap '' XFSZ; ulimit -f 256 && exec \"$0\" \"$@\"", false)]
    {
        let mut limited = Command::new("sh");
        limited.args(["-c", shell]).arg(installed()).arg("--urdf").arg(prismatic()).args(["--name", "Prism", "--out"]);
        let run = finish(limited.arg(&out), FULL_RUN);
        if killed {
            const SIGXFSZ: i32 = 25;
            assert_eq!(run.status.signal(), Some(SIGXFSZ), "killed by the limit: {}", text(&run));
        } else {
            assert_eq!(run.status.code(), Some(1), "{}", text(&run));
            assert_says(&String::from_utf8_lossy(&run.stderr), &["File too large", "left as it was"]);
        }
        let now = snapshot(&out);
        let kept: BTreeMap<_, _> = now.iter().filter(|(p, _)| !temporaries(&now).contains(p)).collect();
        assert_eq!(kept, earlier.iter().collect(), "every earlier FMU and SSP is whole and as it was");
        if killed {
            assert_eq!(temporaries(&now).len(), 1, "the killed run's torn temporary file: {:?}", now.keys());
        } else {
            // The next run into the folder removes the killed run's temporary file; a run that
            // fails removes its own.
            assert_says(&text(&run), &["removed", ".partial (left by an interrupted run)"]);
            assert_eq!(temporaries(&now), Vec::<&PathBuf>::new());
        }
    }
    // The next run finds the FMUs it wrote (no torn file to refuse) and writes the same again.
    packaged(&mut package());
    assert_eq!(snapshot(&out), earlier);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
#[cfg_attr(not(feature = "slow-tests"), ignore = "slow tier: cargo test --features slow-tests")]
fn two_packagers_at_once_on_one_out_both_write_whole_files() {
    let dir = scratch("concurrent");
    let reference = dir.join("reference");
    packaged(&mut robot_command(installed(), &prismatic(), "Prism", &reference));
    let expected = snapshot(&reference);
    for attempt in 0..4 {
        // Into a new folder, and over the files of an earlier run.
        let out = dir.join(format!("out{}", attempt / 2));
        let runs: Vec<_> = (0..2)
            .map(|_| {
                let mut command = robot_command(installed(), &prismatic(), "Prism", &out);
                let (done, result) = mpsc::channel();
                std::thread::spawn(move || done.send(finish(&mut command, FULL_RUN)));
                result
            })
            .collect();
        for run in runs {
            let run = run.recv().unwrap();
            assert!(run.status.success(), "attempt {attempt}: {}", text(&run));
        }
        assert_eq!(snapshot(&out), expected, "attempt {attempt}: whole files, as one run alone writes them");
        for name in robot_fmus("Prism") {
            assert_whole(&out.join(name));
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
#[cfg_attr(not(feature = "slow-tests"), ignore = "slow tier: cargo test --features slow-tests")]
fn the_archives_of_robots_whose_names_begin_alike_are_kept() {
    let dir = scratch("prefixes");
    let out = dir.join("out");
    // ALoop_case1's archives begin with "ALoop_" as robot A's ALoop_<set>.ssp do, and ArmLoop_x's
    // with "ArmLoop_" as the paper's.
    for name in ["ALoop_case1", "ArmLoop_x"] {
        packaged(&mut robot_command(installed(), &prismatic(), name, &out));
    }
    let theirs = |all: BTreeMap<PathBuf, Vec<u8>>| -> BTreeMap<PathBuf, Vec<u8>> {
        all.into_iter()
            .filter(|(p, _)| p.extension().is_some_and(|e| e == "ssp"))
            .filter(|(p, _)| ["ALoop_case1Loop", "ArmLoop_xLoop"].iter().any(|n| p.to_string_lossy().contains(n)))
            .collect()
    };
    let before = theirs(snapshot(&out));
    assert_eq!(before.len(), 8, "each robot's loop and its three cases: {:?}", before.keys());
    packaged(&mut robot_command(installed(), &prismatic(), "A", &out));
    packaged(Command::new(installed()).arg("--out").arg(&out));
    assert_eq!(theirs(snapshot(&out)), before, "packaging A and the paper's FMUs leaves them");
    for archive in ["ssp/ALoop.ssp", "ssp/ALoop_case1.ssp", "ssp/ArmLoop.ssp", "ssp/ArmLoop_case2_jacobi.ssp"] {
        assert_whole(&out.join(archive));
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
#[cfg_attr(not(feature = "slow-tests"), ignore = "slow tier: cargo test --features slow-tests")]
fn temporary_names_are_the_packagers_own_and_only_its_leftovers_go() {
    let dir = scratch("temporaries");
    let (out, elsewhere) = (dir.join("out"), dir.join("elsewhere"));
    std::fs::create_dir_all(out.join("ssp")).unwrap();
    std::fs::create_dir_all(&elsewhere).unwrap();
    // The name every earlier run wrote its archive to first, a dangling link: 1.7 MB went to its
    // target.
    let old = out.join("ssp/.PrismLoop.ssp.partial");
    symlink(elsewhere.join("archive"), &old).unwrap();
    // Leftovers of the packager's temporary pattern: a regular file of a process that is gone
    // (4194305 is above Linux's largest process id) goes; one of a running process (this test),
    // a link, and a file of the user's stay.
    let gone = out.join("ssp/.PrismLoop_case1.ssp.4194305-0123456789abcdef.partial");
    std::fs::write(&gone, b"torn").unwrap();
    let running = out.join(format!("ssp/.PrismLoop_case2.ssp.{}-0123456789abcdef.partial", std::process::id()));
    std::fs::write(&running, b"being written").unwrap();
    let link = out.join("ssp/.PrismLoop.ssp.4194305-fedcba9876543210.partial");
    symlink(elsewhere.join("leftover"), &link).unwrap();
    let users = out.join("ssp/.notes.partial");
    std::fs::write(&users, b"the user's").unwrap();
    let said = packaged(&mut robot_command(installed(), &prismatic(), "Prism", &out));
    assert_eq!(snapshot(&elsewhere), BTreeMap::new(), "nothing is written through a link");
    assert!(is_link(&old) && is_link(&link), "links are left as they are");
    assert!(!gone.exists(), "the leftover of a process that is gone is removed");
    assert!(said.contains(&gone.display().to_string()), "and the packager says so: {said}");
    assert_eq!(std::fs::read(&running).unwrap(), b"being written");
    assert_eq!(std::fs::read(&users).unwrap(), b"the user's");
    for archive in ["ssp/PrismLoop.ssp", "ssp/PrismLoop_case1.ssp"] {
        assert_whole(&out.join(archive));
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
#[cfg_attr(not(feature = "slow-tests"), ignore = "slow tier: cargo test --features slow-tests")]
fn the_same_urdf_from_another_copy_replaces_its_fmus_and_another_robot_does_not() {
    let dir = scratch("copies");
    let out = dir.join("out");
    let copy = |folder: &str, file: &str, text: &str| {
        let path = dir.join(folder).join(file);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, text).unwrap();
        path.canonicalize().unwrap()
    };
    let original = std::fs::read_to_string(prismatic()).unwrap();
    let first = copy("venv1", "prismatic.urdf", &original);
    packaged(&mut robot_command(installed(), &first, "Prism", &out));
    // The same file in another venv, in a moved folder, under another file name: the same robot.
    for (folder, file) in [("venv2", "prismatic.urdf"), ("moved/deeper", "prismatic.urdf"), ("renamed", "prism.urdf")] {
        let urdf = copy(folder, file, &original);
        packaged(&mut robot_command(installed(), &urdf, "Prism", &out));
        for name in robot_fmus("Prism") {
            let fmu = out.join(&name);
            assert_eq!(entry(&fmu, "resources/arm.urdf"), original.as_bytes(), "{name}");
            let ini = String::from_utf8(entry(&fmu, "resources/arm.ini")).unwrap();
            assert!(ini.contains(&format!("file={file}\n")), "{name} from {}: {ini}", urdf.display());
        }
    }
    // Another robot, from a file of the same name elsewhere: refused, naming both files.
    let fmus = snapshot(&out);
    let other = copy("other", "prism.urdf", &edited(&prismatic()));
    let said = refusal(&mut robot_command(installed(), &other, "Prism", &out));
    assert_says(&said, &["another file named prism.urdf (in another folder)", &other.display().to_string(), "--name"]);
    assert_eq!(snapshot(&out), fmus, "its FMUs are left as they were");
    // The file the FMUs came from, edited, is still the same robot's file: replaced.
    let renamed = dir.join("renamed/prism.urdf");
    std::fs::write(&renamed, edited(&prismatic())).unwrap();
    packaged(&mut robot_command(installed(), &renamed, "Prism", &out));
    assert_eq!(entry(&out.join("fmu/PrismPlant.fmu"), "resources/arm.urdf"), edited(&prismatic()).as_bytes());
    std::fs::remove_dir_all(&dir).unwrap();
}
