"""Which once-per-step coupling of the stations and the hull keeps the light hull of
docs/vehicle.md (560 kg on 14 stations that rest on their rebound stops) stable at long
communication steps: a linear analysis, and the real station FMU in a master that emulates
the candidate.

    .venv/bin/python bench/light_hull_coupling.py [--out out/light_hull_coupling.json]

Bounce only, one station standing for all 14 (a uniform road, pitch locked), a hull share of
40 kg per station.

The hull's share follows the pivot. Three balances of the hull over a communication step,
with the hull's acceleration as the unknown:
- **impulse**: the pivot's acceleration ā constant over the step, m_h·ā·h = ∫F dt − m_h·g·h
  (the station's load F integrated along that path; momentum is exchanged exactly);
- **impulse, half the end load**: the same with half the impulse replaced by h·F at the
  step's end (first order, more damping);
- **trapezoidal**: the pivot's acceleration constant at the mean (z̈₀ + z̈₁)/2 of the hull's
  accelerations at the step's ends, the balance (m_h − slope)·z̈₁ = force0 − m_h·g at the end.

1. **Linear model.** The station linearised on its rebound stop: the arm (pivot inertia
   J_p = I_c + m_a·d² + m_w·r², first moment S = (m_w·r + m_a·d)·cos θ), the stop's rate,
   the stop's and the HSU's damping about the pivot, the track's spring and damper under the
   wheel. Its two modes (about 13 Hz: hull, arm and wheel on the track; about 60 Hz: the arm
   on its stop against the hull) come from the monolithic system. The spectral radius of one
   communication step (above 1: divergence), with the station integrated exactly (matrix
   exponential) along the pivot's path, for the extrapolated coupling of TrackedHull in
   libcosim (coupling.order = 2: affine loads and accelerations extrapolated linearly, one
   exchange per step) and for the three balances solved as one linear system, which is what
   a non-iterating coupling reaches for a linear station when the stations give the hull
   their load's sensitivity to its motion over the coming step and correct their state once
   the motion is known. The trapezoidal balance's observed order against the monolithic
   solution.
2. **The real station FMU**, over a 10 mm bump (8 m/s, road.start = 4 m), in each balance.
   Each step starts from the station's saved FMU state (coupling.order = 1, so the pivot's
   acceleration is held at `hull.aIn`); the impulse is the trapezoidal rule over 10 sub-steps.
   The balance is solved either once, on the line through two trial accelerations (linearly
   implicit with the station's exact sensitivity over the step: more than a once-per-step
   coupling can know), or by up to 8 secant steps (an iterated step). Reported against the
   impulse balance, iterated, at 0.5 ms: the largest bounce, its error, the largest bounce
   over the last second (a bounded run rings down below the bump's millimetres), the largest
   residual of the balance, and the steps that end with the wheel off the track.
"""

import argparse
import json
import pathlib
import sys

import numpy as np
from fmpy import extract, read_model_description
from scipy.linalg import expm

from trackedstation import _fmus

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import light_hull_sensitivity  # noqa: E402  (the station's setup, shared)

G = 9.80665
HULL_SHARE = 40.0  # kg per station: the light hull of docs/vehicle.md
STEPS = (0.001, 0.005, 0.01, 0.02, 0.04, 0.05, 0.1, 0.2)


