"""Sweeps of a robot (issue 17, item 6): a spec's `robot = "NAME"` runs target/fmu/NAMEClosedLoop.fmu
or NAMEController.fmu + NAMEPlant.fmu, with the FMUs' joint count in every per-joint place.
sweeps/ur5.toml checks and counts; UR5 runs on one worker process (no cluster) through both paths
give finite rmse[1..6], and the closed loop equals the two-FMU loop to rounding (the fault-free
and the faulty run, every metric at rel 1e-9); the reference inputs a run sets do not outlive it
on a reused instance; a missing robot or a name the packager would not give is refused at the key
`robot` with the packaging command; a small UR5 sweep on a LocalCluster writes rows, summary.md
and joints.png (slow)."""

from __future__ import annotations

import math
import subprocess
import sys

import pyarrow.parquet as pq
import pytest

import packaged
from ftc.sweep import worker
from ftc.sweep.metrics import PER_JOINT, metric_columns
from ftc.sweep.runs import fault_onset
from ftc.sweep.spec import load_spec
from ftc.sweep.variables import catalogue

ROOT = packaged.CHECKOUT
SWEEP = [sys.executable, "-m", "ftc.sweep"]
UR5 = packaged.FMU_DIR / "UR5ClosedLoop.fmu"
PACKAGE = "cargo run --release --bin package -- --urdf FILE --name"

pytestmark = pytest.mark.skipif(
    not all((packaged.FMU_DIR / f"UR5{r}.fmu").is_file() for r in ("ClosedLoop", "Controller", "Plant")),
    reason="the UR5's FMUs are not packaged in target/fmu",
)

# The UR5 off its set point (a step on joints 2 and 3) with a payload it does not know, no fault;
# and the same with an abrupt fault on joint 2 at 0.8 s. Each through both paths.
SMALL = """
name = "ur5-small"
robot = "UR5"
stop_time = 2.0
[monitor]
start = 0.5
[fixed]
"controller.q_ref[2]" = -1.2
"controller.q_ref[3]" = 1.2
"plant.q0[2]" = -1.15
"plant.q0[3]" = 1.2
"plant.payload.mass" = 0.3
[grid]
"controller.law" = ["CTC", "CTC_ESO", "Proposed"]
"plant.fault" = ["none", "abrupt"]
"plant.abrupt.theta[2]" = [-8.0]
"plant.abrupt.Tf[2]" = [0.8]
[[scenario]]
name = "closed loop"
[[scenario]]
name = "two FMUs"
fmu = "two_fmus"
"""


