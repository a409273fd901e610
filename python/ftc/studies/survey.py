"""Every URDF of a robot collection through the packager and pinocchio (issue 17): for each file,
whether pinocchio loads it and what `package --urdf FILE --check` says with the defaults; then for
every maximal serial chain from the root (one per leaf of the joint tree) and for the arm chains of
robots on torsos and mobile bases (ARMS: a sensible --base and --tip), whether the packager takes
it, and if so whether its M(q) and bias equal pinocchio's on the same chain (the joints off it
locked at zero, examples/chain_dynamics.rs), and with --track whether the packaged FMUs track a
reference through the paper's controller (RMSE of q - q_des over 1..3 s, URDF damping on in the
plant, paper gains). Each refusal is checked against the file: its reason must be true of it
(`truth`).

    python -m ftc.studies.survey [--collection example-robot-data|pybullet_data] [--track arms|all] [--out FILE]

--track arms runs the loop for the ARMS chains and for the chain of each file that packages with
the defaults (a single arm); --track all for every chain of 1 to 12 joints (an hour or so).

Collections: example-robot-data (69 files, installed with pinocchio) and pybullet_data (the URDFs
inside the pybullet wheel; only its robots, ROBOTS, not its hundreds of props).

It runs the release packager and examples/chain_dynamics of the checkout the working directory is
in (target/release/); the command builds what is missing, the functions (and the tests) only say
how (`require_tools`).
"""

from __future__ import annotations

import argparse
import contextlib
import datetime
import hashlib
import platform
import re
import subprocess
import tempfile
import time
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ftc import master, paths

# The checkout's tools: target/release/<path>, and the command that builds each.
TOOLS = {
    "package": "cargo build --release --bin package",
    "examples/chain_dynamics": "cargo build --release --example chain_dynamics",
}
MAX_JOINTS = 12
# The joint counts the library instantiates (src/models/registry.rs): every chain it packages.
INSTANTIABLE = range(1, MAX_JOINTS + 1)
TRACKING_LIMIT = 1e-3  # rad (m for a prismatic joint): the largest per-joint RMSE of q - q_des
RELATIVE = 1e-10  # M(q) and bias against pinocchio, relative to their largest entry

# Arms on torsos and mobile bases: file (relative to the collection) -> [(base, tip)].
ARMS = {
    "tiago_description/robots/tiago.urdf": [("torso_lift_link", "arm_tool_link"), (None, "arm_tool_link")],
    "tiago_description/robots/tiago_no_hand.urdf": [("torso_lift_link", "arm_7_link")],
    "tiago_description/robots/tiago_dual.urdf": [
        ("torso_lift_link", "arm_left_7_link"),
        ("torso_lift_link", "arm_right_7_link"),
    ],
    "pr2_description/urdf/pr2.urdf": [
        ("torso_lift_link", "r_wrist_roll_link"),
        ("torso_lift_link", "l_wrist_roll_link"),
        ("base_link", "r_wrist_roll_link"),
    ],
    "talos_data/robots/talos_reduced.urdf": [("torso_2_link", "arm_left_7_link"), ("torso_2_link", "arm_right_7_link")],
    "talos_data/robots/talos_full_v2.urdf": [("torso_2_link", "arm_left_7_link")],
    "baxter_description/urdf/baxter.urdf": [("torso", "left_wrist"), ("torso", "right_wrist")],
    "centauro_description/urdf/centauro.urdf": [("torso_2", "arm1_6"), ("torso_2", "arm2_6")],
    "icub_description/robots/icub.urdf": [("chest", "l_hand"), ("chest", "r_hand")],
    "romeo_description/urdf/romeo.urdf": [("torso", "l_wrist")],
    "g1_description/urdf/g1_29dof_rev_1_0.urdf": [("torso_link", "left_wrist_yaw_link")],
    "simple_humanoid_description/urdf/simple_humanoid.urdf": [("torso", "l_wrist")],
    "alex_description/urdf/alex_nub_hands.urdf": [("Torso", "LeftWristYawLink")],
    "panda_description/urdf/panda.urdf": [(None, "panda_link8"), (None, "panda_hand")],
    # The same robots in other files of example-robot-data (results/robots_all.md takes each
    # file's first entry).
    "talos_data/robots/talos_reduced_box.urdf": [("torso_2_link", "arm_left_7_link")],
    "talos_data/robots/talos_reduced_corrected.urdf": [("torso_2_link", "arm_left_7_link")],
    "talos_data/robots/talos_full_v2_box.urdf": [("torso_2_link", "arm_left_7_link")],
    "tiago_pro_description/robots/tiago_pro.urdf": [("torso_lift_link", "arm_left_tool_link")],
    "icub_description/robots/icub_reduced.urdf": [("chest", "l_hand")],
    "romeo_description/urdf/romeo_small.urdf": [("torso", "l_wrist")],
    "romeo_description/urdf/romeo_laas_small.urdf": [("torso", "l_wrist")],
    "g1_description/urdf/g1_29dof_with_hand_rev_1_0.urdf": [("torso_link", "left_wrist_yaw_link")],
    "simple_humanoid_description/urdf/simple_humanoid_classical.urdf": [("torso", "l_wrist")],
    "alex_description/urdf/alex_psyonic_hands.urdf": [("Torso", "LeftWristYawLink")],
    "alex_description/urdf/alex_sake_hands.urdf": [("Torso", "LeftWristYawLink")],
    "human_description/robots/human.urdf": [("middle_thorax", "left_hand")],
    "panda_description/urdf/panda_collision.urdf": [(None, "panda_link8")],
    "xarm/xarm6_with_gripper.urdf": [(None, "link6")],
    "franka_panda/panda.urdf": [(None, "panda_link8")],
}

