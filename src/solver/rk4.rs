//! Classical Runge–Kutta of order 4 at a fixed step; the last step is shortened to land
//! exactly on `t_end`.

use super::{OdeSystem, SolverError};

/// Advance (t, y) to exactly `t_end` with steps of at most `h`. Returns the number of
/// right-hand-side evaluations. On error, (t, y) hold the last completed step.
/// `on_step(t, dt, t_new, k1, (k2 + k3)/2, k4)` sees every completed step: the stage
/// derivatives at its start, middle and end.
/// At most `*budget` steps are taken (each decrements it); past it, `SolverError::Budget`.
/// A step that no longer moves time (h below the spacing of doubles at t) is
/// `SolverError::StepTooSmall`.
pub fn rk4_advance<const N: usize, S: OdeSystem<N>, O: FnMut(f64, f64, f64, &[f64; N], &[f64; N], &[f64; N])>(
    sys: &S,
    t: &mut f64,
    y: &mut [f64; N],
    t_end: f64,
    h: f64,
    on_step: &mut O,
    budget: &mut u64,
) -> Result<u64, SolverError<S::Error>> {
    let (mut k1, mut k2, mut k3, mut k4, mut ys) = ([0.0; N], [0.0; N], [0.0; N], [0.0; N], [0.0; N]);
    let mut evaluations = 0;
    while *t < t_end {
        let remaining = t_end - *t;
        let last = h * (1.0 + 1e-9) >= remaining;
        let dt = if last { remaining } else { h };
        if !last && *t + dt <= *t {
            return Err(SolverError::StepTooSmall { t: *t, h: dt });
        }
        if *budget == 0 {
            return Err(SolverError::Budget { t: *t });
        }
        *budget -= 1;
        let fail = |reason| SolverError::Rejected { t: *t, reason };
        sys.derivative(*t, y, &mut k1).map_err(fail)?;
        for i in 0..N {
            ys[i] = y[i] + 0.5 * dt * k1[i];
        }
        sys.derivative(*t + 0.5 * dt, &ys, &mut k2).map_err(fail)?;
        for i in 0..N {
            ys[i] = y[i] + 0.5 * dt * k2[i];
        }
        sys.derivative(*t + 0.5 * dt, &ys, &mut k3).map_err(fail)?;
        for i in 0..N {
            ys[i] = y[i] + dt * k3[i];
        }
        sys.derivative(*t + dt, &ys, &mut k4).map_err(fail)?;
        evaluations += 4;
        for i in 0..N {
            ys[i] = y[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        if !ys.iter().all(|v| v.is_finite()) {
            return Err(SolverError::NonFinite { t: *t + dt });
        }
        let t_new = if last { t_end } else { *t + dt };
        let mut mid = [0.0; N];
        for i in 0..N {
            mid[i] = 0.5 * (k2[i] + k3[i]);
        }
        on_step(*t, dt, t_new, &k1, &mid, &k4);
        *y = ys;
        *t = t_new;
    }
    Ok(evaluations)
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Decay;
    impl OdeSystem<1> for Decay {
        type Error = ();
        fn derivative(&self, _t: f64, y: &[f64; 1], dy: &mut [f64; 1]) -> Result<(), ()> {
            dy[0] = -y[0];
            Ok(())
        }
    }

    #[test]
    fn converges_at_fourth_order_and_lands_exactly() {
        let err = |h: f64| {
            let (mut t, mut y) = (0.0, [1.0]);
            rk4_advance(&Decay, &mut t, &mut y, 1.05, h, &mut |_, _, _, _, _, _| {}, &mut u64::MAX.clone()).unwrap();
            assert_eq!(t, 1.05);
            (y[0] - (-1.05f64).exp()).abs()
        };
        let order = (err(0.1) / err(0.05)).log2();
        assert!((order - 4.0).abs() < 0.25, "observed order {order}");
    }

    struct Blowup;
    impl OdeSystem<1> for Blowup {
        type Error = ();
        fn derivative(&self, t: f64, _y: &[f64; 1], dy: &mut [f64; 1]) -> Result<(), ()> {
            dy[0] = if t > 0.25 { f64::INFINITY } else { 1.0 };
            Ok(())
        }
    }

    /// The bookkeeping the station relies on: four evaluations per step, one unit of
    /// budget per step, the error's time.
    #[test]
    fn counts_steps_evaluations_and_budget() {
        let (mut t, mut y, mut budget) = (0.0, [1.0], 100u64);
        let mut steps = 0;
        let n = rk4_advance(&Decay, &mut t, &mut y, 1.0, 0.1, &mut |_, _, _, _, _, _| steps += 1, &mut budget).unwrap();
        assert_eq!((steps, n, budget), (10, 40, 90));
        // budget exhausted: the steps taken so far are kept
        let (mut t, mut y, mut budget) = (0.0, [1.0], 3u64);
        assert_eq!(rk4_advance(&Decay, &mut t, &mut y, 1.0, 0.1, &mut |_, _, _, _, _, _| {}, &mut budget), Err(SolverError::Budget { t: 0.30000000000000004 }));
        assert_eq!(budget, 0);
        // a non-finite result is reported at the end of the step that made it
        let (mut t, mut y) = (0.0, [1.0]);
        let r = rk4_advance(&Blowup, &mut t, &mut y, 1.0, 0.1, &mut |_, _, _, _, _, _| {}, &mut u64::MAX.clone());
        assert_eq!(r, Err(SolverError::NonFinite { t: 0.30000000000000004 }));
        assert_eq!(t, 0.2, "the state is the last completed step's");
    }

    /// A step below the spacing of doubles at t is refused rather than taken forever.
    #[test]
    fn a_step_that_does_not_move_time_is_refused() {
        let (mut t, mut y) = (1e6, [1.0]);
        let r = rk4_advance(&Decay, &mut t, &mut y, 1e6 + 1.0, 1e-12, &mut |_, _, _, _, _, _| {}, &mut 1000u64.clone());
        assert_eq!(r, Err(SolverError::StepTooSmall { t: 1e6, h: 1e-12 }));
    }
}
