//! The rigid hull in the vertical plane: bounce z of the centre of gravity (up +) and pitch φ
//! (nose up +), small angles, carried by the road-wheel stations at their pivots.
//!
//! Station i sits at (x_i, z_i) from the CG (x forward, z up). Its pivot moves with
//! `z_Pi = z + x_i·φ`, `ż_Pi = ż + x_i·φ̇`, `z̈_Pi = a_i = z̈ + x_i·φ̈`. The station's loads on
//! the hull at its pivot (vertical F_i, forward F_x,i, moment M_i nose-up) are affine in the
//! pivot's acceleration (TrackedStation's `hull.force0` + `hull.forceSlope`·a, and so on):
//!
//! ```text
//! F_i = F0_i + D_i·a_i,   F_x,i = F0x_i + Dx_i·a_i,   M_i = M0_i + DM_i·a_i
//! ```
//!
//! Newton and Euler for the hull:
//!
//! ```text
//! m·z̈ = Σ F_i − m·g
//! J·φ̈ = Σ (x_i·F_i − z_i·F_x,i + M_i)
//! ```
//!
//! With the loads substituted, the accelerations solve the 2 × 2 linear system
//!
//! ```text
//! [ m − Σ D_i          −Σ D_i·x_i        ] [z̈]   [ Σ F0_i − m·g ]
//! [ −Σ T_i            J − Σ T_i·x_i      ] [φ̈] = [ Σ T0_i        ]
//! T_i = x_i·D_i − z_i·Dx_i + DM_i,   T0_i = x_i·F0_i − z_i·F0x_i + M0_i
//! ```
//!
//! in which −D_i is the mass the stations' arms and wheels add to the hull (their inertia
//! reacting at the pivots). The solution is exact for the loads of the instant: no iteration
//! and no algebraic loop. Without the slopes (D = 0) this is the classic explicit coupling,
//! in which the stations' inertia acts on the hull with one step's delay.
//!
//! Roll. With the tracks `B` apart (`tracks.spacing` > 0) the hull also rolls, θ with the
//! left side up, about the CG's longitudinal axis (roll inertia I, the CG on the hull's
//! centre line). The first `tracks.leftStations` stations run on the left track at
//! y_i = +B/2, the others on the right at −B/2; their pivots move with
//! `z_Pi = z + x_i·φ + y_i·θ`, `a_i = z̈ + x_i·φ̈ + y_i·θ̈`, and the roll equation
//! `I·θ̈ = Σ y_i·F_i` joins the two (the stations' own moments act about the lateral axis
//! only):
//!
//! ```text
//! [ m − Σ D_i       −Σ D_i·x_i         −Σ D_i·y_i       ] [z̈]   [ Σ F0_i − m·g ]
//! [ −Σ T_i          J − Σ T_i·x_i      −Σ T_i·y_i       ] [φ̈] = [ Σ T0_i        ]
//! [ −Σ y_i·D_i      −Σ y_i·D_i·x_i     I − Σ y_i²·D_i   ] [θ̈]   [ Σ y_i·F0_i    ]
//! ```
//!
//! With `tracks.spacing` = 0 the hull is the pitch-plane one above, bit for bit.

/// Standard gravity (m/s²), the stations' own.
pub const G: f64 = 9.80665;

/// The most stations one hull carries (the variable table declares this many).
pub const MAX_STATIONS: usize = 16;

/// The hull's accelerations (z̈, φ̈, θ̈): bounce, pitch and roll (0 without roll).
pub type Acc = (f64, f64, f64);

/// A station's loads on the hull: at zero pivot acceleration, and their slopes in it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Loads {
    pub force0: f64,
    pub force_x0: f64,
    pub moment0: f64,
    pub force_slope: f64,
    pub force_x_slope: f64,
    pub moment_slope: f64,
}

