//! In-process tests of the exported `extern "C"` FMI 2.0 functions (as rust-fmi's
//! `fmi-export/tests` do): the state machine pair by pair against an independent copy of the
//! standard's table, illegal sequences, null pointers, GUID and resource-location handling,
//! bad values, failing steps, FMU states, logging and two instances on two threads.
//!
//! Small grid and coarse internal step throughout ([`small`]), so the file runs in seconds.
#![allow(non_upper_case_globals)]

use journal_bearing::fmi2::abi::*;
use journal_bearing::fmi2::instance::Instance;
use journal_bearing::fmi2::machine::{self, MState};
use journal_bearing::fmi2::types::*;
use journal_bearing::fmi2::{guid, vars};
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use fmi2Status::*;

// ---------------------------------------------------------------------------------------------
// A logger that records every message in the Mutex behind componentEnvironment.

#[derive(Clone, Debug)]
struct Msg {
    status: c_int,
    category: String,
    text: String,
}

type Log = Mutex<Vec<Msg>>;

extern "C" fn record(
    env: *mut c_void,
    _name: fmi2String,
    status: c_int,
    cat: fmi2String,
    msg: fmi2String,
) {
    // SAFETY: env is the Box<Log> of the Fmu that owns the instance; strings from the FMU.
    let log = unsafe { &*(env as *const Log) };
    let s = |p: fmi2String| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    log.lock().unwrap().push(Msg {
        status,
        category: s(cat),
        text: s(msg),
    });
}

fn callbacks(log: &Log) -> Box<fmi2CallbackFunctions> {
    // SAFETY (test only): the FMU calls the logger with exactly the five fixed arguments (it
    // escapes `%` and passes no variadic arguments), and on x86-64 SysV a non-variadic callee
    // receives fixed arguments of a variadic call identically. Stable Rust cannot define a
    // C-variadic function; the fmi crate uses a C logger for the same reason.
    let logger: unsafe extern "C" fn(*mut c_void, fmi2String, c_int, fmi2String, fmi2String, ...) =
        unsafe { std::mem::transmute(record as extern "C" fn(_, _, _, _, _)) };
    Box::new(fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const Log as *mut c_void,
    })
}

// ---------------------------------------------------------------------------------------------
// An instance with its logger.

struct Fmu {
    c: fmi2Component,
    log: Box<Log>,
    _cb: Box<fmi2CallbackFunctions>,
}

fn vr(name: &str) -> u32 {
    vars::by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

const SHAFT_SPEED: u32 = 0;
const EXTERNAL_LOAD: u32 = 1;

fn cguid() -> CString {
    CString::new(guid().unwrap()).unwrap()
}

impl Fmu {
    fn try_new(
        name: &str,
        guid: Option<&CStr>,
        resources: Option<&str>,
    ) -> (Option<Fmu>, Vec<Msg>) {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let cb = callbacks(&log);
        let name = CString::new(name).unwrap();
        let res = resources.map(|r| CString::new(r).unwrap());
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.map_or(null(), |g| g.as_ptr()),
            res.as_ref().map_or(null(), |r| r.as_ptr()),
            &*cb,
            fmi2False,
            fmi2False,
        );
        let msgs = log.lock().unwrap().clone();
        if c.is_null() {
            (None, msgs)
        } else {
            (Some(Fmu { c, log, _cb: cb }), msgs)
        }
    }

    fn new() -> Fmu {
        Fmu::try_new("test", Some(&cguid()), None)
            .0
            .expect("instantiate")
    }

    fn inst(&self) -> &Instance {
        // SAFETY: c is a live instance of this FMU (test inspection only).
        unsafe { &*(self.c as *const Instance) }
    }

    fn state(&self) -> MState {
        self.inst().state()
    }

    fn messages(&self) -> Vec<Msg> {
        self.log.lock().unwrap().clone()
    }

    fn clear(&self) {
        self.log.lock().unwrap().clear();
    }

    fn logged(&self, needle: &str) -> bool {
        self.messages().iter().any(|m| m.text.contains(needle))
    }

    fn set_real(&self, vrs: &[u32], vals: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), vals.len());
        fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr())
    }

    fn get_real(&self, vrs: &[u32]) -> Result<Vec<f64>, fmi2Status> {
        let mut out = vec![f64::NAN; vrs.len()];
        match fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) {
            fmi2OK => Ok(out),
            s => Err(s),
        }
    }

    fn set_int(&self, name: &str, v: i32) -> fmi2Status {
        fmi2SetInteger(self.c, &vr(name), 1, &v)
    }

    fn set_bool(&self, name: &str, v: bool) -> fmi2Status {
        fmi2SetBoolean(self.c, &vr(name), 1, &(v as fmi2Boolean))
    }

    /// Small grid, no thermal/elastic models, coarse internal step: fast tests.
    fn small(&self) {
        assert_eq!(self.set_int("grid.n_theta", 36), fmi2OK);
        assert_eq!(self.set_int("grid.n_z", 8), fmi2OK);
        assert_eq!(
            self.set_real(&[vr("solver.internal_step")], &[1e-4]),
            fmi2OK
        );
    }

    fn setup(&self) {
        assert_eq!(
            fmi2SetupExperiment(self.c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            fmi2OK
        );
    }

    fn initialise(&self) {
        self.small();
        self.setup();
        assert_eq!(fmi2EnterInitializationMode(self.c), fmi2OK);
        assert_eq!(
            fmi2ExitInitializationMode(self.c),
            fmi2OK,
            "{:?}",
            self.messages()
        );
    }

    fn step(&self, t: f64, h: f64) -> fmi2Status {
        fmi2DoStep(self.c, t, h, fmi2True)
    }

    fn outputs(&self) -> Vec<f64> {
        let vrs: Vec<u32> = vars::variables()
            .iter()
            .filter(|v| matches!(v.source, vars::Source::Output(_)))
            .map(|v| v.vr)
            .collect();
        self.get_real(&vrs).expect("outputs")
    }

    fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(self.c, &mut s), fmi2OK);
        assert!(!s.is_null());
        s
    }

    fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut n = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(self.c, s, &mut n), fmi2OK);
        let mut buf = vec![0u8; n];
        assert_eq!(
            fmi2SerializeFMUstate(self.c, s, buf.as_mut_ptr() as *mut c_char, n),
            fmi2OK
        );
        buf
    }

    fn deserialize(&self, bytes: &[u8]) -> Result<fmi2FMUstate, fmi2Status> {
        let mut s: fmi2FMUstate = null_mut();
        match fmi2DeSerializeFMUstate(self.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut s)
        {
            fmi2OK => Ok(s),
            st => Err(st),
        }
    }

    /// Brings a fresh instance into `state` (one of the reachable states).
    fn in_state(state: MState) -> Fmu {
        let f = Fmu::new();
        f.small();
        match state {
            MState::Instantiated => {}
            MState::InitializationMode => {
                f.setup();
                assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
            }
            MState::StepComplete => f.initialise(),
            MState::StepFailed => {
                f.initialise();
                fail_step(&f);
            }
            MState::Terminated => {
                f.initialise();
                assert_eq!(fmi2Terminate(f.c), fmi2OK);
            }
            MState::Error => {
                assert_eq!(fmi2DoStep(f.c, 0.0, 1e-3, fmi2True), fmi2Error);
            }
            other => panic!("{other:?} is not reachable through the API"),
        }
        assert_eq!(f.state(), state);
        f.clear();
        f
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        fmi2FreeInstance(self.c);
    }
}