class Linear:
    """The station linearised on its rebound stop; the augmented state (q, q̇, z_P, ż_P, z̈_P, z⃛_P)
    with q the arm's angle from rest, z_P the pivot's height; its load on the hull F = a row."""

    def __init__(self, p):
        lw, lc = p["arm.length"] * np.cos(p["arm.reboundStopAngle"]), p["arm.cgDistance"] * np.cos(p["arm.reboundStopAngle"])
        self.jp = p["arm.inertia"] + p["arm.mass"] * p["arm.cgDistance"] ** 2 + p["wheel.mass"] * p["arm.length"] ** 2
        self.s = p["wheel.mass"] * lw + p["arm.mass"] * lc
        self.mu = p["wheel.mass"] + p["arm.mass"]
        kt, ct = p["track.stiffness"], p["track.damping"]
        # the stop and the HSU's damper (its rod moves by about the crank radius per radian)
        kq = p["stop.stiffness"] + kt * lw**2
        cq = p["stop.damping"] + p["hsu.dampingRebound"] * p["hsu.crankRadius"] ** 2 + ct * lw**2
        a = np.zeros((6, 6))
        a[0, 1] = 1.0
        a[1] = np.array([-kq, -cq, -kt * lw, -ct * lw, -self.s, 0.0]) / self.jp
        a[2, 3] = a[3, 4] = a[4, 5] = 1.0
        self.a = a
        self.load = -self.s * a[1] + np.array([-kt * lw, -ct * lw, -kt, -ct, -self.mu, 0.0])
        self.slope = self.load[4]  # ∂F/∂z̈_P: −(added mass)
        self.load0 = self.load - self.slope * np.eye(6)[4]  # the load at zero pivot acceleration
        mass = np.array([[HULL_SHARE + self.mu, self.s], [self.s, self.jp]])
        stiff = np.array([[kt, kt * lw], [kt * lw, kq]])
        damp = np.array([[ct, ct * lw], [ct * lw, cq]])
        inv = np.linalg.inv(mass)
        self.mono = np.block([[np.zeros((2, 2)), np.eye(2)], [-inv @ stiff, -inv @ damp]])  # (z, q, ż, q̇)
        self.modes_hz = sorted(np.sqrt(np.linalg.eigvals(inv @ stiff).real) / (2 * np.pi))

    def extrapolated(self, h):
        """One step of the extrapolated coupling; state (q, q̇, z_P, ż_P of the station, its last
        hull.aIn, the hull's z, ż, its last step's force0, its last output z̈)."""
        phi = expm(self.a * h)
        me = HULL_SHARE - self.slope
        cols = []
        for e in np.eye(9):
            q, qd, zp, vp, a_in, z, v, f_before, a_out = e
            f = self.load0 @ np.array([q, qd, zp, vp, 0.0, 0.0])
            acc0, acc1 = f / me, (2 * f - f_before) / me
            s = phi @ np.array([q, qd, z, v, a_out, (a_out - a_in) / h])
            cols.append([s[0], s[1], s[2], s[3], a_out, z + h * v + h * h * (acc0 / 3 + acc1 / 6), v + h * (acc0 + acc1) / 2, f, acc1])
        return np.array(cols).T

    def implicit_impulse(self, h, beta):
        """The step as one system, the pivot's acceleration ā constant over it, the hull's
        balance m_h·ā·h = (1 − β)·∫F dt + β·h·F_end; state (q, q̇, z, ż)."""
        aug = np.zeros((7, 7))
        aug[:6, :6], aug[6, :6] = self.a, self.load  # the seventh state: ∫F dt
        phi = expm(aug * h)
        cols = []
        for e in np.eye(4):
            base, da = phi @ np.array([*e, 0.0, 0.0, 0.0]), phi[:, 4]
            c0 = (1 - beta) * base[6] + beta * h * (self.load @ base[:6])
            c1 = (1 - beta) * da[6] + beta * h * (self.load @ da[:6])
            s = base + c0 / (HULL_SHARE * h - c1) * da
            cols.append(s[:4])
        return np.array(cols).T

    def implicit_trapezoidal(self, h):
        """The step as one system, the pivot's acceleration constant at (z̈_n + z̈_n+1)/2;
        state (q, q̇, z, ż, z̈ of the hull at the step's start)."""
        phi = expm(self.a * h)
        cols = []
        for e in np.eye(5):
            q, qd, z, v, a = e
            base, da = phi @ np.array([q, qd, z, v, a / 2, 0.0]), phi[:, 4] / 2
            a1 = (self.load0 @ base) / (HULL_SHARE - self.slope - self.load0 @ da)
            s = base + a1 * da
            cols.append([s[0], s[1], s[2], s[3], a1])
        return np.array(cols).T

    def exact(self, h):
        return expm(self.mono * h)

    def trapezoidal_error(self, h, t=0.3, z0=1e-3):
        """|bounce(t) − monolithic| after a release from z0 with the arm at rest, the hull's
        initial acceleration consistent."""
        x0 = np.array([z0, 0.0, 0.0, 0.0])
        a0 = (self.mono @ x0)[2]
        step = self.implicit_trapezoidal(h)
        x = np.array([0.0, 0.0, z0, 0.0, a0])
        for _ in range(int(round(t / h))):
            x = step @ x
        return abs(x[2] - (expm(self.mono * t) @ x0)[0])


def radius(m):
    return float(max(abs(np.linalg.eigvals(m))))


