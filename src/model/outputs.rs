//! The model's outputs (docs/model.md §13): the struct, the table that names them for the CSV and
//! the FMI variables, and their evaluation from the state and the last film solve.
#![forbid(unsafe_code)]

use super::film::FilmWork;
use super::state::State;
use super::Core;
use crate::thermal::ThermalModel;
use serde::{Deserialize, Serialize};

/// Outputs of docs/model.md §13, SI units.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    pub journal_x: f64,
    pub journal_y: f64,
    pub eccentricity_ratio: f64,
    pub attitude_angle: f64,
    pub contact_force: f64,
    pub hydrodynamic_force: f64,
    pub friction_torque: f64,
    pub friction_coefficient: f64,
    pub max_temperature: f64,
    pub min_film_thickness: f64,
    pub max_fluid_pressure: f64,
    pub max_contact_pressure: f64,
    pub effective_clearance: f64,
    pub max_thermal_expansion: f64,
}

/// One row of the output table.
pub struct OutputDef {
    /// FMI variable name and CSV column.
    pub name: &'static str,
    pub unit: &'static str,
    pub display_unit: Option<&'static str>,
    pub description: &'static str,
    pub get: fn(&Outputs) -> f64,
}

/// Every output, in the order of the CSV columns and the FMI value references.
pub static OUTPUTS: &[OutputDef] = &[
    OutputDef {
        name: "journal.x",
        unit: "m",
        display_unit: Some("um"),
        description: "Journal centre x (horizontal) in the bearing frame",
        get: |o| o.journal_x,
    },
    OutputDef {
        name: "journal.y",
        unit: "m",
        display_unit: Some("um"),
        description: "Journal centre y (vertical, up) in the bearing frame",
        get: |o| o.journal_y,
    },
    OutputDef {
        name: "eccentricity_ratio",
        unit: "",
        display_unit: None,
        description: "Eccentricity ratio e/C (cold clearance)",
        get: |o| o.eccentricity_ratio,
    },
    OutputDef {
        name: "attitude_angle",
        unit: "rad",
        display_unit: Some("deg"),
        description: "Angle between the load line and the line of centres",
        get: |o| o.attitude_angle,
    },
    OutputDef {
        name: "contact_force",
        unit: "N",
        display_unit: None,
        description: "Magnitude of the asperity contact force on the journal",
        get: |o| o.contact_force,
    },
    OutputDef {
        name: "hydrodynamic_force",
        unit: "N",
        display_unit: None,
        description: "Magnitude of the fluid-film force on the journal",
        get: |o| o.hydrodynamic_force,
    },
    OutputDef {
        name: "friction_torque",
        unit: "N.m",
        display_unit: None,
        description: "Friction torque resisting the journal's rotation",
        get: |o| o.friction_torque,
    },
    OutputDef {
        name: "friction_coefficient",
        unit: "",
        display_unit: None,
        description: "Friction force over the magnitude of the bearing force",
        get: |o| o.friction_coefficient,
    },
    OutputDef {
        name: "max_temperature",
        unit: "K",
        display_unit: Some("degC"),
        description: "Maximum temperature over shell, film and journal",
        get: |o| o.max_temperature,
    },
    OutputDef {
        name: "min_film_thickness",
        unit: "m",
        display_unit: Some("um"),
        description: "Minimum film thickness (with deformation)",
        get: |o| o.min_film_thickness,
    },
    OutputDef {
        name: "max_fluid_pressure",
        unit: "Pa",
        display_unit: Some("MPa"),
        description: "Maximum fluid-film pressure",
        get: |o| o.max_fluid_pressure,
    },
    OutputDef {
        name: "max_contact_pressure",
        unit: "Pa",
        display_unit: Some("MPa"),
        description: "Maximum asperity contact pressure",
        get: |o| o.max_contact_pressure,
    },
    OutputDef {
        name: "effective_clearance",
        unit: "m",
        display_unit: Some("um"),
        description: "Effective radial clearance after thermal growth (paper eq. 7)",
        get: |o| o.effective_clearance,
    },
    OutputDef {
        name: "max_thermal_expansion",
        unit: "m",
        display_unit: Some("um"),
        description: "Largest thermal reduction of the gap (bore growth plus journal growth)",
        get: |o| o.max_thermal_expansion,
    },
];

/// Outputs from the state and the last film solve (film thickness and contact pressure of
/// `film`; the thermal model, when present, for the maximum temperature).
pub(crate) fn outputs(
    core: &Core,
    film: &FilmWork,
    thermal: Option<&ThermalModel>,
    st: &State,
) -> Outputs {
    let p = &core.params;
    let [x, y] = st.pos;
    let e = (x * x + y * y).sqrt();
    let f = &st.forces;
    let fb = [f.f_h[0] + f.f_c[0], f.f_h[1] + f.f_c[1]];
    let fbn = (fb[0] * fb[0] + fb[1] * fb[1]).sqrt();
    let attitude = if e > 0.0 {
        // atan2 of the cross and dot products: accurate to round-off at every angle (an acos
        // of the cosine loses digits near 0 and π, ~1e-14 relative at 3°).
        let [lx, ly] = core.load_dir;
        (x * ly - y * lx).abs().atan2(x * lx + y * ly)
    } else {
        0.0
    };
    let mean_tb = st.delta_tb.iter().sum::<f64>() / st.delta_tb.len() as f64;
    let mean_tj = st.delta_tj.iter().sum::<f64>() / st.delta_tj.len() as f64;
    let mut max_exp = 0.0f64;
    let g = &core.grid;
    for k in 0..g.n_z {
        for i in 0..g.n_theta {
            max_exp = max_exp.max(st.delta_tb[g.idx(i, k)] + st.delta_tj[k]);
        }
    }
    let max_t = match thermal {
        Some(t) => t.max_temperature(&st.thermal),
        None => p.oil_supply_temperature,
    };
    Outputs {
        journal_x: x,
        journal_y: y,
        eccentricity_ratio: e / p.clearance,
        attitude_angle: attitude,
        contact_force: (f.f_c[0].powi(2) + f.f_c[1].powi(2)).sqrt(),
        hydrodynamic_force: (f.f_h[0].powi(2) + f.f_h[1].powi(2)).sqrt(),
        friction_torque: f.friction * p.journal_radius(),
        friction_coefficient: if fbn > 0.0 { f.friction / fbn } else { 0.0 },
        max_temperature: max_t,
        min_film_thickness: film.h.iter().cloned().fold(f64::INFINITY, f64::min),
        max_fluid_pressure: st.p.iter().cloned().fold(0.0, f64::max),
        max_contact_pressure: film.pc.iter().cloned().fold(0.0, f64::max),
        effective_clearance: p.clearance - mean_tj - mean_tb,
        max_thermal_expansion: max_exp,
    }
}

