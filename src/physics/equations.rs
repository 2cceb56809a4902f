//! The station's configuration and equations: everything the parameters fix (geometry, gas,
//! damper, stops, contact, inertia, road, filters, the static state and the equivalent
//! model), and the forces and accelerations at one state (`Config::evaluate`), with the
//! outputs, the mechanical energy and the hull loads computed from them. The integration over
//! time is `station`'s.
//!
//! State vector (`NS` entries):
//!
//! | index | trailingArm | equivalentVertical |
//! |---|---|---|
//! | `Z`, `ZD` | hull z, ż (m, m/s) | hull z, ż |
//! | `Q`, `QD` | arm θ, θ̇ (rad, rad/s) | unsprung z_u, ż_u (m, m/s) |
//! | `E_DISS` | work dissipated so far (J) | same |
//! | `W_EXT` | work done on the station by prescribed motions (J) | same |
//!
//! Heights: with the road at 0 the wheel centre sits at `z_w0 = R − M·g/k_t` and the pivot
//! at `h_P = z_w0 + L·sin θ_s`; so the wheel centre is at `z + h_P − L·sin θ` and
//! `hull.z`, `wheel.z` are measured from the static position (docs/model.md §4).

use super::branch::Branches;
use super::contact::{Contact, ContactLoad};
use super::damper::Damper;
use super::gas_spring::{GasMemo, GasSpring, GasState};
use super::kinematics::{Geometry, Pose};
use super::num::G;
use super::params::{refuse, Coupling, Model, Modes, Params, Refusal, RoadProfile};
use super::ride::{RideFilters, RideState};
use super::road::{Road, RoadInput};
use super::statics::static_angle;
use super::stops::{StopLoad, Stops};
use super::terrain::Ground;
use super::trailing_arm::Inertia;
use super::wheel_load::{wheel_load, WheelLoadPoint};
use crate::math;

pub const Z: usize = 0;
pub const Q: usize = 1;
pub const ZD: usize = 2;
pub const QD: usize = 3;
pub const E_DISS: usize = 4;
pub const W_EXT: usize = 5;
/// Number of states.
pub const NS: usize = W_EXT + 1;

/// The prescribed hull motion at P (hullDriven).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HullInput {
    pub z: f64,
    pub v: f64,
    pub a: f64,
    /// the rate of `a` over the step (m/s³): the importer's derivative of `hull.aIn`
    /// (fmi2SetRealInputDerivatives), or the station's own extrapolation; None: `a` is held
    pub derivative: Option<f64>,
    /// how long after `since` the station's own extrapolation is followed before it is held
    /// (s; [`EXTRAPOLATION_REACH`] times the interval it was fitted on); None: the
    /// importer's derivative, followed over any step
    pub reach: Option<f64>,
    /// time at which `a` was given (s)
    pub since: f64,
}

/// How many of the intervals it was fitted on a line through the last two communication
/// points is followed past the last (docs/model.md §9.3): a master that doubles its step gets
/// the full second order, and one that takes a long step after a very short one (across a
/// jump in `hull.aIn`, say) is not handed the short interval's slope over the long step. The
/// hull applies the same reach to the stations' loads.
pub const EXTRAPOLATION_REACH: f64 = 2.0;

impl HullInput {
    /// The pivot's acceleration at t (docs/model.md §9.3): `a`, held or extended along its
    /// derivative, for at most `reach` past `since`.
    #[inline(always)]
    pub fn acceleration(&self, t: f64) -> f64 {
        match (self.derivative, self.reach) {
            (Some(d), None) => self.a + d * (t - self.since),
            (Some(d), Some(reach)) => self.a + d * (t - self.since).min(reach),
            (None, _) => self.a,
        }
    }
}

/// Everything the importer feeds in.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    pub road: RoadInput,
    pub hull: HullInput,
}

impl Inputs {
    /// True when every real input is a finite number.
    #[inline]
    pub fn all_finite(&self) -> bool {
        let (r, h) = (&self.road, &self.hull);
        [r.z, r.dz, h.z, h.v, h.a].iter().all(|x| x.is_finite()) && h.derivative.is_none_or(f64::is_finite)
    }
}

/// Values fixed by the parameters (docs/model.md §4, §5): the calculated parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StaticState {
    /// θ_s (rad)
    pub arm_angle: f64,
    /// gas pressure at θ_s, absolute (Pa)
    pub gas_pressure: f64,
    pub gas_volume: f64,
    pub strut_length: f64,
    pub strut_force: f64,
    /// M·g (N)
    pub wheel_load: f64,
    /// M·g/k_t (m)
    pub contact_deflection: f64,
    /// wheel-centre height with the road at 0 (m)
    pub wheel_height: f64,
    /// pivot height with the road at 0 and z = 0 (m)
    pub pivot_height: f64,
    /// sin θ_s, cos θ_s
    pub sin: f64,
    pub cos: f64,
}

