//! The interface of the controller and the plant FMUs, declared once and crossed with an arm's
//! joints: the paper's FMUs are these declarations for its 2-DOF arm (variant [`PAPER`]), a
//! robot's FMUs the same for its URDF chain ([`CHAIN`]). Entries keep the order of the paper's
//! value references: append, never reorder or rename (users' models wire to these names).
//!
//! Dependencies say what the code computes each output from (see `update_outputs` in
//! controller.rs and plant.rs); tests/dependencies.rs perturbs every known through the C ABI and
//! checks that exactly the declared outputs move.

use crate::fmu::declaration::{Entry, Facts};

/// The paper's 2-DOF arm: its closed-form parameters, switches and fitted signs.
pub const PAPER: u8 = 1 << 0;
/// Arms from a URDF.
pub const CHAIN: u8 = 1 << 1;

/// Keys of per-joint starts a URDF supplies (see [`ArmFacts`]).
pub const EFFORT: &str = "effort";
pub const DAMPING: &str = "damping";
pub const FRICTION: &str = "friction";
/// 0 for a chain: the paper's values were fitted to its arm.
pub const ZERO: &str = "zero";
/// Key of a vector start a URDF supplies: gravity in the chain's base frame.
pub const GRAVITY: &str = "gravity";

/// What the observer gains in effect are computed from.
const OBSERVER_GAINS: &[&str] = &["gamma1", "gamma2", "gamma3", "epsilon", "observer_form", "omega_o"];
/// What the measured position adds to the true one: the sensor's noise and quantisation.
const SENSOR: &[&str] = &["sensor.noise_std[i]", "sensor.seed", "sensor.resolution[i]"];
/// What the lumped unknown input −M⁻¹(Fr + τd) + Φ is computed from at a communication point.
const LUMPED_INPUT: &[&str] = &[
    "time",
    "m1",
    "m2",
    "l1",
    "l2",
    "r1",
    "r2",
    "I1",
    "I2",
    "g",
    "friction",
    "disturbance",
    "fault",
    "incipient.Tf",
    "incipient.rate",
    "abrupt.Tf",
    "abrupt.rate",
    "abrupt.theta",
    "fault_scale",
    "payload.mass",
    "payload.com",
    "gravity",
    "friction.viscous",
    "friction.coulomb",
    "incipient.theta",
];
const LUMPED_INPUT_AT_START: &[&str] = &[
    "time",
    "q0",
    "qdot0",
    "m1",
    "m2",
    "l1",
    "l2",
    "r1",
    "r2",
    "I1",
    "I2",
    "g",
    "friction",
    "disturbance",
    "fault",
    "incipient.Tf",
    "incipient.rate",
    "abrupt.Tf",
    "abrupt.rate",
    "abrupt.theta",
    "fault_scale",
    "payload.mass",
    "payload.com",
    "gravity",
    "friction.viscous",
    "friction.coulomb",
    "incipient.theta",
];
/// What the fault activation κ(t − Tf) is computed from.
const FAULT_TIMING: &[&str] =
    &["time", "fault", "incipient.Tf[i]", "incipient.rate[i]", "abrupt.Tf[i]", "abrupt.rate[i]"];

