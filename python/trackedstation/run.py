"""One station's simulation from the command line, written as a CSV and a PNG.

    trackedstation run [--road bump|sine|random|halfRound | --terrain CSV] [--set NAME=VALUE ...]
                       [--t-end 10] [--h 0.001] [--out out] [--name default_experiment]

Without options it is the FMU's default experiment (the model description's): 0 to 10 s,
1 ms communication steps, tolerance 1e-6, the default 0.1 m (1 - cos) bump, 1 m long, met at
5 m/s after 2 m. `--set` takes any parameter of docs/variables.md, in SI units.
"""

from __future__ import annotations

import argparse

from trackedstation import _checks
from trackedstation.station import OUTPUTS, ROADS, simulate


def parameter(text: str) -> tuple[str, float]:
    """NAME=VALUE, VALUE a number."""
    name, sep, value = text.partition("=")
    if not sep or not name:
        raise argparse.ArgumentTypeError(f"{text!r}: expected NAME=VALUE, e.g. hsu.chargePressure=9e6")
    try:
        return name.strip(), float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: {value!r} is not a number") from None


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--road", choices=sorted(ROADS), default="bump", help="the road profile; its other road.* parameters keep their start values unless --set")
    parser.add_argument("--terrain", default=None, metavar="CSV", help="a measured profile instead of --road: a CSV of distance (m) and elevation (m), met at road.start (docs/vehicle.md, Measured terrain)")
    parser.add_argument("--set", type=parameter, action="append", default=[], metavar="NAME=VALUE", help="a parameter (docs/variables.md), repeatable")
    parser.add_argument("--t-end", type=_checks.seconds, default=None, help="end time in s (default: the default experiment's, 10 s)")
    parser.add_argument("--h", type=_checks.seconds, default=None, help="communication step in s (default: the default experiment's, 0.001 s)")
    parser.add_argument("--fmu", default=None, help="the station FMU (default: the package's)")
    parser.add_argument("--out", default="out", help="folder of the CSV and the PNG")
    parser.add_argument("--name", default="default_experiment", help="file name of the CSV and the PNG, without extension")


def command(args: argparse.Namespace) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    # the output folder is checked before the run, so that no result is lost
    out = _checks.out_folder("--out", args.out)
    if args.fmu is not None:
        _checks.fmu_file("--fmu", args.fmu)
    road = args.road
    if args.terrain is not None:
        from trackedstation import _fmus
        from trackedstation.terrain import Terrain

        given = dict(args.set)
        terrain = Terrain(args.terrain, start=given.get("road.start", 2.0), wheel_radius=given.get("wheel.radius", 0.35))
        args.fmu = str(terrain.fmu(args.fmu or _fmus.fmu("fmi2")))
        road = terrain.road(1)
    result = simulate(dict(args.set), road=road, t_end=args.t_end, h=args.h, fmu_path=args.fmu, progress=True)
    out.mkdir(parents=True, exist_ok=True)
    csv = out / f"{args.name}.csv"
    names = ["time", *OUTPUTS]
    np.savetxt(csv, np.column_stack([result[n] for n in names]), delimiter=",", header=",".join(names), comments="", fmt="%.12g")

    t = result.time
    fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(9, 6.5))
    ax1.plot(t, 1e3 * result["road.z"], "k--", lw=1, label="road under the wheel")
    ax1.plot(t, 1e3 * result["wheel.z"], lw=1, label="wheel centre")
    ax1.plot(t, 1e3 * result["hull.z"], lw=2, label="hull (sprung-mass CG)")
    ax1.set_ylabel("vertical displacement from static (mm)")
    ax1.legend(loc="upper right")
    ax1.grid(alpha=0.3)
    settings = ", ".join(f"{n} = {v:g}" for n, v in args.set)
    if args.road == "bump" and not args.set and args.t_end is None and args.h is None:
        title = "TrackedStation default experiment: 0.1 m × 1 m bump at 5 m/s, 110 bar charge"
    else:
        title = f"TrackedStation, {'measured terrain ' + args.terrain if args.terrain else args.road + ' road'}" + (f": {settings}" if settings else "")
    ax1.set_title(title)
    ax2.plot(t, result["hull.a"], lw=1.2, color="C3")
    ax2.set_ylabel("hull vertical acceleration (m/s²)")
    ax2.set_xlabel("time (s)")
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    png = out / f"{args.name}.png"
    fig.savefig(png, dpi=120)
    plt.close(fig)
    peak = abs(result["hull.a"]).max()
    print(f"wrote {csv} and {png}; peak hull displacement {1e3 * result['hull.z'].max():.1f} mm, peak |hull.a| {peak:.2f} m/s²")
