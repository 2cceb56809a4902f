//! Ride-comfort filters driven by the hull acceleration (docs/model.md §7).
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
//! Each second-order section `(b2·s² + b1·s + b0)/(s² + a1·s + a0)` is kept for the
//! transfer functions (and, in the tests, in controllable canonical form as an independent
//! realisation).
//!
//! How they are integrated: both cascades are strictly proper with distinct poles, so each
//! is the sum of its partial fractions, `H(s) = Σ_k r_k/(s − λ_k)`: modal states
//! `ξ_k' = λ_k·ξ_k + a` with output `Σ_k Re(r_k·ξ_k)` (a conjugate pair is one complex state
//! counted twice). The Wk band limit at 100 Hz (λ = −444 ± 444i s⁻¹) is stiff for an explicit
//! method: integrated with the mechanics it held DOPRI5's step near 5 ms at rest. Instead
//! the modes are advanced exactly over each accepted step of the mechanics, with the hull
//! acceleration over the step given as a cubic in σ = (t − t0)/h (the derivative of the
//! solver's continuous extension of ż), by exponential time differencing:
//!
//! `ξ(t0 + h) = e^{λh}·ξ(t0) + h·Σ_j j!·d_j·φ_{j+1}(λh)`, for `a = Σ_j d_j·σ^j`,
//!
//! with `φ_0(z) = e^z`, `φ_{k+1}(z) = (φ_k(z) − 1/k!)/z` — exact for the cubic input, stable
//! for any step. The running integrals ∫aw², ∫aw⁴, ∫y_ap² integrate exactly the square
//! (fourth power) of each signal's cubic Hermite interpolant over the step, from its values
//! and rates (the modal derivatives) at the ends (`integrals`): order 4, never negative,
//! non-decreasing inside a step.

use crate::math;
use nalgebra::Complex;
use std::f64::consts::{PI, SQRT_2};

type C = Complex<f64>;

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
    /// Output y and state derivative for input u (the tests' canonical realisation).
    #[cfg(test)]
    fn run(&self, x: &[f64], u: f64, dx: &mut [f64]) -> f64 {
        dx[0] = x[1];
        dx[1] = -self.a0 * x[0] - self.a1 * x[1] + u;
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

/// Number of modes: Wk (4 conjugate pairs) and absorbed power (a real pole and a pair).
pub const MODES: usize = 6;
const WK_MODES: usize = 4;

/// One partial fraction: `ξ' = λ·ξ + u`, contributing `weight·Re(residue·ξ)` to the output
/// (weight 2 for a conjugate pair, 1 for a real pole).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mode {
    pub pole: C,
    pub residue: C,
    pub weight: f64,
}

/// Partial fractions of a cascade of monic-denominator sections `num_k(s)/den_k(s)` (each
/// given by its numerator coefficients, highest power first, and its poles), scaled by
/// `gain`: `r_k = gain·Π num(λ_k) / Π_{j≠k}(λ_k − λ_j)`. Poles must be distinct.
fn partial_fractions<const M: usize>(sections: &[(Vec<f64>, Vec<C>)], gain: f64) -> [Mode; M] {
    let poles: Vec<C> = sections.iter().flat_map(|(_, p)| p.iter().copied()).collect();
    let numerator = |s: C| sections.iter().map(|(n, _)| n.iter().fold(C::new(0.0, 0.0), |acc, &c| acc * s + c)).product::<C>();
    let mut modes = [Mode { pole: C::new(0.0, 0.0), residue: C::new(0.0, 0.0), weight: 0.0 }; M];
    let mut m = 0;
    for (k, &p) in poles.iter().enumerate() {
        if p.im < 0.0 {
            continue; // the conjugate of a pair already counted
        }
        let den: C = poles.iter().enumerate().filter(|&(j, _)| j != k).map(|(_, &q)| p - q).product();
        modes[m] = Mode { pole: p, residue: numerator(p) * gain / den, weight: if p.im > 0.0 { 2.0 } else { 1.0 } };
        m += 1;
    }
    assert_eq!(m, M, "mode count");
    modes
}

/// Poles of `s² + a1·s + a0`.
fn quadratic_poles(a1: f64, a0: f64) -> Vec<C> {
    let disc = a1 * a1 - 4.0 * a0;
    if disc < 0.0 {
        let im = (-disc).sqrt() / 2.0;
        vec![C::new(-a1 / 2.0, im), C::new(-a1 / 2.0, -im)]
    } else {
        let r = disc.sqrt();
        vec![C::new((-a1 + r) / 2.0, 0.0), C::new((-a1 - r) / 2.0, 0.0)]
    }
}

/// 1/(k + 1), k = 0 … 12: the integrals of σ^k over [0, 1].
const RECIPROCALS: [f64; 13] = {
    let mut r = [1.0; 13];
    let mut k = 1;
    while k < 13 {
        r[k] = 1.0 / (k + 1) as f64;
        k += 1;
    }
    r
};

