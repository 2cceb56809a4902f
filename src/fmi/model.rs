//! TrackedStation as a model of the FMI core (`fmu_common::model::Model`): its parameters
//! and inputs read and written through the variable table, the station built from them and
//! stepped, and model exchange's view of its equations. Everything FMI (the state machine,
//! the checks of every call, statuses, logging, FMU states) is the core's generic instance.
//!
//! The station asks the core for these options of `Model`: its parameters and inputs are
//! checked when they are used (every refused parameter named at once when the station is
//! built, a non-finite input at the step), the setup tolerance is clamped into the solver's
//! range with a warning, `hull.aIn` and `road.zIn` take input derivatives, and fmi2GetReal and
//! fmi2DoStep have shortcuts for the 1 ms steps of a chained vehicle (docs/performance.md).

use super::fmi2::model_description::{guid, guid_of_flavour, Flavour};
use super::fmi3::model_description::{INDICATOR_NAMES, TIME_VR};
use super::variables::{by_vr, BaseType, Kind, Variable, VARIABLES};
use crate::physics::continuous::{self, Continuous, ContinuousState, NX, NZ, STATES};
use crate::physics::num::G;
use crate::physics::params::{fixed_step_resolution, REL_TOL_RANGE};
use crate::physics::station::{Breakdown, Inputs, Needs, Outputs, Station};
use crate::physics::terrain::Measured;
use crate::physics::{Params, RoadProfile, SolverMethod};
use fmu_common::persist::NotSaved;
use std::path::PathBuf;

use fmu_common::model::{self, Causality, Context, EventUpdate, Fault, Initialized, Model, StepFailure, Var};
use fmu_common::state_machine::{Function, Interface, Standard, State};
use fmu_common::status::Status;

/// What the station cannot do, with the status it is reported with.
#[derive(Clone, Debug, PartialEq)]
pub enum StationError {
    /// A refusal (fmi2Error) or what a shorter step may cure (fmi2Discard), in words.
    Failed(Status, String),
    /// A model-exchange call before the instance is initialised.
    NotInitialised,
}

impl Fault for StationError {
    fn status(&self) -> Status {
        match self {
            StationError::Failed(status, _) => *status,
            StationError::NotInitialised => Status::Error,
        }
    }

    fn describe(&self, standard: Standard) -> String {
        match self {
            StationError::Failed(_, text) => text.clone(),
            StationError::NotInitialised => format!("the instance is not initialised ({})", Function::ExitInitializationMode.c_name_in(standard)),
        }
    }
}

#[cold]
fn refused(text: String) -> StationError {
    StationError::Failed(Status::Error, text)
}

/// fmi2Discard for equations the model cannot evaluate at the importer's state.
#[cold]
fn breakdown(e: Breakdown, t: f64) -> StationError {
    match e {
        Breakdown::GasExhausted { volume } => StationError::Failed(
            Status::Discard,
            format!("at t = {} s the gas volume would be {} m³: the state is beyond what the hydro-gas unit can reach; reduce the step", G(t), G(volume)),
        ),
    }
}

/// A value that is not finite at the importer's state or time: fmi2Discard (its integrator
/// reduces the step), and the instance goes on.
#[cold]
fn outside_domain(t: f64, what: &str, x: f64) -> StationError {
    StationError::Failed(Status::Discard, format!("at t = {} s {what} is {}: the state is outside what the model can evaluate; reduce the step", G(t), G(x)))
}

/// The parameters a station is built from: the instance's, but in model exchange, where the
/// importer's solver integrates, with the adaptive solver's settings, so that the
/// co-simulation integrator's (RK4's stability limit and step floor) are neither used nor
/// refused.
pub fn station_params(interface: Interface, params: &Params) -> Params {
    match interface {
        Interface::ModelExchange => Params { solver_method: SolverMethod::Adaptive as i32, ..*params },
        Interface::CoSimulation => *params,
    }
}

/// The input rows of the variable table (a contiguous run; checked by a test).
fn inputs() -> &'static [Variable] {
    use std::sync::OnceLock;
    static RANGE: OnceLock<(usize, usize)> = OnceLock::new();
    let (a, b) = *RANGE.get_or_init(|| {
        let first = VARIABLES.iter().position(|v| matches!(v.kind, Kind::RealInput { .. })).unwrap_or(0);
        let n = VARIABLES[first..].iter().take_while(|v| matches!(v.kind, Kind::RealInput { .. })).count();
        (first, first + n)
    });
    &VARIABLES[a..b]
}

