//! Ride-comfort filters run as continuous states with the model (SPEC §8).
//!
//! ISO 2631-1:1997 Annex A, weighting Wk (vertical, seated), the product of
//! - high-pass band limit `H_h = s²/(s² + ω1·s/Q1 + ω1²)`
//! - low-pass band limit  `H_l = ω2²/(s² + ω2·s/Q1 + ω2²)`
//! - a–v transition `H_t = (1 + s/ω3)/(1 + s/(Q4·ω4) + s²/ω4²)`
//!   `= (ω4²/ω3·s + ω4²)/(s² + ω4/Q4·s + ω4²)`
//! - upward step `H_s = (1 + s/(Q5·ω5) + s²/ω5²)/(1 + s/(Q6·ω6) + s²/ω6²)·(ω5/ω6)²`
//!   `= (s² + ω5/Q5·s + ω5²)/(s² + ω6/Q6·s + ω6²)`
//!
//! with f1 = 0.4 Hz, f2 = 100 Hz, Q1 = 1/√2, f3 = f4 = 12.5 Hz, Q4 = 0.63, f5 = 2.37 Hz,
//! Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91.
//!
//! Absorbed power (the "6-watt" criterion of tracked vehicles): the hull acceleration in
//! ft/s² through `H(s) = 14.5·s·(s + 44)/((s + 63)·(s² + 24·s + 750))`; the power is the
//! running mean of the squared output, in W.
//!
//! Each second-order section `(b2·s² + b1·s + b0)/(s² + a1·s + a0)` is realised in
//! controllable canonical form: `x1' = x2`, `x2' = −a0·x1 − a1·x2 + u`,
//! `y = (b0 − b2·a0)·x1 + (b1 − b2·a1)·x2 + b2·u`. Both cascades end in a strictly proper
//! section, so their outputs depend on the filter states only.

use std::f64::consts::{PI, SQRT_2};

/// One second-order section.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Biquad {
    pub b2: f64,
    pub b1: f64,
    pub b0: f64,
    pub a1: f64,
    pub a0: f64,
}

impl Biquad {
    /// Output y and state derivative for input u.
    #[inline]
    fn run(&self, x: &[f64], u: f64, dx: &mut [f64]) -> f64 {
        dx[0] = x[1];
        dx[1] = -self.a0 * x[0] - self.a1 * x[1] + u;
        (self.b0 - self.b2 * self.a0) * x[0] + (self.b1 - self.b2 * self.a1) * x[1] + self.b2 * u
    }

    /// Output only (for outputs between steps).
    #[inline]
    fn output(&self, x: &[f64], u: f64) -> f64 {
        (self.b0 - self.b2 * self.a0) * x[0] + (self.b1 - self.b2 * self.a1) * x[1] + self.b2 * u
    }

    /// Complex gain at s = jω, as (re, im).
    pub fn gain(&self, omega: f64) -> (f64, f64) {
        let num = (self.b0 - self.b2 * omega * omega, self.b1 * omega);
        let den = (self.a0 - omega * omega, self.a1 * omega);
        let d = den.0 * den.0 + den.1 * den.1;
        ((num.0 * den.0 + num.1 * den.1) / d, (num.1 * den.0 - num.0 * den.1) / d)
    }
}

/// Number of filter states: Wk (8) and absorbed power (1 + 2).
pub const RIDE_STATES: usize = 11;

/// The two filter cascades of SPEC §8.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RideFilters {
    /// Wk sections, applied in this order: H_t, H_s, H_h, H_l (H_l last: strictly proper)
    pub wk: [Biquad; 4],
    /// absorbed power: first-order 14.5·s/(s + 63), then (s + 44)/(s² + 24·s + 750)
    pub ap_pole: f64,
    pub ap_gain: f64,
    pub ap: Biquad,
}

/// m/s² to ft/s²
pub const FOOT: f64 = 0.3048;

