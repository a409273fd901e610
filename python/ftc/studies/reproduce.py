"""Reproduces the paper's two cases with all three laws through the FMUs (fmpy), and writes
results/table2.md, one CSV per run, and figures like the paper's Figures 3-12.

    python -m ftc.studies.reproduce [--out DIR] [--controller FMU] [--plant FMU]

The FMUs default to ArmController.fmu and ArmPlant.fmu of ftc.paths (FTC_FMU_DIR), the output
folder to ftc.paths.results_dir()."""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from ftc import master, paths

# Table 2 of the paper (RMSE, rad): case -> law -> (joint 1, joint 2).
PAPER_TABLE2 = {
    1: {"CTC": (1.19e-2, 1.01e-2), "CTC_ESO": (4.12e-4, 3.97e-4), "Proposed": (1.59e-4, 1.66e-4)},
    2: {"CTC": (1.47e-2, 1.67e-2), "CTC_ESO": (2.41e-4, 2.99e-4), "Proposed": (1.12e-4, 1.20e-4)},
}
# The paper's cases: case 1 is the incipient fault, case 2 the abrupt one (the plant's `fault` names).
CASES = {1: "incipient", 2: "abrupt"}
LABELS = {"CTC": "CTC", "CTC_ESO": "CTC-ESO", "Proposed": "Proposed"}
COLOURS = {"CTC": "green", "CTC_ESO": "blue", "Proposed": "red"}


def table2(rmse: dict) -> str:
    lines = [
        "# Table 2 reproduced through the FMUs",
        "",
        "RMSE of q - q_des (rad) over t = 3 ... 30 s, h = 1 ms, run through ArmController.fmu and",
        "ArmPlant.fmu with fmpy (python/ftc/master.py). Ratio = ours / paper.",
        "",
        "| case | law | joint | ours | paper | ratio |",
        "|---|---|---|---|---|---|",
    ]
    for case, by_law in rmse.items():
        for law, values in by_law.items():
            for j in range(2):
                paper = PAPER_TABLE2[case][law][j]
                lines.append(
                    f"| {case} ({CASES[case]}) | {LABELS[law]} | {j + 1} | "
                    f"{values[j]:.3e} | {paper:.3e} | {values[j] / paper:.2f} |"
                )
    lines += ["", "CTC-ESO / Proposed (the paper's ratio is about 2.5):", ""]
    for case, by_law in rmse.items():
        r = by_law["CTC_ESO"] / by_law["Proposed"]
        lines.append(f"- case {case}: joint 1 {r[0]:.2f}, joint 2 {r[1]:.2f}")
    return "\n".join(lines) + "\n"


def write_csv(path: Path, run: master.Run):
    cols = run.columns()
    np.savetxt(
        path, np.column_stack(list(cols.values())), delimiter=",", header=",".join(cols), comments="", fmt="%.10g"
    )


def two_joints(title: str, path: Path, draw):
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for j, ax in enumerate(axes):
        draw(ax, j + 1)
        ax.set_title(f"({'ab'[j]}) Joint {j + 1}", fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def figures(case: int, runs: dict, out: Path, first_figure: int):
    name = CASES[case]
    p = runs["Proposed"]
    t = p.t
    n = first_figure

    def estimate(truth, est, unit):
        def draw(ax, j):
            ax.plot(t, p.plant[f"{truth}[{j}]"], "k", lw=1.5, label="true")
            ax.plot(t, p.controller[f"{est}[{j}]"], "r--", lw=1, label="ESO estimate")
            ax.set_ylabel(unit)

        return draw

    two_joints(
        f"Figure {n}. Velocity estimation of the ESO, {name} faults",
        out / f"fig{n:02d}_case{case}_velocity.png",
        estimate("qdot", "qdot_hat", "rad/s"),
    )
    two_joints(
        f"Figure {n + 1}. Unknown input estimation of the ESO, {name} faults",
        out / f"fig{n + 1:02d}_case{case}_unknown_input.png",
        estimate("zeta", "zeta_hat", "rad/s²"),
    )

    def tracking(ax, j):
        ax.plot(t, p.controller[f"q_des[{j}]"], "k", lw=2, label="desired")
        for law, run in runs.items():
            ax.plot(t, run.plant[f"q[{j}]"], color=COLOURS[law], lw=1, label=LABELS[law])
        ax.set_ylabel("rad")

    two_joints(
        f"Figure {n + 2}. Position tracking, {name} faults", out / f"fig{n + 2:02d}_case{case}_tracking.png", tracking
    )

    def errors(ax, j):
        for law, run in runs.items():
            ax.plot(t, run.controller[f"e[{j}]"], color=COLOURS[law], lw=1, label=LABELS[law])
        ax.set_ylabel("rad")
        ax.set_ylim(-0.06, 0.06)

    two_joints(f"Figure {n + 3}. Tracking errors, {name} faults", out / f"fig{n + 3:02d}_case{case}_errors.png", errors)

    def torques(ax, j):
        for law, run in runs.items():
            ax.plot(t, run.controller[f"tau[{j}]"], color=COLOURS[law], lw=1, label=LABELS[law])
        ax.set_ylabel("N·m")

    two_joints(f"Figure {n + 4}. Control inputs, {name} faults", out / f"fig{n + 4:02d}_case{case}_torque.png", torques)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, help="output folder (default: ftc.paths.results_dir())")
    parser.add_argument("--controller", type=Path, help="the controller FMU (default: ArmController.fmu of ftc.paths)")
    parser.add_argument("--plant", type=Path, help="the plant FMU (default: ArmPlant.fmu of ftc.paths)")
    args = parser.parse_args(argv)
    out = args.out or paths.results_dir()
    controller = args.controller or paths.fmu("Arm", "controller")
    plant = args.plant or paths.fmu("Arm", "plant")
    out.mkdir(parents=True, exist_ok=True)
    laws = master.selector(controller, "law")
    rmse = {}
    for case, fault in CASES.items():
        runs = {}
        for law in laws:
            run = master.closed_loop(law=law, fault=fault, controller_fmu=controller, plant_fmu=plant)
            runs[law] = run
            write_csv(out / f"case{case}_{law}.csv", run)
            print(f"case {case} ({fault}), {LABELS[law]:8s}: RMSE {run.rmse()[0]:.3e}, {run.rmse()[1]:.3e} rad")
        rmse[case] = {law: run.rmse() for law, run in runs.items()}
        figures(case, runs, out, first_figure=3 if case == 1 else 8)
    (out / "table2.md").write_text(table2(rmse))
    print(f"wrote {out / 'table2.md'}, CSV time series and figures in {out}")


if __name__ == "__main__":
    main()
