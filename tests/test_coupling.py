"""The chained vehicle's coupling of second order (coupling.order = 2, docs/vehicle.md), in
libcosim (once-per-step exchange, no input derivatives: the stations and the hull extrapolate
on their own) and in the fmpy master of `trackedstation.vehicle` (which gives the stations
the derivative of hull.aIn).

Reference: the second-order fmpy master at 0.25 ms, a step 10–20 times finer than the ones
tested, whose own error (measured 6e-3 % of the peak at 1 ms, falling as h²) is four
hundred times below the 0.2 % asserted at 5 ms. The observed order between 2.5 and 5 ms is
log2 of the ratio of the errors."""

import numpy as np
import pytest

from trackedstation import engines
from trackedstation import ssp as sspgen
from trackedstation import vehicle as V

# the bump's response has decayed by 2.5 s (the rear wheel meets it at 0.85 s); 3 s of class D
CASES = {"bump": 2.5, "random": 3.0}


@pytest.fixture(scope="module", params=sorted(CASES))
def case(request, built):
    road = request.param
    t_end = CASES[road]
    return road, t_end, engines.master(V.Vehicle(), road, 2.5e-4, t_end)


def observed_order(coarse, fine, ratio=2.0):
    return np.log(coarse / fine) / np.log(ratio)


def test_libcosim_is_second_order_and_within_the_bounds_at_5_ms(case, tmp_path):
    road, t_end, ref = case
    path = sspgen.build(tmp_path / "v.ssp", V.Vehicle(), road, True, 2)
    e5, e25 = (engines.errors(engines.libcosim(path, h, t_end), ref) for h in (5e-3, 2.5e-3))
    for s in ("z", "pitch"):
        assert observed_order(e5[s], e25[s]) >= 1.8, (road, s, e5, e25)
        assert e5[s] < 2e-3, (road, s, e5)
    # read right after a step, driver.a is the hull's prediction of the new time; the exact
    # value at the step's start (driver.aStepStart, one step late) is within 2 %
    assert e5["acc_start"] < 0.02, (road, e5)


def test_the_fmpy_master_is_second_order_and_within_the_bounds_at_5_ms(case):
    road, t_end, ref = case
    e5, e25 = (engines.errors(engines.master(V.Vehicle(), road, h, t_end), ref) for h in (5e-3, 2.5e-3))
    for s in ("z", "pitch"):
        assert observed_order(e5[s], e25[s]) >= 1.8, (road, s, e5, e25)
        assert e5[s] < 2e-3, (road, s, e5)
    assert e5["acc"] < 0.02, (road, e5)


def test_the_first_order_coupling_is_first_order(case, tmp_path):
    """coupling.order = 1 keeps the held coupling: observed order about 1, and at 5 ms more
    than five times the second order's error."""
    road, t_end, ref = case
    path = sspgen.build(tmp_path / "v1.ssp", V.Vehicle(), road, True, 1)
    e5, e25 = (engines.errors(engines.libcosim(path, h, t_end), ref) for h in (5e-3, 2.5e-3))
    assert 0.8 < observed_order(e5["z"], e25["z"]) < 1.3, (road, e5, e25)
    assert e5["z"] > 5 * engines.errors(engines.libcosim(sspgen.build(tmp_path / "v2.ssp", V.Vehicle(), road, True, 2), 5e-3, t_end), ref)["z"]


def test_the_default_vehicle_is_stable_at_50_ms(built, tmp_path):
    """4 s of the bump at 50 ms steps, in libcosim and in the fmpy master: bounded, with a
    peak bounce near the true one (14 mm)."""
    path = sspgen.build(tmp_path / "v.ssp", V.Vehicle(), "bump", True, 2)
    for run in (engines.libcosim(path, 5e-2, 4.0), engines.master(V.Vehicle(), "bump", 5e-2, 4.0)):
        outcome = engines.stability(run)
        assert outcome["stable"], outcome
        assert 0.008 < outcome["peak_z"] < 0.02, outcome


def test_the_light_hull_is_stable_to_5_ms_at_second_order(built, tmp_path):
    """The light hull (docs/vehicle.md) at order 2: bounded to 5 ms in libcosim. It rides at
    about 13 Hz on its stops and the track, and an explicit exchange of its loads diverges
    at 20 ms at either order (ωh ≈ 1.6)."""
    light = V.Vehicle(hull_mass=14 * 40.0, cg_x="balanced")
    path = sspgen.build(tmp_path / "light.ssp", light, "bump", True, 2)
    for h in (1e-3, 5e-3):
        outcome = engines.stability(engines.libcosim(path, h, 1.0))
        assert outcome["stable"] and outcome["peak_z"] < 0.2, (h, outcome)


def test_the_light_hulls_implicit_balances_against_closed_forms(fmu_path):
    """The linear model of bench/light_hull_coupling.py (docs/vehicle.md, Stability), checked
    against independent results: its added mass against the station FMU's hull.forceSlope at
    rest; the impulse balance's limit against the closed form for a mass on a spring whose
    step is integrated exactly along a path of constant acceleration (the step's matrix has
    determinant 1 and trace 2 − c·h², c = ω²/(1 + ω²h²/6), so it holds while ωh ≤ √12); the
    trapezoidal balance bounded at every step and of second order against the monolithic
    solution (matrix exponential)."""
    import importlib.util
    import pathlib

    from fmpy import read_model_description
    from fmpy.simulation import simulate_fmu

    spec = importlib.util.spec_from_file_location("light_hull_coupling", pathlib.Path(__file__).parent.parent / "bench" / "light_hull_coupling.py")
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    md = read_model_description(fmu_path)
    params = {v.name: float(v.start) for v in md.modelVariables if v.causality == "parameter" and v.type == "Real"}
    lin = bench.Linear(params)

    start = {"coupling": 2, "hull.mass": bench.HULL_SHARE}
    slope = simulate_fmu(fmu_path, stop_time=1e-3, output_interval=1e-3, start_values=start, output=["hull.forceSlope"])["hull.forceSlope"][0]
    assert abs(lin.slope / slope - 1) < 0.01, (lin.slope, slope)

    limit = np.sqrt(12.0) / (2 * np.pi * lin.modes_hz[0])
    assert bench.radius(lin.implicit_impulse(0.97 * limit, 0.0)) < 1.0
    assert bench.radius(lin.implicit_impulse(1.03 * limit, 0.0)) > 1.0
    assert all(bench.radius(lin.implicit_trapezoidal(h)) < 1.0 for h in (1e-3, 5e-3, 2e-2, 5e-2, 0.1, 0.2, 0.5))
    errors = [lin.trapezoidal_error(h) for h in (2e-3, 1e-3, 5e-4)]
    for coarse, fine in zip(errors[:-1], errors[1:], strict=True):
        assert 1.8 < observed_order(coarse, fine) < 2.2, errors
