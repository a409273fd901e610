"""ecos (PyPI `ecospy`, pinned in requirements.txt) as a host of the FMUs and the SSP.

ecospy 0.7.2's libecosc.so needs libtbb.so.12, has no RUNPATH, and the wheel declares no
dependency, so `import ecospy` fails unless a TBB is on the loader's path. requirements.txt pins
PyPI's `tbb`, which installs libtbb.so.12 into the environment's lib/ (off that path). `load()`
finds it through the `tbb` distribution's file list and loads it with RTLD_GLOBAL before importing
ecospy, so libecosc.so's NEEDED entry is already satisfied: no LD_LIBRARY_PATH, no system TBB.

What ecos does (0.7.2, read in its source, measured in tests/python/test_ecos.py):

- Its fixed-step master steps every instance from t_k, then transfers connected values, then
  sets them and reads the outputs again: the torque the plant applies over [t_k, t_k+1) was
  read before the controller received q(t_k). A Jacobi master: the closed loop needs the
  controller's input_delay = 1 (the SSP's case2_jacobi).
- It ignores the status of every call, and shows an FMU's log messages only at log level debug.
- FMI 3.0: it takes every variable for a scalar (it ignores <Dimension>) and gets and sets one
  value per value reference, all the Float64 of an instance in one call. With an array among
  them the call is wrong (nValues counts every element): the FMU refuses it with fmi3Error,
  which ends the instance, and ecos reads 0.0 for every Float64 of it from the second step on.
  The FMU cannot tell which element was meant; the FMI 3.0 FMUs without arrays
  (target/fmu3/scalars/, every element its own scalar) are what ecos can host.
- `Function "fmi3GetVersion" is not provided by this FMU` at load: its fmi4c binds the fmi3*
  functions only when the instance is created, and ecos asks for the version before; the FMU
  exports it.
"""

from __future__ import annotations

import ctypes
import importlib.metadata
import sys
from pathlib import Path

import numpy as np

from ftc import archive

TBB = "tbb12.dll" if sys.platform == "win32" else "libtbb.so.12"
_ecospy = None


def _tbb_library() -> Path | None:
    """PyPI tbb's libtbb.so.12 (tbb12.dll), wherever pip put it; None without that package."""
    try:
        files = importlib.metadata.distribution("tbb").files or []
    except importlib.metadata.PackageNotFoundError:
        return None
    for f in files:
        if Path(str(f)).name == TBB:
            path = Path(f.locate()).resolve()
            if path.exists():
                return path
    return None


def load():
    """The ecospy module, imported once with PyPI tbb's library preloaded (RuntimeError naming what
    is missing and what to do otherwise)."""
    global _ecospy
    if _ecospy is None:
        library = _tbb_library()
        if library is not None:
            ctypes.CDLL(str(library), mode=ctypes.RTLD_GLOBAL)
        try:
            import ecospy
        except ImportError as e:
            raise RuntimeError(
                f"ecos cannot be loaded ({e}); PyPI tbb's {TBB}: "
                f"{library or 'not installed'}. Install the pinned ecospy and tbb: "
                "`bash scripts/setup.sh` (or `pip install -r requirements.txt`)"
            ) from None
        except OSError as e:
            raise RuntimeError(
                f"ecos' library does not load: {e}; PyPI tbb's {TBB}: {library or 'not installed'}. "
                "Install the pinned tbb: `bash scripts/setup.sh` (or `pip install -r requirements.txt`)"
            ) from None
        ecospy.EcosLib.set_log_level("warn")
        _ecospy = ecospy
    return _ecospy


def fmi_version(fmu: Path | str) -> str:
    return archive.model_description(fmu, validate=False).fmiVersion


def has_arrays(fmu: Path | str) -> bool:
    """Whether the FMU declares a variable with a <Dimension> (FMI 3.0 arrays)."""
    return any(getattr(v, "dimensions", None) for v in archive.model_description(fmu, validate=False).modelVariables)


def set_value(sim, identifier: str, value):
    """Sets `identifier` (`instance::variable`) by the type of `value`: bool, int or float."""
    if isinstance(value, (bool, np.bool_)):
        sim.set_bool(identifier, bool(value))
    elif isinstance(value, (int, np.integer)):
        sim.set_integer(identifier, int(value))
    else:
        sim.set_real(identifier, float(value))


# fmpy's type names of both FMI versions -> the EcosSimulation getter and the column's dtype.
_GETTERS = {
    "Real": ("get_real", float),
    "Float64": ("get_real", float),
    "Integer": ("get_integer", np.int32),
    "Int32": ("get_integer", np.int32),
    "Boolean": ("get_bool", bool),
}


