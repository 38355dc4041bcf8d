//! Sensitivities of the film forces for the journal's integrator and the equilibrium search:
//! the damping matrix D = ∂F/∂v, the speed sensitivity ∂F/∂ω and the stiffness K = ∂F/∂x of
//! the converged coupled solve, by back-substitutions on its final factorisation.
//!
//! On the final cavitation set the Reynolds balance is A(h) p = b(h, v, ω) on the pressurised
//! cells, so a change of the journal's velocity or speed (a right-hand-side change db) or of the
//! film thickness dh (a change of A and b, `ReynoldsSolver::perturbation_rhs`) moves the
//! pressure by dp = A⁻¹(db − dA p): one back-substitution, S dh for the film part. Rigid, that
//! is the whole answer, exact to first order as long as no cell changes between cavitated and
//! pressurised. With the elastic shell the film also moves by the deflection change
//! dδ = G(dp + p_c'(h) dh), dh = dh_r + dδ: with J = S + diag(p_c'), the coupled sensitivity
//! solves (I − G J) dδ = G(dp₀ + J dh_r) (dp₀ the direct pressure response, dh_r the rigid film
//! change), matrix-free by GMRES with one back-substitution and one FFT deflection per
//! iteration — the linearisation of the eq. 27 iteration at its converged point, solved to a
//! relative residual of [`SENSITIVITY_RTOL`].
#![forbid(unsafe_code)]

use super::coupling::FilmSolver;
use super::error::ModelError;
use super::film::FilmWork;
use super::state::{FilmForces, State};
use super::Core;
use crate::elastic::ElasticShell;
use crate::grid::Grid;
use crate::linsolve::Gmres;
use crate::reynolds::{couette_face, FilmCoeffs};
use nalgebra::Matrix2;

/// Relative residual to which the coupled sensitivities are solved.
pub(crate) const SENSITIVITY_RTOL: f64 = 1e-6;
/// GMRES restart length and cap on operator applications per sensitivity.
pub(crate) const KRYLOV_RESTART: usize = 40;
pub(crate) const KRYLOV_MAX: usize = 400;

/// Buffers of the sensitivities: the derivatives of the film coefficients and of the contact
/// pressure with respect to h, the seed and response fields, the Krylov solver, and the
/// warm-start copies of a re-solve.
pub(crate) struct JacobianWork {
    pub dcoef: FilmCoeffs,
    /// ∂p_c/∂h per cell [Pa/m].
    pub dpc: Vec<f64>,
    /// Direct pressure response dp₀, rigid film change dh_r; total film change dh and
    /// pressure change dp of the coupled response.
    dp0: Vec<f64>,
    dh_r: Vec<f64>,
    pub dh: Vec<f64>,
    pub dp: Vec<f64>,
    /// Krylov right-hand side, solution and operator scratch.
    rhs: Vec<f64>,
    ddelta: Vec<f64>,
    tmp: Vec<f64>,
    pub gmres: Gmres,
    fd_p: Vec<f64>,
    fd_delta: Vec<f64>,
}

impl JacobianWork {
    pub fn new(n: usize) -> JacobianWork {
        JacobianWork {
            dcoef: FilmCoeffs::new(n),
            dpc: vec![0.0; n],
            dp0: vec![0.0; n],
            dh_r: vec![0.0; n],
            dh: vec![0.0; n],
            dp: vec![0.0; n],
            rhs: vec![0.0; n],
            ddelta: vec![0.0; n],
            tmp: vec![0.0; n],
            gmres: Gmres::new(n, KRYLOV_RESTART),
            fd_p: vec![0.0; n],
            fd_delta: vec![0.0; n],
        }
    }
}

/// ∂p_c/∂h per cell by central differences of the contact law (step 1e-4 σ; zero without
/// roughness, where there is no asperity contact).
pub(crate) fn contact_derivative(core: &Core, h: &[f64], dpc: &mut [f64]) {
    if !core.surfaces.rough() {
        dpc.iter_mut().for_each(|v| *v = 0.0);
        return;
    }
    let d = 1e-4 * core.surfaces.sigma();
    for (dp, &hc) in dpc.iter_mut().zip(h) {
        *dp = (core.contact.pressure(hc + d) - core.contact.pressure(hc - d)) / (2.0 * d);
    }
}

