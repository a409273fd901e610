//! Issue 22's proof on the core alone: every chain of a robot collection under the sampled
//! controller (1 ms) with the friction its URDF states in the nominal model and the gains
//! src/core/tuning.rs chooses for it, against the core plant with the URDF's viscous and Coulomb
//! friction (stick-slip), fault-free with the friction known and 10 % above and below, and under
//! the abrupt fault with CTC, CTC-ESO and the proposed law; the reference is checked against the
//! effort limits and, where it needs more, run scaled into them. One markdown table per
//! collection.
//!
//! `cargo run --release --example controller_study -- [--collection NAME=FOLDER]... [--out FILE]`
//!
//! Without --collection: example-robot-data and pybullet_data from the venv of scripts/setup.sh.
//! The chain of a file and the reference are python/ftc/survey.py's (its `ARMS`, `ROBOTS`,
//! `row_chain`, `reference_of`): a sine per joint about the middle of its limits, amplitude
//! 0.3 rad (0.05 m) or a quarter of the range, period 4 s, phase 0.7 per joint; the plant (and
//! the observer) start on it, at its position and velocity (the survey starts the plant at rest,
//! a velocity step no effort limit follows); RMSE of q − q_des over 1 s ≤ t ≤ 4 s, the largest
//! over the joints.

use ftc_fmu::core::chain::Chain;
use ftc_fmu::core::closed_loop;
use ftc_fmu::core::control::{ControlLaw, Controller};
use ftc_fmu::core::eso::EsoState;
use ftc_fmu::core::feasibility::{self, Fit};
use ftc_fmu::core::friction::{NominalFriction, DEFAULT_WIDTH};
use ftc_fmu::core::plant::{ArmState, Plant};
use ftc_fmu::core::trajectory::{Reference, Trajectory};
use ftc_fmu::core::tuning::{self, JointRanges, Tuning};
use ftc_fmu::core::uncertainty::{FaultTiming, JointFault, JointUncertainty};
use ftc_fmu::core::Vector;
use ftc_fmu::urdf::{Ends, Robot};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

const PERIOD: f64 = 1e-3;
const STOP: f64 = 4.0;
const FROM: f64 = 1.0;
const ONSET: f64 = 2.0;
const THETA: f64 = -8.0;
const RATE: f64 = 12.0;
/// The torque the reference may use of each limit: the rest is for the feedback and the faults.
const HEADROOM: f64 = 0.1;
const TRACKS: f64 = 1e-3;
/// A chain whose largest M⁻¹b is above this has the looser target under friction error.
const STIFF: f64 = 1e3;

