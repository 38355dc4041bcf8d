//! Elastic and thermal deformation of the bearing shell by influence coefficients (docs/model.md §6, §7).
//!
//! Implements the influence-function method of the paper (Xiang et al. 2020, eq. 5 and eq. 6,
//! after Woodward & Paul and Wang & Shi):
//!
//! - δ_E(θ_j, z_k) = Σ_ξ Σ_η G_E(j,k; ξ,η)·[p(ξ,η) + p_c(ξ,η)]          (eq. 5)
//! - δ_T,B(θ_j, z_k) = Σ_ξ Σ_η Σ_ζ G_T(j,k; ξ,η,ζ)·ΔT(ξ,η,ζ)             (eq. 6)
//!
//! both from one linear-elastic finite-element model of the shell annulus: inner radius R_B,
//! outer radius R_B + t_shell, width L, E_B, ν_B; outer surface fixed (held by the housing, all
//! three displacement components zero), bore loaded by the film + contact pressure, ends
//! traction-free (paper Fig. 3a).
//!
//! # Element
//! 8-node hexahedra that are trilinear in the cylindrical coordinates (r, θ, z), with the
//! displacement written in the local cylindrical basis (u_r, u_θ, u_z) and the small-strain
//! operator in cylindrical coordinates
//! ε_rr = ∂u_r/∂r, ε_θθ = (u_r + ∂u_θ/∂θ)/r, ε_zz = ∂u_z/∂z,
//! γ_rθ = ∂u_r/(r∂θ) + ∂u_θ/∂r − u_θ/r, γ_θz = ∂u_θ/∂z + ∂u_z/(r∂θ), γ_rz = ∂u_r/∂z + ∂u_z/∂r,
//! integrated over dV = r dr dθ dz with full 2×2×2 Gauss quadrature. The field is continuous
//! across elements (conforming). Why this rather than Cartesian trilinear hexahedra on the chords:
//! the geometry is the exact cylinder (no polygonal O(Δθ²) error in the bore radius); every
//! element of a layer has the same stiffness matrix, so the assembled operator is exactly
//! block-circulant in θ; and the radial displacement the film needs is a nodal unknown. Rigid
//! rotation about the axis and axial translation are represented exactly, transverse rigid
//! translations only to O(Δθ²), which does not matter with the outer surface fixed.
//!
//! Mesh: n_r_shell uniform layers across the thickness (layer l = 0 at the bore), n_theta
//! elements around (element i spans θ ∈ [iΔθ, (i+1)Δθ]) and n_z across the width (element k
//! spans z ∈ [kΔz, (k+1)Δz]), so the bore face of element (0, i, k) is the Reynolds cell (i, k)
//! and the shell elements are the thermal model's shell cells.
//!
//! # Solution method: discrete Fourier decomposition in θ (exact for this mesh)
//! Because the stiffness K of the 3D mesh is block-circulant in θ, the discrete Fourier
//! transform over the n_theta node columns block-diagonalises it exactly:
//! K̂_m = K_0 + K_1 ω^m + K_1ᵀ ω^−m, ω = e^{2πi/n_theta}, m = 0..=n_theta/2 (the other modes are
//! complex conjugates). Each K̂_m is a Hermitian positive definite matrix of the 3·n_r·(n_z+1)
//! unknowns of one node column, banded when numbered z-slowest; it is factorised by a banded
//! complex Cholesky. This is *not* a truncated Fourier-series model: it is the same 3D FE
//! solution as a sparse solve of K (a unit test checks the two against each other with the
//! sparse Cholesky of `linsolve`), obtained at a cost of milliseconds instead of seconds
//! (measured with the sparse solver: 12.7 ms per thermal solve and 0.5 s set-up at 72×16×4,
//! 16 s set-up at 144×32×8; by modes, `benches/elastic.rs`: 16 ms set-up and 0.4 ms per thermal
//! map at 72×16×4, 2.8 ms per thermal map at 144×32×4). Per mode, n_z solves y_{m,k} = K̂_m⁻¹ b_k against the bore
//! face-averaging vectors b_k give both kernels, by reciprocity:
//! - elastic: G((j,k) ← (0,η)) = (A/16n) Σ_m |1+ω^m|² ω^{mj} b_kᵀ y_{m,η}, A = R_B Δθ Δz;
//! - thermal: the transfer Θ_m[k, (k',l')] = −¼(1+ω^m)·α_B·y_{m,k}ᴴ g_m(k',l') from the θ-DFT
//!   of the shell temperature rise to the DFT of the bore growth, g_m the mode-m element load
//!   of a unit thermal strain.
//!
//! # Conventions
//! - Pressure on the bore acts outward (+r) on the shell; δ_E is the radial displacement of the
//!   bore, outward positive (it opens the gap, docs/model.md §2). δ_T,B is the inward radial displacement
//!   (growth into the gap), positive for heating.
//! - Loads are consistent nodal loads: a pressure p on the bilinear bore face of cell (i, k) puts
//!   p·R_B·Δθ·Δz/4 on each of its four nodes; the displacement of a cell is the value of the
//!   shape functions at the face centre, i.e. the mean of its four face nodes. Hence
//!   G(c, c')·A_c' = G(c', c)·A_c (Maxwell–Betti) holds to round-off.
//! - The thermal strain is α_B ΔT (isotropic), ΔT constant per shell element.
//! - Layout of the pressure and deflection arrays: Reynolds cell index i + n_theta·k; of the
//!   shell temperature rise: i + n_theta·(k + n_z·l).
//!
//! # Storage and cost
//! The annulus is rotationally periodic, so G depends only on (j − ξ mod n_theta, k, η): the
//! kernel has n_theta·n_z² values (0.15 MB at 72×16, 1.2 MB at 144×32), stored as
//! `kernel[(k·n_z + η)·n_theta + s]` = G((j, k) ← (j + s mod n_theta, η)), so that one
//! deflection value is a sum of contiguous dot products (two per source row, split at the wrap);
//! [`ElasticShell::deflection_direct`] evaluates δ_E that way in n_theta²·n_z² multiply-adds.
//! Because the sum over ξ is a circular correlation, δ_j = Σ_s g_s p_{j+s} per (k, η) pair, its
//! θ-DFT is δ̂_m = conj(ĝ_m)·p̂_m exactly. The shell is symmetric under θ → −θ and about its
//! mid-plane, so the kernel is even in s (ĝ_m real) and G(k ← η) = G(n_z−1−k ← n_z−1−η); in
//! the mirror sums and differences of the rows, p̂_η ± p̂_{n_z−1−η}, the n_z × n_z product of
//! each mode splits into two real blocks of about half the size, a quarter of the complex
//! product's multiplications. [`ElasticShell::deflection`] therefore stores those two blocks'
//! spectra, scaled by 1/n_theta (about n_z²/2·(n_theta/2+1) reals, in addition to the real
//! kernel; `new` checks both symmetries to 1e-10 of the largest value and refuses a kernel
//! without them), and per call does n_z forward real FFTs of the pressure rows, the two block
//! products and n_z inverse real FFTs (O(n_z²·n_theta/2 + n_z·n_theta·log n_theta)); plans
//! and scratch are made in `new`, the scratch is interior (`RefCell`, so the shell is `Send`
//! but not `Sync`) and nothing is allocated per call. It agrees with the direct product to
//! round-off (≤ 1e-12 of the largest value on random fields, `tests/elastic.rs`); its cost
//! against the direct product and against the grid is measured by `benches/elastic.rs`
//! (README "Performance").
//! [`ElasticShell::thermal_growth`] is a θ real FFT of each row of the temperature rise
//! (n_z·n_r of them), the per-mode transfer (n_theta/2·n_z²·n_r) and n_z inverse real FFTs, in
//! preallocated scratch (the deflection's); the transfer holds (n_theta/2+1)·n_z²·n_r complex values (0.6 MB at
//! 72×16×4, 4.8 MB at 144×32×4).
//!
//! # Approximations
//! Linear elasticity, small strain, isotropic homogeneous shell; the housing is rigid; thermal
//! stresses do not feed back on anything but δ_T,B. The kernels are not cached on disk (docs/model.md §6
//! allows it; building them takes milliseconds).
#![forbid(unsafe_code)]

use crate::grid::Grid;
use crate::linsolve::dot;
use crate::params::Params;
use nalgebra::Complex;
use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use std::cell::RefCell;
use std::sync::Arc;

type C64 = Complex<f64>;

