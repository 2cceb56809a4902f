"""Two tracks: the random road's right track against the isotropic-surface coherence of
docs/model.md §12, and the vehicle in roll (docs/vehicle.md, "Roll")."""

import numpy as np
import pytest
from scipy import signal, special

from trackedstation import Station

SPACING = 2.9  # m


def _profiles(seed, spacing, length=2000.0, speed=20.0, h=0.005):
    """The left and right tracks' road.z of one seed, every speed·h = 0.1 m, from the FMU."""
    out = []
    for track in (1, 2):
        params = {"coupling": 2, "road.profile": 3, "road.isoClass": 4, "road.seed": seed, "road.track": track, "road.trackSpacing": spacing, "road.start": 0.0, "road.speed": speed}
        with Station(params=params) as s:
            out.append(s.run(["road.z"], length / speed, h)[:, 1])
    return out


def test_without_spacing_both_tracks_are_one_profile(fmu_path):
    left, right = _profiles(5, 0.0, length=200.0)
    assert np.array_equal(left, right)


def test_the_tracks_coherence_is_the_isotropic_surfaces(fmu_path):
    """The coherence of the two tracks B = 2.9 m apart, estimated from 40 roads (Welch's
    cross- and auto-spectra summed over bands of wavenumber, 2 km each), against the closed
    form for an isotropic surface with the ISO 8608 slope (Kamash & Robson 1978),
    γ(n) = 2πnB·K₁(2πnB), averaged over each band's harmonics with their weights a_i² ∝ n⁻².
    The estimate is a statistic: over N harmonics its standard deviation is
    √((1 − γ²)/2N), and each band must lie within four of them (measured: within 0.02 of
    0.50, 0.24, 0.11, 0.04 in the first four bands)."""
    bands = np.array([0.05, 0.1, 0.15, 0.2, 0.3, 0.5, 1.0, 2.0])
    seeds = range(1, 41)
    dx = 0.1
    sums = np.zeros((len(bands) - 1, 3))
    for seed in seeds:
        left, right = (p[int(2.0 / dx) :] for p in _profiles(seed, SPACING))  # past the 1 m fade-in
        f, pll = signal.welch(left, fs=1 / dx, nperseg=4096)
        _, prr = signal.welch(right, fs=1 / dx, nperseg=4096)
        _, plr = signal.csd(left, right, fs=1 / dx, nperseg=4096)
        for k in range(len(bands) - 1):
            m = (f >= bands[k]) & (f < bands[k + 1])
            sums[k] += [plr[m].real.sum(), pll[m].sum(), prr[m].sum()]
    # the road's harmonics (docs/model.md §12)
    dn = (5.0 - 0.05) / 500
    n = 0.05 + (np.arange(500) + 0.5) * dn
    x = 2 * np.pi * n * SPACING
    gamma = x * special.k1(x)
    for k in range(len(bands) - 1):
        m = (n >= bands[k]) & (n < bands[k + 1])
        expected = (gamma[m] / n[m] ** 2).sum() / (1 / n[m] ** 2).sum()
        estimate = sums[k, 0] / np.sqrt(sums[k, 1] * sums[k, 2])
        sigma = np.sqrt((1 - expected**2) / (2 * m.sum() * len(seeds)))
        assert abs(estimate - expected) < 4 * sigma, (bands[k], estimate, expected, sigma)
    # and the closed form's shape itself: nearly one at long wavelengths, gone by nB = 1
    assert gamma[0] > 0.6 and gamma[n * SPACING > 1.0].max() < 0.01


# ---- the vehicle in roll -------------------------------------------------------------------

from trackedstation.vehicle import CASES, Vehicle, simulate, two_tracks  # noqa: E402


@pytest.mark.parametrize("road", ["bump", "random"])
def test_equal_tracks_with_roll_locked_are_the_pitch_plane_vehicle_bit_for_bit(fmu_path, road):
    """The same road under both tracks, roll locked: the pitch-plane vehicle's every bit.
    With roll free the vehicle is symmetric and does not roll (to rounding)."""
    _, params, speed, _ = CASES[road]
    plane = simulate(Vehicle(), params, speed, 0.8, 2e-3)
    locked = simulate(Vehicle(), (params, params), speed, 0.8, 2e-3, lock_roll=True)
    for a, b in zip(plane, locked, strict=True):
        for key in ("z", "phi", "acc_z", "acc_phi", "driver_acc"):
            assert a[key] == b[key], (key, a["t"])
        assert np.array_equal(a["loads"], b["loads"]) and np.array_equal(a["stations"], b["stations"])
    free = simulate(Vehicle(), (params, params), speed, 0.8, 2e-3, lock_roll=False)
    assert max(abs(r["theta"]) for r in free) < 1e-12
    assert max(abs(a["z"] - b["z"]) for a, b in zip(plane, free, strict=True)) < 1e-12


