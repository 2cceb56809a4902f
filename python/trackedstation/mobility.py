"""NRMM mobility limits: the 6-watt ride-limited speed against the terrain's RMS elevation,
and the 2.5 g shock-limited speed against the height of a half-round obstacle, for a
vehicle (the default tank, or `--vehicle FILE`, at its driver's seat or `--seat NAME`) in the
fmpy master of `trackedstation.vehicle`, and for one of its stations on its own.

    trackedstation mobility [--vehicle FILE] [--seat NAME] [--quick] [--sensitivity]
                            [--workers 2] [--docs] [--scheduler ADDRESS] [--fmu PATH]
                            [--out out/mobility]

Method (docs/mobility.md):
- ride: the vehicle drives an ISO 8608 random road whose 60-ft RMS elevation is set
  (`road.rmsElevation`), `RIDE_RUN_IN` m from rest and then `RIDE_MEASURED` m; the absorbed
  power is the mean over the measured stretch of the squared output of the absorbed-power
  filter (docs/model.md §7) applied to the vertical acceleration at the driver's seat, in
  ft/s². Each roughness is searched on `RIDE_SEEDS` roads (their phases' seeds), and the limit
  is reported as the seeds' mean speed with their spread;
- shock: the vehicle crosses a half-round of the given height (`road.profile = halfRound`,
  met by the road wheels' envelope); the vertical acceleration at the driver's seat is
  low-passed at 30 Hz (4th-order Butterworth, causal) and its largest magnitude taken;
- each limit speed is found by a bracketed root search on speed: the criterion on a grid of
  speeds in [SPEED_MIN, SPEED_MAX], then Brent's method in the first bracket where it crosses
  its limit, to `SPEED_TOL`. A limit outside the searched range is reported as such.
- the seat is the vehicle's driver's (the default tank's: 2.6 m ahead of the CG), on the hull
  (bounce + pitch), or `--seat`. For one station, the station's hull (its sprung mass, the
  vehicle's share, with the design all its stations share) carries the seat.

The runs spread over Dask (a local cluster of `--workers` processes, or `--scheduler`): one
task per limit, with a progress bar over the tasks. The workers import `trackedstation`: an
existing cluster needs it installed. Each finished limit is written to `<out>/<run id>/limits/`, and a later
invocation skips what is there (resume; `--quick` and `--sensitivity` share the store). The
run id covers every setting that changes a result. The CSV and PNG curves go to `<out>/<run id>/` and, as the
latest, to `<out>/`.
"""

from __future__ import annotations

import argparse
import sys
import hashlib
import json
import pathlib
import time

import numpy as np

from trackedstation import _checks, _fmus

G = 9.80665
FOOT = 0.3048
INCH = 0.0254

RIDE_LIMIT_W = 6.0
SHOCK_LIMIT_G = 2.5
RMS_INCHES = [0.5, 1.0, 1.5, 2.0, 3.0, 4.0]
OBSTACLE_INCHES = [4.0, 6.0, 8.0, 10.0, 12.0]
SPEED_MIN, SPEED_MAX = 2.0, 25.0  # m/s
SPEED_GRID = [2.0, 4.0, 7.0, 11.0, 16.0, 25.0]
SPEED_TOL = 0.1  # m/s
RIDE_RUN_IN = 100.0  # m of random road from rest before the power is averaged (the suspension's and the filter's transients)
RIDE_MEASURED = 300.0  # m over which it is averaged
RIDE_SEEDS = (1, 2, 3)  # the road seeds of each ride limit
# s: the fmpy master's communication step for the ride criterion, at its second-order
# coupling. From the work against precision (docs/vehicle.md): a coupling error of 0.025 % of
# the bounce, pitch and driver's acceleration on the bump; the ride power at 2 ms is within
# 0.2 % of its value at 1 ms (at 5 ms 1.5 %, too coarse for the 0.1 m/s speed search)
VEHICLE_STEP = 2e-3
# s: the step for the shock criterion. An obstacle's impacts are shorter than a millisecond,
# and the hull receives the stations' loads at the communication points only: the 2.5 g peak
# over a 12-in half-round at 47.6 km/h reads 2.22 g at 2 ms, 2.42 at 1 ms, 2.52, 2.47 and 2.50
# at 0.5, 0.25 and 0.125 ms (at either coupling order), so the shock runs at 0.25 ms
VEHICLE_SHOCK_STEP = 2.5e-4
STATION_STEP = 1e-3
LOWPASS_HZ = 30.0
LOWPASS_ORDER = 4


