//! TrackedHull as a model of the FMI core (`fmu_common::model::Model`): the hull's
//! parameters, motion and the stations' loads, read and written through the variable table,
//! started, and stepped with the stations' loads held at their values of the step's start
//! ([`body::advance`](crate::body::advance), coupling.order = 1) or extrapolated linearly over the step from the
//! last two communication points ([`body::advance_linear`](crate::body::advance_linear), coupling.order = 2). Everything FMI (the state machine, the checks of every call, FMU
//! states) is the core's.

use crate::body::{advance, advance_linear, Hull, Loads, Motion, MAX_STATIONS};
use crate::variables::{self, default_hull, HullOutput, Role};
use fmu_common::model::{BaseType, Causality, Fault, Initialized, Model, StepFailure, Var};
use fmu_common::state_machine::{Interface, Standard, State};
use fmu_common::status::Status;
use fmu_common::text::G;

/// What the hull cannot compute.
#[derive(Clone, Debug, PartialEq)]
pub enum HullError {
    /// At `t` the hull's 2 × 2 system (body.rs) has no usable solution for the stations'
    /// loads: a wiring fault (slopes that cancel the hull's mass), refused.
    Singular { t: f64, determinant: f64, mass: f64, added_mass: f64, stations: usize },
    /// The step of `h` from `t` would end in a state that is not finite: the importer may
    /// retry with a shorter step.
    NotFinite { t: f64, h: f64 },
}

impl Fault for HullError {
    fn status(&self) -> Status {
        match self {
            HullError::Singular { .. } => Status::Error,
            HullError::NotFinite { .. } => Status::Discard,
        }
    }

    fn describe(&self, _: Standard) -> String {
        match *self {
            HullError::Singular { t, determinant, mass, added_mass, stations } => format!(
                "at t = {} s the hull's equations have no solution: the determinant of the effective inertia is {} (hull.mass = {} kg, the stations add {} kg through their forceSlope inputs); check the connections of station1 … station{stations}",
                G(t),
                G(determinant),
                G(mass),
                G(added_mass)
            ),
            HullError::NotFinite { t, h } => format!(
                "a step of {} s from t = {} s would take the hull to a state that is not a finite number; the step is refused and the state is unchanged at t = {} s: use shorter communication steps",
                G(h),
                G(t),
                G(t)
            ),
        }
    }
}

/// How many of the last step's lengths the line through the last two steps' loads is followed
/// past the last (docs/model.md §9.3), beyond which the loads are held: the reach the stations
/// give their extrapolation of `hull.aIn` (`tracked_station::physics::equations::EXTRAPOLATION_REACH`),
/// so that a long step after a very short one is not handed the short step's slope.
pub const EXTRAPOLATION_REACH: f64 = 2.0;

/// The loads `r` steps past `now` on the line through `before` (one step earlier) and `now`:
/// `now + (now − before)·r`, every one of the six.
fn extrapolate(now: &[Loads; MAX_STATIONS], before: &[Loads; MAX_STATIONS], r: f64) -> [Loads; MAX_STATIONS] {
    let mut out = *now;
    for (o, b) in out.iter_mut().zip(before) {
        for j in 0..6 {
            let x = variables::load_value(o, j);
            *variables::load_field(o, j) = x + (x - variables::load_value(b, j)) * r;
        }
    }
    out
}

/// The hull and what it carries between calls.
#[derive(Clone, Debug, PartialEq)]
pub struct TrackedHull {
    pub hull: Hull,
    pub motion: Motion,
    /// the stations' loads, the inputs
    pub loads: [Loads; MAX_STATIONS],
    /// ∫ of the stations' power on the hull (energy.stationWork)
    pub work: f64,
    /// the loads of the step before the last, and that step's size; the last step's loads
    /// are `loads` until an input is set (see [`TrackedHull::loads_now`])
    pub before: Option<([Loads; MAX_STATIONS], f64)>,
    /// the loads the last step used
    pub step_loads: [Loads; MAX_STATIONS],
    /// the last step's size
    pub last_step: Option<f64>,
    /// an input was set since the last step
    pub inputs_fresh: bool,
    /// (z̈, φ̈) at the last step's start, from the loads set then
    pub step_start: Option<(f64, f64)>,
}

