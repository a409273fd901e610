"""The Dask side of a sweep: connect (a LocalCluster or an existing scheduler), ship the FMUs and
this package, submit the missing runs in batches, collect the rows into runs.parquet/ as batches
finish, with the progress line; a killed worker's batch is rerun, Ctrl-C keeps what finished.
`run_sweep` is the whole of it."""

from __future__ import annotations

import contextlib
import hashlib
import io
import json
import math
import os
import shutil
import signal
import tempfile
import threading
import time
import zipfile
from dataclasses import dataclass
from pathlib import Path

from ftc.sweep import worker
from ftc.sweep.metrics import metric_columns
from ftc.sweep.parts import Parts, default_folder, scan, set_aside
from ftc.sweep.progress import Progress
from ftc.sweep.runs import Run, column_value
from ftc.sweep.spec import Spec
from ftc.sweep.variables import catalogue, law_names


class SweepError(RuntimeError):
    """The sweep cannot start or go on (a scheduler that does not answer, results in the way)."""


@dataclass
class Outcome:
    total: int
    skipped: int
    ran: int
    failed: int
    seconds: float
    out: Path
    interrupted: bool = False

    @property
    def rate(self) -> float:
        return self.ran / self.seconds if self.seconds > 0 else 0.0


def probe(address: str, timeout: float) -> dict:
    """The scheduler's identity, or SweepError within `timeout` seconds: an address nobody listens
    on, or something that listens and never answers (Client's own timeout covers only the first)."""
    import asyncio

    from distributed.comm import connect as comm_connect

    async def ask():
        comm = await comm_connect(address, timeout=timeout)
        try:
            await comm.write({"op": "identity", "reply": True})
            return await comm.read()
        finally:
            comm.abort()

    silent = (
        f"the Dask scheduler at {address} does not answer within {timeout:g} s "
        "(is it running, and is this its address?)"
    )
    try:
        identity = asyncio.run(asyncio.wait_for(ask(), timeout))
    except TimeoutError:
        raise SweepError(silent) from None
    except OSError as e:  # refused until the timeout, reset, unreachable
        raise SweepError(f"{silent}: {e}") from None
    except (ValueError, TypeError) as e:
        raise SweepError(f"{address!r} is not a Dask scheduler address: {e}") from None
    if not isinstance(identity, dict) or identity.get("type") != "Scheduler":
        raise SweepError(f"{address} answers, but is not a Dask scheduler ({str(identity)[:200]})")
    return identity


# A local worker's housekeeping, which competes with the runs for the same cores: Dask's defaults
# check the event loop every 20 ms, sample the system every 500 ms and the worker's memory every
# 100 ms. Against tasks that spend a second in one C call, that took 2.1 ms of the worker's CPU per
# 30 ms run (measured: 33.2 ms of process CPU per run against 31.1 ms in the task's thread); at these
# intervals, 0.4 ms. The memory limit is still enforced, within a second rather than 0.1 s.
QUIET_WORKERS = {
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.worker.memory.monitor-interval": "1s",
}


def connect(scheduler: str | None, workers: int | None, timeout: float, worker_timeout: float):
    """(client, cluster or None). A scheduler that does not answer is a SweepError within `timeout`."""
    import logging

    from distributed import Client, LocalCluster

    if scheduler is None:
        import dask

        n = workers or os.cpu_count() or 1
        # The workers' nannies hand them this configuration (QUIET_WORKERS).
        with dask.config.set(QUIET_WORKERS):
            cluster = LocalCluster(
                n_workers=n,
                threads_per_worker=1,
                processes=True,
                dashboard_address=None,
                silence_logs=logging.ERROR,
                host="127.0.0.1",
            )
        return Client(cluster), cluster
    probe(scheduler, timeout)
    try:
        client = Client(scheduler, timeout=timeout)
    except (OSError, TimeoutError, ValueError) as e:
        raise SweepError(f"cannot reach the Dask scheduler at {scheduler} within {timeout:g} s: {e}") from None
    try:
        client.wait_for_workers(1, timeout=worker_timeout)
    except (TimeoutError, OSError):
        client.close()
        raise SweepError(f"the Dask scheduler at {scheduler} has no worker after {worker_timeout:g} s") from None
    return client, None


