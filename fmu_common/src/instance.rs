//! One FMU instance of any [`Model`], in safe Rust: the FMI semantics of every call — the
//! checks of every argument and value, the statuses, logging, and FMU states with their
//! serialization. The ABIs (`crate::fmi2`, `crate::fmi3`) convert pointers and run these
//! methods under the state machine ([`Instance::run`]) and the panic guard
//! (`crate::handle`); they know nothing else of the instance.

use crate::model::{BaseType, Causality, Context, Fault, Model, Var};
use crate::persist::{self, Format};
use crate::state_machine::{Function, Interface, Standard, State};
use crate::status::{error, error_with, step_status, EventInfo, Failure, LogSink, Shell, Status, StatusKind};
use crate::text::G;

/// Relative tolerance on the communication point (s per s of time).
pub const TIME_TOLERANCE: f64 = 1e-9;

/// The spacing of doubles at `t` (s).
pub fn ulp(t: f64) -> f64 {
    let a = t.abs();
    f64::from_bits(a.to_bits() + 1) - a
}

/// The rules of an experiment's settings (fmi2SetupExperiment's arguments, those of FMI
/// 3.0's fmi3EnterInitializationMode): a finite start time, a tolerance finite and > 0, a
/// stop time finite and not before the start. Every instance's.
pub fn experiment_rules(tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<(), Failure> {
    if !start.is_finite() {
        return Err(error(format!("startTime = {} is refused: it must be a finite number", G(start))));
    }
    if let Some(t) = tolerance {
        if !(t.is_finite() && t > 0.0) {
            return Err(error(format!("tolerance = {} is refused: it must be a finite number > 0", G(t))));
        }
    }
    if let Some(s) = stop {
        if !(s.is_finite() && s >= start) {
            return Err(error(format!("stopTime = {} is refused: it must be finite and >= startTime = {}", G(s), G(start))));
        }
    }
    Ok(())
}

/// The end of a step from the FMU's time `t`, or why it is refused (the state is then
/// unchanged): a finite step > 0 from a communication point that is the FMU's time (within
/// [`TIME_TOLERANCE`]), not past the stop time (named with the function of the `shell`'s ABI that set it),
/// and that moves time. The rules of every instance's step.
#[inline(always)]
pub fn step_end(t: f64, stop_time: Option<f64>, tc: f64, h: f64, shell: &Shell) -> Result<f64, Failure> {
    if !(h.is_finite() && h > 0.0) {
        return Err(error_with(|| format!("communicationStepSize = {} is refused: it must be a finite number > 0", G(h))));
    }
    if !tc.is_finite() {
        return Err(error_with(|| format!("currentCommunicationPoint = {} is refused: it must be finite", G(tc))));
    }
    if (tc - t).abs() > TIME_TOLERANCE * t.abs().max(1.0) {
        return Err(error_with(|| format!("currentCommunicationPoint = {} s does not match the FMU's time {} s", G(tc), G(t))));
    }
    let mut t_end = tc + h;
    if let Some(stop) = stop_time {
        if t_end > stop + TIME_TOLERANCE * stop.abs().max(1.0) {
            return Err(error_with(|| format!("the step to {} s goes past the stopTime {} s set in {}", G(t_end), G(stop), Function::SetupExperiment.c_name_in(shell.standard()))));
        }
        t_end = t_end.min(stop);
    }
    if t_end <= t {
        return Err(error_with(|| {
            format!(
                "communicationStepSize = {} s does not advance time: at t = {} s the spacing of doubles is {} s, so the step ends at {} s; the step is refused and the state is unchanged",
                G(h),
                G(t),
                G(ulp(t)),
                G(t_end)
            )
        }));
    }
    Ok(t_end)
}

/// An array of model exchange's, `n` long where the FMU has `want` (`what` names its
/// length argument: nx, ni).
pub fn check_count(n: usize, want: usize, what: &str) -> Result<(), Failure> {
    if n != want {
        return Err(error_with(|| format!("{what} = {n}, but the FMU has {want}")));
    }
    Ok(())
}

/// Everything an FMU state holds: the instance but its name, logger and logging settings.
#[derive(Clone, Debug, PartialEq)]
pub struct Core<M> {
    pub state: State,
    pub interface: Interface,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub last_successful_time: f64,
    pub model: M,
}

impl<M: Model> Core<M> {
    /// What the model is told of the instance (`Model`'s calls take it).
    #[inline]
    pub fn context(&self) -> Context {
        Context { interface: self.interface, state: self.state, time: self.time, start_time: self.start_time, stop_time: self.stop_time, tolerance: self.tolerance }
    }

    pub fn fresh(interface: Interface) -> Self {
        Core { state: State::Instantiated, interface, time: 0.0, start_time: 0.0, stop_time: None, tolerance: None, last_successful_time: 0.0, model: M::new() }
    }
}

/// What an FMU state is to the core: everything of an instance but its [`Shell`], written in
/// the core's frame ([`persist::seal`]: magic, format version, length, GUID, checksum) and
/// checked before it is restored, whether it comes from fmi2GetFMUstate or from bytes.
impl<M: Model> Core<M> {
    /// The serialized form's identity.
    pub fn format() -> Format {
        Format { name: M::NAME, magic: M::FORMAT_MAGIC, version: M::FORMAT_VERSION, guid: M::guid() }
    }

    /// A state an instance can be in: the states in which fmi2GetFMUstate is allowed, times
    /// in order, every parameter and input finite and in its range, and the model's own
    /// invariants.
    pub fn check(&self) -> Result<(), String> {
        if !M::interfaces().contains(&self.interface) {
            return Err(format!("it is of the {} interface, which {} does not offer", self.interface.name(), M::NAME));
        }
        if !Function::GetFMUstate.allows(self.state) {
            return Err(format!("it holds the instance state {:?}, in which no FMU state can be saved", self.state));
        }
        let me_only = matches!(self.state, State::EventMode | State::ContinuousTimeMode);
        let cs_only = matches!(self.state, State::StepComplete | State::StepFailed | State::StepCanceled);
        if (me_only && self.interface != Interface::ModelExchange) || (cs_only && self.interface != Interface::CoSimulation) {
            return Err(format!("it holds the state {:?}, which a {} instance never reaches", self.state, self.interface.name()));
        }
        let times = [self.time, self.start_time, self.last_successful_time];
        // in model exchange the importer sets the time; in co-simulation the steps order it
        let ordered =
            self.interface == Interface::ModelExchange || (self.time >= self.start_time && self.last_successful_time >= self.start_time && self.last_successful_time <= self.time);
        if !times.iter().all(|t| t.is_finite()) || !ordered {
            return Err(format!(
                "its times are not those of a run: start {} s, time {} s, last successful time {} s",
                G(self.start_time),
                G(self.time),
                G(self.last_successful_time)
            ));
        }
        if let Some(stop) = self.stop_time {
            if !(stop.is_finite() && stop >= self.start_time) {
                return Err(format!("its stop time {} s is not a finite time after its start {} s", G(stop), G(self.start_time)));
            }
        }
        if let Some(tol) = self.tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(format!("its tolerance {} is not a finite number > 0", G(tol)));
            }
        }
        if M::VALUES_CHECKED_AT_USE {
            return self.model.check(&self.context());
        }
        let mut model = self.model.clone();
        for vr in M::value_references() {
            let Some(v) = M::variable(vr) else { continue };
            if !matches!(v.causality, Causality::Parameter | Causality::Input) {
                continue;
            }
            let x = match v.base {
                BaseType::Real => {
                    let mut x = [0.0];
                    model.get_real(&self.context(), &[vr], &mut x).map_err(|e| e.describe(Standard::Fmi2))?;
                    x[0]
                }
                BaseType::Integer => {
                    let mut x = [0];
                    model.get_integer(&self.context(), &[vr], &mut x).map_err(|e| e.describe(Standard::Fmi2))?;
                    x[0] as f64
                }
                BaseType::Boolean => continue,
            };
            if let Err(rule) = value_rule(&v, x) {
                return Err(format!("it holds {} = {}, and {rule}", M::name(vr), G(x)));
            }
        }
        self.model.check(&self.context())
    }
}

