"""Work against precision on the default bump (4 s, hull.z every 1 ms):
the FMU at several tolerances (native harness, C ABI, fmi2GetReal every step), scipy's
solve_ivp RK45 (what Matlab's ode45, the paper's tool, is) on the same trailing-arm equations
written in numpy, and the MuJoCo multibody model at several fixed steps.

    .venv/bin/python bench/work_precision.py [--out bench/results]

Error: max |hull.z − reference| over the 1 ms grid, relative to the peak |hull.z|; the
reference is the FMU at tolerance 1e-12, checked against MuJoCo at 10 µs. CPU: process time
of a whole run, set-up included on both sides (the FMU from fmi2Instantiate to
fmi2FreeInstance; scipy from building the equations and the static state to the solution).
The machine is shared, so the FMU and scipy are timed in alternating rounds, and each
ratio is the median over the rounds of the ratio measured within a round.
Writes work_precision.json and work_precision.png.
"""

import argparse
import json
import math
import pathlib
import subprocess
import importlib.util
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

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

P = station_mbd.DEFAULTS
T_END = 4.0
GRID_MS = 1.0  # output interval, set by --grid-ms
GRID = np.round(np.arange(1, 4001) * 1e-3, 3)


def ride_filters():
    """(A, B, C) of the Wk and absorbed-power filters of docs/model.md §7, from their transfer
    functions (scipy.signal.tf2ss), stacked: input hull.a (m/s²)."""
    from scipy import signal

    w = lambda f: 2 * math.pi * f  # noqa: E731
    w1, w2, w3, w4, w5, w6 = w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35)
    q1 = 1 / math.sqrt(2)
    num, den = np.array([1.0]), np.array([1.0])
    for n_, d_ in [([1, 0, 0], [1, w1 / q1, w1**2]), ([w2**2], [1, w2 / q1, w2**2]), ([1 / w3, 1], [1 / w4**2, 1 / (0.63 * w4), 1]),
                   (np.array([1 / w5**2, 1 / (0.91 * w5), 1]) * (w5 / w6) ** 2, [1 / w6**2, 1 / (0.91 * w6), 1])]:
        num, den = np.polymul(num, n_), np.polymul(den, d_)
    a1, b1, c1, _ = signal.tf2ss(num, den)
    a2, b2, c2, _ = signal.tf2ss(np.polymul([14.5, 0], [1, 44]) / 0.3048, np.polymul([1, 63], [1, 24, 750]))
    A = np.block([[a1, np.zeros((a1.shape[0], a2.shape[0]))], [np.zeros((a2.shape[0], a1.shape[0])), a2]]).real
    return A, np.concatenate([b1[:, 0], b2[:, 0]]), c1[0], c2[0]