impl Loads {
    /// (F, F_x, M) at the pivot acceleration a.
    pub fn at(&self, a: f64) -> [f64; 3] {
        [self.force0 + self.force_slope * a, self.force_x0 + self.force_x_slope * a, self.moment0 + self.moment_slope * a]
    }
}

/// The hull's parameters. Positions are in one datum frame of the hull (x forward, z up);
/// only their differences to the CG enter the equations.
#[derive(Clone, Debug, PartialEq)]
pub struct Hull {
    /// m (kg): the sprung mass the stations carry
    pub mass: f64,
    /// J (kg·m²): about the lateral axis through the CG
    pub pitch_inertia: f64,
    pub cg_x: f64,
    pub cg_z: f64,
    /// the stations in use, `1..=MAX_STATIONS`
    pub station_count: usize,
    /// 1: the stations' loads held over a step; 2: extrapolated linearly ([`advance_linear`])
    pub coupling_order: usize,
    /// pivot positions (x, z) in the datum frame; only the first `station_count` are used
    pub pivots: [(f64, f64); MAX_STATIONS],
    /// where the driver's vertical acceleration is reported (datum x)
    pub driver_x: f64,
    /// I (kg·m²): about the longitudinal axis through the CG
    pub roll_inertia: f64,
    /// B (m): between the tracks' centre lines; 0: no roll
    pub track_spacing: f64,
    /// the stations on the left track, station 1 on; the others are on the right
    pub left_stations: usize,
    /// the driver's seat to the left of the CG (m), for driver.a with roll
    pub driver_y: f64,
}

/// Motion of the CG: bounce from the start position and pitch, with their rates.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Motion {
    pub z: f64,
    pub v: f64,
    pub pitch: f64,
    pub pitch_rate: f64,
    /// roll, the left side up, and its rate (0 without roll)
    pub roll: f64,
    pub roll_rate: f64,
}

/// The 2 × 2 system has no usable solution: its determinant, in words for the message, and
/// whether the effective inertia was usable (the loads then are too large for a finite
/// acceleration).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Singular {
    pub determinant: f64,
    pub inertia_usable: bool,
}

impl Hull {
    /// (x_i, z_i) of station i from the CG.
    pub fn arm(&self, i: usize) -> (f64, f64) {
        let (x, z) = self.pivots[i];
        (x - self.cg_x, z - self.cg_z)
    }

    /// Whether the hull rolls: its tracks are apart.
    pub fn rolls(&self) -> bool {
        self.track_spacing > 0.0
    }

    /// y_i of station i from the CG: +B/2 on the left track, −B/2 on the right.
    pub fn side(&self, i: usize) -> f64 {
        if i < self.left_stations {
            0.5 * self.track_spacing
        } else {
            -0.5 * self.track_spacing
        }
    }

    /// (z̈, φ̈, θ̈) from the stations' loads, solving the system of the module's doc comment
    /// (Cramer's rule). Refused when the effective inertia is not positive definite, as when
    /// slopes that add more than the hull's own mass with the opposite sign are fed in.
    pub fn accelerations(&self, loads: &[Loads]) -> Result<Acc, Singular> {
        if self.rolls() {
            return self.accelerations_with_roll(loads);
        }
        let (mut a11, mut a12, mut a21, mut a22) = (self.mass, 0.0, 0.0, self.pitch_inertia);
        let (mut b1, mut b2) = (-self.mass * G, 0.0);
        for (i, l) in loads.iter().enumerate().take(self.station_count) {
            let (x, z) = self.arm(i);
            let t = x * l.force_slope - z * l.force_x_slope + l.moment_slope;
            a11 -= l.force_slope;
            a12 -= l.force_slope * x;
            a21 -= t;
            a22 -= t * x;
            b1 += l.force0;
            b2 += x * l.force0 - z * l.force_x0 + l.moment0;
        }
        let det = a11 * a22 - a12 * a21;
        // a positive effective mass and inertia, and a solvable system
        if !(a11 > 0.0 && a22 > 0.0 && det > 0.0 && det.is_finite()) {
            return Err(Singular { determinant: det, inertia_usable: false });
        }
        let zdd = (b1 * a22 - a12 * b2) / det;
        let pdd = (a11 * b2 - a21 * b1) / det;
        if !(zdd.is_finite() && pdd.is_finite()) {
            return Err(Singular { determinant: det, inertia_usable: true });
        }
        Ok((zdd, pdd, 0.0))
    }

