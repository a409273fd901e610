//! The closed loop of a controller FMU and a plant FMU as an SSP system (target/ssp/<name>.ssp's
//! SystemStructure.ssd), from the two models' descriptions and the loop's wires
//! (closed_loop::WIRES): the same wiring the closed-loop FMU has inside, between two FMUs.

use super::closed_loop::{PARTS, WIRES};
use super::{controller, plant};
use crate::fmu::description::{Causality, ModelDescription};
use crate::fmu::xml::ssp::{Component, Connection, System};

/// The paper's system.
pub const SYSTEM: &str = "ArmLoop";

/// A closed loop of a controller and a plant FMU, as one SSP system.
pub struct Loop<'d> {
    /// The system's name and the archives' (`<name>.ssp`, `<name>_<set>.ssp`).
    pub name: String,
    pub controller: &'d ModelDescription,
    pub plant: &'d ModelDescription,
    /// The joints: each wire joins this many elements.
    pub joints: usize,
    /// What the loop is (the start of the system's description).
    pub what: String,
    /// The controller presets are the paper's arm's; a robot gets the cases only.
    pub presets: bool,
}

impl Loop<'static> {
    /// The paper's: ArmLoop of ArmController and ArmPlant.
    pub fn paper() -> Loop<'static> {
        Loop {
            name: SYSTEM.into(),
            controller: &controller::DESCRIPTION,
            plant: &plant::DESCRIPTION,
            joints: 2,
            what: "The closed loop of Tran et al. (Actuators 2024, 13, 207): the observer-based fault-tolerant \
                   controller and the 2-DOF arm"
                .into(),
            presets: true,
        }
    }
}

impl<'d> Loop<'d> {
    /// The system: the components `controller` and `plant` (their FMUs under resources/), a
    /// connector for every element a wire joins (a part's inputs first, then its outputs) and for
    /// the controller's q_des (to record the tracking error), a connection per element of each
    /// wire, the controller's default experiment. Nothing is bound.
    pub fn system(&self) -> System<'d> {
        let models = [self.controller, self.plant];
        let scalars = |p: usize, variable: &str| -> Vec<String> {
            let d = models[p];
            let v = d.variable_named(variable).expect("the loop's wires join variables of its parts");
            assert_eq!(v.scalars.len(), self.joints, "{}.{variable} has an element per joint", PARTS[p]);
            d.scalars[v.scalars.clone()].iter().map(|s| s.name.clone()).collect()
        };
        let connectors = |p: usize, extra: &[&str]| -> Vec<String> {
            let inputs = WIRES.iter().filter(|w| w.to == p).map(|w| w.input);
            let outputs = WIRES.iter().filter(|w| w.from == p).map(|w| w.output);
            inputs.chain(outputs).chain(extra.iter().copied()).flat_map(|variable| scalars(p, variable)).collect()
        };
        let mut connections = Vec::new();
        for k in 0..self.joints {
            for w in &WIRES {
                let (from, to) = (&scalars(w.from, w.output)[k], &scalars(w.to, w.input)[k]);
                connections.push(Connection { from: (PARTS[w.from], from.clone()), to: (PARTS[w.to], to.clone()) });
            }
        }
        let component = |p: usize, extra: &[&str]| {
            let d = models[p];
            debug_assert!(extra.iter().all(|e| d
                .variable_named(e)
                .is_some_and(|v| { d.scalars[v.scalars.start].causality == Causality::Output })));
            Component {
                name: PARTS[p],
                model: d,
                source: format!("resources/{}.fmu", d.model_identifier),
                connectors: connectors(p, extra),
                bindings: Vec::new(),
            }
        };
        System {
            name: self.name.clone(),
            description: format!(
                "{}. Parameter sets under resources/, names component-qualified, to be applied by the master (not \
                 bound; {}_<set>.ssp binds one): at every communication point the plant's q feeds the controller, \
                 whose torque tau (direct feedthrough from q) feeds the plant",
                self.what, self.name
            ),
            components: vec![component(0, &["q_des"]), component(1, &[])],
            connections,
            step: self.controller.experiment.step,
            stop: self.controller.experiment.stop,
        }
    }
}
