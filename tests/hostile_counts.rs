//! Counts a host passes beside its arrays, checked before any memory is touched, for every getter
//! and setter of both FMI versions and every type: FMI 3.0's nValues against the variables'
//! sizes (an array counts all its elements), the number of value references (FMI 2.0's one count)
//! against what a list of the model's variables can need, the log categories, and the sizes of
//! serialized FMU states. Each count is tried at 0, n − 1, n + 1, 2^27, 2^40 and usize::MAX with
//! buffers of exactly the length the test can give (the honest one where the count is absurd), so
//! that valgrind, which the slow tier runs this binary under, sees any access past them. Every
//! refusal is an Error whose message names the function, the count and what was expected; the
//! buffers are untouched, nothing is stored, and no call allocates in proportion to a count.

mod common;
mod common3;

use common::{Fmu as Fmu2, Which as W2};
use common3::{Fmu as Fmu3, Which as W3};
use fmi_sys::fmi2::*;
use fmi_sys::fmi3::*;
use ftc_fmu::fmi2::*;
use ftc_fmu::fmi3::*;
use ftc_fmu::fmu::c_arrays::REPEATS;
use ftc_fmu::fmu::logger::CATEGORIES;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::fmt::Debug;
use std::process::Command;
use std::ptr;

const OK2: fmi2Status = common::OK;
const ERROR2: fmi2Status = common::ERROR;
const OK3: fmi3Status = common3::OK;
const ERROR3: fmi3Status = common3::ERROR;

// Allocations ------------------------------------------------------------------------------------

/// The system allocator, noting the largest single allocation of a watched call on its thread.
struct Watching;