/// The equivalent vertical model (docs/model.md §5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Equivalent {
    /// k_eq (N/m)
    pub stiffness: f64,
    /// c_eq in bump and rebound (N·s/m)
    pub damping_bump: f64,
    pub damping_rebound: f64,
    /// √(k_eq/M_s)/2π (Hz)
    pub natural_frequency: f64,
}

/// The station's immutable description, built and checked from `Params`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Config {
    pub params: Params,
    pub modes: Modes,
    pub geometry: Geometry,
    pub gas: GasSpring,
    pub damper: Damper,
    pub stops: Stops,
    pub contact: Contact,
    pub inertia: Inertia,
    pub road: Road,
    pub ride: RideFilters,
    pub g: f64,
    pub wheel_radius: f64,
    pub statics: StaticState,
    pub equivalent: Equivalent,
    /// RK4's stability limits for the linearised station, with `solver.method = fixedStep`
    pub rk4_limits: Option<Rk4Limits>,
}

/// The largest stable RK4 step (s) for the fastest linearised modes (`linear::eigenvalues`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rk4Limits {
    /// the station as it rests on the track (the wheel-hop mode bounds it)
    pub resting: f64,
    /// with a stop engaged (trailing arm only; `resting` otherwise)
    pub stops: f64,
}

/// The static gas pressure range (absolute, Pa) outside which fmi2ExitInitializationMode
/// warns: hydro-gas units work at some 50–300 bar static; below 20 bar a unit carries
/// almost nothing (a charge pressure given in bar rather than Pa, or far too low), above
/// 400 bar it is past the pressure its seals and cylinder are built for.
pub const GAS_PRESSURE_RANGE: (f64, f64) = (20e5, 400e5);

/// A step that could not be completed physically.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Breakdown {
    /// the gas volume would reach zero (m³ at the failing evaluation)
    GasExhausted { volume: f64 },
}

/// All forces and motions at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Evaluation {
    pub z: f64,
    pub zd: f64,
    pub zdd: f64,
    /// θ or z_u
    pub q: f64,
    pub qd: f64,
    pub qdd: f64,
    /// wheel centre height (m) and its rate
    pub wheel_height: f64,
    pub wheel_rate: f64,
    pub strut_length: f64,
    pub strut_velocity: f64,
    pub gas_pressure: f64,
    pub gas_volume: f64,
    pub strut_force: f64,
    pub stop: StopLoad,
    pub contact: ContactLoad,
    pub penetration: f64,
    pub road_z: f64,
    pub road_dz: f64,
    pub hull_force: f64,
    pub hull_force_x: f64,
    pub hull_moment: f64,
    /// the trailing arm's generalised force Q_θ (N·m; docs/model.md §3), from which the
    /// loads at zero pivot acceleration follow; NaN in the equivalent model
    pub q_theta: f64,
    /// power dissipated (W) and power fed in by prescribed motions (W)
    pub dissipation: f64,
    pub external_power: f64,
    /// sin θ, cos θ of the arm (trailing arm; the static arm's in the equivalent model)
    pub sin_q: f64,
    pub cos_q: f64,
}

/// Which groups of outputs to compute (see `Station::outputs_for`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Needs {
    pub forces: bool,
    pub rate: bool,
    pub energy: bool,
    /// the ride outputs (the filters read between two steps of the mechanics)
    pub ride: bool,
}

impl Needs {
    pub const NONE: Needs = Needs { forces: false, rate: false, energy: false, ride: false };
    pub const FORCES: Needs = Needs { forces: true, rate: false, energy: false, ride: false };
    pub const RATE: Needs = Needs { forces: false, rate: true, energy: false, ride: false };
    pub const ENERGY: Needs = Needs { forces: false, rate: false, energy: true, ride: false };
    pub const RIDE: Needs = Needs { forces: false, rate: false, energy: false, ride: true };
    pub const ALL: Needs = Needs { forces: true, rate: true, energy: true, ride: true };

    pub fn union(self, o: Needs) -> Needs {
        Needs { forces: self.forces || o.forces, rate: self.rate || o.rate, energy: self.energy || o.energy, ride: self.ride || o.ride }
    }
}

/// Where and when the equations are evaluated: time, start time, the inputs, the random
/// road's table, and the branches of the switches (None: those the state is on).
#[derive(Clone, Copy)]
pub struct Instant<'a> {
    pub t: f64,
    pub start_time: f64,
    pub inputs: &'a Inputs,
    pub random: Option<&'a Ground>,
    pub branches: Option<&'a Branches>,
    /// the evaluation at this instant and state, when already made (with `branches` None)
    pub known: Option<&'a Evaluation>,
}