/// Boundary condition at the bearing ends z = 0 and z = L.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EndCondition {
    /// Traction-free ends: the bearing of docs/model.md §6 (the default of [`ElasticShell::new`]).
    Free,
    /// Roller ends: u_z = 0 at z = 0 and z = L, no shear traction. Under a load uniform in θ and
    /// z this reproduces the plane-strain state exactly; used to verify against closed forms.
    AxiallyConstrained,
}

/// Marker of a constrained (eliminated) degree of freedom.
const FIXED: usize = usize::MAX;

/// Number of degrees of freedom of one element (8 nodes × 3 components).
const NDOF_E: usize = 24;

/// Local node a = i_r + 2 i_θ + 4 i_z of an element → (i_r, i_θ, i_z).
#[inline]
fn local_node(a: usize) -> (usize, usize, usize) {
    (a & 1, (a >> 1) & 1, (a >> 2) & 1)
}

/// Influence-coefficient model of the shell: elastic kernel G_E (circulant in θ) and the
/// per-Fourier-mode thermal transfer G_T, plus the scratch of the thermal map.
pub struct ElasticShell {
    n_theta: usize,
    n_z: usize,
    n_r: usize,
    /// `kernel[(k·n_z + η)·n_theta + s]` = G((j, k) ← (j + s mod n_theta, η)) [m/Pa].
    kernel: Vec<f64>,
    /// The kernel's spectra split by the shell's mirror symmetry about the mid-plane (see
    /// [`ElasticShell::deflection`]): with ĝ_{k,η}(m)/n_theta the forward real DFT of the
    /// kernel row `kernel[(k·n_z + η)·n_theta ..][..n_theta]`, real since the kernel is even in
    /// θ, and a = ⌊n_z/2⌋, e = ⌈n_z/2⌉, for k, η < e:
    /// `spec_even[(k·e + η)·(n_theta/2+1) + m]` = (ĝ_{k,η} + ĝ_{k,n_z−1−η})/(2 n_theta) for
    /// η < a, ĝ_{k,a}/n_theta for the middle row η = a of an odd n_z; and for k, η < a
    /// `spec_odd[(k·a + η)·(n_theta/2+1) + m]` = (ĝ_{k,η} − ĝ_{k,n_z−1−η})/(2 n_theta) [m/Pa].
    spec_even: Vec<f64>,
    spec_odd: Vec<f64>,
    /// Real FFT plans of length n_theta (forward and inverse), made once.
    fft_forward: Arc<dyn RealToComplex<f64>>,
    fft_inverse: Arc<dyn ComplexToReal<f64>>,
    /// Scratch of [`ElasticShell::deflection`] (interior, so that it keeps `&self`).
    conv: RefCell<ConvScratch>,
    /// `thermal_transfer[(m·n_z + k)·n_z·n_r + (k' + n_z·l')]` = Θ_m[k, (k', l')] [m/K].
    thermal_transfer: Vec<C64>,
    /// Scratch: θ-DFT of the shell temperature rise, index m·n_z·n_r + (k + n_z·l).
    t_hat: Vec<C64>,
    /// Scratch: DFT of the bore growth, index m·n_z + k (weights and 1/n included).
    h_hat: Vec<C64>,
}

/// Preallocated buffers of the real FFTs over θ: the convolution of [`ElasticShell::deflection`]
/// and the transforms of [`ElasticShell::thermal_growth`].
struct ConvScratch {
    /// One pressure row (the forward FFT destroys its input), length n_theta.
    row: Vec<f64>,
    /// Spectra of the n_z pressure rows, index η·(n_theta/2+1) + m.
    p_hat: Vec<C64>,
    /// Mirror sums and differences of the pressure spectra, p̂_η ± p̂_{n_z−1−η} (and the
    /// middle row p̂_a of an odd n_z in the sums), index η·(n_theta/2+1) + m.
    p_even: Vec<C64>,
    p_odd: Vec<C64>,
    /// Spectra of the deflection rows k and n_z−1−k, length n_theta/2+1 each (destroyed by
    /// the inverse FFT).
    d_low: Vec<C64>,
    d_high: Vec<C64>,
    /// FFT work space, the larger of the forward and inverse scratch lengths.
    work: Vec<C64>,
}

impl std::fmt::Debug for ElasticShell {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ElasticShell")
            .field("n_theta", &self.n_theta)
            .field("n_z", &self.n_z)
            .field("n_r", &self.n_r)
            .finish_non_exhaustive()
    }
}

/// Unknowns of one node column (all nodes (l, k) at one θ), numbered z-slowest
/// (c + 3·(l + n_r·k) before constraints) so that every mode matrix is banded.
struct ColumnDofs {
    n_r: usize,
    /// Equation of (component c, layer node l, z node k) at index c + 3·(l + (n_r+1)·k),
    /// [`FIXED`] for the outer surface l = n_r and for constrained axial components.
    eq: Vec<usize>,
    neq: usize,
    /// Half bandwidth of the mode matrices.
    bw: usize,
}

impl ColumnDofs {
    fn new(n_r: usize, n_z: usize, ends: EndCondition) -> ColumnDofs {
        let mut eq = vec![FIXED; 3 * (n_r + 1) * (n_z + 1)];
        let mut neq = 0;
        for k in 0..=n_z {
            for l in 0..n_r {
                for c in 0..3 {
                    let roller = c == 2 && (k == 0 || k == n_z);
                    if ends == EndCondition::AxiallyConstrained && roller {
                        continue;
                    }
                    eq[c + 3 * (l + (n_r + 1) * k)] = neq;
                    neq += 1;
                }
            }
        }
        let mut cd = ColumnDofs {
            n_r,
            eq,
            neq,
            bw: 0,
        };
        let mut bw = 0;
        for k in 0..n_z {
            for l in 0..n_r {
                let e = cd.element(l, k);
                for &a in e.iter().filter(|&&a| a != FIXED) {
                    for &b in e.iter().filter(|&&b| b != FIXED) {
                        bw = bw.max(a.abs_diff(b));
                    }
                }
            }
        }
        cd.bw = bw;
        cd
    }

    /// Equation of component c of column node (l, k).
    #[inline]
    fn at(&self, c: usize, l: usize, k: usize) -> usize {
        self.eq[c + 3 * (l + (self.n_r + 1) * k)]
    }

    /// Column equations of the 24 local dofs of element (l, k) (θ position ignored).
    fn element(&self, l: usize, k: usize) -> [usize; NDOF_E] {
        let mut out = [FIXED; NDOF_E];
        for (a, chunk) in out.chunks_exact_mut(3).enumerate() {
            let (ir, _, iz) = local_node(a);
            for (c, o) in chunk.iter_mut().enumerate() {
                *o = self.at(c, l + ir, k + iz);
            }
        }
        out
    }
}

/// Hermitian positive definite band matrix (lower band stored by rows) with an in-place
/// Cholesky factorisation A = L Lᴴ.
struct BandHermitian {
    n: usize,
    bw: usize,
    /// `a[i·(bw+1) + (i−j)]` = A[i][j] (then L[i][j]) for i−bw ≤ j ≤ i.
    a: Vec<C64>,
}

impl BandHermitian {
    fn new(n: usize, bw: usize) -> BandHermitian {
        BandHermitian {
            n,
            bw,
            a: vec![C64::new(0.0, 0.0); n * (bw + 1)],
        }
    }
    #[inline]
    fn idx(&self, i: usize, j: usize) -> usize {
        debug_assert!(j <= i && i - j <= self.bw);
        i * (self.bw + 1) + (i - j)
    }
    fn clear(&mut self) {
        self.a.iter_mut().for_each(|v| *v = C64::new(0.0, 0.0));
    }
    /// A[i][j] += v for i ≥ j.
    #[inline]
    fn add(&mut self, i: usize, j: usize, v: C64) {
        let p = self.idx(i, j);
        self.a[p] += v;
    }
    fn factor(&mut self) -> Result<(), String> {
        for i in 0..self.n {
            let j0 = i.saturating_sub(self.bw);
            for j in j0..=i {
                let mut s = self.a[self.idx(i, j)];
                for p in j0..j {
                    s -= self.a[self.idx(i, p)] * self.a[self.idx(j, p)].conj();
                }
                if j == i {
                    if s.re <= 0.0 || !s.re.is_finite() {
                        return Err(format!(
                            "elastic: mode matrix not positive definite at row {i}"
                        ));
                    }
                    let d = self.idx(i, i);
                    self.a[d] = C64::new(s.re.sqrt(), 0.0);
                } else {
                    let d = self.a[self.idx(j, j)].re;
                    let p = self.idx(i, j);
                    self.a[p] = s / d;
                }
            }
        }
        Ok(())
    }
    /// Solves L Lᴴ x = b in place.
    fn solve(&self, x: &mut [C64]) {
        let w = self.bw + 1;
        for i in 0..self.n {
            let j0 = i.saturating_sub(self.bw);
            // Row i of L holds L[i][i−o] at offset o.
            let row = &self.a[i * w..(i + 1) * w];
            let s: C64 = x[j0..i]
                .iter()
                .zip(row[1..=i - j0].iter().rev())
                .map(|(xp, l)| l * xp)
                .sum();
            x[i] = (x[i] - s) / row[0].re;
        }
        for i in (0..self.n).rev() {
            let q1 = (i + w).min(self.n);
            let s: C64 = (i + 1..q1)
                .map(|q| self.a[self.idx(q, i)].conj() * x[q])
                .sum();
            x[i] = (x[i] - s) / self.a[self.idx(i, i)].re;
        }
    }
}

