"""Full-vehicle co-simulation: a hull in bounce, pitch and roll on two tracks of
TrackedStation instances in `coupling = hullDriven`, stepped by a master written with fmpy's
low-level API.

    trackedstation vehicle [--vehicle FILE] [--road bump|random|both | --terrain CSV [CSV]]
                           [--h 0.001] [--tracks two|one] [--out out/vehicle | --docs]

runs the vehicle of a description file (`trackedstation.description`; the default tank when
none is given) and writes `vehicle.png` (bounce, pitch, roll and every seat's vertical
acceleration), `vehicle_<road>.csv` (time, bounce, pitch, roll, their accelerations, the driver's
acceleration, every seat's and every station's hull.z and track.force) and `ride_<road>.csv`
(every seat's ISO 2631-1 weighted r.m.s., VDV and absorbed power) to `--out`; `--docs` writes
the figure of both roads to docs/figures/vehicle.png (a tracked file) instead.

Coupling scheme (docs/vehicle.md): at each communication point t_n the master knows the hull
state (z, ż, φ, φ̇). Each station i at x_i (forward of the CG) and z_i (pivot below the CG)
receives its pivot motion z_Pi = z + x_i·φ, v_Pi = ż + x_i·φ̇; it
returns its loads (F_z, F_x, M) at P_i, which depend directly on the pivot acceleration (the
arm's inertia). That dependence is affine, and each station reports it: its loads at zero
pivot acceleration and their slopes (hull.force0, hull.forceSlope, …; no direct
feedthrough). The master solves the hull's two equations together with it for a consistent
(z̈, φ̈), hands each station its consistent pivot acceleration, and steps everyone
over [t_n, t_n + h]. With `order = 2` (the default) the accelerations vary linearly over the
step, along the line through their values at t_{n-1} and t_n: the master gives each station
the derivative of its pivot acceleration (fmi2SetRealInputDerivatives on hull.aIn) and
advances the hull with the same linear accelerations, a scheme of second order in h. With
`order = 1` they are held over the step, as the stations then hold them: first order.

Roll: with a road of its own under each track (a pair of road dicts, `two_tracks`) the hull
also rolls, θ with the left side up. Station i at y_i (±B/2, the left track +) then moves
with z_Pi = z + x_i·φ + y_i·θ, and the roll equation I·θ̈ = Σ y_i·F_z,i joins the two,
the same affine loads in a 3×3 system. With one road under both tracks, roll is locked and
the master is the pitch-plane one, bit for bit.
"""

from __future__ import annotations

import argparse
import sys
import pathlib
import shutil

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from trackedstation import _checks, _fmus
from trackedstation.description import Seat, Vehicle, layout, resolve  # noqa: F401 (Seat and Vehicle are this module's API too)

G = 9.80665


