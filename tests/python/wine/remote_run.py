"""One fmpy run of a win64-only FMU through its remoting server under wine, in a process of its
own: `python remote_run.py FMU KWARGS_JSON OUT_NPY` writes simulate_fmu's result to OUT_NPY.

fmpy 0.3.32's Linux remoting client never deletes its RPC client in fmi2FreeInstance, and fmpy
unloads the library right after: the RPC client's thread is left running in unmapped code and
crashes the process at some later point (seen at the second run in one process, in fmpy's own
clean-up). Here the library stays loaded, and the process ends as soon as the result is saved.
Its pid is the client that tests/python/wine/wine64 watches: when it is gone, so is the server."""

import json
import os
import sys

import numpy as np
from fmpy import simulate_fmu
from fmpy.fmi2 import FMU2Slave

fmu, kwargs, out = sys.argv[1], json.loads(sys.argv[2]), sys.argv[3]
os.environ["FTC_WINE_CLIENT_PID"] = str(os.getpid())
FMU2Slave.freeLibrary = lambda self: None
np.save(out, simulate_fmu(fmu, remote_platform="win64", **kwargs))
sys.stdout.flush()
sys.stderr.flush()
os._exit(0)