thread_local! {
    static WATCHED: Cell<bool> = const { Cell::new(false) };
    static LARGEST: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Watching {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if WATCHED.try_with(Cell::get).unwrap_or(false) {
            let _ = LARGEST.try_with(|l| l.set(l.get().max(layout.size())));
        }
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
}

#[global_allocator]
static GLOBAL: Watching = Watching;

/// Far below what a call allocating in proportion to any absurd count here would ask for (2^27
/// bytes at least), far above a refusal's message and what the test host keeps of it.
const MOST_BYTES: usize = 1 << 20;

/// The status of `call`, which must not allocate in proportion to the counts it is given.
fn watched<S>(what: &str, call: impl FnOnce() -> S) -> S {
    LARGEST.with(|l| l.set(0));
    WATCHED.with(|w| w.set(true));
    let status = call();
    WATCHED.with(|w| w.set(false));
    let largest = LARGEST.with(Cell::get);
    assert!(largest < MOST_BYTES, "{what}: one allocation of {largest} bytes");
    status
}

// Counts -----------------------------------------------------------------------------------------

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

/// The most value references a call may list: each of the model's variables (and, in FMI 3.0,
/// the independent variable) up to `REPEATS` times.
fn most_references2(which: W2) -> usize {
    which.description().scalars.len() * REPEATS
}

fn most_references3(which: W3) -> usize {
    (which.layout().variables.len() + 1) * REPEATS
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

// FMI 3.0: the types that have variables ----------------------------------------------------------

/// An FMI 3.0 type's getter and setter on a buffer of the test's, and a value no get writes.
struct Typed3<T> {
    get: &'static str,
    set: &'static str,
    get_fn: fn(fmi3Instance, &[u32], usize, &mut [T], usize) -> fmi3Status,
    set_fn: fn(fmi3Instance, &[u32], usize, &[T], usize) -> fmi3Status,
    sentinel: T,
}

const FLOAT64: Typed3<f64> = Typed3 {
    get: "fmi3GetFloat64",
    set: "fmi3SetFloat64",
    get_fn: |c, vr, n, v, nv| unsafe { fmi3GetFloat64(c, vr.as_ptr(), n, v.as_mut_ptr(), nv) },
    set_fn: |c, vr, n, v, nv| unsafe { fmi3SetFloat64(c, vr.as_ptr(), n, v.as_ptr(), nv) },
    sentinel: -123456.25,
};

const INT32: Typed3<i32> = Typed3 {
    get: "fmi3GetInt32",
    set: "fmi3SetInt32",
    get_fn: |c, vr, n, v, nv| unsafe { fmi3GetInt32(c, vr.as_ptr(), n, v.as_mut_ptr(), nv) },
    set_fn: |c, vr, n, v, nv| unsafe { fmi3SetInt32(c, vr.as_ptr(), n, v.as_ptr(), nv) },
    sentinel: -123456,
};

/// Booleans as the bytes a C host holds: the sentinel is no bool, so any write shows.
const BOOLEAN: Typed3<u8> = Typed3 {
    get: "fmi3GetBoolean",
    set: "fmi3SetBoolean",
    get_fn: |c, vr, n, v, nv| unsafe { fmi3GetBoolean(c, vr.as_ptr(), n, v.as_mut_ptr() as *mut bool, nv) },
    set_fn: |c, vr, n, v, nv| unsafe { fmi3SetBoolean(c, vr.as_ptr(), n, v.as_ptr() as *const bool, nv) },
    sentinel: 0xA5,
};

/// An instance in Initialization Mode, where every variable can be read and set.
fn initializing3(which: W3, name: &str) -> Fmu3 {
    let f = Fmu3::new(which, name);
    assert_eq!(f.enter(0.0, None), OK3, "{}", common3::last_message(name));
    f
}

/// After a refusal (the instance is Terminated): back to Initialization Mode.
fn again3(f: &Fmu3) {
    assert_eq!(unsafe { fmi3Reset(f.c) }, OK3);
    assert_eq!(f.enter(0.0, None), OK3);
}

/// The variables `names` of one type hold n values (arrays all their elements): n is served,
/// every other nValues refused naming n, the buffer untouched and nothing stored.
fn fmi3_counts<T: Copy + PartialEq + Debug>(which: W3, names: &[&str], a: &Typed3<T>, changed: fn(T) -> T) {
    let name = format!("counts3-{}-{which:?}-{}", a.get, names.join(","));
    let f = initializing3(which, &name);
    let (vr, n) = f.vrs(names);
    let read = |f: &Fmu3| {
        let mut v = vec![a.sentinel; n];
        assert_eq!((a.get_fn)(f.c, &vr, vr.len(), &mut v, n), OK3, "{}", common3::last_message(&name));
        v
    };
    let honest = read(&f);
    let other: Vec<T> = honest.iter().map(|&x| changed(x)).collect();
    // The honest count is served, so that each refusal below is its count's.
    assert_eq!((a.set_fn)(f.c, &vr, vr.len(), &other, n), OK3, "{}", common3::last_message(&name));
    assert_eq!(read(&f), other);
    assert_eq!((a.set_fn)(f.c, &vr, vr.len(), &honest, n), OK3);
    for count in wrong_counts(n) {
        let what = format!("{name} with nValues = {count}");
        let expected = format!("expects {n} values for these value references, got {count}");
        let len = buffer_len(count, n);
        let mut out = vec![a.sentinel; len];
        assert_eq!(watched(&what, || (a.get_fn)(f.c, &vr, vr.len(), &mut out, count)), ERROR3, "{what}");
        assert_logged(common3::last_message(&name), a.get, &expected, &what);
        assert!(out.iter().all(|&x| x == a.sentinel), "{what}: the get wrote {out:?}");
        again3(&f);
        let values: Vec<T> = other.iter().cycle().take(len).copied().collect();
        assert_eq!(watched(&what, || (a.set_fn)(f.c, &vr, vr.len(), &values, count)), ERROR3, "{what}");
        assert_logged(common3::last_message(&name), a.set, &expected, &what);
        assert_eq!(read(&f), honest, "{what}: the refused set stored values");
        again3(&f);
    }
}

#[test]
fn fmi3_float64_counts_are_checked_against_the_array_sizes() {
    // q: an array of 2; then arrays and scalars (2 + 1 + 2); a robot's arrays of 3.
    fmi3_counts(W3::Controller, &["q"], &FLOAT64, |x| x + 0.5);
    fmi3_counts(W3::Controller, &["q", "kp", "tau_max"], &FLOAT64, |x| x + 0.5);
    fmi3_counts(W3::RobotPlant, &["payload.com", "gravity"], &FLOAT64, |x| x + 0.5);
}

#[test]
fn fmi3_int32_counts_are_checked_against_the_variables() {
    fmi3_counts(W3::Controller, &["law"], &INT32, |x| 1 + x % 2);
    fmi3_counts(W3::Controller, &["law", "observer_form", "gain_form"], &INT32, |x| 1 + x % 2);
}

#[test]
fn fmi3_boolean_counts_are_checked_against_the_variables() {
    fmi3_counts(W3::Controller, &["saturate"], &BOOLEAN, |b| b ^ 1);
    fmi3_counts(W3::ClosedLoop, &["plant.friction", "plant.disturbance", "plant.actuator.saturate"], &BOOLEAN, |b| {
        b ^ 1
    });
}

// FMI 3.0: the types these models have no variables of ------------------------------------------

macro_rules! absent3 {
    ($($name:ident: $t:ty = $sentinel:expr, $get:ident, $set:ident;)*) => {$(
        const $name: Typed3<$t> = Typed3 {
            get: stringify!($get),
            set: stringify!($set),
            get_fn: |c, vr, n, v, nv| unsafe { $get(c, vr.as_ptr(), n, v.as_mut_ptr(), nv) },
            set_fn: |c, vr, n, v, nv| unsafe { $set(c, vr.as_ptr(), n, v.as_ptr(), nv) },
            sentinel: $sentinel,
        };
    )*};
}

absent3! {
    FLOAT32: f32 = -1234.5, fmi3GetFloat32, fmi3SetFloat32;
    INT8: i8 = -77, fmi3GetInt8, fmi3SetInt8;
    UINT8: u8 = 0xA5, fmi3GetUInt8, fmi3SetUInt8;
    INT16: i16 = -7777, fmi3GetInt16, fmi3SetInt16;
    UINT16: u16 = 0xA5A5, fmi3GetUInt16, fmi3SetUInt16;
    UINT32: u32 = 0xA5A5_A5A5, fmi3GetUInt32, fmi3SetUInt32;
    INT64: i64 = -7_777_777_777, fmi3GetInt64, fmi3SetInt64;
    UINT64: u64 = 0xA5A5_A5A5_A5A5_A5A5, fmi3GetUInt64, fmi3SetUInt64;
    STRING: fmi3String = c"sentinel".as_ptr(), fmi3GetString, fmi3SetString;
}

/// Binary values with their sizes, both buffers as long as the values'.
const BINARY: Typed3<fmi3Binary> = Typed3 {
    get: "fmi3GetBinary",
    set: "fmi3SetBinary",
    get_fn: |c, vr, n, v, nv| {
        let mut sizes = vec![usize::MAX; v.len()];
        let status = unsafe { fmi3GetBinary(c, vr.as_ptr(), n, sizes.as_mut_ptr(), v.as_mut_ptr(), nv) };
        assert!(sizes.iter().all(|&s| s == usize::MAX), "fmi3GetBinary wrote sizes {sizes:?}");
        status
    },
    set_fn: |c, vr, n, v, nv| {
        let sizes = vec![1usize; v.len()];
        unsafe { fmi3SetBinary(c, vr.as_ptr(), n, sizes.as_ptr(), v.as_ptr(), nv) }
    },
    sentinel: c"sentinel".as_ptr() as fmi3Binary,
};

/// A type without variables: no references and no values is a no-op; values without references
/// are refused naming 0; a reference (here of a Float64 array) is refused naming it, whatever
/// nValues; the buffers are never touched.
fn fmi3_absent<T: Copy + PartialEq + Debug>(a: &Typed3<T>, type_name: &str) {
    let name = format!("counts3-{}", a.get);
    let f = initializing3(W3::Controller, &name);
    assert_eq!((a.get_fn)(f.c, &[], 0, &mut [], 0), OK3, "{}", common3::last_message(&name));
    assert_eq!((a.set_fn)(f.c, &[], 0, &[], 0), OK3, "{}", common3::last_message(&name));
    let q = W3::Controller.vr("q");
    let by_reference =
        format!("value reference {q} (q) is of type Float64, and these models have no {type_name} variables");
    for (vr, counts, expected) in [
        (vec![], wrong_counts(0), None),
        (vec![q], [0, 1, 2, 3].into_iter().chain(ABSURD).collect(), Some(&by_reference)),
    ] {
        for count in counts {
            let what = format!("{name} with {} references and nValues = {count}", vr.len());
            let expected =
                expected.cloned().unwrap_or(format!("expects 0 values for these value references, got {count}"));
            let mut out = vec![a.sentinel; buffer_len(count, 2)];
            assert_eq!(watched(&what, || (a.get_fn)(f.c, &vr, vr.len(), &mut out, count)), ERROR3, "{what}");
            assert_logged(common3::last_message(&name), a.get, &expected, &what);
            assert!(out.iter().all(|&x| x == a.sentinel), "{what}: the get wrote {out:?}");
            again3(&f);
            assert_eq!(watched(&what, || (a.set_fn)(f.c, &vr, vr.len(), &out, count)), ERROR3, "{what}");
            assert_logged(common3::last_message(&name), a.set, &expected, &what);
            again3(&f);
        }
    }
}

#[test]
fn fmi3_counts_of_types_without_variables_are_refused_without_touching_the_buffers() {
    fmi3_absent(&FLOAT32, "Float32");
    fmi3_absent(&INT8, "Int8");
    fmi3_absent(&UINT8, "UInt8");
    fmi3_absent(&INT16, "Int16");
    fmi3_absent(&UINT16, "UInt16");
    fmi3_absent(&UINT32, "UInt32");
    fmi3_absent(&INT64, "Int64");
    fmi3_absent(&UINT64, "UInt64");
    fmi3_absent(&STRING, "String");
    fmi3_absent(&BINARY, "Binary");
}

#[test]
fn fmi3_clocks_take_one_value_per_reference_and_there_are_none() {
    let name = "counts3-clock";
    let f = initializing3(W3::Controller, name);
    assert_eq!(unsafe { fmi3GetClock(f.c, ptr::null(), 0, ptr::null_mut()) }, OK3);
    assert_eq!(unsafe { fmi3SetClock(f.c, ptr::null(), 0, ptr::null()) }, OK3);
    let q = W3::Controller.vr("q");
    let mut out = vec![0xA5u8; 1];
    let what = "fmi3GetClock of q";
    assert_eq!(watched(what, || unsafe { fmi3GetClock(f.c, &q, 1, out.as_mut_ptr() as *mut bool) }), ERROR3);
    let expected = format!("value reference {q} (q) is of type Float64, and these models have no Clock variables");
    assert_logged(common3::last_message(name), "fmi3GetClock", &expected, what);
    assert_eq!(out, [0xA5], "{what}: the get wrote its buffer");
    again3(&f);
    assert_eq!(watched(what, || unsafe { fmi3SetClock(f.c, &q, 1, [true].as_ptr()) }), ERROR3);
    assert_logged(common3::last_message(name), "fmi3SetClock", &expected, what);
}

// FMI 3.0: absurd numbers of value references ----------------------------------------------------

/// A call taking value references on value buffers of its own: the host's array of references
/// and the number it announces.
type Call<'a> = Box<dyn Fn(fmi3Instance, &[u32], usize) -> fmi3Status + 'a>;

/// The Clock functions, which have no value count of their own, on value buffers of two.
fn clock_functions() -> [(&'static str, Call<'static>); 4] {
    [
        ("fmi3GetClock", Box::new(|c, vr, n| unsafe { fmi3GetClock(c, vr.as_ptr(), n, [false; 2].as_mut_ptr()) })),
        ("fmi3SetClock", Box::new(|c, vr, n| unsafe { fmi3SetClock(c, vr.as_ptr(), n, [false; 2].as_ptr()) })),
        (
            "fmi3GetIntervalDecimal",
            Box::new(|c, vr, n| unsafe {
                fmi3GetIntervalDecimal(c, vr.as_ptr(), n, [0.0; 2].as_mut_ptr(), [0; 2].as_mut_ptr())
            }),
        ),
        (
            "fmi3SetShiftFraction",
            Box::new(|c, vr, n| unsafe { fmi3SetShiftFraction(c, vr.as_ptr(), n, [0; 2].as_ptr(), [0; 2].as_ptr()) }),
        ),
    ]
}

/// A typed getter and setter on value buffers of two, nValues = 2.
fn typed<T: Copy>(a: &Typed3<T>) -> [(&'static str, Call<'_>); 2] {
    [
        (a.get, Box::new(|c, vr, n| (a.get_fn)(c, vr, n, &mut [a.sentinel; 2], 2))),
        (a.set, Box::new(|c, vr, n| (a.set_fn)(c, vr, n, &[a.sentinel; 2], 2))),
    ]
}

/// More value references than any list of the model's variables needs are refused before the
/// first is read: the host's array holds one (q), whatever it announces.
fn fmi3_absurd_references(function: &str, call: &Call) {
    let which = W3::Controller;
    let most = most_references3(which);
    let q = [which.vr("q")];
    let name = format!("counts3-references-{function}");
    let f = initializing3(which, &name);
    for count in ABSURD.into_iter().chain([most + 1]) {
        let what = format!("{function} with nValueReferences = {count}");
        let listed = if count == most + 1 { vec![q[0]; count] } else { q.to_vec() };
        assert_eq!(watched(&what, || call(f.c, &listed, count)), ERROR3, "{what}");
        assert_logged(
            common3::last_message(&name),
            function,
            &too_many(function, "valueReferences[]", count, most),
            &what,
        );
        again3(&f);
    }
}

#[test]
fn fmi3_absurd_numbers_of_value_references_are_refused_unread() {
    let calls = clock_functions()
        .into_iter()
        .chain(typed(&FLOAT64))
        .chain(typed(&INT32))
        .chain(typed(&BOOLEAN))
        .chain(typed(&FLOAT32))
        .chain(typed(&INT8))
        .chain(typed(&UINT8))
        .chain(typed(&INT16))
        .chain(typed(&UINT16))
        .chain(typed(&UINT32))
        .chain(typed(&INT64))
        .chain(typed(&UINT64))
        .chain(typed(&STRING))
        .chain(typed(&BINARY));
    for (function, call) in calls {
        fmi3_absurd_references(function, &call);
    }
}

#[test]
fn fmi3_a_variable_may_be_listed_up_to_the_limit() {
    let which = W3::Controller;
    let name = "counts3-repeats";
    let f = initializing3(which, name);
    let most = most_references3(which);
    let vr = vec![which.vr("q"); most];
    let mut out = vec![f64::NAN; 2 * most];
    assert_eq!(unsafe { fmi3GetFloat64(f.c, vr.as_ptr(), most, out.as_mut_ptr(), 2 * most) }, OK3);
    assert_eq!(out[2 * most - 2..], f.get_f64(&["q"]));
    assert_eq!(unsafe { fmi3SetFloat64(f.c, vr.as_ptr(), most, out.as_ptr(), 2 * most) }, OK3);
}

// FMI 2.0 ----------------------------------------------------------------------------------------

/// An FMI 2.0 type's getter and setter on the test's buffers (n references and n values), and a
/// value no get writes.
struct Typed2<T> {
    get: &'static str,
    set: &'static str,
    get_fn: fn(fmi2Component, &[u32], usize, &mut [T]) -> fmi2Status,
    set_fn: fn(fmi2Component, &[u32], usize, &[T]) -> fmi2Status,
    sentinel: T,
}

const REAL: Typed2<f64> = Typed2 {
    get: "fmi2GetReal",
    set: "fmi2SetReal",
    get_fn: |c, vr, n, v| unsafe { fmi2GetReal(c, vr.as_ptr(), n, v.as_mut_ptr()) },
    set_fn: |c, vr, n, v| unsafe { fmi2SetReal(c, vr.as_ptr(), n, v.as_ptr()) },
    sentinel: -123456.25,
};

const INTEGER: Typed2<i32> = Typed2 {
    get: "fmi2GetInteger",
    set: "fmi2SetInteger",
    get_fn: |c, vr, n, v| unsafe { fmi2GetInteger(c, vr.as_ptr(), n, v.as_mut_ptr()) },
    set_fn: |c, vr, n, v| unsafe { fmi2SetInteger(c, vr.as_ptr(), n, v.as_ptr()) },
    sentinel: -123456,
};

const BOOLEAN2: Typed2<fmi2Boolean> = Typed2 {
    get: "fmi2GetBoolean",
    set: "fmi2SetBoolean",
    get_fn: |c, vr, n, v| unsafe { fmi2GetBoolean(c, vr.as_ptr(), n, v.as_mut_ptr()) },
    set_fn: |c, vr, n, v| unsafe { fmi2SetBoolean(c, vr.as_ptr(), n, v.as_ptr()) },
    sentinel: -77,
};

const STRING2: Typed2<fmi2String> = Typed2 {
    get: "fmi2GetString",
    set: "fmi2SetString",
    get_fn: |c, vr, n, v| unsafe { fmi2GetString(c, vr.as_ptr(), n, v.as_mut_ptr()) },
    set_fn: |c, vr, n, v| unsafe { fmi2SetString(c, vr.as_ptr(), n, v.as_ptr()) },
    sentinel: c"sentinel".as_ptr(),
};

/// An instance in Initialization Mode, where every variable can be read and set.
fn initializing2(which: W2, name: &str) -> Fmu2 {
    let f = Fmu2::new(which, name);
    assert_eq!(f.setup(0.0, None), OK2);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK2, "{}", common::last_message(name));
    f
}

/// After a refusal (the instance is in Error): back to Initialization Mode.
fn again2(f: &Fmu2) {
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK2);
    assert_eq!(f.setup(0.0, None), OK2);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK2);
}

