//! A panic in any part of any model never crosses the C boundary: the core's ABIs contain
//! it. `Brittle`, a model of one decaying state, panics in the callback the test arms; each
//! callback the generic instance calls is armed in turn, through the FMI 2.0 and FMI 3.0
//! functions that reach it, in co-simulation and model exchange. Each time: the call returns
//! Fatal (instantiation NULL), the message names the function and says "internal error", the
//! instance refuses further work and can be freed, and another instance keeps stepping.

#![allow(non_snake_case)]

use fmu_common::c_api::fmi2FMUstate;
use fmu_common::fmi3::fmi3Instance;
use fmu_common::model::{BaseType, Causality, Context, Fault, Initialized, Model, StepFailure, Var};
use fmu_common::persist::{Persist, Reader, Refused, Writer};
use fmu_common::state_machine::{Interface, Standard};
use fmu_common::status::Status;
use std::ffi::{c_char, c_int, c_void, CString};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

const OK: i32 = 0;
const ERROR: i32 = 3;
const FATAL: i32 = 4;
const GUID: &str = "{brittle-model-of-the-core-tests}";
/// The value references of k, u and y.
const K: u32 = 0;
const U: u32 = 1;
const Y: u32 = 2;

/// The model callback that panics, if any (process-wide: the tests take turns on `SERIAL`).
static ARMED: Mutex<Option<&'static str>> = Mutex::new(None);
static SERIAL: Mutex<()> = Mutex::new(());
/// How many injected panics were raised.
static TRIPS: AtomicUsize = AtomicUsize::new(0);

fn trip(callback: &'static str) {
    if *ARMED.lock().unwrap_or_else(|e| e.into_inner()) == Some(callback) {
        TRIPS.fetch_add(1, Ordering::SeqCst);
        panic!("injected in {callback}");
    }
}

fn arm(callback: Option<&'static str>) {
    *ARMED.lock().unwrap_or_else(|e| e.into_inner()) = callback;
}

/// ẋ = −k·x + u, y = x; k a parameter (vr 0), u an input (vr 1), y an output (vr 2); one
/// event indicator, x itself.
struct Brittle {
    k: f64,
    u: f64,
    x: f64,
}

impl Clone for Brittle {
    fn clone(&self) -> Self {
        trip("clone");
        Brittle { k: self.k, u: self.u, x: self.x }
    }
}

impl Drop for Brittle {
    fn drop(&mut self) {
        trip("drop");
    }
}

impl Persist for Brittle {
    fn write(&self, w: &mut Writer) {
        trip("write");
        [self.k, self.u, self.x].iter().for_each(|v| v.write(w));
    }
    fn read(r: &mut Reader<'_>) -> Result<Self, Refused> {
        trip("read");
        Ok(Brittle { k: f64::read(r)?, u: f64::read(r)?, x: f64::read(r)? })
    }
}

struct Never;

impl Fault for Never {
    fn status(&self) -> Status {
        Status::Error
    }
    fn describe(&self, _: Standard) -> String {
        String::new()
    }
}

impl Model for Brittle {
    const NAME: &'static str = "Brittle";
    const INSTANCE_MAGIC: u64 = 0x4272_6974_746c_6549;
    const STATE_MAGIC: u64 = 0x4272_6974_746c_6553;
    const FORMAT_MAGIC: &'static [u8; 8] = b"Brittle1";
    const FORMAT_VERSION: u32 = 1;
    const NX: usize = 1;
    const NZ: usize = 1;
    type Error = Never;

