//! Dormand–Prince 5(4) (Dormand & Prince 1980; Hairer, Nørsett & Wanner, *Solving ODE I*,
//! §II.4–5) with first-same-as-last and the PI step-size controller of Hairer's DOPRI5.
//!
//! The error of a step is `err = √(1/N·Σ (h·Σ e_j k_j,i / sc_i)²)`, with
//! `sc_i = atol_i + rtol·max(|y_i|, |y_new,i|)`; a step is accepted when `err ≤ 1`, and the
//! next step is `h·min(10, max(0.2, 0.9·err^(−0.17)·err_prev^(0.04)))`.

use super::{OdeSystem, SolverError};
use crate::math;

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

// Dense output (Hairer's CONTD5): the continuous extension of order 4.
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

const SAFETY: f64 = 0.9;
const BETA: f64 = 0.04;
const EXPO: f64 = 0.2 - BETA * 0.75;
/// log₂ 10⁻⁴: the controller remembers errors of at least 10⁻⁴
const LOG2_ERR_FLOOR: f64 = -13.287712379549449;

/// log₂ x (x ≥ 0) to 3·10⁻⁵, for the step-size controller, which has no use for more: the
/// exponent's bits plus a least-squares quintic in the mantissa. Pure arithmetic, so the
/// same bits on every platform, at a fraction of a full logarithm's cost.
#[inline]
fn controller_log2(x: f64) -> f64 {
    const P: [f64; 6] = [3.190813123158199e-05, 1.4412674171485873, -0.705704157675636, 0.408721744043644, -0.18772263530832764, 0.043428907822076944];
    if x == 0.0 {
        return f64::NEG_INFINITY;
    }
    // subnormals scaled into the normal range first
    let (x, shift) = if x < f64::MIN_POSITIVE { (x * 18_446_744_073_709_551_616.0, -64.0) } else { (x, 0.0) };
    let bits = x.to_bits();
    let exponent = ((bits >> 52) & 0x7ff) as f64 - 1023.0 + shift;
    let u = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000) - 1.0;
    exponent + (P[0] + u * (P[1] + u * (P[2] + u * (P[3] + u * (P[4] + u * P[5])))))
}
const GROW_MAX: f64 = 10.0;
const SHRINK_MAX: f64 = 0.2;

/// Counters of the work done.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepStats {
    pub accepted: u64,
    pub rejected: u64,
    pub evaluations: u64,
}

/// One accepted step, for observers that integrate something alongside (the ride filters).
pub struct Accepted<'a, const N: usize> {
    pub t: f64,
    pub h: f64,
    /// end of the step (exactly the landing time when the step landed)
    pub t_new: f64,
    pub y: &'a [f64; N],
    /// stages k1, k3, k4, k5, k6, k7 (k2 has weight 0 in the solution and the extension)
    pub k: [&'a [f64; N]; 6],
    pub y_new: &'a [f64; N],
}

impl<const N: usize> Accepted<'_, N> {
    /// The derivative of component `i` over the step as the cubic `d0 + d1·σ + d2·σ² + d3·σ³`
    /// in σ = (t − t0)/h: the time derivative of the order-4 continuous extension
    /// `r1 + σ·r2 + σ(1−σ)·r3 + σ²(1−σ)·r4 + σ²(1−σ)²·r5`. It equals k1 at σ = 0 and k7
    /// at σ = 1, and its integral over the step is exactly `y_new − y`.
    pub fn derivative_cubic(&self, i: usize) -> [f64; 4] {
        let h = self.h;
        let [k1, k3, k4, k5, k6, k7] = self.k;
        let ydiff = self.y_new[i] - self.y[i];
        let r3 = h * k1[i] - ydiff;
        let r4 = ydiff - h * k7[i] - r3;
        let r5 = h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
        // y = r1 + σ(r2 + r3) + σ²(r4 + r5 − r3) − σ³(r4 + 2r5) + σ⁴r5, with r2 + r3 = h·k1
        [k1[i], 2.0 * (r4 + r5 - r3) / h, -3.0 * (r4 + 2.0 * r5) / h, 4.0 * r5 / h]
    }
}

