//! Transient 3D heat transfer of shell + oil film + journal as one implicit conduction system
//! (docs/model.md §7; Xiang et al., Tribology International 2020, eq. 10–22).
//!
//! # What is solved
//! The energy equation (paper eq. 10)
//! ρc_p (∂T/∂t + v_θ ∂T/(r∂θ) + v_z ∂T/∂z) = ∇·(k∇T) + Φ
//! in three bodies that form one linear system per time step:
//! - **Shell** (annulus R_B ≤ r ≤ R_B + t_shell, 0 ≤ z ≤ L): 3D (r, θ, z) finite volumes,
//!   `n_r_shell` uniform layers, n_θ × n_z aligned with the bore grid. Cell index
//!   `i + n_theta*(k + n_z*l)`, l = 0 at the bore, l = n_r_shell − 1 at the outer surface.
//!   Radial conductances use the exact cylindrical form kΔθΔz/ln(r₂/r₁).
//! - **Oil film**: (θ, z) × `n_film` uniform layers across h(θ, z) (σ-coordinate ζ/h, ζ from the
//!   journal surface). Cell index `i + n_theta*(k + n_z*m)`, m = 0 at the journal,
//!   m = n_film − 1 at the bore. The film is thin (h ≪ R): its areas and volumes use R_B.
//!   Conduction across the layers and along θ and z (face thickness = mean of the two cells).
//!   Advection by the Couette–Poiseuille profile (paper eq. 13, docs/model.md §7)
//!   v_θ(ζ) = U(1 − ζ/h) − (φ_x/(2η)) ∂p/∂x ζ(h − ζ),  v_z(ζ) = −(φ_z/(2η)) ∂p/∂z ζ(h − ζ),
//!   integrated exactly over each layer at each cell face (face pressure gradient = central
//!   difference of the two cells; at z = 0, L the boundary value p = 0 at distance Δz/2; face
//!   φ/η = mean of the two cells). First-order upwind, in **advective form**: a receiving cell
//!   gets ṁc_p(T_P − T_donor) for each inflow face, nothing for an outflow face. The advective
//!   form keeps a uniform field uniform even where the supplied flow field is not divergence
//!   free (the Reynolds condition is not mass conserving in the cavitated zone, and ∂h/∂t is not
//!   resolved here); where the discrete flow diverges, oil appears or vanishes at the local
//!   temperature.
//! - **Journal** (rotating, circumferentially averaged, paper eq. 20): axisymmetric (r, z) solid
//!   cylinder of radius R_J = R_B − C, `n_r_journal` uniform radial layers, one axial cell per bore
//!   row over the bearing width and, when `journal_length` > L, one extra overhang cell at each
//!   end (cylindrical surface convective). Cell index `kj + n_zj*j`, j = 0 at the axis,
//!   j = n_r_journal − 1 at the surface, kj = 0 at the z < 0 end (see [`ThermalModel::n_zj`]).
//!
//! # Interfaces and boundaries
//! - Bore–oil (eq. 19): temperature and flux continuous. The bore-surface temperature is
//!   eliminated exactly (zero-capacity interface node between the half-cells of the shell and the
//!   bore-side film layer): series conductance G_sG_f/(G_s + G_f), and the asperity friction heat
//!   q_C·A deposited on the interface is split G_s/(G_s+G_f) into the shell and G_f/(G_s+G_f)
//!   into the film — the conduction system partitions it (docs/model.md §7).
//! - Journal–oil (eq. 20): one zero-capacity journal-surface node per bore row, coupled to the
//!   outer journal cell and to every journal-side film cell of that row. It carries one
//!   temperature around the circumference (the circumferential mean), and its balance makes the
//!   journal's surface flux the circumferential mean of the film's flux. These n_z nodes are
//!   extra unknowns of the linear system, not part of [`ThermalState`].
//! - External faces (eq. 21): shell outer surface and ends, journal ends (and overhang surfaces):
//!   k∂T/∂n = −h_h(T − T_∞), as a series conductance (half-cell conduction + 1/(h_h A)).
//!   The film's end faces are adiabatic for conduction (the oil leaving carries its enthalpy).
//! - Oil inlet (eq. 22): the film cells of the oil hole ([`Grid::oil_hole_cells`], the same cells
//!   the Reynolds solve holds at the supply pressure) are an inflow boundary of the
//!   circumferential advection: oil entering a hole cell across a θ-face is at the mixing
//!   temperature T_in = (Q_s T_s + Q_r T_r)/(Q_s + Q_r). Q_r is the mass flow entering the hole
//!   from cells outside it across θ-faces, T_r its flow-weighted temperature, taken from the state at the
//!   **start of the step** (lagged one step; exact at steady state); Q_s is the side leakage
//!   (net outflow through z = 0 and z = L), which the supply replaces (mass conservation).
//!   Oil drawn in through an end face (only with an inward axial pressure gradient) is at T_s.
//!
//! # Heat sources (eq. 11–12)
//! Viscous dissipation: the film total per unit area is the film total of docs/model.md §7,
//! hΦ_L = ηU²/h + (h³/(12η))(φ_x(∂p/∂x)² + φ_z(∂p/∂z)²) (cell-centred central differences of p,
//! p = 0 at the ends), distributed across the layers by the local shear rate of the
//! velocity profile: Couette part uniform, Poiseuille part with weight (h − 2ζ)², plus the
//! Couette×Poiseuille cross term 2η(U/h)(φ_x ∂p/∂x/(2η))(h − 2ζ), which integrates to zero over
//! the film. With φ = 1 this is exactly the local form η[(∂v_θ/∂ζ)² + (∂v_z/∂ζ)²]; with flow
//! factors the film total is that of docs/model.md §7 (φ rather than φ²).
//!
//! # Time integration and linear algebra
//! Backward Euler. The film cells' heat capacity uses the current h. The matrix is assembled by
//! one stamping routine run once at construction to record the sparsity pattern (entries are
//! stamped even when their value is zero, whichever way the flow goes) and every step to write the
//! values, so the pattern is fixed. A is an M-matrix (conduction symmetric, upwind advection adds
//! to the receiving row's diagonal, row diagonally dominant). Each step solves for the increment
//! A ΔT = b − A Tⁿ (its right side is the power imbalance in W, so the solver tolerance is an
//! energy tolerance) by BiCGSTAB preconditioned with ILU(0) on the same pattern
//! ([`SOLVER_TOLERANCE`]), both in the radial-line order (`Geom::line_order`: column by column,
//! each the line of cells through shell and film, whose couplings across the thin layers are
//! the strongest; measured on the coupled start-up, 36 × 8: a quarter of the iterations of the
//! storage order); long steps (from [`TWO_LEVEL_STEP`], or after
//! [`TWO_LEVEL_AFTER`] iterations of ILU(0) alone) with a two-level preconditioner, a coarse
//! correction on aggregates of cells ([`AGGREGATE`]) before the ILU(0) (`krylov.rs`); no
//! allocation after construction. If it does not converge within
//! [`SOLVER_MAX_ITERATIONS`], faer's sparse LU (COLAMD, symbolic analysis once, built on first
//! use) solves the step instead ([`ThermalModel::solver_stats`] counts such steps). The direct
//! LU alone was measured at ≈370 ms per refactorisation at the default grid (3D fill), against a
//! few ms for the preconditioned iteration.
//!
//! # Simplifications (stated plainly)
//! - Thin film: film areas/volumes with R_B; film layers are σ-coordinate layers whose ζ-position
//!   differs between neighbouring cells when h varies (the usual thin-film approximation).
//! - h is floored at [`MIN_FILM_THICKNESS`] for conduction, capacity and dissipation; a contact
//!   zone is treated as a very thin full film.
//! - The shear-flow-factor (σφ_s) terms of the paper's eq. 12–13 are not in the velocity profile
//!   (docs/model.md §7); no rate of change of h enters the energy equation.
//! - The inlet mixing temperature is lagged one step; the hole feeds its cells through their
//!   θ-faces only (axial faces advect as elsewhere).
//! - Constant material properties per body (the paper's k_r = k_θ = k_z).
#![forbid(unsafe_code)]

mod krylov;
mod lu;

use crate::grid::Grid;
use crate::params::Params;
use krylov::Krylov;
pub use krylov::TWO_LEVEL_AFTER;
use lu::LuSolver;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Floor on the film thickness used by the thermal model [m].
pub const MIN_FILM_THICKNESS: f64 = 1e-8;

/// Relative residual ‖r‖/‖b‖ at which the iterative solve of the temperature increment stops.
/// The right side is the step's power imbalance [W], so this bounds the energy error of a step
/// at about √n·1e-12 of the largest power flow.
pub const SOLVER_TOLERANCE: f64 = 1e-12;
/// Iteration cap of BiCGSTAB before the direct LU takes over.
pub const SOLVER_MAX_ITERATIONS: usize = 400;

/// Where the iterative solve of a step's temperature increment starts
/// ([`ThermalModel::step_from`]).
#[derive(Clone, Copy, Debug)]
pub enum InitialGuess {
    /// ΔT = 0.
    Zero,
    /// The increment of this model's last solve (a repeat of a step with nearly the same heat
    /// sources).
    Last,
}

/// Temperature field [K]. Layouts: see the module header (shell `i + nθ(k + n_z l)`, film
/// `i + nθ(k + n_z m)`, journal `kj + n_zj j`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ThermalState {
    pub shell: Vec<f64>,
    pub film: Vec<f64>,
    pub journal: Vec<f64>,
}

/// The bore-oil interface of eq. 19 (its zero-capacity node is eliminated in the solve): the
/// conductances on either side of it, to recover the bore-surface temperature from a state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoreInterface {
    /// Conductance of the shell's bore half-cell (bore face to the centre of layer 0) [W/K].
    g_s: f64,
    /// k_oil · A · n_film: the bore-side film half-layer conductance is 2·this/h [W m/K].
    k_a_nf: f64,
    /// Bore cell area R_B Δθ Δz [m²].
    area: f64,
    n_cells: usize,
    n_film: usize,
}

impl BoreInterface {
    pub fn new(p: &Params, grid: &Grid) -> BoreInterface {
        let rb = p.bearing_radius;
        let rc0 = rb + 0.5 * (p.shell_thickness / p.n_r_shell as f64); // as `rc(0)` of the solve
        let area = grid.area();
        BoreInterface {
            g_s: p.bearing_k * grid.d_theta * grid.dz / (rc0 / rb).ln(),
            k_a_nf: p.oil_k * area * p.n_film as f64,
            area,
            n_cells: grid.len(),
            n_film: p.n_film,
        }
    }

    /// Bore-surface temperature of bore cell `c` [K] from its balance
    /// T_b = (G_s T_shell + G_f T_film + q_C A) / (G_s + G_f): G_s the shell's bore half-cell,
    /// G_f the bore-side film half-layer of thickness `h` [m] (floored as in the solve), `q_c`
    /// the asperity friction heat flux [W/m²] deposited at the interface.
    pub fn temperature(&self, state: &ThermalState, c: usize, h: f64, q_c: f64) -> f64 {
        let g_f = 2.0 * self.k_a_nf / h.max(MIN_FILM_THICKNESS);
        let t_s = state.shell[c];
        let t_f = state.film[c + self.n_cells * (self.n_film - 1)];
        (self.g_s * t_s + g_f * t_f + q_c * self.area) / (self.g_s + g_f)
    }
}

/// Film data per bore cell (all slices of length n_theta*n_z), SI.
pub struct FilmInput<'a> {
    /// Film thickness h [m].
    pub h: &'a [f64],
    /// Fluid pressure p [Pa gauge] (p = 0 at z = 0, L is implied).
    pub p: &'a [f64],
    /// Viscosity η [Pa s].
    pub eta: &'a [f64],
    /// Pressure flow factors φ_x, φ_z [-].
    pub phi_x: &'a [f64],
    pub phi_z: &'a [f64],
    /// Journal surface speed U = ωR_J [m/s].
    pub u: f64,
    /// Asperity friction heat flux q_C = μ_c p_c U [W/m²] per bore cell.
    pub q_contact: &'a [f64],
}