def run(
    sim, outputs: dict, duration: float, step: float, parameter_set: str | None = None, start_time: float = 0.0
) -> np.ndarray:
    """Initialises `sim` (an EcosSimulation, values already set) at start_time with the named
    parameter set, takes round(duration / step) steps and reads `outputs` (ecos identifier
    `instance::variable` -> fmpy type name: Real, Integer, Boolean or FMI 3.0's Float64, Int32)
    after every step. Returns a structured array: `time` (ecos' own clock, a sum of steps) and one
    column per output, one row per step. ecos ignores statuses, so a call it could not make shows
    only in the values (and in its log at level debug)."""
    unknown = {n: t for n, t in outputs.items() if t not in _GETTERS}
    if unknown:
        raise ValueError(f"outputs {unknown}: ecos reads only {', '.join(_GETTERS)} here")
    if not sim.init(start_time, parameter_set):
        raise RuntimeError(f"ecos could not initialise the simulation: {load().EcosLib.get_last_error()}")
    getters = [(n, getattr(sim, _GETTERS[t][0])) for n, t in outputs.items()]
    steps = int(round(duration / step))
    result = np.empty(steps, dtype=[("time", float)] + [(n, _GETTERS[t][1]) for n, t in outputs.items()])
    for k in range(steps):
        result["time"][k] = sim.step(1)
        for name, get in getters:
            result[name][k] = get(name)
    sim.terminate()
    return result


def _types(fmu: Path | str) -> dict:
    """The FMU's variables' types by name, after the FMU is checked whole (ecos unpacks it)."""
    return {v.name: v.type for v in archive.model_description(fmu, validate=False).modelVariables}


def simulate_fmu(
    fmu: Path | str, outputs: list, stop_time: float = 1.0, step: float = 1e-3, values: dict | None = None
) -> np.ndarray:
    """One FMU in ecos from t = 0: `values` (variable -> value, typed: bool, int or float) set
    before initialisation, `outputs` (variable names) read after every step, each with the getter
    of its type. An FMI 3.0 array is a name like any other: ecos reads one value of it (see the
    module)."""
    types = _types(fmu)
    missing = [n for n in [*outputs, *(values or {})] if n not in types]
    if missing:
        raise ValueError(f"{Path(fmu).name} has no variables {missing}")
    ecospy = load()
    with ecospy.EcosSimulationStructure() as structure:
        structure.add_model("fmu", str(fmu))
        with ecospy.EcosSimulation(structure=structure, step_size=step) as sim:
            for name, value in (values or {}).items():
                set_value(sim, f"fmu::{name}", value)
            result = run(sim, {f"fmu::{n}": types[n] for n in outputs}, stop_time, step)
    result.dtype.names = ("time", *outputs)
    return result


def closed_loop(
    controller_fmu: Path | str,
    plant_fmu: Path | str,
    stop_time: float = 30.0,
    step: float = 1e-3,
    controller_values: dict | None = None,
    plant_values: dict | None = None,
) -> np.ndarray:
    """The two FMUs wired by hand in ecos (plant.q[i] -> controller.q[i], controller.tau[i] ->
    plant.tau[i], for every joint of the controller): FMI 2.0, or FMI 3.0 without arrays
    (target/fmu3/scalars/). Records plant.q[i], controller.q_des[i] and controller.tau[i] after
    every step, as ftc.ssp.simulate_ecos does. FMUs with FMI 3.0 arrays are refused: ecos reads
    and writes an array as one value (see the module)."""
    for fmu in (controller_fmu, plant_fmu):
        if has_arrays(fmu):
            raise ValueError(
                f"{Path(fmu).name} is FMI {fmi_version(fmu)} with arrays: ecos 0.7.2 gets and sets one value per "
                "value reference, so it cannot wire the arrays q and tau; use the FMI 3.0 FMUs without arrays "
                "(target/fmu3/scalars) or the FMI 2.0 FMUs (target/fmu)"
            )
    types = _types(controller_fmu)
    _types(plant_fmu)  # checked whole before ecos unpacks it
    joints = 0
    while f"q[{joints + 1}]" in types:
        joints += 1
    ecospy = load()
    with ecospy.EcosSimulationStructure() as structure:
        structure.add_model("controller", str(controller_fmu))
        structure.add_model("plant", str(plant_fmu))
        for i in range(1, joints + 1):
            structure.make_real_connection(f"plant::q[{i}]", f"controller::q[{i}]")
            structure.make_real_connection(f"controller::tau[{i}]", f"plant::tau[{i}]")
        with ecospy.EcosSimulation(structure=structure, step_size=step) as sim:
            for instance, values in (("controller", controller_values), ("plant", plant_values)):
                for name, value in (values or {}).items():
                    set_value(sim, f"{instance}::{name}", value)
            outputs = {
                f"{c}::{v}[{i}]": "Real"
                for c, v in (("plant", "q"), ("controller", "q_des"), ("controller", "tau"))
                for i in range(1, joints + 1)
            }
            result = run(sim, outputs, stop_time, step)
    result.dtype.names = ("time", *(n.replace("::", ".") for n in outputs))
    return result
