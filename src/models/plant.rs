//! The plant FMU of any arm, [`SimulatedArm`], and the paper's, ArmPlant: the paper's 2-DOF arm
//! with friction, disturbance and the two fault profiles, integrated by substeps of at most 1 ms
//! between communication points with the torque held (classical RK4 where the friction is smooth,
//! as the paper's is; the exponential step with stick-slip of core::integrator where a joint has
//! viscous or Coulomb friction, as a robot's from its URDF may).

use super::declaration::{PAPER, PLANT};
use super::entry::ModelEntry;
use super::joints::{read, write};
use super::{pair, torque_limit, two_link_arm};
use crate::core::arm2::TwoLinkArm;
use crate::core::integrator::most_evaluations_per_substep;
use crate::core::num::{Num, Nums};
use crate::core::plant::{ArmState, Plant, PlantError};
use crate::core::sensor::{clip, NoiseSource, PositionSensor};
use crate::core::uncertainty::{FaultTiming, PaperFault, PaperUncertainty, Uncertainty};
use crate::core::work::Work;
use crate::core::{Manipulator, Vector};
use crate::fmu::codec::{StateReader, StateWriter};
use crate::fmu::declaration::Declaration;
use crate::fmu::description::{Experiment, Header, ModelDescription};
use crate::fmu::model::{Exchange, FixedModel, Model, StepRefusal, StepWarning};
use crate::fmu::store::{Values, ValuesMut};
use std::fmt::Debug;
use std::sync::LazyLock;

/// What a plant knows of its arm beyond the variables every plant has: its rigid-body model and
/// what the model leaves out (friction, disturbance, faults), from its parameters.
pub trait TrueArm<const N: usize>: Debug + Clone + PartialEq + Send + 'static {
    /// The declaration's variant (models::declaration::PAPER or CHAIN).
    const VARIANT: u8;
    /// What the arm is built from besides the values (a robot's chain): the model's
    /// [`Model::Resources`].
    type Resources: Copy + Debug + PartialEq + Send + 'static;
    type Arm: Manipulator<N> + Debug + Clone + PartialEq + Send + 'static;
    type Uncertainty: Uncertainty<N> + Debug + Clone + PartialEq + Send + 'static;
    /// The cost of one 1 ms substep without a change of mode, in ns on the bench machine (by
    /// measurement: the plant FMU's 10 s step over 10 000 substeps, of EVALUATIONS_PER_SUBSTEP
    /// evaluations at most), which bounds the work per call (WORK_PER_CALL_NS).
    const SUBSTEP_NS: f64;
    fn arm(resources: Self::Resources, values: Values) -> Result<Self::Arm, String>;
    fn uncertainty(resources: Self::Resources, values: Values) -> Result<Self::Uncertainty, String>;
}

/// Where the plant's variables sit in its values: constants of its declaration.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Slots<const N: usize> {
    tau: [usize; N],
    q: [usize; N],
    q_true: [usize; N],
    qdot: [usize; N],
    zeta: [usize; N],
    kappa: [usize; N],
    q0: [usize; N],
    qdot0: [usize; N],
    noise_std: [usize; N],
    resolution: [usize; N],
    tau_max: [usize; N],
    /// Integer
    seed: usize,
    /// Boolean
    saturate: usize,
}

impl<const N: usize> Slots<N> {
    const fn of(d: &Declaration) -> Self {
        Slots {
            tau: d.slots("tau"),
            q: d.slots("q"),
            q_true: d.slots("q_true"),
            qdot: d.slots("qdot"),
            zeta: d.slots("zeta"),
            kappa: d.slots("kappa"),
            q0: d.slots("q0"),
            qdot0: d.slots("qdot0"),
            noise_std: d.slots("sensor.noise_std"),
            resolution: d.slots("sensor.resolution"),
            tau_max: d.slots("actuator.tau_max"),
            seed: d.slot("sensor.seed", 0),
            saturate: d.slot("actuator.saturate", 0),
        }
    }
}