/// Energy flows of one step [W] (and the inlet data of eq. 22).
///
/// generated = convected + oil + stored holds to solver precision (the scheme is conservative).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EnergyBalance {
    /// Heat generated: viscous + contact [W].
    pub generated: f64,
    /// Viscous dissipation in the film [W].
    pub viscous: f64,
    /// Asperity friction heat [W].
    pub contact: f64,
    /// Heat convected from the external faces to the ambient [W].
    pub convected: f64,
    /// Heat carried away by the oil [W]: Σ over every inflow face of ṁc_p(T_receiver − T_inflow),
    /// i.e. outflow enthalpy through the ends minus the enthalpy entering at the inlet (T_in) and
    /// the ends, plus the enthalpy of oil appearing/vanishing where the flow field diverges.
    pub oil: f64,
    /// Rate of change of internal energy [W].
    pub stored: f64,
    /// Supply flow Q_s = side leakage [m³/s].
    pub supply_flow: f64,
    /// Recirculating flow Q_r entering the inlet cells [m³/s].
    pub recirculation_flow: f64,
    /// Inlet mixing temperature T_in [K] (eq. 22).
    pub inlet_temperature: f64,
}

impl EnergyBalance {
    /// generated − convected − oil − stored [W].
    pub fn residual(&self) -> f64 {
        self.generated - self.convected - self.oil - self.stored
    }
}

/// Fixed geometry, material data and conductances.
#[derive(Clone, Debug)]
struct Geom {
    nt: usize,
    nz: usize,
    nrs: usize,
    nf: usize,
    nrj: usize,
    /// Journal axial cells (n_z, + 2 with overhang).
    nzj: usize,
    /// Journal row of bore row 0.
    joff: usize,
    n_shell: usize,
    n_film: usize,
    n_journal: usize,
    n: usize,
    dx: f64,
    dz: f64,
    /// Bore cell area R_B Δθ Δz [m²].
    area: f64,
    // shell, per layer l
    s_cap: Vec<f64>,
    s_gr: Vec<f64>,
    s_gth: Vec<f64>,
    s_gz: Vec<f64>,
    s_gend: Vec<f64>,
    s_gout: f64,
    s_gbore: f64,
    // journal
    j_area: Vec<f64>,
    j_cap: Vec<f64>,
    j_gr: Vec<f64>,
    j_gz: Vec<f64>,
    j_gend: Vec<f64>,
    j_gsurf: Vec<f64>,
    j_gover: f64,
    // oil
    rho_l: f64,
    cp_l: f64,
    k_l: f64,
    t_inf: f64,
    t_s: f64,
    /// Whether bore cell i + n_θ k is an oil-hole (inlet) cell.
    hole: Vec<bool>,
}

/// Cells per aggregate of the two-level preconditioner along θ and z: blocks of 4 × 4 columns
/// (all shell and film layers of those columns in one aggregate), the journal by blocks of 4
/// rows (all its radial layers, with the journal-surface nodes of those rows). Measured on a
/// long step (0.36 s) at the default grid, in the storage order: 57 iterations with ILU(0) alone, 17 with these
/// aggregates (222 of them), 22 with 8 × 4, 16 with 2 × 2 (876 aggregates: a dearer dense LU).
const AGGREGATE: usize = 4;

/// Steps at least this long [s] use the two-level preconditioner from their first iteration;
/// shorter ones start with ILU(0) alone and switch after [`krylov::TWO_LEVEL_AFTER`]
/// iterations. Measured at the default grid in the storage order, before the radial-line
/// order, and not re-measured since (iterations to 1e-9 from a zero start, ILU(0) alone
/// → two-level throughout): 15 → 10 at 15 ms, 22 → 11 at 40 ms, 57 → 17 at 0.36 s; a two-level
/// iteration costs about 1.5 ILU(0) iterations, so the two break even near 15–40 ms. Only the
/// work depends on it: the result is the same to the solver tolerance.
pub const TWO_LEVEL_STEP: f64 = 0.05;

impl Geom {
    /// The order the heat solve factorises and iterates the unknowns in: column by column of
    /// the bore grid (θ fastest), each the radial line from the shell's outer layer through
    /// the shell and the film to the journal-side film layer; then the journal and its surface
    /// nodes as numbered. The radial couplings across the thin layers (a film layer of a
    /// micrometre, a shell layer of millimetres against a cell millimetres to centimetres
    /// wide) are the strongest by far; numbered consecutively, ILU(0) eliminates each line
    /// exactly, where in the storage order (θ, then z, then layer) they lie n_θ·n_z apart and
    /// its dropped fill is of their size.
    fn line_order(&self) -> Vec<usize> {
        let mut order = Vec::with_capacity(self.n);
        for k in 0..self.nz {
            for i in 0..self.nt {
                order.extend((0..self.nrs).rev().map(|l| self.shell(i, k, l)));
                order.extend((0..self.nf).rev().map(|m| self.film(i, k, m)));
            }
        }
        order.extend(self.n_shell + self.n_film..self.n);
        order
    }

    /// The heat solve's iterative solver for the pattern (rp, ci): in the radial-line order
    /// (`line`) or the storage order, with the two-level preconditioner's aggregates.
    fn iterative_solver(&self, rp: &[usize], ci: &[usize], line: bool) -> Result<Krylov, String> {
        let mut krylov = if line {
            Krylov::with_order(rp, ci, &self.line_order())?
        } else {
            Krylov::new(rp, ci)?
        };
        krylov.set_aggregates(self.aggregates())?;
        Ok(krylov)
    }

    /// Aggregate of each unknown for the two-level preconditioner ([`AGGREGATE`]).
    fn aggregates(&self) -> Vec<usize> {
        let (nt, nz) = (self.nt, self.nz);
        let ntb = nt.div_ceil(AGGREGATE);
        let nzb = nz.div_ceil(AGGREGATE);
        let column = |i: usize, k: usize| i / AGGREGATE + ntb * (k / AGGREGATE);
        let mut agg = vec![0; self.n];
        for (c, a) in agg[..self.n_shell + self.n_film].iter_mut().enumerate() {
            let ik = c % (nt * nz);
            *a = column(ik % nt, ik / nt);
        }
        let base = ntb * nzb;
        // journal cell kj + n_zj j: bore row kj − joff (the overhang cells with the end rows)
        let js = self.n_shell + self.n_film;
        for (c, a) in agg[js..js + self.n_journal].iter_mut().enumerate() {
            let k = (c % self.nzj).saturating_sub(self.joff).min(nz - 1);
            *a = base + k / AGGREGATE;
        }
        for k in 0..nz {
            agg[self.surf(k)] = base + k / AGGREGATE;
        }
        agg
    }
    #[inline]
    fn shell(&self, i: usize, k: usize, l: usize) -> usize {
        i + self.nt * (k + self.nz * l)
    }
    #[inline]
    fn film(&self, i: usize, k: usize, m: usize) -> usize {
        self.n_shell + i + self.nt * (k + self.nz * m)
    }
    /// Index in the journal's own field ([`ThermalState::journal`]) of ring j's cell under
    /// bore row k (the overhang cells, when there are any, come first and last in each ring).
    #[inline]
    fn journal_under_row(&self, k: usize, j: usize) -> usize {
        k + self.joff + self.nzj * j
    }
    #[inline]
    fn journal(&self, kj: usize, j: usize) -> usize {
        self.n_shell + self.n_film + kj + self.nzj * j
    }
    #[inline]
    fn surf(&self, k: usize) -> usize {
        self.n_shell + self.n_film + self.n_journal + k
    }
    #[inline]
    fn east(&self, i: usize) -> usize {
        if i + 1 == self.nt {
            0
        } else {
            i + 1
        }
    }
    /// Is the film cell (i, k) an inlet cell (oil hole)?
    #[inline]
    fn is_hole(&self, i: usize, k: usize) -> bool {
        self.hole[i + self.nt * k]
    }
}

/// Per-step film data and scratch, sized at construction.
#[derive(Clone, Debug)]
struct Work {
    /// Floored h per bore cell.
    h: Vec<f64>,
    /// Mass flow [kg/s] through the east face of film cell (i, k, m), positive towards +θ.
    m_th: Vec<f64>,
    /// Mass flow [kg/s] through the face below row k (k = 0..=n_z) of column i, layer m,
    /// positive towards +z: index i + nθ(k + (n_z+1) m).
    m_z: Vec<f64>,
    /// Viscous heat [W] per film cell.
    q_visc: Vec<f64>,
    /// Contact heat [W] per bore cell.
    q_c: Vec<f64>,
    t_in: f64,
    q_s: f64,
    q_r: f64,
    rhs: Vec<f64>,
    t_old: Vec<f64>,
}

/// The transient thermal model: fixed data, factorisation and scratch. The evolving field is
/// [`ThermalState`].
pub struct ThermalModel {
    g: Geom,
    w: Work,
    /// A in compressed rows (= Aᵀ in compressed columns, as the LU stores it).
    row_ptr: Vec<usize>,
    col_idx: Vec<usize>,
    values: Vec<f64>,
    /// Position in `values` of the n-th stamped entry.
    slots: Vec<usize>,
    krylov: Krylov,
    /// Direct sparse LU, built on the first step where BiCGSTAB does not converge.
    lu: Option<LuSolver>,
    /// Temperature increment of the step (unknown of the linear solve).
    delta: Vec<f64>,
    balance: EnergyBalance,
    stats: SolverStats,
    /// Relative residual at which the iterative solve stops ([`SOLVER_TOLERANCE`] unless
    /// set by [`ThermalModel::set_solver_tolerance`]).
    tolerance: f64,
    /// BiCGSTAB iterations allowed per step before the LU fallback
    /// ([`SOLVER_MAX_ITERATIONS`]; the unit tests lower it to reach the fallback).
    max_iterations: usize,
}

/// Linear-solver statistics (cumulative since construction, plus the last step).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SolverStats {
    /// BiCGSTAB iterations of the last step.
    pub last_iterations: usize,
    /// Relative residual of the last step's solve (NaN when the LU solved it).
    pub last_residual: f64,
    /// Steps solved so far.
    pub steps: usize,
    /// BiCGSTAB iterations summed over the steps.
    pub iterations: usize,
    /// Steps that needed the direct LU fallback.
    pub lu_fallbacks: usize,
    /// Steps whose solve switched to the two-level preconditioner.
    pub two_level_steps: usize,
    /// BiCGSTAB iterations with the two-level preconditioner, summed over the steps.
    pub two_level_iterations: usize,
}

/// Receives the stamped entries (row, col, value) of A.
trait Sink {
    fn add(&mut self, r: usize, c: usize, v: f64);
}

/// Records the pattern (stored as Aᵀ: the pair is (col, row) of A).
struct Recorder(Vec<(usize, usize)>);
impl Sink for Recorder {
    #[inline]
    fn add(&mut self, r: usize, c: usize, _v: f64) {
        self.0.push((c, r));
    }
}

/// Writes the values in the recorded order.
struct Writer<'a> {
    slots: &'a [usize],
    values: &'a mut [f64],
    cur: usize,
}
impl Sink for Writer<'_> {
    #[inline]
    fn add(&mut self, _r: usize, _c: usize, v: f64) {
        self.values[self.slots[self.cur]] += v;
        self.cur += 1;
    }
}

#[inline]
fn cond<S: Sink>(s: &mut S, a: usize, b: usize, g: f64) {
    s.add(a, a, g);
    s.add(a, b, -g);
    s.add(b, b, g);
    s.add(b, a, -g);
}

/// Upwind advection through the face between `w` and `e` with mass flow `m` (positive w → e),
/// times c_p. `w_bc`/`e_bc`: oil entering that cell across this face is at `t_in`.
#[inline]
#[allow(clippy::too_many_arguments)]
fn adv<S: Sink>(
    s: &mut S,
    rhs: &mut [f64],
    w: usize,
    e: usize,
    mc: f64,
    w_bc: bool,
    e_bc: bool,
    t_in: f64,
) {
    let to_e = mc.max(0.0);
    let to_w = (-mc).max(0.0);
    s.add(e, e, to_e);
    if e_bc {
        s.add(e, w, 0.0);
        rhs[e] += to_e * t_in;
    } else {
        s.add(e, w, -to_e);
    }
    s.add(w, w, to_w);
    if w_bc {
        s.add(w, e, 0.0);
        rhs[w] += to_w * t_in;
    } else {
        s.add(w, e, -to_w);
    }
}