/// python/ftc/survey.py's ARMS, first entry per file: arms on torsos and mobile bases.
const ARMS: &[(&str, Option<&str>, &str)] = &[
    ("tiago_description/robots/tiago.urdf", Some("torso_lift_link"), "arm_tool_link"),
    ("tiago_description/robots/tiago_no_hand.urdf", Some("torso_lift_link"), "arm_7_link"),
    ("tiago_description/robots/tiago_dual.urdf", Some("torso_lift_link"), "arm_left_7_link"),
    ("pr2_description/urdf/pr2.urdf", Some("torso_lift_link"), "r_wrist_roll_link"),
    ("talos_data/robots/talos_reduced.urdf", Some("torso_2_link"), "arm_left_7_link"),
    ("talos_data/robots/talos_full_v2.urdf", Some("torso_2_link"), "arm_left_7_link"),
    ("baxter_description/urdf/baxter.urdf", Some("torso"), "left_wrist"),
    ("centauro_description/urdf/centauro.urdf", Some("torso_2"), "arm1_6"),
    ("icub_description/robots/icub.urdf", Some("chest"), "l_hand"),
    ("romeo_description/urdf/romeo.urdf", Some("torso"), "l_wrist"),
    ("g1_description/urdf/g1_29dof_rev_1_0.urdf", Some("torso_link"), "left_wrist_yaw_link"),
    ("simple_humanoid_description/urdf/simple_humanoid.urdf", Some("torso"), "l_wrist"),
    ("alex_description/urdf/alex_nub_hands.urdf", Some("Torso"), "LeftWristYawLink"),
    ("panda_description/urdf/panda.urdf", None, "panda_link8"),
    ("talos_data/robots/talos_reduced_box.urdf", Some("torso_2_link"), "arm_left_7_link"),
    ("talos_data/robots/talos_reduced_corrected.urdf", Some("torso_2_link"), "arm_left_7_link"),
    ("talos_data/robots/talos_full_v2_box.urdf", Some("torso_2_link"), "arm_left_7_link"),
    ("tiago_pro_description/robots/tiago_pro.urdf", Some("torso_lift_link"), "arm_left_tool_link"),
    ("icub_description/robots/icub_reduced.urdf", Some("chest"), "l_hand"),
    ("romeo_description/urdf/romeo_small.urdf", Some("torso"), "l_wrist"),
    ("romeo_description/urdf/romeo_laas_small.urdf", Some("torso"), "l_wrist"),
    ("g1_description/urdf/g1_29dof_with_hand_rev_1_0.urdf", Some("torso_link"), "left_wrist_yaw_link"),
    ("simple_humanoid_description/urdf/simple_humanoid_classical.urdf", Some("torso"), "l_wrist"),
    ("alex_description/urdf/alex_psyonic_hands.urdf", Some("Torso"), "LeftWristYawLink"),
    ("alex_description/urdf/alex_sake_hands.urdf", Some("Torso"), "LeftWristYawLink"),
    ("human_description/robots/human.urdf", Some("middle_thorax"), "left_hand"),
    ("panda_description/urdf/panda_collision.urdf", None, "panda_link8"),
    ("xarm/xarm6_with_gripper.urdf", None, "link6"),
    ("franka_panda/panda.urdf", None, "panda_link8"),
];

/// python/ftc/survey.py's ROBOTS: pybullet_data's robots (the wheel also ships props).
const PYBULLET_ROBOTS: &[&str] = &[
    "franka_panda/panda.urdf",
    "kuka_iiwa/model.urdf",
    "kuka_iiwa/model_for_sdf.urdf",
    "kuka_iiwa/model_free_base.urdf",
    "kuka_iiwa/model_vr_limits.urdf",
    "xarm/xarm6_robot.urdf",
    "xarm/xarm6_robot_white.urdf",
    "xarm/xarm6_with_gripper.urdf",
    "TwoJointRobot_w_fixedJoints.urdf",
    "TwoJointRobot_wo_fixedJoints.urdf",
    "pendulum5.urdf",
    "pr2_gripper.urdf",
    "humanoid/humanoid.urdf",
    "laikago/laikago.urdf",
    "a1/a1.urdf",
    "aliengo/aliengo.urdf",
    "mini_cheetah/mini_cheetah.urdf",
    "biped/biped2d_pybullet.urdf",
    "quadruped/minitaur.urdf",
    "husky/husky.urdf",
];

/// The survey's reference: q0 + a (sin(ωt + φ_i) − sin φ_i), ω = 2π/4 s, φ_i = 0.7 i.
#[derive(Debug, Clone, Copy)]
struct Sines<const N: usize> {
    centre: Vector<N>,
    amplitude: Vector<N>,
}

impl<const N: usize> Trajectory<N> for Sines<N> {
    fn at(&self, t: f64) -> Reference<N> {
        let w = 2.0 * std::f64::consts::PI / 4.0;
        let phase = |i: usize| 0.7 * i as f64;
        let s = Vector::<N>::from_fn(|i, _| (w * t + phase(i)).sin());
        let c = Vector::<N>::from_fn(|i, _| (w * t + phase(i)).cos());
        let s0 = Vector::<N>::from_fn(|i, _| phase(i).sin());
        Reference {
            position: self.centre + self.amplitude.component_mul(&(s - s0)),
            velocity: self.amplitude.component_mul(&c) * w,
            acceleration: self.amplitude.component_mul(&s) * (-w * w),
        }
    }
}

