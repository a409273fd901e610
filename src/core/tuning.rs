//! Gains per robot (docs/equations.md §14): observer and tracking gains, the observer's step and
//! the sample period, chosen from the chain alone (its inertias over the joint ranges, the
//! friction its URDF states, its effort limits), each with the reason, and checked on the
//! sampled closed loop linearised at a few poses (stability.rs). Configuration time: this
//! allocates (the reasons are text for the packager and the FMU's documentation).

use super::control::{ControlLaw, Controller, Sampling, TrackingGains};
use super::eso::EsoGains;
use super::exponential::DampingModes;
use super::friction::NominalFriction;
use super::manipulator::{Manipulator, Vector};
use super::num::Num;
use super::spd::Cholesky;
use super::stability::{check_loop, LoopCheck};

/// The paper's γ: the shape of the observer's error polynomial s³ + γ1 s² + γ2 s + γ3, kept; ε
/// sets its speed.
pub const GAMMA: [f64; 3] = [8.0, 28.0, 7.0];

/// The ε tried, from the paper's down: the smallest whose loop passes the check is chosen. Below
/// 10⁻³ the observer's error poles lie beyond the 1 ms sample rate (the exact observer is then
/// deadbeat in all but name) and its gain on position noise only grows.
pub const EPSILONS: [f64; 8] = [0.01, 0.007, 0.005, 0.004, 0.003, 0.002, 0.0015, 0.001];

/// The plant's viscous damping as a factor of the model's in the check: the URDF's ±10 %.
pub const DAMPING_SCALES: [f64; 3] = [1.0, 0.9, 1.1];

/// The ranges a chain's joints move in: (lower, upper), or `None` for a continuous joint
/// (taken as [−π, π]).
pub type JointRanges<const N: usize> = [Option<(f64, f64)>; N];

/// What the tuning chose, why, and the check that backs it.
#[derive(Debug, Clone, PartialEq)]
pub struct Tuning<const N: usize> {
    pub tracking: TrackingGains,
    pub epsilon: f64,
    pub observer: EsoGains,
    pub sampling: Sampling,
    pub friction: NominalFriction<N>,
    /// The largest rate of M⁻¹B over the poses, in 1/s, and the joint whose damping dominates it
    /// (largest b_i / M_ii there).
    pub fastest_damping: (f64, usize),
    /// The poses the check ran at.
    pub poses: Vec<Vector<N>>,
    pub check: LoopCheck,
    /// One line per choice: what, and why.
    pub reasons: Vec<String>,
}

impl<const N: usize> Tuning<N> {
    /// The controller these choices make, on `arm`, with `law` and the effort limits (if any).
    pub fn controller<A>(&self, arm: A, law: ControlLaw, torque_limit: Option<Vector<N>>) -> Controller<N, A> {
        Controller {
            arm,
            law,
            tracking: self.tracking,
            observer: self.observer,
            filter_time_constant: 0.0,
            torque_limit,
            friction: self.friction,
            sampling: self.sampling,
        }
    }
}

/// Poses the check runs at: the middle of the ranges, and four spread to ¾ of the half-range
/// with the signs all +, all −, alternating +−, alternating −+.
pub fn poses<const N: usize>(ranges: &JointRanges<N>) -> Vec<Vector<N>> {
    let (centre, half) = (
        Vector::<N>::from_fn(|i, _| ranges[i].map_or(0.0, |(lo, hi)| 0.5 * (lo + hi))),
        Vector::<N>::from_fn(|i, _| ranges[i].map_or(std::f64::consts::PI, |(lo, hi)| 0.5 * (hi - lo))),
    );
    let signs: [fn(usize) -> f64; 4] =
        [|_| 1.0, |_| -1.0, |i| if i % 2 == 0 { 1.0 } else { -1.0 }, |i| if i % 2 == 0 { -1.0 } else { 1.0 }];
    std::iter::once(centre)
        .chain(signs.iter().map(|sign| centre + Vector::<N>::from_fn(|i, _| 0.75 * half[i] * sign(i))))
        .collect()
}