/// Derivatives of the coefficients and of the contact pressure of the last solve (whose
/// fields are those of `st`, at surface speed `u` [m/s]) into the work buffers, and the
/// linearised Reynolds right-hand side of that solve ([`ReynoldsSolver::linearize`]) that
/// [`pressure_response`] applies.
///
/// [`ReynoldsSolver::linearize`]: crate::reynolds::ReynoldsSolver::linearize
pub(crate) fn film_derivatives(
    core: &Core,
    film: &mut FilmWork,
    jw: &mut JacobianWork,
    st: &State,
    u: f64,
) {
    film.coeffs
        .derivatives(&core.surfaces, &film.h, &film.dhdt, &st.eta, &mut jw.dcoef);
    contact_derivative(core, &film.h, &mut jw.dpc);
    film.reynolds.linearize(&film.coeffs, &jw.dcoef, u, &st.p);
}

/// out = S dh: the pressure response to a film change dh on the last factorisation, with the
/// right-hand side linearised by the last [`ReynoldsSolver::linearize`] of the film.
///
/// [`ReynoldsSolver::linearize`]: crate::reynolds::ReynoldsSolver::linearize
pub(crate) fn pressure_response(film: &mut FilmWork, dh: &[f64], out: &mut [f64]) {
    film.reynolds.linearized_rhs(dh, out);
    film.reynolds.solve_perturbation(out);
}

/// out = J dh = S dh + p_c'·dh: the response of the total (fluid + contact) pressure to a film
/// change, `dpc` the contact-pressure derivative ∂p_c/∂h per cell.
pub(crate) fn total_pressure_response(
    film: &mut FilmWork,
    dpc: &[f64],
    dh: &[f64],
    out: &mut [f64],
) {
    pressure_response(film, dh, out);
    for c in 0..out.len() {
        out[c] += dpc[c] * dh[c];
    }
}

/// y = (I − G J) v with J of [`total_pressure_response`] (the linearised load–deformation map;
/// S from the film's last linearisation).
pub(crate) fn coupled_operator(
    film: &mut FilmWork,
    shell: &ElasticShell,
    dpc: &[f64],
    tmp: &mut [f64],
    v: &[f64],
    y: &mut [f64],
) {
    total_pressure_response(film, dpc, v, tmp);
    shell.deflection(tmp, y);
    for c in 0..y.len() {
        y[c] = v[c] - y[c];
    }
}

/// Whether the load–deformation coupling is part of the solve.
fn coupled(core: &Core, solver: &FilmSolver) -> bool {
    core.params.elastic_on && solver.elastic.is_some()
}

/// The coupled first-order response to a direct pressure change `jw.dp0` and a rigid film
/// change `jw.dh_r` (either may be zero) at the last solve, `film_derivatives` done: fills
/// `jw.dh` (total film change) and `jw.dp` (pressure change) and returns the force change
/// (fluid, contact) on the journal.
fn coupled_response(
    core: &Core,
    solver: &mut FilmSolver,
    jw: &mut JacobianWork,
) -> ([f64; 2], [f64; 2]) {
    let n = jw.dh.len();
    if coupled(core, solver) {
        coupled_deflection(solver, jw, SENSITIVITY_RTOL);
        for c in 0..n {
            jw.dh[c] = jw.dh_r[c] + jw.ddelta[c];
        }
    } else {
        jw.dh.copy_from_slice(&jw.dh_r);
    }
    let film = &mut solver.film;
    pressure_response(film, &jw.dh, &mut jw.dp);
    for c in 0..n {
        jw.dp[c] += jw.dp0[c];
    }
    let g = &core.grid;
    let area = g.area();
    let (mut fh, mut fc) = ([0.0; 2], [0.0; 2]);
    for k in 0..g.n_z {
        for i in 0..g.n_theta {
            let c = g.idx(i, k);
            let dpc = jw.dpc[c] * jw.dh[c];
            fh[0] -= jw.dp[c] * g.cos[i] * area;
            fh[1] -= jw.dp[c] * g.sin[i] * area;
            fc[0] -= dpc * g.cos[i] * area;
            fc[1] -= dpc * g.sin[i] * area;
        }
    }
    (fh, fc)
}