# pybullet_data's robots (the wheel also ships ~1000 props: cubes, tables, toys).
ROBOTS = [
    "franka_panda/panda.urdf",
    "kuka_iiwa/model.urdf",
    "kuka_iiwa/model_for_sdf.urdf",
    "kuka_iiwa/model_free_base.urdf",
    "kuka_iiwa/model_vr_limits.urdf",
    "xarm/xarm6_robot.urdf",
    "xarm/xarm6_robot_white.urdf",
    "xarm/xarm6_with_gripper.urdf",
    "TwoJointRobot_w_fixedJoints.urdf",
    "TwoJointRobot_wo_fixedJoints.urdf",
    "pendulum5.urdf",
    "pr2_gripper.urdf",
    "humanoid/humanoid.urdf",
    "laikago/laikago.urdf",
    "a1/a1.urdf",
    "aliengo/aliengo.urdf",
    "mini_cheetah/mini_cheetah.urdf",
    "biped/biped2d_pybullet.urdf",
    "quadruped/minitaur.urdf",
    "husky/husky.urdf",
]


def collection(name: str) -> tuple[Path, list[str]]:
    """The folder of a collection and its robot files, relative to it."""
    if name == "example-robot-data":
        import pinocchio

        folder = Path(pinocchio.__file__).resolve().parents[4] / "share" / "example-robot-data" / "robots"
        return folder, sorted(str(p.relative_to(folder)) for p in folder.rglob("*.urdf"))
    if name == "pybullet_data":
        import pybullet_data

        folder = Path(pybullet_data.getDataPath())
        return folder, [f for f in ROBOTS if (folder / f).exists()]
    raise ValueError(f"unknown collection {name!r}: example-robot-data or pybullet_data")


def checkout() -> Path:
    """The checkout the working directory is in (RuntimeError outside one)."""
    root = paths.checkout()
    if root is None:
        raise RuntimeError(
            f"the survey runs the packager of an ftc-fmu checkout: run it inside one ({Path.cwd()} is not)"
        )
    return root


def tool(name: str) -> Path:
    """target/release/<name> of the checkout ("package", "examples/chain_dynamics"), which may not exist yet."""
    return checkout() / "target" / "release" / name


def require_tools() -> None:
    """RuntimeError naming the command to run for each tool not built."""
    missing = [command for name, command in TOOLS.items() if not tool(name).is_file()]
    if missing:
        raise RuntimeError(f"not built: run `{' && '.join(missing)}` in {checkout()} (scripts/test.sh does)")


def build() -> None:
    """The release packager and the dynamics tool, if missing (the command-line study only)."""
    for name, command in TOOLS.items():
        if not tool(name).is_file():
            subprocess.run(command.split(), cwd=checkout(), check=True)


def package(
    urdf: Path,
    base: str | None = None,
    tip: str | None = None,
    name: str | None = None,
    check: bool = True,
    out: Path | None = None,
) -> subprocess.CompletedProcess:
    """`package --urdf urdf` with the options given (FMUs under out/, or the packager's default
    place: the checkout's target/ when it runs inside it)."""
    cmd = [str(tool("package")), "--urdf", str(urdf)]
    for flag, value in (("--base", base), ("--tip", tip), ("--name", name), ("--out", out)):
        if value is not None:
            cmd += [flag, str(value)]
    if check:
        cmd.append("--check")
    return subprocess.run(cmd, cwd=checkout(), capture_output=True, text=True, timeout=600)


# --- The file as a plain tree (independent of the packager's reader) --------------------------

MOVABLE = ("revolute", "continuous", "prismatic")
INERTIA = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")