/// The station and what it carries between calls: the FMU state but for the core's own.
#[derive(Clone, Debug, PartialEq)]
pub struct TrackedStation {
    pub params: Params,
    pub inputs: Inputs,
    /// inputs set since they were last handed to the station
    pub inputs_changed: bool,
    /// of these, `hull.zIn` and `hull.vIn`: an input not set is not re-applied (docs/model.md §9.3)
    pub pivot_set: [bool; 2],
    pub station: Option<Station>,
    /// Model Exchange: the importer's time and states, and the branches (after
    /// fmi2ExitInitializationMode)
    pub continuous: Option<ContinuousState>,
    /// the FMU's resources folder, where a measured road's profile is (docs/model.md §12)
    pub resources: NotSaved<Option<PathBuf>>,
}

// FMU states: the parameters, the inputs, the station and model exchange's states (the
// interface, the instance's state and its times are the core's; the resources folder is the
// instance's, and a measured profile is saved with the station).
fmu_common::persist_fields!(TrackedStation { params, inputs, inputs_changed, pivot_set, station, continuous, resources });

impl TrackedStation {
    /// Build the station from the current parameters and inputs (validates, docs/model.md §13).
    fn build(&self, ctx: &Context) -> Result<Station, StationError> {
        let params = station_params(ctx.interface, &self.params);
        let measured = if params.road_profile == RoadProfile::Measured as i32 { Some(self.measured(&params)?) } else { None };
        let station = Station::on(&params, self.inputs, ctx.start_time, ctx.tolerance, measured).map_err(|e| refused(e.to_string()))?;
        if let Some(stop) = ctx.stop_time.filter(|_| params.solver_method == SolverMethod::FixedStep as i32) {
            if let Some(e) = fixed_step_resolution(self.params.solver_fixed_step, stop.abs().max(ctx.start_time.abs())) {
                return Err(refused(e.to_string()));
            }
        }
        Ok(station)
    }

    /// The measured profile of `road.track`: `terrain/track<n>.csv` in the FMU's resources.
    fn measured(&self, params: &Params) -> Result<Measured, StationError> {
        let name = format!("terrain/track{}.csv", params.road_track);
        let Some(folder) = self.resources.0.as_ref() else {
            return Err(refused(format!("road.profile = 5 (measured) needs the profile {name} among the FMU's resources, and the importer gave no resources folder")));
        };
        let path = folder.join(&name);
        let text = std::fs::read_to_string(&path).map_err(|e| refused(format!("road.profile = 5 (measured): the profile {} cannot be read: {e}", path.display())))?;
        Measured::parse(&text, &path.display().to_string(), params.wheel_radius).map_err(|e| refused(format!("road.profile = 5 (measured): {e}")))
    }

    /// The station for reading calculated parameters and outputs; in Initialization Mode it
    /// is (re)built from the values set so far.
    #[inline]
    fn station(&mut self, ctx: &Context) -> Result<&mut Station, StationError> {
        if self.station.is_none() {
            self.station = Some(self.build(ctx)?);
            self.inputs_changed = false;
            self.pivot_set = [false; 2];
        }
        self.live()
    }

    /// The station as it is, with the inputs set since it last saw them (after
    /// initialisation it always exists).
    #[inline]
    fn live(&mut self) -> Result<&mut Station, StationError> {
        let st = self.station.as_mut().ok_or(StationError::NotInitialised)?;
        if self.inputs_changed {
            st.set_some_inputs(self.inputs, self.pivot_set);
            self.inputs_changed = false;
            self.pivot_set = [false; 2];
        }
        Ok(st)
    }

    fn inputs_set(&mut self, ctx: &Context) {
        self.inputs_changed = true;
        if !ctx.initialized() {
            // the initial state depends on the inputs (docs/model.md §4): rebuild on the next read
            self.station = None;
        }
    }

