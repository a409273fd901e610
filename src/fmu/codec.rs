//! Little-endian writing and reading of a model's dynamic state, for the serialized FMU state.

#[derive(Debug, Default)]
pub struct StateWriter(pub Vec<u8>);

impl StateWriter {
    pub fn f64(&mut self, x: f64) {
        self.0.extend(x.to_le_bytes());
    }
    pub fn f64s(&mut self, xs: &[f64]) {
        xs.iter().for_each(|&x| self.f64(x));
    }
    pub fn u128(&mut self, x: u128) {
        self.0.extend(x.to_le_bytes());
    }
    pub fn u64(&mut self, x: u64) {
        self.0.extend(x.to_le_bytes());
    }
    pub fn u8(&mut self, x: u8) {
        self.0.push(x);
    }
}

/// Reads bytes front to back; every read names what was missing.
pub struct StateReader<'a> {
    pub bytes: &'a [u8],
}

impl<'a> StateReader<'a> {
    pub fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        if self.bytes.len() < n {
            return Err(format!("the serialized FMU state is truncated (in {what})"));
        }
        let (head, rest) = self.bytes.split_at(n);
        self.bytes = rest;
        Ok(head)
    }
    pub fn u8(&mut self, what: &str) -> Result<u8, String> {
        Ok(self.take(1, what)?[0])
    }
    pub fn u16(&mut self, what: &str) -> Result<u16, String> {
        Ok(u16::from_le_bytes(self.take(2, what)?.try_into().unwrap()))
    }
    pub fn u32(&mut self, what: &str) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4, what)?.try_into().unwrap()))
    }
    pub fn i32(&mut self, what: &str) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.take(4, what)?.try_into().unwrap()))
    }
    pub fn f64(&mut self, what: &str) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.take(8, what)?.try_into().unwrap()))
    }
    /// A finite f64.
    pub fn finite(&mut self, what: &str) -> Result<f64, String> {
        let x = self.f64(what)?;
        if !x.is_finite() {
            return Err(format!("the serialized FMU state holds a non-finite {what}"));
        }
        Ok(x)
    }
    pub fn u64(&mut self, what: &str) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8, what)?.try_into().unwrap()))
    }
    /// `n` finite f64s.
    pub fn finite_array<const N: usize>(&mut self, what: &str) -> Result<[f64; N], String> {
        let mut values = [0.0; N];
        for x in values.iter_mut() {
            *x = self.finite(what)?;
        }
        Ok(values)
    }
    pub fn u128(&mut self, what: &str) -> Result<u128, String> {
        Ok(u128::from_le_bytes(self.take(16, what)?.try_into().unwrap()))
    }
}
