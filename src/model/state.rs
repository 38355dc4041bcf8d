//! The evolving state of the model (one `Clone` + serde struct: `fmi2GetFMUstate` is a copy),
//! the film forces of one solve and the inputs of one communication step.
#![forbid(unsafe_code)]

use super::outputs::Outputs;
use crate::thermal::ThermalState;
use serde::{Deserialize, Serialize};

/// Inputs over one communication interval: shaft speed ω(t) = speed + speed_rate·(t − t0)
/// (first-order input derivative, `fmi2SetRealInputDerivatives`) and constant load.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct StepInputs {
    /// Shaft speed at the start of the interval [rad/s], ≥ 0.
    pub speed: f64,
    /// dω/dt over the interval [rad/s²].
    pub speed_rate: f64,
    /// External load magnitude [N], ≥ 0, acting along `load_angle`.
    pub load: f64,
}

/// The paper's near-zero speed for the initial equilibrium: 0.001 rpm [rad/s].
pub const INITIAL_SPEED: f64 = 0.001 * std::f64::consts::PI / 30.0;

/// Film results of one coupled solve at a given journal position, velocity and speed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FilmForces {
    /// Fluid force on the journal [N].
    pub f_h: [f64; 2],
    /// Asperity contact force on the journal [N].
    pub f_c: [f64; 2],
    /// Friction force resisting the journal's rotation [N].
    pub friction: f64,
    /// Shaft speed the forces belong to [rad/s].
    pub omega: f64,
    /// Active-set iterations and load–deformation iterations of the solve.
    pub lcp_iterations: u32,
    pub coupling_iterations: u32,
}

/// The whole evolving state (`fmi2GetFMUstate` is a copy of it).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct State {
    /// Time [s].
    pub time: f64,
    /// Journal centre (x, y) [m] and velocity [m/s].
    pub pos: [f64; 2],
    pub vel: [f64; 2],
    /// Fluid pressure per cell [Pa] (also the warm start of the next solve).
    pub p: Vec<f64>,
    /// Elastic deflection of the bore per cell [m].
    pub delta_e: Vec<f64>,
    /// Bore thermal growth per cell [m] and journal thermal growth per axial cell [m].
    pub delta_tb: Vec<f64>,
    pub delta_tj: Vec<f64>,
    /// Viscosity per cell [Pa s].
    pub eta: Vec<f64>,
    /// Temperature fields of shell, film and journal (empty when the thermal model is off) [K].
    pub thermal: ThermalState,
    /// Time the thermal field lags behind `time` [s] (thermal steps may be longer).
    pub thermal_pending: f64,
    /// Film forces at (pos, vel, time) and the speed they were computed at.
    pub forces: FilmForces,
    /// Outputs at `time`.
    pub outputs: Outputs,
    /// Whether the initial equilibrium has been found.
    pub initialized: bool,
    /// Stiffness K = ∂F/∂x [N/m] (row-major) used by the linearly implicit integrator and the
    /// number of internal steps since it was computed: it is refreshed every
    /// [`JACOBIAN_REFRESH`] steps (a W-method: a lagged Jacobian changes neither the consistency
    /// nor, here, the stability — the stiff part, the squeeze damping D, is exact every step).
    pub jac_k: [f64; 4],
    pub jac_age: u32,
    /// Damping matrix D = ∂F/∂v [N s/m] (row-major) and ∂F/∂ω [N s] of the solve of `forces`.
    pub jac_d: [f64; 4],
    pub f_omega: [f64; 2],
    /// Step-size controller of the error-controlled journal integrator: the next internal step
    /// [s] it proposes (a step cut short by a synchronisation point keeps the proposal).
    pub h_next: f64,
    /// Step-size controller of the heat model: the next thermal step [s] it proposes, the length
    /// of the last accepted thermal step [s] and that step's rate of temperature change per
    /// unknown [K/s] (its divided difference with the next step's rate is the local error
    /// estimate of backward Euler). Zero rates at the initial equilibrium (heat at rest).
    pub h_heat_next: f64,
    pub h_heat_prev: f64,
    pub thermal_rate: ThermalState,
    /// Deflection predictor of the error-controlled journal steps: the elastic deflection per
    /// cell at the start of the last accepted journal step [m] and that step's length [s] (0:
    /// none since the initial equilibrium). The second stage of a step starts its load–
    /// deformation iteration from the deflection extrapolated linearly in time from it and
    /// the present one.
    pub delta_prev: Vec<f64>,
    pub h_prev: f64,
    /// Multi-rate extrapolation of the fields the film takes from the heat model (error-
    /// controlled scheme): their rates over the last accepted heat step, and the time the
    /// present `eta`, `delta_tb` and `delta_tj` belong to. Between heat steps the journal's
    /// solves see these fields moved on linearly in time (the viscosity in its logarithm), so
    /// that a heat step's end changes them only by what the extrapolation missed instead of
    /// the whole step's change. Zero rates at the initial equilibrium.
    pub field_rates: FilmFields,
    pub fields_time: f64,
    /// ∂F/∂t of the film force at fixed journal position, velocity and speed that the fields'
    /// extrapolation along `field_rates` causes [N/s] (zero while the rates are): the time
    /// derivative of the fields' part of the journal's right-hand side, for the error-
    /// controlled steps' Rosenbrock stages (see `model::stepping`). Set with the rates, when a
    /// heat step is accepted.
    pub f_fields: [f64; 2],
}

