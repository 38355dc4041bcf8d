//! Error-controlled, multi-rate time stepping: accuracy against a fine fixed-step reference
//! (shipped in tests/data), the solver statistics of a fixed short run pinned exactly, steps
//! that grow without bound in steady conditions, and the fixed-step schemes still there.
use journal_bearing::driver::{self, History, Row};
use journal_bearing::model::{Model, StepInputs, StepStats};
use journal_bearing::params::{Integrator, Params};
#[path = "common/reference.rs"]
mod reference;
use reference::{reference, reference_file};
#[path = "common/startup.rs"]
mod common_startup;
use common_startup::{omega_max, run_on, LOAD};

/// The Table 5 start-up (1 kN, 0 -> 1000 rpm in 0.1 s) for `duration` s, outputs every 1 ms.
fn startup(p: Params, duration: f64) -> (Vec<Row>, StepStats) {
    let mut m = Model::new(p).unwrap();
    m.initialize(0.0, LOAD).unwrap();
    let rows = run_on(&mut m, duration, 1e-3);
    (rows, *m.total_stats())
}

fn grid(n_theta: usize, n_z: usize) -> Params {
    Params {
        n_theta,
        n_z,
        ..Params::default()
    }
}

/// The default tolerances against the fine fixed-step reference (internal and thermal step
/// 1e-5 s, eq. 27/28 tolerances 1e-8) on the 72 x 12 grid. Bounds (the accuracy the error
/// control must keep): contact force within 1 % of the load at every output point, lift-off
/// (contact below 1 % of the load) within 1 ms, peak temperature within 0.02 K and its time
/// within 1 ms, journal orbit within 1 % of the clearance at every output point.
#[test]
fn default_tolerances_reproduce_the_fine_fixed_step_reference() {
    let p = grid(72, 12);
    let c = p.clearance;
    let (rows, stats) = startup(p, 0.1);
    let r = reference();
    assert_eq!(rows.len(), r.len());
    let (mut worst_f, mut worst_orbit) = (0.0f64, 0.0f64);
    for (a, b) in rows.iter().zip(&r) {
        assert!((a.time - b[0]).abs() < 1e-12, "{} vs {}", a.time, b[0]);
        let df = (a.outputs.contact_force - b[3]).abs();
        let dx =
            ((a.outputs.journal_x - b[1]).powi(2) + (a.outputs.journal_y - b[2]).powi(2)).sqrt();
        worst_f = worst_f.max(df);
        worst_orbit = worst_orbit.max(dx);
        assert!(
            df <= 0.01 * LOAD,
            "t {}: contact force off by {df} N",
            a.time
        );
        assert!(dx <= 0.01 * c, "t {}: orbit off by {dx} m", a.time);
    }
    let lift = |f: &dyn Fn(usize) -> f64| (0..r.len()).find(|&i| f(i) < 0.01 * LOAD).unwrap();
    let (l_new, l_ref) = (lift(&|i| rows[i].outputs.contact_force), lift(&|i| r[i][3]));
    assert!(
        (rows[l_new].time - r[l_ref][0]).abs() <= 1e-3 + 1e-12,
        "lift-off {} vs {} s",
        rows[l_new].time,
        r[l_ref][0]
    );
    let peak = |f: &dyn Fn(usize) -> f64| {
        (0..r.len()).fold((0, f64::MIN), |a, i| if f(i) > a.1 { (i, f(i)) } else { a })
    };
    let (i_new, t_new) = peak(&|i| rows[i].outputs.max_temperature);
    let (i_ref, t_ref) = peak(&|i| r[i][4]);
    assert!((t_new - t_ref).abs() <= 0.02, "peak {t_new} vs {t_ref} K");
    assert!(
        (rows[i_new].time - r[i_ref][0]).abs() <= 1e-3 + 1e-12,
        "peak at {} vs {} s",
        rows[i_new].time,
        r[i_ref][0]
    );
    println!(
        "worst contact force {worst_f:.3} N, orbit {:.3} % C, peak {t_new:.4} vs {t_ref:.4} K; {stats:?}",
        100.0 * worst_orbit / c
    );
}

