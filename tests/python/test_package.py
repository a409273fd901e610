"""The Python side as a package: `ftc` imports without cycles (module-level and deferred imports
alike), the library imports no study, nothing edits sys.path or finds files from the package's own
place in the checkout, python/ holds the package alone, the dependency ranges of pyproject.toml
take requirements.txt's pins, and the package installed (not editable) into a fresh venv outside
the checkout runs the master, the SSP runners and a sweep on FMUs copied to a temporary folder."""

from __future__ import annotations

import ast
import os
import shutil
import subprocess
import sys
import tomllib
import venv
from pathlib import Path

import pytest
from packaging.requirements import Requirement

import packaged

ROOT = packaged.CHECKOUT
PACKAGE = ROOT / "python" / "ftc"
TREES = [ROOT / "python", ROOT / "tests" / "python", ROOT / "bench", ROOT / "examples"]


def module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports_of(path: Path, modules: set) -> set:
    """The package's modules that `path` imports, anywhere in it (in a function too)."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            # `from ftc.sweep import metrics` imports the submodule ftc.sweep.metrics.
            names = [f"{node.module}.{a.name}" for a in node.names] + [node.module]
        else:
            continue
        found.update(n for n in names if n in modules)
    return found


def import_graph() -> dict:
    files = {module_name(p): p for p in PACKAGE.rglob("*.py")}
    return {m: imports_of(p, set(files)) - {m} for m, p in files.items()}


def test_the_package_has_no_import_cycle():
    graph = import_graph()
    assert {"ftc.master", "ftc.paths", "ftc.archive", "ftc.sweep.spec", "ftc.studies.reproduce"} <= set(graph)
    assert graph["ftc.sweep.client"], "the graph sees imports"
    cycles, state = [], {}

    def visit(m, trail):
        state[m] = "open"
        for n in sorted(graph[m]):
            if state.get(n) == "open":
                cycles.append(trail[trail.index(n) :] + [n])
            elif n not in state:
                visit(n, trail + [n])
        state[m] = "done"

    for m in sorted(graph):
        if m not in state:
            visit(m, [m])
    assert not cycles, cycles


def test_the_library_imports_no_study():
    graph = import_graph()
    library = [m for m in graph if not m.startswith("ftc.studies")]
    assert "ftc.master" in library and "ftc.sweep.worker" in library
    offenders = {m: sorted(n for n in graph[m] if n.startswith("ftc.studies")) for m in library}
    assert not {m: n for m, n in offenders.items() if n}, offenders


def test_nothing_edits_sys_path():
    """Imports resolve through the installed package, not by path edits (sys.path.insert & co.)."""
    offenders = []
    for tree in TREES:
        for path in tree.rglob("*.py"):
            for node in ast.walk(ast.parse(path.read_text())):
                if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute):
                    target = node.func.value
                elif isinstance(node, (ast.Assign, ast.AugAssign)):
                    target = node.targets[0] if isinstance(node, ast.Assign) else node.target
                else:
                    continue
                if ast.unparse(target) == "sys.path":
                    offenders.append(f"{path.relative_to(ROOT)}:{node.lineno}: {ast.unparse(node)}")
    assert not offenders, offenders


def test_no_module_finds_files_from_where_the_package_lies():
    """No `Path(__file__)...parents[k]` or `.parent.parent` of a module's own __file__ in ftc: an
    installed package lies in site-packages, far from any checkout; ftc.paths finds the FMUs (its
    environment variables, or the working directory's checkout). (Another package's __file__, as
    pinocchio's to find example-robot-data beside it, is that package's business.)"""
    offenders = []
    for path in PACKAGE.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if not isinstance(node, (ast.Subscript, ast.Attribute)):
                continue
            own = any(isinstance(n, ast.Name) and n.id == "__file__" for n in ast.walk(node))
            text = ast.unparse(node)
            if own and (".parents" in text or ".parent.parent" in text):
                offenders.append(f"{path.relative_to(ROOT)}:{node.lineno}: {text}")
    assert not offenders, offenders


# `python -m ftc.studies.<name> --help` for each study, in one interpreter (runpy runs a module as -m does).
HELP = """
import runpy, sys
for study in ("reproduce", "tuning", "robots", "survey"):
    sys.argv = [f"ftc.studies.{study}", "--help"]
    try:
        runpy.run_module(f"ftc.studies.{study}", run_name="__main__", alter_sys=True)
    except SystemExit as e:
        assert e.code == 0, (study, e.code)
    else:
        raise AssertionError(f"{study}: --help did not exit")
