"""One setting of a spec checked against the variable it names: a value, a list or range of a
grid, a random draw, a number of seconds. Each check returns the value as the FMU takes it
(selector names become their numbers) or raises SpecError naming the key, the value, what the
variable takes and what to do. Nothing here makes more than the values a spec lists: a range's
size is known (and capped) before its values exist."""

from __future__ import annotations

import difflib
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ftc import archive, master
from ftc.sweep.keys import Key, SpecError, key, typename
from ftc.sweep.limits import INT32, MAX_RUNS, count
from ftc.sweep.variables import PSEUDO, Var

DISTRIBUTIONS = {"uniform": "[low, high]", "normal": "[mean, std]", "integers": "[low, high] (both included)"}


def _in_range(file, at, var: Var, value, what: str = ""):
    """SpecError unless the number lies in the variable's range (declared, and Int32 for Integers)."""
    shown = f"{what} = {value!r}" if what else f"{var.name} = {value!r}"
    if var.type == "Real" and not math.isfinite(value):
        why = f"is not a finite number; {var.name} takes {var.allowed()}: give one of those"
    elif var.type == "Integer" and not INT32[0] <= value <= INT32[1]:
        why = f"does not fit an FMI 2.0 Integer (32 bits); {var.name} takes {var.allowed()}: give one of those"
    elif not var.bounds[0] <= value <= var.bounds[1]:
        why = f"is outside {var.name}'s declared range, {var.allowed()}: give a value in that range"
    else:
        return
    raise SpecError(file, at, f"{shown} {why}")


def check_value(file, at, name: str, var: Var | None, value, path: str):
    """The value as the FMU takes it (selector names become their numbers), or SpecError."""
    if name == "preset":
        if not isinstance(value, str):
            raise SpecError(
                file,
                at,
                f"a preset is a name (one the controller FMU carries) or a path to an .ssv file, not {typename(value)}",
            )
        return value  # looked up when the scenario's FMUs are known (runs.Expansion.preset)
    if name == "master.delay":
        if path != "two_fmus":
            raise SpecError(
                file,
                at,
                'master.delay is the fmpy master\'s computation delay: it needs fmu = "two_fmus" '
                "(the closed-loop FMU wires controller and plant without a delay)",
            )
        if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= INT32[1]:
            raise SpecError(
                file, at, f"master.delay is a number of samples, an Integer in [0, {INT32[1]}], not {value!r}"
            )
        return value
    if var.type == "Real":
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise SpecError(file, at, f"{name} is a Real; {value!r} is {typename(value)}")
        huge = isinstance(value, int) and abs(value) >= 2**1024  # an Integer literal beyond the doubles
        real = math.copysign(math.inf, value) if huge else float(value)
        _in_range(file, at, var, real)
        return real
    if var.type == "Integer":
        if isinstance(value, str) and var.codes:
            if value not in var.codes:
                names = ", ".join(f"{k} = {v}" for k, v in var.codes.items())
                raise SpecError(file, at, f"{value!r} is not a {name} name; the names are {names}")
            return var.codes[value]
        if isinstance(value, bool) or not isinstance(value, int):
            names = f" or one of the names {', '.join(var.codes)}" if var.codes else ""
            raise SpecError(file, at, f"{name} is an Integer{names}; {value!r} is {typename(value)}")
        _in_range(file, at, var, value)
        return value
    if var.type == "Boolean":
        if not isinstance(value, bool):
            raise SpecError(file, at, f"{name} is a Boolean (true or false); {value!r} is {typename(value)}")
        return value
    raise SpecError(file, at, f"{name} is a {var.type}: sweeps set Real, Integer and Boolean parameters")


