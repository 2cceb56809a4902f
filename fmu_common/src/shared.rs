//! The C functions FMI 2.0 and FMI 3.0 define alike: the same C types (an instance and an
//! FMU state are `void*`, a real is a `double`, a status an `int`), the same semantics and
//! the same entry of the state machine. Each is written once here; `crate::fmi2` and
//! `crate::fmi3` export them under their own names, giving an array's argument name as its
//! standard spells it ("x[]" in FMI 2.0, "continuousStates[]" in FMI 3.0) for the messages.

#![allow(unsafe_code)]

use crate::c_api::{foreign_state, free_state, null_argument, ok, slice, slice_mut, state_box, store};
use crate::handle::call;
use crate::instance::{Core, Instance};
use crate::model::Model;
use crate::state_machine::Function;
use crate::status::{Failure, Status};
use libc::{c_int, c_void, size_t};

type Ptr = *mut c_void;

/// # Safety
/// `c` must be NULL or a live instance of `M`; it is invalid after this call.
pub unsafe fn free_instance<M: Model>(c: Ptr) {
    // SAFETY: forwarded contract.
    unsafe { crate::handle::free::<M>(c) }
}

/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn terminate<M: Model>(c: Ptr) -> c_int {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::Terminate, |inst| ok(inst.terminate())) }
}

/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn reset<M: Model>(c: Ptr) -> c_int {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::Reset, |inst| ok(inst.reset())) }
}

// ---- FMU state ---------------------------------------------------------------------------

/// # Safety
/// `s` NULL or an FMU state of `M` not yet freed.
unsafe fn saved<'a, M: Model>(s: Ptr) -> Result<&'a Core<M>, Failure> {
    // SAFETY: forwarded contract.
    unsafe { state_box::<Core<M>>(s, M::STATE_MAGIC) }.map(|b| &b.snapshot).ok_or_else(foreign_state)
}

