//! The plant's substep when a joint has viscous or Coulomb friction (docs/equations.md §6): the
//! exponential step of exponential.rs on the dynamics of the current friction modes, and the
//! changes of mode located inside the substep, so that a joint comes to rest, sticks and breaks
//! away at the right instant.
//!
//! Over a stretch of constant modes (stick_slip.rs) the stuck joints are held (q̇_S = 0) and the
//! free ones obey M_FF q̈_F = (τ − C q̇ − G − Fr_smooth − τd − F_v q̇ − F_c sign + M Φ)_F, with
//! sign the direction each sliding joint moves in. A stretch ends when a sliding joint's q̇ reaches
//! zero or a stuck joint's holding torque exceeds F_c; that instant is found by the Illinois
//! method on the step itself (each trial a step of the trial's length from the stretch's start),
//! and the next stretch starts there with the modes settled anew.
//!
//! A joint whose torque sits at its friction is a state, stuck or sliding with q̈ = 0, not a
//! change of mode: it is decided once where a stretch starts (the tie rule of `modes_at`), and
//! no event is located for what rounding alone makes of it (`Stretch::limits`, `stalled`).

use super::arm_state::{ArmState, PlantError};
use super::exponential::{etdrk4, DampingModes, Stage};
use super::manipulator::{Manipulator, Matrix, Vector};
use super::spd::Cholesky;
use super::stick_slip::{settle_at_rest, FrictionModes};
use super::uncertainty::Uncertainty;
use super::work::Work;

/// Changes of mode located within one substep. A substep with more (a joint chattering at the
/// resolution of rounding, which a physical arm does not) ends without locating the rest: joints
/// whose velocity went through zero are set at rest there, and the next substep settles them.
pub const MAX_EVENTS_PER_SUBSTEP: usize = 16;

/// Trials of the search for one change of mode; Illinois needs about ten to reach the tolerance.
const MAX_SEARCH_TRIALS: usize = 60;

/// The search stops when the bracket is this fraction of the stretch (a femtosecond in 1 ms):
/// the velocity set to zero there is off by |q̈| × that.
const SEARCH_TOLERANCE: f64 = 1e-12;

/// Evaluations of the dynamics (core::work) a stretch's start is charged: the forces there, with
/// the Cholesky factors, damping modes and stick-slip solve that go with them.
const START_EVALUATIONS: u64 = 1;

/// Evaluations of a trial step under `modes`: its three later stages, and with a joint stuck the
/// holding torques at its end.
fn trial_evaluations<const N: usize>(modes: &FrictionModes<N>) -> u64 {
    3 + u64::from(modes.any_stuck())
}

/// The most evaluations a substep of an arm of `joints` joints takes, by its caps: a stretch
/// (its start and its trial) per change of mode, per joint that could not leave rest and for the
/// last, and every search at its cap.
pub const fn most_evaluations_per_substep(joints: usize) -> u64 {
    let stretches = (MAX_EVENTS_PER_SUBSTEP + joints + 1) as u64;
    stretches * (START_EVALUATIONS + 4) + (MAX_EVENTS_PER_SUBSTEP * MAX_SEARCH_TRIALS) as u64 * 4
}

/// The forces at one instant under given modes.
struct Forces<const N: usize> {
    /// M(q).
    inertia: Matrix<N>,
    /// τ − C q̇ − G − Fr_smooth − τd − F_c sign + M Φ: every torque but the viscous one and the
    /// holding torques of the stuck joints.
    load: Vector<N>,
}

/// What a stretch starts with: its modes, the forces and the factor of M under them, and q̈.
struct Start<const N: usize> {
    modes: FrictionModes<N>,
    forces: Forces<N>,
    factor: Cholesky<N>,
    acceleration: Vector<N>,
}

/// The arm and what its model leaves out under a held torque, with its viscous and Coulomb
/// coefficients.
struct Dynamics<'a, const N: usize, A, U> {
    arm: &'a A,
    uncertainty: &'a U,
    tau: &'a Vector<N>,
    viscous: Vector<N>,
    coulomb: Vector<N>,
}

impl<'a, const N: usize, A: Manipulator<N>, U: Uncertainty<N>> Dynamics<'a, N, A, U> {
    fn new(arm: &'a A, uncertainty: &'a U, tau: &'a Vector<N>) -> Self {
        Dynamics { arm, uncertainty, tau, viscous: uncertainty.viscous(), coulomb: uncertainty.coulomb() }
    }