/// The Proelss case B preset (17.5 kN on a 100 mm shaft, run up to 4000 rpm in 5 s) with its
/// own velocity tolerance (5e-10 m/s, the preset's `solver.atol_velocity`) against the tight
/// reference tests/data/reference_prolss_b_36x8.csv (its header: 1/1000 and tighter of the
/// defaults), 36 x 8 grid, the first 20 ms: contact force within 1 % of the load at every
/// output point, the accuracy the error control must keep (as for Table 5 above). Measured
/// 0.73 %; at the default 1e-7 m/s the error is 21.7 % and at 1e-9 m/s 1.39 %, so the test
/// fails if the preset loses its tolerance (README, Time stepping, "Tolerances for bearings
/// larger than Table 5's").
#[test]
fn the_proelss_b_preset_holds_the_contact_force_with_its_velocity_tolerance() {
    let case = journal_bearing::presets::Case::builtin("prolss-b").unwrap();
    let mut p = case.params().unwrap();
    assert_eq!(p.atol_velocity, 5e-10, "the preset's tolerance");
    p.n_theta = 36;
    p.n_z = 8;
    let run = &case.run;
    let mut m = Model::new(p).unwrap();
    m.initialize(0.0, run.load).unwrap();
    let speed = History::ramp(run.rpm * std::f64::consts::PI / 30.0, run.ramp);
    let rows = driver::run(
        &mut m,
        &speed,
        &History::constant(run.load),
        0.02,
        run.step,
        |_| {},
    )
    .unwrap();
    let r = reference_file("reference_prolss_b_36x8.csv");
    assert_eq!(rows.len(), r.len());
    let mut worst = 0.0f64;
    for (a, b) in rows.iter().zip(&r) {
        assert!((a.time - b[0]).abs() < 1e-12, "{} vs {}", a.time, b[0]);
        let df = (a.outputs.contact_force - b[3]).abs();
        worst = worst.max(df);
        assert!(
            df <= 0.01 * run.load,
            "t {}: contact force off by {df} N ({:.2} % of the load)",
            a.time,
            100.0 * df / run.load
        );
    }
    println!(
        "worst contact force error {:.3} % of the load; {:?}",
        100.0 * worst / run.load,
        m.total_stats()
    );
}

/// Exact solver statistics of a fixed short run (36 x 8 full model, the first 5 ms of the
/// start-up in 1 ms communication steps), under the default integrator (ROS34PW2) and under
/// ROS2: any change of the step-size control, the heat model's steps, the eq. 27/28
/// iterations or the stiffness refresh shows here. Update the numbers only with a change that
/// is meant to alter the work (and say so in the commit). This early contact phase is where
/// ROS34PW2 costs more than ROS2 (three stage solves a step, its steps no longer than ROS2's
/// while the contact sets change); over the whole start-up it costs less (README, Time
/// stepping).
#[test]
fn solver_statistics_of_a_short_run_are_pinned() {
    let (_, stats) = startup(grid(36, 8), 5e-3);
    assert_eq!(
        stats,
        StepStats {
            steps_accepted: 41,
            steps_rejected: 12,
            steps_failed: 0,
            steps_forced: 0,
            kink_retries: 1,
            reynolds_solves: 561,
            coupling_passes: 548,
            back_substitutions: 4734,
            stiffness_updates: 15,
            thermal_steps: 14,
            thermal_rejected: 0,
            thermal_solves: 29,
            thermal_film_solves: 15,
        }
    );
    let ros2 = Params {
        integrator: Integrator::Ros2,
        ..grid(36, 8)
    };
    let (_, stats) = startup(ros2, 5e-3);
    assert_eq!(
        stats,
        StepStats {
            steps_accepted: 49,
            steps_rejected: 3,
            steps_failed: 0,
            steps_forced: 0,
            kink_retries: 1,
            reynolds_solves: 259,
            coupling_passes: 255,
            back_substitutions: 2232,
            stiffness_updates: 9,
            thermal_steps: 16,
            thermal_rejected: 0,
            thermal_solves: 32,
            thermal_film_solves: 16,
        }
    );
}