/// The rule every value set or restored obeys: finite, and in the variable's range.
fn value_rule(v: &Var, x: f64) -> Result<(), String> {
    if !x.is_finite() {
        return Err("it must be a finite number".into());
    }
    if let Some((lo, hi)) = v.range {
        if !(lo..=hi).contains(&x) {
            return Err(format!("it must lie in [{}, {}]", G(lo), G(hi)));
        }
    }
    Ok(())
}

// interface and state first, then the times, then the model
crate::persist_fields!([M: Model] Core<M> { interface, state, time, start_time, stop_time, tolerance, last_successful_time, model });

/// An FMU instance: its name, its logging and the ABI it was created through (its
/// [`Shell`]), and its core.
pub struct Instance<M: Model> {
    pub shell: Shell,
    pub core: Core<M>,
    /// the FMU's resources folder, given at instantiation (`Model::set_resources`)
    resources: Option<std::path::PathBuf>,
}

/// A model's error in words for an ABI.
fn fault<E: Fault>(e: E, standard: Standard) -> Failure {
    Failure::new(e.status(), e.describe(standard))
}

impl<M: Model> Instance<M> {
    /// Logging as `Categories::new` sets it from the instantiation's loggingOn.
    pub fn new(name: String, logging_on: bool, sink: Option<LogSink>, interface: Interface, standard: Standard) -> Self {
        Instance { shell: Shell::new(name, logging_on, sink, standard), core: Core::fresh(interface), resources: None }
    }

