"""Scenario sweeps (ftc.sweep) on real Dask clusters: a small sweep end to end on the FMUs
scripts/test.sh packaged before, Ctrl-C and a killed process with --resume, --resume over damaged
parts, a worker killed by its pid, a `dask scheduler` with two `dask worker` processes on
127.0.0.1 (one of them killed mid-sweep), an unanswering scheduler, and sweeps/tuning.toml against
ftc.studies.tuning's own loop. Every process a test starts is ended by the test, by its pid, when
the test fails too. The spec's checks are in test_sweep_specs.py (no cluster)."""

from __future__ import annotations

import contextlib
import json
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

import packaged
from ftc.studies import tuning
from ftc.sweep.client import run_sweep
from ftc.sweep.metrics import metric_columns
from ftc.sweep.spec import load_spec
from ftc.sweep.variables import catalogue, law_names

ROOT = packaged.CHECKOUT
PYTHON = sys.executable
SWEEP = [PYTHON, "-m", "ftc.sweep"]
DASK = str(Path(sys.executable).with_name("dask"))

pytestmark = pytest.mark.slow  # real Dask clusters


@pytest.fixture
def procs():
    """Popen objects started in their own sessions; killed (whole group, by pid) at the end."""
    started = []
    yield started
    for p in started:
        if p.poll() is None:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(p.pid, signal.SIGTERM)
    for p in started:
        try:
            p.wait(timeout=10)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait(timeout=10)


def spawn(procs, args, **kw):
    p = subprocess.Popen(
        args, start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw
    )
    procs.append(p)
    return p


