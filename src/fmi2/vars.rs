//! The one variable table of the FMU: built from [`crate::params::PARAMS`], the two inputs,
//! [`crate::model::OUTPUTS`] and the field profiles of [`crate::profiles::variables`]. It drives `fmi2Get*`/`fmi2Set*`, the start values and the
//! generated `modelDescription.xml` (and `documentation/index.html`), so they cannot drift apart.
//!
//! Value references are the table index (unique across all types); the model-description index
//! of a variable (1-based) is its value reference + 1.
#![forbid(unsafe_code)]

use crate::model::{OutputDef, OUTPUTS};
use crate::params::{Kind, ParamDef, Params, PARAMS};
use crate::profiles::{self, Slot};
use std::sync::OnceLock;

/// FMI causality (only the ones this FMU uses).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

/// FMI variability (only the ones this FMU uses).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Parameters: settable only before `fmi2ExitInitializationMode`.
    Fixed,
    /// Changes only at communication points (the Integer `status`).
    Discrete,
    Continuous,
}

/// FMI `initial` attribute; inputs have none (FMI 2.0 forbids it for inputs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

/// The two inputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    /// Shaft (journal) speed ω [rad/s], ≥ 0.
    ShaftSpeed,
    /// External load magnitude W [N], ≥ 0, acting along the parameter `load_angle`.
    ExternalLoad,
}

/// Where a variable's value lives.
#[derive(Clone, Copy)]
pub enum Source {
    Param(&'static ParamDef),
    Input(Input),
    Output(&'static OutputDef),
    /// A point of a field profile (or a profile's column angle), computed from the model's
    /// fields when read.
    Profile(Slot),
    /// The `status` output: held by the instance ([`Status`]).
    Status,
}

/// Values of the `status` output: how the last step ended (the physical limits of
/// `crate::model::Limit` and the other reasons for fmi2Discard).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[repr(i32)]
pub enum Status {
    /// Running: the last step (or the initialisation) succeeded.
    Running = 0,
    /// Thermal seizure: the effective clearance fell to the surface roughness.
    ThermalSeizure = 1,
    /// The external load exceeds what the bearing can carry.
    LoadBeyondCapacity = 2,
    /// The journal left the bearing (eccentricity ratio above 1.5): the load was not carried.
    JournalOutside = 3,
    /// A solver did not converge at the smallest internal step.
    NoConvergence = 4,
    /// The model refused the step's inputs (speed out of range, time resolution).
    Refused = 5,
}

/// Description of the `status` output (also in modelDescription.xml).
pub const STATUS_DESCRIPTION: &str = "How the last step ended: 0 running, 1 thermal seizure \
    (effective clearance down to the surface roughness), 2 load beyond what the bearing can \
    carry, 3 journal left the bearing (eccentricity ratio > 1.5), 4 no convergence at the \
    smallest internal step, 5 inputs refused by the model; non-zero after fmi2Discard";

/// One row of the variable table.
#[derive(Clone)]
pub struct Var {
    pub name: &'static str,
    pub vr: u32,
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    /// Start value (SI; booleans 0/1), `None` for calculated outputs.
    pub start: Option<f64>,
    /// SI unit ("" for dimensionless).
    pub unit: &'static str,
    pub display_unit: Option<&'static str>,
    pub description: &'static str,
    /// Admissible range, inclusive bounds only (an exclusive bound is omitted here and checked
    /// by the parameter table).
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub source: Source,
}

/// Start value of `shaft_speed` [rad/s] (docs/model.md §13).
pub const SHAFT_SPEED_START: f64 = 0.0;
/// Start value of `external_load` [N] (docs/model.md §12: 1 kN).
pub const EXTERNAL_LOAD_START: f64 = 1000.0;

fn build() -> Vec<Var> {
    let defaults = Params::default();
    let profile_vars = profiles::variables();
    let mut v = Vec::with_capacity(3 + OUTPUTS.len() + PARAMS.len() + profile_vars.len());
    v.push(Var {
        name: "shaft_speed",
        vr: 0,
        kind: Kind::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: None,
        start: Some(SHAFT_SPEED_START),
        unit: "rad/s",
        display_unit: Some("rpm"),
        description: "Shaft (journal) speed, counter-clockwise, >= 0; a ramp within a \
                      communication step via fmi2SetRealInputDerivatives (order 1)",
        min: Some(0.0),
        max: None,
        source: Source::Input(Input::ShaftSpeed),
    });
    v.push(Var {
        name: "external_load",
        vr: 0,
        kind: Kind::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: None,
        start: Some(EXTERNAL_LOAD_START),
        unit: "N",
        display_unit: None,
        description: "Magnitude of the external load on the journal, >= 0 (negative values are \
                      refused: the direction is the parameter load_angle)",
        min: Some(0.0),
        max: None,
        source: Source::Input(Input::ExternalLoad),
    });
    for o in OUTPUTS {
        v.push(Var {
            name: o.name,
            vr: 0,
            kind: Kind::Real,
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            start: None,
            unit: o.unit,
            display_unit: o.display_unit,
            description: o.description,
            min: None,
            max: None,
            source: Source::Output(o),
        });
    }
    v.push(Var {
        name: "status",
        vr: 0,
        kind: Kind::Integer,
        causality: Causality::Output,
        variability: Variability::Discrete,
        initial: Some(Initial::Calculated),
        start: None,
        unit: "",
        display_unit: None,
        description: STATUS_DESCRIPTION,
        min: Some(0.0),
        max: Some(5.0),
        source: Source::Status,
    });
    for p in PARAMS {
        let finite = |x: f64| if x.is_finite() { Some(x) } else { None };
        v.push(Var {
            name: p.name,
            vr: 0,
            kind: p.kind,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            start: Some((p.get)(&defaults)),
            unit: p.unit,
            display_unit: p.display_unit,
            description: p.description,
            min: if p.kind == Kind::Boolean {
                None
            } else {
                finite(p.min)
            },
            max: if p.kind == Kind::Boolean {
                None
            } else {
                finite(p.max)
            },
            source: Source::Param(p),
        });
    }
    // Profiles last, so that the value references of the variables above stay as they were.
    for o in profile_vars {
        v.push(Var {
            name: o.name.as_str(),
            vr: 0,
            kind: Kind::Real,
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            start: None,
            unit: o.unit,
            display_unit: o.display_unit,
            description: o.description.as_str(),
            min: None,
            max: None,
            source: Source::Profile(o.slot),
        });
    }
    for (i, var) in v.iter_mut().enumerate() {
        var.vr = i as u32;
    }
    v
}

/// The variable table (built once).
pub fn variables() -> &'static [Var] {
    static TABLE: OnceLock<Vec<Var>> = OnceLock::new();
    TABLE.get_or_init(build)
}

/// Looks a variable up by value reference.
pub fn by_vr(vr: u32) -> Option<&'static Var> {
    variables().get(vr as usize)
}