/// A reference no model has.
const UNKNOWN: u32 = 999_999;

/// FMI 2.0 has one count for both arrays, so a count cannot disagree with the variables' sizes;
/// what it can be is short (n − 1: just those served), one over what the host lists (here an
/// unknown reference, refused naming it) or absurd (refused unread, naming the limit). The
/// buffers are exactly as long as each count says, the honest n where it is absurd.
fn fmi2_counts<T: Copy + PartialEq + Debug>(which: W2, names: &[&str], a: &Typed2<T>, changed: fn(T) -> T) {
    let name = format!("counts2-{}-{which:?}-{}", a.get, names.join(","));
    let f = initializing2(which, &name);
    let vr: Vec<u32> = names.iter().map(|v| which.vr(v)).collect();
    let n = vr.len();
    let read = |f: &Fmu2| {
        let mut v = vec![a.sentinel; n];
        assert_eq!((a.get_fn)(f.c, &vr, n, &mut v), OK2, "{}", common::last_message(&name));
        v
    };
    let honest = read(&f);
    let other: Vec<T> = honest.iter().map(|&x| changed(x)).collect();
    assert_eq!((a.set_fn)(f.c, &vr, n, &other), OK2, "{}", common::last_message(&name));
    assert_eq!(read(&f), other);
    assert_eq!((a.set_fn)(f.c, &vr, n, &honest), OK2);
    let most = most_references2(which);
    for count in wrong_counts(n) {
        let what = format!("{name} with n = {count}");
        let len = buffer_len(count, n);
        let listed: Vec<u32> =
            if count == n + 1 { vr.iter().copied().chain([UNKNOWN]).collect() } else { vr[..len].to_vec() };
        let expected = if count == n + 1 {
            format!("unknown value reference {UNKNOWN}")
        } else {
            too_many(a.get, "vr[]", count, most)
        };
        let mut out = vec![a.sentinel; len];
        let status = watched(&what, || (a.get_fn)(f.c, &listed, count, &mut out));
        if count < n {
            assert_eq!(status, OK2, "{what}: {}", common::last_message(&name));
            assert_eq!(out, honest[..count], "{what}");
        } else {
            assert_eq!(status, ERROR2, "{what}");
            assert_logged(common::last_message(&name), a.get, &expected, &what);
            if count > n + 1 {
                assert!(out.iter().all(|&x| x == a.sentinel), "{what}: the get wrote {out:?}");
            }
            again2(&f);
        }
        let values: Vec<T> = other.iter().cycle().take(len).copied().collect();
        let status = watched(&what, || (a.set_fn)(f.c, &listed, count, &values));
        if count < n {
            assert_eq!(status, OK2, "{what}: {}", common::last_message(&name));
            assert_eq!(read(&f)[..count], other[..count], "{what}");
            assert_eq!((a.set_fn)(f.c, &vr, n, &honest), OK2);
        } else {
            assert_eq!(status, ERROR2, "{what}");
            assert_logged(common::last_message(&name), a.set, &expected.replace(a.get, a.set), &what);
            // In Error the values can still be read: nothing was stored.
            assert_eq!(read(&f), honest, "{what}: the refused set stored values");
            again2(&f);
        }
    }
}

