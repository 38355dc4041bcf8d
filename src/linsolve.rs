//! Sparse symmetric positive definite solves with `faer`, allocation-free after set-up.
//!
//! [`SpdSolver`] holds one sparsity pattern (upper triangle, compressed columns), its symbolic
//! Cholesky analysis (AMD ordering, done once), the numeric factor's storage and the scratch
//! memory. Refactoring with new values and solving then allocate nothing — the pattern the
//! Reynolds active-set iteration and the elastic FE model both need.
#![forbid(unsafe_code)]

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::cholesky::SymmetricOrdering;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, LltRef, SymbolicCholesky,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, MatMut, Par, Side};

/// Error of the sparse SPD solver.
#[derive(Debug, Clone, PartialEq)]
pub enum SolveError {
    /// Symbolic analysis failed (out of memory or bad pattern).
    Symbolic(String),
    /// The matrix is not numerically positive definite.
    NotPositiveDefinite,
}

impl std::fmt::Display for SolveError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SolveError::Symbolic(s) => write!(f, "sparse Cholesky analysis failed: {s}"),
            SolveError::NotPositiveDefinite => f.write_str("matrix is not positive definite"),
        }
    }
}
impl std::error::Error for SolveError {}

/// Compressed-column pattern from, for each column j, its sorted row indices.
pub(crate) fn csc_pattern(n: usize, columns: &[Vec<usize>]) -> SymbolicSparseColMat<usize> {
    assert_eq!(columns.len(), n);
    let mut col_ptr = Vec::with_capacity(n + 1);
    let mut row_idx = Vec::new();
    col_ptr.push(0usize);
    for rows in columns {
        debug_assert!(rows.windows(2).all(|w| w[0] < w[1]), "rows must be sorted");
        row_idx.extend_from_slice(rows);
        col_ptr.push(row_idx.len());
    }
    SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx)
}

/// Sparse SPD system with a fixed pattern: values are written in place, then
/// [`SpdSolver::factorize`] and [`SpdSolver::solve_in_place`] run without allocating.
pub struct SpdSolver {
    n: usize,
    pattern: SymbolicSparseColMat<usize>,
    /// Values of the upper triangle in the pattern's order.
    pub values: Vec<f64>,
    symbolic: SymbolicCholesky<usize>,
    l_values: Vec<f64>,
    mem: MemBuffer,
    factored: bool,
}

impl SpdSolver {
    /// Builds the solver for the upper-triangular pattern given as, for each column j, the sorted
    /// rows i ≤ j that may be non-zero (the diagonal must be present).
    pub fn new(n: usize, columns: &[Vec<usize>]) -> Result<SpdSolver, SolveError> {
        debug_assert!(
            columns
                .iter()
                .enumerate()
                .all(|(j, rows)| rows.iter().all(|&i| i <= j)),
            "upper triangle only"
        );
        let pattern = csc_pattern(n, columns);
        let nnz = pattern.row_idx().len();
        let symbolic = factorize_symbolic_cholesky(
            pattern.as_ref(),
            Side::Upper,
            SymmetricOrdering::Amd,
            CholeskySymbolicParams::default(),
        )
        .map_err(|e| SolveError::Symbolic(format!("{e:?}")))?;
        let req = StackReq::any_of(&[
            symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(1, Par::Seq),
        ]);
        let mem = MemBuffer::try_new(req).map_err(|e| SolveError::Symbolic(format!("{e:?}")))?;
        let l_values = vec![0.0; symbolic.len_val()];
        Ok(SpdSolver {
            n,
            pattern,
            values: vec![0.0; nnz],
            symbolic,
            l_values,
            mem,
            factored: false,
        })
    }

    /// Dimension of the system.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Position of entry (i, j), i ≤ j, in [`SpdSolver::values`], if in the pattern.
    pub fn position(&self, i: usize, j: usize) -> Option<usize> {
        let (i, j) = if i <= j { (i, j) } else { (j, i) };
        let start = self.pattern.col_ptr()[j];
        let rows = &self.pattern.row_idx()[start..self.pattern.col_ptr()[j + 1]];
        rows.binary_search(&i).ok().map(|p| start + p)
    }

    /// Numeric factorisation of the current values (no allocation).
    pub fn factorize(&mut self) -> Result<(), SolveError> {
        self.factored = false;
        let a = SparseColMatRef::new(self.pattern.as_ref(), &self.values);
        let stack = MemStack::new(&mut self.mem);
        self.symbolic
            .factorize_numeric_llt::<f64>(
                &mut self.l_values,
                a,
                Side::Upper,
                LltRegularization::default(),
                Par::Seq,
                stack,
                Default::default(),
            )
            .map_err(|_| SolveError::NotPositiveDefinite)?;
        self.factored = true;
        Ok(())
    }