    /// The 3 × 3 system of bounce, pitch and roll (Cramer's rule).
    fn accelerations_with_roll(&self, loads: &[Loads]) -> Result<Acc, Singular> {
        let mut a = [[self.mass, 0.0, 0.0], [0.0, self.pitch_inertia, 0.0], [0.0, 0.0, self.roll_inertia]];
        let mut b = [-self.mass * G, 0.0, 0.0];
        for (i, l) in loads.iter().enumerate().take(self.station_count) {
            let (x, z) = self.arm(i);
            let y = self.side(i);
            let t = x * l.force_slope - z * l.force_x_slope + l.moment_slope;
            let d = l.force_slope;
            a[0][0] -= d;
            a[0][1] -= d * x;
            a[0][2] -= d * y;
            a[1][0] -= t;
            a[1][1] -= t * x;
            a[1][2] -= t * y;
            a[2][0] -= y * d;
            a[2][1] -= y * d * x;
            a[2][2] -= y * d * y;
            b[0] += l.force0;
            b[1] += x * l.force0 - z * l.force_x0 + l.moment0;
            b[2] += y * l.force0;
        }
        let det3 = |m: &[[f64; 3]; 3]| {
            m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
        };
        let det = det3(&a);
        let minor = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        if !(a[0][0] > 0.0 && a[1][1] > 0.0 && a[2][2] > 0.0 && minor > 0.0 && det > 0.0 && det.is_finite()) {
            return Err(Singular { determinant: det, inertia_usable: false });
        }
        let column = |k: usize| {
            let mut m = a;
            for (row, v) in m.iter_mut().zip(b) {
                row[k] = v;
            }
            det3(&m) / det
        };
        let acc = (column(0), column(1), column(2));
        if !(acc.0.is_finite() && acc.1.is_finite() && acc.2.is_finite()) {
            return Err(Singular { determinant: det, inertia_usable: true });
        }
        Ok(acc)
    }

    /// Station i's pivot acceleration for the hull's accelerations.
    pub fn pivot_acceleration(&self, acc: Acc, i: usize) -> f64 {
        let (x, _) = self.arm(i);
        if self.rolls() {
            acc.0 + x * acc.1 + self.side(i) * acc.2
        } else {
            acc.0 + x * acc.1
        }
    }

    /// Station i's pivot: (z_P, ż_P).
    pub fn pivot(&self, m: &Motion, i: usize) -> (f64, f64) {
        let (x, _) = self.arm(i);
        if self.rolls() {
            let y = self.side(i);
            (m.z + x * m.pitch + y * m.roll, m.v + x * m.pitch_rate + y * m.roll_rate)
        } else {
            (m.z + x * m.pitch, m.v + x * m.pitch_rate)
        }
    }

    /// Mechanical energy: kinetic + gravity (J, zero at rest in the start position).
    pub fn energy(&self, m: &Motion) -> f64 {
        let e = 0.5 * self.mass * m.v * m.v + 0.5 * self.pitch_inertia * m.pitch_rate * m.pitch_rate + self.mass * G * m.z;
        if self.rolls() {
            e + 0.5 * self.roll_inertia * m.roll_rate * m.roll_rate
        } else {
            e
        }
    }
}

