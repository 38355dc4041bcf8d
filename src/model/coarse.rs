//! The start of a rigid-film equilibrium from the same equilibrium on a grid of half the cells
//! in each direction (nested iteration): the coarse point gives the journal position within
//! the discretisation difference of the two grids and the cavitation set within a coarse cell,
//! so that the fine Newton / active-set iteration needs about three factorisations instead of
//! the six to ten it needs from the short-bearing start (README "Steady points"). The coarse
//! level is itself started from its own coarse level while that is not too small.
//!
//! The coarse model is the fine one's parameters on the halved grid with the heat model off:
//! the state's viscosity and thermal growth are carried over, averaged over the fine cells of
//! each coarse cell, and the coarse pressure seeds the fine cavitation set, cell by cell.
//! Only without the load–deformation coupling (the elastic shell's equilibrium is a converged
//! coupled solve at every Newton step, and its coarse counterpart would need a shell model of
//! its own) and with the built-in contact law (a user law cannot be copied).
#![forbid(unsafe_code)]

use super::state::State;
use super::Model;
use crate::grid::Grid;
use crate::params::Params;

/// Smallest coarse grid built: below it a factorisation costs little and the coarse point
/// would differ from the fine one by more than it saves.
pub(crate) const COARSE_MIN_THETA: usize = 36;
pub(crate) const COARSE_MIN_Z: usize = 8;

/// Parameters of the coarse level of a model with `p`, if it has one.
pub(crate) fn coarse_params(p: &Params) -> Option<Params> {
    if p.elastic_on || p.n_theta / 2 < COARSE_MIN_THETA || p.n_z / 2 < COARSE_MIN_Z {
        return None;
    }
    let mut c = p.clone();
    c.n_theta = p.n_theta / 2;
    c.n_z = p.n_z / 2;
    c.thermal_on = false;
    Some(c)
}

/// Coarse cell column (or ring) of fine column `i` of `n_fine` when there are `n_coarse`: the
/// one holding the fine cell's centre (below `n_coarse` for every i < n_fine, as
/// 2i + 1 < 2 n_fine).
fn coarse_of(i: usize, n_fine: usize, n_coarse: usize) -> usize {
    (2 * i + 1) * n_coarse / (2 * n_fine)
}

/// `dst` per coarse cell: the mean of `src` over the fine cells whose centres it holds.
fn restrict(fine: &Grid, coarse: &Grid, src: &[f64], dst: &mut [f64]) {
    let mut count = vec![0usize; coarse.len()];
    dst.iter_mut().for_each(|v| *v = 0.0);
    for k in 0..fine.n_z {
        let kc = coarse_of(k, fine.n_z, coarse.n_z);
        for i in 0..fine.n_theta {
            let c = coarse.idx(coarse_of(i, fine.n_theta, coarse.n_theta), kc);
            dst[c] += src[fine.idx(i, k)];
            count[c] += 1;
        }
    }
    for (v, &n) in dst.iter_mut().zip(&count) {
        *v /= n.max(1) as f64;
    }
}

/// The same along z only (a field per axial ring).
fn restrict_axial(n_fine: usize, src: &[f64], dst: &mut [f64]) {
    let n_coarse = dst.len();
    let mut count = vec![0usize; n_coarse];
    dst.iter_mut().for_each(|v| *v = 0.0);
    for (k, &v) in src.iter().enumerate() {
        let kc = coarse_of(k, n_fine, n_coarse);
        dst[kc] += v;
        count[kc] += 1;
    }
    for (v, &n) in dst.iter_mut().zip(&count) {
        *v /= n.max(1) as f64;
    }
}

/// `dst` per fine cell: the value of the coarse cell holding its centre. (Piecewise constant:
/// a bilinear interpolation moves the zero contour, the cavitation boundary, half a coarse
/// cell into the cavitated side, where the coarse pressure is zero on one side only; from it
/// the fine iteration at 144 × 32 took five factorisations instead of four.)
fn prolong(coarse: &Grid, fine: &Grid, src: &[f64], dst: &mut [f64]) {
    for k in 0..fine.n_z {
        let kc = coarse_of(k, fine.n_z, coarse.n_z);
        for i in 0..fine.n_theta {
            dst[fine.idx(i, k)] = src[coarse.idx(coarse_of(i, fine.n_theta, coarse.n_theta), kc)];
        }
    }
}

