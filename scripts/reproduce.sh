#!/usr/bin/env bash
# The main job: build both FMUs and reproduce the paper's two cases with all three laws through
# them (fmpy), writing results/table2.md, one CSV per run and the figures; then the same
# controller on two real arms (ftc.studies.robots: UR5 and Panda robot FMUs, results/robots.md and
# results/robot_ur5.png, results/robot_panda.png); and every URDF of example-robot-data through
# the packager and the controller, one row per file (scripts/robots.sh, results/robots_all.md).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
cargo run --release --bin package
.venv/bin/python -m ftc.studies.reproduce "$@"
.venv/bin/python -m ftc.studies.robots --package
bash scripts/robots.sh