const INV_FACT: [f64; 19] = {
    let mut f = [1.0; 19];
    let mut k = 1;
    while k < 19 {
        f[k] = f[k - 1] / k as f64;
        k += 1;
    }
    f
};

/// φ_0(z) … φ_4(z). For |z| < 1 φ_4 from its Taylor series `Σ z^n/(n+4)!` and the stable
/// downward recursion `φ_k = 1/k! + z·φ_{k+1}`; otherwise e^z and the upward recursion.
#[inline]
fn phi(z: C) -> [C; 5] {
    if z.norm_sqr() < 1.0 {
        phi_series(z)
    } else {
        phi_recursion(z)
    }
}

#[inline]
fn phi_series(z: C) -> [C; 5] {
    // terms n = 0 … N of Σ z^n/(n+4)!, N by |z| so that the first term left out is below
    // 1e-17·φ_4: |z| < 0.1 → 8, < 0.3 → 11, < 1 → 14
    let r2 = z.norm_sqr();
    if r2 < 0.01 {
        phi_series_to::<8>(z)
    } else if r2 < 0.09 {
        phi_series_to::<11>(z)
    } else {
        phi_series_to::<14>(z)
    }
}

#[inline(always)]
fn phi_series_to<const LAST: usize>(z: C) -> [C; 5] {
    let mut p4 = C::new(INV_FACT[LAST + 4], 0.0);
    for n in (0..LAST).rev() {
        p4 = p4 * z + INV_FACT[n + 4];
    }
    let p3 = p4 * z + INV_FACT[3];
    let p2 = p3 * z + INV_FACT[2];
    let p1 = p2 * z + 1.0;
    [p1 * z + 1.0, p1, p2, p3, p4]
}

#[inline]
fn phi_recursion(z: C) -> [C; 5] {
    // e^z: one sin_cos (num-complex's exp takes sin and cos apart); 0 below e^-40
    let e = if z.re < -40.0 {
        C::new(0.0, 0.0)
    } else {
        let (s, c) = math::sin_cos(z.im);
        let r = math::exp(z.re);
        C::new(r * c, r * s)
    };
    let zi = z.inv();
    let p1 = (e - 1.0) * zi;
    let p2 = (p1 - 1.0) * zi;
    let p3 = (p2 - INV_FACT[2]) * zi;
    [e, p1, p2, p3, (p3 - INV_FACT[3]) * zi]
}

/// The filters' state: the modal states and the running integrals.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RideState {
    pub modes: [C; MODES],
    /// ∫aw² dt, ∫aw⁴ dt, ∫y_ap² dt
    pub aw2: f64,
    pub aw4: f64,
    pub ap2: f64,
    /// the hull acceleration at this state's instant and (aw, aw', y_ap, y_ap') there, as
    /// computed by the step that ended here (the next step reuses them when its
    /// acceleration starts from the same value)
    pub a: f64,
    pub rates: [f64; 4],
}

impl RideState {
    pub const REST: RideState = RideState { modes: [C::new(0.0, 0.0); MODES], aw2: 0.0, aw4: 0.0, ap2: 0.0, a: 0.0, rates: [0.0; 4] };
}

/// The filters over the last accepted step of the mechanics: the states at its start and
/// end, and the acceleration cubic that drove them, so that the states can be read at any
/// instant inside it (dense output).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RideTrack {
    pub start: RideState,
    pub end: RideState,
    pub t_start: f64,
    pub t_end: f64,
    pub h: f64,
    /// the hull acceleration over the step: `d0 + d1·σ + d2·σ² + d3·σ³` (m/s²)
    pub input: [f64; 4],
}

/// The φ-functions `φ_0 … φ_4(p·h)` of every mode for one step length h. Steps of one length
/// follow each other (a fixed communication step taken in one internal step, RK4), and
/// their exponentials are the larger part of a filter step. A cache, not a value: any two
/// compare equal, and it is rebuilt when the length changes by more than the times'
/// rounding (4 ulps of the step's end time: a mismatch of that size is a shift of the
/// step's end within the resolution of time itself).
#[derive(Clone, Copy)]
pub struct PhiCache {
    h: f64,
    phis: [[C; 5]; MODES],
}

impl PhiCache {
    pub const EMPTY: PhiCache = PhiCache { h: f64::NAN, phis: [[C::new(0.0, 0.0); 5]; MODES] };
}

impl PartialEq for PhiCache {
    fn eq(&self, _: &PhiCache) -> bool {
        true
    }
}

impl std::fmt::Debug for PhiCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("PhiCache")
    }
}

impl RideTrack {
    /// Filters at `state` at time t (no step yet).
    pub fn at_rest(t: f64, state: RideState) -> RideTrack {
        RideTrack { start: state, end: state, t_start: t, t_end: t, h: 0.0, input: [0.0; 4] }
    }

