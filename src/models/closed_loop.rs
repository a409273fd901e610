//! A controller and a plant composed in-process, the way python/ftc_master.py wires the two FMUs
//! (plant q → controller q, controller tau → plant tau, at every tick: get q, set q, get tau, set
//! tau, step both), run at the controller's sample period inside each communication step. A
//! master that only wants the loop's answer steps it coarsely and pays for no FMI call per tick.
//!
//! [`ClosedLoop`] is that loop for any controller and plant of N joints built from the shared
//! declarations: the paper's ArmClosedLoop FMU here ([`PaperWiring`]), a robot's
//! `<NAME>ClosedLoop` in robot.rs. Its values are laid out by [`layout`] (the controller's slots,
//! the plant's, then the monitor's): the description is composed by it (fmu/compose.rs) and the
//! parts get their views of the loop's values by it, read and written with their own slot
//! constants; nothing is copied between the loop and its parts.

use super::controller::{self as c, NominalArm, SampledController};
use super::declaration::{CONTROLLER, PLANT};
use super::entry::ModelEntry;
use super::joints::{read, write};
use super::plant::{self as p, SimulatedArm, TrueArm};
use crate::core::monitor::{Monitor, MonitorSettings};
use crate::core::work::Work;
use crate::fmu::codec::{StateReader, StateWriter};
use crate::fmu::compose::{compose, Layout, Part, Wire};
use crate::fmu::declaration::{Declaration, Entry, NoFacts, ALL_VARIANTS};
use crate::fmu::description::{Experiment, Header, ModelDescription};
use crate::fmu::model::{Exchange, FixedModel, Model, StepRefusal, StepWarning};
use crate::fmu::store::{Values, ValuesMut};
use std::fmt::Debug;
use std::sync::LazyLock;

/// What the monitor's metrics of joint i are taken from: its tracking error, its torque, the
/// window, the fault onset (the earliest Tf of the active fault).
const ERROR_IN_WINDOW: &[&str] = &["controller.q_des[i]", "plant.q_true[i]", "monitor.start", "time"];
const TORQUE_IN_WINDOW: &[&str] = &["controller.tau[i]", "monitor.start", "time"];
const RECOVERY: &[&str] = &[
    "controller.q_des[i]",
    "plant.q_true[i]",
    "monitor.recovery_bound",
    "plant.fault",
    "plant.incipient.Tf",
    "plant.abrupt.Tf",
    "time",
];
/// What the divergence flag is taken from: every joint's error.
const DIVERGENCE: &[&str] = &["controller.q_des", "plant.q_true", "monitor.divergence_bound", "time"];

/// The loop's own variables: the run's metrics, accumulated at every tick (src/core/monitor.rs).
#[rustfmt::skip]
const MONITOR: &[Entry] = &[
    Entry::real("monitor.start").parameter().start(&[3.0]).min(0.0).unit("s")
        .describe("Start of the window over which the monitor's metrics are taken (the paper's Table 2 uses 3 s)"),
    Entry::real("monitor.recovery_bound").parameter().start(&[0.001]).min(0.0).unit("rad")
        .describe("Tracking error below which a joint counts as recovered from the fault (monitor.recovery_time)"),
    Entry::real("monitor.divergence_bound").parameter().start(&[1.0]).min(0.0).unit("rad")
        .describe("Tracking error beyond which the run counts as diverged (monitor.diverged)"),
    Entry::real("monitor.rmse").per_joint().output().unit("rad").depends_on(ERROR_IN_WINDOW)
        .describe("RMS of plant.q_true[{i}] - controller.q_des[{i}] over the window, from every tick"),
    Entry::real("monitor.max_error").per_joint().output().unit("rad").depends_on(ERROR_IN_WINDOW)
        .describe("Largest |plant.q_true[{i}] - controller.q_des[{i}]| over the window"),
    Entry::real("monitor.peak_torque").per_joint().output().unit("N.m").depends_on(TORQUE_IN_WINDOW)
        .describe("Largest |controller.tau[{i}]| over the window"),
    Entry::real("monitor.torque_noise").per_joint().output().unit("N.m").depends_on(TORQUE_IN_WINDOW)
        .describe("Standard deviation of controller.tau[{i}] minus its centred 51-tick moving average over the window (the last 25 ticks left out)"),
    Entry::real("monitor.recovery_time").per_joint().output().unit("s").depends_on(RECOVERY)
        .describe("Time from the fault onset (the earliest Tf of the active fault) to the last tick with |error of joint {i}| above monitor.recovery_bound; 0 if none"),
    Entry::boolean("monitor.diverged").output().discrete().depends_on(DIVERGENCE)
        .describe("Whether the tracking error of a joint exceeded monitor.divergence_bound at some tick"),
];