/// Largest RK4 substep. Chosen by measurement (examples/integrator_study.rs, bench/RESULTS.md):
/// one RK4 step per 1 ms keeps the case-2 closed loop within 1e-12 rad of an 800-substep
/// reference, far below the 1e-9 rad target, at a tenth of the cost of ten substeps; longer
/// communication steps are split into 1 ms substeps.
pub const MAX_SUBSTEP: f64 = 1e-3;

/// The most substeps one fmi2DoStep takes, whatever their cost: a longer step is discarded
/// (fmi2Discard names the limit) rather than keeping the host waiting for minutes.
pub const MAX_SUBSTEPS_PER_CALL: u32 = 1_000_000;
pub const MAX_STEP: f64 = MAX_SUBSTEPS_PER_CALL as f64 * MAX_SUBSTEP;

/// What one call may cost besides: the estimated run time of its work, in ns on the bench machine
/// (each model states its cost per substep or tick). 2.5 s there is about 5 s on a loaded
/// two-core machine, where one 1000 s step of a 7-joint plant took 22 s before.
pub const WORK_PER_CALL_NS: f64 = 2.5e9;

/// Evaluations of the dynamics (core::work) of a substep without a change of mode, at most: the
/// exponential step's start, its three later stages and, with a joint stuck, the holding torques
/// at its end (RK4's four stages are fewer). Changes of mode (stick-slip events and their
/// searches) cost more, and only the meter of a call bounds them: see `work_limit`.
pub const EVALUATIONS_PER_SUBSTEP: u64 = 5;

/// The evaluations a call of `substeps` substeps of an arm of `joints` joints may spend: each
/// substep at its cost without a change of mode, and one substep at its worst (every cap of
/// core::integrator reached) besides. A call that would spend more is discarded where it ran out,
/// naming the step that took at most half of them (core::work), so that a host can go on: the
/// work of a call is bounded whatever its input, where the estimate of a substep is not.
pub const fn work_limit(substeps: u64, joints: usize) -> u64 {
    substeps * EVALUATIONS_PER_SUBSTEP + most_evaluations_per_substep(joints)
}

/// How many pieces of work of `cost_ns` each one call takes: the budget's worth, at least one,
/// at most `most`.
pub(crate) const fn within_budget(cost_ns: f64, most: u64) -> u64 {
    // `as` truncates: the floor of a positive quotient.
    let n = (WORK_PER_CALL_NS / cost_ns) as u64;
    if n < 1 {
        1
    } else if n > most {
        most
    } else {
        n
    }
}

type CorePlant<const N: usize, K> = Plant<N, <K as TrueArm<N>>::Arm, <K as TrueArm<N>>::Uncertainty>;

/// What the FMU adds around the arm: its position sensor and its actuators' limits.
#[derive(Debug, Clone, PartialEq)]
struct Instruments<const N: usize> {
    sensor: PositionSensor<N>,
    torque_limit: Option<Vector<N>>,
}

/// The plant FMU of an arm of N joints whose model `K` gives.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulatedArm<const N: usize, K: TrueArm<N>> {
    plant: CorePlant<N, K>,
    instruments: Instruments<N>,
    state: ArmState<N>,
    noise: NoiseSource,
    /// The sensor's reading at the current communication point: drawn once per point.
    measured: Vector<N>,
    /// What the arm is built from besides the values, for a retune.
    resources: K::Resources,
}

fn configure<const N: usize, K: TrueArm<N>>(
    resources: K::Resources,
    values: Values,
) -> Result<(CorePlant<N, K>, Instruments<N>), String> {
    let slots = &SimulatedArm::<N, K>::SLOTS;
    let r = values.real;
    let arm = K::arm(resources, values)?;
    let uncertainty = K::uncertainty(resources, values)?;
    let torque_limit = torque_limit(values.boolean[slots.saturate], read(r, &slots.tau_max), "actuator.tau_max")?;
    let sensor = PositionSensor { noise_std: read(r, &slots.noise_std), resolution: read(r, &slots.resolution) };
    Ok((Plant { arm, uncertainty, max_substep: MAX_SUBSTEP }, Instruments { sensor, torque_limit }))
}

