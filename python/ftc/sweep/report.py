"""summary.md and the plots of a sweep, from its runs.parquet/.

- summary.md: counts, the failures with their messages, statistics per law (and per preset and
  scenario where those vary): mean, p95 and worst of every metric, and each joint's mean RMSE
  (2 joints for the paper's arm, n for a robot);
- pareto.png: tracking RMSE against torque noise, one colour per law, with the Pareto front;
- distributions.png: each metric's distribution per law;
- joints.png: each joint's RMSE per law (median and range over the runs);
- heatmap.png: the mean of a metric over two varied parameters, per law.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ftc.sweep.metrics import PER_JOINT, joints  # noqa: E402
from ftc.sweep.parts import read_runs  # noqa: E402
from ftc.sweep.spec import Spec  # noqa: E402
from ftc.sweep.variables import catalogue, display, fmt, fmu_label, law_names  # noqa: E402

UNITS = {"rmse": "rad", "max_error": "rad", "peak_torque": "N.m", "torque_noise": "N.m", "recovery_time": "s"}
TITLES = {
    "rmse": "tracking RMSE",
    "max_error": "max |e|",
    "peak_torque": "peak |τ|",
    "torque_noise": "torque noise",
    "recovery_time": "recovery time",
}
OK = ("OK", "Warning")


def law_order(spec: Spec) -> list:
    """The laws by code, as the first scenario's controller lists them (CTC first)."""
    names = law_names(catalogue(spec.scenarios[0].fmu, spec.fmus))
    return [names[c] for c in sorted(names)]


def preset_order(spec: Spec) -> list:
    """The presets in the order the spec lists them, scenario by scenario."""
    order = []
    for s in spec.scenarios:
        for p in s.grid.get("preset", [s.fixed["preset"]] if "preset" in s.fixed else []):
            if p not in order:
                order.append(p)
    return order


def ordered_laws(spec: Spec, rows: dict, others: bool = True) -> list:
    """The laws the rows hold, in law_order; with `others`, the ones it does not know after them."""
    order = law_order(spec)
    found = set(rows["law"])
    return [law for law in order if law in found] + (sorted(found - set(order)) if others else [])


def load(spec: Spec, out: Path) -> tuple[dict, dict]:
    """The rows of this spec's runs (one per run id, the first written) as columns, and counts of
    what was left out."""
    table = read_runs(out / "runs.parquet")
    if table is None:
        return {}, {"rows": 0, "duplicates": 0, "stale": 0}
    cols = table.to_pydict()
    ids = {r.run_id for r in spec.runs}
    seen, keep, dup, stale = set(), [], 0, 0
    for i, rid in enumerate(cols["run_id"]):
        if rid not in ids:
            stale += 1
        elif rid in seen:
            dup += 1
        else:
            seen.add(rid)
            keep.append(i)
    rows = {k: [v[i] for i in keep] for k, v in cols.items()}
    return rows, {"rows": len(cols["run_id"]), "duplicates": dup, "stale": stale}


def _array(rows, name) -> np.ndarray:
    return np.array([np.nan if v is None else v for v in rows[name]], dtype=float)


def group_keys(spec: Spec, rows: dict) -> list:
    keys = []
    if len(spec.scenarios) > 1:
        keys.append("scenario")
    if len(set(rows.get("preset", []))) > 1:
        keys.append("preset")
    keys.append("law")
    return keys


def _order(key, value, laws: list, presets: list):
    if key == "law":
        return (laws.index(value) if value in laws else 99, value)
    if key == "preset":
        return (presets.index(value) if value in presets else 99, value)
    return (0, value)


def groups(spec, rows) -> list:
    """[(label values, row indices)] in a stable order: scenarios as in the spec, laws CTC first."""
    keys = group_keys(spec, rows)
    scen = [s.name for s in spec.scenarios]
    laws, presets = law_order(spec), preset_order(spec)
    out = {}
    for i in range(len(rows["run_id"])):
        out.setdefault(tuple(rows[k][i] for k in keys), []).append(i)

    def sort_key(item):
        return tuple(
            (scen.index(v), v) if k == "scenario" else _order(k, v, laws, presets) for k, v in zip(keys, item[0])
        )

    return keys, sorted(out.items(), key=sort_key)


