#!/usr/bin/env bash
# The MuJoCo engine's step against the same mj_step calls from C, in one run: benches/mujoco.rs
# compiles the UR5 (URDF) and robosuite's Panda (MJCF) with MuJoCo, saves each as MJB and times
# our Engine::step on it; bench/mujoco_step.c, built here against the mujoco-core wheel's headers
# and library, times mj_step on the same MJB with the same torques. The two alternate for ROUNDS
# rounds and each keeps its best time per step, so that a busy spell of the machine hits both;
# prints both and their ratio (target: at most 1.2). Best on an otherwise idle machine.
# Measured here (2 cores, load ~7 from other builds; 2000 steps, best of 30, 6 rounds): UR5
# 1801 ns against 1632 ns (1.10: the state saved for a refusal and the checks, ~170 ns a call),
# robosuite Panda 11094 ns against 11078 ns (1.00).
#
#   bash bench/mujoco.sh [STEPS] [REPEATS] [ROUNDS]     default 20000 steps, best of 5, 3 rounds
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
steps=${1:-20000}
repeats=${2:-5}
rounds=${3:-3}
wheel=.venv/lib/python3.11/site-packages/mujoco
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
library=$(ls "$wheel"/libmujoco.so.* | head -1)
gcc -O2 -I"$wheel/include" -o "$out/mujoco_step" bench/mujoco_step.c "$library" -Wl,-rpath,"$(cd "$wheel" && pwd)"
cargo bench --quiet --bench mujoco --no-run
field() { python3 -c 'import json, sys; v = json.loads(sys.argv[1])[sys.argv[2]]; print(" ".join(map(str, v)) if isinstance(v, list) else v)' "$1" "$2"; }
for round in $(seq "$rounds"); do
  cargo bench --quiet --bench mujoco -- "$out" "$steps" "$repeats" < /dev/null > "$out/rust.jsonl"
  while read -r line <&3; do
    arm=$(field "$line" arm)
    # shellcheck disable=SC2046
    c=$("$out/mujoco_step" "$(field "$line" mjb)" "$steps" "$repeats" $(field "$line" dofs) < /dev/null)
    echo "$arm $(field "$line" ns_per_step) $(field "$c" ns_per_step)" >> "$out/times"
  done 3< "$out/rust.jsonl"
done
python3 - "$out/times" "$steps" "$repeats" "$rounds" <<'PY'
import sys
best = {}
for line in open(sys.argv[1]):
    arm, rust, c = line.split()
    r, k = best.get(arm, (float("inf"), float("inf")))
    best[arm] = (min(r, float(rust)), min(k, float(c)))
print(f"{sys.argv[2]} steps, best of {sys.argv[3]} repeats in each of {sys.argv[4]} alternating rounds:")
for arm, (rust, c) in best.items():
    print(f"  {arm:6} Engine::step {rust:8.1f} ns   mj_step from C {c:8.1f} ns   ratio {rust / c:.3f}")
PY
