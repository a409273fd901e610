//! MuJoCo stepping a chain: the generalized torque held as `qfrc_applied` on the chain's dofs
//! (no actuator definitions needed), `mj_step` at the model's timestep, positions and velocities
//! read in the chain's coordinates, the full state saved and restored (`mj_getState` /
//! `mj_setState` with the integration state). A step either completes cleanly or is refused with
//! MuJoCo's message and leaves the engine where it started: an mju_error (caught by the shim), a
//! warning (mjWARN_BADQACC and the others) or a non-finite state all restore the state from before
//! the step, reset first where MuJoCo's data may be broken. Nothing is allocated in a step.

use super::ffi::{self, DataView};
use super::{Model, MujocoError};
use std::ptr::NonNull;
use std::sync::Arc;

/// Where a chain joint lives in MuJoCo's vectors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChainDof {
    /// The joint's id in the model.
    pub joint: usize,
    /// Its entry in qpos and in qvel (dof).
    pub qpos: usize,
    pub dof: usize,
    /// MuJoCo's reference position (qpos0): the chain's q = 0 is the model's pose, q = qpos − qpos0.
    pub qpos0: f64,
}

/// A saved engine state: MuJoCo's integration state (time, qpos, qvel, act, warmstart, controls,
/// applied forces, …) as `mj_getState` gives it.
#[derive(Debug, Clone, PartialEq)]
pub struct EngineState(pub Vec<f64>);

pub struct Engine {
    model: Arc<Model>,
    data: NonNull<ffi::MjData>,
    view: DataView,
    dofs: Vec<ChainDof>,
    /// The state before the step in progress, to go back to if it is refused.
    before: Vec<f64>,
    message: ffi::Message,
    /// Set if even restoring failed: every later call is refused.
    broken: Option<String>,
}

// SAFETY: the mjData is owned by this value and only touched through `&mut self` (or `&self` for
// reads); the model is shared read-only.
unsafe impl Send for Engine {}

impl Drop for Engine {
    fn drop(&mut self) {
        // SAFETY: made by this library, dropped once.
        unsafe { ffi::ftc_mujoco_delete_data(self.model.library().raw(), self.data.as_ptr()) }
    }
}

impl std::fmt::Debug for Engine {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "MuJoCo engine on {:?}, {} chain joints", self.model, self.dofs.len())
    }
}

impl Engine {
    /// A fresh mjData for `model` at its reference pose (qpos0, at rest), driving `dofs`.
    pub fn new(model: Arc<Model>, dofs: Vec<ChainDof>) -> Result<Engine, MujocoError> {
        for d in &dofs {
            if d.qpos >= model.nq() || d.dof >= model.nv() || d.joint >= model.joint_count() {
                return Err(MujocoError::Invalid(format!("{d:?} is not a dof of {:?}", model)));
            }
        }
        let lib = model.library().raw();
        let mut raw = std::ptr::null_mut();
        let mut message = ffi::Message::new();
        // SAFETY: a valid model; the shim writes `raw` or the message.
        let status = unsafe { ffi::ftc_mujoco_make_data(lib, model.raw(), &mut raw, message.as_mut_ptr()) };
        let data = match NonNull::new(raw) {
            Some(data) if status == ffi::OK => data,
            _ => return Err(MujocoError::Error(message.text())),
        };
        // SAFETY: plain pointers, filled by the shim from a valid mjData.
        let mut view: DataView = unsafe { std::mem::zeroed() };
        let filled = unsafe {
            ffi::ftc_mujoco_data_view(model.raw(), data.as_ptr(), &mut view, std::mem::size_of::<DataView>() as i32)
        };
        // SAFETY: the model is valid.
        let size = unsafe { ffi::ftc_mujoco_state_size(lib, model.raw()) };
        let mut engine = Engine {
            model,
            data,
            view,
            dofs,
            before: vec![0.0; usize::try_from(size).unwrap_or(0)],
            message,
            broken: None,
        };
        if filled != ffi::OK {
            return Err(MujocoError::Library("the shim's view of mjData has another layout than this build's".into()));
        }
        engine.forward()?;
        Ok(engine)
    }

    pub fn model(&self) -> &Arc<Model> {
        &self.model
    }

    pub fn dofs(&self) -> &[ChainDof] {
        &self.dofs
    }

    /// The number of chain joints.
    pub fn joints(&self) -> usize {
        self.dofs.len()
    }

    pub fn time(&self) -> f64 {
        // SAFETY: points into the owned mjData.
        unsafe { *self.view.time }
    }

    fn vector(&self, pointer: *mut f64, len: usize) -> &[f64] {
        // SAFETY: the view's vectors have nq (qpos) or nv (the others) entries for the data's life.
        unsafe { std::slice::from_raw_parts(pointer, len) }
    }

    fn vector_mut(&mut self, pointer: *mut f64, len: usize) -> &mut [f64] {
        // SAFETY: as above, and `&mut self` makes the access exclusive.
        unsafe { std::slice::from_raw_parts_mut(pointer, len) }
    }