#[test]
fn fmi2_real_counts_are_served_or_refused_unread() {
    fmi2_counts(W2::Controller, &["q[1]"], &REAL, |x| x + 0.5);
    fmi2_counts(W2::Controller, &["q[1]", "q[2]", "kp", "tau_max[1]"], &REAL, |x| x + 0.5);
    fmi2_counts(W2::RobotPlant, &["tau[1]", "tau[2]", "tau[3]"], &REAL, |x| x + 0.5);
}

#[test]
fn fmi2_integer_counts_are_served_or_refused_unread() {
    fmi2_counts(W2::Controller, &["law"], &INTEGER, |x| 1 + x % 2);
    fmi2_counts(W2::Controller, &["law", "observer_form", "gain_form"], &INTEGER, |x| 1 + x % 2);
}

#[test]
fn fmi2_boolean_counts_are_served_or_refused_unread() {
    fmi2_counts(W2::Controller, &["saturate"], &BOOLEAN2, |b| 1 - b);
    fmi2_counts(W2::ClosedLoop, &["plant.friction", "plant.disturbance", "plant.actuator.saturate"], &BOOLEAN2, |b| {
        1 - b
    });
}

#[test]
fn fmi2_strings_do_not_exist_and_absurd_counts_are_refused_unread() {
    let which = W2::Controller;
    let name = "counts2-string";
    let f = initializing2(which, name);
    let most = most_references2(which);
    assert_eq!((STRING2.get_fn)(f.c, &[], 0, &mut []), OK2);
    assert_eq!((STRING2.set_fn)(f.c, &[], 0, &[]), OK2);
    let q = [which.vr("q[1]")];
    for count in [1].into_iter().chain(ABSURD) {
        let what = format!("{name} with n = {count}");
        let expected = if count == 1 {
            format!("unknown value reference {}", q[0])
        } else {
            too_many("fmi2GetString", "vr[]", count, most)
        };
        let mut out = vec![STRING2.sentinel; 1];
        assert_eq!(watched(&what, || (STRING2.get_fn)(f.c, &q, count, &mut out)), ERROR2, "{what}");
        assert_logged(common::last_message(name), STRING2.get, &expected, &what);
        assert_eq!(out, [STRING2.sentinel], "{what}");
        again2(&f);
        assert_eq!(watched(&what, || (STRING2.set_fn)(f.c, &q, count, &out)), ERROR2, "{what}");
        assert_logged(common::last_message(name), STRING2.set, &expected.replace("Get", "Set"), &what);
        again2(&f);
    }
}