/// The outputs (docs/variables.md) at one communication point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    pub hull_z: f64,
    pub hull_v: f64,
    pub hull_a: f64,
    pub arm_angle: f64,
    pub arm_angular_velocity: f64,
    pub wheel_z: f64,
    pub wheel_travel: f64,
    pub hsu_length: f64,
    pub hsu_velocity: f64,
    pub hsu_gas_pressure: f64,
    pub hsu_gas_volume: f64,
    pub hsu_force: f64,
    pub hsu_wheel_rate: f64,
    pub track_force: f64,
    pub track_in_contact: bool,
    pub stop_torque: f64,
    pub road_z: f64,
    pub road_dz: f64,
    pub hull_force: f64,
    pub hull_force_x: f64,
    pub hull_moment: f64,
    /// the loads on the hull as affine functions of the pivot acceleration a:
    /// `load = load0 + slope·a` (`Config::load_slopes`)
    pub hull_force0: f64,
    pub hull_force_x0: f64,
    pub hull_moment0: f64,
    pub hull_force_slope: f64,
    pub hull_force_x_slope: f64,
    pub hull_moment_slope: f64,
    pub ride_aw: f64,
    pub ride_aw_rms: f64,
    pub ride_vdv: f64,
    pub ride_absorbed_power: f64,
    pub energy_mechanical: f64,
    pub energy_dissipated: f64,
    pub energy_external_work: f64,
}

/// The stops must lie inside the mechanism's travel: between the strut's two dead centres
/// (where l' = 0 and the slider–crank locks), with the arm trailing (|θ| < 90°). Each stop
/// outside it is named with the limit it passes.
/// The power the ground feeds into the contact (W): `k_t·δ·ḣ + (F_c − k_t·δ)·ż_r`, the
/// spring's part of the force times the rate `ḣ` at which the ground height it sees moves,
/// and the damper's part times the rate `ż_r` it sees. Equal to `F_c·ż_r` when the two
/// rates agree; for an importer's `road.dzIn` over a held `road.zIn` (ḣ = 0) the spring's
/// end stands still, and the energy balance `E_mech + E_diss − W_ext` = const still holds.
#[inline]
fn road_power(contact: &ContactLoad, road_dz: f64, height_dz: f64) -> f64 {
    contact.spring * height_dz + (contact.force - contact.spring) * road_dz
}

fn check_travel(geometry: &Geometry, p: &Params) -> Result<(), Refusal> {
    use std::f64::consts::{FRAC_PI_2, PI};
    let (short, long) = geometry.dead_centres();
    let (bump, rebound) = (p.bump_stop_angle, p.rebound_stop_angle);
    let mut errors = vec![];
    // the branch of the mechanism is the one where the strut lengthens in rebound (l' > 0)
    // at the bump stop; the dead centres nearest above and below bound it
    let ratio_bump = geometry.pose(bump).ratio;
    if !(bump > -FRAC_PI_2) {
        errors.push(refuse("arm.bumpStopAngle", bump, "must be > −90° (−1.5708 rad): the arm trails its pivot"));
    } else if !(ratio_bump > 0.0) {
        errors.push(refuse(
            "arm.bumpStopAngle",
            bump,
            format!(
                "at {:.2}° the strut shortens as the wheel rebounds (dl/dθ = {} m/rad): the stop lies beyond a dead centre of the slider–crank",
                bump.to_degrees(),
                G(ratio_bump)
            ),
        ));
    }
    let next_dead_centre = [short, long].iter().flat_map(|&a| (-2..=2).map(move |k| a + 2.0 * PI * k as f64)).filter(|&a| a > bump).fold(f64::INFINITY, f64::min);
    let upper = next_dead_centre.min(FRAC_PI_2);
    if errors.is_empty() && !(rebound < upper) {
        let what = if upper < FRAC_PI_2 { "the strut's dead centre" } else { "90° (the arm trails its pivot)" };
        errors.push(refuse(
            "arm.reboundStopAngle",
            rebound,
            format!(
                "must be below {what} at {:.2}° ({} rad): the stops' travel from arm.bumpStopAngle = {:.2}° must stay inside the mechanism's travel",
                upper.to_degrees(),
                G(upper),
                bump.to_degrees()
            ),
        ));
    }
    if errors.is_empty() {
        Ok(())
    } else {
        Err(Refusal(errors))
    }
}

