"""Work against precision of the full vehicle (14 TrackedStation + TrackedHull) on the
0.1 m bump at 8 m/s (4 s): error against CPU time per simulated second, in one run, for

- libcosim at communication steps of 1–20 ms, with coupling.order 2 (the pivots'
  accelerations and the stations' loads extrapolated linearly over a step) and 1 (held),
  each unpinned and pinned to one core (taskset -c 0);
- the fmpy master of `trackedstation.vehicle` at the same steps, order 2 and 1;
- libcosim's floor at the same steps, pinned and unpinned: the same system made of trivial
  FMUs that only store their values (`bench/vehicle_cosim.py`), the peer for the speeds,
  since this machine is shared and its speed varies from run to run.

    .venv/bin/python bench/vehicle_work_precision.py [--out out/bench] [--rounds 3] [--docs]

Error: the largest deviation over the run relative to the reference's peak, for the bounce
and pitch at the CG and the driver's vertical acceleration (`trackedstation.engines.errors`;
for libcosim the driver's acceleration is `driver.aStepStart`, exact and one step late,
compared at its own time; the prediction `driver.a` read after each step is in the JSON as
`acc`). Reference: the second-order fmpy master at 0.25 and 0.125 ms, Richardson-
extrapolated (`engines.reference`). CPU: the process time of the run (all the engine's
threads; libcosim steps the whole run in one call and records the outputs with its own
time-series observer), per simulated second; the real-time factor is from the wall time.
Each libcosim case runs in its own process, in alternating rounds, and the medians are
reported.

Writes vehicle_work_precision.json and .png to --out; --docs also writes the figure to
docs/figures/vehicle_work_precision.png and the table into docs/vehicle.md (tracked files).
"""

from __future__ import annotations

import argparse
import json
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

from trackedstation import _fmus
from trackedstation import engines as E
from trackedstation import ssp as S
from trackedstation import vehicle as V

STEPS = [1e-3, 2e-3, 5e-3, 8e-3, 1e-2, 2e-2]
ROAD = "bump"
TARGET = (0.005, 100.0)  # ≤ 0.5 % in bounce and pitch at ≥ 100× real time, one core


