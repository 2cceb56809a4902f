//! One FMU instance in safe Rust: the FMI semantics of every call, with the state machine
//! checked in `run`. The C ABI (`ffi`) only converts pointers and calls these methods.

pub use super::snapshot::Snapshot;
use super::state_machine::{Function, Interface, Standard, State};
use super::variables::{by_vr, BaseType, Kind, Variable};
use crate::physics::continuous::{Continuous, ContinuousState, NX, NZ};
use crate::physics::num::G;
use crate::physics::params::{fixed_step_resolution, REL_TOL_RANGE};
use crate::physics::station::{Breakdown, Needs, Outputs, Station};
use crate::physics::SolverMethod;

use fmu_common::component::{Component, SavedState};
use fmu_common::instance::{check_count, experiment_rules};
pub use fmu_common::status::{error, error_with, EventInfo, Failure, FailureText, LogSink, Status, StatusKind};
use fmu_common::status::{Machine, Shell};

/// fmi2Discard for equations the model cannot evaluate at the importer's state.
#[cold]
fn breakdown(e: Breakdown, t: f64) -> Failure {
    match e {
        Breakdown::GasExhausted { volume } => Failure::new(
            Status::Discard,
            format!("at t = {} s the gas volume would be {} m³: the state is beyond what the hydro-gas unit can reach; reduce the step", G(t), G(volume)),
        ),
    }
}

impl Machine for Instance {
    fn state(&self) -> State {
        self.core.state
    }
    fn set_state(&mut self, state: State) {
        self.core.state = state;
    }
    fn interface(&self) -> Interface {
        self.core.interface
    }
    fn shell(&self) -> &Shell {
        &self.shell
    }
}

/// The station's instance: its name, logging and C ABI (the core's [`Shell`]), and what an
/// FMU state holds.
pub struct Instance {
    pub shell: Shell,
    pub core: Snapshot,
}

/// The input rows of the variable table (a contiguous run; checked by a test).
fn inputs() -> &'static [Variable] {
    use std::sync::OnceLock;
    static RANGE: OnceLock<(usize, usize)> = OnceLock::new();
    let (a, b) = *RANGE.get_or_init(|| {
        let first = super::variables::VARIABLES.iter().position(|v| matches!(v.kind, Kind::RealInput { .. })).unwrap_or(0);
        let n = super::variables::VARIABLES[first..].iter().take_while(|v| matches!(v.kind, Kind::RealInput { .. })).count();
        (first, first + n)
    });
    &super::variables::VARIABLES[a..b]
}

/// "an output", "a parameter": the causality with its article.
fn article(causality: &str) -> String {
    let vowel = causality.starts_with(['a', 'e', 'i', 'o', 'u']);
    format!("{} {causality}", if vowel { "an" } else { "a" })
}

impl Instance {
    /// Logging as `Categories::new` sets it from the instantiation's loggingOn.
    pub fn new(name: String, logging_on: bool, sink: Option<LogSink>, interface: Interface, standard: Standard) -> Self {
        Instance { shell: Shell::new(name, logging_on, sink, standard), core: Snapshot::fresh(interface) }
    }

    pub fn interface(&self) -> Interface {
        self.core.interface
    }

    pub fn state(&self) -> State {
        self.core.state
    }

    // ---- the station -----------------------------------------------------------------

    /// Build the station from the current parameters and inputs (validates, docs/model.md §13).
    fn build(&self) -> Result<Station, Failure> {
        let params = super::snapshot::station_params(self.core.interface, &self.core.params);
        let station = Station::new(&params, self.core.inputs, self.core.start_time, self.core.tolerance).map_err(|e| error(e.to_string()))?;
        if let Some(stop) = self.core.stop_time.filter(|_| params.solver_method == SolverMethod::FixedStep as i32) {
            if let Some(e) = fixed_step_resolution(self.core.params.solver_fixed_step, stop.abs().max(self.core.start_time.abs())) {
                return Err(error(e.to_string()));
            }
        }
        Ok(station)
    }

    /// The station for reading calculated parameters and outputs; in Initialization Mode it
    /// is (re)built from the values set so far.
    #[inline]
    fn station(&mut self) -> Result<&mut Station, Failure> {
        if self.core.station.is_none() {
            self.build_station()?;
        }
        let core = &mut self.core;
        let st = core.station.as_mut().expect("built above");
        if core.inputs_changed {
            st.set_inputs(core.inputs);
            core.inputs_changed = false;
        }
        Ok(st)
    }

