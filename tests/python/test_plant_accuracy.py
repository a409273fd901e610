"""The plant FMU against an independent tight-tolerance integration of the same equations."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import arm_reference as arm
from ftc.master import Slave
from packaged import FAULTS
from packaged import PLANT as PLANT_FMU

pytestmark = pytest.mark.slow  # an oracle over seconds of simulation (`-m "not slow"` skips it)

H = 1e-3
STOP = 30.0
KP, KD = 400.0, 40.0


def pd_plus_gravity(t, q, qd):
    """A simple stabilising law on the true state: the arm is unstable open loop."""
    xd, xd_dot, _ = arm.desired(t)
    return arm.gravity(q) + KP * (xd - q) + KD * (xd_dot - qd)


def reference_run(case):
    x = np.zeros(4)
    qs = [x[:2].copy()]
    for k in range(int(round(STOP / H))):
        t = k * H
        tau = pd_plus_gravity(t, x[:2], x[2:])
        sol = solve_ivp(
            lambda s, y, tau=tau: np.concatenate([y[2:], arm.acceleration(s, y[:2], y[2:], tau, case)]),
            (t, t + H),
            x,
            method="DOP853",
            rtol=1e-12,
            atol=1e-12,
        )
        x = sol.y[:, -1]
        qs.append(x[:2].copy())
    return np.array(qs)


def fmu_run(case):
    plant = Slave(PLANT_FMU, "plant")
    try:
        plant.initialise({"fault": FAULTS[case]})
        vr_out, vr_tau = plant.vrs(["q[1]", "q[2]", "qdot[1]", "qdot[2]"]), plant.vrs(["tau[1]", "tau[2]"])
        qs = []
        for k in range(int(round(STOP / H)) + 1):
            t = k * H
            y = np.array(plant.fmu.getReal(vr_out))
            qs.append(y[:2])
            if k * H >= STOP - 1e-12:
                break
            plant.fmu.setReal(vr_tau, list(pd_plus_gravity(t, y[:2], y[2:])))
            plant.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        return np.array(qs)
    finally:
        plant.free()


@pytest.mark.parametrize("case", ["incipient", "abrupt"])
def test_plant_matches_tight_tolerance_reference_to_1e_9_rad(case):
    ours, reference = fmu_run(case), reference_run(case)
    assert ours.shape == reference.shape
    worst = np.abs(ours - reference).max()
    assert worst < 1e-9, f"{case}: largest position difference {worst:.3e} rad over {STOP} s"
    # The law keeps the arm moving over the whole fault-laden run, so the check is not trivial.
    assert np.ptp(reference[:, 0]) > 1.0
