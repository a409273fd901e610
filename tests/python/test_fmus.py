"""Each FMU on its own, as an importer sees it."""

import csv
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

import arm_reference as arm
from ftc import master
from ftc.master import Slave
from packaged import CLOSED_LOOP as CLOSED_LOOP_FMU
from packaged import CONTROLLER as CONTROLLER_FMU
from packaged import PLANT as PLANT_FMU

BOTH = [CONTROLLER_FMU, PLANT_FMU, CLOSED_LOOP_FMU]


@pytest.mark.parametrize("fmu", BOTH, ids=lambda p: p.stem)
def test_fmpy_validation_reports_no_problem(fmu):
    assert validate_fmu(str(fmu)) == []


@pytest.mark.parametrize("fmu", BOTH, ids=lambda p: p.stem)
def test_fmutool_check_passes(fmu):
    fmutool = Path(sys.executable).with_name("fmutool")
    out = subprocess.run([str(fmutool), "-input", str(fmu), "-check"], capture_output=True, text=True)
    text = out.stdout + out.stderr
    assert out.returncode == 0, text
    assert "compliant with FMI-2.0" in text and "No semantic error" in text, text


@pytest.mark.parametrize("fmu", BOTH, ids=lambda p: p.stem)
def test_default_experiment_is_the_papers(fmu):
    d = read_model_description(str(fmu))
    assert (d.defaultExperiment.startTime, d.defaultExperiment.stopTime, d.defaultExperiment.stepSize) == (
        "0",
        "30",
        "0.001",
    )
    assert d.variableNamingConvention == "structured"
    assert d.coSimulation.modelIdentifier == fmu.stem


def _vars(fmu):
    return {v.name: v for v in read_model_description(str(fmu)).modelVariables}


# The interface of the foundation issue: name -> (causality, type, unit, start).
CONTROLLER = {
    **{f"q[{i}]": ("input", "Real", "rad", "0") for i in (1, 2)},
    **{f"q_ref[{i}]": ("input", "Real", "rad", "0") for i in (1, 2)},
    **{f"qdot_ref[{i}]": ("input", "Real", "rad/s", "0") for i in (1, 2)},
    **{f"qddot_ref[{i}]": ("input", "Real", "rad/s2", "0") for i in (1, 2)},
    **{f"tau[{i}]": ("output", "Real", "N.m", None) for i in (1, 2)},
    **{f"q_hat[{i}]": ("output", "Real", "rad", None) for i in (1, 2)},
    **{f"qdot_hat[{i}]": ("output", "Real", "rad/s", None) for i in (1, 2)},
    **{f"zeta_hat[{i}]": ("output", "Real", "rad/s2", None) for i in (1, 2)},
    **{f"q_des[{i}]": ("output", "Real", "rad", None) for i in (1, 2)},
    **{f"e[{i}]": ("output", "Real", "rad", None) for i in (1, 2)},
    "law": ("parameter", "Integer", None, "3"),
    "reference": ("parameter", "Integer", None, "1"),
    "observer_form": ("parameter", "Integer", None, "1"),
    "gain_form": ("parameter", "Integer", None, "1"),
    "sample_period": ("parameter", "Real", "s", "0.001"),
    "input_delay": ("parameter", "Integer", None, "0"),
    "gamma1": ("parameter", "Real", None, "8"),
    "gamma2": ("parameter", "Real", None, "28"),
    "gamma3": ("parameter", "Real", None, "7"),
    "epsilon": ("parameter", "Real", None, "0.01"),
    "kp": ("parameter", "Real", "1/s2", "500"),
    "kv": ("parameter", "Real", "1/s", "200"),
    "m1": ("parameter", "Real", "kg", "1.5"),
    "m2": ("parameter", "Real", "kg", "1.3"),
    "l1": ("parameter", "Real", "m", "1"),
    "l2": ("parameter", "Real", "m", "0.8"),
    "r1": ("parameter", "Real", "m", "0.5"),
    "r2": ("parameter", "Real", "m", "0.4"),
    "I1": ("parameter", "Real", "kg.m2", "1"),
    "I2": ("parameter", "Real", "kg.m2", "0.8"),
    "g": ("parameter", "Real", "m/s2", "9.81"),
}
PLANT = {
    **{f"tau[{i}]": ("input", "Real", "N.m", "0") for i in (1, 2)},
    **{f"q[{i}]": ("output", "Real", "rad", None) for i in (1, 2)},
    **{f"qdot[{i}]": ("output", "Real", "rad/s", None) for i in (1, 2)},
    **{f"zeta[{i}]": ("output", "Real", "rad/s2", None) for i in (1, 2)},
    **{f"kappa[{i}]": ("output", "Real", None, None) for i in (1, 2)},
    **{k: CONTROLLER[k] for k in ("m1", "m2", "l1", "l2", "r1", "r2", "I1", "I2", "g")},
    **{f"q0[{i}]": ("parameter", "Real", "rad", "0") for i in (1, 2)},
    **{f"qdot0[{i}]": ("parameter", "Real", "rad/s", "0") for i in (1, 2)},
    "friction": ("parameter", "Boolean", None, "true"),
    "disturbance": ("parameter", "Boolean", None, "true"),
    "fault": ("parameter", "Integer", None, "0"),
    "incipient.Tf[1]": ("parameter", "Real", "s", "15"),
    "incipient.Tf[2]": ("parameter", "Real", "s", "20"),
    **{f"incipient.rate[{i}]": ("parameter", "Real", "1/s", "8") for i in (1, 2)},
    **{f"abrupt.Tf[{i}]": ("parameter", "Real", "s", "10") for i in (1, 2)},
    **{f"abrupt.rate[{i}]": ("parameter", "Real", "1/s", "12") for i in (1, 2)},
    "abrupt.theta[1]": ("parameter", "Real", "rad/s2", "-8"),
    "abrupt.theta[2]": ("parameter", "Real", "rad/s2", "-9"),
    **{f"fault_scale[{i}]": ("parameter", "Real", None, "1") for i in (1, 2)},
}


