//! The coupled bearing model (docs/model.md §11): parameters, evolving state, workspace and one
//! step. The physics core; it knows nothing of FMI.
//!
//! API (used by the CLI and the `fmi2` layer):
//! - [`Model::new`] validates the parameters and builds grid, factorisations and caches.
//! - [`Model::initialize`] finds the initial equilibrium (contact carries the static load at
//!   near-zero speed, docs/model.md §10) and sets the time.
//! - [`Model::step`] advances by one communication interval with the whole coupled solve,
//!   sub-stepping at the internal step; on failure the state is left at the start of the call.
//! - [`Model::outputs`], [`Model::state`], [`Model::set_state`].
//!
//! One file per part of the coupled solve, each with the small workspace it alone touches:
//! [`state`] (the evolving state), [`outputs`], [`film`] (film thickness, Reynolds coefficients,
//! contact pressure), [`forces`], [`coupling`] (the load–deformation iteration),
//! [`jacobians`] (damping, speed sensitivity, stiffness), [`equilibrium`], [`stepping`] (the
//! internal and communication steps), [`thermal_link`] (heat model and eq. 28), [`checks`]
//! (input admissibility) and [`error`].
#![forbid(unsafe_code)]

mod checks;
mod coarse;
mod coupling;
mod equilibrium;
mod error;
mod film;
mod forces;
mod jacobians;
mod limits;
mod outputs;
mod state;
mod stats;
mod stepping;
mod thermal_link;

pub use error::{Failure, ModelError};
pub use limits::Limit;
pub use outputs::{OutputDef, Outputs, OUTPUTS};
pub use state::{FilmFields, FilmForces, State, StepInputs, INITIAL_SPEED, JACOBIAN_REFRESH};
pub use stats::StepStats;

use checks::{check_capacity, check_finite, check_load, check_speed};
use coupling::{CouplingWork, FilmSolver};
use equilibrium::equilibrium;
use error::invalid;
use film::FilmWork;
use jacobians::{store_damping, JacobianWork};
use stepping::StepWork;
use thermal_link::{viscosity, ThermalLink};

use crate::contact::{ContactLaw, GreenwoodTripp, NoContact};
use crate::elastic::ElasticShell;
use crate::grid::Grid;
use crate::params::Params;
use crate::reynolds::ReynoldsSolver;
use crate::roughness::Surfaces;
use crate::thermal::ThermalModel;

/// Fixed parts of the model: parameters, grid, surface and contact laws.
pub(crate) struct Core {
    pub params: Params,
    pub grid: Grid,
    pub surfaces: Surfaces,
    pub contact: Box<dyn ContactLaw>,
    /// Load direction (cos, sin).
    pub load_dir: [f64; 2],
}

/// Scratch memory of the solves; allocated once in [`Model::new`].
pub(crate) struct Workspace {
    pub solver: FilmSolver,
    pub jac: JacobianWork,
    pub thermal: Option<ThermalLink>,
    pub step: StepWork,
}

impl Workspace {
    /// The outputs of `st` with the film of the last solve.
    fn outputs(&self, core: &Core, st: &State) -> Outputs {
        outputs::outputs(
            core,
            &self.solver.film,
            self.thermal.as_ref().map(|l| &l.model),
            st,
        )
    }
}

/// The coupled bearing model.
pub struct Model {
    core: Core,
    ws: Workspace,
    state: State,
    /// Solver statistics of the last communication step and summed since construction; not
    /// part of the state.
    last_stats: StepStats,
    total_stats: StepStats,
    /// The same model on the halved grid, which starts a rigid-film equilibrium
    /// ([`coarse`]); `None` with the elastic shell, a user contact law or a small grid.
    coarse: Option<Box<Model>>,
}

/// The film of one cell, from the state (see [`Model::film_of_state`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FilmCell {
    /// Nominal film thickness h [m].
    pub h: f64,
    /// Flow thickness [m].
    pub h_flow: f64,
    /// Asperity contact pressure [Pa].
    pub pc: f64,
}

impl Model {
    /// Validates the parameters and builds grid, factorisation patterns and caches.
    pub fn new(params: Params) -> Result<Model, ModelError> {
        Model::build(params, None)
    }

