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
/// when the Newton iteration stalls on round-off or on the coupling tolerance (with the elastic
/// shell: the eq. 27 tolerance if that is looser, see [`stalled_bound`]).
const EQ_TOL: f64 = 1e-7;
const EQ_TOL_STALLED: f64 = 1e-6;

/// The relative force residual accepted from a stalled Newton iteration: 1e-6, or with the
/// elastic shell the eq. 27 tolerance if that is looser — the load–deformation iteration ends
/// at a relative pressure change of `solver.elastic_tolerance`, which leaves the film force
/// uncertain by about that fraction of the load, so no Newton step can do better (measured on
/// 36 × 8 at 10 kN and 1000 rpm: stalls at 1.4e-6 of the load with the tolerance at 1e-5).
fn stalled_bound(core: &Core) -> f64 {
    let p = &core.params;
    if p.elastic_on {
        EQ_TOL_STALLED.max(p.elastic_tolerance)
    } else {
        EQ_TOL_STALLED
    }
}

/// The force residual [N] of the relative bound `rel` under `load` [N]: relative to the load,
/// absolute (in N) below 1 N, where a relative bound would ask for round-off.
fn residual_bound(rel: f64, load: f64) -> f64 {
    rel * load.max(1.0)
}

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

/// Halvings of a Newton step before the safeguarded equilibrium iteration gives up.
const BACKTRACKS: usize = 30;

/// Longest step of the equilibrium iteration through the film `h`: half its present minimum,
/// with rough surfaces at least one σ (in contact, where p_c is steep and h_min may be ≤ 0).
fn step_limit(core: &Core, h: &[f64]) -> f64 {
    let h_min = h.iter().cloned().fold(f64::INFINITY, f64::min);
    if core.surfaces.rough() {
        (0.5 * h_min).max(core.surfaces.sigma())
    } else {
        0.5 * h_min
    }
}

/// Backtracking along the Newton step `step` from `pos`: the trial pos + s·step, s first
/// min(1, limit/|step|), halved up to [`BACKTRACKS`] times until the trial lies within
/// `e_max` of the centre and `eval` there gives a residual below `rn` (`None` from `eval`, a
/// failed solve, counts as a rising residual; a trial outside is not evaluated). The accepted
/// trial and what `eval` gave there, `None` if no trial was accepted.
fn backtrack<T>(
    pos: [f64; 2],
    step: [f64; 2],
    limit: f64,
    e_max: f64,
    rn: f64,
    mut eval: impl FnMut([f64; 2]) -> Option<(f64, T)>,
) -> Option<([f64; 2], T)> {
    let len = (step[0] * step[0] + step[1] * step[1]).sqrt();
    let mut s = 1.0f64.min(limit / len.max(1e-300));
    for _ in 0..BACKTRACKS {
        let trial = [pos[0] + s * step[0], pos[1] + s * step[1]];
        if (trial[0] * trial[0] + trial[1] * trial[1]).sqrt() < e_max {
            if let Some((r, t)) = eval(trial) {
                if r < rn {
                    return Some((trial, t));
                }
            }
        }
        s *= 0.5;
    }
    None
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
        // The rough step's limit (the smooth one is taken in the log of the gap instead).
        let limit = core.surfaces.rough().then(|| step_limit(core, &film.h));
        let k = stiffness_of_last_solve(core, solver, jw, st, omega);
        let Some(step) = k.lu().solve(&nalgebra::Vector2::new(-r[0], -r[1])) else {
            return Ok(None);
        };
        if let Some(limit) = limit {
            let s = 1.0f64.min(limit / step.norm().max(1e-300));
            pos = [pos[0] + s * step[0], pos[1] + s * step[1]];
        } else {
            pos = log_gap_step(pos, [step[0], step[1]], c);
        }
        if pos[0].hypot(pos[1]) >= if core.surfaces.rough() { 1.5 * c } else { c } {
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
    if core.surfaces.rough() {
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
    let tol = residual_bound(EQ_TOL, load);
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
        // where p_c is steep), then backtracking until the residual falls; a failed solve
        // (too far) backtracks like a rising residual.
        let e_max = if core.surfaces.rough() { 1.5 * c } else { c };
        let limit = step_limit(core, &solver.film.h);
        let found = backtrack(pos, [step[0], step[1]], limit, e_max, rn, |trial| {
            let ft = solver.evaluate(core, st, trial, [0.0; 2], omega).ok()?;
            let rt = total_force(core, &ft, load);
            Some((norm(rt), (ft, rt)))
        });
        let Some((trial, (ft, rt))) = found else {
            break;
        };
        pos = trial;
        f = ft;
        r = rt;
    }
    let rn = norm(r);
    if rn <= residual_bound(stalled_bound(core), load) {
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
            smooth: !core.surfaces.rough(),
        },
    ))
}

