//! One FMU instance: values, the model, FMU states and the logger. Everything here is called
//! from [`super::abi`] after the state-machine check; functions return the FMI status and log
//! their reason themselves.

use super::description::{self, LOG_CATEGORIES};
use super::machine::MState;
use super::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use super::vars::{self, Input, Source, Status};
use crate::model::{Failure, Limit, Model, ModelError, State, StepInputs};
use crate::params::{Kind, Params};
use crate::profiles::{self, Profiles};
use bincode::Options;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::collections::HashSet;
use std::ffi::CString;
use std::path::PathBuf;

use fmi2Status::*;

/// Relative tolerance between `currentCommunicationPoint` and the FMU's time.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// Index of a log category in [`LOG_CATEGORIES`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cat {
    Warning = 0,
    Discard = 1,
    Error = 2,
    Fatal = 3,
    Solver = 4,
    Calls = 5,
}

/// The host's logger callback.
pub struct Logger {
    pub(crate) callback: fmi2CallbackLogger,
    pub(crate) env: fmi2ComponentEnvironment,
    pub(crate) instance_name: CString,
}

impl Logger {
    /// Passes one message to the host. `%` is escaped (the callback is printf-like) and NULs
    /// are replaced, so any text is safe.
    pub fn send(&self, status: fmi2Status, category: &str, msg: &str) {
        let Some(cb) = self.callback else { return };
        let text = msg.replace('%', "%%").replace('\0', "\\0");
        let (Ok(text), Ok(cat)) = (CString::new(text), CString::new(category)) else {
            return;
        };
        // SAFETY: the callback was supplied by the host through fmi2Instantiate; the strings are
        // NUL-terminated and live for the call; the format string has no conversion specifiers
        // left, so no variadic arguments are read.
        unsafe {
            cb(
                self.env,
                self.instance_name.as_ptr(),
                status as libc::c_int,
                cat.as_ptr(),
                text.as_ptr(),
            );
        }
    }
}

/// Values set by the master: the parameters, the inputs and their derivatives.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Values {
    pub params: Params,
    pub speed: f64,
    pub load: f64,
    /// dω/dt for the next step [rad/s²] (fmi2SetRealInputDerivatives, order 1).
    pub speed_der: f64,
    /// dW/dt for the next step [N/s].
    pub load_der: f64,
}

impl Default for Values {
    fn default() -> Self {
        Values {
            params: Params::default(),
            speed: vars::SHAFT_SPEED_START,
            load: vars::EXTERNAL_LOAD_START,
            speed_der: 0.0,
            load_der: 0.0,
        }
    }
}

/// Everything an FMU state holds (`fmi2GetFMUstate` is a clone of this).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Snapshot {
    pub machine: MState,
    pub values: Values,
    pub experiment: Option<(f64, Option<f64>)>,
    pub time: f64,
    pub terminated: bool,
    /// How the last step ended (the `status` output).
    pub status: Status,
    /// The model's parameters and state, if the model exists.
    pub model: Option<(Params, State)>,
    pub model_dirty: bool,
}

/// Length of the SHA-256 integrity digest that ends a serialized state [bytes].
pub const DIGEST_LEN: usize = 32;

/// Serialized FMU state: a versioned envelope around the [`Snapshot`].
#[derive(Serialize, Deserialize)]
struct Envelope {
    header: Header,
    snapshot: Snapshot,
}

#[derive(Serialize, Deserialize, PartialEq, Debug)]
struct Header {
    magic: [u8; 8],
    format: u32,
    crate_version: String,
    guid: String,
    /// n_theta, n_z, n_r_shell, n_film, n_r_journal of the model in the state.
    grid: [u64; 5],
}

const MAGIC: [u8; 8] = *b"JBFMUST\0";
/// Version of the serialized-state layout; bump when `Envelope` or `State` change.
pub const STATE_FORMAT: u32 = 5;

fn grid_of(p: &Params) -> [u64; 5] {
    [p.n_theta, p.n_z, p.n_r_shell, p.n_film, p.n_r_journal].map(|n| n as u64)
}

pub struct Instance {
    /// [`INSTANCE_MAGIC`] while alive: catches a pointer that is not an instance of this FMU.
    pub(crate) magic: u64,
    pub(crate) name: String,
    pub(crate) logger: Logger,
    pub(crate) log_on: [bool; 6],
    pub(crate) logging_on: bool,
    pub(crate) state: MState,
    pub(crate) resource_dir: Option<PathBuf>,
    pub(crate) values: Values,
    pub(crate) experiment: Option<(f64, Option<f64>)>,
    pub(crate) time: f64,
    pub(crate) model: Option<Model>,
    /// Values that the initial equilibrium depends on changed since it was computed.
    pub(crate) model_dirty: bool,
    /// The slave wants to terminate (after a discarded step).
    pub(crate) terminated: bool,
    /// How the last step ended (the `status` output).
    pub(crate) status: Status,
    /// FMU states handed out by this instance (addresses of boxed snapshots).
    pub(crate) states: HashSet<usize>,
    /// Field profiles, recomputed from the model by every fmi2GetReal that reads one.
    pub(crate) profiles: Box<Profiles>,
}

