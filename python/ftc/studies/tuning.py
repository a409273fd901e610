"""The tuning study beyond the paper: case 2 with a noisy sensor (1e-5 rad, 3 seeds) and with a
16-bit encoder, every preset with the proposed law and with CTC-ESO, plus robustness rows
(payload +50 %, a one-sample computation delay), all through the FMUs with fmpy. Writes
results/tuning.md and results/tuning.png.

`scripts/tuning.sh` runs the study as the sweep sweeps/tuning.toml and then `python -m
ftc.studies.tuning --sweep results/sweeps/tuning`, which builds the same rows from its
runs.parquet (the same numbers, tested); without --sweep this module runs the rows itself, one
after the other.

Metrics over 3-30 s: tracking RMSE of q_true - q_des (per joint, then RMS over the joints), and
torque noise: the std of tau minus its centred 51-sample moving average (per joint, then RMS over
the joints; the last 25 samples, whose window runs past the end, are left out)."""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from ftc import master, paths

NOISE = 1e-5
SEEDS = (1, 2, 3)
ENCODER = 2 * np.pi / 65536
WINDOW = 51
LAWS = ("Proposed", "CTC_ESO")
# The rows' order: from the paper's tuning to the most aggressive (the README's table).
ORDER = ("paper", "paper_lpf", "quiet", "balanced", "precise")


def presets() -> list:
    """The presets ArmController.fmu carries, in ORDER (any others after them)."""
    carried = master.presets()
    return [p for p in ORDER if p in carried] + sorted(set(carried) - set(ORDER))


# What the issue asks of each preset's proposed law, as ratios to the paper preset's (RMSE, torque noise).
ACCEPTANCE = {"paper_lpf": (1.05, 0.26), "quiet": (0.85, 0.020), "balanced": (0.19, 0.064), "precise": (0.080, 0.19)}


def metrics(run: master.Run, start: float = 3.0) -> tuple[float, float]:
    """(tracking RMSE, torque noise), both RMS over the two joints."""
    mask = run.t >= start - 1e-9
    e = np.stack([run.plant[f"q_true[{j}]"] - run.controller[f"q_des[{j}]"] for j in (1, 2)])[:, mask]
    rmse = np.sqrt(np.mean(np.mean(e**2, axis=1)))
    half = WINDOW // 2
    noise = []
    for j in (1, 2):
        tau = run.controller[f"tau[{j}]"]
        trend = np.convolve(tau, np.ones(WINDOW) / WINDOW, mode="valid")  # trend[i] centred on tau[i + half]
        centred = np.arange(half, len(tau) - half)
        keep = mask[centred]
        noise.append(np.std(tau[centred][keep] - trend[keep]))
    return float(rmse), float(np.sqrt(np.mean(np.square(noise))))


def run(preset: str, law: str, plant: dict, delay: int = 0) -> tuple[float, float]:
    return metrics(master.closed_loop(law=law, fault="abrupt", preset=preset, plant_values=plant, delay=delay))


def noisy(seed: int) -> dict:
    return {"sensor.noise_std[1]": NOISE, "sensor.noise_std[2]": NOISE, "sensor.seed": seed}


def mean_over_seeds(preset: str, law: str, extra: dict | None = None, delay: int = 0) -> tuple[float, float]:
    values = [run(preset, law, {**noisy(s), **(extra or {})}, delay) for s in SEEDS]
    return float(np.mean([v[0] for v in values])), float(np.mean([v[1] for v in values]))


def study(seeds=SEEDS):
    """All rows of the study: {(condition, preset, law): (rmse, torque noise)}."""
    rows = {}
    encoder = {"sensor.resolution[1]": ENCODER, "sensor.resolution[2]": ENCODER}
    for preset in presets():
        for law in LAWS:
            rows[("noise 1e-5 rad", preset, law)] = mean_over_seeds(preset, law)
            rows[("16-bit encoder", preset, law)] = run(preset, law, encoder)
        rows[("noise + payload m2 = 1.95", preset, "Proposed")] = run(preset, "Proposed", {**noisy(1), "m2": 1.95})
        rows[("noise + one-sample delay", preset, "Proposed")] = run(preset, "Proposed", noisy(1), delay=1)
    return rows


CONDITIONS = ("noise 1e-5 rad", "16-bit encoder", "noise + payload m2 = 1.95", "noise + one-sample delay")
THROUGH_FMPY = (
    "Case 2 (abrupt fault), h = 1 ms, through ArmController.fmu and ArmPlant.fmu with fmpy\n"
    "(`python -m ftc.studies.tuning`)."
)
THROUGH_SWEEP = (
    "Case 2 (abrupt fault), 1 ms ticks, by the sweep `sweeps/tuning.toml` (`scripts/tuning.sh`): the\n"
    "noise and payload rows on ArmClosedLoop.fmu, the encoder and delay rows on ArmController.fmu\n"
    "and ArmPlant.fmu through the fmpy master, h = 1 ms."
)


