//! Core physics tests of the mixed-lubrication model: reference tables, default-grid
//! convergence, start-up behaviour, driver settling to the steady equilibrium.
use journal_bearing::contact::{f52, ContactLaw, GreenwoodTripp};
use journal_bearing::driver::{self, History};
use journal_bearing::model::{Model, INITIAL_SPEED};
use journal_bearing::params::Params;
#[path = "common/startup.rs"]
mod startup;
use journal_bearing::roughness::{contact_factor, phi_x, phi_z, shear_factor};

/// A reference table of `tests/data/` (source named in its header) without its `#` comment lines.
fn reference(name: &str) -> String {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{path}: {e}"))
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| format!("{l}\n"))
        .collect()
}

fn frac(s: &str) -> f64 {
    match s.split_once('/') {
        Some((a, b)) => a.parse::<f64>().unwrap() / b.parse::<f64>().unwrap(),
        None => s.parse().unwrap(),
    }
}

/// The tables give fit coefficients; our functions must reproduce the fits to round-off.
const FIT_TOL: f64 = 1e-12;

#[test]
fn pressure_flow_factor_matches_patir_cheng_table() {
    for line in reference("patir_cheng_pressure_flow_factor.csv")
        .lines()
        .skip(1)
    {
        let f: Vec<&str> = line.split(',').collect();
        let (g, c, r) = (frac(f[0]), frac(f[1]), frac(f[2]));
        let h_min: f64 = f[3].trim_start_matches("H>").parse().unwrap();
        for j in 0..40 {
            let h = h_min + 0.2 * j as f64;
            let expect = if f[4].starts_with("phi_x=1-") {
                1.0 - c * (-r * h).exp()
            } else {
                1.0 + c * h.powf(-r)
            };
            assert!((phi_x(h, g) - expect).abs() < FIT_TOL, "gamma {g} H {h}");
        }
    }
}

#[test]
fn shear_flow_factor_matches_patir_cheng_table() {
    for line in reference("patir_cheng_shear_flow_factor.csv")
        .lines()
        .skip(1)
    {
        let f: Vec<&str> = line.split(',').collect();
        let g = frac(f[0]);
        let (a1, al1, al2, al3, a2) = (frac(f[1]), frac(f[2]), frac(f[3]), frac(f[4]), frac(f[5]));
        for j in 0..60 {
            let h = 0.5 + 0.15 * j as f64;
            let expect = if h <= 5.0 {
                a1 * h.powf(al1) * (-al2 * h + al3 * h * h).exp()
            } else {
                a2 * (-0.25 * h).exp()
            };
            assert!(
                (shear_factor(h, g) - expect).abs() < FIT_TOL,
                "gamma {g} H {h}"
            );
        }
    }
}

/// Rows of the Patir–Cheng pressure-flow table: (γ, C, r, H_min, exponential form?).
fn pressure_rows() -> Vec<(f64, f64, f64, f64, bool)> {
    reference("patir_cheng_pressure_flow_factor.csv")
        .lines()
        .skip(1)
        .map(|line| {
            let f: Vec<&str> = line.split(',').collect();
            let h_min: f64 = f[3].trim_start_matches("H>").parse().unwrap();
            (
                frac(f[0]),
                frac(f[1]),
                frac(f[2]),
                h_min,
                f[4].starts_with("phi_x=1-"),
            )
        })
        .collect()
}

/// The fit of one table row at H, held at the row's lower validity limit below it.
fn row_value(row: (f64, f64, f64, f64, bool), h: f64) -> f64 {
    let (_, c, r, h_min, exponential) = row;
    let h = h.max(h_min);
    if exponential {
        1.0 - c * (-r * h).exp()
    } else {
        1.0 + c * h.powf(-r)
    }
}

/// Between tabulated Peklenik numbers φ_x is interpolated linearly in ln γ (docs/model.md §4):
/// γ = 1/2 lies between the rows 1/3 and 1, γ = 2 and 4.5 between 1, 3 and 6. The expectation
/// is built from the table file alone, to the round-off of the fits.
#[test]
fn pressure_flow_factor_between_table_rows_is_interpolated_in_ln_gamma() {
    let rows = pressure_rows();
    for gamma in [0.5, 2.0, 4.5, 1.0 / 4.5] {
        let j = rows.iter().position(|r| r.0 > gamma).unwrap();
        let (a, b) = (rows[j - 1], rows[j]);
        let t = (gamma.ln() - a.0.ln()) / (b.0.ln() - a.0.ln());
        for k in 0..40 {
            let h = 0.3 + 0.2 * k as f64; // starts below every row's validity limit
            let expect = (1.0 - t) * row_value(a, h) + t * row_value(b, h);
            assert!(
                (phi_x(h, gamma) - expect).abs() < FIT_TOL,
                "gamma {gamma} H {h}: {} vs {expect}",
                phi_x(h, gamma)
            );
        }
    }
}