class Station(light_hull_sensitivity.Station):
    """TrackedStation.fmu in hullDriven over the 10 mm bump with the pivot's acceleration held
    over each step (coupling.order = 1)."""

    def __init__(self, md, unzipped):
        super().__init__(None, md, unzipped, HULL_SHARE, order=1)
        self.vout = self.vaffine
        self.contact = self.vr["track.inContact"]

    def load(self, a):
        """The load on the hull at the pivot acceleration a."""
        f0, slope = self.fmu.getReal(self.vout)
        return f0 + slope * a

    def step(self, t, h, z, v, a, substeps=1):
        """Step with the pivot at (z, ż) and z̈ = a held; the load at the end and its impulse
        (the trapezoidal rule over `substeps` sub-steps)."""
        self.fmu.setReal(self.vin, [z, v, a])
        before, impulse, dt = self.load(a), 0.0, h / substeps
        for i in range(substeps):
            if i:
                tau = i * dt
                self.fmu.setReal(self.vin, [z + v * tau + 0.5 * a * tau * tau, v + a * tau, a])
            if self.fmu.doStep(currentCommunicationPoint=t + i * dt, communicationStepSize=dt) not in (0, None):
                raise RuntimeError(f"the station's step at t = {t + i * dt} failed")
            after = self.load(a)
            impulse += 0.5 * dt * (before + after)
            before = after
        return before, impulse


SCHEMES = {
    # name: (weight of the end load against the impulse, or None for the trapezoidal end balance; sub-steps for the impulse)
    "trapezoidal": (None, 1),
    "impulse": (0.0, 10),
    "impulse, half the end load": (0.5, 10),
}