/// Checks the inputs of [`ElasticShell::with_ends`]; returns the Lamé constants (λ, μ).
fn check_inputs(p: &Params, grid: &Grid) -> Result<(f64, f64), String> {
    let (n, nz, nr) = (grid.n_theta, grid.n_z, p.n_r_shell);
    let (r_b, t, e, nu) = (
        p.bearing_radius,
        p.shell_thickness,
        p.bearing_e,
        p.bearing_nu,
    );
    if n < 3 || nz < 1 {
        return Err(format!(
            "elastic: grid {n}×{nz} too small (need n_theta ≥ 3, n_z ≥ 1)"
        ));
    }
    if nr < 1 {
        return Err("elastic: n_r_shell must be at least 1".into());
    }
    let same = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(b.abs());
    if !same(grid.radius, r_b) || !same(grid.width, p.bearing_width) {
        return Err(format!(
            "elastic: grid (R = {} m, L = {} m) does not match the parameters (R_B = {} m, L = {} m)",
            grid.radius, grid.width, r_b, p.bearing_width
        ));
    }
    if !(r_b > 0.0 && r_b.is_finite() && t > 0.0 && t.is_finite() && grid.width > 0.0) {
        return Err(format!(
            "elastic: bad geometry R_B = {r_b} m, t_shell = {t} m"
        ));
    }
    if !(e > 0.0 && e.is_finite() && nu > -1.0 && nu < 0.5) {
        return Err(format!("elastic: bad material E_B = {e} Pa, ν_B = {nu}"));
    }
    if !p.bearing_alpha.is_finite() {
        return Err(format!("elastic: bad α_B = {}", p.bearing_alpha));
    }
    Ok(lame_constants(e, nu))
}

impl ElasticShell {
    /// Builds the FE model and the influence kernel for the bore cells of `grid`.
    pub fn new(p: &Params, grid: &Grid) -> Result<ElasticShell, String> {
        ElasticShell::with_ends(p, grid, EndCondition::Free)
    }

    /// As [`ElasticShell::new`] with a chosen end condition (verification runs use
    /// [`EndCondition::AxiallyConstrained`]).
    pub fn with_ends(p: &Params, grid: &Grid, ends: EndCondition) -> Result<ElasticShell, String> {
        let (lambda, mu) = check_inputs(p, grid)?;
        let n = grid.n_theta;
        let nz = grid.n_z;
        let nr = p.n_r_shell;
        let r_b = p.bearing_radius;
        let dr = p.shell_thickness / nr as f64;
        let (d_theta, dz) = (grid.d_theta, grid.dz);
        let n_modes = n / 2 + 1;
        let nkl = nz * nr;

        let cols = ColumnDofs::new(nr, nz, ends);
        let neq = cols.neq;
        let mut ke = Vec::with_capacity(nr);
        let mut fth = Vec::with_capacity(nr);
        for l in 0..nr {
            let r0 = r_b + l as f64 * dr;
            ke.push(element_stiffness(r0, dr, d_theta, dz, lambda, mu));
            fth.push(element_thermal_load(r0, dr, d_theta, dz, lambda, mu));
        }
        let elems: Vec<[usize; NDOF_E]> = (0..nz)
            .flat_map(|k| (0..nr).map(move |l| (l, k)))
            .map(|(l, k)| cols.element(l, k))
            .collect();
        let elem = |l: usize, k: usize| &elems[l + nr * k];
        let bore: Vec<usize> = (0..=nz).map(|k| cols.at(0, 0, k)).collect();

        let two_pi_n = 2.0 * std::f64::consts::PI / n as f64;
        let (sin_tab, cos_tab): (Vec<f64>, Vec<f64>) =
            (0..n).map(|q| (q as f64 * two_pi_n).sin_cos()).unzip();

        let area = r_b * d_theta * dz;
        let zero = C64::new(0.0, 0.0);
        let mut kernel = vec![0.0; n * nz * nz];
        let mut thermal_transfer = vec![zero; n_modes * nz * nkl];
        let mut band = BandHermitian::new(neq, cols.bw);
        let mut y = vec![zero; nz * neq];
        for m in 0..n_modes {
            let om = C64::new(cos_tab[m], sin_tab[m]);
            // Phase ω^{m·d} of a coupling from θ-offset i_θa to i_θb, d = i_θb − i_θa.
            let phase = [[C64::new(1.0, 0.0), om], [om.conj(), C64::new(1.0, 0.0)]];
            band.clear();
            for k in 0..nz {
                for (l, ke_l) in ke.iter().enumerate() {
                    let e = elem(l, k);
                    for (pa, &qa) in e.iter().enumerate() {
                        if qa == FIXED {
                            continue;
                        }
                        let ita = local_node(pa / 3).1;
                        for (pb, &qb) in e.iter().enumerate() {
                            if qb == FIXED || qb > qa {
                                continue;
                            }
                            let itb = local_node(pb / 3).1;
                            band.add(qa, qb, phase[ita][itb] * ke_l[pa * NDOF_E + pb]);
                        }
                    }
                }
            }
            band.factor()
                .map_err(|e| format!("{e} (Fourier mode {m})"))?;
            for (k, yk) in y.chunks_exact_mut(neq).enumerate() {
                yk.iter_mut().for_each(|v| *v = zero);
                yk[bore[k]] += 1.0;
                yk[bore[k + 1]] += 1.0;
                band.solve(yk);
            }

            // Elastic kernel: real part of the mode-m term of the inverse DFT.
            let w_m = dft_weight(m, n);
            let amp = area / (16.0 * n as f64) * w_m * (2.0 + 2.0 * om.re);
            for k in 0..nz {
                for (eta, y_eta) in y.chunks_exact(neq).enumerate() {
                    let s_m = y_eta[bore[k]] + y_eta[bore[k + 1]];
                    let row = &mut kernel[(k * nz + eta) * n..(k * nz + eta + 1) * n];
                    let mut q = 0usize;
                    for g in row.iter_mut() {
                        // Re(S ω^{−ms}) with q = m·s mod n.
                        *g += amp * (s_m.re * cos_tab[q] + s_m.im * sin_tab[q]);
                        q += m;
                        if q >= n {
                            q -= n;
                        }
                    }
                }
            }

            // Thermal transfer Θ_m[k, (k', l')] = −¼(1+ω^m) α y_{m,k}ᴴ g_m(k', l').
            let pre = (C64::new(1.0, 0.0) + om) * (-0.25 * p.bearing_alpha);
            let load_phase = [C64::new(1.0, 0.0), om.conj()];
            for (k, yk) in y.chunks_exact(neq).enumerate() {
                for (l2, f_l) in fth.iter().enumerate() {
                    for k2 in 0..nz {
                        let e = elem(l2, k2);
                        let mut acc = zero;
                        for (pa, &qa) in e.iter().enumerate() {
                            if qa != FIXED {
                                let it = local_node(pa / 3).1;
                                acc += yk[qa].conj() * load_phase[it] * f_l[pa];
                            }
                        }
                        thermal_transfer[(m * nz + k) * nkl + k2 + nz * l2] = pre * acc;
                    }
                }
            }
        }
        // Spectra of the kernel rows for the FFT convolution of `deflection`:
        // δ_j = Σ_s g_s p_{j+s} ⇒ δ̂_m = conj(ĝ_m)·p̂_m (g real), with the 1/n of the inverse.
        let mut planner = RealFftPlanner::<f64>::new();
        let fft_forward = planner.plan_fft_forward(n);
        let fft_inverse = planner.plan_fft_inverse(n);
        let mut work = vec![
            zero;
            fft_forward
                .get_scratch_len()
                .max(fft_inverse.get_scratch_len())
        ];
        let mut row = vec![0.0; n];
        let mut kernel_hat = vec![zero; nz * nz * n_modes];
        let inv_n = 1.0 / n as f64;
        for (g, g_hat) in kernel
            .chunks_exact(n)
            .zip(kernel_hat.chunks_exact_mut(n_modes))
        {
            row.copy_from_slice(g);
            fft_forward
                .process_with_scratch(&mut row, g_hat, &mut work)
                .map_err(|e| format!("elastic: kernel FFT: {e}"))?;
            g_hat.iter_mut().for_each(|v| *v *= inv_n);
        }
        let (spec_even, spec_odd) = mirror_spectra(&kernel_hat, nz, n_modes)?;
        let (half, even) = (nz / 2, nz.div_ceil(2));
        let conv = RefCell::new(ConvScratch {
            row,
            p_hat: vec![zero; nz * n_modes],
            p_even: vec![zero; even * n_modes],
            p_odd: vec![zero; half * n_modes],
            d_low: vec![zero; n_modes],
            d_high: vec![zero; n_modes],
            work,
        });

        Ok(ElasticShell {
            n_theta: n,
            n_z: nz,
            n_r: nr,
            kernel,
            spec_even,
            spec_odd,
            fft_forward,
            fft_inverse,
            conv,
            thermal_transfer,
            t_hat: vec![zero; n_modes * nkl],
            h_hat: vec![zero; n_modes * nz],
        })
    }

