//! Bad parameters, exhaustively: every parameter of the variable table set, through the FMI
//! function of its type, to NaN, +∞, −∞, 0, a negative value, 1e300 and 1e-300 (Integer: 0,
//! −1, i32::MAX, i32::MIN; Boolean: 2, −1, i32::MAX besides fmi2True/fmi2False). Each value is
//! either refused at once (`fmi2Error`, a logged message naming the parameter and its
//! admissible range, the old value kept) or admissible: then `fmi2ExitInitializationMode`
//! refuses it with a message naming the parameter (a relation to another parameter) or the
//! model initialises and a step runs with finite outputs. After a refusal a valid value is set
//! and the run goes on. And the `min`/`max` that `modelDescription.xml` declares are the bounds
//! the code enforces, value by value.
//!
//! Tiny grid, full model (elastic and thermal on) so that every parameter is used.

#[path = "common/fmu.rs"]
mod fmu;

use fmu::*;
use journal_bearing::fmi2::abi::*;
use journal_bearing::fmi2::machine::MState;
use journal_bearing::fmi2::vars;
use journal_bearing::params::{Kind, ParamDef, PARAMS};

/// An instance on the tiny grid, in initialisation mode.
fn in_init() -> Fmu {
    let f = Fmu::new();
    f.tiny();
    f.setup(None);
    assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
    f.clear();
    f
}

/// The parameter's value as read back through the FMI function of its type.
fn read(f: &Fmu, p: &ParamDef) -> f64 {
    let v = vars::by_name(p.name).unwrap().vr;
    match p.kind {
        Kind::Real => f.get_real(&[v]).unwrap()[0],
        Kind::Integer => {
            let mut x = 0;
            assert_eq!(fmi2GetInteger(f.c, &v, 1, &mut x), fmi2OK);
            x as f64
        }
        Kind::Boolean => {
            let mut x = 0;
            assert_eq!(fmi2GetBoolean(f.c, &v, 1, &mut x), fmi2OK);
            x as f64
        }
    }
}

/// The bad values tried for a parameter, with their names.
fn bad_values(p: &ParamDef, start: f64) -> Vec<(String, f64)> {
    match p.kind {
        Kind::Real => {
            let neg = if start != 0.0 { -start.abs() } else { -1.0 };
            [
                ("NaN", f64::NAN),
                ("+inf", f64::INFINITY),
                ("-inf", f64::NEG_INFINITY),
                ("0", 0.0),
                ("negative", neg),
                ("1e300", 1e300),
                ("1e-300", 1e-300),
            ]
            .iter()
            .map(|(n, v)| (n.to_string(), *v))
            .collect()
        }
        // NaN and ±∞ cannot be passed as an fmi2Integer; 1e300 and 1e-300 become i32::MAX and 0.
        Kind::Integer => [
            ("0", 0.0),
            ("-1", -1.0),
            ("i32::MAX", 2147483647.0),
            ("i32::MIN", -2147483648.0),
        ]
        .iter()
        .map(|(n, v)| (n.to_string(), *v))
        .collect(),
        Kind::Boolean => [("2", 2.0), ("-1", -1.0), ("i32::MAX", 2147483647.0)]
            .iter()
            .map(|(n, v)| (n.to_string(), *v))
            .collect(),
    }
}

/// The admissible range as the refusal message states it.
fn range_text(p: &ParamDef) -> String {
    p.range_text()
}

/// Initialises and runs one step; the outputs must be finite.
fn runs_on(f: &Fmu, what: &str) {
    assert_eq!(
        fmi2ExitInitializationMode(f.c),
        fmi2OK,
        "{what}: {:?}",
        f.messages()
    );
    let st = f.step(0.0, 1e-3);
    assert_eq!(st, fmi2OK, "{what}: step {:?}", f.messages());
    let out = f.outputs();
    assert!(out.iter().all(|x| x.is_finite()), "{what}: {out:?}");
}