def one(ssp: str, h: float, t_end: float, npz: str) -> None:
    """One libcosim run in this process: the whole run in one `step` call, the hull's outputs
    recorded by libcosim's own time-series observer (no Python between steps); signals, wall
    and CPU time of that call."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_ssp_file(ssp, step_size=int(round(h * 1e9)))
    hull = {i.name.decode(): i.index for i in ex.slave_infos()}[S.HULL]
    n = int(round(t_end / h))
    obs = CosimObserver.create_time_series(buffer_size=n + 10)
    ex.add_observer(obs)
    refs = {v.name.decode(): v.reference for v in ex.slave_variables(hull)}
    vrs = [refs[name] for name in ("hull.z", "hull.pitch", "driver.a", "driver.aStepStart")]
    for vr in vrs:
        assert obs.start_time_series(hull, vr, CosimVariableType.REAL)
    wall0, cpu0 = time.perf_counter(), time.process_time()
    if not ex.step(step_count=n):
        raise SystemExit(f"libcosim failed within {t_end:g} s at {h * 1e3:g} ms steps")
    wall, cpu = time.perf_counter() - wall0, time.process_time() - cpu0
    columns = []
    for vr in vrs:
        times, _, samples = obs.time_series_real_samples(hull, vr, from_step=1, sample_count=n)
        columns.append(samples)
    t = np.array(times) * 1e-9
    out = np.column_stack([t, *columns])
    np.savez(npz, out=out, wall=wall, cpu=cpu)


def libcosim_run(ssp: pathlib.Path, h: float, t_end: float, pinned: bool) -> tuple[E.Run, float]:
    with tempfile.TemporaryDirectory() as tmp:
        npz = str(pathlib.Path(tmp) / "run.npz")
        cmd = [sys.executable, __file__, "--one", str(ssp), "--h", repr(h), "--t-end", repr(t_end), "--npz", npz]
        if pinned:
            cmd = ["taskset", "-c", "0", *cmd]
        subprocess.run(cmd, check=True, capture_output=True)
        d = np.load(npz)
        o = d["out"]
        run = E.Run(o[:, 0], o[:, 1], o[:, 2], o[:, 3], float(d["wall"]), acc_start=o[:, 4], t_start=o[:, 0] - h)
        return run, float(d["cpu"])


def master_run(h: float, t_end: float, order: int) -> tuple[E.Run, float]:
    cpu0 = time.process_time()
    run = E.master(V.Vehicle(), ROAD, h, t_end, order=order)
    return run, time.process_time() - cpu0


def measure(rounds: int, out: pathlib.Path) -> dict:
    t_end = V.CASES[ROAD][3]
    ref = E.reference(V.Vehicle(), ROAD)
    ssps = {order: S.build(out / f"wp_order{order}.ssp", V.Vehicle(), ROAD, True, order) for order in (2, 1)}
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
    import vehicle_cosim

    ssps["floor"] = vehicle_cosim.build()["trivial"]
    cases = [(f"libcosim, order {o}, {'pinned' if p else 'unpinned'}", o, p) for o in (2, 1) for p in (True, False)]
    cases += [(f"libcosim floor (trivial FMUs), {'pinned' if p else 'unpinned'}", "floor", p) for p in (True, False)]
    samples: dict = {name: {h: [] for h in STEPS} for name, _, _ in cases}
    samples |= {f"fmpy master, order {o}": {h: [] for h in STEPS} for o in (2, 1)}
    result: dict = {}
    for r in range(rounds):
        for h in STEPS:
            for name, order, pinned in cases:
                run, cpu = libcosim_run(ssps[order], h, t_end, pinned)
                samples[name][h].append((run, cpu))
            for order in (2, 1):
                samples[f"fmpy master, order {order}"][h].append(master_run(h, t_end, order))
        print(f"round {r + 1} of {rounds} done", file=sys.stderr, flush=True)
    for name, by_h in samples.items():
        result[name] = {}
        for h, runs in by_h.items():
            # the floor's FMUs only store values: its errors mean nothing
            e = {s: None for s in ("z", "pitch", "acc")} if "floor" in name else E.errors(runs[0][0], ref)
            acc_key = "acc_start" if "acc_start" in e else "acc"
            walls = [run.wall for run, _ in runs]
            cpus = [cpu for _, cpu in runs]
            result[name][str(h)] = {
                "z": e["z"],
                "pitch": e["pitch"],
                "driver": e[acc_key],
                "acc": e["acc"],
                "cpu per s": statistics.median(cpus) / t_end,
                "real-time factor": t_end / statistics.median(walls),
                "walls": walls,
                "cpus": cpus,
            }
    return result


def table(result: dict) -> str:
    s = (
        "| case | h | bounce | pitch | driver's acc. | CPU s per simulated s | real-time factor | wall / the floor's |\n"
        "|---|---|---|---|---|---|---|---|\n"
    )
    for name, by_h in result.items():
        floor = result[f"libcosim floor (trivial FMUs), {'unpinned' if 'unpinned' in name else 'pinned'}"] if name.startswith("libcosim") else None
        for h, r in by_h.items():
            errs = ["", "", ""] if "floor" in name else [E.percent(r[k]) for k in ("z", "pitch", "driver")]
            ratio = f"{floor[h]['real-time factor'] / r['real-time factor']:.3g}" if floor else ""
            s += f"| {name} | {float(h) * 1e3:g} ms | {' | '.join(errs)} | {r['cpu per s']:.3g} | {r['real-time factor']:.3g}× | {ratio} |\n"
    return s


def best(result: dict) -> str:
    """The fastest pinned libcosim case within the target's error, and the floor's speed at
    the same step, measured in the same run."""
    ok = [
        (r["real-time factor"], name, h)
        for name, by_h in result.items()
        if name.startswith("libcosim, order") and name.endswith(", pinned")
        for h, r in by_h.items()
        if r["z"] is not None and max(r["z"], r["pitch"]) <= TARGET[0]
    ]
    if not ok:
        return "No pinned libcosim case is within 0.5 % in bounce and pitch."
    rt, name, h = max(ok)
    floor = result["libcosim floor (trivial FMUs), pinned"][h]["real-time factor"]
    verdict = "meets" if rt >= TARGET[1] else "misses"
    return (
        f"Fastest pinned libcosim case within 0.5 % in bounce and pitch: {name} at {float(h) * 1e3:g} ms, "
        f"{rt:.3g}× real time ({verdict} the 100× target); libcosim's floor at that step, pinned, in the same run: {floor:.3g}×."
    )


def figure(result: dict, path: pathlib.Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(13, 4.4), sharex=True)
    styles = {
        "libcosim, order 2, pinned": ("C0", "-", "o"),
        "libcosim, order 2, unpinned": ("C0", ":", "o"),
        "libcosim, order 1, pinned": ("C1", "-", "s"),
        "libcosim, order 1, unpinned": ("C1", ":", "s"),
        "fmpy master, order 2": ("C2", "-", "^"),
        "fmpy master, order 1": ("C3", "-", "v"),
    }
    for ax, key, label in zip(axes, ("z", "pitch", "driver"), ("bounce at the CG", "pitch", "driver's vertical acceleration"), strict=True):
        for name, by_h in result.items():
            if name not in styles:
                continue
            color, ls, marker = styles[name]
            pts = [(r["cpu per s"], r[key], float(h)) for h, r in by_h.items() if r[key] is not None]
            if not pts:
                continue
            x, y, hs = zip(*pts, strict=True)
            ax.loglog(x, 100 * np.array(y), color=color, ls=ls, marker=marker, label=name)
            if name == "libcosim, order 2, pinned":
                for xi, yi, hi in pts:
                    ax.annotate(f"{hi * 1e3:g} ms", (xi, 100 * yi), textcoords="offset points", xytext=(4, 4), fontsize=7, color=color)
        ax.axhline(2.0 if key == "driver" else 0.5, color="0.6", lw=0.8)
        ax.set_title(label, fontsize=10)
        ax.set_xlabel("CPU s per simulated s")
        ax.grid(alpha=0.3, which="both")
    axes[0].axvline(1 / TARGET[1], color="0.6", lw=0.8, ls="--")
    axes[1].axvline(1 / TARGET[1], color="0.6", lw=0.8, ls="--")
    axes[0].set_ylabel("largest error / reference peak (%)")
    axes[2].legend(fontsize=7, loc="lower left")
    fig.suptitle("The vehicle (14 TrackedStation + TrackedHull) on the 0.1 m bump at 8 m/s: error against CPU time\n(grey: the targets, 0.5 % in bounce and pitch, 2 % in the driver's acceleration, and 1/100 s per s; libcosim's driver's acceleration is driver.aStepStart)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/bench")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--docs", action="store_true", help="also write docs/figures/vehicle_work_precision.png and the table in docs/vehicle.md")
    parser.add_argument("--one", help=argparse.SUPPRESS)
    parser.add_argument("--h", type=float, help=argparse.SUPPRESS)
    parser.add_argument("--t-end", type=float, help=argparse.SUPPRESS)
    parser.add_argument("--npz", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.one:
        one(args.one, args.h, args.t_end, args.npz)
        return
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    result = measure(args.rounds, out)
    (out / "vehicle_work_precision.json").write_text(json.dumps(result, indent=1))
    figure(result, out / "vehicle_work_precision.png")
    md = table(result) + "\n" + best(result) + "\n"
    (out / "vehicle_work_precision.md").write_text(md)
    print(md)
    if args.docs:
        docs = _fmus.docs_folder()
        figure(result, docs / "figures" / "vehicle_work_precision.png")
        doc = docs / "vehicle.md"
        text = doc.read_text()
        a, b = text.index("<!-- work-precision:begin -->"), text.index("<!-- work-precision:end -->")
        doc.write_text(text[: a + len("<!-- work-precision:begin -->")] + "\n" + md + text[b:])
        print(f"updated {doc}")


if __name__ == "__main__":
    main()
