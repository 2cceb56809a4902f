//! What an FMU state holds (fmi2GetFMUstate): the instance minus its name and logger, and
//! the checks a restored one must pass. Shared by the instance and the serialized codec.

use super::state_machine::{Interface, State};
use super::variables::{Kind, VARIABLES};
use crate::physics::continuous::{Continuous, ContinuousState, NX};
use crate::physics::num::G;
use crate::physics::params::REL_TOL_RANGE;
use crate::physics::station::{Inputs, Station};
use crate::physics::Params;
use fmu_common::component::SavedState;
use fmu_common::persist::Format;

/// Everything an FMU state holds: the instance minus its name and logger.
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    pub interface: Interface,
    pub state: State,
    pub params: Params,
    pub inputs: Inputs,
    /// inputs set since they were last handed to the station
    pub inputs_changed: bool,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub station: Option<Station>,
    /// Model Exchange: the importer's time and states, and the branches (after
    /// fmi2ExitInitializationMode)
    pub continuous: Option<ContinuousState>,
    pub last_successful_time: f64,
}

/// The parameters a station is built from: the instance's, but in model exchange, where the
/// importer's solver integrates, with the adaptive solver's settings, so that the
/// co-simulation integrator's (RK4's stability limit and step floor) are neither used nor
/// refused.
pub fn station_params(interface: Interface, params: &Params) -> Params {
    match interface {
        Interface::ModelExchange => Params { solver_method: crate::physics::SolverMethod::Adaptive as i32, ..*params },
        Interface::CoSimulation => *params,
    }
}

impl SavedState for Snapshot {
    /// The serialized form's identity (`super::serialize`).
    fn format() -> Format {
        super::serialize::format()
    }

    fn interface(&self) -> Interface {
        self.interface
    }

    /// The importer's time in model exchange, the station's in co-simulation, the start
    /// time before the station is built.
    fn time(&self) -> f64 {
        match (&self.continuous, &self.station) {
            (Some(c), _) => c.t,
            (None, Some(s)) => s.time(),
            (None, None) => self.start_time,
        }
    }

    /// A restored state must be one this FMU could have saved: finite, its times in order,
    /// its station built from its own parameters (`Station::check_consistent`). The
    /// serialized form's checksum guards against corrupted bytes; none of this detects a
    /// deliberately forged state that is self-consistent.
    fn check(&self) -> Result<(), String> {
        // fmi2GetFMUstate is refused in these states, so no genuine state holds them
        if matches!(self.state, State::Fatal | State::StepInProgress | State::StepCanceled) {
            return Err(format!("it holds the state {:?}, in which no FMU state can be saved", self.state));
        }
        let me_only = matches!(self.state, State::EventMode | State::ContinuousTimeMode);
        let cs_only = matches!(self.state, State::StepComplete | State::StepFailed);
        if (me_only && self.interface != Interface::ModelExchange) || (cs_only && self.interface != Interface::CoSimulation) {
            return Err(format!("it holds the state {:?}, which a {} instance never reaches", self.state, self.interface.name()));
        }
        if self.continuous.is_some()
            != (self.interface == Interface::ModelExchange && self.station.is_some() && !matches!(self.state, State::InitializationMode | State::Instantiated))
        {
            return Err("its model-exchange states do not match its interface and state".into());
        }
        if let (Some(c), Some(st)) = (&self.continuous, &self.station) {
            if !(c.t.is_finite() && c.x.iter().all(|v| v.is_finite())) {
                return Err("its continuous states hold a non-finite number".into());
            }
            let view = Continuous { config: &st.config, inputs: &self.inputs, random: st.random.as_deref(), start_time: st.start_time };
            let mut dx = [0.0; NX];
            view.derivatives(c.t, &c.x, &c.branches, &mut dx).map_err(|_| "its continuous states are outside what the model can evaluate".to_string())?;
        }
        let times = [self.start_time, self.last_successful_time];
        if !times.iter().all(|t| t.is_finite()) || self.stop_time.is_some_and(|t| !t.is_finite()) {
            return Err("its times are not finite".into());
        }
        let (lo, hi) = REL_TOL_RANGE;
        if self.tolerance.is_some_and(|t| !(lo..=hi).contains(&t)) {
            return Err("its tolerance lies outside the accepted range".into());
        }
        if let Some(st) = &self.station {
            if st.config.params != station_params(self.interface, &self.params) {
                return Err("its station was built from other parameters than the state holds".into());
            }
            st.check_consistent(self.tolerance)?;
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
        } else if matches!(self.state, State::StepComplete | State::StepFailed | State::Terminated) {
            return Err(format!("state {:?} without an initialised station", self.state));
        }
        Ok(())
    }
}

impl Snapshot {
    pub(crate) fn fresh(interface: Interface) -> Self {
        Snapshot {
            interface,
            state: State::Instantiated,
            params: Params::default(),
            inputs: Inputs::default(),
            inputs_changed: false,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            station: None,
            continuous: None,
            last_successful_time: 0.0,
        }
    }
}

// FMU states: the interface and the instance state first (tools and tests find them at the
// payload's start), then the parameters, the inputs, the times, the station and model
// exchange's states.
fmu_common::persist_fields!(Snapshot { interface, state, params, inputs, inputs_changed, start_time, stop_time, tolerance, last_successful_time, station, continuous });
