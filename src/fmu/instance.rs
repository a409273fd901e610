//! One FMU instance: the generic glue between an FMI shell and a [`Model`], the same for every
//! FMI version. Values are checked here against the variable table; the model sees only values
//! it accepted.

use super::description::{Access, Causality, Kind, ModelDescription, Variability};
use super::lifecycle::State;
use super::logger::{Category, Logger};
use super::model::{Exchange, Model, StepRefusal, StepWarning};
pub use super::simulation::{check_value, Simulation};
pub use super::status::{Failure, Outcome, Status};
use super::store::Store;
use crate::core::num::Num;
use std::any::Any;
use std::mem::MaybeUninit;

const OK: Outcome = Ok(Status::Ok);

/// The scalar value references of a get, in order.
pub type References<'a> = &'a mut dyn Iterator<Item = u32>;
/// The (scalar value reference, value) pairs of a set, in order, made from the host's arrays on
/// the fly: no call allocates in proportion to what it is given.
pub type Pairs<'a, T> = &'a mut dyn ExactSizeIterator<Item = (u32, T)>;

/// Relative tolerance for comparing communication points, for the rounding of t + h; never
/// more than `STEP_FRACTION` of the step, so that it cannot swallow whole samples at large t.
const TIME_TOLERANCE: f64 = 1e-9;
const STEP_FRACTION: f64 = 1e-3;

/// Sets of at most this many inputs between steps are written in place (see `set_inputs_in_place`):
/// enough for a 7-joint arm's reference (q_ref, qdot_ref, qddot_ref) in one call.
const IN_PLACE: usize = 32;

/// Whether a and b are the same communication point of a master stepping by h: equal up to the
/// rounding of a sum of steps (a few ulps of t), and never more apart than a fraction of h.
fn same_time(a: f64, b: f64, h: f64) -> bool {
    let scale = a.abs().max(b.abs()).max(1.0);
    let rounding = 4.0 * f64::EPSILON * scale;
    (a - b).abs() <= (TIME_TOLERANCE * scale).min(STEP_FRACTION * h).max(rounding)
}

/// How an FMI version names what this layer talks about in its messages.
#[derive(Debug)]
pub struct Dialect {
    /// "fmi2", "fmi3": the prefix of the function names.
    pub prefix: &'static str,
    /// The names of the Real, Integer and Boolean types (FMI 3.0: Float64, Int32, Boolean).
    pub types: [&'static str; 3],
    /// The function that sets the stop time.
    pub sets_stop_time: &'static str,
}

impl Dialect {
    fn type_name(&self, kind: Kind) -> &'static str {
        match kind {
            Kind::Real => self.types[0],
            Kind::Integer => self.types[1],
            Kind::Boolean => self.types[2],
        }
    }
}

pub struct Instance<M: Model> {
    pub logger: Logger,
    dialect: &'static Dialect,
    description: &'static ModelDescription,
    /// What the model is made from besides its values.
    resources: M::Resources,
    pub sim: Simulation<M>,
    /// The start values, for a reset.
    start: Store,
}

/// The type-erased face of an instance that the exported functions call.
pub trait Slave: Send {
    fn logger(&self) -> &Logger;
    fn logger_mut(&mut self) -> &mut Logger;
    fn state(&self) -> State;
    fn set_state(&mut self, state: State);
    fn description(&self) -> &'static ModelDescription;
    fn guid(&self) -> &'static str {
        &self.description().guid
    }
    fn time(&self) -> f64;
    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Outcome;
    fn enter_initialization_mode(&mut self) -> Outcome;
    fn exit_initialization_mode(&mut self) -> Outcome;
    fn terminate(&mut self) -> Outcome;
    fn reset(&mut self) -> Outcome;
    /// The values of these scalars, handed to `out` in order. On a refused reference the values
    /// already handed out are undefined, as the standards allow.
    fn get_real(&mut self, refs: References, out: &mut dyn FnMut(f64)) -> Outcome;
    fn get_integer(&mut self, refs: References, out: &mut dyn FnMut(i32)) -> Outcome;
    fn get_boolean(&mut self, refs: References, out: &mut dyn FnMut(bool)) -> Outcome;
    /// Sets all these values or none.
    fn set_real(&mut self, pairs: Pairs<f64>) -> Outcome;
    fn set_integer(&mut self, pairs: Pairs<i32>) -> Outcome;
    fn set_boolean(&mut self, pairs: Pairs<bool>) -> Outcome;
    fn do_step(&mut self, current_communication_point: f64, step: f64) -> Outcome;
    fn snapshot(&self) -> Box<dyn Any + Send>;
    fn restore(&mut self, snapshot: &(dyn Any + Send)) -> Outcome;
    fn serialize(&self, snapshot: &(dyn Any + Send)) -> Result<Vec<u8>, Failure>;
    fn deserialize(&self, bytes: &[u8]) -> Result<Box<dyn Any + Send>, Failure>;
}