# ---- building blocks ---------------------------------------------------------------------


def absorbed_power_tf():
    """docs/model.md §7's absorbed-power filter on acceleration in ft/s² (`ride.absorbed_power_tf`)."""
    from trackedstation.ride import absorbed_power_tf

    return absorbed_power_tf()


def absorbed_power(acc, dt, skip=0.0):
    """Absorbed power (W) of a vertical acceleration signal (m/s², samples every dt from rest):
    the mean of the filter's squared output (the filter from rest) over the signal after its
    first `skip` seconds."""
    from scipy import signal

    acc = np.asarray(acc, dtype=float)
    t = np.arange(len(acc)) * dt
    _, y, _ = signal.lsim(absorbed_power_tf(), acc / FOOT, t)
    k = int(np.searchsorted(t, skip - 0.5 * dt))
    if len(t) - k < 2:
        raise ValueError(f"skip = {skip} s leaves fewer than two samples of a {t[-1]} s signal")
    return float(np.trapezoid(y[k:] ** 2, t[k:]) / (t[-1] - t[k]))


def lowpass(acc, dt, cutoff=LOWPASS_HZ, order=LOWPASS_ORDER):
    """The acceleration low-passed as for the shock criterion: a causal Butterworth filter of
    the given order at `cutoff` Hz, from rest."""
    from scipy import signal

    sos = signal.butter(order, cutoff, btype="low", fs=1.0 / dt, output="sos")
    return signal.sosfilt(sos, np.asarray(acc, dtype=float))


def peak(signal_values):
    """The largest magnitude of a signal, and where it is."""
    values = np.abs(np.asarray(signal_values, dtype=float))
    k = int(np.argmax(values))
    return float(values[k]), k


def find_limit(criterion, limit, grid=SPEED_GRID, tol=SPEED_TOL):
    """The lowest speed at which criterion(speed) reaches `limit`: the criterion on the grid,
    then Brent's method in the first bracket where it crosses, each speed simulated once.
    Returns a dict with the speed (None outside the range), the status ('found', 'below
    range': already at the limit at the lowest speed, 'above range': below the limit at every
    speed searched), and every evaluation made."""
    from scipy.optimize import brentq

    evaluations = []
    known = {}

    def f(v):
        # Brent's method starts from the bracket's end points, already simulated on the grid
        v = float(v)
        if v not in known:
            known[v] = float(criterion(v))
            evaluations.append((v, known[v]))
        return known[v] - limit

    previous = None
    for v in grid:
        fv = f(v)
        if fv >= 0.0:
            if previous is None:
                return {"speed": None, "status": "below range", "evaluations": evaluations}
            speed = brentq(f, previous, v, xtol=tol)
            return {"speed": float(speed), "status": "found", "evaluations": evaluations}
        previous = v
    return {"speed": None, "status": "above range", "evaluations": evaluations}


# ---- one run of the criterion ------------------------------------------------------------


def station_run(params, duration, h, fmu_path=None, outputs=("hull.a",)):
    """One freeHull station (CS) over `duration` s with communication step h: the outputs at
    every step."""
    import shutil

    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    fmu_path = fmu_path or _fmus.fmu("fmi2")
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    types = {v.name: v.type for v in md.modelVariables}
    unzipdir = extract(fmu_path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="TrackedStation", instanceName="mobility")
    try:
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        for name, value in params.items():
            if types[name] == "Real":
                fmu.setReal([vr[name]], [float(value)])
            else:
                fmu.setInteger([vr[name]], [int(value)])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        n = int(round(duration / h))
        rows = np.empty((n, len(outputs)))
        refs = [vr[o] for o in outputs]
        for k in range(n):
            fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
            rows[k] = fmu.getReal(refs)
        fmu.terminate()
        return rows
    finally:
        fmu.freeInstance()
        shutil.rmtree(unzipdir, ignore_errors=True)


def vehicle_of(task) -> "object":
    """The task's vehicle (the default tank when the task names none)."""
    from trackedstation.description import Seat, Vehicle

    d = task.get("vehicle")
    if d is None:
        return Vehicle()
    return Vehicle(**{**d, "station_x": tuple(d["station_x"]), "seats": {k: Seat(**s) for k, s in d["seats"].items()}})


def vehicle_entry(vehicle) -> dict | None:
    """A vehicle as a task holds it (JSON, so that it enters the task's key), None for the
    default tank."""
    import dataclasses

    from trackedstation.description import Vehicle

    if vehicle is None or dataclasses.replace(vehicle, source=Vehicle().source) == Vehicle():
        return None
    d = dataclasses.asdict(vehicle)
    d["station_x"] = list(d["station_x"])
    d.pop("source")
    return d