/// Series conductance of two conductances [W/K] (0 if either is 0).
#[inline]
fn series(a: f64, b: f64) -> f64 {
    if a <= 0.0 || b <= 0.0 {
        0.0
    } else {
        a * b / (a + b)
    }
}

/// ∫_a^b of (U(1 − ζ/h), ζ(h − ζ)) dζ.
#[inline]
fn layer_integrals(h: f64, a: f64, b: f64) -> (f64, f64) {
    let couette = (b - a) - (b * b - a * a) / (2.0 * h);
    let pois = h * (b * b - a * a) / 2.0 - (b * b * b - a * a * a) / 3.0;
    (couette, pois)
}

/// Whether the journal overhangs the bearing at both ends (one extra axial cell each).
fn has_overhang(p: &Params) -> bool {
    0.5 * (p.journal_length - p.bearing_width) > 1e-9 * p.bearing_width
}

/// Lengths of the shell, film and journal fields of a [`ThermalState`] for the parameters
/// (layouts in the module header), without building the model.
pub fn state_sizes(p: &Params) -> [usize; 3] {
    let n = p.n_theta * p.n_z;
    let nzj = p.n_z + if has_overhang(p) { 2 } else { 0 };
    [p.n_r_shell * n, p.n_film * n, p.n_r_journal * nzj]
}

impl Geom {
    fn new(p: &Params, grid: &Grid) -> Result<Geom, String> {
        p.validate().map_err(|e| format!("thermal model: {e}"))?;
        if grid.n_theta < 3 || grid.n_z < 1 {
            return Err(format!(
                "thermal model: grid {}×{} too small",
                grid.n_theta, grid.n_z
            ));
        }
        let rel = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
        if !rel(grid.radius, p.bearing_radius) || !rel(grid.width, p.bearing_width) {
            return Err(format!(
                "thermal model: grid radius/width {}/{} m differ from bearing.radius/width {}/{} m",
                grid.radius, grid.width, p.bearing_radius, p.bearing_width
            ));
        }
        let l_width = p.bearing_width;
        if p.journal_length < l_width * (1.0 - 1e-9) {
            return Err(format!(
                "thermal model: journal.length {} m is shorter than bearing.width {} m",
                p.journal_length, l_width
            ));
        }
        let (nt, nz, nrs, nf, nrj) = (grid.n_theta, grid.n_z, p.n_r_shell, p.n_film, p.n_r_journal);
        let overhang = 0.5 * (p.journal_length - l_width);
        let has_over = has_overhang(p);
        let (nzj, joff) = if has_over { (nz + 2, 1) } else { (nz, 0) };
        let dth = grid.d_theta;
        let dz = grid.dz;
        let rb = p.bearing_radius;
        let dx = rb * dth;
        let area = dx * dz;
        let hh = p.heat_transfer_coefficient;
        let conv = |g_cond: f64, a: f64| series(g_cond, hh * a);

        // shell
        let ks = p.bearing_k;
        let dr = p.shell_thickness / nrs as f64;
        let rf = |l: usize| rb + l as f64 * dr; // face radii
        let rc = |l: usize| rb + (l as f64 + 0.5) * dr; // centre radii
        let ring = |l: usize| 0.5 * dth * (rf(l + 1).powi(2) - rf(l).powi(2)); // (r,θ) area
        let rho_c_s = p.bearing_density * p.bearing_cp;
        let s_cap = (0..nrs).map(|l| rho_c_s * ring(l) * dz).collect();
        let s_gr = (0..nrs.saturating_sub(1))
            .map(|l| ks * dth * dz / (rc(l + 1) / rc(l)).ln())
            .collect();
        let s_gth = (0..nrs).map(|l| ks * dr * dz / (rc(l) * dth)).collect();
        let s_gz = (0..nrs).map(|l| ks * ring(l) / dz).collect();
        let s_gend = (0..nrs)
            .map(|l| conv(ks * ring(l) / (0.5 * dz), ring(l)))
            .collect();
        let ro = rf(nrs);
        let s_gout = conv(ks * dth * dz / (ro / rc(nrs - 1)).ln(), ro * dth * dz);
        let s_gbore = BoreInterface::new(p, grid).g_s;

        // journal
        let kj_ = p.journal_k;
        let rj = p.journal_radius();
        let drj = rj / nrj as f64;
        let rjf = |j: usize| j as f64 * drj;
        let rjc = |j: usize| (j as f64 + 0.5) * drj;
        let j_area: Vec<f64> = (0..nrj)
            .map(|j| PI * (rjf(j + 1).powi(2) - rjf(j).powi(2)))
            .collect();
        let dzj: Vec<f64> = (0..nzj)
            .map(|kj| {
                if has_over && (kj == 0 || kj == nzj - 1) {
                    overhang
                } else {
                    dz
                }
            })
            .collect();
        let rho_c_j = p.journal_density * p.journal_cp;
        let mut j_cap = vec![0.0; nzj * nrj];
        let mut j_gr = vec![0.0; nzj * nrj.saturating_sub(1)];
        let mut j_gz = vec![0.0; (nzj - 1) * nrj];
        for j in 0..nrj {
            for kj in 0..nzj {
                j_cap[kj + nzj * j] = rho_c_j * j_area[j] * dzj[kj];
                if j + 1 < nrj {
                    j_gr[kj + nzj * j] = 2.0 * PI * kj_ * dzj[kj] / (rjc(j + 1) / rjc(j)).ln();
                }
                if kj + 1 < nzj {
                    j_gz[kj + (nzj - 1) * j] = kj_ * j_area[j] / (0.5 * (dzj[kj] + dzj[kj + 1]));
                }
            }
        }
        let j_gend = (0..nrj)
            .map(|j| conv(kj_ * j_area[j] / (0.5 * dzj[0]), j_area[j]))
            .collect();
        let ln_s = (rj / rjc(nrj - 1)).ln();
        let j_gsurf = dzj.iter().map(|&d| 2.0 * PI * kj_ * d / ln_s).collect();
        let j_gover = if has_over {
            conv(2.0 * PI * kj_ * overhang / ln_s, 2.0 * PI * rj * overhang)
        } else {
            0.0
        };

        // oil inlet: the hole's cells (at least one; the inlet needs one even without a hole)
        let mut hole = vec![false; nt * nz];
        let mut cells = grid.oil_hole_cells(p.oil_hole_angle, p.oil_hole_diameter);
        if cells.is_empty() {
            cells = grid.oil_hole_cells(p.oil_hole_angle, f64::MIN_POSITIVE);
        }
        for c in cells {
            hole[c] = true;
        }

        let n_shell = nt * nz * nrs;
        let n_film = nt * nz * nf;
        let n_journal = nzj * nrj;
        Ok(Geom {
            nt,
            nz,
            nrs,
            nf,
            nrj,
            nzj,
            joff,
            n_shell,
            n_film,
            n_journal,
            n: n_shell + n_film + n_journal + nz,
            dx,
            dz,
            area,
            s_cap,
            s_gr,
            s_gth,
            s_gz,
            s_gend,
            s_gout,
            s_gbore,
            j_area,
            j_cap,
            j_gr,
            j_gz,
            j_gend,
            j_gsurf,
            j_gover,
            rho_l: p.oil_density,
            cp_l: p.oil_cp,
            k_l: p.oil_k,
            t_inf: p.ambient_temperature,
            t_s: p.oil_supply_temperature,
            hole,
        })
    }

    /// Stamps the backward-Euler matrix A (into `s`) and right-hand side for the film data in
    /// `w` and the old temperatures `w.t_old`. The sequence of `s.add` calls depends only on the
    /// grid, never on values.
    fn assemble<S: Sink>(&self, s: &mut S, w: &Work, rhs: &mut [f64], dt: f64) {
        let (nt, nz, nrs, nf) = (self.nt, self.nz, self.nrs, self.nf);
        let t_inf = self.t_inf;
        let to = &w.t_old;
        rhs.iter_mut().for_each(|v| *v = 0.0);
        // --- shell
        for l in 0..nrs {
            for k in 0..nz {
                for i in 0..nt {
                    let a = self.shell(i, k, l);
                    let c = self.s_cap[l] / dt;
                    s.add(a, a, c);
                    rhs[a] += c * to[a];
                    cond(s, a, self.shell(self.east(i), k, l), self.s_gth[l]);
                    if k + 1 < nz {
                        cond(s, a, self.shell(i, k + 1, l), self.s_gz[l]);
                    }
                    if l + 1 < nrs {
                        cond(s, a, self.shell(i, k, l + 1), self.s_gr[l]);
                    }
                    let mut g_ext = 0.0;
                    if k == 0 {
                        g_ext += self.s_gend[l];
                    }
                    if k + 1 == nz {
                        g_ext += self.s_gend[l];
                    }
                    if l + 1 == nrs {
                        g_ext += self.s_gout;
                    }
                    s.add(a, a, g_ext);
                    rhs[a] += g_ext * t_inf;
                }
            }
        }
        // --- film
        let (k_l, cp) = (self.k_l, self.cp_l);
        let nff = nf as f64;
        for k in 0..nz {
            for i in 0..nt {
                let c = i + nt * k;
                let h = w.h[c];
                let e = self.east(i);
                let h_e = 0.5 * (h + w.h[e + nt * k]);
                let g_th = k_l * h_e / nff * self.dz / self.dx;
                let g_z = if k + 1 < nz {
                    k_l * 0.5 * (h + w.h[c + nt]) / nff * self.dx / self.dz
                } else {
                    0.0
                };
                let g_across = k_l * self.area / (h / nff);
                let g_half = 2.0 * g_across;
                let cap = self.rho_l * cp * self.area * h / nff / dt;
                let hole_w = self.is_hole(i, k);
                let hole_e = self.is_hole(e, k);
                for m in 0..nf {
                    let f = self.film(i, k, m);
                    s.add(f, f, cap);
                    rhs[f] += cap * to[f] + w.q_visc[c + nt * nz * m];
                    if m + 1 < nf {
                        cond(s, f, self.film(i, k, m + 1), g_across);
                    }
                    let fe = self.film(e, k, m);
                    cond(s, f, fe, g_th);
                    let mth = w.m_th[c + nt * nz * m] * cp;
                    adv(s, rhs, f, fe, mth, hole_w, hole_e, w.t_in);
                    let face = |kk: usize| w.m_z[i + nt * (kk + (nz + 1) * m)] * cp;
                    if k + 1 < nz {
                        let fn_ = self.film(i, k + 1, m);
                        cond(s, f, fn_, g_z);
                        adv(s, rhs, f, fn_, face(k + 1), false, false, w.t_in);
                    }
                    if k == 0 {
                        let inflow = face(0).max(0.0);
                        s.add(f, f, inflow);
                        rhs[f] += inflow * self.t_s;
                    }
                    if k + 1 == nz {
                        let inflow = (-face(nz)).max(0.0);
                        s.add(f, f, inflow);
                        rhs[f] += inflow * self.t_s;
                    }
                }
                // bore interface: shell half-cell in series with the film half-layer, contact heat
                // split between them
                let a = self.shell(i, k, 0);
                let f = self.film(i, k, nf - 1);
                let gs = self.s_gbore;
                cond(s, a, f, series(gs, g_half));
                rhs[a] += w.q_c[c] * gs / (gs + g_half);
                rhs[f] += w.q_c[c] * g_half / (gs + g_half);
                // journal surface node of row k
                cond(s, self.film(i, k, 0), self.surf(k), g_half);
            }
        }
        // --- journal
        let (nzj, nrj) = (self.nzj, self.nrj);
        for j in 0..nrj {
            for kj in 0..nzj {
                let a = self.journal(kj, j);
                let c = self.j_cap[kj + nzj * j] / dt;
                s.add(a, a, c);
                rhs[a] += c * to[a];
                if j + 1 < nrj {
                    cond(s, a, self.journal(kj, j + 1), self.j_gr[kj + nzj * j]);
                }
                if kj + 1 < nzj {
                    cond(s, a, self.journal(kj + 1, j), self.j_gz[kj + (nzj - 1) * j]);
                }
                let mut g_ext = 0.0;
                if kj == 0 {
                    g_ext += self.j_gend[j];
                }
                if kj + 1 == nzj {
                    g_ext += self.j_gend[j];
                }
                if j + 1 == nrj {
                    if kj >= self.joff && kj < self.joff + self.nz {
                        cond(s, a, self.surf(kj - self.joff), self.j_gsurf[kj]);
                    } else {
                        g_ext += self.j_gover;
                    }
                }
                s.add(a, a, g_ext);
                rhs[a] += g_ext * t_inf;
            }
        }
    }