/// Across the sliding direction the roughness is seen with the inverse orientation:
/// φ_z(H, γ) = φ_x(H, 1/γ) (Patir & Cheng 1978). For γ = 1/3 and 6 that is the γ = 3 and 1/6
/// row of the table; for γ = 1/3 and 6 the sliding-direction factor is the row itself, and
/// transverse roughness (γ < 1) restricts the sliding-direction flow (φ_x < 1) while
/// longitudinal roughness (γ > 1) helps it (φ_x > 1).
#[test]
fn roughness_orientation_one_third_and_six() {
    let rows = pressure_rows();
    let row = |g: f64| *rows.iter().find(|r| (r.0 / g - 1.0).abs() < 1e-12).unwrap();
    for k in 0..40 {
        let h = 0.5 + 0.2 * k as f64;
        for (gamma, inverse) in [(1.0 / 3.0, 3.0), (6.0, 1.0 / 6.0)] {
            let x = row_value(row(gamma), h);
            let z = row_value(row(inverse), h);
            assert!(
                (phi_x(h, gamma) - x).abs() < FIT_TOL,
                "phi_x gamma {gamma} H {h}"
            );
            assert!(
                (phi_z(h, gamma) - z).abs() < FIT_TOL,
                "phi_z gamma {gamma} H {h}"
            );
        }
        assert!(
            phi_x(h, 1.0 / 3.0) < 1.0 && phi_z(h, 1.0 / 3.0) > 1.0,
            "H {h}"
        );
        assert!(phi_x(h, 6.0) > 1.0 && phi_z(h, 6.0) < 1.0, "H {h}");
    }
}

/// F_5/2 table: the reference holds exact quadrature to ~10 digits; our tabulated interpolation
/// is accurate to ~1e-7 relative (checked against our own quadrature in the unit tests).
const F52_REL_TOL: f64 = 1e-6;

#[test]
fn greenwood_tripp_f52_matches_exact_integrals() {
    for line in reference("greenwood_tripp_F52.csv").lines().skip(1) {
        let f: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let (h, expect) = (f[0], f[2]);
        assert!(
            (f52(h) / expect - 1.0).abs() < F52_REL_TOL,
            "H {h}: {} vs {expect}",
            f52(h)
        );
    }
    // The popular power-law fit is off by about 4× at H = 3 (docs/model.md §5): our value is not it.
    let fit = 4.4086e-5 * (4.0f64 - 3.0).powf(6.804);
    assert!(f52(3.0) / fit > 3.0);
}

#[test]
fn contact_pressure_is_capped_by_hardness_and_monotone() {
    let p = Params::default();
    let gt = GreenwoodTripp::new(
        p.contact_eta_beta_sigma,
        p.contact_sigma_over_beta,
        p.e_prime(),
        p.sigma(),
        p.bearing_hardness,
    );
    assert_eq!(gt.pressure(-20.0 * p.sigma()), p.bearing_hardness);
    let mut last = f64::INFINITY;
    for j in 0..100 {
        let v = gt.pressure((-4.0 + 0.1 * j as f64) * p.sigma());
        assert!(v <= last && v >= 0.0);
        last = v;
    }
}

/// Wu & Zheng's (1989) fit of the contact factor, for 0 ≤ H < 3 (1 above). The model uses the
/// exact Gaussian CDF instead (`roughness::contact_factor`); the fit is kept here only to show
/// that the CDF is the function it stands for.
fn contact_factor_wu_zheng(h: f64) -> f64 {
    if h >= 3.0 {
        1.0
    } else {
        (-0.6912 + 0.782 * h - 0.304 * h * h + 0.0401 * h * h * h).exp()
    }
}

