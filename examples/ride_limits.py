"""Ride-limit chart: ride.awRms and ride.absorbedPower against speed on ISO 8608 classes C, D
and E, with the 6 W absorbed-power limit and the ISO 2631-1 comfort bands.

    .venv/bin/python examples/ride_limits.py [--out out/ride_limits.png | --docs] [--distance 400]

Each point is one FMU run over the same length of road (default 400 m past a 1 m fade-in),
read at the end: the running r.m.s. and the running mean power are then averages over that
road. Communication steps of 0.1 s suffice because the FMU advances its ride filters with
the model, between communication points.
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from trackedstation import Station  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent

FMU = str(ROOT / "dist" / "TrackedStation.fmu")
CLASSES = {3: "C", 4: "D", 5: "E"}
# ISO 2631-1:1997 Annex C, likely reactions to weighted r.m.s. acceleration (m/s²)
COMFORT = [
    (0.0, 0.315, "not uncomfortable"),
    (0.315, 0.63, "a little uncomfortable"),
    (0.5, 1.0, "fairly uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very uncomfortable"),
    (2.0, 10.0, "extremely uncomfortable"),
]


def ride(iso_class, speed, distance, seed=1):
    s = Station(FMU, params={"road.profile": 3, "road.isoClass": iso_class, "road.seed": seed, "road.speed": speed, "road.start": 0.0})
    duration = (distance + 1.0) / speed
    n = int(np.ceil(duration / 0.1))
    for _ in range(n):
        s.step(min(0.1, duration - s.t))
    aw, power, vdv = s.get(["ride.awRms", "ride.absorbedPower", "ride.vdv"])
    s.close()
    return aw, power, vdv


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "out" / "ride_limits.png"), help="the figure (default out/ride_limits.png)")
    parser.add_argument("--docs", action="store_true", help="write the figure to docs/figures/ride_limits.png (a tracked file) instead of --out")
    parser.add_argument("--distance", type=float, default=400.0, help="metres of road per run (default 400)")
    args = parser.parse_args()
    if args.docs:
        args.out = str(ROOT / "docs" / "figures" / "ride_limits.png")
    speeds = np.arange(2.0, 20.01, 2.0)
    results = {k: np.array([ride(k, v, args.distance) for v in speeds]) for k in CLASSES}
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(13.5, 5), gridspec_kw={"wspace": 0.45})
    colors = ["#e8f5e9", "#fff9c4", "#ffe0b2", "#ffccbc", "#ffab91", "#ef9a9a"]
    for (lo, hi, label), c in zip(COMFORT, colors, strict=True):
        ax1.axhspan(lo, hi, color=c, alpha=0.6, lw=0)
        y = np.sqrt(max(lo, 0.15) * min(hi, 4.0))
        ax1.text(1.01, y, label, transform=ax1.get_yaxis_transform(), ha="left", va="center", fontsize=7, color="0.3")
    for k, name in CLASSES.items():
        ax1.semilogy(speeds, results[k][:, 0], "o-", lw=2, label=f"class {name}")
        ax2.semilogy(speeds, results[k][:, 1], "o-", lw=2, label=f"class {name}")
    ax1.set_ylim(0.15, 4.0)
    ax1.set_ylabel("ride.awRms, ISO 2631-1 Wk (m/s²)")
    ax1.set_title("weighted r.m.s. hull acceleration (comfort bands: ISO 2631-1 Annex C)")
    ax2.axhline(6.0, color="k", lw=1.5, ls="--")
    ax2.text(2.2, 6.6, "6 W absorbed-power limit", fontsize=8)
    ax2.set_ylabel("ride.absorbedPower (W)")
    ax2.set_title("vertical absorbed power")
    for a in (ax1, ax2):
        a.set_xlabel("speed (m/s)")
        a.grid(alpha=0.3, which="both")
        a.legend(loc="lower right" if a is ax2 else "upper left", fontsize=8)
    fig.suptitle(f"Ride limits of one station (110 bar charge, default damping) over {args.distance:.0f} m of ISO 8608 road; hull = sprung-mass CG, not a seat")
    fig.subplots_adjust(left=0.075, right=0.98, top=0.86, bottom=0.11)
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")
    for k, name in CLASSES.items():
        over = speeds[results[k][:, 1] > 6.0]
        print(
            f"class {name}: awRms {results[k][0, 0]:.2f}–{results[k][-1, 0]:.2f} m/s², absorbed power {results[k][0, 1]:.2f}–{results[k][-1, 1]:.1f} W; 6 W exceeded from {over[0] if len(over) else 'never'} m/s"
        )


if __name__ == "__main__":
    main()