fn sines<const N: usize>(robot: &Robot) -> Sines<N> {
    let mut centre = Vector::<N>::zeros();
    let mut amplitude = Vector::<N>::zeros();
    for (i, j) in robot.joints.iter().enumerate() {
        let reach: f64 = if j.urdf_type == "prismatic" { 0.05 } else { 0.3 };
        match j.limits {
            Some((lo, hi)) if j.urdf_type != "continuous" && lo.is_finite() && hi.is_finite() && hi > lo => {
                centre[i] = 0.5 * (lo + hi);
                amplitude[i] = reach.min(0.25 * (hi - lo));
            }
            _ => amplitude[i] = reach,
        }
    }
    Sines { centre, amplitude }
}

/// A reference whose acceleration is offset by −Θ from the fault's onset on: what the arm must be
/// driven at for the faulty plant (q̈ = … + Θ) to follow the reference.
#[derive(Debug, Clone, Copy)]
struct AgainstFault<T>(T);

impl<const N: usize, T: Trajectory<N>> Trajectory<N> for AgainstFault<T> {
    fn at(&self, t: f64) -> Reference<N> {
        let mut r = self.0.at(t);
        if t >= ONSET {
            r.acceleration -= Vector::<N>::repeat(THETA);
        }
        r
    }
}

/// Where rejecting the fault needs more than a limit: M(q)(q̈_d − Θ) + bias + friction along the
/// reference after the onset.
fn fault_need<const N: usize, T: Trajectory<N>>(
    chain: &Chain<N>,
    friction: &NominalFriction<N>,
    limit: &Vector<N>,
    reference: T,
    robot: &Robot,
) -> Option<String> {
    let profile = feasibility::torque_profile(chain, friction, limit, &AgainstFault(reference), (ONSET, STOP, PERIOD));
    profile.worst.map(|w| {
        format!(
            "rejecting Θ = {THETA} rad/s² needs {} > {} on {}",
            g3(w.needed),
            g3(w.limit),
            robot.joints[w.joint].name
        )
    })
}

/// One run: the RMSE per joint over FROM ≤ t ≤ STOP (fault-free) or ONSET ≤ t ≤ STOP (under the
/// fault, so that the start's transient does not mask it), the largest and its joint; or where
/// and how it diverged.
type Rmse = Result<(f64, usize), String>;

fn run<const N: usize, T: Trajectory<N>>(
    chain: &Chain<N>,
    controller: &Controller<N, Chain<N>>,
    reference: &T,
    plant_friction: &NominalFriction<N>,
    fault: bool,
) -> Rmse {
    let from = if fault { ONSET } else { FROM };
    let fault = if fault {
        JointFault::Active {
            timing: FaultTiming { onset: Vector::<N>::repeat(ONSET), rate: Vector::<N>::repeat(RATE) },
            theta: Vector::<N>::repeat(THETA),
        }
    } else {
        JointFault::None
    };
    let plant = Plant {
        arm: *chain,
        uncertainty: JointUncertainty { viscous: plant_friction.viscous, coulomb: plant_friction.coulomb, fault },
        max_substep: PERIOD,
    };
    // The loop runs at the controller's period (the tuning's, 1 ms unless it had to halve it).
    let period = controller.sampling.period;
    let start = ArmState { q: reference.at(0.0).position, qdot: reference.at(0.0).velocity };
    let (mut sum, mut count, mut bad) = (Vector::<N>::zeros(), 0usize, None);
    let steps = (STOP / period).round() as usize;
    // The plant starts on the reference, at its position and velocity, and so does the observer.
    let observer = EsoState { velocity: start.qdot, ..EsoState::start(&start.q) };
    let finished = closed_loop::run_from(&plant, controller, reference, start, observer, period, steps, |s| {
        let e = s.plant.q - s.reference;
        if bad.is_none() && !e.iter().all(|x| x.is_finite() && x.abs() < 10.0) {
            bad = Some(format!("diverged at t = {:.3} s, joint {}", s.t, e.iamax() + 1));
        }
        if s.t >= from - 1e-9 {
            sum += e.component_mul(&e);
            count += 1;
        }
    });
    if let Err(e) = finished {
        return Err(format!("{e:?}"));
    }
    if let Some(why) = bad {
        return Err(why);
    }
    let rmse = (sum / count as f64).map(f64::sqrt);
    Ok((rmse.max(), rmse.imax()))
}

