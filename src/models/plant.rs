//! The ArmPlant FMU: the paper's 2-DOF arm with friction, disturbance and the two fault profiles,
//! integrated by RK4 substeps between communication points with the torque held.

use super::{Model, StepRefusal};
use crate::core::arm2::TwoLinkArm;
use crate::core::plant::{ArmState, Plant, PlantError};
use crate::core::uncertainty::{FaultTiming, PaperFault, PaperUncertainty, Uncertainty};
use crate::core::Vector;
use crate::models::description::*;

pub mod variables {
    use crate::models::description::*;
    include!(concat!(env!("OUT_DIR"), "/ArmPlant_variables.rs"));
}
use variables::{boolean, integer, real, Store};

/// Largest RK4 substep. Chosen by measurement (examples/integrator_study.rs, bench/RESULTS.md):
/// one RK4 step per 1 ms keeps the case-2 closed loop within 1e-12 rad of an 800-substep
/// reference, far below the 1e-9 rad target, at a tenth of the cost of ten substeps; longer
/// communication steps are split into 1 ms substeps.
pub const MAX_SUBSTEP: f64 = 1e-3;

type PaperPlant = Plant<2, TwoLinkArm, PaperUncertainty>;

#[derive(Debug, Clone, PartialEq)]
pub struct ArmPlant {
    plant: PaperPlant,
    state: ArmState<2>,
}

fn pair(store: &Store, slots: [usize; 2]) -> Vector<2> {
    Vector::<2>::new(store.real[slots[0]], store.real[slots[1]])
}

fn configure(store: &Store) -> Result<PaperPlant, String> {
    let r = &store.real;
    let arm = TwoLinkArm {
        m1: r[real::M1], m2: r[real::M2], l1: r[real::L1], l2: r[real::L2], r1: r[real::R1],
        r2: r[real::R2], i1: r[real::I1], i2: r[real::I2], g: r[real::G],
    };
    arm.check()?;
    let fault = match store.integer[integer::FAULT] {
        0 => PaperFault::None,
        1 => PaperFault::Incipient(FaultTiming { onset: pair(store, real::INCIPIENT_TF), rate: pair(store, real::INCIPIENT_RATE) }),
        2 => PaperFault::Abrupt {
            timing: FaultTiming { onset: pair(store, real::ABRUPT_TF), rate: pair(store, real::ABRUPT_RATE) },
            theta: pair(store, real::ABRUPT_THETA),
        },
        other => return Err(format!("fault = {other} is not none (0), incipient (1) or abrupt (2)")),
    };
    let uncertainty = PaperUncertainty {
        friction: store.boolean[boolean::FRICTION],
        disturbance: store.boolean[boolean::DISTURBANCE],
        fault,
        fault_scale: pair(store, real::FAULT_SCALE),
    };
    Ok(Plant { arm, uncertainty, max_substep: MAX_SUBSTEP })
}

impl Model for ArmPlant {
    type Store = Store;
    const DESCRIPTION: &'static ModelDescription = &variables::DESCRIPTION;
    const STATE_LEN: usize = 4;

    fn check(store: &Store) -> Result<(), String> {
        configure(store).map(|_| ())
    }

    fn initial(store: &Store, _time: f64) -> Self {
        let plant = configure(store).expect("the FMI layer only passes checked values");
        ArmPlant { plant, state: ArmState { q: pair(store, real::Q0), qdot: pair(store, real::QDOT0) } }
    }

    fn retune(&mut self, store: &Store) {
        self.plant = configure(store).expect("the FMI layer only passes checked values");
    }

    fn update_outputs(&self, store: &mut Store, time: f64) {
        let x = &self.state;
        // M(q) is positive definite for every checked parameter set, so ζ always exists.
        let zeta = self.plant.lumped_input(time, x).unwrap_or_else(Vector::<2>::zeros);
        let kappa = self.plant.uncertainty.fault_activation(time);
        for (slots, value) in [(real::Q, x.q), (real::QDOT, x.qdot), (real::ZETA, zeta), (real::KAPPA, kappa)] {
            store.real[slots[0]] = value[0];
            store.real[slots[1]] = value[1];
        }
    }

    fn do_step(&mut self, store: &Store, time: f64, h: f64) -> Result<(), StepRefusal> {
        match self.plant.advance(time, h, &self.state, &pair(store, real::TAU)) {
            Ok(next) => {
                self.state = next;
                Ok(())
            }
            Err(PlantError::NonFinite { t }) | Err(PlantError::SingularInertia { t }) => Err(StepRefusal::Error(format!(
                "the arm's state would become non-finite at t = {t} under tau = [{}, {}]; it stays at t = {time}",
                store.real[real::TAU[0]], store.real[real::TAU[1]]
            ))),
        }
    }

    fn save_state(&self, out: &mut [f64]) {
        let x = &self.state;
        out.copy_from_slice(&[x.q[0], x.q[1], x.qdot[0], x.qdot[1]]);
    }

    fn restore_state(store: &Store, s: &[f64]) -> Result<Self, String> {
        let state = ArmState { q: Vector::<2>::new(s[0], s[1]), qdot: Vector::<2>::new(s[2], s[3]) };
        if !state.is_finite() {
            return Err("the arm state is not finite".into());
        }
        Ok(ArmPlant { plant: configure(store)?, state })
    }
}
