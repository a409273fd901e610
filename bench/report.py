"""Writes bench/RESULTS.md from one run: criterion's medians (target/criterion), the integrator
study (stdin of --study), the memory test's report, bench/closed_loop.py's timings,
bench/pinocchio_dynamics.py's timings and bench/sweep.py's sweep throughput.

    report.py --study S --memory M --loop L --pinocchio P [--sweep W]   every section, from this run
    report.py --update steps,dynamics --pinocchio P                     these sections; the others
                                                                        are kept from RESULTS.md

Each section says when, on what machine and by which run it was measured, so that a partial
update never passes older numbers off as new ones."""

from __future__ import annotations

import argparse
import datetime
import json
import platform
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CRITERION = ROOT / "target" / "criterion"
RESULTS = ROOT / "bench" / "RESULTS.md"

# Section key -> its heading, in the order of the file.
HEADINGS = {
    "steps": "## Steps: the core against the FMU through its C ABI (criterion medians)",
    "dynamics": "## Dynamics against pinocchio (criterion medians; pinocchio from Python, its call cost subtracted)",
    "importers": "## The paper's 30 s run through importers (medians, seconds)",
    "memory": "## Memory",
    "study": "## The plant's default accuracy (examples/integrator_study.rs)",
    "sweep": "## Sweeps: thousands of closed-loop runs on Dask (bench/sweep.py)",
}
CONTROLLER_TARGET, PLANT_TARGET, DYNAMICS_TARGET, ROBOT_CONTROLLER_TARGET = 1.3, 1.2, 1.5, 1.2
# Our controller FMU cycle against the C peer's (bench/peer_fmu/peer.c): no slower.
PEER_TARGET = 1.0


def median_ns(group: str, name: str) -> float:
    est = json.loads((CRITERION / group / name / "new" / "estimates.json").read_text())
    return est["median"]["point_estimate"]


def machine() -> str:
    cpu = next(
        (
            line.split(":", 1)[1].strip()
            for line in Path("/proc/cpuinfo").read_text().splitlines()
            if line.startswith("model name")
        ),
        platform.processor() or "unknown CPU",
    )
    rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
    return (
        f"{cpu}, {subprocess.run(['nproc'], capture_output=True, text=True).stdout.strip()} cores, "
        f"{platform.system()} {platform.release()}, {rustc}, Python {platform.python_version()}"
    )


def last_json(path: Path) -> dict:
    """The JSON object on the last line a benchmark printed."""
    return json.loads(path.read_text().strip().splitlines()[-1])


def thousands(n: int) -> str:
    """20000 as 20 000."""
    return f"{n:,}".replace(",", " ")


def verdict(ok: bool) -> str:
    return "met" if ok else "**missed**"