    /// Heat convected to the ambient [W] by the field `t` (same faces as [`Geom::assemble`]).
    fn convected(&self, t: &[f64]) -> f64 {
        let mut q = 0.0;
        for l in 0..self.nrs {
            for k in 0..self.nz {
                for i in 0..self.nt {
                    let mut g = 0.0;
                    if k == 0 {
                        g += self.s_gend[l];
                    }
                    if k + 1 == self.nz {
                        g += self.s_gend[l];
                    }
                    if l + 1 == self.nrs {
                        g += self.s_gout;
                    }
                    q += g * (t[self.shell(i, k, l)] - self.t_inf);
                }
            }
        }
        for j in 0..self.nrj {
            for kj in 0..self.nzj {
                let mut g = 0.0;
                if kj == 0 {
                    g += self.j_gend[j];
                }
                if kj + 1 == self.nzj {
                    g += self.j_gend[j];
                }
                if j + 1 == self.nrj && !(kj >= self.joff && kj < self.joff + self.nz) {
                    g += self.j_gover;
                }
                q += g * (t[self.journal(kj, j)] - self.t_inf);
            }
        }
        q
    }

    /// Heat carried away by the oil [W]: Σ ṁc_p(T_receiver − T_inflow) over all inflow faces,
    /// evaluated from the face flows (independently of the matrix).
    fn oil_heat(&self, w: &Work, t: &[f64]) -> f64 {
        let (nt, nz, nf) = (self.nt, self.nz, self.nf);
        let cp = self.cp_l;
        let mut q = 0.0;
        for m in 0..nf {
            for k in 0..nz {
                for i in 0..nt {
                    let e = self.east(i);
                    let (tw, te) = (t[self.film(i, k, m)], t[self.film(e, k, m)]);
                    let mf = w.m_th[i + nt * (k + nz * m)] * cp;
                    if mf > 0.0 {
                        let src = if self.is_hole(e, k) { w.t_in } else { tw };
                        q += mf * (te - src);
                    } else {
                        let src = if self.is_hole(i, k) { w.t_in } else { te };
                        q += -mf * (tw - src);
                    }
                }
            }
            for k in 0..=nz {
                for i in 0..nt {
                    let mf = w.m_z[i + nt * (k + (nz + 1) * m)] * cp;
                    if k == 0 {
                        q += mf.max(0.0) * (t[self.film(i, 0, m)] - self.t_s);
                    } else if k == nz {
                        q += (-mf).max(0.0) * (t[self.film(i, nz - 1, m)] - self.t_s);
                    } else {
                        // Upwind from either side the same: ṁ > 0 carries T_s into the north
                        // cell, ṁ(T_n − T_s); ṁ < 0 carries T_n into the south one,
                        // −ṁ(T_s − T_n), the same number (no oil hole between rows).
                        let (ts, tn) = (t[self.film(i, k - 1, m)], t[self.film(i, k, m)]);
                        q += mf * (tn - ts);
                    }
                }
            }
        }
        q
    }
}

impl ThermalModel {
    /// Builds the model for the parameters and bore grid: conductances, the sparsity pattern and
    /// all work storage of [`ThermalModel::step`].
    pub fn new(p: &Params, grid: &Grid) -> Result<ThermalModel, String> {
        let g = Geom::new(p, grid)?;
        let nc = g.nt * g.nz;
        let mut w = Work {
            h: vec![p.clearance; nc],
            m_th: vec![0.0; g.n_film],
            m_z: vec![0.0; g.nt * (g.nz + 1) * g.nf],
            q_visc: vec![0.0; g.n_film],
            q_c: vec![0.0; nc],
            t_in: g.t_s,
            q_s: 0.0,
            q_r: 0.0,
            rhs: vec![0.0; g.n],
            t_old: vec![g.t_inf; g.n],
        };
        // pattern
        let mut rec = Recorder(Vec::new());
        let mut rhs = std::mem::take(&mut w.rhs);
        g.assemble(&mut rec, &w, &mut rhs, 1.0);
        w.rhs = rhs;
        let pairs = rec.0;
        let mut columns: Vec<Vec<usize>> = vec![Vec::new(); g.n];
        for &(r, c) in &pairs {
            columns[c].push(r);
        }
        for col in &mut columns {
            col.sort_unstable();
            col.dedup();
        }
        let mut row_ptr = Vec::with_capacity(g.n + 1);
        let mut col_idx = Vec::new();
        row_ptr.push(0);
        for col in &columns {
            col_idx.extend_from_slice(col);
            row_ptr.push(col_idx.len());
        }
        // the stored pair (r, c) is entry (c, r) of A: row c of A, column r
        let pos = |r: usize, c: usize| -> usize {
            let lo = row_ptr[c];
            lo + col_idx[lo..row_ptr[c + 1]]
                .binary_search(&r)
                .expect("entry in pattern")
        };
        let slots = pairs.iter().map(|&(r, c)| pos(r, c)).collect();
        let krylov = g.iterative_solver(&row_ptr, &col_idx, true)?;
        let n = g.n;
        let nnz = col_idx.len();
        let mut model = ThermalModel {
            g,
            w,
            row_ptr,
            col_idx,
            values: vec![0.0; nnz],
            slots,
            krylov,
            lu: None,
            delta: vec![0.0; n],
            balance: EnergyBalance::default(),
            stats: SolverStats::default(),
            tolerance: SOLVER_TOLERANCE,
            max_iterations: SOLVER_MAX_ITERATIONS,
        };
        model.balance.inlet_temperature = model.g.t_s;
        Ok(model)
    }

    fn write_matrix(&mut self, dt: f64) {
        self.values.iter_mut().for_each(|v| *v = 0.0);
        let mut wr = Writer {
            slots: &self.slots,
            values: &mut self.values,
            cur: 0,
        };
        let mut rhs = std::mem::take(&mut self.w.rhs);
        self.g.assemble(&mut wr, &self.w, &mut rhs, dt);
        debug_assert_eq!(wr.cur, self.slots.len());
        self.w.rhs = rhs;
    }

    /// Every node at T_∞ (the paper's initial condition).
    pub fn initial_state(&self) -> ThermalState {
        let t = self.g.t_inf;
        ThermalState {
            shell: vec![t; self.g.n_shell],
            film: vec![t; self.g.n_film],
            journal: vec![t; self.g.n_journal],
        }
    }

    /// Journal axial cells n_zj (n_z, or n_z + 2 when journal.length > bearing.width: one
    /// overhang cell at each end).
    pub fn n_zj(&self) -> usize {
        self.g.nzj
    }

    /// Number of unknowns of the linear system (state cells + n_z journal-surface nodes).
    pub fn n_unknowns(&self) -> usize {
        self.g.n
    }

    fn check(&self, state: &ThermalState, film: &FilmInput, dt: f64) -> Result<(), String> {
        let nc = self.g.nt * self.g.nz;
        if !(dt.is_finite() && dt > 0.0) {
            return Err(format!(
                "thermal step: dt = {dt} s is not a positive finite number"
            ));
        }
        if !film.u.is_finite() {
            return Err(format!(
                "thermal step: surface speed U = {} is not finite",
                film.u
            ));
        }
        let fields: [(&str, &[f64]); 6] = [
            ("h", film.h),
            ("p", film.p),
            ("eta", film.eta),
            ("phi_x", film.phi_x),
            ("phi_z", film.phi_z),
            ("q_contact", film.q_contact),
        ];
        for (name, v) in fields {
            if v.len() != nc {
                return Err(format!(
                    "thermal step: {name} has {} values, expected {nc}",
                    v.len()
                ));
            }
            if let Some(c) = v.iter().position(|x| !x.is_finite()) {
                return Err(format!(
                    "thermal step: {name}[{c}] = {} is not finite",
                    v[c]
                ));
            }
        }
        if let Some(c) = film.eta.iter().position(|&x| x <= 0.0) {
            return Err(format!(
                "thermal step: eta[{c}] = {} Pa s is not positive",
                film.eta[c]
            ));
        }
        for (name, v) in [("phi_x", film.phi_x), ("phi_z", film.phi_z)] {
            if let Some(c) = v.iter().position(|&x| x < 0.0) {
                return Err(format!("thermal step: {name}[{c}] = {} is negative", v[c]));
            }
        }
        let sizes = [
            ("shell", state.shell.len(), self.g.n_shell),
            ("film", state.film.len(), self.g.n_film),
            ("journal", state.journal.len(), self.g.n_journal),
        ];
        for (name, got, want) in sizes {
            if got != want {
                return Err(format!(
                    "thermal step: state.{name} has {got} values, expected {want}"
                ));
            }
        }
        Ok(())
    }

