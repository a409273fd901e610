//! The work of a step stays within the bound the FMU states, whatever its input (issue 23, item
//! 1): torques at, one ulp beside and 1e-12 beside the Coulomb limit of joints at rest, through
//! the robot plant, its saturated actuator and the robot closed loop, for 2 and 12 joints. The
//! work is counted (evaluations of the arm's dynamics, core::work), never timed: each call spends
//! at most its `WORK_LIMIT`, a Discard is followed by success with the step it names, and a joint
//! held by exactly its friction costs what a held joint costs (no search, no chattering).

use crate::host::FmuState;
use crate::host::{last_message, longest_step, scratch_root, Host, Model, Pair, Status, Version, DISCARD, OK};
use ftc_fmu::core::work::evaluations_on_this_thread;
use ftc_fmu::models::plant::{EVALUATIONS_PER_SUBSTEP, MAX_SUBSTEP};
use ftc_fmu::models::robot::{self, RobotClosedLoop, RobotPlant, RobotSpec, Role};
use proptest::prelude::*;
use std::path::PathBuf;
use std::sync::Mutex;

/// A horizontal arm of `n` links: every joint turns about z, along gravity, so that nothing but
/// the torque and the friction acts on a joint at rest (the "axes along gravity").
fn planar_urdf(n: usize) -> String {
    let mut text = format!("<robot name=\"planar{n}\"><link name=\"l0\"/>\n");
    for k in 1..=n {
        text.push_str(&format!(
            "<link name=\"l{k}\"><inertial><origin xyz=\"0.1 0 0\"/><mass value=\"{}\"/>\
             <inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.02\"/></inertial></link>\
             <joint name=\"j{k}\" type=\"revolute\"><parent link=\"l{}\"/><child link=\"l{k}\"/>\
             <origin xyz=\"0.2 0 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" effort=\"50\" velocity=\"2\"/></joint>\n",
            2.0 - 0.1 * k as f64,
            k - 1
        ));
    }
    text + "</robot>"
}