#[test]
fn wu_zheng_fit_stands_for_the_gaussian_cdf() {
    // The fit differs from the exact CDF by at most 0.5 % of 1 on 0 ≤ H < 3 (at H = 3 it
    // jumps from 1.0015 to 1); we use the CDF, keeping φ_c = ∂h̄_T/∂h exact.
    for j in 0..300 {
        let h = 0.01 * j as f64;
        assert!(
            (contact_factor_wu_zheng(h) - contact_factor(h)).abs() < 5e-3,
            "H {h}"
        );
    }
}

fn rigid_isothermal() -> Params {
    let mut p = Params::default();
    p.elastic_on = false;
    p.thermal_on = false;
    p
}

/// Default-grid convergence study (docs/model.md §14): at the Table 5 equilibrium eccentricity (1 kN,
/// 1000 rpm, rigid, isothermal), the load on the default grid is within 1 % of the load on a
/// grid 4× finer in each direction.
#[test]
fn default_grid_is_within_one_percent_of_four_times_finer() {
    let p = rigid_isothermal();
    let omega = 1000.0 * std::f64::consts::PI / 30.0;
    let mut m = Model::new(p.clone()).unwrap();
    m.initialize_at_speed(0.0, 1000.0, omega).unwrap();
    let eps = m.outputs().eccentricity_ratio;
    let load = |q: &Params| {
        let mut m = Model::new(q.clone()).unwrap();
        let f = m.steady_at_eccentricity(eps, omega).unwrap();
        let fx = f.f_h[0] + f.f_c[0];
        let fy = f.f_h[1] + f.f_c[1];
        (fx * fx + fy * fy).sqrt()
    };
    let mut fine = p.clone();
    fine.n_theta *= 4;
    fine.n_z *= 4;
    let (w0, w4) = (load(&p), load(&fine));
    assert!(
        (w0 / w4 - 1.0).abs() < 0.01,
        "default {w0} N vs 4x finer {w4} N"
    );
}

/// Start-up of the Table 5 bearing, rigid and isothermal, on a coarse grid for test speed.
#[test]
fn startup_rigid_isothermal_behaves() {
    let mut p = rigid_isothermal();
    p.n_theta = 72;
    p.n_z = 12;
    p.internal_step = 5e-5;
    let mut m = Model::new(p).unwrap();
    m.initialize(0.0, 1000.0).unwrap();
    let o0 = *m.outputs();
    // At 0.001 rpm the film carries almost nothing: contact carries the load to 1 %.
    assert!(
        (o0.contact_force / 1000.0 - 1.0).abs() < 0.01,
        "contact at t=0: {}",
        o0.contact_force
    );
    let speed = History::ramp(1000.0 * std::f64::consts::PI / 30.0, 0.1);
    let load = History::constant(1000.0);
    let rows = driver::run(&mut m, &speed, &load, 0.1, 2e-3, |_| {}).unwrap();
    for r in &rows[1..] {
        assert!(
            r.outputs.friction_torque > 0.0,
            "friction torque at {}",
            r.time
        );
    }
    let last = rows.last().unwrap().outputs;
    assert!(
        last.contact_force < 0.01 * o0.contact_force,
        "contact at the end {}",
        last.contact_force
    );
    assert!(last.eccentricity_ratio < o0.eccentricity_ratio);
    // Contact force falls as speed rises: non-increasing over the run (to 0.5 N of noise from
    // the active set) and the eccentricity ratio decreases.
    for w in rows.windows(2) {
        assert!(
            w[1].outputs.contact_force <= w[0].outputs.contact_force + 0.5,
            "t {}",
            w[1].time
        );
        assert!(
            w[1].outputs.eccentricity_ratio <= w[0].outputs.eccentricity_ratio + 1e-6,
            "t {}",
            w[1].time
        );
    }
    let s = driver::summarize(&rows, &load, 0.0);
    println!(
        "lift-off {:?} s at {:?} rpm",
        s.lift_off_time_s, s.lift_off_speed_rpm
    );
    // Lift-off, bracketed by the grid convergence of this figure: the default grid (144 × 24,
    // same run otherwise, `journal-bearing startup --set model.elastic=false --set
    // model.thermal=false --step 2e-3`) lifts off at 44 ms / 440 rpm; this grid, whose coarser
    // cells smear the contact zone, at 38 ms. The bracket takes that 6 ms grid error and one
    // communication step more below, and fails for a film that builds much sooner or later.
    let lift = s.lift_off_time_s.expect("lift-off within the run");
    assert!((0.034..=0.044).contains(&lift), "lift-off at {lift} s");
}

