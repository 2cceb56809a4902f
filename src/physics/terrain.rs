//! A measured road profile (docs/model.md §12, "Measured terrain"): a track's elevation
//! against distance, read from a CSV file of two columns, distance (m) and elevation (m).
//!
//! The profile is the shape-preserving cubic through the samples (Fritsch & Carlson 1980,
//! the monotone piecewise cubic Hermite interpolant): between samples k and k+1, of
//! distances s_k, heights z_k and slopes m_k,
//!
//! `z(s) = h00·z_k + h10·Δ·m_k + h01·z_{k+1} + h11·Δ·m_{k+1}`, Δ = s_{k+1} − s_k,
//!
//! with the Hermite basis in t = (s − s_k)/Δ. The slopes are the weighted harmonic means of
//! the neighbouring secants (0 where the secants differ in sign, so the curve adds no
//! overshoot), one-sided at the ends. The height is continuous with its slope, which the
//! contact's damping sees as the road's rate. Distances are taken from the first sample and
//! heights relative to it: the station starts at rest on level ground, meets the profile at
//! `road.start`, and stays at the last height past its end.
//!
//! The file is refused, with its line and the rule, when a value is not a finite number, a
//! distance does not increase, there are fewer than two samples, or two samples lie further
//! apart than half the wheel's radius: a coarser profile would leave the shape the wheel
//! rolls over to the interpolation.

use super::num::G;
use super::random_road::RandomRoad;

/// The ground a profile without a closed form is read from: the random road's table, or a
/// measured profile.
#[derive(Clone, Debug, PartialEq)]
pub enum Ground {
    Random(Box<RandomRoad>),
    Measured(Measured),
}

impl Ground {
    /// Height and slope dz/ds at distance s (s ≥ 0).
    #[inline]
    pub fn at(&self, s: f64) -> (f64, f64) {
        match self {
            Ground::Random(r) => r.at(s),
            Ground::Measured(m) => m.at(s),
        }
    }
}

/// The samples and their slopes.
#[derive(Clone, Debug, PartialEq)]
pub struct Measured {
    s: Vec<f64>,
    z: Vec<f64>,
    m: Vec<f64>,
    /// the shortest sample spacing (m), the integrator's feature length
    pub spacing: f64,
}

/// The coarsest sampling accepted, as a fraction of the wheel's radius.
pub const MAX_SPACING_PER_RADIUS: f64 = 0.5;

impl Measured {
    /// The profile of a CSV text (`source` names it in messages): an optional header line,
    /// then `distance,elevation` per line; blank lines and lines starting with `#` are
    /// skipped. `wheel_radius` (m) sets the coarsest sampling accepted.
    pub fn parse(text: &str, source: &str, wheel_radius: f64) -> Result<Measured, String> {
        let mut s = Vec::new();
        let mut z = Vec::new();
        let limit = MAX_SPACING_PER_RADIUS * wheel_radius;
        let mut header_seen = false;
        for (k, line) in text.lines().enumerate() {
            let number = k + 1;
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let fields: Vec<&str> = line.split([',', ';', '\t']).map(str::trim).collect();
            let values: Vec<Option<f64>> = fields.iter().map(|f| f.parse::<f64>().ok()).collect();
            if s.is_empty() && !header_seen && values.iter().all(Option::is_none) {
                header_seen = true; // a header line: the columns' names
                continue;
            }
            if fields.len() < 2 {
                return Err(format!("{source}, line {number}: {line:?} has {} column; a profile line is distance (m), elevation (m)", fields.len()));
            }
            let (Some(x), Some(y)) = (values[0], values[1]) else {
                return Err(format!("{source}, line {number}: {line:?} is not two numbers, distance (m) and elevation (m)"));
            };
            if !(x.is_finite() && y.is_finite()) {
                return Err(format!("{source}, line {number}: distance {} m, elevation {} m: every value must be a finite number", G(x), G(y)));
            }
            if let Some(&before) = s.last() {
                if !(x > before) {
                    return Err(format!(
                        "{source}, line {number}: distance {} m does not increase (the sample before is at {} m): distances must increase strictly",
                        G(x),
                        G(before)
                    ));
                }
                if x - before > limit {
                    return Err(format!(
                        "{source}, line {number}: samples {} m apart (from {} m to {} m): too coarse for the wheel; at most half its radius, {} m (wheel.radius = {} m)",
                        G(x - before),
                        G(before),
                        G(x),
                        G(limit),
                        G(wheel_radius)
                    ));
                }
            }
            s.push(x);
            z.push(y);
        }
        if s.len() < 2 {
            return Err(format!("{source}: {} sample{}: a profile needs at least two lines of distance (m), elevation (m)", s.len(), if s.len() == 1 { "" } else { "s" }));
        }
        let (s0, z0) = (s[0], z[0]);
        for v in s.iter_mut() {
            *v -= s0;
        }
        for v in z.iter_mut() {
            *v -= z0;
        }
        let m = slopes(&s, &z);
        let spacing = s.windows(2).map(|w| w[1] - w[0]).fold(f64::INFINITY, f64::min);
        Ok(Measured { s, z, m, spacing })
    }