pub const INSTANCE_MAGIC: u64 = 0x4a42_464d_5532_0001;

impl Instance {
    pub fn new(
        name: String,
        logger: Logger,
        logging_on: bool,
        resource_dir: Option<PathBuf>,
    ) -> Self {
        let mut i = Instance {
            magic: INSTANCE_MAGIC,
            name,
            logger,
            log_on: [true; 6],
            logging_on,
            state: MState::Instantiated,
            resource_dir,
            values: Values::default(),
            experiment: None,
            time: 0.0,
            model: None,
            model_dirty: true,
            terminated: false,
            status: Status::Running,
            states: HashSet::new(),
            profiles: Box::default(),
        };
        i.log_on[Cat::Solver as usize] = logging_on;
        i.log_on[Cat::Calls as usize] = logging_on;
        i
    }

    /// The state-machine state (for tests and diagnostics).
    pub fn state(&self) -> MState {
        self.state
    }

    /// The FMU's current time (the last successful communication point) [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The resource directory decoded from `fmuResourceLocation`, if any.
    pub fn resource_dir(&self) -> Option<&std::path::Path> {
        self.resource_dir.as_deref()
    }

    pub fn enabled(&self, cat: Cat) -> bool {
        self.log_on[cat as usize]
    }

    /// Logs in a category (if enabled).
    pub fn log(&self, status: fmi2Status, cat: Cat, msg: &str) {
        if self.enabled(cat) {
            self.logger
                .send(status, LOG_CATEGORIES[cat as usize].0, msg);
        }
    }

    /// Logs `msg` with `status` in the matching status category and returns `status`.
    pub fn fail(&self, status: fmi2Status, msg: &str) -> fmi2Status {
        let cat = match status {
            fmi2Warning => Cat::Warning,
            fmi2Discard => Cat::Discard,
            fmi2Fatal => Cat::Fatal,
            _ => Cat::Error,
        };
        self.log(status, cat, msg);
        status
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> fmi2Status {
        self.logging_on = on;
        if categories.is_empty() {
            self.log_on[Cat::Solver as usize] = on;
            self.log_on[Cat::Calls as usize] = on;
            return fmi2OK;
        }
        let mut status = fmi2OK;
        for c in categories {
            if c == "logAll" {
                self.log_on = [on; 6];
            } else if let Some(i) = LOG_CATEGORIES.iter().position(|(n, _)| n == c) {
                self.log_on[i] = on;
            } else {
                let known: Vec<_> = LOG_CATEGORIES.iter().map(|c| c.0).collect();
                status = self.fail(
                    fmi2Warning,
                    &format!(
                        "fmi2SetDebugLogging: unknown log category '{c}' ignored (known: {})",
                        known.join(", ")
                    ),
                );
            }
        }
        status
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> fmi2Status {
        if !start.is_finite() {
            return self.fail(
                fmi2Error,
                &format!("fmi2SetupExperiment: startTime {start} is not finite"),
            );
        }
        if let Some(s) = stop {
            if !s.is_finite() || s < start {
                return self.fail(
                    fmi2Error,
                    &format!(
                        "fmi2SetupExperiment: stopTime {s} is not a finite number >= startTime {start}"
                    ),
                );
            }
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return self.fail(
                    fmi2Error,
                    &format!(
                        "fmi2SetupExperiment: toleranceDefined with tolerance {tol}: a tolerance must be \
                         a positive finite number"
                    ),
                );
            }
            self.log(
                fmi2OK,
                Cat::Solver,
                &format!(
                    "fmi2SetupExperiment: tolerance {tol} not used; the solver tolerances are the \
                     parameters solver.elastic_tolerance and solver.thermal_tolerance"
                ),
            );
        }
        self.experiment = Some((start, stop));
        self.time = start;
        self.model_dirty = true;
        fmi2OK
    }

    pub fn enter_initialization_mode(&mut self) -> fmi2Status {
        self.state = MState::InitializationMode;
        if self.experiment.is_none() {
            self.experiment = Some((0.0, None));
            self.time = 0.0;
            return self.fail(
                fmi2Warning,
                "fmi2EnterInitializationMode: fmi2SetupExperiment was not called; startTime 0 assumed",
            );
        }
        fmi2OK
    }

    /// Builds the model (if the parameters changed) and finds the initial equilibrium.
    fn ensure_model(&mut self, func: &str) -> fmi2Status {
        if !self.model_dirty && self.model.is_some() {
            return fmi2OK;
        }
        let t0 = self.experiment.map(|e| e.0).unwrap_or(0.0);
        let mut model = match self.model.take() {
            Some(m) if m.params() == &self.values.params => m,
            _ => match Model::new(self.values.params.clone()) {
                Ok(m) => m,
                Err(e) => {
                    return self.fail(
                        fmi2Error,
                        &format!("{func}: the model cannot be built: {e}"),
                    )
                }
            },
        };
        if let Err(e) = model.initialize(t0, self.values.load) {
            self.model = Some(model);
            self.model_dirty = true;
            return self.fail(
                fmi2Error,
                &format!("{func}: initial equilibrium not found: {e}"),
            );
        }
        self.model = Some(model);
        self.model_dirty = false;
        self.time = t0;
        fmi2OK
    }

    pub fn exit_initialization_mode(&mut self) -> fmi2Status {
        let s = self.ensure_model("fmi2ExitInitializationMode");
        if s == fmi2OK {
            self.state = MState::StepComplete;
            self.terminated = false;
            self.status = Status::Running;
        }
        s
    }

    pub fn terminate(&mut self) -> fmi2Status {
        self.state = MState::Terminated;
        fmi2OK
    }

    pub fn reset(&mut self) -> fmi2Status {
        self.state = MState::Instantiated;
        self.values = Values::default();
        self.experiment = None;
        self.time = 0.0;
        self.model = None;
        self.model_dirty = true;
        self.terminated = false;
        self.status = Status::Running;
        fmi2OK
    }

    fn var(&self, func: &str, vr: u32, kind: Kind) -> Result<&'static vars::Var, fmi2Status> {
        match vars::by_vr(vr) {
            Some(v) if v.kind == kind => Ok(v),
            Some(v) => Err(self.fail(
                fmi2Error,
                &format!(
                    "{func}: value reference {vr} ('{}') is a {:?} variable, not {kind:?}",
                    v.name, v.kind
                ),
            )),
            None => Err(self.fail(
                fmi2Error,
                &format!(
                    "{func}: unknown value reference {vr} (this FMU has {} variables)",
                    vars::variables().len()
                ),
            )),
        }
    }

