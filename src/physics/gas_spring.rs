//! Polytropic gas spring of the hydro-gas unit (docs/model.md §2).
//!
//! Charged at full rebound: strut length `l_reb`, gas volume `Vc`, absolute pressure `pc`.
//! - volume   `V(l) = Vc − Ap·(l_reb − l)` (must stay > 0)
//! - pressure `p = pc·(Vc/V)^n`
//! - force    `F_gas = (p − p_atm)·Ap`, extending the strut
//! - potential energy, with `dE/dl = −F_gas` and E = 0 at the charge state:
//!   `E(V) = pc·Vc·((V/Vc)^(1−n) − 1)/(n − 1) + p_atm·(V − Vc)`, which tends to
//!   `−pc·Vc·ln(V/Vc) + p_atm·(V − Vc)` as n → 1 (computed with `expm1` so both are exact).
//!
//! How the pressure is computed: `(Vc/V)^n` is a power, an exponential of a logarithm, and
//! the largest part of an evaluation of the station. The volumes of successive evaluations
//! lie close together, so the power is taken at a grid volume `V_g` near V (V rounded to 6
//! significant bits: `|V − V_g| ≤ 2⁻⁷·V_g`) and carried to V by the binomial series
//! `(V_g/V)^n = (1 + u)^(−n) = Σ_k C(−n, k)·u^k`, `u = (V − V_g)/V_g`, to degree 8 (its
//! remainder below 10⁻¹⁸ for 1 ≤ n ≤ 2). The power at the grid volume is remembered
//! (`GasMemo`) until V moves to another grid cell. The pressure is a function of V alone,
//! whatever is remembered: pure arithmetic on the power at the grid volume, so the same bits
//! on every platform, and within 4 ulps, plus the n·|ln(Vc/V)| ulps the exponential of a
//! rounded logarithm may carry, of the exact power (tested against glibc's `pow`).

use crate::math;
use std::cell::Cell;

/// Parameters of the gas spring, with the piston area precomputed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GasSpring {
    /// piston area Ap = π·D²/4 (m²)
    pub area: f64,
    /// charge volume Vc (m³)
    pub charge_volume: f64,
    /// charge pressure pc, absolute (Pa)
    pub charge_pressure: f64,
    /// polytropic index n
    pub index: f64,
    /// atmospheric pressure (Pa)
    pub atmospheric: f64,
    /// strut length at the charging position l_reb (m)
    pub charge_length: f64,
    /// the binomial series of `(1 + u)^(−n)`: `C(−n, k)`, k = 0 … 8
    pub series: [f64; SERIES],
}

/// Terms of the binomial series (degree 8).
pub const SERIES: usize = 9;

/// Mantissa bits dropped to round a volume to its grid volume (6 of 52 kept).
const GRID_SHIFT: u32 = 46;

/// The pressure at the last grid volume (`GasSpring::state_in`): a cache, not state. Any
/// two compare equal; it changes no result, only how much work one takes.
#[derive(Clone, Default)]
pub struct GasMemo(Cell<Option<GridPoint>>);

#[derive(Clone, Copy)]
struct GridPoint {
    volume: f64,
    inverse: f64,
    pressure: f64,
}

impl PartialEq for GasMemo {
    fn eq(&self, _: &GasMemo) -> bool {
        true
    }
}

impl std::fmt::Debug for GasMemo {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("GasMemo")
    }
}

/// The fraction of the charge volume below which `state_extended` continues the gas law by
/// its tangent: there the pressure is 10^(3n) times the charge pressure (10⁴ at n = 1.4).
pub const EXTENSION_VOLUME: f64 = 1e-3;

/// The gas volume has reached zero: the piston would bottom on the gas.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GasExhausted {
    pub volume: f64,
}

/// State of the gas at one strut length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GasState {
    pub volume: f64,
    pub pressure: f64,
    pub force: f64,
}

impl GasSpring {
    pub fn new(piston_diameter: f64, charge_volume: f64, charge_pressure: f64, index: f64, atmospheric: f64, charge_length: f64) -> Self {
        let mut series = [1.0; SERIES];
        for k in 1..SERIES {
            series[k] = series[k - 1] * -(index + (k - 1) as f64) / k as f64;
        }
        GasSpring { area: std::f64::consts::PI * piston_diameter * piston_diameter / 4.0, charge_volume, charge_pressure, index, atmospheric, charge_length, series }
    }

    /// V(l) = Vc − Ap·(l_reb − l) (m³)
    #[inline]
    pub fn volume(&self, length: f64) -> f64 {
        self.charge_volume - self.area * (self.charge_length - length)
    }

    /// Pressure and force at strut length l; an error once V ≤ 0 (or so near 0 that the
    /// pressure is not a finite number).
    #[inline]
    pub fn state(&self, length: f64) -> Result<GasState, GasExhausted> {
        self.state_in(length, &GasMemo::default())
    }

