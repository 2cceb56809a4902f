"""Full-vehicle co-simulation checks: 2 × 7 TrackedStation FMUs in hullDriven
under a bounce–pitch hull, stepped by the fmpy master of `trackedstation.vehicle`.

References: N single-station freeHull runs of the FMU (pitch locked, uniform road), the
kinematic delay x/v between stations, and the vehicle's energy audit."""


import numpy as np
import pytest

from trackedstation import Station
from trackedstation.vehicle import Vehicle, simulate

BUMP = {"road.profile": 2, "road.start": 4.0}


@pytest.mark.parametrize("order", [1, 2])
def test_locked_pitch_on_a_uniform_road_reproduces_single_stations_at_the_coupling_order(fmu_path, order):
    """Identical stations on one road, pitch locked: the hull's bounce is a single freeHull
    station's (independent reference: one FMU integrating hull and station together at
    tolerance 1e-8). The difference is the coupling's: order 1 holds the pivot acceleration
    over each step (measured 0.6 % of the peak at 1 ms), order 2 extrapolates it linearly
    (second order)."""
    veh = Vehicle(lock_pitch=True)
    t_end = 1.6
    single = Station(fmu_path, params={**BUMP, "road.speed": 8.0}, tolerance=1e-8).run(["hull.z"], t_end, 5e-4)
    errors = []
    steps = [2e-3, 1e-3, 5e-4] if order == 1 else [4e-3, 2e-3, 1e-3]
    for h in steps:
        rows = simulate(veh, BUMP, 8.0, t_end, h, tolerance=1e-8, uniform_road=True, order=order)
        t = np.array([r["t"] for r in rows])
        z = np.array([r["z"] for r in rows])
        ref = np.interp(t, single[:, 0], single[:, 1])
        errors.append(np.abs(z - ref).max())
        assert all(abs(r["phi"]) == 0.0 for r in rows)
    peak = np.abs(single[:, 1]).max()
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    if order == 1:
        assert errors[-1] < 5e-3 * peak, errors
        assert (orders > 0.8).all() and (orders < 1.3).all(), f"errors {errors}, observed orders {orders}"
    else:
        assert errors[-1] < 5e-4 * peak, errors
        assert (orders > 1.8).all(), f"errors {errors}, observed orders {orders}"


def test_pitch_appears_with_the_delay_of_the_station_offsets():
    """The front wheel meets the bump at (start − x_front)/v and lifts the nose; the rear
    wheel meets it (x_front − x_rear)/v later and pushes the nose down."""
    veh = Vehicle()
    speed = 8.0
    rows = simulate(veh, BUMP, speed, 1.6, 1e-3, record=("road.z", "track.force"))
    t = np.array([r["t"] for r in rows])
    x = rows[0]["x"][:7]
    road = np.array([r["stations"][:7, 0] for r in rows])
    onset = np.array([t[np.argmax(road[:, k] > 0.0)] for k in range(7)])
    expected = (BUMP["road.start"] - x) / speed
    assert np.allclose(onset, expected, atol=1.01e-3), (onset, expected)
    phi = np.array([r["phi"] for r in rows])
    phidd = np.array([r["acc_phi"] for r in rows])
    assert np.abs(phi[t < expected[0]]).max() < 1e-12, "no pitch before the front wheel meets the bump"
    first = (t > expected[0]) & (t < expected[0] + 1.0 / speed)
    assert phidd[first].max() > 0.1, "the front wheel's bump lifts the nose"
    rear = (t > expected[-1]) & (t < expected[-1] + 1.0 / speed)
    assert phidd[rear].min() < -0.1, "the rear wheel's bump pushes the nose down"
    assert t[np.argmin(phidd)] > expected[-1], "the strongest nose-down push comes with the rear wheel"


def test_vehicle_energy_audit_closes_on_a_random_road():
    """Hull energy + stations' mechanical energy + dissipated work − road work − pitch work of
    the station moments stays constant on a random road, to 1e-5 of the energy exchanged."""
    veh = Vehicle()
    rows = simulate(veh, {"road.profile": 3, "road.isoClass": 4, "road.start": 2.0}, 8.0, 1.5, 1e-3)
    assert max(abs(r["energy"]) for r in rows) < 1e-5 * rows[-1]["exchanged"]


@pytest.mark.parametrize("damping", [(1.5e5, 1.5e5), (1.515e5, 1.515e5), (0.75e5, 3.0e5)], ids=["default", "151.5k", "unequal"])
def test_vehicle_energy_audit_is_bounded_by_the_step(damping):
    """What the coupling guarantees at any damping, at tolerance 1e-9, where the stations'
    own error is negligible, and at the default tolerance, where it adds (within 1e-5 of the
    exchange).

    Order 1 holds each pivot's acceleration, and the master counts the held loads' work on
    the hull, which is the hull's energy change exactly: what remains is the stations'
    side, bounded by 2e-8 · (h / 1 ms) · exchanged (measured at most 7.2e-9 at 1 ms and
    4.2e-9 at 4 ms, per ms, over 0.75–3 × 10⁵ N·s/m). The largest residual over the run is a
    signed sum and need not halve exactly with the step, so the bound is asserted.

    Order 2 counts the work of the stations' loads solved at both ends of each step (linear
    between them), while the hull follows the extrapolated accelerations: the residual is
    the coupling's energy error, second order, bounded by 5e-6 · (h / 1 ms)² · exchanged
    (measured 2.7–2.8e-6 at 1 ms, 1.1–1.3e-5 at 2 ms, 5.6–6.8e-5 at 4 ms)."""
    veh = Vehicle()
    road = {**BUMP, "hsu.dampingBump": damping[0], "hsu.dampingRebound": damping[1]}
    for order, bound in ((1, lambda r: 2e-8 * r), (2, lambda r: 5e-6 * r * r)):
        for h in [4e-3, 1e-3]:
            rows = simulate(veh, road, 8.0, 2.0, h, tolerance=1e-9, order=order)
            residual = max(abs(r["energy"]) for r in rows)
            exchanged = rows[-1]["exchanged"]
            assert exchanged > 1e5, exchanged
            assert residual < bound(h / 1e-3) * exchanged, (order, h, residual, exchanged)
    rows = simulate(veh, road, 8.0, 2.0, 1e-3)
    assert max(abs(r["energy"]) for r in rows) < 1e-5 * rows[-1]["exchanged"]
