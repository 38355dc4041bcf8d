//! Time stepping: the communication step, sub-stepped by the journal's integrator and, with the
//! heat model, by the thermal step.
//!
//! Two schemes (docs/model.md §10):
//! - **Error-controlled, multi-rate** (`solver.integrator` 3, the default, or 2): the journal
//!   is advanced by ROS34PW2 ([`crate::dynamics::Ros34pw2`], ROS2 on steps above
//!   [`ROS34PW2_MAX_STEP`]) or by ROS2 ([`crate::dynamics::Ros2`]) with its step chosen from
//!   the embedded error estimate and `solver.rtol`/`solver.atol`/`solver.atol_velocity`; the heat model takes its
//!   own, usually longer, steps chosen from its own error estimate and `solver.thermal_atol`
//!   ([`super::thermal_link::heat_update`]). The journal's steps end on the heat model's step
//!   ends (synchronisation points), and both end on the communication point; a heat step short
//!   of the communication point ends early, on the journal step after which the next one
//!   would cross its proposed end, rather than cut that journal step ([`landing`]). A journal step
//!   whose error estimate exceeds 1 is rejected and retried smaller, down to
//!   `solver.min_internal_step`, where it is taken (counted as forced: the tolerance cannot be
//!   met at that resolution, typically in the squeeze-film layer right after an input jump);
//!   one whose solve fails is retried at a quarter of the step; a rejected step whose second
//!   stage met a damping more than [`KINK_RATIO`] times its start's (the squeeze film's kink: a
//!   cell cavitated at the start turned pressurised) is retried with that damping in its
//!   iteration matrix (see [`journal_until`]); a rejected heat step redoes its
//!   interval (journal steps included) with a smaller one. The communication step fails
//!   (Discard) only when a solve still fails below the minimum step.
//! - **Fixed steps** (`solver.integrator` 0 = RK4, 1 = linearly implicit Euler): the internal
//!   step `solver.internal_step` (quartered on a failure, doubled back after a success) and the
//!   thermal step `solver.thermal_step`, as before error control existed.
//!
//! Step-size rule of the error-controlled journal steps: h_new = h·min(4, max(0.2,
//! 0.9·err^(−1/(q + 1)))) with q the order of the embedded solution (ROS2: 1, local error
//! ∝ h²; ROS34PW2: 2, [`step_factor`]), no
//! growth in the step after a rejection, at most `solver.max_internal_step` and at least
//! `solver.min_internal_step` (a forced step's estimate does not shrink the next); a journal
//! step cut short by a synchronisation point keeps its proposal (or more, if its own estimate
//! allows), a
//! heat step cut short by the communication point keeps its proposal or less (the small error
//! of a short heat step says little about a longer one). The heat model's step follows the
//! same rule with its own estimate. In steady conditions the estimates vanish and the steps grow geometrically
//! up to `solver.max_internal_step`, so a long communication step costs what the physics needs.
//!
//! Work saved per step (docs/model.md §10): the lagged stiffness is refreshed from the
//! accepted step end's own solve (no extra coupled solve), the first evaluated stage's load–
//! deformation iteration starts from a deflection extrapolated in time from the last two step
//! starts (ROS34PW2's later stages from the stage before), and the step end's from the last
//! stage's deflection (at t + h) moved to first order by the step's correction
//! ([`predict_move`]).
//!
//! Between heat steps each journal stage sees the heat model's fields (viscosity, thermal
//! growth) extrapolated to its time along the last heat step's rates ([`State::advance_fields`],
//! docs/model.md §7), so that a heat step's end does not jump the journal's equilibrium, and
//! the stages' ∂f/∂t carries the film force's rate from that extrapolation
//! ([`field_force_rate`], taken when a heat step is accepted), so that the embedded estimate
//! follows the drift instead of holding the journal's steps far below the heat steps.
//!
//! The controllers' state (proposed steps, the last heat step and rate, the fields' rates, the
//! stiffness and its age, the predictor's last start deflection and step) lives in [`State`],
//! so a restored state replays bit-identically.
#![forbid(unsafe_code)]

use super::checks::{check_capacity, check_finite, check_load, check_speed};
use super::error::{failed, invalid, Failure, ModelError};
use super::forces::total_force;
use super::jacobians::{
    damping, predict_move, stiffness, stiffness_of_last_solve, store_damping, unpredict_move,
};
use super::state::{FilmForces, State, StepInputs, JACOBIAN_REFRESH};
use super::stats::StepStats;
use super::thermal_link::{commit_heat, heat_update, thermal_update};
use super::{Core, Model, Workspace};
use crate::dynamics::{error_norm, linearly_implicit_step, rk4_step, Method, Rosenbrock, Y};
use crate::params::Integrator;
use nalgebra::Matrix2;

/// The states a communication step works on: the trial advanced sub-step by sub-step, the
/// backup a failed or rejected journal step returns to, and the synchronisation point (start of
/// the current heat step) a rejected heat step returns to.
pub(crate) struct StepWork {
    pub trial: State,
    pub backup: State,
    pub sync: State,
}

/// Largest growth and smallest shrink factor of a step, and the safety factor of the rule.
const GROW_MAX: f64 = 4.0;
const SHRINK_MIN: f64 = 0.2;
const SAFETY: f64 = 0.9;

/// The order of the heat step's solution (backward Euler, its error estimated from the change
/// of the rate since the last step, [`super::thermal_link::heat_update`]: local error ∝ h²),
/// for [`step_factor`].
const HEAT_ESTIMATE_ORDER: u32 = 1;

/// A rejected step whose last stage's damping exceeds its start's by more than this factor
/// crossed the squeeze film's kink (a smooth change over one step moves the damping by
/// percents, a cell turning from cavitated to pressurised by orders of magnitude).
const KINK_RATIO: f64 = 10.0;

/// The least fraction of its proposal a heat step keeps when it ends early, on the end of the
/// journal step after which the next one would cross the heat step's proposed end (see
/// [`landing`]): the heat step is then shorter than its proposal by less than one journal step
/// and the journal's step is not cut. Above it, the journal's step is cut onto the proposed end
/// instead (so that heat steps not much longer than a journal step are not halved).
const EARLY_SYNC_KEEP: f64 = 0.75;

/// How a journal step proposed from the present time meets its target.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Landing {
    /// The proposal ends before the target; another step follows.
    Through,
    /// The step ends on the target (cut onto it, or stretched onto it rather than leave a
    /// sliver of less than 1 % of the proposal).
    Exact,
    /// The step keeps its proposal and ends the journal's run short of the target: the target
    /// is a heat synchronisation point that may come early, the next step would cross it, and
    /// the step ends at or after `early_from`.
    Early,
}

/// The [`Landing`] of a journal step of `proposed` [s] from `t` towards `t_target`;
/// `early_from` is the earliest time at which the run may end short of the target (`None`:
/// the target is a communication point, or the heat step is fixed, and is met exactly).
fn landing(t: f64, proposed: f64, t_target: f64, early_from: Option<f64>) -> Landing {
    let remaining = t_target - t;
    if proposed >= 0.99 * remaining {
        Landing::Exact
    } else if 2.0 * proposed > remaining && early_from.is_some_and(|e| t + proposed >= e) {
        Landing::Early
    } else {
        Landing::Through
    }
}

/// The heat step taken from `t0` to `t` towards its target `t_target` = t0 + h: h when it
/// reached the target (h itself, not the difference of the times, which can differ from it by
/// round-off), t − t0 when it ended early ([`Landing::Early`]).
fn heat_step_taken(t0: f64, t: f64, t_target: f64, h: f64) -> f64 {
    if t < t_target {
        t - t0
    } else {
        h
    }
}

/// The step-size factor for a scaled error estimate of `order` (local error ∝ h^(order + 1)):
/// 0.9·err^(−1/(order + 1)) within [0.2, 4]. Order 1: ROS2's estimate and the heat step's;
/// order 2: ROS34PW2's.
fn step_factor(err: f64, order: u32) -> f64 {
    let exponent = -1.0 / f64::from(order + 1);
    (SAFETY * err.max(1e-12).powf(exponent)).clamp(SHRINK_MIN, GROW_MAX)
}

/// Shaft speed at time t of the communication step that started at t_comm.
fn speed_at(inputs: &StepInputs, t_comm: f64, t: f64) -> f64 {
    (inputs.speed + inputs.speed_rate * (t - t_comm)).max(0.0)
}

/// Film forces at the start of an internal step: those of the end of the last step (kept in the
/// state) when they were solved at this speed, else a fresh solve (the speed jumped between
/// communication steps, or the forces were never solved: no coupling pass).
/// Returns the forces and whether they were reused.
fn start_forces(
    core: &Core,
    ws: &mut Workspace,
    st: &mut State,
    omega0: f64,
    stats: &mut StepStats,
) -> Result<(FilmForces, bool), ModelError> {
    if st.forces.omega == omega0 && st.forces.coupling_iterations > 0 {
        Ok((st.forces, true))
    } else {
        let f = ws.solver.evaluate(core, st, st.pos, st.vel, omega0)?;
        stats.coupling_passes += u64::from(f.coupling_iterations);
        Ok((f, false))
    }
}