/// The stepper: tolerances, the step size carried to the next call, and the FSAL stage.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dopri5<const N: usize> {
    pub rtol: f64,
    pub atol: [f64; N],
    /// largest step allowed (s)
    pub h_max: f64,
    /// next step size to try; 0 before the first step
    h: f64,
    /// log₂ of the last accepted step's error, at least log₂ 10⁻⁴ (the controller's memory)
    log2_err_prev: f64,
    /// derivative at the current point, valid when `fsal` is true
    k1: [f64; N],
    fsal: bool,
    pub stats: StepStats,
    /// continuous extension of the last accepted step, when `dense_enabled`
    dense_enabled: bool,
    dense: [[f64; N]; 5],
    t_old: f64,
    h_last: f64,
}

impl<const N: usize> Dopri5<N> {
    /// Whether the integrator keeps the continuous extension of its last step.
    #[inline]
    pub fn dense_enabled(&self) -> bool {
        self.dense_enabled
    }

    /// Every number of the integrator's state is finite (a restored state's check).
    pub fn all_finite(&self) -> bool {
        [self.rtol, self.h_max, self.h, self.log2_err_prev, self.t_old, self.h_last]
            .into_iter()
            .chain(self.atol)
            .chain(self.k1)
            .chain(self.dense.iter().flatten().copied())
            .all(f64::is_finite)
    }
}

impl<const N: usize> Dopri5<N> {
    pub fn new(rtol: f64, atol: [f64; N], h_max: f64) -> Self {
        Dopri5 {
            rtol,
            atol,
            h_max,
            h: 0.0,
            log2_err_prev: LOG2_ERR_FLOOR,
            k1: [0.0; N],
            fsal: false,
            stats: StepStats::default(),
            dense_enabled: false,
            dense: [[0.0; N]; 5],
            t_old: 0.0,
            h_last: 0.0,
        }
    }

    /// Keep the continuous extension of every accepted step (for `interpolate`).
    pub fn with_dense_output(mut self) -> Self {
        self.dense_enabled = true;
        self
    }

    /// The solution at t inside the last accepted step [t_old, t_old + h_last], from the
    /// order-4 continuous extension: `y(t_old + θh) = r1 + θ(r2 + (1−θ)(r3 + θ(r4 + (1−θ)r5)))`.
    pub fn interpolate(&self, t: f64) -> [f64; N] {
        let theta = if self.h_last > 0.0 { (t - self.t_old) / self.h_last } else { 1.0 };
        let theta1 = 1.0 - theta;
        let r = &self.dense;
        let mut y = [0.0; N];
        for i in 0..N {
            y[i] = r[0][i] + theta * (r[1][i] + theta1 * (r[2][i] + theta * (r[3][i] + theta1 * r[4][i])));
        }
        y
    }

    /// Component `i` of `interpolate(t)`.
    #[inline]
    pub fn interpolate_component(&self, t: f64, i: usize) -> f64 {
        let theta = if self.h_last > 0.0 { (t - self.t_old) / self.h_last } else { 1.0 };
        let theta1 = 1.0 - theta;
        let r = &self.dense;
        r[0][i] + theta * (r[1][i] + theta1 * (r[2][i] + theta * (r[3][i] + theta1 * r[4][i])))
    }

    /// The system changed at the current point (new inputs): re-evaluate the first stage.
    pub fn invalidate(&mut self) {
        self.fsal = false;
    }

    /// Next step size the controller will try (s).
    pub fn step_size(&self) -> f64 {
        self.h
    }

    fn norm(&self, y: &[f64; N], v: &[f64; N]) -> f64 {
        let mut s = 0.0;
        for i in 0..N {
            let sc = self.atol[i] + self.rtol * y[i].abs();
            let q = v[i] / sc;
            s += q * q;
        }
        (s / N as f64).sqrt()
    }

    /// A starting step from the size of the solution and its derivatives (Hairer's HINIT).
    fn initial_step<S: OdeSystem<N>>(&mut self, sys: &S, t: f64, y: &[f64; N]) -> Result<f64, S::Error> {
        let d0 = self.norm(y, y);
        let d1 = self.norm(y, &self.k1);
        let mut h0 = if d0 < 1e-5 || d1 < 1e-5 { 1e-6 } else { 0.01 * d0 / d1 };
        h0 = h0.min(self.h_max);
        let mut y1 = [0.0; N];
        for i in 0..N {
            y1[i] = y[i] + h0 * self.k1[i];
        }
        let mut f1 = [0.0; N];
        sys.derivative(t + h0, &y1, &mut f1)?;
        self.stats.evaluations += 1;
        let mut diff = [0.0; N];
        for i in 0..N {
            diff[i] = f1[i] - self.k1[i];
        }
        let d2 = self.norm(y, &diff) / h0;
        let h1 = if d1.max(d2) <= 1e-15 { (h0 * 1e-3).max(1e-6) } else { math::powf(0.01 / d1.max(d2), 0.2) };
        Ok((100.0 * h0).min(h1).min(self.h_max))
    }

