"""A scenario expanded into runs: every grid point crossed with every random draw, each run with
the settings it makes and a stable id (a hash of its scenario and every value it sets).

The checks that need the values (the draws, the sample period a run ends up with) run on the
scenario's lists and draws, never on its runs: a spec is refused or counted before any run exists."""

from __future__ import annotations

import hashlib
import itertools
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ftc.sweep.keys import SpecError, key
from ftc.sweep.limits import MAX_STEPS, count
from ftc.sweep.values import preset_values
from ftc.sweep.variables import PSEUDO, catalogue, fmt, indexed


@dataclass
class Scenario:
    name: str
    fmu: str
    stop_time: float
    step: float | None
    metrics: str
    fixed: dict  # name -> value (selectors by number)
    grid: dict  # name -> list of values (while being checked: name -> values.Axis)
    random: dict  # name -> (distribution, parameters)
    count: int | None
    seed: int
    draws: dict = field(default_factory=dict)  # name -> the count values drawn
    joints: int = 2  # the FMUs' joint count

    @property
    def size(self) -> int:
        return math.prod(len(v) for v in self.grid.values()) * (self.count or 1)


@dataclass
class Run:
    index: int
    run_id: str
    scenario: str
    fmu: str
    stop_time: float
    step: float
    metrics: str  # "fmu" or "samples"
    settings: dict  # every FMU variable set, in order: preset, fixed, varied
    varied: dict  # the varied settings (columns), pseudo-settings included
    preset: str
    delay: int
    fault_onset: float

    def payload(self, catalogue_: dict, monitor: dict) -> dict:
        """What a worker needs of this run (plain data: it is pickled to the worker)."""
        return {
            "run_id": self.run_id,
            "index": self.index,
            "fmu": self.fmu,
            "stop_time": self.stop_time,
            "step": self.step,
            "metrics": self.metrics,
            "delay": self.delay,
            "fault_onset": self.fault_onset,
            "monitor": monitor,
            "settings": [(n, catalogue_[n].type, v) for n, v in self.settings.items()],
        }


def draw(name: str, dist: str, params, n: int, seed: int) -> np.ndarray:
    """n draws for one parameter from its own stream (the seed and the name): adding a parameter
    or raising the count leaves the other draws, and so the other run ids, as they were."""
    stream = int.from_bytes(hashlib.sha256(name.encode()).digest()[:8], "little")
    rng = np.random.default_rng([seed, stream])
    if dist == "uniform":
        return rng.uniform(params[0], params[1], n)
    if dist == "normal":
        return rng.normal(params[0], params[1], n)
    return rng.integers(params[0], params[1], n, endpoint=True)


def run_id(
    scenario: str,
    fmu: str,
    stop_time: float,
    step: float,
    metrics: str,
    monitor: dict,
    delay: int,
    preset: str,
    settings: dict,
    robot: str | None = None,
) -> str:
    """A run's id: a hash of everything that makes the run; a robot's name is part of it (the
    paper's arm, robot None, keeps the ids it always had)."""
    config = {
        "scenario": scenario,
        "fmu": fmu,
        "stop_time": stop_time,
        "step": step,
        "metrics": metrics,
        "monitor": monitor,
        "delay": delay,
        "preset": preset,
        "settings": {k: repr(v) for k, v in sorted(settings.items())},
    }
    if robot is not None:
        config["robot"] = robot
    return hashlib.sha256(json.dumps(config, sort_keys=True).encode()).hexdigest()[:16]


def fault_onset(settings: dict, variables: dict) -> float:
    """When the plant's active fault sets in: the earliest onset Tf[i] over the joints (all n of
    them, as the closed-loop FMU's monitor takes it, whatever the fault's size on each); inf
    without a fault."""

    def value(n):
        return settings.get(n, variables[n].start)

    kind = {1: "incipient", 2: "abrupt"}.get(value("plant.fault"))
    if not kind:
        return math.inf
    n = indexed(variables, f"plant.{kind}.Tf[{{i}}]")
    return min(value(f"plant.{kind}.Tf[{j}]") for j in range(1, n + 1))


