//! An importer of the test models, over the FMI 2.0 functions the test crate exports
//! (`export_fmi2!` at its root, with its model's `GUID`): the logger, which records every
//! message, and an instance freed when dropped.

#![allow(dead_code)]

use crate::{fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2FreeInstance, fmi2Instantiate, fmi2SetupExperiment};
use fmu_common::c_api::{fmi2CallbackFunctions, fmi2CallbackLogger, fmi2Component};
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::Mutex;

pub const OK: i32 = 0;

pub type Log = Mutex<Vec<String>>;

pub unsafe extern "C" fn record2(env: *mut c_void, _name: *const c_char, _status: c_int, _category: *const c_char, message: *const c_char) {
    // SAFETY: env is the instance's Log, message a NUL-terminated string.
    let (log, text) = unsafe { (&*(env as *const Log), CStr::from_ptr(message).to_string_lossy().into_owned()) };
    log.lock().unwrap_or_else(|e| e.into_inner()).push(text);
}

pub unsafe extern "C" fn record3(env: *mut c_void, _status: c_int, _category: *const c_char, message: *const c_char) {
    // SAFETY: as for record2.
    unsafe { record2(env, std::ptr::null(), 0, std::ptr::null(), message) }
}

/// The logger as FMI 2.0 declares it (variadic); the callee never reads the variadic part.
pub fn logger2() -> fmi2CallbackLogger {
    type Fixed = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);
    // SAFETY: see above.
    unsafe { std::mem::transmute::<Fixed, fmi2CallbackLogger>(record2) }
}

pub fn last(log: &Log) -> String {
    log.lock().unwrap_or_else(|e| e.into_inner()).last().cloned().unwrap_or_default()
}

/// An FMI 2.0 instance (fmuType 0 model exchange, 1 co-simulation), initialised at t = 0
/// unless `init` is false.
pub struct Fmu2 {
    pub c: fmi2Component,
    pub log: Box<Log>,
    pub callbacks: Box<fmi2CallbackFunctions>,
}

impl Fmu2 {
    pub fn new(fmu_type: c_int, init: bool) -> Fmu2 {
        let log: Box<Log> = Box::default();
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(logger2()),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*log as *const Log as *mut c_void,
        });
        let (name, guid) = (CString::new("test").unwrap(), CString::new(crate::GUID).unwrap());
        // SAFETY: valid strings and callbacks that outlive the instance.
        let c = unsafe { fmi2Instantiate(name.as_ptr(), fmu_type, guid.as_ptr(), std::ptr::null(), &*callbacks, 0, 1) };
        assert!(!c.is_null());
        let f = Fmu2 { c, log, callbacks };
        if init {
            // SAFETY: a live instance.
            unsafe {
                assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
                assert_eq!(fmi2EnterInitializationMode(c), OK);
                assert_eq!(fmi2ExitInitializationMode(c), OK, "{}", last(&f.log));
            }
        }
        f
    }
}

impl Drop for Fmu2 {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { fmi2FreeInstance(self.c) }
    }
}