    /// Advance (t, y) to exactly `t_end`. On error, (t, y) hold the last accepted point.
    /// `on_step` sees every accepted step.
    pub fn advance<S: OdeSystem<N>, O: FnMut(&Accepted<'_, N>)>(
        &mut self,
        sys: &S,
        t: &mut f64,
        y: &mut [f64; N],
        t_end: f64,
        on_step: &mut O,
    ) -> Result<(), SolverError<S::Error>> {
        self.run(sys, t, y, t_end, t_end, on_step, &mut u64::MAX.clone())
    }

    /// As `advance`, attempting at most `*budget` steps (accepted or rejected, each one
    /// decrements it); past it, `SolverError::Budget` with (t, y) at the last accepted point.
    pub fn advance_budgeted<S: OdeSystem<N>, O: FnMut(&Accepted<'_, N>)>(
        &mut self,
        sys: &S,
        t: &mut f64,
        y: &mut [f64; N],
        t_end: f64,
        on_step: &mut O,
        budget: &mut u64,
    ) -> Result<(), SolverError<S::Error>> {
        self.run(sys, t, y, t_end, t_end, on_step, budget)
    }

    /// Take natural steps until t ≥ `t_target` (the last step may pass it, but never
    /// `barrier`: a step that would cross it lands on it); read the solution at `t_target`
    /// with `interpolate`. Needs `with_dense_output`.
    #[allow(clippy::too_many_arguments)]
    pub fn advance_past<S: OdeSystem<N>, O: FnMut(&Accepted<'_, N>)>(
        &mut self,
        sys: &S,
        t: &mut f64,
        y: &mut [f64; N],
        t_target: f64,
        barrier: f64,
        on_step: &mut O,
        budget: &mut u64,
    ) -> Result<(), SolverError<S::Error>> {
        debug_assert!(self.dense_enabled && barrier >= t_target);
        self.run(sys, t, y, t_target, barrier, on_step, budget)
    }

