#!/usr/bin/env bash
# Every test, the full tier: the Rust unit and integration tests with the slow ones (valgrind,
# the million-step memory loop, large proptest counts; plain `cargo test` is the fast tier), then
# the packaged FMUs through fmpy, fmutool and libcosim (pytest, the `slow` ones included), with
# the robot FMUs of example-robot-data's UR5 and Panda and of the small prismatic test URDF
# packaged beside the paper's.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
# One full build, not an edit loop: incremental caches would only double the target folder.
export CARGO_INCREMENTAL="${CARGO_INCREMENTAL:-0}"
cargo test --features slow-tests
cargo run --release --bin package
robots=.venv/lib/python3.11/site-packages/cmeel.prefix/share/example-robot-data/robots
cargo run --release --quiet --bin package -- --urdf "$robots/ur_description/urdf/ur5_robot.urdf" --name UR5
cargo run --release --quiet --bin package -- --urdf "$robots/panda_description/urdf/panda.urdf" --tip panda_link8 --name Panda
cargo run --release --quiet --bin package -- --urdf "$robots/xarm_description/urdf/xarm7.urdf" --name Xarm7
cargo run --release --quiet --bin package -- --urdf "$robots/z1_description/urdf/z1.urdf" --name Z1
cargo run --release --quiet --bin package -- --urdf tests/urdf/pitfalls/prismatic.urdf --name Prism
cargo run --release --quiet --bin package -- --urdf tests/urdf/friction_heavy_arm.urdf --name FrictionHeavy
# The chain tool the pinocchio comparisons run (no test builds anything: one missing fails with this command).
cargo build --release --quiet --example chain_dynamics
.venv/bin/python -m pytest tests/python -q