def package_zip() -> tuple[str, bytes]:
    """This package's sources as a zip (name, bytes), for workers that have no copy of the project."""
    import ftc

    root = Path(ftc.__file__).resolve().parent
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as z:
        for path in sorted(root.rglob("*.py")):
            # A fixed date: the same sources give the same bytes, and so the same name.
            info = zipfile.ZipInfo(str(Path("ftc") / path.relative_to(root)), date_time=(2024, 1, 1, 0, 0, 0))
            z.writestr(info, path.read_bytes(), zipfile.ZIP_DEFLATED)
    data = buffer.getvalue()
    return f"ftc-{hashlib.sha256(data).hexdigest()[:12]}.zip", data


def ship_package(client) -> None:
    """Uploads the package to the scheduler and every worker (a plugin: later workers get it too),
    and has the workers of an earlier sweep reload what they had imported of it."""
    name, data = package_zip()
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / name
        path.write_bytes(data)
        client.upload_file(str(path))
    client.run(worker.reload_package, name)


def check_out(out: Path, resume: bool, overwrite: bool) -> None:
    parts = out / "runs.parquet"
    has = parts.is_dir() and any(parts.glob("part-*.parquet"))
    if has and not (resume or overwrite):
        raise SweepError(f"{out} already holds runs: --resume to run only the missing ones, --overwrite to start over")


def prepare_out(out: Path, resume: bool, overwrite: bool) -> None:
    parts = out / "runs.parquet"
    check_out(out, resume, overwrite)
    if overwrite and out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True, exist_ok=True)
    for tmp in parts.glob(".part-*.tmp") if parts.is_dir() else []:
        tmp.unlink()  # a part being written when a process was killed


def default_batch(todo: int, workers: int) -> int:
    """Batches of about a second: at least 4 batches a worker, at most 32 runs."""
    return max(1, min(32, math.ceil(todo / (4 * max(workers, 1)))))


