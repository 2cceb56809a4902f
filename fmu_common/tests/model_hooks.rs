//! What a model may ask of the core beyond its defaults, through the C ABI: a tolerance
//! range the core clamps into with a warning, input derivatives followed over a step,
//! values checked when the model uses them rather than when they are set, its states named
//! in messages, and an event update that notes what happened and warns. `Ramp`, a model of
//! one state driven by its input, asks for all of them; the expected values are closed
//! forms of its equation.

#![allow(non_snake_case)]

use fmu_common::c_api::fmi2FMUstate;
use fmu_common::model::{BaseType, Causality, Context, EventUpdate, Fault, Initialized, Model, StepFailure, Var};
use fmu_common::state_machine::{Interface, Standard};
use fmu_common::status::Status;
use fmu_common::text::G;

mod common;
use common::{last, Fmu2, OK};

const WARNING: i32 = 1;
const DISCARD: i32 = 2;
const ERROR: i32 = 3;
const GUID: &str = "{ramp-model-of-the-core-tests}";
/// The value references of x0, u and x.
const X0: u32 = 0;
const U: u32 = 1;
const X: u32 = 2;

/// ẋ = u(t), x(0) = x0, with u(t) = u + u̇·(t − since) while the importer's derivative u̇,
/// given at `since`, lasts: until u is set at a later time. x0 (vr 0) a parameter in
/// [−10, 10], u (vr 1) an input, x (vr 2) an output; one event indicator, x − 1: the
/// simulation ends when x reaches 1.
#[derive(Clone, Debug, PartialEq)]
struct Ramp {
    x0: f64,
    u: f64,
    rate: Option<f64>,
    since: f64,
    x: f64,
}

fmu_common::persist_fields!(Ramp { x0, u, rate, since, x });

impl Ramp {
    fn input(&self, t: f64) -> f64 {
        self.u + self.rate.map_or(0.0, |r| r * (t - self.since))
    }
}

#[derive(Debug)]
enum RampError {
    Refused(String),
    Input { name: &'static str, value: f64, t: f64 },
}

impl Fault for RampError {
    fn status(&self) -> Status {
        Status::Error
    }
    fn describe(&self, _: Standard) -> String {
        match self {
            RampError::Refused(e) => e.clone(),
            RampError::Input { name, value, t } => format!("{name} = {} is not a finite number; the step is refused and the state is unchanged at t = {} s", G(*value), G(*t)),
        }
    }
}

impl Model for Ramp {
    const NAME: &'static str = "Ramp";
    const INSTANCE_MAGIC: u64 = 0x5261_6d70_496e_7374;
    const STATE_MAGIC: u64 = 0x5261_6d70_5374_6174;
    const FORMAT_MAGIC: &'static [u8; 8] = b"RampMdl1";
    const FORMAT_VERSION: u32 = 1;
    const NX: usize = 1;
    const NZ: usize = 1;
    const VALUES_CHECKED_AT_USE: bool = true;
    const TOLERANCE_RANGE: Option<(f64, f64)> = Some((1e-10, 1e-2));
    const INTERPOLATES_INPUTS: bool = true;
    type Error = RampError;

