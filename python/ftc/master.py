"""A plain fixed-step co-simulation master for the ftc-fmu FMUs, driven through fmpy.

At each communication point t_k (docs/equations.md, "The master loop"):
get plant q -> set controller q -> get controller tau -> set plant tau -> doStep both to t_k + h.
The reproduction script and the tests use this module, as a user's own script would.

`closed_loop` runs a controller and a plant of this project (the paper's cases on ArmPlant by
default, a robot's FMUs of any joint count alike), naming the law and the fault as the model
descriptions list their codes; `simulate` runs the same loop against any FMI 2.0 or 3.0
co-simulation plant with Real outputs q[i] and Real inputs tau[i] (or names mapped onto those),
optionally with an external reference computed in Python. Every FMU is checked whole
(ftc.archive) before its description is read or it is unpacked; the default FMUs are those of
ftc.paths (FTC_FMU_DIR), every function takes its own.

Both take FMI 3.0 co-simulation FMUs too (target/fmu3, or any with the same variables): there the
per-joint signals are arrays (q with <Dimension start="n"/>), which this module still names by
element, q[1] … q[n], and reads and writes through fmi3GetFloat64/fmi3SetFloat64 on the array's
value reference. An FMI 2.0 run makes exactly the calls it always made.
"""

from __future__ import annotations

import contextlib
import re
import shutil
import tempfile
import weakref
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from ftc import archive, paths

# Where a controller FMU carries its tuning presets, as SSP parameter sets of its own variables.
PRESETS_FOLDER = "resources/presets/"

# A selector's codes as its description lists them: "Control law: 1 = CTC (...), 2 = CTC_ESO (...)".
_CODE = re.compile(r"(?:^|[:,;]\s*)(-?\d+) = ([A-Za-z][A-Za-z0-9_]*)(?=\s*(?:\(|,|;|$))")


def description_of(fmu_or_description):
    """fmpy's ModelDescription of an FMU (checked whole first, ftc.archive), or the one given."""
    if isinstance(fmu_or_description, (str, Path)):
        return archive.model_description(fmu_or_description)
    return fmu_or_description


def selector(fmu_or_description, variable: str) -> dict:
    """The codes of an Integer (or Enumeration) selector by name, as the model description gives
    them: {"CTC": 1, "CTC_ESO": 2, "Proposed": 3} for ArmController's `law`. An Enumeration's
    items, else the description's "N = name" list, which must name every code from min to max.
    ValueError if the variable is missing or names no codes."""
    md = description_of(fmu_or_description)
    found = {v.name: v for v in md.modelVariables}.get(variable)
    if found is None:
        raise ValueError(f"{md.modelName}: no variable {variable!r}")
    codes = selector_codes(found)
    if not codes:
        raise ValueError(f"{md.modelName}: {variable!r} names no codes in its description ({found.description!r})")
    return codes


def selector_codes(variable) -> dict:
    """{name: code} of an fmpy ModelVariable that is a selector, or {} if it is none."""
    declared = variable.declaredType
    if getattr(declared, "items", None):
        return {i.name: int(i.value) for i in declared.items}
    if variable.type not in ("Integer", "Int32", "Enumeration") or not variable.description:
        return {}
    codes = {name: int(code) for code, name in _CODE.findall(variable.description)}
    low = variable.min if variable.min is not None else getattr(declared, "min", None)
    high = variable.max if variable.max is not None else getattr(declared, "max", None)
    if low is None or high is None or sorted(codes.values()) != list(range(int(low), int(high) + 1)):
        return {}  # a partial list is prose, not a selector's codes
    return codes


def code(fmu_or_description, variable: str, value) -> int:
    """A selector's value as its FMU takes it: a name it lists (ValueError naming the others), or a code."""
    if isinstance(value, str):
        codes = selector(fmu_or_description, variable)
        if value not in codes:
            listed = ", ".join(f"{k} = {v}" for k, v in codes.items())
            raise ValueError(f"{variable} = {value!r} is none of its names: {listed}")
        return codes[value]
    return int(value)


def preset_carrier(controller_fmu: Path | str | None = None) -> Path:
    """The FMU whose resources/presets/ apply to a controller: its own, or for a controller that
    carries none (a robot's: the same tuning parameters) the paper's ArmController.fmu beside it."""
    fmu = Path(controller_fmu or paths.fmu(paths.ARM, "controller"))
    if _own_presets(fmu):
        return fmu
    paper = fmu.parent / f"{paths.ARM}{paths.ROLES['controller']}.fmu"
    return paper if paper != fmu and paper.is_file() else fmu


