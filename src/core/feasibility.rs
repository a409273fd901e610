//! Torque limits, honestly (docs/equations.md §15): the torque a reference needs, by inverse
//! dynamics along it with the URDF's friction (b q̇ + Fc sign q̇: a joint that creeps still
//! needs the whole Fc), against the effort limits; and the reference scaled into them.
//! Configuration time.
//!
//! The scaling is in time first (Hollerbach, "Dynamic scaling of manipulator trajectories",
//! 1984): r_σ(t) = r(t0 + (t − t0)/σ) keeps the path and divides the inertial and Coriolis
//! torques by σ² and the viscous one by σ; it cannot lower what gravity and Coulomb friction
//! need, which the path alone fixes. Where those exceed a limit, the amplitude about the
//! reference's start is scaled too: c + α (r − c), with c the start, or where the start itself
//! cannot be held, the pose of the path that loads the limits least.

use super::friction::NominalFriction;
use super::manipulator::{Manipulator, Vector};
use super::num::Num;
use super::trajectory::{Reference, Trajectory};

/// Where a reference needs more torque than a joint's limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Exceedance {
    /// 0-based.
    pub joint: usize,
    pub time: f64,
    /// |τ| needed there.
    pub needed: f64,
    pub limit: f64,
}

/// The torque a reference needs along [start, end], sampled every `step`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TorqueProfile<const N: usize> {
    /// Largest |τ_i| over the samples, and when.
    pub peak: Vector<N>,
    pub peak_time: Vector<N>,
    /// The sample with the largest |τ_i| / limit_i above 1, if any.
    pub worst: Option<Exceedance>,
}

/// τ = M(q) q̈ + C(q, q̇) q̇ + G(q) + b q̇ + Fc sign(q̇) along the reference at t = start, start + step, …, end.
pub fn torque_profile<const N: usize, A: Manipulator<N>, T: Trajectory<N>>(
    arm: &A,
    friction: &NominalFriction<N>,
    limit: &Vector<N>,
    reference: &T,
    (start, end, step): (f64, f64, f64),
) -> TorqueProfile<N> {
    let mut profile = TorqueProfile { peak: Vector::<N>::zeros(), peak_time: Vector::<N>::repeat(start), worst: None };
    let mut worst_ratio = 1.0;
    let samples = ((end - start) / step).round().max(0.0) as usize;
    for k in 0..=samples {
        let t = start + k as f64 * step;
        let tau = needed(arm, friction, &reference.at(t));
        for i in 0..N {
            let magnitude = tau[i].abs();
            if !(magnitude <= profile.peak[i]) {
                profile.peak[i] = magnitude;
                profile.peak_time[i] = t;
            }
            let ratio = magnitude / limit[i];
            if !(ratio <= worst_ratio) {
                worst_ratio = ratio;
                profile.worst = Some(Exceedance { joint: i, time: t, needed: magnitude, limit: limit[i] });
            }
        }
    }
    profile
}

/// The torque that makes the nominal arm follow r exactly.
pub fn needed<const N: usize, A: Manipulator<N>>(
    arm: &A,
    friction: &NominalFriction<N>,
    r: &Reference<N>,
) -> Vector<N> {
    arm.inertia(&r.position) * r.acceleration + arm.bias(&r.position, &r.velocity) + friction.torque(&r.velocity)
}

/// A reference slowed by `time` ≥ 1 and shrunk by `amplitude` ∈ (0, 1] about `centre`, both from
/// `start`: r_s(t) = c + α (r(t0 + (t − t0)/σ) − c). The centre is the reference's start, or a
/// pose of its path where the start cannot be held.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scaled<const N: usize, T> {
    pub inner: T,
    pub start: f64,
    pub centre: Vector<N>,
    pub time: f64,
    pub amplitude: f64,
}