    /// One more accepted step [t0, t1] of length h (t1 = t0 + h, or the exact landing time),
    /// with the φ-functions from `phis` (rebuilt there when the length changed).
    #[inline]
    pub fn push(&mut self, f: &RideFilters, t0: f64, h: f64, t1: f64, input: [f64; 4], phis: &mut PhiCache) {
        debug_assert!(t0 == self.t_end, "steps are contiguous: {t0} vs {}", self.t_end);
        self.start = self.end;
        // step lengths that differ by the rounding of the times (t1 − t0 of a fixed
        // communication step) are one length: the difference is below what time resolves
        if !((phis.h - h).abs() <= 4.0 * f64::EPSILON * t1.abs().max(h)) {
            *phis = PhiCache { h, phis: f.phis(h) };
        }
        self.end = f.advance_with(&self.start, h, &input, &phis.phis);
        self.t_start = t0;
        self.t_end = t1;
        self.h = h;
        self.input = input;
    }

    /// The filters at time t inside the last step (its end, when t is the end).
    pub fn at(&self, f: &RideFilters, t: f64) -> RideState {
        if t >= self.t_end || self.h <= 0.0 {
            return self.end;
        }
        if t <= self.t_start {
            return self.start;
        }
        let theta = (t - self.t_start) / self.h;
        let d = &self.input;
        let part = [d[0], d[1] * theta, d[2] * theta * theta, d[3] * theta * theta * theta];
        let mut x = f.advance(&self.start, theta * self.h, &part);
        // the running integrals inside the step follow the step's own interpolant, so that
        // they grow monotonically from the start's values to the end's
        let r0 = f.start_rates(&self.start, d[0]);
        let [daw2, _, dap2] = integrals(self.h, &r0, &self.end.rates, theta);
        x.aw2 = (self.start.aw2 + daw2).min(self.end.aw2);
        x.ap2 = (self.start.ap2 + dap2).min(self.end.ap2);
        // ∫aw⁴, the vibration dose, inside a step: linear between the step's ends, so that
        // it never falls between two readings. The interpolant's own integral rises with θ,
        // but its rounding need not; θ·Δ and S + θ·Δ are monotone in θ under any rounding.
        x.aw4 = (self.start.aw4 + theta * (self.end.aw4 - self.start.aw4)).min(self.end.aw4);
        x
    }
}

/// The running integrals' increments over the first fraction θ of a step of length h:
/// `∫aw² dt`, `∫aw⁴ dt`, `∫y_ap² dt`, each signal taken as the cubic Hermite interpolant q
/// of its values and rates at the step's ends (`[f, f', g, g']` at the start and the end),
/// and q², q⁴ integrated exactly. Of order 4 like the end-corrected trapezoid, and, unlike
/// it, the integral of a square: never negative, and non-decreasing in θ up to the rounding
/// of the polynomial's evaluation.
#[inline]
pub fn integrals(h: f64, start: &[f64; 4], end: &[f64; 4], theta: f64) -> [f64; 3] {
    let hermite = |f0: f64, df0: f64, f1: f64, df1: f64| {
        let (d0, d1) = (h * df0, h * df1);
        [f0, d0, -3.0 * f0 - 2.0 * d0 + 3.0 * f1 - d1, 2.0 * f0 + d0 - 2.0 * f1 + d1]
    };
    // the products of a polynomial with itself, each pair of distinct terms once, doubled
    fn square<const M: usize, const P: usize>(q: &[f64; M]) -> [f64; P] {
        let mut p = [0.0; P];
        for i in 0..M {
            p[2 * i] += q[i] * q[i];
            for j in i + 1..M {
                p[i + j] += 2.0 * (q[i] * q[j]);
            }
        }
        p
    }
    // ∫₀^θ Σ c_k σ^k dσ by Horner's rule, dividing by k + 1 as a product with its reciprocal
    fn integral<const M: usize>(c: &[f64; M], theta: f64) -> f64 {
        let mut acc = 0.0;
        for k in (0..M).rev() {
            acc = acc * theta + c[k] * RECIPROCALS[k];
        }
        (acc * theta).max(0.0)
    }
    let q = hermite(start[0], start[1], end[0], end[1]);
    let q2: [f64; 7] = square(&q);
    let q4: [f64; 13] = square(&q2);
    let y = hermite(start[2], start[3], end[2], end[3]);
    let y2: [f64; 7] = square(&y);
    [h * integral(&q2, theta), h * integral(&q4, theta), h * integral(&y2, theta)]
}

