//! ISO 8608 random road (docs/model.md §12).
//!
//! `z_r(s) = w(s)·Σ_{i<N} a_i·cos(2π·n_i·s + φ_i)`, N = 500, `n_i = 0.05 + (i + ½)·Δn`,
//! `Δn = (5 − 0.05)/N` cycles/m, `a_i = √(2·G_d(n_i)·Δn)`, `G_d(n) = G_d(n0)·(n/n0)^−2`,
//! n0 = 0.1 cycles/m, `G_d(n0) = 16·10⁻⁶·4^(k−1)` m³ for class k = 1…8 (A…H). Phases
//! `φ_i = 2π·u_i`, u_i the i-th output of SplitMix64 seeded with `road.seed` (as a 64-bit
//! two's-complement integer), mapped to [0, 1) as `(x >> 11)·2⁻⁵³`. Fade-in
//! `w(s) = ½·(1 − cos(π·s/1 m))` for s < 1 m. Rate `ż_r = v·dz_r/ds`.
//!
//! Two tracks. The left track (`road.track = 1`) is the road above. The right one, B =
//! `road.trackSpacing` to its right, is the same road seen as a homogeneous, isotropic
//! surface (Dodds & Robson 1973; Kamash & Robson 1978): for the ISO 8608 slope w = 2 the
//! coherence of two parallel tracks B apart is real and
//!
//! `γ(n) = 2π·n·B·K₁(2π·n·B)`,
//!
//! K₁ the modified Bessel function of the second kind (γ → 1 as n·B → 0, ≈ 0.5 at
//! n·B = 0.2, negligible beyond n·B = 1). Each harmonic of the right track is
//! `a_i·[γ(n_i)·e^{iφ_i} + √(1 − γ(n_i)²)·e^{iψ_i}]`, ψ_i the next 500 outputs of the same
//! SplitMix64 stream: its spectrum is the left track's, and the two tracks' cross-spectrum
//! is γ times it.
//!
//! Evaluation. A direct sum costs 500 cosines per call. The harmonics are equally spaced,
//! `n_i = n_0 + i·Δn`, so at the nodes `s_j = j·h` with `h = 1/(M·Δn)` (M = 4096, h = 2.47 cm)
//! `Σ_i a_i·e^{i(2π n_i s_j + φ_i)} = e^{i·2π n_0 s_j} · F[j mod M]`, where
//! `F[j] = Σ_i a_i·e^{iφ_i}·e^{i·2π·i·j/M}` is periodic in j. F and the matching tables for
//! the first two derivatives are inverse DFTs of the coefficients zero-padded to M points,
//! computed once per road with a radix-2 FFT (well under a millisecond). The carrier's phase
//! is split as `e^{i·2π n_0 s_j} = e^{i·k0·m·P}·e^{i·k0·r·h}` (j = m·M + r, P = M·h): the
//! second factor is folded into the tables, the first tabulated per period, so a node costs
//! one complex multiplication and no sine; the profile between nodes is the quintic
//! Hermite interpolant of (Σ, Σ', Σ''), whose error is at most `h⁶/46080·max|Σ⁽⁶⁾|`: below
//! 0.2 µm even for class H (sixth derivative near 3·10⁷ m/m⁶). Nothing depends on where the
//! road was read before: the table is a pure function of class and seed.

use crate::math;
use crate::physics::params::Params;
use std::f64::consts::PI;

pub const HARMONICS: usize = 500;
const N_MIN: f64 = 0.05;
const N_MAX: f64 = 5.0;
const N0: f64 = 0.1;
/// nodes per period of the harmonic comb
pub const PERIOD_NODES: usize = 4096;
/// node spacing h = 1/(M·Δn) (m)
pub const SPACING: f64 = HARMONICS as f64 / ((N_MAX - N_MIN) * PERIOD_NODES as f64);
/// shortest wavelength over four (m), for the integrator's largest step
pub const FEATURE_LENGTH: f64 = 1.0 / N_MAX / 4.0;

/// SplitMix64 (Steele, Lea & Flood 2014).
pub fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// G_d(n0) for ISO 8608 class k (m³).
pub fn class_psd(class: i32) -> f64 {
    // 4^(k−1) by exact doublings: `powi` with a variable exponent becomes the platform's pow
    (1..class).fold(16e-6, |g, _| g * 4.0)
}