/// The squeeze film's kink: on the 8 x 2 grid (rigid, isothermal) the journal at rest in
/// contact presses, in the first milliseconds of the start-up, into a film cell that is
/// cavitated at the step start, where the damping is about six orders of magnitude above the
/// start's (measured: 2e3 against 9e9 N s/m). Under ROS2, without the retry of a rejected step
/// with its last stage's damping, the controller held the steps near 0.1 µs: 46 177 accepted
/// and 22 513 rejected steps for these 4 ms (measured with the retry switched off); with it
/// 2901 accepted (31 retries). ROS34PW2, the default, takes 3040 here without a retry (its
/// rejected steps' last stages stay below the retry's ratio; its retries happen elsewhere, e.g.
/// one in the 72 x 12 start-up). The bound of 10 000 steps sits between. Accuracy: the journal
/// centre at every output point within 4 solver.atol (4e-9 m, 1e-4 of the clearance) of a run
/// at tolerances x 0.01 of the same integrator. The error control holds each step's local
/// position error to about atol; over these 4 ms the global error measured 1.56 atol (ROS2)
/// with the retry and 0.3 atol without it (its 46 177 micro-steps are each far more accurate
/// than asked), 0.26 atol under ROS34PW2, so a retry that bought its speed with a few times
/// more error fails here.
#[test]
fn the_squeeze_film_kink_costs_no_micro_steps() {
    let tiny = |scale: f64, integrator: Integrator| {
        let d = Params::default();
        Params {
            n_theta: 8,
            n_z: 2,
            n_r_shell: 1,
            n_film: 1,
            n_r_journal: 1,
            elastic_on: false,
            thermal_on: false,
            integrator,
            rtol: d.rtol * scale,
            atol: d.atol * scale,
            atol_velocity: d.atol_velocity * scale,
            ..d
        }
    };
    for integrator in [Integrator::Ros2, Integrator::Ros34pw2] {
        let (rows, stats) = startup(tiny(1.0, integrator), 4e-3);
        let (fine, fine_stats) = startup(tiny(0.01, integrator), 4e-3);
        if integrator == Integrator::Ros2 {
            assert!(stats.kink_retries >= 1, "{stats:?}");
        }
        assert!(stats.steps_accepted < 10_000, "{integrator:?}: {stats:?}");
        let atol = Params::default().atol;
        for (r, f) in rows.iter().zip(&fine) {
            let dx = r.outputs.journal_x - f.outputs.journal_x;
            let dy = r.outputs.journal_y - f.outputs.journal_y;
            let d = dx.hypot(dy);
            assert!(
                d <= 4.0 * atol,
                "{integrator:?}, t = {} s: {:.2} atol from the fine run",
                r.time,
                d / atol
            );
        }
        println!("{integrator:?}: {stats:?}\nfine: {fine_stats:?}");
    }
}

/// The heat model's own step: with the error-controlled thermal step the 5 ms run takes fewer
/// thermal steps than the fixed 1e-4 s step (50 here) while every communication point still
/// ends with the heat advanced to it.
#[test]
fn thermal_steps_follow_their_error_estimate() {
    let (rows_a, adaptive) = startup(grid(36, 8), 5e-3);
    let fixed_p = Params {
        thermal_adaptive: false,
        ..grid(36, 8)
    };
    let (rows_f, fixed) = startup(fixed_p, 5e-3);
    assert_eq!(fixed.thermal_steps, 50, "{fixed:?}");
    assert!(adaptive.thermal_steps < fixed.thermal_steps, "{adaptive:?}");
    // Both heat up alike (within the thermal tolerance's accumulated effect).
    let (a, f) = (
        rows_a.last().unwrap().outputs.max_temperature,
        rows_f.last().unwrap().outputs.max_temperature,
    );
    assert!((a - f).abs() < 0.02, "{a} vs {f}");
}

/// A heat step whose error estimate exceeds 1 is redone, journal steps included, with a
/// smaller step: the first 10 ms of the 36 x 8 start-up reject one (measured: 1, with 24
/// accepted; the 5 ms of the pinned run none), and each communication point still ends with
/// the heat advanced to it.
#[test]
fn a_heat_step_beyond_its_tolerance_is_redone() {
    let mut m = Model::new(grid(36, 8)).unwrap();
    m.initialize(0.0, LOAD).unwrap();
    run_on(&mut m, 1e-2, 1e-3);
    let s = *m.total_stats();
    assert!(s.thermal_rejected >= 1, "{s:?}");
    assert_eq!(m.state().thermal_pending, 0.0);
}

