"""A robot's closed loop (issue 17): `package --urdf` writes <NAME>ClosedLoop.fmu in both FMI
versions and <NAME>Loop.ssp. The UR5's closed-loop FMU, stepped at 1 ms with the reference set at
every step, is the two-FMU loop of its controller and plant (ftc.robots.run) to rounding, fault
included; stepped coarsely it regulates; its Loop SSP runs its case-2 set in libcosim."""

import numpy as np
import pytest

import packaged
from ftc import ssp
from ftc.master import Slave
from ftc.studies import robots
from packaged import FMU3_DIR

STOP, FAULT = 2.0, 1.0


def closed_loop_fmu(arm, fmi3=False):
    return (FMU3_DIR if fmi3 else packaged.FMU_DIR) / f"{arm.name}ClosedLoop.fmu"


def run_closed_loop(arm, law, case, fmi3=False, h=1e-3, stop=STOP, reference=None):
    """The closed-loop FMU in `case` with the reference (default: ftc.robots') set at every
    step; the plant's true q and the controller's q_des after each step."""
    reference = reference or arm.reference
    n = arm.n
    values = {"controller.law": packaged.LAWS[law], "controller.reference": 2}
    values.update({f"plant.{k}": v for k, v in robots.plant_values(arm, case, FAULT).items()})
    reference_names = [f"controller.{p}[{i}]" for p in ("q_ref", "qdot_ref", "qddot_ref") for i in range(1, n + 1)]
    q_true = [f"plant.q_true[{i}]" for i in range(1, n + 1)]
    q_des = [f"controller.q_des[{i}]" for i in range(1, n + 1)]

    def reference_values(t):
        return [float(x) for part in reference(t) for x in np.ravel(part)]

    loop = Slave(closed_loop_fmu(arm, fmi3), "loop")
    try:
        loop.setup(0.0, stop)
        loop.set({**values, **dict(zip(reference_names, reference_values(0.0)))})
        loop.enter_initialisation()
        loop.fmu.exitInitializationMode()
        refs, truth, desired = loop.vrs(reference_names), loop.vrs(q_true), loop.vrs(q_des)
        rows = []
        steps = int(round(stop / h))
        for k in range(steps):
            t = k * h
            loop.set_reals(refs, reference_values(t))
            loop.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            rows.append((*loop.get_reals(truth), *loop.get_reals(desired)))
        return np.array(rows)
    finally:
        loop.free()


@pytest.fixture(scope="module")
def ur5(robot_fmus):
    arm = robot_fmus["ur5"]
    for fmi3 in (False, True):
        assert closed_loop_fmu(arm, fmi3).exists(), "package --urdf writes the closed loop too"
    return arm


@pytest.mark.parametrize("fmi3", [False, True], ids=["fmi2", "fmi3"])
def test_the_closed_loop_fmu_is_the_two_fmu_loop_under_the_abrupt_fault(ur5, fmi3):
    n = ur5.n
    two = robots.run(ur5, "Proposed", "abrupt", STOP, FAULT)
    got = run_closed_loop(ur5, "Proposed", "abrupt", fmi3=fmi3)
    # The two-FMU run samples at t_0 .. t_K; the loop's rows are read after each step, at t_1 ..
    # t_K, where q_des is still that of the reference set at the step's start (t_0 .. t_K-1).
    expected_true = np.stack([two.plant[f"q_true[{i}]"][1:] for i in range(1, n + 1)], axis=1)
    expected_des = np.stack([two.controller[f"q_des[{i}]"][:-1] for i in range(1, n + 1)], axis=1)
    assert np.max(np.abs(got[:, :n] - expected_true)) <= 1e-12
    assert np.max(np.abs(got[:, n:] - expected_des)) <= 1e-12
    # And the fault did act inside the FMU: the run leaves the fault-free one at the onset only.
    free = run_closed_loop(ur5, "Proposed", "fault-free", fmi3=fmi3)
    t = np.arange(1, len(got) + 1) * 1e-3
    apart = np.abs(got[:, :n] - free[:, :n]).max(axis=1)
    assert apart[t <= FAULT].max() == 0.0 and apart[t > FAULT + 0.1].max() > 1e-4


def test_stepped_coarsely_the_closed_loop_reaches_a_set_point(ur5):
    # Communication steps of 0.1 s, 100 ticks each inside the FMU: a set point away from the
    # start, reached as the loop ramps its reference in.
    n = ur5.n
    target = np.array(ur5.q0) + 0.2
    got = run_closed_loop(
        ur5, "Proposed", "fault-free", h=0.1, stop=3.0, reference=lambda t: (target, np.zeros(n), np.zeros(n))
    )
    assert np.all(np.isfinite(got))
    assert np.max(np.abs(got[-1, :n] - target)) < 1e-3


def test_the_loop_ssp_holds_both_fmus_and_runs_its_case_2_in_libcosim(ur5):
    archive = packaged.SSP_DIR / f"{ur5.name}Loop.ssp"
    system = ssp.read_system(archive)
    assert sorted(system.components) == ["controller", "plant"]
    assert ssp.load_parameter_set(archive, "case2") == {"plant.fault": 2}
    per_set = packaged.SSP_DIR / f"{ur5.name}Loop_case2_jacobi.ssp"
    n = ur5.n
    out = [f"plant.q[{i}]" for i in range(1, n + 1)] + [f"controller.q_des[{i}]" for i in range(1, n + 1)]
    result = ssp.simulate_libcosim(per_set, stop_time=1.0, output=out)
    assert len(result) >= 1000
    for i in range(1, n + 1):
        assert np.all(np.isfinite(result[f"plant.q[{i}]"]))
        # Held at the start values (no reference is connected): regulated within a millimetre-ish.
        assert abs(result[f"plant.q[{i}]"][-1] - result[f"controller.q_des[{i}]"][-1]) < 1e-2