/// The longest wavelength the RMS elevation counts (60 ft, the US Army WES detrending), m.
pub const RMS_WAVELENGTH: f64 = 18.288;

/// The level G_d(n0) (m³) at which the harmonics with wavelengths up to 60 ft have the RMS
/// `rms` (m): `rms² = Σ a_i²/2 = Σ G_d(n_i)·Δn` over n_i ≥ 1/18.288 cycles/m (docs/model.md §12).
pub fn level_for_rms(rms: f64) -> f64 {
    let dn = (N_MAX - N_MIN) / HARMONICS as f64;
    let shape: f64 = (0..HARMONICS)
        .map(|i| N_MIN + (i as f64 + 0.5) * dn)
        .filter(|&n| n >= 1.0 / RMS_WAVELENGTH)
        .map(|n| {
            let ratio = n / N0;
            dn / (ratio * ratio)
        })
        .sum();
    rms * rms / shape
}

/// The road's harmonics and the periodic node tables of its sum.
#[derive(Clone, Debug, PartialEq)]
pub struct RandomRoad {
    amplitude: [f64; HARMONICS],
    /// wavenumber 2π·n_i (rad/m)
    wavenumber: [f64; HARMONICS],
    phase: [f64; HARMONICS],
    /// carrier wavenumber 2π·n_0
    carrier: f64,
    /// (re, im) of e^{i·k0·r·h}·F, ·F', ·F'' at each node r of one period (the carrier's
    /// phase within the period folded in)
    table: Box<[[f64; 6]; PERIOD_NODES]>,
    /// e^{i·k0·m·P} (cos, sin) for the first PERIODS periods m of length P = M·h
    periods: Box<[(f64, f64); PERIODS]>,
}

/// The distance (2^62 nodes, m) beyond which the profile repeats (`RandomRoad::at`), and the
/// repeat (2^32 periods of the node table, m).
const FAR_METRES: f64 = (1u64 << 62) as f64 * SPACING;
const FAR_REPEAT: f64 = PERIOD_NODES as f64 * (1u64 << 32) as f64 * SPACING;

/// Periods whose carrier phase is tabulated (≈ 101 km of road); beyond, one sin_cos per node.
const PERIODS: usize = 1024;

/// e^{iθ·n} for n = 0 … out.len()−1: exact every 32 entries, rotations by e^{iθ} between
/// (rounding below 32 ulp).
fn phases(theta: f64, out: &mut [(f64, f64)]) {
    let (s1, c1) = math::sin_cos(theta);
    for n in 0..out.len() {
        out[n] = if n % 32 == 0 {
            let (s, c) = math::sin_cos(theta * n as f64);
            (c, s)
        } else {
            let (c, s) = out[n - 1];
            (c * c1 - s * s1, s * c1 + c * s1)
        };
    }
}

impl RandomRoad {
    /// The road of ISO 8608 class `class` (1…8).
    pub fn new(class: i32, seed: i32) -> Self {
        Self::with_level(class_psd(class), seed)
    }

    /// The road a station's parameters describe: its class, or the level its
    /// `road.rmsElevation` asks for when that is > 0.
    pub fn for_params(p: &Params) -> Self {
        let level = if p.road_rms_elevation > 0.0 { level_for_rms(p.road_rms_elevation) } else { class_psd(p.road_iso_class) };
        match p.road_track {
            2 if p.road_track_spacing > 0.0 => Self::right_track(level, p.road_seed, p.road_track_spacing),
            _ => Self::with_level(level, p.road_seed),
        }
    }

    /// The right track of a road of level `g0` and phases `seed`, `spacing` (m) to the right
    /// of the left one (`with_level`): its harmonics mixed with independent ones by the
    /// isotropic coherence (module documentation).
    pub fn right_track(g0: f64, seed: i32, spacing: f64) -> Self {
        Self::with_harmonics(g0, seed, Some(spacing))
    }

    /// The road with spectrum level G_d(n0) = `g0` (m³).
    pub fn with_level(g0: f64, seed: i32) -> Self {
        Self::with_harmonics(g0, seed, None)
    }