class Master:
    OUT = ["hull.force", "hull.forceX", "hull.moment"]

    def __init__(self, vehicle: Vehicle, road, speed: float, tolerance: float = 1e-6, fmu_path: str | None = None, uniform_road: bool = False, order: int = 2, lock_roll: bool | None = None):
        if order not in (1, 2):
            raise ValueError(f"order = {order!r}: the coupling is of order 1 (accelerations held over a step) or 2 (extrapolated linearly)")
        from trackedstation.terrain import Terrain

        if isinstance(road, Terrain):
            # the measured profiles travel among the FMU's resources
            fmu_path = str(road.fmu(fmu_path or _fmus.fmu("fmi2")))
            road = road.roads()
        two = isinstance(road, (tuple, list))
        if two and (len(road) != 2 or not all(isinstance(r, dict) for r in road)):
            raise TypeError(f"road = {road!r}: one dict of road.* parameters for both tracks, or a pair (left, right)")
        left, right = road if two else (road, road)
        n = vehicle.stations_per_side
        # roll is free where the tracks have roads of their own, unless locked
        self.roll_free = two if lock_roll is None else not lock_roll
        self.station_roads = [left] * n + [right] * n
        # the pivots' y: the left track at +B/2, the right at −B/2
        self.y = np.array([0.5 * vehicle.track_spacing] * n + [-0.5 * vehicle.track_spacing] * n)
        self.v = vehicle
        self.order = order
        fmu_path = fmu_path or _fmus.fmu("fmi2")
        self.md = read_model_description(fmu_path)
        self.vr = {var.name: var.valueReference for var in self.md.modelVariables}
        self.dir = extract(fmu_path)
        self.types = {var.name: var.type for var in self.md.modelVariables}
        self.zp = -vehicle.cg_height
        self.stations = []
        self.speed, self.tolerance, self.uniform = speed, tolerance, uniform_road
        self.layout = layout(vehicle)
        self.x = self.layout.x
        for k, xi in enumerate(self.x):
            self.stations.append(self.instance(k, xi))
        self.vin = [self.vr[n] for n in ("hull.zIn", "hull.vIn", "hull.aIn")]
        self.vout = [self.vr[n] for n in self.OUT]
        self.vaffine = [self.vr[n] for n in ("hull.force0", "hull.forceX0", "hull.moment0", "hull.forceSlope", "hull.forceXSlope", "hull.momentSlope")]
        self.t = 0.0
        self.q = np.zeros(4)  # z, ż, φ, φ̇ of the CG, from static
        self.r = np.zeros(2)  # θ, θ̇: the roll, the left side up (while roll is free)
        self.acc = np.zeros(2)  # z̈, φ̈ (and θ̈ while roll is free)
        self.before = None  # (z̈, φ̈) at the previous communication point and the step since it
        self.pending = None  # (accelerations, loads) solved at the current time (order 2)
        self.pitch_work = 0.0  # ∫ φ̇·Σ(M_i − z_P·F_x,i) dt: station moments on the pitching hull
        self.interface_work = 0.0  # ∫ Σ F_z,i·v_P,i dt: station loads on the hull at the pivots

    def instance(self, k, xi):
        fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir, modelIdentifier="TrackedStation", instanceName=f"station{k}")
        fmu.instantiate()
        fmu.setupExperiment(tolerance=self.tolerance, startTime=0.0)
        offset = 0.0 if self.uniform else float(xi)  # uniform: the same road under every station
        params = {
            **self.layout.designs[k],
            "coupling": 2,
            "coupling.order": self.order,
            "road.speed": self.speed,
            "road.offset": offset,
            "hull.mass": float(self.layout.shares[k]),
            **self.station_roads[k],
        }
        for name, value in params.items():
            kind = self.types[name]
            if kind == "Real":
                fmu.setReal([self.vr[name]], [float(value)])
            elif kind == "Boolean":
                fmu.setBoolean([self.vr[name]], [bool(value)])
            else:
                fmu.setInteger([self.vr[name]], [int(value)])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        return fmu

    def pivot(self, k):
        z, zd, phi, phid = self.q
        if self.roll_free:
            theta, thetad = self.r
            return z + self.x[k] * phi + self.y[k] * theta, zd + self.x[k] * phid + self.y[k] * thetad
        return z + self.x[k] * phi, zd + self.x[k] * phid

    def pivot_rate(self, k, a):
        """Station k's pivot's value of the rate `a` of the hull's coordinates (z̈, φ̈[, θ̈])."""
        if self.roll_free:
            return a[0] + self.x[k] * a[1] + self.y[k] * a[2]
        return a[0] + self.x[k] * a[1]

    def solve_accelerations(self):
        """(z̈, φ̈) consistent with the stations' loads. Each station's loads are affine in its
        pivot acceleration a: it reports them at a = 0 and their slopes (hull.force0,
        hull.forceSlope, …), which depend on its state only, so one read per station gives
        the whole dependence."""
        v = self.v
        rows_f, rows_d = [], []
        for k in range(len(self.stations)):
            zp, vp = self.pivot(k)
            self.stations[k].setReal(self.vin[:2], [zp, vp])
            r = self.stations[k].getReal(self.vaffine)
            rows_f.append(r[:3])  # loads at zero pivot acceleration
            rows_d.append(r[3:])  # d(F_z, F_x, M)/da
        F, D = np.array(rows_f), np.array(rows_d)
        x, zp = self.x, self.zp
        # M z̈ = Σ (F_z + D_z (z̈ + x φ̈)) − M g
        # J φ̈ = Σ x (F_z + D_z a) − zp (F_x + D_x a) + (M + D_M a),  a = z̈ + x φ̈
        moment_f = x * F[:, 0] - zp * F[:, 1] + F[:, 2]
        moment_d = x * D[:, 0] - zp * D[:, 1] + D[:, 2]
        if self.roll_free:
            return self.solve_with_roll(F, D, moment_f, moment_d)
        A = np.array([[v.mass - D[:, 0].sum(), -(D[:, 0] * x).sum()], [-moment_d.sum(), v.inertia - (moment_d * x).sum()]])
        b = np.array([F[:, 0].sum() - v.mass * G, moment_f.sum()])
        if v.lock_pitch:
            acc = np.array([b[0] / A[0, 0], 0.0])
        else:
            acc = np.linalg.solve(A, b)
        self.acc = acc
        a_pivot = acc[0] + x * acc[1]
        loads = F + D * a_pivot[:, None]
        return acc, loads

    def solve_with_roll(self, F, D, moment_f, moment_d):
        """(z̈, φ̈, θ̈) with roll free: the roll equation I θ̈ = Σ y_i F_z,i(a_Pi) joins the two,
        a_Pi = z̈ + x_i φ̈ + y_i θ̈ (the stations' own moments act about the lateral axis only)."""
        v, x, y = self.v, self.x, self.y
        Dz = D[:, 0]
        A = np.array(
            [
                [v.mass - Dz.sum(), -(Dz * x).sum(), -(Dz * y).sum()],
                [-moment_d.sum(), v.inertia - (moment_d * x).sum(), -(moment_d * y).sum()],
                [-(y * Dz).sum(), -(y * Dz * x).sum(), v.roll_inertia - (y * Dz * y).sum()],
            ]
        )
        b = np.array([F[:, 0].sum() - v.mass * G, moment_f.sum(), (y * F[:, 0]).sum()])
        if v.lock_pitch:
            keep = [0, 2]
            sub = np.linalg.solve(A[np.ix_(keep, keep)], b[keep])
            acc = np.array([sub[0], 0.0, sub[1]])
        else:
            acc = np.linalg.solve(A, b)
        self.acc = acc
        a_pivot = acc[0] + x * acc[1] + y * acc[2]
        loads = F + D * a_pivot[:, None]
        return acc, loads

    def step(self, h):
        """One communication step. Returns the accelerations and the loads the row of the
        step's end shows: with order 2 those solved at the end, with order 1 those held over
        the step."""
        if self.order == 2:
            return self.step_linear(h)
        acc, loads = self.solve_accelerations()
        for k, fmu in enumerate(self.stations):
            zp, vp = self.pivot(k)
            fmu.setReal(self.vin, [zp, vp, self.pivot_rate(k, acc)])
            fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        z, zd, phi, phid = self.q
        # the work of the held loads over the step (accelerations constant within it)
        dphi = h * phid + 0.5 * h * h * acc[1]
        dz_pivot = h * zd + 0.5 * h * h * acc[0] + self.x * dphi
        if self.roll_free:
            theta, thetad = self.r
            dz_pivot = dz_pivot + self.y * (h * thetad + 0.5 * h * h * acc[2])
            self.r = np.array([theta + h * thetad + 0.5 * h * h * acc[2], thetad + h * acc[2]])
        self.pitch_work += dphi * (loads[:, 2] - self.zp * loads[:, 1]).sum()
        self.interface_work += (loads[:, 0] * dz_pivot).sum()
        self.q = np.array([z + h * zd + 0.5 * h * h * acc[0], zd + h * acc[0], phi + h * phid + 0.5 * h * h * acc[1], phid + h * acc[1]])
        self.t += h
        return acc, loads

    def step_linear(self, h):
        """Second order: over [t_n, t_n + h] the accelerations follow the line through
        their values at t_{n-1} and t_n (held in the first step), z̈(τ) = z̈_n + j·τ; the
        stations get the pivot's j_i = j_z + x_i·j_φ as the derivative of hull.aIn, and the
        hull advances exactly along it. The loads' work over the step, with the loads linear
        between those solved at both ends, is a cubic in τ: Simpson's rule."""
        if self.pending is None:
            self.pending = self.solve_accelerations()
        acc, loads = self.pending
        jerk = np.zeros(len(acc)) if self.before is None else (acc - self.before[0]) / self.before[1]
        avr = [self.vin[2]]
        for k, fmu in enumerate(self.stations):
            zp, vp = self.pivot(k)
            fmu.setReal(self.vin, [zp, vp, self.pivot_rate(k, acc)])
            fmu.setRealInputDerivatives(avr, [1], [self.pivot_rate(k, jerk)])
            fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        z, zd, phi, phid = self.q
        theta, thetad = self.r

        def rates(tau):
            return zd + tau * acc[0] + 0.5 * tau * tau * jerk[0], phid + tau * acc[1] + 0.5 * tau * tau * jerk[1]

        def roll_rate(tau):
            return thetad + tau * acc[2] + 0.5 * tau * tau * jerk[2]

        self.q = np.array(
            [
                z + h * zd + h * h * (0.5 * acc[0] + h * jerk[0] / 6),
                zd + h * (acc[0] + 0.5 * h * jerk[0]),
                phi + h * phid + h * h * (0.5 * acc[1] + h * jerk[1] / 6),
                phid + h * (acc[1] + 0.5 * h * jerk[1]),
            ]
        )
        if self.roll_free:
            self.r = np.array([theta + h * thetad + h * h * (0.5 * acc[2] + h * jerk[2] / 6), thetad + h * (acc[2] + 0.5 * h * jerk[2])])
        self.t += h
        self.before = (acc, h)
        acc1, loads1 = self.pending = self.solve_accelerations()
        for s, weight in ((0.0, 1.0), (0.5, 4.0), (1.0, 1.0)):
            vz, vphi = rates(s * h)
            lo = (1 - s) * loads + s * loads1
            vp = vz + self.x * vphi
            if self.roll_free:
                vp = vp + self.y * roll_rate(s * h)
            self.interface_work += weight * h / 6 * (lo[:, 0] * vp).sum()
            self.pitch_work += weight * h / 6 * vphi * (lo[:, 2] - self.zp * lo[:, 1]).sum()
        return acc1, loads1

    def station_values(self, names):
        vrs = [self.vr[n] for n in names]
        return np.array([fmu.getReal(vrs) for fmu in self.stations])

    def energy(self):
        """The whole vehicle's audit: hull kinetic + gravity energy + the stations' mechanical
        energy + all dissipated work − the road's work − the pitch work of the station
        moments. A station's energy.externalWork holds the road's work and the hull's
        vertical work on it (−∫F_z·v_P), so the road's work is W_ext + ∫F_z·v_P."""
        v = self.v
        z, zd, phi, phid = self.q
        hull = 0.5 * v.mass * zd**2 + 0.5 * v.inertia * phid**2 + v.mass * G * z
        if self.roll_free:
            hull += 0.5 * v.roll_inertia * self.r[1] ** 2
        st = self.station_values(["energy.mechanical", "energy.dissipated", "energy.externalWork"])
        road_work = st[:, 2].sum() + self.interface_work
        return hull + st[:, 0].sum() + st[:, 1].sum() - road_work - self.pitch_work

    def exchanged(self):
        """Scale of the energy audit: dissipated plus the magnitude of the road's work."""
        st = self.station_values(["energy.dissipated", "energy.externalWork"])
        return st[:, 0].sum() + abs(st[:, 1].sum() + self.interface_work)

    def close(self):
        for fmu in self.stations:
            fmu.terminate()
            fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def simulate(vehicle, road, speed, t_end, h, record=("hull.z", "track.force"), tolerance=1e-6, uniform_road=False, progress=False, order=2, lock_roll=None):
    """The vehicle (a `Vehicle`, a description file's path or an example's name, see
    `trackedstation.description`) on `road` at `speed` m/s for `t_end` s in master steps of
    `h` s. `road`: a dict of the stations' road.* parameters, the same under both tracks, or a
    pair (left, right) of them, one per track (`two_tracks` makes the pair of a random
    road), or a measured `trackedstation.terrain.Terrain`. With one road the hull moves in
    bounce and pitch; with two it rolls too, unless `lock_roll`.

    One row per step: time t (s), bounce z (m), pitch phi (rad) and roll theta (rad, the left
    side up) of the CG, their accelerations acc_z (m/s²), acc_phi and acc_theta (rad/s²), the
    vertical acceleration at every seat, seats (name → m/s²), and at the driver's seat (or
    the first), driver_acc, the stations' loads, the `record`ed station outputs, the energy
    balance (J) and the exchanged work (J). `progress`: a tqdm bar per 100 steps. `order`:
    the coupling's, 2 (accelerations extrapolated linearly over a step) or 1 (held)."""
    from trackedstation.terrain import Terrain

    vehicle = resolve(vehicle)
    pair = isinstance(road, (tuple, list)) and len(road) == 2 and all(isinstance(r, dict) for r in road)
    if not (isinstance(road, (dict, Terrain)) or pair):
        raise TypeError(f"road = {road!r}: must be a dict of the stations' road.* parameters, a pair (left, right) of them, or a trackedstation.terrain.Terrain")
    if lock_roll is not None:
        lock_roll = _checks.boolean("lock_roll", lock_roll)
    speed = _checks.real("speed", speed, unit="m/s", positive=True)
    t_end = _checks.real("t_end", t_end, unit="s", positive=True)
    h = _checks.real("h", h, unit="s", positive=True)
    tolerance = _checks.real("tolerance", tolerance, positive=True)
    order = _checks.integer("order", order, choices=(1, 2))
    n, multiple = _checks.points(0.0, t_end, h, "the vehicle's run")
    if isinstance(record, str) or not all(isinstance(r, str) for r in record):
        raise TypeError(f"record = {record!r}: must be a list of the stations' variable names")
    m = Master(vehicle, road, speed, tolerance, uniform_road=uniform_road, order=order, lock_roll=lock_roll)
    rows = []
    e0 = m.energy()
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=n, unit="step", desc="vehicle", leave=False, miniters=100)
    for k in range(n):
        if bar is not None and k % 100 == 0:
            bar.update(min(100, n - k))
        # the last step ends at t_end (the shorter rest where t_end is not a multiple of h)
        acc, loads = m.step(h if multiple or k < n - 1 else t_end - m.t)
        z, zd, phi, phid = m.q
        st = m.station_values(list(record))
        if m.roll_free:
            seats = {name: acc[0] + seat.x * acc[1] + seat.y * acc[2] for name, seat in vehicle.seats.items()}
        else:
            seats = {name: acc[0] + seat.x * acc[1] for name, seat in vehicle.seats.items()}
        driver_acc = seats[vehicle.seat()[0]] if m.roll_free else acc[0] + vehicle.driver_x * acc[1]
        rows.append(
            {
                "t": m.t,
                "x": m.x,
                "z": z,
                "phi": phi,
                "acc_z": acc[0],
                "acc_phi": acc[1],
                "theta": m.r[0],
                "acc_theta": acc[2] if m.roll_free else 0.0,
                "driver_acc": driver_acc,
                "seats": seats,
                "loads": loads,
                "stations": st,
                "energy": m.energy() - e0,
                "exchanged": m.exchanged(),
            }
        )
    m.close()
    if bar is not None:
        bar.close()
    return rows