impl Config {
    /// Check the parameters (docs/model.md §13) and derive the static state and the equivalent
    /// model; RK4's limits are the linearisation's (`Config::new`, station.rs).
    pub(super) fn derive(params: &Params) -> Result<Config, Refusal> {
        let modes = params.validate()?;
        let p = params;
        let geometry = Geometry::new(p.arm_length, p.arm_cg_distance, p.crank_radius, p.crank_angle, [p.mount_x, p.mount_z]);
        check_travel(&geometry, p)?;
        let charge_length = geometry.strut_length(p.rebound_stop_angle);
        let gas = GasSpring::new(p.piston_diameter, p.charge_volume, p.charge_pressure, p.polytropic_index, p.atmospheric_pressure, charge_length);
        let shortest = geometry.min_length_over(p.bump_stop_angle, p.rebound_stop_angle);
        let v_min = gas.volume(shortest);
        // also a finite pressure there: then the gas is valid over the whole stops' travel
        if v_min <= 0.0 || gas.state(shortest).is_err() {
            return Err(refuse(
                "hsu.chargeVolume",
                p.charge_volume,
                format!(
                    "the gas volume reaches 0 inside the arm's travel (V = {} m³ at the shortest strut, {} m); increase the charge volume or reduce the piston area or crank radius",
                    G(v_min),
                    G(shortest)
                ),
            )
            .into());
        }
        let stops = Stops { bump_angle: p.bump_stop_angle, rebound_angle: p.rebound_stop_angle, stiffness: p.stop_stiffness, damping: p.stop_damping };
        let inertia = Inertia::new(p.hull_mass, p.wheel_mass, p.arm_mass, p.arm_inertia, p.arm_length, p.arm_cg_distance);
        let g = p.g;
        let theta = static_angle(&geometry, &gas, &stops, &inertia, g).map_err(|e| {
            let travel = format!("{:.2}° … {:.2}°", e.lowest.to_degrees(), e.highest.to_degrees());
            if e.overloaded {
                refuse(
                    "hull.mass",
                    p.hull_mass,
                    format!(
                        "no static equilibrium: the wheel load M·g = {} N (hull.mass + wheel.mass + arm.mass) is more than the gas spring and the bump stop can carry anywhere in the mechanism's travel ({travel}); lower hull.mass, or raise hsu.chargePressure or stop.stiffness",
                        G(e.wheel_load),
                    ),
                )
            } else {
                refuse(
                    "hsu.chargePressure",
                    p.charge_pressure,
                    format!(
                        "no static equilibrium: the gas spring pushes the arm past the rebound stop under the wheel load M·g = {} N at every arm angle of the mechanism's travel ({travel}); lower hsu.chargePressure or raise stop.stiffness",
                        G(e.wheel_load),
                    ),
                )
            }
        })?;
        let pose = geometry.pose(theta);
        let gas_state = gas.state(pose.length).map_err(|_| Refusal::from(refuse("hsu.chargeVolume", p.charge_volume, "the gas volume is not positive at the static arm angle")))?;
        let wheel_load_n = inertia.total * g;
        let deflection = wheel_load_n / p.track_stiffness;
        let wheel_height = p.wheel_radius - deflection;
        let statics = StaticState {
            arm_angle: theta,
            gas_pressure: gas_state.pressure,
            gas_volume: gas_state.volume,
            strut_length: pose.length,
            strut_force: gas_state.force,
            wheel_load: wheel_load_n,
            contact_deflection: deflection,
            wheel_height,
            pivot_height: wheel_height + p.arm_length * pose.sin,
            sin: pose.sin,
            cos: pose.cos,
        };
        let point = wheel_load(&geometry, &gas, &inertia, g, theta).map_err(|_| Refusal::from(refuse("hsu.chargeVolume", p.charge_volume, "gas volume not positive at θs")))?;
        let ratio = pose.ratio / (p.arm_length * pose.cos);
        let equivalent = Equivalent {
            stiffness: point.rate,
            damping_bump: p.damping_bump * ratio * ratio,
            damping_rebound: p.damping_rebound * ratio * ratio,
            natural_frequency: (point.rate / p.hull_mass).sqrt() / (2.0 * std::f64::consts::PI),
        };
        if modes.model == Model::EquivalentVertical && !(equivalent.stiffness > 0.0) {
            return Err(refuse("model", 2.0, format!("the equivalent vertical stiffness at θs is {} N/m, not positive", G(equivalent.stiffness))).into());
        }
        let config = Config {
            params: *p,
            modes,
            geometry,
            gas,
            damper: Damper { bump: p.damping_bump, rebound: p.damping_rebound },
            stops,
            contact: Contact { stiffness: p.track_stiffness, damping: p.track_damping },
            inertia,
            road: Road {
                profile: modes.road,
                speed: p.road_speed,
                start: p.road_start,
                offset: p.road_offset,
                amplitude: p.road_amplitude,
                wavelength: p.road_wavelength,
                bump_height: p.road_bump_height,
                bump_length: p.road_bump_length,
                wheel_radius: p.wheel_radius,
                envelope: p.wheel_envelope || modes.road == RoadProfile::HalfRound,
            },
            ride: RideFilters::default(),
            g,
            wheel_radius: p.wheel_radius,
            statics,
            equivalent,
            rk4_limits: None,
        };
        Ok(config)
    }