def rows_from_sweep(folder: Path):
    """The study's rows from the sweep sweeps/tuning.toml (its runs.parquet), in study()'s order:
    {(condition, preset, law): (rmse, torque noise)}, the noise rows the mean over the seeds."""
    import pyarrow.parquet as pq

    t = pq.read_table(folder / "runs.parquet").to_pydict()
    found = {}
    for i, rid in enumerate(t["run_id"]):
        if t["status"][i] not in ("OK", "Warning"):
            raise ValueError(
                f"run {rid} ({t['scenario'][i]}, {t['preset'][i]}, {t['law'][i]}) failed: {t['message'][i]}"
            )
        seed = t["plant.sensor.seed"][i] if "plant.sensor.seed" in t else 0
        found.setdefault((t["scenario"][i], t["preset"][i], t["law"][i]), {})[rid] = (
            seed,
            t["rmse"][i],
            t["torque_noise"][i],
        )
    rows = {}
    for preset in presets():
        for law in LAWS:
            for condition in CONDITIONS[:2]:
                rows[(condition, preset, law)] = None
        for condition in CONDITIONS[2:]:
            rows[(condition, preset, "Proposed")] = None
    for key in rows:
        values = sorted(found.get(key, {}).values())  # by seed, the order mean_over_seeds adds them in
        if not values:
            raise ValueError(f"{folder}: no run for {key}: run `bash scripts/sweep.sh sweeps/tuning.toml` first")
        rows[key] = (float(np.mean([v[1] for v in values])), float(np.mean([v[2] for v in values])))
    return rows


def report(rows, how: str = THROUGH_FMPY) -> str:
    base = rows[("noise 1e-5 rad", "paper", "Proposed")]
    lines = [
        "# Tuning study: the paper's loop with real sensors",
        "",
        *how.splitlines(),
        "Tracking RMSE of q_true - q_des and torque noise (std of tau minus its",
        f"centred {WINDOW}-sample moving average), both over 3-30 s and RMS over the joints. The noise",
        f"rows are the mean of seeds {', '.join(map(str, SEEDS))}; ratios are to the `paper` preset's proposed law",
        "under the same noise. Payload: the plant's m2 = 1.95 kg (+50 %), the controller keeps its",
        "nominal model. Delay: the torque computed at t_k is applied over [t_k+1, t_k+2).",
        "",
        "| condition | preset | law | RMSE (rad) | torque noise (N.m) | RMSE ratio | noise ratio |",
        "|---|---|---|---|---|---|---|",
    ]
    for (condition, preset, law), (rmse, noise) in rows.items():
        ratios = f"{rmse / base[0]:.3f} | {noise / base[1]:.4f}"
        lines.append(f"| {condition} | {preset} | {law} | {rmse:.3e} | {noise:.3e} | {ratios} |")
    lines += [
        "",
        "## Acceptance (noise 1e-5 rad, proposed law, mean of 3 seeds)",
        "",
        "| preset | RMSE ratio | limit | torque-noise ratio | limit |",
        "|---|---|---|---|---|",
    ]
    for preset, (r_max, n_max) in ACCEPTANCE.items():
        rmse, noise = rows[("noise 1e-5 rad", preset, "Proposed")]
        lines.append(f"| {preset} | {rmse / base[0]:.3f} | ≤ {r_max} | {noise / base[1]:.4f} | ≤ {n_max} |")
    return "\n".join(lines) + "\n"


def plot(rows, path: Path):
    fig, ax = plt.subplots(figsize=(7, 5))
    markers = {"Proposed": "o", "CTC_ESO": "s"}
    for law in LAWS:
        pts = [(rows[("noise 1e-5 rad", p, law)], p) for p in presets()]
        ax.loglog(
            [v[1] for v, _ in pts],
            [v[0] for v, _ in pts],
            markers[law],
            linestyle="none",
            label=f"{law}, noise 1e-5 rad",
        )
        for rmse_noise, preset in pts:
            ax.annotate(preset, (rmse_noise[1], rmse_noise[0]), textcoords="offset points", xytext=(5, 4), fontsize=8)
    paper = rows[("noise 1e-5 rad", "paper", "Proposed")]
    ax.loglog([paper[1]], [paper[0]], "r*", markersize=16, label="the paper's tuning (proposed)")
    ax.set_xlabel("torque noise (N·m)")
    ax.set_ylabel("tracking RMSE of q_true (rad)")
    ax.set_title("Case 2 with a noisy position sensor: accuracy against torque noise")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", type=Path, help="output folder (default: ftc.paths.results_dir())")
    parser.add_argument(
        "--sweep",
        type=Path,
        metavar="DIR",
        help="the rows from a run of sweeps/tuning.toml (e.g. results/sweeps/tuning) instead of running them here",
    )
    args = parser.parse_args(argv)
    args.out = args.out or paths.results_dir()
    args.out.mkdir(parents=True, exist_ok=True)
    if args.sweep:
        rows = rows_from_sweep(args.sweep)
        text = report(rows, THROUGH_SWEEP)
    else:
        rows = study()
        text = report(rows)
    (args.out / "tuning.md").write_text(text)
    plot(rows, args.out / "tuning.png")
    print(text)
    print(f"wrote {args.out / 'tuning.md'} and {args.out / 'tuning.png'}")


if __name__ == "__main__":
    main()