def two_tracks(road: dict, vehicle):
    """A road on the vehicle's two tracks: for a random road the pair (left, right), the right
    track the surface's other line, the vehicle's track spacing to the right (docs/model.md
    §12); a deterministic profile lies the same under both, and stays one road (the hull
    does not roll on it)."""
    vehicle = resolve(vehicle)
    if not isinstance(road, dict):
        raise TypeError(f"road = {road!r}: a dict of the stations' road.* parameters")
    if road.get("road.profile") == 3:
        spacing = {"road.trackSpacing": float(vehicle.track_spacing)}
        return {**road, **spacing, "road.track": 1}, {**road, **spacing, "road.track": 2}
    return dict(road)


CASES = {
    "bump": ("0.1 m bump at 8 m/s", {"road.profile": 2, "road.start": 4.0}, 8.0, 4.0),
    "random": ("class D random road at 10 m/s", {"road.profile": 3, "road.isoClass": 4, "road.start": 4.0}, 10.0, 6.0),
}


def add_vehicle_argument(parser: argparse.ArgumentParser) -> None:
    from trackedstation.description import EXAMPLES, argument

    parser.add_argument(
        "--vehicle",
        type=_checks._arg(argument),
        default=None,
        metavar="FILE",
        help=f"a vehicle description file (docs/vehicle.md), or one the package ships: {', '.join(EXAMPLES)} (default: the default tank)",
    )


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_vehicle_argument(parser)
    parser.add_argument("--road", choices=["bump", "random", "both"], default="bump", help="the 0.1 m bump at 8 m/s, the class D road at 10 m/s, or both side by side")
    parser.add_argument("--h", type=_checks.seconds, default=1e-3, help="the master's communication step in s (docs/vehicle.md gives the error against it)")
    parser.add_argument(
        "--tracks",
        choices=["one", "two"],
        default="two",
        help="two: each track on its own line of the road (a random road's right track coherent with the left, docs/model.md §12) and the hull free to roll; one: one profile under both, the hull in bounce and pitch",
    )
    add_terrain_arguments(parser)
    parser.add_argument("--out", default="out/vehicle", help="folder for the figure and the CSV")
    parser.add_argument("--docs", action="store_true", help="write the figure of both roads to docs/figures/vehicle.png (tracked, in a checkout) instead of --out")


