//! Forces of a film solve on the journal (paper eq. 14–16): fluid and asperity contact forces,
//! the friction force, and the total force with the external load.
#![forbid(unsafe_code)]

use super::film::FilmWork;
use super::state::{FilmForces, State};
use super::Core;

/// Fluid and contact forces and the friction force from the film of `film` and pressure `p`.
pub(crate) fn integrate_forces(
    core: &Core,
    film: &FilmWork,
    st: &State,
    p: &[f64],
    omega: f64,
) -> FilmForces {
    let g = &core.grid;
    let area = g.area();
    let u = omega * core.params.journal_radius();
    let mu = core.params.contact_mu;
    let (mut fh, mut fc, mut fr) = ([0.0; 2], [0.0; 2], 0.0);
    for k in 0..g.n_z {
        for i in 0..g.n_theta {
            let c = g.idx(i, k);
            let (w, e) = g.west_east(i);
            let (cs, sn) = (g.cos[i], g.sin[i]);
            fh[0] -= p[c] * cs * area;
            fh[1] -= p[c] * sn * area;
            let pc = film.pc[c];
            fc[0] -= pc * cs * area;
            fc[1] -= pc * sn * area;
            let dpdx = (p[g.idx(e, k)] - p[g.idx(w, k)]) / (2.0 * g.dx());
            let hf = film.flow.h_flow[c];
            fr += (st.eta[c] * u / hf + 0.5 * hf * dpdx) * area + mu * pc * area;
        }
    }
    FilmForces {
        f_h: fh,
        f_c: fc,
        friction: fr,
        omega,
        lcp_iterations: 0,
        coupling_iterations: 0,
    }
}

/// Total force on the journal [N]: film + contact + external load.
pub(crate) fn total_force(core: &Core, f: &FilmForces, load: f64) -> [f64; 2] {
    [
        f.f_h[0] + f.f_c[0] + load * core.load_dir[0],
        f.f_h[1] + f.f_c[1] + load * core.load_dir[1],
    ]
}

#[cfg(test)]
mod tests {
    use crate::model::Model;
    use crate::params::Params;

    /// The friction force on the journal is the Couette shear Σ η U/h A plus the Poiseuille
    /// part Σ (h/2) ∂p/∂x A, which, summed by parts around the periodic circumference, is the
    /// classical (e × F)/(2R) of the journal (its torque exceeds the Couette one by e W sin φ/2,
    /// Raimondi–Boyd's (R/C) f = … + ε sin φ/2): on the model's grid, with the central
    /// difference of h = C − x cos θ − y sin θ, exactly (sin Δθ/Δx)·(x F_y − y F_x)/2 with the
    /// film's fluid force F. Rigid, smooth, isothermal, 72 × 16, 1000 rpm: at ε = 0 the
    /// Petroff force η U A / C, A = 2πRL the bore area (the pressure, the supply pressure's, sums to nothing
    /// against a uniform film), at ε = 0.6 Couette plus that term, positive (the journal ahead
    /// of the load line). Both to 1e-12 (sums of 1 152 terms of one sign, round-off ~1e-14).
    #[test]
    fn friction_is_couette_shear_plus_the_pressure_couple() {
        let p = Params {
            n_theta: 72,
            n_z: 16,
            roughness_on: false,
            elastic_on: false,
            thermal_on: false,
            ..Params::default()
        };
        let mut m = Model::new(p).unwrap();
        let omega = 1000.0 * std::f64::consts::PI / 30.0;
        let u = omega * m.core.params.journal_radius();
        let c = m.core.params.clearance;
        for eps in [0.0, 0.6] {
            let f = m.steady_at_eccentricity(eps, omega).unwrap();
            let g = &m.core.grid;
            let eta = &m.state.eta;
            let couette: f64 = m
                .film()
                .iter()
                .zip(eta)
                .map(|(h, eta)| eta * u / h * g.area())
                .sum();
            let [x, y] = m.state.pos;
            let couple = 0.5 * g.d_theta.sin() / g.dx() * (x * f.f_h[1] - y * f.f_h[0]);
            eprintln!(
                "ε = {eps}: friction {} N, Couette {couette} N, pressure couple {couple} N",
                f.friction
            );
            if eps == 0.0 {
                let petroff = eta[0] * u * g.area() * (g.n_theta * g.n_z) as f64 / c;
                assert!(eta.iter().all(|&e| e == eta[0]), "isothermal viscosity");
                assert!(
                    (couette / petroff - 1.0).abs() < 1e-12,
                    "{couette} against {petroff}"
                );
                assert_eq!(couple, 0.0);
            } else {
                assert!(couple > 1e-3 * couette, "pressure couple {couple} N");
            }
            let expected = couette + couple;
            assert!(
                (f.friction / expected - 1.0).abs() < 1e-12,
                "ε = {eps}: friction {} N against {expected} N",
                f.friction
            );
        }
    }

    /// The asperities' friction is μ times the asperity normal force, μ Σ p_c A (paper
    /// eq. 16): on a rough rigid film in contact (ε = 1.02, isothermal, 72 × 16, 100 rpm) the
    /// friction with μ = 0.1 and 0.25 exceeds that with μ = 0 by μ Σ p_c A, the film and its
    /// pressures being the same (μ enters nothing else with the heat model off), to 1e-12.
    #[test]
    fn asperity_friction_is_mu_times_the_asperity_load() {
        let omega = 100.0 * std::f64::consts::PI / 30.0;
        let run = |mu: f64| {
            let mut m = Model::new(Params {
                n_theta: 72,
                n_z: 16,
                elastic_on: false,
                thermal_on: false,
                contact_mu: mu,
                ..Params::default()
            })
            .unwrap();
            let f = m.steady_at_eccentricity(1.02, omega).unwrap();
            let area = m.core.grid.area();
            let asperity_load: f64 = m.ws.solver.film.pc.iter().map(|pc| pc * area).sum();
            (f.friction, asperity_load)
        };
        let (f0, w_c) = run(0.0);
        assert!(w_c > 10.0, "asperity load {w_c} N");
        for mu in [0.1, 0.25] {
            let (f, w) = run(mu);
            assert_eq!(w, w_c);
            eprintln!(
                "μ = {mu}: friction {f} N, without asperity friction {f0} N, Σ p_c A = {w_c} N"
            );
            assert!(
                ((f - f0) / (mu * w_c) - 1.0).abs() < 1e-12,
                "μ = {mu}: {} N against {} N",
                f - f0,
                mu * w_c
            );
        }
    }

    /// The equilibrium balances the load along its own line: with the load 30° off the
    /// vertical (−60°), the film and contact forces of the point are −W (cos, sin) of that
    /// angle to the iteration's 1e-7 of the load (rigid, smooth, isothermal, 72 × 16, 1 kN,
    /// 1000 rpm), each component checked by hand.
    #[test]
    fn the_equilibrium_balances_the_load_along_its_line() {
        let angle = -std::f64::consts::FRAC_PI_3;
        let mut m = Model::new(Params {
            n_theta: 72,
            n_z: 16,
            roughness_on: false,
            elastic_on: false,
            thermal_on: false,
            load_angle: angle,
            ..Params::default()
        })
        .unwrap();
        let load = 1000.0;
        m.initialize_at_speed(0.0, load, 1000.0 * std::f64::consts::PI / 30.0)
            .unwrap();
        let f = &m.state().forces;
        for (k, w) in [angle.cos(), angle.sin()].into_iter().enumerate() {
            let r = f.f_h[k] + f.f_c[k] + load * w;
            assert!(r.abs() <= 1e-7 * load, "component {k}: residual {r} N");
        }
    }
}