def _own_presets(fmu: Path) -> list:
    checked = archive.check_fmu(fmu)
    return [
        n[len(PRESETS_FOLDER) : -len(".ssv")]
        for n in checked.members
        if n.startswith(PRESETS_FOLDER) and n.endswith(".ssv") and "/" not in n[len(PRESETS_FOLDER) :]
    ]


def presets(controller_fmu: Path | str | None = None) -> list:
    """The names of the presets that apply to a controller FMU (default the paper's), in the order
    its carrier holds them (`preset_carrier`: resources/presets/<name>.ssv)."""
    return _own_presets(preset_carrier(controller_fmu))


_SSV_VALUE = {
    "Real": float,
    "Integer": int,
    "Enumeration": None,  # an item's name: resolved through the variable's type
    "Boolean": lambda s: {"true": True, "1": True, "false": False, "0": False}[s.strip()],
}


def load_preset(name_or_path: str | Path, fmu: Path | str | None = None) -> dict:
    """The parameter values of a preset for the controller FMU `fmu` (default the paper's): a name
    of `presets(fmu)` (resources/presets/<name>.ssv of its `preset_carrier`), or the path of an
    .ssv file (read with fmpy's read_ssv), each value checked to name a variable of `fmu`.
    Enumeration values, which SSV gives by item name, become the FMU's integer values.
    ValueError naming the preset and the parameter otherwise."""
    from fmpy.ssp.ssd import read_ssv

    fmu = Path(fmu or paths.fmu("Arm", "controller"))
    path = Path(name_or_path)
    if path.suffix:
        if not path.is_file():
            raise ValueError(f"preset {str(name_or_path)!r}: no such .ssv file")
        if path.stat().st_size > archive.MAX_XML_BYTES:
            raise ValueError(f"preset {path}: larger than the {archive.MAX_XML_BYTES >> 20} MiB of a parameter set")
        where, read = str(path), lambda: read_ssv(str(path), validate=False)
    else:
        carrier = preset_carrier(fmu)
        names = _own_presets(carrier)
        if str(name_or_path) not in names:
            raise ValueError(
                f"no preset {str(name_or_path)!r} in {carrier.name}: its presets are {', '.join(names) or 'none'}"
            )
        resource = f"{PRESETS_FOLDER}{name_or_path}.ssv"
        where, read = f"{carrier}:{resource}", lambda: read_ssv(str(carrier), resource=resource, validate=False)
    try:
        parameter_set = read()
    except Exception as e:  # lxml's XMLSyntaxError: not a parameter set
        raise ValueError(f"preset {where}: not an SSP parameter set ({type(e).__name__}: {e})") from None
    variables = {v.name: v for v in description_of(fmu).modelVariables}
    values = {}
    for p in parameter_set.parameters:
        v = variables.get(p.name)
        if v is None:
            raise ValueError(f"preset {where}: {p.name!r} is no variable of {fmu.name}")
        if p.type not in _SSV_VALUE or p.value is None:
            raise ValueError(f"preset {where}: {p.name!r} has no ssv:Real, ssv:Integer, ssv:Enumeration or ssv:Boolean")
        try:
            if p.type == "Enumeration":
                values[p.name] = selector_codes(v)[p.value]
            else:
                values[p.name] = _SSV_VALUE[p.type](p.value)
        except (KeyError, ValueError):
            raise ValueError(f"preset {where}: {p.name!r} = {p.value!r} is no ssv:{p.type} value of it") from None
    return values


def outputs(fmu_or_description, kind: str = "Real") -> list:
    """The names of an FMU's outputs of a type ("Real" covers FMI 3.0's Float64), FMI 3.0 arrays
    as their elements q[1] ... q[n], in the model description's order."""
    md = description_of(fmu_or_description)
    variables = _elements(md) if is_fmi3(md) else {v.name: v for v in md.modelVariables}
    return [n for n, v in variables.items() if v.causality == "output" and v.type == kind]


def is_fmi3(description) -> bool:
    return description.fmiVersion.startswith("3.")


# FMI 3.0 types under the FMI 2.0 names this module checks variables by.
_FMI2_TYPE = {"Float64": "Real", "Float32": "Real", "Int32": "Integer", "Boolean": "Boolean"}


