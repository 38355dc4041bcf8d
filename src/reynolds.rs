//! Transient average Reynolds equation with the Reynolds cavitation condition (docs/model.md §3).
//!
//! Finite volumes on the uniform θ×z grid of [`crate::grid`], x = R θ:
//!
//! ∂/∂x(k_x ∂p/∂x) + ∂/∂z(k_z ∂p/∂z) = (U/2) ∂(h̄_T + σφ_s)/∂x + φ_c ∂h/∂t,
//! k_x = φ_x h³/(12η), k_z = φ_z h³/(12η),
//!
//! in the conservative mean-gap form of docs/model.md §3: the Couette flux through a face is
//! (U/2)(h̄_T + σφ_s) with the face value the arithmetic mean of the two cells (central
//! differencing, second order) in the full film, blended towards the upstream cell's value
//! (first-order upwind) where the surfaces are in asperity contact (per-cell weight
//! [`FilmCoeffs::upwind`], set by the coupled model from H = h/σ). There the Poiseuille
//! conductance is tiny and the wedge term dominates; with central differences a cell's source
//! does not depend on its own gap (odd–even decoupling), which makes the load–deformation
//! iteration oscillate. Upwinding there is the usual EHL remedy (Venner & Lubrecht 2000). The
//! squeeze term is the cell's φ_c ∂h/∂t times its area (the
//! paper's ∂(φ_c h)/∂x treats φ_c h as the mean gap; both agree for H ≳ 3). Face conductances
//! are harmonic means of the cell values; the ends z = 0, L are at ambient (gauge 0) half a cell
//! from the last centres; θ is periodic; oil-hole cells are held at the supply pressure.
//!
//! Writing the discrete balance as A p = b with A the (symmetric, positive definite, M-matrix)
//! Poiseuille operator, the Reynolds (Swift–Stieber) condition is the linear complementarity
//! problem p ≥ 0, w = A p − b ≥ 0, p·w = 0 (w is the cell's net outflow: where the film is
//! cavitated the wedge wants more oil than it gets). It is solved by a primal–dual active-set
//! method (Hintermüller, Ito & Kunisch 2003; finite and monotone for M-matrices): cavitated cells
//! become identity rows and columns, so one sparsity pattern — and one symbolic Cholesky — serves
//! every active set, and each iteration is one numeric factorisation and one solve. The active set
//! is warm-started from the previous pressure. No clipping is involved.
#![forbid(unsafe_code)]

use crate::grid::Grid;
use crate::linsolve::{BandCholesky, SolveError, SpdSolver};
use crate::roughness::Surfaces;

/// Per-cell film coefficients of one solve.
#[derive(Clone, Debug, Default)]
pub struct FilmCoeffs {
    /// k_x = φ_x h³/(12η) [m³/(Pa s)]
    pub kx: Vec<f64>,
    /// k_z = φ_z h³/(12η) [m³/(Pa s)]
    pub kz: Vec<f64>,
    /// Couette film h̄_T + σφ_s [m]
    pub couette: Vec<f64>,
    /// Squeeze source per cell: φ_c ∂h/∂t [m/s]
    pub squeeze: Vec<f64>,
    /// Upwind weight of the Couette face value per cell, 0 (central) … 1 (upwind).
    pub upwind: Vec<f64>,
}

/// Couette film at the east face of cell c (east neighbour ce), U ≥ 0: central mean blended
/// with the upstream (c) value by the larger upwind weight of the two cells [m].
#[inline]
pub fn couette_face(f: &FilmCoeffs, c: usize, ce: usize) -> f64 {
    let w = f.upwind[c].max(f.upwind[ce]);
    (1.0 - w) * 0.5 * (f.couette[c] + f.couette[ce]) + w * f.couette[c]
}

impl FilmCoeffs {
    pub fn new(n: usize) -> Self {
        FilmCoeffs {
            kx: vec![0.0; n],
            kz: vec![0.0; n],
            couette: vec![0.0; n],
            squeeze: vec![0.0; n],
            upwind: vec![0.0; n],
        }
    }
}

/// Per-cell flow quantities of the film assembled with the coefficients, which the forces and
/// the heat model reuse.
#[derive(Clone, Debug, Default)]
pub struct FlowFactors {
    /// Film thickness of the pressure-flow and shear terms
    /// ([`Surfaces::flow_thickness`]) [m].
    pub h_flow: Vec<f64>,
    /// Contact factor φ_c = ∂h̄_T/∂h.
    pub phi_c: Vec<f64>,
    /// Pressure flow factors φ_x, φ_z.
    pub phi_x: Vec<f64>,
    pub phi_z: Vec<f64>,
}

impl FlowFactors {
    pub fn new(n: usize) -> Self {
        FlowFactors {
            h_flow: vec![0.0; n],
            phi_c: vec![0.0; n],
            phi_x: vec![1.0; n],
            phi_z: vec![1.0; n],
        }
    }
}

/// Why the coefficients could not be assembled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AssembleError {
    /// The film thickness at `cell` is not finite or absurdly large.
    NotFinite { cell: usize },
    /// Smooth surfaces touch at `cell` (no flow thickness left), film thickness `h` [m].
    Touch { cell: usize, h: f64 },
}

/// Upwind weight of the Couette term (see the module header): 1 in asperity contact (H ≤ 1),
/// 0 in the full film (H ≥ 3), a smoothstep between.
#[inline]
pub fn contact_upwind_weight(hh: f64) -> f64 {
    let t = ((3.0 - hh) / 2.0).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// The coefficients of one cell: (k_x, k_z, Couette film, squeeze source, upwind weight) and
/// the flow factors, from h [m], ∂h/∂t [m/s] and η [Pa s].
#[inline]
fn cell_coeffs(
    surfaces: &Surfaces,
    hc: f64,
    dhdt: f64,
    eta: f64,
) -> Option<([f64; 5], crate::roughness::Factors, f64)> {
    let f = surfaces.factors(hc);
    let hf = surfaces.flow_thickness(&f);
    if !(hf > 0.0) {
        return None;
    }
    let k = hf * hf * hf / (12.0 * eta);
    let upwind = if surfaces.rough() {
        contact_upwind_weight(hc / surfaces.sigma())
    } else {
        0.0
    };
    Some((
        [
            f.phi_x * k,
            f.phi_z * k,
            f.h_t + f.sigma_phi_s,
            f.phi_c * dhdt,
            upwind,
        ],
        f,
        hf,
    ))
}

impl FilmCoeffs {
    /// The coefficients of every cell from the film thickness `h` [m], its rate `dhdt` [m/s]
    /// and the viscosity `eta` [Pa s], with the roughness factors of `surfaces`; `h_max` [m]
    /// bounds a sane film. Fills `flow` alongside.
    pub fn assemble(
        &mut self,
        surfaces: &Surfaces,
        h: &[f64],
        dhdt: &[f64],
        eta: &[f64],
        h_max: f64,
        flow: &mut FlowFactors,
    ) -> Result<(), AssembleError> {
        for c in 0..h.len() {
            let hc = h[c];
            if !hc.is_finite() || hc > h_max {
                return Err(AssembleError::NotFinite { cell: c });
            }
            let Some((v, f, hf)) = cell_coeffs(surfaces, hc, dhdt[c], eta[c]) else {
                return Err(AssembleError::Touch { cell: c, h: hc });
            };
            self.kx[c] = v[0];
            self.kz[c] = v[1];
            self.couette[c] = v[2];
            self.squeeze[c] = v[3];
            self.upwind[c] = v[4];
            flow.h_flow[c] = hf;
            flow.phi_c[c] = f.phi_c;
            flow.phi_x[c] = f.phi_x;
            flow.phi_z[c] = f.phi_z;
        }
        Ok(())
    }

    /// Derivatives of every cell's coefficients with respect to its own film thickness h (at
    /// fixed ∂h/∂t and η) into `d`: closed form for smooth surfaces (k = h³/12η, Couette film
    /// h, φ_c = 1), central differences of the per-cell closed forms for rough ones (step
    /// 1e-4 σ: truncation error ~1e-9 relative on the smooth parts of the Patir–Cheng fits;
    /// where a fit is clamped or switches branch the difference averages the two one-sided
    /// slopes). The coefficients must have been assembled from the same fields.
    pub fn derivatives(
        &self,
        surfaces: &Surfaces,
        h: &[f64],
        dhdt: &[f64],
        eta: &[f64],
        d: &mut FilmCoeffs,
    ) {
        if !surfaces.rough() {
            for c in 0..h.len() {
                let k = 3.0 * h[c] * h[c] / (12.0 * eta[c]);
                d.kx[c] = k;
                d.kz[c] = k;
                d.couette[c] = 1.0;
                d.squeeze[c] = 0.0;
                d.upwind[c] = 0.0;
            }
            return;
        }
        let dh = 1e-4 * surfaces.sigma();
        for c in 0..h.len() {
            let up = cell_coeffs(surfaces, h[c] + dh, dhdt[c], eta[c]);
            let dn = cell_coeffs(surfaces, h[c] - dh, dhdt[c], eta[c]);
            let (Some((a, _, _)), Some((b, _, _))) = (up, dn) else {
                // Rough surfaces always have a positive flow thickness; unreachable in
                // practice, a zero derivative is the safe answer.
                d.kx[c] = 0.0;
                d.kz[c] = 0.0;
                d.couette[c] = 0.0;
                d.squeeze[c] = 0.0;
                d.upwind[c] = 0.0;
                continue;
            };
            let s = 0.5 / dh;
            d.kx[c] = (a[0] - b[0]) * s;
            d.kz[c] = (a[1] - b[1]) * s;
            d.couette[c] = (a[2] - b[2]) * s;
            d.squeeze[c] = (a[3] - b[3]) * s;
            d.upwind[c] = (a[4] - b[4]) * s;
        }
    }
}

/// Statistics of one complementarity solve.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LcpStats {
    /// Active-set iterations (= numeric factorisations).
    pub iterations: usize,
}