#[rustfmt::skip]
pub const CONTROLLER: &[Entry] = &[
    Entry::real("q").per_joint().input().unit("rad")
        .describe("Measured position of joint {i}"),
    Entry::real("q_ref").per_joint().input().unit("rad")
        .describe("External reference position of joint {i} (used when reference = external)"),
    Entry::real("qdot_ref").per_joint().input().unit("rad/s")
        .describe("External reference velocity of joint {i} (used when reference = external)"),
    Entry::real("qddot_ref").per_joint().input().unit("rad/s2")
        .describe("External reference acceleration of joint {i} (used when reference = external)"),
    Entry::real("tau").per_joint().output().unit("N.m").depends_on(&["q", "q_ref", "qdot_ref", "qddot_ref", "time", "parameters"])
        .describe("Commanded torque of joint {i}, from q at this communication point; hold it over the step"),
    Entry::real("q_hat").per_joint().output().unit("rad").depends_on(&["q[i]"])
        .describe("Observer estimate of the position of joint {i} at this communication point"),
    Entry::real("qdot_hat").per_joint().output().unit("rad/s")
        .describe("Observer estimate of the velocity of joint {i} at this communication point"),
    Entry::real("zeta_hat").per_joint().output().unit("rad/s2")
        .describe("Observer estimate of the lumped unknown input (disturbance + fault) acting on joint {i}"),
    Entry::real("q_des").per_joint().output().unit("rad").depends_on(&["q[i]", "q_ref[i]", "time", "reference", "ramp_time"])
        .describe("Reference position of joint {i} being tracked at this communication point"),
    Entry::real("e").per_joint().output().unit("rad").depends_on(&["q[i]", "q_des[i]"])
        .describe("Tracking error q[{i}] - q_des[{i}]"),
    Entry::real("gamma1").parameter().tunable().start(&[8.0]).min(0.0)
        .describe("Observer gain gamma1: a1 = gamma1/epsilon (eq. 5); s^3 + gamma1 s^2 + gamma2 s + gamma3 must be Hurwitz"),
    Entry::real("gamma2").parameter().tunable().start(&[28.0]).min(0.0)
        .describe("Observer gain gamma2: a2 = gamma2/epsilon^2 (eq. 5)"),
    Entry::real("gamma3").parameter().tunable().start(&[7.0]).min(0.0)
        .describe("Observer gain gamma3: a3 = gamma3/epsilon^3 (eq. 5)"),
    Entry::real("epsilon").parameter().tunable().start(&[0.01]).range(0.0, 1.0)
        .describe("Observer bandwidth parameter epsilon, 0 < epsilon < 1 (smaller is faster)"),
    Entry::real("kp").parameter().tunable().start(&[500.0]).min(0.0).unit("1/s2")
        .describe("Proportional gain of the computed-torque law"),
    Entry::real("kv").parameter().tunable().start(&[200.0]).min(0.0).unit("1/s")
        .describe("Velocity gain of the computed-torque law"),
    Entry::real("m1").parameter().start(&[1.5]).min(0.0).unit("kg").only(PAPER)
        .describe("Nominal mass of link 1 used by the controller"),
    Entry::real("m2").parameter().start(&[1.3]).min(0.0).unit("kg").only(PAPER)
        .describe("Nominal mass of link 2 used by the controller"),
    Entry::real("l1").parameter().start(&[1.0]).min(0.0).unit("m").only(PAPER)
        .describe("Nominal length of link 1 used by the controller"),
    Entry::real("l2").parameter().start(&[0.8]).min(0.0).unit("m").only(PAPER)
        .describe("Nominal length of link 2 used by the controller"),
    Entry::real("r1").parameter().start(&[0.5]).min(0.0).unit("m").only(PAPER)
        .describe("Nominal distance from joint 1 to the centre of mass of link 1"),
    Entry::real("r2").parameter().start(&[0.4]).min(0.0).unit("m").only(PAPER)
        .describe("Nominal distance from joint 2 to the centre of mass of link 2"),
    Entry::real("I1").parameter().start(&[1.0]).min(0.0).unit("kg.m2").only(PAPER)
        .describe("Nominal moment of inertia of link 1 about its centre of mass"),
    Entry::real("I2").parameter().start(&[0.8]).min(0.0).unit("kg.m2").only(PAPER)
        .describe("Nominal moment of inertia of link 2 about its centre of mass"),
    Entry::real("g").parameter().start(&[9.81]).min(0.0).unit("m/s2").only(PAPER)
        .describe("Nominal gravitational acceleration"),
    Entry::integer("law").parameter().tunable().start(&[3.0]).range(1.0, 3.0)
        .describe("Control law: 1 = CTC (computed torque on the velocity estimate, no compensation), 2 = CTC_ESO (the traditional ESO compensator -M*zeta_hat, Appendix A), 3 = Proposed (-M*(a2*(q - q_hat) + zeta_hat), eq. 16)"),
    Entry::integer("reference").parameter().start(&[1.0]).range(1.0, 2.0).only(PAPER)
        .describe("Reference source: 1 = paper (the paper's desired trajectory xd(t)), 2 = external (the inputs q_ref, qdot_ref, qddot_ref)"),
    Entry::integer("reference").parameter().start(&[2.0]).range(2.0, 2.0).only(CHAIN)
        .describe("Reference: 2 = external (the inputs q_ref, qdot_ref, qddot_ref); the paper's trajectory (1) exists for the paper's arm only"),
    Entry::integer("observer_form").parameter().tunable().start(&[1.0]).range(1.0, 2.0)
        .describe("Observer gains: 1 = paper (a_i = gamma_i/epsilon^i, eq. 5), 2 = bandwidth (a1 = 3 omega_o, a2 = 3 omega_o^2, a3 = omega_o^3: all poles at -omega_o)"),
    Entry::real("omega_o").parameter().tunable().start(&[150.0]).min(0.0).unit("rad/s")
        .describe("Observer bandwidth, used when observer_form = bandwidth"),
    Entry::integer("gain_form").parameter().tunable().start(&[1.0]).range(1.0, 2.0)
        .describe("Tracking gains: 1 = paper (kp and kv as given), 2 = bandwidth (kp = omega_c^2, kv = 2 omega_c: a critically damped double pole at -omega_c)"),
    Entry::real("omega_c").parameter().tunable().start(&[70.0]).min(0.0).unit("rad/s")
        .describe("Tracking bandwidth, used when gain_form = bandwidth"),
    Entry::real("tau_f").parameter().tunable().min(0.0).unit("s")
        .describe("Time constant of a first-order low-pass on the proposed law's a2 (q - q_hat) term (0 = no filter)"),
    Entry::boolean("saturate").parameter().tunable()
        .describe("Clip the commanded torque to [-tau_max, tau_max]; the observer is fed the clipped torque"),
    Entry::real("tau_max").per_joint().parameter().tunable().start(&[150.0]).min(0.0).unit("N.m").start_from(EFFORT)
        .describe("Torque limit of joint {i} (when saturate)"),
    Entry::real("ramp_time").parameter().min(0.0).unit("s")
        .describe("The reference blends from the q of the first tick (until then, the q set last) into the tracked one (the paper's trajectory or the external inputs) over this time, with continuous position, velocity and acceleration (0 = no blend)"),
    Entry::real("eso_gain").vector(3).calculated().unit("1/s|1/s2|1/s3").depends_on(OBSERVER_GAINS)
        .describe("Observer gain a1 in effect|Observer gain a2 in effect|Observer gain a3 in effect"),
    Entry::real("kp_used").calculated().unit("1/s2").depends_on(&["kp", "gain_form", "omega_c"])
        .describe("Proportional gain in effect"),
    Entry::real("kv_used").calculated().unit("1/s").depends_on(&["kv", "gain_form", "omega_c"])
        .describe("Velocity gain in effect"),
    Entry::real("sample_period").parameter().start(&[0.001]).range(1e-06, 1.0).unit("s")
        .describe("The controller's own sample period: it ticks at startTime + n*sample_period whatever the communication step; the observer takes one forward-Euler step per tick, which must stay below its stability limit"),
    Entry::integer("input_delay").parameter().range(0.0, 1.0)
        .describe("Samples by which the measured q lags: 0 = the q set at a communication point is q at that point (a Gauss-Seidel master), 1 = it is q one sample earlier (a Jacobi master such as libcosim's, or a computation delay), and the controller compensates"),
    Entry::real("payload.mass").parameter().unit("kg").only(CHAIN)
        .describe("Payload mass the controller's nominal model carries at the tip link {tip}"),
    Entry::real("payload.com").vector(3).parameter().unit("m").only(CHAIN)
        .describe("Payload centre of mass in the nominal model, x in the frame of the tip link {tip}|Payload centre of mass in the nominal model, y in the frame of the tip link {tip}|Payload centre of mass in the nominal model, z in the frame of the tip link {tip}"),
    Entry::real("gravity").vector(3).parameter().start(&[0.0, 0.0, -9.81]).start_from(GRAVITY).unit("m/s2").only(CHAIN)
        .describe("Acceleration of free fall in the nominal model, x in the base frame {base} (URDF convention)|Acceleration of free fall in the nominal model, y in the base frame {base} (URDF convention)|Acceleration of free fall in the nominal model, z in the base frame {base} (URDF convention)"),
];

