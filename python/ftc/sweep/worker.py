"""What runs on a Dask worker: one engine (an FMU instance, or an instance pair) per worker
process, reused with fmi2Reset between runs; `run_batch` (a Dask task) and `ShipFMUs` (the plugin
that writes the sweep's FMUs into each worker's local directory)."""

from __future__ import annotations

import contextlib
import hashlib
import os
import signal
import threading
import time
from pathlib import Path

import numpy as np
from distributed import WorkerPlugin

from ftc import archive, master
from ftc.sweep import metrics

STATUS = {0: "OK", 1: "Warning", 2: "Discard", 3: "Error", 4: "Fatal", 5: "Pending"}


class Messages:
    """The FMUs' logger for this process. fmpy's native proxy keeps one Python callback per process:
    this object is made once, registered once and kept for the process's lifetime (it survives a
    reload of this module), and every instance of the process is given its callbacks."""

    def __init__(self):
        from ctypes import byref

        from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
        from fmpy.logging import addLoggerProxy

        self.log = []
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        addLoggerProxy(byref(self.callbacks))

    def _log(self, env, instance, status, category, message):
        self.log.append((int(status), category.decode(errors="replace"), message.decode(errors="replace")))

    def clear(self):
        self.log.clear()

    def worst(self, at_least: int = 1):
        """(status, message) of the most severe message logged since clear() at that level or above."""
        hits = [m for m in self.log if m[0] >= at_least]
        if not hits:
            return None
        top = max(h[0] for h in hits)
        return top, "; ".join(dict.fromkeys(h[2] for h in hits if h[0] == top))


# Process state that survives importlib.reload (the client reloads the shipped package).
_MESSAGES = globals().get("_MESSAGES")
_ENGINES = globals().get("_ENGINES", {})  # (fmu path, kind) -> engine
_SHIPPED = globals().get("_SHIPPED", {})  # sha256 -> the FMU's path on this worker


def messages() -> Messages:
    global _MESSAGES
    if _MESSAGES is None:
        _MESSAGES = Messages()
    return _MESSAGES


def _scratch() -> str | None:
    """The Dask worker's local directory, which Dask clears even after the worker was killed (no
    exit handler runs then); None, the system's temporary folder, outside a worker."""
    from distributed import get_worker

    try:
        return get_worker().local_directory
    except ValueError:
        return None


class _Instance:
    """One FMU instance for many runs: fmi2Reset between them; made anew after a fatal error."""

    def __init__(self, fmu_path: str, name: str):
        self.path, self.name = fmu_path, name
        self.md = archive.model_description(fmu_path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.unzipped = master.unzip_for(self, fmu_path, under=_scratch())
        self._instantiate()

    def _instantiate(self):
        from fmpy.fmi2 import FMU2Slave

        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzipped,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=self.name,
        )
        self.fmu.instantiate(loggingOn=False, callbacks=messages().callbacks)
        self.fresh = True

    def vr(self, name: str) -> int:
        return self.vars[name].valueReference

    def vrs(self, names) -> list:
        return [self.vars[n].valueReference for n in names]

    def reset(self):
        """fmi2Reset after a run (from any state it ended in); if the FMU refuses, a new instance."""
        if not self.fresh:
            try:
                self.fmu.reset()
            except Exception:
                with contextlib.suppress(Exception):
                    self.fmu.freeInstance()
                self._instantiate()
        self.fresh = False

    def set(self, typed: list):
        """Sets (name, type, value) triples: Integers first (the selectors), then Booleans, then Reals."""
        by = {"Integer": ([], []), "Boolean": ([], []), "Real": ([], [])}
        for name, kind, value in typed:
            by[kind][0].append(self.vr(name))
            by[kind][1].append(value)
        if by["Integer"][0]:
            self.fmu.setInteger(*by["Integer"])
        if by["Boolean"][0]:
            self.fmu.setBoolean(*by["Boolean"])
        if by["Real"][0]:
            self.fmu.setReal(*by["Real"])

    def free(self):
        with contextlib.suppress(Exception):
            self.fmu.terminate()
        with contextlib.suppress(Exception):
            self.fmu.freeInstance()
        self.remove_unzipped()


def _joints(inst: _Instance, pattern: str, causality: str) -> int:
    """The joint count of an instance: how many of pattern.format(i=1), ... it has, in a row."""
    n = 0
    while (v := inst.vars.get(pattern.format(i=n + 1))) is not None and v.causality == causality:
        n += 1
    return n


def _names(pattern: str, n: int) -> list:
    return [pattern.format(i=j) for j in metrics.joints(n)]