/// Why a Reynolds solve failed.
#[derive(Clone, Debug, PartialEq)]
pub enum ReynoldsError {
    Linear(SolveError),
    /// The active set did not settle.
    ActiveSetCycling {
        iterations: usize,
        changes: usize,
    },
    /// A coefficient was not finite or not positive.
    BadCoefficient {
        cell: usize,
        what: &'static str,
        value: f64,
    },
}

impl std::fmt::Display for ReynoldsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ReynoldsError::Linear(e) => write!(f, "Reynolds linear solve: {e}"),
            ReynoldsError::ActiveSetCycling { iterations, changes } => write!(
                f,
                "Reynolds active set not settled after {iterations} iterations ({changes} cells still changing)"
            ),
            ReynoldsError::BadCoefficient { cell, what, value } => {
                write!(f, "Reynolds coefficient {what} = {value} at cell {cell}")
            }
        }
    }
}
impl std::error::Error for ReynoldsError {}

/// Reynolds/LCP solver for one grid: pattern, factorisation and buffers, reused across solves.
pub struct ReynoldsSolver {
    grid: Grid,
    solver: SpdSolver,
    /// Positions in `solver.values`: diagonal, east face (c, e), north face (c, c+n_θ).
    pos_diag: Vec<usize>,
    pos_e: Vec<usize>,
    pos_n: Vec<usize>,
    /// Supply pressure of held (oil-hole) cells, NaN elsewhere.
    held: Vec<f64>,
    /// Cavitated set (p = 0) of the current iterate, and the set of the last factorisation.
    active: Vec<bool>,
    factored_active: Vec<bool>,
    /// Conductances of east faces, north faces (to the end at k = n_z−1), south end faces (k = 0).
    g_e: Vec<f64>,
    g_n: Vec<f64>,
    g_s: Vec<f64>,
    /// Right-hand side b of A p = b.
    b: Vec<f64>,
    /// Net outflow residual w = A p − b.
    w: Vec<f64>,
    /// Active-set iteration cap.
    pub max_iterations: usize,
    /// Jacobi scaling diag(A)^(−1/2) of the last factorisation.
    scale: Vec<f64>,
    /// The linear map dh → r of [`ReynoldsSolver::perturbation_rhs`] at one linearisation
    /// point ([`ReynoldsSolver::linearize`]): per east face its coefficients on dh of the cell
    /// and of its east neighbour, per north face those on the cell and its north neighbour,
    /// per cell the coefficient of its own dh (end faces and squeeze).
    lin_ec: Vec<f64>,
    lin_ee: Vec<f64>,
    lin_nc: Vec<f64>,
    lin_nn: Vec<f64>,
    lin_d: Vec<f64>,
    /// The band factorisation of the Reynolds matrix in the ordering that starts after a cut
    /// column (see [`ReynoldsSolver::factor_and_solve`]), the ordering (row → cell, cell →
    /// row), its scratch vector, and whether the last factorisation is the band one.
    band: BandCholesky,
    band_cell: Vec<usize>,
    band_row: Vec<usize>,
    band_x: Vec<f64>,
    band_factored: bool,
    /// Whether a matrix with a cut column is factorised in band form (the default) or, like
    /// one without, by the sparse Cholesky (off only to compare the two in tests).
    pub use_band: bool,
    /// Numeric factorisations (all, and those in band form) and back-substitutions since
    /// construction (statistics).
    factorizations: u64,
    band_factorizations: u64,
    back_substitutions: u64,
    /// Complementarity solves since construction (statistics only).
    solves: u64,
}

const NONE: usize = usize::MAX;

#[inline]
fn harmonic(a: f64, b: f64) -> f64 {
    if a + b > 0.0 {
        2.0 * a * b / (a + b)
    } else {
        0.0
    }
}

/// Directional derivative of [`harmonic`]: d(2ab/(a+b)) for changes da, db.
#[inline]
fn harmonic_derivative(a: f64, b: f64, da: f64, db: f64) -> f64 {
    let s = a + b;
    if s > 0.0 {
        2.0 * (b * b * da + a * a * db) / (s * s)
    } else {
        0.0
    }
}

/// Directional derivative of [`couette_face`] for changes `dc` of the film thickness of the
/// two cells, `d` the per-cell derivatives of the coefficients with respect to h.
#[inline]
fn couette_face_derivative(
    f: &FilmCoeffs,
    d: &FilmCoeffs,
    c: usize,
    ce: usize,
    dh_c: f64,
    dh_e: f64,
) -> f64 {
    // face = ½(C_c + C_e) + w·½(C_c − C_e), w = max(w_c, w_e).
    let (w, dw) = if f.upwind[c] >= f.upwind[ce] {
        (f.upwind[c], d.upwind[c] * dh_c)
    } else {
        (f.upwind[ce], d.upwind[ce] * dh_e)
    };
    let (dcc, dce) = (d.couette[c] * dh_c, d.couette[ce] * dh_e);
    0.5 * (dcc + dce) + 0.5 * dw * (f.couette[c] - f.couette[ce]) + 0.5 * w * (dcc - dce)
}

