//! `package --urdf FILE [--name NAME] [--base LINK] [--tip LINK] [--check]`: a robot's
//! controller, plant and closed-loop FMUs, each carrying the URDF and its settings in resources/ (the
//! instance rebuilds its interface from them) and documentation listing the chain's joints,
//! links and limits, what is held or locked at zero and the base frame's gravity, and a digest of
//! the path of the URDF it was packaged from (resources/arm.source). The same robot replaces its
//! FMUs (the same chain of the same file, edited or not, or of the same URDF text from any file:
//! another copy, a moved folder); another robot under the same name does not.

use super::documentation::Page;
use super::fmu::{self, Archive, Binary, Edition};
use super::output::Out;
use ftc_fmu::core::num::Num;
use ftc_fmu::fmu::xml::escape;
use ftc_fmu::models::robot::{self, RobotSpec, Role};
use ftc_fmu::urdf::shown;
use sha2::{Digest, Sha256};
use std::io::Read;
use std::path::{Path, PathBuf};

fn overview(role: Role, spec: &RobotSpec) -> String {
    let r = &spec.robot;
    match role {
        Role::Controller => format!(
            "The paper's extended state observer (eq. 5) and its three control laws (CTC, CTC with the traditional ESO, \
             the proposed compensator of eq. 16) for the {n}-joint arm <code>{name}</code> of <code>{file}</code>, chain \
             <code>{root}</code> to <code>{tip}</code>. The nominal model is the URDF's rigid-body model (CRBA and RNEA), \
             plus <code>payload.mass</code> at <code>payload.com</code> and the gravity vector <code>gravity</code>, so \
             that model mismatch can be studied. It tracks the external reference <code>q_ref</code>, <code>qdot_ref</code>, \
             <code>qddot_ref</code> (ramped in from the measured q over <code>ramp_time</code>); every other variable \
             works as in ArmController: a sampled controller at <code>sample_period</code>, tau feeds through from q.",
            n = r.joints.len(), name = escape(&r.name), file = escape(&spec.file), root = escape(&r.base), tip = escape(&r.tip)
        ),
        Role::Plant => format!(
            "The {n}-joint arm <code>{name}</code> of <code>{file}</code> (chain <code>{root}</code> to <code>{tip}</code>) \
             as a plant: M(q)q&#776; + C(q,q&#775;)q&#775; + G(q) + F<sub>v</sub>q&#775; + F<sub>c</sub> sign(q&#775;) = &tau;, \
             with the paper's actuator fault profiles (<code>fault</code> 1 incipient, 2 abrupt; a constant size \
             <code>incipient.theta</code> / <code>abrupt.theta</code> per joint) added to the acceleration, a payload, \
             the position sensor and the actuator limits of ArmPlant. Integrated in substeps of at most 1 ms: by RK4 \
             where the arm has no friction, by an exponential step with stick-slip (a joint at rest under a torque below \
             its Coulomb friction stays at rest) where <code>friction.viscous</code> or <code>friction.coulomb</code> is set.",
            n = r.joints.len(), name = escape(&r.name), file = escape(&spec.file), root = escape(&r.base), tip = escape(&r.tip)
        ),
        Role::ClosedLoop => format!(
            "The {controller} and the {plant} of the {n}-joint arm <code>{name}</code> of <code>{file}</code> (chain \
             <code>{root}</code> to <code>{tip}</code>) wired in one FMU, as ArmClosedLoop wires the paper's arm: at every \
             tick of <code>controller.sample_period</code> the plant's measured <code>q</code> feeds the controller and its \
             <code>tau</code> the plant, exactly as the two-FMU loop at that period, however coarse the communication step. \
             Every parameter and output of both parts is here as <code>controller.&lt;name&gt;</code> and \
             <code>plant.&lt;name&gt;</code>; the reference inputs are <code>controller.q_ref</code>, \
             <code>controller.qdot_ref</code> and <code>controller.qddot_ref</code>; the <code>monitor.*</code> outputs give \
             the run's metrics (RMSE, largest error, peak torque, torque noise, recovery time per joint) from every tick.",
            controller = spec.model_identifier(Role::Controller), plant = spec.model_identifier(Role::Plant),
            n = r.joints.len(), name = escape(&r.name), file = escape(&spec.file), root = escape(&r.base), tip = escape(&r.tip)
        ),
    }
}

