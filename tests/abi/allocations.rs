//! No heap allocation inside a step, a get or a set of every (version, model) pair, counted by
//! the binary's global allocator over thousands of cycles; and no memory growth over many more
//! (a million in the full tier). The allocator also watches calls for the hostile counts
//! (tests/abi/hostile_counts.rs): none may allocate in proportion to a count it is given.
//! Everything is counted per thread, so that tests running beside each other do not mix.

use crate::host::models::loops;
use crate::host::{pairs, Causality, Host, Kind, Pair, Version, OK};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// The system allocator, counting what each thread allocates while it counts or watches.
pub struct Counting;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
    static LIVE_BYTES: Cell<isize> = const { Cell::new(0) };
    static WATCHED: Cell<bool> = const { Cell::new(false) };
    static LARGEST: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // try_with: a thread's locals may be gone while it ends.
        if COUNTING.try_with(Cell::get).unwrap_or(false) {
            let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
        }
        if WATCHED.try_with(Cell::get).unwrap_or(false) {
            let _ = LARGEST.try_with(|l| l.set(l.get().max(layout.size())));
        }
        let _ = LIVE_BYTES.try_with(|l| l.set(l.get() + layout.size() as isize));
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        let _ = LIVE_BYTES.try_with(|l| l.set(l.get() - layout.size() as isize));
        System.dealloc(ptr, layout)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made by this thread while running `f`.
pub fn allocations_in(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.with(Cell::get);
    COUNTING.with(|c| c.set(true));
    f();
    COUNTING.with(|c| c.set(false));
    ALLOCATIONS.with(Cell::get) - before
}

/// The bytes this thread holds on the heap (allocated and not freed).
pub fn live_bytes() -> isize {
    LIVE_BYTES.with(Cell::get)
}

/// Far below what a call allocating in proportion to any absurd count would ask for (2^27 bytes
/// at least), far above a refusal's message and what the test host keeps of it.
pub const MOST_BYTES: usize = 1 << 20;

/// The status of `call`, which must not allocate in proportion to the counts it is given.
pub fn watched<S>(what: &str, call: impl FnOnce() -> S) -> S {
    LARGEST.with(|l| l.set(0));
    WATCHED.with(|w| w.set(true));
    let status = call();
    WATCHED.with(|w| w.set(false));
    let largest = LARGEST.with(Cell::get);
    assert!(largest < MOST_BYTES, "{what}: one allocation of {largest} bytes");
    status
}

/// The value references of the Real variables of this causality (whole) and their values' count.
fn reals(f: &dyn Host, causality: Causality) -> (Vec<u32>, usize) {
    let vars: Vec<_> =
        f.description().interface().filter(|v| v.causality == causality && v.kind == Kind::Float64).collect();
    (vars.iter().map(|v| v.value_reference).collect(), vars.iter().map(|v| v.size()).sum())
}

/// A master's cycles on one FMU through the raw C calls (no helper that could allocate): read
/// every output, hand over every input, step; 1 ms and 50 ms steps in turn.
struct Cycles<'a> {
    f: &'a dyn Host,
    outputs: Vec<u32>,
    inputs: Vec<u32>,
    out: Vec<f64>,
    x: Vec<f64>,
    t: f64,
}

impl Cycles<'_> {
    fn new(f: &dyn Host) -> Cycles<'_> {
        let (outputs, n_out) = reals(f, Causality::Output);
        let (inputs, n_in) = reals(f, Causality::Input);
        Cycles { f, outputs, inputs, out: vec![0.0; n_out], x: vec![0.01; n_in], t: 0.0 }
    }
    fn run(&mut self, count: usize) {
        let f = self.f;
        for k in 0..count {
            let h = if k % 2 == 0 { 1e-3 } else { 5e-2 };
            assert_eq!(
                f.get_f64_ptr(self.outputs.as_ptr(), self.outputs.len(), self.out.as_mut_ptr(), self.out.len()),
                OK
            );
            self.x[0] = 0.01 * (k % 3) as f64;
            assert_eq!(f.set_f64_ptr(self.inputs.as_ptr(), self.inputs.len(), self.x.as_ptr(), self.x.len()), OK);
            assert_eq!(f.step(self.t, h), OK, "{}: {}", f.pair(), f.last_message());
            self.t += h;
        }
    }
}

