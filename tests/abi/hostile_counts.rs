//! Counts a host passes beside its arrays, checked before any memory is touched, on every
//! (version, model) pair and every type it has: the number of value references against what a
//! list of the model's variables can need, FMI 3.0's nValues against the variables' sizes (an
//! array counts all its elements), FMI 2.0's one count (short: just those served; one over: the
//! reference past the list is refused), the log categories, and the sizes of serialized FMU
//! states. Each count is tried at 0, n − 1, n + 1, 2^27, 2^40 and usize::MAX with buffers of
//! exactly the length the test can give (the honest one where the count is absurd), so that
//! valgrind, which the full tier runs these cases under, sees any access past them. Every
//! refusal is an Error whose message names the function, the count and what was expected; the
//! buffers are untouched, nothing is stored, and no call allocates in proportion to a count.

use super::allocations::watched;
use crate::host::{pairs, Call, FmuState, Host, Kind, Pair, Raw, ERROR, OK};
use ftc_fmu::fmu::c_arrays::REPEATS;
use std::ffi::c_char;
use std::process::Command;

const ABSURD: [usize; 3] = [1 << 27, 1 << 40, usize::MAX];

/// The wrong counts tried against an honest count n: none, one short, one over, the absurd ones.
fn wrong_counts(n: usize) -> Vec<usize> {
    let mut counts: Vec<usize> =
        [0, n.saturating_sub(1), n + 1].into_iter().chain(ABSURD).filter(|&c| c != n).collect();
    counts.dedup();
    counts
}

/// How long the test's buffer is for a count: the count where that is small, else the honest
/// length (so an absurd count always comes with a buffer far shorter than it claims).
fn buffer_len(count: usize, honest: usize) -> usize {
    if count <= honest + 1 {
        count
    } else {
        honest
    }
}

/// The most value references a call may list: each of the model's variables (FMI 3.0's
/// independent variable too) up to `REPEATS` times.
fn most_references(f: &dyn Host) -> usize {
    f.description().variables.len() * REPEATS
}

/// The refusal of a list longer than any the model can need.
fn too_many(function: &str, array: &str, count: usize, most: usize) -> String {
    format!(
        "{function}: {array}: {count} elements announced, but no list of this model's variables needs more than {most}"
    )
}

fn assert_logged(last: String, function: &str, expected: &str, what: &str) {
    assert!(last.starts_with(&format!("{function}: ")), "{what}: {last}");
    assert!(last.contains(expected), "{what}: expected \"{expected}\" in: {last}");
}

/// A byte no value of any type here holds in every byte: a write into a buffer shows.
const SENTINEL: u8 = 0xA5;

/// `n` values of `kind` in the version's C type, every byte the sentinel, aligned for f64.
struct Buffer {
    words: Vec<u64>,
    len: usize,
}

impl Buffer {
    fn new(f: &dyn Host, kind: Kind, n: usize) -> Buffer {
        let len = n * f.value_size(kind);
        Buffer { words: vec![u64::from_ne_bytes([SENTINEL; 8]); len.div_ceil(8)], len }
    }
    fn holding(f: &dyn Host, kind: Kind, bytes: &[u8]) -> Buffer {
        let mut b = Buffer::new(f, kind, bytes.len() / f.value_size(kind));
        b.bytes_mut().copy_from_slice(bytes);
        b
    }
    fn ptr(&mut self) -> *mut u8 {
        self.words.as_mut_ptr() as *mut u8
    }
    fn bytes(&self) -> &[u8] {
        unsafe { std::slice::from_raw_parts(self.words.as_ptr() as *const u8, self.len) }
    }
    fn bytes_mut(&mut self) -> &mut [u8] {
        unsafe { std::slice::from_raw_parts_mut(self.words.as_mut_ptr() as *mut u8, self.len) }
    }
    fn untouched(&self) -> bool {
        self.bytes().iter().all(|&b| b == SENTINEL)
    }
}