/// D and ∂F/∂ω of `f0`'s solve: kept in the state with the cached forces (`reused`; so a
/// restored state steps bit-identically), computed afresh otherwise; and the lagged stiffness,
/// refreshed every [`JACOBIAN_REFRESH`] steps.
fn jacobians(
    core: &Core,
    ws: &mut Workspace,
    st: &mut State,
    (f0, reused): (&FilmForces, bool),
    omega0: f64,
    stats: &mut StepStats,
) -> Result<(Matrix2<f64>, Matrix2<f64>, [f64; 2]), ModelError> {
    let (d, f_omega) = if reused {
        (
            Matrix2::new(st.jac_d[0], st.jac_d[1], st.jac_d[2], st.jac_d[3]),
            st.f_omega,
        )
    } else {
        damping(core, &mut ws.solver.film, &mut ws.jac)
    };
    if st.jac_age >= JACOBIAN_REFRESH {
        let k = stiffness(
            core,
            &mut ws.solver,
            &mut ws.jac,
            st,
            st.pos,
            st.vel,
            omega0,
            f0,
        )?;
        st.jac_k = [k[(0, 0)], k[(0, 1)], k[(1, 0)], k[(1, 1)]];
        st.jac_age = 0;
        stats.stiffness_updates += 1;
    }
    st.jac_age += 1;
    let k = Matrix2::new(st.jac_k[0], st.jac_k[1], st.jac_k[2], st.jac_k[3]);
    Ok((k, d, f_omega))
}

/// The journal state must stay finite and inside 1.5 clearances.
fn check_journal(core: &Core, y: &Y, t: f64) -> Result<(), ModelError> {
    if y.iter().any(|v| !v.is_finite()) {
        return Err(failed(t, Failure::StateNotFinite));
    }
    let c = core.params.clearance;
    let e = (y[0] * y[0] + y[1] * y[1]).sqrt();
    if e > 1.5 * c {
        return Err(failed(t, Failure::Eccentricity { ratio: e / c }));
    }
    Ok(())
}

/// y' = f(t, y) of the journal from film forces.
fn rhs(core: &Core, y: &Y, f: &FilmForces, load: f64) -> Y {
    let m = core.params.journal_mass;
    let tf = total_force(core, f, load);
    [y[2], y[3], tf[0] / m, tf[1] / m]
}

/// The fixed-step scheme's sub-step after an accepted one: a step cut by failures doubles back
/// towards the internal step `h_internal`, never beyond it.
fn regrown_step(h: f64, h_internal: f64) -> f64 {
    if h < h_internal {
        (h * 2.0).min(h_internal)
    } else {
        h
    }
}

/// One fixed internal step of length dt from st (in place): journal motion, then heat.
fn advance_fixed(
    core: &Core,
    ws: &mut Workspace,
    st: &mut State,
    dt: f64,
    inputs: &StepInputs,
    t_comm: f64,
    last: bool,
    stats: &mut StepStats,
) -> Result<(), ModelError> {
    let m = core.params.journal_mass;
    let load = inputs.load;
    let t0 = st.time;
    let omega0 = speed_at(inputs, t_comm, t0);
    let (f0, reused) = start_forces(core, ws, st, omega0, stats)?;
    let y0: Y = [st.pos[0], st.pos[1], st.vel[0], st.vel[1]];
    let y1 = match core.params.integrator {
        Integrator::Rk4 => {
            let mut rhs_at = |t: f64, y: &Y| -> Result<Y, ModelError> {
                let f = if t == t0 && *y == y0 {
                    f0
                } else {
                    let f = ws.solver.evaluate(
                        core,
                        st,
                        [y[0], y[1]],
                        [y[2], y[3]],
                        speed_at(inputs, t_comm, t),
                    )?;
                    stats.coupling_passes += u64::from(f.coupling_iterations);
                    f
                };
                Ok(rhs(core, y, &f, load))
            };
            rk4_step(&mut rhs_at, t0, &y0, dt)?
        }
        _ => {
            let (k, d, f_omega) = jacobians(core, ws, st, (&f0, reused), omega0, stats)?;
            let fy = rhs(core, &y0, &f0, load);
            // ∂f/∂t at fixed y: the film force follows the speed ramp (none once ω is clamped at 0).
            let rate = if speed_at(inputs, t_comm, t0 + dt) > 0.0 {
                inputs.speed_rate
            } else {
                0.0
            };
            let ft: Y = [0.0, 0.0, f_omega[0] * rate / m, f_omega[1] * rate / m];
            linearly_implicit_step(&y0, &fy, &ft, &k, &d, m, dt)
                .ok_or_else(|| failed(t0, Failure::SingularIterationMatrix))?
        }
    };
    check_journal(core, &y1, t0)?;
    st.pos = [y1[0], y1[1]];
    st.vel = [y1[2], y1[3]];
    st.time = t0 + dt;
    let omega1 = speed_at(inputs, t_comm, st.time);
    st.forces = ws.solver.evaluate(core, st, st.pos, st.vel, omega1)?;
    stats.coupling_passes += u64::from(st.forces.coupling_iterations);
    if let Some(link) = ws.thermal.as_mut() {
        st.thermal_pending += dt;
        if last || st.thermal_pending >= core.params.thermal_step * (1.0 - 1e-9) {
            thermal_update(core, link, &mut ws.solver, st, omega1, stats)?;
        }
    }
    if core.params.integrator == Integrator::LinearlyImplicit {
        store_damping(core, &mut ws.solver.film, &mut ws.jac, st);
    }
    st.outputs = ws.outputs(core, st);
    Ok(())
}

/// One step of the journal's W-method ([`crate::dynamics::Rosenbrock`], `method`) of length h
/// from st: on success the journal position and velocity of st are the step's result (time,
/// forces and outputs not yet updated) and the scaled error estimate is returned with the
/// damping of the iteration matrix (that of the start's film, or `w_damping` where given: see
/// [`journal_until`]) and the step's correction, its solution minus its last stage's point;
/// the film of the workspace is that of the last stage (time t + h, both methods).
#[allow(clippy::too_many_arguments)]
fn rosenbrock_attempt(
    core: &Core,
    ws: &mut Workspace,
    st: &mut State,
    method: Method,
    h: f64,
    inputs: &StepInputs,
    t_comm: f64,
    w_damping: Option<&Matrix2<f64>>,
    stats: &mut StepStats,
) -> Result<(f64, Matrix2<f64>, Y), ModelError> {
    let p = &core.params;
    let m = p.journal_mass;
    let t0 = st.time;
    let omega0 = speed_at(inputs, t_comm, t0);
    let omega1 = speed_at(inputs, t_comm, t0 + h);
    st.advance_fields(t0);
    let (f0, reused) = start_forces(core, ws, st, omega0, stats)?;
    let (k, d, f_omega) = jacobians(core, ws, st, (&f0, reused), omega0, stats)?;
    let d = w_damping.copied().unwrap_or(d);
    let y0: Y = [st.pos[0], st.pos[1], st.vel[0], st.vel[1]];
    let rate = if omega1 > 0.0 { inputs.speed_rate } else { 0.0 };
    // ∂f/∂t at fixed y: the speed ramp's and the extrapolated fields' change of the film force.
    let ft: Y = [
        0.0,
        0.0,
        (f_omega[0] * rate + st.f_fields[0]) / m,
        (f_omega[1] * rate + st.f_fields[1]) / m,
    ];
    let singular = || failed(t0, Failure::SingularIterationMatrix);
    let ros = Rosenbrock::new(method, &k, &d, m, h).ok_or_else(singular)?;
    let mut ks = [[0.0; 4]; 4];
    ks[0] = ros
        .stage(0, &rhs(core, &y0, &f0, inputs.load), &ks, &ft)
        .ok_or_else(singular)?;
    let mut y_last = y0;
    for i in 1..ros.stages() {
        let yi = ros.point(i, &y0, &ks);
        check_journal(core, &yi, t0)?;
        let ti = t0 + ros.c(i) * h;
        // The first stage solved starts its load–deformation iteration from the deflection
        // extrapolated to its time; each later one from the stage before it (ROS34PW2's
        // stages lie within 0.27 h of each other).
        let predicted = if i == 1 {
            predict_deflection(core, st, ros.c(i) * h)
        } else {
            None
        };
        // Each stage sees the heat model's fields at its time (extrapolated).
        st.advance_fields(ti);
        let omega = speed_at(inputs, t_comm, ti);
        let (pos, vel) = ([yi[0], yi[1]], [yi[2], yi[3]]);
        let mut fi = ws.solver.evaluate(core, st, pos, vel, omega);
        if let (Err(_), Some(r)) = (&fi, predicted) {
            // The extrapolated start did not converge (the coupling is only piecewise smooth
            // where the contact or cavitation set changes): once more from the step start's
            // deflection, as without the predictor.
            unpredict_deflection(st, r);
            fi = ws.solver.evaluate(core, st, pos, vel, omega);
        }
        let fi = fi?;
        stats.coupling_passes += u64::from(fi.coupling_iterations);
        ks[i] = ros
            .stage(i, &rhs(core, &yi, &fi, inputs.load), &ks, &ft)
            .ok_or_else(singular)?;
        y_last = yi;
    }
    let (y1, e) = ros.solution(&y0, &ks);
    check_journal(core, &y1, t0)?;
    st.pos = [y1[0], y1[1]];
    st.vel = [y1[2], y1[3]];
    let correction: Y = std::array::from_fn(|i| y1[i] - y_last[i]);
    Ok((
        error_norm(&y0, &y1, &e, p.rtol, p.atol, p.atol_velocity),
        d,
        correction,
    ))
}

