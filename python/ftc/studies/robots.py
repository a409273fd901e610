"""The paper's controller on real arms: the UR5 (6 joints) and the Panda (7 joints, chain to
panda_link8) from example-robot-data's URDFs, packaged as robot FMUs (`package --urdf ...`) and
run in closed loop through fmpy with the generic master of ftc.master.simulate (n read from the
model description; at every 1 ms tick: get plant q, set controller q and the external reference,
get tau, set plant tau, step both).

The reference is smooth and inside the joint limits: q_ref(t) = q0 + A sin(2 pi t / T + phi_i) -
A sin(phi_i) per joint (so q_ref(0) = q0, where the plant starts), with its two derivatives.

Cases (10 s each by default):
  fault-free   each law (CTC, CTC-ESO, proposed), no fault
  abrupt       fault = 2 on joints 2 and 3 (abrupt.theta -8 and -9 rad/s2, onset abrupt.Tf = 5 s)
  payload      the plant carries 30 % of its last link's mass as a payload the controller does not know
  payload+balanced   the same with the `balanced` preset (presets/balanced.ssv)

Writes results/robots.md (robot, law, case, RMSE) and results/robot_ur5.png, results/robot_panda.png
(abrupt case: q vs q_ref per joint under the proposed law, and q - q_des per joint for each law).
The controller gains are the paper's defaults:
the computed-torque law and the ESO work in acceleration units through the nominal M(q), so they
carry over to these arms unchanged.

    python -m ftc.studies.robots [--stop 10] [--fault-time 5] [--package] [--out DIR]

The FMUs are read from ftc.paths.fmu_dir() (FTC_FMU_DIR); --package writes them there first with
the packager of the checkout the working directory is in (`cargo run --release --bin package`).
"""

from __future__ import annotations

import argparse
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ftc import master, paths


def robots_dir() -> Path:
    """example-robot-data's URDFs, which the wheel installs beside pinocchio under cmeel.prefix/share."""
    import pinocchio

    return Path(pinocchio.__file__).resolve().parents[4] / "share" / "example-robot-data" / "robots"


@dataclass(frozen=True)
class Arm:
    name: str  # the FMU name: <name>Controller.fmu, <name>Plant.fmu
    urdf: str  # relative to robots_dir()
    tip: str | None
    locked: tuple  # joints pinocchio must lock (held rigid at 0 by the packager)
    q0: tuple  # start and centre of the reference, inside the joint limits
    amplitude: float  # rad
    period: float  # s

    @property
    def urdf_path(self) -> Path:
        return robots_dir() / self.urdf

    @property
    def controller(self) -> Path:
        return paths.fmu(self.name, "controller")

    @property
    def plant(self) -> Path:
        return paths.fmu(self.name, "plant")

    @property
    def n(self) -> int:
        return len(self.q0)

    def reference(self, t: float):
        """q_ref, qdot_ref, qddot_ref at t: a sine per joint, phase-shifted, starting at q0."""
        w = 2 * np.pi / self.period
        phase = np.arange(self.n) * 0.7
        q0, a = np.array(self.q0), self.amplitude
        return (
            q0 + a * (np.sin(w * t + phase) - np.sin(phase)),
            a * w * np.cos(w * t + phase),
            -a * w * w * np.sin(w * t + phase),
        )

    def pinocchio_model(self):
        """The same chain in pinocchio (what the FMUs are checked against)."""
        import pinocchio

        model = pinocchio.buildModelFromUrdf(str(self.urdf_path))
        if self.locked:
            model = pinocchio.buildReducedModel(
                model, [model.getJointId(j) for j in self.locked], pinocchio.neutral(model)
            )
        return model

    def last_link_mass(self) -> float:
        """The mass of the last moving link with what is fixed to it (as the packager merges it)."""
        return float(self.pinocchio_model().inertias[self.n].mass)


ARMS = {
    "ur5": Arm("UR5", "ur_description/urdf/ur5_robot.urdf", None, (), (0.0, -1.2, 1.2, -1.5, -1.5, 0.0), 0.3, 4.0),
    "panda": Arm(
        "Panda",
        "panda_description/urdf/panda.urdf",
        "panda_link8",
        ("panda_finger_joint1", "panda_finger_joint2"),
        (0.0, -0.5, 0.0, -2.0, 0.0, 1.6, 0.8),
        0.3,
        4.0,
    ),
}

FAULT_JOINTS = {2: -8.0, 3: -9.0}  # joint -> abrupt.theta (rad/s2)
PAYLOAD_SHARE = 0.3
CASES = ("fault-free", "abrupt", "payload", "payload+balanced")