/// The largest rate of M(q)⁻¹B over the poses and the joint that dominates it.
fn fastest_damping<const N: usize, A: Manipulator<N>>(
    arm: &A,
    viscous: &Vector<N>,
    poses: &[Vector<N>],
) -> (f64, usize) {
    let mut fastest = (0.0, 0);
    for q in poses {
        let m = arm.inertia(q);
        let Some(factor) = Cholesky::new(&m) else { continue };
        let rate = DampingModes::new(&factor, viscous).rates.max();
        if rate > fastest.0 {
            let joint =
                (0..N).max_by(|&a, &b| (viscous[a] / m[(a, a)]).total_cmp(&(viscous[b] / m[(b, b)]))).unwrap_or(0);
            fastest = (rate, joint);
        }
    }
    fastest
}

/// The choice for an arm: the friction its model states (`friction`, the URDF's), its joint
/// ranges, its effort limits, at the sample period `period` (halved, at most three times, only
/// if no ε of [`EPSILONS`] passes the check there).
pub fn choose<const N: usize, A: Manipulator<N> + Copy>(
    arm: &A,
    ranges: &JointRanges<N>,
    friction: &NominalFriction<N>,
    effort: Option<&Vector<N>>,
    period: f64,
) -> Result<Tuning<N>, String> {
    let poses = poses(ranges);
    let fastest = fastest_damping(arm, &friction.viscous, &poses);
    let tracking = TrackingGains::new(500.0, 200.0)?;
    let mut reasons = vec![format!(
        "tracking kp = 500 1/s², kv = 200 1/s (the paper's): the laws act in acceleration units through \
         the arm's own M(q), so the poles at −2.5 and −197.5 1/s carry over to any arm; at 1 ms they lie \
         far inside the sample rate"
    )];
    if let Some(limit) = effort {
        // What a tracking error costs in torque: kp M_ii per rad, against the joint's limit.
        let m = arm.inertia(&poses[0]);
        let (joint, ratio) = (0..N)
            .map(|i| (i, 500.0 * m[(i, i)] * 0.01 / limit[i]))
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap_or((0, 0.0));
        reasons.push(format!(
            "effort limits: a 10 mrad tracking error asks joint {} for kp M_ii · 0.01 = {} of its limit {} (the \
             largest share): the gains leave the limits to the reference and the faults",
            joint + 1,
            percent(ratio),
            Num(limit[joint])
        ));
    }
    let mut period = period;
    for halving in 0..4 {
        let mut last = None;
        for &epsilon in EPSILONS.iter() {
            let observer = EsoGains::from_gammas(GAMMA, epsilon)?;
            let sampling = Sampling::exact(&observer, period)?;
            let controller = Controller {
                arm: *arm,
                law: ControlLaw::Proposed,
                tracking,
                observer,
                filter_time_constant: 0.0,
                torque_limit: None,
                friction: *friction,
                sampling,
            };
            let check = check_loop(&controller, &poses, &DAMPING_SCALES)
                .ok_or("M(q) of the chain is not positive definite at a pose of its range")?;
            if !check.passes() {
                if let Some((chosen, check_chosen)) = last {
                    return Ok(finish(
                        tracking,
                        chosen,
                        check_chosen,
                        period,
                        *friction,
                        fastest,
                        poses,
                        reasons,
                        halving,
                        Some((epsilon, check)),
                    ));
                }
                break;
            }
            last = Some((epsilon, check));
        }
        if let Some((chosen, check)) = last {
            return Ok(finish(tracking, chosen, check, period, *friction, fastest, poses, reasons, halving, None));
        }
        period *= 0.5;
    }
    Err(format!(
        "no observer gain passes the sampled-loop check down to a sample period of {} s: M⁻¹B reaches {} 1/s \
         (joint {})",
        Num(period * 2.0),
        Num(fastest.0),
        fastest.1 + 1
    ))
}

fn percent(x: f64) -> String {
    format!("{:.0} %", 100.0 * x)
}

