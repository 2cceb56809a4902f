//! What an instance pointer points to, for every C ABI of the core: the instance behind a
//! magic number, the recognition of a pointer of another kind, and the call of a function
//! on it under the state machine and the panic guard. FMI 2.0's `fmi2Component` and FMI
//! 3.0's `fmi3Instance` are both `void*` to a [`Handle`].

#![allow(unsafe_code)]

use crate::c_api::guarded;
use crate::instance::Instance;
use crate::model::Model;
use crate::state_machine::Function;
use crate::status::{Failure, Status};
use libc::{c_int, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// What an instance pointer points to.
pub struct Handle<M: Model> {
    magic: u64,
    instance: Instance<M>,
}

/// The pointer the importer receives for a new instance.
pub fn into_pointer<M: Model>(instance: Instance<M>) -> *mut c_void {
    Box::into_raw(Box::new(Handle { magic: M::INSTANCE_MAGIC, instance })) as *mut c_void
}

/// The instance behind an instance pointer, or None for NULL or a live pointer of another
/// kind (its magic number differs). A freed or foreign pointer cannot be made safe: reading
/// one is undefined behaviour, which FMI leaves to the importer.
///
/// # Safety
/// `c` must be NULL or a pointer returned by [`into_pointer`] for `M` and not yet freed.
pub unsafe fn instance<'a, M: Model>(c: *mut c_void) -> Option<&'a mut Instance<M>> {
    if c.is_null() {
        return None;
    }
    // SAFETY: per the contract, c points to a live Handle<M>.
    let h = unsafe { &mut *(c as *mut Handle<M>) };
    (h.magic == M::INSTANCE_MAGIC).then_some(&mut h.instance)
}

/// Free the instance behind `c` (NULL and pointers of another kind are ignored).
///
/// # Safety
/// As for [`instance`]; `c` is invalid after this call.
pub unsafe fn free<M: Model>(c: *mut c_void) {
    // SAFETY: forwarded contract.
    if unsafe { instance::<M>(c) }.is_none() {
        return;
    }
    // SAFETY: c is a live Handle<M> made by Box::into_raw in `into_pointer`.
    let mut h = unsafe { Box::from_raw(c as *mut Handle<M>) };
    h.magic = 0;
    // a panic while dropping is caught; the memory is released either way by the unwinding
    let _ = catch_unwind(AssertUnwindSafe(move || drop(h)));
}

/// Run `body` on the instance under the state machine, catching panics; the status as the
/// C ABIs return it (fmi2Status and fmi3Status have the same values).
///
/// # Safety
/// As for [`instance`].
#[inline]
pub unsafe fn call<M: Model>(c: *mut c_void, f: Function, body: impl FnOnce(&mut Instance<M>) -> Result<Status, Failure>) -> c_int {
    // SAFETY: forwarded contract.
    unsafe { call_fast(c, f, |_| None, body) }
}

/// As [`call`], trying `fast` first: it returns None when the call needs the general path
/// (any check that fails, any work to do). Both run under the same panic guard.
///
/// # Safety
/// As for [`instance`].
#[inline]
pub unsafe fn call_fast<M: Model>(
    c: *mut c_void,
    f: Function,
    fast: impl FnOnce(&mut Instance<M>) -> Option<Status>,
    body: impl FnOnce(&mut Instance<M>) -> Result<Status, Failure>,
) -> c_int {
    // SAFETY: forwarded contract.
    let Some(inst) = (unsafe { instance::<M>(c) }) else {
        return Status::Error as c_int;
    };
    guarded(
        inst,
        |inst| inst.fname(f),
        |inst| match fast(inst) {
            Some(status) => Ok(status),
            None => inst.run(f, body),
        },
        |inst, text| inst.poison(text),
    )
}