    /// As [`Model::new`], with a user-supplied asperity contact law in place of Greenwood–Tripp
    /// (docs/model.md §5): e.g. a tabulated h/σ → p_c fit such as the Lee–Ren model's,
    /// [`crate::contact::TabulatedContact`]. Needs rough surfaces (`model.roughness`).
    pub fn with_contact_law(params: Params, law: Box<dyn ContactLaw>) -> Result<Model, ModelError> {
        if !params.roughness_on {
            return Err(invalid(
                "a contact law needs rough surfaces (model.roughness = true)",
            ));
        }
        Model::build(params, Some(law))
    }

    fn build(params: Params, law: Option<Box<dyn ContactLaw>>) -> Result<Model, ModelError> {
        params.validate()?;
        // A user law cannot be copied to the coarse level; a coarse grid that the parameter
        // checks refuse (it has no level then) only loses the shortcut.
        let coarse = match (&law, coarse::coarse_params(&params)) {
            (None, Some(cp)) => Model::build(cp, None).ok().map(Box::new),
            _ => None,
        };
        let grid = Grid::new(
            params.n_theta,
            params.n_z,
            params.bearing_radius,
            params.bearing_width,
        );
        let sigma = params.sigma();
        let surfaces = Surfaces::from_params(&params);
        let contact: Box<dyn ContactLaw> = if let Some(law) = law {
            law
        } else if params.roughness_on {
            Box::new(GreenwoodTripp::new(
                params.contact_eta_beta_sigma,
                params.contact_sigma_over_beta,
                params.e_prime(),
                sigma,
                params.bearing_hardness,
            ))
        } else {
            Box::new(NoContact)
        };
        let held: Vec<(usize, f64)> = grid
            .oil_hole_cells(params.oil_hole_angle, params.oil_hole_diameter)
            .into_iter()
            .map(|c| (c, params.oil_supply_pressure))
            .collect();
        let reynolds = ReynoldsSolver::new(&grid, &held)
            .map_err(|e| invalid(format!("Reynolds set-up: {e}")))?;
        let n = grid.len();
        let load_dir = [params.load_angle.cos(), params.load_angle.sin()];
        let mut state = State {
            p: vec![0.0; n],
            delta_e: vec![0.0; n],
            delta_prev: vec![0.0; n],
            delta_tb: vec![0.0; n],
            delta_tj: vec![0.0; grid.n_z],
            eta: vec![viscosity(&params, params.oil_supply_temperature); n],
            field_rates: FilmFields {
                ln_eta: vec![0.0; n],
                delta_tb: vec![0.0; n],
                delta_tj: vec![0.0; grid.n_z],
            },
            ..State::empty()
        };
        let thermal = if params.thermal_on {
            let model = ThermalModel::new(&params, &grid)
                .map_err(|e| invalid(format!("thermal model: {e}")))?;
            state.thermal = model.initial_state();
            state.thermal_rate = model.initial_state();
            for v in state
                .thermal_rate
                .shell
                .iter_mut()
                .chain(state.thermal_rate.film.iter_mut())
                .chain(state.thermal_rate.journal.iter_mut())
            {
                *v = 0.0;
            }
            Some(ThermalLink::new(model, n, params.n_r_shell * n, grid.n_z))
        } else {
            None
        };
        let elastic = if params.elastic_on || params.thermal_on {
            Some(
                ElasticShell::new(&params, &grid)
                    .map_err(|e| invalid(format!("elastic shell model: {e}")))?,
            )
        } else {
            None
        };
        let ws = Workspace {
            solver: FilmSolver {
                film: FilmWork::new(reynolds, n),
                coupling: CouplingWork::new(n),
                elastic,
            },
            jac: JacobianWork::new(n),
            thermal,
            step: StepWork {
                trial: state.clone(),
                backup: state.clone(),
                sync: state.clone(),
            },
        };
        let core = Core {
            params,
            grid,
            surfaces,
            contact,
            load_dir,
        };
        Ok(Model {
            core,
            ws,
            state,
            last_stats: StepStats::default(),
            total_stats: StepStats::default(),
            coarse,
        })
    }

    /// Solver statistics of the last [`Model::step`] call (successful or not).
    pub fn step_stats(&self) -> &StepStats {
        &self.last_stats
    }
    /// Solver statistics summed over every [`Model::step`] since construction.
    pub fn total_stats(&self) -> &StepStats {
        &self.total_stats
    }

