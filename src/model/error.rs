//! Typed errors of the coupled model: what was refused, or which solver failed, where and by how
//! much.
#![forbid(unsafe_code)]

use super::limits::Limit;
use crate::reynolds::ReynoldsError;
use std::fmt;

/// Why the model refused or failed.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelError {
    /// A parameter or input is not admissible.
    InvalidInput(String),
    /// A solver did not converge at `time` [s]; `failure` says which and by how much.
    NoConvergence { time: f64, failure: Failure },
    /// The bearing reached a physical limit (seizure, a load it cannot carry).
    Limit(Limit),
}

/// Which solver failed, with its context.
#[derive(Clone, Debug, PartialEq)]
pub enum Failure {
    /// The Reynolds complementarity solve.
    Reynolds(ReynoldsError),
    /// The load–deformation iteration (paper eq. 27) after `iterations` passes.
    Coupling {
        iterations: u32,
        change: f64,
        tolerance: f64,
    },
    /// The temperature–viscosity iteration (paper eq. 28) after `passes` passes.
    ThermalCoupling { passes: u32, tolerance: f64 },
    /// The linear solve of one thermal step.
    ThermalStep(String),
    /// The film thickness is not finite (or absurdly large) at `cell`.
    FilmNotFinite { cell: usize },
    /// Smooth surfaces touch: the film vanishes at `cell` with thickness `h` [m].
    SmoothContact { cell: usize, h: f64 },
    /// The equilibrium search ended with a force residual [N].
    Equilibrium {
        load: f64,
        omega: f64,
        residual: f64,
        smooth: bool,
    },
    /// No film or contact stiffness carries the load (singular Newton matrix).
    SingularStiffness,
    /// The linearly implicit step's iteration matrix is singular.
    SingularIterationMatrix,
    /// The journal state became NaN or infinite.
    StateNotFinite,
    /// The journal left the bearing (eccentricity ratio beyond 1.5).
    Eccentricity { ratio: f64 },
    /// The error-controlled integrator (`journal` true) or the heat model's step control
    /// (`journal` false) rejected a step at the minimum step size [s] with this scaled error
    /// estimate (> 1).
    StepSizeTooSmall {
        journal: bool,
        step: f64,
        error: f64,
    },
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Failure::Reynolds(e) => write!(f, "{e}"),
            Failure::Coupling {
                iterations,
                change,
                tolerance,
            } => write!(
                f,
                "load-deformation iteration: relative pressure change {change:.3e} > {tolerance:.1e} after {iterations} iterations"
            ),
            Failure::ThermalCoupling { passes, tolerance } => write!(
                f,
                "temperature-viscosity iteration (eq. 28) not within {tolerance:.1e} after {passes} passes"
            ),
            Failure::ThermalStep(e) => write!(f, "thermal step: {e}"),
            Failure::FilmNotFinite { cell } => write!(f, "film thickness not finite at cell {cell}"),
            Failure::SmoothContact { cell, h } => write!(
                f,
                "smooth surfaces touch (film thickness {h:.3e} m at cell {cell}); enable model.roughness for contact"
            ),
            Failure::Equilibrium {
                load,
                omega,
                residual,
                smooth,
            } => write!(
                f,
                "equilibrium under {load} N at {omega:.3e} rad/s not found (force residual {residual:.3e} N){}",
                if *smooth {
                    "; smooth surfaces need a shaft speed to carry a load"
                } else {
                    ""
                }
            ),
            Failure::SingularStiffness => write!(
                f,
                "equilibrium: singular stiffness (no film or contact carries the load)"
            ),
            Failure::SingularIterationMatrix => {
                write!(f, "linearly implicit step: singular iteration matrix")
            }
            Failure::StateNotFinite => write!(f, "journal state not finite"),
            Failure::StepSizeTooSmall {
                journal,
                step,
                error,
            } => write!(
                f,
                "{} step rejected at the minimum step {step:.3e} s (scaled error estimate {error:.3e} > 1)",
                if *journal { "journal" } else { "thermal" }
            ),
            Failure::Eccentricity { ratio } => write!(
                f,
                "journal eccentricity {ratio:.3} exceeds 1.5 clearances: the load cannot be carried"
            ),
        }
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::InvalidInput(s) => write!(f, "invalid input: {s}"),
            ModelError::NoConvergence { time, failure } => {
                write!(f, "no convergence at t = {time:.6e} s: {failure}")
            }
            ModelError::Limit(l) => write!(f, "{l}"),
        }
    }
}
impl std::error::Error for ModelError {}

impl From<crate::params::ParamError> for ModelError {
    fn from(e: crate::params::ParamError) -> Self {
        ModelError::InvalidInput(e.0)
    }
}

/// A refusal of an input or parameter.
pub(crate) fn invalid(s: impl Into<String>) -> ModelError {
    ModelError::InvalidInput(s.into())
}

/// A solver failure at time `time`.
pub(crate) fn failed(time: f64, failure: Failure) -> ModelError {
    ModelError::NoConvergence { time, failure }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A solver failure reads with its time and its context (the figures a user needs to see
    /// what failed and by how much), and an equilibrium that smooth surfaces cannot reach says
    /// why.
    #[test]
    fn failures_say_when_what_and_by_how_much() {
        let coupling = failed(
            0.0125,
            Failure::Coupling {
                iterations: 50,
                change: 3.2e-3,
                tolerance: 1e-4,
            },
        );
        assert_eq!(
            coupling.to_string(),
            "no convergence at t = 1.250000e-2 s: load-deformation iteration: relative \
             pressure change 3.200e-3 > 1.0e-4 after 50 iterations"
        );
        let equilibrium = |smooth| {
            failed(
                0.0,
                Failure::Equilibrium {
                    load: 1000.0,
                    omega: 1e-6,
                    residual: 12.5,
                    smooth,
                },
            )
            .to_string()
        };
        assert_eq!(
            equilibrium(false),
            "no convergence at t = 0.000000e0 s: equilibrium under 1000 N at 1.000e-6 rad/s not \
             found (force residual 1.250e1 N)"
        );
        assert_eq!(
            equilibrium(true),
            format!(
                "{}; smooth surfaces need a shaft speed to carry a load",
                equilibrium(false)
            )
        );
        let step = failed(
            0.5,
            Failure::StepSizeTooSmall {
                journal: false,
                step: 1e-9,
                error: 3.0,
            },
        );
        assert!(
            step.to_string().ends_with(
                "thermal step rejected at the minimum step 1.000e-9 s (scaled error \
                 estimate 3.000e0 > 1)"
            ),
            "{step}"
        );
    }
}