"""


def test_python_holds_the_package_alone_and_the_studies_run_as_modules():
    assert sorted(p.name for p in (ROOT / "python").iterdir() if p.name != "__pycache__") == ["ftc"]
    r = subprocess.run([sys.executable, "-c", HELP], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.count("usage:") == 4, r.stdout


def test_the_declared_dependencies_take_the_pinned_versions():
    """Every range pyproject.toml declares (the library and each extra) holds the version
    requirements.txt pins, and names a package it pins: `pip install .` next to the pins resolves."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    pins = {}
    for line in (ROOT / "requirements.txt").read_text().splitlines():
        line = line.split("#")[0].strip()
        if line:
            r = Requirement(line)
            pins[r.name.lower()] = next(iter(r.specifier)).version
    declared = [Requirement(d) for d in project["dependencies"]]
    for extra, requirements in project["optional-dependencies"].items():
        declared += [Requirement(d) for d in requirements if not d.startswith(project["name"])]
        assert requirements, extra
    assert {"sweep", "hosts", "dev"} <= set(project["optional-dependencies"])
    for r in declared:
        assert r.name.lower() in pins, f"{r} is not pinned in requirements.txt"
        assert r.specifier.contains(pins[r.name.lower()]), f"{r} does not take the pinned {pins[r.name.lower()]}"
    assert {"fmpy", "numpy"} <= {Requirement(d).name for d in project["dependencies"]}


def test_a_worker_of_an_earlier_sweep_reloads_the_shipped_package(tmp_path):
    """What ship_package does on a worker that imported the package before (an earlier sweep of a
    long-lived cluster): Client.upload_file puts the zip first on sys.path and reloads ftc alone;
    reload_package then brings every loaded ftc module from the zip, keeping the process state."""
    from ftc.sweep.client import package_zip

    name, data = package_zip()
    assert package_zip() == (name, data), "the same sources give the same zip, and so the same name"
    (tmp_path / name).write_bytes(data)
    script = (
        "import sys, importlib\n"
        "from ftc.sweep import metrics, worker\n"
        "state = worker._SHIPPED\n"
        "state['sha'] = 'kept'\n"
        f"sys.path.insert(0, {str(tmp_path / name)!r})\n"
        "importlib.reload(importlib.import_module('ftc'))  # what distributed's import_file does\n"
        f"reloaded = worker.reload_package({name!r})\n"
        "assert 'ftc/sweep/metrics.py' in ''.join(reloaded) and 'ftc/sweep/worker.py' in ''.join(reloaded)\n"
        "assert all(m.__file__.startswith(sys.path[0]) for n, m in sys.modules.items() if n.startswith('ftc'))\n"
        "assert worker._SHIPPED is state and state['sha'] == 'kept', 'the process state survives'\n"
        "print(metrics.__file__)\n"
    )
    r = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == str(tmp_path / name / "ftc" / "sweep" / "metrics.py")


# ------------------------------------------------------------------------------------------------
# Installed outside the checkout
# ------------------------------------------------------------------------------------------------

# What the installed package runs, in a folder of its own, on FMUs it is pointed at. Each result is
# compared with the same call in this (editable, checkout) process.
OUTSIDE = r"""
import json, sys
from pathlib import Path
import ftc, numpy as np
from ftc import master, paths, ssp

fmus, out = Path(sys.argv[1]), {}
out["ftc"] = ftc.__file__
out["checkout"] = str(paths.checkout())
# The master: explicit FMUs, then the defaults of FTC_FMU_DIR; a robot of 6 joints alike.
explicit = master.closed_loop(stop_time=2.0, controller_fmu=fmus / "fmu" / "ArmController.fmu",
                              plant_fmu=fmus / "fmu" / "ArmPlant.fmu")
out["explicit"] = explicit.rmse(start=1.0).tolist()
out["default"] = master.closed_loop(stop_time=2.0).rmse(start=1.0).tolist()
ur5 = master.closed_loop(law="Proposed", fault="none", stop_time=0.5, controller_fmu=paths.fmu("UR5", "controller"),
                         plant_fmu=paths.fmu("UR5", "plant"), controller_values={"reference": 2})
out["ur5"] = [ur5.joints, ur5.tracking_rmse().tolist()]
out["presets"] = master.presets()
# The SSP runners on the SSPs of FTC_SSP_DIR.
out["fmpy"] = ssp.rmse(ssp.simulate(None, "case2_jacobi", stop_time=1.0), start=0.5).tolist()
out["libcosim"] = ssp.rmse(ssp.simulate_libcosim(ssp.archive("case2_jacobi"), stop_time=1.0), start=0.5).tolist()
out["ecos"] = ssp.rmse(ssp.simulate_ecos(ssp.archive("case2_jacobi"), stop_time=1.0), start=0.5).tolist()
print(json.dumps(out))
"""
SPEC = """
name = "outside"
stop_time = 1.0
[monitor]
start = 0.5
[grid]
"controller.law" = ["CTC", "Proposed"]
"plant.fault" = ["none", "abrupt"]
"plant.abrupt.Tf[1]" = [0.6]
"""


