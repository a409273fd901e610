"""ftc_master.simulate against a plant that is neither ours nor Rust: the pythonfmu PlanarArm of
examples/foreign_plant, built into a temporary folder here (`pythonfmu build`), driven by
ArmController.fmu with its nominal model set to the plant's.

The runs are deterministic (no noise, fixed steps), so a tracking bound only has to absorb
floating-point differences between machines; it is set about 1.4x above the RMSE measured here.
What it must catch diverges: with the controller's nominal model left at the paper's arm (whose
inertia matrix is 4-8 times the plant's), or with q or tau crossed between the joints, the loop
blows up and the plant refuses a step at t = 0.04-0.12 s (test_the_bounds_catch_...)."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

import packaged
from ftc import master

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("foreign_plant_run", ROOT / "examples" / "foreign_plant" / "run.py")
example = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(example)

STOP = 5.0  # s of closed loop: 5000 steps of 1 ms, ~0.3 s each through the Python plant
WINDOW = 1.0  # s: the RMSE is taken over [WINDOW, STOP]
START = {"q0[1]": -0.4, "q0[2]": 0.3}  # off the reference: the start must come from the measurement

# Measured here, law 3, RMSE per joint over [1, 5] s:
#   built-in reference (ramp_time 1 s from START): 7.36e-5, 1.75e-5 rad
#   external reference (example.external_reference from rest at 0): 4.29e-5, 5.60e-5 rad
BOUND_BUILT_IN = 1.0e-4
BOUND_EXTERNAL = 8.0e-5

PLANT_PARAMETERS = {
    "m1": 2.0, "m2": 0.9, "l1": 0.7, "l2": 0.6, "r1": 0.35, "r2": 0.3, "I1": 0.12, "I2": 0.05, "g": 9.81,
}  # fmt: skip
RECORD = {
    "plant": ["q[1]", "q[2]", "qdot[1]", "qdot[2]"],
    "controller": [f"{n}[{i}]" for n in ("tau", "q_des", "q_hat", "e") for i in (1, 2)],
}


@pytest.fixture(scope="module")
def plant_fmu(tmp_path_factory):
    return example.build_plant(tmp_path_factory.mktemp("foreign_plant"))


def paper_nominal_model() -> dict:
    """ArmController's own start values of m1 ... g: the paper's arm."""
    starts = {v.name: v.start for v in read_model_description(str(packaged.CONTROLLER)).modelVariables}
    return {name: float(starts[name]) for name in example.MODEL_PARAMETERS}


def test_the_built_plant_is_valid_and_not_the_papers_arm(plant_fmu):
    assert validate_fmu(str(plant_fmu)) == []
    d = read_model_description(str(plant_fmu))
    assert d.generationTool.startswith("PythonFMU") and d.coSimulation.modelIdentifier == "PlanarArm"
    v = {x.name: x for x in d.modelVariables}
    assert [n for n in v if v[n].causality == "input"] == ["tau[1]", "tau[2]"]
    assert [n for n in v if v[n].causality == "output"] == ["q[1]", "q[2]", "qdot[1]", "qdot[2]"]
    assert all(v[n].type == "Real" for n in v)
    assert example.nominal_model(plant_fmu) == PLANT_PARAMETERS
    paper = paper_nominal_model()
    assert all(PLANT_PARAMETERS[n] != paper[n] for n in PLANT_PARAMETERS if n != "g")
    assert {u.variable.name: u.dependencies for u in d.outputs} == {n: [] for n in RECORD["plant"]}


@pytest.mark.parametrize(
    "start",
    [{}, {"q0[1]": -0.4, "q0[2]": 0.3, "qdot0[1]": 0.5, "qdot0[2]": -1.0, "tau[1]": 12.0, "tau[2]": 3.0}],
    ids=["falling", "driven"],
)
@pytest.mark.parametrize("step", [1e-3, 1e-2], ids=["1ms", "10ms"])
def test_the_plant_has_arm_plants_conventions(plant_fmu, start, step):
    """Same arm in ArmPlant (friction and disturbance off): the same motion, from rest falling
    under gravity from the horizontal and driven by a held torque from a moving start. The
    difference measured here is <= 1.1e-11 rad and 7.5e-10 rad/s over 0.5 s; 0.1 % more m2
    alone already moves q by 3.5e-4 rad. At 10 ms both split the step into 1 ms RK4 substeps."""
    out = RECORD["plant"]
    ours = simulate_fmu(str(plant_fmu), stop_time=0.5, output_interval=step, output=out, start_values=start)
    rust = simulate_fmu(
        str(packaged.PLANT),
        stop_time=0.5,
        output_interval=step,
        output=out,
        start_values={**PLANT_PARAMETERS, "friction": False, "disturbance": False, **start},
    )
    assert len(ours) == len(rust) == round(0.5 / step) + 1
    for name in out:
        assert np.abs(ours[name] - rust[name]).max() <= (1e-9 if name.startswith("q[") else 1e-8), name
    if not start:
        assert ours["q[1]"][-1] < -1.0, "from the horizontal, link 1 falls: gravity acts along -y"


def test_tracks_the_built_in_reference(plant_fmu):
    r = example.run(plant_fmu, None, stop_time=STOP, plant_values=START, record=RECORD)
    for i in (1, 2):
        # The observer and the built-in reference's ramp start at the plant's measured position.
        assert r.controller[f"q_hat[{i}]"][0] == r.plant[f"q[{i}]"][0] == START[f"q0[{i}]"]
        assert r.controller[f"q_des[{i}]"][0] == START[f"q0[{i}]"]
    rmse = r.tracking_rmse(WINDOW)
    print(f"built-in reference, RMSE over [{WINDOW}, {STOP}] s: {rmse}")
    assert np.all(rmse < BOUND_BUILT_IN), rmse
    assert np.array_equal(rmse, r.tracking_rmse(WINDOW, STOP))


def test_tracks_an_external_reference(plant_fmu):
    r = example.run(plant_fmu, example.external_reference, stop_time=STOP, record=RECORD)
    want = np.array([example.external_reference(t)[0] for t in r.t])
    # Set at every t_k before tau was read: the controller tracked exactly these values there.
    assert np.array_equal(np.stack([r.controller["q_des[1]"], r.controller["q_des[2]"]], axis=1), want)
    assert np.abs(want).max() <= 1.0
    rmse = r.tracking_rmse(WINDOW)
    print(f"external reference, RMSE over [{WINDOW}, {STOP}] s: {rmse}")
    assert np.all(rmse < BOUND_EXTERNAL), rmse


@pytest.mark.parametrize("case", ["paper_model", "paper_model_external", "tau_crossed", "q_crossed"])
def test_the_bounds_catch_a_paper_nominal_model_and_crossed_wiring(plant_fmu, case):
    reference = example.external_reference if case.endswith("external") else None
    bound = BOUND_EXTERNAL if reference else BOUND_BUILT_IN
    args = {
        "paper_model": {"controller_values": paper_nominal_model()},
        "paper_model_external": {"controller_values": paper_nominal_model()},
        "tau_crossed": {"names": {"tau": ["tau[2]", "tau[1]"]}},
        "q_crossed": {"names": {"q": ["q[2]", "q[1]"]}},
    }[case]
    try:
        worst = example.run(plant_fmu, reference, stop_time=STOP, **args).tracking_rmse(WINDOW).max()
    except FMICallException as e:
        assert "PlanarArm.fmu" in "".join(getattr(e, "__notes__", ["PlanarArm.fmu"]))  # the plant gave up
        worst = np.inf
    assert worst > bound


def test_a_name_map_onto_other_names_wires_the_same_loop():
    """ArmPlant's q_true[i] equal its q[i] without sensor noise: mapped onto them, the loop is the same."""
    plain = master.simulate(packaged.CONTROLLER, packaged.PLANT, stop_time=0.5)
    mapped = master.simulate(
        packaged.CONTROLLER, packaged.PLANT, stop_time=0.5, names={"q": "q_true[{i}]", "tau": ["tau[1]", "tau[2]"]}
    )
    assert mapped.q_names == ("q_true[1]", "q_true[2]") and plain.q_names == ("q[1]", "q[2]")
    for i in (1, 2):
        assert np.array_equal(mapped.plant[f"q_true[{i}]"], plain.plant[f"q[{i}]"])
        assert np.array_equal(mapped.controller[f"tau[{i}]"], plain.controller[f"tau[{i}]"])
    assert np.array_equal(mapped.tracking_rmse(0.1), plain.tracking_rmse(0.1))