    /// The left track, or with `right` the right track that far from it.
    #[allow(clippy::needless_range_loop)] // four arrays indexed by the harmonic in step
    fn with_harmonics(g0: f64, seed: i32, right: Option<f64>) -> Self {
        let dn = (N_MAX - N_MIN) / HARMONICS as f64;
        let mut state = seed as i64 as u64;
        let mut r = RandomRoad {
            amplitude: [0.0; HARMONICS],
            wavenumber: [0.0; HARMONICS],
            phase: [0.0; HARMONICS],
            carrier: 2.0 * PI * (N_MIN + 0.5 * dn),
            table: Box::new([[0.0; 6]; PERIOD_NODES]),
            periods: Box::new([(1.0, 0.0); PERIODS]),
        };
        for i in 0..HARMONICS {
            let n = N_MIN + (i as f64 + 0.5) * dn;
            let ratio = n / N0;
            r.amplitude[i] = (2.0 * g0 / (ratio * ratio) * dn).sqrt();
            r.wavenumber[i] = 2.0 * PI * n;
            r.phase[i] = 2.0 * PI * ((splitmix64(&mut state) >> 11) as f64 * (1.0 / (1u64 << 53) as f64));
        }
        if let Some(spacing) = right {
            for i in 0..HARMONICS {
                let own = 2.0 * PI * ((splitmix64(&mut state) >> 11) as f64 * (1.0 / (1u64 << 53) as f64));
                let gamma = coherence(r.wavenumber[i] / (2.0 * PI), spacing);
                let rest = (1.0 - gamma * gamma).max(0.0).sqrt();
                let (s1, c1) = math::sin_cos(r.phase[i]);
                let (s2, c2) = math::sin_cos(own);
                let (re, im) = (gamma * c1 + rest * c2, gamma * s1 + rest * s2);
                r.amplitude[i] *= (re * re + im * im).sqrt();
                r.phase[i] = math::atan2(im, re);
            }
        }
        // F[j] = Σ_i c_i e^{i 2π i j / M} with c_i = a_i e^{iφ_i}, and with factors (i k_i) and
        // (−k_i²) for the derivatives: inverse DFTs of the coefficients zero-padded to M points.
        let mut planes =
            [[vec![0.0; PERIOD_NODES], vec![0.0; PERIOD_NODES]], [vec![0.0; PERIOD_NODES], vec![0.0; PERIOD_NODES]], [vec![0.0; PERIOD_NODES], vec![0.0; PERIOD_NODES]]];
        for i in 0..HARMONICS {
            let (sn, cs) = math::sin_cos(r.phase[i]);
            let (a, k) = (r.amplitude[i], r.wavenumber[i]);
            let (re, im) = (a * cs, a * sn);
            planes[0][0][i] = re;
            planes[0][1][i] = im;
            // i·k·(re + i im) = −k im + i k re
            planes[1][0][i] = -k * im;
            planes[1][1][i] = k * re;
            planes[2][0][i] = -k * k * re;
            planes[2][1][i] = -k * k * im;
        }
        let twiddles: Vec<(f64, f64)> = (0..PERIOD_NODES / 2)
            .map(|k| {
                let (s, c) = math::sin_cos(2.0 * PI * k as f64 / PERIOD_NODES as f64);
                (c, s)
            })
            .collect();
        for [re, im] in planes.iter_mut() {
            inverse_dft(re, im, &twiddles);
        }
        let mut node_phase = vec![(1.0, 0.0); PERIOD_NODES];
        phases(r.carrier * SPACING, &mut node_phase);
        for j in 0..PERIOD_NODES {
            let (c, sn) = node_phase[j];
            let rot = |re: f64, im: f64| (c * re - sn * im, sn * re + c * im);
            let (a0, a1) = rot(planes[0][0][j], planes[0][1][j]);
            let (b0, b1) = rot(planes[1][0][j], planes[1][1][j]);
            let (c0, c1) = rot(planes[2][0][j], planes[2][1][j]);
            r.table[j] = [a0, a1, b0, b1, c0, c1];
        }
        phases(r.carrier * SPACING * PERIOD_NODES as f64, &mut r.periods[..]);
        r
    }