#[test]
fn fmi2_a_variable_may_be_listed_up_to_the_limit() {
    let which = W2::Controller;
    let name = "counts2-repeats";
    let f = initializing2(which, name);
    let most = most_references2(which);
    let mut vr = vec![which.vr("q[1]"); most + 1];
    let mut out = vec![f64::NAN; most + 1];
    assert_eq!(unsafe { fmi2GetReal(f.c, vr.as_ptr(), most, out.as_mut_ptr()) }, OK2);
    assert_eq!(unsafe { fmi2SetReal(f.c, vr.as_ptr(), most, out.as_ptr()) }, OK2);
    // One more is refused, even where every element is readable.
    vr.push(vr[0]);
    out.push(0.0);
    assert_eq!(unsafe { fmi2GetReal(f.c, vr.as_ptr(), most + 1, out.as_mut_ptr()) }, ERROR2);
    assert_logged(
        common::last_message(name),
        "fmi2GetReal",
        &too_many("fmi2GetReal", "vr[]", most + 1, most),
        "most + 1",
    );
}

// Log categories ---------------------------------------------------------------------------------

#[test]
fn absurd_numbers_of_log_categories_are_refused_unread() {
    let most = CATEGORIES.len() * REPEATS;
    let all = vec![c"logAll".as_ptr(); most];
    let f2 = Fmu2::ready(W2::Controller, "counts2-categories");
    let f3 = Fmu3::ready(W3::Controller, "counts3-categories");
    assert_eq!(unsafe { fmi2SetDebugLogging(f2.c, 1, most, all.as_ptr()) }, OK2);
    assert_eq!(unsafe { fmi3SetDebugLogging(f3.c, true, most, all.as_ptr()) }, OK3);
    let one = vec![c"logAll".as_ptr()];
    for count in [most + 1].into_iter().chain(ABSURD) {
        let expected = format!(
            "categories[]: {count} elements announced, but no list of the log categories needs more than {most}"
        );
        let what = format!("SetDebugLogging with nCategories = {count}");
        // The buffer holds one category: the count is refused before the second is read.
        let buffer = if count == most + 1 { &all } else { &one };
        assert_eq!(watched(&what, || unsafe { fmi2SetDebugLogging(f2.c, 1, count, buffer.as_ptr()) }), ERROR2);
        assert_logged(common::last_message("counts2-categories"), "fmi2SetDebugLogging", &expected, &what);
        assert_eq!(watched(&what, || unsafe { fmi3SetDebugLogging(f3.c, true, count, buffer.as_ptr()) }), ERROR3);
        assert_logged(common3::last_message("counts3-categories"), "fmi3SetDebugLogging", &expected, &what);
        assert_eq!(unsafe { fmi2Reset(f2.c) }, OK2);
        assert_eq!(unsafe { fmi3Reset(f3.c) }, OK3);
    }
}

