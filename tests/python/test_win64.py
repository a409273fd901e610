"""The win64 binaries (binaries/win64/<modelIdentifier>.dll, cross-built with MinGW by `package`):
their export table, and the models run for real under wine through fmpy's remoting, against the
linux64 binaries of the same FMU; and the FMI 3.0 entry points of the same DLL (the FMUs of
target/fmu3 ship it as binaries/x86_64-windows) under wine through a small MinGW-built host,
tests/python/wine/fmi3_host.c, against the FMI 3.0 run on x86_64-linux.

fmpy 0.3.32 runs a win64 FMU on Linux with `simulate_fmu(..., remote_platform='win64')`: its Linux
client starts its win64 server_tcp.exe under `wine64`, which loads the DLL and answers on port
8080. What that needs here, all confined to this module and a wine prefix under target/:

- a `wine64` command (tests/python/wine/wine64; Debian's package has none on PATH), which also
  keeps fmpy's lock file from the server (see the script) and stops the server with the client;
- bcryptprimitives.dll, which Rust's std imports (ProcessPrng) and wine 8.0 lacks: a stand-in
  forwarding to RtlGenRandom (tests/python/wine/bcryptprimitives.c), built here with MinGW;
- an FMU with win64 binaries only, since fmpy refuses remoting for an FMU it could load natively;
- each run in a Python process of its own (tests/python/wine/remote_run.py: fmpy's client crashes
  the process that unloads it), one at a time (the server's port is fixed), and no wine process
  left after any run.

Without a tool (MinGW's objdump, wine64) the tests skip and say which; on CI (CI=true), where
scripts/setup.sh installs them, a missing tool or win64 binary is a failure instead.
"""

import json
import os
import re
import shutil
import socket
import subprocess
import sys
import time
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

import packaged
from ftc import master
from packaged import CHECKOUT as ROOT
from packaged import CLOSED_LOOP as CLOSED_LOOP_FMU
from packaged import CONTROLLER as CONTROLLER_FMU
from packaged import PLANT as PLANT_FMU

FMUS = [CONTROLLER_FMU, PLANT_FMU, CLOSED_LOOP_FMU]
WINE_DIR = ROOT / "tests" / "python" / "wine"
WINEPREFIX = ROOT / "target" / "wine"
SERVER_PORT = 8080  # fmpy's remoting server (rpclib's default port), not configurable
MINGW_GCC = "x86_64-w64-mingw32-gcc"
MINGW_OBJDUMP = "x86_64-w64-mingw32-objdump"


def unavailable(reason):
    if os.environ.get("CI") == "true":
        pytest.fail(f"{reason}; CI runs scripts/setup.sh, which installs it")
    pytest.skip(reason)


def win64_binary(fmu, tmp_path):
    name = f"binaries/win64/{fmu.stem}.dll"
    with zipfile.ZipFile(fmu) as z:
        if name not in z.namelist():
            unavailable(f"{fmu.name} has no {name}: `package` skipped win64 and said why")
        return z.extract(name, tmp_path)


def dll_exports(dll):
    """The names in a PE file's export table, as MinGW's objdump lists them."""
    out = subprocess.run([MINGW_OBJDUMP, "-p", dll], capture_output=True, text=True, check=True).stdout
    table = out.split("[Ordinal/Name Pointer] Table", 1)[1].split("\n\n", 1)[0]
    return set(re.findall(r"^\s*\[\s*\d+\]\s+(\S+)\s*$", table, flags=re.M))


@pytest.mark.parametrize("fmu", FMUS, ids=lambda p: p.stem)
def test_win64_binary_exports_what_the_linux64_one_does(fmu, tmp_path):
    if not shutil.which(MINGW_OBJDUMP):
        unavailable(f"{MINGW_OBJDUMP} is missing (Debian: binutils-mingw-w64-x86-64, with gcc-mingw-w64-x86-64)")
    dll = win64_binary(fmu, tmp_path)
    with zipfile.ZipFile(fmu) as z:
        so = z.extract(f"binaries/linux64/{fmu.stem}.so", tmp_path)
    out = subprocess.run(["nm", "-D", "--defined-only", so], capture_output=True, text=True, check=True).stdout
    linux = {line.split()[-1] for line in out.splitlines() if line.strip()}
    windows = dll_exports(dll)
    # fmi-sys's #[no_mangle] callback_log is the one name that used to leak (scripts/win64-gcc).
    assert "callback_log" not in windows
    assert windows == linux
    # The 34 FMI 2.0 co-simulation functions and the 75 of FMI 3.0 (one library serves both FMUs).
    assert sum(name.startswith("fmi2") for name in windows) == 34
    assert sum(name.startswith("fmi3") for name in windows) == 75 and len(windows) == 109