    fn forces(&self, t: f64, x: &ArmState<N>, modes: &FrictionModes<N>) -> Forces<N> {
        let (inertia, bias) = self.arm.inertia_and_bias(&x.q, &x.qdot);
        let u = self.uncertainty;
        // Φ is an acceleration (eq. 3): as a torque, M Φ, so that friction can hold against it.
        let fault = inertia * u.fault(&x.q, &x.qdot, t);
        let load = self.tau
            - bias
            - u.smooth_friction(&x.qdot)
            - u.disturbance(&x.q, t)
            - self.coulomb.component_mul(&modes.sign)
            + fault;
        Forces { inertia, load }
    }

    /// The Cholesky factor of M with the stuck joints' rows and columns taken out.
    fn factor(&self, t: f64, forces: &Forces<N>, modes: &FrictionModes<N>) -> Result<Cholesky<N>, PlantError> {
        Cholesky::new(&modes.free_block(&forces.inertia)).ok_or(PlantError::SingularInertia { t })
    }

    /// q̈ under the modes: zero at the stuck joints.
    fn acceleration(
        &self,
        factor: &Cholesky<N>,
        forces: &Forces<N>,
        x: &ArmState<N>,
        modes: &FrictionModes<N>,
    ) -> Vector<N> {
        factor.solve(&modes.free_part(&(forces.load - self.viscous.component_mul(&x.qdot))))
    }

    /// The modes at (t, x), and the forces under them: joints that move slide, joints at rest
    /// with Coulomb friction settle (stick-slip solve), except `breaking`, joints a located
    /// breakaway sends off in the sign given, and `latched`, joints held at rest whatever the
    /// torque until the substep ends.
    ///
    /// The tie rule: a joint at rest slides off only if q̈ under these very modes, in the
    /// arithmetic the stretch integrates with, points its way; else it sticks. With its torque at
    /// its friction, q̈ = 0 stuck or sliding, and the solve's verdict rests on the sign of a
    /// rounding: a joint it sent sliding with q̈ ≤ 0 would at once be found at rest again, its
    /// event located at the stretch's start by a search that halves its bracket to nothing, and
    /// the same verdict given there, up to the cap on events, in every substep (hundreds of
    /// times a substep's work).
    fn modes_at(
        &self,
        t: f64,
        x: &ArmState<N>,
        breaking: &Vector<N>,
        latched: &[bool; N],
    ) -> Result<Start<N>, PlantError> {
        let mut modes = FrictionModes::sliding(&x.qdot, &self.coulomb);
        for i in (0..N).filter(|&i| breaking[i] != 0.0) {
            modes.sign[i] = breaking[i];
        }
        let at_rest: [bool; N] =
            std::array::from_fn(|i| self.coulomb[i] > 0.0 && x.qdot[i] == 0.0 && breaking[i] == 0.0);
        let mut forces = self.forces(t, x, &modes);
        let unsettled = forces.load;
        if at_rest.iter().any(|&r| r) {
            let full = Cholesky::new(&forces.inertia).ok_or(PlantError::SingularInertia { t })?;
            let free = self.acceleration(&full, &forces, x, &modes);
            // A latched joint holds whatever torque it takes.
            let limits = Vector::<N>::from_fn(|i, _| if latched[i] { f64::INFINITY } else { self.coulomb[i] });
            settle_at_rest(&full, &free, &limits, &at_rest, &mut modes);
            // Joints that break away from rest feel their kinetic friction from now on.
            for i in (0..N).filter(|&i| at_rest[i]) {
                forces.load[i] -= self.coulomb[i] * modes.sign[i];
            }
        }
        // Each pass sticks at least one more joint, so there are at most N + 1.
        loop {
            let factor = self.factor(t, &forces, &modes)?;
            let acceleration = self.acceleration(&factor, &forces, x, &modes);
            let unable: [bool; N] =
                std::array::from_fn(|i| at_rest[i] && modes.sign[i] != 0.0 && modes.sign[i] * acceleration[i] <= 0.0);
            if !unable.iter().any(|&u| u) {
                return Ok(Start { modes, forces, factor, acceleration });
            }
            for i in (0..N).filter(|&i| unable[i]) {
                (modes.sign[i], modes.stuck[i], forces.load[i]) = (0.0, true, unsettled[i]);
            }
        }
    }

    /// The torque static friction exerts on each stuck joint: M q̈ − (load − D q̇), zero elsewhere.
    fn holding(
        &self,
        factor: &Cholesky<N>,
        forces: &Forces<N>,
        x: &ArmState<N>,
        modes: &FrictionModes<N>,
    ) -> Vector<N> {
        if !modes.any_stuck() {
            return Vector::<N>::zeros();
        }
        let a = self.acceleration(factor, forces, x, modes);
        let torque = forces.inertia * a - forces.load + self.viscous.component_mul(&x.qdot);
        Vector::<N>::from_fn(|i, _| if modes.stuck[i] { torque[i] } else { 0.0 })
    }
}

