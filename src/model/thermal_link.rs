//! The link between the film and the heat model: one thermal step over the pending interval
//! with the heat sources of the current film, then the thermal deformations and the viscosity,
//! iterated with the film solve to the tolerance of paper eq. 28.
#![forbid(unsafe_code)]

use super::coupling::FilmSolver;
use super::error::{failed, Failure, ModelError};
use super::state::{FilmFields, State};
use super::stats::StepStats;
use super::stepping::FIELD_RATE_MAX_STEP;
use super::Core;
use crate::params::Params;
use crate::thermal::{FilmInput, InitialGuess, ThermalModel, ThermalState};

/// The heat model and its coupling buffers: contact heat flux per bore cell, film-mean
/// temperature per cell, shell temperature rise per shell element, journal mean rise per axial
/// cell, and the thermal field at the start of the step.
pub(crate) struct ThermalLink {
    pub model: ThermalModel,
    q_contact: Vec<f64>,
    t_film: Vec<f64>,
    dt_shell: Vec<f64>,
    dt_journal: Vec<f64>,
    start: ThermalState,
    /// The iterate of the eq. 28 iteration while its check pass runs.
    iterate: ThermalState,
    /// The film's fields (ln η, δ_T,B, δ_T,J) as extrapolated to the end of the heat step,
    /// before its temperatures replace them: what the new field rates correct.
    extrapolated: FilmFields,
}

/// Relative residual of the coupled model's heat solves (the standalone model's default is
/// `thermal::SOLVER_TOLERANCE` = 1e-12, at which its energy balance closes to round-off). The
/// right side of a step's solve is its power imbalance, so this bounds a step's energy error at
/// about √n·1e-9 ≈ 2e-7 of the largest power flow on the default grid; the heat step's own
/// error control holds its local error to `solver.thermal_atol` = 2e-3 K against a rise of
/// ~15 K (1e-4), some 500× more. Measured on the 72 × 12 start-up: 31 % fewer BiCGSTAB
/// iterations (6.8 against 9.9 per solve), the same steps, peak temperature within 2e-8 K (1.96e-8 K).
pub(crate) const HEAT_SOLVE_TOLERANCE: f64 = 1e-9;

impl ThermalLink {
    pub fn new(mut model: ThermalModel, n: usize, n_shell: usize, n_z: usize) -> ThermalLink {
        model
            .set_solver_tolerance(HEAT_SOLVE_TOLERANCE)
            .expect("HEAT_SOLVE_TOLERANCE is in the accepted range");
        let start = model.initial_state();
        let iterate = model.initial_state();
        ThermalLink {
            model,
            q_contact: vec![0.0; n],
            t_film: vec![0.0; n],
            dt_shell: vec![0.0; n_shell],
            dt_journal: vec![0.0; n_z],
            start,
            iterate,
            extrapolated: FilmFields {
                ln_eta: vec![0.0; n],
                delta_tb: vec![0.0; n],
                delta_tj: vec![0.0; n_z],
            },
        }
    }
}

/// Viscosity from a film temperature (docs/model.md §8, paper eq. 23).
#[inline]
pub(crate) fn viscosity(p: &Params, t: f64) -> f64 {
    p.oil_viscosity * (p.oil_beta * (t - p.oil_reference_temperature)).exp()
}