@dataclass
class Tree:
    links: list
    joints: dict  # name -> (type, parent, child, limits (lower, upper) or None)
    parent: dict  # child link -> joint name
    children: dict  # link -> [joint names]
    root: str
    inertials: dict  # link -> (mass, 3x3 inertia)

    @classmethod
    def of(cls, urdf: Path) -> Tree:
        robot = ET.parse(urdf).getroot()
        links = [link.get("name") for link in robot.findall("link")]
        joints, parent, children, inertials = {}, {}, {}, {}
        for j in robot.findall("joint"):
            p, c = j.find("parent").get("link"), j.find("child").get("link")
            lim = j.find("limit")
            limits = None
            if lim is not None and lim.get("lower") is not None and lim.get("upper") is not None:
                limits = (float(lim.get("lower")), float(lim.get("upper")))
            joints[j.get("name")] = (j.get("type"), p, c, limits)
            parent[c] = j.get("name")
            children.setdefault(p, []).append(j.get("name"))
        for link in robot.findall("link"):
            i = link.find("inertial")
            if i is None:
                continue
            m, inertia = i.find("mass"), i.find("inertia")
            g = {k: float(inertia.get(k, 0)) if inertia is not None else 0.0 for k in INERTIA}
            inertials[link.get("name")] = (
                float(m.get("value")) if m is not None else 0.0,
                np.array(
                    [[g["ixx"], g["ixy"], g["ixz"]], [g["ixy"], g["iyy"], g["iyz"]], [g["ixz"], g["iyz"], g["izz"]]]
                ),
            )
        roots = [link for link in links if link not in parent]
        return cls(links, joints, parent, children, roots[0] if roots else "", inertials)

    def path(self, base: str, tip: str) -> list | None:
        """The joints from base down to tip, or None if tip is not below base."""
        out, at = [], tip
        while at != base:
            if at not in self.parent:
                return None
            out.append(self.parent[at])
            at = self.joints[self.parent[at]][1]
        return out[::-1]

    def movable(self, base: str, tip: str) -> list:
        return [j for j in self.path(base, tip) or [] if self.joints[j][0] in MOVABLE]

    def ends(self, base: str) -> dict:
        """Per last moving link of a leaf below base: its movable joint count from base."""
        out, stack = {}, [(base, 0, None)]
        while stack:
            link, count, last = stack.pop()
            kids = self.children.get(link, [])
            if not kids and last is not None:
                out[last] = count
            for j in kids:
                kind, _, child, _ = self.joints[j]
                stack.append((child, count + 1, child) if kind in MOVABLE else (child, count, last))
        return out

    def subtree(self, link: str) -> list:
        out, stack = [], [link]
        while stack:
            at = stack.pop()
            out.append(at)
            stack.extend(self.joints[j][2] for j in self.children.get(at, []))
        return out


# --- Pinocchio's side --------------------------------------------------------------------------


class PinocchioChain:
    """The URDF in pinocchio, and the chain of `keep` in it with every other joint at zero: its
    M(q) and bias are those rows and columns of the whole model's (locking a joint takes it out
    of the joint space; buildReducedModel would do the same, but refuses some files' frame names)."""

    def __init__(self, urdf: Path, keep: list):
        import pinocchio

        self.pin = pinocchio
        self.model = pinocchio.buildModelFromUrdf(str(urdf))
        self.data = self.model.createData()
        ids = [self.model.getJointId(name) for name in keep]
        assert all(i < self.model.njoints for i in ids), (keep, list(self.model.names))
        assert ids == sorted(ids), "the chain's joints come in pinocchio's order"
        self.index = [self.model.joints[i].idx_v for i in ids]
        assert all(self.model.joints[i].nv == 1 for i in ids)

    def state(self, q, v):
        dq, dv = np.zeros(self.model.nv), np.zeros(self.model.nv)
        dq[self.index], dv[self.index] = q, v
        return self.pin.integrate(self.model, self.pin.neutral(self.model), dq), dv

    def inertia(self, q):
        full, _ = self.state(q, np.zeros(len(self.index)))
        m = self.pin.crba(self.model, self.data, full)
        m = np.triu(m) + np.triu(m, 1).T
        return m[np.ix_(self.index, self.index)]

    def bias(self, q, v):
        full, dv = self.state(q, v)
        return self.pin.nonLinearEffects(self.model, self.data, full, dv)[self.index]


def dynamics_error(urdf: Path, base: str | None, tip: str | None, keep: list, states: int = 40) -> float:
    """The largest error of our M(q) and bias against pinocchio's over random states, relative to
    the largest entry of each (examples/chain_dynamics.rs)."""
    chain = PinocchioChain(urdf, keep)
    n = len(keep)
    rng = np.random.default_rng(17)
    x = rng.uniform(-np.pi, np.pi, (states, 2 * n))
    text = "\n".join(" ".join(f"{v:.17g}" for v in row) for row in x) + "\n"
    run = subprocess.run(
        [str(tool("examples/chain_dynamics")), str(urdf), tip or "", base or ""],
        input=text,
        capture_output=True,
        text=True,
        check=True,
    )
    ours = np.array([[float(v) for v in line.split()] for line in run.stdout.splitlines()])
    worst = 0.0
    for s, row in zip(x, ours):
        m, bias = chain.inertia(s[:n]), chain.bias(s[:n], s[n:])
        worst = max(
            worst,
            np.max(np.abs(row[: n * n].reshape(n, n) - m)) / max(np.max(np.abs(m)), 1e-300),
            np.max(np.abs(row[n * n :] - bias)) / max(np.max(np.abs(bias)), 1.0),
        )
    return float(worst)


