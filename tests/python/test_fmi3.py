"""The FMI 3.0 FMUs of target/fmu3 (`cargo run --release --bin package` writes them beside the
FMI 2.0 ones): fmpy's validator, their interface against the FMI 2.0 FMU of the same model, the
paper's Table 2 through them bit for bit as through FMI 2.0, fmpy's simulate_fmu, and their
platforms."""

import hashlib
import json
import os
import shutil
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

import packaged
from ftc import master

FMU2 = {p.stem: p for p in (packaged.CONTROLLER, packaged.PLANT, packaged.CLOSED_LOOP)}
FMU3 = {p.stem: p for p in (packaged.CONTROLLER3, packaged.PLANT3, packaged.CLOSED_LOOP3)}
GOLDEN = json.loads((Path(__file__).parent / "golden" / "table2_runs.json").read_text())
MINGW_GCC = "x86_64-w64-mingw32-gcc"


@pytest.fixture(scope="module", autouse=True)
def fmi3_fmus_are_there():
    missing = [p for p in FMU3.values() if not p.exists()]
    if missing:
        pytest.fail(f"{missing} missing: run `cargo run --release --bin package` first (scripts/test.sh does)")


def test_every_fmu_is_written_in_both_fmi_versions():
    # The paper's three and every robot packaged (scripts/test.sh packages UR5, Panda and Prism).
    fmu2 = sorted(p.name for p in packaged.CONTROLLER.parent.glob("*.fmu"))
    assert sorted(p.name for p in packaged.FMU3_DIR.glob("*.fmu")) == fmu2
    assert {f"{n}.fmu" for n in FMU3} <= set(fmu2)


ROBOTS = sorted(p.stem for p in packaged.FMU3_DIR.glob("*.fmu") if p.stem not in FMU3)


@pytest.mark.parametrize("fmu", sorted(packaged.FMU3_DIR.glob("*.fmu")), ids=lambda p: p.stem)
def test_fmpy_validates_every_fmu3(fmu):
    assert validate_fmu(str(fmu)) == []
    assert read_model_description(str(fmu)).fmiVersion == "3.0"


SCALARS_DIR = packaged.FMU3_DIR / "scalars"


def test_every_fmi3_fmu_is_written_without_arrays_too():
    assert sorted(p.name for p in SCALARS_DIR.glob("*.fmu")) == sorted(p.name for p in packaged.FMU3_DIR.glob("*.fmu"))


@pytest.mark.parametrize("fmu", sorted(SCALARS_DIR.glob("*.fmu")), ids=lambda p: p.stem)
def test_fmpy_validates_every_fmu3_without_arrays_and_it_is_the_fmi2_interface(fmu):
    # For hosts that take every FMI 3.0 variable for a scalar (OMSimulator 2.x, ecos 0.7): the
    # FMI 2.0 names, types, causalities, units and start values, one value reference per element
    # (its position, time first), and a token of its own that tells the library this layout.
    assert validate_fmu(str(fmu)) == []
    md2, md3 = read_model_description(str(packaged.CONTROLLER.parent / fmu.name)), read_model_description(str(fmu))
    assert md3.fmiVersion == "3.0" and md3.instantiationToken == md2.guid + "+scalars"
    assert not any(v.dimensions for v in md3.modelVariables)
    assert [v.valueReference for v in md3.modelVariables] == list(range(1, len(md3.modelVariables) + 1))
    fmi3 = [v for v in md3.modelVariables if v.causality != "independent"]
    assert [v.name for v in fmi3] == [v.name for v in md2.modelVariables]
    for v2, v3 in zip(md2.modelVariables, fmi3):
        assert (v3.causality, v3.variability, v3.unit) == (v2.causality, v2.variability, v2.unit), v2.name
        assert _number(v3.start) == _number(v2.start), v2.name
    assert {u.variable.name for u in md3.outputs} == {u.variable.name for u in md2.outputs}


