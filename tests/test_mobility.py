"""The mobility limits' building blocks (`trackedstation.mobility`, docs/mobility.md) and the road
additions they use (docs/model.md §12: halfRound, wheel.envelope, road.rmsElevation).

References: |H(j2πf)|² of docs/model.md §7's absorbed-power filter for sine inputs; the FMU's own
ride.absorbedPower (Rust, exponential integration of the modal filter) against the script's
(scipy's lsim on the transfer function); the Butterworth magnitude 1/√(1 + (f/f_c)^(2n));
the closed form of a disc rolling over a half-round; analytic functions for the root search.
"""

import numpy as np
import pytest

from trackedstation import mobility as limits


def test_absorbed_power_of_sines_is_the_filter_gain():
    """A sine of amplitude A m/s² at f through H: mean power |H(j2πf)|²·(A/0.3048)²/2 (after
    the filter's transient, here 2 % of a 40 s signal at most)."""
    num, den = limits.absorbed_power_tf()
    dt = 1e-3
    t = np.arange(0, 40.0, dt)
    for f in [0.5, 1.0, 2.0, 5.0, 10.0]:
        a = 1.0 * np.sin(2 * np.pi * f * t)
        s = 2j * np.pi * f
        gain2 = abs(np.polyval(num, s) / np.polyval(den, s)) ** 2
        expected = gain2 * (1.0 / limits.FOOT) ** 2 / 2
        got = limits.absorbed_power(a, dt)
        assert got == pytest.approx(expected, rel=0.02), f"{f} Hz"


def test_the_absorbed_power_is_averaged_after_the_run_in():
    """A signal at rest for 20 s, then a 2 Hz sine for 40 s: averaged after 20 s it is the
    sine's |H|²·(A/0.3048)²/2 (within the filter's transient, 1 %), from the start half of it."""
    num, den = limits.absorbed_power_tf()
    dt = 1e-3
    t = np.arange(0, 60.0, dt)
    a = np.where(t >= 20.0, np.sin(2 * np.pi * 2.0 * (t - 20.0)), 0.0)
    s = 2j * np.pi * 2.0
    expected = abs(np.polyval(num, s) / np.polyval(den, s)) ** 2 / limits.FOOT**2 / 2
    assert limits.absorbed_power(a, dt, skip=20.0) == pytest.approx(expected, rel=0.01)
    assert limits.absorbed_power(a, dt) == pytest.approx(expected * 40.0 / 60.0, rel=0.01)
    with pytest.raises(ValueError, match="fewer than two samples"):
        limits.absorbed_power(a, dt, skip=60.0)


def test_seeds_combine_into_a_mean_and_a_spread():
    def ride(seed, speed, status="found"):
        return {"kind": "station", "criterion": "ride", "level": 2.0, "design": {}, "seed": seed, "speed": speed, "status": status, "evaluations": [(1.0, 1.0)] * 3}

    (row,) = limits.combine([ride(1, 4.0), ride(2, 5.0), ride(3, 6.0)])
    assert (row["speed"], row["low"], row["high"], row["seeds"], row["status"], row["runs"]) == (5.0, 4.0, 6.0, [1, 2, 3], "found", 9)
    (row,) = limits.combine([ride(1, 24.0), ride(2, None, "above range"), ride(3, 23.0)])
    assert row["status"] == "mixed" and row["speed"] == 23.5
    (row,) = limits.combine([ride(1, None, "above range"), ride(2, None, "above range")])
    assert row["status"] == "above range" and row["speed"] is None
    assert len(limits.tasks_for(["station"], rms=[1.0, 2.0], heights=[6.0])) == 2 * len(limits.RIDE_SEEDS) + 1


def test_the_script_and_the_fmu_agree_on_absorbed_power(fmu_path):
    """One station on a 1-inch road at 10 m/s: the FMU's ride.absorbedPower (its own filter,
    advanced exactly over each step) against the script's filter on the FMU's hull.a. They
    differ by sampling hull.a every 1 ms (linear between samples in lsim): bound 1 %."""
    params = {"road.profile": 3, "road.rmsElevation": limits.INCH, "road.start": 0.0, "road.speed": 10.0}
    rows = limits.station_run(params, 8.0, 1e-3, fmu_path, outputs=("hull.a", "ride.absorbedPower"))
    ours = limits.absorbed_power(np.concatenate([[0.0], rows[:, 0]]), 1e-3)
    assert rows[-1, 1] > 0.5
    assert ours == pytest.approx(rows[-1, 1], rel=0.01)


