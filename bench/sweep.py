"""Sweep throughput, measured in one run: N runs of the paper's 30 s case 2 (proposed law, abrupt
fault, no noise) as a sweep on ArmClosedLoop.fmu (ftc.sweep, a LocalCluster of one
worker per core, one doStep of 30 s per run, the metrics from the FMU's monitor), against the
limit cores / t_fmu, t_fmu being that run's one 30 s fmi2DoStep alone on the same FMU, one thread
in this process: what the closed-loop FMU allows on these cores (issue 25: the sweep reaches at
least 0.85 of it). Where the rest goes, from batches.jsonl: the start-up before the first batch
begins, the workers' CPU per run beside the task's own and the FMU's, the client's CPU, and the
workers' idle time at the end. Also: the same 30 s loop on the Rust core (criterion's
closed_loop/core_30s_case2, run here first), each worker's resident memory over the sweep, and
the cost of one run on each path, single-threaded in this process.

    .venv/bin/python bench/sweep.py [--runs 10000] [--no-criterion] [--write]

--write puts the "Sweeps" section into bench/RESULTS.md (scripts/bench.sh does this through
bench/report.py --sweep). Prints the results as JSON on the last line."""

from __future__ import annotations

import argparse
import datetime
import json
import os
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

from ftc import paths
from ftc.sweep import client, parts, worker
from ftc.sweep.spec import MONITOR, load_spec

ROOT = Path(__file__).resolve().parents[1]

CRITERION = ROOT / "target" / "criterion" / "closed_loop" / "core_30s_case2" / "new" / "estimates.json"
TARGET = 0.85
FAST = "closed loop, one 30 s doStep, metrics from its monitor"


def core_loop_seconds(run: bool) -> float:
    if run:
        subprocess.run(
            ["cargo", "bench", "--bench", "steps", "--", "closed_loop/core_30s_case2"],
            cwd=ROOT,
            check=True,
            stdout=subprocess.DEVNULL,
        )
    return json.loads(CRITERION.read_text())["median"]["point_estimate"] * 1e-9


def spec_text(runs: int) -> str:
    return f"""
name = "throughput"
description = "The paper's 30 s case 2 (proposed law, abrupt fault, ideal sensor), {runs} times: the seed of the unused sensor noise makes each run's id."
stop_time = 30.0
[fixed]
"plant.fault" = "abrupt"
"controller.law" = "Proposed"
[grid]
"plant.sensor.seed" = {{ start = 1, stop = {runs} }}
"""


def per_path_costs() -> dict:
    """Seconds per run of case 2 on each path, one thread, this process (median of a few)."""
    fmus = {role: str(paths.fmu("Arm", role)) for role in ("closed_loop", "controller", "plant")}
    base = {
        "run_id": "bench",
        "index": 0,
        "stop_time": 30.0,
        "delay": 0,
        "fault_onset": 10.0,
        "monitor": dict(MONITOR),
        "settings": [("plant.fault", "Integer", 2)],
    }
    cases = {
        FAST: ({**base, "fmu": "closed_loop", "step": 30.0, "metrics": "fmu"}, 20),
        "closed loop, 1 ms doSteps from Python, metrics from the samples": (
            {**base, "fmu": "closed_loop", "step": 1e-3, "metrics": "samples"},
            3,
        ),
        "two FMUs through the fmpy master at 1 ms, metrics from the samples": (
            {**base, "fmu": "two_fmus", "step": 1e-3, "metrics": "samples"},
            3,
        ),
    }
    out = {}
    for name, (run, repeats) in cases.items():
        worker.run_one(run, fmus)  # instantiate
        times = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            row = worker.run_one(run, fmus)
            times.append(time.perf_counter() - t0)
            assert row["status"] == "OK", row
        out[name] = statistics.median(times)
    return out


