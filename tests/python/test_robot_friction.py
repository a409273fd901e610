"""A robot's controller FMU knows the friction its URDF states (issue 22): tests/urdf/friction_heavy_arm.urdf
(heavy <dynamics damping friction> on every joint), packaged by scripts/test.sh, through fmpy
- the controller's model.viscous[i], model.coulomb[i], model.friction_width and
  observer_discretisation exist with the URDF's values and the packager's choice as starts, and a
  set of each is read back and used;
- the closed loop of its two FMUs tracks the survey's reference within 1e-3 with the defaults
  (the paper's controller, which models no friction, leaves more: the same run with
  model.viscous and model.coulomb set to 0 shows it);
- the plant's effort limits are on by default and the controller knows them;
- the exact observer at epsilon = 0.001 and sample_period = 1 ms is accepted (forward Euler is not
  stable there), and forward Euler at that epsilon is refused with the reason."""

from __future__ import annotations

import html
import re
import shutil
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, instantiate_fmu, read_model_description
from fmpy.fmi2 import printLogMessage

from ftc import master
from packaged import FMU_DIR
from test_host_view import Recorder

ROOT = Path(__file__).resolve().parents[2]
URDF = ROOT / "tests" / "urdf" / "friction_heavy_arm.urdf"
NAME = "FrictionHeavy"
# The URDF's <dynamics damping friction> and <limit effort> per joint (base_yaw, shoulder, extension).
DAMPING, FRICTION, EFFORT = [40.0, 15.0, 150.0], [5.0, 4.0, 10.0], [40.0, 60.0, 100.0]
TRACKS = 1e-3


def _urdf_dynamics() -> tuple[list, list, list]:
    joints = [j for j in ET.parse(URDF).getroot().findall("joint") if j.get("type") != "fixed"]
    dyn = [j.find("dynamics") for j in joints]
    return (
        [float(d.get("damping", 0)) for d in dyn],
        [float(d.get("friction", 0)) for d in dyn],
        [float(j.find("limit").get("effort")) for j in joints],
    )


@pytest.fixture(scope="module")
def fmus():
    """The FMUs scripts/test.sh packages from the test URDF (`package --urdf ... --name FrictionHeavy`)
    and the controller's documentation page, where the packager writes its choice."""
    controller, plant = FMU_DIR / f"{NAME}Controller.fmu", FMU_DIR / f"{NAME}Plant.fmu"
    if not (controller.exists() and plant.exists()):
        pytest.fail(f"not packaged: run `cargo run --release --bin package -- --urdf {URDF} --name {NAME}`")
    with zipfile.ZipFile(controller) as z:
        page = z.read("documentation/index.html").decode()
    return controller, plant, html.unescape(page)


def _starts(fmu: Path) -> dict:
    return {v.name: v.start for v in read_model_description(str(fmu)).modelVariables}


def _reference():
    """The survey's reference (ftc.survey.reference_of) for this URDF: a sine per joint about the
    middle of its limits, 0.3 rad or 0.05 m or a quarter of the range, period 4 s."""
    lower, upper = np.array([-3.0, -2.0, 0.0]), np.array([3.0, 2.0, 0.3])
    reach = np.array([0.3, 0.3, 0.05])
    centre, amplitude = 0.5 * (lower + upper), np.minimum(reach, 0.25 * (upper - lower))
    w, phase = 2 * np.pi / 4.0, np.arange(3) * 0.7

    def reference(t: float):
        return (
            centre + amplitude * (np.sin(w * t + phase) - np.sin(phase)),
            amplitude * w * np.cos(w * t + phase),
            -amplitude * w * w * np.sin(w * t + phase),
        )

    return reference


def _rmse(fmus, controller_values: dict | None = None, stop: float = 4.0) -> float:
    controller, plant = fmus[0], fmus[1]
    reference = _reference()
    q0, qdot0, _ = reference(0.0)
    plant_values = {f"q0[{i}]": q for i, q in enumerate(q0, 1)}
    plant_values.update({f"qdot0[{i}]": v for i, v in enumerate(qdot0, 1)})
    run = master.simulate(
        controller,
        plant,
        stop_time=stop,
        h=1e-3,
        joints=3,
        reference=reference,
        controller_values=controller_values or {},
        plant_values=plant_values,
        record={"plant": ["q[1]", "q[2]", "q[3]"], "controller": ["q_des[1]", "q_des[2]", "q_des[3]"]},
    )
    return float(np.max(run.tracking_rmse(1.0)))


def test_the_test_urdf_is_what_these_tests_assume():
    assert _urdf_dynamics() == (DAMPING, FRICTION, EFFORT)


def test_the_controller_has_the_urdfs_friction_and_the_packagers_choice_as_starts(fmus):
    starts = _starts(fmus[0])
    for i in range(3):
        assert float(starts[f"model.viscous[{i + 1}]"]) == DAMPING[i]
        assert float(starts[f"model.coulomb[{i + 1}]"]) == FRICTION[i]
        assert float(starts[f"tau_max[{i + 1}]"]) == EFFORT[i]
    assert float(starts["model.friction_width"]) == 1e-3
    assert int(starts["observer_discretisation"]) == 1  # exact zero-order hold, the robots' default
    assert starts["saturate"] in ("true", "1", True)
    # The packager chose epsilon from its ladder and printed why, with the sampled-loop check.
    epsilon = float(starts["epsilon"])
    assert epsilon in (0.01, 0.007, 0.005, 0.004, 0.003, 0.002, 0.0015, 0.001)
    said = fmus[2]
    assert f"ε = {epsilon:g}" in said and f"<code>epsilon</code> = {epsilon:g}" in said, said