def add_terrain_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--terrain",
        nargs="+",
        metavar="CSV",
        default=None,
        help="a measured profile instead of --road: a CSV of distance (m) and elevation (m) for both tracks, or two, the left track's and the right's (docs/vehicle.md, Measured terrain)",
    )
    parser.add_argument("--speed", type=_checks.seconds, default=8.0, help="with --terrain: the speed in m/s")
    parser.add_argument("--start", type=float, default=4.0, help="with --terrain: where the profile begins, in m ahead of the CG")


def terrain_of(args: argparse.Namespace, vehicle):
    """The command's measured terrain, checked against the wheels it carries, or None."""
    if not args.terrain:
        return None
    from trackedstation.terrain import Terrain

    if len(args.terrain) > 2:
        raise ValueError(f"--terrain {' '.join(args.terrain)}: one profile for both tracks, or two (left, right)")
    vehicle = resolve(vehicle)
    radius = min(float(vehicle.design(k).get("wheel.radius", 0.35)) for k in range(2 * vehicle.stations_per_side))
    return Terrain(*args.terrain, start=args.start, wheel_radius=radius)


def command(args: argparse.Namespace) -> None:
    terrain = terrain_of(args, args.vehicle)
    if terrain is not None:
        cases = {"terrain": (f"measured terrain {terrain.left.name}" + (f" / {terrain.right.name}" if terrain.two_tracks else "") + f" at {args.speed:g} m/s", terrain, args.speed, terrain.duration(args.speed, resolve(args.vehicle)))}
    else:
        cases = {name: CASES[name] for name in (["bump", "random"] if args.docs or args.road == "both" else [args.road])}
    figure(_fmus.docs_folder() / "figures" if args.docs else pathlib.Path(args.out), args.h, cases, csv=not args.docs, vehicle=args.vehicle, tracks=args.tracks)