def fmu_alone(repeats: int = 21) -> tuple[float, float]:
    """(wall, CPU) seconds of the run's one 30 s fmi2DoStep on ArmClosedLoop.fmu, nothing else: the
    instance reset, set up and initialised outside the timing (medians, one thread)."""
    fmus = {"closed_loop": str(paths.fmu("Arm", "closed_loop"))}
    run = {
        "run_id": "alone",
        "index": 0,
        "fmu": "closed_loop",
        "stop_time": 30.0,
        "step": 30.0,
        "metrics": "fmu",
        "delay": 0,
        "fault_onset": 10.0,
        "monitor": dict(MONITOR),
        "settings": [("plant.fault", "Integer", 2)],
    }
    worker.run_one(run, fmus)  # the engine, instantiated
    engine = worker._engine("closed_loop", (fmus["closed_loop"],))
    inst, fmu = engine.inst, engine.inst.fmu
    walls, cpus = [], []
    for _ in range(repeats):
        inst.reset()
        fmu.setupExperiment(startTime=0.0, stopTime=30.0)
        inst.set(run["settings"])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        w0, c0 = time.perf_counter(), time.thread_time()
        fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=30.0)
        walls.append(time.perf_counter() - w0)
        cpus.append(time.thread_time() - c0)
    return statistics.median(walls), statistics.median(cpus)


def engine_memory(runs: int = 10_000) -> tuple[float, float]:
    """RSS (MB) of this process before and after `runs` 1 s runs on one reused closed-loop instance."""
    import psutil

    fmus = {"closed_loop": str(paths.fmu("Arm", "closed_loop"))}
    run = {
        "run_id": "memory",
        "index": 0,
        "fmu": "closed_loop",
        "stop_time": 1.0,
        "step": 1.0,
        "metrics": "fmu",
        "delay": 0,
        "fault_onset": 10.0,
        "monitor": dict(MONITOR),
        "settings": [("plant.fault", "Integer", 2)],
    }
    worker.run_one(run, fmus)
    before = psutil.Process().memory_info().rss
    for _ in range(runs):
        worker.run_one(run, fmus)
    return before / 2**20, psutil.Process().memory_info().rss / 2**20


def memory(batches: list) -> dict:
    """Per worker process: RSS (MB) after its first batch, after each further tenth of its runs, and the max."""
    out = {}
    for pid in sorted({b["pid"] for b in batches if b["pid"]}):
        mine = [b for b in batches if b["pid"] == pid]
        total = sum(b["runs"] for b in mine)
        done, tenths = 0, []
        for b in mine:
            done += b["runs"]
            while len(tenths) < 10 and done >= total * (len(tenths) + 1) / 10:
                tenths.append(b["rss"] / 2**20)
        rss = [b["rss"] for b in mine]
        out[str(pid)] = {
            "runs": total,
            "first_mb": rss[0] / 2**20,
            "tenths_mb": tenths,
            "at_10pct_mb": tenths[0],
            "last_mb": rss[-1] / 2**20,
            "max_mb": max(rss) / 2**20,
        }
    return out


def busy_jiffies() -> tuple[int, int]:
    """(busy, all) CPU jiffies of the whole machine so far."""
    fields = [int(x) for x in Path("/proc/stat").read_text().splitlines()[0].split()[1:]]
    idle = fields[3] + fields[4]
    return sum(fields[:8]) - idle, sum(fields[:8])


def own_cpu_seconds() -> float:
    """CPU seconds of this process and its reaped children (the LocalCluster's workers)."""
    import psutil

    t = psutil.Process().cpu_times()
    return t.user + t.system + t.children_user + t.children_system


def client_cpu_seconds() -> float:
    """CPU seconds of this process alone: the client, and the LocalCluster's scheduler in its thread."""
    import psutil

    t = psutil.Process().cpu_times()
    return t.user + t.system


def wait_for_quiet(limit: float = 0.5, patience: float = 600.0) -> float:
    """Waits (at most `patience` s) until the 1-minute load average is below `limit`; returns it."""
    end = time.monotonic() + patience
    while (load := os.getloadavg()[0]) >= limit and time.monotonic() < end:
        time.sleep(5)
    return load