    /// Reads variables of one kind (numerically: booleans as 0/1).
    pub fn get(&mut self, func: &str, kind: Kind, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
        let mut need_outputs = false;
        for &vr in vrs {
            match self.var(func, vr, kind) {
                Ok(v) => need_outputs |= matches!(v.source, Source::Output(_) | Source::Profile(_)),
                Err(s) => return s,
            }
        }
        if need_outputs {
            if self.state == MState::InitializationMode {
                let s = self.ensure_model(func);
                if s != fmi2OK {
                    return s;
                }
            } else if self.model.is_none() {
                return self.fail(
                    fmi2Error,
                    &format!("{func}: outputs are not available: the model was never initialised"),
                );
            }
        }
        let outputs = self.model.as_ref().map(|m| *m.outputs());
        if vrs
            .iter()
            .any(|&vr| matches!(vars::by_vr(vr).map(|v| v.source), Some(Source::Profile(_))))
        {
            let m = self.model.as_ref().expect("checked above");
            profiles::from_model(m, &mut self.profiles);
        }
        for (i, &vr) in vrs.iter().enumerate() {
            let v = vars::by_vr(vr).expect("checked above");
            out[i] = match v.source {
                Source::Param(p) => (p.get)(&self.values.params),
                Source::Input(Input::ShaftSpeed) => self.values.speed,
                Source::Input(Input::ExternalLoad) => self.values.load,
                Source::Output(o) => (o.get)(outputs.as_ref().expect("checked above")),
                Source::Profile(slot) => self.profiles.get(slot),
                Source::Status => self.status as i32 as f64,
            };
        }
        fmi2OK
    }

