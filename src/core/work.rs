//! The work of a plant step, counted in evaluations of the arm's dynamics: M(q), C(q, q̇) q̇ + G(q)
//! and what each integrator does with them (RK4's stage, the exponential step's stage with its
//! Cholesky factor, its damping modes and stick-slip solve at a stretch's start). They dominate
//! the cost of every substep, so their count is what a step's cost estimate is made of, and a
//! step that runs out of the evaluations it was given stops there: a budget that holds whatever
//! the input, where the caps on changes of mode alone would allow a substep hundreds of times
//! its estimate.

use super::arm_state::PlantError;
use std::cell::Cell;

thread_local! {
    /// Evaluations charged on this thread, by every meter: what tests and benches hold a call's
    /// work against its bound with.
    static CHARGED: Cell<u64> = const { Cell::new(0) };
}

/// The evaluations every `Work` on this thread has been charged so far.
pub fn evaluations_on_this_thread() -> u64 {
    CHARGED.with(Cell::get)
}

/// A budget of evaluations for one call, what has been spent of it, and how far it has got.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Work {
    limit: u64,
    spent: u64,
    /// The time the step started at, and the last substep boundary it has reached.
    start: f64,
    reached: f64,
    /// The last boundary reached with at most half the limit spent: a step to there, taken
    /// again, costs about what it cost, with the other half to spare.
    fits: f64,
}

impl Work {
    /// At most `limit` evaluations for a call whose step starts at `start`.
    pub fn within(limit: u64, start: f64) -> Self {
        Work { limit, spent: 0, start, reached: start, fits: start }
    }

    /// No limit: for callers that bound their work otherwise (a test, the core's own loop).
    pub fn unlimited(start: f64) -> Self {
        Self::within(u64::MAX, start)
    }

    pub fn limit(&self) -> u64 {
        self.limit
    }

    pub fn spent(&self) -> u64 {
        self.spent
    }

    /// The time the metered step started at.
    pub fn start(&self) -> f64 {
        self.start
    }

    /// Takes `evaluations` out of the budget before they are done, or refuses them: the step
    /// stops with what it has reached, and names the step that fits.
    pub fn charge(&mut self, evaluations: u64) -> Result<(), PlantError> {
        if evaluations > self.limit - self.spent {
            return Err(PlantError::OutOfWork { reached: self.reached, fits: self.fits });
        }
        self.spent += evaluations;
        CHARGED.with(|c| c.set(c.get() + evaluations));
        Ok(())
    }

    /// The step has got to `t` (a substep boundary).
    pub fn reach(&mut self, t: f64) {
        self.reached = t;
        if self.spent <= self.limit / 2 || self.fits == self.start {
            // The first boundary fits whatever it cost: a substep's work is capped far below
            // any limit a call is given, and a step must be able to make progress.
            self.fits = t;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_meter_refuses_what_would_pass_its_limit_and_names_where_half_of_it_was_spent() {
        let before = evaluations_on_this_thread();
        let mut work = Work::within(10, 1.0);
        for k in 1..=3 {
            work.charge(2).unwrap();
            work.reach(1.0 + k as f64);
        }
        // 6 of 10 spent: the boundary at 3.0 (4 spent) is the last within half.
        assert_eq!(work.charge(5), Err(PlantError::OutOfWork { reached: 4.0, fits: 3.0 }));
        assert_eq!((work.spent(), evaluations_on_this_thread() - before), (6, 6), "a refused charge is not spent");
        work.charge(4).unwrap();
        assert!(work.charge(1).is_err(), "exactly the limit, no more");
        // A first substep dearer than half the limit still counts as a step that fits.
        let mut dear = Work::within(10, 0.0);
        dear.charge(8).unwrap();
        dear.reach(0.5);
        assert_eq!(dear.charge(3), Err(PlantError::OutOfWork { reached: 0.5, fits: 0.5 }));
        assert_eq!(Work::unlimited(0.0).limit(), u64::MAX);
    }
}
