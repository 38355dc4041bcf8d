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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Params;

    /// Speed ramp 0.1 → 0.3 s from 2 to 6, held, then down to 0 at 0.6 s.
    fn hill() -> History {
        History(vec![(0.1, 2.0), (0.3, 6.0), (0.4, 6.0), (0.6, 0.0)])
    }

    #[test]
    fn a_history_is_linear_between_its_knots_and_constant_beyond() {
        let h = hill();
        // Before the first knot: its value, no slope.
        assert_eq!(h.at(0.05), (2.0, 0.0));
        // On a knot: the slope of the segment starting there.
        assert_eq!(h.at(0.1), (2.0, 20.0));
        let (v, s) = h.at(0.2);
        assert!(
            (v - 4.0).abs() < 1e-12 && (s - 20.0).abs() < 1e-12,
            "{v} {s}"
        );
        assert_eq!(h.at(0.3), (6.0, 0.0));
        let (v, s) = h.at(0.5);
        assert!(
            (v - 3.0).abs() < 1e-12 && (s + 30.0).abs() < 1e-12,
            "{v} {s}"
        );
        assert_eq!(h.at(0.6), (0.0, 0.0));
        assert_eq!(h.at(9.0), (0.0, 0.0));
    }

    #[test]
    fn knots_are_those_strictly_inside_the_interval() {
        let h = hill();
        assert_eq!(h.knots_in(0.1, 0.4).collect::<Vec<_>>(), vec![0.3]);
        assert_eq!(h.knots_in(0.0, 1.0).count(), 4);
        assert_eq!(h.knots_in(0.3, 0.4).count(), 0);
    }

    #[test]
    fn a_ramp_of_no_length_is_a_constant() {
        assert_eq!(History::ramp(5.0, 0.0), History::constant(5.0));
        assert_eq!(
            History::ramp(5.0, 0.5),
            History(vec![(0.0, 0.0), (0.5, 5.0)])
        );
    }

    /// A cheap model: 24 × 4 grid, rigid, isothermal, rough; at 100 rad/s under 1 kN.
    fn model() -> Model {
        let p = Params {
            n_theta: 24,
            n_z: 4,
            elastic_on: false,
            thermal_on: false,
            ..Params::default()
        };
        let mut m = Model::new(p).unwrap();
        m.initialize_at_speed(0.0, 1000.0, 100.0).unwrap();
        m
    }

    fn times(rows: &[Row]) -> Vec<f64> {
        rows.iter().map(|r| r.time).collect()
    }

    #[test]
    fn a_bad_communication_step_is_refused_before_any_step() {
        for dt in [0.0, -1e-3, f64::INFINITY, f64::NAN] {
            let mut m = model();
            let r = run(
                &mut m,
                &History::constant(100.0),
                &History::constant(1e3),
                0.01,
                dt,
                |_| {},
            );
            match r {
                Err(ModelError::InvalidInput(msg)) => {
                    assert!(msg.contains("communication step"), "{dt}: {msg}")
                }
                other => panic!("dt = {dt}: {other:?}"),
            }
            assert_eq!(m.time(), 0.0);
        }
    }

    #[test]
    fn a_run_goes_on_from_the_models_time() {
        let mut m = model();
        let (w, f) = (History::constant(100.0), History::constant(1e3));
        run(&mut m, &w, &f, 0.01, 0.005, |_| {}).unwrap();
        let rows = run(&mut m, &w, &f, 0.02, 0.005, |_| {}).unwrap();
        let t = times(&rows);
        assert_eq!(t.len(), 3, "{t:?}");
        assert!(
            (t[2] - 0.02).abs() < 1e-15 && (t[1] - 0.015).abs() < 1e-15,
            "{t:?}"
        );
    }

    /// Stops inside a communication step add a row there; one on the communication grid adds
    /// none. A knot of the load history inside a step splits the model's step there and
    /// records no row: the model's steps, and so the state at the step's end, are those of a
    /// run stopped at the knot.
    #[test]
    fn stops_add_rows_and_load_knots_split_steps() {
        let w = History::constant(100.0);
        // Knots at 0 (start), 0.010 (on the grid) and 0.012 (inside the third step).
        let load = History(vec![(0.0, 1000.0), (0.010, 1200.0), (0.012, 1500.0)]);
        let mut a = model();
        let ra = run(&mut a, &w, &load, 0.015, 0.005, |_| {}).unwrap();
        let ta = times(&ra);
        assert_eq!(ta.len(), 4, "{ta:?}");
        let mut b = model();
        let rb =
            run_with_stops(&mut b, &w, &load, 0.015, 0.005, &[0.010, 0.012], |_, _| {}).unwrap();
        let tb = times(&rb);
        assert_eq!(tb.len(), 5, "{tb:?}");
        assert!((tb[3] - 0.012).abs() < 1e-15, "{tb:?}");
        for w in tb.windows(2) {
            assert!(w[1] > w[0], "{tb:?}");
        }
        assert_eq!(ra.last().unwrap().outputs, rb.last().unwrap().outputs);
        assert_eq!(a.state().pos, b.state().pos);
        // The load did change: the run with the knots differs from one at constant load.
        let mut c = model();
        let rc = run(&mut c, &w, &History::constant(1000.0), 0.015, 0.005, |_| {}).unwrap();
        assert_ne!(rc.last().unwrap().outputs, ra.last().unwrap().outputs);
    }

    fn row(time: f64, speed: f64, contact: f64, t_max: f64) -> Row {
        let outputs = Outputs {
            contact_force: contact,
            max_temperature: t_max,
            eccentricity_ratio: time,
            ..Outputs::default()
        };
        Row {
            time,
            speed,
            outputs,
        }
    }

    #[test]
    fn the_summary_takes_the_first_peak_and_lift_off_below_one_percent() {
        let rows = [
            row(0.0, 0.0, 900.0, 300.0),
            row(0.1, 10.0, 10.0, 301.0),
            row(0.2, 20.0, 9.0, 302.0),
            row(0.3, 30.0, 0.0, 302.0),
            row(0.4, 30.0, 0.0, 301.5),
        ];
        let s = summarize(&rows, &History::constant(1000.0), 1.5);
        // Exactly 1 % of the load is not yet lift-off.
        assert_eq!(s.lift_off_time_s, Some(0.2));
        let rpm = s.lift_off_speed_rpm.unwrap();
        assert!(
            (rpm - 20.0 * 30.0 / std::f64::consts::PI).abs() < 1e-12,
            "{rpm}"
        );
        assert_eq!(s.peak_contact_force_n, 900.0);
        assert_eq!(
            (s.peak_temperature_k, s.peak_temperature_time_s),
            (302.0, 0.2)
        );
        assert_eq!(s.final_eccentricity_ratio, 0.4);
        assert_eq!(s.steps, 4);
        assert_eq!(s.wall_time_s, 1.5);
    }
}
