import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))

import ftc_master  # noqa: E402


@pytest.fixture(scope="session", autouse=True)
def packaged_fmus():
    missing = [p for p in (ftc_master.CONTROLLER_FMU, ftc_master.PLANT_FMU) if not p.exists()]
    if missing:
        pytest.exit(f"{missing} missing: run `cargo run --release --bin package` first (scripts/test.sh does)", 2)


@pytest.fixture(scope="session")
def robot_fmus():
    """The UR5 and Panda FMUs in target/fmu/ (scripts/test.sh packages them before pytest; packaged
    here when missing): {"ur5": Arm, "panda": Arm} of python/robots.py."""
    import robots

    for arm in robots.ARMS.values():
        if not (arm.controller.exists() and arm.plant.exists()):
            robots.package(arm)
    return robots.ARMS
