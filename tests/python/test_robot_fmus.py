"""The robot FMUs of `package --urdf` (UR5, 6 joints; Panda to panda_link8, 7 joints) as an importer
sees them: validation, the interface from the URDF, the packager's refusals (tests/urdf/bad/), the
URDF pitfalls against pinocchio (tests/urdf/pitfalls/), a tampered resource, refused run-time
parameters, and the FMI 2.0 call sequence with a state round trip."""

import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from ftc.master import Slave
from packaged import FMU_DIR

ROOT = Path(__file__).resolve().parents[2]
URDF_DIR = ROOT / "tests" / "urdf"
CHAIN_TOOL = ROOT / "target" / "release" / "examples" / "chain_dynamics"
KEYS = ("ur5", "panda")


def both_fmus(arm):
    return [arm.controller, arm.plant]


@pytest.mark.parametrize("key", KEYS)
def test_fmpy_validation_reports_no_problem(robot_fmus, key):
    for fmu in both_fmus(robot_fmus[key]):
        assert validate_fmu(str(fmu)) == [], fmu.name


def urdf_joints(arm):
    """{joint name: (effort, damping)} of the URDF's movable joints (its <robot>'s own children)."""
    out = {}
    for j in ET.parse(arm.urdf_path).getroot().findall("joint"):
        if j.get("type") == "fixed":
            continue
        lim, dyn = j.find("limit"), j.find("dynamics")
        out[j.get("name")] = (float(lim.get("effort")), float(dyn.get("damping", 0)) if dyn is not None else 0.0)
    return out


@pytest.mark.parametrize("key", KEYS)
def test_the_interface_has_the_arms_joints_with_the_urdfs_limits(robot_fmus, key):
    arm = robot_fmus[key]
    model = arm.pinocchio_model()
    chain = list(model.names)[1:]
    assert len(chain) == arm.n
    joints = urdf_joints(arm)
    for fmu in both_fmus(arm):
        v = {x.name: x for x in read_model_description(str(fmu)).modelVariables}
        assert f"q[{arm.n}]" in v and f"q[{arm.n + 1}]" not in v, fmu.name
        for i, name in enumerate(chain, 1):
            assert v[f"q[{i}]"].unit == "rad" and v[f"tau[{i}]"].unit == "N.m", (fmu.name, i)
            assert name in v[f"q[{i}]"].description, (fmu.name, i, v[f"q[{i}]"].description)
            effort, damping = joints[name]
            if fmu == arm.plant:
                assert float(v[f"actuator.tau_max[{i}]"].start) == effort
                assert float(v[f"friction.viscous[{i}]"].start) == damping
                assert v[f"q_true[{i}]"].unit == "rad"
            else:
                assert float(v[f"tau_max[{i}]"].start) == effort
                for p in ("q_ref", "q_hat", "q_des", "e"):
                    assert v[f"{p}[{i}]"].unit == "rad", (p, i)
        for k in (1, 2, 3):
            assert f"gravity[{k}]" in v and f"payload.com[{k}]" in v
        assert "payload.mass" in v


def prebuilt(path: Path, command: str) -> Path:
    """A tool scripts/test.sh builds before pytest; a test never builds it, it says how."""
    if not path.is_file():
        pytest.fail(f"{path} is not built: run `{command}` (scripts/test.sh does)")
    return path


def package(urdf: Path, name: str, tip=None):
    """The release packager on a URDF (slow tier: the fast one runs no packager)."""
    for suffix in ("Controller", "Plant"):
        (FMU_DIR / f"{name}{suffix}.fmu").unlink(missing_ok=True)
    binary = prebuilt(ROOT / "target" / "release" / "package", "cargo build --release --bin package")
    cmd = [str(binary), "--urdf", str(urdf), "--name", name]
    return subprocess.run(cmd + (["--tip", tip] if tip else []), cwd=ROOT, capture_output=True, text=True)


BAD = {
    "closed_loop": ("link l2", "closed loop"),
    "floating": ("joint j2", "type floating is not supported"),
    "planar": ("joint j2", "type planar is not supported"),
    "nonpositive_mass": ("link l2", "must be finite and not negative"),
    "inertia_not_pd": ("link l2", "a negative one is no body's"),
    "missing_parent": ("joint j2", "parent link ghost"),
    "missing_child": ("joint j2", "child link phantom"),
}


@pytest.mark.slow  # runs the packager
@pytest.mark.parametrize("case", BAD)
def test_the_packager_refuses_a_bad_urdf_naming_file_element_and_why(robot_fmus, case):
    element, why = BAD[case]
    out = package(URDF_DIR / "bad" / f"{case}.urdf", "Bad")
    assert out.returncode != 0
    assert f"{case}.urdf: {element}" in out.stderr and why in out.stderr, out.stderr
    assert not (FMU_DIR / "BadController.fmu").exists() and not (FMU_DIR / "BadPlant.fmu").exists()


