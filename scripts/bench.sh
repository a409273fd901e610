#!/usr/bin/env bash
# Benchmarks: criterion (core steps against FMU cycles, the 30 s loop on the core), the
# integrator study, memory, and the 30 s run through fmpy, libcosim and plain Python.
# Writes bench/RESULTS.md. Takes about five minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
cargo run --release --bin package
cargo bench --bench steps
out=$(mktemp -d)
cargo run --release --example integrator_study > "$out/study.md"
cargo test --release --test allocations -- --nocapture > "$out/memory.txt" 2>&1
.venv/bin/python bench/closed_loop.py 5 2>/dev/null | tail -1 > "$out/loop.json"
.venv/bin/python bench/report.py --study "$out/study.md" --memory "$out/memory.txt" --loop "$out/loop.json"
