"""Both FMUs under libcosim (libcosimpy), a second, independent importer."""

import numpy as np
from fmpy import read_model_description
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

import arm_reference as arm
import ftc_libcosim
import ftc_master as master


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
    values = run_alone(master.PLANT_FMU, ["q[1]", "qdot[1]"], stop=0.2)
    assert values["q[1]"] < -0.01 and values["qdot[1]"] < -0.1


def test_controller_alone_under_libcosim_reports_the_reference():
    values = run_alone(master.CONTROLLER_FMU, ["q_des[1]", "q_des[2]"], stop=1.0)
    xd = arm.desired(1.0)[0]
    assert np.allclose([values["q_des[1]"], values["q_des[2]"]], xd, atol=1e-12)


def test_closed_loop_under_libcosim_is_stable_but_pays_for_its_one_step_transfer():
    # libcosim ignores Enumeration variables (it warns), so `law` and `fault` keep their start
    # values there: the proposed law, no fault. Compare with the same run through fmpy.
    t, q, q_des = ftc_libcosim.closed_loop()
    libcosim = ftc_libcosim.rmse(t, q, q_des)
    fmpy = master.closed_loop(law="Proposed", fault="none").rmse()
    print(f"RMSE libcosim {libcosim}, fmpy {fmpy}, ratio {libcosim / fmpy}")
    assert np.all(np.isfinite(q)) and t[-1] > 29.9
    assert np.all(libcosim < 1e-2), "the loop must still track"
    # The delayed transfer costs accuracy; if this ever stops holding, libcosim changed its
    # master and the README's note on it must be revisited.
    assert np.all(libcosim > 5 * fmpy)