@pytest.mark.slow  # runs the packager
def test_the_panda_without_a_tip_is_ambiguous_and_the_packager_lists_both_fingers(robot_fmus):
    out = package(robot_fmus["panda"].urdf_path, "PandaNoTip")
    assert out.returncode != 0
    assert "panda.urdf" in out.stderr and "ambiguous" in out.stderr, out.stderr
    assert "panda_leftfinger" in out.stderr and "panda_rightfinger" in out.stderr, out.stderr
    assert not (FMU_DIR / "PandaNoTipController.fmu").exists()


@pytest.fixture(scope="module")
def chain_tool():
    return prebuilt(CHAIN_TOOL, "cargo build --release --example chain_dynamics")


PITFALLS = sorted(p.stem for p in (URDF_DIR / "pitfalls").glob("*.urdf"))


@pytest.mark.parametrize("case", PITFALLS)
def test_a_urdf_pitfall_gives_pinocchios_mass_matrix_and_bias(chain_tool, case):
    urdf = URDF_DIR / "pitfalls" / f"{case}.urdf"
    model = pinocchio.buildModelFromUrdf(str(urdf))
    data = model.createData()
    n = model.nv
    rng = np.random.default_rng(11)
    states = rng.uniform(-np.pi, np.pi, (200, 2 * n))
    states[:, n:] *= 2.0
    text = "\n".join(" ".join(f"{x:.17g}" for x in row) for row in states) + "\n"
    run = subprocess.run([str(chain_tool), str(urdf)], input=text, capture_output=True, text=True, check=True)
    got = np.array([[float(x) for x in line.split()] for line in run.stdout.splitlines()])
    assert got.shape == (200, n * n + n)
    for s, g in zip(states, got):
        q, v = pinocchio.integrate(model, pinocchio.neutral(model), s[:n]), s[n:]
        m = pinocchio.crba(model, data, q)
        m = np.triu(m) + np.triu(m, 1).T
        bias = pinocchio.nonLinearEffects(model, data, q, v)
        assert np.max(np.abs(g[: n * n].reshape(n, n) - m)) <= 1e-10 * max(np.max(np.abs(m)), 1.0), case
        assert np.max(np.abs(g[n * n :] - bias)) <= 1e-10 * max(np.max(np.abs(bias)), 1.0), case


def test_a_prismatic_joint_has_linear_units(robot_fmus):
    """PrismPlant.fmu of tests/urdf/pitfalls/prismatic.urdf (scripts/test.sh packages it beside the
    arms)."""
    fmu = FMU_DIR / "PrismPlant.fmu"
    if not fmu.exists():
        urdf = URDF_DIR / "pitfalls" / "prismatic.urdf"
        pytest.fail(f"{fmu} missing: run `cargo run --release --bin package -- --urdf {urdf} --name Prism`")
    v = {x.name: x for x in read_model_description(str(fmu)).modelVariables}
    assert (v["q[1]"].unit, v["tau[1]"].unit) == ("rad", "N.m")
    assert (v["q[2]"].unit, v["tau[2]"].unit, v["qdot[2]"].unit, v["friction.viscous[2]"].unit) == (
        "m",
        "N",
        "m/s",
        "N.s/m",
    )


@pytest.mark.parametrize("role", ["Controller", "Plant"])
def test_an_fmu_whose_urdf_was_edited_refuses_to_instantiate(robot_fmus, role, tmp_path, capfd):
    arm = robot_fmus["ur5"]
    fmu = arm.controller if role == "Controller" else arm.plant
    d = read_model_description(str(fmu))
    unzipped = Path(extract(str(fmu), unzipdir=str(tmp_path / "fmu")))
    urdf = unzipped / "resources" / "arm.urdf"
    text = urdf.read_text()
    edited = text.replace('<mass value="3.7"/>', '<mass value="4.7"/>', 1)
    assert edited != text
    urdf.write_text(edited)
    slave = FMU2Slave(
        guid=d.guid,
        unzipDirectory=str(unzipped),
        modelIdentifier=d.coSimulation.modelIdentifier,
        instanceName="tampered",
    )
    with pytest.raises(Exception, match="Failed to instantiate model"):
        slave.instantiate(loggingOn=True)
    out = capfd.readouterr()
    text = (out.out + out.err).lower()
    assert "guid" in text, text