impl Default for RideFilters {
    fn default() -> Self {
        let w = |f: f64| 2.0 * PI * f;
        let (w1, w2, w3, w4, w5, w6) = (w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35));
        let q1 = 1.0 / SQRT_2;
        let (q4, q5, q6) = (0.63, 0.91, 0.91);
        RideFilters {
            wk: [
                Biquad { b2: 0.0, b1: w4 * w4 / w3, b0: w4 * w4, a1: w4 / q4, a0: w4 * w4 },
                Biquad { b2: 1.0, b1: w5 / q5, b0: w5 * w5, a1: w6 / q6, a0: w6 * w6 },
                Biquad { b2: 1.0, b1: 0.0, b0: 0.0, a1: w1 / q1, a0: w1 * w1 },
                Biquad { b2: 0.0, b1: 0.0, b0: w2 * w2, a1: w2 / q1, a0: w2 * w2 },
            ],
            ap_pole: 63.0,
            ap_gain: 14.5,
            ap: Biquad { b2: 0.0, b1: 1.0, b0: 44.0, a1: 24.0, a0: 750.0 },
        }
    }
}

impl RideFilters {
    /// Derivatives of the filter states for hull acceleration `a` (m/s²);
    /// returns (aw, y_ap): the weighted acceleration and the absorbed-power filter output.
    #[inline]
    pub fn derivative(&self, x: &[f64], a: f64, dx: &mut [f64]) -> (f64, f64) {
        let mut u = a;
        for (k, sec) in self.wk.iter().enumerate() {
            u = sec.run(&x[2 * k..2 * k + 2], u, &mut dx[2 * k..2 * k + 2]);
        }
        let aw = u;
        let v = a / FOOT;
        dx[8] = -self.ap_pole * x[8] + v;
        let u1 = self.ap_gain * (v - self.ap_pole * x[8]);
        let y = self.ap.run(&x[9..11], u1, &mut dx[9..11]);
        (aw, y)
    }

    /// (aw, y_ap) from the states alone (both cascades are strictly proper).
    pub fn outputs(&self, x: &[f64]) -> (f64, f64) {
        (self.wk[3].output(&x[6..8], 0.0), self.ap.output(&x[9..11], 0.0))
    }

    /// |Wk(j2πf)|
    pub fn wk_magnitude(&self, f: f64) -> f64 {
        let w = 2.0 * PI * f;
        self.wk.iter().map(|s| {
            let (re, im) = s.gain(w);
            re.hypot(im)
        }).product()
    }

    /// |H_ap(j2πf)| in W per (ft/s²)² of amplitude-squared… i.e. |H| of the absorbed-power filter.
    pub fn absorbed_power_magnitude(&self, f: f64) -> f64 {
        let w = 2.0 * PI * f;
        let first = self.ap_gain * w / (w * w + self.ap_pole * self.ap_pole).sqrt();
        let (re, im) = self.ap.gain(w);
        first * re.hypot(im)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ISO 2631-1:1997 Table 3 values of Wk (factor ×1000), at a few one-third-octave bands.
    #[test]
    fn wk_matches_the_iso_table_within_its_rounding() {
        let f = RideFilters::default();
        for (freq, table) in [(0.5, 418.0), (1.0, 482.0), (2.0, 531.0), (4.0, 967.0), (8.0, 1036.0), (16.0, 768.0)] {
            let m = 1000.0 * f.wk_magnitude(freq);
            assert!((m - table).abs() / table < 0.02, "Wk({freq} Hz) = {m} vs table {table}");
        }
    }

    /// A constant input settles to zero in Wk (high pass) and in the absorbed-power filter.
    #[test]
    fn filters_block_dc() {
        let f = RideFilters::default();
        assert!(f.wk_magnitude(1e-6) < 1e-9);
        assert!(f.absorbed_power_magnitude(1e-6) < 1e-6);
    }
}