/// The RMSEs of a chain under a controller and a reference.
struct Runs {
    known: Rmse,
    above: Rmse,
    below: Rmse,
    /// CTC, CTC-ESO, proposed under the abrupt fault.
    fault: [Rmse; 3],
}

impl Runs {
    fn of<const N: usize, T: Trajectory<N>>(
        chain: &Chain<N>,
        tuning: &Tuning<N>,
        limit: &Vector<N>,
        reference: &T,
    ) -> Runs {
        let controller = |law| tuning.controller(*chain, law, Some(*limit));
        let proposed = controller(ControlLaw::Proposed);
        let f = &tuning.friction;
        Runs {
            known: run(chain, &proposed, reference, f, false),
            above: run(chain, &proposed, reference, &f.scaled(1.1), false),
            below: run(chain, &proposed, reference, &f.scaled(0.9), false),
            fault: [ControlLaw::Ctc, ControlLaw::CtcEso, ControlLaw::Proposed]
                .map(|law| run(chain, &controller(law), reference, f, true)),
        }
    }

    /// Whether these runs meet issue 22's targets for a chain whose largest M⁻¹b is `rate`.
    fn verdict(&self, rate: f64) -> Vec<&'static str> {
        let within = |r: &Rmse, bound: f64| r.as_ref().is_ok_and(|(x, _)| *x <= bound);
        let loose = if rate <= STIFF { TRACKS } else { 10.0 * TRACKS };
        let mut missed = Vec::new();
        if !within(&self.known, TRACKS) {
            missed.push("known");
        }
        if !within(&self.above, loose) || !within(&self.below, loose) {
            missed.push("±10 %");
        }
        match self.fault {
            [Ok((c, _)), Ok((e, _)), Ok((p, _))] if c > e && e > p => {}
            _ => missed.push("fault order"),
        }
        missed
    }
}

/// Three significant digits.
fn g3(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    let text = format!("{x:.2e}");
    let value: f64 = text.parse().unwrap_or(x);
    if (1e-2..1e5).contains(&value.abs()) {
        format!("{value}")
    } else {
        text
    }
}

fn cell(r: &Rmse) -> String {
    match r {
        Ok((x, _)) => format!("{x:.2e}"),
        Err(why) => why.clone(),
    }
}

/// The chain of a file: its ARMS entry, else the packager's defaults, else the first candidate tip.
fn chain_of(file: &str, path: &Path) -> Result<Robot, String> {
    let text = ftc_fmu::resources::read_text(path)?;
    let name = path.display().to_string();
    if let Some((_, base, tip)) = ARMS.iter().find(|(f, _, _)| *f == file) {
        return ftc_fmu::urdf::parse(&name, &text, Ends { base: *base, tip: Some(tip) }).map_err(|e| e.why);
    }
    match ftc_fmu::urdf::parse(&name, &text, Ends::default()) {
        Ok(robot) => Ok(robot),
        Err(e) if e.why.contains("the tip is ambiguous") => {
            let listed = e.why.split(" (").nth(1).and_then(|rest| rest.split(')').next()).unwrap_or("");
            let first = listed.split(", ").next().unwrap_or("");
            ftc_fmu::urdf::parse(&name, &text, Ends { base: None, tip: Some(first) }).map_err(|e| e.why)
        }
        Err(e) => Err(format!("{}: {}", e.element, e.why)),
    }
}

