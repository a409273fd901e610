//! The ArmController FMU: the ESO (eq. 5) and the three control laws (eq. 16, Appendix A) on the
//! controller's own nominal model of the 2-DOF arm, with the tuning beyond the paper: bandwidth
//! forms of the gains, a low-pass on the proposed law's innovation term, torque limits and a
//! smooth start of the built-in reference.

use super::codec::{StateReader, StateWriter};
use super::{pair, torque_limit, two_link_arm, Model, StepRefusal};
use crate::core::arm2::TwoLinkArm;
use crate::core::control::{Command, ControlLaw, Controller, LowPass, TrackingGains};
use crate::core::eso::{EsoGains, EsoState};
use crate::core::trajectory::{Blend, PaperTrajectory, Reference, Trajectory};
use crate::core::num::Num;
use crate::core::Vector;
use crate::models::description::*;
use std::cell::Cell;

pub mod variables {
    use crate::models::description::*;
    include!(concat!(env!("OUT_DIR"), "/ArmController_variables.rs"));
}
use variables::{boolean, integer, real, Store};

const PAPER: i32 = 1;
const BANDWIDTH: i32 = 2;
const EXTERNAL: i32 = 2;

/// Where the tracked reference comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Source {
    Paper(Blend<2, PaperTrajectory>),
    External,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ArmController {
    core: Controller<2, TwoLinkArm>,
    source: Source,
    /// The largest step the forward-Euler observer takes stably with these gains.
    step_limit: f64,
    eso: EsoState<2>,
    low_pass: LowPass<2>,
    /// The command behind the current outputs, keyed by the measurement it was made for, so
    /// that the step after a read does not evaluate the model a second time.
    last: Cell<Option<(Vector<2>, Command<2>)>>,
}

fn configure(store: &Store) -> Result<(Controller<2, TwoLinkArm>, f64), String> {
    let r = &store.real;
    let arm = two_link_arm(r, [real::M1, real::M2, real::L1, real::L2, real::R1, real::R2, real::I1, real::I2, real::G])?;
    // The step limit of a triple pole at −ω is exactly 2/ω; the closed form for the cubic's
    // roots would be off by ~0.1 % at this defective root.
    let (observer, step_limit) = match store.integer[integer::OBSERVER_FORM] {
        PAPER => {
            let gains = EsoGains::from_gammas([r[real::GAMMA1], r[real::GAMMA2], r[real::GAMMA3]], r[real::EPSILON])?;
            (gains, gains.euler_step_limit())
        }
        BANDWIDTH => (EsoGains::bandwidth(r[real::OMEGA_O])?, 2.0 / r[real::OMEGA_O]),
        other => return Err(format!("observer_form = {other} is not paper (1) or bandwidth (2)")),
    };
    let tracking = match store.integer[integer::GAIN_FORM] {
        PAPER => TrackingGains::new(r[real::KP], r[real::KV])?,
        BANDWIDTH => TrackingGains::bandwidth(r[real::OMEGA_C])?,
        other => return Err(format!("gain_form = {other} is not paper (1) or bandwidth (2)")),
    };
    if !matches!(store.integer[integer::REFERENCE], PAPER | EXTERNAL) {
        return Err(format!("reference = {} is not paper (1) or external (2)", store.integer[integer::REFERENCE]));
    }
    let law = match store.integer[integer::LAW] {
        1 => ControlLaw::Ctc,
        2 => ControlLaw::CtcEso,
        3 => ControlLaw::Proposed,
        other => return Err(format!("law = {other} is not CTC (1), CTC_ESO (2) or Proposed (3)")),
    };
    let torque_limit = torque_limit(store.boolean[boolean::SATURATE], pair(r, real::TAU_MAX), "tau_max")?;
    let controller = Controller { arm, law, tracking, observer, filter_time_constant: r[real::TAU_F], torque_limit };
    Ok((controller, step_limit))
}

impl ArmController {
    fn reference(&self, store: &Store, time: f64) -> Reference<2> {
        match &self.source {
            Source::Paper(blend) if blend.duration > 0.0 => blend.at(time),
            Source::Paper(_) => PaperTrajectory.at(time),
            Source::External => Reference {
                position: pair(&store.real, real::Q_REF),
                velocity: pair(&store.real, real::QDOT_REF),
                acceleration: pair(&store.real, real::QDDOT_REF),
            },
        }
    }

    /// `origin`: the measured q and the time when initialisation ended (the blend's start).
    fn from_parts(store: &Store, eso: EsoState<2>, low_pass: LowPass<2>, origin: (Vector<2>, f64)) -> Result<Self, String> {
        let (core, step_limit) = configure(store)?;
        let source = if store.integer[integer::REFERENCE] == PAPER {
            Source::Paper(Blend { from: origin.0, start: origin.1, duration: store.real[real::RAMP_TIME], into: PaperTrajectory })
        } else {
            Source::External
        };
        Ok(ArmController { core, source, step_limit, eso, low_pass, last: Cell::new(None) })
    }

    fn origin(&self) -> (Vector<2>, f64) {
        match &self.source {
            Source::Paper(blend) => (blend.from, blend.start),
            Source::External => (Vector::<2>::zeros(), 0.0),
        }
    }