/// The heat model's fields in the film — ln η and δ_T,B per cell, δ_T,J per axial cell — as
/// values [ln Pa s, m, m] or as their rates of change [1/s, m/s, m/s] (`State::field_rates`).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FilmFields {
    /// ln η (or its rate) per cell.
    pub ln_eta: Vec<f64>,
    /// δ_T,B (or its rate) per cell.
    pub delta_tb: Vec<f64>,
    /// δ_T,J (or its rate) per axial cell.
    pub delta_tj: Vec<f64>,
}

/// Internal steps between refreshes of the finite-difference stiffness.
pub const JACOBIAN_REFRESH: u32 = 8;

impl State {
    /// Copies `other` into `self` reusing the allocations (no allocation for equal sizes).
    pub fn copy_from(&mut self, other: &State) {
        self.time = other.time;
        self.pos = other.pos;
        self.vel = other.vel;
        self.p.clone_from(&other.p);
        self.delta_e.clone_from(&other.delta_e);
        self.delta_tb.clone_from(&other.delta_tb);
        self.delta_tj.clone_from(&other.delta_tj);
        self.eta.clone_from(&other.eta);
        self.thermal.shell.clone_from(&other.thermal.shell);
        self.thermal.film.clone_from(&other.thermal.film);
        self.thermal.journal.clone_from(&other.thermal.journal);
        self.thermal_pending = other.thermal_pending;
        self.forces = other.forces;
        self.outputs = other.outputs;
        self.initialized = other.initialized;
        self.jac_k = other.jac_k;
        self.jac_age = other.jac_age;
        self.jac_d = other.jac_d;
        self.f_omega = other.f_omega;
        self.h_next = other.h_next;
        self.h_heat_next = other.h_heat_next;
        self.h_heat_prev = other.h_heat_prev;
        self.thermal_rate
            .shell
            .clone_from(&other.thermal_rate.shell);
        self.thermal_rate.film.clone_from(&other.thermal_rate.film);
        self.thermal_rate
            .journal
            .clone_from(&other.thermal_rate.journal);
        self.delta_prev.clone_from(&other.delta_prev);
        self.h_prev = other.h_prev;
        self.field_rates
            .ln_eta
            .clone_from(&other.field_rates.ln_eta);
        self.field_rates
            .delta_tb
            .clone_from(&other.field_rates.delta_tb);
        self.field_rates
            .delta_tj
            .clone_from(&other.field_rates.delta_tj);
        self.f_fields = other.f_fields;
        self.fields_time = other.fields_time;
    }

