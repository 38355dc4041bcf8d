//! The 34 exported FMI 2.0 functions (common + co-simulation), with their exact C names and
//! signatures. Every body runs inside [`guard!`] (a `catch_unwind`: a panic becomes `fmi2Fatal`,
//! or a null instance from `fmi2Instantiate`, never an unwind into the host) and, for functions
//! taking an instance, [`entry!`], which refuses a null or foreign instance, checks the state
//! machine ([`super::machine`]), logs the call (category `logCalls`) and moves the instance to
//! the error/fatal state when the function returns `fmi2Error`/`fmi2Fatal` (FMI 2.0 §4.2.4).
#![allow(
    non_snake_case,
    non_upper_case_globals,
    clippy::missing_safety_doc,
    clippy::not_unsafe_ptr_arg_deref
)]

use super::description;
use super::instance::{resource_path, Cat, Instance, Logger, Snapshot, INSTANCE_MAGIC};
use super::machine::{self as sm, Func, MState};
use super::types::*;
use crate::params::Kind;
use libc::{c_char, size_t};
use std::ffi::{CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use fmi2Status::*;

/// Runs `$body` under `catch_unwind`; a panic yields `$on_panic`.
macro_rules! guard {
    ($on_panic:expr, $body:block) => {
        match catch_unwind(AssertUnwindSafe(|| $body)) {
            Ok(v) => v,
            Err(_) => $on_panic,
        }
    };
}

/// The entry of every function that takes an instance: guard, instance check, state check,
/// call logging, body, error-state transition.
macro_rules! entry {
    ($c:expr, $func:expr, |$inst:ident| $body:block) => {{
        let c: fmi2Component = $c;
        let func: Func = $func;
        guard!(panicked(c, func), {
            match unsafe { instance(c) } {
                None => fmi2Error,
                Some($inst) => {
                    if !check_state($inst, func) {
                        fmi2Error
                    } else {
                        if $inst.enabled(Cat::Calls) {
                            $inst.log(fmi2OK, Cat::Calls, func.name);
                        }
                        let body = |$inst: &mut Instance| -> fmi2Status { $body };
                        let status = body(&mut *$inst);
                        after($inst, status);
                        status
                    }
                }
            }
        })
    }};
}

/// The instance behind a component pointer, if it is one of ours.
///
/// SAFETY: `c` must be null or a pointer returned by [`fmi2Instantiate`] and not yet freed (the
/// FMI contract); the magic number catches other pointers of ours passed by mistake.
unsafe fn instance<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    let p = c as *mut Instance;
    if p.is_null() {
        return None;
    }
    let inst = unsafe { &mut *p };
    (inst.magic == INSTANCE_MAGIC).then_some(inst)
}

fn check_state(inst: &mut Instance, func: Func) -> bool {
    if func.allowed_in(inst.state) {
        return true;
    }
    inst.fail(
        fmi2Error,
        &format!(
            "{}: illegal call sequence: not allowed in state {:?}",
            func.name, inst.state
        ),
    );
    if inst.state != MState::Fatal {
        inst.state = MState::Error;
    }
    false
}

fn after(inst: &mut Instance, status: fmi2Status) {
    match status {
        fmi2Fatal => inst.state = MState::Fatal,
        fmi2Error if inst.state != MState::Fatal => inst.state = MState::Error,
        _ => {}
    }
}

/// After a panic: the instance is marked fatal and the host told, if that is still possible.
fn panicked(c: fmi2Component, func: Func) -> fmi2Status {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if let Some(inst) = unsafe { instance(c) } {
            inst.state = MState::Fatal;
            inst.fail(
                fmi2Fatal,
                &format!(
                    "{}: internal error (panic); the instance is unusable: free it",
                    func.name
                ),
            );
        }
    }));
    fmi2Fatal
}

/// Logs a refused null pointer and returns `fmi2Error`.
fn null(inst: &Instance, func: Func, what: &str) -> fmi2Status {
    inst.fail(
        fmi2Error,
        &format!("{}: {what} is a null pointer", func.name),
    )
}

