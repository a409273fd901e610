"""The UR5 robot FMUs' cycle against their core steps: runs examples/robot_cycle.rs (the core's
controller and plant steps on the URDF's chain beside one FMU cycle each through the C ABI, in
process; median of 7 x 20 000) and prints its numbers and the ratios (target <= 1.5).

    python bench/robot_cycle.py
"""

import json
import subprocess
from pathlib import Path

from ftc.studies import robots

ROOT = Path(__file__).resolve().parents[1]


def main():
    urdf = robots.ARMS["ur5"].urdf_path
    out = subprocess.run(
        ["cargo", "run", "--release", "--quiet", "--example", "robot_cycle", "--", str(urdf)],
        cwd=ROOT,
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    r = json.loads(out.strip().splitlines()[-1])
    print(
        f"UR5 controller: core {r['controller_core_ns'] / 1e3:.2f} us, "
        f"FMU cycle {r['controller_fmu_ns'] / 1e3:.2f} us, "
        f"ratio {r['controller_ratio']:.2f} (q and reference in one fmi2SetReal; in two: "
        f"{r['controller_fmu_two_sets_ns'] / 1e3:.2f} us, ratio {r['controller_two_sets_ratio']:.2f})"
    )
    print(
        f"UR5 plant:      core {r['plant_core_ns'] / 1e3:.2f} us, FMU cycle {r['plant_fmu_ns'] / 1e3:.2f} us, "
        f"ratio {r['plant_ratio']:.2f}"
    )
    print(json.dumps(r))


if __name__ == "__main__":
    main()
