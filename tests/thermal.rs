//! Verification of the transient thermal model (docs/model.md §7): analytic 1-D conduction, steady energy
//! balance, ambient invariance, heating trends and location, allocation-free stepping, input
//! checks. Each test names its reference and the tolerance, kept in a named constant.
//!
//! This test binary installs a counting global allocator (the only `unsafe` here) so that the
//! claim "no allocation in `step` after construction" is checked, not asserted by hand.

#![allow(clippy::field_reassign_with_default)] // parameter sets built field by field

use journal_bearing::grid::Grid;
use journal_bearing::params::Params;
use journal_bearing::thermal::{FilmInput, InitialGuess, ThermalModel, ThermalState};
use std::f64::consts::PI;

mod common;
use common::counting::allocations;

// ---------------------------------------------------------------- helpers
/// Owned film data of one bore grid.
struct Film {
    h: Vec<f64>,
    p: Vec<f64>,
    eta: Vec<f64>,
    phi_x: Vec<f64>,
    phi_z: Vec<f64>,
    u: f64,
    q: Vec<f64>,
}

impl Film {
    /// Concentric quiescent film: h = C, p = 0, η = η_0, φ = 1, U = 0, no contact heat.
    fn quiet(p: &Params, g: &Grid) -> Film {
        let n = g.len();
        Film {
            h: vec![p.clearance; n],
            p: vec![0.0; n],
            eta: vec![p.oil_viscosity; n],
            phi_x: vec![1.0; n],
            phi_z: vec![1.0; n],
            u: 0.0,
            q: vec![0.0; n],
        }
    }
    /// Journal displaced downwards by ε = 0.6 (h = C(1 + 0.6 sin θ), minimum at θ = 270°), a
    /// pressure hump in the converging gap, surface speed `u`, and a contact heat flux bump of
    /// peak `q0` centred at θ = 270°.
    fn loaded(p: &Params, g: &Grid, u: f64, q0: f64) -> Film {
        let mut f = Film::quiet(p, g);
        f.u = u;
        for k in 0..g.n_z {
            let sz = (PI * g.z(k) / g.width).sin();
            for i in 0..g.n_theta {
                let th = g.theta(i);
                let c = g.idx(i, k);
                f.h[c] = p.clearance * (1.0 + 0.6 * th.sin());
                // positive pressure from θ = 180° to 300°
                let s = ((th - PI) / (2.0 * PI / 3.0) * PI).sin();
                f.p[c] = if th > PI && th < 5.0 * PI / 3.0 {
                    4e6 * s * sz
                } else {
                    0.0
                };
                f.phi_x[c] = 0.9;
                f.phi_z[c] = 0.9;
                let d = (th - 1.5 * PI) / 0.15;
                f.q[c] = q0 * (-d * d).exp();
            }
        }
        f
    }
    fn input(&self) -> FilmInput<'_> {
        FilmInput {
            h: &self.h,
            p: &self.p,
            eta: &self.eta,
            phi_x: &self.phi_x,
            phi_z: &self.phi_z,
            u: self.u,
            q_contact: &self.q,
        }
    }
}

/// The Table 5 parameters on a small grid (24 × 8 cells, 2 shell and journal layers, 4 film
/// layers) for the tests that count flows cell by cell.
fn small_grid() -> Params {
    let mut p = Params::default();
    p.n_theta = 24;
    p.n_z = 8;
    p.n_r_shell = 2;
    p.n_film = 4;
    p.n_r_journal = 2;
    p
}

fn setup(p: &Params) -> (Grid, ThermalModel) {
    let g = Grid::new(p.n_theta, p.n_z, p.bearing_radius, p.bearing_width);
    let m = ThermalModel::new(p, &g).expect("thermal model");
    (g, m)
}

/// The default grid's model, the loaded film at 1000 rpm (peak contact heat 5e5 W/m²) and the
/// field after `steps` steps of 1 ms from the initial one.
fn loaded_after(steps: usize) -> (Params, Grid, ThermalModel, Film, ThermalState) {
    let p = Params::default();
    let (g, mut m) = setup(&p);
    let f = Film::loaded(&p, &g, u_1000rpm(&p), 5e5);
    let mut s = m.initial_state();
    for _ in 0..steps {
        m.step(&mut s, &f.input(), 1e-3).unwrap();
    }
    (p, g, m, f, s)
}

/// Surface speed at 1000 rpm [m/s].
fn u_1000rpm(p: &Params) -> f64 {
    1000.0 * 2.0 * PI / 60.0 * p.journal_radius()
}

// ---------------------------------------------------------------- 1. analytic 1-D conduction

/// Slab 0 ≤ x ≤ ℓ, initially at 0, heated by a constant flux q at x = 0 from t = 0, insulated
/// at x = ℓ (Carslaw & Jaeger §3.3):
/// T = (qℓ/k)[Fo + 1/3 − ξ + ξ²/2 − (2/π²) Σ_n e^(−n²π²Fo) cos(nπξ)/n²], ξ = x/ℓ, Fo = αt/ℓ².
fn slab_flux(q: f64, l: f64, k: f64, alpha: f64, x: f64, t: f64) -> f64 {
    let fo = alpha * t / (l * l);
    let xi = x / l;
    let mut s = 0.0;
    for n in 1..400 {
        let nf = n as f64;
        s += (-nf * nf * PI * PI * fo).exp() * (nf * PI * xi).cos() / (nf * nf);
    }
    q * l / k * (fo + 1.0 / 3.0 - xi + 0.5 * xi * xi - 2.0 / (PI * PI) * s)
}

/// Tolerance of the 1-D test, relative to the scale qℓ/k: the sum of (a) the geometric error of
/// the thin-shell reduction, ℓ/(2R_B) = 5e-4 of the rise (the shell is a cylinder of R_B = 2 m,
/// ℓ = 2 mm), (b) backward Euler at ΔFo = 2e-4, first order, about ΔFo/2 ≈ 1e-4 of the rise per
/// unit Fo, (c) the O(Δx²) second-order space error with 32 layers, ≈ 1e-4, and (d) the heat
/// leaking into the film at k_oil = 1e-3 W/(m K), ≈ 50 W/(m² K) × 17 K / 1e6 W/m² ≈ 9e-4 at most.
/// Measured: 6.5e-4 (2.2e-4 with a fully insulating film, before k_oil had a lower bound).
const SLAB_TOL: f64 = 1.5e-3;