@pytest.mark.parametrize(
    "fmu, contract", [(CONTROLLER_FMU, CONTROLLER), (PLANT_FMU, PLANT)], ids=["ArmController", "ArmPlant"]
)
def test_interface_is_the_contract(fmu, contract):
    variables = _vars(fmu)
    for name, (causality, type_, unit, start) in contract.items():
        v = variables[name]
        assert (v.causality, v.type, v.unit, v.start) == (causality, type_, unit, start), name
        assert v.description
    # Selectors are Integers with their range declared and their codes in the description, so
    # that every importer (libcosim, FMI.jl, ...) can set them; no Enumeration remains.
    assert not read_model_description(str(fmu)).typeDefinitions
    assert all(v.type != "Enumeration" for v in variables.values())
    codes = (
        {
            "law": (1, 3, ["1 = CTC", "2 = CTC_ESO", "3 = Proposed"]),
            "reference": (1, 2, ["1 = paper", "2 = external"]),
            "observer_form": (1, 2, ["1 = paper", "2 = bandwidth"]),
            "gain_form": (1, 2, ["1 = paper", "2 = bandwidth"]),
            "input_delay": (0, 1, ["0 = ", "1 = "]),
        }
        if fmu == CONTROLLER_FMU
        else {"fault": (0, 2, ["0 = none", "1 = incipient", "2 = abrupt"])}
    )
    for name, (lo, hi, texts) in codes.items():
        v = variables[name]
        assert (int(v.min), int(v.max)) == (lo, hi), name
        assert all(t in v.description for t in texts), (name, v.description)


def test_tau_declares_its_direct_feedthrough():
    d = read_model_description(str(CONTROLLER_FMU))
    tau1 = next(u for u in d.outputs if u.variable.name == "tau[1]")
    assert {v.name for v in tau1.dependencies} == {
        f"{n}[{i}]" for n in ("q", "q_ref", "qdot_ref", "qddot_ref") for i in (1, 2)
    }


def test_plant_alone_with_simulate_fmu_shows_the_abrupt_fault():
    r = simulate_fmu(str(PLANT_FMU), stop_time=12.0, start_values={"fault": 2}, output=["kappa[1]", "kappa[2]", "q[1]"])
    before, after = r[r["time"] < 9.99], r[-1]
    assert np.all(before["kappa[1]"] == 0.0)
    assert after["time"] == pytest.approx(12.0)
    assert after["kappa[1]"] == pytest.approx(1 - np.exp(-12 * 2.0), abs=1e-12)
    assert np.all(np.isfinite(r["q[1]"]))


def test_controller_alone_with_simulate_fmu_tracks_nothing_but_reports_the_reference():
    # The observer's forward-Euler step must stay below its stability limit (~3 ms for the
    # paper's gains), so ask for the paper's 1 ms instead of fmpy's coarser output grid.
    r = simulate_fmu(
        str(CONTROLLER_FMU), stop_time=2.0, output_interval=1e-3, output=["q_des[1]", "q_des[2]", "e[1]", "tau[1]"]
    )
    xd = np.array([arm.desired(t)[0] for t in r["time"]])
    assert np.allclose(r["q_des[1]"], xd[:, 0], atol=1e-12) and np.allclose(r["q_des[2]"], xd[:, 1], atol=1e-12)
    assert np.allclose(r["e[1]"], -xd[:, 0], atol=1e-12)  # q stays at its start value 0
    assert np.all(np.isfinite(r["tau[1]"]))