    /// Plausibility warnings for a valid station (fmi2ExitInitializationMode returns
    /// fmi2Warning with them): a static state resting on a stop, a static gas pressure
    /// outside `GAS_PRESSURE_RANGE`, a fixed step beyond RK4's limit with a stop engaged.
    pub fn warnings(&self) -> Vec<String> {
        let mut w = vec![];
        let s = &self.statics;
        let p = &self.params;
        let deg = s.arm_angle.to_degrees();
        {
            if s.arm_angle <= self.stops.bump_angle {
                w.push(format!(
                    "the static equilibrium rests on the bump stop: static arm angle {deg:.2}° ≤ arm.bumpStopAngle = {:.2}°, static gas pressure {:.1} bar. The HSU cannot carry the wheel load M·g = {} N by itself. Likely causes: hsu.chargePressure too low (it is in Pa, absolute: 110 bar is 1.1e7, not 110e3), or hull.mass = {} kg too heavy for the unit",
                    self.stops.bump_angle.to_degrees(),
                    s.gas_pressure / 1e5,
                    G(s.wheel_load),
                    G(p.hull_mass)
                ));
            } else if s.arm_angle >= self.stops.rebound_angle {
                w.push(format!(
                    "the static equilibrium rests on the rebound stop: static arm angle {deg:.2}° ≥ arm.reboundStopAngle = {:.2}°: the gas spring lifts the station off its travel. Likely causes: hsu.chargePressure = {} Pa too high for the load, or hull.mass = {} kg too light (a unit value in kg vs t?)",
                    self.stops.rebound_angle.to_degrees(),
                    G(p.charge_pressure),
                    G(p.hull_mass)
                ));
            }
        }
        let (lo, hi) = GAS_PRESSURE_RANGE;
        if !(lo..=hi).contains(&s.gas_pressure) {
            w.push(format!(
                "the static gas pressure {:.1} bar lies outside the working range of hydro-gas units, {:.0}–{:.0} bar: check hsu.chargePressure = {} Pa (absolute, in Pa), hsu.chargeVolume = {} m³ and hull.mass = {} kg",
                s.gas_pressure / 1e5,
                lo / 1e5,
                hi / 1e5,
                G(p.charge_pressure),
                G(p.charge_volume),
                G(p.hull_mass)
            ));
        }
        if let Some(l) = self.rk4_limits {
            if p.solver_fixed_step > l.stops {
                w.push(format!(
                    "solver.fixedStep = {} s is stable at rest but not with a stop engaged (stop.stiffness = {} N·m/rad allows up to {} s): RK4 will diverge if the arm reaches a stop; a Discard then names this setting",
                    G(p.solver_fixed_step),
                    G(p.stop_stiffness),
                    G(l.stops)
                ));
            }
        }
        w
    }

    /// The static wheel-load characteristic at arm angle θ (docs/model.md §5).
    pub fn wheel_load_at(&self, theta: f64) -> Option<WheelLoadPoint> {
        wheel_load(&self.geometry, &self.gas, &self.inertia, self.g, theta).ok()
    }

    /// Wheel travel from static, positive in bump: `L·(sin θ_s − sin θ)` (m).
    pub fn wheel_travel(&self, theta: f64) -> f64 {
        self.geometry.arm_length * (self.statics.sin - math::sin_cos(theta).0)
    }

    fn driven(&self) -> bool {
        self.modes.coupling == Coupling::HullDriven
    }

    /// True when no input enters the equations (freeHull on a built-in road): the integrator
    /// may then step across communication points (dense output).
    pub fn dense(&self) -> bool {
        self.modes.coupling == Coupling::FreeHull && self.modes.road != RoadProfile::Input
    }

    /// All forces and accelerations at (t, y).
    #[inline]
    pub fn evaluate(&self, t: f64, y: &[f64; NS], inputs: &Inputs, random: Option<&Ground>) -> Result<Evaluation, Breakdown> {
        self.evaluate_on(t, y, inputs, random, None)
    }

    /// As `evaluate`, with the switches of the force laws on the given branches rather than
    /// on those of the state (Model Exchange between events); None: those of the state.
    #[inline]
    pub fn evaluate_on(&self, t: f64, y: &[f64; NS], inputs: &Inputs, random: Option<&Ground>, branches: Option<&Branches>) -> Result<Evaluation, Breakdown> {
        self.evaluate_in(t, y, inputs, random, branches, &GasMemo::default())
    }

    /// `evaluate_on`, with the gas pressure at the last grid volume remembered in `memo`
    /// (`gas_spring`): the same result, with less work when the volume stays near.
    #[inline]
    pub fn evaluate_in(&self, t: f64, y: &[f64; NS], inputs: &Inputs, random: Option<&Ground>, branches: Option<&Branches>, memo: &GasMemo) -> Result<Evaluation, Breakdown> {
        let (road_z, road_dz) = self.road.at(t, &inputs.road, random);
        let road = (road_z, road_dz, self.road.height_rate(&inputs.road, road_dz));
        match self.modes.model {
            Model::TrailingArm => self.evaluate_arm(y, inputs.hull.acceleration(t), road, branches, memo),
            Model::EquivalentVertical => Ok(self.evaluate_equivalent(y, inputs.hull.acceleration(t), road, branches)),
        }
    }

