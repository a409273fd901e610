//! The MuJoCo engine under hostile and ordinary use: loading (and refusing what is not MuJoCo),
//! stepping under a held torque, saving and restoring, compiled models (MJB), MuJoCo's errors and
//! warnings as refused steps that leave the engine where it was, models it refuses, chains we
//! refuse (free and ball joints, closed loops, too many joints, a huge model), several instances
//! on several threads, and no allocation in a step.

mod mujoco_support;

use ftc_fmu::mujoco::{self, CompileOptions, Engine, Library, Model, MujocoError};
use ftc_fmu::urdf::Ends;
use mujoco_support::mjcf;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::Instant;

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);
thread_local! { static COUNTING: Cell<bool> = const { Cell::new(false) }; }

// SAFETY: forwards to the system allocator, counting this thread's allocations while asked to.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(|c| c.get()) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Two links on hinges about y under gravity, the second one damped.
const DOUBLE_PENDULUM: &str = r#"<mujoco model="double">
  <option timestep="0.001" integrator="RK4"/>
  <worldbody>
    <body name="base">
      <body name="upper" pos="0 0 1">
        <joint name="shoulder" type="hinge" axis="0 1 0"/>
        <inertial pos="0.25 0 0" mass="1.5" diaginertia="0.01 0.03 0.03"/>
        <body name="lower" pos="0.5 0 0">
          <joint name="elbow" type="hinge" axis="0 1 0" damping="0.2" armature="0.01"/>
          <inertial pos="0.2 0 0" mass="0.8" diaginertia="0.005 0.012 0.012"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>"#;

fn engine_of(library: &Arc<Library>, name: &str, text: &str) -> Engine {
    let loaded = mujoco::load_chain(library, &mjcf(name, text), Ends::default(), false).unwrap();
    Engine::new(Arc::new(loaded.model), loaded.chain.dofs).unwrap()
}

fn chain_state(engine: &Engine) -> (Vec<f64>, Vec<f64>) {
    let (mut q, mut qdot) = (vec![0.0; engine.joints()], vec![0.0; engine.joints()]);
    engine.q(&mut q);
    engine.qdot(&mut qdot);
    (q, qdot)
}

fn refusal(result: Result<mujoco::LoadedChain, MujocoError>) -> String {
    match result {
        Ok(loaded) => panic!("accepted: {:?}", loaded.chain.robot.joints.iter().map(|j| &j.name).collect::<Vec<_>>()),
        Err(e) => e.to_string(),
    }
}

#[test]
fn the_library_loads_once_per_file_and_what_is_not_mujoco_is_refused() {
    let Some(library) = mujoco_support::library() else { return };
    assert_eq!(library.version(), Library::built_for().unwrap());
    assert_eq!(library.path().file_name().unwrap().to_str().unwrap(), Library::file_name().unwrap());
    let again = Library::load(library.path()).unwrap();
    assert!(Arc::ptr_eq(&library, &again), "a second load of the same file reuses the first");
    // The wheel carries the license an FMU must carry beside the library.
    let license = Library::license_beside(library.path().parent().unwrap()).expect("the wheel's LICENSE");
    assert!(std::fs::read_to_string(license).unwrap().contains("Apache License"));

    let libm = ["/lib/x86_64-linux-gnu/libm.so.6", "/usr/lib/x86_64-linux-gnu/libm.so.6", "/lib64/libm.so.6"]
        .into_iter()
        .find(|p| std::path::Path::new(p).exists());
    if let Some(libm) = libm {
        let e = Library::load(std::path::Path::new(libm)).unwrap_err().to_string();
        assert!(e.contains("is not MuJoCo's library: it has no function mj_version"), "{e}");
    }
    let dir = mujoco_support::scratch("not-a-library");
    let fake = dir.join("libmujoco.so.4.2.0");
    std::fs::write(&fake, b"not a shared object").unwrap();
    let e = Library::load(&fake).unwrap_err().to_string();
    assert!(e.starts_with("MuJoCo: cannot load") && e.contains("libmujoco.so.4.2.0"), "{e}");
    let e = Library::load(&dir.join("missing.so")).unwrap_err().to_string();
    assert!(e.contains("cannot load MuJoCo from") && e.contains("missing.so"), "{e}");
}