    /// Solves A x = b in place (b → x) with the last factorisation (no allocation).
    pub fn solve_in_place(&mut self, b: &mut [f64]) {
        assert!(
            self.factored,
            "SpdSolver::solve_in_place before a successful factorize"
        );
        assert_eq!(b.len(), self.n);
        let llt = LltRef::new(&self.symbolic, &self.l_values);
        let stack = MemStack::new(&mut self.mem);
        let n = self.n;
        llt.solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(b, n, 1),
            Par::Seq,
            stack,
        );
    }

    /// A ← S A S with S = diag(s) (symmetric scaling of the stored values, no allocation).
    pub fn scale_symmetric(&mut self, s: &[f64]) {
        let cp = self.pattern.col_ptr();
        let ri = self.pattern.row_idx();
        for j in 0..self.n {
            for q in cp[j]..cp[j + 1] {
                self.values[q] *= s[ri[q]] * s[j];
            }
        }
    }

    /// y = A x for the symmetric matrix stored as its upper triangle.
    pub fn mul(&self, x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        let cp = self.pattern.col_ptr();
        let ri = self.pattern.row_idx();
        for j in 0..self.n {
            for p in cp[j]..cp[j + 1] {
                let i = ri[p];
                let a = self.values[p];
                y[i] += a * x[j];
                if i != j {
                    y[j] += a * x[i];
                }
            }
        }
    }
}

/// Cholesky factorisation L Lᵀ of a symmetric positive definite band matrix of half-bandwidth
/// b in dense band storage, allocation-free after construction: the Reynolds matrix in an
/// ordering that runs along z within a circumferential column and from column to column, where
/// a cell couples only to cells at most b = n_z rows away (used by
/// [`crate::reynolds::ReynoldsSolver`] when a column is cut, see there).
///
/// Column c stores L[c..=c+b, c] (right-looking: each finished column updates the b columns
/// after it, contiguous multiply–adds). Rows marked as identity rows (a 1 on the diagonal and
/// no coupling: the cavitated and held cells of the Reynolds complementarity problem) stay
/// unit columns of L and are skipped by the factorisation and the solves, as are the updates by
/// zero entries, so the cost is about (free rows) · b²/2 multiply–adds instead of n · b²/2.
pub struct BandCholesky {
    n: usize,
    b: usize,
    /// Column c's entries at rows c..=c+b at c·(b+1) + (r − c): the lower triangle of A before
    /// [`BandCholesky::factorize`], L after it.
    band: Vec<f64>,
    /// Unit rows and columns (no coupling), and 1/L[c, c] (the solves multiply).
    identity: Vec<bool>,
    inv_diag: Vec<f64>,
    /// The non-identity rows in order, listed by the factorisation for the solves (which then
    /// neither test nor branch on the identity rows; capacity n, no allocation).
    free: Vec<usize>,
    factored: bool,
}

impl BandCholesky {
    /// Storage for n rows of half-bandwidth b, all zero.
    pub fn new(n: usize, b: usize) -> BandCholesky {
        BandCholesky {
            n,
            b,
            band: vec![0.0; n * (b + 1)],
            identity: vec![false; n],
            inv_diag: vec![1.0; n],
            free: Vec::with_capacity(n),
            factored: false,
        }
    }

    /// Dimension of the system.
    pub fn n(&self) -> usize {
        self.n
    }

    /// All entries zero and no identity rows: ready for a new matrix.
    pub fn clear(&mut self) {
        self.band.iter_mut().for_each(|v| *v = 0.0);
        self.identity.iter_mut().for_each(|v| *v = false);
        self.factored = false;
    }

    /// A[r, c] = v for c ≤ r ≤ c + b (the lower triangle; A[c, r] is the same entry).
    #[inline]
    pub fn set(&mut self, r: usize, c: usize, v: f64) {
        assert!(
            c <= r && r - c <= self.b && r < self.n,
            "({r}, {c}) outside the band"
        );
        self.band[c * (self.b + 1) + r - c] = v;
    }

    /// Row and column r are those of the identity (a decoupled unit row): no entry of row or
    /// column r other than the diagonal may be set.
    pub fn set_identity(&mut self, r: usize) {
        self.identity[r] = true;
    }

    /// Factorises the matrix set since [`BandCholesky::clear`] in place (no allocation).
    pub fn factorize(&mut self) -> Result<(), SolveError> {
        self.factored = false;
        self.free.clear();
        let (n, b, w) = (self.n, self.b, self.b + 1);
        for c in 0..n {
            let col = c * w;
            if self.identity[c] {
                debug_assert!(
                    self.band[col + 1..col + w].iter().all(|&v| v == 0.0),
                    "coupling of identity row {c}"
                );
                self.band[col] = 1.0;
                self.inv_diag[c] = 1.0;
                continue;
            }
            let d = self.band[col];
            if !(d > 0.0 && d.is_finite()) {
                return Err(SolveError::NotPositiveDefinite);
            }
            let l = d.sqrt();
            self.band[col] = l;
            self.inv_diag[c] = 1.0 / l;
            self.free.push(c);
            let m = b.min(n - 1 - c);
            for v in &mut self.band[col + 1..=col + m] {
                *v /= l;
            }
            // A[j.., j] −= L[j, c] L[j.., c] for the rows j = c+1..=c+m below.
            let (done, rest) = self.band.split_at_mut(col + w);
            let lc = &done[col..];
            for t in 1..=m {
                let ljc = lc[t];
                if ljc == 0.0 {
                    continue;
                }
                let jcol = (t - 1) * w;
                for (a, l) in rest[jcol..=jcol + m - t].iter_mut().zip(&lc[t..=m]) {
                    *a -= ljc * l;
                }
            }
        }
        self.factored = true;
        Ok(())
    }

