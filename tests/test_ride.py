"""Random roads and ride outputs.

References: the ISO 8608 PSD integral (closed form), the ISO 2631-1 Wk transfer function and
its Table 3, scipy.signal applied to the FMU's hull.a output (an independent filter
implementation written here from the formulas of docs/model.md §7), and |H(j2πf)|² of the
absorbed-power filter.
"""

import numpy as np
import pytest
from scipy import signal

from trackedstation import Station

FT = 0.3048


def wk_sections():
    """(num, den) of the four Wk factors of ISO 2631-1 Annex A, as polynomials in s."""
    w = lambda f: 2 * np.pi * f  # noqa: E731
    w1, w2, w3, w4, w5, w6 = w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35)
    q1, q4, q5, q6 = 1 / np.sqrt(2), 0.63, 0.91, 0.91
    return [
        ([1, 0, 0], [1, w1 / q1, w1**2]),
        ([w2**2], [1, w2 / q1, w2**2]),
        ([1 / w3, 1], [1 / w4**2, 1 / (q4 * w4), 1]),
        (np.array([1 / w5**2, 1 / (q5 * w5), 1]) * (w5 / w6) ** 2, [1 / w6**2, 1 / (q6 * w6), 1]),
    ]


def wk_tf():
    num, den = np.array([1.0]), np.array([1.0])
    for n, d in wk_sections():
        num, den = np.polymul(num, n), np.polymul(den, d)
    return num, den


def absorbed_power_tf():
    return np.polymul([14.5, 0], [1, 44]), np.polymul([1, 63], [1, 24, 750])


def magnitude(tf, f):
    num, den = tf
    s = 2j * np.pi * f
    return abs(np.polyval(num, s) / np.polyval(den, s))


def fit_amplitude(t, x, f):
    basis = np.column_stack([np.sin(2 * np.pi * f * t), np.cos(2 * np.pi * f * t), np.ones_like(t)])
    coef, *_ = np.linalg.lstsq(basis, x, rcond=None)
    return np.hypot(coef[0], coef[1])


# ---- the random road -----------------------------------------------------------------------

# The wheel is made insensitive to the road (a track stiffness of 1 N/m: the road's metres
# change the contact force by newtons), so that the profile can be sampled fast and far
# through the FMU's road.z output without the station's dynamics mattering.
SAMPLER = {"road.profile": 3, "track.stiffness": 1.0, "track.damping": 0.0, "road.speed": 50.0, "road.start": 0.0}


def sample_road(fmu_path, iso_class, seed, distance=2000.0, dx=0.05):
    s = Station(fmu_path, params={**SAMPLER, "road.isoClass": iso_class, "road.seed": seed})
    h = dx / SAMPLER["road.speed"]
    rows = s.run(["road.z", "road.dz"], distance / SAMPLER["road.speed"], h)
    s.close()
    x = rows[:, 0] * SAMPLER["road.speed"]
    keep = x >= 1.0  # past the 1 m fade-in
    return x[keep], rows[keep, 1], rows[keep, 2]


@pytest.mark.parametrize("iso_class", range(1, 9))
def test_random_road_rms_matches_the_iso_8608_integral(fmu_path, iso_class):
    """σ² = ∫ G_d(n) dn over 0.05…5 cycles/m = G_d(n0)·n0²·(1/0.05 − 1/5)."""
    _, z, _ = sample_road(fmu_path, iso_class, seed=iso_class)
    g0 = 16e-6 * 4 ** (iso_class - 1)
    expected = np.sqrt(g0 * 0.1**2 * (1 / 0.05 - 1 / 5))
    assert np.sqrt(np.mean(z**2)) == pytest.approx(expected, rel=0.03)


def test_random_road_psd_slope_is_minus_two(fmu_path):
    x, z, _ = sample_road(fmu_path, 4, seed=3, distance=4000.0)
    dx = x[1] - x[0]
    n, psd = signal.welch(z, fs=1 / dx, nperseg=4096)
    band = (n >= 0.1) & (n <= 4.0)
    slope = np.polyfit(np.log(n[band]), np.log(psd[band]), 1)[0]
    assert slope == pytest.approx(-2.0, abs=0.1)
    # and the level: G_d(n0) of class D within the Welch estimate's scatter
    g_at_n0 = np.exp(np.polyval(np.polyfit(np.log(n[band]), np.log(psd[band]), 1), np.log(0.1)))
    assert g_at_n0 == pytest.approx(16e-6 * 4**3, rel=0.25)