def cut(todo: list, size: int, workers: int) -> list:
    """The runs in batches of `size`, but the last `workers * size` in quarter batches: the workers
    then finish within a quarter batch of each other, instead of one batch (a second) apart."""
    tail = min(len(todo), workers * size)
    head, small = len(todo) - tail, max(1, size // 4)
    return [todo[i : min(i + size, head)] for i in range(0, head, size)] + [
        todo[i : i + small] for i in range(head, len(todo), small)
    ]


def file_sha(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def full_row(run: Run, spec: Spec, result: dict) -> dict:
    """The row of runs.parquet: the run's identity and varied values, the worker's metrics and status."""
    variables = catalogue(run.fmu, spec.fmus)
    law = run.settings.get("controller.law", variables["controller.law"].start)
    row = {
        "run_id": run.run_id,
        "index": run.index,
        "scenario": run.scenario,
        "fmu": run.fmu,
        "law": law_names(variables).get(law, str(law)),
        "preset": run.preset or "",
    }
    for n in spec.varied:
        if n != "preset":
            row[n] = column_value(run, n, spec.fmus)
    for c in metric_columns(spec.joints):
        row[c] = result.get(c, None if c == "diverged" else math.nan)
    for c in ("status", "message", "worker", "seconds"):
        row[c] = result.get(c)
    return row


def _roles(spec: Spec) -> list:
    return sorted(
        {
            role
            for s in spec.scenarios
            for role in (("closed_loop",) if s.fmu == "closed_loop" else ("controller", "plant"))
        }
    )


def _write_meta(spec: Spec, out: Path, shas: dict, resume: bool, echo) -> None:
    """sweep.json: the spec and the FMUs' hashes; on --resume, a note if an FMU changed since."""
    roles = sorted(shas)
    meta = {
        "spec": str(spec.file),
        "name": spec.name,
        "robot": spec.robot or "Arm",
        "joints": spec.joints,
        "fingerprint": spec.fingerprint,
        "runs": len(spec.runs),
        "fmus": {role: {"path": str(spec.fmus[role]), "sha256": shas[role]} for role in roles},
        "monitor": spec.monitor,
        "spec_text": spec.text,
    }
    old = out / "sweep.json"
    if resume and old.exists():
        prev = json.loads(old.read_text())
        changed = [r for r in roles if prev.get("fmus", {}).get(r, {}).get("sha256") not in (None, shas[r])]
        if changed:
            echo(f"note: {', '.join(changed)} FMU changed since the parts were written (rebuilt?)")
    old.write_text(json.dumps(meta, indent=1))


def run_sweep(
    spec: Spec,
    out: Path | None = None,
    *,
    resume: bool = False,
    overwrite: bool = False,
    scheduler: str | None = None,
    workers: int | None = None,
    batch: int | None = None,
    progress: bool = True,
    report: bool = True,
    connect_timeout: float = 5.0,
    worker_timeout: float = 30.0,
    flush_rows: int = 256,
    flush_seconds: float = 5.0,
    echo=print,
) -> Outcome:
    """Runs the spec's missing runs and writes the results; see the package's docstring."""
    from distributed import as_completed
    from distributed.scheduler import KilledWorker

    out = Path(out or default_folder(spec.name))
    check_out(out, resume, overwrite)
    if scheduler is not None:
        probe(scheduler, connect_timeout)  # before anything is written
    prepare_out(out, resume, overwrite)
    folder = out / "runs.parquet"
    have, damaged = scan(folder) if folder.is_dir() else (set(), [])
    for part, why in damaged:  # only on --resume: otherwise check_out refused, or --overwrite removed them
        aside = set_aside(part)
        echo(
            f"note: {_shown(part)} is damaged ({why}): set aside as {aside.name}; "
            "the runs it held are missing, and run again"
        )
    todo = [r for r in spec.runs if r.run_id not in have]
    skipped = len(spec.runs) - len(todo)
    stale = len(have - {r.run_id for r in spec.runs})
    roles = _roles(spec)
    shas = {role: file_sha(spec.fmus[role]) for role in roles}
    _write_meta(spec, out, shas, resume, echo)
    if resume:
        echo(
            f"resume: {skipped} of {len(spec.runs)} runs already in {folder}, {len(todo)} to run"
            + (f" ({stale} rows of runs no longer in the spec are left out of the summary)" if stale else "")
        )
    parts = Parts(folder, spec.varied, spec.joints)
    t_start = time.perf_counter()
    failed = 0
    interrupted = False
    if todo:
        client, cluster = connect(scheduler, workers, connect_timeout, worker_timeout)
        previous = {s: signal.getsignal(s) for s in (signal.SIGTERM, signal.SIGINT)}
        # Ctrl-C and SIGTERM stop the sweep. The flag outlives the KeyboardInterrupt, which a
        # library call on the main thread may swallow (Dask's client and tornado run callbacks
        # there): the loop then stops at the next finished batch.
        stop_requested = []

        def terminate(signum, frame):
            stop_requested.append(signum)
            raise KeyboardInterrupt

        if threading.current_thread() is threading.main_thread():
            for s in previous:
                signal.signal(s, terminate)
        futures, batches_log = [], None
        buffer, last_flush = [], time.perf_counter()
        bar = Progress(len(spec.runs), skipped, enabled=progress)
        done = skipped
        try:
            if scheduler is not None:
                ship_package(client)
            files = {shas[r]: (Path(spec.fmus[r]).name, Path(spec.fmus[r]).read_bytes()) for r in roles}
            client.register_plugin(worker.ShipFMUs(files, ignore_sigint=scheduler is None))
            n_workers = len(client.scheduler_info(n_workers=-1)["workers"])
            pids = client.run(os.getpid)
            (out / "cluster.json").write_text(json.dumps({"scheduler": client.scheduler.address, "workers": pids}))
            where = "LocalCluster" if scheduler is None else scheduler
            echo(
                f"{spec.name}: {len(todo)} runs on {n_workers} Dask worker{'s' if n_workers != 1 else ''} "
                f"({where}); results in {out}"
            )
            size = batch or spec.batch or default_batch(len(todo), n_workers)
            by_id = {r.run_id: r for r in todo}
            monitor = spec.monitor
            cats = {s.fmu: catalogue(s.fmu, spec.fmus) for s in spec.scenarios}

            def submit(runs):
                payload = [r.payload(cats[r.fmu], monitor) for r in runs]
                task = f"ftc-batch-{runs[0].run_id}-{time.time_ns()}"
                f = client.submit(worker.run_batch, shas, payload, pure=False, key=task)
                f.runs = runs
                return f

            # A size the spec or the caller chose is kept for every batch; the default one tapers.
            pinned = bool(batch or spec.batch)
            futures = [submit(runs) for runs in cut(todo, size, 0 if pinned else n_workers)]
            runs_of = {f.key: f.runs for f in futures}
            pending = as_completed(futures)
            batches_log = open(out / "batches.jsonl", "a")  # noqa: SIM115 (closed in finally)
            for f in pending:
                if stop_requested:
                    raise KeyboardInterrupt
                runs = runs_of.pop(f.key)
                if f.status == "cancelled":
                    raise SweepError(f"Dask cancelled a batch ({f.key}): the scheduler or the connection to it is gone")
                if f.status == "error":
                    exc = f.exception()
                    if isinstance(exc, KilledWorker) and len(runs) > 1:
                        # Some run of the batch took workers down with it: find which, one run a task.
                        for r in runs:
                            g = submit([r])
                            runs_of[g.key] = g.runs
                            pending.add(g)
                        f.release()
                        continue
                    status = "lost" if isinstance(exc, KilledWorker) else "exception"
                    message = f"{type(exc).__name__}: {exc}"
                    rows = [full_row(r, spec, {"status": status, "message": message}) for r in runs]
                    res = dict.fromkeys(("pid", "rss", "started", "seconds", "cpu", "task_cpu"), None) | {"worker": ""}
                else:
                    res = f.result()
                    rows = [full_row(by_id[r["run_id"]], spec, r) for r in res["rows"]]
                f.release()
                buffer.extend(rows)
                n_failed = sum(1 for r in rows if r["status"] not in ("OK", "Warning"))
                failed += n_failed
                done += len(rows)
                record = {"t": time.time(), "runs": len(rows)}
                record.update({k: res[k] for k in ("worker", "pid", "rss", "started", "seconds", "cpu", "task_cpu")})
                batches_log.write(json.dumps(record) + "\n")
                if len(buffer) >= flush_rows or time.perf_counter() - last_flush > flush_seconds:
                    parts.write(buffer)
                    buffer, last_flush = [], time.perf_counter()
                    batches_log.flush()
                bar.update(done, n_failed)
        except KeyboardInterrupt:
            interrupted = True
        finally:
            interrupted = interrupted or bool(stop_requested)
            parts.write(buffer)  # what finished before an interruption or an error is kept
            if batches_log is not None:
                batches_log.close()
            bar.close()
            if threading.current_thread() is threading.main_thread():
                for s, handler in previous.items():
                    signal.signal(s, handler)
            try:
                if futures:
                    client.cancel(futures, force=True)
            except Exception:
                pass
            client.close(timeout=10)
            if cluster is not None:
                with contextlib.suppress(Exception):
                    cluster.close(timeout=10)
    seconds = time.perf_counter() - t_start
    outcome = Outcome(len(spec.runs), skipped, parts.written, failed, seconds, out, interrupted)
    if interrupted:
        echo(
            f"interrupted: {skipped + parts.written} of {len(spec.runs)} runs are in {folder}; "
            f"`--resume` runs the other {len(spec.runs) - skipped - parts.written}"
        )
        return outcome
    if todo:
        echo(f"{parts.written} runs in {seconds:.1f} s ({outcome.rate:.1f} runs/s), {failed} failed")
    if report:
        from ftc.sweep import report as sweep_report

        session = {"ran": parts.written, "seconds": seconds, "rate": outcome.rate}
        (out / "session.json").write_text(json.dumps(session))
        written = sweep_report.write(spec, out)
        echo("wrote " + ", ".join(_shown(p) for p in written))
    return outcome


def _shown(path: Path) -> str:
    """A path relative to the working directory when it is below it."""
    try:
        return str(path.resolve().relative_to(Path.cwd()))
    except ValueError:
        return str(path)