impl TrackedHull {
    /// The stations' loads at the current time: the inputs, once any has been set since the
    /// last step. Right after a step, before the importer has set the loads of the new time
    /// (as a master that exchanges all values at once, libcosim's, reads the outputs), they
    /// are extrapolated linearly from the last two steps' loads, so that the accelerations
    /// read then are those of the new time to second order rather than those of the step's
    /// start. Before two steps have been made the inputs are used as they are.
    pub fn loads_now(&self) -> [Loads; MAX_STATIONS] {
        match (self.inputs_fresh, &self.before, self.last_step) {
            (false, Some((before, h_before)), Some(h_last)) => extrapolate(&self.loads, before, (h_last / h_before).min(EXTRAPOLATION_REACH)),
            _ => self.loads,
        }
    }

    /// (z̈, φ̈) at `t` from the given loads.
    fn accelerations_with(&self, t: f64, loads: &[Loads]) -> Result<(f64, f64), HullError> {
        self.hull.accelerations(loads).map_err(|s| HullError::Singular {
            t,
            determinant: s.determinant,
            mass: self.hull.mass,
            added_mass: loads.iter().take(self.hull.station_count).map(|l| -l.force_slope).sum(),
            stations: self.hull.station_count,
        })
    }

    /// Every quantity the outputs are made of is finite.
    fn finite(&self) -> bool {
        let m = &self.motion;
        [m.z, m.v, m.pitch, m.pitch_rate, self.work, self.hull.energy(m)].iter().all(|x| x.is_finite())
    }
}

impl Model for TrackedHull {
    const NAME: &'static str = "TrackedHull";
    const INSTANCE_MAGIC: u64 = 0x5472_6b48_756c_6c49; // "TrkHullI"
    const STATE_MAGIC: u64 = 0x5472_6b48_756c_6c53; // "TrkHullS"
    const FORMAT_MAGIC: &'static [u8; 8] = b"TrkHull2";
    /// 2: the FMI core's frame (length, GUID, checksum) around the hull's own fields;
    /// 3: coupling.order, the accelerations of the last step's start
    const FORMAT_VERSION: u32 = 3;

    type Error = HullError;

