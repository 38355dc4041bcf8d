//! The coupled film solve at one journal position, velocity and speed: Reynolds with
//! cavitation and asperity contact, and with the elastic model the load–deformation iteration
//! δ_E = G(p + p_c) to the tolerance of paper eq. 27.
//!
//! The iteration is Newton's method on the residual R(δ) = G(p(δ) + p_c(δ)) − δ: each pass
//! solves the film at the present deflection (one complementarity Reynolds solve, warm-started),
//! then the Newton step (I − G J) Δ = R, J = S + diag(p_c') the film's pressure response to a
//! film change (back-substitutions on the pass's final factorisation, see `jacobians`), by
//! GMRES to a relative residual of [`NEWTON_FORCING`] (an inexact Newton step), matrix-free:
//! one back-substitution and one FFT deflection per Krylov iteration, no new factorisation.
//! Where the cavitation or contact set changes between passes the map is only piecewise smooth;
//! a pass whose residual rises halves the last step (backtracking), and after
//! [`MAX_BACKTRACKS`] halvings in a row the remaining passes fall back to the Anderson-
//! accelerated fixed point (Walker & Ni 2011), which needs no derivatives. The method is an
//! internal switch ([`CouplingMethod`]) so that tests can compare the two.
//!
//! The eq. 27 test ends the iteration on either of two measures: the pressure change between
//! two successive passes (the paper's), or the change the next pass would make, predicted by
//! the Newton step as Σ|J Δ| / Σ|p + p_c| (one more back-substitution), which saves the pass
//! that would only confirm a converged pressure (docs/model.md §6).
#![forbid(unsafe_code)]

use super::error::{failed, Failure, ModelError};
use super::film::FilmWork;
use super::forces::integrate_forces;
use super::jacobians::{contact_derivative, coupled_operator, total_pressure_response};
use super::state::{FilmForces, State};
use super::Core;
use crate::anderson::Anderson;
use crate::elastic::ElasticShell;
use crate::linsolve::Gmres;
use crate::reynolds::FilmCoeffs;

/// Memory and damping of the Anderson-accelerated fallback.
const ANDERSON_DEPTH: usize = 6;
const ANDERSON_BETA: f64 = 0.5;
/// Relative residual of the inexact Newton step's Krylov solve, its restart length and its
/// cap on operator applications per step.
pub(crate) const NEWTON_FORCING: f64 = 1e-4;
const NEWTON_RESTART: usize = 30;
const NEWTON_KRYLOV_MAX: usize = 120;
/// Relative residual at which a pass after the first looks at its Newton step's iterate, and
/// the margin on the pressure change that iterate predicts: measured on the 72 × 12 Table 5
/// start-up, the prediction of the iterate at 0.1 is within 0.84–1.15 of that of the solve
/// to NEWTON_FORCING (2973 passes), so a margin of 1.25 accepts no pass the full solve would
/// go on from.
const PROBE_FORCING: f64 = 0.1;
const PROBE_MARGIN: f64 = 1.25;
/// Largest relative pressure change between passes (the eq. 27 measure) after which the
/// Newton step keeps the coefficient derivatives of an earlier pass.
const LAG_CHANGE: f64 = 1e-2;
/// Step halvings in a row before the iteration falls back to Anderson.
const MAX_BACKTRACKS: u32 = 4;

/// How the load–deformation iteration takes its steps.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum CouplingMethod {
    /// Newton–Krylov with backtracking and the Anderson fallback (the default).
    Newton,
    /// Anderson-accelerated fixed point only (for comparison in tests).
    #[cfg_attr(not(test), allow(dead_code))]
    Anderson,
    /// Textbook Newton–Krylov: derivatives recomputed every pass, without the backtracking and
    /// the fallback (to show in tests what the safeguard does).
    #[cfg_attr(not(test), allow(dead_code))]
    PlainNewton,
}