def main(argv=None) -> int:
    """`python -m trackedstation.vehicle`: the same as `trackedstation vehicle`."""
    from trackedstation.cli import main as cli

    return cli(["vehicle", *(sys.argv[1:] if argv is None else argv)])


def write_csv(path: pathlib.Path, rows, record):
    header = ["t", "z", "phi", "theta", "acc_z", "acc_phi", "acc_theta", "driver_acc"]
    seats = list(rows[0]["seats"])
    n = len(rows[0]["stations"])
    header += [f"seat.{name}.a" for name in seats]
    header += [f"station{k}.{name}" for k in range(n) for name in record]
    with path.open("w") as fh:
        fh.write(",".join(header) + "\n")
        for r in rows:
            values = [r["t"], r["z"], r["phi"], r["theta"], r["acc_z"], r["acc_phi"], r["acc_theta"], r["driver_acc"], *(r["seats"][s] for s in seats), *np.asarray(r["stations"]).ravel()]
            fh.write(",".join(repr(float(v)) for v in values) + "\n")


def seat_metrics(rows, h: float) -> dict:
    """Every seat's ride metrics over the run (`trackedstation.ride.metrics`)."""
    from trackedstation import ride

    return {name: ride.metrics([r["seats"][name] for r in rows], h) for name in rows[0]["seats"]}