/// The transient driver at constant speed settles to the steady `--load` equilibrium.
#[test]
fn constant_speed_transient_settles_to_steady_equilibrium() {
    let mut p = rigid_isothermal();
    p.n_theta = 72;
    p.n_z = 12;
    p.internal_step = 1e-4;
    let omega = 1000.0 * std::f64::consts::PI / 30.0;
    let mut steady = Model::new(p.clone()).unwrap();
    steady.initialize_at_speed(0.0, 1000.0, omega).unwrap();
    let target = steady.state().pos;
    let mut m = Model::new(p).unwrap();
    m.initialize_at_speed(0.0, 1000.0, INITIAL_SPEED).unwrap();
    let rows = driver::run(
        &mut m,
        &History::constant(omega),
        &History::constant(1000.0),
        1.0,
        0.01,
        |_| {},
    )
    .unwrap();
    let pos = m.state().pos;
    let err = ((pos[0] - target[0]).powi(2) + (pos[1] - target[1]).powi(2)).sqrt();
    // Settled: within 0.1 % of the clearance of the steady position (the approach is an
    // overdamped creep whose remaining distance decays exponentially).
    assert!(
        err < 1e-3 * 40e-6,
        "distance {err} m after {} steps",
        rows.len()
    );
}

/// Sum of film and contact force at a fixed eccentricity ratio along the load [N].
fn load_at(p: &Params, eps: f64, omega: f64) -> (f64, Model) {
    let mut m = Model::new(p.clone()).unwrap();
    let f = m.steady_at_eccentricity(eps, omega).unwrap();
    let (fx, fy) = (f.f_h[0] + f.f_c[0], f.f_h[1] + f.f_c[1]);
    ((fx * fx + fy * fy).sqrt(), m)
}

/// The Peklenik number reaches the model's film: at ε = 0.95 (h_min = 2 µm, H ≈ 3.6 at the
/// minimum film, where the Patir–Cheng factors of γ = 1/3 and 6 differ from γ = 1 by 25 % and
/// 8 %) transverse roughness (γ = 1/3: φ_x < 1 holds the oil in the wedge, φ_z > 1) carries
/// more load than isotropic roughness, and longitudinal roughness (γ = 6) less — Patir &
/// Cheng's (1978) result for the effect of roughness orientation on load capacity. Measured on
/// 72 × 12: +1.5 % (γ = 1/3) and −2.0 % (γ = 6) against γ = 1; the differences must exceed
/// 1 % each (far above the solver's 1e-9), so a model that ignored `roughness.gamma` fails.
#[test]
fn roughness_orientation_changes_the_load_capacity() {
    let mut p = rigid_isothermal();
    p.n_theta = 72;
    p.n_z = 12;
    let omega = 1000.0 * std::f64::consts::PI / 30.0;
    let w = |gamma: f64| {
        let mut q = p.clone();
        q.roughness_gamma = gamma;
        load_at(&q, 0.95, omega).0
    };
    let (w3, w1, w6) = (w(1.0 / 3.0), w(1.0), w(6.0));
    eprintln!("load at eps 0.95: gamma 1/3 {w3:.2} N, 1 {w1:.2} N, 6 {w6:.2} N");
    assert!(w3 > 1.01 * w1, "gamma 1/3: {w3} vs gamma 1: {w1}");
    assert!(w6 < 0.99 * w1, "gamma 6: {w6} vs gamma 1: {w1}");
}

