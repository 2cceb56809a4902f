"""The FMI 3.0 FMU (dist/TrackedStation-fmi3.fmu) against the FMI 2.0 one: the same binary
behind another ABI and another model description, so the reference is the FMI 2.0 FMU
itself, run through fmpy on the same scenarios, and every output must agree bit for bit.
Also: `fmpy validate`, the model description against the FMI 2.0 one (same variables, same
value references, FMI 3.0 types), the co-simulation state machine through the C ABI
(tests/fmi3/state_machine.c, compiled against fmpy's copy of the standard's headers), FMU
state round trips, and misuse."""

import pathlib
import shutil
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from ctypes import byref

from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave, fmi3Boolean, fmi3Float64, fmi3Int32, fmi3ValueReference
from fmpy.validation import validate_fmu

ROOT = pathlib.Path(__file__).resolve().parent.parent
FMU2 = ROOT / "dist" / "TrackedStation.fmu"
FMU3 = ROOT / "dist" / "TrackedStation-fmi3.fmu"
WORK = ROOT / "out" / "fmi3"
HEADERS = pathlib.Path(__import__("fmpy").__file__).parent / "c-code"
DISCARD, ERROR = 2, 3


@pytest.fixture(scope="module")
def fmus(fmu_path):
    # the fixture builds dist/ (all FMUs) when pytest runs on its own
    assert FMU3.exists(), f"{FMU3} is missing: run `cargo run --release -p build_fmu`"
    return str(FMU2), str(FMU3)


def bits(a) -> np.ndarray:
    return np.asarray(a, dtype=np.float64).view(np.uint64)


def test_validates_clean(fmus):
    assert validate_fmu(fmus[1]) == []


def test_the_model_description_declares_the_fmi2_variables_with_fmi3_types(fmus):
    md2, md3 = read_model_description(fmus[0]), read_model_description(fmus[1])
    assert md3.fmiVersion == "3.0"
    assert md3.guid == md2.guid, "the instantiation token is the FMI 2.0 GUID"
    v2 = {v.name: v for v in md2.modelVariables}
    v3 = {v.name: v for v in md3.modelVariables}
    extra = sorted(set(v3) - set(v2))
    assert extra == sorted(["time"] + [f"eventIndicator.{n}" for n in ["contact", "contactLaw", "bumpStop", "bumpStopLaw", "reboundStop", "reboundStopLaw", "damperBump", "gasVolume"]])
    assert set(v2) <= set(v3)
    fmi3_type = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "Enumeration": "Enumeration"}
    for name, a in v2.items():
        b = v3[name]
        assert b.valueReference == a.valueReference, name
        assert b.type == fmi3_type[a.type], f"{name}: {b.type}"
        assert (b.causality, b.variability, b.initial) == (a.causality, a.variability, a.initial), name
        assert (b.unit, b.displayUnit, b.start) == (a.unit, a.displayUnit, a.start), name
        if a.type == "Enumeration":
            assert b.declaredType.name == a.declaredType.name
    assert v3["time"].causality == "independent"
    # the states and their derivatives: the derivative names the state's value reference
    derivatives = md3.derivatives
    assert len(derivatives) == md3.numberOfContinuousStates == 22
    for d in derivatives:
        assert d.variable.derivative.name == d.variable.name[4:-1], d.variable.name
    assert md3.numberOfEventIndicators == 8 and all(e.variable.name.startswith("eventIndicator.") for e in md3.eventIndicators)
    units = {u.name: [d.name for d in u.displayUnits] for u in md3.unitDefinitions}
    assert units["rad"] == ["deg"] and units["Pa"] == ["bar"]
    types = {t.name: [(i.name, int(i.value)) for i in t.items] for t in md3.typeDefinitions}
    assert types["RoadProfile"] == [("input", 0), ("sine", 1), ("bump", 2), ("random", 3), ("halfRound", 4), ("measured", 5)]
    cs = md3.coSimulation
    assert cs.canHandleVariableCommunicationStepSize and cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert not cs.hasEventMode and not cs.providesIntermediateUpdate and not cs.canReturnEarlyAfterIntermediateUpdate
    assert md3.modelExchange is not None and md3.modelExchange.canGetAndSetFMUstate
    # one binary for both versions: the FMI 3.0 FMU carries the FMI 2.0 FMU's files
    with zipfile.ZipFile(fmus[0]) as z2, zipfile.ZipFile(fmus[1]) as z3:
        assert z3.read("binaries/x86_64-linux/TrackedStation.so") == z2.read("binaries/linux64/TrackedStation.so")
        if "binaries/win64/TrackedStation.dll" in z2.namelist():
            assert z3.read("binaries/x86_64-windows/TrackedStation.dll") == z2.read("binaries/win64/TrackedStation.dll")