    /// Number of bore cells n_theta·n_z (never 0: the input check asks for 3 at least).
    #[allow(clippy::len_without_is_empty)]
    pub fn len(&self) -> usize {
        self.n_theta * self.n_z
    }

    /// Number of shell elements n_theta·n_z·n_r_shell (length of the `dt_shell` array).
    pub fn n_shell_cells(&self) -> usize {
        self.n_theta * self.n_z * self.n_r
    }

    /// Influence coefficient G(target ← source) [m/Pa] between bore cells (flat indices).
    pub fn influence(&self, target: usize, source: usize) -> f64 {
        let n = self.n_theta;
        let (j, k) = (target % n, target / n);
        let eta = source / n;
        assert!(
            k < self.n_z && eta < self.n_z,
            "elastic: cell index out of range"
        );
        // The circumferential offset of the source from the target, (ξ − j) mod n with
        // ξ = source mod n (source ≡ ξ mod n).
        let s = (source + n - j) % n;
        self.kernel[(k * self.n_z + eta) * n + s]
    }

    /// δ_E[c] = Σ_c' G(c,c')·pressure[c'] [m], pressure per bore cell [Pa] (fluid + contact),
    /// outward positive. Exact circular convolution in θ by real FFTs of length n_theta:
    /// n_z forward transforms, the per-mode n_z × n_z spectral product, n_z inverse transforms
    /// (O(n_z²·n_theta/2 + n_z·n_theta log n_theta)). Same result as
    /// [`ElasticShell::deflection_direct`] to round-off. No allocation (interior preallocated
    /// scratch; the shell is therefore `Send` but not `Sync`).
    pub fn deflection(&self, pressure: &[f64], delta: &mut [f64]) {
        let n = self.n_theta;
        let nz = self.n_z;
        let nh = n / 2 + 1;
        let (half, even) = (nz / 2, nz.div_ceil(2));
        assert_eq!(pressure.len(), n * nz, "elastic: pressure length");
        assert_eq!(delta.len(), n * nz, "elastic: deflection length");
        let mut guard = self.conv.borrow_mut();
        let ConvScratch {
            row,
            p_hat,
            p_even,
            p_odd,
            d_low,
            d_high,
            work,
        } = &mut *guard;
        for (p_row, p_h) in pressure.chunks_exact(n).zip(p_hat.chunks_exact_mut(nh)) {
            row.copy_from_slice(p_row);
            self.fft_forward
                .process_with_scratch(row, p_h, work)
                .expect("elastic: forward FFT buffers sized in new");
        }
        // Mirror sums and differences of the rows η and n_z − 1 − η.
        for eta in 0..half {
            let (lo, hi) = (
                &p_hat[eta * nh..][..nh],
                &p_hat[(nz - 1 - eta) * nh..][..nh],
            );
            let e = &mut p_even[eta * nh..][..nh];
            for ((e, a), b) in e.iter_mut().zip(lo).zip(hi) {
                *e = a + b;
            }
            let o = &mut p_odd[eta * nh..][..nh];
            for ((o, a), b) in o.iter_mut().zip(lo).zip(hi) {
                *o = a - b;
            }
        }
        if even > half {
            p_even[half * nh..][..nh].copy_from_slice(&p_hat[half * nh..][..nh]);
        }
        for k in 0..even {
            // δ̂_k = E_k + O_k and δ̂_{n_z−1−k} = E_k − O_k, E_k = Σ_η A⁺_{k,η} (p̂_η + p̂_{n_z−1−η})
            // and O_k = Σ_η A⁻_{k,η} (p̂_η − p̂_{n_z−1−η}), the A real.
            mode_product(&self.spec_even[k * even * nh..][..even * nh], p_even, d_low);
            if k < half {
                mode_product(&self.spec_odd[k * half * nh..][..half * nh], p_odd, d_high);
                for (l, h) in d_low.iter_mut().zip(d_high.iter_mut()) {
                    let (e, o) = (*l, *h);
                    *l = e + o;
                    *h = e - o;
                }
            }
            self.inverse_row(d_low, &mut delta[k * n..][..n], work);
            if k < half {
                self.inverse_row(d_high, &mut delta[(nz - 1 - k) * n..][..n], work);
            }
        }
    }

    /// One deflection row from its spectrum (destroyed) by the inverse real FFT.
    fn inverse_row(&self, d_hat: &mut [C64], d_row: &mut [f64], work: &mut [C64]) {
        // The mean and (even n) Nyquist terms of a real signal are real; drop the round-off.
        let nh = d_hat.len();
        d_hat[0].im = 0.0;
        if self.n_theta.is_multiple_of(2) {
            d_hat[nh - 1].im = 0.0;
        }
        self.fft_inverse
            .process_with_scratch(d_hat, d_row, work)
            .expect("elastic: inverse FFT buffers sized in new");
    }

    /// The same δ_E as [`ElasticShell::deflection`] by the direct circulant product,
    /// n_theta²·n_z² multiply-adds (reference for tests and benchmarks). No allocation.
    pub fn deflection_direct(&self, pressure: &[f64], delta: &mut [f64]) {
        let n = self.n_theta;
        let nz = self.n_z;
        assert_eq!(pressure.len(), n * nz, "elastic: pressure length");
        assert_eq!(delta.len(), n * nz, "elastic: deflection length");
        for (d_row, kern_k) in delta
            .chunks_exact_mut(n)
            .zip(self.kernel.chunks_exact(n * nz))
        {
            for (j, d) in d_row.iter_mut().enumerate() {
                // δ(j,k) = Σ_η Σ_s G[k,η][s]·p[(j+s) mod n, η]: two contiguous dot products per
                // row η, split at the periodic wrap.
                *d = kern_k
                    .chunks_exact(n)
                    .zip(pressure.chunks_exact(n))
                    .map(|(g, p)| {
                        let (g_a, g_b) = g.split_at(n - j);
                        let (p_a, p_b) = p.split_at(j);
                        dot(g_a, p_b) + dot(g_b, p_a)
                    })
                    .sum();
            }
        }
    }

