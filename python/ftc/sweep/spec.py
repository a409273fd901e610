"""A sweep spec (sweeps/*.toml) read and checked as a whole: `load_spec`. Every refusal is a
SpecError (`FILE: KEY: why`) before any run exists: the run count is the product of the grid's
sizes and the draws, known and capped before any list is made; the runs are made when first asked
for (`Spec.runs`), so that `--check` counts a spec of any size at once."""

from __future__ import annotations

import hashlib
import os
import stat
import tomllib
from pathlib import Path

from ftc import archive
from ftc.sweep import values
from ftc.sweep.keys import SpecError, key, typename
from ftc.sweep.limits import MAX_RUNS, count
from ftc.sweep.metrics import PER_JOINT, joints
from ftc.sweep.runs import Expansion, Scenario
from ftc.sweep.variables import (
    FILE_SUFFIX,
    FMU_NAME,
    PAPER_ARM,
    PATHS,
    ROLES,
    catalogue,
    fmt,
    fmt_list,
    joint_count,
    packaged_robots,
    robot_fmus,
)

SPEC_KEYS = {
    "name", "description", "robot", "fmu", "stop_time", "step", "metrics", "batch", "monitor", "fixed", "grid",
    "random", "scenario", "plots",
}  # fmt: skip
PACKAGE_ROBOT = "cargo run --release --bin package -- --urdf FILE --name {name}"
PACKAGE_ARM = "cargo run --release --bin package"
# A spec is a small text: a list of a million values is some 20 MB of TOML.
MAX_SPEC_BYTES = 64 << 20
SCENARIO_KEYS = {"name", "fmu", "stop_time", "step", "metrics", "fixed", "grid", "random"}
MONITOR = {"start": 3.0, "recovery_bound": 1e-3, "divergence_bound": 1.0}
METRIC_SOURCES = ("auto", "fmu", "samples")


class Spec:
    """A checked spec: its scenarios, the run count, and the runs (made on first use)."""

    def __init__(
        self, file, name, description, monitor, batch, expansion: Expansion, fmus, varied, plots, text,
        robot=None, joints=2,
    ):  # fmt: skip
        self.file, self.name, self.description = Path(file), name, description
        self.monitor, self.batch, self.fmus = monitor, batch, fmus
        self.robot = robot  # None: the paper's arm
        self.joints = joints  # the FMUs' joint count: the row's columns rmse[1] ... rmse[joints]
        self.varied = varied  # column name -> type ("Real", "Integer", "Boolean", "String")
        self.plots, self.text = plots, text
        self.scenarios = [s for s, _ in expansion.scenarios]
        self.count = sum(s.size for s in self.scenarios)
        self._expansion, self._runs = expansion, None

    @property
    def runs(self) -> list:
        if self._runs is None:
            self._runs = self._expansion.runs()
        return self._runs

    @runs.setter
    def runs(self, runs: list):
        self._runs = runs

    @property
    def fingerprint(self) -> str:
        return hashlib.sha256(self.text.encode()).hexdigest()[:16]

    def describe_varied(self) -> list:
        """Lines saying what each scenario varies."""

        lines = []
        for s in self.scenarios:
            variables = catalogue(s.fmu, self.fmus)

            def named(k, v, variables=variables):
                codes = variables[k].codes if k in variables else None
                return [{c: n for n, c in codes.items()}.get(x, x) for x in v] if codes else v

            parts = [f"`{k}` ∈ {fmt_list(named(k, v))}" for k, v in s.grid.items()]
            parts += [f"`{k}` ~ {d}({', '.join(fmt(x) for x in p)})" for k, (d, p) in s.random.items()]
            if s.count:
                parts.append(f"{s.count} draws (seed {s.seed})")
            lines.append(f"{s.name}: " + ("; ".join(parts) if parts else "nothing varied"))
        return lines


def has_monitor(variables: dict, n: int = 2) -> bool:
    """Whether a closed-loop FMU of n joints computes the metrics itself (its monitor.* outputs)."""
    per_joint = all(f"monitor.{m}[{j}]" in variables for m in PER_JOINT for j in joints(n))
    return per_joint and "monitor.diverged" in variables