/// `n` values at `p` (an empty slice for n = 0, whatever `p`).
///
/// SAFETY: for n > 0, `p` must point to `n` readable values (the FMI contract); null is refused.
unsafe fn slice<'a, T>(p: *const T, n: size_t) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: size_t) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
}

// ---------------------------------------------------------------------------------------------
// Inquire platform and version

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    guard!(std::ptr::null(), { c"default".as_ptr() })
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    guard!(std::ptr::null(), { c"2.0".as_ptr() })
}

#[no_mangle]
pub extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: size_t,
    categories: *const fmi2String,
) -> fmi2Status {
    entry!(c, sm::SET_DEBUG_LOGGING, |inst| {
        let Some(cats) = (unsafe { slice(categories, nCategories) }) else {
            return null(inst, sm::SET_DEBUG_LOGGING, "categories");
        };
        let mut names = Vec::with_capacity(cats.len());
        for &p in cats {
            match unsafe { c_str(p) } {
                Some(s) => names.push(s.to_owned()),
                None => return null(inst, sm::SET_DEBUG_LOGGING, "a category (or not UTF-8)"),
            }
        }
        inst.set_debug_logging(loggingOn != fmi2False, &names)
    })
}

// ---------------------------------------------------------------------------------------------
// Creation and destruction

#[no_mangle]
pub extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    guard!(std::ptr::null_mut(), {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null, points to the host's callback struct (FMI contract); copied here.
        let f = unsafe { *functions };
        if f.logger.is_none() {
            return std::ptr::null_mut(); // nothing to report a refusal through
        }
        let name = unsafe { c_str(instanceName) }.unwrap_or("");
        let logger = Logger {
            callback: f.logger,
            env: f.componentEnvironment,
            instance_name: CString::new(if name.is_empty() {
                "JournalBearing"
            } else {
                name
            })
            .unwrap_or_default(),
        };
        let refuse = |msg: &str| {
            logger.send(
                fmi2Error,
                "logStatusError",
                &format!("fmi2Instantiate: {msg}"),
            );
            std::ptr::null_mut()
        };
        if instanceName.is_null() || name.is_empty() {
            return refuse("instanceName is null, empty or not UTF-8");
        }
        if fmuType != fmi2CoSimulation {
            return refuse(&format!(
                "fmuType {fmuType} refused: this FMU implements co-simulation only (fmi2CoSimulation = 1)"
            ));
        }
        let guid = match description::guid() {
            Ok(g) => g,
            Err(e) => return refuse(&e),
        };
        match unsafe { c_str(fmuGUID) } {
            None => return refuse("fmuGUID is a null pointer"),
            Some(g) if g != guid => {
                return refuse(&format!(
                    "wrong GUID {g}: this binary is {guid} (the modelDescription.xml does not belong to it)"
                ))
            }
            Some(_) => {}
        }
        let mut warn = None;
        let resource_dir = match unsafe { c_str(fmuResourceLocation) } {
            None => None,
            Some(uri) => {
                let p = resource_path(uri);
                if p.is_none() {
                    warn = Some(format!("fmi2Instantiate: fmuResourceLocation '{uri}' is not a file URI; ignored (no resources needed)"));
                }
                p
            }
        };
        let inst = Instance::new(
            name.to_owned(),
            logger,
            loggingOn != fmi2False,
            resource_dir,
        );
        if let Some(w) = warn {
            inst.fail(fmi2Warning, &w);
        }
        if inst.enabled(Cat::Calls) {
            inst.log(
                fmi2OK,
                Cat::Calls,
                &format!(
                    "fmi2Instantiate: '{}', resources {:?}",
                    inst.name, inst.resource_dir
                ),
            );
        }
        Box::into_raw(Box::new(inst)) as fmi2Component
    })
}