class Expansion:
    """A spec's scenarios and the runs they make. `check` does every check that needs a
    scenario's values, at the cost of its lists and draws; `runs` makes the runs, in order."""

    def __init__(self, file, fmus: dict, monitor: dict, robot: str | None = None):
        self.file, self.fmus, self.monitor, self.robot = file, fmus, monitor, robot
        self.scenarios: list = []  # (scenario, its key path)
        self._presets: dict = {}  # preset as given -> its controller values

    def preset(self, name: str, at, variables: dict) -> dict:
        if name not in self._presets:
            controller = self.fmus.get("controller")
            if (controller is None or not Path(controller).is_file()) and "closed_loop" in self.fmus:
                controller = self.fmus["closed_loop"]  # a robot packaged with its closed loop only
            self._presets[name] = preset_values(self.file, at, name, variables, controller)
        return self._presets[name]

    def check(self, s: Scenario, base: str) -> None:
        """The draws (finite, in the variable's range, no two alike), the presets, the sample
        period of every run against the step, and the steps a run takes. Then keeps `s`."""
        variables = catalogue(s.fmu, self.fmus)

        def at(*parts):
            return key(base, *parts) if base else key(*parts)

        drawn = {}
        for name, (dist, params) in s.random.items():
            drawn[name] = draw(name, dist, params, s.count, s.seed)
            _check_draws(self.file, at("random", name, dist), name, variables.get(name), drawn[name])
            s.draws[name] = drawn[name].tolist()
        if drawn and s.count > 1:
            _check_distinct_draws(self.file, at("random"), drawn)
        presets = s.grid.get("preset", [s.fixed["preset"]] if "preset" in s.fixed else [])
        for p in presets:
            self.preset(p, at("grid" if "preset" in s.grid else "fixed", "preset"), variables)
        periods = self._values_taken(s, "controller.sample_period", variables)
        longest = s.stop_time / (s.step if s.step is not None else min(periods))
        if longest > MAX_STEPS:
            step = f"steps of {fmt(s.step)} s" if s.step is not None else f"sample periods of {fmt(min(periods))} s"
            raise SpecError(
                self.file,
                at("stop_time"),
                f"stop_time = {fmt(s.stop_time)} s in {step} is {longest:.3g} communication steps a run; a run "
                f"takes at most {count(MAX_STEPS)}: a shorter stop_time or a longer step",
            )
        if s.metrics == "samples":
            step = s.step
            for period in periods:
                if step is not None and abs(step - period) > 1e-12 * period:
                    raise SpecError(
                        self.file,
                        at("step"),
                        f"metrics from the samples need a sample at every tick: step = "
                        f"{period:g} s (controller.sample_period), not {step:g}",
                    )
        delays = self._values_taken(s, "master.delay", variables)
        if max(delays) > longest:
            raise SpecError(
                self.file,
                at("fixed" if "master.delay" in s.fixed else "grid", "master.delay"),
                f"master.delay = {max(delays)} samples is more than the {int(longest)} steps of a run: "
                "give a delay in [0, stop_time / step]",
            )
        self.scenarios.append((s, base))

    def _values_taken(self, s: Scenario, name: str, variables: dict) -> list:
        """Every value a setting takes over the scenario's runs: its grid values or draws, its fixed
        value, else each preset's, else the FMU's start value."""
        if name in s.grid:
            return list(s.grid[name])
        if name in s.draws:
            return list(s.draws[name])
        if name in s.fixed:
            return [s.fixed[name]]
        if name == "master.delay":
            return [0]
        default = variables[name].start
        presets = s.grid.get("preset", [s.fixed["preset"]] if "preset" in s.fixed else [])
        return [self._presets[p].get(name, default) for p in presets] or [default]

    def runs(self) -> list:
        """The runs of every scenario, in order; SpecError if two are the same (the checks rule it out)."""
        runs, ids = [], {}
        for s, base in self.scenarios:
            variables = catalogue(s.fmu, self.fmus)
            grid_points = itertools.product(*s.grid.values()) if s.grid else [()]
            for point in grid_points:
                for r in range(s.count or 1):
                    chosen = {**dict(zip(s.grid, point, strict=True)), **{n: d[r] for n, d in s.draws.items()}}
                    all_set = {**s.fixed, **chosen}
                    preset = all_set.get("preset", "")
                    delay = all_set.get("master.delay", 0)
                    settings = {}
                    if preset:
                        settings.update(self._presets[preset])
                    settings.update({n: v for n, v in all_set.items() if n not in PSEUDO})
                    period = float(
                        settings.get("controller.sample_period", variables["controller.sample_period"].start)
                    )
                    run_step = s.step if s.step is not None else period
                    rid = run_id(
                        s.name, s.fmu, s.stop_time, run_step, s.metrics, self.monitor, delay, preset, settings,
                        self.robot,
                    )  # fmt: skip
                    if rid in ids:
                        raise SpecError(
                            self.file,
                            base or "grid",
                            f"two runs are the same (run {ids[rid]} and run {len(runs)}): {chosen}",
                        )
                    ids[rid] = len(runs)
                    onset = fault_onset(settings, variables)
                    runs.append(
                        Run(
                            len(runs), rid, s.name, s.fmu, s.stop_time, run_step, s.metrics, settings, chosen,
                            preset, delay, onset,
                        )
                    )  # fmt: skip
        return runs


def _check_draws(file, at, name: str, var, values: np.ndarray) -> None:
    """Every draw finite and in the variable's range (normal draws are unbounded; uniform ones can
    overflow when the bounds are far apart)."""
    if var is None:  # master.delay: integers within checked bounds
        return
    low, high = var.bounds
    with np.errstate(invalid="ignore"):
        bad = ~np.isfinite(values) | (values < low) | (values > high)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise SpecError(
            file,
            at,
            f"{bad.sum()} of the {len(values)} draws are outside what {name} takes ({var.allowed()}), the first "
            f"(draw {i}) {fmt(float(values[i]))}: narrow the distribution",
        )


def _check_distinct_draws(file, at, drawn: dict) -> None:
    """No two draws alike in every parameter: they would make two runs the same at every grid point."""
    for values in drawn.values():
        ordered = np.sort(values)
        if (ordered[1:] != ordered[:-1]).all():
            return  # one parameter never repeats (any Real draw, as a rule): neither do the draws
    rows = np.column_stack([v.astype(float) for v in drawn.values()])
    order = np.lexsort(rows.T[::-1])
    ordered = rows[order]
    same = np.flatnonzero((ordered[1:] == ordered[:-1]).all(axis=1))
    if same.size:
        first, second = sorted(order[[same[0], same[0] + 1]].tolist())
        shown = ", ".join(f"{n} = {fmt(v[first].item())}" for n, v in drawn.items())
        raise SpecError(
            file,
            at,
            f"draws {first} and {second} of the {len(rows)} are the same ({shown}), and {same.size} draws repeat "
            "an earlier one: each would be a run twice; widen the ranges or lower count",
        )


def column_value(run: Run, name: str, fmus: dict):
    """A varied column's value in a run that may not vary it: its setting or the FMU's start value."""
    if name in run.varied:
        return run.varied[name]
    if name == "preset":
        return run.preset
    if name == "master.delay":
        return run.delay
    if name in run.settings:
        return run.settings[name]
    return catalogue(run.fmu, fmus)[name].start
