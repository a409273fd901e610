//! A compiled MuJoCo model (mjModel): from an MJCF or a URDF through MuJoCo's own compiler, or
//! from a compiled model file (MJB) as an FMU's resources/ carries it; its options, and typed,
//! bounds-checked views of the arrays the chain is read from.

use super::ffi::{self, ModelView};
use super::{Library, MujocoError};
use std::ffi::CString;
use std::path::Path;
use std::ptr::NonNull;
use std::sync::{Arc, Mutex};

/// Compiling is rare (packaging, instantiating) and MuJoCo's compiler keeps per-thread state of
/// its own: one compilation at a time in the process costs nothing and rules out surprises.
static COMPILING: Mutex<()> = Mutex::new(());

/// The integrators of MuJoCo (mjtIntegrator).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Integrator {
    /// Semi-implicit Euler (MuJoCo's default).
    Euler = 0,
    /// Classical fourth-order Runge–Kutta.
    Rk4 = 1,
    /// Implicit in velocity, with the derivatives of the bias forces.
    Implicit = 2,
    /// Implicit in velocity without the Coriolis derivatives.
    ImplicitFast = 3,
    /// Discrete step map (MuJoCo 4).
    Discrete = 4,
}

/// MuJoCo's disable flags (mjtDisableBit) the oracle and a plant use.
pub mod disable {
    pub const CONSTRAINT: i32 = 1 << 0;
    pub const EQUALITY: i32 = 1 << 1;
    pub const FRICTIONLOSS: i32 = 1 << 2;
    pub const LIMIT: i32 = 1 << 3;
    pub const CONTACT: i32 = 1 << 4;
    pub const SPRING: i32 = 1 << 5;
    pub const DAMPER: i32 = 1 << 6;
}

/// mjtJoint.
pub const FREE: i32 = 0;
pub const BALL: i32 = 1;
pub const SLIDE: i32 = 2;
pub const HINGE: i32 = 3;

/// How to compile a model file.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CompileOptions {
    /// Drop every mesh geom and mesh asset before compiling: a URDF's `package://` meshes are not
    /// files MuJoCo can find (nor, as .dae, read), and the chain's inertias come from the
    /// `<inertial>` elements, not from geometry.
    pub drop_meshes: bool,
    /// Joints to delete before compiling, which welds their bodies to their parents at the
    /// joints' reference positions: the joints a chain holds above its base or locks off its path.
    pub weld: Vec<String>,
}

pub struct Model {
    library: Arc<Library>,
    raw: NonNull<ffi::MjModel>,
    view: ModelView,
    /// The file it was compiled or loaded from, for messages.
    file: String,
}

// SAFETY: the mjModel is owned by this value; MuJoCo only reads it while stepping, and every
// change (the options) goes through `&mut self`.
unsafe impl Send for Model {}
unsafe impl Sync for Model {}

impl Drop for Model {
    fn drop(&mut self) {
        // SAFETY: the model was made by this library and is dropped once.
        unsafe { ffi::ftc_mujoco_delete_model(self.library.raw(), self.raw.as_ptr()) }
    }
}

impl std::fmt::Debug for Model {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "MuJoCo model of {} ({} bodies, {} joints)", self.file, self.view.nbody, self.view.njnt)
    }
}

/// A path as C wants it.
pub(super) fn c_path(path: &Path) -> Result<CString, MujocoError> {
    let text = path.to_str().ok_or_else(|| {
        MujocoError::Invalid(format!("{} is not valid UTF-8: MuJoCo takes UTF-8 paths", path.display()))
    })?;
    CString::new(text).map_err(|_| MujocoError::Invalid(format!("{} has a NUL character", path.display())))
}

