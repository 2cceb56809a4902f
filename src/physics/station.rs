//! One road-wheel station: its configuration, state, integration and outputs.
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
//! The ride filters (`ride.rs`) are not in this vector: they are linear, and one of their
//! sections is stiff, so they are advanced exactly over each accepted step of these states
//! (`RideTrack`), driven by the hull acceleration over the step.
//!
//! In hullDriven, z and ż are reset to the inputs `hull.zIn`, `hull.vIn` at every
//! communication point and follow `z̈ = hull.aIn` in between: the constant-acceleration
//! extrapolation of SPEC §4.
//!
//! Heights: with the road at 0 the wheel centre sits at `z_w0 = R − M·g/k_t` and the pivot
//! at `h_P = z_w0 + L·sin θ_s`; so the wheel centre is at `z + h_P − L·sin θ` and
//! `hull.z`, `wheel.z` are measured from the static position (SPEC §5).

use super::branch::Branches;
use super::contact::{Contact, ContactLoad};
use super::damper::Damper;
use super::gas_spring::{GasSpring, GasState};
use super::kinematics::{Geometry, Pose};
use super::num::G;
use super::params::{refuse, Coupling, Model, Modes, ParamError, Params, Refusal, RoadProfile, SolverMethod};
use super::random_road::RandomRoad;
use super::ride::{RideFilters, RideState, RideTrack};
use super::road::{Road, RoadInput};
use super::statics::static_angle;
use super::stops::{StopLoad, Stops};
use super::trailing_arm::Inertia;
use super::wheel_load::{wheel_load, WheelLoadPoint};
use crate::math;
use crate::solver::{rk4_advance, Accepted, Dopri5, OdeSystem, SolverError};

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
        [r.z, r.dz, h.z, h.v, h.a].iter().all(|x| x.is_finite())
    }
}

/// Values fixed by the parameters (SPEC §5, §6): the calculated parameters.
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

/// The equivalent vertical model (SPEC §6).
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

/// Internal steps (accepted or rejected) one fmi2DoStep may take. A sane run needs fewer
/// per call: 1 000 s of road in one call takes 4.3·10⁵ steps on class D at 10 m/s and
/// 6.8·10⁵ on class H at 20 m/s at the default tolerance, 6.2·10⁶ on class D at the
/// tightest, 1e-12 (`cargo run --release --example step_budget`). 10⁷ steps are 5–10 s
/// of CPU on this project's 2-core machine.
pub const STEP_BUDGET: u64 = 10_000_000;

/// A step that could not be completed physically.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Breakdown {
    /// the gas volume would reach zero (m³ at the failing evaluation)
    GasExhausted { volume: f64 },
}

/// Why `advance` stopped short.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stop {
    /// the integrator (or the model inside it) failed
    Solver(SolverError<Breakdown>),
    /// RK4 is diverging: the energy audit is off by `residual` (J) against `exchanged`, the
    /// energy that has flowed so far, at t
    EnergyDrift { t: f64, residual: f64, exchanged: f64 },
    /// the step needs more internal steps than `STEP_BUDGET` (`needed`, when known before
    /// starting: then no work was done)
    Budget { t: f64, needed: Option<f64> },
}

/// Why `advance` stopped short, and where the station stands.
#[derive(Clone, Debug, PartialEq)]
pub struct StepFailure {
    /// last time reached with a valid state (s): the station's time after the failure
    pub last_good_time: f64,
    pub reason: Stop,
    /// the reason in words, naming the setting to change where a setting is the cause
    pub message: String,
}

impl std::fmt::Display for StepFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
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
    /// power dissipated (W) and power fed in by prescribed motions (W)
    pub dissipation: f64,
    pub external_power: f64,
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
    pub random: Option<&'a RandomRoad>,
    pub branches: Option<&'a Branches>,
}