/// Load far beyond what asperity contact (capped at the hardness) can carry.
const ABSURD_LOAD: f64 = 1e12;

/// Makes the next step fail (absurd load) and checks the Discard protocol.
fn fail_step(f: &Fmu) {
    let t = f.inst().time();
    assert_eq!(f.set_real(&[EXTERNAL_LOAD], &[ABSURD_LOAD]), fmi2OK);
    assert_eq!(f.step(t, 1e-3), fmi2Discard, "{:?}", f.messages());
    assert_eq!(f.state(), MState::StepFailed);
}

// ---------------------------------------------------------------------------------------------
// The state machine, pair by pair.

/// FMI 2.0 co-simulation: in which states each function may be called. Written out from the
/// standard's table (FMI 2.0.4 §4.2.4), independently of `machine::FUNCTIONS`.
/// Columns: start/end, instantiated, initialization mode, stepComplete, stepInProgress,
/// stepFailed, stepCanceled, terminated, error, fatal.
const EXPECTED: &[(&str, &str)] = &[
    ("fmi2GetTypesPlatform", "xxxxxxxxxx"),
    ("fmi2GetVersion", "xxxxxxxxxx"),
    ("fmi2SetDebugLogging", ".xxxxxxxx."),
    ("fmi2Instantiate", "x........."),
    ("fmi2FreeInstance", ".xxx.xxxxx"),
    ("fmi2SetupExperiment", ".x........"),
    ("fmi2EnterInitializationMode", ".x........"),
    ("fmi2ExitInitializationMode", "..x......."),
    ("fmi2Terminate", "...x.x...."),
    ("fmi2Reset", ".xxx.xxxx."),
    ("fmi2GetReal", "..xx.xxxx."),
    ("fmi2GetInteger", "..xx.xxxx."),
    ("fmi2GetBoolean", "..xx.xxxx."),
    ("fmi2GetString", "..xx.xxxx."),
    ("fmi2SetReal", ".xxx......"),
    ("fmi2SetInteger", ".xxx......"),
    ("fmi2SetBoolean", ".xxx......"),
    ("fmi2SetString", ".xxx......"),
    ("fmi2GetFMUstate", ".xxx.xxxx."),
    ("fmi2SetFMUstate", ".xxx.xxxx."),
    ("fmi2FreeFMUstate", ".xxx.xxxx."),
    ("fmi2SerializedFMUstateSize", ".xxx.xxxx."),
    ("fmi2SerializeFMUstate", ".xxx.xxxx."),
    ("fmi2DeSerializeFMUstate", ".xxx.xxxx."),
    ("fmi2GetDirectionalDerivative", "..xx.xxxx."),
    ("fmi2SetRealInputDerivatives", ".xxx......"),
    ("fmi2GetRealOutputDerivatives", "...x.xxxx."),
    ("fmi2DoStep", "...x......"),
    ("fmi2CancelStep", "....x....."),
    ("fmi2GetStatus", "...xxx.x.."),
    ("fmi2GetRealStatus", "...xxx.x.."),
    ("fmi2GetIntegerStatus", "...xxx.x.."),
    ("fmi2GetBooleanStatus", "...xxx.x.."),
    ("fmi2GetStringStatus", "...xxx.x.."),
];
// Deviation from the table, on purpose: fmi2FreeInstance is also allowed in `fatal`, so that a
// host can release the memory of an instance that panicked (nothing else is).

#[test]
fn the_mask_table_is_the_standards() {
    assert_eq!(machine::FUNCTIONS.len(), 34);
    assert_eq!(EXPECTED.len(), 34);
    for (f, (name, row)) in machine::FUNCTIONS.iter().zip(EXPECTED) {
        assert_eq!(f.name, *name);
        for (state, mark) in MState::ALL.iter().zip(row.chars()) {
            assert_eq!(f.allowed_in(*state), mark == 'x', "{name} in {state:?}");
        }
    }
}

#[test]
fn every_function_exported_with_its_c_name() {
    // Every name of the table resolves to an exported function of this crate (the packaging
    // script also checks the .so exports exactly these 34 with nm).
    let exported: [(&str, usize); 34] = [
        (
            "fmi2GetTypesPlatform",
            fmi2GetTypesPlatform as *const () as usize,
        ),
        ("fmi2GetVersion", fmi2GetVersion as *const () as usize),
        (
            "fmi2SetDebugLogging",
            fmi2SetDebugLogging as *const () as usize,
        ),
        ("fmi2Instantiate", fmi2Instantiate as *const () as usize),
        ("fmi2FreeInstance", fmi2FreeInstance as *const () as usize),
        (
            "fmi2SetupExperiment",
            fmi2SetupExperiment as *const () as usize,
        ),
        (
            "fmi2EnterInitializationMode",
            fmi2EnterInitializationMode as *const () as usize,
        ),
        (
            "fmi2ExitInitializationMode",
            fmi2ExitInitializationMode as *const () as usize,
        ),
        ("fmi2Terminate", fmi2Terminate as *const () as usize),
        ("fmi2Reset", fmi2Reset as *const () as usize),
        ("fmi2GetReal", fmi2GetReal as *const () as usize),
        ("fmi2GetInteger", fmi2GetInteger as *const () as usize),
        ("fmi2GetBoolean", fmi2GetBoolean as *const () as usize),
        ("fmi2GetString", fmi2GetString as *const () as usize),
        ("fmi2SetReal", fmi2SetReal as *const () as usize),
        ("fmi2SetInteger", fmi2SetInteger as *const () as usize),
        ("fmi2SetBoolean", fmi2SetBoolean as *const () as usize),
        ("fmi2SetString", fmi2SetString as *const () as usize),
        ("fmi2GetFMUstate", fmi2GetFMUstate as *const () as usize),
        ("fmi2SetFMUstate", fmi2SetFMUstate as *const () as usize),
        ("fmi2FreeFMUstate", fmi2FreeFMUstate as *const () as usize),
        (
            "fmi2SerializedFMUstateSize",
            fmi2SerializedFMUstateSize as *const () as usize,
        ),
        (
            "fmi2SerializeFMUstate",
            fmi2SerializeFMUstate as *const () as usize,
        ),
        (
            "fmi2DeSerializeFMUstate",
            fmi2DeSerializeFMUstate as *const () as usize,
        ),
        (
            "fmi2GetDirectionalDerivative",
            fmi2GetDirectionalDerivative as *const () as usize,
        ),
        (
            "fmi2SetRealInputDerivatives",
            fmi2SetRealInputDerivatives as *const () as usize,
        ),
        (
            "fmi2GetRealOutputDerivatives",
            fmi2GetRealOutputDerivatives as *const () as usize,
        ),
        ("fmi2DoStep", fmi2DoStep as *const () as usize),
        ("fmi2CancelStep", fmi2CancelStep as *const () as usize),
        ("fmi2GetStatus", fmi2GetStatus as *const () as usize),
        ("fmi2GetRealStatus", fmi2GetRealStatus as *const () as usize),
        (
            "fmi2GetIntegerStatus",
            fmi2GetIntegerStatus as *const () as usize,
        ),
        (
            "fmi2GetBooleanStatus",
            fmi2GetBooleanStatus as *const () as usize,
        ),
        (
            "fmi2GetStringStatus",
            fmi2GetStringStatus as *const () as usize,
        ),
    ];
    for ((name, _), f) in exported.iter().zip(machine::FUNCTIONS) {
        assert_eq!(*name, f.name);
    }
    let s = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_str().unwrap();
    assert_eq!(s(fmi2GetTypesPlatform()), "default");
    assert_eq!(s(fmi2GetVersion()), "2.0");
}