/// One backward-Euler heat step of length `dt` from the field at the start of the thermal step
/// (`link.start`) into `st.thermal`, with the heat sources of the film of the last solve; returns
/// the new T_max [K]. `guess`: the first pass of a thermal step starts its solve from a zero
/// increment (so that a restored state steps bit-identically), the passes after it from the
/// increment of the pass before (`Last`: same step, nearly the same heat sources, about 3
/// BiCGSTAB iterations fewer of ~12 at the default grid). A start from the last step's rate,
/// dt·r_prev, was tried and saved nothing: the film cells' quasi-steady temperatures follow the
/// jitter of the heat sources.
fn thermal_solve(
    core: &Core,
    link: &mut ThermalLink,
    solver: &FilmSolver,
    st: &mut State,
    omega: f64,
    dt: f64,
    guess: InitialGuess,
) -> Result<f64, ModelError> {
    let p = &core.params;
    let u = omega * p.journal_radius();
    st.thermal.shell.clone_from(&link.start.shell);
    st.thermal.film.clone_from(&link.start.film);
    st.thermal.journal.clone_from(&link.start.journal);
    for c in 0..link.q_contact.len() {
        link.q_contact[c] = p.contact_mu * solver.film.pc[c] * u;
    }
    let film = FilmInput {
        h: &solver.film.flow.h_flow,
        p: &st.p,
        eta: &st.eta,
        phi_x: &solver.film.flow.phi_x,
        phi_z: &solver.film.flow.phi_z,
        u,
        q_contact: &link.q_contact,
    };
    link.model
        .step_from(&mut st.thermal, &film, dt, guess)
        .map_err(|e| failed(st.time, Failure::ThermalStep(e.to_string())))?;
    Ok(link.model.max_temperature(&st.thermal))
}

/// The fields that follow the temperatures of `st.thermal`: viscosity (eq. 23), bore and
/// journal thermal growth.
fn apply_temperatures(
    core: &Core,
    link: &mut ThermalLink,
    solver: &mut FilmSolver,
    st: &mut State,
) {
    let p = &core.params;
    let thermal = &link.model;
    thermal.film_mean_temperature(&st.thermal, &mut link.t_film);
    thermal.shell_temperature_rise(&st.thermal, &mut link.dt_shell);
    thermal.journal_mean_rise(&st.thermal, &mut link.dt_journal);
    for c in 0..st.eta.len() {
        st.eta[c] = viscosity(p, link.t_film[c]);
    }
    let shell = solver
        .elastic
        .as_mut()
        .expect("shell model built with the thermal model");
    shell.thermal_growth(&link.dt_shell, &mut st.delta_tb);
    let a = p.journal_alpha * p.journal_radius();
    for (d, t) in st.delta_tj.iter_mut().zip(&link.dt_journal) {
        *d = a * t;
    }
}

fn save_start(link: &mut ThermalLink, st: &State) {
    link.start.shell.clone_from(&st.thermal.shell);
    link.start.film.clone_from(&st.thermal.film);
    link.start.journal.clone_from(&st.thermal.journal);
}

/// Fixed-step scheme (journal integrators RK4 and linearly implicit Euler): advances the
/// temperature field over the pending thermal interval with the film of the current solve, then
/// the thermal deformations and the viscosity; iterated with the film solve until the relative
/// change of T_max is within `solver.thermal_tolerance` (paper eq. 28), at least two passes,
/// each pass restarting the thermal step from its initial field.
pub(crate) fn thermal_update(
    core: &Core,
    link: &mut ThermalLink,
    solver: &mut FilmSolver,
    st: &mut State,
    omega: f64,
    stats: &mut StepStats,
) -> Result<(), ModelError> {
    let p = &core.params;
    let dt = st.thermal_pending;
    save_start(link, st);
    let mut t_max_prev = f64::NAN;
    let max_it = p.max_coupling_iterations.max(2);
    for it in 0..max_it {
        let guess = if it == 0 {
            InitialGuess::Zero
        } else {
            InitialGuess::Last
        };
        let t_max = thermal_solve(core, link, solver, st, omega, dt, guess)?;
        stats.thermal_solves += 1;
        apply_temperatures(core, link, solver, st);
        // The film with the new temperatures, viscosity and clearance.
        st.forces = solver.evaluate(core, st, st.pos, st.vel, omega)?;
        stats.thermal_film_solves += 1;
        stats.coupling_passes += u64::from(st.forces.coupling_iterations);
        let change = ((t_max - t_max_prev) / t_max).abs();
        if it > 0 && change <= p.thermal_tolerance {
            st.thermal_pending = 0.0;
            stats.thermal_steps += 1;
            return Ok(());
        }
        t_max_prev = t_max;
    }
    Err(failed(
        st.time,
        Failure::ThermalCoupling {
            passes: max_it as u32,
            tolerance: p.thermal_tolerance,
        },
    ))
}

