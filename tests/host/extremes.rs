//! What the extreme-value tests use: the liveness check and the extreme floats.

use proptest::prelude::*;
use std::sync::mpsc;
use std::time::Duration;

/// Runs `body` on its own thread and fails if it has not returned after `limit`: a liveness
/// check (a hang never returns), far above what any case takes.
pub fn returns_within(limit: Duration, body: impl FnOnce() + Send + 'static) {
    let (done, finished) = mpsc::channel();
    let worker = std::thread::spawn(move || {
        body();
        let _ = done.send(());
    });
    match finished.recv_timeout(limit) {
        Ok(()) => worker.join().expect("the case panicked"),
        Err(mpsc::RecvTimeoutError::Disconnected) => std::panic::resume_unwind(worker.join().unwrap_err()),
        Err(mpsc::RecvTimeoutError::Timeout) => {
            // The hung thread cannot be stopped, and would keep the test binary alive: end it.
            eprintln!("a case did not return within {limit:?}: a hang");
            std::process::exit(1);
        }
    }
}

/// Far above what any case takes.
pub const LIVENESS: Duration = Duration::from_secs(20);

/// Floats at the edges of double precision and of the declared range [min, max].
pub fn extreme(min: f64, max: f64) -> impl Strategy<Value = f64> {
    let inside = |x: f64| x.clamp(min, max);
    prop_oneof![
        Just(0.0),
        Just(-0.0),
        Just(5e-324),
        Just(-5e-324),
        Just(1e-320),
        Just(1e-300),
        Just(1e-103),
        Just(1e-10),
        Just(1e10),
        Just(1e103),
        Just(1e200),
        Just(1e303),
        Just(1e305),
        Just(1e308),
        Just(-1e308),
        Just(f64::MAX),
        Just(f64::MIN),
        Just(inside(f64::MIN_POSITIVE)),
        Just(if min.is_finite() { min } else { -1e300 }),
        Just(if max.is_finite() { max } else { 1e300 }),
        Just(if min.is_finite() { min.next_up() } else { -1e300 }),
        Just(if max.is_finite() { max.next_down() } else { 1e300 }),
        -10.0..10.0f64,
    ]
}
