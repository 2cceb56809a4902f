//! TrackedHull as a model of the FMI core (`fmu_common::model::Model`): the hull's
//! parameters, motion and the stations' loads, read and written through the variable table,
//! started, and stepped with the stations' loads held at their values of the step's start
//! ([`body::advance`](crate::body::advance), coupling.order = 1) or extrapolated linearly over the step from the
//! last two communication points ([`body::advance_linear`](crate::body::advance_linear), coupling.order = 2). Everything FMI (the state machine, the checks of every call, FMU
//! states) is the core's.

use crate::body::{advance, advance_linear, Acc, Hull, Loads, Motion, MAX_STATIONS};
use crate::variables::{self, default_hull, Accelerations, Role};
use fmu_common::model::{BaseType, Causality, Context, Fault, Initialized, Model, StepFailure, Var};
use fmu_common::state_machine::{Interface, Standard};
use fmu_common::status::Status;
use fmu_common::text::G;

/// What the hull cannot compute.
#[derive(Clone, Debug, PartialEq)]
pub enum HullError {
    /// At `t` the hull's 2 × 2 system (body.rs) has no usable solution for the stations'
    /// loads: a wiring fault (slopes that cancel the hull's mass), refused.
    Singular { t: f64, determinant: f64, mass: f64, added_mass: f64, stations: usize },
    /// At `t` the stations' loads are too large for a finite acceleration (the effective
    /// inertia is usable): the load of the largest size, by name, refused.
    LoadsTooLarge { t: f64, station: usize, load: usize, value: f64 },
    /// The step of `h` from `t` would end in a state that is not finite: the importer may
    /// retry with a shorter step.
    NotFinite { t: f64, h: f64 },
}