    /// The FMU's resources folder, given to the model now and after every reset or restore.
    pub fn with_resources(mut self, folder: Option<std::path::PathBuf>) -> Self {
        self.resources = folder;
        self.core.model.set_resources(self.resources.as_deref());
        self
    }

    // ---- values ----------------------------------------------------------------------

    /// The variable of a value reference, of the type the call reads or writes.
    fn variable(&self, vr: u32, want: BaseType, call: Function) -> Result<Var, Failure> {
        let v = M::variable(vr).ok_or_else(|| error_with(|| format!("value reference {vr} is not a variable of {}", M::NAME)))?;
        if v.base != want {
            return Err(error_with(|| {
                format!("{} is {}, not {} ({})", M::name(vr), v.base.with_article_in(self.shell.standard()), want.with_article_in(self.shell.standard()), self.fname(call))
            }));
        }
        Ok(v)
    }

    /// Every reference of a getter is of its type.
    fn check_readable(&self, vrs: &[u32], want: BaseType, call: Function) -> Result<(), Failure> {
        vrs.iter().try_for_each(|&vr| self.variable(vr, want, call).map(|_| ()))
    }

    /// Every reference of a setter is of its type and may be set now, every value finite and
    /// in its range: all checked before any is stored, so a refused call changes nothing.
    fn check_settable(&self, vrs: &[u32], values: &[f64], want: BaseType, call: Function) -> Result<(), Failure> {
        let before_init = matches!(self.core.state, State::Instantiated | State::InitializationMode);
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.variable(vr, want, call)?;
            match v.causality {
                Causality::Input => {}
                Causality::Parameter if before_init => {}
                Causality::Parameter => {
                    return Err(error_with(|| format!("{} is a fixed parameter: it can only be set before {}", M::name(vr), self.fname(Function::ExitInitializationMode))));
                }
                other => return Err(error_with(|| format!("{} is {} and cannot be set", M::name(vr), other.with_article()))),
            }
            if want != BaseType::Boolean && !M::VALUES_CHECKED_AT_USE {
                value_rule(&v, x).map_err(|rule| error_with(|| format!("{} = {} is refused: {rule}; nothing was set", M::name(vr), G(x))))?;
            }
        }
        Ok(())
    }

    /// Every value read with OK is finite, but for a parameter or input of a model that
    /// [checks values at use](Model::VALUES_CHECKED_AT_USE): that reads back as it was set.
    fn check_finite(&self, vrs: &[u32], values: &[f64]) -> Result<(), Failure> {
        let echo = |vr: u32| M::VALUES_CHECKED_AT_USE && M::variable(vr).is_some_and(|v| matches!(v.causality, Causality::Parameter | Causality::Input));
        match vrs.iter().zip(values).find(|&(&vr, x)| !x.is_finite() && !echo(vr)) {
            None => Ok(()),
            Some((&vr, &x)) => Err(error_with(|| format!("{} = {} at t = {} s is not a finite number", M::name(vr), G(x), G(self.core.time)))),
        }
    }

    /// Booleans as the model gives them (the ABIs convert them, a block at a time).
    fn booleans(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), Failure> {
        self.check_readable(vrs, BaseType::Boolean, Function::GetBoolean)?;
        let c = &mut self.core;
        let ctx = c.context();
        c.model.get_boolean(&ctx, vrs, values).map_err(|e| fault(e, self.shell.standard()))
    }

    // ---- stepping --------------------------------------------------------------------

    /// The end of the step and the length to integrate, or why the step is refused (the
    /// state is then unchanged; [`step_end`]).
    fn step_end(&self, tc: f64, h: f64) -> Result<(f64, f64), Failure> {
        let t = self.core.time;
        let t_end = step_end(t, self.core.stop_time, tc, h, &self.shell)?;
        // every input is finite here: a setter refuses a non-finite value, and a restored
        // state is checked (`Core::check`), so the step does not scan them again (a model
        // that checks its values at use checks them in its step)
        // the length integrated is the time the FMU's clock moves; exactly h when the
        // communication point is the FMU's time
        let length = if tc == t && t_end == tc + h { h } else { t_end - t };
        Ok((t_end, length))
    }
}

