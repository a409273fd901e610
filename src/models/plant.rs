//! The ArmPlant FMU: the paper's 2-DOF arm with friction, disturbance and the two fault profiles,
//! integrated by RK4 substeps between communication points with the torque held.

use crate::fmu::codec::{StateReader, StateWriter};
use super::{pair, torque_limit, two_link_arm};
use crate::fmu::model::{Exchange, Model, StepRefusal, StepWarning};
use crate::core::arm2::TwoLinkArm;
use crate::core::plant::{ArmState, Plant, PlantError};
use crate::core::sensor::{clip, NoiseSource, PositionSensor};
use crate::core::uncertainty::{FaultTiming, PaperFault, PaperUncertainty, Uncertainty};
use crate::core::num::{Num, Nums};
use crate::core::Vector;
use crate::fmu::description::*;

pub mod variables {
    use crate::fmu::description::*;
    include!(concat!(env!("OUT_DIR"), "/ArmPlant_variables.rs"));
}
use variables::{boolean, integer, real, Store};

/// Largest RK4 substep. Chosen by measurement (examples/integrator_study.rs, bench/RESULTS.md):
/// one RK4 step per 1 ms keeps the case-2 closed loop within 1e-12 rad of an 800-substep
/// reference, far below the 1e-9 rad target, at a tenth of the cost of ten substeps; longer
/// communication steps are split into 1 ms substeps.
pub const MAX_SUBSTEP: f64 = 1e-3;

/// The work one fmi2DoStep may do: a longer step is discarded (fmi2Discard names the limit)
/// rather than keeping the host waiting for minutes.
pub const MAX_SUBSTEPS_PER_CALL: u32 = 1_000_000;
pub const MAX_STEP: f64 = MAX_SUBSTEPS_PER_CALL as f64 * MAX_SUBSTEP;

type PaperPlant = Plant<2, TwoLinkArm, PaperUncertainty>;

/// What the FMU adds around the arm: its position sensor and its actuators' limits.
#[derive(Debug, Clone, PartialEq)]
struct Instruments {
    sensor: PositionSensor<2>,
    torque_limit: Option<Vector<2>>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ArmPlant {
    plant: PaperPlant,
    instruments: Instruments,
    state: ArmState<2>,
    noise: NoiseSource,
    /// The sensor's reading at the current communication point: drawn once per point.
    measured: Vector<2>,
}

fn configure(store: &Store) -> Result<(PaperPlant, Instruments), String> {
    let r = &store.real;
    let arm = two_link_arm(r, [real::M1, real::M2, real::L1, real::L2, real::R1, real::R2, real::I1, real::I2, real::G])?;
    let fault = match store.integer[integer::FAULT] {
        0 => PaperFault::None,
        1 => PaperFault::Incipient(FaultTiming { onset: pair(&store.real, real::INCIPIENT_TF), rate: pair(&store.real, real::INCIPIENT_RATE) }),
        2 => PaperFault::Abrupt {
            timing: FaultTiming { onset: pair(&store.real, real::ABRUPT_TF), rate: pair(&store.real, real::ABRUPT_RATE) },
            theta: pair(&store.real, real::ABRUPT_THETA),
        },
        other => return Err(format!("fault = {other} is not none (0), incipient (1) or abrupt (2)")),
    };
    let uncertainty = PaperUncertainty {
        friction: store.boolean[boolean::FRICTION],
        disturbance: store.boolean[boolean::DISTURBANCE],
        fault,
        fault_scale: pair(&store.real, real::FAULT_SCALE),
    };
    let torque_limit = torque_limit(store.boolean[boolean::ACTUATOR_SATURATE], pair(r, real::ACTUATOR_TAU_MAX), "actuator.tau_max")?;
    let sensor = PositionSensor { noise_std: pair(&store.real, real::SENSOR_NOISE_STD), resolution: pair(&store.real, real::SENSOR_RESOLUTION) };
    Ok((Plant { arm, uncertainty, max_substep: MAX_SUBSTEP }, Instruments { sensor, torque_limit }))
}

fn seed(store: &Store) -> u64 {
    // The Integer's bit pattern: every seed, negative ones too, is its own sequence.
    store.integer[integer::SENSOR_SEED] as u32 as u64
}

impl ArmPlant {
    fn read_sensor(&mut self) {
        self.measured = self.instruments.sensor.measure(&self.state.q, &mut self.noise);
    }

