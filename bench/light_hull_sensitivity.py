"""What the stations' load sensitivity to their pivot's position and velocity would buy the
light hull of docs/vehicle.md (560 kg on 14 stations that rest on their rebound stops).

    .venv/bin/python bench/light_hull_sensitivity.py [--out out/light_hull_sensitivity.json]

1. Each station's ∂F/∂z_P and ∂F/∂ż_P at rest, by finite differences of `hull.force0` in
   `hull.zIn` and `hull.vIn` at the station's state (the arm's angle and rate held), beside
   the track's stiffness and `hull.forceSlope`, for the light and the default hull.
2. The bounce of the light hull over a 10 mm bump under every wheel at once (pitch locked:
   one station stands for all 14), in a once-per-step exchange as libcosim makes it: the
   station steps with `hull.aIn` extrapolated linearly, the hull with the station's loads,
   either extrapolated (the interface of TrackedHull) or with the loads' sensitivity to the
   pivot's position and velocity taken into the hull's step, linearly implicit (trapezoidal
   rule). Reported: the largest bounce over the run and over its last second, at each step.
   A bounded run rings down: its last second stays below the bump's millimetres.
"""

import argparse
import json
import pathlib

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from trackedstation import _fmus

G = 9.80665
STATIONS = 14
STEPS = (0.005, 0.01, 0.02, 0.05)


class Station:
    """TrackedStation.fmu in hullDriven over the 10 mm bump at 8 m/s, with `coupling.order`
    = order (2: hull.aIn extrapolated linearly over a step, 1: held)."""

    def __init__(self, path, md, unzipped, hull_mass, order=2):
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="TrackedStation", instanceName="station")
        f, vr = self.fmu, self.vr
        f.instantiate()
        f.setupExperiment(tolerance=1e-6, startTime=0.0)
        f.setInteger([vr["coupling"], vr["coupling.order"], vr["road.profile"]], [2, order, 2])
        f.setReal([vr[n] for n in ("hull.mass", "road.speed", "road.start", "road.bumpHeight")], [hull_mass, 8.0, 4.0, 0.01])
        f.enterInitializationMode()
        f.exitInitializationMode()
        self.vin = [vr["hull.zIn"], vr["hull.vIn"], vr["hull.aIn"]]
        self.vaffine = [vr["hull.force0"], vr["hull.forceSlope"]]

    def loads(self, z, v):
        self.fmu.setReal(self.vin[:2], [z, v])
        return self.fmu.getReal(self.vaffine)

    def sensitivities(self, z, v, dz=1e-6, dv=1e-4):
        f0, _ = self.loads(z, v)
        k = (self.loads(z + dz, v)[0] - f0) / dz
        c = (self.loads(z, v + dv)[0] - f0) / dv
        self.loads(z, v)
        return k, c

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def bounce(station, h, implicit, t_end=4.0, hull_mass=40.0):
    """The hull's bounce at each communication point, or None where it diverged."""
    m = STATIONS * hull_mass
    z = v = t = 0.0
    before = None  # the residual load at the last point and the step since
    out = []
    while t < t_end - 1e-12:
        f0, slope = station.loads(z, v)
        k, c = station.sensitivities(z, v) if implicit else (0.0, 0.0)
        me = m - STATIONS * slope  # the hull and the arms' inertia it carries
        station.fmu.setReal(station.vin, [z, v, (STATIONS * f0 - m * G) / me])
        # the load not explained by the pivot's motion, extended along its last two values
        r = f0 - k * z - c * v
        rate = 0.0 if before is None else (r - before[0]) / before[1]
        kk, cc = STATIONS * k / me, STATIONS * c / me

        # z̈ = (N·(r + rate·τ) − m·g)/me + kk·z + cc·ż over the step, by the trapezoidal rule
        f_start, f_end = (STATIONS * r - m * G) / me, (STATIONS * (r + rate * h) - m * G) / me
        a0 = f_start + kk * z + cc * v
        lhs = np.array([[1.0, -h / 2], [-h / 2 * kk, 1.0 - h / 2 * cc]])
        rhs = np.array([z + h / 2 * v, v + h / 2 * (a0 + f_end)])
        z, v = np.linalg.solve(lhs, rhs)
        if station.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h) not in (0, None):
            return None
        before = (r, h)
        t += h
        out.append(z)
        if not (np.isfinite(z) and abs(z) < 5.0):
            return None
    return np.array(out)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("out/light_hull_sensitivity.json"))
    args = parser.parse_args(argv)
    path = _fmus.fmu("fmi2")
    md = read_model_description(path)
    unzipped = extract(path)
    result = {"sensitivity at rest": {}, "bounce": {}}
    for name, hull_mass in (("light", 40.0), ("default", 3700.0)):
        s = Station(path, md, unzipped, hull_mass)
        k, c = s.sensitivities(0.0, 0.0)
        _, slope = s.loads(0.0, 0.0)
        stiffness = s.fmu.getReal([s.vr["track.stiffness"]])[0]
        result["sensitivity at rest"][name] = {"dF/dz (N/m)": k, "dF/dv (N s/m)": c, "of the track's stiffness": -k / stiffness, "forceSlope (kg)": slope}
        print(f"{name} hull: dF/dz = {k:.4g} N/m ({-k / stiffness:.0%} of the track's {stiffness:.3g}), dF/dv = {c:.4g} N s/m, forceSlope = {slope:.4g} kg")
        s.close()
    for h in STEPS:
        for implicit in (False, True):
            s = Station(path, md, unzipped, 40.0)
            zs = bounce(s, h, implicit)
            s.close()
            label = f"{h * 1e3:g} ms, {'with' if implicit else 'without'} dF/dz, dF/dv"
            if zs is None:
                result["bounce"][label] = "diverged"
                print(f"{label}: diverged")
                continue
            last = zs[-int(round(1.0 / h)) :]
            result["bounce"][label] = {"peak (mm)": 1e3 * np.abs(zs).max(), "peak over the last second (mm)": 1e3 * np.abs(last).max()}
            print(f"{label}: peak {1e3 * np.abs(zs).max():.3g} mm, over the last second {1e3 * np.abs(last).max():.3g} mm")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=1) + "\n")


if __name__ == "__main__":
    main()