/// The 3D shell reduces to 1-D radial conduction when the bore flux is uniform, every outer face
/// is adiabatic (h_h = 0) and the film nearly an insulator (k_oil at its lower bound 1e-3
/// W/(m K): the film half-layer conducts 50 W/(m² K) against the shell's 3.7e6, so the contact
/// heat enters the shell but for ~1e-5, and the leak into the film and journal behind it stays
/// below the tolerance). With R_B ≫ t_shell the slab solution applies.
#[test]
fn shell_flux_step_matches_slab_series_solution() {
    let mut p = Params::default();
    p.bearing_radius = 2.0;
    p.heat_transfer_coefficient = 0.0;
    p.oil_k = 1e-3;
    p.n_theta = 8;
    p.n_z = 2;
    p.n_r_shell = 32;
    p.n_film = 1;
    p.n_r_journal = 1;
    let (g, mut m) = setup(&p);
    let mut f = Film::quiet(&p, &g);
    let q0 = 1e6;
    f.q.iter_mut().for_each(|q| *q = q0);
    let l = p.shell_thickness;
    let alpha = p.bearing_k / (p.bearing_density * p.bearing_cp);
    let scale = q0 * l / p.bearing_k;
    let dfo = 2e-4;
    let dt = dfo * l * l / alpha;
    let mut s = m.initial_state();
    let mut step = 0usize;
    let mut worst: f64 = 0.0;
    for &fo_check in &[0.05, 0.2, 0.5] {
        let n_to = (fo_check / dfo).round() as usize;
        while step < n_to {
            m.step(&mut s, &f.input(), dt).unwrap();
            step += 1;
        }
        let t = step as f64 * dt;
        let nl = p.n_r_shell;
        // The largest error below is a fold of f64::max, which would skip a NaN.
        assert!(
            s.shell.iter().all(|v| v.is_finite()),
            "shell field not finite"
        );
        let mut err: f64 = 0.0;
        for layer in 0..nl {
            let x = (layer as f64 + 0.5) * l / nl as f64;
            let exact = slab_flux(q0, l, p.bearing_k, alpha, x, t) + p.ambient_temperature;
            for c in 0..g.len() {
                err = err.max((s.shell[c + g.len() * layer] - exact).abs() / scale);
            }
        }
        assert!(
            err < SLAB_TOL,
            "Fo = {fo_check}: max error {err:.3e} of qℓ/k (tol {SLAB_TOL:e})"
        );
        worst = worst.max(err);
    }
    eprintln!("1-D slab: max error {worst:.3e} of qℓ/k = {scale:.3} K");
}

// ---------------------------------------------------------------- 2. steady energy balance

/// The finite-volume fluxes are conservative (each conductance stamped antisymmetrically, the
/// contact heat split exactly, upwind advection summed face by face), so the balance closes to the
/// linear solver's precision. The step is solved by BiCGSTAB/ILU(0) to a relative residual of
/// `thermal::SOLVER_TOLERANCE` = 1e-12 of the step's power imbalance (the test asserts that the
/// LU fallback was not used), which bounds the energy error by about √n·1e-12 of the largest
/// power flow: n ≈ 3.1e4 unknowns on the default grid, so 2e-10 of the generated power.
/// Measured: 2.7e-12 (L_J = L) and 3.9e-12 (L_J = 1.5 L).
const BALANCE_TOL: f64 = 2e-10;
/// Steady when the stored power is below this fraction of the generated power.
const STEADY_TOL: f64 = 1e-10;

#[test]
fn steady_state_energy_balance_closes() {
    for journal_length_factor in [1.0, 1.5] {
        let mut p = Params::default();
        p.journal_length = journal_length_factor * p.bearing_width;
        let (g, mut m) = setup(&p);
        let f = Film::loaded(&p, &g, u_1000rpm(&p), 2e5);
        let mut s = m.initial_state();
        // a transient step first: the per-step balance includes the stored energy
        m.step(&mut s, &f.input(), 1e-3).unwrap();
        let b = m.last_energy_balance();
        assert!(
            b.residual().abs() < BALANCE_TOL * b.generated,
            "transient step: {b:?}"
        );
        assert!(b.stored > 0.0);
        // large backward-Euler steps converge to the steady state (and the lagged inlet
        // temperature to its fixed point)
        let mut n = 0;
        loop {
            m.step(&mut s, &f.input(), 1e6).unwrap();
            n += 1;
            let b = m.last_energy_balance();
            if b.stored.abs() < STEADY_TOL * b.generated {
                break;
            }
            assert!(n < 200, "not steady after {n} steps: {b:?}");
        }
        let b = m.last_energy_balance();
        let rel = (b.generated - b.convected - b.oil).abs() / b.generated;
        eprintln!(
            "L_J/L = {journal_length_factor}: steady after {n} steps; generated {:.4} W \
             (viscous {:.4}, contact {:.4}) = convected {:.4} + oil {:.4}; rel. imbalance {rel:.2e}; \
             Q_s = {:.3e} m3/s, Q_r = {:.3e} m3/s, T_in = {:.3} K, T_max = {:.3} K",
            b.generated,
            b.viscous,
            b.contact,
            b.convected,
            b.oil,
            b.supply_flow,
            b.recirculation_flow,
            b.inlet_temperature,
            m.max_temperature(&s)
        );
        assert!(rel < BALANCE_TOL, "steady imbalance {rel:e}: {b:?}");
        let st = m.solver_stats();
        eprintln!("solver: {st:?}");
        assert_eq!(
            st.lu_fallbacks, 0,
            "BiCGSTAB/ILU(0) converged on every step"
        );
        assert!(b.convected > 0.0 && b.oil > 0.0 && b.supply_flow > 0.0);
        let t_hot = m.max_temperature(&s);
        assert!(b.inlet_temperature > p.oil_supply_temperature && b.inlet_temperature < t_hot);
    }
}

// ---------------------------------------------------------------- 3. ambient invariance

/// Round-off bound for "exactly at T_∞": T ≡ T_∞ satisfies every row, so the right side of the
/// increment system, b − A T_∞, is round-off of the products conductance × T_∞ (a few ε·T_∞
/// per unit conductance); BiCGSTAB/ILU(0) solves that to its relative tolerance, and the
/// increments it returns are of the order ε·T_∞ times the condition number of A, which grows
/// with the step (here up to 10 s). Measured: 2.1e-11 K after the three steps; the bound is
/// 50 times that.
const AMBIENT_TOL: f64 = 1e-9;

