// The one place where C meets MuJoCo, compiled by build.rs against the headers of the pinned
// mujoco-core wheel (they are not in the repository). Rust never calls libmujoco itself: it calls
// these functions, which
//
//  - load libmujoco at run time (dlopen / LoadLibrary) from a path, so that the FMU library loads
//    on a machine without MuJoCo, and check that its version is the headers';
//  - route MuJoCo's log messages to a handler of ours: warnings are collected per thread, and an
//    error (mju_error, which must not return: after a handler returns MuJoCo goes on with broken
//    data, and its default handler exits the process) jumps back, by longjmp, to the entry of the
//    guarded call that raised it, which reports it; the mjData of that call is then broken and
//    the Rust side resets it before anything else touches it;
//  - hand Rust plain views of the mjModel and mjData fields it reads (pointers and sizes), so that
//    no struct layout of MuJoCo is written down twice.
//
// Every jmp_buf and message buffer is thread-local: instances on several threads each catch
// their own errors; the log handler, MuJoCo's one process-global setting, is installed once per
// loaded library and only reads and writes thread-local state.

#include <mujoco/mujoco.h>

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
#else
#include <dlfcn.h>
#endif

#include "shim.h"

_Static_assert(sizeof(mjtNum) == sizeof(double), "the views take mjtNum for double");
_Static_assert(sizeof(mjtBool) == 1, "the views take mjtBool for one byte");
_Static_assert(sizeof(int) == 4, "the views take int for 32 bits");

// ------------------------------------------------------------------------------------------------
// The library's entry points, resolved once by name.

#define FTC_ENTRY_POINTS(X)                                                                 \
  X(int, mj_version, (void))                                                                \
  X(const char*, mj_versionString, (void))                                                  \
  X(mjfLogHandler, mju_setLogHandler, (mjfLogHandler))                                      \
  X(mjSpec*, mj_parseXML, (const char*, const mjVFS*, char*, int))                          \
  X(mjModel*, mj_compile, (mjSpec*, const mjVFS*))                                          \
  X(const char*, mjs_getError, (mjSpec*))                                                   \
  X(void, mj_deleteSpec, (mjSpec*))                                                         \
  X(int, mjs_delete, (mjSpec*, mjsElement*))                                                \
  X(mjsElement*, mjs_firstElement, (const mjSpec*, mjtObj))                                 \
  X(mjsElement*, mjs_nextElement, (const mjSpec*, const mjsElement*))                       \
  X(mjsElement*, mjs_findElement, (const mjSpec*, mjtObj, const char*))                     \
  X(mjsGeom*, mjs_asGeom, (mjsElement*))                                                    \
  X(mjsActuator*, mjs_asActuator, (mjsElement*))                                            \
  X(mjsEquality*, mjs_asEquality, (mjsElement*))                                            \
  X(const char*, mjs_getString, (const mjString*))                                          \
  X(mjModel*, mj_loadModel, (const char*, const mjVFS*))                                    \
  X(void, mj_saveModel, (const mjModel*, const char*, void*, mjtSize))                      \
  X(void, mj_deleteModel, (mjModel*))                                                       \
  X(mjData*, mj_makeData, (const mjModel*))                                                 \
  X(void, mj_deleteData, (mjData*))                                                         \
  X(void, mj_resetData, (const mjModel*, mjData*))                                          \
  X(void, mj_step, (const mjModel*, mjData*))                                               \
  X(void, mj_forward, (const mjModel*, mjData*))                                            \
  X(int, mj_stateSize, (const mjModel*, int))                                               \
  X(void, mj_getState, (const mjModel*, const mjData*, mjtNum*, int))                       \
  X(void, mj_setState, (const mjModel*, mjData*, const mjtNum*, int))                       \
  X(void, mj_fullM, (const mjModel*, const mjData*, mjtNum*))