/// Longest journal step that ROS34PW2 takes [s]; longer steps of the default integrator are
/// ROS2 steps. Two reasons, both measured:
/// - Cost: ROS34PW2 pays where the journal's own accuracy holds its steps (the start-up's
///   contact, lift-off and run-up: steps of µs to about a millisecond), since it takes far
///   fewer of them. Longer steps end on heat steps or communication points rather than on
///   the journal's accuracy, and there its three stage solves a step cost more than ROS2's
///   one: the start-up then 60 s at 1000 rpm (Table 5, 1 s communication steps) took 5058
///   Reynolds solves on 144 × 24 with ROS34PW2 for every step, 4439 with this bound (3 ms:
///   4482), 5421 with ROS2 alone; on 72 × 12 5148, 4578 (1 ms: 5000, the start-up's own steps
///   then ROS2 steps too), 5900.
/// - Stability: a W-method's stability in the very stiff limit depends on how far its
///   iteration matrix is from the true Jacobian, and ROS34PW2 (γ = 0.436) tolerates far less
///   than ROS2 (γ = 1.707): for y' = λy with the iteration matrix's λ̃ = λ/2, hλ → −∞, the
///   stability function is −6.5 for ROS34PW2 and −0.66 for ROS2 (λ̃ = 2λ: −0.71 and 0.46).
///   A settled 36 × 8 Table 5 bearing at 1000 rpm, where one journal step spans a whole heat
///   step and the film's response to the temperatures is not in the iteration matrix, had
///   its journal alternate from heat step to heat step once the steps passed ~300 s under
///   ROS34PW2 alone, which held the heat steps there (406 of them for 10⁵ s, 3700 for 10⁶ s,
///   against 3 each for ROS2).
pub const ROS34PW2_MAX_STEP: f64 = 0.01;

/// The W-method of a journal step of length h under the integrator's `method`: ROS34PW2 up to
/// [`ROS34PW2_MAX_STEP`], ROS2 beyond it and for the rest of the way to the synchronisation
/// point once a ROS34PW2 step's solve has failed (`after_failure`); ROS2 always under ROS2.
fn method_for_step(method: Method, h: f64, after_failure: bool) -> Method {
    if method == Method::Ros34pw2 && (after_failure || h > ROS34PW2_MAX_STEP) {
        Method::Ros2
    } else {
        method
    }
}

/// The warm start of the first evaluated stage's load–deformation iteration, `h` after the
/// step's start (ROS2: the step, ROS34PW2: 0.872 of it): the deflection extrapolated linearly
/// in time from that at the start of the last accepted step (`st.delta_prev`, `st.h_prev`
/// before) and the present one, δ + (h/h_prev)(δ − δ_prev), the ratio capped at the
/// controller's largest growth. Only the starting point of the iteration
/// changes, not its convergence test (paper eq. 27). Nothing to do without the elastic model
/// or a previous step. Returns the extrapolation ratio h/h_prev when it extrapolated.
fn predict_deflection(core: &Core, st: &mut State, h: f64) -> Option<f64> {
    if !core.params.elastic_on || st.h_prev <= 0.0 {
        return None;
    }
    let r = (h / st.h_prev).min(GROW_MAX);
    for (d, &d_prev) in st.delta_e.iter_mut().zip(&st.delta_prev) {
        *d += r * (*d - d_prev);
    }
    Some(r)
}

/// Undoes [`predict_deflection`]'s extrapolation of ratio `r`: the step start's deflection
/// δ_n = (δ_pred + r δ_prev)/(1 + r) (to round-off).
fn unpredict_deflection(st: &mut State, r: f64) {
    for (d, &d_prev) in st.delta_e.iter_mut().zip(&st.delta_prev) {
        *d = (*d + r * d_prev) / (1.0 + r);
    }
}

/// Longest heat step whose fields' force rate the journal's steps take (longer heat steps
/// leave it at zero, as before it existed) [s]. With it the journal follows the fields'
/// extrapolation over a whole heat step, and the heat step's end sees the journal where the
/// last step's temperature rates put it: an explicit coupling of journal and heat, which is
/// stable while a heat step is short against the time the film's temperatures take to settle
/// (the heat-up's steps of 0.1–20 s), and was measured unstable at steps of days in a settled
/// bearing (36 × 8 Table 5 bearing at 1000 rpm: the heat steps fell from 1e9 s to 100 s with
/// the journal and temperature rates alternating in sign and growing ×35 a step). Without the
/// rate the journal's own error estimate limits how far it follows the extrapolation, which
/// damped that loop. 10 s: half the longest step measured stable in that run (22 s, error
/// estimates 0.6), far above the heat steps of the first minutes of a start-up.
pub const FIELD_RATE_MAX_STEP: f64 = 10.0;

/// ∂F/∂t of the film force at the state's journal position, velocity and speed `omega` that
/// the fields' extrapolation along `st.field_rates` causes [N/s], by a difference over the last
/// heat step's length: the film solved once more (in `scratch`, a copy of `st`) with the fields
/// moved on by that length, against `st.forces`. The fields are linear in time between heat
/// steps (the viscosity in its logarithm), so the difference is the derivative the journal's
/// steps see until the next heat step, up to the film's own curvature in the fields.
///
/// Why: without it the Rosenbrock stages see the fields' drift only through f(t + h) of the
/// second stage. ROS2 stays of second order (a W-method: any ∂f/∂t keeps its order), but its
/// embedded first-order solution (the first stage alone) then hardly moves with the drift
/// (the stiff film holds it back), so the error estimate is about half of the step's
/// displacement whatever the step: in a heat-up at constant speed the steps stayed near 0.1 s.
/// A failed solve leaves the derivative at zero, as before (the order of the steps does not
/// depend on it). The film fields of the workspace are then refilled for `st`, so that the
/// film of the last solve stays that of the state (the Reynolds factorisation is the probe's:
/// nothing reads it before the next solve).
fn field_force_rate(
    core: &Core,
    ws: &mut Workspace,
    st: &State,
    scratch: &mut State,
    omega: f64,
    stats: &mut StepStats,
) -> Result<[f64; 2], ModelError> {
    let h = st.h_heat_prev;
    let r = &st.field_rates;
    let at_rest = r
        .ln_eta
        .iter()
        .chain(&r.delta_tb)
        .chain(&r.delta_tj)
        .all(|&q| q == 0.0);
    if at_rest || !(h > 0.0 && h <= FIELD_RATE_MAX_STEP) {
        return Ok([0.0; 2]);
    }
    scratch.copy_from(st);
    scratch.advance_fields(st.time + h);
    let rate = match ws.solver.evaluate(core, scratch, st.pos, st.vel, omega) {
        Ok(f) => {
            stats.coupling_passes += u64::from(f.coupling_iterations);
            let f0 = &st.forces;
            [
                (f.f_h[0] + f.f_c[0] - f0.f_h[0] - f0.f_c[0]) / h,
                (f.f_h[1] + f.f_c[1] - f0.f_h[1] - f0.f_c[1]) / h,
            ]
        }
        Err(_) => [0.0; 2],
    };
    ws.solver.film.fill(core, st, &st.delta_e, st.pos, st.vel)?;
    Ok(rate)
}

/// Film forces, damping and outputs at the end of an accepted step (st at its end time).
/// With `correction` (the step's solution minus the point of the workspace's last solve, at
/// the same time and speed: [`rosenbrock_attempt`]'s) the solve starts from the deflection
/// predicted for that move ([`predict_move`]), and once more from the last solve's own if
/// that start does not converge.
fn finish(
    core: &Core,
    ws: &mut Workspace,
    st: &mut State,
    omega: f64,
    correction: Option<&Y>,
    stats: &mut StepStats,
) -> Result<(), ModelError> {
    let predicted = correction.is_some_and(|c| {
        predict_move(
            core,
            &mut ws.solver,
            &mut ws.jac,
            st,
            omega,
            [c[0], c[1]],
            [c[2], c[3]],
        )
    });
    ws.solver.coupling.predicted_start = predicted;
    let mut f = ws.solver.evaluate(core, st, st.pos, st.vel, omega);
    if f.is_err() && predicted {
        unpredict_move(&ws.jac, st);
        f = ws.solver.evaluate(core, st, st.pos, st.vel, omega);
    }
    st.forces = f?;
    stats.coupling_passes += u64::from(st.forces.coupling_iterations);
    store_damping(core, &mut ws.solver.film, &mut ws.jac, st);
    refresh_stiffness_at_end(core, ws, st, stats);
    st.outputs = ws.outputs(core, st);
    Ok(())
}

/// At the end of an accepted error-controlled step whose lagged stiffness is due for its
/// refresh ([`JACOBIAN_REFRESH`] steps old), the stiffness of the next step's start point from
/// the step end's own solve, the workspace's last (`stiffness_of_last_solve`: back-
/// substitutions on its final factorisation), instead of a new coupled solve of the same point
/// at the next step's start. Only the state decides whether it is done, so a restored state
/// replays bit-identically; after a rejected or failed step (age reset to `u32::MAX`) the retry
/// takes a fresh stiffness with its own solve as before.
fn refresh_stiffness_at_end(
    core: &Core,
    ws: &mut Workspace,
    st: &mut State,
    stats: &mut StepStats,
) {
    if st.jac_age < JACOBIAN_REFRESH || st.jac_age == u32::MAX {
        return;
    }
    let k = stiffness_of_last_solve(core, &mut ws.solver, &mut ws.jac, st, st.forces.omega);
    st.jac_k = [k[(0, 0)], k[(0, 1)], k[(1, 0)], k[(1, 1)]];
    st.jac_age = 0;
    stats.stiffness_updates += 1;
}