    /// Sets variables of one kind; all values are checked first, so nothing changes on error.
    pub fn set(&mut self, func: &str, kind: Kind, vrs: &[u32], vals: &[f64]) -> fmi2Status {
        let mut new = self.values.clone();
        for (&vr, &x) in vrs.iter().zip(vals) {
            let v = match self.var(func, vr, kind) {
                Ok(v) => v,
                Err(s) => return s,
            };
            match v.source {
                Source::Param(p) => {
                    if !matches!(
                        self.state,
                        MState::Instantiated | MState::InitializationMode
                    ) {
                        return self.fail(
                            fmi2Error,
                            &format!(
                                "{func}: parameter '{}' has variability fixed: it can be set only before \
                                 fmi2ExitInitializationMode (state now {:?})",
                                v.name, self.state
                            ),
                        );
                    }
                    if let Err(e) = p.check(x) {
                        return self.fail(fmi2Error, &format!("{func}: {e}; value unchanged"));
                    }
                    (p.set)(&mut new.params, x);
                }
                Source::Input(which) => {
                    if !x.is_finite() || x < 0.0 {
                        let why = if x.is_finite() {
                            match which {
                                Input::ExternalLoad => "a negative load magnitude is refused (the direction is the parameter load_angle)",
                                Input::ShaftSpeed => "the shaft speed must be >= 0 (the journal spins counter-clockwise)",
                            }
                        } else {
                            "the value is not finite"
                        };
                        return self.fail(
                            fmi2Error,
                            &format!("{func}: {} = {x}: {why}; value unchanged", v.name),
                        );
                    }
                    match which {
                        Input::ShaftSpeed => new.speed = x,
                        Input::ExternalLoad => new.load = x,
                    }
                }
                Source::Output(_) | Source::Profile(_) | Source::Status => {
                    return self.fail(
                        fmi2Error,
                        &format!("{func}: '{}' is an output and cannot be set", v.name),
                    );
                }
            }
        }
        if self.state != MState::StepComplete && new != self.values {
            // Parameters and load define the initial equilibrium.
            self.model_dirty = true;
        }
        self.values = new;
        fmi2OK
    }