    /// `state`, with the pressure at the last grid volume remembered in `memo`.
    #[inline]
    pub fn state_in(&self, length: f64, memo: &GasMemo) -> Result<GasState, GasExhausted> {
        let volume = self.volume(length);
        if !(volume > 0.0) {
            return Err(GasExhausted { volume });
        }
        let pressure = self.pressure(volume, memo);
        let force = (pressure - self.atmospheric) * self.area;
        if !force.is_finite() {
            // a volume so close to 0 that the pressure overflows: as good as exhausted
            return Err(GasExhausted { volume });
        }
        Ok(GasState { volume, pressure, force })
    }

    /// `pc·(Vc/V)^n` for V > 0 (module documentation).
    #[inline]
    fn pressure(&self, volume: f64, memo: &GasMemo) -> f64 {
        if !(f64::MIN_POSITIVE..f64::MAX).contains(&volume) {
            return self.power_law(volume);
        }
        let half = 1u64 << (GRID_SHIFT - 1);
        let grid = f64::from_bits((volume.to_bits() + half) & !((1u64 << GRID_SHIFT) - 1));
        let point = match memo.0.get() {
            Some(p) if p.volume == grid => p,
            _ => {
                let p = GridPoint { volume: grid, inverse: 1.0 / grid, pressure: self.power_law(grid) };
                memo.0.set(Some(p));
                p
            }
        };
        // V − V_g is exact (Sterbenz: V_g/2 ≤ V ≤ 2·V_g), |u| ≤ 2⁻⁷
        let u = (volume - grid) * point.inverse;
        let c = &self.series;
        // Estrin's scheme: shorter chains of dependent operations than Horner's
        let u2 = u * u;
        let u4 = u2 * u2;
        let low = (c[0] + c[1] * u) + (c[2] + c[3] * u) * u2;
        let high = (c[4] + c[5] * u) + (c[6] + c[7] * u) * u2;
        point.pressure * (low + (high + c[8] * u4) * u4)
    }

    /// `pc·e^(n·ln(Vc/V))`, the power itself.
    #[inline]
    fn power_law(&self, volume: f64) -> f64 {
        self.charge_pressure * math::exp(self.index * math::ln(self.charge_volume / volume))
    }

    /// The gas law continued below `EXTENSION_VOLUME`·Vc by its tangent in V (continuous
    /// with a continuous slope), so that it has a value at every strut length: the trial
    /// states of an importer's solver (Model Exchange) may go where the unit cannot, and
    /// the solver must see a large finite force there (and reject its step), not a failure.
    /// At the real state the volume never gets there: Model Exchange ends the simulation
    /// when it does (`continuous`).
    #[inline]
    pub fn state_extended(&self, length: f64) -> GasState {
        let floor = EXTENSION_VOLUME * self.charge_volume;
        let volume = self.volume(length);
        match self.state(length) {
            Ok(s) if volume >= floor => s,
            _ => {
                let at = self.state(self.charge_length - (self.charge_volume - floor) / self.area).unwrap_or(GasState { volume: floor, pressure: f64::MAX, force: f64::MAX });
                // p(V) ≈ p_f + (dp/dV)_f·(V − V_f), dp/dV = −n·p/V
                let pressure = at.pressure - self.index * at.pressure / floor * (volume - floor);
                GasState { volume, pressure, force: (pressure - self.atmospheric) * self.area }
            }
        }
    }

    /// dF_gas/dl = −n·p·Ap²/V (N/m): the gas force falls as the strut extends.
    pub fn force_slope(&self, gas: &GasState) -> f64 {
        -self.index * gas.pressure * self.area * self.area / gas.volume
    }

