//! The ArmClosedLoop FMU: the controller and the plant composed in-process, the way
//! python/ftc_master.py wires the two FMUs (plant q → controller q, controller tau → plant
//! tau, at every tick: get q, set q, get tau, set tau, step both), run at the controller's
//! sample period inside each communication step. A master that only wants the loop's answer
//! steps it coarsely and pays for no FMI call per tick.

use super::codec::{StateReader, StateWriter};
use super::controller::{variables as c, ArmController};
use super::plant::{variables as p, ArmPlant};
use super::{Exchange, Model, StepRefusal, StepWarning};
use crate::models::description::*;

pub mod variables {
    use crate::models::description::*;
    include!(concat!(env!("OUT_DIR"), "/ArmClosedLoop_variables.rs"));
    include!(concat!(env!("OUT_DIR"), "/ArmClosedLoop_wiring.rs"));
}
use variables::{Store, BOOLEAN_SOURCES, INTEGER_SOURCES, REAL_SOURCES};

const CONTROLLER: u8 = 0;

/// Inside the loop the controller sees its q set at every tick, before its tau is read: a
/// Gauss-Seidel exchange.
const GAUSS_SEIDEL: Exchange = Exchange { inputs_set: true, outputs_read: false, input_changed_after_read: false };

#[derive(Debug, Clone, PartialEq)]
pub struct ArmClosedLoop {
    controller: ArmController,
    plant: ArmPlant,
    controller_store: c::Store,
    plant_store: p::Store,
}

/// Copies every value of the composite store into the parts' stores (the wired inputs are not
/// in the composite and keep what the parts' stores hold).
fn split_into(store: &Store, controller: &mut c::Store, plant: &mut p::Store) {
    for (slot, &(part, at)) in REAL_SOURCES.iter().enumerate() {
        if part == CONTROLLER { controller.real[at] = store.real[slot] } else { plant.real[at] = store.real[slot] }
    }
    for (slot, &(part, at)) in INTEGER_SOURCES.iter().enumerate() {
        if part == CONTROLLER { controller.integer[at] = store.integer[slot] } else { plant.integer[at] = store.integer[slot] }
    }
    for (slot, &(part, at)) in BOOLEAN_SOURCES.iter().enumerate() {
        if part == CONTROLLER { controller.boolean[at] = store.boolean[slot] } else { plant.boolean[at] = store.boolean[slot] }
    }
}

/// The Reals of the parts' stores (their outputs) back into the composite store.
fn gather(store: &mut Store, controller: &c::Store, plant: &p::Store) {
    for (slot, &(part, at)) in REAL_SOURCES.iter().enumerate() {
        store.real[slot] = if part == CONTROLLER { controller.real[at] } else { plant.real[at] };
    }
}

fn split(store: &Store) -> (c::Store, p::Store) {
    let (mut controller, mut plant) = (c::Store::default(), p::Store::default());
    split_into(store, &mut controller, &mut plant);
    (controller, plant)
}

fn part_error(part: &str) -> impl Fn(String) -> String + '_ {
    move |why| format!("{part}: {why}")
}

impl ArmClosedLoop {
    /// The loop's exchange at a tick at `time`: the plant's q to the controller, the
    /// controller's tau to the plant, each part's outputs computed on the way.
    fn exchange(controller: &ArmController, plant: &ArmPlant, cs: &mut c::Store, ps: &mut p::Store, time: f64) {
        plant.update_outputs(ps, time, &Exchange::default());
        for (to, from) in c::real::Q.into_iter().zip(p::real::Q) {
            cs.real[to] = ps.real[from];
        }
        controller.update_outputs(cs, time, &GAUSS_SEIDEL);
        for (to, from) in p::real::TAU.into_iter().zip(c::real::TAU) {
            ps.real[to] = cs.real[from];
        }
    }

}

impl Model for ArmClosedLoop {
    type Store = Store;
    const DESCRIPTION: &'static ModelDescription = &variables::DESCRIPTION;

    fn check(store: &Store) -> Result<(), String> {
        let (cs, ps) = split(store);
        ArmController::check(&cs).map_err(part_error("controller"))?;
        ArmPlant::check(&ps).map_err(part_error("plant"))
    }

