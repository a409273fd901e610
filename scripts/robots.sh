#!/usr/bin/env bash
# Every URDF of example-robot-data (69 files) through the release packager and the paper's
# controller: one row per file in results/robots_all.md (the chain: the file's arm on a torso,
# else the packager's defaults, else the first candidate tip where those are ambiguous; packaged
# or refused and why; fault-free RMSE under the proposed law and abrupt-fault RMSE under CTC and
# the proposed law, with the URDF's damping and the paper's gains). The header of the file says
# how; python/ftc/studies/survey.py (python -m ftc.studies.survey --results) does it, and appends
# its time to results/logs/robots_all.log (not committed: the table holds only what reproduces).
# A few minutes on two cores.
# PYTHON overrides the interpreter (default .venv/bin/python).
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-.venv/bin/python}
# The release packager and the venv as scripts/reproduce.sh leaves them (it builds the packager
# first); setup.sh and cargo only where one is missing.
if [ ! -x target/release/package ] || [ ! -x "$PYTHON" ]; then
    source scripts/setup.sh
    [ -x target/release/package ] || cargo build --release --bin package
fi
mkdir -p results
"$PYTHON" -m ftc.studies.survey --results --out results/robots_all.md