/// Error-controlled scheme: one heat step over the pending interval `st.thermal_pending`,
/// iterated with the film to paper eq. 28, each pass checked by the pass after it.
///
/// The first pass takes its heat sources from the film of the last solve (the journal
/// integrator's last stage, at the end time of the step); then the viscosity and the thermal
/// growth follow, and the film is solved with them. A check pass repeats the heat step with that
/// film: if T_max moves by no more than `solver.thermal_tolerance` (relative, eq. 28) the
/// iterate before it is kept — its film has just been solved, so outputs and forces belong to
/// the temperatures — else the check becomes the next iterate. One film solve and two heat
/// solves per thermal step when the coupling is weak, as at small steps.
///
/// Returns the scaled local error estimate of the step (≤ 1: within `solver.thermal_atol`;
/// 0 with fixed thermal steps): backward Euler's local error h²/2·T'' with T'' from the divided
/// difference of this step's rate (T − T_start)/h and the last accepted step's rate r_prev,
/// |e| ≈ h/(h + h_prev)·|ΔT − h·r_prev| per unknown, largest over the solids. It sees the heat
/// sources changing over the step (unlike a comparison with two half steps at frozen sources).
/// Nothing of the controller state is changed: [`commit_heat`] does that once accepted.
pub(crate) fn heat_update(
    core: &Core,
    link: &mut ThermalLink,
    solver: &mut FilmSolver,
    st: &mut State,
    omega: f64,
    stats: &mut StepStats,
) -> Result<f64, ModelError> {
    let p = &core.params;
    let dt = st.thermal_pending;
    save_start(link, st);
    let x = &mut link.extrapolated;
    for (l, &e) in x.ln_eta.iter_mut().zip(&st.eta) {
        *l = e.ln();
    }
    x.delta_tb.copy_from_slice(&st.delta_tb);
    x.delta_tj.copy_from_slice(&st.delta_tj);
    let mut t_max = thermal_solve(core, link, solver, st, omega, dt, InitialGuess::Zero)?;
    stats.thermal_solves += 1;
    apply_temperatures(core, link, solver, st);
    let max_it = p.max_coupling_iterations.max(2);
    for _ in 0..max_it {
        st.forces = solver.evaluate(core, st, st.pos, st.vel, omega)?;
        stats.thermal_film_solves += 1;
        stats.coupling_passes += u64::from(st.forces.coupling_iterations);
        swap_fields(&mut link.iterate, &mut st.thermal);
        let t_check = thermal_solve(core, link, solver, st, omega, dt, InitialGuess::Last)?;
        stats.thermal_solves += 1;
        if ((t_check - t_max) / t_check).abs() <= p.thermal_tolerance {
            swap_fields(&mut link.iterate, &mut st.thermal);
            return Ok(if p.thermal_adaptive {
                error_estimate(link, st, dt) / p.thermal_atol
            } else {
                0.0
            });
        }
        t_max = t_check;
        apply_temperatures(core, link, solver, st);
    }
    Err(failed(
        st.time,
        Failure::ThermalCoupling {
            passes: max_it as u32,
            tolerance: p.thermal_tolerance,
        },
    ))
}

fn swap_fields(a: &mut ThermalState, b: &mut ThermalState) {
    std::mem::swap(&mut a.shell, &mut b.shell);
    std::mem::swap(&mut a.film, &mut b.film);
    std::mem::swap(&mut a.journal, &mut b.journal);
}