// Serialized FMU states --------------------------------------------------------------------------

/// A serialized state's size: any other is refused, read no further than the header, which
/// says how long the state is; the bytes are the state's own, exactly as many as the test has.
#[test]
fn deserializing_with_a_wrong_size_is_refused_without_reading_past_the_bytes() {
    let f2 = Fmu2::ready(W2::Controller, "counts2-state");
    let f3 = Fmu3::ready(W3::Controller, "counts3-state");
    let (s2, s3) = (common::get_state(&f2), common3::get_state(&f3));
    let (bytes2, bytes3) = (common::serialize(&f2, s2), common3::serialize(&f3, s3));
    common::free_state(&f2, s2);
    common3::free_state(&f3, s3);
    for (version, bytes) in [(2, &bytes2), (3, &bytes3)] {
        let len = bytes.len();
        for size in wrong_counts(len) {
            let what = format!("FMI {version}.0 deserialize of {len} bytes with size = {size}");
            let mut given = bytes.clone();
            given.resize(buffer_len(size, len), 0);
            let expected = match size {
                0 => "bad magic".to_string(),
                s if s == usize::MAX => format!("serializedState[]: {size} elements cannot be an array in memory"),
                s => format!("the serialized FMU state is truncated or padded: {s} bytes, its header says {len}"),
            };
            let status = if version == 2 {
                let mut state: fmi2FMUstate = ptr::null_mut();
                let status = watched(&what, || unsafe {
                    fmi2DeSerializeFMUstate(f2.c, given.as_ptr() as *const fmi2Byte, size, &mut state)
                });
                assert!(state.is_null(), "{what}");
                assert_logged(common::last_message("counts2-state"), "fmi2DeSerializeFMUstate", &expected, &what);
                status
            } else {
                let mut state: fmi3FMUState = ptr::null_mut();
                let status =
                    watched(&what, || unsafe { fmi3DeserializeFMUState(f3.c, given.as_ptr(), size, &mut state) });
                assert!(state.is_null(), "{what}");
                assert_logged(common3::last_message("counts3-state"), "fmi3DeserializeFMUState", &expected, &what);
                status
            };
            assert_eq!(status, if version == 2 { ERROR2 } else { ERROR3 }, "{what}");
            assert_eq!(unsafe { fmi2Reset(f2.c) }, OK2);
            assert_eq!(unsafe { fmi3Reset(f3.c) }, OK3);
        }
    }
}