def _robot(file, data: dict) -> str | None:
    """The spec's robot: None for the paper's arm (no `robot`, or robot = "Arm"), else its FMU name."""
    if "robot" not in data:
        return None
    robot = data["robot"]
    if not isinstance(robot, str) or FMU_NAME.fullmatch(robot) is None:
        shown = repr(robot) if len(repr(robot)) <= 80 else f"{repr(robot)[:60]}… ({len(robot)} characters)"
        raise SpecError(
            file,
            "robot",
            f"the robot is its FMU name (<NAME>ClosedLoop.fmu, <NAME>Controller.fmu + <NAME>Plant.fmu in "
            f"the FMU folder): a letter, then letters, digits and '_'; got {shown}",
        )
    longest = max(len(suffix) for suffix in FILE_SUFFIX.values())
    if len(robot) + longest > MAX_FILE_NAME:
        raise SpecError(
            file,
            "robot",
            f"a robot name of {len(robot)} characters makes FMU file names longer than the {MAX_FILE_NAME} "
            f"a file system takes (<NAME>{max(FILE_SUFFIX.values(), key=len)}): give the name the robot was "
            f"packaged under, at most {MAX_FILE_NAME - longest} characters",
        )
    return None if robot == PAPER_ARM else robot


# The longest file name Linux, macOS and Windows file systems take (bytes; an FMU name is ASCII).
MAX_FILE_NAME = 255


def _read(file: Path) -> str:
    """The spec's text: a regular file (a FIFO would block, a device never end) of at most
    MAX_SPEC_BYTES, in UTF-8; SpecError otherwise."""
    try:
        fd = os.open(file, os.O_RDONLY | os.O_NONBLOCK)
    except OSError as e:
        raise SpecError(file, "", f"cannot read the spec: {e.strerror}") from None
    with os.fdopen(fd, "rb") as f:
        st = os.fstat(f.fileno())
        if not stat.S_ISREG(st.st_mode):
            raise SpecError(file, "", "the spec is not a regular file")
        if st.st_size > MAX_SPEC_BYTES:
            why = f"the spec has {st.st_size} bytes, more than the {MAX_SPEC_BYTES >> 20} MiB a spec takes"
            raise SpecError(file, "", why)
        try:
            data = f.read(MAX_SPEC_BYTES + 1)
        except OSError as e:
            raise SpecError(file, "", f"cannot read the spec: {e.strerror}") from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise SpecError(file, "", f"the spec is not UTF-8 text (byte {e.start}): TOML is UTF-8") from None