    pub fn qpos(&self) -> &[f64] {
        self.vector(self.view.qpos, self.model.nq())
    }

    pub fn qvel(&self) -> &[f64] {
        self.vector(self.view.qvel, self.model.nv())
    }

    /// The accelerations of the last forward pass or step.
    pub fn qacc(&self) -> &[f64] {
        self.vector(self.view.qacc, self.model.nv())
    }

    /// C(q, q̇) q̇ + G(q) (MuJoCo's qfrc_bias) of the last forward pass.
    pub fn qfrc_bias(&self) -> &[f64] {
        self.vector(self.view.qfrc_bias, self.model.nv())
    }

    /// The passive forces (damping, springs, fluid) of the last forward pass.
    pub fn qfrc_passive(&self) -> &[f64] {
        self.vector(self.view.qfrc_passive, self.model.nv())
    }

    /// The chain's joint positions (q = qpos − qpos0) into `out`.
    pub fn q(&self, out: &mut [f64]) {
        let qpos = self.qpos();
        for (o, d) in out.iter_mut().zip(&self.dofs) {
            *o = qpos[d.qpos] - d.qpos0;
        }
    }

    /// The chain's joint velocities into `out`.
    pub fn qdot(&self, out: &mut [f64]) {
        let qvel = self.qvel();
        for (o, d) in out.iter_mut().zip(&self.dofs) {
            *o = qvel[d.dof];
        }
    }

    fn check_usable(&self) -> Result<(), MujocoError> {
        match &self.broken {
            Some(why) => Err(MujocoError::Error(format!("the engine is unusable since an earlier failure: {why}"))),
            None => Ok(()),
        }
    }

    fn check_chain_vector(&self, what: &str, values: &[f64]) -> Result<(), MujocoError> {
        if values.len() != self.dofs.len() {
            return Err(MujocoError::Invalid(format!(
                "{what} has {} values for {} joints",
                values.len(),
                self.dofs.len()
            )));
        }
        if let Some(i) = values.iter().position(|x| !x.is_finite()) {
            return Err(MujocoError::Invalid(format!("{what}[{}] = {} is not finite", i + 1, values[i])));
        }
        Ok(())
    }

    /// Puts the chain at (q, q̇) (the other joints stay where they are) and recomputes the
    /// derived quantities (mj_forward).
    pub fn set_chain_state(&mut self, q: &[f64], qdot: &[f64]) -> Result<(), MujocoError> {
        self.check_usable()?;
        self.check_chain_vector("q", q)?;
        self.check_chain_vector("qdot", qdot)?;
        self.save_into_before()?;
        let (nq, nv) = (self.model.nq(), self.model.nv());
        let dofs = std::mem::take(&mut self.dofs);
        let qpos = self.vector_mut(self.view.qpos, nq);
        for (d, &x) in dofs.iter().zip(q) {
            qpos[d.qpos] = x + d.qpos0;
        }
        let qvel = self.vector_mut(self.view.qvel, nv);
        for (d, &v) in dofs.iter().zip(qdot) {
            qvel[d.dof] = v;
        }
        self.dofs = dofs;
        let result = self.forward();
        if result.is_err() {
            self.go_back();
        }
        result
    }

    /// Holds the generalized force `tau` on the chain's dofs (qfrc_applied) from now on: the
    /// next `forward` and steps see it.
    pub fn set_torque(&mut self, tau: &[f64]) -> Result<(), MujocoError> {
        self.check_usable()?;
        self.check_chain_vector("tau", tau)?;
        self.apply(tau);
        Ok(())
    }

    fn apply(&mut self, tau: &[f64]) {
        let nv = self.model.nv();
        let dofs = std::mem::take(&mut self.dofs);
        let applied = self.vector_mut(self.view.qfrc_applied, nv);
        for (d, &t) in dofs.iter().zip(tau) {
            applied[d.dof] = t;
        }
        self.dofs = dofs;
    }

    /// Advances `steps` timesteps under the torque `tau` on the chain's joints (held, as
    /// qfrc_applied). Refused with MuJoCo's message, leaving the engine as it was, if MuJoCo
    /// raises an error or a warning, or the state turns non-finite.
    pub fn step(&mut self, tau: &[f64], steps: u32) -> Result<(), MujocoError> {
        self.check_usable()?;
        if tau.len() != self.dofs.len() {
            return Err(MujocoError::Invalid(format!("tau has {} values for {} joints", tau.len(), self.dofs.len())));
        }
        let steps = i32::try_from(steps).map_err(|_| MujocoError::Invalid(format!("{steps} steps in one call")))?;
        self.save_into_before()?;
        self.apply(tau);
        let lib = self.model.library().raw();
        // SAFETY: a valid model and its own data; the message buffer has MESSAGE_SIZE bytes.
        let status = unsafe {
            ffi::ftc_mujoco_step(lib, self.model.raw(), self.data.as_ptr(), steps, self.message.as_mut_ptr())
        };
        self.verdict(status)
    }