class ClosedLoopEngine:
    """A closed-loop FMU (ArmClosedLoop.fmu, <robot>ClosedLoop.fmu) of n joints (its outputs
    controller.tau[i]): a few large steps, the metrics read from its monitor at the end; or, with
    metrics = samples, stepped at the sample period with q_true, q_des, tau read at every tick."""

    def __init__(self, fmu_path: str):
        self.inst = _Instance(fmu_path, "sweep")
        self.n = n = _joints(self.inst, "controller.tau[{i}]", "output")
        self.monitor_out = [f"monitor.{m}[{j}]" for m in metrics.PER_JOINT for j in metrics.joints(n)]
        self.sample_out = _names("plant.q_true[{i}]", n) + _names("controller.q_des[{i}]", n)
        self.sample_out += _names("controller.tau[{i}]", n)

    def run(self, run: dict) -> dict:
        i, fmu = self.inst, self.inst.fmu
        i.reset()
        stop = run["stop_time"]
        fmu.setupExperiment(startTime=0.0, stopTime=stop)
        settings = list(run["settings"])
        if run["metrics"] == "fmu":
            settings += [(f"monitor.{k}", "Real", float(v)) for k, v in run["monitor"].items()]
        i.set(settings)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        if run["metrics"] == "fmu":
            t, h = 0.0, run["step"]
            while t < stop * (1 - 1e-15):
                dt = min(h, stop - t)
                fmu.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
                t += dt
            values, n = fmu.getReal(i.vrs(self.monitor_out)), self.n
            per_joint = {m: values[n * k : n * (k + 1)] for k, m in enumerate(metrics.PER_JOINT)}
            per_joint["diverged"] = fmu.getBoolean([i.vr("monitor.diverged")])[0]
            return per_joint
        h = run["step"]
        steps = int(round(stop / h))
        vrs = i.vrs(self.sample_out)
        log = np.empty((steps + 1, len(vrs)))
        for k in range(steps + 1):
            log[k] = fmu.getReal(vrs)
            if k < steps:
                fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        t, n = np.arange(steps + 1) * h, self.n
        e, tau = (log[:, 0:n] - log[:, n : 2 * n]).T, log[:, 2 * n : 3 * n].T
        return metrics.sample_metrics(t, e, tau, **run["monitor"], fault_onset=run["fault_onset"])

    def free(self):
        self.inst.free()


class TwoFmuEngine:
    """A controller FMU and a plant FMU (ArmController.fmu + ArmPlant.fmu, or a robot's) of n joints
    (the controller's inputs q[i]) through ftc.master.run_loop at the sample period (the tuning
    study's loop, with its optional computation delay), metrics from the samples. A robot
    controller's reference inputs keep the values the run set before initialisation."""

    def __init__(self, controller_path: str, plant_path: str):
        self.ctrl = _Instance(controller_path, "controller")
        self.plant = _Instance(plant_path, "plant")
        self.n = _joints(self.ctrl, "q[{i}]", "input")

    def run(self, run: dict) -> dict:
        c, p = self.ctrl, self.plant
        for s in (c, p):
            s.reset()
            s.fmu.setupExperiment(startTime=0.0, stopTime=run["stop_time"])
        # In the spec's order, like ftc.master.closed_loop: preset, then the rest.
        for name, kind, value in run["settings"]:
            part, _, var = name.partition(".")
            (c if part == "controller" else p).set([(var, kind, value)])
        for s in (c, p):
            s.fmu.enterInitializationMode()
        n = self.n
        q, tau_names = _names("q[{i}]", n), _names("tau[{i}]", n)
        c.fmu.setReal(c.vrs(q), p.fmu.getReal(p.vrs(q)))
        for s in (c, p):
            s.fmu.exitInitializationMode()
        h = run["step"]
        steps = int(round(run["stop_time"] / h))
        plant_log, ctrl_log = master.run_loop(
            _AsSlave(c),
            _AsSlave(p),
            p.vrs(q + _names("q_true[{i}]", n)),
            c.vrs(q),
            c.vrs(tau_names + _names("q_des[{i}]", n)),
            p.vrs(tau_names),
            h,
            steps,
            delay=run["delay"],
        )
        t = np.arange(steps + 1) * h
        e, tau = (plant_log[:, n : 2 * n] - ctrl_log[:, n : 2 * n]).T, ctrl_log[:, 0:n].T
        return metrics.sample_metrics(t, e, tau, **run["monitor"], fault_onset=run["fault_onset"])

    def free(self):
        self.ctrl.free()
        self.plant.free()


class _AsSlave:
    """What run_loop needs of a master.Slave: .fmu, .path."""

    def __init__(self, inst: _Instance):
        self.fmu, self.path = inst.fmu, Path(inst.path)


def _engine(kind: str, paths: tuple):
    engine_key = (kind, paths)
    if engine_key not in _ENGINES:
        _ENGINES[engine_key] = ClosedLoopEngine(*paths) if kind == "closed_loop" else TwoFmuEngine(*paths)
    return _ENGINES[engine_key]


def _drop_engine(kind: str, paths: tuple):
    engine = _ENGINES.pop((kind, paths), None)
    if engine is not None:
        engine.free()