/// Every entry point the shim resolves (shim.c, FTC_ENTRY_POINTS).
const ENTRY_POINTS: [&str; 27] = [
    "mj_version",
    "mj_versionString",
    "mju_setLogHandler",
    "mj_parseXML",
    "mj_compile",
    "mjs_getError",
    "mj_deleteSpec",
    "mjs_delete",
    "mjs_firstElement",
    "mjs_nextElement",
    "mjs_findElement",
    "mjs_asGeom",
    "mjs_asActuator",
    "mjs_asEquality",
    "mjs_getString",
    "mj_loadModel",
    "mj_saveModel",
    "mj_deleteModel",
    "mj_makeData",
    "mj_deleteData",
    "mj_resetData",
    "mj_step",
    "mj_forward",
    "mj_stateSize",
    "mj_getState",
    "mj_setState",
    "mj_fullM",
];

#[test]
fn a_library_of_another_mujoco_version_is_refused_with_both_versions() {
    let Some(_) = mujoco_support::library() else { return };
    // A stand-in with every entry point, saying it is MuJoCo 3.1.4, built with the C compiler
    // the build used (skipped where there is none).
    let dir = mujoco_support::scratch("other-version");
    let mut source = String::from("int mj_version(void) { return 3001004; }\n");
    for name in ENTRY_POINTS.iter().skip(1) {
        source += &format!("void* {name}(void) {{ return 0; }}\n");
    }
    std::fs::write(dir.join("fake.c"), source).unwrap();
    let library = dir.join("libmujoco.so.3.1.4");
    let built = std::process::Command::new("cc")
        .args(["-shared", "-fPIC", "-o"])
        .arg(&library)
        .arg(dir.join("fake.c"))
        .status();
    if !built.map(|s| s.success()).unwrap_or(false) {
        eprintln!("SKIPPED: no C compiler to build a stand-in library");
        return;
    }
    let e = Library::load(&library).unwrap_err().to_string();
    assert!(e.contains("is MuJoCo 3.1.4, but this build was made for MuJoCo 4.2.0"), "{e}");
}

#[test]
fn steps_under_a_held_torque_and_restores_a_saved_state_bit_for_bit() {
    let Some(library) = mujoco_support::library() else { return };
    let mut engine = engine_of(&library, "steps", DOUBLE_PENDULUM);
    assert_eq!((engine.joints(), engine.model().timestep()), (2, 0.001));
    engine.set_chain_state(&[0.4, -0.2], &[0.0, 0.0]).unwrap();
    // Holding the arm still takes exactly its gravity torque: MuJoCo's bias at rest.
    let hold: Vec<f64> = engine.dofs().iter().map(|d| engine.qfrc_bias()[d.dof]).collect();
    engine.set_chain_state(&[0.4, -0.2], &[0.0, 0.0]).unwrap();
    engine.step(&hold, 500).unwrap();
    let (q, qdot) = chain_state(&engine);
    assert!(
        (q[0] - 0.4).abs() < 1e-9 && (q[1] + 0.2).abs() < 1e-9 && qdot.iter().all(|v| v.abs() < 1e-8),
        "{q:?} {qdot:?}"
    );
    assert!((engine.time() - 0.5).abs() < 1e-12);

    // Released, it swings; a saved state replays the same swing bit for bit.
    let saved = engine.save().unwrap();
    engine.step(&[0.0, 0.0], 300).unwrap();
    let first = chain_state(&engine);
    assert!((first.0[0] - 0.4).abs() > 0.01, "it swings: {first:?}");
    engine.restore(&saved).unwrap();
    assert_eq!(chain_state(&engine).0, vec![0.4, -0.2]);
    engine.step(&[0.0, 0.0], 300).unwrap();
    assert_eq!(chain_state(&engine), first);
    // A state of another length, or with NaN, is refused and changes nothing.
    let mut bad = saved.clone();
    bad.0.pop();
    assert!(matches!(engine.restore(&bad), Err(MujocoError::Invalid(e)) if e.contains("values, but this model's has")));
    let mut bad = saved.clone();
    bad.0[1] = f64::NAN;
    assert!(matches!(engine.restore(&bad), Err(MujocoError::Invalid(e)) if e.contains("not finite")));
    assert_eq!(chain_state(&engine), first);
    // Arguments of the wrong length or not finite are refused before MuJoCo sees them.
    assert!(matches!(engine.step(&[0.0], 1), Err(MujocoError::Invalid(_))));
    assert!(matches!(engine.set_torque(&[0.0, f64::NAN]), Err(MujocoError::Invalid(e)) if e.contains("tau[2]")));
    assert!(matches!(engine.set_chain_state(&[f64::INFINITY, 0.0], &[0.0, 0.0]), Err(MujocoError::Invalid(_))));
}