    #[cold]
    fn build_station(&mut self) -> Result<(), Failure> {
        self.core.station = Some(self.build()?);
        self.core.inputs_changed = false;
        Ok(())
    }

    // ---- values ----------------------------------------------------------------------

    /// The row of a value reference of the wanted type; `call` names the function in the
    /// message (its name is only looked up then: this is the hot path of every get and set).
    #[inline]
    fn variable(&self, vr: u32, want: BaseType, call: Function) -> Result<&'static Variable, Failure> {
        let v = by_vr(vr).ok_or_else(|| error_with(|| format!("unknown value reference {vr}")))?;
        if v.base_type() != want {
            return Err(error_with(|| format!("value reference {vr} ({}) is of type {:?}, not {want:?} ({})", v.name, v.base_type(), self.fname(call))));
        }
        Ok(v)
    }

    fn outputs(&mut self, needs: Needs) -> Result<Outputs, Failure> {
        if self.core.continuous.is_some() {
            self.check_me_inputs()?;
        }
        if let Some((view, c)) = self.model_exchange() {
            return Ok(view.outputs(c.t, &c.x, &c.branches, needs));
        }
        Ok(self.station()?.outputs_for(needs))
    }

    /// Model exchange evaluates the equations at the importer's inputs: one that is not a
    /// finite number is refused, naming it, as co-simulation refuses it at fmi2DoStep.
    fn check_me_inputs(&self) -> Result<(), Failure> {
        let i = &self.core.inputs;
        if i.all_finite() && i.road.derivative.is_none_or(f64::is_finite) {
            return Ok(());
        }
        for v in inputs() {
            if let Kind::RealInput { get, .. } = v.kind {
                let x = get(i);
                if !x.is_finite() {
                    return Err(error_with(|| format!("input {} = {} is not a finite number: the model cannot be evaluated with it", v.name, G(x))));
                }
            }
        }
        Err(error_with(|| format!("the derivative of road.zIn = {} is not a finite number: the model cannot be evaluated with it", G(i.road.derivative.unwrap_or(f64::NAN)))))
    }

    /// A value that is not finite at the importer's state or time: fmi2Discard (its
    /// integrator reduces the step), and the instance goes on.
    #[cold]
    fn outside_domain(&self, what: &str, x: f64) -> Failure {
        Failure::new(Status::Discard, format!("at t = {} s {what} is {}: the state is outside what the model can evaluate; reduce the step", G(self.now()), G(x)))
    }

    /// Model Exchange after initialisation: the equations and the continuous state.
    #[inline]
    fn model_exchange(&self) -> Option<(Continuous<'_>, &ContinuousState)> {
        let c = self.core.continuous.as_ref()?;
        let st = self.core.station.as_ref()?;
        Some((Continuous { config: &st.config, inputs: &self.core.inputs, random: st.random.as_deref(), start_time: st.start_time }, c))
    }

    /// The continuous states, their derivatives and the branches: Model Exchange's own, or
    /// those of the co-simulation station (and of the station in Initialization Mode).
    fn states_and_derivatives(&mut self) -> Result<([f64; NX], [f64; NX]), Failure> {
        let mut dx = [0.0; NX];
        if self.core.continuous.is_some() {
            self.check_me_inputs()?;
        }
        if let Some((view, c)) = self.model_exchange() {
            view.derivatives(c.t, &c.x, &c.branches, &mut dx).map_err(|e| breakdown(e, c.t))?;
            return Ok((c.x, dx));
        }
        let inputs = self.core.inputs;
        let st = self.station()?;
        let view = Continuous { config: &st.config, inputs: &inputs, random: st.random.as_deref(), start_time: st.start_time };
        let x = Continuous::states_of(st);
        let t = st.time();
        let b = view.branches_at(t, &x).map_err(|e| breakdown(e, t))?;
        view.derivatives(t, &x, &b, &mut dx).map_err(|e| breakdown(e, t))?;
        Ok((x, dx))
    }

    /// fmi2GetReal when outputs computed from the state are asked for.
    #[inline(never)]
    fn get_real_computed(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Failure> {
        let mut outputs: Option<Outputs> = None;
        let mut continuous: Option<([f64; NX], [f64; NX])> = None;
        // compute only the output groups asked for in this call (none for state outputs)
        let needs = || vrs.iter().filter_map(|&vr| by_vr(vr)).fold(Needs::NONE, |n, v| n.union(v.needs));
        for (k, &vr) in vrs.iter().enumerate() {
            let v = self.variable(vr, BaseType::Real, Function::GetReal)?;
            values[k] = match v.kind {
                Kind::RealParameter { get, .. } => get(&self.core.params),
                Kind::RealInput { get, .. } => get(&self.core.inputs),
                Kind::RealCalculated(get) => get(&self.station()?.config),
                Kind::RealOutput(_) if v.state.is_some() && self.core.continuous.is_none() => self.station()?.output_component(v.state.expect("checked")),
                Kind::RealOutput(get) => {
                    if outputs.is_none() {
                        outputs = Some(self.outputs(needs())?);
                    }
                    get(outputs.as_ref().expect("set above"))
                }
                Kind::RealState(i) | Kind::RealDerivative(i) => {
                    if continuous.is_none() {
                        continuous = Some(self.states_and_derivatives()?);
                    }
                    let (x, dx) = continuous.as_ref().expect("set above");
                    if matches!(v.kind, Kind::RealState(_)) {
                        x[i]
                    } else {
                        dx[i]
                    }
                }
                _ => unreachable!("type checked"),
            };
            if !values[k].is_finite() {
                if self.core.continuous.is_some() {
                    // model exchange: a trial state of the importer's integrator
                    return Err(self.outside_domain(v.name, values[k]));
                }
                // reached only by a state of absurd size (an edited FMU state whose energy
                // accumulator lies near the largest double); no non-finite value is ever
                // returned with fmi2OK
                let (name, x, t) = (v.name, values[k], self.now());
                return Err(error_with(|| format!("{name} = {} at t = {} s is not a finite number; the model cannot evaluate it for these parameters", G(x), G(t))));
            }
        }
        Ok(())
    }

    fn check_fixed(&self, v: &Variable) -> Result<(), Failure> {
        if matches!(self.core.state, State::Instantiated | State::InitializationMode) {
            Ok(())
        } else {
            Err(error(format!("{} is a fixed parameter: it can only be set before {} (state {:?})", v.name, self.fname(Function::ExitInitializationMode), self.core.state)))
        }
    }

    /// Current time of the instance (s).
    pub fn now(&self) -> f64 {
        self.core.time()
    }

    fn inputs_set(&mut self) {
        self.core.inputs_changed = true;
        if self.core.state == State::InitializationMode || self.core.state == State::Instantiated {
            // the initial state depends on the inputs (docs/model.md §4): rebuild on the next read
            self.core.station = None;
        }
    }

    /// Every value reference is checked before any value is written: a call with one bad
    /// reference changes nothing.
    fn check_settable(&self, vrs: &[u32], want: BaseType, call: Function) -> Result<(), Failure> {
        for &vr in vrs {
            let v = self.variable(vr, want, call)?;
            match v.kind {
                Kind::RealParameter { .. } | Kind::IntegerParameter { .. } | Kind::EnumParameter { .. } | Kind::BooleanParameter { .. } => self.check_fixed(v)?,
                Kind::RealInput { .. } => {}
                _ => return Err(error(format!("{} is {} and cannot be set", v.name, article(v.causality())))),
            }
        }
        Ok(())
    }

    // ---- stepping --------------------------------------------------------------------

    /// The rules of fmi2DoStep's arguments and inputs, the one source for both paths: the
    /// end of the step, or why it is refused (the state is then unchanged).
    #[inline(always)]
    fn step_end(&self, tc: f64, h: f64) -> Result<f64, Failure> {
        let t = self.now();
        let t_end = fmu_common::instance::step_end(t, self.core.stop_time, tc, h, &self.shell)?;
        if !self.core.inputs.all_finite() {
            for v in inputs() {
                if let Kind::RealInput { get, .. } = v.kind {
                    let x = get(&self.core.inputs);
                    if !x.is_finite() {
                        return Err(error_with(|| format!("input {} = {} is not a finite number; the step is refused and the state is unchanged at t = {} s", v.name, G(x), G(t))));
                    }
                }
            }
        }
        for (name, d) in [("road.zIn", self.core.inputs.road.derivative), ("hull.aIn", self.core.inputs.hull.derivative)] {
            if let Some(d) = d.filter(|d| !d.is_finite()) {
                return Err(error_with(|| format!("the derivative of {name} = {} is not a finite number; the step is refused and the state is unchanged at t = {} s", G(d), G(t))));
            }
        }
        Ok(t_end)
    }

    /// fmi2GetReal of co-simulation outputs, inputs and parameters, in a state that allows
    /// it, with the station up to date: the outputs computed once for all the references
    /// (from the evaluation the last step left, when there is one). None otherwise, and for
    /// a value that is not finite: the general path, which reports what is wrong.
    #[inline]
    pub fn get_real_fast(&self, vrs: &[u32], values: &mut [f64]) -> Option<Status> {
        if !Function::GetReal.allows_in(self.core.state, self.shell.standard()) || self.core.inputs_changed || self.core.continuous.is_some() {
            return None;
        }
        let st = self.core.station.as_ref()?;
        let mut needs = None;
        for &vr in vrs {
            let v = by_vr(vr)?;
            match (v.kind, v.state) {
                (Kind::RealOutput(_), Some(_)) | (Kind::RealParameter { .. } | Kind::RealInput { .. }, _) => {}
                (Kind::RealOutput(_), None) => needs = Some(needs.unwrap_or(Needs::NONE).union(v.needs)),
                _ => return None,
            }
        }
        let outputs = needs.map(|n| st.outputs_for(n));
        for (k, &vr) in vrs.iter().enumerate() {
            let v = by_vr(vr)?;
            values[k] = match (v.kind, v.state, &outputs) {
                (Kind::RealOutput(_), Some(i), _) => st.output_component(i),
                (Kind::RealOutput(get), None, Some(o)) => get(o),
                (Kind::RealParameter { get, .. }, ..) => get(&self.core.params),
                (Kind::RealInput { get, .. }, ..) => get(&self.core.inputs),
                _ => return None,
            };
            if !values[k].is_finite() {
                return None;
            }
        }
        Some(Status::Ok)
    }

    // ---- model exchange -------------------------------------------------------------

    fn continuous_mut(&mut self) -> Result<&mut ContinuousState, Failure> {
        let exit = self.fname(Function::ExitInitializationMode);
        self.core.continuous.as_mut().ok_or_else(|| error(format!("the instance is not initialised ({exit})")))
    }

    /// The event indicators of the co-simulation station's current state, on the branches
    /// that state is on (FMI 3.0 declares the indicators as variables).
    pub fn station_indicators(&mut self, z: &mut [f64; NZ]) -> Result<(), Failure> {
        let inputs = self.core.inputs;
        let st = self.station()?;
        let view = Continuous { config: &st.config, inputs: &inputs, random: st.random.as_deref(), start_time: st.start_time };
        let (x, t) = (Continuous::states_of(st), st.time());
        let b = view.branches_at(t, &x).map_err(|e| breakdown(e, t))?;
        view.indicators(t, &x, &b, z).map_err(|e| breakdown(e, t))
    }
}