#[no_mangle]
pub extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    guard!((), {
        let Some(inst) = (unsafe { instance(c) }) else {
            return;
        };
        if !check_state(inst, sm::FREE_INSTANCE) {
            return;
        }
        if inst.enabled(Cat::Calls) {
            inst.log(fmi2OK, Cat::Calls, sm::FREE_INSTANCE.name);
        }
        inst.magic = 0;
        for p in inst.states.drain() {
            // SAFETY: every address in `states` is a live Box<Snapshot> of this instance.
            drop(unsafe { Box::from_raw(p as *mut Snapshot) });
        }
        // SAFETY: `c` came from Box::into_raw in fmi2Instantiate and is freed once (magic reset).
        drop(unsafe { Box::from_raw(c as *mut Instance) });
    })
}

// ---------------------------------------------------------------------------------------------
// Initialisation, termination, reset

#[no_mangle]
pub extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    entry!(c, sm::SETUP_EXPERIMENT, |inst| {
        inst.setup_experiment(
            (toleranceDefined != fmi2False).then_some(tolerance),
            startTime,
            (stopTimeDefined != fmi2False).then_some(stopTime),
        )
    })
}

#[no_mangle]
pub extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    entry!(c, sm::ENTER_INITIALIZATION_MODE, |inst| {
        inst.enter_initialization_mode()
    })
}

#[no_mangle]
pub extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    entry!(c, sm::EXIT_INITIALIZATION_MODE, |inst| {
        inst.exit_initialization_mode()
    })
}

#[no_mangle]
pub extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    entry!(c, sm::TERMINATE, |inst| { inst.terminate() })
}

#[no_mangle]
pub extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    entry!(c, sm::RESET, |inst| { inst.reset() })
}

// ---------------------------------------------------------------------------------------------
// Getting and setting values

fn get_values<T: Copy>(
    inst: &mut Instance,
    func: Func,
    kind: Kind,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut T,
    conv: impl Fn(f64) -> T,
) -> fmi2Status {
    let Some(vrs) = (unsafe { slice(vr, nvr) }) else {
        return null(inst, func, "vr[]");
    };
    let Some(out) = (unsafe { slice_mut(value, nvr) }) else {
        return null(inst, func, "value[]");
    };
    let mut tmp = vec![0.0; nvr];
    let s = inst.get(func.name, kind, vrs, &mut tmp);
    if s == fmi2OK {
        for (o, x) in out.iter_mut().zip(tmp) {
            *o = conv(x);
        }
    }
    s
}

fn set_values<T: Copy>(
    inst: &mut Instance,
    func: Func,
    kind: Kind,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const T,
    conv: impl Fn(T) -> f64,
) -> fmi2Status {
    let Some(vrs) = (unsafe { slice(vr, nvr) }) else {
        return null(inst, func, "vr[]");
    };
    let Some(vals) = (unsafe { slice(value, nvr) }) else {
        return null(inst, func, "value[]");
    };
    let vals: Vec<f64> = vals.iter().map(|&x| conv(x)).collect();
    if inst.enabled(Cat::Calls) {
        inst.log(
            fmi2OK,
            Cat::Calls,
            &format!("{}: vr {vrs:?} = {vals:?}", func.name),
        );
    }
    inst.set(func.name, kind, vrs, &vals)
}