impl Fault for HullError {
    fn status(&self) -> Status {
        match self {
            HullError::Singular { .. } | HullError::LoadsTooLarge { .. } => Status::Error,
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
            HullError::LoadsTooLarge { t, station, load, value } => format!(
                "at t = {} s the stations' loads give the hull no finite acceleration: station{}.{} = {} {} is the largest of them; the loads must be finite and of a size whose sums over the stations are finite numbers",
                G(t),
                station + 1,
                variables::LOAD_NAMES[load].0,
                G(value),
                variables::LOAD_NAMES[load].1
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

/// The hull's own extrapolation of one load input since the importer last set it
/// (coupling.order = 2, docs/model.md §9.3): the line through the value it was set to and
/// the load `fit` seconds earlier, followed for at most [`EXTRAPOLATION_REACH`] times `fit`
/// past the time it was set and held beyond. `fit = 0`: no line (held).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Line {
    /// the load `fit` before the value was set
    pub before: f64,
    /// the interval the line was fitted on (s)
    pub fit: f64,
    /// the time from the value's setting to the last step's start (s)
    pub age: f64,
}

impl Line {
    /// The load `tau` after the last step's start, the input having been set to `x`.
    #[inline]
    fn at(&self, x: f64, tau: f64) -> f64 {
        if self.fit > 0.0 {
            x + (x - self.before) * ((self.age + tau).min(EXTRAPOLATION_REACH * self.fit) / self.fit)
        } else {
            x
        }
    }
}

/// The hull and what it carries between calls.
#[derive(Clone, Debug, PartialEq)]
pub struct TrackedHull {
    pub hull: Hull,
    pub motion: Motion,
    /// the stations' loads, the inputs, as the importer last set them
    pub loads: [Loads; MAX_STATIONS],
    /// ∫ of the stations' power on the hull (energy.stationWork)
    pub work: f64,
    /// which of the loads were set since the last step; one not set continues its line
    pub fresh: [[bool; 6]; MAX_STATIONS],
    /// each load's line since the importer last set it
    pub lines: [[Line; 6]; MAX_STATIONS],
    /// the loads the last step started from
    pub step_loads: [Loads; MAX_STATIONS],
    /// the last step's size
    pub last_step: Option<f64>,
    /// (z̈, φ̈) at the last step's start, from the loads then
    pub step_start: Option<Acc>,
}

impl TrackedHull {
    /// The stations' loads at the current time. A load set since the last step is the
    /// importer's value; one not set (no load at all, right after a step, as a master that
    /// exchanges all values at once, libcosim's, reads the outputs; or only the loads that
    /// changed, as other masters set them) continues the hull's line through its last two
    /// values ([`Line`]), so that the accelerations read then are those of the new time to
    /// second order and the step that follows starts from them (with coupling.order = 1 it
    /// then holds them over the step). Before two steps have been made the inputs are used as
    /// they are.
    pub fn loads_now(&self) -> [Loads; MAX_STATIONS] {
        let Some(h_last) = self.last_step else { return self.loads };
        let mut out = self.loads;
        for (k, o) in out.iter_mut().enumerate().take(self.hull.station_count) {
            for j in 0..6 {
                if !self.fresh[k][j] {
                    let x = variables::load_value(o, j);
                    *variables::load_field(o, j) = self.lines[k][j].at(x, h_last);
                }
            }
        }
        out
    }

    /// (z̈, φ̈) at `t` from the given loads.
    fn accelerations_with(&self, t: f64, loads: &[Loads]) -> Result<Acc, HullError> {
        self.hull.accelerations(loads).map_err(|s| {
            if s.inertia_usable {
                let n = self.hull.station_count;
                let (station, load, value) = (0..n)
                    .flat_map(|k| (0..6).map(move |j| (k, j)))
                    .map(|(k, j)| (k, j, variables::load_value(&loads[k], j)))
                    .fold((0, 0, 0.0_f64), |best, x| if x.2.abs() > best.2.abs() || x.2.is_nan() && !best.2.is_nan() { x } else { best });
                return HullError::LoadsTooLarge { t, station, load, value };
            }
            HullError::Singular {
                t,
                determinant: s.determinant,
                mass: self.hull.mass,
                added_mass: loads.iter().take(self.hull.station_count).map(|l| -l.force_slope).sum(),
                stations: self.hull.station_count,
            }
        })
    }

    /// Every quantity the outputs are made of is finite.
    fn finite(&self) -> bool {
        let m = &self.motion;
        [m.z, m.v, m.pitch, m.pitch_rate, self.work, self.hull.energy(m)].iter().all(|x| x.is_finite())
    }
}

impl Model for TrackedHull {
    const TIME_VR3: Option<u32> = Some(variables::TIME_VR);
    const INTERPOLATES_INPUTS: bool = variables::INTERPOLATES_INPUTS;
    const NZ: usize = variables::NZ;
    const NAME: &'static str = "TrackedHull";
    const INSTANCE_MAGIC: u64 = 0x5472_6b48_756c_6c49; // "TrkHullI"
    const STATE_MAGIC: u64 = 0x5472_6b48_756c_6c53; // "TrkHullS"
    const FORMAT_MAGIC: &'static [u8; 8] = b"TrkHull2";
    /// 2: the FMI core's frame (length, GUID, checksum) around the hull's own fields;
    /// 3: coupling.order, the accelerations of the last step's start; 4: each load's line
    /// since it was last set; 5: the roll (its parameters, its motion and accelerations)
    const FORMAT_VERSION: u32 = 5;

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
            fresh: [[false; 6]; MAX_STATIONS],
            lines: [[Line::default(); 6]; MAX_STATIONS],
            step_loads: [Loads::default(); MAX_STATIONS],
            last_step: None,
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
        Some(Var { base: if role.is_integer() { BaseType::Integer } else { BaseType::Real }, causality, range: variables::range_of(vr), enumeration: false })
    }

    #[cold]
    fn name(vr: u32) -> String {
        variables::variable(vr).map(|v| v.name).unwrap_or_default()
    }

    fn value_references() -> impl Iterator<Item = u32> {
        variables::all()
    }

    fn get_real(&mut self, ctx: &Context, vrs: &[u32], values: &mut [f64]) -> Result<(), HullError> {
        let t = ctx.time;
        let mut acc = None;
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            let role = variables::role_of(vr).expect("checked by the instance");
            *value = match role {
                Role::Load(k, j) => variables::load_value(&self.loads[k], j),
                Role::Output(vr) if variables::output_of(vr).is_some_and(|(acc, _)| acc == Accelerations::StepStart) => {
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
                        (0.0, 0.0, 0.0)
                    };
                    variables::output(&self.hull, &self.motion, a, self.work, role)
                }
                role => variables::get_parameter(&self.hull, role),
            };
        }
        Ok(())
    }

    fn set_real(&mut self, _: &Context, vrs: &[u32], values: &[f64]) {
        for (&vr, &x) in vrs.iter().zip(values) {
            match variables::role_of(vr).expect("checked by the instance") {
                Role::Load(k, j) => {
                    *variables::load_field(&mut self.loads[k], j) = x;
                    self.fresh[k][j] = true;
                }
                role => variables::set_parameter(&mut self.hull, role, x),
            }
        }
    }

