//! Road excitation: the height of the ground plate under the wheel (docs/model.md §12).
//!
//! For the built-in profiles the distance travelled past the profile's start is
//! `s = v·t + road.offset − road.start`, and `z_r = 0` while s < 0.
//! - sine: `z_r = a·sin(2π·s/λ)`
//! - bump: `z_r = ½·h·(1 − cos(2π·s/b))` for s ≤ b, then 0
//! - halfRound (docs/model.md §12): a half-round of radius h, `z_r = √(h² − (s − h)²)` for 0 ≤ s ≤ 2h
//!
//! The rate is `ż_r = v·dz_r/ds`, exact.
//!
//! The wheel's envelope (docs/model.md §12, `wheel.envelope`; always for halfRound): the road wheel is
//! a disc of radius R, which meets a short obstacle ahead of or behind its centre, not
//! below it. The height the contact sees is then the envelope
//! `z_e(x) = max_{|u − x| ≤ R} [z_r(u) + √(R² − (u − x)²)] − R`: the lowest wheel-centre
//! height, less R, that keeps the disc above the profile. Its slope, by the envelope
//! theorem, is `dz_e/dx = (u* − x)/√(R² − (u* − x)²)` at the maximising u*. Over the
//! half-round the disc rolls on a circle of radius R + h about the obstacle's centre, in
//! closed form: `z_e = √((R + h)² − (x − h)²) − R` while that is > 0, which starts
//! `√(h² + 2·R·h)` before the obstacle's centre, ahead of its leading edge. For the other
//! profiles the maximum is found numerically (`ENVELOPE_SAMPLES` samples of the window,
//! then a golden-section search about the best). Still simplified: the track's own
//! bridging between road wheels, its tension and its pads are not modelled; the disc is
//! rigid, and the contact's stiffness acts along the vertical.
//!
//! The `input` profile is not gated by `s`: it is the importer's signal, `road.zIn`,
//! extended linearly with the derivative given by fmi2SetRealInputDerivatives when set.

use super::params::RoadProfile;
use super::random_road::FEATURE_LENGTH;
use super::terrain::Ground;
use crate::math;
use std::f64::consts::PI;

/// The longest step the integrator takes anywhere (s).
pub const MAX_STEP: f64 = 0.5;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Road {
    pub profile: RoadProfile,
    pub speed: f64,
    pub start: f64,
    pub offset: f64,
    pub amplitude: f64,
    pub wavelength: f64,
    pub bump_height: f64,
    pub bump_length: f64,
    /// R, for the envelope
    pub wheel_radius: f64,
    /// the contact sees the wheel's envelope of the profile
    pub envelope: bool,
}

/// Samples of the window |u − x| ≤ R before the golden-section search of the envelope.
pub const ENVELOPE_SAMPLES: usize = 48;

/// The importer's road signal (profile `input`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RoadInput {
    /// `road.zIn` (m)
    pub z: f64,
    /// `road.dzIn` (m/s)
    pub dz: f64,
    /// first derivative of `road.zIn` from fmi2SetRealInputDerivatives, when set
    pub derivative: Option<f64>,
    /// time at which `z` and `derivative` were given (s)
    pub since: f64,
}

impl Road {
    /// Ground height and its rate at time t (m, m/s): the profile's, or its envelope's.
    /// `random` is the ground of the random or the measured profile, present for those.
    #[inline]
    pub fn at(&self, t: f64, input: &RoadInput, random: Option<&Ground>) -> (f64, f64) {
        if self.profile == RoadProfile::Input {
            return match input.derivative {
                Some(d) => (input.z + d * (t - input.since), d),
                None => (input.z, input.dz),
            };
        }
        let s = self.distance(t);
        let (z, slope) = if !self.envelope {
            self.profile_at(s, random)
        } else if self.profile == RoadProfile::HalfRound {
            self.half_round_envelope(s)
        } else {
            self.envelope_at(s, random)
        };
        (z, self.speed * slope)
    }