fn get_call(kind: Kind) -> Call {
    match kind {
        Kind::Float64 => Call::GetFloat64,
        Kind::Int32 => Call::GetInt32,
        Kind::Boolean => Call::GetBoolean,
    }
}

fn set_call(kind: Kind) -> Call {
    match kind {
        Kind::Float64 => Call::SetFloat64,
        Kind::Int32 => Call::SetInt32,
        Kind::Boolean => Call::SetBoolean,
    }
}

/// An instance in Initialization Mode, where every variable can be read and set.
fn initializing(pair: Pair, label: &str) -> Box<dyn Host> {
    let f = pair.instantiate(label);
    assert_eq!(f.enter(0.0, None), OK, "{pair}: {}", f.last_message());
    f
}

/// After a refusal: back to Initialization Mode.
fn again(f: &dyn Host) {
    assert_eq!(f.reset(), OK);
    assert_eq!(f.enter(0.0, None), OK);
}

/// The honest values of these references, as bytes of the version's C type.
fn read(f: &dyn Host, kind: Kind, vr: &[u32], n: usize) -> Vec<u8> {
    let mut b = Buffer::new(f, kind, n);
    assert_eq!(f.get_bytes(kind, vr.as_ptr(), vr.len(), b.ptr(), n), OK, "{}: {}", f.pair(), f.last_message());
    b.bytes().to_vec()
}

/// Other values than `honest`: a Real moved by 0.5, an integer to a neighbour in its range, a
/// boolean flipped.
fn changed(f: &dyn Host, kind: Kind, honest: &[u8], ranges: &[(f64, f64)]) -> Vec<u8> {
    let size = f.value_size(kind);
    honest
        .chunks(size)
        .zip(ranges)
        .flat_map(|(value, &(min, max))| match kind {
            Kind::Float64 => (f64::from_ne_bytes(value.try_into().unwrap()) + 0.5).to_ne_bytes().to_vec(),
            Kind::Int32 => {
                let x = i32::from_ne_bytes(value.try_into().unwrap());
                let y = if (x as f64 + 1.0) <= max {
                    x + 1
                } else if (x as f64 - 1.0) >= min {
                    x - 1
                } else {
                    x
                };
                y.to_ne_bytes().to_vec()
            }
            Kind::Boolean => {
                let mut flipped = value.to_vec();
                flipped[0] = (flipped.iter().all(|&b| b == 0)) as u8;
                flipped
            }
        })
        .collect()
}

/// The known variables of `kind` that take other values together (a gain moved may be refused,
/// an input moved never is), with their honest and changed values.
fn changeable(f: &dyn Host, kind: Kind) -> Vec<(String, Vec<u8>, Vec<u8>)> {
    let d = f.description();
    let mut kept: Vec<(String, Vec<u8>, Vec<u8>)> = Vec::new();
    for v in d.interface().filter(|v| v.kind == kind && v.causality.known()) {
        let vr = [v.value_reference];
        let honest = read(f, kind, &vr, v.size());
        let other = changed(f, kind, &honest, &vec![(v.min, v.max); v.size()]);
        if other == honest {
            continue;
        }
        let mut all: Vec<u32> = kept.iter().map(|k| d.variable(&k.0).unwrap().value_reference).collect();
        all.push(v.value_reference);
        let mut values: Vec<u8> = kept.iter().flat_map(|k| k.2.clone()).collect();
        values.extend(&other);
        let n = values.len() / f.value_size(kind);
        let b = Buffer::holding(f, kind, &values);
        if f.set_bytes(kind, all.as_ptr(), all.len(), b.bytes().as_ptr(), n) == OK {
            kept.push((v.name.clone(), honest, other));
        }
        again(f);
    }
    kept
}

