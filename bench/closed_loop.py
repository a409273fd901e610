"""Times the paper's 30 s closed loop (case 2, proposed law, h = 1 ms) through fmpy with our FMUs,
the same master loop over two do-nothing PassThrough FMUs (fmpy's own overhead), libcosim with
our FMUs, and the same math as a plain Python script. Prints a JSON line of medians (seconds)."""

from __future__ import annotations

import json
import statistics
import sys
import time

# bench/ is the script's own folder, first on its path: plain_python is its neighbour.
import plain_python
from ftc import libcosim, master, paths

PASS_THROUGH = paths.fmu_dir() / "bench" / "PassThrough.fmu"
H, STOP = 1e-3, 30.0


def median_time(run, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        run()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def pass_through_loop():
    """master.run_loop over two PassThrough instances, reading 8 and 12 outputs like the arm loop."""
    ctrl, plant = master.Slave(PASS_THROUGH, "controller"), master.Slave(PASS_THROUGH, "plant")
    for s in (ctrl, plant):
        s.initialise(stop_time=STOP)
    u = ["u[1]", "u[2]"]
    master.run_loop(
        ctrl,
        plant,
        plant.vrs([f"y[{i}]" for i in range(1, 9)]),
        ctrl.vrs(u),
        ctrl.vrs([f"y[{i}]" for i in range(1, 13)]),
        plant.vrs(u),
        H,
        int(round(STOP / H)),
    )
    ctrl.free()
    plant.free()


def main(repeats: int = 5):
    results = {
        "fmpy_ours": median_time(
            lambda: master.closed_loop(law="Proposed", fault="abrupt", h=H, stop_time=STOP), repeats
        ),
        "fmpy_pass_through": median_time(pass_through_loop, repeats),
        "libcosim_ours": median_time(lambda: libcosim.closed_loop(h=H, stop_time=STOP), repeats),
        "plain_python": median_time(lambda: plain_python.closed_loop(h=H, stop_time=STOP), max(1, repeats // 2)),
    }
    print(json.dumps(results))


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 5)