/// Calls function `name` on `f` with valid arguments; `snap`/`bytes` are an FMU state of `f`
/// and its serialization.
fn call(f: &Fmu, name: &str, snap: fmi2FMUstate, bytes: &[u8]) -> fmi2Status {
    let c = f.c;
    let t = f.inst().time();
    let mut real = [0.0f64; 1];
    let mut int = [0 as fmi2Integer; 1];
    let mut boolean = [0 as fmi2Boolean; 1];
    let mut string: [fmi2String; 1] = [null()];
    let n_theta = vr("grid.n_theta");
    let thermal = vr("model.thermal");
    let out = vr("journal.y");
    match name {
        "fmi2SetDebugLogging" => fmi2SetDebugLogging(c, fmi2False, 0, null()),
        "fmi2FreeInstance" => unreachable!(),
        "fmi2SetupExperiment" => fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
        "fmi2EnterInitializationMode" => fmi2EnterInitializationMode(c),
        "fmi2ExitInitializationMode" => fmi2ExitInitializationMode(c),
        "fmi2Terminate" => fmi2Terminate(c),
        "fmi2Reset" => fmi2Reset(c),
        "fmi2GetReal" => fmi2GetReal(c, &SHAFT_SPEED, 1, real.as_mut_ptr()),
        "fmi2GetInteger" => fmi2GetInteger(c, &n_theta, 1, int.as_mut_ptr()),
        "fmi2GetBoolean" => fmi2GetBoolean(c, &thermal, 1, boolean.as_mut_ptr()),
        "fmi2GetString" => fmi2GetString(c, null(), 0, string.as_mut_ptr()),
        "fmi2SetReal" => fmi2SetReal(c, &SHAFT_SPEED, 1, &0.0),
        "fmi2SetInteger" => fmi2SetInteger(c, &n_theta, 1, &36),
        "fmi2SetBoolean" => fmi2SetBoolean(c, &thermal, 1, &fmi2False),
        "fmi2SetString" => fmi2SetString(c, null(), 0, null()),
        "fmi2GetFMUstate" => {
            let mut s = null_mut();
            let st = fmi2GetFMUstate(c, &mut s);
            if !s.is_null() {
                fmi2FreeFMUstate(c, &mut s);
            }
            st
        }
        "fmi2SetFMUstate" => fmi2SetFMUstate(c, snap),
        "fmi2FreeFMUstate" => fmi2FreeFMUstate(c, &mut null_mut()),
        "fmi2SerializedFMUstateSize" => fmi2SerializedFMUstateSize(c, snap, &mut 0),
        "fmi2SerializeFMUstate" => {
            let mut buf = vec![0u8; bytes.len()];
            fmi2SerializeFMUstate(c, snap, buf.as_mut_ptr() as *mut c_char, buf.len())
        }
        "fmi2DeSerializeFMUstate" => {
            let mut s = null_mut();
            fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const c_char, bytes.len(), &mut s)
        }
        "fmi2GetDirectionalDerivative" => {
            fmi2GetDirectionalDerivative(c, &out, 1, &SHAFT_SPEED, 1, &1.0, real.as_mut_ptr())
        }
        "fmi2SetRealInputDerivatives" => fmi2SetRealInputDerivatives(c, &SHAFT_SPEED, 1, &1, &0.0),
        "fmi2GetRealOutputDerivatives" => {
            fmi2GetRealOutputDerivatives(c, &out, 1, &1, real.as_mut_ptr())
        }
        "fmi2DoStep" => fmi2DoStep(c, t, 1e-3, fmi2True),
        "fmi2CancelStep" => fmi2CancelStep(c),
        "fmi2GetStatus" => fmi2GetStatus(c, fmi2DoStepStatus, &mut fmi2OK),
        "fmi2GetRealStatus" => fmi2GetRealStatus(c, fmi2LastSuccessfulTime, real.as_mut_ptr()),
        "fmi2GetIntegerStatus" => fmi2GetIntegerStatus(c, fmi2LastSuccessfulTime, int.as_mut_ptr()),
        "fmi2GetBooleanStatus" => fmi2GetBooleanStatus(c, fmi2Terminated, boolean.as_mut_ptr()),
        "fmi2GetStringStatus" => fmi2GetStringStatus(c, fmi2PendingStatus, string.as_mut_ptr()),
        other => panic!("no call for {other}"),
    }
}

#[test]
fn every_state_function_pair() {
    // Reachable through the API: StepInProgress and StepCanceled need an asynchronous step
    // (never: canRunAsynchronuously=false); Fatal needs a panic (see the guard's unit test);
    // StartAndEnd has no instance (fmi2Instantiate is tested below).
    let reachable = [
        MState::Instantiated,
        MState::InitializationMode,
        MState::StepComplete,
        MState::StepFailed,
        MState::Terminated,
        MState::Error,
    ];
    let mut pairs = 0;
    for &state in &reachable {
        let f = Fmu::in_state(state);
        let snap = f.get_state();
        let bytes = f.serialize(snap);
        for func in machine::FUNCTIONS {
            if ["fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2Instantiate"].contains(&func.name) {
                continue;
            }
            if ["fmi2FreeInstance", "fmi2Reset"].contains(&func.name) {
                let g = Fmu::in_state(state);
                let allowed = func.allowed_in(state);
                assert!(allowed, "{} in {state:?}", func.name);
                if func.name == "fmi2Reset" {
                    assert_eq!(fmi2Reset(g.c), fmi2OK);
                    assert_eq!(g.state(), MState::Instantiated);
                } else {
                    let c = g.c;
                    std::mem::forget(g); // freed here instead of by Drop
                    fmi2FreeInstance(c);
                }
                pairs += 1;
                continue;
            }
            assert_eq!(fmi2SetFMUstate(f.c, snap), fmi2OK, "restore {state:?}");
            assert_eq!(f.state(), state);
            f.clear();
            let st = call(&f, func.name, snap, &bytes);
            let illegal = f.logged("illegal call sequence");
            if func.allowed_in(state) {
                assert!(
                    !illegal,
                    "{} in {state:?} refused: {:?}",
                    func.name,
                    f.messages()
                );
            } else {
                assert_eq!(st, fmi2Error, "{} in {state:?}", func.name);
                assert!(
                    f.logged(&format!(
                        "{}: illegal call sequence: not allowed in state {state:?}",
                        func.name
                    )),
                    "{} in {state:?}: {:?}",
                    func.name,
                    f.messages()
                );
            }
            if st == fmi2Error {
                assert_eq!(
                    f.state(),
                    MState::Error,
                    "{} in {state:?} returned fmi2Error",
                    func.name
                );
                assert!(f
                    .messages()
                    .iter()
                    .any(|m| m.status == fmi2Error as c_int && m.category == "logStatusError"));
            }
            pairs += 1;
        }
        fmi2FreeFMUstate(f.c, &mut { snap });
    }
    assert_eq!(pairs, reachable.len() * 31);
}

// ---------------------------------------------------------------------------------------------
// Sequences, pointers, instantiation.