# --- Why a refusal is true ---------------------------------------------------------------------


def truth(urdf: Path, tree: Tree | None, base: str | None, tip: str | None, message: str) -> str | None:
    """Why `message` (a refusal) is true of the file, checked on the file itself (`tree`: None
    where Python's XML parser refuses it too); None if it is not, or is not a refusal this survey
    knows."""
    if m := re.search(r"joint (\S+): type (floating|planar) is not supported", message):
        written = re.search(rf'<joint\s+name\s*=\s*"{re.escape(m[1])}"\s+type\s*=\s*"{m[2]}"', urdf.read_text())
        return f"joint {m[1]} is {m[2]}, on the chain or what it carries" if written else None
    if m := re.search(r'joint (\S+): type "([^"]+)" is not a URDF joint type', message):
        written = re.search(
            rf'<joint\s+name\s*=\s*"{re.escape(m[1])}"\s+type\s*=\s*"{re.escape(m[2])}"', urdf.read_text()
        )
        return (
            f"joint {m[1]} has type {m[2]}"
            if written and m[2] not in MOVABLE + ("fixed", "floating", "planar")
            else None
        )
    if m := re.search(r'(\S+) = "([^"]*)": "([^"]*)" is not a number', message):

        def number(word):
            try:
                float(word)
                return True
            except ValueError:
                return False

        written = f'{m[1]}="{m[2]}"' in re.sub(r"\s*=\s*", "=", urdf.read_text())
        return f'{m[1]}="{m[2]}" is in the file and {m[3]!r} is no number' if written and not number(m[3]) else None
    if tree is None:
        return None
    base = base or tree.root
    if "has no <link>" in message:
        return "no <link> in the file" if not tree.links else None
    if m := re.search(r"the tip is ambiguous: (\d+) links end a chain of (\d+) movable joints", message):
        ends = tree.ends(base)
        longest = max(ends.values(), default=0)
        tips = [link for link, count in ends.items() if count == longest]
        ok = int(m[1]) == len(tips) and int(m[2]) == longest and len(tips) > 1
        return f"{len(tips)} leaves at {longest} movable joints" if ok else None
    if m := re.search(r"has (\d+) movable joints .*robot FMUs have 1 to 12", message):
        count = len(tree.movable(base, tip or ""))
        return f"{count} movable joints > {MAX_JOINTS}" if count == int(m[1]) > MAX_JOINTS else None
    if "no movable joint lies below the base" in message:
        return "no movable joint below the base" if not tree.ends(base) else None
    if m := re.search(r"link (\S+): the inertia .* has the principal moments (\S+), (\S+), (\S+)", message):
        link = m[1]
        least = np.linalg.eigvalsh(tree.inertials[link][1])[0]
        moves = (
            link in tree.subtree(tree.joints[tree.movable(base, tip)[0]][2])
            if tip and tree.movable(base, tip)
            else True
        )
        return f"{link}: principal moment {least:.3e} < 0, moves with the chain" if least < 0 and moves else None
    if "M(q) of the chain is singular" in message:
        keep = tree.movable(base, tip) if tip else []
        if not keep:
            return None
        eig = np.linalg.eigvalsh(PinocchioChain(urdf, keep).inertia(np.zeros(len(keep))))
        return (
            f"pinocchio's M(0) eigenvalues {eig[0]:.2e} .. {eig[-1]:.2e}" if eig[0] <= 1e-12 * max(eig[-1], 0) else None
        )
    return None


# --- One chain ---------------------------------------------------------------------------------


@dataclass
class Chain:
    file: str
    base: str | None
    tip: str | None
    packaged: bool = False
    message: str = ""
    joints: list = field(default_factory=list)
    found: tuple = ()  # (base, tip) as the packager found them
    reason: str | None = None
    dynamics: float | None = None
    rmse: float | None = None
    note: str = ""

    @property
    def label(self) -> str:
        return f"{self.base or '(root)'} → {self.tip or '(default)'}"


