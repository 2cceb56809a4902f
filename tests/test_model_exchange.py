"""The FMU's Model Exchange interface, through fmpy's own solvers (CVode and explicit Euler).

References, each independent of the interface under test:
- the MuJoCo multibody data of tests/reference/mbd (the same cases as test_mbd.py);
- the co-simulation interface at a tolerance of 1e-10, where its own integration error is
  some 1e-9 of the signals (its DOPRI5 steps across the kinks but at that tolerance the
  error they leave is below what is compared here);
- the CS run's contact force, for the number of state events a lift-off must produce.

Bounds, with the values measured (2026-12-15) and their reasons:
- ME (CVode BDF, relative tolerance 1e-8, absolute = nominal × 1e-8, events located) against
  the MBD data. Smooth cases: measured NRMSE ≤ 1.2e-7 and peak ≤ 2.4e-7 of the signal's
  range, bounds 1e-6 and 2e-6 (CVode's tolerance plus MuJoCo's RK4 at 0.1 ms; margin 4 and
  more). Unequal damping: measured NRMSE ≤ 6.4e-7, peak ≤ 1.8e-5 (hull.a), bounds 3e-6 and
  1e-4: MuJoCo steps across the damper's kink. The stop impact with lift-off and the drop:
  MuJoCo's fixed step across the stop and contact switches sets the floor, as in
  test_mbd.py, whose bounds apply unchanged (measured 1.1e-4 NRMSE, 4.6e-3 peak of hull.a).
- ME against CS at 1e-10, as a fraction of the CS signal's largest magnitude: measured
  ≤ 5e-8 for the mechanical signals, bound 5e-7 (the ME tolerance 1e-8 accumulated over the
  run, margin 10). Ride outputs (running means of squares and the fourth root of the ∫aw⁴
  dose): measured ≤ 1.5e-4 of their largest value for ride.vdv, bound 1e-3.
"""

import pathlib

import numpy as np
import pytest
import station_mbd
from fmpy import simulate_fmu

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent
FMU = str(ROOT / "dist" / "TrackedStation.fmu")
REF = HERE / "reference" / "mbd"

SIGNALS = ["hull.z", "hull.a", "arm.angle", "wheel.travel", "track.force", "hsu.gasPressure"]
MECHANICAL = ["hull.z", "hull.a", "arm.angle", "track.force", "hsu.gasPressure", "energy.mechanical", "energy.dissipated", "energy.externalWork"]
RIDE = ["ride.aw", "ride.awRms", "ride.vdv", "ride.absorbedPower"]

ME_SMOOTH = {"nrmse": 1e-6, "peak": 2e-6}
ME_SWITCH = {"nrmse": 3e-6, "peak": 1e-4}
ME_TOLERANCES = {
    "bump12_stop_liftoff": {"nrmse": 1e-4, "peak": 2e-3, "nrmse hull.a": 5e-4, "peak hull.a": 2e-2},
    "drop": {"nrmse": 4e-5, "peak": 4e-4},
    "bump5_asymmetric_damping": ME_SWITCH,
    "sine_asymmetric_damping": ME_SWITCH,
    "equivalent_bump_asymmetric_damping": ME_SWITCH,
}


class EventLog:
    """Collects the FMU's messages (fmpy's logger callback)."""

    def __init__(self):
        self.messages = []

    def __call__(self, env, name, status, category, message):
        self.messages.append(message.decode() if isinstance(message, bytes) else str(message))

    def state_events(self):
        return [m for m in self.messages if "state event" in m]


def me_run(params, duration, signals, solver="CVode", step=None, rtol=1e-8, log=None):
    """fmpy's ME loop; its explicit Euler takes one step per output interval, so the Euler
    step is the output interval."""
    r = simulate_fmu(
        FMU,
        fmi_type="ModelExchange",
        solver=solver,
        step_size=step,
        stop_time=duration,
        output_interval=step or 1e-3,
        relative_tolerance=rtol,
        start_values=params,
        output=signals,
        record_events=False,
        debug_logging=log is not None,
        logger=log,
    )
    return r


def cs_run(params, duration, signals, rtol=1e-10):
    return simulate_fmu(FMU, fmi_type="CoSimulation", stop_time=duration, output_interval=1e-3, relative_tolerance=rtol, start_values=params, output=signals)


@pytest.mark.parametrize("name,params,duration", station_mbd.CASES, ids=[c[0] for c in station_mbd.CASES])
def test_model_exchange_agrees_with_the_multibody_model(fmu_path, name, params, duration):
    ref = np.loadtxt(REF / f"{name}.csv", delimiter=",", skiprows=1)
    ours = me_run(params, duration, SIGNALS)
    assert len(ours) == ref.shape[0]
    assert np.allclose(ours["time"], ref[:, 0], atol=1e-9)
    cols = {c: k for k, c in enumerate(station_mbd.COLUMNS)}
    tol = ME_TOLERANCES.get(name, ME_SMOOTH)
    checked = 0
    for signal in SIGNALS:
        r = ref[:, cols[signal]]
        if name.startswith("equivalent") and signal in ("arm.angle", "hsu.gasPressure"):
            continue  # the equivalent model has no arm and no gas
        span = np.ptp(r)
        assert span > 0
        e = ours[signal] - r
        nrmse, peak = np.sqrt(np.mean(e**2)) / span, np.abs(e).max() / span
        assert nrmse <= tol.get(f"nrmse {signal}", tol["nrmse"]), f"{name} {signal}: NRMSE {nrmse:.2e}"
        assert peak <= tol.get(f"peak {signal}", tol["peak"]), f"{name} {signal}: peak error {peak:.2e}"
        checked += 1
    assert checked == (4 if name.startswith("equivalent") else 6)