    /// Moves the film's heat-model fields on to time `t` along their rates (a no-op at their
    /// own time or with zero rates).
    pub(crate) fn advance_fields(&mut self, t: f64) {
        let dt = t - self.fields_time;
        if dt == 0.0 {
            return;
        }
        let r = &self.field_rates;
        for (e, &q) in self.eta.iter_mut().zip(&r.ln_eta) {
            if q != 0.0 {
                *e *= (q * dt).exp();
            }
        }
        for (d, &q) in self.delta_tb.iter_mut().zip(&r.delta_tb) {
            *d += q * dt;
        }
        for (d, &q) in self.delta_tj.iter_mut().zip(&r.delta_tj) {
            *d += q * dt;
        }
        self.fields_time = t;
    }
}

impl State {
    /// Checks that every field is admissible for a model with `n` cells, `n_z` axial rows,
    /// thermal fields of `thermal` sizes (shell, film, journal), clearance `c` [m] and thermal
    /// step `thermal_step` [s]: lengths, finite values, positive viscosity and temperatures,
    /// non-negative pressures, the journal within the eccentricity limit of a step (1.5 C).
    /// A restored state is then one a step can start from, whatever wrote it.
    pub fn check(
        &self,
        n: usize,
        n_z: usize,
        thermal: [usize; 3],
        c: f64,
        thermal_step: f64,
    ) -> Result<(), String> {
        let sizes = [
            ("p", self.p.len(), n),
            ("delta_e", self.delta_e.len(), n),
            ("delta_prev", self.delta_prev.len(), n),
            ("delta_tb", self.delta_tb.len(), n),
            ("eta", self.eta.len(), n),
            ("delta_tj", self.delta_tj.len(), n_z),
            ("field_rates.ln_eta", self.field_rates.ln_eta.len(), n),
            ("field_rates.delta_tb", self.field_rates.delta_tb.len(), n),
            ("field_rates.delta_tj", self.field_rates.delta_tj.len(), n_z),
            ("thermal.shell", self.thermal.shell.len(), thermal[0]),
            ("thermal.film", self.thermal.film.len(), thermal[1]),
            ("thermal.journal", self.thermal.journal.len(), thermal[2]),
            (
                "thermal_rate.shell",
                self.thermal_rate.shell.len(),
                thermal[0],
            ),
            (
                "thermal_rate.film",
                self.thermal_rate.film.len(),
                thermal[1],
            ),
            (
                "thermal_rate.journal",
                self.thermal_rate.journal.len(),
                thermal[2],
            ),
        ];
        for (name, got, want) in sizes {
            if got != want {
                return Err(format!(
                    "{name} has {got} values, this model has {want} (another grid or configuration)"
                ));
            }
        }
        let f = &self.forces;
        let o = &self.outputs;
        let scalars = [
            ("time", self.time),
            ("thermal_pending", self.thermal_pending),
            ("friction", f.friction),
            ("forces.omega", f.omega),
            ("h_next", self.h_next),
            ("h_heat_next", self.h_heat_next),
            ("h_heat_prev", self.h_heat_prev),
            ("h_prev", self.h_prev),
            ("fields_time", self.fields_time),
        ];
        let arrays: [(&str, &[f64]); 29] = [
            ("pos", &self.pos),
            ("vel", &self.vel),
            ("p", &self.p),
            ("delta_e", &self.delta_e),
            ("delta_prev", &self.delta_prev),
            ("delta_tb", &self.delta_tb),
            ("delta_tj", &self.delta_tj),
            ("eta", &self.eta),
            ("thermal.shell", &self.thermal.shell),
            ("thermal.film", &self.thermal.film),
            ("thermal.journal", &self.thermal.journal),
            ("thermal_rate.shell", &self.thermal_rate.shell),
            ("thermal_rate.film", &self.thermal_rate.film),
            ("thermal_rate.journal", &self.thermal_rate.journal),
            ("field_rates.ln_eta", &self.field_rates.ln_eta),
            ("field_rates.delta_tb", &self.field_rates.delta_tb),
            ("field_rates.delta_tj", &self.field_rates.delta_tj),
            ("forces.f_h", &f.f_h),
            ("forces.f_c", &f.f_c),
            ("jac_k", &self.jac_k),
            ("jac_d", &self.jac_d),
            ("f_omega", &self.f_omega),
            ("f_fields", &self.f_fields),
            (
                "outputs (position, forces)",
                &[
                    o.journal_x,
                    o.journal_y,
                    o.eccentricity_ratio,
                    o.attitude_angle,
                    o.contact_force,
                    o.hydrodynamic_force,
                ],
            ),
            (
                "outputs (friction, temperature)",
                &[o.friction_torque, o.friction_coefficient, o.max_temperature],
            ),
            (
                "outputs (film, pressures)",
                &[
                    o.min_film_thickness,
                    o.max_fluid_pressure,
                    o.max_contact_pressure,
                ],
            ),
            (
                "outputs (clearance, expansion)",
                &[o.effective_clearance, o.max_thermal_expansion],
            ),
            ("scalars", &scalars.map(|(_, v)| v)),
            ("", &[]),
        ];
        for (name, v) in arrays {
            if let Some(k) = v.iter().position(|x| !x.is_finite()) {
                let name = if name == "scalars" {
                    scalars[k].0
                } else {
                    name
                };
                return Err(format!("{name}[{k}] = {} is not finite", v[k]));
            }
        }
        let positive = [
            ("eta", &self.eta),
            ("thermal.shell", &self.thermal.shell),
            ("thermal.film", &self.thermal.film),
            ("thermal.journal", &self.thermal.journal),
        ];
        for (name, v) in positive {
            if let Some(k) = v.iter().position(|&x| x <= 0.0) {
                return Err(format!("{name}[{k}] = {} is not positive", v[k]));
            }
        }
        if let Some(k) = self.p.iter().position(|&x| x < 0.0) {
            return Err(format!("p[{k}] = {} Pa is negative", self.p[k]));
        }
        if self.h_next < 0.0
            || self.h_heat_next < 0.0
            || self.h_heat_prev < 0.0
            || self.h_prev < 0.0
        {
            return Err(format!(
                "step-size controller: negative step (h_next {}, h_heat_next {}, h_heat_prev {}, h_prev {})",
                self.h_next, self.h_heat_next, self.h_heat_prev, self.h_prev
            ));
        }
        if f.omega < 0.0 {
            return Err(format!("forces.omega = {} rad/s is negative", f.omega));
        }
        let e = self.pos[0].hypot(self.pos[1]);
        if e > 1.5 * c {
            return Err(format!(
                "journal at eccentricity {:.3} clearances, beyond the limit of 1.5",
                e / c
            ));
        }
        if self.thermal_pending < 0.0 || self.thermal_pending > 2.0 * thermal_step {
            return Err(format!(
                "thermal_pending = {} s is outside [0, 2 x solver.thermal_step]",
                self.thermal_pending
            ));
        }
        Ok(())
    }