#[test]
fn a_compiled_model_saved_as_mjb_steps_as_the_original() {
    let Some(library) = mujoco_support::library() else { return };
    let loaded = mujoco::load_chain(&library, &mjcf("mjb", DOUBLE_PENDULUM), Ends::default(), false).unwrap();
    let file = mujoco_support::scratch("mjb-out").join("arm.mjb");
    loaded.model.save_binary(&file).unwrap();
    let reloaded = Model::load_binary(&library, &file).unwrap();
    // The chain read off the MJB is the chain read off the MJCF.
    let again = mujoco::derive(&reloaded, Ends::default()).unwrap();
    assert_eq!(again.robot.joints, loaded.chain.robot.joints);
    assert_eq!(again.dofs, loaded.chain.dofs);
    let mut a = Engine::new(Arc::new(loaded.model), loaded.chain.dofs).unwrap();
    let mut b = Engine::new(Arc::new(reloaded), again.dofs).unwrap();
    for e in [&mut a, &mut b] {
        e.set_chain_state(&[1.0, 0.3], &[0.2, -0.1]).unwrap();
        e.step(&[0.5, -0.2], 1000).unwrap();
    }
    assert_eq!(chain_state(&a), chain_state(&b));
    // Not an MJB, or not a file: MuJoCo's refusal, or ours, with the file.
    let junk = file.with_file_name("junk.mjb");
    std::fs::write(&junk, vec![7u8; 4096]).unwrap();
    let e = Model::load_binary(&library, &junk).unwrap_err().to_string();
    assert!(e.starts_with(&junk.display().to_string()), "{e}");
    let e = Model::load_binary(&library, file.parent().unwrap()).unwrap_err().to_string();
    assert!(e.contains("is not a regular file"), "{e}");
}

#[test]
fn mujocos_nan_and_instability_refuse_the_step_and_leave_the_engine_where_it_was() {
    let Some(library) = mujoco_support::library() else { return };
    let mut engine = engine_of(&library, "nan", DOUBLE_PENDULUM);
    engine.set_chain_state(&[0.3, 0.1], &[0.0, 0.0]).unwrap();
    engine.step(&[0.0, 0.0], 10).unwrap();
    let (before, time) = (chain_state(&engine), engine.time());
    // A torque MuJoCo cannot integrate: qacc beyond its limit, mjWARN_BADQACC and its auto-reset.
    let e = engine.step(&[1e300, 0.0], 5).unwrap_err();
    let text = e.to_string();
    assert!(matches!(e, MujocoError::Warning(_)), "{e:?}");
    assert!(text.contains("mjWARN_BADQACC") && text.contains("step 1"), "{text}");
    assert_eq!((chain_state(&engine), engine.time()), (before.clone(), time), "back where it was");
    // A velocity so large that the bias overflows: refused when set, nothing changed.
    let e = engine.set_chain_state(&[0.3, 0.1], &[1e160, 0.0]).unwrap_err();
    assert!(matches!(&e, MujocoError::Warning(w) if w.contains("NaN or infinite")), "{e:?}");
    assert_eq!((chain_state(&engine), engine.time()), (before.clone(), time));
    // One beyond MuJoCo's limit (mjMAXVAL = 1e10): MuJoCo refuses the step (mjWARN_BADQVEL).
    engine.set_chain_state(&[0.3, 0.1], &[2e10, 0.0]).unwrap();
    let e = engine.step(&[0.0, 0.0], 1).unwrap_err();
    assert!(matches!(&e, MujocoError::Warning(w) if w.contains("mjWARN_BADQVEL")), "{e:?}");
    assert_eq!(chain_state(&engine).1, vec![2e10, 0.0]);
    // The engine goes on as if nothing happened.
    engine.set_chain_state(&before.0, &before.1).unwrap();
    engine.step(&[0.0, 0.0], 10).unwrap();
    assert!(chain_state(&engine).0.iter().all(|x| x.is_finite()));
}