/// The event functions at x: s_i q̇_i of a sliding joint (it comes to rest at 0) and
/// limit_i − |f_i| of a stuck one, f_i its holding torque (it breaks away below 0); +∞ else.
fn event_values<const N: usize>(
    x: &ArmState<N>,
    modes: &FrictionModes<N>,
    holding: &Vector<N>,
    limits: &Vector<N>,
) -> Vector<N> {
    Vector::<N>::from_fn(|i, _| {
        if modes.stuck[i] {
            limits[i] - holding[i].abs()
        } else if modes.sign[i] != 0.0 {
            modes.sign[i] * x.qdot[i]
        } else {
            f64::INFINITY
        }
    })
}

/// Whether a joint's event function says its mode no longer holds: a sliding joint at rest, a
/// stuck one whose friction no longer holds it.
fn fired(g: f64, stuck: bool) -> bool {
    if stuck {
        g < 0.0
    } else {
        g <= 0.0
    }
}

/// Whether any joint's mode no longer holds.
fn triggered<const N: usize>(g: &Vector<N>, modes: &FrictionModes<N>) -> bool {
    (0..N).any(|i| fired(g[i], modes.stuck[i]))
}

/// A trial step's end: the state, the event functions and the stuck joints' holding torques.
struct Trial<const N: usize> {
    state: ArmState<N>,
    events: Vector<N>,
    holding: Vector<N>,
}

/// A stretch of constant modes from one state: what every step from it shares.
struct Stretch<const N: usize> {
    t: f64,
    start: ArmState<N>,
    modes: FrictionModes<N>,
    /// The joints sent off from rest by a located breakaway, each in the sign it moves in.
    breaking: Vector<N>,
    /// q̈ at the start.
    acceleration: Vector<N>,
    /// The stuck joints' holding torques at the start.
    holding: Vector<N>,
    damping: DampingModes<N>,
    /// M(q) at the start, of which the viscous flow is frozen.
    inertia: Matrix<N>,
    /// The remainder n = q̈ + M̃⁻¹D̃ q̇ at the start: there, the free torques alone.
    remainder: Vector<N>,
    /// The torque each stuck joint's holding torque must exceed to break away: its friction,
    /// or the holding torque at the start where rounding put that a hair above (the tie rule
    /// stuck it there, and only a torque that grows beyond is a breakaway); +∞ for a latched
    /// joint.
    limits: Vector<N>,
    /// The event functions at the start (≥ 0).
    events: Vector<N>,
}

impl<const N: usize> Stretch<N> {
    /// The stretch from (t, x), with the modes `Dynamics::modes_at` finds there.
    fn begin<A: Manipulator<N>, U: Uncertainty<N>>(
        d: &Dynamics<N, A, U>,
        t: f64,
        x: &ArmState<N>,
        breaking: &Vector<N>,
        latched: &[bool; N],
        work: &mut Work,
    ) -> Result<Self, PlantError> {
        work.charge(START_EVALUATIONS)?;
        let Start { modes, forces, factor, acceleration } = d.modes_at(t, x, breaking, latched)?;
        let damping = DampingModes::new(&factor, &modes.free_part(&d.viscous));
        let remainder = factor.solve(&modes.free_part(&forces.load));
        let holding = d.holding(&factor, &forces, x, &modes);
        let limits = Vector::<N>::from_fn(|i, _| match (latched[i], modes.stuck[i]) {
            (true, _) => f64::INFINITY,
            (false, true) => d.coulomb[i].max(holding[i].abs()),
            (false, false) => d.coulomb[i],
        });
        let events = event_values(x, &modes, &holding, &limits);
        Ok(Stretch {
            t,
            start: *x,
            modes,
            breaking: *breaking,
            acceleration,
            holding,
            damping,
            inertia: forces.inertia,
            remainder,
            limits,
            events,
        })
    }

    /// The stuck joints where they were, at rest (their dynamics are exactly zero already; this
    /// states it).
    fn held(&self, x: &ArmState<N>) -> ArmState<N> {
        let mut x = *x;
        for i in (0..N).filter(|&i| self.modes.stuck[i]) {
            (x.q[i], x.qdot[i]) = (self.start.q[i], 0.0);
        }
        x
    }