#[test]
fn no_heating_with_ambient_oil_keeps_everything_at_ambient() {
    let p = Params::default();
    let (g, mut m) = setup(&p);
    let mut s = m.initial_state();
    let t_inf = p.ambient_temperature;
    assert!(s
        .shell
        .iter()
        .chain(&s.film)
        .chain(&s.journal)
        .all(|&t| t == t_inf));
    assert_eq!(s.shell.len(), p.n_theta * p.n_z * p.n_r_shell);
    assert_eq!(s.film.len(), p.n_theta * p.n_z * p.n_film);
    assert_eq!(s.journal.len(), p.n_z * p.n_r_journal);
    let f = Film::quiet(&p, &g);
    for dt in [1e-5, 1e-2, 10.0] {
        m.step(&mut s, &f.input(), dt).unwrap();
    }
    let dev = s
        .shell
        .iter()
        .chain(&s.film)
        .chain(&s.journal)
        .fold(0.0f64, |a, &t| a.max((t - t_inf).abs()));
    eprintln!("largest deviation from ambient: {dev:e} K");
    assert!(dev <= AMBIENT_TOL, "deviation {dev:e} K");
    let b = m.last_energy_balance();
    assert_eq!(b.generated, 0.0);
    assert!(
        b.convected.abs() < 1e-9 && b.oil.abs() < 1e-9 && b.stored.abs() < 1e-9,
        "{b:?}"
    );
    let mut rise = vec![1.0; p.n_z];
    m.journal_mean_rise(&s, &mut rise);
    assert!(rise.iter().all(|r| r.abs() <= AMBIENT_TOL));
}

// ---------------------------------------------------------------- 4. trends and hot spot

/// 50 ms of start-up-like heating at 1 ms steps.
fn run(p: &Params, f: &Film, t_end: f64, dt: f64) -> (ThermalModel, ThermalState) {
    let (_, mut m) = setup(p);
    let mut s = m.initial_state();
    let n = (t_end / dt).round() as usize;
    for _ in 0..n {
        m.step(&mut s, &f.input(), dt).unwrap();
    }
    (m, s)
}

#[test]
fn contact_heat_and_speed_raise_the_maximum_temperature() {
    let p = Params::default();
    let g = Grid::new(p.n_theta, p.n_z, p.bearing_radius, p.bearing_width);
    let u = u_1000rpm(&p);
    let q0 = 5e5; // W/m² at U (μ_c p_c U with p_c ≈ 4 MPa)
    let (ma, sa) = run(&p, &Film::loaded(&p, &g, u, 0.0), 0.05, 1e-3);
    let (mb, sb) = run(&p, &Film::loaded(&p, &g, u, q0), 0.05, 1e-3);
    // doubling the speed doubles the contact heat μ_c p_c U and quadruples ηU²/h
    let (mc, sc) = run(&p, &Film::loaded(&p, &g, 2.0 * u, 2.0 * q0), 0.05, 1e-3);
    let (ta, tb, tc) = (
        ma.max_temperature(&sa),
        mb.max_temperature(&sb),
        mc.max_temperature(&sc),
    );
    eprintln!("T_max after 50 ms: no contact {ta:.3} K, contact {tb:.3} K, double speed {tc:.3} K");
    assert!(ta > p.ambient_temperature);
    assert!(tb > ta + 0.1, "contact heat: {tb} vs {ta}");
    assert!(tc > tb + 0.1, "speed: {tc} vs {tb}");
}

/// The hot spot lies under the contact heat: within this many θ-cells (2.5° each on the default
/// grid of 144 cells, which this test uses) of θ = 270°. Rotation carries the film's heat downstream (+θ), but the shell, which holds the
/// peak, sees it shifted by well under a cell; one cell either way covers the discretisation of
/// the heat bump onto cell centres (the bump is centred on a cell face).
const HOT_SPOT_CELLS: usize = 1;

#[test]
fn hottest_point_lies_under_the_contact_heat_at_the_bottom() {
    let p = Params::default();
    let g = Grid::new(p.n_theta, p.n_z, p.bearing_radius, p.bearing_width);
    let mut f = Film::loaded(&p, &g, 0.1 * u_1000rpm(&p), 2e6);
    // contact pressure peaks at mid-width: q ∝ sin(πz/L) (with a heat flux uniform across the
    // width the ends come out as hot as the middle: the side leakage carries the heated oil there)
    for k in 0..g.n_z {
        let sz = (PI * g.z(k) / g.width).sin();
        for i in 0..g.n_theta {
            f.q[g.idx(i, k)] *= sz;
        }
    }
    let (m, s) = run(&p, &f, 0.02, 1e-3);
    let t_max = m.max_temperature(&s);
    let nc = g.len();
    // locate the maximum over shell and film
    let (mut best, mut at) = (f64::NEG_INFINITY, 0usize);
    for (idx, &t) in s.shell.iter().chain(&s.film).enumerate() {
        if t > best {
            best = t;
            at = idx % nc;
        }
    }
    assert_eq!(best, t_max, "the journal is not the hottest body here");
    let (i, k) = (at % g.n_theta, at / g.n_theta);
    let theta_deg = g.theta(i).to_degrees();
    eprintln!(
        "hot spot at θ = {theta_deg:.1}°, z = {:.2} mm, T = {t_max:.3} K",
        g.z(k) * 1e3
    );
    let bore: Vec<String> = (0..g.n_z)
        .map(|kk| format!("{:.2}", s.shell[g.idx(i, kk)] - p.ambient_temperature))
        .collect();
    eprintln!(
        "bore temperature rise along z at that θ [K]: {}",
        bore.join(" ")
    );
    let i270 = (1.5 * PI / g.d_theta) as isize; // the cell whose west face is 270°
    let di = (i as isize - i270).rem_euclid(g.n_theta as isize);
    let di = di.min(g.n_theta as isize - di) as usize;
    assert!(
        di <= HOT_SPOT_CELLS,
        "hot spot at θ = {theta_deg}°, {di} cells from 270°"
    );
    // and at mid-width (the ends convect)
    assert!(
        (g.z(k) - 0.5 * g.width).abs() <= g.dz,
        "hot spot at z = {}",
        g.z(k)
    );
}

// ---------------------------------------------------------------- allocation-free step

#[test]
fn step_does_not_allocate_after_construction() {
    let p = Params::default();
    let (g, mut m) = setup(&p);
    let f = Film::loaded(&p, &g, u_1000rpm(&p), 5e5);
    let mut s = m.initial_state();
    let mut mean = vec![0.0; g.len()];
    let before = allocations();
    // short steps (ILU(0) alone) and long ones (the two-level preconditioner's coarse level)
    for dt in [1e-3, 1e-3, 1e-3, 0.5, 0.5] {
        m.step(&mut s, &f.input(), dt).unwrap();
        m.film_mean_temperature(&s, &mut mean);
    }
    let n = allocations() - before;
    assert_eq!(n, 0, "{n} allocations in 5 steps");
    assert_eq!(
        m.solver_stats().two_level_steps,
        2,
        "the long steps' coarse level ran"
    );
}

// ---------------------------------------------------------------- initial guess of the solve