@pytest.mark.parametrize(
    "kwargs, expected",
    [
        (
            {"names": {"q": "theta_{i}", "tau": "torque_{i}"}},
            ["PlanarArm.fmu", "'theta_1'", "Real outputs are: q[1], q[2], qdot[1], qdot[2]"],
        ),
        (
            {"names": {"tau": ["tau[1]", "torque_2"]}},
            ["PlanarArm.fmu", "'torque_2'", "Real inputs are: tau[1], tau[2]"],
        ),
        ({"names": {"tau": "q[{i}]"}}, ["PlanarArm.fmu", "no Real input 'q[1]'", "'q[1]' is a Real output"]),
        ({"record": {"plant": ["q[1]", "q_true[1]"]}}, ["PlanarArm.fmu", "'q_true[1]'", "qdot[2]"]),
        ({"names": {"angle": "q[{i}]"}}, ["unknown keys ['angle']"]),
    ],
    ids=["pattern", "list", "causality", "record", "key"],
)
def test_a_bad_name_map_is_a_clear_value_error(plant_fmu, kwargs, expected):
    with pytest.raises(ValueError) as e:
        master.simulate(packaged.CONTROLLER, plant_fmu, stop_time=0.01, **kwargs)
    for text in expected:
        assert text in str(e.value), str(e.value)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"names": {"q": ["q[1]"]}},
        {"names": {"q": ["q[1]", "q[2]", "qdot[1]"]}},
        {"joints": 3},
        {"reference": lambda t: ([0.0] * 3, [0.0] * 3, [0.0] * 3)},
    ],
    ids=["one_q", "three_q", "joints", "reference"],
)
def test_mismatched_joint_counts_are_a_value_error(plant_fmu, kwargs):
    with pytest.raises(ValueError, match=r"joint"):
        master.simulate(packaged.CONTROLLER, plant_fmu, stop_time=0.01, **kwargs)
