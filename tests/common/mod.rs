//! In-process driver of the C ABI for the Rust tests: instantiates through fmi2Instantiate
//! with a logger that records every message.

#![allow(dead_code)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::Mutex;
use tracked_station::fmi::fmi2::ffi::*;
use tracked_station::fmi::fmi2::model_description::guid;
use tracked_station::fmi::variables::vr_of;

pub type Log = Mutex<Vec<(i32, String, String)>>;

/// Records (status, category, message). The FMU passes its message as a printf format with
/// no conversions; it is stored as received.
unsafe extern "C" fn record(env: *mut c_void, _name: *const c_char, status: c_int, category: *const c_char, message: *const c_char) {
    let log = unsafe { &*(env as *const Log) };
    let cat = unsafe { CStr::from_ptr(category) }.to_string_lossy().into_owned();
    let msg = unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned();
    log.lock().unwrap().push((status, cat, msg));
}

/// The logger as FMI declares it. A variadic function cannot be defined in stable Rust;
/// on the x86-64 System V ABI a non-variadic function with the fixed arguments is called
/// correctly through a variadic pointer (the callee never reads the variadic part).
pub fn logger() -> fmi2CallbackLogger {
    unsafe { std::mem::transmute::<unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char), fmi2CallbackLogger>(record) }
}

pub struct Fmu {
    pub c: fmi2Component,
    pub log: Box<Log>,
    _callbacks: Box<fmi2CallbackFunctions>,
}

pub const OK: i32 = 0;
pub const WARNING: i32 = 1;
pub const DISCARD: i32 = 2;
pub const ERROR: i32 = 3;
pub const FATAL: i32 = 4;

pub fn vr(name: &str) -> u32 {
    vr_of(name).unwrap_or_else(|| panic!("no variable {name}"))
}

impl Fmu {
    pub fn instantiate_with(name: &str, guid_text: &str) -> (fmi2Component, Box<Log>, Box<fmi2CallbackFunctions>) {
        Self::instantiate_as(name, guid_text, 1)
    }

    /// Instantiate as fmuType 0 (model exchange) or 1 (co-simulation).
    pub fn instantiate_as(name: &str, guid_text: &str, fmu_type: c_int) -> (fmi2Component, Box<Log>, Box<fmi2CallbackFunctions>) {
        let log: Box<Log> = Box::new(Mutex::new(vec![]));
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(logger()),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*log as *const Log as *mut c_void,
        });
        let n = CString::new(name).unwrap();
        let g = CString::new(guid_text).unwrap();
        let c = unsafe { fmi2Instantiate(n.as_ptr(), fmu_type, g.as_ptr(), std::ptr::null(), &*callbacks, 0, 1) };
        (c, log, callbacks)
    }

    pub fn new() -> Fmu {
        let (c, log, cb) = Self::instantiate_with("test", guid());
        assert!(!c.is_null());
        Fmu { c, log, _callbacks: cb }
    }

    /// A model-exchange instance.
    pub fn new_me() -> Fmu {
        let (c, log, cb) = Self::instantiate_as("test", guid(), 0);
        assert!(!c.is_null());
        Fmu { c, log, _callbacks: cb }
    }

    /// A model-exchange instance with parameters set, initialised at t = 0, after the
    /// initial event update, in Continuous-Time Mode.
    pub fn started_me(reals: &[(&str, f64)], ints: &[(&str, i32)]) -> Fmu {
        let f = Fmu::new_me();
        assert_eq!(f.setup(None, 0.0, None), OK);
        for (n, v) in reals {
            assert_eq!(f.set_real(n, *v), OK, "set {n}");
        }
        for (n, v) in ints {
            assert_eq!(f.set_int(n, *v), OK, "set {n}");
        }
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK, "{:?}", f.messages());
        let mut info = EventInfo::default();
        assert_eq!(unsafe { fmi2NewDiscreteStates(f.c, &mut info.0) }, OK);
        assert_eq!(unsafe { fmi2EnterContinuousTimeMode(f.c) }, OK);
        f
    }

    /// Instantiate, set parameters, initialise at t = 0 with a tolerance.
    pub fn started(reals: &[(&str, f64)], ints: &[(&str, i32)], tolerance: Option<f64>) -> Fmu {
        let f = Fmu::new();
        assert_eq!(f.setup(tolerance, 0.0, None), OK);
        for (n, v) in reals {
            assert_eq!(f.set_real(n, *v), OK, "set {n}");
        }
        for (n, v) in ints {
            assert_eq!(f.set_int(n, *v), OK, "set {n}");
        }
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK, "{:?}", f.messages());
        f
    }

    pub fn setup(&self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> i32 {
        unsafe { fmi2SetupExperiment(self.c, tolerance.is_some() as i32, tolerance.unwrap_or(0.0), start, stop.is_some() as i32, stop.unwrap_or(0.0)) }
    }

    pub fn set_real(&self, name: &str, v: f64) -> i32 {
        let r = vr(name);
        unsafe { fmi2SetReal(self.c, &r, 1, &v) }
    }

    pub fn set_int(&self, name: &str, v: i32) -> i32 {
        let r = vr(name);
        unsafe { fmi2SetInteger(self.c, &r, 1, &v) }
    }

    pub fn real(&self, name: &str) -> f64 {
        let r = vr(name);
        let mut v = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &r, 1, &mut v) }, OK, "get {name}: {:?}", self.messages());
        v
    }

    pub fn reals(&self, names: &[&str]) -> Vec<f64> {
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        let mut v = vec![f64::NAN; vrs.len()];
        assert_eq!(unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) }, OK);
        v
    }

    pub fn step(&self, t: f64, h: f64) -> i32 {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }

    pub fn messages(&self) -> Vec<(i32, String, String)> {
        self.log.lock().unwrap().clone()
    }

    pub fn last_message(&self) -> String {
        self.messages().last().map(|m| m.2.clone()).unwrap_or_default()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}

/// fmi2EventInfo with a Default.
pub struct EventInfo(pub fmi2EventInfo);

impl Default for EventInfo {
    fn default() -> Self {
        EventInfo(fmi2EventInfo {
            newDiscreteStatesNeeded: 0,
            terminateSimulation: 0,
            nominalsOfContinuousStatesChanged: 0,
            valuesOfContinuousStatesChanged: 0,
            nextEventTimeDefined: 0,
            nextEventTime: 0.0,
        })
    }
}

/// `max` that keeps a NaN (f64::max drops it): a non-finite error must fail its bound.
pub trait Worst {
    fn worst(self, x: f64) -> f64;
}

impl Worst for f64 {
    fn worst(self, x: f64) -> f64 {
        if x.is_nan() || x > self {
            x
        } else {
            self
        }
    }
}

/// The station as the test kit's families and fuzzers see it: a parameter with its range,
/// an input, a few state outputs, and a step.
pub fn fixture() -> fmi_testkit::Fixture {
    fmi_testkit::Fixture {
        guid: guid().to_string(),
        // arm.length, in [0.001, 10] m
        parameter: (vr("arm.length"), 0.45, 20.0),
        input: vr("road.zIn"),
        outputs: ["hull.z", "hull.v", "arm.angle", "arm.angularVelocity", "energy.dissipated"].map(vr).to_vec(),
        parameters: vec![(vr("init.hullOffset"), 0.02)],
        step: 1e-3,
        drive: |_| vec![],
    }
}
