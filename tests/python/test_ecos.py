"""ecos (PyPI ecospy 0.7.2, python/ftc/ecos.py) as a host: the paper's FMUs and the UR5's in both
FMI versions, the hand-wired closed loop and the SSP (target/ssp/ArmLoop*.ssp).

ecos loads only with PyPI tbb's libtbb.so.12 preloaded (ftc.ecos.load). Its fixed-step master is
Jacobi: the closed loop needs input_delay = 1 (the set case2_jacobi). FMI 3.0: ecos gets and sets
one value per value reference, which the FMUs refuse for their arrays (ecos ignores the status):
what that does is tested here as the README documents it; the FMI 3.0 FMUs without arrays
(target/fmu3/scalars) run in ecos as the FMI 2.0 ones.
"""

import ctypes
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

import packaged
from ftc import ecos, master, ssp

FMU2, FMU3 = packaged.CHECKOUT / "target" / "fmu", packaged.CHECKOUT / "target" / "fmu3"
FMU3_SCALARS = FMU3 / "scalars"
STEP = 1e-3
SETS = ["case1", "case2", "case2_jacobi", *(f"preset_{p}" for p in sorted(packaged.PRESETS))]


@pytest.fixture(scope="module")
def reference():
    """ftc_master's loop (Gauss-Seidel), case 2 with the proposed law: Table 2's run."""
    return master.closed_loop(law="Proposed", fault="abrupt")


def within_one_percent(measured, reference) -> bool:
    return bool(np.all(np.abs(measured / reference - 1) < 0.01))


def fmpy_run(fmu, outputs: list, values: dict, steps: int, h: float = STEP) -> np.ndarray:
    """The FMU stepped by fmpy as ecos steps it: values set before initialisation, t += h, the
    outputs read after every step (FMI 3.0 arrays: their first element)."""
    md = read_model_description(str(fmu))
    by_name = {v.name: v for v in md.modelVariables}
    fmi3 = md.fmiVersion.startswith("3")
    unzipped = extract(str(fmu))
    try:
        slave = (FMU3Slave if fmi3 else FMU2Slave)(
            guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="fmpy"
        )
        slave.instantiate()
        if not fmi3:
            slave.setupExperiment(startTime=0.0)
        for name, value in values.items():
            v = by_name[name]
            if isinstance(value, bool):
                slave.setBoolean([v.valueReference], [value])
            elif isinstance(value, int):
                (slave.setInt32 if fmi3 else slave.setInteger)([v.valueReference], [value])
            else:
                (slave.setFloat64 if fmi3 else slave.setReal)([v.valueReference], [value])
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        rows, t = [], 0.0
        for _ in range(steps):
            slave.doStep(t, h)
            t += h
            row = [t]
            for name in outputs:
                v = by_name[name]
                n = int(np.prod([int(d.start) for d in v.dimensions])) if v.dimensions else 1
                if v.type == "Boolean":
                    row.append(
                        slave.getBoolean([v.valueReference], n)[0] if fmi3 else slave.getBoolean([v.valueReference])[0]
                    )
                else:
                    row.append(
                        slave.getFloat64([v.valueReference], n)[0] if fmi3 else slave.getReal([v.valueReference])[0]
                    )
            rows.append(tuple(row))
        slave.terminate()
        slave.freeInstance()
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)
    return np.array(
        rows, dtype=[("time", float)] + [(n, bool if by_name[n].type == "Boolean" else float) for n in outputs]
    )


def real_outputs(fmu) -> list:
    return [
        v.name
        for v in read_model_description(str(fmu)).modelVariables
        if v.causality == "output" and v.type in ("Real", "Float64")
    ]


# Each FMU with values that make it move: the plant gets a torque, the closed loop the abrupt fault.
CASES = {
    "ArmController": {},
    "ArmPlant": {"tau[1]": 40.0, "tau[2]": 5.0},
    "ArmClosedLoop": {"plant.fault": 2},
    "UR5Controller": {"q[2]": -1.2, "q_ref[1]": 0.3},
    "UR5Plant": {},
}


def test_ecos_loads_with_the_venvs_tbb_and_no_library_path():
    env = {k: v for k, v in os.environ.items() if k != "LD_LIBRARY_PATH"}
    plain = subprocess.run([sys.executable, "-c", "import ecospy"], env=env, capture_output=True, text=True)
    # What the preload is for: the wheel's libecosc.so finds no libtbb.so.12 by itself.
    assert plain.returncode != 0 and "libtbb.so.12" in plain.stderr, plain.stderr
    loaded = subprocess.run(
        [sys.executable, "-c", "from ftc import ecos; print(ecos.load().EcosLib.version())"],
        env=env,
        capture_output=True,
        text=True,
    )
    assert loaded.returncode == 0 and loaded.stdout.strip() == "v0.7.2", loaded.stderr