def measure(runs: int, criterion: bool, quiet: bool = True) -> dict:
    cores = os.cpu_count() or 1
    if criterion:
        core_loop_seconds(True)  # builds the bench profile first, which takes both cores for a while
    load = wait_for_quiet() if quiet else os.getloadavg()[0]
    t_core = core_loop_seconds(criterion)
    t_fmu, t_fmu_cpu = fmu_alone()
    costs = per_path_costs()
    engine = engine_memory()
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "throughput.toml"
        path.write_text(spec_text(runs))
        spec = load_spec(path)
        busy0, all0 = busy_jiffies()
        own0, client0 = own_cpu_seconds(), client_cpu_seconds()
        t0, clock0 = time.perf_counter(), time.time()
        outcome = client.run_sweep(spec, Path(tmp) / "out", progress=True, report=False)
        wall = time.perf_counter() - t0
        client_cpu = client_cpu_seconds() - client0
        busy1, all1 = busy_jiffies()
        tick = os.sysconf("SC_CLK_TCK")
        machine_busy = (busy1 - busy0) / tick
        others = max(0.0, machine_busy - (own_cpu_seconds() - own0))
        batches = [json.loads(line) for line in (Path(tmp) / "out" / "batches.jsonl").read_text().splitlines()]
        rows = parts.read_runs(Path(tmp) / "out" / "runs.parquet")
        statuses = set(rows.column("status").to_pylist())
    assert outcome.ran == runs and statuses == {"OK"}, (outcome, statuses)
    limit = cores / t_fmu
    done = sum(b["runs"] for b in batches)
    pids = {b["pid"] for b in batches}
    # Per worker: when its first batch began, and how long before the sweep's end its last one ended.
    first_start = {pid: min(b["started"] for b in batches if b["pid"] == pid) - clock0 for pid in pids}
    last_end = {pid: max(b["started"] + b["seconds"] for b in batches if b["pid"] == pid) - clock0 for pid in pids}
    end = max(last_end.values())
    start_up, end_idle = statistics.mean(first_start.values()), statistics.mean(end - e for e in last_end.values())
    cpu_per_run = sum(b["cpu"] for b in batches) / done
    client_per_run = client_cpu / runs
    # What these CPU times make of the sweep where nothing else runs: the start-up and the end as
    # measured, and every run costing a core its worker's CPU and its share of the client's.
    idle_wall = start_up + runs * (cpu_per_run + client_per_run) / cores + end_idle + (wall - end)
    return {
        "date": datetime.date.today().isoformat(),
        "runs": runs,
        "cores": cores,
        "workers": len(pids),
        "t_core_s": t_core,
        "t_fmu_s": t_fmu,
        "t_fmu_cpu_s": t_fmu_cpu,
        "limit_runs_per_s": limit,
        "core_limit_runs_per_s": cores / t_core,
        "start_up_s": start_up,
        "end_idle_s": end_idle,
        "idle_machine_ratio": runs * t_fmu_cpu / cores / idle_wall,
        "after_last_batch_s": wall - end,
        "task_cpu_per_run_s": sum(b["task_cpu"] for b in batches) / done,
        "client_cpu_per_run_s": client_per_run,
        "wall_s": wall,
        "runs_per_s": runs / wall,
        "ratio": runs / wall / limit,
        "cpu_per_run_s": cpu_per_run,
        "task_wall_per_run_s": sum(b["seconds"] for b in batches) / done,
        "batch": batches[0]["runs"],
        "per_path_s": costs,
        "memory": memory(batches),
        "engine_memory_mb": engine,
        "load_before": load,
        "others_cpu_share": others / (wall * cores),
        "machine_busy_share": machine_busy / (wall * cores),
    }