/// One chain: tuning, feasibility, runs; one table row (and one of the scaled reference).
fn study<const N: usize>(file: &str, robot: &Robot) -> (String, Option<String>, Vec<String>) {
    let chain: Chain<N> = robot.chain::<N>(robot.gravity).expect("the joint count matched");
    let friction = NominalFriction::new(
        Vector::<N>::from_fn(|i, _| robot.joints[i].damping),
        Vector::<N>::from_fn(|i, _| robot.joints[i].friction),
        DEFAULT_WIDTH,
    )
    .expect("the reader checks the URDF's dynamics");
    let limit = Vector::<N>::from_fn(|i, _| robot.joints[i].effort.unwrap_or(f64::INFINITY));
    let ranges: JointRanges<N> = std::array::from_fn(|i| match robot.joints[i].limits {
        Some((lo, hi)) if robot.joints[i].urdf_type != "continuous" && hi > lo => Some((lo, hi)),
        _ => None,
    });
    let label = format!("| {file} | {} → {} | {N} |", robot.base, robot.tip);
    let tuning = match tuning::choose(&chain, &ranges, &friction, Some(&limit), PERIOD) {
        Ok(t) => t,
        Err(why) => return (format!("{label} no tuning: {why} |||||||||||"), None, vec![]),
    };
    let reference = sines::<N>(robot);
    // Today's controller: the paper's gains and observer, no friction model.
    let paper = Controller {
        arm: chain,
        law: ControlLaw::Proposed,
        tracking: tuning.tracking,
        observer: ftc_fmu::core::eso::EsoGains::from_gammas(tuning::GAMMA, 0.01).expect("the paper's gains"),
        filter_time_constant: 0.0,
        torque_limit: None,
        friction: NominalFriction::none(),
        sampling: ftc_fmu::core::control::Sampling::euler(PERIOD),
    };
    let today = run(&chain, &paper, &reference, &friction, false);
    let runs = Runs::of(&chain, &tuning, &limit, &reference);
    let (rate, joint) = tuning.fastest_damping;
    let fit = feasibility::fit(&chain, &friction, &limit, reference, (0.0, STOP, PERIOD), HEADROOM);
    let name = |i: usize| robot.joints[i].name.as_str();
    let (limits_text, scaled_row) = match &fit {
        Ok(Fit { original, scaled: None }) => {
            let share = (0..N).map(|i| original.peak[i] / limit[i]).fold(0.0, f64::max);
            (format!("within ({:.0} % at most)", 100.0 * share), None)
        }
        Ok(Fit { original, scaled: Some((scaled, _)) }) => {
            let over = original.worst.map_or_else(
                || format!("within, but above {:.0} %", 100.0 * (1.0 - HEADROOM)),
                |w| format!("{} needs {} > {} at t = {:.2} s", name(w.joint), g3(w.needed), g3(w.limit), w.time),
            );
            let scaled_runs = Runs::of(&chain, &tuning, &limit, scaled);
            let mut missed: Vec<String> = scaled_runs.verdict(rate).iter().map(|m| m.to_string()).collect();
            if let Some(k) = missed.iter().position(|m| m == "fault order") {
                if let Some(why) = fault_need(&chain, &friction, &limit, *scaled, robot) {
                    missed[k] = format!("fault order ({why})");
                }
            }
            let row = format!(
                "| {file} | {over} | σ = {:.2}, α = {:.2} | {} | {} | {} | {} | {} | {} | {} |",
                scaled.time,
                scaled.amplitude,
                cell(&scaled_runs.known),
                cell(&scaled_runs.above),
                cell(&scaled_runs.below),
                cell(&scaled_runs.fault[0]),
                cell(&scaled_runs.fault[1]),
                cell(&scaled_runs.fault[2]),
                if missed.is_empty() { "yes".to_string() } else { format!("misses: {}", missed.join(", ")) }
            );
            (over, Some((row, missed.is_empty())))
        }
        Err(why) => (format!("refused: {why}"), None),
    };
    let mut missed: Vec<String> = runs.verdict(rate).iter().map(|m| m.to_string()).collect();
    if let Some(k) = missed.iter().position(|m| m == "fault order") {
        if let Some(why) = fault_need(&chain, &friction, &limit, reference, robot) {
            missed[k] = format!("fault order ({why})");
        }
    }
    let scaled_meets = scaled_row.as_ref().map(|(_, ok)| *ok);
    if scaled_meets == Some(true) {
        missed.clear();
    }
    let verdict = if missed.is_empty() {
        if scaled_meets == Some(true) {
            "yes (scaled)".to_string()
        } else {
            "yes".to_string()
        }
    } else {
        format!("misses: {}", missed.join(", "))
    };
    let row = format!(
        "{label} {} ({}) | {}{} | {:.6} ≤ {:.6} | {} | {} | {} | {} | {} | {} | {} | {limits_text} | {verdict} |",
        g3(rate),
        name(joint),
        tuning.epsilon,
        if tuning.sampling.period < PERIOD { format!(", T = {} s", tuning.sampling.period) } else { String::new() },
        tuning.check.worst.radius,
        tuning.check.bound,
        cell(&today),
        cell(&runs.known),
        cell(&runs.above),
        cell(&runs.below),
        cell(&runs.fault[0]),
        cell(&runs.fault[1]),
        cell(&runs.fault[2]),
    );
    (row, scaled_row.map(|(r, _)| r), tuning.reasons)
}

