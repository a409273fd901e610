"""What a spec can name: the parameters of the FMUs on each path with their declared ranges (and
the controller's external reference inputs), selectors by name, the settings that are not FMU
variables; the FMUs a spec's `robot` selects and the joint count they have."""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

from ftc import archive, master, paths
from ftc.sweep.limits import INT32

PATHS = ("closed_loop", "two_fmus")
# The FMUs of each path, by role; the paper's arm is the robot named "Arm".
ROLES = {"closed_loop": ("closed_loop",), "two_fmus": ("controller", "plant")}
FILE_SUFFIX = {"closed_loop": "ClosedLoop.fmu", "controller": "Controller.fmu", "plant": "Plant.fmu"}
PAPER_ARM = paths.ARM
# The packager's rule for an FMU name (src/models/robot.rs, RobotSpec::choose).
FMU_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*")
# The controller's external reference (its `reference` = 2): inputs nothing else drives in a
# sweep, so a spec may set them like parameters; they hold that value (or their start value) for
# the whole run.
REFERENCE_INPUT = re.compile(r"controller\.(q_ref|qdot_ref|qddot_ref)\[\d+\]")
# Settings that are not FMU variables.
PSEUDO = {
    "preset": "a preset name (presets/*.ssv) or a path to an .ssv file",
    "master.delay": "the fmpy master's computation delay in samples (two_fmus only)",
}


@dataclass
class Var:
    name: str
    type: str
    start: object
    causality: str
    variability: str
    min: float | int | None = None  # as declared in modelDescription.xml (the variable's or its type's)
    max: float | int | None = None
    codes: dict | None = None  # a selector's codes by name, as its description lists them (ftc.master.selector)

    @property
    def bounds(self) -> tuple:
        """(low, high) a value must lie in: the declared ones, for an Integer within Int32 too."""
        if self.type == "Integer":
            low = INT32[0] if self.min is None else max(INT32[0], self.min)
            high = INT32[1] if self.max is None else min(INT32[1], self.max)
            return low, high
        return (-math.inf if self.min is None else self.min), (math.inf if self.max is None else self.max)

    def allowed(self) -> str:
        """The values it takes, as a message says it: 'finite Reals >= 0', 'Integers in [1, 3]'."""
        low, high = self.bounds
        if self.type == "Integer":
            return f"Integers in [{low}, {high}]"
        if math.isinf(low) and math.isinf(high):
            return "finite Reals"
        if math.isinf(high):
            return f"finite Reals >= {fmt(low)}"
        if math.isinf(low):
            return f"finite Reals <= {fmt(high)}"
        return f"Reals in [{fmt(low)}, {fmt(high)}]"

    def declared(self) -> bool:
        return self.min is not None or self.max is not None

    @property
    def settable(self) -> bool:
        """A parameter, or one of the controller's external reference inputs."""
        if self.causality == "parameter":
            return True
        return self.causality == "input" and REFERENCE_INPUT.fullmatch(self.name) is not None


def robot_fmus(robot: str, folder: Path | None = None) -> dict:
    """The FMUs of a robot by role: <folder>/<robot>ClosedLoop.fmu, <robot>Controller.fmu and
    <robot>Plant.fmu (the paper's arm is "Arm"; the folder defaults to ftc.paths.fmu_dir())."""
    folder = Path(folder) if folder is not None else paths.fmu_dir()
    return {role: folder / f"{robot}{suffix}" for role, suffix in FILE_SUFFIX.items()}


def packaged_robots(path: str, folder: Path | None = None) -> list:
    """The robots with the FMUs of a path in the folder (default ftc.paths.fmu_dir()), the paper's
    arm left out."""
    folder = Path(folder) if folder is not None else paths.fmu_dir()
    names = {p.name[: -len("Plant.fmu")] for p in folder.glob("*Plant.fmu")}
    found = [n for n in names if all(f.is_file() for r, f in robot_fmus(n, folder).items() if r in ROLES[path])]
    return sorted(n for n in found if n != PAPER_ARM)


def _bound(text, kind: str):
    if text is None:
        return None
    return int(text) if kind == "Integer" else float(text)