    /// Bore radial growth INTO the gap δ_T,B ≥ 0 for heating [m] per bore cell, from the shell
    /// temperature rise dT_shell [K] given per shell element, layout index
    /// i + n_theta·(k + n_z·l), l = 0 the layer at the bore, l = n_r_shell − 1 at the outer
    /// surface. Thermal strain α_B ΔT, outer surface fixed. Exact FE solution through the
    /// per-mode transfer computed in [`ElasticShell::new`]; no allocation.
    pub fn thermal_growth(&mut self, dt_shell: &[f64], delta_t: &mut [f64]) {
        let n = self.n_theta;
        let nz = self.n_z;
        let nkl = nz * self.n_r;
        let n_modes = n / 2 + 1;
        assert_eq!(dt_shell.len(), n * nkl, "elastic: shell temperature length");
        assert_eq!(delta_t.len(), n * nz, "elastic: thermal growth length");
        let mut guard = self.conv.borrow_mut();
        let ConvScratch {
            row, d_low, work, ..
        } = &mut *guard;
        // Forward real FFT over θ of every (k, l) row: T̂_m = Σ_i ΔT_i ω^{−mi}.
        for (kl, t_row) in dt_shell.chunks_exact(n).enumerate() {
            row.copy_from_slice(t_row);
            self.fft_forward
                .process_with_scratch(row, d_low, work)
                .expect("elastic: forward FFT buffers sized in new");
            for (m, v) in d_low.iter().enumerate() {
                self.t_hat[m * nkl + kl] = *v;
            }
        }
        // Per-mode transfer, with the inverse's 1/n folded in (the inverse real FFT counts
        // each conjugate pair itself: the weights w_m of the modes 0..=n/2).
        let inv_n = 1.0 / n as f64;
        for m in 0..n_modes {
            let t_m = &self.t_hat[m * nkl..(m + 1) * nkl];
            for k in 0..nz {
                let theta = &self.thermal_transfer[(m * nz + k) * nkl..(m * nz + k + 1) * nkl];
                let acc: C64 = theta.iter().zip(t_m).map(|(a, b)| a * b).sum();
                self.h_hat[m * nz + k] = acc * inv_n;
            }
        }
        // Inverse real FFT per row: δ(j, k) = Σ_m w_m Re(ĥ_m(k) ω^{mj}).
        for (k, out_row) in delta_t.chunks_exact_mut(n).enumerate() {
            for (m, v) in d_low.iter_mut().enumerate() {
                *v = self.h_hat[m * nz + k];
            }
            self.inverse_row(d_low, out_row, work);
        }
    }
}

/// Lamé constants (λ, μ) [Pa] of an isotropic material.
fn lame_constants(e: f64, nu: f64) -> (f64, f64) {
    let lambda = e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
    let mu = e / (2.0 * (1.0 + nu));
    (lambda, mu)
}

/// Two-point Gauss abscissae on [−1, 1] (weights 1).
const GAUSS2: [f64; 2] = [-0.577_350_269_189_625_8, 0.577_350_269_189_625_8];

/// Strain–displacement matrix B (6 × 24, strains ordered rr, θθ, zz, rθ, θz, rz, engineering
/// shear) of the cylindrical trilinear element at the natural point (ξ, η, ζ), and the volume
/// weight r·(Δr/2)(Δθ/2)(Δz/2) of that point.
fn strain_matrix(
    r0: f64,
    dr: f64,
    dth: f64,
    dz: f64,
    xi: f64,
    eta: f64,
    zeta: f64,
) -> ([[f64; NDOF_E]; 6], f64) {
    let r = r0 + 0.5 * (1.0 + xi) * dr;
    // 1-D linear shape functions and their derivatives in physical coordinates.
    let nr = [0.5 * (1.0 - xi), 0.5 * (1.0 + xi)];
    let dnr = [-1.0 / dr, 1.0 / dr];
    let nt = [0.5 * (1.0 - eta), 0.5 * (1.0 + eta)];
    let dnt = [-1.0 / dth, 1.0 / dth];
    let nzf = [0.5 * (1.0 - zeta), 0.5 * (1.0 + zeta)];
    let dnz = [-1.0 / dz, 1.0 / dz];
    let mut b = [[0.0; NDOF_E]; 6];
    for a in 0..8 {
        let (ir, it, iz) = local_node(a);
        let nn = nr[ir] * nt[it] * nzf[iz];
        let n_r = dnr[ir] * nt[it] * nzf[iz];
        let n_t = nr[ir] * dnt[it] * nzf[iz] / r; // (1/r) ∂N/∂θ
        let n_z = nr[ir] * nt[it] * dnz[iz];
        let (cr, ct, cz) = (3 * a, 3 * a + 1, 3 * a + 2);
        b[0][cr] = n_r;
        b[1][cr] = nn / r;
        b[1][ct] = n_t;
        b[2][cz] = n_z;
        b[3][cr] = n_t;
        b[3][ct] = n_r - nn / r;
        b[4][ct] = n_z;
        b[4][cz] = n_t;
        b[5][cr] = n_z;
        b[5][cz] = n_r;
    }
    (b, r * 0.125 * dr * dth * dz)
}

/// Isotropic elasticity matrix applied to a strain vector (rr, θθ, zz, rθ, θz, rz).
#[inline]
fn stress(strain: &[f64; 6], lambda: f64, mu: f64) -> [f64; 6] {
    let tr = strain[0] + strain[1] + strain[2];
    [
        lambda * tr + 2.0 * mu * strain[0],
        lambda * tr + 2.0 * mu * strain[1],
        lambda * tr + 2.0 * mu * strain[2],
        mu * strain[3],
        mu * strain[4],
        mu * strain[5],
    ]
}

/// Stiffness matrix (24 × 24, row-major) of the element r ∈ [r0, r0+dr], Δθ = dth, Δz = dz;
/// local node a = i_r + 2 i_θ + 4 i_z, dof 3a + (0: u_r, 1: u_θ, 2: u_z). Full 2×2×2 Gauss.
fn element_stiffness(r0: f64, dr: f64, dth: f64, dz: f64, lambda: f64, mu: f64) -> Vec<f64> {
    let mut ke = vec![0.0; NDOF_E * NDOF_E];
    for &xi in &GAUSS2 {
        for &eta in &GAUSS2 {
            for &zeta in &GAUSS2 {
                let (b, w) = strain_matrix(r0, dr, dth, dz, xi, eta, zeta);
                // DB column by column.
                let mut db = [[0.0; 6]; NDOF_E];
                for (q, dbq) in db.iter_mut().enumerate() {
                    let col = [b[0][q], b[1][q], b[2][q], b[3][q], b[4][q], b[5][q]];
                    *dbq = stress(&col, lambda, mu);
                }
                for p in 0..NDOF_E {
                    let row = &mut ke[p * NDOF_E..(p + 1) * NDOF_E];
                    for (q, kpq) in row.iter_mut().enumerate() {
                        let s: f64 = (0..6).map(|m| b[m][p] * db[q][m]).sum();
                        *kpq += w * s;
                    }
                }
            }
        }
    }
    ke
}

/// Element load of a unit isotropic thermal strain: ∫ Bᵀ D (1,1,1,0,0,0)ᵀ dV [N per unit strain].
fn element_thermal_load(
    r0: f64,
    dr: f64,
    dth: f64,
    dz: f64,
    lambda: f64,
    mu: f64,
) -> [f64; NDOF_E] {
    let sig = stress(&[1.0, 1.0, 1.0, 0.0, 0.0, 0.0], lambda, mu);
    let mut f = [0.0; NDOF_E];
    for &xi in &GAUSS2 {
        for &eta in &GAUSS2 {
            for &zeta in &GAUSS2 {
                let (b, w) = strain_matrix(r0, dr, dth, dz, xi, eta, zeta);
                for (p, fp) in f.iter_mut().enumerate() {
                    *fp += w * (0..6).map(|m| b[m][p] * sig[m]).sum::<f64>();
                }
            }
        }
    }
    f
}

/// Weight of Fourier mode m (0 ≤ m ≤ n/2) in the inverse real DFT of length n: 1 for the mean
/// and, for even n, the Nyquist mode (their own conjugates), 2 for the others (each stands for
/// itself and its conjugate n − m).
fn dft_weight(m: usize, n: usize) -> f64 {
    if m == 0 || 2 * m == n {
        1.0
    } else {
        2.0
    }
}

/// Reference solution by one sparse Cholesky solve of the assembled 3D stiffness (no Fourier
/// decomposition), to check the mode-by-mode solution against.
/// d(m) = Σ_η a_η(m)·x_η(m) over the rows of `a` (real, length n_h each) and `x` (complex).
#[inline]
fn mode_product(a: &[f64], x: &[C64], d: &mut [C64]) {
    let nh = d.len();
    let mut rows = a.chunks_exact(nh).zip(x.chunks_exact(nh));
    let (a0, x0) = rows.next().expect("at least one row");
    for ((d, &a), x) in d.iter_mut().zip(a0).zip(x0) {
        *d = x * a;
    }
    for (a, x) in rows {
        for ((d, &a), x) in d.iter_mut().zip(a).zip(x) {
            *d += x * a;
        }
    }
}

