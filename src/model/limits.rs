//! Physical limits of the bearing (docs/model.md §11): conditions where the bearing itself
//! fails, as opposed to a solver that does not converge. A step that reaches one ends with an
//! error that says what happened physically, and the state stays at the start of the step.
//!
//! - **Thermal seizure** (the paper's section 2.2, after Dufrane & Kannel 1989 and Khonsari &
//!   Kim 1989): thermal growth of journal and bore consumes the clearance. Declared when the
//!   effective radial clearance C_eff of paper eq. 7 falls to the combined RMS roughness σ (to
//!   0 for smooth surfaces): the journal then grips the bore all round, beyond what a
//!   film-and-asperity model of a clearance bearing describes.
//! - **Load beyond capacity**: an external load above the fully plastic asperity contact,
//!   hardness × projected area 2 R_B L (a film alone carries no more without pressures beyond
//!   the hardness, where this model does not apply).
//! - **Journal outside the bearing**: the eccentricity ratio exceeds 1.5 (the integrator's
//!   check in the stepping): the load is not carried.
#![forbid(unsafe_code)]

use super::error::ModelError;
use super::state::State;
use crate::params::Params;
use std::fmt;

/// A physical limit reached by the bearing.
#[derive(Clone, Debug, PartialEq)]
pub enum Limit {
    /// Effective clearance `clearance` [m] at or below `threshold` [m] at `time` [s], from
    /// `before` [m] at the start of the internal step.
    ThermalSeizure {
        time: f64,
        before: f64,
        clearance: f64,
        threshold: f64,
    },
    /// External load `load` [N] above `capacity` [N].
    LoadBeyondCapacity { load: f64, capacity: f64 },
}

impl fmt::Display for Limit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Limit::ThermalSeizure {
                time,
                before,
                clearance,
                threshold,
            } => write!(
                f,
                "thermal seizure at t = {time:.6} s: effective clearance {:.3} um (from {:.3} um \
                 one internal step before), at or below the {:.3} um the surfaces need: thermal \
                 growth of journal and bore consumed the clearance",
                clearance * 1e6,
                before * 1e6,
                threshold * 1e6
            ),
            Limit::LoadBeyondCapacity { load, capacity } => write!(
                f,
                "external load {load:.4e} N exceeds what the bearing can carry: hardness x \
                 projected area = {capacity:.4e} N"
            ),
        }
    }
}

/// Fully plastic load capacity: hardness × projected area 2 R_B L [N].
pub(crate) fn load_capacity(p: &Params) -> f64 {
    p.bearing_hardness * 2.0 * p.bearing_radius * p.bearing_width
}

/// Refuses a load beyond [`load_capacity`].
pub(crate) fn check_capacity(p: &Params, w: f64) -> Result<(), ModelError> {
    let capacity = load_capacity(p);
    if w > capacity {
        return Err(ModelError::Limit(Limit::LoadBeyondCapacity {
            load: w,
            capacity,
        }));
    }
    Ok(())
}

/// Clearance at which the bearing is seized [m]: the combined roughness σ (0 when smooth).
pub(crate) fn seizure_clearance(p: &Params) -> f64 {
    if p.roughness_on {
        p.sigma()
    } else {
        0.0
    }
}

/// Checks the state `st` reached by an internal step from `before` for thermal seizure.
pub(crate) fn check_state(p: &Params, before: &State, st: &State) -> Result<(), ModelError> {
    let threshold = seizure_clearance(p);
    let clearance = st.outputs.effective_clearance;
    if clearance <= threshold {
        return Err(ModelError::Limit(Limit::ThermalSeizure {
            time: st.time,
            before: before.outputs.effective_clearance,
            clearance,
            threshold,
        }));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The capacity is hardness × projected area 2 R_B L (the defaults: 1.05 GPa over 192 mm²),
    /// and a load of exactly the capacity is carried: only a load beyond it (by one ulp here)
    /// is refused, with both figures.
    #[test]
    fn a_load_of_exactly_the_capacity_is_carried() {
        let p = Params::default();
        let w = p.bearing_hardness * (2.0 * p.bearing_radius) * p.bearing_width;
        assert_eq!(load_capacity(&p), w);
        assert!(check_capacity(&p, w).is_ok());
        let above = f64::from_bits(w.to_bits() + 1);
        match check_capacity(&p, above) {
            Err(ModelError::Limit(Limit::LoadBeyondCapacity { load, capacity })) => {
                assert_eq!((load, capacity), (above, w));
            }
            other => panic!("{other:?}"),
        }
    }

    /// Seizure when the effective clearance reaches the combined roughness σ = √(σ_J² + σ_B²),
    /// or 0 for smooth surfaces.
    #[test]
    fn the_seizure_clearance_is_the_combined_roughness() {
        let mut p = Params::default();
        let sigma = p.journal_roughness.hypot(p.bearing_roughness);
        assert!((seizure_clearance(&p) - sigma).abs() <= 1e-15 * sigma);
        p.roughness_on = false;
        assert_eq!(seizure_clearance(&p), 0.0);
    }
}
