//! The shim's C interface (shim.h), declared again in Rust, field for field; the views are
//! checked by size on every fill.

use std::ffi::{c_char, c_int};

/// Any status but these two (FTC_ERROR): an mju_error abandoned the call; its mjData must be reset
/// before any other use.
pub const OK: c_int = 0;
/// MuJoCo warned, or the state became non-finite: the call completed, its result is not to be used.
pub const WARNED: c_int = 2;

pub const MESSAGE_SIZE: usize = 1024;
pub const DROP_MESHES: c_int = 1;

/// Opaque: one loaded copy of libmujoco and its entry points.
#[repr(C)]
pub struct FtcMujoco {
    _private: [u8; 0],
}

/// Opaque mjModel and mjData: reached only through the views.
#[repr(C)]
pub struct MjModel {
    _private: [u8; 0],
}

#[repr(C)]
pub struct MjData {
    _private: [u8; 0],
}

#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct ModelView {
    pub nq: i64,
    pub nv: i64,
    pub nbody: i64,
    pub njnt: i64,
    pub nactuator: i64,
    pub neq: i64,
    pub ntendon: i64,
    pub nwrap: i64,
    pub nnames: i64,
    pub nsite: i64,
    pub ngain: i32,
    pub npoly: i32,
    pub timestep: *mut f64,
    pub gravity: *mut f64,
    pub wind: *mut f64,
    pub density: *mut f64,
    pub viscosity: *mut f64,
    pub integrator: *mut i32,
    pub disableflags: *mut i32,
    pub enableflags: *mut i32,
    pub qpos0: *const f64,
    pub body_parentid: *const i32,
    pub body_jntnum: *const i32,
    pub body_jntadr: *const i32,
    pub body_pos: *const f64,
    pub body_quat: *const f64,
    pub body_ipos: *const f64,
    pub body_iquat: *const f64,
    pub body_mass: *const f64,
    pub body_inertia: *const f64,
    pub body_gravcomp: *const f64,
    pub jnt_type: *const i32,
    pub jnt_qposadr: *const i32,
    pub jnt_dofadr: *const i32,
    pub jnt_bodyid: *const i32,
    pub jnt_pos: *const f64,
    pub jnt_axis: *const f64,
    pub jnt_stiffness: *const f64,
    pub jnt_range: *const f64,
    pub jnt_actfrcrange: *const f64,
    pub jnt_limited: *const u8,
    pub jnt_actfrclimited: *const u8,
    pub dof_damping: *const f64,
    pub dof_dampingpoly: *const f64,
    pub dof_frictionloss: *const f64,
    pub dof_armature: *const f64,
    pub actuator_trntype: *const i32,
    pub actuator_dyntype: *const i32,
    pub actuator_gaintype: *const i32,
    pub actuator_biastype: *const i32,
    pub actuator_trnid: *const i32,
    pub actuator_ctrladr: *const i32,
    pub actuator_ctrlnum: *const i32,
    pub actuator_outadr: *const i32,
    pub actuator_outnum: *const i32,
    pub actuator_gainprm: *const f64,
    pub actuator_forcelimited: *const u8,
    pub actuator_forcerange: *const f64,
    pub actuator_ctrllimited: *const u8,
    pub actuator_ctrlrange: *const f64,
    pub actuator_gear: *const f64,
    pub actuator_armature: *const f64,
    pub actuator_damping: *const f64,
    pub eq_type: *const i32,
    pub eq_obj1id: *const i32,
    pub eq_obj2id: *const i32,
    pub eq_objtype: *const i32,
    pub eq_active0: *const u8,
    pub tendon_adr: *const i32,
    pub tendon_num: *const i32,
    pub tendon_stiffness: *const f64,
    pub tendon_damping: *const f64,
    pub tendon_frictionloss: *const f64,
    pub tendon_limited: *const u8,
    pub wrap_type: *const i32,
    pub wrap_objid: *const i32,
    pub site_bodyid: *const i32,
    pub names: *const c_char,
    pub name_bodyadr: *const i32,
    pub name_jntadr: *const i32,
}

#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct DataView {
    pub time: *mut f64,
    pub qpos: *mut f64,
    pub qvel: *mut f64,
    pub qacc: *mut f64,
    pub qfrc_applied: *mut f64,
    pub qfrc_bias: *mut f64,
    pub qfrc_passive: *mut f64,
    pub ctrl: *mut f64,
}

