//! Transient driver (docs/model.md §11): advances a [`Model`] through given shaft-speed and load
//! histories at a fixed communication step, recording every output of docs/model.md §13.
#![forbid(unsafe_code)]

use crate::model::{Model, ModelError, Outputs, StepInputs, StepStats, OUTPUTS};
use serde::Serialize;
use std::io::Write;

/// A piecewise-linear history (t_i, v_i), constant beyond its ends.
#[derive(Clone, Debug, PartialEq)]
pub struct History(pub Vec<(f64, f64)>);

impl History {
    pub fn constant(v: f64) -> History {
        History(vec![(0.0, v)])
    }
    /// Linear ramp from 0 at t = 0 to `v` at t = `ramp`, then constant.
    pub fn ramp(v: f64, ramp: f64) -> History {
        if ramp > 0.0 {
            History(vec![(0.0, 0.0), (ramp, v)])
        } else {
            History::constant(v)
        }
    }
    /// The times of the history's knots strictly inside (a, b), in order: where its slope
    /// changes.
    pub fn knots_in(&self, a: f64, b: f64) -> impl Iterator<Item = f64> + '_ {
        self.0.iter().map(|k| k.0).filter(move |&t| t > a && t < b)
    }
    /// Value and slope at t (the slope of the segment starting at t).
    pub fn at(&self, t: f64) -> (f64, f64) {
        let p = &self.0;
        if t < p[0].0 {
            return (p[0].1, 0.0);
        }
        for w in p.windows(2) {
            if t < w[1].0 {
                let s = (w[1].1 - w[0].1) / (w[1].0 - w[0].0);
                return (w[0].1 + s * (t - w[0].0), s);
            }
        }
        (p[p.len() - 1].1, 0.0)
    }
}

/// One recorded row: time and outputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Row {
    pub time: f64,
    pub speed: f64,
    pub outputs: Outputs,
}

/// Summary of a transient run.
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    /// First time the contact force falls below 1 % of the load [s] (None: never).
    pub lift_off_time_s: Option<f64>,
    /// Shaft speed at lift-off [rpm].
    pub lift_off_speed_rpm: Option<f64>,
    pub peak_contact_force_n: f64,
    pub final_eccentricity_ratio: f64,
    pub peak_temperature_k: f64,
    pub peak_temperature_time_s: f64,
    pub peak_thermal_expansion_m: f64,
    pub max_fluid_pressure_at_lift_off_pa: Option<f64>,
    pub steps: usize,
    pub wall_time_s: f64,
    /// Solver statistics of the run (internal and thermal steps, solves), when known.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub solver: Option<StepStats>,
}

/// Runs the model (already initialised) from its current time to `t_end` in communication
/// steps of `dt`, calling `on_row` after each step (and once for the initial state).
///
/// A step gives the model the speed and its slope at the step start (as an FMI master gives
/// an input and its derivative), so a step that spans a knot of the speed history (the end of
/// a ramp) would carry the ramp's slope past it (a 1 s step over a 0.1 s ramp to 1000 rpm
/// would drive the journal to 10 000 rpm): such a step is taken as several model steps, split
/// at the knots of both histories, and records one row at its end. The load is held at its
/// value at each piece's start.
pub fn run(
    model: &mut Model,
    speed: &History,
    load: &History,
    t_end: f64,
    dt: f64,
    mut on_row: impl FnMut(&Row),
) -> Result<Vec<Row>, ModelError> {
    run_with_stops(model, speed, load, t_end, dt, &[], |r, _| on_row(r))
}