/// Test-only (feature `panic-injection`): the C function that panics on its next calls.
#[cfg(feature = "panic-injection")]
static PANIC_AT: std::sync::Mutex<Option<String>> = std::sync::Mutex::new(None);

/// Make the named C function (`"fmi2DoStep"`, …) panic on entry from now on, or none.
#[cfg(feature = "panic-injection")]
pub fn inject_panic(at: Option<&str>) {
    *PANIC_AT.lock().unwrap_or_else(|e| e.into_inner()) = at.map(str::to_owned);
}

/// The station behind the core's C ABIs (`fmu_common::fmi2`, exported by `export_fmi2!`).
impl Component for Instance {
    const NAME: &'static str = "TrackedStation";
    const INSTANCE_MAGIC: u64 = 0x5472_6b53_7461_7469; // "TrkStati"
    const STATE_MAGIC: u64 = 0x5472_6b53_7461_7465; // "TrkState"
    type Saved = Snapshot;

    fn interfaces() -> &'static [Interface] {
        &[Interface::ModelExchange, Interface::CoSimulation]
    }

    fn guid() -> &'static str {
        super::fmi2::model_description::guid()
    }

    /// Both model descriptions of the one binary: FMI enumerations, and Integers for
    /// engines that ignore enumerations.
    fn accepts(token: &str) -> bool {
        use super::fmi2::model_description::{guid, guid_of_flavour, Flavour};
        token == guid() || token == guid_of_flavour(Flavour::IntegerEnums)
    }

    fn create(name: String, logging_on: bool, sink: Option<LogSink>, interface: Interface, standard: Standard) -> Self {
        Instance::new(name, logging_on, sink, interface, standard)
    }

    fn shell_mut(&mut self) -> &mut Shell {
        &mut self.shell
    }

    fn last_successful_time(&self) -> f64 {
        self.core.last_successful_time
    }

    #[cfg(feature = "panic-injection")]
    const ENTRY_HOOK: bool = true;
    #[cfg(feature = "panic-injection")]
    fn entered(function: &str) {
        if PANIC_AT.lock().unwrap_or_else(|e| e.into_inner()).as_deref() == Some(function) {
            panic!("injected panic in {function}");
        }
    }

    // ---- life cycle ------------------------------------------------------------------

    /// A tolerance outside `REL_TOL_RANGE` is clamped into it with a warning: importers pass
    /// their own default tolerance, and refusing it would make the FMU unusable there.
    fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<Status, Failure> {
        experiment_rules(tolerance, start, stop)?;
        let mut status = Status::Ok;
        let mut tolerance = tolerance;
        if let Some(t) = tolerance {
            let (lo, hi) = REL_TOL_RANGE;
            let clamped = t.clamp(lo, hi);
            if clamped != t {
                self.log(
                    Status::Warning,
                    &format!(
                        "{}: tolerance = {} lies outside the range the solver accepts, [{}, {}]; {} is used",
                        self.fname(Function::SetupExperiment),
                        G(t),
                        G(lo),
                        G(hi),
                        G(clamped)
                    ),
                );
                status = Status::Warning;
                tolerance = Some(clamped);
            }
        }
        self.core.tolerance = tolerance;
        self.core.start_time = start;
        self.core.stop_time = stop;
        self.core.last_successful_time = start;
        Ok(status)
    }

    fn enter_initialization_mode(&mut self) -> Result<(), Failure> {
        self.core.state = State::InitializationMode;
        self.core.station = None;
        self.core.continuous = None;
        Ok(())
    }

    /// Build and check the station (every refused parameter and input at once); then
    /// fmi2Warning with the plausibility warnings, if any (`Config::warnings`).
    fn exit_initialization_mode(&mut self) -> Result<Status, Failure> {
        let station = self.build()?;
        let s = station.config.statics;
        let warnings = station.config.warnings();
        if self.core.interface == Interface::ModelExchange {
            let view = Continuous { config: &station.config, inputs: &self.core.inputs, random: station.random.as_deref(), start_time: station.start_time };
            self.core.continuous = Some(view.start(&station).map_err(|e| breakdown(e, station.start_time))?);
        }
        self.core.station = Some(station);
        self.core.inputs_changed = false;
        self.core.state = if self.core.interface == Interface::ModelExchange { State::EventMode } else { State::StepComplete };
        self.core.last_successful_time = self.core.start_time;
        self.log(
            Status::Ok,
            &format!(
                "initialised at t = {} s: static arm angle {:.4}°, gas pressure {:.2} bar, wheel load {:.1} N",
                G(self.core.start_time),
                s.arm_angle.to_degrees(),
                s.gas_pressure / 1e5,
                s.wheel_load
            ),
        );
        for w in &warnings {
            self.log(Status::Warning, &format!("{}: {w}", self.fname(Function::ExitInitializationMode)));
        }
        Ok(if warnings.is_empty() { Status::Ok } else { Status::Warning })
    }

    fn reset(&mut self) -> Result<(), Failure> {
        self.core = Snapshot::fresh(self.core.interface);
        self.log(Status::Ok, "reset to the instantiated state with default values");
        Ok(())
    }

    // ---- values ----------------------------------------------------------------------

    #[inline]
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Failure> {
        // fast path: parameters, inputs and the outputs that are integrator states
        for (k, &vr) in vrs.iter().enumerate() {
            let v = self.variable(vr, BaseType::Real, Function::GetReal)?;
            values[k] = match (v.kind, v.state) {
                (Kind::RealOutput(_), Some(i)) if self.core.continuous.is_none() => match self.station()?.output_component(i) {
                    // the dense output of a state near the largest double can overflow
                    // between two finite steps: the general path refuses it
                    x if !x.is_finite() => return self.get_real_computed(vrs, values),
                    x => x,
                },
                (Kind::RealParameter { get, .. }, _) => get(&self.core.params),
                (Kind::RealInput { get, .. }, _) => get(&self.core.inputs),
                _ => return self.get_real_computed(vrs, values),
            };
        }
        Ok(())
    }

    #[inline]
    fn get_real_fast(&mut self, vrs: &[u32], values: &mut [f64]) -> Option<Status> {
        Instance::get_real_fast(self, vrs, values)
    }

    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Failure> {
        for (k, &vr) in vrs.iter().enumerate() {
            let v = self.variable(vr, BaseType::Integer, Function::GetInteger)?;
            values[k] = match v.kind {
                Kind::IntegerParameter { get, .. } | Kind::EnumParameter { get, .. } => get(&self.core.params),
                _ => unreachable!("type checked"),
            };
        }
        Ok(())
    }

    /// Booleans in the ABI's type (fmi2Boolean 0/1, fmi3Boolean), written in place (no
    /// allocation).
    fn get_boolean<B: From<bool>>(&mut self, vrs: &[u32], values: &mut [B]) -> Result<(), Failure> {
        let mut outputs: Option<Outputs> = None;
        for (k, &vr) in vrs.iter().enumerate() {
            let v = self.variable(vr, BaseType::Boolean, Function::GetBoolean)?;
            values[k] = match v.kind {
                Kind::BooleanOutput(get) => {
                    if outputs.is_none() {
                        outputs = Some(self.outputs(Needs::FORCES)?);
                    }
                    B::from(get(outputs.as_ref().expect("set above")))
                }
                Kind::BooleanParameter { get, .. } => B::from(get(&self.core.params)),
                _ => unreachable!("type checked"),
            };
        }
        Ok(())
    }

    fn no_strings(&self, vrs: &[u32]) -> Result<(), Failure> {
        match vrs.first() {
            None => Ok(()),
            Some(v) => Err(error(format!("value reference {v} is not a String: this FMU has no String variables"))),
        }
    }

    #[inline]
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Failure> {
        self.check_settable(vrs, BaseType::Real, Function::SetReal)?;
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.variable(vr, BaseType::Real, Function::SetReal)?;
            match v.kind {
                Kind::RealParameter { set, .. } => {
                    self.check_fixed(v)?;
                    set(&mut self.core.params, x);
                    self.core.station = None;
                }
                Kind::RealInput { set, .. } => {
                    set(&mut self.core.inputs, x);
                    if v.name == "road.zIn" {
                        let now = self.now();
                        let road = &mut self.core.inputs.road;
                        // a derivative given at this communication point stays; an older one ends
                        if road.derivative.is_some() && road.since != now {
                            road.derivative = None;
                        }
                        road.since = now;
                    } else if v.name == "hull.aIn" {
                        let now = self.now();
                        let hull = &mut self.core.inputs.hull;
                        if hull.derivative.is_some() && hull.since != now {
                            hull.derivative = None;
                            hull.reach = None;
                        }
                        hull.since = now;
                    }
                    self.inputs_set();
                }
                _ => unreachable!("checked by check_settable"),
            }
        }
        Ok(())
    }

    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Failure> {
        self.check_settable(vrs, BaseType::Integer, Function::SetInteger)?;
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.variable(vr, BaseType::Integer, Function::SetInteger)?;
            match v.kind {
                Kind::IntegerParameter { set, .. } | Kind::EnumParameter { set, .. } => {
                    self.check_fixed(v)?;
                    set(&mut self.core.params, x);
                    self.core.station = None;
                }
                _ => unreachable!("type checked"),
            }
        }
        Ok(())
    }

    /// The ABIs pass fmi2Boolean and fmi3Boolean as truth values: 0 is false, anything else
    /// true (FMI 2.0 §2.1.2).
    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), Failure> {
        self.check_settable(vrs, BaseType::Boolean, Function::SetBoolean)?;
        for (&vr, &x) in vrs.iter().zip(values) {
            if let Kind::BooleanParameter { set, .. } = self.variable(vr, BaseType::Boolean, Function::SetBoolean)?.kind {
                set(&mut self.core.params, x);
                self.core.station = None;
            }
        }
        Ok(())
    }

    fn set_real_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Result<Status, Failure> {
        let mut status = Status::Ok;
        // all checked before any is written
        for (&vr, &order) in vrs.iter().zip(orders) {
            let v = self.variable(vr, BaseType::Real, Function::SetRealInputDerivatives)?;
            if !matches!(v.kind, Kind::RealInput { .. }) {
                return Err(error(format!("{} is {}, not an input", v.name, article(v.causality()))));
            }
            if order < 1 {
                return Err(error(format!("derivative order {order} of {} must be >= 1", v.name)));
            }
        }
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(values) {
            let v = self.variable(vr, BaseType::Real, Function::SetRealInputDerivatives)?;
            if v.name == "road.zIn" && order == 1 {
                let now = self.now();
                let road = &mut self.core.inputs.road;
                road.derivative = Some(x);
                road.since = now;
                self.inputs_set();
            } else if v.name == "hull.aIn" && order == 1 && self.core.params.coupling_order == 2 {
                let now = self.now();
                let hull = &mut self.core.inputs.hull;
                hull.derivative = Some(x);
                hull.reach = None;
                hull.since = now;
                self.inputs_set();
            } else {
                self.log(
                    Status::Warning,
                    &format!("{}: the order-{order} derivative of {} is not used by the model and is ignored", self.fname(Function::SetRealInputDerivatives), v.name),
                );
                status = Status::Warning;
            }
        }
        Ok(status)
    }

    // ---- stepping --------------------------------------------------------------------

    #[inline]
    fn do_step(&mut self, tc: f64, h: f64) -> Result<(), Failure> {
        let t_end = self.step_end(tc, h)?;
        let station = self.station()?;
        match station.advance(t_end) {
            Ok(()) => {
                self.core.last_successful_time = t_end;
                Ok(())
            }
            Err(fail) => {
                self.core.state = State::StepFailed;
                self.core.last_successful_time = fail.last_good_time;
                Err(Failure::new(Status::Discard, fail.message))
            }
        }
    }

    /// fmi2DoStep when nothing needs computing: a step that passes `step_end` and ends
    /// inside the integrator's last step (dense mode). None sends the call down the general
    /// path, which reports what failed or does the work.
    #[inline]
    fn do_step_fast(&mut self, tc: f64, h: f64) -> Option<Status> {
        if self.core.state != State::StepComplete || self.core.inputs_changed {
            return None;
        }
        let t_end = self.step_end(tc, h).ok()?;
        if !self.core.station.as_mut()?.advance_within_step(t_end) {
            return None;
        }
        self.core.last_successful_time = t_end;
        Some(Status::Ok)
    }

    // ---- model exchange --------------------------------------------------------------

    /// fmi2NewDiscreteStates: move every switch whose indicator crossed to its other branch
    /// (one pass settles them: `Continuous::update`), and report the next road feature.
    /// fmi2Warning with terminateSimulation when the unit has bottomed, else fmi2OK.
    fn new_discrete_states(&mut self) -> Result<(EventInfo, Status), Failure> {
        self.check_me_inputs()?;
        let (view, c) = self.model_exchange().ok_or_else(|| error(format!("the instance is not initialised ({})", self.fname(Function::ExitInitializationMode))))?;
        let (t, x) = (c.t, c.x);
        let mut branches = c.branches;
        let changed = view.update(t, &x, &mut branches).map_err(|e| breakdown(e, t))?;
        let next = view.next_time_event(t);
        // the right-hand side is not smooth across a switch or a road breakpoint: an
        // integrator that restarts only when told must restart here
        let restart = changed != 0 || view.at_time_event(t);
        let view_exhausted = view.exhausted(t, &x, &branches);
        let c = self.continuous_mut()?;
        let before = c.branches;
        c.branches = branches;
        if changed != 0 {
            c.events += 1;
            let n = c.events;
            let what = crate::physics::continuous::describe(&before, &branches).join(", ");
            self.log(Status::Ok, &format!("state event {n} at t = {} s: {what}", G(t)));
        }
        let terminate = view_exhausted;
        if let Some(volume) = terminate {
            // the simulation ends here: fmi2Warning, logged as one, with the volume reached
            let charge = self.core.station.as_ref().map_or(f64::NAN, |st| st.config.params.charge_volume);
            self.log(
                Status::Warning,
                &format!(
                    "{}: at t = {} s the gas volume has fallen to {} m³, below 1/1000 of its charge ({} m³): the unit has bottomed and the simulation ends (terminateSimulation)",
                    self.fname(Function::NewDiscreteStates),
                    G(t),
                    G(volume),
                    G(charge * 1e-3)
                ),
            );
        }
        let status = if terminate.is_some() { Status::Warning } else { Status::Ok };
        Ok((
            EventInfo { new_discrete_states_needed: false, terminate_simulation: terminate.is_some(), nominals_changed: false, values_changed: restart, next_event_time: next },
            status,
        ))
    }

    fn set_time(&mut self, t: f64) -> Result<(), Failure> {
        if !t.is_finite() {
            return Err(error_with(|| format!("time = {} is refused: it must be a finite number", G(t))));
        }
        self.continuous_mut()?.t = t;
        Ok(())
    }

    /// A non-finite state is a solver in trouble: fmi2Discard, and the states stay as they were.
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), Failure> {
        check_count(x.len(), NX, "nx")?;
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            let (name, value) = (crate::physics::continuous::STATES[k].name, x[k]);
            return Err(Failure::new(Status::Discard, format!("{name} = {} is not a finite number; the continuous states are unchanged", G(value))));
        }
        self.continuous_mut()?.x.copy_from_slice(x);
        Ok(())
    }

    fn get_continuous_states(&mut self, x: &mut [f64]) -> Result<(), Failure> {
        check_count(x.len(), NX, "nx")?;
        if let Some(c) = &self.core.continuous {
            x.copy_from_slice(&c.x);
        } else {
            x.copy_from_slice(&Continuous::states_of(self.station()?));
        }
        Ok(())
    }

    fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<(), Failure> {
        check_count(dx.len(), NX, "nx")?;
        self.check_me_inputs()?;
        let (view, c) = self.model_exchange().ok_or_else(|| error(format!("the instance is not initialised ({})", self.fname(Function::ExitInitializationMode))))?;
        let out: &mut [f64; NX] = dx.try_into().expect("length checked");
        view.derivatives(c.t, &c.x, &c.branches, out).map_err(|e| breakdown(e, c.t))?;
        match out.iter().position(|d| !d.is_finite()) {
            None => Ok(()),
            Some(k) => Err(self.outside_domain(&format!("der({})", crate::physics::continuous::STATES[k].name), out[k])),
        }
    }

    fn get_event_indicators(&mut self, z: &mut [f64]) -> Result<(), Failure> {
        check_count(z.len(), NZ, "ni")?;
        let out: &mut [f64; NZ] = z.try_into().expect("length checked");
        if self.core.continuous.is_some() {
            self.check_me_inputs()?;
        }
        if let Some((view, c)) = self.model_exchange() {
            view.indicators(c.t, &c.x, &c.branches, out).map_err(|e| breakdown(e, c.t))?;
            return match out.iter().position(|z| !z.is_finite()) {
                None => Ok(()),
                Some(k) => Err(self.outside_domain(&format!("event indicator {k}"), out[k])),
            };
        }
        // Initialization Mode: those of the initial state on its own branches
        let inputs = self.core.inputs;
        let st = self.station()?;
        let view = Continuous { config: &st.config, inputs: &inputs, random: st.random.as_deref(), start_time: st.start_time };
        let c = view.start(st).map_err(|e| breakdown(e, st.time()))?;
        view.indicators(c.t, &c.x, &c.branches, out).map_err(|e| breakdown(e, c.t))
    }

    fn get_nominals(&self, x: &mut [f64]) -> Result<(), Failure> {
        check_count(x.len(), NX, "nx")?;
        x.copy_from_slice(&Continuous::nominals());
        Ok(())
    }

    // ---- FMU state -------------------------------------------------------------------

    fn saved(&self) -> &Snapshot {
        &self.core
    }
    fn saved_mut(&mut self) -> &mut Snapshot {
        &mut self.core
    }
}