#[allow(clippy::too_many_arguments)] // one call site each, the state of the search
fn finish<const N: usize>(
    tracking: TrackingGains,
    epsilon: f64,
    check: LoopCheck,
    period: f64,
    friction: NominalFriction<N>,
    fastest: (f64, usize),
    poses: Vec<Vector<N>>,
    mut reasons: Vec<String>,
    halvings: usize,
    next: Option<(f64, LoopCheck)>,
) -> Tuning<N> {
    let observer = EsoGains::from_gammas(GAMMA, epsilon).expect("checked in the search");
    let sampling = Sampling::exact(&observer, period).expect("checked in the search");
    reasons.push(format!(
        "friction model: b and Fc of the URDF per joint, tanh width {} rad/s; M⁻¹B reaches {} 1/s (joint {}), \
         M⁻¹B T = {}",
        Num(friction.width),
        sig(fastest.0),
        fastest.1 + 1,
        sig(fastest.0 * period)
    ));
    let why_smallest = match &next {
        Some((smaller, failed)) => format!(
            "ε = {} fails it (ρ = {} > {}, {:?} law, pose {}, plant damping ×{})",
            Num(*smaller),
            sig(failed.worst.radius),
            sig(failed.bound),
            failed.worst.law,
            failed.worst.pose + 1,
            failed.worst.damping_scale
        ),
        None => format!("the smallest tried (below it the poles pass the {} s sample rate)", Num(period)),
    };
    reasons.push(format!(
        "observer γ = (8, 28, 7) (the paper's), ε = {}: the fastest observer of the ladder 0.01 … 0.001 whose \
         sampled loop passes the check; {why_smallest}. A faster observer follows the friction the model \
         misses (the URDF's ±10 %) more closely",
        Num(epsilon)
    ));
    reasons.push(format!(
        "observer step: exact (the error poles e^{{λT}} of eq. 5 at T = {} s), stable for any ε; forward Euler \
         would need T < {} s at this ε",
        Num(period),
        sig(observer.euler_step_limit())
    ));
    if halvings > 0 {
        reasons.push(format!(
            "sample period {} s: no ε passed the check at {} s",
            Num(period),
            Num(period * (1u64 << halvings) as f64)
        ));
    }
    reasons.push(format!(
        "check: the sampled loop linearised with the plant's damping at {} poses, 3 laws, damping ×(1, 0.9, 1.1): \
         largest spectral radius {} ({:?} law, pose {}, damping ×{}) ≤ {} = exp(−½ σ T), σ = {} 1/s the slowest \
         design rate; its slowest mode decays at {} of σ",
        poses.len(),
        sig(check.worst.radius),
        check.worst.law,
        check.worst.pose + 1,
        check.worst.damping_scale,
        sig(check.bound),
        sig(check.slowest_design_rate),
        percent(check.margin(period))
    ));
    Tuning { tracking, epsilon, observer, sampling, friction, fastest_damping: fastest, poses, check, reasons }
}

/// Six significant digits, for a person.
fn sig(x: f64) -> String {
    format!("{}", Num(format!("{x:.6e}").parse().unwrap_or(x)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::arm2::TwoLinkArm;

    #[test]
    fn a_damped_arm_gets_the_fastest_observer_that_passes_and_says_why() {
        let arm = TwoLinkArm::PAPER;
        let ranges: JointRanges<2> = [Some((-2.0, 2.0)), Some((-2.5, 2.5))];
        let friction = NominalFriction::new(Vector::<2>::new(5.0, 2.0), Vector::<2>::new(1.0, 0.5), 1e-3).unwrap();
        let tuning = choose(&arm, &ranges, &friction, Some(&Vector::<2>::new(150.0, 150.0)), 1e-3).unwrap();
        assert!(tuning.check.passes() && tuning.check.cases == 3 * 5 * 3, "{:?}", tuning.check);
        assert!(EPSILONS.contains(&tuning.epsilon));
        // Every smaller ε of the ladder either fails or is not tried because a larger one failed.
        let k = EPSILONS.iter().position(|&e| e == tuning.epsilon).unwrap();
        if k + 1 < EPSILONS.len() {
            assert!(tuning.reasons.iter().any(|r| r.contains("fails it")), "{:#?}", tuning.reasons);
        }
        assert_eq!(tuning.poses.len(), 5);
        assert_eq!(tuning.poses[0], Vector::<2>::zeros());
        assert!(tuning.reasons.iter().any(|r| r.starts_with("observer step: exact")));
        let rate = tuning.fastest_damping.0;
        assert!(rate > 2.0 && rate < 100.0, "{rate}");
        // The controller it makes is the one it checked.
        let c = tuning.controller(arm, ControlLaw::Proposed, None);
        assert_eq!((c.observer, c.sampling, c.friction), (tuning.observer, tuning.sampling, tuning.friction));
    }
}
