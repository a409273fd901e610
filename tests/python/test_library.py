"""Where the library finds the FMUs (ftc.paths: the environment, else the packager's layout as seen
from the working directory) and what it reads from them instead of hard-coding it (ftc.master:
the selectors' codes, the presets, the outputs), so that the master runs a robot's 6 joints as it
runs the paper's 2."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import packaged
from ftc import master, paths

FOLDERS = ("FTC_FMU_DIR", "FTC_FMU3_DIR", "FTC_SSP_DIR", "FTC_RESULTS_DIR")


@pytest.fixture
def no_overrides(monkeypatch):
    for variable in FOLDERS:
        monkeypatch.delenv(variable, raising=False)


def test_inside_a_checkout_the_defaults_are_its_target_and_results(no_overrides, monkeypatch):
    monkeypatch.chdir(packaged.CHECKOUT / "tests" / "python")
    assert paths.checkout() == packaged.CHECKOUT
    target = packaged.CHECKOUT / "target"
    assert (paths.fmu_dir(), paths.fmu3_dir(), paths.fmu3_dir(scalars=True), paths.ssp_dir()) == (
        target / "fmu",
        target / "fmu3",
        target / "fmu3" / "scalars",
        target / "ssp",
    )
    assert paths.results_dir() == packaged.CHECKOUT / "results"
    assert paths.fmu("UR5", "closed_loop", fmi=3) == target / "fmu3" / "UR5ClosedLoop.fmu"
    assert paths.ssp("Arm", "case2") == target / "ssp" / "ArmLoop_case2.ssp"


def test_outside_a_checkout_the_defaults_are_the_working_directory_as_the_installed_packager_writes(
    no_overrides, monkeypatch, tmp_path
):
    # A Cargo.toml of another package is no checkout of this one.
    (tmp_path / "Cargo.toml").write_text('[package]\nname = "other"\n')
    monkeypatch.chdir(tmp_path)
    assert paths.checkout() is None
    assert (paths.fmu_dir(), paths.ssp_dir(), paths.results_dir()) == (
        tmp_path / "fmu",
        tmp_path / "ssp",
        tmp_path / "results",
    )


def test_the_environment_names_each_folder(monkeypatch, tmp_path):
    for variable in FOLDERS:
        monkeypatch.setenv(variable, str(tmp_path / variable))
    monkeypatch.chdir(packaged.CHECKOUT)
    assert paths.fmu("Arm", "plant") == tmp_path / "FTC_FMU_DIR" / "ArmPlant.fmu"
    assert paths.fmu3_dir(scalars=True) == tmp_path / "FTC_FMU3_DIR" / "scalars"
    assert paths.ssp() == tmp_path / "FTC_SSP_DIR" / "ArmLoop.ssp"
    assert paths.results_dir() == tmp_path / "FTC_RESULTS_DIR"
    with pytest.raises(ValueError, match="role 'observer'"):
        paths.fmu("Arm", "observer")


def test_selectors_are_read_from_the_descriptions_and_prose_is_no_selector():
    assert master.selector(packaged.CONTROLLER, "law") == {"CTC": 1, "CTC_ESO": 2, "Proposed": 3}
    assert master.selector(packaged.CONTROLLER, "reference") == {"paper": 1, "external": 2}
    assert master.selector(packaged.CONTROLLER3, "gain_form") == {"paper": 1, "bandwidth": 2}
    assert master.selector(packaged.PLANT, "fault") == {"none": 0, "incipient": 1, "abrupt": 2}
    ur5 = packaged.FMU_DIR / "UR5Plant.fmu"
    assert master.selector(ur5, "fault") == master.selector(packaged.PLANT, "fault")
    # input_delay's description explains its two values in sentences: no names to give.
    with pytest.raises(ValueError, match="'input_delay' names no codes"):
        master.selector(packaged.CONTROLLER, "input_delay")
    with pytest.raises(ValueError, match="fault = 'sudden' is none of its names: none = 0, incipient = 1, abrupt = 2"):
        master.code(packaged.PLANT, "fault", "sudden")
    assert master.code(packaged.PLANT, "fault", 2) == master.code(packaged.PLANT, "fault", "abrupt") == 2


def test_presets_come_from_the_controller_fmu_and_a_robot_takes_the_papers():
    names = master.presets(packaged.CONTROLLER)
    assert set(names) == {"paper", "paper_lpf", "quiet", "balanced", "precise"}
    ur5 = packaged.FMU_DIR / "UR5Controller.fmu"
    assert master.preset_carrier(ur5) == packaged.CONTROLLER and master.presets(ur5) == names
    balanced = master.load_preset("balanced", ur5)
    assert balanced == master.load_preset("balanced") and balanced["omega_o"] == 150.0
    # The checked-in copies are the FMU's.
    for name in names:
        assert master.load_preset(packaged.CHECKOUT / "presets" / f"{name}.ssv") == master.load_preset(name)
    with pytest.raises(ValueError, match="no preset 'loud' in ArmController.fmu: its presets are"):
        master.load_preset("loud")


def test_the_master_runs_a_robots_six_joints_as_the_papers_two(robot_fmus):
    ur5 = robot_fmus["ur5"]
    run = master.closed_loop(
        fault="none", stop_time=0.2, controller_fmu=ur5.controller, plant_fmu=ur5.plant, controller_values=None
    )
    assert run.joints == 6 and len(run.rmse(start=0.0)) == 6
    assert set(run.plant) == set(master.outputs(ur5.plant)) and "q_true[6]" in run.plant
    assert set(run.controller) == set(master.outputs(ur5.controller)) and "tau[6]" in run.controller
    assert all(np.all(np.isfinite(v)) for v in (*run.plant.values(), *run.controller.values()))
    paper = master.closed_loop(stop_time=0.2)
    assert paper.joints == 2 and list(paper.plant)[:2] == ["q[1]", "q[2]"]
    assert Path(ur5.controller).parent == packaged.FMU_DIR