#[test]
fn every_parameter_refuses_bad_values_with_its_name_and_range() {
    let mut refused_at_set = 0;
    let mut refused_at_init = 0;
    let mut admissible = 0;
    // Every failing case is collected, so that one run lists them all.
    let mut failures: Vec<String> = Vec::new();
    for p in PARAMS {
        let start = vars::by_name(p.name).unwrap().start.unwrap();
        for (label, v) in bad_values(p, start) {
            let what = format!("{} = {label}", p.name);
            let f = in_init();
            let before = read(&f, p);
            let st = f.set_param(p.name, v);
            if st == fmi2Error {
                // Refused at once: named, with the range, the old value kept.
                let msg = f.message_with(fmi2Error).unwrap_or_default();
                if !(msg.contains(p.name) && msg.contains(&range_text(p))) {
                    failures.push(format!(
                        "{what}: the message must name the parameter and its range {}: {msg}",
                        range_text(p)
                    ));
                } else if f.state() != MState::Error || read(&f, p).to_bits() != before.to_bits() {
                    failures.push(format!("{what}: refused but the value changed"));
                }
                refused_at_set += 1;
                continue;
            }
            if st != fmi2OK || read(&f, p) != v {
                failures.push(format!("{what}: set returned {st:?}, read {}", read(&f, p)));
                continue;
            }
            let st = fmi2ExitInitializationMode(f.c);
            if st == fmi2Error {
                // A relation to other parameters: the message names this one.
                let msg = f.message_with(fmi2Error).unwrap_or_default();
                if !msg.contains(p.name) {
                    failures.push(format!(
                        "{what}: refused at initialisation without naming it: {msg}"
                    ));
                }
                refused_at_init += 1;
                continue;
            }
            if st != fmi2OK {
                failures.push(format!("{what}: initialisation {st:?} {:?}", f.messages()));
                continue;
            }
            let st = f.step(0.0, 1e-3);
            if st != fmi2OK || !f.outputs().iter().all(|x| x.is_finite()) {
                failures.push(format!(
                    "{what}: admissible, but the step gave {st:?} {:?}",
                    f.message_with(fmi2Discard)
                ));
                continue;
            }
            admissible += 1;
        }
        // After refusals: a valid value is set and the run goes on.
        let f = in_init();
        let _ = f.set_param(p.name, f64::NAN);
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        f.tiny();
        f.setup(None);
        assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
        assert_eq!(f.set_param(p.name, start), fmi2OK, "{}", p.name);
        runs_on(&f, p.name);
    }
    eprintln!(
        "{} parameters: {refused_at_set} values refused at set, {refused_at_init} at \
         initialisation, {admissible} admissible and run",
        PARAMS.len()
    );
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert!(refused_at_set > 5 * PARAMS.len(), "{refused_at_set}");
}

/// The `min`/`max` of each parameter in the committed modelDescription.xml, by name.
fn declared_bounds() -> Vec<(String, Option<f64>, Option<f64>)> {
    use quick_xml::events::Event;
    let xml = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/modelDescription.xml"
    ))
    .unwrap();
    let mut reader = quick_xml::Reader::from_str(&xml);
    let mut out = Vec::new();
    let mut name: Option<String> = None;
    loop {
        match reader.read_event().unwrap() {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let attr = |key: &[u8]| {
                    e.attributes()
                        .flatten()
                        .find(|a| a.key.as_ref() == key)
                        .map(|a| a.unescape_value().unwrap().into_owned())
                };
                match e.name().as_ref() {
                    b"ScalarVariable" => name = attr(b"name"),
                    b"Real" | b"Integer" | b"Boolean" => {
                        if let Some(n) = name.take() {
                            let num = |k: &[u8]| attr(k).map(|s| s.parse::<f64>().unwrap());
                            out.push((n, num(b"min"), num(b"max")));
                        }
                    }
                    _ => {}
                }
            }
            _ => {}
        }
    }
    out
}

