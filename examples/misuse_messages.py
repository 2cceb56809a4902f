"""What an importer sees for each kind of misuse: runs each case through fmpy and writes the
table of docs/reliability.md ("misuse → what the user sees") to out/misuse_messages.md.

    .venv/bin/python examples/misuse_messages.py [path/to/TrackedStation.fmu]
"""

import contextlib
import io
import math
import pathlib
import sys

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

FMU = sys.argv[1] if len(sys.argv) > 1 else "dist/TrackedStation.fmu"
md = read_model_description(FMU)
vr = {v.name: v.valueReference for v in md.modelVariables}
kind = {v.name: v.type for v in md.modelVariables}
unzipped = extract(FMU)


class Case:
    def __init__(self):
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="TrackedStation", instanceName="station")
        self.fmu.instantiate(loggingOn=False)

    def set(self, values):
        for name, value in values.items():
            if kind[name] == "Real":
                self.fmu.setReal([vr[name]], [value])
            else:
                self.fmu.setInteger([vr[name]], [value])

    def init(self, values=None, tolerance=None, start=0.0, stop=None, inputs=None):
        self.fmu.setupExperiment(tolerance=tolerance, startTime=start, stopTime=stop)
        self.set(values or {})
        self.fmu.enterInitializationMode()
        self.set(inputs or {})
        self.fmu.exitInitializationMode()
        return self

    def run(self, t0, h, n):
        t = t0
        for _ in range(n):
            self.fmu.doStep(t, h)
            t += h
        return self


def bump_stop_rk4():
    c = Case().init({"stop.stiffness": 1e11, "road.bumpHeight": 0.3, "road.speed": 12.0, "solver.method": 2})
    c.run(0.0, 1e-3, 2000)


def road_jump():
    c = Case().init({"road.profile": 0}).run(0.0, 0.1, 1)
    c.set({"road.zIn": 1e300})
    c.run(0.1, 0.01, 1)


def status_pending():
    import ctypes

    c = Case().init()
    value = ctypes.c_int()
    c.fmu.fmi2GetStatus(c.fmu.component, 1, ctypes.byref(value))


def atomic():
    c = Case()
    c.fmu.setReal([vr["hull.mass"], 99999], [5000.0, 1.0])


CASES = [
    ("parameters", "several parameters out of their rules", lambda: Case().init({"hull.mass": -1.0, "track.stiffness": 0.0, "road.isoClass": 9})),
    ("parameters", "an absurd value (a denormal arm length)", lambda: Case().init({"arm.length": 3e-311})),
    ("parameters", "a hull the unit cannot carry even on its bump stop", lambda: Case().init({"hull.mass": 1e5, "stop.stiffness": 1.0, "hsu.chargeVolume": 1e-2})),
    ("parameters", "a rebound stop past the slider–crank's dead centre", lambda: Case().init({"hsu.crankAngle": -1.3, "arm.reboundStopAngle": math.radians(89)})),
    ("plausibility", "a charging pressure given as 110e3 (kPa) instead of 110e5 Pa", lambda: Case().init({"hsu.chargePressure": 110e3})),
    ("plausibility", "a static gas pressure above 400 bar", lambda: Case().init({"hull.mass": 8000.0, "hsu.chargePressure": 200e5})),
    ("solver", "solver.relTol = 0.5", lambda: Case().init({"solver.relTol": 0.5})),
    ("solver", "fmi2SetupExperiment tolerance 0.5", lambda: Case().init(tolerance=0.5)),
    ("solver", "solver.fixedStep = 1e-9 s", lambda: Case().init({"solver.method": 2, "solver.fixedStep": 1e-9})),
    ("solver", "solver.fixedStep = 1e-6 s with startTime 1e10 s", lambda: Case().init({"solver.method": 2, "solver.fixedStep": 1e-6}, start=1e10)),
    ("solver", "RK4 with a track 2.5·10⁵ times stiffer", lambda: Case().init({"solver.method": 2, "track.stiffness": 5e11})),
    ("solver", "RK4 with a stop 2·10⁴ times stiffer, driven onto it", bump_stop_rk4),
    (
        "solver",
        "the tightest tolerance on a class-H road at 20 m/s",
        lambda: Case().init({"solver.relTol": 1e-12, "road.speed": 20.0, "road.profile": 3, "road.isoClass": 8}).run(0.0, 1.0, 100),
    ),
    ("stepping", "a communication step of 10¹² s", lambda: Case().init().run(0.0, 1e12, 1)),
    ("stepping", "RK4 at 1e-6 s over a 100 s communication step", lambda: Case().init({"solver.method": 2, "solver.fixedStep": 1e-6}).run(0.0, 100.0, 1)),
    (
        "stepping",
        "40 s of a 1 mm sine wavelength at 200 m/s in one step",
        lambda: Case().init({"road.profile": 1, "road.wavelength": 1e-3, "road.amplitude": 1e-4, "road.speed": 200.0, "road.start": 0.0}).run(0.0, 40.0, 1),
    ),
    ("stepping", "a step of 1e-17 s at t = 1 s", lambda: Case().init().run(0.0, 1.0, 1).run(1.0, 1e-17, 1)),
    ("inputs", "NaN road.zIn set in initialisation mode", lambda: Case().init({"road.profile": 0}, inputs={"road.zIn": float("nan")})),
    ("inputs", "road.zIn jumping to 1e300 m while stepping", road_jump),
    ("interface", "fmi2GetStatus(fmi2PendingStatus)", status_pending),
    ("interface", "fmi2SetReal of hull.mass and an unknown reference", atomic),
    ("interface", "fmi2SetReal of an output", lambda: Case().init().fmu.setReal([vr["hull.z"]], [1.0])),
]


def main():
    rows = ["| kind | misuse | status | message |", "|---|---|---|---|"]
    for group, what, case in CASES:
        out = io.StringIO()
        status = "fmi2OK"
        with contextlib.redirect_stdout(out):
            try:
                case()
            except Exception as e:  # fmpy raises on fmi2Discard and worse
                status = str(e).split("status ")[-1].rstrip(").").replace(" (", " ") if "status" in str(e) else str(e)
        lines = [line for line in out.getvalue().splitlines() if line.startswith("[")]
        if status == "fmi2OK" and any(line.startswith("[WARNING]") for line in lines):
            status = "1 warning"
        text = " ".join(line.split("] ", 1)[1] for line in lines[-2:]) if lines else ""
        text = text.replace("|", "\\|")
        rows.append(f"| {group} | {what} | {status} | {text} |")
    pathlib.Path("out").mkdir(exist_ok=True)
    pathlib.Path("out/misuse_messages.md").write_text("\n".join(rows) + "\n")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