/// Error-controlled journal steps from st to `t_target` (a heat synchronisation point or the
/// communication point), or with `early_from` (a heat synchronisation point before the
/// communication point) to the end of the step at or after it from which the next step would
/// cross the target ([`Landing::Early`]). With `heat` the last step leaves the end-of-step
/// solve to the heat update (which solves the film with the new temperatures); otherwise every
/// step ends with forces, damping and outputs at its end.
#[allow(clippy::too_many_arguments)]
fn journal_until(
    core: &Core,
    method: Method,
    ws: &mut Workspace,
    st: &mut State,
    backup: &mut State,
    t_target: f64,
    heat: bool,
    inputs: &StepInputs,
    t_comm: f64,
    stats: &mut StepStats,
    early_from: Option<f64>,
) -> Result<(), ModelError> {
    let p = &core.params;
    let mut rejected = false;
    // The damping of the iteration matrix of a retry after the squeeze film's kink.
    let mut w_damping: Option<Matrix2<f64>> = None;
    // After a failed solve of a ROS34PW2 step, ROS2 steps to the target (see below).
    let mut ros2_after_failure = false;
    while st.time < t_target {
        let proposed = st.h_next;
        let landing = landing(st.time, proposed, t_target, early_from);
        let (exact, last) = (landing == Landing::Exact, landing != Landing::Through);
        let h = if exact { t_target - st.time } else { proposed };
        if !exact && st.time + h <= st.time {
            return Err(resolution(st.time, h));
        }
        backup.copy_from(st);
        let t0 = st.time;
        // At the minimum step a step is taken whatever its error estimate (the tolerance
        // cannot be met at that resolution; typically the squeeze-film layer right after an
        // input jump): counted as forced. Only a failing solve at the minimum step fails.
        let forced = h <= p.min_internal_step * (1.0 + 1e-9);
        let step_method = method_for_step(method, h, ros2_after_failure);
        let order = Rosenbrock::estimate_order(step_method);
        let attempt = rosenbrock_attempt(
            core,
            ws,
            st,
            step_method,
            h,
            inputs,
            t_comm,
            w_damping.as_ref(),
            stats,
        )
        .and_then(|(err, d_used, correction)| {
            if err <= 1.0 || forced {
                st.time = if exact { t_target } else { t0 + h };
                if !(last && heat) {
                    let omega = speed_at(inputs, t_comm, st.time);
                    finish(core, ws, st, omega, Some(&correction), stats)?;
                }
            }
            Ok((err, d_used))
        });
        match attempt {
            Ok((err, _)) if err <= 1.0 || forced => {
                w_damping = None;
                stats.steps_accepted += 1;
                st.delta_prev.copy_from_slice(&backup.delta_e);
                st.h_prev = h;
                if err > 1.0 {
                    stats.steps_forced += 1;
                }
                st.h_next = next_journal_step(p, h, err, order, rejected, last, proposed);
                rejected = false;
                if landing == Landing::Early {
                    return Ok(());
                }
            }
            Ok((err, d_used)) => {
                // The squeeze film's kink: a step whose last stage pressed the journal into
                // film that was cavitated at its start meets a damping orders of magnitude
                // above the start's, which the iteration matrix did not see; the retry takes
                // the last stage's damping (the film of the workspace is that stage's, at
                // t + h in both methods).
                let (d2, _) = damping(core, &mut ws.solver.film, &mut ws.jac);
                if d2.norm() > KINK_RATIO * d_used.norm() {
                    w_damping = Some(d2);
                    stats.kink_retries += 1;
                }
                st.copy_from(backup);
                stats.steps_rejected += 1;
                rejected = true;
                st.jac_age = u32::MAX;
                st.h_next = (h * step_factor(err, order).min(1.0)).max(p.min_internal_step);
            }
            Err(e) => {
                st.copy_from(backup);
                stats.steps_failed += 1;
                rejected = true;
                st.jac_age = u32::MAX; // retry with a fresh stiffness
                                       // ROS34PW2's stage points reach further from the step's start than ROS2's
                                       // (weights up to 1.5), into states where the load–deformation iteration may
                                       // not converge: the rest of the way to the target is taken by ROS2, which did
                                       // not fail where ROS34PW2 did (the 8 x 2 session of examples/fmi_session.rs:
                                       // ROS34PW2 alone failed 4400 times in one communication step and then
                                       // discarded one, ROS2 failed once).
                ros2_after_failure |= step_method == Method::Ros34pw2;
                st.h_next = 0.25 * h;
                if st.h_next < p.min_internal_step {
                    return Err(e);
                }
            }
        }
    }
    Ok(())
}

/// The journal step proposed after an accepted step of length `h` with scaled error estimate
/// `err` (module header: the step-size rule): h·[`step_factor`], no growth right after a
/// rejection, within [`solver.min_internal_step`, `solver.max_internal_step`] (a forced step's
/// estimate, > 1, would otherwise shrink the next below the minimum, and each forced step
/// after it smaller again). The `last` step of a target (a synchronisation or communication
/// point) that was cut short of the controller's `proposed` step keeps that proposal, or more;
/// one stretched onto the target (at most 1 % longer) takes its own estimate.
fn next_journal_step(
    p: &crate::params::Params,
    h: f64,
    err: f64,
    order: u32,
    after_rejection: bool,
    last: bool,
    proposed: f64,
) -> f64 {
    let mut fac = step_factor(err, order);
    if after_rejection {
        fac = fac.min(1.0);
    }
    let h_new = (h * fac).clamp(p.min_internal_step, p.max_internal_step);
    if last && h < proposed {
        h_new.max(proposed)
    } else {
        h_new
    }
}

/// The heat step proposed after an accepted heat step of length `h` with scaled error
/// estimate `err`: h·[`step_factor`], at most `solver.max_internal_step`. The `last` step of
/// a communication step that was cut short of the `proposed` step keeps that proposal, or
/// less if its own estimate asks for less: the small error of a short step says little about
/// a longer one (the rate it leaves is that of a short step), and growing from it (up to 4x)
/// made the next communication step's first heat step fail, every time, in a heat-up at 1 s
/// communication steps. One stretched onto the communication point (at most 1 % longer)
/// takes its own estimate.
fn next_heat_step(p: &crate::params::Params, h: f64, err: f64, last: bool, proposed: f64) -> f64 {
    let h_new = (h * step_factor(err, HEAT_ESTIMATE_ORDER)).min(p.max_internal_step);
    if last && h < proposed {
        h_new.min(proposed)
    } else {
        h_new
    }
}

/// t is so large that the step h is below its resolution.
fn resolution(t: f64, h: f64) -> ModelError {
    invalid(format!(
        "at t = {t} s an internal step of {h:e} s is below the resolution of t: the time cannot advance"
    ))
}

/// The error-controlled, multi-rate communication step from `trial` to t_end.
#[allow(clippy::too_many_arguments)]
fn step_adaptive(
    core: &Core,
    method: Method,
    ws: &mut Workspace,
    trial: &mut State,
    backup: &mut State,
    sync: &mut State,
    t_end: f64,
    inputs: &StepInputs,
    stats: &mut StepStats,
) -> Result<(), ModelError> {
    let p = &core.params;
    let t_comm = trial.time;
    if trial.h_next <= 0.0 {
        trial.h_next = p.internal_step;
    }
    if trial.h_heat_next <= 0.0 {
        trial.h_heat_next = p.thermal_step;
    }
    if ws.thermal.is_none() {
        journal_until(
            core, method, ws, trial, backup, t_end, false, inputs, t_comm, stats, None,
        )?;
        trial.time = t_end;
        return Ok(());
    }
    while trial.time < t_end {
        // One heat step: its proposal (or the fixed thermal step), ending on t_end at the
        // latest (stretched onto it rather than leave a sliver of less than 1 %).
        let proposed = if p.thermal_adaptive {
            trial.h_heat_next
        } else {
            p.thermal_step
        };
        let remaining = t_end - trial.time;
        let last = landing(trial.time, proposed, t_end, None) == Landing::Exact;
        let h = if last { remaining } else { proposed };
        let t_target = if last { t_end } else { trial.time + h };
        if t_target <= trial.time {
            return Err(resolution(trial.time, h));
        }
        sync.copy_from(trial);
        let t0 = trial.time;
        // A heat step short of the communication point may end early, on a journal step's
        // end, rather than cut that step (the adaptive heat step only: the fixed one is fixed).
        let early_from = (p.thermal_adaptive && !last).then_some(t0 + EARLY_SYNC_KEEP * h);
        let result = journal_until(
            core, method, ws, trial, backup, t_target, true, inputs, t_comm, stats, early_from,
        )
        .and_then(|()| {
            trial.thermal_pending = trial.time - t0;
            let link = ws.thermal.as_mut().expect("heat model present");
            let omega = speed_at(inputs, t_comm, trial.time);
            heat_update(core, link, &mut ws.solver, trial, omega, stats)
        });
        match result {
            Ok(err) if err <= 1.0 => {
                let h_taken = heat_step_taken(t0, trial.time, t_target, h);
                let link = ws.thermal.as_ref().expect("heat model present");
                commit_heat(link, trial);
                store_damping(core, &mut ws.solver.film, &mut ws.jac, trial);
                refresh_stiffness_at_end(core, ws, trial, stats);
                trial.outputs = ws.outputs(core, trial);
                super::limits::check_state(p, sync, trial)?;
                let omega = speed_at(inputs, t_comm, trial.time);
                trial.f_fields = field_force_rate(core, ws, trial, backup, omega, stats)?;
                stats.thermal_steps += 1;
                if p.thermal_adaptive {
                    trial.h_heat_next = next_heat_step(p, h_taken, err, last, proposed);
                }
            }
            Ok(err) => {
                // The heat step's error is too large: redo the interval, journal included.
                let h_taken = heat_step_taken(t0, trial.time, t_target, h);
                let h_journal = trial.h_next;
                trial.copy_from(sync);
                trial.h_next = h_journal.min(h);
                stats.thermal_rejected += 1;
                trial.h_heat_next = h_taken * step_factor(err, HEAT_ESTIMATE_ORDER).min(1.0);
                if trial.h_heat_next < p.min_internal_step {
                    return Err(failed(
                        t0,
                        Failure::StepSizeTooSmall {
                            journal: false,
                            step: h_taken,
                            error: err,
                        },
                    ));
                }
            }
            Err(e) => {
                // The journal controller gave up at its minimum step (its proposal is below
                // it; a smaller heat step cannot help), or the heat step's own solves failed:
                // then a smaller heat step, down to the minimum.
                if trial.h_next < p.min_internal_step {
                    return Err(e);
                }
                trial.copy_from(sync);
                stats.thermal_rejected += 1;
                trial.h_heat_next = 0.25 * h;
                if trial.h_heat_next < p.min_internal_step {
                    return Err(e);
                }
            }
        }
    }
    trial.time = t_end;
    Ok(())
}