    /// Solves A x = y in place (y → x) with the last factorisation (no allocation).
    pub fn solve_in_place(&self, x: &mut [f64]) {
        assert!(
            self.factored,
            "BandCholesky::solve_in_place before a successful factorize"
        );
        assert_eq!(x.len(), self.n);
        // The half-bandwidths of the usual grids (n_z) with the rows' length known to the
        // compiler (unrolled, no bounds checks inside a row); the same operations in the same
        // order as the general width, so the same result bit for bit.
        match self.b {
            8 => self.solve_rows::<8>(x),
            12 => self.solve_rows::<12>(x),
            16 => self.solve_rows::<16>(x),
            24 => self.solve_rows::<24>(x),
            32 => self.solve_rows::<32>(x),
            _ => self.solve_rows::<0>(x),
        }
    }

    /// The forward and backward substitutions, the full-width rows at the compile-time width B
    /// (= b) when B > 0; the last rows (shorter than b) and B = 0 at the run-time width.
    #[inline(always)]
    fn solve_rows<const B: usize>(&self, x: &mut [f64]) {
        let (n, b, w) = (self.n, self.b, self.b + 1);
        debug_assert!(B == 0 || B == b);
        for &c in &self.free {
            let col = c * w;
            let m = b.min(n - 1 - c);
            let xc = x[c] * self.inv_diag[c];
            x[c] = xc;
            if B > 0 && m == B {
                let l: &[f64; B] = self.band[col + 1..col + 1 + B].try_into().unwrap();
                let xr: &mut [f64; B] = (&mut x[c + 1..c + 1 + B]).try_into().unwrap();
                for j in 0..B {
                    xr[j] -= l[j] * xc;
                }
            } else {
                for (xr, l) in x[c + 1..=c + m]
                    .iter_mut()
                    .zip(&self.band[col + 1..=col + m])
                {
                    *xr -= l * xc;
                }
            }
        }
        for &c in self.free.iter().rev() {
            let col = c * w;
            let m = b.min(n - 1 - c);
            if m == 0 {
                x[c] *= self.inv_diag[c];
                continue;
            }
            // x[c + 1], solved the row before, enters last: the inner product of the rows
            // further on runs while it is being solved (the rows' chain of dependence is
            // then one multiply–add long, not the whole sum's).
            let s = if B > 1 && m == B {
                band_dot(&self.band[col + 2..col + 1 + B], &x[c + 2..c + 1 + B])
            } else {
                band_dot(&self.band[col + 2..=col + m], &x[c + 2..=c + m])
            };
            x[c] = (x[c] - s - self.band[col + 1] * x[c + 1]) * self.inv_diag[c];
        }
    }
}

/// Σ aᵢ bᵢ with four partial sums (the band's inner products; independent sums let the
/// compiler pipeline and vectorise them).
#[inline]
fn band_dot(a: &[f64], b: &[f64]) -> f64 {
    let mut s = [0.0f64; 4];
    let (a4, b4) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (a4.remainder(), b4.remainder());
    for (x, y) in a4.zip(b4) {
        for j in 0..4 {
            s[j] += x[j] * y[j];
        }
    }
    let mut t = (s[0] + s[1]) + (s[2] + s[3]);
    for (x, y) in ra.iter().zip(rb) {
        t += x * y;
    }
    t
}

/// Restarted GMRES(m) (Saad & Schultz 1986) for a matrix-free operator, right-preconditioned,
/// in storage allocated once: the Krylov solver of the coupled pressure–deformation
/// sensitivities, whose operator (a Reynolds back-substitution and an FFT deflection) needs
/// mutable scratch and so does not fit `faer`'s `LinOp` (`&self`, `Sync`).
pub struct Gmres {
    n: usize,
    m: usize,
    /// Krylov basis, m + 1 vectors of length n.
    basis: Vec<Vec<f64>>,
    /// Hessenberg matrix column by column, (m + 1) × m.
    hess: Vec<f64>,
    cs: Vec<f64>,
    sn: Vec<f64>,
    g: Vec<f64>,
    w: Vec<f64>,
    z: Vec<f64>,
    /// The probed iterate of [`Gmres::solve_probed`] and its small least-squares solution.
    xt: Vec<f64>,
    gy: Vec<f64>,
}

/// The look at the iterate of [`Gmres::solve_probed`]: true ends the solve with it.
type Probe<'a, C> = &'a mut dyn FnMut(&mut C, &[f64]) -> bool;

/// Outcome of a [`Gmres::solve`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GmresInfo {
    /// Operator applications.
    pub iterations: usize,
    /// ‖b − A x‖ / ‖b‖ at exit (as estimated by the Arnoldi recurrence).
    pub rel_residual: f64,
    /// The probe of [`Gmres::solve_probed`] accepted the iterate before `rtol` was met.
    pub probe_accepted: bool,
}

impl Gmres {
    /// Solver for systems of size `n`, restart length `m`.
    pub fn new(n: usize, m: usize) -> Gmres {
        let m = m.max(1);
        Gmres {
            n,
            m,
            basis: vec![vec![0.0; n]; m + 1],
            hess: vec![0.0; (m + 1) * m],
            cs: vec![0.0; m],
            sn: vec![0.0; m],
            g: vec![0.0; m + 1],
            w: vec![0.0; n],
            z: vec![0.0; n],
            xt: vec![0.0; n],
            gy: vec![0.0; m + 1],
        }
    }