def survey_chain(folder: Path, file: str, tree: Tree, base: str | None, tip: str | None, track: bool) -> Chain:
    urdf = folder / file
    chain = Chain(file, base, tip)
    out = package(urdf, base, tip, name="Survey")
    chain.packaged = out.returncode == 0
    chain.message = (
        (out.stdout if chain.packaged else out.stderr).strip().splitlines()[0] if (out.stdout or out.stderr) else ""
    )
    if not chain.packaged:
        chain.reason = truth(urdf, tree, base, tip, out.stderr)
        return chain
    found = re.search(r"chain (.+?) to (.+?), (\d+) joints", chain.message)
    chain_base, chain_tip = found[1], found[2]
    chain.found = (chain_base, chain_tip)
    chain.joints = tree.movable(chain_base, chain_tip)
    assert len(chain.joints) == int(found[3]), (chain.message, chain.joints)
    chain.dynamics = dynamics_error(urdf, base, tip or chain_tip, chain.joints)
    if track:
        if len(chain.joints) in INSTANTIABLE:
            try:
                chain.rmse = tracking(urdf, tree, base, tip or chain_tip, chain.joints)
            except Exception as e:  # noqa: BLE001 - a plant or controller that refuses a step
                chain.note = f"the loop failed: {str(e).splitlines()[-1][:120]}"
        else:
            chain.note = f"{len(chain.joints)} joints: instantiable once the registry serves them"
    return chain


def reference_of(tree: Tree, joints: list):
    """A sine per joint about the middle of its limits, 0.3 rad (0.05 m) or a quarter of its
    range, whichever is less, phase-shifted; period 4 s. Returns (q0, reference)."""
    centre, amplitude = [], []
    for j in joints:
        kind, _, _, limits = tree.joints[j]
        reach = 0.05 if kind == "prismatic" else 0.3
        if kind != "continuous" and limits and np.isfinite(limits).all() and limits[1] > limits[0]:
            centre.append(0.5 * (limits[0] + limits[1]))
            amplitude.append(min(reach, 0.25 * (limits[1] - limits[0])))
        else:
            centre.append(0.0)
            amplitude.append(reach)
    q0, a = np.array(centre), np.array(amplitude)
    w, phase = 2 * np.pi / 4.0, np.arange(len(joints)) * 0.7

    def reference(t: float):
        return (
            q0 + a * (np.sin(w * t + phase) - np.sin(phase)),
            a * w * np.cos(w * t + phase),
            -a * w * w * np.sin(w * t + phase),
        )

    return q0, reference


@contextlib.contextmanager
def packaged(urdf: Path, base: str | None, tip: str | None):
    """The chain's FMI 2.0 controller and plant FMUs, packaged under a name of its own
    (Survey<hash of file, base and tip>) into a temporary folder that goes, with every FMU and SSP
    in it, when the block ends."""
    name = "Survey" + hashlib.sha256(f"{urdf}|{base}|{tip}".encode()).hexdigest()[:10]
    with tempfile.TemporaryDirectory(prefix=f"{name}-") as out:
        run = package(urdf, base, tip, name=name, check=False, out=Path(out))
        if run.returncode != 0:
            raise RuntimeError(f"packaging {urdf.name} {base} -> {tip} failed: {run.stderr}")
        yield Path(out) / "fmu" / f"{name}Controller.fmu", Path(out) / "fmu" / f"{name}Plant.fmu"


def loop(
    fmus: tuple,
    tree: Tree,
    joints: list,
    stop: float = 3.0,
    law: str = "Proposed",
    friction: bool = True,
    fault: tuple | None = None,
) -> float:
    """The paper's controller under `law` (paper gains) against the chain's plant (the URDF's
    damping and friction on, unless `friction` is False) on the reference of `reference_of`, with
    `fault` = (onset, theta) an abrupt fault of size theta on every joint from onset on; the
    largest per-joint RMSE of q - q_des over 1 s <= t <= stop."""
    q0, reference = reference_of(tree, joints)
    n = len(joints)
    plant = {f"q0[{i}]": q for i, q in enumerate(q0, 1)}
    if not friction:
        plant.update({f"friction.{kind}[{i}]": 0.0 for kind in ("viscous", "coulomb") for i in range(1, n + 1)})
    if fault is not None:
        plant["fault"] = master.code(fmus[1], "fault", "abrupt")
        for i in range(1, n + 1):
            plant[f"abrupt.Tf[{i}]"], plant[f"abrupt.theta[{i}]"] = fault
    run = master.simulate(
        fmus[0],
        fmus[1],
        stop_time=stop,
        h=1e-3,
        joints=n,
        reference=reference,
        controller_values={"law": master.code(fmus[0], "law", law)},
        plant_values=plant,
        record={
            "plant": [f"q[{i}]" for i in range(1, n + 1)],
            "controller": [f"q_des[{i}]" for i in range(1, n + 1)],
        },
    )
    return float(np.max(run.tracking_rmse(1.0)))


