//! The station as a continuous-time system for an importer's own solver (FMI 2.0 Model
//! Exchange): continuous states, their derivatives, event indicators and the branches of the
//! switches, over the same equations (`Config::evaluate_on`) as co-simulation.
//!
//! States (`NX`), each with a nominal magnitude for the importer's absolute tolerances (the
//! running integrals' nominals are small: they start at 0, and ride.vdv and ride.awRms take
//! their fourth and square roots, which magnify an absolute error near 0):
//!
//! | index | state | unit |
//! |---|---|---|
//! | `X_Z`, `X_V` | hull z, ż | m, m/s |
//! | `X_THETA`, `X_OMEGA` | arm θ, θ̇ (trailingArm; held at θ_s, 0 in equivalentVertical) | rad, rad/s |
//! | `X_ZU`, `X_VU` | unsprung z_u, ż_u (equivalentVertical; held at 0 in trailingArm) | m, m/s |
//! | `X_DISS`, `X_WEXT` | work dissipated, work done by prescribed motions | J |
//! | `X_RIDE` … | the modal states of the Wk and absorbed-power filters (`ride.rs`), real and imaginary parts | m/s |
//! | `X_AW2`, `X_AW4`, `X_AP2` | ∫aw² dt, ∫aw⁴ dt, ∫y_ap² dt | m²/s³, m⁴/s⁷, J |
//!
//! The state vector has one length for every model, so the pair the model does not use is
//! held (derivative 0). In hullDriven the hull's motion is the inputs `hull.zIn`, `hull.vIn`,
//! `hull.aIn`, read as they are at every evaluation: `X_Z` and `X_V` are held at their
//! initial values and not used.
//!
//! Ride filter modes: `ξ' = λ·ξ + a` with the hull acceleration a, in real form
//! `ξ_r' = λ_r·ξ_r − λ_i·ξ_i + a`, `ξ_i' = λ_i·ξ_r + λ_r·ξ_i`. The Wk band limit at 100 Hz
//! (λ = −444 ± 444i s⁻¹) makes the system stiff for an explicit solver: explicit Euler is
//! stable only for steps below 1/444 s.
//!
//! Event indicators (`NZ`). Between events the branches (`Branches`) are held, so the
//! right-hand side is smooth; each indicator is positive while its branch holds and crosses
//! zero where it should change:
//!
//! | index | switch | indicator on the branch "on" / "off" |
//! |---|---|---|
//! | 0 | contact engaged, δ > 0 | δ / −δ |
//! | 1 | contact law not clipped, k_t·δ + c_t·δ̇ > 0 | law / −law (1 while not engaged) |
//! | 2, 3 | bump stop engaged, not clipped | as 0, 1 with its penetration and law |
//! | 4, 5 | rebound stop engaged, not clipped | as 0, 1 |
//! | 6 | damper direction: bump while the strut closes | v + ε / ε − v, v the closing rate |
//! | 7 | gas volume above `EXTENSION_VOLUME`·V_c | V/V_c − 10⁻³ (1 in equivalentVertical) |
//!
//! The gas law is continued below 10⁻³·V_c (`GasSpring::state_extended`), so that every trial
//! state of the importer's solver has finite derivatives (an explicit step may overshoot a
//! stop before the stop's event is located); a real state that gets there ends the
//! simulation (fmi2NewDiscreteStates: terminateSimulation), where co-simulation reports
//! fmi2Discard at V = 0.
//!
//! Indicators of switches that do not exist read 1: the stops in the equivalent model, the
//! damper direction when bump and rebound damping are equal. The damper's indicator has a
//! hysteresis ε = `DAMPER_HYSTERESIS`, so that a station at rest (v = 0 up to rounding) does
//! not chatter between its branches; the cost is that the branch changes up to ε past v = 0,
//! a force error of at most |c_bump − c_rebound|·ε. The damper force is continuous at the
//! switch (only its slope changes), so this is no jump.
//!
//! Road features (the start of a sine, a bump or a half-round, the end of a bump or a
//! half-round, at the ends of the envelope when it is on) are time events. The random road
//! starts with a smooth fade-in and needs none.

use super::branch::{Branches, Clipped};
use super::gas_spring::EXTENSION_VOLUME;
use super::params::{Coupling, Model, RoadProfile};
use super::ride::{RideState, MODES};
use super::station::{Breakdown, Config, Evaluation, Inputs, Instant, Needs, Outputs, Station, E_DISS, NS, Q, QD, W_EXT, Z, ZD};
use super::terrain::Ground;
use nalgebra::Complex;