def load_spec(file: Path | str, fmus: dict | None = None) -> Spec:
    """Reads and checks a spec and expands its runs; SpecError before anything runs."""
    file = Path(file)
    text = _read(file)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise SpecError(file, "", f"not valid TOML: {e}") from None
    unknown = set(data) - SPEC_KEYS
    if unknown:
        raise SpecError(file, key(sorted(unknown)[0]), f"unknown key; a spec has {', '.join(sorted(SPEC_KEYS))}")
    robot = _robot(file, data)
    fmus = dict(fmus or robot_fmus(robot or PAPER_ARM))
    name = data.get("name", file.stem)
    if not isinstance(name, str) or not name or not name.replace("_", "").replace("-", "").replace(".", "").isalnum():
        raise SpecError(
            file, "name", f"the sweep's name names its folder: letters, digits, '_', '-', '.'; got {name!r}"
        )
    description = data.get("description", "")
    if not isinstance(description, str):
        raise SpecError(file, "description", f"the description is a string, not {typename(description)}")
    monitor = dict(MONITOR)
    monitor_table = data.get("monitor", {})
    if not isinstance(monitor_table, dict):
        raise SpecError(file, "monitor", f"monitor is a table: {', '.join(f'{k} = ...' for k in MONITOR)}")
    for k, v in monitor_table.items():
        if k not in MONITOR:
            raise SpecError(file, key("monitor", k), f"unknown key; the monitor has {', '.join(MONITOR)}")
        unit = "s" if k == "start" else "rad"
        monitor[k] = values.number(file, key("monitor", k), v, f"monitor.{k}", unit, positive=k != "start")
    batch = data.get("batch")
    if batch is not None and (isinstance(batch, bool) or not isinstance(batch, int) or batch <= 0):
        raise SpecError(file, "batch", f"the batch size is a positive Integer, got {batch!r}")

    scenario_tables = data.get("scenario", [{}])
    if not isinstance(scenario_tables, list) or not scenario_tables:
        raise SpecError(file, "scenario", "scenarios are an array of tables: [[scenario]] ...")
    scenarios = []
    expansion = Expansion(file, fmus, monitor, robot)
    varied: dict = {}
    total = 0
    for si, st in enumerate(scenario_tables):
        base = key("scenario", si) if "scenario" in data else ""
        if not isinstance(st, dict):
            raise SpecError(file, base, f"a scenario is a table ([[scenario]] ...), not {typename(st)}")
        s = _scenario(file, data, st, si, base, name, scenarios, fmus, robot)
        if scenarios and s.joints != scenarios[0].joints:
            raise SpecError(
                file,
                key(base, "fmu"),
                f"{s.name!r} runs {s.joints} joints, {scenarios[0].name!r} {scenarios[0].joints}: "
                "one sweep, one joint count",
            )
        # The cap, from the sizes alone: nothing is made yet.
        total += s.size
        if total > MAX_RUNS:
            parts = [f"{n} ({len(a)} values)" for n, a in s.grid.items()] + ([f"{s.count} draws"] if s.count else [])
            made = f"{' x '.join(parts)} = {count(s.size)} runs"
            if s.size <= MAX_RUNS:
                made = f"the scenarios up to {s.name!r} make {count(total)} runs"
            raise SpecError(
                file,
                base or ("grid" if s.grid else key("random", "count")),
                f"{made}, but a sweep takes at most {count(MAX_RUNS)}: fewer values or draws, or several sweeps",
            )
        s.grid = {n: axis.make() for n, axis in s.grid.items()}
        expansion.check(s, base)
        scenarios.append(s)
        variables = catalogue(s.fmu, fmus)
        for n in [*s.grid, *s.random]:
            t = "String" if n == "preset" else "Integer" if n == "master.delay" else variables[n].type
            if varied.setdefault(n, t) != t:
                raise SpecError(file, n, f"{n} is varied with two types across scenarios")
    plots = _plots(file, data.get("plots", {}), varied)
    n_joints = scenarios[0].joints
    return Spec(file, name, description, monitor, batch, expansion, fmus, varied, plots, text, robot, n_joints)


