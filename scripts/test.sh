#!/usr/bin/env bash
# Every test, the full tier: the Rust unit and integration tests with the slow ones (valgrind,
# the million-step memory loop, large proptest counts; plain `cargo test` is the fast tier), then
# the packaged FMUs through fmpy, fmutool and libcosim (pytest, the `slow` ones included), with
# the robot FMUs of example-robot-data's UR5 and Panda and of the small prismatic test URDF
# packaged beside the paper's. Ends with where the time went: each phase (the builds apart from
# the runs), the slowest Rust test binaries and the slowest Python tests.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
# One full build, not an edit loop: incremental caches would only double the target folder.
export CARGO_INCREMENTAL="${CARGO_INCREMENTAL:-0}"
logs=$(mktemp -d)
phases=()
# phase NAME COMMAND...: runs COMMAND, output to the terminal and to $logs/NAME.log, and keeps its time.
phase() {
  local name=$1 start=$SECONDS
  shift
  "$@" 2>&1 | tee "$logs/$name.log"
  phases+=("$(printf '%6d s  %s' $((SECONDS - start)) "$name")")
}
summary() {
  echo
  echo "== where the time went (test.sh, ${SECONDS} s in all)"
  printf '%s\n' "${phases[@]}"
  if [ -f "$logs/rust-tests.log" ]; then
    echo "== slowest Rust test binaries"
    awk '/^ *(Running|Doc-tests) /{name=$0; sub(/^ *(Running|Doc-tests) /,"",name); sub(/ \(.*$/,"",name)} /^test result:/{for(i=1;i<=NF;i++) if($i=="in") {t=$(i+1); sub(/s$/,"",t); printf "%8.2f s  %s\n", t, name}}' \
      "$logs/rust-tests.log" | sort -rn | head -10
  fi
  if [ -f "$logs/pytest.log" ]; then
    echo "== slowest Python tests"
    sed -n '/slowest .* durations/,$p' "$logs/pytest.log" | grep -E '^[0-9.]+s ' | head -15
  fi
}
trap summary EXIT
phase rust-build cargo test --features slow-tests --no-run
phase rust-tests cargo test --features slow-tests
phase package-build cargo build --release --bin package
phase package cargo run --release --bin package
robots=.venv/lib/python3.11/site-packages/cmeel.prefix/share/example-robot-data/robots
package_robots() {
  cargo run --release --quiet --bin package -- --urdf "$robots/ur_description/urdf/ur5_robot.urdf" --name UR5
  cargo run --release --quiet --bin package -- --urdf "$robots/panda_description/urdf/panda.urdf" --tip panda_link8 --name Panda
  cargo run --release --quiet --bin package -- --urdf "$robots/xarm_description/urdf/xarm7.urdf" --name Xarm7
  cargo run --release --quiet --bin package -- --urdf "$robots/z1_description/urdf/z1.urdf" --name Z1
  cargo run --release --quiet --bin package -- --urdf tests/urdf/pitfalls/prismatic.urdf --name Prism
}
phase robots package_robots
# The chain tool the pinocchio comparisons run (no test builds anything: one missing fails with this command).
phase chain-tool-build cargo build --release --quiet --example chain_dynamics
phase pytest .venv/bin/python -m pytest tests/python -q --durations=15