def check_name(file, at, name: str, variables: dict, path: str) -> Var | None:
    """The variable a setting names (None for a pseudo-setting), or SpecError."""
    if name in PSEUDO:
        return None
    var = variables.get(name)
    fmu = getattr(variables, "label", "") or (
        "ArmClosedLoop.fmu" if path == "closed_loop" else "ArmController.fmu + ArmPlant.fmu"
    )
    if var is None:
        if not (name.startswith("controller.") or name.startswith("plant.")):
            raise SpecError(
                file,
                at,
                f"unknown variable {name!r}: parameters are named controller.<name> or "
                f"plant.<name> (or {', '.join(PSEUDO)})",
            )
        settable = [n for n, v in variables.items() if v.settable]
        close = difflib.get_close_matches(name, settable, n=3)
        raise SpecError(
            file,
            at,
            f"unknown variable: {fmu} has no parameter {name!r}" + (f" (close: {', '.join(close)})" if close else ""),
        )
    if name.startswith("monitor."):
        raise SpecError(file, at, f"{name}: the monitor's settings go in the [monitor] table")
    if not var.settable:
        kind = "a calculated parameter" if var.causality == "calculatedParameter" else f"an {var.causality}"
        inputs = " (of the inputs, only the controller's reference q_ref, qdot_ref, qddot_ref)"
        why = f"{name} is {kind}, not a parameter a sweep can set" + (inputs if var.causality == "input" else "")
        raise SpecError(file, at, why)
    return var


def preset_path(file, at, value: str, controller_fmu) -> Path | None:
    """The .ssv file a preset path names (relative to the spec's folder, or as given), None for a
    preset name (which the controller FMU carries), or SpecError."""
    p = Path(value)
    if not p.suffix:
        names = _presets(file, at, controller_fmu)
        if value not in names:
            raise SpecError(
                file,
                at,
                f"no preset {value!r}: {Path(controller_fmu).name} carries {', '.join(names) or 'none'} "
                "(resources/presets/), or give a path to an .ssv file",
            )
        return None
    for c in (Path(file).parent / p, p):
        try:
            if c.is_file():
                return c
        except OSError:  # a name too long for the file system, say
            continue
    raise SpecError(file, at, f"no preset file {value!r} (relative to the spec's folder, or as given)")


def _presets(file, at, controller_fmu) -> list:
    try:
        return master.presets(controller_fmu)
    except archive.ArchiveError as e:
        raise SpecError(file, at, f"the presets are read from {e}") from None


def preset_values(file, at, value: str, variables: dict, controller_fmu) -> dict:
    """A preset's controller values (`controller.<name>` -> value), each checked like a [fixed] one."""
    path = preset_path(file, at, value, controller_fmu)
    shown = path or f"{Path(controller_fmu).name}'s preset {value!r}"
    try:
        values = master.load_preset(path or value, controller_fmu)
    except ValueError as e:  # a hand-made .ssv: not XML, an unknown item, a value that is no number
        raise SpecError(file, at, f"{shown} is not a parameter set of {Path(controller_fmu).name} ({e})") from None
    out = {}
    for name, v in values.items():
        full = f"controller.{name}"
        var = variables.get(full)
        if var is None or var.causality != "parameter":
            raise SpecError(file, at, f"{shown} sets {name!r}, which is not a parameter of the controller")
        try:
            out[full] = check_value(file, at, full, var, v, "")
        except SpecError as e:
            raise SpecError(file, at, f"the preset {shown} sets {e.why}") from None
    return out


@dataclass
class Axis:
    """A grid entry: how many values it has, known before they are made."""

    name: str
    at: Key
    size: int
    make: Callable[[], list]

    def __len__(self) -> int:
        return self.size


def _repeats(values: list):
    """The first value that repeats and its two positions, or None."""
    seen = {}
    for i, v in enumerate(values):
        r = repr(v)
        if r in seen:
            return v, seen[r], i
        seen[r] = i
    return None


def _list_axis(file, at, name, var, entry: list, path: str) -> Axis:
    if not entry:
        raise SpecError(file, at, "the list has no values")
    values = [check_value(file, key(at, i), name, var, v, path) for i, v in enumerate(entry)]
    repeat = _repeats(values)
    if repeat:
        v, i, j = repeat
        raise SpecError(file, at, f"the values repeat: {v!r} at [{i}] and [{j}]; give each value once")
    return Axis(name, at, len(values), lambda: values)


def _range_step(file, at, name, var, value):
    """A range's step: of the variable's type (master.delay: an Integer), finite and non-zero; it
    need not lie in the variable's range."""
    integer = var is None or var.type == "Integer"
    kind = "an Integer" if integer else "a Real"
    if isinstance(value, bool) or not isinstance(value, int if integer else (int, float)):
        raise SpecError(file, at, f"the step of a range over {name} is {kind}; {value!r} is {typename(value)}")
    if not math.isfinite(value) or (integer and not INT32[0] <= value <= INT32[1]):
        raise SpecError(file, at, f"step = {value!r} is not a step {name} can take: give a finite non-zero {kind[2:]}")
    if value == 0:
        raise SpecError(file, at, "the step of a range must not be zero")
    return value