/// The deflection change dδ of the coupled first-order response into `jw.ddelta`: (I − G J) dδ
/// = G(dp₀ + J dh_r) for `jw.dp0` and `jw.dh_r` at the last solve (`film_derivatives` done,
/// the load–deformation coupling on), by GMRES to the relative residual `rtol`.
fn coupled_deflection(solver: &mut FilmSolver, jw: &mut JacobianWork, rtol: f64) {
    let film = &mut solver.film;
    let shell = solver.elastic.as_ref().expect("checked by `coupled`");
    // rhs = G(dp₀ + J dh_r)
    pressure_response(film, &jw.dh_r, &mut jw.tmp);
    for c in 0..jw.tmp.len() {
        jw.tmp[c] += jw.dp0[c] + jw.dpc[c] * jw.dh_r[c];
    }
    shell.deflection(&jw.tmp, &mut jw.rhs);
    let JacobianWork {
        dpc,
        rhs,
        ddelta,
        tmp,
        gmres,
        ..
    } = jw;
    gmres.solve(
        |v, y| coupled_operator(film, shell, dpc, tmp, v, y),
        |_| {},
        rhs,
        ddelta,
        rtol,
        KRYLOV_MAX,
    );
}

/// The rigid film change dh_r = −cosθ dx − sinθ dy of a journal move `dpos` [m] (h = C −
/// x cosθ − y sinθ + …), into `out`.
fn rigid_film_change(g: &Grid, dpos: [f64; 2], out: &mut [f64]) {
    for k in 0..g.n_z {
        for i in 0..g.n_theta {
            out[g.idx(i, k)] = -g.cos[i] * dpos[0] - g.sin[i] * dpos[1];
        }
    }
}

/// The squeeze term's right-hand side of a journal velocity change `dvel` [m/s] on the last
/// solve's film, into `out`: ∂h/∂t = −cosθ v_x − sinθ v_y and b = −area φ_c ∂h/∂t.
fn squeeze_seed(core: &Core, film: &FilmWork, dvel: [f64; 2], out: &mut [f64]) {
    let g = &core.grid;
    let area = g.area();
    let phi_c = &film.flow.phi_c;
    for k in 0..g.n_z {
        for i in 0..g.n_theta {
            let c = g.idx(i, k);
            out[c] = area * phi_c[c] * (g.cos[i] * dvel[0] + g.sin[i] * dvel[1]);
        }
    }
}

/// Right-hand sides of the squeeze term of unit velocities (dir 0, 1) and of the Couette term
/// of a unit speed (dir 2) on the last solve's film, into `out`.
fn velocity_seed(core: &Core, film: &FilmWork, dir: usize, out: &mut [f64]) {
    match dir {
        0 => return squeeze_seed(core, film, [1.0, 0.0], out),
        1 => return squeeze_seed(core, film, [0.0, 1.0], out),
        _ => {}
    }
    let g = &core.grid;
    let r_j = core.params.journal_radius();
    let f = &film.coeffs;
    for k in 0..g.n_z {
        for i in 0..g.n_theta {
            let c = g.idx(i, k);
            // b's Couette part −(F_e − F_w) per unit ω (U = ω R_J, central faces).
            let (w, e) = g.west_east(i);
            let (cw, ce) = (g.idx(w, k), g.idx(e, k));
            out[c] = -0.5 * r_j * g.dz * (couette_face(f, c, ce) - couette_face(f, cw, c));
        }
    }
}

/// Relative residual of the deflection change of [`predict_move`]: that of the Newton step of
/// the load–deformation iteration, whose place the prediction takes.
const MOVE_RTOL: f64 = super::coupling::NEWTON_FORCING;

/// The deflection at the journal moved by `dpos` [m] and `dvel` [m/s] from the last coupled
/// solve (whose fields are those of `st`, at speed `omega`; fields and speed unchanged), to
/// first order, added to `st.delta_e`: δ + dδ with (I − G J) dδ = G(J dh_r + dp₀), dh_r the
/// rigid film change of the move and dp₀ the direct pressure response to the change of its
/// squeeze term (the linearisation of the eq. 27 iteration at its converged point, as the
/// stiffness and the damping; back-substitutions on the last factorisation, no new one).
/// Returns false, changing nothing, without the load–deformation coupling. The added change
/// stays in the work buffers for [`unpredict_move`].
///
/// Why: the end-of-step solve at the step's solution starts from the deflection of its second
/// stage, a point apart by the step's correction; started from that deflection the solve's
/// first pass is off by the whole response to that move (its Newton step then leaves an error
/// quadratic in it, which in 40 % of the 72 × 12 start-up's end-of-step solves needed a third
/// pass). The prediction leaves an error quadratic in the move, and replaces that first pass.
pub(crate) fn predict_move(
    core: &Core,
    solver: &mut FilmSolver,
    jw: &mut JacobianWork,
    st: &mut State,
    omega: f64,
    dpos: [f64; 2],
    dvel: [f64; 2],
) -> bool {
    if !coupled(core, solver) {
        return false;
    }
    let u = omega * core.params.journal_radius();
    film_derivatives(core, &mut solver.film, jw, st, u);
    rigid_film_change(&core.grid, dpos, &mut jw.dh_r);
    squeeze_seed(core, &solver.film, dvel, &mut jw.dp0);
    solver.film.reynolds.solve_perturbation(&mut jw.dp0);
    coupled_deflection(solver, jw, MOVE_RTOL);
    for (d, &dd) in st.delta_e.iter_mut().zip(&jw.ddelta) {
        *d += dd;
    }
    true
}