fn seed<const N: usize, K: TrueArm<N>>(values: Values) -> u64 {
    // The Integer's bit pattern: every seed, negative ones too, is its own sequence.
    values.integer[SimulatedArm::<N, K>::SLOTS.seed] as u32 as u64
}

/// The start state q0, q̇0.
fn start_state<const N: usize, K: TrueArm<N>>(values: Values) -> ArmState<N> {
    let slots = &SimulatedArm::<N, K>::SLOTS;
    ArmState { q: read(values.real, &slots.q0), qdot: read(values.real, &slots.qdot0) }
}

/// The paper's plant: its declaration for the 2-DOF arm.
pub(crate) const PAPER_PLANT: Declaration = Declaration { entries: PLANT, variant: PAPER, joints: 2 };

/// The interface, built and sealed once per process.
pub static DESCRIPTION: LazyLock<ModelDescription> = LazyLock::new(|| {
    let header = Header {
        model_identifier: "ArmPlant".into(),
        description: "2-DOF planar robot arm with friction, disturbance and injected actuator faults (Tran et al., \
                      Actuators 2024, 13, 207), integrated with RK4 substeps between communication points"
            .into(),
        experiment: Experiment { start: 0.0, stop: 30.0, step: 0.001 },
        fixed_internal_step_size: None,
    };
    PAPER_PLANT.describe(header, &super::declaration::PaperFacts).seal(&[]).expect("the declaration passes its checks")
});

/// Slots of the paper's plant parameters beyond those every plant has.
pub(crate) mod paper_slots {
    use super::PAPER_PLANT as D;
    pub const FAULT: usize = D.slot("fault", 0);
    pub const FRICTION: usize = D.slot("friction", 0);
    pub const DISTURBANCE: usize = D.slot("disturbance", 0);
    pub const INCIPIENT_TF: [usize; 2] = D.slots("incipient.Tf");
    pub const INCIPIENT_RATE: [usize; 2] = D.slots("incipient.rate");
    pub const ABRUPT_TF: [usize; 2] = D.slots("abrupt.Tf");
    pub const ABRUPT_RATE: [usize; 2] = D.slots("abrupt.rate");
    pub const ABRUPT_THETA: [usize; 2] = D.slots("abrupt.theta");
    pub const FAULT_SCALE: [usize; 2] = D.slots("fault_scale");
    pub const ARM: [usize; 9] = crate::models::paper_arm_slots(&D);
}

/// The paper's friction, disturbance and faults: the paper's fault profiles with their
/// parameters, each part switchable.
fn paper_uncertainty(values: Values) -> Result<PaperUncertainty, String> {
    use paper_slots::*;
    let r = values.real;
    let fault = match values.integer[FAULT] {
        0 => PaperFault::None,
        1 => PaperFault::Incipient(FaultTiming { onset: pair(r, INCIPIENT_TF), rate: pair(r, INCIPIENT_RATE) }),
        2 => PaperFault::Abrupt {
            timing: FaultTiming { onset: pair(r, ABRUPT_TF), rate: pair(r, ABRUPT_RATE) },
            theta: pair(r, ABRUPT_THETA),
        },
        other => return Err(format!("fault = {other} is not none (0), incipient (1) or abrupt (2)")),
    };
    Ok(PaperUncertainty {
        friction: values.boolean[FRICTION],
        disturbance: values.boolean[DISTURBANCE],
        fault,
        fault_scale: pair(r, FAULT_SCALE),
    })
}

impl<const N: usize, K: TrueArm<N>> SimulatedArm<N, K> {
    /// Where this variant's variables sit in its values.
    const DECLARATION: Declaration = Declaration { entries: PLANT, variant: K::VARIANT, joints: N };
    const SLOTS: Slots<N> = Slots::of(&Self::DECLARATION);
    /// How many slots of each kind its values have.
    const COUNTS: [usize; 3] = Self::DECLARATION.counts();