@dataclass(frozen=True)
class Element:
    """An FMI 3.0 variable, or one element of an FMI 3.0 array, under its FMI 2.0 name (q[1] is
    element 0 of the array q): what the checks and the loop of this module need of a variable."""

    name: str
    type: str  # "Real", "Integer", "Boolean" (FMI 2.0's names)
    causality: str
    variability: str
    valueReference: int  # the FMI 3.0 variable's (the whole array's)
    index: int | None  # the element's position in the array; None for a scalar
    size: int  # how many values the FMI 3.0 variable holds
    declaredType: object = None


def _elements(description) -> dict:
    """The variables of an FMI 3.0 description by FMI 2.0 name: arrays of one dimension unrolled
    into base[1] … base[n], scalars as they are; the independent variable left out."""
    out = {}
    for v in description.modelVariables:
        if v.causality == "independent":
            continue
        kind = _FMI2_TYPE.get(v.type, v.type)
        dims = [int(d.start) for d in v.dimensions]
        if len(dims) > 1:
            raise ValueError(f"{v.name}: arrays of {len(dims)} dimensions are not supported")
        if not dims:
            out[v.name] = Element(v.name, kind, v.causality, v.variability, v.valueReference, None, 1)
            continue
        for i in range(dims[0]):
            name = f"{v.name}[{i + 1}]"
            out[name] = Element(name, kind, v.causality, v.variability, v.valueReference, i, dims[0])
    return out


class Refs:
    """FMI 3.0 value references for a list of element names: the variables to read or write
    (each once, in order of first mention), how many values they hold, and where each named
    element sits among those values."""

    def __init__(self, elements: list):
        self.vrs, offsets, self.n = [], {}, 0
        for e in elements:
            if e.valueReference not in offsets:
                offsets[e.valueReference] = self.n
                self.vrs.append(e.valueReference)
                self.n += e.size
        self.take = [offsets[e.valueReference] + (e.index or 0) for e in elements]
        # Whole variables in order: the values need no picking.
        self.whole = self.take == list(range(self.n))

    def __len__(self):
        return len(self.take)


class Interface:
    """An FMU's model description, variables by name: what can be checked before instantiating.
    For FMI 3.0, `variables` names array elements as FMI 2.0 does (see Element)."""

    def __init__(self, fmu_path: Path | str, description=None):
        self.path = Path(fmu_path)
        self.description = description or archive.model_description(self.path)
        self.fmi3 = is_fmi3(self.description)
        self.variables = (
            _elements(self.description) if self.fmi3 else {v.name: v for v in self.description.modelVariables}
        )


def unzip_for(owner, fmu_path, under: str | None = None) -> str:
    """The FMU unzipped into a fresh temporary folder (in `under`, else the system's) that goes
    with `owner` as `owner.remove_unzipped`: removed when that is called (`free`), when `owner` is
    garbage-collected, or at the latest when Python exits, so that instances never freed (a failed
    test, a dropped engine) leave no copy. The FMU is checked whole first (ftc.archive)."""
    directory = tempfile.mkdtemp(dir=under)
    owner.remove_unzipped = weakref.finalize(owner, shutil.rmtree, directory, ignore_errors=True)
    try:
        return archive.extract_fmu(fmu_path, directory)
    except BaseException:
        owner.remove_unzipped()
        raise


