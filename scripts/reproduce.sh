#!/usr/bin/env bash
# The main job: build both FMUs and reproduce the paper's two cases with all three laws through
# them (fmpy), writing results/table2.md, one CSV per run and the figures.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
cargo run --release --bin package
.venv/bin/python python/reproduce.py "$@"