def test_the_plants_effort_limits_are_on_by_default(fmus):
    starts = _starts(fmus[1])
    assert starts["actuator.saturate"] in ("true", "1", True)
    for i in range(3):
        assert float(starts[f"actuator.tau_max[{i + 1}]"]) == EFFORT[i]


def test_the_controller_documentation_states_the_choice_and_the_check(fmus):
    page = fmus[2]
    assert "Gains (chosen by the packager)" in page and "observer_discretisation" in page, page[:2000]
    check = re.search(r"check: sampled closed loop at [0-9.e-]+ s: spectral radius ([0-9.]+) ≤ bound ([0-9.]+)", page)
    assert check and float(check[1]) <= float(check[2]), page[-3000:]


def test_the_new_parameters_can_be_set_read_back_and_change_the_command(fmus):
    controller = str(fmus[0])
    md = read_model_description(controller)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    folder = extract(controller)
    try:

        def torque(values: dict) -> tuple[list, list]:
            fmu = instantiate_fmu(folder, md)
            try:
                fmu.setupExperiment(startTime=0.0)
                fmu.enterInitializationMode()
                reals = {k: v for k, v in values.items() if k != "observer_discretisation"}
                fmu.setReal([vr[k] for k in reals], list(reals.values()))
                if "observer_discretisation" in values:
                    fmu.setInteger([vr["observer_discretisation"]], [values["observer_discretisation"]])
                # Within the effort limits (saturate off), so that the friction terms show in tau.
                fmu.setBoolean([vr["saturate"]], [False])
                fmu.setReal([vr["q[1]"], vr["q[2]"], vr["q[3]"]], [0.0, 0.0, 0.15])
                fmu.setReal([vr["q_ref[1]"], vr["q_ref[2]"], vr["q_ref[3]"]], [0.0, 0.0, 0.15])
                fmu.setReal([vr["qdot_ref[1]"], vr["qdot_ref[2]"], vr["qdot_ref[3]"]], [0.5, 0.5, 0.05])
                fmu.exitInitializationMode()
                back = fmu.getReal([vr[k] for k in reals])
                for _ in range(20):
                    fmu.doStep(currentCommunicationPoint=fmu_time[0], communicationStepSize=1e-3)
                    fmu_time[0] += 1e-3
                return back, fmu.getReal([vr["tau[1]"], vr["tau[2]"], vr["tau[3]"]])
            finally:
                fmu_time[0] = 0.0
                fmu.terminate()
                fmu.freeInstance()

        fmu_time = [0.0]
        changed = {"model.viscous[1]": 35.0, "model.coulomb[3]": 4.0, "model.friction_width": 0.01}
        back, with_changed = torque(changed)
        assert back == list(changed.values())
        _, with_defaults = torque({})
        _, without = torque({"model.viscous[1]": 0.0, "model.coulomb[3]": 0.0})
        assert with_changed != with_defaults and without != with_defaults
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def test_a_friction_heavy_arm_tracks_within_1e_3_with_the_defaults(fmus):
    known = _rmse(fmus)
    # The paper's controller, which models none of the friction (and runs at its own defaults):
    # what a robot FMU gave before, and what this test would see without the friction model.
    paper = _rmse(
        fmus,
        {
            **{f"model.viscous[{i}]": 0.0 for i in (1, 2, 3)},
            **{f"model.coulomb[{i}]": 0.0 for i in (1, 2, 3)},
            "epsilon": 0.01,
            "observer_discretisation": 0,
        },
    )
    print(f"friction-heavy arm: RMSE {known:.3e} with the defaults, {paper:.3e} with the paper's controller")
    assert known <= TRACKS, known
    assert paper > TRACKS, paper


def test_the_exact_observer_takes_epsilon_0_001_at_1_ms_and_forward_euler_is_refused(fmus):
    exact = _rmse(fmus, {"epsilon": 0.001, "observer_discretisation": 1, "sample_period": 1e-3}, stop=2.0)
    assert np.isfinite(exact) and exact <= TRACKS, exact
    # Forward Euler at that epsilon: the set is refused, and the logger says why. The logger is
    # test_host_view's Recorder: fmpy keeps a Python logger in one process-wide slot, and one
    # freed after its test (as instantiate_fmu's would be) crashes the next instance that logs.
    recorder = Recorder()
    c = master.Slave(fmus[0], "euler-refused", logger=recorder.callbacks)
    try:
        c.fmu.setupExperiment(startTime=0.0)
        c.fmu.enterInitializationMode()
        c.set({"epsilon": 0.001})
        with pytest.raises(Exception, match="status 3"):
            c.set({"observer_discretisation": 0})
    finally:
        c.fmu.freeInstance()
        c.remove_unzipped()
        Recorder(log=printLogMessage)  # fmpy's default printer owns the slot again
    said = " ".join(message for _, _, message in recorder.messages)
    assert "forward-Euler stability limit" in said and "observer_discretisation = 1" in said, said
