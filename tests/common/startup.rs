//! The Table 5 start-up as the tests drive it: 1 kN, 0 -> 1000 rpm in 0.1 s (docs/model.md §11).
use journal_bearing::driver::{self, History, Row};
use journal_bearing::model::Model;

/// The start-up's load [N].
pub const LOAD: f64 = 1000.0;

/// The start-up's final speed, 1000 rpm [rad/s].
pub fn omega_max() -> f64 {
    1000.0 * std::f64::consts::PI / 30.0
}

/// Runs the (initialised) model on from its present time to `t_end` [s] in communication steps
/// of `step` [s], the speed on the start-up's ramp; returns the rows.
pub fn run_on(m: &mut Model, t_end: f64, step: f64) -> Vec<Row> {
    let speed = History::ramp(omega_max(), 0.1);
    driver::run(m, &speed, &History::constant(LOAD), t_end, step, |_| {}).unwrap()
}
