"""Simulate the FMU's default experiment with fmpy and write a CSV and a PNG.

    .venv/bin/python examples/default_experiment.py [--fmu dist/TrackedStation.fmu] [--out out]

The default experiment is the one in the model description: 0 to 10 s, 1 ms communication
steps, tolerance 1e-6; the road is the default 0.1 m (1 - cos) bump, 1 m long, met at 5 m/s
after 2 m.
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.util import write_csv  # noqa: E402

OUTPUTS = ["road.z", "hull.z", "hull.a", "wheel.z", "wheel.travel", "arm.angle", "track.force", "hsu.gasPressure", "ride.awRms"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmu", default="dist/TrackedStation.fmu")
    parser.add_argument("--out", default="out")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    md = read_model_description(args.fmu)
    de = md.defaultExperiment
    result = simulate_fmu(
        args.fmu,
        start_time=float(de.startTime),
        stop_time=float(de.stopTime),
        step_size=float(de.stepSize),
        output_interval=float(de.stepSize),
        relative_tolerance=float(de.tolerance),
        output=OUTPUTS,
    )
    csv = out / "default_experiment.csv"
    write_csv(str(csv), result)

    t = result["time"]
    fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(9, 6.5))
    ax1.plot(t, 1e3 * result["road.z"], "k--", lw=1, label="road under the wheel")
    ax1.plot(t, 1e3 * result["wheel.z"], lw=1, label="wheel centre")
    ax1.plot(t, 1e3 * result["hull.z"], lw=2, label="hull (sprung-mass CG)")
    ax1.set_ylabel("vertical displacement from static (mm)")
    ax1.legend(loc="upper right")
    ax1.grid(alpha=0.3)
    ax1.set_title("TrackedStation default experiment: 0.1 m × 1 m bump at 5 m/s, 110 bar charge")
    ax2.plot(t, result["hull.a"], lw=1.2, color="C3")
    ax2.set_ylabel("hull vertical acceleration (m/s²)")
    ax2.set_xlabel("time (s)")
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    png = out / "default_experiment.png"
    fig.savefig(png, dpi=120)
    peak = abs(result["hull.a"]).max()
    print(f"wrote {csv} and {png}; peak hull displacement {1e3 * result['hull.z'].max():.1f} mm, peak |hull.a| {peak:.2f} m/s²")


if __name__ == "__main__":
    main()