def _variables(fmu: Path, prefix: str = "") -> dict:
    """The FMU's variables as a spec names them; ArchiveError if it is not a whole FMU (ftc.archive)."""
    out = {}
    for v in archive.model_description(fmu).modelVariables:
        start = v.start
        if start is not None:
            cast = {"Real": float, "Integer": int, "Enumeration": int}.get(v.type, lambda s: s in ("true", "1", True))
            start = cast(start)
        kind = "Integer" if v.type == "Enumeration" else v.type
        declared = v.declaredType
        low = v.min if v.min is not None else getattr(declared, "min", None)
        high = v.max if v.max is not None else getattr(declared, "max", None)
        bounds = (_bound(low, kind), _bound(high, kind)) if kind in ("Real", "Integer") else (None, None)
        codes = master.selector_codes(v) or None
        out[prefix + v.name] = Var(prefix + v.name, kind, start, v.causality, v.variability, *bounds, codes)
    return out


class Catalogue(dict):
    """name -> Var of one path, with the FMUs it comes from as a message names them (`label`)."""

    label: str = ""


def fmu_label(path: str, fmus: dict) -> str:
    """The FMUs of a path as messages and summary.md name them: "ArmClosedLoop.fmu" or
    "ArmController.fmu + ArmPlant.fmu"."""
    return " + ".join(Path(fmus[role]).name for role in ROLES[path])


_CATALOGUES: dict = {}


def catalogue(path: str, fmus: dict) -> Catalogue:
    """The variables a spec can name on a path: `controller.<name>`, `plant.<name>` (and monitor.*)."""
    cache_key = (path, tuple(sorted((k, str(v)) for k, v in fmus.items())))
    if cache_key not in _CATALOGUES:
        if path == "closed_loop":
            found = Catalogue(_variables(fmus["closed_loop"]))
        else:
            found = Catalogue({**_variables(fmus["controller"], "controller."), **_variables(fmus["plant"], "plant.")})
        found.label = fmu_label(path, fmus)
        _CATALOGUES[cache_key] = found
    return _CATALOGUES[cache_key]


def indexed(variables: dict, pattern: str, causality: str | None = None) -> int:
    """How many of pattern.format(i=1), pattern.format(i=2), ... the variables hold, in a row."""
    n = 0
    while (v := variables.get(pattern.format(i=n + 1))) is not None and causality in (None, v.causality):
        n += 1
    return n


def joint_count(path: str, variables: dict) -> tuple[int, str]:
    """(the joint count, "" or why the FMUs do not agree on it). Two FMUs: the controller's inputs
    q[i], which the plant's outputs q[i] and q_true[i] and inputs tau[i] must match; the closed
    loop: its controller's outputs tau[i], matched by q_des[i] and the plant's q[i], q_true[i]."""
    if path == "two_fmus":
        n = indexed(variables, "controller.q[{i}]", "input")
        others = {
            "the plant's outputs q[i]": indexed(variables, "plant.q[{i}]", "output"),
            "the plant's outputs q_true[i]": indexed(variables, "plant.q_true[{i}]", "output"),
            "the plant's inputs tau[i]": indexed(variables, "plant.tau[{i}]", "input"),
            "the controller's outputs tau[i]": indexed(variables, "controller.tau[{i}]", "output"),
            "the controller's outputs q_des[i]": indexed(variables, "controller.q_des[{i}]", "output"),
        }
        first = "the controller's inputs q[i]"
    else:
        n = indexed(variables, "controller.tau[{i}]", "output")
        others = {
            "its outputs controller.q_des[i]": indexed(variables, "controller.q_des[{i}]", "output"),
            "its outputs plant.q[i]": indexed(variables, "plant.q[{i}]", "output"),
            "its outputs plant.q_true[i]": indexed(variables, "plant.q_true[{i}]", "output"),
        }
        first = "its outputs controller.tau[i]"
    if n == 0:
        return 0, f"{first} are missing: it is no controller of this project"
    for what, m in others.items():
        if m != n:
            return n, f"{first} are {n} joints, but {what} {m}: package both from one URDF"
    return n, ""


def display(var: Var | None, value) -> str:
    """A setting as a spec would give it: selectors by name."""
    if var is not None and var.codes:
        return next((n for n, c in var.codes.items() if c == value), str(value))
    return fmt(value)


def law_names(variables: dict) -> dict:
    """The controller's laws by code ({1: "CTC", ...}), as its description lists them."""
    law = variables.get("controller.law")
    return {c: n for n, c in (law.codes or {}).items()} if law is not None else {}


def fmt(x) -> str:
    return f"{x:.6g}" if isinstance(x, float) else str(x)


def fmt_list(values) -> str:
    values = list(values)
    shown = ", ".join(fmt(v) for v in values[:8])
    return "{" + shown + (f", … ({len(values)} values)" if len(values) > 8 else "") + "}"