impl Model {
    /// Advances by `dt` [s] with the whole coupled solve (see the module header for the
    /// schemes). On error the state is left exactly as it was at the start of the call.
    pub fn step(&mut self, dt: f64, inputs: &StepInputs) -> Result<(), ModelError> {
        if !self.state.initialized {
            return Err(invalid("step before initialize"));
        }
        if !(dt.is_finite() && dt > 0.0) {
            return Err(invalid(format!(
                "step size {dt} s must be positive and finite"
            )));
        }
        check_speed(inputs.speed)?;
        check_finite("shaft speed derivative", inputs.speed_rate)?;
        check_load(inputs.load)?;
        check_capacity(&self.core.params, inputs.load)?;
        let end_speed = inputs.speed + inputs.speed_rate * dt;
        if end_speed < -1e-12 * inputs.speed.abs().max(1.0) {
            return Err(invalid(format!(
                "the speed ramp reaches {end_speed} rad/s < 0 within the step"
            )));
        }
        let t_start = self.state.time;
        let t_end = t_start + dt;
        let mut stats = StepStats::default();
        let lcp0 = self.ws.solver.film.reynolds.solve_count();
        let bs0 = self.ws.solver.film.reynolds.back_substitutions();
        let mut trial = std::mem::replace(&mut self.ws.step.trial, State::empty());
        let mut backup = std::mem::replace(&mut self.ws.step.backup, State::empty());
        let mut sync = std::mem::replace(&mut self.ws.step.sync, State::empty());
        trial.copy_from(&self.state);
        let result = if let Some(method) = self.core.params.integrator.adaptive() {
            step_adaptive(
                &self.core,
                method,
                &mut self.ws,
                &mut trial,
                &mut backup,
                &mut sync,
                t_end,
                inputs,
                &mut stats,
            )
        } else {
            self.step_fixed(&mut trial, &mut backup, dt, inputs, &mut stats)
        };
        if result.is_ok() {
            self.state.copy_from(&trial);
        }
        self.ws.step.trial = trial;
        self.ws.step.backup = backup;
        self.ws.step.sync = sync;
        stats.reynolds_solves = self.ws.solver.film.reynolds.solve_count() - lcp0;
        stats.back_substitutions = self.ws.solver.film.reynolds.back_substitutions() - bs0;
        self.last_stats = stats;
        self.total_stats += stats;
        result
    }