    /// The exact sum Σ(s) and dΣ/ds, without the fade-in (the reference for the table).
    pub fn exact_sum(&self, s: f64) -> (f64, f64) {
        let (mut z, mut dz) = (0.0, 0.0);
        for i in 0..HARMONICS {
            let (sn, cs) = math::sin_cos(self.wavenumber[i] * s + self.phase[i]);
            z += self.amplitude[i] * cs;
            dz -= self.amplitude[i] * self.wavenumber[i] * sn;
        }
        (z, dz)
    }

    /// The exact profile z_r(s), dz_r/ds with fade-in, for s ≥ 0.
    pub fn exact(&self, s: f64) -> (f64, f64) {
        let (z, dz) = self.exact_sum(s);
        fade(s, z, dz)
    }

    /// (Σ, Σ', Σ'') at node j = m·M + r: the tabulated row r times the period's carrier
    /// phase e^{i·k0·m·P}.
    #[inline]
    fn node(&self, j: i64) -> [f64; 3] {
        let (m, r) = (j.div_euclid(PERIOD_NODES as i64), j.rem_euclid(PERIOD_NODES as i64) as usize);
        let (c, s) = match self.periods.get(m as usize) {
            Some(&p) if m >= 0 => p,
            _ => {
                let (s, c) = math::sin_cos(self.carrier * (m as f64 * PERIOD_NODES as f64 * SPACING));
                (c, s)
            }
        };
        let f = &self.table[r];
        [c * f[0] - s * f[1], c * f[2] - s * f[3], c * f[4] - s * f[5]]
    }

    /// z_r(s) and dz_r/ds (s ≥ 0).
    #[inline]
    pub fn at(&self, s: f64) -> (f64, f64) {
        // beyond 2^62 nodes (1.1·10¹⁷ m) a node's index would not fit: out there the profile
        // repeats every FAR_REPEAT metres (the remainder of a double is exact), so the road
        // stays a road at every finite position
        let x = if s < FAR_METRES { s } else { s.rem_euclid(FAR_REPEAT) } / SPACING;
        // floor by truncation where x ≥ 0 (a conversion instead of a libm call on baseline x86-64)
        let j = if x >= 0.0 { (x as i64) as f64 } else { x.floor() };
        let p = self.node(j as i64);
        let q = self.node(j as i64 + 1);
        let t = x - j;
        let h = SPACING;
        let (p0, m0, c0) = (p[0], h * p[1], h * h * p[2]);
        let (p1, m1, c1) = (q[0], h * q[1], h * h * q[2]);
        let (t2, t3) = (t * t, t * t * t);
        let (t4, t5) = (t3 * t, t3 * t2);
        // quintic Hermite basis and its derivative
        let h0 = 1.0 - 10.0 * t3 + 15.0 * t4 - 6.0 * t5;
        let h1 = t - 6.0 * t3 + 8.0 * t4 - 3.0 * t5;
        let h2 = 0.5 * t2 - 1.5 * t3 + 1.5 * t4 - 0.5 * t5;
        let h3 = 0.5 * t3 - t4 + 0.5 * t5;
        let h4 = -4.0 * t3 + 7.0 * t4 - 3.0 * t5;
        let h5 = 10.0 * t3 - 15.0 * t4 + 6.0 * t5;
        let d0 = -30.0 * t2 + 60.0 * t3 - 30.0 * t4;
        let d1 = 1.0 - 18.0 * t2 + 32.0 * t3 - 15.0 * t4;
        let d2 = t - 4.5 * t2 + 6.0 * t3 - 2.5 * t4;
        let d3 = 1.5 * t2 - 4.0 * t3 + 2.5 * t4;
        let d4 = -12.0 * t2 + 28.0 * t3 - 15.0 * t4;
        let d5 = -d0;
        let z = h0 * p0 + h1 * m0 + h2 * c0 + h3 * c1 + h4 * m1 + h5 * p1;
        let dz = (d0 * p0 + d1 * m0 + d2 * c0 + d3 * c1 + d4 * m1 + d5 * p1) / h;
        fade(s, z, dz)
    }
}