/// Undoes the last [`predict_move`] (to round-off): `st.delta_e` back to the deflection
/// of the last solve.
pub(crate) fn unpredict_move(jw: &JacobianWork, st: &mut State) {
    for (d, &dd) in st.delta_e.iter_mut().zip(&jw.ddelta) {
        *d -= dd;
    }
}

/// Damping matrix D = ∂F_h/∂v [N s/m] and speed sensitivity ∂F_h/∂ω [N s] of the film at its
/// present shape: the pressure responses to the squeeze term of unit velocities and to the
/// Couette term of a unit speed on the last cavitation set (three back-substitutions). Exact
/// for the rigid film (both terms are linear in v and ω); with the elastic shell it leaves out
/// the deflection's response, which [`damping_coupled`] includes.
pub(crate) fn damping(
    core: &Core,
    film: &mut FilmWork,
    jw: &mut JacobianWork,
) -> (Matrix2<f64>, [f64; 2]) {
    let mut d = Matrix2::zeros();
    let mut f_omega = [0.0; 2];
    for dir in 0..3 {
        velocity_seed(core, film, dir, &mut jw.dp0);
        film.reynolds.solve_perturbation(&mut jw.dp0);
        let f = force_of(core, &jw.dp0);
        if dir < 2 {
            d[(0, dir)] = f[0];
            d[(1, dir)] = f[1];
        } else {
            f_omega = f;
        }
    }
    (d, f_omega)
}

/// Damping matrix D = ∂(F_h + F_c)/∂v [N s/m] and speed sensitivity ∂(F_h + F_c)/∂ω [N s]
/// of the converged coupled solve (the last one, whose fields are those of `st`, at speed
/// `omega`): as [`damping`], plus the load–deformation feedback when the elastic model is on
/// (three coupled sensitivities by GMRES). Equal to [`damping`] for the rigid film.
// The stepper uses the film-only `damping`; the tests use this one to measure what that
// leaves out (and as the exact D against central differences).
#[cfg_attr(not(test), allow(dead_code))]
pub(crate) fn damping_coupled(
    core: &Core,
    solver: &mut FilmSolver,
    jw: &mut JacobianWork,
    st: &State,
    omega: f64,
) -> (Matrix2<f64>, [f64; 2]) {
    if !coupled(core, solver) {
        return damping(core, &mut solver.film, jw);
    }
    let u = omega * core.params.journal_radius();
    film_derivatives(core, &mut solver.film, jw, st, u);
    let mut d = Matrix2::zeros();
    let mut f_omega = [0.0; 2];
    for dir in 0..3 {
        velocity_seed(core, &solver.film, dir, &mut jw.dp0);
        solver.film.reynolds.solve_perturbation(&mut jw.dp0);
        jw.dh_r.iter_mut().for_each(|v| *v = 0.0);
        let (fh, fc) = coupled_response(core, solver, jw);
        let f = [fh[0] + fc[0], fh[1] + fc[1]];
        if dir < 2 {
            d[(0, dir)] = f[0];
            d[(1, dir)] = f[1];
        } else {
            f_omega = f;
        }
    }
    (d, f_omega)
}

/// Fluid force of a pressure field −Σ p (cosθ, sinθ) A [N].
fn force_of(core: &Core, p: &[f64]) -> [f64; 2] {
    let g = &core.grid;
    let area = g.area();
    let mut f = [0.0; 2];
    for k in 0..g.n_z {
        for i in 0..g.n_theta {
            let c = g.idx(i, k);
            f[0] -= p[c] * g.cos[i] * area;
            f[1] -= p[c] * g.sin[i] * area;
        }
    }
    f
}