#[no_mangle]
pub extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Real,
) -> fmi2Status {
    entry!(c, sm::GET_REAL, |inst| {
        get_values(inst, sm::GET_REAL, Kind::Real, vr, nvr, value, |x| x)
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Integer,
) -> fmi2Status {
    entry!(c, sm::GET_INTEGER, |inst| {
        get_values(inst, sm::GET_INTEGER, Kind::Integer, vr, nvr, value, |x| {
            x as fmi2Integer
        })
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    entry!(c, sm::GET_BOOLEAN, |inst| {
        get_values(inst, sm::GET_BOOLEAN, Kind::Boolean, vr, nvr, value, |x| {
            if x != 0.0 {
                fmi2True
            } else {
                fmi2False
            }
        })
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2String,
) -> fmi2Status {
    entry!(c, sm::GET_STRING, |inst| {
        no_strings(inst, sm::GET_STRING, vr, nvr, value.is_null())
    })
}

/// This FMU has no String variables: an empty request is fine, any value reference is unknown.
fn no_strings(
    inst: &Instance,
    func: Func,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value_null: bool,
) -> fmi2Status {
    let Some(vrs) = (unsafe { slice(vr, nvr) }) else {
        return null(inst, func, "vr[]");
    };
    if nvr > 0 && value_null {
        return null(inst, func, "value[]");
    }
    match vrs.first() {
        None => fmi2OK,
        Some(v) => inst.fail(
            fmi2Error,
            &format!(
                "{}: value reference {v}: this FMU has no String variables",
                func.name
            ),
        ),
    }
}

#[no_mangle]
pub extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Real,
) -> fmi2Status {
    entry!(c, sm::SET_REAL, |inst| {
        set_values(inst, sm::SET_REAL, Kind::Real, vr, nvr, value, |x| x)
    })
}

#[no_mangle]
pub extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Integer,
) -> fmi2Status {
    entry!(c, sm::SET_INTEGER, |inst| {
        set_values(inst, sm::SET_INTEGER, Kind::Integer, vr, nvr, value, |x| {
            x as f64
        })
    })
}

#[no_mangle]
pub extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Boolean,
) -> fmi2Status {
    entry!(c, sm::SET_BOOLEAN, |inst| {
        // Passed on as given: the variable table refuses anything but fmi2True/fmi2False.
        set_values(inst, sm::SET_BOOLEAN, Kind::Boolean, vr, nvr, value, |x| {
            x as f64
        })
    })
}

#[no_mangle]
pub extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2String,
) -> fmi2Status {
    entry!(c, sm::SET_STRING, |inst| {
        no_strings(inst, sm::SET_STRING, vr, nvr, value.is_null())
    })
}

// ---------------------------------------------------------------------------------------------
// FMU states

/// The snapshot behind an FMU-state pointer, if this instance handed it out.
fn snapshot_of<'a>(inst: &Instance, s: fmi2FMUstate) -> Option<&'a mut Snapshot> {
    if s.is_null() || !inst.states.contains(&(s as usize)) {
        return None;
    }
    // SAFETY: registered addresses are live Box<Snapshot>s owned by this instance.
    Some(unsafe { &mut *(s as *mut Snapshot) })
}

fn unknown_state(inst: &Instance, func: Func, s: fmi2FMUstate) -> fmi2Status {
    if s.is_null() {
        null(inst, func, "FMUstate")
    } else {
        inst.fail(
            fmi2Error,
            &format!(
                "{}: FMUstate {s:p} was not created by this instance or was freed",
                func.name
            ),
        )
    }
}

/// Stores `snap` in `*out`: in place if `*out` is a state of ours, else as a new state.
fn hand_out(inst: &mut Instance, func: Func, out: *mut fmi2FMUstate, snap: Snapshot) -> fmi2Status {
    // SAFETY: `out` is non-null (checked by the callers) and points to the host's variable.
    let cur = unsafe { *out };
    if !cur.is_null() {
        match snapshot_of(inst, cur) {
            Some(existing) => {
                *existing = snap;
                return fmi2OK;
            }
            None => return unknown_state(inst, func, cur),
        }
    }
    let p = Box::into_raw(Box::new(snap));
    inst.states.insert(p as usize);
    unsafe { *out = p as fmi2FMUstate };
    fmi2OK
}

#[no_mangle]
pub extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    entry!(c, sm::GET_FMU_STATE, |inst| {
        if FMUstate.is_null() {
            return null(inst, sm::GET_FMU_STATE, "FMUstate");
        }
        let snap = inst.snapshot();
        hand_out(inst, sm::GET_FMU_STATE, FMUstate, snap)
    })
}

#[no_mangle]
pub extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    entry!(c, sm::SET_FMU_STATE, |inst| {
        let Some(s) = snapshot_of(inst, FMUstate) else {
            return unknown_state(inst, sm::SET_FMU_STATE, FMUstate);
        };
        let s = s.clone();
        inst.restore(&s)
    })
}