    /// The rate at which the height given by `at` moves (m/s), for the rate `rate` it gave:
    /// that rate, except for the `input` profile without a derivative, whose height is held
    /// over the step while `road.dzIn` acts in the contact's damping only.
    #[inline]
    pub fn height_rate(&self, input: &RoadInput, rate: f64) -> f64 {
        if self.profile == RoadProfile::Input && input.derivative.is_none() {
            0.0
        } else {
            rate
        }
    }

    /// The profile's height and slope dz/ds at distance s.
    #[inline]
    pub fn profile_at(&self, s: f64, random: Option<&Ground>) -> (f64, f64) {
        if s < 0.0 {
            return (0.0, 0.0);
        }
        match self.profile {
            RoadProfile::Input => (0.0, 0.0),
            RoadProfile::Sine => {
                let k = 2.0 * PI / self.wavelength;
                let (sn, cs) = math::sin_cos(k * s);
                (self.amplitude * sn, self.amplitude * k * cs)
            }
            RoadProfile::Bump => {
                if s > self.bump_length {
                    return (0.0, 0.0);
                }
                let k = 2.0 * PI / self.bump_length;
                let (sn, cs) = math::sin_cos(k * s);
                (0.5 * self.bump_height * (1.0 - cs), 0.5 * self.bump_height * k * sn)
            }
            RoadProfile::Random | RoadProfile::Measured => random.map_or_else(|| (f64::NAN, f64::NAN), |r| r.at(s)),
            RoadProfile::HalfRound => {
                let h = self.bump_height;
                let d = s - h;
                if s > 2.0 * h {
                    return (0.0, 0.0);
                }
                let z = (h * h - d * d).max(0.0).sqrt();
                (z, if z > 0.0 { -d / z } else { 0.0 })
            }
        }
    }

    /// The half-round's envelope in closed form: the wheel centre on a circle of radius
    /// R + h about the obstacle's centre (h, 0), wherever that is above R.
    #[inline]
    pub fn half_round_envelope(&self, s: f64) -> (f64, f64) {
        let (h, r) = (self.bump_height, self.wheel_radius);
        let d = s - h;
        let c2 = (r + h) * (r + h) - d * d;
        if c2 <= r * r {
            return (0.0, 0.0);
        }
        let c = c2.sqrt();
        (c - r, -d / c)
    }

    /// The envelope of any profile, numerically: the best of the window's samples, then a
    /// golden-section search between its neighbours.
    pub fn envelope_at(&self, s: f64, random: Option<&Ground>) -> (f64, f64) {
        let r = self.wheel_radius;
        let f = |u: f64| {
            let d = u - s;
            self.profile_at(u, random).0 + (r * r - d * d).max(0.0).sqrt()
        };
        let step = 2.0 * r / ENVELOPE_SAMPLES as f64;
        let (mut best, mut best_f) = (s, f(s));
        for k in 0..=ENVELOPE_SAMPLES {
            let u = s - r + k as f64 * step;
            let v = f(u);
            if v > best_f {
                (best, best_f) = (u, v);
            }
        }
        // golden section on [best − step, best + step] ∩ the window
        let (mut a, mut b) = ((best - step).max(s - r), (best + step).min(s + r));
        let g = 0.5 * (5f64.sqrt() - 1.0);
        let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
        let (mut f1, mut f2) = (f(x1), f(x2));
        for _ in 0..48 {
            if f1 < f2 {
                a = x1;
                (x1, f1) = (x2, f2);
                x2 = a + g * (b - a);
                f2 = f(x2);
            } else {
                b = x2;
                (x2, f2) = (x1, f1);
                x1 = b - g * (b - a);
                f1 = f(x1);
            }
        }
        let (u, fu) = if f1 > f2 { (x1, f1) } else { (x2, f2) };
        let (u, fu) = if fu > best_f { (u, fu) } else { (best, best_f) };
        let d = (u - s).clamp(-r * (1.0 - 1e-12), r * (1.0 - 1e-12));
        (fu - r, d / (r * r - d * d).sqrt())
    }