def write_ride(path: pathlib.Path, metrics: dict):
    with path.open("w") as fh:
        fh.write("seat,aw_rms_m_s2,vdv_m_s1.75,absorbed_power_W\n")
        for name, m in metrics.items():
            fh.write(f"{name},{m['aw_rms']:.6g},{m['vdv']:.6g},{m['absorbed_power']:.6g}\n")


def figure(out: pathlib.Path, h: float, roads=("bump", "random"), csv=True, vehicle=None, tracks="two"):
    """The vehicle on each road: `roads` names of `CASES`, or a dict of name → (title, road,
    speed, end time)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    veh = resolve(vehicle)
    cases = roads if isinstance(roads, dict) else {name: CASES[name] for name in roads}
    roads = list(cases)
    record = ("hull.z", "track.force")
    fig, axes = plt.subplots(4, len(roads), figsize=(6 * len(roads), 10), sharex="col", squeeze=False)
    out.mkdir(parents=True, exist_ok=True)
    for col, name in enumerate(roads):
        title, road, speed, t_end = cases[name]
        if isinstance(road, dict) and tracks == "two":
            road = two_tracks(road, veh)
        rows = simulate(veh, road, speed, t_end, h, record=record, progress=True)
        metrics = seat_metrics(rows, h)
        if csv:
            write_csv(out / f"vehicle_{name}.csv", rows, record)
            write_ride(out / f"ride_{name}.csv", metrics)
            print(f"wrote {out / f'vehicle_{name}.csv'} and {out / f'ride_{name}.csv'}")
        for seat, m in metrics.items():
            print(f"  {name}, {seat}: aw {m['aw_rms']:.3f} m/s², VDV {m['vdv']:.3f} m/s^1.75, absorbed power {m['absorbed_power']:.3f} W")
        t = np.array([r["t"] for r in rows])
        axes[0, col].plot(t, 1e3 * np.array([r["z"] for r in rows]))
        axes[1, col].plot(t, np.degrees([r["phi"] for r in rows]), color="C1")
        axes[2, col].plot(t, np.degrees([r["theta"] for r in rows]), color="C2")
        for j, seat in enumerate(veh.seats):
            axes[3, col].plot(t, [r["seats"][seat] for r in rows], color=f"C{3 + j}", lw=1.0, label=f"{seat} (x = {veh.seats[seat].x:g} m): aw {metrics[seat]['aw_rms']:.2f} m/s²")
        axes[3, col].legend(fontsize=7, loc="lower right")
        axes[0, col].set_title(title + (", two tracks" if isinstance(road, tuple) else ""))
        axes[3, col].set_xlabel("time (s)")
    axes[0, 0].set_ylabel("bounce at CG (mm)")
    axes[1, 0].set_ylabel("pitch, nose up + (deg)")
    axes[2, 0].set_ylabel("roll, left side up + (deg)")
    axes[3, 0].set_ylabel("seats' vertical acc. (m/s²)")
    for a in axes.flat:
        a.grid(alpha=0.3)
    n = veh.stations_per_side
    hull = "a bounce–pitch–roll hull" if tracks == "two" else "a bounce–pitch hull"
    fig.suptitle(f"{veh.name}: 2 × {n} TrackedStation FMUs (hullDriven) under {hull}\nfmpy master, {h * 1e3:g} ms steps; aw: ISO 2631-1 weighted r.m.s. over the run", fontsize=10)
    fig.tight_layout()
    fig.savefig(out / "vehicle.png", dpi=110)
    print(f"wrote {out / 'vehicle.png'}")


if __name__ == "__main__":
    sys.exit(main())