def stats(values: np.ndarray) -> tuple:
    v = values[np.isfinite(values)]
    if v.size == 0:
        return (0, math.nan, math.nan, math.nan)
    return (v.size, float(np.mean(v)), float(np.percentile(v, 95)), float(np.max(v)))


def _e(x) -> str:
    return "–" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{x:.3e}"


def summary(spec: Spec, out: Path, rows: dict, left_out: dict) -> str:
    n = len(rows.get("run_id", []))
    status = rows.get("status", [])
    ok = [s in OK for s in status]
    failed = n - sum(ok)
    diverged = sum(1 for d, good in zip(rows.get("diverged", []), ok) if good and d)
    warnings = sum(1 for s in status if s == "Warning")
    missing = len(spec.runs) - n
    lines = [f"# Sweep `{spec.name}`", ""]
    if spec.description:
        lines += [spec.description.strip(), ""]
    paths = sorted({s.fmu for s in spec.scenarios})
    how = {"closed_loop": fmu_label("closed_loop", spec.fmus)}
    how["two_fmus"] = fmu_label("two_fmus", spec.fmus) + " through the fmpy master"
    robot = (
        f"robot {spec.robot} ({spec.joints} joints; its controller's external reference held at the values the "
        "spec sets, or their start values: a set-point and fault study); "
        if spec.robot
        else ""
    )
    lines += [
        f"Spec `{spec.file}` (fingerprint {spec.fingerprint}); {robot}{', '.join(how[p] for p in paths)}; metrics over "
        f"t ≥ {spec.monitor['start']:g} s, recovery bound {spec.monitor['recovery_bound']:g} rad, divergence bound "
        f"{spec.monitor['divergence_bound']:g} rad; per run, RMSE and torque noise are RMS over the joints, the "
        "others the worse joint.",
        "",
    ]
    session = out / "session.json"
    if session.exists():
        s = json.loads(session.read_text())
        if s.get("ran"):
            lines += [f"Last session: {s['ran']} runs in {s['seconds']:.1f} s ({s['rate']:.1f} runs/s).", ""]
    lines += [
        "## Runs",
        "",
        "| runs in the spec | rows | OK | of them with a warning | failed | diverged | missing |",
        "|---|---|---|---|---|---|---|",
        f"| {len(spec.runs)} | {n} | {sum(ok)} | {warnings} | {failed} | {diverged} | {missing} |",
        "",
    ]
    if left_out["duplicates"] or left_out["stale"]:
        lines += [
            f"Left out: {left_out['duplicates']} duplicate rows, {left_out['stale']} rows of runs not in this "
            "spec (written by an earlier version of it).",
            "",
        ]
    lines += ["## Scenarios", ""]
    for s, line in zip(spec.scenarios, spec.describe_varied()):
        variables = catalogue(s.fmu, spec.fmus)
        fixed = ", ".join(f"`{k}` = {display(variables.get(k), v)}" for k, v in s.fixed.items()) or "none"
        lines += [
            f"- {line}. Fixed: {fixed}. {how[s.fmu]}, {s.stop_time:g} s"
            + (f", steps of {s.step:g} s" if s.step else "")
            + f", metrics from the {'FMU' if s.metrics == 'fmu' else 'samples'}."
        ]
    lines.append("")
    if failed:
        lines += ["## Failures", "", "| status | message | runs | first run id |", "|---|---|---|---|"]
        by = {}
        for i, good in enumerate(ok):
            if not good:
                by.setdefault((status[i], rows["message"][i] or ""), []).append(i)
        for (st, msg), idx in sorted(by.items(), key=lambda kv: -len(kv[1]))[:30]:
            lines.append(f"| {st} | {msg.replace('|', '/')[:300]} | {len(idx)} | `{rows['run_id'][idx[0]]}` |")
        if len(by) > 30:
            lines.append(f"| … | {len(by) - 30} more messages | | |")
        lines.append("")
    if n:
        keys, gs = groups(spec, rows)
        lines += [
            f"## Statistics per {' and '.join(keys)}",
            "",
            "Over the runs that did not fail (mean, 95th percentile, worst).",
            "",
        ]
        head = "| " + " | ".join(keys) + " | runs | failed | diverged |"
        lines += [head, "|" + "---|" * (len(keys) + 3)]
        for label, idx in gs:
            f = sum(1 for i in idx if not ok[i])
            d = sum(1 for i in idx if ok[i] and rows["diverged"][i])
            lines.append("| " + " | ".join(map(str, label)) + f" | {len(idx)} | {f} | {d} |")
        lines.append("")
        for m in PER_JOINT:
            values = _array(rows, m)
            lines += [
                f"### {TITLES[m]} ({UNITS[m]})",
                "",
                "| " + " | ".join(keys) + " | n | mean | p95 | worst |",
                "|" + "---|" * (len(keys) + 4),
            ]
            for label, idx in gs:
                good = [i for i in idx if ok[i]]
                k, mean, p95, worst = stats(values[good])
                lines.append("| " + " | ".join(map(str, label)) + f" | {k} | {_e(mean)} | {_e(p95)} | {_e(worst)} |")
            lines.append("")
        lines += per_joint_table(spec, rows, keys, gs, ok)
    lines += [
        "## Files",
        "",
        "- `runs.parquet/`: one row per run (every varied parameter, every metric, per joint "
        "`name[i]` and over the joints, the status and the FMU's message); read it with "
        "`pyarrow.parquet.read_table`.",
        "- `pareto.png`, `distributions.png`, `joints.png`, `heatmap.png`.",
        "",
    ]
    return "\n".join(lines)


