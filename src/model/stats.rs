//! Solver statistics of the time stepping: counters only, no part of the physics or of the FMU
//! state (a restored state steps identically whatever the counters say).
#![forbid(unsafe_code)]

use serde::{Deserialize, Serialize};
use std::ops::AddAssign;

/// Work done by one communication step (or summed over a run).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct StepStats {
    /// Internal (journal) steps accepted.
    pub steps_accepted: u64,
    /// Internal steps rejected by the error test (retried smaller).
    pub steps_rejected: u64,
    /// Internal steps whose solve failed (retried at a quarter of the step).
    pub steps_failed: u64,
    /// Internal steps taken at the minimum step with an error estimate above the tolerance.
    pub steps_forced: u64,
    /// Rejected steps retried with the damping of their second stage (the squeeze film's kink).
    pub kink_retries: u64,
    /// Reynolds complementarity solves (every coupled pass, stiffness and check included).
    pub reynolds_solves: u64,
    /// Passes of the load–deformation iteration (paper eq. 27) summed over the film solves.
    pub coupling_passes: u64,
    /// Back-substitutions on the Reynolds factorisations: one per active-set iteration and one
    /// per perturbation solve (each Krylov iteration of the load–deformation Newton steps and
    /// of the coupled sensitivities, each rigid sensitivity).
    pub back_substitutions: u64,
    /// Refreshes of the lagged stiffness K = ∂F/∂x.
    pub stiffness_updates: u64,
    /// Thermal steps accepted.
    pub thermal_steps: u64,
    /// Thermal steps rejected by their error test (the interval is redone with a smaller one).
    pub thermal_rejected: u64,
    /// Linear heat solves (passes of the eq. 28 iteration and their checks).
    pub thermal_solves: u64,
    /// Film re-solves of the eq. 28 iteration (after new temperatures, viscosity, growth).
    pub thermal_film_solves: u64,
}

impl AddAssign for StepStats {
    fn add_assign(&mut self, o: StepStats) {
        self.steps_accepted += o.steps_accepted;
        self.steps_rejected += o.steps_rejected;
        self.steps_failed += o.steps_failed;
        self.steps_forced += o.steps_forced;
        self.kink_retries += o.kink_retries;
        self.reynolds_solves += o.reynolds_solves;
        self.coupling_passes += o.coupling_passes;
        self.back_substitutions += o.back_substitutions;
        self.stiffness_updates += o.stiffness_updates;
        self.thermal_steps += o.thermal_steps;
        self.thermal_rejected += o.thermal_rejected;
        self.thermal_solves += o.thermal_solves;
        self.thermal_film_solves += o.thermal_film_solves;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `+=` adds each counter to its own (the running total of a model is made by it, and a
    /// test that compares that total with a sum made by the same `+=` cannot see it broken).
    #[test]
    fn adding_statistics_adds_each_counter() {
        let counters = |s: &StepStats| {
            [
                s.steps_accepted,
                s.steps_rejected,
                s.steps_failed,
                s.steps_forced,
                s.kink_retries,
                s.reynolds_solves,
                s.coupling_passes,
                s.back_substitutions,
                s.stiffness_updates,
                s.thermal_steps,
                s.thermal_rejected,
                s.thermal_solves,
                s.thermal_film_solves,
            ]
        };
        let from = |v: [u64; 13]| StepStats {
            steps_accepted: v[0],
            steps_rejected: v[1],
            steps_failed: v[2],
            steps_forced: v[3],
            kink_retries: v[4],
            reynolds_solves: v[5],
            coupling_passes: v[6],
            back_substitutions: v[7],
            stiffness_updates: v[8],
            thermal_steps: v[9],
            thermal_rejected: v[10],
            thermal_solves: v[11],
            thermal_film_solves: v[12],
        };
        let a: [u64; 13] = std::array::from_fn(|i| 3 + i as u64);
        let b: [u64; 13] = std::array::from_fn(|i| 1000 * (i as u64 + 1));
        let mut s = from(a);
        assert_eq!(counters(&s), a);
        s += from(b);
        assert_eq!(counters(&s), std::array::from_fn(|i| a[i] + b[i]));
    }
}