/// The start of the increment's iterative solve changes the work, not the result. Default
/// grid, loaded film at 1000 rpm, 1 ms steps. Repeating a step with the same heat sources from
/// the last increment (`Last`, what the eq. 28 check pass does) starts at the solution: at most
/// one iteration, against ~9 from zero. Both give the same field to the solver tolerance
/// (1e-12 of the step's power imbalance, below 1e-9 K here: the bound; measured 0, the repeat
/// taking no iteration).
#[test]
fn the_initial_guess_saves_iterations_and_not_accuracy() {
    let p = Params::default();
    let (g, mut m) = setup(&p);
    let f = Film::loaded(&p, &g, u_1000rpm(&p), 5e5);
    let dt = 1e-3;
    let mut start = m.initial_state();
    for _ in 0..5 {
        m.step(&mut start, &f.input(), dt).unwrap();
    }
    let mut run = |guess: InitialGuess| {
        let mut t = start.clone();
        m.step_from(&mut t, &f.input(), dt, guess).unwrap();
        (t, m.solver_stats().last_iterations)
    };
    let (t_zero, it_zero) = run(InitialGuess::Zero);
    let (t_last, it_last) = run(InitialGuess::Last);
    eprintln!("iterations: zero {it_zero}, last {it_last}");
    assert!(it_zero >= 5, "from zero: {it_zero} iterations");
    assert!(
        it_last <= 1,
        "repeat from the last increment: {it_last} iterations"
    );
    for (a, b) in [
        (&t_last.shell, &t_zero.shell),
        (&t_last.film, &t_zero.film),
        (&t_last.journal, &t_zero.journal),
    ] {
        let d = a
            .iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        assert!(d <= 1e-9, "fields differ by {d:e} K");
    }
}

// ---------------------------------------------------------------- two-level preconditioner

/// One step of `dt` from `start` (default grid, the loaded film at 1000 rpm) with the two-level
/// preconditioner on or off: the field, the iterations and the two-level iterations.
fn step_two_level(
    m: &mut ThermalModel,
    start: &ThermalState,
    f: &Film,
    dt: f64,
    on: bool,
) -> (ThermalState, usize, usize) {
    m.set_two_level(on);
    let before = m.solver_stats().two_level_iterations;
    let mut t = start.clone();
    m.step(&mut t, &f.input(), dt).unwrap();
    let st = m.solver_stats();
    (t, st.last_iterations, st.two_level_iterations - before)
}

fn max_difference(a: &ThermalState, b: &ThermalState) -> f64 {
    [
        (&a.shell, &b.shell),
        (&a.film, &b.film),
        (&a.journal, &b.journal),
    ]
    .iter()
    .flat_map(|(x, y)| x.iter().zip(y.iter()).map(|(p, q)| (p - q).abs()))
    .fold(0.0, f64::max)
}

/// The two-level preconditioner (coarse correction by aggregates, then ILU(0)) cuts the
/// iterations of a long step and not its accuracy; a short step that ILU(0) alone solves within
/// TWO_LEVEL_AFTER iterations is solved exactly as without it; a medium one (below
/// TWO_LEVEL_STEP) that needs more switches to it after TWO_LEVEL_AFTER iterations. Default
/// grid, loaded film at 1000 rpm, from the field after 50 ms of 1 ms steps. Measured: 0.5 s
/// step 96 → 22 iterations (bound: at most half); 30 ms step 27 → 20 (12 + 8). Both solves
/// stop at the solver tolerance (1e-12 of the step's power imbalance), so the fields agree far
/// below the bound 1e-6 K.
#[test]
fn long_steps_converge_in_fewer_iterations_with_the_two_level_preconditioner() {
    use journal_bearing::thermal::TWO_LEVEL_STEP;
    let (_, _, mut m, f, start) = loaded_after(50);
    // long: two-level from the first iteration
    let long = 0.5;
    assert!(long >= TWO_LEVEL_STEP);
    let (t_on, it_on, tl_on) = step_two_level(&mut m, &start, &f, long, true);
    let (t_off, it_off, tl_off) = step_two_level(&mut m, &start, &f, long, false);
    eprintln!("0.5 s step: {it_off} iterations with ILU(0) alone, {it_on} two-level ({tl_on})");
    assert_eq!((tl_on, tl_off), (it_on, 0));
    assert!(2 * it_on <= it_off, "{it_on} against {it_off}");
    let d = max_difference(&t_on, &t_off);
    assert!(d <= 1e-6, "fields differ by {d:e} K");
    // short: ILU(0) alone converges before the switch; bit-identical either way
    let (s_on, it_s, tl_s) = step_two_level(&mut m, &start, &f, 1e-3, true);
    let (s_off, it_s_off, _) = step_two_level(&mut m, &start, &f, 1e-3, false);
    eprintln!("1 ms step: {it_s} iterations");
    assert_eq!((tl_s, it_s), (0, it_s_off));
    assert!(it_s <= journal_bearing::thermal::TWO_LEVEL_AFTER);
    assert_eq!(s_on, s_off);
    // medium: ILU(0) alone for TWO_LEVEL_AFTER iterations, then the two-level form
    let dt = 0.03;
    assert!(dt < TWO_LEVEL_STEP, "a medium step");
    let (m_on, it_m, tl_m) = step_two_level(&mut m, &start, &f, dt, true);
    let (m_off, it_m_off, _) = step_two_level(&mut m, &start, &f, dt, false);
    eprintln!("30 ms step: {it_m_off} iterations with ILU(0) alone, {it_m} ({tl_m} two-level)");
    assert!(
        it_m_off > journal_bearing::thermal::TWO_LEVEL_AFTER,
        "{it_m_off}"
    );
    assert_eq!(it_m - tl_m, journal_bearing::thermal::TWO_LEVEL_AFTER);
    assert!(
        tl_m > 0 && it_m <= it_m_off,
        "{it_m} ({tl_m}) against {it_m_off}"
    );
    let d = max_difference(&m_on, &m_off);
    assert!(d <= 1e-6, "fields differ by {d:e} K");
}

// ---------------------------------------------------------------- input checks

