"""The tests run on what scripts/test.sh packaged into this checkout's target/: ftc.paths is pointed
there for this process and every process a test starts (a command run in a temporary folder
included), unless the environment already names the folders."""

import os
from pathlib import Path

import pytest

CHECKOUT = Path(__file__).resolve().parents[2]
for variable, folder in (("FTC_FMU_DIR", "fmu"), ("FTC_FMU3_DIR", "fmu3"), ("FTC_SSP_DIR", "ssp")):
    os.environ.setdefault(variable, str(CHECKOUT / "target" / folder))

PACKAGE = "cargo run --release --bin package"


def pytest_sessionstart(session):
    """Before collection (test modules read the FMUs' selectors when imported): the paper's FMUs
    must be there."""
    from ftc import paths

    missing = [str(paths.fmu("Arm", role)) for role in ("controller", "plant") if not paths.fmu("Arm", role).exists()]
    if missing:
        pytest.exit(f"{', '.join(missing)} missing: run `{PACKAGE}` first (scripts/test.sh does)", 2)


@pytest.fixture(scope="session")
def robot_fmus():
    """The UR5 and Panda FMUs (scripts/test.sh packages them before pytest; a test that finds them
    missing fails with the command, it never builds them): {"ur5": Arm, "panda": Arm} of
    ftc.studies.robots."""
    from ftc.studies import robots

    missing = [a for a in robots.ARMS.values() if not (a.controller.exists() and a.plant.exists())]
    if missing:
        pytest.fail("not packaged: run " + " and ".join(f"`{robots.packaging_command(a)}`" for a in missing))
    return robots.ARMS
