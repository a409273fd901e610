//! The controller FMU of any arm, [`SampledController`], and the paper's, ArmController: the ESO
//! (eq. 5) and the three control laws (eq. 16, Appendix A) on the controller's own nominal model
//! of the arm (the 2-DOF arm's parameters, or a URDF's chain), as a sampled controller with its
//! own period (`sample_period`), whatever the host's communication step. Beyond the paper:
//! bandwidth forms of the gains, a low-pass on the proposed law's innovation term, torque limits,
//! a smooth start of the reference, and compensation of a one-sample input delay (`input_delay`).
//!
//! Ticks fall at t0 + k·sample_period (t0: where initialisation ended). At a communication point
//! that is a tick, `tau` is the law on the q set there (direct feedthrough); between ticks the
//! command of the last tick is held. A step runs the ticks in [t, t + h): one forward-Euler step
//! of the observer each, with q and the torque the plant receives (`tau` at t) held.

use super::declaration::{CONTROLLER, PAPER};
use super::entry::ModelEntry;
use super::joints::{read, write};
use super::presets::PRESETS;
use super::{torque_limit, two_link_arm};
use crate::core::arm2::TwoLinkArm;
use crate::core::control::{Command, ControlLaw, Controller, LowPass, Sampling, TrackingGains};
use crate::core::eso::{EsoGains, EsoState};
use crate::core::friction::NominalFriction;
use crate::core::num::Num;
use crate::core::sampled::SampleClock;
use crate::core::trajectory::{PaperTrajectory, Ramp, Reference, Trajectory};
use crate::core::{Manipulator, Vector};
use crate::fmu::codec::{StateReader, StateWriter};
use crate::fmu::declaration::Declaration;
use crate::fmu::description::{Experiment, Header, ModelDescription};
use crate::fmu::model::{Exchange, FixedModel, Model, StepRefusal, StepWarning};
use crate::fmu::store::{Values, ValuesMut};
use crate::fmu::xml::ssp::parameter_set;
use std::cell::Cell;
use std::fmt::Debug;
use std::marker::PhantomData;
use std::sync::LazyLock;

/// What a controller knows of its arm beyond the variables every controller has: its nominal
/// model (the paper's m1 … I2, or a URDF's chain with a payload), and the built-in trajectory
/// that `reference` = 1 selects, if the arm has one.
pub trait NominalArm<const N: usize>: Debug + Clone + PartialEq + Send + 'static {
    /// The declaration's variant (models::declaration::PAPER or CHAIN).
    const VARIANT: u8;
    /// What the nominal model is built from besides the values (a robot's chain): the model's
    /// [`Model::Resources`].
    type Resources: Copy + Debug + PartialEq + Send + 'static;
    type Arm: Manipulator<N> + Debug + Clone + PartialEq + Send + 'static;
    /// The cost of one tick (law and observer step), in ns on the bench machine (by measurement:
    /// the controller FMU's 10 s step over 10 000 ticks), which bounds the work per call.
    const TICK_NS: f64;
    fn nominal(resources: Self::Resources, values: Values) -> Result<Self::Arm, String>;
    fn trajectory(t: f64) -> Option<Reference<N>>;
}

/// Where the controller's variables sit in its values: constants of its declaration, the same
/// code for the paper's arm and any chain.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Slots<const N: usize> {
    q: [usize; N],
    q_ref: [usize; N],
    qdot_ref: [usize; N],
    qddot_ref: [usize; N],
    tau: [usize; N],
    q_hat: [usize; N],
    qdot_hat: [usize; N],
    zeta_hat: [usize; N],
    q_des: [usize; N],
    e: [usize; N],
    tau_max: [usize; N],
    eso_gain: [usize; 3],
    kp_used: usize,
    kv_used: usize,
    sample_period: usize,
    gammas: [usize; 3],
    epsilon: usize,
    kp: usize,
    kv: usize,
    omega_o: usize,
    omega_c: usize,
    tau_f: usize,
    ramp_time: usize,
    // Integers
    law: usize,
    reference: usize,
    observer_form: usize,
    gain_form: usize,
    input_delay: usize,
    // Booleans
    saturate: usize,
}

