#!/usr/bin/env bash
# The tuning study beyond the paper: noisy sensor and 16-bit encoder, every preset, with the
# proposed law and CTC-ESO, plus payload and delay rows, through the FMUs.
# Writes results/tuning.md and results/tuning.png (about two minutes).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
cargo run --release --bin package
.venv/bin/python python/tuning.py "$@"