    /// Solves A x = b to ‖b − A x‖ ≤ rtol‖b‖ or `max_iterations` operator applications, x = 0
    /// as the initial guess. `op(v, y)` sets y = A v; `precond(v)` applies M⁻¹ in place (right
    /// preconditioning: A M⁻¹ u = b, x = M⁻¹ u). No allocation.
    pub fn solve(
        &mut self,
        mut op: impl FnMut(&[f64], &mut [f64]),
        mut precond: impl FnMut(&mut [f64]),
        b: &[f64],
        x: &mut [f64],
        rtol: f64,
        max_iterations: usize,
    ) -> GmresInfo {
        self.solve_core(
            &mut (),
            |_, v, y| op(v, y),
            |_, z| precond(z),
            None,
            b,
            x,
            rtol,
            max_iterations,
        )
    }

    /// As [`Gmres::solve`] without a preconditioner, the operator applied through the caller's
    /// context `ctx`, and one look at the iterate on the way: the first time the residual is
    /// at most `probe_rtol`·‖b‖ (and above `rtol`·‖b‖), `probe(ctx, x)` sees that iterate; if
    /// it returns true, the solve ends there with it (`probe_accepted`). The look costs the
    /// small least-squares solve and n·j multiply–adds, no operator application; the
    /// iteration goes on in the same Krylov space otherwise. No allocation.
    #[allow(clippy::too_many_arguments)]
    pub fn solve_probed<C>(
        &mut self,
        ctx: &mut C,
        op: impl FnMut(&mut C, &[f64], &mut [f64]),
        mut probe: impl FnMut(&mut C, &[f64]) -> bool,
        probe_rtol: f64,
        b: &[f64],
        x: &mut [f64],
        rtol: f64,
        max_iterations: usize,
    ) -> GmresInfo {
        self.solve_core(
            ctx,
            op,
            |_, _| {},
            Some((probe_rtol, &mut probe)),
            b,
            x,
            rtol,
            max_iterations,
        )
    }

