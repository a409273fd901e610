//! One FMU instance: the generic glue between an FMI shell and a [`Model`], the same for every
//! FMI version and edition. It speaks FMI 3.0's terms: a get or a set takes value references and
//! a C array of values (`nValues` of them, which the references must account for), each
//! reference indexes the edition's table ([`References`]: one array or one scalar, or `time`), and
//! FMI 2.0 is the case where every reference holds one scalar. Values are checked here; the model
//! sees only values it accepted. Refusals name the variables they are about, in the terms of the
//! host's version ([`Dialect`]).

use super::c_arrays::{CArray, CArrayMut};
use super::description::{Causality, Kind, ModelDescription, References, Target, Variability};
use super::edition::Edition;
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

/// What the hot path of a set returns where a reference or the count is wrong: never shown, since [`Instance::first_refusal`] then names the reference or the count.
const UNREACHED: Failure = Failure { status: Status::Error, message: String::new() };

/// Relative tolerance for comparing communication points, for the rounding of t + h; never
/// more than `STEP_FRACTION` of the step, so that it cannot swallow whole samples at large t.
const TIME_TOLERANCE: f64 = 1e-9;
const STEP_FRACTION: f64 = 1e-3;

/// Sets of at most this many values between steps are written in place (see `set_in_place`):
/// enough for a 7-joint arm's reference (q_ref, qdot_ref, qddot_ref) in one call.
const IN_PLACE: usize = 32;

/// Whether a and b are the same communication point of a master stepping by h: equal up to the
/// rounding of a sum of steps (a few ulps of t), and never more apart than a fraction of h.
fn same_time(a: f64, b: f64, h: f64) -> bool {
    let scale = a.abs().max(b.abs()).max(1.0);
    let rounding = 4.0 * f64::EPSILON * scale;
    (a - b).abs() <= (TIME_TOLERANCE * scale).min(STEP_FRACTION * h).max(rounding)
}

/// One scalar as a refusal names it, in the terms of the edition the host loaded.
#[derive(Debug, Clone, Copy)]
pub struct Named<'a> {
    /// The scalar's own name: `q[2]`, `kp`.
    pub name: &'a str,
    /// The variable it is an element of, and its place there (1 for the first).
    pub variable: &'a str,
    pub element: usize,
    /// The value reference that holds it, in this edition: an array's when `array`.
    pub value_reference: u32,
    pub array: bool,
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
    /// A scalar as a message names it: FMI 2.0 "q[2] (value reference 2)", FMI 3.0
    /// "q[2] (element 2 of q, value reference 1)".
    pub scalar: fn(&Named) -> String,
    /// What the refusal of an unknown value reference adds ("" or the version's hint).
    pub unknown: &'static str,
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

