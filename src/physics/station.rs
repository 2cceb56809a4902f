//! One road-wheel station in time: its state, its integration between communication points
//! and its outputs there. The configuration and the equations it integrates are
//! `equations`' (re-exported here).
//!
//! The ride filters (`ride.rs`) are not in the state vector: they are linear, and one of their
//! sections is stiff, so they are advanced exactly over each accepted step of these states
//! (`RideTrack`), driven by the hull acceleration over the step.
//!
//! In hullDriven, z and ż are reset to the inputs `hull.zIn`, `hull.vIn` at every
//! communication point and follow `z̈ = hull.aIn`, held or extended linearly
//! (`coupling.order`), in between: the extrapolation of docs/model.md §9.3.

pub use super::equations::*;
use super::gas_spring::GasMemo;
use super::num::G;
use super::params::{refuse, Coupling, Model, ParamError, Params, Refusal, RoadProfile, SolverMethod};
use super::random_road::RandomRoad;
use super::ride::{PhiCache, RideState, RideTrack};
use super::terrain::{Ground, Measured};
use crate::solver::{rk4_advance, Accepted, Dopri5, OdeSystem, SolverError};
use std::cell::Cell;

/// Internal steps (accepted or rejected) one fmi2DoStep may take. A sane run needs fewer
/// per call: 1 000 s of road in one call takes 4.3·10⁵ steps on class D at 10 m/s and
/// 6.8·10⁵ on class H at 20 m/s at the default tolerance, 6.2·10⁶ on class D at the
/// tightest, 1e-12 (`cargo run --release --example step_budget`). 10⁷ steps are 5–10 s
/// of CPU on this project's 2-core machine.
pub const STEP_BUDGET: u64 = 10_000_000;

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
    random: Option<&'a Ground>,
    memo: &'a GasMemo,
    /// where the evaluation at the result of each step goes (the last stage of
    /// Dormand–Prince)
    last: &'a EndEvaluation,
}

impl<'a> System<'a> {
    fn new(config: &'a Config, inputs: &'a Inputs, random: Option<&'a Ground>, memo: &'a GasMemo, last: &'a EndEvaluation) -> Self {
        System { config, inputs, random, memo, last }
    }
}

/// The evaluation at the result of the last step, with its time and inputs
/// (`Station::outputs_for` reads it rather than evaluate again): valid while the time, the
/// state and the inputs are those it was made at, which `Station::end_evaluation` checks.
/// A cache, not state: any two compare equal.
#[derive(Clone, Debug)]
pub(crate) struct EndEvaluation(Cell<(f64, Inputs, Evaluation)>);

impl EndEvaluation {
    pub(crate) fn none() -> EndEvaluation {
        EndEvaluation(Cell::new((f64::NAN, Inputs::default(), Evaluation::default())))
    }

    /// What an evaluation depends on besides time and inputs: z, ż, q, q̇ (the energy
    /// integrals are read from it, not into it).
    fn state_of(ev: &Evaluation) -> [f64; 4] {
        [ev.z, ev.zd, ev.q, ev.qd]
    }

    /// The evaluation, if it was made at (t, y) with these inputs.
    #[inline]
    fn at(&self, t: f64, y: &[f64; NS], inputs: &Inputs) -> Option<Evaluation> {
        let (t0, i0, ev) = self.0.get();
        (t0 == t && Self::state_of(&ev) == [y[Z], y[ZD], y[Q], y[QD]] && i0 == *inputs).then_some(ev)
    }

    #[inline]
    fn set(&self, t: f64, inputs: &Inputs, ev: &Evaluation) {
        self.0.set((t, *inputs, *ev));
    }
}

impl PartialEq for EndEvaluation {
    fn eq(&self, _: &EndEvaluation) -> bool {
        true
    }
}

impl OdeSystem<NS> for System<'_> {
    type Error = Breakdown;
    #[inline]
    fn derivative(&self, t: f64, y: &[f64; NS], dy: &mut [f64; NS]) -> Result<(), Breakdown> {
        let ev = self.config.evaluate_in(t, y, self.inputs, self.random, None, self.memo)?;
        rates(y, &ev, dy);
        Ok(())
    }

    #[inline]
    fn derivative_at_result(&self, t: f64, y: &[f64; NS], dy: &mut [f64; NS]) -> Result<(), Breakdown> {
        let ev = self.config.evaluate_in(t, y, self.inputs, self.random, None, self.memo)?;
        rates(y, &ev, dy);
        self.last.set(t, self.inputs, &ev);
        Ok(())
    }
}

