#!/usr/bin/env bash
# Every test: the Rust unit and integration tests, then the packaged FMUs through fmpy,
# fmutool and libcosim (pytest).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
cargo test --release
cargo run --release --bin package
.venv/bin/python -m pytest tests/python -q