    #[allow(clippy::too_many_arguments)]
    fn solve_core<C>(
        &mut self,
        ctx: &mut C,
        mut op: impl FnMut(&mut C, &[f64], &mut [f64]),
        mut precond: impl FnMut(&mut C, &mut [f64]),
        mut probe: Option<(f64, Probe<'_, C>)>,
        b: &[f64],
        x: &mut [f64],
        rtol: f64,
        max_iterations: usize,
    ) -> GmresInfo {
        let n = self.n;
        assert!(b.len() == n && x.len() == n, "GMRES: vector lengths");
        x.iter_mut().for_each(|v| *v = 0.0);
        let b_norm = norm(b);
        if b_norm == 0.0 || !b_norm.is_finite() {
            return GmresInfo {
                iterations: 0,
                rel_residual: if b_norm == 0.0 { 0.0 } else { f64::NAN },
                probe_accepted: false,
            };
        }
        let m = self.m;
        let mut its = 0;
        // r0 = b (x = 0); after a restart r = b − A x.
        self.w.copy_from_slice(b);
        let mut beta = b_norm;
        loop {
            let inv = 1.0 / beta;
            for (v, r) in self.basis[0].iter_mut().zip(&self.w) {
                *v = r * inv;
            }
            self.g.iter_mut().for_each(|v| *v = 0.0);
            self.g[0] = beta;
            let mut j_done = 0;
            let mut res = beta;
            for j in 0..m {
                // w = A M⁻¹ v_j
                self.z.copy_from_slice(&self.basis[j]);
                precond(ctx, &mut self.z);
                op(ctx, &self.z, &mut self.w);
                its += 1;
                // Modified Gram–Schmidt.
                for i in 0..=j {
                    let hij = dot(&self.w, &self.basis[i]);
                    self.hess[j * (m + 1) + i] = hij;
                    for (w, v) in self.w.iter_mut().zip(&self.basis[i]) {
                        *w -= hij * v;
                    }
                }
                let h_next = norm(&self.w);
                self.hess[j * (m + 1) + j + 1] = h_next;
                if h_next > 0.0 {
                    let inv = 1.0 / h_next;
                    for (v, w) in self.basis[j + 1].iter_mut().zip(&self.w) {
                        *v = w * inv;
                    }
                }
                // Apply the previous rotations to the new column, then make its own.
                let col = &mut self.hess[j * (m + 1)..(j + 1) * (m + 1)];
                for i in 0..j {
                    let t = self.cs[i] * col[i] + self.sn[i] * col[i + 1];
                    col[i + 1] = -self.sn[i] * col[i] + self.cs[i] * col[i + 1];
                    col[i] = t;
                }
                let r = col[j].hypot(col[j + 1]);
                if r == 0.0 {
                    // The projected system is singular (A M⁻¹ v_j adds nothing: a singular
                    // operator). Stop with the first j columns, whose least-squares solution
                    // and residual |g_j| stand; an identity rotation here would report the
                    // residual 0 and divide by this zero pivot.
                    break;
                }
                let (c, s) = (col[j] / r, col[j + 1] / r);
                self.cs[j] = c;
                self.sn[j] = s;
                col[j] = r;
                col[j + 1] = 0.0;
                self.g[j + 1] = -s * self.g[j];
                self.g[j] *= c;
                res = self.g[j + 1].abs();
                j_done = j + 1;
                if res <= rtol * b_norm || its >= max_iterations || h_next == 0.0 {
                    break;
                }
                if let Some((probe_rtol, look)) = probe.as_mut() {
                    if res <= *probe_rtol * b_norm {
                        // The iterate x + M⁻¹ V y of the first j_done columns, y = H⁻¹ g
                        // (the recurrence's g kept for the iteration to go on; `z` is free
                        // until the next operator application).
                        self.gy[..j_done].copy_from_slice(&self.g[..j_done]);
                        back_substitute(&self.hess, m, j_done, &mut self.gy);
                        combine(&self.basis, &self.gy[..j_done], &mut self.z);
                        precond(ctx, &mut self.z);
                        for ((xt, x), z) in self.xt.iter_mut().zip(x.iter()).zip(&self.z) {
                            *xt = x + z;
                        }
                        let accepted = look(ctx, &self.xt);
                        probe = None;
                        if accepted {
                            x.copy_from_slice(&self.xt);
                            return GmresInfo {
                                iterations: its,
                                rel_residual: res / b_norm,
                                probe_accepted: true,
                            };
                        }
                    }
                }
            }
            // y = H⁻¹ g (upper triangular), x += M⁻¹ V y.
            back_substitute(&self.hess, m, j_done, &mut self.g);
            combine(&self.basis, &self.g[..j_done], &mut self.z);
            precond(ctx, &mut self.z);
            for (x, z) in x.iter_mut().zip(&self.z) {
                *x += z;
            }
            if res <= rtol * b_norm || its >= max_iterations {
                return GmresInfo {
                    iterations: its,
                    rel_residual: res / b_norm,
                    probe_accepted: false,
                };
            }
            // Restart: w = b − A x.
            op(ctx, x, &mut self.w);
            its += 1;
            for (w, b) in self.w.iter_mut().zip(b) {
                *w = b - *w;
            }
            beta = norm(&self.w);
            if beta <= rtol * b_norm || its >= max_iterations {
                return GmresInfo {
                    iterations: its,
                    rel_residual: beta / b_norm,
                    probe_accepted: false,
                };
            }
        }
    }
}

/// y = H⁻¹ g in place for the leading j × j upper triangle of the rotated Hessenberg matrix
/// `hess` (column by column, m + 1 rows).
fn back_substitute(hess: &[f64], m: usize, j: usize, g: &mut [f64]) {
    for i in (0..j).rev() {
        let mut s = g[i];
        for l in i + 1..j {
            s -= hess[l * (m + 1) + i] * g[l];
        }
        g[i] = s / hess[i * (m + 1) + i];
    }
}

/// z = Σ_l y_l v_l over the first y.len() basis vectors.
fn combine(basis: &[Vec<f64>], y: &[f64], z: &mut [f64]) {
    z.iter_mut().for_each(|v| *v = 0.0);
    for (&yl, v) in y.iter().zip(basis) {
        for (z, v) in z.iter_mut().zip(v) {
            *z += yl * v;
        }
    }
}

/// Dot product of the common length of `a` and `b`, eight accumulators so that it vectorises
/// (a single running sum is bound by the latency of its additions). Shared by the GMRES of
/// the coupling, the heat solve's BiCGSTAB and the elastic direct product.
#[inline]
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    let m = a.len().min(b.len());
    let (a, b) = (&a[..m], &b[..m]);
    let ca = a.chunks_exact(8);
    let cb = b.chunks_exact(8);
    let tail: f64 = ca
        .remainder()
        .iter()
        .zip(cb.remainder())
        .map(|(x, y)| x * y)
        .sum();
    let mut acc = [0.0f64; 8];
    for (x, y) in ca.zip(cb) {
        for q in 0..8 {
            acc[q] += x[q] * y[q];
        }
    }
    ((acc[0] + acc[4]) + (acc[1] + acc[5])) + ((acc[2] + acc[6]) + (acc[3] + acc[7])) + tail
}