    /// Steps until t ≥ `t_end`, never crossing `land_at` (≥ `t_end`): a step within 1 % of
    /// reaching it is stretched or shortened to land on it exactly.
    #[allow(clippy::too_many_arguments)]
    fn run<S: OdeSystem<N>, O: FnMut(&Accepted<'_, N>)>(
        &mut self,
        sys: &S,
        t: &mut f64,
        y: &mut [f64; N],
        t_end: f64,
        land_at: f64,
        on_step: &mut O,
        budget: &mut u64,
    ) -> Result<(), SolverError<S::Error>> {
        if !self.fsal {
            sys.derivative(*t, y, &mut self.k1).map_err(|reason| SolverError::Rejected { t: *t, reason })?;
            self.stats.evaluations += 1;
            self.fsal = true;
        }
        if self.h <= 0.0 {
            self.h = self.initial_step(sys, *t, y).map_err(|reason| SolverError::Rejected { t: *t, reason })?;
        }
        let (mut k2, mut k3, mut k4, mut k5, mut k6, mut k7) = ([0.0; N], [0.0; N], [0.0; N], [0.0; N], [0.0; N], [0.0; N]);
        let mut ys = [0.0; N];
        let mut y_new = [0.0; N];
        let mut last_failure = None;
        while *t < t_end {
            let remaining = land_at - *t;
            let natural = self.h.min(self.h_max);
            // Land exactly: take the rest in one step if it is within 1% of a full step.
            let clamped = natural * 1.01 >= remaining;
            let h = if clamped { remaining } else { natural };
            if *budget == 0 {
                return Err(SolverError::Budget { t: *t });
            }
            *budget -= 1;
            // A controller step below the resolution of time has failed; a landing step may
            // be that short (the rest of a short communication step), but must move time.
            if (!clamped && h <= 16.0 * f64::EPSILON * t.abs().max(1.0)) || *t + h <= *t {
                if let Some(reason) = last_failure {
                    return Err(SolverError::Rejected { t: *t, reason });
                }
                return Err(SolverError::StepTooSmall { t: *t, h });
            }
            let k1 = self.k1;
            let stages = (|| {
                for i in 0..N {
                    ys[i] = y[i] + h * A21 * k1[i];
                }
                sys.derivative(*t + C2 * h, &ys, &mut k2)?;
                for i in 0..N {
                    ys[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i]);
                }
                sys.derivative(*t + C3 * h, &ys, &mut k3)?;
                for i in 0..N {
                    ys[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
                }
                sys.derivative(*t + C4 * h, &ys, &mut k4)?;
                for i in 0..N {
                    ys[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
                }
                sys.derivative(*t + C5 * h, &ys, &mut k5)?;
                for i in 0..N {
                    ys[i] = y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
                }
                sys.derivative(*t + h, &ys, &mut k6)?;
                for i in 0..N {
                    y_new[i] = y[i] + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]);
                }
                sys.derivative_at_result(*t + h, &y_new, &mut k7)
            })();
            match stages {
                Err(reason) => {
                    // A stage left the physical domain: shrink hard and retry.
                    self.stats.rejected += 1;
                    self.stats.evaluations += 6;
                    last_failure = Some(reason);
                    self.h = h * 0.25;
                    continue;
                }
                Ok(()) => self.stats.evaluations += 6,
            }
            let mut s = 0.0;
            for i in 0..N {
                let e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
                let sc = self.atol[i] + self.rtol * y[i].abs().max(y_new[i].abs());
                let q = e / sc;
                s += q * q;
            }
            let err = (s / N as f64).sqrt();
            if !err.is_finite() {
                self.stats.rejected += 1;
                self.h = h * 0.25;
                continue;
            }
            // err^(−EXPO)·err_prev^β as one power of two: one logarithm per step, the
            // previous step's kept
            let log2_err = controller_log2(err);
            if err <= 1.0 {
                let grow = (SAFETY * math::exp2(BETA * self.log2_err_prev - EXPO * log2_err)).clamp(SHRINK_MAX, GROW_MAX);
                self.log2_err_prev = log2_err.max(LOG2_ERR_FLOOR);
                if !y_new.iter().all(|v| v.is_finite()) {
                    return Err(SolverError::NonFinite { t: *t + h });
                }
                if self.dense_enabled {
                    for i in 0..N {
                        let ydiff = y_new[i] - y[i];
                        let bspl = h * k1[i] - ydiff;
                        self.dense[0][i] = y[i];
                        self.dense[1][i] = ydiff;
                        self.dense[2][i] = bspl;
                        self.dense[3][i] = ydiff - h * k7[i] - bspl;
                        self.dense[4][i] = h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
                    }
                    self.t_old = *t;
                    self.h_last = h;
                }
                let t_new = if clamped { land_at } else { *t + h };
                on_step(&Accepted { t: *t, h, t_new, y: &*y, k: [&k1, &k3, &k4, &k5, &k6, &k7], y_new: &y_new });
                *y = y_new;
                self.k1 = k7;
                *t = t_new;
                self.stats.accepted += 1;
                last_failure = None;
                // A step shortened to land only lowers the natural step size when
                // the controller asks for a smaller step than the one just taken.
                self.h = if !clamped {
                    h * grow
                } else if grow < 1.0 {
                    self.h.min(h * grow)
                } else {
                    self.h
                };
            } else {
                self.stats.rejected += 1;
                let fac = math::exp2(EXPO * log2_err);
                self.h = h / (fac / SAFETY).min(1.0 / SHRINK_MAX);
            }
        }
        Ok(())
    }
}