    pub fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        vals: &[f64],
    ) -> fmi2Status {
        const F: &str = "fmi2SetRealInputDerivatives";
        let mut new = self.values.clone();
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(vals) {
            let v = match self.var(F, vr, Kind::Real) {
                Ok(v) => v,
                Err(s) => return s,
            };
            let Source::Input(which) = v.source else {
                return self.fail(fmi2Error, &format!("{F}: '{}' is not an input", v.name));
            };
            if order != 1 {
                return self.fail(
                    fmi2Error,
                    &format!(
                        "{F}: derivative order {order} of '{}' refused: only order 1 is supported",
                        v.name
                    ),
                );
            }
            if !x.is_finite() {
                return self.fail(
                    fmi2Error,
                    &format!(
                        "{F}: derivative of '{}' = {x} is not finite; unchanged",
                        v.name
                    ),
                );
            }
            match which {
                Input::ShaftSpeed => new.speed_der = x,
                Input::ExternalLoad => new.load_der = x,
            }
        }
        self.values = new;
        fmi2OK
    }

    pub fn do_step(&mut self, tc: f64, h: f64) -> fmi2Status {
        const F: &str = "fmi2DoStep";
        if !(h > 0.0 && h.is_finite()) {
            return self.fail(
                fmi2Error,
                &format!("{F}: communicationStepSize {h} is not a positive finite number"),
            );
        }
        let tol = TIME_TOLERANCE * tc.abs().max(self.time.abs()).max(h);
        if !tc.is_finite() || (tc - self.time).abs() > tol {
            return self.fail(
                fmi2Error,
                &format!(
                    "{F}: currentCommunicationPoint {tc} does not match the FMU's time {}",
                    self.time
                ),
            );
        }
        // The end of the step must be a new, finite time: t + h == t (h below the resolution of
        // t) would be a step that goes nowhere, t + h = inf one that never ends.
        let end = self.time + h;
        if !end.is_finite() || end <= self.time {
            return self.fail(
                fmi2Error,
                &format!(
                    "{F}: the step from t = {} s by {h} s ends at {end}: not a finite time after t \
                     (the step size is below the resolution of t or the end overflows)",
                    self.time
                ),
            );
        }
        if let Some((_, Some(stop))) = self.experiment {
            if tc + h > stop + TIME_TOLERANCE * stop.abs().max(h) {
                return self.fail(
                    fmi2Error,
                    &format!("{F}: step to {} passes the stopTime {stop}", tc + h),
                );
            }
        }
        let v = &self.values;
        let inputs = StepInputs {
            speed: v.speed,
            speed_rate: v.speed_der,
            load: (v.load + 0.5 * h * v.load_der).max(0.0),
        };
        if self.enabled(Cat::Solver) {
            self.log(
                fmi2OK,
                Cat::Solver,
                &format!("{F}: t = {tc}, h = {h}, inputs {inputs:?}"),
            );
        }
        let Some(model) = self.model.as_mut() else {
            return self.fail(fmi2Error, &format!("{F}: the model was never initialised"));
        };
        match model.step(h, &inputs) {
            Ok(()) => {
                // The FMU's clock advances by h from its own time (that of the model), never
                // from the master's currentCommunicationPoint: within the tolerance the two may
                // differ, and tc + h could then lie before the FMU's time.
                self.time = end;
                self.values.speed_der = 0.0;
                self.values.load_der = 0.0;
                if self.enabled(Cat::Solver) {
                    let model = self.model.as_ref().expect("stepped above");
                    let f = &model.state().forces;
                    let o = model.outputs();
                    let st = model.step_stats();
                    self.log(
                        fmi2OK,
                        Cat::Solver,
                        &format!(
                            "{F}: reached t = {} s; internal steps {} accepted, {} rejected ({} retried at the squeeze film's kink), {} failed; \
                             {} Reynolds solves, {} coupling passes, {} back-substitutions, {} stiffness updates; \
                             thermal steps {} accepted, {} rejected ({} heat solves, {} film re-solves); \
                             last solve: {} active-set and {} coupling iterations; \
                             eccentricity ratio {:.6}, contact force {:.6e} N",
                            self.time,
                            st.steps_accepted,
                            st.steps_rejected,
                            st.kink_retries,
                            st.steps_failed,
                            st.reynolds_solves,
                            st.coupling_passes,
                            st.back_substitutions,
                            st.stiffness_updates,
                            st.thermal_steps,
                            st.thermal_rejected,
                            st.thermal_solves,
                            st.thermal_film_solves,
                            f.lcp_iterations,
                            f.coupling_iterations,
                            o.eccentricity_ratio,
                            o.contact_force
                        ),
                    );
                }
                fmi2OK
            }
            Err(e) => {
                self.terminated = true;
                let (kind, status) = match &e {
                    ModelError::InvalidInput(_) => ("refused", Status::Refused),
                    ModelError::Limit(Limit::ThermalSeizure { .. }) => {
                        ("ended", Status::ThermalSeizure)
                    }
                    ModelError::Limit(Limit::LoadBeyondCapacity { .. }) => {
                        ("refused", Status::LoadBeyondCapacity)
                    }
                    ModelError::NoConvergence {
                        failure: Failure::Eccentricity { .. },
                        ..
                    } => ("failed", Status::JournalOutside),
                    ModelError::NoConvergence { .. } => ("failed", Status::NoConvergence),
                };
                self.status = status;
                self.fail(
                    fmi2Discard,
                    &format!(
                        "{F}: the step from t = {tc} s by {h} s {kind}: {e}; the state stays at the last \
                         successful time {} s (fmi2LastSuccessfulTime) and the FMU asks to terminate",
                        self.time
                    ),
                )
            }
        }
    }

    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            machine: self.state,
            values: self.values.clone(),
            experiment: self.experiment,
            time: self.time,
            terminated: self.terminated,
            status: self.status,
            model: self
                .model
                .as_ref()
                .map(|m| (m.params().clone(), m.state().clone())),
            model_dirty: self.model_dirty,
        }
    }

    /// Restores a snapshot; nothing changes on error.
    pub fn restore(&mut self, s: &Snapshot) -> fmi2Status {
        const F: &str = "fmi2SetFMUstate";
        if let Err(e) = Self::check_snapshot(s) {
            return self.fail(fmi2Error, &format!("{F}: the state was refused: {e}"));
        }
        let model = match &s.model {
            None => None,
            Some((params, state)) => {
                let mut m = match self.model.take() {
                    Some(m) if m.params() == params => m,
                    other => {
                        self.model = other;
                        match Model::new(params.clone()) {
                            Ok(m) => m,
                            Err(e) => {
                                return self.fail(
                                    fmi2Error,
                                    &format!("{F}: the state's model cannot be built: {e}"),
                                )
                            }
                        }
                    }
                };
                if let Err(e) = m.set_state(state) {
                    self.model = Some(m);
                    return self.fail(
                        fmi2Error,
                        &format!("{F}: the state was refused by the model: {e}"),
                    );
                }
                Some(m)
            }
        };
        self.model = model;
        self.state = s.machine;
        self.values = s.values.clone();
        self.experiment = s.experiment;
        self.time = s.time;
        self.terminated = s.terminated;
        self.status = s.status;
        self.model_dirty = s.model_dirty;
        fmi2OK
    }

    fn envelope_header(&self, s: &Snapshot) -> Result<Header, String> {
        Ok(Header {
            magic: MAGIC,
            format: STATE_FORMAT,
            crate_version: env!("CARGO_PKG_VERSION").to_owned(),
            guid: description::guid()?.to_owned(),
            grid: s.model.as_ref().map(|(p, _)| grid_of(p)).unwrap_or([0; 5]),
        })
    }

    /// The serialized state: the bincode [`Envelope`] followed by the SHA-256 digest of it
    /// ([`DIGEST_LEN`] bytes), so that any change of the bytes is detected on reading.
    pub fn serialize(&self, s: &Snapshot) -> Result<Vec<u8>, fmi2Status> {
        let header = self
            .envelope_header(s)
            .map_err(|e| self.fail(fmi2Error, &e))?;
        let env = Envelope {
            header,
            snapshot: s.clone(),
        };
        let mut bytes = bincode::serialize(&env)
            .map_err(|e| self.fail(fmi2Error, &format!("fmi2SerializeFMUstate: {e}")))?;
        let digest = Sha256::digest(&bytes);
        bytes.extend_from_slice(&digest);
        Ok(bytes)
    }

    /// Reads a serialized state: header (magic, format, version, GUID), then the integrity
    /// digest over the whole envelope, then the envelope, then every field of the snapshot
    /// ([`Instance::check_snapshot`]); the model checks its own state when it is set.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot, fmi2Status> {
        const F: &str = "fmi2DeSerializeFMUstate";
        let refuse = |why: String| self.fail(fmi2Error, &format!("{F}: state refused: {why}"));
        // Never allocate more than the bytes given, whatever a length field says.
        let opts = bincode::DefaultOptions::new()
            .with_fixint_encoding()
            .allow_trailing_bytes()
            .with_limit(bytes.len() as u64);
        let header: Header = opts
            .deserialize(bytes)
            .map_err(|e| refuse(format!("not a JournalBearing FMU state ({e})")))?;
        if header.magic != MAGIC {
            return Err(refuse("not a JournalBearing FMU state (bad magic)".into()));
        }
        if header.format != STATE_FORMAT {
            return Err(refuse(format!(
                "state format {} but this build reads format {STATE_FORMAT}",
                header.format
            )));
        }
        if header.crate_version != env!("CARGO_PKG_VERSION") {
            return Err(refuse(format!(
                "written by journal-bearing {} but this is {}",
                header.crate_version,
                env!("CARGO_PKG_VERSION")
            )));
        }
        let guid = description::guid().map_err(&refuse)?;
        if header.guid != guid {
            return Err(refuse(format!(
                "written by a model with GUID {} but this FMU's GUID is {guid}",
                header.guid
            )));
        }
        let Some(body_len) = bytes.len().checked_sub(DIGEST_LEN) else {
            return Err(refuse(format!(
                "{} bytes: shorter than its integrity digest (truncated)",
                bytes.len()
            )));
        };
        let (body, digest) = bytes.split_at(body_len);
        if Sha256::digest(body).as_slice() != digest {
            return Err(refuse(
                "integrity digest (SHA-256) does not match: the bytes were changed or truncated"
                    .into(),
            ));
        }
        let env: Envelope = opts
            .deserialize(body)
            .map_err(|e| refuse(format!("corrupt ({e})")))?;
        let used = bincode::serialized_size(&env).map_err(|e| refuse(e.to_string()))?;
        if used != body.len() as u64 {
            return Err(refuse(format!(
                "size {} but the state is {} bytes",
                bytes.len(),
                used as usize + DIGEST_LEN
            )));
        }
        if let Some((p, _)) = &env.snapshot.model {
            if grid_of(p) != env.header.grid {
                return Err(refuse(
                    "grid sizes in the header and the state disagree".into(),
                ));
            }
        }
        Self::check_snapshot(&env.snapshot).map_err(refuse)?;
        Ok(env.snapshot)
    }

    /// Checks every field of a snapshot: a machine state an instance can be restored to,
    /// admissible parameter and input values, finite times in order; with a model, parameters
    /// that build one, a model state that passes [`Model::check_state`] and times that agree.
    pub fn check_snapshot(s: &Snapshot) -> Result<(), String> {
        use MState::*;
        if !matches!(
            s.machine,
            Instantiated | InitializationMode | StepComplete | StepFailed | Terminated | Error
        ) {
            return Err(format!("machine state {:?} cannot be restored", s.machine));
        }
        let v = &s.values;
        for p in crate::params::PARAMS {
            p.check((p.get)(&v.params)).map_err(|e| e.0)?;
        }
        for (name, x) in [("shaft_speed", v.speed), ("external_load", v.load)] {
            if !(x.is_finite() && x >= 0.0) {
                return Err(format!("{name} = {x} is not a finite number >= 0"));
            }
        }
        for (name, x) in [
            ("speed derivative", v.speed_der),
            ("load derivative", v.load_der),
        ] {
            if !x.is_finite() {
                return Err(format!("{name} = {x} is not finite"));
            }
        }
        if !s.time.is_finite() {
            return Err(format!("time {} is not finite", s.time));
        }
        if let Some((start, stop)) = s.experiment {
            let stop_ok = stop.is_none_or(|e| e.is_finite() && e >= start);
            if !start.is_finite() || !stop_ok || s.time < start {
                return Err(format!(
                    "experiment (start {start}, stop {stop:?}) and time {} are not in order",
                    s.time
                ));
            }
        }
        if let Some((params, state)) = &s.model {
            params.validate().map_err(|e| e.0)?;
            Model::check_state(params, state).map_err(|e| e.to_string())?;
            if state.initialized
                && (state.time - s.time).abs()
                    > TIME_TOLERANCE * state.time.abs().max(s.time.abs()).max(1.0)
            {
                return Err(format!(
                    "the model's time {} differs from the FMU's time {}",
                    state.time, s.time
                ));
            }
        }
        Ok(())
    }
}