/// As [`run`], with the communication grid also split at each time of `stops` (within the run),
/// so that a row is recorded exactly there; `on_row` also sees the model after the step.
pub fn run_with_stops(
    model: &mut Model,
    speed: &History,
    load: &History,
    t_end: f64,
    dt: f64,
    stops: &[f64],
    mut on_row: impl FnMut(&Row, &Model),
) -> Result<Vec<Row>, ModelError> {
    if !(dt > 0.0 && dt.is_finite()) {
        return Err(ModelError::InvalidInput(format!(
            "communication step {dt} must be positive"
        )));
    }
    let mut rows = Vec::new();
    let t0 = model.time();
    let r0 = Row {
        time: t0,
        speed: speed.at(t0).0,
        outputs: *model.outputs(),
    };
    on_row(&r0, model);
    rows.push(r0);
    let n = ((t_end - t0) / dt - 1e-9).ceil().max(0.0) as usize;
    for s in 0..n {
        let t = t0 + s as f64 * dt;
        let t_next = t0 + (s + 1) as f64 * dt;
        let mut ends: Vec<f64> = stops
            .iter()
            .copied()
            .filter(|&x| x > t + 1e-12 && x < t_next.min(t_end) - 1e-12)
            .collect();
        ends.sort_by(f64::total_cmp);
        ends.push(t_next.min(t_end));
        for &te in &ends {
            // Without a stop inside, the step is exactly the communication step.
            let (ts, h) = if ends.len() == 1 {
                (t, dt.min(t_end - t))
            } else {
                (model.time(), te - model.time())
            };
            let t_stop = ts + h;
            let mut knots: Vec<f64> = speed
                .knots_in(ts + 1e-12, t_stop - 1e-12)
                .chain(load.knots_in(ts + 1e-12, t_stop - 1e-12))
                .collect();
            knots.sort_by(f64::total_cmp);
            knots.dedup();
            if knots.is_empty() {
                model.step(h, &inputs_at(speed, load, ts))?;
            } else {
                knots.push(t_stop);
                for &b in &knots {
                    let a = model.time();
                    model.step(b - a, &inputs_at(speed, load, a))?;
                }
            }
            let r = Row {
                time: model.time(),
                speed: speed.at(model.time()).0,
                outputs: *model.outputs(),
            };
            on_row(&r, model);
            rows.push(r);
        }
    }
    Ok(rows)
}

/// The model's inputs from the histories at time t.
fn inputs_at(speed: &History, load: &History, t: f64) -> StepInputs {
    let (w, dw) = speed.at(t);
    StepInputs {
        speed: w,
        speed_rate: dw,
        load: load.at(t).0,
    }
}

/// Summary of recorded rows for the load history `load`.
pub fn summarize(rows: &[Row], load: &History, wall_time_s: f64) -> Summary {
    let mut lift = None;
    let mut peak_c = 0.0f64;
    let mut peak_t = (f64::NEG_INFINITY, 0.0);
    let mut peak_exp = 0.0f64;
    for r in rows {
        let o = &r.outputs;
        peak_c = peak_c.max(o.contact_force);
        if o.max_temperature > peak_t.0 {
            peak_t = (o.max_temperature, r.time);
        }
        peak_exp = peak_exp.max(o.max_thermal_expansion);
        if lift.is_none() && o.contact_force < 0.01 * load.at(r.time).0 {
            lift = Some(*r);
        }
    }
    Summary {
        lift_off_time_s: lift.map(|r| r.time),
        lift_off_speed_rpm: lift.map(|r| r.speed * 30.0 / std::f64::consts::PI),
        peak_contact_force_n: peak_c,
        final_eccentricity_ratio: rows
            .last()
            .map(|r| r.outputs.eccentricity_ratio)
            .unwrap_or(0.0),
        peak_temperature_k: peak_t.0,
        peak_temperature_time_s: peak_t.1,
        peak_thermal_expansion_m: peak_exp,
        max_fluid_pressure_at_lift_off_pa: lift.map(|r| r.outputs.max_fluid_pressure),
        steps: rows.len().saturating_sub(1),
        wall_time_s,
        solver: None,
    }
}

/// Writes rows as CSV: `time`, then every output by its FMI name.
pub fn write_csv(mut w: impl Write, rows: &[Row]) -> std::io::Result<()> {
    let mut wr = csv::Writer::from_writer(&mut w);
    let mut header = vec!["time".to_string()];
    header.extend(OUTPUTS.iter().map(|o| o.name.to_string()));
    wr.write_record(&header)?;
    for r in rows {
        let mut rec = vec![format!("{:.17e}", r.time)];
        rec.extend(
            OUTPUTS
                .iter()
                .map(|o| format!("{:.17e}", (o.get)(&r.outputs))),
        );
        wr.write_record(&rec)?;
    }
    wr.flush()?;
    Ok(())
}