class Slave:
    """One instance of an FMU, with values set and read by variable name.

    FMI 2.0 or 3.0, by the FMU's description. `vrs(names)` gives what `get_reals` and
    `set_reals` take: the value references (FMI 2.0; get_reals and set_reals are then fmpy's
    getReal and setReal), or a Refs of the arrays holding the named elements (FMI 3.0).
    `logger`: fmpy's callbacks (FMI 2.0) or logMessage function (FMI 3.0)."""

    def __init__(self, fmu_path: Path | str, instance_name: str, logger=None, description=None):
        self.path = Path(fmu_path)
        self.description = description or archive.model_description(self.path)
        self.fmi3 = is_fmi3(self.description)
        self.variables = (
            _elements(self.description) if self.fmi3 else {v.name: v for v in self.description.modelVariables}
        )
        self._unzipped = unzip_for(self, self.path)
        slave = FMU3Slave if self.fmi3 else FMU2Slave
        self.fmu = slave(
            guid=self.description.guid,
            unzipDirectory=self._unzipped,
            modelIdentifier=self.description.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        if self.fmi3:
            self.fmu.instantiate(loggingOn=False, logMessage=logger)
            self.get_reals, self.set_reals = self._get_float64, self._set_float64
        else:
            self.fmu.instantiate(loggingOn=False, callbacks=logger)
            self.get_reals, self.set_reals = self.fmu.getReal, self.fmu.setReal
        self._times = (0.0, None)

    def vrs(self, names):
        if self.fmi3:
            return Refs([self.variables[n] for n in names])
        return [self.variables[n].valueReference for n in names]

    def _get_float64(self, refs: Refs) -> list:
        values = self.fmu.getFloat64(refs.vrs, refs.n)
        return values if refs.whole else [values[i] for i in refs.take]

    def _set_float64(self, refs: Refs, values):
        if refs.whole:
            self.fmu.setFloat64(refs.vrs, [float(x) for x in values])
            return
        # Some elements of an array: FMI 3.0 sets an array whole, so the others keep their values.
        current = self.fmu.getFloat64(refs.vrs, refs.n)
        for i, x in zip(refs.take, values):
            current[i] = float(x)
        self.fmu.setFloat64(refs.vrs, current)

    def set(self, values: dict):
        """Sets values by name, each through the getter of its type."""
        if self.fmi3:
            return self._set_fmi3(values)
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

    def _set_fmi3(self, values: dict):
        """FMI 3.0: the named elements of each variable together, one set per variable."""
        by_variable = {}
        for name, value in values.items():
            e = self.variables[name]
            by_variable.setdefault(e.valueReference, (e, {}))[1][e.index or 0] = value
        for vr, (e, given) in by_variable.items():
            if e.type == "Real":
                get, put, cast = self.fmu.getFloat64, self.fmu.setFloat64, float
            elif e.type == "Integer":
                get, put, cast = self.fmu.getInt32, self.fmu.setInt32, int
            elif e.type == "Boolean":
                get, put, cast = self.fmu.getBoolean, self.fmu.setBoolean, bool
            else:
                raise TypeError(f"{e.name}: type {e.type} is not supported")
            current = get([vr], e.size) if len(given) < e.size else [None] * e.size
            for i, value in given.items():
                current[i] = cast(value)
            put([vr], current)

    def setup(self, start_time: float = 0.0, stop_time: float | None = None):
        """The experiment's start and stop time: fmi2SetupExperiment now, or (FMI 3.0) the
        arguments of fmi3EnterInitializationMode later."""
        if self.fmi3:
            self._times = (start_time, stop_time)
        else:
            self.fmu.setupExperiment(startTime=start_time, stopTime=stop_time)

    def enter_initialisation(self):
        if self.fmi3:
            self.fmu.enterInitializationMode(startTime=self._times[0], stopTime=self._times[1])
        else:
            self.fmu.enterInitializationMode()

    def initialise(self, values: dict | None = None, start_time: float = 0.0, stop_time: float | None = None):
        """Sets up the experiment, sets `values` and passes through initialisation: ready to step."""
        self.setup(start_time, stop_time)
        self.set(values or {})
        self.enter_initialisation()
        self.fmu.exitInitializationMode()
        return self

    def free(self):
        """Terminates where the instance is stepping (after an error only freeing is legal) and frees it."""
        with contextlib.suppress(FMICallException):
            self.fmu.terminate()
        self.fmu.freeInstance()
        self.remove_unzipped()


@dataclass
class Run:
    """Time series of one closed-loop run, sampled at every communication point."""

    t: np.ndarray
    plant: dict = field(default_factory=dict)  # plant output name -> samples
    controller: dict = field(default_factory=dict)  # controller output name -> samples
    q_names: tuple = ()  # the plant's joint positions, joint 1 first

    @property
    def joints(self) -> int:
        return len(self.q_names)

    def rmse(self, start: float = 3.0, measured: bool = True) -> np.ndarray:
        """RMSE per joint of q - q_des over t >= start (the paper's Table 2 metric), of the
        measured q (as the paper, whose sensor is ideal) or of the true one (q_true[i])."""
        mask = self.t >= start - 1e-9
        q = "q" if measured else "q_true"
        e = np.stack([self.plant[f"{q}[{i}]"] - self.controller[f"q_des[{i}]"] for i in range(1, self.joints + 1)])
        return np.sqrt(np.mean(e[:, mask] ** 2, axis=1))

    def tracking_rmse(self, start: float = 0.0, stop: float | None = None) -> np.ndarray:
        """RMSE per joint of the plant's q[i] (under its own name, `q_names`) minus the
        controller's q_des[i], over start <= t <= stop (to the end when stop is None)."""
        missing = [n for n in self.q_names if n not in self.plant]
        missing += [f"controller q_des[{i}]" for i in range(1, self.joints + 1) if f"q_des[{i}]" not in self.controller]
        if missing:
            raise ValueError(f"tracking_rmse needs {missing} in the record")
        mask = self.t >= start - 1e-9
        if stop is not None:
            mask &= self.t <= stop + 1e-9
        if not mask.any():
            raise ValueError(f"no sample in [{start}, {stop}]: the run covers [{self.t[0]}, {self.t[-1]}]")
        e = np.stack([self.plant[q] - self.controller[f"q_des[{i}]"] for i, q in enumerate(self.q_names, 1)])[:, mask]
        return np.sqrt(np.mean(e**2, axis=1))

    def columns(self) -> dict:
        return {"t": self.t, **self.plant, **self.controller}


def run_loop(
    ctrl: Slave, plant: Slave, vr_plant_out, vr_ctrl_q, vr_ctrl_out, vr_plant_tau, h: float, steps: int, delay: int = 0
):
    """The master loop proper for n = len(vr_ctrl_q) joints: the first n plant outputs read feed
    the controller's inputs, the first n controller outputs read feed the plant's. Returns both
    output logs, one row per t_k.

    delay = 1 models a one-sample computation delay: the torque computed at t_k is applied over
    [t_k+1, t_k+2), and zero torque over the first step. The controller is not told."""
    return _exchange(ctrl, plant, vr_plant_out, vr_ctrl_q, vr_ctrl_out, vr_plant_tau, h, steps, delay=delay)


def _exchange(
    ctrl: Slave,
    plant: Slave,
    vr_plant_out,
    vr_ctrl_q,
    vr_ctrl_out,
    vr_plant_tau,
    h: float,
    steps: int,
    delay: int = 0,
    start_time: float = 0.0,
    reference=None,
    vr_ctrl_ref=None,
):
    """run_loop for n = len(vr_ctrl_q) joints: the first n plant outputs read are the positions,
    the first n controller outputs read the torques. With `reference` (t -> q_ref, qdot_ref,
    qddot_ref), those 3n values are set on `vr_ctrl_ref` after q and before tau is read."""
    n = len(vr_ctrl_q)
    plant_log = np.empty((steps + 1, len(vr_plant_out)))
    ctrl_log = np.empty((steps + 1, len(vr_ctrl_out)))
    pending = [[0.0] * n] * delay
    # fmpy's getReal/setReal (FMI 2.0), or a Slave's array accessors (FMI 3.0).
    plant_get, plant_set = _accessors(plant)
    ctrl_get, ctrl_set = _accessors(ctrl)
    for k in range(steps + 1):
        t = start_time + k * h
        plant_log[k] = y = plant_get(vr_plant_out)
        ctrl_set(vr_ctrl_q, y[:n])
        if reference is not None:
            ctrl_set(vr_ctrl_ref, _reference_values(reference, t, n))
        ctrl_log[k] = u = ctrl_get(vr_ctrl_out)
        if k == steps:
            break
        pending.append(u[:n])
        plant_set(vr_plant_tau, pending.pop(0))
        for s in (ctrl, plant):
            try:
                s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            except FMICallException as e:
                if hasattr(e, "add_note"):  # Python 3.11: say which FMU refused, keep the exception
                    e.add_note(
                        f"{s.path.name} (instance {s.fmu.instanceName!r}) refused the step from t = {t} of {h} s"
                    )
                raise
    return plant_log, ctrl_log


def _accessors(slave):
    """How the loop reads and writes a slave's Reals: a Slave's get_reals/set_reals, or for any
    other object with an fmpy FMU 2.0 as .fmu (ftc.sweep.worker's), that FMU's getReal/setReal."""
    get = getattr(slave, "get_reals", None)
    return (get, slave.set_reals) if get is not None else (slave.fmu.getReal, slave.fmu.setReal)


def _reference_values(reference, t: float, n: int) -> list:
    """q_ref, qdot_ref, qddot_ref of the callable at t, flattened, each checked to have n entries."""
    parts = reference(t)
    if len(parts) != 3:
        raise ValueError(f"reference({t}) must return (q_ref, qdot_ref, qddot_ref), got {len(parts)} items")
    values = []
    for what, part in zip(("q_ref", "qdot_ref", "qddot_ref"), parts):
        part = [float(x) for x in np.ravel(part)]
        if len(part) != n:
            raise ValueError(f"reference({t}): {what} has {len(part)} entries, the controller has {n} joints")
        values += part
    return values


def closed_loop(
    law: str | int = "Proposed",
    fault: str | int = "abrupt",
    h: float = 1e-3,
    stop_time: float = 30.0,
    controller_values: dict | None = None,
    plant_values: dict | None = None,
    controller_fmu: Path | str | None = None,
    plant_fmu: Path | str | None = None,
    preset: str | None = None,
    delay: int = 0,
) -> Run:
    """Runs a controller FMU and a plant FMU of this project (default: the paper's ArmController.fmu
    and ArmPlant.fmu in ftc.paths.fmu_dir(); a robot's of any joint count alike) from t = 0 to
    stop_time with communication step h, recording every Real output of both. `law` and `fault`
    are the selectors' names as the model descriptions list them ("CTC", "CTC_ESO", "Proposed";
    "none", "incipient", "abrupt") or their codes; `preset` names a controller parameter set
    (load_preset) applied first; `controller_values` and `law` win over it; `delay` is the
    computation delay in samples (see run_loop)."""
    controller_fmu = Path(controller_fmu or paths.fmu("Arm", "controller"))
    plant_fmu = Path(plant_fmu or paths.fmu("Arm", "plant"))
    controller, plant = archive.model_description(controller_fmu), archive.model_description(plant_fmu)
    return simulate(
        controller_fmu,
        plant_fmu,
        stop_time=stop_time,
        h=h,
        controller_values={
            **(load_preset(preset, controller_fmu) if preset else {}),
            "law": code(controller, "law", law),
            **(controller_values or {}),
        },
        plant_values={"fault": code(plant, "fault", fault), **(plant_values or {})},
        record={"plant": outputs(plant), "controller": outputs(controller)},
        delay=delay,
        descriptions=(controller, plant),
    )


# The controller's side of the wiring: its inputs and outputs per joint.
_CONTROLLER_Q, _CONTROLLER_TAU = "q[{i}]", "tau[{i}]"
_CONTROLLER_REFERENCE = ("q_ref[{i}]", "qdot_ref[{i}]", "qddot_ref[{i}]")
_EXTERNAL_REFERENCE = 2  # the controller's `reference` enumeration: paper 1, external 2


def _describe(slave: Slave, role: str) -> str:
    return f"{role} FMU {slave.path.name} (model {slave.description.modelName!r})"


def _reals(slave: Slave, causality: str | None) -> list:
    return [
        v.name for v in slave.variables.values() if v.type == "Real" and (causality is None or v.causality == causality)
    ]


def _check_real(slave: Slave, role: str, name: str, causality: str | None, why: str):
    """Raises ValueError unless `slave` has a Real variable `name` of that causality (None: any)."""
    v = slave.variables.get(name)
    if v is not None and v.type == "Real" and (causality is None or v.causality == causality):
        return
    kind = f"Real {causality}" if causality else "Real variable"
    found = "" if v is None else f" ({name!r} is a {v.type} {v.causality})"
    have = _reals(slave, causality)
    raise ValueError(
        f"{_describe(slave, role)} has no {kind} {name!r} ({why}){found}; "
        f"its {kind}s are: {', '.join(have) if have else 'none'}"
    )


def _count(slave: Slave, pattern: str, causality: str) -> int:
    """How many of pattern.format(i=1), (i=2), ... are Real variables of that causality, in a row."""
    n = 0
    while (
        (v := slave.variables.get(pattern.format(i=n + 1))) is not None
        and v.type == "Real"
        and v.causality == causality
    ):
        n += 1
    return n


def _plant_names(plant: Slave, names: dict | None, n: int, controller_label: str) -> dict:
    """The plant's names of q[1..n] (outputs) and tau[1..n] (inputs), from `names`:
    {"q": "theta_{i}" or [...], "tau": "torque_{i}" or [...]}; a missing key keeps q[{i}] / tau[{i}]."""
    names = dict(names or {})
    unknown = set(names) - {"q", "tau"}
    if unknown:
        raise ValueError(
            f"names: unknown keys {sorted(unknown)}; the keys are 'q' (plant outputs) and 'tau' (plant inputs)"
        )
    out = {}
    for key, causality, default in (("q", "output", "q[{i}]"), ("tau", "input", "tau[{i}]")):
        spec = names.get(key, default)
        if isinstance(spec, str):
            if "{i}" not in spec:
                raise ValueError(
                    f"names[{key!r}] = {spec!r}: a pattern must contain '{{i}}' (the joint, from 1), "
                    f"or give a list of {n} names"
                )
            listed = [spec.format(i=i) for i in range(1, n + 1)]
            found = _count(plant, spec, causality)
            if found == 0:
                _check_real(
                    plant, "plant", listed[0], causality, f"the {key} of joint 1, from names[{key!r}] = {spec!r}"
                )
            if found != n:
                have = ", ".join(_reals(plant, causality))
                raise ValueError(
                    f"{_describe(plant, 'plant')} has {found} joints by its Real {causality}s {spec!r} "
                    f"({', '.join(spec.format(i=i) for i in range(1, found + 1))}), but {controller_label} "
                    f"has {n}: the joint counts must match (its Real {causality}s are: {have})"
                )
        else:
            listed = [str(x) for x in spec]
            if len(listed) != n:
                raise ValueError(
                    f"names[{key!r}] lists {len(listed)} plant variables, but {controller_label} has {n} "
                    f"joints: the joint counts must match"
                )
            for i, name in enumerate(listed, 1):
                _check_real(plant, "plant", name, causality, f"the {key} of joint {i}, from names[{key!r}]")
        out[key] = listed
    return out


def simulate(
    controller_fmu: Path | str,
    plant_fmu: Path | str,
    *,
    stop_time: float = 30.0,
    h: float = 1e-3,
    controller_values: dict | None = None,
    plant_values: dict | None = None,
    joints: int | None = None,
    names: dict | None = None,
    reference: Callable[[float], tuple] | None = None,
    record: dict | None = None,
    start_time: float = 0.0,
    delay: int = 0,
    descriptions: tuple | None = None,
) -> Run:
    """The controller FMU against any FMI 2.0 or 3.0 co-simulation plant (either FMU of either
    version), from start_time to stop_time with communication step h, in run_loop's order at
    every t_k: get plant q -> set controller q
    -> (set the reference) -> get controller tau -> set plant tau -> doStep controller, doStep plant.
    During initialisation the controller's q is set from the plant's (the observer starts there).

    - joints: the number of joints n, if given checked against the controller's q[1..n] inputs.
    - names: the plant's variables, if not its Real outputs q[i] and Real inputs tau[i]:
      {"q": "theta_{i}", "tau": "torque_{i}"} (i = 1..n) or explicit lists of n names.
    - reference: None = the controller's built-in reference; or a callable t -> (q_ref, qdot_ref,
      qddot_ref), each n floats: the controller's `reference` is set to external (2) and its
      q_ref[i], qdot_ref[i], qddot_ref[i] are set at every t_k (and during initialisation).
    - record: {"plant": [...], "controller": [...]} Real variables logged at every t_k; a side left
      out keeps its default (plant: its q's; controller: tau[i], q_des[i], e[i]).
    - delay: as in run_loop (samples of computation delay, zero torque meanwhile).

    - descriptions: the two FMUs' model descriptions, if already read (ftc.archive.model_description).

    Returns a Run (t, plant, controller, q_names = the plant's q's): run.tracking_rmse(start, stop)."""
    if reference is not None and not callable(reference):
        raise TypeError(
            f"reference must be None (the controller's built-in one) or a callable t -> "
            f"(q_ref, qdot_ref, qddot_ref), not {type(reference).__name__}"
        )
    # Every name is checked on the model descriptions, before anything is instantiated.
    ci, pi = (Interface(f, d) for f, d in zip((controller_fmu, plant_fmu), descriptions or (None, None)))
    n = _count(ci, _CONTROLLER_Q, "input")
    controller_label = _describe(ci, "controller")
    if n == 0:
        _check_real(ci, "controller", _CONTROLLER_Q.format(i=1), "input", "its joint positions q[i]")
    if joints is not None and joints != n:
        raise ValueError(
            f"joints = {joints}, but {controller_label} has {n} (inputs q[1..{n}]): the joint counts must match"
        )
    ctrl_q = [_CONTROLLER_Q.format(i=i) for i in range(1, n + 1)]
    ctrl_tau = [_CONTROLLER_TAU.format(i=i) for i in range(1, n + 1)]
    for i, name in enumerate(ctrl_tau, 1):
        _check_real(ci, "controller", name, "output", f"the torque of joint {i}")
    wiring = _plant_names(pi, names, n, controller_label)

    ctrl_values = dict(controller_values or {})
    ctrl_ref = []
    if reference is not None:
        if ctrl_values.get("reference", _EXTERNAL_REFERENCE) != _EXTERNAL_REFERENCE:
            raise ValueError(
                f"controller_values sets reference = {ctrl_values['reference']}, but a reference "
                f"callable needs the external one ({_EXTERNAL_REFERENCE})"
            )
        if "reference" not in ci.variables:
            raise ValueError(f"{controller_label} has no parameter 'reference' to select an external reference")
        ctrl_values["reference"] = _EXTERNAL_REFERENCE
        ctrl_ref = [p.format(i=i) for p in _CONTROLLER_REFERENCE for i in range(1, n + 1)]
        for name in ctrl_ref:
            _check_real(ci, "controller", name, "input", "an external reference input")
        ref_start = _reference_values(reference, start_time, n)  # checked before anything is instantiated

    record = dict(record or {})
    unknown = set(record) - {"plant", "controller"}
    if unknown:
        raise ValueError(f"record: unknown keys {sorted(unknown)}; the keys are 'plant' and 'controller'")
    plant_rec = list(dict.fromkeys(record.get("plant", wiring["q"])))
    ctrl_rec = list(
        dict.fromkeys(record.get("controller", [f"{p}[{i}]" for p in ("tau", "q_des", "e") for i in range(1, n + 1)]))
    )
    for name in plant_rec:
        _check_real(pi, "plant", name, None, "in record['plant']")
    for name in ctrl_rec:
        _check_real(ci, "controller", name, None, "in record['controller']")
    # What the loop reads: the wired variables first, then the rest of the record.
    plant_read = wiring["q"] + [x for x in plant_rec if x not in wiring["q"]]
    ctrl_read = ctrl_tau + [x for x in ctrl_rec if x not in ctrl_tau]

    if not h > 0.0 or not stop_time >= start_time:
        raise ValueError(f"need h > 0 and stop_time >= start_time, got h = {h}, [{start_time}, {stop_time}]")

    ctrl = Slave(ci.path, "controller", description=ci.description)
    try:
        plant = Slave(pi.path, "plant", description=pi.description)
    except BaseException:
        ctrl.free()
        raise
    try:
        for s in (ctrl, plant):
            s.setup(start_time, stop_time)
        ctrl.set(ctrl_values)
        plant.set(plant_values or {})
        for s in (ctrl, plant):
            s.enter_initialisation()
        vr_plant_q, vr_ctrl_q = plant.vrs(wiring["q"]), ctrl.vrs(ctrl_q)
        # The observer starts at the measured position: x_hat1(0) = q(0).
        ctrl.set_reals(vr_ctrl_q, plant.get_reals(vr_plant_q))
        if reference is not None:
            ctrl.set_reals(ctrl.vrs(ctrl_ref), ref_start)
        for s in (ctrl, plant):
            s.fmu.exitInitializationMode()

        steps = int(round((stop_time - start_time) / h))
        plant_log, ctrl_log = _exchange(
            ctrl,
            plant,
            plant.vrs(plant_read),
            vr_ctrl_q,
            ctrl.vrs(ctrl_read),
            plant.vrs(wiring["tau"]),
            h,
            steps,
            delay=delay,
            start_time=start_time,
            reference=reference,
            vr_ctrl_ref=ctrl.vrs(ctrl_ref),
        )
        return Run(
            t=start_time + np.arange(steps + 1) * h,
            plant={name: plant_log[:, plant_read.index(name)] for name in plant_rec},
            controller={name: ctrl_log[:, ctrl_read.index(name)] for name in ctrl_rec},
            q_names=tuple(wiring["q"]),
        )
    finally:
        ctrl.free()
        plant.free()
