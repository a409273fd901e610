"""Scenario sweeps: thousands of closed-loop runs from a TOML spec, on Dask.

    bash scripts/sweep.sh SPEC [--resume | --overwrite] [--scheduler ADDRESS] [--workers N] [--batch N]

A spec (sweeps/*.toml; the format is in sweeps/README.md) names the FMU path (`closed_loop`:
ArmClosedLoop.fmu stepped in a few large steps, its metrics computed inside the FMU at every
1 ms tick; `two_fmus`: ArmController.fmu + ArmPlant.fmu through ftc_master's loop, the metrics
computed here from the 1 ms samples), fixed settings, grids and random draws over any
`controller.*` / `plant.*` parameter. Every run gets a stable id (a hash of its scenario and its
settings); results go to results/sweeps/<name>/: runs.parquet/ (one part per flush, each written
atomically), summary.md and the plots (sweep_report.py).

Execution: a dask.distributed LocalCluster with one single-threaded worker process per core, or
an existing cluster (--scheduler). The FMUs and this module are shipped to the workers (a worker
plugin writes the FMUs into each worker's local directory, new and restarted workers included),
so workers need only the Python packages of requirements.txt. Each worker keeps one instance
(two on the two-FMU path) for its lifetime and fmi2Resets it between runs; runs go in batches.
"""

from __future__ import annotations

import argparse
import difflib
import hashlib
import itertools
import json
import math
import os
import shutil
import signal
import sys
import threading
import time
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from distributed import WorkerPlugin

sys.path.insert(0, str(Path(__file__).resolve().parent))
import ftc_master as master  # noqa: E402

RESULTS = master.ROOT / "results" / "sweeps"
PATHS = ("closed_loop", "two_fmus")
SPEC_KEYS = {"name", "description", "fmu", "stop_time", "step", "metrics", "batch", "monitor", "fixed", "grid",
             "random", "scenario", "plots"}
SCENARIO_KEYS = {"name", "fmu", "stop_time", "step", "metrics", "fixed", "grid", "random"}
MONITOR = {"start": 3.0, "recovery_bound": 1e-3, "divergence_bound": 1.0}
METRIC_SOURCES = ("auto", "fmu", "samples")
# Selectors that may be given by name.
NAMED = {"controller.law": master.LAWS, "plant.fault": master.FAULTS}
LAW_NAMES = {v: k for k, v in master.LAWS.items()}
# Settings that are not FMU variables.
PSEUDO = {"preset": "a preset name (presets/*.ssv) or a path to an .ssv file",
          "master.delay": "the fmpy master's computation delay in samples (two_fmus only)"}
JOINTS = (1, 2)
PER_JOINT = ("rmse", "max_error", "peak_torque", "torque_noise", "recovery_time")
# Per-run summary: RMS over the joints for the RMS-type metrics (as tuning.py), the worst joint for the others.
SUMMARY_RULE = {"rmse": "rms", "torque_noise": "rms", "max_error": "max", "peak_torque": "max", "recovery_time": "max"}
METRICS = (*PER_JOINT, "diverged")
STATUS = {0: "OK", 1: "Warning", 2: "Discard", 3: "Error", 4: "Fatal", 5: "Pending"}
NOISE_WINDOW = 51  # tuning.py's moving average
WINDOW_ROUNDING = 1e-9


class SpecError(ValueError):
    """A bad spec: the file, the key and why. Raised before any run starts."""

    def __init__(self, file, key: str, why: str):
        self.file, self.key, self.why = str(file), key, why
        super().__init__(f"{file}: {key}: {why}" if key else f"{file}: {why}")


# ----------------------------------------------------------------------------------------------
# The spec
# ----------------------------------------------------------------------------------------------

@dataclass
class Var:
    name: str
    type: str
    start: object
    causality: str
    variability: str


def _variables(fmu: Path, prefix: str = "") -> dict:
    from fmpy import read_model_description
    out = {}
    for v in read_model_description(str(fmu)).modelVariables:
        start = v.start
        if start is not None:
            start = {"Real": float, "Integer": int, "Enumeration": int}.get(v.type, lambda s: s in ("true", "1", True))(start)
        out[prefix + v.name] = Var(prefix + v.name, "Integer" if v.type == "Enumeration" else v.type, start,
                                   v.causality, v.variability)
    return out


_CATALOGUES: dict = {}


def catalogue(path: str, fmus: dict) -> dict:
    """The variables a spec can name on a path: `controller.<name>`, `plant.<name>` (and monitor.*)."""
    key = (path, tuple(sorted((k, str(v)) for k, v in fmus.items())))
    if key not in _CATALOGUES:
        if path == "closed_loop":
            _CATALOGUES[key] = _variables(fmus["closed_loop"])
        else:
            _CATALOGUES[key] = {**_variables(fmus["controller"], "controller."), **_variables(fmus["plant"], "plant.")}
    return _CATALOGUES[key]


def has_monitor(variables: dict) -> bool:
    return all(f"monitor.{m}[{j}]" in variables for m in PER_JOINT for j in JOINTS) and "monitor.diverged" in variables


@dataclass
class Scenario:
    name: str
    fmu: str
    stop_time: float
    step: float | None
    metrics: str
    fixed: dict            # name -> value (selectors by number)
    grid: dict             # name -> list of values
    random: dict           # name -> (distribution, parameters)
    count: int | None
    seed: int


@dataclass
class Run:
    index: int
    run_id: str
    scenario: str
    fmu: str
    stop_time: float
    step: float
    metrics: str           # "fmu" or "samples"
    settings: dict         # every FMU variable set, in order: preset, fixed, varied
    varied: dict           # the varied settings (columns), pseudo-settings included
    preset: str
    delay: int
    fault_onset: float

    def payload(self, catalogue_: dict, monitor: dict) -> dict:
        return {"run_id": self.run_id, "index": self.index, "fmu": self.fmu, "stop_time": self.stop_time,
                "step": self.step, "metrics": self.metrics, "delay": self.delay, "fault_onset": self.fault_onset,
                "monitor": monitor,
                "settings": [(n, catalogue_[n].type, v) for n, v in self.settings.items()]}


@dataclass
class Spec:
    file: Path
    name: str
    description: str
    monitor: dict
    batch: int | None
    scenarios: list
    runs: list
    fmus: dict
    varied: dict = field(default_factory=dict)      # column name -> type ("Real", "Integer", "Boolean", "String")
    plots: dict = field(default_factory=dict)
    text: str = ""

    @property
    def fingerprint(self) -> str:
        return hashlib.sha256(self.text.encode()).hexdigest()[:16]

    def describe_varied(self) -> list:
        """Lines saying what each scenario varies."""
        lines = []
        for s in self.scenarios:
            named = lambda k, v: [{c: n for n, c in NAMED[k].items()}.get(x, x) for x in v] if k in NAMED else v  # noqa: E731
            parts = [f"`{k}` ∈ {_fmt_list(named(k, v))}" for k, v in s.grid.items()]
            parts += [f"`{k}` ~ {d}({', '.join(_fmt(x) for x in p)})" for k, (d, p) in s.random.items()]
            if s.count:
                parts.append(f"{s.count} draws (seed {s.seed})")
            lines.append(f"{s.name}: " + ("; ".join(parts) if parts else "nothing varied"))
        return lines


def display(name: str, value) -> str:
    """A setting as a spec would give it: selectors by name."""
    if name in NAMED:
        return next((n for n, c in NAMED[name].items() if c == value), str(value))
    return _fmt(value)


def _fmt(x) -> str:
    return f"{x:.6g}" if isinstance(x, float) else str(x)


def _fmt_list(values) -> str:
    values = list(values)
    shown = ", ".join(_fmt(v) for v in values[:8])
    return "{" + shown + (f", … ({len(values)} values)" if len(values) > 8 else "") + "}"