    fn guid() -> &'static str {
        GUID
    }
    fn interfaces() -> &'static [Interface] {
        &[Interface::ModelExchange, Interface::CoSimulation]
    }
    fn new() -> Self {
        Ramp { x0: 0.0, u: 0.0, rate: None, since: 0.0, x: 0.0 }
    }
    fn variable(vr: u32) -> Option<Var> {
        let causality = [Causality::Parameter, Causality::Input, Causality::Output].get(vr as usize)?;
        Some(Var { base: BaseType::Real, causality: *causality, range: (vr == X0).then_some((-10.0, 10.0)), enumeration: false })
    }
    fn name(vr: u32) -> String {
        ["x0", "u", "x"].get(vr as usize).map_or_else(String::new, |n| n.to_string())
    }
    fn value_references() -> impl Iterator<Item = u32> {
        0..3
    }
    fn get_real(&mut self, _: &Context, vrs: &[u32], values: &mut [f64]) -> Result<(), RampError> {
        for (&vr, v) in vrs.iter().zip(values) {
            *v = [self.x0, self.u, self.x][vr as usize];
        }
        Ok(())
    }
    fn set_real(&mut self, ctx: &Context, vrs: &[u32], values: &[f64]) {
        let t = ctx.time;
        for (&vr, &v) in vrs.iter().zip(values) {
            if vr == X0 {
                self.x0 = v;
            } else {
                // a derivative given at this time stays; an older one ends
                if self.since != t {
                    self.rate = None;
                }
                self.u = v;
                self.since = t;
            }
        }
    }
    fn set_input_derivative(&mut self, ctx: &Context, vr: u32, order: i32, value: f64) -> bool {
        let t = ctx.time;
        if vr != U || order != 1 {
            return false;
        }
        self.rate = Some(value);
        self.since = t;
        true
    }
    fn initialize(&mut self, _: &Context) -> Result<Initialized, RampError> {
        if !(-10.0..=10.0).contains(&self.x0) {
            return Err(RampError::Refused(format!("x0 = {} is refused: it must lie in [-10, 10]", G(self.x0))));
        }
        self.x = self.x0;
        Ok(Initialized { summary: "initialised".into(), warnings: vec![] })
    }
    fn step(&mut self, from: f64, to: f64, h: f64) -> Result<(), StepFailure<RampError>> {
        if !self.u.is_finite() {
            return Err(StepFailure { error: RampError::Input { name: "u", value: self.u, t: from }, last_good_time: from });
        }
        if let Some(r) = self.rate.filter(|r| !r.is_finite()) {
            return Err(StepFailure { error: RampError::Input { name: "the derivative of u", value: r, t: from }, last_good_time: from });
        }
        // ∫ u(t) dt over the step, exactly
        let (a, b) = (from - self.since, to - self.since);
        self.x += self.u * h + self.rate.map_or(0.0, |r| 0.5 * r * (b * b - a * a));
        Ok(())
    }
    fn state_name(_k: usize) -> String {
        "x".into()
    }
    fn continuous_states(&mut self, _: &Context, x: &mut [f64]) -> Result<(), Self::Error> {
        x[0] = self.x;
        Ok(())
    }
    fn set_continuous_states(&mut self, x: &[f64]) {
        self.x = x[0];
    }
    fn derivatives(&mut self, ctx: &Context, dx: &mut [f64]) -> Result<(), RampError> {
        let t = ctx.time;
        dx[0] = self.input(t);
        Ok(())
    }
    fn event_indicators(&mut self, _: &Context, z: &mut [f64]) -> Result<(), RampError> {
        z[0] = self.x - 1.0;
        Ok(())
    }
    fn update_discrete_states(&mut self, ctx: &Context) -> Result<EventUpdate, RampError> {
        let t = ctx.time;
        if self.x < 1.0 {
            return Ok(EventUpdate::default());
        }
        Ok(EventUpdate {
            terminate: true,
            note: Some(format!("x reached 1 at t = {} s", G(t))),
            warning: Some(format!("x = {} is past 1: the simulation ends", G(self.x))),
            ..EventUpdate::default()
        })
    }
}

fmu_common::export_fmi2!(Ramp);

fn messages(f: &Fmu2) -> Vec<String> {
    f.log.lock().unwrap_or_else(|e| e.into_inner()).clone()
}

fn get(f: &Fmu2, vr: u32) -> f64 {
    let mut x = f64::NAN;
    // SAFETY: a live instance, one reference and one value.
    assert_eq!(unsafe { fmi2GetReal(f.c, &vr, 1, &mut x) }, OK, "{}", last(&f.log));
    x
}

fn set(f: &Fmu2, vr: u32, x: f64) -> i32 {
    // SAFETY: as for `get`.
    unsafe { fmi2SetReal(f.c, &vr, 1, &x) }
}

fn derivative(f: &Fmu2, vrs: &[u32], orders: &[i32], values: &[f64]) -> i32 {
    // SAFETY: three arrays of vrs.len() elements.
    unsafe { fmi2SetRealInputDerivatives(f.c, vrs.as_ptr(), vrs.len(), orders.as_ptr(), values.as_ptr()) }
}

fn step(f: &Fmu2, t: f64, h: f64) -> i32 {
    // SAFETY: a live instance.
    unsafe { fmi2DoStep(f.c, t, h, 1) }
}

#[test]
fn a_tolerance_outside_the_models_range_is_clamped_into_it_with_a_warning() {
    for (tolerance, status) in [(0.5, WARNING), (1e-12, WARNING), (1e-6, OK)] {
        let f = Fmu2::new(1, false);
        // SAFETY: a live instance.
        assert_eq!(unsafe { fmi2SetupExperiment(f.c, 1, tolerance, 0.0, 0, 0.0) }, status, "{tolerance}: {}", last(&f.log));
        if status == WARNING {
            let clamped = tolerance.clamp(1e-10, 1e-2);
            let want = format!("fmi2SetupExperiment: tolerance = {} lies outside the range the solver accepts, [1e-10, 0.01]; {} is used", G(tolerance), G(clamped));
            assert_eq!(last(&f.log), want);
        }
    }
}

#[test]
fn an_input_derivative_is_followed_over_the_step_until_the_input_is_set_again() {
    let f = Fmu2::new(1, true);
    // u(t) = 1 + 2·t from t = 0: x(0.5) = 0.5 + 2·0.5²/2 = 0.75
    assert_eq!(set(&f, U, 1.0), OK);
    assert_eq!(derivative(&f, &[U], &[1], &[2.0]), OK, "{}", last(&f.log));
    assert_eq!(step(&f, 0.0, 0.5), OK, "{}", last(&f.log));
    assert!((get(&f, X) - 0.75).abs() < 1e-15, "{}", get(&f, X));
    // not given again: it lasts over the next step, x(1) = 1 + 1 = 2
    assert_eq!(step(&f, 0.5, 0.5), OK);
    assert!((get(&f, X) - 2.0).abs() < 1e-15, "{}", get(&f, X));
    // u set again without a derivative: held, x(1.5) = 2 + 3·0.5
    assert_eq!(set(&f, U, 3.0), OK);
    assert_eq!(step(&f, 1.0, 0.5), OK);
    assert!((get(&f, X) - 3.5).abs() < 1e-15, "{}", get(&f, X));
}