/// The variables `names` of one type hold n values (arrays all their elements): in FMI 3.0, n
/// values are served, every other nValues refused naming n, the buffer untouched and nothing
/// stored; in FMI 2.0, whose one count is also the number of references, n − 1 and fewer are
/// served, one more lists a reference the model lacks, and absurd counts are refused unread.
fn value_counts(pair: Pair, kind: Kind, chosen: &[(String, Vec<u8>, Vec<u8>)]) {
    let names: Vec<&str> = chosen.iter().map(|c| c.0.as_str()).collect();
    let label = format!("counts-{kind:?}-{}", names.join(","));
    let f = initializing(pair, &label);
    let d = f.description();
    let vr: Vec<u32> = names.iter().map(|n| d.variable(n).unwrap().value_reference).collect();
    let size = f.value_size(kind);
    let honest: Vec<u8> = chosen.iter().flat_map(|c| c.1.clone()).collect();
    let other: Vec<u8> = chosen.iter().flat_map(|c| c.2.clone()).collect();
    let n = honest.len() / size;
    let (get, set) = (f.name_of(get_call(kind)), f.name_of(set_call(kind)));
    let set_all = |values: &[u8]| {
        let b = Buffer::holding(&*f, kind, values);
        f.set_bytes(kind, vr.as_ptr(), vr.len(), b.bytes().as_ptr(), n)
    };
    // The honest count is served, so that each refusal below is its count's.
    assert_eq!(set_all(&other), OK, "{pair}: {}", f.last_message());
    assert_eq!(read(&*f, kind, &vr, n), other);
    assert_eq!(set_all(&honest), OK);
    let most = most_references(&*f);
    for count in wrong_counts(n) {
        let what = format!("{pair}: {get} of {names:?} with the count {count}");
        let len = buffer_len(count, n);
        let mut out = Buffer::new(&*f, kind, len);
        let values = Buffer::holding(&*f, kind, &other.iter().copied().cycle().take(len * size).collect::<Vec<u8>>());
        if pair.version.is_fmi3() {
            let expected = format!("expects {n} values for these value references, got {count}");
            let status = watched(&what, || f.get_bytes(kind, vr.as_ptr(), vr.len(), out.ptr(), count));
            assert_eq!(status, ERROR, "{what}");
            assert_logged(f.last_message(), get, &expected, &what);
            assert!(out.untouched(), "{what}: the get wrote {:?}", out.bytes());
            again(&*f);
            let status = watched(&what, || f.set_bytes(kind, vr.as_ptr(), vr.len(), values.bytes().as_ptr(), count));
            assert_eq!(status, ERROR, "{what}");
            assert_logged(f.last_message(), set, &expected, &what);
            assert_eq!(read(&*f, kind, &vr, n), honest, "{what}: the refused set stored values");
            again(&*f);
            continue;
        }
        // FMI 2.0: the count is the number of references.
        const UNKNOWN: u32 = 999_999;
        let listed: Vec<u32> =
            if count == n + 1 { vr.iter().copied().chain([UNKNOWN]).collect() } else { vr[..len].to_vec() };
        let expected = if count == n + 1 {
            format!("unknown value reference {UNKNOWN}")
        } else {
            too_many(get, f.arguments()[0], count, most)
        };
        let status = watched(&what, || f.get_bytes(kind, listed.as_ptr(), count, out.ptr(), count));
        if count < n {
            assert_eq!(status, OK, "{what}: {}", f.last_message());
            assert_eq!(out.bytes(), &honest[..count * size], "{what}");
        } else {
            assert_eq!(status, ERROR, "{what}");
            assert_logged(f.last_message(), get, &expected, &what);
            if count > n + 1 {
                assert!(out.untouched(), "{what}: the get wrote {:?}", out.bytes());
            }
            again(&*f);
        }
        let status = watched(&what, || f.set_bytes(kind, listed.as_ptr(), count, values.bytes().as_ptr(), count));
        if count < n {
            assert_eq!(status, OK, "{what}: {}", f.last_message());
            assert_eq!(read(&*f, kind, &vr, n)[..count * size], other[..count * size], "{what}");
            assert_eq!(set_all(&honest), OK);
        } else {
            assert_eq!(status, ERROR, "{what}");
            assert_logged(f.last_message(), set, &expected.replace(get, set), &what);
            // After the Error the values can still be read: nothing was stored.
            assert_eq!(read(&*f, kind, &vr, n), honest, "{what}: the refused set stored values");
            again(&*f);
        }
    }
}

