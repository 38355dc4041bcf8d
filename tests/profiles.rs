//! Field profiles of a running model: the resampled grid fields, consistent with the scalar
//! outputs, and the same through the FMU's variables. Coarse grid (36 × 8), a few ms.
use journal_bearing::model::Model;
use journal_bearing::params::Params;
use journal_bearing::profiles::{self, Field, Profiles, FIELDS, N_THETA, N_Z};
use journal_bearing::roughness::Surfaces;
use journal_bearing::thermal::BoreInterface;
#[path = "common/startup.rs"]
mod startup;

fn coarse_model_after(t_end: f64) -> Model {
    let mut p = Params::default();
    p.n_theta = 36;
    p.n_z = 8;
    let mut m = Model::new(p).unwrap();
    m.initialize(0.0, startup::LOAD).unwrap();
    startup::run_on(&mut m, t_end, 1e-3);
    m
}

/// The cell value of a field, from the model's state (the film from its position and
/// deformations, `Model::film_of_state`).
fn cell(m: &Model, f: Field, c: usize) -> f64 {
    let st = m.state();
    let p = m.params();
    let nt = m.grid().n_theta;
    let film = m.film_of_state(c);
    match f {
        Field::FluidPressure => st.p[c],
        Field::ContactPressure => film.pc,
        Field::FilmThickness => film.h,
        Field::ElasticDeformation => st.delta_e[c],
        Field::ThermalExpansion => st.delta_tb[c] + st.delta_tj[c / nt],
        Field::Temperature => {
            // The heat solve sees the flow thickness: the smooth floor of the mean gap of h.
            let s = Surfaces::from_params(p);
            assert_eq!(film.h_flow, s.flow_thickness(&s.factors(film.h)));
            let q = p.contact_mu * st.forces.omega * p.journal_radius() * film.pc;
            BoreInterface::new(p, m.grid()).temperature(&st.thermal, c, film.h_flow, q)
        }
    }
}

/// On 36 × 8 the odd circumferential points sit on cell centres and z = L/2 halfway between rows
/// 3 and 4: the mid-plane profile is the mean of two cells there, of four at the even points.
#[test]
fn profiles_equal_the_resampled_grid_fields_of_a_running_model() {
    let m = coarse_model_after(0.004);
    let mut pr = Profiles::default();
    profiles::from_model(&m, &mut pr);
    let g = m.grid();
    for d in &FIELDS {
        // Field scale: where a profile point is a mean of cells, rounding of its weights
        // (~1e-16) mixes cells of up to this size.
        let scale = (0..g.len())
            .map(|c| cell(&m, d.field, c).abs())
            .fold(0.0, f64::max);
        let mid =
            |i: usize| 0.5 * (cell(&m, d.field, g.idx(i, 3)) + cell(&m, d.field, g.idx(i, 4)));
        for j in 0..N_THETA {
            let want = if j % 2 == 1 {
                mid(j / 2)
            } else {
                0.5 * (mid((j / 2 + 35) % 36) + mid(j / 2))
            };
            let got = pr.theta[d.field as usize][j];
            let tol = if j % 2 == 1 { 0.0 } else { 1e-14 * scale };
            assert!(
                (got - want).abs() <= tol,
                "{} theta[{j}]: {got} vs {want}",
                d.name
            );
        }
        // Axial: the centre of row r is at z/L = (2r + 1)/16, profile point k = 2r + 1.
        let col = if d.axial_at_max_temperature {
            pr.theta_max_temperature
        } else {
            pr.theta_max_pressure
        };
        let i = (col / g.d_theta - 0.5).round() as usize;
        for r in 0..8 {
            let got = pr.z[d.field as usize][2 * r + 1];
            let want = cell(&m, d.field, g.idx(i, r));
            assert_eq!(got, want, "{} z[{}]", d.name, 2 * r + 1);
        }
        assert_eq!(pr.z[d.field as usize].len(), N_Z);
    }
    // The column angles are those of the largest cell values.
    let n = g.len();
    let arg =
        |f: &dyn Fn(usize) -> f64| (0..n).max_by(|&a, &b| f(a).total_cmp(&f(b))).unwrap() % 36;
    let it = arg(&|c| cell(&m, Field::Temperature, c));
    let ip = arg(&|c| cell(&m, Field::FluidPressure, c) + cell(&m, Field::ContactPressure, c));
    assert_eq!(pr.theta_max_temperature, g.theta(it));
    assert_eq!(pr.theta_max_pressure, g.theta(ip));
}

/// The profiles stay within the scalar extremes the model outputs, and the bore is warmer than
/// the ambient start after a few ms of asperity friction.
#[test]
fn profiles_are_bounded_by_the_scalar_outputs() {
    let m = coarse_model_after(0.004);
    let o = *m.outputs();
    let mut pr = Profiles::default();
    profiles::from_model(&m, &mut pr);
    let max = |f: Field| {
        pr.theta[f as usize]
            .iter()
            .chain(&pr.z[f as usize])
            .cloned()
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let min = |f: Field| {
        pr.theta[f as usize]
            .iter()
            .chain(&pr.z[f as usize])
            .cloned()
            .fold(f64::INFINITY, f64::min)
    };
    assert!(max(Field::FluidPressure) <= o.max_fluid_pressure * (1.0 + 1e-12));
    // The film outputs come from the last film solve, whose deflection is the iterate before the
    // state's converged one (eq. 27: relative change <= 1e-6): 1 nm and 0.1 % are far above that.
    assert!(max(Field::ContactPressure) <= o.max_contact_pressure * 1.001);
    assert!(
        max(Field::ContactPressure) > 0.0,
        "contact at 4 ms of the start-up"
    );
    assert!(min(Field::FilmThickness) >= o.min_film_thickness - 1e-9);
    for c in 0..m.grid().len() {
        assert!(
            (m.film_of_state(c).h - m.film()[c]).abs() < 1e-9,
            "cell {c}"
        );
    }
    assert!(max(Field::ThermalExpansion) <= o.max_thermal_expansion * (1.0 + 1e-12));
    // (The bore surface may be hotter than every cell centre: the asperity heat enters there.)
    assert!(max(Field::Temperature) > m.params().ambient_temperature);
}

/// Profiles follow the state: after restoring an earlier state (as fmi2SetFMUstate does) they
/// are those of that time, before any new step.
#[test]
fn profiles_of_a_restored_state_are_those_of_its_time() {
    let mut m = coarse_model_after(0.002);
    let s1 = m.state().clone();
    let mut p1 = Profiles::default();
    profiles::from_model(&m, &mut p1);
    startup::run_on(&mut m, 0.004, 1e-3);
    let mut p2 = Profiles::default();
    profiles::from_model(&m, &mut p2);
    assert_ne!(p1, p2);
    m.set_state(&s1).unwrap();
    profiles::from_model(&m, &mut p2);
    assert_eq!(p1, p2);
}