def spec_file(tmp_path, text, name="spec.toml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def refused(tmp_path, text: str) -> str:
    """`--check` of the spec: exit status 2, one line on stderr; returns `KEY: why`."""
    path = spec_file(tmp_path, text)
    r = subprocess.run([*SWEEP, str(path), "--check"], capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert r.returncode == 2, r.stdout + r.stderr
    assert r.stdout == "" and r.stderr.count("\n") == 1, r.stderr
    prefix = f"error: {path}: "
    assert r.stderr.startswith(prefix), r.stderr
    return r.stderr[len(prefix) :].rstrip("\n")


def run_here(spec) -> dict:
    """Every run of the spec on this process's engines (worker.run_one, as a Dask worker runs them):
    (scenario, law, fault) -> the worker's row."""
    paths = {role: str(p) for role, p in spec.fmus.items()}
    rows = {}
    for r in spec.runs:
        row = worker.run_one(r.payload(catalogue(r.fmu, spec.fmus), spec.monitor), paths)
        rows[(r.scenario, r.settings["controller.law"], r.settings.get("plant.fault", 0))] = row
    return rows


# ------------------------------------------------------------------------------------------------
# sweeps/ur5.toml
# ------------------------------------------------------------------------------------------------


def test_the_ur5_spec_checks_and_expands_its_30_runs():
    r = subprocess.run([*SWEEP, str(ROOT / "sweeps" / "ur5.toml"), "--check"], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.startswith(f"{ROOT / 'sweeps' / 'ur5.toml'}: 30 runs in 1 scenario(s)\n"), r.stdout
    spec = load_spec(ROOT / "sweeps" / "ur5.toml")
    assert (spec.robot, spec.joints, spec.count, len(spec.runs)) == ("UR5", 6, 30, 30)
    assert spec.fmus["closed_loop"] == UR5
    assert len({r.run_id for r in spec.runs}) == 30
    assert {r.fmu for r in spec.runs} == {"closed_loop"} and {r.metrics for r in spec.runs} == {"fmu"}
    # The fault onset is the drawn shoulder onset: the other joints keep Tf = 10 s, after the run.
    for r in spec.runs:
        assert r.fault_onset == r.settings["plant.abrupt.Tf[2]"] < spec.scenarios[0].stop_time
    assert set(spec.varied) == {"controller.law", "plant.abrupt.Tf[2]", "plant.abrupt.theta[2]", "plant.payload.mass"}


# ------------------------------------------------------------------------------------------------
# The UR5 through both paths, on this process (what a Dask worker does)
# ------------------------------------------------------------------------------------------------


def test_the_ur5_closed_loop_equals_its_two_fmu_loop_in_every_metric_of_every_joint(tmp_path):
    spec = load_spec(spec_file(tmp_path, SMALL))
    assert spec.joints == 6 and len(spec.runs) == 12
    rows = run_here(spec)
    for law in packaged.LAWS.values():
        for fault in (0, 2):
            closed, two = rows[("closed loop", law, fault)], rows[("two FMUs", law, fault)]
            assert closed["status"] == two["status"] == "OK", (closed, two)
            assert all(math.isfinite(closed[f"rmse[{j}]"]) for j in range(1, 7)) and "rmse[7]" not in closed
            assert set(closed) >= set(metric_columns(6)) and closed["diverged"] is two["diverged"] is False
            # The closed loop's monitor (6 x 5 outputs) against the metrics of the two-FMU samples.
            for c in metric_columns(6):
                if c != "diverged":
                    assert math.isclose(closed[c], two[c], rel_tol=1e-9, abs_tol=1e-15), (law, fault, c)
            assert closed["rmse[2]"] > 1e-5, "the step and the payload move the shoulder"
    # The fault shows on the joint it hits.
    for law in packaged.LAWS.values():
        assert rows[("closed loop", law, 2)]["rmse[2]"] != pytest.approx(rows[("closed loop", law, 0)]["rmse[2]"], 0.01)
    # Recovery counts from the fault's onset at 0.8 s: CTC never gets back under 1 mrad.
    assert rows[("closed loop", 1, 2)]["recovery_time"] == pytest.approx(2.0 - 0.8)


def test_reference_inputs_set_by_one_run_do_not_outlive_it_on_the_reused_instance(tmp_path):
    head = 'robot = "UR5"\nstop_time = 1.0\n[monitor]\nstart = 0.2\n[fixed]\n"controller.law" = "CTC_ESO"\n'
    moved = """[[scenario]]
name = "set"
fixed = { "controller.q_ref[2]" = -0.1, "controller.qdot_ref[3]" = 0.05, "plant.payload.mass" = 0.2 }
"""
    plain = '[[scenario]]\nname = "plain"\nfixed = { "plant.payload.mass" = 0.2 }\n'
    stepped = load_spec(spec_file(tmp_path, head + moved + plain, "a.toml"))
    plain_first = load_spec(spec_file(tmp_path, head + plain + moved, "b.toml"))
    assert [r.scenario for r in stepped.runs] == ["set", "plain"]
    after = run_here(stepped)
    worker._drop_engine("closed_loop", (str(UR5),))  # a new instance: as on a fresh worker
    before = run_here(plain_first)
    assert after[("set", 2, 0)]["rmse[2]"] > 1e-3, "the set point moved"
    for c in metric_columns(6):
        assert after[("plain", 2, 0)][c] == before[("plain", 2, 0)][c], c
        assert after[("set", 2, 0)][c] == before[("set", 2, 0)][c], c


# ------------------------------------------------------------------------------------------------
# The spec's robot: which FMUs, which joints, refusals
# ------------------------------------------------------------------------------------------------


def test_a_missing_robot_is_refused_at_its_key_with_the_packaging_command(tmp_path):
    why = refused(tmp_path, 'robot = "Nope"\n[grid]\n"controller.law" = ["CTC", "Proposed"]\n')
    assert why.startswith(f"robot: {packaged.FMU_DIR / 'NopeClosedLoop.fmu'} is missing"), why
    assert f"`{PACKAGE} Nope`" in why and "UR5" in why, why
    why = refused(tmp_path, 'robot = "Nope"\nfmu = "two_fmus"\n')
    assert why.startswith(f"robot: {packaged.FMU_DIR / 'NopeController.fmu'} is missing"), why
    assert f"`{PACKAGE} Nope`" in why, why


@pytest.mark.parametrize("robot", ['"ur-5"', '"5UR"', '""', '"../UR5"', "5", '["UR5"]'])
def test_a_robot_name_the_packager_would_not_give_is_refused(tmp_path, robot):
    why = refused(tmp_path, f"robot = {robot}\n")
    assert why.startswith("robot: the robot is its FMU name"), why
    assert "a letter, then letters, digits and '_'" in why, why


def test_the_robot_is_one_a_sweep_and_not_a_scenario_key(tmp_path):
    why = refused(tmp_path, '[[scenario]]\nrobot = "UR5"\n')
    assert why.startswith("scenario[0].robot: unknown key; a scenario has"), why


def test_robot_arm_is_the_paper_arm_with_its_run_ids_and_a_robots_name_enters_its_run_ids(tmp_path):
    text = 'name = "s"\n[fixed]\n"plant.fault" = "abrupt"\n[grid]\n"controller.law" = ["CTC", "Proposed"]\n'
    paper = load_spec(spec_file(tmp_path, text, "paper.toml"))
    arm = load_spec(spec_file(tmp_path, 'robot = "Arm"\n' + text, "arm.toml"))
    assert (paper.robot, arm.robot, paper.joints, arm.joints) == (None, None, 2, 2)
    assert arm.fmus == paper.fmus and [r.run_id for r in arm.runs] == [r.run_id for r in paper.runs]
    ur5 = load_spec(spec_file(tmp_path, 'robot = "UR5"\n' + text, "ur5.toml"))
    assert ur5.joints == 6 and not {r.run_id for r in ur5.runs} & {r.run_id for r in paper.runs}


def test_a_ur5_names_are_its_own_and_the_loop_inputs_stay_the_masters(tmp_path):
    why = refused(tmp_path, 'robot = "UR5"\n[fixed]\n"plant.m2" = 1.5\n')
    assert why.startswith('fixed."plant.m2": unknown variable: UR5ClosedLoop.fmu has no parameter'), why
    why = refused(tmp_path, 'robot = "UR5"\nfmu = "two_fmus"\n[fixed]\n"controller.q[1]" = 0.5\n')
    assert why == (
        'fixed."controller.q[1]": controller.q[1] is an input, not a parameter a sweep can set (of the inputs, '
        "only the controller's reference q_ref, qdot_ref, qddot_ref)"
    ), why
    why = refused(tmp_path, 'robot = "UR5"\n[fixed]\n"controller.reference" = 1\n')
    assert "controller.reference's declared range, Integers in [2, 2]" in why, why


def test_the_fault_onset_is_the_earliest_tf_over_the_six_joints():
    variables = catalogue("closed_loop", {"closed_loop": UR5})
    assert fault_onset({}, variables) == math.inf
    assert fault_onset({"plant.fault": 2}, variables) == 10.0
    assert fault_onset({"plant.fault": 2, "plant.abrupt.Tf[6]": 4.0, "plant.abrupt.Tf[2]": 7.0}, variables) == 4.0
    assert fault_onset({"plant.fault": 1, "plant.incipient.Tf[3]": 2.5}, variables) == 2.5


# ------------------------------------------------------------------------------------------------
# A small UR5 sweep end to end on a LocalCluster
# ------------------------------------------------------------------------------------------------


@pytest.mark.slow
def test_a_small_ur5_sweep_writes_six_joint_rows_summary_and_plots(tmp_path):
    from ftc.sweep.client import run_sweep

    spec = load_spec(spec_file(tmp_path, SMALL))
    out = tmp_path / "out"
    outcome = run_sweep(spec, out, workers=2, progress=False, echo=lambda *a: None)
    assert (outcome.ran, outcome.failed) == (12, 0)
    table = pq.read_table(out / "runs.parquet")
    cols = set(table.column_names)
    assert set(metric_columns(6)) <= cols and not {f"{m}[7]" for m in PER_JOINT} & cols
    t = table.to_pydict()
    assert set(t["status"]) == {"OK"} and set(t["fmu"]) == {"closed_loop", "two_fmus"}
    assert all(math.isfinite(t[f"rmse[{j}]"][i]) for j in range(1, 7) for i in range(12))
    by = {(t["scenario"][i], t["law"][i], t["plant.fault"][i]): i for i in range(12)}
    for law in packaged.LAWS:
        closed, two = by[("closed loop", law, 0)], by[("two FMUs", law, 0)]
        for c in metric_columns(6):
            if c != "diverged":
                assert math.isclose(t[c][closed], t[c][two], rel_tol=1e-9, abs_tol=1e-15), (law, c)
    summary = (out / "summary.md").read_text()
    assert "robot UR5 (6 joints" in summary and "UR5ClosedLoop.fmu, UR5Controller.fmu + UR5Plant.fmu" in summary
    assert "| scenario | law | n | `rmse[1]` | `rmse[2]` | `rmse[3]` | `rmse[4]` | `rmse[5]` | `rmse[6]` |" in summary
    for png in ("pareto.png", "distributions.png", "joints.png"):
        assert (out / png).stat().st_size > 10_000