#[test]
fn value_counts_of_every_type_are_served_or_refused_unread() {
    for pair in pairs() {
        let f = initializing(pair, "counts-probe");
        for kind in Kind::ALL {
            let chosen = changeable(&*f, kind);
            if chosen.is_empty() {
                continue;
            }
            // One variable (an array, where the version has them), then all of them at once.
            value_counts(pair, kind, &chosen[..1]);
            value_counts(pair, kind, &chosen);
        }
    }
}

/// More value references than any list of the model's variables needs are refused before the
/// first is read: the host's array holds one, whatever it announces.
#[test]
fn absurd_numbers_of_value_references_are_refused_unread() {
    for pair in pairs() {
        let f = initializing(pair, "counts-references");
        let most = most_references(&*f);
        let d = f.description();
        let q = d.interface().find(|v| v.kind == Kind::Float64).unwrap();
        for kind in Kind::ALL {
            for count in ABSURD.into_iter().chain([most + 1]) {
                let listed = if count == most + 1 { vec![q.value_reference; count] } else { vec![q.value_reference] };
                for call in [get_call(kind), set_call(kind)] {
                    let what = format!("{pair}: {call:?} with {count} value references");
                    let mut values = Buffer::new(&*f, kind, 2);
                    let status = watched(&what, || match call {
                        Call::GetFloat64 | Call::GetInt32 | Call::GetBoolean => {
                            f.get_bytes(kind, listed.as_ptr(), count, values.ptr(), 2)
                        }
                        _ => f.set_bytes(kind, listed.as_ptr(), count, values.ptr(), 2),
                    });
                    assert_eq!(status, ERROR, "{what}");
                    let function = f.name_of(call);
                    assert_logged(
                        f.last_message(),
                        function,
                        &too_many(function, f.arguments()[0], count, most),
                        &what,
                    );
                    assert!(values.untouched() || call != get_call(kind), "{what}: the get wrote its buffer");
                    again(&*f);
                }
            }
        }
    }
}

#[test]
fn a_variable_may_be_listed_up_to_the_limit_and_not_once_more() {
    for pair in pairs() {
        let f = initializing(pair, "counts-repeats");
        let most = most_references(&*f);
        let q = f.description().interface().find(|v| v.kind == Kind::Float64 && v.causality.known()).unwrap();
        let current = f.get_f64(&[&q.name]);
        let mut vr = vec![q.value_reference; most];
        let mut out = vec![f64::NAN; most * q.size()];
        assert_eq!(f.get_f64_ptr(vr.as_ptr(), most, out.as_mut_ptr(), out.len()), OK, "{pair}: {}", f.last_message());
        assert!(out.chunks(q.size()).all(|c| c == current), "{pair}: every copy is the variable's values");
        assert_eq!(f.set_f64_ptr(vr.as_ptr(), most, out.as_ptr(), out.len()), OK, "{pair}: {}", f.last_message());
        // One more is refused, even where every element is readable.
        vr.push(vr[0]);
        out.extend(current.iter().copied());
        assert_eq!(f.get_f64_ptr(vr.as_ptr(), most + 1, out.as_mut_ptr(), out.len()), ERROR, "{pair}");
        let function = f.name_of(Call::GetFloat64);
        assert_logged(f.last_message(), function, &too_many(function, f.arguments()[0], most + 1, most), "most + 1");
    }
}

// Log categories ---------------------------------------------------------------------------------