struct FtcMujoco {
  void* handle;
#define FTC_FIELD(ret, name, args) ret(*name) args;
  FTC_ENTRY_POINTS(FTC_FIELD)
#undef FTC_FIELD
};

// ------------------------------------------------------------------------------------------------
// Messages and the error guard, per thread.

static _Thread_local jmp_buf* guard = NULL;
static _Thread_local char error_text[FTC_MESSAGE_SIZE];
static _Thread_local char warning_text[FTC_MESSAGE_SIZE];
static _Thread_local int warnings = 0;

static void append(char* buffer, const char* text) {
  size_t used = strlen(buffer);
  if (used + 2 >= FTC_MESSAGE_SIZE) return;
  if (used > 0) buffer[used++] = '\n';
  snprintf(buffer + used, FTC_MESSAGE_SIZE - used, "%s", text);
}

static void log_handler(const mjLogMessage* message) {
  if (message->level == mjLOG_ERROR) {
    snprintf(error_text, sizeof error_text, "%s", message->subject);
    // Every call of ours into MuJoCo is guarded; an error outside one (none can come from our
    // calls) has nowhere to go but back to MuJoCo, which is still better than its exit().
    if (guard) longjmp(*guard, 1);
  } else if (message->level == mjLOG_WARNING) {
    warnings++;
    append(warning_text, message->subject);
  }
  // Info and debug messages are of no concern to a step; MuJoCo's default handler would write
  // every message to MUJOCO_LOG.TXT in the current folder: nothing here writes a file.
}

static int fail(char* out, const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  vsnprintf(out, FTC_MESSAGE_SIZE, fmt, args);
  va_end(args);
  return FTC_ERROR;
}

// Runs the body with the guard armed: an mju_error inside it lands in the `if` branch with the
// message. Locals that the body changes and the error branch reads must be volatile.
#define GUARDED(out, ...)                                    \
  do {                                                       \
    jmp_buf here;                                            \
    jmp_buf* volatile outer = guard;                         \
    error_text[0] = 0;                                       \
    warning_text[0] = 0;                                     \
    warnings = 0;                                            \
    if (setjmp(here) != 0) {                                 \
      guard = outer;                                         \
      snprintf(out, FTC_MESSAGE_SIZE, "%s", error_text);     \
      return FTC_ERROR;                                      \
    }                                                        \
    guard = &here;                                           \
    __VA_ARGS__;                                             \
    guard = outer;                                           \
  } while (0)

// ------------------------------------------------------------------------------------------------
// Loading.

int ftc_mujoco_header_version(void) { return mjVERSION_HEADER; }

int ftc_mujoco_open(const char* path, FtcMujoco** out, char* message) {
  *out = NULL;
  FtcMujoco* lib = calloc(1, sizeof *lib);
  if (!lib) return fail(message, "out of memory");
#ifdef _WIN32
  HMODULE handle = LoadLibraryA(path);
  if (!handle) {
    free(lib);
    return fail(message, "cannot load %s (Windows error %lu)", path, (unsigned long)GetLastError());
  }
#define FTC_RESOLVE(name) ((void*)GetProcAddress(handle, name))
#else
  void* handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    free(lib);
    return fail(message, "cannot load %s: %s", path, why ? why : "unknown reason");
  }
#define FTC_RESOLVE(name) dlsym(handle, name)
#endif
  lib->handle = (void*)handle;