/// Stiffness K = ∂(F_h + F_c)/∂x [N/m] of the last solve (whose fields are those of `st`,
/// at speed `omega`), exact on its final factorisation and cavitation set; with the elastic
/// model the coupled sensitivity (the deflection follows the journal).
pub(crate) fn stiffness_of_last_solve(
    core: &Core,
    solver: &mut FilmSolver,
    jw: &mut JacobianWork,
    st: &State,
    omega: f64,
) -> Matrix2<f64> {
    let u = omega * core.params.journal_radius();
    film_derivatives(core, &mut solver.film, jw, st, u);
    let mut k = Matrix2::zeros();
    for (dir, unit) in [[1.0, 0.0], [0.0, 1.0]].into_iter().enumerate() {
        rigid_film_change(&core.grid, unit, &mut jw.dh_r);
        jw.dp0.iter_mut().for_each(|v| *v = 0.0);
        let (fh, fc) = coupled_response(core, solver, jw);
        k[(0, dir)] = fh[0] + fc[0];
        k[(1, dir)] = fh[1] + fc[1];
    }
    k
}

/// Stiffness K = ∂(F_h + F_c)/∂x [N/m] at (pos, vel, omega) from the state's fields: one
/// coupled solve from copies of the state's warm starts (so that the factorisation is that of
/// this point whatever was solved last, and the state is not disturbed), then
/// [`stiffness_of_last_solve`]. `base` (the forces at this point) is no longer needed by the
/// exact sensitivities and kept for the callers' signature.
#[allow(clippy::too_many_arguments)]
pub(crate) fn stiffness(
    core: &Core,
    solver: &mut FilmSolver,
    jw: &mut JacobianWork,
    st: &mut State,
    pos: [f64; 2],
    vel: [f64; 2],
    omega: f64,
    _base: &FilmForces,
) -> Result<Matrix2<f64>, ModelError> {
    jw.fd_p.clone_from(&st.p);
    jw.fd_delta.clone_from(&st.delta_e);
    std::mem::swap(&mut st.p, &mut jw.fd_p);
    std::mem::swap(&mut st.delta_e, &mut jw.fd_delta);
    let r = solver.evaluate(core, st, pos, vel, omega);
    let k = r.map(|_| stiffness_of_last_solve(core, solver, jw, st, omega));
    std::mem::swap(&mut st.p, &mut jw.fd_p);
    std::mem::swap(&mut st.delta_e, &mut jw.fd_delta);
    k
}

/// Damping matrix and speed sensitivity of the last solve (that of `st.forces`) into the state
/// ([`damping`]: the film at its present shape).
pub(crate) fn store_damping(
    core: &Core,
    film: &mut FilmWork,
    jw: &mut JacobianWork,
    st: &mut State,
) {
    let (d, f_omega) = damping(core, film, jw);
    st.jac_d = [d[(0, 0)], d[(0, 1)], d[(1, 0)], d[(1, 1)]];
    st.f_omega = f_omega;
}

#[cfg(test)]
mod tests {
    //! The exact sensitivities against central differences of the coupled solve itself.
    use super::*;
    use crate::model::Model;
    use crate::params::Params;

    /// 36 × 8 Table 5 bearing, isothermal. The eq. 27 tolerance is tightened to 1e-12 (its lower bound) so that
    /// the differences of the coupled solve are not swamped by its own convergence error.
    pub(crate) fn model(rough: bool, elastic: bool) -> Model {
        model_with(rough, elastic, false)
    }

    /// As [`model`], with the heat model on or off (on, the elastic shell is built for the
    /// thermal growth's transfer even without the load–deformation coupling).
    fn model_with(rough: bool, elastic: bool, thermal: bool) -> Model {
        let mut p = Params::default();
        p.n_theta = 36;
        p.n_z = 8;
        p.roughness_on = rough;
        p.elastic_on = elastic;
        p.thermal_on = thermal;
        p.elastic_tolerance = 1e-12;
        p.max_coupling_iterations = 1000;
        Model::new(p).unwrap()
    }

