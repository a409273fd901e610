//! URDF files and robot FMU resources as users and attackers hand them over, one by one (issue
//! 17): each hostile input is refused with the file, the element and why, in bounded time and
//! memory; awkward names round-trip through arm.ini into a working instance (in every FMI
//! version); a chain may start at any link (--base) and run up to 12 joints.

use crate::host::extremes::{returns_within, LIVENESS};
use crate::host::models::Model;
use crate::host::{longest_step, Host, Pair, Version, DISCARD, OK};
use ftc_fmu::core::manipulator::{Manipulator, Vector};
use ftc_fmu::models::robot::{self, RobotSpec, Role};
use ftc_fmu::urdf::{self, Ends};
use nalgebra::{Rotation3, Vector3};
use std::path::{Path, PathBuf};
use std::time::Instant;

const ARM: &str = include_str!("../urdf/three_joint_arm.urdf");

fn scratch(name: &str) -> PathBuf {
    let dir = crate::host::scratch_root().join(format!("ftc-urdf-files-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A resources folder holding `spec` as its FMUs carry it.
fn resources_of(spec: &RobotSpec, name: &str) -> PathBuf {
    let dir = scratch(name);
    std::fs::write(dir.join(robot::URDF_RESOURCE), &spec.urdf).unwrap();
    std::fs::write(dir.join(robot::SETTINGS_RESOURCE), spec.settings()).unwrap();
    dir
}

/// The plant of `spec` with the GUID of its description, instantiated with `resources`, in
/// `version`: the instance, or the refusal's message.
fn plant(spec: &RobotSpec, resources: &Path, version: Version, label: &str) -> Result<Box<dyn Host>, String> {
    Pair { version, model: Model::of_robot(spec.clone(), Role::Plant, Some(resources)) }.try_instantiate(label)
}

fn refused(text: &str, ends: Ends) -> String {
    urdf::parse("hostile.urdf", text, ends).expect_err("must be refused").to_string()
}

/// The test arm with `extra` (links and joints) added inside <robot>.
fn with(extra: &str) -> String {
    ARM.replace("</robot>", &format!("{extra}\n</robot>"))
}

/// A branch of `n` links, each 1 g, hanging by fixed joints one below the other from `parent`.
fn fixed_branch(parent: &str, n: usize) -> String {
    let mut out = String::with_capacity(n * 240);
    let mut above = parent.to_string();
    for k in 0..n {
        out.push_str(&format!(
            "<link name=\"b{k}\"><inertial><origin xyz=\"0.0001 0 0\"/><mass value=\"0.001\"/><inertia ixx=\"1e-9\" ixy=\"0\" ixz=\"0\" iyy=\"1e-9\" iyz=\"0\" izz=\"1e-9\"/></inertial></link>\
             <joint name=\"f{k}\" type=\"fixed\"><parent link=\"{above}\"/><child link=\"b{k}\"/><origin xyz=\"0.0001 0 0\"/></joint>\n"
        ));
        above = format!("b{k}");
    }
    out
}

/// `n` links fixed directly on `parent`.
fn fixed_fan(parent: &str, n: usize) -> String {
    (0..n).map(|k| format!("<link name=\"s{k}\"/><joint name=\"g{k}\" type=\"fixed\"><parent link=\"{parent}\"/><child link=\"s{k}\"/></joint>\n")).collect()
}

#[test]
fn a_20000_link_fixed_branch_instantiates_on_a_small_stack_and_rides_on_its_link() {
    // The branch hangs on the forearm, which moves: its 20 kg are the forearm's.
    let text = with(&fixed_branch("forearm", 20_000));
    let spec = RobotSpec::new("deep.urdf", &text, Some("Deep"), None).unwrap();
    assert_eq!(spec.robot.tip, "forearm");
    let forearm = spec.robot.joints[2].joint.link.mass;
    assert!((forearm - (0.8 + 0.2 + 20.0)).abs() < 1e-9, "{forearm}");
    let resources = resources_of(&spec, "deep");
    for version in Version::ALL {
        let (spec, resources) = (spec.clone(), resources.clone());
        // What a host's worker thread may offer: far less than a recursive walk of 20 000 links
        // needs.
        let on_small_stack = std::thread::Builder::new()
            .stack_size(256 * 1024)
            .spawn(move || plant(&spec, &resources, version, "deep").map(|_| ()))
            .unwrap();
        let made = on_small_stack.join().expect("instantiation overflowed the stack");
        assert!(made.is_ok(), "{version}: {made:?}");
    }
}

/// The best of three parse times of `text`.
fn parse_time(text: &str) -> f64 {
    (0..3)
        .map(|_| {
            let t = Instant::now();
            let robot = urdf::parse("big.urdf", text, Ends::default()).unwrap();
            assert_eq!(robot.joints.len(), 3);
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn large_files_parse_in_time_linear_in_their_size() {
    // 50 000 links on the base and a 100 000-link branch took 34 s and over 120 s when every
    // link was scanned against every joint. Eight times the links must cost about eight times
    // the time (a quadratic reader: 64); a ratio from one run, not a wall-clock limit, with room
    // for a shared machine's noise.
    for (shape, make, large) in [
        ("fan on the base", fixed_fan as fn(&str, usize) -> String, 50_000),
        ("branch on the base", fixed_branch, 100_000),
    ] {
        let small = large / 8;
        let (t_small, t_large) = (parse_time(&with(&make("base", small))), parse_time(&with(&make("base", large))));
        println!("{shape}: {small} links {t_small:.3} s, {large} links {t_large:.3} s, ratio {:.2}", t_large / t_small);
        assert!(t_large / t_small < 20.0, "{shape}: 8x the links took {:.1}x the time", t_large / t_small);
    }
}

#[test]
fn a_fifo_or_a_device_as_a_resource_is_refused_at_once() {
    let spec = RobotSpec::new("three_joint_arm.urdf", ARM, Some("Hostile"), None).unwrap();
    let fifo = resources_of(&spec, "fifo");
    std::fs::remove_file(fifo.join(robot::URDF_RESOURCE)).unwrap();
    let made = std::process::Command::new("mkfifo").arg(fifo.join(robot::URDF_RESOURCE)).status().expect("mkfifo runs");
    assert!(made.success());
    let zero = resources_of(&spec, "zero");
    std::fs::remove_file(zero.join(robot::URDF_RESOURCE)).unwrap();
    std::os::unix::fs::symlink("/dev/zero", zero.join(robot::URDF_RESOURCE)).unwrap();
    for (dir, kind) in [(fifo, "a FIFO"), (zero, "a character device")] {
        let spec = spec.clone();
        returns_within(LIVENESS, move || {
            let e = RobotSpec::from_resources(&dir).unwrap_err();
            assert!(e.contains("arm.urdf is ") && e.contains(kind) && e.contains("only a regular file"), "{e}");
            for version in Version::ALL {
                let refusal = plant(&spec, &dir, version, "hostile").err().expect("refused");
                assert!(refusal.contains(kind), "{version}: {refusal}");
            }
        });
    }
}

#[test]
fn names_with_spaces_and_newlines_round_trip_into_an_instance() {
    // A tip link " tool" with a newline in it (raw and as a character reference), a URDF file
    // name with both: arm.ini used to trim and split them, and no instance could be made.
    for (link, written) in [(" tool\nend", " tool\nend"), (" tool\nend", " tool&#10;end"), ("tool ", "tool ")] {
        let text = ARM.replace("\"tool\"", &format!("\"{written}\""));
        let spec =
            RobotSpec::choose(" arm\n file.urdf", &text, Some("Odd"), Ends { base: None, tip: Some(link) }).unwrap();
        assert_eq!(spec.robot.tip, link);
        let dir = resources_of(&spec, "odd");
        assert_eq!(RobotSpec::from_resources(&dir).unwrap(), spec);
        for version in Version::ALL {
            let made = plant(&spec, &dir, version, "odd").map(|_| ());
            assert!(made.is_ok(), "{version}: {made:?}");
        }
    }
}

#[test]
fn the_xml_written_for_awkward_names_is_well_formed() {
    let text = ARM
        .replace("name=\"shoulder\"", "name=\"a &lt;&amp;&quot;'&gt; b&#10;c\"")
        .replace("\"forearm\"", "\" fore&#9;arm\"");
    let spec = RobotSpec::new("odd <&\"'>.urdf", &text, Some("Odd"), None).unwrap();
    assert_eq!(spec.robot.joints[1].name, "a <&\"'> b\nc");
    use ftc_fmu::fmu::edition::Flavour;
    use ftc_fmu::fmu::xml::fmi3;
    // FMI 2.0 (no flavour), FMI 3.0 in both flavours.
    let editions = [None, Some(Flavour::Arrays), Some(Flavour::Scalars)];
    for (role, edition) in Role::ALL.into_iter().flat_map(|r| editions.map(|e| (r, e))) {
        let description = robot::describe(role, &spec);
        let xml = match edition {
            None => ftc_fmu::fmu::xml::fmi2::model_description(&description),
            Some(flavour) => fmi3::model_description(&description, flavour),
        };
        let mut reader = quick_xml::Reader::from_str(&xml);
        loop {
            match reader.read_event() {
                Ok(quick_xml::events::Event::Eof) => break,
                Ok(quick_xml::events::Event::Start(e) | quick_xml::events::Event::Empty(e)) => {
                    for a in e.attributes() {
                        a.expect("well-formed attribute").unescape_value().expect("well-formed value");
                    }
                }
                Ok(_) => {}
                Err(e) => {
                    panic!(
                        "{role:?}, {edition:?} (None: FMI 2.0): modelDescription.xml is not well-formed at {}: {e}",
                        reader.error_position()
                    )
                }
            }
        }
    }
}

#[test]
fn control_characters_in_names_are_refused_naming_the_element() {
    for (text, expected) in [
        (
            ARM.replace("name=\"shoulder\"", "name=\"shoul\u{1}der\""),
            "joint: the joint name \"shoul\\u{1}der\" holds the character U+0001",
        ),
        (
            ARM.replace("name=\"shoulder\"", "name=\"shoul&#1;der\""),
            "joint: the joint name \"shoul\\u{1}der\" holds the character U+0001",
        ),
        (ARM.replace("\"forearm\"", "\"fore&#27;arm\""), "the link name \"fore\\u{1b}arm\" holds the character U+001B"),
        (
            ARM.replace("name=\"three_joint_arm\"", "name=\"arm&#8;\""),
            "robot: the robot name \"arm\\u{8}\" holds the character U+0008",
        ),
        (
            ARM.replace("<!-- A small", "<!-- \u{2} A small"),
            "the file: line 2: the character U+0002 is not allowed in XML 1.0",
        ),
    ] {
        let e = refused(&text, Ends::default());
        assert!(e.starts_with("hostile.urdf: ") && e.contains(expected), "{e}");
        assert!(e.contains("XML 1.0"), "{e}");
    }
    let e = RobotSpec::new("arm\u{7f}\u{1}.urdf", ARM, None, None).unwrap_err();
    assert!(
        e.contains("the URDF file name \"arm\\u{7f}\\u{1}.urdf\" holds the character U+0001")
            && e.contains("rename the file"),
        "{e}"
    );
}

#[test]
fn an_axis_of_1e200_is_the_unit_axis() {
    // Its squared norm overflows; it used to normalise to (0, 0, 0) and every step failed.
    let plain = urdf::parse("a.urdf", ARM, Ends::default()).unwrap();
    for huge in ["0 1e200 0", "0 1e-320 0", "0 3e307 0"] {
        let robot = urdf::parse(
            "a.urdf",
            &ARM.replace("<axis xyz=\"0 1 0\"/>", &format!("<axis xyz=\"{huge}\"/>")),
            Ends::default(),
        )
        .unwrap();
        assert_eq!(robot.joints[1].joint.axis, plain.joints[1].joint.axis, "{huge}");
    }
    let e = refused(&ARM.replace("<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 0 0\"/>"), Ends::default());
    assert!(e.contains("joint shoulder: axis xyz = (0, 0, 0) has no direction"), "{e}");
    let e = refused(&ARM.replace("<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 1e400 0\"/>"), Ends::default());
    assert!(e.contains("joint shoulder: axis xyz = (0, inf, 0) must be finite"), "{e}");
}

#[test]
fn broken_files_are_refused_one_by_one_with_the_element_and_why() {
    let limit = "<limit lower=\"-2\" upper=\"2\" effort=\"30\" velocity=\"2\"/>";
    for (text, expected) in [
        ("<robot name=\"empty\"></robot>".to_string(), "robot: has no <link>"),
        ("<robot name=\"empty\"/>".to_string(), "robot: has no <link>"),
        ("<robot name=\"one\"><link name=\"base\"/></robot>".to_string(), "robot: no movable joint lies below the base base"),
        ("".to_string(), "the file: holds no element"),
        ("<sdf/>".to_string(), "the root element is <sdf>, not <robot>"),
        ("<robot><link name=\"a\"></robot>".to_string(), "not well-formed XML"),
        (ARM.replace(limit, "<limit lower=\"-2\" upper=\"2\" effort=\"-30\" velocity=\"2\"/>"), "joint shoulder: limit effort = -30 must be finite and not negative"),
        (ARM.replace(limit, "<limit lower=\"2\" upper=\"-2\" effort=\"30\" velocity=\"2\"/>"), "joint shoulder: limit lower = 2 and upper = -2 must be finite with lower <= upper"),
        (ARM.replace("name=\"extension\"", "name=\"shoulder\""), "joint shoulder: is defined twice"),
        (ARM.replace("<link name=\"tool\">", "<link name=\"forearm\">"), "link forearm: is defined twice"),
        (ARM.replace("type=\"prismatic\"", "type=\"sliding\""), "joint extension: type \"sliding\" is not a URDF joint type"),
        (ARM.replace("<mass value=\"1.5\"/>", "<mass value=\"1.5 kg\"/>"), "link upper_arm: value = \"1.5 kg\": \"kg\" is not a number"),
        (ARM.replace("<origin xyz=\"0.4 0 0\"/>", "<origin xyz=\"0.4 0 0\" xyz=\"0 0 0\"/>"), "joint extension: has the attribute xyz twice"),
        (with("<joint name=\"loop\" type=\"fixed\"><parent link=\"tool\"/><child link=\"base\"/></joint>"), "robot: every link is the child of a joint: the joints form a closed loop"),
        (with("<link name=\"island\"/>"), "robot: has 2 root links (base, island)"),
        (
            with("<link name=\"free\"/><joint name=\"free_joint\" type=\"floating\"><parent link=\"forearm\"/><child link=\"free\"/></joint>"),
            "joint free_joint: type floating is not supported on what the chain carries",
        ),
    ] {
        let e = refused(&text, Ends::default());
        assert!(e.starts_with("hostile.urdf: ") && e.contains(expected), "{expected}\n{e}");
    }
}

#[test]
fn only_what_moves_with_the_chain_is_checked() {
    // An inertia that no body has (TIAGo's antenna) on the fixed base, and in a branch off it,
    // leaves the arm alone, with a note; on a link that moves it refuses the arm.
    let antenna = "<inertial><mass value=\"1e-6\"/><inertia ixx=\"1e-8\" ixy=\"6e-8\" ixz=\"0\" iyy=\"1e-8\" iyz=\"0\" izz=\"9e-8\"/></inertial>";
    let on_base = ARM.replace("<link name=\"base\"/>", &format!("<link name=\"base\">{antenna}</link>"));
    let beside = with(&format!(
        "<link name=\"antenna\">{antenna}</link><joint name=\"antenna_joint\" type=\"fixed\"><parent link=\"base\"/><child link=\"antenna\"/></joint>"
    ));
    assert_eq!(urdf::parse("a.urdf", &on_base, Ends::default()).unwrap().joints.len(), 3);
    let robot = urdf::parse("a.urdf", &beside, Ends::default()).unwrap();
    assert!(
        robot
            .notes
            .iter()
            .any(|n| n.starts_with("not checked, since they do not move with the chain") && n.contains("antenna")),
        "{:?}",
        robot.notes
    );
    let on_arm = ARM.replace(
        "<inertial><origin xyz=\"0.1 0.005 0\" rpy=\"0 0 0\"/><mass value=\"0.8\"/>\n      <inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.006\" iyz=\"0\" izz=\"0.006\"/></inertial>",
        antenna,
    );
    let e = refused(&on_arm, Ends::default());
    assert!(e.contains("link forearm: the inertia") && e.contains("a negative one is no body's"), "{e}");
}

#[test]
fn point_masses_and_massless_inertias_are_taken_as_pinocchio_takes_them() {
    let point = ARM.replace(
        "ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.006\" iyz=\"0\" izz=\"0.006\"",
        "ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"",
    );
    let robot = urdf::parse("a.urdf", &point, Ends::default()).unwrap();
    assert!(robot.notes.iter().any(|n| n.contains("point masses") && n.contains("forearm")), "{:?}", robot.notes);
    let massless = ARM.replace("<mass value=\"1.5\"/>", "<mass value=\"0\"/>");
    let robot = urdf::parse("a.urdf", &massless, Ends::default()).unwrap();
    assert!(
        robot.notes.iter().any(|n| n.contains("rotational inertia without mass") && n.contains("upper_arm")),
        "{:?}",
        robot.notes
    );
    assert_eq!(robot.joints[1].joint.link.mass, 0.0);
}

#[test]
fn a_chain_whose_moving_links_carry_no_mass_is_refused_naming_them() {
    // Without <inertial> on the forearm and the tool, the prismatic joint moves nothing:
    // M(q) is singular.
    let bare = ARM
        .replace(
            "<inertial><origin xyz=\"0.1 0.005 0\" rpy=\"0 0 0\"/><mass value=\"0.8\"/>\n      <inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.006\" iyz=\"0\" izz=\"0.006\"/></inertial>",
            "",
        )
        .replace("<inertial><origin xyz=\"0.02 0 0\"/><mass value=\"0.2\"/>\n      <inertia ixx=\"0.0001\" ixy=\"0\" ixz=\"0\" iyy=\"0.0001\" iyz=\"0\" izz=\"0.0001\"/></inertial>", "");
    let e = refused(&bare, Ends::default());
    assert!(e.contains("robot: M(q) of the chain is singular at q = (0.000, 0.000, 0.000)"), "{e}");
    assert!(
        e.contains("the joints extension move nothing") && e.contains("the moving links forearm carry no mass"),
        "{e}"
    );
    // Not a single <inertial> on any moving link.
    let none = ARM
        .split("<inertial>")
        .map(|part| part.split_once("</inertial>").map_or(part, |(_, rest)| rest))
        .collect::<String>();
    let e = refused(&none, Ends::default());
    assert!(e.contains("the moving links turret, upper_arm, forearm carry no mass"), "{e}");
}

#[test]
fn a_chain_from_a_base_link_holds_the_joints_above_it_at_zero() {
    // The turret turned and tilted on the base: gravity in its frame is no longer −z. The chain
    // from the turret must be the full chain's last two joints with the first held at zero.
    let tilted = ARM.replace(
        "<origin xyz=\"0 0 0.1\"/><axis xyz=\"0 0 1\"/>",
        "<origin xyz=\"0 0 0.1\" rpy=\"0.3 -0.2 0.5\"/><axis xyz=\"0 0 1\"/>",
    );
    let full = urdf::parse("a.urdf", &tilted, Ends::default()).unwrap();
    let sub = urdf::parse("a.urdf", &tilted, Ends { base: Some("turret"), tip: None }).unwrap();
    assert_eq!(
        (sub.base.as_str(), sub.tip.as_str(), sub.held.as_slice()),
        ("turret", "forearm", &["base_yaw".to_string()][..])
    );
    let expected = Rotation3::from_euler_angles(0.3, -0.2, 0.5).inverse() * Vector3::new(0.0, 0.0, -9.81);
    assert!((sub.gravity - expected).norm() < 1e-12, "{:?}", sub.gravity);
    // Every FMU starts with that gravity: a user who sets nothing simulates the arm as mounted.
    let spec = RobotSpec::choose("a.urdf", &tilted, Some("Turret"), Ends { base: Some("turret"), tip: None }).unwrap();
    let gravities = [
        (Role::Controller, "gravity"),
        (Role::Plant, "gravity"),
        (Role::ClosedLoop, "controller.gravity"),
        (Role::ClosedLoop, "plant.gravity"),
    ];
    for (role, name) in gravities {
        let description = robot::describe(role, &spec);
        for k in 0..3 {
            let start = description.scalar_named(&format!("{name}[{}]", k + 1)).unwrap().start;
            assert!((start - expected[k]).abs() < 1e-12, "{role:?}: {name}[{}] starts at {start}", k + 1);
        }
    }
    let (full, sub) = (full.chain::<3>(full.gravity).unwrap(), sub.chain::<2>(sub.gravity).unwrap());
    for k in 0..50 {
        let s = k as f64;
        let (q, qd) = (
            Vector::<2>::new((0.7 * s).sin() * 2.0, 0.15 + 0.1 * (1.3 * s).cos()),
            Vector::<2>::new((0.4 * s).cos(), (2.1 * s).sin()),
        );
        let (q3, qd3) = (Vector::<3>::new(0.0, q[0], q[1]), Vector::<3>::new(0.0, qd[0], qd[1]));
        let m = full.inertia(&q3);
        assert!((m.fixed_view::<2, 2>(1, 1) - sub.inertia(&q)).abs().max() < 1e-12);
        let bias = full.bias(&q3, &qd3);
        // With joint 1 held, its velocity is zero: the rows of joints 2 and 3 are the sub-chain's.
        assert!((bias.fixed_rows::<2>(1) - sub.bias(&q, &qd)).abs().max() < 1e-12);
    }
    // A mobile base's planar joint above the base is held at zero like any other.
    let mobile = tilted.replace("<link name=\"base\"/>", "<link name=\"floor\"/><link name=\"base\"/><joint name=\"drive\" type=\"planar\"><parent link=\"floor\"/><child link=\"base\"/></joint>");
    let on_wheels = urdf::parse("a.urdf", &mobile, Ends { base: Some("base"), tip: None }).unwrap();
    assert_eq!(
        (on_wheels.root.as_str(), on_wheels.held.as_slice(), on_wheels.joints.len()),
        ("floor", &["drive".to_string()][..], 3)
    );
    let e = refused(&tilted, Ends { base: Some("forearm"), tip: Some("turret") });
    assert!(
        e.contains("tip turret: is not below the base forearm: from the root base it is reached through base_yaw"),
        "{e}"
    );
    let e = refused(&tilted, Ends { base: Some("nowhere"), tip: None });
    assert!(
        e.contains("base nowhere: is not a link of the file (it has 5 links: base, turret, upper_arm, forearm, tool)"),
        "{e}"
    );
}

/// A serial arm of `n` revolute joints about alternating axes, 0.2 m apart.
fn arm_of(n: usize) -> String {
    let mut text = String::from("<robot name=\"long\"><link name=\"l0\"/>\n");
    for k in 1..=n {
        let axis = ["0 0 1", "0 1 0", "1 0 0"][k % 3];
        text.push_str(&format!(
            "<link name=\"l{k}\"><inertial><origin xyz=\"0.1 0 0\"/><mass value=\"{}\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.02\"/></inertial></link>\
             <joint name=\"j{k}\" type=\"revolute\"><parent link=\"l{}\"/><child link=\"l{k}\"/><origin xyz=\"0.2 0 0\"/><axis xyz=\"{axis}\"/>\
             <limit lower=\"-3\" upper=\"3\" effort=\"50\" velocity=\"2\"/></joint>\n",
            2.0 - 0.1 * k as f64,
            k - 1
        ));
    }
    text + "</robot>"
}

#[test]
fn chains_of_up_to_12_joints_are_read_and_their_dynamics_hold_together() {
    let robot = urdf::parse("long.urdf", &arm_of(12), Ends::default()).unwrap();
    assert_eq!(robot.joints.len(), 12);
    let spec = RobotSpec::new("long.urdf", &arm_of(12), Some("Long"), None).unwrap();
    assert_eq!(spec.robot.joints.len(), robot::MAX_JOINTS);
    // The 12-joint chain from l1 is the 11 last joints of the whole one with j1 held at zero.
    let (whole, from_l1) = (
        robot.chain::<12>(robot.gravity).unwrap(),
        urdf::parse("long.urdf", &arm_of(12), Ends { base: Some("l1"), tip: None }).unwrap(),
    );
    let from_l1 = from_l1.chain::<11>(from_l1.gravity).unwrap();
    let q = Vector::<12>::from_fn(|i, _| if i == 0 { 0.0 } else { (0.9 * i as f64).sin() });
    let qd = Vector::<12>::from_fn(|i, _| if i == 0 { 0.0 } else { (1.7 * i as f64).cos() });
    let m = whole.inertia(&q);
    assert!(m.cholesky().is_some() && (m - m.transpose()).abs().max() == 0.0);
    let (q11, qd11) = (q.fixed_rows::<11>(1).into_owned(), qd.fixed_rows::<11>(1).into_owned());
    assert!((m.fixed_view::<11, 11>(1, 1) - from_l1.inertia(&q11)).abs().max() < 1e-12);
    assert!((whole.bias(&q, &qd).fixed_rows::<11>(1) - from_l1.bias(&q11, &qd11)).abs().max() < 1e-10);
    // Forward dynamics through M(q) undo the inverse: M q̈ + bias = τ.
    let tau = Vector::<12>::from_fn(|i, _| (i as f64 - 5.5) * 0.3);
    let qdd = whole.solve_inertia(&q, &(tau - whole.bias(&q, &qd))).unwrap();
    assert!((m * qdd + whole.bias(&q, &qd) - tau).abs().max() < 1e-9);
    let e = refused(&arm_of(13), Ends::default());
    assert!(
        e.contains("the chain from l0 to l13 has 13 movable joints")
            && e.contains("robot FMUs have 1 to 12: choose a shorter chain with --base and --tip"),
        "{e}"
    );
    assert_eq!(urdf::parse("long.urdf", &arm_of(13), Ends { base: Some("l1"), tip: None }).unwrap().joints.len(), 12);
}

/// A call's work is bounded by its cost, not by a count of substeps: the 12-joint plant takes a
/// 1000 s step (a million substeps, over a minute) as Discard naming the longest step its budget
/// pays for, far shorter than the paper arm's 1000 s; that step then succeeds.
#[test]
fn a_costly_plant_discards_a_long_step_naming_one_that_its_budget_pays_for() {
    let spec = RobotSpec::new("long.urdf", &arm_of(12), Some("Long"), None).unwrap();
    let resources = resources_of(&spec, "budget");
    for version in Version::ALL {
        let f = plant(&spec, &resources, version, "budget").unwrap();
        f.initialise();
        let saved = f.get_state();
        assert_eq!(f.step(0.0, 1000.0), DISCARD, "{version}");
        let message = f.last_message();
        let longest = longest_step(&message);
        assert!(longest > 1.0 && longest < 100.0, "{version}: {message}");
        assert!(message.contains("for this 12-joint arm"), "{version}: {message}");
        if cfg!(feature = "slow-tests") {
            // Discard means a smaller step can succeed: back at the last good state, the step it
            // names does (a few seconds).
            assert_eq!(f.set_state(saved), OK);
            assert_eq!(f.step(0.0, longest), OK, "{version}: {:?}", f.messages());
        }
        f.free_state(saved);
    }
}