/// Advance the motion by h with the accelerations (z̈, φ̈) held, exactly:
/// `z ← z + h·ż + h²·z̈/2`, `ż ← ż + h·z̈`, the same for φ (coupling.order = 1). A station
/// in `hullDriven` with coupling.order = 1 extrapolates its pivot with the same held acceleration, so both sides agree on the
/// pivot's path over the step. Returns the work the stations' loads, held over the step, do
/// on the hull: `Σ F_i·Δz_Pi + Σ (M_i − z_i·F_x,i)·Δφ`, which equals the change of
/// [`Hull::energy`] exactly (for held accelerations the kinetic energy changes by m·z̈·Δz).
pub fn advance(hull: &Hull, m: &mut Motion, acc: Acc, loads: &[Loads], h: f64) -> f64 {
    let (zdd, pdd, rdd) = acc;
    let dz = h * m.v + 0.5 * h * h * zdd;
    let dphi = h * m.pitch_rate + 0.5 * h * h * pdd;
    let dtheta = h * m.roll_rate + 0.5 * h * h * rdd;
    let mut work = 0.0;
    for (i, l) in loads.iter().enumerate().take(hull.station_count) {
        let (x, z) = hull.arm(i);
        let [f, fx, mom] = l.at(hull.pivot_acceleration(acc, i));
        if hull.rolls() {
            work += f * (dz + x * dphi + hull.side(i) * dtheta) + (mom - z * fx) * dphi;
        } else {
            work += f * (dz + x * dphi) + (mom - z * fx) * dphi;
        }
    }
    m.z += dz;
    m.v += h * zdd;
    m.pitch += dphi;
    m.pitch_rate += h * pdd;
    if hull.rolls() {
        m.roll += dtheta;
        m.roll_rate += h * rdd;
    }
    work
}

/// Advance the motion by h with the stations' loads varying linearly over the step, from
/// `loads0` with the accelerations `acc0` (the loads' and the accelerations' of the step's
/// start) to `loads1` with `acc1` (those the loads extrapolated to the step's end give).
/// The hull's equations are linear in the loads, so the accelerations vary linearly too and
/// the motion follows exactly: `z ← z + h·ż + h²·(z̈₀/3 + z̈₁/6)`, `ż ← ż + h·(z̈₀ + z̈₁)/2`,
/// the same for φ. A station in `hullDriven` with coupling.order = 2 extrapolates its pivot's
/// acceleration linearly as well. Returns the loads' work on the hull,
/// `∫ Σ F_i·ż_Pi + (M_i − z_i·F_x,i)·φ̇ dt`: its integrand is a cubic in time, so Simpson's
/// rule gives it exactly, and it equals the change of [`Hull::energy`] (to rounding).
pub fn advance_linear(hull: &Hull, m: &mut Motion, (acc0, loads0): (Acc, &[Loads]), (acc1, loads1): (Acc, &[Loads]), h: f64) -> f64 {
    let (z0, p0, r0) = acc0;
    let (z1, p1, r1) = acc1;
    // pivot loads at both ends: (F_i, M_i − z_i·F_x,i)
    let ends = |loads: &[Loads], acc: Acc, i: usize| {
        let (_, z) = hull.arm(i);
        let [f, fx, mom] = loads[i].at(hull.pivot_acceleration(acc, i));
        (f, mom - z * fx)
    };
    // (ż, φ̇, θ̇) at the fraction s of the step
    let rates = |s: f64| {
        let tau = s * h;
        let vz = m.v + tau * z0 + 0.5 * tau * s * (z1 - z0);
        let vp = m.pitch_rate + tau * p0 + 0.5 * tau * s * (p1 - p0);
        let vr = m.roll_rate + tau * r0 + 0.5 * tau * s * (r1 - r0);
        (vz, vp, vr)
    };
    let power = |s: f64| {
        let (vz, vp, vr) = rates(s);
        let mut p = 0.0;
        for i in 0..hull.station_count {
            let (fa, ma) = ends(loads0, acc0, i);
            let (fb, mb) = ends(loads1, acc1, i);
            let (x, _) = hull.arm(i);
            let v = if hull.rolls() { vz + x * vp + hull.side(i) * vr } else { vz + x * vp };
            p += (fa + s * (fb - fa)) * v + (ma + s * (mb - ma)) * vp;
        }
        p
    };
    let work = h / 6.0 * (power(0.0) + 4.0 * power(0.5) + power(1.0));
    m.z += h * m.v + h * h * (z0 / 3.0 + z1 / 6.0);
    m.v += 0.5 * h * (z0 + z1);
    m.pitch += h * m.pitch_rate + h * h * (p0 / 3.0 + p1 / 6.0);
    m.pitch_rate += 0.5 * h * (p0 + p1);
    if hull.rolls() {
        m.roll += h * m.roll_rate + h * h * (r0 / 3.0 + r1 / 6.0);
        m.roll_rate += 0.5 * h * (r0 + r1);
    }
    work
}