#define FTC_LOOKUP(ret, name, args)                                                        \
  *(void**)(&lib->name) = FTC_RESOLVE(#name);                                              \
  if (!lib->name) {                                                                        \
    free(lib);                                                                             \
    return fail(message, "%s is not MuJoCo's library: it has no function %s", path, #name); \
  }
  FTC_ENTRY_POINTS(FTC_LOOKUP)
#undef FTC_LOOKUP
#undef FTC_RESOLVE
  // The library stays loaded for the life of the process (never dlclose'd): MuJoCo keeps
  // thread-local state and a registry of plugins that outlive any one model.
  if (lib->mj_version() != mjVERSION_HEADER) {
    int found = lib->mj_version();
    free(lib);
    return fail(message, "%s is MuJoCo %d.%d.%d, but this build was made for MuJoCo %d.%d.%d", path,
                found / 1000000, found / 1000 % 1000, found % 1000, mjVERSION_HEADER / 1000000,
                mjVERSION_HEADER / 1000 % 1000, mjVERSION_HEADER % 1000);
  }
  lib->mju_setLogHandler(log_handler);
  *out = lib;
  return FTC_OK;
}

const char* ftc_mujoco_version_string(const FtcMujoco* lib) { return lib->mj_versionString(); }

// ------------------------------------------------------------------------------------------------
// Models.

// Collects the elements of one type first: deleting while walking would skip elements.
static int delete_all(const FtcMujoco* lib, mjSpec* spec, mjtObj type, int (*wanted)(const FtcMujoco*, mjsElement*)) {
  int n = 0;
  for (mjsElement* e = lib->mjs_firstElement(spec, type); e; e = lib->mjs_nextElement(spec, e)) n++;
  if (n == 0) return 0;
  mjsElement** doomed = malloc(sizeof(mjsElement*) * (size_t)n);
  if (!doomed) return -1;
  int k = 0;
  for (mjsElement* e = lib->mjs_firstElement(spec, type); e; e = lib->mjs_nextElement(spec, e)) {
    if (!wanted || wanted(lib, e)) doomed[k++] = e;
  }
  int status = 0;
  for (int i = 0; i < k && status == 0; i++) status = lib->mjs_delete(spec, doomed[i]);
  free(doomed);
  return status;
}

static int is_mesh_geom(const FtcMujoco* lib, mjsElement* e) { return lib->mjs_asGeom(e)->type == mjGEOM_MESH; }

static _Thread_local const char* const* welded_names;
static _Thread_local int welded_count;

static int welded(const char* name) {
  for (int i = 0; name && i < welded_count; i++) {
    if (strcmp(name, welded_names[i]) == 0) return 1;
  }
  return 0;
}

static int drives_welded_joint(const FtcMujoco* lib, mjsElement* e) {
  mjsActuator* a = lib->mjs_asActuator(e);
  if (a->trntype != mjTRN_JOINT && a->trntype != mjTRN_JOINTINPARENT) return 0;
  return welded(lib->mjs_getString(a->target));
}

// A joint equality (a URDF's mimic) between welded joints: it has nothing left to couple.
static int couples_welded_joints(const FtcMujoco* lib, mjsElement* e) {
  mjsEquality* q = lib->mjs_asEquality(e);
  if (q->type != mjEQ_JOINT) return 0;
  return welded(lib->mjs_getString(q->name1)) || welded(lib->mjs_getString(q->name2));
}

int ftc_mujoco_compile(const FtcMujoco* lib, const char* path, int flags, const char* const* weld, int weld_count,
                       mjModel** out, char* message) {
  *out = NULL;
  char parse_error[FTC_MESSAGE_SIZE] = "";
  mjSpec* volatile spec = NULL;
  mjModel* volatile model = NULL;
  GUARDED(message, {
    spec = lib->mj_parseXML(path, NULL, parse_error, sizeof parse_error);
    if (spec) {
      // Keep every body: fusing bodies on static joints (MuJoCo's default for a URDF) would drop
      // the names of links that a chain may start or end at; it changes no dynamics.
      spec->compiler.fusestatic = 0;
      int status = 0;
      if (flags & FTC_DROP_MESHES) {
        status = delete_all(lib, spec, mjOBJ_GEOM, is_mesh_geom);
        if (status == 0) status = delete_all(lib, spec, mjOBJ_MESH, NULL);
      }
      welded_names = weld;
      welded_count = weld_count;
      if (status == 0 && weld_count > 0) status = delete_all(lib, spec, mjOBJ_ACTUATOR, drives_welded_joint);
      if (status == 0 && weld_count > 0) status = delete_all(lib, spec, mjOBJ_EQUALITY, couples_welded_joints);
      for (int i = 0; i < weld_count && status == 0; i++) {
        mjsElement* joint = lib->mjs_findElement(spec, mjOBJ_JOINT, weld[i]);
        if (!joint) {
          snprintf(parse_error, sizeof parse_error, "no joint named \"%s\" to weld", weld[i]);
          status = -1;
        } else {
          status = lib->mjs_delete(spec, joint);
        }
      }
      if (status == 0) {
        model = lib->mj_compile(spec, NULL);
        if (!model) snprintf(parse_error, sizeof parse_error, "%s", lib->mjs_getError(spec));
      } else if (!parse_error[0]) {
        snprintf(parse_error, sizeof parse_error, "MuJoCo could not edit the model");
      }
      lib->mj_deleteSpec(spec);
      spec = NULL;
    }
  });
  if (!model) return fail(message, "%s", parse_error[0] ? parse_error : "MuJoCo refused the model");
  *out = model;
  return FTC_OK;
}

int ftc_mujoco_load_binary(const FtcMujoco* lib, const char* path, mjModel** out, char* message) {
  *out = NULL;
  mjModel* volatile model = NULL;
  GUARDED(message, model = lib->mj_loadModel(path, NULL));
  if (!model) {
    return fail(message, "%s", warning_text[0] ? warning_text : "MuJoCo could not read the compiled model");
  }
  *out = model;
  return FTC_OK;
}

int ftc_mujoco_save_binary(const FtcMujoco* lib, const mjModel* model, const char* path, char* message) {
  GUARDED(message, lib->mj_saveModel(model, path, NULL, 0));
  if (warnings) return fail(message, "%s", warning_text);
  return FTC_OK;
}

void ftc_mujoco_delete_model(const FtcMujoco* lib, mjModel* model) { lib->mj_deleteModel(model); }

int ftc_mujoco_model_view(mjModel* m, FtcModelView* v, int size) {
  if (size != (int)sizeof *v) return FTC_ERROR;
  v->nq = m->nq;
  v->nv = m->nv;
  v->nbody = m->nbody;
  v->njnt = m->njnt;
  v->nactuator = m->nactuator;
  v->neq = m->neq;
  v->ntendon = m->ntendon;
  v->nwrap = m->nwrap;
  v->nnames = m->nnames;
  v->nsite = m->nsite;
  v->ngain = mjNGAIN;
  v->npoly = mjNPOLY;
  v->timestep = &m->opt.timestep;
  v->gravity = m->opt.gravity;
  v->wind = m->opt.wind;
  v->density = &m->opt.density;
  v->viscosity = &m->opt.viscosity;
  v->integrator = &m->opt.integrator;
  v->disableflags = &m->opt.disableflags;
  v->enableflags = &m->opt.enableflags;
  v->qpos0 = m->qpos0;
  v->body_parentid = m->body_parentid;
  v->body_jntnum = m->body_jntnum;
  v->body_jntadr = m->body_jntadr;
  v->body_pos = m->body_pos;
  v->body_quat = m->body_quat;
  v->body_ipos = m->body_ipos;
  v->body_iquat = m->body_iquat;
  v->body_mass = m->body_mass;
  v->body_inertia = m->body_inertia;
  v->body_gravcomp = m->body_gravcomp;
  v->jnt_type = m->jnt_type;
  v->jnt_qposadr = m->jnt_qposadr;
  v->jnt_dofadr = m->jnt_dofadr;
  v->jnt_bodyid = m->jnt_bodyid;
  v->jnt_pos = m->jnt_pos;
  v->jnt_axis = m->jnt_axis;
  v->jnt_stiffness = m->jnt_stiffness;
  v->jnt_range = m->jnt_range;
  v->jnt_actfrcrange = m->jnt_actfrcrange;
  v->jnt_limited = (const uint8_t*)m->jnt_limited;
  v->jnt_actfrclimited = (const uint8_t*)m->jnt_actfrclimited;
  v->dof_damping = m->dof_damping;
  v->dof_dampingpoly = m->dof_dampingpoly;
  v->dof_frictionloss = m->dof_frictionloss;
  v->dof_armature = m->dof_armature;
  v->actuator_trntype = m->actuator_trntype;
  v->actuator_dyntype = m->actuator_dyntype;
  v->actuator_gaintype = m->actuator_gaintype;
  v->actuator_biastype = m->actuator_biastype;
  v->actuator_trnid = m->actuator_trnid;
  v->actuator_ctrladr = m->actuator_ctrladr;
  v->actuator_ctrlnum = m->actuator_ctrlnum;
  v->actuator_outadr = m->actuator_outadr;
  v->actuator_outnum = m->actuator_outnum;
  v->actuator_gainprm = m->actuator_gainprm;
  v->actuator_forcelimited = (const uint8_t*)m->actuator_forcelimited;
  v->actuator_forcerange = m->actuator_forcerange;
  v->actuator_ctrllimited = (const uint8_t*)m->actuator_ctrllimited;
  v->actuator_ctrlrange = m->actuator_ctrlrange;
  v->actuator_gear = m->actuator_gear;
  v->actuator_armature = m->actuator_armature;
  v->actuator_damping = m->actuator_damping;
  v->eq_type = m->eq_type;
  v->eq_obj1id = m->eq_obj1id;
  v->eq_obj2id = m->eq_obj2id;
  v->eq_objtype = m->eq_objtype;
  v->eq_active0 = (const uint8_t*)m->eq_active0;
  v->tendon_adr = m->tendon_adr;
  v->tendon_num = m->tendon_num;
  v->tendon_stiffness = m->tendon_stiffness;
  v->tendon_damping = m->tendon_damping;
  v->tendon_frictionloss = m->tendon_frictionloss;
  v->tendon_limited = (const uint8_t*)m->tendon_limited;
  v->wrap_type = m->wrap_type;
  v->wrap_objid = m->wrap_objid;
  v->site_bodyid = m->site_bodyid;
  v->names = m->names;
  v->name_bodyadr = m->name_bodyadr;
  v->name_jntadr = m->name_jntadr;
  return FTC_OK;
}

// ------------------------------------------------------------------------------------------------
// Data.

int ftc_mujoco_make_data(const FtcMujoco* lib, const mjModel* model, mjData** out, char* message) {
  *out = NULL;
  mjData* volatile data = NULL;
  GUARDED(message, data = lib->mj_makeData(model));
  if (!data) return fail(message, "MuJoCo could not allocate the model's data");
  *out = data;
  return FTC_OK;
}

void ftc_mujoco_delete_data(const FtcMujoco* lib, mjData* data) { lib->mj_deleteData(data); }

int ftc_mujoco_data_view(const mjModel* m, mjData* d, FtcDataView* v, int size) {
  (void)m;
  if (size != (int)sizeof *v) return FTC_ERROR;
  v->time = &d->time;
  v->qpos = d->qpos;
  v->qvel = d->qvel;
  v->qacc = d->qacc;
  v->qfrc_applied = d->qfrc_applied;
  v->qfrc_bias = d->qfrc_bias;
  v->qfrc_passive = d->qfrc_passive;
  v->ctrl = d->ctrl;
  return FTC_OK;
}

static int count_warnings(const mjData* d) {
  int n = 0;
  for (int i = 0; i < mjNWARNING; i++) n += d->warning[i].number;
  return n;
}

static const char* warning_name(int i) {
  switch (i) {
    case mjWARN_INERTIA: return "mjWARN_INERTIA (singular inertia matrix)";
    case mjWARN_CONTACTFULL: return "mjWARN_CONTACTFULL (too many contacts)";
    case mjWARN_CNSTRFULL: return "mjWARN_CNSTRFULL (too many constraints)";
    case mjWARN_BADQPOS: return "mjWARN_BADQPOS (bad number in qpos)";
    case mjWARN_BADQVEL: return "mjWARN_BADQVEL (bad number in qvel)";
    case mjWARN_BADQACC: return "mjWARN_BADQACC (bad number in qacc)";
    case mjWARN_BADCTRL: return "mjWARN_BADCTRL (bad number in ctrl)";
    default: return "an unknown warning";
  }
}

static int finite_all(const mjtNum* x, mjtSize n) {
  for (mjtSize i = 0; i < n; i++) {
    if (!isfinite(x[i])) return 0;
  }
  return 1;
}

// Whatever MuJoCo flagged during the last call: its warning counters, its warning messages,
// non-finite positions, velocities or accelerations. FTC_OK if none.
static int judge(const mjModel* m, mjData* d, int step, char* message) {
  if (count_warnings(d) > 0 || warnings > 0) {
    char counters[FTC_MESSAGE_SIZE] = "";
    for (int i = 0; i < mjNWARNING; i++) {
      if (d->warning[i].number > 0) append(counters, warning_name(i));
    }
    fail(message, "MuJoCo warned at step %d: %s%s%s", step, counters, counters[0] && warning_text[0] ? "\n" : "",
         warning_text);
    return FTC_WARNED;
  }
  if (!finite_all(d->qpos, m->nq) || !finite_all(d->qvel, m->nv) || !finite_all(d->qacc, m->nv)) {
    fail(message, "MuJoCo's state became NaN or infinite at step %d", step);
    return FTC_WARNED;
  }
  return FTC_OK;
}

int ftc_mujoco_step(const FtcMujoco* lib, const mjModel* m, mjData* d, int steps, char* message) {
  volatile int step = 0;
  int verdict = FTC_OK;
  GUARDED(message, {
    for (; step < steps; step++) {
      // Counters from zero at every step: MuJoCo's own reset on a bad number (mjWARN_BADQACC)
      // keeps the counts it then raises, so only a zero count tells a clean step.
      memset(d->warning, 0, sizeof d->warning);
      lib->mj_step(m, d);
      verdict = judge(m, d, step + 1, message);
      if (verdict != FTC_OK) break;
    }
  });
  return verdict;
}

int ftc_mujoco_forward(const FtcMujoco* lib, const mjModel* m, mjData* d, char* message) {
  int verdict = FTC_OK;
  GUARDED(message, {
    memset(d->warning, 0, sizeof d->warning);
    lib->mj_forward(m, d);
    verdict = judge(m, d, 0, message);
  });
  return verdict;
}

int ftc_mujoco_reset(const FtcMujoco* lib, const mjModel* m, mjData* d, char* message) {
  GUARDED(message, lib->mj_resetData(m, d));
  return FTC_OK;
}

int ftc_mujoco_state_size(const FtcMujoco* lib, const mjModel* m) { return lib->mj_stateSize(m, mjSTATE_INTEGRATION); }

int ftc_mujoco_get_state(const FtcMujoco* lib, const mjModel* m, const mjData* d, mjtNum* state, char* message) {
  GUARDED(message, lib->mj_getState(m, d, state, mjSTATE_INTEGRATION));
  return FTC_OK;
}

int ftc_mujoco_set_state(const FtcMujoco* lib, const mjModel* m, mjData* d, const mjtNum* state, char* message) {
  GUARDED(message, lib->mj_setState(m, d, state, mjSTATE_INTEGRATION));
  return FTC_OK;
}

int ftc_mujoco_full_inertia(const FtcMujoco* lib, const mjModel* m, const mjData* d, mjtNum* dst, char* message) {
  GUARDED(message, lib->mj_fullM(m, d, dst));
  return FTC_OK;
}