@pytest.mark.parametrize("model", list(FMU3) + ROBOTS)
def test_the_fmi3_interface_is_the_fmi2_one_with_arrays(model):
    fmu2, fmu3 = packaged.CONTROLLER.parent / f"{model}.fmu", packaged.FMU3_DIR / f"{model}.fmu"
    md2, md3 = read_model_description(str(fmu2)), read_model_description(str(fmu3))
    assert md3.instantiationToken == md2.guid
    cs = md3.coSimulation
    assert cs.modelIdentifier == md2.coSimulation.modelIdentifier == model
    assert cs.canHandleVariableCommunicationStepSize and cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert not cs.hasEventMode and not cs.providesIntermediateUpdate and not cs.canReturnEarlyAfterIntermediateUpdate
    # fixedInternalStepSize: the controller's sample period where there is one.
    expected = None if model.endswith("Plant") else "0.001"
    assert (cs.fixedInternalStepSize and str(cs.fixedInternalStepSize)) == expected
    # Every FMI 2.0 scalar is an FMI 3.0 scalar or an element of an array, of the same type,
    # causality, variability, unit and start value. FMI 3.0 value references are the 1-based
    # positions in ModelVariables, time first (hosts that read ModelStructure by position agree).
    elements = master.Interface(fmu3).variables
    scalars = {v.name: v for v in md2.modelVariables}
    assert sorted(elements) == sorted(scalars)
    arrays = {v.name: v for v in md3.modelVariables if v.dimensions}
    signal = "plant.q" if model.endswith("ClosedLoop") else "q" if model.endswith("Controller") else "tau"
    # An array has one unit: an arm with revolute and prismatic joints keeps its per-joint scalars.
    if len({v.unit for v in md2.modelVariables if v.name.startswith(signal + "[")}) == 1:
        assert signal in arrays
    else:
        assert signal not in arrays and f"{signal}[1]" in {v.name for v in md3.modelVariables}
    for name, v2 in scalars.items():
        e = elements[name]
        assert (e.type, e.causality, e.variability) == (v2.type, v2.causality, v2.variability), name
    assert [v.valueReference for v in md3.modelVariables] == list(range(1, len(md3.modelVariables) + 1))
    for v3 in md3.modelVariables:
        if v3.causality == "independent":
            assert (v3.name, v3.type, v3.start) == ("time", "Float64", None)
            continue
        n = int(v3.dimensions[0].start) if v3.dimensions else None
        names = [f"{v3.name}[{i}]" for i in range(1, n + 1)] if n else [v3.name]
        assert all(scalars[x].unit == v3.unit for x in names), v3.name
        starts2 = [scalars[x].start for x in names]
        starts3 = v3.start.split() if v3.start is not None else [None] * len(names)
        assert [_number(x) for x in starts3] == [_number(x) for x in starts2], v3.name
    # Every output is listed once, by variable.
    assert {u.variable.name for u in md3.outputs} == {v.name for v in md3.modelVariables if v.causality == "output"}


def _number(start):
    """A start value as a number (Booleans as text; None stays None)."""
    if start is None or start in ("true", "false"):
        return start
    return float(start)


@pytest.mark.parametrize("model", FMU3)
def test_outputs_depend_on_the_inputs_fmi2_says_and_the_plants_on_none(model):
    md2, md3 = read_model_description(str(FMU2[model])), read_model_description(str(FMU3[model]))
    elements = master.Interface(FMU3[model]).variables
    inputs3 = {v.valueReference for v in md3.modelVariables if v.causality == "input"}
    for u in md3.outputs:
        v = u.variable
        names = [f"{v.name}[{i}]" for i in range(1, int(v.dimensions[0].start) + 1)] if v.dimensions else [v.name]
        # The inputs: those FMI 2.0 lists for the output's elements, as FMI 3.0 variables.
        deps2 = {
            elements[d.name].valueReference for o in md2.outputs if o.variable.name in names for d in o.dependencies
        }
        deps3 = {d.valueReference for d in u.dependencies if d.valueReference in inputs3}
        assert deps3 == deps2, v.name
        # Every listed dependency is a known: an input, a parameter or time (tests/dependencies.rs
        # checks that they are exactly what the code computes).
        knowns = {x.valueReference for x in md3.modelVariables if x.causality in ("input", "parameter", "independent")}
        assert {d.valueReference for d in u.dependencies} <= knowns, v.name
    if model == "ArmPlant":
        assert not any(d.valueReference in inputs3 for u in md3.outputs for d in u.dependencies)
    if model == "ArmController":
        tau = next(u for u in md3.outputs if u.variable.name == "tau")
        listed = {d.name for d in tau.dependencies}
        assert {"q", "kp", "time"} <= listed, listed


# Case 2 under the proposed law in the fast tier; the other five runs of Table 2 in the slow one.
TABLE2 = [
    pytest.param(c, law, marks=() if (c, law) == (2, "Proposed") else pytest.mark.slow)
    for c in packaged.CASES
    for law in packaged.LAWS
]