def test_the_30_hz_low_pass_is_a_fourth_order_butterworth():
    dt = 1e-4
    t = np.arange(0, 2.0, dt)
    for f in [5.0, 30.0, 60.0, 120.0]:
        y = limits.lowpass(np.sin(2 * np.pi * f * t), dt)
        amplitude = np.abs(y[len(y) // 2 :]).max()
        expected = 1.0 / np.sqrt(1.0 + (f / 30.0) ** 8)
        assert amplitude == pytest.approx(expected, rel=0.01), f"{f} Hz"


def test_the_peak_is_the_largest_magnitude_either_way():
    x = np.array([0.0, 1.0, -3.5, 2.0, 3.4])
    assert limits.peak(x) == (3.5, 2)
    assert limits.peak(-x) == (3.5, 2)


def test_the_root_search_brackets_and_refines():
    grid = [2.0, 4.0, 7.0, 11.0, 16.0, 25.0]
    r = limits.find_limit(lambda v: 0.5 * v, 6.0, grid, tol=0.01)
    assert r["status"] == "found" and abs(r["speed"] - 12.0) < 0.01
    assert limits.find_limit(lambda v: 0.1 * v, 6.0, grid)["status"] == "above range"
    r = limits.find_limit(lambda v: 10.0 + v, 6.0, grid)
    assert r["status"] == "below range" and r["speed"] is None and len(r["evaluations"]) == 1
    # not monotonic: the first crossing is the limit, not a later one
    r = limits.find_limit(lambda v: 8.0 * np.sin(v / 4.0), 6.0, grid, tol=1e-3)
    assert abs(r["speed"] - 4.0 * np.arcsin(0.75)) < 1e-3
    # every speed is simulated once: Brent's method reuses the bracket's end points
    calls = []
    r = limits.find_limit(lambda v: calls.append(v) or 0.5 * v, 6.0, grid, tol=0.01)
    assert len(calls) == len(set(calls)) == len(r["evaluations"]), calls
    assert calls[:5] == grid[:5]


def test_the_half_round_is_met_by_the_wheels_envelope(fmu_path):
    """road.z over a 0.2 m half-round at 2 m/s is the height of a 0.35 m disc rolling over it:
    its centre on a circle of radius R + h about the obstacle's centre, from √(h² + 2Rh)
    before the centre on."""
    h, r, v, start = 0.2, 0.35, 2.0, 2.0
    rows = limits.station_run({"road.profile": 4, "road.bumpHeight": h, "road.speed": v, "road.start": start}, 2.2, 1e-3, fmu_path, outputs=("road.z",))
    t = np.arange(1, len(rows) + 1) * 1e-3
    d = v * t - start - h
    expected = np.where(np.abs(d) < np.sqrt(h * h + 2 * r * h), np.sqrt(np.maximum((r + h) ** 2 - d**2, 0.0)) - r, 0.0)
    np.testing.assert_allclose(rows[:, 0], expected, atol=1e-12)
    assert expected[np.searchsorted(d, -h)] > 0.0, "the wheel meets the obstacle before its centre reaches the leading edge"


def test_the_limits_fall_with_roughness_and_obstacle_height(fmu_path):
    """One station: the 6 W speed falls from 1 to 2 in of RMS elevation, the 2.5 g speed from 8
    to 12 in half-rounds."""
    ride = [limits.find_limit(lambda v, rms=rms: limits.ride_power("station", rms * limits.INCH, v, {}, fmu_path), 6.0) for rms in (1.0, 2.0)]
    assert all(r["status"] == "found" for r in ride), ride
    assert ride[1]["speed"] < ride[0]["speed"]
    shock = [limits.find_limit(lambda v, h=h: limits.shock_g("station", h * limits.INCH, v, {}, fmu_path), 2.5) for h in (8.0, 12.0)]
    assert all(r["status"] == "found" for r in shock), shock
    assert shock[1]["speed"] < shock[0]["speed"]
