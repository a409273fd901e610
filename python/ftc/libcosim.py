"""The same closed loop under libcosim (libcosimpy), a second, independent FMI importer.

libcosim's fixed-step master steps all slaves from t_k to t_k+1 and only then transfers
connected values, so the controller sees q(t_k) one step late relative to ftc.master's loop
(and the torque reaches the plant one step late). The tests measure what that does.

The selectors are Integer parameters, which libcosim sets (it ignores FMI 2.0 Enumerations):
`controller_values` and `plant_values` are applied as initial values. The FMUs are checked whole
(ftc.archive) before libcosim unpacks them. With input_delay = 1 the
controller compensates the one-sample transfer delay.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from ftc import archive, paths

NANOS = 1_000_000_000


def _initial_values(ex, slave, variables, values):
    for name, value in (values or {}).items():
        v = variables[name]
        if v.type == "Real":
            ex.real_initial_value(slave, v.valueReference, float(value))
        elif v.type == "Integer":
            ex.integer_initial_value(slave, v.valueReference, int(value))
        elif v.type == "Boolean":
            ex.boolean_initial_value(slave, v.valueReference, bool(value))
        else:
            raise TypeError(f"{name}: type {v.type} is not supported")


def closed_loop(
    h: float = 1e-3,
    stop_time: float = 30.0,
    controller_values: dict | None = None,
    plant_values: dict | None = None,
    controller_fmu: Path | str | None = None,
    plant_fmu: Path | str | None = None,
):
    """The controller and the plant (default: the paper's FMI 2.0 FMUs of ftc.paths) wired for
    every joint of the controller (plant q[i] -> controller q[i], controller tau[i] -> plant
    tau[i]). Returns (t, q[n x samples], q_des[n x samples]) sampled by libcosim after every step."""
    log_output_level(CosimLogLevel.WARNING)
    controller_fmu = Path(controller_fmu or paths.fmu("Arm", "controller"))
    plant_fmu = Path(plant_fmu or paths.fmu("Arm", "plant"))
    # Checked whole before libcosim unpacks them.
    cv, pv = ({v.name: v for v in archive.model_description(f).modelVariables} for f in (controller_fmu, plant_fmu))
    joints = 0
    while f"q[{joints + 1}]" in cv:
        joints += 1
    ex = CosimExecution.from_step_size(step_size=int(round(h * NANOS)))
    ctrl = ex.add_local_slave(CosimLocalSlave(fmu_path=str(controller_fmu), instance_name="controller"))
    plant = ex.add_local_slave(CosimLocalSlave(fmu_path=str(plant_fmu), instance_name="plant"))
    _initial_values(ex, ctrl, cv, controller_values)
    _initial_values(ex, plant, pv, plant_values)
    for j in range(1, joints + 1):
        ex.connect_real_variables(plant, pv[f"q[{j}]"].valueReference, ctrl, cv[f"q[{j}]"].valueReference)
        ex.connect_real_variables(ctrl, cv[f"tau[{j}]"].valueReference, plant, pv[f"tau[{j}]"].valueReference)
    steps = int(round(stop_time / h))
    observer = CosimObserver.create_time_series(buffer_size=steps + 2)
    ex.add_observer(observer)
    watched = [(plant, pv[f"q[{j}]"].valueReference) for j in range(1, joints + 1)]
    watched += [(ctrl, cv[f"q_des[{j}]"].valueReference) for j in range(1, joints + 1)]
    for slave, vr in watched:
        observer.start_time_series(slave, value_reference=vr, variable_type=CosimVariableType.REAL)
    if not ex.simulate_until(target_time=int(round(stop_time * NANOS))):
        raise RuntimeError("libcosim could not run the closed loop")
    series = []
    for slave, vr in watched:
        # libcosimpy returns (time points, step numbers, values).
        times, _, values = observer.time_series_real_samples(
            slave, value_reference=vr, from_step=0, sample_count=steps + 1
        )
        series.append(np.asarray(values))
        t = np.asarray(times) / NANOS
    return t, np.stack(series[:joints]), np.stack(series[joints:])


def rmse(t, q, q_des, start: float = 3.0):
    mask = t >= start - 1e-9
    return np.sqrt(np.mean((q - q_des)[:, mask] ** 2, axis=1))