#[cfg(test)]
mod tests {
    //! Each output against its definition, recomputed from the state and the film it came from.
    use super::*;
    use crate::model::Model;
    use crate::params::Params;

    /// A rough 36 × 8 bearing with the heat model, loaded 30° off the vertical so that the
    /// attitude angle depends on both components of the load direction, spun up for 4 ms
    /// (contact and film pressure both present, the film warmed).
    fn rubbing() -> Model {
        let p = Params {
            elastic_on: false,
            load_angle: -std::f64::consts::FRAC_PI_2 + std::f64::consts::FRAC_PI_6,
            ..Params::default()
        };
        crate::model::test_support::spun_up(p, 4)
    }

    /// docs/model.md §13, each output by another route than the code's (hypot for the
    /// magnitudes; the attitude angle back through its cosine and sine, which times the
    /// eccentricity give the dot and cross products of position and load direction): equal to
    /// round-off, 1e-15 relative (measured ≤ 1.5e-16; an acos of the cosine, as the code
    /// had, was 3e-14 off at this state's 2.8°), on a state where every output is nonzero.
    #[test]
    fn outputs_follow_their_definitions() {
        let m = rubbing();
        let (core, st, film) = (&m.core, &m.state, &m.ws.solver.film);
        let p = &core.params;
        let o = *m.outputs();
        assert_eq!(
            o,
            outputs(core, film, m.ws.thermal.as_ref().map(|l| &l.model), st)
        );
        let within = |a: f64, b: f64, rtol: f64, what: &str| {
            assert!((a - b).abs() <= rtol * b.abs(), "{what}: {a:e} vs {b:e}");
            assert!(b != 0.0, "{what} is zero: the case does not test it");
        };
        let close = |a: f64, b: f64, what: &str| within(a, b, 1e-15, what);
        let [x, y] = st.pos;
        assert_eq!((o.journal_x, o.journal_y), (x, y));
        close(o.eccentricity_ratio, x.hypot(y) / p.clearance, "ε");
        let [lx, ly] = [p.load_angle.cos(), p.load_angle.sin()];
        let e = x.hypot(y);
        let phi = o.attitude_angle;
        close(phi.cos() * e, x * lx + y * ly, "attitude angle's cosine");
        close(
            phi.sin() * e,
            (x * ly - y * lx).abs(),
            "attitude angle's sine",
        );
        let f = &st.forces;
        close(o.contact_force, f.f_c[0].hypot(f.f_c[1]), "contact force");
        close(o.hydrodynamic_force, f.f_h[0].hypot(f.f_h[1]), "film force");
        close(
            o.friction_torque,
            f.friction * (p.bearing_radius - p.clearance),
            "friction torque",
        );
        let fb = (f.f_h[0] + f.f_c[0]).hypot(f.f_h[1] + f.f_c[1]);
        close(
            o.friction_coefficient,
            f.friction / fb,
            "friction coefficient",
        );
        let max = |v: &[f64]| v.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b));
        let t = &st.thermal;
        let t_max = max(&t.shell).max(max(&t.film)).max(max(&t.journal));
        assert_eq!(o.max_temperature, t_max);
        assert!(
            t_max > p.oil_supply_temperature + 0.1,
            "the film warmed: {t_max}"
        );
        let h_min = film.h.iter().fold(f64::INFINITY, |a, &b| a.min(b));
        assert_eq!(o.min_film_thickness, h_min);
        // In contact the mean planes overlap (measured −0.04 µm): the minimum is negative.
        assert!(h_min < 0.0, "{h_min:e}");
        close(o.max_fluid_pressure, max(&st.p), "peak film pressure");
        close(
            o.max_contact_pressure,
            max(&film.pc),
            "peak contact pressure",
        );
        // The attitude is measured from the load line, not from the vertical: the journal
        // sits within a right angle of the (off-vertical) load.
        assert!(o.attitude_angle > 0.0 && o.attitude_angle < std::f64::consts::FRAC_PI_2);
    }

    /// The two guarded quotients: at the centre, with no force, the attitude angle and the
    /// friction coefficient are 0 (not 0/0); without the heat model the temperature is the
    /// supply temperature.
    #[test]
    fn outputs_at_the_centre_without_force_or_heat_model() {
        let m = rubbing();
        let mut st = m.state.clone();
        st.pos = [0.0; 2];
        st.forces = Default::default();
        let o = outputs(&m.core, &m.ws.solver.film, None, &st);
        assert_eq!((o.eccentricity_ratio, o.attitude_angle), (0.0, 0.0));
        assert_eq!((o.friction_coefficient, o.friction_torque), (0.0, 0.0));
        assert_eq!(o.max_temperature, m.core.params.oil_supply_temperature);
    }
}