#[test]
fn illegal_sequences_are_refused_and_logged() {
    let f = Fmu::new();
    assert_eq!(f.get_real(&[SHAFT_SPEED]), Err(fmi2Error)); // no get before init mode
    assert!(f.logged("fmi2GetReal: illegal call sequence: not allowed in state Instantiated"));
    assert_eq!(f.state(), MState::Error);
    // From the error state only reset, free, getters and FMU states help.
    assert_eq!(fmi2EnterInitializationMode(f.c), fmi2Error);
    assert_eq!(fmi2Reset(f.c), fmi2OK);
    assert_eq!(f.state(), MState::Instantiated);
    f.initialise();
    assert_eq!(fmi2ExitInitializationMode(f.c), fmi2Error);
    assert!(f.logged(
        "fmi2ExitInitializationMode: illegal call sequence: not allowed in state StepComplete"
    ));
    // Reset and run again.
    assert_eq!(fmi2Reset(f.c), fmi2OK);
    f.initialise();
    assert_eq!(f.step(0.0, 1e-3), fmi2OK);
    assert_eq!(fmi2Terminate(f.c), fmi2OK);
    assert_eq!(f.step(1e-3, 1e-3), fmi2Error);
    assert!(f.logged("fmi2DoStep: illegal call sequence: not allowed in state Terminated"));
}

#[test]
fn null_pointers_are_refused() {
    // Null instance: refused without a crash.
    assert_eq!(
        fmi2GetReal(null_mut(), &SHAFT_SPEED, 1, &mut 0.0),
        fmi2Error
    );
    assert_eq!(fmi2DoStep(null_mut(), 0.0, 1e-3, fmi2True), fmi2Error);
    fmi2FreeInstance(null_mut());
    // Null callbacks or logger: no instance.
    let g = cguid();
    let name = c"x";
    assert!(fmi2Instantiate(
        name.as_ptr(),
        fmi2CoSimulation,
        g.as_ptr(),
        null(),
        null(),
        0,
        0
    )
    .is_null());
    let no_logger = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    assert!(fmi2Instantiate(
        name.as_ptr(),
        fmi2CoSimulation,
        g.as_ptr(),
        null(),
        &no_logger,
        0,
        0
    )
    .is_null());
    // Null GUID or instance name: no instance, a logged reason.
    let (i, msgs) = Fmu::try_new("x", None, None);
    assert!(
        i.is_none()
            && msgs
                .iter()
                .any(|m| m.text.contains("fmuGUID is a null pointer"))
    );
    {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let cb = callbacks(&log);
        assert!(
            fmi2Instantiate(null(), fmi2CoSimulation, g.as_ptr(), null(), &*cb, 0, 0).is_null()
        );
        assert!(log
            .lock()
            .unwrap()
            .iter()
            .any(|m| m.text.contains("instanceName is null")));
        let me = fmi2Instantiate(
            name.as_ptr(),
            fmi2ModelExchange,
            g.as_ptr(),
            null(),
            &*cb,
            0,
            0,
        );
        assert!(me.is_null());
        assert!(log
            .lock()
            .unwrap()
            .iter()
            .any(|m| m.text.contains("co-simulation only")));
    }
    // Null arrays with n > 0: refused with the argument named; n = 0 needs no array.
    let f = Fmu::new();
    f.initialise();
    let mut x = 0.0;
    assert_eq!(fmi2GetReal(f.c, &SHAFT_SPEED, 0, null_mut()), fmi2OK);
    assert_eq!(fmi2GetReal(f.c, null(), 0, null_mut()), fmi2OK);
    assert_eq!(fmi2GetReal(f.c, null(), 1, &mut x), fmi2Error);
    assert!(f.logged("fmi2GetReal: vr[] is a null pointer"));
    let c = f.c;
    let calls: [(&dyn Fn() -> fmi2Status, &str); 6] = [
        (
            &|| fmi2SetReal(c, &SHAFT_SPEED, 1, null()),
            "fmi2SetReal: value[] is a null pointer",
        ),
        (
            &|| fmi2SetDebugLogging(c, fmi2True, 2, null()),
            "fmi2SetDebugLogging: categories is a null pointer",
        ),
        (
            &|| fmi2GetFMUstate(c, null_mut()),
            "fmi2GetFMUstate: FMUstate is a null pointer",
        ),
        (
            &|| fmi2SetFMUstate(c, null_mut()),
            "fmi2SetFMUstate: FMUstate is a null pointer",
        ),
        (
            &|| fmi2SerializedFMUstateSize(c, null_mut(), &mut 0),
            "FMUstate is a null pointer",
        ),
        (
            &|| fmi2SetRealInputDerivatives(c, &SHAFT_SPEED, 1, null(), &1.0),
            "order[] is a null pointer",
        ),
    ];
    for (call, what) in calls {
        assert_eq!(fmi2Reset(c), fmi2OK);
        f.clear();
        assert_eq!(call(), fmi2Error, "{what}");
        assert!(f.logged(what), "{what}: {:?}", f.messages());
    }
    // A pointer that is not a state of this instance.
    let mut bogus = 0u64;
    assert_eq!(
        fmi2SetFMUstate(f.c, &mut bogus as *mut u64 as fmi2FMUstate),
        fmi2Error
    );
    assert!(f.logged("was not created by this instance"));
}

#[test]
fn wrong_guid_is_refused() {
    let (i, msgs) = Fmu::try_new("x", Some(c"{00000000-0000-0000-0000-000000000000}"), None);
    assert!(i.is_none());
    assert!(
        msgs.iter()
            .any(|m| m.text.contains("wrong GUID") && m.text.contains(guid().unwrap())),
        "{msgs:?}"
    );
}

#[test]
fn resource_locations() {
    for (uri, dir) in [
        (None, None),
        (
            Some("file:///tmp/JournalBearing/resources"),
            Some("/tmp/JournalBearing/resources"),
        ),
        (
            Some("file:/tmp/Journal%20Bearing/resources/"),
            Some("/tmp/Journal Bearing/resources/"),
        ),
        (Some("file://localhost/tmp/r"), Some("/tmp/r")),
    ] {
        let (i, msgs) = Fmu::try_new("r", Some(&cguid()), uri);
        let i = i.unwrap_or_else(|| panic!("{uri:?}: {msgs:?}"));
        assert!(msgs.is_empty(), "{uri:?}: {msgs:?}");
        assert_eq!(i.inst().resource_dir(), dir.map(std::path::Path::new));
    }
    // Not a file URI: instantiated anyway (no resources are needed), with a warning.
    let (i, msgs) = Fmu::try_new("r", Some(&cguid()), Some("http://example.org/r"));
    assert!(i.is_some());
    assert!(msgs
        .iter()
        .any(|m| m.status == fmi2Warning as c_int && m.text.contains("not a file URI")));
}

// ---------------------------------------------------------------------------------------------
// Values.