@pytest.mark.parametrize("name", CASES)
def test_fmi2_fmus_run_in_ecos_as_in_fmpy(name, robot_fmus):
    fmu = FMU2 / f"{name}.fmu"
    outputs = real_outputs(fmu)
    got = ecos.simulate_fmu(fmu, outputs, stop_time=1.0, values=CASES[name])
    want = fmpy_run(fmu, outputs, CASES[name], steps=1000)
    assert len(got) == 1000 and abs(got["time"][-1] - 1.0) < 1e-9
    moved = [n for n in outputs if np.ptp(want[n]) > 0]
    assert moved, "the FMU's outputs change over the run"
    for n in outputs:
        assert np.all(np.isfinite(got[n])), n
        # ecos steps from the same sums of h and reads after every step: the same calls, the same values.
        assert np.array_equal(got[n], want[n]), (n, np.max(np.abs(got[n] - want[n])))


def test_the_closed_loop_fmu_in_ecos_gives_table2s_case2(reference):
    # The loop inside the FMU is Gauss-Seidel whatever the host: its monitor is Table 2's metric.
    fmu = FMU2 / "ArmClosedLoop.fmu"
    got = ecos.simulate_fmu(fmu, ["monitor.rmse[1]", "monitor.rmse[2]"], stop_time=30.0, values={"plant.fault": 2})
    rmse = np.array([got["monitor.rmse[1]"][-1], got["monitor.rmse[2]"][-1]])
    print(f"\necos ArmClosedLoop.fmu case 2 monitor.rmse {rmse}, ftc_master {reference.rmse()}")
    assert np.allclose(rmse, reference.rmse(), rtol=1e-9)


def test_the_hand_wired_loop_in_ecos_is_jacobi_and_input_delay_compensates_it(reference):
    plant = FMU2 / "ArmPlant.fmu"
    ctrl = FMU2 / "ArmController.fmu"
    compensated = ecos.closed_loop(ctrl, plant, controller_values={"input_delay": 1}, plant_values={"fault": 2})
    uncompensated = ecos.closed_loop(ctrl, plant, stop_time=15.0, plant_values={"fault": 2})
    got, gauss_seidel = ssp.rmse(compensated), reference.rmse()
    late = ssp.rmse(uncompensated) / master.closed_loop(law="Proposed", fault="abrupt", stop_time=15.0).rmse()
    print(f"\necos loop input_delay = 1: RMSE {got}, ratio {got / gauss_seidel}; input_delay = 0 (15 s): ratio {late}")
    assert within_one_percent(got, gauss_seidel)
    assert np.all(late > 5)
    # The same schedule as ecos' SSP run of the set that says so.
    from_ssp = ssp.simulate_ecos(ssp.archive("case2_jacobi"))
    for n in compensated.dtype.names:
        assert np.array_equal(compensated[n], from_ssp[n]), n


def test_fmi3_fmus_with_arrays_are_not_wired_by_hand(tmp_path):
    with pytest.raises(ValueError, match=r"ArmController.fmu is FMI 3.0 with arrays: ecos 0.7.2 gets and sets one"):
        ecos.closed_loop(FMU3 / "ArmController.fmu", FMU3 / "ArmPlant.fmu")


@pytest.mark.parametrize("name", CASES)
def test_fmi3_fmus_without_arrays_run_in_ecos_as_in_fmpy_and_as_fmi2(name, robot_fmus):
    # The scalar flavour is what ecos can host: every element its own value reference.
    fmu = FMU3_SCALARS / f"{name}.fmu"
    outputs = real_outputs(fmu)
    assert outputs == real_outputs(FMU2 / f"{name}.fmu"), "the FMI 2.0 FMU's names"
    got = ecos.simulate_fmu(fmu, outputs, stop_time=1.0, values=CASES[name])
    want = fmpy_run(fmu, outputs, CASES[name], steps=1000)
    fmi2 = fmpy_run(FMU2 / f"{name}.fmu", outputs, CASES[name], steps=1000)
    assert [n for n in outputs if np.ptp(want[n]) > 0], "the FMU's outputs change over the run"
    for n in outputs:
        assert np.array_equal(got[n], want[n]), (n, np.max(np.abs(got[n] - want[n])))
        assert np.array_equal(got[n], fmi2[n]), (n, np.max(np.abs(got[n] - fmi2[n])))