#[rustfmt::skip]
pub const PLANT: &[Entry] = &[
    Entry::real("tau").per_joint().input().unit("N.m")
        .describe("Torque applied at joint {i}, held over the step"),
    Entry::real("q").per_joint().output().unit("rad").depends_on(SENSOR).initially(&["q0[i]", "sensor.noise_std[i]", "sensor.seed", "sensor.resolution[i]"])
        .describe("Measured position of joint {i}: the true position with the sensor's noise and quantisation (none by default)"),
    Entry::real("qdot").per_joint().output().unit("rad/s").initially(&["qdot0[i]"])
        .describe("True velocity of joint {i} (not available to a velocity-free controller)"),
    Entry::real("zeta").per_joint().output().unit("rad/s2").depends_on(LUMPED_INPUT).initially(LUMPED_INPUT_AT_START)
        .describe("True lumped unknown input D + Phi acting on the acceleration of joint {i}, D = -M^-1 (Fr + tau_d); compare with the controller's zeta_hat[{i}]"),
    Entry::real("kappa").per_joint().output().depends_on(FAULT_TIMING)
        .describe("Fault activation kappa of joint {i}: 0 before the fault time, then 1 - exp(-rate (t - Tf)) (eq. 3)"),
    Entry::real("m1").parameter().start(&[1.5]).min(0.0).unit("kg").only(PAPER)
        .describe("Mass of link 1"),
    Entry::real("m2").parameter().start(&[1.3]).min(0.0).unit("kg").only(PAPER)
        .describe("Mass of link 2"),
    Entry::real("l1").parameter().start(&[1.0]).min(0.0).unit("m").only(PAPER)
        .describe("Length of link 1"),
    Entry::real("l2").parameter().start(&[0.8]).min(0.0).unit("m").only(PAPER)
        .describe("Length of link 2"),
    Entry::real("r1").parameter().start(&[0.5]).min(0.0).unit("m").only(PAPER)
        .describe("Distance from joint 1 to the centre of mass of link 1"),
    Entry::real("r2").parameter().start(&[0.4]).min(0.0).unit("m").only(PAPER)
        .describe("Distance from joint 2 to the centre of mass of link 2"),
    Entry::real("I1").parameter().start(&[1.0]).min(0.0).unit("kg.m2").only(PAPER)
        .describe("Moment of inertia of link 1 about its centre of mass"),
    Entry::real("I2").parameter().start(&[0.8]).min(0.0).unit("kg.m2").only(PAPER)
        .describe("Moment of inertia of link 2 about its centre of mass"),
    Entry::real("g").parameter().start(&[9.81]).min(0.0).unit("m/s2").only(PAPER)
        .describe("Gravitational acceleration"),
    Entry::real("q0").per_joint().parameter().unit("rad")
        .describe("Initial position of joint {i}"),
    Entry::real("qdot0").per_joint().parameter().unit("rad/s")
        .describe("Initial velocity of joint {i}"),
    Entry::boolean("friction").parameter().start(&[1.0]).only(PAPER)
        .describe("Joint friction Fr(qdot) acts (eq. 2)"),
    Entry::boolean("disturbance").parameter().start(&[1.0]).only(PAPER)
        .describe("External disturbance tau_d(q, t) acts (eq. 2)"),
    Entry::integer("fault").parameter().range(0.0, 2.0)
        .describe("Which actuator fault acts: 0 = none, 1 = incipient (state-dependent Theta, the paper's case 1), 2 = abrupt (constant Theta, case 2)"),
    Entry::real("incipient.Tf").per_joint().parameter().start(&[15.0, 20.0]).min(0.0).unit("s")
        .describe("Onset time of the incipient fault on joint {i}"),
    Entry::real("incipient.rate").per_joint().parameter().start(&[8.0]).min(0.0).unit("1/s")
        .describe("Growth rate of the incipient fault on joint {i}"),
    Entry::real("abrupt.Tf").per_joint().parameter().start(&[10.0]).min(0.0).unit("s")
        .describe("Onset time of the abrupt fault on joint {i}"),
    Entry::real("abrupt.rate").per_joint().parameter().start(&[12.0]).min(0.0).unit("1/s")
        .describe("Growth rate of the abrupt fault on joint {i}"),
    Entry::real("abrupt.theta").per_joint().parameter().start(&[-8.0, -9.0]).unit("rad/s2").start_from(ZERO)
        .describe("Size Theta of the abrupt fault on joint {i} (sign fitted to Table 2)"),
    Entry::real("fault_scale").per_joint().parameter().start(&[1.0]).only(PAPER)
        .describe("Multiplier on the fault function Theta of joint {i}; -1 flips the fitted signs"),
    Entry::real("q_true").per_joint().output().unit("rad").initially(&["q0[i]"])
        .describe("True position of joint {i} (q[{i}] is what the sensor reports)"),
    Entry::real("sensor.noise_std").per_joint().parameter().min(0.0).unit("rad")
        .describe("Standard deviation of the white Gaussian noise on the measured position of joint {i} (one draw per communication point)"),
    Entry::integer("sensor.seed").parameter().start(&[1.0])
        .describe("Seed of the sensor noise generator (ChaCha8): equal seeds give equal noise sequences"),
    Entry::real("sensor.resolution").per_joint().parameter().min(0.0).unit("rad")
        .describe("Encoder resolution of joint {i}: the measured position is rounded to a multiple of it after the noise (0 = ideal)"),
    Entry::boolean("actuator.saturate").parameter()
        .describe("The actuators clip the torque input to [-actuator.tau_max, actuator.tau_max]"),
    Entry::real("actuator.tau_max").per_joint().parameter().start(&[150.0]).min(0.0).unit("N.m").start_from(EFFORT)
        .describe("Torque limit of the actuator of joint {i} (when actuator.saturate)"),
    Entry::real("payload.mass").parameter().unit("kg").only(CHAIN)
        .describe("Payload mass the true arm carries at the tip link {tip}"),
    Entry::real("payload.com").vector(3).parameter().unit("m").only(CHAIN)
        .describe("Payload centre of mass, x in the frame of the tip link {tip}|Payload centre of mass, y in the frame of the tip link {tip}|Payload centre of mass, z in the frame of the tip link {tip}"),
    Entry::real("gravity").vector(3).parameter().start(&[0.0, 0.0, -9.81]).start_from(GRAVITY).unit("m/s2").only(CHAIN)
        .describe("Acceleration of free fall, x in the base frame {base} (URDF convention)|Acceleration of free fall, y in the base frame {base} (URDF convention)|Acceleration of free fall, z in the base frame {base} (URDF convention)"),
    Entry::real("friction.viscous").per_joint().parameter().min(0.0).unit("N.m.s/rad").only(CHAIN).start_from(DAMPING)
        .describe("Viscous friction coefficient of joint {i} (URDF dynamics damping)"),
    Entry::real("friction.coulomb").per_joint().parameter().min(0.0).unit("N.m").only(CHAIN).start_from(FRICTION)
        .describe("Coulomb friction of joint {i} (URDF dynamics friction)"),
    Entry::real("incipient.theta").per_joint().parameter().unit("rad/s2").only(CHAIN)
        .describe("Constant size Theta of the incipient fault on joint {i}: the paper's state-dependent Theta belongs to its 2-DOF arm"),
];

