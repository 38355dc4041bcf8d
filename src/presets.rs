//! Case presets: the paper's bearings as TOML files in `examples/paper/cases/`, read alike by the
//! CLI (`--preset NAME`, `--case FILE`), the FMU examples and the sweep tool
//! (`examples/paper/reproduce.py`), so a case is written down once.
//!
//! A case file has four tables: `[case]` (name, title, source), `[run]` (final speed [rpm],
//! ramp time [s], simulated time [s], load [N], communication step [s], profile times [s]),
//! `[params]` (FMI parameter names → values in SI units; booleans as true/false) and `[assumed]`
//! (name → what was assumed where the paper gives no value). Parameters a case does not name keep
//! the model defaults (the paper's Table 5, which the `table5` preset also lists in full).
#![forbid(unsafe_code)]

use crate::params::Params;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

/// The presets built into the program: (name, TOML text of `examples/paper/cases/NAME.toml`).
pub const BUILTIN: &[(&str, &str)] = &[
    (
        "table5",
        include_str!("../examples/paper/cases/table5.toml"),
    ),
    (
        "prolss-a",
        include_str!("../examples/paper/cases/prolss_a.toml"),
    ),
    (
        "prolss-b",
        include_str!("../examples/paper/cases/prolss_b.toml"),
    ),
    (
        "kucinschi",
        include_str!("../examples/paper/cases/kucinschi.toml"),
    ),
    (
        "mokhtar",
        include_str!("../examples/paper/cases/mokhtar.toml"),
    ),
];

/// The preset used when none is named: the paper's Table 5 start-up.
pub const DEFAULT_PRESET: &str = "table5";

/// One case: what it is, how it is run, its parameters and the assumptions behind them.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    pub case: Meta,
    pub run: Run,
    #[serde(default)]
    pub params: BTreeMap<String, toml::Value>,
    #[serde(default)]
    pub assumed: BTreeMap<String, String>,
}

#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Meta {
    pub name: String,
    pub title: String,
    pub source: String,
}

/// The operating scenario: shaft speed ramped linearly from 0 to `rpm` over `ramp` seconds,
/// then held; constant `load`; simulated for `duration` in communication steps of `step`.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Run {
    /// Final shaft speed [rpm].
    pub rpm: f64,
    /// Acceleration time [s] (0: speed applied at once).
    pub ramp: f64,
    /// Simulated time [s].
    pub duration: f64,
    /// External load [N].
    pub load: f64,
    /// Communication step [s].
    pub step: f64,
    /// Times at which the field profiles are recorded [s].
    #[serde(default)]
    pub profiles_at: Vec<f64>,
}

impl Case {
    /// Parses a case from TOML text and checks its run values and parameter names/values.
    pub fn parse(text: &str) -> Result<Case, String> {
        let c: Case = toml::from_str(text).map_err(|e| e.to_string())?;
        c.check()?;
        Ok(c)
    }