def test_the_hand_wired_fmi3_loop_without_arrays_in_ecos_is_the_fmi2_loop(reference):
    def loop(folder):
        return ecos.closed_loop(
            folder / "ArmController.fmu",
            folder / "ArmPlant.fmu",
            controller_values={"input_delay": 1},
            plant_values={"fault": 2},
        )

    fmi3, fmi2 = loop(FMU3_SCALARS), loop(FMU2)
    print(f"\necos FMI 3.0 loop without arrays, input_delay = 1: RMSE {ssp.rmse(fmi3)}, GS {reference.rmse()}")
    assert within_one_percent(ssp.rmse(fmi3), reference.rmse())
    for n in fmi2.dtype.names:
        assert np.array_equal(fmi3[n], fmi2[n]), n


# An array output of each FMI 3.0 FMU, nonzero in fmpy over the run (inputs at their start: the
# arms fall, the controllers hold them against gravity), and the scalars set.
ARRAYS = {
    "ArmController": ("tau", {}),
    "ArmPlant": ("q", {}),
    "ArmClosedLoop": ("controller.tau", {"plant.fault": 2}),
    "UR5Controller": ("tau", {}),
    "UR5Plant": ("q", {}),
}


@pytest.mark.parametrize("name", ARRAYS)
def test_ecos_reads_an_fmi3_array_as_zero_and_the_fmu_says_why(name, robot_fmus, capfd):
    fmu = FMU3 / f"{name}.fmu"
    variable, values = ARRAYS[name]
    want = fmpy_run(fmu, [variable], values, steps=10)
    assert np.all(want[variable] != 0), "fmpy reads the array's first element"
    ecos.load().EcosLib.set_log_level("debug")  # ecos shows the FMU's messages only at this level
    try:
        got = ecos.simulate_fmu(fmu, [variable], stop_time=0.01, values=values)
    finally:
        ecos.load().EcosLib.set_log_level("warn")
    log = capfd.readouterr().out
    # ecos gets one value for the reference of an array of n: the FMU refuses the call (fmi3Error,
    # then Terminated, as FMI 3.0 prescribes) and ecos, ignoring the status, keeps 0.0.
    assert "expects" in log and "got 1 (an array counts all its elements" in log, log[-2000:]
    assert "fmi3DoStep: illegal call in state Terminated" in log
    assert len(got) == 10 and abs(got["time"][-1] - 0.01) < 1e-12
    assert np.all(got[variable][1:] == 0.0), got[variable]


def test_an_fmi3_fmu_run_through_scalars_only_works_in_ecos():
    # ArmClosedLoop's scalars: plant.fault (Int32), controller.ramp_time, monitor.divergence_bound
    # (Float64), monitor.diverged (Boolean: the error beyond the bound at some tick from t = 0; the
    # ramp keeps the start's error out). A bound between the largest error of the fault-free run and
    # that of case 2 (fmpy, the arrays read whole) tells the two runs apart only if ecos set every
    # scalar and stepped the whole 30 s.
    fmu = FMU3 / "ArmClosedLoop.fmu"
    ramp = {"controller.ramp_time": 1.0}
    largest = {
        fault: np.max(
            simulate_fmu(
                str(fmu),
                start_values={**ramp, "plant.fault": fault, "monitor.start": 0.0},
                output=["monitor.max_error"],
            )["monitor.max_error"][-1]
        )
        for fault in (0, 2)
    }
    assert largest[2] > 2 * largest[0], largest
    bound = float(np.sqrt(largest[0] * largest[2]))
    diverged = {
        fault: ecos.simulate_fmu(
            fmu,
            ["monitor.diverged"],
            stop_time=30.0,
            step=0.01,
            values={**ramp, "plant.fault": fault, "monitor.divergence_bound": bound},
        )["monitor.diverged"][-1]
        for fault in (0, 2)
    }
    assert diverged == {0: False, 2: True}, (diverged, largest)


def test_ecos_runs_the_main_archive_with_the_models_start_values():
    # ArmLoop.ssp binds nothing: no fault, the proposed law, input_delay = 0 under a Jacobi master.
    result = ssp.simulate_ecos(packaged.SSP, stop_time=12.0, output=["plant.q[1]", "plant.q[2]", "plant.kappa[1]"])
    assert len(result) == 12000 and np.all(result["plant.kappa[1]"] == 0)
    assert all(np.all(np.isfinite(result[n])) for n in result.dtype.names)
    assert np.ptp(result["plant.q[1]"]) > 0.1