    /// Total film force F_h + F_c at (pos, vel, omega), warm-started from a copy of `base`.
    fn force(m: &mut Model, base: &State, pos: [f64; 2], vel: [f64; 2], omega: f64) -> [f64; 2] {
        let mut st = base.clone();
        let f =
            m.ws.solver
                .evaluate(&m.core, &mut st, pos, vel, omega)
                .unwrap();
        [f.f_h[0] + f.f_c[0], f.f_h[1] + f.f_c[1]]
    }

    /// The converged state at (pos, vel, omega), its solve the last one of the workspace.
    fn solved(m: &mut Model, pos: [f64; 2], vel: [f64; 2], omega: f64) -> State {
        let mut st = m.state.clone();
        m.ws.solver
            .evaluate(&m.core, &mut st, pos, vel, omega)
            .unwrap();
        let base = st.clone();
        m.ws.solver
            .evaluate(&m.core, &mut st, pos, vel, omega)
            .unwrap();
        assert_eq!(st.p.len(), base.p.len());
        st
    }

    struct Fd {
        k: Matrix2<f64>,
        d: Matrix2<f64>,
        f_omega: [f64; 2],
    }

    /// Central differences of the coupled solve in x, v and ω, steps 1e-6 of C, C ω and ω:
    /// small enough that no cell crosses the cavitation boundary (where F has a kink and the
    /// one-sided derivatives differ), large enough that the solve's own error (round-off,
    /// and the eq. 27 tolerance of 1e-12 with the elastic model) stays ≤ 1e-6 of the result.
    fn finite_differences(
        m: &mut Model,
        base: &State,
        pos: [f64; 2],
        vel: [f64; 2],
        omega: f64,
    ) -> Fd {
        let c = m.core.params.clearance;
        let (dx, dv, dw) = (1e-6 * c, 1e-6 * c * omega.max(1.0), 1e-6 * omega);
        let mut k = Matrix2::zeros();
        let mut d = Matrix2::zeros();
        for j in 0..2 {
            let (mut pp, mut pm) = (pos, pos);
            pp[j] += dx;
            pm[j] -= dx;
            let (fp, fm) = (
                force(m, base, pp, vel, omega),
                force(m, base, pm, vel, omega),
            );
            let (mut vp, mut vm) = (vel, vel);
            vp[j] += dv;
            vm[j] -= dv;
            let (gp, gm) = (
                force(m, base, pos, vp, omega),
                force(m, base, pos, vm, omega),
            );
            for i in 0..2 {
                k[(i, j)] = (fp[i] - fm[i]) / (2.0 * dx);
                d[(i, j)] = (gp[i] - gm[i]) / (2.0 * dv);
            }
        }
        let (fp, fm) = (
            force(m, base, pos, vel, omega + dw),
            force(m, base, pos, vel, omega - dw),
        );
        Fd {
            k,
            d,
            f_omega: [(fp[0] - fm[0]) / (2.0 * dw), (fp[1] - fm[1]) / (2.0 * dw)],
        }
    }

    fn check(rough: bool, elastic: bool, eps: f64, rpm: f64, tol: f64) {
        check_model(model(rough, elastic), elastic, eps, rpm, tol);
    }

