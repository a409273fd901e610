// The shim's interface (shim.c): what src/mujoco/ffi.rs declares again in Rust, field for field.
// The views are checked by size on every call that fills one.

#ifndef FTC_MUJOCO_SHIM_H_
#define FTC_MUJOCO_SHIM_H_

#include <stdint.h>

#define FTC_OK 0
// mju_error: the call was abandoned; its mjData must be reset before any other use.
#define FTC_ERROR 1
// MuJoCo warned (a warning counter, a warning message) or the state became non-finite: the call
// completed, its result is not to be used.
#define FTC_WARNED 2

#define FTC_MESSAGE_SIZE 1024

// ftc_mujoco_compile flags.
#define FTC_DROP_MESHES 1

typedef struct FtcMujoco FtcMujoco;

typedef struct FtcModelView {
  int64_t nq, nv, nbody, njnt, nactuator, neq, ntendon, nwrap, nnames, nsite;
  int32_t ngain, npoly;
  double* timestep;
  double* gravity;
  double* wind;
  double* density;
  double* viscosity;
  int32_t* integrator;
  int32_t* disableflags;
  int32_t* enableflags;
  const double* qpos0;
  const int32_t *body_parentid, *body_jntnum, *body_jntadr;
  const double *body_pos, *body_quat, *body_ipos, *body_iquat, *body_mass, *body_inertia, *body_gravcomp;
  const int32_t *jnt_type, *jnt_qposadr, *jnt_dofadr, *jnt_bodyid;
  const double *jnt_pos, *jnt_axis, *jnt_stiffness, *jnt_range, *jnt_actfrcrange;
  const uint8_t *jnt_limited, *jnt_actfrclimited;
  const double *dof_damping, *dof_dampingpoly, *dof_frictionloss, *dof_armature;
  const int32_t *actuator_trntype, *actuator_dyntype, *actuator_gaintype, *actuator_biastype, *actuator_trnid,
      *actuator_ctrladr, *actuator_ctrlnum, *actuator_outadr, *actuator_outnum;
  const double* actuator_gainprm;
  const uint8_t* actuator_forcelimited;
  const double* actuator_forcerange;
  const uint8_t* actuator_ctrllimited;
  const double *actuator_ctrlrange, *actuator_gear, *actuator_armature, *actuator_damping;
  const int32_t *eq_type, *eq_obj1id, *eq_obj2id, *eq_objtype;
  const uint8_t* eq_active0;
  const int32_t *tendon_adr, *tendon_num;
  const double *tendon_stiffness, *tendon_damping, *tendon_frictionloss;
  const uint8_t* tendon_limited;
  const int32_t *wrap_type, *wrap_objid;
  const int32_t* site_bodyid;
  const char* names;
  const int32_t *name_bodyadr, *name_jntadr;
} FtcModelView;

typedef struct FtcDataView {
  double* time;
  double *qpos, *qvel, *qacc, *qfrc_applied, *qfrc_bias, *qfrc_passive, *ctrl;
} FtcDataView;

#endif  // FTC_MUJOCO_SHIM_H_