    #[inline]
    fn evaluate_arm(
        &self,
        y: &[f64; NS],
        hull_a: f64,
        (road_z, road_dz, height_dz): (f64, f64, f64),
        branches: Option<&Branches>,
        memo: &GasMemo,
    ) -> Result<Evaluation, Breakdown> {
        let (z, zd, theta, omega) = (y[Z], y[ZD], y[Q], y[QD]);
        let pose: Pose = self.geometry.pose(theta);
        let gas: GasState = match branches {
            None => self.gas.state_in(pose.length, memo).map_err(|e| Breakdown::GasExhausted { volume: e.volume })?,
            // Model Exchange: a value at every trial state of the importer's solver
            Some(_) => self.gas.state_extended(pose.length),
        };
        let l_dot = pose.ratio * omega;
        let damper_force = match branches {
            None => self.damper.force(l_dot),
            Some(b) => self.damper.force_on(b.damper_bump, l_dot),
        };
        let strut_force = gas.force + damper_force;
        let stop = match branches {
            None => self.stops.load(theta, omega),
            Some(b) => self.stops.load_on(b.bump_stop, b.rebound_stop, theta, omega),
        };
        let big_l = self.geometry.arm_length;
        let wheel_height = z + self.statics.pivot_height - big_l * pose.sin;
        let wheel_rate = zd - big_l * pose.cos * omega;
        let penetration = road_z + self.wheel_radius - wheel_height;
        let contact = match branches {
            None => self.contact.load(penetration, road_dz - wheel_rate),
            Some(b) => self.contact.load_on(b.contact, penetration, road_dz - wheel_rate),
        };
        let fc = contact.force;
        let m = &self.inertia;
        let q_theta = strut_force * pose.ratio + self.g * m.first_moment * pose.cos - fc * big_l * pose.cos + stop.torque;
        let (zdd, qdd) = if self.driven() {
            (hull_a, m.driven_acceleration(pose.cos, hull_a, q_theta))
        } else {
            m.free_accelerations(pose.cos, pose.sin, omega, fc - m.total * self.g, q_theta)
        };
        let (hull_force, hull_force_x) = m.hull_force(pose.cos, pose.sin, omega, qdd, zdd, fc, self.g);
        let damper_power = -damper_force * l_dot;
        let external_power = road_power(&contact, road_dz, height_dz) + if self.driven() { -hull_force * zd } else { 0.0 };
        Ok(Evaluation {
            z,
            zd,
            zdd,
            q: theta,
            qd: omega,
            qdd,
            wheel_height,
            wheel_rate,
            strut_length: pose.length,
            strut_velocity: l_dot,
            gas_pressure: gas.pressure,
            gas_volume: gas.volume,
            strut_force,
            stop,
            contact,
            penetration,
            road_z,
            road_dz,
            hull_force,
            hull_force_x,
            hull_moment: -(strut_force * pose.ratio + stop.torque),
            q_theta,
            dissipation: damper_power + contact.dissipation + stop.dissipation,
            external_power,
            sin_q: pose.sin,
            cos_q: pose.cos,
        })
    }

    /// The equivalent vertical model: hull z and unsprung z_u joined by a linear spring k_eq
    /// preloaded with M_s·g and the asymmetric damper c_eq, and the same contact:
    /// `M_s·z̈ = F_s − M_s·g`, `m_u·z̈_u = F_c − m_u·g − F_s`, where, with the compression
    /// `x = z_u − z`, `F_s = M_s·g + k_eq·x + c_eq·ẋ` (c_eq in bump while ẋ > 0).
    #[inline]
    fn evaluate_equivalent(&self, y: &[f64; NS], hull_a: f64, (road_z, road_dz, height_dz): (f64, f64, f64), branches: Option<&Branches>) -> Evaluation {
        let (z, zd, zu, zud) = (y[Z], y[ZD], y[Q], y[QD]);
        let eq = &self.equivalent;
        let m = &self.inertia;
        let x = zu - z;
        let xd = zud - zd;
        let bump = branches.map_or(xd > 0.0, |b| b.damper_bump);
        let c = if bump { eq.damping_bump } else { eq.damping_rebound };
        let spring = m.hull * self.g + eq.stiffness * x + c * xd;
        let wheel_height = self.statics.wheel_height + zu;
        let penetration = road_z + self.wheel_radius - wheel_height;
        let contact = match branches {
            None => self.contact.load(penetration, road_dz - zud),
            Some(b) => self.contact.load_on(b.contact, penetration, road_dz - zud),
        };
        let zdd = if self.driven() { hull_a } else { (spring - m.hull * self.g) / m.hull };
        let qdd = (contact.force - m.unsprung * self.g - spring) / m.unsprung;
        let s = &self.statics;
        let external_power = road_power(&contact, road_dz, height_dz) + if self.driven() { -spring * zd } else { 0.0 };
        Evaluation {
            z,
            zd,
            zdd,
            q: zu,
            qd: zud,
            qdd,
            wheel_height,
            wheel_rate: zud,
            strut_length: s.strut_length,
            strut_velocity: 0.0,
            gas_pressure: s.gas_pressure,
            gas_volume: s.gas_volume,
            strut_force: s.strut_force,
            stop: StopLoad::default(),
            contact,
            penetration,
            road_z,
            road_dz,
            hull_force: spring,
            hull_force_x: 0.0,
            // the equivalent spring stands at the wheel's static position x_W = −L·cos θ_s
            hull_moment: -self.geometry.arm_length * s.cos * spring,
            q_theta: f64::NAN,
            dissipation: c * xd * xd + contact.dissipation,
            external_power,
            sin_q: s.sin,
            cos_q: s.cos,
        }
    }

