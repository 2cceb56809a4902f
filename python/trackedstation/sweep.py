"""Design sweep: a grid of suspension designs and driving conditions, one TrackedStation run
per point, on Dask.

    trackedstation sweep [--vehicle FILE] [--grid full|small] [--workers 2]
                         [--scheduler ADDRESS] [--out out/sweep] [--distance 200] [--fmu PATH]

Each run drives one station (freeHull) over `--distance` metres of an ISO 8608 road and
records ride.awRms, ride.vdv, ride.absorbedPower at the end, the peak wheel travel (bump and
rebound), the time spent on the stops and the time with the wheel off the ground. Results go
to `<out>/results.csv`, one row per run, appended as runs finish: a second invocation skips
the runs already there (resume). A run the FMU refuses or cannot complete is recorded with
status `failed` and the FMU's own message; the sweep goes on. A run's id covers its design and
every setting that changes its result (the distance, the communication step, the FMU's
GUID), and `<out>/settings.json` records them: a resume into a folder made with other
settings is refused. While no Dask worker is available, the sweep says so every 30 s. Heat maps of ride.awRms and
absorbed power go to `<out>/heatmap_*.png`.

With `--vehicle FILE` every run starts from that vehicle's station: its share of the hull
and the design all its stations share (`[stations.parameters]`), the grid's values on top,
its charges and dampings scaled to that station's (`centred`); without it, from the FMU's
defaults (the default tank's station).

By default a local cluster of `--workers` processes is started; `--scheduler ADDRESS` uses an
existing Dask cluster instead, with nothing else to change.
"""

from __future__ import annotations

import argparse
import csv
import ctypes
import hashlib
import itertools
import json
import pathlib
import shutil
import sys
import tempfile
import time

from trackedstation import _fmus


FULL = {
    "hsu.chargePressure": [90e5, 110e5, 130e5],
    "hsu.dampingRebound": [0.75e5, 1.5e5, 3.0e5],
    "road.speed": [5.0, 10.0, 15.0],
    "road.isoClass": [3, 4, 5],
}
SMALL = {
    "hsu.chargePressure": [90e5, 130e5],
    "hsu.dampingRebound": [1.5e5],
    "road.speed": [8.0],
    "road.isoClass": [4, 5],
}
METRICS = ["ride.awRms", "ride.vdv", "ride.absorbedPower", "travel_bump_max", "travel_rebound_max", "stop_time", "liftoff_time", "sim_seconds"]
COLUMNS = ["run_id", *FULL.keys(), "status", *METRICS, "message"]
STEP = 0.005


def settings_of(distance: float, fmu_path: str, base: dict | None = None) -> dict:
    """Everything besides the design that changes a run's result: the road's length, the
    communication step, the FMU itself (its GUID changes with its interface) and the base
    design of a vehicle's station, where there is one."""
    from fmpy import read_model_description

    settings = {"distance": float(distance), "step": STEP, "fmu_guid": read_model_description(fmu_path).guid}
    if base:
        settings["base"] = dict(sorted(base.items()))
    return settings


def base_design(vehicle) -> dict:
    """A vehicle's station as the sweep's start: its share of the hull and its stations'
    common design, without the values the FMU has by default."""
    from fmpy import read_model_description

    if vehicle is None:
        return {}
    starts = {v.name: v.start for v in read_model_description(_fmus.fmu("fmi2")).modelVariables}
    base = {**vehicle.parameters, "hull.mass": vehicle.hull_mass / (2 * vehicle.stations_per_side)}
    return {k: v for k, v in base.items() if str(v) != str(starts.get(k)) and not (isinstance(v, float) and starts.get(k) is not None and _same(v, starts[k]))}


def _same(value: float, start: str) -> bool:
    try:
        return float(start) == value
    except ValueError:
        return False


def run_id(design: dict, settings: dict | None = None) -> str:
    return hashlib.sha1(json.dumps({"design": design, "settings": settings or {}}, sort_keys=True).encode()).hexdigest()[:12]