    /// The length of the profile (m), from its first sample to its last.
    pub fn length(&self) -> f64 {
        *self.s.last().expect("at least two samples")
    }

    /// Height and slope dz/ds at distance s from the first sample (0 before it, the last
    /// height after the last).
    #[inline]
    pub fn at(&self, s: f64) -> (f64, f64) {
        let n = self.s.len();
        if !(s > 0.0) {
            return (0.0, 0.0);
        }
        if s >= self.s[n - 1] {
            return (self.z[n - 1], 0.0);
        }
        // the interval [s_k, s_k+1) holding s
        let k = self.s.partition_point(|&x| x <= s) - 1;
        let d = self.s[k + 1] - self.s[k];
        let t = (s - self.s[k]) / d;
        let (t2, t3) = (t * t, t * t * t);
        let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
        let h10 = t3 - 2.0 * t2 + t;
        let h01 = -2.0 * t3 + 3.0 * t2;
        let h11 = t3 - t2;
        let z = h00 * self.z[k] + h10 * d * self.m[k] + h01 * self.z[k + 1] + h11 * d * self.m[k + 1];
        let dz =
            ((6.0 * t2 - 6.0 * t) * self.z[k] + (3.0 * t2 - 4.0 * t + 1.0) * d * self.m[k] + (-6.0 * t2 + 6.0 * t) * self.z[k + 1] + (3.0 * t2 - 2.0 * t) * d * self.m[k + 1]) / d;
        (z, dz)
    }

    /// The samples, for the FMU state: (distances, heights), both from the first sample.
    pub fn samples(&self) -> (&[f64], &[f64]) {
        (&self.s, &self.z)
    }

    /// The profile of samples already checked and shifted (from an FMU state).
    pub fn from_samples(s: Vec<f64>, z: Vec<f64>) -> Option<Measured> {
        let ordered = s.len() >= 2 && s.len() == z.len() && s.windows(2).all(|w| w[1] > w[0]) && s.iter().chain(z.iter()).all(|v| v.is_finite());
        if !ordered {
            return None;
        }
        let m = slopes(&s, &z);
        let spacing = s.windows(2).map(|w| w[1] - w[0]).fold(f64::INFINITY, f64::min);
        Some(Measured { s, z, m, spacing })
    }
}