/// What the declaration needs to know of one joint of an arm.
#[derive(Debug, Clone, Default)]
pub struct JointFacts {
    /// The URDF joint's name (a chain's descriptions name it); None for the paper's arm.
    pub name: Option<String>,
    pub prismatic: bool,
    pub effort: Option<f64>,
    pub damping: f64,
    pub friction: f64,
}

/// What the declaration needs to know of a URDF arm: its joints, the tip and base links that
/// some descriptions name, and gravity in the base frame (the base may be turned against the
/// URDF's root, as an arm on a torso is).
#[derive(Debug, Clone)]
pub struct ArmFacts {
    pub joints: Vec<JointFacts>,
    pub tip: String,
    pub base: String,
    pub gravity: [f64; 3],
}

/// A joint unit for a prismatic joint: metres for radians, newtons for newton-metres.
fn linear(unit: &str) -> &str {
    match unit {
        "rad" => "m",
        "rad/s" => "m/s",
        "rad/s2" => "m/s2",
        "N.m" => "N",
        "N.m.s/rad" => "N.s/m",
        other => other,
    }
}

impl Facts for ArmFacts {
    fn joint_label(&self, i: usize) -> Option<&str> {
        self.joints[i].name.as_deref()
    }
    fn joint_unit<'a>(&self, i: usize, unit: &'a str) -> &'a str {
        if self.joints[i].prismatic {
            linear(unit)
        } else {
            unit
        }
    }
    fn joint_start(&self, i: usize, key: &str) -> Option<f64> {
        let joint = &self.joints[i];
        match key {
            EFFORT => joint.effort.filter(|x| *x > 0.0),
            DAMPING => Some(joint.damping),
            FRICTION => Some(joint.friction),
            ZERO => Some(0.0),
            _ => None,
        }
    }
    fn vector_start(&self, k: usize, key: &str) -> Option<f64> {
        (key == GRAVITY).then(|| self.gravity[k])
    }
    fn place(&self, text: &str) -> String {
        text.replace("{tip}", &self.tip).replace("{base}", &self.base)
    }
}

/// The paper's arm: the declared starts, no joint names, link 2 its tip.
pub struct PaperFacts;

impl Facts for PaperFacts {
    fn place(&self, text: &str) -> String {
        text.replace("{tip}", "link 2").replace("{base}", "base")
    }
}