@pytest.mark.parametrize("case, law", TABLE2)
def test_table2_through_fmi3_is_bit_identical_to_fmi2(case, law):
    fault = packaged.CASES[case]
    r3 = master.closed_loop(law=law, fault=fault, controller_fmu=packaged.CONTROLLER3, plant_fmu=packaged.PLANT3)
    series = np.stack([r3.plant["q[1]"], r3.plant["q[2]"], r3.controller["tau[1]"], r3.controller["tau[2]"]])
    golden = GOLDEN[f"case{case}_{law}"]
    assert [float(x) for x in r3.rmse()] == golden["rmse"]
    assert hashlib.sha256(series.astype("<f8").tobytes()).hexdigest() == golden["sha256_q_tau"]
    # Every recorded series, sample for sample, as the FMI 2.0 run gives it now.
    r2 = master.closed_loop(law=law, fault=fault)
    assert np.array_equal(r3.t, r2.t)
    for side in ("plant", "controller"):
        a, b = getattr(r3, side), getattr(r2, side)
        assert a.keys() == b.keys()
        for name in a:
            assert np.array_equal(a[name], b[name]), (side, name)


def test_either_fmu_may_be_fmi3_in_the_master():
    runs = [
        master.simulate(c, p, stop_time=1.0, plant_values={"fault": 2}, record={"plant": ["q[1]", "q[2]"]})
        for c, p in [
            (packaged.CONTROLLER, packaged.PLANT),
            (packaged.CONTROLLER3, packaged.PLANT),
            (packaged.CONTROLLER, packaged.PLANT3),
            (packaged.CONTROLLER3, packaged.PLANT3),
        ]
    ]
    for r in runs[1:]:
        for name in ("q[1]", "q[2]"):
            assert np.array_equal(r.plant[name], runs[0].plant[name])


def test_parameters_are_set_by_element_through_fmi3():
    # tau_max[2] alone: the array is set whole, tau_max[1] keeps its start value.
    s = master.Slave(packaged.CONTROLLER3, "by-element").initialise({"tau_max[2]": 90.0, "law": 1, "saturate": True})
    try:
        assert s.fmu.getFloat64([s.variables["tau_max[1]"].valueReference], 2) == [150.0, 90.0]
        assert s.fmu.getInt32([s.variables["law"].valueReference]) == [1]
        assert s.fmu.getBoolean([s.variables["saturate"].valueReference]) == [True]
        refs = s.vrs(["tau_max[2]", "q[1]"])
        assert s.get_reals(refs) == [90.0, 0.0]
        s.set_reals(s.vrs(["q[2]"]), [0.25])
        assert s.get_reals(s.vrs(["q[1]", "q[2]"])) == [0.0, 0.25]
    finally:
        s.free()


def test_a_refused_call_raises_and_the_fmu_says_why():
    messages = []

    def log(environment, status, category, message):
        messages.append((status, category.decode(), message.decode()))

    s = master.Slave(packaged.PLANT3, "refused", logger=log)
    try:
        with pytest.raises(FMICallException):
            s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
        assert messages[-1] == (3, "logStatusError", "fmi3DoStep: illegal call in state Instantiated")
        with pytest.raises(FMICallException):
            s.fmu.getFloat64([s.variables["q[1]"].valueReference], 1)
    finally:
        s.free()


def _output_interval(md):
    """fmpy's default output interval of a co-simulation: fixedInternalStepSize or the default
    step, doubled until the run has at most 1000 intervals."""
    interval = float(md.coSimulation.fixedInternalStepSize or md.defaultExperiment.stepSize)
    span = float(md.defaultExperiment.stopTime) - float(md.defaultExperiment.startTime)
    while span / interval > 1000:
        interval *= 2
    return interval