impl ReynoldsSolver {
    /// Builds the pattern and symbolic factorisation; `held` lists (cell, pressure) pairs held fixed.
    pub fn new(grid: &Grid, held_cells: &[(usize, f64)]) -> Result<ReynoldsSolver, ReynoldsError> {
        let n = grid.len();
        let mut cols: Vec<Vec<usize>> = vec![Vec::new(); n];
        for k in 0..grid.n_z {
            for i in 0..grid.n_theta {
                let c = grid.idx(i, k);
                let (w, e) = grid.west_east(i);
                let mut nb = vec![grid.idx(w, k), grid.idx(e, k), c];
                if k > 0 {
                    nb.push(grid.idx(i, k - 1));
                }
                if k + 1 < grid.n_z {
                    nb.push(grid.idx(i, k + 1));
                }
                let mut rows: Vec<usize> = nb.into_iter().filter(|&r| r <= c).collect();
                rows.sort_unstable();
                rows.dedup();
                cols[c] = rows;
            }
        }
        let solver = SpdSolver::new(n, &cols).map_err(ReynoldsError::Linear)?;
        let mut pos_diag = vec![NONE; n];
        let mut pos_e = vec![NONE; n];
        let mut pos_n = vec![NONE; n];
        for k in 0..grid.n_z {
            for i in 0..grid.n_theta {
                let c = grid.idx(i, k);
                let (_, e) = grid.west_east(i);
                pos_diag[c] = solver.position(c, c).expect("diagonal in pattern");
                pos_e[c] = solver.position(c, grid.idx(e, k)).expect("east in pattern");
                if k + 1 < grid.n_z {
                    pos_n[c] = solver
                        .position(c, grid.idx(i, k + 1))
                        .expect("north in pattern");
                }
            }
        }
        let mut held = vec![f64::NAN; n];
        for &(c, v) in held_cells {
            held[c] = v;
        }
        Ok(ReynoldsSolver {
            grid: grid.clone(),
            pos_diag,
            pos_e,
            pos_n,
            held,
            active: vec![false; n],
            factored_active: vec![false; n],
            g_e: vec![0.0; n],
            g_n: vec![0.0; n],
            g_s: vec![0.0; n],
            b: vec![0.0; n],
            w: vec![0.0; n],
            max_iterations: 200,
            scale: vec![1.0; n],
            lin_ec: vec![0.0; n],
            lin_ee: vec![0.0; n],
            lin_nc: vec![0.0; n],
            lin_nn: vec![0.0; n],
            lin_d: vec![0.0; n],
            band: BandCholesky::new(n, grid.n_z),
            band_cell: vec![0; n],
            band_row: vec![0; n],
            band_x: vec![0.0; n],
            band_factored: false,
            use_band: true,
            factorizations: 0,
            band_factorizations: 0,
            back_substitutions: 0,
            solves: 0,
            solver,
        })
    }

    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// Number of complementarity solves ([`ReynoldsSolver::solve`] calls) since construction.
    pub fn solve_count(&self) -> u64 {
        self.solves
    }

    /// Whether cell c is held at the supply pressure.
    #[inline]
    pub fn is_held(&self, c: usize) -> bool {
        !self.held[c].is_nan()
    }

    /// Net outflow residual w = A p − b of the last solve (≥ 0 in cavitated cells) [m³/s].
    pub fn residual(&self) -> &[f64] {
        &self.w
    }

    /// Numeric factorisations since construction (one per active-set iteration).
    pub fn factorizations(&self) -> u64 {
        self.factorizations
    }

    /// Of those, the factorisations in band form (a cut column, see
    /// [`ReynoldsSolver::factor_and_solve`]).
    pub fn band_factorizations(&self) -> u64 {
        self.band_factorizations
    }

    /// Back-substitutions since construction (one per active-set iteration and one per
    /// perturbation solve).
    pub fn back_substitutions(&self) -> u64 {
        self.back_substitutions
    }

    /// Face conductances and right-hand side from the coefficients; U the surface speed [m/s].
    fn prepare(&mut self, f: &FilmCoeffs, u: f64) -> Result<(), ReynoldsError> {
        let g = &self.grid;
        let (dx, dz) = (g.dx(), g.dz);
        for c in 0..g.len() {
            // The conductances must be positive (a zero one disconnects the cell), the Couette
            // film and the squeeze source only finite.
            for (what, v, positive) in [
                ("k_x", f.kx[c], true),
                ("k_z", f.kz[c], true),
                ("Couette film", f.couette[c], false),
                ("squeeze source", f.squeeze[c], false),
            ] {
                if !v.is_finite() || (positive && !(v > 0.0)) {
                    return Err(ReynoldsError::BadCoefficient {
                        cell: c,
                        what,
                        value: v,
                    });
                }
            }
        }
        for k in 0..g.n_z {
            for i in 0..g.n_theta {
                let c = g.idx(i, k);
                let (_, e) = g.west_east(i);
                let ce = g.idx(e, k);
                self.g_e[c] = harmonic(f.kx[c], f.kx[ce]) * dz / dx;
                self.g_n[c] = if k + 1 < g.n_z {
                    harmonic(f.kz[c], f.kz[g.idx(i, k + 1)]) * dx / dz
                } else {
                    f.kz[c] * dx / (0.5 * dz)
                };
                self.g_s[c] = if k == 0 {
                    f.kz[c] * dx / (0.5 * dz)
                } else {
                    0.0
                };
            }
        }
        let area = g.area();
        for k in 0..g.n_z {
            for i in 0..g.n_theta {
                let c = g.idx(i, k);
                let (w, e) = g.west_east(i);
                let (cw, ce) = (g.idx(w, k), g.idx(e, k));
                let flux_e = 0.5 * u * couette_face(f, c, ce) * dz;
                let flux_w = 0.5 * u * couette_face(f, cw, c) * dz;
                self.b[c] = -(flux_e - flux_w) - area * f.squeeze[c];
            }
        }
        Ok(())
    }

    #[inline]
    fn fixed(&self, c: usize) -> bool {
        self.active[c] || self.is_held(c)
    }

    #[inline]
    fn fixed_value(&self, c: usize) -> f64 {
        if self.is_held(c) {
            self.held[c]
        } else {
            0.0
        }
    }

    #[inline]
    fn diag(&self, c: usize) -> f64 {
        let g = &self.grid;
        let i = c % g.n_theta;
        let k = c / g.n_theta;
        let (w, _) = g.west_east(i);
        let south = if k > 0 {
            self.g_n[g.idx(i, k - 1)]
        } else {
            self.g_s[c]
        };
        self.g_e[c] + self.g_e[g.idx(w, k)] + self.g_n[c] + south
    }

    /// Assembles the reduced matrix and right-hand side for the current active set into
    /// `solver.values` and `rhs`.
    fn assemble(&mut self, rhs: &mut [f64]) {
        let g = (self.grid.n_theta, self.grid.n_z);
        for v in self.solver.values.iter_mut() {
            *v = 0.0;
        }
        for c in 0..g.0 * g.1 {
            rhs[c] = self.b[c];
        }
        for k in 0..g.1 {
            for i in 0..g.0 {
                let c = i + g.0 * k;
                if self.fixed(c) {
                    self.solver.values[self.pos_diag[c]] = 1.0;
                    rhs[c] = self.fixed_value(c);
                    continue;
                }
                self.solver.values[self.pos_diag[c]] = self.diag(c);
            }
        }
        for k in 0..g.1 {
            for i in 0..g.0 {
                let c = i + g.0 * k;
                let e = if i + 1 == g.0 { c + 1 - g.0 } else { c + 1 };
                let (ge, pe) = (self.g_e[c], self.pos_e[c]);
                self.couple(c, e, ge, pe, rhs);
                if k + 1 < g.1 {
                    let (gn, pn) = (self.g_n[c], self.pos_n[c]);
                    self.couple(c, c + g.0, gn, pn, rhs);
                }
            }
        }
    }

    /// Off-diagonal coupling of cells a and b through conductance g_ab at `pos`.
    #[inline]
    fn couple(&mut self, a: usize, b: usize, gab: f64, pos: usize, rhs: &mut [f64]) {
        match (self.fixed(a), self.fixed(b)) {
            (false, false) => self.solver.values[pos] = -gab,
            (false, true) => rhs[a] += gab * self.fixed_value(b),
            (true, false) => rhs[b] += gab * self.fixed_value(a),
            (true, true) => {}
        }
    }

    /// w = A p − b with the full operator (ends at 0).
    fn full_residual(&mut self, p: &[f64]) {
        let g = &self.grid;
        for k in 0..g.n_z {
            for i in 0..g.n_theta {
                let c = g.idx(i, k);
                let (wi, ei) = g.west_east(i);
                let mut ap = self.diag(c) * p[c];
                ap -= self.g_e[c] * p[g.idx(ei, k)] + self.g_e[g.idx(wi, k)] * p[g.idx(wi, k)];
                if k + 1 < g.n_z {
                    ap -= self.g_n[c] * p[g.idx(i, k + 1)];
                }
                if k > 0 {
                    ap -= self.g_n[g.idx(i, k - 1)] * p[g.idx(i, k - 1)];
                }
                self.w[c] = ap - self.b[c];
            }
        }
    }

