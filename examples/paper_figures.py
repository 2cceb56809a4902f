"""The paper's figures, made with the FMU (fmpy) and the MuJoCo multibody model.

    .venv/bin/python examples/paper_figures.py [--out out/figures | --docs] [--table]

1. HSU kinematics: strut length and velocity ratio against arm angle and wheel travel;
2. non-linear stiffness: static wheel load and wheel rate against wheel travel, 90/110/130 bar;
3. hull displacement and acceleration, FMU against MBD, on a sine and a bump;
4. trailing-arm model against the equivalent vertical model on the same roads;
5. frequency response of both models (hull acceleration per road displacement, stepped sines).
It also prints the agreement table of docs/validation.md.
"""

import argparse
import pathlib
import importlib.util
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from trackedstation import Station  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
def _reference():
    """The multibody reference, mbd/station_mbd.py: a standalone file (it shares no code with
    the package), loaded from its path."""
    spec = importlib.util.spec_from_file_location("station_mbd", ROOT / "mbd" / "station_mbd.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules["station_mbd"] = module
    spec.loader.exec_module(module)
    return module


station_mbd = _reference()

FMU = str(ROOT / "dist" / "TrackedStation.fmu")
REF = ROOT / "tests" / "reference" / "mbd"
PRESSURES = [90e5, 110e5, 130e5]


def quasi_static_sweep(pressure):
    """Hull held still (hullDriven, inputs 0); the road plate under the wheel rises slowly
    from well below the wheel (full rebound) to push it into bump: the arm sweeps its travel
    and the FMU reports strut length, wheel rate and contact force along the way."""
    names = ["arm.angle", "wheel.travel", "hsu.length", "hsu.wheelRate", "track.force", "hsu.velocity", "arm.angularVelocity"]
    s = Station(FMU, params={"coupling": 2, "road.profile": 0, "hsu.chargePressure": pressure}, tolerance=1e-8)
    vz, vdz = s.vr["road.zIn"], s.vr["road.dzIn"]
    rows = []
    t, h, rate = 0.0, 0.01, 0.01
    z0 = -0.3
    n = int(0.62 / rate / h)
    for _ in range(n):
        z = z0 + rate * t
        s.fmu.setReal([vz, vdz], [z, rate])
        s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        s.t = t
        rows.append(s.get(names))
    s.close()
    return np.array(rows)


def figure_kinematics(out):
    mbd = station_mbd.ArmMBD({}, 1e-4)
    p = mbd.p
    angles = np.linspace(p["arm.bumpStopAngle"], p["arm.reboundStopAngle"], 241)
    length = np.array([mbd.strut_length_at(a) for a in angles])
    ratio = np.gradient(length, angles)
    travel = p["arm.length"] * (np.sin(mbd.static_angle) - np.sin(angles))
    fmu = quasi_static_sweep(110e5)
    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    for col, (x, xf, label) in enumerate([(np.degrees(angles), np.degrees(fmu[:, 0]), "arm angle θ (deg)"), (1e3 * travel, 1e3 * fmu[:, 1], "wheel travel, bump + (mm)")]):
        ax = axes[0, col]
        ax.plot(x, 1e3 * length, lw=2, label="MBD mechanism (MuJoCo sites)")
        ax.plot(xf[::150], 1e3 * fmu[::150, 2], "o", ms=4, mfc="none", color="k", label="FMU hsu.length (quasi-static sweep)")
        ax.set_ylabel("strut length l (mm)")
        ax = axes[1, col]
        ax.plot(x, 1e3 * ratio, lw=2, color="C2", label="dl/dθ of the MBD mechanism")
        moving = np.abs(fmu[:, 6]) > 1e-3
        ax.plot(xf[moving][::150], 1e3 * (fmu[moving, 5] / fmu[moving, 6])[::150], "o", ms=4, mfc="none", color="k", label="FMU hsu.velocity / arm.angularVelocity")
        ax.set_ylabel("velocity ratio l' = dl/dθ (mm/rad)")
        ax.set_xlabel(label)
        for a in axes[:, col]:
            a.grid(alpha=0.3)
            a.legend(fontsize=8)
    for a in axes[:, 0]:
        a.axvline(np.degrees(mbd.static_angle), color="k", ls=":", lw=1)
    fig.suptitle("Fig. 1 — HSU slider–crank kinematics (stops at −10° and 50°; dotted: static angle at 110 bar)")
    fig.tight_layout()
    fig.savefig(out / "fig1_kinematics.png", dpi=110)
    plt.close(fig)


def figure_stiffness(out):
    """Against wheel travel from full rebound (a reference common to all pressures), so the
    characteristics separate: each charge carries the same static load M·g at its own
    position (★)."""
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.6))
    for k, pc in enumerate(PRESSURES):
        mbd = station_mbd.ArmMBD({"hsu.chargePressure": pc}, 1e-4)
        p = mbd.p
        L, reb = p["arm.length"], p["arm.reboundStopAngle"]
        angles = np.linspace(p["arm.bumpStopAngle"], reb, 301)
        loads, zw = np.array([mbd.wheel_load(a) for a in angles]).T
        travel = L * (np.sin(reb) - np.sin(angles))
        rate = np.gradient(loads, zw)
        ax1.plot(1e3 * travel, loads / 1e3, color=f"C{k}", lw=2, label=f"{pc / 1e5:.0f} bar (MBD mechanism)")
        ax2.plot(1e3 * travel, rate / 1e3, color=f"C{k}", lw=2, label=f"{pc / 1e5:.0f} bar (MBD mechanism)")
        sweep = quasi_static_sweep(pc)
        inside = (sweep[:, 0] > p["arm.bumpStopAngle"]) & (sweep[:, 0] < reb)
        sweep_travel = L * (np.sin(reb) - np.sin(sweep[inside, 0]))
        ax2.plot(1e3 * sweep_travel[::120], sweep[inside, 3][::120] / 1e3, "o", ms=5, color="k", mfc="none")
        s = Station(FMU, params={"hsu.chargePressure": pc})
        w, keq, ths = s.get(["static.wheelLoad", "equiv.stiffness", "static.armAngle"])
        s.close()
        x_static = 1e3 * L * (np.sin(reb) - np.sin(ths))
        ax1.plot([x_static], [w / 1e3], "*", ms=14, color="gold", mec="k", zorder=5)
        ax2.plot([x_static], [keq / 1e3], "*", ms=14, color="gold", mec="k", zorder=5)
    for a in (ax1, ax2):
        a.set_xlabel("wheel travel from full rebound, bump + (mm)")
        a.grid(alpha=0.3)
        a.legend(fontsize=8, loc="upper left")
    ax1.set_ylabel("static wheel load (kN)")
    ax2.set_ylabel("wheel rate dF/dx (kN/m)")
    ax1.set_title("wheel load (★ FMU static state: M·g at θs)")
    ax2.set_title("wheel rate (○ FMU hsu.wheelRate, ★ FMU equiv.stiffness)")
    ax2.set_ylim(0, 1500)
    fig.suptitle("Fig. 2 — non-linear stiffness of the trailing-arm hydro-gas unit at three charging pressures")
    fig.tight_layout()
    fig.savefig(out / "fig2_stiffness.png", dpi=110)
    plt.close(fig)