/// The coherence of two parallel tracks `spacing` (m) apart on an isotropic surface with the
/// ISO 8608 slope w = 2, at `n` cycles/m: `γ = x·K₁(x)`, `x = 2π·n·B` (module documentation).
pub fn coherence(n: f64, spacing: f64) -> f64 {
    let x = 2.0 * PI * n * spacing;
    if x <= 0.0 {
        1.0
    } else {
        x * bessel_k1(x)
    }
}

/// The modified Bessel function of the second kind K₁(x), x > 0, by the polynomial
/// approximations of Abramowitz & Stegun 9.8.3, 9.8.7 and 9.8.8 (relative error below 10⁻⁶).
pub fn bessel_k1(x: f64) -> f64 {
    if x <= 2.0 {
        let t = x / 3.75;
        let t2 = t * t;
        // A&S 9.8.3: I₁(x)/x
        let i1 = x * (0.5 + t2 * (0.878_905_94 + t2 * (0.514_988_69 + t2 * (0.150_849_34 + t2 * (0.026_587_33 + t2 * (0.003_015_32 + t2 * 0.000_324_11))))));
        let y = x * x / 4.0;
        // A&S 9.8.7: x·K₁(x) = x·ln(x/2)·I₁(x) + 1 + …
        (x * math::ln(x / 2.0) * i1 + 1.0 + y * (0.154_431_44 + y * (-0.672_785_79 + y * (-0.181_568_97 + y * (-0.019_194_02 + y * (-0.001_104_04 + y * -0.000_046_86)))))) / x
    } else {
        let y = 2.0 / x;
        // A&S 9.8.8: √x·eˣ·K₁(x)
        let p = 1.253_314_14 + y * (0.234_986_19 + y * (-0.036_556_20 + y * (0.015_042_68 + y * (-0.007_803_53 + y * (0.003_256_14 + y * -0.000_682_45)))));
        p * math::exp(-x) / x.sqrt()
    }
}

/// Unnormalised inverse DFT in place, `x_j ← Σ_i x_i e^{+i2πij/n}` (radix-2, n a power of
/// two), with `twiddles[k] = e^{i2πk/n}` for k < n/2.
fn inverse_dft(re: &mut [f64], im: &mut [f64], twiddles: &[(f64, f64)]) {
    let n = re.len();
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            re.swap(i, j);
            im.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let stride = n / len;
        for start in (0..n).step_by(len) {
            for k in 0..len / 2 {
                let (wc, ws) = twiddles[k * stride];
                let (a, b) = (start + k, start + k + len / 2);
                let (vr, vi) = (re[b] * wc - im[b] * ws, re[b] * ws + im[b] * wc);
                re[b] = re[a] - vr;
                im[b] = im[a] - vi;
                re[a] += vr;
                im[a] += vi;
            }
        }
        len <<= 1;
    }
}