class _Key(str):
    """A key path already written out, e.g. grid."plant.m2"[1]: joined as it is."""


def _key(*parts) -> _Key:
    """The TOML path of a key: _key("grid", "plant.m2", 1) -> grid."plant.m2"[1]."""
    out = ""
    for p in parts:
        if isinstance(p, _Key):
            out += ("." if out and p and not p.startswith("[") else "") + p
        elif isinstance(p, int):
            out += f"[{p}]"
        else:
            p = str(p)
            bare = p.replace("_", "").replace("-", "").isalnum()
            out += ("." if out else "") + (p if bare else json.dumps(p))
    return _Key(out)


def _typename(value) -> str:
    return {bool: "a Boolean", int: "an Integer", float: "a Real", str: "a string"}.get(type(value), type(value).__name__)


def _check_value(file, key, name: str, var: Var | None, value, path: str):
    """The value as the FMU takes it (selector names become their numbers), or SpecError."""
    if name == "preset":
        if not isinstance(value, str):
            raise SpecError(file, key, f"a preset is a name (presets/*.ssv) or a path to an .ssv file, not {_typename(value)}")
        _preset_path(file, key, value)
        return value
    if name == "master.delay":
        if path != "two_fmus":
            raise SpecError(file, key, "master.delay is the fmpy master's computation delay: it needs fmu = \"two_fmus\" "
                                       "(the closed-loop FMU wires controller and plant without a delay)")
        if isinstance(value, bool) or not isinstance(value, int) or value < 0:
            raise SpecError(file, key, f"master.delay is a number of samples, an Integer >= 0, not {value!r}")
        return value
    if var.type == "Real":
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise SpecError(file, key, f"{name} is a Real; {value!r} is {_typename(value)}")
        return float(value)
    if var.type == "Integer":
        if isinstance(value, str) and name in NAMED:
            if value not in NAMED[name]:
                raise SpecError(file, key, f"{value!r} is not a {name} name; the names are "
                                           f"{', '.join(f'{k} = {v}' for k, v in NAMED[name].items())}")
            return NAMED[name][value]
        if isinstance(value, bool) or not isinstance(value, int):
            names = f" or one of the names {', '.join(NAMED[name])}" if name in NAMED else ""
            raise SpecError(file, key, f"{name} is an Integer{names}; {value!r} is {_typename(value)}")
        return value
    if var.type == "Boolean":
        if not isinstance(value, bool):
            raise SpecError(file, key, f"{name} is a Boolean (true or false); {value!r} is {_typename(value)}")
        return value
    raise SpecError(file, key, f"{name} is a {var.type}: sweeps set Real, Integer and Boolean parameters")


def _check_name(file, key, name: str, variables: dict, path: str) -> Var | None:
    if name in PSEUDO:
        return None
    var = variables.get(name)
    fmu = "ArmClosedLoop.fmu" if path == "closed_loop" else "ArmController.fmu + ArmPlant.fmu"
    if var is None:
        if not (name.startswith("controller.") or name.startswith("plant.")):
            raise SpecError(file, key, f"unknown variable {name!r}: parameters are named controller.<name> or "
                                       f"plant.<name> (or {', '.join(PSEUDO)})")
        settable = [n for n, v in variables.items() if v.causality == "parameter"]
        close = difflib.get_close_matches(name, settable, n=3)
        raise SpecError(file, key, f"unknown variable: {fmu} has no parameter {name!r}"
                                   + (f" (close: {', '.join(close)})" if close else ""))
    if name.startswith("monitor."):
        raise SpecError(file, key, f"{name}: the monitor's settings go in the [monitor] table")
    if var.causality != "parameter":
        raise SpecError(file, key, f"{name} is {'a calculated parameter' if var.causality == 'calculatedParameter' else f'an {var.causality}'}"
                                   ", not a parameter a sweep can set")
    return var


def _preset_path(file, key, value: str) -> Path:
    p = Path(value)
    candidates = [master.PRESETS_DIR / f"{value}.ssv"] if not p.suffix else [Path(file).parent / p, master.ROOT / p, p]
    for c in candidates:
        if c.is_file():
            return c
    raise SpecError(file, key, f"no preset {value!r}: the presets are {', '.join(master.PRESETS)} (presets/*.ssv), "
                               "or give a path to an .ssv file")


def _range_values(file, key, name, var, table: dict, path: str) -> list:
    unknown = set(table) - {"start", "stop", "step", "num"}
    if unknown or "start" not in table or "stop" not in table:
        raise SpecError(file, key, "a range is {start = A, stop = B} with step = S (default 1) or num = N "
                                   f"(stop included); got keys {sorted(table)}")
    if "step" in table and "num" in table:
        raise SpecError(file, key, "a range takes step or num, not both")
    start, stop = table["start"], table["stop"]
    for k in ("start", "stop"):
        _check_value(file, _key(key, k), name, var, table[k], path)
    if "num" in table:
        num = table["num"]
        if isinstance(num, bool) or not isinstance(num, int):
            raise SpecError(file, _key(key, "num"), f"num is a count of values, an Integer; {num!r} is {_typename(num)}")
        if num <= 0:
            raise SpecError(file, key, f"the range has no values (num = {num})")
        values = list(np.linspace(start, stop, num))
        if var is not None and var.type == "Integer" or name == "master.delay":
            if any(abs(v - round(v)) > 1e-9 for v in values):
                raise SpecError(file, key, f"{name} is an Integer: {num} values from {start} to {stop} are not integers")
            return [int(round(v)) for v in values]
        return [float(v) for v in values]
    step = table.get("step", 1)
    _check_value(file, _key(key, "step"), name, var, step, path)
    if step == 0:
        raise SpecError(file, _key(key, "step"), "the step of a range must not be zero")
    n = math.floor((stop - start) / step * (1 + 1e-12) + 1e-9) + 1
    if n <= 0:
        raise SpecError(file, key, f"the range has no values: from {start} to {stop} by {step}")
    if n > 1_000_000:
        raise SpecError(file, key, f"the range has {n} values: more than a sweep should take")
    values = [start + k * step for k in range(n)]
    return [_check_value(file, key, name, var, v if isinstance(v, int) else float(v), path) for v in values]


def _grid(file, base_key, table, variables, path) -> dict:
    if not isinstance(table, dict):
        raise SpecError(file, base_key, "grid is a table: name = [values] or name = {start, stop, step | num}")
    out = {}
    for name, spec in table.items():
        key = _key(base_key, name)
        var = _check_name(file, key, name, variables, path)
        if isinstance(spec, list):
            if not spec:
                raise SpecError(file, key, "the list has no values")
            values = [_check_value(file, _key(key, i), name, var, v, path) for i, v in enumerate(spec)]
        elif isinstance(spec, dict):
            values = _range_values(file, key, name, var, spec, path)
        else:
            raise SpecError(file, key, f"a grid entry is a list of values or a range table, not {_typename(spec)} "
                                       f"(a single value goes in [fixed])")
        if len(set(map(repr, values))) != len(values):
            raise SpecError(file, key, f"the values repeat: {values}")
        out[name] = values
    return out


DISTRIBUTIONS = {"uniform": "[low, high]", "normal": "[mean, std]", "integers": "[low, high] (both included)"}