def run(station, h, scheme, solves, t_end=4.0, trial=1.0):
    """The bounce at each communication point (None where |bounce| passed 1 m), the largest
    residual of the hull's balance (N) and how many steps end with the wheel off the track.

    Each step starts from the station's saved FMU state. The unknown is the hull's
    acceleration: for "trapezoidal" its value z̈₁ at the step's end, the pivot following the
    mean (z̈₀ + z̈₁)/2, and the balance (m_h − slope)·z̈₁ = force0 − m_h·g at the end; for the
    impulse schemes the pivot's constant acceleration ā over the step, and the balance
    m_h·ā·h = (1 − β)·∫F dt + β·h·F_end − m_h·g·h. The first solve is on the line through
    two trial values (linearly implicit: what a coupling that exchanges once per step can do
    with the station's exact sensitivity), further ones are secant steps (an iterated step)."""
    beta, substeps = SCHEMES[scheme]
    z = v = t = 0.0
    # z̈ at the start: for the impulse balances only the first step's trial value; for the
    # trapezoidal one it enters the first step's path, so it is the hull's at rest
    a = station.load(0.0) / HULL_SHARE - G
    if beta is None:
        f0, slope = station.fmu.getReal(station.vout)
        a = (f0 - HULL_SHARE * G) / (HULL_SHARE - slope)
    out, worst, airborne = [], 0.0, 0
    while t < t_end - 1e-12:
        start = station.fmu.getFMUstate()

        def path(x, a=a):
            return 0.5 * (a + x) if beta is None else x

        def residual(x, start=start, t=t, z=z, v=v, a=a):
            station.fmu.setFMUstate(start)
            end, impulse = station.step(t, h, z, v, path(x), substeps)
            if beta is None:  # the end load at the end acceleration x, not the path's mean
                return end + (x - path(x)) * station.fmu.getReal(station.vout)[1] - HULL_SHARE * (G + x)
            return ((1.0 - beta) * impulse + beta * h * end) / h - HULL_SHARE * (G + x)

        x0 = a
        x1 = x0 + trial
        r0, r1 = residual(x0), residual(x1)
        for _ in range(solves):
            if r1 == r0:
                break
            x0, x1, r0 = x1, x1 - r1 * (x1 - x0) / (r1 - r0), r1
            r1 = residual(x1)
            if abs(r1) < 1e-6 * HULL_SHARE * G:
                break
        # the last evaluation was at x1: the station is at the step's end for it
        worst = max(worst, abs(r1))
        station.fmu.freeFMUstate(start)
        mean = path(x1)
        airborne += not station.fmu.getBoolean([station.contact])[0]
        z, v, a = z + h * v + 0.5 * h * h * mean, v + h * mean, x1
        t += h
        out.append(z)
        if not (np.isfinite(z) and abs(z) < 1.0):
            return None, worst, airborne
    return np.array(out), worst, airborne


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("out/light_hull_coupling.json"))
    args = parser.parse_args(argv)
    path = _fmus.fmu("fmi2")
    md = read_model_description(path)
    unzipped = extract(path)
    params = {v.name: float(v.start) for v in md.modelVariables if v.causality == "parameter" and v.type == "Real"}

    lin = Linear(params)
    result = {"linear": {"modes (Hz)": lin.modes_hz, "added mass (kg)": -lin.slope, "spectral radius": {}}, "station FMU": {}}
    print(f"linear model: modes {lin.modes_hz[0]:.2f} and {lin.modes_hz[1]:.1f} Hz, added mass {-lin.slope:.1f} kg")
    print("| h | monolithic | extrapolated | implicit: impulse | implicit: impulse, half the end load | implicit: trapezoidal |")
    print("|---|---|---|---|---|---|")
    for h in STEPS:
        row = {
            "monolithic": radius(lin.exact(h)),
            "extrapolated": radius(lin.extrapolated(h)),
            "impulse": radius(lin.implicit_impulse(h, 0.0)),
            "impulse, half the end load": radius(lin.implicit_impulse(h, 0.5)),
            "trapezoidal": radius(lin.implicit_trapezoidal(h)),
        }
        result["linear"]["spectral radius"][f"{h * 1e3:g} ms"] = row
        print(f"| {h * 1e3:g} ms | " + " | ".join(f"{x:.3f}" for x in row.values()) + " |")
    errors = {h: lin.trapezoidal_error(h) for h in (0.5e-3, 1e-3, 2e-3)}
    order = [float(np.log2(errors[2 * h] / errors[h])) for h in (0.5e-3, 1e-3)]
    result["linear"]["trapezoidal bounce error at 0.3 s (m), 1 mm release"] = {f"{h * 1e3:g} ms": e for h, e in errors.items()}
    result["linear"]["trapezoidal observed order"] = order
    print(
        "trapezoidal: error at 0.3 s after a 1 mm release "
        + ", ".join(f"{e:.3g} m at {h * 1e3:g} ms" for h, e in errors.items())
        + f"; observed order {order[0]:.2f}, {order[1]:.2f}"
    )

    s = Station(md, unzipped)
    reference, _, _ = run(s, 0.5e-3, "impulse", solves=8)
    s.close()
    ref_peak = float(np.abs(reference).max())
    result["station FMU"]["reference: impulse, iterated, 0.5 ms: peak bounce (mm)"] = 1e3 * ref_peak
    print(f"station FMU, reference (impulse, iterated, 0.5 ms): peak bounce {1e3 * ref_peak:.3g} mm")
    print("| balance | solves per step | h | peak (mm) | error / peak | peak over the last second (mm) | largest residual (N) | step ends off the track |")
    print("|---|---|---|---|---|---|---|---|")
    for scheme in SCHEMES:
        for solves, kind in ((1, "one (linearly implicit)"), (8, "up to 8 (iterated)")):
            for h in (0.001, 0.005, 0.02, 0.04, 0.05, 0.1):
                s = Station(md, unzipped)
                zs, worst, airborne = run(s, h, scheme, solves)
                s.close()
                label = f"{scheme}, {kind}, {h * 1e3:g} ms"
                if zs is None:
                    result["station FMU"][label] = {"outcome": "diverged", "largest balance residual (N)": worst, "step ends off the track": airborne}
                    print(f"| {scheme} | {kind} | {h * 1e3:g} ms | diverged | | | {worst:.3g} | {airborne} before |")
                    continue
                k = int(round(h / 0.5e-3))
                error = float(np.abs(zs - reference[k - 1 :: k][: len(zs)]).max()) / ref_peak
                last = 1e3 * float(np.abs(zs[-int(round(1.0 / h)) :]).max())
                row = {
                    "peak (mm)": 1e3 * float(np.abs(zs).max()),
                    "error / reference peak": error,
                    "peak over the last second (mm)": last,
                    "largest balance residual (N)": worst,
                    "step ends off the track": airborne,
                    "steps": len(zs),
                }
                result["station FMU"][label] = row
                print(f"| {scheme} | {kind} | {h * 1e3:g} ms | {row['peak (mm)']:.3g} | {error:.1%} | {last:.2g} | {worst:.3g} | {airborne} of {len(zs)} |")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=1) + "\n")


if __name__ == "__main__":
    main()