#[test]
fn bad_input_is_refused_and_leaves_the_state_unchanged() {
    let p = Params::default();
    let (g, mut m) = setup(&p);
    let mut f = Film::loaded(&p, &g, 1.0, 1e5);
    let mut s = m.initial_state();
    m.step(&mut s, &f.input(), 1e-3).unwrap();
    let before = s.clone();
    assert!(m.step(&mut s, &f.input(), 0.0).unwrap_err().contains("dt"));
    assert!(m.step(&mut s, &f.input(), f64::NAN).is_err());
    f.eta[3] = -1.0;
    assert!(m
        .step(&mut s, &f.input(), 1e-3)
        .unwrap_err()
        .contains("eta[3]"));
    f.eta[3] = p.oil_viscosity;
    f.h[7] = f64::NAN;
    assert!(m
        .step(&mut s, &f.input(), 1e-3)
        .unwrap_err()
        .contains("h[7]"));
    f.h[7] = p.clearance;
    // A negative flow factor is refused, by name and cell.
    fn factor<'a>(f: &'a mut Film, name: &str) -> &'a mut Vec<f64> {
        if name == "phi_x" {
            &mut f.phi_x
        } else {
            &mut f.phi_z
        }
    }
    for (name, c) in [("phi_x", 5), ("phi_z", 2)] {
        let kept = factor(&mut f, name)[c];
        factor(&mut f, name)[c] = -1e-3;
        let e = m.step(&mut s, &f.input(), 1e-3).unwrap_err();
        assert!(e.contains(&format!("{name}[{c}]")), "{e}");
        factor(&mut f, name)[c] = kept;
    }
    let short = vec![0.0; 3];
    let bad = FilmInput {
        p: &short,
        ..f.input()
    };
    assert!(m.step(&mut s, &bad, 1e-3).unwrap_err().contains("p has 3"));
    assert_eq!(s, before);
    let mut wrong = s.clone();
    wrong.journal.pop();
    assert!(m.step(&mut wrong, &f.input(), 1e-3).is_err());
    // a mismatched grid is refused at construction
    let g2 = Grid::new(p.n_theta, p.n_z, 2.0 * p.bearing_radius, p.bearing_width);
    assert!(ThermalModel::new(&p, &g2).is_err());
    let mut p2 = p.clone();
    p2.journal_length = 0.5 * p.bearing_width;
    assert!(ThermalModel::new(&p2, &g).is_err());
    // Flow factors of exactly 0 (no pressure flow through a cell, the limit of a closed gap)
    // are valid input.
    f.phi_x[5] = 0.0;
    f.phi_z[2] = 0.0;
    m.step(&mut s, &f.input(), 1e-3).unwrap();
}

// ---------------------------------------------------------------- outputs

#[test]
fn outputs_have_the_documented_layouts() {
    let (p, g, m, _, s) = loaded_after(10);
    let nc = g.len();
    let mut mean = vec![0.0; nc];
    m.film_mean_temperature(&s, &mut mean);
    for c in [0, 17, nc - 1] {
        let avg = (0..p.n_film).map(|l| s.film[c + nc * l]).sum::<f64>() / p.n_film as f64;
        assert!((mean[c] - avg).abs() < 1e-12 * avg);
    }
    let mut rise = vec![0.0; s.shell.len()];
    m.shell_temperature_rise(&s, &mut rise);
    assert_eq!(rise[5], s.shell[5] - p.ambient_temperature);
    let mut jr = vec![0.0; p.n_z];
    m.journal_mean_rise(&s, &mut jr);
    assert!(jr.iter().all(|&r| r > 0.0));
    // symmetric film in z → symmetric journal rise
    assert!((jr[0] - jr[p.n_z - 1]).abs() < 1e-9 * jr[0].abs().max(1e-30));
    // the bore layer of the shell is hotter than its outer layer under the heat
    let (i, k) = ((1.5 * PI / g.d_theta) as usize, p.n_z / 2);
    let l_out = p.n_r_shell - 1;
    assert!(s.shell[g.idx(i, k)] > s.shell[g.idx(i, k) + nc * l_out]);
}

// ---------------------------------------------------------------- 5. inlet mixing (eq. 22)

/// Couette part ∫(1 − ζ/h) dζ of the film-layer velocity over layer [a, b] [m].
fn couette_layer(h: f64, a: f64, b: f64) -> f64 {
    (b - a) - (b * b - a * a) / (2.0 * h)
}

/// Film for the inlet test: uniform gap h = C (so the circumferential flow is pure Couette,
/// U h/2 per unit width), pressure uniform around the circumference and p = P sin(π z/L)
/// across the width (so the only axial flow is Poiseuille side leakage).
fn leaking_film(p: &Params, g: &Grid, pmax: f64) -> Film {
    let mut f = Film::quiet(p, g);
    f.u = u_1000rpm(p);
    for k in 0..g.n_z {
        let v = pmax * (PI * g.z(k) / g.width).sin();
        for i in 0..g.n_theta {
            f.p[g.idx(i, k)] = v;
        }
    }
    f
}

