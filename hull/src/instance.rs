//! One TrackedHull instance in safe Rust: the FMI semantics of every call, the state
//! machine checked in `fmu_common::status::run`. The C ABI (`ffi`) only converts pointers.

use crate::body::{advance, Hull, Loads, Motion, MAX_STATIONS};
use crate::variables::{self, default_hull, Role};
use fmu_common::state_machine::{Function, Interface, State};
use fmu_common::status::{error, error_with, step_status, Categories, Failure, LogSink, Machine, Status, StatusKind};
use fmu_common::text::G;

/// Relative tolerance on the communication point (s per s of time).
const TIME_TOLERANCE: f64 = 1e-9;

/// Everything an FMU state holds: the whole instance but its name and logger.
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    pub state: State,
    pub hull: Hull,
    pub motion: Motion,
    pub loads: [Loads; MAX_STATIONS],
    /// ∫ of the stations' power on the hull (energy.stationWork)
    pub work: f64,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub last_successful_time: f64,
    /// the loads of the step before the last, and that step's size; the last step's loads
    /// are `loads` until an input is set (see [`Instance::loads_now`])
    pub before: Option<([Loads; MAX_STATIONS], f64)>,
    /// the loads the last step used
    pub step_loads: [Loads; MAX_STATIONS],
    /// the last step's size
    pub last_step: Option<f64>,
    /// an input was set since the last step
    pub inputs_fresh: bool,
}

impl Snapshot {
    pub fn fresh() -> Self {
        Snapshot {
            state: State::Instantiated,
            hull: default_hull(),
            motion: Motion::default(),
            loads: [Loads::default(); MAX_STATIONS],
            work: 0.0,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            before: None,
            step_loads: [Loads::default(); MAX_STATIONS],
            last_step: None,
            inputs_fresh: false,
        }
    }
}

pub struct Instance {
    pub name: String,
    categories: Categories,
    sink: Option<LogSink>,
    pub core: Snapshot,
}

impl Machine for Instance {
    fn state(&self) -> State {
        self.core.state
    }
    fn set_state(&mut self, state: State) {
        self.core.state = state;
    }
    fn interface(&self) -> Interface {
        Interface::CoSimulation
    }
    fn log(&self, status: Status, message: &str) {
        Instance::log(self, status, message)
    }
}

/// The role of a value reference (no allocation), or the refusal naming it.
fn role(vr: u32, call: &str) -> Result<Role, Failure> {
    variables::role_of(vr).ok_or_else(|| error_with(|| format!("{call}: value reference {vr} is not a variable of TrackedHull")))
}

/// A variable's name, for messages (the cold path).
#[cold]
fn name(vr: u32) -> String {
    variables::variable(vr).map(|v| v.name).unwrap_or_default()
}

impl Instance {
    pub fn new(name: String, logging_on: bool, sink: Option<LogSink>) -> Self {
        Instance { name, categories: Categories::new(logging_on), sink, core: Snapshot::fresh() }
    }

    pub fn log(&self, status: Status, message: &str) {
        if let (Some(category), Some(sink)) = (self.categories.enabled(status), &self.sink) {
            sink(status, category, message);
        }
    }

    pub fn run<T>(&mut self, f: Function, body: impl FnOnce(&mut Self) -> Result<T, Failure>) -> Result<T, Status> {
        fmu_common::status::run(self, f, body)
    }

    pub fn poison(&mut self, what: &str) {
        self.core.state = State::Fatal;
        self.log(Status::Fatal, what);
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), Failure> {
        self.categories.set(on, categories)
    }

    // ---- life cycle ------------------------------------------------------------------