#[test]
fn an_mju_error_inside_a_step_is_caught_reported_and_undone() {
    let Some(library) = mujoco_support::library() else { return };
    // An arena too small for a step's stack: mj_stackAlloc raises mju_error, after which MuJoCo's
    // default handler would exit the process. RK4 takes more stack than mj_forward, so some size
    // lets the engine start and its first step overflow; smaller ones fail in mj_forward.
    let mut caught = Vec::new();
    for kib in 1..=64 {
        let text = snake(12)
            .replace("<worldbody>", &format!("<size memory=\"{kib}K\"/><option integrator=\"RK4\"/><worldbody>"));
        let Ok(loaded) = mujoco::load_chain(&library, &mjcf("tight", &text), Ends::default(), false) else { continue };
        let mut engine = match Engine::new(Arc::new(loaded.model), loaded.chain.dofs) {
            Ok(engine) => engine,
            Err(e) => {
                caught.push((kib, "mj_forward", e));
                continue;
            }
        };
        let q = vec![0.1; 12];
        engine.set_chain_state(&q, &[0.0; 12]).unwrap();
        match engine.step(&[0.0; 12], 3) {
            Ok(()) => break,
            Err(e) => {
                assert_eq!(chain_state(&engine), (q.clone(), vec![0.0; 12]), "undone");
                assert_eq!(engine.time(), 0.0);
                // The engine stays usable: MuJoCo's data was reset and the state put back.
                assert!(matches!(engine.step(&[0.0; 12], 1), Err(MujocoError::Error(_))));
                engine.set_chain_state(&q, &[0.0; 12]).unwrap();
                caught.push((kib, "mj_step", e));
            }
        }
    }
    for (kib, call, e) in &caught {
        eprintln!("{kib} KiB arena, in {call}: {e}");
        assert!(matches!(e, MujocoError::Error(m) if m.contains("mj_stackAlloc: out of memory")), "{e:?}");
    }
    assert!(caught.iter().any(|(_, call, _)| *call == "mj_step"), "no arena size made mj_step overflow: {caught:?}");
}

#[test]
fn models_mujoco_refuses_are_refused_with_its_message() {
    let Some(library) = mujoco_support::library() else { return };
    let cases = [
        ("malformed", "<mujoco><worldbody><body></mujoco>", "XML"),
        ("unknown element", "<mujoco><worldbody><bogus/></worldbody></mujoco>", "bogus"),
        (
            "negative mass",
            r#"<mujoco><worldbody><body><joint type="hinge"/><inertial pos="0 0 0" mass="-1" diaginertia="1 1 1"/></body></worldbody></mujoco>"#,
            "mass",
        ),
        ("not a model", "<robotics/>", "Unrecognized XML model type"),
    ];
    for (name, text, expected) in cases {
        let path = mjcf(&name.replace(' ', "-"), text);
        let e = Model::compile(&library, &path, &CompileOptions::default()).unwrap_err();
        let message = e.to_string();
        assert!(matches!(e, MujocoError::Model { .. }), "{name}: {e:?}");
        assert!(message.starts_with(&path.display().to_string()) && message.contains(expected), "{name}: {message}");
    }
    // What is not a regular file never reaches MuJoCo.
    let dir = mujoco_support::scratch("folder");
    let e = Model::compile(&library, &dir, &CompileOptions::default()).unwrap_err().to_string();
    assert!(e.contains("a directory"), "{e}");
}