    /// The state after θ under these modes, the event functions and the holding torques there.
    fn trial<A: Manipulator<N>, U: Uncertainty<N>>(
        &self,
        d: &Dynamics<N, A, U>,
        theta: f64,
        work: &mut Work,
    ) -> Result<Trial<N>, PlantError> {
        work.charge(trial_evaluations(&self.modes))?;
        let end = etdrk4(&self.damping, &self.start, &self.remainder, theta, |stage: Stage<N>| {
            let t = self.t + stage.fraction * theta;
            let x = self.held(stage.state);
            let forces = d.forces(t, &x, &self.modes);
            let factor = d.factor(t, &forces, &self.modes)?;
            // n = M̃⁻¹(load − D q̇) + M̃₀⁻¹ D q̇ = M̃⁻¹ [load + (M − M₀) M̃₀⁻¹ D q̇], with M̃₀⁻¹ D q̇
            // from the modes: no D q̇ is formed, however large D.
            let frozen = self.damping.damping_acceleration(stage.modal_velocity);
            Ok(factor.solve(&self.modes.free_part(&(forces.load + (forces.inertia - self.inertia) * frozen))))
        })?;
        let state = self.held(&end);
        if !state.is_finite() {
            return Err(PlantError::NonFinite { t: self.t + theta });
        }
        let holding = if self.modes.any_stuck() {
            let t = self.t + theta;
            let forces = d.forces(t, &state, &self.modes);
            d.holding(&d.factor(t, &forces, &self.modes)?, &forces, &state, &self.modes)
        } else {
            Vector::<N>::zeros()
        };
        Ok(Trial { state, events: event_values(&state, &self.modes, &holding, &self.limits), holding })
    }

    /// Stuck joints held by exactly their limit at the start whose holding torque is beyond it
    /// at the end of the trial, each with the sign it slides off in: they give way at the start.
    /// A search from a zero has no slope to go by, and would halve its bracket down to the
    /// start, where trials of a femtosecond read only the rounding of the other joints' motion
    /// (a joint just sliding off from rest reads as back at rest there, and chatters).
    fn giving_way_at_once(&self, end: &Trial<N>) -> Vector<N> {
        Vector::<N>::from_fn(|i, _| {
            let at_limit = self.modes.stuck[i] && self.events[i] == 0.0 && fired(end.events[i], true);
            if at_limit {
                -self.holding[i].signum()
            } else {
                0.0
            }
        })
    }

    /// Joints sent off by a breakaway that could not leave: their event fired at the end of the
    /// trial and q̈ at the start did not point their way. Their holding torque had crossed their
    /// friction by less than the arithmetic resolves, so that sliding moved them by a rounding,
    /// backwards; they are held (latched) until the substep ends rather than searched for again.
    fn stalled(&self, end: &Trial<N>) -> [bool; N] {
        std::array::from_fn(|i| {
            let s = self.breaking[i];
            s != 0.0 && fired(end.events[i], false) && s * self.acceleration[i] <= 0.0
        })
    }

    /// Whether a stuck joint's event function at the ends of a bracket, `lo` ≥ 0 > `hi`, differs
    /// by no more than the rounding of a torque of its friction's size: its holding torque then
    /// equals its limit all through the bracket, as far as the arithmetic can tell, and trials
    /// within it would only read that rounding (a staircase with no slope for Illinois, which
    /// halves the bracket down to its tolerance, forty trials, where the torque grows slowly).
    fn indistinct(&self, joint: usize, lo: f64, hi: f64) -> bool {
        self.modes.stuck[joint] && lo - hi <= 2.0 * f64::EPSILON * self.limits[joint]
    }

    /// Among the events triggered at `hi`, the one whose linear estimate crosses first.
    fn earliest(&self, g_lo: &Vector<N>, g_hi: &Vector<N>) -> usize {
        let estimate = |i: usize| g_lo[i] / (g_lo[i] - g_hi[i]);
        (0..N)
            .filter(|&i| fired(g_hi[i], self.modes.stuck[i]))
            .min_by(|&a, &b| estimate(a).total_cmp(&estimate(b)))
            .unwrap_or(0)
    }

