//! The serialized FMU state: an explicit, versioned little-endian layout, never a memory dump.
//!
//! ```text
//! magic      8 bytes   "FTCFMUS\0"
//! version    u16       FORMAT_VERSION
//! guid       u16 length + UTF-8 bytes: the model the state belongs to
//! length     u32       bytes of the payload that follows
//! payload    state u16 · time f64 · stop flag u8 + stop time f64 · outputs-stale u8 ·
//!            exchange u8 (bits: inputs set, outputs read, input changed after read) ·
//!            reals (u32 count + f64s) · integers (u32 count + i32s) · booleans (u32 count + u8s) ·
//!            dynamic state (u32 byte count + the model's own little-endian layout)
//! checksum   u32       CRC-32 of every byte before it
//! ```

use super::codec::{StateReader as Reader, StateWriter};
use super::description::{Kind, ModelDescription, Scalar};
use super::lifecycle::State;
use super::model::{Exchange, Model};
use super::simulation::{check_value, Simulation};
use super::store::Store;
use crate::core::num::Num;

const MAGIC: &[u8; 8] = b"FTCFMUS\0";
pub const FORMAT_VERSION: u16 = 2;

/// The bytes of `sim`, an instance of the model `description` describes.
pub fn encode<M: Model>(sim: &Simulation<M>, description: &ModelDescription) -> Vec<u8> {
    let mut payload = Vec::new();
    payload.extend((sim.state as u16).to_le_bytes());
    payload.extend(sim.time.to_le_bytes());
    payload.push(sim.stop_time.is_some() as u8);
    payload.extend(sim.stop_time.unwrap_or(0.0).to_le_bytes());
    payload.push(sim.outputs_stale as u8);
    let e = &sim.exchange;
    payload.push(e.inputs_set as u8 | (e.outputs_read as u8) << 1 | (e.inputs_changed_since_read as u8) << 2);
    let store = &sim.store;
    payload.extend((store.real.len() as u32).to_le_bytes());
    store.real.iter().for_each(|x| payload.extend(x.to_le_bytes()));
    payload.extend((store.integer.len() as u32).to_le_bytes());
    store.integer.iter().for_each(|x| payload.extend(x.to_le_bytes()));
    payload.extend((store.boolean.len() as u32).to_le_bytes());
    store.boolean.iter().for_each(|&x| payload.push(x as u8));
    let mut dynamic = StateWriter::default();
    sim.model.save_state(&mut dynamic);
    payload.extend((dynamic.0.len() as u32).to_le_bytes());
    payload.extend(dynamic.0);

    let guid = description.guid.as_bytes();
    let mut out = Vec::with_capacity(payload.len() + guid.len() + 24);
    out.extend(MAGIC);
    out.extend(FORMAT_VERSION.to_le_bytes());
    out.extend((guid.len() as u16).to_le_bytes());
    out.extend(guid);
    out.extend((payload.len() as u32).to_le_bytes());
    out.extend(payload);
    let checksum = crc32fast::hash(&out);
    out.extend(checksum.to_le_bytes());
    out
}

fn count(r: &mut Reader, expected: usize, what: &str) -> Result<(), String> {
    let n = r.u32(what)? as usize;
    if n != expected {
        return Err(format!("the serialized FMU state has {n} {what}, this model has {expected}"));
    }
    Ok(())
}