/// The chain's joints with their links and limits, and what the chain leaves out, as HTML.
fn joints_section(spec: &RobotSpec) -> String {
    let r = &spec.robot;
    let mut rows = String::new();
    for (i, j) in r.joints.iter().enumerate() {
        let limits = j.limits.map_or("none".to_string(), |(lo, hi)| format!("[{}, {}]", Num(lo), Num(hi)));
        let effort = j.effort.map_or("none".to_string(), |e| Num(e).to_string());
        let a = j.joint.axis;
        rows.push_str(&format!(
            "<tr><td>{}</td><td><code>{}</code></td><td>{}</td><td><code>{}</code></td><td>({}, {}, {})</td><td>{limits}</td><td>{effort}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            i + 1, escape(&j.name), j.urdf_type, escape(&j.child_link), Num(a.x), Num(a.y), Num(a.z), Num(j.damping), Num(j.friction), Num(j.joint.link.mass)
        ));
    }
    let names =
        |list: &[String]| list.iter().map(|n| format!("<code>{}</code>", escape(n))).collect::<Vec<_>>().join(", ");
    let g = r.gravity;
    let mut frame = format!(
        "<p>The base frame is the link <code>{base}</code>'s{root}. Gravity in it: ({}, {}, {}) m/s<sup>2</sup> \
         (the URDF's (0, 0, &minus;9.81) in the root frame{turned}), the start value of <code>gravity</code>.</p>\n",
        Num(g.x),
        Num(g.y),
        Num(g.z),
        base = escape(&r.base),
        root = if r.base == r.root {
            ", the URDF's root".to_string()
        } else {
            format!(", below the URDF's root <code>{}</code>", escape(&r.root))
        },
        turned = if r.base == r.root { "" } else { ", turned into the base frame" },
    );
    if !r.held.is_empty() {
        frame.push_str(&format!(
            "<p>Held at zero (they are above the base, not part of the chain): {}. The base frame and gravity in it are \
             those of that pose; a robot that moves them elsewhere must set <code>gravity</code> to match.</p>\n",
            names(&r.held)
        ));
    }
    if !r.locked.is_empty() {
        frame.push_str(&format!(
            "<p>Locked at zero and carried rigidly by the link they hang on (beside or beyond the chain): {}.</p>\n",
            names(&r.locked)
        ));
    }
    format!(
        "<h2>Joints (chain order from the base <code>{}</code>)</h2>\n{frame}<table><tr><th>i</th><th>joint</th><th>type</th><th>moves link</th>\
         <th>axis</th><th>limits (rad or m)</th><th>effort</th><th>damping</th><th>friction</th><th>link mass (kg, rigid parts merged)</th></tr>\n{rows}</table>\n",
        escape(&r.base)
    )
}

/// The controllers' default sample period (and the plant's largest substep), in s.
const DEFAULT_SAMPLE_PERIOD: f64 = 1e-3;

/// What `--check` prints, and the packager before it writes: the chain and the reader's notes.
pub fn describe(spec: &RobotSpec) -> String {
    let r = &spec.robot;
    let g = r.gravity;
    let mut out = format!(
        "{}: robot {}, FMU name {}: chain {} to {}, {} joints: {}; gravity in the base frame ({}, {}, {}) m/s2\n",
        spec.file,
        shown(&r.name),
        spec.name,
        shown(&r.base),
        shown(&r.tip),
        r.joints.len(),
        r.joints.iter().map(|j| format!("{} ({})", shown(&j.name), j.urdf_type)).collect::<Vec<_>>().join(", "),
        Num(g.x),
        Num(g.y),
        Num(g.z)
    );
    for note in &r.notes {
        out.push_str(&format!("note: {note}\n"));
    }
    // The controllers sample at 1 ms by default. The plant integrates any damping (its exponential
    // step treats the viscous term exactly); the controller, which does not model it, may lag.
    let (rate, joint) = r.damping_rate();
    if rate * DEFAULT_SAMPLE_PERIOD > 1.0 {
        let joint = joint
            .map_or(String::new(), |j| format!(", mostly that of {} (damping {})", shown(&j.name), Num(j.damping)));
        out.push_str(&format!(
            "note: the URDF damping acts faster than the 1 ms sample period: M(q)^-1 damping reaches {:.0} 1/s{joint} (a time constant of {:.2} ms); \
             the plant integrates it exactly, but the paper's controller, which does not model it, may track this arm only loosely \
             (set friction.viscous, or tune the controller)\n",
            rate, 1e3 / rate
        ));
    }
    out
}

