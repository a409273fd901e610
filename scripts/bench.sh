#!/usr/bin/env bash
# Benchmarks: criterion (core steps against FMU cycles, the 30 s loop on the core, the chain
# dynamics of UR5 and Panda), the controller FMU cycle beside plain C and a C peer FMU (time and
# callgrind instructions), pinocchio on the same URDFs, the integrator study, memory, the
# 30 s run through fmpy, libcosim and plain Python, and the throughput of a 10 000-run sweep on
# Dask against cores / (the 30 s loop on the core). Writes bench/RESULTS.md. Takes about ten
# minutes; run it on an otherwise idle machine.
#
#   bash scripts/bench.sh                   every part
#   bash scripts/bench.sh steps dynamics    only these parts (of steps, dynamics, importers, memory,
#                                           study, sweep); RESULTS.md keeps the other sections
set -euo pipefail
cd "$(dirname "$0")/.."
sections=("$@")
for s in "${sections[@]}"; do
  case "$s" in steps|dynamics|importers|memory|study|sweep) ;; *) echo "bench.sh: no part \"$s\"" >&2; exit 2 ;; esac
done
want() { [ ${#sections[@]} -eq 0 ] || [[ " ${sections[*]} " == *" $1 "* ]]; }
source scripts/setup.sh
out=$(mktemp -d)
report=()
if want steps || want importers || want sweep; then
  cargo run --release --bin package
fi
if want steps; then
  cargo bench --bench steps
  # The controller FMU cycle as users get it (target/fmu/ArmController.fmu, through dlopen and its
  # C ABI) beside the plain C step and a C peer FMU, timed and counted with callgrind in one process.
  .venv/bin/python bench/fmu_cycles.py --json "$out/cycles.json"
  robots=.venv/lib/python3.11/site-packages/cmeel.prefix/share/example-robot-data/robots
  cargo run --release --quiet --example robot_cycle -- "$robots/ur_description/urdf/ur5_robot.urdf" > "$out/robot.json"
  report+=(--cycles "$out/cycles.json" --robot "$out/robot.json")
elif want sweep; then
  # The sweep's limit is criterion's closed_loop/core_30s_case2.
  cargo bench --bench steps -- closed_loop/core_30s_case2
fi
if want dynamics; then
  cargo bench --bench dynamics
  .venv/bin/python bench/pinocchio_dynamics.py --json "$out/pinocchio.json"
  report+=(--pinocchio "$out/pinocchio.json")
fi
if want study; then
  cargo run --release --example integrator_study > "$out/study.md"
  report+=(--study "$out/study.md")
fi
if want memory; then
  cargo test --release --test abi -- --nocapture abi::allocations:: > "$out/memory.txt" 2>&1
  report+=(--memory "$out/memory.txt")
fi
if want importers; then
  .venv/bin/python bench/closed_loop.py 5 2>/dev/null | tail -1 > "$out/loop.json"
  report+=(--loop "$out/loop.json")
fi
if want sweep; then
  .venv/bin/python bench/sweep.py --no-criterion --json "$out/sweep.json" > "$out/sweep.log" 2>&1
  report+=(--sweep "$out/sweep.json")
fi
if [ ${#sections[@]} -gt 0 ]; then
  report+=(--update "$(IFS=,; echo "${sections[*]}")" --run "bash scripts/bench.sh ${sections[*]}")
fi
.venv/bin/python bench/report.py "${report[@]}"