/// A heat step that cannot meet its tolerance above the minimum step fails the communication
/// step with the reason, the state as it was: at the smallest admissible thermal_atol (1e-9 K)
/// and a minimum step of 1e-5 s the first heat step (1e-4 s) is rejected and shrunk by the
/// rule's 0.2 twice, to 4e-6 s < 1e-5 s.
#[test]
fn a_heat_step_below_the_minimum_step_fails_with_the_reason() {
    let p = Params {
        thermal_atol: 1e-9,
        internal_step: 1e-5,
        min_internal_step: 1e-5,
        ..grid(36, 8)
    };
    let mut m = Model::new(p).unwrap();
    m.initialize(0.0, LOAD).unwrap();
    let before = m.state().clone();
    let inputs = StepInputs {
        speed: 0.0,
        speed_rate: omega_max() / 0.1,
        load: LOAD,
    };
    let e = m.step(1e-3, &inputs).unwrap_err();
    assert!(
        e.to_string()
            .contains("thermal step rejected at the minimum step"),
        "{e}"
    );
    let s = m.step_stats();
    assert!(s.thermal_rejected == 2 && s.thermal_steps == 0, "{s:?}");
    assert!(*m.state() == before);
}

/// The fixed-step schemes remain: RK4 (at a step below its stability limit in the squeeze
/// film) and the linearly implicit Euler at the internal step; one accepted step per internal
/// step, and both agree with the error-controlled run on the contact force.
#[test]
fn fixed_step_integrators_remain_available() {
    let run = |integrator: Integrator, h: f64| {
        let p = Params {
            integrator,
            elastic_on: false,
            thermal_on: false,
            internal_step: h,
            ..grid(36, 8)
        };
        let mut m = Model::new(p).unwrap();
        m.initialize(0.0, LOAD).unwrap();
        let rate = omega_max() / 0.1;
        for k in 0..2 {
            let t = k as f64 * 1e-4;
            m.step(
                1e-4,
                &StepInputs {
                    speed: rate * t,
                    speed_rate: rate,
                    load: LOAD,
                },
            )
            .unwrap();
        }
        (m.outputs().contact_force, *m.total_stats())
    };
    let (f_rk4, s_rk4) = run(Integrator::Rk4, 2e-6);
    let (f_li, s_li) = run(Integrator::LinearlyImplicit, 2e-5);
    let (f_ros, s_ros) = run(Integrator::Ros2, 2e-5);
    assert_eq!(s_rk4.steps_accepted, 100, "{s_rk4:?}");
    assert_eq!(s_li.steps_accepted, 10, "{s_li:?}");
    // RK4 is explicit: four film solves a step (three stages and the step's end; the first
    // stage is the last end's), no stiffness (measured: 402 solves, 4 x 100 and a fresh start
    // in each communication step). The linearly implicit Euler refreshes its lagged stiffness
    // and solves the film about once a step (measured: 13 solves, 2 stiffness updates).
    assert!(
        s_rk4.stiffness_updates == 0
            && s_rk4.reynolds_solves >= 400
            && s_rk4.coupling_passes == s_rk4.reynolds_solves,
        "{s_rk4:?}"
    );
    assert!(
        s_li.stiffness_updates > 0 && s_li.reynolds_solves < 40,
        "{s_li:?}"
    );
    assert!(s_ros.steps_accepted >= 2, "{s_ros:?}");
    for f in [f_rk4, f_li] {
        assert!((f - f_ros).abs() < 0.01 * LOAD, "{f} vs {f_ros} N");
    }
}

/// At the minimum step a step is taken whatever its error estimate, counted as forced, and the
/// next is not proposed below the minimum: with tolerances no step can meet (the smallest admissible, 1e-12 relative and 1e-15 m, m/s) and the minimum step equal to the internal step (1e-5 s), 1 ms of the start-up
/// (16 x 4, rigid, isothermal) takes exactly 100 steps, all forced, none rejected. (Before the
/// proposal was bounded below, each forced step's estimate shrank the next one by up to 5:
/// ever smaller forced steps.)
#[test]
fn steps_at_the_minimum_are_forced_and_stay_there() {
    let p = Params {
        n_theta: 16,
        n_z: 4,
        elastic_on: false,
        thermal_on: false,
        rtol: 1e-12,
        atol: 1e-15,
        atol_velocity: 1e-15,
        internal_step: 1e-5,
        min_internal_step: 1e-5,
        ..Params::default()
    };
    let (_, s) = startup(p, 1e-3);
    assert_eq!(
        (
            s.steps_accepted,
            s.steps_forced,
            s.steps_rejected,
            s.steps_failed
        ),
        (100, 100, 0, 0),
        "{s:?}"
    );
}