    pub fn params(&self) -> &Params {
        &self.core.params
    }
    pub fn grid(&self) -> &Grid {
        &self.core.grid
    }
    pub fn time(&self) -> f64 {
        self.state.time
    }
    pub fn outputs(&self) -> &Outputs {
        &self.state.outputs
    }
    pub fn state(&self) -> &State {
        &self.state
    }
    /// Fluid pressure [Pa] per cell of the last solve.
    pub fn pressure(&self) -> &[f64] {
        &self.state.p
    }
    /// Numeric factorisations and back-substitutions of the Reynolds solver since the model was
    /// built (solver statistics).
    pub fn reynolds_counts(&self) -> (u64, u64) {
        let r = &self.ws.solver.film.reynolds;
        (r.factorizations(), r.back_substitutions())
    }

    /// Film thickness per cell of the last solve [m].
    pub fn film(&self) -> &[f64] {
        &self.ws.solver.film.h
    }
    /// Film of cell `c` [m, m, Pa] computed from the state alone (journal position and
    /// deformations), as the film solve computes it: nominal thickness h, flow thickness (the
    /// mean gap with its smooth floor, which the heat solve sees) and contact pressure. Unlike
    /// [`Model::film`] it follows a restored state at once.
    pub fn film_of_state(&self, c: usize) -> FilmCell {
        let (g, st) = (&self.core.grid, &self.state);
        let (i, k) = (c % g.n_theta, c / g.n_theta);
        let h = crate::film::film_thickness_at(
            g,
            self.core.params.clearance,
            st.pos[0],
            st.pos[1],
            i,
            st.delta_e[c],
            st.delta_tb[c],
            st.delta_tj[k],
        );
        let sf = &self.core.surfaces;
        FilmCell {
            h,
            h_flow: sf.flow_thickness(&sf.factors(h)),
            pc: self.core.contact.pressure(h),
        }
    }

    /// Checks a state against the parameters of the model it would be set in, without
    /// building that model: what [`Model::set_state`] checks.
    pub fn check_state(params: &Params, s: &State) -> Result<(), ModelError> {
        let thermal = if params.thermal_on {
            crate::thermal::state_sizes(params)
        } else {
            [0; 3]
        };
        s.check(
            params.n_theta * params.n_z,
            params.n_z,
            thermal,
            params.clearance,
            params.thermal_step,
        )
        .map_err(|e| invalid(format!("state refused: {e}")))
    }

    /// Replaces the state after checking every field ([`State::check`]); refuses one of
    /// another grid or model configuration, or with inadmissible values. Nothing changes on
    /// error.
    pub fn set_state(&mut self, s: &State) -> Result<(), ModelError> {
        let t = &self.state.thermal;
        s.check(
            self.core.grid.len(),
            self.core.grid.n_z,
            [t.shell.len(), t.film.len(), t.journal.len()],
            self.core.params.clearance,
            self.core.params.thermal_step,
        )
        .map_err(|e| invalid(format!("state refused: {e}")))?;
        self.state.copy_from(s);
        Ok(())
    }

    /// Initial equilibrium at the paper's near-zero speed (docs/model.md §10): the static load `load`
    /// carried by asperity contact, velocities zero, temperatures at ambient.
    pub fn initialize(&mut self, t0: f64, load: f64) -> Result<(), ModelError> {
        self.initialize_at_speed(t0, load, INITIAL_SPEED)
    }

    /// Steady equilibrium at speed `omega` [rad/s] (v = 0) as the initial state.
    pub fn initialize_at_speed(
        &mut self,
        t0: f64,
        load: f64,
        omega: f64,
    ) -> Result<(), ModelError> {
        check_finite("start time", t0)?;
        check_load(load)?;
        check_capacity(&self.core.params, load)?;
        check_speed(omega)?;
        let mut st = self.state.clone();
        st.time = t0;
        st.vel = [0.0; 2];
        st.thermal_pending = 0.0;
        // The equilibrium's last solve is that of its point: forces and factorisation are final.
        let (pos, forces) = self.equilibrium_point(&mut st, load, omega)?;
        let ws = &mut self.ws;
        st.pos = pos;
        st.forces = forces;
        store_damping(&self.core, &mut ws.solver.film, &mut ws.jac, &mut st);
        st.outputs = ws.outputs(&self.core, &st);
        st.initialized = true;
        st.jac_age = u32::MAX;
        // The step-size controllers start afresh, the heat at rest.
        st.h_next = self.core.params.internal_step;
        st.h_heat_next = self.core.params.thermal_step;
        st.h_heat_prev = 0.0;
        st.h_prev = 0.0;
        st.fields_time = t0;
        st.f_fields = [0.0; 2];
        let r = &mut st.field_rates;
        for v in r
            .ln_eta
            .iter_mut()
            .chain(&mut r.delta_tb)
            .chain(&mut r.delta_tj)
        {
            *v = 0.0;
        }
        for v in st
            .thermal_rate
            .shell
            .iter_mut()
            .chain(st.thermal_rate.film.iter_mut())
            .chain(st.thermal_rate.journal.iter_mut())
        {
            *v = 0.0;
        }
        self.state = st;
        Ok(())
    }