/// The rigid-film equilibrium under `load` at `omega` on the coarse level, with the fields of
/// the fine state `st`: its position, and `st.p` set to the coarse pressure (the seed of the
/// fine cavitation set). `None` (and `st` unchanged) if the coarse point is not found; the
/// fine iteration then starts from the short-bearing closed form.
pub(crate) fn coarse_start(
    coarse: &mut Model,
    fine: &Grid,
    st: &mut State,
    load: f64,
    omega: f64,
) -> Option<[f64; 2]> {
    let mut cst = coarse.state.clone();
    restrict(fine, &coarse.core.grid, &st.eta, &mut cst.eta);
    restrict(fine, &coarse.core.grid, &st.delta_tb, &mut cst.delta_tb);
    restrict_axial(fine.n_z, &st.delta_tj, &mut cst.delta_tj);
    cst.delta_e.iter_mut().for_each(|v| *v = 0.0);
    cst.time = st.time;
    let (pos, _) = coarse.equilibrium_point(&mut cst, load, omega).ok()?;
    prolong(&coarse.core.grid, fine, &cst.p, &mut st.p);
    Some(pos)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each fine cell maps to the coarse cell holding its centre, on even and odd grids: the
    /// halves of an even grid pair up, and every coarse cell receives at least one fine cell.
    #[test]
    fn fine_cells_map_to_the_coarse_cell_holding_their_centre() {
        assert_eq!(
            (0..8).map(|i| coarse_of(i, 8, 4)).collect::<Vec<_>>(),
            [0, 0, 1, 1, 2, 2, 3, 3]
        );
        // 9 fine centres at (i + ½)/9 of the span, 4 coarse cells of ¼ each: the centre of
        // fine cell 6 is at 0.722, in the third coarse cell [0.5, 0.75).
        assert_eq!(
            (0..9).map(|i| coarse_of(i, 9, 4)).collect::<Vec<_>>(),
            [0, 0, 1, 1, 2, 2, 2, 3, 3]
        );
    }

    /// Restriction averages, prolongation copies: a field linear in the fine column index
    /// restricts to the means of its pairs, and prolonging that back gives each fine cell its
    /// pair's mean; a field per ring likewise.
    #[test]
    fn restriction_averages_and_prolongation_copies() {
        let fine = Grid::new(8, 4, 0.05, 0.04);
        let coarse = Grid::new(4, 2, 0.05, 0.04);
        let src: Vec<f64> = (0..fine.len())
            .map(|c| (c % 8) as f64 + 10.0 * (c / 8) as f64)
            .collect();
        let mut dst = vec![0.0; coarse.len()];
        restrict(&fine, &coarse, &src, &mut dst);
        for kc in 0..2 {
            for ic in 0..4 {
                // Mean of columns 2ic, 2ic + 1 and rings 2kc, 2kc + 1.
                let want = (2 * ic) as f64 + 0.5 + 10.0 * ((2 * kc) as f64 + 0.5);
                assert_eq!(dst[coarse.idx(ic, kc)], want, "cell ({ic}, {kc})");
            }
        }
        let mut back = vec![0.0; fine.len()];
        prolong(&coarse, &fine, &dst, &mut back);
        for k in 0..4 {
            for i in 0..8 {
                assert_eq!(back[fine.idx(i, k)], dst[coarse.idx(i / 2, k / 2)]);
            }
        }
        let mut axial = [0.0; 2];
        restrict_axial(4, &[1.0, 3.0, 5.0, 9.0], &mut axial);
        assert_eq!(axial, [2.0, 7.0]);
    }

    /// The rigid isothermal smooth 1 kN / 1000 rpm point (`steady --load 1000`) at 144 × 32,
    /// with and without the coarse levels (72 × 16 and 36 × 8). Measured: 4 fine
    /// factorisations from the coarse point (plus 9 on the coarse levels, a quarter and a
    /// sixteenth of the cells), 6 from the short-bearing start; bound 4 with and at least 6
    /// without. Both end on the same fine point: the eccentricity ratio within 1e-7 (each
    /// stops at a force residual of 1e-7 of the load, which moves the journal by ~1e-7 W/|K|,
    /// about 1e-9 of the clearance here; measured difference 5e-11).
    #[test]
    fn the_coarse_point_starts_the_fine_equilibrium_in_fewer_factorisations() {
        let run = |with_coarse: bool| {
            let mut p = Params::default();
            p.n_theta = 144;
            p.n_z = 32;
            p.roughness_on = false;
            p.elastic_on = false;
            p.thermal_on = false;
            let mut m = Model::new(p).unwrap();
            assert!(m.coarse.is_some());
            if !with_coarse {
                m.coarse = None;
            }
            let (f0, _) = m.reynolds_counts();
            let omega = 1000.0 * std::f64::consts::PI / 30.0;
            m.initialize_at_speed(0.0, 1000.0, omega).unwrap();
            let (f1, _) = m.reynolds_counts();
            // The coarse counts are the sum over the levels.
            let mut levels = (0, 0);
            let mut level = m.coarse.as_deref();
            while let Some(c) = level {
                let (f, b) = c.reynolds_counts();
                levels = (levels.0 + f, levels.1 + b);
                level = c.coarse.as_deref();
            }
            assert_eq!(m.coarse_reynolds_counts(), levels);
            (f1 - f0, m.outputs().eccentricity_ratio, levels.0)
        };
        let (with, eps_with, coarse_f) = run(true);
        let (without, eps_without, none_f) = run(false);
        eprintln!(
            "fine factorisations {with} (coarse {coarse_f}) against {without}; eps {eps_with} {eps_without}"
        );
        assert!(
            with <= 4,
            "{with} fine factorisations from the coarse point"
        );
        assert!(without >= 6, "{without} from the short-bearing start");
        assert!(coarse_f > 0 && none_f == 0);
        assert!((eps_with - eps_without).abs() < 1e-7);
    }

    /// The coarse level exists only for the rigid film and halves both directions while they
    /// stay at or above the smallest coarse grid; the heat model is off on it.
    #[test]
    fn the_coarse_level_is_the_halved_rigid_grid_without_heat() {
        let mut p = Params::default();
        p.elastic_on = false;
        p.n_theta = 2 * COARSE_MIN_THETA;
        p.n_z = 2 * COARSE_MIN_Z + 1;
        let c = coarse_params(&p).expect("a coarse level");
        assert_eq!(
            (c.n_theta, c.n_z, c.thermal_on),
            (COARSE_MIN_THETA, COARSE_MIN_Z, false)
        );
        p.n_theta = 2 * COARSE_MIN_THETA - 1;
        assert!(coarse_params(&p).is_none());
        p.n_theta = 2 * COARSE_MIN_THETA;
        p.n_z = 2 * COARSE_MIN_Z - 1;
        assert!(coarse_params(&p).is_none());
        p.n_z = 2 * COARSE_MIN_Z;
        p.elastic_on = true;
        assert!(coarse_params(&p).is_none());
    }
}