/// Oil-hole cells (docs/model.md §3): the cells whose centre lies within the hole's circle
/// (θ = `oil.hole_angle`, z = L/2, diameter `oil.hole_diameter`) are held at the supply
/// pressure. With the journal pushed down the film diverges from θ = 270° to 90° (through 0):
/// a hole at θ = 20° sits in the cavitated zone, so with a 0.2 MPa supply its cells are at
/// exactly 0.2 MPa, and without a hole at 0.
#[test]
fn oil_hole_cells_hold_the_supply_pressure() {
    let mut p = rigid_isothermal();
    p.n_theta = 72;
    p.n_z = 12;
    p.oil_supply_pressure = 2e5;
    p.oil_hole_angle = 20f64.to_radians();
    let omega = 1000.0 * std::f64::consts::PI / 30.0;
    let (_, with_hole) = load_at(&p, 0.6, omega);
    let mut q = p.clone();
    q.oil_hole_diameter = 0.0;
    let (_, no_hole) = load_at(&q, 0.6, omega);
    let g = with_hole.grid();
    let mut n = 0;
    for k in 0..g.n_z {
        for i in 0..g.n_theta {
            let c = g.idx(i, k);
            let dth = (g.theta(i) - p.oil_hole_angle).abs();
            let ds = g.radius * dth.min(2.0 * std::f64::consts::PI - dth);
            let inside =
                (ds * ds + (g.z(k) - 0.5 * g.width).powi(2)).sqrt() <= 0.5 * p.oil_hole_diameter;
            if inside {
                n += 1;
                assert_eq!(
                    with_hole.pressure()[c],
                    p.oil_supply_pressure,
                    "cell ({i}, {k})"
                );
                assert_eq!(
                    no_hole.pressure()[c],
                    0.0,
                    "cell ({i}, {k}) without the hole"
                );
            } else {
                assert_ne!(with_hole.pressure()[c], p.oil_supply_pressure);
            }
        }
    }
    // 1 mm radius over cells of 1.05 mm × 0.67 mm: the 2 × 2 cells around the centre (their
    // centres 0.62 mm away; the next ones are 1.13 mm and 1.6 mm away).
    assert_eq!(n, 4, "{n} hole cells");
}

/// A communication step longer than the speed ramp: the driver gives the model the speed and
/// its slope at each step's start, so a 0.25 s step from rest over the 0.1 s ramp to 1000 rpm
/// would carry the ramp's slope to 2618 rpm at its end; it is split at the ramp's end instead.
/// The outputs at 0.25 s and 0.5 s then equal those of a run in 0.05 s steps (whose steps end
/// on the ramp's end anyway) to within what two step sequences of the error control may differ
/// by: 5e-5 of the eccentricity ratio (2 nm, 2 solver.atol) and 1e-4 of the friction torque
/// (rigid, isothermal, 36 x 8: both at the steady 1000 rpm point by then).
#[test]
fn a_long_communication_step_ends_the_ramp_where_it_ends() {
    let run = |step: f64| {
        let mut p = rigid_isothermal();
        (p.n_theta, p.n_z) = (36, 8);
        let mut m = Model::new(p).unwrap();
        m.initialize(0.0, startup::LOAD).unwrap();
        startup::run_on(&mut m, 0.5, step)
    };
    let long = run(0.25);
    let short = run(0.05);
    assert_eq!(long.len(), 3);
    for r in &long[1..] {
        let s = short
            .iter()
            .find(|s| (s.time - r.time).abs() < 1e-9)
            .expect("the short run ends a step there");
        let (a, b) = (&r.outputs, &s.outputs);
        assert!(
            (a.eccentricity_ratio - b.eccentricity_ratio).abs() < 5e-5,
            "t = {}: eccentricity ratio {} against {}",
            r.time,
            a.eccentricity_ratio,
            b.eccentricity_ratio
        );
        assert!(
            (a.friction_torque / b.friction_torque - 1.0).abs() < 1e-4,
            "t = {}: friction torque {} against {}",
            r.time,
            a.friction_torque,
            b.friction_torque
        );
    }
}

/// A user-supplied contact law needs rough surfaces (it maps h/σ to a pressure): refused with
/// smooth ones, taken with rough ones (its effect on the contact force: tests/cli.rs,
/// `steady_with_a_tabulated_contact_law`).
#[test]
fn a_contact_law_needs_rough_surfaces() {
    let table = || {
        Box::new(
            journal_bearing::contact::TabulatedContact::new(1e-6, 1e9, &[(0.0, 1e8), (4.0, 1e3)])
                .unwrap(),
        )
    };
    let mut p = rigid_isothermal();
    (p.n_theta, p.n_z) = (36, 8);
    assert!(Model::with_contact_law(p.clone(), table()).is_ok());
    p.roughness_on = false;
    let e = Model::with_contact_law(p, table())
        .err()
        .expect("smooth surfaces refused");
    assert!(e.to_string().contains("model.roughness = true"), "{e}");
}