/// The two filter cascades of docs/model.md §7.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RideFilters {
    /// Wk sections, applied in this order: H_t, H_s, H_h, H_l (H_l last: strictly proper)
    pub wk: [Biquad; 4],
    /// absorbed power: first-order 14.5·s/(s + 63), then (s + 44)/(s² + 24·s + 750)
    pub ap_pole: f64,
    pub ap_gain: f64,
    pub ap: Biquad,
    /// both cascades in modal form (`modes()`), used to integrate them
    pub modal: [Mode; MODES],
    /// per mode, `weight·residue` and `weight·residue·pole`: a mode's share of its output is
    /// `Re(g·ξ)` and of the output's rate `Re(g_λ·ξ) + Re(g)·a`
    pub gains: [C; MODES],
    pub rate_gains: [C; MODES],
    /// `Σ weight·Re(residue)` over each cascade's modes (Wk, absorbed power): how the rates
    /// of aw and y_ap change with the acceleration at an instant
    pub input_gains: [f64; 2],
}

/// m/s² to ft/s²
pub const FOOT: f64 = 0.3048;

impl Default for RideFilters {
    fn default() -> Self {
        let w = |f: f64| 2.0 * PI * f;
        let (w1, w2, w3, w4, w5, w6) = (w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35));
        let q1 = 1.0 / SQRT_2;
        let (q4, q5, q6) = (0.63, 0.91, 0.91);
        let mut f = RideFilters {
            wk: [
                Biquad { b2: 0.0, b1: w4 * w4 / w3, b0: w4 * w4, a1: w4 / q4, a0: w4 * w4 },
                Biquad { b2: 1.0, b1: w5 / q5, b0: w5 * w5, a1: w6 / q6, a0: w6 * w6 },
                Biquad { b2: 1.0, b1: 0.0, b0: 0.0, a1: w1 / q1, a0: w1 * w1 },
                Biquad { b2: 0.0, b1: 0.0, b0: w2 * w2, a1: w2 / q1, a0: w2 * w2 },
            ],
            ap_pole: 63.0,
            ap_gain: 14.5,
            ap: Biquad { b2: 0.0, b1: 1.0, b0: 44.0, a1: 24.0, a0: 750.0 },
            modal: [Mode { pole: C::new(0.0, 0.0), residue: C::new(0.0, 0.0), weight: 0.0 }; MODES],
            gains: [C::new(0.0, 0.0); MODES],
            rate_gains: [C::new(0.0, 0.0); MODES],
            input_gains: [0.0; 2],
        };
        f.modal = f.modes();
        for (k, m) in f.modal.iter().enumerate() {
            f.gains[k] = m.residue * m.weight;
            f.rate_gains[k] = m.residue * m.pole * m.weight;
            f.input_gains[usize::from(k >= WK_MODES)] += f.gains[k].re;
        }
        f
    }
}

impl RideFilters {
    /// Derivatives of the cascade states (controllable canonical form, 11 states) for hull
    /// acceleration `a` (m/s²); returns (aw, y_ap). An independent realisation of the same
    /// transfer functions, for the tests of the modal form (not in the shipped library).
    #[cfg(test)]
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

    /// The modal form of both cascades (Wk first, then the absorbed-power filter with the
    /// m/s² → ft/s² conversion folded into its residues).
    pub fn modes(&self) -> [Mode; MODES] {
        let wk: Vec<(Vec<f64>, Vec<C>)> = self.wk.iter().map(|b| (vec![b.b2, b.b1, b.b0], quadratic_poles(b.a1, b.a0))).collect();
        let wk: [Mode; WK_MODES] = partial_fractions(&wk, 1.0);
        let ap_first = (vec![self.ap_gain, 0.0], vec![C::new(-self.ap_pole, 0.0)]);
        let ap_second = (vec![self.ap.b2, self.ap.b1, self.ap.b0], quadratic_poles(self.ap.a1, self.ap.a0));
        let ap: [Mode; MODES - WK_MODES] = partial_fractions(&[ap_first, ap_second], 1.0 / FOOT);
        let mut all = [wk[0]; MODES];
        all[..WK_MODES].copy_from_slice(&wk);
        all[WK_MODES..].copy_from_slice(&ap);
        all
    }

    /// (aw, y_ap) of a filter state.
    #[inline]
    pub fn outputs(&self, x: &RideState) -> (f64, f64) {
        let o = self.outputs_and_rates(&x.modes, 0.0);
        (o[0], o[2])
    }

    /// (aw, y_ap) and their time derivatives, for hull acceleration `a` at that instant:
    /// `Σ Re(g_k·ξ_k)` and `Σ Re(g_λ,k·ξ_k) + a·Σ Re(g_k)` over each cascade's modes.
    #[inline]
    fn outputs_and_rates(&self, x: &[C; MODES], a: f64) -> [f64; 4] {
        let mut o = [0.0; 4];
        for (k, &xi) in x.iter().enumerate() {
            let (g, gl) = (self.gains[k], self.rate_gains[k]);
            let j = if k < WK_MODES { 0 } else { 2 };
            o[j] += g.re * xi.re - g.im * xi.im;
            o[j + 1] += gl.re * xi.re - gl.im * xi.im;
        }
        o[1] += a * self.input_gains[0];
        o[3] += a * self.input_gains[1];
        o
    }