def test_ecos_runs_case2_jacobi_within_one_percent_of_table2(reference):
    outputs = ["plant.q[1]", "plant.q[2]", "controller.q_des[1]", "controller.q_des[2]", "plant.kappa[1]"]
    result = ssp.simulate_ecos(ssp.archive("case2_jacobi"), output=outputs)  # init(parameter_set="case2_jacobi")
    kappa = result["plant.kappa[1]"]
    assert np.all(kappa[result["time"] < 10 - 1e-9] == 0) and kappa[-1] > 0.99, "the set reached the plant"
    assert len(result) == 30000 and abs(result["time"][-1] - 30.0) < 1e-9
    got = ssp.rmse(result)
    uncompensated = ssp.rmse(ssp.simulate_ecos(ssp.archive("case2")))
    print(
        f"\necos ArmLoop_case2_jacobi.ssp RMSE {got}, ratio {got / reference.rmse()}; "
        f"ArmLoop_case2.ssp (input_delay = 0): ratio {uncompensated / reference.rmse()}"
    )
    assert within_one_percent(got, reference.rmse()), "measured 1.0003"
    assert np.all(uncompensated > 5 * reference.rmse())


def test_ecos_applies_a_bound_set_only_when_it_is_named():
    # Why simulate_ecos names the archive's set: ecos applies nothing by default, and nothing for
    # a name it does not know.
    ecospy = ecos.load()
    faults = {}
    for name in (None, "case1", "case2_jacobi"):
        with ecospy.EcosSimulation(ssp_path=str(ssp.archive("case2_jacobi")), step_size=STEP) as sim:
            assert sim.init(parameter_set=name)
            sim.step(1)
            faults[name] = (sim.get_integer("plant::fault"), sim.get_integer("controller::input_delay"))
            sim.terminate()
    assert faults == {None: (0, 0), "case1": (0, 0), "case2_jacobi": (2, 1)}


@pytest.fixture
def nothing_runs(monkeypatch):
    def ran(*args, **kwargs):
        raise AssertionError("ecos was loaded")

    monkeypatch.setattr(ecos, "load", ran)


@pytest.mark.parametrize(
    "archive, name, message",
    [
        (
            packaged.SSP,
            "case2_jacobi",
            r"ArmLoop.ssp binds none, not 'case2_jacobi'; ArmLoop_case2_jacobi.ssp binds it",
        ),
        (packaged.SSP_DIR / "ArmLoop_case2.ssp", "case1", r"ArmLoop_case2.ssp binds case2, not 'case1'"),
    ],
)
def test_a_set_ecos_would_silently_skip_is_refused_before_it_runs(nothing_runs, archive, name, message):
    with pytest.raises(ValueError, match=message):
        ssp.simulate_ecos(archive, name)


def test_values_for_ecos_are_checked_before_it_runs(nothing_runs):
    with pytest.raises(ValueError, match=r"'law' of component 'controller' = 4 lies outside \[1, 3\]"):
        ssp.simulate_ecos(packaged.SSP, {"controller.law": 4})


def test_fmi3GetVersion_that_ecos_says_is_missing_is_exported(tmp_path, capfd):
    fmu = FMU3 / "ArmController.fmu"
    ecos.simulate_fmu(fmu, [], stop_time=0.001)
    assert 'Function "fmi3GetVersion" is not provided by this FMU.' in capfd.readouterr().out
    library = Path(extract(str(fmu), unzipdir=str(tmp_path))) / "binaries" / "x86_64-linux" / "ArmController.so"
    get_version = ctypes.CDLL(str(library)).fmi3GetVersion
    get_version.restype = ctypes.c_char_p
    assert get_version() == b"3.0"


@pytest.mark.parametrize("name", SETS)
def test_ecos_applies_the_set_each_archive_binds_when_named(name):
    path = ssp.archive(name)
    values = ssp.bound_values(path)
    assert values, "every per-set archive binds something"
    with ecos.load().EcosSimulation(ssp_path=str(path), step_size=STEP) as sim:
        assert sim.init(parameter_set=name)
        sim.step(1)
        got = {}
        for qualified, value in values.items():
            identifier = qualified.replace(".", "::", 1)
            got[qualified] = sim.get_integer(identifier) if isinstance(value, int) else sim.get_real(identifier)
        sim.terminate()
    assert got == values