/// Heat-up at constant speed (36 x 8 full model, 1 kN, 1000 rpm from its steady isothermal
/// start) for `duration` s in communication steps of `step` s: the outputs at each
/// communication point and the solver statistics.
fn heat_up(duration: f64, step: f64) -> (Vec<Row>, StepStats) {
    let mut m = Model::new(grid(36, 8)).unwrap();
    m.initialize_at_speed(0.0, LOAD, omega_max()).unwrap();
    let rows = driver::run(
        &mut m,
        &History::constant(omega_max()),
        &History::constant(LOAD),
        duration,
        step,
        |_| {},
    )
    .unwrap();
    (rows, *m.total_stats())
}

/// The multi-rate link extrapolates the film's heat-model fields (viscosity, bore and journal
/// thermal growth) along their last heat step's rates between heat steps. Without it each heat
/// step's end changed them by the whole step's change at once, the journal had to follow a
/// jump to its new equilibrium, and the steps after every heat step fell back to ~10 µs.
/// And the fields' force rate in the Rosenbrock stages (`model::stepping`): without ∂F/∂t of
/// the fields' drift the embedded first-order solution of a step stays behind the drift (the
/// stiff film holds it) and the error estimate is about half the step's displacement, so the
/// journal's steps were held to ~0.1 s whatever the tolerance allowed; with it they end on the
/// heat steps.
/// Measured on this run (10 s of heat-up, 2.85 K, at 1000 rpm in 1 s communication steps)
/// under ROS2, the default integrator then (the default now, ROS34PW2 up to 10 ms steps and
/// ROS2 above, takes 84 / 0 steps and 571 Reynolds solves):
/// 708 / 522 journal steps accepted / rejected without the extrapolation (switched off by
/// hand), 186 / 8 with it, 92 / 3 with it and the fields' force rate (526 Reynolds solves;
/// with the rate switched off by hand, `FIELD_RATE_MAX_STEP` = 0: 187 / 9 and 773). The bound
/// of 130 steps in all fails without either mechanism.
/// And a heat step cut short by a communication point keeps its proposal instead of growing
/// from its own small error: growing made the first heat step of every communication step
/// fail (7 rejected heat steps here, measured with the growth; 0 without it, 1 with the
/// fields' force rate; bound 2).
/// Accuracy: the same run in 0.1 s communication steps (every heat step ends on one, so ten
/// times more ends) agrees at every whole second to within 8 solver.atol (8e-9 m, 2e-4 of the
/// clearance; measured 4.4e-10 m with the fields' force rate, 1.7e-9 m before it, and 1.8e-8 m
/// without the extrapolation; 6.3e-10 m under the default integrator) and 0.01 K, 5
/// solver.thermal_atol, 0.35 % of the rise (measured 3.9e-3 K, 5.1e-3 K before the force rate,
/// 2.0e-3 K without the extrapolation; 3.7e-3 K under the default integrator).
#[test]
fn heat_model_fields_are_extrapolated_between_heat_steps() {
    let (rows, stats) = heat_up(10.0, 1.0);
    let steps = stats.steps_accepted + stats.steps_rejected;
    assert!(steps <= 130, "{stats:?}");
    // The default integrator's steps above 10 ms are ROS2 steps (`ROS34PW2_MAX_STEP`): 571
    // Reynolds solves here (84 / 0 steps), 765 with ROS34PW2 for every step (78 / 0); ROS2
    // alone 526. The bound sits between the first two.
    assert!(stats.reynolds_solves <= 650, "{stats:?}");
    assert!(stats.thermal_rejected <= 2, "{stats:?}");
    let (fine, _) = heat_up(10.0, 0.1);
    let p = grid(36, 8);
    let (mut dx, mut dt) = (0.0f64, 0.0f64);
    for r in &rows {
        let f = fine
            .iter()
            .find(|f| (f.time - r.time).abs() < 1e-9)
            .expect("the fine run has every whole second");
        let (a, b) = (&r.outputs, &f.outputs);
        let (ex, et) = (
            (a.journal_x - b.journal_x).hypot(a.journal_y - b.journal_y),
            (a.max_temperature - b.max_temperature).abs(),
        );
        // Compared point by point: a fold of f64::max would skip a NaN.
        assert!(
            ex <= 8.0 * p.atol,
            "t = {}: orbit differs by {ex:e} m",
            r.time
        );
        assert!(
            et <= 5.0 * p.thermal_atol,
            "t = {}: T_max differs by {et:e} K",
            r.time
        );
        dx = dx.max(ex);
        dt = dt.max(et);
    }
    eprintln!("1 s against 0.1 s communication steps: orbit {dx:e} m, peak temperature {dt:e} K");
    // The run heats up as measured (2.85 K), so that there is something to extrapolate.
    let rise = rows.last().unwrap().outputs.max_temperature - rows[0].outputs.max_temperature;
    assert!((2.5..3.2).contains(&rise), "heat-up of {rise} K");
}

