//! The film of one solve: thickness, its rate, the Reynolds coefficients and flow factors, the
//! asperity contact pressure, and the Reynolds solver that owns the factorisation.
#![forbid(unsafe_code)]

use super::error::{failed, Failure, ModelError};
use super::state::State;
use super::Core;
use crate::film::{film_rate, film_thickness};
use crate::reynolds::{AssembleError, FilmCoeffs, FlowFactors, ReynoldsSolver};

/// Film fields of the last solve and the Reynolds solver; allocated once per model.
pub(crate) struct FilmWork {
    pub reynolds: ReynoldsSolver,
    pub coeffs: FilmCoeffs,
    pub flow: FlowFactors,
    /// Film thickness [m], its rate ∂h/∂t [m/s] and the contact pressure [Pa] per cell.
    pub h: Vec<f64>,
    pub dhdt: Vec<f64>,
    pub pc: Vec<f64>,
    /// Right-hand side buffer of the Reynolds solve.
    pub rhs: Vec<f64>,
}

impl FilmWork {
    pub fn new(reynolds: ReynoldsSolver, n: usize) -> FilmWork {
        FilmWork {
            reynolds,
            coeffs: FilmCoeffs::new(n),
            flow: FlowFactors::new(n),
            h: vec![0.0; n],
            dhdt: vec![0.0; n],
            pc: vec![0.0; n],
            rhs: vec![0.0; n],
        }
    }

    /// Film thickness, coefficients and contact pressure for the journal at `pos` moving at
    /// `vel`, with the deflection `delta_e` and the state's thermal growth and viscosity. A
    /// film thicker than 100 clearances anywhere (a deflection or growth gone astray) is
    /// refused as not finite.
    pub fn fill(
        &mut self,
        core: &Core,
        st: &State,
        delta_e: &[f64],
        pos: [f64; 2],
        vel: [f64; 2],
    ) -> Result<(), ModelError> {
        let g = &core.grid;
        film_thickness(
            g,
            core.params.clearance,
            pos[0],
            pos[1],
            delta_e,
            &st.delta_tb,
            &st.delta_tj,
            &mut self.h,
        );
        film_rate(g, vel[0], vel[1], &mut self.dhdt);
        self.coeffs
            .assemble(
                &core.surfaces,
                &self.h,
                &self.dhdt,
                &st.eta,
                100.0 * core.params.clearance,
                &mut self.flow,
            )
            .map_err(|e| {
                failed(
                    st.time,
                    match e {
                        AssembleError::NotFinite { cell } => Failure::FilmNotFinite { cell },
                        AssembleError::Touch { cell, h } => Failure::SmoothContact { cell, h },
                    },
                )
            })?;
        for (pc, &h) in self.pc.iter_mut().zip(&self.h) {
            *pc = core.contact.pressure(h);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use crate::model::error::{Failure, ModelError};
    use crate::model::Model;
    use crate::params::Params;

    /// A deflection that opens one cell's film beyond 100 clearances is refused there as a
    /// film that is not finite; one that opens it to 50 clearances is a film.
    #[test]
    fn a_film_beyond_a_hundred_clearances_is_refused() {
        let mut m = Model::new(Params {
            n_theta: 36,
            n_z: 8,
            ..Params::default()
        })
        .unwrap();
        let c = m.core.params.clearance;
        let st = m.state.clone();
        let cell = 40;
        for (open, refused) in [(50.0, false), (100.5, true)] {
            let mut delta = vec![0.0; st.p.len()];
            delta[cell] = open * c;
            let r =
                m.ws.solver
                    .film
                    .fill(&m.core, &st, &delta, [0.0; 2], [0.0; 2]);
            match r {
                Err(ModelError::NoConvergence {
                    failure: Failure::FilmNotFinite { cell: at },
                    ..
                }) => assert!(refused && at == cell, "{open} C refused at cell {at}"),
                Ok(()) => assert!(!refused, "{open} C accepted"),
                Err(e) => panic!("{open} C: {e}"),
            }
        }
    }
}