def tracking(
    urdf: Path, tree: Tree, base: str | None, tip: str, joints: list, stop: float = 3.0, friction: bool = True
) -> float:
    """Packages the chain (`packaged`), runs the proposed law against its plant (`loop`: paper
    gains, the URDF's damping and friction on unless `friction` is False, no fault) and returns
    the largest per-joint RMSE of q - q_des over 1 s <= t <= stop."""
    with packaged(urdf, base, tip) as fmus:
        return loop(fmus, tree, joints, stop, friction=friction)


def chains_of(file: str, tree: Tree) -> list:
    """Every maximal serial chain from the root (one per last moving link of a leaf), then ARMS."""
    out = [(None, tip) for tip in tree.ends(tree.root)]
    return out + [pair for pair in ARMS.get(file, []) if pair not in out]


def pinocchio_loads(urdf: Path) -> str:
    import pinocchio

    try:
        model = pinocchio.buildModelFromUrdf(str(urdf))
        return f"yes ({model.nv} dof)"
    except Exception as e:  # noqa: BLE001 - pinocchio raises ValueError or RuntimeError
        return f"no: {str(e).splitlines()[0][:60]}"


def survey(name: str, track: str | None) -> str:
    build()
    folder, files = collection(name)
    lines = [
        f"# {name}: {len(files)} URDF files through `package --check` and pinocchio",
        "",
        "| file | pinocchio | defaults | chain (base → tip) | result | M, bias vs pinocchio | tracking RMSE |",
        "|---|---|---|---|---|---|---|",
    ]
    for file in files:
        urdf = folder / file
        loads = pinocchio_loads(urdf)
        default = package(urdf)
        said = (default.stdout if default.returncode == 0 else default.stderr).strip().splitlines()
        default_text = ("packages: " if default.returncode == 0 else "refused: ") + (said[0] if said else "")
        default_text = default_text.replace(f"package: {urdf.name}: ", "").replace(f"{urdf.name}: ", "")[:140]
        try:
            tree = Tree.of(urdf)
        except ET.ParseError as e:
            lines.append(f"| {file} | {loads} | {default_text} | — | not XML: {e} | | |")
            continue
        pairs = chains_of(file, tree) if loads.startswith("yes") else []
        arms = set(ARMS.get(file, [])) | (
            {(None, tip) for tip in tree.ends(tree.root)} if default.returncode == 0 else set()
        )
        if not pairs:
            lines.append(f"| {file} | {loads} | {default_text} | — | | | |")
        for k, (base, tip) in enumerate(pairs):
            c = survey_chain(folder, file, tree, base, tip, track == "all" or (track == "arms" and (base, tip) in arms))
            result = (
                f"packages, {len(c.joints)} joints"
                if c.packaged
                else f"refused ({'true: ' + c.reason if c.reason else 'UNCHECKED'}): "
                + c.message.replace(f"package: {urdf.name}: ", "")[:110]
            )
            dyn = "" if c.dynamics is None else f"{c.dynamics:.1e}"
            rmse = c.note if c.rmse is None else f"{c.rmse:.1e}" + ("" if c.rmse <= TRACKING_LIMIT else " (ABOVE 1e-3)")
            lead = (file, loads, default_text) if k == 0 else ("", "", "")
            lines.append(f"| {lead[0]} | {lead[1]} | {lead[2]} | {c.label} | {result} | {dyn} | {rmse} |")
            print(lines[-1], flush=True)
    return "\n".join(lines) + "\n"


# --- One row per file: results/robots_all.md (scripts/robots.sh) ----------------------------