def port_in_use(port):
    with socket.socket() as s:
        return s.connect_ex(("127.0.0.1", port)) == 0


@pytest.fixture(scope="module")
def wine(tmp_path_factory):
    """The environment of a remoting run under wine: the prefix, the stand-in DLL, the wrapper.
    Yields a function that stops every wine process of the prefix; teardown calls it too."""
    wine64 = next((p for p in ("/usr/lib/wine/wine64", shutil.which("wine64")) if p and os.access(p, os.X_OK)), None)
    if wine64 is None:
        unavailable("wine64 is missing (Debian: apt-get install wine64)")
    wineserver = shutil.which("wineserver") or "/usr/lib/wine/wineserver64"
    if not shutil.which(MINGW_GCC):
        unavailable(f"{MINGW_GCC} is missing (Debian: gcc-mingw-w64-x86-64): it builds the test's bcryptprimitives.dll")
    if port_in_use(SERVER_PORT):
        pytest.fail(
            f"something already listens on 127.0.0.1:{SERVER_PORT}, the port of fmpy's remoting server: stop it"
        )
    env = {
        "WINEPREFIX": str(WINEPREFIX),
        "WINEDEBUG": "-all",
        # No Mono or Gecko installer on a headless machine.
        "WINEDLLOVERRIDES": "mscoree,mshtml=",
        "FTC_WINE64": wine64,
        "FTC_WINE_CLIENT_PID": str(os.getpid()),
        "PATH": f"{WINE_DIR}{os.pathsep}{os.environ['PATH']}",
    }
    full_env = {**os.environ, **env}

    def stop_wine():
        subprocess.run([wineserver, "-k"], env=full_env, capture_output=True, timeout=60)
        deadline = time.monotonic() + 10
        while port_in_use(SERVER_PORT) and time.monotonic() < deadline:
            time.sleep(0.1)

    try:
        # The prefix is made once (about 10 s) and kept; a marker tells a finished one.
        ready = WINEPREFIX / ".ftc-ready"
        if not ready.exists():
            shutil.rmtree(WINEPREFIX, ignore_errors=True)
            WINEPREFIX.mkdir(parents=True)
            subprocess.run([wine64, "wineboot", "--init"], env=full_env, capture_output=True, timeout=300, check=True)
            subprocess.run([wineserver, "-w"], env=full_env, capture_output=True, timeout=300)
            ready.touch()
        dll = tmp_path_factory.mktemp("wine") / "bcryptprimitives.dll"
        subprocess.run(
            [MINGW_GCC, "-shared", "-O2", "-s", "-o", dll, WINE_DIR / "bcryptprimitives.c", "-ladvapi32"],
            check=True,
            capture_output=True,
        )
        shutil.copy(dll, WINEPREFIX / "drive_c" / "windows" / "system32" / "bcryptprimitives.dll")
        with pytest.MonkeyPatch.context() as m:
            for k, v in env.items():
                m.setenv(k, v)
            yield stop_wine
    finally:
        stop_wine()