/// The loop's own variables for an arm of `joints` joints.
pub const fn monitor(joints: usize) -> Declaration {
    Declaration { entries: MONITOR, variant: ALL_VARIANTS, joints }
}

/// The parts of a loop by name: the prefixes of their variables in the loop, and their
/// components' names in its SSP system.
pub const PARTS: [&str; 2] = ["controller", "plant"];

/// The parts of a loop and the wires between them, as compose() takes them: the controller under
/// `controller.`, the plant under `plant.`, plant q → controller q, controller tau → plant tau.
pub fn parts<'d>(controller: &'d ModelDescription, plant: &'d ModelDescription) -> [Part<'d>; 2] {
    [Part { prefix: PARTS[0], description: controller }, Part { prefix: PARTS[1], description: plant }]
}
pub const WIRES: [Wire; 2] =
    [Wire { from: 1, output: "q", to: 0, input: "q" }, Wire { from: 0, output: "tau", to: 1, input: "tau" }];

/// Where a loop's values sit: the controller's slots, then the plant's, then the monitor's. The
/// one statement of that order, for the description (compose) and the model (its parts' views).
pub const fn layout(controller: &Declaration, plant: &Declaration) -> Layout<2> {
    Layout::new([controller.counts(), plant.counts()])
}

/// What a closed loop of N joints is made of: the controller's nominal arm and the plant's true
/// arm.
pub trait Wiring<const N: usize>: Debug + Clone + PartialEq + Send + 'static {
    type Controller: NominalArm<N>;
    type Plant: TrueArm<N>;
}

type Controller<const N: usize, W> = SampledController<N, <W as Wiring<N>>::Controller>;
type Plant<const N: usize, W> = SimulatedArm<N, <W as Wiring<N>>::Plant>;
type Resources<const N: usize, W> =
    (<<W as Wiring<N>>::Controller as NominalArm<N>>::Resources, <<W as Wiring<N>>::Plant as TrueArm<N>>::Resources);

/// Where the loop finds what it wires and records: the parts' slots (in their own views) and its
/// own variables' (in its own).
#[derive(Debug, Clone, Copy)]
struct Slots<const N: usize> {
    controller_q: [usize; N],
    controller_tau: [usize; N],
    controller_q_des: [usize; N],
    input_delay: usize,
    plant_q: [usize; N],
    plant_q_true: [usize; N],
    plant_tau: [usize; N],
    fault: usize,
    incipient_tf: [usize; N],
    abrupt_tf: [usize; N],
    start: usize,
    recovery_bound: usize,
    divergence_bound: usize,
    rmse: [usize; N],
    max_error: [usize; N],
    peak_torque: [usize; N],
    torque_noise: [usize; N],
    recovery_time: [usize; N],
    diverged: usize,
}

impl<const N: usize> Slots<N> {
    const fn of(controller: &Declaration, plant: &Declaration, own: &Declaration) -> Self {
        Slots {
            controller_q: controller.slots("q"),
            controller_tau: controller.slots("tau"),
            controller_q_des: controller.slots("q_des"),
            input_delay: controller.slot("input_delay", 0),
            plant_q: plant.slots("q"),
            plant_q_true: plant.slots("q_true"),
            plant_tau: plant.slots("tau"),
            fault: plant.slot("fault", 0),
            incipient_tf: plant.slots("incipient.Tf"),
            abrupt_tf: plant.slots("abrupt.Tf"),
            start: own.slot("monitor.start", 0),
            recovery_bound: own.slot("monitor.recovery_bound", 0),
            divergence_bound: own.slot("monitor.divergence_bound", 0),
            rmse: own.slots("monitor.rmse"),
            max_error: own.slots("monitor.max_error"),
            peak_torque: own.slots("monitor.peak_torque"),
            torque_noise: own.slots("monitor.torque_noise"),
            recovery_time: own.slots("monitor.recovery_time"),
            diverged: own.slot("monitor.diverged", 0),
        }
    }
}

/// Inside the loop the controller sees its q set at every tick, before its tau is read: a
/// Gauss-Seidel exchange.
const GAUSS_SEIDEL: Exchange = Exchange { inputs_set: true, outputs_read: false, inputs_changed_since_read: false };