def run_fmu(params, duration, names=("hull.z", "hull.a", "road.z")):
    s = Station(FMU, params=params)
    r = s.run(list(names), duration, 1e-3)
    s.close()
    return r


def figure_fmu_vs_mbd(out):
    cases = {c[0]: c for c in station_mbd.CASES}
    fig, axes = plt.subplots(2, 2, figsize=(11, 6.5), sharex="col")
    for col, name in enumerate(["sine_hull_resonance", "bump12_stop_liftoff"]):
        _, params, duration = cases[name]
        ref = np.loadtxt(REF / f"{name}.csv", delimiter=",", skiprows=1)
        ours = run_fmu(params, duration)
        axes[0, col].plot(ref[:, 0], 1e3 * ref[:, 1], lw=3, alpha=0.5, label="MBD (MuJoCo)")
        axes[0, col].plot(ours[:, 0], 1e3 * ours[:, 1], "k--", lw=1, label="FMU")
        axes[0, col].plot(ours[:, 0], 1e3 * ours[:, 3], color="0.6", lw=0.8, label="road")
        axes[1, col].plot(ref[:, 0], ref[:, 2], lw=3, alpha=0.5, label="MBD (MuJoCo)")
        axes[1, col].plot(ours[:, 0], ours[:, 2], "k--", lw=1, label="FMU")
        axes[0, col].set_title({"sine_hull_resonance": "sine road, 30 mm, 0.9 Hz (hull resonance)", "bump12_stop_liftoff": "0.3 m bump at 12 m/s: bump stop and lift-off"}[name])
        axes[1, col].set_xlabel("time (s)")
    axes[0, 0].set_ylabel("hull displacement (mm)")
    axes[1, 0].set_ylabel("hull acceleration (m/s²)")
    for a in axes.flat:
        a.grid(alpha=0.3)
        a.legend(fontsize=8, loc="upper right")
    fig.suptitle("Fig. 3 — hull (sprung-mass CG) response: FMU against the multibody model")
    fig.tight_layout()
    fig.savefig(out / "fig3_fmu_vs_mbd.png", dpi=110)
    plt.close(fig)