/// The statistics of the last step and their running total: after three communication steps of
/// the start-up (36 x 8) the total is the sum of the three steps' own statistics, each of which
/// did work; the Reynolds solver's counters agree with them.
#[test]
fn step_statistics_add_up_to_the_total() {
    let mut m = Model::new(grid(36, 8)).unwrap();
    m.initialize(0.0, LOAD).unwrap();
    let mut sum = StepStats::default();
    for s in 0..3 {
        let t = s as f64 * 1e-3;
        let inputs = StepInputs {
            speed: omega_max() * t / 0.1,
            speed_rate: omega_max() / 0.1,
            load: LOAD,
        };
        m.step(1e-3, &inputs).unwrap();
        let last = *m.step_stats();
        assert!(
            last.steps_accepted > 0 && last.reynolds_solves > 0,
            "{last:?}"
        );
        sum += last;
    }
    assert_eq!(*m.total_stats(), sum);
    // The Reynolds solver's own counters since the model was built (its initial equilibrium
    // included): every solve factorises once at least, and every factorisation is used.
    // The film of the last solve, cell by cell as the state gives it.
    assert_eq!(m.film().len(), m.grid().len());
    for c in 0..m.grid().len() {
        assert!(
            (m.film()[c] - m.film_of_state(c).h).abs() < 1e-12,
            "cell {c}"
        );
    }
    let (factorizations, back_substitutions) = m.reynolds_counts();
    assert!(
        factorizations >= sum.reynolds_solves,
        "{factorizations} factorisations"
    );
    assert!(
        back_substitutions >= factorizations,
        "{back_substitutions} back-substitutions"
    );
}

/// A failed solve of a ROS34PW2 step hands the rest of the way to the synchronisation point to
/// ROS2 (`model::stepping`): ROS34PW2's stage points reach further from a step's start than
/// ROS2's, into states where the load–deformation iteration may not converge. The 8 x 2 full
/// model (the session of examples/fmi_session.rs: 1 ms communication steps of a start-up at
/// 1e4 rad/s²) discarded its second communication step without the fallback (a stage's eq. 27
/// iteration at 200 iterations, again at every quartered step: measured), and takes it with
/// the fallback (13 failed steps, 164 accepted; ROS2 alone: 1 failed). The third step, from
/// where the second ended, ran into 4400 failed steps without it.
#[test]
fn a_failed_ros34pw2_solve_falls_back_to_ros2() {
    let p = Params {
        n_theta: 8,
        n_z: 2,
        n_r_shell: 1,
        n_film: 1,
        n_r_journal: 1,
        internal_step: 1e-4,
        ..Params::default()
    };
    assert_eq!(p.integrator, Integrator::Ros34pw2);
    let mut m = Model::new(p).unwrap();
    m.initialize(0.0, LOAD).unwrap();
    let mut failed = 0;
    for k in 0..3 {
        let inputs = StepInputs {
            speed: 10.0 * k as f64,
            speed_rate: 1e4,
            load: LOAD,
        };
        m.step(1e-3, &inputs)
            .unwrap_or_else(|e| panic!("communication step {k}: {e}"));
        failed += m.step_stats().steps_failed;
    }
    // The fallback was needed: the run has failed steps.
    assert!(failed > 0, "{:?}", m.total_stats());
}