    /// Model Exchange after initialisation: the equations and the continuous state, at the
    /// importer's time `t`.
    #[inline]
    fn model_exchange(&mut self, t: f64) -> Option<(Continuous<'_>, &ContinuousState)> {
        let c = self.continuous.as_mut()?;
        c.t = t;
        let st = self.station.as_ref()?;
        Some((Continuous { config: &st.config, inputs: &self.inputs, random: st.random.as_deref(), start_time: st.start_time }, c))
    }

    /// Model exchange evaluates the equations at the importer's inputs: one that is not a
    /// finite number is refused, naming it, as co-simulation refuses it at fmi2DoStep.
    fn check_me_inputs(&self) -> Result<(), StationError> {
        let i = &self.inputs;
        if i.all_finite() && i.road.derivative.is_none_or(f64::is_finite) {
            return Ok(());
        }
        for v in inputs() {
            if let Kind::RealInput { get, .. } = v.kind {
                let x = get(i);
                if !x.is_finite() {
                    return Err(refused(format!("input {} = {} is not a finite number: the model cannot be evaluated with it", v.name, G(x))));
                }
            }
        }
        Err(refused(format!("the derivative of road.zIn = {} is not a finite number: the model cannot be evaluated with it", G(i.road.derivative.unwrap_or(f64::NAN)))))
    }

    fn outputs(&mut self, ctx: &Context, needs: Needs) -> Result<Outputs, StationError> {
        if self.continuous.is_some() {
            self.check_me_inputs()?;
        }
        if let Some((view, c)) = self.model_exchange(ctx.time) {
            return Ok(view.outputs(c.t, &c.x, &c.branches, needs));
        }
        Ok(self.station(ctx)?.outputs_for(needs))
    }

    /// The continuous states, their derivatives and the branches: Model Exchange's own, or
    /// those of the co-simulation station (and of the station in Initialization Mode).
    fn states_and_derivatives(&mut self, ctx: &Context) -> Result<([f64; NX], [f64; NX]), StationError> {
        let mut dx = [0.0; NX];
        if self.continuous.is_some() {
            self.check_me_inputs()?;
        }
        if let Some((view, c)) = self.model_exchange(ctx.time) {
            view.derivatives(c.t, &c.x, &c.branches, &mut dx).map_err(|e| breakdown(e, c.t))?;
            return Ok((c.x, dx));
        }
        let inputs = self.inputs;
        let st = self.station(ctx)?;
        let view = Continuous { config: &st.config, inputs: &inputs, random: st.random.as_deref(), start_time: st.start_time };
        let x = Continuous::states_of(st);
        let t = st.time();
        let b = view.branches_at(t, &x).map_err(|e| breakdown(e, t))?;
        view.derivatives(t, &x, &b, &mut dx).map_err(|e| breakdown(e, t))?;
        Ok((x, dx))
    }

    /// fmi2GetReal when outputs computed from the state are asked for.
    #[inline(never)]
    fn get_real_computed(&mut self, ctx: &Context, vrs: &[u32], values: &mut [f64]) -> Result<(), StationError> {
        let t = ctx.time;
        let mut outputs: Option<Outputs> = None;
        let mut states: Option<([f64; NX], [f64; NX])> = None;
        // compute only the output groups asked for in this call (none for state outputs)
        let needs = || vrs.iter().filter_map(|&vr| by_vr(vr)).fold(Needs::NONE, |n, v| n.union(v.needs));
        for (k, &vr) in vrs.iter().enumerate() {
            let v = by_vr(vr).expect("checked by the instance");
            values[k] = match v.kind {
                Kind::RealParameter { get, .. } => get(&self.params),
                Kind::RealInput { get, .. } => get(&self.inputs),
                Kind::RealCalculated(get) => get(&self.station(ctx)?.config),
                Kind::RealOutput(_) if v.state.is_some() && self.continuous.is_none() => self.station(ctx)?.output_component(v.state.expect("checked")),
                Kind::RealOutput(get) => {
                    if outputs.is_none() {
                        outputs = Some(self.outputs(ctx, needs())?);
                    }
                    get(outputs.as_ref().expect("set above"))
                }
                Kind::RealState(i) | Kind::RealDerivative(i) => {
                    if states.is_none() {
                        states = Some(self.states_and_derivatives(ctx)?);
                    }
                    let (x, dx) = states.as_ref().expect("set above");
                    if matches!(v.kind, Kind::RealState(_)) {
                        x[i]
                    } else {
                        dx[i]
                    }
                }
                _ => unreachable!("type checked"),
            };
            if !values[k].is_finite() {
                if self.continuous.is_some() {
                    // model exchange: a trial state of the importer's integrator
                    return Err(outside_domain(t, v.name, values[k]));
                }
                // reached only by a state of absurd size (an edited FMU state whose energy
                // accumulator lies near the largest double); no non-finite value is ever
                // returned with fmi2OK
                return Err(refused(format!("{} = {} at t = {} s is not a finite number; the model cannot evaluate it for these parameters", v.name, G(values[k]), G(t))));
            }
        }
        Ok(())
    }