    fn initial(store: &Store, time: f64) -> Result<Self, String> {
        let (mut cs, mut ps) = split(store);
        let plant = ArmPlant::initial(&ps, time).map_err(part_error("plant"))?;
        // The controller starts from the plant's first reading (x̂1(0) = q(0)).
        plant.update_outputs(&mut ps, time, &Exchange::default());
        for (to, from) in c::real::Q.into_iter().zip(p::real::Q) {
            cs.real[to] = ps.real[from];
        }
        let controller = ArmController::initial(&cs, time).map_err(part_error("controller"))?;
        Ok(ArmClosedLoop { controller, plant, controller_store: cs, plant_store: ps })
    }

    fn retune(&mut self, store: &Store) -> Result<(), String> {
        let (mut cs, mut ps) = (self.controller_store.clone(), self.plant_store.clone());
        split_into(store, &mut cs, &mut ps);
        let (mut controller, mut plant) = (self.controller.clone(), self.plant.clone());
        controller.retune(&cs).map_err(part_error("controller"))?;
        plant.retune(&ps).map_err(part_error("plant"))?;
        (self.controller, self.plant, self.controller_store, self.plant_store) = (controller, plant, cs, ps);
        Ok(())
    }

    fn update_outputs(&self, store: &mut Store, time: f64, _: &Exchange) {
        let (mut cs, mut ps) = (self.controller_store.clone(), self.plant_store.clone());
        split_into(store, &mut cs, &mut ps);
        Self::exchange(&self.controller, &self.plant, &mut cs, &mut ps, time);
        gather(store, &cs, &ps);
    }

    fn do_step(&mut self, store: &Store, time: f64, h: f64, _: &Exchange) -> Result<Option<StepWarning>, StepRefusal> {
        let clock = self.controller.clock();
        let ticks = clock.ticks_in(time, h);
        if ticks > super::controller::MAX_TICKS_PER_CALL {
            return Err(StepRefusal::Discard(format!(
                "step size {} s spans {ticks} ticks of the controller, more than the {} this FMU takes in one call; take steps of at most {} s",
                crate::core::num::Num(h),
                super::controller::MAX_TICKS_PER_CALL,
                crate::core::num::Num(super::controller::MAX_TICKS_PER_CALL as f64 * clock.period)
            )));
        }
        let (mut controller, mut plant) = (self.controller.clone(), self.plant.clone());
        let (mut cs, mut ps) = (self.controller_store.clone(), self.plant_store.clone());
        split_into(store, &mut cs, &mut ps);
        let end = time + h;
        let mut t = time;
        let mut warning = None;
        // Tick to tick, exactly the two-FMU loop at the sample period (tick instants counted as
        // integers, full pieces of one period); where the step is off the grid, the first and
        // last pieces are shorter and the controller holds its command over them.
        loop {
            let clock = controller.clock();
            let on_tick = clock.due_at(t);
            let boundary = if on_tick { clock.instant(clock.ticks + 1) } else { clock.next() };
            let ends_on_it = (boundary - end).abs() <= 1e-3 * clock.period;
            let last = ends_on_it || boundary > end;
            let piece = if on_tick && (!last || ends_on_it) { clock.period } else if last { end - t } else { boundary - t };
            Self::exchange(&controller, &plant, &mut cs, &mut ps, t);
            let stepped = controller.do_step(&cs, t, piece, &GAUSS_SEIDEL).map_err(|r| prefixed("controller", r))?;
            warning = warning.or(stepped);
            plant.do_step(&ps, t, piece, &Exchange::default()).map_err(|r| prefixed("plant", r))?;
            if last {
                break;
            }
            t = boundary;
        }
        Self::exchange(&controller, &plant, &mut cs, &mut ps, end);
        (self.controller, self.plant, self.controller_store, self.plant_store) = (controller, plant, cs, ps);
        Ok(warning)
    }

    fn save_state(&self, out: &mut StateWriter) {
        self.controller.save_state(out);
        self.plant.save_state(out);
    }

    fn restore_state(store: &Store, input: &mut StateReader) -> Result<Self, String> {
        let (cs, ps) = split(store);
        let controller = ArmController::restore_state(&cs, input).map_err(part_error("controller"))?;
        let plant = ArmPlant::restore_state(&ps, input).map_err(part_error("plant"))?;
        // The wired inputs are exchanged afresh before every use (outputs, steps).
        Ok(ArmClosedLoop { controller, plant, controller_store: cs, plant_store: ps })
    }
}

fn prefixed(part: &str, refusal: StepRefusal) -> StepRefusal {
    match refusal {
        StepRefusal::Discard(why) => StepRefusal::Discard(format!("{part}: {why}")),
        StepRefusal::Error(why) => StepRefusal::Error(format!("{part}: {why}")),
    }
}
