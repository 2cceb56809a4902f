"""Ride metrics of a sampled vertical acceleration, as the station FMU computes them for its
hull (docs/model.md §7): ISO 2631-1 frequency-weighted r.m.s. (weighting Wk), the vibration
dose value, and the absorbed power of tracked-vehicle ride. The vehicle's master applies them
at every seat.

The filters are the analog transfer functions of docs/model.md §7, simulated from rest with
the input linear between samples (`scipy.signal.lsim`).
"""

from __future__ import annotations

import math

import numpy as np

FOOT = 0.3048


def _section(b2, b1, b0, a1, a0):
    return np.array([b2, b1, b0], dtype=float), np.array([1.0, a1, a0], dtype=float)


def wk_tf():
    """ISO 2631-1:1997 Annex A's Wk (vertical, seated): the band limits, the a–v transition
    and the upward step, as (numerator, denominator) in s."""
    w = [2 * math.pi * f for f in (0.4, 100.0, 12.5, 12.5, 2.37, 3.35)]
    w1, w2, w3, w4, w5, w6 = w
    q1, q4, q5, q6 = 1 / math.sqrt(2), 0.63, 0.91, 0.91
    sections = [
        _section(1.0, 0.0, 0.0, w1 / q1, w1 * w1),  # high-pass band limit
        _section(0.0, 0.0, w2 * w2, w2 / q1, w2 * w2),  # low-pass band limit
        _section(0.0, w4 * w4 / w3, w4 * w4, w4 / q4, w4 * w4),  # a–v transition
        _section(1.0, w5 / q5, w5 * w5, w6 / q6, w6 * w6),  # upward step
    ]
    num, den = np.array([1.0]), np.array([1.0])
    for b, a in sections:
        num, den = np.polymul(num, b), np.polymul(den, a)
    return np.trim_zeros(num, "f"), den


def absorbed_power_tf():
    """The absorbed-power filter on acceleration in ft/s²: H(s) = 14.5 s (s + 44) /
    ((s + 63)(s² + 24 s + 750)), as (numerator, denominator)."""
    return np.polymul([14.5, 0.0], [1.0, 44.0]), np.polymul([1.0, 63.0], [1.0, 24.0, 750.0])


def _filtered(tf, acc, dt):
    from scipy import signal

    acc = np.asarray(acc, dtype=float)
    t = np.arange(len(acc)) * dt
    _, y, _ = signal.lsim(tf, acc, t)
    return t, np.atleast_1d(y)


def _window(t, skip, dt):
    k = int(np.searchsorted(t, skip - 0.5 * dt))
    if len(t) - k < 2:
        raise ValueError(f"skip = {skip} s leaves fewer than two samples of a {t[-1]} s signal")
    return k


def metrics(acc, dt: float, skip: float = 0.0) -> dict:
    """The ride metrics of a vertical acceleration (m/s², samples every `dt` s from rest),
    over the signal after its first `skip` seconds (the filters run from the start):
    aw_rms (m/s², ISO 2631-1 Wk-weighted r.m.s.), vdv (m/s^1.75, the fourth-power dose of
    the weighted signal) and absorbed_power (W)."""
    t, aw = _filtered(wk_tf(), acc, dt)
    _, ap = _filtered(absorbed_power_tf(), np.asarray(acc, dtype=float) / FOOT, dt)
    k = _window(t, skip, dt)
    span = t[-1] - t[k]
    return {
        "aw_rms": float(math.sqrt(np.trapezoid(aw[k:] ** 2, t[k:]) / span)),
        "vdv": float(np.trapezoid(aw[k:] ** 4, t[k:]) ** 0.25),
        "absorbed_power": float(np.trapezoid(ap[k:] ** 2, t[k:]) / span),
    }
