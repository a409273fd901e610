//! The one table of the models this library serves: an FMI shell asks it for an instance by the
//! GUID (instantiation token) of the description the host loaded, the packager writes an FMU per
//! entry, and the tests find the models here. Robots from a URDF are built from the FMU's
//! resources instead (their interface is the URDF's).

use super::entry::{boxed, ModelEntry};
use super::robot::{self, RobotClosedLoop, RobotController, RobotPlant, RobotSpec, Role};
use super::{closed_loop, controller, pass_through, plant};
use crate::fmu::instance::{Component, Host};
use std::path::Path;

/// Every model of this library with a fixed interface.
pub static MODELS: [&ModelEntry; 4] = [&controller::ENTRY, &plant::ENTRY, &closed_loop::ENTRY, &pass_through::ENTRY];

/// The model with this identifier.
pub fn model(identifier: &str) -> Option<&'static ModelEntry> {
    MODELS.iter().copied().find(|m| (m.description)().model_identifier == identifier)
}

/// An instance for `host` of the model whose description has this GUID, or why there is none.
/// `resources` is the FMU's unpacked `resources/` folder, if the host gave one (a robot's FMUs
/// keep their arm there).
pub fn instantiate(guid: &str, resources: Option<&Path>, host: Host) -> Result<Component, String> {
    if let Some(entry) = MODELS.iter().find(|m| (m.description)().guid == guid) {
        return (entry.instantiate)(host);
    }
    match resources.filter(|r| r.join(robot::SETTINGS_RESOURCE).is_file()) {
        Some(resources) => robot_instance(guid, resources, host),
        None => {
            let known: Vec<String> = MODELS
                .iter()
                .map(|m| (m.description)())
                .map(|d| format!("{}'s {}", d.model_identifier, d.guid))
                .collect();
            Err(format!(
                "GUID {guid} is none of {}, and the resources hold no robot ({}): the model description does not \
                 belong to this binary",
                known.join(", "),
                resources.map_or("none given".to_string(), |r| r.display().to_string())
            ))
        }
    }
}

/// A robot FMU's instance: its interface rebuilt from the URDF in its resources, which must
/// give the GUID the host loaded.
fn robot_instance(guid: &str, resources: &Path, host: Host) -> Result<Component, String> {
    let spec = RobotSpec::from_resources(resources)?;
    // The GUID is checked before an interface is kept for the process.
    let Some(role) = Role::ALL.into_iter().find(|&role| robot::describe(role, &spec).guid == guid) else {
        return Err(format!(
            "GUID {guid} is none of {}'s, {}'s and {}'s, as built from the URDF in {}: the model description and \
             its resources do not belong together",
            spec.model_identifier(Role::Controller),
            spec.model_identifier(Role::Plant),
            spec.model_identifier(Role::ClosedLoop),
            resources.display()
        ));
    };
    let interface = robot::interface(role, &spec);
    let (d, arm) = (&interface.description, &interface.spec.robot);
    macro_rules! dispatch {
        ($($n:literal)*) => {
            match (role, arm.joints.len()) {
                $((Role::Controller, $n) => boxed::<RobotController<$n>>(host, d, arm),
                  (Role::Plant, $n) => boxed::<RobotPlant<$n>>(host, d, arm),
                  (Role::ClosedLoop, $n) => boxed::<RobotClosedLoop<$n>>(host, d, (arm, arm)),)*
                (_, n) => Err(format!("robot FMUs have 1 to {} joints, this one {n}", robot::MAX_JOINTS)),
            }
        };
    }
    robot::joint_counts!(dispatch)
}
