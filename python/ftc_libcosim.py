"""The same closed loop under libcosim (libcosimpy), a second, independent FMI importer.

libcosim's fixed-step master steps all slaves from t_k to t_k+1 and only then transfers
connected values, so the controller sees q(t_k) one step late relative to ftc_master's loop
(and the torque reaches the plant one step late). The tests measure what that does.

libcosim ignores FMI 2.0 Enumeration variables (it warns and drops them), so `law` and `fault`
keep their start values under it: the proposed law, no fault.
"""

from __future__ import annotations

import numpy as np
from fmpy import read_model_description
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

import ftc_master as master

NANOS = 1_000_000_000


def _vrs(path):
    return {v.name: v.valueReference for v in read_model_description(str(path)).modelVariables}


def closed_loop(h: float = 1e-3, stop_time: float = 30.0):
    """Returns (t, q[2 x n], q_des[2 x n]) sampled by libcosim after every step."""
    log_output_level(CosimLogLevel.WARNING)
    cv, pv = _vrs(master.CONTROLLER_FMU), _vrs(master.PLANT_FMU)
    ex = CosimExecution.from_step_size(step_size=int(round(h * NANOS)))
    ctrl = ex.add_local_slave(CosimLocalSlave(fmu_path=str(master.CONTROLLER_FMU), instance_name="controller"))
    plant = ex.add_local_slave(CosimLocalSlave(fmu_path=str(master.PLANT_FMU), instance_name="plant"))
    for j in ("1", "2"):
        ex.connect_real_variables(plant, pv[f"q[{j}]"], ctrl, cv[f"q[{j}]"])
        ex.connect_real_variables(ctrl, cv[f"tau[{j}]"], plant, pv[f"tau[{j}]"])
    steps = int(round(stop_time / h))
    observer = CosimObserver.create_time_series(buffer_size=steps + 2)
    ex.add_observer(observer)
    watched = [(plant, pv["q[1]"]), (plant, pv["q[2]"]), (ctrl, cv["q_des[1]"]), (ctrl, cv["q_des[2]"])]
    for slave, vr in watched:
        observer.start_time_series(slave, value_reference=vr, variable_type=CosimVariableType.REAL)
    if not ex.simulate_until(target_time=int(round(stop_time * NANOS))):
        raise RuntimeError("libcosim could not run the closed loop")
    series = []
    for slave, vr in watched:
        # libcosimpy returns (time points, step numbers, values).
        times, _, values = observer.time_series_real_samples(slave, value_reference=vr, from_step=0,
                                                             sample_count=steps + 1)
        series.append(np.asarray(values))
        t = np.asarray(times) / NANOS
    return t, np.stack(series[:2]), np.stack(series[2:])


def rmse(t, q, q_des, start: float = 3.0):
    mask = t >= start - 1e-9
    return np.sqrt(np.mean((q - q_des)[:, mask] ** 2, axis=1))
