//! Loading libmujoco at run time: from a path (an FMU's resources/, or the wheel's folder when
//! packaging), once per file per process, refusing a library of another version than the headers
//! the shim was compiled against.

use super::MujocoError;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// How to get MuJoCo support, for every message that says it is missing.
pub const HOW_TO_GET: &str = "MuJoCo support needs the mujoco-core wheel pinned in requirements.txt: \
    run `bash scripts/setup.sh` (it installs the wheel into .venv) and rebuild (`touch build.rs`, or set \
    FTC_MUJOCO_DIR to the wheel's mujoco/ folder)";

/// Overrides the library the engine loads by default (a path to libmujoco.so.X.Y.Z or mujoco.dll).
pub const LIBRARY_VARIABLE: &str = "FTC_MUJOCO_LIBRARY";

/// One loaded copy of libmujoco. Its entry points never change after loading, and MuJoCo's
/// functions are safe to call from several threads on distinct mjData.
pub struct Library {
    raw: std::ptr::NonNull<super::ffi::FtcMujoco>,
    path: PathBuf,
    version: String,
}

// SAFETY: the shim's function table is immutable after `ftc_mujoco_open`; MuJoCo's log handler
// keeps its state per thread.
unsafe impl Send for Library {}
unsafe impl Sync for Library {}

impl std::fmt::Debug for Library {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "MuJoCo {} from {}", self.version, self.path.display())
    }
}

/// Libraries loaded so far, by the path they were loaded from: a second instance of the same
/// FMU reuses the first one's.
static LOADED: Mutex<Vec<Arc<Library>>> = Mutex::new(Vec::new());

impl Library {
    /// The MuJoCo version the shim was compiled for ("4.2.0"), if this build has MuJoCo support.
    pub fn built_for() -> Option<String> {
        if !cfg!(ftc_mujoco) {
            return None;
        }
        // SAFETY: returns a compile-time constant.
        let v = unsafe { super::ffi::ftc_mujoco_header_version() };
        Some(format!("{}.{}.{}", v / 1_000_000, v / 1000 % 1000, v % 1000))
    }

    /// The library's file name as the wheel ships it and an FMU's resources/ carries it:
    /// `libmujoco.so.4.2.0` on Linux, `mujoco.dll` on Windows.
    pub fn file_name() -> Result<String, MujocoError> {
        let version = Library::built_for().ok_or(MujocoError::NotBuilt)?;
        Ok(if cfg!(windows) { "mujoco.dll".to_string() } else { format!("libmujoco.so.{version}") })
    }

    /// The wheel's `mujoco/` folder this build was compiled against, if it had one.
    pub fn build_folder() -> Option<PathBuf> {
        option_env!("FTC_MUJOCO_BUILD_DIR").map(PathBuf::from)
    }

    /// The wheel's license file (Apache-2.0), which an FMU carrying the library must carry too.
    pub fn license_beside(folder: &Path) -> Option<PathBuf> {
        let parent = folder.parent()?;
        let version = Library::built_for()?;
        let license = parent.join(format!("mujoco_core-{version}.dist-info/licenses/LICENSE"));
        license.is_file().then_some(license)
    }

    /// The library by default: `FTC_MUJOCO_LIBRARY` if set, else the wheel's this build was
    /// compiled against.
    pub fn find() -> Result<Arc<Library>, MujocoError> {
        if let Some(path) = std::env::var_os(LIBRARY_VARIABLE) {
            return Library::load(Path::new(&path));
        }
        let folder = Library::build_folder().ok_or(MujocoError::NotBuilt)?;
        Library::load(&folder.join(Library::file_name()?))
    }

    /// Loads the library at `path` (once per process: a path loaded before returns that library).
    pub fn load(path: &Path) -> Result<Arc<Library>, MujocoError> {
        let path = std::fs::canonicalize(path)
            .map_err(|e| MujocoError::Library(format!("cannot load MuJoCo from {}: {e}", path.display())))?;
        let mut loaded = LOADED.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        if let Some(library) = loaded.iter().find(|l| l.path == path) {
            return Ok(Arc::clone(library));
        }
        let library = Arc::new(Library::open(path)?);
        loaded.push(Arc::clone(&library));
        Ok(library)
    }

    fn open(path: PathBuf) -> Result<Library, MujocoError> {
        use super::ffi;
        if !cfg!(ftc_mujoco) {
            return Err(MujocoError::NotBuilt);
        }
        if !path.is_file() {
            return Err(MujocoError::Library(format!("{} is not a regular file", path.display())));
        }
        let text = super::model::c_path(&path)?;
        let mut raw = std::ptr::null_mut();
        let mut message = ffi::Message::new();
        // SAFETY: the path is NUL-terminated; the shim writes `raw` or the message.
        let status = unsafe { ffi::ftc_mujoco_open(text.as_ptr(), &mut raw, message.as_mut_ptr()) };
        let raw = match std::ptr::NonNull::new(raw) {
            Some(raw) if status == ffi::OK => raw,
            _ => return Err(MujocoError::Library(message.text())),
        };
        // SAFETY: the library returns a static NUL-terminated string.
        let version = unsafe { std::ffi::CStr::from_ptr(ffi::ftc_mujoco_version_string(raw.as_ptr())) }
            .to_string_lossy()
            .into_owned();
        Ok(Library { raw, path, version })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// MuJoCo's own version string (mj_versionString).
    pub fn version(&self) -> &str {
        &self.version
    }

    pub(super) fn raw(&self) -> *const super::ffi::FtcMujoco {
        self.raw.as_ptr()
    }
}
