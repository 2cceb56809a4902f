"""The FMU against the MuJoCo multibody model (issue 4).

The reference CSVs in tests/reference/mbd were made by mbd/station_mbd.py (MuJoCo RK4 at
0.1 ms, see metadata.json), which builds the station from bodies, joints and sites and shares
no code with the project. The FMU runs here at its default tolerance (1e-6) with 1 ms
communication steps.

Tolerances, as fractions of the MBD signal's range (peak to peak):
- smooth cases (bumps at 5 m/s that stay clear of the stops, sines, the equivalent model):
  both sides integrate the same smooth equations, so they differ only by integration error
  (RK4 at 0.1 ms and the FMU's 1e-6 tolerance); NRMSE ≤ 1e-6 and peak ≤ 1e-5;
- a bump at 12 m/s that hits the bump stop and lifts the wheel off: the stop and contact
  laws have kinks (onset of the stop, loss of contact) that a fixed-step RK4 steps across,
  losing its order at each event, and hull.a jumps with the stop torque; NRMSE ≤ 1e-3,
  peak ≤ 2e-2 for hull.a and ≤ 1e-3 for displacements and angle;
- the drop test lands once (one contact event): NRMSE ≤ 1e-4, peak ≤ 1e-3.
"""

import ast
import json
import pathlib
import sys

import numpy as np
import pytest

from fmu_driver import Station

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent
REF = HERE / "reference" / "mbd"
sys.path.insert(0, str(ROOT / "mbd"))
import station_mbd  # noqa: E402

SIGNALS = ["hull.z", "hull.a", "arm.angle", "wheel.travel", "track.force"]
SMOOTH = {"nrmse": 1e-6, "peak": 1e-5}
TOLERANCES = {
    "bump12_stop_liftoff": {"nrmse": 1e-3, "peak": 1e-3, "peak hull.a": 2e-2},
    "drop": {"nrmse": 1e-4, "peak": 1e-3},
}


def compare(name, params, duration):
    ref = np.loadtxt(REF / f"{name}.csv", delimiter=",", skiprows=1)
    station = Station(str(ROOT / "dist" / "TrackedStation.fmu"), params=params)
    ours = station.run(SIGNALS, duration, 1e-3)
    station.close()
    assert ref.shape[0] == ours.shape[0]
    assert np.allclose(ref[:, 0], ours[:, 0], atol=1e-9)
    cols = {c: k for k, c in enumerate(station_mbd.COLUMNS)}
    stats = {}
    for k, signal in enumerate(SIGNALS, start=1):
        if name.startswith("equivalent") and signal == "arm.angle":
            continue  # the equivalent model has no arm
        r = ref[:, cols[signal]]
        e = ours[:, k] - r
        span = np.ptp(r)
        stats[signal] = (np.sqrt(np.mean(e**2)) / span, np.abs(e).max() / span)
    return stats


@pytest.mark.parametrize("name,params,duration", station_mbd.CASES, ids=[c[0] for c in station_mbd.CASES])
def test_fmu_agrees_with_the_multibody_model(fmu_path, name, params, duration):
    stats = compare(name, params, duration)
    tol = TOLERANCES.get(name, SMOOTH)
    for signal in ["hull.z", "hull.a", "arm.angle"]:
        if signal not in stats:
            continue
        nrmse, peak = stats[signal]
        assert nrmse <= tol["nrmse"], f"{name} {signal}: NRMSE {nrmse:.2e} > {tol['nrmse']}"
        assert peak <= tol.get(f"peak {signal}", tol["peak"]), f"{name} {signal}: peak error {peak:.2e}"


def test_reference_cases_cover_the_issue_matrix():
    names = {c[0]: c[1] for c in station_mbd.CASES}
    pressures = {p.get("hsu.chargePressure", 110e5) for p in names.values()}
    assert {90e5, 110e5, 130e5} <= pressures
    assert sum(1 for p in names.values() if p.get("road.profile") == 1 and p.get("model", 1) == 1) >= 3
    for case in ["bump12_stop_liftoff", "drop", "equivalent_sine", "equivalent_bump"]:
        assert case in names
    # the violent bump really reaches a stop and lifts the wheel off in the MBD data
    ref = np.loadtxt(REF / "bump12_stop_liftoff.csv", delimiter=",", skiprows=1)
    cols = {c: k for k, c in enumerate(station_mbd.COLUMNS)}
    assert ref[:, cols["arm.angle"]].min() < station_mbd.DEFAULTS["arm.bumpStopAngle"]
    assert (ref[:, cols["track.force"]] == 0.0).any()


def test_mbd_script_is_independent_of_the_project():
    """The reference generator imports only MuJoCo, numpy, scipy and the standard library,
    and never touches the FMU or the project's library."""
    source = (ROOT / "mbd" / "station_mbd.py").read_text()
    imported = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            imported |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            imported.add((node.module or "").split(".")[0])
    assert imported <= {"__future__", "argparse", "json", "math", "pathlib", "platform", "sys", "time", "mujoco", "numpy", "scipy"}, imported
    for forbidden in ["fmpy", "ctypes", ".fmu", ".so", "tracked_station", "dist/", "fmu_driver"]:
        assert forbidden not in source, forbidden
    meta = json.loads((REF / "metadata.json").read_text())
    assert meta["engine"].startswith("MuJoCo") and meta["timestep_s"] == station_mbd.DT
    assert set(meta["cases"]) == {c[0] for c in station_mbd.CASES}


def test_committed_reference_data_is_what_the_mbd_script_makes(tmp_path):
    """Regenerate one case with the MBD script and compare with the committed CSV."""
    name, params, duration = next(c for c in station_mbd.CASES if c[0] == "bump5_110bar")
    sim = station_mbd.ArmMBD(params, station_mbd.DT)
    rows = sim.simulate(duration, station_mbd.SAMPLE)
    ref = np.loadtxt(REF / f"{name}.csv", delimiter=",", skiprows=1)
    assert np.allclose(rows, ref, rtol=1e-10, atol=1e-12)