/// Paper eq. 22: T_in = (Q_s T_s + Q_r T_r)/(Q_s + Q_r). Here every term is computed
/// independently of the thermal model, from the film data and the start-of-step state:
/// - Q_s, the side leakage the supply replaces: Poiseuille flow h³/(12η)·|∂p/∂z| through both
///   ends, the end gradient being p_end/(Δz/2) (the boundary p = 0 half a cell away);
/// - Q_r, the recirculating flow entering the hole from cells outside it across θ-faces: the
///   Couette flow U h/2 Δz into each hole cell whose west neighbour is outside the hole
///   (nothing enters from the east for U > 0);
/// - T_r, its temperature: those west neighbours' layer temperatures weighted by each layer's
///   Couette flow ∫(1 − ζ/h) dζ.
///
/// The inlet cells are those documented in docs/model.md §7: the cells whose centre lies inside
/// the hole's circle (diameter `oil.hole_diameter` at θ = `oil.hole_angle`, z = L/2), the same
/// cells the Reynolds solve holds at the supply pressure.
#[test]
fn inlet_temperature_is_the_eq22_mix_of_supply_and_recirculation() {
    let mut p = small_grid();
    p.oil_hole_diameter = 3e-3;
    p.oil_hole_angle = 97.5f64.to_radians(); // the centre of column 6
    p.oil_supply_temperature = p.ambient_temperature - 5.0;
    let (g, mut m) = setup(&p);
    let hole = m.inlet_cells().to_vec();
    let inside = |i: usize, k: usize| {
        let ds = g.radius * (g.theta(i) - p.oil_hole_angle);
        (ds * ds + (g.z(k) - 0.5 * g.width).powi(2)).sqrt() <= 0.5 * p.oil_hole_diameter
    };
    for k in 0..g.n_z {
        for i in 0..g.n_theta {
            assert_eq!(hole[g.idx(i, k)], inside(i, k), "cell ({i}, {k})");
        }
    }
    let mut shared = g.oil_hole_cells(p.oil_hole_angle, p.oil_hole_diameter);
    shared.sort_unstable();
    let mine: Vec<usize> = (0..g.len()).filter(|&c| hole[c]).collect();
    assert_eq!(mine, shared, "the Reynolds solve's oil-hole cells");
    // Column 6 (3.1 mm wide cells: the neighbours' centres are 3.1 mm away), rows whose centre
    // lies within 1.5 mm of mid-width: 2.5 … 5.5 mm.
    assert_eq!(mine, (2..6).map(|k| g.idx(6, k)).collect::<Vec<_>>());
    let inflow: Vec<(usize, usize)> = (0..g.n_z)
        .flat_map(|k| (0..g.n_theta).map(move |i| (i, k)))
        .filter(|&(i, k)| hole[g.idx(i, k)] && !hole[g.idx(g.west_east(i).0, k)])
        .collect();

    // 20 kPa across the width: side leakage and recirculation of the same order (a mix that
    // differs from both ingredients).
    let pmax = 2e4;
    let f = leaking_film(&p, &g, pmax);
    // A start-of-step film field that differs by column, row and layer.
    let mut s = m.initial_state();
    let nc = g.len();
    for l in 0..p.n_film {
        for k in 0..g.n_z {
            for i in 0..g.n_theta {
                s.film[g.idx(i, k) + nc * l] =
                    p.ambient_temperature + 2.0 + 0.5 * l as f64 + 0.05 * i as f64 + 0.1 * k as f64;
            }
        }
    }
    let before = s.clone();
    m.step(&mut s, &f.input(), 1e-3).unwrap();
    let b = m.last_energy_balance();

    let h = p.clearance;
    let eta = p.oil_viscosity;
    let p_end = pmax * (PI * g.z(0) / g.width).sin(); // = the last row's, by symmetry
    let q_s = 2.0 * (2.0 * PI * p.bearing_radius) * h.powi(3) / (12.0 * eta) * p_end / (0.5 * g.dz);
    let q_r = inflow.len() as f64 * g.dz * f.u * h / 2.0;
    let (mut e_r, mut w_r) = (0.0, 0.0);
    for &(i, k) in &inflow {
        let west = g.west_east(i).0;
        for l in 0..p.n_film {
            let a = l as f64 * h / p.n_film as f64;
            let w = couette_layer(h, a, a + h / p.n_film as f64);
            e_r += w * before.film[g.idx(west, k) + nc * l];
            w_r += w;
        }
    }
    let t_r = e_r / w_r;
    let t_in = (q_s * p.oil_supply_temperature + q_r * t_r) / (q_s + q_r);
    eprintln!(
        "Q_s {:.4e} (expected {q_s:.4e}), Q_r {:.4e} ({q_r:.4e}) m3/s, T_r {t_r:.4} K, T_in {:.6} K \
         (expected {t_in:.6} K)",
        b.supply_flow, b.recirculation_flow, b.inlet_temperature
    );
    // Same formulas evaluated in another order: round-off, 1e-12 relative.
    assert!((b.supply_flow / q_s - 1.0).abs() < 1e-12, "{b:?}");
    assert!((b.recirculation_flow / q_r - 1.0).abs() < 1e-12, "{b:?}");
    assert!(
        (b.inlet_temperature - t_in).abs() < 1e-12 * t_in,
        "T_in {} vs eq. 22 {t_in}",
        b.inlet_temperature
    );
    // The mix differs from both of its ingredients (this case is not degenerate).
    assert!(t_in > p.oil_supply_temperature + 0.5 && t_in < t_r - 0.5);
    // Without pressure there is no side leakage to replace: the hole takes recirculated oil
    // only, T_in = T_r (the same inflow and start-of-step field as above), not T_s.
    let mut s0 = before.clone();
    m.step(&mut s0, &leaking_film(&p, &g, 0.0).input(), 1e-3)
        .unwrap();
    let b0 = m.last_energy_balance();
    assert_eq!(b0.supply_flow, 0.0, "{b0:?}");
    assert!((b0.recirculation_flow / q_r - 1.0).abs() < 1e-12, "{b0:?}");
    assert!(
        (b0.inlet_temperature - t_r).abs() < 1e-12 * t_r,
        "T_in {} vs T_r {t_r}",
        b0.inlet_temperature
    );
}

/// The mixed oil is what enters the hole cells: raising the supply temperature by 10 K raises
/// the mix by 10 K · Q_s/(Q_s + Q_r) (9.9 K here: the side leakage dominates), and within the
/// 1 ms step that oil warms the hole cells most (measured +1.56 K: a part of the cell's oil is
/// renewed in 1 ms at U = 1.25 m/s over 3.1 mm cells), the cells downstream of them about half
/// as much (+0.76 K), and the shell's outer layer, far from the oil, not measurably. If the
/// inlet cells did not receive T_in, T_s would reach no cell at all.
#[test]
fn supply_temperature_reaches_the_film_through_the_inlet_cells() {
    let mut p = small_grid();
    p.oil_hole_diameter = 3e-3;
    p.oil_hole_angle = 97.5f64.to_radians();
    let run = |ts: f64| {
        let mut q = p.clone();
        q.oil_supply_temperature = ts;
        let (g, mut m) = setup(&q);
        let f = leaking_film(&q, &g, 2e6);
        let mut s = m.initial_state();
        m.step(&mut s, &f.input(), 1e-3).unwrap();
        (s, m.last_energy_balance())
    };
    let ts = p.ambient_temperature;
    let ((s0, b0), (s1, b1)) = (run(ts), run(ts + 10.0));
    let mix_rise = b1.inlet_temperature - b0.inlet_temperature;
    let frac = b0.supply_flow / (b0.supply_flow + b0.recirculation_flow);
    assert!(
        (mix_rise - 10.0 * frac).abs() < 1e-9,
        "{mix_rise} vs {}",
        10.0 * frac
    );
    let g = Grid::new(p.n_theta, p.n_z, p.bearing_radius, p.bearing_width);
    let m = ThermalModel::new(&p, &g).unwrap();
    let hole = m.inlet_cells();
    let nc = g.len();
    let (mut hole_rise, mut other_rise) = (0.0f64, 0.0f64);
    for (idx, (a, b)) in s0.film.iter().zip(&s1.film).enumerate() {
        if hole[idx % nc] {
            hole_rise = hole_rise.max(b - a);
        } else {
            other_rise = other_rise.max(b - a);
        }
    }
    eprintln!(
        "mix +{mix_rise:.4} K; film: hole cells +{hole_rise:.4} K, others +{other_rise:.4} K"
    );
    assert!(hole_rise > 0.1 * mix_rise, "hole cells +{hole_rise} K");
    assert!(hole_rise > 1.5 * other_rise, "{hole_rise} vs {other_rise}");
    let outer = (p.n_r_shell - 1) * nc;
    let shell_rise = s0.shell[outer..]
        .iter()
        .zip(&s1.shell[outer..])
        .fold(0.0f64, |a, (x, y)| a.max(y - x));
    assert!(shell_rise < 0.01 * mix_rise, "outer shell +{shell_rise} K");
}