/// Largest deviation, relative to the largest spectral value, that the kernel's spectra may
/// have from the symmetries [`ElasticShell::deflection`] relies on (evenness in θ: real
/// spectra; the mirror about the mid-plane: ĝ_{k,η} = ĝ_{n_z−1−k,n_z−1−η}). Both hold
/// exactly for the isotropic shell on its uniform grid with either end condition; the
/// deviations measured are round-off: ≤ 2e-14 relative on grids from 72 × 12 to 512 × 32,
/// 36 × 128 and 16 × 128 with 2–8 shell layers.
const SYMMETRY_RTOL: f64 = 1e-10;

/// The real mirror-split spectra `spec_even` and `spec_odd` of [`ElasticShell`] from the
/// kernel's spectra `hat[(k·n_z + η)·n_modes + m]` = ĝ_{k,η}(m)/n_theta, after checking the
/// symmetries they rely on.
fn mirror_spectra(hat: &[C64], nz: usize, nh: usize) -> Result<(Vec<f64>, Vec<f64>), String> {
    let g = |k: usize, eta: usize| &hat[(k * nz + eta) * nh..][..nh];
    let scale = hat.iter().fold(0.0f64, |a, v| a.max(v.re.abs()));
    let mut dev = 0.0f64;
    for k in 0..nz {
        for eta in 0..nz {
            for (v, w) in g(k, eta).iter().zip(g(nz - 1 - k, nz - 1 - eta)) {
                dev = dev.max(v.im.abs()).max((v.re - w.re).abs());
            }
        }
    }
    if !(dev <= SYMMETRY_RTOL * scale) {
        return Err(format!(
            "elastic: influence kernel not symmetric (deviation {dev:e} of {scale:e}); the \
             mirror-split convolution needs a kernel even in θ and symmetric about the mid-plane"
        ));
    }
    let (half, even) = (nz / 2, nz.div_ceil(2));
    let mut spec_even = vec![0.0; even * even * nh];
    let mut spec_odd = vec![0.0; half * half * nh];
    for k in 0..even {
        for eta in 0..even {
            let out = &mut spec_even[(k * even + eta) * nh..][..nh];
            if eta < half {
                for ((o, a), b) in out.iter_mut().zip(g(k, eta)).zip(g(k, nz - 1 - eta)) {
                    *o = 0.5 * (a.re + b.re);
                }
            } else {
                for (o, a) in out.iter_mut().zip(g(k, eta)) {
                    *o = a.re;
                }
            }
        }
    }
    for k in 0..half {
        for eta in 0..half {
            let out = &mut spec_odd[(k * half + eta) * nh..][..nh];
            for ((o, a), b) in out.iter_mut().zip(g(k, eta)).zip(g(k, nz - 1 - eta)) {
                *o = 0.5 * (a.re - b.re);
            }
        }
    }
    Ok((spec_even, spec_odd))
}

#[cfg(test)]
mod direct {
    use super::*;
    use crate::linsolve::SpdSolver;

    pub struct DirectModel {
        n: usize,
        nz: usize,
        nr: usize,
        solver: SpdSolver,
        eq_of_dof: Vec<usize>,
        fth: Vec<[f64; NDOF_E]>,
        alpha: f64,
        face_load: f64,
    }

    impl DirectModel {
        fn node(&self, l: usize, i: usize, k: usize) -> usize {
            i % self.n + self.n * (k + (self.nz + 1) * l)
        }
        fn elem_eqs(&self, l: usize, i: usize, k: usize) -> [usize; NDOF_E] {
            let mut out = [FIXED; NDOF_E];
            for (a, chunk) in out.chunks_exact_mut(3).enumerate() {
                let (ir, it, iz) = local_node(a);
                let nd = self.node(l + ir, i + it, k + iz);
                for (c, o) in chunk.iter_mut().enumerate() {
                    *o = self.eq_of_dof[3 * nd + c];
                }
            }
            out
        }

        pub fn new(p: &Params, grid: &Grid, ends: EndCondition) -> DirectModel {
            let (lambda, mu) = check_inputs(p, grid).unwrap();
            let (n, nz, nr) = (grid.n_theta, grid.n_z, p.n_r_shell);
            let dr = p.shell_thickness / nr as f64;
            let n_nodes = n * (nz + 1) * (nr + 1);
            let mut eq_of_dof = vec![FIXED; 3 * n_nodes];
            let mut neq = 0;
            for l in 0..nr {
                for k in 0..=nz {
                    for i in 0..n {
                        for c in 0..3 {
                            let roller = c == 2 && (k == 0 || k == nz);
                            if !(ends == EndCondition::AxiallyConstrained && roller) {
                                eq_of_dof[3 * (i + n * (k + (nz + 1) * l)) + c] = neq;
                                neq += 1;
                            }
                        }
                    }
                }
            }
            let mut m = DirectModel {
                n,
                nz,
                nr,
                solver: SpdSolver::new(1, &[vec![0]]).unwrap(),
                eq_of_dof,
                fth: Vec::new(),
                alpha: p.bearing_alpha,
                face_load: p.bearing_radius * grid.d_theta * grid.dz / 4.0,
            };
            let mut columns: Vec<Vec<usize>> = vec![Vec::new(); neq];
            for l in 0..nr {
                for k in 0..nz {
                    for i in 0..n {
                        let e = m.elem_eqs(l, i, k);
                        for &a in e.iter().filter(|&&a| a != FIXED) {
                            for &b in e.iter().filter(|&&b| b != FIXED && b >= a) {
                                columns[b].push(a);
                            }
                        }
                    }
                }
            }
            columns.iter_mut().for_each(|c| {
                c.sort_unstable();
                c.dedup()
            });
            let mut solver = SpdSolver::new(neq, &columns).unwrap();
            for l in 0..nr {
                let r0 = p.bearing_radius + l as f64 * dr;
                let ke = element_stiffness(r0, dr, grid.d_theta, grid.dz, lambda, mu);
                m.fth.push(element_thermal_load(
                    r0,
                    dr,
                    grid.d_theta,
                    grid.dz,
                    lambda,
                    mu,
                ));
                for k in 0..nz {
                    for i in 0..n {
                        let e = m.elem_eqs(l, i, k);
                        for (pa, &a) in e.iter().enumerate() {
                            for (pb, &b) in e.iter().enumerate() {
                                if a != FIXED && b != FIXED && a <= b {
                                    let pos = solver.position(a, b).unwrap();
                                    solver.values[pos] += ke[pa * NDOF_E + pb];
                                }
                            }
                        }
                    }
                }
            }
            solver.factorize().unwrap();
            m.solver = solver;
            m
        }

        /// Face-averaged radial displacement of every bore cell from the solution x.
        fn bore_average(&self, x: &[f64]) -> Vec<f64> {
            let u = |i: usize, k: usize| x[self.eq_of_dof[3 * self.node(0, i, k)]];
            let mut out = vec![0.0; self.n * self.nz];
            for k in 0..self.nz {
                for j in 0..self.n {
                    out[j + self.n * k] =
                        0.25 * (u(j, k) + u(j + 1, k) + u(j, k + 1) + u(j + 1, k + 1));
                }
            }
            out
        }

        /// Response of every bore cell to unit pressure on cell (0, η).
        pub fn column(&mut self, eta: usize) -> Vec<f64> {
            let mut x = vec![0.0; self.solver.n()];
            for (i, k) in [(0, eta), (1, eta), (0, eta + 1), (1, eta + 1)] {
                x[self.eq_of_dof[3 * self.node(0, i, k)]] += self.face_load;
            }
            self.solver.solve_in_place(&mut x);
            self.bore_average(&x)
        }