/// Largest h/(h + h_prev)·|ΔT − h·r_prev| over the solids (shell and journal) [K]. The oil
/// film's own time scale (h²/α of a µm film, ~10 µs) is far below any thermal step: its cells
/// are quasi-steady, tracked by backward Euler's L-stability, and their temperatures follow the
/// solids' and the heat sources of the step; their divided differences would measure the
/// jitter of the sources (contact heat follows the nm motion of the journal), not an error
/// that accumulates.
fn error_estimate(link: &ThermalLink, st: &State, h: f64) -> f64 {
    let w = h / (h + st.h_heat_prev);
    let mut e = 0.0f64;
    for (t, (s, r)) in [
        (
            &st.thermal.shell,
            (&link.start.shell, &st.thermal_rate.shell),
        ),
        (
            &st.thermal.journal,
            (&link.start.journal, &st.thermal_rate.journal),
        ),
    ] {
        for i in 0..t.len() {
            e = e.max((t[i] - s[i] - h * r[i]).abs());
        }
    }
    w * e
}

/// Accepts the heat step of [`heat_update`]: its rate and length become the controller's
/// history, nothing is pending; the film's fields take the rates of this step (their change
/// over it: the extrapolated value's rate corrected by what it missed at the step's end), or,
/// after a step longer than [`FIELD_RATE_MAX_STEP`], are held (rates zero) until the next.
pub(crate) fn commit_heat(link: &ThermalLink, st: &mut State) {
    let h = st.thermal_pending;
    let x = &link.extrapolated;
    let r = &mut st.field_rates;
    if h > FIELD_RATE_MAX_STEP {
        // A long heat step in a settling bearing: the fields are held until the next heat
        // step. Extrapolated, the step-to-step alternation of the explicit journal–heat
        // coupling is amplified by 1 + 2h/h_prev (an alternating sequence continued along its
        // last difference), and past ~2e6 s of a 36 × 8 heat-up it grew into an oscillation
        // that held the heat steps near 1e2–1e3 s (docs/model.md §7).
        r.ln_eta.iter_mut().for_each(|q| *q = 0.0);
        r.delta_tb.iter_mut().for_each(|q| *q = 0.0);
        r.delta_tj.iter_mut().for_each(|q| *q = 0.0);
    } else {
        for c in 0..r.ln_eta.len() {
            r.ln_eta[c] += (st.eta[c].ln() - x.ln_eta[c]) / h;
            r.delta_tb[c] += (st.delta_tb[c] - x.delta_tb[c]) / h;
        }
        for k in 0..r.delta_tj.len() {
            r.delta_tj[k] += (st.delta_tj[k] - x.delta_tj[k]) / h;
        }
    }
    st.fields_time = st.time;
    for (r, (t, s)) in [
        (
            &mut st.thermal_rate.shell,
            (&st.thermal.shell, &link.start.shell),
        ),
        (
            &mut st.thermal_rate.film,
            (&st.thermal.film, &link.start.film),
        ),
        (
            &mut st.thermal_rate.journal,
            (&st.thermal.journal, &link.start.journal),
        ),
    ] {
        for i in 0..r.len() {
            r[i] = (t[i] - s[i]) / h;
        }
    }
    st.h_heat_prev = h;
    st.thermal_pending = 0.0;
}

#[cfg(test)]
mod tests {
    use crate::driver::{run, History};
    use crate::model::{Model, Outputs, StepStats};
    use crate::params::Params;

