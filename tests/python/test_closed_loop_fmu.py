"""ArmClosedLoop.fmu's monitor: the run's metrics accumulated at every tick inside the FMU equal
the same metrics computed from the two-FMU run's 1 ms samples (tuning.py's definitions)."""

import numpy as np
import pytest

import packaged
from ftc import master
from ftc.master import Slave
from ftc.studies import tuning
from packaged import CLOSED_LOOP as CLOSED_LOOP_FMU

METRICS = [
    "monitor.rmse[1]",
    "monitor.rmse[2]",
    "monitor.torque_noise[1]",
    "monitor.torque_noise[2]",
    "monitor.max_error[1]",
    "monitor.max_error[2]",
    "monitor.peak_torque[1]",
    "monitor.peak_torque[2]",
    "monitor.recovery_time[1]",
    "monitor.recovery_time[2]",
]


def run_closed_loop(values, stop=30.0, h=1.0):
    loop = Slave(CLOSED_LOOP_FMU, "loop").initialise(values, stop_time=stop)
    try:
        t = 0.0
        for _ in range(int(round(stop / h))):
            loop.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t += h
        metrics = dict(zip(METRICS, loop.fmu.getReal(loop.vrs(METRICS))))
        metrics["diverged"] = loop.fmu.getBoolean(loop.vrs(["monitor.diverged"]))[0]
        return metrics
    finally:
        loop.free()


@pytest.mark.parametrize("law", ["Proposed", "CTC"])
def test_monitor_equals_the_metrics_of_the_recorded_two_fmu_run(law):
    noise = {"sensor.noise_std[1]": 1e-5, "sensor.noise_std[2]": 1e-5, "sensor.seed": 2}
    two_fmus = master.closed_loop(law=law, fault="abrupt", plant_values=noise)
    rmse, torque_noise = tuning.metrics(two_fmus)
    got = run_closed_loop(
        {"controller.law": packaged.LAWS[law], "plant.fault": 2, **{f"plant.{k}": v for k, v in noise.items()}}
    )
    assert np.sqrt((got["monitor.rmse[1]"] ** 2 + got["monitor.rmse[2]"] ** 2) / 2) == pytest.approx(rmse, rel=1e-9)
    assert np.sqrt((got["monitor.torque_noise[1]"] ** 2 + got["monitor.torque_noise[2]"] ** 2) / 2) == pytest.approx(
        torque_noise, rel=1e-9
    )
    window = two_fmus.t >= 3.0 - 1e-9
    for j in (1, 2):
        e = two_fmus.plant[f"q_true[{j}]"] - two_fmus.controller[f"q_des[{j}]"]
        assert got[f"monitor.max_error[{j}]"] == pytest.approx(np.max(np.abs(e[window])), rel=1e-9)
        assert got[f"monitor.peak_torque[{j}]"] == pytest.approx(
            np.max(np.abs(two_fmus.controller[f"tau[{j}]"][window])), rel=1e-9
        )
        # Recovery: from the abrupt fault at 10 s to the last sample with |e| above 1e-3 rad.
        late = (two_fmus.t >= 10.0) & (np.abs(e) > 1e-3)
        expected = two_fmus.t[late][-1] - 10.0 if late.any() else 0.0
        assert got[f"monitor.recovery_time[{j}]"] == pytest.approx(expected, abs=1e-9)
    assert not got["diverged"]


def test_the_laws_order_as_in_the_paper_by_the_monitor_alone():
    rmse = {
        law: run_closed_loop({"controller.law": code, "plant.fault": 2})["monitor.rmse[1]"]
        for law, code in packaged.LAWS.items()
    }
    # Table 2's ordering, CTC >> CTC-ESO > proposed (the paper: CTC-ESO about 2.5x the proposed).
    assert rmse["CTC"] > 5 * rmse["CTC_ESO"] and rmse["CTC_ESO"] > 2 * rmse["Proposed"], rmse


def test_a_diverging_run_is_flagged():
    # A fault ten times the paper's with plain CTC: the error leaves any sensible bound.
    got = run_closed_loop(
        {"controller.law": 1, "plant.fault": 2, "plant.abrupt.theta[1]": -80.0, "monitor.divergence_bound": 0.01},
        stop=15.0,
    )
    assert got["diverged"]