impl<const N: usize, T: Trajectory<N>> Trajectory<N> for Scaled<N, T> {
    fn at(&self, t: f64) -> Reference<N> {
        let r = self.inner.at(self.start + (t - self.start) / self.time);
        Reference {
            position: self.centre + (r.position - self.centre) * self.amplitude,
            velocity: r.velocity * (self.amplitude / self.time),
            acceleration: r.acceleration * (self.amplitude / (self.time * self.time)),
        }
    }
}

/// The slowest time scaling tried before the amplitude is scaled too.
pub const MOST_SLOWDOWN: f64 = 8.0;

/// What a reference needs of the limits and, if it needs more, the scaled reference that fits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fit<const N: usize, T> {
    pub original: TorqueProfile<N>,
    /// `None` where the reference fits as it is.
    pub scaled: Option<(Scaled<N, T>, TorqueProfile<N>)>,
}

/// The reference checked against `limit` over `window`, and if some joint needs more than
/// `(1 − headroom) limit`, scaled into that: the least slowdown σ ≤ [`MOST_SLOWDOWN`] that fits
/// (bisection to 1 %), else σ = MOST_SLOWDOWN and the largest amplitude α that fits. The headroom
/// leaves the feedback and the fault compensation room; where holding the start takes more, it
/// shrinks to half of what is left there. Err where the start itself needs more than the limit:
/// no scaling of this reference can help.
pub fn fit<const N: usize, A: Manipulator<N>, T: Trajectory<N> + Copy>(
    arm: &A,
    friction: &NominalFriction<N>,
    limit: &Vector<N>,
    reference: T,
    window: (f64, f64, f64),
    headroom: f64,
) -> Result<Fit<N, T>, String> {
    let original = torque_profile(arm, friction, limit, &reference, window);
    // Holding a pose and breaking away from it against the Coulomb friction: |G| + Fc.
    let static_need = |q: &Vector<N>| {
        let at_rest = Reference { position: *q, velocity: Vector::<N>::zeros(), acceleration: Vector::<N>::zeros() };
        needed(arm, friction, &at_rest).abs() + friction.coulomb
    };
    let load = |need: &Vector<N>| (0..N).map(|i| need[i] / limit[i]).fold(0.0, f64::max);
    // The amplitude shrinks about the start, or where the start cannot be held, about the pose
    // of the path that loads the limits least.
    let start = window.0;
    let mut centre = reference.at(start).position;
    if load(&static_need(&centre)) > 1.0 {
        let samples = ((window.1 - window.0) / window.2).round().max(0.0) as usize;
        for k in 0..=samples {
            let q = reference.at(window.0 + k as f64 * window.2).position;
            if load(&static_need(&q)) < load(&static_need(&centre)) {
                centre = q;
            }
        }
    }
    let hold = static_need(&centre);
    if let Some(i) = (0..N).find(|&i| !(hold[i] <= limit[i])) {
        return Err(format!(
            "holding the reference and breaking away from it needs |G| + Fc = {} on joint {} at its least loaded \
             pose, more than its limit {}: no scaling of this reference fits the limits",
            Num(hold[i]),
            i + 1,
            Num(limit[i])
        ));
    }
    // The headroom shrinks, to half, where holding the start already takes more than the rest.
    let usable = Vector::<N>::from_fn(|i, _| {
        ((1.0 - headroom) * limit[i]).max(hold[i] + 0.5 * headroom * limit[i]).min(limit[i])
    });
    let fits = |s: &Scaled<N, T>| torque_profile(arm, friction, &usable, s, window).worst.is_none();
    let scaled = |time: f64, amplitude: f64| Scaled { inner: reference, start, centre, time, amplitude };
    if fits(&scaled(1.0, 1.0)) {
        return Ok(Fit { original, scaled: None });
    }
    let choice = if fits(&scaled(MOST_SLOWDOWN, 1.0)) {
        let (mut lo, mut hi) = (1.0, MOST_SLOWDOWN);
        while hi / lo > 1.01 {
            let mid = (lo * hi).sqrt();
            if fits(&scaled(mid, 1.0)) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        scaled(hi, 1.0)
    } else {
        let (mut lo, mut hi) = (0.0, 1.0);
        while hi - lo > 0.01 {
            let mid = 0.5 * (lo + hi);
            if fits(&scaled(MOST_SLOWDOWN, mid)) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        scaled(MOST_SLOWDOWN, lo)
    };
    let profile = torque_profile(arm, friction, limit, &choice, window);
    Ok(Fit { original, scaled: Some((choice, profile)) })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::arm2::TwoLinkArm;
    use crate::core::trajectory::PaperTrajectory;

    /// The paper's trajectory ten times faster on its arm: limits below its peak torque are
    /// exceeded at a known joint and time, and the scaled reference fits them with the headroom.
    #[test]
    fn the_check_finds_a_known_over_limit_reference_and_the_scaling_fits_it() {
        let arm = TwoLinkArm::PAPER;
        let friction = NominalFriction::new(Vector::<2>::new(2.0, 0.5), Vector::<2>::new(1.0, 0.3), 1e-3).unwrap();
        let fast =
            Scaled { inner: PaperTrajectory, start: 0.0, centre: Vector::<2>::zeros(), time: 0.1, amplitude: 1.0 };
        let window = (0.0, 10.0, 1e-2);
        let generous = torque_profile(&arm, &friction, &Vector::<2>::repeat(1e4), &fast, window);
        assert!(generous.worst.is_none());
        // The peak is what inverse dynamics gives at its time.
        let at = needed(&arm, &friction, &fast.at(generous.peak_time[0]));
        assert_eq!(at[0].abs(), generous.peak[0]);
        let limit = Vector::<2>::new(0.7 * generous.peak[0], 1e4);
        let hold = needed(
            &arm,
            &friction,
            &Reference { velocity: Vector::<2>::zeros(), acceleration: Vector::<2>::zeros(), ..fast.at(0.0) },
        );
        assert!(hold[0].abs() < 0.9 * limit[0], "the start fits: {hold} vs {limit}");
        let tight = torque_profile(&arm, &friction, &limit, &fast, window);
        let worst = tight.worst.unwrap();
        assert_eq!((worst.joint, worst.time), (0, generous.peak_time[0]));
        assert!((worst.needed - generous.peak[0]).abs() < 1e-12 && worst.limit == limit[0]);
        let fitted = fit(&arm, &friction, &limit, fast, window, 0.1).unwrap();
        assert_eq!(fitted.original, tight);
        let (scaled, profile) = fitted.scaled.unwrap();
        assert!(profile.peak[0] <= 0.9 * limit[0] + 1e-9, "{profile:?}");
        assert!(scaled.time > 1.0 && (scaled.amplitude == 1.0 || scaled.time == MOST_SLOWDOWN), "{scaled:?}");
        // The scaled reference's derivatives are those of its position.
        let d = 1e-5;
        for t in [0.5, 3.0, 7.7] {
            let (a, b, r) = (scaled.at(t - d), scaled.at(t + d), scaled.at(t));
            assert!(((b.position - a.position) / (2.0 * d) - r.velocity).abs().max() < 1e-7);
            assert!(((b.velocity - a.velocity) / (2.0 * d) - r.acceleration).abs().max() < 1e-6);
        }
        // Limits below what holding any pose of the path takes cannot be met by any scaling.
        let least = (0..=1000)
            .map(|k| {
                let r = Reference {
                    velocity: Vector::<2>::zeros(),
                    acceleration: Vector::<2>::zeros(),
                    ..fast.at(k as f64 * 1e-2)
                };
                needed(&arm, &friction, &r)[0].abs() + friction.coulomb[0]
            })
            .fold(f64::INFINITY, f64::min);
        let err = fit(&arm, &friction, &Vector::<2>::new(0.99 * least, 1e4), fast, window, 0.1).unwrap_err();
        assert!(err.contains("holding the reference and breaking away"), "{err}");
    }
}