#[test]
fn chains_with_free_or_ball_joints_closed_loops_or_couplings_are_refused() {
    let Some(library) = mujoco_support::library() else { return };
    let load = |name: &str, text: &str, ends: Ends| mujoco::load_chain(&library, &mjcf(name, text), ends, false);
    // A free joint on the base is held (welded): the arm on it is the chain.
    let floating = DOUBLE_PENDULUM.replace(
        "<body name=\"base\">",
        "<body name=\"base\"><freejoint name=\"float\"/><inertial pos=\"0 0 0\" mass=\"5\" diaginertia=\"0.1 0.1 0.1\"/>",
    );
    let loaded = load("floating", &floating, Ends::default()).unwrap();
    assert_eq!(loaded.chain.robot.base, "base");
    assert_eq!((loaded.chain.robot.held.clone(), loaded.model.nv()), (vec!["float".to_string()], 2));
    // From the world, it is on the chain.
    let e = refusal(load("floating-world", &floating, Ends { base: Some("world"), tip: None }));
    assert!(e.contains("joint float of body base: a free joint is not supported between the base and the tip"), "{e}");
    let ball = DOUBLE_PENDULUM.replace("name=\"elbow\" type=\"hinge\"", "name=\"elbow\" type=\"ball\"");
    let e = refusal(load("ball", &ball, Ends { base: None, tip: Some("lower") }));
    assert!(e.contains("a ball joint is not supported"), "{e}");
    // A closed loop: the forearm's end pinned to the world.
    let pinned = DOUBLE_PENDULUM.replace(
        "</worldbody>",
        "</worldbody><equality><connect body1=\"lower\" body2=\"world\" anchor=\"0.4 0 0\"/></equality>",
    );
    let e = refusal(load("loop", &pinned, Ends::default()));
    assert!(e.contains("equality constraint #0 couples the chain"), "{e}");
    let coupled = DOUBLE_PENDULUM
        .replace("</worldbody>", "</worldbody><equality><joint joint1=\"elbow\" joint2=\"shoulder\"/></equality>");
    assert!(refusal(load("coupled", &coupled, Ends::default())).contains("couples the chain"));
    // What MuJoCo would add that the chain lacks.
    let spring = DOUBLE_PENDULUM.replace("damping=\"0.2\"", "damping=\"0.2\" stiffness=\"3\"");
    assert!(refusal(load("spring", &spring, Ends::default())).contains("stiffness 3 (a joint spring)"));
    let gravcomp = DOUBLE_PENDULUM
        .replace("<body name=\"lower\" pos=\"0.5 0 0\">", "<body name=\"lower\" pos=\"0.5 0 0\" gravcomp=\"1\">");
    assert!(refusal(load("gravcomp", &gravcomp, Ends::default())).contains("gravity compensation"));
    // A ball-jointed body carried by the chain is not locked (MuJoCo itself refuses a free
    // joint below the top level).
    let carried = DOUBLE_PENDULUM.replace(
        "<inertial pos=\"0.2 0 0\"",
        "<body name=\"loose\"><joint type=\"ball\"/><geom size=\"0.05\"/></body><inertial pos=\"0.2 0 0\"",
    );
    let e = refusal(load("carried", &carried, Ends { base: None, tip: Some("lower") }));
    assert!(e.contains("on what the chain carries would be locked"), "{e}");
    // Two tips as far from the base: ambiguous, as for a URDF.
    let two = DOUBLE_PENDULUM.replace(
        "<body name=\"lower\"",
        "<body name=\"twin\" pos=\"0.5 0 0\"><joint name=\"twin\" axis=\"0 1 0\"/><geom size=\"0.05\"/></body><body name=\"lower\"",
    );
    let e = refusal(load("two-tips", &two, Ends::default()));
    assert!(e.contains("the tip is ambiguous") && e.contains("twin") && e.contains("lower"), "{e}");
    // With the tip chosen, the twin is locked and welded: MuJoCo's model then has the chain's dofs.
    let loaded = load("two-tips-chosen", &two, Ends { base: None, tip: Some("lower") }).unwrap();
    assert_eq!((loaded.chain.robot.locked.clone(), loaded.model.nv()), (vec!["twin".to_string()], 2));
    let e = refusal(load("no-tip", DOUBLE_PENDULUM, Ends { base: None, tip: Some("elsewhere") }));
    assert!(
        e.contains("tip elsewhere: is not a body of the model (it has 4 bodies: world, base, upper, lower)"),
        "{e}"
    );
}

/// A chain of `n` hinges, each link 0.1 m on from the last.
fn snake(n: usize) -> String {
    let mut text = String::from("<mujoco model=\"snake\"><worldbody>");
    for i in 0..n {
        text += &format!(
            "<body name=\"l{i}\" pos=\"0.1 0 0\"><joint name=\"j{i}\" axis=\"0 {} 1\"/><geom type=\"capsule\" size=\"0.02\" fromto=\"0 0 0 0.1 0 0\"/>",
            i % 2
        );
    }
    text += &"</body>".repeat(n);
    text + "</worldbody></mujoco>"
}

