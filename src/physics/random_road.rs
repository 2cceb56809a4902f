//! ISO 8608 random road (SPEC §7).
//!
//! `z_r(s) = w(s)·Σ_{i<N} a_i·cos(2π·n_i·s + φ_i)`, N = 500, `n_i = 0.05 + (i + ½)·Δn`,
//! `Δn = (5 − 0.05)/N` cycles/m, `a_i = √(2·G_d(n_i)·Δn)`, `G_d(n) = G_d(n0)·(n/n0)^−2`,
//! n0 = 0.1 cycles/m, `G_d(n0) = 16·10⁻⁶·4^(k−1)` m³ for class k = 1…8 (A…H). Phases
//! `φ_i = 2π·u_i`, u_i the i-th output of SplitMix64 seeded with `road.seed` (as a 64-bit
//! two's-complement integer), mapped to [0, 1) as `(x >> 11)·2⁻⁵³`. Fade-in
//! `w(s) = ½·(1 − cos(π·s/1 m))` for s < 1 m. Rate `ż_r = v·dz_r/ds`.
//!
//! Evaluation. A direct sum costs 500 cosines per call. Instead the sum Σ and its first two
//! derivatives are tabulated at nodes s_j = j·h (h = 3 cm) and interpolated with quintic
//! Hermite polynomials, whose error is at most `h⁶/46080·max|Σ⁽⁶⁾|`: below 0.5 µm even for
//! class H (where the sixth derivative peaks near 3·10⁷ m/m⁶; 0.37 µm measured over 10⁵
//! points). Nodes are streamed into a
//! fixed ring buffer ahead of the integration (never inside the right-hand side): each node
//! advances every harmonic by a rotation, and the rotations restart from exact `sin_cos`
//! values every 256 nodes, so that a node's value depends on its index only. (The rotation
//! and the sums compile to packed SSE2; 2.5 cm → 3 cm spacing and reseeding every 256
//! instead of 64 nodes cut the fill from 31 to 20 µs per metre of road.) The table is
//! therefore a cache: a saved and restored state, or a serialized one, gives the same bits.

use std::f64::consts::PI;

pub const HARMONICS: usize = 500;
const N_MIN: f64 = 0.05;
const N_MAX: f64 = 5.0;
const N0: f64 = 0.1;
/// node spacing (m)
pub const SPACING: f64 = 0.03;
/// nodes held in the ring buffer (30.7 m of road)
pub const CAPACITY: usize = 1024;
/// nodes between exact re-seeds of the rotations (rounding drift stays near 256 ulp)
const RESEED: i64 = 256;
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
    16e-6 * 4f64.powi(class - 1)
}

/// The road's harmonics and the table of its sum.
#[derive(Clone, Debug, PartialEq)]
pub struct RandomRoad {
    amplitude: [f64; HARMONICS],
    /// wavenumber 2π·n_i (rad/m)
    wavenumber: [f64; HARMONICS],
    phase: [f64; HARMONICS],
    /// rotation per node, cos and sin of 2π·n_i·h
    step_cos: [f64; HARMONICS],
    step_sin: [f64; HARMONICS],
    /// running rotation state at node `gen_next`
    cos: [f64; HARMONICS],
    sin: [f64; HARMONICS],
    gen_next: i64,
    /// ring of (Σ, Σ', Σ'') at nodes [first, next)
    ring: Box<[[f64; 3]; CAPACITY]>,
    first: i64,
    next: i64,
}