def _range_axis(file, at, name, var, table: dict, path: str) -> Axis:
    """A range table {start, stop, step | num}, stop included: its size from its ends, capped."""
    unknown = set(table) - {"start", "stop", "step", "num"}
    if unknown or "start" not in table or "stop" not in table:
        raise SpecError(
            file,
            at,
            "a range is {start = A, stop = B} with step = S (default 1) or num = N "
            f"(stop included); got keys {sorted(table)}",
        )
    if "step" in table and "num" in table:
        raise SpecError(file, at, "a range takes step or num, not both")
    start = check_value(file, key(at, "start"), name, var, table["start"], path)
    stop = check_value(file, key(at, "stop"), name, var, table["stop"], path)
    integer = name == "master.delay" or var.type == "Integer"
    cap = f"a sweep takes at most {count(MAX_RUNS)} runs (grids and draws together)"
    if "num" in table:
        num = table["num"]
        if isinstance(num, bool) or not isinstance(num, int):
            raise SpecError(file, key(at, "num"), f"num is a count of values, an Integer; {num!r} is {typename(num)}")
        if num <= 0:
            raise SpecError(file, at, f"the range has no values (num = {num})")
        if num > MAX_RUNS:
            raise SpecError(file, key(at, "num"), f"num = {count(num)} values, but {cap}: lower num")

        def make():
            values = np.linspace(start, stop, num)
            if integer:
                if np.any(np.abs(values - np.round(values)) > 1e-9):
                    raise SpecError(
                        file, at, f"{name} is an Integer: {num} values from {start} to {stop} are not integers"
                    )
                values = [int(round(v)) for v in values.tolist()]
            else:
                values = [float(v) for v in values.tolist()]
            _distinct(file, at, values)
            return values

        return Axis(name, at, num, make)
    step = _range_step(file, key(at, "step"), name, var, table.get("step", 1))
    span = (stop - start) / step  # Python numbers: inf for a span beyond the doubles, no warning
    if not span >= 0:  # negative, or stop and start in the wrong order for the step
        raise SpecError(file, at, f"the range has no values: from {start} to {stop} by {step}")
    n = math.floor(span * (1 + 1e-12) + 1e-9) + 1 if span < MAX_RUNS else MAX_RUNS + 1
    if n > MAX_RUNS:
        shown = f"{count(math.floor(span) + 1)}" if math.isfinite(span) else f"more than {count(MAX_RUNS)}"
        raise SpecError(file, at, f"from {start} to {stop} by {step} is {shown} values, but {cap}: a larger step")

    def make():
        if isinstance(start, int) and isinstance(step, int):
            values = [start + k * step for k in range(n)]
        else:
            values = (start + np.arange(n) * step).tolist()
        values = [v if integer else float(v) for v in values]
        _distinct(file, at, values)
        return values

    return Axis(name, at, n, make)


def _distinct(file, at, values: list):
    """A range's values, in order, each differing from the one before (rounding can make two equal)."""
    same = next((i for i in range(1, len(values)) if values[i] == values[i - 1]), None)
    if same is not None:
        raise SpecError(
            file,
            at,
            f"the values repeat: [{same - 1}] and [{same}] are both {values[same]!r} (the step is below the "
            "values' resolution); give a larger step or fewer values",
        )


def grid(file, base, table, variables, path) -> dict:
    """A [grid] table: name -> its Axis (values not made yet)."""
    if not isinstance(table, dict):
        raise SpecError(file, base, "grid is a table: name = [values] or name = {start, stop, step | num}")
    out = {}
    for name, entry in table.items():
        at = key(base, name)
        var = check_name(file, at, name, variables, path)
        if isinstance(entry, list):
            out[name] = _list_axis(file, at, name, var, entry, path)
        elif isinstance(entry, dict):
            if name == "preset" or (var is not None and var.type == "Boolean"):
                raise SpecError(file, at, f"{name} takes no range: list its values")
            out[name] = _range_axis(file, at, name, var, entry, path)
        else:
            raise SpecError(
                file,
                at,
                f"a grid entry is a list of values or a range table, not {typename(entry)} "
                f"(a single value goes in [fixed])",
            )
    return out