/// Looks a variable up by name.
pub fn by_name(name: &str) -> Option<&'static Var> {
    variables().iter().find(|v| v.name == name)
}

/// A unit: its SI base-unit exponents and its display units (value_display = factor·value +
/// offset, FMI 2.0 §2.2.2).
pub struct UnitDef {
    pub name: &'static str,
    /// Exponents of kg, m, s, A, K, mol, cd, rad.
    pub base: [i32; 8],
    pub display: &'static [DisplayUnitDef],
}

pub struct DisplayUnitDef {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

const fn du(name: &'static str, factor: f64, offset: f64) -> DisplayUnitDef {
    DisplayUnitDef {
        name,
        factor,
        offset,
    }
}

/// Base-unit names in the order of [`UnitDef::base`].
pub const BASE_UNITS: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

/// Every unit the variable table may use. A unit missing here fails the generator (and a test).
#[rustfmt::skip]
pub static UNITS: &[UnitDef] = &[
    UnitDef { name: "m", base: [0, 1, 0, 0, 0, 0, 0, 0], display: &[du("um", 1e6, 0.0), du("mm", 1e3, 0.0)] },
    UnitDef { name: "Pa", base: [1, -1, -2, 0, 0, 0, 0, 0], display: &[du("MPa", 1e-6, 0.0), du("GPa", 1e-9, 0.0)] },
    UnitDef { name: "K", base: [0, 0, 0, 0, 1, 0, 0, 0], display: &[du("degC", 1.0, -273.15)] },
    UnitDef { name: "rad", base: [0, 0, 0, 0, 0, 0, 0, 1], display: &[du("deg", 180.0 / std::f64::consts::PI, 0.0)] },
    UnitDef { name: "rad/s", base: [0, 0, -1, 0, 0, 0, 0, 1], display: &[du("rpm", 30.0 / std::f64::consts::PI, 0.0)] },
    UnitDef { name: "N", base: [1, 1, -2, 0, 0, 0, 0, 0], display: &[du("kN", 1e-3, 0.0)] },
    UnitDef { name: "N.m", base: [1, 2, -2, 0, 0, 0, 0, 0], display: &[] },
    UnitDef { name: "kg", base: [1, 0, 0, 0, 0, 0, 0, 0], display: &[] },
    UnitDef { name: "kg/m3", base: [1, -3, 0, 0, 0, 0, 0, 0], display: &[] },
    UnitDef { name: "J/(kg.K)", base: [0, 2, -2, 0, -1, 0, 0, 0], display: &[] },
    UnitDef { name: "W/(m.K)", base: [1, 1, -3, 0, -1, 0, 0, 0], display: &[] },
    UnitDef { name: "W/(m2.K)", base: [1, 0, -3, 0, -1, 0, 0, 0], display: &[] },
    UnitDef { name: "1/K", base: [0, 0, 0, 0, -1, 0, 0, 0], display: &[] },
    UnitDef { name: "Pa.s", base: [1, -1, -1, 0, 0, 0, 0, 0], display: &[] },
    UnitDef { name: "s", base: [0, 0, 1, 0, 0, 0, 0, 0], display: &[du("ms", 1e3, 0.0)] },
    UnitDef { name: "m/s", base: [0, 1, -1, 0, 0, 0, 0, 0], display: &[] },
];

/// Looks a unit up by name.
pub fn unit(name: &str) -> Option<&'static UnitDef> {
    UNITS.iter().find(|u| u.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_unique_and_units_declared() {
        let vars = variables();
        for (i, a) in vars.iter().enumerate() {
            assert_eq!(a.vr as usize, i);
            assert!(vars[i + 1..].iter().all(|b| b.name != a.name), "{}", a.name);
            if !a.unit.is_empty() {
                let u = unit(a.unit).unwrap_or_else(|| panic!("unit {} of {}", a.unit, a.name));
                if let Some(d) = a.display_unit {
                    assert!(u.display.iter().any(|x| x.name == d), "{d} of {}", a.name);
                }
            } else {
                assert!(a.display_unit.is_none(), "{}", a.name);
            }
        }
        assert_eq!(
            vars.len(),
            3 + OUTPUTS.len() + PARAMS.len() + profiles::variables().len()
        );
    }
}