/// The calls, one method each: what the C ABIs run inside the state machine's check for the
/// function (a refusal is a [`Failure`] whose text the ABI logs prefixed with the function's
/// name).
impl<M: Model> Instance<M> {
    pub fn last_successful_time(&self) -> f64 {
        self.core.last_successful_time
    }

    // ---- life cycle ------------------------------------------------------------------

    /// A tolerance outside the model's [`TOLERANCE_RANGE`](Model::TOLERANCE_RANGE) is
    /// clamped into it, with fmi2Warning.
    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<Status, Failure> {
        experiment_rules(tolerance, start, stop)?;
        let mut status = Status::Ok;
        let mut tolerance = tolerance;
        if let (Some(t), Some((lo, hi))) = (tolerance, M::TOLERANCE_RANGE) {
            let clamped = t.clamp(lo, hi);
            if clamped != t {
                let call = self.fname(Function::SetupExperiment);
                self.log(Status::Warning, &format!("{call}: tolerance = {} lies outside the range the solver accepts, [{}, {}]; {} is used", G(t), G(lo), G(hi), G(clamped)));
                status = Status::Warning;
                tolerance = Some(clamped);
            }
        }
        let c = &mut self.core;
        (c.tolerance, c.start_time, c.time, c.last_successful_time, c.stop_time) = (tolerance, start, start, start, stop);
        Ok(status)
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), Failure> {
        self.core.state = State::InitializationMode;
        self.core.model.enter_initialization();
        Ok(())
    }