    /// A state of no size (the placeholder used to swap buffers out of the workspace).
    pub(crate) fn empty() -> State {
        State {
            time: 0.0,
            pos: [0.0; 2],
            vel: [0.0; 2],
            p: Vec::new(),
            delta_e: Vec::new(),
            delta_tb: Vec::new(),
            delta_tj: Vec::new(),
            eta: Vec::new(),
            thermal: ThermalState {
                shell: Vec::new(),
                film: Vec::new(),
                journal: Vec::new(),
            },
            thermal_pending: 0.0,
            forces: FilmForces::default(),
            outputs: Outputs::default(),
            initialized: false,
            jac_k: [0.0; 4],
            jac_age: u32::MAX,
            jac_d: [0.0; 4],
            f_omega: [0.0; 2],
            h_next: 0.0,
            h_heat_next: 0.0,
            h_heat_prev: 0.0,
            thermal_rate: ThermalState {
                shell: Vec::new(),
                film: Vec::new(),
                journal: Vec::new(),
            },
            delta_prev: Vec::new(),
            h_prev: 0.0,
            field_rates: FilmFields::default(),
            fields_time: 0.0,
            f_fields: [0.0; 2],
        }
    }
}

#[cfg(test)]
mod tests {
    //! What a restored state must pass, field by field, and the copy that restores it.
    use super::*;
    use crate::model::Model;
    use crate::params::Params;

