//! What the model table holds of each model: its interface, how to make an instance, and what its
//! FMU carries. A leaf beside the models and the table: every model file declares its `ENTRY`
//! with it, and registry.rs lists them.

use crate::fmu::description::ModelDescription;
use crate::fmu::edition::FmiVersion;
use crate::fmu::instance::{Dialect, Instance, Slave};
use crate::fmu::logger::Logger;
use crate::fmu::model::{FixedModel, Model};

/// What a shell holds per instance.
pub type Component = Box<dyn Slave>;

/// One model: its interface, how to make an instance, and what its FMU carries.
pub struct ModelEntry {
    pub description: fn() -> &'static ModelDescription,
    pub(crate) instantiate: fn(Logger, &'static Dialect) -> Result<Component, String>,
    /// The documentation's overview, as HTML.
    pub overview: &'static str,
    /// Files the FMU carries under resources/ (name, bytes).
    pub resources: fn() -> Vec<(String, Vec<u8>)>,
    pub versions: &'static [FmiVersion],
    /// The folder under target/fmu (and target/fmu3) the packager writes it to; "" for the top.
    pub folder: &'static str,
}

impl ModelEntry {
    /// The entry of a model with a fixed interface, written for both FMI versions, without
    /// resources.
    pub const fn of<M: FixedModel>(overview: &'static str) -> ModelEntry {
        ModelEntry {
            description: M::description,
            instantiate: instantiate_with::<M>,
            overview,
            resources: Vec::new,
            versions: &[FmiVersion::Fmi2, FmiVersion::Fmi3],
            folder: "",
        }
    }
}

/// An instance of `M` as `description` describes it, made from `resources`, boxed for a shell.
pub(crate) fn boxed<M: Model>(
    logger: Logger,
    dialect: &'static Dialect,
    description: &'static ModelDescription,
    resources: M::Resources,
) -> Result<Component, String> {
    Ok(Box::new(Instance::<M>::new(logger, dialect, description, resources)?))
}

fn instantiate_with<M: FixedModel>(logger: Logger, dialect: &'static Dialect) -> Result<Component, String> {
    boxed::<M>(logger, dialect, M::description(), M::Resources::default())
}