    /// The first 10 ms of the Table 5 start-up, full model on 36 × 8, the heat solves to
    /// `tol`: BiCGSTAB iterations and the outputs at 10 ms.
    fn heat_up(tol: Option<f64>, integrator: crate::params::Integrator) -> (usize, Outputs) {
        let p = Params {
            n_theta: 36,
            n_z: 8,
            integrator,
            ..Params::default()
        };
        let mut m = Model::new(p).unwrap();
        if let Some(tol) = tol {
            let link = m.ws.thermal.as_mut().expect("thermal model on");
            link.model.set_solver_tolerance(tol).unwrap();
        }
        m.initialize(0.0, 1000.0).unwrap();
        let speed = History::ramp(1000.0 * std::f64::consts::PI / 30.0, 0.1);
        run(
            &mut m,
            &speed,
            &History::constant(1000.0),
            1e-2,
            1e-3,
            |_| {},
        )
        .unwrap();
        let link = m.ws.thermal.as_ref().unwrap();
        (link.model.solver_stats().iterations, *m.outputs())
    }

    /// The film fields' rates an accepted heat step leaves: after a step of at most
    /// FIELD_RATE_MAX_STEP the rate they were extrapolated along, corrected by what that missed
    /// at the step's end ((value − extrapolated)/h on top of the old rate, exact here to
    /// round-off); after a longer step zero (the fields held until the next heat step),
    /// whatever the old rates and the miss.
    #[test]
    fn a_long_heat_step_holds_the_fields_until_the_next() {
        use super::{commit_heat, FIELD_RATE_MAX_STEP};
        let p = Params {
            n_theta: 12,
            n_z: 4,
            ..Params::default()
        };
        let mut m = Model::new(p).unwrap();
        m.initialize(0.0, 1000.0).unwrap();
        let link = m.ws.thermal.as_mut().expect("thermal model on");
        let (old, miss) = ([0.5, 1e-9, 2e-9], [0.25, 1e-9, -3e-9]);
        for (h, held) in [
            (1.0, false),
            (FIELD_RATE_MAX_STEP, false),
            (1.0001 * FIELD_RATE_MAX_STEP, true),
        ] {
            let mut st = m.state.clone();
            let r = &mut st.field_rates;
            r.ln_eta.iter_mut().for_each(|q| *q = old[0]);
            r.delta_tb.iter_mut().for_each(|q| *q = old[1]);
            r.delta_tj.iter_mut().for_each(|q| *q = old[2]);
            let x = &mut link.extrapolated;
            for c in 0..st.eta.len() {
                x.ln_eta[c] = st.eta[c].ln() - miss[0];
                x.delta_tb[c] = st.delta_tb[c] - miss[1];
            }
            for k in 0..st.delta_tj.len() {
                x.delta_tj[k] = st.delta_tj[k] - miss[2];
            }
            st.thermal_pending = h;
            commit_heat(link, &mut st);
            let r = &st.field_rates;
            for (i, rates) in [&r.ln_eta, &r.delta_tb, &r.delta_tj]
                .into_iter()
                .enumerate()
            {
                let want = if held { 0.0 } else { old[i] + miss[i] / h };
                for &q in rates.iter() {
                    assert!(
                        (q - want).abs() <= 1e-12 * want.abs(),
                        "h = {h}, field {i}: {q} against {want}"
                    );
                }
            }
            assert_eq!((st.h_heat_prev, st.thermal_pending), (h, 0.0));
        }
    }