pub const X_Z: usize = 0;
pub const X_V: usize = 1;
pub const X_THETA: usize = 2;
pub const X_OMEGA: usize = 3;
pub const X_ZU: usize = 4;
pub const X_VU: usize = 5;
pub const X_DISS: usize = 6;
pub const X_WEXT: usize = 7;
pub const X_RIDE: usize = 8;
/// Real states of the ride filters' modes: four complex Wk modes, the absorbed-power filter's
/// real pole and its complex pair.
pub const RIDE_STATES: usize = 11;
pub const X_AW2: usize = X_RIDE + RIDE_STATES;
pub const X_AW4: usize = X_AW2 + 1;
pub const X_AP2: usize = X_AW2 + 2;
/// Number of continuous states.
pub const NX: usize = X_AP2 + 1;
/// Number of event indicators.
pub const NZ: usize = 8;

/// Where each filter mode's real part sits in the state vector, and whether it is complex
/// (its imaginary part follows). Checked against the filters' own modes by a test.
pub const RIDE_LAYOUT: [(usize, bool); MODES] = [(X_RIDE, true), (X_RIDE + 2, true), (X_RIDE + 4, true), (X_RIDE + 6, true), (X_RIDE + 8, false), (X_RIDE + 9, true)];

/// The damper direction's hysteresis (m/s): see the module documentation.
pub const DAMPER_HYSTERESIS: f64 = 1e-6;

/// One continuous state: its variable name, unit, its derivative's unit, description and
/// nominal magnitude.
pub struct StateInfo {
    pub name: &'static str,
    pub unit: Option<&'static str>,
    pub derivative_unit: Option<&'static str>,
    pub description: &'static str,
    pub nominal: f64,
}

macro_rules! st {
    ($name:literal, $unit:expr, $nominal:expr, $desc:literal) => {
        StateInfo { name: $name, unit: $unit, derivative_unit: per_second($unit), description: $desc, nominal: $nominal }
    };
}

/// The unit of a state's derivative.
const fn per_second(unit: Option<&'static str>) -> Option<&'static str> {
    match unit {
        Some(u) => Some(match u.as_bytes() {
            b"m" => "m/s",
            b"m/s" => "m/s2",
            b"rad" => "rad/s",
            b"rad/s" => "rad/s2",
            b"J" => "W",
            b"m2/s3" => "m2/s4",
            b"m4/s7" => "m4/s8",
            _ => panic!("a state unit without its derivative's unit"),
        }),
        None => None,
    }
}

/// The continuous states in order (`NX` rows).
pub const STATES: [StateInfo; NX] = [
    st!("state.hull.z", Some("m"), 0.01, "hull displacement from static (held in hullDriven, where hull.zIn is used)"),
    st!("state.hull.v", Some("m/s"), 0.1, "hull velocity (held in hullDriven, where hull.vIn is used)"),
    st!("state.arm.angle", Some("rad"), 0.1, "arm angle theta (trailingArm; held at the static angle in equivalentVertical)"),
    st!("state.arm.angularVelocity", Some("rad/s"), 1.0, "arm angular velocity (trailingArm; held at 0 in equivalentVertical)"),
    st!("state.unsprung.z", Some("m"), 0.01, "unsprung displacement z_u (equivalentVertical; held at 0 in trailingArm)"),
    st!("state.unsprung.v", Some("m/s"), 0.1, "unsprung velocity (equivalentVertical; held at 0 in trailingArm)"),
    st!("state.energy.dissipated", Some("J"), 100.0, "work dissipated by the damper, the contact and the stops"),
    st!("state.energy.externalWork", Some("J"), 100.0, "work done on the station by the road and, in hullDriven, the hull"),
    st!("state.ride.wk1.re", Some("m/s"), 0.01, "Wk filter, mode of the a-v transition H_t, real part"),
    st!("state.ride.wk1.im", Some("m/s"), 0.01, "Wk filter, mode of H_t, imaginary part"),
    st!("state.ride.wk2.re", Some("m/s"), 0.01, "Wk filter, mode of the upward step H_s, real part"),
    st!("state.ride.wk2.im", Some("m/s"), 0.01, "Wk filter, mode of H_s, imaginary part"),
    st!("state.ride.wk3.re", Some("m/s"), 0.1, "Wk filter, mode of the high-pass band limit H_h, real part"),
    st!("state.ride.wk3.im", Some("m/s"), 0.1, "Wk filter, mode of H_h, imaginary part"),
    st!("state.ride.wk4.re", Some("m/s"), 0.001, "Wk filter, mode of the low-pass band limit H_l (100 Hz), real part"),
    st!("state.ride.wk4.im", Some("m/s"), 0.001, "Wk filter, mode of H_l, imaginary part"),
    st!("state.ride.ap1", Some("m/s"), 0.01, "absorbed-power filter, real mode (s + 63)"),
    st!("state.ride.ap2.re", Some("m/s"), 0.01, "absorbed-power filter, mode of s^2 + 24 s + 750, real part"),
    st!("state.ride.ap2.im", Some("m/s"), 0.01, "absorbed-power filter, mode of s^2 + 24 s + 750, imaginary part"),
    st!("state.ride.aw2Integral", Some("m2/s3"), 1e-6, "integral of ride.aw squared"),
    st!("state.ride.aw4Integral", Some("m4/s7"), 1e-6, "integral of ride.aw to the fourth power"),
    st!("state.ride.ap2Integral", Some("J"), 1e-6, "integral of the absorbed-power filter's output squared"),
];

/// Names of the event indicators, for messages.
pub const INDICATORS: [&str; NZ] = [
    "contact engaged",
    "contact law not clipped",
    "bump stop engaged",
    "bump stop law not clipped",
    "rebound stop engaged",
    "rebound stop law not clipped",
    "damper in bump",
    "gas volume above its floor",
];

/// What Model Exchange adds to a station: the importer's time and states, and the branches
/// held since the last event.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContinuousState {
    pub t: f64,
    pub x: [f64; NX],
    pub branches: Branches,
    /// state events handled so far (branch changes at fmi2NewDiscreteStates)
    pub events: u64,
}