#[test]
fn absurd_numbers_of_log_categories_are_refused_unread() {
    for pair in pairs() {
        let f = pair.ready("counts-categories");
        let most = f.description().log_categories.len() * REPEATS;
        let all: Vec<*const c_char> = vec![c"logAll".as_ptr(); most + 1];
        assert_eq!(f.set_debug_logging_ptr(true, most, all.as_ptr()), OK, "{pair}: {}", f.last_message());
        let one = [c"logAll".as_ptr()];
        for count in [most + 1].into_iter().chain(ABSURD) {
            let expected = format!(
                "categories[]: {count} elements announced, but no list of the log categories needs more than {most}"
            );
            let what = format!("{pair}: SetDebugLogging with nCategories = {count}");
            // The buffer holds one category: the count is refused before the second is read.
            let buffer = if count == most + 1 { all.as_ptr() } else { one.as_ptr() };
            assert_eq!(watched(&what, || f.set_debug_logging_ptr(true, count, buffer)), ERROR, "{what}");
            assert_logged(f.last_message(), f.name_of(Call::SetDebugLogging), &expected, &what);
            assert_eq!(f.reset(), OK);
        }
    }
}

// Serialized FMU states --------------------------------------------------------------------------

/// A serialized state's size: any other is refused, read no further than the header, which
/// says how long the state is; the bytes are the state's own, exactly as many as the test has.
#[test]
fn deserializing_with_a_wrong_size_is_refused_without_reading_past_the_bytes() {
    for pair in pairs() {
        let f = pair.ready("counts-state");
        let bytes = f.saved_bytes();
        let len = bytes.len();
        for size in wrong_counts(len) {
            let what = format!("{pair}: deserialize of {len} bytes with size = {size}");
            let mut given = bytes.clone();
            given.resize(buffer_len(size, len), 0);
            let expected = match size {
                0 => "bad magic".to_string(),
                s if s == usize::MAX => format!("serializedState[]: {size} elements cannot be an array in memory"),
                s => format!("the serialized FMU state is truncated or padded: {s} bytes, its header says {len}"),
            };
            let mut state = FmuState::NULL;
            let status = watched(&what, || f.deserialize_raw(&given, size, &mut state));
            assert!(state.is_null(), "{what}");
            assert_eq!(status, ERROR, "{what}");
            assert_logged(f.last_message(), f.name_of(Call::DeserializeFMUState), &expected, &what);
            assert_eq!(f.reset(), OK);
            f.initialise();
        }
    }
}

/// The size a host gives its buffer is an upper bound: a shorter one is refused naming the size
/// needed, a longer one (even an absurd one) gets exactly the state's bytes.
#[test]
fn serializing_writes_exactly_the_state_into_a_buffer_of_any_larger_size() {
    for pair in pairs() {
        let f = pair.ready("counts-serialize");
        let s = f.get_state();
        let state = f.serialize(s);
        let len = state.len();
        for size in wrong_counts(len) {
            let what = format!("{pair}: serialize into {} bytes with size = {size}", buffer_len(size, len));
            let mut buffer = vec![0u8; buffer_len(size, len)];
            let status = watched(&what, || f.serialize_into(s, &mut buffer, size));
            if size < len {
                assert_eq!(status, ERROR, "{what}");
                let expected = format!("the buffer holds {size} bytes, the state needs {len}");
                assert_logged(f.last_message(), f.name_of(Call::SerializeFMUState), &expected, &what);
                assert_eq!(f.set_state(s), OK, "{what}: a state of its own recovers the instance");
            } else {
                assert_eq!(status, OK, "{what}");
                assert_eq!(buffer[..len], state, "{what}");
            }
        }
        f.free_state(s);
    }
}

// What only one version has ----------------------------------------------------------------------