impl<const N: usize> Slots<N> {
    const fn of(d: &Declaration) -> Self {
        Slots {
            q: d.slots("q"),
            q_ref: d.slots("q_ref"),
            qdot_ref: d.slots("qdot_ref"),
            qddot_ref: d.slots("qddot_ref"),
            tau: d.slots("tau"),
            q_hat: d.slots("q_hat"),
            qdot_hat: d.slots("qdot_hat"),
            zeta_hat: d.slots("zeta_hat"),
            q_des: d.slots("q_des"),
            e: d.slots("e"),
            tau_max: d.slots("tau_max"),
            eso_gain: d.slots("eso_gain"),
            kp_used: d.slot("kp_used", 0),
            kv_used: d.slot("kv_used", 0),
            sample_period: d.slot("sample_period", 0),
            gammas: [d.slot("gamma1", 0), d.slot("gamma2", 0), d.slot("gamma3", 0)],
            epsilon: d.slot("epsilon", 0),
            kp: d.slot("kp", 0),
            kv: d.slot("kv", 0),
            omega_o: d.slot("omega_o", 0),
            omega_c: d.slot("omega_c", 0),
            tau_f: d.slot("tau_f", 0),
            ramp_time: d.slot("ramp_time", 0),
            law: d.slot("law", 0),
            reference: d.slot("reference", 0),
            observer_form: d.slot("observer_form", 0),
            gain_form: d.slot("gain_form", 0),
            input_delay: d.slot("input_delay", 0),
            saturate: d.slot("saturate", 0),
        }
    }
}

/// Selector codes of observer_form, gain_form and reference.
const PAPER_FORM: i32 = 1;
const BANDWIDTH: i32 = 2;
const EXTERNAL: i32 = 2;

/// The most ticks one fmi2DoStep takes (1000 s at the default 1 ms), fewer where the ticks cost
/// more than the budget of a call (plant::WORK_PER_CALL_NS): a longer step is discarded, naming
/// the limit, rather than keeping the host waiting.
pub const MAX_TICKS_PER_CALL: u64 = 1_000_000;

/// Warnings given once per instance (bits of `Dynamic::warned`).
const WARNED_OFF_GRID: u8 = 1;
const WARNED_JACOBI: u8 = 2;
const WARNED_DELAY_STEP: u8 = 4;

/// What the parameters make of the controller.
#[derive(Debug, Clone, PartialEq)]
struct Config<const N: usize, A> {
    core: Controller<N, A>,
    external_reference: bool,
    ramp_time: f64,
    sample_period: f64,
    /// The q received at a tick is the one of the tick before (input_delay = 1).
    delayed_input: bool,
}

/// Everything that evolves, and what the FMU state saves.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Dynamic<const N: usize> {
    clock: SampleClock,
    eso: EsoState<N>,
    low_pass: LowPass<N>,
    /// Where the reference ramp starts: the q of the first tick.
    ramp_from: Vector<N>,
    /// The command held between ticks; with input_delay = 1, also the torque the plant applies
    /// over the current sample (it was published at its start).
    held: Vector<N>,
    warned: u8,
}

impl<const N: usize> Dynamic<N> {
    fn started(&self) -> bool {
        self.clock.ticks > 0
    }
}

/// The controller FMU of an arm of N joints whose nominal model `K` gives.
#[derive(Debug, Clone, PartialEq)]
pub struct SampledController<const N: usize, K: NominalArm<N>> {
    config: Config<N, K::Arm>,
    dynamic: Dynamic<N>,
    /// The command behind the current outputs, keyed by the measurement it was made for, so
    /// that the step after a read does not evaluate the model a second time.
    last: Cell<Option<(Vector<N>, Command<N>)>>,
    /// What the nominal model is built from besides the values, for a retune.
    resources: K::Resources,
    arm: PhantomData<K>,
}

