//! What the model table holds of each model: its interface, how to make an instance, and what its
//! FMU carries. A leaf beside the models and the table: every model file declares its `ENTRY`
//! with it, and registry.rs lists them.

use crate::fmu::description::ModelDescription;
use crate::fmu::edition::FmiVersion;
use crate::fmu::instance::{Component, Host, Instance};
use crate::fmu::model::{FixedModel, Model};

/// One model: its interface, how to make an instance, and what its FMU carries.
pub struct ModelEntry {
    pub description: fn() -> &'static ModelDescription,
    pub(crate) instantiate: fn(Host) -> Result<Component, String>,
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

/// An instance of `M` as `description` describes it, for `host`, made from `resources`, boxed
/// for a shell.
pub(crate) fn boxed<M: Model>(
    host: Host,
    description: &'static ModelDescription,
    resources: M::Resources,
) -> Result<Component, String> {
    Ok(Box::new(Instance::<M>::new(host, description, resources)?))
}

fn instantiate_with<M: FixedModel>(host: Host) -> Result<Component, String> {
    boxed::<M>(host, M::description(), M::Resources::default())
}