    fn check_model(mut m: Model, elastic: bool, eps: f64, rpm: f64, tol: f64) {
        let c = m.core.params.clearance;
        let omega = rpm * std::f64::consts::PI / 30.0;
        // Journal below centre, rotated 20° with the shaft, moving.
        let a = -std::f64::consts::FRAC_PI_2 + 20f64.to_radians();
        let pos = [eps * c * a.cos(), eps * c * a.sin()];
        let vel = [0.3 * c * omega, -0.2 * c * omega];
        let base = solved(&mut m, pos, vel, omega);
        let (f0, b0) = m.reynolds_counts();
        let k = stiffness_of_last_solve(&m.core, &mut m.ws.solver, &mut m.ws.jac, &base, omega);
        let (f1, b1) = m.reynolds_counts();
        // From the final factorisation: back-substitutions only (measured: 2 rigid; 17, with 13
        // Krylov iterations, elastic mixed), no new factorisation.
        assert_eq!(f1 - f0, 0, "the exact stiffness refactorised");
        if !elastic {
            assert_eq!(b1 - b0, 2, "rigid: one back-substitution per direction");
        }
        assert!(
            b1 - b0 <= 2 + KRYLOV_MAX as u64,
            "{} back-substitutions",
            b1 - b0
        );
        let (d, f_omega) = damping_coupled(&m.core, &mut m.ws.solver, &mut m.ws.jac, &base, omega);
        let (d_film, fo_film) = damping(&m.core, &mut m.ws.solver.film, &mut m.ws.jac);
        if !elastic {
            // Rigid, the film damping the stepper stores is the coupled one.
            assert_eq!((d_film, fo_film), (d, f_omega));
        } else {
            eprintln!(
                "film-only D differs by {:.2e}",
                (d_film - d).norm() / d.norm()
            );
        }
        let fd = finite_differences(&mut m, &base, pos, vel, omega);
        let ek = (k - fd.k).norm() / fd.k.norm();
        let ed = (d - fd.d).norm() / fd.d.norm();
        let fo = nalgebra::Vector2::from(f_omega);
        let fo_fd = nalgebra::Vector2::from(fd.f_omega);
        let eo = (fo - fo_fd).norm() / fo_fd.norm();
        eprintln!("rough {} elastic {elastic}: K {ek:.2e}, D {ed:.2e}, dF/dω {eo:.2e}\nK {k} FD {}\nD {d} FD {}", m.core.surfaces.rough(), fd.k, fd.d);
        assert!(
            ek < tol,
            "stiffness: relative error {ek:.3e}\nexact {k}\nFD {}",
            fd.k
        );
        assert!(
            ed < tol,
            "damping: relative error {ed:.3e}\nexact {d}\nFD {}",
            fd.d
        );
        assert!(
            eo < tol,
            "speed sensitivity: relative error {eo:.3e}: {f_omega:?} vs {:?}",
            fd.f_omega
        );
    }

    // Tolerance 1e-5 of the matrix norm: the exact sensitivities are first-order exact on the
    // final cavitation set, with coefficient derivatives by central differences (~1e-9) and the
    // coupled ones solved by GMRES to 1e-6; the central differences above carry ~1e-6.
    // Measured (Krylov 1e-6, eq. 27 1e-12): rigid K 1.7e-10, D 4.1e-11, ∂F/∂ω 7.6e-10;
    // elastic mixed K 2.0e-8, D 4.2e-9, ∂F/∂ω 2.4e-7 (with difference steps of 1e-4 instead, cells crossed
    // the cavitation boundary: rigid D 2.6e-4). Without the load–deformation feedback the
    // film-only D is off by 150 % in the mixed elastic case (measured).

    /// The stored linear map of the Reynolds right-hand side (what every Krylov iteration
    /// applies) equals the direct expression `perturbation_rhs` on a converged mixed-
    /// lubrication solve (contact upwinding, cavitation and both axial ends present), for a
    /// film change that varies in θ and z. Bound 1e-12 of the largest entry: only the order of
    /// the floating-point operations differs.
    #[test]
    fn linearized_reynolds_rhs_equals_the_direct_expression() {
        let mut m = model(true, true);
        let c = m.core.params.clearance;
        let omega = 100.0 * std::f64::consts::PI / 30.0;
        let a = -std::f64::consts::FRAC_PI_2 + 20f64.to_radians();
        let pos = [c * a.cos(), c * a.sin()];
        let st = solved(&mut m, pos, [0.1 * c * omega, 0.0], omega);
        let u = omega * m.core.params.journal_radius();
        let Model { core, ws, .. } = &mut m;
        film_derivatives(core, &mut ws.solver.film, &mut ws.jac, &st, u);
        let g = &core.grid;
        let n = g.len();
        let dh: Vec<f64> = (0..n)
            .map(|c| {
                let (i, k) = (c % g.n_theta, c / g.n_theta);
                (1.0 + 0.3 * k as f64) * (g.cos[i] + 0.5 * (3.0 * g.sin[i]).sin())
            })
            .collect();
        let (mut direct, mut lin) = (vec![0.0; n], vec![0.0; n]);
        let film = &ws.solver.film;
        film.reynolds
            .perturbation_rhs(&film.coeffs, &ws.jac.dcoef, u, &st.p, &dh, &mut direct);
        film.reynolds.linearized_rhs(&dh, &mut lin);
        // Every entry finite and compared on its own (a fold of f64::max would skip a NaN,
        // and an infinite scale would excuse an infinite error).
        assert!(direct.iter().all(|v| v.is_finite()), "direct: not finite");
        let scale = direct.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(scale > 0.0);
        for (c, (a, b)) in direct.iter().zip(&lin).enumerate() {
            assert!(
                (a - b).abs() <= 1e-12 * scale,
                "cell {c}: linearised {b:e} vs direct {a:e} of {scale:e}"
            );
        }
    }