    /// The event indicators of the co-simulation station's current state, on the branches
    /// that state is on (FMI 3.0 declares the indicators as variables), or in
    /// Initialization Mode those of the initial state on its own branches.
    fn station_indicators(&mut self, ctx: &Context, z: &mut [f64; NZ]) -> Result<(), StationError> {
        let inputs = self.inputs;
        let initialized = ctx.initialized();
        let st = self.station(ctx)?;
        let view = Continuous { config: &st.config, inputs: &inputs, random: st.random.as_deref(), start_time: st.start_time };
        if initialized {
            let (x, t) = (Continuous::states_of(st), st.time());
            let b = view.branches_at(t, &x).map_err(|e| breakdown(e, t))?;
            view.indicators(t, &x, &b, z).map_err(|e| breakdown(e, t))
        } else {
            let c = view.start(st).map_err(|e| breakdown(e, st.time()))?;
            view.indicators(c.t, &c.x, &c.branches, z).map_err(|e| breakdown(e, c.t))
        }
    }
}

impl Model for TrackedStation {
    const NAME: &'static str = "TrackedStation";
    const INSTANCE_MAGIC: u64 = 0x5472_6b53_7461_7469; // "TrkStati"
    const STATE_MAGIC: u64 = 0x5472_6b53_7461_7465; // "TrkState"
    const FORMAT_MAGIC: &'static [u8; 8] = super::serialize::MAGIC;
    const FORMAT_VERSION: u32 = super::serialize::VERSION;
    const NX: usize = NX;
    const NZ: usize = NZ;
    const VALUES_CHECKED_AT_USE: bool = true;
    const TOLERANCE_RANGE: Option<(f64, f64)> = Some(REL_TOL_RANGE);
    const INTERPOLATES_INPUTS: bool = super::variables::INTERPOLATES_INPUTS;
    const TIME_VR3: Option<u32> = Some(TIME_VR);

    type Error = StationError;