/// The closed loop of a controller and a plant of N joints.
#[derive(Debug, Clone, PartialEq)]
pub struct ClosedLoop<const N: usize, W: Wiring<N>> {
    controller: Controller<N, W>,
    plant: Plant<N, W>,
    monitor: Monitor<N>,
}

fn part_error(part: &str) -> impl Fn(String) -> String + '_ {
    move |why| format!("{part}: {why}")
}

fn prefixed(part: &str, refusal: StepRefusal) -> StepRefusal {
    match refusal {
        StepRefusal::Discard(why) => StepRefusal::Discard(format!("{part}: {why}")),
        StepRefusal::Error(why) => StepRefusal::Error(format!("{part}: {why}")),
    }
}

impl<const N: usize, W: Wiring<N>> ClosedLoop<N, W> {
    const CONTROLLER: Declaration =
        Declaration { entries: CONTROLLER, variant: <W::Controller as NominalArm<N>>::VARIANT, joints: N };
    const PLANT: Declaration = Declaration { entries: PLANT, variant: <W::Plant as TrueArm<N>>::VARIANT, joints: N };
    /// Where the parts' values and the monitor's sit in the loop's.
    pub const LAYOUT: Layout<2> = layout(&Self::CONTROLLER, &Self::PLANT);
    const SLOTS: Slots<N> = Slots::of(&Self::CONTROLLER, &Self::PLANT, &monitor(N));

    /// What one call may take at the controller's sample period `period`: the ticks (each a
    /// controller tick and the plant's substeps over one period, at their costs without a change
    /// of mode), and the evaluations of the plant's dynamics (core::work) over them.
    pub fn budget(period: f64) -> (u64, u64) {
        let substeps_per_tick = (period / p::MAX_SUBSTEP).ceil().max(1.0);
        let tick_ns =
            <W::Controller as NominalArm<N>>::TICK_NS + substeps_per_tick * <W::Plant as TrueArm<N>>::SUBSTEP_NS;
        let most = p::within_budget(tick_ns, c::MAX_TICKS_PER_CALL);
        // A step off the tick grid has one piece more than it has ticks, and a piece a rounding
        // longer than its substeps' multiple ((t + period) − t > period) takes one substep more.
        (most, p::work_limit((most + 1) * (substeps_per_tick as u64 + 1), N))
    }

    /// The monitor's settings: its parameters, and the onset of the plant's active fault.
    fn monitor_settings(own: Values, plant: Values) -> Result<MonitorSettings, String> {
        let s = &Self::SLOTS;
        let onset = |slots: &[usize; N]| read(plant.real, slots).min();
        let fault_onset = match plant.integer[s.fault] {
            1 => onset(&s.incipient_tf),
            2 => onset(&s.abrupt_tf),
            _ => f64::INFINITY,
        };
        let r = own.real;
        let settings = MonitorSettings {
            start: r[s.start],
            recovery_bound: r[s.recovery_bound],
            divergence_bound: r[s.divergence_bound],
            fault_onset,
        };
        if !(settings.divergence_bound > 0.0) {
            return Err("monitor.divergence_bound must be positive".into());
        }
        Ok(settings)
    }

    /// One sample for the monitor at a tick, from the parts' outputs there; each tick once.
    fn record(monitor: &mut Monitor<N>, controller: &Controller<N, W>, [cv, pv]: &[ValuesMut; 2], t: f64) {
        if monitor.recorded != controller.clock().ticks {
            return;
        }
        let s = &Self::SLOTS;
        let error = read(pv.real, &s.plant_q_true) - read(cv.real, &s.controller_q_des);
        monitor.record(t, &error, &read(cv.real, &s.controller_tau));
    }

    /// The loop's exchange at a tick at `time`: the plant's q to the controller, the
    /// controller's tau to the plant, each part's outputs computed on the way.
    fn exchange(controller: &Controller<N, W>, plant: &Plant<N, W>, [cv, pv]: &mut [ValuesMut; 2], time: f64) {
        let s = &Self::SLOTS;
        plant.update_outputs(pv.reborrow(), time, &Exchange::default());
        for (&to, &from) in s.controller_q.iter().zip(&s.plant_q) {
            cv.real[to] = pv.real[from];
        }
        controller.update_outputs(cv.reborrow(), time, &GAUSS_SEIDEL);
        for (&to, &from) in s.plant_tau.iter().zip(&s.controller_tau) {
            pv.real[to] = cv.real[from];
        }
    }
}

impl<const N: usize, W: Wiring<N>> Model for ClosedLoop<N, W> {
    type Resources = Resources<N, W>;