    /// A 36 × 8 bearing with the heat model (every thermal field sized), stepped at speed
    /// past a heat step, so that the controllers, the rates and the lagged Jacobians are set.
    fn stepped() -> (Params, State) {
        let p = Params {
            elastic_on: false,
            ..Params::default()
        };
        let m = crate::model::test_support::spun_up(p, 3);
        (m.params().clone(), m.state().clone())
    }

    fn refused(p: &Params, s: &State, what: &str) {
        match Model::check_state(p, s) {
            Ok(()) => panic!("accepted: {what}"),
            Err(e) => assert!(e.to_string().contains(what), "{e} (expected: {what})"),
        }
    }

    /// Every length, every finite value, the positive and non-negative fields, the
    /// eccentricity bound and the pending heat time: each broken alone is refused with its
    /// name; each bound itself is accepted.
    #[test]
    fn check_refuses_each_broken_field_by_name() {
        let (p, s) = stepped();
        Model::check_state(&p, &s).unwrap();
        type Field = fn(&mut State) -> &mut Vec<f64>;
        let vectors: [(&str, Field); 15] = [
            ("p", |s| &mut s.p),
            ("delta_e", |s| &mut s.delta_e),
            ("delta_prev", |s| &mut s.delta_prev),
            ("delta_tb", |s| &mut s.delta_tb),
            ("eta", |s| &mut s.eta),
            ("delta_tj", |s| &mut s.delta_tj),
            ("field_rates.ln_eta", |s| &mut s.field_rates.ln_eta),
            ("field_rates.delta_tb", |s| &mut s.field_rates.delta_tb),
            ("field_rates.delta_tj", |s| &mut s.field_rates.delta_tj),
            ("thermal.shell", |s| &mut s.thermal.shell),
            ("thermal.film", |s| &mut s.thermal.film),
            ("thermal.journal", |s| &mut s.thermal.journal),
            ("thermal_rate.shell", |s| &mut s.thermal_rate.shell),
            ("thermal_rate.film", |s| &mut s.thermal_rate.film),
            ("thermal_rate.journal", |s| &mut s.thermal_rate.journal),
        ];
        for (name, field) in vectors {
            let mut t = s.clone();
            field(&mut t).pop();
            refused(&p, &t, &format!("{name} has "));
            let mut t = s.clone();
            let v = field(&mut t);
            let k = v.len() - 1;
            v[k] = f64::INFINITY;
            refused(&p, &t, &format!("{name}[{k}] = inf is not finite"));
        }
        type Scalar = fn(&mut State) -> &mut f64;
        let scalars: [(&str, Scalar); 30] = [
            ("time[0]", |s| &mut s.time),
            ("thermal_pending[1]", |s| &mut s.thermal_pending),
            ("friction[2]", |s| &mut s.forces.friction),
            ("forces.omega[3]", |s| &mut s.forces.omega),
            ("h_next[4]", |s| &mut s.h_next),
            ("h_heat_next[5]", |s| &mut s.h_heat_next),
            ("h_heat_prev[6]", |s| &mut s.h_heat_prev),
            ("h_prev[7]", |s| &mut s.h_prev),
            ("fields_time[8]", |s| &mut s.fields_time),
            ("pos[1]", |s| &mut s.pos[1]),
            ("vel[0]", |s| &mut s.vel[0]),
            ("forces.f_h[1]", |s| &mut s.forces.f_h[1]),
            ("forces.f_c[0]", |s| &mut s.forces.f_c[0]),
            ("jac_k[3]", |s| &mut s.jac_k[3]),
            ("jac_d[2]", |s| &mut s.jac_d[2]),
            ("f_omega[1]", |s| &mut s.f_omega[1]),
            ("f_fields[0]", |s| &mut s.f_fields[0]),
            ("outputs (position, forces)[0]", |s| {
                &mut s.outputs.journal_x
            }),
            ("outputs (position, forces)[5]", |s| {
                &mut s.outputs.hydrodynamic_force
            }),
            ("outputs (friction, temperature)[0]", |s| {
                &mut s.outputs.friction_torque
            }),
            ("outputs (friction, temperature)[2]", |s| {
                &mut s.outputs.max_temperature
            }),
            ("outputs (film, pressures)[0]", |s| {
                &mut s.outputs.min_film_thickness
            }),
            ("outputs (film, pressures)[2]", |s| {
                &mut s.outputs.max_contact_pressure
            }),
            ("outputs (clearance, expansion)[0]", |s| {
                &mut s.outputs.effective_clearance
            }),
            ("outputs (clearance, expansion)[1]", |s| {
                &mut s.outputs.max_thermal_expansion
            }),
            ("outputs (position, forces)[3]", |s| {
                &mut s.outputs.attitude_angle
            }),
            ("outputs (friction, temperature)[1]", |s| {
                &mut s.outputs.friction_coefficient
            }),
            ("outputs (film, pressures)[1]", |s| {
                &mut s.outputs.max_fluid_pressure
            }),
            ("outputs (position, forces)[1]", |s| {
                &mut s.outputs.journal_y
            }),
            ("outputs (position, forces)[4]", |s| {
                &mut s.outputs.contact_force
            }),
        ];
        for (name, field) in scalars {
            let mut t = s.clone();
            *field(&mut t) = f64::NAN;
            refused(&p, &t, &format!("{name} = NaN is not finite"));
        }
        // Positive: viscosity and absolute temperatures (0 refused); non-negative: pressure,
        // the step-size controllers and the speed (0 accepted, below refused).
        let positive: [(&str, Field); 4] = [
            ("eta", |s| &mut s.eta),
            ("thermal.shell", |s| &mut s.thermal.shell),
            ("thermal.film", |s| &mut s.thermal.film),
            ("thermal.journal", |s| &mut s.thermal.journal),
        ];
        for (name, field) in positive {
            let mut t = s.clone();
            field(&mut t)[3] = 0.0;
            refused(&p, &t, &format!("{name}[3] = 0 is not positive"));
        }
        let mut t = s.clone();
        t.p[5] = 0.0;
        Model::check_state(&p, &t).unwrap();
        t.p[5] = -1.0;
        refused(&p, &t, "p[5] = -1 Pa is negative");
        let steps: [Scalar; 4] = [
            |s| &mut s.h_next,
            |s| &mut s.h_heat_next,
            |s| &mut s.h_heat_prev,
            |s| &mut s.h_prev,
        ];
        for field in steps {
            let mut t = s.clone();
            *field(&mut t) = 0.0;
            Model::check_state(&p, &t).unwrap();
            *field(&mut t) = -1e-9;
            refused(&p, &t, "step-size controller: negative step");
        }
        let mut t = s.clone();
        t.forces.omega = 0.0;
        Model::check_state(&p, &t).unwrap();
        t.forces.omega = -1e-3;
        refused(&p, &t, "forces.omega = -0.001 rad/s is negative");
        // The eccentricity bound, 1.5 C exactly (hypot of (1.5 C, 0) is exact) and beyond.
        let mut t = s.clone();
        t.pos = [0.0, -1.5 * p.clearance];
        Model::check_state(&p, &t).unwrap();
        t.pos = [1.2 * p.clearance, -1.2 * p.clearance];
        refused(
            &p,
            &t,
            "eccentricity 1.697 clearances, beyond the limit of 1.5",
        );
        // The pending heat time within [0, 2 thermal steps], both ends included.
        let mut t = s.clone();
        for ok in [0.0, 2.0 * p.thermal_step] {
            t.thermal_pending = ok;
            Model::check_state(&p, &t).unwrap();
        }
        for bad in [-1e-12, 2.0 * p.thermal_step * (1.0 + 1e-12)] {
            t.thermal_pending = bad;
            refused(&p, &t, "is outside [0, 2 x solver.thermal_step]");
        }
    }

