//! What the MuJoCo tests share: the library and the model files of the pinned wheels, and the
//! rule for their absence (the fast tier skips with a message; the full tier, after
//! scripts/setup.sh, fails).

#![allow(dead_code)]

use ftc_fmu::mujoco::{Library, MujocoError};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The venv's site-packages, where scripts/setup.sh installs the wheels.
pub fn site_packages() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(".venv/lib/python3.11/site-packages")
}

/// MuJoCo, or None (after saying why) where the fast tier may go without it.
pub fn library() -> Option<Arc<Library>> {
    match Library::find() {
        Ok(library) => Some(library),
        Err(e) if !cfg!(feature = "slow-tests") => {
            skipped(&format!("no MuJoCo here ({e})"));
            None
        }
        Err(e) => panic!("the full tier needs MuJoCo: {e}"),
    }
}

/// A file of a pinned wheel, or None (after saying why) in the fast tier.
pub fn wheel_file(relative: &str) -> Option<PathBuf> {
    let path = site_packages().join(relative);
    if path.is_file() {
        return Some(path);
    }
    let why = format!("{} is missing: run `bash scripts/setup.sh` (requirements-mjcf.txt)", path.display());
    if cfg!(feature = "slow-tests") {
        panic!("the full tier needs it: {why}");
    }
    skipped(&why);
    None
}

/// Says so on the terminal: straight to stderr, which the test harness does not capture (it
/// captures eprintln!), so that a skip shows in a passing run.
fn skipped(why: &str) {
    let _ = writeln!(std::io::stderr(), "SKIPPED: {why}");
}

pub fn example_robot_data(relative: &str) -> Option<PathBuf> {
    wheel_file(&format!("cmeel.prefix/share/example-robot-data/robots/{relative}"))
}

/// A scratch folder of this test process.
pub fn scratch(name: &str) -> PathBuf {
    let root = option_env!("CARGO_TARGET_TMPDIR").map_or_else(std::env::temp_dir, PathBuf::from);
    let dir = root.join(format!("ftc-mujoco-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// An MJCF written into a scratch folder.
pub fn mjcf(name: &str, text: &str) -> PathBuf {
    let path = scratch(name).join(format!("{name}.xml"));
    std::fs::write(&path, text).unwrap();
    path
}

pub fn message(e: &MujocoError) -> String {
    e.to_string()
}