/// The resource that says which URDF file an FMU was packaged from, so that two files of the
/// same name in different folders differ: `sha256:` and the digest of its absolute path (links
/// resolved). The digest, not the path: FMUs are handed to others, and a path names the packager's
/// user and folders. Packagers before it wrote the path itself, which is still compared.
pub const SOURCE_RESOURCE: &str = "arm.source";

/// The URDF file a robot's FMUs are packaged from.
pub struct Source(PathBuf);

impl Source {
    pub fn of(urdf: &Path) -> Result<Source, String> {
        urdf.canonicalize().map(Source).map_err(|e| format!("cannot resolve the path of {}: {e}", urdf.display()))
    }

    /// What the FMUs record of it (SOURCE_RESOURCE).
    fn recorded(&self) -> Vec<u8> {
        let digest = Sha256::digest(self.path_bytes());
        let hex: String = digest.iter().map(|b| format!("{b:02x}")).collect();
        format!("sha256:{hex}").into_bytes()
    }

    fn path_bytes(&self) -> &[u8] {
        self.0.as_os_str().as_encoded_bytes()
    }

    /// Whether an FMU recording `old` came from this file (`old` from this packager or an earlier one).
    fn is(&self, old: &[u8]) -> bool {
        old == self.recorded().as_slice() || old == self.path_bytes()
    }
}

/// What a robot FMU holds of the robot it was packaged from.
struct Packaged {
    /// The name, file, base and tip of its arm.ini.
    settings: [String; 4],
    /// What it recorded of the URDF's path (SOURCE_RESOURCE: the digest, or the path from earlier
    /// packagers), if the packager that wrote it recorded one.
    source: Option<Vec<u8>>,
    /// Its resources/arm.urdf.
    urdf: Option<Vec<u8>>,
}

/// What the FMU `file` holds of its robot; `None` for an FMU of the paper's, or a file that is no
/// FMU this packager can read.
fn packaged(file: std::fs::File) -> Option<Packaged> {
    let mut zip = zip::ZipArchive::new(file).ok()?;
    let mut read = |name: &str, at_most: u64| {
        let entry = zip.by_name(&format!("resources/{name}")).ok()?;
        let mut bytes = Vec::new();
        entry.take(at_most).read_to_end(&mut bytes).ok()?;
        Some(bytes)
    };
    let text = String::from_utf8(read(robot::SETTINGS_RESOURCE, 1 << 20)?).ok()?;
    let (source, urdf) = (read(SOURCE_RESOURCE, 1 << 16), read(robot::URDF_RESOURCE, ftc_fmu::resources::MAX_BYTES));
    let settings = RobotSpec::settings_of(robot::SETTINGS_RESOURCE, &text).ok()?;
    Some(Packaged { settings, source, urdf })
}

/// Where each FMU of `spec` goes under the output folder, every role and edition: (folder, file name).
pub fn targets(spec: &RobotSpec) -> Vec<(&'static str, String)> {
    Role::ALL
        .iter()
        .flat_map(|&role| {
            Edition::ALL.map(|edition| (edition.folder(), format!("{}.fmu", spec.model_identifier(role))))
        })
        .collect()
}