def spec_file(tmp_path, text, name="spec.toml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def rows(out: Path) -> dict:
    return pq.read_table(out / "runs.parquet").to_pydict()


def wait_for(predicate, timeout, what, proc=None):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return
        if proc is not None and proc.poll() is not None:
            raise AssertionError(f"{what}: the sweep ended first (rc {proc.returncode}):\n{proc.stdout.read()}")
        time.sleep(0.05)
    raise AssertionError(f"timed out waiting for {what}")


def gone(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    try:  # a zombie is gone too
        return Path(f"/proc/{pid}/stat").read_text().split(")")[-1].split()[0] == "Z"
    except OSError:
        return True


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


GOOD = '[fixed]\n"plant.fault" = 2\n[grid]\n"controller.law" = ["CTC", "Proposed"]\n'

# A case-2 sweep of 30 s runs: the laws over random payloads, noise seeds and onsets.
CASE2 = """
name = "{name}"
stop_time = 30.0
batch = {batch}
[fixed]
"plant.fault" = "abrupt"
"plant.sensor.noise_std[1]" = 1e-5
"plant.sensor.noise_std[2]" = 1e-5
[grid]
"controller.law" = ["CTC", "CTC_ESO", "Proposed"]
[random]
count = {count}
seed = 7
"plant.m2" = {{ uniform = [1.3, 1.95] }}
"plant.abrupt.Tf[1]" = {{ uniform = [5.0, 15.0] }}
"plant.sensor.seed" = {{ integers = [1, 1000000] }}
"""


# ------------------------------------------------------------------------------------------------
# A small sweep end to end, on the FMUs packaged before (no test runs cargo)
# ------------------------------------------------------------------------------------------------


def test_a_small_sweep_writes_rows_summary_and_plots_and_a_failed_run_is_a_row(tmp_path):
    path = spec_file(
        tmp_path,
        """
name = "small"
stop_time = 30.0
[fixed]
"plant.fault" = "abrupt"
[grid]
"controller.law" = ["CTC", "CTC_ESO", "Proposed"]
[[scenario]]
name = "closed loop"
grid = { "plant.m2" = [1.3, 1.6] }
[[scenario]]
name = "two FMUs"
fmu = "two_fmus"
grid = { "plant.m2" = [1.3] }
[[scenario]]
name = "refused"
fixed = { "controller.observer_form" = 2, "controller.omega_o" = 2500.0 }
""",
    )
    out = tmp_path / "out"
    r = subprocess.run(
        SWEEP + [str(path), "--out", str(out)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    assert "12/12 runs" in r.stderr, "the progress bar"
    t = rows(out)
    assert len(t["run_id"]) == len(set(t["run_id"])) == 12
    assert {
        "controller.law",
        "plant.m2",
        "rmse",
        "rmse[1]",
        "torque_noise[2]",
        "peak_torque",
        "max_error",
        "recovery_time[1]",
        "diverged",
        "status",
        "message",
        "law",
        "preset",
        "scenario",
    } <= set(t)
    by = {(t["scenario"][i], t["law"][i], t["plant.m2"][i]): i for i in range(12)}
    for law in packaged.LAWS:
        closed, two = by[("closed loop", law, 1.3)], by[("two FMUs", law, 1.3)]
        assert t["status"][closed] == t["status"][two] == "OK"
        # The closed loop's monitor against the two-FMU loop's samples: the same metrics.
        for m in metric_columns():
            if m != "diverged":
                assert math.isclose(t[m][closed], t[m][two], rel_tol=1e-9, abs_tol=1e-12), (
                    law,
                    m,
                    t[m][closed],
                    t[m][two],
                )
        assert t["diverged"][closed] is t["diverged"][two] is False
        refused = by[("refused", law, 1.3)]
        assert t["status"][refused] == "Error"
        assert "forward-Euler stability limit" in t["message"][refused]
        assert math.isnan(t["rmse"][refused]) and t["diverged"][refused] is None
    # The paper's ordering; after the abrupt fault at 10 s CTC-ESO gets back under 1 mrad, CTC never.
    closed = {law: by[("closed loop", law, 1.3)] for law in packaged.LAWS}
    assert t["rmse"][closed["CTC"]] > t["rmse"][closed["CTC_ESO"]] > t["rmse"][closed["Proposed"]]
    assert t["recovery_time"][closed["Proposed"]] == 0.0, "the proposed law never leaves 1 mrad"
    assert 0 < t["recovery_time"][closed["CTC_ESO"]] < 5.0
    assert t["recovery_time"][closed["CTC"]] == pytest.approx(20.0), "CTC never gets back under 1 mrad"
    summary = (out / "summary.md").read_text()
    assert "| 12 | 12 | 9 | 0 | 3 | 0 | 0 |" in summary
    assert "forward-Euler stability limit" in summary and "## Statistics per scenario and law" in summary
    for png in ("pareto.png", "distributions.png"):
        assert (out / png).stat().st_size > 10_000
    assert not (out / "heatmap.png").exists(), "only one numeric parameter is varied"


# ------------------------------------------------------------------------------------------------
# Interruptions: Ctrl-C, a killed process, a killed worker
# ------------------------------------------------------------------------------------------------


def test_ctrl_c_keeps_the_parts_and_resume_runs_only_the_missing_runs(tmp_path, procs):
    path = spec_file(tmp_path, CASE2.format(name="ctrlc", batch=4, count=60))
    out = tmp_path / "out"
    p = spawn(procs, SWEEP + [str(path), "--out", str(out), "--part-rows", "8"])
    wait_for(lambda: len(list((out / "runs.parquet").glob("part-*.parquet"))) >= 2, 120, "two parts", p)
    os.killpg(p.pid, signal.SIGINT)  # what a terminal's Ctrl-C does: the whole process group
    log = p.communicate(timeout=30)[0]
    assert p.returncode == 130, log
    assert "interrupted:" in log and "`--resume` runs the other" in log
    before = rows(out)
    n = len(before["run_id"])
    assert 8 <= n < 180 and len(set(before["run_id"])) == n
    assert all(s == "OK" for s in before["status"])
    workers = json.loads((out / "cluster.json").read_text())["workers"].values()
    wait_for(lambda: all(gone(pid) for pid in workers), 15, "the local workers to end")

    r = subprocess.run(
        SWEEP + [str(path), "--out", str(out), "--resume", "--no-progress"], capture_output=True, text=True, timeout=300
    )
    assert r.returncode == 0, r.stdout + r.stderr
    assert f"resume: {n} of 180 runs already in" in r.stdout and f"{180 - n} to run" in r.stdout
    after = rows(out)
    assert sorted(after["run_id"]) == sorted(x.run_id for x in load_spec(path).runs)
    kept = dict(zip(after["run_id"], after["rmse"]))
    assert all(kept[rid] == rmse for rid, rmse in zip(before["run_id"], before["rmse"])), "the first rows untouched"


def test_a_killed_sweep_leaves_whole_parts_and_no_processes_and_resumes(tmp_path, procs):
    path = spec_file(tmp_path, CASE2.format(name="killed", batch=4, count=60))
    out = tmp_path / "out"
    p = spawn(procs, SWEEP + [str(path), "--out", str(out), "--part-rows", "8"])
    wait_for(lambda: len(list((out / "runs.parquet").glob("part-*.parquet"))) >= 2, 120, "two parts", p)
    workers = list(json.loads((out / "cluster.json").read_text())["workers"].values())
    os.kill(p.pid, signal.SIGKILL)
    p.wait(timeout=10)
    wait_for(lambda: all(gone(pid) for pid in workers), 15, "the orphaned workers to end")
    n = len(rows(out)["run_id"])  # every part readable: written under a temporary name, then renamed
    assert 8 <= n < 180
    r = subprocess.run(
        SWEEP + [str(path), "--out", str(out), "--resume", "--no-progress"], capture_output=True, text=True, timeout=300
    )
    assert r.returncode == 0, r.stdout + r.stderr
    assert f"resume: {n} of 180 runs already in" in r.stdout
    t = rows(out)
    assert len(t["run_id"]) == len(set(t["run_id"])) == 180
    assert not list((out / "runs.parquet").glob(".*tmp"))


def test_a_worker_killed_by_its_pid_is_replaced_and_its_batch_rerun(tmp_path, procs):
    from distributed import Client

    batch = 12
    path = spec_file(tmp_path, CASE2.format(name="killworker", batch=batch, count=120))
    spec = load_spec(path)
    out = tmp_path / "out"
    p = spawn(procs, SWEEP + [str(path), "--out", str(out), "--no-progress"])
    wait_for(lambda: (out / "cluster.json").exists(), 120, "the cluster", p)
    cluster = json.loads((out / "cluster.json").read_text())
    with Client(cluster["scheduler"], timeout=10) as client:
        wait_for(
            lambda: (out / "batches.jsonl").exists() and (out / "batches.jsonl").read_text().strip(),
            120,
            "the first batch",
            p,
        )
        busy = {}
        wait_for(
            lambda: busy.update({w: k for w, k in client.processing().items() if k}) or busy,
            30,
            "a worker with a batch in hand",
            p,
        )
        victim, keys = next(iter(busy.items()))
        pid = cluster["workers"][victim]
        os.kill(pid, signal.SIGKILL)
        t_kill = time.monotonic()
        replaced = {}

        def new_worker():
            pids = client.run(os.getpid, on_error="ignore")  # the dead worker may still be listed
            replaced.update({a: q for a, q in pids.items() if q not in cluster["workers"].values()})
            return replaced

        wait_for(new_worker, 60, "the nanny's new worker", p)
        print(f"replaced after {time.monotonic() - t_kill:.1f} s: {replaced}")
    log = p.communicate(timeout=300)[0]
    assert p.returncode == 0, log
    t = rows(out)
    assert sorted(t["run_id"]) == sorted(r.run_id for r in spec.runs), "no run lost, none twice"
    assert all(s == "OK" for s in t["status"])
    worker_of = dict(zip(t["run_id"], t["worker"]))
    index = {r.run_id: r.index for r in spec.runs}
    rerun = 0
    for key in keys:  # ftc-batch-<first run id>-<ns>: the batch of `batch` runs from that one
        first = index[key.split("-")[2]]
        batch_runs = [r.run_id for r in spec.runs[first : first + batch]]
        rerun += all(not worker_of[rid].endswith(f"pid {pid}") for rid in batch_runs)
    assert rerun >= 1, f"a batch the killed worker held ({keys}) was run again elsewhere"
    assert gone(pid)


# ------------------------------------------------------------------------------------------------
# --resume over damaged parts: named, set aside (renamed, never deleted), their runs run again
# ------------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def finished_sweep(tmp_path_factory):
    """A finished sweep of 12 short runs in 6 parts of 2 rows: (spec path, results folder)."""
    home = tmp_path_factory.mktemp("finished")
    path = spec_file(
        home, CASE2.format(name="damaged", batch=2, count=4).replace("stop_time = 30.0", "stop_time = 12.0")
    )
    out = home / "out"
    r = subprocess.run(
        [*SWEEP, str(path), "--out", str(out), "--workers", "1", "--part-rows", "1", "--no-progress"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    assert len(list((out / "runs.parquet").glob("part-*.parquet"))) == 6
    return path, out


def _truncated(data: bytes) -> bytes:
    return data[: len(data) // 2]


@pytest.mark.parametrize(
    "damage",
    [_truncated, lambda data: bytes(range(256)) * 8, lambda data: b""],
    ids=["truncated", "garbage", "empty"],
)
def test_resume_sets_a_damaged_part_aside_and_runs_its_runs_again(finished_sweep, tmp_path, damage):
    path, finished = finished_sweep
    out = tmp_path / "out"
    shutil.copytree(finished, out)
    parts = out / "runs.parquet"
    victim = parts / "part-00002.parquet"
    lost = set(pq.read_table(victim).column("run_id").to_pylist())
    kept = {p.name: pq.read_table(p).to_pydict() for p in sorted(parts.glob("part-*.parquet")) if p != victim}
    broken = damage(victim.read_bytes())
    victim.write_bytes(broken)
    r = subprocess.run(
        [*SWEEP, str(path), "--out", str(out), "--resume", "--no-progress"], capture_output=True, text=True, timeout=300
    )
    assert r.returncode == 0, r.stdout + r.stderr
    assert "Traceback" not in r.stderr, r.stderr
    note = next(line for line in r.stdout.splitlines() if line.startswith("note: "))
    assert note.startswith(f"note: {victim} is damaged ("), note
    assert note.endswith("): set aside as _damaged.part-00002.parquet; the runs it held are missing, and run again")
    assert f"resume: 10 of 12 runs already in {parts}, 2 to run" in r.stdout
    assert (parts / "_damaged.part-00002.parquet").read_bytes() == broken, "renamed, not deleted"
    t = rows(out)  # pyarrow's own reader of the folder skips the set-aside part too
    assert sorted(t["run_id"]) == sorted(x.run_id for x in load_spec(path).runs), "every run once"
    assert all(s == "OK" for s in t["status"])
    assert lost <= set(t["run_id"])
    for name, before in kept.items():  # the whole parts are untouched
        assert pq.read_table(parts / name).to_pydict() == before
    assert "| 12 | 12 | 12 |" in (out / "summary.md").read_text()


# ------------------------------------------------------------------------------------------------
# A real cluster: `dask scheduler` and two `dask worker` processes on 127.0.0.1
# ------------------------------------------------------------------------------------------------


def test_a_sweep_on_a_dask_scheduler_with_two_workers_that_have_no_copy_of_the_project(tmp_path, procs):
    from distributed import Client

    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    spawn(
        procs, [DASK, "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"], cwd=tmp_path, env=env
    )
    homes = []
    for name in ("w1", "w2"):
        home = tmp_path / name
        home.mkdir()
        homes.append(home)
        spawn(
            procs,
            [
                DASK,
                "worker",
                address,
                "--nthreads",
                "1",
                "--name",
                name,
                "--no-dashboard",
                "--local-directory",
                str(home),
            ],
            cwd=home,
            env=env,
        )
    with Client(address, timeout=30) as client:
        client.wait_for_workers(2, timeout=60)
        addresses = set(client.scheduler_info(n_workers=-1)["workers"])
    path = spec_file(tmp_path, CASE2.format(name="cluster", batch=2, count=4))
    out = tmp_path / "out"
    r = subprocess.run(
        SWEEP + [str(path), "--out", str(out), "--scheduler", address, "--no-progress"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    assert f"12 runs on 2 Dask workers ({address})" in r.stdout
    t = rows(out)
    assert len(set(t["run_id"])) == 12 and all(s == "OK" for s in t["status"])
    assert {w.split(" ")[0] for w in t["worker"]} == addresses, "both workers ran batches"
    for home in homes:  # the sweep shipped the FMU and its code into each worker's own directory
        assert len(list(home.rglob("ftc-fmus/*/ArmClosedLoop.fmu"))) == 1
        assert len(list(home.rglob("ftc-*.zip"))) == 1
    with Client(address, timeout=30) as client:  # and the workers ran that code, not the repository's

        def package_files():
            return sorted(m.__file__ for n, m in sys.modules.items() if n == "ftc" or n.startswith("ftc."))

        for worker_address, files in client.run(package_files).items():
            assert "ftc/sweep/worker.py" in "".join(files), (worker_address, files)
            assert all(".zip/ftc/" in f and f.startswith(str(tmp_path)) for f in files), (worker_address, files)


def test_a_dask_worker_killed_mid_sweep_loses_no_finished_run(tmp_path, procs):
    """Two `dask worker` processes (nanny and worker each) on a `dask scheduler`; one is killed
    whole (SIGKILL to its process group: no nanny brings it back) while it holds a batch. The
    sweep ends with every run once, the rows written before the kill untouched, and the killed
    worker's batches run on the other worker."""
    from distributed import Client

    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    spawn(
        procs, [DASK, "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"], cwd=tmp_path, env=env
    )
    for name in ("w1", "w2"):
        home = tmp_path / name
        home.mkdir()
        spawn(procs, [DASK, "worker", address, "--nthreads", "1", "--name", name, "--no-dashboard",
                      "--local-directory", str(home)], cwd=home, env=env)  # fmt: skip
    batch = 10
    path = spec_file(tmp_path, CASE2.format(name="killed", batch=batch, count=100))
    spec = load_spec(path)
    out = tmp_path / "out"
    with Client(address, timeout=30) as client:
        client.wait_for_workers(2, timeout=60)
        p = spawn(procs, [*SWEEP, str(path), "--out", str(out), "--scheduler", address, "--no-progress",
                          "--part-rows", "10"])  # fmt: skip
        wait_for(lambda: len(list((out / "runs.parquet").glob("part-*.parquet"))) >= 2, 120, "two parts", p)
        busy = {}
        wait_for(
            lambda: busy.update({w: k for w, k in client.processing().items() if k}) or busy, 30, "a busy worker", p
        )
        victim, keys = next(iter(busy.items()))
        pid = client.run(os.getpid, workers=[victim])[victim]
        written = {q.name: pq.read_table(q).to_pydict() for q in (out / "runs.parquet").glob("part-*.parquet")}
        os.killpg(os.getpgid(pid), signal.SIGKILL)  # the worker and its nanny
    log = p.communicate(timeout=300)[0]
    assert p.returncode == 0, log
    t = rows(out)
    assert sorted(t["run_id"]) == sorted(r.run_id for r in spec.runs), "no run lost, none twice"
    assert all(s == "OK" for s in t["status"])
    for name, before in written.items():
        assert pq.read_table(out / "runs.parquet" / name).to_pydict() == before, "finished rows untouched"
    worker_of = dict(zip(t["run_id"], t["worker"]))
    index = {r.run_id: r.index for r in spec.runs}
    for key in keys:  # the batches the killed worker held ran on the other one
        first = index[key.split("-")[2]]
        assert all(victim not in worker_of[r.run_id] for r in spec.runs[first : first + batch]), key
    assert gone(pid)


def test_a_scheduler_that_does_not_answer_is_a_clear_error_within_seconds(tmp_path):
    path = spec_file(tmp_path, GOOD)
    with socket.socket() as silent:  # accepts connections, never says a word
        silent.bind(("127.0.0.1", 0))
        silent.listen(8)
        cases = (
            (f"tcp://127.0.0.1:{silent.getsockname()[1]}", [], "the Dask scheduler at {} does not answer within 5 s"),
            (
                f"tcp://127.0.0.1:{free_port()}",
                ["--timeout", "2"],
                "the Dask scheduler at {} does not answer within 2 s",
            ),
        )
        for address, timeout, message in cases:  # a silent listener, then nobody listening
            t0 = time.monotonic()
            r = subprocess.run(
                SWEEP + [str(path), "--out", str(tmp_path / "out"), "--scheduler", address, *timeout],
                capture_output=True,
                text=True,
                timeout=60,
            )
            elapsed = time.monotonic() - t0
            assert r.returncode == 3, r.stdout + r.stderr
            assert r.stderr.startswith("error: " + message.format(address)), r.stderr
            assert elapsed < (12 if not timeout else 8), elapsed
    assert not (tmp_path / "out" / "runs.parquet").exists()


# ------------------------------------------------------------------------------------------------
# sweeps/tuning.toml reproduces tuning.py's rows
# ------------------------------------------------------------------------------------------------


def test_the_tuning_spec_reproduces_the_tuning_studys_rows(tmp_path):
    spec = load_spec(ROOT / "sweeps" / "tuning.toml")
    assert len(spec.runs) == 50
    wanted = [
        ("noise 1e-5 rad", "paper", 3, 1),
        ("noise 1e-5 rad", "balanced", 2, 2),
        ("16-bit encoder", "paper", 3, None),
        ("16-bit encoder", "precise", 2, None),
        ("noise + payload m2 = 1.95", "quiet", 3, None),
        ("noise + one-sample delay", "balanced", 3, None),
    ]
    picked = [
        r
        for r in spec.runs
        for (s, preset, law, seed) in wanted
        if (r.scenario, r.preset, r.settings["controller.law"]) == (s, preset, law)
        and seed in (None, r.settings.get("plant.sensor.seed"))
    ]
    assert len(picked) == len(wanted)
    spec.runs = picked
    outcome = run_sweep(spec, tmp_path / "out", progress=False, report=False, echo=lambda *a: None)
    assert outcome.ran == 6 and outcome.failed == 0
    t = rows(tmp_path / "out")
    got = {t["run_id"][i]: (t["rmse"][i], t["torque_noise"][i]) for i in range(6)}
    for r in picked:
        plant = {
            k.removeprefix("plant."): v for k, v in r.settings.items() if k.startswith("plant.") and k != "plant.fault"
        }
        law = law_names(catalogue(r.fmu, spec.fmus))[r.settings["controller.law"]]
        expected = tuning.run(r.preset, law, plant, r.delay)
        if r.fmu == "two_fmus":
            assert got[r.run_id] == expected, (r.scenario, r.preset, law)  # the same loop, the same numbers
        else:
            assert np.allclose(got[r.run_id], expected, rtol=1e-9, atol=0), (
                r.scenario,
                r.preset,
                law,
                got[r.run_id],
                expected,
            )
