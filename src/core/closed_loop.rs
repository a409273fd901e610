//! The paper's digital control loop on the core alone (docs/equations.md, "How Table 2 is
//! computed"): at each sample t_k read q(t_k), compute u_k, hold it over [t_k, t_k+1),
//! advance the observer by one forward-Euler step and the plant accurately.

use super::control::{Controller, LowPass};
use super::eso::EsoState;
use super::manipulator::{Manipulator, Vector};
use super::plant::{ArmState, Plant, PlantError};
use super::trajectory::Trajectory;
use super::uncertainty::Uncertainty;

/// One sample of the loop.
#[derive(Debug, Clone, Copy)]
pub struct Sample<const N: usize> {
    pub t: f64,
    pub plant: ArmState<N>,
    pub reference: Vector<N>,
    pub eso: EsoState<N>,
    pub torque: Vector<N>,
}

/// Runs `steps` samples of period `h` from t = 0, calling `on_sample` at each t_k (k = 0..=steps).
pub fn run<const N: usize, P, U, C, T>(
    plant: &Plant<N, P, U>,
    controller: &Controller<N, C>,
    trajectory: &T,
    start: ArmState<N>,
    h: f64,
    steps: usize,
    on_sample: impl FnMut(&Sample<N>),
) -> Result<(), PlantError>
where
    P: Manipulator<N>,
    U: Uncertainty<N>,
    C: Manipulator<N>,
    T: Trajectory<N>,
{
    run_from(plant, controller, trajectory, start, EsoState::start(&start.q), h, steps, on_sample)
}

/// `run` from a given observer state (a plant started in motion, its velocity known).
#[allow(clippy::too_many_arguments)] // `run`'s arguments and the observer's start
pub fn run_from<const N: usize, P, U, C, T>(
    plant: &Plant<N, P, U>,
    controller: &Controller<N, C>,
    trajectory: &T,
    start: ArmState<N>,
    observer: EsoState<N>,
    h: f64,
    steps: usize,
    mut on_sample: impl FnMut(&Sample<N>),
) -> Result<(), PlantError>
where
    P: Manipulator<N>,
    U: Uncertainty<N>,
    C: Manipulator<N>,
    T: Trajectory<N>,
{
    let mut x = start;
    let mut eso = observer;
    let mut low_pass = LowPass::start();
    // Time advances as an FMU's does, t_k+1 = t_k + h, so that a master stepping FMUs the same
    // way sees bit-identical numbers.
    let mut t = 0.0;
    for k in 0..=steps {
        let reference = trajectory.at(t);
        let command = controller.command(&eso, &x.q, &reference, &low_pass).ok_or(PlantError::SingularInertia { t })?;
        on_sample(&Sample { t, plant: x, reference: reference.position, eso, torque: command.torque });
        if k == steps {
            break;
        }
        eso = controller.observe(&eso, &x.q, &command, h);
        low_pass = low_pass.advance(&command, h, controller.filter_time_constant);
        x = plant.advance(t, h, &x, &command.torque)?;
        t += h;
    }
    Ok(())
}

/// RMSE per joint of q − xd over the samples with t ≥ `from` (the paper's Table 2 metric).
pub fn tracking_rmse<const N: usize, P, U, C, T>(
    plant: &Plant<N, P, U>,
    controller: &Controller<N, C>,
    trajectory: &T,
    h: f64,
    duration: f64,
    from: f64,
) -> Result<Vector<N>, PlantError>
where
    P: Manipulator<N>,
    U: Uncertainty<N>,
    C: Manipulator<N>,
    T: Trajectory<N>,
{
    let mut sum = Vector::<N>::zeros();
    let mut count = 0usize;
    let steps = (duration / h).round() as usize;
    let first = (from / h).round() as usize;
    let mut k = 0usize;
    let start = ArmState { q: Vector::<N>::zeros(), qdot: Vector::<N>::zeros() };
    run(plant, controller, trajectory, start, h, steps, |s| {
        if k >= first {
            let e = s.plant.q - s.reference;
            sum += e.component_mul(&e);
            count += 1;
        }
        k += 1;
    })?;
    Ok((sum / count as f64).map(f64::sqrt))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::arm2::TwoLinkArm;
    use crate::core::control::ControlLaw;
    use crate::core::trajectory::PaperTrajectory;
    use crate::core::uncertainty::{PaperFault, PaperUncertainty};

    /// Table 2 of the paper: [case][law] = (joint 1, joint 2).
    const TABLE2: [[(f64, f64); 3]; 2] = [
        [(1.19e-2, 1.01e-2), (4.12e-4, 3.97e-4), (1.59e-4, 1.66e-4)],
        [(1.47e-2, 1.67e-2), (2.41e-4, 2.99e-4), (1.12e-4, 1.20e-4)],
    ];

    #[test]
    #[allow(clippy::needless_range_loop)] // j is a joint, in three laws' results at once
    fn core_loop_reproduces_table_2() {
        let laws = [ControlLaw::Ctc, ControlLaw::CtcEso, ControlLaw::Proposed];
        for (case, fault) in [PaperFault::INCIPIENT, PaperFault::ABRUPT].into_iter().enumerate() {
            let plant = Plant { arm: TwoLinkArm::PAPER, uncertainty: PaperUncertainty::new(fault), max_substep: 1e-4 };
            let mut rmse = Vec::new();
            for (l, law) in laws.into_iter().enumerate() {
                let controller = Controller::paper(law);
                let r = tracking_rmse(&plant, &controller, &PaperTrajectory, 1e-3, 30.0, 3.0).unwrap();
                let paper = TABLE2[case][l];
                for (ours, theirs) in [(r[0], paper.0), (r[1], paper.1)] {
                    assert!(
                        (ours / theirs - 1.0).abs() <= 0.25,
                        "case {} {law:?}: {ours:e} vs paper {theirs:e}",
                        case + 1
                    );
                }
                rmse.push(r);
            }
            for j in 0..2usize {
                let [ctc, eso, proposed] = [rmse[0][j], rmse[1][j], rmse[2][j]];
                assert!(ctc > 10.0 * eso && eso > proposed);
                let ratio = eso / proposed;
                assert!((2.2..=2.9).contains(&ratio), "case {} joint {}: CTC-ESO/proposed = {ratio}", case + 1, j + 1);
            }
        }
    }
}