    /// Equilibrium position under `load` at `omega` (v = 0) with the fields of `st`, started
    /// from the coarse level's point when there is one (see [`coarse`]); `st.p` is its
    /// pressure, the workspace's last solve that of the point.
    fn equilibrium_point(
        &mut self,
        st: &mut State,
        load: f64,
        omega: f64,
    ) -> Result<([f64; 2], FilmForces), ModelError> {
        let start = match self.coarse.as_deref_mut() {
            Some(c) => coarse::coarse_start(c, &self.core.grid, st, load, omega),
            None => None,
        };
        let ws = &mut self.ws;
        equilibrium(
            &self.core,
            &mut ws.solver,
            &mut ws.jac,
            st,
            load,
            omega,
            start,
        )
    }

    /// Numeric factorisations and back-substitutions of the coarse levels' Reynolds solvers
    /// since the model was built (their sum over the levels; see [`Model::reynolds_counts`]).
    pub fn coarse_reynolds_counts(&self) -> (u64, u64) {
        match self.coarse.as_deref() {
            Some(c) => {
                let (f, b) = c.reynolds_counts();
                let (fc, bc) = c.coarse_reynolds_counts();
                (f + fc, b + bc)
            }
            None => (0, 0),
        }
    }

    /// Journal held at eccentricity ratio `eps` along the load direction, speed `omega`, v = 0:
    /// the film forces (steady operating point).
    pub fn steady_at_eccentricity(
        &mut self,
        eps: f64,
        omega: f64,
    ) -> Result<FilmForces, ModelError> {
        if !(eps.is_finite() && (0.0..1.0).contains(&eps)
            || self.core.params.roughness_on && eps.is_finite() && eps >= 0.0 && eps < 1.5)
        {
            return Err(invalid(format!(
                "eccentricity ratio {eps} must be in [0, 1) (smooth) or [0, 1.5) (rough)"
            )));
        }
        check_speed(omega)?;
        let c = self.core.params.clearance;
        let pos = [
            eps * c * self.core.load_dir[0],
            eps * c * self.core.load_dir[1],
        ];
        let mut st = self.state.clone();
        let f = self
            .ws
            .solver
            .evaluate(&self.core, &mut st, pos, [0.0; 2], omega)?;
        st.pos = pos;
        st.forces = f;
        st.outputs = self.ws.outputs(&self.core, &st);
        self.state = st;
        Ok(f)
    }
}

#[cfg(test)]
pub(crate) mod test_support {
    //! A model in a rubbing start-up, for the unit tests of the state and the outputs.
    use super::{Model, StepInputs};
    use crate::params::Params;

    /// The 36 × 8 bearing of `p` (its grid set here) at 1 kN, spun up from rest to 300 rpm
    /// within the first millisecond (a ramp: a speed jump is not an input the journal
    /// integrator accepts at rest) and held, `ms` communication steps of 1 ms in all.
    pub(crate) fn spun_up(mut p: Params, ms: usize) -> Model {
        (p.n_theta, p.n_z) = (36, 8);
        let mut m = Model::new(p).unwrap();
        m.initialize(0.0, 1000.0).unwrap();
        let w = 300.0 * std::f64::consts::PI / 30.0;
        for k in 0..ms {
            let inputs = StepInputs {
                speed: if k == 0 { 0.0 } else { w },
                speed_rate: if k == 0 { w / 1e-3 } else { 0.0 },
                load: 1000.0,
            };
            m.step(1e-3, &inputs).unwrap();
        }
        m
    }
}