    /// The first change of mode within θ_end, where the trial `end` found one: its time, the
    /// state there (joints that came to rest at rest exactly) and the joints that break away
    /// there, each with the sign it moves in.
    fn locate<A: Manipulator<N>, U: Uncertainty<N>>(
        &self,
        d: &Dynamics<N, A, U>,
        theta_end: f64,
        end: Trial<N>,
        work: &mut Work,
    ) -> Result<(f64, ArmState<N>, Vector<N>), PlantError> {
        let resolution = SEARCH_TOLERANCE * theta_end;
        let (mut lo, mut g_lo) = (0.0, self.events);
        let (mut hi, mut at_hi) = (theta_end, end);
        let mut active = self.earliest(&g_lo, &at_hi.events);
        let (mut f_lo, mut f_hi) = (g_lo[active], at_hi.events[active]);
        // Which end the last trial replaced: Illinois halves the other end's value when the
        // same end is replaced twice running, so that both ends converge.
        let mut last = 0;
        for _ in 0..MAX_SEARCH_TRIALS {
            if hi - lo <= resolution || self.indistinct(active, g_lo[active], at_hi.events[active]) {
                break;
            }
            let mut theta = lo + (hi - lo) * f_lo / (f_lo - f_hi);
            if !(theta > lo && theta < hi) {
                theta = 0.5 * (lo + hi);
            }
            let trial = self.trial(d, theta, work)?;
            if triggered(&trial.events, &self.modes) {
                (hi, at_hi) = (theta, trial);
                let next = self.earliest(&g_lo, &at_hi.events);
                if next != active || last != 1 {
                    (active, f_lo, f_hi) = (next, g_lo[next], at_hi.events[next]);
                } else {
                    (f_lo, f_hi) = (0.5 * f_lo, at_hi.events[active]);
                }
                last = 1;
            } else {
                (lo, g_lo) = (theta, trial.events);
                (f_lo, f_hi) = (g_lo[active], if last == -1 { 0.5 * f_hi } else { f_hi });
                last = -1;
            }
        }
        let Trial { state: mut x_hi, events: g_hi, holding } = at_hi;
        let mut breaking = Vector::<N>::zeros();
        for i in 0..N {
            if fired(g_hi[i], self.modes.stuck[i]) {
                if self.modes.stuck[i] {
                    // Each moves against the torque that no longer holds it.
                    breaking[i] = -holding[i].signum();
                } else {
                    x_hi.qdot[i] = 0.0;
                }
            }
        }
        Ok((hi, x_hi, breaking))
    }

    /// The end of a substep that ran out of events: joints whose velocity went through zero
    /// stop there, for the next substep to settle.
    fn settle(&self, x: &ArmState<N>) -> ArmState<N> {
        let mut x = *x;
        for i in 0..N {
            if self.modes.sign[i] * x.qdot[i] < 0.0 {
                x.qdot[i] = 0.0;
            }
        }
        x
    }
}

/// One substep of length h from (t, x) under τ held, its evaluations charged to `work`: a
/// stretch per change of mode (at most `MAX_EVENTS_PER_SUBSTEP`), per joint that a breakaway
/// could not move (held until the substep ends) and for the last. Each stretch costs 4
/// evaluations of M and C q̇ + G (5 with a stuck joint, whose holding torque is checked at the
/// end) and one eigen-decomposition; each change of mode adds up to `MAX_SEARCH_TRIALS` trials of
/// 3 evaluations (4 with a stuck joint), about 10 in practice.
pub fn substep<const N: usize, A: Manipulator<N>, U: Uncertainty<N>>(
    arm: &A,
    uncertainty: &U,
    t: f64,
    h: f64,
    x: &ArmState<N>,
    tau: &Vector<N>,
    work: &mut Work,
) -> Result<ArmState<N>, PlantError> {
    let d = Dynamics::new(arm, uncertainty, tau);
    let (mut done, mut state, mut breaking, mut events) = (0.0, *x, Vector::<N>::zeros(), 0);
    let mut latched = [false; N];
    loop {
        let rest = h - done;
        if rest <= 0.0 {
            return Ok(state);
        }
        let stretch = Stretch::begin(&d, t + done, &state, &breaking, &latched, work)?;
        let end = stretch.trial(&d, rest, work)?;
        if !triggered(&end.events, &stretch.modes) {
            return Ok(end.state);
        }
        if events == MAX_EVENTS_PER_SUBSTEP {
            return Ok(stretch.settle(&end.state));
        }
        let giving_way = stretch.giving_way_at_once(&end);
        if giving_way.iter().any(|&s| s != 0.0) {
            // A change of mode at the stretch's start, located without a search.
            (breaking, events) = (breaking + giving_way, events + 1);
            continue;
        }
        let stalled = stretch.stalled(&end);
        if stalled.iter().any(|&s| s) {
            // The same start again, with them held: each joint latches once, so this repeats
            // at most N times.
            for i in (0..N).filter(|&i| stalled[i]) {
                (latched[i], breaking[i]) = (true, 0.0);
            }
            continue;
        }
        let (theta, at, leaving) = stretch.locate(&d, rest, end, work)?;
        (done, state, breaking, events) = (done + theta, at, leaving, events + 1);
    }
}