#[test]
fn bad_input_values_are_refused_and_leave_the_value() {
    let f = Fmu::new();
    f.initialise();
    assert_eq!(
        f.set_real(&[SHAFT_SPEED, EXTERNAL_LOAD], &[10.0, 500.0]),
        fmi2OK
    );
    for (vr_, bad, why) in [
        (SHAFT_SPEED, f64::NAN, "not finite"),
        (SHAFT_SPEED, f64::INFINITY, "not finite"),
        (EXTERNAL_LOAD, f64::NEG_INFINITY, "not finite"),
        (EXTERNAL_LOAD, -1.0, "negative load magnitude is refused"),
        (SHAFT_SPEED, -1.0, "must be >= 0"),
    ] {
        let snap = f.get_state();
        // All-or-nothing: a good value before the bad one is not applied either.
        assert_eq!(f.set_real(&[EXTERNAL_LOAD, vr_], &[700.0, bad]), fmi2Error);
        assert!(f.logged(why), "{bad}: {:?}", f.messages());
        assert_eq!(f.state(), MState::Error);
        assert_eq!(
            f.get_real(&[SHAFT_SPEED, EXTERNAL_LOAD]).unwrap(),
            [10.0, 500.0]
        );
        assert_eq!(fmi2SetFMUstate(f.c, snap), fmi2OK); // back to stepComplete
        assert_eq!(f.state(), MState::StepComplete);
        fmi2FreeFMUstate(f.c, &mut { snap });
        f.clear();
    }
    // Outputs cannot be set; unknown references and wrong types are refused.
    assert_eq!(f.set_real(&[vr("journal.x")], &[0.0]), fmi2Error);
    assert!(f.logged("is an output and cannot be set"));
    assert_eq!(fmi2Reset(f.c), fmi2OK);
    assert_eq!(f.set_real(&[9999], &[0.0]), fmi2Error);
    assert!(f.logged("unknown value reference 9999"));
    assert_eq!(fmi2Reset(f.c), fmi2OK);
    assert_eq!(f.set_real(&[vr("grid.n_theta")], &[36.0]), fmi2Error);
    assert!(f.logged("is a Integer variable, not Real"));
}

#[test]
fn parameters_checked_and_fixed_after_initialisation() {
    let f = Fmu::new();
    // Every parameter of the table is a variable of the same name, start = default.
    let defaults = journal_bearing::params::Params::default();
    for p in journal_bearing::params::PARAMS {
        let v = vars::by_name(p.name).expect(p.name);
        assert_eq!(v.causality, vars::Causality::Parameter);
        assert_eq!(v.start, Some((p.get)(&defaults)), "{}", p.name);
    }
    assert_eq!(f.set_real(&[vr("bearing.clearance")], &[-1e-5]), fmi2Error);
    assert!(
        f.logged("bearing.clearance") && f.logged("outside the admissible range"),
        "{:?}",
        f.messages()
    );
    assert_eq!(fmi2Reset(f.c), fmi2OK);
    assert_eq!(f.set_int("grid.n_theta", 3), fmi2Error);
    assert_eq!(fmi2Reset(f.c), fmi2OK);
    assert_eq!(f.set_bool("model.thermal", false), fmi2OK);
    let mut b = 1;
    f.initialise();
    assert_eq!(fmi2GetBoolean(f.c, &vr("model.thermal"), 1, &mut b), fmi2OK);
    assert_eq!(b, fmi2False);
    let mut n = 0;
    assert_eq!(fmi2GetInteger(f.c, &vr("grid.n_theta"), 1, &mut n), fmi2OK);
    assert_eq!(n, 36);
    assert_eq!(f.set_int("grid.n_theta", 72), fmi2Error);
    assert!(f.logged("has variability fixed"));
}

#[test]
fn communication_point_and_step_size_checked() {
    let f = Fmu::new();
    f.initialise();
    let snap = f.get_state();
    for (t, h, why) in [
        (0.5, 1e-3, "does not match the FMU's time"),
        (0.0, 0.0, "is not a positive finite number"),
        (0.0, -1e-3, "is not a positive finite number"),
        (0.0, f64::NAN, "is not a positive finite number"),
    ] {
        assert_eq!(f.step(t, h), fmi2Error);
        assert!(f.logged(why), "{t} {h}");
        assert_eq!(fmi2SetFMUstate(f.c, snap), fmi2OK);
    }
    assert_eq!(f.step(0.0, 1e-3), fmi2OK);
    // Rounding-level differences in the communication point are accepted.
    assert_eq!(f.step(1e-3 * (1.0 + 1e-13), 1e-3), fmi2OK);
    assert!((f.inst().time() - 2e-3).abs() < 1e-15);
    // The tolerance is relative (1e-9 of the larger of the times and the step): at t = 2 ms,
    // 1e-11 s off (5e-9) is refused, 1e-12 s off (5e-10) accepted.
    let snap2 = f.get_state();
    f.clear();
    assert_eq!(f.step(2e-3 + 1e-11, 1e-3), fmi2Error);
    assert!(f.logged("does not match the FMU's time"));
    assert_eq!(fmi2SetFMUstate(f.c, snap2), fmi2OK);
    assert_eq!(f.step(2e-3 + 1e-12, 1e-3), fmi2OK);
    fmi2FreeFMUstate(f.c, &mut { snap2 });
    fmi2FreeFMUstate(f.c, &mut { snap });
}

/// fmi2SetupExperiment checks its times and tolerance: a start time that is not finite, a stop
/// time before the start or not finite, a tolerance that is not positive and finite are refused
/// with the value named; the instance is then in the error state (reset for the next case).
#[test]
fn setup_experiment_refuses_bad_times_and_tolerances() {
    let f = Fmu::new();
    let cases: [(fmi2Boolean, f64, f64, fmi2Boolean, f64, &str); 6] = [
        (
            fmi2False,
            0.0,
            f64::NAN,
            fmi2False,
            0.0,
            "startTime NaN is not finite",
        ),
        (
            fmi2False,
            0.0,
            1.0,
            fmi2True,
            0.5,
            "stopTime 0.5 is not a finite number >= startTime 1",
        ),
        (
            fmi2False,
            0.0,
            0.0,
            fmi2True,
            f64::INFINITY,
            "stopTime inf is not a finite number",
        ),
        (
            fmi2False,
            0.0,
            0.0,
            fmi2True,
            f64::NAN,
            "stopTime NaN is not a finite number",
        ),
        (
            fmi2True,
            0.0,
            0.0,
            fmi2False,
            0.0,
            "tolerance 0: a tolerance must be",
        ),
        (
            fmi2True,
            f64::INFINITY,
            0.0,
            fmi2False,
            0.0,
            "tolerance inf: a tolerance must be",
        ),
    ];
    for (tol_on, tol, start, stop_on, stop, what) in cases {
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        f.clear();
        assert_eq!(
            fmi2SetupExperiment(f.c, tol_on, tol, start, stop_on, stop),
            fmi2Error,
            "{what}"
        );
        assert!(f.logged(what), "{what}: {:?}", f.messages());
    }
    // Stop time equal to the start time, and an ignored tolerance: accepted.
    assert_eq!(fmi2Reset(f.c), fmi2OK);
    assert_eq!(
        fmi2SetupExperiment(f.c, fmi2False, 0.0, 1.0, fmi2True, 1.0),
        fmi2OK
    );
}

/// Outputs read in initialization mode are those of the initial equilibrium for the values set
/// so far (the model is built and solved on demand), and equal what the instance gives after
/// fmi2ExitInitializationMode; the equilibrium follows the load set before it.
#[test]
fn outputs_in_initialization_mode_are_the_initial_equilibrium() {
    let ecc = vr("eccentricity_ratio");
    let at = |load: f64| {
        let f = Fmu::new();
        f.small();
        f.setup();
        assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
        assert_eq!(f.set_real(&[EXTERNAL_LOAD], &[load]), fmi2OK);
        let during = f
            .get_real(&[ecc])
            .expect("an output in initialization mode");
        assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
        let after = f.get_real(&[ecc]).unwrap();
        assert_eq!(during, after);
        after[0]
    };
    let (e1, e2) = (at(1000.0), at(2000.0));
    assert!(e2 > e1 + 1e-3, "{e1} {e2}");
}