fn configure<const N: usize, K: NominalArm<N>>(
    resources: K::Resources,
    values: Values,
) -> Result<Config<N, K::Arm>, String> {
    let slots = &SampledController::<N, K>::SLOTS;
    let (r, integer, boolean) = (values.real, values.integer, values.boolean);
    let arm = K::nominal(resources, values)?;
    // The step limit of a triple pole at −ω is exactly 2/ω; the closed form for the cubic's
    // roots would be off by ~0.1 % at this defective root.
    let (observer, step_limit) = match integer[slots.observer_form] {
        PAPER_FORM => {
            let gains = EsoGains::from_gammas(slots.gammas.map(|slot| r[slot]), r[slots.epsilon])?;
            (gains, gains.euler_step_limit())
        }
        BANDWIDTH => (EsoGains::bandwidth(r[slots.omega_o])?, 2.0 / r[slots.omega_o]),
        other => return Err(format!("observer_form = {other} is not paper (1) or bandwidth (2)")),
    };
    let sample_period = r[slots.sample_period];
    if !(sample_period > 0.0 && sample_period < step_limit) {
        return Err(format!(
            "sample_period = {} s is not below the forward-Euler stability limit {} s of the observer \
             (a1 = {}, a2 = {}, a3 = {}): the observer would diverge; lower sample_period, or the observer's \
             bandwidth (with observer_form = bandwidth, omega_o must stay below 2/sample_period = {} rad/s)",
            Num(sample_period),
            Num(step_limit),
            Num(observer.a1),
            Num(observer.a2),
            Num(observer.a3),
            Num(2.0 / sample_period)
        ));
    }
    let tracking = match integer[slots.gain_form] {
        PAPER_FORM => TrackingGains::new(r[slots.kp], r[slots.kv])?,
        BANDWIDTH => TrackingGains::bandwidth(r[slots.omega_c])?,
        other => return Err(format!("gain_form = {other} is not paper (1) or bandwidth (2)")),
    };
    let external_reference = match integer[slots.reference] {
        PAPER_FORM if K::trajectory(0.0).is_some() => false,
        PAPER_FORM => {
            return Err(
                "reference = 1 (the paper's trajectory) exists for the paper's arm only: use external (2)".into()
            )
        }
        EXTERNAL => true,
        other => return Err(format!("reference = {other} is not paper (1) or external (2)")),
    };
    let law = match integer[slots.law] {
        1 => ControlLaw::Ctc,
        2 => ControlLaw::CtcEso,
        3 => ControlLaw::Proposed,
        other => return Err(format!("law = {other} is not CTC (1), CTC_ESO (2) or Proposed (3)")),
    };
    let delayed_input = match integer[slots.input_delay] {
        0 => false,
        1 => true,
        other => return Err(format!("input_delay = {other} is not 0 or 1 (samples)")),
    };
    let torque_limit = torque_limit(boolean[slots.saturate], read(r, &slots.tau_max), "tau_max")?;
    let core = Controller {
        arm,
        law,
        tracking,
        observer,
        filter_time_constant: r[slots.tau_f],
        torque_limit,
        friction: NominalFriction::none(),
        sampling: Sampling::euler(sample_period),
    };
    Ok(Config { core, external_reference, ramp_time: r[slots.ramp_time], sample_period, delayed_input })
}

impl<const N: usize, K: NominalArm<N>> SampledController<N, K> {
    /// Where this variant's variables sit in its values.
    const DECLARATION: Declaration = Declaration { entries: CONTROLLER, variant: K::VARIANT, joints: N };
    const SLOTS: Slots<N> = Slots::of(&Self::DECLARATION);
    /// How many slots of each kind its values have.
    const COUNTS: [usize; 3] = Self::DECLARATION.counts();