fn urdf_files(folder: &Path, out: &mut Vec<String>, prefix: &str) {
    let Ok(entries) = std::fs::read_dir(folder) else { return };
    let mut entries: Vec<_> = entries.filter_map(Result::ok).map(|e| e.path()).collect();
    entries.sort();
    for path in entries {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let rel = if prefix.is_empty() { name.clone() } else { format!("{prefix}/{name}") };
        if path.is_dir() {
            urdf_files(&path, out, &rel);
        } else if name.ends_with(".urdf") {
            out.push(rel);
        }
    }
}

fn site_packages() -> Option<PathBuf> {
    let lib = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(".venv/lib");
    std::fs::read_dir(lib).ok()?.filter_map(Result::ok).map(|e| e.path().join("site-packages")).find(|p| p.is_dir())
}

fn collection(name: &str, folder: &Path) -> (String, String, usize, usize) {
    let started = Instant::now();
    let files: Vec<String> = if name == "pybullet_data" {
        PYBULLET_ROBOTS.iter().filter(|f| folder.join(f).is_file()).map(|f| f.to_string()).collect()
    } else {
        let mut all = Vec::new();
        urdf_files(folder, &mut all, "");
        all
    };
    let mut table = String::new();
    let mut scaled = String::new();
    let mut reasons = String::new();
    let (mut studied, mut meeting) = (0, 0);
    for file in &files {
        eprint!("{name}: {file} … ");
        let robot = match chain_of(file, &folder.join(file)) {
            Ok(r) => r,
            Err(why) => {
                eprintln!("not a chain the packager takes");
                let why = why.replace('|', "/");
                let _ = writeln!(table, "| {file} | refused: {} |||||||||||||", &why[..why.len().min(140)]);
                continue;
            }
        };
        macro_rules! each {
            ($($n:literal)*) => {
                match robot.joints.len() {
                    $($n => study::<$n>(file, &robot),)*
                    n => (format!("| {file} | {n} joints |||||||||||||"), None, vec![]),
                }
            };
        }
        let (row, scaled_row, why) = each!(1 2 3 4 5 6 7 8 9 10 11 12);
        studied += 1;
        if row.contains("| yes") {
            meeting += 1;
        }
        eprintln!("{}", row.rsplit('|').nth(1).unwrap_or("").trim());
        table.push_str(&row);
        table.push('\n');
        if let Some(r) = scaled_row {
            scaled.push_str(&r);
            scaled.push('\n');
        }
        if !why.is_empty() {
            let _ = writeln!(reasons, "- **{file}** ({} → {}):", robot.base, robot.tip);
            for line in why {
                let _ = writeln!(reasons, "  - {line}");
            }
        }
    }
    let seconds = started.elapsed().as_secs_f64();
    let mut text = format!(
        "## {name}: {} files, {studied} chains studied, {meeting} meet every target\n\n{:.0} s on this machine.\n\n\
         | file | base → tip | joints | largest M⁻¹b, 1/s (joint) | ε | spectral radius ≤ bound | today's controller (paper gains, no friction model) | friction known | plant friction +10 % | −10 % | abrupt CTC | abrupt CTC-ESO | abrupt proposed | reference vs effort limits | meets the targets |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n{table}\n",
        files.len(),
        seconds
    );
    if !scaled.is_empty() {
        text.push_str(&format!(
            "References that need more than {:.0} % of an effort limit, scaled into it (σ: slowed by, α: amplitude):\n\n\
             | file | the reference needs | scaling | friction known | +10 % | −10 % | abrupt CTC | CTC-ESO | proposed | meets the targets |\n\
             |---|---|---|---|---|---|---|---|---|---|\n{scaled}\n",
            100.0 * (1.0 - HEADROOM)
        ));
    }
    (text, reasons, studied, meeting)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut collections: Vec<(String, PathBuf)> = Vec::new();
    let mut out = None;
    let mut k = 0;
    while k < args.len() {
        match args[k].as_str() {
            "--collection" => {
                let (name, folder) = args[k + 1].split_once('=').expect("--collection NAME=FOLDER");
                collections.push((name.to_string(), PathBuf::from(folder)));
                k += 2;
            }
            "--out" => {
                out = Some(PathBuf::from(&args[k + 1]));
                k += 2;
            }
            other => panic!("unknown argument {other}"),
        }
    }
    if collections.is_empty() {
        let site = site_packages().expect("the venv of scripts/setup.sh (.venv) with example-robot-data and pybullet");
        collections.push(("example-robot-data".into(), site.join("cmeel.prefix/share/example-robot-data/robots")));
        collections.push(("pybullet_data".into(), site.join("pybullet_data")));
    }
    let mut text = String::from(HEADER);
    let mut reasons = String::from("\n## What the tuning chose, and why (per chain)\n\n");
    for (name, folder) in &collections {
        let (table, why, _, _) = collection(name, folder);
        text.push_str(&table);
        let _ = writeln!(reasons, "### {name}\n\n{why}");
    }
    text.push_str(&reasons);
    match out {
        Some(path) => {
            let tmp = path.with_extension("md.tmp");
            std::fs::write(&tmp, &text).expect("write the table");
            std::fs::rename(&tmp, &path).expect("rename the table into place");
            eprintln!("wrote {}", path.display());
        }
        None => print!("{text}"),
    }
}