/// Just below / above a bound (a whole number away for integers).
fn below(p: &ParamDef, x: f64) -> f64 {
    match p.kind {
        Kind::Real => x - x.abs().max(1e-300) * 1e-9,
        _ => x - 1.0,
    }
}
fn above(p: &ParamDef, x: f64) -> f64 {
    match p.kind {
        Kind::Real => x + x.abs().max(1e-300) * 1e-9,
        _ => x + 1.0,
    }
}

#[test]
fn declared_min_and_max_are_the_enforced_bounds() {
    let declared = declared_bounds();
    for p in PARAMS {
        let (_, min, max) = declared
            .iter()
            .find(|(n, _, _)| n == p.name)
            .unwrap_or_else(|| panic!("{} not in modelDescription.xml", p.name));
        if p.kind == Kind::Boolean {
            assert_eq!((*min, *max), (None, None), "{}", p.name);
            continue;
        }
        // Every bound is declared.
        assert_eq!(*min, Some(p.min), "{}: declared min", p.name);
        assert_eq!(*max, Some(p.max), "{}: declared max", p.name);
        // Enforced through the FMI function: the bounds are accepted, just beyond refused.
        for (x, ok) in [
            (p.min, true),
            (p.max, true),
            (below(p, p.min), false),
            (above(p, p.max), false),
        ] {
            let f = Fmu::new();
            let st = f.set_param(p.name, x);
            assert_eq!(st == fmi2OK, ok, "{} = {x}: {:?}", p.name, f.messages());
        }
    }
}

/// Values admissible one by one but not together: refused at `fmi2ExitInitializationMode`,
/// naming the parameters and what is admissible; a valid combination then runs.
#[test]
fn relations_between_parameters_are_refused_at_initialisation() {
    let cases: [(&str, &[(&str, f64)], &str); 8] = [
        (
            "clearance not small against the radius",
            &[("bearing.clearance", 5e-3)],
            "bearing.clearance < 0.1 x bearing.radius",
        ),
        (
            "journal shorter than the bearing",
            &[("journal.length", 4e-3)],
            "journal.length >= bearing.width",
        ),
        (
            "minimum internal step above the step",
            &[("solver.min_internal_step", 1e-3)],
            "solver.min_internal_step <= solver.internal_step",
        ),
        (
            "oil hole wider than the bearing",
            &[("oil.hole_diameter", 9e-3)],
            "oil.hole_diameter < bearing.width",
        ),
        (
            "rough surfaces without roughness",
            &[("bearing.roughness", 0.0), ("journal.roughness", 0.0)],
            "model.roughness = false",
        ),
        (
            "grid too large",
            &[
                ("grid.n_theta", 2048.0),
                ("grid.n_z", 512.0),
                ("model.elastic", 0.0),
                ("model.thermal", 0.0),
            ],
            "at most 262144",
        ),
        (
            "grid too large for the memory of the shell model",
            &[("grid.n_theta", 2048.0), ("grid.n_z", 512.0)],
            "admissible: at most 1.07 GB",
        ),
        (
            "grid too large for the thermal model",
            &[
                ("grid.n_theta", 2048.0),
                ("grid.n_z", 64.0),
                ("grid.n_film", 64.0),
            ],
            "thermal model would have",
        ),
    ];
    for (what, sets, admissible) in cases {
        let f = in_init();
        for (name, v) in sets {
            assert_eq!(f.set_param(name, *v), fmi2OK, "{what}: {name}");
        }
        assert_eq!(fmi2ExitInitializationMode(f.c), fmi2Error, "{what}");
        let msg = f.message_with(fmi2Error).unwrap_or_default();
        assert!(
            msg.contains(sets[0].0) && msg.contains(admissible),
            "{what}: {msg}"
        );
    }
    // The same instance type with a valid combination runs.
    let f = in_init();
    assert_eq!(f.set_param("bearing.clearance", 6e-5), fmi2OK);
    assert_eq!(f.set_param("journal.length", 1e-2), fmi2OK);
    runs_on(&f, "clearance 60 um, journal 10 mm");
}
