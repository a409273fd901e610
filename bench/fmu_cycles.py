"""The controller's cycle three ways in one process (bench/peer_fmu/cycles.c): the plain C step, a C
peer FMU with a plain Reference-FMUs-style FMI 2.0 layer (bench/peer_fmu/peer.c), and our packaged
ArmController FMU, both called through their C ABI (`fmi2SetReal` q, `fmi2GetReal` tau,
`fmi2DoStep`). Checks that the three give the same torques bit for bit, times them (medians of
interleaved repeats), and counts their instructions per cycle with callgrind, which a busy machine
does not disturb.

    .venv/bin/python bench/fmu_cycles.py [--fmu target/fmu/ArmController.fmu] [--json OUT]

Prints one JSON line last: the medians (ns), the ratios, and per kind the instructions per cycle
and, for our FMU, the functions that execute the most of them (exclusive)."""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PEER = ROOT / "bench" / "peer_fmu"
PEER_SPEC = "{lib},{{ftc-bench-peer-controller-1}},1,2,3,4"  # peer.c's GUID and value references
COUNTED = 20_000


def fmu_spec(fmu: Path, into: Path) -> str:
    """LIBRARY,GUID,VR_Q1,VR_Q2,VR_TAU1,VR_TAU2 of a packaged FMI 2.0 FMU, its library extracted into `into`."""
    with zipfile.ZipFile(fmu) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
        identifier = root.find("CoSimulation").get("modelIdentifier")
        library = into / f"{identifier}.so"
        library.write_bytes(z.read(f"binaries/linux64/{identifier}.so"))
    vr = {v.get("name"): v.get("valueReference") for v in root.iter("ScalarVariable")}
    return ",".join([str(library), root.get("guid")] + [vr[n] for n in ("q[1]", "q[2]", "tau[1]", "tau[2]")])


def build(into: Path) -> tuple[Path, Path]:
    peer, cycles = into / "peer_controller.so", into / "cycles"
    common = ["gcc", "-O2", "-Wall", "-Wextra", "-Werror", f"-I{PEER}"]
    subprocess.run(common + ["-shared", "-fPIC", "-fvisibility=hidden", "-o", peer, PEER / "peer.c", "-lm"], check=True)
    subprocess.run(common + ["-o", cycles, PEER / "cycles.c", "-ldl", "-lm"], check=True)
    return peer, cycles


def callgrind(cycles: Path, kind: str, peer: str, ours: str, into: Path) -> dict:
    """Instructions per cycle of `kind` (callgrind, only inside measured_cycles), and the top functions."""
    out = into / f"callgrind.{kind}"
    subprocess.run(
        [
            "valgrind",
            "--tool=callgrind",
            "--collect-atstart=no",
            "--toggle-collect=measured_cycles",
            f"--callgrind-out-file={out}",
            str(cycles),
            "count",
            kind,
            str(COUNTED),
            peer,
            ours,
        ],
        check=True,
        capture_output=True,
    )
    total = next(int(line.split()[1]) for line in out.read_text().splitlines() if line.startswith("totals:"))
    annotated = subprocess.run(
        ["callgrind_annotate", "--threshold=100", str(out)], check=True, capture_output=True, text=True
    ).stdout
    # Lines "  5,520,000 (32.07%)  file:function [object]"; a function inlined from two files
    # (libm's sincos) has a line for each.
    by_function: dict[str, int] = {}
    for line in annotated.splitlines():
        m = re.match(r"\s*([\d,]+)\s+\([^)]*\)\s+(.+?)\s*$", line)
        if m and ":" in m.group(2) and "PROGRAM TOTALS" not in line:
            name = m.group(2).split(":", 1)[1].split(" [")[0]
            by_function[name] = by_function.get(name, 0) + int(m.group(1).replace(",", ""))
    top = sorted(by_function.items(), key=lambda kv: -kv[1])[:12]
    layers: dict[str, float] = {}
    for function, ir in by_function.items():
        layer = layer_of(function)
        layers[layer] = layers.get(layer, 0.0) + ir / COUNTED
    return {
        "per_cycle": total / COUNTED,
        "top": [{"function": f, "per_cycle": ir / COUNTED} for f, ir in top],
        "layers": layers,
    }


# Our FMU's functions by where they live, for the sum per layer.
LAYERS = [
    ("libm: sin, cos", ("__sin", "__cos")),
    ("the core's arithmetic (src/core)", ("ftc_fmu::core::",)),
    ("the model's bookkeeping (src/models)", ("ftc_fmu::models::",)),
    ("the neutral layer (src/fmu)", ("ftc_fmu::fmu::", "<ftc_fmu::fmu::")),
    ("the FMI 2.0 shell (src/fmi2)", ("fmi2", "ftc_fmu::fmi2::")),
    ("the bench's loop (cycles.c)", ("measured_cycles",)),
]


def layer_of(function: str) -> str:
    for layer, prefixes in LAYERS:
        if any(function.startswith(p) or f"<{p}" in function[:40] for p in prefixes):
            return layer
    return "other: memcpy, thread-local lookups, iterator glue"


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fmu", type=Path, default=ROOT / "target" / "fmu" / "ArmController.fmu")
    p.add_argument("--json", type=Path, help="also write the results here")
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        into = Path(tmp)
        peer_lib, cycles = build(into)
        peer, ours = PEER_SPEC.format(lib=peer_lib), fmu_spec(a.fmu, into)
        timed = json.loads(
            subprocess.run([cycles, "time", peer, ours], check=True, capture_output=True, text=True).stdout
        )
        counts = {kind: callgrind(cycles, kind, peer, ours, into) for kind in ("plain", "peer", "ours")}
    r = {
        **timed,
        "counted_cycles": COUNTED,
        "ours_over_plain": timed["ours_ns"] / timed["plain_c_ns"],
        "ours_over_peer": timed["ours_ns"] / timed["peer_ns"],
        "peer_over_plain": timed["peer_ns"] / timed["plain_c_ns"],
        "instructions": counts,
    }
    line = json.dumps(r)
    if a.json:
        a.json.write_text(line + "\n")
    print(line)


if __name__ == "__main__":
    main()