    /// The outputs (docs/variables.md) at one instant and state `y`, with the ride filters' state
    /// (if asked for) and the dissipated energy to report, computing only what `needs`
    /// asks for: the state-only outputs always; the force evaluation (accelerations, strut,
    /// contact, stop, road and hull loads), the wheel rate and the mechanical energy on
    /// request. Outputs not asked for read NaN.
    pub fn outputs_at(&self, at: &Instant<'_>, y: &[f64; NS], ride: Option<RideState>, dissipated: f64, needs: Needs) -> Outputs {
        let c = self;
        let unset = || Evaluation {
            zdd: f64::NAN,
            strut_length: f64::NAN,
            strut_velocity: f64::NAN,
            gas_pressure: f64::NAN,
            gas_volume: f64::NAN,
            strut_force: f64::NAN,
            stop: StopLoad { torque: f64::NAN, energy: f64::NAN, dissipation: f64::NAN },
            contact: ContactLoad { force: f64::NAN, energy: f64::NAN, dissipation: f64::NAN, spring: f64::NAN },
            road_z: f64::NAN,
            road_dz: f64::NAN,
            hull_force: f64::NAN,
            hull_force_x: f64::NAN,
            hull_moment: f64::NAN,
            q_theta: f64::NAN,
            sin_q: f64::NAN,
            cos_q: f64::NAN,
            ..Evaluation::default()
        };
        let ev = if needs.forces || needs.energy {
            // an accepted state always evaluates; NaN rather than a plausible value otherwise
            match at.known {
                Some(ev) => *ev,
                None => c.evaluate_on(at.t, y, at.inputs, at.random, at.branches).unwrap_or_else(|_| unset()),
            }
        } else {
            unset()
        };
        let (aw, _) = ride.map_or((f64::NAN, f64::NAN), |r| c.ride.outputs(&r));
        let (aw2, aw4, ap2) = ride.map_or((f64::NAN, f64::NAN, f64::NAN), |r| (r.aw2, r.aw4, r.ap2));
        let elapsed = at.t - at.start_time;
        let mean = |integral: f64| if elapsed > 0.0 { integral / elapsed } else { 0.0 };
        let s = &c.statics;
        // sin θ and cos θ from the evaluation, when there is one
        let (sin, cos) = if ev.sin_q.is_nan() { math::sin_cos(y[Q]) } else { (ev.sin_q, ev.cos_q) };
        let (theta, omega, travel, wheel_z, rate) = match c.modes.model {
            Model::TrailingArm => {
                let travel = c.geometry.arm_length * (s.sin - sin);
                let rate = if needs.rate { c.wheel_load_at(y[Q]).map_or(f64::NAN, |p| p.rate) } else { f64::NAN };
                (y[Q], y[QD], travel, y[Z] + travel, rate)
            }
            Model::EquivalentVertical => (s.arm_angle, 0.0, y[Q] - y[Z], y[Q], c.equivalent.stiffness),
        };
        let slopes = if needs.forces { c.load_slopes_at(sin, cos) } else { [f64::NAN; 3] };
        let zero_acceleration = c.loads_at_zero_acceleration(&ev, sin, cos, y[QD]);
        Outputs {
            hull_z: y[Z],
            hull_v: y[ZD],
            hull_a: ev.zdd,
            arm_angle: theta,
            arm_angular_velocity: omega,
            wheel_z,
            wheel_travel: travel,
            hsu_length: ev.strut_length,
            hsu_velocity: ev.strut_velocity,
            hsu_gas_pressure: ev.gas_pressure,
            hsu_gas_volume: ev.gas_volume,
            hsu_force: ev.strut_force,
            hsu_wheel_rate: rate,
            track_force: ev.contact.force,
            track_in_contact: ev.contact.force > 0.0,
            stop_torque: ev.stop.torque,
            road_z: ev.road_z,
            road_dz: ev.road_dz,
            hull_force: ev.hull_force,
            hull_force_x: ev.hull_force_x,
            hull_moment: ev.hull_moment,
            hull_force0: zero_acceleration[0],
            hull_force_x0: zero_acceleration[1],
            hull_moment0: zero_acceleration[2],
            hull_force_slope: slopes[0],
            hull_force_x_slope: slopes[1],
            hull_moment_slope: slopes[2],
            ride_aw: aw,
            // the integrals of squares are non-negative by construction (`ride::integrals`);
            // the clamp only guards the square roots against a rounding of -0
            ride_aw_rms: mean(aw2.max(0.0)).sqrt(),
            ride_vdv: aw4.max(0.0).sqrt().sqrt(),
            ride_absorbed_power: mean(ap2.max(0.0)),
            energy_mechanical: if needs.energy { c.mechanical_energy(y, &ev) } else { f64::NAN },
            energy_dissipated: dissipated,
            energy_external_work: y[W_EXT],
        }
    }