// ---- persistence (FMU states): each type's fields, in order ---------------------------------

fmu_common::persist_fields!(Loads { force0, force_x0, moment0, force_slope, force_x_slope, moment_slope });
fmu_common::persist_fields!(Motion { z, v, pitch, pitch_rate, roll, roll_rate });
// the station count's range (1 to MAX_STATIONS) is the variable table's, checked on restore
fmu_common::persist_fields!(Hull { mass, pitch_inertia, cg_x, cg_z, station_count, coupling_order, pivots, driver_x, roll_inertia, track_spacing, left_stations, driver_y });

#[cfg(test)]
mod tests {
    use super::*;

    fn hull(n: usize) -> Hull {
        let mut pivots = [(0.0, 0.0); MAX_STATIONS];
        for (i, p) in pivots.iter_mut().enumerate().take(n) {
            *p = (1.5 - i as f64, -0.6);
        }
        Hull {
            mass: 1000.0,
            pitch_inertia: 800.0,
            cg_x: -0.2,
            cg_z: 0.1,
            station_count: n,
            coupling_order: 2,
            pivots,
            driver_x: 1.0,
            roll_inertia: 500.0,
            track_spacing: 0.0,
            left_stations: n,
            driver_y: 0.0,
        }
    }

    /// Free fall of a hull whose stations add mass m_a each (slope −m_a, no load):
    /// z̈ = −m·g/(m + n·m_a), φ̈ = 0 by symmetry about the CG (closed form).
    #[test]
    fn added_mass_slows_the_fall() {
        let mut h = hull(2);
        h.pivots[0] = (h.cg_x + 1.0, 0.0);
        h.pivots[1] = (h.cg_x - 1.0, 0.0);
        let l = Loads { force_slope: -150.0, ..Loads::default() };
        let (zdd, pdd, _) = h.accelerations(&[l, l]).unwrap();
        assert!((zdd + 1000.0 * G / 1300.0).abs() < 1e-12, "{zdd}");
        assert!(pdd.abs() < 1e-12);
    }

    /// The solution satisfies Newton's and Euler's equations with the loads at the solved
    /// pivot accelerations (the residuals of the equations as written, not of the system).
    #[test]
    fn the_solution_satisfies_the_equations_of_motion() {
        let h = hull(5);
        let loads: Vec<Loads> = (0..5)
            .map(|i| {
                let k = i as f64;
                Loads { force0: 2500.0 + 100.0 * k, force_x0: 30.0 * k - 50.0, moment0: -400.0 + 20.0 * k, force_slope: -90.0 - k, force_x_slope: 5.0 - k, moment_slope: 0.5 * k }
            })
            .collect();
        let (zdd, pdd, _) = h.accelerations(&loads).unwrap();
        let (mut fz, mut my) = (0.0, 0.0);
        for (i, l) in loads.iter().enumerate() {
            let (x, z) = h.arm(i);
            let [f, fx, m] = l.at(zdd + x * pdd);
            fz += f;
            my += x * f - z * fx + m;
        }
        assert!((h.mass * zdd - (fz - h.mass * G)).abs() < 1e-9 * h.mass * G);
        assert!((h.pitch_inertia * pdd - my).abs() < 1e-9 * h.mass * G);
    }