def test_simulate_fmu_runs_the_fmi3_closed_loop_at_its_internal_step_and_equals_fmi2():
    md = read_model_description(str(packaged.CLOSED_LOOP3))
    assert float(md.coSimulation.fixedInternalStepSize) == 0.001
    r3 = simulate_fmu(str(packaged.CLOSED_LOOP3), start_values={"plant.fault": 2})
    interval = _output_interval(md)
    assert interval == 0.032
    # Every interval is that one, but the last, which ends at the stop time (30 s is 937.5 of them).
    steps = np.diff(r3["time"])
    assert np.allclose(steps[:-1], interval, rtol=0, atol=1e-9) and 0 < steps[-1] <= interval and r3["time"][-1] == 30.0
    assert r3["plant.q"].shape == (len(r3), 2)
    r2 = simulate_fmu(str(packaged.CLOSED_LOOP), start_values={"plant.fault": 2})
    assert np.array_equal(r3["time"], r2["time"])
    for i in (1, 2):
        assert np.array_equal(r3["plant.q"][:, i - 1], r2[f"plant.q[{i}]"])
        assert np.array_equal(r3["controller.tau"][:, i - 1], r2[f"controller.tau[{i}]"])
    assert np.max(np.abs(r3["controller.e"][r3["time"] >= 3.0])) < 1e-3, "the fault is compensated"


def test_simulate_fmu_runs_the_plant_at_its_default_step():
    md = read_model_description(str(packaged.PLANT3))
    assert md.coSimulation.fixedInternalStepSize is None
    r = simulate_fmu(str(packaged.PLANT3), start_values={"fault": 2}, stop_time=2.0)
    # 2 s of 1 ms steps: at most 1000 intervals, so 2 ms.
    assert np.allclose(np.diff(r["time"]), 0.002, rtol=0, atol=1e-12)
    assert np.all(np.isfinite(r["q"]))


def _mingw_present():
    return shutil.which(MINGW_GCC) is not None


@pytest.mark.parametrize("model", FMU3)
def test_every_fmu3_holds_both_platforms_with_the_fmi2_libraries(model):
    with zipfile.ZipFile(FMU3[model]) as z3, zipfile.ZipFile(FMU2[model]) as z2:
        names = set(z3.namelist())
        assert z3.read(f"binaries/x86_64-linux/{model}.so") == z2.read(f"binaries/linux64/{model}.so")
        with zipfile.ZipFile(packaged.FMU3_DIR / "scalars" / f"{model}.fmu") as scalars:
            assert sorted(scalars.namelist()) == sorted(names)
            for name in names - {"modelDescription.xml"} - {n for n in names if n.startswith("documentation/")}:
                assert scalars.read(name) == z3.read(name), f"{model}: {name} differs without arrays"
        windows = f"binaries/x86_64-windows/{model}.dll"
        if _mingw_present():
            assert windows in names, f"{model}: MinGW is there but the FMU has no {windows}"
            assert z3.read(windows) == z2.read(f"binaries/win64/{model}.dll")
        elif os.environ.get("CI") == "true":
            pytest.fail(f"{MINGW_GCC} is missing; CI runs scripts/setup.sh, which installs it")
        else:
            assert windows not in names or z3.read(windows) == z2.read(f"binaries/win64/{model}.dll")
        # The same resources as the FMI 2.0 FMU (the controller's presets).
        assert sorted(n for n in names if n.startswith("resources/")) == sorted(
            n for n in z2.namelist() if n.startswith("resources/")
        )
        doc = z3.read("documentation/index.html").decode()
        assert "FMI 3.0 co-simulation" in doc and "x86_64-linux" in doc and "<h2>Arrays</h2>" in doc


@pytest.mark.parametrize("robot", [r for r in ROBOTS if r.endswith("Plant")])
def test_a_robot_plant_runs_alike_in_both_versions(robot):
    # The FMI 3.0 instance reads its arm from its resources folder, as the FMI 2.0 one does.
    from fmpy import simulate_fmu

    fmu2, fmu3 = packaged.CONTROLLER.parent / f"{robot}.fmu", packaged.FMU3_DIR / f"{robot}.fmu"
    runs = [
        simulate_fmu(str(f), stop_time=0.2, step_size=1e-3, output_interval=1e-3, start_values={"payload.mass": 2.0})
        for f in (fmu2, fmu3)
    ]
    a, b = runs
    assert len(a) == len(b) > 100
    compared = 0
    for name in b.dtype.names:
        if name == "time":
            continue
        # FMI 3.0 records an array as one column of vectors, FMI 2.0 each element as its own.
        if b[name].ndim > 1:
            for i in range(b[name].shape[1]):
                assert (a[f"{name}[{i + 1}]"] == b[name][:, i]).all(), f"{name}[{i + 1}]"
                compared += 1
        else:
            assert (a[name] == b[name]).all(), name
            compared += 1
    assert compared >= 10 and abs(a["q[2]"][-1]) > 1e-4  # every output, and the arm moved