    /// Advances the arm from `time` to `time + h` with the torque input held, then reads the
    /// sensor, unless `hold_reading` (a sampled loop reads it at its ticks only).
    pub(crate) fn integrate(&mut self, store: &Store, time: f64, h: f64, hold_reading: bool) -> Result<(), StepRefusal> {
        if h > MAX_STEP {
            return Err(StepRefusal::Discard(format!(
                "step size {} s is longer than the {} s this FMU integrates in one call ({} RK4 substeps of at most {} s); \
                 take steps of at most {} s",
                Num(h), Num(MAX_STEP), MAX_SUBSTEPS_PER_CALL, Num(MAX_SUBSTEP), Num(MAX_STEP)
            )));
        }
        let command = pair(&store.real, real::TAU);
        let tau = self.instruments.torque_limit.as_ref().map_or(command, |limit| clip(&command, limit));
        match self.plant.advance(time, h, &self.state, &tau) {
            Ok(next) => {
                self.state = next;
                if !hold_reading {
                    self.read_sensor();
                }
                Ok(())
            }
            Err(PlantError::NonFinite { t }) | Err(PlantError::SingularInertia { t }) => Err(StepRefusal::Error(format!(
                "the arm's state would become non-finite at t = {} under tau = {}; it stays at t = {}",
                Num(t), Nums(tau.as_slice()), Num(time)
            ))),
        }
    }
}

impl ArmPlant {
    pub const DESCRIPTION: &'static ModelDescription = &variables::DESCRIPTION;
}

impl Model for ArmPlant {
    type Store = Store;

    fn check(store: &Store) -> Result<(), String> {
        configure(store).map(|_| ())
    }

    fn initial(store: &Store, _time: f64) -> Result<Self, String> {
        let (plant, instruments) = configure(store)?;
        let state = ArmState { q: pair(&store.real, real::Q0), qdot: pair(&store.real, real::QDOT0) };
        let mut model = ArmPlant { plant, instruments, state, noise: NoiseSource::new(seed(store)), measured: state.q };
        // The first draw belongs to t = start.
        model.read_sensor();
        Ok(model)
    }

    fn retune(&mut self, store: &Store) -> Result<(), String> {
        (self.plant, self.instruments) = configure(store)?;
        Ok(())
    }

    fn update_outputs(&self, store: &mut Store, time: f64, _: &Exchange) {
        let x = &self.state;
        // M(q) is positive definite for every checked parameter set, so ζ always exists.
        let zeta = self.plant.lumped_input(time, x).unwrap_or_else(Vector::<2>::zeros);
        let kappa = self.plant.uncertainty.fault_activation(time);
        let outputs = [(real::Q, self.measured), (real::Q_TRUE, x.q), (real::QDOT, x.qdot), (real::ZETA, zeta), (real::KAPPA, kappa)];
        for (slots, value) in outputs {
            store.real[slots[0]] = value[0];
            store.real[slots[1]] = value[1];
        }
    }

    fn do_step(&mut self, store: &Store, time: f64, h: f64, _: &Exchange) -> Result<Option<StepWarning>, StepRefusal> {
        self.integrate(store, time, h, false).map(|_| None)
    }

    fn save_state(&self, out: &mut StateWriter) {
        let x = &self.state;
        out.f64s(&[x.q[0], x.q[1], x.qdot[0], x.qdot[1], self.measured[0], self.measured[1]]);
        out.u128(self.noise.position());
    }

    fn restore_state(store: &Store, input: &mut StateReader) -> Result<Self, String> {
        let mut v = [0.0; 6];
        for x in v.iter_mut() {
            *x = input.finite("arm state")?;
        }
        let position = input.u128("noise generator position")?;
        let (plant, instruments) = configure(store)?;
        Ok(ArmPlant {
            plant,
            instruments,
            state: ArmState { q: Vector::<2>::new(v[0], v[1]), qdot: Vector::<2>::new(v[2], v[3]) },
            noise: NoiseSource::at(seed(store), position),
            measured: Vector::<2>::new(v[4], v[5]),
        })
    }
}