def _random(file, base_key, table, variables, path):
    if not isinstance(table, dict):
        raise SpecError(file, base_key, "random is a table: count = N, seed = S, name = {uniform = [a, b]} ...")
    count, seed = table.get("count"), table.get("seed", 0)
    draws = {}
    for name, spec in table.items():
        if name in ("count", "seed"):
            continue
        key = _key(base_key, name)
        var = _check_name(file, key, name, variables, path)
        if not isinstance(spec, dict) or len(spec) != 1 or next(iter(spec)) not in DISTRIBUTIONS:
            raise SpecError(file, key, "a random entry is one of " + ", ".join(f"{{{d} = {p}}}" for d, p in DISTRIBUTIONS.items()))
        (dist, params), = spec.items()
        if not isinstance(params, list) or len(params) != 2 or any(isinstance(p, bool) or not isinstance(p, (int, float)) for p in params):
            raise SpecError(file, _key(key, dist), f"{dist} takes {DISTRIBUTIONS[dist]}, two numbers; got {params!r}")
        kind = "master.delay" if var is None else var.type
        if name == "preset" or kind == "Boolean":
            raise SpecError(file, key, f"{name} cannot be drawn at random: give its values in [grid]")
        if dist == "integers":
            if kind not in ("Integer", "master.delay") or any(not isinstance(p, int) for p in params):
                raise SpecError(file, key, f"integers draws Integers from two Integer bounds; {name} is {kind}"
                                if kind not in ("Integer", "master.delay") else f"integers takes two Integer bounds, got {params}")
            if params[1] < params[0]:
                raise SpecError(file, key, f"integers has no values: low {params[0]} > high {params[1]}")
        else:
            if kind != "Real":
                raise SpecError(file, key, f"{dist} draws Reals; {name} is an Integer: use {{integers = [low, high]}}")
            if dist == "uniform" and not params[0] < params[1]:
                raise SpecError(file, key, f"uniform needs low < high, got {params}")
            if dist == "normal" and not params[1] > 0:
                raise SpecError(file, key, f"normal needs std > 0, got {params[1]}")
        draws[name] = (dist, [float(p) if dist != "integers" else p for p in params])
    if draws and count is None:
        raise SpecError(file, _key(base_key, "count"), "random draws need a run count: count = N")
    if count is not None:
        if isinstance(count, bool) or not isinstance(count, int):
            raise SpecError(file, _key(base_key, "count"), f"the run count is an Integer; {count!r} is {_typename(count)}")
        if count <= 0:
            raise SpecError(file, _key(base_key, "count"), f"the run count must be positive, got {count}")
        if not draws:
            raise SpecError(file, base_key, "count is given but nothing is drawn: name = {uniform = [a, b]} ...")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise SpecError(file, _key(base_key, "seed"), f"the seed is an Integer >= 0, got {seed!r}")
    return draws, count, seed


def _draw(name: str, dist: str, params, count: int, seed: int) -> list:
    """count draws for one parameter from its own stream (the seed and the name): adding a parameter
    or raising the count leaves the other draws, and so the other run ids, as they were."""
    stream = int.from_bytes(hashlib.sha256(name.encode()).digest()[:8], "little")
    rng = np.random.default_rng([seed, stream])
    if dist == "uniform":
        return [float(x) for x in rng.uniform(params[0], params[1], count)]
    if dist == "normal":
        return [float(x) for x in rng.normal(params[0], params[1], count)]
    return [int(x) for x in rng.integers(params[0], params[1], count, endpoint=True)]


def _number(file, key, value, what: str, positive=True) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise SpecError(file, key, f"{what} is a number of seconds; {value!r} is {_typename(value)}")
    if positive and value <= 0:
        raise SpecError(file, key, f"{what} must be positive, got {value}")
    return float(value)


def _run_id(scenario: str, fmu: str, stop_time: float, step: float, metrics: str, monitor: dict, delay: int,
            preset: str, settings: dict) -> str:
    config = {"scenario": scenario, "fmu": fmu, "stop_time": stop_time, "step": step, "metrics": metrics,
              "monitor": monitor, "delay": delay, "preset": preset,
              "settings": {k: repr(v) for k, v in sorted(settings.items())}}
    return hashlib.sha256(json.dumps(config, sort_keys=True).encode()).hexdigest()[:16]


def _fault_onset(settings: dict, variables: dict) -> float:
    """When the plant's active fault sets in: the earlier joint's onset; inf without a fault."""
    value = lambda n: settings.get(n, variables[n].start)  # noqa: E731
    kind = {1: "incipient", 2: "abrupt"}.get(value("plant.fault"))
    return min(value(f"plant.{kind}.Tf[1]"), value(f"plant.{kind}.Tf[2]")) if kind else math.inf