    /// The fixed-step scheme: sub-steps at the internal step, failed sub-steps retried at a
    /// quarter of the step down to the minimum step.
    fn step_fixed(
        &mut self,
        trial: &mut State,
        backup: &mut State,
        dt: f64,
        inputs: &StepInputs,
        stats: &mut StepStats,
    ) -> Result<(), ModelError> {
        let t_start = trial.time;
        let t_end = t_start + dt;
        let p = &self.core.params;
        let mut h_int = p.internal_step;
        let h_min = p.min_internal_step;
        while t_end - trial.time > 1e-12 * dt.max(1e-300) + 1e-15 {
            let sub = h_int.min(t_end - trial.time);
            if trial.time + sub <= trial.time {
                return Err(resolution(trial.time, sub));
            }
            backup.copy_from(trial);
            let last = sub >= t_end - trial.time - 1e-15;
            match advance_fixed(
                &self.core,
                &mut self.ws,
                trial,
                sub,
                inputs,
                t_start,
                last,
                stats,
            ) {
                Ok(()) => {
                    super::limits::check_state(p, backup, trial)?;
                    stats.steps_accepted += 1;
                    h_int = regrown_step(h_int, p.internal_step);
                }
                Err(e) => {
                    trial.copy_from(backup);
                    stats.steps_failed += 1;
                    trial.jac_age = u32::MAX; // retry with a fresh stiffness
                    h_int *= 0.25;
                    if h_int < h_min {
                        return Err(e);
                    }
                }
            }
        }
        trial.time = t_end;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::INITIAL_SPEED;
    use crate::params::Params;

    /// The Table 5 bearing on 36 × 8 (full model) in equilibrium at 1000 rpm under 1 kN, and
    /// the inputs that hold it there.
    fn settled_36x8() -> (Model, StepInputs) {
        let p = Params {
            n_theta: 36,
            n_z: 8,
            ..Params::default()
        };
        let mut m = Model::new(p).unwrap();
        let w = 1000.0 * std::f64::consts::PI / 30.0;
        m.initialize_at_speed(0.0, 1000.0, w).unwrap();
        let inputs = StepInputs {
            speed: w,
            speed_rate: 0.0,
            load: 1000.0,
        };
        (m, inputs)
    }

    /// A communication step of 1e10 s at constant speed from the isothermal steady equilibrium at
    /// 1000 rpm (temperatures at ambient), 36 × 8: the heat-up takes minutes of simulated time and
    /// the journal follows it, after which the error estimates vanish and the steps grow
    /// geometrically (at most 4x per step) up to solver.max_internal_step, so the step costs a
    /// few hundred internal steps (measured: 246 + 3 journal steps accepted + rejected and
    /// 230 + 1 heat steps), not 1e10 s / 1 ms. It guards the fields' hold after long heat steps
    /// (`commit_heat`) and the force rate's gate (`FIELD_RATE_MAX_STEP`): with the fields
    /// extrapolated along their last rates after heat steps of 1e5–1e6 s, the journal and the
    /// temperatures, coupled explicitly from one heat step to the next, started an oscillation
    /// past ~2e6 s that grew (T_max ±1 to ±15 mK, the journal ±0.2 nm) and held the heat steps
    /// near 1e2–1e3 s, so the step did not end in useful time; whether it started was a matter
    /// of round-off (the load perturbed by 1e-12…1e-10 of itself: two of four runs stalled with
    /// the sparse Cholesky for every Reynolds matrix, all with the band form; the passing runs
    /// took 550 + 5 journal and 389 + 144 heat steps). With the hold the four runs measured (the
    /// same perturbations, and a round-off change of the band back-substitution) took the
    /// same 246 + 3 and 230 + 1. Without the gate the heat steps of the settled bearing fell to
    /// ~100 s and the step did not end either.
    #[test]
    fn a_huge_communication_step_costs_what_the_physics_needs() {
        let (mut m, inputs) = settled_36x8();
        m.step(1e10, &inputs).unwrap();
        let s = *m.step_stats();
        assert!(s.steps_accepted < 10_000, "{s:?}");
        assert!(s.thermal_steps < 1000, "{s:?}");
        assert_eq!(m.time(), 1e10);
        // Settled: steady journal and temperature (a further long step barely moves them).
        let (pos, t) = (m.state().pos, m.outputs().max_temperature);
        m.step(1e3, &inputs).unwrap();
        let d = ((m.state().pos[0] - pos[0]).powi(2) + (m.state().pos[1] - pos[1]).powi(2)).sqrt();
        assert!(d < 1e-4 * m.params().clearance, "moved {d} m");
        assert!((m.outputs().max_temperature - t).abs() < 1e-4, "{t}");
    }

    /// The step end's solve from the deflection predicted for a correction, when that start
    /// does not converge, is done once more from the last solve's own deflection, and then
    /// ends as a solve without the prediction (to round-off: 1e-12 of the load). Mixed elastic 36 × 8 bearing,
    /// isothermal, at its equilibrium at 100 rpm, the passes capped at 3; the "correction" a
    /// bogus 0.3 C (its predicted deflection change hundreds of times the converged one), from
    /// which 3 passes are shown not to converge.
    #[test]
    fn a_step_ends_solve_whose_predicted_start_fails_is_redone_from_the_last() {
        let p = Params {
            n_theta: 36,
            n_z: 8,
            thermal_on: false,
            ..Params::default()
        };
        let mut m = Model::new(p).unwrap();
        let w = 100.0 * std::f64::consts::PI / 30.0;
        m.initialize_at_speed(0.0, 1000.0, w).unwrap();
        m.core.params.max_coupling_iterations = 3;
        let c = m.core.params.clearance;
        let bogus: Y = [0.3 * c, -0.3 * c, 0.0, 0.0];
        let mut stats = StepStats::default();
        let Model {
            core, ws, state, ..
        } = &mut m;
        let (mut with, mut without) = (state.clone(), state.clone());
        // The prediction alone: the capped solve from it fails.
        let mut alone = state.clone();
        assert!(predict_move(
            core,
            &mut ws.solver,
            &mut ws.jac,
            &mut alone,
            w,
            [bogus[0], bogus[1]],
            [0.0; 2]
        ));
        ws.solver.coupling.predicted_start = true;
        let r = ws
            .solver
            .evaluate(core, &mut alone, state.pos, state.vel, w);
        assert!(r.is_err(), "the bogus start converged: {r:?}");
        // Each finish after a solve of the state's own point (the equilibrium's last solve).
        let mut again = state.clone();
        ws.solver
            .evaluate(core, &mut again, state.pos, state.vel, w)
            .unwrap();
        finish(core, ws, &mut with, w, Some(&bogus), &mut stats).unwrap();
        ws.solver
            .evaluate(core, &mut again, state.pos, state.vel, w)
            .unwrap();
        finish(core, ws, &mut without, w, None, &mut stats).unwrap();
        // The same solve to round-off (the prediction is undone by subtracting it again).
        let (a, b) = (&with.forces, &without.forces);
        assert_eq!(a.coupling_iterations, b.coupling_iterations);
        for (x, y) in a.f_h.iter().chain(&a.f_c).zip(b.f_h.iter().chain(&b.f_c)) {
            assert!((x - y).abs() <= 1e-12 * 1000.0, "{a:?} vs {b:?}");
        }
    }

    /// The fields' force rate of a 36 × 8 model (rough, heat model on; with or without the
    /// elastic shell) at its equilibrium at 1000 rpm under 1 kN (full film), with the viscosity
    /// of every cell at the ln η rate `ln_eta_rate` [1/s] after a heat step of `h` s: the rate,
    /// the coupling passes it cost, the film forces it started from, and whether the
    /// workspace's film is the state's afterwards, bit for bit.
    fn rate_after(elastic: bool, h: f64, ln_eta_rate: f64) -> ([f64; 2], u64, FilmForces, bool) {
        let p = Params {
            n_theta: 36,
            n_z: 8,
            elastic_on: elastic,
            ..Params::default()
        };
        let mut m = Model::new(p).unwrap();
        let w = 1000.0 * std::f64::consts::PI / 30.0;
        m.initialize_at_speed(0.0, 1000.0, w).unwrap();
        let mut st = State::empty();
        st.copy_from(&m.state);
        st.h_heat_prev = h;
        st.field_rates
            .ln_eta
            .iter_mut()
            .for_each(|q| *q = ln_eta_rate);
        let film_before = m.ws.solver.film.h.clone();
        let mut scratch = State::empty();
        let mut stats = StepStats::default();
        let f = field_force_rate(&m.core, &mut m.ws, &st, &mut scratch, w, &mut stats).unwrap();
        let same_film = m.ws.solver.film.h == film_before;
        (f, stats.coupling_passes, st.forces, same_film)
    }

    /// The rate's component along the film force, per film force [1/s].
    fn along(f: &[f64; 2], f0: &FilmForces) -> f64 {
        let t = [f0.f_h[0] + f0.f_c[0], f0.f_h[1] + f0.f_c[1]];
        (f[0] * t[0] + f[1] * t[1]) / (t[0] * t[0] + t[1] * t[1])
    }

    /// A difference over the last heat step. With the viscosity falling 1 %/s and a heat step
    /// of h, the rigid film's force (the Reynolds pressure with cavitation is proportional to a
    /// uniform η, the cavitated set unchanged; no asperity contact in this full film) changes by
    /// −(1 − e^(−0.01 h))/h of itself per second, to the solver's tolerance (bound 1e-6 of it).
    /// With the elastic shell the deflection follows the smaller pressure and closes the film a
    /// little, so the rate is smaller: measured 0.891 of the rigid one, bracket 0.8–1.
    /// Zero without a solve at rest, after a heat step of zero length and after one longer
    /// than FIELD_RATE_MAX_STEP (the gate, see there); the workspace's film is the state's
    /// afterwards.
    #[test]
    fn the_fields_force_rate_is_a_difference_over_the_last_heat_step_and_gated() {
        for h in [1.0, FIELD_RATE_MAX_STEP] {
            let expect = -(1.0 - (-0.01 * h).exp()) / h;
            let (f, passes, f0, same_film) = rate_after(false, h, -0.01);
            assert!(passes > 0 && same_film, "h = {h}: {passes} passes");
            let rigid = along(&f, &f0);
            assert!(
                (rigid - expect).abs() <= 1e-6 * expect.abs(),
                "rigid, h = {h}: {rigid:e} against {expect:e}"
            );
            let (f, passes, f0, same_film) = rate_after(true, h, -0.01);
            assert!(passes > 0 && same_film, "h = {h}: {passes} passes");
            let ratio = along(&f, &f0) / expect;
            assert!((0.8..1.0).contains(&ratio), "elastic, h = {h}: {ratio}");
        }
        for (h, rate) in [
            (1.0, 0.0),
            (0.0, -0.01),
            (1.0001 * FIELD_RATE_MAX_STEP, -0.01),
        ] {
            let (f, passes, _, same_film) = rate_after(true, h, rate);
            assert_eq!(
                (f, passes, same_film),
                ([0.0; 2], 0, true),
                "h = {h}, rate {rate}"
            );
        }
    }

    /// A small rigid, isothermal bearing (16 × 4) for the tests of the stepper's mechanics.
    fn rigid_16x4() -> Params {
        Params {
            n_theta: 16,
            n_z: 4,
            elastic_on: false,
            thermal_on: false,
            ..Params::default()
        }
    }

    /// The default integrator's long steps are ROS2 steps (`ROS34PW2_MAX_STEP`): a settled
    /// 36 × 8 bearing at 1000 rpm then covers 10⁵ s in a few heat steps (measured: 3), where
    /// ROS34PW2 alone alternated its journal from heat step to heat step and took 406. The
    /// bound 30 lies between. (The bound's cost side: `tests/stepping.rs`, the heat-up.)
    #[test]
    fn a_settled_bearings_long_steps_are_ros2_steps() {
        assert_eq!(
            method_for_step(Method::Ros34pw2, 0.01, false),
            Method::Ros34pw2
        );
        assert_eq!(
            method_for_step(Method::Ros34pw2, 0.0101, false),
            Method::Ros2
        );
        assert_eq!(method_for_step(Method::Ros34pw2, 1e-6, true), Method::Ros2);
        assert_eq!(method_for_step(Method::Ros2, 1e-6, false), Method::Ros2);
        let (mut m, inputs) = settled_36x8();
        assert_eq!(m.params().integrator, Integrator::Ros34pw2);
        m.step(1e4, &inputs).unwrap();
        m.step(1e5, &inputs).unwrap();
        let s = *m.step_stats();
        assert!(s.thermal_steps < 30, "{s:?}");
    }

    /// An internal step starts from the film forces of the last step's end when they are of
    /// the same speed (no coupled solve), and solves afresh when the speed differs or when the
    /// forces were never solved (no coupling pass: `State::empty`'s, at rest like a shaft
    /// standing still).
    #[test]
    fn a_step_reuses_the_last_forces_only_when_solved_at_its_speed() {
        let mut m = Model::new(rigid_16x4()).unwrap();
        m.initialize(0.0, 1000.0).unwrap();
        let mut st = State::empty();
        st.copy_from(&m.state);
        let solved = st.forces;
        assert!(solved.coupling_iterations > 0 && solved.omega == INITIAL_SPEED);
        let mut stats = StepStats::default();
        let (f, reused) =
            start_forces(&m.core, &mut m.ws, &mut st, INITIAL_SPEED, &mut stats).unwrap();
        assert!(
            reused && f == solved && stats.coupling_passes == 0,
            "{stats:?}"
        );
        let (f, reused) =
            start_forces(&m.core, &mut m.ws, &mut st, 2.0 * INITIAL_SPEED, &mut stats).unwrap();
        assert!(!reused && f.omega == 2.0 * INITIAL_SPEED, "{f:?}");
        assert_eq!(stats.coupling_passes, u64::from(f.coupling_iterations));
        assert!(f.coupling_iterations > 0);
        st.forces = FilmForces {
            omega: 0.0,
            ..FilmForces::default()
        };
        let passes = stats.coupling_passes;
        let (f, reused) = start_forces(&m.core, &mut m.ws, &mut st, 0.0, &mut stats).unwrap();
        assert!(
            !reused && f.omega == 0.0 && f.coupling_iterations > 0,
            "{f:?}"
        );
        assert_eq!(
            stats.coupling_passes,
            passes + u64::from(f.coupling_iterations)
        );
    }

    /// The linearly implicit Euler step takes the speed ramp's ∂f/∂t = ∂F/∂ω·ω̇ (the start's
    /// film, damping and stiffness being those of the start's speed, the step is linear in it):
    /// one step from the same state under ramps of 0, ω̇ and 2ω̇ moves the journal by amounts
    /// linear in ω̇ (to round-off: 1e-9 of the difference) and not by nothing. The state is at
    /// t = 1 s, 50 rad/s, so the ramp's speed anywhere in the step is positive.
    #[test]
    fn the_linearly_implicit_step_takes_the_speed_ramps_force_rate() {
        let p = Params {
            integrator: Integrator::LinearlyImplicit,
            ..rigid_16x4()
        };
        let dt = p.internal_step;
        let step_under = |rate: f64| {
            let mut m = Model::new(p.clone()).unwrap();
            m.initialize_at_speed(1.0, 1000.0, 50.0).unwrap();
            let inputs = StepInputs {
                speed: 50.0,
                speed_rate: rate,
                load: 1000.0,
            };
            m.step(dt, &inputs).unwrap();
            assert_eq!(m.step_stats().steps_accepted, 1);
            [
                m.state.pos[0],
                m.state.pos[1],
                m.state.vel[0],
                m.state.vel[1],
            ]
        };
        let (y0, y1, y2) = (step_under(0.0), step_under(1000.0), step_under(2000.0));
        for i in 0..4 {
            let (d1, d2) = (y1[i] - y0[i], y2[i] - y0[i]);
            assert!(
                d1 != 0.0 && (d2 - 2.0 * d1).abs() <= 1e-9 * d1.abs(),
                "component {i}: {d1:e}, {d2:e}"
            );
        }
    }

    /// The journal's step-size rule, case by case (defaults: minimum 1e-8 s, maximum 1e9 s).
    #[test]
    fn the_next_journal_step_follows_the_rule() {
        let p = Params::default();
        let next = |h, err, after_rejection, last, proposed| {
            next_journal_step(&p, h, err, 1, after_rejection, last, proposed)
        };
        let h = 1e-4;
        // A first-order estimate (ROS2's): 0.9 err^(-1/2): 1.8 at err = 0.25; at most 4, at
        // least 0.2. A second-order one (ROS34PW2's): 0.9 err^(-1/3): 1.8 at err = 0.125.
        assert_eq!(next(h, 0.25, false, false, h), h * 1.8);
        let f = next_journal_step(&p, h, 0.125, 2, false, false, h) / h;
        assert!((f - 1.8).abs() < 1e-12, "{f}");
        assert_eq!(next_journal_step(&p, h, 1e-6, 2, false, false, h), h * 4.0);
        assert_eq!(next_journal_step(&p, h, 1e3, 2, false, false, h), h * 0.2);
        assert_eq!(next(h, 1e-6, false, false, h), h * 4.0);
        assert_eq!(next(h, 100.0, false, false, h), h * 0.2);
        // No growth right after a rejection; shrinking still follows the estimate.
        assert_eq!(next(h, 1e-6, true, false, h), h);
        assert_eq!(next(h, 4.0, true, false, h), h * 0.45);
        // Within [min, max].
        assert_eq!(
            next(p.min_internal_step, 4.0, false, false, 1.0),
            p.min_internal_step
        );
        assert_eq!(next(0.5e9, 1e-6, false, false, 0.5e9), p.max_internal_step);
        // The last step cut short (h < proposed) keeps the proposal, or more ...
        assert_eq!(next(0.25 * h, 1.0, false, true, h), h);
        assert_eq!(next(0.5 * h, 1e-6, false, true, h), 2.0 * h);
        // ... one stretched onto the target (h > proposed) takes its own estimate, as does a
        // last step of exactly the proposal.
        assert_eq!(next(1.005 * h, 1.0, false, true, h), 1.005 * h * 0.9);
        assert_eq!(next(h, 1.0, false, true, h), h * 0.9);
    }

    /// The first `ms` ms of the start-up on 36 × 8 (rough, elastic, with or without the heat
    /// model) in 1 ms communication steps, the load–deformation iteration capped at `cap`
    /// passes after the initial equilibrium (which needs more): the model, or the error with
    /// the model.
    fn capped_startup(cap: usize, ms: usize, thermal_on: bool) -> (Model, Result<(), ModelError>) {
        capped_startup_by(Integrator::Ros2, cap, ms, thermal_on)
    }

    /// [`capped_startup`] by the given journal integrator.
    fn capped_startup_by(
        integrator: Integrator,
        cap: usize,
        ms: usize,
        thermal_on: bool,
    ) -> (Model, Result<(), ModelError>) {
        let mut m = Model::new(Params {
            n_theta: 36,
            n_z: 8,
            thermal_on,
            integrator,
            ..Params::default()
        })
        .unwrap();
        m.initialize(0.0, 1000.0).unwrap();
        m.core.params.max_coupling_iterations = cap;
        let rate = 1000.0 * std::f64::consts::PI / 30.0 / 0.1;
        for k in 0..ms {
            let inputs = StepInputs {
                speed: rate * k as f64 * 1e-3,
                speed_rate: rate,
                load: 1000.0,
            };
            if let Err(e) = m.step(1e-3, &inputs) {
                return (m, Err(e));
            }
        }
        (m, Ok(()))
    }

    /// A journal step whose coupled solve fails is retried at a quarter of the step and the
    /// run goes on: with the cap at 3 passes the first 10 ms of the start-up fail some
    /// solves (measured: 30 failed steps, 139 accepted; none uncapped) and still end near the
    /// uncapped run: the journal centres within 8 atol (each run is held to its tolerance, as
    /// `the_squeeze_film_kink_costs_no_micro_steps` bounds at 4 atol from a run at tolerances
    /// × 0.01, so two runs differ by at most twice that; measured 4.65 atol).
    #[test]
    fn a_failed_solve_is_retried_at_a_quarter_of_the_step() {
        let (capped, r) = capped_startup(3, 10, false);
        r.unwrap();
        let (free, r) = capped_startup(100, 10, false);
        r.unwrap();
        let (s, s_free) = (capped.total_stats(), free.total_stats());
        assert!(s.steps_failed > 0 && s_free.steps_failed == 0, "{s:?}");
        let (a, b) = (capped.outputs(), free.outputs());
        let d = (a.journal_x - b.journal_x).hypot(a.journal_y - b.journal_y);
        assert!(d <= 8.0 * capped.params().atol, "{d:e} m");
    }

    /// A solve that fails at every step size (one pass: the load–deformation iteration needs
    /// two to see its change) is retried at a quarter of the step down to the minimum step,
    /// then the communication step fails with the solve's reason and the state is left as it
    /// was: seven attempts, from the internal step 5e-5 s down to 1.2e-8 s, whose quarter,
    /// 3e-9 s, is below the minimum step 1e-8 s. With the heat model the same: the journal's
    /// giving up ends the communication step at once (a smaller heat step cannot help), no
    /// heat step is retried. The fixed-step scheme (linearly implicit Euler, whose internal
    /// step is the same 5e-5 s) likewise.
    #[test]
    fn a_solve_that_always_fails_gives_up_below_the_minimum_step() {
        for integrator in [Integrator::Ros2, Integrator::LinearlyImplicit] {
            for thermal_on in [false, true] {
                always_failing(integrator, thermal_on);
            }
        }
    }

    fn always_failing(integrator: Integrator, thermal_on: bool) {
        let (m, r) = capped_startup_by(integrator, 1, 1, thermal_on);
        let e = r.unwrap_err();
        assert!(
            matches!(
                e,
                ModelError::NoConvergence {
                    time: 0.0,
                    failure: Failure::Coupling { .. }
                }
            ),
            "{e}"
        );
        let s = m.step_stats();
        assert_eq!(
            (s.steps_failed, s.steps_accepted, s.thermal_rejected),
            (7, 0, 0),
            "{s:?}"
        );
        let (fresh, _) = capped_startup_by(integrator, 1, 0, thermal_on);
        assert!(m.time() == 0.0 && *m.state() == *fresh.state());
    }

    /// One 1 ms communication step at 1000 rpm from its equilibrium, rigid on 36 × 8 with the
    /// heat model, the temperature–viscosity iteration (eq. 28) held to `tol` within two
    /// passes (the load–deformation cap is the same parameter, hence rigid) and the heat
    /// step's error tolerance opened to 100 K (its maximum), so that no heat step is rejected
    /// for its error: a rejected heat step is one whose own solves failed. The model, its
    /// state before the step and the step's result.
    fn heat_capped(tol: f64) -> (Model, State, Result<(), ModelError>) {
        let mut m = Model::new(Params {
            n_theta: 36,
            n_z: 8,
            elastic_on: false,
            thermal_atol: 100.0,
            max_coupling_iterations: 2,
            ..Params::default()
        })
        .unwrap();
        let omega = 1000.0 * std::f64::consts::PI / 30.0;
        m.initialize_at_speed(0.0, 1000.0, omega).unwrap();
        // Set past the parameter's checks (its range starts at 1e-14): at -1 every
        // iteration fails.
        m.core.params.thermal_tolerance = tol;
        let inputs = StepInputs {
            speed: omega,
            speed_rate: 0.0,
            load: 1000.0,
        };
        let before = m.state().clone();
        let r = m.step(1e-3, &inputs);
        (m, before, r)
    }

    /// A heat step whose eq. 28 iteration fails is redone at a quarter of the step: at a
    /// relative tolerance of 1e-14 in two passes the heat steps fail until they are short
    /// enough (and each accepted one proposes a longer one, which fails again: measured 133
    /// heat steps redone, 135 taken), and the communication step ends.
    #[test]
    fn a_heat_step_whose_solves_fail_is_redone_at_a_quarter() {
        let (m, _, r) = heat_capped(1e-14);
        r.unwrap();
        let s = m.step_stats();
        assert!(s.thermal_rejected > 0 && s.thermal_steps > 0, "{s:?}");
        assert_eq!(m.time(), 1e-3);
    }

    /// A heat step whose solves fail at every step size is redone at a quarter of the step
    /// down to the minimum step, then the communication step fails with the reason at that
    /// step's end and the state is left as it was: seven attempts, from the thermal step
    /// 1e-4 s down to 2.4e-8 s, whose quarter is below the minimum step 1e-8 s.
    #[test]
    fn a_heat_step_that_always_fails_gives_up_below_the_minimum_step() {
        let (m, before, r) = heat_capped(-1.0);
        let e = r.unwrap_err();
        let ModelError::NoConvergence {
            time,
            failure: Failure::ThermalCoupling { passes: 2, .. },
        } = e
        else {
            panic!("{e}");
        };
        // The thermal step 1e-4 s quartered six times (exact in binary), from t = 0.
        assert_eq!(time, 1e-4 * 0.25f64.powi(6), "failed at {time:e} s");
        let s = m.step_stats();
        assert_eq!((s.thermal_rejected, s.thermal_steps), (7, 0), "{s:?}");
        assert!(m.time() == 0.0 && *m.state() == before);
    }

    /// The second stage's deflection predictor: δ + r (δ − δ_prev) with r = h/h_prev capped
    /// at 4, nothing without the elastic model or a previous step; and its undoing (the retry
    /// of a second stage whose extrapolated start did not converge) gives back the step
    /// start's deflection to round-off (1e-15 of it).
    #[test]
    fn the_deflection_predictor_extrapolates_and_is_undone() {
        let mut p = Params {
            n_theta: 16,
            n_z: 4,
            ..Params::default()
        };
        let core = Model::new(p.clone()).unwrap().core;
        let mut st = State::empty();
        st.delta_e = (0..64).map(|c| 1e-7 * (1.0 + c as f64)).collect();
        st.delta_prev = (0..64).map(|c| 1e-7 * (1.0 + c as f64) - 3e-9).collect();
        let start = st.delta_e.clone();
        assert_eq!(predict_deflection(&core, &mut st, 1e-5), None);
        assert_eq!(st.delta_e, start, "no previous step");
        st.h_prev = 2e-5;
        for (h, r) in [(1e-5, 0.5), (1e-3, 4.0)] {
            st.delta_e.clone_from(&start);
            assert_eq!(predict_deflection(&core, &mut st, h), Some(r));
            for c in 0..64 {
                assert_eq!(st.delta_e[c], start[c] + r * (start[c] - st.delta_prev[c]));
            }
            unpredict_deflection(&mut st, r);
            for c in 0..64 {
                assert!(
                    (st.delta_e[c] - start[c]).abs() <= 1e-15 * start[c],
                    "cell {c}"
                );
            }
        }
        p.elastic_on = false;
        let rigid = Model::new(p).unwrap().core;
        st.delta_e.clone_from(&start);
        assert_eq!(predict_deflection(&rigid, &mut st, 1e-5), None);
        assert_eq!(st.delta_e, start, "rigid");
    }

    /// The heat step's size rule, case by case (default maximum 1e9 s).
    #[test]
    fn the_next_heat_step_follows_the_rule() {
        let p = Params::default();
        let next = |h, err, last, proposed| next_heat_step(&p, h, err, last, proposed);
        let h = 0.5;
        assert_eq!(next(h, 0.25, false, h), h * 1.8);
        assert_eq!(next(h, 1e-6, false, h), h * 4.0);
        assert_eq!(next(h, 100.0, false, h), h * 0.2);
        assert_eq!(next(0.5e9, 1e-6, false, 0.5e9), p.max_internal_step);
        // Cut short: the proposal or less, never more.
        assert_eq!(next(0.1 * h, 1e-6, true, h), 0.4 * h);
        assert_eq!(next(0.5 * h, 1e-6, true, h), h);
        // Stretched onto the communication point, or of exactly the proposal: its own
        // estimate, growth included.
        assert_eq!(next(1.005 * h, 1e-6, true, h), 1.005 * h * 4.0);
        assert_eq!(next(h, 0.25, true, h), h * 1.8);
    }

    /// A journal step's landing: on the target when its proposal reaches to within 1 % of it;
    /// short of a heat synchronisation point that may come early when the next step would
    /// cross it and the step ends at or after the earliest allowed end; otherwise through.
    #[test]
    fn a_journal_step_meets_its_target_by_the_landing_rule() {
        let (t, target) = (1.0, 2.0);
        // Reaches the target, or leaves less than 1 % of itself: exact, early or not.
        for early in [None, Some(1.0)] {
            assert_eq!(landing(t, 1.5, target, early), Landing::Exact);
            assert_eq!(landing(t, 0.995, target, early), Landing::Exact);
        }
        // The next step would cross the target (2 h > remaining) and it ends late enough.
        assert_eq!(landing(t, 0.6, target, Some(1.6)), Landing::Early);
        assert_eq!(landing(t, 0.6, target, Some(1.5)), Landing::Early);
        // Ends before the earliest allowed end: through (the next step is cut onto the target).
        assert_eq!(landing(t, 0.6, target, Some(1.7)), Landing::Through);
        // A communication point (no early end): through, then exact.
        assert_eq!(landing(t, 0.6, target, None), Landing::Through);
        // Two more steps fit: through whatever the earliest end.
        assert_eq!(landing(t, 0.5, target, Some(1.0)), Landing::Through);
        assert_eq!(landing(t, 0.4, target, Some(1.0)), Landing::Through);
    }

    /// The heat step taken: its proposal itself when it reached its target (0.1 + 0.2 − 0.1 is
    /// not 0.2 in binary floating point, so the difference of the times would not do), the
    /// difference of the times when it ended early.
    #[test]
    fn the_heat_step_taken_is_the_proposal_or_what_was_covered() {
        let (t0, h) = (0.1, 0.2);
        let target = t0 + h;
        assert_ne!(target - t0, h);
        assert_eq!(heat_step_taken(t0, target, target, h), h);
        assert_eq!(heat_step_taken(t0, 0.25, target, h), 0.25 - t0);
    }

    /// The fixed-step scheme's sub-step after a failure doubles back to the internal step.
    #[test]
    fn a_cut_fixed_step_doubles_back_to_the_internal_step() {
        let h = 5e-5;
        assert_eq!(regrown_step(0.25 * h, h), 0.5 * h);
        assert_eq!(regrown_step(0.5 * h, h), h);
        assert_eq!(regrown_step(0.8 * h, h), h);
        assert_eq!(regrown_step(h, h), h);
    }

    /// The fixed-step scheme integrates a communication step to its end, however short its
    /// last sub-step: two internal steps of 5e-5 s and a sliver of 5e-9 s are three sub-steps
    /// (the loop ends within 1e-12 of the communication step, plus 1e-15 s, of its end, not
    /// within 1e-12 s divided by it).
    #[test]
    fn the_fixed_step_scheme_takes_the_last_sliver() {
        let mut m = Model::new(Params {
            integrator: Integrator::LinearlyImplicit,
            ..rigid_16x4()
        })
        .unwrap();
        m.initialize(0.0, 1000.0).unwrap();
        let inputs = StepInputs {
            speed: 10.0,
            speed_rate: 0.0,
            load: 1000.0,
        };
        m.step(1e-4 + 5e-9, &inputs).unwrap();
        let s = m.step_stats();
        assert_eq!(s.steps_accepted, 3, "{s:?}");
        assert_eq!(m.time(), 1e-4 + 5e-9);
    }

    /// A step's own arguments are refused before anything moves: a step size that is not
    /// positive and finite, and a speed ramp that goes below rest within the step (ω + ω̇ dt
    /// < 0; a ramp to rest exactly is taken).
    #[test]
    fn a_step_refuses_its_bad_arguments() {
        let mut m = Model::new(rigid_16x4()).unwrap();
        m.initialize_at_speed(0.0, 1000.0, 10.0).unwrap();
        let before = m.state.clone();
        let at = |speed: f64, speed_rate: f64| StepInputs {
            speed,
            speed_rate,
            load: 1000.0,
        };
        for dt in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
            let e = m.step(dt, &at(10.0, 0.0)).unwrap_err();
            assert!(
                e.to_string().contains("must be positive and finite"),
                "{dt}: {e}"
            );
        }
        let e = m.step(1e-3, &at(10.0, -10.5e3)).unwrap_err();
        assert!(e.to_string().contains("< 0 within the step"), "{e}");
        assert!(m.state == before);
        m.step(1e-3, &at(10.0, -10e3)).unwrap();
        // Round-off below rest is taken (within 1e-12 of the speed, at least 1e-12 rad/s): an
        // end speed of −5e-12 rad/s from 10 rad/s.
        m.step(1e-3, &at(10.0, -(10.0 + 5e-12) / 1e-3)).unwrap();
    }