    /// The filters after a time h driven by `a(t0 + σh) = d0 + d1·σ + d2·σ² + d3·σ³`:
    /// exact for the modes (exponential time differencing), order 4 for the integrals.
    #[inline]
    pub fn advance(&self, x: &RideState, h: f64, d: &[f64; 4]) -> RideState {
        self.advance_with(x, h, d, &self.phis(h))
    }

    /// `φ_0 … φ_4(p·h)` of every mode.
    #[inline]
    pub fn phis(&self, h: f64) -> [[C; 5]; MODES] {
        let mut out = [[C::new(0.0, 0.0); 5]; MODES];
        for (k, m) in self.modal.iter().enumerate() {
            out[k] = phi(m.pole * h);
        }
        out
    }

    /// `advance`, with the φ-functions of h given (`phis`).
    #[inline]
    pub fn advance_with(&self, x: &RideState, h: f64, d: &[f64; 4], phis: &[[C; 5]; MODES]) -> RideState {
        let mut modes = [C::new(0.0, 0.0); MODES];
        for (k, _) in self.modal.iter().enumerate() {
            let p = &phis[k];
            let forced = p[1] * d[0] + p[2] * d[1] + p[3] * (2.0 * d[2]) + p[4] * (6.0 * d[3]);
            modes[k] = p[0] * x.modes[k] + forced * h;
        }
        let a1 = d[0] + d[1] + d[2] + d[3];
        let start = self.start_rates(x, d[0]);
        let end = self.outputs_and_rates(&modes, a1);
        let [aw2, aw4, ap2] = integrals(h, &start, &end, 1.0);
        RideState { modes, aw2: x.aw2 + aw2, aw4: x.aw4 + aw4, ap2: x.ap2 + ap2, a: a1, rates: end }
    }

    /// (aw, aw', y_ap, y_ap') at a state where the hull acceleration is `a`, from the ones
    /// the step that ended there computed.
    #[inline]
    fn start_rates(&self, x: &RideState, a: f64) -> [f64; 4] {
        // the rates are affine in the acceleration (`outputs_and_rates`): move them by the
        // change of acceleration rather than sum the modes again
        let da = a - x.a;
        let r = x.rates;
        if da == 0.0 {
            r
        } else {
            [r[0], r[1] + da * self.input_gains[0], r[2], r[3] + da * self.input_gains[1]]
        }
    }

    /// |Wk(j2πf)|
    pub fn wk_magnitude(&self, f: f64) -> f64 {
        let w = 2.0 * PI * f;
        self.wk
            .iter()
            .map(|s| {
                let (re, im) = s.gain(w);
                math::hypot(re, im)
            })
            .product()
    }

    /// |H_ap(j2πf)| in W per (ft/s²)² of amplitude-squared… i.e. |H| of the absorbed-power filter.
    pub fn absorbed_power_magnitude(&self, f: f64) -> f64 {
        let w = 2.0 * PI * f;
        let first = self.ap_gain * w / (w * w + self.ap_pole * self.ap_pole).sqrt();
        let (re, im) = self.ap.gain(w);
        first * math::hypot(re, im)
    }
}

// ---- FMU states ---------------------------------------------------------------------------

use fmu_common::persist::{Persist, Reader, Refused, Writer};

/// The modes as (re, im) pairs, then the integrals and the rates.
impl Persist for RideState {
    fn write(&self, w: &mut Writer) {
        for m in &self.modes {
            (m.re, m.im).write(w);
        }
        [self.aw2, self.aw4, self.ap2, self.a].write(w);
        self.rates.write(w);
    }
    fn read(r: &mut Reader<'_>) -> Result<Self, Refused> {
        let mut s = RideState::REST;
        for m in s.modes.iter_mut() {
            let (re, im) = <(f64, f64)>::read(r)?;
            *m = C::new(re, im);
        }
        [s.aw2, s.aw4, s.ap2, s.a] = Persist::read(r)?;
        s.rates = Persist::read(r)?;
        Ok(s)
    }
}

