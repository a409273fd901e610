"""The strict FMI layer as a host sees it through fmpy: errors are exceptions, never crashes."""

import subprocess
import zipfile
from ctypes import byref

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException, printLogMessage
from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.logging import addLoggerProxy

from ftc import master
from ftc.master import Slave
from packaged import CLOSED_LOOP as CLOSED_LOOP_FMU
from packaged import CONTROLLER as CONTROLLER_FMU
from packaged import PLANT as PLANT_FMU

# The 34 functions of FMI 2.0 co-simulation (fmi2FunctionTypes.h without the ME-only ones).
FMI2_CS_FUNCTIONS = {
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
}
# The 75 functions of FMI 3.0 (fmi3Functions.h): all exported, those that do not apply refuse.
FMI3_FUNCTIONS = {
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
}


@pytest.mark.parametrize("fmu", [CONTROLLER_FMU, PLANT_FMU, CLOSED_LOOP_FMU], ids=lambda p: p.stem)
def test_binary_exports_exactly_the_fmi2_and_fmi3_functions(fmu, tmp_path):
    # One library serves the FMI 2.0 and the FMI 3.0 FMU of a model (target/fmu3).
    with zipfile.ZipFile(fmu) as z:
        so = z.extract(f"binaries/linux64/{fmu.stem}.so", tmp_path)
    out = subprocess.run(["nm", "-D", "--defined-only", so], capture_output=True, text=True, check=True).stdout
    symbols = {line.split()[-1] for line in out.splitlines() if line.strip()}
    assert len(FMI3_FUNCTIONS) == 75
    assert symbols == FMI2_CS_FUNCTIONS | FMI3_FUNCTIONS


class Recorder:
    """A host logger. fmpy's native proxy formats the variadic message for it, but keeps the
    Python callback in one process-wide slot, shared with fmpy's default callbacks: the
    `recorder` fixture therefore puts fmpy's own printer back afterwards, and every callback
    stays referenced for the whole session so that no instance can call a freed one."""

    alive = []

    def __init__(self, log=None):
        self.messages = []
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(log or self._log)
        addLoggerProxy(byref(self.callbacks))
        Recorder.alive.append(self)

    def _log(self, env, instance, status, category, message):
        self.messages.append((status, category.decode(), message.decode()))


@pytest.fixture
def recorder():
    r = Recorder()
    yield r
    Recorder(log=printLogMessage)  # fmpy's default printer owns the slot again


def ready(fmu, name, logger=None, **values):
    return Slave(fmu, name, logger=logger.callbacks if logger else None).initialise(values)


def test_illegal_sequences_raise_instead_of_crashing(recorder):
    log = recorder
    s = Slave(PLANT_FMU, "illegal", logger=log.callbacks)
    with pytest.raises(FMICallException) as e:
        s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
    assert e.value.status == 3
    assert log.messages[-1] == (3, "logStatusError", "fmi2DoStep: illegal call in state Instantiated")
    s.fmu.reset()
    s.fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        s.fmu.setReal(s.vrs(["q[1]"]), [1.0])  # an output
    assert "cannot set q[1]" in log.messages[-1][2]
    s.fmu.reset()
    with pytest.raises(FMICallException):
        s.fmu.getReal([12345])
    s.fmu.reset()
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)  # still works
    s.free()


def test_a_percent_sign_in_a_message_reaches_the_host_logger(recorder):
    log = recorder
    s = ready(CONTROLLER_FMU, "percent", logger=log)
    with pytest.raises(FMICallException):
        s.fmu.setDebugLogging(True, ["log100%Done"])
    assert 'unknown log category "log100%Done"' in log.messages[-1][2]
    s.free()


def _trajectory(c, p, t0, steps, h=1e-3):
    out = []
    for k in range(steps):
        t = t0 + k * h
        q = p.fmu.getReal(p.vrs(["q[1]", "q[2]"]))
        c.fmu.setReal(c.vrs(["q[1]", "q[2]"]), q)
        tau = c.fmu.getReal(c.vrs(["tau[1]", "tau[2]"]))
        p.fmu.setReal(p.vrs(["tau[1]", "tau[2]"]), tau)
        c.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        p.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        out.append(q + tau)
    return np.array(out)