    /// At t = 1e13 s the resolution of t is 2^-9 s (1.95 ms): the internal step (5e-5 s) and the
    /// heat step (1e-4 s) no longer advance it, while a communication step of 1 ms still ends
    /// at a later time (t + 1.95 ms). Each scheme refuses the step with the reason instead of
    /// taking steps that do not move the time (the journal's error-controlled steps without the
    /// heat model, the heat step's synchronisation point with it, the fixed step), and the
    /// state is left as it was.
    #[test]
    fn a_step_below_the_resolution_of_the_time_is_refused() {
        let t0 = 1e13;
        assert!(t0 + 5e-5 == t0 && t0 + 1e-4 == t0 && t0 + 1e-3 > t0);
        for (integrator, thermal_on) in [
            (Integrator::Ros2, false),
            (Integrator::Ros2, true),
            (Integrator::LinearlyImplicit, false),
        ] {
            let mut m = Model::new(Params {
                thermal_on,
                integrator,
                ..rigid_16x4()
            })
            .unwrap();
            m.initialize(t0, 1000.0).unwrap();
            let pos = m.state.pos;
            let inputs = StepInputs {
                speed: 10.0,
                speed_rate: 0.0,
                load: 1000.0,
            };
            let e = m.step(1e-3, &inputs).unwrap_err();
            let what = format!("{integrator:?}, heat model {thermal_on}: {e}");
            assert!(
                e.to_string().contains("is below the resolution of t"),
                "{what}"
            );
            assert!(m.time() == t0 && m.state.pos == pos, "{what}");
        }
    }