/// The state's rates from an evaluation.
#[inline(always)]
fn rates(y: &[f64; NS], ev: &Evaluation, dy: &mut [f64; NS]) {
    dy[Z] = y[ZD];
    dy[Q] = y[QD];
    dy[ZD] = ev.zdd;
    dy[QD] = ev.qdd;
    dy[E_DISS] = ev.dissipation;
    dy[W_EXT] = ev.external_power;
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
    t_int: f64,
    y: [f64; NS],
    solver: Dopri5<NS>,
    fixed_step: Option<f64>,
    evaluations: u64,
    /// the tabulated random road (profile random only)
    /// boxed: its 12 KB of harmonics would otherwise make every move of a station a 14 KB copy
    pub(crate) random: Option<Box<Ground>>,
    /// the ride filters over the last step of the integrator
    ride: RideTrack,
    /// the ride filters' φ-functions of the last step length (a cache, not state)
    ride_phis: PhiCache,
    /// the gas pressure at the last grid volume (a cache, not state)
    gas_memo: GasMemo,
    /// the evaluation at the end of the last step (a cache, not state)
    end_eval: EndEvaluation,
    /// the energy audit's value at the start, `E_mech + E_diss − W_ext` (J)
    audit0: f64,
    /// the largest `energy.dissipated` reported so far (J): the output never decreases
    /// although the integrator's estimate of it may dip by a rounding of its local error
    dissipated: f64,
    /// hullDriven: (time, `hull.aIn`) at the communication point before the one of
    /// `inputs.hull.since`, for the linear extrapolation of coupling.order = 2
    hull_before: Option<(f64, f64)>,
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

impl Config {
    /// Check the parameters (docs/model.md §13), derive the static state and the equivalent
    /// model, and with `solver.method = fixedStep` RK4's limits from the linearisation.
    pub fn new(params: &Params) -> Result<Config, Refusal> {
        let mut config = Config::derive(params)?;
        super::linear::check_rk4(&mut config, params)?;
        Ok(config)
    }
}

impl Station {
    /// Build a station at its static equilibrium (docs/model.md §4) at `start_time`, with the road
    /// and hull inputs as given, and the relative tolerance of the adaptive solver.
    pub fn new(params: &Params, inputs: Inputs, start_time: f64, tolerance: Option<f64>) -> Result<Station, Refusal> {
        Self::on(params, inputs, start_time, tolerance, None)
    }

    /// `new`, on a measured profile where `road.profile = measured` (docs/model.md §12).
    pub fn on(params: &Params, inputs: Inputs, start_time: f64, tolerance: Option<f64>, measured: Option<Measured>) -> Result<Station, Refusal> {
        let mut refused = vec![];
        if params.road_profile == RoadProfile::Measured as i32 && measured.is_none() {
            refused.push(refuse(
                "road.profile",
                params.road_profile as f64,
                "measured needs its profile, terrain/track<road.track>.csv among the FMU's resources, and there is none",
            ));
        }
        let named = [("road.zIn", inputs.road.z), ("road.dzIn", inputs.road.dz), ("hull.zIn", inputs.hull.z), ("hull.vIn", inputs.hull.v), ("hull.aIn", inputs.hull.a)];
        for (name, x) in named {
            if !x.is_finite() {
                refused.push(ParamError::input(name, x, "an input must be a finite number"));
            }
        }
        for (name, d) in [("road.zIn", inputs.road.derivative), ("hull.aIn", inputs.hull.derivative)] {
            if let Some(d) = d.filter(|d| !d.is_finite()) {
                refused.push(ParamError::input(name, d, "its derivative, set by the importer, must be a finite number"));
            }
        }
        let (lo, hi) = super::params::REL_TOL_RANGE;
        if let Some(t) = tolerance.filter(|t| !(lo..=hi).contains(t)) {
            refused.push(refuse("tolerance", t, format!("the importer's tolerance must lie in [{}, {}]", G(lo), G(hi))));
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
        let random = match config.modes.road {
            RoadProfile::Random => Some(Box::new(Ground::Random(Box::new(RandomRoad::for_params(params))))),
            RoadProfile::Measured => measured.map(|m| Box::new(Ground::Measured(m))),
            _ => None,
        };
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
        let mut station = Station {
            config,
            inputs,
            start_time,
            time: start_time,
            t_int: start_time,
            y,
            solver,
            fixed_step,
            evaluations: 0,
            random,
            ride,
            ride_phis: PhiCache::EMPTY,
            gas_memo: GasMemo::default(),
            end_eval: EndEvaluation::none(),
            audit0: 0.0,
            dissipated: 0.0,
            hull_before: None,
        };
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

    /// Replace the mechanical state (the unit tests' initial conditions).
    #[cfg(test)]
    pub(crate) fn set_mechanical_state(&mut self, z: f64, q: f64, zd: f64, qd: f64) {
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
    /// extrapolation of the pivot's motion from `hull.zIn`, `hull.vIn`, `hull.aIn`
    /// (`extrapolated`); without new inputs the extrapolation simply continues over the next
    /// step.
    pub fn set_inputs(&mut self, inputs: Inputs) {
        self.set_some_inputs(inputs, [true, true]);
    }

    /// New inputs at the current communication point, of which the pivot's position
    /// `hull.zIn` and velocity `hull.vIn` were set as `pivot_set` says (docs/model.md §9.3):
    /// one the importer did not set is not reset to its old value but continues the pivot's
    /// motion over the last step, as when no input is set at all. `hull.aIn` restarts its
    /// extrapolation only when it was set (`inputs.hull.since`), the road's inputs are held.
    pub fn set_some_inputs(&mut self, inputs: Inputs, pivot_set: [bool; 2]) {
        let inputs = self.extrapolated(inputs);
        // RK4's energy audit judges the integration only: the energy that new inputs move
        // at the communication point (a road height that jumps, a hull reset) is the
        // importer's, and rebases the audit
        let audit_before = if self.fixed_step.is_some() { self.audit_energy() } else { None };
        self.apply_inputs(inputs, pivot_set);
        if let (Some(before), Some(after)) = (audit_before, audit_before.and_then(|_| self.audit_energy())) {
            self.audit0 += after - before;
        }
    }

    /// The pivot's acceleration over the coming step (hullDriven, docs/model.md §9.3): the
    /// importer's derivative of `hull.aIn` where given; otherwise, with coupling.order = 2,
    /// the line through `hull.aIn` at the last two communication points at which it was
    /// given (`z̈_P = a_n + (a_n − a_{n−1})·(t − t_n)/(t_n − t_{n−1})`), for at most
    /// [`EXTRAPOLATION_REACH`] times `t_n − t_{n−1}` past `t_n` and held beyond; held
    /// otherwise, and before a second point.
    fn extrapolated(&mut self, mut inputs: Inputs) -> Inputs {
        if self.config.modes.coupling != Coupling::HullDriven {
            return inputs;
        }
        let (now, last) = (inputs.hull.since, self.inputs.hull.since);
        if now > last {
            self.hull_before = Some((last, self.inputs.hull.a));
        }
        if self.config.params.coupling_order != 2 {
            inputs.hull.derivative = None;
            inputs.hull.reach = None;
        } else if inputs.hull.derivative.is_none() {
            if let Some((t0, a0)) = self.hull_before.filter(|&(t0, _)| now > t0) {
                inputs.hull.derivative = Some((inputs.hull.a - a0) / (now - t0));
                inputs.hull.reach = Some(EXTRAPOLATION_REACH * (now - t0));
            }
        }
        inputs
    }

    /// Mechanical energy at the current state and inputs (RK4 mode: y is at `time`).
    fn audit_energy(&self) -> Option<f64> {
        let ev = self.config.evaluate(self.time, &self.y, &self.inputs, self.random.as_deref()).ok()?;
        Some(self.config.mechanical_energy(&self.y, &ev))
    }

    fn apply_inputs(&mut self, inputs: Inputs, [z_set, v_set]: [bool; 2]) {
        // the integrator restarts only where the equations see a change: the pivot's
        // position and velocity enter as the reset of the states below, and the time of
        // road.zIn only through its derivative
        let seen = |i: &Inputs| {
            let mut i = *i;
            (i.hull.z, i.hull.v) = (0.0, 0.0);
            if i.road.derivative.is_none() {
                i.road.since = 0.0;
            }
            i
        };
        if seen(&inputs) != seen(&self.inputs) {
            self.solver.invalidate();
        }
        self.inputs = inputs;
        if self.config.modes.coupling == Coupling::HullDriven {
            // hullDriven lands on every communication point: y is at `time`
            if z_set && self.y[Z] != inputs.hull.z {
                self.y[Z] = inputs.hull.z;
                self.solver.invalidate();
            }
            if v_set && self.y[ZD] != inputs.hull.v {
                self.y[ZD] = inputs.hull.v;
                self.solver.invalidate();
            }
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
        self.solver.dense_enabled() && self.fixed_step.is_none()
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
            None => format!("the tolerance {} (solver.relTol, or the importer's tolerance)", G(self.solver.rtol)),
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
                "stopped at t = {} s after {} internal steps, the most one communication step may take: with {setting} this stretch needs steps of about {} s; use shorter communication steps{}; {last}",
                G(t),
                STEP_BUDGET,
                G(self.solver.step_size()),
                if self.fixed_step.is_some() { ", or a larger solver.fixedStep" } else { ", or loosen the tolerance" }
            ),
            Stop::Budget { t, needed: Some(n) } => format!(
                "the communication step from t = {} s needs at least {} internal steps ({setting}{}), more than the {} one communication step may take: use shorter communication steps; {last}",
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
        // The integrator and the filters advance in place; what a failure restores is kept
        // aside (a failed step leaves the station as it was)
        let (solver_before, ride_before) = (self.solver, self.ride);
        let mut t = self.time;
        let mut y = self.y;
        let mut evaluations = self.evaluations;
        let Station { config, inputs, random, solver, ride, ride_phis, gas_memo, end_eval, fixed_step, .. } = &mut *self;
        let filters = &config.ride;
        let sys = System::new(config, inputs, random.as_deref(), gas_memo, end_eval);
        let result = match *fixed_step {
            None => {
                let mut on_step = |a: &Accepted<'_, NS>| ride.push(filters, a.t, a.h, a.t_new, a.derivative_cubic(ZD), ride_phis);
                let mut result = Ok(());
                while t < t_end {
                    let (cap, breakpoint) = config.road.segment(t);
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
                    ride.push(filters, t0, dt, t1, [a0, -3.0 * a0 + 4.0 * am - a1, 2.0 * a0 - 4.0 * am + 2.0 * a1, 0.0], ride_phis)
                },
                budget,
            )
            .map(|n| evaluations += n),
        };
        let undo = |s: &mut Station| {
            s.solver = solver_before;
            s.ride = ride_before;
        };
        match result {
            Ok(()) => {}
            Err(SolverError::Budget { t: reached }) => {
                // keep the progress: the state at `reached` is an accepted one
                self.time = reached;
                self.t_int = reached;
                self.y = y;
                self.evaluations = evaluations;
                self.dissipated = self.dissipated();
                return Err(self.failure(reached, Stop::Solver(SolverError::Budget { t: reached })));
            }
            Err(reason) => {
                undo(self);
                return Err(self.failure(self.time, Stop::Solver(reason)));
            }
        }
        if self.fixed_step.is_some() {
            // RK4's last stage is not evaluated at its result: check the state there, and
            // that the energy audit still balances
            let fail = match self.config.evaluate_in(t_end, &y, &self.inputs, self.random.as_deref(), None, &self.gas_memo) {
                Err(reason) => Some(Stop::Solver(SolverError::Rejected { t: t_end, reason })),
                Ok(ev) => {
                    self.end_eval.set(t_end, &self.inputs, &ev);
                    let residual = self.config.mechanical_energy(&y, &ev) + y[E_DISS] - y[W_EXT] - self.audit0;
                    let exchanged = self.exchanged(&y);
                    (!(residual.abs() <= DRIFT_LIMIT * exchanged)).then_some(Stop::EnergyDrift { t: t_end, residual, exchanged })
                }
            };
            if let Some(reason) = fail {
                undo(self);
                return Err(self.failure(self.time, reason));
            }
        }
        self.time = t_end;
        self.t_int = t_end;
        self.y = y;
        self.evaluations = evaluations;
        Ok(())
    }

    /// The evaluation at the current time, state and inputs, if the last step left it.
    #[inline]
    fn end_evaluation(&self) -> Option<Evaluation> {
        if self.t_int != self.time {
            return None;
        }
        self.end_eval.at(self.time, &self.y, &self.inputs)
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
            let Station { config, inputs, random, solver, ride, ride_phis, gas_memo, end_eval, .. } = &mut *self;
            let sys = System::new(config, inputs, random.as_deref(), gas_memo, end_eval);
            let filters = &config.ride;
            let mut on_step = |a: &Accepted<'_, NS>| ride.push(filters, a.t, a.h, a.t_new, a.derivative_cubic(ZD), ride_phis);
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
        let finite = d.all_finite()
            && [self.start_time, self.time, self.t_int, self.audit0, self.dissipated, r.t_start, r.t_end, r.h]
                .into_iter()
                .chain(self.y)
                .chain(r.input)
                .chain(ride_values(&r.start))
                .chain(ride_values(&r.end))
                .chain(self.hull_before.map(|(t, a)| [t, a]).into_iter().flatten())
                .all(|x| x.is_finite())
            && self.inputs.hull.derivative.is_none_or(f64::is_finite)
            && self.inputs.hull.reach.is_none_or(|r| r.is_finite() && r > 0.0);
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
        if d.rtol != rtol || d.atol != atol || self.fixed_step != fixed || d.dense_enabled() != dense {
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

    /// The outputs (docs/variables.md) at the current time and inputs.
    pub fn outputs(&self) -> Outputs {
        self.outputs_for(Needs::ALL)
    }

    /// The outputs, computing only what `needs` asks for: the state-only outputs always;
    /// the force evaluation (accelerations, strut, contact, stop, road and hull loads), the
    /// wheel rate and the mechanical energy on request. Outputs not asked for read NaN.
    pub fn outputs_for(&self, needs: Needs) -> Outputs {
        let ride = if needs.ride { Some(self.ride_state()) } else { None };
        let known = self.end_evaluation();
        let at = Instant { t: self.time, start_time: self.start_time, inputs: &self.inputs, random: self.random.as_deref(), branches: None, known: known.as_ref() };
        self.config.outputs_at(&at, &self.state(), ride, self.dissipated(), needs)
    }

    /// The full evaluation at the current point.
    pub(crate) fn evaluation(&self) -> Result<Evaluation, Breakdown> {
        self.config.evaluate(self.time, &self.state(), &self.inputs, self.random.as_deref())
    }
}

// ---- FMU states ---------------------------------------------------------------------------

use fmu_common::persist::{Persist, Reader, Refused, Writer};

/// A station's dynamic part bit for bit; its configuration is rebuilt from its parameters
/// (a deterministic computation), its random-road table from the road's class and seed, and
/// its caches start empty (they give the same bits as full ones: `GasMemo`, `PhiCache`,
/// `EndEvaluation`). `check_consistent` then holds the rest to the parameters.
impl Persist for Station {
    fn write(&self, w: &mut Writer) {
        self.config.params.write(w);
        self.inputs.write(w);
        [self.start_time, self.time, self.t_int].write(w);
        self.y.write(w);
        self.solver.write(w);
        self.fixed_step.write(w);
        self.evaluations.write(w);
        // the ground: none, the random road (rebuilt from the parameters), or the measured
        // profile's samples
        match self.random.as_deref() {
            None => 0u16.write(w),
            Some(Ground::Random(_)) => 1u16.write(w),
            Some(Ground::Measured(m)) => {
                2u16.write(w);
                let (s, z) = m.samples();
                s.to_vec().write(w);
                z.to_vec().write(w);
            }
        }
        self.ride.write(w);
        [self.audit0, self.dissipated].write(w);
        self.hull_before.write(w);
    }

    fn read(r: &mut Reader<'_>) -> Result<Self, Refused> {
        let params = Params::read(r)?;
        let config = Config::new(&params).map_err(|e| Refused::new(format!("its parameters are refused: {e}")))?;
        let inputs = Inputs::read(r)?;
        let [start_time, time, t_int] = Persist::read(r)?;
        let (y, solver, fixed_step, evaluations) = (Persist::read(r)?, Persist::read(r)?, Persist::read(r)?, Persist::read(r)?);
        let random = match (u16::read(r)?, config.modes.road) {
            (0, RoadProfile::Input | RoadProfile::Sine | RoadProfile::Bump | RoadProfile::HalfRound) => None,
            (1, RoadProfile::Random) => Some(Box::new(Ground::Random(Box::new(RandomRoad::for_params(&params))))),
            (2, RoadProfile::Measured) => {
                let (s, z): (Vec<f64>, Vec<f64>) = (Persist::read(r)?, Persist::read(r)?);
                Some(Box::new(Ground::Measured(Measured::from_samples(s, z).ok_or_else(|| Refused::new("its measured profile is damaged"))?)))
            }
            _ => return Err(Refused::new("its road's ground does not match road.profile")),
        };
        let ride = RideTrack::read(r)?;
        let [audit0, dissipated] = Persist::read(r)?;
        let hull_before = Persist::read(r)?;
        Ok(Station {
            config,
            inputs,
            start_time,
            time,
            t_int,
            y,
            solver,
            fixed_step,
            evaluations,
            random,
            ride,
            ride_phis: PhiCache::EMPTY,
            gas_memo: GasMemo::default(),
            end_eval: EndEvaluation::none(),
            audit0,
            dissipated,
            hull_before,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math;

    /// The outputs at the current point from a fresh evaluation.
    fn fresh(s: &Station) -> Outputs {
        let at = Instant { t: s.time, start_time: s.start_time, inputs: &s.inputs, random: s.random.as_deref(), branches: None, known: None };
        s.config.outputs_at(&at, &s.state(), Some(s.ride_state()), s.dissipated(), Needs::ALL)
    }

    fn bits(o: &Outputs) -> String {
        format!("{o:?}")
    }

    /// The outputs read after a step come from the evaluation at its last stage: in
    /// hullDriven (new hull inputs every step), on the free hull with RK4 and in the
    /// equivalent model, every output has the bits of a fresh evaluation, and new inputs
    /// set after the step are not answered from the step's evaluation.
    #[test]
    fn outputs_from_the_last_stage_are_those_of_a_fresh_evaluation() {
        let cases = [
            (Coupling::HullDriven as i32, Model::TrailingArm as i32, SolverMethod::Adaptive as i32),
            (Coupling::FreeHull as i32, Model::TrailingArm as i32, SolverMethod::FixedStep as i32),
            (Coupling::HullDriven as i32, Model::EquivalentVertical as i32, SolverMethod::Adaptive as i32),
        ];
        for (coupling, model, solver) in cases {
            let p = Params { coupling, model, solver_method: solver, road_speed: 8.0, ..Params::default() };
            let mut s = Station::new(&p, Inputs::default(), 0.0, None).unwrap();
            let (mut reused, h) = (0, 1e-3);
            for k in 0..2000 {
                let t = k as f64 * h;
                let w = 2.0 * std::f64::consts::PI * 1.5;
                let mut inputs = s.inputs;
                inputs.hull = HullInput { z: 0.02 * math::sin(w * t), v: 0.02 * w * math::cos(w * t), a: -0.02 * w * w * math::sin(w * t), ..Default::default() };
                s.set_inputs(inputs);
                s.advance(t + h).unwrap();
                reused += s.end_evaluation().is_some() as u32;
                assert_eq!(bits(&s.outputs()), bits(&fresh(&s)), "{coupling} {model} {solver} at {}", s.time);
                let mut next = s.inputs;
                next.hull.a += 1.0;
                s.set_inputs(next);
                assert!(s.end_evaluation().is_none() || coupling != Coupling::HullDriven as i32);
                assert_eq!(bits(&s.outputs()), bits(&fresh(&s)));
            }
            assert!(reused > 1900, "{coupling} {model} {solver}: {reused} of 2000 steps left their evaluation");
        }
    }

    /// A step that fails leaves the station as it was before it: the integrator and the
    /// filters, advanced in place, are put back (every field compared, the caches aside).
    /// Three failures: a road input through the unit, adaptive and RK4 (the solver's), and
    /// RK4 diverging on a stop impact (the energy audit's, after the step's work).
    #[test]
    fn a_failed_step_leaves_the_station_as_it_was() {
        let input = |solver: SolverMethod| Params { road_profile: RoadProfile::Input as i32, solver_method: solver as i32, ..Params::default() };
        let impact = Params { stop_stiffness: 1e11, road_bump_height: 0.3, road_speed: 12.0, solver_method: SolverMethod::FixedStep as i32, ..Params::default() };
        for (name, p, road) in [("adaptive", input(SolverMethod::Adaptive), 1e300), ("RK4", input(SolverMethod::FixedStep), 1e300), ("RK4 impact", impact, 0.0)] {
            let mut s = Station::new(&p, Inputs::default(), 0.0, None).unwrap();
            let mut failed = None;
            for k in 0..2000 {
                if k == 100 {
                    let mut inputs = s.inputs;
                    inputs.road.z = road;
                    s.set_inputs(inputs);
                }
                let before = s.clone();
                if let Err(e) = s.advance((k + 1) as f64 * 1e-3) {
                    assert_eq!(e.last_good_time, before.time, "{name}: {}", e.message);
                    assert_eq!(s, before, "{name}");
                    failed = Some(e.reason);
                    break;
                }
            }
            let reason = failed.unwrap_or_else(|| panic!("{name}: no step failed"));
            assert_eq!(matches!(reason, Stop::EnergyDrift { .. }), name == "RK4 impact", "{name}: {reason:?}");
        }
    }
}