def run_one(run: dict, paths: dict) -> dict:
    """One run on this process's engine: the row's metrics, status and message. An FMI error is the
    row's status, never an exception; the next run resets the instance (a new one after a fatal
    error, or if the reset is refused)."""
    from fmpy.fmi1 import FMICallException

    kind = run["fmu"]
    engine_paths = (paths["closed_loop"],) if kind == "closed_loop" else (paths["controller"], paths["plant"])
    log = messages()
    log.clear()
    t0 = time.perf_counter()
    row = {"run_id": run["run_id"]}
    try:
        per_joint = _engine(kind, engine_paths).run(run)
        row.update(metrics.summarise(per_joint))
        worst = log.worst(1)
        row["status"], row["message"] = (STATUS[worst[0]], worst[1]) if worst else ("OK", "")
    except FMICallException as e:
        worst = log.worst(2)
        row["status"] = STATUS.get(e.status, str(e.status))
        row["message"] = worst[1] if worst else str(e)
        if e.status >= 4:  # after fmi2Fatal only fmi2FreeInstance is legal
            _drop_engine(kind, engine_paths)
    except Exception as e:  # a Python error in this run (not in the sweep): the run's row, a new instance
        row["status"], row["message"] = "exception", f"{type(e).__name__}: {e}"
        _drop_engine(kind, engine_paths)
    row["seconds"] = time.perf_counter() - t0
    return row


def run_batch(shas: dict, runs: list) -> dict:
    """A Dask task: the runs of a batch on this worker, each a row. `shas`: role -> sha256 of the FMU
    shipped by ShipFMUs. Returns the rows and what the worker is (address, pid, RSS)."""
    import psutil

    paths = {}
    for role, sha in shas.items():
        if sha not in _SHIPPED:
            raise RuntimeError(f"the FMU {role} ({sha[:12]}) was not shipped to this worker (ShipFMUs plugin missing)")
        paths[role] = _SHIPPED[sha]
    started = time.time()  # the wall clock, comparable with the client's: when this batch began
    t0, cpu0, thread0 = time.perf_counter(), time.process_time(), time.thread_time()
    rows = [run_one(run, paths) for run in runs]
    cpu, thread = time.process_time() - cpu0, time.thread_time() - thread0
    try:
        from distributed import get_worker

        address = get_worker().address
    except Exception:
        address = ""
    pid = os.getpid()
    for row in rows:
        row["worker"] = f"{address} pid {pid}"
    return {
        "rows": rows,
        "worker": address,
        "pid": pid,
        "rss": psutil.Process().memory_info().rss,
        "started": started,
        "seconds": time.perf_counter() - t0,
        "cpu": cpu,
        "task_cpu": thread,
    }


class ShipFMUs(WorkerPlugin):
    """Writes the sweep's FMUs into each worker's local directory (every worker, the ones that join or
    are restarted later too) and records where: workers need no copy of the project."""

    def __init__(self, files: dict, ignore_sigint: bool = False):
        self.files = files  # sha256 -> (file name, bytes)
        self.ignore_sigint = ignore_sigint
        self.name = "ftc-fmus-" + hashlib.sha256("".join(sorted(files)).encode()).hexdigest()[:12]

    def setup(self, worker):
        base = Path(worker.local_directory) / "ftc-fmus"
        for sha, (filename, data) in self.files.items():
            d = base / sha[:16]
            d.mkdir(parents=True, exist_ok=True)
            target = d / filename
            if not target.exists() or hashlib.sha256(target.read_bytes()).hexdigest() != sha:
                tmp = d / f".{filename}.{os.getpid()}.tmp"
                tmp.write_bytes(data)
                os.replace(tmp, target)
            _SHIPPED[sha] = str(target)
        # Dask's statistical profiler samples the running task's stack every 10 ms; against a task
        # that spends its time in one long C call it costs the worker as much CPU again (measured:
        # 35 runs/s with it, 61 without, on 2 cores). Stopped for the worker's lifetime.
        for name in ("profile", "profile-cycle"):
            pc = worker.periodic_callbacks.pop(name, None)
            if pc is not None:
                pc.stop()
        if self.ignore_sigint and threading.current_thread() is threading.main_thread():
            # A local worker shares the terminal's process group: Ctrl-C is the client's to handle.
            signal.signal(signal.SIGINT, signal.SIG_IGN)


def reload_package(zip_name: str) -> list:
    """After Client.upload_file of the package's zip, which reloads only ftc/__init__.py: every
    module of the package this process had imported, again, from the zip now first on sys.path, so
    that a worker of an earlier sweep runs this sweep's code. Their process state (_MESSAGES,
    _ENGINES, _SHIPPED) survives a reload. Returns the reloaded modules' files."""
    import importlib
    import sys

    loaded = sorted(n for n in sys.modules if n == "ftc" or n.startswith("ftc."))
    stale = [n for n in loaded if zip_name not in (getattr(sys.modules[n], "__file__", "") or "")]
    for name in stale:
        importlib.reload(sys.modules[name])
    return [sys.modules[n].__file__ for n in stale]