    /// s = v·t + offset − start (m)
    #[inline]
    pub fn distance(&self, t: f64) -> f64 {
        self.speed * t + self.offset - self.start
    }

    /// The integrator's step cap from time t on, and the next breakpoint (where the profile
    /// starts, or a bump ends), on which the integrator lands: no feature of the road can
    /// fall between two stages. Flat stretches (before the start, after a bump) and the
    /// input profile only have the general cap `MAX_STEP`.
    pub fn segment(&self, t: f64) -> (f64, f64) {
        if self.profile == RoadProfile::Input || !(self.speed > 0.0) {
            return (MAX_STEP, f64::INFINITY);
        }
        // a time within rounding of a breakpoint counts as past it (it may have been
        // reached as a communication point computed differently)
        let before = |tb: f64| t < tb - 64.0 * f64::EPSILON * tb.abs().max(1.0);
        let (s_begin, s_end) = self.extent();
        let time = |s: f64| (s + self.start - self.offset) / self.speed;
        let t_start = time(s_begin);
        if before(t_start) {
            return (MAX_STEP, t_start);
        }
        if s_end.is_finite() {
            let t_end = time(s_end);
            if before(t_end) {
                (self.feature_time().min(MAX_STEP), t_end)
            } else {
                (MAX_STEP, f64::INFINITY)
            }
        } else {
            (self.feature_time().min(MAX_STEP), f64::INFINITY)
        }
    }

    /// Whether t is one of the profile's breakpoints (within the rounding `segment` allows),
    /// where the excitation's derivatives jump.
    pub fn at_breakpoint(&self, t: f64) -> bool {
        if self.profile == RoadProfile::Input || !(self.speed > 0.0) {
            return false;
        }
        let near = |tb: f64| tb.is_finite() && (t - tb).abs() <= 64.0 * f64::EPSILON * tb.abs().max(1.0);
        let (s_begin, s_end) = self.extent();
        let time = |s: f64| (s + self.start - self.offset) / self.speed;
        near(time(s_begin)) || near(time(s_end))
    }

    /// Where the height the contact sees can differ from 0: from s_begin to s_end (m, past
    /// the profile's start); the envelope reaches R ahead of the profile and past its end
    /// (the half-round's exactly √(h² + 2·R·h) about its centre).
    pub fn extent(&self) -> (f64, f64) {
        let r = if self.envelope { self.wheel_radius } else { 0.0 };
        match self.profile {
            RoadProfile::HalfRound => {
                let h = self.bump_height;
                let half = (h * h + 2.0 * self.wheel_radius * h).sqrt();
                (h - half, h + half)
            }
            RoadProfile::Bump => (-r, self.bump_length + r),
            _ => (-r, f64::INFINITY),
        }
    }

    /// The shortest time over which the profile changes shape (s), used to bound the
    /// integrator's step so that no feature of the road can fall between two stages.
    pub fn feature_time(&self) -> f64 {
        let length = match self.profile {
            RoadProfile::Sine => self.wavelength / 4.0,
            RoadProfile::Bump => self.bump_length / 4.0,
            RoadProfile::Random | RoadProfile::Measured => FEATURE_LENGTH,
            RoadProfile::HalfRound => self.bump_height / 2.0,
            RoadProfile::Input => return f64::INFINITY,
        };
        if self.speed > 0.0 {
            length / self.speed
        } else {
            f64::INFINITY
        }
    }
}

// FMU states
fmu_common::persist_fields!(RoadInput { z, dz, derivative, since });

#[cfg(test)]
mod tests {
    use super::*;

    fn road(profile: RoadProfile) -> Road {
        Road { profile, speed: 5.0, start: 2.0, offset: 0.0, amplitude: 0.05, wavelength: 5.0, bump_height: 0.1, bump_length: 1.0, wheel_radius: 0.35, envelope: false }
    }