impl<M: Model> Instance<M> {
    /// An instance of the model `description` describes, made from `resources`, starting from
    /// the declared start values; or why they are no valid model (the start values of every
    /// shipped description are: tests/fmi_conformance.rs instantiates each).
    pub fn new(
        logger: Logger,
        dialect: &'static Dialect,
        description: &'static ModelDescription,
        resources: M::Resources,
    ) -> Result<Self, String> {
        let start = Store::start(description);
        let sim = Simulation::instantiated(resources, start.clone())?;
        Ok(Instance { logger, dialect, description, resources, sim, start })
    }

    /// What a get or set of `vr` with the `access` functions (Real, Integer or Boolean) needs of
    /// its variable, if it has one of that kind. The refusal is built out of line: the hot path
    /// is a bounds check and a compare.
    #[inline]
    fn lookup_kind(&self, vr: u32, access: Kind) -> Result<Access, Failure> {
        match self.description.access(vr) {
            Some(a) if a.kind == access => Ok(*a),
            _ => Err(self.wrong_reference(vr, access)),
        }
    }

    #[cold]
    #[inline(never)]
    fn wrong_reference(&self, vr: u32, access: Kind) -> Failure {
        let d = self.description;
        let Some(v) = d.variable(vr) else {
            return Failure::error(format!(
                "unknown value reference {vr} (the model {} has no such variable)",
                d.model_identifier
            ));
        };
        let (d, served) = (self.dialect, v.kind);
        Failure::error(format!(
            "value reference {vr} ({}) is of type {}, not {}: use {}Get{}/{}Set{} for it",
            v.name,
            d.type_name(v.kind),
            d.type_name(access),
            d.prefix,
            d.type_name(served),
            d.prefix,
            d.type_name(served),
        ))
    }

    /// Brings the outputs up to date; refuses to hand out outputs that are not finite (a state
    /// or a parameter set whose outputs overflow), so that an OK never delivers NaN or inf.
    fn refresh_outputs(&mut self) -> Result<(), Failure> {
        let sim = &mut self.sim;
        // Outputs marked current were checked finite where they were computed (a set, the start
        // of initialisation, a refresh); a restored or deserialized state is marked stale.
        if !sim.outputs_stale {
            return Ok(());
        }
        sim.model.update_outputs(sim.store.values_mut(), sim.time, &sim.exchange);
        Self::outputs_finite(self.description, &sim.store)?;
        sim.outputs_stale = false;
        Ok(())
    }

    fn get<T: Copy>(
        &mut self,
        refs: References,
        out: &mut dyn FnMut(T),
        access: Kind,
        read: impl Fn(&Store, usize) -> T,
    ) -> Outcome {
        self.refresh_outputs()?;
        let mut outputs = false;
        for r in refs {
            let v = self.lookup_kind(r, access)?;
            out(read(&self.sim.store, v.slot as usize));
            outputs |= v.causality == Causality::Output;
        }
        if outputs {
            self.sim.exchange.record_read();
        }
        OK
    }