/// The size a host gives its buffer is an upper bound: a shorter one is refused naming the size
/// needed, a longer one (even an absurd one) gets exactly the state's bytes.
#[test]
fn serializing_writes_exactly_the_state_into_a_buffer_of_any_larger_size() {
    let f3 = Fmu3::ready(W3::Plant, "counts3-serialize");
    let s3 = common3::get_state(&f3);
    let len = common3::serialize(&f3, s3).len();
    for size in wrong_counts(len) {
        let what = format!("fmi3SerializeFMUState into {} bytes with size = {size}", buffer_len(size, len));
        let mut buffer = vec![0u8; buffer_len(size, len)];
        let status = watched(&what, || unsafe { fmi3SerializeFMUState(f3.c, s3, buffer.as_mut_ptr(), size) });
        if size < len {
            assert_eq!(status, ERROR3, "{what}");
            let expected = format!("the buffer holds {size} bytes, the state needs {len}");
            assert_logged(common3::last_message("counts3-serialize"), "fmi3SerializeFMUState", &expected, &what);
            assert_eq!(unsafe { fmi3Reset(f3.c) }, OK3);
        } else {
            assert_eq!(status, OK3, "{what}");
            assert_eq!(buffer[..len], common3::serialize(&f3, s3), "{what}");
        }
    }
    common3::free_state(&f3, s3);
    let f2 = Fmu2::ready(W2::Plant, "counts2-serialize");
    let s2 = common::get_state(&f2);
    let len = common::serialize(&f2, s2).len();
    let mut buffer = vec![0 as fmi2Byte; len];
    assert_eq!(unsafe { fmi2SerializeFMUstate(f2.c, s2, buffer.as_mut_ptr(), usize::MAX) }, OK2);
    assert_eq!(buffer.iter().map(|&b| b as u8).collect::<Vec<u8>>(), common::serialize(&f2, s2));
    assert_eq!(unsafe { fmi2SerializeFMUstate(f2.c, s2, buffer.as_mut_ptr(), len - 1) }, ERROR2);
    let expected = format!("the buffer holds {} bytes, the state needs {len}", len - 1);
    assert_logged(common::last_message("counts2-serialize"), "fmi2SerializeFMUstate", &expected, "len - 1");
    common::free_state(&f2, s2);
}