    /// The ticks one call takes at most: MAX_TICKS_PER_CALL, fewer for a costly arm.
    pub(crate) const MOST_TICKS: u64 = super::plant::within_budget(K::TICK_NS, MAX_TICKS_PER_CALL);

    /// The controller's clock: its period and the ticks taken.
    pub fn clock(&self) -> SampleClock {
        self.dynamic.clock
    }

    fn from_parts(resources: K::Resources, values: Values, dynamic: Dynamic<N>) -> Result<Self, String> {
        let config = configure::<N, K>(resources, values)?;
        Ok(SampledController { config, dynamic, last: Cell::new(None), resources, arm: PhantomData })
    }

    fn started(&self) -> bool {
        self.dynamic.started()
    }

    /// The observer state to use with the measurement q: until the first tick, x̂1 follows the
    /// q set last, so that the a2 (q − x̂1) term is zero at the start wherever the plant starts.
    fn observer_at(d: &Dynamic<N>, q: &Vector<N>) -> EsoState<N> {
        let eso = d.eso;
        if d.started() {
            eso
        } else {
            EsoState { position: *q, ..eso }
        }
    }

    /// The tracked reference at t: the paper's trajectory or the external inputs, blended over
    /// ramp_time from the q of the first tick (until then, the q set last).
    fn reference(&self, d: &Dynamic<N>, values: Values, q: &Vector<N>, t: f64) -> Reference<N> {
        let (r, slots) = (values.real, &Self::SLOTS);
        let built_in = if self.config.external_reference { None } else { K::trajectory(t) };
        let target = built_in.unwrap_or_else(|| Reference {
            position: read(r, &slots.q_ref),
            velocity: read(r, &slots.qdot_ref),
            acceleration: read(r, &slots.qddot_ref),
        });
        let from = if d.started() { d.ramp_from } else { *q };
        Ramp { from, start: d.clock.start, duration: self.config.ramp_time }.apply(t, target)
    }

    /// With input_delay = 1, at a tick t: the measurement y is q one sample ago. The observer
    /// advances over that sample fed y and the torque the plant applied; the measurement now is
    /// predicted as x̂1 + ν with the innovation ν = y − x̂1 of the sample; the law acts on that
    /// prediction, with the compensator term a2 ν, against the reference at t + sample_period,
    /// when the plant will receive the torque. Returns the advanced observer and the command.
    fn predicted(&self, d: &Dynamic<N>, values: Values, y: &Vector<N>, t: f64) -> Option<(EsoState<N>, Command<N>)> {
        let (core, period) = (&self.config.core, self.config.sample_period);
        let eso = Self::observer_at(d, y);
        let applied = core.applied(&eso, y, &d.held, &d.low_pass)?;
        let advanced = core.observe(&eso, y, &applied, period);
        let predicted = advanced.position + (y - eso.position);
        let command = core.command(&advanced, &predicted, &self.reference(d, values, y, t + period), &d.low_pass)?;
        Some((advanced, command))
    }

    /// The command to step with at a tick on this communication point: the one behind the
    /// outputs the master read, or, after a restored state, the same rebuilt from that torque.
    fn applied_command(&self, values: Values, eso: &EsoState<N>) -> Option<Command<N>> {
        let (r, slots) = (values.real, &Self::SLOTS);
        let (q, tau) = (read(r, &slots.q), read(r, &slots.tau));
        match self.last.get() {
            Some((x1, command)) if x1 == q && command.torque == tau => Some(command),
            _ => self.config.core.applied(eso, &q, &tau, &self.dynamic.low_pass),
        }
    }

    /// Adds `text` to the advice of this step, once per instance for each kind (`flag`).
    fn warn_once(&mut self, flag: u8, advice: &mut Option<String>, text: impl FnOnce() -> String) {
        if self.dynamic.warned & flag == 0 {
            self.dynamic.warned |= flag;
            let text = text();
            match advice {
                Some(a) => {
                    a.push_str("; ");
                    a.push_str(&text);
                }
                None => *advice = Some(text),
            }
        }
    }