#[no_mangle]
pub extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    entry!(c, sm::FREE_FMU_STATE, |inst| {
        if FMUstate.is_null() {
            return null(inst, sm::FREE_FMU_STATE, "FMUstate");
        }
        let s = unsafe { *FMUstate };
        if s.is_null() {
            return fmi2OK; // nothing to free (FMI 2.0 §2.1.8)
        }
        if snapshot_of(inst, s).is_none() {
            return unknown_state(inst, sm::FREE_FMU_STATE, s);
        }
        inst.states.remove(&(s as usize));
        // SAFETY: registered, so a live Box<Snapshot>; unregistered before being freed.
        drop(unsafe { Box::from_raw(s as *mut Snapshot) });
        unsafe { *FMUstate = std::ptr::null_mut() };
        fmi2OK
    })
}

#[no_mangle]
pub extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut size_t,
) -> fmi2Status {
    entry!(c, sm::SERIALIZED_FMU_STATE_SIZE, |inst| {
        if size.is_null() {
            return null(inst, sm::SERIALIZED_FMU_STATE_SIZE, "size");
        }
        let Some(s) = snapshot_of(inst, FMUstate) else {
            return unknown_state(inst, sm::SERIALIZED_FMU_STATE_SIZE, FMUstate);
        };
        match inst.serialize(s) {
            Ok(bytes) => {
                unsafe { *size = bytes.len() };
                fmi2OK
            }
            Err(st) => st,
        }
    })
}

#[no_mangle]
pub extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: size_t,
) -> fmi2Status {
    entry!(c, sm::SERIALIZE_FMU_STATE, |inst| {
        let Some(s) = snapshot_of(inst, FMUstate) else {
            return unknown_state(inst, sm::SERIALIZE_FMU_STATE, FMUstate);
        };
        let bytes = match inst.serialize(s) {
            Ok(b) => b,
            Err(st) => return st,
        };
        if size != bytes.len() {
            return inst.fail(
                fmi2Error,
                &format!(
                    "fmi2SerializeFMUstate: buffer of {size} bytes but the state is {} bytes \
                     (ask fmi2SerializedFMUstateSize)",
                    bytes.len()
                ),
            );
        }
        let Some(out) = (unsafe { slice_mut(serializedState as *mut u8, size) }) else {
            return null(inst, sm::SERIALIZE_FMU_STATE, "serializedState");
        };
        out.copy_from_slice(&bytes);
        fmi2OK
    })
}

#[no_mangle]
pub extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: size_t,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    entry!(c, sm::DESERIALIZE_FMU_STATE, |inst| {
        if FMUstate.is_null() {
            return null(inst, sm::DESERIALIZE_FMU_STATE, "FMUstate");
        }
        let Some(bytes) = (unsafe { slice(serializedState as *const u8, size) }) else {
            return null(inst, sm::DESERIALIZE_FMU_STATE, "serializedState");
        };
        match inst.deserialize(bytes) {
            Ok(snap) => hand_out(inst, sm::DESERIALIZE_FMU_STATE, FMUstate, snap),
            Err(st) => st,
        }
    })
}

// ---------------------------------------------------------------------------------------------
// Derivatives

#[no_mangle]
pub extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: size_t,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: size_t,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    entry!(c, sm::GET_DIRECTIONAL_DERIVATIVE, |inst| {
        inst.fail(
            fmi2Error,
            "fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative = false)",
        )
    })
}