    /// The coupled model's heat solves stop at HEAT_SOLVE_TOLERANCE (1e-9), not at the
    /// standalone model's 1e-12: fewer iterations (measured here 92 against 125), and the
    /// same start-up to far below its own tolerances: the contact force within 1e-6 of the
    /// load, the journal within 1e-6 of the clearance, the peak temperature within 1e-6 K under
    /// ROS2 and within 1e-4 K (thermal_atol / 20) under ROS34PW2, the default. Measured:
    /// ROS2 below 1e-6 K; ROS34PW2 1.2e-5 K, 4.4e-4 N, 2e-12 m, with the same steps in both
    /// runs (56 / 16 journal, 24 / 1 heat steps) and 787 against 792 Reynolds solves: the
    /// heat solves' residual moves the coupled solves' convergence, which ROS34PW2's stages,
    /// further apart than ROS2's, carry further.
    #[test]
    fn the_coupled_heat_solves_stop_at_their_own_tolerance() {
        use crate::params::Integrator;
        for (integrator, dt_max) in [(Integrator::Ros34pw2, 1e-4), (Integrator::Ros2, 1e-6)] {
            let (it_loose, o_loose) = heat_up(None, integrator);
            let (it_tight, o_tight) = heat_up(Some(crate::thermal::SOLVER_TOLERANCE), integrator);
            eprintln!(
                "{integrator:?}: BiCGSTAB iterations: {it_loose} at 1e-9, {it_tight} at 1e-12"
            );
            // The counts are sums over the run's heat solves (measured 92 and 125 under
            // ROS34PW2, 96 and 135 under ROS2; 392 and 528 in the storage order, before the
            // radial-line order of the heat solve): a count that stayed 0 would make the
            // comparison vacuous.
            assert!(it_loose >= 50, "{it_loose}");
            assert!(10 * it_loose <= 8 * it_tight, "{it_loose} vs {it_tight}");
            let dt = (o_loose.max_temperature - o_tight.max_temperature).abs();
            assert!(dt < dt_max, "{integrator:?}: {dt} K");
            assert!((o_loose.contact_force - o_tight.contact_force).abs() < 1e-6 * 1000.0);
            let c = Params::default().clearance;
            assert!((o_loose.journal_x - o_tight.journal_x).abs() < 1e-6 * c);
            assert!((o_loose.journal_y - o_tight.journal_y).abs() < 1e-6 * c);
        }
    }

    /// The Table 5 start-up on 36 × 8 from rest (the full model: rough, elastic, heat), by
    /// the fixed-step scheme: linearly implicit Euler at 2e-5 s, heat steps of 1e-4 s, in
    /// communication steps of 1e-4 s over the speed ramp; `tweak` changes the parameters.
    fn fixed_scheme(tweak: impl Fn(&mut Params)) -> Model {
        let mut p = Params {
            n_theta: 36,
            n_z: 8,
            integrator: crate::params::Integrator::LinearlyImplicit,
            internal_step: 2e-5,
            ..Params::default()
        };
        tweak(&mut p);
        let mut m = Model::new(p).unwrap();
        m.initialize(0.0, 1000.0).unwrap();
        m
    }

    fn ramp_step(m: &mut Model, k: usize) -> Result<(), crate::model::ModelError> {
        let rate = 1000.0 * std::f64::consts::PI / 30.0 / 0.1;
        let inputs = crate::model::StepInputs {
            speed: rate * k as f64 * 1e-4,
            speed_rate: rate,
            load: 1000.0,
        };
        m.step(1e-4, &inputs)
    }