    /// Solves the complementarity problem; `p` is the warm start on entry (its zero set seeds
    /// the active set) and the solution on exit. `rhs` is scratch of length n.
    pub fn solve(
        &mut self,
        f: &FilmCoeffs,
        u: f64,
        p: &mut [f64],
        rhs: &mut [f64],
    ) -> Result<LcpStats, ReynoldsError> {
        self.solves += 1;
        self.prepare(f, u)?;
        self.seed_active(p);
        let mut stats = LcpStats::default();
        loop {
            let changes = self.iterate(p, rhs)?;
            stats.iterations += 1;
            if changes == 0 {
                break;
            }
            if stats.iterations >= self.max_iterations {
                return Err(ReynoldsError::ActiveSetCycling {
                    iterations: stats.iterations,
                    changes,
                });
            }
        }
        self.finish(p);
        Ok(stats)
    }

    /// One active-set iteration of [`ReynoldsSolver::solve`] for the coefficients `f`: from
    /// the cavitation set seeded by `p` (its zero set) when `seed`, else from the set the last
    /// call left. Returns the number of cells that changed set: 0 means `p` is the solution of
    /// the complementarity problem (and is cleaned as `solve` does); otherwise `p` solves the
    /// balance on the set before the change (it may be negative in a few cells) and the
    /// sensitivities ([`ReynoldsSolver::solve_perturbation`]) are those of that linear system.
    /// Lets an outer Newton iteration move the journal while the set converges.
    pub fn solve_step(
        &mut self,
        f: &FilmCoeffs,
        u: f64,
        p: &mut [f64],
        rhs: &mut [f64],
        seed: bool,
    ) -> Result<usize, ReynoldsError> {
        self.prepare(f, u)?;
        if seed {
            self.seed_active(p);
        }
        let changes = self.iterate(p, rhs)?;
        if changes == 0 {
            self.finish(p);
        }
        Ok(changes)
    }

    /// Cavitation set from a warm start: the non-held cells with p ≤ 0.
    fn seed_active(&mut self, p: &[f64]) {
        for c in 0..self.grid.len() {
            self.active[c] = !self.is_held(c) && p[c] <= 0.0;
        }
    }

