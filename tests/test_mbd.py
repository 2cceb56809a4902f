"""The FMU against the MuJoCo multibody model.

The reference CSVs in tests/reference/mbd were made by mbd/station_mbd.py (MuJoCo RK4 at
0.1 ms, see metadata.json), which builds the station from bodies, joints and sites and shares
no code with the project. The FMU runs here at its default tolerance (1e-6) with 1 ms
communication steps.

Every signal the references hold is compared (hull.z, hull.a, arm.angle, wheel.travel,
track.force, hsu.gasPressure; the equivalent model has no arm angle or gas). Bounds, as
fractions of the MBD signal's range (peak to peak), each from the FMU's tolerance or the
events in the case, with a margin of 3–5 over the largest value measured (at the FMU's
default tolerance 1e-6, 2026-12-15):
- smooth cases (bumps at 5 m/s clear of the stops, sines, the equivalent model, another
  geometry): both sides integrate the same smooth equations and differ by integration error,
  which the FMU's tolerance bounds: 1e-6 relative, with an absolute floor of 1e-8 m (nominal
  0.01 m × 1e-6) that dominates the 2 mm hull.z of the wheel-hop sine. Measured: NRMSE ≤
  9.9e-7 (that signal), peak ≤ 1.5e-6. Bounds: NRMSE ≤ 3e-6, peak ≤ 1e-5;
- unequal bump and rebound damping: the damper force has a kink where the strut reverses,
  which the FMU's step control does not see (its error there is 4e-6 of hull.z at rtol 1e-6
  and 1e-7 at 1e-8, where MuJoCo's RK4 at 0.1 ms sets the floor). Measured: NRMSE ≤ 1.6e-5,
  peak ≤ 4.5e-4 (hull.a). Bounds: NRMSE ≤ 6e-5, peak ≤ 2e-3;
- a bump at 12 m/s that hits the bump stop and lifts the wheel off: the stop and contact
  laws have kinks that MuJoCo's fixed-step RK4 steps across, losing its order at each event,
  and hull.a jumps with the stop torque. Measured: NRMSE ≤ 2.4e-5 and peak ≤ 5.4e-4, hull.a
  1.1e-4 and 4.5e-3. Bounds: NRMSE ≤ 1e-4 (hull.a 5e-4), peak ≤ 2e-3 (hull.a 2e-2);
- the drop lands once (one contact event). Measured: NRMSE ≤ 9.4e-6, peak ≤ 1.0e-4
  (track.force). Bounds: NRMSE ≤ 4e-5, peak ≤ 4e-4.
"""

import ast
import json
import pathlib

import numpy as np
import pytest
import station_mbd

from trackedstation import Station

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent
REF = HERE / "reference" / "mbd"

SIGNALS = ["hull.z", "hull.a", "arm.angle", "wheel.travel", "track.force", "hsu.gasPressure"]
SMOOTH = {"nrmse": 3e-6, "peak": 1e-5}
SWITCH = {"nrmse": 6e-5, "peak": 2e-3}
TOLERANCES = {
    "bump12_stop_liftoff": {"nrmse": 1e-4, "peak": 2e-3, "nrmse hull.a": 5e-4, "peak hull.a": 2e-2},
    "drop": {"nrmse": 4e-5, "peak": 4e-4},
    "bump5_asymmetric_damping": SWITCH,
    "sine_asymmetric_damping": SWITCH,
    "equivalent_bump_asymmetric_damping": SWITCH,
}


def compare(name, params, duration):
    """(NRMSE, peak error) of every signal the reference holds, as fractions of its range."""
    ref = np.loadtxt(REF / f"{name}.csv", delimiter=",", skiprows=1)
    station = Station(str(ROOT / "dist" / "TrackedStation.fmu"), params=params)
    ours = station.run(SIGNALS, duration, 1e-3)
    station.close()
    assert ref.shape[0] == ours.shape[0]
    assert np.allclose(ref[:, 0], ours[:, 0], atol=1e-9)
    cols = {c: k for k, c in enumerate(station_mbd.COLUMNS)}
    stats = {}
    for k, signal in enumerate(SIGNALS, start=1):
        r = ref[:, cols[signal]]
        if name.startswith("equivalent") and signal in ("arm.angle", "hsu.gasPressure"):
            assert signal != "hsu.gasPressure" or np.isnan(r).all()
            continue  # the equivalent model has no arm and no gas
        e = ours[:, k] - r
        span = np.ptp(r)
        assert span > 0, f"{name} {signal}: a constant reference checks nothing"
        stats[signal] = (np.sqrt(np.mean(e**2)) / span, np.abs(e).max() / span)
    return stats


@pytest.mark.parametrize("name,params,duration", station_mbd.CASES, ids=[c[0] for c in station_mbd.CASES])
def test_fmu_agrees_with_the_multibody_model(fmu_path, name, params, duration):
    stats = compare(name, params, duration)
    tol = TOLERANCES.get(name, SMOOTH)
    expected = 4 if name.startswith("equivalent") else 6
    assert len(stats) == expected, sorted(stats)
    for signal, (nrmse, peak) in stats.items():
        assert nrmse <= tol.get(f"nrmse {signal}", tol["nrmse"]), f"{name} {signal}: NRMSE {nrmse:.2e}"
        assert peak <= tol.get(f"peak {signal}", tol["peak"]), f"{name} {signal}: peak error {peak:.2e}"


def test_swapped_damping_is_caught():
    """The unequal-damping cases discriminate: the FMU run with bump and rebound damping
    exchanged is far outside their bounds (tens of percent of hull.z), in both models."""
    for name in ["bump5_asymmetric_damping", "equivalent_bump_asymmetric_damping"]:
        params, duration = next((p, d) for n, p, d in station_mbd.CASES if n == name)
        swapped = {**params, "hsu.dampingBump": params["hsu.dampingRebound"], "hsu.dampingRebound": params["hsu.dampingBump"]}
        ref = np.loadtxt(REF / f"{name}.csv", delimiter=",", skiprows=1)
        station = Station(str(ROOT / "dist" / "TrackedStation.fmu"), params=swapped)
        ours = station.run(["hull.z"], duration, 1e-3)
        station.close()
        r = ref[:, station_mbd.COLUMNS.index("hull.z")]
        nrmse = np.sqrt(np.mean((ours[:, 1] - r) ** 2)) / np.ptp(r)
        assert nrmse > 100 * SWITCH["nrmse"], f"{name}: swapped damping is only {nrmse:.2e} off"


def test_reference_cases_cover_the_issue_matrix():
    names = {c[0]: c[1] for c in station_mbd.CASES}
    pressures = {p.get("hsu.chargePressure", 110e5) for p in names.values()}
    assert {90e5, 110e5, 130e5} <= pressures
    assert sum(1 for p in names.values() if p.get("road.profile") == 1 and p.get("model", 1) == 1) >= 3
    for case in ["bump12_stop_liftoff", "drop", "equivalent_sine", "equivalent_bump", "bump5_geometry"]:
        assert case in names
    # unequal damping in both models
    unequal = [n for n, p in names.items() if p.get("hsu.dampingBump", 1.5e5) != p.get("hsu.dampingRebound", 1.5e5)]
    assert any(names[n].get("model", 1) == 1 for n in unequal) and any(names[n].get("model", 1) == 2 for n in unequal)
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
    for forbidden in ["fmpy", "ctypes", ".fmu", ".so", "tracked_station", "dist/", "trackedstation"]:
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