/// The planar arm of `n` joints as the packager makes it, and a resources folder holding it as
/// its FMUs carry it.
fn planar(n: usize) -> (RobotSpec, PathBuf) {
    let name = format!("Planar{n}");
    let file = format!("planar{n}.urdf");
    let spec = RobotSpec::new(&file, &planar_urdf(n), Some(&name), None).expect("the planar arm is a valid URDF");
    let dir = scratch_root().join(format!("ftc-fmu-work-bound-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(robot::URDF_RESOURCE), &spec.urdf).unwrap();
    std::fs::write(dir.join(robot::SETTINGS_RESOURCE), spec.settings()).unwrap();
    (spec, dir)
}

/// An FMI 2.0 instance of a robot FMU on the test host (freed on drop), its calls expected OK
/// except the steps, whose status and work the tests judge.
struct Instance {
    host: Box<dyn Host>,
}

impl Instance {
    fn new(role: Role, joints: usize, name: &str) -> Instance {
        let (spec, resources) = planar(joints);
        let model = Model::of_robot(spec, role, Some(&resources));
        Instance { host: Pair { version: Version::Fmi2, model }.instantiate(name) }
    }

    fn message(&self) -> String {
        last_message(self.host.name())
    }

    fn set_reals(&self, values: &[(String, f64)]) {
        let names: Vec<&str> = values.iter().map(|(n, _)| n.as_str()).collect();
        let x: Vec<f64> = values.iter().map(|(_, x)| *x).collect();
        assert_eq!(self.host.set_f64(&names, &x), OK, "{}", self.message());
    }

    fn set_boolean(&self, name: &str, x: bool) {
        assert_eq!(self.host.set_bool(&[name], &[x]), OK, "{}", self.message());
    }

    fn initialise(&self) {
        self.host.initialise();
    }

    fn get_real(&self, name: &str) -> f64 {
        self.host.get_f64(&[name])[0]
    }

    /// One doStep and the evaluations of the dynamics it did.
    fn step(&self, t: f64, h: f64) -> (Status, u64) {
        let before = evaluations_on_this_thread();
        let status = self.host.do_step(t, h).status;
        (status, evaluations_on_this_thread() - before)
    }

    fn save(&self) -> FmuState {
        let mut s = FmuState::NULL;
        assert_eq!(self.host.get_state_into(&mut s), OK, "{}", self.message());
        s
    }

    fn restore(&self, s: FmuState) {
        assert_eq!(self.host.set_state(s), OK, "{}", self.message());
    }

    fn free(&self, mut s: FmuState) {
        assert_eq!(self.host.free_state_raw(&mut s), OK, "{}", self.message());
    }
}

/// `name[1]` … `name[n]` set to `values`.
fn per_joint(name: &str, values: &[f64]) -> Vec<(String, f64)> {
    values.iter().enumerate().map(|(i, &x)| (format!("{name}[{}]", i + 1), x)).collect()
}

/// The evaluations a step of `h` from t = 0 takes without a change of mode: the FMU's estimate
/// of it, the regular work of its substeps.
fn estimate(h: f64) -> u64 {
    (h / MAX_SUBSTEP).ceil() as u64 * EVALUATIONS_PER_SUBSTEP
}

/// The work bound each robot FMU states for one call, in evaluations of the dynamics.
fn work_limit(role: Role, joints: usize) -> u64 {
    let period = 1e-3; // the controller's default sample_period
    match (role, joints) {
        (Role::Plant, 2) => RobotPlant::<2>::WORK_LIMIT,
        (Role::Plant, 12) => RobotPlant::<12>::WORK_LIMIT,
        (Role::ClosedLoop, 2) => RobotClosedLoop::<2>::budget(period).1,
        (Role::ClosedLoop, 12) => RobotClosedLoop::<12>::budget(period).1,
        _ => unreachable!("the tests use 2 and 12 joints"),
    }
}

/// The worst work per call seen by any test here: against the FMU's bound (done / bound), and
/// against the regular work of the step taken, that of its substeps without a change of mode
/// (done / estimate).
static WORST: Mutex<[(f64, String); 2]> = Mutex::new([(0.0, String::new()), (0.0, String::new())]);

fn note_ratio(done: u64, limit: u64, h: f64, what: &str) {
    let ratios = [done as f64 / limit as f64, done as f64 / estimate(h) as f64];
    let mut worst = WORST.lock().unwrap();
    for (k, against) in ["bound", "estimate"].iter().enumerate() {
        if ratios[k] > worst[k].0 {
            worst[k] = (ratios[k], what.to_string());
            eprintln!(
                "work_bound: worst done / {against} so far {:.4}: {done} evaluations in {h} s ({what})",
                ratios[k]
            );
        }
    }
}

/// A step from `t` over `h` within the bound: OK, or Discard naming a shorter step that then
/// succeeds from the state before (restored), itself within the bound; every output finite.
/// Returns the time reached.
fn bounded_step(f: &Instance, role: Role, joints: usize, t: f64, h: f64, what: &str) -> f64 {
    let limit = work_limit(role, joints);
    let saved = f.save();
    let (status, done) = f.step(t, h);
    assert!(done <= limit, "{what}: a step of {h} s did {done} evaluations, beyond the bound of {limit}");
    note_ratio(done, limit, h, what);
    let reached = match status {
        OK => t + h,
        DISCARD => {
            let message = f.message();
            let named = longest_step(&message);
            assert!(named > 0.0 && named < h, "{what}: {message}");
            f.restore(saved);
            let (status, done) = f.step(t, named);
            assert_eq!(status, OK, "{what}: the step of {named} s a Discard named: {}", f.message());
            assert!(done <= limit, "{what}: the named step of {named} s did {done} evaluations, beyond {limit}");
            note_ratio(done, limit, named, what);
            t + named
        }
        other => panic!("{what}: status {other:?} for a step of {h} s: {}", f.message()),
    };
    f.free(saved);
    let prefix = if role == Role::ClosedLoop { "plant." } else { "" };
    for k in 1..=joints {
        for name in ["q_true", "qdot"] {
            let x = f.get_real(&format!("{prefix}{name}[{k}]"));
            assert!(x.is_finite(), "{what}: {prefix}{name}[{k}] = {x} at t = {reached}");
        }
    }
    reached
}

/// A robot FMU of `joints` joints, its arm at rest at `q0` (in radians) with Coulomb friction
/// `coulomb` on every joint; `tau_max` saturates the plant's actuators there; `prefix` is
/// "plant." in a closed loop.
fn arm_at_rest(role: Role, joints: usize, name: &str, coulomb: f64, q0: &[f64], tau_max: Option<&[f64]>) -> Instance {
    let f = Instance::new(role, joints, name);
    let prefix = if role == Role::ClosedLoop { "plant." } else { "" };
    f.set_reals(&per_joint(&format!("{prefix}friction.coulomb"), &vec![coulomb; joints]));
    f.set_reals(&per_joint(&format!("{prefix}q0"), q0));
    if let Some(limits) = tau_max {
        f.set_boolean(&format!("{prefix}actuator.saturate"), true);
        f.set_reals(&per_joint(&format!("{prefix}actuator.tau_max"), limits));
    }
    f.initialise();
    f
}

/// An issue's case: a step far beyond the budget is discarded up front, before any work, naming
/// the longest step, and from the state before (restored) that step returns OK within the bound.
/// Returns the evaluations it did.
fn longest_step_within_the_bound(f: &Instance, role: Role, joints: usize, what: &str) -> (f64, u64) {
    let saved = f.save();
    let (status, done) = f.step(0.0, 1e7);
    assert_eq!((status, done), (DISCARD, 0), "{what}: {}", f.message());
    let longest = longest_step(&f.message());
    f.restore(saved);
    f.free(saved);
    let (status, done) = f.step(0.0, longest);
    assert_eq!(status, OK, "{what}: the step of {longest} s the Discard named: {}", f.message());
    let limit = work_limit(role, joints);
    assert!(done <= limit, "{what}: {done} evaluations for a step of {longest} s, beyond the bound of {limit}");
    // The meter sees the step: at least one evaluation of the dynamics per substep.
    let substeps = (longest / MAX_SUBSTEP).floor() as u64;
    assert!(done >= substeps, "{what}: {done} evaluations counted for the {substeps} substeps of {longest} s");
    note_ratio(done, limit, longest, what);
    (longest, done)
}

/// A plant's case of the issue: a joint held by its friction costs what a held joint costs, the
/// estimate of the step, not a search for a change of mode in every substep.
fn longest_step_within_its_estimate(f: &Instance, joints: usize, what: &str) {
    let (longest, done) = longest_step_within_the_bound(f, Role::Plant, joints, what);
    assert!(
        done <= estimate(longest),
        "{what}: {done} evaluations for a step of {longest} s estimated at {} ({:.1} a substep)",
        estimate(longest),
        done as f64 / (longest / MAX_SUBSTEP)
    );
}

/// 2 joints, friction.coulomb = 1, tau = (1, 0): joint 1's torque is exactly its friction. At
/// this q0 the stick-slip solve sent it sliding by a rounding, where it could not move: before,
/// every 1 ms substep located its "stop" 16 times by 40 halvings each (3300 evaluations, not 5).
#[test]
fn a_joint_whose_torque_is_exactly_its_friction_costs_what_a_held_joint_costs() {
    let q0 = [0.3, -0.7];
    let f = arm_at_rest(Role::Plant, 2, "exactly-at-friction", 1.0, &q0, None);
    f.set_reals(&per_joint("tau", &[1.0, 0.0]));
    longest_step_within_its_estimate(&f, 2, "2 joints, tau = (1, 0)");
    // Held by exactly its friction, it has not moved by a bit (stuck or sliding, q̈ = 0).
    assert_eq!([f.get_real("q_true[1]"), f.get_real("q_true[2]")], q0);
    assert_eq!([f.get_real("qdot[1]"), f.get_real("qdot[2]")], [0.0, 0.0]);
}

/// The same through a saturated actuator: tau = (50, -50) clipped to tau_max = 1 = the friction.
#[test]
fn a_saturated_actuator_at_the_friction_costs_what_a_held_joint_costs() {
    let f = arm_at_rest(Role::Plant, 2, "saturated-at-friction", 1.0, &[0.0, 0.0], Some(&[1.0, 1.0]));
    f.set_reals(&per_joint("tau", &[50.0, -50.0]));
    longest_step_within_its_estimate(&f, 2, "2 joints, tau = (50, -50) saturated at 1");
    assert_eq!([f.get_real("qdot[1]"), f.get_real("qdot[2]")], [0.0, 0.0]);
}

/// 12 joints, tau = (+1, -1, ...) = their friction: the longest step its budget pays for (35.5 s,
/// "about 2.5 s") took about 320 s.
#[test]
fn twelve_joints_at_their_friction_cost_what_held_joints_cost() {
    let f = arm_at_rest(Role::Plant, 12, "twelve-at-friction", 1.0, &[0.0; 12], None);
    let tau: Vec<f64> = (0..12).map(|i| if i % 2 == 0 { 1.0 } else { -1.0 }).collect();
    f.set_reals(&per_joint("tau", &tau));
    longest_step_within_its_estimate(&f, 12, "12 joints, tau = (+1, -1, ...)");
}

/// The closed loop with plant.friction.coulomb = plant.actuator.tau_max = 1, saturated, towards
/// controller.q_ref = (0.5, -1.5): the plant's torque sits at its friction for the whole step,
/// which was still running after 20 s. The longest step returns OK, within the loop's bound.
#[test]
fn a_closed_loop_saturated_at_the_friction_stays_within_its_bound() {
    let f = arm_at_rest(Role::ClosedLoop, 2, "loop-at-friction", 1.0, &[0.0, 0.0], Some(&[1.0, 1.0]));
    f.set_reals(&per_joint("controller.q_ref", &[0.5, -1.5]));
    longest_step_within_the_bound(&f, Role::ClosedLoop, 2, "closed loop, saturated at the friction");
}

/// The torques of the fuzz relative to the friction: exactly at it, one ulp either side, 1e-12
/// relative either side.
fn near_the_friction(coulomb: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(coulomb),
        Just(coulomb.next_up()),
        Just(coulomb.next_down()),
        Just(coulomb * (1.0 + 1e-12)),
        Just(coulomb * (1.0 - 1e-12)),
    ]
}

#[derive(Clone, Copy, Debug)]
enum Through {
    /// The plant, its torque set directly.
    Plant,
    /// The plant, its torque ±50 clipped by its actuator's tau_max, set near the friction.
    Saturated,
    /// The closed loop, its plant's actuator saturated near the friction.
    ClosedLoop,
}

/// A case of the fuzz: per joint a torque near ±F_c, a starting position, and the steps taken.
#[derive(Debug)]
struct Case {
    joints: usize,
    through: Through,
    coulomb: f64,
    torque: Vec<f64>,
    q0: Vec<f64>,
    steps: Vec<f64>,
}

fn case() -> impl Strategy<Value = Case> {
    let through = prop_oneof![Just(Through::Plant), Just(Through::Saturated), Just(Through::ClosedLoop)];
    (prop_oneof![Just(2usize), Just(12usize)], through, prop_oneof![Just(1.0), Just(0.3), Just(7.0)]).prop_flat_map(
        |(joints, through, coulomb)| {
            let torque = proptest::collection::vec((near_the_friction(coulomb), any::<bool>()), joints)
                .prop_map(|v| v.into_iter().map(|(x, negative)| if negative { -x } else { x }).collect::<Vec<_>>());
            let q0 = proptest::collection::vec(prop_oneof![Just(0.0), -1.0..1.0f64], joints);
            // Short and long steps; 1e7 s is refused up front.
            let longest = if joints == 12 { 2.0 } else { 20.0 };
            let step = prop_oneof![Just(1e-3), Just(0.0137), 0.05..longest, Just(1e7)];
            let steps = proptest::collection::vec(step, 1..4);
            (Just(joints), Just(through), Just(coulomb), torque, q0, steps).prop_map(
                |(joints, through, coulomb, torque, q0, steps)| Case { joints, through, coulomb, torque, q0, steps },
            )
        },
    )
}

fn run(case: &Case, name: &str) {
    let Case { joints, through, coulomb, torque, q0, steps } = case;
    let what = format!("{joints} joints through {through:?}, torques {torque:?}");
    let magnitudes: Vec<f64> = torque.iter().map(|x| x.abs()).collect();
    let (role, f) = match through {
        Through::Plant => {
            let f = arm_at_rest(Role::Plant, *joints, name, *coulomb, q0, None);
            f.set_reals(&per_joint("tau", torque));
            (Role::Plant, f)
        }
        Through::Saturated => {
            let f = arm_at_rest(Role::Plant, *joints, name, *coulomb, q0, Some(&magnitudes));
            let command: Vec<f64> = torque.iter().map(|x| 50.0 * x.signum()).collect();
            f.set_reals(&per_joint("tau", &command));
            (Role::Plant, f)
        }
        Through::ClosedLoop => {
            let f = arm_at_rest(Role::ClosedLoop, *joints, name, *coulomb, q0, Some(&magnitudes));
            // The reference a torque's sign away from the start, so that the loop saturates.
            let reference: Vec<f64> = q0.iter().zip(torque).map(|(q, x)| q + 1.5 * x.signum()).collect();
            f.set_reals(&per_joint("controller.q_ref", &reference));
            (Role::ClosedLoop, f)
        }
    };
    let mut t = 0.0;
    for &h in steps {
        t = bounded_step(&f, role, *joints, t, h, &what);
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: if cfg!(feature = "slow-tests") { 200 } else { 12 },
        ..ProptestConfig::default()
    })]

    /// Torques at and around ±F_c for 2 and 12 joints, through the plant, its saturated actuator
    /// and the closed loop: every call within the FMU's bound, a Discard followed by success with
    /// the step it names.
    #[test]
    fn torques_at_the_friction_never_break_the_work_bound(case in case()) {
        run(&case, "fuzz");
    }
}