def _scenario(
    file, data: dict, st: dict, si: int, base: str, spec_name: str, earlier: list, fmus: dict, robot: str | None
) -> Scenario:
    """One scenario: the spec's top-level settings with the [[scenario]] table's over them."""

    def k(*p):
        return key(base, *p) if base else key(*p)

    unknown = set(st) - SCENARIO_KEYS
    if unknown:
        raise SpecError(file, k(sorted(unknown)[0]), f"unknown key; a scenario has {', '.join(sorted(SCENARIO_KEYS))}")
    sname = st.get("name", spec_name if not base else f"scenario {si + 1}")
    if not isinstance(sname, str):
        raise SpecError(file, k("name"), f"a scenario's name is a string, got {sname!r}")
    if any(s.name == sname for s in earlier):
        raise SpecError(file, k("name"), f"two scenarios are named {sname!r}")
    path = st.get("fmu", data.get("fmu", "closed_loop"))
    if path not in PATHS:
        closed, controller, plant = (Path(fmus[r]).stem for r in ("closed_loop", "controller", "plant"))
        raise SpecError(
            file,
            k("fmu") if "fmu" in st else "fmu",
            f'fmu is "closed_loop" ({closed}.fmu) or "two_fmus" ({controller} + {plant} '
            f"through the fmpy master), not {path!r}",
        )
    repackage = f"`{PACKAGE_ROBOT.format(name=robot)}` (FILE: its URDF)" if robot else f"`{PACKAGE_ARM}`"
    for role in ROLES[path]:
        if _is_file(fmus[role]):
            continue
        if robot is None:
            raise SpecError(file, "fmu", f"{fmus[role]} is missing: run {repackage} first")
        others = [r for r in packaged_robots(path, Path(fmus[role]).parent) if r != robot]
        raise SpecError(
            file,
            "robot",
            f'{fmus[role]} is missing (robot = "{robot}", fmu = "{path}"): package the robot with {repackage}'
            + (f"; robots with these FMUs in {Path(fmus[role]).parent}: {', '.join(others)}" if others else ""),
        )
    try:
        variables = catalogue(path, fmus)
    except archive.ArchiveError as e:
        raise SpecError(file, "robot" if robot else "fmu", f"{e}: package it again with {repackage}") from None
    n_joints, disagree = joint_count(path, variables)
    if disagree:
        raise SpecError(file, "robot" if robot else "fmu", f"{variables.label}: {disagree}")
    stop_time = values.number(file, k("stop_time"), st.get("stop_time", data.get("stop_time", 30.0)), "stop_time")
    metrics = st.get("metrics", data.get("metrics", "auto"))
    if metrics not in METRIC_SOURCES:
        raise SpecError(file, k("metrics"), f"metrics is one of {', '.join(METRIC_SOURCES)}, not {metrics!r}")
    if path == "two_fmus":
        if metrics == "fmu":
            raise SpecError(
                file, k("metrics"), 'the two-FMU path computes its metrics from the samples: metrics = "samples"'
            )
        metrics = "samples"
    elif metrics == "auto":
        metrics = "fmu" if has_monitor(variables, n_joints) else "samples"
    elif metrics == "fmu" and not has_monitor(variables, n_joints):
        raise SpecError(
            file,
            k("metrics"),
            f'this {Path(fmus["closed_loop"]).name} has no monitor.* outputs: rebuild it, or metrics = "samples"',
        )
    fixed, grid, random, n_draws, seed = {}, {}, {}, None, 0
    for layer, lk in ((data, ""), (st, base)):
        if layer is st and not base:
            continue

        def kk(*p, lk=lk):
            return key(lk, *p) if lk else key(*p)

        table = layer.get("fixed", {})
        if not isinstance(table, dict):
            raise SpecError(file, kk("fixed"), "fixed is a table: name = value")
        for n, v in table.items():
            var = values.check_name(file, kk("fixed", n), n, variables, path)
            if isinstance(v, (list, dict)):
                raise SpecError(file, kk("fixed", n), "a fixed setting is one value (lists go in [grid])")
            fixed[n] = values.check_value(file, kk("fixed", n), n, var, v, path)
        grid.update(values.grid(file, kk("grid"), layer.get("grid", {}), variables, path))
        if "random" in layer:
            random, n_draws, seed = values.random(file, kk("random"), layer["random"], variables, path)
    both = (set(fixed) & set(grid)) | (set(fixed) & set(random)) | (set(grid) & set(random))
    if both:
        raise SpecError(
            file, k() if base else "grid", f"{sorted(both)[0]} is both fixed and varied, or both on a grid and drawn"
        )
    default_step = min(stop_time, 1000.0) if metrics == "fmu" else None
    step = st.get("step", data.get("step"))
    step = default_step if step is None else values.number(file, k("step"), step, "step")
    if step is not None and step > 1000.0 and path == "closed_loop":
        raise SpecError(file, k("step"), f"a step of {step} s exceeds the 10^6 ticks (1000 s) one fmi2DoStep takes")
    return Scenario(sname, path, stop_time, step, metrics, fixed, grid, random, n_draws, seed, joints=n_joints)


def _is_file(path) -> bool:
    """Whether `path` is a regular file (False for a name the file system refuses, too long say)."""
    try:
        return Path(path).is_file()
    except OSError:
        return False


def _plots(file, plots, varied: dict) -> dict:
    if not isinstance(plots, dict) or set(plots) - {"heatmap", "metric"}:
        raise SpecError(file, "plots", 'plots has heatmap = ["name 1", "name 2"] and metric = "rmse"')
    if "heatmap" in plots:
        hm = plots["heatmap"]
        if not (isinstance(hm, list) and len(hm) == 2 and all(isinstance(h, str) for h in hm)):
            raise SpecError(file, "plots.heatmap", 'heatmap names two varied parameters: ["a", "b"]')
        numeric = [n for n, t in varied.items() if t in ("Real", "Integer")]
        for h in hm:
            if h not in numeric:
                raise SpecError(
                    file,
                    "plots.heatmap",
                    f"{h!r} is not a varied Real or Integer parameter; varied: {', '.join(numeric) or 'none'}",
                )
    if plots.get("metric", "rmse") not in PER_JOINT:
        raise SpecError(file, "plots.metric", f"metric is one of {', '.join(PER_JOINT)}")
    return plots