/// FMI 3.0's types these models have no variables of, and its Clocks: no references and no
/// values is a no-op; values without references are refused naming 0; a reference (of a Float64
/// variable) is refused naming it whatever nValues; absurd numbers of references are refused
/// unread; the buffers are never touched.
#[test]
fn fmi3_types_without_variables_are_refused_without_touching_the_buffers() {
    for pair in pairs().filter(|p| p.version.is_fmi3()) {
        let f = initializing(pair, "counts-absent");
        let Raw::Fmi3(c) = f.raw() else { unreachable!() };
        let most = most_references(&*f);
        let q = f.description().interface().filter(|v| v.kind == Kind::Float64).max_by_key(|v| v.size()).unwrap();
        let by_reference = |type_name: &str| {
            format!(
                "value reference {} ({}) is of type Float64, and these models have no {type_name} variables",
                q.value_reference, q.name
            )
        };
        for absent in absent::TYPES {
            for (function, call) in [(absent.get, absent.get_fn), (absent.set, absent.set_fn)] {
                assert_eq!(
                    crate::host::fmi3::status(call(c, std::ptr::null(), 0, std::ptr::null_mut(), 0)),
                    OK,
                    "{pair}: {function}"
                );
                for (vr, counts, expected) in [
                    (vec![], wrong_counts(0), None),
                    (
                        vec![q.value_reference],
                        [0, 1, 2, 3].into_iter().chain(ABSURD).collect(),
                        Some(by_reference(absent.name)),
                    ),
                ] {
                    for count in counts {
                        let what = format!("{pair}: {function} with {} references and nValues = {count}", vr.len());
                        let expected = expected
                            .clone()
                            .unwrap_or(format!("expects 0 values for these value references, got {count}"));
                        let mut out = vec![0xA5A5_A5A5_A5A5_A5A5u64; buffer_len(count, 2)];
                        let status =
                            watched(&what, || call(c, vr.as_ptr(), vr.len(), out.as_mut_ptr() as *mut u8, count));
                        assert_eq!(crate::host::fmi3::status(status), ERROR, "{what}");
                        assert_logged(f.last_message(), function, &expected, &what);
                        assert!(out.iter().all(|&w| w == 0xA5A5_A5A5_A5A5_A5A5), "{what}: the call wrote its buffer");
                        again(&*f);
                    }
                }
                for count in ABSURD.into_iter().chain([most + 1]) {
                    let what = format!("{pair}: {function} with nValueReferences = {count}");
                    let listed =
                        if count == most + 1 { vec![q.value_reference; count] } else { vec![q.value_reference] };
                    let mut out = [0u64; 2];
                    let status = watched(&what, || call(c, listed.as_ptr(), count, out.as_mut_ptr() as *mut u8, 2));
                    assert_eq!(crate::host::fmi3::status(status), ERROR, "{what}");
                    assert_logged(
                        f.last_message(),
                        function,
                        &too_many(function, "valueReferences[]", count, most),
                        &what,
                    );
                    again(&*f);
                }
            }
        }
    }
}

/// FMI 3.0's functions without a value count, each with value buffers of its own.
mod absent {
    use fmi_sys::fmi3::*;
    use ftc_fmu::fmi3::*;

    /// A call on a buffer of bytes: (instance, references, count, values, nValues).
    pub type Raw = fn(fmi3Instance, *const u32, usize, *mut u8, usize) -> fmi3Status;

    pub struct Absent {
        pub name: &'static str,
        pub get: &'static str,
        pub set: &'static str,
        pub get_fn: Raw,
        pub set_fn: Raw,
    }

    macro_rules! absent {
        ($($name:literal: $t:ty, $get:ident, $set:ident;)*) => {
            pub const TYPES: &[Absent] = &[$(Absent {
                name: $name,
                get: stringify!($get),
                set: stringify!($set),
                get_fn: |c, vr, n, v, nv| unsafe { $get(c, vr, n, v as *mut $t, nv) },
                set_fn: |c, vr, n, v, nv| unsafe { $set(c, vr, n, v as *const $t, nv) },
            },)*
            Absent {
                name: "Binary",
                get: "fmi3GetBinary",
                set: "fmi3SetBinary",
                get_fn: |c, vr, n, v, nv| unsafe {
                    let mut sizes = vec![usize::MAX; nv.min(3)];
                    let status = fmi3GetBinary(c, vr, n, sizes.as_mut_ptr(), v as *mut fmi3Binary, nv);
                    assert!(sizes.iter().all(|&s| s == usize::MAX), "fmi3GetBinary wrote sizes {sizes:?}");
                    status
                },
                set_fn: |c, vr, n, v, nv| unsafe {
                    let sizes = vec![1usize; nv.min(3)];
                    fmi3SetBinary(c, vr, n, sizes.as_ptr(), v as *const fmi3Binary, nv)
                },
            }];
        };
    }