    fn check((cr, pr): Self::Resources, values: Values) -> Result<(), String> {
        let ([cv, pv], own) = Self::LAYOUT.split(values);
        Controller::<N, W>::check(cr, cv).map_err(part_error("controller"))?;
        Plant::<N, W>::check(pr, pv).map_err(part_error("plant"))?;
        if cv.integer[Self::SLOTS.input_delay] != 0 {
            return Err(
                "controller.input_delay must be 0 here: inside the closed loop the plant receives each torque at the \
                        tick it is computed, so there is no delay to compensate"
                    .into(),
            );
        }
        Self::monitor_settings(own, pv).map(|_| ())
    }

    fn initial((cr, pr): Self::Resources, values: ValuesMut, time: f64) -> Result<Self, String> {
        let ([mut cv, mut pv], own) = Self::LAYOUT.split_mut(values);
        let plant = Plant::<N, W>::initial(pr, pv.reborrow(), time).map_err(part_error("plant"))?;
        // The controller starts from the plant's first reading (x̂1(0) = q(0)).
        plant.update_outputs(pv.reborrow(), time, &Exchange::default());
        let s = &Self::SLOTS;
        for (&to, &from) in s.controller_q.iter().zip(&s.plant_q) {
            cv.real[to] = pv.real[from];
        }
        let controller = Controller::<N, W>::initial(cr, cv.reborrow(), time).map_err(part_error("controller"))?;
        let monitor = Monitor::new(Self::monitor_settings(own.as_values(), pv.as_values())?);
        Ok(ClosedLoop { controller, plant, monitor })
    }

    fn retune(&mut self, values: Values) -> Result<(), String> {
        let ([cv, pv], _) = Self::LAYOUT.split(values);
        let (mut controller, mut plant) = (self.controller.clone(), self.plant.clone());
        controller.retune(cv).map_err(part_error("controller"))?;
        plant.retune(pv).map_err(part_error("plant"))?;
        (self.controller, self.plant) = (controller, plant);
        Ok(())
    }

    fn update_outputs(&self, values: ValuesMut, time: f64, _: &Exchange) {
        let (mut parts, own) = Self::LAYOUT.split_mut(values);
        Self::exchange(&self.controller, &self.plant, &mut parts, time);
        // The sample of this point counts as the master sees it now (inputs and tunings set
        // here included); the step from here records it for good.
        let mut monitor = self.monitor;
        if self.controller.clock().due_at(time) {
            Self::record(&mut monitor, &self.controller, &parts, time);
        }
        let m = monitor.metrics();
        let s = &Self::SLOTS;
        let outputs = [
            (&s.rmse, m.rmse),
            (&s.max_error, m.max_error),
            (&s.peak_torque, m.peak_torque),
            (&s.torque_noise, m.torque_noise),
            (&s.recovery_time, m.recovery_time),
        ];
        for (slots, value) in outputs {
            write(own.real, slots, &value);
        }
        own.boolean[s.diverged] = m.diverged;
    }

    fn do_step(
        &mut self,
        values: ValuesMut,
        time: f64,
        h: f64,
        _: &Exchange,
    ) -> Result<Option<StepWarning>, StepRefusal> {
        // Refused up front, before any piece is taken: the ticks the budget of a call pays for,
        // each a controller tick and the plant's substeps over one sample period; the plant's
        // meter bounds what its changes of mode cost beyond.
        let clock = self.controller.clock();
        let (most, plant_work) = Self::budget(clock.period);
        c::ticks_within_cap(&clock, time, h, most).map_err(|r| prefixed("controller", r))?;
        let mut work = Work::within(plant_work, time);
        let (mut controller, mut plant) = (self.controller.clone(), self.plant.clone());
        let mut monitor = self.monitor;
        let (mut parts, _) = Self::LAYOUT.split_mut(values);
        let end = time + h;
        let mut t = time;
        // Tick to tick, exactly the two-FMU loop at the sample period (tick instants counted as
        // integers, full pieces of one period); where the step is off the grid, the first and
        // last pieces are shorter and the controller holds its command over them.
        loop {
            let clock = controller.clock();
            let on_tick = clock.due_at(t);
            let boundary = if on_tick { clock.instant(clock.ticks + 1) } else { clock.next() };
            if !(boundary > t) {
                return Err(StepRefusal::Error(format!(
                    "the controller's ticks do not advance at t = {}",
                    crate::core::num::Num(t)
                )));
            }
            let ends_on_it = (boundary - end).abs() <= 1e-3 * clock.period;
            let last = ends_on_it || boundary > end;
            let piece = if on_tick && (!last || ends_on_it) {
                clock.period
            } else if last {
                end - t
            } else {
                boundary - t
            };
            Self::exchange(&controller, &plant, &mut parts, t);
            if on_tick {
                Self::record(&mut monitor, &controller, &parts, t);
            }
            let [cv, pv] = &mut parts;
            // The controller's warnings speak of a master's exchange; inside the loop there is
            // none (each torque reaches the plant at its tick, no delay is possible).
            controller.do_step(cv.reborrow(), t, piece, &GAUSS_SEIDEL).map_err(|r| prefixed("controller", r))?;
            // The sensor samples at the ticks; a piece that ends between them keeps its reading.
            plant
                .integrate(pv.as_values(), t, piece, last && !ends_on_it, &mut work)
                .map_err(|r| prefixed("plant", r))?;
            if last {
                break;
            }
            t = boundary;
        }
        (self.controller, self.plant, self.monitor) = (controller, plant, monitor);
        Ok(None)
    }