/// Fritsch–Carlson slopes: the weighted harmonic mean of the secants either side, 0 at a
/// local extremum, the three-point one-sided estimate (limited likewise) at the ends.
fn slopes(s: &[f64], z: &[f64]) -> Vec<f64> {
    let n = s.len();
    let h: Vec<f64> = s.windows(2).map(|w| w[1] - w[0]).collect();
    let delta: Vec<f64> = (0..n - 1).map(|k| (z[k + 1] - z[k]) / h[k]).collect();
    let mut m = vec![0.0; n];
    if n == 2 {
        m[0] = delta[0];
        m[1] = delta[0];
        return m;
    }
    for k in 1..n - 1 {
        let (a, b) = (delta[k - 1], delta[k]);
        if a * b > 0.0 {
            let (w1, w2) = (2.0 * h[k] + h[k - 1], h[k] + 2.0 * h[k - 1]);
            m[k] = (w1 + w2) / (w1 / a + w2 / b);
        }
    }
    let end = |h0: f64, h1: f64, d0: f64, d1: f64| {
        let m = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
        if m * d0 <= 0.0 {
            0.0
        } else if d0 * d1 <= 0.0 && m.abs() > 3.0 * d0.abs() {
            3.0 * d0
        } else {
            m
        }
    };
    m[0] = end(h[0], h[1], delta[0], delta[1]);
    m[n - 1] = end(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    fn profile(text: &str) -> Result<Measured, String> {
        Measured::parse(text, "track1.csv", 0.35)
    }

    /// Samples of a smooth bump at 5 cm: the interpolant passes through every sample, its
    /// slope is continuous, and between samples it follows the bump within the cubic's
    /// error (h⁴/384·max|z⁗| for the bump's 1 − cos shape: below 2 µm here).
    #[test]
    fn the_profile_passes_through_its_samples_and_follows_a_smooth_shape() {
        let bump = |s: f64| if (0.0..=1.0).contains(&s) { 0.05 * (1.0 - (2.0 * std::f64::consts::PI * s).cos()) } else { 0.0 };
        let text: String =
            std::iter::once("distance,elevation\n".to_string()).chain((0..=60).map(|k| format!("{},{}\n", 10.0 + k as f64 * 0.05, 3.0 + bump(k as f64 * 0.05 - 0.5)))).collect();
        let p = profile(&text).unwrap();
        assert_eq!(p.length(), 3.0);
        for k in 0..=60 {
            let s = k as f64 * 0.05;
            assert!((p.at(s).0 - bump(s - 0.5)).abs() < 1e-12, "sample {k}");
        }
        let worst = (0..3000).map(|k| k as f64 * 0.001).map(|s| (p.at(s).0 - bump(s - 0.5)).abs()).fold(0.0, f64::max);
        assert!(worst < 2e-4, "between samples: {worst} m");
        // the slope is continuous across a sample, and the derivative of the height
        let (a, b) = (p.at(1.0 - 1e-9).1, p.at(1.0 + 1e-9).1);
        assert!((a - b).abs() < 1e-6, "{a} {b}");
        let (z1, dz) = p.at(0.8);
        let z2 = p.at(0.8 + 1e-7).0;
        assert!(((z2 - z1) / 1e-7 - dz).abs() < 1e-5);
        // level before the start and after the end
        assert_eq!(p.at(-1.0), (0.0, 0.0));
        assert_eq!(p.at(5.0), (p.at(3.0).0, 0.0));
    }

    #[test]
    fn a_monotone_profile_has_no_overshoot() {
        let p = profile("0,0\n0.1,0\n0.2,0.1\n0.3,0.1\n0.4,0.1\n").unwrap();
        let worst = (0..400).map(|k| p.at(k as f64 * 0.001).0).fold(f64::NEG_INFINITY, f64::max);
        assert!(worst <= 0.1 + 1e-15, "{worst}");
    }

    #[test]
    fn bad_files_are_refused_with_the_line_and_the_rule() {
        let cases = [
            ("0,0\n0.1,0\n0.1,0.01\n", "line 3: distance 0.1 m does not increase"),
            ("0,0\n0.1,0\n0.05,0.01\n", "line 3: distance 0.05 m does not increase"),
            ("0,0\n0.1,NaN\n", "line 2: distance 0.1 m, elevation NaN m: every value must be a finite number"),
            ("0,0\n0.1,inf\n", "every value must be a finite number"),
            ("0,0\n0.5,0\n", "line 2: samples 0.5 m apart (from 0 m to 0.5 m): too coarse for the wheel; at most half its radius, 0.175 m"),
            ("0,0\nabc,1\n", "line 2: \"abc,1\" is not two numbers"),
            ("0,0\n0.1\n", "line 2: \"0.1\" has 1 column"),
            ("distance,elevation\n0,0\n", "track1.csv: 1 sample: a profile needs at least two lines"),
            ("", "track1.csv: 0 samples"),
        ];
        for (text, expected) in cases {
            let e = profile(text).unwrap_err();
            assert!(e.contains(expected), "{text:?}: {e}");
            assert!(e.starts_with("track1.csv"), "{e}");
        }
    }

    #[test]
    fn samples_round_trip() {
        let p = profile("# a comment\n5,1\n5.1,1.02\n5.2,0.99\n").unwrap();
        let (s, z) = p.samples();
        assert_eq!(Measured::from_samples(s.to_vec(), z.to_vec()), Some(p.clone()));
        assert_eq!(Measured::from_samples(vec![0.0, 0.0], vec![0.0, 1.0]), None);
    }
}