    /// mj_forward: positions, velocities and forces give accelerations, M(q) and the bias.
    pub fn forward(&mut self) -> Result<(), MujocoError> {
        self.check_usable()?;
        let lib = self.model.library().raw();
        // SAFETY: as in `step`.
        let status =
            unsafe { ffi::ftc_mujoco_forward(lib, self.model.raw(), self.data.as_ptr(), self.message.as_mut_ptr()) };
        match status {
            ffi::OK => Ok(()),
            ffi::WARNED => Err(MujocoError::Warning(self.message.text())),
            _ => {
                let why = self.message.text();
                self.reset();
                Err(MujocoError::Error(why))
            }
        }
    }

    /// After a step: OK, or back to the state before it with the reason.
    fn verdict(&mut self, status: i32) -> Result<(), MujocoError> {
        if status == ffi::OK {
            return Ok(());
        }
        let why = self.message.text();
        self.go_back();
        Err(if status == ffi::WARNED { MujocoError::Warning(why) } else { MujocoError::Error(why) })
    }

    fn save_into_before(&mut self) -> Result<(), MujocoError> {
        let lib = self.model.library().raw();
        // SAFETY: `before` has mj_stateSize entries for the integration state.
        let status = unsafe {
            ffi::ftc_mujoco_get_state(
                lib,
                self.model.raw(),
                self.data.as_ptr(),
                self.before.as_mut_ptr(),
                self.message.as_mut_ptr(),
            )
        };
        if status != ffi::OK {
            return Err(MujocoError::Error(self.message.text()));
        }
        Ok(())
    }

    /// Resets the data (mj_resetData clears the arena MuJoCo may have left mid-allocation) and
    /// restores the state from before the call in progress.
    fn go_back(&mut self) {
        self.reset();
        let before = std::mem::take(&mut self.before);
        let restored = self.set_raw_state(&before);
        self.before = before;
        if let Err(e) = restored.and_then(|()| self.forward()) {
            self.broken = Some(e.to_string());
        }
    }

    fn reset(&mut self) {
        let lib = self.model.library().raw();
        let mut message = ffi::Message::new();
        // SAFETY: a valid model and its own data.
        if unsafe { ffi::ftc_mujoco_reset(lib, self.model.raw(), self.data.as_ptr(), message.as_mut_ptr()) } != ffi::OK
        {
            self.broken = Some(format!("mj_resetData failed: {}", message.text()));
        }
    }

    fn set_raw_state(&mut self, state: &[f64]) -> Result<(), MujocoError> {
        let lib = self.model.library().raw();
        // SAFETY: `state` has mj_stateSize entries (checked by the callers).
        let status = unsafe {
            ffi::ftc_mujoco_set_state(
                lib,
                self.model.raw(),
                self.data.as_ptr(),
                state.as_ptr(),
                self.message.as_mut_ptr(),
            )
        };
        if status != ffi::OK {
            return Err(MujocoError::Error(self.message.text()));
        }
        Ok(())
    }

    /// The full integration state.
    pub fn save(&mut self) -> Result<EngineState, MujocoError> {
        self.check_usable()?;
        self.save_into_before()?;
        Ok(EngineState(self.before.clone()))
    }

    /// Restores a saved state: refused (nothing changed) if it is not a state of this model or
    /// holds a non-finite value.
    pub fn restore(&mut self, state: &EngineState) -> Result<(), MujocoError> {
        self.check_usable()?;
        if state.0.len() != self.before.len() {
            return Err(MujocoError::Invalid(format!(
                "a state of {} values, but this model's has {}",
                state.0.len(),
                self.before.len()
            )));
        }
        if let Some(i) = state.0.iter().position(|x| !x.is_finite()) {
            return Err(MujocoError::Invalid(format!("the state's value {i} is {}, not finite", state.0[i])));
        }
        self.save_into_before()?;
        let result = self.set_raw_state(&state.0).and_then(|()| self.forward());
        if result.is_err() {
            self.go_back();
        }
        result
    }

    /// MuJoCo's M(q) of the last forward pass, dense, nv × nv row-major (mj_fullM).
    pub fn full_inertia(&mut self) -> Result<Vec<f64>, MujocoError> {
        self.check_usable()?;
        let nv = self.model.nv();
        let mut m = vec![0.0; nv * nv];
        let lib = self.model.library().raw();
        // SAFETY: `m` has nv × nv entries.
        let status = unsafe {
            ffi::ftc_mujoco_full_inertia(
                lib,
                self.model.raw(),
                self.data.as_ptr(),
                m.as_mut_ptr(),
                self.message.as_mut_ptr(),
            )
        };
        if status != ffi::OK {
            return Err(MujocoError::Error(self.message.text()));
        }
        Ok(m)
    }
}