/// Apply the 1 m fade-in `w(s) = ½(1 − cos πs)` to (Σ, Σ').
#[inline]
fn fade(s: f64, z: f64, dz: f64) -> (f64, f64) {
    if s >= 1.0 {
        return (z, dz);
    }
    let (sn, cs) = math::sin_cos(PI * s);
    let w = 0.5 * (1.0 - cs);
    let dw = 0.5 * PI * sn;
    (w * z, dw * z + w * dz)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::Worst;

    /// K₁ against values of the function (Abramowitz & Stegun, Table 9.8, and mpmath to 10
    /// digits): the approximations hold to 10⁻⁶ relative.
    #[test]
    fn bessel_k1_matches_tabulated_values() {
        for (x, k1) in [(0.1, 9.853_844_780), (0.5, 1.656_441_120), (1.0, 0.601_907_230_2), (2.0, 0.139_865_881_8), (5.0, 0.004_044_613_445), (10.0, 1.864_877_345e-5)] {
            let got = bessel_k1(x);
            assert!(((got - k1) / k1).abs() < 1e-6, "K1({x}) = {got}, tabulated {k1}");
        }
        assert_eq!(coherence(0.3, 0.0), 1.0);
        assert!((coherence(1e-9, 2.9) - 1.0).abs() < 1e-6);
    }

    /// The left track is the one-track road; with no spacing the right one is too; with a
    /// spacing, the right track's harmonics keep the left's level on average and differ.
    #[test]
    fn the_left_track_is_the_road_and_the_right_one_follows_it_where_coherent() {
        let left = RandomRoad::with_level(class_psd(4), 3);
        let mut p = Params { road_iso_class: 4, road_seed: 3, road_track: 2, ..Params::default() };
        assert_eq!(RandomRoad::for_params(&p), left, "no spacing: one profile");
        p.road_track_spacing = 2.9;
        let right = RandomRoad::for_params(&p);
        assert_ne!(right, left);
        let power = |r: &RandomRoad| r.amplitude.iter().map(|a| a * a).sum::<f64>();
        let ratio = power(&right) / power(&left);
        assert!((ratio - 1.0).abs() < 0.15, "the right track's power is the left's on average: ratio {ratio}");
        // the longest wavelengths nearly follow the left track (γ = 0.66 at 0.05 cycles/m)
        assert!((right.phase[0] - left.phase[0]).abs() < 1.0 || (right.phase[0] - left.phase[0]).abs() > 2.0 * PI - 1.0);
    }

    #[test]
    fn splitmix64_reference_values() {
        // SplitMix64 seeded with 0 (the reference implementation's first outputs)
        let mut s = 0u64;
        assert_eq!(splitmix64(&mut s), 0xE220_A839_7B1D_CDAF);
        assert_eq!(splitmix64(&mut s), 0x6E78_9E6A_A1B9_65F4);
    }

    /// Table against the exact sum: 10⁵ random points within 1 µm (class H, the worst, and
    /// D), spread over 200 km so that the periodic table and the carrier are exercised far out.
    #[test]
    fn table_matches_the_exact_profile_within_a_micrometre() {
        for class in [4, 8] {
            let road = RandomRoad::new(class, 7);
            let mut state = 12345u64;
            let (mut worst, mut worst_rate) = (0.0f64, 0.0f64);
            for _ in 0..20_000 {
                let u = (splitmix64(&mut state) >> 11) as f64 / (1u64 << 53) as f64;
                let x = u * 2e5;
                let (z, dz) = road.at(x);
                let (ze, dze) = road.exact(x);
                worst = worst.worst((z - ze).abs());
                worst_rate = worst_rate.max((dz - dze).abs());
            }
            assert!(worst < 1e-6, "class {class}: table error {worst} m");
            assert!(worst_rate < 1e-4, "class {class}: slope error {worst_rate}");
        }
    }

    /// The road stays bounded at every finite position: far beyond any vehicle's travel (up to
    /// 10³⁰⁸ m) the height and the slope stay within the harmonics' sums Σ a_i and Σ a_i·k_i
    /// (the interpolant's overshoot allowed 1 %). Before, the node index saturated past 2^63
    /// and the interpolation ran away (4·10⁹⁴ m at 1e17 s of simulated time).
    #[test]
    fn the_road_is_bounded_at_every_finite_position() {
        let road = RandomRoad::new(8, 11);
        let height: f64 = road.amplitude.iter().sum();
        let slope: f64 = road.amplitude.iter().zip(&road.wavenumber).map(|(a, k)| a * k).sum();
        let mut state = 99u64;
        for k in 0..2000 {
            let u = (splitmix64(&mut state) >> 11) as f64 / (1u64 << 53) as f64;
            let s = 10f64.powf(10.0 + 298.0 * u) * (1.0 + k as f64 * 1e-6);
            for s in [s, 2.4e17, 1.7e17 + 0.5, f64::MAX] {
                let (z, dz) = road.at(s);
                assert!(z.abs() <= 1.01 * height && dz.abs() <= 1.01 * slope, "s = {s:e}: z = {z}, dz = {dz} (bounds {height}, {slope})");
            }
        }
    }

    #[test]
    fn nodes_are_the_exact_sum() {
        let road = RandomRoad::new(6, 3);
        for j in [0i64, 1, 255, 256, 4095, 4096, 123_457] {
            let s = j as f64 * SPACING;
            let (z, dz) = road.at(s);
            let (ze, dze) = road.exact_sum(s);
            let w = if s < 1.0 { 0.0 } else { 1.0 };
            if w == 1.0 {
                assert!((z - ze).abs() < 1e-12 && (dz - dze).abs() < 1e-9, "node {j}: {z} vs {ze}");
            }
        }
    }
}