def paper_equations(with_filters=False):
    """The 2-DOF trailing-arm equations (docs/model.md §2–3) as a numpy right-hand side; with
    `with_filters`, also the ride filters and their integrals (the FMU's ride states)."""
    Ms, mw, ma, Ia = P["hull.mass"], P["wheel.mass"], P["arm.mass"], P["arm.inertia"]
    L, Lc, R = P["arm.length"], P["arm.cgDistance"], P["wheel.radius"]
    r, gam, Ax, Az = P["hsu.crankRadius"], P["hsu.crankAngle"], P["hsu.mountX"], P["hsu.mountZ"]
    Ap = math.pi * P["hsu.pistonDiameter"] ** 2 / 4
    pc, Vc, n, patm = P["hsu.chargePressure"], P["hsu.chargeVolume"], P["hsu.polytropicIndex"], P["hsu.atmosphericPressure"]
    kt, ct, kst, cst, g = P["track.stiffness"], P["track.damping"], P["stop.stiffness"], P["stop.damping"], P["g"]
    thb, thr = P["arm.bumpStopAngle"], P["arm.reboundStopAngle"]
    M = Ms + mw + ma
    S, Jp = mw * L + ma * Lc, mw * L * L + ma * Lc * Lc + Ia

    def strut(th):
        bx, bz = -r * math.cos(th + gam), -r * math.sin(th + gam)
        dbx, dbz = r * math.sin(th + gam), -r * math.cos(th + gam)
        dx, dz = bx - Ax, bz - Az
        l = math.hypot(dx, dz)
        return l, (dx * dbx + dz * dbz) / l

    l_reb = strut(thr)[0]

    def gas_force(l):
        V = Vc - Ap * (l_reb - l)
        return (pc * (Vc / V) ** n - patm) * Ap

    # static state, as docs/model.md §4
    from scipy.optimize import brentq

    def f_static(th):
        l, lp = strut(th)
        return gas_force(l) * lp + g * S * math.cos(th) - M * g * L * math.cos(th)

    ths = brentq(f_static, thb, thr, xtol=1e-15)
    zw0 = R - M * g / kt
    hp = zw0 + L * math.sin(ths)
    s_start, speed, bl, bh = P["road.start"], P["road.speed"], P["road.bumpLength"], P["road.bumpHeight"]

    def rhs(t, y):
        z, th, zd, om = y[0], y[1], y[2], y[3]
        s = speed * t - s_start
        if 0.0 <= s <= bl:
            k = 2 * math.pi / bl
            zr, dzr = 0.5 * bh * (1 - math.cos(k * s)), speed * 0.5 * bh * k * math.sin(k * s)
        else:
            zr = dzr = 0.0
        l, lp = strut(th)
        ldot = lp * om
        c = P["hsu.dampingBump"] if ldot < 0 else P["hsu.dampingRebound"]
        fs = gas_force(l) - c * ldot
        sn, cs = math.sin(th), math.cos(th)
        delta = zr + R - (z + hp - L * sn)
        fc = max(0.0, kt * delta + ct * (dzr - (zd - L * cs * om))) if delta > 0 else 0.0
        tau = 0.0
        if th < thb:
            tau = max(0.0, kst * (thb - th) - cst * om)
        elif th > thr:
            tau = -max(0.0, kst * (th - thr) + cst * om)
        qz = fc - M * g - S * sn * om * om
        qt = fs * lp + g * S * cs - fc * L * cs + tau
        det = M * Jp - (S * cs) ** 2
        zdd = (Jp * qz + S * cs * qt) / det
        mech = [zd, om, zdd, (S * cs * qz + M * qt) / det]
        if not with_filters:
            return mech
        xf = y[4:15]
        dxf = FA @ xf + FB * zdd
        aw, yap = FC1 @ xf[:8], FC2 @ xf[8:]
        return np.concatenate([mech, dxf, [aw * aw, aw**4, yap * yap]])

    if with_filters:
        FA, FB, FC1, FC2 = ride_filters()
    return rhs, ths


def timed(fn, reps):
    times, out = [], None
    for _ in range(reps):
        t0 = time.process_time()
        out = fn()
        times.append(time.process_time() - t0)
    return float(np.median(times)), out


def fmu_round(reps):
    """One timing round of the FMU at every tolerance (native harness, C ABI)."""
    env = {"BENCH_REPS": str(reps), "PATH": "/usr/bin:/bin", "WP_TIMES_ONLY": "1", "WP_GRID_MS": str(GRID_MS)}
    d = ROOT / "bench" / "results" / "trajectories"
    subprocess.run([str(ROOT / "target" / "release" / "bench"), "--work-precision", str(d)], check=True, env=env)
    return {row["tolerance"]: row["cpu_s"] for row in json.loads((d / "fmu_times.json").read_text())}