    fn guid() -> &'static str {
        GUID
    }
    fn interfaces() -> &'static [Interface] {
        &[Interface::ModelExchange, Interface::CoSimulation]
    }
    fn new() -> Self {
        trip("new");
        Brittle { k: 1.0, u: 0.0, x: 1.0 }
    }
    fn variable(vr: u32) -> Option<Var> {
        let causality = [Causality::Parameter, Causality::Input, Causality::Output].get(vr as usize)?;
        Some(Var { base: BaseType::Real, causality: *causality, range: (vr == 0).then_some((0.0, 1e3)), enumeration: false })
    }
    fn name(vr: u32) -> String {
        ["k", "u", "y"].get(vr as usize).map_or_else(String::new, |n| n.to_string())
    }
    fn value_references() -> impl Iterator<Item = u32> {
        0..3
    }
    fn get_real(&mut self, _: &Context, vrs: &[u32], values: &mut [f64]) -> Result<(), Never> {
        trip("get_real");
        for (&vr, v) in vrs.iter().zip(values) {
            *v = [self.k, self.u, self.x][vr as usize];
        }
        Ok(())
    }
    fn set_real(&mut self, _: &Context, vrs: &[u32], values: &[f64]) {
        trip("set_real");
        for (&vr, &v) in vrs.iter().zip(values) {
            if vr == 0 {
                self.k = v;
            } else {
                self.u = v;
            }
        }
    }
    fn initialize(&mut self, _: &Context) -> Result<Initialized, Never> {
        trip("initialize");
        Ok(Initialized { summary: "initialised".into(), warnings: vec![] })
    }
    fn step(&mut self, _from: f64, _to: f64, h: f64) -> Result<(), StepFailure<Never>> {
        trip("step");
        // one explicit Euler step: what the model computes does not matter here
        self.x += h * (self.u - self.k * self.x);
        Ok(())
    }
    fn check(&self, _: &Context) -> Result<(), String> {
        trip("check");
        Ok(())
    }
    fn continuous_states(&mut self, _: &Context, x: &mut [f64]) -> Result<(), Self::Error> {
        trip("continuous_states");
        x[0] = self.x;
        Ok(())
    }
    fn set_continuous_states(&mut self, x: &[f64]) {
        trip("set_continuous_states");
        self.x = x[0];
    }
    fn derivatives(&mut self, _: &Context, dx: &mut [f64]) -> Result<(), Never> {
        trip("derivatives");
        dx[0] = -self.k * self.x + self.u;
        Ok(())
    }
    fn event_indicators(&mut self, _: &Context, z: &mut [f64]) -> Result<(), Never> {
        trip("event_indicators");
        z[0] = self.x;
        Ok(())
    }
    fn nominals(&self, x: &mut [f64]) {
        trip("nominals");
        x.fill(1.0);
    }
    fn update_discrete_states(&mut self, _: &Context) -> Result<fmu_common::model::EventUpdate, Never> {
        trip("update_discrete_states");
        Ok(Default::default())
    }
}

fmu_common::export_fmi2!(Brittle);
fmu_common::export_fmi3!(Brittle);

// ---- an importer ----------------------------------------------------------------------

mod common;
use common::{last, record3, Fmu2, Log};

/// What the instance answers after a panic: it refuses further work.
fn poisoned2(f: &Fmu2, interface: c_int) -> i32 {
    let mut dx = [0.0];
    // SAFETY: a live instance and an array of NX elements.
    unsafe {
        if interface == 1 {
            fmi2DoStep(f.c, 0.0, 0.01, 1)
        } else {
            fmi2GetDerivatives(f.c, dx.as_mut_ptr(), 1)
        }
    }
}

type Call2 = fn(&Fmu2) -> i32;

