"""One station: an instance driven step by step (`Station`), and a whole simulation with
named parameters and roads (`simulate`), through fmpy's FMI 2.0 co-simulation interface.

Names are the FMU's variables (docs/variables.md), in SI units: lengths in m, pressures in
Pa (absolute), angles in rad, time in s."""

from __future__ import annotations

import ctypes
import itertools
import shutil
from collections.abc import Mapping

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import printLogMessage
from fmpy.fmi2 import FMU2Slave, defaultCallbacks, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.logging import addLoggerProxy

from trackedstation import _checks, _fmus
from trackedstation._checks import MAX_POINTS  # noqa: F401 (the API's limit)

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


_INT32 = (-(2**31), 2**31 - 1)


class Station:
    """One co-simulation instance of the station FMU, initialised with `params` (variable
    name → value) at `start` s, stepped by `step(h)`. `close()` frees it (a second `close()`
    does nothing; any other call on a closed station is a `ValueError`). Also a context
    manager: `with Station(...) as s:` closes it at the end of the block.

    Values are checked before the FMU sees them: a Real is a finite number, an Integer or
    enumeration an integer (never rounded, truncated or wrapped), a Boolean True or False;
    anything else is a `TypeError` or `ValueError` naming the variable, its value and the
    rule. What the FMU refuses (a range, a fixed parameter after initialisation) is an
    `FMUError` with the FMU's message."""

    def __init__(self, fmu_path=None, params=None, tolerance=None, start=0.0, stop=None, inputs=None, name="station"):
        self._closed = True
        fmu_path = _checks.fmu_file("fmu_path", fmu_path or _fmus.fmu("fmi2"))
        start = _checks.real("start", start, unit="s")
        stop = None if stop is None else _checks.real("stop", stop, unit="s")
        tolerance = None if tolerance is None else _checks.real("tolerance", tolerance, positive=True)
        for what, values in (("params", params), ("inputs", inputs)):
            if values is not None and not isinstance(values, Mapping):
                raise TypeError(f"{what} = {values!r}: must be a mapping of variable names to values")
        self.md = read_model_description(fmu_path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.units = {v.name: v.unit or v.declaredType and v.declaredType.unit or "" for v in self.md.modelVariables}
        # every value checked before the FMU is loaded
        checked = [self._checked(n, x) for values in (params or {}, inputs or {}) for n, x in values.items()]
        self.dir = extract(fmu_path)
        self.messages: list[str] = []
        self.name = f"{name}.{next(_SERIAL)}"
        _MESSAGES[self.name] = self.messages
        try:
            self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir, modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=self.name)
            self.fmu.instantiate(loggingOn=False, callbacks=_callbacks())
        except Exception as e:
            # nothing to free but the extracted files
            _MESSAGES.pop(self.name, None)
            shutil.rmtree(self.dir, ignore_errors=True)
            raise self._error(e) from None
        self._closed = False
        try:
            self.fmu.setupExperiment(tolerance=tolerance, startTime=start, stopTime=stop)
            for name_, kind, value in checked:
                self._set_one(name_, kind, value)
            self.fmu.enterInitializationMode()
            self.fmu.exitInitializationMode()
        except Exception as e:
            error = self._error(e)
            self.close()
            raise error from None
        self.t = start

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _live(self):
        if self._closed:
            raise ValueError(f"the station {getattr(self, 'name', '')!r} is closed: make a new Station")

    def _error(self, e: Exception) -> Exception:
        """The FMU's reason for a refused call, or `e` itself when it is not the FMU's."""
        if type(e).__name__ != "FMICallException" and type(e) is not Exception:
            return e
        return FMUError(self.messages[-1] if self.messages else str(e), list(self.messages))

    def _kind(self, name: str) -> str:
        if not isinstance(name, str) or name not in self.vr:
            raise KeyError(f"the FMU has no variable {name!r} (docs/variables.md lists them)")
        return self.types[name]

    def _checked(self, name, value):
        """(name, type, value) with the value checked for the variable's type."""
        kind = self._kind(name)
        if kind == "Real":
            return name, kind, _checks.real(name, value)
        if kind in ("Integer", "Enumeration"):
            return name, kind, _checks.integer(name, value, lo=_INT32[0], hi=_INT32[1])
        if kind == "Boolean":
            return name, kind, _checks.boolean(name, value)
        raise TypeError(f"{name} is a {kind} variable, which the package does not set")

    def _set_one(self, name, kind, value):
        vr = [self.vr[name]]
        if kind == "Real":
            self.fmu.setReal(vr, [value])
        elif kind == "Boolean":
            self.fmu.setBoolean(vr, [value])
        else:
            self.fmu.setInteger(vr, [value])

    def set(self, values):
        """Set variables by name (Real, Integer, enumeration or Boolean); every value is
        checked before any is set."""
        self._live()
        if not isinstance(values, Mapping):
            raise TypeError(f"values = {values!r}: must be a mapping of variable names to values")
        checked = [self._checked(n, x) for n, x in values.items()]
        try:
            for name, kind, value in checked:
                self._set_one(name, kind, value)
        except Exception as e:
            raise self._error(e) from None

    def get(self, names):
        """The variables' values, in the order of `names`: floats for Reals, ints for Integers
        and enumerations, bools for Booleans."""
        self._live()
        if isinstance(names, str):
            raise TypeError(f"names = {names!r}: must be a list of variable names, not one name")
        names = list(names)
        kinds = [self._kind(n) for n in names]
        out = [None] * len(names)
        try:
            for kind, getter in (("Real", self.fmu.getReal), ("Integer", self.fmu.getInteger), ("Enumeration", self.fmu.getInteger), ("Boolean", self.fmu.getBoolean)):
                idx = [k for k, t in enumerate(kinds) if t == kind]
                if idx:
                    for k, x in zip(idx, getter([self.vr[names[k]] for k in idx]), strict=False):
                        out[k] = bool(x) if kind == "Boolean" else x
        except Exception as e:
            raise self._error(e) from None
        return out

    def step(self, h):
        self._live()
        h = _checks.real("h", h, unit="s", positive=True)
        try:
            self.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        except Exception as e:
            raise self._error(e) from None
        self.t += h

    def run(self, names, t_end, h, progress=None):
        """Step to `t_end` in steps of `h`; the rows (t, *names) at every communication
        point, from the current one to `t_end` itself: the time of step k is t0 + k·h (no
        accumulated rounding), and the last step is shorter where `t_end − t0` is not a
        multiple of `h`. `progress(n)` is called every 1 000 steps with the steps done
        since. At most `MAX_POINTS` rows (10 million)."""
        self._live()
        t_end = _checks.real("t_end", t_end, unit="s")
        h = _checks.real("h", h, unit="s", positive=True)
        names = list(names)
        for n_ in names:
            self._kind(n_)
        n, multiple = _checks.points(self.t, t_end, h)
        rows = np.empty((n + 1, 1 + len(names)))
        rows[0] = [self.t, *self.get(names)]
        t0 = self.t
        for k in range(1, n + 1):
            t = t_end if k == n and not multiple else t0 + k * h
            try:
                self.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=t - self.t)
            except Exception as e:
                raise self._error(e) from None
            self.t = t
            rows[k, 0] = t
            rows[k, 1:] = self.get(names)
            if progress is not None and k % 1000 == 0:
                progress(1000)
        if progress is not None and n % 1000:
            progress(n % 1000)
        return rows

    def close(self):
        """Terminate (when the instance allows it) and free the instance; a second call does
        nothing."""
        if self._closed:
            return
        self._closed = True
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
    t_end, h: end time and communication step (s), finite and > 0; default the FMU's
        default experiment (10 s, 1 ms). The run ends at `t_end`, with a last shorter step
        where `t_end` is not a multiple of `h`; at most `MAX_POINTS` (10 million) points.
    outputs: the variables to record (Booleans as 0 and 1).
    progress: a tqdm bar per 1 000 steps.

    Returns a `Result`: `result["time"]` (s) and each output, with `result.units`.
    """
    if isinstance(road, str):
        if road not in ROADS:
            raise ValueError(f"unknown road {road!r}: one of {', '.join(ROADS)}, or a dict of road.* parameters")
        road = ROADS[road]
    elif not isinstance(road, Mapping):
        raise TypeError(f"road = {road!r}: a name of ROADS or a dict of road.* parameters")
    if params is not None and not isinstance(params, Mapping):
        raise TypeError(f"params = {params!r}: must be a mapping of variable names to values")
    outputs = outputs if isinstance(outputs, str) else tuple(outputs)
    if isinstance(outputs, str) or not all(isinstance(n, str) for n in outputs) or not outputs:
        raise TypeError(f"outputs = {outputs!r}: must be a non-empty list of variable names")
    if not isinstance(progress, bool):
        raise TypeError(f"progress = {progress!r}: must be True or False")
    fmu_path = _checks.fmu_file("fmu_path", fmu_path or _fmus.fmu("fmi2"))
    md = read_model_description(fmu_path)
    de = md.defaultExperiment
    t_end = float(de.stopTime) if t_end is None else _checks.real("t_end", t_end, unit="s", positive=True)
    h = float(de.stepSize) if h is None else _checks.real("h", h, unit="s", positive=True)
    tolerance = float(de.tolerance) if tolerance is None else _checks.real("tolerance", tolerance, positive=True)
    n, _ = _checks.points(0.0, t_end, h)
    unknown = [n_ for n_ in outputs if n_ not in {v.name for v in md.modelVariables}]
    if unknown:
        raise KeyError(f"the FMU has no variable {', '.join(map(repr, unknown))} (docs/variables.md lists them)")
    station = Station(fmu_path, params={**road, **(params or {})}, tolerance=tolerance)
    try:
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=n, unit="step", desc="station", leave=False)
        rows = station.run(list(outputs), t_end, h, progress=bar.update if bar else None)
        if bar:
            bar.close()
        units = {"time": "s", **{n: station.units.get(n, "") for n in outputs}}
    finally:
        station.close()
    return Result({"time": rows[:, 0], **{n: rows[:, k + 1] for k, n in enumerate(outputs)}}, units)