/// The simulation these bytes hold, for an instance of the model `description` describes, made
/// from `resources`, whose start values are `start` (which give the counts of its values);
/// `named` names a scalar (by its index) as the host's FMI version does.
pub fn decode<M: Model>(
    bytes: &[u8],
    description: &ModelDescription,
    resources: M::Resources,
    start: &Store,
    named: &dyn Fn(usize) -> String,
) -> Result<Simulation<M>, String> {
    if bytes.len() < MAGIC.len() + 4 || &bytes[..MAGIC.len()] != MAGIC {
        return Err("these bytes are not a serialized ftc-fmu state (bad magic)".into());
    }
    // The checksum at the end is read only once the header has vouched for the size: a host's
    // size may be larger than its buffer.
    let (body, tail) = bytes.split_at(bytes.len() - 4);
    let mut r = Reader { bytes: &body[MAGIC.len()..] };
    let version = r.u16("the version")?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialized FMU state format version {version} is not supported (this FMU reads version {FORMAT_VERSION})"
        ));
    }
    let guid_len = r.u16("the GUID length")? as usize;
    let guid = r.take(guid_len, "the GUID")?;
    if guid != description.guid.as_bytes() {
        return Err(format!(
            "the serialized FMU state belongs to another model (GUID {}), not {} {}",
            String::from_utf8_lossy(guid),
            description.model_identifier,
            description.guid
        ));
    }
    let length = r.u32("the payload length")? as usize;
    if length != r.bytes.len() {
        let header = bytes.len() - r.bytes.len();
        return Err(format!(
            "the serialized FMU state is truncated or padded: {} bytes, its header says {}",
            bytes.len(),
            header.saturating_add(length)
        ));
    }
    let stored = u32::from_le_bytes(tail.try_into().unwrap());
    if crc32fast::hash(body) != stored {
        return Err("the serialized FMU state is corrupted (checksum mismatch)".into());
    }
    let state_code = r.u16("the state")?;
    let state = State::ALL
        .into_iter()
        .find(|s| *s as u16 == state_code)
        .ok_or_else(|| format!("the serialized FMU state has an unknown instance state {state_code}"))?;
    let time = r.f64("the time")?;
    let has_stop = r.u8("the stop flag")? != 0;
    let stop = r.f64("the stop time")?;
    let outputs_stale = r.u8("the output flag")? != 0;
    let bits = r.u8("the exchange flags")?;
    if bits > 7 {
        return Err(format!("the serialized FMU state has unknown exchange flags {bits}"));
    }
    let exchange =
        Exchange { inputs_set: bits & 1 != 0, outputs_read: bits & 2 != 0, inputs_changed_since_read: bits & 4 != 0 };
    let mut store = start.clone();
    count(&mut r, store.real.len(), "Real values")?;
    for x in store.real.iter_mut() {
        *x = r.f64("the Real values")?;
    }
    count(&mut r, store.integer.len(), "Integer values")?;
    for x in store.integer.iter_mut() {
        *x = r.i32("the Integer values")?;
    }
    count(&mut r, store.boolean.len(), "Boolean values")?;
    for x in store.boolean.iter_mut() {
        *x = r.u8("the Boolean values")? != 0;
    }
    let dynamic_len = r.u32("the dynamic state length")? as usize;
    let dynamic = r.take(dynamic_len, "the dynamic state")?;
    if !r.bytes.is_empty() {
        return Err(format!("the serialized FMU state has {} unexpected trailing bytes", r.bytes.len()));
    }
    // A saved instance never stands past its stop time (steps beyond it are refused).
    if !time.is_finite() || (has_stop && !(stop.is_finite() && time - stop <= 1e-9 * stop.abs().max(1.0))) {
        return Err(format!("the serialized FMU state holds an invalid time {} or stop time {}", Num(time), Num(stop)));
    }
    // Only the states in which an FMU state may be taken can have been saved; any other
    // (StartAndEnd, StepInProgress, Fatal) would leave the instance unfreeable or stuck.
    if !state.can_be_saved() {
        return Err(format!(
            "the serialized FMU state claims the instance state {}, in which no state can be saved",
            state.name()
        ));
    }
    // Every value as strictly as a set of it: finite, in its declared range, a valid selector.
    for (k, v) in description.scalars.iter().enumerate() {
        let value = match v.kind {
            Kind::Real => store.real[v.slot],
            Kind::Integer => store.integer[v.slot] as f64,
            Kind::Boolean => continue,
        };
        if !v.causality.computed() {
            check_value(v, value).map_err(|why| {
                format!("the serialized FMU state holds a value this model rejects: {}{why}", named(k))
            })?;
        }
    }
    M::check(resources, store.values())
        .map_err(|why| format!("the serialized FMU state holds values this model rejects: {why}"))?;
    let mut dynamic = Reader { bytes: dynamic };
    let model = M::restore_state(resources, store.values(), time, &mut dynamic)
        .map_err(|why| format!("the serialized FMU state is invalid: {why}"))?;
    if !dynamic.bytes.is_empty() {
        return Err("the serialized FMU state has unexpected bytes in its dynamic state".into());
    }
    // Where a set of these values would have computed the outputs (initialisation, between
    // steps, outputs current), they must be finite, as for that set. Elsewhere (Instantiated,
    // after an error) the stored outputs mean nothing; every read recomputes and checks them.
    if matches!(state, State::InitializationMode | State::StepComplete) && !outputs_stale {
        let mut outputs = store.clone();
        model.update_outputs(outputs.values_mut(), time, &exchange);
        let computed = |v: &&Scalar| v.kind == Kind::Real && v.causality.computed();
        if let Some(v) = description.scalars.iter().filter(computed).find(|v| !outputs.real[v.slot].is_finite()) {
            return Err(format!(
                "the serialized FMU state is rejected: with its values the output {} would be {}",
                v.name,
                Num(outputs.real[v.slot])
            ));
        }
    }
    // The stored outputs are not trusted: they are recomputed from the state before any use.
    Ok(Simulation { state, store, model, time, stop_time: has_stop.then_some(stop), outputs_stale: true, exchange })
}