def per_joint_table(spec: Spec, rows: dict, keys: list, gs: list, ok: list) -> list:
    """The mean RMSE of each joint, `rmse[1]` ... `rmse[n]`, per group: which joints a fault or a
    payload moves."""
    columns = [f"rmse[{j}]" for j in joints(spec.joints)]
    if not all(c in rows for c in columns):
        return []
    lines = [
        f"### {TITLES['rmse']} per joint ({UNITS['rmse']}, mean)",
        "",
        "| " + " | ".join(keys) + " | n | " + " | ".join(f"`{c}`" for c in columns) + " |",
        "|" + "---|" * (len(keys) + 1 + len(columns)),
    ]
    for label, idx in gs:
        good = [i for i in idx if ok[i]]
        means = [stats(_array(rows, c)[good])[1] for c in columns]
        lines.append("| " + " | ".join(map(str, label)) + f" | {len(good)} | " + " | ".join(map(_e, means)) + " |")
    return [*lines, ""]


def _colours():
    return {"CTC": "tab:red", "CTC_ESO": "tab:blue", "Proposed": "tab:green"}


def pareto_front(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Indices of the points no other point beats in both x and y (both minimised), by x."""
    order = np.lexsort((y, x))
    front, best = [], math.inf
    for i in order:
        if y[i] < best:
            front.append(i)
            best = y[i]
    return np.array(front, dtype=int)


def _good(rows, *names):
    ok = np.array([s in OK for s in rows["status"]])
    for n in names:
        v = _array(rows, n)
        ok &= np.isfinite(v) & (v > 0)
    return ok


def plot_pareto(spec, rows, path: Path):
    x, y = _array(rows, "torque_noise"), _array(rows, "rmse")
    good = _good(rows, "torque_noise", "rmse")
    laws = np.array(rows["law"])
    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    for law, colour in _colours().items():
        m = good & (laws == law)
        if m.any():
            ax.scatter(x[m], y[m], s=10, alpha=0.5, color=colour, label=f"{law} ({m.sum()})", edgecolors="none")
    idx = np.flatnonzero(good)
    if idx.size:
        front = idx[pareto_front(x[idx], y[idx])]
        ax.step(x[front], y[front], where="post", color="k", lw=1.2, label=f"Pareto front ({front.size} runs)")
        ax.scatter(x[front], y[front], s=28, facecolors="none", edgecolors="k")
        if idx.size <= 60 and "preset" in rows and len(set(rows["preset"])) > 1:
            for i in idx:
                ax.annotate(rows["preset"][i], (x[i], y[i]), textcoords="offset points", xytext=(4, 3), fontsize=7)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("torque noise (N·m)")
    ax.set_ylabel("tracking RMSE of q_true (rad)")
    ax.set_title(f"Sweep {spec.name}: accuracy against torque noise")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_distributions(spec, rows, path: Path):
    laws = ordered_laws(spec, rows)
    fig, axes = plt.subplots(1, len(PER_JOINT), figsize=(3.2 * len(PER_JOINT), 4.2))
    lawcol = np.array(rows["law"])
    ok = np.array([s in OK for s in rows["status"]])
    for ax, m in zip(axes, PER_JOINT):
        v = _array(rows, m)
        data = [v[ok & (lawcol == law) & np.isfinite(v)] for law in laws]
        positive = all((d > 0).all() for d in data if d.size)
        shown = [d if d.size else np.array([np.nan]) for d in data]
        parts = ax.boxplot(
            shown, tick_labels=laws, showfliers=True, patch_artist=True, flierprops={"markersize": 2, "alpha": 0.4}
        )
        for patch, law in zip(parts["boxes"], laws):
            patch.set_facecolor(_colours().get(law, "tab:gray"))
            patch.set_alpha(0.5)
        if positive and any(d.size for d in data):
            ax.set_yscale("log")
        ax.set_title(f"{TITLES[m]} ({UNITS[m]})", fontsize=10)
        ax.tick_params(axis="x", labelsize=8)
        ax.grid(True, axis="y", which="both", alpha=0.3)
    fig.suptitle(f"Sweep {spec.name}: metrics per law ({ok.sum()} runs that did not fail)", fontsize=11)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_joints(spec, rows, path: Path):
    """Each joint's RMSE per law: the median over the runs that did not fail, bars from the best
    run to the worst."""
    columns = [f"rmse[{j}]" for j in joints(spec.joints)]
    laws = ordered_laws(spec, rows)
    lawcol = np.array(rows["law"])
    ok = np.array([s in OK for s in rows["status"]])
    fig, ax = plt.subplots(figsize=(max(5.5, 1.1 * len(columns) * max(len(laws), 1) * 0.45 + 2), 4.2))
    width = 0.8 / max(len(laws), 1)
    x = np.arange(len(columns))
    positive = True
    for k, law in enumerate(laws):
        m = ok & (lawcol == law)
        med, low, high = [], [], []
        for c in columns:
            v = _array(rows, c)[m]
            v = v[np.isfinite(v)]
            med.append(np.median(v) if v.size else np.nan)
            low.append(np.min(v) if v.size else np.nan)
            high.append(np.max(v) if v.size else np.nan)
            positive &= bool(v.size == 0 or (v > 0).all())
        med, low, high = map(np.array, (med, low, high))
        ax.bar(
            x + (k - (len(laws) - 1) / 2) * width, med, width, yerr=[med - low, high - med], capsize=2,
            color=_colours().get(law, "tab:gray"), alpha=0.7, label=law, error_kw={"lw": 0.8},
        )  # fmt: skip
    if positive and ok.any():
        ax.set_yscale("log")
    ax.set_xticks(x, [f"joint {j}" for j in joints(spec.joints)])
    ax.set_ylabel(f"{TITLES['rmse']} ({UNITS['rmse']})")
    who = f"{spec.robot}, " if spec.robot else ""
    ax.set_title(f"Sweep {spec.name}: RMSE per joint ({who}median, best to worst run)", fontsize=10)
    ax.grid(True, axis="y", which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def heatmap_axes(spec, rows) -> list | None:
    if "heatmap" in spec.plots:
        return list(spec.plots["heatmap"])
    numeric = [
        n
        for n, t in spec.varied.items()
        if t in ("Real", "Integer") and n != "controller.law" and len(set(rows.get(n, []))) > 1
    ]
    return numeric[:2] if len(numeric) >= 2 else None


def _cells(values: np.ndarray, bins: int = 10):
    """(cell index per value, tick labels): the values themselves when few, else equal bins."""
    distinct = np.unique(values[np.isfinite(values)])
    if distinct.size <= 12:
        return np.searchsorted(distinct, values), [fmt(float(v)) for v in distinct]
    edges = np.linspace(distinct[0], distinct[-1], bins + 1)
    idx = np.clip(np.searchsorted(edges, values, side="right") - 1, 0, bins - 1)
    return idx, [f"{(a + b) / 2:.3g}" for a, b in zip(edges[:-1], edges[1:])]


def plot_heatmap(spec, rows, path: Path) -> bool:
    names = heatmap_axes(spec, rows)
    if not names:
        return False
    metric = spec.plots.get("metric", "rmse")
    a, b = _array(rows, names[0]), _array(rows, names[1])
    v = _array(rows, metric)
    ok = np.array([s in OK for s in rows["status"]]) & np.isfinite(v)
    # Bins for drawn values: about two distinct points of a law in a cell.
    lawcol = np.array(rows["law"])
    points = max(
        len({(x, y) for x, y in zip(a[ok & (lawcol == law)], b[ok & (lawcol == law)])}) for law in set(rows["law"])
    )
    bins = int(np.clip(round(math.sqrt(points / 2)), 3, 12))
    ia, la = _cells(a, bins)
    ib, lb = _cells(b, bins)
    laws = ordered_laws(spec, rows, others=False)
    fig, axes = plt.subplots(1, len(laws), figsize=(4.6 * len(laws), 4.2), squeeze=False)
    for ax, law in zip(axes[0], laws):
        grid = np.full((len(lb), len(la)), np.nan)
        m = ok & (lawcol == law)
        for i in range(len(la)):
            for j in range(len(lb)):
                cell = m & (ia == i) & (ib == j)
                if cell.any():
                    grid[j, i] = np.mean(v[cell])
        shown = np.log10(grid) if np.nanmin(grid, initial=np.inf) > 0 else grid
        im = ax.imshow(shown, origin="lower", aspect="auto", cmap="viridis")
        ax.set_xticks(range(len(la)), la, rotation=60, fontsize=7)
        ax.set_yticks(range(len(lb)), lb, fontsize=7)
        ax.set_xlabel(names[0])
        ax.set_ylabel(names[1])
        ax.set_title(law, fontsize=10)
        fig.colorbar(
            im, ax=ax, label=f"log10 mean {metric} ({UNITS[metric]})" if shown is not grid else f"mean {metric}"
        )
    fig.suptitle(f"Sweep {spec.name}: mean {TITLES[metric]} over {names[0]} and {names[1]}", fontsize=11)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def write(spec: Spec, out: Path) -> list:
    rows, left_out = load(spec, out)
    written = []
    text = summary(spec, out, rows, left_out) if rows else f"# Sweep `{spec.name}`\n\nNo runs yet.\n"
    (out / "summary.md").write_text(text)
    written.append(out / "summary.md")
    if rows:
        plot_pareto(spec, rows, out / "pareto.png")
        plot_distributions(spec, rows, out / "distributions.png")
        plot_joints(spec, rows, out / "joints.png")
        written += [out / "pareto.png", out / "distributions.png", out / "joints.png"]
        if plot_heatmap(spec, rows, out / "heatmap.png"):
            written.append(out / "heatmap.png")
    return written


def main(argv=None) -> int:
    import argparse

    from ftc.sweep.parts import default_folder
    from ftc.sweep.spec import load_spec

    p = argparse.ArgumentParser(description="Rewrites summary.md and the plots of a sweep from its runs.parquet.")
    p.add_argument("spec", type=Path)
    p.add_argument("--out", type=Path)
    a = p.parse_args(argv)
    s = load_spec(a.spec)
    for f in write(s, a.out or default_folder(s.name)):
        print(f"wrote {f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