/// Buffers of the load–deformation iteration.
pub(crate) struct CouplingWork {
    pub method: CouplingMethod,
    anderson: Anderson,
    /// G(p + p_c), the total pressure of this pass and of the last.
    g_delta: Vec<f64>,
    p_tot: Vec<f64>,
    p_tot_prev: Vec<f64>,
    /// Newton: residual, step, deflection before the step, scratch, the coefficient and
    /// contact-pressure derivatives, the Krylov solver.
    resid: Vec<f64>,
    step: Vec<f64>,
    delta_prev: Vec<f64>,
    tmp: Vec<f64>,
    dcoef: FilmCoeffs,
    dpc: Vec<f64>,
    gmres: Gmres,
    /// Whether a pass after the first may end its Newton step's solve early on the pressure
    /// change predicted on the way (see [`PROBE_FORCING`]; off only to show in tests what it
    /// saves).
    pub probe: bool,
    /// Whether the next solve starts from a deflection predicted to first order for its point
    /// (`jacobians::predict_move`): its first pass may then end its Newton step's solve early
    /// as the later ones do. Cleared by every solve.
    pub predicted_start: bool,
    /// Warm starts at entry, restored when a solve fails.
    entry_p: Vec<f64>,
    entry_delta: Vec<f64>,
}

impl CouplingWork {
    pub fn new(n: usize) -> CouplingWork {
        CouplingWork {
            method: CouplingMethod::Newton,
            anderson: Anderson::new(n, ANDERSON_DEPTH, ANDERSON_BETA),
            g_delta: vec![0.0; n],
            p_tot: vec![0.0; n],
            p_tot_prev: vec![0.0; n],
            resid: vec![0.0; n],
            step: vec![0.0; n],
            delta_prev: vec![0.0; n],
            tmp: vec![0.0; n],
            dcoef: FilmCoeffs::new(n),
            dpc: vec![0.0; n],
            gmres: Gmres::new(n, NEWTON_RESTART),
            probe: true,
            predicted_start: false,
            entry_p: vec![0.0; n],
            entry_delta: vec![0.0; n],
        }
    }
}

/// Everything one coupled film solve touches: the film, the coupling buffers and the shell.
pub(crate) struct FilmSolver {
    pub film: FilmWork,
    pub coupling: CouplingWork,
    /// Elastic shell (influence kernel and thermal-growth transfer), when the elastic or the
    /// thermal model is on.
    pub elastic: Option<ElasticShell>,
}

impl FilmSolver {
    /// The coupled film solve at (pos, vel, omega). Updates `st.p` and `st.delta_e` (the warm
    /// starts of the next solve); on failure both are left as they were.
    pub fn evaluate(
        &mut self,
        core: &Core,
        st: &mut State,
        pos: [f64; 2],
        vel: [f64; 2],
        omega: f64,
    ) -> Result<FilmForces, ModelError> {
        let u = omega * core.params.journal_radius();
        let mut delta = std::mem::take(&mut st.delta_e);
        self.coupling.entry_p.clone_from(&st.p);
        self.coupling.entry_delta.clone_from(&delta);
        let r = self.solve(core, st, &mut delta, pos, vel, u);
        self.coupling.predicted_start = false;
        st.delta_e = delta;
        if r.is_err() {
            st.p.clone_from(&self.coupling.entry_p);
            st.delta_e.clone_from(&self.coupling.entry_delta);
        }
        let (lcp, coupling) = r?;
        let mut f = integrate_forces(core, &self.film, st, &st.p, omega);
        f.lcp_iterations = lcp;
        f.coupling_iterations = coupling;
        Ok(f)
    }