    #[test]
    fn bump_shape_and_rate() {
        let r = road(RoadProfile::Bump);
        let i = RoadInput::default();
        assert_eq!(r.at(0.39, &i, None), (0.0, 0.0));
        // crest at s = 0.5 m, t = 0.5 s
        let (z, dz) = r.at(0.5, &i, None);
        assert!((z - 0.1).abs() < 1e-15 && dz.abs() < 1e-12);
        assert_eq!(r.at(0.61, &i, None), (0.0, 0.0));
        let h = 1e-7;
        for t in [0.42, 0.47, 0.55, 0.58] {
            let fd = (r.at(t + h, &i, None).0 - r.at(t - h, &i, None).0) / (2.0 * h);
            assert!((fd - r.at(t, &i, None).1).abs() < 1e-6);
        }
    }

    #[test]
    fn sine_rate_is_the_exact_derivative() {
        let r = road(RoadProfile::Sine);
        let i = RoadInput::default();
        let h = 1e-7;
        for t in [0.5, 0.77, 1.3] {
            let fd = (r.at(t + h, &i, None).0 - r.at(t - h, &i, None).0) / (2.0 * h);
            assert!((fd - r.at(t, &i, None).1).abs() < 1e-6);
        }
    }

    #[test]
    fn segments_land_on_the_bump_and_free_the_step_after_it() {
        let r = road(RoadProfile::Bump);
        assert_eq!(r.segment(0.0), (MAX_STEP, 0.4));
        assert_eq!(r.segment(0.4), (0.05, 0.6));
        assert_eq!(r.segment(0.61), (MAX_STEP, f64::INFINITY));
        assert_eq!(r.segment(0.6), (MAX_STEP, f64::INFINITY), "within rounding of the breakpoint");
        assert_eq!(road(RoadProfile::Input).segment(0.0), (MAX_STEP, f64::INFINITY));
        assert_eq!(road(RoadProfile::Sine).segment(1.0), (0.25, f64::INFINITY));
    }

    #[test]
    fn input_uses_its_derivative_when_given() {
        let r = road(RoadProfile::Input);
        let mut i = RoadInput { z: 0.1, dz: 0.3, derivative: None, since: 1.0 };
        assert_eq!(r.at(1.5, &i, None), (0.1, 0.3));
        i.derivative = Some(2.0);
        assert_eq!(r.at(1.5, &i, None), (1.1, 2.0));
    }

    /// The half-round's envelope against its closed form written here from the geometry of
    /// two touching circles, and the numerical envelope against the same closed form.
    #[test]
    fn the_half_round_envelope_is_the_rolling_circle() {
        let mut r = road(RoadProfile::HalfRound);
        r.envelope = true;
        let (h, big_r): (f64, f64) = (0.1, 0.35);
        let reach = (h * h + 2.0 * big_r * h).sqrt();
        assert!((r.extent().0 - (h - reach)).abs() < 1e-15 && (r.extent().1 - (h + reach)).abs() < 1e-15);
        for k in 0..=200 {
            let s = -0.4 + k as f64 * 0.005;
            let (z, slope) = r.half_round_envelope(s);
            // the centre at (s, R + z) is R + h from the obstacle's centre (h, 0), or on the flat
            let expected = if (s - h).abs() < reach { ((big_r + h).powi(2) - (s - h).powi(2)).sqrt() - big_r } else { 0.0 };
            assert!((z - expected).abs() < 1e-12, "s = {s}: {z} against {expected}");
            // the numerical envelope of the raw profile finds the same maximum
            let (zn, slope_n) = r.envelope_at(s, None);
            assert!((zn - z).abs() < 1e-9, "s = {s}: numerical {zn} against {z}");
            assert!((slope_n - slope).abs() < 1e-5 * slope.abs().max(1.0), "s = {s}: slope {slope_n} against {slope}");
        }
        // at the obstacle's centre the wheel stands h higher; it touches down √(h²+2Rh) ahead
        assert!((r.half_round_envelope(h).0 - h).abs() < 1e-15);
        assert!(h - reach < 0.0, "the wheel meets the obstacle before its centre reaches the leading edge");
    }