def load_spec(file: Path | str, fmus: dict | None = None) -> Spec:
    """Reads and checks a spec and expands its runs; SpecError before anything runs."""
    file = Path(file)
    try:
        text = file.read_text()
    except OSError as e:
        raise SpecError(file, "", f"cannot read the spec: {e.strerror}")
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise SpecError(file, "", f"not valid TOML: {e}")
    unknown = set(data) - SPEC_KEYS
    if unknown:
        raise SpecError(file, _key(sorted(unknown)[0]), f"unknown key; a spec has {', '.join(sorted(SPEC_KEYS))}")
    fmus = dict(fmus or {"closed_loop": master.CLOSED_LOOP_FMU, "controller": master.CONTROLLER_FMU,
                         "plant": master.PLANT_FMU})
    name = data.get("name", file.stem)
    if not isinstance(name, str) or not name or not name.replace("_", "").replace("-", "").replace(".", "").isalnum():
        raise SpecError(file, "name", f"the sweep's name names its folder: letters, digits, '_', '-', '.'; got {name!r}")
    monitor = dict(MONITOR)
    for k, v in data.get("monitor", {}).items():
        if k not in MONITOR:
            raise SpecError(file, _key("monitor", k), f"unknown key; the monitor has {', '.join(MONITOR)}")
        monitor[k] = _number(file, _key("monitor", k), v, f"monitor.{k}", positive=k != "start")
    batch = data.get("batch")
    if batch is not None and (isinstance(batch, bool) or not isinstance(batch, int) or batch <= 0):
        raise SpecError(file, "batch", f"the batch size is a positive Integer, got {batch!r}")

    scenario_tables = data.get("scenario", [{}])
    if not isinstance(scenario_tables, list) or not scenario_tables:
        raise SpecError(file, "scenario", "scenarios are an array of tables: [[scenario]] ...")
    scenarios, runs, ids = [], [], {}
    varied: dict = {}
    presets: dict = {}  # name -> the preset's controller values
    for si, st in enumerate(scenario_tables):
        base = _key("scenario", si) if "scenario" in data else ""
        k = lambda *p: _key(base, *p) if base else _key(*p)  # noqa: E731
        unknown = set(st) - SCENARIO_KEYS
        if unknown:
            raise SpecError(file, k(sorted(unknown)[0]), f"unknown key; a scenario has {', '.join(sorted(SCENARIO_KEYS))}")
        sname = st.get("name", name if not base else f"scenario {si + 1}")
        if not isinstance(sname, str):
            raise SpecError(file, k("name"), f"a scenario's name is a string, got {sname!r}")
        if any(s.name == sname for s in scenarios):
            raise SpecError(file, k("name"), f"two scenarios are named {sname!r}")
        path = st.get("fmu", data.get("fmu", "closed_loop"))
        if path not in PATHS:
            raise SpecError(file, k("fmu") if "fmu" in st else "fmu",
                            f"fmu is \"closed_loop\" (ArmClosedLoop.fmu) or \"two_fmus\" (ArmController + ArmPlant "
                            f"through the fmpy master), not {path!r}")
        for role in (("closed_loop",) if path == "closed_loop" else ("controller", "plant")):
            if not Path(fmus[role]).is_file():
                raise SpecError(file, "fmu", f"{fmus[role]} is missing: run `cargo run --release --bin package` first")
        variables = catalogue(path, fmus)
        stop_time = _number(file, k("stop_time"), st.get("stop_time", data.get("stop_time", 30.0)), "stop_time")
        metrics = st.get("metrics", data.get("metrics", "auto"))
        if metrics not in METRIC_SOURCES:
            raise SpecError(file, k("metrics"), f"metrics is one of {', '.join(METRIC_SOURCES)}, not {metrics!r}")
        if path == "two_fmus":
            if metrics == "fmu":
                raise SpecError(file, k("metrics"), "the two-FMU path computes its metrics from the samples: metrics = \"samples\"")
            metrics = "samples"
        elif metrics == "auto":
            metrics = "fmu" if has_monitor(variables) else "samples"
        elif metrics == "fmu" and not has_monitor(variables):
            raise SpecError(file, k("metrics"), "this ArmClosedLoop.fmu has no monitor.* outputs: rebuild it, or metrics = \"samples\"")
        fixed, grid, random, count, seed = {}, {}, {}, None, 0
        for layer, lk in ((data, ""), (st, base)):
            if layer is st and not base:
                continue
            kk = (lambda *p: _key(lk, *p)) if lk else (lambda *p: _key(*p))
            table = layer.get("fixed", {})
            if not isinstance(table, dict):
                raise SpecError(file, kk("fixed"), "fixed is a table: name = value")
            for n, v in table.items():
                var = _check_name(file, kk("fixed", n), n, variables, path)
                if isinstance(v, (list, dict)):
                    raise SpecError(file, kk("fixed", n), "a fixed setting is one value (lists go in [grid])")
                fixed[n] = _check_value(file, kk("fixed", n), n, var, v, path)
            grid.update(_grid(file, kk("grid"), layer.get("grid", {}), variables, path))
            if "random" in layer:
                random, count, seed = _random(file, kk("random"), layer["random"], variables, path)
        both = (set(fixed) & set(grid)) | (set(fixed) & set(random)) | (set(grid) & set(random))
        if both:
            raise SpecError(file, k() if base else "grid", f"{sorted(both)[0]} is both fixed and varied, or both on a grid and drawn")
        default_step = min(stop_time, 1000.0) if metrics == "fmu" else None
        step = st.get("step", data.get("step"))
        step = default_step if step is None else _number(file, k("step"), step, "step")
        if step is not None and step > 1000.0 and path == "closed_loop":
            raise SpecError(file, k("step"), f"a step of {step} s exceeds the 10^6 ticks (1000 s) one fmi2DoStep takes")
        scenarios.append(Scenario(sname, path, stop_time, step, metrics, fixed, grid, random, count, seed))

        draws = {n: _draw(n, d, p, count, seed) for n, (d, p) in random.items()}
        grid_points = list(itertools.product(*grid.values())) if grid else [()]
        for point in grid_points:
            for r in range(count or 1):
                chosen = {**dict(zip(grid, point)), **{n: draws[n][r] for n in draws}}
                all_set = {**fixed, **chosen}
                preset = all_set.get("preset", "")
                delay = all_set.get("master.delay", 0)
                settings = {}
                if preset:
                    if preset not in presets:
                        presets[preset] = master.load_preset(_preset_path(file, "preset", preset),
                                                             fmus.get("controller", master.CONTROLLER_FMU))
                    settings.update({f"controller.{pn}": pv for pn, pv in presets[preset].items()})
                settings.update({n: v for n, v in all_set.items() if n not in PSEUDO})
                period = float(settings.get("controller.sample_period", variables["controller.sample_period"].start))
                run_step = step if step is not None else period
                if metrics == "samples" and abs(run_step - period) > 1e-12 * period:
                    raise SpecError(file, k("step"), f"metrics from the samples need a sample at every tick: step = "
                                                     f"{period:g} s (controller.sample_period), not {run_step:g}")
                rid = _run_id(sname, path, stop_time, run_step, metrics, monitor, delay, preset, settings)
                if rid in ids:
                    raise SpecError(file, base or "grid", f"two runs are the same (run {ids[rid]} and run {len(runs)}): {chosen}")
                ids[rid] = len(runs)
                runs.append(Run(len(runs), rid, sname, path, stop_time, run_step, metrics, settings, chosen, preset,
                                delay, _fault_onset(settings, variables)))
        for n in [*grid, *random]:
            t = "String" if n == "preset" else "Integer" if n == "master.delay" else variables[n].type
            if varied.setdefault(n, t) != t:
                raise SpecError(file, n, f"{n} is varied with two types across scenarios")
    plots = data.get("plots", {})
    if not isinstance(plots, dict) or set(plots) - {"heatmap", "metric"}:
        raise SpecError(file, "plots", "plots has heatmap = [\"name 1\", \"name 2\"] and metric = \"rmse\"")
    if "heatmap" in plots:
        hm = plots["heatmap"]
        if not (isinstance(hm, list) and len(hm) == 2 and all(isinstance(h, str) for h in hm)):
            raise SpecError(file, "plots.heatmap", "heatmap names two varied parameters: [\"a\", \"b\"]")
        for h in hm:
            if h not in varied or varied[h] not in ("Real", "Integer"):
                raise SpecError(file, "plots.heatmap", f"{h!r} is not a varied Real or Integer parameter; varied: "
                                                       f"{', '.join(n for n, t in varied.items() if t in ('Real', 'Integer')) or 'none'}")
    if plots.get("metric", "rmse") not in PER_JOINT:
        raise SpecError(file, "plots.metric", f"metric is one of {', '.join(PER_JOINT)}")
    spec = Spec(file, name, data.get("description", ""), monitor, batch, scenarios, runs, fmus, varied, plots, text)
    return spec


def column_value(run: Run, name: str, spec: Spec):
    """A varied column's value in a run that may not vary it: its setting or the FMU's start value."""
    if name in run.varied:
        return run.varied[name]
    if name == "preset":
        return run.preset
    if name == "master.delay":
        return run.delay
    if name in run.settings:
        return run.settings[name]
    return catalogue(run.fmu, spec.fmus)[name].start


# ----------------------------------------------------------------------------------------------
# Metrics from samples (the two-FMU path, and the closed loop without its monitor)
# ----------------------------------------------------------------------------------------------

def sample_metrics(t, e, tau, *, start: float, recovery_bound: float, divergence_bound: float,
                   fault_onset: float) -> dict:
    """The monitor's metrics per joint from samples at every tick: e = q_true - q_des and tau, each
    (joints, samples). Over t >= start: RMSE, max |e|, peak |tau|, torque noise (std of tau minus its
    centred 51-sample moving average; the samples whose window runs past either end are left out, as
    in tuning.py); over t >= fault onset: recovery time (to the last sample with |e| > bound, 0 if
    none); over all samples: diverged (|e| > divergence bound, or not finite)."""
    t, e, tau = np.asarray(t), np.atleast_2d(e), np.atleast_2d(tau)
    win = t >= start - WINDOW_ROUNDING
    out = {}
    with np.errstate(invalid="ignore"):
        n = win.sum()
        out["rmse"] = np.sqrt(np.mean(e[:, win] ** 2, axis=1)) if n else np.zeros(len(e))
        out["max_error"] = np.max(np.abs(e[:, win]), axis=1) if n else np.zeros(len(e))
        out["peak_torque"] = np.max(np.abs(tau[:, win]), axis=1) if n else np.zeros(len(e))
        half = NOISE_WINDOW // 2
        noise = []
        for row in tau:
            trend = np.convolve(row, np.ones(NOISE_WINDOW) / NOISE_WINDOW, mode="valid")
            centred = np.arange(half, len(row) - half)
            keep = win[centred]
            noise.append(np.std(row[centred][keep] - trend[keep]) if keep.any() else 0.0)
        out["torque_noise"] = np.array(noise)
        after = t >= fault_onset
        rec = []
        for row in e:
            hit = np.flatnonzero(after & (np.abs(row) > recovery_bound))
            rec.append(t[hit[-1]] - fault_onset if hit.size else 0.0)
        out["recovery_time"] = np.array(rec)
        out["diverged"] = bool(np.any(~(np.abs(e) <= divergence_bound)))
    return out