def steps_section(measured: str, cycles: dict, robot: dict) -> list[str]:
    c_core, c_plain, c_fmu = (median_ns("controller", n) for n in ("core_step", "plain_step", "fmu_cycle"))
    p_core, p_fmu = median_ns("plant", "core_step"), median_ns("plant", "fmu_cycle")
    l1, l2 = median_ns("closed_loop", "core_30s_case1"), median_ns("closed_loop", "core_30s_case2")
    plain_c, peer, ours = cycles["plain_c_ns"], cycles["peer_ns"], cycles["ours_ns"]
    c_ratio, peer_ratio, p_ratio = ours / plain_c, ours / peer, p_fmu / p_core
    r_ratio, rp_ratio = robot["controller_ratio"], robot["plant_ratio"]
    count = {k: v["per_cycle"] for k, v in cycles["instructions"].items()}
    lines = [
        measured,
        "",
        "The controller's cycle three ways in one process, by one loop (bench/peer_fmu/cycles.c, medians of",
        f"{cycles['repeats']} interleaved repeats of {thousands(cycles['steps_per_repeat'])} cycles; bench/fmu_cycles.py): the",
        "plain C step, a C peer FMU with a",
        "plain Reference-FMUs-style FMI 2.0 layer (bench/peer_fmu/peer.c: one instance struct, a state mask,",
        "a switch over value references, outputs computed on the first read), and the packaged",
        "ArmController FMU; both FMUs are loaded with dlopen and cycled through their C ABI (`fmi2SetReal` q,",
        f"`fmi2GetReal` tau, `fmi2DoStep`). The three give the same torques bit for bit ({cycles['checked_samples']}",
        "samples, checked before timing).",
        "",
        "| what | median | ratio | target |",
        "|---|---|---|---|",
        f"| controller step in plain C (bench/peer_fmu/controller_math.h, gcc -O2) | {plain_c:.0f} ns | 1 | |",
        f"| C peer FMU cycle (bench/peer_fmu/peer.c, gcc -O2) | {peer:.0f} ns | {peer / plain_c:.2f} | |",
        f"| our controller FMU cycle (target/fmu/ArmController.fmu) | {ours:.0f} ns | {c_ratio:.2f} | "
        f"≤ {CONTROLLER_TARGET} × C: {verdict(c_ratio <= CONTROLLER_TARGET)}; ours / peer = {peer_ratio:.2f}, "
        f"≤ {PEER_TARGET}: {verdict(peer_ratio <= PEER_TARGET)} |",
        "",
        "Instructions per cycle (callgrind, `--toggle-collect` on the loop of "
        f"{thousands(cycles['counted_cycles'])} cycles after 16 of warm-up; deterministic, unlike the times on a shared machine):",
        "",
        "| what | instructions per cycle | ratio |",
        "|---|---|---|",
        f"| plain C step | {count['plain']:.0f} | 1 |",
        f"| C peer FMU cycle | {count['peer']:.0f} | {count['peer'] / count['plain']:.2f} |",
        f"| our controller FMU cycle | {count['ours']:.0f} | {count['ours'] / count['plain']:.2f} "
        f"(ours / peer = {count['ours'] / count['peer']:.2f}) |",
        "",
        "Where our cycle's instructions go, by layer and by function (callgrind, exclusive, per cycle); the",
        f"plain C step's arithmetic is {count['plain']:.0f} instructions with its loop, the peer's FMI layer "
        f"{count['peer'] - count['plain']:.0f}:",
        "",
        "| layer | instructions per cycle |",
        "|---|---|",
    ]
    layers = sorted(cycles["instructions"]["ours"]["layers"].items(), key=lambda kv: -kv[1])
    lines += [f"| {layer} | {ir:.0f} |" for layer, ir in layers]
    lines += ["", "| function | instructions per cycle |", "|---|---|"]
    lines += [f"| `{f['function']}` | {f['per_cycle']:.0f} |" for f in cycles["instructions"]["ours"]["top"]]
    lines += [
        "",
        "Criterion medians (benches/steps.rs) of the same run: the core and the plant, and our FMU called",
        "from Rust (the rlib linked in, no dlopen):",
        "",
        "| what | median | ratio | target |",
        "|---|---|---|---|",
        f"| controller step written out by hand in Rust: scalars, no traits (`plain`) | {c_plain:.0f} ns | "
        f"{c_plain / plain_c:.2f} × C | |",
        f"| controller core step (law + one observer step, src/core) | {c_core:.0f} ns | {c_core / plain_c:.2f} × C | "
        f"core / plain Rust = {c_core / c_plain:.2f} |",
        f"| controller FMU cycle from Rust (`fmu_cycle`) | {c_fmu:.0f} ns | {c_fmu / plain_c:.2f} × C | |",
        f"| plant core step (1 ms, default accuracy) | {p_core / 1e3:.2f} µs | 1 | |",
        f"| plant FMU cycle (`fmi2SetReal` tau, `fmi2DoStep`, `fmi2GetReal` q, q̇) | {p_fmu / 1e3:.2f} µs | {p_ratio:.2f} | "
        f"≤ {PLANT_TARGET}: {verdict(p_ratio <= PLANT_TARGET)} |",
        f"| UR5 controller core step (law + one observer step on Chain<6>) | {robot['controller_core_ns'] / 1e3:.2f} µs | 1 | |",
        f"| UR5 controller FMU cycle (q and the reference in one `fmi2SetReal`, `fmi2GetReal` tau, `fmi2DoStep`) | "
        f"{robot['controller_fmu_ns'] / 1e3:.2f} µs | {r_ratio:.2f} | ≤ {ROBOT_CONTROLLER_TARGET}: "
        f"{verdict(r_ratio <= ROBOT_CONTROLLER_TARGET)} |",
        f"| UR5 plant core step (1 ms) | {robot['plant_core_ns'] / 1e3:.2f} µs | 1 | |",
        f"| UR5 plant FMU cycle | {robot['plant_fmu_ns'] / 1e3:.2f} µs | {rp_ratio:.2f} | ≤ {PLANT_TARGET}: "
        f"{verdict(rp_ratio <= PLANT_TARGET)} |",
        f"| paper's 30 s closed loop on the core, case 1 (proposed) | {l1 / 1e6:.1f} ms | | |",
        f"| paper's 30 s closed loop on the core, case 2 (proposed) | {l2 / 1e6:.1f} ms | | |",
        "",
        "The plain steps give the core's bits (benches/steps.rs checks 8192 samples before timing), so",
        "core / plain is the cost of the abstractions alone. All are bound by five libm calls (sine-cosine",
        "pairs of the reference's two phases and of q2, the cosines of q1 and q1 + q2) and by the 2×2",
        "Cholesky solve the paper's bit-exact runs keep. The UR5 rows are examples/robot_cycle.rs (medians",
        "of 7 × 20 000, in process), run in the same `bench.sh`.",
        "",
    ]
    return lines


