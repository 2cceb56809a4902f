//! Road excitation: the height of the ground plate under the wheel (SPEC §7).
//!
//! For the built-in profiles the distance travelled past the profile's start is
//! `s = v·t + road.offset − road.start`, and `z_r = 0` while s < 0.
//! - sine: `z_r = a·sin(2π·s/λ)`
//! - bump: `z_r = ½·h·(1 − cos(2π·s/b))` for s ≤ b, then 0
//!
//! The rate is `ż_r = v·dz_r/ds`, exact.
//!
//! The `input` profile is not gated by `s`: it is the importer's signal, `road.zIn`,
//! extended linearly with the derivative given by fmi2SetRealInputDerivatives when set.

use super::params::RoadProfile;
use super::random_road::{RandomRoad, FEATURE_LENGTH};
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
}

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
    /// Ground height and its rate at time t (m, m/s). `random` is the tabulated random
    /// road, present when the profile is random.
    #[inline]
    pub fn at(&self, t: f64, input: &RoadInput, random: Option<&RandomRoad>) -> (f64, f64) {
        match self.profile {
            RoadProfile::Input => match input.derivative {
                Some(d) => (input.z + d * (t - input.since), d),
                None => (input.z, input.dz),
            },
            RoadProfile::Sine => {
                let s = self.distance(t);
                if s < 0.0 {
                    return (0.0, 0.0);
                }
                let k = 2.0 * PI / self.wavelength;
                let (sn, cs) = math::sin_cos(k * s);
                (self.amplitude * sn, self.speed * self.amplitude * k * cs)
            }
            RoadProfile::Bump => {
                let s = self.distance(t);
                if s < 0.0 || s > self.bump_length {
                    return (0.0, 0.0);
                }
                let k = 2.0 * PI / self.bump_length;
                let (sn, cs) = math::sin_cos(k * s);
                (0.5 * self.bump_height * (1.0 - cs), self.speed * 0.5 * self.bump_height * k * sn)
            }
            RoadProfile::Random => {
                let s = self.distance(t);
                if s < 0.0 {
                    return (0.0, 0.0);
                }
                let (z, dz) = random.map_or_else(|| (f64::NAN, f64::NAN), |r| r.at(s));
                (z, self.speed * dz)
            }
        }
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
        let t_start = (self.start - self.offset) / self.speed;
        if before(t_start) {
            return (MAX_STEP, t_start);
        }
        match self.profile {
            RoadProfile::Bump => {
                let t_end = t_start + self.bump_length / self.speed;
                if before(t_end) {
                    (self.feature_time().min(MAX_STEP), t_end)
                } else {
                    (MAX_STEP, f64::INFINITY)
                }
            }
            _ => (self.feature_time().min(MAX_STEP), f64::INFINITY),
        }
    }

    /// The shortest time over which the profile changes shape (s), used to bound the
    /// integrator's step so that no feature of the road can fall between two stages.
    pub fn feature_time(&self) -> f64 {
        let length = match self.profile {
            RoadProfile::Sine => self.wavelength / 4.0,
            RoadProfile::Bump => self.bump_length / 4.0,
            RoadProfile::Random => FEATURE_LENGTH,
            RoadProfile::Input => return f64::INFINITY,
        };
        if self.speed > 0.0 {
            length / self.speed
        } else {
            f64::INFINITY
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn road(profile: RoadProfile) -> Road {
        Road { profile, speed: 5.0, start: 2.0, offset: 0.0, amplitude: 0.05, wavelength: 5.0, bump_height: 0.1, bump_length: 1.0 }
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
        assert_eq!(r.segment(0.4), (0.05, 0.6000000000000001));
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
}