def summarise(per_joint: dict) -> dict:
    """The row's metric columns: per joint (`rmse[1]` ...) and over the joints (`rmse` ...)."""
    row = {}
    for m in PER_JOINT:
        v = np.asarray(per_joint[m], dtype=float)
        for j in JOINTS:
            row[f"{m}[{j}]"] = float(v[j - 1])
        row[m] = float(np.sqrt(np.mean(v ** 2)) if SUMMARY_RULE[m] == "rms" else np.max(v))
    row["diverged"] = bool(per_joint["diverged"])
    return row


def metric_columns() -> list:
    return [c for m in PER_JOINT for c in (m, *(f"{m}[{j}]" for j in JOINTS))] + ["diverged"]


# ----------------------------------------------------------------------------------------------
# The worker's side: one engine (FMU instance, or instance pair) per worker process, reused
# ----------------------------------------------------------------------------------------------

class Messages:
    """The FMUs' logger for this process. fmpy's native proxy keeps one Python callback per process:
    this object is made once, registered once and kept for the process's lifetime (it survives a
    reload of this module), and every instance of the process is given its callbacks."""

    def __init__(self):
        from ctypes import byref
        from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
        from fmpy.logging import addLoggerProxy
        self.log = []
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        addLoggerProxy(byref(self.callbacks))

    def _log(self, env, instance, status, category, message):
        self.log.append((int(status), category.decode(errors="replace"), message.decode(errors="replace")))

    def clear(self):
        self.log.clear()

    def worst(self, at_least: int = 1):
        """(status, message) of the most severe message logged since clear() at that level or above."""
        hits = [m for m in self.log if m[0] >= at_least]
        if not hits:
            return None
        top = max(h[0] for h in hits)
        return top, "; ".join(dict.fromkeys(h[2] for h in hits if h[0] == top))


_MESSAGES = globals().get("_MESSAGES")   # survives importlib.reload (Client.upload_file reloads)
_ENGINES = globals().get("_ENGINES", {})  # (fmu path, kind) -> engine
_SHIPPED = globals().get("_SHIPPED", {})  # sha256 -> the FMU's path on this worker


def messages() -> Messages:
    global _MESSAGES
    if _MESSAGES is None:
        _MESSAGES = Messages()
    return _MESSAGES


class _Instance:
    """One FMU instance for many runs: fmi2Reset between them; made anew after a fatal error."""

    def __init__(self, fmu_path: str, name: str):
        from fmpy import extract, read_model_description
        self.path, self.name = fmu_path, name
        self.md = read_model_description(fmu_path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.unzipped = extract(fmu_path)
        self._instantiate()

    def _instantiate(self):
        from fmpy.fmi2 import FMU2Slave
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipped,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=self.name)
        self.fmu.instantiate(loggingOn=False, callbacks=messages().callbacks)
        self.fresh = True

    def vr(self, name: str) -> int:
        return self.vars[name].valueReference

    def vrs(self, names) -> list:
        return [self.vars[n].valueReference for n in names]

    def reset(self):
        """fmi2Reset after a run (from any state it ended in); if the FMU refuses, a new instance."""
        if not self.fresh:
            try:
                self.fmu.reset()
            except Exception:
                try:
                    self.fmu.freeInstance()
                except Exception:
                    pass
                self._instantiate()
        self.fresh = False

    def set(self, typed: list):
        """Sets (name, type, value) triples: Integers first (the selectors), then Booleans, then Reals."""
        by = {"Integer": ([], []), "Boolean": ([], []), "Real": ([], [])}
        for name, kind, value in typed:
            by[kind][0].append(self.vr(name))
            by[kind][1].append(value)
        if by["Integer"][0]:
            self.fmu.setInteger(*by["Integer"])
        if by["Boolean"][0]:
            self.fmu.setBoolean(*by["Boolean"])
        if by["Real"][0]:
            self.fmu.setReal(*by["Real"])

    def free(self):
        try:
            self.fmu.terminate()
        except Exception:
            pass
        try:
            self.fmu.freeInstance()
        except Exception:
            pass
        shutil.rmtree(self.unzipped, ignore_errors=True)


class ClosedLoopEngine:
    """ArmClosedLoop.fmu: a few large steps, the metrics read from its monitor at the end; or, with
    metrics = samples, stepped at the sample period with q_true, q_des, tau read at every tick."""

    def __init__(self, fmu_path: str):
        self.inst = _Instance(fmu_path, "sweep")
        self.monitor_out = [f"monitor.{m}[{j}]" for m in PER_JOINT for j in JOINTS]
        self.sample_out = ["plant.q_true[1]", "plant.q_true[2]", "controller.q_des[1]", "controller.q_des[2]",
                           "controller.tau[1]", "controller.tau[2]"]

    def run(self, run: dict) -> dict:
        i, fmu = self.inst, self.inst.fmu
        i.reset()
        stop = run["stop_time"]
        fmu.setupExperiment(startTime=0.0, stopTime=stop)
        settings = list(run["settings"])
        if run["metrics"] == "fmu":
            settings += [(f"monitor.{k}", "Real", float(v)) for k, v in run["monitor"].items()]
        i.set(settings)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        if run["metrics"] == "fmu":
            t, h = 0.0, run["step"]
            while t < stop * (1 - 1e-15):
                dt = min(h, stop - t)
                fmu.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
                t += dt
            values = fmu.getReal(i.vrs(self.monitor_out))
            per_joint = {m: values[2 * k:2 * k + 2] for k, m in enumerate(PER_JOINT)}
            per_joint["diverged"] = fmu.getBoolean([i.vr("monitor.diverged")])[0]
            return per_joint
        h = run["step"]
        steps = int(round(stop / h))
        vrs = i.vrs(self.sample_out)
        log = np.empty((steps + 1, len(vrs)))
        for k in range(steps + 1):
            log[k] = fmu.getReal(vrs)
            if k < steps:
                fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        t = np.arange(steps + 1) * h
        return sample_metrics(t, (log[:, 0:2] - log[:, 2:4]).T, log[:, 4:6].T, **run["monitor"],
                              fault_onset=run["fault_onset"])

    def free(self):
        self.inst.free()


class TwoFmuEngine:
    """ArmController.fmu + ArmPlant.fmu through ftc_master.run_loop at the sample period (the
    tuning study's loop, with its optional computation delay), metrics from the samples."""

    def __init__(self, controller_path: str, plant_path: str):
        self.ctrl = _Instance(controller_path, "controller")
        self.plant = _Instance(plant_path, "plant")

    def run(self, run: dict) -> dict:
        c, p = self.ctrl, self.plant
        for s in (c, p):
            s.reset()
            s.fmu.setupExperiment(startTime=0.0, stopTime=run["stop_time"])
        # In the spec's order, like ftc_master.closed_loop: preset, then the rest.
        for name, kind, value in run["settings"]:
            part, _, var = name.partition(".")
            (c if part == "controller" else p).set([(var, kind, value)])
        for s in (c, p):
            s.fmu.enterInitializationMode()
        c.fmu.setReal(c.vrs(["q[1]", "q[2]"]), p.fmu.getReal(p.vrs(["q[1]", "q[2]"])))
        for s in (c, p):
            s.fmu.exitInitializationMode()
        h = run["step"]
        steps = int(round(run["stop_time"] / h))
        plant_log, ctrl_log = master.run_loop(
            _AsSlave(c), _AsSlave(p), p.vrs(["q[1]", "q[2]", "q_true[1]", "q_true[2]"]), c.vrs(["q[1]", "q[2]"]),
            c.vrs(["tau[1]", "tau[2]", "q_des[1]", "q_des[2]"]), p.vrs(["tau[1]", "tau[2]"]), h, steps,
            delay=run["delay"])
        t = np.arange(steps + 1) * h
        return sample_metrics(t, (plant_log[:, 2:4] - ctrl_log[:, 2:4]).T, ctrl_log[:, 0:2].T, **run["monitor"],
                              fault_onset=run["fault_onset"])

    def free(self):
        self.ctrl.free()
        self.plant.free()


