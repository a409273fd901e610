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


@pytest.fixture
def nothing_runs(monkeypatch):
    """Fails the test if an FMU is instantiated or unpacked, or a host (fmpy's SSP master, libcosim,
    ecos) started: for refusals that must come before anything runs."""
    import fmpy
    import fmpy.fmi2
    import fmpy.ssp.simulation
    from libcosimpy.CosimExecution import CosimExecution

    from ftc import ecos

    def ran(*args, **kwargs):
        raise AssertionError("something ran or was unpacked")

    monkeypatch.setattr(fmpy.ssp.simulation, "simulate_ssp", ran)
    monkeypatch.setattr(fmpy.ssp.simulation, "extract", ran)
    monkeypatch.setattr(fmpy, "extract", ran)
    monkeypatch.setattr(fmpy.fmi2.FMU2Slave, "instantiate", ran)
    monkeypatch.setattr(CosimExecution, "from_ssp_file", ran)
    monkeypatch.setattr(ecos, "load", ran)