    fn guid() -> &'static str {
        crate::model_description::guid()
    }

    fn interfaces() -> &'static [Interface] {
        &[Interface::CoSimulation]
    }

    fn new() -> Self {
        TrackedHull {
            hull: default_hull(),
            motion: Motion::default(),
            loads: [Loads::default(); MAX_STATIONS],
            work: 0.0,
            before: None,
            step_loads: [Loads::default(); MAX_STATIONS],
            last_step: None,
            inputs_fresh: false,
            step_start: None,
        }
    }

    fn variable(vr: u32) -> Option<Var> {
        let role = variables::role_of(vr)?;
        let causality = match role.causality() {
            "output" => Causality::Output,
            "input" => Causality::Input,
            _ => Causality::Parameter,
        };
        Some(Var { base: if role.is_integer() { BaseType::Integer } else { BaseType::Real }, causality, range: variables::range_of(role) })
    }

    #[cold]
    fn name(vr: u32) -> String {
        variables::variable(vr).map(|v| v.name).unwrap_or_default()
    }

    fn value_references() -> impl Iterator<Item = u32> {
        variables::all()
    }

    fn get_real(&mut self, t: f64, vrs: &[u32], values: &mut [f64]) -> Result<(), HullError> {
        let mut acc = None;
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            let role = variables::role_of(vr).expect("checked by the instance");
            *value = match role {
                Role::Load(k, j) => variables::load_value(&self.loads[k], j),
                Role::Output(HullOutput::AStepStart | HullOutput::PitchAccStepStart | HullOutput::DriverAStepStart) => {
                    let a = match self.step_start {
                        Some(a) => a,
                        None => self.accelerations_with(t, &self.loads)?,
                    };
                    variables::output(&self.hull, &self.motion, a, self.work, role)
                }
                Role::Output(_) | Role::PivotMotion(..) => {
                    let a = if role.feeds_through() {
                        match acc {
                            Some(a) => a,
                            None => *acc.insert(self.accelerations_with(t, &self.loads_now())?),
                        }
                    } else {
                        (0.0, 0.0)
                    };
                    variables::output(&self.hull, &self.motion, a, self.work, role)
                }
                role => variables::get_parameter(&self.hull, role),
            };
        }
        Ok(())
    }

    fn set_real(&mut self, _t: f64, vrs: &[u32], values: &[f64]) {
        for (&vr, &x) in vrs.iter().zip(values) {
            match variables::role_of(vr).expect("checked by the instance") {
                Role::Load(k, j) => {
                    *variables::load_field(&mut self.loads[k], j) = x;
                    self.inputs_fresh = true;
                }
                role => variables::set_parameter(&mut self.hull, role, x),
            }
        }
    }

    fn get_integer(&mut self, _t: f64, vrs: &[u32], values: &mut [i32]) -> Result<(), HullError> {
        // the Integers are stationCount and coupling.order (checked by the instance)
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            *value = match variables::role_of(vr) {
                Some(Role::CouplingOrder) => self.hull.coupling_order as i32,
                _ => self.hull.station_count as i32,
            };
        }
        Ok(())
    }

    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) {
        for (&vr, &n) in vrs.iter().zip(values) {
            match variables::role_of(vr) {
                Some(Role::CouplingOrder) => self.hull.coupling_order = n as usize,
                _ => self.hull.station_count = n as usize,
            }
        }
    }

    /// The hull starts at rest in its datum position; the accelerations are checked once, so
    /// that a hull the stations cannot carry is refused here rather than at the first step.
    fn initialize(&mut self, t: f64, _tolerance: Option<f64>) -> Result<Initialized, HullError> {
        self.accelerations_with(t, &self.loads_now())?;
        let h = &self.hull;
        Ok(Initialized { summary: format!("initialised: {} stations, hull mass {} kg, pitch inertia {} kg.m2", h.station_count, G(h.mass), G(h.pitch_inertia)), warnings: vec![] })
    }

    /// One step, all or nothing: a step that fails leaves the hull as it was. With
    /// coupling.order = 1 the accelerations of the loads at its start are held
    /// (`body::advance`); with 2, once a step has been made, the loads are extrapolated to its
    /// end on the line through the last step's loads and these (`body::advance_linear`), so
    /// that the accelerations the hull reports right after the step are the step's own end;
    /// a step longer than [`EXTRAPOLATION_REACH`] last steps follows the line that far and
    /// holds the loads over the rest (`body::advance`).
    fn step(&mut self, from: f64, _to: f64, h: f64) -> Result<(), StepFailure<HullError>> {
        let fail = |error| StepFailure { error, last_good_time: from };
        let acc = self.accelerations_with(from, &self.loads).map_err(fail)?;
        let mut next = self.clone();
        match (self.hull.coupling_order, self.last_step) {
            (2, Some(h_last)) => {
                // along the line for at most EXTRAPOLATION_REACH last steps, held beyond
                let span = h.min(EXTRAPOLATION_REACH * h_last);
                let end = extrapolate(&self.loads, &self.step_loads, span / h_last);
                let acc_end = self.accelerations_with(from + span, &end).map_err(fail)?;
                next.work += advance_linear(&next.hull, &mut next.motion, (acc, &self.loads), (acc_end, &end), span);
                if span < h {
                    next.work += advance(&next.hull, &mut next.motion, acc_end, &end, h - span);
                }
            }
            _ => next.work += advance(&next.hull, &mut next.motion, acc, &next.loads, h),
        }
        if !next.finite() {
            return Err(fail(HullError::NotFinite { t: from, h }));
        }
        next.before = next.last_step.map(|h_before| (next.step_loads, h_before));
        next.step_loads = next.loads;
        next.last_step = Some(h);
        next.inputs_fresh = false;
        next.step_start = Some(acc);
        *self = next;
        Ok(())
    }

    /// Besides the ranges of the parameters and inputs (the instance checks those): a finite
    /// motion and work, finite loads of the past steps and positive step sizes.
    fn check(&self, _state: State, _time: f64) -> Result<(), String> {
        let positive = |h: f64| h.is_finite() && h > 0.0;
        let finite_loads = |l: &[Loads; MAX_STATIONS]| l.iter().all(|l| (0..6).all(|j| variables::load_value(l, j).is_finite()));
        if !self.finite() || !self.step_start.is_none_or(|(a, b)| a.is_finite() && b.is_finite()) {
            return Err("its hull motion, work or accelerations are not finite numbers".into());
        }
        if !finite_loads(&self.step_loads) || !self.before.as_ref().is_none_or(|(l, h)| finite_loads(l) && positive(*h)) || !self.last_step.is_none_or(positive) {
            return Err("its record of the last steps' loads holds a value that is not finite or a step size that is not > 0".into());
        }
        Ok(())
    }
}

fmu_common::persist_fields!(TrackedHull { hull, motion, loads, work, before, step_loads, last_step, inputs_fresh, step_start });