    fn get_integer(&mut self, _: &Context, vrs: &[u32], values: &mut [i32]) -> Result<(), HullError> {
        // the Integers are stationCount, coupling.order and tracks.leftStations (checked by the
        // instance)
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            *value = match variables::role_of(vr) {
                Some(Role::CouplingOrder) => self.hull.coupling_order as i32,
                Some(Role::LeftStations) => self.hull.left_stations as i32,
                _ => self.hull.station_count as i32,
            };
        }
        Ok(())
    }

    fn set_integer(&mut self, _: &Context, vrs: &[u32], values: &[i32]) {
        for (&vr, &n) in vrs.iter().zip(values) {
            match variables::role_of(vr) {
                Some(Role::CouplingOrder) => self.hull.coupling_order = n as usize,
                Some(Role::LeftStations) => self.hull.left_stations = n as usize,
                _ => self.hull.station_count = n as usize,
            }
        }
    }

    /// The hull starts at rest in its datum position; the accelerations are checked once, so
    /// that a hull the stations cannot carry is refused here rather than at the first step.
    fn initialize(&mut self, ctx: &Context) -> Result<Initialized, HullError> {
        let t = ctx.start_time;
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
        let start = self.loads_now();
        let acc = self.accelerations_with(from, &start).map_err(fail)?;
        let mut next = self.clone();
        match (self.hull.coupling_order, self.last_step) {
            (2, Some(h_last)) => {
                // along the line for at most EXTRAPOLATION_REACH last steps, held beyond
                let span = h.min(EXTRAPOLATION_REACH * h_last);
                let mut end = extrapolate(&start, &self.step_loads, span / h_last);
                // a load not set since the last step follows its own line (its reach)
                for (k, e) in end.iter_mut().enumerate().take(self.hull.station_count) {
                    for j in 0..6 {
                        if !self.fresh[k][j] {
                            *variables::load_field(e, j) = self.lines[k][j].at(variables::load_value(&self.loads[k], j), h_last + span);
                        }
                    }
                }
                let acc_end = self.accelerations_with(from + span, &end).map_err(fail)?;
                next.work += advance_linear(&next.hull, &mut next.motion, (acc, &start), (acc_end, &end), span);
                if span < h {
                    next.work += advance(&next.hull, &mut next.motion, acc_end, &end, h - span);
                }
            }
            _ => next.work += advance(&next.hull, &mut next.motion, acc, &start, h),
        }
        if !next.finite() {
            return Err(fail(HullError::NotFinite { t: from, h }));
        }
        for k in 0..MAX_STATIONS {
            for j in 0..6 {
                let line = &mut next.lines[k][j];
                match (self.fresh[k][j], self.last_step) {
                    // set at this step's start: a new line, through the last step's start
                    (true, Some(h_last)) => *line = Line { before: variables::load_value(&self.step_loads[k], j), fit: h_last, age: 0.0 },
                    (true, None) => *line = Line::default(),
                    (false, Some(h_last)) => line.age += h_last,
                    (false, None) => {}
                }
            }
        }
        next.fresh = [[false; 6]; MAX_STATIONS];
        next.step_loads = start;
        next.last_step = Some(h);
        next.step_start = Some(acc);
        *self = next;
        Ok(())
    }

    /// Besides the ranges of the parameters and inputs (the instance checks those): a finite
    /// motion and work, finite loads of the past steps and positive step sizes.
    fn check(&self, _: &Context) -> Result<(), String> {
        let positive = |h: f64| h.is_finite() && h > 0.0;
        let finite_loads = |l: &[Loads; MAX_STATIONS]| l.iter().all(|l| (0..6).all(|j| variables::load_value(l, j).is_finite()));
        if !self.finite() || !self.step_start.is_none_or(|(a, b, c)| a.is_finite() && b.is_finite() && c.is_finite()) {
            return Err("its hull motion, work or accelerations are not finite numbers".into());
        }
        let lines_ok = self.lines.iter().flatten().all(|l| l.before.is_finite() && l.fit.is_finite() && l.fit >= 0.0 && l.age.is_finite() && l.age >= 0.0);
        if !finite_loads(&self.step_loads) || !lines_ok || !self.last_step.is_none_or(positive) {
            return Err("its record of the last steps' loads holds a value that is not finite or a step size that is not > 0".into());
        }
        Ok(())
    }
}

fmu_common::persist_fields!(Line { before, fit, age });
fmu_common::persist_fields!(TrackedHull { hull, motion, loads, work, fresh, lines, step_loads, last_step, step_start });