    /// The model in its initial state for the values set so far, with finite outputs; values
    /// set while Instantiated are checked here as a whole once more.
    fn start_model(&mut self) -> Result<(), Failure> {
        let sim = &mut self.sim;
        let mut store = sim.store.clone();
        let model = M::initial(self.resources, store.values_mut(), sim.time)
            .map_err(|why| Failure::error(format!("rejected: {why}")))?;
        // What the master exchanged while initialising is not an exchange at a communication point.
        let exchange = Exchange::default();
        model.update_outputs(store.values_mut(), sim.time, &exchange);
        Self::outputs_finite(self.description, &store)?;
        sim.model = model;
        sim.store = store;
        sim.outputs_stale = false;
        sim.exchange = exchange;
        Ok(())
    }

    /// Checks that the variable `vr` (found as `a`) may be set now to `value` (given as f64 for
    /// the range check). Messages are built only on refusal: an accepted set allocates nothing.
    #[inline]
    fn check_settable(&self, vr: u32, a: &Access, value: f64) -> Result<(), Failure> {
        let fixed_too_late = a.causality == Causality::Parameter
            && a.variability == Variability::Fixed
            && !matches!(self.sim.state, State::Instantiated | State::InitializationMode);
        if a.causality.computed() || fixed_too_late || !a.admits(value) {
            return Err(self.not_settable(vr, value));
        }
        Ok(())
    }

    #[cold]
    #[inline(never)]
    fn not_settable(&self, vr: u32, value: f64) -> Failure {
        let v = self.description.variable(vr).expect("looked up before");
        if v.causality.computed() {
            return Failure::error(format!(
                "cannot set {} (value reference {}): it is computed by the FMU ({:?})",
                v.name, v.value_reference, v.causality
            ));
        }
        if v.causality == Causality::Parameter
            && v.variability == Variability::Fixed
            && !matches!(self.sim.state, State::Instantiated | State::InitializationMode)
        {
            return Failure::error(format!(
                "cannot set {} (value reference {}): a fixed parameter cannot change after initialisation (reset the instance to change it)",
                v.name, v.value_reference
            ));
        }
        Failure::error(check_value(v, value).expect_err("refused above"))
    }

    /// Refuses a store whose computed Reals (outputs, calculated parameters) overflowed; inputs
    /// and parameters are checked finite before they are stored.
    fn outputs_finite(d: &ModelDescription, store: &Store) -> Result<(), Failure> {
        let reals = &store.real;
        // Without early exits, so that the scan vectorises: a step checks every output anyway.
        let finite = |run: &std::ops::Range<usize>| reals[run.clone()].iter().fold(true, |all, x| all & x.is_finite());
        if d.computed_reals().iter().fold(true, |all, run| all & finite(run)) {
            return Ok(());
        }
        Err(Self::overflowed(d, store))
    }

    #[cold]
    #[inline(never)]
    fn overflowed(d: &ModelDescription, store: &Store) -> Failure {
        let reals = &store.real;
        let v =
            d.variables.iter().find(|v| v.kind == Kind::Real && !reals[v.slot].is_finite()).expect("a non-finite Real");
        Failure::error(format!("rejected: with these values the output {} would be {}", v.name, Num(reals[v.slot])))
    }