    fn warnings_for(&mut self, time: f64, h: f64, ticks: u64, exchange: &Exchange) -> Option<StepWarning> {
        let clock = self.dynamic.clock;
        let period = self.config.sample_period;
        let mut advice = None;
        // A step within the communication-point tolerance (a master's closing step to reach its
        // stop time, the rounding of its sum of steps) takes no tick and deserves no word.
        let rounding = h <= clock.tolerance(time + h);
        let off_grid = !clock.due_at(time) || ticks == 0 || !clock.after(ticks).due_at(time + h);
        if off_grid && !rounding {
            self.warn_once(WARNED_OFF_GRID, &mut advice, || {
                format!(
                    "the step from t = {} to {} does not run from tick to tick of sample_period = {} s: between ticks \
                 the controller holds the command of the last tick (zero-order hold), and the plant receives it only \
                 at the next communication point; communicate at multiples of sample_period to avoid the lag",
                    Num(time),
                    Num(time + h),
                    Num(period)
                )
            });
        }
        if exchange.inputs_changed_since_read && !self.config.delayed_input {
            self.warn_once(WARNED_JACOBI, &mut advice, || {
                format!(
                    "q changed after tau was last read at t = {}: this master hands over inputs after reading the \
                 outputs (Jacobi), so the torque the plant receives was computed from the previous q and the observer \
                 is fed a torque other than the one applied; set input_delay = 1 to compensate",
                    Num(time)
                )
            });
        }
        if self.config.delayed_input && ticks != 1 && !rounding {
            self.warn_once(WARNED_DELAY_STEP, &mut advice, || {
                format!(
                    "input_delay = 1 compensates a delay of one sample and assumes a communication step of sample_period = {} s; \
                 this step of {} s takes {ticks} ticks",
                    Num(period),
                    Num(h)
                )
            });
        }
        advice.map(StepWarning)
    }
}

impl<const N: usize, K: NominalArm<N>> Model for SampledController<N, K> {
    type Resources = K::Resources;

    fn check(resources: K::Resources, values: Values) -> Result<(), String> {
        configure::<N, K>(resources, values).map(|_| ())
    }

    fn initial(resources: K::Resources, values: ValuesMut, time: f64) -> Result<Self, String> {
        let values = values.as_values();
        let config = configure::<N, K>(resources, values)?;
        // x̂2(0) = 0, ζ̂(0) = 0; x̂1 follows q until the first tick (observer_at).
        let q = read(values.real, &Self::SLOTS.q);
        let dynamic = Dynamic {
            clock: SampleClock::new(time, config.sample_period),
            eso: EsoState::start(&q),
            low_pass: LowPass::start(),
            ramp_from: q,
            held: Vector::<N>::zeros(),
            warned: 0,
        };
        Ok(SampledController { config, dynamic, last: Cell::new(None), resources, arm: PhantomData })
    }

    fn retune(&mut self, values: Values) -> Result<(), String> {
        self.config = configure::<N, K>(self.resources, values)?;
        self.last.set(None);
        Ok(())
    }