const HEADER: &str = "# The controller that knows its robot: every chain on the core alone (issue 22)

Written by `cargo run --release --example controller_study -- --out results/controller_study.md`.
Per chain (python/ftc/survey.py's choice of chain and reference: a sine per joint about the middle
of its limits, amplitude 0.3 rad or 0.05 m or a quarter of the range, period 4 s; the plant and
the observer start on it, at its position and velocity, where the survey starts the plant at rest:
a step in velocity that no effort limit follows), the sampled controller at 1 ms on the core plant (src/core/plant.rs:
the URDF's viscous damping integrated exactly, its Coulomb friction with stick-slip). The
controller: the friction of the URDF in its nominal model (b q̂̇ + Fc tanh(q̂̇ / 1 mrad/s)), the
exact sampled observer, the gains `src/core/tuning.rs` chooses for the chain (tracking kp = 500,
kv = 200; observer γ = (8, 28, 7) and ε as listed), its command clipped at the URDF's effort
limits (the observer fed the clipped torque). RMSE of q − q_des over 1 s ≤ t ≤ 4 s (under the
fault over 2 s ≤ t ≤ 4 s, from its onset), the largest over the joints (rad; m on a prismatic
joint). Runs: the proposed law with the plant's friction
as the model's, 10 % above and 10 % below (viscous and Coulomb both); the abrupt fault (Θ = −8
rad/s² on every joint from t = 2 s, rate 12 1/s) under CTC, CTC-ESO and the proposed law with the
friction known. \"Today's controller\" is the paper's (ε = 0.01, forward Euler, no friction
model) on the same plant, as the packaged robot FMUs run now. Spectral radius: the largest over
the check's 5 poses × 3 laws × plant damping ×(1, 0.9, 1.1) of the sampled loop linearised with
the plant's damping, against the bound exp(−½ σ T) (σ the slowest design rate). Targets (issue
22): ≤ 1e-3 with the friction known; with ±10 % ≤ 1e-3 where the largest M⁻¹b ≤ 1e3 1/s and
≤ 1e-2 elsewhere; abrupt CTC > CTC-ESO > proposed. A reference that needs more than 90 % of an
effort limit (inverse dynamics along it with the URDF's friction, b q̇ + Fc sign q̇) is also run scaled into that
(slowed first, then shrunk about its start) in the second table of each collection; the row
meets the targets if the scaled reference does.

";