    /// The hot path of a master loop, a few inputs set between steps: each checked and written in
    /// place in one pass, its old value kept to roll back, so that a refused call still stores
    /// nothing. A value that is not an input's (a tunable parameter) hands the whole set to the
    /// general path, the values already read with it.
    fn set_few<T: Copy>(
        &mut self,
        pairs: Pairs<T>,
        access: Kind,
        as_f64: impl Fn(T) -> f64,
        read: impl Fn(&Store, usize) -> T,
        write: impl Fn(&mut Store, usize, T),
    ) -> Outcome {
        // What was written: slot, old value, and the pair itself (for the general path). Only
        // the first `n` entries are ever read: no need to initialise the rest on every call.
        let mut written: [MaybeUninit<(usize, T, u32, T)>; IN_PLACE] = [const { MaybeUninit::uninit() }; IN_PLACE];
        let mut n = 0;
        let exchange_before = self.sim.exchange;
        let mut feeds_through = false;
        let mut refusal = None;
        let mut general = false;
        for (r, value) in (&mut *pairs).take(IN_PLACE) {
            let a = match self.lookup_kind(r, access) {
                Ok(a) if a.causality == Causality::Input => a,
                Ok(_) => {
                    // Staged with its slot as written (old = new) so that the undo below is uniform.
                    general = true;
                    written[n].write((usize::MAX, value, r, value));
                    n += 1;
                    break;
                }
                Err(e) => {
                    refusal = Some(e);
                    break;
                }
            };
            if let Err(e) = self.check_settable(r, &a, as_f64(value)) {
                refusal = Some(e);
                break;
            }
            let slot = a.slot as usize;
            let sim = &mut self.sim;
            let old = read(&sim.store, slot);
            sim.exchange.record_input(as_f64(old) != as_f64(value));
            write(&mut sim.store, slot, value);
            written[n].write((slot, old, r, value));
            n += 1;
            feeds_through |= a.feeds_through;
        }
        // SAFETY: entries 0..n were written above.
        let written = unsafe { std::slice::from_raw_parts(written.as_ptr() as *const (usize, T, u32, T), n) };
        let undo = |sim: &mut Simulation<M>| {
            // In reverse, so that a reference listed twice gets its first old value back.
            for &(slot, old, _, _) in written.iter().rev().filter(|w| w.0 != usize::MAX) {
                write(&mut sim.store, slot, old);
            }
            sim.exchange = exchange_before;
        };
        if let Some(e) = refusal {
            undo(&mut self.sim);
            return Err(e);
        }
        if general {
            undo(&mut self.sim);
            let mut all = written.iter().map(|&(_, _, r, value)| (r, value)).chain(pairs);
            return self.set_on_copy(&mut all, access, as_f64, read, write);
        }
        if !feeds_through {
            return OK;
        }
        let sim = &mut self.sim;
        sim.model.update_outputs(sim.store.values_mut(), sim.time, &sim.exchange);
        sim.outputs_stale = false;
        if let Err(failure) = Self::outputs_finite(self.description, &sim.store) {
            // Then the outputs of the old inputs again (and the model's cache of them), so that
            // the refused call leaves nothing behind.
            undo(sim);
            sim.model.update_outputs(sim.store.values_mut(), sim.time, &sim.exchange);
            sim.outputs_stale = true;
            return Err(failure);
        }
        OK
    }

    /// Sets all values, or none: a few inputs between steps in place, anything else on a copy of
    /// the store that the model checks before it is committed.
    fn set<T: Copy>(
        &mut self,
        pairs: Pairs<T>,
        access: Kind,
        as_f64: impl Fn(T) -> f64,
        read: impl Fn(&Store, usize) -> T,
        write: impl Fn(&mut Store, usize, T),
    ) -> Outcome {
        if self.sim.state == State::StepComplete && pairs.len() <= IN_PLACE {
            return self.set_few(pairs, access, as_f64, read, write);
        }
        self.set_on_copy(pairs, access, as_f64, read, write)
    }