ALGORITHMS = {
    "crba": ("M(q): CRBA", "crba"),
    "rnea_bias": ("bias C(q, q̇)q̇ + G(q): RNEA", "nonLinearEffects"),
    "forward": ("forward dynamics q̈", "aba"),
}
ROBOTS = {"ur5": "UR5 (6 joints)", "panda": "Panda (7 joints, to panda_link8)"}


def dynamics_section(measured: str, pin: dict) -> list[str]:
    overhead = ", ".join(f"{ALGORITHMS[a][1]} {ns:.0f} ns" for a, ns in pin["overhead_ns"].items())
    lines = [
        measured,
        "",
        "Ours: `Chain<N>` (src/core/chain.rs, from the URDF by src/urdf.rs), criterion medians over 1024 random",
        "states (benches/dynamics.rs); forward dynamics is CRBA and RNEA on one set of joint transforms and",
        f"a Cholesky solve. Pinocchio {pin['pinocchio']} (bench/pinocchio_dynamics.py): the median time per call of a",
        "Python loop over 1024 states of the same kind, minus the same loop calling the same function on a",
        f"model of one revolute joint, which is the loop, the binding and the conversions ({overhead}).",
        "",
        f"| robot | what | ours | pinocchio, net | pinocchio in Python | ours / pinocchio | target ≤ {DYNAMICS_TARGET} |",
        "|---|---|---|---|---|---|---|",
    ]
    missed = []
    for robot, robot_name in ROBOTS.items():
        for algorithm, (what, function) in ALGORITHMS.items():
            key = f"{robot}_{algorithm}"
            ours, net, raw = median_ns("dynamics", key), pin["net_ns"][key], pin["raw_ns"][key]
            ratio = ours / net
            if ratio > DYNAMICS_TARGET:
                missed.append(f"{robot_name} {what}")
            lines.append(
                f"| {robot_name} | {what} (`{function}`) | {ours:.0f} ns | {net:.0f} ns | {raw:.0f} ns | {ratio:.2f} | {verdict(ratio <= DYNAMICS_TARGET)} |"
            )
    lines += [
        "",
        "The subtraction is an estimate: whatever of pinocchio's Python path grows with the model stays in its",
        "net time, and its one-joint work is subtracted too. The ratios compare numbers of one run.",
        "",
    ]
    if missed:
        lines += [f"Missed: {'; '.join(missed)}.", ""]
    return lines


def importers_section(measured: str, loop: dict) -> list[str]:
    fmpy_ratio = loop["fmpy_ours"] / loop["fmpy_pass_through"]
    return [
        measured,
        "",
        "| master | time | ratio |",
        "|---|---|---|",
        f"| fmpy master loop (python/ftc/master.py) over two PassThrough FMUs: the master's own cost | {loop['fmpy_pass_through']:.2f} | 1 |",
        f"| the same loop over ArmController + ArmPlant | {loop['fmpy_ours']:.2f} | {fmpy_ratio:.2f} (target ≤ 1.15: {verdict(fmpy_ratio <= 1.15)}) |",
        f"| the same math as a plain Python script (bench/plain_python.py) | {loop['plain_python']:.2f} | {loop['plain_python'] / loop['fmpy_ours']:.1f}× slower than our FMUs in fmpy |",
        f"| libcosim (libcosimpy) over ArmController + ArmPlant, no Python in the loop | {loop['libcosim_ours']:.2f} | {loop['libcosim_ours'] / loop['fmpy_ours']:.2f} of fmpy's time |",
        "",
        "The libcosim run is the fault-free proposed loop (libcosim drops Enumeration variables), and",
        "its time is libcosim's own per-step work (observers, variable transfer), not the FMUs'.",
        "",
    ]


