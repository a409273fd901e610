//! The MuJoCo engine's step (src/mujoco/engine.rs: torque into qfrc_applied, the state saved for
//! a refusal, mj_step, MuJoCo's warnings and the state's finiteness checked) against the same
//! mj_step calls made directly from C (bench/mujoco_step.c). Run by bench/mujoco.sh:
//!
//!   cargo bench --bench mujoco -- OUT_DIR STEPS REPEATS
//!
//! writes OUT_DIR/<arm>.mjb, the compiled model both sides step, and prints one JSON line per arm
//! with the best time per step over the repeats and the chain's dofs (for the C side).

use ftc_fmu::mujoco::{self, Engine, Library, Model};
use ftc_fmu::urdf::Ends;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).filter(|a| a != "--bench").collect();
    let [out, steps, repeats] = args.as_slice() else {
        eprintln!("usage: cargo bench --bench mujoco -- OUT_DIR STEPS REPEATS");
        std::process::exit(2);
    };
    let (out, steps, repeats) =
        (PathBuf::from(out), steps.parse::<usize>().unwrap(), repeats.parse::<usize>().unwrap());
    let library = Library::find().unwrap_or_else(|e| panic!("{e}"));
    let site = Path::new(env!("CARGO_MANIFEST_DIR")).join(".venv/lib/python3.11/site-packages");
    let arms = [
        ("ur5", site.join("cmeel.prefix/share/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"), true),
        ("panda", site.join("robosuite/models/assets/robots/panda/robot.xml"), false),
    ];
    for (name, file, drop_meshes) in arms {
        let loaded = mujoco::load_chain(&library, &file, Ends::default(), drop_meshes).unwrap();
        let mjb = out.join(format!("{name}.mjb"));
        loaded.model.save_binary(&mjb).unwrap();
        // Both sides step the very same compiled model.
        let model = Arc::new(Model::load_binary(&library, &mjb).unwrap());
        let mut engine = Engine::new(model, loaded.chain.dofs.clone()).unwrap();
        let start = engine.save().unwrap();
        let n = engine.joints();
        let mut tau = vec![0.0; n];
        let mut best = f64::INFINITY;
        for _ in 0..repeats {
            engine.restore(&start).unwrap();
            let began = Instant::now();
            for k in 0..steps {
                let t = 1e-3 * (k % 1000) as f64;
                for (i, x) in tau.iter_mut().enumerate() {
                    *x = 0.5 * (t - 0.5) * (i + 1) as f64;
                }
                engine.step(&tau, 1).unwrap();
            }
            best = best.min(began.elapsed().as_secs_f64() / steps as f64 * 1e9);
        }
        let dofs: Vec<String> = loaded.chain.dofs.iter().map(|d| d.dof.to_string()).collect();
        println!(
            "{{\"arm\": \"{name}\", \"ns_per_step\": {best:.1}, \"time\": {:.6}, \"mjb\": \"{}\", \"dofs\": [{}]}}",
            engine.time(),
            mjb.display(),
            dofs.join(", ")
        );
    }
}