/// A host's Boolean values: FMI 2.0's fmi2Boolean is a C int, FMI 3.0's fmi3Boolean a C bool,
/// read as a byte (any non-zero byte is true: a C bool from a careless host is no Rust bool).
#[derive(Debug, Clone, Copy)]
pub enum Booleans<'a> {
    Int(CArray<'a, i32>),
    Byte(CArray<'a, u8>),
}

/// A host's array to write Boolean values into, as [`Booleans`].
#[derive(Debug)]
pub enum BooleansMut<'a> {
    Int(CArrayMut<'a, i32>),
    Byte(CArrayMut<'a, u8>),
}

/// One kind of value as the store keeps it and a host's array carries it: the get and set below
/// are written once for all of them, and compiled for each.
trait Column {
    const KIND: Kind;
    type Stored: Copy;
    type Host: Copy;
    fn slots(store: &Store) -> &[Self::Stored];
    fn slots_mut(store: &mut Store) -> &mut [Self::Stored];
    fn to_host(x: Self::Stored) -> Self::Host;
    fn from_host(x: Self::Host) -> Self::Stored;
    /// As a number: for the range check, and to tell whether a set changed a value.
    fn number(x: Self::Stored) -> f64;
    /// The independent variable's value, where this kind can hold it.
    fn time(t: f64) -> Self::Host;
}

struct Reals;
struct Integers;
/// FMI 2.0's Booleans.
struct IntBooleans;
/// FMI 3.0's Booleans.
struct ByteBooleans;

impl Column for Reals {
    const KIND: Kind = Kind::Real;
    type Stored = f64;
    type Host = f64;
    fn slots(store: &Store) -> &[f64] {
        &store.real
    }
    fn slots_mut(store: &mut Store) -> &mut [f64] {
        &mut store.real
    }
    fn to_host(x: f64) -> f64 {
        x
    }
    fn from_host(x: f64) -> f64 {
        x
    }
    fn number(x: f64) -> f64 {
        x
    }
    fn time(t: f64) -> f64 {
        t
    }
}

impl Column for Integers {
    const KIND: Kind = Kind::Integer;
    type Stored = i32;
    type Host = i32;
    fn slots(store: &Store) -> &[i32] {
        &store.integer
    }
    fn slots_mut(store: &mut Store) -> &mut [i32] {
        &mut store.integer
    }
    fn to_host(x: i32) -> i32 {
        x
    }
    fn from_host(x: i32) -> i32 {
        x
    }
    fn number(x: i32) -> f64 {
        x as f64
    }
    fn time(t: f64) -> i32 {
        t as i32
    }
}

/// A Boolean has no range: as a number it is only compared with its old value.
macro_rules! booleans {
    ($column:ident, $host:ty) => {
        impl Column for $column {
            const KIND: Kind = Kind::Boolean;
            type Stored = bool;
            type Host = $host;
            fn slots(store: &Store) -> &[bool] {
                &store.boolean
            }
            fn slots_mut(store: &mut Store) -> &mut [bool] {
                &mut store.boolean
            }
            fn to_host(b: bool) -> $host {
                b as $host
            }
            fn from_host(b: $host) -> bool {
                b != 0
            }
            fn number(b: bool) -> f64 {
                b as u8 as f64
            }
            fn time(t: f64) -> $host {
                (t != 0.0) as $host
            }
        }
    };
}
booleans!(IntBooleans, i32);
booleans!(ByteBooleans, u8);

/// What `vr` names in `references` for a set of `kind`, if it may be set at all (not the
/// independent variable) and its values end within the `n_values` the host gave, after the `at`
/// before them: the check of every reference on the hot path of a set, a bounds check and a few
/// compares. Where it fails, [`Instance::first_refusal`] says why.
#[inline]
fn usable(references: &'static References, vr: u32, kind: Kind, at: usize, n_values: usize) -> Option<&'static Target> {
    match references.get(vr) {
        Some(t) if t.kind == kind && !unusable(t, true, false) && at + t.count as usize <= n_values => Some(t),
        _ => None,
    }
}

/// What no get or set of the right kind may do: set the independent variable, or read a computed
/// variable before initialisation has computed it.
#[inline]
fn unusable(t: &Target, set: bool, instantiated: bool) -> bool {
    if set {
        t.causality == Causality::Independent
    } else {
        instantiated && t.causality.computed()
    }
}

/// Whether `value` may be set now into the target `t` (past initialisation where `initialised`):
/// not computed, not a fixed parameter once initialised, finite and inside its range.
#[inline]
fn settable(t: &Target, value: f64, initialised: bool) -> bool {
    let fixed_too_late = t.causality == Causality::Parameter && t.variability == Variability::Fixed && initialised;
    !(t.causality.computed() || fixed_too_late) && t.admits(value)
}

/// What a shell holds per instance.
pub type Component = Box<dyn Slave>;

/// What a shell brings to a new instance: the host's logger, how its FMI version speaks, and the
/// edition of the model description the host loaded.
pub struct Host {
    pub logger: Logger,
    pub dialect: &'static Dialect,
    pub edition: Edition,
}

pub struct Instance<M: Model> {
    pub logger: Logger,
    dialect: &'static Dialect,
    description: &'static ModelDescription,
    /// How the edition the host loaded numbers the variables.
    references: &'static References,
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
    /// How the edition the host loaded numbers the variables.
    fn references(&self) -> &'static References;
    fn guid(&self) -> &'static str {
        &self.description().guid
    }
    fn time(&self) -> f64;
    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Outcome;
    fn enter_initialization_mode(&mut self) -> Outcome;
    fn exit_initialization_mode(&mut self) -> Outcome;
    fn terminate(&mut self) -> Outcome;
    fn reset(&mut self) -> Outcome;
    /// The values of what `vrs` name, in order (an array's elements from the first), into
    /// `values`, which must hold exactly as many. On a refusal the values already written are
    /// undefined, as the standards allow.
    fn get_real(&mut self, vrs: &[u32], values: CArrayMut<f64>) -> Outcome;
    fn get_integer(&mut self, vrs: &[u32], values: CArrayMut<i32>) -> Outcome;
    fn get_boolean(&mut self, vrs: &[u32], values: BooleansMut) -> Outcome;
    /// Sets all these values or none.
    fn set_real(&mut self, vrs: &[u32], values: CArray<f64>) -> Outcome;
    fn set_integer(&mut self, vrs: &[u32], values: CArray<i32>) -> Outcome;
    fn set_boolean(&mut self, vrs: &[u32], values: Booleans) -> Outcome;
    fn do_step(&mut self, current_communication_point: f64, step: f64) -> Outcome;
    fn snapshot(&self) -> Box<dyn Any + Send>;
    fn restore(&mut self, snapshot: &(dyn Any + Send)) -> Outcome;
    fn serialize(&self, snapshot: &(dyn Any + Send)) -> Result<Vec<u8>, Failure>;
    fn deserialize(&self, bytes: &[u8]) -> Result<Box<dyn Any + Send>, Failure>;
}

impl<M: Model> Instance<M> {
    /// An instance of the model `description` describes, for `host`, made from `resources`,
    /// starting from the declared start values; or why they are no valid model (the start values
    /// of every shipped description are: tests/fmi_conformance.rs instantiates each).
    pub fn new(host: Host, description: &'static ModelDescription, resources: M::Resources) -> Result<Self, String> {
        let start = Store::start(description);
        let sim = Simulation::instantiated(resources, start.clone())?;
        let Host { logger, dialect, edition } = host;
        let references = description.references(edition);
        Ok(Instance { logger, dialect, description, references, resources, sim, start })
    }

    /// Why a get or set was refused, in the order the standards read a call: an unknown
    /// reference, one of another type or not usable now, the count of values — and only where
    /// all those are right, `found`, what the call ran into (a value refused, the host's array,
    /// the model). A set checks as it writes (and undoes what it wrote on refusal); this, out of
    /// line, says why it stopped, as if everything had been checked first.
    #[cold]
    #[inline(never)]
    fn first_refusal(&self, vrs: &[u32], n_values: usize, kind: Kind, set: bool, found: Failure) -> Failure {
        self.resolve(vrs, n_values, kind, set).err().unwrap_or(found)
    }

    /// What `vrs` names, once `resolve` accepted it.
    #[inline]
    fn target(&self, vr: u32) -> &'static Target {
        self.references.get(vr).expect("resolved before")
    }

    /// Checks what `vrs` name for a get (or, with `set`, a set) of `kind` now, and that they hold
    /// `n_values` values in all, allocating nothing: the refusal is built out of line.
    #[inline]
    fn resolve(&self, vrs: &[u32], n_values: usize, kind: Kind, set: bool) -> Result<(), Failure> {
        let instantiated = self.sim.state == State::Instantiated;
        let mut expected = 0usize;
        for &vr in vrs {
            match self.references.get(vr) {
                Some(t) if t.kind == kind && !unusable(t, set, instantiated) => expected += t.count as usize,
                _ => return Err(self.wrong_reference(vr, kind, set)),
            }
        }
        if expected != n_values {
            return Err(self.wrong_count(vrs, expected, n_values));
        }
        Ok(())
    }

    /// A scalar as the host's version names it.
    #[cold]
    fn named(&self, k: usize) -> String {
        let (d, r) = (self.description, self.references);
        let s = &d.scalars[k];
        let value_reference = r.holder(k);
        let array = r.get(value_reference).is_some_and(|t| t.array);
        let variable = &d.variables[s.variable].name;
        (self.dialect.scalar)(&Named { name: &s.name, variable, element: s.element + 1, value_reference, array })
    }

    #[cold]
    #[inline(never)]
    fn wrong_reference(&self, vr: u32, kind: Kind, set: bool) -> Failure {
        let (d, dialect) = (self.description, self.dialect);
        let Some(t) = self.references.get(vr) else {
            return Failure::error(format!(
                "unknown value reference {vr} (the model {} has no such variable{})",
                d.model_identifier, dialect.unknown
            ));
        };
        let name = d.name_of(t);
        if t.kind != kind {
            let (served, asked) = (dialect.type_name(t.kind), dialect.type_name(kind));
            let p = dialect.prefix;
            return Failure::error(format!(
                "value reference {vr} ({name}) is of type {served}, not {asked}: use {p}Get{served}/{p}Set{served} for it"
            ));
        }
        if set {
            return Failure::error(format!(
                "cannot set {name} (value reference {vr}): it is the independent variable, which {}DoStep advances",
                dialect.prefix
            ));
        }
        Failure::error(format!(
            "{name} (value reference {vr}) has no value before {}EnterInitializationMode: it is computed by the FMU ({:?}) and has no start value",
            dialect.prefix, t.causality
        ))
    }

    #[cold]
    #[inline(never)]
    fn wrong_count(&self, vrs: &[u32], expected: usize, n_values: usize) -> Failure {
        let d = self.description;
        let array = vrs.iter().filter_map(|&vr| self.references.get(vr)).find(|t| t.array);
        let hint = array
            .map(|a| format!(" (an array counts all its elements: {} has {})", d.name_of(a), a.count))
            .unwrap_or_default();
        Failure::error(format!("expects {expected} values for these value references, got {n_values}{hint}"))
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

    /// Everything is checked before the host's array is written: a refused get leaves it as it was.
    fn get<C: Column>(&mut self, vrs: &[u32], values: CArrayMut<C::Host>) -> Outcome {
        self.resolve(vrs, values.len(), C::KIND, false)?;
        let values = values.slice()?;
        self.refresh_outputs()?;
        let (mut at, mut outputs) = (0, false);
        let stored = C::slots(&self.sim.store);
        for &vr in vrs {
            let t = self.target(vr);
            if t.causality == Causality::Independent {
                values[at] = C::time(self.sim.time);
                at += 1;
                continue;
            }
            let (slot, n) = (t.slot as usize, t.count as usize);
            if n == 1 {
                // One value per reference: FMI 2.0's every call, and FMI 3.0's scalars.
                values[at] = C::to_host(stored[slot]);
            } else {
                for (out, &x) in values[at..at + n].iter_mut().zip(&stored[slot..slot + n]) {
                    *out = C::to_host(x);
                }
            }
            at += n;
            outputs |= t.causality == Causality::Output;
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

    /// Checks that element `k` of the target `t` (scalar `t.first + k`) may be set now to
    /// `value`. Messages are built only on refusal: an accepted set allocates nothing.
    #[inline]
    fn check_settable(&self, t: &Target, k: usize, value: f64) -> Result<(), Failure> {
        if !settable(t, value, self.initialised()) {
            return Err(self.not_settable(t.first as usize + k, value));
        }
        Ok(())
    }

    /// Past initialisation, where fixed parameters keep their values.
    #[inline]
    fn initialised(&self) -> bool {
        !matches!(self.sim.state, State::Instantiated | State::InitializationMode)
    }

    #[cold]
    #[inline(never)]
    fn not_settable(&self, k: usize, value: f64) -> Failure {
        let v = &self.description.scalars[k];
        let name = self.named(k);
        if v.causality.computed() {
            return Failure::error(format!("cannot set {name}: it is computed by the FMU ({:?})", v.causality));
        }
        if v.causality == Causality::Parameter
            && v.variability == Variability::Fixed
            && !matches!(self.sim.state, State::Instantiated | State::InitializationMode)
        {
            return Failure::error(format!(
                "cannot set {name}: a fixed parameter cannot change after initialisation (reset the instance to change it)"
            ));
        }
        Failure::error(format!("{name}{}", check_value(v, value).expect_err("refused above")))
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
            d.scalars.iter().find(|v| v.kind == Kind::Real && !reals[v.slot].is_finite()).expect("a non-finite Real");
        Failure::error(format!("rejected: with these values the output {} would be {}", v.name, Num(reals[v.slot])))
    }

    /// Sets all values, or none: a few inputs between steps in place, anything else on a copy of
    /// the store that the model checks before it is committed.
    fn set<C: Column>(&mut self, vrs: &[u32], values: CArray<C::Host>) -> Outcome {
        let n_values = values.len();
        let outcome = match values.slice() {
            Ok(values) if self.sim.state == State::StepComplete && values.len() <= IN_PLACE => {
                self.set_in_place::<C>(vrs, values)
            }
            Ok(values) => self.set_on_copy::<C>(vrs, values),
            Err(e) => Err(e),
        };
        outcome.map_err(|found| self.first_refusal(vrs, n_values, C::KIND, true, found))
    }

    /// The hot path of a master loop, a few inputs set between steps: each checked and written in
    /// place in one pass, its old value kept to roll back, so that a refused call still stores
    /// nothing. A value that is not an input's (a tunable parameter) hands the whole set to the
    /// general path.
    fn set_in_place<C: Column>(&mut self, vrs: &[u32], values: &[C::Host]) -> Outcome {
        // What was written: slot and old value. Only the first `n` entries are ever read: no need
        // to initialise the rest on every call.
        let mut written: [MaybeUninit<(usize, C::Stored)>; IN_PLACE] = [const { MaybeUninit::uninit() }; IN_PLACE];
        let mut n = 0;
        let exchange_before = self.sim.exchange;
        let (mut feeds_through, mut general) = (false, false);
        // A refused value (its scalar and the value), or a reference or count `usable` refused.
        let (mut refused, mut unusable) = (None, false);
        let (references, initialised) = (self.references, self.initialised());
        // The loop touches its locals only: the messages are made after it, if at all.
        let (stored, exchange) = (C::slots_mut(&mut self.sim.store), &mut self.sim.exchange);
        let mut at = 0;
        'references: for &vr in vrs {
            let Some(t) = usable(references, vr, C::KIND, at, values.len()) else {
                unusable = true;
                break;
            };
            if t.causality != Causality::Input {
                general = true;
                break;
            }
            for k in 0..t.count as usize {
                let value = C::from_host(values[at + k]);
                if !settable(t, C::number(value), initialised) {
                    refused = Some((t.first as usize + k, C::number(value)));
                    break 'references;
                }
                let slot = t.slot as usize + k;
                let old = stored[slot];
                exchange.record_input(C::number(old) != C::number(value));
                stored[slot] = value;
                written[n].write((slot, old));
                n += 1;
            }
            at += t.count as usize;
            feeds_through |= t.feeds_through;
        }
        let refusal = match refused {
            Some((k, value)) => Some(self.not_settable(k, value)),
            None if unusable || (at != values.len() && !general) => Some(UNREACHED),
            None => None,
        };
        // SAFETY: entries 0..n were written above.
        let written = unsafe { std::slice::from_raw_parts(written.as_ptr() as *const (usize, C::Stored), n) };
        let undo = |sim: &mut Simulation<M>| {
            // In reverse, so that a reference listed twice gets its first old value back.
            for &(slot, old) in written.iter().rev() {
                C::slots_mut(&mut sim.store)[slot] = old;
            }
            sim.exchange = exchange_before;
        };
        if let Some(e) = refusal {
            undo(&mut self.sim);
            return Err(e);
        }
        if general {
            undo(&mut self.sim);
            return self.set_on_copy::<C>(vrs, values);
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

    /// Sets all values on a copy of the store, lets the model check the result, and commits it
    /// only if everything was accepted: a rejected call stores nothing.
    fn set_on_copy<C: Column>(&mut self, vrs: &[u32], values: &[C::Host]) -> Outcome {
        let mut tentative = self.sim.store.clone();
        let mut exchange = self.sim.exchange;
        let (mut retune, mut feeds_through) = (false, false);
        let mut at = 0;
        for &vr in vrs {
            let t = usable(self.references, vr, C::KIND, at, values.len()).ok_or(UNREACHED)?;
            for k in 0..t.count as usize {
                let value = C::from_host(values[at + k]);
                self.check_settable(t, k, C::number(value))?;
                let slot = t.slot as usize + k;
                if t.causality == Causality::Input {
                    exchange.record_input(C::number(C::slots(&tentative)[slot]) != C::number(value));
                }
                C::slots_mut(&mut tentative)[slot] = value;
            }
            at += t.count as usize;
            retune |= t.causality == Causality::Parameter;
            feeds_through |= t.feeds_through;
        }
        if at != values.len() {
            return Err(UNREACHED);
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
    fn references(&self) -> &'static References {
        self.references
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

    fn get_real(&mut self, vrs: &[u32], values: CArrayMut<f64>) -> Outcome {
        self.get::<Reals>(vrs, values)
    }
    fn get_integer(&mut self, vrs: &[u32], values: CArrayMut<i32>) -> Outcome {
        self.get::<Integers>(vrs, values)
    }
    fn get_boolean(&mut self, vrs: &[u32], values: BooleansMut) -> Outcome {
        match values {
            BooleansMut::Int(values) => self.get::<IntBooleans>(vrs, values),
            BooleansMut::Byte(values) => self.get::<ByteBooleans>(vrs, values),
        }
    }
    fn set_real(&mut self, vrs: &[u32], values: CArray<f64>) -> Outcome {
        self.set::<Reals>(vrs, values)
    }
    fn set_integer(&mut self, vrs: &[u32], values: CArray<i32>) -> Outcome {
        self.set::<Integers>(vrs, values)
    }
    fn set_boolean(&mut self, vrs: &[u32], values: Booleans) -> Outcome {
        match values {
            Booleans::Int(values) => self.set::<IntBooleans>(vrs, values),
            Booleans::Byte(values) => self.set::<ByteBooleans>(vrs, values),
        }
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
        let named = |k: usize| self.named(k);
        super::serialize::decode::<M>(bytes, self.description, self.resources, &self.start, &named)
            .map(|sim| Box::new(sim) as Box<dyn Any + Send>)
            .map_err(Failure::error)
    }
}
