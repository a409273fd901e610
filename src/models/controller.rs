//! The ArmController FMU: the ESO (eq. 5) and the three control laws (eq. 16, Appendix A) on the
//! controller's own nominal model of the 2-DOF arm.

use super::{Model, StepRefusal};
use crate::core::arm2::TwoLinkArm;
use crate::core::control::{Command, ControlLaw, Controller, TrackingGains};
use crate::core::eso::{EsoGains, EsoState};
use crate::core::trajectory::{PaperTrajectory, Reference, Trajectory};
use crate::core::Vector;
use crate::models::description::*;
use std::cell::Cell;

pub mod variables {
    use crate::models::description::*;
    include!(concat!(env!("OUT_DIR"), "/ArmController_variables.rs"));
}
use variables::{integer, real, Store};

const PAPER_REFERENCE: i32 = 1;

#[derive(Debug, Clone, PartialEq)]
pub struct ArmController {
    core: Controller<TwoLinkArm>,
    external_reference: bool,
    /// The largest step the forward-Euler observer takes stably with these gains.
    step_limit: f64,
    eso: EsoState<2>,
    /// The command behind the current outputs, keyed by the time and measurement it was made
    /// for, so that the step after a read does not evaluate the model a second time.
    last: Cell<Option<(f64, Vector<2>, Command<2>)>>,
}

fn pair(store: &Store, slots: [usize; 2]) -> Vector<2> {
    Vector::<2>::new(store.real[slots[0]], store.real[slots[1]])
}

fn configure(store: &Store) -> Result<(Controller<TwoLinkArm>, f64), String> {
    let r = &store.real;
    let arm = TwoLinkArm {
        m1: r[real::M1], m2: r[real::M2], l1: r[real::L1], l2: r[real::L2], r1: r[real::R1],
        r2: r[real::R2], i1: r[real::I1], i2: r[real::I2], g: r[real::G],
    };
    arm.check()?;
    let observer = EsoGains::from_gammas([r[real::GAMMA1], r[real::GAMMA2], r[real::GAMMA3]], r[real::EPSILON])?;
    let law = match store.integer[integer::LAW] {
        1 => ControlLaw::Ctc,
        2 => ControlLaw::CtcEso,
        3 => ControlLaw::Proposed,
        other => return Err(format!("law = {other} is not CTC (1), CTC_ESO (2) or Proposed (3)")),
    };
    let tracking = TrackingGains { kp: r[real::KP], kv: r[real::KV] };
    Ok((Controller { arm, law, tracking, observer }, observer.euler_step_limit()))
}

impl ArmController {
    fn reference(&self, store: &Store, time: f64) -> Reference<2> {
        if self.external_reference {
            Reference {
                position: pair(store, real::Q_REF),
                velocity: pair(store, real::QDOT_REF),
                acceleration: pair(store, real::QDDOT_REF),
            }
        } else {
            PaperTrajectory.at(time)
        }
    }

    fn from_parts(store: &Store, eso: EsoState<2>) -> Result<Self, String> {
        let (core, step_limit) = configure(store)?;
        Ok(ArmController {
            core,
            external_reference: store.integer[integer::REFERENCE] != PAPER_REFERENCE,
            step_limit,
            eso,
            last: Cell::new(None),
        })
    }
}

impl Model for ArmController {
    type Store = Store;
    const DESCRIPTION: &'static ModelDescription = &variables::DESCRIPTION;
    const STATE_LEN: usize = 6;

    fn check(store: &Store) -> Result<(), String> {
        configure(store).map(|_| ())
    }

    fn initial(store: &Store, _time: f64) -> Self {
        // x̂1(0) = q(0), x̂2(0) = 0, ζ̂(0) = 0, with q(0) the measurement when initialisation ends.
        Self::from_parts(store, EsoState::start(&pair(store, real::Q))).expect("the FMI layer only passes checked values")
    }

    fn retune(&mut self, store: &Store) {
        *self = Self::from_parts(store, self.eso).expect("the FMI layer only passes checked values");
        self.last.set(None);
    }

    fn update_outputs(&self, store: &mut Store, time: f64) {
        let q = pair(store, real::Q);
        let reference = self.reference(store, time);
        let command = self.core.command(&self.eso, &q, &reference);
        // M(x1) is positive definite for every checked model; NaN would be refused by the layer.
        let tau = command.map_or_else(|| Vector::<2>::repeat(f64::NAN), |c| c.torque);
        self.last.set(command.map(|c| (time, q, c)));
        let e = q - reference.position;
        let outputs = [
            (real::TAU, tau),
            (real::Q_HAT, self.eso.position),
            (real::QDOT_HAT, self.eso.velocity),
            (real::ZETA_HAT, self.eso.unknown_input),
            (real::Q_DES, reference.position),
            (real::E, e),
        ];
        for (slots, value) in outputs {
            store.real[slots[0]] = value[0];
            store.real[slots[1]] = value[1];
        }
    }

    fn do_step(&mut self, store: &Store, time: f64, h: f64) -> Result<(), StepRefusal> {
        if h > self.step_limit {
            return Err(StepRefusal::Discard(format!(
                "step size {h} s exceeds the forward-Euler stability limit {:.6e} s of the observer \
                 (a1 = {}, a2 = {}, a3 = {}); take smaller steps or a larger epsilon",
                self.step_limit, self.core.observer.a1, self.core.observer.a2, self.core.observer.a3
            )));
        }
        let q = pair(store, real::Q);
        // The torque held over this step is the one the outputs hold at this point (eq. 16).
        let u = pair(store, real::TAU);
        let next = match self.last.get() {
            Some((t, x1, command)) if t == time && x1 == q && command.torque == u => Some(self.core.observe(&self.eso, &q, &command, h)),
            _ => self.eso.euler_step(&self.core.arm, &self.core.observer, &q, &u, h),
        };
        match next {
            Some(next) if next.is_finite() && u.iter().all(|x| x.is_finite()) => {
                self.last.set(None);
                self.eso = next;
                Ok(())
            }
            _ => Err(StepRefusal::Error(format!(
                "the observer state would become non-finite at t = {}; it stays at t = {time}",
                time + h
            ))),
        }
    }

    fn save_state(&self, out: &mut [f64]) {
        let e = &self.eso;
        out.copy_from_slice(&[
            e.position[0], e.position[1], e.velocity[0], e.velocity[1], e.unknown_input[0], e.unknown_input[1],
        ]);
    }

    fn restore_state(store: &Store, s: &[f64]) -> Result<Self, String> {
        let eso = EsoState {
            position: Vector::<2>::new(s[0], s[1]),
            velocity: Vector::<2>::new(s[2], s[3]),
            unknown_input: Vector::<2>::new(s[4], s[5]),
        };
        if !eso.is_finite() {
            return Err("the observer state is not finite".into());
        }
        Self::from_parts(store, eso)
    }
}