/// The steady operating point at a given eccentricity ratio takes [0, 1) with smooth surfaces
/// and [0, 1.5) with rough ones (the asperities carry the journal beyond the clearance), and
/// refuses anything else, NaN and infinity included, with the range in its message.
#[test]
fn steady_eccentricity_is_checked_against_the_surfaces() {
    let omega = 1000.0 * std::f64::consts::PI / 30.0;
    for rough in [false, true] {
        let mut p = rigid_isothermal();
        (p.n_theta, p.n_z, p.roughness_on) = (36, 8, rough);
        let c = p.clearance;
        let mut m = Model::new(p).unwrap();
        for eps in [0.0, 0.5, 0.99] {
            let f = m.steady_at_eccentricity(eps, omega).unwrap();
            // One active-set iteration at least, counted (the CLI and the FMU log report it).
            assert!(f.lcp_iterations >= 1, "{rough} {eps}: {f:?}");
            // The journal sits at that eccentricity on the load line (straight down).
            let o = m.outputs();
            assert!(
                (o.eccentricity_ratio - eps).abs() < 1e-12,
                "{rough} {eps}: {o:?}"
            );
            assert!(o.journal_x.abs() < 1e-12 * c && (o.journal_y + eps * c).abs() < 1e-12 * c);
        }
        // Along another load line as well (30° below +x).
        let mut q = rigid_isothermal();
        (q.n_theta, q.n_z, q.roughness_on) = (36, 8, rough);
        q.load_angle = -std::f64::consts::FRAC_PI_6;
        let mut m2 = Model::new(q).unwrap();
        m2.steady_at_eccentricity(0.5, omega).unwrap();
        let o = m2.outputs();
        let (ex, ey) = (0.5 * c * 0.75f64.sqrt(), -0.25 * c);
        assert!((o.journal_x - ex).abs() < 1e-12 * c && (o.journal_y - ey).abs() < 1e-12 * c);
        // The speed is checked too: 1e5 rad/s is the largest taken.
        assert!(m.steady_at_eccentricity(0.5, 1e5).is_ok());
        for w in [1e5 * (1.0 + 1e-12), -1.0, f64::NAN] {
            assert!(m.steady_at_eccentricity(0.5, w).is_err(), "speed {w}");
        }
        for eps in [1.2, 1.49] {
            assert_eq!(
                m.steady_at_eccentricity(eps, omega).is_ok(),
                rough,
                "{rough} {eps}"
            );
        }
        for eps in [-0.1, 1.5, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let e = m.steady_at_eccentricity(eps, omega).err();
            let e = e.unwrap_or_else(|| panic!("{rough} {eps} taken"));
            assert!(e.to_string().contains("[0, 1.5) (rough)"), "{e}");
        }
    }
}

/// `Model::check_state` (what a restored FMU state must pass) takes the model's own state and
/// refuses one of another size or with a value that is not finite.
#[test]
fn check_state_takes_its_own_and_refuses_broken_states() {
    let mut p = rigid_isothermal();
    (p.n_theta, p.n_z) = (36, 8);
    let mut m = Model::new(p.clone()).unwrap();
    m.initialize(0.0, 1000.0).unwrap();
    assert!(Model::check_state(&p, m.state()).is_ok());
    let mut s = m.state().clone();
    s.p.pop();
    assert!(Model::check_state(&p, &s).is_err());
    let mut s = m.state().clone();
    s.pos[0] = f64::NAN;
    let e = Model::check_state(&p, &s).err().expect("NaN refused");
    assert!(e.to_string().contains("state refused"), "{e}");
}

/// A negative or non-finite load is refused where the model takes one (its initial
/// equilibrium and every step), naming the load.
#[test]
fn a_bad_load_is_refused() {
    let mut p = rigid_isothermal();
    (p.n_theta, p.n_z) = (36, 8);
    let mut m = Model::new(p).unwrap();
    for w in [-1.0, f64::NAN, f64::INFINITY] {
        let e = m.initialize(0.0, w).err().expect("refused");
        assert!(e.to_string().contains("external load"), "{e}");
    }
    m.initialize(0.0, 1000.0).unwrap();
    let inputs = |load| journal_bearing::model::StepInputs {
        speed: 10.0,
        speed_rate: 0.0,
        load,
    };
    for w in [-1.0, f64::NAN] {
        let e = m.step(1e-3, &inputs(w)).err().expect("refused");
        assert!(e.to_string().contains("external load"), "{e}");
    }
    assert!(m.step(1e-3, &inputs(0.0)).is_ok());
    // A load the bearing cannot carry at all is a limit, not a solver failure (tests/limits.rs
    // for the capacity itself).
    let e = m.step(1e-3, &inputs(1e12)).err().expect("refused");
    assert!(
        matches!(
            e,
            journal_bearing::model::ModelError::Limit(
                journal_bearing::model::Limit::LoadBeyondCapacity { .. }
            )
        ),
        "{e}"
    );
}