def packaging_command(arm: Arm) -> str:
    """The command that packages the arm's FMUs, as a message shows it."""
    tip = f" --tip {arm.tip}" if arm.tip else ""
    return f"cargo run --release --bin package -- --urdf {arm.urdf_path} --name {arm.name}{tip}"


def package(arm: Arm) -> None:
    """Writes the arm's FMUs with the packager of the working directory's checkout (cargo run
    --release --bin package -- --urdf ... --out <the folder of ftc.paths.fmu_dir()>)."""
    root, folder = paths.checkout(), paths.fmu_dir()
    if root is None:
        raise RuntimeError(f"packaging {arm.name} needs the ftc-fmu checkout: run `{packaging_command(arm)}` in it")
    if folder.name != "fmu":
        raise RuntimeError(f"the packager writes FMUs into <out>/fmu, not into {folder}: package {arm.name} by hand")
    cmd = [
        "cargo",
        "run",
        "--release",
        "--quiet",
        "--bin",
        "package",
        "--",
        "--urdf",
        str(arm.urdf_path),
        "--name",
        arm.name,
        "--out",
        str(folder.parent),
    ]
    if arm.tip:
        cmd += ["--tip", arm.tip]
    subprocess.run(cmd, cwd=root, check=True, stdout=subprocess.DEVNULL)


def plant_values(arm: Arm, case: str, fault_time: float) -> dict:
    values = {"fault": 0, **{f"q0[{i}]": q for i, q in enumerate(arm.q0, 1)}}
    if case == "abrupt":
        values["fault"] = 2
        for j, theta in FAULT_JOINTS.items():
            values[f"abrupt.theta[{j}]"] = theta
            values[f"abrupt.Tf[{j}]"] = fault_time
    if case.startswith("payload"):
        values["payload.mass"] = PAYLOAD_SHARE * arm.last_link_mass()
    return values


def run(arm: Arm, law: str, case: str, stop_time: float = 10.0, fault_time: float = 5.0) -> master.Run:
    """One closed loop of `arm` under `law` ("CTC", "CTC_ESO", "Proposed") in `case`."""
    preset = master.load_preset("balanced", arm.controller) if case.endswith("balanced") else {}
    controller = {**preset, "law": master.code(arm.controller, "law", law)}
    n = arm.n
    record = {
        "plant": [f"q[{i}]" for i in range(1, n + 1)] + [f"q_true[{i}]" for i in range(1, n + 1)],
        "controller": [f"{p}[{i}]" for p in ("tau", "q_des", "e") for i in range(1, n + 1)],
    }
    return master.simulate(
        arm.controller,
        arm.plant,
        stop_time=stop_time,
        h=1e-3,
        controller_values=controller,
        plant_values=plant_values(arm, case, fault_time),
        joints=n,
        reference=arm.reference,
        record=record,
    )


def rmse(r: master.Run, start: float = 0.0) -> float:
    """Tracking RMSE of q - q_des over t >= start, RMS over the joints (rad)."""
    return float(np.sqrt(np.mean(np.square(r.tracking_rmse(start)))))


def bounded(r: master.Run, limit: float = 0.5) -> bool:
    """Finite everywhere and the tracking error never above `limit` rad on any joint."""
    e = np.stack([r.plant[f"q[{i}]"] - r.controller[f"q_des[{i}]"] for i in range(1, r.joints + 1)])
    tau = np.stack([r.controller[f"tau[{i}]"] for i in range(1, r.joints + 1)])
    return bool(np.all(np.isfinite(e)) and np.all(np.isfinite(tau)) and np.max(np.abs(e)) <= limit)


def study(arms=("ur5", "panda"), stop_time: float = 10.0, fault_time: float = 5.0):
    """{(robot, law, case): (rmse, rmse after the fault onset, max |e|, bounded)} and the runs to plot."""
    rows, kept = {}, {}
    for key in arms:
        arm = ARMS[key]
        for case in CASES:
            laws = ("Proposed",) if case == "payload+balanced" else tuple(master.selector(arm.controller, "law"))
            for law in laws:
                r = run(arm, law, case, stop_time, fault_time)
                e = max(
                    float(np.max(np.abs(r.plant[f"q[{i}]"] - r.controller[f"q_des[{i}]"]))) for i in range(1, arm.n + 1)
                )
                rows[(arm.name, law, case)] = (rmse(r), rmse(r, fault_time), e, bounded(r))
                if case == "abrupt":
                    kept.setdefault(key, {})[law] = r
                print(f"{arm.name:6s} {law:9s} {case:17s} RMSE {rows[(arm.name, law, case)][0]:.3e} rad", flush=True)
    return rows, kept