// Under valgrind ---------------------------------------------------------------------------------

/// Every case above, for valgrind to watch; ignored in ordinary runs (the tests above run them).
#[test]
#[ignore]
fn every_count_case() {
    fmi3_float64_counts_are_checked_against_the_array_sizes();
    fmi3_int32_counts_are_checked_against_the_variables();
    fmi3_boolean_counts_are_checked_against_the_variables();
    fmi3_counts_of_types_without_variables_are_refused_without_touching_the_buffers();
    fmi3_clocks_take_one_value_per_reference_and_there_are_none();
    fmi3_absurd_numbers_of_value_references_are_refused_unread();
    fmi3_a_variable_may_be_listed_up_to_the_limit();
    fmi2_real_counts_are_served_or_refused_unread();
    fmi2_integer_counts_are_served_or_refused_unread();
    fmi2_boolean_counts_are_served_or_refused_unread();
    fmi2_strings_do_not_exist_and_absurd_counts_are_refused_unread();
    fmi2_a_variable_may_be_listed_up_to_the_limit();
    absurd_numbers_of_log_categories_are_refused_unread();
    deserializing_with_a_wrong_size_is_refused_without_reading_past_the_bytes();
    serializing_writes_exactly_the_state_into_a_buffer_of_any_larger_size();
    println!("every count case completed");
}

#[test]
#[cfg_attr(not(feature = "slow-tests"), ignore = "slow tier: cargo test --features slow-tests")]
fn every_count_case_under_valgrind_reads_and_writes_only_the_buffers() {
    let output = Command::new("valgrind")
        .args(["--tool=memcheck", "--error-exitcode=99"])
        .arg(std::env::current_exe().unwrap())
        .args(["--ignored", "--exact", "every_count_case", "--nocapture", "--test-threads=1"])
        .output()
        .expect("valgrind must be installed (scripts/setup.sh installs Debian's valgrind)");
    let report = String::from_utf8_lossy(&output.stderr);
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "valgrind found problems:\n{report}\n{stdout}");
    assert!(stdout.contains("every count case completed"), "{stdout}");
    assert!(report.contains("ERROR SUMMARY: 0 errors"), "{report}");
}
