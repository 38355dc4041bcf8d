//! The physical limits of the bearing fail cleanly through the FMU: a load it cannot carry, a
//! speed jump from rest to the model's maximum, a long stand-still, a run into thermal seizure.
//! Each either runs on with finite outputs or ends with `fmi2Discard`, a message that says what
//! happened physically, the `status` output a master can read, and the state (outputs, time)
//! of the last good communication point — never NaN outputs, never a hang (each test is timed
//! against a generous bound of its own).

#[path = "common/fmu.rs"]
mod fmu;

use fmu::*;
use journal_bearing::fmi2::abi::*;
use journal_bearing::fmi2::types::*;

/// `status` values (the variable table documents them).
const RUNNING: i32 = 0;
const SEIZURE: i32 = 1;
const LOAD_BEYOND_CAPACITY: i32 = 2;

fn initialised(params: &[(&str, f64)]) -> Fmu {
    let f = Fmu::new();
    f.tiny();
    for (name, v) in params {
        assert_eq!(f.set_param(name, *v), fmi2OK, "{name}");
    }
    f.setup(None);
    assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
    assert_eq!(
        fmi2ExitInitializationMode(f.c),
        fmi2OK,
        "{:?}",
        f.messages()
    );
    assert_eq!(f.status(), RUNNING);
    f
}

/// After a discarded step: the outputs and time of the last good point, finite; terminated.
fn discarded_cleanly(f: &Fmu, before: &[f64], t_before: f64) {
    assert_eq!(f.outputs(), before, "outputs of the last good time");
    assert!(before.iter().all(|x| x.is_finite()));
    let mut t = f64::NAN;
    assert_eq!(
        fmi2GetRealStatus(f.c, fmi2LastSuccessfulTime, &mut t),
        fmi2OK
    );
    assert_eq!(t, t_before);
    let mut term = fmi2False;
    assert_eq!(fmi2GetBooleanStatus(f.c, fmi2Terminated, &mut term), fmi2OK);
    assert_eq!(term, fmi2True);
    assert_eq!(fmi2Terminate(f.c), fmi2OK);
}

#[test]
fn a_load_the_bearing_cannot_carry_is_discarded_with_status_2() {
    let f = initialised(&[]);
    assert_eq!(f.step(0.0, 1e-3), fmi2OK);
    let before = f.outputs();
    // Hardness 1.05 GPa over 2 R L = 192 mm²: 2.0e5 N is the fully plastic capacity.
    assert_eq!(f.set_real(&[EXTERNAL_LOAD], &[5e5]), fmi2OK);
    f.clear();
    assert_eq!(f.step(1e-3, 1e-3), fmi2Discard);
    let msg = f.message_with(fmi2Discard).unwrap();
    assert!(
        msg.contains("exceeds what the bearing can carry") && msg.contains("2.0160e5 N"),
        "{msg}"
    );
    assert_eq!(f.status(), LOAD_BEYOND_CAPACITY);
    discarded_cleanly(&f, &before, 1e-3);
}

#[test]
fn a_speed_jump_from_rest_to_the_maximum_runs_or_ends_cleanly() {
    let f = initialised(&[]);
    let mut t = 0.0;
    let mut before = f.outputs();
    // 1e5 rad/s (about 955,000 rpm) from rest, held.
    assert_eq!(f.set_real(&[SHAFT_SPEED], &[1e5]), fmi2OK);
    for _ in 0..5 {
        f.clear();
        match f.step(t, 1e-3) {
            fmi2OK => {
                t += 1e-3;
                before = f.outputs();
                assert!(before.iter().all(|x| x.is_finite()), "{before:?}");
                assert_eq!(f.status(), RUNNING);
            }
            fmi2Discard => {
                let msg = f.message_with(fmi2Discard).unwrap();
                assert!(msg.contains("fmi2DoStep: the step from"), "{msg}");
                assert_ne!(f.status(), RUNNING, "{msg}");
                discarded_cleanly(&f, &before, t);
                break;
            }
            st => panic!("{st:?} {:?}", f.messages()),
        }
    }
    // Beyond the model's range the step is refused by the model, with the reason.
    let g = initialised(&[]);
    assert_eq!(g.set_real(&[SHAFT_SPEED], &[2e5]), fmi2OK);
    assert_eq!(g.step(0.0, 1e-3), fmi2Discard);
    assert!(g
        .message_with(fmi2Discard)
        .unwrap()
        .contains("beyond 1e5 rad/s"));
    assert_eq!(g.status(), 5);
}