    /// Sets all values on a copy of the store, lets the model check the result, and commits it
    /// only if everything was accepted: a rejected call stores nothing.
    fn set_on_copy<T: Copy>(
        &mut self,
        pairs: &mut dyn Iterator<Item = (u32, T)>,
        access: Kind,
        as_f64: impl Fn(T) -> f64,
        read: impl Fn(&Store, usize) -> T,
        write: impl Fn(&mut Store, usize, T),
    ) -> Outcome {
        let mut tentative = self.sim.store.clone();
        let mut exchange = self.sim.exchange;
        let (mut retune, mut feeds_through) = (false, false);
        for (r, value) in pairs {
            let v = self.lookup_kind(r, access)?;
            self.check_settable(r, &v, as_f64(value))?;
            let slot = v.slot as usize;
            if v.causality == Causality::Input {
                exchange.record_input(as_f64(read(&tentative, slot)) != as_f64(value));
            }
            write(&mut tentative, slot, value);
            retune |= v.causality == Causality::Parameter;
            feeds_through |= v.feeds_through;
        }
        // Inputs cannot make a parameter set invalid; only parameter changes need the model's check.
        if retune && self.sim.state == State::Instantiated {
            M::check(self.resources, tentative.values()).map_err(|why| Failure::error(format!("rejected: {why}")))?;
        }
        let sim = &mut self.sim;
        let rejected = |why: String| Failure::error(format!("rejected: {why}"));
        let model = match sim.state {
            // Until initialisation ends, the initial state follows the values as they are set.
            State::InitializationMode => {
                Some(M::initial(self.resources, tentative.values_mut(), sim.time).map_err(rejected)?)
            }
            State::StepComplete if retune => {
                let mut model = sim.model.clone();
                model.retune(tentative.values()).map_err(rejected)?;
                Some(model)
            }
            _ => None,
        };
        // Where outputs exist and these values reach them, compute them now: a finite input whose
        // outputs would overflow (q = 1e300 through kp) is refused here rather than read back as
        // inf. Outputs that no set value reaches directly wait for the next get.
        let computed =
            (retune || feeds_through) && matches!(sim.state, State::InitializationMode | State::StepComplete);
        if computed {
            model.as_ref().unwrap_or(&sim.model).update_outputs(tentative.values_mut(), sim.time, &exchange);
            Self::outputs_finite(self.description, &tentative)?;
        }
        sim.store = tentative;
        sim.exchange = exchange;
        if let Some(model) = model {
            sim.model = model;
        }
        sim.outputs_stale = !computed && (sim.outputs_stale || retune || feeds_through);
        OK
    }
}