def test_tau_is_computed_from_the_q_just_set():
    """Direct feedthrough: after setting q at a communication point, tau is the proposed law
    (eq. 16) evaluated on that q and the observer state there. Until the first step, x_hat1
    follows the q set last (the first-sample rule), so the a2 (q - x_hat1) term is zero."""
    c = Slave(CONTROLLER_FMU, "controller")
    try:
        c.initialise()  # x_hat = (q(0) = 0, 0, 0)
        q = np.array([0.01, -0.02])
        c.fmu.setReal(c.vrs(["q[1]", "q[2]"]), list(q))
        tau = np.array(c.fmu.getReal(c.vrs(["tau[1]", "tau[2]"])))
        q_hat = np.array(c.fmu.getReal(c.vrs(["q_hat[1]", "q_hat[2]"])))
        c.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
        x_hat = np.array(
            c.fmu.getReal(c.vrs(["q_hat[1]", "q_hat[2]", "qdot_hat[1]", "qdot_hat[2]", "zeta_hat[1]", "zeta_hat[2]"]))
        )
        q_next = q + np.array([3e-4, -1e-4])
        c.fmu.setReal(c.vrs(["q[1]", "q[2]"]), list(q_next))
        tau_next = np.array(c.fmu.getReal(c.vrs(["tau[1]", "tau[2]"])))
    finally:
        c.free()
    a2 = 28 / 0.01**2

    def law(t, q, q_hat, qdot_hat, zeta_hat):
        xd, xd_dot, xd_ddot = arm.desired(t)
        m = arm.inertia(q)
        u0 = m @ (xd_ddot - 200 * (qdot_hat - xd_dot) - 500 * (q - xd)) + arm.coriolis(q, qdot_hat) + arm.gravity(q)
        return u0 - m @ (a2 * (q - q_hat) + zeta_hat)

    assert np.array_equal(q_hat, q)
    assert np.allclose(tau, law(0.0, q, q, np.zeros(2), np.zeros(2)), rtol=1e-12, atol=1e-9)
    expected = law(1e-3, q_next, x_hat[:2], x_hat[2:4], x_hat[4:])
    assert np.allclose(tau_next, expected, rtol=1e-12, atol=1e-9)


def read_result(path) -> dict:
    """An `fmpy simulate --output-file` CSV by column; Booleans (written True/False) as 1/0."""
    with open(path) as f:
        rows = list(csv.reader(f))
    booleans = {"True": 1.0, "False": 0.0}

    def number(text):
        return booleans[text] if text in booleans else float(text)

    return {name: np.array([number(row[k]) for row in rows[1:]]) for k, name in enumerate(rows[0])}


@pytest.mark.parametrize("fmu", BOTH, ids=lambda p: p.stem)
def test_fmpy_simulate_with_no_flags_runs_each_fmu(fmu, tmp_path):
    """As a user would: `fmpy simulate X.fmu`. fmpy steps the 30 s default experiment at its own
    output interval (32 ms); the controller runs its 1 ms ticks inside each step."""
    fmpy = Path(sys.executable).parent / "fmpy"
    plain = subprocess.run(
        [str(fmpy), "simulate", str(fmu)],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        env={**os.environ, "MPLBACKEND": "Agg"},
        timeout=300,
    )
    assert plain.returncode == 0, plain.stdout + plain.stderr
    out = tmp_path / "out.csv"
    written = subprocess.run(
        [str(fmpy), "simulate", str(fmu), "--output-file", str(out)],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert written.returncode == 0, written.stdout + written.stderr
    data = read_result(out)
    assert data["time"][-1] == pytest.approx(30.0)
    for name, values in data.items():
        assert np.all(np.isfinite(values)), name


def test_the_closed_loop_fmu_equals_the_two_fmu_loop_through_fmpy_simulate(tmp_path):
    """`fmpy simulate ArmClosedLoop.fmu --start-values plant.fault 2`, no other flags: at its
    output points (every 32 ms), q within 1e-9 rad of case 2 through ftc_master's two-FMU loop."""
    fmpy = Path(sys.executable).parent / "fmpy"
    out = tmp_path / "closed_loop.csv"
    run = subprocess.run(
        [str(fmpy), "simulate", str(CLOSED_LOOP_FMU), "--start-values", "plant.fault", "2", "--output-file", str(out)],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert run.returncode == 0, run.stdout + run.stderr
    column = read_result(out)
    assert column["time"][-1] == pytest.approx(30.0) and len(column["time"]) > 900
    two_fmus = master.closed_loop(law="Proposed", fault="abrupt")
    k = np.rint(column["time"] / 1e-3).astype(int)
    for j in (1, 2):
        deviation = np.max(np.abs(column[f"plant.q[{j}]"] - two_fmus.plant[f"q[{j}]"][k]))
        assert deviation < 1e-9, (j, deviation)
    # The fault acts from 10 s: the loop recovers as in the paper's case 2.
    late = column["time"] > 12.0
    assert np.max(np.abs(column["controller.e[1]"][late])) < 1e-3


def test_the_closed_loop_fmu_names_every_part_variable_and_wires_q_and_tau_inside():
    names = {v.name: v for v in read_model_description(str(CLOSED_LOOP_FMU)).modelVariables}
    for part, fmu in (("controller", CONTROLLER_FMU), ("plant", PLANT_FMU)):
        for v in read_model_description(str(fmu)).modelVariables:
            wired = (part, v.causality, v.name.split("[")[0]) in (
                ("controller", "input", "q"),
                ("plant", "input", "tau"),
            )
            composite = names.get(f"{part}.{v.name}")
            assert (composite is None) == wired, v.name
            if composite is not None:
                assert (
                    composite.causality,
                    composite.variability,
                    composite.type,
                    composite.start,
                    composite.unit,
                ) == (v.causality, v.variability, v.type, v.start, v.unit), v.name
