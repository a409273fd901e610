"""What scripts/test.sh packages into this checkout's target/ before pytest, as the tests name it:
the paper's FMUs in both FMI versions, the SSPs, and their selectors and presets as the FMUs list
them. conftest.py points ftc.paths at that target/ (FTC_FMU_DIR, FTC_FMU3_DIR, FTC_SSP_DIR) before
this module is imported, for the tests and every process they start."""

from pathlib import Path

from ftc import master, paths
from ftc.studies import reproduce

CHECKOUT = Path(__file__).resolve().parents[2]
FMU_DIR, FMU3_DIR, SSP_DIR = paths.fmu_dir(), paths.fmu3_dir(), paths.ssp_dir()
ROLES = ("controller", "plant", "closed_loop")
CONTROLLER, PLANT, CLOSED_LOOP = (paths.fmu(paths.ARM, role) for role in ROLES)
CONTROLLER3, PLANT3, CLOSED_LOOP3 = (paths.fmu(paths.ARM, role, fmi=3) for role in ROLES)
SSP = paths.ssp()

LAWS = master.selector(CONTROLLER, "law")  # {"CTC": 1, "CTC_ESO": 2, "Proposed": 3}
FAULTS = master.selector(PLANT, "fault")  # {"none": 0, "incipient": 1, "abrupt": 2}
CASES = reproduce.CASES  # the paper's: {1: "incipient", 2: "abrupt"}
PRESETS = master.presets(CONTROLLER)  # the presets ArmController.fmu carries, the paper's first