def test_the_roll_mode_is_the_linearised_vehicles(fmu_path):
    """A 5 mm bump under the left track only sets the hull rolling; after the last wheel has
    passed it, the roll is a free damped oscillation. Its frequency and damping, fitted, are
    the closed form's of the linearised vehicle: the roll equation
    I_eff·λ² + Σ y_i²·k_s(λ) = 0 with every station's suspension (equiv.stiffness,
    equiv.dampingBump: at the wheel) in series with the track (track.stiffness),
    k_s(λ) = (k_eq + λ c_eq)·k_t / (k_eq + λ c_eq + k_t), and I_eff = I − Σ y_i²·hull.forceSlope
    (the arms' and wheels' inertia the hull carries). The wheels' own mass is left out: their
    mode lies near 10 Hz, ten times higher. Measured: 0.9764 Hz and ζ = 0.3360 fitted
    against 0.9765 Hz and ζ = 0.3359."""
    from scipy.optimize import curve_fit

    v = Vehicle()
    left = {"road.profile": 2, "road.start": 4.0, "road.bumpHeight": 0.005}
    right = {"road.profile": 2, "road.start": 1e6}
    rows = simulate(v, (left, right), 8.0, 5.0, 1e-3)
    t = np.array([r["t"] for r in rows])
    theta = np.array([r["theta"] for r in rows])
    assert np.abs(theta).max() > 1e-4, "the bump under one track rolls the hull"
    after = t > 1.2  # the rear wheel has left the 1 m bump at 0.86 s
    model = lambda s, a, sigma, w, phase, c: a * np.exp(-sigma * s) * np.cos(w * s + phase) + c  # noqa: E731
    (a, sigma, w, phase, c), _ = curve_fit(model, t[after] - 1.2, theta[after], p0=[theta[after].max(), 1.0, 6.0, 0.0, 0.0], maxfev=20000)
    residual = np.abs(model(t[after] - 1.2, a, sigma, w, phase, c) - theta[after]).max() / np.abs(theta[after]).max()
    assert residual < 1e-3, residual
    with Station(params={"coupling": 2}) as s:
        k_eq, c_eq, k_t, slope = s.get(["equiv.stiffness", "equiv.dampingBump", "track.stiffness", "hull.forceSlope"])
    y = 0.5 * v.track_spacing
    n = 2 * v.stations_per_side
    inertia = v.roll_inertia - n * y * y * slope
    roots = np.roots([inertia * c_eq, inertia * (k_eq + k_t), n * y * y * c_eq * k_t, n * y * y * k_eq * k_t])
    (mode,) = [r for r in roots if r.imag > 1e-6]
    assert w == pytest.approx(mode.imag, rel=5e-3), (w / 2 / np.pi, mode.imag / 2 / np.pi)
    assert sigma == pytest.approx(-mode.real, rel=2e-2), (sigma, -mode.real)


def test_the_energy_audit_closes_with_roll_on_two_random_tracks(fmu_path):
    """Hull bounce, pitch and roll energy + the stations' mechanical energy + dissipated work −
    the road's work − the stations' pitch moments' work, on the two coherent tracks of a
    class D road: within 1e-5 of the energy exchanged, as in the pitch plane; and it rolls."""
    _, params, speed, _ = CASES["random"]
    rows = simulate(Vehicle(), two_tracks(params, Vehicle()), speed, 2.0, 1e-3)
    assert max(abs(r["theta"]) for r in rows) > 1e-3
    assert max(abs(r["energy"]) for r in rows) < 1e-5 * rows[-1]["exchanged"]


@pytest.mark.parametrize("engine", ["libcosim", "omsimulator"])
def test_the_ssp_rolls_as_the_master_does(built, tmp_path, engine):
    """The vehicle's SSP on the two lines of a class D road: TrackedHull rolls (tracks.spacing
    > 0, the first half of the stations on the left) and its bounce, pitch and roll are the
    fmpy master's at the same 5 ms step within the couplings' difference. Measured against
    the master's peaks: libcosim 1.6e-4, 1.0e-4 and 1.9e-4; OMSimulator 1.5e-5, 3.7e-5 and
    1.1e-5."""
    from trackedstation import engines
    from trackedstation import ssp as sspgen

    if engine == "omsimulator" and engines.omsimulator_command() is None:
        pytest.skip("OMSimulator is not installed here: bash scripts/build_omsimulator.sh builds it")
    _, params, speed, t_end = CASES["random"]
    path = sspgen.build(tmp_path / "two.ssp", road="random", tracks="two")
    run = engines.libcosim(path, 5e-3, t_end) if engine == "libcosim" else engines.omsimulator(path, t_end, workdir=tmp_path)
    assert not run.failed, run.failed
    rows = simulate(Vehicle(), two_tracks(params, Vehicle()), speed, t_end, 5e-3)
    for name, key in (("z", "z"), ("pitch", "phi"), ("roll", "theta")):
        ref = np.array([r[key] for r in rows])
        assert np.abs(getattr(run, name) - ref).max() < 1e-3 * np.abs(ref).max(), name
    assert np.abs(run.roll).max() > 5e-3