/// Ten seconds at rest under the load (first internal step 1 ms):
/// contact keeps carrying the load, the journal settles instead of drifting, and almost nothing
/// heats: without sliding the only heat is the viscous dissipation of the squeeze flow while
/// the journal settles; asperity friction heat needs sliding. (In the first simulated second
/// the journal settles across the squeeze film's kink, docs/model.md §10: about 2300 steps.)
#[test]
fn a_long_stand_still_stays_put() {
    let f = initialised(&[
        ("solver.internal_step", 1e-3),
        ("solver.thermal_step", 1e-3),
    ]);
    assert_eq!(f.step(0.0, 1.0), fmi2OK, "{:?}", f.messages());
    let first = f.outputs();
    for k in 1..10 {
        assert_eq!(f.step(k as f64, 1.0), fmi2OK, "{:?}", f.messages());
    }
    let last = f.outputs();
    let names: Vec<&str> = journal_bearing::model::OUTPUTS
        .iter()
        .map(|o| o.name)
        .collect();
    let get = |o: &[f64], n: &str| o[names.iter().position(|x| *x == n).unwrap()];
    assert!(last.iter().all(|x| x.is_finite()));
    // The load (1 kN) is carried by contact and film at rest: the two magnitudes add up to it
    // (they are nearly, not exactly, collinear) up to the journal's inertia force m·a in what
    // is left of its vibration on the contact. The error control holds the position to about
    // `solver.atol` (1e-9 m), so that force is bounded by atol times the contact stiffness
    // (~2.2e9 N/m at this point): ~2 N (measured 0.45 N; the fixed 1 ms linearly implicit
    // steps of the old scheme damped the vibration out numerically, to 2.8e-6 of the load).
    let carried = get(&last, "contact_force") + get(&last, "hydrodynamic_force");
    assert!((carried - 1000.0).abs() < 2.0, "carried {carried} N");
    assert!(get(&last, "contact_force") > 0.99 * 1000.0);
    // Squeeze-flow heat only: below 0.01 K; the clearance stays cold to 1 nm.
    assert!(get(&last, "max_temperature") - 313.15 < 1e-2);
    assert!((get(&last, "effective_clearance") - 4e-5).abs() < 1e-9);
    // Settled: over the last 9 s the journal moves less than a thousandth of the clearance.
    for n in ["journal.x", "journal.y"] {
        let d = (get(&last, n) - get(&first, n)).abs();
        assert!(d < 4e-8, "{n} moved {d} m");
    }
    assert_eq!(f.status(), RUNNING);
}

/// The paper's warning (its section 2.2): small clearance, high load, fast start-up seize a
/// bearing. Here: 10 µm clearance, μ_c = 1, an adiabatic housing, isoviscous oil (so the film
/// does not thin out with temperature before the clearance closes) and ten times the Table 5
/// expansion coefficients, at 24 × 4 cells: the effective clearance falls from 10 µm for about
/// 0.12 s, then thermal runaway closes it. The run must end with fmi2Discard, status 1 and a
/// message naming the seizure, the state at the last good time with a clearance still open.
#[test]
fn a_run_into_thermal_seizure_ends_with_status_1() {
    let f = initialised(&[
        ("grid.n_theta", 24.0),
        ("grid.n_z", 4.0),
        ("bearing.clearance", 1e-5),
        ("contact.mu", 1.0),
        ("ambient.heat_transfer_coefficient", 0.0),
        ("model.elastic", 0.0),
        ("oil.beta", 0.0),
        ("bearing.alpha", 1e-4),
        ("journal.alpha", 1e-4),
    ]);
    let rate = 1e4; // rad/s²
    let sigma = 0.2e-6f64.hypot(0.512e-6);
    let names: Vec<&str> = journal_bearing::model::OUTPUTS
        .iter()
        .map(|o| o.name)
        .collect();
    let c_eff = names
        .iter()
        .position(|n| *n == "effective_clearance")
        .unwrap();
    let mut before = f.outputs();
    for k in 0..400 {
        let t = f.time();
        let _ = k;
        assert_eq!(f.set_real(&[SHAFT_SPEED], &[rate * t]), fmi2OK);
        assert_eq!(
            fmi2SetRealInputDerivatives(f.c, &SHAFT_SPEED, 1, &1, &rate),
            fmi2OK
        );
        f.clear();
        match f.step(t, 1e-3) {
            fmi2OK => {
                before = f.outputs();
                assert!(before.iter().all(|x| x.is_finite()));
            }
            fmi2Discard => {
                let msg = f.message_with(fmi2Discard).unwrap();
                assert!(
                    msg.contains("thermal seizure at t = ") && msg.contains("effective clearance"),
                    "{msg}"
                );
                // The threshold is the combined roughness (0.550 µm), not 0.
                let threshold = format!("at or below the {:.3} um the surfaces need", sigma * 1e6);
                assert!(msg.contains(&threshold), "{msg}");
                assert_eq!(f.status(), SEIZURE, "{msg}");
                assert!(
                    t > 0.05,
                    "seized at {t} s: too early to be the clearance closing"
                );
                assert!(
                    before[c_eff] > sigma && before[c_eff] < 0.9e-5,
                    "{}",
                    before[c_eff]
                );
                discarded_cleanly(&f, &before, t);
                return;
            }
            st => panic!("{st:?} at {t} s: {:?}", f.messages()),
        }
    }
    panic!("no seizure within 0.4 s");
}