def random(file, base, table, variables, path):
    """A [random] table: ({name: (distribution, parameters)}, count, seed). The count is checked
    against the cap where the scenario's size is known."""
    if not isinstance(table, dict):
        raise SpecError(file, base, "random is a table: count = N, seed = S, name = {uniform = [a, b]} ...")
    n, seed = table.get("count"), table.get("seed", 0)
    draws = {}
    for name, entry in table.items():
        if name in ("count", "seed"):
            continue
        at = key(base, name)
        var = check_name(file, at, name, variables, path)
        if not isinstance(entry, dict) or len(entry) != 1 or next(iter(entry)) not in DISTRIBUTIONS:
            forms = ", ".join(f"{{{d} = {p}}}" for d, p in DISTRIBUTIONS.items())
            raise SpecError(file, at, "a random entry is one of " + forms)
        ((dist, params),) = entry.items()
        pat = key(at, dist)
        if (
            not isinstance(params, list)
            or len(params) != 2
            or any(isinstance(p, bool) or not isinstance(p, (int, float)) for p in params)
        ):
            raise SpecError(file, pat, f"{dist} takes {DISTRIBUTIONS[dist]}, two numbers; got {params!r}")
        kind = "master.delay" if var is None else var.type
        if name == "preset" or kind == "Boolean":
            raise SpecError(file, at, f"{name} cannot be drawn at random: give its values in [grid]")
        if dist == "integers":
            if kind not in ("Integer", "master.delay"):
                raise SpecError(file, at, f"integers draws Integers from two Integer bounds; {name} is {kind}")
            if any(not isinstance(p, int) for p in params):
                raise SpecError(file, at, f"integers takes two Integer bounds, got {params}")
            if params[1] < params[0]:
                raise SpecError(file, at, f"integers has no values: low {params[0]} > high {params[1]}")
            for p, what in zip(params, ("low", "high")):
                if var is None:
                    check_value(file, pat, name, var, p, path)
                else:
                    _in_range(file, pat, var, p, what)
        else:
            if kind != "Real":
                raise SpecError(file, at, f"{dist} draws Reals; {name} is an Integer: use {{integers = [low, high]}}")
            bad = next((p for p in params if not math.isfinite(p)), None)
            if bad is not None:
                what = "low and high" if dist == "uniform" else "the mean and the std"
                raise SpecError(
                    file,
                    pat,
                    f"{dist} = {params!r}: {bad!r} is not a finite number; give {what} as finite numbers "
                    f"({name} takes {var.allowed()})",
                )
            if dist == "uniform":
                if not params[0] < params[1]:
                    raise SpecError(file, at, f"uniform needs low < high, got {params}")
                for p, what in zip(params, ("low", "high")):
                    _in_range(file, pat, var, float(p), what)
            if dist == "normal":
                if not params[1] > 0:
                    raise SpecError(file, at, f"normal needs std > 0, got {params[1]}")
                _in_range(file, pat, var, float(params[0]), "mean")
        draws[name] = (dist, [float(p) if dist != "integers" else p for p in params])
    if draws and n is None:
        raise SpecError(file, key(base, "count"), "random draws need a run count: count = N")
    if n is not None:
        if isinstance(n, bool) or not isinstance(n, int):
            raise SpecError(file, key(base, "count"), f"the run count is an Integer; {n!r} is {typename(n)}")
        if n <= 0:
            raise SpecError(file, key(base, "count"), f"the run count must be positive, got {n}")
        if n > MAX_RUNS:
            raise SpecError(
                file,
                key(base, "count"),
                f"count = {count(n)} draws, but a sweep takes at most {count(MAX_RUNS)} runs (grids and draws "
                "together): lower count",
            )
        if not draws:
            raise SpecError(file, base, "count is given but nothing is drawn: name = {uniform = [a, b]} ...")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise SpecError(file, key(base, "seed"), f"the seed is an Integer >= 0, got {seed!r}")
    return draws, n, seed


def number(file, at, value, what: str, unit: str = "s", positive=True) -> float:
    """A finite number (a time, a bound), positive unless `positive` is False."""
    sign = "a positive" if positive else "a"
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise SpecError(file, at, f"{what} is {sign} number ({unit}); {value!r} is {typename(value)}")
    if not math.isfinite(value):
        raise SpecError(file, at, f"{what} = {value!r} is not a finite number: give {sign} number ({unit})")
    if positive and value <= 0:
        raise SpecError(file, at, f"{what} must be positive, got {value}")
    return float(value)
