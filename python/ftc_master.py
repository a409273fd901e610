"""A plain fixed-step co-simulation master for the ftc-fmu FMUs, driven through fmpy.

At each communication point t_k (docs/equations.md, "The master loop"):
get plant q -> set controller q -> get controller tau -> set plant tau -> doStep both to t_k + h.
The reproduction script and the tests use this module, as a user's own script would.
"""

from __future__ import annotations

import shutil
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[1]
FMU_DIR = ROOT / "target" / "fmu"
CONTROLLER_FMU = FMU_DIR / "ArmController.fmu"
PLANT_FMU = FMU_DIR / "ArmPlant.fmu"

PRESETS_DIR = ROOT / "presets"
PRESETS = ("paper", "paper_lpf", "quiet", "balanced", "precise")

LAWS = {"CTC": 1, "CTC_ESO": 2, "Proposed": 3}
FAULTS = {"none": 0, "incipient": 1, "abrupt": 2}
CASES = {1: "incipient", 2: "abrupt"}

PLANT_OUTPUTS = ["q[1]", "q[2]", "q_true[1]", "q_true[2]", "qdot[1]", "qdot[2]", "zeta[1]", "zeta[2]", "kappa[1]", "kappa[2]"]
CONTROLLER_OUTPUTS = ["tau[1]", "tau[2]", "q_hat[1]", "q_hat[2]", "qdot_hat[1]", "qdot_hat[2]",
                      "zeta_hat[1]", "zeta_hat[2]", "q_des[1]", "q_des[2]", "e[1]", "e[2]"]


