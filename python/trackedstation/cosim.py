"""The full vehicle in a co-simulation engine, from the SSP file: its TrackedStation FMUs
under a TrackedHull FMU, connected once per step by the engine's fixed-step master: DNV's
libcosim (the default), or OpenModelica's OMSimulator.

    trackedstation cosim [--vehicle FILE] [--road bump|random | --terrain CSV [CSV]]
                         [--tracks two|one] [--h 0.005] [--order 2]
                         [--engine libcosim|omsimulator] [--out out/vehicle]

builds `TrackedVehicle_<road>.ssp` (`trackedstation.ssp`), runs it and writes
`cosim_<road>.csv` (time, bounce, pitch and roll at the CG, the driver's vertical acceleration)
and `cosim_<road>.png` to `--out` (`omsimulator_<road>.*` with `--engine omsimulator`).
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from trackedstation import _checks, engines
from trackedstation import ssp as sspgen
from trackedstation import vehicle as V


def add_arguments(parser: argparse.ArgumentParser) -> None:
    V.add_vehicle_argument(parser)
    parser.add_argument("--road", choices=sorted(V.CASES), default="bump", help="the road (trackedstation.vehicle.CASES)")
    parser.add_argument("--h", type=_checks.seconds, default=5e-3, help="the engine's communication step in s (docs/vehicle.md gives the error against it)")
    parser.add_argument("--order", type=int, choices=(1, 2), default=2, help="coupling.order of the hull and the stations: 2 extrapolates their inputs linearly over a step, 1 holds them")
    V.add_terrain_arguments(parser)
    parser.add_argument("--tracks", choices=["one", "two"], default="two", help="two: a random road's two lines under the tracks (or a terrain's two profiles), and the hull rolls; one: one profile under both")
    parser.add_argument("--engine", choices=("libcosim", "omsimulator"), default="libcosim", help="the engine: libcosim (libcosimpy), or OMSimulator's command line (bash scripts/build_omsimulator.sh)")
    parser.add_argument("--out", default="out/vehicle", help="folder for the SSP, the CSV and the figure")


def command(args: argparse.Namespace) -> None:
    vehicle = args.vehicle or V.Vehicle()
    terrain = V.terrain_of(args, vehicle)
    road = terrain if terrain is not None else args.road
    title, _, _, t_end = sspgen.case(vehicle, road, args.speed, args.tracks)
    if args.engine == "libcosim":
        _checks.require("libcosimpy", "trackedstation cosim")
        engines.check_libcosim_step(args.h, t_end)
    elif engines.omsimulator_command() is None:
        raise _checks.MissingExtra("trackedstation cosim --engine omsimulator needs OMSimulator, which is not installed: bash scripts/build_omsimulator.sh builds it (or set OMSIMULATOR)")
    out = _checks.out_folder("--out", args.out)
    out.mkdir(parents=True, exist_ok=True)
    label = "terrain" if terrain is not None else args.road
    path = sspgen.build(out / f"TrackedVehicle_{label}.ssp", vehicle, road=road, order=args.order, step=args.h, speed=args.speed, tracks=args.tracks)
    run = engines.libcosim(path, args.h, t_end) if args.engine == "libcosim" else engines.omsimulator(path, t_end)
    if run.failed:
        raise SystemExit(run.failed)
    name = "cosim" if args.engine == "libcosim" else "omsimulator"
    csv = out / f"{name}_{label}.csv"
    np.savetxt(csv, np.column_stack([run.t, run.z, run.pitch, run.roll, run.acc]), delimiter=",", header="time,hull.z,hull.pitch,hull.roll,driver.a", comments="", fmt="%.10g")
    print(f"wrote {csv} ({len(run.t)} steps of {args.h * 1e3:g} ms in {run.wall:.2f} s: {t_end / run.wall:.1f}× real time)")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(4, 1, figsize=(7, 9), sharex=True)
    ax[0].plot(run.t, 1e3 * run.z)
    ax[1].plot(run.t, np.degrees(run.pitch), color="C1")
    ax[2].plot(run.t, np.degrees(run.roll), color="C2")
    ax[3].plot(run.t, run.acc, color="C3")
    ax[0].set_ylabel("bounce at CG (mm)")
    ax[1].set_ylabel("pitch, nose up + (deg)")
    ax[2].set_ylabel("roll, left side up + (deg)")
    ax[3].set_ylabel("driver vertical acc. (m/s²)")
    ax[3].set_xlabel("time (s)")
    for a in ax:
        a.grid(alpha=0.3)
    n = 2 * vehicle.stations_per_side
    engine = "libcosim" if args.engine == "libcosim" else "OMSimulator"
    fig.suptitle(f"{vehicle.name} in {engine}, from its SSP: {n} TrackedStation + 1 TrackedHull FMUs\n{title}, {args.h * 1e3:g} ms steps", fontsize=10)
    fig.tight_layout()
    png = out / f"{name}_{label}.png"
    fig.savefig(png, dpi=110)
    print(f"wrote {png}")


def main(argv=None) -> int:
    """`python -m trackedstation.cosim`: the same as `trackedstation cosim`."""
    from trackedstation.cli import main as cli

    return cli(["cosim", *(sys.argv[1:] if argv is None else argv)])


if __name__ == "__main__":
    sys.exit(main())