def driver_acceleration(kind, road, speed, duration, fmu_path=None, vehicle_step=VEHICLE_STEP, vehicle=None, seat=None):
    """The vertical acceleration at a seat (m/s²; the driver's, or `seat`) and its sample
    interval (the vehicle's at `vehicle_step`). `vehicle`: a Vehicle (default: the default
    tank); for one station, its share of the hull and its stations' common design."""
    from trackedstation import vehicle as veh

    v = vehicle if vehicle is not None else veh.Vehicle()
    if kind == "station":
        base = {} if vehicle is None else {**v.parameters, "hull.mass": v.hull_mass / (2 * v.stations_per_side)}
        rows = station_run({**base, **road, "road.speed": speed}, duration, STATION_STEP, fmu_path)
        return rows[:, 0], STATION_STEP
    x = v.seat(seat)[1].x
    m = veh.Master(v, road, speed, fmu_path=fmu_path)
    try:
        acc = []
        for _ in range(int(round(duration / vehicle_step))):
            a, _ = m.step(vehicle_step)
            acc.append(a[0] + x * a[1])
    finally:
        m.close()
    return np.array(acc), vehicle_step


def ride_power(kind, rms, speed, design, fmu_path=None, seed=RIDE_SEEDS[0], vehicle=None, seat=None):
    """Absorbed power (W) at the seat at this speed: the mean over `RIDE_MEASURED` m of
    road after `RIDE_RUN_IN` m from rest, on the random road of this seed."""
    road = {"road.profile": 3, "road.rmsElevation": rms, "road.seed": seed, "road.start": 0.0, **design}
    acc, dt = driver_acceleration(kind, road, speed, (RIDE_RUN_IN + RIDE_MEASURED) / speed, fmu_path, vehicle=vehicle, seat=seat)
    return absorbed_power(acc, dt, skip=RIDE_RUN_IN / speed)


def shock_g(kind, height, speed, design, fmu_path=None, vehicle=None, seat=None):
    """Peak low-passed vertical acceleration at the seat (g) crossing the half-round."""
    from trackedstation.description import Vehicle

    v = vehicle if vehicle is not None else Vehicle()
    x = np.array(v.station_x, dtype=float) - (0.0 if v.cg_x == "balanced" else float(v.cg_x))
    # m: every road wheel behind the obstacle at the start, at least 1 m behind it (the
    # default tank's front pivot is 2.8 m ahead of the CG), and the run long enough for the
    # rear one to cross it
    start = max(4.0, float(x.max()) + 1.0)
    length = start + 2.0 * height + (max(6.0, float(x.max() - x.min()) + 1.0) if kind == "vehicle" else 0.0) + 4.0
    road = {"road.profile": 4, "road.bumpHeight": height, "road.start": start, **design}
    acc, dt = driver_acceleration(kind, road, speed, length / speed, fmu_path, VEHICLE_SHOCK_STEP, vehicle, seat)
    return peak(lowpass(acc, dt))[0] / G


def limit_task(task, fmu_path=None):
    """One limit: the root search of one criterion at one roughness or obstacle height."""
    t0 = time.perf_counter()
    kind, criterion, level, design = task["kind"], task["criterion"], task["level"], task["design"]
    vehicle = vehicle_of(task) if "vehicle" in task else None
    seat = task.get("seat")
    if criterion == "ride":
        seed = task.get("seed", RIDE_SEEDS[0])
        result = find_limit(lambda v: ride_power(kind, level * INCH, v, design, fmu_path, seed, vehicle, seat), RIDE_LIMIT_W)
    else:
        result = find_limit(lambda v: shock_g(kind, level * INCH, v, design, fmu_path, vehicle, seat), SHOCK_LIMIT_G)
    return {**task, **result, "wall_s": time.perf_counter() - t0}