impl RandomRoad {
    pub fn new(class: i32, seed: i32) -> Self {
        let dn = (N_MAX - N_MIN) / HARMONICS as f64;
        let g0 = class_psd(class);
        let mut state = seed as i64 as u64;
        let mut r = RandomRoad {
            amplitude: [0.0; HARMONICS],
            wavenumber: [0.0; HARMONICS],
            phase: [0.0; HARMONICS],
            step_cos: [0.0; HARMONICS],
            step_sin: [0.0; HARMONICS],
            cos: [0.0; HARMONICS],
            sin: [0.0; HARMONICS],
            gen_next: i64::MIN,
            ring: Box::new([[0.0; 3]; CAPACITY]),
            first: 0,
            next: 0,
        };
        for i in 0..HARMONICS {
            let n = N_MIN + (i as f64 + 0.5) * dn;
            r.amplitude[i] = (2.0 * g0 * (n / N0).powi(-2) * dn).sqrt();
            r.wavenumber[i] = 2.0 * PI * n;
            r.phase[i] = 2.0 * PI * ((splitmix64(&mut state) >> 11) as f64 * (1.0 / (1u64 << 53) as f64));
            let (s, c) = (r.wavenumber[i] * SPACING).sin_cos();
            r.step_cos[i] = c;
            r.step_sin[i] = s;
        }
        r
    }