/// Oil drawn in through the film's ends is at the supply temperature (docs/model.md §7, the
/// module header: "oil drawn in through an end face (only with an inward axial pressure
/// gradient) is at T_s"). A quiescent film (U = 0, uniform h = C) at a uniform sub-ambient
/// gauge pressure −P: the only flow is the Poiseuille inflow through both ends, driven by the
/// gradient P/(Δz/2) to the boundary's p = 0 half a cell away, ρ(P/(Δz/2))/(2η) ∫ζ(h − ζ)dζ Δx
/// per column and layer (the profile of eq. 13), and it vanishes in the end rows at their own
/// temperature (advective form). The supply is 10 K above the field, so the end rows warm and
/// the oil carries heat in: the balance's oil term is Σ ṁc_p(T_cell − T_s) over the end faces
/// (computed here from that reference flow and the solved field, to 1e-12 relative: the same
/// products in another order), the step's balance closes (to 1e-9 of the heat brought in: the
/// solver stops at 1e-12 of the step's power imbalance, about √n·1e-12 of the largest flow as
/// in the steady balance test; measured 6e-11), the two ends mirror each other (the problem is
/// symmetric in z; 1e-9 K, the solver's precision; measured 6e-14 K) and the end rows' oil
/// warms a thousand times more than the middle rows', which get no supply oil, only what
/// conduction brings them (measured 0.84 K against 7.4e-5 K).
#[test]
fn oil_drawn_in_through_the_ends_is_at_the_supply_temperature() {
    let mut p = small_grid();
    p.oil_supply_temperature = p.ambient_temperature + 10.0;
    let (g, mut m) = setup(&p);
    let pmax = 2e4;
    let mut f = Film::quiet(&p, &g);
    f.p.iter_mut().for_each(|v| *v = -pmax);
    let mut s = m.initial_state();
    m.step(&mut s, &f.input(), 1e-3).unwrap();
    let b = m.last_energy_balance();

    let (nt, nz, nf, nc) = (g.n_theta, g.n_z, p.n_film, g.len());
    let h = p.clearance;
    let grad = pmax / (0.5 * g.dz);
    let mut oil = 0.0;
    for l in 0..nf {
        let (a, bb) = (l as f64 * h / nf as f64, (l + 1) as f64 * h / nf as f64);
        let pois = h * (bb * bb - a * a) / 2.0 - (bb.powi(3) - a.powi(3)) / 3.0;
        let mdot = p.oil_density * grad / (2.0 * p.oil_viscosity) * pois * g.dx();
        for i in 0..nt {
            for k in [0, nz - 1] {
                oil += mdot * p.oil_cp * (s.film[g.idx(i, k) + nc * l] - p.oil_supply_temperature);
            }
        }
    }
    eprintln!("{b:?}; reference oil term {oil:e} W");
    assert!(oil < 0.0, "the supply oil brings heat in: {oil} W");
    assert!(
        (b.oil - oil).abs() <= 1e-12 * oil.abs(),
        "oil term {} W against {oil} W",
        b.oil
    );
    assert!(b.residual().abs() <= 1e-9 * oil.abs(), "{b:?}");
    let (mut end, mut middle, mut asym) = (0.0f64, 0.0f64, 0.0f64);
    for l in 0..nf {
        for i in 0..nt {
            for k in 0..nz {
                let t = s.film[g.idx(i, k) + nc * l];
                let mirror = s.film[g.idx(i, nz - 1 - k) + nc * l];
                asym = asym.max((t - mirror).abs());
                assert!(
                    (t - mirror).abs() <= 1e-9,
                    "({i}, {k}, {l}): {t} K, mirrored {mirror} K"
                );
                let rise = t - p.ambient_temperature;
                if k == 0 || k + 1 == nz {
                    end = end.max(rise);
                } else {
                    middle = middle.max(rise);
                }
            }
        }
    }
    eprintln!(
        "film rise: end rows {end:e} K, middle rows {middle:e} K; mirror {asym:e} K; residual {:e}",
        b.residual() / oil
    );
    assert!(
        end > 1e3 * middle,
        "end rows +{end} K, middle rows +{middle} K"
    );
}

/// The journal's axial cells: one per bore row, and one overhang cell at each end when the
/// journal is longer than the bearing (layout `kj + n_zj j`, docs/model.md §7). The journal's
/// mean rise under bore row k (the δ_T,J of the thermal deformation) is the area-weighted mean
/// over the rings of the cells under that row, kj = k + 1 with the overhang: ring j is the
/// annulus jΔr..(j + 1)Δr, area ∝ 2j + 1. Checked on a field that differs by ring and by axial
/// cell (so a row shifted by one, or all rows read from one, gives another number), to
/// round-off (1e-12 K on rises of ~10 K). Then one 1 ms step of the heat model (a quiescent
/// film) from that field, on each layout, one ring included: the journal stays warmer than the
/// ambient everywhere.
#[test]
fn journal_cells_follow_the_documented_layout() {
    for (factor, extra) in [(1.0, 0), (1.5, 2)] {
        for n_r_journal in [3, 1] {
            let mut p = Params::default();
            p.n_theta = 16;
            p.n_z = 4;
            p.n_r_journal = n_r_journal;
            p.journal_length = factor * p.bearing_width;
            let (g, mut m) = setup(&p);
            let nzj = m.n_zj();
            assert_eq!(nzj, p.n_z + extra);
            let mut s = m.initial_state();
            assert_eq!(s.journal.len(), nzj * n_r_journal);
            let t_inf = p.ambient_temperature;
            for j in 0..n_r_journal {
                for kj in 0..nzj {
                    s.journal[kj + nzj * j] = t_inf + 10.0 + 3.0 * j as f64 + (kj * kj) as f64;
                }
            }
            let mut rise = vec![0.0; p.n_z];
            m.journal_mean_rise(&s, &mut rise);
            let weight: f64 = (0..n_r_journal).map(|j| (2 * j + 1) as f64).sum();
            for (k, &r) in rise.iter().enumerate() {
                let kj = k + extra / 2;
                let expected = (0..n_r_journal)
                    .map(|j| (2 * j + 1) as f64 * (s.journal[kj + nzj * j] - t_inf))
                    .sum::<f64>()
                    / weight;
                assert!(
                    (r - expected).abs() < 1e-12,
                    "L_J/L = {factor}, {n_r_journal} rings, row {k}: {r} K, expected {expected} K"
                );
            }
            // a step of the heat model from this field (a quiescent film) runs on every layout
            m.step(&mut s, &Film::quiet(&p, &g).input(), 1e-3).unwrap();
            m.journal_mean_rise(&s, &mut rise);
            assert!(rise.iter().all(|r| r.is_finite() && *r > 0.0), "{rise:?}");
        }
    }
}