OUTPUTS = ["hull.z", "hull.a", "arm.angle", "wheel.z", "hsu.gasPressure", "hsu.force", "track.force", "stop.torque", "hull.force", "hull.moment",
           "ride.aw", "ride.awRms", "ride.vdv", "ride.absorbedPower", "energy.mechanical", "energy.dissipated", "energy.externalWork"]

CS_CASES = {
    "bump": {},
    "sine at 8 m/s": {"road.profile": 1, "road.speed": 8.0},
    "random road, RK4": {"road.profile": 3, "road.speed": 10.0, "solver.method": 2, "solver.fixedStep": 1e-4},
    "equivalent model, unequal damping": {"model": 2, "hsu.dampingBump": 0.75e5, "hsu.dampingRebound": 3e5},
    "stop impact": {"road.bumpHeight": 0.3, "road.speed": 10.0},
}


def hull_input():
    t = np.arange(0.0, 2.0 + 1e-9, 1e-3)
    w = 2 * np.pi * 1.5
    signal = np.zeros(len(t), dtype=[("time", np.float64), ("hull.zIn", np.float64), ("hull.vIn", np.float64), ("hull.aIn", np.float64)])
    signal["time"] = t
    signal["hull.zIn"] = 0.02 * np.sin(w * t)
    signal["hull.vIn"] = 0.02 * w * np.cos(w * t)
    signal["hull.aIn"] = -0.02 * w * w * np.sin(w * t)
    return signal


@pytest.mark.parametrize("case", list(CS_CASES) + ["hullDriven with inputs"])
def test_co_simulation_agrees_bit_for_bit(fmus, case):
    kwargs = dict(stop_time=2.0, output_interval=1e-3, output=OUTPUTS + ["track.inContact"])
    if case == "hullDriven with inputs":
        kwargs.update(start_values={"coupling": 2}, input=hull_input())
    else:
        kwargs.update(start_values=CS_CASES[case])
    a = simulate_fmu(fmus[0], fmi_type="CoSimulation", **kwargs)
    b = simulate_fmu(fmus[1], fmi_type="CoSimulation", **kwargs)
    assert len(a) == len(b) == 2001
    for name in ["time"] + OUTPUTS:
        assert np.array_equal(bits(a[name]), bits(b[name])), f"{case}: {name} differs"
    assert np.array_equal(a["track.inContact"], b["track.inContact"])
    assert np.ptp(a["hull.z"]) > 1e-4, "the scenario moves the station"


@pytest.mark.parametrize("case", ["bump", "stop impact"])
def test_model_exchange_agrees_bit_for_bit(fmus, case):
    kwargs = dict(stop_time=1.5, output_interval=1e-3, output=OUTPUTS, relative_tolerance=1e-8, start_values=CS_CASES[case])
    a = simulate_fmu(fmus[0], fmi_type="ModelExchange", **kwargs)
    b = simulate_fmu(fmus[1], fmi_type="ModelExchange", **kwargs)
    assert len(a) == len(b) and len(a) >= 1501
    for name in ["time"] + OUTPUTS:
        assert np.array_equal(bits(a[name]), bits(b[name])), f"{case}: {name} differs"