// FMU states: the controller's memory and the last step's continuous extension, bit for bit
fmu_common::persist_fields!(StepStats { accepted, rejected, evaluations });
fmu_common::persist_fields!([const N: usize] Dopri5<N> { rtol, atol, h_max, h, log2_err_prev, k1, fsal, stats, dense_enabled, dense, t_old, h_last });

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::Worst;

    /// The controller's logarithm against the platform's log₂ (an independent
    /// implementation): within its stated 3·10⁻⁵ from the subnormals to 10³⁰⁰, and exact at
    /// the powers of two.
    #[test]
    fn controller_log2_is_log2_to_its_stated_accuracy() {
        let mut x = 1e-310;
        while x < 1e300 {
            let (got, want) = (controller_log2(x), x.log2());
            assert!((got - want).abs() <= 3.2e-5, "log2({x:e}) = {got} vs {want}");
            x *= 1.37;
        }
        for k in [-1074, -1000, -1, 0, 1, 52, 1000] {
            let p = 2f64.powi(k);
            assert!((controller_log2(p) - k as f64).abs() <= 3.2e-5, "2^{k}");
        }
        assert_eq!(controller_log2(0.0), f64::NEG_INFINITY);
    }

    /// y' = −2t·y², y(0) = 1: y = 1/(1 + t²). Nonlinear and non-autonomous, so that every
    /// coefficient of the tableau enters (on a linear autonomous problem only the
    /// stability polynomial does).
    struct Riccati;
    impl OdeSystem<1> for Riccati {
        type Error = ();
        fn derivative(&self, t: f64, y: &[f64; 1], dy: &mut [f64; 1]) -> Result<(), ()> {
            dy[0] = -2.0 * t * y[0] * y[0];
            Ok(())
        }
    }

    fn riccati(rtol: f64, h_max: f64) -> (f64, StepStats) {
        let mut s = Dopri5::new(rtol, [rtol], h_max);
        let (mut t, mut y) = (0.0, [1.0]);
        s.advance(&Riccati, &mut t, &mut y, 2.0, &mut |_| {}).unwrap();
        ((y[0] - 0.2).abs(), s.stats)
    }

    /// On the nonlinear problem: fixed steps (a tolerance that accepts every step) converge
    /// at order 5; adaptive steps hold the tolerance, and their number grows as tol^(−1/5)
    /// (an error estimate of the right order: 100× tighter takes 100^(1/5) ≈ 2.5× the
    /// steps); every attempted step costs 6 evaluations after the first (FSAL), plus the
    /// first k1 and the starting-step probe.
    #[test]
    fn the_tableau_and_its_error_estimate_on_a_nonlinear_problem() {
        let (e1, _) = riccati(1e3, 0.04);
        let (e2, _) = riccati(1e3, 0.02);
        let order = (e1 / e2).log2();
        assert!((order - 5.0).abs() < 0.4, "observed order {order} ({e1:e}, {e2:e})");
        let (mut steps, mut errors) = (vec![], vec![]);
        for rtol in [1e-6, 1e-8, 1e-10] {
            let (e, st) = riccati(rtol, 1.0);
            assert!(e < 20.0 * rtol && e > 1e-4 * rtol, "rtol {rtol}: error {e:e}");
            assert_eq!(st.evaluations, 2 + 6 * (st.accepted + st.rejected), "rtol {rtol}: {st:?}");
            steps.push(st.accepted as f64);
            errors.push(e);
        }
        for w in steps.windows(2) {
            let ratio = w[1] / w[0];
            assert!((1.8..3.5).contains(&ratio), "steps {steps:?}: ratio {ratio}");
        }
    }

    /// y'' = −y as a first-order system: y = (cos t, −sin t).
    struct Oscillator;
    impl OdeSystem<2> for Oscillator {
        type Error = ();
        fn derivative(&self, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) -> Result<(), ()> {
            dy[0] = y[1];
            dy[1] = -y[0];
            Ok(())
        }
    }

    #[test]
    fn holds_the_requested_tolerance() {
        for rtol in [1e-4, 1e-6, 1e-8, 1e-10] {
            let mut s = Dopri5::new(rtol, [rtol; 2], 1.0);
            let (mut t, mut y) = (0.0, [1.0, 0.0]);
            let mut worst: f64 = 0.0;
            for k in 1..=100 {
                s.advance(&Oscillator, &mut t, &mut y, 0.1 * k as f64, &mut |_| {}).unwrap();
                assert_eq!(t, 0.1 * k as f64);
                worst = worst.worst((y[0] - t.cos()).abs()).worst((y[1] + t.sin()).abs());
            }
            // global error over ten periods stays within a small multiple of the tolerance
            assert!(worst < 20.0 * rtol, "rtol {rtol}: global error {worst}");
            assert!(worst > 1e-4 * rtol, "rtol {rtol}: suspiciously exact, {worst}");
        }
    }

    #[test]
    fn converges_at_fifth_order_with_fixed_steps() {
        // Force fixed steps by a huge tolerance and an h_max: the error must fall as h⁵.
        let err = |h: f64| {
            let mut s = Dopri5::new(1e3, [1e3; 2], h);
            let (mut t, mut y) = (0.0, [1.0, 0.0]);
            s.advance(&Oscillator, &mut t, &mut y, 2.0, &mut |_| {}).unwrap();
            (y[0] - 2.0f64.cos()).abs()
        };
        let (e1, e2) = (err(0.04), err(0.02));
        let order = (e1 / e2).log2();
        assert!((order - 5.0).abs() < 0.3, "observed order {order}");
    }

    #[test]
    fn state_copies_and_resumes_bit_for_bit() {
        let mut a = Dopri5::new(1e-8, [1e-8; 2], 1.0);
        let (mut t, mut y) = (0.0, [1.0, 0.0]);
        a.advance(&Oscillator, &mut t, &mut y, 1.0, &mut |_| {}).unwrap();
        let (mut b, mut tb, mut yb) = (a, t, y);
        a.advance(&Oscillator, &mut t, &mut y, 3.0, &mut |_| {}).unwrap();
        b.advance(&Oscillator, &mut tb, &mut yb, 3.0, &mut |_| {}).unwrap();
        assert_eq!(y, yb);
        assert_eq!(a, b);
    }

    #[test]
    fn dense_output_is_accurate_between_steps() {
        let mut s = Dopri5::new(1e-8, [1e-8; 2], 1.0).with_dense_output();
        let (mut t, mut y) = (0.0, [1.0, 0.0]);
        let mut worst: f64 = 0.0;
        for k in 1..=400 {
            let target = 0.01 * k as f64;
            s.advance_past(&Oscillator, &mut t, &mut y, target, f64::INFINITY, &mut |_| {}, &mut u64::MAX.clone()).unwrap();
            assert!(t >= target);
            let yi = s.interpolate(target);
            worst = worst.worst((yi[0] - target.cos()).abs()).worst((yi[1] + target.sin()).abs());
        }
        assert!(worst < 1e-7, "dense output error {worst}");
        assert!(s.stats.accepted < 200, "steps are not tied to the output grid: {}", s.stats.accepted);
    }

    /// The derivative cubic of each step reproduces the derivative (−sin t for y0 = cos t)
    /// inside the step, and integrates to the step's increment exactly.
    #[test]
    fn derivative_cubic_follows_the_derivative() {
        let mut s = Dopri5::new(1e-9, [1e-9; 2], 1.0);
        let (mut t, mut y) = (0.0, [1.0, 0.0]);
        let mut worst: f64 = 0.0;
        let mut worst_integral: f64 = 0.0;
        s.advance(&Oscillator, &mut t, &mut y, 5.0, &mut |a: &Accepted<'_, 2>| {
            let d = a.derivative_cubic(0);
            for j in 0..=10 {
                let sg = j as f64 / 10.0;
                let u = d[0] + sg * (d[1] + sg * (d[2] + sg * d[3]));
                worst = worst.worst((u + (a.t + sg * a.h).sin()).abs());
            }
            let integral = a.h * (d[0] + d[1] / 2.0 + d[2] / 3.0 + d[3] / 4.0);
            worst_integral = worst_integral.max((integral - (a.y_new[0] - a.y[0])).abs());
        })
        .unwrap();
        assert!(worst < 1e-6, "derivative cubic error {worst}");
        assert!(worst_integral < 1e-15, "integral mismatch {worst_integral}");
    }

    /// A barrier is never crossed: the step that would cross it lands on it.
    #[test]
    fn steps_land_on_a_barrier() {
        let mut s = Dopri5::new(1e-6, [1e-6; 2], 10.0).with_dense_output();
        let (mut t, mut y) = (0.0, [1.0, 0.0]);
        let mut ends = vec![];
        s.advance_past(&Oscillator, &mut t, &mut y, 0.5, 0.7371, &mut |a: &Accepted<'_, 2>| ends.push(a.t_new), &mut u64::MAX.clone()).unwrap();
        assert!((0.5..=0.7371).contains(&t));
        s.advance_past(&Oscillator, &mut t, &mut y, 0.7371, 0.7371, &mut |a: &Accepted<'_, 2>| ends.push(a.t_new), &mut u64::MAX.clone()).unwrap();
        assert_eq!(t, 0.7371);
        assert!(ends.iter().all(|&e| e <= 0.7371));
    }

    #[test]
    fn short_landing_steps_do_not_shrink_the_natural_step() {
        let mut s = Dopri5::new(1e-6, [1e-6; 2], 10.0);
        let (mut t, mut y) = (0.0, [1.0, 0.0]);
        s.advance(&Oscillator, &mut t, &mut y, 1.0, &mut |_| {}).unwrap();
        let natural = s.step_size();
        for k in 1..=50 {
            s.advance(&Oscillator, &mut t, &mut y, 1.0 + 1e-4 * k as f64, &mut |_| {}).unwrap();
        }
        assert!(s.step_size() >= 0.5 * natural, "{} vs {}", s.step_size(), natural);
    }
}