    fn update_outputs(&self, values: ValuesMut, time: f64, exchange: &Exchange) {
        let values = values.sized(Self::COUNTS);
        let q = read(values.real, &Self::SLOTS.q);
        let config = &self.config;
        let d = &self.dynamic;
        let reference = self.reference(d, values.as_values(), &q, time);
        let eso = Self::observer_at(d, &q);
        // The reference at a tick is taken at the master's time, which is the tick's up to rounding.
        let command = if !d.clock.due_at(time) {
            None
        } else if config.delayed_input {
            // A Jacobi master reads right after the step, before handing over the new q: it gets
            // the command that step published. A new q (or the first sample) is predicted from.
            (exchange.inputs_set || !d.started())
                .then(|| self.predicted(d, values.as_values(), &q, time).map(|p| p.1))
                .flatten()
        } else {
            config.core.command(&eso, &q, &reference, &self.dynamic.low_pass)
        };
        // Between ticks (and for a Jacobi read with input_delay = 1) the held command; M(x1) is
        // positive definite for every checked model, so a law always gives one at a tick.
        let tau = command.map_or(d.held, |c| c.torque);
        self.last.set(command.filter(|_| !config.delayed_input).map(|c| (q, c)));
        let (slots, r) = (&Self::SLOTS, values.real);
        let outputs = [
            (&slots.tau, tau),
            (&slots.q_hat, eso.position),
            (&slots.qdot_hat, eso.velocity),
            (&slots.zeta_hat, eso.unknown_input),
            (&slots.q_des, reference.position),
            (&slots.e, q - reference.position),
        ];
        for (slots, value) in outputs {
            write(r, slots, &value);
        }
        let o = &config.core.observer;
        for (&slot, value) in slots.eso_gain.iter().zip([o.a1, o.a2, o.a3]) {
            r[slot] = value;
        }
        r[slots.kp_used] = config.core.tracking.kp;
        r[slots.kv_used] = config.core.tracking.kv;
    }

    fn do_step(
        &mut self,
        values: ValuesMut,
        time: f64,
        h: f64,
        exchange: &Exchange,
    ) -> Result<Option<StepWarning>, StepRefusal> {
        let values = values.as_values().sized(Self::COUNTS);
        let clock = self.dynamic.clock;
        let period = self.config.sample_period;
        let ticks = ticks_within_cap(&clock, time, h, Self::MOST_TICKS)?;
        // Ticks must stay apart in double precision: at times this large they no longer would.
        if 4.0 * f64::EPSILON * (time + h).abs() > 0.25 * period {
            return Err(StepRefusal::Error(format!(
                "at t = {} the time resolution of double precision is coarser than a quarter of sample_period = {} s: \
                 the controller cannot tell its ticks apart; start the experiment nearer to t = 0",
                Num(time + h),
                Num(period)
            )));
        }
        let (r, slots) = (values.real, &Self::SLOTS);
        let q = read(r, &slots.q);
        // The torque the plant receives over this step: the output at `time`, as the master read it.
        let received = read(r, &slots.tau);
        let ends_between_ticks = !clock.after(ticks).due_at(time + h);
        let on_tick = clock.due_at(time);
        let core = &self.config.core;
        let mut next = self.dynamic;
        if on_tick {
            // A master that adds up its steps drifts from k·T by rounding: the tick grid follows
            // its communication points, so that the drift never accumulates into a lost tick.
            next.clock.start += time - clock.next();
        }
        if !self.started() && ticks > 0 {
            // The first sample: the observer and the reference ramp start from the q of the first tick.
            next.eso.position = q;
            next.ramp_from = q;
        }
        for k in 0..ticks {
            let tick_time = clock.instant(clock.ticks + k);
            if k == 0 && on_tick && self.config.delayed_input {
                let (advanced, command) = self.predicted(&next, values, &q, time).ok_or_else(|| non_finite(time, h))?;
                next.eso = advanced;
                next.low_pass = next.low_pass.advance(&command, period, core.filter_time_constant);
                next.held = command.torque;
            } else if k == 0 && on_tick {
                // The tick of this communication point (eq. 16): the torque the master read.
                let command = self.applied_command(values, &next.eso).ok_or_else(|| non_finite(time, h))?;
                next.eso = core.observe(&next.eso, &q, &command, period);
                next.low_pass = next.low_pass.advance(&command, period, core.filter_time_constant);
                next.held = command.torque;
            } else {
                // A tick inside the step: q and the torque the plant receives are held. Where the
                // step ends between ticks, the last tick's command is what the outputs hold.
                if k + 1 == ticks && ends_between_ticks {
                    let reference = self.reference(&next, values, &q, tick_time);
                    next.held = core
                        .command(&next.eso, &q, &reference, &next.low_pass)
                        .ok_or_else(|| non_finite(time, h))?
                        .torque;
                }
                let command =
                    core.applied(&next.eso, &q, &received, &next.low_pass).ok_or_else(|| non_finite(time, h))?;
                next.eso = core.observe(&next.eso, &q, &command, period);
                next.low_pass = next.low_pass.advance(&command, period, core.filter_time_constant);
            }
            next.clock.ticks += 1;
        }
        if !(next.eso.is_finite() && next.held.iter().all(|x| x.is_finite())) {
            return Err(non_finite(time, h));
        }
        let warning = self.warnings_for(time, h, ticks, exchange);
        next.warned = self.dynamic.warned;
        self.dynamic = next;
        self.last.set(None);
        Ok(warning)
    }