def test_fmu_state_round_trips_in_memory_and_serialized():
    c, p = ready(CONTROLLER_FMU, "c"), ready(PLANT_FMU, "p", fault=2)
    _trajectory(c, p, 0.0, 500)
    states = [s.fmu.getFMUstate() for s in (c, p)]
    blobs = [s.fmu.serializeFMUstate(st) for s, st in zip((c, p), states)]
    first = _trajectory(c, p, 0.5, 500)
    for s, st in zip((c, p), states):
        s.fmu.setFMUstate(st)
    assert np.array_equal(_trajectory(c, p, 0.5, 500), first)
    c2, p2 = Slave(CONTROLLER_FMU, "c2"), Slave(PLANT_FMU, "p2")
    for s, blob in zip((c2, p2), blobs):
        s.fmu.setFMUstate(s.fmu.deSerializeFMUstate(blob))
    assert np.array_equal(_trajectory(c2, p2, 0.5, 500), first)
    with pytest.raises(FMICallException):
        p2.fmu.deSerializeFMUstate(blobs[0])  # the controller's bytes
    with pytest.raises(FMICallException):
        p.fmu.deSerializeFMUstate(bytes(blobs[1])[:-3])
    for s, st in zip((c, p), states):
        s.fmu.freeFMUstate(st)
    for s in (c, p, c2, p2):
        s.fmu.reset()
        s.free()


def test_closed_loop_fmu_state_round_trips_at_coarse_steps():
    loop = Slave(CLOSED_LOOP_FMU, "loop").initialise({"plant.fault": 2}, stop_time=30.0)
    names = loop.vrs(["plant.q[1]", "plant.q[2]", "controller.tau[1]"])

    def run(t, steps, h=0.0375):
        out = []
        for k in range(steps):
            loop.fmu.doStep(currentCommunicationPoint=t + k * h, communicationStepSize=h)
            out.append(loop.fmu.getReal(names))
        return np.array(out)

    run(0.0, 200)
    state = loop.fmu.getFMUstate()
    blob = loop.fmu.serializeFMUstate(state)
    first = run(7.5, 100)
    loop.fmu.setFMUstate(state)
    assert np.array_equal(run(7.5, 100), first)
    fresh = Slave(CLOSED_LOOP_FMU, "loop2")
    fresh.fmu.setFMUstate(fresh.fmu.deSerializeFMUstate(blob))
    loop, other = fresh, loop
    assert np.array_equal(run(7.5, 100), first)
    other.fmu.freeFMUstate(state)
    for s in (other, fresh):
        s.free()


def test_reset_replays_like_a_fresh_instance():
    c, p = ready(CONTROLLER_FMU, "c"), ready(PLANT_FMU, "p", fault=1)
    first = _trajectory(c, p, 0.0, 300)
    for s in (c, p):
        s.fmu.reset()
    c.initialise()
    p.initialise({"fault": 1})
    assert np.array_equal(_trajectory(c, p, 0.0, 300), first)
    c.free()
    p.free()


def test_two_interleaved_instances_keep_their_own_parameters():
    alone = {law: master.closed_loop(law=law, fault="abrupt", stop_time=0.5) for law in ("CTC", "Proposed")}
    ca, pa = ready(CONTROLLER_FMU, "ca", law=1), ready(PLANT_FMU, "pa", fault=2)
    cb, pb = ready(CONTROLLER_FMU, "cb", law=3, kp=500.0), ready(PLANT_FMU, "pb", fault=2)
    qa, qb = [], []
    for k in range(500):
        t = k * 1e-3
        for c, p, rec in ((ca, pa, qa), (cb, pb, qb)):
            q = p.fmu.getReal(p.vrs(["q[1]", "q[2]"]))
            rec.append(q)
            c.fmu.setReal(c.vrs(["q[1]", "q[2]"]), q)
            p.fmu.setReal(p.vrs(["tau[1]", "tau[2]"]), c.fmu.getReal(c.vrs(["tau[1]", "tau[2]"])))
            c.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=1e-3)
            p.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=1e-3)
    for law, rec in (("CTC", qa), ("Proposed", qb)):
        ref = np.stack([alone[law].plant["q[1]"], alone[law].plant["q[2]"]], axis=1)[:500]
        assert np.array_equal(np.array(rec), ref), law
    for s in (ca, pa, cb, pb):
        s.free()