/// After fmi2Reset the next initialisation takes the new values: a new load (same model, its
/// buffers kept) and a new parameter (a new model) give exactly what a fresh instance with
/// those values gives.
#[test]
fn reinitialising_after_reset_takes_the_new_values() {
    let ecc = vr("eccentricity_ratio");
    // Initialises `f` (fresh or reset) with the load and n_z; the eccentricity ratio.
    let init = |f: &Fmu, load: f64, n_z: i32| {
        f.small();
        assert_eq!(f.set_int("grid.n_z", n_z), fmi2OK);
        assert_eq!(f.set_real(&[EXTERNAL_LOAD], &[load]), fmi2OK);
        f.setup();
        assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
        f.get_real(&[ecc]).unwrap()[0]
    };
    let f = Fmu::new();
    f.initialise();
    let e0 = f.get_real(&[ecc]).unwrap()[0];
    for (load, n_z) in [(2000.0, 8), (2000.0, 6), (1000.0, 8)] {
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        let e = init(&f, load, n_z);
        assert_eq!(e, init(&Fmu::new(), load, n_z), "load {load}, n_z {n_z}");
        if load == 1000.0 {
            assert_eq!(e, e0);
        } else {
            assert!(e > e0 + 1e-3, "{e0} {e}");
        }
    }
}

#[test]
fn stop_time_is_enforced() {
    let f = Fmu::new();
    f.small();
    assert_eq!(
        fmi2SetupExperiment(f.c, fmi2True, 1e-6, 0.0, fmi2True, 2e-3),
        fmi2OK
    );
    assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
    assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
    assert_eq!(f.step(0.0, 1e-3), fmi2OK);
    // Past the stop time by more than its tolerance (1e-9 of it): 1e-10 s over 2 ms is 5e-8.
    let snap = f.get_state();
    assert_eq!(f.step(1e-3, 1e-3 + 1e-10), fmi2Error);
    assert!(f.logged("passes the stopTime"));
    assert_eq!(fmi2SetFMUstate(f.c, snap), fmi2OK);
    fmi2FreeFMUstate(f.c, &mut { snap });
    f.clear();
    // Within it (1e-13 s, 5e-11) the step is taken, to the stop time.
    assert_eq!(f.step(1e-3, 1e-3 + 1e-13), fmi2OK);
    assert_eq!(f.step(2e-3, 1e-3), fmi2Error);
    assert!(f.logged("passes the stopTime"));
}

#[test]
fn failing_step_discards_and_asks_to_terminate() {
    let f = Fmu::new();
    f.initialise();
    assert_eq!(f.step(0.0, 1e-3), fmi2OK);
    let before = f.outputs();
    fail_step(&f);
    let m = f.messages();
    let d = m
        .iter()
        .find(|m| m.status == fmi2Discard as c_int)
        .expect("a discard message");
    assert_eq!(d.category, "logStatusDiscard");
    assert!(
        d.text.contains("fmi2DoStep: the step from t = 0.001 s"),
        "{}",
        d.text
    );
    assert!(
        d.text.contains("last successful time 0.001 s"),
        "{}",
        d.text
    );
    let mut t = 0.0;
    assert_eq!(
        fmi2GetRealStatus(f.c, fmi2LastSuccessfulTime, &mut t),
        fmi2OK
    );
    assert_eq!(t, 1e-3);
    let mut term = fmi2False;
    assert_eq!(fmi2GetBooleanStatus(f.c, fmi2Terminated, &mut term), fmi2OK);
    assert_eq!(term, fmi2True);
    assert_eq!(
        f.outputs(),
        before,
        "state left at the last successful time"
    );
    let mut s = fmi2OK;
    assert_eq!(fmi2GetStatus(f.c, fmi2DoStepStatus, &mut s), fmi2Discard);
    assert_eq!(fmi2Terminate(f.c), fmi2OK);
}

// ---------------------------------------------------------------------------------------------
// FMU states.

#[test]
fn restoring_a_state_and_stepping_again_is_bit_identical() {
    let f = Fmu::new();
    f.initialise();
    let ramp = 1000.0 * std::f64::consts::PI / 30.0 / 0.1; // 0 -> 1000 rpm in 0.1 s
    let run = |f: &Fmu, t0: f64, n: usize| -> Vec<Vec<f64>> {
        (0..n)
            .map(|k| {
                let t = t0 + k as f64 * 1e-3;
                assert_eq!(f.set_real(&[SHAFT_SPEED], &[ramp * t]), fmi2OK);
                assert_eq!(
                    fmi2SetRealInputDerivatives(f.c, &SHAFT_SPEED, 1, &1, &ramp),
                    fmi2OK
                );
                assert_eq!(f.step(t, 1e-3), fmi2OK, "{:?}", f.messages());
                f.outputs()
            })
            .collect()
    };
    run(&f, 0.0, 3);
    let s = f.get_state();
    let bytes = f.serialize(s);
    let first = run(&f, 3e-3, 3);
    assert_eq!(fmi2SetFMUstate(f.c, s), fmi2OK);
    assert_eq!(f.inst().time(), 3e-3);
    let again = run(&f, 3e-3, 3);
    assert_eq!(first, again);
    // Through serialization, in another instance.
    let g = Fmu::new();
    let s2 = g.deserialize(&bytes).expect("deserialize");
    assert_eq!(fmi2SetFMUstate(g.c, s2), fmi2OK);
    assert_eq!(g.state(), MState::StepComplete);
    assert_eq!(run(&g, 3e-3, 3), first);
    // Serializing the deserialized state gives the same bytes.
    assert_eq!(g.serialize(s2), bytes);
    let mut s = s;
    assert_eq!(fmi2FreeFMUstate(f.c, &mut s), fmi2OK);
    assert!(s.is_null());
    // A freed state is refused.
    let freed = s2;
    let mut s2 = s2;
    assert_eq!(fmi2FreeFMUstate(g.c, &mut s2), fmi2OK);
    assert_eq!(fmi2SetFMUstate(g.c, freed), fmi2Error);
    assert!(g.logged("was not created by this instance or was freed"));
}

#[test]
fn foreign_and_corrupt_states_are_refused() {
    let f = Fmu::new();
    f.initialise();
    let s = f.get_state();
    let bytes = f.serialize(s);
    let check = |b: &[u8], why: &str| {
        f.clear();
        assert_eq!(f.deserialize(b), Err(fmi2Error), "{why}");
        assert!(
            f.logged("fmi2DeSerializeFMUstate: state refused") && f.logged(why),
            "{why}: {:?}",
            f.messages()
        );
        assert_eq!(fmi2SetFMUstate(f.c, s), fmi2OK);
    };
    check(&bytes[..10], "not a JournalBearing FMU state");
    check(
        b"something else entirely, not a state",
        "not a JournalBearing FMU state",
    );
    let mut b = bytes.clone();
    b[0] ^= 0xff;
    check(&b, "bad magic");
    let mut b = bytes.clone();
    b[8] = b[8].wrapping_add(1); // format version (u32 after the 8-byte magic)
    check(&b, "state format");
    // Another model: the GUID inside differs.
    let g = guid().unwrap().as_bytes();
    let pos = bytes
        .windows(g.len())
        .position(|w| w == g)
        .expect("GUID in the header");
    let mut b = bytes.clone();
    b[pos + 1] = if b[pos + 1] == b'0' { b'1' } else { b'0' };
    check(&b, "written by a model with GUID");
    let mut b = bytes.clone();
    b.push(0);
    check(&b, "integrity digest");
    // Serialize into a buffer of the wrong size.
    let mut buf = vec![0u8; bytes.len() - 1];
    assert_eq!(
        fmi2SerializeFMUstate(f.c, s, buf.as_mut_ptr() as *mut c_char, buf.len()),
        fmi2Error
    );
    assert!(f.logged("ask fmi2SerializedFMUstateSize"));
}