class _AsSlave:
    """What run_loop needs of a master.Slave: .fmu, .path."""

    def __init__(self, inst: _Instance):
        self.fmu, self.path = inst.fmu, Path(inst.path)


def _engine(kind: str, paths: tuple):
    key = (kind, paths)
    if key not in _ENGINES:
        _ENGINES[key] = ClosedLoopEngine(*paths) if kind == "closed_loop" else TwoFmuEngine(*paths)
    return _ENGINES[key]


def _drop_engine(kind: str, paths: tuple):
    engine = _ENGINES.pop((kind, paths), None)
    if engine is not None:
        engine.free()


def run_one(run: dict, paths: dict) -> dict:
    """One run on this process's engine: the row's metrics, status and message. An FMI error is the
    row's status, never an exception; the next run resets the instance (a new one after a fatal
    error, or if the reset is refused)."""
    from fmpy.fmi1 import FMICallException
    kind = run["fmu"]
    key = (paths["closed_loop"],) if kind == "closed_loop" else (paths["controller"], paths["plant"])
    log = messages()
    log.clear()
    t0 = time.perf_counter()
    row = {"run_id": run["run_id"]}
    try:
        per_joint = _engine(kind, key).run(run)
        row.update(summarise(per_joint))
        worst = log.worst(1)
        row["status"], row["message"] = (STATUS[worst[0]], worst[1]) if worst else ("OK", "")
    except FMICallException as e:
        worst = log.worst(2)
        row["status"] = STATUS.get(e.status, str(e.status))
        row["message"] = worst[1] if worst else str(e)
        if e.status >= 4:  # after fmi2Fatal only fmi2FreeInstance is legal
            _drop_engine(kind, key)
    except Exception as e:  # a Python error in this run (not in the sweep): the run's row, a new instance
        row["status"], row["message"] = "exception", f"{type(e).__name__}: {e}"
        _drop_engine(kind, key)
    row["seconds"] = time.perf_counter() - t0
    return row


def run_batch(shas: dict, runs: list) -> dict:
    """A Dask task: the runs of a batch on this worker, each a row. `shas`: role -> sha256 of the FMU
    shipped by ShipFMUs. Returns the rows and what the worker is (address, pid, RSS)."""
    import psutil
    paths = {}
    for role, sha in shas.items():
        if sha not in _SHIPPED:
            raise RuntimeError(f"the FMU {role} ({sha[:12]}) was not shipped to this worker (ShipFMUs plugin missing)")
        paths[role] = _SHIPPED[sha]
    t0, cpu0, thread0 = time.perf_counter(), time.process_time(), time.thread_time()
    rows = []
    for run in runs:
        rows.append(run_one(run, paths))
    cpu, thread = time.process_time() - cpu0, time.thread_time() - thread0
    try:
        from distributed import get_worker
        address = get_worker().address
    except Exception:
        address = ""
    pid = os.getpid()
    for row in rows:
        row["worker"] = f"{address} pid {pid}"
    return {"rows": rows, "worker": address, "pid": pid, "rss": psutil.Process().memory_info().rss,
            "seconds": time.perf_counter() - t0, "cpu": cpu, "task_cpu": thread}


class ShipFMUs(WorkerPlugin):
    """Writes the sweep's FMUs into each worker's local directory (every worker, the ones that join or
    are restarted later too) and records where: workers need no copy of the project."""

    def __init__(self, files: dict, ignore_sigint: bool = False):
        self.files = files  # sha256 -> (file name, bytes)
        self.ignore_sigint = ignore_sigint
        self.name = "ftc-fmus-" + hashlib.sha256("".join(sorted(files)).encode()).hexdigest()[:12]

    def setup(self, worker):
        base = Path(worker.local_directory) / "ftc-fmus"
        for sha, (filename, data) in self.files.items():
            d = base / sha[:16]
            d.mkdir(parents=True, exist_ok=True)
            target = d / filename
            if not target.exists() or hashlib.sha256(target.read_bytes()).hexdigest() != sha:
                tmp = d / f".{filename}.{os.getpid()}.tmp"
                tmp.write_bytes(data)
                os.replace(tmp, target)
            _SHIPPED[sha] = str(target)
        # Dask's statistical profiler samples the running task's stack every 10 ms; against a task
        # that spends its time in one long C call it costs the worker as much CPU again (measured:
        # 35 runs/s with it, 61 without, on 2 cores). Stopped for the worker's lifetime.
        for name in ("profile", "profile-cycle"):
            pc = worker.periodic_callbacks.pop(name, None)
            if pc is not None:
                pc.stop()
        if self.ignore_sigint and threading.current_thread() is threading.main_thread():
            # A local worker shares the terminal's process group: Ctrl-C is the client's to handle.
            signal.signal(signal.SIGINT, signal.SIG_IGN)


# ----------------------------------------------------------------------------------------------
# The client's side
# ----------------------------------------------------------------------------------------------

