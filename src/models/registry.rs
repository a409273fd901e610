//! The one list of the models this library serves: an FMI shell asks it for an instance by the
//! GUID (instantiation token) of the description the host loaded.

use super::closed_loop::ArmClosedLoop;
use super::controller::ArmController;
use super::pass_through::PassThrough;
use super::plant::ArmPlant;
use crate::fmu::instance::{Dialect, Instance, Slave};
use crate::fmu::logger::Logger;
use crate::fmu::model::Model;
use std::path::Path;

/// What a shell holds per instance.
pub type Component = Box<dyn Slave>;

fn boxed<M: Model>(logger: Logger, dialect: &'static Dialect, start: M::Store) -> Result<Component, String> {
    Ok(Box::new(Instance::<M>::new(logger, dialect, start)?))
}

/// An instance of the model whose description has this GUID, or why there is none. `resources`
/// is the FMU's unpacked `resources/` folder, if the host gave one (a robot's FMUs keep their
/// arm there).
pub fn instantiate(guid: &str, resources: Option<&Path>, logger: Logger, dialect: &'static Dialect) -> Result<Component, String> {
    let _ = resources;
    match guid {
        g if g == ArmController::DESCRIPTION.guid => boxed::<ArmController>(logger, dialect, Default::default()),
        g if g == ArmPlant::DESCRIPTION.guid => boxed::<ArmPlant>(logger, dialect, Default::default()),
        g if g == ArmClosedLoop::DESCRIPTION.guid => boxed::<ArmClosedLoop>(logger, dialect, Default::default()),
        g if g == PassThrough::DESCRIPTION.guid => boxed::<PassThrough>(logger, dialect, Default::default()),
        _ => Err(format!(
            "GUID {guid} is none of ArmController's {}, ArmPlant's {} or ArmClosedLoop's {}: the model description does not belong to this binary",
            ArmController::DESCRIPTION.guid,
            ArmPlant::DESCRIPTION.guid,
            ArmClosedLoop::DESCRIPTION.guid
        )),
    }
}
