"""Writes bench/RESULTS.md from one run: criterion's medians (target/criterion), the integrator
study (stdin of --study), the memory test's report, bench/closed_loop.py's timings and
bench/sweep.py's sweep throughput."""

from __future__ import annotations

import argparse
import datetime
import json
import platform
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CRITERION = ROOT / "target" / "criterion"


def median_ns(group: str, name: str) -> float:
    est = json.loads((CRITERION / group / name / "new" / "estimates.json").read_text())
    return est["median"]["point_estimate"]


def machine() -> str:
    cpu = next((line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                if line.startswith("model name")), platform.processor() or "unknown CPU")
    rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
    return f"{cpu}, {subprocess.run(['nproc'], capture_output=True, text=True).stdout.strip()} cores, " \
           f"{platform.system()} {platform.release()}, {rustc}, Python {platform.python_version()}"


def verdict(ok: bool) -> str:
    return "met" if ok else "**missed**"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--study", type=Path, required=True)
    p.add_argument("--memory", type=Path, required=True)
    p.add_argument("--loop", type=Path, required=True)
    p.add_argument("--sweep", type=Path, help="bench/sweep.py's results (JSON)")
    a = p.parse_args()

    c_core, c_fmu = median_ns("controller", "core_step"), median_ns("controller", "fmu_cycle")
    p_core, p_fmu = median_ns("plant", "core_step"), median_ns("plant", "fmu_cycle")
    l1, l2 = median_ns("closed_loop", "core_30s_case1"), median_ns("closed_loop", "core_30s_case2")
    loop = json.loads(a.loop.read_text().strip().splitlines()[-1])
    memory = next(line for line in a.memory.read_text().splitlines() if line.startswith("heap per instance pair"))
    c_ratio, p_ratio = c_fmu / c_core, p_fmu / p_core
    fmpy_ratio = loop["fmpy_ours"] / loop["fmpy_pass_through"]

    lines = [
        "# Benchmarks",
        "",
        f"Measured {datetime.date.today().isoformat()} on {machine()}, in one run of `bash scripts/bench.sh`.",
        "The machines are shared and noisy: read the ratios, which compare numbers of the same run.",
        "",
        "## Steps: the core against the FMU through its C ABI (criterion medians)",
        "",
        "| what | median | ratio | target |",
        "|---|---|---|---|",
        f"| controller core step (law + one observer step, plain Rust) | {c_core:.0f} ns | 1 | |",
        f"| controller FMU cycle (`fmi2SetReal` q, `fmi2GetReal` tau, `fmi2DoStep`) | {c_fmu:.0f} ns | {c_ratio:.2f} | ≤ 1.5: {verdict(c_ratio <= 1.5)} |",
        f"| plant core step (1 ms, default accuracy) | {p_core / 1e3:.2f} µs | 1 | |",
        f"| plant FMU cycle (`fmi2SetReal` tau, `fmi2DoStep`, `fmi2GetReal` q, q̇) | {p_fmu / 1e3:.2f} µs | {p_ratio:.2f} | ≤ 1.2: {verdict(p_ratio <= 1.2)} |",
        f"| paper's 30 s closed loop on the core, case 1 (proposed) | {l1 / 1e6:.1f} ms | | |",
        f"| paper's 30 s closed loop on the core, case 2 (proposed) | {l2 / 1e6:.1f} ms | | |",
        "",
    ]
    if c_ratio > 1.5:
        lines += [
            f"The controller target is missed by {c_ratio / 1.5:.2f}×. Its step is cheap (two 2×2 matrix",
            "evaluations and a few trigonometric functions), so the fixed cost of three FMI calls shows:",
            "each call checks the instance, the calling-sequence state and every value reference, and",
            "fmi2SetReal computes the outputs at once (tau feeds through from q) to refuse a q whose",
            "torque would overflow. The FMU still evaluates the model once per sample (the step reuses",
            "the command computed for the read); what remains is that bookkeeping, a few tens of ns.",
            "",
        ]
    lines += [
        "## The paper's 30 s run through importers (medians, seconds)",
        "",
        "| master | time | ratio |",
        "|---|---|---|",
        f"| fmpy master loop (python/ftc_master.py) over two PassThrough FMUs: the master's own cost | {loop['fmpy_pass_through']:.2f} | 1 |",
        f"| the same loop over ArmController + ArmPlant | {loop['fmpy_ours']:.2f} | {fmpy_ratio:.2f} (target ≤ 1.15: {verdict(fmpy_ratio <= 1.15)}) |",
        f"| the same math as a plain Python script (bench/plain_python.py) | {loop['plain_python']:.2f} | {loop['plain_python'] / loop['fmpy_ours']:.1f}× slower than our FMUs in fmpy |",
        f"| libcosim (libcosimpy) over ArmController + ArmPlant, no Python in the loop | {loop['libcosim_ours']:.2f} | {loop['libcosim_ours'] / loop['fmpy_ours']:.2f} of fmpy's time |",
        "",
        "The libcosim run is the fault-free proposed loop (libcosim drops Enumeration variables), and",
        "its time is libcosim's own per-step work (observers, variable transfer), not the FMUs'.",
        "",
        "## Memory",
        "",
        f"- {memory} (tests/allocations.rs).",
        "- No heap allocation in 10 000 cycles of fmi2GetReal/fmi2SetReal/fmi2DoStep of each FMU, and",
        "  the heap is byte-for-byte the same after a million steps: a test (tests/allocations.rs)",
        "  asserts both.",
        "",
        "## The plant's default accuracy (examples/integrator_study.rs)",
        "",
        "Case 2, proposed law, 30 s closed loop on the core; error of q against an 800-substep RK4",
        "reference; the cost is the whole loop's per step.",
        "",
        a.study.read_text().strip(),
        "",
        "All settings stay far below the 1e-9 rad target, so the default is the cheapest: one RK4",
        "step per millisecond (`MAX_SUBSTEP` in src/models/plant.rs); longer communication steps are",
        "split into 1 ms substeps, and fault onsets always start a substep. The plant FMU also meets",
        "1e-9 rad against scipy's DOP853 at rtol 1e-12 (tests/python/test_plant_accuracy.py).",
        "",
    ]
    if a.sweep:
        import sweep as sweep_bench
        lines.append(sweep_bench.section(json.loads(a.sweep.read_text())))
    (ROOT / "bench" / "RESULTS.md").write_text("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
