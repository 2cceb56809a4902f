"""One station: an instance driven step by step (`Station`), and a whole simulation with
named parameters and roads (`simulate`), through fmpy's FMI 2.0 co-simulation interface.

Names are the FMU's variables (docs/variables.md), in SI units: lengths in m, pressures in
Pa (absolute), angles in rad, time in s."""

from __future__ import annotations

import ctypes
import itertools
import shutil

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import printLogMessage
from fmpy.fmi2 import FMU2Slave, defaultCallbacks, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.logging import addLoggerProxy

from trackedstation import _fmus

#: the outputs `simulate` records unless told otherwise
OUTPUTS = ("road.z", "hull.z", "hull.a", "wheel.z", "wheel.travel", "arm.angle", "track.force", "hsu.gasPressure", "ride.awRms")

#: named roads: the `road.*` parameters of each (road.profile: input 0, sine 1, bump 2,
#: random 3, halfRound 4)
ROADS = {
    "bump": {"road.profile": 2},
    "sine": {"road.profile": 1},
    "random": {"road.profile": 3},
    "halfRound": {"road.profile": 4},
}


# fmpy's native logger proxy (which formats the FMU's variadic messages) forwards to ONE
# Python function per process, the one registered last. The package registers one that lives
# as long as the process and sorts the messages by instance name; a message of an instance
# that is not a Station is printed as fmpy's default logger does.
_MESSAGES: dict[str, list[str]] = {}
_SERIAL = itertools.count(1)


def _dispatch(env, instance, status, category, message):
    box = _MESSAGES.get(instance.decode(errors="replace") if instance else "")
    if box is None:
        printLogMessage(env, instance, status, category, message)
    elif status >= 1:
        box.append(message.decode(errors="replace").replace("##", "#"))


_THUNK = fmi2CallbackLoggerTYPE(_dispatch)
_CALLBACKS = fmi2CallbackFunctions()


def _callbacks() -> fmi2CallbackFunctions:
    """The package's callbacks, registered again as the proxy's target (other code may have
    registered its own since)."""
    _CALLBACKS.logger = _THUNK
    _CALLBACKS.allocateMemory = defaultCallbacks.allocateMemory
    _CALLBACKS.freeMemory = defaultCallbacks.freeMemory
    addLoggerProxy(ctypes.byref(_CALLBACKS))
    return _CALLBACKS


class FMUError(RuntimeError):
    """A call the FMU refused: the message is the FMU's own (what it logged last), and
    `messages` holds every warning and error it logged."""

    def __init__(self, message: str, messages: list[str]):
        super().__init__(message)
        self.messages = messages


class Station:
    """One co-simulation instance of the station FMU, initialised with `params` (variable
    name → value) at `start` s, stepped by `step(h)`. `close()` frees it."""

    def __init__(self, fmu_path=None, params=None, tolerance=None, start=0.0, stop=None, inputs=None, name="station"):
        fmu_path = fmu_path or _fmus.fmu("fmi2")
        self.md = read_model_description(fmu_path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.units = {v.name: v.unit or v.declaredType and v.declaredType.unit or "" for v in self.md.modelVariables}
        self.dir = extract(fmu_path)
        self.messages: list[str] = []
        self.name = f"{name}.{next(_SERIAL)}"
        _MESSAGES[self.name] = self.messages
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir, modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=self.name)
        self.fmu.instantiate(loggingOn=False, callbacks=_callbacks())
        try:
            self.fmu.setupExperiment(tolerance=tolerance, startTime=start, stopTime=stop)
            self.set(params or {})
            self.set(inputs or {})
            self.fmu.enterInitializationMode()
            self.fmu.exitInitializationMode()
        except Exception as e:
            error = self._error(e)
            self.close()
            raise error from None
        self.t = start

    def _error(self, e: Exception) -> Exception:
        """The FMU's reason for a refused call, or `e` itself when it is not the FMU's."""
        if type(e).__name__ != "FMICallException" and type(e) is not Exception:
            return e
        return FMUError(self.messages[-1] if self.messages else str(e), list(self.messages))

    def set(self, values):
        """Set variables by name (Real or Integer/enumeration)."""
        for name, value in values.items():
            if name not in self.vr:
                raise KeyError(f"the FMU has no variable {name!r} (docs/variables.md lists them)")
            if self.types[name] == "Real":
                self.fmu.setReal([self.vr[name]], [float(value)])
            else:
                self.fmu.setInteger([self.vr[name]], [int(value)])

    def get(self, names):
        """The Real variables' values, in the order of `names`."""
        return self.fmu.getReal([self.vr[n] for n in names])

    def step(self, h):
        try:
            self.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        except Exception as e:
            raise self._error(e) from None
        self.t += h

    def run(self, names, t_end, h, progress=None):
        """Step to `t_end` in steps of `h`; the rows (t, *names) at every communication
        point, from the current one. The time of step k is t0 + k·h (no accumulated
        rounding). `progress(n)` is called every 1 000 steps with the steps done since."""
        rows = [[self.t, *self.get(names)]]
        n = int(round((t_end - self.t) / h))
        t0 = self.t
        for k in range(1, n + 1):
            try:
                self.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=t0 + k * h - self.t)
            except Exception as e:
                raise self._error(e) from None
            self.t = t0 + k * h
            rows.append([self.t, *self.get(names)])
            if progress is not None and k % 1000 == 0:
                progress(1000)
        if progress is not None and n % 1000:
            progress(n % 1000)
        return np.array(rows)

    def close(self):
        """Terminate (when the instance allows it) and free the instance."""
        try:
            self.fmu.terminate()
        except Exception:
            pass  # an instance in the error state cannot terminate; it is freed all the same
        self.fmu.freeInstance()
        _MESSAGES.pop(self.name, None)
        shutil.rmtree(self.dir, ignore_errors=True)