    /// Over any held-acceleration step the hull's energy changes by the stations' work.
    #[test]
    fn energy_changes_by_the_work_of_the_loads() {
        let h = hull(3);
        let loads = [
            Loads { force0: 4000.0, force_x0: 100.0, moment0: 50.0, force_slope: -80.0, force_x_slope: 3.0, moment_slope: 0.0 },
            Loads { force0: 3000.0, force_x0: -20.0, moment0: -70.0, force_slope: -80.0, force_x_slope: -3.0, moment_slope: 0.0 },
            Loads { force0: 3500.0, force_x0: 0.0, moment0: 10.0, force_slope: -60.0, force_x_slope: 1.0, moment_slope: 0.0 },
        ];
        let mut m = Motion { z: 0.01, v: -0.3, pitch: 0.002, pitch_rate: 0.05, ..Motion::default() };
        let e0 = h.energy(&m);
        let acc = h.accelerations(&loads).unwrap();
        let w = advance(&h, &mut m, acc, &loads, 0.01);
        assert!((h.energy(&m) - e0 - w).abs() < 1e-12 * (h.mass * G * 0.01), "{} vs {}", h.energy(&m) - e0, w);
    }

    /// Over a step with loads varying linearly, the hull's energy changes by the work
    /// `advance_linear` returns, and the motion is that of accelerations linear in time
    /// (closed form: z̈(τ) = z̈₀ + (z̈₁ − z̈₀)·τ/h integrated twice).
    #[test]
    fn a_linear_step_keeps_the_energy_balance_and_follows_the_linear_acceleration() {
        let h = hull(3);
        let l0 = [
            Loads { force0: 4000.0, force_x0: 100.0, moment0: 50.0, force_slope: -80.0, force_x_slope: 3.0, moment_slope: 0.0 },
            Loads { force0: 3000.0, force_x0: -20.0, moment0: -70.0, force_slope: -80.0, force_x_slope: -3.0, moment_slope: 0.0 },
            Loads { force0: 3500.0, force_x0: 0.0, moment0: 10.0, force_slope: -60.0, force_x_slope: 1.0, moment_slope: 0.0 },
        ];
        let mut l1 = l0;
        for (k, l) in l1.iter_mut().enumerate() {
            l.force0 += 900.0 - 400.0 * k as f64;
            l.moment0 -= 30.0;
            l.force_slope -= 5.0;
        }
        let start = Motion { z: 0.01, v: -0.3, pitch: 0.002, pitch_rate: 0.05, ..Motion::default() };
        let mut m = start;
        let e0 = h.energy(&m);
        let (a0, a1) = (h.accelerations(&l0).unwrap(), h.accelerations(&l1).unwrap());
        let dt = 0.01;
        let w = advance_linear(&h, &mut m, (a0, &l0), (a1, &l1), dt);
        assert!((h.energy(&m) - e0 - w).abs() < 1e-12 * (h.mass * G * 0.01), "{} vs {}", h.energy(&m) - e0, w);
        let z = start.z + start.v * dt + a0.0 * dt * dt / 2.0 + (a1.0 - a0.0) * dt * dt / 6.0;
        let v = start.v + a0.0 * dt + (a1.0 - a0.0) * dt / 2.0;
        assert!((m.z - z).abs() < 1e-15 && (m.v - v).abs() < 1e-14, "{m:?}");
        // equal ends: the held step
        let mut held = start;
        let mut lin = start;
        let w_held = advance(&h, &mut held, a0, &l0, dt);
        let w_lin = advance_linear(&h, &mut lin, (a0, &l0), (a0, &l0), dt);
        assert!((held.z - lin.z).abs() < 1e-15 && (w_held - w_lin).abs() < 1e-9 * w_held.abs(), "{held:?} {lin:?} {w_held} {w_lin}");
    }

    fn rolling(n: usize) -> Hull {
        Hull { track_spacing: 2.4, left_stations: n / 2, ..hull(n) }
    }