#[cfg(test)]
mod tests {
    use crate::model::error::{Failure, ModelError};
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

    /// The start at rest (no film: the short-bearing solution needs a speed) is the rough
    /// contact start where it lies inside the clearance (100 N: e < C), else 0.99 C on the load
    /// line (1 kN: the contact start, 1.014 C, is outside), in both cases on the load line.
    #[test]
    fn the_start_at_rest_is_on_the_load_line() {
        let mut m = Model::new(Params {
            n_theta: 36,
            n_z: 8,
            ..Params::default()
        })
        .unwrap();
        let c = m.core.params.clearance;
        let dir = m.core.load_dir;
        let angle = dir[1].atan2(dir[0]);
        for load in [100.0, 1000.0] {
            let mut st = m.state.clone();
            let e_c = super::contact_start(&m.core, &mut m.ws.solver, &st, load);
            let pos = super::closed_form_start(&m.core, &mut m.ws.solver, &mut st, load, 0.0);
            let e = if e_c < c { e_c } else { 0.99 * c };
            eprintln!("{load} N: contact start {} C, start {} C", e_c / c, e / c);
            assert_eq!(
                (load < 500.0),
                (e_c < c),
                "{load} N: contact start {} C",
                e_c / c
            );
            assert_eq!(pos, [e * angle.cos(), e * angle.sin()], "{load} N");
        }
    }

    /// A smooth journal at a crawl (1e-6 rad/s) cannot carry 1 kN on its film: the
    /// equilibrium is refused (not taken as a stalled point: the residual is about the whole
    /// load, far above 1e-6 of it), the reason saying that smooth surfaces need a speed. The
    /// safeguarded iteration's path there, Newton steps cut to half the minimum gap as the
    /// journal closes on the bore, is pinned by its factorisations (541, a snapshot).
    #[test]
    fn a_smooth_journal_at_a_crawl_is_refused_with_the_reason() {
        let mut m = Model::new(Params {
            n_theta: 36,
            n_z: 8,
            roughness_on: false,
            elastic_on: false,
            thermal_on: false,
            ..Params::default()
        })
        .unwrap();
        m.coarse = None;
        let load = 1000.0;
        let (residual, smooth, factorisations) = refused(&mut m, load, 1e-6);
        assert!(smooth, "smooth surfaces");
        assert!(
            residual > 0.9 * load && residual <= load,
            "residual {residual} N"
        );
        assert_eq!(factorisations, 541);
    }

    /// The equilibrium of `m` from its own state and start under `load` at `omega`, expected to
    /// be refused: the force residual, whether the surfaces are smooth, the factorisations.
    fn refused(m: &mut Model, load: f64, omega: f64) -> (f64, bool, u64) {
        let mut st = m.state.clone();
        let (f0, _) = m.reynolds_counts();
        let r = super::equilibrium(
            &m.core,
            &mut m.ws.solver,
            &mut m.ws.jac,
            &mut st,
            load,
            omega,
            None,
        );
        let factorisations = m.reynolds_counts().0 - f0;
        match r {
            Err(ModelError::NoConvergence {
                failure:
                    Failure::Equilibrium {
                        residual, smooth, ..
                    },
                ..
            }) => {
                eprintln!("refused: residual {residual} N, {factorisations} factorisations");
                (residual, smooth, factorisations)
            }
            other => panic!("{:?}", other.map(|(p, _)| p)),
        }
    }

    /// The residual bounds: of the load, and in newtons below 1 N.
    #[test]
    fn the_residual_bound_is_relative_to_the_load_above_1_n() {
        assert_eq!(super::residual_bound(1e-6, 1000.0), 1e-6 * 1000.0);
        assert_eq!(super::residual_bound(1e-7, 5e4), 1e-7 * 5e4);
        assert_eq!(super::residual_bound(1e-6, 0.25), 1e-6);
        assert_eq!(super::residual_bound(1e-6, 0.0), 1e-6);
    }