#[no_mangle]
pub extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    const F: Func = sm::SET_REAL_INPUT_DERIVATIVES;
    entry!(c, F, |inst| {
        let Some(vrs) = (unsafe { slice(vr, nvr) }) else {
            return null(inst, F, "vr[]");
        };
        let Some(orders) = (unsafe { slice(order, nvr) }) else {
            return null(inst, F, "order[]");
        };
        let Some(vals) = (unsafe { slice(value, nvr) }) else {
            return null(inst, F, "value[]");
        };
        if inst.enabled(Cat::Calls) {
            inst.log(
                fmi2OK,
                Cat::Calls,
                &format!("{}: vr {vrs:?} order {orders:?} = {vals:?}", F.name),
            );
        }
        inst.set_input_derivatives(vrs, orders, vals)
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: size_t,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    entry!(c, sm::GET_REAL_OUTPUT_DERIVATIVES, |inst| {
        inst.fail(
            fmi2Error,
            "fmi2GetRealOutputDerivatives: not provided (maxOutputDerivativeOrder = 0)",
        )
    })
}

// ---------------------------------------------------------------------------------------------
// Stepping and status

#[no_mangle]
pub extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    entry!(c, sm::DO_STEP, |inst| {
        let s = inst.do_step(currentCommunicationPoint, communicationStepSize);
        if s == fmi2Discard {
            inst.state = MState::StepFailed;
        }
        s
    })
}

#[no_mangle]
pub extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // Only allowed in StepInProgress, which this synchronous FMU never enters.
    entry!(c, sm::CANCEL_STEP, |inst| {
        inst.fail(
            fmi2Error,
            "fmi2CancelStep: fmi2DoStep is synchronous; there is no step to cancel",
        )
    })
}

fn status_kind(k: fmi2StatusKind) -> &'static str {
    match k {
        fmi2DoStepStatus => "fmi2DoStepStatus",
        fmi2PendingStatus => "fmi2PendingStatus",
        fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime",
        fmi2Terminated => "fmi2Terminated",
        _ => "an unknown status kind",
    }
}

/// The status kinds this FMU cannot answer: `fmi2Discard` (FMI 2.0 §4.2.3), or `fmi2Error` for
/// a kind that does not exist.
fn unavailable(inst: &Instance, func: Func, k: fmi2StatusKind) -> fmi2Status {
    if !(fmi2DoStepStatus..=fmi2Terminated).contains(&k) {
        return inst.fail(
            fmi2Error,
            &format!("{}: status kind {k} does not exist", func.name),
        );
    }
    let why = match k {
        fmi2DoStepStatus | fmi2PendingStatus => {
            "fmi2DoStep is synchronous and never returns fmi2Pending"
        }
        _ => "that status has another type",
    };
    inst.fail(
        fmi2Discard,
        &format!("{}: {} not available: {why}", func.name, status_kind(k)),
    )
}