    /// A built-in preset by name (see [`BUILTIN`]).
    pub fn builtin(name: &str) -> Result<Case, String> {
        let text = BUILTIN
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, t)| *t)
            .ok_or_else(|| {
                let names: Vec<&str> = BUILTIN.iter().map(|(n, _)| *n).collect();
                format!("unknown preset '{name}' (known: {})", names.join(", "))
            })?;
        Case::parse(text).map_err(|e| format!("preset {name}: {e}"))
    }

    /// A case file.
    pub fn from_file(path: &Path) -> Result<Case, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Case::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// The model defaults with this case's parameters applied, validated.
    pub fn params(&self) -> Result<Params, String> {
        let mut p = Params::default();
        self.apply(&mut p)?;
        p.validate().map_err(|e| e.to_string())?;
        Ok(p)
    }

    /// Applies this case's parameters to `p` (each checked by the parameter table).
    pub fn apply(&self, p: &mut Params) -> Result<(), String> {
        for (name, value) in &self.params {
            let v = match value {
                toml::Value::Float(x) => *x,
                toml::Value::Integer(i) => *i as f64,
                toml::Value::Boolean(b) => f64::from(u8::from(*b)),
                other => {
                    return Err(format!(
                        "parameter {name}: {other} is not a number or a boolean"
                    ))
                }
            };
            p.set(name, v).map_err(|e| e.to_string())?;
        }
        Ok(())
    }

    fn check(&self) -> Result<(), String> {
        let r = &self.run;
        let fields = [
            ("rpm", r.rpm, false),
            ("ramp", r.ramp, false),
            ("duration", r.duration, true),
            ("load", r.load, false),
            ("step", r.step, true),
        ];
        for (name, v, positive) in fields {
            if !v.is_finite() || v < 0.0 || (positive && v == 0.0) {
                return Err(format!(
                    "run.{name} = {v} must be {} and finite",
                    if positive { "positive" } else { "non-negative" }
                ));
            }
        }
        if let Some(t) = r
            .profiles_at
            .iter()
            .find(|t| !(t.is_finite() && **t >= 0.0 && **t <= r.duration))
        {
            return Err(format!(
                "run.profiles_at: {t} s is not within [0, duration = {} s]",
                r.duration
            ));
        }
        // Parameter names and values: applied to the defaults (values are checked again, with
        // the relations between them, by `params`).
        self.apply(&mut Params::default())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_preset_parses_and_validates() {
        for (name, _) in BUILTIN {
            let c = Case::builtin(name).unwrap();
            assert_eq!(c.case.name, *name);
            c.params().unwrap_or_else(|e| panic!("{name}: {e}"));
        }
    }

    /// The Table 5 preset lists the paper's values in full; the model defaults are the same.
    #[test]
    fn table5_preset_equals_the_model_defaults() {
        let c = Case::builtin(DEFAULT_PRESET).unwrap();
        assert_eq!(c.params().unwrap(), Params::default());
        assert!(c.params.len() >= 30, "table5 lists the parameters in full");
    }

    #[test]
    fn bad_cases_are_refused_with_the_reason() {
        let base = Case::builtin("table5").unwrap();
        let text = include_str!("../examples/paper/cases/table5.toml");
        let e = Case::parse(&text.replace("\"bearing.width\" = 8e-3", "\"bearing.widht\" = 8e-3"))
            .unwrap_err();
        assert!(e.contains("bearing.widht"), "{e}");
        let e = Case::parse(&text.replace("\"bearing.width\" = 8e-3", "\"bearing.width\" = -1.0"))
            .unwrap_err();
        assert!(e.contains("bearing.width"), "{e}");
        let e = Case::parse(&text.replace("duration = 0.1 ", "duration = 0.0 ")).unwrap_err();
        assert!(e.contains("run.duration"), "{e}");
        let e = Case::parse(&text.replace("[assumed]", "[assumptions]")).unwrap_err();
        assert!(e.contains("assumptions"), "{e}");
        assert!(Case::builtin("nope").unwrap_err().contains("table5"));
        assert_eq!(base.run.profiles_at.len(), 8);
    }

    /// Every preset's parameters are the model defaults with the values it lists, each as
    /// written in its file (booleans as 0/1).
    #[test]
    fn each_presets_parameters_are_the_values_it_lists() {
        for (name, _) in BUILTIN {
            let c = Case::builtin(name).unwrap();
            let p = c.params().unwrap();
            for (key, value) in &c.params {
                let v = match value {
                    toml::Value::Float(x) => *x,
                    toml::Value::Integer(i) => *i as f64,
                    toml::Value::Boolean(b) => f64::from(u8::from(*b)),
                    other => panic!("{name}: {key} = {other}"),
                };
                assert_eq!(p.get(key), Some(v), "{name}: {key}");
            }
        }
        // Not every preset is the defaults (or the check above would not see `params` return
        // the defaults).
        let mokhtar = Case::builtin("mokhtar").unwrap().params().unwrap();
        assert_ne!(mokhtar, Params::default());
    }

    /// The run values: rpm, ramp and load non-negative, duration and step positive, all
    /// finite, each bound itself accepted; profile times within [0, duration], both ends
    /// accepted.
    #[test]
    fn run_values_are_checked_at_their_bounds() {
        let base = Case::builtin("table5").unwrap();
        let with = |f: &dyn Fn(&mut Run)| {
            let mut c = base.clone();
            f(&mut c.run);
            c.check()
        };
        type Field = fn(&mut Run) -> &mut f64;
        let fields: [(&str, Field, bool); 5] = [
            ("rpm", |r| &mut r.rpm, false),
            ("ramp", |r| &mut r.ramp, false),
            ("duration", |r| &mut r.duration, true),
            ("load", |r| &mut r.load, false),
            ("step", |r| &mut r.step, true),
        ];
        for (name, field, positive) in fields {
            for bad in [-1e-300, -1.0, f64::NAN, f64::INFINITY] {
                let e = with(&|r| *field(r) = bad).unwrap_err();
                assert!(e.contains(&format!("run.{name} = ")), "{name} = {bad}: {e}");
            }
            let zero = with(&|r| *field(r) = 0.0);
            if positive {
                assert!(zero.unwrap_err().contains("must be positive"), "{name}");
            } else {
                zero.unwrap_or_else(|e| panic!("{name} = 0: {e}"));
            }
        }
        let d = base.run.duration;
        with(&|r| r.profiles_at = vec![0.0, d]).unwrap();
        for bad in [-1e-300, d * (1.0 + 1e-15), f64::NAN] {
            let e = with(&|r| r.profiles_at = vec![0.5 * d, bad]).unwrap_err();
            assert!(e.contains("run.profiles_at"), "{bad}: {e}");
        }
    }
}