def file_sha(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


class Progress:
    """runs done/total, rate and ETA on one terminal line (a line every 10 s when not a terminal)."""

    def __init__(self, total: int, done: int, stream=None, enabled: bool = True):
        self.total, self.done0, self.done, self.failed = total, done, done, 0
        self.stream = stream or sys.stderr
        self.enabled = enabled
        self.tty = self.stream.isatty()
        self.t0 = time.perf_counter()
        self.last = 0.0

    @property
    def rate(self) -> float:
        dt = time.perf_counter() - self.t0
        return (self.done - self.done0) / dt if dt > 0 else 0.0

    def line(self) -> str:
        rate = self.rate
        left = self.total - self.done
        eta = f"{int(left / rate) // 60}:{int(left / rate) % 60:02d}" if rate > 0 else "--:--"
        width = 30
        filled = int(width * self.done / self.total) if self.total else width
        bar = "█" * filled + "·" * (width - filled)
        failed = f", {self.failed} failed" if self.failed else ""
        return f"[{bar}] {self.done}/{self.total} runs {100 * self.done / max(self.total, 1):3.0f}%  {rate:6.1f} runs/s  ETA {eta}{failed}"

    def update(self, done: int, failed: int = 0, force: bool = False):
        self.done, self.failed = done, self.failed + failed
        if not self.enabled:
            return
        now = time.perf_counter()
        if self.tty and (force or now - self.last > 0.2):
            self.stream.write("\r" + self.line())
            self.stream.flush()
            self.last = now
        elif not self.tty and (force or now - self.last > 10.0):
            self.stream.write(self.line() + "\n")
            self.stream.flush()
            self.last = now

    def close(self):
        self.update(self.done, force=True)
        if self.enabled and self.tty:
            self.stream.write("\n")
            self.stream.flush()


class Parts:
    """runs.parquet/ as a folder of parts: each written to a temporary name and renamed, so that a
    killed process leaves only whole parts. One schema for every part."""

    def __init__(self, folder: Path, spec: Spec):
        import pyarrow as pa
        self.folder = folder
        self.folder.mkdir(parents=True, exist_ok=True)
        types = {"Real": pa.float64(), "Integer": pa.int64(), "Boolean": pa.bool_(), "String": pa.string()}
        fields = [("run_id", pa.string()), ("index", pa.int64()), ("scenario", pa.string()), ("fmu", pa.string()),
                  ("law", pa.string()), ("preset", pa.string())]
        fields += [(n, types[t]) for n, t in spec.varied.items() if n != "preset"]
        fields += [(c, pa.bool_() if c == "diverged" else pa.float64()) for c in metric_columns()]
        fields += [("status", pa.string()), ("message", pa.string()), ("worker", pa.string()), ("seconds", pa.float64())]
        self.schema = pa.schema(fields)
        existing = [int(p.stem.split("-")[1]) for p in folder.glob("part-*.parquet") if p.stem.split("-")[1].isdigit()]
        self.next = max(existing, default=-1) + 1
        self.written = 0

    def write(self, rows: list):
        if not rows:
            return
        import pyarrow as pa
        import pyarrow.parquet as pq
        table = pa.Table.from_pylist(rows, schema=self.schema)
        final = self.folder / f"part-{self.next:05d}.parquet"
        tmp = self.folder / f".part-{self.next:05d}.parquet.tmp"
        pq.write_table(table, tmp)
        with open(tmp, "rb") as f:
            os.fsync(f.fileno())
        os.replace(tmp, final)
        self.next += 1
        self.written += len(rows)


def read_runs(folder: Path):
    """Every row of runs.parquet/ (whole parts only), or None."""
    import pyarrow.parquet as pq
    parts = sorted(folder.glob("part-*.parquet"))
    if not parts:
        return None
    import pyarrow as pa
    return pa.concat_tables([pq.read_table(p) for p in parts], promote_options="permissive")


def done_ids(folder: Path) -> set:
    import pyarrow.parquet as pq
    ids = set()
    for p in sorted(folder.glob("part-*.parquet")):
        ids.update(pq.read_table(p, columns=["run_id"]).column("run_id").to_pylist())
    return ids


def full_row(run: Run, spec: Spec, result: dict) -> dict:
    row = {"run_id": run.run_id, "index": run.index, "scenario": run.scenario, "fmu": run.fmu,
           "law": LAW_NAMES.get(run.settings.get("controller.law", 3), str(run.settings.get("controller.law"))),
           "preset": run.preset or ""}
    for n in spec.varied:
        if n != "preset":
            row[n] = column_value(run, n, spec)
    for c in metric_columns():
        row[c] = result.get(c, None if c == "diverged" else math.nan)
    for c in ("status", "message", "worker", "seconds"):
        row[c] = result.get(c)
    return row


@dataclass
class Outcome:
    total: int
    skipped: int
    ran: int
    failed: int
    seconds: float
    out: Path
    interrupted: bool = False

    @property
    def rate(self) -> float:
        return self.ran / self.seconds if self.seconds > 0 else 0.0


class SweepError(RuntimeError):
    pass


def probe(address: str, timeout: float) -> dict:
    """The scheduler's identity, or SweepError within `timeout` seconds: an address nobody listens
    on, or something that listens and never answers (Client's own timeout covers only the first)."""
    import asyncio
    from distributed.comm import connect as comm_connect

    async def ask():
        comm = await comm_connect(address, timeout=timeout)
        try:
            await comm.write({"op": "identity", "reply": True})
            return await comm.read()
        finally:
            comm.abort()

    silent = f"the Dask scheduler at {address} does not answer within {timeout:g} s (is it running, and is this its address?)"
    try:
        identity = asyncio.run(asyncio.wait_for(ask(), timeout))
    except asyncio.TimeoutError:
        raise SweepError(silent) from None
    except OSError as e:  # refused until the timeout, reset, unreachable
        raise SweepError(f"{silent}: {e}") from None
    except (ValueError, TypeError) as e:
        raise SweepError(f"{address!r} is not a Dask scheduler address: {e}") from None
    if not isinstance(identity, dict) or identity.get("type") != "Scheduler":
        raise SweepError(f"{address} answers, but is not a Dask scheduler ({str(identity)[:200]})")
    return identity


def connect(scheduler: str | None, workers: int | None, timeout: float, worker_timeout: float):
    """(client, cluster or None). A scheduler that does not answer is a SweepError within `timeout`."""
    import logging
    from distributed import Client, LocalCluster
    if scheduler is None:
        n = workers or os.cpu_count() or 1
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                               silence_logs=logging.ERROR, host="127.0.0.1")
        return Client(cluster), cluster
    probe(scheduler, timeout)
    try:
        client = Client(scheduler, timeout=timeout)
    except (OSError, TimeoutError, ValueError) as e:
        raise SweepError(f"cannot reach the Dask scheduler at {scheduler} within {timeout:g} s: {e}") from None
    try:
        client.wait_for_workers(1, timeout=worker_timeout)
    except (TimeoutError, OSError):
        client.close()
        raise SweepError(f"the Dask scheduler at {scheduler} has no worker after {worker_timeout:g} s")
    return client, None


def check_out(out: Path, resume: bool, overwrite: bool) -> None:
    parts = out / "runs.parquet"
    has = parts.is_dir() and any(parts.glob("part-*.parquet"))
    if has and not (resume or overwrite):
        raise SweepError(f"{out} already holds runs: --resume to run only the missing ones, --overwrite to start over")


def prepare_out(out: Path, resume: bool, overwrite: bool) -> None:
    parts = out / "runs.parquet"
    check_out(out, resume, overwrite)
    if overwrite and out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True, exist_ok=True)
    for tmp in parts.glob(".part-*.tmp") if parts.is_dir() else []:
        tmp.unlink()  # a part being written when a process was killed


def default_batch(todo: int, workers: int) -> int:
    """Batches of about a second: at least 4 batches a worker, at most 32 runs."""
    return max(1, min(32, math.ceil(todo / (4 * max(workers, 1)))))