/// The quantities whose signs are the switches: (penetration, law) of the contact and of
/// each stop, and the damper's closing rate.
#[derive(Clone, Copy, Debug)]
struct Switching {
    contact: (f64, f64),
    bump: Option<(f64, f64)>,
    rebound: Option<(f64, f64)>,
    closing: f64,
}

/// The indicator of one side of a switch: positive while the branch `on` holds.
#[inline]
fn side(on: bool, raw: f64) -> f64 {
    if on {
        raw
    } else {
        -raw
    }
}

/// The two indicators of a unilateral spring–damper on branch `b`.
#[inline]
fn pair(b: Clipped, (e, law): (f64, f64)) -> [f64; 2] {
    [side(b.engaged, e), if b.engaged { side(b.pushing, law) } else { 1.0 }]
}

/// Move a unilateral spring–damper to the branch its indicators ask for; true if it moved.
/// An indicator at exactly 0 counts as crossed: an integrator's root finder may stop on the
/// zero itself, and the event must not be lost there (the new branch's indicator then starts
/// at +0 and grows).
fn settle(b: &mut Clipped, s: (f64, f64)) -> bool {
    let [ze, zl] = pair(*b, s);
    if ze <= 0.0 {
        b.engaged = !b.engaged;
        b.pushing = b.engaged && s.1 > 0.0;
        true
    } else if b.engaged && zl <= 0.0 {
        b.pushing = !b.pushing;
        true
    } else {
        false
    }
}

/// What changed between two sets of branches, in words (for the event log).
pub fn describe(before: &Branches, after: &Branches) -> Vec<String> {
    let mut out = vec![];
    for (name, a, b) in [("contact", before.contact, after.contact), ("bump stop", before.bump_stop, after.bump_stop), ("rebound stop", before.rebound_stop, after.rebound_stop)] {
        if a.engaged != b.engaged {
            out.push(format!("{name} {}", if b.engaged { "engages" } else { "releases" }));
        } else if a.pushing != b.pushing {
            out.push(format!("{name} force {}", if b.pushing { "positive again" } else { "clipped to 0" }));
        }
    }
    if before.damper_bump != after.damper_bump {
        out.push(format!("damper to {}", if after.damper_bump { "bump" } else { "rebound" }));
    }
    out
}

/// The station's equations as seen by an importer's solver: configuration, the inputs as
/// last set, the random road's table, and the start time (for the running means).
#[derive(Clone, Copy)]
pub struct Continuous<'a> {
    pub config: &'a Config,
    pub inputs: &'a Inputs,
    pub random: Option<&'a Ground>,
    pub start_time: f64,
}