    /// The passes of the load–deformation iteration; returns (active-set iterations, passes).
    fn solve(
        &mut self,
        core: &Core,
        st: &mut State,
        delta: &mut [f64],
        pos: [f64; 2],
        vel: [f64; 2],
        u: f64,
    ) -> Result<(u32, u32), ModelError> {
        let elastic = core.params.elastic_on;
        let max_it = if elastic {
            core.params.max_coupling_iterations
        } else {
            1
        };
        let tol = core.params.elastic_tolerance;
        let (film, cw) = (&mut self.film, &mut self.coupling);
        let mut lcp = 0u32;
        cw.anderson.reset();
        let mut newton = cw.method != CouplingMethod::Anderson;
        let safeguard = cw.method == CouplingMethod::Newton;
        let mut r_prev = f64::INFINITY;
        let mut backtracks = 0u32;
        let mut last_change = f64::NAN;
        let mut derivatives_done = false;
        let predicted_start = cw.predicted_start;
        for it in 0..max_it {
            film.fill(core, st, delta, pos, vel)?;
            let stats = film
                .reynolds
                .solve(&film.coeffs, u, &mut st.p, &mut film.rhs)
                .map_err(|e| failed(st.time, Failure::Reynolds(e)))?;
            lcp += stats.iterations as u32;
            if !elastic {
                return Ok((lcp, 1));
            }
            let (mut num, mut den) = (0.0, 0.0);
            for c in 0..cw.p_tot.len() {
                cw.p_tot[c] = st.p[c] + film.pc[c];
                num += (cw.p_tot[c] - cw.p_tot_prev[c]).abs();
                den += cw.p_tot[c].abs();
            }
            let change = if den > 0.0 { num / den } else { 0.0 };
            if it > 0 && change <= tol {
                return Ok((lcp, it as u32 + 1));
            }
            last_change = change;
            std::mem::swap(&mut cw.p_tot, &mut cw.p_tot_prev);
            let shell = self
                .elastic
                .as_ref()
                .expect("elastic model built when model.elastic is on");
            shell.deflection(&cw.p_tot_prev, &mut cw.g_delta);
            if !newton {
                cw.anderson.update(delta, &cw.g_delta);
                continue;
            }
            let r_norm = newton_residual(&cw.g_delta, delta, &mut cw.resid);
            if safeguard && r_norm >= r_prev && it > 0 {
                // The last step made things worse: halve it (δ = δ_prev + ½Δ) and re-solve.
                backtracks += 1;
                if falls_back(backtracks) {
                    newton = false;
                    cw.anderson.update(delta, &cw.g_delta);
                    continue;
                }
                for c in 0..delta.len() {
                    cw.step[c] *= 0.5;
                    delta[c] = cw.delta_prev[c] + cw.step[c];
                }
                continue;
            }
            backtracks = 0;
            r_prev = r_norm;
            // Newton step on the pass's final factorisation. The derivatives of the film
            // coefficients and of the contact pressure with respect to h (two roughness
            // evaluations per cell) are kept from the last pass that computed them while the
            // pressure changed by at most LAG_CHANGE since the previous pass: they then change
            // by O(Δh), so the step stays second-order accurate (the residual is exact); after
            // a larger change (a long move, the contact set changing) they are recomputed.
            if !derivatives_done || change > LAG_CHANGE || !safeguard {
                film.coeffs.derivatives(
                    &core.surfaces,
                    &film.h,
                    &film.dhdt,
                    &st.eta,
                    &mut cw.dcoef,
                );
                contact_derivative(core, &film.h, &mut cw.dpc);
                derivatives_done = true;
            }
            film.reynolds.linearize(&film.coeffs, &cw.dcoef, u, &st.p);
            let probe_on = cw.probe;
            let CouplingWork {
                dpc,
                tmp,
                gmres,
                resid,
                step,
                ..
            } = cw;
            // An inexact Newton step: whether or not GMRES met its forcing term, the outer
            // iteration judges the step (eq. 27, the residual safeguard). After the first pass
            // the solve looks at its iterate once on the way (at PROBE_FORCING): if the
            // pressure change that iterate predicts is within the eq. 27 tolerance with the
            // margin PROBE_MARGIN, this pass is the converged one and the rest of the solve,
            // which would only sharpen a step that is not taken, is saved.
            let probe_rtol = if safeguard && (it > 0 || predicted_start) && probe_on {
                PROBE_FORCING
            } else {
                0.0
            };
            let mut ctx = (&mut *film, &mut *tmp);
            let info = gmres.solve_probed(
                &mut ctx,
                |(film, tmp), v, y| coupled_operator(film, shell, dpc, tmp, v, y),
                |(film, tmp), x| predicted_change(film, dpc, x, tmp) * PROBE_MARGIN <= tol * den,
                probe_rtol,
                resid,
                step,
                NEWTON_FORCING,
                NEWTON_KRYLOV_MAX,
            );
            if info.probe_accepted {
                return Ok((lcp, it as u32 + 1));
            }
            if safeguard {
                // The pressure change the next pass would make, to first order: J Δ (one more
                // back-substitution). Within the eq. 27 tolerance, this pass's pressure is
                // already the converged one to that tolerance, and the pass that would only
                // confirm it is saved. The deflection stays the one this pressure was solved
                // with, so that film, pressure and forces are those of one solve.
                if predicted_change(film, dpc, step, tmp) <= tol * den {
                    return Ok((lcp, it as u32 + 1));
                }
            }
            cw.delta_prev.copy_from_slice(delta);
            for c in 0..delta.len() {
                delta[c] += cw.step[c];
            }
        }
        Err(failed(
            st.time,
            Failure::Coupling {
                iterations: max_it as u32,
                change: last_change,
                tolerance: tol,
            },
        ))
    }
}