def limit(kind: str = "station", criterion: str = "shock", level: float = 6.0, design: dict | None = None, fmu_path: str | None = None, seed: int = RIDE_SEEDS[0]) -> dict:
    """One limit speed, in this process (for the ride, on the road of one `seed`; the
    command's curves combine `RIDE_SEEDS`).

    kind: "station" (one station carrying its share of the hull) or "vehicle" (the 14-station
        vehicle in the fmpy master).
    criterion: "ride" (the speed where the absorbed power at the driver reaches 6 W; `level`
        is the terrain's RMS elevation in inches) or "shock" (the speed where the low-passed
        peak vertical acceleration at the driver reaches 2.5 g; `level` is the half-round's
        height in inches).
    design: station parameters (docs/variables.md), e.g. {"hsu.chargePressure": 9e6}.

    Returns a dict: "speed" (m/s, None outside 2–25 m/s), "status" ("found", "below range",
    "above range"), "evaluations" ([speed m/s, criterion value in W or g] pairs), "wall_s".
    """
    if kind not in ("station", "vehicle"):
        raise ValueError(f"kind {kind!r}: 'station' or 'vehicle'")
    if criterion not in ("ride", "shock"):
        raise ValueError(f"criterion {criterion!r}: 'ride' or 'shock'")
    if not level > 0:
        raise ValueError(f"level {level}: an RMS elevation or an obstacle height in inches, > 0")
    task = {"kind": kind, "criterion": criterion, "level": float(level), "design": dict(design or {})}
    if criterion == "ride":
        task["seed"] = int(seed)
    return limit_task(task, fmu_path)


# ---- the sweep ---------------------------------------------------------------------------


def tasks_for(kinds, design=None, rms=RMS_INCHES, heights=OBSTACLE_INCHES, seeds=RIDE_SEEDS, vehicle=None, seat=None):
    """The limits to search: per kind, a ride limit per roughness and seed, a shock limit per
    obstacle height. A `vehicle` other than the default tank, and a `seat` other than its
    driver's, are part of each task (and of its key)."""
    design = design or {}
    extra = {}
    entry = vehicle_entry(vehicle)
    if entry is not None:
        extra["vehicle"] = entry
    if seat is not None and seat != (vehicle.seat()[0] if vehicle is not None else "driver"):
        extra["seat"] = seat
    out = []
    for kind in kinds:
        out += [{"kind": kind, "criterion": "ride", "level": r, "design": design, "seed": s, **extra} for r in rms for s in seeds]
        out += [{"kind": kind, "criterion": "shock", "level": h, "design": design, **extra} for h in heights]
    return out


def run_id(fmu_path, settings):
    """A hash of everything that changes a result: the FMU's GUID and the method's settings."""
    from fmpy import read_model_description

    guid = read_model_description(fmu_path or _fmus.fmu("fmi2")).guid
    key = {
        "guid": guid,
        "ride_window": [RIDE_RUN_IN, RIDE_MEASURED],
        "ride_seeds": list(RIDE_SEEDS),
        "vehicle_step": VEHICLE_STEP,
        "vehicle_shock_step": VEHICLE_SHOCK_STEP,
        "station_step": STATION_STEP,
        "grid": SPEED_GRID,
        "tol": SPEED_TOL,
        "lowpass": [LOWPASS_HZ, LOWPASS_ORDER],
        **settings,
    }
    return hashlib.sha1(json.dumps(key, sort_keys=True).encode()).hexdigest()[:12]


def task_key(task):
    return hashlib.sha1(json.dumps(task, sort_keys=True).encode()).hexdigest()[:12]


def run(tasks, out, workers=2, scheduler=None, fmu_path=None, quiet=False):
    """Run the tasks not yet in `out/limits/` on Dask; return every result."""
    from distributed import Client, LocalCluster, as_completed
    from tqdm import tqdm

    fmu_path = fmu_path or _fmus.fmu("fmi2")
    done_dir = out / "limits"
    done_dir.mkdir(parents=True, exist_ok=True)
    results = {}
    for task in tasks:
        path = done_dir / f"{task_key(task)}.json"
        if path.exists():
            results[task_key(task)] = json.loads(path.read_text())
    todo = [t for t in tasks if task_key(t) not in results]
    if not quiet and len(results):
        print(f"resuming: {len(results)} of {len(tasks)} limits already in {done_dir}", flush=True)
    if todo:
        cluster = None if scheduler else LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(scheduler) if scheduler else Client(cluster)
        bar = tqdm(total=len(tasks), initial=len(results), unit="limit", desc="mobility limits", disable=quiet)
        try:
            futures = {client.submit(limit_task, t, fmu_path=fmu_path, pure=False): t for t in todo}
            for future in as_completed(futures):
                r = future.result()
                key = task_key(futures[future])
                (done_dir / f"{key}.json").write_text(json.dumps(r))
                results[key] = r
                bar.update(1)
                if not quiet:
                    speed = f"{r['speed']:.2f} m/s ({r['speed'] * 3.6:.1f} km/h)" if r["speed"] is not None else r["status"]
                    unit = f"in RMS, seed {r['seed']}" if r["criterion"] == "ride" else "in half-round"
                    bar.write(f"{r['kind']} {r['criterion']} {r['level']:g} {unit}: {speed}, {len(r['evaluations'])} runs, {r['wall_s']:.0f} s")
        finally:
            bar.close()
            client.close()
            if cluster is not None:
                cluster.close()
    return [results[task_key(t)] for t in tasks]


