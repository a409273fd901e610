"""ArmController.fmu against a plant that is not ours: the pythonfmu PlanarArm of planar_arm.py.

    .venv/bin/python examples/foreign_plant/run.py [--stop-time 10] [--law 3]

Builds PlanarArm.fmu into a temporary folder (`pythonfmu build -f planar_arm.py -d <tmp>`), sets
the controller's nominal model (m1 ... g) to the plant's parameters as its model description
declares them, and runs ftc.master.simulate twice: with the controller's built-in reference (the
paper's trajectory, blended in from the arm's start over the first second by the controller's
ramp_time) and with an external reference computed here (a slow sinusoid within +-1 rad, starting
at rest at q = 0, where the arm starts). Prints the RMSE per joint after 1 s.
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
import tempfile
from pathlib import Path

from fmpy import read_model_description

from ftc import master, paths

HERE = Path(__file__).resolve().parent

PLANT_SCRIPT = HERE / "planar_arm.py"
# The controller's nominal model, named as in ArmController (and, here, as in the plant).
MODEL_PARAMETERS = ("m1", "m2", "l1", "l2", "r1", "r2", "I1", "I2", "g")
RMSE_FROM = 1.0  # s: the window of the RMSE starts here
# The built-in reference blends from the measured start into the paper's trajectory over this
# time (the controller's ramp_time), so that the arm need not start on the trajectory, and the
# RMSE measures tracking rather than the gains' response to an initial offset.
RAMP_TIME = 1.0  # s

# The external reference: q_i = a_i (1 - cos w_i t), within +-1 rad, at rest at q = 0 when t = 0.
AMPLITUDE = (0.5, -0.4)  # rad
OMEGA = (0.8, 1.1)  # rad/s


def external_reference(t: float):
    """(q_ref, qdot_ref, qddot_ref) at t: a slow sinusoid per joint."""
    return (
        [a * (1.0 - math.cos(w * t)) for a, w in zip(AMPLITUDE, OMEGA)],
        [a * w * math.sin(w * t) for a, w in zip(AMPLITUDE, OMEGA)],
        [a * w * w * math.cos(w * t) for a, w in zip(AMPLITUDE, OMEGA)],
    )


def build_plant(dest: Path | str) -> Path:
    """pythonfmu build -f planar_arm.py -d dest; returns the FMU's path."""
    dest = Path(dest)
    out = subprocess.run(
        [sys.executable, "-m", "pythonfmu", "build", "-f", str(PLANT_SCRIPT), "-d", str(dest)],
        capture_output=True,
        text=True,
    )
    if out.returncode != 0:
        raise RuntimeError(f"pythonfmu build failed ({out.returncode}):\n{out.stdout}{out.stderr}")
    return dest / "PlanarArm.fmu"


def nominal_model(plant_fmu: Path | str) -> dict:
    """The plant's m1 ... g as the start values of its model description: what a user of a
    third-party FMU can read without its source."""
    starts = {v.name: v.start for v in read_model_description(str(plant_fmu)).modelVariables}
    return {name: float(starts[name]) for name in MODEL_PARAMETERS}


def run(
    plant_fmu: Path | str,
    reference=None,
    *,
    stop_time: float = 10.0,
    law: int = 3,
    controller_values: dict | None = None,
    plant_values: dict | None = None,
    **simulate_args,
) -> master.Run:
    """The closed loop with the controller's nominal model set to the plant's: the built-in
    reference (None; blended in over RAMP_TIME) or an external callable t -> (q, qdot, qddot)."""
    ramp = {"ramp_time": RAMP_TIME} if reference is None else {}
    return master.simulate(
        paths.fmu("Arm", "controller"),
        plant_fmu,
        stop_time=stop_time,
        controller_values={**nominal_model(plant_fmu), **ramp, "law": law, **(controller_values or {})},
        plant_values=plant_values,
        reference=reference,
        **simulate_args,
    )


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--stop-time", type=float, default=10.0)
    parser.add_argument("--law", type=int, default=3, choices=[1, 2, 3], help="CTC 1, CTC_ESO 2, Proposed 3")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="foreign_plant_") as tmp:
        plant = build_plant(tmp)
        print(f"plant {plant.name}, controller nominal model {nominal_model(plant)}")
        for label, reference in (("built-in reference", None), ("external reference", external_reference)):
            r = run(plant, reference, stop_time=args.stop_time, law=args.law)
            rmse = r.tracking_rmse(RMSE_FROM)
            print(
                f"{label:19s} law {args.law}: RMSE over [{RMSE_FROM:g}, {args.stop_time:g}] s: "
                + ", ".join(f"joint {i} {x:.3e} rad" for i, x in enumerate(rmse, 1))
            )


if __name__ == "__main__":
    main()