    /// `copy_from` (what a restore does) copies every field: into an empty state, whose
    /// every field differs from a stepped one's, it gives the stepped state itself.
    #[test]
    fn copy_from_copies_every_field() {
        let (_, mut s) = stepped();
        // Between heat steps (the stepped state ends on one).
        s.thermal_pending = 2.5e-5;
        let mut t = State::empty();
        t.copy_from(&s);
        assert_eq!(t, s);
        // The stepped state's scalars are not the empty state's (else the equality above
        // would not show that they are copied).
        let e = State::empty();
        for (k, (a, b)) in [
            (s.time, e.time),
            (s.thermal_pending, e.thermal_pending),
            (s.h_next, e.h_next),
            (s.h_heat_next, e.h_heat_next),
            (s.h_heat_prev, e.h_heat_prev),
            (s.h_prev, e.h_prev),
            (s.fields_time, e.fields_time),
            (s.f_fields[0], e.f_fields[0]),
            (s.f_omega[0], e.f_omega[0]),
            (s.jac_k[0], e.jac_k[0]),
            (s.jac_d[0], e.jac_d[0]),
            (s.vel[0], e.vel[0]),
            (s.pos[0], e.pos[0]),
        ]
        .into_iter()
        .enumerate()
        {
            assert_ne!(a, b, "scalar {k}");
        }
        assert_ne!(s.jac_age, e.jac_age);
        assert_ne!(s.initialized, e.initialized);
        assert_ne!(s.forces, e.forces);
        assert_ne!(s.outputs, e.outputs);
    }