class Result(dict):
    """A simulation's recorded signals: `result[name]` is a numpy array over `result["time"]`
    (s), in the unit `result.units[name]` (SI, as the FMU declares it)."""

    def __init__(self, signals: dict, units: dict):
        super().__init__(signals)
        self.units = units

    @property
    def time(self) -> np.ndarray:
        """The communication points (s)."""
        return self["time"]


def simulate(params=None, road="bump", t_end=None, h=None, outputs=OUTPUTS, tolerance=None, fmu_path=None, progress=False) -> Result:
    """Simulate one station from rest.

    params: variable name → value (docs/variables.md), e.g. {"hsu.chargePressure": 9e6}
        (Pa, absolute), {"hsu.dampingBump": 2e5} (N·s/m).
    road: a name of `ROADS` ("bump", "sine", "random", "halfRound") or a dict of `road.*`
        parameters (e.g. {"road.profile": 3, "road.isoClass": 5, "road.speed": 10.0});
        values in `params` win.
    t_end, h: end time and communication step (s); default the FMU's default experiment
        (10 s, 1 ms).
    outputs: the Real variables to record.
    progress: a tqdm bar per 1 000 steps.

    Returns a `Result`: `result["time"]` (s) and each output, with `result.units`.
    """
    if isinstance(road, str):
        if road not in ROADS:
            raise ValueError(f"unknown road {road!r}: one of {', '.join(ROADS)}, or a dict of road.* parameters")
        road = ROADS[road]
    fmu_path = fmu_path or _fmus.fmu("fmi2")
    md = read_model_description(fmu_path)
    de = md.defaultExperiment
    t_end = float(de.stopTime) if t_end is None else float(t_end)
    h = float(de.stepSize) if h is None else float(h)
    if not (h > 0 and t_end > 0):
        raise ValueError(f"t_end = {t_end} s and h = {h} s must be > 0")
    unknown = [n for n in outputs if n not in {v.name for v in md.modelVariables}]
    if unknown:
        raise KeyError(f"the FMU has no variable {', '.join(map(repr, unknown))} (docs/variables.md lists them)")
    station = Station(fmu_path, params={**road, **(params or {})}, tolerance=tolerance if tolerance is not None else float(de.tolerance))
    try:
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=int(round(t_end / h)), unit="step", desc="station", leave=False)
        rows = station.run(list(outputs), t_end, h, progress=bar.update if bar else None)
        if bar:
            bar.close()
        units = {"time": "s", **{n: station.units.get(n, "") for n in outputs}}
    finally:
        station.close()
    return Result({"time": rows[:, 0], **{n: rows[:, k + 1] for k, n in enumerate(outputs)}}, units)