    /// The command to step with: the one behind the outputs the master read (the torque it
    /// applied), or, after a restored state, the same rebuilt from that torque.
    fn applied_command(&self, store: &Store) -> Option<Command<2>> {
        let (q, tau) = (pair(&store.real, real::Q), pair(&store.real, real::TAU));
        match self.last.get() {
            Some((x1, command)) if x1 == q && command.torque == tau => Some(command),
            _ => self.core.applied(&self.eso, &q, &tau, &self.low_pass),
        }
    }
}

impl Model for ArmController {
    type Store = Store;
    const DESCRIPTION: &'static ModelDescription = &variables::DESCRIPTION;

    fn check(store: &Store) -> Result<(), String> {
        configure(store).map(|_| ())
    }

    fn initial(store: &Store, time: f64) -> Result<Self, String> {
        // x̂1(0) = q(0), x̂2(0) = 0, ζ̂(0) = 0, with q(0) the measurement when initialisation ends.
        let q = pair(&store.real, real::Q);
        Self::from_parts(store, EsoState::start(&q), LowPass::start(), (q, time))
    }

    fn retune(&mut self, store: &Store) -> Result<(), String> {
        *self = Self::from_parts(store, self.eso, self.low_pass, self.origin())?;
        Ok(())
    }

    fn update_outputs(&self, store: &mut Store, time: f64) {
        let q = pair(&store.real, real::Q);
        let reference = self.reference(store, time);
        let command = self.core.command(&self.eso, &q, &reference, &self.low_pass);
        // M(x1) is positive definite for every checked model; NaN would be refused by the layer.
        let tau = command.map_or_else(|| Vector::<2>::repeat(f64::NAN), |c| c.torque);
        self.last.set(command.map(|c| (q, c)));
        let outputs = [
            (real::TAU, tau),
            (real::Q_HAT, self.eso.position),
            (real::QDOT_HAT, self.eso.velocity),
            (real::ZETA_HAT, self.eso.unknown_input),
            (real::Q_DES, reference.position),
            (real::E, q - reference.position),
        ];
        for (slots, value) in outputs {
            store.real[slots[0]] = value[0];
            store.real[slots[1]] = value[1];
        }
        let o = &self.core.observer;
        for (slot, value) in real::ESO_GAIN.into_iter().zip([o.a1, o.a2, o.a3]) {
            store.real[slot] = value;
        }
        store.real[real::KP_USED] = self.core.tracking.kp;
        store.real[real::KV_USED] = self.core.tracking.kv;
    }

    fn do_step(&mut self, store: &Store, time: f64, h: f64) -> Result<(), StepRefusal> {
        if h > self.step_limit {
            let o = &self.core.observer;
            return Err(StepRefusal::Discard(format!(
                "step size {} s exceeds the forward-Euler stability limit {} s of the observer \
                 (a1 = {}, a2 = {}, a3 = {}); take smaller steps, or lower the observer's bandwidth \
                 (with observer_form = bandwidth, omega_o must stay below 2/h = {} rad/s)",
                Num(h), Num(self.step_limit), Num(o.a1), Num(o.a2), Num(o.a3), Num(2.0 / h)
            )));
        }
        let q = pair(&store.real, real::Q);
        // The torque held over this step is the one the outputs hold at this point (eq. 16).
        let command = self.applied_command(store);
        match command.map(|c| (c, self.core.observe(&self.eso, &q, &c, h))) {
            Some((command, next)) if next.is_finite() && command.torque.iter().all(|x| x.is_finite()) => {
                self.eso = next;
                self.low_pass = self.low_pass.advance(&command, h, self.core.filter_time_constant);
                self.last.set(None);
                Ok(())
            }
            _ => Err(StepRefusal::Error(format!(
                "the observer state would become non-finite at t = {}; it stays at t = {}",
                Num(time + h), Num(time)
            ))),
        }
    }

    fn save_state(&self, out: &mut StateWriter) {
        let (e, l) = (&self.eso, &self.low_pass);
        let (from, start) = self.origin();
        out.f64s(&[e.position[0], e.position[1], e.velocity[0], e.velocity[1], e.unknown_input[0], e.unknown_input[1]]);
        out.f64s(&[l.previous[0], l.previous[1], l.alpha, from[0], from[1], start]);
    }

    fn restore_state(store: &Store, input: &mut StateReader) -> Result<Self, String> {
        let mut v = [0.0; 12];
        for x in v.iter_mut() {
            *x = input.finite("controller state")?;
        }
        let eso = EsoState {
            position: Vector::<2>::new(v[0], v[1]),
            velocity: Vector::<2>::new(v[2], v[3]),
            unknown_input: Vector::<2>::new(v[4], v[5]),
        };
        if !(0.0..=1.0).contains(&v[8]) {
            return Err(format!("the low-pass factor {} lies outside [0, 1]", Num(v[8])));
        }
        let low_pass = LowPass { previous: Vector::<2>::new(v[6], v[7]), alpha: v[8] };
        Self::from_parts(store, eso, low_pass, (Vector::<2>::new(v[9], v[10]), v[11]))
    }
}