def test_random_road_rate_is_the_derivative(fmu_path):
    x, z, dz = sample_road(fmu_path, 5, seed=11, distance=200.0, dx=0.005)
    v = SAMPLER["road.speed"]
    fd = np.gradient(z, x) * v
    assert np.abs(fd - dz)[5:-5].max() < 2e-3 * np.abs(dz).max()


def test_same_seed_repeats_and_another_seed_changes_the_road(fmu_path):
    _, a, _ = sample_road(fmu_path, 4, seed=42, distance=100.0)
    _, b, _ = sample_road(fmu_path, 4, seed=42, distance=100.0)
    _, c, _ = sample_road(fmu_path, 4, seed=43, distance=100.0)
    assert np.array_equal(a, b)
    assert np.abs(a - c).max() > 0.01
    assert abs(np.corrcoef(a, c)[0, 1]) < 0.5


# ---- ride outputs --------------------------------------------------------------------------

ISO_TABLE_3 = {0.5: 0.418, 1.0: 0.482, 2.0: 0.531, 4.0: 0.967, 8.0: 1.036, 16.0: 0.768}


def drive_hull(fmu_path, freq, amplitude, duration, h=1e-3, outputs=("ride.aw",)):
    """hullDriven, hull.aIn = A·sin(2πft) with consistent hull.zIn and hull.vIn."""
    s = Station(fmu_path, params={"coupling": 2, "road.profile": 0})
    vr = [s.vr[n] for n in ("hull.zIn", "hull.vIn", "hull.aIn")]
    w = 2 * np.pi * freq
    rows = []
    n = int(round(duration / h))
    for k in range(n):
        t = k * h
        a = amplitude * np.sin(w * t)
        s.fmu.setReal(vr, [-amplitude / w**2 * np.sin(w * t), -amplitude / w * np.cos(w * t), a])
        s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        rows.append([(k + 1) * h, *s.get(list(outputs))])
    s.close()
    return np.array(rows)


@pytest.mark.parametrize("freq", sorted(ISO_TABLE_3))
def test_wk_magnitude_matches_the_transfer_function_and_the_iso_table(fmu_path, freq):
    settle, cycles = 6.0, 8
    duration = settle + cycles / freq
    r = drive_hull(fmu_path, freq, 1.0, duration)
    keep = r[:, 0] > settle
    gain = fit_amplitude(r[keep, 0], r[keep, 1], freq)
    # the hull acceleration is held over each 1 ms step: its fundamental is sinc(f·h) smaller
    gain /= np.sinc(freq * 1e-3)
    assert gain == pytest.approx(magnitude(wk_tf(), freq), rel=0.01)
    # ISO 2631-1 Table 3 gives Wk to three digits at the nominal band frequencies; the
    # transfer function agrees within one unit of the last digit (16 Hz: 768.7 against 768)
    assert abs(gain - ISO_TABLE_3[freq]) <= 1.0e-3 + 0.01 * ISO_TABLE_3[freq]
    assert abs(magnitude(wk_tf(), freq) - ISO_TABLE_3[freq]) <= 1.0e-3


def test_aw_rms_and_vdv_match_scipy_on_the_hull_acceleration(fmu_path):
    h = 5e-4
    s = Station(fmu_path, params={"road.profile": 3, "road.isoClass": 4, "road.speed": 10.0, "road.start": 0.0})
    rows = s.run(["hull.a", "ride.awRms", "ride.vdv", "ride.aw"], 20.0, h)
    s.close()
    t, a = rows[:, 0], rows[:, 1]
    _, aw, _ = signal.lsim(wk_tf(), a, t)
    rms = np.sqrt(np.trapezoid(aw**2, t) / t[-1])
    vdv = np.trapezoid(aw**4, t) ** 0.25
    assert rows[-1, 2] == pytest.approx(rms, rel=0.01)
    assert rows[-1, 3] == pytest.approx(vdv, rel=0.01)
    assert rms > 0.1, "a class D road at 10 m/s shakes the hull"


@pytest.mark.parametrize("freq", [1.0, 4.36, 10.0])
def test_absorbed_power_of_a_unit_rms_sine(fmu_path, freq):
    """1 m/s² r.m.s. of hull acceleration: P = |H(j2πf)|²·(1 m/s² in ft/s²)²."""
    r = drive_hull(fmu_path, freq, np.sqrt(2.0), 20.0, outputs=("ride.absorbedPower",))
    t, p = r[:, 0], r[:, 1]
    i1 = np.searchsorted(t, 10.0)
    window = (p[-1] * t[-1] - p[i1] * t[i1]) / (t[-1] - t[i1])
    expected = magnitude(absorbed_power_tf(), freq) ** 2 / FT**2
    expected *= np.sinc(freq * 1e-3) ** 2
    assert window == pytest.approx(expected, rel=0.01)