def load_preset(name_or_path: str | Path, fmu: Path = CONTROLLER_FMU) -> dict:
    """The parameter values of an SSP parameter set (.ssv): a preset name from presets/ or a path.
    Enumeration values, which SSV gives by item name, become the FMU's integer values."""
    path = Path(name_or_path)
    if not path.suffix:
        path = PRESETS_DIR / f"{name_or_path}.ssv"
    items = {t.name: {i.name: int(i.value) for i in t.items} for t in read_model_description(str(fmu)).typeDefinitions}
    declared = {v.name: v.declaredType.name for v in read_model_description(str(fmu)).modelVariables if v.declaredType}
    ns = {"ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
    values = {}
    for p in ET.parse(path).getroot().iterfind("ssv:Parameters/ssv:Parameter", ns):
        (typed,) = list(p)
        kind, value = typed.tag.split("}")[1], typed.get("value")
        if kind == "Real":
            values[p.get("name")] = float(value)
        elif kind == "Enumeration":
            values[p.get("name")] = items[declared[p.get("name")]][value]
        elif kind == "Boolean":
            values[p.get("name")] = value in ("true", "1")
        else:
            values[p.get("name")] = int(value)
    return values


class Slave:
    """One instance of an FMU, with values set and read by variable name."""

    def __init__(self, fmu_path: Path | str, instance_name: str, logger=None):
        self.path = Path(fmu_path)
        self.description = read_model_description(str(self.path))
        self.variables = {v.name: v for v in self.description.modelVariables}
        self._unzipped = extract(str(self.path))
        self.fmu = FMU2Slave(guid=self.description.guid, unzipDirectory=self._unzipped,
                             modelIdentifier=self.description.coSimulation.modelIdentifier,
                             instanceName=instance_name)
        self.fmu.instantiate(loggingOn=False, callbacks=logger)

    def vrs(self, names):
        return [self.variables[n].valueReference for n in names]

    def set(self, values: dict):
        """Sets values by name, each through the getter of its type."""
        for name, value in values.items():
            v = self.variables[name]
            if v.type == "Real":
                self.fmu.setReal([v.valueReference], [float(value)])
            elif v.type in ("Integer", "Enumeration"):
                self.fmu.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            else:
                raise TypeError(f"{name}: type {v.type} is not supported")

    def initialise(self, values: dict | None = None, start_time: float = 0.0, stop_time: float | None = None):
        """Sets up the experiment, sets `values` and passes through initialisation: ready to step."""
        self.fmu.setupExperiment(startTime=start_time, stopTime=stop_time)
        self.set(values or {})
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        return self

    def free(self):
        """Terminates where the instance is stepping (after an error only freeing is legal) and frees it."""
        try:
            self.fmu.terminate()
        except FMICallException:
            pass
        self.fmu.freeInstance()
        shutil.rmtree(self._unzipped, ignore_errors=True)


@dataclass
class Run:
    """Time series of one closed-loop run, sampled at every communication point."""
    t: np.ndarray
    plant: dict = field(default_factory=dict)       # plant output name -> samples
    controller: dict = field(default_factory=dict)  # controller output name -> samples

    def rmse(self, start: float = 3.0, measured: bool = True) -> np.ndarray:
        """RMSE per joint of q - q_des over t >= start (the paper's Table 2 metric), of the
        measured q (as the paper, whose sensor is ideal) or of the true one."""
        mask = self.t >= start - 1e-9
        q = "q" if measured else "q_true"
        e = np.stack([self.plant[f"{q}[1]"] - self.controller["q_des[1]"],
                      self.plant[f"{q}[2]"] - self.controller["q_des[2]"]])[:, mask]
        return np.sqrt(np.mean(e ** 2, axis=1))

    def columns(self) -> dict:
        return {"t": self.t, **self.plant, **self.controller}


def run_loop(ctrl: Slave, plant: Slave, vr_plant_out, vr_ctrl_q, vr_ctrl_out, vr_plant_tau, h: float, steps: int,
             delay: int = 0):
    """The master loop proper: the first two plant outputs feed the controller's inputs, the
    first two controller outputs feed the plant's. Returns both output logs, one row per t_k.

    delay = 1 models a one-sample computation delay: the torque computed at t_k is applied over
    [t_k+1, t_k+2), and zero torque over the first step. The controller is not told."""
    plant_log = np.empty((steps + 1, len(vr_plant_out)))
    ctrl_log = np.empty((steps + 1, len(vr_ctrl_out)))
    pending = [[0.0, 0.0]] * delay
    for k in range(steps + 1):
        t = k * h
        plant_log[k] = y = plant.fmu.getReal(vr_plant_out)
        ctrl.fmu.setReal(vr_ctrl_q, y[:2])
        ctrl_log[k] = u = ctrl.fmu.getReal(vr_ctrl_out)
        if k == steps:
            break
        pending.append(u[:2])
        plant.fmu.setReal(vr_plant_tau, pending.pop(0))
        ctrl.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        plant.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    return plant_log, ctrl_log


def closed_loop(law: str = "Proposed", fault: str = "abrupt", h: float = 1e-3, stop_time: float = 30.0,
                controller_values: dict | None = None, plant_values: dict | None = None,
                controller_fmu: Path = CONTROLLER_FMU, plant_fmu: Path = PLANT_FMU, preset: str | None = None,
                delay: int = 0) -> Run:
    """Runs the paper's loop from t = 0 to stop_time with communication step h. `preset` names a
    controller parameter set (presets/*.ssv) applied first; `controller_values` and `law` win over
    it; `delay` is the computation delay in samples (see run_loop)."""
    ctrl = Slave(controller_fmu, "controller")
    plant = Slave(plant_fmu, "plant")
    try:
        for s in (ctrl, plant):
            s.fmu.setupExperiment(startTime=0.0, stopTime=stop_time)
        ctrl.set({**(load_preset(preset, controller_fmu) if preset else {}), "law": LAWS[law], **(controller_values or {})})
        plant.set({"fault": FAULTS[fault], **(plant_values or {})})
        for s in (ctrl, plant):
            s.fmu.enterInitializationMode()
        vr_plant_q, vr_ctrl_q = plant.vrs(["q[1]", "q[2]"]), ctrl.vrs(["q[1]", "q[2]"])
        vr_plant_tau = plant.vrs(["tau[1]", "tau[2]"])
        # The observer starts at the measured position: x_hat1(0) = q(0).
        ctrl.fmu.setReal(vr_ctrl_q, plant.fmu.getReal(vr_plant_q))
        for s in (ctrl, plant):
            s.fmu.exitInitializationMode()

        steps = int(round(stop_time / h))
        plant_log, ctrl_log = run_loop(ctrl, plant, plant.vrs(PLANT_OUTPUTS), vr_ctrl_q, ctrl.vrs(CONTROLLER_OUTPUTS),
                                       vr_plant_tau, h, steps, delay)
        return Run(t=np.arange(steps + 1) * h,
                   plant={n: plant_log[:, i] for i, n in enumerate(PLANT_OUTPUTS)},
                   controller={n: ctrl_log[:, i] for i, n in enumerate(CONTROLLER_OUTPUTS)})
    finally:
        ctrl.free()
        plant.free()