impl<M: Model> Slave for Instance<M> {
    fn logger(&self) -> &Logger {
        &self.logger
    }
    fn logger_mut(&mut self) -> &mut Logger {
        &mut self.logger
    }
    fn state(&self) -> State {
        self.sim.state
    }
    fn set_state(&mut self, state: State) {
        self.sim.state = state;
    }
    fn description(&self) -> &'static ModelDescription {
        self.description
    }
    fn time(&self) -> f64 {
        self.sim.time
    }

    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Outcome {
        if !start_time.is_finite() {
            return Err(Failure::error(format!("startTime = {} is not finite", Num(start_time))));
        }
        if let Some(stop) = stop_time {
            if !(stop.is_finite() && stop >= start_time) {
                return Err(Failure::error(format!(
                    "stopTime = {} must be finite and not before startTime = {}",
                    Num(stop),
                    Num(start_time)
                )));
            }
        }
        self.sim.time = start_time;
        self.sim.stop_time = stop_time;
        OK
    }

    fn enter_initialization_mode(&mut self) -> Outcome {
        self.start_model()?;
        self.sim.state = State::InitializationMode;
        OK
    }

    fn exit_initialization_mode(&mut self) -> Outcome {
        self.start_model()?;
        self.sim.state = State::StepComplete;
        OK
    }

    fn terminate(&mut self) -> Outcome {
        self.sim.state = State::Terminated;
        OK
    }

    fn reset(&mut self) -> Outcome {
        self.sim = Simulation::instantiated(self.resources, self.start.clone())
            .map_err(|why| Failure::error(format!("rejected: {why}")))?;
        OK
    }

    fn get_real(&mut self, refs: References, out: &mut dyn FnMut(f64)) -> Outcome {
        self.get(refs, out, Kind::Real, |s, slot| s.real[slot])
    }
    fn get_integer(&mut self, refs: References, out: &mut dyn FnMut(i32)) -> Outcome {
        self.get(refs, out, Kind::Integer, |s, slot| s.integer[slot])
    }
    fn get_boolean(&mut self, refs: References, out: &mut dyn FnMut(bool)) -> Outcome {
        self.get(refs, out, Kind::Boolean, |s, slot| s.boolean[slot])
    }
    fn set_real(&mut self, pairs: Pairs<f64>) -> Outcome {
        self.set(pairs, Kind::Real, |x| x, |s, slot| s.real[slot], |s, slot, x| s.real[slot] = x)
    }
    fn set_integer(&mut self, pairs: Pairs<i32>) -> Outcome {
        self.set(pairs, Kind::Integer, |x| x as f64, |s, slot| s.integer[slot], |s, slot, x| s.integer[slot] = x)
    }
    fn set_boolean(&mut self, pairs: Pairs<bool>) -> Outcome {
        // A Boolean has no range: as f64 it is only compared with its old value (changed or not).
        self.set(pairs, Kind::Boolean, |b| b as u8 as f64, |s, slot| s.boolean[slot], |s, slot, b| s.boolean[slot] = b)
    }

    fn do_step(&mut self, t: f64, h: f64) -> Outcome {
        let sim = &mut self.sim;
        if !(h > 0.0 && h.is_finite()) {
            return Err(Failure::error(format!("communicationStepSize = {} must be positive and finite", Num(h))));
        }
        if !t.is_finite() || !same_time(t, sim.time, h) {
            return Err(Failure::error(format!(
                "currentCommunicationPoint = {} differs from the FMU's time {}: steps must follow each other",
                Num(t),
                Num(sim.time)
            )));
        }
        if !(t + h).is_finite() {
            return Err(Failure::error(format!("a step of {} s from t = {} overflows the time", Num(h), Num(t))));
        }
        if t + h == t {
            return Err(Failure::error(format!(
                "a step of {} s from t = {} does not advance the time in double precision: the step is below the time resolution there",
                Num(h),
                Num(t)
            )));
        }
        if let Some(stop) = sim.stop_time {
            // A master that adds up its steps lands near, not on, its stop time: within rounding.
            if t + h > stop && (t + h - stop) > TIME_TOLERANCE * stop.abs().max(1.0) {
                return Err(Failure::error(format!(
                    "a step to t = {} passes the stop time {} set by {}",
                    Num(t + h),
                    Num(stop),
                    self.dialect.sets_stop_time
                )));
            }
        }
        // The model steps with its outputs at t current (the controller holds the very torque
        // the master read, or would have read, at this point), and never with one that overflowed.
        self.refresh_outputs()?;
        let sim = &mut self.sim;
        // The step may overwrite outputs (a composite's parts' outputs as it steps them): they are
        // recomputed before the next read, whether the step succeeds or not.
        sim.outputs_stale = true;
        let warning =
            sim.model.do_step(sim.store.values_mut(), t, h, &sim.exchange).map_err(|refusal| match refusal {
                StepRefusal::Discard(why) => Failure::discard(why),
                StepRefusal::Error(why) => Failure::error(why),
            })?;
        sim.time = t + h;
        sim.outputs_stale = true;
        sim.exchange = Exchange::default();
        // Advice about a valid step is logged, never returned: hosts abort on anything but OK.
        if let Some(StepWarning(why)) = warning {
            self.logger.log(Status::Warning, Category::StatusWarning, &format!("{}DoStep: {why}", self.dialect.prefix));
        }
        OK
    }

    fn snapshot(&self) -> Box<dyn Any + Send> {
        Box::new(self.sim.clone())
    }

    fn restore(&mut self, snapshot: &(dyn Any + Send)) -> Outcome {
        let sim = snapshot.downcast_ref::<Simulation<M>>().ok_or_else(|| {
            Failure::error(format!("the FMU state was not made by an {} instance", self.description().model_identifier))
        })?;
        self.sim = sim.clone();
        OK
    }

    fn serialize(&self, snapshot: &(dyn Any + Send)) -> Result<Vec<u8>, Failure> {
        let sim = snapshot.downcast_ref::<Simulation<M>>().ok_or_else(|| {
            Failure::error(format!("the FMU state was not made by an {} instance", self.description().model_identifier))
        })?;
        Ok(super::serialize::encode(sim, self.description))
    }

    fn deserialize(&self, bytes: &[u8]) -> Result<Box<dyn Any + Send>, Failure> {
        super::serialize::decode::<M>(bytes, self.description, self.resources, &self.start)
            .map(|sim| Box::new(sim) as Box<dyn Any + Send>)
            .map_err(Failure::error)
    }
}
