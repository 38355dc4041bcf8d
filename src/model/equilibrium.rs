//! Static and steady equilibrium of the journal under a load at a given speed (v = 0).
//!
//! Newton's method on the force balance F_h(x) + F_c(x) + W = 0 with the exact stiffness of
//! each solve (back-substitutions on its final factorisation, `jacobians`; with the elastic
//! shell the coupled sensitivity, the deflection following the journal), every solve
//! warm-started from the last (pressure, so the cavitation set, and deflection). Without the
//! load–deformation coupling the cavitation set is converged together with the position, one
//! active-set iteration (one factorisation) per Newton step ([`rigid_newton`]); with it, each
//! Newton step is a converged coupled solve, backtracked until the residual falls. The start is
//! already close:
//! - the short-bearing (Ocvirk) closed form for the film, eccentricity and attitude angle
//!   from the Sommerfeld relation W = ηUL³/(4C²)·ε√(π²(1−ε²)+16ε²)/(1−ε²)², tan φ =
//!   π√(1−ε²)/(4ε) (Hamrock, Fundamentals of Fluid Film Lubrication, ch. 14; an approximation
//!   for L/D ≪ 1, here only a start);
//! - with rough surfaces, the rigid asperity-contact solution along the load line (the contact
//!   force alone carries the load) when it is the smaller eccentricity: film and contact
//!   forces add, so the equilibrium lies below both single-mechanism eccentricities and the
//!   smaller one is the closer start (at the near-zero start-up speed it is the contact one).
#![forbid(unsafe_code)]

use super::coupling::FilmSolver;
use super::error::{failed, Failure, ModelError};
use super::forces::{integrate_forces, total_force};
use super::jacobians::{stiffness_of_last_solve, JacobianWork};
use super::state::{FilmForces, State};
use super::Core;
use crate::film::film_thickness;

/// Relative force residual of a converged equilibrium (of the load; 1e-7 moves the journal by
/// ~1e-7·W/|K|, about 1e-7 of the clearance at the Table 5 point), and the looser bound accepted
/// when the Newton iteration stalls on round-off or on the coupling tolerance.
const EQ_TOL: f64 = 1e-7;
const EQ_TOL_STALLED: f64 = 1e-6;