/// The outputs of SPEC §10 at one communication point.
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
    /// Check the parameters (SPEC §11) and derive the static state and the equivalent model.
    pub fn new(params: &Params) -> Result<Config, Refusal> {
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
        let mut config = Config {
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
        if modes.solver == SolverMethod::FixedStep {
            let resting = super::linear::rk4_stable_step(&super::linear::eigenvalues(&config, false));
            let stops = if modes.model == Model::TrailingArm { super::linear::rk4_stable_step(&super::linear::eigenvalues(&config, true)) } else { resting };
            config.rk4_limits = Some(Rk4Limits { resting, stops });
            if p.solver_fixed_step > resting {
                return Err(refuse(
                    "solver.fixedStep",
                    p.solver_fixed_step,
                    format!(
                        "RK4 is unstable at this step: the station's fastest linearised mode at rest (the wheel hop on the track, track.stiffness = {} N/m) allows steps up to {} s",
                        G(p.track_stiffness),
                        G(resting)
                    ),
                )
                .into());
            }
        }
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

    /// The static wheel-load characteristic at arm angle θ (SPEC §6).
    pub fn wheel_load_at(&self, theta: f64) -> Option<WheelLoadPoint> {
        wheel_load(&self.geometry, &self.gas, &self.inertia, self.g, theta).ok()
    }

    /// Wheel travel from static, positive in bump: `L·(sin θ_s − sin θ)` (m).
    pub fn wheel_travel(&self, theta: f64) -> f64 {
        self.geometry.arm_length * (self.statics.sin - math::sin(theta))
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
    pub fn evaluate(&self, t: f64, y: &[f64; NS], inputs: &Inputs, random: Option<&RandomRoad>) -> Result<Evaluation, Breakdown> {
        self.evaluate_on(t, y, inputs, random, None)
    }

    /// As `evaluate`, with the switches of the force laws on the given branches rather than
    /// on those of the state (Model Exchange between events); None: those of the state.
    #[inline]
    pub fn evaluate_on(&self, t: f64, y: &[f64; NS], inputs: &Inputs, random: Option<&RandomRoad>, branches: Option<&Branches>) -> Result<Evaluation, Breakdown> {
        let road = self.road.at(t, &inputs.road, random);
        match self.modes.model {
            Model::TrailingArm => self.evaluate_arm(y, inputs, road, branches),
            Model::EquivalentVertical => Ok(self.evaluate_equivalent(y, inputs, road, branches)),
        }
    }

    #[inline]
    fn evaluate_arm(&self, y: &[f64; NS], inputs: &Inputs, (road_z, road_dz): (f64, f64), branches: Option<&Branches>) -> Result<Evaluation, Breakdown> {
        let (z, zd, theta, omega) = (y[Z], y[ZD], y[Q], y[QD]);
        let pose: Pose = self.geometry.pose(theta);
        let gas: GasState = match branches {
            None => self.gas.state(pose.length).map_err(|e| Breakdown::GasExhausted { volume: e.volume })?,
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
            (inputs.hull.a, m.driven_acceleration(pose.cos, inputs.hull.a, q_theta))
        } else {
            m.free_accelerations(pose.cos, pose.sin, omega, fc - m.total * self.g, q_theta)
        };
        let (hull_force, hull_force_x) = m.hull_force(pose.cos, pose.sin, omega, qdd, zdd, fc, self.g);
        let damper_power = -damper_force * l_dot;
        let external_power = fc * road_dz + if self.driven() { -hull_force * zd } else { 0.0 };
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
            dissipation: damper_power + contact.dissipation + stop.dissipation,
            external_power,
        })
    }

    /// The equivalent vertical model: hull z and unsprung z_u joined by a linear spring k_eq
    /// preloaded with M_s·g and the asymmetric damper c_eq, and the same contact:
    /// `M_s·z̈ = F_s − M_s·g`, `m_u·z̈_u = F_c − m_u·g − F_s`, where, with the compression
    /// `x = z_u − z`, `F_s = M_s·g + k_eq·x + c_eq·ẋ` (c_eq in bump while ẋ > 0).
    #[inline]
    fn evaluate_equivalent(&self, y: &[f64; NS], inputs: &Inputs, (road_z, road_dz): (f64, f64), branches: Option<&Branches>) -> Evaluation {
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
        let zdd = if self.driven() { inputs.hull.a } else { (spring - m.hull * self.g) / m.hull };
        let qdd = (contact.force - m.unsprung * self.g - spring) / m.unsprung;
        let s = &self.statics;
        let external_power = contact.force * road_dz + if self.driven() { -spring * zd } else { 0.0 };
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
            dissipation: c * xd * xd + contact.dissipation,
            external_power,
        }
    }

    /// The outputs of SPEC §10 at one instant and state `y`, with the ride filters' state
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
            contact: ContactLoad { force: f64::NAN, energy: f64::NAN, dissipation: f64::NAN },
            road_z: f64::NAN,
            road_dz: f64::NAN,
            hull_force: f64::NAN,
            hull_force_x: f64::NAN,
            hull_moment: f64::NAN,
            ..Evaluation::default()
        };
        let ev = if needs.forces || needs.energy {
            // an accepted state always evaluates; NaN rather than a plausible value otherwise
            c.evaluate_on(at.t, y, at.inputs, at.random, at.branches).unwrap_or_else(|_| unset())
        } else {
            unset()
        };
        let (aw, _) = ride.map_or((f64::NAN, f64::NAN), |r| c.ride.outputs(&r));
        let (aw2, aw4, ap2) = ride.map_or((f64::NAN, f64::NAN, f64::NAN), |r| (r.aw2, r.aw4, r.ap2));
        let elapsed = at.t - at.start_time;
        let mean = |integral: f64| if elapsed > 0.0 { integral / elapsed } else { 0.0 };
        let s = &c.statics;
        let (theta, omega, travel, wheel_z, rate) = match c.modes.model {
            Model::TrailingArm => {
                let travel = c.wheel_travel(y[Q]);
                let rate = if needs.rate { c.wheel_load_at(y[Q]).map_or(f64::NAN, |p| p.rate) } else { f64::NAN };
                (y[Q], y[QD], travel, y[Z] + travel, rate)
            }
            Model::EquivalentVertical => (s.arm_angle, 0.0, y[Q] - y[Z], y[Q], c.equivalent.stiffness),
        };
        let slopes = if needs.forces { c.load_slopes(y) } else { [f64::NAN; 3] };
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
            hull_force0: ev.hull_force - slopes[0] * ev.zdd,
            hull_force_x0: ev.hull_force_x - slopes[1] * ev.zdd,
            hull_moment0: ev.hull_moment - slopes[2] * ev.zdd,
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
    /// (SPEC §4). With `θ̈ = (Q_θ + S·cos θ·a)/J_p`, `F_z = F_c − m_u·(g + a) + S·(cos θ·θ̈ −
    /// sin θ·θ̇²)` and `F_x = −S·(sin θ·θ̈ + cos θ·θ̇²)`: `∂F_z/∂a = −m_u + S²cos²θ/J_p`,
    /// `∂F_x/∂a = −S²·sin θ·cos θ/J_p`; the moment (strut and stop) does not depend on a.
    /// The equivalent model's spring and damper do not either. The loads are exactly affine
    /// in a, so a hull solver that knows these needs no iteration (SPEC §12, the hull FMU).
    pub fn load_slopes(&self, y: &[f64; NS]) -> [f64; 3] {
        match self.modes.model {
            Model::TrailingArm => {
                let m = &self.inertia;
                let (sin, cos) = math::sin_cos(y[Q]);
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

/// True when a breakpoint comes before `t_end` by more than rounding: the integrator lands
/// on it first. A breakpoint within rounding of `t_end` merges with it (otherwise the step
/// after it would be a few ulps long).
fn lands_before(breakpoint: f64, t_end: f64) -> bool {
    breakpoint < t_end - 64.0 * f64::EPSILON * t_end.abs().max(1.0)
}

/// The system the integrator sees: configuration plus the current inputs.
struct System<'a> {
    config: &'a Config,
    inputs: &'a Inputs,
    random: Option<&'a RandomRoad>,
}

impl OdeSystem<NS> for System<'_> {
    type Error = Breakdown;
    #[inline]
    fn derivative(&self, t: f64, y: &[f64; NS], dy: &mut [f64; NS]) -> Result<(), Breakdown> {
        let ev = self.config.evaluate(t, y, self.inputs, self.random)?;
        dy[Z] = y[ZD];
        dy[Q] = y[QD];
        dy[ZD] = ev.zdd;
        dy[QD] = ev.qdd;
        dy[E_DISS] = ev.dissipation;
        dy[W_EXT] = ev.external_power;
        Ok(())
    }
}

/// A running station: configuration, inputs, time, state and integrator.
#[derive(Clone, Debug, PartialEq)]
pub struct Station {
    pub config: Config,
    pub inputs: Inputs,
    pub(crate) start_time: f64,
    /// communication time: the outputs are those of this instant
    pub(crate) time: f64,
    /// time of the integrator's state `y`: equal to `time`, or ahead of it in dense mode
    pub(crate) t_int: f64,
    pub(crate) y: [f64; NS],
    pub(crate) solver: Dopri5<NS>,
    pub(crate) fixed_step: Option<f64>,
    pub(crate) evaluations: u64,
    /// the tabulated random road (profile random only)
    /// boxed: its 12 KB of harmonics would otherwise make every move of a station a 14 KB copy
    pub(crate) random: Option<Box<RandomRoad>>,
    /// the ride filters over the last step of the integrator
    pub(crate) ride: RideTrack,
    /// the energy audit's value at the start, `E_mech + E_diss − W_ext` (J)
    pub(crate) audit0: f64,
    /// the largest `energy.dissipated` reported so far (J): the output never decreases
    /// although the integrator's estimate of it may dip by a rounding of its local error
    pub(crate) dissipated: f64,
}

/// Nominal magnitudes of the states, for the absolute tolerances.
fn nominal() -> [f64; NS] {
    let mut n = [1.0; NS];
    n[Z] = 0.01;
    n[ZD] = 0.1;
    n[Q] = 0.01;
    n[QD] = 0.1;
    n[E_DISS] = 100.0;
    n[W_EXT] = 100.0;
    n
}

/// The energy audit of RK4 flags divergence when its residual exceeds this fraction of the
/// energy exchanged (`Station::exchanged`). A stable RK4 step keeps the residual below
/// 10⁻³ of it even through stop impacts and lift-off (measured: tests/hardening.rs); a
/// diverging mode grows it without bound within a few periods.
pub const DRIFT_LIMIT: f64 = 0.05;

impl Station {
    /// Build a station at its static equilibrium (SPEC §5) at `start_time`, with the road
    /// and hull inputs as given, and the relative tolerance of the adaptive solver.
    pub fn new(params: &Params, inputs: Inputs, start_time: f64, tolerance: Option<f64>) -> Result<Station, Refusal> {
        let mut refused = vec![];
        let named = [("road.zIn", inputs.road.z), ("road.dzIn", inputs.road.dz), ("hull.zIn", inputs.hull.z), ("hull.vIn", inputs.hull.v), ("hull.aIn", inputs.hull.a)];
        for (name, x) in named {
            if !x.is_finite() {
                refused.push(ParamError::input(name, x, "an input must be a finite number"));
            }
        }
        if let Some(d) = inputs.road.derivative.filter(|d| !d.is_finite()) {
            refused.push(ParamError::input("road.zIn", d, "its derivative (fmi2SetRealInputDerivatives) must be a finite number"));
        }
        let (lo, hi) = super::params::REL_TOL_RANGE;
        if let Some(t) = tolerance.filter(|t| !(lo..=hi).contains(t)) {
            refused.push(refuse("tolerance", t, format!("the fmi2SetupExperiment tolerance must lie in [{}, {}]", G(lo), G(hi))));
        }
        let config = match Config::new(params) {
            Ok(c) if refused.is_empty() => c,
            Ok(_) => return Err(Refusal(refused)),
            Err(Refusal(mut more)) => {
                more.extend(refused);
                return Err(Refusal(more));
            }
        };
        let rtol = tolerance.unwrap_or(params.solver_rel_tol);
        let mut atol = nominal();
        for a in atol.iter_mut() {
            *a *= rtol;
        }
        let h_max = config.road.segment(start_time).0;
        let mut y = [0.0; NS];
        let random = (config.modes.road == RoadProfile::Random).then(|| Box::new(RandomRoad::for_params(params)));
        let (zr0, _) = config.road.at(start_time, &inputs.road, random.as_deref());
        let p = &config.params;
        if config.modes.coupling == Coupling::HullDriven {
            y[Z] = inputs.hull.z;
            y[ZD] = inputs.hull.v;
        } else {
            y[Z] = zr0 + p.init_hull_offset;
            y[ZD] = p.init_hull_velocity;
        }
        match config.modes.model {
            Model::TrailingArm => y[Q] = config.statics.arm_angle,
            Model::EquivalentVertical => {
                // the station moves as a rigid body with the hull's offset and velocity
                y[Q] = if config.modes.coupling == Coupling::HullDriven { zr0 } else { y[Z] };
                y[QD] = if config.modes.coupling == Coupling::HullDriven { 0.0 } else { y[ZD] };
            }
        }
        let fixed_step = (config.modes.solver == SolverMethod::FixedStep).then_some(p.solver_fixed_step);
        if let Some(e) = fixed_step.and_then(|h| super::params::fixed_step_resolution(h, start_time)) {
            return Err(e.into());
        }
        let mut solver = Dopri5::new(rtol, atol, h_max);
        if config.dense() && fixed_step.is_none() {
            solver = solver.with_dense_output();
        }
        let ride = RideTrack::at_rest(start_time, RideState::REST);
        let mut station =
            Station { config, inputs, start_time, time: start_time, t_int: start_time, y, solver, fixed_step, evaluations: 0, random, ride, audit0: 0.0, dissipated: 0.0 };
        // refuse a start that is already impossible (for instance an offset through the gas)
        let ev = station.config.evaluate(start_time, &station.y, &station.inputs, station.random.as_deref()).map_err(|e| {
            let volume = match e {
                Breakdown::GasExhausted { volume } => volume,
            };
            refuse("init.hullOffset", p.init_hull_offset, format!("the initial state drives the gas volume to {} m³", G(volume)))
        })?;
        station.audit0 = station.config.mechanical_energy(&station.y, &ev);
        Ok(station)
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn start_time(&self) -> f64 {
        self.start_time
    }

    /// The state at the communication time (interpolated when the integrator is ahead).
    pub fn state(&self) -> [f64; NS] {
        if self.t_int > self.time {
            self.solver.interpolate(self.time)
        } else {
            self.y
        }
    }

    /// One state component at the communication time.
    #[inline]
    pub fn component(&self, i: usize) -> f64 {
        if self.t_int > self.time {
            self.solver.interpolate_component(self.time, i)
        } else {
            self.y[i]
        }
    }

    /// The output that state component `i` is read as: the component itself, except the
    /// dissipated energy, which never decreases (`dissipated`).
    #[inline]
    pub fn output_component(&self, i: usize) -> f64 {
        let x = self.component(i);
        if i == E_DISS {
            x.max(self.dissipated)
        } else {
            x
        }
    }

    /// `energy.dissipated` at the communication time: never below what was reported before.
    #[inline]
    pub fn dissipated(&self) -> f64 {
        self.component(E_DISS).max(self.dissipated)
    }

    /// Replace the mechanical state (tests, linearisation checks).
    pub fn set_mechanical_state(&mut self, z: f64, q: f64, zd: f64, qd: f64) {
        self.y = self.state();
        self.ride = RideTrack::at_rest(self.time, self.ride_state());
        self.t_int = self.time;
        self.y[Z] = z;
        self.y[Q] = q;
        self.y[ZD] = zd;
        self.y[QD] = qd;
        self.solver.invalidate();
    }

    /// Counters of the adaptive solver, and RK4 evaluations.
    pub fn work(&self) -> (crate::solver::StepStats, u64) {
        (self.solver.stats, self.evaluations)
    }

    /// New inputs at the current communication point. In hullDriven this restarts the
    /// constant-acceleration extrapolation from `hull.zIn`, `hull.vIn`; without new inputs
    /// the extrapolation simply continues over the next step.
    pub fn set_inputs(&mut self, inputs: Inputs) {
        // RK4's energy audit judges the integration only: the energy that new inputs move
        // at the communication point (a road height that jumps, a hull reset) is the
        // importer's, and rebases the audit
        let audit_before = if self.fixed_step.is_some() { self.audit_energy() } else { None };
        self.apply_inputs(inputs);
        if let (Some(before), Some(after)) = (audit_before, audit_before.and_then(|_| self.audit_energy())) {
            self.audit0 += after - before;
        }
    }

    /// Mechanical energy at the current state and inputs (RK4 mode: y is at `time`).
    fn audit_energy(&self) -> Option<f64> {
        let ev = self.config.evaluate(self.time, &self.y, &self.inputs, self.random.as_deref()).ok()?;
        Some(self.config.mechanical_energy(&self.y, &ev))
    }

    fn apply_inputs(&mut self, inputs: Inputs) {
        if inputs != self.inputs {
            self.inputs = inputs;
            self.solver.invalidate();
        }
        if self.config.modes.coupling == Coupling::HullDriven && (self.y[Z] != inputs.hull.z || self.y[ZD] != inputs.hull.v) {
            self.y[Z] = inputs.hull.z;
            self.y[ZD] = inputs.hull.v;
            self.solver.invalidate();
        }
    }

    /// The ride filters at the communication time.
    pub fn ride_state(&self) -> RideState {
        self.ride.at(&self.config.ride, self.time)
    }

    /// True when the state at the communication time is one the model can evaluate: for
    /// the trailing arm, a gas volume > 0 with a finite pressure. An accepted step always
    /// ends in such a state; the continuous extension between two steps may not (a loose
    /// tolerance through an impact), and `advance` then integrates to the communication
    /// point exactly instead. Inside the stops' travel the gas is known to be valid
    /// (`Config::new` refuses a gas volume that reaches 0 there), so only an arm beyond a
    /// stop costs a gas evaluation. The other components need no check: the continuous
    /// extension is a polynomial with coefficients from finite accepted steps.
    #[inline]
    pub fn valid_now(&self) -> bool {
        let q = self.component(Q);
        match self.config.modes.model {
            Model::TrailingArm => {
                let stops = &self.config.stops;
                (q >= stops.bump_angle && q <= stops.rebound_angle) || (q.is_finite() && self.config.gas.state(self.config.geometry.strut_length(q)).is_ok())
            }
            Model::EquivalentVertical => q.is_finite(),
        }
    }

    /// Dense mode: the adaptive integrator steps across communication points.
    #[inline]
    fn dense_mode(&self) -> bool {
        self.solver.dense_enabled && self.fixed_step.is_none()
    }

    /// Advance to exactly `t_end`. On failure the station stays at its last good time:
    /// the time before the call, or, when the work budget ran out, the time reached
    /// (`StepFailure::last_good_time` says which).
    ///
    /// The integrator lands on the road's breakpoints (the start of a profile, the end of a
    /// bump) and its step is capped by the road's shortest feature only where the road has
    /// features (`Road::segment`).
    #[inline]
    pub fn advance(&mut self, t_end: f64) -> Result<(), StepFailure> {
        if self.advance_within_step(t_end) {
            return Ok(());
        }
        if let Some(fail) = self.too_much_work(t_end) {
            return Err(fail);
        }
        let mut budget = STEP_BUDGET;
        if self.dense_mode() { self.advance_dense(t_end, &mut budget) } else { self.advance_landing(t_end, &mut budget) }?;
        self.dissipated = self.dissipated();
        Ok(())
    }

    /// Move the communication time to `t_end` when that needs no integration (dense mode,
    /// `t_end` inside the last step, and the state there valid); false otherwise, nothing
    /// changed.
    #[inline]
    pub fn advance_within_step(&mut self, t_end: f64) -> bool {
        if !(self.dense_mode() && self.t_int >= t_end && t_end >= self.time) {
            return false;
        }
        let before = self.time;
        self.time = t_end;
        if !self.valid_now() {
            self.time = before;
            return false;
        }
        self.dissipated = self.dissipated();
        true
    }

    /// A step that cannot fit in the work budget, known before any work: the lower bound of
    /// the internal steps it needs (the communication step over the fixed step, or over
    /// the adaptive solver's largest step) exceeds `STEP_BUDGET`.
    fn too_much_work(&self, t_end: f64) -> Option<StepFailure> {
        let span = t_end - self.time;
        let needed = span / self.fixed_step.unwrap_or(super::road::MAX_STEP);
        (needed > STEP_BUDGET as f64).then(|| self.failure(self.time, Stop::Budget { t: self.time, needed: Some(needed) }))
    }

    /// A failure at `last_good_time`, in words that name the setting to change.
    #[cold]
    #[inline(never)]
    fn failure(&self, last_good_time: f64, reason: Stop) -> StepFailure {
        let p = &self.config.params;
        let setting = match self.fixed_step {
            Some(h) => format!("solver.fixedStep = {} s", G(h)),
            None => format!("the tolerance {} (solver.relTol, or the fmi2SetupExperiment tolerance)", G(self.solver.rtol)),
        };
        let fixed_limit = || match self.config.rk4_limits {
            Some(l) => format!(" (RK4's linearised limits: {} s at rest, {} s with a stop engaged)", G(l.resting), G(l.stops)),
            None => String::new(),
        };
        let last = format!("last successful time {} s", G(last_good_time));
        let message = match reason {
            Stop::Solver(SolverError::Rejected { t, reason: Breakdown::GasExhausted { volume } }) => {
                let hint = match self.fixed_step {
                    Some(_) => format!("or {setting} is too coarse to follow the motion{}", fixed_limit()),
                    None if self.solver.rtol > 1e-4 => format!("or {setting} is too loose to follow the impact: tighten it"),
                    None => "check road.speed and the road's heights against the unit's travel".to_string(),
                };
                format!("the HSU gas volume would reach zero near t = {} s (V = {} m³): the wheel is driven through the gas spring, {hint}; {last}", G(t), G(volume))
            }
            Stop::Solver(SolverError::StepTooSmall { t, h }) => match self.fixed_step {
                Some(_) => format!("at t = {} s the step {} s no longer advances time (the spacing of doubles there is {} s): {setting} is too small for times this large; {last}", G(t), G(h), G(super::params::ulp(t))),
                None if self.solver.rtol < 1e-9 => format!(
                    "the adaptive step fell to {} s at t = {} s without meeting {setting}: the tolerance is tighter than double precision can hold on this excitation; loosen it (1e-6 suits this model); {last}",
                    G(h),
                    G(t)
                ),
                None => format!(
                    "the adaptive step fell to {} s at t = {} s without meeting {setting}: the excitation is beyond what the model can follow ({}); {last}",
                    G(h),
                    G(t),
                    match self.config.modes.road {
                        RoadProfile::Input => format!("the road input road.zIn = {} m, road.dzIn = {} m/s", G(self.inputs.road.z), G(self.inputs.road.dz)),
                        _ => format!("road.speed = {} m/s over this profile", G(p.road_speed)),
                    }
                ),
            },
            Stop::Solver(SolverError::NonFinite { t }) => match self.fixed_step {
                Some(_) => format!("the state became non-finite at t = {} s: RK4 diverged at {setting}; reduce solver.fixedStep{}; {last}", G(t), fixed_limit()),
                None => format!("the state became non-finite at t = {} s with {setting}; {last}", G(t)),
            },
            Stop::Solver(SolverError::Budget { t }) | Stop::Budget { t, needed: None } => format!(
                "stopped at t = {} s after {} internal steps, the most one fmi2DoStep may take: with {setting} this stretch needs steps of about {} s; use shorter communication steps{}; {last}",
                G(t),
                STEP_BUDGET,
                G(self.solver.step_size()),
                if self.fixed_step.is_some() { ", or a larger solver.fixedStep" } else { ", or loosen the tolerance" }
            ),
            Stop::Budget { t, needed: Some(n) } => format!(
                "the communication step from t = {} s needs at least {} internal steps ({setting}{}), more than the {} one fmi2DoStep may take: use shorter communication steps; {last}",
                G(t),
                G(n.ceil()),
                if self.fixed_step.is_none() { format!(", at most {} s each", G(super::road::MAX_STEP)) } else { String::new() },
                STEP_BUDGET
            ),
            Stop::EnergyDrift { t, residual, exchanged } => format!(
                "RK4 is diverging at t = {} s: the energy audit is off by {} J against {} J exchanged so far; reduce solver.fixedStep (now {} s){}; {last}",
                G(t),
                G(residual),
                G(exchanged),
                G(p.solver_fixed_step),
                fixed_limit()
            ),
        };
        StepFailure { last_good_time, reason, message }
    }

    /// The energy scale the RK4 audit is judged against (J): the energy dissipated and fed
    /// in so far, plus the static contact energy M·g·δ_s, the station's own scale at rest.
    fn exchanged(&self, y: &[f64; NS]) -> f64 {
        y[E_DISS].abs() + y[W_EXT].abs() + self.config.statics.wheel_load * self.config.statics.contact_deflection
    }

    fn advance_landing(&mut self, t_end: f64, budget: &mut u64) -> Result<(), StepFailure> {
        let mut t = self.time;
        let mut y = self.y;
        let mut solver = self.solver;
        let mut evaluations = self.evaluations;
        let mut ride = self.ride;
        let filters = &self.config.ride;
        let sys = System { config: &self.config, inputs: &self.inputs, random: self.random.as_deref() };
        let result = match self.fixed_step {
            None => {
                let mut on_step = |a: &Accepted<'_, NS>| ride.push(filters, a.t, a.h, a.t_new, a.derivative_cubic(ZD));
                let mut result = Ok(());
                while t < t_end {
                    let (cap, breakpoint) = self.config.road.segment(t);
                    solver.h_max = cap;
                    let target = if lands_before(breakpoint, t_end) { breakpoint } else { t_end };
                    result = solver.advance_budgeted(&sys, &mut t, &mut y, target, &mut on_step, budget);
                    if result.is_err() {
                        break;
                    }
                }
                result
            }
            Some(h) => rk4_advance(
                &sys,
                &mut t,
                &mut y,
                t_end,
                h,
                &mut |t0, dt, t1, k1, mid, k4| {
                    // the quadratic through the stage derivatives of ż at the start, middle and end
                    let (a0, am, a1) = (k1[ZD], mid[ZD], k4[ZD]);
                    ride.push(filters, t0, dt, t1, [a0, -3.0 * a0 + 4.0 * am - a1, 2.0 * a0 - 4.0 * am + 2.0 * a1, 0.0])
                },
                budget,
            )
            .map(|n| evaluations += n),
        };
        match result {
            Ok(()) => {}
            Err(SolverError::Budget { t: reached }) => {
                // keep the progress: the state at `reached` is an accepted one
                self.time = reached;
                self.t_int = reached;
                self.y = y;
                self.solver = solver;
                self.evaluations = evaluations;
                self.ride = ride;
                self.dissipated = self.dissipated();
                return Err(self.failure(reached, Stop::Solver(SolverError::Budget { t: reached })));
            }
            Err(reason) => return Err(self.failure(self.time, Stop::Solver(reason))),
        }
        if self.fixed_step.is_some() {
            // RK4's last stage is not evaluated at its result: check the state there, and
            // that the energy audit still balances
            match self.config.evaluate(t_end, &y, &self.inputs, self.random.as_deref()) {
                Err(reason) => return Err(self.failure(self.time, Stop::Solver(SolverError::Rejected { t: t_end, reason }))),
                Ok(ev) => {
                    let residual = self.config.mechanical_energy(&y, &ev) + y[E_DISS] - y[W_EXT] - self.audit0;
                    let exchanged = self.exchanged(&y);
                    if !(residual.abs() <= DRIFT_LIMIT * exchanged) {
                        return Err(self.failure(self.time, Stop::EnergyDrift { t: t_end, residual, exchanged }));
                    }
                }
            }
        }
        self.time = t_end;
        self.t_int = t_end;
        self.y = y;
        self.solver = solver;
        self.evaluations = evaluations;
        self.ride = ride;
        Ok(())
    }

    /// Go back to the communication time with the integrator restarted there (after a
    /// failure, or when the continuous extension cannot be used).
    fn restart_at(&mut self, t0: f64, y0: [f64; NS], ride0: RideState) {
        self.solver.invalidate();
        self.y = y0;
        self.t_int = t0;
        self.time = t0;
        self.ride = RideTrack::at_rest(t0, ride0);
    }

    /// Dense mode (the model does not depend on the inputs): the integrator takes its own
    /// steps, past the communication point when it wants, and the outputs at the
    /// communication point come from its continuous extension. Where the extension at
    /// `t_end` is not a valid state, the step is redone from the communication time,
    /// landing on `t_end`.
    fn advance_dense(&mut self, t_end: f64, budget: &mut u64) -> Result<(), StepFailure> {
        // Work in place; a failure rolls back to the state at the communication time (48
        // bytes and the filters) rather than to a copy of the whole integrator.
        let (t0, stats) = (self.time, self.solver.stats);
        let before = self.state();
        // the filters at t0 are read from this copy only if the step has to be undone
        let track_before = self.ride;
        let mut t = self.t_int;
        let mut y = self.y;
        let mut loops = 0u64;
        let result = {
            let Station { config, inputs, random, solver, ride, .. } = &mut *self;
            let sys = System { config, inputs, random: random.as_deref() };
            let filters = &config.ride;
            let mut on_step = |a: &Accepted<'_, NS>| ride.push(filters, a.t, a.h, a.t_new, a.derivative_cubic(ZD));
            let mut result = Ok(());
            while t < t_end {
                loops += 1;
                if loops > STEP_BUDGET {
                    result = Err(SolverError::Budget { t });
                    break;
                }
                let (cap, breakpoint) = config.road.segment(t);
                solver.h_max = cap;
                result = if lands_before(breakpoint, t_end) {
                    solver.advance_budgeted(&sys, &mut t, &mut y, breakpoint, &mut on_step, budget)
                } else {
                    solver.advance_past(&sys, &mut t, &mut y, t_end, breakpoint.max(t_end), &mut on_step, budget)
                };
                if result.is_err() {
                    break;
                }
            }
            result
        };
        match result {
            Ok(()) => {}
            Err(SolverError::Budget { t: reached }) => {
                // keep the progress: (t, y) is the last accepted point, the filters are there
                self.time = reached;
                self.t_int = reached;
                self.y = y;
                self.dissipated = self.dissipated();
                return Err(self.failure(reached, Stop::Solver(SolverError::Budget { t: reached })));
            }
            Err(reason) => {
                // the station reads as it was at t0; only restoring an FMU state or a
                // reset continues from here (fmi2DoStep is refused after fmi2Discard)
                self.restart_at(t0, before, track_before.at(&self.config.ride, t0));
                self.solver.stats = stats;
                return Err(self.failure(t0, Stop::Solver(reason)));
            }
        }
        self.time = t_end;
        self.t_int = t;
        self.y = y;
        if !self.valid_now() {
            self.restart_at(t0, before, track_before.at(&self.config.ride, t0));
            return self.advance_landing(t_end, budget);
        }
        Ok(())
    }

    /// Check a station restored from an FMU state against its own parameters: finite
    /// times, states and integrator data, in order; the solver settings those the
    /// parameters (and `tolerance`, the fmi2SetupExperiment one) give; a state the model
    /// can evaluate. Guards against accidents (and the serialized state's checksum against
    /// corrupted bytes); a deliberately forged state that passes these is not detected.
    pub fn check_consistent(&self, tolerance: Option<f64>) -> Result<(), String> {
        let p = &self.config.params;
        let d = &self.solver;
        let r = &self.ride;
        let ride_values = |x: &RideState| x.modes.iter().flat_map(|m| [m.re, m.im]).chain([x.aw2, x.aw4, x.ap2, x.a]).chain(x.rates).collect::<Vec<f64>>();
        let finite = [self.start_time, self.time, self.t_int, self.audit0, self.dissipated, d.rtol, d.h_max, d.h, d.log2_err_prev, d.t_old, d.h_last, r.t_start, r.t_end, r.h]
            .into_iter()
            .chain(self.y)
            .chain(d.atol)
            .chain(d.k1)
            .chain(d.dense.iter().flatten().copied())
            .chain(r.input)
            .chain(ride_values(&r.start))
            .chain(ride_values(&r.end))
            .all(|x| x.is_finite());
        if !finite {
            return Err("the state holds a non-finite number".into());
        }
        if !(self.start_time <= self.time && self.time <= self.t_int) {
            return Err(format!("its times are out of order (start {}, time {}, integrator {})", G(self.start_time), G(self.time), G(self.t_int)));
        }
        let rtol = tolerance.unwrap_or(p.solver_rel_tol);
        let fixed = (self.config.modes.solver == SolverMethod::FixedStep).then_some(p.solver_fixed_step);
        let dense = self.config.dense() && fixed.is_none();
        let mut atol = nominal();
        atol.iter_mut().for_each(|a| *a *= rtol);
        if d.rtol != rtol || d.atol != atol || self.fixed_step != fixed || d.dense_enabled != dense {
            return Err("its solver settings do not match its parameters".into());
        }
        if !(self.y[E_DISS] >= -1e-9 * self.exchanged(&self.y) && self.dissipated >= 0.0) {
            return Err("its dissipated energy is negative".into());
        }
        if !self.valid_now() || self.evaluation().is_err() {
            return Err("its state is outside what the model can evaluate (gas volume not positive)".into());
        }
        Ok(())
    }

    /// The outputs of SPEC §10 at the current time and inputs.
    pub fn outputs(&self) -> Outputs {
        self.outputs_for(Needs::ALL)
    }

    /// The outputs, computing only what `needs` asks for: the state-only outputs always;
    /// the force evaluation (accelerations, strut, contact, stop, road and hull loads), the
    /// wheel rate and the mechanical energy on request. Outputs not asked for read NaN.
    pub fn outputs_for(&self, needs: Needs) -> Outputs {
        let ride = if needs.ride { Some(self.ride_state()) } else { None };
        let at = Instant { t: self.time, start_time: self.start_time, inputs: &self.inputs, random: self.random.as_deref(), branches: None };
        self.config.outputs_at(&at, &self.state(), ride, self.dissipated(), needs)
    }

    /// The full evaluation at the current point (for tests and diagnostics).
    pub fn evaluation(&self) -> Result<Evaluation, Breakdown> {
        self.config.evaluate(self.time, &self.state(), &self.inputs, self.random.as_deref())
    }
}