    /// The model checks its parameters together and starts; fmi2Warning with its
    /// plausibility warnings, if any.
    pub fn exit_initialization_mode(&mut self) -> Result<Status, Failure> {
        let standard = self.shell.standard();
        let c = &mut self.core;
        let done = c.model.initialize(&c.context()).map_err(|e| fault(e, standard))?;
        c.state = if c.interface == Interface::ModelExchange { State::EventMode } else { State::StepComplete };
        self.log(Status::Ok, &done.summary);
        for w in &done.warnings {
            self.log(Status::Warning, &format!("{}: {w}", self.fname(Function::ExitInitializationMode)));
        }
        Ok(if done.warnings.is_empty() { Status::Ok } else { Status::Warning })
    }

    pub fn reset(&mut self) -> Result<(), Failure> {
        self.core = Core::fresh(self.core.interface);
        self.core.model.set_resources(self.resources.as_deref());
        self.log(Status::Ok, "reset to the instantiated state with default values");
        Ok(())
    }

    // ---- values ----------------------------------------------------------------------

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Failure> {
        self.check_readable(vrs, BaseType::Real, Function::GetReal)?;
        let c = &mut self.core;
        let ctx = c.context();
        c.model.get_real(&ctx, vrs, values).map_err(|e| fault(e, self.shell.standard()))?;
        self.check_finite(vrs, values)
    }

    /// The model's shortcut ([`Model::get_real_fast`]), in a state that allows the call.
    #[inline(always)]
    pub fn get_real_fast(&mut self, vrs: &[u32], values: &mut [f64]) -> Option<Status> {
        if !Function::GetReal.allows_in(self.core.state, self.shell.standard()) {
            return None;
        }
        self.core.model.get_real_fast(vrs, values).then_some(Status::Ok)
    }

    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Failure> {
        self.check_readable(vrs, BaseType::Integer, Function::GetInteger)?;
        let c = &mut self.core;
        let ctx = c.context();
        c.model.get_integer(&ctx, vrs, values).map_err(|e| fault(e, self.shell.standard()))
    }

    /// A block at a time, without allocating.
    pub fn get_boolean<B: From<bool>>(&mut self, vrs: &[u32], values: &mut [B]) -> Result<(), Failure> {
        let mut block = [false; 32];
        for (vrs, values) in vrs.chunks(block.len()).zip(values.chunks_mut(block.len())) {
            self.booleans(vrs, &mut block[..vrs.len()])?;
            for (o, &v) in values.iter_mut().zip(&block) {
                *o = B::from(v);
            }
        }
        Ok(())
    }