#[inline]
fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dot_matches_naive_for_all_lengths() {
        for m in 0..40 {
            let a: Vec<f64> = (0..m).map(|i| (i as f64 * 0.7).sin()).collect();
            let b: Vec<f64> = (0..m + 3).map(|i| (i as f64 * 1.3).cos()).collect();
            let naive: f64 = a.iter().zip(&b).map(|(x, y)| x * y).sum();
            assert!((dot(&a, &b) - naive).abs() <= 1e-14 * (1.0 + m as f64));
        }
    }

    /// The band factorisation against the matrix it factorises: a diagonally dominant band
    /// matrix (n = 23, b = 4, zeros and non-zeros inside the band, so the fill matters) with
    /// identity rows at the start, inside and at the end, and with identity rows only inside
    /// (the first and last rows free); x is recovered from A x to 1e-13
    /// (round-off of a well-conditioned system of this size); the identity rows return their
    /// right-hand side unchanged. A zero, negative, NaN or infinite pivot is refused (the last
    /// pivot of a 2 × 2 matrix, so that nothing after it could refuse it instead).
    #[test]
    fn band_cholesky_solves_with_identity_rows_and_refuses_indefinite_matrices() {
        let (n, b) = (23, 4);
        // Identity rows at both ends and inside; then only inside, so that the first and the
        // last row (no band below it) are free.
        for ident in [&[0usize, 9, 22][..], &[9, 10]] {
            let a = band_test_matrix(n, b, ident);
            let mut bc = BandCholesky::new(n, b);
            assert_eq!(bc.n(), n);
            for round in 0..2 {
                // The second round re-uses the storage of the first (clear, then set anew).
                bc.clear();
                set_band(&mut bc, &a, b, ident);
                bc.factorize().unwrap();
                let x: Vec<f64> = (0..n)
                    .map(|i| (i as f64 * 0.7 + round as f64).cos())
                    .collect();
                let mut y: Vec<f64> = (0..n)
                    .map(|r| (0..n).map(|c| a[r][c] * x[c]).sum())
                    .collect();
                let y0 = y.clone();
                bc.solve_in_place(&mut y);
                for i in 0..n {
                    assert!((y[i] - x[i]).abs() < 1e-13, "row {i}: {} vs {}", y[i], x[i]);
                }
                for &r in ident {
                    assert_eq!(y[r], y0[r], "identity row {r}");
                }
            }
        }
        // A 2 × 2 matrix, so that the bad pivot is the last one: refused there, not by the
        // NaN that accepting it would spread to later rows.
        let mut bc = BandCholesky::new(2, 1);
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            bc.clear();
            bc.set(0, 0, 4.0);
            bc.set(1, 0, 1.0);
            // Pivot of row 1: (bad + 1/4) − 1/4 = bad exactly (0, −1, NaN, ∞).
            bc.set(1, 1, bad + 0.25);
            assert_eq!(
                bc.factorize(),
                Err(SolveError::NotPositiveDefinite),
                "{bad}"
            );
        }
    }

    /// A symmetric, diagonally dominant n × n matrix of half-bandwidth b (dense, for the
    /// reference products) whose rows and columns `ident` are those of the identity.
    fn band_test_matrix(n: usize, b: usize, ident: &[usize]) -> Vec<Vec<f64>> {
        let mut a = vec![vec![0.0; n]; n];
        for r in 0..n {
            for c in r.saturating_sub(b)..r {
                if !ident.contains(&r) && !ident.contains(&c) {
                    let v = ((r * 7 + c * 3) % 5) as f64 * 0.1 - 0.2;
                    a[r][c] = v;
                    a[c][r] = v;
                }
            }
        }
        for r in 0..n {
            a[r][r] = if ident.contains(&r) {
                1.0
            } else {
                1.0 + a[r].iter().map(|v| v.abs()).sum::<f64>()
            };
        }
        a
    }

    /// The lower band of `a` into `bc`, the rows `ident` as identity rows.
    fn set_band(bc: &mut BandCholesky, a: &[Vec<f64>], b: usize, ident: &[usize]) {
        for r in 0..a.len() {
            if ident.contains(&r) {
                bc.set_identity(r);
                continue;
            }
            for c in r.saturating_sub(b)..=r {
                bc.set(r, c, a[r][c]);
            }
        }
    }

    /// The band solve at the widths compiled for a fixed row length (8, 12, 16, 24, 32) gives
    /// the general width's result bit for bit, and solves the system (a band matrix with
    /// identity rows, as the Reynolds matrix's cavitated cells, and rows at the end shorter
    /// than the band); 10 takes the general width.
    #[test]
    fn band_solve_at_the_compiled_widths_is_the_general_one() {
        for b in [8, 10, 12, 16, 24, 32] {
            let n = 5 * b + 3;
            let ident: Vec<usize> = (0..n).filter(|r| r % 7 == 3).collect();
            let a = band_test_matrix(n, b, &ident);
            let mut bc = BandCholesky::new(n, b);
            set_band(&mut bc, &a, b, &ident);
            bc.factorize().unwrap();
            let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).cos()).collect();
            let y: Vec<f64> = (0..n)
                .map(|r| (0..n).map(|c| a[r][c] * x[c]).sum())
                .collect();
            let (mut fixed, mut general) = (y.clone(), y);
            bc.solve_in_place(&mut fixed);
            bc.solve_rows::<0>(&mut general);
            for i in 0..n {
                assert_eq!(fixed[i].to_bits(), general[i].to_bits(), "b {b}, row {i}");
                assert!((fixed[i] - x[i]).abs() < 1e-12, "b {b}, row {i}");
            }
        }
    }

    #[test]
    fn tridiagonal_solve_matches_product() {
        let n = 50;
        let cols: Vec<Vec<usize>> = (0..n)
            .map(|j| if j == 0 { vec![0] } else { vec![j - 1, j] })
            .collect();
        let mut s = SpdSolver::new(n, &cols).unwrap();
        for j in 0..n {
            let d = s.position(j, j).unwrap();
            s.values[d] = 2.5;
            if j > 0 {
                let o = s.position(j - 1, j).unwrap();
                s.values[o] = -1.0;
            }
        }
        s.factorize().unwrap();
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.3).sin()).collect();
        let mut b = vec![0.0; n];
        s.mul(&x, &mut b);
        s.solve_in_place(&mut b);
        for i in 0..n {
            assert!((b[i] - x[i]).abs() < 1e-12 * n as f64);
        }
    }

    /// y = A v for the convection–diffusion-like nonsymmetric tridiagonal test matrix.
    fn tridiagonal(v: &[f64], y: &mut [f64]) {
        let n = v.len();
        for i in 0..n {
            let l = if i > 0 { v[i - 1] } else { 0.0 };
            let r = if i + 1 < n { v[i + 1] } else { 0.0 };
            y[i] = 3.0 * v[i] - 1.5 * l - 0.5 * r;
        }
    }

    /// b = A x for x_i = cos(0.7 i), n = 40.
    fn tridiagonal_rhs() -> Vec<f64> {
        let x_true: Vec<f64> = (0..40).map(|i| (i as f64 * 0.7).cos()).collect();
        let mut b = vec![0.0; 40];
        tridiagonal(&x_true, &mut b);
        b
    }

    #[test]
    fn gmres_solves_a_nonsymmetric_system_across_restarts() {
        // Restart 5 < n forces restarts.
        let n = 40;
        let apply = tridiagonal;
        let x_true: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).cos()).collect();
        let b = tridiagonal_rhs();
        let mut g = Gmres::new(n, 5);
        let mut x = vec![0.0; n];
        let info = g.solve(
            apply,
            |v| v.iter_mut().for_each(|e| *e /= 3.0),
            &b,
            &mut x,
            1e-12,
            1000,
        );
        assert!(info.rel_residual <= 1e-12, "{info:?}");
        for i in 0..n {
            assert!(
                (x[i] - x_true[i]).abs() < 1e-10,
                "{i}: {} vs {}",
                x[i],
                x_true[i]
            );
        }
        // `iterations` counts the operator applications (the restarts' residuals included),
        // and `max_iterations` caps them.
        let calls = std::cell::Cell::new(0);
        let counted = |v: &[f64], y: &mut [f64]| {
            calls.set(calls.get() + 1);
            apply(v, y)
        };
        let info = g.solve(counted, |_| {}, &b, &mut x, 1e-12, 1000);
        assert_eq!(info.iterations, calls.get());
        assert!(info.iterations > 5, "{info:?}");
        // The tolerance is relative: b scaled by 1e6 takes the same iterations, x scaled.
        let mut x1 = vec![0.0; n];
        let i1 = g.solve(apply, |_| {}, &b, &mut x1, 1e-8, 1000);
        let b6: Vec<f64> = b.iter().map(|v| v * 1e6).collect();
        let mut x6 = vec![0.0; n];
        let i6 = g.solve(apply, |_| {}, &b6, &mut x6, 1e-8, 1000);
        assert_eq!(i1.iterations, i6.iterations, "{i1:?} {i6:?}");
        assert!((x6[3] / x1[3] - 1e6).abs() < 1e-3, "{} {}", x6[3], x1[3]);
        // … and by 1e-6 (a cycle that ends unconverged must restart, whatever ‖b‖).
        let bm: Vec<f64> = b.iter().map(|v| v * 1e-6).collect();
        let im = g.solve(apply, |_| {}, &bm, &mut x6, 1e-8, 1000);
        assert_eq!(i1.iterations, im.iterations, "{i1:?} {im:?}");
        assert!(im.rel_residual <= 1e-8 && i1.iterations > 5, "{im:?}");
        // A loose tolerance ends the cycle as soon as it is met, before the restart length.
        let loose = g.solve(counted, |_| {}, &b, &mut x, 0.3, 1000);
        assert!(
            loose.rel_residual <= 0.3 && loose.iterations < 5,
            "{loose:?}"
        );
        calls.set(0);
        let info = g.solve(counted, |_| {}, &b, &mut x, 1e-12, 3);
        assert_eq!((info.iterations, calls.get()), (3, 3));
        assert!(info.rel_residual > 1e-6, "{info:?}");
        // Unrestarted, n steps are exact (to round-off) for an n × n system.
        let mut g = Gmres::new(n, n);
        let info = g.solve(apply, |_| {}, &b, &mut x, 1e-14, n);
        assert!(
            info.iterations <= n && info.rel_residual < 1e-12,
            "{info:?}"
        );
    }

    /// `solve_probed`: the probe sees the iterate once, when the residual first reaches its
    /// level; accepting ends the solve there with that iterate, refusing leaves the solve as
    /// without a probe (the same iterations and, bit for bit, the same solution).
    #[test]
    fn gmres_probe_sees_the_iterate_once_and_may_end_the_solve() {
        let n = 40;
        let apply = |_: &mut (), v: &[f64], y: &mut [f64]| tridiagonal(v, y);
        let b = tridiagonal_rhs();
        let b_norm = norm(&b);
        let mut g = Gmres::new(n, 8);
        let mut plain = vec![0.0; n];
        let reference = g.solve(
            |v, y| apply(&mut (), v, y),
            |_| {},
            &b,
            &mut plain,
            1e-10,
            1000,
        );
        // Refused: one look, at a residual ≤ 0.1 ‖b‖, and then the plain solve.
        let mut looks = Vec::new();
        let mut x = vec![0.0; n];
        let info = g.solve_probed(
            &mut (),
            apply,
            |_, xt| {
                let mut r = vec![0.0; n];
                apply(&mut (), xt, &mut r);
                let res: f64 = r
                    .iter()
                    .zip(&b)
                    .map(|(a, b)| (a - b) * (a - b))
                    .sum::<f64>();
                looks.push(res.sqrt() / b_norm);
                false
            },
            0.1,
            &b,
            &mut x,
            1e-10,
            1000,
        );
        assert_eq!(looks.len(), 1, "{looks:?}");
        assert!(
            looks[0] <= 0.1 * (1.0 + 1e-9) && looks[0] > 1e-10,
            "{looks:?}"
        );
        assert_eq!(info, reference);
        // The look comes at the first iteration whose relative residual is ≤ 0.1: after as
        // many operator applications as a plain solve to 0.1 takes, whatever the scale of b.
        let mut x01 = vec![0.0; n];
        let to_01 = g.solve(|v, y| apply(&mut (), v, y), |_| {}, &b, &mut x01, 0.1, 1000);
        for scale in [1.0, 1e6, 1e-6] {
            let bs: Vec<f64> = b.iter().map(|v| v * scale).collect();
            let mut at = None;
            let mut count = 0usize;
            let mut xs = vec![0.0; n];
            g.solve_probed(
                &mut count,
                |c, v, y| {
                    *c += 1;
                    apply(&mut (), v, y)
                },
                |c, _| {
                    at = Some(*c);
                    false
                },
                0.1,
                &bs,
                &mut xs,
                1e-10,
                1000,
            );
            assert_eq!(at, Some(to_01.iterations), "b × {scale}");
        }
        assert!(!info.probe_accepted);
        assert_eq!(x, plain);
        // Accepted: the solve ends with the iterate seen, before the tolerance.
        let mut seen = vec![0.0; n];
        let info = g.solve_probed(
            &mut (),
            apply,
            |_, xt| {
                seen.copy_from_slice(xt);
                true
            },
            0.1,
            &b,
            &mut x,
            1e-10,
            1000,
        );
        assert!(
            info.probe_accepted && info.iterations < reference.iterations,
            "{info:?}"
        );
        assert!(
            info.rel_residual <= 0.1 && info.rel_residual > 1e-10,
            "{info:?}"
        );
        assert_eq!(x, seen);
        // A probe level below the tolerance never looks.
        let info = g.solve_probed(
            &mut (),
            apply,
            |_, _| panic!("looked"),
            1e-12,
            &b,
            &mut x,
            1e-10,
            1000,
        );
        assert_eq!(info, reference);
    }

    #[test]
    fn indefinite_matrix_is_reported() {
        let cols = vec![vec![0], vec![0, 1]];
        let mut s = SpdSolver::new(2, &cols).unwrap();
        s.values.copy_from_slice(&[1.0, 2.0, 1.0]);
        let e = s.factorize().unwrap_err();
        assert_eq!(e, SolveError::NotPositiveDefinite);
        // The message that reaches the model's error (and the FMU log).
        assert_eq!(e.to_string(), "matrix is not positive definite");
        assert_eq!(
            SolveError::Symbolic("out of memory".into()).to_string(),
            "sparse Cholesky analysis failed: out of memory"
        );
    }

    /// A singular operator (A = 0) is no convergence: x stays finite (zero), the residual is
    /// reported as 1 (nothing of b is matched) after `max_iterations` applications.
    #[test]
    fn gmres_reports_a_singular_operator_as_not_converged() {
        let mut g = Gmres::new(3, 2);
        let mut x = vec![0.0; 3];
        // Each cycle: one application that adds nothing, then the restart's residual; the cap
        // of 6 falls on a restart, which must end the solve there.
        let info = g.solve(
            |_, y| y.fill(0.0),
            |_| {},
            &[1.0, 2.0, 2.0],
            &mut x,
            1e-10,
            6,
        );
        assert!(x.iter().all(|v| *v == 0.0), "{x:?}");
        assert_eq!(info.rel_residual, 1.0, "{info:?}");
        assert_eq!(info.iterations, 6, "{info:?}");
    }

    /// A zero right-hand side is solved by x = 0 without an operator application (residual 0);
    /// a non-finite one is refused the same way, with a NaN residual for the caller to see,
    /// x left at zero and the operator never called.
    #[test]
    fn gmres_answers_a_zero_or_non_finite_right_hand_side_without_iterating() {
        let n = 4;
        let mut g = Gmres::new(n, 3);
        let mut x = vec![1.0; n];
        let mut calls = 0;
        let info = g.solve(
            |v, y| {
                calls += 1;
                y.copy_from_slice(v)
            },
            |_| {},
            &[0.0; 4],
            &mut x,
            1e-10,
            10,
        );
        assert_eq!((info.iterations, info.rel_residual), (0, 0.0));
        assert_eq!(x, vec![0.0; n]);
        let mut x = vec![1.0; n];
        let info = g.solve(
            |v, y| {
                calls += 1;
                y.copy_from_slice(v)
            },
            |_| {},
            &[1.0, f64::NAN, 0.0, 2.0],
            &mut x,
            1e-10,
            10,
        );
        assert_eq!(info.iterations, 0);
        assert!(info.rel_residual.is_nan(), "{info:?}");
        assert_eq!(x, vec![0.0; n]);
        assert_eq!(calls, 0);
    }
}