def combine(results):
    """One row per limit: a ride limit's seeds combined into their mean speed (m/s) and its
    spread (the lowest and highest seed's), a shock limit as it is. The status is "found"
    when every seed found its speed; when none did and they agree, theirs; else "mixed"
    (the found seeds' speeds are kept)."""
    groups = {}
    for r in results:
        key = json.dumps([r["kind"], r["criterion"], r["level"], r["design"]], sort_keys=True)
        groups.setdefault(key, []).append(r)
    rows = []
    for group in groups.values():
        first = group[0]
        found = [r["speed"] for r in group if r["speed"] is not None]
        statuses = {r["status"] for r in group}
        status = statuses.pop() if len(statuses) == 1 else "mixed"
        rows.append(
            {
                "kind": first["kind"],
                "criterion": first["criterion"],
                "level": first["level"],
                "design": first["design"],
                "speed": float(np.mean(found)) if found else None,
                "low": min(found) if found else None,
                "high": max(found) if found else None,
                "seeds": [r.get("seed") for r in group if "seed" in r],
                "status": status,
                "runs": sum(len(r["evaluations"]) for r in group),
            }
        )
    return rows


def write_outputs(results, out, vehicle_label="14-station vehicle", seat="driver"):
    import csv

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out.mkdir(parents=True, exist_ok=True)
    results = combine(results)

    def kmh(v):
        return "" if v is None else f"{v * 3.6:.2f}"

    with (out / "limits.csv").open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["kind", "criterion", "level_in", "speed_m_s", "speed_km_h", "low_km_h", "high_km_h", "seeds", "status", "runs"])
        for r in results:
            speed = "" if r["speed"] is None else f"{r['speed']:.3f}"
            w.writerow([r["kind"], r["criterion"], r["level"], speed, kmh(r["speed"]), kmh(r["low"]), kmh(r["high"]), " ".join(map(str, r["seeds"])), r["status"], r["runs"]])
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.2))
    for ax, criterion, xlabel, title in [
        (axes[0], "ride", "RMS elevation (in), wavelengths ≤ 60 ft", f"Ride-limited speed: 6 W absorbed power at the {seat}"),
        (axes[1], "shock", "half-round obstacle height (in)", f"Shock-limited speed: 2.5 g peak at the {seat} (30 Hz low-pass)"),
    ]:
        for kind, style in [("vehicle", "o-"), ("station", "s--")]:
            rows = [r for r in results if r["kind"] == kind and r["criterion"] == criterion]
            if not rows:
                continue
            shown = [r for r in rows if r["speed"] is not None]
            x = [r["level"] for r in shown]
            y = np.array([r["speed"] * 3.6 for r in shown])
            spread = np.array([[r["speed"] - r["low"], r["high"] - r["speed"]] for r in shown]).T * 3.6 if shown else None
            label = f"{vehicle_label}" if kind == "vehicle" else "one station"
            if criterion == "ride" and shown:
                ax.errorbar(x, y, yerr=spread, fmt=style, capsize=3, label=f"{label} (mean of {len(shown[0]['seeds'])} roads, range)")
            else:
                ax.plot(x, y, style, label=label)
            color = ax.lines[-1].get_color() if x else None
            lift = 1.02 if kind == "vehicle" else 0.98  # markers of the two side by side
            above = [r["level"] for r in rows if r["status"] == "above range"]
            if above:
                ax.plot(above, [SPEED_MAX * 3.6 * lift] * len(above), "^", color=color, label=f"{label}: above {SPEED_MAX * 3.6:.0f} km/h")
            below = [r["level"] for r in rows if r["status"] == "below range"]
            if below:
                ax.plot(below, [SPEED_MIN * 3.6 * (2 - lift)] * len(below), "v", color=color, label=f"{label}: below {SPEED_MIN * 3.6:.0f} km/h")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("speed (km/h)")
        ax.set_title(title, fontsize=10)
        ax.set_ylim(0, SPEED_MAX * 3.6 * 1.08)
        ax.grid(alpha=0.3)
        # below the axes: the curves reach every corner
        ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, frameon=False)
    fig.tight_layout()
    fig.savefig(out / "limits.png", dpi=110)
    plt.close(fig)