def simulate(design: dict, distance: float, fmu_path: str, settings: dict | None = None) -> dict:
    """One run, in whatever process the scheduler chose. Never raises: a failure becomes a
    row with the FMU's message."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave, defaultCallbacks, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
    from fmpy.logging import addLoggerProxy

    messages = []

    def logger(env, name, status, category, message):
        if status >= 2:
            messages.append(message.decode(errors="replace"))

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(logger)
    callbacks.allocateMemory = defaultCallbacks.allocateMemory
    callbacks.freeMemory = defaultCallbacks.freeMemory
    addLoggerProxy(ctypes.byref(callbacks))
    row = {"run_id": run_id(design, settings), **design, "status": "ok", "message": ""}
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipdir = extract(fmu_path, unzipdir=tempfile.mkdtemp(prefix="sweep_"))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="TrackedStation", instanceName=row["run_id"])
    t0 = time.process_time()
    try:
        fmu.instantiate(callbacks=callbacks)
        fmu.setupExperiment(startTime=0.0)
        types = {v.name: v.type for v in md.modelVariables}
        for name, value in (settings or {}).get("base", {}).items():
            if types[name] == "Real":
                fmu.setReal([vr[name]], [float(value)])
            elif types[name] == "Boolean":
                fmu.setBoolean([vr[name]], [bool(value)])
            else:
                fmu.setInteger([vr[name]], [int(value)])
        fmu.setInteger([vr["road.profile"], vr["road.isoClass"]], [3, int(design["road.isoClass"])])
        for name in ("hsu.chargePressure", "hsu.dampingRebound", "road.speed"):
            fmu.setReal([vr[name]], [float(design[name])])
        fmu.setReal([vr["road.start"]], [0.0])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        read = [vr[n] for n in ("wheel.travel", "stop.torque")]
        contact = [vr["track.inContact"]]
        duration = (distance + 1.0) / float(design["road.speed"])
        n = int(duration / STEP)
        bump = rebound = stop_time = liftoff = 0.0
        t = 0.0
        for _ in range(n):
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
            t += STEP
            travel, tau = fmu.getReal(read)
            bump, rebound = max(bump, travel), max(rebound, -travel)
            stop_time += STEP if tau != 0.0 else 0.0
            liftoff += 0.0 if fmu.getBoolean(contact)[0] else STEP
        aw, vdv, power = fmu.getReal([vr["ride.awRms"], vr["ride.vdv"], vr["ride.absorbedPower"]])
        row.update(
            {
                "ride.awRms": aw,
                "ride.vdv": vdv,
                "ride.absorbedPower": power,
                "travel_bump_max": bump,
                "travel_rebound_max": rebound,
                "stop_time": stop_time,
                "liftoff_time": liftoff,
            }
        )
        fmu.terminate()
    except Exception as e:  # the FMU's status, with its logged reason
        row["status"] = "failed"
        row["message"] = (messages[-1] if messages else str(e))[:500]
    finally:
        row["sim_seconds"] = time.process_time() - t0
        try:
            fmu.freeInstance()
        except Exception:
            pass
        shutil.rmtree(unzipdir, ignore_errors=True)
    return row


#: the default station's values the grids are centred on
CENTRES = {"hsu.chargePressure": 110e5, "hsu.dampingRebound": 1.5e5}


def centred(grid: dict, base: dict) -> dict:
    """The grid moved onto a vehicle's station: a charge or a damping the base design sets
    scales the grid's values by its ratio to the default station's (the default tank's grid
    is unchanged)."""
    out = {}
    for key, values in grid.items():
        if key in CENTRES and key in base:
            out[key] = [v * float(base[key]) / CENTRES[key] for v in values]
        else:
            out[key] = list(values)
    return out


def designs(grid: dict, extra: list[dict] | None = None) -> list[dict]:
    keys = list(grid)
    out = [dict(zip(keys, values, strict=True)) for values in itertools.product(*(grid[k] for k in keys))]
    return out + (extra or [])


def done_ids(path: pathlib.Path) -> set[str]:
    if not path.exists():
        return set()
    with path.open() as fh:
        return {row["run_id"] for row in csv.DictReader(fh)}


def run_sweep(
    grid: dict,
    out: pathlib.Path,
    workers: int = 2,
    scheduler: str | None = None,
    distance: float = 200.0,
    extra: list[dict] | None = None,
    quiet: bool = False,
    fmu_path: str | None = None,
    wait_s: float = 30.0,
    base: dict | None = None,
) -> dict:
    import cloudpickle
    from distributed import Client, LocalCluster, as_completed
    from tqdm import tqdm

    fmu_path = fmu_path or _fmus.fmu("fmi2")
    # ship this module's code with the tasks, so that workers anywhere need only fmpy
    if __name__ != "__main__":
        cloudpickle.register_pickle_by_value(sys.modules[__name__])
    out.mkdir(parents=True, exist_ok=True)
    results = out / "results.csv"
    settings = settings_of(distance, fmu_path, base)
    recorded = out / "settings.json"
    if results.exists():
        before = json.loads(recorded.read_text()) if recorded.exists() else None
        if before != settings:
            raise SystemExit(f"{out} holds results made with other settings ({before}); this sweep has {settings}: use another --out, or remove {out}")
    recorded.write_text(json.dumps(settings, indent=2) + "\n")
    todo = [d for d in designs(grid, extra) if run_id(d, settings) not in done_ids(results)]
    total = len(designs(grid, extra))
    if scheduler:
        client = Client(scheduler)
        cluster = None
    else:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    waited = 0.0
    while True:
        try:
            client.wait_for_workers(1, timeout=wait_s)
            break
        except TimeoutError:
            waited += wait_s
            print(f"no Dask worker available at {scheduler or 'the local cluster'} after {waited:.0f} s; still waiting", flush=True)
    n_workers = len(client.scheduler_info().get("workers", {}))
    new = not results.exists()
    t0 = time.perf_counter()
    finished = failed = 0
    sim = 0.0
    bar = tqdm(total=total, initial=total - len(todo), unit="run", desc="sweep", disable=quiet)
    try:
        futures = client.map(simulate, todo, distance=distance, fmu_path=fmu_path, settings=settings, pure=False)
        with results.open("a", newline="") as fh:
            writer = csv.DictWriter(fh, fieldnames=COLUMNS)
            if new:
                writer.writeheader()
            for future in as_completed(futures):
                row = future.result()
                writer.writerow({k: row.get(k, "") for k in COLUMNS})
                fh.flush()
                finished += 1
                failed += row["status"] != "ok"
                sim += row["sim_seconds"]
                bar.update(1)
                if not quiet:
                    bar.write(
                        f"{row['run_id']} {row['status']}: "
                        + (f"awRms {row['ride.awRms']:.3f} m/s², {row['ride.absorbedPower']:.2f} W" if row["status"] == "ok" else row["message"][:100])
                    )
    finally:
        bar.close()
        client.close()
        if cluster is not None:
            cluster.close()
    wall = time.perf_counter() - t0
    stats = {
        "runs": finished,
        "failed": failed,
        "skipped": total - len(todo),
        "wall_s": wall,
        "runs_per_s": finished / wall if wall > 0 else 0.0,
        "sim_cpu_s_per_run": sim / finished if finished else 0.0,
        "workers": n_workers,
    }
    if finished and n_workers:
        stats["overhead_s_per_run"] = wall * n_workers / finished - stats["sim_cpu_s_per_run"]
    return stats


def heatmaps(out: pathlib.Path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    with (out / "results.csv").open() as fh:
        rows = [r for r in csv.DictReader(fh) if r["status"] == "ok"]
    if not rows:
        return
    key = lambda r, k: float(r[k])  # noqa: E731
    pressures = sorted({key(r, "hsu.chargePressure") for r in rows})
    dampings = sorted({key(r, "hsu.dampingRebound") for r in rows})
    speeds = sorted({key(r, "road.speed") for r in rows})
    classes = sorted({int(float(r["road.isoClass"])) for r in rows})
    for metric, label in [("ride.awRms", "ride.awRms (m/s²)"), ("ride.absorbedPower", "absorbed power (W)")]:
        fig, axes = plt.subplots(len(classes), len(speeds), figsize=(3.4 * len(speeds) + 1, 2.8 * len(classes) + 0.6), squeeze=False)
        for i, c in enumerate(classes):
            for j, v in enumerate(speeds):
                grid = np.full((len(dampings), len(pressures)), np.nan)
                for r in rows:
                    if int(float(r["road.isoClass"])) == c and key(r, "road.speed") == v:
                        grid[dampings.index(key(r, "hsu.dampingRebound")), pressures.index(key(r, "hsu.chargePressure"))] = key(r, metric)
                ax = axes[i, j]
                im = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis")
                for (a, b), val in np.ndenumerate(grid):
                    if np.isfinite(val):
                        ax.text(b, a, f"{val:.2f}", ha="center", va="center", color="w", fontsize=8)
                ax.set_xticks(range(len(pressures)), [f"{p / 1e5:.0f}" for p in pressures])
                ax.set_yticks(range(len(dampings)), [f"{d / 1e3:.0f}" for d in dampings])
                ax.set_title(f"class {'ABCDEFGH'[c - 1]}, {v:.0f} m/s", fontsize=9)
                if i == len(classes) - 1:
                    ax.set_xlabel("charge pressure (bar)")
                if j == 0:
                    ax.set_ylabel("rebound damping (kN·s/m)")
                fig.colorbar(im, ax=ax, fraction=0.046)
        fig.suptitle(f"Design sweep: {label}")
        fig.tight_layout()
        fig.savefig(out / f"heatmap_{metric.split('.')[-1]}.png", dpi=100)
        plt.close(fig)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from trackedstation.vehicle import add_vehicle_argument

    add_vehicle_argument(parser)
    parser.add_argument(
        "--grid", choices=["full", "small"], default="full", help="full: 81 designs (3 charge pressures × 3 rebound dampings × 3 speeds × 3 road classes); small: 4"
    )
    parser.add_argument("--workers", type=int, default=2, help="processes of the local Dask cluster (ignored with --scheduler)")
    parser.add_argument("--scheduler", default=None, help="address of an existing Dask scheduler (tcp://host:8786) to use instead of a local cluster")
    parser.add_argument("--out", default="out/sweep", help="folder of results.csv, settings.json, stats.json and the heat maps; a second run into it resumes")
    parser.add_argument("--distance", type=float, default=200.0, help="metres of random road per run")
    parser.add_argument("--fmu", default=None, help="the station FMU, at a path every worker can read (default: the package's, trackedstation.fmu('fmi2'))")


def command(args: argparse.Namespace) -> None:
    if args.workers < 1:
        raise SystemExit(f"--workers {args.workers}: at least 1")
    import math

    from trackedstation import _checks

    if not (math.isfinite(args.distance) and args.distance > 0):
        raise SystemExit(f"--distance {args.distance}: must be > 0 m" + ("" if math.isfinite(args.distance) else " and finite"))
    fmu_path = str(_checks.fmu_file("--fmu", args.fmu).resolve()) if args.fmu else _fmus.fmu("fmi2")
    out = _checks.out_folder("--out", args.out)
    base = base_design(args.vehicle)
    grid = centred(FULL if args.grid == "full" else SMALL, base)
    stats = run_sweep(grid, out, args.workers, args.scheduler, args.distance, fmu_path=fmu_path, base=base)
    heatmaps(out)
    (out / "stats.json").write_text(json.dumps(stats, indent=2) + "\n")
    print(json.dumps(stats))


def main(argv=None) -> int:
    """`python -m trackedstation.sweep`: the same as `trackedstation sweep`."""
    from trackedstation.cli import main as cli

    return cli(["sweep", *(sys.argv[1:] if argv is None else argv)])


if __name__ == "__main__":
    sys.exit(main())