def copy_fmus(to: Path) -> Path:
    """The paper's FMUs, the UR5's and the paper's SSPs in the packager's layout under `to`."""
    for name in ("ArmController", "ArmPlant", "ArmClosedLoop", "UR5Controller", "UR5Plant"):
        (to / "fmu").mkdir(parents=True, exist_ok=True)
        shutil.copy(packaged.FMU_DIR / f"{name}.fmu", to / "fmu")
    (to / "ssp").mkdir()
    for name in ("ArmLoop", "ArmLoop_case2_jacobi"):
        shutil.copy(packaged.SSP_DIR / f"{name}.ssp", to / "ssp")
    return to


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """A fresh venv outside the checkout with ftc-fmu installed into it: a wheel built here from a
    copy of the checkout's pyproject.toml, README.md and python/ (so that the build leaves nothing
    in the checkout), installed with the venv's own pip (the files copied into its site-packages).
    Its third-party packages are this venv's, reached through a .pth path entry (the tests use no
    network); the editable install of this venv is not among them (a path entry's own .pth files
    are not read), so `import ftc` can only find the copy. Returns (its python, a folder to work in)."""
    where = tmp_path_factory.mktemp("outside")
    source = where / "source"
    shutil.copytree(ROOT / "python", source / "python", ignore=shutil.ignore_patterns("__pycache__"))
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / name, source)
    wheel = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation", "--disable-pip-version-check",
         "-w", str(where / "dist"), str(source)], capture_output=True, text=True, cwd=where,
    )  # fmt: skip
    assert wheel.returncode == 0, wheel.stdout + wheel.stderr
    (built,) = (where / "dist").glob("ftc_fmu-*.whl")
    env_dir = where / "venv"
    venv.EnvBuilder(with_pip=True).create(env_dir)
    python = env_dir / "bin" / "python"
    site = Path(
        subprocess.run([python, "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"], capture_output=True,
                       text=True, check=True).stdout.strip()
    )  # fmt: skip
    ours = next(p for p in map(Path, sys.path) if p.name == "site-packages" and p.is_dir())
    (site / "pinned.pth").write_text(f"{ours}\n")
    install = subprocess.run(
        [python, "-m", "pip", "install", "-q", "--no-deps", "--disable-pip-version-check", str(built)],
        capture_output=True,
        text=True,
        cwd=where,
    )
    assert install.returncode == 0, install.stdout + install.stderr
    # The declared dependencies resolve against the pinned packages (pip check reads them all).
    check = subprocess.run([python, "-m", "pip", "check"], capture_output=True, text=True, cwd=where)
    assert "ftc-fmu" not in check.stdout, check.stdout
    work = where / "work"
    work.mkdir()
    return python, work


def outside_env(fmus: Path, **more) -> dict:
    env = {k: v for k, v in os.environ.items() if not k.startswith("FTC_") and k != "PYTHONPATH"}
    return {**env, "FTC_FMU_DIR": str(fmus / "fmu"), "FTC_SSP_DIR": str(fmus / "ssp"), **more}


@pytest.mark.slow  # a venv, pip, and libcosim and ecos unpacking SSPs: about a minute
def test_the_package_installed_outside_the_checkout_runs_the_master_and_the_ssp_runners(installed, tmp_path):
    from ftc import master, paths, ssp

    python, work = installed
    fmus = copy_fmus(tmp_path / "fmus")
    r = subprocess.run(
        [python, "-c", OUTSIDE, str(fmus)], capture_output=True, text=True, cwd=work, env=outside_env(fmus), timeout=600
    )
    assert r.returncode == 0, r.stderr
    import json

    got = json.loads(r.stdout.splitlines()[-1])
    assert Path(got["ftc"]).is_relative_to(python.parents[1]) and got["checkout"] == "None", got
    here = master.closed_loop(stop_time=2.0).rmse(start=1.0).tolist()
    assert got["explicit"] == got["default"] == here, "the same FMUs, the same run, bit for bit"
    assert got["ur5"][0] == 6 and len(got["ur5"][1]) == 6
    assert got["presets"] == master.presets()
    assert got["fmpy"] == ssp.rmse(ssp.simulate(None, "case2_jacobi", stop_time=1.0), start=0.5).tolist()
    assert got["libcosim"] == ssp.rmse(ssp.simulate_libcosim(ssp.archive("case2_jacobi"), stop_time=1.0), 0.5).tolist()
    assert got["ecos"] == ssp.rmse(ssp.simulate_ecos(ssp.archive("case2_jacobi"), stop_time=1.0), 0.5).tolist()
    assert not (work / "results").exists() and paths.checkout() == ROOT


@pytest.mark.slow  # a LocalCluster
def test_the_package_installed_outside_the_checkout_runs_a_sweep(installed, tmp_path):
    python, work = installed
    fmus = copy_fmus(tmp_path / "fmus")
    spec = work / "outside.toml"
    spec.write_text(SPEC)
    env = outside_env(fmus, FTC_RESULTS_DIR=str(tmp_path / "results"))
    r = subprocess.run(
        [python, "-m", "ftc.sweep", str(spec), "--workers", "1", "--no-progress"],
        capture_output=True,
        text=True,
        cwd=work,
        env=env,
        timeout=600,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    out = tmp_path / "results" / "sweeps" / "outside"
    import pyarrow.parquet as pq

    rows = pq.read_table(out / "runs.parquet").to_pydict()
    assert len(rows["run_id"]) == 4 and set(rows["status"]) == {"OK"}, rows["message"]
    assert sorted(set(rows["law"])) == ["CTC", "Proposed"] and (out / "summary.md").is_file()
