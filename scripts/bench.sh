#!/usr/bin/env bash
# Benchmarks: criterion (core steps against FMU cycles, the 30 s loop on the core), the
# integrator study, memory, the 30 s run through fmpy, libcosim and plain Python, and the
# throughput of a 10 000-run sweep on Dask against cores / (the 30 s loop on the core).
# Writes bench/RESULTS.md. Takes about eight minutes; run it on an otherwise idle machine.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
cargo run --release --bin package
cargo bench --bench steps
out=$(mktemp -d)
cargo run --release --example integrator_study > "$out/study.md"
cargo test --release --test allocations -- --nocapture > "$out/memory.txt" 2>&1
.venv/bin/python bench/closed_loop.py 5 2>/dev/null | tail -1 > "$out/loop.json"
# The sweep's limit is criterion's closed_loop/core_30s_case2 of the `cargo bench` above.
.venv/bin/python bench/sweep.py --no-criterion --json "$out/sweep.json" > "$out/sweep.log" 2>&1
.venv/bin/python bench/report.py --study "$out/study.md" --memory "$out/memory.txt" --loop "$out/loop.json" --sweep "$out/sweep.json"