fmu_common::persist_fields!(RideTrack { start, end, t_start, t_end, h, input });

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::Worst;

    /// ISO 2631-1:1997 Table 3 values of Wk (factor ×1000, three digits), at a few
    /// one-third-octave bands: the transfer function is within one unit of the table's last
    /// digit (16 Hz: 768.7 against 768).
    #[test]
    fn wk_matches_the_iso_table_to_one_unit_of_its_last_digit() {
        let f = RideFilters::default();
        for (freq, table) in [(0.5, 418.0), (1.0, 482.0), (2.0, 531.0), (4.0, 967.0), (8.0, 1036.0), (16.0, 768.0)] {
            let m = 1000.0 * f.wk_magnitude(freq);
            assert!((m - table).abs() <= 1.0, "Wk({freq} Hz) = {m} vs table {table}");
        }
    }

    /// A constant input settles to zero in Wk (high pass) and in the absorbed-power filter.
    #[test]
    fn filters_block_dc() {
        let f = RideFilters::default();
        assert!(f.wk_magnitude(1e-6) < 1e-9);
        assert!(f.absorbed_power_magnitude(1e-6) < 1e-6);
    }

    /// The modal form has the transfer functions of the cascades (products of the sections'
    /// gains): both ways of writing the filters agree to rounding from 0.05 to 500 Hz.
    #[test]
    fn modal_form_has_the_cascade_transfer_functions() {
        let f = RideFilters::default();
        for k in 0..=80 {
            let freq = 0.05 * 10f64.powf(k as f64 / 20.0);
            let s = C::new(0.0, 2.0 * PI * freq);
            let modal = |range: std::ops::Range<usize>| -> C {
                f.modal[range].iter().map(|m| if m.weight == 2.0 { m.residue / (s - m.pole) + m.residue.conj() / (s - m.pole.conj()) } else { m.residue / (s - m.pole) }).sum()
            };
            let wk = modal(0..WK_MODES).norm();
            let ap = modal(WK_MODES..MODES).norm() * FOOT;
            assert!((wk - f.wk_magnitude(freq)).abs() <= 1e-12 * f.wk_magnitude(freq).max(1e-6), "{freq} Hz: {wk} vs {}", f.wk_magnitude(freq));
            assert!((ap - f.absorbed_power_magnitude(freq)).abs() <= 1e-12 * f.absorbed_power_magnitude(freq).max(1e-6), "{freq} Hz: {ap}");
        }
    }

    /// The modal form against the transfer functions as complex numbers, phase included:
    /// Wk as ISO 2631-1:1997 Annex A writes it (H_h·H_l·H_t·H_s with f1 = 0.4, f2 = 100,
    /// f3 = f4 = 12.5, Q4 = 0.63, f5 = 2.37, Q5 = 0.91, f6 = 3.35, Q6 = 0.91 Hz, written out
    /// here), and the absorbed-power filter 14.5·s/(s + 63)·(s + 44)/(s² + 24·s + 750)
    /// (docs/ride.md, in ft/s²). A magnitude test cannot see a zero reflected into the right
    /// half plane, which changes the phase only.
    #[test]
    fn modal_form_has_the_iso_transfer_functions_phase_included() {
        let f = RideFilters::default();
        let w = |hz: f64| 2.0 * PI * hz;
        let (w1, w2, w3, w4, w5, w6) = (w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35));
        let (q1, q2, q4, q5, q6) = (std::f64::consts::FRAC_1_SQRT_2, std::f64::consts::FRAC_1_SQRT_2, 0.63, 0.91, 0.91);
        let iso = |s: C| {
            let hh = s * s / (s * s + s * (w1 / q1) + w1 * w1);
            let hl = C::new(w2 * w2, 0.0) / (s * s + s * (w2 / q2) + w2 * w2);
            let ht = (s + w3) / (s * s + s * (w4 / q4) + w4 * w4) * (w4 * w4 / w3);
            // the upward step, (ω5/ω6)² at DC as ISO writes it (Table 3: Wk(0.1 Hz) = 31.2 ‰)
            let hs = (s * s + s * (w5 / q5) + w5 * w5) / (s * s + s * (w6 / q6) + w6 * w6);
            hh * hl * ht * hs
        };
        let absorbed = |s: C| s * 14.5 / (s + 63.0) * (s + 44.0) / (s * s + s * 24.0 + 750.0);
        for k in 0..=60 {
            let freq = 0.1 * 10f64.powf(k as f64 / 20.0);
            let s = C::new(0.0, 2.0 * PI * freq);
            let modal = |range: std::ops::Range<usize>| -> C {
                f.modal[range].iter().map(|m| if m.weight == 2.0 { m.residue / (s - m.pole) + m.residue.conj() / (s - m.pole.conj()) } else { m.residue / (s - m.pole) }).sum()
            };
            let (wk, want) = (modal(0..WK_MODES), iso(s));
            assert!((wk - want).norm() <= 1e-9 * want.norm().max(1e-6), "Wk at {freq} Hz: {wk} vs {want}");
            let (ap, want) = (modal(WK_MODES..MODES) * FOOT, absorbed(s));
            assert!((ap - want).norm() <= 1e-9 * want.norm().max(1e-6), "absorbed power at {freq} Hz: {ap} vs {want}");
        }
    }

    /// Inside a step the track is the step cut short: at t = t0 + θ·h the modes are those of
    /// one step of θ·h from the step's start driven by the same input polynomial restricted
    /// to it (σ' = σ/θ: coefficients d_k·θ^k), to rounding; the running integrals agree
    /// with that shorter step to its interpolation error and lie between the step's ends;
    /// the dose ∫aw⁴ is linear between them.
    #[test]
    fn inside_a_step_the_track_is_the_step_cut_short() {
        let f = RideFilters::default();
        let mut tr = RideTrack::at_rest(0.0, RideState::REST);
        let mut phis = PhiCache::EMPTY;
        let first = [0.5, 1.0, -0.7, 0.3];
        tr.push(&f, 0.0, 0.01, 0.01, first, &mut phis);
        // the second step starts from the first's end acceleration, 1.1 m/s²
        let second = [1.1, -0.4, 0.2, 0.05];
        tr.push(&f, 0.01, 0.002, 0.012, second, &mut phis);
        assert!(tr.start.aw4 > 0.0 && tr.end.aw4 > tr.start.aw4);
        for theta in [0.25, 0.5, 0.8] {
            let x = tr.at(&f, 0.01 + theta * 0.002);
            let part = [second[0], second[1] * theta, second[2] * theta * theta, second[3] * theta * theta * theta];
            let y = f.advance(&tr.start, theta * 0.002, &part);
            for (a, b) in x.modes.iter().zip(&y.modes) {
                assert!((a - b).norm() <= 1e-12 * b.norm().max(1e-9), "θ = {theta}: mode {a} vs {b}");
            }
            for (a, b, lo, hi) in [(x.aw2, y.aw2, tr.start.aw2, tr.end.aw2), (x.ap2, y.ap2, tr.start.ap2, tr.end.ap2)] {
                // two cubic interpolants of the same signal over 2 ms: measured at most
                // 1.8e-4 of the increment apart; bound 1e-3
                assert!((a - b).abs() <= 1e-3 * (b - lo), "θ = {theta}: integral {a} vs {b}");
                assert!(lo <= a && a <= hi);
            }
            let dose = tr.start.aw4 + theta * (tr.end.aw4 - tr.start.aw4);
            assert!((x.aw4 - dose).abs() <= 1e-15 * tr.end.aw4, "θ = {theta}: {} vs {dose}", x.aw4);
        }
    }

    /// φ functions: the Taylor branch and the recursion branch meet continuously at |z| = 1,
    /// and φ_1 matches (e^z − 1)/z where that is accurate.
    /// The φ-cache: a step of the cached length gives `advance`'s bits; a length that differs
    /// by the rounding of the times reuses the cache, within |p|·δh ≈ 2e-12 of the exact step
    /// (the fastest pole, 628 s⁻¹, times δh = 2 ulps of 7 s; bound 1e-11); another length
    /// rebuilds it (the exact step's bits again).
    #[test]
    fn the_phi_cache_is_exact_for_its_length_and_rebuilt_for_another() {
        let f = RideFilters::default();
        let input = [0.8, -0.3, 0.1, 0.02];
        let start = f.advance(&RideState::REST, 0.001, &[1.0, 0.0, 0.0, 0.0]);
        let step = |h: f64, t1: f64, phis: &mut PhiCache| {
            let mut tr = RideTrack::at_rest(t1 - h, start);
            tr.push(&f, t1 - h, h, t1, input, phis);
            tr.end
        };
        let mut phis = PhiCache::EMPTY;
        let (h, t1) = (1e-3, 7.0);
        let first = step(h, t1, &mut phis);
        assert_eq!(first, f.advance(&start, h, &input), "built for h: exact");
        assert_eq!(step(h, t1 + h, &mut phis), f.advance(&start, h, &input), "reused for h: exact");
        // h one ulp of t longer: within what time resolves, reused
        let h_ulp = h + 2.0 * f64::EPSILON * t1;
        let reused = step(h_ulp, t1, &mut phis);
        let exact = f.advance(&start, h_ulp, &input);
        for (a, b) in reused.modes.iter().zip(&exact.modes) {
            assert!((a - b).norm() <= 1e-11 * b.norm(), "{a} vs {b}");
        }
        // a different length: rebuilt, exact again
        assert_eq!(step(2e-3, t1, &mut phis), f.advance(&start, 2e-3, &input));
    }

    #[test]
    fn phi_branches_agree() {
        for arg in [0.0, 0.7, 1.6, 2.4, 3.1, -2.0] {
            let z = C::from_polar(1.0, arg);
            let (a, b) = (phi_series(z), phi_recursion(z));
            for k in 0..5 {
                assert!((a[k] - b[k]).norm() < 1e-13 * a[k].norm(), "φ_{k} at arg {arg}: {} vs {}", a[k], b[k]);
            }
        }
        let z = C::new(-0.3, 0.2);
        assert!((phi(z)[1] - (z.exp() - 1.0) / z).norm() < 1e-15);
        assert!((phi(z)[0] - z.exp()).norm() < 1e-15);
    }

    /// The shortened series agree with the full one (14 terms) to rounding.
    #[test]
    fn shortened_series_are_exact_to_rounding() {
        for r in [0.0999, 0.2999, 0.05, 0.2, 0.6, 0.999] {
            for arg in [0.0, 1.0, 2.2, 3.3] {
                let z = C::from_polar(r, arg);
                let (a, b) = (phi_series(z), phi_series_to::<14>(z));
                for k in 0..5 {
                    assert!((a[k] - b[k]).norm() <= 4e-16 * b[k].norm(), "φ_{k}({z}): {} vs {}", a[k], b[k]);
                }
            }
        }
    }

    /// Exponential time differencing against the cascade in canonical form (an independent
    /// realisation) integrated by RK4 at 1 µs: the modes driven by a sequence of cubic
    /// inputs over steps from 1 ms to 80 ms (the 100 Hz section is far outside RK4's
    /// stability at the long ones) give the same aw and y_ap.
    #[test]
    fn exact_update_matches_a_fine_reference() {
        let f = RideFilters::default();
        let mut x = RideState::REST;
        let mut canon = [0.0; 11];
        let mut worst: f64 = 0.0;
        let mut scale: f64 = 0.0;
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let mut a_prev = 0.0;
        for h in [0.001, 0.08, 0.003, 0.02, 0.05, 0.0007, 0.04, 0.01] {
            // a continuous cubic input: starts where the last one ended
            let d = [a_prev, 20.0 * rnd(), 20.0 * rnd(), 20.0 * rnd()];
            a_prev = d.iter().sum();
            x = f.advance(&x, h, &d);
            let n = (h / 1e-6).round() as usize;
            let dt = h / n as f64;
            let a = |sg: f64| d[0] + sg * (d[1] + sg * (d[2] + sg * d[3]));
            let rhs = |xc: &[f64; 11], sg: f64| {
                let mut dx = [0.0; 11];
                f.derivative(xc, a(sg), &mut dx);
                dx
            };
            for i in 0..n {
                let sg = i as f64 / n as f64;
                let ds = 1.0 / n as f64;
                let k1 = rhs(&canon, sg);
                let y2: [f64; 11] = std::array::from_fn(|j| canon[j] + 0.5 * dt * k1[j]);
                let k2 = rhs(&y2, sg + 0.5 * ds);
                let y3: [f64; 11] = std::array::from_fn(|j| canon[j] + 0.5 * dt * k2[j]);
                let k3 = rhs(&y3, sg + 0.5 * ds);
                let y4: [f64; 11] = std::array::from_fn(|j| canon[j] + dt * k3[j]);
                let k4 = rhs(&y4, sg + ds);
                canon = std::array::from_fn(|j| canon[j] + dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]));
            }
            let mut dx = [0.0; 11];
            let (aw_ref, ap_ref) = f.derivative(&canon, a(1.0), &mut dx);
            let (aw, ap) = f.outputs(&x);
            // f64::max skips NaN: a non-finite value must fail here, not vanish
            assert!([aw, ap, aw_ref, ap_ref].iter().all(|v| v.is_finite()), "h = {h}: {aw} {ap} {aw_ref} {ap_ref}");
            scale = scale.max(aw_ref.abs()).max(ap_ref.abs());
            worst = worst.worst((aw - aw_ref).abs()).worst((ap - ap_ref).abs());
        }
        assert!(scale > 1.0, "the test drives the filters: {scale}");
        assert!(worst < 1e-9 * scale, "modal ETD vs RK4 reference: {worst} (scale {scale})");
    }

    /// The integrals: a steady sine through the modes gives ∫aw² close to the closed form
    /// |Wk|²·A²/2·T, with steps of 2 ms.
    #[test]
    fn running_integral_of_a_sine() {
        let f = RideFilters::default();
        let (freq, amp) = (4.0, 1.0);
        let w = 2.0 * PI * freq;
        let h = 0.002;
        let mut x = RideState::REST;
        let mut t = 0.0;
        let mut at_10 = RideState::REST;
        while t < 20.0 - 1e-9 {
            // the cubic Taylor polynomial of sin(w·t) over the step, made to interpolate the ends
            let (s0, c0) = (w * t).sin_cos();
            let (s1, c1) = (w * (t + h)).sin_cos();
            let (y0, y1, m0, m1) = (amp * s0, amp * s1, amp * w * c0 * h, amp * w * c1 * h);
            let d = [y0, m0, 3.0 * (y1 - y0) - 2.0 * m0 - m1, 2.0 * (y0 - y1) + m0 + m1];
            x = f.advance(&x, h, &d);
            t += h;
            if (t - 10.0).abs() < 1e-9 {
                at_10 = x;
            }
        }
        let measured = (x.aw2 - at_10.aw2) / 10.0;
        let expected = (f.wk_magnitude(freq) * amp).powi(2) / 2.0;
        assert!((measured / expected - 1.0).abs() < 1e-4, "mean aw² {measured} vs {expected}");
    }
}