#[test]
fn every_fmu_steps_reads_and_takes_inputs_without_allocating_and_its_memory_does_not_grow() {
    // The full tier runs five times the cycles.
    let (cycles, more) = if cfg!(feature = "slow-tests") { (2_000, 2_000) } else { (400, 400) };
    for pair in pairs() {
        let f = pair.ready("alloc");
        let mut run = Cycles::new(&*f);
        // First the advice an exchange may earn once per instance (a controller's: its input set
        // after its output was read), whose message is made on the heap.
        run.run(4);
        let n = allocations_in(|| run.run(cycles));
        assert_eq!(n, 0, "{pair}: {n} heap allocations in {cycles} get/set/step cycles");
        let live = live_bytes();
        run.run(more);
        assert_eq!(live_bytes(), live, "{pair}: the heap grew");
    }
}

/// One cycle of a controller and its plant through the raw C calls, on the arrays (or the
/// scalars) q and tau.
unsafe fn cycle(
    controller: &dyn Host,
    plant: &dyn Host,
    v: &[(Vec<u32>, usize); 4],
    q: &mut [f64],
    tau: &mut [f64],
    t: f64,
) {
    let n = q.len();
    assert_eq!(plant.get_f64_ptr(v[0].0.as_ptr(), v[0].0.len(), q.as_mut_ptr(), n), OK);
    assert_eq!(controller.set_f64_ptr(v[1].0.as_ptr(), v[1].0.len(), q.as_ptr(), n), OK);
    assert_eq!(controller.get_f64_ptr(v[2].0.as_ptr(), v[2].0.len(), tau.as_mut_ptr(), n), OK);
    assert_eq!(plant.set_f64_ptr(v[3].0.as_ptr(), v[3].0.len(), tau.as_ptr(), n), OK);
    assert_eq!(controller.step(t, 1e-3), OK, "{}", controller.last_message());
    assert_eq!(plant.step(t, 1e-3), OK, "{}", plant.last_message());
}

#[test]
fn a_controller_and_its_plant_in_a_loop_allocate_nothing_and_their_memory_does_not_grow() {
    for (controller_model, plant_model) in loops() {
        for version in Version::ALL.into_iter().filter(|v| controller_model.versions.contains(v)) {
            let (cp, pp) = (Pair { version, model: controller_model }, Pair { version, model: plant_model });
            let live_before = live_bytes();
            let controller = cp.ready("alloc-controller");
            let plant = pp.ready("alloc-plant");
            // bench/report.py reads the first of these lines (the paper's pair, FMI 2.0).
            println!(
                "heap per instance pair ({} + {}, {version}, incl. the test host's): {} bytes",
                cp.model.identifier,
                pp.model.identifier,
                live_bytes() - live_before
            );
            let v = [
                plant.references(&["q"]),
                controller.references(&["q"]),
                controller.references(&["tau"]),
                plant.references(&["tau"]),
            ];
            let n = v[0].1;
            let (mut q, mut tau) = (vec![0.0; n], vec![0.0; n]);
            let mut t = 0.0;
            let count = allocations_in(|| {
                for _ in 0..10_000 {
                    unsafe { cycle(&*controller, &*plant, &v, &mut q, &mut tau, t) };
                    t += 1e-3;
                }
            });
            assert_eq!(count, 0, "{cp} and {pp}: {count} heap allocations in 10 000 cycles of get/set/step");
            // A million steps of the paper's pair (in the full tier; 200 000 of a robot's) leave
            // the heap exactly as it was.
            let live = live_bytes();
            let full = if controller_model.role().is_none() { 1_000_000 - 10_000 } else { 200_000 };
            let steps = if cfg!(feature = "slow-tests") { full } else { 20_000 };
            for _ in 0..steps {
                unsafe { cycle(&*controller, &*plant, &v, &mut q, &mut tau, t) };
                t += 1e-3;
            }
            assert_eq!(live_bytes(), live, "{cp} and {pp}: the heap grew over {steps} steps");
        }
    }
}
