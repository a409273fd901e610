#!/usr/bin/env bash
# A scenario sweep from a TOML spec (sweeps/*.toml) on Dask: a LocalCluster with one worker per
# core, or an existing cluster with --scheduler tcp://HOST:PORT. Writes results/sweeps/<name>/:
# runs.parquet/, summary.md and the plots. --resume runs only the missing runs; --help for more.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
[ -f target/fmu/ArmClosedLoop.fmu ] || cargo run --release --bin package
exec .venv/bin/python python/ftc_sweep.py "$@"