    /// Face flows, heat sources and the inlet mixing temperature for the film data.
    fn prepare(&mut self, film: &FilmInput) {
        let g = &self.g;
        let w = &mut self.w;
        let (nt, nz, nf) = (g.nt, g.nz, g.nf);
        let (dx, dz) = (g.dx, g.dz);
        let rho = g.rho_l;
        let u = film.u;
        for (hc, &h) in w.h.iter_mut().zip(film.h) {
            *hc = h.max(MIN_FILM_THICKNESS);
        }
        let p = film.p;
        let fx = |c: usize| film.phi_x[c] / film.eta[c];
        let fz = |c: usize| film.phi_z[c] / film.eta[c];
        let nff = nf as f64;
        for k in 0..nz {
            for i in 0..nt {
                let c = i + nt * k;
                let e = g.east(i) + nt * k;
                let wst = if i == 0 { nt - 1 } else { i - 1 } + nt * k;
                let h = w.h[c];
                // θ face (east)
                let hf = 0.5 * (h + w.h[e]);
                let gx = 0.5 * (fx(c) + fx(e)) * (p[e] - p[c]) / dx / 2.0;
                for m in 0..nf {
                    let (a, b) = (m as f64 * hf / nff, (m + 1) as f64 * hf / nff);
                    let (ic, ip) = layer_integrals(hf, a, b);
                    w.m_th[c + nt * nz * m] = rho * dz * (u * ic - gx * ip);
                }
                // z face below row k (at k = 0 the film's end, p = 0 half a cell out)
                let (hf, gz) = if k == 0 {
                    (h, fz(c) * p[c] / (0.5 * dz) / 2.0)
                } else {
                    let s = c - nt;
                    (
                        0.5 * (h + w.h[s]),
                        0.5 * (fz(c) + fz(s)) * (p[c] - p[s]) / dz / 2.0,
                    )
                };
                for m in 0..nf {
                    let (a, b) = (m as f64 * hf / nff, (m + 1) as f64 * hf / nff);
                    let (_, ip) = layer_integrals(hf, a, b);
                    w.m_z[i + nt * (k + (nz + 1) * m)] = -rho * dx * gz * ip;
                }
                if k + 1 == nz {
                    let gz = fz(c) * (0.0 - p[c]) / (0.5 * dz) / 2.0;
                    for m in 0..nf {
                        let (a, b) = (m as f64 * h / nff, (m + 1) as f64 * h / nff);
                        let (_, ip) = layer_integrals(h, a, b);
                        w.m_z[i + nt * (nz + (nz + 1) * m)] = -rho * dx * gz * ip;
                    }
                }
                // viscous dissipation (cell-centred gradients)
                let px = (p[e] - p[wst]) / (2.0 * dx);
                // (in the end rows: from the end, p = 0 half a cell out, to the next centre)
                let pz = if nz == 1 {
                    0.0
                } else if k == 0 {
                    p[c + nt] / (1.5 * dz)
                } else if k + 1 == nz {
                    (0.0 - p[c - nt]) / (1.5 * dz)
                } else {
                    (p[c + nt] - p[c - nt]) / (2.0 * dz)
                };
                let eta = film.eta[c];
                let couette = eta * u * u / h; // per area, whole film
                let pois =
                    h.powi(3) / (12.0 * eta) * (film.phi_x[c] * px * px + film.phi_z[c] * pz * pz);
                let gxc = film.phi_x[c] * px / (2.0 * eta);
                for m in 0..nf {
                    let (a, b) = (m as f64 * h / nff, (m + 1) as f64 * h / nff);
                    // ∫(h − 2ζ)² dζ / (h³/3) and ∫(h − 2ζ) dζ over the layer
                    let w2 =
                        ((h - 2.0 * a).powi(3) - (h - 2.0 * b).powi(3)) / 6.0 / (h.powi(3) / 3.0);
                    let w1 = h * (b - a) - (b * b - a * a);
                    let cross = 2.0 * eta * u / h * gxc * w1;
                    w.q_visc[c + nt * nz * m] = g.area * (couette / nff + pois * w2 + cross);
                }
                w.q_c[c] = film.q_contact[c] * g.area;
            }
        }
        // inlet mixing (eq. 22), recirculation temperature from the old state
        let mut q_r = 0.0;
        let mut e_r = 0.0;
        // Q_r: flow entering the hole from outside it across θ-faces (face between i and i + 1).
        for k in 0..nz {
            for i in 0..nt {
                let e = g.east(i);
                let (hw, he) = (g.is_hole(i, k), g.is_hole(e, k));
                if hw == he {
                    continue;
                }
                for m in 0..nf {
                    let f = w.m_th[i + nt * (k + nz * m)];
                    let (q, t) = if he {
                        (f.max(0.0), w.t_old[g.film(i, k, m)])
                    } else {
                        ((-f).max(0.0), w.t_old[g.film(e, k, m)])
                    };
                    q_r += q;
                    e_r += q * t;
                }
            }
        }
        let mut leak = 0.0;
        for m in 0..nf {
            for i in 0..nt {
                leak -= w.m_z[i + nt * ((nz + 1) * m)];
                leak += w.m_z[i + nt * (nz + (nz + 1) * m)];
            }
        }
        let q_s = leak.max(0.0);
        w.q_s = q_s;
        w.q_r = q_r;
        w.t_in = if q_s + q_r > 0.0 {
            (q_s * g.t_s + e_r) / (q_s + q_r)
        } else {
            g.t_s
        };
    }

    /// One backward-Euler step of length dt [s]; state updated in place only on success. The
    /// iterative solve starts from a zero increment ([`ThermalModel::step_from`] takes a guess).
    pub fn step(
        &mut self,
        state: &mut ThermalState,
        film: &FilmInput,
        dt: f64,
    ) -> Result<(), String> {
        self.step_from(state, film, dt, InitialGuess::Zero)
    }

    /// As [`ThermalModel::step`], the iterative solve of the increment started from `guess`.
    /// The result is the same to the solver tolerance whatever the guess; a good guess saves
    /// iterations. The guess is part of what determines the result bit for bit: a caller that
    /// needs bit-identical replay uses `Last` only after a solve it made itself in the same
    /// sequence.
    pub fn step_from(
        &mut self,
        state: &mut ThermalState,
        film: &FilmInput,
        dt: f64,
        guess: InitialGuess,
    ) -> Result<(), String> {
        self.check(state, film, dt)?;
        let g = &self.g;
        let (ns, nf_, nj) = (g.n_shell, g.n_film, g.n_journal);
        {
            let to = &mut self.w.t_old;
            to[..ns].copy_from_slice(&state.shell);
            to[ns..ns + nf_].copy_from_slice(&state.film);
            to[ns + nf_..ns + nf_ + nj].copy_from_slice(&state.journal);
            // The zero-capacity journal-surface nodes start from the outer journal cell of
            // their row: a function of the state alone, so that a restored state steps
            // bit-identically (their value only seeds the increment solve).
            let (n, nz) = (g.n, g.nz);
            for k in 0..nz {
                to[n - nz + k] = state.journal[g.journal_under_row(k, g.nrj - 1)];
            }
        }
        self.prepare(film);
        self.write_matrix(dt);
        self.initial_increment(guess);
        self.solve_increment(dt)?;
        // T = T_old + ΔT
        for (r, (&d, &to)) in self
            .w
            .rhs
            .iter_mut()
            .zip(self.delta.iter().zip(&self.w.t_old))
        {
            *r = to + d;
        }
        let t = &self.w.rhs;
        if let Some(c) = t.iter().position(|x| !x.is_finite()) {
            return Err(format!(
                "thermal step: temperature of unknown {c} is not finite"
            ));
        }
        // energy balance of the step
        let g = &self.g;
        let w = &self.w;
        let viscous: f64 = w.q_visc.iter().sum();
        let contact: f64 = w.q_c.iter().sum();
        let mut stored = 0.0;
        for l in 0..g.nrs {
            let c = g.s_cap[l] / dt;
            let r = g.nt * g.nz * l..g.nt * g.nz * (l + 1);
            stored += c * t[r.clone()]
                .iter()
                .zip(&w.t_old[r])
                .map(|(a, b)| a - b)
                .sum::<f64>();
        }
        let nc = g.nt * g.nz;
        for (idx, (&a, &b)) in t[ns..ns + nf_]
            .iter()
            .zip(&w.t_old[ns..ns + nf_])
            .enumerate()
        {
            let h = w.h[idx % nc];
            stored += g.rho_l * g.cp_l * g.area * h / g.nf as f64 / dt * (a - b);
        }
        for (idx, (&a, &b)) in t[ns + nf_..ns + nf_ + nj]
            .iter()
            .zip(&w.t_old[ns + nf_..ns + nf_ + nj])
            .enumerate()
        {
            stored += g.j_cap[idx] / dt * (a - b);
        }
        self.balance = EnergyBalance {
            generated: viscous + contact,
            viscous,
            contact,
            convected: g.convected(t),
            oil: g.oil_heat(w, t),
            stored,
            supply_flow: w.q_s / g.rho_l,
            recirculation_flow: w.q_r / g.rho_l,
            inlet_temperature: w.t_in,
        };
        state.shell.copy_from_slice(&t[..ns]);
        state.film.copy_from_slice(&t[ns..ns + nf_]);
        state.journal.copy_from_slice(&t[ns + nf_..ns + nf_ + nj]);
        Ok(())
    }

    /// The start of the increment's iterative solve, in `delta`.
    fn initial_increment(&mut self, guess: InitialGuess) {
        match guess {
            InitialGuess::Zero => self.delta.iter_mut().for_each(|v| *v = 0.0),
            // `delta` holds the increment of the last solve.
            InitialGuess::Last => {}
        }
    }

    /// Solves A ΔT = b − A T_old for the increment (BiCGSTAB/ILU(0) from the increment in
    /// `delta`, direct LU if that fails).
    fn solve_increment(&mut self, dt: f64) -> Result<(), String> {
        let (rp, ci, a) = (&self.row_ptr, &self.col_idx, &self.values);
        // b − A T_old, in place in rhs
        for (i, r) in self.w.rhs.iter_mut().enumerate() {
            let at: f64 = (rp[i]..rp[i + 1]).map(|q| a[q] * self.w.t_old[ci[q]]).sum();
            *r -= at;
        }
        self.stats.steps += 1;
        let krylov_ok = self
            .krylov
            .factorize(a)
            .and_then(|_| {
                self.krylov.solve(
                    a,
                    &self.w.rhs,
                    &mut self.delta,
                    self.tolerance,
                    self.max_iterations,
                    dt >= TWO_LEVEL_STEP,
                )
            })
            .is_ok();
        self.stats.last_iterations = self.krylov.iterations;
        self.stats.iterations += self.krylov.iterations;
        if self.krylov.two_level_iterations > 0 {
            self.stats.two_level_steps += 1;
            self.stats.two_level_iterations += self.krylov.two_level_iterations;
        }
        self.stats.last_residual = self.krylov.residual;
        if !krylov_ok {
            self.stats.lu_fallbacks += 1;
            if self.lu.is_none() {
                let columns: Vec<Vec<usize>> = (0..self.g.n)
                    .map(|j| ci[rp[j]..rp[j + 1]].to_vec())
                    .collect();
                self.lu = Some(LuSolver::new(self.g.n, &columns)?);
            }
            let lu = self.lu.as_mut().expect("built above");
            lu.values.copy_from_slice(a);
            lu.factorize().map_err(|e| format!("thermal step: {e}"))?;
            self.delta.copy_from_slice(&self.w.rhs);
            lu.solve_transpose_in_place(&mut self.delta);
            self.stats.last_residual = f64::NAN;
        }
        Ok(())
    }

    /// Sets the relative residual ‖b − AΔT‖/‖b‖ at which the iterative solve of a step stops
    /// (default [`SOLVER_TOLERANCE`]); refused unless in [1e-14, 1e-6].
    pub fn set_solver_tolerance(&mut self, tol: f64) -> Result<(), String> {
        if !(1e-14..=1e-6).contains(&tol) {
            return Err(format!(
                "thermal solver tolerance {tol:e} must be in [1e-14, 1e-6]"
            ));
        }
        self.tolerance = tol;
        Ok(())
    }

    /// The two-level preconditioner of long steps on (the default) or off (ILU(0) alone); the
    /// result is the same to the solver tolerance either way.
    pub fn set_two_level(&mut self, on: bool) {
        self.krylov.two_level = on;
    }

    /// The heat solve's unknowns factorised and iterated in the radial-line order (on, the
    /// default: see `Geom::line_order`) or in their storage order (ILU(0) then drops the fill
    /// of the radial couplings: several times the iterations); the result is the same to the
    /// solver tolerance either way. Rebuilds the iterative solver (allocates: a set-up call,
    /// not one for between steps); the two-level switch is kept.
    pub fn set_line_order(&mut self, on: bool) -> Result<(), String> {
        let mut krylov = self.g.iterative_solver(&self.row_ptr, &self.col_idx, on)?;
        krylov.two_level = self.krylov.two_level;
        self.krylov = krylov;
        Ok(())
    }

    /// Linear-solver statistics.
    pub fn solver_stats(&self) -> SolverStats {
        self.stats
    }

    /// Film-averaged (across ζ) temperature per bore cell [K], for viscosity (docs/model.md §8).
    pub fn film_mean_temperature(&self, state: &ThermalState, out: &mut [f64]) {
        let nc = self.g.nt * self.g.nz;
        assert_eq!(out.len(), nc);
        out.iter_mut().for_each(|v| *v = 0.0);
        for layer in state.film.chunks_exact(nc) {
            out.iter_mut().zip(layer).for_each(|(o, t)| *o += t);
        }
        let inv = 1.0 / self.g.nf as f64;
        out.iter_mut().for_each(|v| *v *= inv);
    }

    /// Shell temperature rise over T_∞ per shell cell (layout `i + nθ(k + n_z l)`) [K], for
    /// thermal deformation.
    pub fn shell_temperature_rise(&self, state: &ThermalState, out: &mut [f64]) {
        assert_eq!(out.len(), state.shell.len());
        out.iter_mut()
            .zip(&state.shell)
            .for_each(|(o, t)| *o = t - self.g.t_inf);
    }