    /// Strings: the FMU has none.
    pub fn no_strings(&self, vrs: &[u32]) -> Result<(), Failure> {
        match vrs.first() {
            None => Ok(()),
            Some(&vr) => Err(match M::variable(vr) {
                Some(v) => error(format!("{} is {}: {} has no String variables", M::name(vr), v.base.with_article_in(self.shell.standard()), M::NAME)),
                None => error(format!("value reference {vr} is not a variable of {} (it has no String variables)", M::NAME)),
            }),
        }
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Failure> {
        self.check_settable(vrs, values, BaseType::Real, Function::SetReal)?;
        let c = &mut self.core;
        c.model.set_real(&c.context(), vrs, values);
        Ok(())
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Failure> {
        let reals: Vec<f64> = values.iter().map(|&x| x as f64).collect();
        self.check_settable(vrs, &reals, BaseType::Integer, Function::SetInteger)?;
        let ctx = self.core.context();
        self.core.model.set_integer(&ctx, vrs, values);
        Ok(())
    }

    /// Booleans as FMI passes them: 0 is false, anything else true.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), Failure> {
        self.check_settable(vrs, &vec![0.0; values.len()], BaseType::Boolean, Function::SetBoolean)?;
        let ctx = self.core.context();
        self.core.model.set_boolean(&ctx, vrs, values);
        Ok(())
    }

    /// fmi2SetRealInputDerivatives, for a model that [interpolates its
    /// inputs](Model::INTERPOLATES_INPUTS): every reference a Real input, every order >= 1
    /// and every value finite (unless the model checks values at use), all checked before
    /// any is passed on; a derivative the model does not use is ignored with fmi2Warning.
    pub fn set_real_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Result<Status, Failure> {
        if !M::INTERPOLATES_INPUTS {
            return Err(error("input derivatives are not used (canInterpolateInputs = false)"));
        }
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(values) {
            let v = self.variable(vr, BaseType::Real, Function::SetRealInputDerivatives)?;
            if v.causality != Causality::Input {
                return Err(error_with(|| format!("{} is {}, not an input", M::name(vr), v.causality.with_article())));
            }
            if order < 1 {
                return Err(error_with(|| format!("derivative order {order} of {} must be >= 1", M::name(vr))));
            }
            if !x.is_finite() && !M::VALUES_CHECKED_AT_USE {
                return Err(error_with(|| format!("the derivative of {} = {} is refused: it must be a finite number; nothing was set", M::name(vr), G(x))));
            }
        }
        let mut status = Status::Ok;
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(values) {
            let ctx = self.core.context();
            if !self.core.model.set_input_derivative(&ctx, vr, order, x) {
                let call = self.fname(Function::SetRealInputDerivatives);
                self.log(Status::Warning, &format!("{call}: the order-{order} derivative of {} is not used by the model and is ignored", M::name(vr)));
                status = Status::Warning;
            }
        }
        Ok(status)
    }

    // ---- stepping --------------------------------------------------------------------

    pub fn do_step(&mut self, tc: f64, h: f64) -> Result<(), Failure> {
        let (t_end, length) = self.step_end(tc, h)?;
        let c = &mut self.core;
        match c.model.step(c.time, t_end, length) {
            Ok(()) => {
                c.time = t_end;
                c.last_successful_time = t_end;
                Ok(())
            }
            Err(fail) => {
                let status = fail.error.status();
                if status == Status::Discard {
                    c.state = State::StepFailed;
                    c.time = fail.last_good_time;
                    c.last_successful_time = fail.last_good_time;
                }
                Err(fault(fail.error, self.shell.standard()))
            }
        }
    }

    /// The model's shortcut ([`Model::step_fast`]) for a step that passes every rule of
    /// [`step_end`] from Step Complete.
    #[inline(always)]
    pub fn do_step_fast(&mut self, tc: f64, h: f64) -> Option<Status> {
        if self.core.state != State::StepComplete {
            return None;
        }
        let (t_end, _) = self.step_end(tc, h).ok()?;
        let c = &mut self.core;
        if !c.model.step_fast(c.time, t_end) {
            return None;
        }
        c.time = t_end;
        c.last_successful_time = t_end;
        Some(Status::Ok)
    }

    // ---- model exchange --------------------------------------------------------------

    /// fmi2NewDiscreteStates: one update settles the model (no further iteration needed).
    /// The model's note of what happened is logged; its warning makes the call's status
    /// fmi2Warning.
    pub fn new_discrete_states(&mut self) -> Result<(EventInfo, Status), Failure> {
        let c = &mut self.core;
        let ctx = c.context();
        let u = c.model.update_discrete_states(&ctx).map_err(|e| fault(e, self.shell.standard()))?;
        if let Some(t) = u.next_event_time.filter(|t| !t.is_finite()) {
            return Err(error_with(|| format!("the model's next time event {} is not a finite time", G(t))));
        }
        if let Some(note) = &u.note {
            self.log(Status::Ok, note);
        }
        let mut status = Status::Ok;
        if let Some(warning) = &u.warning {
            let call = self.fname(Function::NewDiscreteStates);
            self.log(Status::Warning, &format!("{call}: {warning}"));
            status = Status::Warning;
        }
        let info = EventInfo {
            new_discrete_states_needed: false,
            terminate_simulation: u.terminate,
            nominals_changed: u.nominals_changed,
            values_changed: u.values_changed,
            next_event_time: u.next_event_time,
        };
        Ok((info, status))
    }

    pub fn set_time(&mut self, t: f64) -> Result<(), Failure> {
        if !t.is_finite() {
            return Err(error_with(|| format!("time = {} is refused: it must be a finite number", G(t))));
        }
        self.core.time = t;
        Ok(())
    }

    /// A non-finite state is a solver in trouble: fmi2Discard, and the states stay as they were.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), Failure> {
        check_count(x.len(), M::NX, "nx")?;
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            return Err(Failure::new(Status::Discard, format!("{} = {} is not a finite number; the continuous states are unchanged", M::state_name(k), G(x[k]))));
        }
        self.core.model.set_continuous_states(x);
        Ok(())
    }

    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Result<(), Failure> {
        check_count(x.len(), M::NX, "nx")?;
        let ctx = self.core.context();
        self.core.model.continuous_states(&ctx, x).map_err(|e| fault(e, self.shell.standard()))
    }

    /// Derivatives; one that is not finite is fmi2Discard (the importer reduces its step).
    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<(), Failure> {
        check_count(dx.len(), M::NX, "nx")?;
        let c = &mut self.core;
        let ctx = c.context();
        c.model.derivatives(&ctx, dx).map_err(|e| fault(e, self.shell.standard()))?;
        match dx.iter().position(|d| !d.is_finite()) {
            None => Ok(()),
            Some(k) => Err(Failure::new(
                Status::Discard,
                format!("at t = {} s the derivative of {} is {}: the state is outside the model's domain", G(c.time), M::state_name(k), G(dx[k])),
            )),
        }
    }

    /// Event indicators; one that is not finite is fmi2Discard.
    pub fn get_event_indicators(&mut self, z: &mut [f64]) -> Result<(), Failure> {
        check_count(z.len(), M::NZ, "ni")?;
        let c = &mut self.core;
        let ctx = c.context();
        c.model.event_indicators(&ctx, z).map_err(|e| fault(e, self.shell.standard()))?;
        match z.iter().position(|d| !d.is_finite()) {
            None => Ok(()),
            Some(k) => Err(Failure::new(Status::Discard, format!("at t = {} s event indicator {k} is {}: the state is outside the model's domain", G(c.time), G(z[k])))),
        }
    }

    pub fn get_nominals(&self, x: &mut [f64]) -> Result<(), Failure> {
        check_count(x.len(), M::NX, "nx")?;
        self.core.model.nominals(x);
        Ok(())
    }

    // ---- FMU state -------------------------------------------------------------------

    // ---- what every instance shares: its state, the log, the status inquiries, FMU states

    #[inline]
    pub fn state(&self) -> State {
        self.core.state
    }
    #[inline]
    pub fn set_state(&mut self, state: State) {
        self.core.state = state;
    }
    #[inline]
    pub fn interface(&self) -> Interface {
        self.core.interface
    }
    /// The C ABI the instance was created through (names the functions in messages).
    #[inline]
    pub fn standard(&self) -> Standard {
        self.shell.standard()
    }
    /// Send a message if its category is enabled.
    pub fn log(&self, status: Status, message: &str) {
        self.shell.log(status, message)
    }
    /// A function's name in this instance's C ABI, for messages.
    pub fn fname(&self, f: Function) -> &'static str {
        f.c_name_in(self.standard())
    }
    /// Mark the instance fatal (after a caught panic).
    pub fn poison(&mut self, what: &str) {
        self.set_state(State::Fatal);
        self.log(Status::Fatal, what);
    }

    /// Run one FMI call: check the interface and the state machine, run the body, log a
    /// failure and move to the state the standard prescribes (Error after fmi2Error, Fatal
    /// after fmi2Fatal).
    #[inline]
    pub fn run<T>(&mut self, f: Function, body: impl FnOnce(&mut Self) -> Result<T, Failure>) -> Result<T, Status> {
        let refuse = |m: &mut Self, msg: String| {
            m.log(Status::Error, &msg);
            if m.state() != State::Fatal {
                m.set_state(State::Error);
            }
            Err(Status::Error)
        };
        if let Some(i) = f.interface().filter(|&i| i != self.interface()) {
            let msg = format!("{}: a {} function, called on a {} instance", f.c_name_in(self.standard()), i.name(), self.interface().name());
            return refuse(self, msg);
        }
        if !f.allows_in(self.state(), self.standard()) {
            let msg = format!("{}: illegal call in state {:?}", f.c_name_in(self.standard()), self.state());
            return refuse(self, msg);
        }
        match body(self) {
            Ok(v) => Ok(v),
            Err(fail) => {
                self.log(fail.status, &format!("{}: {}", f.c_name_in(self.standard()), fail.message));
                match fail.status {
                    Status::Error => self.set_state(State::Error),
                    Status::Fatal => self.set_state(State::Fatal),
                    _ => {}
                }
                Err(fail.status)
            }
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), Failure> {
        self.shell.set_debug_logging(on, categories)
    }
    pub fn terminate(&mut self) -> Result<(), Failure> {
        self.set_state(State::Terminated);
        Ok(())
    }

    // FMI 2.0 §2.1.3 (co-simulation status inquiries): a kind the FMU cannot provide is
    // answered with fmi2Discard, and the instance stays usable.

    pub fn get_status(&self, kind: StatusKind) -> Result<Status, Failure> {
        step_status::status(kind, self.state())
    }
    pub fn get_real_status(&self, kind: StatusKind) -> Result<f64, Failure> {
        step_status::real(kind, self.last_successful_time())
    }
    pub fn get_integer_status(&self, kind: StatusKind) -> Result<i32, Failure> {
        step_status::none(kind)
    }
    pub fn get_boolean_status(&self, kind: StatusKind) -> Result<bool, Failure> {
        step_status::boolean(kind)
    }
    pub fn get_string_status(&self, kind: StatusKind) -> Result<(), Failure> {
        step_status::none(kind)
    }

    pub fn enter_event_mode(&mut self) -> Result<(), Failure> {
        self.set_state(State::EventMode);
        Ok(())
    }
    pub fn enter_continuous_time_mode(&mut self) -> Result<(), Failure> {
        self.set_state(State::ContinuousTimeMode);
        Ok(())
    }

    /// The instance's FMU state as it stands.
    pub fn snapshot(&self) -> Core<M> {
        self.core.clone()
    }
    /// Restore an FMU state after checking it (an instance of the same interface saved it,
    /// and it passes [`Core::check`]); a refused one leaves the instance as it was.
    pub fn restore(&mut self, s: &Core<M>) -> Result<(), Failure> {
        if s.interface != self.interface() {
            return Err(error(format!("FMU state refused: it was saved by a {} instance, and this one is {}", s.interface.name(), self.interface().name())));
        }
        s.check().map_err(|e| error(format!("FMU state refused: {e}")))?;
        self.core = s.clone();
        self.core.model.set_resources(self.resources.as_deref());
        self.log(Status::Ok, &format!("FMU state restored at t = {} s", G(s.time)));
        Ok(())
    }
    pub fn serialize(s: &Core<M>) -> Vec<u8> {
        persist::seal(&Core::<M>::format(), s)
    }
    /// The state in `bytes`, checked as a restored state is.
    pub fn deserialize(bytes: &[u8]) -> Result<Core<M>, Failure> {
        let refused = |e: String| error(format!("serialized FMU state refused: {e}"));
        let s: Core<M> = persist::unseal(&Core::<M>::format(), bytes).map_err(|e| refused(e.0))?;
        s.check().map_err(refused)?;
        Ok(s)
    }
}