    /// Potential energy of gas and atmosphere (J), zero at the charge state.
    pub fn potential(&self, gas: &GasState) -> f64 {
        let x = gas.volume / self.charge_volume;
        let n = self.index;
        let shape = if n == 1.0 { -math::ln(x) } else { math::exp_m1((1.0 - n) * math::ln(x)) / (n - 1.0) };
        self.charge_pressure * self.charge_volume * shape + self.atmospheric * (gas.volume - self.charge_volume)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn potential_is_minus_the_integral_of_force() {
        for n in [1.0, 1.0 + 1e-9, 1.4, 2.0] {
            let gs = GasSpring::new(0.09, 1.2e-3, 110e5, n, 101325.0, 0.66);
            let h = 1e-7;
            for l in [0.52, 0.58, 0.64, 0.70] {
                let e = |l: f64| gs.potential(&gs.state(l).unwrap());
                let de = (e(l + h) - e(l - h)) / (2.0 * h);
                let f = gs.state(l).unwrap().force;
                assert!((de + f).abs() < 1e-5 * f.abs(), "n={n} l={l}: dE/dl={de} F={f}");
            }
        }
    }

    /// The extension is the law itself above the floor, continuous at it, and finite at any
    /// length (a negative volume included).
    #[test]
    fn the_extended_law_continues_the_law() {
        let gs = GasSpring::new(0.09, 1.2e-3, 110e5, 1.4, 101325.0, 0.66);
        let l_floor = 0.66 - (1.2e-3 - EXTENSION_VOLUME * 1.2e-3) / gs.area;
        for l in [0.66, 0.6, 0.5, l_floor + 1e-9] {
            assert_eq!(gs.state_extended(l), gs.state(l).unwrap());
        }
        let (above, below) = (gs.state(l_floor + 1e-12).unwrap(), gs.state_extended(l_floor - 1e-12));
        assert!((above.force - below.force).abs() < 1e-6 * above.force);
        for l in [l_floor - 1e-3, 0.0, -1.0] {
            let s = gs.state_extended(l);
            assert!(s.force.is_finite() && s.force > above.force, "{l}: {s:?}");
        }
    }

    /// The series about the grid volume against an independent power: the platform's `powf`
    /// (glibc's, correctly rounded in practice), over volumes from 10⁻³·Vc to 3·Vc, for the
    /// whole range of n. The bound is 4 ulps plus what the power at the grid volume,
    /// `e^(n·ln(Vc/V_g))`, may carry: the rounding of the logarithm, times n·|ln(Vc/V)|.
    #[test]
    fn the_series_pressure_is_the_power_law() {
        let mut worst: f64 = 0.0;
        for n in [1.0, 1.2, 1.4, 1.7, 2.0] {
            let gs = GasSpring::new(0.09, 1.2e-3, 110e5, n, 101325.0, 0.66);
            for i in 0..40_000 {
                let x = 10f64.powf(-3.0 + 3.5 * i as f64 / 40_000.0 + 1e-7 * (i % 7) as f64);
                let v = x * gs.charge_volume;
                let length = gs.charge_length - (gs.charge_volume - v) / gs.area;
                let Ok(st) = gs.state(length) else { continue };
                let exact = gs.charge_pressure * (gs.charge_volume / st.volume).powf(n);
                let error = (st.pressure - exact).abs() / exact / f64::EPSILON;
                let bound = 4.0 + n * (gs.charge_volume / st.volume).ln().abs();
                assert!(error <= bound, "n = {n}, V/Vc = {x}: {} vs {exact}, {error} ulps", st.pressure);
                worst = worst.max(error - n * (gs.charge_volume / st.volume).ln().abs());
            }
        }
        assert!(worst > 0.0, "the comparison ran");
    }

    /// The pressure is a function of the volume alone: a memo shared along a random walk of
    /// lengths, crossing grid cells both ways, gives the bits of a fresh one at every step.
    #[test]
    fn the_memo_changes_no_result() {
        let gs = GasSpring::new(0.09, 1.2e-3, 110e5, 1.4, 101325.0, 0.66);
        let memo = GasMemo::default();
        let (mut l, mut seed) = (0.6, 12345u64);
        let mut misses = 0;
        for _ in 0..100_000 {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            l = (l + ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 2e-3).clamp(0.5, 0.66);
            let before = memo.0.get().map(|p| p.volume);
            let shared = gs.state_in(l, &memo).unwrap();
            misses += (memo.0.get().map(|p| p.volume) != before) as u32;
            let fresh = gs.state(l).unwrap();
            assert_eq!((shared.pressure.to_bits(), shared.force.to_bits()), (fresh.pressure.to_bits(), fresh.force.to_bits()), "at l = {l}");
        }
        assert!(misses > 100 && misses < 50_000, "the walk crossed cells {misses} times");
    }

    #[test]
    fn charge_state_and_exhaustion() {
        let gs = GasSpring::new(0.09, 1.2e-3, 110e5, 1.4, 101325.0, 0.66);
        let s = gs.state(0.66).unwrap();
        assert_eq!(s.pressure, 110e5);
        assert!((s.force - (110e5 - 101325.0) * gs.area).abs() < 1e-9);
        let l0 = 0.66 - 1.2e-3 / gs.area;
        assert!(gs.state(l0 - 1e-9).is_err());
        assert!(gs.state(l0 + 1e-6).is_ok());
        // the potential's reference: zero at the charge state, for any index
        for n in [1.0, 1.4, 2.0] {
            let gs = GasSpring::new(0.09, 1.2e-3, 110e5, n, 101325.0, 0.66);
            assert_eq!(gs.potential(&gs.state(0.66).unwrap()), 0.0, "n = {n}");
        }
    }
}