    /// Journal mean temperature rise ΔT̄_J(z) over its cross-section (area-weighted), per bore
    /// row (n_z), for δ_T,J = α_J R_J ΔT̄_J [K].
    pub fn journal_mean_rise(&self, state: &ThermalState, out: &mut [f64]) {
        let g = &self.g;
        assert_eq!(out.len(), g.nz);
        let total: f64 = g.j_area.iter().sum();
        for (k, o) in out.iter_mut().enumerate() {
            let s: f64 = (0..g.nrj)
                .map(|j| g.j_area[j] * state.journal[g.journal_under_row(k, j)])
                .sum();
            *o = s / total - g.t_inf;
        }
    }

    /// Maximum temperature over shell, film and journal [K].
    pub fn max_temperature(&self, state: &ThermalState) -> f64 {
        state
            .shell
            .iter()
            .chain(&state.film)
            .chain(&state.journal)
            .fold(f64::NEG_INFINITY, |a, &b| a.max(b))
    }

    /// Energy flows of the last step [W]: generated (viscous + asperity), convected from outer
    /// faces, carried away by the oil, stored (rate of change of internal energy).
    pub fn last_energy_balance(&self) -> EnergyBalance {
        self.balance
    }

    /// Whether each bore cell (i + n_θ k) is an oil-inlet cell.
    pub fn inlet_cells(&self) -> &[bool] {
        &self.g.hole
    }
}

#[cfg(test)]
#[allow(clippy::field_reassign_with_default)]
mod tests {
    use super::*;

    /// The bore-surface temperature closes its own balance: what the shell's half-cell and the
    /// film's half-layer carry away from the interface equals the contact heat deposited there,
    /// G_s (T_b − T_s) + G_f (T_b − T_f) = q_c A, with and without contact heat (to 1e-9 of the
    /// terms: round-off of a weighted mean); it lies between the two temperatures without it.
    #[test]
    fn bore_temperature_closes_its_balance() {
        let (p, g, m) = model();
        let b = BoreInterface::new(&p, &g);
        let mut s = m.initial_state();
        s.shell.iter_mut().for_each(|t| *t = 320.0);
        // The film's layers at different temperatures: the bore side is the last layer.
        let n = g.len();
        for (i, t) in s.film.iter_mut().enumerate() {
            *t = 330.0 + (i / n) as f64;
        }
        let c = 5;
        let t_f = s.film[c + g.len() * (p.n_film - 1)];
        for (h, q) in [(5e-6, 0.0), (5e-6, 2e5), (1e-7, 2e5), (2e-5, 7e4)] {
            let t_b = b.temperature(&s, c, h, q);
            let g_f = 2.0 * b.k_a_nf / h;
            let out = b.g_s * (t_b - s.shell[c]) + g_f * (t_b - t_f);
            let scale = b.g_s * 320.0 + g_f * 330.0;
            assert!(
                (out - q * b.area).abs() <= 1e-9 * scale,
                "h {h}, q {q}: {out} W against {} W",
                q * b.area
            );
            if q == 0.0 {
                assert!(t_b > 320.0 && t_b < t_f, "{t_b}");
            }
        }
    }

    /// The energy balance's residual is generated − convected − oil − stored.
    #[test]
    fn energy_balance_residual_is_what_is_left() {
        let b = EnergyBalance {
            generated: 10.0,
            convected: 3.0,
            oil: 2.0,
            stored: 4.5,
            ..EnergyBalance::default()
        };
        assert_eq!(b.residual(), 0.5);
    }

    /// A concentric film of n cells (thickness the clearance, the oil's inlet viscosity, flow
    /// factors 1, no pressure and no contact heat), lent as the heat model's input at surface
    /// speed u.
    struct UniformFilm {
        h: Vec<f64>,
        eta: Vec<f64>,
        ones: Vec<f64>,
        zeros: Vec<f64>,
    }

    impl UniformFilm {
        fn new(p: &Params, n: usize) -> UniformFilm {
            UniformFilm {
                h: vec![p.clearance; n],
                eta: vec![p.oil_viscosity; n],
                ones: vec![1.0; n],
                zeros: vec![0.0; n],
            }
        }