/// Conduction in the journal (docs/model.md §7; module header): each journal cell of layer j
/// (radii jΔr to (j + 1)Δr, Δr = R_J/n_r_journal) and axial cell of length Δz_kj (Δz, the
/// overhang cells the overhang) holds ρc π((j+1)² − j²)Δr² Δz_kj; neighbouring layers exchange
/// 2πkΔz_kj / ln(r_c,j+1/r_c,j) (the exact cylindrical conductance between the centre radii
/// r_c = (j + ½)Δr), neighbouring axial cells k A_j / (½(Δz_a + Δz_b)) through the layer's
/// annulus A_j, and the end cells lose heat to the ambient through the half cell in series with
/// h_h A_j. Every cell but the surface layer's (which couples to the film through the
/// surface node, not part of the state) must close its backward-Euler balance
/// cap (T − T⁰)/Δt = Σ G (T_neighbour − T) with these conductances, after one 1 ms step from a
/// field that differs by layer and axial cell (a quiescent film: no heat source), with the
/// journal as long as the bearing and with an overhang (the overhang cells' length and their
/// mixed centre distance). The solve stops at 1e-12 of the step's power imbalance: the balance
/// closes to 1e-9 of the largest flow of the cell (measured 1.5e-11 and 2.8e-11).
#[test]
fn the_journal_conducts_radially_and_axially() {
    for extra in [0.0, 3e-3] {
        let mut p = Params::default();
        p.n_theta = 16;
        p.n_z = 4;
        p.n_r_shell = 2;
        p.n_film = 3;
        p.n_r_journal = 4;
        p.journal_length = p.bearing_width + extra;
        let (g, mut m) = setup(&p);
        let (nrj, nzj) = (p.n_r_journal, m.n_zj());
        let t_inf = p.ambient_temperature;
        let mut s = m.initial_state();
        for j in 0..nrj {
            for kj in 0..nzj {
                s.journal[kj + nzj * j] = t_inf + 10.0 - 2.5 * j as f64 + (kj * kj) as f64;
            }
        }
        let t0 = s.clone();
        let f = Film::quiet(&p, &g);
        let dt = 1e-3;
        m.step(&mut s, &f.input(), dt).unwrap();

        let (k, rho_c) = (p.journal_k, p.journal_density * p.journal_cp);
        let dr = p.journal_radius() / nrj as f64;
        let rc = |j: usize| (j as f64 + 0.5) * dr;
        let annulus = |j: usize| PI * dr * dr * (((j + 1) * (j + 1) - j * j) as f64);
        let over = 0.5 * extra;
        let len = |kj: usize| {
            if extra > 0.0 && (kj == 0 || kj + 1 == nzj) {
                over
            } else {
                g.dz
            }
        };
        let t = |kj: usize, j: usize| s.journal[kj + nzj * j];
        let mut worst = 0.0f64;
        for j in 0..nrj - 1 {
            for kj in 0..nzj {
                let here = t(kj, j);
                let mut flows =
                    vec![rho_c * annulus(j) * len(kj) / dt * (t0.journal[kj + nzj * j] - here)];
                let radial = |a: usize, b: usize| 2.0 * PI * k * len(kj) / (rc(b) / rc(a)).ln();
                flows.push(radial(j, j + 1) * (t(kj, j + 1) - here));
                if j > 0 {
                    flows.push(radial(j - 1, j) * (t(kj, j - 1) - here));
                }
                for nb in [kj.checked_sub(1), Some(kj + 1).filter(|&x| x < nzj)] {
                    match nb {
                        Some(b) => {
                            let gz = k * annulus(j) / (0.5 * (len(kj) + len(b)));
                            flows.push(gz * (t(b, j) - here));
                        }
                        None => {
                            let (half, surf) = (
                                k * annulus(j) / (0.5 * len(kj)),
                                p.heat_transfer_coefficient * annulus(j),
                            );
                            flows.push(half * surf / (half + surf) * (t_inf - here));
                        }
                    }
                }
                let sum: f64 = flows.iter().sum();
                let scale = flows.iter().fold(0.0f64, |a, x| a.max(x.abs()));
                worst = worst.max(sum.abs() / scale);
                assert!(
                    sum.abs() <= 1e-9 * scale,
                    "overhang {extra}: journal cell ({kj}, {j}) balance {sum:e} W of flows {flows:?}"
                );
            }
        }
        eprintln!("overhang {extra} m: worst relative imbalance {worst:e}");
    }
}

/// The upwind advection and the oil hole's inflow on both sides of the hole: a concentric film
/// sheared at +U and at −U (no pressure, uniform h) is the same problem mirrored about the
/// hole's centre line θ = 90° (cell i ↔ n_θ/2 − 1 − i: the hole's cells map onto themselves),
/// so after some steps the film temperatures of one are those of the other mirrored, to the
/// solver's round-off. Oil leaving the hole downstream and oil carried back into it from the
/// other side take different branches of the advection for +U and −U; a sign or factor wrong
/// in one breaks the mirror.
#[test]
fn reversed_shear_mirrors_the_temperature_field_about_the_hole() {
    let p = Params::default();
    let (g, mut m_pos) = setup(&p);
    let (_, mut m_neg) = setup(&p);
    let mut f = Film::quiet(&p, &g);
    let (mut s_pos, mut s_neg) = (m_pos.initial_state(), m_neg.initial_state());
    // Each step's energy balance closes to BALANCE_TOL, as in
    // `steady_state_energy_balance_closes` (measured 6e-11 of the generated power at worst):
    // the oil term, evaluated from the face flows apart from the matrix, takes the branches of
    // oil leaving and entering the hole either way too.
    let mut worst_balance = 0.0f64;
    for (m, s, sign) in [
        (&mut m_pos, &mut s_pos, 1.0),
        (&mut m_neg, &mut s_neg, -1.0),
    ] {
        f.u = sign * u_1000rpm(&p);
        for _ in 0..5 {
            m.step(s, &f.input(), 0.1).unwrap();
            let b = m.last_energy_balance();
            worst_balance = worst_balance.max(b.residual().abs() / b.generated);
            assert!(
                b.residual().abs() < BALANCE_TOL * b.generated,
                "U {}: {b:?}",
                f.u
            );
        }
    }
    let nc = g.len();
    let (mut t_pos, mut t_neg) = (vec![0.0; nc], vec![0.0; nc]);
    m_pos.film_mean_temperature(&s_pos, &mut t_pos);
    m_neg.film_mean_temperature(&s_neg, &mut t_neg);
    let nt = g.n_theta;
    let rise = t_pos.iter().fold(0.0f64, |a, &t| a.max(t)) - p.ambient_temperature;
    assert!(rise > 0.1, "the shear heats the film ({rise} K)");
    let mut worst = 0.0f64;
    let mut asym = 0.0f64;
    for k in 0..g.n_z {
        for i in 0..nt {
            let j = (nt / 2 + nt - 1 - i) % nt;
            worst = worst.max((t_pos[g.idx(i, k)] - t_neg[g.idx(j, k)]).abs());
            asym = asym.max((t_pos[g.idx(i, k)] - t_pos[g.idx(j, k)]).abs());
        }
    }
    // The field itself is not symmetric (the oil is carried downstream): the comparison has
    // something to see.
    assert!(asym > 1e-3, "asymmetry of one field {asym} K");
    eprintln!(
        "rise {rise} K, asymmetry {asym} K, mirror mismatch {worst} K, balance {worst_balance:e}"
    );
    assert!(worst < 1e-8, "mirror mismatch {worst} K (rise {rise} K)");
}