#[test]
fn a_chain_of_more_than_twelve_joints_and_a_huge_model_are_refused_in_bounded_time() {
    let Some(library) = mujoco_support::library() else { return };
    assert_eq!(
        mujoco::load_chain(&library, &mjcf("twelve", &snake(12)), Ends::default(), false)
            .unwrap()
            .chain
            .robot
            .joints
            .len(),
        12
    );
    let e = refusal(mujoco::load_chain(&library, &mjcf("thirteen", &snake(13)), Ends::default(), false));
    assert!(e.contains("has 13 hinge and slide joints") && e.contains("1 to 12"), "{e}");
    // 300 links deep: MuJoCo compiles it, the chain is refused by its length; 5000 deep, MuJoCo's
    // XML reader refuses the nesting.
    let started = Instant::now();
    let e = refusal(mujoco::load_chain(&library, &mjcf("long", &snake(300)), Ends::default(), false));
    assert!(e.contains("has 300 hinge and slide joints"), "{e}");
    let e = refusal(mujoco::load_chain(&library, &mjcf("deep", &snake(5000)), Ends::default(), false));
    assert!(e.contains("nesting is too deep"), "{e}");
    // 20 000 bodies beside the arm: compiled, and the arm is its chain.
    let crowd: String = (0..20_000)
        .map(|i| format!("<body pos=\"{} 3 0\"><geom type=\"box\" size=\"0.1 0.1 0.1\"/></body>", i % 100))
        .collect();
    let crowded = DOUBLE_PENDULUM.replace("</worldbody>", &format!("{crowd}</worldbody>"));
    let loaded = mujoco::load_chain(&library, &mjcf("crowd", &crowded), Ends::default(), false).unwrap();
    assert_eq!((loaded.model.body_count(), loaded.chain.robot.joints.len()), (20_004, 2));
    eprintln!("300 and 5000 links refused, 20 000 bodies read, in {:.2} s", started.elapsed().as_secs_f64());
    // A model asking for more memory than the machine has: MuJoCo's refusal, not an abort.
    let greedy = DOUBLE_PENDULUM.replace("<option", "<size memory=\"64T\"/>\n  <option");
    let started = Instant::now();
    let outcome = mujoco::load_chain(&library, &mjcf("greedy", &greedy), Ends::default(), false)
        .and_then(|loaded| Engine::new(Arc::new(loaded.model), loaded.chain.dofs).map(|_| ()));
    eprintln!("64 TiB of arena: {:?} in {:.2} s", outcome, started.elapsed().as_secs_f64());
    let e = outcome.unwrap_err().to_string();
    assert!(e.to_lowercase().contains("memory") || e.contains("allocate"), "{e}");
}

#[test]
fn instances_on_several_threads_step_and_fail_independently() {
    let Some(library) = mujoco_support::library() else { return };
    let loaded = mujoco::load_chain(&library, &mjcf("threads", DOUBLE_PENDULUM), Ends::default(), false).unwrap();
    let model = Arc::new(loaded.model);
    let dofs = loaded.chain.dofs;
    let swing = |engine: &mut Engine, provoke: bool| {
        engine.set_chain_state(&[0.7, -0.4], &[0.0, 0.0]).unwrap();
        let mut refusals = 0;
        for k in 0..400 {
            if provoke && k % 3 == 0 {
                let e = engine.step(&[f64::MAX, f64::MAX], 1).unwrap_err();
                assert!(e.to_string().contains("mjWARN_BADQACC"), "{e}");
                refusals += 1;
            }
            engine.step(&[0.1, -0.05], 5).unwrap();
        }
        (chain_state(engine), refusals)
    };
    let reference = swing(&mut Engine::new(Arc::clone(&model), dofs.clone()).unwrap(), false).0;
    let handles: Vec<_> = (0..4)
        .map(|t| {
            let (model, dofs) = (Arc::clone(&model), dofs.clone());
            std::thread::spawn(move || swing(&mut Engine::new(model, dofs).unwrap(), t % 2 == 1))
        })
        .collect();
    for (t, h) in handles.into_iter().enumerate() {
        let (state, refusals) = h.join().unwrap();
        assert_eq!(state, reference, "thread {t}: refused steps change nothing, nor do other threads");
        assert_eq!(refusals, if t % 2 == 1 { 134 } else { 0 });
    }
}

#[test]
fn a_step_allocates_nothing_after_the_first() {
    let Some(library) = mujoco_support::library() else { return };
    let mut engine = engine_of(&library, "alloc", DOUBLE_PENDULUM);
    engine.step(&[0.0, 0.0], 1).unwrap();
    let (mut q, mut qdot) = ([0.0; 2], [0.0; 2]);
    ALLOCATIONS.store(0, Ordering::Relaxed);
    COUNTING.with(|c| c.set(true));
    for k in 0..1000 {
        let t = (k as f64 * 0.01).sin();
        engine.step(&[t, -t], 1).unwrap();
        engine.q(&mut q);
        engine.qdot(&mut qdot);
    }
    COUNTING.with(|c| c.set(false));
    assert_eq!(ALLOCATIONS.load(Ordering::Relaxed), 0);
}