/// Declares the shim's functions: linked from shim.c where build.rs compiled it; elsewhere
/// stand-ins that are never reached, since no `Library` can be loaded without the shim.
macro_rules! shim {
    ($(pub fn $name:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)?;)*) => {
        #[cfg(ftc_mujoco)]
        extern "C" {
            $(pub fn $name($($arg: $ty),*) $(-> $ret)?;)*
        }
        $(
            #[cfg(not(ftc_mujoco))]
            #[allow(unused_variables)]
            pub unsafe fn $name($($arg: $ty),*) $(-> $ret)? {
                unreachable!("MuJoCo support is not in this build: no library can be loaded")
            }
        )*
    };
}

shim! {
    pub fn ftc_mujoco_header_version() -> c_int;
    pub fn ftc_mujoco_open(path: *const c_char, out: *mut *mut FtcMujoco, message: *mut c_char) -> c_int;
    pub fn ftc_mujoco_version_string(lib: *const FtcMujoco) -> *const c_char;
    pub fn ftc_mujoco_compile(
        lib: *const FtcMujoco,
        path: *const c_char,
        flags: c_int,
        weld: *const *const c_char,
        weld_count: c_int,
        out: *mut *mut MjModel,
        message: *mut c_char,
    ) -> c_int;
    pub fn ftc_mujoco_load_binary(
        lib: *const FtcMujoco,
        path: *const c_char,
        out: *mut *mut MjModel,
        message: *mut c_char,
    ) -> c_int;
    pub fn ftc_mujoco_save_binary(
        lib: *const FtcMujoco,
        model: *const MjModel,
        path: *const c_char,
        message: *mut c_char,
    ) -> c_int;
    pub fn ftc_mujoco_delete_model(lib: *const FtcMujoco, model: *mut MjModel);
    pub fn ftc_mujoco_model_view(model: *mut MjModel, view: *mut ModelView, size: c_int) -> c_int;
    pub fn ftc_mujoco_make_data(
        lib: *const FtcMujoco,
        model: *const MjModel,
        out: *mut *mut MjData,
        message: *mut c_char,
    ) -> c_int;
    pub fn ftc_mujoco_delete_data(lib: *const FtcMujoco, data: *mut MjData);
    pub fn ftc_mujoco_data_view(model: *const MjModel, data: *mut MjData, view: *mut DataView, size: c_int) -> c_int;
    pub fn ftc_mujoco_step(
        lib: *const FtcMujoco,
        model: *const MjModel,
        data: *mut MjData,
        steps: c_int,
        message: *mut c_char,
    ) -> c_int;
    pub fn ftc_mujoco_forward(
        lib: *const FtcMujoco,
        model: *const MjModel,
        data: *mut MjData,
        message: *mut c_char,
    ) -> c_int;
    pub fn ftc_mujoco_reset(
        lib: *const FtcMujoco,
        model: *const MjModel,
        data: *mut MjData,
        message: *mut c_char,
    ) -> c_int;
    pub fn ftc_mujoco_state_size(lib: *const FtcMujoco, model: *const MjModel) -> c_int;
    pub fn ftc_mujoco_get_state(
        lib: *const FtcMujoco,
        model: *const MjModel,
        data: *const MjData,
        state: *mut f64,
        message: *mut c_char,
    ) -> c_int;
    pub fn ftc_mujoco_set_state(
        lib: *const FtcMujoco,
        model: *const MjModel,
        data: *mut MjData,
        state: *const f64,
        message: *mut c_char,
    ) -> c_int;
    pub fn ftc_mujoco_full_inertia(
        lib: *const FtcMujoco,
        model: *const MjModel,
        data: *const MjData,
        dst: *mut f64,
        message: *mut c_char,
    ) -> c_int;
}

/// A message buffer for one call.
pub struct Message([c_char; MESSAGE_SIZE]);

impl Message {
    pub fn new() -> Message {
        Message([0; MESSAGE_SIZE])
    }

    pub fn as_mut_ptr(&mut self) -> *mut c_char {
        self.0.as_mut_ptr()
    }

    pub fn text(&self) -> String {
        let bytes: Vec<u8> = self.0.iter().take_while(|&&c| c != 0).map(|&c| c as u8).collect();
        String::from_utf8_lossy(&bytes).trim_end().to_string()
    }
}