        /// Inward bore growth for a shell temperature rise per element.
        pub fn thermal(&mut self, dt: &[f64]) -> Vec<f64> {
            let mut x = vec![0.0; self.solver.n()];
            for l in 0..self.nr {
                for k in 0..self.nz {
                    for i in 0..self.n {
                        let s = self.alpha * dt[i + self.n * (k + self.nz * l)];
                        for (pa, &a) in self.elem_eqs(l, i, k).iter().enumerate() {
                            if a != FIXED {
                                x[a] += s * self.fth[l][pa];
                            }
                        }
                    }
                }
            }
            self.solver.solve_in_place(&mut x);
            self.bore_average(&x).iter().map(|v| -v).collect()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Element of the default mesh: R_B = 12 mm, Δr = 0.5 mm, Δθ = 5°, Δz = 0.5 mm, aluminium.
    const R0: f64 = 12e-3;
    const DR: f64 = 0.5e-3;
    const DTH: f64 = std::f64::consts::PI / 36.0;
    const DZ: f64 = 0.5e-3;

    fn material() -> (f64, f64) {
        lame_constants(73e9, 0.37)
    }

    /// Node coordinates (r, θ, z) of local node a of the test element.
    fn node_coords(a: usize) -> (f64, f64, f64) {
        let (ir, it, iz) = (a & 1, (a >> 1) & 1, (a >> 2) & 1);
        (R0 + ir as f64 * DR, it as f64 * DTH, iz as f64 * DZ)
    }

    fn apply(ke: &[f64], u: &[f64; NDOF_E]) -> [f64; NDOF_E] {
        let mut f = [0.0; NDOF_E];
        for (p, fp) in f.iter_mut().enumerate() {
            *fp = (0..NDOF_E).map(|q| ke[p * NDOF_E + q] * u[q]).sum();
        }
        f
    }

    /// Relative round-off scale of the element matrix: tolerance of exact identities,
    /// 1e-12 relative to the largest stiffness entry times |u|.
    const ELEMENT_RTOL: f64 = 1e-12;

    /// Tolerance of the Fourier-mode solution against the direct sparse 3D solve, relative to
    /// the largest coefficient: both are exact solutions of the same linear system, so they
    /// differ by round-off only, bounded by the condition number (~1e4) times ε ≈ 2e-12.
    /// Measured: at most 1.5e-15 (printed by the test).
    const FOURIER_VS_DIRECT_RTOL: f64 = 2e-12;

    /// The mode-by-mode (block-circulant) solution equals the direct sparse solve of the
    /// assembled 3D stiffness, for free and constrained ends, elastic and thermal, with odd and
    /// even n_theta (the Nyquist mode exists only for even n_theta).
    #[test]
    fn fourier_solution_equals_direct_sparse_solve() {
        for (nt, nz, nr, ends) in [
            (12, 3, 2, EndCondition::Free),
            (11, 4, 3, EndCondition::Free),
            (10, 2, 1, EndCondition::AxiallyConstrained),
        ] {
            let p = Params {
                n_theta: nt,
                n_z: nz,
                n_r_shell: nr,
                ..Params::default()
            };
            let g = Grid::new(nt, nz, p.bearing_radius, p.bearing_width);
            let mut sh = ElasticShell::with_ends(&p, &g, ends).unwrap();
            let mut dm = direct::DirectModel::new(&p, &g, ends);
            let gmax = sh.kernel.iter().fold(0.0f64, |a, &v| a.max(v.abs()));
            let mut worst = 0.0f64;
            for eta in 0..nz {
                let col = dm.column(eta);
                for (c, &v) in col.iter().enumerate() {
                    let f = sh.influence(c, nt * eta);
                    worst = worst.max((f - v).abs() / gmax);
                    assert!(
                        (f - v).abs() <= FOURIER_VS_DIRECT_RTOL * gmax,
                        "{nt}x{nz}x{nr} {ends:?}: G({c} <- {eta}) {f:e} vs direct {v:e}"
                    );
                }
            }
            let dt: Vec<f64> = (0..nt * nz * nr)
                .map(|q| 10.0 + 5.0 * ((q * 7 % 13) as f64 - 6.0))
                .collect();
            let mut fourier = vec![0.0; nt * nz];
            sh.thermal_growth(&dt, &mut fourier);
            let direct = dm.thermal(&dt);
            let dmax = direct.iter().fold(0.0f64, |a, &v| a.max(v.abs()));
            let worst_t = fourier
                .iter()
                .zip(&direct)
                .fold(0.0f64, |a, (f, d)| a.max((f - d).abs() / dmax));
            eprintln!("{nt}x{nz}x{nr} {ends:?}: influence {worst:.1e}, thermal {worst_t:.1e}");
            for (c, (f, d)) in fourier.iter().zip(&direct).enumerate() {
                assert!(
                    (f - d).abs() <= FOURIER_VS_DIRECT_RTOL * dmax,
                    "{nt}x{nz}x{nr} {ends:?}: thermal cell {c} {f:e} vs direct {d:e}"
                );
            }
        }
    }

    #[test]
    fn dft_weights_count_each_conjugate_pair_once() {
        assert_eq!(dft_weight(0, 8), 1.0);
        assert_eq!(dft_weight(4, 8), 1.0);
        assert_eq!(dft_weight(2, 8), 2.0);
        assert_eq!(dft_weight(3, 8), 2.0);
        assert_eq!(dft_weight(3, 7), 2.0);
        assert_eq!(dft_weight(0, 7), 1.0);
        // The weights of the modes 0..=n/2 sum to n: the inverse DFT of a constant is itself.
        for n in [7, 8, 36, 144] {
            let sum: f64 = (0..=n / 2).map(|m| dft_weight(m, n)).sum();
            assert_eq!(sum, n as f64, "n = {n}");
        }
    }

    #[test]
    fn band_cholesky_solves_hermitian_system() {
        // Tridiagonal Hermitian: diag 4, off-diagonal 1+i (diagonally dominant, so HPD).
        let n = 9;
        let mut b = BandHermitian::new(n, 1);
        for i in 0..n {
            b.add(i, i, C64::new(4.0, 0.0));
            if i > 0 {
                b.add(i, i - 1, C64::new(1.0, 1.0));
            }
        }
        let a = b.a.clone();
        let x: Vec<C64> = (0..n)
            .map(|i| C64::new(i as f64, 1.0 - i as f64 * 0.5))
            .collect();
        // rhs = A x with A[i][i-1] = 1+i, A[i-1][i] = 1-i.
        let mut rhs: Vec<C64> = (0..n)
            .map(|i| {
                let mut s = a[i * 2] * x[i];
                if i > 0 {
                    s += a[i * 2 + 1] * x[i - 1];
                }
                if i + 1 < n {
                    s += a[(i + 1) * 2 + 1].conj() * x[i + 1];
                }
                s
            })
            .collect();
        b.factor().unwrap();
        b.solve(&mut rhs);
        for i in 0..n {
            assert!((rhs[i] - x[i]).norm() < 1e-13 * 10.0);
        }
    }

    /// A mode matrix that is not positive definite (off-diagonal 3 against diagonal 2: the
    /// second pivot is 2 − 9/2 < 0) or holds a NaN is refused with the row named, not factored.
    #[test]
    fn band_cholesky_refuses_an_indefinite_or_non_finite_matrix() {
        let mut b = BandHermitian::new(3, 1);
        for i in 0..3 {
            b.add(i, i, C64::new(2.0, 0.0));
            if i > 0 {
                b.add(i, i - 1, C64::new(3.0, 0.0));
            }
        }
        let e = b.factor().unwrap_err();
        assert!(e.contains("not positive definite at row 1"), "{e}");
        let mut b = BandHermitian::new(2, 1);
        b.add(0, 0, C64::new(f64::NAN, 0.0));
        b.add(1, 1, C64::new(1.0, 0.0));
        let e = b.factor().unwrap_err();
        assert!(e.contains("at row 0"), "{e}");
        let mut b = BandHermitian::new(1, 0);
        b.add(0, 0, C64::new(f64::INFINITY, 0.0));
        assert!(b.factor().is_err());
    }

    /// The smallest grid the shell model takes (its stated limits: n_theta ≥ 3, n_z ≥ 1) is
    /// built; smaller ones are refused with that message.
    #[test]
    fn the_smallest_grids_are_taken_and_smaller_ones_refused() {
        let p = Params {
            n_r_shell: 1,
            ..Params::default()
        };
        let build = |nt, nz| {
            let g = Grid::new(nt, nz, p.bearing_radius, p.bearing_width);
            ElasticShell::with_ends(&p, &g, EndCondition::Free)
        };
        assert!(build(3, 1).is_ok());
        for (nt, nz) in [(2, 1), (3, 0), (2, 4)] {
            let e = build(nt, nz).unwrap_err();
            assert!(e.contains("too small"), "{nt}x{nz}: {e}");
        }
    }

    /// The parameters of an 8 × 2 grid with one shell layer.
    fn tiny_params() -> Params {
        Params {
            n_theta: 8,
            n_z: 2,
            n_r_shell: 1,
            ..Params::default()
        }
    }

    /// A grid whose radius differs from the parameters' by more than 1e-12 relative (here
    /// 1e-10) is refused as not matching; a zero width as bad geometry.
    #[test]
    fn a_grid_that_does_not_match_the_parameters_is_refused() {
        let p = tiny_params();
        let g = Grid::new(8, 2, p.bearing_radius * (1.0 + 1e-10), p.bearing_width);
        let e = ElasticShell::with_ends(&p, &g, EndCondition::Free).unwrap_err();
        assert!(e.contains("does not match"), "{e}");
        let g = Grid::new(8, 2, p.bearing_radius * (1.0 + 1e-14), p.bearing_width);
        assert!(ElasticShell::with_ends(&p, &g, EndCondition::Free).is_ok());
        let flat = Params {
            bearing_width: 0.0,
            ..p
        };
        let g = Grid::new(8, 2, p.bearing_radius, 0.0);
        let e = ElasticShell::with_ends(&flat, &g, EndCondition::Free).unwrap_err();
        assert!(e.contains("bad geometry"), "{e}");
        // Each of the other geometry values zero or infinite (the grid built to match).
        for (r_b, t) in [
            (0.0, 2e-3),
            (f64::INFINITY, 2e-3),
            (12e-3, 0.0),
            (12e-3, f64::INFINITY),
        ] {
            let q = Params {
                bearing_radius: r_b,
                shell_thickness: t,
                ..p
            };
            let g = Grid::new(8, 2, r_b, p.bearing_width);
            let e = ElasticShell::with_ends(&q, &g, EndCondition::Free).unwrap_err();
            // (An infinite R_B already fails the match: inf − inf is NaN.)
            let why = if r_b.is_finite() {
                "bad geometry"
            } else {
                "does not match"
            };
            assert!(e.contains(why), "R_B {r_b}, t {t}: {e}");
        }
        // The material: E > 0 and finite, −1 < ν < 1/2 (the bounds of an isotropic solid).
        let g = Grid::new(8, 2, p.bearing_radius, p.bearing_width);
        for (e, nu) in [(0.0, 0.3), (f64::INFINITY, 0.3), (7e10, -1.0), (7e10, 0.5)] {
            let q = Params {
                bearing_e: e,
                bearing_nu: nu,
                ..p
            };
            let err = ElasticShell::with_ends(&q, &g, EndCondition::Free).unwrap_err();
            assert!(err.contains("bad material"), "E {e}, nu {nu}: {err}");
        }
        let q = Params {
            bearing_nu: 0.4999,
            ..p
        };
        assert!(ElasticShell::with_ends(&q, &g, EndCondition::Free).is_ok());
    }

    /// The debug form names the grid of the shell (it holds large kernels that are not shown).
    #[test]
    fn debug_form_names_the_grid() {
        let p = tiny_params();
        let g = Grid::new(8, 2, p.bearing_radius, p.bearing_width);
        let sh = ElasticShell::with_ends(&p, &g, EndCondition::Free).unwrap();
        assert_eq!(
            format!("{sh:?}"),
            "ElasticShell { n_theta: 8, n_z: 2, n_r: 1, .. }"
        );
    }

    #[test]
    fn element_stiffness_is_symmetric() {
        let (l, m) = material();
        let ke = element_stiffness(R0, DR, DTH, DZ, l, m);
        let kmax = ke.iter().fold(0.0f64, |a, &v| a.max(v.abs()));
        for p in 0..NDOF_E {
            for q in 0..NDOF_E {
                let d = (ke[p * NDOF_E + q] - ke[q * NDOF_E + p]).abs();
                assert!(d <= ELEMENT_RTOL * kmax, "K[{p}][{q}] asymmetric by {d}");
            }
            assert!(ke[p * NDOF_E + p] > 0.0);
        }
    }

    /// Axial translation (u_z = 1) and rigid rotation about the axis (u_θ = r) are exactly in the
    /// element's space and strain-free, so K·u must vanish to round-off.
    #[test]
    fn element_has_exact_axial_rigid_modes() {
        let (l, m) = material();
        let ke = element_stiffness(R0, DR, DTH, DZ, l, m);
        let kmax = ke.iter().fold(0.0f64, |a, &v| a.max(v.abs()));
        let mut trans = [0.0; NDOF_E];
        let mut rot = [0.0; NDOF_E];
        for a in 0..8 {
            trans[3 * a + 2] = 1.0;
            rot[3 * a + 1] = node_coords(a).0 / R0;
        }
        for u in [trans, rot] {
            let f = apply(&ke, &u);
            let fmax = f.iter().fold(0.0f64, |a, &v| a.max(v.abs()));
            assert!(
                fmax <= 24.0 * ELEMENT_RTOL * kmax,
                "rigid mode loaded: {fmax:e}"
            );
        }
    }

    /// Free thermal expansion u_r = r, u_z = z (unit strain) is represented exactly and is
    /// stress-free, so K·u equals the element thermal load of a unit thermal strain.
    #[test]
    fn free_thermal_expansion_is_balanced_by_thermal_load() {
        let (l, m) = material();
        let ke = element_stiffness(R0, DR, DTH, DZ, l, m);
        let fth = element_thermal_load(R0, DR, DTH, DZ, l, m);
        let mut u = [0.0; NDOF_E];
        for a in 0..8 {
            let (r, _, z) = node_coords(a);
            u[3 * a] = r;
            u[3 * a + 2] = z;
        }
        let f = apply(&ke, &u);
        let fmax = fth.iter().fold(0.0f64, |a, &v| a.max(v.abs()));
        for p in 0..NDOF_E {
            assert!(
                (f[p] - fth[p]).abs() <= 1e-9 * fmax,
                "dof {p}: {} vs {}",
                f[p],
                fth[p]
            );
        }
    }

    /// Strain energy uᵀKu ≥ 0 for arbitrary nodal displacements (positive semi-definite).
    #[test]
    fn element_energy_is_non_negative() {
        let (l, m) = material();
        let ke = element_stiffness(R0, DR, DTH, DZ, l, m);
        for seed in 0..20u64 {
            let mut u = [0.0; NDOF_E];
            for (q, v) in u.iter_mut().enumerate() {
                *v = ((seed * 31 + q as u64 * 17) as f64 * 0.618).sin();
            }
            let f = apply(&ke, &u);
            let energy: f64 = f.iter().zip(&u).map(|(a, b)| a * b).sum();
            assert!(energy > 0.0);
        }
    }

    /// The symmetry check of the mirror split, on synthetic spectra of a shell's scale
    /// (entries ~1e-15, as the kernel's [m/Pa]): exactly symmetric, and perturbed in one entry
    /// by 1e-11 of the largest, they are accepted; perturbed by 1e-9 of it (in the real part,
    /// breaking the mirror symmetry, or as an imaginary part, breaking the evenness in θ) they
    /// are refused: the bound is 1e-10 of the largest entry, relative, whatever its scale.
    #[test]
    fn the_mirror_split_refuses_a_kernel_without_its_symmetries() {
        let (nz, nh) = (5, 4);
        let mut hat = vec![C64::new(0.0, 0.0); nz * nz * nh];
        for k in 0..nz {
            for eta in 0..nz {
                for m in 0..nh {
                    // Symmetric under (k, η) → (n_z−1−k, n_z−1−η): a function of |k − η| and
                    // of k + η's distance from n_z − 1.
                    let (d, s) = (k.abs_diff(eta), (k + eta).abs_diff(nz - 1));
                    let v = 1e-15 / (1.0 + d as f64 + 0.1 * s as f64 + 0.3 * m as f64);
                    hat[(k * nz + eta) * nh + m] = C64::new(v, 0.0);
                }
            }
        }
        assert!(mirror_spectra(&hat, nz, nh).is_ok());
        let scale = 1e-15;
        let entry = (nz + 3) * nh + 1; // (k, η) = (1, 3), not its own mirror
        for (rel, ok) in [(1e-11, true), (1e-9, false)] {
            for imaginary in [false, true] {
                let mut h = hat.clone();
                if imaginary {
                    h[entry].im += rel * scale;
                } else {
                    h[entry].re += rel * scale;
                }
                let r = mirror_spectra(&h, nz, nh);
                assert_eq!(r.is_ok(), ok, "deviation {rel:e}, imaginary {imaginary}");
            }
        }
    }

    #[test]
    fn lame_constants_of_steel() {
        let (l, m) = lame_constants(210e9, 0.3);
        assert!((l - 121.153_846_153_846e9).abs() < 1e3);
        assert!((m - 80.769_230_769_23e9).abs() < 1e3);
    }
}