macro_rules! arrays {
    ($($(#[$doc:meta])* $name:ident: $ty:ty [$count:ident * $width:expr];)*) => {
        impl Model {
            $(
                $(#[$doc])*
                pub fn $name(&self) -> &[$ty] {
                    // SAFETY: MuJoCo allocates each array with `count × width` entries for the
                    // life of the model; an empty array may have a null pointer.
                    unsafe { slice(self.view.$name, self.view.$count, $width) }
                }
            )*
        }
    };
}

/// # Safety
/// `pointer` must point at `count × width` values, or `count × width` be 0.
unsafe fn slice<'a, T>(pointer: *const T, count: i64, width: usize) -> &'a [T] {
    let len = usize::try_from(count).unwrap_or(0) * width;
    if len == 0 || pointer.is_null() {
        &[]
    } else {
        std::slice::from_raw_parts(pointer, len)
    }
}

arrays! {
    qpos0: f64 [nq * 1];
    body_parentid: i32 [nbody * 1];
    body_jntnum: i32 [nbody * 1];
    body_jntadr: i32 [nbody * 1];
    body_pos: f64 [nbody * 3];
    /// Quaternions (w, x, y, z).
    body_quat: f64 [nbody * 4];
    body_ipos: f64 [nbody * 3];
    body_iquat: f64 [nbody * 4];
    body_mass: f64 [nbody * 1];
    body_inertia: f64 [nbody * 3];
    body_gravcomp: f64 [nbody * 1];
    jnt_type: i32 [njnt * 1];
    jnt_qposadr: i32 [njnt * 1];
    jnt_dofadr: i32 [njnt * 1];
    jnt_bodyid: i32 [njnt * 1];
    jnt_pos: f64 [njnt * 3];
    jnt_axis: f64 [njnt * 3];
    jnt_stiffness: f64 [njnt * 1];
    jnt_range: f64 [njnt * 2];
    jnt_actfrcrange: f64 [njnt * 2];
    jnt_limited: u8 [njnt * 1];
    jnt_actfrclimited: u8 [njnt * 1];
    dof_damping: f64 [nv * 1];
    dof_frictionloss: f64 [nv * 1];
    dof_armature: f64 [nv * 1];
    actuator_trntype: i32 [nactuator * 1];
    actuator_dyntype: i32 [nactuator * 1];
    actuator_gaintype: i32 [nactuator * 1];
    actuator_biastype: i32 [nactuator * 1];
    actuator_trnid: i32 [nactuator * 2];
    actuator_ctrladr: i32 [nactuator * 1];
    actuator_ctrlnum: i32 [nactuator * 1];
    actuator_outadr: i32 [nactuator * 1];
    actuator_outnum: i32 [nactuator * 1];
    actuator_forcelimited: u8 [nactuator * 1];
    actuator_forcerange: f64 [nactuator * 2];
    actuator_armature: f64 [nactuator * 1];
    actuator_damping: f64 [nactuator * 1];
    eq_type: i32 [neq * 1];
    eq_obj1id: i32 [neq * 1];
    eq_obj2id: i32 [neq * 1];
    eq_objtype: i32 [neq * 1];
    eq_active0: u8 [neq * 1];
    tendon_adr: i32 [ntendon * 1];
    tendon_num: i32 [ntendon * 1];
    tendon_stiffness: f64 [ntendon * 1];
    tendon_damping: f64 [ntendon * 1];
    tendon_frictionloss: f64 [ntendon * 1];
    tendon_limited: u8 [ntendon * 1];
    wrap_type: i32 [nwrap * 1];
    wrap_objid: i32 [nwrap * 1];
    site_bodyid: i32 [nsite * 1];
    name_bodyadr: i32 [nbody * 1];
    name_jntadr: i32 [njnt * 1];
}

impl Model {
    /// Compiles an MJCF or a URDF with MuJoCo's compiler (its own parser: the root element
    /// decides), after the edits of `options`. The file is checked first as every file a user
    /// hands over is (a regular file of at most 64 MiB of UTF-8); what it includes and its meshes
    /// MuJoCo reads itself, relative to the file's folder.
    pub fn compile(library: &Arc<Library>, path: &Path, options: &CompileOptions) -> Result<Model, MujocoError> {
        let file = path.display().to_string();
        crate::resources::read_text(path).map_err(|why| MujocoError::Model { file: file.clone(), why })?;
        let text = c_path(path)?;
        let weld: Vec<CString> = options
            .weld
            .iter()
            .map(|name| {
                CString::new(name.as_str())
                    .map_err(|_| MujocoError::Invalid(format!("joint name {name:?} has a NUL character")))
            })
            .collect::<Result<_, _>>()?;
        let weld_pointers: Vec<*const std::ffi::c_char> = weld.iter().map(|s| s.as_ptr()).collect();
        let flags = if options.drop_meshes { ffi::DROP_MESHES } else { 0 };
        let mut raw = std::ptr::null_mut();
        let mut message = ffi::Message::new();
        let _one = COMPILING.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        // SAFETY: every string is NUL-terminated and outlives the call; the shim writes `raw` or
        // the message.
        let status = unsafe {
            ffi::ftc_mujoco_compile(
                library.raw(),
                text.as_ptr(),
                flags,
                weld_pointers.as_ptr(),
                weld_pointers.len() as i32,
                &mut raw,
                message.as_mut_ptr(),
            )
        };
        match NonNull::new(raw) {
            Some(raw) if status == ffi::OK => Model::wrap(library, raw, file),
            _ => Err(MujocoError::Model { file, why: message.text() }),
        }
    }

    /// Loads a compiled model (MJB, as `save_binary` writes it).
    pub fn load_binary(library: &Arc<Library>, path: &Path) -> Result<Model, MujocoError> {
        let file = path.display().to_string();
        match std::fs::metadata(path) {
            Ok(m) if m.is_file() => {}
            Ok(_) => return Err(MujocoError::Model { file, why: "is not a regular file".into() }),
            Err(e) => return Err(MujocoError::Model { file, why: format!("cannot be read: {e}") }),
        }
        let text = c_path(path)?;
        let mut raw = std::ptr::null_mut();
        let mut message = ffi::Message::new();
        // SAFETY: as in `compile`.
        let status =
            unsafe { ffi::ftc_mujoco_load_binary(library.raw(), text.as_ptr(), &mut raw, message.as_mut_ptr()) };
        match NonNull::new(raw) {
            Some(raw) if status == ffi::OK => Model::wrap(library, raw, file),
            _ => Err(MujocoError::Model { file, why: message.text() }),
        }
    }

    fn wrap(library: &Arc<Library>, raw: NonNull<ffi::MjModel>, file: String) -> Result<Model, MujocoError> {
        // SAFETY: ModelView is all plain values; the shim fills it from a valid model.
        let mut view: ModelView = unsafe { std::mem::zeroed() };
        let status =
            unsafe { ffi::ftc_mujoco_model_view(raw.as_ptr(), &mut view, std::mem::size_of::<ModelView>() as i32) };
        let model = Model { library: Arc::clone(library), raw, view, file };
        if status != ffi::OK {
            return Err(MujocoError::Library("the shim's view of mjModel has another layout than this build's".into()));
        }
        Ok(model)
    }

    /// Writes the compiled model as MJB to `path`, through a temporary file in the same folder
    /// and a rename, so that a reader never sees half a file.
    pub fn save_binary(&self, path: &Path) -> Result<(), MujocoError> {
        let folder = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
        let name = path.file_name().ok_or_else(|| MujocoError::Invalid(format!("{} names no file", path.display())))?;
        let temporary = folder.join(format!(".{}.{}.tmp", name.to_string_lossy(), std::process::id()));
        let text = c_path(&temporary)?;
        let mut message = ffi::Message::new();
        // SAFETY: the model is valid; the path is NUL-terminated.
        let status = unsafe {
            ffi::ftc_mujoco_save_binary(self.library.raw(), self.raw.as_ptr(), text.as_ptr(), message.as_mut_ptr())
        };
        let written = std::fs::metadata(&temporary).map(|m| m.len() > 0).unwrap_or(false);
        if status != ffi::OK || !written {
            let _ = std::fs::remove_file(&temporary);
            let why = if status == ffi::OK { "MuJoCo wrote nothing".to_string() } else { message.text() };
            return Err(MujocoError::Model { file: path.display().to_string(), why });
        }
        std::fs::rename(&temporary, path).map_err(|e| {
            let _ = std::fs::remove_file(&temporary);
            MujocoError::Model { file: path.display().to_string(), why: format!("cannot be written: {e}") }
        })
    }

    pub fn library(&self) -> &Arc<Library> {
        &self.library
    }

    pub fn file(&self) -> &str {
        &self.file
    }

    pub(super) fn raw(&self) -> *mut ffi::MjModel {
        self.raw.as_ptr()
    }

    pub fn nq(&self) -> usize {
        self.view.nq as usize
    }

    pub fn nv(&self) -> usize {
        self.view.nv as usize
    }

    pub fn body_count(&self) -> usize {
        self.view.nbody as usize
    }

    pub fn joint_count(&self) -> usize {
        self.view.njnt as usize
    }

    pub fn actuator_count(&self) -> usize {
        self.view.nactuator as usize
    }

    pub fn equality_count(&self) -> usize {
        self.view.neq as usize
    }

    pub fn tendon_count(&self) -> usize {
        self.view.ntendon as usize
    }

    /// The model's timestep, s: each mj_step advances by it.
    pub fn timestep(&self) -> f64 {
        // SAFETY: points into the model's options, valid for its life.
        unsafe { *self.view.timestep }
    }

    pub fn set_timestep(&mut self, h: f64) -> Result<(), MujocoError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(MujocoError::Invalid(format!("a timestep must be positive and finite, not {h}")));
        }
        // SAFETY: as above; `&mut self` excludes every reader.
        unsafe { *self.view.timestep = h };
        Ok(())
    }

    pub fn integrator(&self) -> i32 {
        // SAFETY: as above.
        unsafe { *self.view.integrator }
    }

    pub fn set_integrator(&mut self, integrator: Integrator) {
        // SAFETY: as above.
        unsafe { *self.view.integrator = integrator as i32 };
    }

    pub fn disable_flags(&self) -> i32 {
        // SAFETY: as above.
        unsafe { *self.view.disableflags }
    }

    /// Switches off the features of `flags` (the `disable` constants) on top of the model's own.
    pub fn disable(&mut self, flags: i32) {
        // SAFETY: as above.
        unsafe { *self.view.disableflags |= flags };
    }

    /// Gravity in the world frame, m/s².
    pub fn gravity(&self) -> [f64; 3] {
        // SAFETY: three values in the model's options.
        unsafe { *(self.view.gravity as *const [f64; 3]) }
    }

    pub fn set_gravity(&mut self, gravity: [f64; 3]) -> Result<(), MujocoError> {
        if gravity.iter().any(|g| !g.is_finite()) {
            return Err(MujocoError::Invalid(format!("gravity {gravity:?} must be finite")));
        }
        // SAFETY: three values in the model's options; `&mut self` excludes every reader.
        unsafe { *(self.view.gravity as *mut [f64; 3]) = gravity };
        Ok(())
    }

    /// Wind, density and viscosity of the medium: MuJoCo's fluid forces act where any is nonzero.
    pub fn medium(&self) -> ([f64; 3], f64, f64) {
        // SAFETY: as above.
        unsafe { (*(self.view.wind as *const [f64; 3]), *self.view.density, *self.view.viscosity) }
    }

    /// The first gain parameter of an actuator (a motor's gain).
    pub fn actuator_gain(&self, actuator: usize) -> f64 {
        // SAFETY: nactuator × mjNGAIN values.
        let gains = unsafe { slice(self.view.actuator_gainprm, self.view.nactuator, self.view.ngain as usize) };
        gains[actuator * self.view.ngain as usize]
    }

    /// The control range of an actuator with one control, if it is limited.
    pub fn actuator_control_range(&self, actuator: usize) -> Option<(f64, f64)> {
        let (address, count) = (self.actuator_ctrladr()[actuator], self.actuator_ctrlnum()[actuator]);
        if count != 1 || address < 0 {
            return None;
        }
        let a = address as usize;
        // SAFETY: one entry per control; controls are counted by nu, which the addresses stay below.
        let limited = unsafe { *self.view.actuator_ctrllimited.add(a) } != 0;
        let range = unsafe { (*self.view.actuator_ctrlrange.add(2 * a), *self.view.actuator_ctrlrange.add(2 * a + 1)) };
        limited.then_some(range)
    }

    /// The first gear entry of an actuator with one force output.
    pub fn actuator_gear(&self, actuator: usize) -> Option<f64> {
        let (address, count) = (self.actuator_outadr()[actuator], self.actuator_outnum()[actuator]);
        // SAFETY: six entries per force output.
        (count == 1 && address >= 0).then(|| unsafe { *self.view.actuator_gear.add(6 * address as usize) })
    }

    /// The high-order damping coefficients of a dof (mjNPOLY of them).
    pub fn dof_damping_poly(&self, dof: usize) -> &[f64] {
        let width = self.view.npoly as usize;
        // SAFETY: nv × mjNPOLY values.
        let all = unsafe { slice(self.view.dof_dampingpoly, self.view.nv, width) };
        &all[dof * width..(dof + 1) * width]
    }

    fn name_at(&self, address: i32) -> &str {
        // SAFETY: `names` holds nnames bytes of NUL-terminated names.
        let names = unsafe { slice(self.view.names as *const u8, self.view.nnames, 1) };
        let Some(start) = usize::try_from(address).ok().filter(|&a| a < names.len()) else { return "" };
        let end = names[start..].iter().position(|&b| b == 0).map_or(names.len(), |n| start + n);
        std::str::from_utf8(&names[start..end]).unwrap_or("")
    }

    /// The model's name (`<mujoco model>`, a URDF's robot name).
    pub fn name(&self) -> &str {
        self.name_at(0)
    }

    pub fn body_name(&self, body: usize) -> &str {
        self.name_at(self.name_bodyadr()[body])
    }

    pub fn joint_name(&self, joint: usize) -> &str {
        self.name_at(self.name_jntadr()[joint])
    }

    /// A body's name, or "#id" if it has none, for messages.
    pub fn body_label(&self, body: usize) -> String {
        match self.body_name(body) {
            "" => format!("#{body}"),
            name => name.to_string(),
        }
    }

    pub fn joint_label(&self, joint: usize) -> String {
        match self.joint_name(joint) {
            "" => format!("#{joint}"),
            name => name.to_string(),
        }
    }

    pub fn body_named(&self, name: &str) -> Option<usize> {
        (0..self.body_count()).find(|&b| self.body_name(b) == name)
    }
}