    fn save_state(&self, out: &mut StateWriter) {
        self.controller.save_state(out);
        self.plant.save_state(out);
        self.monitor.save(&mut |x| out.f64(x));
    }

    fn restore_state(
        (cr, pr): Self::Resources,
        values: Values,
        time: f64,
        input: &mut StateReader,
    ) -> Result<Self, String> {
        let ([cv, pv], own) = Self::LAYOUT.split(values);
        let controller = Controller::<N, W>::restore_state(cr, cv, time, input).map_err(part_error("controller"))?;
        let plant = Plant::<N, W>::restore_state(pr, pv, time, input).map_err(part_error("plant"))?;
        // −inf marks "never"; NaN is never a monitor value.
        let monitor = Monitor::restore(Self::monitor_settings(own, pv)?, &mut || {
            input.f64("monitor state").ok().filter(|x| !x.is_nan())
        })
        .ok_or("the serialized FMU state holds an impossible monitor state")?;
        // The wired inputs are exchanged afresh before every use (outputs, steps).
        Ok(ClosedLoop { controller, plant, monitor })
    }
}

// The paper's ArmClosedLoop ------------------------------------------------------------------

/// The paper's controller and plant in one loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperWiring;

impl Wiring<2> for PaperWiring {
    type Controller = c::PaperArm;
    type Plant = p::PaperArm;
}

pub type ArmClosedLoop = ClosedLoop<2, PaperWiring>;

/// The interface: both parts' variables under `controller.` and `plant.`, without the wired
/// inputs (plant q → controller q, controller tau → plant tau), then the monitor's.
pub static DESCRIPTION: LazyLock<ModelDescription> = LazyLock::new(|| {
    let header = Header {
        model_identifier: "ArmClosedLoop".into(),
        description: "The ArmController and the ArmPlant wired in one FMU (plant q to controller q, controller tau to \
                      plant tau), stepped together at the controller's sample period inside each communication step"
            .into(),
        experiment: Experiment { start: 0.0, stop: 30.0, step: 0.001 },
        fixed_internal_step_size: c::DESCRIPTION.fixed_internal_step_size,
    };
    let parts = parts(&c::DESCRIPTION, &p::DESCRIPTION);
    compose(header, &parts, &ArmClosedLoop::LAYOUT, &WIRES, &monitor(2), &NoFacts)
        .seal(&[])
        .expect("the closed loop's description passes its checks")
});

impl FixedModel for ArmClosedLoop {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }
}

/// The FMU's overview in its documentation.
const OVERVIEW: &str = "The ArmController and the ArmPlant wired in one FMU, for tools that import a single FMU \
            (fmpy simulate, Simulink's FMU block, a ROS node) and for fast sweeps: at every tick of the controller's \
            <code>controller.sample_period</code> the plant's measured <code>q</code> feeds the controller and its \
            <code>tau</code> the plant, exactly as the two-FMU loop at that period, however coarse the communication \
            step. Every parameter and output of both parts is here as <code>controller.&lt;name&gt;</code> and \
            <code>plant.&lt;name&gt;</code>; the external reference inputs are <code>controller.q_ref</code>, \
            <code>controller.qdot_ref</code>, <code>controller.qddot_ref</code>. Example: \
            <code>fmpy simulate ArmClosedLoop.fmu --start-values plant.fault 2</code> runs the paper's case 2.";

pub const ENTRY: ModelEntry = ModelEntry::of::<ArmClosedLoop>(OVERVIEW);