// ---------------------------------------------------------------------------------------------
// Logging.

#[test]
fn debug_logging_categories_and_percent_escaping() {
    let f = Fmu::new();
    f.small();
    f.clear();
    // loggingOn = false: no call logging.
    f.setup();
    assert!(!f.logged("fmi2SetupExperiment"));
    let cats = [c"logCalls".as_ptr()];
    assert_eq!(fmi2SetDebugLogging(f.c, fmi2True, 1, cats.as_ptr()), fmi2OK);
    assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
    assert!(f
        .messages()
        .iter()
        .any(|m| m.category == "logCalls" && m.text == "fmi2EnterInitializationMode"));
    assert_eq!(fmi2SetDebugLogging(f.c, fmi2False, 0, null()), fmi2OK);
    f.clear();
    assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
    assert!(f.messages().is_empty(), "{:?}", f.messages());
    // Unknown category: a warning whose text has `%` escaped for the printf-like logger.
    let bad = [c"100%s".as_ptr()];
    assert_eq!(
        fmi2SetDebugLogging(f.c, fmi2True, 1, bad.as_ptr()),
        fmi2Warning
    );
    let m = f.messages();
    let w = m
        .iter()
        .find(|m| m.status == fmi2Warning as c_int)
        .expect("warning");
    assert_eq!(w.category, "logStatusWarning");
    assert!(w.text.contains("'100%%s'"), "{}", w.text);
    assert!(!w.text.replace("%%", "").contains('%'));
    // logSolver: one line per communication step with the solver's iteration counts.
    let cats = [c"logSolver".as_ptr()];
    assert_eq!(fmi2SetDebugLogging(f.c, fmi2True, 1, cats.as_ptr()), fmi2OK);
    f.clear();
    assert_eq!(f.step(0.0, 1e-3), fmi2OK);
    assert!(f
        .messages()
        .iter()
        .any(|m| m.category == "logSolver" && m.text.contains("coupling iterations")));
    assert!(!f.messages().iter().any(|m| m.category == "logCalls"));
    // Errors are reported even with debug logging off.
    assert_eq!(fmi2SetDebugLogging(f.c, fmi2False, 0, null()), fmi2OK);
    f.clear();
    assert_eq!(f.set_real(&[SHAFT_SPEED], &[f64::NAN]), fmi2Error);
    assert!(f.messages().iter().any(|m| m.category == "logStatusError"));
}

/// Switching a category off silences it, and only it: with `logStatusError` off a refused call
/// still returns fmi2Error but logs nothing, while a warning is still logged; switching it on
/// again brings the messages back.
#[test]
fn a_log_category_switched_off_is_silent() {
    let f = Fmu::new();
    f.small();
    let cats = [c"logStatusError".as_ptr()];
    assert_eq!(
        fmi2SetDebugLogging(f.c, fmi2False, 1, cats.as_ptr()),
        fmi2OK
    );
    f.clear();
    assert_eq!(f.set_real(&[SHAFT_SPEED], &[f64::NAN]), fmi2Error);
    assert!(f.messages().is_empty(), "{:?}", f.messages());
    assert_eq!(fmi2Reset(f.c), fmi2OK);
    let bad = [c"noSuchCategory".as_ptr()];
    assert_eq!(
        fmi2SetDebugLogging(f.c, fmi2True, 1, bad.as_ptr()),
        fmi2Warning
    );
    assert!(f
        .messages()
        .iter()
        .any(|m| m.category == "logStatusWarning" && m.text.contains("noSuchCategory")));
    assert_eq!(fmi2SetDebugLogging(f.c, fmi2True, 1, cats.as_ptr()), fmi2OK);
    f.clear();
    assert_eq!(f.set_real(&[SHAFT_SPEED], &[f64::NAN]), fmi2Error);
    assert!(f.messages().iter().any(|m| m.category == "logStatusError"));
}

/// The status queries: what this FMU can answer (the last successful time, whether it asked
/// to terminate) is tested with the failing step; every other kind is answered `fmi2Discard`
/// with the kind named and why, a kind that does not exist `fmi2Error`.
#[test]
fn status_queries_say_which_kind_is_unavailable_and_why() {
    let f = Fmu::new();
    f.initialise();
    let sync = "fmi2DoStep is synchronous and never returns fmi2Pending";
    let other = "that status has another type";
    let (mut st, mut r, mut i, mut b, mut sv) = (fmi2OK, 0.0, 0, 0, null());
    let cases = [
        ("fmi2GetStatus", fmi2DoStepStatus),
        ("fmi2GetStatus", fmi2PendingStatus),
        ("fmi2GetStatus", fmi2LastSuccessfulTime),
        ("fmi2GetStatus", fmi2Terminated),
        ("fmi2GetRealStatus", fmi2Terminated),
        ("fmi2GetIntegerStatus", fmi2PendingStatus),
        ("fmi2GetBooleanStatus", fmi2DoStepStatus),
        ("fmi2GetStringStatus", fmi2LastSuccessfulTime),
    ];
    let kind_name = |k: fmi2StatusKind| match k {
        fmi2DoStepStatus => "fmi2DoStepStatus",
        fmi2PendingStatus => "fmi2PendingStatus",
        fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime",
        _ => "fmi2Terminated",
    };
    for (func, kind) in cases {
        f.clear();
        let status = match func {
            "fmi2GetStatus" => fmi2GetStatus(f.c, kind, &mut st),
            "fmi2GetRealStatus" => fmi2GetRealStatus(f.c, kind, &mut r),
            "fmi2GetIntegerStatus" => fmi2GetIntegerStatus(f.c, kind, &mut i),
            "fmi2GetBooleanStatus" => fmi2GetBooleanStatus(f.c, kind, &mut b),
            _ => fmi2GetStringStatus(f.c, kind, &mut sv),
        };
        assert_eq!(status, fmi2Discard, "{func} {kind}");
        let why = if matches!(kind, fmi2DoStepStatus | fmi2PendingStatus) {
            sync
        } else {
            other
        };
        let what = format!("{func}: {} not available: {why}", kind_name(kind));
        assert!(f.logged(&what), "{what}: {:?}", f.messages());
        assert_eq!(f.state(), MState::StepComplete, "{what}");
    }
    f.clear();
    assert_eq!(fmi2GetStatus(f.c, 17, &mut st), fmi2Error);
    assert!(
        f.logged("fmi2GetStatus: status kind 17 does not exist"),
        "{:?}",
        f.messages()
    );
}

