"""Both FMUs under libcosim (libcosimpy), a second, independent importer."""

import numpy as np
import pytest
from fmpy import read_model_description
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

import arm_reference as arm
import packaged
from ftc import libcosim, master


def run_alone(fmu, names, stop=1.0, h=1e-3):
    vrs = {v.name: v.valueReference for v in read_model_description(str(fmu)).modelVariables}
    ex = CosimExecution.from_step_size(step_size=int(h * 1e9))
    slave = ex.add_local_slave(CosimLocalSlave(fmu_path=str(fmu), instance_name=fmu.stem))
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    assert ex.simulate_until(target_time=int(stop * 1e9))
    return dict(zip(names, observer.last_real_values(slave, [vrs[n] for n in names])))


def test_plant_alone_under_libcosim_falls_under_gravity():
    # With no torque the arm swings down from q = 0 (horizontal): joint 1 accelerates negative.
    values = run_alone(packaged.PLANT, ["q[1]", "qdot[1]"], stop=0.2)
    assert values["q[1]"] < -0.01 and values["qdot[1]"] < -0.1


def test_controller_alone_under_libcosim_reports_the_reference():
    values = run_alone(packaged.CONTROLLER, ["q_des[1]", "q_des[2]"], stop=1.0)
    xd = arm.desired(1.0)[0]
    assert np.allclose([values["q_des[1]"], values["q_des[2]"]], xd, atol=1e-12)


@pytest.mark.slow  # a study over many runs of 30 s (scripts/test.sh runs it; `-m "not slow"` skips it)
@pytest.mark.parametrize("preset", [None, "balanced"])
def test_under_libcosim_input_delay_1_recovers_the_gauss_seidel_accuracy(preset):
    """libcosim sets the Integer selectors (law, fault, input_delay) and transfers values after
    every slave stepped (Jacobi): the torque applied over [t_k, t_k+1) comes from q(t_k-1).
    Uncompensated, the proposed law pays for it; with input_delay = 1 the controller predicts
    over the delay and tracks as through ftc_master's Gauss-Seidel loop (target: 1.1x)."""
    values = {**(master.load_preset(preset) if preset else {}), "law": 3}
    reference = master.closed_loop(law="Proposed", fault="abrupt", preset=preset).rmse()
    ratios = {}
    for delay in (0, 1):
        t, q, q_des = libcosim.closed_loop(
            controller_values={**values, "input_delay": delay}, plant_values={"fault": 2}
        )
        assert np.all(np.isfinite(q)) and t[-1] > 29.9
        ratios[delay] = libcosim.rmse(t, q, q_des) / reference
    print(f"preset {preset}: RMSE ratio libcosim/ftc_master, input_delay 0: {ratios[0]}, 1: {ratios[1]}")
    assert np.all(ratios[1] <= 1.1), ratios
    if preset is None:
        # The paper's high-gain observer fed a torque other than the applied one: the cost the
        # option removes (about 17-30x here). If this stops holding, libcosim changed its master.
        assert np.all(ratios[0] > 5)