def test_the_state_machine_through_the_standard_headers(fmus):
    """Every fmi3 function in every reachable co-simulation state (420 calls), the allowed
    states typed in the C file from FMI 3.0."""
    gcc = shutil.which("gcc")
    assert gcc, "gcc is needed to compile the C harness"
    WORK.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(fmus[1]) as z:
        (WORK / "TrackedStation.so").write_bytes(z.read("binaries/x86_64-linux/TrackedStation.so"))
    exe = WORK / "state_machine"
    subprocess.run([gcc, "-std=c99", "-Wall", "-Wextra", "-Werror", f"-I{HEADERS}", str(ROOT / "tests" / "fmi3" / "state_machine.c"), "-o", str(exe),
                    str(WORK / "TrackedStation.so"), "-Wl,-rpath,$ORIGIN"], check=True)
    md = read_model_description(fmus[1])
    vr = {v.name: v.valueReference for v in md.modelVariables}
    args = [md.guid] + [str(vr[n]) for n in ["road.zIn", "road.profile", "hull.mass", "road.seed", "track.inContact"]]
    run = subprocess.run([str(exe), *args], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "420 calls checked, 0 failures" in run.stdout


class Slave:
    """An FMI 3.0 co-simulation instance through fmpy's low-level API, logging into a list."""

    def __init__(self, path, name="fmi3", token=None, event_mode=False, messages=None):
        self.md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.dir = extract(path)
        self.messages = [] if messages is None else messages
        self.fmu = FMU3Slave(guid=token or self.md.guid, unzipDirectory=self.dir, modelIdentifier="TrackedStation", instanceName=name)
        try:
            self.fmu.instantiate(loggingOn=True, eventModeUsed=event_mode, logMessage=self.record)
        finally:
            if not self.fmu.component:
                shutil.rmtree(self.dir, ignore_errors=True)

    def record(self, env, status, category, message):
        self.messages.append((status, message.decode()))

    def start(self, reals=None, enums=None):
        for n, x in (reals or {}).items():
            self.fmu.setFloat64([self.vr[n]], [x])
        for n, x in (enums or {}).items():
            self.fmu.setInt64([self.vr[n]], [x])
        self.fmu.enterInitializationMode(tolerance=1e-6, startTime=0.0)
        self.fmu.exitInitializationMode()
        return self

    def get(self, names):
        return self.fmu.getFloat64([self.vr[n] for n in names])

    def run(self, t0, n, h=1e-3):
        rows = []
        for k in range(n):
            self.fmu.doStep(currentCommunicationPoint=t0 + k * h, communicationStepSize=h)
            rows.append(self.get(OUTPUTS))
        return np.array(rows)

    def close(self):
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def test_fmu_state_round_trips_bit_for_bit(fmus):
    s = Slave(fmus[1]).start({"road.speed": 8.0})
    s.run(0.0, 300)
    saved = s.fmu.getFMUState()
    first = s.run(0.3, 200)
    # restore, and restore from the serialized bytes into another instance
    s.fmu.setFMUState(saved)
    again = s.run(0.3, 200)
    data = s.fmu.serializeFMUState(saved)
    other = Slave(fmus[1], "other").start()
    restored = other.fmu.deserializeFMUState(data)
    other.fmu.setFMUState(restored)
    third = other.run(0.3, 200)
    assert np.array_equal(bits(first), bits(again)) and np.array_equal(bits(first), bits(third))
    s.fmu.freeFMUState(saved)
    other.fmu.freeFMUState(restored)
    s.close()
    other.close()


def status_of(call, *args) -> int:
    """The status of a raw fmi3 call (fmpy raises above fmi3Warning)."""
    try:
        return call(*args)
    except FMICallException as e:
        return e.status


def test_misuse_is_refused_with_messages(fmus):
    s = Slave(fmus[1])
    vr, c, f = s.vr, s.fmu.component, s.fmu

    def last():
        return s.messages[-1][1]

    one = (fmi3ValueReference * 1)
    # a variable read as another type; an array length that does not match the scalars; the
    # independent variable set
    f.enterInitializationMode()
    assert status_of(f.fmi3GetInt32, c, one(vr["hull.mass"]), 1, (fmi3Int32 * 1)(), 1) == ERROR
    assert "hull.mass" in last() and "Float64" in last()
    f.reset()
    f.enterInitializationMode()
    assert status_of(f.fmi3GetFloat64, c, one(vr["hull.mass"]), 1, (fmi3Float64 * 2)(), 2) == ERROR
    assert "nValues = 2" in last()
    f.reset()
    assert status_of(f.fmi3SetFloat64, c, one(vr["time"]), 1, (fmi3Float64 * 1)(1.0), 1) == ERROR
    assert "independent variable" in last()
    f.reset()
    # an enumeration value that is no item, a refused parameter named with its value and rule
    f.setInt64([vr["road.profile"]], [7])
    f.setFloat64([vr["hull.mass"]], [-1.0])
    f.enterInitializationMode()
    assert status_of(f.fmi3ExitInitializationMode, c) == ERROR
    text = " ".join(m for _, m in s.messages)
    assert "hull.mass" in text and "-1" in text and "road.profile" in text
    f.reset()
    # a non-finite input is refused at the step, naming itself (the core keeps the state:
    # tests/ffi.rs); a step past physics discards with the last good time
    s.start(enums={"road.profile": 0})
    f.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    f.setFloat64([vr["road.zIn"]], [float("nan")])
    flags = [fmi3Boolean() for _ in range(3)]
    reached = fmi3Float64(-1.0)
    assert status_of(f.fmi3DoStep, c, 0.01, 0.01, fmi3Boolean(False), *(byref(x) for x in flags), byref(reached)) == ERROR
    assert "road.zIn" in last() and "not a finite" in last()
    f.reset()
    s.start(enums={"road.profile": 0})
    f.setFloat64([vr["road.zIn"]], [1e3])
    status = status_of(f.fmi3DoStep, c, 0.0, 0.01, fmi3Boolean(False), *(byref(x) for x in flags), byref(reached))
    assert status == DISCARD
    assert 0.0 <= reached.value < 0.01, reached.value
    assert not any(x.value for x in flags)
    s.close()
    # a wrong token, and event mode asked for, are refused with a message
    for token, event_mode, said in [("{not-the-token}", False, "instantiationToken"), (None, True, "eventModeUsed")]:
        messages = []
        with pytest.raises(Exception, match="Failed to instantiate"):
            Slave(fmus[1], "refused", token=token, event_mode=event_mode, messages=messages)
        assert messages and said in messages[-1][1], messages


def test_an_input_set_means_only_itself_through_fmi3(fmus):
    """A hullDriven station moving under hull.aIn: setting road.dzIn alone (or hull.aIn alone
    at its value, with coupling.order = 1) changes no output bit, through fmi3SetFloat64 and
    fmi3DoStep as through FMI 2.0 (docs/model.md §9.3). Reference: a second instance that is
    not told anything."""
    names = ["hull.z", "hull.v", "hull.force", "hull.force0", "arm.angle", "track.force"]
    for alone, value in (("road.dzIn", 0.0), ("hull.aIn", 0.4)):
        a, b = (Slave(fmus[1], name=f"alone{k}") for k in range(2))
        try:
            for s in (a, b):
                s.fmu.setInt32([s.vr["coupling.order"]], [1])
                s.start(enums={"coupling": 2})
            for s in (a, b):
                s.fmu.setFloat64([s.vr["hull.zIn"], s.vr["hull.vIn"], s.vr["hull.aIn"]], [0.0, 0.05, 0.4])
                s.run(0.0, 20, 1e-3)
            a.fmu.setFloat64([a.vr[alone]], [value])
            assert a.get(names) == b.get(names), alone
            ra, rb = a.run(0.02, 10, 1e-3), b.run(0.02, 10, 1e-3)
            assert ra.tobytes() == rb.tobytes(), alone
        finally:
            a.close()
            b.close()