    /// The initial equilibrium is solved at the paper's near-zero speed, 0.001 rpm: its
    /// forces carry that speed.
    #[test]
    fn the_initial_equilibrium_is_at_a_thousandth_of_an_rpm() {
        let p = Params {
            n_theta: 36,
            n_z: 8,
            thermal_on: false,
            elastic_on: false,
            ..Params::default()
        };
        let mut m = Model::new(p).unwrap();
        m.initialize(0.0, 1000.0).unwrap();
        let rpm = 1e-3;
        let omega = rpm * 2.0 * std::f64::consts::PI / 60.0;
        assert!((m.state().forces.omega - omega).abs() <= 1e-15 * omega);
        assert_eq!(INITIAL_SPEED, m.state().forces.omega);
    }

    /// The heat model's fields in the film move on along their rates: ln η, δ_T,B and δ_T,J
    /// linearly in time (so η by the factor exp(rate·dt)), the cells of zero rate unchanged,
    /// nothing at the fields' own time. The same operations as the code's: equal exactly.
    #[test]
    fn advance_fields_moves_the_fields_along_their_rates() {
        let (_, mut s) = stepped();
        let n = s.eta.len();
        let nz = s.delta_tj.len();
        s.fields_time = 0.25;
        s.field_rates.ln_eta = (0..n)
            .map(|c| {
                if c % 3 == 0 {
                    0.0
                } else {
                    -2.0 + 0.1 * c as f64
                }
            })
            .collect();
        s.field_rates.delta_tb = (0..n).map(|c| 1e-7 * (c as f64 - 100.0)).collect();
        s.field_rates.delta_tj = (0..nz).map(|k| 3e-7 * (k as f64 + 1.0)).collect();
        let before = s.clone();
        s.advance_fields(0.25);
        assert_eq!(s, before, "at the fields' own time");
        let dt = 0.015625; // 2⁻⁶: t − fields_time is exact
        s.advance_fields(0.25 + dt);
        assert_eq!(s.fields_time, 0.25 + dt);
        for c in 0..n {
            let q = before.field_rates.ln_eta[c];
            let eta = before.eta[c] * (q * dt).exp();
            assert_eq!(s.eta[c], eta, "cell {c}");
            if q == 0.0 {
                assert_eq!(s.eta[c], before.eta[c]);
            } else {
                assert_ne!(s.eta[c], before.eta[c]);
            }
            let d = before.delta_tb[c] + before.field_rates.delta_tb[c] * dt;
            assert_eq!(s.delta_tb[c], d, "cell {c}");
        }
        for k in 0..nz {
            let d = before.delta_tj[k] + before.field_rates.delta_tj[k] * dt;
            assert_eq!(s.delta_tj[k], d, "row {k}");
        }
    }
}
