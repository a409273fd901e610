//! What the packager chooses for a robot's controller (docs/equations.md §14, §16), from the
//! chain alone: `core::tuning::choose` on the URDF's chain, friction and effort limits at the
//! default sample period. A pure function of the URDF, so that the packager, which writes the
//! description, and the instance, which rebuilds it to check the GUID, choose the same: the ε
//! and sample period are the controller's start values; the reasons and the check are what the
//! packager prints and writes into the documentation.

use crate::core::control::{ControlLaw, Controller, Sampling, TrackingGains};
use crate::core::eso::EsoGains;
use crate::core::friction::{NominalFriction, DEFAULT_WIDTH};
use crate::core::num::Num;
use crate::core::stability::{check_loop, LoopCheck};
use crate::core::tuning::{self, JointRanges};
use crate::core::Vector;
use crate::urdf::{Robot, MAX_JOINTS};

/// The controllers' default sample period (and the plant's largest substep), in s.
pub const DEFAULT_SAMPLE_PERIOD: f64 = 1e-3;

/// The paper's ε, for a chain on which no ε of the ladder passes the check.
pub const PAPER_EPSILON: f64 = 0.01;

/// The choice for one chain.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotTuning {
    pub epsilon: f64,
    pub sample_period: f64,
    /// The sampled-loop check of the choice (§13); None where the chain's M(q) is not positive
    /// definite at a pose of its range.
    pub check: Option<LoopSummary>,
    /// One line per choice: what, and why.
    pub reasons: Vec<String>,
    /// Whether `tuning::choose` found gains that pass the check (else the paper's ε, and why).
    pub chosen: bool,
}

/// A [`LoopCheck`] as the packager reports it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopSummary {
    /// The largest spectral radius over the poses, laws and plant damping factors.
    pub radius: f64,
    /// exp(−½ σ T), σ the slowest design rate.
    pub bound: f64,
    /// The slowest mode's decay rate as a share of σ.
    pub margin: f64,
    pub passes: bool,
}

impl LoopSummary {
    fn of(check: &LoopCheck, period: f64) -> Self {
        LoopSummary {
            radius: check.worst.radius,
            bound: check.bound,
            margin: check.margin(period),
            passes: check.passes(),
        }
    }
}

/// The choice for `robot`'s chain of N joints (`models::robot::tuning` dispatches on the count).
pub fn tune<const N: usize>(robot: &Robot) -> RobotTuning {
    let Some(chain) = robot.chain::<N>(robot.gravity) else {
        return RobotTuning::paper(format!("the arm has {} joints, not {N}", robot.joints.len()));
    };
    let friction = match NominalFriction::new(
        Vector::<N>::from_fn(|i, _| robot.joints[i].damping),
        Vector::<N>::from_fn(|i, _| robot.joints[i].friction),
        DEFAULT_WIDTH,
    ) {
        Ok(f) => f,
        Err(why) => return RobotTuning::paper(format!("the URDF's friction: {why}")),
    };
    let effort = Vector::<N>::from_fn(|i, _| robot.joints[i].effort.filter(|e| *e > 0.0).unwrap_or(f64::INFINITY));
    let ranges: JointRanges<N> = std::array::from_fn(|i| match robot.joints[i].limits {
        Some((lo, hi)) if robot.joints[i].urdf_type != "continuous" && hi > lo => Some((lo, hi)),
        _ => None,
    });
    match tuning::choose(&chain, &ranges, &friction, Some(&effort), DEFAULT_SAMPLE_PERIOD) {
        Ok(t) => RobotTuning {
            epsilon: t.epsilon,
            sample_period: t.sampling.period,
            check: Some(LoopSummary::of(&t.check, t.sampling.period)),
            reasons: t.reasons,
            chosen: true,
        },
        Err(why) => {
            // Checked all the same, so that the documentation states how far it fails.
            let mut fallback = RobotTuning::paper(why);
            let observer = EsoGains::from_gammas(tuning::GAMMA, PAPER_EPSILON).expect("the paper's gains are Hurwitz");
            if let Ok(sampling) = Sampling::exact(&observer, DEFAULT_SAMPLE_PERIOD) {
                let controller = Controller {
                    arm: chain,
                    law: ControlLaw::Proposed,
                    tracking: TrackingGains { kp: 500.0, kv: 200.0 },
                    observer,
                    filter_time_constant: 0.0,
                    torque_limit: None,
                    friction,
                    sampling,
                };
                fallback.check = check_loop(&controller, &tuning::poses(&ranges), &tuning::DAMPING_SCALES)
                    .map(|c| LoopSummary::of(&c, DEFAULT_SAMPLE_PERIOD));
            }
            fallback
        }
    }
}

impl RobotTuning {
    /// The paper's observer with the exact step, where `tuning::choose` found nothing (`why`).
    pub fn paper(why: String) -> Self {
        RobotTuning {
            epsilon: PAPER_EPSILON,
            sample_period: DEFAULT_SAMPLE_PERIOD,
            check: None,
            reasons: vec![format!(
                "no gains of the ladder pass the sampled-loop check ({why}): the paper's observer, ε = {PAPER_EPSILON}, \
                 with the exact step, at {} s; override epsilon and sample_period to tune it",
                Num(DEFAULT_SAMPLE_PERIOD)
            )],
            chosen: false,
        }
    }

    /// A chain of a joint count no robot FMU has.
    pub fn unsupported(joints: usize) -> Self {
        RobotTuning::paper(format!("{joints} joints: robot FMUs have 1 to {MAX_JOINTS}"))
    }

    /// The check in one line, as the packager prints it (a failing one is a warning, and the
    /// chain is packaged all the same: docs/equations.md §16).
    pub fn check_line(&self) -> String {
        match &self.check {
            Some(c) => format!(
                "{}: sampled closed loop at {} s: spectral radius {:.6} {} bound {:.6}, margin {:.0} % (the slowest \
                 mode's decay rate over the slowest design rate)",
                if c.passes { "check" } else { "warning: check FAILS" },
                Num(self.sample_period),
                c.radius,
                if c.passes { "≤" } else { ">" },
                c.bound,
                100.0 * c.margin
            ),
            None => "warning: check not run: M(q) of the chain is not positive definite at a pose of its range".into(),
        }
    }
}