/// This FMU has no String variables: an empty request needs no arrays and is fine; a value
/// reference is unknown; a null value array with a value reference is a null pointer.
#[test]
fn string_access_is_refused_with_the_reason() {
    let f = Fmu::new();
    f.initialise();
    let vr0: u32 = 0;
    let mut out: fmi2String = null();
    let out_p: *mut fmi2String = &mut out;
    let empty: fmi2String = c"".as_ptr();
    assert_eq!(fmi2GetString(f.c, null(), 0, null_mut()), fmi2OK);
    assert_eq!(fmi2SetString(f.c, &vr0, 0, null()), fmi2OK);
    let cases: [(&dyn Fn() -> fmi2Status, &str); 4] = [
        (
            &|| fmi2GetString(f.c, &vr0, 1, null_mut()),
            "fmi2GetString: value[] is a null pointer",
        ),
        (
            &|| fmi2SetString(f.c, &vr0, 1, null()),
            "fmi2SetString: value[] is a null pointer",
        ),
        (
            &|| fmi2GetString(f.c, &vr0, 1, out_p),
            "fmi2GetString: value reference 0: this FMU has no String variables",
        ),
        (
            &|| fmi2SetString(f.c, &vr0, 1, &empty),
            "fmi2SetString: value reference 0: this FMU has no String variables",
        ),
    ];
    for (call, what) in cases {
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        f.initialise();
        f.clear();
        assert_eq!(call(), fmi2Error, "{what}");
        assert!(f.logged(what), "{what}: {:?}", f.messages());
    }
}

/// fmi2FreeInstance frees: with the call log on, it says so (the last message of the
/// instance), and the instance is gone (the pointer is no longer accepted: the memory is
/// freed, so only the log can be looked at).
#[test]
fn freeing_an_instance_is_logged() {
    let mut f = Fmu::new();
    let cats = [c"logCalls".as_ptr()];
    assert_eq!(fmi2SetDebugLogging(f.c, fmi2True, 1, cats.as_ptr()), fmi2OK);
    f.clear();
    fmi2FreeInstance(f.c);
    f.c = null_mut();
    let msgs = f.messages();
    assert!(
        msgs.last()
            .is_some_and(|m| m.text == "fmi2FreeInstance" && m.category == "logCalls"),
        "{msgs:?}"
    );
}

// ---------------------------------------------------------------------------------------------
// Input derivatives.

/// Outputs after stepping a fresh instance through `steps`: (speed, speed derivative or None,
/// load, load derivative or None) per communication step of 1 ms. Rigid and isothermal: what
/// is tested is how the FMI layer hands the inputs to the model, so the cheapest model does.
fn run_inputs(steps: &[(f64, Option<f64>, f64, Option<f64>)]) -> Vec<Vec<f64>> {
    let f = Fmu::new();
    assert_eq!(f.set_bool("model.elastic", false), fmi2OK);
    assert_eq!(f.set_bool("model.thermal", false), fmi2OK);
    f.initialise();
    let mut out = Vec::new();
    for (k, &(w, dw, load, dl)) in steps.iter().enumerate() {
        assert_eq!(
            f.set_real(&[SHAFT_SPEED, EXTERNAL_LOAD], &[w, load]),
            fmi2OK
        );
        if let Some(d) = dw {
            assert_eq!(
                fmi2SetRealInputDerivatives(f.c, &SHAFT_SPEED, 1, &1, &d),
                fmi2OK
            );
        }
        if let Some(d) = dl {
            assert_eq!(
                fmi2SetRealInputDerivatives(f.c, &EXTERNAL_LOAD, 1, &1, &d),
                fmi2OK
            );
        }
        assert_eq!(f.step(k as f64 * 1e-3, 1e-3), fmi2OK, "{:?}", f.messages());
        out.push(f.outputs());
    }
    out
}

/// The load derivative acts within the step it was set for, and only there: within the step
/// the load is W + ½h dW/dt (the step's mean of the linear extrapolation, docs/model.md §13),
/// so a step at W = 1000 N with dW/dt = 2e5 N/s is bit-identical to a step at 1100 N; after
/// the step the derivative is reset, so the next step at 1000 N without a new derivative is
/// that of the constant-load run.
#[test]
fn load_derivative_moves_the_load_within_its_step_only() {
    let w = 0.0; // at rest: the asperities carry the load
    let ramp = run_inputs(&[(w, None, 1000.0, Some(2e5)), (w, None, 1000.0, None)]);
    let mean = run_inputs(&[(w, None, 1100.0, None), (w, None, 1000.0, None)]);
    let flat = run_inputs(&[(w, None, 1000.0, None), (w, None, 1000.0, None)]);
    assert_eq!(
        ramp, mean,
        "the derivative is the load's mean within the step, then gone"
    );
    assert_ne!(ramp[0], flat[0], "the load derivative changed nothing");
    // A derivative set again for the second step acts again.
    let twice = run_inputs(&[(w, None, 1000.0, Some(2e5)), (w, None, 1000.0, Some(2e5))]);
    assert_ne!(twice[1], ramp[1]);
}

/// The speed derivative likewise: within its step the speed follows ω + (t − t_c) dω/dt, so the
/// journal, spun up faster, rides higher (less contact force) than at constant speed; after the
/// step it is reset, so not setting it again equals setting it to 0.
#[test]
fn speed_derivative_acts_within_its_step_only() {
    let w = 0.0; // spun up from rest (a speed jump is not an input the integrator accepts)
    let acc = 2e4; // rad/s²: +20 rad/s over the 1 ms step
    let contact = vars::by_name("contact_force").unwrap().vr;
    let idx = vars::variables()
        .iter()
        .filter(|v| v.causality == vars::Causality::Output)
        .position(|v| v.vr == contact)
        .unwrap();
    let ramp = run_inputs(&[(w, Some(acc), 1000.0, None), (w + 20.0, None, 1000.0, None)]);
    let zero = run_inputs(&[
        (w, Some(acc), 1000.0, None),
        (w + 20.0, Some(0.0), 1000.0, None),
    ]);
    let flat = run_inputs(&[(w, None, 1000.0, None)]);
    assert_eq!(ramp, zero, "the speed derivative outlived its step");
    assert!(
        ramp[0][idx] < flat[0][idx],
        "speeding up should lower the contact force: {} vs {}",
        ramp[0][idx],
        flat[0][idx]
    );
}

// ---------------------------------------------------------------------------------------------
// Two instances on two threads.

fn startup_run(n: usize) -> Vec<Vec<f64>> {
    let f = Fmu::new();
    f.initialise();
    let ramp = 1000.0 * std::f64::consts::PI / 30.0 / 0.1;
    let mut rows = vec![f.outputs()];
    for k in 0..n {
        let t = k as f64 * 1e-3;
        assert_eq!(f.set_real(&[SHAFT_SPEED], &[ramp * t]), fmi2OK);
        assert_eq!(
            fmi2SetRealInputDerivatives(f.c, &SHAFT_SPEED, 1, &1, &ramp),
            fmi2OK
        );
        assert_eq!(f.step(t, 1e-3), fmi2OK, "{:?}", f.messages());
        rows.push(f.outputs());
    }
    rows
}

#[test]
fn two_instances_on_two_threads_equal_serial() {
    const N: usize = 5;
    let serial = (startup_run(N), startup_run(N));
    let a = std::thread::spawn(|| startup_run(N));
    let b = std::thread::spawn(|| startup_run(N));
    let parallel = (a.join().unwrap(), b.join().unwrap());
    assert_eq!(serial.0, serial.1);
    assert_eq!(parallel, serial);
    // The shaft speeds up: the outputs change along the run.
    assert_ne!(serial.0[0], serial.0[N]);
}