STOP, ONSET, THETA = 4.0, 2.0, -8.0  # s, s, rad/s2 (m/s2 on a prismatic joint)
RESULTS_HEADER = """# Every URDF of example-robot-data through the packager and the paper's controller

{summary}

One row per URDF file of example-robot-data ({count} files), written by `scripts/robots.sh`
(`python -m ftc.studies.survey --results`). The chain of a row:

1. the file's first entry in `ARMS` of python/ftc/studies/survey.py where it has one (an arm on a
   torso or a mobile base: `--base` the torso, `--tip` the wrist or tool link; Panda to
   `panda_link8`, before its fingers);
2. otherwise the packager's defaults (the README's rules: the URDF's root as base, the leaf
   reached through the most movable joints as tip);
3. where those are ambiguous (legs, fingers, rotors: several leaves as deep), the first candidate
   tip the packager lists, from the root.

Every chain is packaged under a name of its own (Survey<hash>, into a temporary folder that is
removed afterwards), so a URDF robot name that is no FMU name (double_pendulum's `2dof_planar`)
does not stop it; the row says so. A refusal is the packager's first line, with whether its
reason was checked true on the file (`truth` in python/ftc/studies/survey.py) or pinocchio refuses the
file too.

Runs: the two FMI 2.0 FMUs in `ftc.master.simulate` at h = 1 ms for {stop:.0f} s, the URDF's
damping and friction on in the plant (its defaults), the paper's gains, the reference a sine per
joint about the middle of its limits (`reference_of`: amplitude 0.3 rad, 0.05 m on a prismatic
joint, or a quarter of the range if less; period 4 s; centre 0 for a joint without limits or
with lower = upper), the plant starting on it. RMSE: the largest per-joint RMSE of q - q_des over {start:.0f} s <= t <=
{stop:.0f} s (rad; m on a prismatic joint). Fault-free: the proposed law. Abrupt: fault = 2 on
every joint from t = {onset:.0f} s with abrupt.theta = {theta:g} rad/s2 (the paper's joint-1 size;
the robot plant's default is 0, no fault) and the paper's abrupt.rate 12 1/s, under CTC and
under the proposed law. A chain tracks if its fault-free RMSE is at most {limit:g}; a row that
does not also gives the fault-free RMSE of the same run with the plant's `friction.viscous` and
`friction.coulomb` (the URDF's `<dynamics damping friction>`) set to 0, and the packager's note
where the damping acts faster than the 1 ms sample period.

{columns}
"""
COLUMNS = (
    "file",
    "base → tip",
    "joints",
    "packaged / refused (why)",
    "fault-free RMSE (proposed)",
    "abrupt RMSE CTC",
    "abrupt RMSE proposed",
)


def row_chain(file: str, default: subprocess.CompletedProcess) -> tuple:
    """The (base, tip, how chosen) of a file's row: its ARMS entry, the defaults, or where they
    are ambiguous the first candidate tip the packager lists."""
    if file in ARMS:
        return (*ARMS[file][0], "arm (ARMS)")
    ambiguous = re.search(r"the tip is ambiguous: .*?\(([^)]*)\); choose one", default.stderr)
    if default.returncode != 0 and ambiguous:
        return None, ambiguous[1].split(", ")[0], "defaults ambiguous: first candidate"
    return None, None, "defaults"


@dataclass
class Row:
    file: str
    chain: str = "—"
    joints: str = ""
    result: str = ""
    rmse: tuple = ()  # fault-free proposed, abrupt CTC, abrupt proposed
    packaged: bool = False
    note: str = ""
    frictionless: float | None = None  # the fault-free RMSE with friction.viscous, .coulomb = 0
    stiff: str = ""  # the packager's note that the URDF damping acts faster than the sample period

    @property
    def tracks(self) -> bool:
        return bool(self.rmse) and self.rmse[0] <= TRACKING_LIMIT

    def line(self) -> str:
        def cell(k):
            if len(self.rmse) <= k:
                return self.note if k == 0 else ""
            text = f"{self.rmse[k]:.2e}"
            if k == 0 and not self.tracks:
                text += " (ABOVE 1e-3: does not track"
                if self.frictionless is not None:
                    text += f"; {self.frictionless:.1e} with the URDF's damping and friction set to 0"
                text += f"; packager: {self.stiff}" if self.stiff else ""
                text += ")"
            return text

        return f"| {self.file} | {self.chain} | {self.joints} | {self.result} | {cell(0)} | {cell(1)} | {cell(2)} |"


def text(message: str, urdf: Path) -> str:
    for said in (f"package: {urdf.name}: ", f"{urdf.name}: ", "package: "):
        message = message.removeprefix(said)
    return message.replace("|", "/")


def result_row(folder: Path, file: str) -> Row:
    """One file of the collection: its chain (`row_chain`), packaged or refused, and the three runs."""
    urdf = folder / file
    row = Row(file)
    loads = pinocchio_loads(urdf)
    default = package(urdf)
    base, tip, how = row_chain(file, default)
    row.chain = f"{base or '(root)'} → {tip or '(default)'}" + ("" if how == "defaults" else f" ({how})")
    try:
        tree = Tree.of(urdf)
    except ET.ParseError as e:
        tree = None
        row.result = f"refused: not XML ({e})"
    out = package(urdf, base, tip, name="Survey")
    said = (out.stdout if out.returncode == 0 else out.stderr).strip().splitlines()
    if out.returncode != 0:
        reason = truth(urdf, tree, base, tip, out.stderr)
        why = f"true: {reason}" if reason else "NOT checked true"
        why += "; pinocchio loads it" if loads.startswith("yes") else "; pinocchio refuses it too"
        row.result = f"refused ({why}): {text(said[0] if said else '', urdf)[:160]}"
        return row
    found = re.search(r"chain (.+?) to (.+?), (\d+) joints", said[0])
    row.chain = f"{found[1]} → {found[2]}" + ("" if how == "defaults" else f" ({how})")
    joints = tree.movable(found[1], found[2])
    kinds = [tree.joints[j][0] for j in joints]
    row.joints = str(len(joints)) + (f" ({kinds.count('prismatic')} prismatic)" if "prismatic" in kinds else "")
    row.packaged = True
    row.result = "packaged"
    if default.returncode != 0 and how == "defaults":
        row.result += f" (with --name; the defaults: {text(default.stderr.strip().splitlines()[0], urdf)[:160]})"
    if not loads.startswith("yes"):
        row.result += "; pinocchio refuses the file"
    try:
        with packaged(urdf, base, tip) as fmus:
            row.rmse = tuple(
                loop(fmus, tree, joints, STOP, law, fault=fault)
                for law, fault in (("Proposed", None), ("CTC", (ONSET, THETA)), ("Proposed", (ONSET, THETA)))
            )
            if not row.tracks:
                # What keeps it from tracking: the same run without the URDF's joint friction.
                row.frictionless = loop(fmus, tree, joints, STOP, friction=False)
                stiff = re.search(
                    r"note: the URDF damping acts faster .*?reaches (\S+ 1/s), mostly that of (\S+)", out.stdout
                )
                row.stiff = f"damping M^-1 b {stiff[1]} ({stiff[2]}) acts faster than the 1 ms period" if stiff else ""
    except Exception as e:  # noqa: BLE001 - a plant or controller that refuses a step
        row.note = f"the loop failed: {str(e).splitlines()[-1][:120]}"
    return row