def scipy_run(rtol, with_filters):
    """A whole scipy run: the equations and static state, then solve_ivp on the 1 ms grid."""
    rhs, ths = paper_equations(with_filters)
    y0 = [0.0, ths, 0.0, 0.0] + ([0.0] * 14 if with_filters else [])
    return solve_ivp(rhs, (0.0, T_END), y0, method="RK45", rtol=rtol, atol=rtol * 1e-2, t_eval=GRID)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "bench" / "results"))
    parser.add_argument("--reps", type=int, default=5)
    parser.add_argument("--rounds", type=int, default=7, help="alternating FMU/scipy timing rounds")
    parser.add_argument("--no-mujoco", action="store_true", help="skip the MuJoCo runs (a minute)")
    parser.add_argument("--grid-ms", type=float, default=1.0, help="output interval of both sides (ms)")
    parser.add_argument("--name", default="work_precision", help="stem of the json and png written")
    args = parser.parse_args()
    global GRID, GRID_MS
    GRID_MS = args.grid_ms
    n = int(round(T_END / (GRID_MS * 1e-3)))
    GRID = np.round(np.arange(1, n + 1) * GRID_MS * 1e-3, 6)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    traj = out / "trajectories"
    # trajectories (errors) once; the timings come from the rounds below
    for old in traj.glob("fmu_*.csv"):
        old.unlink()
    subprocess.run([str(ROOT / "target" / "release" / "bench"), "--work-precision", str(traj)], check=True, env={"BENCH_REPS": "1", "PATH": "/usr/bin:/bin", "WP_GRID_MS": str(GRID_MS)})
    files = {float(f.stem[4:]): f for f in traj.glob("fmu_*.csv")}
    load = lambda tol: np.loadtxt(files[min(files, key=lambda k: abs(math.log(k / tol)))], delimiter=",", skiprows=1)[:, 1]  # noqa: E731
    ref = load(1e-12)
    peak = np.abs(ref).max()
    err = lambda z: float(np.abs(z - ref).max() / peak)  # noqa: E731
    fmu_error = {tol: err(load(tol)) for tol in sorted(files) if tol > 1e-12}
    scipy_settings = [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9]
    filter_settings = [1e-3, 1e-5, 1e-7, 1e-9]
    scipy_error = {r: err(scipy_run(r, False).y[0]) for r in scipy_settings}
    filter_error = {r: err(scipy_run(r, True).y[0]) for r in filter_settings}
    rounds = []
    for k in range(args.rounds):
        fmu = fmu_round(args.reps)
        sc = {}
        for rtol in scipy_settings:
            t0 = time.process_time()
            scipy_run(rtol, False)
            sc[rtol] = time.process_time() - t0
        fl = {}
        if k < 2:  # 0.2 s per run: two rounds
            for rtol in filter_settings:
                t0 = time.process_time()
                scipy_run(rtol, True)
                fl[rtol] = time.process_time() - t0
        rounds.append({"fmu": fmu, "scipy_rk45": sc, "scipy_rk45_with_ride_filters": fl})
        print(f"round {k + 1}: FMU 1e-4 {fmu[1e-4] * 1e3:.3f} ms, scipy 1e-3 {sc[1e-3] * 1e3:.1f} ms")

    def cheapest_fmu(fmu_times, error):
        """Cheapest FMU run (in one round) with an error at most `error`."""
        ok = [fmu_times[t] for t, e in fmu_error.items() if e <= error]
        return min(ok) if ok else None

    med = lambda v: float(np.median(v)) if v else None  # noqa: E731
    results = {"fmu": [{"setting": t, "error": e, "cpu_s": med([r["fmu"][t] for r in rounds])} for t, e in fmu_error.items()], "rounds": len(rounds)}
    ratios = {}
    for peer, errors in (("scipy_rk45", scipy_error), ("scipy_rk45_with_ride_filters", filter_error)):
        results[peer], ratios[peer] = [], []
        for rtol, e in errors.items():
            peer_cpu = [r[peer][rtol] for r in rounds if rtol in r[peer]]
            per_round = [r[peer][rtol] / cheapest_fmu(r["fmu"], e) for r in rounds if rtol in r[peer] and cheapest_fmu(r["fmu"], e)]
            fmu_cpu = [cheapest_fmu(r["fmu"], e) for r in rounds if rtol in r[peer] and cheapest_fmu(r["fmu"], e)]
            results[peer].append({"setting": rtol, "error": e, "cpu_s": med(peer_cpu)})
            ratios[peer].append({"setting": rtol, "error": e, "peer_cpu_s": med(peer_cpu), "fmu_cpu_s": med(fmu_cpu), "ratio": med(per_round), "ratio_min": min(per_round) if per_round else None, "ratio_max": max(per_round) if per_round else None})
    results["mujoco"] = []
    fmu_med = {r["setting"]: r["cpu_s"] for r in results["fmu"]}
    for dt in [] if args.no_mujoco else [1e-3, 5e-4, 2e-4, 1e-4, 5e-5, 2e-5, 1e-5]:
        def run(dt=dt):
            return station_mbd.ArmMBD({}, dt).simulate(T_END, 1e-3)

        cpu, rows = timed(run, 1)
        results["mujoco"].append({"setting": dt, "cpu_s": cpu, "error": err(rows[1:, 1][int(round(GRID_MS)) - 1 :: int(round(GRID_MS))])})
        print(f"MuJoCo dt {dt:.0e}: {cpu * 1e3:9.1f} ms, error {results['mujoco'][-1]['error']:.2e}")
    for r in results["fmu"]:
        print(f"FMU tol {r['setting']:.0e}: {r['cpu_s'] * 1e3:9.3f} ms, error {r['error']:.2e}")
    ratios["mujoco"] = []
    for r in results["mujoco"]:
        ok = [fmu_med[t] for t, e in fmu_error.items() if e <= r["error"]]
        f = min(ok) if ok else None
        ratios["mujoco"].append({"setting": r["setting"], "error": r["error"], "peer_cpu_s": r["cpu_s"], "fmu_cpu_s": f, "ratio": (r["cpu_s"] / f) if f else None})
    results["ratios"] = ratios
    results["reference_vs_mujoco_1e-5"] = results["mujoco"][-1]["error"] if results["mujoco"] else None
    results["grid_ms"] = GRID_MS
    (out / f"{args.name}.json").write_text(json.dumps(results, indent=2) + "\n")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 5.5))
    for key, label, m in [
        ("fmu", "FMU (tolerance 1e-3 … 1e-10)", "o"),
        ("scipy_rk45", "scipy RK45, the 4 mechanical states (rtol 1e-3 … 1e-9)", "s"),
        ("scipy_rk45_with_ride_filters", "scipy RK45, mechanics + ride filters, 18 states", "D"),
        ("mujoco", "MuJoCo MBD, RK4 (dt 1 ms … 10 µs)", "^"),
    ]:
        if not results[key]:
            continue
        e = [max(r["error"], 1e-16) for r in results[key]]
        c = [r["cpu_s"] for r in results[key]]
        ax.loglog(e, c, marker=m, lw=1.5, label=label)
    ax.set_xlabel("max error of hull.z / peak hull.z (reference: FMU at 1e-12)")
    ax.set_ylabel("CPU time for 4 s of simulated time (s)")
    ax.set_title(f"Work against precision, default bump (outputs every {GRID_MS:g} ms)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / f"{args.name}.png", dpi=110)
    for peer, rows in ratios.items():
        for r in rows:
            spread = f" (rounds {r['ratio_min']:.0f}–{r['ratio_max']:.0f})" if r.get("ratio_min") else ""
            print(f"{peer} setting {r['setting']:.0e}: error {r['error']:.1e}, {r['peer_cpu_s'] * 1e3:.1f} ms vs FMU {('%.3f ms' % (r['fmu_cpu_s'] * 1e3)) if r['fmu_cpu_s'] else 'n/a'} → ratio {('%.0f' % r['ratio']) if r['ratio'] else 'n/a'}{spread}")


if __name__ == "__main__":
    main()