    /// A stalled iteration is accepted within the coupling's own tolerance: on 36 × 8 at 10 kN
    /// and 1000 rpm with the eq. 27 tolerance at 1e-5 the Newton iteration stalls at about
    /// 1.4e-6 of the load (measured 1.36e-6), above the 1e-6 of a rigid stall, and the point is
    /// taken, its residual within 1e-5 of the load; at the default tolerance (1e-6) the same
    /// point converges below 1e-7 of the load.
    #[test]
    fn a_loose_coupling_tolerance_takes_its_stalled_point() {
        for (tol, bound) in [(1e-5, 1e-5), (1e-6, super::EQ_TOL)] {
            let mut m = Model::new(Params {
                n_theta: 36,
                n_z: 8,
                thermal_on: false,
                elastic_tolerance: tol,
                ..Params::default()
            })
            .unwrap();
            let load = 1e4;
            m.initialize_at_speed(0.0, load, 104.7).unwrap();
            let r = super::total_force(&m.core, &m.state.forces, load);
            let rn = r[0].hypot(r[1]);
            eprintln!("tolerance {tol:e}: residual {:e} of the load", rn / load);
            assert!(rn <= bound * load, "tolerance {tol:e}: residual {rn:e} N");
        }
    }

    /// Under a load the asperities cannot carry within 1.5 C (10 MN at rest), the rigid
    /// iteration started at 1.4 C steps outwards (by σ a pass, the film closed) and gives up
    /// at that bound, after 8 passes (a snapshot), instead of pressing on through its 30; the
    /// whole equilibrium refuses the load (rough: without the smooth-surface hint).
    #[test]
    fn the_rigid_iteration_stops_at_the_bound() {
        let mut m = Model::new(Params {
            n_theta: 36,
            n_z: 8,
            elastic_on: false,
            thermal_on: false,
            ..Params::default()
        })
        .unwrap();
        m.coarse = None;
        let c = m.core.params.clearance;
        let dir = m.core.load_dir;
        let mut st = m.state.clone();
        st.p.iter_mut().for_each(|v| *v = 0.0);
        let load = 1e7;
        let start = [1.4 * c * dir[0], 1.4 * c * dir[1]];
        let (f0, _) = m.reynolds_counts();
        let r = super::rigid_newton(
            &m.core,
            &mut m.ws.solver,
            &mut m.ws.jac,
            &mut st,
            start,
            load,
            0.0,
            super::EQ_TOL * load,
        );
        let (f1, _) = m.reynolds_counts();
        eprintln!(
            "{:?}, {} factorisations",
            r.as_ref().map(|o| o.is_some()),
            f1 - f0
        );
        assert!(matches!(r, Ok(None)));
        assert_eq!(f1 - f0, 8, "factorisations");
        // The whole equilibrium from its own start then refuses the load: the safeguarded
        // iteration's trials beyond 1.5 C are not solved, and no trial within it falls (a
        // snapshot of its factorisations pins that path).
        let (residual, smooth, factorisations) = refused(&mut m, load, 0.0);
        assert!(!smooth, "rough surfaces");
        assert!(residual > 0.5 * load, "residual {residual} N");
        assert_eq!(factorisations, 84);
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

    /// The equilibrium iteration's line search, on a residual of its own: the step cut to the
    /// limit, halved while the residual does not fall (a residual equal to the last is not a
    /// fall), while the solve fails, and while the trial lies outside the film (on the bound
    /// is outside; such a trial is not solved); given up after 30 trials.
    #[test]
    fn the_line_search_halves_until_the_residual_falls_inside_the_film() {
        use super::backtrack;
        // A step of length 2 along x from (0.1, 0.2).
        let (pos, step) = ([0.1, 0.2], [2.0, 0.0]);
        let mut seen = Vec::new();
        let mut run = |limit: f64, e_max: f64, r: &dyn Fn(f64) -> Option<f64>| {
            seen.clear();
            let out = backtrack(pos, step, limit, e_max, 1.0, |t| {
                seen.push(t[0]);
                r(t[0]).map(|v| (v, t[0] * 10.0))
            });
            (out, seen.clone())
        };
        // The whole step when it is within the limit and the residual falls.
        let (out, seen) = run(3.0, 10.0, &|_| Some(0.5));
        assert_eq!(out, Some(([2.1, 0.2], 21.0)));
        assert_eq!(seen, [2.1]);
        // Cut to the limit (0.5 of 2: a quarter of the step).
        let (out, _) = run(0.5, 10.0, &|_| Some(0.5));
        assert_eq!(out.map(|o| o.0), Some([0.6, 0.2]));
        // Halved while the residual rises or stays (1.0 is the last residual) or the solve
        // fails.
        let (out, seen) = run(3.0, 10.0, &|x| {
            if x > 2.0 {
                Some(1.5)
            } else if x > 1.0 {
                Some(1.0)
            } else if x > 0.5 {
                None
            } else {
                Some(0.9)
            }
        });
        let at = |s: f64| 0.1 + s * 2.0;
        assert_eq!(seen, [at(1.0), at(0.5), at(0.25), at(0.125)]);
        assert_eq!(out.map(|o| o.0), Some([at(0.125), 0.2]));
        // Outside the film (beyond e_max, or on it) the trial is not solved: the first trial
        // inside is the one at a quarter, (0.6, 0.2), at √0.4 = 0.632 from the centre.
        let (out, seen) = run(3.0, (0.6f64 * 0.6 + 0.2 * 0.2).sqrt() + 1e-12, &|_| {
            Some(0.5)
        });
        assert_eq!(seen, [0.6]);
        assert_eq!(out.map(|o| o.0), Some([0.6, 0.2]));
        let on_bound = (1.1f64 * 1.1 + 0.2 * 0.2).sqrt();
        let (_, seen) = run(3.0, on_bound, &|_| Some(0.5));
        assert_eq!(seen, [0.6]);
        // No fall in 30 trials: none.
        let (out, seen) = run(3.0, 10.0, &|_| Some(2.0));
        assert_eq!(out, None);
        assert_eq!(seen.len(), 30);
        assert_eq!(seen[29], at(0.5f64.powi(29)));
    }

    /// A rigid rough model (72 × 16, isothermal, no coarse level) under 1 kN at 1000 rpm: its
    /// model, the Table 5 load, the speed in rad/s and the iteration's force tolerance.
    fn rough_rigid_72x16() -> (Model, f64, f64, f64) {
        let p = Params {
            n_theta: 72,
            n_z: 16,
            elastic_on: false,
            thermal_on: false,
            ..Params::default()
        };
        let mut m = Model::new(p).unwrap();
        m.coarse = None;
        let load = 1000.0;
        (
            m,
            load,
            1000.0 * std::f64::consts::PI / 30.0,
            super::EQ_TOL * load,
        )
    }

    /// The rough rigid film's interleaved Newton / active-set iteration converges by itself
    /// (not through the safeguarded fallback) from the closed-form start and from afar: from
    /// 0.2 C on the load line with every cell seeded pressurised, its steps are cut to half
    /// the minimum gap (0.2 → 0.45 → 0.72 C) and it still ends at the same point, the force
    /// balance within the iteration's tolerance and the two points within 2e-7 C (each within
    /// ~1e-7·W/|K| ≈ 1e-7 C of the exact point by that tolerance; measured 1e-10 C). The
    /// factorisations, one per pass, are a snapshot (6 and 20 measured; the fallback from
    /// afar takes 44): a change in the step, its limit or the seed changes them.
    #[test]
    fn a_rough_rigid_point_converges_in_the_interleaved_iteration() {
        // The rigid iteration of a fresh model from `start` (the closed-form start if None,
        // else every cell seeded pressurised): its point, forces and factorisations.
        let from = |start: Option<f64>| {
            let (mut m, load, omega, tol) = rough_rigid_72x16();
            let (c, dir) = (m.core.params.clearance, m.core.load_dir);
            let mut st = m.state.clone();
            let start = match start {
                None => super::closed_form_start(&m.core, &mut m.ws.solver, &mut st, load, omega),
                Some(e) => {
                    st.p.iter_mut().for_each(|v| *v = 1.0);
                    [e * c * dir[0], e * c * dir[1]]
                }
            };
            let (f0, _) = m.reynolds_counts();
            let (pos, f) = super::rigid_newton(
                &m.core,
                &mut m.ws.solver,
                &mut m.ws.jac,
                &mut st,
                start,
                load,
                omega,
                tol,
            )
            .unwrap()
            .unwrap_or_else(|| panic!("not converged from {start:?}"));
            (pos, f, m.reynolds_counts().0 - f0)
        };
        let (m, load, _, tol) = rough_rigid_72x16();
        let c = m.core.params.clearance;
        let ((near, f_near, f1), (far, f_far, f2)) = (from(None), from(Some(0.2)));
        let gap = (near[0] - far[0]).hypot(near[1] - far[1]);
        eprintln!(
            "e = {} C; {} and {} factorisations; points {:.2e} C apart",
            near[0].hypot(near[1]) / c,
            f1,
            f2,
            gap / c
        );
        for f in [&f_near, &f_far] {
            let r = super::total_force(&m.core, f, load);
            assert!(r[0].hypot(r[1]) <= tol, "force residual {r:?} N");
        }
        assert!(gap < 2e-7 * c, "points {} C apart", gap / c);
        assert_eq!((f1, f2), (6, 20), "factorisations (near, far)");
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