#[test]
fn a_derivative_of_anything_but_an_input_or_of_order_below_1_is_refused_by_name() {
    let refused = [(X, 1, 1.0, "x is an output, not an input"), (U, 0, 1.0, "derivative order 0 of u must be >= 1"), (7, 1, 1.0, "value reference 7 is not a variable of Ramp")];
    for (vr, order, value, why) in refused {
        let f = Fmu2::new(1, true);
        // a good derivative first: the call is refused as a whole
        assert_eq!(derivative(&f, &[U, vr], &[1, order], &[5.0, value]), ERROR, "{why}");
        assert_eq!(last(&f.log), format!("fmi2SetRealInputDerivatives: {why}"));
    }
}

#[test]
fn a_derivative_the_model_does_not_use_is_ignored_with_a_warning() {
    let f = Fmu2::new(1, true);
    assert_eq!(set(&f, U, 1.0), OK);
    assert_eq!(derivative(&f, &[U, U], &[1, 2], &[2.0, 7.0]), WARNING);
    assert_eq!(last(&f.log), "fmi2SetRealInputDerivatives: the order-2 derivative of u is not used by the model and is ignored");
    assert_eq!(step(&f, 0.0, 0.5), OK);
    assert!((get(&f, X) - 0.75).abs() < 1e-15, "the first derivative is used: {}", get(&f, X));
}

#[test]
fn values_checked_at_use_are_stored_as_set_and_refused_when_used() {
    let f = Fmu2::new(1, false);
    // SAFETY: a live instance.
    unsafe { assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), OK) };
    assert_eq!(set(&f, X0, 20.0), OK, "{}", last(&f.log));
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: a live instance and a state pointer it fills.
    unsafe {
        // a state holding it, saved before initialisation, is one this FMU saved: restored
        assert_eq!(fmi2GetFMUstate(f.c, &mut s), OK);
        assert_eq!(fmi2SetFMUstate(f.c, s), OK, "{}", last(&f.log));
        assert_eq!(fmi2EnterInitializationMode(f.c), OK);
        assert_eq!(get(&f, X0), 20.0);
        assert_eq!(fmi2ExitInitializationMode(f.c), ERROR);
    }
    assert!(last(&f.log).contains("x0 = 20 is refused: it must lie in [-10, 10]"), "{}", last(&f.log));
    // a non-finite input is stored, and refused by the step, which changes nothing
    let f = Fmu2::new(1, true);
    assert_eq!(set(&f, U, f64::NAN), OK);
    assert_eq!(get(&f, U).to_bits(), f64::NAN.to_bits());
    assert_eq!(step(&f, 0.0, 0.1), ERROR);
    assert_eq!(last(&f.log), "fmi2DoStep: u = NaN is not a finite number; the step is refused and the state is unchanged at t = 0 s");
    assert_eq!(get(&f, X), 0.0);
    // and so is a non-finite input derivative
    let f = Fmu2::new(1, true);
    assert_eq!(derivative(&f, &[U], &[1], &[f64::INFINITY]), OK);
    assert_eq!(step(&f, 0.0, 0.1), ERROR);
    assert_eq!(last(&f.log), "fmi2DoStep: the derivative of u = inf is not a finite number; the step is refused and the state is unchanged at t = 0 s");
    assert_eq!(get(&f, X), 0.0);
}

#[test]
fn model_exchange_names_the_states_and_logs_the_event_update() {
    let f = Fmu2::new(0, true);
    let mut info = unsafe { std::mem::zeroed() };
    // SAFETY: a live instance, arrays of NX = 1 element, an event info to fill.
    unsafe {
        assert_eq!(fmi2NewDiscreteStates(f.c, &mut info), OK);
        assert_eq!(fmi2EnterContinuousTimeMode(f.c), OK);
        assert_eq!(fmi2SetContinuousStates(f.c, [f64::INFINITY].as_ptr(), 1), DISCARD);
        assert_eq!(last(&f.log), "fmi2SetContinuousStates: x = inf is not a finite number; the continuous states are unchanged");
        assert_eq!(fmi2SetContinuousStates(f.c, [1.5].as_ptr(), 1), OK);
        assert_eq!(fmi2EnterEventMode(f.c), OK);
        assert_eq!(fmi2NewDiscreteStates(f.c, &mut info), WARNING);
    }
    assert_eq!(info.terminateSimulation, 1);
    let log = messages(&f);
    let n = log.len();
    assert_eq!(log[n - 2], "x reached 1 at t = 0 s");
    assert_eq!(log[n - 1], "fmi2NewDiscreteStates: x = 1.5 is past 1: the simulation ends");
}