/// Whether the `backtracks`-th pass in a row whose residual rose falls back to the Anderson
/// fixed point instead of halving the step once more: after [`MAX_BACKTRACKS`] halvings.
fn falls_back(backtracks: u32) -> bool {
    backtracks > MAX_BACKTRACKS
}

/// The load–deformation residual R = G(p + p_c) − δ into `resid`, and its Euclidean norm
/// (the backtracking safeguard's measure).
fn newton_residual(g_delta: &[f64], delta: &[f64], resid: &mut [f64]) -> f64 {
    let mut sum = 0.0;
    for ((r, g), d) in resid.iter_mut().zip(g_delta).zip(delta) {
        *r = g - d;
        sum += *r * *r;
    }
    sum.sqrt()
}

/// Σ|J Δ|: the total pressure change, summed over the cells, that the deflection step `step`
/// makes to first order (one back-substitution; `tmp` receives J Δ). Compared with
/// eq. 27's tolerance times Σ|p + p_c| by the early look and by the safeguard.
fn predicted_change(film: &mut FilmWork, dpc: &[f64], step: &[f64], tmp: &mut [f64]) -> f64 {
    total_pressure_response(film, dpc, step, tmp);
    tmp.iter().map(|v| v.abs()).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Model;
    use crate::params::Params;

    /// The isothermal mixed-EHL model (rough, elastic) on 36 × 8, its clearance [m], 100 rpm
    /// [rad/s] and the angle [rad] 20° past the bottom in the direction of rotation.
    fn mixed_36x8() -> (Model, f64, f64, f64) {
        let mut p = Params::default();
        p.n_theta = 36;
        p.n_z = 8;
        p.thermal_on = false;
        let m = Model::new(p).unwrap();
        let c = m.core.params.clearance;
        let omega = 100.0 * std::f64::consts::PI / 30.0;
        let a = -std::f64::consts::FRAC_PI_2 + 20f64.to_radians();
        (m, c, omega, a)
    }

    /// Passes and forces of one coupled solve at a point 0.2 % of the clearance away from a
    /// converged one (a time step's move), in mixed lubrication: rough, elastic, 36 × 8,
    /// ε = 1.0 at 100 rpm (asperity contact at the minimum film), default eq. 27 tolerance.
    fn passes(method: CouplingMethod) -> (u32, [f64; 2]) {
        let (mut m, c, omega, a) = mixed_36x8();
        let pos0 = [c * a.cos(), c * a.sin()];
        let mut st = m.state.clone();
        m.ws.solver
            .evaluate(&m.core, &mut st, pos0, [0.0; 2], omega)
            .unwrap();
        m.ws.solver.coupling.method = method;
        let pos1 = [pos0[0] + 2e-3 * c, pos0[1] - 2e-3 * c];
        let f =
            m.ws.solver
                .evaluate(&m.core, &mut st, pos1, [0.0; 2], omega)
                .unwrap();
        (
            f.coupling_iterations,
            [f.f_h[0] + f.f_c[0], f.f_h[1] + f.f_c[1]],
        )
    }

    /// The fallback engages on the fifth rising residual in a row, after four halvings (the
    /// fallback test below needs it engaged, but cannot tell after which halving).
    #[test]
    fn the_fallback_follows_the_fourth_halving() {
        assert_eq!(MAX_BACKTRACKS, 4);
        assert!(!falls_back(1));
        assert!(!falls_back(4));
        assert!(falls_back(5));
    }

    /// The residual and its norm: R = G(p + p_c) − δ, ‖R‖₂ (a 3-4-5 triangle and a zero).
    #[test]
    fn the_newton_residual_is_the_deflection_mismatch_and_its_norm() {
        let mut r = [f64::NAN; 3];
        let n = newton_residual(&[3.0, 1.0, 2.0], &[0.0, 5.0, 2.0], &mut r);
        assert_eq!(r, [3.0, -4.0, 0.0]);
        assert_eq!(n, 5.0);
    }

    /// A film without pressure (the journal centred, at rest, no supply pressure, no
    /// asperity contact at h = C) needs no deflection. Newton is done after one pass (its
    /// predicted change, 0, is within the tolerance times Σ|p| = 0); the Anderson fixed point,
    /// which only compares passes, after two, the second finding no change (0 of 0 taken as
    /// no change, not as 0/0).
    #[test]
    fn a_film_without_pressure_converges_without_deflection() {
        for (method, passes) in [(CouplingMethod::Newton, 1), (CouplingMethod::Anderson, 2)] {
            let (mut m, _, _, _) = mixed_36x8();
            m.ws.solver.coupling.method = method;
            let mut st = m.state.clone();
            let f =
                m.ws.solver
                    .evaluate(&m.core, &mut st, [0.0; 2], [0.0; 2], 0.0)
                    .unwrap_or_else(|e| panic!("{method:?}: {e}"));
            assert_eq!(f.coupling_iterations, passes, "{method:?}");
            assert_eq!((f.f_h, f.f_c), ([0.0; 2], [0.0; 2]), "{method:?}");
            assert!(st.p.iter().all(|&p| p == 0.0), "{method:?}");
            assert!(st.delta_e.iter().all(|&d| d == 0.0), "{method:?}");
        }
    }

    #[test]
    fn newton_cuts_the_coupling_passes() {
        let (n_newton, f_newton) = passes(CouplingMethod::Newton);
        let (n_anderson, f_anderson) = passes(CouplingMethod::Anderson);
        let w = f_anderson[0].hypot(f_anderson[1]);
        let df = (f_newton[0] - f_anderson[0]).hypot(f_newton[1] - f_anderson[1]) / w;
        eprintln!("passes: Newton {n_newton}, Anderson {n_anderson}; force difference {df:.2e}");
        assert!(
            2 * n_newton <= n_anderson,
            "Newton {n_newton} passes vs Anderson {n_anderson}"
        );
        assert!(
            df < 1e-5,
            "the two converged results differ by {df:.2e} of the force"
        );
    }

    /// A second coupled solve at the point of a converged one (same position, velocity and
    /// speed, warm-started from its pressure and deflection) is done in one pass: the Newton
    /// step's predicted pressure change is within the eq. 27 tolerance, so the pass that would
    /// only confirm it is not made (without that test: two passes). The one pass re-solves the
    /// film at the same deflection from the same pressure, so the forces are those of the
    /// first solve to round-off (bound 1e-12 of the film force; measured 0).
    #[test]
    fn a_converged_point_is_confirmed_without_a_second_pass() {
        let (mut m, c, omega, a) = mixed_36x8();
        let pos = [0.9 * c * a.cos(), 0.9 * c * a.sin()];
        let mut st = m.state.clone();
        let f0 =
            m.ws.solver
                .evaluate(&m.core, &mut st, pos, [0.0; 2], omega)
                .unwrap();
        assert!(f0.coupling_iterations >= 2, "{}", f0.coupling_iterations);
        let f1 =
            m.ws.solver
                .evaluate(&m.core, &mut st, pos, [0.0; 2], omega)
                .unwrap();
        assert_eq!(f1.coupling_iterations, 1);
        let w = f0.f_h[0].hypot(f0.f_h[1]);
        let df = (f1.f_h[0] - f0.f_h[0]).hypot(f1.f_h[1] - f0.f_h[1]) / w;
        assert!(df <= 1e-12, "forces differ by {df:e} of the film force");
    }

    /// One coupled solve of the full model (defaults) on an 8 × 2 grid from its initial
    /// equilibrium (asperity contact at rest), the shaft put at 5 rad/s and the journal moving
    /// into the bore at 0.1 mm/s (the squeeze of the first steps of a start-up): the cavitation
    /// and contact sets jump between passes and plain Newton cycles without converging (probed
    /// at 2–80 rad/s and ±0.1, 1 mm/s: the only such case there); with the backtracking and
    /// the Anderson fallback the same solve converges (measured: 22 passes).
    fn squeezed_start(method: CouplingMethod) -> Result<FilmForces, ModelError> {
        solve_from_rest((8, 2), method, -1e-4, 5.0, true)
    }

    /// One coupled solve of the full model (one shell, film and journal layer) on the grid
    /// `nt_nz` from its initial equilibrium (asperity contact at rest), the shaft put at
    /// `omega` [rad/s] and the journal moving at `v_y` [m/s]; `band`: whether the Reynolds
    /// matrices with a cut column are factorised in band form (the default) or all by the
    /// sparse Cholesky.
    fn solve_from_rest(
        nt_nz: (usize, usize),
        method: CouplingMethod,
        v_y: f64,
        omega: f64,
        band: bool,
    ) -> Result<FilmForces, ModelError> {
        let mut p = Params::default();
        (p.n_theta, p.n_z) = nt_nz;
        p.n_r_shell = 1;
        p.n_film = 1;
        p.n_r_journal = 1;
        let mut m = Model::new(p).unwrap();
        m.initialize(0.0, 1000.0).unwrap();
        m.ws.solver.coupling.method = method;
        m.ws.solver.film.reynolds.use_band = band;
        let mut st = m.state.clone();
        let pos = st.pos;
        m.ws.solver
            .evaluate(&m.core, &mut st, pos, [0.0, v_y], omega)
    }

    /// The Anderson fallback after MAX_BACKTRACKS halvings in a row: the full model on 16 × 4
    /// from its initial equilibrium (asperity contact at rest), the shaft put at 20 rad/s and
    /// the journal moving into the bore at 0.1 mm/s. Newton's steps keep failing the residual
    /// test here; with the fallback the solve converges, with halving alone (the fallback
    /// switched off) the deflection runs away and the film thickness becomes non-finite. Found
    /// in a scan of 4 grids × 6 speeds × 4 velocities, where the fallback engaged in 22 cases:
    /// it is needed in this one, slower than halving alone in most (e.g. 146 against 26 passes
    /// on 8 × 2 at 2 rad/s, −0.1 mm/s), and in two cases on 24 × 4 at 80 rad/s it fails where
    /// halving alone converges (README "Robustness").
    ///
    /// Whether the fallback's 80–160 passes here converge within the 200 allowed depends on
    /// round-off, so one solve cannot show it: a change of summation order anywhere (the
    /// deflection's, the contact table's) flips single cases. The test therefore solves the
    /// case twelve times, at the speed perturbed by 0, 1e-13, ±1e-12, 2e-12 and 3e-12 of
    /// itself, with both factorisations of the Reynolds matrix (band form and sparse
    /// Cholesky, which differ by round-off), and requires at least 8 to converge. Measured: 10
    /// of the 12 (82–161 passes); with halving alone (MAX_BACKTRACKS unbounded, a throw-away
    /// build) none, every one ending on a non-finite film thickness.
    #[test]
    fn the_anderson_fallback_rescues_a_solve_that_halving_does_not() {
        let mut converged = Vec::new();
        for band in [true, false] {
            for eps in [0.0, 1e-13, 1e-12, -1e-12, 2e-12, 3e-12] {
                let omega = 20.0 * (1.0 + eps);
                if let Ok(f) = solve_from_rest((16, 4), CouplingMethod::Newton, -1e-4, omega, band)
                {
                    converged.push(f.coupling_iterations);
                }
            }
        }
        eprintln!("converged: {} of 12, passes {converged:?}", converged.len());
        assert!(converged.len() >= 8, "{converged:?}");
        // Converged by the fallback, not by Newton's steps (which take a few passes).
        assert!(converged.iter().all(|&n| n > 30), "{converged:?}");
    }

    #[test]
    fn newton_safeguard_converges_where_plain_newton_does_not() {
        squeezed_start(CouplingMethod::Newton).expect("safeguarded Newton");
        let plain = squeezed_start(CouplingMethod::PlainNewton);
        assert!(
            matches!(
                plain,
                Err(ModelError::NoConvergence {
                    failure: Failure::Coupling { .. },
                    ..
                })
            ),
            "plain Newton: {plain:?} (it must fail in the coupling, or the case no longer tests \
             the safeguard)"
        );
    }

    /// The look at the Newton step's iterate ([`PROBE_FORCING`]) on the first 5 ms of the
    /// Table 5 start-up, full model on 36 × 8 (1 ms communication steps): it must save
    /// back-substitutions (measured: 2122 with it, 2533 without, the Krylov iterations of
    /// the passes it ends early) and change nothing else — its margin is meant to accept only
    /// passes that the full solve accepts too, and then the pass returns the same pressure and
    /// deflection, so states and outputs are bit-identical.
    #[test]
    fn the_probe_saves_back_substitutions_and_nothing_else_changes() {
        let run = |probe: bool| {
            let p = Params {
                n_theta: 36,
                n_z: 8,
                ..Params::default()
            };
            let mut m = Model::new(p).unwrap();
            m.ws.solver.coupling.probe = probe;
            m.initialize(0.0, 1000.0).unwrap();
            let speed = crate::driver::History::ramp(1000.0 * std::f64::consts::PI / 30.0, 0.1);
            let load = crate::driver::History::constant(1000.0);
            crate::driver::run(&mut m, &speed, &load, 5e-3, 1e-3, |_| {}).unwrap();
            (*m.total_stats(), m.state.pos, m.state.vel, *m.outputs())
        };
        let (with, pos_w, vel_w, out_w) = run(true);
        let (without, pos_wo, vel_wo, out_wo) = run(false);
        eprintln!(
            "back-substitutions: {} with the probe, {} without",
            with.back_substitutions, without.back_substitutions
        );
        assert!(
            10 * with.back_substitutions <= 9 * without.back_substitutions,
            "{with:?} vs {without:?}"
        );
        let mut same = without;
        same.back_substitutions = with.back_substitutions;
        assert_eq!(with, same);
        assert_eq!((pos_w, vel_w, out_w), (pos_wo, vel_wo, out_wo));
    }
}
