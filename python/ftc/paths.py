"""Where ftc finds the FMUs and SSPs the packager wrote, and where the studies write.

Every function of ftc that runs an FMU or an SSP takes its path as an argument; only a default
comes from here, looked up when it is needed (not when ftc is imported):

- `FTC_FMU_DIR`: the FMI 2.0 FMUs (default `<packaged>/fmu`)
- `FTC_FMU3_DIR`: the FMI 3.0 FMUs (default `<packaged>/fmu3`; those without arrays in its `scalars/`)
- `FTC_SSP_DIR`: the SSP archives (default `<packaged>/ssp`)
- `FTC_RESULTS_DIR`: what the studies and sweeps write (default `<checkout>/results` inside a
  checkout, else `./results`)

`<packaged>` is where `package` writes without `--out`: the checkout's `target/` when the working
directory is inside an ftc-fmu checkout (a folder holding the Cargo.toml of the package `ftc-fmu`,
or one below it), else the working directory itself (`package --out .`). So a script run in the
checkout finds `cargo run --release --bin package`'s FMUs, and one run in a folder where the
installed packager wrote (`package --urdf ur5.urdf`) finds those.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

# The names the packager gives the paper's arm's FMUs and SSP: <ARM>Controller.fmu, <ARM>Loop.ssp.
ARM = "Arm"
# The FMU of each role of a robot named NAME: NAMEController.fmu, NAMEPlant.fmu, NAMEClosedLoop.fmu.
ROLES = {"controller": "Controller", "plant": "Plant", "closed_loop": "ClosedLoop"}

_PACKAGE_NAME = re.compile(r'^\s*name\s*=\s*"ftc-fmu"\s*$', re.MULTILINE)


def checkout(start: Path | str | None = None) -> Path | None:
    """The ftc-fmu checkout holding `start` (default: the working directory), or None."""
    here = Path(start if start is not None else Path.cwd()).resolve()
    for folder in (here, *here.parents):
        manifest = folder / "Cargo.toml"
        try:
            if manifest.is_file() and _PACKAGE_NAME.search(manifest.read_text(errors="replace")[:4096]):
                return folder
        except OSError:  # unreadable: not ours
            continue
    return None


def packaged() -> Path:
    """Where the packager writes without --out, as seen from the working directory."""
    root = checkout()
    return root / "target" if root is not None else Path.cwd()


def _folder(variable: str, default: Path) -> Path:
    value = os.environ.get(variable)
    return Path(value) if value else default


def fmu_dir() -> Path:
    """The FMI 2.0 FMUs: $FTC_FMU_DIR, else <packaged>/fmu."""
    return _folder("FTC_FMU_DIR", packaged() / "fmu")


def fmu3_dir(scalars: bool = False) -> Path:
    """The FMI 3.0 FMUs (with arrays; `scalars`: those without, in scalars/): $FTC_FMU3_DIR, else
    <packaged>/fmu3."""
    folder = _folder("FTC_FMU3_DIR", packaged() / "fmu3")
    return folder / "scalars" if scalars else folder


def ssp_dir() -> Path:
    """The SSP archives: $FTC_SSP_DIR, else <packaged>/ssp."""
    return _folder("FTC_SSP_DIR", packaged() / "ssp")


def results_dir() -> Path:
    """What studies and sweeps write: $FTC_RESULTS_DIR, else the checkout's results/ inside a
    checkout, else ./results."""
    root = checkout()
    return _folder("FTC_RESULTS_DIR", (root if root is not None else Path.cwd()) / "results")


def fmu(robot: str = ARM, role: str = "controller", fmi: int = 2, scalars: bool = False) -> Path:
    """The FMU of a robot's role ("controller", "plant", "closed_loop") in the folder of its FMI
    version: fmu("Arm", "plant") is <FTC_FMU_DIR>/ArmPlant.fmu."""
    if role not in ROLES:
        raise ValueError(f"role {role!r}: one of {', '.join(ROLES)}")
    if fmi not in (2, 3):
        raise ValueError(f"fmi = {fmi!r}: 2 or 3")
    folder = fmu_dir() if fmi == 2 else fmu3_dir(scalars)
    return folder / f"{robot}{ROLES[role]}.fmu"


def ssp(robot: str = ARM, parameter_set: str | None = None) -> Path:
    """A robot's SSP: <FTC_SSP_DIR>/<robot>Loop.ssp, or <robot>Loop_<set>.ssp with that set bound."""
    return ssp_dir() / (f"{robot}Loop.ssp" if parameter_set is None else f"{robot}Loop_{parameter_set}.ssp")