    fn save_state(&self, out: &mut StateWriter) {
        // Per joint in blocks, as for 2 joints since format version 1: x̂1, x̂2, ζ̂, the low-pass's
        // previous and α, the ramp's start, the clock's start, the held command.
        let d = &self.dynamic;
        let (e, l) = (&d.eso, &d.low_pass);
        for block in [&e.position, &e.velocity, &e.unknown_input, &l.previous] {
            out.f64s(block.as_slice());
        }
        out.f64(l.alpha);
        out.f64s(d.ramp_from.as_slice());
        out.f64(d.clock.start);
        out.f64s(d.held.as_slice());
        out.u64(d.clock.ticks);
        out.u8(d.warned);
    }

    fn restore_state(
        resources: K::Resources,
        values: Values,
        time: f64,
        input: &mut StateReader,
    ) -> Result<Self, String> {
        let mut joints =
            || -> Result<Vector<N>, String> { Ok(Vector::<N>::from(input.finite_array::<N>("controller state")?)) };
        let (position, velocity, unknown_input, previous) = (joints()?, joints()?, joints()?, joints()?);
        let alpha = input.finite("controller state")?;
        let ramp_from = Vector::<N>::from(input.finite_array::<N>("controller state")?);
        let clock_start = input.finite("controller state")?;
        let held = Vector::<N>::from(input.finite_array::<N>("controller state")?);
        let ticks = input.u64("the tick count")?;
        let warned = input.u8("the warnings given")?;
        if !(0.0..=1.0).contains(&alpha) {
            return Err(format!("the low-pass factor {} lies outside [0, 1]", Num(alpha)));
        }
        if warned > (WARNED_OFF_GRID | WARNED_JACOBI | WARNED_DELAY_STEP) {
            return Err(format!("the warning flags {warned} are not ones this controller sets"));
        }
        let mut model = Self::from_parts(
            resources,
            values,
            Dynamic {
                clock: SampleClock { start: clock_start, period: 0.0, ticks },
                eso: EsoState { position, velocity, unknown_input },
                low_pass: LowPass { previous, alpha },
                ramp_from,
                held,
                warned,
            },
        )?;
        model.dynamic.clock.period = model.config.sample_period;
        model.dynamic.clock.consistent_at(time)?;
        Ok(model)
    }
}

/// The ticks a step from `time` over `h` takes, or fmi2Discard naming the longest step when they
/// are more than the `most` one call may take.
pub(crate) fn ticks_within_cap(clock: &SampleClock, time: f64, h: f64, most: u64) -> Result<u64, StepRefusal> {
    let ticks = clock.ticks_in(time, h);
    if ticks > most {
        return Err(StepRefusal::Discard(format!(
            "step size {} s spans more ticks of sample_period = {} s than the {most} this FMU takes in one call; \
             take steps of at most {} s",
            Num(h),
            Num(clock.period),
            Num(most as f64 * clock.period)
        )));
    }
    Ok(ticks)
}

fn non_finite(time: f64, h: f64) -> StepRefusal {
    StepRefusal::Error(format!(
        "the observer state would become non-finite before t = {}; it stays at t = {}",
        Num(time + h),
        Num(time)
    ))
}

/// The paper's 2-DOF arm: its nominal model is the parameters m1 … I2, g, and it has the paper's
/// trajectory (eq. 17) built in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperArm;

