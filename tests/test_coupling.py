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
    light = V.Vehicle(hull_mass_per_station=40.0)
    path = sspgen.build(tmp_path / "light.ssp", light, "bump", True, 2)
    for h in (1e-3, 5e-3):
        outcome = engines.stability(engines.libcosim(path, h, 1.0))
        assert outcome["stable"] and outcome["peak_z"] < 0.2, (h, outcome)