def run_sweep(spec: Spec, out: Path | None = None, *, resume: bool = False, overwrite: bool = False,
              scheduler: str | None = None, workers: int | None = None, batch: int | None = None,
              progress: bool = True, report: bool = True, connect_timeout: float = 5.0,
              worker_timeout: float = 30.0, flush_rows: int = 256, flush_seconds: float = 5.0,
              echo=print) -> Outcome:
    """Runs the spec's missing runs and writes the results; see the module's docstring."""
    from distributed import as_completed
    from distributed.scheduler import KilledWorker
    out = Path(out or RESULTS / spec.name)
    check_out(out, resume, overwrite)
    if scheduler is not None:
        probe(scheduler, connect_timeout)  # before anything is written
    prepare_out(out, resume, overwrite)
    folder = out / "runs.parquet"
    have = done_ids(folder) if folder.is_dir() else set()
    todo = [r for r in spec.runs if r.run_id not in have]
    skipped = len(spec.runs) - len(todo)
    stale = len(have - {r.run_id for r in spec.runs})
    roles = sorted({role for s in spec.scenarios for role in (("closed_loop",) if s.fmu == "closed_loop" else ("controller", "plant"))})
    shas = {role: file_sha(spec.fmus[role]) for role in roles}
    meta = {"spec": str(spec.file), "name": spec.name, "fingerprint": spec.fingerprint, "runs": len(spec.runs),
            "fmus": {role: {"path": str(spec.fmus[role]), "sha256": shas[role]} for role in roles},
            "monitor": spec.monitor, "spec_text": spec.text}
    old = out / "sweep.json"
    if resume and old.exists():
        prev = json.loads(old.read_text())
        changed = [r for r in roles if prev.get("fmus", {}).get(r, {}).get("sha256") not in (None, shas[r])]
        if changed:
            echo(f"note: {', '.join(changed)} FMU changed since the parts were written (rebuilt?)")
    old.write_text(json.dumps(meta, indent=1))
    if resume:
        echo(f"resume: {skipped} of {len(spec.runs)} runs already in {folder}, {len(todo)} to run"
             + (f" ({stale} rows of runs no longer in the spec are left out of the summary)" if stale else ""))
    parts = Parts(folder, spec)
    t_start = time.perf_counter()
    failed = 0
    interrupted = False
    if todo:
        client, cluster = connect(scheduler, workers, connect_timeout, worker_timeout)
        previous_term = signal.getsignal(signal.SIGTERM)

        def terminate(signum, frame):
            raise KeyboardInterrupt

        if threading.current_thread() is threading.main_thread():
            signal.signal(signal.SIGTERM, terminate)
        futures, batches_log = [], None
        buffer, last_flush = [], time.perf_counter()
        bar = Progress(len(spec.runs), skipped, enabled=progress)
        done = skipped
        try:
            if scheduler is not None:
                here = Path(__file__).resolve().parent
                for module in ("ftc_master.py", "ftc_sweep.py"):
                    client.upload_file(str(here / module))
            files = {shas[r]: (Path(spec.fmus[r]).name, Path(spec.fmus[r]).read_bytes()) for r in roles}
            client.register_plugin(ShipFMUs(files, ignore_sigint=scheduler is None))
            n_workers = len(client.scheduler_info(n_workers=-1)["workers"])
            pids = client.run(os.getpid)
            (out / "cluster.json").write_text(json.dumps({"scheduler": client.scheduler.address, "workers": pids}))
            echo(f"{spec.name}: {len(todo)} runs on {n_workers} Dask worker{'s' if n_workers != 1 else ''} "
                 f"({'LocalCluster' if scheduler is None else scheduler}); results in {out}")
            size = batch or spec.batch or default_batch(len(todo), n_workers)
            by_id = {r.run_id: r for r in todo}
            monitor = spec.monitor
            cats = {s.fmu: catalogue(s.fmu, spec.fmus) for s in spec.scenarios}

            def submit(runs):
                payload = [r.payload(cats[r.fmu], monitor) for r in runs]
                f = client.submit(run_batch, shas, payload, pure=False, key=f"ftc-batch-{runs[0].run_id}-{time.time_ns()}")
                f.runs = runs
                return f

            futures = [submit(todo[i:i + size]) for i in range(0, len(todo), size)]
            runs_of = {f.key: f.runs for f in futures}
            pending = as_completed(futures)
            batches_log = open(out / "batches.jsonl", "a")
            for f in pending:
                runs = runs_of.pop(f.key)
                if f.status == "cancelled":
                    raise SweepError(f"Dask cancelled a batch ({f.key}): the scheduler or the connection to it is gone")
                if f.status == "error":
                    exc = f.exception()
                    if isinstance(exc, KilledWorker) and len(runs) > 1:
                        # Some run of the batch took workers down with it: find which, one run a task.
                        for r in runs:
                            g = submit([r])
                            runs_of[g.key] = g.runs
                            pending.add(g)
                        f.release()
                        continue
                    rows = [full_row(r, spec, {"status": "lost" if isinstance(exc, KilledWorker) else "exception",
                                               "message": f"{type(exc).__name__}: {exc}"}) for r in runs]
                    res = {"worker": "", "pid": None, "rss": None, "seconds": None, "cpu": None, "task_cpu": None}
                else:
                    res = f.result()
                    rows = [full_row(by_id[r["run_id"]], spec, r) for r in res["rows"]]
                f.release()
                buffer.extend(rows)
                n_failed = sum(1 for r in rows if r["status"] not in ("OK", "Warning"))
                failed += n_failed
                done += len(rows)
                batches_log.write(json.dumps({"t": time.time(), "runs": len(rows), "worker": res["worker"],
                                             "pid": res["pid"], "rss": res["rss"], "seconds": res["seconds"],
                                             "cpu": res["cpu"], "task_cpu": res["task_cpu"]}) + "\n")
                if len(buffer) >= flush_rows or time.perf_counter() - last_flush > flush_seconds:
                    parts.write(buffer)
                    buffer, last_flush = [], time.perf_counter()
                    batches_log.flush()
                bar.update(done, n_failed)
        except KeyboardInterrupt:
            interrupted = True
        finally:
            parts.write(buffer)  # what finished before an interruption or an error is kept
            if batches_log is not None:
                batches_log.close()
            bar.close()
            if threading.current_thread() is threading.main_thread():
                signal.signal(signal.SIGTERM, previous_term)
            try:
                if futures:
                    client.cancel(futures, force=True)
            except Exception:
                pass
            client.close(timeout=10)
            if cluster is not None:
                try:
                    cluster.close(timeout=10)
                except Exception:
                    pass
    seconds = time.perf_counter() - t_start
    outcome = Outcome(len(spec.runs), skipped, parts.written, failed, seconds, out, interrupted)
    if interrupted:
        echo(f"interrupted: {skipped + parts.written} of {len(spec.runs)} runs are in {folder}; "
             f"`--resume` runs the other {len(spec.runs) - skipped - parts.written}")
        return outcome
    if todo:
        echo(f"{parts.written} runs in {seconds:.1f} s ({outcome.rate:.1f} runs/s), {failed} failed")
    if report:
        import sweep_report
        (out / "session.json").write_text(json.dumps({"ran": parts.written, "seconds": seconds, "rate": outcome.rate}))
        written = sweep_report.write(spec, out)
        echo("wrote " + ", ".join(_shown(p) for p in written))
    return outcome


def _shown(path: Path) -> str:
    """A path relative to the working directory when it is below it."""
    try:
        return str(path.resolve().relative_to(Path.cwd()))
    except ValueError:
        return str(path)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="scripts/sweep.sh", description="Runs a sweep spec (sweeps/*.toml) on Dask.")
    p.add_argument("spec", type=Path)
    p.add_argument("--resume", action="store_true", help="run only the runs missing from runs.parquet")
    p.add_argument("--overwrite", action="store_true", help="remove earlier results of this sweep first")
    p.add_argument("--scheduler", metavar="ADDRESS", help="an existing Dask scheduler (tcp://host:port)")
    p.add_argument("--workers", type=int, help="LocalCluster workers (default: one per core)")
    p.add_argument("--batch", type=int, help="runs per Dask task (default: about a second of work)")
    p.add_argument("--out", type=Path, help="results folder (default results/sweeps/<name>)")
    p.add_argument("--timeout", type=float, default=5.0, help="seconds to reach the scheduler (default 5)")
    p.add_argument("--part-rows", type=int, default=256, help="rows per part of runs.parquet (default 256; "
                   "a part is also written every 5 s)")
    p.add_argument("--no-progress", action="store_true")
    p.add_argument("--check", action="store_true", help="check the spec and print its runs, run nothing")
    a = p.parse_args(argv)
    if a.resume and a.overwrite:
        p.error("--resume and --overwrite exclude each other")
    for name in ("workers", "batch", "part_rows"):
        if getattr(a, name) is not None and getattr(a, name) <= 0:
            p.error(f"--{name} must be positive")
    try:
        spec = load_spec(a.spec)
    except SpecError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if a.check:
        print(f"{spec.file}: {len(spec.runs)} runs in {len(spec.scenarios)} scenario(s)")
        for line in spec.describe_varied():
            print("  " + line)
        return 0
    try:
        outcome = run_sweep(spec, a.out, resume=a.resume, overwrite=a.overwrite, scheduler=a.scheduler,
                            workers=a.workers, batch=a.batch, progress=not a.no_progress, connect_timeout=a.timeout,
                            flush_rows=a.part_rows)
    except SweepError as e:
        print(f"error: {e}", file=sys.stderr)
        return 3
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    return 130 if outcome.interrupted else 0


if __name__ == "__main__":
    import ftc_sweep  # the workers unpickle ftc_sweep.run_batch, not __main__.run_batch
    sys.exit(ftc_sweep.main())