/// q̈ at (t, x) under τ with the joints at rest settled: zero where static friction holds one.
pub fn acceleration<const N: usize, A: Manipulator<N>, U: Uncertainty<N>>(
    arm: &A,
    uncertainty: &U,
    t: f64,
    x: &ArmState<N>,
    tau: &Vector<N>,
) -> Result<Vector<N>, PlantError> {
    let d = Dynamics::new(arm, uncertainty, tau);
    Ok(d.modes_at(t, x, &Vector::<N>::zeros(), &[false; N])?.acceleration)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::arm2::TwoLinkArm;
    use crate::core::uncertainty::{JointFault, JointUncertainty};

    /// An arm with viscous and Coulomb friction, stepped by one substep per call as the plant
    /// steps it (every step here is at most the plant's 1 ms substep).
    struct Rig<const N: usize, A> {
        arm: A,
        uncertainty: JointUncertainty<N>,
    }

    impl<const N: usize, A: Manipulator<N>> Rig<N, A> {
        fn advance(&self, t: f64, h: f64, x: &ArmState<N>, tau: &Vector<N>) -> Result<ArmState<N>, PlantError> {
            substep(&self.arm, &self.uncertainty, t, h, x, tau, &mut Work::unlimited(t))
        }
    }

    /// One joint of constant inertia under a constant load (a wheel on a horizontal axle with a
    /// counterweight's torque `weight`).
    #[derive(Debug, Clone, Copy)]
    struct Wheel {
        inertia: f64,
        weight: f64,
    }

    impl Manipulator<1> for Wheel {
        fn inertia(&self, _: &Vector<1>) -> Matrix<1> {
            Matrix::<1>::new(self.inertia)
        }
        fn coriolis(&self, _: &Vector<1>, _: &Vector<1>) -> Vector<1> {
            Vector::<1>::zeros()
        }
        fn gravity(&self, _: &Vector<1>) -> Vector<1> {
            Vector::<1>::new(self.weight)
        }
    }

    fn friction<const N: usize>(viscous: Vector<N>, coulomb: Vector<N>) -> JointUncertainty<N> {
        JointUncertainty { viscous, coulomb, fault: JointFault::None }
    }

    fn wheel(inertia: f64, viscous: f64, coulomb: f64) -> Rig<1, Wheel> {
        Rig {
            arm: Wheel { inertia, weight: 0.0 },
            uncertainty: friction(Vector::<1>::new(viscous), Vector::<1>::new(coulomb)),
        }
    }

    fn state1(q: f64, v: f64) -> ArmState<1> {
        ArmState { q: Vector::<1>::new(q), qdot: Vector::<1>::new(v) }
    }

    /// I v̇ = −D v from v0: v = v0 e^{−Dt/I}, q = q0 + v0 (I/D)(1 − e^{−Dt/I}), for D/I up to 10⁷
    /// (10⁴ N·m·s/rad on 10⁻³ kg·m²) at 1 ms: h·D/I = 10⁴, where RK4 is unstable beyond 2.8.
    #[test]
    fn any_damping_decays_as_it_should_at_1_ms() {
        for damping in [1e-3, 1.0, 10.0, 1e2, 1e4] {
            let plant = wheel(1e-3, damping, 0.0);
            let (v0, q0, rate) = (2.0, 0.1, damping / 1e-3);
            let mut x = state1(q0, v0);
            for k in 1..=1000 {
                let t = k as f64 * 1e-3;
                x = plant.advance(t - 1e-3, 1e-3, &x, &Vector::<1>::zeros()).unwrap();
                let gone = -(-rate * t).exp_m1();
                let (q, v) = (q0 + v0 / rate * gone, v0 * (1.0 - gone));
                assert!(
                    (x.q[0] - q).abs() <= 1e-13 && (x.qdot[0] - v).abs() <= 1e-12 * v0,
                    "D = {damping} at {t} s: {x:?} vs {q}, {v}"
                );
                assert!(x.qdot[0] >= 0.0 && x.qdot[0] <= v0, "no overshoot, no growth");
            }
        }
    }

    /// A heavy link carrying a light, strongly damped one: no blow-up, and the kinetic energy of
    /// the free arm falls at every step, the faster the stronger the damping.
    #[test]
    fn the_energy_of_a_damped_free_arm_falls_monotonically_and_with_the_damping() {
        let arm = TwoLinkArm { g: 0.0, m2: 0.05, r2: 0.05, i2: 1e-3, ..TwoLinkArm::PAPER };
        let kinetic = |x: &ArmState<2>| 0.5 * x.qdot.dot(&(arm.inertia(&x.q) * x.qdot));
        let mut last_energy = f64::INFINITY;
        for damping in [0.0, 1e-3, 0.1, 1.0, 10.0, 1e3, 1e4] {
            let plant =
                Rig { arm, uncertainty: friction(Vector::<2>::new(0.1 * damping, damping), Vector::<2>::zeros()) };
            let mut x = ArmState { q: Vector::<2>::new(0.3, -0.5), qdot: Vector::<2>::new(1.5, -20.0) };
            let mut energy = kinetic(&x);
            for k in 0..2000 {
                x = plant.advance(k as f64 * 1e-3, 1e-3, &x, &Vector::<2>::zeros()).unwrap();
                let next = kinetic(&x);
                assert!(next <= energy * (1.0 + 1e-12), "D = {damping}, step {k}: energy {energy} -> {next}");
                energy = next;
            }
            assert!(energy < last_energy, "D = {damping}: {energy} after 2 s, {last_energy} with less damping");
            last_energy = energy;
        }
    }

    /// m v̇ = τ − d v − F_c sign v from v0 > 0 with τ < F_c: the joint stops at
    /// t* = (m/d) ln(1 + v0/c), c = (F_c − τ)/d, and stays there exactly; when τ rises above F_c
    /// it breaks away with m v̇ = τ − F_c − d v.
    #[test]
    fn one_joint_stops_sticks_and_breaks_away_as_the_analytic_solution() {
        let (m, d, fc) = (0.02, 0.05, 0.4);
        let plant = wheel(m, d, fc);
        let (q0, v0, below, above) = (0.2, 3.0, 0.1, 0.7);
        let c = (fc - below) / d;
        let stop = m / d * (1.0 + v0 / c).ln();
        let sliding = |t: f64| {
            let gone = -(-d / m * t).exp_m1();
            (q0 + (v0 + c) * m / d * gone - c * t, (v0 + c) * (1.0 - gone) - c)
        };
        let rest = sliding(stop).0;
        let breakaway_at = 0.5;
        let settled = (above - fc) / d;
        let mut x = state1(q0, v0);
        let mut held = None;
        for k in 1..=1000 {
            let t = k as f64 * 1e-3;
            let tau = if t <= breakaway_at + 1e-12 { below } else { above };
            x = plant.advance(t - 1e-3, 1e-3, &x, &Vector::<1>::new(tau)).unwrap();
            let (q, v) = if t < stop {
                sliding(t)
            } else if t <= breakaway_at + 1e-12 {
                (rest, 0.0)
            } else {
                let s = t - breakaway_at;
                let gone = -(-d / m * s).exp_m1();
                (rest + settled * (s - m / d * gone), settled * gone)
            };
            assert!(
                (x.q[0] - q).abs() <= 1e-12 && (x.qdot[0] - v).abs() <= 1e-11,
                "at {t} s: {x:?}, expected {q}, {v}"
            );
            if t > stop && t <= breakaway_at {
                // At rest exactly, and the position does not creep by a bit.
                assert_eq!(x.qdot[0], 0.0, "at {t} s");
                assert_eq!(*held.get_or_insert(x.q[0]), x.q[0], "at {t} s");
            }
        }
    }

    /// A torque just below F_c holds a joint at rest, step after step, without a single sign
    /// change (no chattering); just above, it accelerates with (τ − F_c)/m.
    #[test]
    fn static_friction_holds_exactly_below_and_yields_above() {
        for viscous in [0.0, 3.0] {
            let plant = wheel(0.5, viscous, 2.0);
            let mut x = state1(1.0, 0.0);
            for k in 0..500 {
                let t = k as f64 * 1e-3;
                let tau = 2.0 * (1.0 - 1e-9) * if k % 2 == 0 { 1.0 } else { -1.0 };
                x = plant.advance(t, 1e-3, &x, &Vector::<1>::new(tau)).unwrap();
                assert_eq!(x, state1(1.0, 0.0), "step {k}");
            }
            let x = plant.advance(0.5, 1e-6, &x, &Vector::<1>::new(2.5)).unwrap();
            let accelerating = 0.5 / 0.5;
            assert!((x.qdot[0] / 1e-6 - accelerating).abs() <= 1e-5 * accelerating, "{x:?}");
        }
    }

    /// Torques exactly at the friction of joints at rest, on a horizontal two-link arm (nothing
    /// but the torque and the friction acts): q̈ = 0 stuck or sliding, so the arm stays where it
    /// is, and each substep costs what a held joint's does, its start and one trial (5
    /// evaluations), no change of mode located. A hair above, the joint slides off forwards.
    #[test]
    fn a_torque_exactly_at_the_friction_holds_at_the_cost_of_a_held_joint() {
        let arm = TwoLinkArm { g: 0.0, ..TwoLinkArm::PAPER };
        let plant = Rig { arm, uncertainty: friction(Vector::<2>::zeros(), Vector::<2>::new(1.0, 1.0)) };
        for q0 in [Vector::<2>::new(0.3, -0.7), Vector::<2>::zeros(), Vector::<2>::new(-1.2, 2.5)] {
            for tau in [Vector::<2>::new(1.0, 0.0), Vector::<2>::new(1.0, -1.0), Vector::<2>::new(-1.0, 1.0)] {
                let start = ArmState { q: q0, qdot: Vector::<2>::zeros() };
                let mut x = start;
                for k in 0..200 {
                    let t = k as f64 * 1e-3;
                    let mut work = Work::unlimited(t);
                    x = substep(&plant.arm, &plant.uncertainty, t, 1e-3, &x, &tau, &mut work).unwrap();
                    assert_eq!(work.spent(), 5, "q0 = {q0:?}, τ = {tau:?}, substep {k}");
                }
                assert_eq!(x, start, "q0 = {q0:?}, τ = {tau:?}");
            }
            let above = Vector::<2>::new(1.0 + 1e-9, 0.0);
            let x = plant.advance(0.0, 1e-3, &ArmState { q: q0, qdot: Vector::<2>::zeros() }, &above).unwrap();
            assert!(x.qdot[0] > 0.0, "q0 = {q0:?}: {x:?}");
        }
    }

    /// The paper's arm at rest with Coulomb friction on both joints and gravity: joint 1 holds,
    /// joint 2 is driven past its friction. Joint 1 stays exactly at rest while joint 2's
    /// initial acceleration is the one of the stick-slip problem, found here by enumerating its
    /// modes.
    #[test]
    fn coupled_joints_stick_and_slip_as_the_complementarity_problem_says() {
        let arm = TwoLinkArm::PAPER;
        let coulomb = Vector::<2>::new(60.0, 8.0);
        let plant = Rig { arm, uncertainty: friction(Vector::<2>::new(0.5, 0.2), coulomb) };
        let start = ArmState { q: Vector::<2>::new(0.2, 0.4), qdot: Vector::<2>::zeros() };
        for tau in [
            Vector::<2>::new(0.0, 0.0),
            Vector::<2>::new(10.0, 20.0),
            Vector::<2>::new(-50.0, -12.0),
            Vector::<2>::new(120.0, 0.0),
        ] {
            // Modes by enumeration: each joint stuck (q̈_i = 0, |f_i| ≤ F_c) or sliding in s_i
            // (f_i = −s_i F_c, s_i q̈_i > 0).
            let (m, g) = (arm.inertia(&start.q), arm.gravity(&start.q));
            let mut expected = None;
            for code in 0..9 {
                let modes = [code % 3, code / 3].map(|c| c as f64 - 1.0);
                let stuck = modes.map(|s| s == 0.0);
                let sign = Vector::<2>::from_column_slice(&modes);
                let load = tau - g - coulomb.component_mul(&sign);
                let free = FrictionModes { sign, stuck };
                let a = free.free_block(&m).try_inverse().unwrap() * free.free_part(&load);
                let f = m * a - load;
                let consistent = (0..2).all(|i| if stuck[i] { f[i].abs() <= coulomb[i] } else { sign[i] * a[i] > 0.0 });
                if consistent {
                    assert!(expected.is_none(), "two consistent modes");
                    expected = Some((stuck, a));
                }
            }
            let (stuck, a) = expected.unwrap();
            let dt = 1e-6;
            let x = plant.advance(0.0, dt, &start, &tau).unwrap();
            for i in 0..2 {
                if stuck[i] {
                    assert_eq!((x.q[i], x.qdot[i]), (start.q[i], 0.0), "τ = {tau:?}: joint {i} held");
                } else {
                    assert!(
                        (x.qdot[i] / dt - a[i]).abs() <= 1e-4 * a.abs().max(),
                        "τ = {tau:?}: joint {i}: {} vs {}",
                        x.qdot[i] / dt,
                        a[i]
                    );
                }
            }
            let settled = acceleration(&plant.arm, &plant.uncertainty, 0.0, &start, &tau).unwrap();
            assert!((settled - a).abs().max() <= 1e-12 * (1.0 + a.abs().max()), "{settled} vs {a}");
        }
    }
}