    /// The substeps one call takes at most: MAX_SUBSTEPS_PER_CALL, fewer for a costly arm.
    pub(crate) const MOST_SUBSTEPS: u64 = within_budget(K::SUBSTEP_NS, MAX_SUBSTEPS_PER_CALL as u64);

    /// The evaluations of the dynamics one call spends at most, whatever its input.
    pub const WORK_LIMIT: u64 = work_limit(Self::MOST_SUBSTEPS, N);

    fn read_sensor(&mut self) {
        self.measured = self.instruments.sensor.measure(&self.state.q, &mut self.noise);
    }

    /// Advances the arm from `time` to `time + h` with the torque input held, then reads the
    /// sensor, unless `hold_reading` (a sampled loop reads it at its ticks only). Its work is
    /// charged to `work`, the meter of the call (a loop's spans its pieces).
    pub(crate) fn integrate(
        &mut self,
        values: Values,
        time: f64,
        h: f64,
        hold_reading: bool,
        work: &mut Work,
    ) -> Result<(), StepRefusal> {
        let substeps = Self::MOST_SUBSTEPS;
        let longest = substeps as f64 * MAX_SUBSTEP;
        if h > longest {
            return Err(StepRefusal::Discard(format!(
                "step size {} s is longer than the {} s this FMU integrates in one call ({substeps} substeps of at most \
                 {} s, about {:.1} s of computation for this {N}-joint arm); take steps of at most {} s",
                Num(h), Num(longest), Num(MAX_SUBSTEP), WORK_PER_CALL_NS.min(substeps as f64 * K::SUBSTEP_NS) * 1e-9, Num(longest)
            )));
        }
        let command = read(values.sized(Self::COUNTS).real, &Self::SLOTS.tau);
        let tau = self.instruments.torque_limit.as_ref().map_or(command, |limit| clip(&command, limit));
        match self.plant.advance_within(time, h, &self.state, &tau, work) {
            Ok(next) => {
                self.state = next;
                if !hold_reading {
                    self.read_sensor();
                }
                Ok(())
            }
            Err(PlantError::NonFinite { t }) | Err(PlantError::SingularInertia { t }) => {
                Err(StepRefusal::Error(format!(
                    "the arm's state would become non-finite at t = {} under tau = {}; it stays at t = {}",
                    Num(t),
                    Nums(tau.as_slice()),
                    Num(time)
                )))
            }
            Err(PlantError::OutOfWork { reached, fits }) => Err(StepRefusal::Discard(format!(
                "the step from t = {} ran out of the {} evaluations of the arm's dynamics (about {:.1} s of computation) \
                 this FMU spends in one call at t = {}: its joints changed between sticking and sliding more often than \
                 the estimate of a step allows for; take steps of at most {} s",
                Num(work.start()),
                work.limit(),
                work.limit() as f64 * K::SUBSTEP_NS / EVALUATIONS_PER_SUBSTEP as f64 * 1e-9,
                Num(reached),
                Num(fits - work.start())
            ))),
        }
    }
}

impl<const N: usize, K: TrueArm<N>> Model for SimulatedArm<N, K> {
    type Resources = K::Resources;

    fn check(resources: K::Resources, values: Values) -> Result<(), String> {
        configure::<N, K>(resources, values).map(|_| ())
    }

    fn initial(resources: K::Resources, values: ValuesMut, _time: f64) -> Result<Self, String> {
        let values = values.as_values();
        let (plant, instruments) = configure::<N, K>(resources, values)?;
        let state = start_state::<N, K>(values);
        let noise = NoiseSource::new(seed::<N, K>(values));
        let mut model = SimulatedArm { plant, instruments, state, noise, measured: state.q, resources };
        // The first draw belongs to t = start.
        model.read_sensor();
        Ok(model)
    }

    fn retune(&mut self, values: Values) -> Result<(), String> {
        (self.plant, self.instruments) = configure::<N, K>(self.resources, values)?;
        Ok(())
    }