SENSITIVITY = [
    ("default", {}),
    ("charge 90 bar", {"hsu.chargePressure": 90e5}),
    ("charge 130 bar", {"hsu.chargePressure": 130e5}),
    ("damping × 0.5", {"hsu.dampingBump": 0.75e5, "hsu.dampingRebound": 0.75e5}),
    ("damping × 2", {"hsu.dampingBump": 3e5, "hsu.dampingRebound": 3e5}),
]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from trackedstation.vehicle import add_vehicle_argument

    add_vehicle_argument(parser)
    parser.add_argument("--seat", default=None, help="the seat whose acceleration the limits hold (default: the vehicle's driver, else its first seat)")
    parser.add_argument("--quick", action="store_true", help="one station only, at two roughnesses and two heights (a check, not the curves)")
    parser.add_argument("--sensitivity", action="store_true", help="also the station's limits at other charging pressures and dampings (a table, sensitivity.csv)")
    parser.add_argument("--workers", type=int, default=2, help="processes of the local Dask cluster")
    parser.add_argument("--scheduler", default=None, help="address of an existing Dask scheduler, instead of a local cluster")
    parser.add_argument("--fmu", default=None, help="the station FMU, at a path every worker can read (default: the package's, trackedstation.fmu('fmi2'))")
    parser.add_argument("--out", default="out/mobility", help="output folder")
    parser.add_argument("--docs", action="store_true", help="also write the README's figure, docs/figures/mobility_limits.png (tracked, in a checkout)")


def command(args: argparse.Namespace) -> None:
    if args.workers < 1:
        raise SystemExit(f"--workers {args.workers}: at least 1")
    fmu_path = str(_checks.fmu_file("--fmu", args.fmu).resolve()) if args.fmu else _fmus.fmu("fmi2")
    _checks.out_folder("--out", args.out)
    from trackedstation.description import Vehicle

    vehicle = args.vehicle
    seat_name = (vehicle or Vehicle()).seat(args.seat)[0]
    label = f"{2 * (vehicle or Vehicle()).stations_per_side}-station vehicle" if vehicle is None else (vehicle or Vehicle()).name
    if args.quick:
        tasks = tasks_for(["station"], rms=[1.0, 3.0], heights=[6.0, 10.0], vehicle=vehicle, seat=seat_name)
    else:
        tasks = tasks_for(["vehicle", "station"], vehicle=vehicle, seat=seat_name)
    if args.sensitivity:
        for _, design in SENSITIVITY[1:]:
            tasks += tasks_for(["station"], design, vehicle=vehicle, seat=seat_name)
    # --quick and --sensitivity choose tasks, they change no task's result: every invocation
    # with the same FMU and method shares one store of finished limits
    out = pathlib.Path(args.out) / run_id(fmu_path, {})
    t0 = time.perf_counter()
    results = run(tasks, out, args.workers, args.scheduler, fmu_path)
    main_results = [r for r in results if not r["design"]]
    write_outputs(main_results, out, label, seat_name.replace("_", " "))
    write_outputs(main_results, pathlib.Path(args.out), label, seat_name.replace("_", " "))
    if args.docs:
        import shutil

        shutil.copy(pathlib.Path(args.out) / "limits.png", _fmus.docs_folder() / "figures" / "mobility_limits.png")
    if args.sensitivity:
        import csv

        with (pathlib.Path(args.out) / "sensitivity.csv").open("w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["design", "criterion", "level_in", "speed_km_h", "low_km_h", "high_km_h", "status"])
            rows = combine(results)
            for name, design in SENSITIVITY:
                for r in rows:
                    if r["kind"] == "station" and r["design"] == design:
                        kmh = ["" if v is None else f"{v * 3.6:.1f}" for v in (r["speed"], r["low"], r["high"])]
                        w.writerow([name, r["criterion"], r["level"], *kmh, r["status"]])
    print(f"{len(results)} limits in {time.perf_counter() - t0:.0f} s; curves in {args.out}/limits.csv and limits.png (run {out.name})")


def main(argv=None) -> int:
    """`python -m trackedstation.mobility`: the same as `trackedstation mobility`."""
    from trackedstation.cli import main as cli

    return cli(["mobility", *(sys.argv[1:] if argv is None else argv)])


if __name__ == "__main__":
    sys.exit(main())