    /// The exact sum Σ(s) and dΣ/ds, without the fade-in (the reference for the table).
    pub fn exact_sum(&self, s: f64) -> (f64, f64) {
        let (mut z, mut dz) = (0.0, 0.0);
        for i in 0..HARMONICS {
            let (sn, cs) = (self.wavenumber[i] * s + self.phase[i]).sin_cos();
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

    /// Set the rotation state to node j by exact evaluation.
    fn seed_at(&mut self, j: i64) {
        let s = j as f64 * SPACING;
        for i in 0..HARMONICS {
            let (sn, cs) = (self.wavenumber[i] * s + self.phase[i]).sin_cos();
            self.cos[i] = cs;
            self.sin[i] = sn;
        }
        self.gen_next = j;
    }

    /// (Σ, Σ', Σ'') at node j, advancing the rotation state to j + 1. Node values depend on
    /// j only: the rotation restarts exactly at multiples of RESEED.
    fn generate(&mut self, j: i64) -> [f64; 3] {
        if j != self.gen_next || j % RESEED == 0 {
            let base = j.div_euclid(RESEED) * RESEED;
            self.seed_at(base);
            while self.gen_next < j {
                self.rotate();
            }
        }
        let (mut z, mut dz, mut ddz) = (0.0, 0.0, 0.0);
        for i in 0..HARMONICS {
            let a = self.amplitude[i];
            let k = self.wavenumber[i];
            z += a * self.cos[i];
            dz -= a * k * self.sin[i];
            ddz -= a * k * k * self.cos[i];
        }
        self.rotate();
        [z, dz, ddz]
    }

    fn rotate(&mut self) {
        for i in 0..HARMONICS {
            let (c, s) = (self.cos[i], self.sin[i]);
            self.cos[i] = c * self.step_cos[i] - s * self.step_sin[i];
            self.sin[i] = s * self.step_cos[i] + c * self.step_sin[i];
        }
        self.gen_next += 1;
    }

    /// Node index range needed for distances [s_lo, s_hi].
    fn span(s_lo: f64, s_hi: f64) -> (i64, i64) {
        ((s_lo.max(0.0) / SPACING).floor() as i64, (s_hi.max(0.0) / SPACING).floor() as i64 + 1)
    }

    /// Largest distance that can be tabulated from s_lo in one window (m).
    pub fn reach(s_lo: f64) -> f64 {
        let (j0, _) = Self::span(s_lo, s_lo);
        // one node of margin against rounding in the caller's distance
        (j0 + CAPACITY as i64 - 3) as f64 * SPACING
    }

    /// Make the table cover [s_lo, s_hi] (s_hi ≤ reach(s_lo)).
    pub fn ensure(&mut self, s_lo: f64, s_hi: f64) {
        let (j0, j1) = Self::span(s_lo, s_hi);
        debug_assert!(j1 - j0 < CAPACITY as i64);
        if j0 < self.first || j0 > self.next {
            // a jump (or the first use): start the window at j0
            self.first = j0;
            self.next = j0;
        }
        while self.next <= j1 {
            self.push();
        }
    }

    fn push(&mut self) {
        let node = self.generate(self.next);
        self.ring[self.next.rem_euclid(CAPACITY as i64) as usize] = node;
        self.next += 1;
        if self.next - self.first > CAPACITY as i64 {
            self.first = self.next - CAPACITY as i64;
        }
    }

    /// The window's node range, for the FMU state.
    pub fn window(&self) -> (i64, i64) {
        (self.first, self.next)
    }

    /// Rebuild a window (after deserialisation): node values depend on their index only.
    pub fn restore_window(&mut self, first: i64, next: i64) {
        self.first = first;
        self.next = first;
        while self.next < next {
            self.push();
        }
    }

    /// z_r(s) and dz_r/ds from the table (s inside the window, s ≥ 0).
    #[inline]
    pub fn at(&self, s: f64) -> (f64, f64) {
        let x = s / SPACING;
        let j = x.floor() as i64;
        if j < self.first || j + 1 >= self.next {
            // outside the window: exact (never on the hot path; keeps a wrong window correct)
            return self.exact(s);
        }
        let p = &self.ring[(j.rem_euclid(CAPACITY as i64)) as usize];
        let q = &self.ring[((j + 1).rem_euclid(CAPACITY as i64)) as usize];
        let t = x - j as f64;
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

/// Apply the 1 m fade-in `w(s) = ½(1 − cos πs)` to (Σ, Σ').
#[inline]
fn fade(s: f64, z: f64, dz: f64) -> (f64, f64) {
    if s >= 1.0 {
        return (z, dz);
    }
    let (sn, cs) = (PI * s).sin_cos();
    let w = 0.5 * (1.0 - cs);
    let dw = 0.5 * PI * sn;
    (w * z, dw * z + w * dz)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix64_reference_values() {
        // SplitMix64 seeded with 0 (the reference implementation's first outputs)
        let mut s = 0u64;
        assert_eq!(splitmix64(&mut s), 0xE220_A839_7B1D_CDAF);
        assert_eq!(splitmix64(&mut s), 0x6E78_9E6A_A1B9_65F4);
    }

    /// Table against the exact sum: 10⁵ random points within 1 µm (class H, the worst, and D).
    #[test]
    fn table_matches_the_exact_profile_within_a_micrometre() {
        for class in [4, 8] {
            let mut road = RandomRoad::new(class, 7);
            let mut state = 12345u64;
            let mut worst: f64 = 0.0;
            let mut worst_rate: f64 = 0.0;
            let mut s = 0.0;
            let mut count = 0;
            while count < 100_000 {
                // walk forward in windows, sampling each at random points
                let hi = RandomRoad::reach(s).min(s + 20.0);
                road.ensure(s, hi);
                for _ in 0..1000 {
                    let u = (splitmix64(&mut state) >> 11) as f64 / (1u64 << 53) as f64;
                    let x = s + u * (hi - s);
                    let (z, dz) = road.at(x);
                    let (ze, dze) = road.exact(x);
                    worst = worst.max((z - ze).abs());
                    worst_rate = worst_rate.max((dz - dze).abs());
                    count += 1;
                }
                s = hi;
            }
            assert!(worst < 1e-6, "class {class}: table error {worst} m");
            assert!(worst_rate < 1e-4, "class {class}: slope error {worst_rate}");
        }
    }

    #[test]
    fn node_values_do_not_depend_on_the_path() {
        let mut a = RandomRoad::new(4, 1);
        let mut b = RandomRoad::new(4, 1);
        a.ensure(0.0, 20.0);
        a.ensure(20.0, 40.0);
        b.ensure(30.0, 40.0);
        for x in [30.01, 33.3, 39.97] {
            assert_eq!(a.at(x), b.at(x));
        }
    }
}
