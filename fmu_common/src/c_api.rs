//! The C side of FMI 2.0 that every FMU of the workspace shares: the platform types, the
//! callback structures, the importer's logger, the argument checks and the panic guard.

#![allow(unsafe_code)]
#![allow(non_snake_case, non_camel_case_types)]

use crate::status::{Failure, LogSink, Status};
use libc::{c_char, c_int, c_uint, c_void, size_t};
use std::ffi::CString;
use std::panic::{catch_unwind, AssertUnwindSafe};

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2String = *const c_char;
pub type fmi2Byte = c_char;
pub type fmi2Status = c_int;

/// `fmi2CallbackLogger`: the message is a printf format, followed by its arguments.
pub type fmi2CallbackLogger = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);

/// `fmi2EventInfo`, filled by fmi2NewDiscreteStates.
#[repr(C)]
pub struct fmi2EventInfo {
    pub newDiscreteStatesNeeded: fmi2Boolean,
    pub terminateSimulation: fmi2Boolean,
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    pub nextEventTimeDefined: fmi2Boolean,
    pub nextEventTime: fmi2Real,
}

/// `fmi2CallbackFunctions`, received by pointer.
#[repr(C)]
pub struct fmi2CallbackFunctions {
    pub logger: Option<fmi2CallbackLogger>,
    pub allocateMemory: Option<unsafe extern "C" fn(size_t, size_t) -> *mut c_void>,
    pub freeMemory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub stepFinished: Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// The importer's logger and environment, carried into the safe sink.
pub struct Logger {
    pub callback: fmi2CallbackLogger,
    pub environment: fmi2ComponentEnvironment,
    pub name: CString,
}

// SAFETY: the environment pointer is only handed back to the importer's own callback; FMI
// lets an instance be used from any thread as long as calls to it are not concurrent.
unsafe impl Send for Logger {}

/// The message as a printf format that prints itself: `%` doubled; `#` doubled because
/// FMI reads `#r12#` as a variable reference; NUL bytes dropped.
pub fn escape(message: &str) -> CString {
    let mut s = String::with_capacity(message.len() + 8);
    for ch in message.chars() {
        match ch {
            '%' => s.push_str("%%"),
            '#' => s.push_str("##"),
            '\0' => {}
            c => s.push(c),
        }
    }
    CString::new(s).unwrap_or_default()
}

impl Logger {
    fn emit(&self, status: Status, category: &str, message: &str) {
        let category = CString::new(category).unwrap_or_default();
        let message = escape(message);
        // SAFETY: the callback comes from the importer's fmi2CallbackFunctions; all string
        // arguments are valid NUL-terminated strings that outlive the call, and the format
        // has no conversion left, so no variadic argument is read.
        unsafe { (self.callback)(self.environment, self.name.as_ptr(), status as c_int, category.as_ptr(), message.as_ptr()) }
    }
}

/// The safe sink that instances log through.
pub fn sink(logger: Logger) -> LogSink {
    Box::new(move |status: Status, category: &str, message: &str| logger.emit(status, category, message))
}

pub fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>().map(|s| s.to_string()).or_else(|| p.downcast_ref::<String>().cloned()).unwrap_or_else(|| "unknown panic".into())
}

pub fn ok(r: Result<(), Failure>) -> Result<Status, Failure> {
    r.map(|()| Status::Ok)
}

pub fn null_argument(what: &str) -> Failure {
    Failure::new(Status::Error, format!("{what} is NULL"))
}

/// A slice from a C array, or an error naming the argument when it is NULL with n > 0.
///
/// # Safety
/// `p` must be NULL or point to `n` valid elements.
pub unsafe fn slice<'a, T>(p: *const T, n: size_t, what: &str) -> Result<&'a [T], Failure> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(null_argument(what));
    }
    // SAFETY: p points to n elements per the contract.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// # Safety
/// `p` must be NULL or point to `n` writable elements.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: size_t, what: &str) -> Result<&'a mut [T], Failure> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(null_argument(what));
    }
    // SAFETY: p points to n writable elements per the contract.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// Run one call on a live instance under a panic guard: `body`'s status, or fmi2Fatal
/// after a panic, when `poison` marks the instance (itself guarded) with the panic's text;
/// `name` gives the function's name for that text (looked up only then).
pub fn guarded<I>(inst: &mut I, name: impl FnOnce(&I) -> &'static str, body: impl FnOnce(&mut I) -> Result<Status, Status>, poison: impl FnOnce(&mut I, &str)) -> fmi2Status {
    match catch_unwind(AssertUnwindSafe(|| body(inst))) {
        Ok(Ok(status)) | Ok(Err(status)) => status as fmi2Status,
        Err(p) => {
            let text = format!("{}: internal error ({}); the instance can only be freed", name(inst), panic_text(&*p));
            let _ = catch_unwind(AssertUnwindSafe(|| poison(inst, &text)));
            Status::Fatal as fmi2Status
        }
    }
}

/// What an `fmi2FMUstate` points to: a snapshot of an instance, tagged with its FMU's magic
/// number so that a live pointer of another kind is recognised.
pub struct StateBox<S> {
    pub magic: u64,
    pub snapshot: S,
}

/// The state behind an FMU-state pointer, or None for NULL or a wrong magic number.
///
/// # Safety
/// `s` must be NULL or a pointer made by [`store`] with the same `S` and not yet freed.
pub unsafe fn state_box<'a, S>(s: fmi2FMUstate, magic: u64) -> Option<&'a mut StateBox<S>> {
    if s.is_null() {
        return None;
    }
    // SAFETY: per the contract, s points to a live StateBox<S>.
    let b = unsafe { &mut *(s as *mut StateBox<S>) };
    (b.magic == magic).then_some(b)
}

/// Store `snapshot` into `*target`, reusing a state given back by the importer.
///
/// # Safety
/// `target` must be non-NULL and writable; `*target` NULL or made by this function with `S`.
pub unsafe fn store<S>(target: *mut fmi2FMUstate, snapshot: S, magic: u64) -> Result<Status, Failure> {
    // SAFETY: target is non-null and writable per the contract.
    unsafe {
        match state_box::<S>(*target, magic) {
            Some(b) => b.snapshot = snapshot,
            None if (*target).is_null() => *target = Box::into_raw(Box::new(StateBox { magic, snapshot })) as fmi2FMUstate,
            None => return Err(Failure::new(Status::Error, "the FMU-state pointer to store into is neither NULL nor an FMU state of this FMU")),
        }
    }
    Ok(Status::Ok)
}

/// Free `*target` (NULL is allowed) and set it to NULL.
///
/// # Safety
/// `target` must be NULL or writable; `*target` NULL or made by [`store`] with `S`.
pub unsafe fn free_state<S>(target: *mut fmi2FMUstate, magic: u64) -> Result<Status, Failure> {
    if target.is_null() {
        return Err(null_argument("the FMU-state pointer"));
    }
    // SAFETY: target is non-null and writable, *target NULL or ours, per the contract.
    unsafe {
        if (*target).is_null() {
            return Ok(Status::Ok);
        }
        state_box::<S>(*target, magic).ok_or_else(foreign_state)?.magic = 0;
        drop(Box::from_raw(*target as *mut StateBox<S>));
        *target = std::ptr::null_mut();
    }
    Ok(Status::Ok)
}

/// The refusal of an FMU-state pointer that is not one of ours.
pub fn foreign_state() -> Failure {
    Failure::new(Status::Error, "the FMU state is NULL or not one of this FMU")
}
