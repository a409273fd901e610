#!/usr/bin/env bash
# The tuning study beyond the paper: noisy sensor and 16-bit encoder, every preset, with the
# proposed law and CTC-ESO, plus payload and delay rows, as the sweep sweeps/tuning.toml
# (results/sweeps/tuning/), then results/tuning.md and results/tuning.png from its runs.
# Extra arguments go to the sweep (e.g. --scheduler tcp://HOST:PORT). About 15 s on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
cargo run --release --bin package
.venv/bin/python -m ftc.sweep sweeps/tuning.toml --overwrite "$@"
.venv/bin/python -m ftc.studies.tuning --sweep results/sweeps/tuning