def write_table(rows, path: Path, stop_time: float, fault_time: float) -> None:
    lines = [
        "# The controller on real arms: UR5 and Panda through fmpy",
        "",
        f"Written by `python -m ftc.studies.robots` (called from `scripts/reproduce.sh`). {stop_time:g} s closed "
        "loops, 1 ms",
        "communication step, the robot FMUs of `package --urdf` (UR5: ur5_robot.urdf, 6 joints; Panda: panda.urdf",
        "to panda_link8, 7 joints, hand and fingers rigid). "
        "Reference per joint: q0 + 0.3 sin(2 pi t / 4 s + 0.7 (i-1))",
        "- 0.3 sin(0.7 (i-1)) rad. Paper's default gains (kp, kv, gammas, epsilon): the laws act through the",
        "nominal M(q), in acceleration units, so they need no retuning for these arms.",
        "",
        "Cases: *fault-free*; *abrupt*: fault = 2 on joints 2 and 3 (abrupt.theta = -8, -9 rad/s2,",
        f"abrupt.Tf = {fault_time:g} s; the other joints fault-free); *payload*: the plant carries",
        f"{PAYLOAD_SHARE:.0%} of its last link's mass as an unmodelled payload (the controller's payload.mass = 0);",
        "*payload+balanced*: the same with presets/balanced.ssv (its 1 s start ramp removes most of the start",
        "transient that the other rows' whole-run RMSE and max |e| hold: the reference starts moving at t = 0).",
        "",
        "RMSE of q - q_des (rad), RMS over the joints; over the whole run and "
        f"over t >= {fault_time:g} s; max |e| over",
        "the run and whether the run stayed finite with every |e| <= 0.5 rad.",
        "",
        "| robot | law | case | RMSE (rad) | RMSE t >= Tf (rad) | max abs e (rad) | bounded |",
        "|---|---|---|---|---|---|---|",
    ]
    for (robot, law, case), (a, b, e, ok) in rows.items():
        lines.append(f"| {robot} | {law} | {case} | {a:.3e} | {b:.3e} | {e:.3e} | {'yes' if ok else 'NO'} |")
    path.write_text("\n".join(lines) + "\n")


def plot(key: str, runs: dict, path: Path, fault_time: float) -> None:
    """Left: q vs q_ref per joint (proposed law); right: q - q_des per joint for each law (abrupt case)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    arm = ARMS[key]
    r = runs["Proposed"]
    fig, axes = plt.subplots(arm.n, 2, figsize=(12, 1.6 * arm.n), sharex=True)
    q_ref = np.array([arm.reference(t)[0] for t in r.t])
    for i in range(1, arm.n + 1):
        left, right = axes[i - 1]
        left.plot(r.t, q_ref[:, i - 1], "k--", lw=1.5, label="q_ref")
        left.plot(r.t, r.plant[f"q[{i}]"], lw=1, label="q (proposed)")
        left.set_ylabel(f"q[{i}] (rad)")
        for law, run_ in runs.items():
            right.plot(run_.t, 1e3 * (run_.plant[f"q[{i}]"] - run_.controller[f"q_des[{i}]"]), lw=0.8, label=law)
        right.axvline(fault_time, color="grey", lw=0.5)
        right.set_ylabel(f"e[{i}] (mrad)")
    axes[0, 0].legend(loc="upper right", fontsize=8)
    axes[0, 1].legend(loc="upper right", fontsize=8)
    axes[0, 0].set_title(f"{arm.name}: q vs q_ref (proposed law)")
    axes[0, 1].set_title(f"q - q_des, abrupt fault on joints 2 and 3 from {fault_time:g} s")
    axes[-1, 0].set_xlabel("t (s)")
    axes[-1, 1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--stop", type=float, default=10.0)
    p.add_argument("--fault-time", type=float, default=5.0)
    p.add_argument("--package", action="store_true", help="package the two arms' FMUs first")
    p.add_argument("--out", type=Path, help="output folder (default: ftc.paths.results_dir())")
    args = p.parse_args(argv)
    for arm in ARMS.values():
        if args.package or not (arm.controller.exists() and arm.plant.exists()):
            package(arm)
    out = args.out or paths.results_dir()
    out.mkdir(parents=True, exist_ok=True)
    rows, kept = study(stop_time=args.stop, fault_time=args.fault_time)
    write_table(rows, out / "robots.md", args.stop, args.fault_time)
    for key, runs in kept.items():
        plot(key, runs, out / f"robot_{key}.png", args.fault_time)
    print(f"wrote {out / 'robots.md'}")


if __name__ == "__main__":
    main()
