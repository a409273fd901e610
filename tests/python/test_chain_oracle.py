"""The generic chain dynamics (src/core/chain.rs, from a URDF by src/urdf.rs) against pinocchio:
M(q) by CRBA and the bias C(q, q̇)q̇ + G(q) by RNEA, for UR5 (6 joints), Panda (the 7 arm joints
to panda_link8, the hand and fingers held rigid at q = 0) and the paper's arm, at 1000 random
states each, within 1e-10 relative."""

import subprocess
from pathlib import Path

import numpy as np
import pinocchio
import pytest

pytestmark = pytest.mark.slow  # an oracle over seconds of simulation (`-m "not slow"` skips it)

ROOT = Path(__file__).resolve().parents[2]
TOOL = ROOT / "target" / "release" / "examples" / "chain_dynamics"


def robots_dir() -> Path:
    # The example-robot-data wheel installs its URDFs beside pinocchio, under cmeel.prefix/share.
    prefix = Path(pinocchio.__file__).resolve().parents[4]
    return prefix / "share" / "example-robot-data" / "robots"


@pytest.fixture(scope="module")
def tool():
    """examples/chain_dynamics, built by scripts/test.sh before pytest (never here)."""
    if not TOOL.is_file():
        pytest.fail(f"{TOOL} is not built: run `cargo build --release --example chain_dynamics` (scripts/test.sh does)")
    return TOOL


def ours(tool, urdf, tip, states):
    text = "\n".join(" ".join(f"{x:.17g}" for x in row) for row in states) + "\n"
    run = subprocess.run(
        [str(tool), str(urdf)] + ([tip] if tip else []), input=text, capture_output=True, text=True, check=True
    )
    return np.array([[float(x) for x in line.split()] for line in run.stdout.splitlines()])


CASES = {
    "ur5": ("ur_description/urdf/ur5_robot.urdf", None, []),
    "panda": ("panda_description/urdf/panda.urdf", "panda_link8", ["panda_finger_joint1", "panda_finger_joint2"]),
    "paper_arm": (None, None, []),
}


@pytest.mark.parametrize("robot", CASES)
def test_mass_matrix_and_bias_equal_pinocchio(tool, robot):
    relative, tip, locked = CASES[robot]
    urdf = ROOT / "robots" / "paper_arm.urdf" if relative is None else robots_dir() / relative
    model = pinocchio.buildModelFromUrdf(str(urdf))
    if locked:
        model = pinocchio.buildReducedModel(model, [model.getJointId(j) for j in locked], pinocchio.neutral(model))
    data = model.createData()
    n = model.nv
    rng = np.random.default_rng(7)
    states = rng.uniform(-np.pi, np.pi, (1000, 2 * n))
    states[:, n:] *= 2.0
    got = ours(tool, urdf, tip, states)
    assert got.shape == (1000, n * n + n)
    for row, (s, g) in enumerate(zip(states, got)):
        # From joint angles to pinocchio's configuration (a continuous joint is (cos, sin)).
        q, v = pinocchio.integrate(model, pinocchio.neutral(model), s[:n]), s[n:]
        m = pinocchio.crba(model, data, q)
        m = np.triu(m) + np.triu(m, 1).T
        bias = pinocchio.nonLinearEffects(model, data, q, v)
        scale_m, scale_b = np.max(np.abs(m)), max(np.max(np.abs(bias)), 1.0)
        assert np.max(np.abs(g[: n * n].reshape(n, n) - m)) <= 1e-10 * scale_m, (robot, row)
        assert np.max(np.abs(g[n * n :] - bias)) <= 1e-10 * scale_b, (robot, row)