    absent! {
        "Float32": f32, fmi3GetFloat32, fmi3SetFloat32;
        "Int8": i8, fmi3GetInt8, fmi3SetInt8;
        "UInt8": u8, fmi3GetUInt8, fmi3SetUInt8;
        "Int16": i16, fmi3GetInt16, fmi3SetInt16;
        "UInt16": u16, fmi3GetUInt16, fmi3SetUInt16;
        "UInt32": u32, fmi3GetUInt32, fmi3SetUInt32;
        "Int64": i64, fmi3GetInt64, fmi3SetInt64;
        "UInt64": u64, fmi3GetUInt64, fmi3SetUInt64;
        "String": fmi3String, fmi3GetString, fmi3SetString;
    }

    /// A call taking value references on value buffers of its own.
    pub type Listing = fn(fmi3Instance, *const u32, usize) -> fmi3Status;

    /// The Clock functions, which have no value count: (name, call on value buffers of two).
    pub fn clocks() -> [(&'static str, Listing); 4] {
        [
            ("fmi3GetClock", |c, vr, n| unsafe { fmi3GetClock(c, vr, n, [false; 2].as_mut_ptr()) }),
            ("fmi3SetClock", |c, vr, n| unsafe { fmi3SetClock(c, vr, n, [false; 2].as_ptr()) }),
            ("fmi3GetIntervalDecimal", |c, vr, n| unsafe {
                fmi3GetIntervalDecimal(c, vr, n, [0.0; 2].as_mut_ptr(), [0; 2].as_mut_ptr())
            }),
            ("fmi3SetShiftFraction", |c, vr, n| unsafe {
                fmi3SetShiftFraction(c, vr, n, [0; 2].as_ptr(), [0; 2].as_ptr())
            }),
        ]
    }
}

#[test]
fn fmi3_clocks_take_one_value_per_reference_there_are_none_and_absurd_counts_are_refused_unread() {
    for pair in pairs().filter(|p| p.version.is_fmi3()) {
        let f = initializing(pair, "counts-clock");
        let Raw::Fmi3(c) = f.raw() else { unreachable!() };
        let status = |s| crate::host::fmi3::status(s);
        unsafe {
            assert_eq!(status(ftc_fmu::fmi3::fmi3GetClock(c, std::ptr::null(), 0, std::ptr::null_mut())), OK);
            assert_eq!(status(ftc_fmu::fmi3::fmi3SetClock(c, std::ptr::null(), 0, std::ptr::null())), OK);
        }
        let q = f.description().interface().filter(|v| v.kind == Kind::Float64).max_by_key(|v| v.size()).unwrap();
        let vr = q.value_reference;
        let mut out = [0xA5u8; 1];
        let what = format!("{pair}: fmi3GetClock of {}", q.name);
        let got = watched(&what, || unsafe { ftc_fmu::fmi3::fmi3GetClock(c, &vr, 1, out.as_mut_ptr() as *mut bool) });
        assert_eq!(status(got), ERROR);
        let expected =
            format!("value reference {vr} ({}) is of type Float64, and these models have no Clock variables", q.name);
        assert_logged(f.last_message(), "fmi3GetClock", &expected, &what);
        assert_eq!(out, [0xA5], "{what}: the get wrote its buffer");
        again(&*f);
        let set = watched(&what, || unsafe { ftc_fmu::fmi3::fmi3SetClock(c, &vr, 1, [true].as_ptr()) });
        assert_eq!(status(set), ERROR);
        assert_logged(f.last_message(), "fmi3SetClock", &expected, &what);
        again(&*f);
        let most = most_references(&*f);
        for (function, call) in absent::clocks() {
            for count in ABSURD.into_iter().chain([most + 1]) {
                let what = format!("{pair}: {function} with nValueReferences = {count}");
                let listed = if count == most + 1 { vec![vr; count] } else { vec![vr] };
                assert_eq!(status(watched(&what, || call(c, listed.as_ptr(), count))), ERROR, "{what}");
                assert_logged(f.last_message(), function, &too_many(function, "valueReferences[]", count, most), &what);
                again(&*f);
            }
        }
    }
}

/// FMI 2.0's strings: there are none, and absurd counts are refused unread.
#[test]
fn fmi2_strings_do_not_exist_and_absurd_counts_are_refused_unread() {
    use ftc_fmu::fmi2::{fmi2GetString, fmi2SetString};
    for pair in pairs().filter(|p| !p.version.is_fmi3()) {
        let f = initializing(pair, "counts-string");
        let Raw::Fmi2(c) = f.raw() else { unreachable!() };
        let status = crate::host::fmi2::status;
        let most = most_references(&*f);
        unsafe {
            assert_eq!(status(fmi2GetString(c, std::ptr::null(), 0, std::ptr::null_mut())), OK);
            assert_eq!(status(fmi2SetString(c, std::ptr::null(), 0, std::ptr::null())), OK);
        }
        let q = [f.description().interface().next().unwrap().value_reference];
        let sentinel = c"sentinel".as_ptr();
        for count in [1].into_iter().chain(ABSURD) {
            let what = format!("{pair}: fmi2GetString with n = {count}");
            let expected = if count == 1 {
                format!("unknown value reference {}", q[0])
            } else {
                too_many("fmi2GetString", "vr[]", count, most)
            };
            let mut out = [sentinel];
            assert_eq!(
                status(watched(&what, || unsafe { fmi2GetString(c, q.as_ptr(), count, out.as_mut_ptr()) })),
                ERROR
            );
            assert_logged(f.last_message(), "fmi2GetString", &expected, &what);
            assert_eq!(out, [sentinel], "{what}");
            again(&*f);
            assert_eq!(status(watched(&what, || unsafe { fmi2SetString(c, q.as_ptr(), count, out.as_ptr()) })), ERROR);
            assert_logged(f.last_message(), "fmi2SetString", &expected.replace("Get", "Set"), &what);
            again(&*f);
        }
    }
}

// Under valgrind ---------------------------------------------------------------------------------

/// Every case above, for valgrind to watch; ignored in ordinary runs (the tests above run them).
#[test]
#[ignore]
fn every_count_case() {
    value_counts_of_every_type_are_served_or_refused_unread();
    absurd_numbers_of_value_references_are_refused_unread();
    a_variable_may_be_listed_up_to_the_limit_and_not_once_more();
    absurd_numbers_of_log_categories_are_refused_unread();
    deserializing_with_a_wrong_size_is_refused_without_reading_past_the_bytes();
    serializing_writes_exactly_the_state_into_a_buffer_of_any_larger_size();
    fmi3_types_without_variables_are_refused_without_touching_the_buffers();
    fmi3_clocks_take_one_value_per_reference_there_are_none_and_absurd_counts_are_refused_unread();
    fmi2_strings_do_not_exist_and_absurd_counts_are_refused_unread();
    println!("every count case completed");
}

#[test]
#[cfg_attr(not(feature = "slow-tests"), ignore = "slow tier: cargo test --features slow-tests")]
fn every_count_case_under_valgrind_reads_and_writes_only_the_buffers() {
    let output = Command::new("valgrind")
        .args(["--tool=memcheck", "--error-exitcode=99"])
        .arg(std::env::current_exe().unwrap())
        .args(["--ignored", "--exact", "abi::hostile_counts::every_count_case", "--nocapture", "--test-threads=1"])
        .output()
        .expect("valgrind must be installed (scripts/setup.sh installs Debian's valgrind)");
    let report = String::from_utf8_lossy(&output.stderr);
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "valgrind found problems:\n{report}\n{stdout}");
    assert!(stdout.contains("every count case completed"), "{stdout}");
    assert!(report.contains("ERROR SUMMARY: 0 errors"), "{report}");
}