    fn uneven(n: usize) -> Vec<Loads> {
        (0..n)
            .map(|i| {
                let k = i as f64;
                Loads {
                    force0: 2500.0 + 300.0 * k,
                    force_x0: 30.0 * k - 50.0,
                    moment0: -400.0 + 20.0 * k,
                    force_slope: -90.0 - 7.0 * k,
                    force_x_slope: 5.0 - k,
                    moment_slope: 0.5 * k,
                }
            })
            .collect()
    }

    /// With roll the solution satisfies the three equations of motion with the loads at the
    /// solved pivot accelerations, z̈ + x φ̈ + y θ̈ (the equations as written).
    #[test]
    fn with_roll_the_solution_satisfies_the_equations_of_motion() {
        let h = rolling(6);
        let loads = uneven(6);
        let acc = h.accelerations(&loads).unwrap();
        assert!(acc.2.abs() > 1e-3, "uneven loads roll the hull: {acc:?}");
        let (mut fz, mut my, mut mx) = (0.0, 0.0, 0.0);
        for (i, l) in loads.iter().enumerate() {
            let (x, z) = h.arm(i);
            let [f, fx, m] = l.at(h.pivot_acceleration(acc, i));
            fz += f;
            my += x * f - z * fx + m;
            mx += h.side(i) * f;
        }
        let scale = h.mass * G;
        assert!((h.mass * acc.0 - (fz - h.mass * G)).abs() < 1e-9 * scale);
        assert!((h.pitch_inertia * acc.1 - my).abs() < 1e-9 * scale);
        assert!((h.roll_inertia * acc.2 - mx).abs() < 1e-9 * scale);
    }

    /// Equal loads on both tracks do not roll the hull, and its bounce and pitch are those of
    /// the hull without roll (to rounding: another system, the same solution).
    #[test]
    fn equal_tracks_do_not_roll_the_hull() {
        let flat = hull(6);
        let h = Hull {
            pivots: {
                let mut p = flat.pivots;
                for i in 3..6 {
                    p[i] = p[i - 3];
                }
                p
            },
            ..rolling(6)
        };
        let plane = Hull { pivots: h.pivots, ..flat };
        let mut loads = uneven(3);
        loads.extend(uneven(3));
        let (a, b) = (h.accelerations(&loads).unwrap(), plane.accelerations(&loads).unwrap());
        assert!(a.2.abs() < 1e-12 && (a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12, "{a:?} {b:?}");
        assert_eq!(b.2, 0.0);
    }

    /// With roll, over a held and over a linear step the hull's energy changes by the work of
    /// the loads.
    #[test]
    fn with_roll_the_energy_changes_by_the_work_of_the_loads() {
        let h = rolling(4);
        let l0 = uneven(4);
        let l1: Vec<Loads> = l0.iter().map(|l| Loads { force0: l.force0 * 1.1 - 100.0, ..*l }).collect();
        let start = Motion { z: 0.01, v: -0.3, pitch: 0.002, pitch_rate: 0.05, roll: -0.01, roll_rate: 0.2 };
        let (a0, a1) = (h.accelerations(&l0).unwrap(), h.accelerations(&l1).unwrap());
        let mut m = start;
        let w = advance(&h, &mut m, a0, &l0, 0.01);
        assert!((h.energy(&m) - h.energy(&start) - w).abs() < 1e-12 * (h.mass * G * 0.01));
        let mut m = start;
        let w = advance_linear(&h, &mut m, (a0, &l0), (a1, &l1), 0.01);
        assert!((h.energy(&m) - h.energy(&start) - w).abs() < 1e-11 * (h.mass * G * 0.01));
        assert!(m.roll != start.roll);
    }

    #[test]
    fn slopes_that_cancel_the_mass_are_refused() {
        let h = hull(1);
        let l = Loads { force_slope: 1000.0, ..Loads::default() };
        assert!(h.accelerations(&[l]).is_err());
    }
}