/// (model callback, the FMI 2.0 function that reaches it, fmuType, initialised, the call).
fn fmi2_calls() -> Vec<(&'static str, &'static str, c_int, bool, Call2)> {
    vec![
        ("set_real", "fmi2SetReal", 1, false, |f| unsafe { fmi2SetReal(f.c, &K, 1, &2.0) }),
        ("initialize", "fmi2ExitInitializationMode", 1, false, |f| unsafe {
            fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0);
            fmi2EnterInitializationMode(f.c);
            fmi2ExitInitializationMode(f.c)
        }),
        ("get_real", "fmi2GetReal", 1, true, |f| unsafe { fmi2GetReal(f.c, &Y, 1, &mut 0.0) }),
        ("set_real", "fmi2SetReal", 1, true, |f| unsafe { fmi2SetReal(f.c, &U, 1, &0.5) }),
        ("step", "fmi2DoStep", 1, true, |f| unsafe { fmi2DoStep(f.c, 0.0, 0.01, 1) }),
        ("clone", "fmi2GetFMUstate", 1, true, |f| unsafe { fmi2GetFMUstate(f.c, &mut std::ptr::null_mut()) }),
        ("check", "fmi2SetFMUstate", 1, true, |f| unsafe {
            let mut s: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(fmi2GetFMUstate(f.c, &mut s), OK);
            arm(Some("check"));
            fmi2SetFMUstate(f.c, s)
        }),
        ("write", "fmi2SerializedFMUstateSize", 1, true, |f| unsafe {
            let mut s: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(fmi2GetFMUstate(f.c, &mut s), OK);
            arm(Some("write"));
            fmi2SerializedFMUstateSize(f.c, s, &mut 0)
        }),
        ("read", "fmi2DeSerializeFMUstate", 1, true, |f| unsafe {
            let (mut s, mut size): (fmi2FMUstate, usize) = (std::ptr::null_mut(), 0);
            assert_eq!(fmi2GetFMUstate(f.c, &mut s), OK);
            assert_eq!(fmi2SerializedFMUstateSize(f.c, s, &mut size), OK);
            let mut bytes = vec![0 as c_char; size];
            assert_eq!(fmi2SerializeFMUstate(f.c, s, bytes.as_mut_ptr(), size), OK);
            arm(Some("read"));
            fmi2DeSerializeFMUstate(f.c, bytes.as_ptr(), size, &mut std::ptr::null_mut())
        }),
        ("derivatives", "fmi2GetDerivatives", 0, true, |f| unsafe { fmi2GetDerivatives(f.c, [0.0].as_mut_ptr(), 1) }),
        ("event_indicators", "fmi2GetEventIndicators", 0, true, |f| unsafe { fmi2GetEventIndicators(f.c, [0.0].as_mut_ptr(), 1) }),
        ("continuous_states", "fmi2GetContinuousStates", 0, true, |f| unsafe { fmi2GetContinuousStates(f.c, [0.0].as_mut_ptr(), 1) }),
        ("nominals", "fmi2GetNominalsOfContinuousStates", 0, true, |f| unsafe { fmi2GetNominalsOfContinuousStates(f.c, [0.0].as_mut_ptr(), 1) }),
        ("set_continuous_states", "fmi2SetContinuousStates", 0, true, |f| unsafe {
            fmi2EnterContinuousTimeMode(f.c);
            arm(Some("set_continuous_states"));
            fmi2SetContinuousStates(f.c, [0.5].as_ptr(), 1)
        }),
        ("update_discrete_states", "fmi2NewDiscreteStates", 0, true, |f| unsafe {
            let mut info = std::mem::zeroed();
            fmi2NewDiscreteStates(f.c, &mut info)
        }),
    ]
}

#[test]
fn a_panic_in_any_model_callback_is_contained_by_the_fmi2_functions() {
    let _turn = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    std::panic::set_hook(Box::new(|_| {})); // keep the expected panics quiet
    let other = Fmu2::new(1, true);
    let mut t_other = 0.0;
    for (callback, function, interface, init, call) in fmi2_calls() {
        let f = Fmu2::new(interface, init);
        arm(Some(callback));
        let status = call(&f);
        arm(None);
        assert_eq!(status, FATAL, "{callback} through {function}: {}", last(&f.log));
        let message = last(&f.log);
        assert!(message.contains("internal error") && message.contains(function), "{callback}: {message}");
        assert_eq!(poisoned2(&f, interface), ERROR, "{callback}: a poisoned instance refuses further work");
        // SAFETY: a live instance.
        assert_eq!(unsafe { fmi2GetReal(other.c, &Y, 1, &mut 0.0) }, OK, "{callback}: the other instance reads");
        assert_eq!(unsafe { fmi2DoStep(other.c, t_other, 0.01, 1) }, OK, "{callback}: the other instance steps");
        t_other += 0.01;
    }
    // instantiation and freeing
    arm(Some("new"));
    let (name, guid) = (CString::new("brittle").unwrap(), CString::new(GUID).unwrap());
    // SAFETY: valid strings; no callbacks are needed to be refused.
    let c = unsafe { fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), std::ptr::null(), &*other.callbacks, 0, 1) };
    arm(None);
    assert!(c.is_null(), "a panic in the model's construction: no instance");
    let f = Fmu2::new(1, true);
    let trips = TRIPS.load(Ordering::SeqCst);
    arm(Some("drop"));
    drop(f); // fmi2FreeInstance, the model's drop panics inside
    arm(None);
    assert_eq!(TRIPS.load(Ordering::SeqCst), trips + 1, "fmi2FreeInstance dropped the model");
    assert_eq!(unsafe { fmi2DoStep(other.c, t_other, 0.01, 1) }, OK);
    let _ = std::panic::take_hook();
}

// ---- FMI 3.0 --------------------------------------------------------------------------

/// An FMI 3.0 instance, initialised at t = 0 (model exchange left in event mode).
struct Fmu3 {
    c: fmi3Instance,
    log: Box<Log>,
}