    fn update_outputs(&self, values: ValuesMut, time: f64, _: &Exchange) {
        let values = values.sized(Self::COUNTS);
        let x = &self.state;
        // M(q) is positive definite for every checked parameter set, so ζ always exists.
        let zeta = self.plant.lumped_input(time, x).unwrap_or_else(Vector::<N>::zeros);
        let kappa = self.plant.uncertainty.fault_activation(time);
        let slots = &Self::SLOTS;
        let outputs = [
            (&slots.q, self.measured),
            (&slots.q_true, x.q),
            (&slots.qdot, x.qdot),
            (&slots.zeta, zeta),
            (&slots.kappa, kappa),
        ];
        for (slots, value) in outputs {
            write(values.real, slots, &value);
        }
    }

    fn do_step(
        &mut self,
        values: ValuesMut,
        time: f64,
        h: f64,
        _: &Exchange,
    ) -> Result<Option<StepWarning>, StepRefusal> {
        self.integrate(values.as_values(), time, h, false, &mut Work::within(Self::WORK_LIMIT, time)).map(|_| None)
    }

    fn save_state(&self, out: &mut StateWriter) {
        // q, q̇ and the measured q, each per joint: for 2 joints the layout of format version 1.
        let x = &self.state;
        for block in [&x.q, &x.qdot, &self.measured] {
            out.f64s(block.as_slice());
        }
        out.u128(self.noise.position());
    }

    fn restore_state(
        resources: K::Resources,
        values: Values,
        _time: f64,
        input: &mut StateReader,
    ) -> Result<Self, String> {
        let mut joints =
            || -> Result<Vector<N>, String> { Ok(Vector::<N>::from(input.finite_array::<N>("arm state")?)) };
        let (q, qdot, measured) = (joints()?, joints()?, joints()?);
        let position = input.u128("noise generator position")?;
        let (plant, instruments) = configure::<N, K>(resources, values)?;
        Ok(SimulatedArm {
            plant,
            instruments,
            state: ArmState { q, qdot },
            noise: NoiseSource::at(seed::<N, K>(values), position),
            measured,
            resources,
        })
    }
}

/// The paper's 2-DOF arm (eq. 1, m1 … I2, g as parameters) with the paper's friction,
/// disturbance and fault cases (eqs. 2-3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperArm;

impl TrueArm<2> for PaperArm {
    const VARIANT: u8 = PAPER;
    const SUBSTEP_NS: f64 = 800.0;
    type Resources = ();
    type Arm = TwoLinkArm;
    type Uncertainty = PaperUncertainty;

    fn arm(_: (), values: Values) -> Result<TwoLinkArm, String> {
        two_link_arm(values.real, paper_slots::ARM)
    }

    fn uncertainty(_: (), values: Values) -> Result<PaperUncertainty, String> {
        paper_uncertainty(values)
    }
}

/// The plant FMU of the paper's arm.
pub type ArmPlant = SimulatedArm<2, PaperArm>;

impl FixedModel for ArmPlant {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }
}

/// The FMU's overview in its documentation.
const OVERVIEW: &str =
    "The paper's 2-DOF planar arm M(q)q&#776; + C(q,q&#775;)q&#775; + G(q) + Fr(q&#775;) + &tau;d = &tau; with \
            friction, disturbance and an injected actuator fault &Phi; = &kappa;(t &minus; Tf)&Theta;(q, q&#775;, t) \
            added to the acceleration (eqs. 1&ndash;3). <code>fault</code> selects none, the incipient fault of case 1 \
            or the abrupt fault of case 2; each profile keeps its own parameters with the paper's values. The torque \
            input is held over each communication step, which is integrated with classical RK4 in substeps of at most \
            1 ms (split at the fault onsets), so any step size is accurate. <code>q</code> is what the position \
            sensor reports (white noise <code>sensor.noise_std</code> from seed <code>sensor.seed</code>, then encoder \
            quantisation <code>sensor.resolution</code>; ideal by default), <code>q_true</code> the true position; \
            <code>actuator.saturate</code> clips the torque input to <code>actuator.tau_max</code>.";

pub const ENTRY: ModelEntry = ModelEntry::of::<ArmPlant>(OVERVIEW);