def figure_models(out):
    roads = [
        ("sine 30 mm at 0.9 Hz", {"road.profile": 1, "road.amplitude": 0.03, "road.wavelength": 5.0, "road.speed": 4.5, "road.start": 0.0}, 6.0),
        ("0.1 m bump at 5 m/s", {}, 4.0),
        ("0.3 m bump at 12 m/s", {"road.speed": 12.0, "road.bumpHeight": 0.3}, 3.0),
    ]
    fig, axes = plt.subplots(2, 3, figsize=(13, 6.5), sharex="col")
    for col, (title, params, duration) in enumerate(roads):
        ta = run_fmu(params, duration)
        ev = run_fmu({**params, "model": 2}, duration)
        axes[0, col].plot(ta[:, 0], 1e3 * ta[:, 1], lw=1.8, label="trailing arm")
        axes[0, col].plot(ev[:, 0], 1e3 * ev[:, 1], lw=1.2, ls="--", label="equivalent vertical")
        axes[1, col].plot(ta[:, 0], ta[:, 2], lw=1.8, label="trailing arm")
        axes[1, col].plot(ev[:, 0], ev[:, 2], lw=1.2, ls="--", label="equivalent vertical")
        axes[0, col].set_title(title)
        axes[1, col].set_xlabel("time (s)")
    axes[0, 0].set_ylabel("hull displacement (mm)")
    axes[1, 0].set_ylabel("hull acceleration (m/s²)")
    for a in axes.flat:
        a.grid(alpha=0.3)
        a.legend(fontsize=8, loc="upper right")
    fig.suptitle("Fig. 4 — trailing-arm model against the equivalent vertical spring–mass model")
    fig.tight_layout()
    fig.savefig(out / "fig4_models.png", dpi=110)
    plt.close(fig)


def stepped_sine(model, freq, amplitude, cycles=12, settle=8):
    """Steady-state hull acceleration amplitude per road amplitude at one frequency:
    a sine road of wavelength v/f, the last `cycles` periods after `settle` fitted."""
    speed = 10.0
    params = {"model": model, "road.profile": 1, "road.amplitude": amplitude, "road.wavelength": speed / freq, "road.speed": speed, "road.start": 0.0}
    period = 1.0 / freq
    duration = max(4.0, (settle + cycles) * period)
    r = run_fmu(params, duration, names=("hull.a", "road.z"))
    t = r[:, 0]
    keep = t > duration - cycles * period
    basis = np.column_stack([np.sin(2 * np.pi * freq * t[keep]), np.cos(2 * np.pi * freq * t[keep])])
    coef, *_ = np.linalg.lstsq(basis, r[keep, 1], rcond=None)
    return np.hypot(*coef) / amplitude


def figure_frequency_response(out):
    freqs = np.geomspace(0.3, 25.0, 28)
    fig, ax = plt.subplots(figsize=(8.5, 5))
    for amplitude, style in [(0.005, "-"), (0.04, ":")]:
        for model, color, label in [(1, "C0", "trailing arm"), (2, "C1", "equivalent vertical")]:
            gain = [stepped_sine(model, f, amplitude) for f in freqs]
            ax.loglog(freqs, gain, style, color=color, lw=2, marker="o", ms=3, label=f"{label}, road amplitude {amplitude * 1e3:.0f} mm")
    ax.set_xlabel("excitation frequency (Hz)")
    ax.set_ylabel("hull acceleration / road displacement (1/s²)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    ax.set_title("Fig. 5 — frequency response from stepped sines (steady state)")
    fig.tight_layout()
    fig.savefig(out / "fig5_frequency_response.png", dpi=110)
    plt.close(fig)


def agreement_table():
    names = ["hull.z", "hull.a", "arm.angle"]
    lines = ["| case | hull.z NRMSE | hull.z peak | hull.a NRMSE | hull.a peak | arm.angle NRMSE | arm.angle peak |", "|---|---|---|---|---|---|---|"]
    for name, params, duration in station_mbd.CASES:
        ref = np.loadtxt(REF / f"{name}.csv", delimiter=",", skiprows=1)
        ours = run_fmu(params, duration, names=names)
        cells = []
        for k, sig in enumerate(names, start=1):
            if name.startswith("equivalent") and sig == "arm.angle":
                cells += ["—", "—"]
                continue
            col = station_mbd.COLUMNS.index(sig)
            e = ours[:, k] - ref[:, col]
            span = np.ptp(ref[:, col])
            cells += [f"{np.sqrt(np.mean(e**2)) / span:.1e}", f"{np.abs(e).max() / span:.1e}"]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "out" / "figures"), help="folder for the figures (default out/figures)")
    parser.add_argument("--docs", action="store_true", help="write the figures into docs/figures (tracked files) instead of --out")
    parser.add_argument("--table", action="store_true", help="print the agreement table only")
    args = parser.parse_args()
    out = ROOT / "docs" / "figures" if args.docs else pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if not args.table:
        figure_kinematics(out)
        figure_stiffness(out)
        figure_fmu_vs_mbd(out)
        figure_models(out)
        figure_frequency_response(out)
        print(f"figures written to {out}")
    print(agreement_table())


if __name__ == "__main__":
    main()