impl<'a> Continuous<'a> {
    /// The equations of a built station (its configuration, inputs and road table).
    pub fn of(station: &'a Station) -> Continuous<'a> {
        Continuous { config: &station.config, inputs: &station.inputs, random: station.random.as_deref(), start_time: station.start_time }
    }

    fn driven(&self) -> bool {
        self.config.modes.coupling == Coupling::HullDriven
    }

    fn instant(&self, t: f64, branches: Option<&'a Branches>) -> Instant<'a> {
        Instant { t, start_time: self.start_time, inputs: self.inputs, random: self.random, branches, known: None }
    }

    /// The continuous states of a co-simulation station at its communication time (the same
    /// physical state: hull, arm or unsprung mass, energies, ride filters).
    pub fn states_of(station: &Station) -> [f64; NX] {
        let y = station.state();
        let mut x = [0.0; NX];
        x[X_Z] = y[Z];
        x[X_V] = y[ZD];
        match station.config.modes.model {
            Model::TrailingArm => {
                x[X_THETA] = y[Q];
                x[X_OMEGA] = y[QD];
            }
            Model::EquivalentVertical => {
                x[X_THETA] = station.config.statics.arm_angle;
                x[X_ZU] = y[Q];
                x[X_VU] = y[QD];
            }
        }
        x[X_DISS] = y[E_DISS];
        x[X_WEXT] = y[W_EXT];
        let ride = station.ride_state();
        for (k, &(i, complex)) in RIDE_LAYOUT.iter().enumerate() {
            x[i] = ride.modes[k].re;
            if complex {
                x[i + 1] = ride.modes[k].im;
            }
        }
        x[X_AW2] = ride.aw2;
        x[X_AW4] = ride.aw4;
        x[X_AP2] = ride.ap2;
        x
    }

    /// The Model Exchange state of a co-simulation station at its communication time, on the
    /// branches its state is on.
    pub fn start(&self, station: &Station) -> Result<ContinuousState, Breakdown> {
        let x = Self::states_of(station);
        let t = station.time;
        Ok(ContinuousState { t, x, branches: self.branches_at(t, &x)?, events: 0 })
    }

    /// The mechanical state vector of `Config::evaluate` from the continuous states (in
    /// hullDriven the hull's position and velocity are the inputs).
    #[inline]
    pub fn mechanical(&self, x: &[f64; NX]) -> [f64; NS] {
        let mut y = [0.0; NS];
        if self.driven() {
            y[Z] = self.inputs.hull.z;
            y[ZD] = self.inputs.hull.v;
        } else {
            y[Z] = x[X_Z];
            y[ZD] = x[X_V];
        }
        let (q, qd) = match self.config.modes.model {
            Model::TrailingArm => (X_THETA, X_OMEGA),
            Model::EquivalentVertical => (X_ZU, X_VU),
        };
        y[Q] = x[q];
        y[QD] = x[qd];
        y[E_DISS] = x[X_DISS];
        y[W_EXT] = x[X_WEXT];
        y
    }

    /// The ride filters' state held in the continuous states.
    #[inline]
    pub fn ride(x: &[f64; NX]) -> RideState {
        let mut r = RideState::REST;
        for (k, &(i, complex)) in RIDE_LAYOUT.iter().enumerate() {
            r.modes[k] = Complex::new(x[i], if complex { x[i + 1] } else { 0.0 });
        }
        r.aw2 = x[X_AW2];
        r.aw4 = x[X_AW4];
        r.ap2 = x[X_AP2];
        r
    }

    fn switching(&self, y: &[f64; NS], ev: &Evaluation) -> Switching {
        let c = self.config;
        let contact = (ev.penetration, c.contact.law(ev.penetration, ev.road_dz - ev.wheel_rate));
        match c.modes.model {
            Model::TrailingArm => {
                let [b, r] = c.stops.penetrations(y[Q], y[QD]);
                Switching { contact, bump: Some((b.0, c.stops.law(b))), rebound: Some((r.0, c.stops.law(r))), closing: -ev.strut_velocity }
            }
            Model::EquivalentVertical => Switching { contact, bump: None, rebound: None, closing: y[QD] - y[ZD] },
        }
    }

    /// True when bump and rebound damping differ (else the direction is no switch).
    fn damper_switches(&self) -> bool {
        let c = self.config;
        match c.modes.model {
            Model::TrailingArm => c.damper.bump != c.damper.rebound,
            Model::EquivalentVertical => c.equivalent.damping_bump != c.equivalent.damping_rebound,
        }
    }

    fn damper_indicator(&self, bump: bool, closing: f64) -> f64 {
        if !self.damper_switches() {
            1.0
        } else if bump {
            closing + DAMPER_HYSTERESIS
        } else {
            DAMPER_HYSTERESIS - closing
        }
    }

    /// V/V_c above the gas law's extension (1 where there is no gas).
    fn gas_indicator(&self, ev: &Evaluation) -> f64 {
        match self.config.modes.model {
            Model::TrailingArm => ev.gas_volume / self.config.gas.charge_volume - EXTENSION_VOLUME,
            Model::EquivalentVertical => 1.0,
        }
    }

    /// True when the gas volume at the state has reached the extension's floor: the unit
    /// has bottomed, and the simulation cannot go on.
    pub fn exhausted(&self, t: f64, x: &[f64; NX], b: &Branches) -> Option<f64> {
        let y = self.mechanical(x);
        let ev = self.config.evaluate_on(t, &y, self.inputs, self.random, Some(b)).ok()?;
        (self.gas_indicator(&ev) <= 0.0).then_some(ev.gas_volume)
    }

    /// The branches the state is on (at the start, and after an FMU state is restored).
    pub fn branches_at(&self, t: f64, x: &[f64; NX]) -> Result<Branches, Breakdown> {
        let y = self.mechanical(x);
        let ev = self.config.evaluate_on(t, &y, self.inputs, self.random, None)?;
        let s = self.switching(&y, &ev);
        let of = |p: Option<(f64, f64)>| p.map_or(Clipped::default(), |(e, law)| Clipped::of(e, law));
        Ok(Branches { contact: Clipped::of(s.contact.0, s.contact.1), bump_stop: of(s.bump), rebound_stop: of(s.rebound), damper_bump: s.closing > 0.0 })
    }

    /// The state derivatives on the given branches.
    #[inline]
    pub fn derivatives(&self, t: f64, x: &[f64; NX], b: &Branches, dx: &mut [f64; NX]) -> Result<(), Breakdown> {
        let y = self.mechanical(x);
        let ev = self.config.evaluate_on(t, &y, self.inputs, self.random, Some(b))?;
        *dx = [0.0; NX];
        if !self.driven() {
            dx[X_Z] = y[ZD];
            dx[X_V] = ev.zdd;
        }
        let (q, qd) = match self.config.modes.model {
            Model::TrailingArm => (X_THETA, X_OMEGA),
            Model::EquivalentVertical => (X_ZU, X_VU),
        };
        dx[q] = y[QD];
        dx[qd] = ev.qdd;
        dx[X_DISS] = ev.dissipation;
        dx[X_WEXT] = ev.external_power;
        let a = ev.zdd;
        let filters = &self.config.ride;
        let (mut aw, mut ap) = (0.0, 0.0);
        for (k, m) in filters.modal.iter().enumerate() {
            let (i, complex) = RIDE_LAYOUT[k];
            let xi = Complex::new(x[i], if complex { x[i + 1] } else { 0.0 });
            let d = m.pole * xi + a;
            dx[i] = d.re;
            if complex {
                dx[i + 1] = d.im;
            }
            let v = m.weight * (m.residue * xi).re;
            if k < 4 {
                aw += v;
            } else {
                ap += v;
            }
        }
        let aw2 = aw * aw;
        dx[X_AW2] = aw2;
        dx[X_AW4] = aw2 * aw2;
        dx[X_AP2] = ap * ap;
        Ok(())
    }

    /// The event indicators on the given branches.
    #[inline]
    pub fn indicators(&self, t: f64, x: &[f64; NX], b: &Branches, z: &mut [f64; NZ]) -> Result<(), Breakdown> {
        let y = self.mechanical(x);
        let ev = self.config.evaluate_on(t, &y, self.inputs, self.random, Some(b))?;
        let s = self.switching(&y, &ev);
        let [z0, z1] = pair(b.contact, s.contact);
        let [z2, z3] = s.bump.map_or([1.0, 1.0], |p| pair(b.bump_stop, p));
        let [z4, z5] = s.rebound.map_or([1.0, 1.0], |p| pair(b.rebound_stop, p));
        *z = [z0, z1, z2, z3, z4, z5, self.damper_indicator(b.damper_bump, s.closing), self.gas_indicator(&ev)];
        Ok(())
    }

    /// At an event: move every switch whose indicator is negative or zero to its other branch.
    /// Returns the switches that changed (indices into `INDICATORS`, as a bit set). After the
    /// update every indicator is ≥ 0, so one call settles the event.
    pub fn update(&self, t: f64, x: &[f64; NX], b: &mut Branches) -> Result<u32, Breakdown> {
        let y = self.mechanical(x);
        let ev = self.config.evaluate_on(t, &y, self.inputs, self.random, Some(b))?;
        let s = self.switching(&y, &ev);
        let mut changed = 0;
        if settle(&mut b.contact, s.contact) {
            changed |= 0b11;
        }
        if let Some(p) = s.bump {
            if settle(&mut b.bump_stop, p) {
                changed |= 0b1100;
            }
        }
        if let Some(p) = s.rebound {
            if settle(&mut b.rebound_stop, p) {
                changed |= 0b11_0000;
            }
        }
        if self.damper_indicator(b.damper_bump, s.closing) <= 0.0 {
            b.damper_bump = !b.damper_bump;
            changed |= 1 << 6;
        }
        Ok(changed)
    }

    /// The outputs (docs/variables.md) from the continuous states: functions of the states, the
    /// inputs and the branches only.
    pub fn outputs(&self, t: f64, x: &[f64; NX], b: &Branches, needs: Needs) -> Outputs {
        let y = self.mechanical(x);
        let ride = needs.ride.then(|| Self::ride(x));
        self.config.outputs_at(&self.instant(t, Some(b)), &y, ride, x[X_DISS], needs)
    }

    /// The next road feature after t (s), a time event: the start of a sine, a bump or a
    /// half-round (of its envelope, with the wheel's envelope on), the end of a bump or a
    /// half-round.
    pub fn next_time_event(&self, t: f64) -> Option<f64> {
        let road = &self.config.road;
        match road.profile {
            RoadProfile::Sine | RoadProfile::Bump | RoadProfile::HalfRound => Some(road.segment(t).1).filter(|tb| tb.is_finite()),
            RoadProfile::Random | RoadProfile::Measured | RoadProfile::Input => None,
        }
    }

    /// Whether t is a time event of the road (a breakpoint of its profile), where the
    /// right-hand side is not smooth.
    pub fn at_time_event(&self, t: f64) -> bool {
        matches!(self.config.road.profile, RoadProfile::Sine | RoadProfile::Bump | RoadProfile::HalfRound) && self.config.road.at_breakpoint(t)
    }

    /// Nominal magnitudes of the states.
    pub fn nominals() -> [f64; NX] {
        STATES.map(|s| s.nominal)
    }
}

// FMU states
fmu_common::persist_fields!(ContinuousState { t, x, branches, events });

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::params::Params;
    use crate::physics::station::Inputs;

    fn station(p: &Params) -> Station {
        Station::new(p, Inputs::default(), 0.0, None).expect("valid")
    }

    #[test]
    fn the_layout_matches_the_filters_modes() {
        let st = station(&Params::default());
        let modal = st.config.ride.modal;
        let mut next = X_RIDE;
        for (k, &(i, complex)) in RIDE_LAYOUT.iter().enumerate() {
            assert_eq!(i, next, "mode {k} follows the previous one");
            assert_eq!(complex, modal[k].weight == 2.0, "mode {k}: a complex pair iff weight 2");
            next += if complex { 2 } else { 1 };
        }
        assert_eq!(next, X_AW2);
        assert!(STATES.iter().all(|s| s.name.starts_with("state.") && s.nominal > 0.0));
    }

    /// At the static equilibrium every derivative is 0 (up to the static solve's rounding)
    /// and every indicator is positive: no event at rest.
    #[test]
    fn at_rest_nothing_moves_and_no_indicator_is_near_zero() {
        for (model, bump, rebound) in [(1, 1.5e5, 1.5e5), (1, 0.75e5, 3e5), (2, 0.75e5, 3e5)] {
            let p = Params { model, damping_bump: bump, damping_rebound: rebound, road_speed: 0.0, ..Params::default() };
            let st = station(&p);
            let c = Continuous::of(&st);
            let x = Continuous::states_of(&st);
            let b = c.branches_at(0.0, &x).unwrap();
            let mut dx = [1.0; NX];
            c.derivatives(0.0, &x, &b, &mut dx).unwrap();
            assert!(dx.iter().all(|d| d.abs() < 1e-6), "model {model}: {dx:?}");
            let mut z = [0.0; NZ];
            c.indicators(0.0, &x, &b, &mut z).unwrap();
            assert!(z.iter().all(|&v| v >= DAMPER_HYSTERESIS), "model {model}: {z:?}");
            let mut b2 = b;
            assert_eq!(c.update(0.0, &x, &mut b2).unwrap(), 0, "no switch at rest");
        }
    }

    /// On the branches the state is on, the derivatives are those co-simulation integrates
    /// (`Config::evaluate`), state for state.
    #[test]
    fn on_the_states_branches_the_derivatives_are_the_co_simulation_ones() {
        let p = Params { damping_bump: 0.75e5, damping_rebound: 3e5, ..Params::default() };
        let mut st = station(&p);
        st.set_mechanical_state(0.02, 0.2, -0.3, 1.5);
        let c = Continuous::of(&st);
        let x = Continuous::states_of(&st);
        let b = c.branches_at(0.0, &x).unwrap();
        let mut dx = [0.0; NX];
        c.derivatives(0.0, &x, &b, &mut dx).unwrap();
        let ev = st.evaluation().unwrap();
        assert_eq!(dx[X_Z], -0.3);
        assert_eq!(dx[X_V], ev.zdd);
        assert_eq!(dx[X_THETA], 1.5);
        assert_eq!(dx[X_OMEGA], ev.qdd);
        assert_eq!(dx[X_DISS], ev.dissipation);
        assert_eq!(dx[X_WEXT], ev.external_power);
        // the modes at rest are driven by the acceleration alone
        for &(i, _) in &RIDE_LAYOUT {
            assert_eq!(dx[i], ev.zdd);
        }
    }

    /// The indicator of the contact crosses zero where the penetration does, and `update`
    /// moves the branch so that every indicator is positive again.
    #[test]
    fn an_event_settles_the_switch_that_crossed() {
        let st = station(&Params::default());
        let c = Continuous::of(&st);
        let mut x = Continuous::states_of(&st);
        let mut b = c.branches_at(0.0, &x).unwrap();
        assert!(b.contact.engaged && b.contact.pushing);
        // lift the hull and the wheel well above the ground, moving up
        x[X_Z] += 0.1;
        x[X_V] = 0.5;
        let mut z = [0.0; NZ];
        c.indicators(0.0, &x, &b, &mut z).unwrap();
        assert!(z[0] < 0.0, "the contact indicator crossed: {z:?}");
        let changed = c.update(0.0, &x, &mut b).unwrap();
        assert_eq!(changed & 0b11, 0b11);
        assert!(!b.contact.engaged);
        c.indicators(0.0, &x, &b, &mut z).unwrap();
        assert!(z.iter().all(|&v| v > 0.0), "{z:?}");
    }

    /// A state past the gas law's floor (deep in the bump stop, beyond what the polytropic
    /// spring lets a real trajectory reach) has finite derivatives, its indicator is
    /// negative, and `exhausted` reports it.
    #[test]
    fn past_the_gas_floor_the_derivatives_are_finite_and_the_run_ends() {
        let st = station(&Params::default());
        let c = Continuous::of(&st);
        let mut x = Continuous::states_of(&st);
        let b = c.branches_at(0.0, &x).unwrap();
        let floor = EXTENSION_VOLUME * st.config.gas.charge_volume;
        let mut theta = st.config.stops.bump_angle;
        while st.config.gas.volume(st.config.geometry.pose(theta).length) > floor / 2.0 {
            theta -= 1e-3;
            assert!(theta > -1.5, "no gas floor inside the arm's travel");
        }
        x[X_THETA] = theta;
        let mut dx = [0.0; NX];
        c.derivatives(0.0, &x, &b, &mut dx).unwrap();
        assert!(dx.iter().all(|d| d.is_finite()));
        let mut z = [0.0; NZ];
        c.indicators(0.0, &x, &b, &mut z).unwrap();
        assert!(z[7] < 0.0, "{z:?}");
        assert!(c.exhausted(0.0, &x, &b).is_some());
        assert!(c.exhausted(0.0, &Continuous::states_of(&st), &b).is_none());
    }
}