def win64_only(fmu, tmp_path):
    """A copy of the FMU without binaries/linux64: fmpy remotes only what it cannot load."""
    copy = tmp_path / fmu.name
    with zipfile.ZipFile(fmu) as src, zipfile.ZipFile(copy, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            if not item.filename.startswith("binaries/linux64/"):
                dst.writestr(item, src.read(item))
    return copy


# Short runs that pass through the abrupt fault (moved from 10 s to 1 s) and, for the parts
# alone, through their own dynamics: the controller sees q = 0, the plant tau = 0.
RUNS = {
    "ArmClosedLoop": (CLOSED_LOOP_FMU, {"plant.fault": 2, "plant.abrupt.Tf[1]": 1.0, "plant.abrupt.Tf[2]": 1.0}),
    "ArmPlant": (PLANT_FMU, {"fault": 2, "abrupt.Tf[1]": 1.0, "abrupt.Tf[2]": 1.0}),
    "ArmController": (CONTROLLER_FMU, {}),
}


@pytest.mark.slow
@pytest.mark.parametrize("run", RUNS)
def test_win64_binary_under_wine_matches_linux64(run, wine, tmp_path):
    fmu, values = RUNS[run]
    win64_binary(fmu, tmp_path)  # or skip (fail on CI) without one
    outputs = [
        v.name for v in read_model_description(str(fmu)).modelVariables if v.causality == "output" and v.type == "Real"
    ]
    kwargs = {"stop_time": 2.0, "output_interval": 0.01, "start_values": values, "output": outputs}
    linux = simulate_fmu(str(fmu), remote_platform=None, **kwargs)
    out = tmp_path / "win64.npy"
    try:
        proc = subprocess.run(
            [sys.executable, WINE_DIR / "remote_run.py", win64_only(fmu, tmp_path), json.dumps(kwargs), out],
            capture_output=True,
            text=True,
            timeout=120,
        )
    finally:
        wine()  # the server and wineserver are gone before the next run takes the port
    assert proc.returncode == 0 and out.exists(), (
        f"the remoting run failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
    )
    windows = np.load(out)
    assert np.array_equal(linux["time"], windows["time"]) and len(linux) == 201
    differences = {n: float(np.max(np.abs(windows[n] - linux[n]))) for n in outputs}
    angles = [n for n in outputs if re.search(r"(^|\.)(q|q_true|q_hat|e)\[", n)]
    print(
        f"{run}: largest |win64 - linux64| {max(differences.values()):.3g} ({max(differences, key=differences.get)}), "
        f"of the angles {max(differences[n] for n in angles):.3g} rad"
    )
    for name in outputs:
        assert np.all(np.isfinite(windows[name])), name
        # Angles to 1e-9 rad; everything else to 1e-9 of its own scale (tau reaches ~450 N m).
        scale = 1.0 if name in angles else max(1.0, float(np.max(np.abs(linux[name]))))
        assert differences[name] <= 1e-9 * scale, (name, differences[name])
    # The run went through the fault: the loop's or the plant's fault activation is non-zero.
    kappa = [n for n in outputs if n.endswith("kappa[1]")]
    if kappa:
        assert windows[kappa[0]][-1] > 0


@pytest.mark.slow
def test_fmi3_entry_points_of_the_dll_under_wine_match_x86_64_linux(wine, tmp_path):
    """fmpy's remoting serves FMI 2.0 only: the FMI 3.0 closed loop, through the abrupt fault
    (moved to 1 s), runs in fmi3_host.exe under wine on the x86_64-windows library of the FMI 3.0
    FMUs and is compared with the same loop through python/ftc_master.py on x86_64-linux."""
    with zipfile.ZipFile(packaged.CONTROLLER3) as z:
        name = "binaries/x86_64-windows/ArmController.dll"
        if name not in z.namelist():
            unavailable(f"{packaged.CONTROLLER3.name} has no {name}: `package` skipped win64 and said why")
        dll = z.extract(name, tmp_path)
    host = tmp_path / "fmi3_host.exe"
    subprocess.run([MINGW_GCC, "-O2", "-static", "-o", host, WINE_DIR / "fmi3_host.c"], check=True, capture_output=True)
    c, p = master.Interface(packaged.CONTROLLER3), master.Interface(packaged.PLANT3)
    vr = lambda i, n: str(i.variables[n].valueReference)  # noqa: E731 (an array's, by its first element)
    steps, h = 2000, 1e-3
    windows_path = lambda path: "Z:" + str(path).replace("/", "\\")  # noqa: E731 (wine's Z: is /)
    args = [
        windows_path(dll),
        c.description.instantiationToken,
        p.description.instantiationToken,
        str(steps),
        repr(h),
        vr(p, "q[1]"),
        vr(p, "tau[1]"),
        vr(c, "q[1]"),
        vr(c, "tau[1]"),
        vr(p, "fault"),
        "2",
        vr(p, "abrupt.Tf[1]"),
        "1.0",
    ]
    try:
        proc = subprocess.run([shutil.which("wine64"), host, *args], capture_output=True, text=True, timeout=300)
    finally:
        wine()
    assert proc.returncode == 0, (
        f"fmi3_host.exe failed ({proc.returncode}):\n{proc.stdout[-2000:]}\n{proc.stderr[-3000:]}"
    )
    windows = np.array([[float.fromhex(x) for x in line.split()] for line in proc.stdout.splitlines() if line.strip()])
    assert windows.shape == (steps + 1, 4)
    run = master.simulate(
        packaged.CONTROLLER3,
        packaged.PLANT3,
        stop_time=steps * h,
        h=h,
        plant_values={"fault": 2, "abrupt.Tf[1]": 1.0, "abrupt.Tf[2]": 1.0},
        record={"plant": ["q[1]", "q[2]"], "controller": ["tau[1]", "tau[2]"]},
    )
    linux = np.column_stack([run.plant["q[1]"], run.plant["q[2]"], run.controller["tau[1]"], run.controller["tau[2]"]])
    assert np.all(np.isfinite(windows))
    angles, torques = np.max(np.abs(windows[:, :2] - linux[:, :2])), np.max(np.abs(windows[:, 2:] - linux[:, 2:]))
    print(f"FMI 3.0 under wine: largest |win64 - linux64| of q {angles:.3g} rad, of tau {torques:.3g} N m")
    assert angles <= 1e-9
    assert torques <= 1e-9 * max(1.0, float(np.max(np.abs(linux[:, 2:]))))
    # Not a loop standing still: the torque swings by tens of N m on the way through the fault.
    assert np.ptp(windows[:, 2]) > 10.0