impl Fmu3 {
    fn new(co_simulation: bool) -> Fmu3 {
        let log: Box<Log> = Box::default();
        let env = &*log as *const Log as *mut c_void;
        let (name, token) = (CString::new("brittle").unwrap(), CString::new(GUID).unwrap());
        let null = std::ptr::null();
        // SAFETY: valid strings and a logger that outlives the instance.
        let c = unsafe {
            if co_simulation {
                fmi3InstantiateCoSimulation(name.as_ptr(), token.as_ptr(), null, 0, 1, 0, 0, std::ptr::null(), 0, env, Some(record3), None)
            } else {
                fmi3InstantiateModelExchange(name.as_ptr(), token.as_ptr(), null, 0, 1, env, Some(record3))
            }
        };
        assert!(!c.is_null());
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi3ExitInitializationMode(c), OK);
        }
        Fmu3 { c, log }
    }

    fn step(&self, t: f64) -> i32 {
        let (mut a, mut b, mut c, mut last) = (0, 0, 0, 0.0);
        // SAFETY: a live co-simulation instance.
        unsafe { fmi3DoStep(self.c, t, 0.01, 1, &mut a, &mut b, &mut c, &mut last) }
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { fmi3FreeInstance(self.c) }
    }
}

#[test]
fn a_panic_in_any_model_callback_is_contained_by_the_fmi3_functions() {
    type Call3 = fn(&Fmu3) -> i32;
    let _turn = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    std::panic::set_hook(Box::new(|_| {}));
    let other = Fmu3::new(true);
    let mut t_other = 0.0;
    let calls: Vec<(&str, &str, bool, Call3)> = vec![
        ("step", "fmi3DoStep", true, |f| f.step(0.0)),
        ("get_real", "fmi3GetFloat64", true, |f| unsafe { fmi3GetFloat64(f.c, &Y, 1, &mut 0.0, 1) }),
        ("set_real", "fmi3SetFloat64", true, |f| unsafe { fmi3SetFloat64(f.c, &U, 1, &0.5, 1) }),
        ("clone", "fmi3GetFMUState", true, |f| unsafe { fmi3GetFMUState(f.c, &mut std::ptr::null_mut()) }),
        ("update_discrete_states", "fmi3UpdateDiscreteStates", false, |f| {
            let (mut a, mut b, mut c, mut d, mut e, mut t) = (0, 0, 0, 0, 0, 0.0);
            unsafe { fmi3UpdateDiscreteStates(f.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t) }
        }),
        ("derivatives", "fmi3GetContinuousStateDerivatives", false, |f| unsafe {
            assert_eq!(fmi3EnterContinuousTimeMode(f.c), OK);
            arm(Some("derivatives"));
            fmi3GetContinuousStateDerivatives(f.c, [0.0].as_mut_ptr(), 1)
        }),
        ("event_indicators", "fmi3GetEventIndicators", false, |f| unsafe { fmi3GetEventIndicators(f.c, [0.0].as_mut_ptr(), 1) }),
    ];
    for (callback, function, co_simulation, call) in calls {
        let f = Fmu3::new(co_simulation);
        arm(Some(callback));
        let status = call(&f);
        arm(None);
        assert_eq!(status, FATAL, "{callback} through {function}: {}", last(&f.log));
        let message = last(&f.log);
        assert!(message.contains("internal error") && message.contains(function) && !message.contains("fmi2"), "{callback}: {message}");
        // SAFETY: a live instance.
        let refused = if co_simulation { f.step(0.0) } else { unsafe { fmi3GetContinuousStates(f.c, [0.0].as_mut_ptr(), 1) } };
        assert_eq!(refused, ERROR, "{callback}: a poisoned instance refuses further work");
        assert_eq!(other.step(t_other), OK, "{callback}: the other instance steps");
        t_other += 0.01;
    }
    arm(Some("new"));
    let (name, token) = (CString::new("brittle").unwrap(), CString::new(GUID).unwrap());
    let null = std::ptr::null();
    // SAFETY: valid strings.
    let c = unsafe { fmi3InstantiateCoSimulation(name.as_ptr(), token.as_ptr(), null, 0, 1, 0, 0, std::ptr::null(), 0, std::ptr::null_mut(), None, None) };
    arm(None);
    assert!(c.is_null(), "a panic in the model's construction: no instance");
    let f = Fmu3::new(true);
    let trips = TRIPS.load(Ordering::SeqCst);
    arm(Some("drop"));
    drop(f);
    arm(None);
    assert_eq!(TRIPS.load(Ordering::SeqCst), trips + 1, "fmi3FreeInstance dropped the model");
    assert_eq!(other.step(t_other), OK);
    let _ = std::panic::take_hook();
}
