//! FMI 3.0's C types (`fmi3PlatformTypes.h`, `fmi3FunctionTypes.h`), the importer's logger
//! and the helpers that read the C arguments.

#![allow(unsafe_code)]
#![allow(non_camel_case_types)]

use crate::c_api::null_argument;
use crate::status::{error_with, Failure, LogSink, Status};
use libc::{c_char, c_int, c_void};
use std::ffi::{CStr, CString};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
/// C99 `bool`, taken as the byte it is: an importer may pass any byte, and any non-zero byte
/// is true (reading a byte other than 0 or 1 as a Rust `bool` would be undefined behaviour).
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
/// C99 `bool` too, taken as its byte for the same reason (no model on the core has clocks).
pub type fmi3Clock = u8;
pub type fmi3Status = c_int;
pub type fmi3DependencyKind = c_int;
pub type fmi3IntervalQualifier = c_int;

/// `fmi3LogMessageCallback`: the message is plain text (no format).
pub type fmi3LogMessageCallback = unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String);
/// `fmi3IntermediateUpdateCallback` (never called: intermediate update is not offered).
pub type fmi3IntermediateUpdateCallback =
    unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Float64, fmi3Boolean, fmi3Boolean, fmi3Boolean, fmi3Boolean, *mut fmi3Boolean, *mut fmi3Float64);
pub type fmi3ClockUpdateCallback = unsafe extern "C" fn(fmi3InstanceEnvironment);
pub type fmi3LockPreemptionCallback = unsafe extern "C" fn();
pub type fmi3UnlockPreemptionCallback = unsafe extern "C" fn();

/// An `fmi3Boolean` argument's truth.
#[inline]
pub fn truth(b: fmi3Boolean) -> bool {
    b != 0
}

/// The importer's logger and environment, carried into the safe sink.
pub struct Logger3 {
    pub callback: fmi3LogMessageCallback,
    pub environment: fmi3InstanceEnvironment,
}

// SAFETY: the environment pointer is only handed back to the importer's own callback; FMI
// lets an instance be used from any thread as long as calls to it are not concurrent.
unsafe impl Send for Logger3 {}

/// The safe sink an FMI 3.0 instance logs through: plain text, NUL bytes dropped.
pub fn sink3(logger: Logger3) -> LogSink {
    Box::new(move |status: Status, category: &str, message: &str| {
        let logger = &logger;
        let category = CString::new(category).unwrap_or_default();
        let message = CString::new(message.replace('\0', "")).unwrap_or_default();
        // SAFETY: the callback is the importer's fmi3LogMessageCallback; both strings are
        // valid NUL-terminated strings that outlive the call.
        unsafe { (logger.callback)(logger.environment, status as c_int, category.as_ptr(), message.as_ptr()) }
    })
}

/// A string argument, or None for NULL.
///
/// # Safety
/// `p` must be NULL or a NUL-terminated string.
pub unsafe fn text(p: fmi3String) -> Option<String> {
    // SAFETY: forwarded contract.
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

/// Out-arguments that must not be NULL.
pub fn out_pointers(pointers: &[(*const c_void, &str)]) -> Result<(), Failure> {
    match pointers.iter().find(|(p, _)| p.is_null()) {
        Some((_, what)) => Err(null_argument(what)),
        None => Ok(()),
    }
}

/// FMI 3.0 passes an array's length beside its value references; every variable of a model
/// on the core is a scalar, so the two must agree.
pub fn check_scalars(n_vr: usize, n_values: usize) -> Result<(), Failure> {
    if n_vr != n_values {
        return Err(error_with(|| format!("nValues = {n_values} with {n_vr} value references: every variable of this FMU is a scalar, so the two must be equal")));
    }
    Ok(())
}