def memory_section(measured: str, memory_report: str) -> list[str]:
    memory = next(line for line in memory_report.splitlines() if line.startswith("heap per instance pair"))
    return [
        measured,
        "",
        f"- {memory} (tests/allocations.rs).",
        "- No heap allocation in 10 000 cycles of fmi2GetReal/fmi2SetReal/fmi2DoStep of each FMU, and",
        "  the heap is byte-for-byte the same after a million steps: a test (tests/allocations.rs)",
        "  asserts both.",
        "",
    ]


def study_section(measured: str, study: str) -> list[str]:
    return [
        measured,
        "",
        "Case 2, proposed law, 30 s closed loop on the core; error of q against an 800-substep RK4",
        "reference; the cost is the whole loop's per step.",
        "",
        study.strip(),
        "",
        "All settings stay far below the 1e-9 rad target, so the default is the cheapest: one RK4",
        "step per millisecond (`MAX_SUBSTEP` in src/models/plant.rs); longer communication steps are",
        "split into 1 ms substeps, and fault onsets always start a substep. The plant FMU also meets",
        "1e-9 rad against scipy's DOP853 at rtol 1e-12 (tests/python/test_plant_accuracy.py).",
        "",
    ]


def existing_sections(text: str) -> dict[str, str]:
    """The sections of a RESULTS.md by key, each from its heading to the next."""
    found = {}
    for chunk in ("\n" + text).split("\n## ")[1:]:
        heading = "## " + chunk.split("\n", 1)[0]
        key = next((k for k, h in HEADINGS.items() if heading.split(" (")[0] == h.split(" (")[0]), None)
        if key:
            found[key] = "## " + chunk.rstrip("\n") + "\n"
    return found


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--study", type=Path)
    p.add_argument("--memory", type=Path)
    p.add_argument("--loop", type=Path)
    p.add_argument("--pinocchio", type=Path, help="bench/pinocchio_dynamics.py's results (JSON)")
    p.add_argument("--sweep", type=Path, help="bench/sweep.py's results (JSON)")
    p.add_argument("--cycles", type=Path, help="bench/fmu_cycles.py's result (JSON)")
    p.add_argument("--robot", type=Path, help="examples/robot_cycle.rs's result (JSON)")
    p.add_argument(
        "--update", help="comma-separated sections to rewrite (" + ", ".join(HEADINGS) + "); the others are kept"
    )
    p.add_argument("--run", default="bash scripts/bench.sh", help="the command that measured, named in each section")
    a = p.parse_args()

    inputs = {"study": a.study, "memory": a.memory, "importers": a.loop, "dynamics": a.pinocchio, "sweep": a.sweep}
    inputs["steps"] = a.cycles and a.robot
    if a.update:
        chosen = [s.strip() for s in a.update.split(",")]
        unknown = [s for s in chosen if s not in HEADINGS]
        if unknown:
            p.error(f"unknown sections {unknown}; they are {list(HEADINGS)}")
    else:
        chosen = [k for k in HEADINGS if k != "sweep" or a.sweep]
    missing = [k for k in chosen if k in inputs and inputs[k] is None]
    if missing:
        p.error(
            "no input for "
            + ", ".join(missing)
            + " (--study, --memory, --loop, --pinocchio, --sweep, --cycles and --robot)"
        )

    measured = f"Measured {datetime.date.today().isoformat()} on {machine()}, in one run of `{a.run}`."
    build = {
        "steps": lambda: steps_section(measured, last_json(a.cycles), last_json(a.robot)),
        "dynamics": lambda: dynamics_section(measured, json.loads(a.pinocchio.read_text().strip().splitlines()[-1])),
        "importers": lambda: importers_section(measured, json.loads(a.loop.read_text().strip().splitlines()[-1])),
        "memory": lambda: memory_section(measured, a.memory.read_text()),
        "study": lambda: study_section(measured, a.study.read_text()),
    }
    sections = existing_sections(RESULTS.read_text()) if a.update and RESULTS.exists() else {}
    for key in chosen:
        if key == "sweep":
            import sweep as sweep_bench

            sections[key] = sweep_bench.section(json.loads(a.sweep.read_text()))
        else:
            sections[key] = "\n".join([HEADINGS[key], ""] + build[key]())
    lines = [
        "# Benchmarks",
        "",
        "Each section says when, on what machine and by which run it was measured. The machines are",
        "shared and noisy: read the ratios, which compare numbers of the same run.",
        "",
    ]
    text = "\n".join(lines) + "\n" + "".join(sections[k].rstrip("\n") + "\n\n" for k in HEADINGS if k in sections)
    RESULTS.write_text(text.rstrip("\n") + "\n")
    print(text)


if __name__ == "__main__":
    main()