    /// `at` meets each profile the way its flags say: the half-round through its closed-form
    /// envelope, another profile with `envelope` through the numerical one, and without it
    /// the raw profile (heights and rates at the same distance).
    #[test]
    fn at_dispatches_to_the_envelope_the_flags_ask_for() {
        let i = RoadInput::default();
        let mut half = road(RoadProfile::HalfRound);
        half.envelope = true;
        let mut bump = road(RoadProfile::Bump);
        bump.envelope = true;
        let raw = road(RoadProfile::Bump);
        for k in 0..40 {
            let t = 0.25 + k as f64 * 0.01;
            // heights, and rates as slope × speed
            let in_time = |(z, slope): (f64, f64)| (z, slope * 5.0);
            assert_eq!(half.at(t, &i, None), in_time(half.half_round_envelope(half.distance(t))));
            assert_eq!(bump.at(t, &i, None), in_time(bump.envelope_at(bump.distance(t), None)));
            assert_eq!(raw.at(t, &i, None), in_time(raw.profile_at(raw.distance(t), None)));
        }
        // the envelope differs from the raw bump where the wheel bridges it
        let t = 0.5 - 0.25 / 5.0;
        assert!(bump.at(t, &i, None).0 > raw.at(t, &i, None).0 + 1e-3);
    }

    /// `extent` bounds where the road is not flat: every distance at which the height (the
    /// envelope's, which the wheel meets up to R early and leaves up to R late, or the raw
    /// bump's) is not zero lies inside it, for a gentle and a steep bump.
    #[test]
    fn the_extent_holds_every_height_that_is_not_flat() {
        for (envelope, length) in [(true, 1.0), (true, 0.2), (false, 1.0)] {
            let mut r = road(RoadProfile::Bump);
            r.envelope = envelope;
            r.bump_length = length;
            let (a, b) = r.extent();
            let z = |s: f64| if envelope { r.envelope_at(s, None).0 } else { r.profile_at(s, None).0 };
            let mut seen = 0;
            for k in 0..=3000 {
                let s = -1.0 + k as f64 * 1e-3;
                if z(s) != 0.0 {
                    assert!(a <= s && s <= b, "envelope {envelope}, L = {length}: z({s}) = {} outside [{a}, {b}]", z(s));
                    seen += 1;
                }
            }
            assert!(seen > 100);
        }
    }

    /// On a profile that is flat within ±R the envelope is the profile; the envelope is never
    /// below the profile, and its rate is the exact derivative.
    #[test]
    fn the_envelope_bounds_the_profile_and_its_rate_is_its_derivative() {
        let mut r = road(RoadProfile::Bump);
        r.envelope = true;
        assert_eq!(r.envelope_at(-1.0, None), (0.0, 0.0));
        let i = RoadInput::default();
        let dt = 1e-6;
        for k in 0..60 {
            let s = -0.4 + k as f64 * 0.03;
            let (ze, _) = r.envelope_at(s, None);
            assert!(ze >= r.profile_at(s, None).0 - 1e-12, "s = {s}");
            let t = (s + r.start) / r.speed;
            let fd = (r.at(t + dt, &i, None).0 - r.at(t - dt, &i, None).0) / (2.0 * dt);
            assert!((fd - r.at(t, &i, None).1).abs() < 1e-4 * fd.abs().max(1e-2), "s = {s}: {fd} against {}", r.at(t, &i, None).1);
        }
        // a long sine (wavelength ≫ R, curvature below 1/R) is touched below the centre only
        // approximately: the envelope lies within R·(1 − cos) of the profile
        let mut sine = road(RoadProfile::Sine);
        sine.envelope = true;
        sine.wavelength = 50.0;
        let (ze, zp) = (sine.envelope_at(12.5, None).0, sine.profile_at(12.5, None).0);
        assert!((ze - zp).abs() < 1e-5, "{ze} {zp}");
    }
}