#[no_mangle]
pub extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    entry!(c, sm::GET_STATUS, |inst| {
        if value.is_null() {
            return null(inst, sm::GET_STATUS, "value");
        }
        unavailable(inst, sm::GET_STATUS, s)
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    entry!(c, sm::GET_REAL_STATUS, |inst| {
        if value.is_null() {
            return null(inst, sm::GET_REAL_STATUS, "value");
        }
        if s != fmi2LastSuccessfulTime {
            return unavailable(inst, sm::GET_REAL_STATUS, s);
        }
        unsafe { *value = inst.time };
        fmi2OK
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    entry!(c, sm::GET_INTEGER_STATUS, |inst| {
        if value.is_null() {
            return null(inst, sm::GET_INTEGER_STATUS, "value");
        }
        unavailable(inst, sm::GET_INTEGER_STATUS, s)
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    entry!(c, sm::GET_BOOLEAN_STATUS, |inst| {
        if value.is_null() {
            return null(inst, sm::GET_BOOLEAN_STATUS, "value");
        }
        if s != fmi2Terminated {
            return unavailable(inst, sm::GET_BOOLEAN_STATUS, s);
        }
        unsafe { *value = if inst.terminated { fmi2True } else { fmi2False } };
        fmi2OK
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    entry!(c, sm::GET_STRING_STATUS, |inst| {
        if value.is_null() {
            return null(inst, sm::GET_STRING_STATUS, "value");
        }
        unavailable(inst, sm::GET_STRING_STATUS, s)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn panics_inside(c: fmi2Component) -> fmi2Status {
        entry!(c, sm::DO_STEP, |inst| {
            if inst.state() == MState::StepComplete {
                panic!("deliberate panic inside an FMI call (test)");
            }
            fmi2OK
        })
    }

    type Log = std::sync::Mutex<Vec<(i32, String, String)>>;

    extern "C" fn record(
        env: *mut std::ffi::c_void,
        _name: fmi2String,
        status: libc::c_int,
        cat: fmi2String,
        msg: fmi2String,
    ) {
        // SAFETY: env is the Log of the test below; the strings come from the FMU.
        let log = unsafe { &*(env as *const Log) };
        let s = |p: fmi2String| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
        log.lock().unwrap().push((status, s(cat), s(msg)));
    }

    /// The state after a call's status: fmi2Fatal makes the instance fatal, fmi2Error makes it
    /// erroneous unless it is fatal already (fatal is final), other statuses leave it (no
    /// body returns fmi2Fatal today, a panic sets it directly, so only this test sees it).
    #[test]
    fn the_status_of_a_call_moves_the_state() {
        let logger = Logger {
            callback: None,
            env: std::ptr::null_mut(),
            instance_name: CString::default(),
        };
        let mut inst = Instance::new("p".into(), logger, false, None);
        for (from, status, to) in [
            (MState::StepComplete, fmi2OK, MState::StepComplete),
            (MState::StepComplete, fmi2Warning, MState::StepComplete),
            (MState::StepComplete, fmi2Discard, MState::StepComplete),
            (MState::StepComplete, fmi2Error, MState::Error),
            (MState::StepComplete, fmi2Fatal, MState::Fatal),
            (MState::Error, fmi2Fatal, MState::Fatal),
            (MState::Fatal, fmi2Error, MState::Fatal),
        ] {
            inst.state = from;
            after(&mut inst, status);
            assert_eq!(inst.state, to, "{from:?} after {status:?}");
        }
    }

    #[test]
    fn a_panic_becomes_fatal_and_only_freeing_is_left() {
        let log: Log = std::sync::Mutex::new(Vec::new());
        // SAFETY (test only): the FMU calls the logger with exactly the five fixed arguments
        // (no conversion specifiers are left in the text), which a non-variadic callee receives
        // identically on the platforms this crate supports.
        let callback: unsafe extern "C" fn(
            *mut std::ffi::c_void,
            fmi2String,
            libc::c_int,
            fmi2String,
            fmi2String,
            ...
        ) = unsafe { std::mem::transmute(record as extern "C" fn(_, _, _, _, _)) };
        let logger = Logger {
            callback: Some(callback),
            env: &log as *const Log as *mut std::ffi::c_void,
            instance_name: CString::default(),
        };
        let mut inst = Instance::new("p".into(), logger, false, None);
        inst.state = MState::StepComplete;
        let c = Box::into_raw(Box::new(inst)) as fmi2Component;
        assert_eq!(panics_inside(c), fmi2Fatal);
        let state = |c: fmi2Component| unsafe { &*(c as *const Instance) }.state();
        assert_eq!(state(c), MState::Fatal);
        // The host is told, in the fatal category, which call died and what is left to do.
        let msgs = log.lock().unwrap().clone();
        assert!(
            msgs.iter().any(|(st, cat, text)| *st == fmi2Fatal as i32
                && cat == "logStatusFatal"
                && text.contains("fmi2DoStep: internal error (panic)")
                && text.contains("free it")),
            "{msgs:?}"
        );
        assert_eq!(fmi2Terminate(c), fmi2Error);
        assert_eq!(fmi2Reset(c), fmi2Error);
        assert_eq!(state(c), MState::Fatal);
        fmi2FreeInstance(c);
    }
}