    /// ∂(F_z, F_x, M)/∂a: how the station's loads on the hull at P change with the pivot's
    /// vertical acceleration a at a given state, the arm's inertia being the only path
    /// (docs/model.md §3). With `θ̈ = (Q_θ + S·cos θ·a)/J_p`, `F_z = F_c − m_u·(g + a) + S·(cos θ·θ̈ −
    /// sin θ·θ̇²)` and `F_x = −S·(sin θ·θ̈ + cos θ·θ̇²)`: `∂F_z/∂a = −m_u + S²cos²θ/J_p`,
    /// `∂F_x/∂a = −S²·sin θ·cos θ/J_p`; the moment (strut and stop) does not depend on a.
    /// The equivalent model's spring and damper do not either. The loads are exactly affine
    /// in a, so a hull solver that knows these needs no iteration (docs/vehicle.md, the hull FMU).
    pub fn load_slopes(&self, y: &[f64; NS]) -> [f64; 3] {
        let (sin, cos) = math::sin_cos(y[Q]);
        self.load_slopes_at(sin, cos)
    }

    /// (F_z, F_x, M) at zero pivot acceleration, the affine part of the loads on the hull
    /// (docs/model.md §3): for the trailing arm `F_z = F_c − m_u·g + S·(cos θ·θ̈₀ − sin θ·θ̇²)`,
    /// `F_x = −S·(sin θ·θ̈₀ + cos θ·θ̇²)` with `θ̈₀ = Q_θ/J_p`, and the moment, which does not
    /// depend on the acceleration; the equivalent model's loads do not depend on it either.
    /// Computed from the forces of the instant, not as `F − (∂F/∂a)·a`, so that they do not
    /// depend on `hull.aIn` at all, as declared.
    pub fn loads_at_zero_acceleration(&self, ev: &Evaluation, sin: f64, cos: f64, omega: f64) -> [f64; 3] {
        match self.modes.model {
            Model::TrailingArm => {
                let m = &self.inertia;
                let (f, fx) = m.hull_force(cos, sin, omega, m.driven_acceleration(cos, 0.0, ev.q_theta), 0.0, ev.contact.force, self.g);
                [f, fx, ev.hull_moment]
            }
            Model::EquivalentVertical => [ev.hull_force, ev.hull_force_x, ev.hull_moment],
        }
    }

    /// `load_slopes` at an arm angle given by its sine and cosine.
    #[inline]
    pub fn load_slopes_at(&self, sin: f64, cos: f64) -> [f64; 3] {
        match self.modes.model {
            Model::TrailingArm => {
                let m = &self.inertia;
                let s2 = m.first_moment * m.first_moment / m.pivot_inertia;
                [-m.unsprung + s2 * cos * cos, -s2 * sin * cos, 0.0]
            }
            Model::EquivalentVertical => [0.0; 3],
        }
    }

    /// Mechanical energy (J): kinetic + gravity + gas + contact spring + stop spring
    /// (+ the equivalent spring). In hullDriven the hull's own mass is not part of the
    /// station: the hull's work enters through `energy.externalWork`.
    pub fn mechanical_energy(&self, y: &[f64; NS], ev: &Evaluation) -> f64 {
        let m = &self.inertia;
        let hull = if self.driven() { 0.0 } else { m.hull };
        let g = self.g;
        let (z, zd, q, qd) = (y[Z], y[ZD], y[Q], y[QD]);
        match self.modes.model {
            Model::TrailingArm => {
                let (s, c) = math::sin_cos(q);
                let kinetic = 0.5 * (hull + m.unsprung) * zd * zd + 0.5 * m.pivot_inertia * qd * qd - m.first_moment * c * zd * qd;
                let gravity = g * ((hull + m.unsprung) * z - m.first_moment * s);
                let gas = self.gas.state(ev.strut_length).map(|st| self.gas.potential(&st)).unwrap_or(f64::INFINITY);
                kinetic + gravity + gas + ev.contact.energy + ev.stop.energy
            }
            Model::EquivalentVertical => {
                let kinetic = 0.5 * hull * zd * zd + 0.5 * m.unsprung * qd * qd;
                let gravity = g * (hull * z + m.unsprung * q);
                let k = self.equivalent.stiffness;
                let stretch = (q - z) + m.hull * g / k;
                kinetic + gravity + 0.5 * k * stretch * stretch + ev.contact.energy
            }
        }
    }
}

// FMU states
fmu_common::persist_fields!(HullInput { z, v, a, derivative, reach, since });
fmu_common::persist_fields!(Inputs { road, hull });