/// Short-bearing (Ocvirk) eccentricity ratio and attitude angle [rad] under `load` [N].
pub(crate) fn short_bearing_start(core: &Core, eta: f64, load: f64, omega: f64) -> (f64, f64) {
    let p = &core.params;
    let u = omega * p.journal_radius();
    let scale = eta * u * p.bearing_width.powi(3) / (4.0 * p.clearance * p.clearance);
    let w = |e: f64| {
        let q = 1.0 - e * e;
        scale * e * (std::f64::consts::PI.powi(2) * q + 16.0 * e * e).sqrt() / (q * q)
    };
    // W(ε) rises monotonically from 0 to ∞ on [0, 1): bisection.
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if w(mid) < load {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let e = 0.5 * (lo + hi);
    let phi = (std::f64::consts::PI * (1.0 - e * e).sqrt()).atan2(4.0 * e);
    (e, phi)
}

/// Eccentricity [m] along the load line at which the rigid asperity contact alone carries
/// `load` (with the state's deflection and thermal growth), by bisection on [0, 1.5 C].
fn contact_start(core: &Core, solver: &mut FilmSolver, st: &State, load: f64) -> f64 {
    let g = &core.grid;
    let c = core.params.clearance;
    let dir = core.load_dir;
    let area = g.area();
    let h = &mut solver.film.h;
    let mut carried = |e: f64| {
        film_thickness(
            g,
            c,
            e * dir[0],
            e * dir[1],
            &st.delta_e,
            &st.delta_tb,
            &st.delta_tj,
            h,
        );
        let mut f = 0.0;
        for k in 0..g.n_z {
            for i in 0..g.n_theta {
                let cell = g.idx(i, k);
                // Component of the contact force against the load.
                f +=
                    core.contact.pressure(h[cell]) * area * (g.cos[i] * dir[0] + g.sin[i] * dir[1]);
            }
        }
        f
    };
    let (mut lo, mut hi) = (0.0, 1.5 * c);
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if carried(mid) < load {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The Newton step `step` from `pos` taken in the variables (−ln(1 − e/C), angle) instead of
/// (x, y): its tangential part turns the journal about the centre, its radial part Δe moves
/// the minimum film gap g = C − e by the factor exp(−Δe/g) — the same first-order step, but the
/// film force grows like a power of 1/g, which is far more linear in ln g than in e, so a step
/// towards the bore neither overshoots nor reaches it.
fn log_gap_step(pos: [f64; 2], step: [f64; 2], c: f64) -> [f64; 2] {
    let e = pos[0].hypot(pos[1]);
    if e < 1e-3 * c {
        return [pos[0] + step[0], pos[1] + step[1]];
    }
    let (ur, ut) = ([pos[0] / e, pos[1] / e], [-pos[1] / e, pos[0] / e]);
    let de = step[0] * ur[0] + step[1] * ur[1];
    let da = (step[0] * ut[0] + step[1] * ut[1]) / e;
    let gap = c - e;
    let e_new = c - gap * (-de / gap).exp();
    let a = pos[1].atan2(pos[0]) + da;
    [e_new * a.cos(), e_new * a.sin()]
}

/// Passes of the rigid Newton iteration before it hands over to the safeguarded one.
const RIGID_PASSES: usize = 30;

/// Rigid film (no load–deformation coupling): Newton on the position interleaved with the
/// active-set iteration of the cavitation set, one factorisation per pass — each pass does one
/// active-set iteration at the present position ([`ReynoldsSolver::solve_step`]) and a Newton
/// step with the stiffness of that factorisation, so the set and the position converge
/// together instead of the set being converged at every intermediate position. Converged when
/// a pass changes no cell (its pressure solves the complementarity problem) and the force
/// residual is within `tol`. The step closes the film by at most half its present minimum.
/// `None` if not converged within [`RIGID_PASSES`].
///
/// [`ReynoldsSolver::solve_step`]: crate::reynolds::ReynoldsSolver::solve_step
#[allow(clippy::too_many_arguments)]
fn rigid_newton(
    core: &Core,
    solver: &mut FilmSolver,
    jw: &mut JacobianWork,
    st: &mut State,
    mut pos: [f64; 2],
    load: f64,
    omega: f64,
    tol: f64,
) -> Result<Option<([f64; 2], FilmForces)>, ModelError> {
    let u = omega * core.params.journal_radius();
    let c = core.params.clearance;
    for pass in 0..RIGID_PASSES {
        let film = &mut solver.film;
        if film.fill(core, st, &st.delta_e, pos, [0.0; 2]).is_err() {
            return Ok(None);
        }
        let Ok(changes) =
            film.reynolds
                .solve_step(&film.coeffs, u, &mut st.p, &mut film.rhs, pass == 0)
        else {
            return Ok(None);
        };
        let mut f = integrate_forces(core, film, st, &st.p, omega);
        let r = total_force(core, &f, load);
        if changes == 0 && (r[0] * r[0] + r[1] * r[1]).sqrt() <= tol {
            f.lcp_iterations = 1;
            f.coupling_iterations = 1;
            return Ok(Some((pos, f)));
        }
        let h_min = film.h.iter().cloned().fold(f64::INFINITY, f64::min);
        let k = stiffness_of_last_solve(core, solver, jw, st, omega);
        let Some(step) = k.lu().solve(&nalgebra::Vector2::new(-r[0], -r[1])) else {
            return Ok(None);
        };
        let limit = if core.surfaces.rough {
            (0.5 * h_min).max(core.surfaces.sigma)
        } else {
            0.5 * h_min
        };
        if core.surfaces.rough {
            let s = 1.0f64.min(limit / step.norm().max(1e-300));
            pos = [pos[0] + s * step[0], pos[1] + s * step[1]];
        } else {
            pos = log_gap_step(pos, [step[0], step[1]], c);
        }
        if pos[0].hypot(pos[1]) >= if core.surfaces.rough { 1.5 * c } else { c } {
            return Ok(None);
        }
    }
    Ok(None)
}

/// The start from the closed forms (the short-bearing point, or the rigid contact solution
/// when it is the smaller eccentricity), with `st.p` seeding the cavitation set.
fn closed_form_start(
    core: &Core,
    solver: &mut FilmSolver,
    st: &mut State,
    load: f64,
    omega: f64,
) -> [f64; 2] {
    let c = core.params.clearance;
    let dir = core.load_dir;
    let g = &core.grid;
    let eta = st.eta.iter().sum::<f64>() / st.eta.len() as f64;
    let (eps_o, phi) = if omega > 0.0 {
        short_bearing_start(core, eta, load, omega)
    } else {
        (1.0, 0.0)
    };
    // The journal sits rotated from the load line by φ in the direction of rotation (+θ).
    let load_angle = dir[1].atan2(dir[0]);
    let (mut e0, mut angle) = (eps_o.min(0.99) * c, load_angle + phi);
    if core.surfaces.rough {
        let e_c = contact_start(core, solver, st, load);
        if e_c < eps_o * c {
            e0 = e_c;
            angle = load_angle;
        }
    }
    let pos = [e0 * angle.cos(), e0 * angle.sin()];
    // Warm start of the cavitation set: pressurised where the rigid film converges (∂h/∂θ < 0).
    for k in 0..g.n_z {
        for i in 0..g.n_theta {
            let dh_dtheta = pos[0] * g.sin[i] - pos[1] * g.cos[i];
            st.p[g.idx(i, k)] = if dh_dtheta < 0.1 * e0 { 1.0 } else { 0.0 };
        }
    }
    pos
}

/// Static/steady equilibrium position under `load` at speed `omega` (v = 0) and the forces
/// there; the workspace's last solve is that of the returned point. `start`: a position to
/// start from instead of the closed forms, with `st.p` already seeding the cavitation set
/// (the coarse level's point, `coarse`).
pub(crate) fn equilibrium(
    core: &Core,
    solver: &mut FilmSolver,
    jw: &mut JacobianWork,
    st: &mut State,
    load: f64,
    omega: f64,
    start: Option<[f64; 2]>,
) -> Result<([f64; 2], FilmForces), ModelError> {
    let c = core.params.clearance;
    let mut pos = match start {
        Some(pos) => pos,
        None => closed_form_start(core, solver, st, load, omega),
    };
    let tol = EQ_TOL * load.max(1.0);
    let norm = |r: [f64; 2]| (r[0] * r[0] + r[1] * r[1]).sqrt();
    if !core.params.elastic_on {
        let entry_p = st.p.clone();
        if let Some(found) = rigid_newton(core, solver, jw, st, pos, load, omega, tol)? {
            return Ok(found);
        }
        // Not converged within its passes: the safeguarded iteration below from the start.
        st.p.copy_from_slice(&entry_p);
    }
    let mut f = solver.evaluate(core, st, pos, [0.0; 2], omega)?;
    let mut r = total_force(core, &f, load);
    for _ in 0..100 {
        let rn = norm(r);
        if rn <= tol {
            return Ok((pos, f));
        }
        let k = stiffness_of_last_solve(core, solver, jw, st, omega);
        let step = k
            .lu()
            .solve(&nalgebra::Vector2::new(-r[0], -r[1]))
            .ok_or_else(|| failed(st.time, Failure::SingularStiffness))?;
        // The step may close the film by at most half its present minimum (one σ in contact,
        // where p_c is steep), then backtracking until the residual falls.
        let h_min = solver.film.h.iter().cloned().fold(f64::INFINITY, f64::min);
        let limit = if core.surfaces.rough {
            (0.5 * h_min).max(core.surfaces.sigma)
        } else {
            0.5 * h_min
        };
        let mut s = 1.0f64.min(limit / step.norm().max(1e-300));
        let mut accepted = false;
        for _ in 0..30 {
            let trial = [pos[0] + s * step[0], pos[1] + s * step[1]];
            let e = (trial[0] * trial[0] + trial[1] * trial[1]).sqrt();
            if core.surfaces.rough && e < 1.5 * c || e < c {
                // A failed solve (too far) backtracks like a rising residual.
                if let Ok(ft) = solver.evaluate(core, st, trial, [0.0; 2], omega) {
                    let rt = total_force(core, &ft, load);
                    if norm(rt) < rn {
                        pos = trial;
                        f = ft;
                        r = rt;
                        accepted = true;
                        break;
                    }
                }
            }
            s *= 0.5;
        }
        if !accepted {
            break;
        }
    }
    let rn = norm(r);
    if rn <= EQ_TOL_STALLED * load.max(1.0) {
        // The last solve may be a rejected trial: solve the accepted point again.
        let f = solver.evaluate(core, st, pos, [0.0; 2], omega)?;
        return Ok((pos, f));
    }
    Err(failed(
        st.time,
        Failure::Equilibrium {
            load,
            omega,
            residual: rn,
            smooth: !core.surfaces.rough,
        },
    ))
}

#[cfg(test)]
mod tests {
    use crate::model::Model;
    use crate::params::Params;

    /// The start of a rough steady point at low speed is where the rigid asperity contact alone
    /// carries the load along the load line: at 1 kN (Table 5) the asperity contact force of
    /// the film at the returned eccentricity (the model's film fill and force integration),
    /// projected on the load line, down and 30° past it, gives the load to 1e-10 (the bisection's 50 halvings of 1.5 C resolve the
    /// eccentricity to 1e-20 m, and the force rises by the load over about σ ≈ 0.5 µm, so to
    /// ~1e-13 of it; measured 3e-14), with the journal within 0.1 C of the bore (the load
    /// needs only a small asperity interference: measured e = 1.014 C).
    #[test]
    fn the_contact_start_is_where_the_asperities_carry_the_load() {
        // Down (the default) and 30° past it: along an axis one of the projection's two terms
        // sums to zero by symmetry.
        for load_angle in [-std::f64::consts::FRAC_PI_2, -std::f64::consts::FRAC_PI_3] {
            contact_start_carries(load_angle);
        }
    }

    fn contact_start_carries(load_angle: f64) {
        let p = Params {
            load_angle,
            ..Params::default()
        };
        let mut m = Model::new(p).unwrap();
        let load = 1000.0;
        let st = m.state.clone();
        let e = super::contact_start(&m.core, &mut m.ws.solver, &st, load);
        let c = m.core.params.clearance;
        let dir = m.core.load_dir;
        // The film at that point and its forces, by the model's own force integration.
        let film = &mut m.ws.solver.film;
        film.fill(
            &m.core,
            &st,
            &st.delta_e,
            [e * dir[0], e * dir[1]],
            [0.0; 2],
        )
        .unwrap();
        let no_fluid = vec![0.0; st.p.len()];
        let f = super::integrate_forces(&m.core, film, &st, &no_fluid, 0.0);
        // the contact force against the load, along the load line
        let force = -(f.f_c[0] * dir[0] + f.f_c[1] * dir[1]);
        eprintln!("contact start e = {:.6} C, force {force} N", e / c);
        assert!(
            (force - load).abs() < 1e-10 * load,
            "{force} N at e = {} C",
            e / c
        );
        assert!((e / c - 1.0).abs() < 0.1, "e = {} C", e / c);
    }

    /// The equilibrium's Newton step in the log-gap variables: from e = 0.5 C at 30°, a step
    /// of 0.1 C along the radius and 0.05 C across it leaves the gap C − e times
    /// exp(−Δe/g) = exp(−0.2) and turns the journal by Δt/e = 0.1 rad (to round-off, 1e-12 C);
    /// within 1e-3 C of the centre, where the angle is ill-defined, the step is taken as it is.
    #[test]
    fn the_newton_step_moves_the_gap_by_its_logarithm() {
        let c = 1e-5;
        let a0 = 30f64.to_radians();
        let pos = [0.5 * c * a0.cos(), 0.5 * c * a0.sin()];
        let (ur, ut) = ([a0.cos(), a0.sin()], [-a0.sin(), a0.cos()]);
        let step = [
            0.1 * c * ur[0] + 0.05 * c * ut[0],
            0.1 * c * ur[1] + 0.05 * c * ut[1],
        ];
        let moved = super::log_gap_step(pos, step, c);
        let (e_new, a_new) = (c - 0.5 * c * (-0.2f64).exp(), a0 + 0.1);
        let expected = [e_new * a_new.cos(), e_new * a_new.sin()];
        for (m, x) in moved.iter().zip(&expected) {
            assert!((m - x).abs() < 1e-12 * c, "{moved:?} against {expected:?}");
        }
        let near = [5e-4 * c, -3e-4 * c];
        let step = [0.2 * c, 0.1 * c];
        assert_eq!(
            super::log_gap_step(near, step, c),
            [near[0] + step[0], near[1] + step[1]]
        );
    }

    /// The start of a steady point is the short-bearing (Ocvirk) solution: load
    /// W = η U L³/(4C²) · ε √(π²(1 − ε²) + 16ε²)/(1 − ε²)² and attitude
    /// tan φ = π √(1 − ε²)/(4ε) (e.g. Hamrock, Fundamentals of Fluid Film Lubrication, ch. 10).
    /// Given the load of ε = 0.5 and of ε = 0.9 (computed here from that formula), the start is
    /// that ε to the bisection's resolution (1e-12) and its attitude 53.68° and 20.83° (to 0.01°).
    #[test]
    fn the_steady_start_is_the_short_bearing_solution() {
        let m = Model::new(Params::default()).unwrap();
        let p = &m.core.params;
        let (eta, omega) = (0.02, 100.0);
        let u = omega * p.journal_radius();
        let scale = eta * u * p.bearing_width.powi(3) / (4.0 * p.clearance.powi(2));
        for (e, phi_deg) in [(0.5f64, 53.68), (0.9, 20.83)] {
            let q = 1.0 - e * e;
            let load =
                scale * e * (std::f64::consts::PI.powi(2) * q + 16.0 * e * e).sqrt() / q.powi(2);
            let (e_start, phi) = super::short_bearing_start(&m.core, eta, load, omega);
            assert!((e_start - e).abs() < 1e-12, "ε = {e}: start at {e_start}");
            assert!(
                (phi.to_degrees() - phi_deg).abs() < 0.01,
                "ε = {e}: φ = {}°",
                phi.to_degrees()
            );
        }
    }

    /// Reynolds factorisations of the rigid isothermal smooth 1 kN / 1000 rpm equilibrium
    /// (the `steady --load 1000` point, ε ≈ 0.95) at 72 × 16, the short-bearing start on the
    /// model's own grid (its coarse level removed; `coarse` tests the start from it): measured 6
    /// (one per pass of the interleaved Newton / active-set iteration); bound 7. A converged
    /// active set at every Newton step took 13, finite-difference stiffnesses cost two more
    /// solves per step.
    #[test]
    fn smooth_equilibrium_takes_a_handful_of_factorisations() {
        let mut p = Params::default();
        p.n_theta = 72;
        p.n_z = 16;
        p.roughness_on = false;
        p.elastic_on = false;
        p.thermal_on = false;
        let mut m = Model::new(p).unwrap();
        m.coarse = None;
        let (f0, b0) = m.reynolds_counts();
        let omega = 1000.0 * std::f64::consts::PI / 30.0;
        m.initialize_at_speed(0.0, 1000.0, omega).unwrap();
        let (f1, b1) = m.reynolds_counts();
        eprintln!(
            "{} factorisations, {} back-substitutions, eps {}",
            f1 - f0,
            b1 - b0,
            m.outputs().eccentricity_ratio
        );
        assert!(f1 - f0 <= 7, "{} factorisations", f1 - f0);
    }
}
