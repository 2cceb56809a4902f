"""Reliability through real importers: FMU state across processes, load/unload
cycles, and the logger through fmpy's native logger proxy."""

import ctypes
import json
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy import extract, read_model_description
from fmpy.fmi1 import printLogMessage
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE

from trackedstation import Station

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = ["hull.z", "hull.a", "arm.angle", "track.force", "ride.awRms", "energy.dissipated"]


CONTINUE = textwrap.dedent(
    """
    import json, sys
    from trackedstation import Station
    fmu, state_file, params = sys.argv[1], sys.argv[2], json.loads(sys.argv[3])
    s = Station(fmu, params=params)
    with open(state_file, "rb") as fh:
        state = s.fmu.deSerializeFMUstate(fh.read())
    s.fmu.setFMUstate(state)
    s.t = 0.5
    rows = s.run({out!r}, 1.0, 0.005)[1:, 1:]
    print(json.dumps([[x.hex() for x in r] for r in rows]))
    """
)


@pytest.mark.parametrize("params", [{"road.speed": 8.0}, {"road.profile": 3, "road.isoClass": 5, "road.speed": 12.0}])
def test_serialized_state_continues_bit_for_bit_in_a_new_process(fmu_path, tmp_path, params):
    s = Station(fmu_path, params=params)
    s.run(OUT, 0.5, 0.005)
    state = s.fmu.getFMUstate()
    blob = s.fmu.serializeFMUstate(state)
    (tmp_path / "state.bin").write_bytes(bytes(blob))
    here = s.run(OUT, 1.0, 0.005)[1:, 1:]
    s.fmu.freeFMUstate(state)
    s.close()
    code = CONTINUE.format(out=OUT)
    p = subprocess.run([sys.executable, "-c", code, fmu_path, str(tmp_path / "state.bin"), json.dumps(params)], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    there = np.array([[float.fromhex(x) for x in r] for r in json.loads(p.stdout)])
    assert there.shape == here.shape
    assert (there.view(np.uint64) == here.view(np.uint64)).all()
    # a corrupted copy is refused in the new process
    bad = bytearray(blob)
    bad[len(bad) // 3] ^= 0xFF
    (tmp_path / "bad.bin").write_bytes(bytes(bad))
    p = subprocess.run([sys.executable, "-c", code, fmu_path, str(tmp_path / "bad.bin"), json.dumps(params)], capture_output=True, text=True, timeout=120)
    assert p.returncode != 0 and "deSerializeFMUstate" in p.stderr


def rss_kib():
    with open("/proc/self/status") as fh:
        for line in fh:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise RuntimeError("no VmRSS")


def test_load_run_free_unload_200_times(fmu_path, tmp_path):
    """200 cycles of dlopen, instantiate, run 0.5 s, free, dlclose through bare ctypes:
    identical results, the library really unmapped, and resident memory flat within 1 MiB
    after a warm-up. (Statics that own heap memory would leak at every unload: the FMU keeps
    none.)"""
    import _ctypes
    import zipfile

    from fmpy.fmi2 import fmi2CallbackFunctions

    with zipfile.ZipFile(fmu_path) as z:
        z.extractall(tmp_path)
    so = str(tmp_path / "binaries" / "linux64" / "TrackedStation.so")
    md = read_model_description(fmu_path)
    vrs = (ctypes.c_uint * len(OUT))(*[v.valueReference for v in md.modelVariables if v.name in OUT])
    callbacks = fmi2CallbackFunctions()  # no logger
    first, rss = None, []
    for cycle in range(200):
        lib = ctypes.CDLL(so)
        lib.fmi2Instantiate.restype = ctypes.c_void_p
        c = ctypes.c_void_p(lib.fmi2Instantiate(b"cycle", 1, md.guid.encode(), b"", ctypes.byref(callbacks), 0, 0))
        assert c.value
        d = ctypes.c_double
        assert lib.fmi2SetupExperiment(c, 0, d(0), d(0), 0, d(0)) == 0
        assert lib.fmi2EnterInitializationMode(c) == 0 and lib.fmi2ExitInitializationMode(c) == 0
        t = 0.0
        for _ in range(100):
            assert lib.fmi2DoStep(c, d(t), d(0.005), 1) == 0
            t += 0.005
        values = (ctypes.c_double * len(OUT))()
        assert lib.fmi2GetReal(c, vrs, len(OUT), values) == 0
        lib.fmi2FreeInstance(c)
        handle = lib._handle
        del lib
        _ctypes.dlclose(handle)
        with open("/proc/self/maps") as fh:
            assert so not in fh.read(), "the library stayed mapped"
        first = first or list(values)
        assert list(values) == first, f"cycle {cycle}"
        rss.append(rss_kib())
    growth = max(rss[20:]) - rss[20]
    assert growth < 1024, f"resident memory grew by {growth} KiB over 180 cycles"


def test_logger_through_fmpy_keeps_percent_and_escapes_hash(fmu_path):
    """fmpy's native proxy formats the message as printf would: `%` and `%s` arrive intact.
    `#` arrives doubled, FMI 2.0's escape for a literal `#` (fmpy does not undo it)."""
    from fmpy.logging import addLoggerProxy

    md = read_model_description(fmu_path)
    assert {c.name for c in md.logCategories} >= {"logEvents", "logStatusWarning", "logStatusDiscard", "logStatusError", "logStatusFatal", "logAll"}
    received = []

    def logger(env, name, status, category, message):
        received.append((status, category.decode(), message.decode()))

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(logger)
    from fmpy.fmi2 import defaultCallbacks

    callbacks.allocateMemory = defaultCallbacks.allocateMemory
    callbacks.freeMemory = defaultCallbacks.freeMemory
    addLoggerProxy(ctypes.byref(callbacks))
    try:
        _logger_through_proxy(fmu_path, md, callbacks, received)
    finally:
        # fmpy's proxy keeps ONE global Python target: point it back at fmpy's own printer,
        # held for the whole process, before this test's logger is freed. (Without this, a
        # later FMU on fmpy's default callbacks that logs calls a freed thunk: it crashed
        # the test run once.)
        restore = fmi2CallbackFunctions()
        restore.logger = fmi2CallbackLoggerTYPE(printLogMessage)
        addLoggerProxy(ctypes.byref(restore))
        _KEEP_ALIVE.append(restore)


_KEEP_ALIVE = []


def _logger_through_proxy(fmu_path, md, callbacks, received):
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu_path), modelIdentifier="TrackedStation", instanceName="logged")
    fmu.instantiate(callbacks=callbacks, loggingOn=True)
    with pytest.raises(FMICallException):
        fmu.setDebugLogging(True, ["50% of #3 %s"])
    assert received, "the error reached the logger"
    status, category, message = received[-1]
    assert status == 3 and category == "logStatusError"
    assert "50% of" in message and "%s" in message
    assert message.replace("##", "#").count('"50% of #3 %s"') == 1, message
    # logging off: nothing at all reaches the logger
    fmu.reset()
    fmu.setDebugLogging(False, [])
    n = len(received)
    with pytest.raises(FMICallException):
        fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    assert len(received) == n
    fmu.freeInstance()