def section(r: dict) -> str:
    met = "met" if r["ratio"] >= TARGET else "**missed**"
    mem = r["memory"].values()
    growth = max(m["last_mb"] - m["at_10pct_mb"] for m in mem)
    lines = [
        "## Sweeps: thousands of closed-loop runs on Dask (bench/sweep.py)",
        "",
        f"Measured {r['date']} in one run of `bench/sweep.py` ({r['cores']} cores): the limit first, then the sweep.",
        "",
        "| what | value |",
        "|---|---|",
        f"| the run alone: one 30 s `fmi2DoStep` of case 2 on ArmClosedLoop.fmu, one thread: t_fmu | "
        f"{r['t_fmu_s'] * 1e3:.1f} ms ({r['t_fmu_cpu_s'] * 1e3:.1f} ms of CPU) |",
        f"| limit: cores / t_fmu | {r['limit_runs_per_s']:.1f} runs/s |",
        f"| sweep of {r['runs']} such runs on ArmClosedLoop.fmu, {r['workers']} workers, batches of {r['batch']}, "
        f"start-up included | {r['wall_s']:.1f} s: **{r['runs_per_s']:.1f} runs/s** |",
        f"| ratio to the limit | **{r['ratio']:.2f}** (target ≥ {TARGET}: {met}) |",
        f"| the same 30 s loop on the Rust core (criterion, closed_loop/core_30s_case2): t_core; cores / t_core | "
        f"{r['t_core_s'] * 1e3:.1f} ms; {r['core_limit_runs_per_s']:.1f} runs/s (the sweep: "
        f"{r['runs_per_s'] / r['core_limit_runs_per_s']:.2f} of it) |",
        f"| the machine's CPU in use during the sweep; of it, other processes' | {100 * r['machine_busy_share']:.0f} %; "
        f"{100 * r['others_cpu_share']:.1f} % (load average {r['load_before']:.2f} before) |",
        "",
        "Where the sweep's time goes beside the runs' own (per run unless said, CPU times from the workers'",
        "batches and this process):",
        "",
        "| what | value |",
        "|---|---|",
        f"| start-up: from the call to a worker's first batch beginning (cluster, FMUs shipped, engine), mean "
        f"over workers | {r['start_up_s']:.2f} s |",
        f"| a worker process's CPU per run; of it, in the task's thread (the run: reset, set-up, doStep, monitor); "
        f"the FMU's doStep alone | {r['cpu_per_run_s'] * 1e3:.1f} ms; {r['task_cpu_per_run_s'] * 1e3:.1f} ms; "
        f"{r['t_fmu_cpu_s'] * 1e3:.1f} ms |",
        f"| the client's and scheduler's CPU (this process) per run | {r['client_cpu_per_run_s'] * 1e3:.2f} ms |",
        f"| a worker's wall time per run inside its batches | {r['task_wall_per_run_s'] * 1e3:.1f} ms |",
        f"| at the end: a worker idle after its last batch, mean; the sweep's close after the last batch | "
        f"{r['end_idle_s']:.2f} s; {r['after_last_batch_s']:.2f} s |",
        f"| the ratio these CPU times and the start-up and end give where nothing else runs: N t_fmu,CPU / cores "
        f"against start-up + N (worker + client CPU per run) / cores + end | {r['idle_machine_ratio']:.2f} |",
        "",
        "One run of case 2 on each path, one thread (median):",
        "",
        "| path | per run | runs/s per core |",
        "|---|---|---|",
    ]
    for name, s in r["per_path_s"].items():
        lines.append(f"| {name} | {s * 1e3:.1f} ms | {1 / s:.1f} |")
    lines += [
        "",
        f"Memory per worker (resident, MB) over its share of the {r['runs']} runs, after its first batch and then "
        "after each tenth of its runs: "
        + "; ".join(
            f"{m['runs']} runs: {m['first_mb']:.1f} | " + " ".join(f"{x:.1f}" for x in m["tenths_mb"]) for m in mem
        )
        + f". From the first tenth to the end: at most {growth:+.2f} MB ({growth * 2**20 / max(m['runs'] for m in mem):.0f} bytes a run,"
        f" {growth * 2**20 * r['batch'] / max(m['runs'] for m in mem) / 1024:.1f} KB a batch). The instance itself does not grow: "
        f"one reused closed-loop instance in this process, {r['engine_memory_mb'][0]:.2f} MB before and "
        f"{r['engine_memory_mb'][1]:.2f} MB after 10 000 runs of 1 s. What grows is Dask's bookkeeping of each task "
        "(its bounded logs), by the task, not by the run: batches keep it small.",
        "",
    ]
    return "\n".join(lines)


def write_section(text: str, results_md: Path = ROOT / "bench" / "RESULTS.md"):
    """Replaces (or appends) the Sweeps section of RESULTS.md."""
    old = results_md.read_text() if results_md.exists() else "# Benchmarks\n"
    head = "## Sweeps"
    if head in old:
        before, rest = old.split(head, 1)
        after = rest.split("\n## ", 1)
        tail = ("\n## " + after[1]) if len(after) > 1 else ""
        new = before + text + tail
    else:
        new = old.rstrip("\n") + "\n\n" + text
    results_md.write_text(new)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--runs", type=int, default=10_000)
    p.add_argument(
        "--no-criterion",
        action="store_true",
        help="read criterion's last closed_loop/core_30s_case2 instead of running it",
    )
    p.add_argument("--write", action="store_true", help="update the Sweeps section of bench/RESULTS.md")
    p.add_argument("--json", type=Path, help="also write the results here")
    p.add_argument(
        "--no-wait", action="store_true", help="do not wait (up to 10 min) for a load average below 0.5 first"
    )
    a = p.parse_args()
    r = measure(a.runs, not a.no_criterion, quiet=not a.no_wait)
    text = section(r)
    print(text)
    if a.write:
        write_section(text)
    if a.json:
        a.json.write_text(json.dumps(r))
    print(json.dumps(r))


if __name__ == "__main__":
    main()