        fn input(&self, u: f64) -> FilmInput<'_> {
            FilmInput {
                h: &self.h,
                p: &self.zeros,
                eta: &self.eta,
                phi_x: &self.ones,
                phi_z: &self.ones,
                u,
                q_contact: &self.zeros,
            }
        }
    }

    fn model() -> (Params, Grid, ThermalModel) {
        let mut p = Params::default();
        p.n_theta = 16;
        p.n_z = 4;
        p.n_r_shell = 2;
        p.n_film = 3;
        p.n_r_journal = 2;
        let g = Grid::new(p.n_theta, p.n_z, p.bearing_radius, p.bearing_width);
        let m = ThermalModel::new(&p, &g).unwrap();
        (p, g, m)
    }

    /// The recovered bore-surface temperature: the common value of a uniform field without
    /// contact heat; contact heat raises it by q A / (G_s + G_f), so linearly in q.
    #[test]
    fn bore_surface_temperature_of_uniform_fields_and_contact_heat() {
        let (p, g, m) = model();
        let bi = BoreInterface::new(&p, &g);
        let mut st = m.initial_state();
        st.shell.iter_mut().for_each(|t| *t = 350.0);
        st.film.iter_mut().for_each(|t| *t = 350.0);
        let h = 1e-6;
        assert!((bi.temperature(&st, 5, h, 0.0) - 350.0).abs() < 1e-12);
        let d1 = bi.temperature(&st, 5, h, 1e6) - 350.0;
        let d2 = bi.temperature(&st, 5, h, 2e6) - 350.0;
        assert!(d1 > 0.0 && (d2 - 2.0 * d1).abs() < 1e-9 * d2);
        // A thin film ties the bore to the film, a thick one to the shell.
        st.film.iter_mut().for_each(|t| *t = 360.0);
        let thin = bi.temperature(&st, 5, 1e-9, 0.0);
        let thick = bi.temperature(&st, 5, 1.0, 0.0);
        assert!(thin > 359.0 && thick < 351.0, "{thin} {thick}");
    }

    /// `state_sizes` (used to check a restored state without building the model) gives the
    /// lengths of the model's own initial state: with the journal as long as the bearing, and
    /// with an overhang of 1e-8 m each side (two more journal rings: the journal's ends).
    #[test]
    fn state_sizes_are_those_of_the_models_state() {
        for extra in [0.0, 2e-8, 2e-3] {
            let mut p = Params::default();
            p.n_theta = 12;
            p.n_z = 4;
            p.journal_length = p.bearing_width + extra;
            let g = Grid::new(p.n_theta, p.n_z, p.bearing_radius, p.bearing_width);
            let m = ThermalModel::new(&p, &g).unwrap();
            let s = m.initial_state();
            assert_eq!(
                state_sizes(&p),
                [s.shell.len(), s.film.len(), s.journal.len()],
                "overhang {extra}"
            );
            let rings = if extra > 0.0 { p.n_z + 2 } else { p.n_z };
            assert_eq!(s.journal.len(), p.n_r_journal * rings, "overhang {extra}");
            // The linear system: every state cell and one journal-surface node per bore row.
            assert_eq!(
                m.n_unknowns(),
                s.shell.len() + s.film.len() + s.journal.len() + p.n_z,
                "overhang {extra}"
            );
        }
    }

    /// Conduction across the film: a concentric Couette film (h = C, p = 0, U at 1000 rpm, no
    /// contact heat) heated by its own dissipation ηU²/h per unit area, one 1 ms step from the
    /// uniform initial field. In a column half-way round from the oil hole (no θ or z gradient,
    /// so advection and in-plane conduction do nothing there) the film's layers must solve the
    /// 1-D balance written out here from docs/model.md §7: capacity ρc_p A h/n_f/dt, the
    /// dissipation shared equally by the layers (Couette part uniform), conductance
    /// k A n_f/h between layers and twice that (a half layer) to the journal-surface node and
    /// to the bore surface, whose temperatures are the solved ones. The model's solve stops at
    /// a relative residual of 1e-12 of the step's power imbalance: the layers agree to 1e-9 K
    /// (the bound; their rise over the step is 0.02–0.03 K).
    #[test]
    fn film_layers_solve_the_one_dimensional_conduction_balance() {
        let (p, g, mut m) = model();
        let n = g.len();
        let h = p.clearance;
        let u = 1000.0 * 2.0 * PI / 60.0 * p.journal_radius();
        let uniform = UniformFilm::new(&p, n);
        let film = uniform.input(u);
        let t0 = m.initial_state();
        let mut st = t0.clone();
        let dt = 1e-3;
        m.step(&mut st, &film, dt).unwrap();
        let k = 1;
        let hole = (0..p.n_theta)
            .find(|&i| m.g.is_hole(i, k))
            .expect("a hole cell in row 1");
        let i = (hole + p.n_theta / 2) % p.n_theta;
        let c = i + p.n_theta * k;
        let nf = p.n_film;
        let area = m.g.area;
        let g_layer = p.oil_k * area * nf as f64 / h;
        let cap = p.oil_density * p.oil_cp * area * h / nf as f64 / dt;
        let q = p.oil_viscosity * u * u / h * area / nf as f64;
        let t_j = m.w.rhs[m.g.surf(k)];
        let t_b = BoreInterface::new(&p, &g).temperature(&st, c, h, 0.0);
        // (cap + Σ G) T_m − Σ G T_neighbour = cap T0 + q, layer 0 at the journal
        let mut a = nalgebra::DMatrix::<f64>::zeros(nf, nf);
        let mut b = nalgebra::DVector::<f64>::zeros(nf);
        for l in 0..nf {
            a[(l, l)] += cap;
            b[l] += cap * t0.film[c + n * l] + q;
            for (nb, gl) in [
                (l.checked_sub(1), g_layer),
                (Some(l + 1).filter(|&x| x < nf), g_layer),
            ] {
                if let Some(j) = nb {
                    a[(l, l)] += gl;
                    a[(l, j)] -= gl;
                }
            }
            if l == 0 {
                a[(l, l)] += 2.0 * g_layer;
                b[l] += 2.0 * g_layer * t_j;
            }
            if l + 1 == nf {
                a[(l, l)] += 2.0 * g_layer;
                b[l] += 2.0 * g_layer * t_b;
            }
        }
        let t_ref = a.lu().solve(&b).unwrap();
        for l in 0..nf {
            let t = st.film[c + n * l];
            assert!(
                (t - t_ref[l]).abs() <= 1e-9,
                "layer {l}: {t} K against {} K (rise {:.3} K)",
                t_ref[l],
                t - t0.film[c + n * l]
            );
        }
        // the film did heat, hottest inside: the middle layer above both surfaces
        let mid = st.film[c + n * (nf / 2)];
        assert!(mid > t0.film[c] + 0.01 && mid > t_b.max(t_j), "{:?}", t_ref);
    }

    /// Axial conduction in the shell: the end ring of shell cells (k = 0) 10 K above the rest,
    /// a quiescent film, one 1 ms step. The next ring warms by its axial fluxes:
    /// ΔT₁ = α dt/Δz² (T₀ − 2T₁ + T₂) at the step's end (backward Euler; the z-face's area
    /// cancels between conductance k A/Δz and capacity ρc A Δz, α = k/(ρc); here
    /// α dt/Δz² ≈ 0.009). The other paths (radial between layers that both start 10 K up, the
    /// bore coupling to the film) carry of the order of ΔT₁/ΔT₀ ≈ 1 % of the axial flux:
    /// the bound is 2 % (measured 0.996 and 0.9997 of it in the two layers).
    #[test]
    fn the_shell_conducts_axially() {
        let (p, g, mut m) = model();
        let n = g.len();
        let uniform = UniformFilm::new(&p, n);
        let film = uniform.input(0.0);
        let mut st = m.initial_state();
        let t0 = st.shell[0];
        for l in 0..p.n_r_shell {
            for i in 0..p.n_theta {
                st.shell[m.g.shell(i, 0, l)] += 10.0;
            }
        }
        let dt = 1e-3;
        m.step(&mut st, &film, dt).unwrap();
        let fo = p.bearing_k / (p.bearing_density * p.bearing_cp) * dt / (g.dz * g.dz);
        for l in 0..p.n_r_shell {
            let t = |k: usize| st.shell[m.g.shell(3, k, l)];
            let expected = fo * (t(0) - 2.0 * t(1) + t(2));
            let t_1 = t(1);
            let rise = t_1 - t0;
            assert!(
                (rise / expected - 1.0).abs() < 0.02,
                "layer {l}: ring 1 rose {rise:e} K, axial conduction gives {expected:e} K"
            );
        }
    }

    /// Entry (r, c) of the step's matrix A as last written (0 outside the pattern).
    fn entry(m: &ThermalModel, r: usize, c: usize) -> f64 {
        let (lo, hi) = (m.row_ptr[r], m.row_ptr[r + 1]);
        m.col_idx[lo..hi]
            .binary_search(&c)
            .map_or(0.0, |q| m.values[lo + q])
    }

    /// The film's conduction along θ and z (docs/model.md §7, the module header): between
    /// neighbouring cells of one film layer a conductance k × (face area) / (distance of the
    /// centres), the face's thickness the mean of the two cells' h shared by the n_f layers:
    /// k (h₁ + h₂)/(2n_f) Δz/Δx across a θ-face (Δx = R_B Δθ, the east face of the last column
    /// that of the first), k (h₁ + h₂)/(2n_f) Δx/Δz across a z-face between rows, and nothing
    /// through the film's ends. In a quiescent film (U = 0, p = 0: no advection, no viscous
    /// heat) these are the off-diagonal entries −G of the step's matrix between the two cells,
    /// both ways; and every film row sums to its capacity ρc_p A h/(n_f Δt), since conduction
    /// only moves heat between cells (the film exchanges nothing with the ambient). The film
    /// varies in θ and z, so that no face's mean is either cell's h. Through microns of oil
    /// this conduction carries little heat next to the advection (no figure of the other tests
    /// moves measurably without it), so it is checked here in the matrix, where it is exact:
    /// the bound is 1e-14 relative (the same products in another order, a few ulp), 1e-12 of
    /// the diagonal for the row sums (the diagonal's terms, up to 6 times the capacity, cancel
    /// against the off-diagonal ones).
    #[test]
    fn the_film_conducts_along_theta_and_z_through_the_mean_face_thickness() {
        let (p, g, mut m) = model();
        let (nt, nz, nf) = (p.n_theta, p.n_z, p.n_film);
        let n = g.len();
        let mut uniform = UniformFilm::new(&p, n);
        for k in 0..nz {
            for i in 0..nt {
                uniform.h[i + nt * k] =
                    p.clearance * (1.0 + 0.5 * (i as f64).sin() + 0.3 * k as f64);
            }
        }
        let film = uniform.input(0.0);
        let dt = 1e-3;
        m.prepare(&film);
        m.write_matrix(dt);
        let (dx, dz) = (g.dx(), g.dz);
        let layer = |h1: f64, h2: f64| 0.5 * (h1 + h2) / nf as f64;
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-14 * b.abs();
        for l in 0..nf {
            for k in 0..nz {
                for i in 0..nt {
                    let (c, f) = (i + nt * k, m.g.film(i, k, l));
                    let h = uniform.h[c];
                    let e = (i + 1) % nt;
                    let g_theta = p.oil_k * layer(h, uniform.h[e + nt * k]) * dz / dx;
                    let fe = m.g.film(e, k, l);
                    for (a, b) in [(f, fe), (fe, f)] {
                        let v = entry(&m, a, b);
                        assert!(
                            close(-v, g_theta),
                            "θ-face ({i}, {k}, {l}): {v} against −{g_theta}"
                        );
                    }
                    if k + 1 < nz {
                        let g_z = p.oil_k * layer(h, uniform.h[c + nt]) * dx / dz;
                        let fn_ = m.g.film(i, k + 1, l);
                        for (a, b) in [(f, fn_), (fn_, f)] {
                            let v = entry(&m, a, b);
                            assert!(close(-v, g_z), "z-face ({i}, {k}, {l}): {v} against −{g_z}");
                        }
                    }
                    let cap = p.oil_density * p.oil_cp * g.area() * h / nf as f64 / dt;
                    let (lo, hi) = (m.row_ptr[f], m.row_ptr[f + 1]);
                    let sum: f64 = m.values[lo..hi].iter().sum();
                    let diag = entry(&m, f, f);
                    assert!(
                        (sum - cap).abs() <= 1e-12 * diag,
                        "film cell ({i}, {k}, {l}): row sum {sum} against the capacity {cap}"
                    );
                }
            }
        }
    }

    /// The aggregates of the two-level preconditioner as documented at [`AGGREGATE`]: a shell or
    /// film cell of column (i, k) in block i/4 + ⌈n_θ/4⌉·(k/4), whatever its layer; the journal's
    /// cells of bore row k (the overhang rings with the end rows) and the journal-surface node
    /// of row k in one aggregate per block of 4 rows, after the columns' aggregates.
    #[test]
    fn aggregates_are_blocks_of_columns_and_of_journal_rows() {
        let mut p = Params::default();
        p.n_theta = 18;
        // 8 rows, two full blocks: an overhang ring clamped one row too far would open a third.
        p.n_z = 8;
        p.journal_length = p.bearing_width + 2e-3;
        let g = Grid::new(p.n_theta, p.n_z, p.bearing_radius, p.bearing_width);
        let m = ThermalModel::new(&p, &g).unwrap();
        let geo = &m.g;
        let agg = geo.aggregates();
        let (ntb, nzb) = (5, 2);
        for k in 0..p.n_z {
            for i in 0..p.n_theta {
                let col = i / 4 + ntb * (k / 4);
                for l in 0..p.n_r_shell {
                    assert_eq!(agg[geo.shell(i, k, l)], col, "shell ({i}, {k}, {l})");
                }
                for f in 0..p.n_film {
                    assert_eq!(agg[geo.film(i, k, f)], col, "film ({i}, {k}, {f})");
                }
            }
            assert_eq!(agg[geo.surf(k)], ntb * nzb + k / 4, "surface node {k}");
        }
        assert_eq!(geo.joff, 1);
        for j in 0..p.n_r_journal {
            for kj in 0..geo.nzj {
                let k = kj.saturating_sub(1).min(p.n_z - 1);
                assert_eq!(
                    agg[geo.journal(kj, j)],
                    ntb * nzb + k / 4,
                    "journal ({kj}, {j})"
                );
            }
        }
        assert_eq!(agg.iter().max(), Some(&(ntb * nzb + 1)));
    }

    /// Two conductances in series (the shell's half-cell and the film's half-layer at the
    /// bore): 1/g = 1/a + 1/b, and 0 when either is 0 (an open circuit).
    #[test]
    fn series_conductance() {
        assert!((series(2.0, 3.0) - 1.2).abs() < 1e-15);
        assert!((series(3.0, 2.0) - 1.2).abs() < 1e-15);
        assert!((series(1e-3, 1e3) - 1e-3 / (1.0 + 1e-6)).abs() < 1e-18);
        assert_eq!(series(0.0, 5.0), 0.0);
        assert_eq!(series(5.0, 0.0), 0.0);
    }

    /// A phase per bore cell that no two cells share (column plus a fraction of the row).
    fn phase(g: &Grid, c: usize) -> f64 {
        (c % g.n_theta) as f64 + 0.37 * (c / g.n_theta) as f64
    }

    /// The fields of a [`FilmInput`], owned: gap, pressure and viscosity that vary smoothly
    /// from cell to cell with no symmetry a swapped or left-out coefficient could hide behind
    /// (h within ±60 % of the clearance, p from 1 to 5 MPa, η from 0.01 to 0.03 Pa s), flow
    /// factors 1 and no contact heat unless a test sets them, sliding speed `u`.
    struct VariedFilm {
        h: Vec<f64>,
        p: Vec<f64>,
        eta: Vec<f64>,
        phi_x: Vec<f64>,
        phi_z: Vec<f64>,
        q_contact: Vec<f64>,
        u: f64,
    }

    impl VariedFilm {
        fn new(p: &Params, g: &Grid, u: f64) -> VariedFilm {
            let n = g.len();
            let field = |f: &dyn Fn(f64) -> f64| (0..n).map(|c| f(phase(g, c))).collect();
            VariedFilm {
                h: field(&|x| p.clearance * (1.0 + 0.6 * x.sin())),
                p: field(&|x| 2e6 * (1.5 + (0.8 * x).cos())),
                eta: field(&|x| 0.02 + 0.01 * (1.3 * x).sin()),
                phi_x: vec![1.0; n],
                phi_z: vec![1.0; n],
                q_contact: vec![0.0; n],
                u,
            }
        }

        fn input(&self) -> FilmInput<'_> {
            FilmInput {
                h: &self.h,
                p: &self.p,
                eta: &self.eta,
                phi_x: &self.phi_x,
                phi_z: &self.phi_z,
                u: self.u,
                q_contact: &self.q_contact,
            }
        }
    }

    /// The face mass flows that carry the oil's heat are the film's own flows: through a θ face
    /// ρ Δz (U h_f/2 − h_f³/12 · (φ_x/η)_f · ∂p/∂x), through a z face ρ Δx (−h_f³/12 ·
    /// (φ_z/η)_f · ∂p/∂z), summed over the layers, with face values the mean of the two cells'
    /// h and φ/η (at the film's ends p = 0 half a cell out, the cell's own h and φ/η). A film
    /// whose gap, pressure, viscosity and the two flow factors all vary from cell to cell, so
    /// that a coefficient swapped, inverted or left out shows; to 1e-12 of the largest face flow
    /// (round-off of the layer sums).
    #[test]
    fn face_flows_are_the_films_couette_and_pressure_flows() {
        let (p, g, mut m) = model();
        let (nt, nz, nf) = (g.n_theta, g.n_z, p.n_film);
        let n = g.len();
        let u = 4.0;
        let mut film = VariedFilm::new(&p, &g, u);
        film.phi_x = (0..n)
            .map(|c| 0.9 + 0.2 * (0.5 * phase(&g, c)).cos())
            .collect();
        film.phi_z = (0..n)
            .map(|c| 1.2 + 0.3 * (0.7 * phase(&g, c)).sin())
            .collect();
        m.prepare(&film.input());
        let (h, pr, eta) = (&film.h, &film.p, &film.eta);
        let (phi_x, phi_z) = (&film.phi_x, &film.phi_z);
        let rho = p.oil_density;
        let dx = p.bearing_radius * 2.0 * PI / nt as f64;
        let dz = p.bearing_width / nz as f64;
        let (fx, fz) = (|c: usize| phi_x[c] / eta[c], |c: usize| phi_z[c] / eta[c]);
        let mut expected_th = vec![0.0; nt * nz];
        let mut expected_z = vec![0.0; nt * (nz + 1)];
        for k in 0..nz {
            for i in 0..nt {
                let (c, e) = (i + nt * k, (i + 1) % nt + nt * k);
                let hf = 0.5 * (h[c] + h[e]);
                let dpdx = (pr[e] - pr[c]) / dx;
                expected_th[c] =
                    rho * dz * (u * hf / 2.0 - hf.powi(3) / 12.0 * 0.5 * (fx(c) + fx(e)) * dpdx);
                let (hf, coef, dpdz) = if k == 0 {
                    (h[c], fz(c), pr[c] / (0.5 * dz))
                } else {
                    let s = c - nt;
                    (
                        0.5 * (h[c] + h[s]),
                        0.5 * (fz(c) + fz(s)),
                        (pr[c] - pr[s]) / dz,
                    )
                };
                expected_z[i + nt * k] = -rho * dx * hf.powi(3) / 12.0 * coef * dpdz;
            }
        }
        for i in 0..nt {
            let c = i + nt * (nz - 1);
            expected_z[i + nt * nz] =
                -rho * dx * h[c].powi(3) / 12.0 * fz(c) * (-pr[c] / (0.5 * dz));
        }
        let scale = expected_th
            .iter()
            .chain(&expected_z)
            .fold(0.0f64, |a, &b| a.max(b.abs()));
        for (f, want) in expected_th.iter().enumerate() {
            let got: f64 = (0..nf).map(|l| m.w.m_th[f + nt * nz * l]).sum();
            assert!(
                (got - want).abs() <= 1e-12 * scale,
                "θ face {f}: {got} against {want}"
            );
        }
        for (f, want) in expected_z.iter().enumerate() {
            let got: f64 = (0..nf).map(|l| m.w.m_z[f + nt * (nz + 1) * l]).sum();
            assert!(
                (got - want).abs() <= 1e-12 * scale,
                "z face {f}: {got} against {want}"
            );
        }
        // The axial flows are not negligible beside the circumferential ones in this film.
        let max_z = expected_z.iter().fold(0.0f64, |a, &b| a.max(b.abs()));
        assert!(max_z > 0.1 * scale, "{max_z} against {scale}");
    }

    /// The film layer integrals sum to the whole-film flows U h/2 and h³/6.
    #[test]
    fn layer_integrals_sum_to_film_flow() {
        let h = 3e-5;
        let n = 7;
        let (mut c, mut q) = (0.0, 0.0);
        for m in 0..n {
            let (a, b) = (m as f64 * h / n as f64, (m + 1) as f64 * h / n as f64);
            let (ci, pi) = layer_integrals(h, a, b);
            c += ci;
            q += pi;
        }
        assert!((c - h / 2.0).abs() < 1e-15 * h);
        assert!((q - h.powi(3) / 6.0).abs() < 1e-14 * h.powi(3));
    }

    /// Every stamped entry lands in the pattern, and the recorded count matches the writes.
    #[test]
    fn pattern_and_slots_are_consistent() {
        let (_, _, mut m) = model();
        m.write_matrix(1e-3);
        assert_eq!(m.slots.len(), {
            let mut r = Recorder(Vec::new());
            let mut rhs = vec![0.0; m.g.n];
            m.g.assemble(&mut r, &m.w, &mut rhs, 1.0);
            r.0.len()
        });
        assert_eq!(m.row_ptr.len(), m.g.n + 1);
    }

    /// Viscous heat per layer is the shear work ∫ η (u_ζ² + w_ζ²) dζ over the layer (times the
    /// cell area) of the smooth film's velocity profiles, journal at ζ = 0:
    /// u = U(1 − ζ/h) − (∂p/∂x / 2η) ζ(h − ζ), w = −(∂p/∂z / 2η) ζ(h − ζ), integrated here by
    /// Simpson's rule (exact for the quadratic integrand). The Couette–Poiseuille cross term
    /// moves heat between the layers and sums to zero over the film, so only a layer-by-layer
    /// check sees it. The gradients are cell-centred; in the end rows from the film's end
    /// (p = 0 half a cell out) to the next centre. Gap, pressure and viscosity vary by cell;
    /// flow factors 1; to 1e-12 of the cell's total (round-off).
    #[test]
    fn viscous_heat_per_layer_is_the_shear_work_of_the_velocity_profiles() {
        let (p, g, mut m) = model();
        let (nt, nz, nf) = (g.n_theta, g.n_z, p.n_film);
        let nc = g.len();
        let u = 3.0;
        let film = VariedFilm::new(&p, &g, u);
        m.prepare(&film.input());
        let (h, pr, eta) = (&film.h, &film.p, &film.eta);
        let (dx, dz) = (g.dx(), g.dz);
        let mut asymmetry = 0.0f64;
        for k in 0..nz {
            for i in [0, 5, 11] {
                let c = g.idx(i, k);
                let (w, e) = g.west_east(i);
                let px = (pr[g.idx(e, k)] - pr[g.idx(w, k)]) / (2.0 * dx);
                let pz = match k {
                    0 => pr[c + nt] / (1.5 * dz),
                    _ if k + 1 == nz => -pr[c - nt] / (1.5 * dz),
                    _ => (pr[c + nt] - pr[c - nt]) / (2.0 * dz),
                };
                let (hc, ec) = (h[c], eta[c]);
                let work = |z: f64| {
                    let du = -u / hc - px / (2.0 * ec) * (hc - 2.0 * z);
                    let dw = -pz / (2.0 * ec) * (hc - 2.0 * z);
                    ec * (du * du + dw * dw)
                };
                let layers: Vec<f64> = (0..nf)
                    .map(|l| {
                        let (a, b) = (l as f64 * hc / nf as f64, (l + 1) as f64 * hc / nf as f64);
                        g.area() * (b - a) / 6.0 * (work(a) + 4.0 * work(0.5 * (a + b)) + work(b))
                    })
                    .collect();
                let total: f64 = layers.iter().sum();
                for (l, want) in layers.iter().enumerate() {
                    let got = m.w.q_visc[c + nc * l];
                    assert!(
                        (got - want).abs() <= 1e-12 * total,
                        "cell ({i}, {k}) layer {l}: {got} against {want}"
                    );
                }
                asymmetry = asymmetry.max((layers[0] - layers[nf - 1]).abs() / total);
            }
        }
        // The cross term matters in this film: in some cells the journal-side layer takes
        // more than a tenth of the cell's heat more (or less) than the bore-side one.
        assert!(asymmetry > 0.1, "{asymmetry}");
    }

    /// A step that BiCGSTAB does not solve within its iteration cap is solved by the direct
    /// LU (built on the first such step): the same temperatures as the iterative solve to its
    /// tolerance, each such step counted, its residual reported as NaN. Here the cap is 1
    /// iteration, on two 1 ms steps of a varied, sheared film with contact heat; the iterative
    /// solve stops at 1e-12 of the step's power imbalance, so the two agree to that order of
    /// the step's temperature change, times the step matrix's conditioning: measured 1.3e-13
    /// and 1.5e-13, bound 1e-10.
    /// Every temperature of a state: shell, film, journal.
    fn every_temperature(s: &ThermalState) -> Vec<f64> {
        s.shell
            .iter()
            .chain(&s.film)
            .chain(&s.journal)
            .copied()
            .collect()
    }

    /// max |x − y| over the entries.
    fn largest_difference(x: &[f64], y: &[f64]) -> f64 {
        x.iter()
            .zip(y)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
    }

    /// The radial-line order of the heat solve (`Geom::line_order`) against the storage
    /// order, on steps of 0.1 ms and 1 ms (the start-up's heat steps are of that length) of a
    /// varied, sheared film with contact heat, thin in places (h from 0.03 C to 1.97 C), on
    /// the 72 × 12 grid with the default layers: the same temperatures to the solver tolerance
    /// (both stop at 1e-12 of the step's power imbalance: measured 1.0e-13 and 1.3e-13 of the
    /// step's change, bound 1e-10 as for the direct LU below) in a fraction of the iterations
    /// (measured 4 against 10 and 6 against 12; bound 0.6 of the storage order's; on the
    /// coupled start-up the ratio is larger, see `the_coupled_heat_solves_stop_at_their_own_tolerance`).
    #[test]
    fn the_radial_line_order_cuts_the_heat_solves_iterations() {
        let p = Params {
            n_theta: 72,
            n_z: 12,
            ..Params::default()
        };
        let g = Grid::new(p.n_theta, p.n_z, p.bearing_radius, p.bearing_width);
        let mut line = ThermalModel::new(&p, &g).unwrap();
        let mut storage = ThermalModel::new(&p, &g).unwrap();
        storage.set_line_order(false).unwrap();
        let mut varied = VariedFilm::new(&p, &g, 3.0);
        varied.h = (0..g.len())
            .map(|c| p.clearance * (1.0 + 0.97 * phase(&g, c).sin()))
            .collect();
        varied.q_contact = (0..g.len())
            .map(|c| 1e5 * (1.0 + phase(&g, c).cos()))
            .collect();
        let film = varied.input();
        let (mut sl, mut ss) = (line.initial_state(), storage.initial_state());
        for dt in [1e-4, 1e-3] {
            let before = sl.clone();
            line.step(&mut sl, &film, dt).unwrap();
            storage.step(&mut ss, &film, dt).unwrap();
            let (il, is) = (line.solver_stats(), storage.solver_stats());
            eprintln!(
                "dt {dt:e}: {} iterations in line order, {} in storage order",
                il.last_iterations, is.last_iterations
            );
            assert_eq!((il.lu_fallbacks, is.lu_fallbacks), (0, 0));
            assert!(
                10 * il.last_iterations <= 6 * is.last_iterations,
                "dt {dt:e}: {il:?} vs {is:?}"
            );
            let (tl, ts, t0) = (
                every_temperature(&sl),
                every_temperature(&ss),
                every_temperature(&before),
            );
            let (change, diff) = (largest_difference(&tl, &t0), largest_difference(&tl, &ts));
            assert!(
                change > 1e-4,
                "dt {dt:e}: the film heats by {change} K only"
            );
            assert!(
                diff <= 1e-10 * change,
                "dt {dt:e}: the orders differ by {diff:e} K (change {change} K)"
            );
            eprintln!(
                "dt {dt:e}: change {change:.4} K, orders differ by {:.1e} of it",
                diff / change
            );
        }
    }

    #[test]
    fn a_step_bicgstab_does_not_solve_falls_back_to_the_lu() {
        let (p, g, mut iterative) = model();
        let (_, _, mut direct) = model();
        direct.max_iterations = 1;
        let mut varied = VariedFilm::new(&p, &g, 3.0);
        varied.q_contact = (0..g.len())
            .map(|c| 1e5 * (1.0 + phase(&g, c).cos()))
            .collect();
        let film = varied.input();
        let (mut si, mut sd) = (iterative.initial_state(), direct.initial_state());
        for step in 1..=2 {
            let before = si.clone();
            iterative.step(&mut si, &film, 1e-3).unwrap();
            direct.step(&mut sd, &film, 1e-3).unwrap();
            let (it, di) = (iterative.solver_stats(), direct.solver_stats());
            assert_eq!((it.steps, it.lu_fallbacks), (step, 0));
            assert!(it.last_residual <= SOLVER_TOLERANCE, "{it:?}");
            assert_eq!((di.steps, di.lu_fallbacks), (step, step));
            assert!(di.last_residual.is_nan(), "{di:?}");
            let (ti, td, t0) = (
                every_temperature(&si),
                every_temperature(&sd),
                every_temperature(&before),
            );
            let (change, diff) = (largest_difference(&ti, &t0), largest_difference(&ti, &td));
            assert!(
                change > 1e-3,
                "step {step}: the film heats by {change} K only"
            );
            assert!(
                diff <= 1e-10 * change,
                "step {step}: LU and BiCGSTAB differ by {diff:e} K (change {change} K)"
            );
            eprintln!(
                "step {step}: change {change:.4} K, LU − BiCGSTAB {:.1e} of it",
                diff / change
            );
        }
    }

    /// Viscous heat per cell sums over the layers to the film total of docs/model.md §7 hΦ_L·A.
    #[test]
    fn viscous_heat_sums_to_film_total() {
        let (p, g, mut m) = model();
        let nc = g.len();
        let h = vec![2e-5; nc];
        let pr: Vec<f64> = (0..nc).map(|c| 1e6 * (1.0 + (c as f64).sin())).collect();
        let eta = vec![p.oil_viscosity; nc];
        let phi = vec![0.8; nc];
        let q = vec![0.0; nc];
        let f = FilmInput {
            h: &h,
            p: &pr,
            eta: &eta,
            phi_x: &phi,
            phi_z: &phi,
            u: 1.2,
            q_contact: &q,
        };
        m.prepare(&f);
        let c = 5 + g.n_theta; // interior row 1
        let (w, e) = g.west_east(5);
        let px = (pr[e + g.n_theta] - pr[w + g.n_theta]) / (2.0 * g.dx());
        let pz = (pr[c + g.n_theta] - pr[c - g.n_theta]) / (2.0 * g.dz);
        let total = g.area()
            * (p.oil_viscosity * 1.2 * 1.2 / h[c]
                + h[c].powi(3) / (12.0 * p.oil_viscosity) * 0.8 * (px * px + pz * pz));
        let sum: f64 = (0..p.n_film).map(|l| m.w.q_visc[c + nc * l]).sum();
        assert!((sum - total).abs() < 1e-12 * total, "{sum} vs {total}");
    }
}
