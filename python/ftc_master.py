"""A plain fixed-step co-simulation master for the ftc-fmu FMUs, driven through fmpy.

At each communication point t_k (EQUATIONS.md, "How the paper's numbers are computed"):
get plant q -> set controller q -> get controller tau -> set plant tau -> doStep both to t_k + h.
The reproduction script and the tests use this module, as a user's own script would.
"""

from __future__ import annotations

import shutil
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

LAWS = {"CTC": 1, "CTC_ESO": 2, "Proposed": 3}
FAULTS = {"none": 0, "incipient": 1, "abrupt": 2}
CASES = {1: "incipient", 2: "abrupt"}

PLANT_OUTPUTS = ["q[1]", "q[2]", "qdot[1]", "qdot[2]", "zeta[1]", "zeta[2]", "kappa[1]", "kappa[2]"]
CONTROLLER_OUTPUTS = ["tau[1]", "tau[2]", "q_hat[1]", "q_hat[2]", "qdot_hat[1]", "qdot_hat[2]",
                      "zeta_hat[1]", "zeta_hat[2]", "q_des[1]", "q_des[2]", "e[1]", "e[2]"]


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

    def rmse(self, start: float = 3.0) -> np.ndarray:
        """RMSE per joint of q - q_des over t >= start (the paper's Table 2 metric)."""
        mask = self.t >= start - 1e-9
        e = np.stack([self.plant["q[1]"] - self.controller["q_des[1]"],
                      self.plant["q[2]"] - self.controller["q_des[2]"]])[:, mask]
        return np.sqrt(np.mean(e ** 2, axis=1))

    def columns(self) -> dict:
        return {"t": self.t, **self.plant, **self.controller}


def run_loop(ctrl: Slave, plant: Slave, vr_plant_out, vr_ctrl_q, vr_ctrl_out, vr_plant_tau, h: float, steps: int):
    """The master loop proper: the first two plant outputs feed the controller's inputs, the
    first two controller outputs feed the plant's. Returns both output logs, one row per t_k."""
    plant_log = np.empty((steps + 1, len(vr_plant_out)))
    ctrl_log = np.empty((steps + 1, len(vr_ctrl_out)))
    for k in range(steps + 1):
        t = k * h
        plant_log[k] = y = plant.fmu.getReal(vr_plant_out)
        ctrl.fmu.setReal(vr_ctrl_q, y[:2])
        ctrl_log[k] = u = ctrl.fmu.getReal(vr_ctrl_out)
        if k == steps:
            break
        plant.fmu.setReal(vr_plant_tau, u[:2])
        ctrl.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        plant.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    return plant_log, ctrl_log


def closed_loop(law: str = "Proposed", fault: str = "abrupt", h: float = 1e-3, stop_time: float = 30.0,
                controller_values: dict | None = None, plant_values: dict | None = None,
                controller_fmu: Path = CONTROLLER_FMU, plant_fmu: Path = PLANT_FMU) -> Run:
    """Runs the paper's loop from t = 0 to stop_time with communication step h."""
    ctrl = Slave(controller_fmu, "controller")
    plant = Slave(plant_fmu, "plant")
    try:
        for s in (ctrl, plant):
            s.fmu.setupExperiment(startTime=0.0, stopTime=stop_time)
        ctrl.set({"law": LAWS[law], **(controller_values or {})})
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
                                       vr_plant_tau, h, steps)
        return Run(t=np.arange(steps + 1) * h,
                   plant={n: plant_log[:, i] for i, n in enumerate(PLANT_OUTPUTS)},
                   controller={n: ctrl_log[:, i] for i, n in enumerate(CONTROLLER_OUTPUTS)})
    finally:
        ctrl.free()
        plant.free()