    fn guid() -> &'static str {
        guid()
    }

    /// Both model descriptions of the one binary: FMI enumerations, and Integers for
    /// engines that ignore enumerations.
    fn accepts(token: &str) -> bool {
        token == guid() || token == guid_of_flavour(Flavour::IntegerEnums)
    }

    fn interfaces() -> &'static [Interface] {
        &[Interface::ModelExchange, Interface::CoSimulation]
    }

    fn new() -> Self {
        TrackedStation {
            params: Params::default(),
            inputs: Inputs::default(),
            inputs_changed: false,
            pivot_set: [false; 2],
            station: None,
            continuous: None,
            resources: NotSaved(None),
        }
    }

    fn set_resources(&mut self, folder: Option<&std::path::Path>) {
        self.resources = NotSaved(folder.map(PathBuf::from));
    }

    fn variable(vr: u32) -> Option<Var> {
        let v = by_vr(vr)?;
        let base = match v.base_type() {
            BaseType::Real => model::BaseType::Real,
            BaseType::Integer => model::BaseType::Integer,
            BaseType::Boolean => model::BaseType::Boolean,
        };
        let causality = match v.kind {
            Kind::RealParameter { .. } | Kind::IntegerParameter { .. } | Kind::EnumParameter { .. } | Kind::BooleanParameter { .. } => Causality::Parameter,
            Kind::RealInput { .. } => Causality::Input,
            Kind::RealCalculated(_) => Causality::CalculatedParameter,
            Kind::RealOutput(_) | Kind::BooleanOutput(_) => Causality::Output,
            Kind::RealState(_) | Kind::RealDerivative(_) => Causality::Local,
        };
        // the ranges are the station's rules, checked when the station is built
        Some(Var { base, causality, range: None, enumeration: matches!(v.kind, Kind::EnumParameter { .. }) })
    }

    #[cold]
    fn name(vr: u32) -> String {
        by_vr(vr).map(|v| v.name.to_string()).unwrap_or_default()
    }

    fn value_references() -> impl Iterator<Item = u32> {
        0..VARIABLES.len() as u32
    }

    #[cold]
    fn indicator_name(k: usize) -> String {
        INDICATOR_NAMES[k].to_string()
    }

    #[cold]
    fn state_name(k: usize) -> String {
        STATES[k].name.to_string()
    }

    // ---- values ----------------------------------------------------------------------

    #[inline]
    fn get_real(&mut self, ctx: &Context, vrs: &[u32], values: &mut [f64]) -> Result<(), StationError> {
        // fast path: parameters, inputs and the outputs that are integrator states
        for (k, &vr) in vrs.iter().enumerate() {
            let v = by_vr(vr).expect("checked by the instance");
            values[k] = match (v.kind, v.state) {
                (Kind::RealOutput(_), Some(i)) if self.continuous.is_none() => match self.station(ctx)?.output_component(i) {
                    // the dense output of a state near the largest double can overflow
                    // between two finite steps: the general path refuses it
                    x if !x.is_finite() => return self.get_real_computed(ctx, vrs, values),
                    x => x,
                },
                (Kind::RealParameter { get, .. }, _) => get(&self.params),
                (Kind::RealInput { get, .. }, _) => get(&self.inputs),
                _ => return self.get_real_computed(ctx, vrs, values),
            };
        }
        Ok(())
    }

    /// Co-simulation outputs, inputs and parameters with the station up to date: the outputs
    /// computed once for all the references (from the evaluation the last step left, when
    /// there is one). False otherwise, and for a value that is not finite: the general path,
    /// which reports what is wrong.
    #[inline]
    fn get_real_fast(&self, vrs: &[u32], values: &mut [f64]) -> bool {
        if self.inputs_changed || self.continuous.is_some() {
            return false;
        }
        let Some(st) = self.station.as_ref() else { return false };
        let mut needs = None;
        for &vr in vrs {
            let Some(v) = by_vr(vr) else { return false };
            match (v.kind, v.state) {
                (Kind::RealOutput(_), Some(_)) | (Kind::RealParameter { .. } | Kind::RealInput { .. }, _) => {}
                (Kind::RealOutput(_), None) => needs = Some(needs.unwrap_or(Needs::NONE).union(v.needs)),
                _ => return false,
            }
        }
        let outputs = needs.map(|n| st.outputs_for(n));
        for (k, &vr) in vrs.iter().enumerate() {
            let Some(v) = by_vr(vr) else { return false };
            values[k] = match (v.kind, v.state, &outputs) {
                (Kind::RealOutput(_), Some(i), _) => st.output_component(i),
                (Kind::RealOutput(get), None, Some(o)) => get(o),
                (Kind::RealParameter { get, .. }, ..) => get(&self.params),
                (Kind::RealInput { get, .. }, ..) => get(&self.inputs),
                _ => return false,
            };
            if !values[k].is_finite() {
                return false;
            }
        }
        true
    }

    fn set_real(&mut self, ctx: &Context, vrs: &[u32], values: &[f64]) {
        let t = ctx.time;
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = by_vr(vr).expect("checked by the instance");
            match v.kind {
                Kind::RealParameter { set, .. } => {
                    set(&mut self.params, x);
                    self.station = None;
                }
                Kind::RealInput { set, .. } => {
                    set(&mut self.inputs, x);
                    if v.name == "road.zIn" {
                        let road = &mut self.inputs.road;
                        // a derivative given at this communication point stays; an older one ends
                        if road.derivative.is_some() && road.since != t {
                            road.derivative = None;
                        }
                        road.since = t;
                    } else if v.name == "hull.aIn" {
                        let hull = &mut self.inputs.hull;
                        if hull.derivative.is_some() && hull.since != t {
                            hull.derivative = None;
                            hull.reach = None;
                        }
                        hull.since = t;
                    } else if v.name == "hull.zIn" {
                        self.pivot_set[0] = true;
                    } else if v.name == "hull.vIn" {
                        self.pivot_set[1] = true;
                    }
                    self.inputs_set(ctx);
                }
                _ => unreachable!("checked by the instance"),
            }
        }
    }

    fn get_integer(&mut self, _: &Context, vrs: &[u32], values: &mut [i32]) -> Result<(), StationError> {
        for (value, &vr) in values.iter_mut().zip(vrs) {
            *value = match by_vr(vr).expect("checked by the instance").kind {
                Kind::IntegerParameter { get, .. } | Kind::EnumParameter { get, .. } => get(&self.params),
                _ => unreachable!("type checked"),
            };
        }
        Ok(())
    }

    fn set_integer(&mut self, _: &Context, vrs: &[u32], values: &[i32]) {
        for (&vr, &x) in vrs.iter().zip(values) {
            if let Kind::IntegerParameter { set, .. } | Kind::EnumParameter { set, .. } = by_vr(vr).expect("checked by the instance").kind {
                set(&mut self.params, x);
                self.station = None;
            }
        }
    }

    fn get_boolean(&mut self, ctx: &Context, vrs: &[u32], values: &mut [bool]) -> Result<(), StationError> {
        let mut outputs: Option<Outputs> = None;
        for (value, &vr) in values.iter_mut().zip(vrs) {
            *value = match by_vr(vr).expect("checked by the instance").kind {
                Kind::BooleanOutput(get) => {
                    if outputs.is_none() {
                        outputs = Some(self.outputs(ctx, Needs::FORCES)?);
                    }
                    get(outputs.as_ref().expect("set above"))
                }
                Kind::BooleanParameter { get, .. } => get(&self.params),
                _ => unreachable!("type checked"),
            };
        }
        Ok(())
    }

    fn set_boolean(&mut self, _: &Context, vrs: &[u32], values: &[bool]) {
        for (&vr, &x) in vrs.iter().zip(values) {
            if let Kind::BooleanParameter { set, .. } = by_vr(vr).expect("checked by the instance").kind {
                set(&mut self.params, x);
                self.station = None;
            }
        }
    }

    /// `road.zIn`'s first derivative, and `hull.aIn`'s with coupling.order = 2; none other.
    fn set_input_derivative(&mut self, ctx: &Context, vr: u32, order: i32, value: f64) -> bool {
        let t = ctx.time;
        let name = by_vr(vr).map_or("", |v| v.name);
        if name == "road.zIn" && order == 1 {
            let road = &mut self.inputs.road;
            road.derivative = Some(value);
            road.since = t;
        } else if name == "hull.aIn" && order == 1 && self.params.coupling_order == 2 {
            let hull = &mut self.inputs.hull;
            hull.derivative = Some(value);
            hull.reach = None;
            hull.since = t;
        } else {
            return false;
        }
        self.inputs_set(ctx);
        true
    }

    // ---- life cycle ------------------------------------------------------------------

    /// A station built before (to read a calculated parameter) used the settings of then.
    fn enter_initialization(&mut self) {
        self.station = None;
        self.continuous = None;
    }

    /// Build and check the station (every refused parameter and input at once), with the
    /// plausibility warnings, if any (`Config::warnings`).
    fn initialize(&mut self, ctx: &Context) -> Result<Initialized, StationError> {
        let station = self.build(ctx)?;
        let s = station.config.statics;
        let warnings = station.config.warnings();
        if ctx.interface == Interface::ModelExchange {
            let view = Continuous { config: &station.config, inputs: &self.inputs, random: station.random.as_deref(), start_time: station.start_time };
            self.continuous = Some(view.start(&station).map_err(|e| breakdown(e, station.start_time))?);
        }
        self.station = Some(station);
        self.inputs_changed = false;
        self.pivot_set = [false; 2];
        let summary = format!(
            "initialised at t = {} s: static arm angle {:.4}°, gas pressure {:.2} bar, wheel load {:.1} N",
            G(ctx.start_time),
            s.arm_angle.to_degrees(),
            s.gas_pressure / 1e5,
            s.wheel_load
        );
        Ok(Initialized { summary, warnings })
    }

    // ---- stepping --------------------------------------------------------------------

    /// A non-finite input or input derivative refuses the step (the state is unchanged);
    /// otherwise the station advances to `to`, or reports the time it reached.
    #[inline]
    fn step(&mut self, from: f64, to: f64, _h: f64) -> Result<(), StepFailure<StationError>> {
        let fail = |error| StepFailure { error, last_good_time: from };
        if !self.inputs.all_finite() {
            for v in inputs() {
                if let Kind::RealInput { get, .. } = v.kind {
                    let x = get(&self.inputs);
                    if !x.is_finite() {
                        return Err(fail(refused(format!(
                            "input {} = {} is not a finite number; the step is refused and the state is unchanged at t = {} s",
                            v.name,
                            G(x),
                            G(from)
                        ))));
                    }
                }
            }
        }
        for (name, d) in [("road.zIn", self.inputs.road.derivative), ("hull.aIn", self.inputs.hull.derivative)] {
            if let Some(d) = d.filter(|d| !d.is_finite()) {
                return Err(fail(refused(format!(
                    "the derivative of {name} = {} is not a finite number; the step is refused and the state is unchanged at t = {} s",
                    G(d),
                    G(from)
                ))));
            }
        }
        let station = self.live().map_err(fail)?;
        station.advance(to).map_err(|f| StepFailure { error: StationError::Failed(Status::Discard, f.message), last_good_time: f.last_good_time })
    }

    /// A step that ends inside the integrator's last step (dense mode), with no input set
    /// since the last and every input finite (a restored state's too: [`step`](Model::step)
    /// refuses it).
    #[inline]
    fn step_fast(&mut self, _from: f64, to: f64) -> bool {
        let finite = self.inputs.all_finite() && self.inputs.road.derivative.is_none_or(f64::is_finite);
        !self.inputs_changed && finite && self.station.as_mut().is_some_and(|st| st.advance_within_step(to))
    }

    /// A restored state must be one this FMU could have saved: finite, its station built from
    /// its own parameters (`Station::check_consistent`) at the instance's time. The
    /// serialized form's checksum guards against corrupted bytes; none of this detects a
    /// deliberately forged state that is self-consistent.
    fn check(&self, ctx: &Context) -> Result<(), String> {
        let (state, time, initialized) = (ctx.state, ctx.time, ctx.initialized());
        if matches!(state, State::Fatal | State::StepInProgress | State::StepCanceled) {
            return Err(format!("it holds the state {state:?}, in which no FMU state can be saved"));
        }
        if initialized && self.station.is_none() {
            return Err(format!("state {state:?} without an initialised station"));
        }
        if self.continuous.is_some() != (ctx.interface == Interface::ModelExchange && initialized) {
            return Err("its model-exchange states do not match its interface and state".into());
        }
        if let (Some(c), Some(st)) = (&self.continuous, &self.station) {
            if !(c.t.is_finite() && c.x.iter().all(|v| v.is_finite())) {
                return Err("its continuous states hold a non-finite number".into());
            }
            let view = Continuous { config: &st.config, inputs: &self.inputs, random: st.random.as_deref(), start_time: st.start_time };
            let mut dx = [0.0; NX];
            view.derivatives(time, &c.x, &c.branches, &mut dx).map_err(|_| "its continuous states are outside what the model can evaluate".to_string())?;
        }
        let (lo, hi) = REL_TOL_RANGE;
        if ctx.tolerance.is_some_and(|t| !(lo..=hi).contains(&t)) {
            return Err("its tolerance lies outside the accepted range".into());
        }
        if let Some(st) = &self.station {
            if st.config.params != station_params(ctx.interface, &self.params) {
                return Err("its station was built from other parameters than the state holds".into());
            }
            st.check_consistent(ctx.tolerance)?;
            if state == State::StepComplete && st.time() != time {
                return Err(format!("its station is at t = {} s and the instance at {} s", G(st.time()), G(time)));
            }
            if self.continuous.is_none() {
                // an edited state of absurd size (an arm angle of 1e160 rad, a hull 1e174 m
                // up) passes the checks above: every output at its time must be a number
                let outputs = st.outputs();
                for v in VARIABLES.iter() {
                    let x = match (v.kind, v.state) {
                        (Kind::RealOutput(_), Some(i)) => st.output_component(i),
                        (Kind::RealOutput(get), None) => get(&outputs),
                        _ => continue,
                    };
                    if !x.is_finite() {
                        return Err(format!("its output {} = {} is not a finite number", v.name, G(x)));
                    }
                }
            }
        }
        Ok(())
    }

    // ---- model exchange --------------------------------------------------------------

    fn continuous_states(&mut self, ctx: &Context, x: &mut [f64]) -> Result<(), StationError> {
        if let Some(c) = &self.continuous {
            x.copy_from_slice(&c.x);
        } else {
            x.copy_from_slice(&Continuous::states_of(self.station(ctx)?));
        }
        Ok(())
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        if let Some(c) = &mut self.continuous {
            c.x.copy_from_slice(x);
        }
    }

    fn derivatives(&mut self, ctx: &Context, dx: &mut [f64]) -> Result<(), StationError> {
        let t = ctx.time;
        self.check_me_inputs()?;
        let (view, c) = self.model_exchange(t).ok_or(StationError::NotInitialised)?;
        let out: &mut [f64; NX] = dx.try_into().expect("length checked");
        view.derivatives(c.t, &c.x, &c.branches, out).map_err(|e| breakdown(e, c.t))?;
        match out.iter().position(|d| !d.is_finite()) {
            None => Ok(()),
            Some(k) => Err(outside_domain(t, &format!("der({})", STATES[k].name), out[k])),
        }
    }

    fn event_indicators(&mut self, ctx: &Context, z: &mut [f64]) -> Result<(), StationError> {
        let t = ctx.time;
        let out: &mut [f64; NZ] = z.try_into().expect("length checked");
        if self.continuous.is_some() {
            self.check_me_inputs()?;
        }
        if let Some((view, c)) = self.model_exchange(t) {
            view.indicators(c.t, &c.x, &c.branches, out).map_err(|e| breakdown(e, c.t))?;
            return match out.iter().position(|z| !z.is_finite()) {
                None => Ok(()),
                Some(k) => Err(outside_domain(t, &format!("event indicator {k}"), out[k])),
            };
        }
        self.station_indicators(ctx, out)
    }

    fn nominals(&self, x: &mut [f64]) {
        x.copy_from_slice(&Continuous::nominals());
    }

    /// Move every switch whose indicator crossed to its other branch (one pass settles them:
    /// `Continuous::update`), and report the next road feature; a warning with
    /// terminateSimulation when the unit has bottomed.
    fn update_discrete_states(&mut self, ctx: &Context) -> Result<EventUpdate, StationError> {
        let t = ctx.time;
        self.check_me_inputs()?;
        let (view, c) = self.model_exchange(t).ok_or(StationError::NotInitialised)?;
        let x = c.x;
        let mut branches = c.branches;
        let changed = view.update(t, &x, &mut branches).map_err(|e| breakdown(e, t))?;
        let next = view.next_time_event(t);
        // the right-hand side is not smooth across a switch or a road breakpoint: an
        // integrator that restarts only when told must restart here
        let restart = changed != 0 || view.at_time_event(t);
        let exhausted = view.exhausted(t, &x, &branches);
        let charge = self.station.as_ref().map_or(f64::NAN, |st| st.config.params.charge_volume);
        let c = self.continuous.as_mut().ok_or(StationError::NotInitialised)?;
        let before = c.branches;
        c.branches = branches;
        let mut note = None;
        if changed != 0 {
            c.events += 1;
            let what = continuous::describe(&before, &branches).join(", ");
            note = Some(format!("state event {} at t = {} s: {what}", c.events, G(t)));
        }
        // the simulation ends here, with the volume reached
        let warning = exhausted.map(|volume| {
            format!(
                "at t = {} s the gas volume has fallen to {} m³, below 1/1000 of its charge ({} m³): the unit has bottomed and the simulation ends (terminateSimulation)",
                G(t),
                G(volume),
                G(charge * 1e-3)
            )
        });
        Ok(EventUpdate { terminate: exhausted.is_some(), values_changed: restart, nominals_changed: false, next_event_time: next, note, warning })
    }
}