    /// The tolerance is not used: the hull's step is exact for the loads it is given.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), Failure> {
        if !start.is_finite() {
            return Err(error(format!("startTime = {} is refused: it must be a finite number", G(start))));
        }
        if let Some(s) = stop {
            if !(s.is_finite() && s >= start) {
                return Err(error(format!("stopTime = {} is refused: it must be finite and >= startTime = {}", G(s), G(start))));
            }
        }
        self.core.start_time = start;
        self.core.time = start;
        self.core.last_successful_time = start;
        self.core.stop_time = stop;
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), Failure> {
        self.core.state = State::InitializationMode;
        Ok(())
    }

    /// The hull starts at rest in its datum position; the accelerations are checked once, so
    /// that a hull the stations cannot carry is refused here rather than at the first step.
    pub fn exit_initialization_mode(&mut self) -> Result<(), Failure> {
        self.accelerations()?;
        self.core.state = State::StepComplete;
        self.log(
            Status::Ok,
            &format!("initialised: {} stations, hull mass {} kg, pitch inertia {} kg.m2", self.core.hull.station_count, G(self.core.hull.mass), G(self.core.hull.pitch_inertia)),
        );
        Ok(())
    }

    pub fn terminate(&mut self) -> Result<(), Failure> {
        self.core.state = State::Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> Result<(), Failure> {
        self.core = Snapshot::fresh();
        self.log(Status::Ok, "reset to the instantiated state with default values");
        Ok(())
    }

    /// The stations' loads at the current time: the inputs, once any has been set since the
    /// last step. Right after a step, before the importer has set the loads of the new time
    /// (as a master that exchanges all values at once, libcosim's, reads the outputs), they
    /// are extrapolated linearly from the last two steps' loads, so that the accelerations
    /// read then are those of the new time to second order rather than those of the step's
    /// start. Before two steps have been made the inputs are used as they are.
    pub fn loads_now(&self) -> [Loads; MAX_STATIONS] {
        let c = &self.core;
        match (c.inputs_fresh, &c.before, c.last_step) {
            (false, Some((before, h_before)), Some(h_last)) => {
                let r = h_last / h_before;
                let mut out = c.loads;
                for (o, b) in out.iter_mut().zip(before) {
                    for j in 0..6 {
                        let now = variables::load_value(o, j);
                        *variables::load_field(o, j) = now + (now - variables::load_value(b, j)) * r;
                    }
                }
                out
            }
            _ => c.loads,
        }
    }

    /// (z̈, φ̈) from the loads of the instant (`loads_now`).
    fn accelerations(&self) -> Result<(f64, f64), Failure> {
        self.accelerations_with(&self.loads_now())
    }

    fn accelerations_with(&self, loads: &[Loads]) -> Result<(f64, f64), Failure> {
        let c = &self.core;
        c.hull.accelerations(loads).map_err(|s| {
            let m = c.loads.iter().take(c.hull.station_count).map(|l| -l.force_slope).sum::<f64>();
            error_with(|| {
                format!(
                    "at t = {} s the hull's equations have no solution: the determinant of the effective inertia is {} (hull.mass = {} kg, the stations add {} kg through their forceSlope inputs); check the connections of station1 … station{}",
                    G(c.time),
                    G(s.determinant),
                    G(c.hull.mass),
                    G(m),
                    c.hull.station_count
                )
            })
        })
    }

    // ---- getters and setters -----------------------------------------------------------

    pub fn get_real(&self, vrs: &[u32], values: &mut [f64]) -> Result<(), Failure> {
        let mut acc = None;
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            let r = role(vr, "fmi2GetReal")?;
            *value = match r {
                Role::StationCount => return Err(error_with(|| format!("fmi2GetReal: {} is an Integer; use fmi2GetInteger", name(vr)))),
                Role::Load(k, j) => variables::load_value(&self.core.loads[k], j),
                Role::Output(_) | Role::PivotMotion(..) => {
                    let a = if r.feeds_through() {
                        if acc.is_none() {
                            acc = Some(self.accelerations()?);
                        }
                        acc.unwrap_or_default()
                    } else {
                        (0.0, 0.0)
                    };
                    variables::output(&self.core.hull, &self.core.motion, a, self.core.work, r)
                }
                role => variables::get_parameter(&self.core.hull, role),
            };
        }
        Ok(())
    }

    pub fn get_integer(&self, vrs: &[u32], values: &mut [i32]) -> Result<(), Failure> {
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            if role(vr, "fmi2GetInteger")? != Role::StationCount {
                return Err(error_with(|| format!("fmi2GetInteger: {} is a Real; use fmi2GetReal", name(vr))));
            }
            *value = self.core.hull.station_count as i32;
        }
        Ok(())
    }

    /// Parameters are fixed: settable before fmi2ExitInitializationMode.
    fn check_settable(&self, vr: u32, r: Role) -> Result<(), Failure> {
        let before_init = matches!(self.core.state, State::Instantiated | State::InitializationMode);
        if r.causality() == "output" {
            return Err(error_with(|| format!("{} is an output and cannot be set", name(vr))));
        }
        if r.causality() == "parameter" && !before_init {
            return Err(error_with(|| format!("{} is a fixed parameter: it can only be set before fmi2ExitInitializationMode", name(vr))));
        }
        Ok(())
    }

    /// All values are checked before any is stored: a refused call changes nothing.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Failure> {
        for (&vr, &x) in vrs.iter().zip(values) {
            let r = role(vr, "fmi2SetReal")?;
            if r.is_integer() {
                return Err(error_with(|| format!("fmi2SetReal: {} is an Integer; use fmi2SetInteger", name(vr))));
            }
            self.check_settable(vr, r)?;
            if !x.is_finite() {
                return Err(error_with(|| format!("{} = {} is refused: it must be a finite number; nothing was set", name(vr), G(x))));
            }
            if let Some((lo, hi)) = variables::range_of(r) {
                if !(lo..=hi).contains(&x) {
                    return Err(error_with(|| format!("{} = {} is refused: it must lie in [{}, {}]; nothing was set", name(vr), G(x), G(lo), G(hi))));
                }
            }
        }
        // every value checked: store them all
        for (&vr, &x) in vrs.iter().zip(values) {
            match variables::role_of(vr).expect("checked above") {
                Role::Load(k, j) => {
                    *variables::load_field(&mut self.core.loads[k], j) = x;
                    self.core.inputs_fresh = true;
                }
                role => variables::set_parameter(&mut self.core.hull, role, x),
            }
        }
        Ok(())
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Failure> {
        let mut count = None;
        for (&vr, &x) in vrs.iter().zip(values) {
            let r = role(vr, "fmi2SetInteger")?;
            if !r.is_integer() {
                return Err(error_with(|| format!("fmi2SetInteger: {} is a Real; use fmi2SetReal", name(vr))));
            }
            self.check_settable(vr, r)?;
            if !(1..=MAX_STATIONS as i32).contains(&x) {
                return Err(error(format!("stationCount = {x} is refused: it must lie in [1, {MAX_STATIONS}]; nothing was set")));
            }
            count = Some(x as usize);
        }
        if let Some(n) = count {
            self.core.hull.station_count = n;
        }
        Ok(())
    }

    /// The hull declares no Boolean and no String variable.
    pub fn no_such_type(&self, call: &str, vrs: &[u32]) -> Result<(), Failure> {
        match vrs.first() {
            None => Ok(()),
            Some(&vr) => Err(match variables::role_of(vr) {
                Some(r) => error(format!("{call}: {} is a {}", name(vr), if r.is_integer() { "Integer" } else { "Real" })),
                None => error(format!("{call}: value reference {vr} is not a variable of TrackedHull (it has no Boolean or String variable)")),
            }),
        }
    }

    // ---- stepping --------------------------------------------------------------------

    /// One step with the accelerations of the loads at its start held (body::advance).
    pub fn do_step(&mut self, tc: f64, h: f64) -> Result<(), Failure> {
        if !(h.is_finite() && h > 0.0) {
            return Err(error(format!("communicationStepSize = {} is refused: it must be a finite number > 0", G(h))));
        }
        let t = self.core.time;
        if !tc.is_finite() || (tc - t).abs() > TIME_TOLERANCE * t.abs().max(1.0) {
            return Err(error(format!("currentCommunicationPoint = {} s does not match the FMU's time {} s", G(tc), G(t))));
        }
        if let Some(stop) = self.core.stop_time {
            if tc + h > stop + TIME_TOLERANCE * stop.abs().max(1.0) {
                return Err(error(format!("the step to {} s goes past the stopTime {} s set in fmi2SetupExperiment", G(tc + h), G(stop))));
            }
        }
        let acc = match self.accelerations_with(&self.core.loads) {
            Ok(acc) => acc,
            Err(fail) => {
                self.core.state = State::StepFailed;
                return Err(Failure::new(Status::Discard, format!("{}; the step is refused and the state is unchanged at t = {} s", fail.message, G(t))));
            }
        };
        let c = &mut self.core;
        c.work += advance(&c.hull, &mut c.motion, acc, &c.loads, h);
        c.before = c.last_step.map(|h_before| (c.step_loads, h_before));
        c.step_loads = c.loads;
        c.last_step = Some(h);
        c.inputs_fresh = false;
        c.time = tc + h;
        c.last_successful_time = c.time;
        Ok(())
    }

    pub fn get_real_status(&self, kind: StatusKind) -> Result<f64, Failure> {
        step_status::real(kind, self.core.last_successful_time)
    }

    pub fn get_boolean_status(&self, kind: StatusKind) -> Result<bool, Failure> {
        step_status::boolean(kind)
    }

    pub fn get_status(&self, kind: StatusKind) -> Result<Status, Failure> {
        step_status::status(kind, self.core.state)
    }

    // ---- FMU state -------------------------------------------------------------------

    pub fn snapshot(&self) -> Snapshot {
        self.core.clone()
    }

    pub fn restore(&mut self, s: &Snapshot) {
        self.core = s.clone();
    }
}