    /// The journal state of a step is refused when not finite or beyond 1.5 clearances (the
    /// FMU's status "journal outside"), with the time and the eccentricity; 1.5 C itself is
    /// taken. No physical case of the tests reaches it (a load the asperities cannot carry is
    /// refused before any step), so the check is tested by itself.
    #[test]
    fn a_journal_state_beyond_the_bearing_or_not_finite_is_refused() {
        let m = Model::new(Params {
            n_theta: 36,
            n_z: 8,
            ..Params::default()
        })
        .unwrap();
        let c = m.core.params.clearance;
        assert!(check_journal(&m.core, &[1.5 * c, 0.0, 1.0, -1.0], 0.5).is_ok());
        assert!(check_journal(&m.core, &[0.9 * c, 1.2 * c, 0.0, 0.0], 0.5).is_ok());
        // Beyond along y alone: a lost square would not see it.
        let e = check_journal(&m.core, &[0.0, -1.6 * c, 0.0, 0.0], 0.25).unwrap_err();
        match &e {
            ModelError::NoConvergence {
                time,
                failure: Failure::Eccentricity { ratio },
            } => assert!(*time == 0.25 && (ratio - 1.6).abs() < 1e-15, "{e}"),
            other => panic!("{other:?}"),
        }
        assert!(
            e.to_string()
                .contains("journal eccentricity 1.600 exceeds 1.5 clearances"),
            "{e}"
        );
        for k in 0..4 {
            let mut y = [0.1 * c, 0.2 * c, 0.0, 0.0];
            y[k] = f64::NAN;
            let e = check_journal(&m.core, &y, 0.0).unwrap_err();
            assert!(
                matches!(
                    e,
                    ModelError::NoConvergence {
                        failure: Failure::StateNotFinite,
                        ..
                    }
                ),
                "{e}"
            );
        }
    }
}