/// Decodes an `fmuResourceLocation` URI (`file:///abs/path`, `file://localhost/abs/path`,
/// `file:/abs/path`, percent-encoded) into a path; `None` for anything else.
pub fn resource_path(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let path = if let Some(r) = rest.strip_prefix("//") {
        // authority: empty or localhost
        let slash = r.find('/')?;
        let (auth, p) = r.split_at(slash);
        if !(auth.is_empty() || auth.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        p
    } else {
        rest
    };
    if !path.starts_with('/') {
        return None;
    }
    let b = path.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' && i + 2 < b.len() {
            let hex = std::str::from_utf8(&b[i + 1..i + 3]).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    use std::os::unix::ffi::OsStringExt;
    Some(PathBuf::from(std::ffi::OsString::from_vec(out)))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An instance in initialization mode on a small rigid isothermal model, 24 × `n_z`.
    fn in_initialization_mode(n_z: usize) -> Instance {
        let logger = Logger {
            callback: None,
            env: std::ptr::null_mut(),
            instance_name: std::ffi::CString::default(),
        };
        let mut inst = Instance::new("t".into(), logger, false, None);
        inst.values.params.n_theta = 24;
        inst.values.params.n_z = n_z;
        inst.values.params.elastic_on = false;
        inst.values.params.thermal_on = false;
        assert_eq!(inst.setup_experiment(None, 0.0, None), fmi2OK);
        assert_eq!(inst.enter_initialization_mode(), fmi2OK);
        inst
    }

    /// As [`in_initialization_mode`], initialised (24 × 4).
    fn initialised() -> Instance {
        let mut inst = in_initialization_mode(4);
        assert_eq!(inst.exit_initialization_mode(), fmi2OK);
        inst
    }

    /// A model built in initialization mode (for an output read there) is kept when only an
    /// input changes before fmi2ExitInitializationMode: the same model (its buffers) solves the
    /// new equilibrium, no rebuild.
    #[test]
    fn the_model_is_kept_when_only_an_input_changes() {
        let mut inst = in_initialization_mode(4);
        let ecc = vars::by_name("eccentricity_ratio").unwrap().vr;
        let mut e = [0.0];
        assert_eq!(inst.get("fmi2GetReal", Kind::Real, &[ecc], &mut e), fmi2OK);
        let buffer = inst.model.as_ref().unwrap().film().as_ptr();
        let load = vars::by_name("external_load").unwrap().vr;
        assert_eq!(
            inst.set("fmi2SetReal", Kind::Real, &[load], &[2000.0]),
            fmi2OK
        );
        assert_eq!(inst.exit_initialization_mode(), fmi2OK);
        let mut e2 = [0.0];
        assert_eq!(inst.get("fmi2GetReal", Kind::Real, &[ecc], &mut e2), fmi2OK);
        assert!(e2[0] > e[0] + 1e-3, "{e:?} {e2:?}");
        assert_eq!(inst.model.as_ref().unwrap().film().as_ptr(), buffer);
        // A parameter changed in initialization mode after the model was built: a new model.
        let mut inst = in_initialization_mode(4);
        assert_eq!(inst.get("fmi2GetReal", Kind::Real, &[ecc], &mut e), fmi2OK);
        let n_z = vars::by_name("grid.n_z").unwrap().vr;
        assert_eq!(
            inst.set("fmi2SetInteger", Kind::Integer, &[n_z], &[6.0]),
            fmi2OK
        );
        assert_eq!(inst.exit_initialization_mode(), fmi2OK);
        assert_eq!(inst.model.as_ref().unwrap().params().n_z, 6);
    }

    /// Restoring a state keeps the instance's model when the state's parameters are the same
    /// (its buffers are reused), and builds the state's own model when they differ: the
    /// restored instance then steps as the one the state was taken from.
    #[test]
    fn restoring_a_state_keeps_or_replaces_the_model_by_its_parameters() {
        let mut a = initialised();
        let snap = a.snapshot();
        let buffer = a.model.as_ref().unwrap().film().as_ptr();
        assert_eq!(a.do_step(0.0, 1e-3), fmi2OK);
        let stepped = *a.model.as_ref().unwrap().outputs();
        assert_eq!(a.restore(&snap), fmi2OK);
        assert_eq!(a.model.as_ref().unwrap().film().as_ptr(), buffer);
        // Another instance on a different grid takes the state, model and all.
        let mut b = in_initialization_mode(6);
        assert_eq!(b.exit_initialization_mode(), fmi2OK);
        assert_eq!(b.restore(&snap), fmi2OK);
        assert_eq!(b.model.as_ref().unwrap().params().n_z, 4);
        assert_eq!(b.do_step(0.0, 1e-3), fmi2OK);
        assert_eq!(*b.model.as_ref().unwrap().outputs(), stepped);
    }

    /// A snapshot whose experiment and times are out of order is refused: a stop time that is
    /// not finite or before the start, a start that is not finite, a time before the start, a
    /// model time off the FMU's time by more than 1e-9 of the larger (or of 1 s).
    #[test]
    fn a_snapshot_with_times_out_of_order_is_refused() {
        let inst = initialised();
        let good = inst.snapshot();
        assert!(Instance::check_snapshot(&good).is_ok());
        let with = |f: &dyn Fn(&mut Snapshot)| {
            let mut s = good.clone();
            f(&mut s);
            Instance::check_snapshot(&s)
        };
        assert!(with(&|s| s.experiment = Some((0.0, Some(f64::INFINITY)))).is_err());
        assert!(with(&|s| s.experiment = Some((0.0, Some(-1.0)))).is_err());
        assert!(with(&|s| s.experiment = Some((f64::NAN, None))).is_err());
        assert!(with(&|s| s.experiment = Some((0.5, None))).is_err());
        assert!(with(&|s| s.experiment = Some((0.0, Some(0.0)))).is_ok());
        // At t = 100 s the tolerance is 1e-7 s: 1e-9 s apart is accepted, 1e-6 s refused.
        let apart = |dt: f64| {
            with(&|s| {
                s.time = 100.0;
                if let Some((_, st)) = &mut s.model {
                    st.time = 100.0 + dt;
                }
            })
        };
        assert!(apart(1e-9).is_ok());
        assert!(apart(1e-6).is_err());
    }

    /// The header of a serialized state carries the grid of the model in it, and a state whose
    /// header grid disagrees with its model's (a hand-made one, with a valid digest) is
    /// refused.
    #[test]
    fn the_state_header_carries_the_grid_and_must_agree() {
        let inst = initialised();
        let bytes = inst.serialize(&inst.snapshot()).unwrap();
        let body = &bytes[..bytes.len() - DIGEST_LEN];
        let opts = bincode::DefaultOptions::new().with_fixint_encoding();
        let mut env: Envelope = opts.deserialize(body).unwrap();
        let p = &inst.values.params;
        assert_eq!(
            env.header.grid,
            [
                24,
                4,
                p.n_r_shell as u64,
                p.n_film as u64,
                p.n_r_journal as u64
            ]
        );
        assert!(inst.deserialize(&bytes).is_ok());
        env.header.grid[1] = 8;
        let mut forged = bincode::serialize(&env).unwrap();
        let digest = Sha256::digest(&forged);
        forged.extend_from_slice(&digest);
        assert_eq!(inst.deserialize(&forged).err(), Some(fmi2Error));
    }

    #[test]
    fn resource_uris() {
        assert_eq!(
            resource_path("file:///tmp/a%20b/resources"),
            Some("/tmp/a b/resources".into())
        );
        assert_eq!(resource_path("file:/tmp/x"), Some("/tmp/x".into()));
        assert_eq!(
            resource_path("file://localhost/tmp/x/"),
            Some("/tmp/x/".into())
        );
        assert_eq!(resource_path("file://host/tmp/x"), None);
        assert_eq!(resource_path("http://x/y"), None);
        assert_eq!(resource_path("file:relative"), None);
        // Escapes anywhere, at the very end too; a '%' without two characters after it stays.
        assert_eq!(resource_path("file:///abcd%41"), Some("/abcdA".into()));
        assert_eq!(resource_path("file:///a%20"), Some("/a ".into()));
        assert_eq!(resource_path("file:///a%2"), Some("/a%2".into()));
        assert_eq!(resource_path("file:///a%"), Some("/a%".into()));
        assert_eq!(resource_path("file:///a%zz"), None);
    }
}