    /// Relative Euclidean distance |a − b| / |b − base|.
    fn rel_to(a: &[f64], b: &[f64], base: &[f64]) -> f64 {
        let num: f64 = a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum();
        let den: f64 = b.iter().zip(base).map(|(x, y)| (x - y).powi(2)).sum();
        (num / den).sqrt()
    }

    /// The deflection predicted for a move of the journal is the coupled solve's own at the
    /// moved point to first order: on the 36 × 8 mixed elastic bearing (ε = 1, 100 rpm, the
    /// journal moving; eq. 27 to 1e-12), for a move of position and velocity of 1e-3 of C and
    /// C ω and of half of that, the prediction's error is a small fraction of the deflection's
    /// change (bound 0.05; a zero or a wrong-signed response gives 1 or more) and falls at
    /// least as the move (bound 0.6 for the halved move: an error of second order halves it
    /// twice, one of first order not at all). Rigid, nothing is predicted and the deflection
    /// is left alone. Measured: see the printed ratios.
    #[test]
    fn the_move_prediction_is_the_deflections_first_order_response() {
        let mut m = model(true, true);
        let c = m.core.params.clearance;
        let omega = 100.0 * std::f64::consts::PI / 30.0;
        let a = -std::f64::consts::FRAC_PI_2 + 20f64.to_radians();
        let pos = [c * a.cos(), c * a.sin()];
        let vel = [0.3 * c * omega, -0.2 * c * omega];
        let base = solved(&mut m, pos, vel, omega);
        let mut errors = [0.0; 2];
        for (e, s) in errors.iter_mut().zip([1e-3, 0.5e-3]) {
            let dpos = [s * c, -0.5 * s * c];
            let dvel = [-s * c * omega, 0.7 * s * c * omega];
            let moved = [pos[0] + dpos[0], pos[1] + dpos[1]];
            let moved_vel = [vel[0] + dvel[0], vel[1] + dvel[1]];
            let mut exact = base.clone();
            let mut st = base.clone();
            // The last solve, from which the prediction is made, is that of `base`.
            let mut again = base.clone();
            m.ws.solver
                .evaluate(&m.core, &mut again, pos, vel, omega)
                .unwrap();
            let Model { core, ws, .. } = &mut m;
            assert!(predict_move(
                core,
                &mut ws.solver,
                &mut ws.jac,
                &mut st,
                omega,
                dpos,
                dvel
            ));
            ws.solver
                .evaluate(core, &mut exact, moved, moved_vel, omega)
                .unwrap();
            *e = rel_to(&st.delta_e, &exact.delta_e, &base.delta_e);
            let mut undone = st.clone();
            unpredict_move(&ws.jac, &mut undone);
            let back = rel_to(&undone.delta_e, &base.delta_e, &st.delta_e);
            assert!(back < 1e-12, "undone to {back:.2e} of the prediction");
        }
        eprintln!(
            "prediction error / deflection change: {:.2e} (move 1e-3), {:.2e} (5e-4)",
            errors[0], errors[1]
        );
        assert!(errors[0] < 0.05, "{errors:?}");
        assert!(errors[1] < 0.6 * errors[0], "{errors:?}");

        let mut rigid = model(true, false);
        let mut st = solved(&mut rigid, pos, vel, omega);
        let before = st.delta_e.clone();
        let Model { core, ws, .. } = &mut rigid;
        let r = predict_move(core, &mut ws.solver, &mut ws.jac, &mut st, omega, pos, vel);
        assert!(!r);
        assert_eq!(st.delta_e, before);
    }

    #[test]
    fn rigid_smooth_sensitivities_equal_finite_differences() {
        check(false, false, 0.7, 1000.0, 1e-5);
    }

    /// With the heat model on and the elastic model off the shell exists (for the thermal
    /// growth) but the film is rigid: the sensitivities are the rigid ones, two
    /// back-substitutions, the film damping the coupled one.
    #[test]
    fn rigid_sensitivities_with_the_heat_model_on_equal_finite_differences() {
        check_model(model_with(false, false, true), false, 0.7, 1000.0, 1e-5);
    }

    #[test]
    fn elastic_mixed_sensitivities_equal_finite_differences() {
        check(true, true, 1.0, 100.0, 1e-5);
    }
}