/// The paper's controller: its declaration for the 2-DOF arm.
pub(crate) const PAPER_CONTROLLER: Declaration = Declaration { entries: CONTROLLER, variant: PAPER, joints: 2 };

/// The interface, built and sealed once per process.
pub static DESCRIPTION: LazyLock<ModelDescription> = LazyLock::new(|| {
    let header = Header {
        model_identifier: "ArmController".into(),
        description: "Extended state observer and computed-torque fault-tolerant controller for a 2-DOF robot arm \
                      (Tran et al., Actuators 2024, 13, 207)"
            .into(),
        experiment: Experiment { start: 0.0, stop: 30.0, step: 0.001 },
        fixed_internal_step_size: Some(PAPER_CONTROLLER.start("sample_period", 0)),
    };
    PAPER_CONTROLLER
        .describe(header, &super::declaration::PaperFacts)
        .seal(&[])
        .expect("the declaration passes its checks")
});

impl NominalArm<2> for PaperArm {
    const VARIANT: u8 = PAPER;
    const TICK_NS: f64 = 60.0;
    type Resources = ();
    type Arm = TwoLinkArm;

    fn nominal(_: (), values: Values) -> Result<TwoLinkArm, String> {
        const ARM: [usize; 9] = super::paper_arm_slots(&PAPER_CONTROLLER);
        two_link_arm(values.real, ARM)
    }

    fn trajectory(t: f64) -> Option<Reference<2>> {
        Some(PaperTrajectory.at(t))
    }
}

/// The controller FMU of the paper's arm.
pub type ArmController = SampledController<2, PaperArm>;

impl FixedModel for ArmController {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }
}

/// The FMU's overview in its documentation.
const OVERVIEW: &str = "The extended state observer (ESO, eq. 5) estimates the joint velocities and the lumped \
            unknown input (friction, disturbance and actuator fault) from measured positions alone; a computed-torque \
            controller uses these estimates. <code>law</code> selects plain CTC, CTC with the traditional ESO \
            compensator (Appendix A), or the paper's proposed compensator (eq. 16). The torque <code>tau</code> \
            depends directly on the input <code>q</code>: set <code>q</code>, then read <code>tau</code>, then step. \
            It is a sampled controller with its own period <code>sample_period</code> (1 ms, the paper's 1 kHz): any \
            communication step runs the ticks in its interval, one forward-Euler step of the observer each, with \
            <code>q</code> and <code>tau</code> held; between ticks the last command is held. Until the first step the \
            observer's position estimate follows the <code>q</code> set last, so set <code>q</code> before stepping. \
            Masters that hand over inputs after stepping (Jacobi, e.g. libcosim) should set <code>input_delay</code> = 1: \
            the controller then compensates the one-sample delay. Selectors are Integers (codes in their \
            descriptions). Beyond the paper (defaults keep it): \
            bandwidth forms of the observer and tracking gains (<code>observer_form</code>, <code>omega_o</code>, \
            <code>gain_form</code>, <code>omega_c</code>), a low-pass on the proposed law's innovation term \
            (<code>tau_f</code>), torque limits with the observer fed the clipped torque (<code>saturate</code>, \
            <code>tau_max</code>), and a smooth start of the reference (<code>ramp_time</code>). Tuning presets \
            ship as SSP parameter sets in <code>resources/presets/</code>.";

pub const ENTRY: ModelEntry = ModelEntry { resources: presets, ..ModelEntry::of::<ArmController>(OVERVIEW) };

/// The tuning presets, as SSP parameter sets under resources/presets/.
fn presets() -> Vec<(String, Vec<u8>)> {
    PRESETS
        .iter()
        .map(|p| {
            let set = p.parameter_set(&DESCRIPTION, "", p.name).expect("the presets name parameters of the controller");
            (format!("presets/{}.ssv", p.name), parameter_set(&set).into_bytes())
        })
        .collect()
}
