//! A serialized FMU state opened for tampering, the way an attacker with the layout would:
//! fields rewritten, then the checksum recomputed so that only the validation can refuse it. The
//! layout is the library's (src/fmu/serialize.rs), the same in both FMI versions.

use super::Model;

pub struct Crafted {
    pub bytes: Vec<u8>,
    payload: usize,
    reals: usize,
    integers: usize,
}

/// The store slot of a scalar (an element by its FMI 2.0 name): no modelDescription.xml says
/// where a state keeps a value.
pub fn slot(model: &Model, scalar: &str) -> usize {
    let v = model.neutral().scalars.iter().find(|v| v.name == scalar);
    v.unwrap_or_else(|| panic!("{model:?} has no scalar {scalar}")).slot
}

/// How many Real and Integer slots the model's store has.
pub fn counts(model: &Model) -> (usize, usize) {
    use ftc_fmu::fmu::description::Kind;
    let n = |kind: Kind| model.neutral().scalars.iter().filter(|v| v.kind == kind).count();
    (n(Kind::Real), n(Kind::Integer))
}

impl Crafted {
    pub fn open(bytes: Vec<u8>) -> Crafted {
        let guid_len = u16::from_le_bytes([bytes[10], bytes[11]]) as usize;
        let payload = 12 + guid_len + 4;
        // state u16, time f64, stop flag u8, stop f64, outputs-stale u8, exchange u8, then the Real count.
        let real_count_at = payload + 2 + 8 + 1 + 8 + 1 + 1;
        let n_reals = u32::from_le_bytes(bytes[real_count_at..real_count_at + 4].try_into().unwrap()) as usize;
        let reals = real_count_at + 4;
        let integers = reals + 8 * n_reals + 4;
        Crafted { bytes, payload, reals, integers }
    }
    pub fn state_code(mut self, code: u16) -> Self {
        self.bytes[self.payload..self.payload + 2].copy_from_slice(&code.to_le_bytes());
        self
    }
    pub fn time(mut self, t: f64) -> Self {
        self.bytes[self.payload + 2..self.payload + 10].copy_from_slice(&t.to_le_bytes());
        self
    }
    pub fn stop_time(mut self, t: Option<f64>) -> Self {
        self.bytes[self.payload + 10] = t.is_some() as u8;
        self.bytes[self.payload + 11..self.payload + 19].copy_from_slice(&t.unwrap_or(0.0).to_le_bytes());
        self
    }
    pub fn real(mut self, slot: usize, x: f64) -> Self {
        let at = self.reals + 8 * slot;
        self.bytes[at..at + 8].copy_from_slice(&x.to_le_bytes());
        self
    }
    pub fn integer(mut self, slot: usize, x: i32) -> Self {
        let at = self.integers + 4 * slot;
        self.bytes[at..at + 4].copy_from_slice(&x.to_le_bytes());
        self
    }
    /// Where the model's own (dynamic) state starts: after the Integers, the Booleans and the
    /// dynamic state's length.
    fn dynamic(&self) -> usize {
        let count = |at: usize| u32::from_le_bytes(self.bytes[at..at + 4].try_into().unwrap()) as usize;
        let booleans = self.integers + 4 * count(self.integers - 4);
        booleans + 4 + count(booleans) + 4
    }
    /// The `index`-th f64 of the model's dynamic state (a controller's: x̂1, x̂2, ζ̂, the
    /// low-pass's previous, per joint; then α, the ramp's start per joint, the clock start, the
    /// held command per joint).
    pub fn dynamic_f64(mut self, index: usize, x: f64) -> Self {
        let at = self.dynamic() + 8 * index;
        self.bytes[at..at + 8].copy_from_slice(&x.to_le_bytes());
        self
    }
    /// A u64 of the dynamic state after `f64s` f64s (a controller's tick count).
    pub fn dynamic_u64(mut self, f64s: usize, x: u64) -> Self {
        let at = self.dynamic() + 8 * f64s;
        self.bytes[at..at + 8].copy_from_slice(&x.to_le_bytes());
        self
    }
    /// The bytes with a valid checksum.
    pub fn seal(mut self) -> Vec<u8> {
        let n = self.bytes.len() - 4;
        let checksum = crc32fast::hash(&self.bytes[..n]);
        self.bytes[n..].copy_from_slice(&checksum.to_le_bytes());
        self.bytes
    }
}