    /// Assembly, factorisation and solve on the present set, then the set's update (primal–
    /// dual: cavitated cells with inflow are freed, free cells with p < 0 cavitate); returns
    /// the number of changes.
    fn iterate(&mut self, p: &mut [f64], rhs: &mut [f64]) -> Result<usize, ReynoldsError> {
        let n = self.grid.len();
        self.assemble(rhs);
        self.factor_and_solve(rhs)?;
        self.factored_active.copy_from_slice(&self.active);
        p.copy_from_slice(rhs);
        self.full_residual(p);
        // Scale-aware thresholds keep round-off from flipping cells back and forth.
        let p_scale = p
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()))
            .max(f64::MIN_POSITIVE);
        let w_scale = self
            .b
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()))
            .max(f64::MIN_POSITIVE);
        let mut changes = 0;
        for c in 0..n {
            if self.is_held(c) {
                continue;
            }
            if self.active[c] {
                if self.w[c] < -1e-12 * w_scale {
                    self.active[c] = false;
                    changes += 1;
                }
            } else if p[c] < -1e-13 * p_scale {
                self.active[c] = true;
                changes += 1;
            }
        }
        Ok(changes)
    }

    /// Cavitated cells and free-boundary round-off to exactly zero pressure.
    fn finish(&self, p: &mut [f64]) {
        for c in 0..self.grid.len() {
            if self.active[c] {
                p[c] = 0.0;
            } else if !self.is_held(c) && p[c] < 0.0 {
                // |p| below the round-off threshold: the cell is on the free boundary.
                p[c] = 0.0;
            }
        }
    }

    /// Solves A x = r on the last active set with the last factorisation (held and cavitated
    /// cells get 0): the pressure response to a right-hand-side perturbation, e.g. the squeeze
    /// term of a unit journal velocity.
    pub fn solve_perturbation(&mut self, r: &mut [f64]) {
        for c in 0..self.grid.len() {
            if self.factored_active[c] || self.is_held(c) {
                r[c] = 0.0;
            }
        }
        self.scaled_solve(r);
    }

    /// Right-hand side of the pressure sensitivity to a film-thickness change `dh` per cell:
    /// r = ∂b/∂h·dh − (∂A/∂h·dh) p, with the coefficients `f` of the last solve, their
    /// derivatives `d` ([`FilmCoeffs::derivatives`]), the surface speed `u` [m/s] and the
    /// solution `p`. On the last active set A dp = r (free cells), so
    /// [`ReynoldsSolver::solve_perturbation`] of r is the exact first-order pressure change
    /// (as long as no cell changes between cavitated and pressurised).
    pub fn perturbation_rhs(
        &self,
        f: &FilmCoeffs,
        d: &FilmCoeffs,
        u: f64,
        p: &[f64],
        dh: &[f64],
        r: &mut [f64],
    ) {
        let g = &self.grid;
        let (dx, dz) = (g.dx(), g.dz);
        let area = g.area();
        let nt = g.n_theta;
        r.iter_mut().for_each(|v| *v = 0.0);
        for k in 0..g.n_z {
            for i in 0..nt {
                let c = g.idx(i, k);
                let ce = if i + 1 == nt { c + 1 - nt } else { c + 1 };
                // East face: conductance change and Couette flux change; the flux leaves c
                // and enters ce, the Poiseuille flow dg (p_c − p_e) likewise.
                let dg = harmonic_derivative(f.kx[c], f.kx[ce], d.kx[c] * dh[c], d.kx[ce] * dh[ce])
                    * dz
                    / dx;
                let q = dg * (p[c] - p[ce]);
                let dflux = 0.5 * u * dz * couette_face_derivative(f, d, c, ce, dh[c], dh[ce]);
                r[c] -= q + dflux;
                r[ce] += q + dflux;
                if k + 1 < g.n_z {
                    let cn = c + nt;
                    let dg =
                        harmonic_derivative(f.kz[c], f.kz[cn], d.kz[c] * dh[c], d.kz[cn] * dh[cn])
                            * dx
                            / dz;
                    let q = dg * (p[c] - p[cn]);
                    r[c] -= q;
                    r[cn] += q;
                } else {
                    r[c] -= d.kz[c] * dh[c] * dx / (0.5 * dz) * p[c];
                }
                if k == 0 {
                    r[c] -= d.kz[c] * dh[c] * dx / (0.5 * dz) * p[c];
                }
                r[c] -= area * d.squeeze[c] * dh[c];
            }
        }
    }

    /// Stores the coefficients of the linear map dh → r of [`ReynoldsSolver::perturbation_rhs`]
    /// for the coefficients `f`, their derivatives `d`, the surface speed `u` [m/s] and the
    /// pressure `p`, so that [`ReynoldsSolver::linearized_rhs`] applies it to many dh (the
    /// Krylov iterations of the coupled sensitivities) at five multiply–adds per cell instead
    /// of re-deriving the face derivatives. Same map; only the rounding differs.
    pub fn linearize(&mut self, f: &FilmCoeffs, d: &FilmCoeffs, u: f64, p: &[f64]) {
        let g = &self.grid;
        let (dx, dz) = (g.dx(), g.dz);
        let area = g.area();
        let nt = g.n_theta;
        let end = dx / (0.5 * dz);
        for k in 0..g.n_z {
            for i in 0..nt {
                let c = g.idx(i, k);
                let ce = if i + 1 == nt { c + 1 - nt } else { c + 1 };
                // East face: dg = (∂g/∂h_c) dh_c + (∂g/∂h_e) dh_e (harmonic mean), times the
                // pressure difference, plus the Couette flux change (couette_face_derivative).
                let (a, b) = (f.kx[c], f.kx[ce]);
                let s = a + b;
                let (ga, gb) = if s > 0.0 {
                    (
                        2.0 * b * b * d.kx[c] / (s * s) * dz / dx,
                        2.0 * a * a * d.kx[ce] / (s * s) * dz / dx,
                    )
                } else {
                    (0.0, 0.0)
                };
                let dpe = p[c] - p[ce];
                let upwind_c = f.upwind[c] >= f.upwind[ce];
                let w = if upwind_c { f.upwind[c] } else { f.upwind[ce] };
                let dcouette = f.couette[c] - f.couette[ce];
                let mut fc = 0.5 * d.couette[c] * (1.0 + w);
                let mut fe = 0.5 * d.couette[ce] * (1.0 - w);
                if upwind_c {
                    fc += 0.5 * d.upwind[c] * dcouette;
                } else {
                    fe += 0.5 * d.upwind[ce] * dcouette;
                }
                self.lin_ec[c] = ga * dpe + 0.5 * u * dz * fc;
                self.lin_ee[c] = gb * dpe + 0.5 * u * dz * fe;
                let mut diag = area * d.squeeze[c];
                if k + 1 < g.n_z {
                    let cn = c + nt;
                    let (a, b) = (f.kz[c], f.kz[cn]);
                    let s = a + b;
                    let dpn = p[c] - p[cn];
                    if s > 0.0 {
                        self.lin_nc[c] = 2.0 * b * b * d.kz[c] / (s * s) * dx / dz * dpn;
                        self.lin_nn[c] = 2.0 * a * a * d.kz[cn] / (s * s) * dx / dz * dpn;
                    } else {
                        self.lin_nc[c] = 0.0;
                        self.lin_nn[c] = 0.0;
                    }
                } else {
                    self.lin_nc[c] = 0.0;
                    self.lin_nn[c] = 0.0;
                    diag += d.kz[c] * end * p[c];
                }
                if k == 0 {
                    diag += d.kz[c] * end * p[c];
                }
                self.lin_d[c] = diag;
            }
        }
    }

    /// r = the right-hand side of [`ReynoldsSolver::perturbation_rhs`] for the film change
    /// `dh`, from the map stored by the last [`ReynoldsSolver::linearize`].
    pub fn linearized_rhs(&self, dh: &[f64], r: &mut [f64]) {
        let g = &self.grid;
        let (nt, nz) = (g.n_theta, g.n_z);
        assert!(
            dh.len() == nt * nz && r.len() == nt * nz,
            "linearized_rhs: lengths"
        );
        r.iter_mut().for_each(|v| *v = 0.0);
        // Row by row: the east faces along the row, then the north faces to the next row, then
        // the periodic face's share of the row's first cell. Each cell's terms arrive in the
        // order of a cell-by-cell sweep (west face, own east face and diagonal, own north
        // face, the periodic face last for the first cell), so the sums are the same bit for
        // bit; split so, the row loops have no bounds checks and the north faces vectorise.
        for k in 0..nz {
            let row = k * nt..(k + 1) * nt;
            let (ec, ee, d) = (
                &self.lin_ec[row.clone()],
                &self.lin_ee[row.clone()],
                &self.lin_d[row.clone()],
            );
            let dr = &dh[row.clone()];
            let (done, next) = r.split_at_mut((k + 1) * nt);
            let rr = &mut done[k * nt..];
            for i in 0..nt - 1 {
                let t = ec[i] * dr[i] + ee[i] * dr[i + 1];
                rr[i] -= t + d[i] * dr[i];
                rr[i + 1] += t;
            }
            let l = nt - 1;
            let t_wrap = ec[l] * dr[l] + ee[l] * dr[0];
            rr[l] -= t_wrap + d[l] * dr[l];
            if k + 1 < nz {
                let (nc, nn) = (&self.lin_nc[row.clone()], &self.lin_nn[row]);
                let dn = &dh[(k + 1) * nt..(k + 2) * nt];
                let rn = &mut next[..nt];
                for i in 0..nt {
                    let t = nc[i] * dr[i] + nn[i] * dn[i];
                    rr[i] -= t;
                    rn[i] += t;
                }
            }
            rr[0] += t_wrap;
        }
    }

    /// Symmetric Jacobi scaling S A S (S = diag(A)^(−1/2)) of the assembled matrix, then the
    /// numeric factorisation and the solve of the right-hand side in `rhs`. The conductances
    /// span many decades (h³ from the full film to asperity contact); the scaled matrix has a
    /// unit diagonal, which keeps the Cholesky pivots well away from round-off.
    fn factor_and_solve(&mut self, rhs: &mut [f64]) -> Result<(), ReynoldsError> {
        let n = self.grid.len();
        for c in 0..n {
            self.scale[c] = 1.0 / self.solver.values[self.pos_diag[c]].sqrt();
        }
        self.band_factored = false;
        match self.cut_column().filter(|_| self.use_band) {
            Some(cut) => {
                self.fill_band(cut);
                self.band.factorize().map_err(ReynoldsError::Linear)?;
                self.band_factored = true;
                self.band_factorizations += 1;
            }
            None => {
                self.solver.scale_symmetric(&self.scale);
                self.solver.factorize().map_err(ReynoldsError::Linear)?;
            }
        }
        self.factorizations += 1;
        self.scaled_solve(rhs);
        Ok(())
    }

    /// The first circumferential column whose cells are all fixed (cavitated or held), if any,
    /// on a grid with n_z ≤ n_θ. Such a column decouples its neighbours on either side, so the
    /// matrix of the other cells, ordered along z within a column and from column to column
    /// starting at it, is a band matrix of half-bandwidth n_z without the periodic
    /// wrap-around, whose factorisation costs about (free cells) · n_z²/2 multiply–adds;
    /// otherwise (no such column, or a grid longer in z than round, where that band would be
    /// wider than the sparse factor's fronts) the general sparse factorisation.
    fn cut_column(&self) -> Option<usize> {
        let g = &self.grid;
        if g.n_z > g.n_theta {
            return None;
        }
        (0..g.n_theta).find(|&i| (0..g.n_z).all(|k| self.fixed(g.idx(i, k))))
    }

    /// The Jacobi-scaled matrix S A S (unit diagonal) in band form, in the ordering that starts
    /// with the column `cut` (row (j, k) = j n_z + k for the j-th column from it; the cut's
    /// own cells, all fixed, are the first n_z rows), the fixed cells as identity rows.
    fn fill_band(&mut self, cut: usize) {
        let g = &self.grid;
        let (nt, nz) = (g.n_theta, g.n_z);
        for j in 0..nt {
            let i = (cut + j) % nt;
            for k in 0..nz {
                let c = g.idx(i, k);
                self.band_cell[j * nz + k] = c;
                self.band_row[c] = j * nz + k;
            }
        }
        self.band.clear();
        for k in 0..nz {
            for i in 0..nt {
                let c = g.idx(i, k);
                let r = self.band_row[c];
                if self.fixed(c) {
                    self.band.set_identity(r);
                    continue;
                }
                let s = self.scale[c];
                self.band
                    .set(r, r, self.solver.values[self.pos_diag[c]] * s * s);
                let e = g.idx(g.west_east(i).1, k);
                if !self.fixed(e) {
                    // Neither side of the cut: the east neighbour is the next column's row.
                    let re = self.band_row[e];
                    let a = self.solver.values[self.pos_e[c]] * s * self.scale[e];
                    self.band.set(r.max(re), r.min(re), a);
                }
                if k + 1 < nz {
                    let cn = c + nt;
                    if !self.fixed(cn) {
                        let a = self.solver.values[self.pos_n[c]] * s * self.scale[cn];
                        self.band.set(r + 1, r, a);
                    }
                }
            }
        }
    }

    /// Solves with the scaled factorisation: x = S (S A S)⁻¹ S b.
    fn scaled_solve(&mut self, b: &mut [f64]) {
        self.back_substitutions += 1;
        if self.band_factored {
            for (x, &c) in self.band_x.iter_mut().zip(&self.band_cell) {
                *x = b[c] * self.scale[c];
            }
            self.band.solve_in_place(&mut self.band_x);
            for (x, &c) in self.band_x.iter().zip(&self.band_cell) {
                b[c] = x * self.scale[c];
            }
            return;
        }
        for (v, s) in b.iter_mut().zip(&self.scale) {
            *v *= s;
        }
        self.solver.solve_in_place(b);
        for (v, s) in b.iter_mut().zip(&self.scale) {
            *v *= s;
        }
    }

    /// Unconstrained solve (no cavitation, held cells kept), for comparisons only.
    pub fn solve_unconstrained(
        &mut self,
        f: &FilmCoeffs,
        u: f64,
        p: &mut [f64],
    ) -> Result<(), ReynoldsError> {
        self.prepare(f, u)?;
        self.active.iter_mut().for_each(|a| *a = false);
        self.factored_active.iter_mut().for_each(|a| *a = false);
        let mut rhs = vec![0.0; self.grid.len()];
        self.assemble(&mut rhs);
        self.factor_and_solve(&mut rhs)?;
        p.copy_from_slice(&rhs);
        self.full_residual(p);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Film coefficients of a smooth wedge on a 16 x 4 grid and its solver.
    fn wedge() -> (Grid, FilmCoeffs, ReynoldsSolver) {
        let g = Grid::new(16, 4, 0.05, 0.05);
        let f = wedge_on(&g);
        let s = ReynoldsSolver::new(&g, &[]).unwrap();
        (g, f, s)
    }

    /// The wedge's coefficients on the grid g: h = 40 µm (1 + 0.8 cos θ), η = 0.01 Pa s.
    fn wedge_on(g: &Grid) -> FilmCoeffs {
        let mut f = FilmCoeffs::new(g.len());
        for k in 0..g.n_z {
            for i in 0..g.n_theta {
                let c = g.idx(i, k);
                let h = 4e-5 * (1.0 + 0.8 * g.cos[i]);
                f.kx[c] = h.powi(3) / (12.0 * 0.01);
                f.kz[c] = f.kx[c];
                f.couette[c] = h;
            }
        }
        f
    }

    /// Each coefficient check at its boundary, with the coefficient and value it reports:
    /// the conductances must be finite and positive, the Couette film and squeeze source finite
    /// (zero and negative admissible).
    #[test]
    fn bad_coefficients_are_refused_with_what_and_where() {
        let (g, f0, mut s) = wedge();
        let (mut p, mut rhs) = (vec![0.0; g.len()], vec![0.0; g.len()]);
        let bad = |v: f64, what: &'static str| {
            Err::<LcpStats, _>(ReynoldsError::BadCoefficient {
                cell: 5,
                what,
                value: v,
            })
        };
        let mut solve = |set: &dyn Fn(&mut FilmCoeffs)| {
            let mut f = f0.clone();
            set(&mut f);
            p.iter_mut().for_each(|v| *v = 0.0);
            s.solve(&f, 10.0, &mut p, &mut rhs)
        };
        for v in [0.0, -1e-12, f64::INFINITY] {
            assert_eq!(solve(&|f| f.kx[5] = v), bad(v, "k_x"));
            assert_eq!(solve(&|f| f.kz[5] = v), bad(v, "k_z"));
        }
        assert!(matches!(
            solve(&|f| f.kx[5] = f64::NAN),
            Err(ReynoldsError::BadCoefficient { cell: 5, what: "k_x", value }) if value.is_nan()
        ));
        for v in [f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(solve(&|f| f.couette[5] = v), bad(v, "Couette film"));
            assert_eq!(solve(&|f| f.squeeze[5] = v), bad(v, "squeeze source"));
        }
        assert!(solve(&|f| f.couette[5] = 0.0).is_ok());
        assert!(solve(&|f| f.squeeze[5] = -1e-3).is_ok());
        assert!(solve(&|_| ()).is_ok());
    }

    /// θ is periodic: the solution of a film turned by `shift` columns is the solution turned,
    /// to round-off (1e-9 of the largest pressure: the two factorisations order the unknowns
    /// differently), with the seam between the last column and the first inside the pressure
    /// zone, next to a held cell and next to the cavitated zone in turn.
    #[test]
    fn the_solution_turns_with_the_film() {
        let (g, f0, _) = wedge();
        let n = g.n_theta;
        for hold in [0, 3, 8, 15] {
            let solve = |shift: usize| {
                let mut f = FilmCoeffs::new(g.len());
                for k in 0..g.n_z {
                    for i in 0..n {
                        let (c, c0) = (g.idx((i + shift) % n, k), g.idx(i, k));
                        f.kx[c] = f0.kx[c0];
                        f.kz[c] = f0.kz[c0];
                        f.couette[c] = f0.couette[c0];
                    }
                }
                let held: Vec<(usize, f64)> = (0..g.n_z)
                    .map(|k| (g.idx((hold + shift) % n, k), 2e5))
                    .collect();
                let mut s = ReynoldsSolver::new(&g, &held).unwrap();
                let (mut p, mut rhs) = (vec![1.0; g.len()], vec![0.0; g.len()]);
                s.solve(&f, 10.0, &mut p, &mut rhs).unwrap();
                p
            };
            let p0 = solve(0);
            let p_max = p0.iter().cloned().fold(0.0, f64::max);
            assert!(
                p0.iter().filter(|&&v| v == 0.0).count() > 4,
                "a cavitated zone"
            );
            for shift in [1, 5, 11] {
                let p = solve(shift);
                for k in 0..g.n_z {
                    for i in 0..n {
                        let (a, b) = (p[g.idx((i + shift) % n, k)], p0[g.idx(i, k)]);
                        assert!(
                            (a - b).abs() <= 1e-9 * p_max,
                            "hold {hold}, shift {shift}, cell ({i}, {k}): {a} against {b}"
                        );
                    }
                }
            }
        }
    }

    /// The active-set iteration one step at a time (`solve_step`, for an outer Newton
    /// iteration) ends on the solution of `solve`, bit for bit; the steps before it leave the
    /// balance on the set before the change, not cleaned (the first, unconstrained, is negative
    /// in the diverging film).
    #[test]
    fn solve_step_by_step_ends_on_the_solution() {
        let (g, f, mut s) = wedge();
        let n = g.len();
        let (mut p_ref, mut rhs) = (vec![1.0; n], vec![0.0; n]);
        s.solve(&f, 10.0, &mut p_ref, &mut rhs).unwrap();
        let mut p = vec![1.0; n];
        let mut steps = 0;
        loop {
            let changes = s
                .solve_step(&f, 10.0, &mut p, &mut rhs, steps == 0)
                .unwrap();
            steps += 1;
            if changes == 0 {
                break;
            }
            if steps == 1 {
                // From p > 0 everywhere the first step is the unconstrained balance.
                assert!(p.iter().any(|&v| v < 0.0), "the first step is not cleaned");
            }
            assert!(steps < 50);
        }
        assert!(steps >= 2, "{steps} steps");
        assert_eq!(p, p_ref);
        assert!(p.iter().all(|&v| v >= 0.0));
    }

    /// The pressure response to a right-hand-side perturbation is zero in the cavitated and
    /// held cells (they keep their pressure) and, elsewhere, solves the balance of the free
    /// cells: checked against the difference of two solves whose squeeze source differs by
    /// the perturbation (the cavitation set unchanged by it), to 1e-8 of the largest response
    /// (the difference of two solves 1e-9 apart keeps about 7 of 16 digits; measured 3.2e-10).
    #[test]
    fn the_perturbation_response_is_that_of_the_free_cells() {
        let (g, f, _) = wedge();
        let n = g.len();
        let held: Vec<(usize, f64)> = (0..g.n_z).map(|k| (g.idx(2, k), 1e5)).collect();
        let mut s = ReynoldsSolver::new(&g, &held).unwrap();
        let (mut p0, mut rhs) = (vec![1.0; n], vec![0.0; n]);
        s.solve(&f, 10.0, &mut p0, &mut rhs).unwrap();
        let active: Vec<bool> = (0..n).map(|c| p0[c] == 0.0 && !s.is_held(c)).collect();
        assert!(active.iter().any(|&a| a) && active.iter().any(|&a| !a));
        let mut r = vec![1.0; n];
        s.solve_perturbation(&mut r);
        // A squeeze source of eps per unit area in every cell adds −area·eps to each cell's
        // right-hand side: the response to r = −area·eps everywhere on the free cells.
        let eps = 1e-9;
        let mut f2 = f.clone();
        f2.squeeze.iter_mut().for_each(|q| *q += eps);
        let mut p1 = p0.clone();
        s.solve(&f2, 10.0, &mut p1, &mut rhs).unwrap();
        let r_max = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let mut worst = 0.0f64;
        for c in 0..n {
            if active[c] || s.is_held(c) {
                assert_eq!(r[c], 0.0, "cell {c} keeps its pressure");
            } else {
                let fd = (p1[c] - p0[c]) / (-g.area() * eps);
                worst = worst.max((r[c] - fd).abs() / r_max);
                assert!(
                    (r[c] - fd).abs() <= 1e-8 * r_max,
                    "cell {c}: {} against {fd}",
                    r[c]
                );
            }
        }
        eprintln!("perturbation against the difference of two solves: {worst:e} of the largest");
    }

    /// The band form and the sparse Cholesky give the same solution. The wedge cavitates whole
    /// columns of its divergent part, so after the first active-set iteration (from a
    /// pressurised start, no cut yet) its matrices are factorised in band form; a film
    /// squeezed everywhere (no sliding, the journal approaching) stays pressurised, has no cut
    /// and is factorised by the sparse Cholesky alone, as is the wedge on a grid longer in z
    /// than round (16 × 4 transposed: 4 × 16); on a square grid (8 × 8) the band form is
    /// still taken. Pressures and the perturbation
    /// response (a back-substitution on the last factorisation) equal those of the sparse
    /// Cholesky to 1e-12 of the largest (round-off of two orderings of one factorisation).
    #[test]
    fn a_cut_column_is_factorised_in_band_form_with_the_same_solution() {
        let (g, wedge_f, _) = wedge();
        let mut squeezed = wedge_f.clone();
        squeezed.squeeze.iter_mut().for_each(|q| *q = -1e-3);
        let tall = Grid::new(4, 16, 0.05, 0.05);
        let tall_f = wedge_on(&tall);
        let square = Grid::new(8, 8, 0.05, 0.05);
        let square_f = wedge_on(&square);
        for (name, g, f, u, band_form) in [
            ("wedge", &g, &wedge_f, 10.0, true),
            ("squeezed", &g, &squeezed, 0.0, false),
            ("tall wedge", &tall, &tall_f, 10.0, false),
            ("square wedge", &square, &square_f, 10.0, true),
        ] {
            let n = g.len();
            let mut band = ReynoldsSolver::new(g, &[]).unwrap();
            let mut sparse = ReynoldsSolver::new(g, &[]).unwrap();
            sparse.use_band = false;
            let mut out = Vec::new();
            for s in [&mut band, &mut sparse] {
                let (mut p, mut rhs) = (vec![1.0; n], vec![0.0; n]);
                s.solve(f, u, &mut p, &mut rhs).unwrap();
                let mut r: Vec<f64> = (0..n).map(|c| (c as f64).sin()).collect();
                s.solve_perturbation(&mut r);
                out.push((p, r));
            }
            assert_eq!(sparse.band_factorizations(), 0, "{name}");
            let p = &out[0].0;
            let cut = (0..g.n_theta).any(|i| (0..g.n_z).all(|k| p[g.idx(i, k)] == 0.0));
            if band_form {
                assert!(cut, "{name}: a cavitated column");
                // All but the first factorisation (of the pressurised start).
                assert!(band.band_factorizations() >= 1, "{name}");
                assert_eq!(
                    band.band_factorizations() + 1,
                    band.factorizations(),
                    "{name}"
                );
            } else {
                // The squeezed film has no cut; the tall wedge has one, but its band would be
                // n_z = 16 wide.
                assert_eq!(cut, name == "tall wedge", "{name}");
                assert_eq!(band.band_factorizations(), 0, "{name}");
            }
            for (a, b) in [(&out[0].0, &out[1].0), (&out[0].1, &out[1].1)] {
                let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                for c in 0..n {
                    assert!(
                        (a[c] - b[c]).abs() <= 1e-12 * scale,
                        "{name} cell {c}: {} vs {}",
                        a[c],
                        b[c]
                    );
                }
            }
        }
    }

    /// The counters: solves, factorisations and back-substitutions, each counted as done.
    #[test]
    fn the_solver_counts_its_work() {
        let (g, f, mut s) = wedge();
        let (mut p, mut rhs) = (vec![0.0; g.len()], vec![0.0; g.len()]);
        assert_eq!(
            (s.solve_count(), s.factorizations(), s.back_substitutions()),
            (0, 0, 0)
        );
        let mut iterations = 0;
        for _ in 0..2 {
            p.iter_mut().for_each(|v| *v = 1.0);
            iterations += s.solve(&f, 10.0, &mut p, &mut rhs).unwrap().iterations as u64;
        }
        assert_eq!(s.solve_count(), 2);
        // One factorisation and one solve per active-set iteration (the wedge cavitates, so
        // the set changes once at least from the all-pressurised start).
        assert!(iterations >= 4, "{iterations} active-set iterations");
        assert_eq!(s.factorizations(), iterations);
        assert_eq!(s.back_substitutions(), iterations);
    }

    /// The harmonic mean of two face conductances and its derivative where both vanish: 0, not
    /// 0/0.
    #[test]
    fn harmonic_mean_of_two_zeros_is_zero() {
        assert_eq!(harmonic(0.0, 0.0), 0.0);
        assert_eq!(harmonic_derivative(0.0, 0.0, 1.0, 2.0), 0.0);
        assert_eq!(harmonic(1.0, 3.0), 1.5);
        assert_eq!(harmonic_derivative(1.0, 3.0, 1.0, 0.0), 2.0 * 9.0 / 16.0);
    }

    /// The Couette face flux's derivative against central differences of the face flux, in the
    /// blend band of the contact-zone upwinding (0 < w < 1 and w changing with h), on rough
    /// surfaces: relative 1e-6 (differences of step 1e-4 σ of smooth closed forms; the
    /// coefficient derivatives themselves are such differences, ~1e-9).
    #[test]
    fn couette_face_derivative_matches_differences_in_the_blend_band() {
        let sigma = 1e-6;
        let rough = Surfaces::new(true, sigma, sigma / 2f64.sqrt(), sigma / 2f64.sqrt(), 1.0);
        let coeffs = |h: [f64; 2]| {
            let mut f = FilmCoeffs::new(2);
            let mut flow = FlowFactors::new(2);
            f.assemble(&rough, &h, &[0.0; 2], &[0.01; 2], 1e-3, &mut flow)
                .unwrap();
            (f, flow)
        };
        for (h, dh) in [
            ([1.8 * sigma, 2.4 * sigma], [1.0, 0.3]),
            ([2.4 * sigma, 1.8 * sigma], [0.3, -1.0]),
            ([2.9 * sigma, 1.2 * sigma], [-0.5, 1.0]),
        ] {
            let (f, _) = coeffs(h);
            let mut d = FilmCoeffs::new(2);
            f.derivatives(&rough, &h, &[0.0; 2], &[0.01; 2], &mut d);
            assert!(f.upwind[0] > 0.0 && f.upwind[0] < 1.0, "{:?}", f.upwind);
            let e = 1e-4 * sigma;
            let at = |s: f64| {
                let (g, _) = coeffs([h[0] + s * e * dh[0], h[1] + s * e * dh[1]]);
                couette_face(&g, 0, 1)
            };
            let fd = (at(1.0) - at(-1.0)) / (2.0 * e);
            let an = couette_face_derivative(&f, &d, 0, 1, dh[0], dh[1]);
            assert!(
                (an - fd).abs() <= 1e-6 * fd.abs(),
                "h {h:?}: {an} against {fd}"
            );
        }
    }

    /// Every error prints what went wrong with its figures.
    #[test]
    fn errors_print_their_figures() {
        let s = ReynoldsError::ActiveSetCycling {
            iterations: 7,
            changes: 3,
        }
        .to_string();
        assert!(s.contains('7') && s.contains("3 cells"), "{s}");
        let s = ReynoldsError::BadCoefficient {
            cell: 12,
            what: "k_z",
            value: -2.5,
        }
        .to_string();
        assert!(s.contains("k_z = -2.5") && s.contains("cell 12"), "{s}");
    }

    /// The film checks of the assembly, each at its boundary: a thickness that is not finite
    /// or above the sane bound is `NotFinite` (not a touch: the caller reports them
    /// differently), the bound itself is admissible, and smooth surfaces touch at h = 0
    /// exactly as well as below it.
    #[test]
    fn assembly_refuses_bad_and_touching_films_at_their_boundaries() {
        let smooth = Surfaces::new(false, 1e-6, 0.7e-6, 0.7e-6, 1.0);
        let h_max = 1e-3;
        let run = |s: &Surfaces, h_mid: f64| {
            let h = [2e-5, h_mid, 2e-5];
            let mut f = FilmCoeffs::new(3);
            let mut flow = FlowFactors::new(3);
            f.assemble(s, &h, &[0.0; 3], &[0.01; 3], h_max, &mut flow)
        };
        assert_eq!(
            run(&smooth, f64::NAN),
            Err(AssembleError::NotFinite { cell: 1 })
        );
        assert_eq!(
            run(&smooth, f64::INFINITY),
            Err(AssembleError::NotFinite { cell: 1 })
        );
        assert_eq!(
            run(&smooth, 2.0 * h_max),
            Err(AssembleError::NotFinite { cell: 1 })
        );
        assert_eq!(run(&smooth, h_max), Ok(()));
        assert_eq!(
            run(&smooth, 0.0),
            Err(AssembleError::Touch { cell: 1, h: 0.0 })
        );
        assert_eq!(
            run(&smooth, -1e-7),
            Err(AssembleError::Touch { cell: 1, h: -1e-7 })
        );
        assert_eq!(run(&smooth, 1e-9), Ok(()));
        // Rough surfaces keep a flow thickness where the nominal gap closes.
        let rough = smooth.with_roughness(true);
        assert_eq!(run(&rough, 0.0), Ok(()));
        assert_eq!(run(&rough, -2e-6), Ok(()));
    }

    /// The active-set thresholds are relative to the problem's own scales (the largest
    /// pressure, the largest source): Reynolds' equation is linear in the surface speed, so
    /// the wedge's solution at 1e-3, 10 and 1e4 m/s, each from the all-cavitated start (every
    /// pressurised cell has to be freed), is the same field scaled by the speed — the same
    /// cavitation set, the same number of active-set iterations and the pressures to 1e-12 of
    /// the largest (round-off of the scaled arithmetic, measured at most 4e-16). Thresholds in
    /// absolute units would free no cell at the lowest speed or flip cells on round-off at the
    /// highest.
    #[test]
    fn the_solution_scales_with_the_speed_over_seven_decades() {
        let (g, f, mut s) = wedge();
        let n = g.len();
        let solve = |s: &mut ReynoldsSolver, u: f64| {
            let (mut p, mut rhs) = (vec![0.0; n], vec![0.0; n]);
            let stats = s.solve(&f, u, &mut p, &mut rhs).unwrap();
            (p, stats.iterations)
        };
        let (p10, it10) = solve(&mut s, 10.0);
        let p_max = p10.iter().cloned().fold(0.0, f64::max);
        assert!(p_max > 0.0 && it10 >= 2, "the start is not the solution");
        for u in [1e-3, 1e4] {
            let (p, it) = solve(&mut s, u);
            assert_eq!(it, it10, "active-set iterations at {u} m/s");
            for c in 0..n {
                let scaled = p[c] * 10.0 / u;
                assert_eq!(scaled == 0.0, p10[c] == 0.0, "cell {c}'s set at {u} m/s");
                assert!(
                    (scaled - p10[c]).abs() <= 1e-12 * p_max,
                    "cell {c} at {u} m/s: {scaled} against {}",
                    p10[c]
                );
            }
        }
    }

    /// A cavitated cell whose residual is exactly zero — inside a stretch of uniform gap in the
    /// cavitated zone, where no Couette flow is lost or gained and every neighbour is at zero
    /// pressure — is a degenerate cell of the complementarity problem (p = 0 and w = 0): it
    /// stays cavitated, so a solve warm-started from its own solution ends in one active-set
    /// iteration (one factorisation) with the same field bit for bit. A test that admitted
    /// w = 0 as inflow would free those cells and take a second iteration.
    #[test]
    fn a_cavitated_cell_with_zero_residual_stays_cavitated() {
        let (g, mut f, _) = wedge();
        let n = g.len();
        // The gap rises through the diverging half (i = 8…15); columns 11…14 held at the gap
        // of column 11, so the faces between columns 11 and 14 carry the same Couette flow.
        for k in 0..g.n_z {
            let c11 = g.idx(11, k);
            for i in 12..=14 {
                let c = g.idx(i, k);
                f.kx[c] = f.kx[c11];
                f.kz[c] = f.kz[c11];
                f.couette[c] = f.couette[c11];
            }
        }
        let mut s = ReynoldsSolver::new(&g, &[]).unwrap();
        let (mut p, mut rhs) = (vec![1.0; n], vec![0.0; n]);
        s.solve(&f, 10.0, &mut p, &mut rhs).unwrap();
        for k in 0..g.n_z {
            for i in 12..=13 {
                let c = g.idx(i, k);
                assert_eq!((p[c], s.residual()[c]), (0.0, 0.0), "cell ({i}, {k})");
            }
        }
        let mut p_again = p.clone();
        let stats = s.solve(&f, 10.0, &mut p_again, &mut rhs).unwrap();
        assert_eq!(stats.iterations, 1);
        assert_eq!(p_again, p);
    }

    /// A free cell whose exact pressure is zero (it sits on the free boundary) gets a pressure
    /// of round-off size and either sign from the factorisation. Constructed on a ring of
    /// eight cells: cell 3 alone is free, its west neighbour held at +a and its east one at
    /// −a·G_w/G_e (G the two face conductances), so that their inflows cancel in exact
    /// arithmetic; 24 choices of the three cells' conductances. In each: the round-off stays
    /// within the relative threshold (1e-13 of the largest pressure), so the cell stays free
    /// and the solve ends in one active-set iteration; a negative one is set to exactly zero
    /// (no negative pressure leaves a solve) and the held cells keep their values, the
    /// negative one included. The unconstrained solve (the same factorisation) shows the raw
    /// values: some of the cases must give a negative one, or the clean-up would go untested.
    #[test]
    fn a_free_boundary_cell_keeps_its_set_and_loses_its_round_off() {
        let g = Grid::new(8, 1, 0.05, 0.05);
        let n = g.len();
        let a = 2.0e6;
        let mut negative_before = 0;
        for case in 0..24 {
            let x = case as f64;
            let kx = [1.0 + 0.37 * x, 0.3 + 0.113 * x * x, 2.0 + (0.7 * x).sin()];
            let mut f = FilmCoeffs::new(n);
            for c in 0..n {
                f.kx[c] = 1e-12;
                f.kz[c] = 1e-12;
                f.couette[c] = 3e-5;
            }
            for (j, c) in [2, 3, 4].into_iter().enumerate() {
                f.kx[c] = kx[j] * 1e-12;
            }
            let v_east = -a * harmonic(kx[0], kx[1]) / harmonic(kx[1], kx[2]);
            let held: Vec<(usize, f64)> = (0..n)
                .filter(|&c| c != 3)
                .map(|c| {
                    let v = match c {
                        2 => a,
                        4 => v_east,
                        _ => 0.0,
                    };
                    (c, v)
                })
                .collect();
            let mut s = ReynoldsSolver::new(&g, &held).unwrap();
            let mut raw = vec![0.0; n];
            s.solve_unconstrained(&f, 0.0, &mut raw).unwrap();
            assert!(raw[3].abs() <= 1e-13 * a, "case {case}: {}", raw[3]);
            if raw[3] < 0.0 {
                negative_before += 1;
            }
            let (mut p, mut rhs) = (vec![1.0; n], vec![0.0; n]);
            let stats = s.solve(&f, 0.0, &mut p, &mut rhs).unwrap();
            assert_eq!(stats.iterations, 1, "case {case}");
            assert!(!s.active[3], "case {case}: cell 3 cavitated");
            assert_eq!(p[3], raw[3].max(0.0), "case {case}");
            for &(c, v) in &held {
                assert_eq!(p[c], v, "case {case}: held cell {c}");
            }
        }
        assert!(negative_before >= 3, "{negative_before} of 24 negative");
    }
}