    /// The fixed-step scheme's heat step (paper eq. 28 iterated with the film): one per
    /// thermal step, each of at least two passes (a heat solve and a film solve each), the
    /// viscosity that of the film temperatures it ends with, and a replay from a restored
    /// state bit-identical (each heat step's first solve starts from a zero increment, not
    /// from the last step's).
    #[test]
    fn the_fixed_step_scheme_iterates_each_heat_step() {
        let mut m = fixed_scheme(|_| {});
        for k in 0..5 {
            ramp_step(&mut m, k).unwrap();
        }
        let mid = m.state().clone();
        for k in 5..10 {
            ramp_step(&mut m, k).unwrap();
        }
        let s = *m.total_stats();
        assert_eq!(s.thermal_steps, 10, "{s:?}");
        assert_eq!(s.thermal_solves, s.thermal_film_solves, "{s:?}");
        assert!(s.thermal_solves >= 2 * s.thermal_steps, "{s:?}");
        // The whole work as a snapshot, as `solver_statistics_of_a_short_run_are_pinned` does
        // for the error-controlled scheme (deterministic: a change meant to alter the work
        // updates it): two passes per heat step here, 1e-4 s steps changing T_max by far less
        // than the tolerance after the first.
        let pinned = StepStats {
            steps_accepted: 50,
            steps_rejected: 0,
            steps_failed: 0,
            steps_forced: 0,
            kink_retries: 0,
            reynolds_solves: 148,
            coupling_passes: 141,
            back_substitutions: 1183,
            stiffness_updates: 7,
            thermal_steps: 10,
            thermal_rejected: 0,
            thermal_solves: 20,
            thermal_film_solves: 20,
        };
        assert_eq!(s, pinned);
        let end = m.state().clone();
        assert_eq!(end.thermal_pending, 0.0);
        let p = m.params().clone();
        let link = m.ws.thermal.as_ref().unwrap();
        let mut t_film = vec![0.0; end.eta.len()];
        link.model.film_mean_temperature(&end.thermal, &mut t_film);
        for (c, t) in t_film.iter().enumerate() {
            assert_eq!(end.eta[c], super::viscosity(&p, *t), "cell {c}");
        }
        assert!(end.outputs.max_temperature > p.oil_supply_temperature + 0.05);
        m.set_state(&mid).unwrap();
        for k in 5..10 {
            ramp_step(&mut m, k).unwrap();
        }
        assert_eq!(*m.state(), end, "replayed from the restored state");
    }

    /// [`fixed_scheme`] after one communication step of `dt` [s] of the start-up's ramp.
    fn one_step_from_rest(dt: f64) -> Model {
        let mut m = fixed_scheme(|_| {});
        let rate = 1000.0 * std::f64::consts::PI / 30.0 / 0.1;
        let inputs = crate::model::StepInputs {
            speed: 0.0,
            speed_rate: rate,
            load: 1000.0,
        };
        m.step(dt, &inputs).unwrap();
        m
    }

    /// Within a communication step longer than the thermal step the fixed-step scheme takes a
    /// heat step each time a thermal step's worth of internal steps has passed (five of 2e-5 s,
    /// whose sum may round a little below 1e-4 s: hence the 1e-9 tolerance), not only at the
    /// communication point: 1 ms in one step takes the 10 heat steps of ten 1e-4 s steps.
    #[test]
    fn a_long_communication_step_takes_a_heat_step_every_thermal_step() {
        let m = one_step_from_rest(1e-3);
        let s = *m.total_stats();
        assert_eq!((s.steps_accepted, s.thermal_steps), (50, 10), "{s:?}");
        assert_eq!(m.state().thermal_pending, 0.0);
    }

    /// A communication step shorter than the thermal step ends with a heat step (the field
    /// is advanced at the end of every communication step): 4e-5 s, two internal steps of
    /// 2e-5 s, take one heat step and leave nothing pending.
    #[test]
    fn a_short_communication_step_ends_with_a_heat_step() {
        let m = one_step_from_rest(4e-5);
        let s = *m.total_stats();
        assert_eq!((s.steps_accepted, s.thermal_steps), (2, 1), "{s:?}");
        assert_eq!(m.state().thermal_pending, 0.0);
    }

    /// A heat step whose eq. 28 iteration does not converge within the cap of passes fails
    /// with the reason (tolerance 1e-14, two passes), and the fixed-step scheme, its retries
    /// at a quarter of the step failing alike, gives up below the minimum step.
    #[test]
    fn a_heat_step_beyond_its_pass_cap_fails_with_the_reason() {
        let mut m = fixed_scheme(|p| {
            // Rigid: the cap applies to the load–deformation passes too.
            p.elastic_on = false;
            p.thermal_tolerance = 1e-14;
            p.max_coupling_iterations = 2;
        });
        let e = ramp_step(&mut m, 0).expect_err("refused");
        assert!(
            e.to_string().contains(
                "temperature-viscosity iteration (eq. 28) not within 1.0e-14 after 2 passes"
            ),
            "{e}"
        );
    }
}