/// # Safety
/// `c` must be NULL or a live instance; `state` NULL or writable, `*state` NULL or ours.
pub unsafe fn get_fmu_state<M: Model>(c: Ptr, state: *mut Ptr, name: &str) -> c_int {
    // SAFETY: forwarded contract.
    unsafe {
        call::<M>(c, Function::GetFMUstate, |inst| {
            if state.is_null() {
                return Err(null_argument(name));
            }
            store(state, inst.snapshot(), M::STATE_MAGIC)
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance; `state` NULL or ours.
pub unsafe fn set_fmu_state<M: Model>(c: Ptr, state: Ptr) -> c_int {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::SetFMUstate, |inst| ok(inst.restore(saved::<M>(state)?))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `state` NULL or writable, `*state` NULL or ours.
pub unsafe fn free_fmu_state<M: Model>(c: Ptr, state: *mut Ptr) -> c_int {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::FreeFMUstate, |_| free_state::<Core<M>>(state, M::STATE_MAGIC)) }
}

/// # Safety
/// `c` must be NULL or a live instance; `state` NULL or ours; `size` NULL or writable.
pub unsafe fn serialized_fmu_state_size<M: Model>(c: Ptr, state: Ptr, size: *mut size_t) -> c_int {
    // SAFETY: forwarded contract.
    unsafe {
        call::<M>(c, Function::SerializedFMUstateSize, |_| {
            let s = saved::<M>(state)?;
            if size.is_null() {
                return Err(null_argument("size"));
            }
            *size = Instance::<M>::serialize(s).len();
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance; `state` NULL or ours; `bytes` NULL or `size`
/// writable bytes.
pub unsafe fn serialize_fmu_state<M: Model>(c: Ptr, state: Ptr, bytes: *mut u8, size: size_t) -> c_int {
    // SAFETY: forwarded contract.
    unsafe {
        call::<M>(c, Function::SerializeFMUstate, |inst| {
            let b = Instance::<M>::serialize(saved::<M>(state)?);
            if size != b.len() {
                return Err(Failure::new(
                    Status::Error,
                    format!("size = {size} bytes, but the serialized state takes {} ({})", b.len(), inst.fname(Function::SerializedFMUstateSize)),
                ));
            }
            slice_mut(bytes, size, "serializedState")?.copy_from_slice(&b);
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` must be NULL or a live instance; `bytes` NULL or `size` readable bytes; `state`
/// NULL or writable, `*state` NULL or ours.
pub unsafe fn deserialize_fmu_state<M: Model>(c: Ptr, bytes: *const u8, size: size_t, state: *mut Ptr, name: &str) -> c_int {
    // SAFETY: forwarded contract.
    unsafe {
        call::<M>(c, Function::DeSerializeFMUstate, |_| {
            if state.is_null() {
                return Err(null_argument(name));
            }
            let s = Instance::<M>::deserialize(slice(bytes, size, "serializedState")?)?;
            store(state, s, M::STATE_MAGIC)
        })
    }
}

// ---- model exchange ----------------------------------------------------------------------

/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn enter_event_mode<M: Model>(c: Ptr) -> c_int {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::EnterEventMode, |inst| ok(inst.enter_event_mode())) }
}

/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn enter_continuous_time_mode<M: Model>(c: Ptr) -> c_int {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::EnterContinuousTimeMode, |inst| ok(inst.enter_continuous_time_mode())) }
}

/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn set_time<M: Model>(c: Ptr, time: f64) -> c_int {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::SetTime, |inst| ok(inst.set_time(time))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `x` NULL or `n` elements.
pub unsafe fn set_continuous_states<M: Model>(c: Ptr, x: *const f64, n: size_t, name: &str) -> c_int {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::SetContinuousStates, |inst| ok(inst.set_continuous_states(slice(x, n, name)?))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `dx` NULL or `n` writable elements.
pub unsafe fn get_derivatives<M: Model>(c: Ptr, dx: *mut f64, n: size_t) -> c_int {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::GetDerivatives, |inst| ok(inst.get_derivatives(slice_mut(dx, n, "derivatives[]")?))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `z` NULL or `n` writable elements.
pub unsafe fn get_event_indicators<M: Model>(c: Ptr, z: *mut f64, n: size_t) -> c_int {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::GetEventIndicators, |inst| ok(inst.get_event_indicators(slice_mut(z, n, "eventIndicators[]")?))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `x` NULL or `n` writable elements.
pub unsafe fn get_continuous_states<M: Model>(c: Ptr, x: *mut f64, n: size_t, name: &str) -> c_int {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::GetContinuousStates, |inst| ok(inst.get_continuous_states(slice_mut(x, n, name)?))) }
}

/// # Safety
/// `c` must be NULL or a live instance; `x` NULL or `n` writable elements.
pub unsafe fn get_nominals_of_continuous_states<M: Model>(c: Ptr, x: *mut f64, n: size_t, name: &str) -> c_int {
    // SAFETY: forwarded contract.
    unsafe { call::<M>(c, Function::GetNominalsOfContinuousStates, |inst| ok(inst.get_nominals(slice_mut(x, n, name)?))) }
}

/// The local folder an FMI 2.0 `fmuResourceLocation` names: a `file:` URI
/// (`file:///abs/path`, `file:/abs/path` or `file://localhost/abs/path`, with %-escapes), or
/// None for another scheme or a text that is no URI. On Windows `file:///C:/dir` is `C:/dir`.
pub fn folder_of_uri(uri: &str) -> Option<std::path::PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // an authority: empty or localhost
        let slash = after.find('/')?;
        let (host, path) = after.split_at(slash);
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        path
    } else {
        rest
    };
    let mut bytes = Vec::with_capacity(path.len());
    let raw = path.as_bytes();
    let mut k = 0;
    while k < raw.len() {
        if raw[k] == b'%' && k + 2 < raw.len() {
            let hex = std::str::from_utf8(&raw[k + 1..k + 3]).ok()?;
            bytes.push(u8::from_str_radix(hex, 16).ok()?);
            k += 3;
        } else {
            bytes.push(raw[k]);
            k += 1;
        }
    }
    let mut text = String::from_utf8(bytes).ok()?;
    // a drive letter after the slash: /C:/dir is C:/dir
    if text.len() >= 3 && text.as_bytes()[0] == b'/' && text.as_bytes()[2] == b':' && text.as_bytes()[1].is_ascii_alphabetic() {
        text.remove(0);
    }
    (!text.is_empty()).then(|| std::path::PathBuf::from(text))
}

#[cfg(test)]
mod uri_tests {
    use super::folder_of_uri;
    use std::path::PathBuf;

    #[test]
    fn file_uris_name_their_folders() {
        assert_eq!(folder_of_uri("file:///tmp/fmu/resources"), Some(PathBuf::from("/tmp/fmu/resources")));
        assert_eq!(folder_of_uri("file:/tmp/fmu/resources/"), Some(PathBuf::from("/tmp/fmu/resources/")));
        assert_eq!(folder_of_uri("file://localhost/tmp/a%20b"), Some(PathBuf::from("/tmp/a b")));
        assert_eq!(folder_of_uri("file:///C:/Users/x/resources"), Some(PathBuf::from("C:/Users/x/resources")));
        assert_eq!(folder_of_uri("http://example.org/resources"), None);
        assert_eq!(folder_of_uri("file://server/share"), None);
        assert_eq!(folder_of_uri("file:///tmp/%zz"), None);
        assert_eq!(folder_of_uri("file:///tmp/%2"), Some(PathBuf::from("/tmp/%2")));
    }
}