def results(name: str = "example-robot-data") -> tuple[str, float]:
    """results/robots_all.md: one row per file of the collection (RESULTS_HEADER says what), and the
    seconds it took (which go to a log, not into the table: the table reproduces, the time does not)."""
    if not tool("package").is_file():
        raise RuntimeError(f"not built: run `{TOOLS['package']}` in {checkout()}")
    start = time.monotonic()
    folder, files = collection(name)
    rows = []
    for file in files:
        rows.append(result_row(folder, file))
        print(rows[-1].line(), flush=True)
    packaged_rows = [r for r in rows if r.packaged]
    tracking_rows = [r for r in rows if r.tracks]
    refused = [r for r in rows if not r.packaged]
    checked = [r for r in refused if r.result.startswith("refused (true:")]
    astray = [r for r in packaged_rows if not r.tracks]
    freed = [r for r in astray if r.frictionless is not None and r.frictionless <= TRACKING_LIMIT]
    summary = (
        f"**{len(files)} files: {len(packaged_rows)} package, {len(tracking_rows)} of them track within "
        f"{TRACKING_LIMIT:g} (fault-free, proposed law, the URDF's damping on); {len(refused)} refused "
        f"({len(checked)} for a reason checked true of the file).**"
    )
    if astray:
        summary += (
            f" **{len(astray)} package but do not track**; {len(freed)} of those track within {TRACKING_LIMIT:g} "
            "once the plant's `friction.viscous` and `friction.coulomb` (the URDF's damping and friction, which "
            "the paper's controller does not model) are set to 0: their rows give that RMSE."
        )
    header = RESULTS_HEADER.format(
        summary=summary,
        count=len(files),
        stop=STOP,
        start=1.0,
        onset=ONSET,
        theta=THETA,
        limit=TRACKING_LIMIT,
        columns="| " + " | ".join(COLUMNS) + " |\n" + "|---" * len(COLUMNS) + "|",
    )
    return header + "\n".join(r.line() for r in rows) + "\n", time.monotonic() - start


def log_run(table: Path, seconds: float, what: str) -> Path:
    """Appends when, where and how long a run took to logs/<table>.log beside the table (results/logs/
    is not committed: a table holds only what reproduces). Returns the log's path."""
    log = table.parent / "logs" / f"{table.stem}.log"
    log.parent.mkdir(parents=True, exist_ok=True)
    stamp = datetime.datetime.now().astimezone().isoformat(timespec="seconds")
    with log.open("a") as f:
        f.write(f"{stamp} {platform.node()} {what}: {seconds:.0f} s, wrote {table}\n")
    return log


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--collection", default="example-robot-data", choices=["example-robot-data", "pybullet_data"])
    parser.add_argument(
        "--track", choices=["arms", "all"], help="also package chains of 1-12 joints and run them in closed loop"
    )
    parser.add_argument(
        "--results", action="store_true", help="one row per file instead (results/robots_all.md, scripts/robots.sh)"
    )
    parser.add_argument("--out", type=Path, help="write the table here (markdown)")
    args = parser.parse_args()
    start = time.monotonic()
    if args.results:
        table, seconds = results(args.collection)
    else:
        table, seconds = survey(args.collection, args.track), time.monotonic() - start
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(table)
        log = log_run(args.out, seconds, f"python -m ftc.studies.survey --collection {args.collection}")
        print(f"wrote {args.out} ({seconds:.0f} s, logged in {log})")


if __name__ == "__main__":
    main()