@pytest.mark.parametrize("role", ["Controller", "Plant"])
@pytest.mark.parametrize(
    "bad",
    [("payload.mass", -100.0), ("gravity[3]", float("nan")), ("gravity[1]", float("inf"))],
    ids=["payload-100kg", "gravity-nan", "gravity-inf"],
)
def test_a_payload_or_gravity_that_breaks_the_model_is_refused(robot_fmus, role, bad, capfd):
    """fmi2SetReal answers fmi2Error with a message naming the variable (a payload of -100 kg would
    make M(q) indefinite); the instance, in the error state, takes back a state saved before and
    holds the old value (nothing was stored), and steps on."""
    arm = robot_fmus["ur5"]
    name, value = bad
    s = Slave(arm.controller if role == "Controller" else arm.plant, "refuse")
    try:
        vr = s.vrs([name])
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
        before = s.fmu.getReal(vr)[0]
        saved = s.fmu.getFMUstate()
        with pytest.raises(FMICallException) as refused:
            s.fmu.setReal(vr, [value])
        assert refused.value.status == 3  # fmi2Error
        out = capfd.readouterr().out
        assert name in out and (
            "positive definite" in out if name == "payload.mass" else "not a finite number" in out
        ), out
        s.fmu.setFMUstate(saved)
        assert s.fmu.getReal(vr)[0] == before
        s.fmu.exitInitializationMode()
        s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
        s.fmu.freeFMUstate(saved)
    finally:
        s.free()


def _steps(s, vr_in, u, vr_out, t0, k, h=1e-3):
    out = []
    for j in range(k):
        s.fmu.setReal(vr_in, u)
        s.fmu.doStep(currentCommunicationPoint=t0 + j * h, communicationStepSize=h)
        out.append(s.fmu.getReal(vr_out))
    return np.array(out)


@pytest.mark.parametrize("role", ["Controller", "Plant"])
def test_the_fmi_call_sequence_and_a_state_round_trip_continue_bit_identically(robot_fmus, role):
    arm = robot_fmus["ur5"]
    n = arm.n
    q0 = list(arm.q0)
    if role == "Plant":
        fmu, values = (
            arm.plant,
            {**{f"q0[{i}]": q for i, q in enumerate(q0, 1)}, "fault": 2, "abrupt.Tf[2]": 0.05, "abrupt.theta[2]": -8.0},
        )
        vr_in_names = [f"tau[{i}]" for i in range(1, n + 1)]
        u = [40.0, -20.0, 10.0, 2.0, -1.0, 0.5]
        vr_out_names = [f"q[{i}]" for i in range(1, n + 1)] + [f"qdot[{i}]" for i in range(1, n + 1)]
    else:
        fmu, values = arm.controller, {"reference": 2, **{f"q_ref[{i}]": q + 0.1 for i, q in enumerate(q0, 1)}}
        vr_in_names = [f"q[{i}]" for i in range(1, n + 1)]
        u = q0
        vr_out_names = [f"tau[{i}]" for i in range(1, n + 1)] + [f"zeta_hat[{i}]" for i in range(1, n + 1)]
    s = Slave(fmu, "sequence")
    try:
        vr_in, vr_out = s.vrs(vr_in_names), s.vrs(vr_out_names)
        s.fmu.setupExperiment(startTime=0.0)
        s.set(values)
        s.fmu.enterInitializationMode()
        s.fmu.setReal(vr_in, u)
        s.fmu.exitInitializationMode()
        first = _steps(s, vr_in, u, vr_out, 0.0, 100)
        state = s.fmu.getFMUstate()
        blob = s.fmu.serializeFMUstate(state)
        ahead = _steps(s, vr_in, u, vr_out, 0.1, 200)
        s.fmu.setFMUstate(state)
        again = _steps(s, vr_in, u, vr_out, 0.1, 200)
        assert np.array_equal(ahead, again)
        restored = s.fmu.deSerializeFMUstate(blob)
        s.fmu.setFMUstate(restored)
        third = _steps(s, vr_in, u, vr_out, 0.1, 200)
        assert np.array_equal(ahead, third)
        assert np.all(np.isfinite(ahead)) and not np.array_equal(ahead[0], ahead[-1])
        s.fmu.freeFMUstate(state)
        s.fmu.freeFMUstate(restored)
        # Reset: back to the instantiated state; the same experiment gives the same numbers.
        s.fmu.reset()
        s.fmu.setupExperiment(startTime=0.0)
        s.set(values)
        s.fmu.enterInitializationMode()
        s.fmu.setReal(vr_in, u)
        s.fmu.exitInitializationMode()
        assert np.array_equal(_steps(s, vr_in, u, vr_out, 0.0, 100), first)
        s.fmu.terminate()
    finally:
        s.fmu.freeInstance()
        s.remove_unzipped()