/// Refuses to overwrite an FMU of another robot under the same name (ur5_robot.urdf,
/// ur5_gripper.urdf and ur5_joint_limited.urdf are all robot "ur5"), naming both files, and an
/// FMU of another chain. The same robot is replaced: the same chain of the same file (packaged
/// again after an edit), or of a file with the same URDF text (a copy elsewhere, a moved folder).
/// An FMU written before the packager recorded the URDF's path counts as of the same file if it
/// names a file of the same name. A link, FIFO or anything but a regular file at an FMU's name is
/// refused, never opened.
pub fn refuse_overwriting(spec: &RobotSpec, source: &Source, out: &Out) -> Result<(), String> {
    let r = &spec.robot;
    let new = source.0.display();
    for (folder, name) in targets(spec) {
        let folder = out.folder(folder)?;
        let Some(file) = folder.open(&name)? else { continue };
        let path = folder.path().join(&name);
        let Some(Packaged { settings: [_, file, base, tip], source: old, urdf }) = packaged(file) else {
            return Err(format!("{} exists and is no robot FMU this packager can read: not overwritten (delete it, or choose another name with --name)", path.display()));
        };
        let same_file = match &old {
            Some(old) => source.is(old),
            None => file == spec.file,
        };
        if !same_file && urdf.as_deref() != Some(spec.urdf.as_bytes()) {
            let old = match old {
                Some(old) if !old.starts_with(b"sha256:") => String::from_utf8_lossy(&old).into_owned(),
                Some(_) if file == spec.file => format!("another file named {} (in another folder)", shown(&file)),
                _ => shown(&file),
            };
            return Err(format!(
                "{} was packaged from {old}; {new} is another URDF file with other text, for the same FMU name {}: not overwritten (the same URDF text from any file would replace it; choose another name with --name NAME, or delete it)",
                path.display(), spec.name
            ));
        }
        if (base.as_str(), tip.as_str()) != (r.base.as_str(), r.tip.as_str()) {
            return Err(format!(
                "{} holds the chain {} to {} of {new}; the chain {} to {} would overwrite it: choose another name with --name, or delete it",
                path.display(), shown(&base), shown(&tip), shown(&r.base), shown(&r.tip)
            ));
        }
    }
    Ok(())
}

/// The robot's controller and plant FMUs as one SSP system, `<NAME>Loop`.
pub fn system(spec: &RobotSpec) -> super::ssp::Loop<'static> {
    let r = &spec.robot;
    super::ssp::Loop {
        name: format!("{}Loop", spec.name),
        controller: &robot::interface(Role::Controller, spec).description,
        plant: &robot::interface(Role::Plant, spec).description,
        joints: r.joints.len(),
        what: format!(
            "The closed loop of the observer-based fault-tolerant controller of Tran et al. (Actuators 2024, 13, 207) \
             and the {}-joint arm {} ({}, chain {} to {})",
            r.joints.len(),
            r.name,
            spec.file,
            r.base,
            r.tip
        ),
        presets: false,
    }
}

/// The robot's three FMUs in every edition, in the order of [`targets`].
pub fn fmus(
    spec: &RobotSpec,
    source: &Source,
    binaries: &[Binary],
    platforms: &[String],
) -> Result<Vec<Archive>, Box<dyn std::error::Error>> {
    let resources = vec![
        (robot::URDF_RESOURCE.to_string(), spec.urdf.clone().into_bytes()),
        (robot::SETTINGS_RESOURCE.to_string(), spec.settings().into_bytes()),
        (SOURCE_RESOURCE.to_string(), source.recorded()),
    ];
    let mut archives = Vec::new();
    for role in Role::ALL {
        let interface = robot::interface(role, spec);
        let overview = overview(role, spec);
        let page = Page { overview: &overview, sections: joints_section(spec), platforms };
        for edition in Edition::ALL {
            let d = &interface.description;
            let bytes = fmu::archive(edition, d, &page, binaries, &resources)?;
            archives.push(Archive { folder: edition.folder().into(), name: fmu::file_name(d), bytes });
        }
    }
    Ok(archives)
}