CS_CASES = [
    ("bump", {}, 4.0),
    ("sine_wheel_hop_liftoff", {"road.profile": 1, "road.wavelength": 0.365, "road.amplitude": 0.02, "road.speed": 5.0}, 1.5),
    ("random_road", {"road.profile": 3, "road.speed": 10.0, "road.start": 0.0, "road.isoClass": 5}, 3.0),
    ("stop_impact_liftoff", {"road.speed": 12.0, "road.bumpHeight": 0.3}, 2.0),
    ("drop", {"road.profile": 0, "init.hullOffset": 0.15}, 2.0),
    ("equivalent_asymmetric", {"model": 2, "hsu.dampingBump": 0.75e5, "hsu.dampingRebound": 3e5}, 4.0),
    ("hull_driven_fixed_hull", {"coupling": 2}, 3.0),
]


@pytest.mark.parametrize("name,params,duration", CS_CASES, ids=[c[0] for c in CS_CASES])
def test_model_exchange_agrees_with_co_simulation(fmu_path, name, params, duration):
    me = me_run(params, duration, MECHANICAL + RIDE)
    cs = cs_run(params, duration, MECHANICAL + RIDE)
    assert len(me) == len(cs)
    for signal in MECHANICAL + RIDE:
        scale = np.abs(cs[signal]).max()
        if scale == 0:
            assert np.abs(me[signal]).max() == 0, f"{name} {signal}"
            continue
        err = np.abs(me[signal] - cs[signal]).max() / scale
        bound = 1e-3 if signal in RIDE else 5e-7
        assert err <= bound, f"{name} {signal}: {err:.2e} of its largest value"


def test_a_lift_off_is_three_events_and_each_is_located(fmu_path):
    """Each lift-off at the wheel-hop sine is three state events: the contact force clipped
    to 0, the wheel leaving the ground, and touching it again. Their number is counted
    from the CS run's contact force, independently of the event logic."""
    params, duration = CS_CASES[1][1], CS_CASES[1][2]
    log = EventLog()
    me = me_run(params, duration, ["track.force"], log=log)
    cs = cs_run(params, duration, ["track.force"])
    airborne = cs["track.force"] == 0.0
    flights = int(np.sum(airborne[1:] & ~airborne[:-1]))
    assert flights >= 5, "the case must lift off repeatedly (15 flights measured)"
    events = log.state_events()
    assert len(events) == 3 * flights, (flights, events)
    assert sum("contact releases" in e for e in events) == flights
    assert sum("contact engages" in e for e in events) == flights
    np.testing.assert_allclose(me["track.force"], cs["track.force"], atol=1e-6 * np.abs(cs["track.force"]).max())


def test_nothing_chatters_at_rest(fmu_path):
    """At rest (no road speed) on the damper's direction switch, with unequal damping in
    both models, and in hullDriven: no state event at all in 3 s."""
    for params in [
        {"road.speed": 0.0, "hsu.dampingBump": 0.75e5, "hsu.dampingRebound": 3e5},
        {"road.speed": 0.0, "model": 2, "hsu.dampingBump": 0.75e5, "hsu.dampingRebound": 3e5},
        {"road.speed": 0.0, "coupling": 2},
    ]:
        log = EventLog()
        r = me_run(params, 3.0, ["hull.z", "arm.angle"], log=log)
        assert log.state_events() == [], params
        assert np.abs(r["hull.z"]).max() < 1e-9, params


def test_explicit_euler_converges_at_first_order(fmu_path):
    """fmpy's explicit Euler at small steps: the error against CS at 1e-10 halves with the
    step (first order). The stiff 100 Hz section of Wk (λ = −444 ± 444i s⁻¹) bounds Euler's
    step below 1/444 s; the steps here are 40 and 20 times smaller."""
    params, duration = {}, 1.5
    ref = cs_run(params, duration, ["hull.z", "ride.awRms"])
    errs = []
    for h in [5e-5, 2.5e-5]:
        r = me_run(params, duration, ["hull.z", "ride.awRms"], solver="Euler", step=h)
        every = int(round(1e-3 / h))
        errs.append(np.abs(r["hull.z"][::every] - ref["hull.z"]).max() / np.abs(ref["hull.z"]).max())
        assert np.isfinite(r["ride.awRms"]).all()
    # measured 3.1e-4 and 1.5e-4 of hull.z's peak
    assert errs[1] < 6e-4, errs
    assert 1.6 < errs[0] / errs[1] < 2.4, f"first-order convergence: {errs}"
