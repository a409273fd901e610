//! C arrays handed over by a host, as slices: the same checks for every FMI shell.

use super::status::Failure;
use std::marker::PhantomData;

/// Why a C array of n elements at p cannot be a slice: NULL while holding elements, or a
/// count no array in memory can have.
fn refuse_array<T>(p: *const T, n: usize, what: &str) -> Result<(), Failure> {
    if p.is_null() {
        return Err(Failure::error(format!("{what} is NULL but {n} elements were announced")));
    }
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(Failure::error(format!("{what}: {n} elements cannot be an array in memory")));
    }
    Ok(())
}

/// A slice from a C array, refusing NULL when it must hold elements.
/// # Safety
/// `p` points to `n` readable elements, or `n` is 0.
pub unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], Failure> {
    if n == 0 {
        return Ok(&[]);
    }
    refuse_array(p, n, what)?;
    Ok(std::slice::from_raw_parts(p, n))
}

/// A mutable slice from a C array, refusing NULL when it must hold elements.
///
/// # Safety
/// `p` points to `n` writable elements, or `n` is 0.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], Failure> {
    if n == 0 {
        return Ok(&mut []);
    }
    refuse_array(p, n, what)?;
    Ok(std::slice::from_raw_parts_mut(p, n))
}

/// How often a list the host hands over (value references, log categories) may name each of the
/// things it can name. The standards allow repeats but bound nothing; this bound lets an absurd
/// count be refused before the first element is read, where only the count says how long the
/// host's array is.
pub const REPEATS: usize = 16;

/// A slice from a C array listing at most `REPEATS` times each of `things` things (`of` names
/// them for the message), refusing a longer count unread.
///
/// # Safety
/// As [`slice`].
pub unsafe fn list<'a, T>(p: *const T, n: usize, things: usize, of: &str, what: &str) -> Result<&'a [T], Failure> {
    let most = things.saturating_mul(REPEATS);
    if n > most {
        return Err(Failure::error(format!(
            "{what}: {n} elements announced, but no list of {of} needs more than {most}"
        )));
    }
    slice(p, n, what)
}

/// A host's C array of values (FMI 3.0's `values` and `nValues`, FMI 2.0's `value` and `nvr`),
/// handed to the neutral layer unread: the count the value references hold is checked before it
/// becomes a slice, so that an absurd count is refused as a wrong count, never dereferenced.
#[derive(Debug, Clone, Copy)]
pub struct CArray<'a, T> {
    pointer: *const T,
    len: usize,
    what: &'static str,
    life: PhantomData<&'a [T]>,
}

impl<'a, T> CArray<'a, T> {
    /// The array of `len` values at `pointer`, named `what` in messages.
    ///
    /// # Safety
    /// `pointer` points to `len` readable values that live for `'a`, or is NULL, or `len` is 0.
    pub unsafe fn new(pointer: *const T, len: usize, what: &'static str) -> Self {
        CArray { pointer, len, what, life: PhantomData }
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The values, refusing NULL when there must be some.
    pub fn slice(self) -> Result<&'a [T], Failure> {
        // SAFETY: as `new` was promised.
        unsafe { slice(self.pointer, self.len, self.what) }
    }
}

impl<'a, T> From<&'a [T]> for CArray<'a, T> {
    fn from(values: &'a [T]) -> Self {
        CArray { pointer: values.as_ptr(), len: values.len(), what: "values[]", life: PhantomData }
    }
}

/// A host's C array to write values into, as [`CArray`].
#[derive(Debug)]
pub struct CArrayMut<'a, T> {
    pointer: *mut T,
    len: usize,
    what: &'static str,
    life: PhantomData<&'a mut [T]>,
}

impl<'a, T> CArrayMut<'a, T> {
    /// The array of `len` values at `pointer`, named `what` in messages.
    ///
    /// # Safety
    /// `pointer` points to `len` writable values that live for `'a`, or is NULL, or `len` is 0.
    pub unsafe fn new(pointer: *mut T, len: usize, what: &'static str) -> Self {
        CArrayMut { pointer, len, what, life: PhantomData }
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The values, refusing NULL when there must be some.
    pub fn slice(self) -> Result<&'a mut [T], Failure> {
        // SAFETY: as `new` was promised.
        unsafe { slice_mut(self.pointer, self.len, self.what) }
    }
}

impl<'a, T> From<&'a mut [T]> for CArrayMut<'a, T> {
    fn from(values: &'a mut [T]) -> Self {
        CArrayMut { pointer: values.as_mut_ptr(), len: values.len(), what: "values[]", life: PhantomData }
    }
}
