//! ILU(0)-preconditioned BiCGSTAB on a fixed compressed-row pattern, allocation-free.
//!
//! Why not only a direct LU: the thermal matrix is a 3D operator (n_θ·n_z columns of
//! n_r_shell + n_film cells, periodic in θ, plus the journal-surface rings). faer's sparse LU
//! (COLAMD ordering, supernodal) needed about 370 ms per factorisation at the default 72×16 grid
//! (AMD on A + Aᵀ with the simplicial LU: 880 ms; AMD's own estimate 3.6e8 multiply–adds), while
//! the matrix is an M-matrix (positive diagonal, non-positive off-diagonals, row diagonally
//! dominant), for which ILU(0) exists, is stable, and makes BiCGSTAB converge in a few
//! iterations at the mechanical time steps of the coupled model (capacity-dominated diagonal)
//! and in tens of iterations even at the steady limit dt → ∞.
//!
//! At long steps (tens of ms and more: the heat-up after a start-up) ILU(0) alone is slow:
//! the error that survives it is smooth over many cells, and the iteration count grows with the
//! step (measured at the default grid, 144 × 24, in the thermal model's storage order, before
//! it was solved in its radial-line order, [`Krylov::with_order`]: 10 iterations to 1e-9 at a
//! 0.4 ms step, 22 at 40 ms, 57 at 0.36 s). A two-level preconditioner removes that part: a coarse correction by
//! aggregation (each unknown belongs to one aggregate, a block of neighbouring cells; the
//! coarse matrix is A_c = Rᵀ A R with R the aggregates' indicator vectors, solved by a dense
//! LU) followed by ILU(0) on the residual it leaves (multiplicative: M⁻¹r = e + ILU⁻¹(r − A e),
//! e = R A_c⁻¹ Rᵀ r). It costs one more matrix–vector product per application, so only a
//! solve the caller marks as a long step uses it from the first iteration (the heat model:
//! steps of at least `TWO_LEVEL_STEP`); any other starts with ILU(0) alone and switches to the
//! two-level form (restarting BiCGSTAB from its iterate) only if it has not converged within
//! [`TWO_LEVEL_AFTER`] iterations: the short steps of a start-up, which converge before that,
//! are solved exactly as without it.
//!
//! The thermal model falls back to the direct LU if this solve does not converge.
#![forbid(unsafe_code)]
// index-heavy sparse kernels: explicit index loops read clearer than zipped iterators
#![allow(clippy::needless_range_loop)]

use crate::linsolve::dot;

/// Iterations of ILU(0) alone after which a solve switches to the two-level preconditioner.
/// Above the 9–12 iterations the default grid's start-up steps needed in the storage order
/// (3–6 in the radial-line order; so those are unchanged);
/// by 12 iterations ILU(0) alone has reduced the residual of a long step by about 1e-2, and
/// the two-level form (about 1.5 times the work per iteration) converges in some 15 more.
pub const TWO_LEVEL_AFTER: usize = 12;

/// The coarse level: aggregates, A_c and its LU, work vectors.
///
/// A_c's LU is Gaussian elimination without pivoting, written out here: A is an M-matrix with
/// non-negative row sums and a capacity on the diagonal of every aggregate, so A_c = Rᵀ A R is
/// one too (off-diagonals ≤ 0, each row sum the sum of its aggregate's row sums of A) and
/// strictly row diagonally dominant, for which elimination without pivoting is stable (its
/// Schur complements stay so). faer's dense LU would do it with pivoting, but its blocked
/// update allocates a thread-local packing buffer on first use, which a heat step must not
/// do (no allocation once initialised).
struct Coarse {
    /// Aggregate of each unknown.
    agg: Vec<usize>,
    nc: usize,
    /// A_c row-major, then its LU factors in place (L unit lower, U upper).
    lu: Vec<f64>,
    /// Coarse right side / solution.
    rc: Vec<f64>,
    /// The coarse correction prolonged (n) and A times it (n).
    e: Vec<f64>,
    w: Vec<f64>,
    /// A_c is factorised for the current values.
    ready: bool,
}

impl Coarse {
    fn new(agg: Vec<usize>) -> Result<Coarse, String> {
        let nc = agg.iter().max().map_or(0, |m| m + 1);
        let mut size = vec![0usize; nc];
        for &g in &agg {
            size[g] += 1;
        }
        if let Some(g) = size.iter().position(|&s| s == 0) {
            return Err(format!(
                "two-level preconditioner: aggregate {g} has no unknowns"
            ));
        }
        let n = agg.len();
        Ok(Coarse {
            agg,
            nc,
            lu: vec![0.0; nc * nc],
            rc: vec![0.0; nc],
            e: vec![0.0; n],
            w: vec![0.0; n],
            ready: false,
        })
    }

    /// A_c = Rᵀ A R for the values `a` of the pattern (rp, ci), factorised.
    fn factorize(&mut self, a: &[f64], rp: &[usize], ci: &[usize]) -> Result<(), String> {
        let nc = self.nc;
        let m = &mut self.lu;
        m.fill(0.0);
        for i in 0..self.agg.len() {
            let row = self.agg[i] * nc;
            for q in rp[i]..rp[i + 1] {
                m[row + self.agg[ci[q]]] += a[q];
            }
        }
        for k in 0..nc {
            let d = m[k * nc + k];
            if !(d.is_finite() && d > 0.0) {
                return Err(format!("two-level preconditioner: coarse pivot {d} at {k}"));
            }
            for i in k + 1..nc {
                let l = m[i * nc + k] / d;
                if l == 0.0 {
                    continue;
                }
                m[i * nc + k] = l;
                let (upper, lower) = m.split_at_mut(i * nc);
                let uk = &upper[k * nc + k + 1..k * nc + nc];
                for (x, u) in lower[k + 1..nc].iter_mut().zip(uk) {
                    *x -= l * u;
                }
            }
        }
        self.ready = true;
        Ok(())
    }

    /// e = R A_c⁻¹ Rᵀ r into `self.e`.
    fn correction(&mut self, r: &[f64]) {
        let (nc, m, y) = (self.nc, &self.lu, &mut self.rc);
        y.fill(0.0);
        for (i, &ri) in r.iter().enumerate() {
            y[self.agg[i]] += ri;
        }
        for i in 0..nc {
            let s: f64 = (0..i).map(|j| m[i * nc + j] * y[j]).sum();
            y[i] -= s;
        }
        for i in (0..nc).rev() {
            let s: f64 = (i + 1..nc).map(|j| m[i * nc + j] * y[j]).sum();
            y[i] = (y[i] - s) / m[i * nc + i];
        }
        for (e, &g) in self.e.iter_mut().zip(&self.agg) {
            *e = y[g];
        }
    }
}

/// ILU(0) factor + BiCGSTAB work vectors for one pattern (rows sorted, diagonal present), and
/// optionally the coarse level of the two-level preconditioner.
pub struct Krylov {
    n: usize,
    row_ptr: Vec<usize>,
    col_idx: Vec<usize>,
    diag: Vec<usize>,
    ilu: Vec<f64>,
    /// 1/U_ii: the backward pass multiplies (a division's latency is on its chain of rows).
    inv_diag: Vec<f64>,
    marker: Vec<usize>,
    r: Vec<f64>,
    r0: Vec<f64>,
    p: Vec<f64>,
    v: Vec<f64>,
    s: Vec<f64>,
    t: Vec<f64>,
    y: Vec<f64>,
    z: Vec<f64>,
    coarse: Option<Coarse>,
    /// The order the unknowns are factorised and iterated in, when it is not the caller's.
    reorder: Option<Reorder>,
    /// Switch to the two-level preconditioner after [`TWO_LEVEL_AFTER`] iterations (when
    /// aggregates are set); off: ILU(0) alone throughout.
    pub two_level: bool,
    /// Iterations of the last solve (both levels).
    pub iterations: usize,
    /// Of them, with the two-level preconditioner.
    pub two_level_iterations: usize,
    /// Relative residual ‖b − Ax‖/‖b‖ of the last solve.
    pub residual: f64,
}

/// A symmetric permutation P A Pᵀ of the caller's system: the order its unknowns are
/// factorised and iterated in, the permuted values and the permuted right side and iterate.
struct Reorder {
    /// order[new] = the caller's index of unknown `new`.
    order: Vec<usize>,
    /// map[q] = the position in the permuted pattern of the caller's entry q.
    map: Vec<usize>,
    a: Vec<f64>,
    b: Vec<f64>,
    x: Vec<f64>,
}

impl Krylov {
    /// As [`Krylov::new`], the unknowns factorised and iterated in the order `order` (order[j]:
    /// the caller's index of the j-th unknown; a permutation), the caller's vectors and values
    /// kept in its own order. ILU(0) drops the fill of eliminating an unknown from the rows
    /// numbered after it, so its quality depends on the order; one that numbers strongly
    /// coupled unknowns consecutively (the cells of a line across thin layers) keeps that
    /// line's elimination exact.
    pub fn with_order(
        row_ptr: &[usize],
        col_idx: &[usize],
        order: &[usize],
    ) -> Result<Krylov, String> {
        let n = row_ptr.len() - 1;
        let mut new_of = vec![usize::MAX; n];
        if order.len() != n {
            return Err(format!("ordering of {} unknowns for {n}", order.len()));
        }
        for (j, &i) in order.iter().enumerate() {
            if i >= n || new_of[i] != usize::MAX {
                return Err(format!("ordering: unknown {i} out of range or repeated"));
            }
            new_of[i] = j;
        }
        // Row j of P A Pᵀ is row order[j] of A, its columns renumbered and sorted.
        let mut rp = Vec::with_capacity(n + 1);
        let mut ci = Vec::with_capacity(col_idx.len());
        let mut map = vec![0; col_idx.len()];
        let mut row: Vec<(usize, usize)> = Vec::new();
        rp.push(0);
        for &i in order {
            row.clear();
            row.extend((row_ptr[i]..row_ptr[i + 1]).map(|q| (new_of[col_idx[q]], q)));
            row.sort_unstable();
            for &(c, q) in &row {
                map[q] = ci.len();
                ci.push(c);
            }
            rp.push(ci.len());
        }
        let mut k = Krylov::new(&rp, &ci)?;
        k.reorder = Some(Reorder {
            order: order.to_vec(),
            map,
            a: vec![0.0; col_idx.len()],
            b: vec![0.0; n],
            x: vec![0.0; n],
        });
        Ok(k)
    }

    /// For the compressed-row pattern (row_ptr, col_idx), columns sorted within each row.
    pub fn new(row_ptr: &[usize], col_idx: &[usize]) -> Result<Krylov, String> {
        let n = row_ptr.len() - 1;
        let mut diag = vec![0; n];
        for (i, d) in diag.iter_mut().enumerate() {
            let row = &col_idx[row_ptr[i]..row_ptr[i + 1]];
            *d = row_ptr[i]
                + row
                    .binary_search(&i)
                    .map_err(|_| format!("ILU(0): row {i} has no diagonal"))?;
        }
        let z = || vec![0.0; n];
        Ok(Krylov {
            n,
            row_ptr: row_ptr.to_vec(),
            col_idx: col_idx.to_vec(),
            diag,
            ilu: vec![0.0; col_idx.len()],
            inv_diag: z(),
            marker: vec![usize::MAX; n],
            r: z(),
            r0: z(),
            p: z(),
            v: z(),
            s: z(),
            t: z(),
            y: z(),
            z: z(),
            coarse: None,
            reorder: None,
            two_level: true,
            iterations: 0,
            two_level_iterations: 0,
            residual: 0.0,
        })
    }

    /// The aggregates of the two-level preconditioner: `agg[i]` for each unknown, numbered
    /// 0.. with none empty.
    pub fn set_aggregates(&mut self, agg: Vec<usize>) -> Result<(), String> {
        if agg.len() != self.n {
            return Err(format!(
                "two-level preconditioner: {} aggregate indices for {} unknowns",
                agg.len(),
                self.n
            ));
        }
        let agg = match &self.reorder {
            Some(r) => r.order.iter().map(|&i| agg[i]).collect(),
            None => agg,
        };
        self.coarse = Some(Coarse::new(agg)?);
        Ok(())
    }

    /// ILU(0) of the matrix with values `a` (row-major, the pattern's order).
    pub fn factorize(&mut self, a: &[f64]) -> Result<(), String> {
        if let Some(c) = self.coarse.as_mut() {
            c.ready = false;
        }
        match self.reorder.as_mut() {
            Some(r) => {
                for (&q, &v) in r.map.iter().zip(a) {
                    r.a[q] = v;
                }
                self.ilu.copy_from_slice(&r.a);
            }
            None => self.ilu.copy_from_slice(a),
        }
        let (rp, ci) = (&self.row_ptr, &self.col_idx);
        for i in 0..self.n {
            let (lo, hi) = (rp[i], rp[i + 1]);
            for q in lo..hi {
                self.marker[ci[q]] = q;
            }
            for q in lo..self.diag[i] {
                let k = ci[q];
                let lik = self.ilu[q] / self.ilu[self.diag[k]];
                self.ilu[q] = lik;
                for qk in self.diag[k] + 1..rp[k + 1] {
                    // Row i's own entries only (the fill outside the pattern is dropped).
                    let pos = self.marker[ci[qk]];
                    if pos != usize::MAX {
                        self.ilu[pos] -= lik * self.ilu[qk];
                    }
                }
            }
            // The markers are cleared before any return, so that they only ever hold row i's.
            for q in lo..hi {
                self.marker[ci[q]] = usize::MAX;
            }
            let d = self.ilu[self.diag[i]];
            if !(d.is_finite() && d != 0.0) {
                // The row as the caller numbers it.
                let row = self.reorder.as_ref().map_or(i, |r| r.order[i]);
                return Err(format!("ILU(0): pivot {d} at row {row}"));
            }
            self.inv_diag[i] = 1.0 / d;
        }
        Ok(())
    }

    /// x ← (LU)⁻¹ x in place. Each row's unknown waits for the row solved just before it (the
    /// neighbour next in the numbering), so that one enters each row's sum last: the forward
    /// pass's columns ascend to it, the backward pass runs its columns from the far end down
    /// to it; and the backward pass multiplies by 1/U_ii.
    fn precondition(
        ilu: &[f64],
        inv_diag: &[f64],
        rp: &[usize],
        ci: &[usize],
        diag: &[usize],
        x: &mut [f64],
    ) {
        let n = x.len();
        for i in 0..n {
            let mut s = x[i];
            for q in rp[i]..diag[i] {
                s -= ilu[q] * x[ci[q]];
            }
            x[i] = s;
        }
        for i in (0..n).rev() {
            let mut s = x[i];
            for q in (diag[i] + 1..rp[i + 1]).rev() {
                s -= ilu[q] * x[ci[q]];
            }
            x[i] = s * inv_diag[i];
        }
    }

    fn matvec(a: &[f64], rp: &[usize], ci: &[usize], x: &[f64], y: &mut [f64]) {
        for (i, yi) in y.iter_mut().enumerate() {
            *yi = (rp[i]..rp[i + 1]).map(|q| a[q] * x[ci[q]]).sum();
        }
    }

    /// M⁻¹ x in place: ILU(0), or with `coarse` the two-level form e + ILU⁻¹(x − A e).
    #[allow(clippy::too_many_arguments)]
    fn apply(
        ilu: &[f64],
        inv_diag: &[f64],
        rp: &[usize],
        ci: &[usize],
        diag: &[usize],
        a: &[f64],
        coarse: Option<&mut Coarse>,
        x: &mut [f64],
    ) {
        match coarse {
            None => Self::precondition(ilu, inv_diag, rp, ci, diag, x),
            Some(c) => {
                c.correction(x);
                Self::matvec(a, rp, ci, &c.e, &mut c.w);
                for (x, w) in x.iter_mut().zip(&c.w) {
                    *x -= w;
                }
                Self::precondition(ilu, inv_diag, rp, ci, diag, x);
                for (x, e) in x.iter_mut().zip(&c.e) {
                    *x += e;
                }
            }
        }
    }

    /// Solves A x = b (x: initial guess on entry, solution on exit) to ‖b − Ax‖ ≤ tol·‖b‖,
    /// A the matrix of the last [`Krylov::factorize`] (its values `a`, in the caller's order).
    /// Returns Err with the iteration count and the residual reached if it does not converge.
    pub fn solve(
        &mut self,
        a: &[f64],
        b: &[f64],
        x: &mut [f64],
        tol: f64,
        max_iter: usize,
        long_step: bool,
    ) -> Result<(), String> {
        let Some(mut r) = self.reorder.take() else {
            return self.solve_in_order(a, b, x, tol, max_iter, long_step);
        };
        for (j, &i) in r.order.iter().enumerate() {
            r.b[j] = b[i];
            r.x[j] = x[i];
        }
        let out = self.solve_in_order(&r.a, &r.b, &mut r.x, tol, max_iter, long_step);
        for (j, &i) in r.order.iter().enumerate() {
            x[i] = r.x[j];
        }
        self.reorder = Some(r);
        out
    }

    /// [`Krylov::solve`] in the factorisation's own order.
    fn solve_in_order(
        &mut self,
        a: &[f64],
        b: &[f64],
        x: &mut [f64],
        tol: f64,
        max_iter: usize,
        long_step: bool,
    ) -> Result<(), String> {
        let bn = dot(b, b).sqrt();
        self.iterations = 0;
        self.two_level_iterations = 0;
        if bn == 0.0 {
            x.iter_mut().for_each(|v| *v = 0.0);
            self.residual = 0.0;
            return Ok(());
        }
        let two_level = self.two_level && self.coarse.is_some();
        let first = match (two_level, long_step) {
            (false, _) => max_iter,
            (true, false) => max_iter.min(TWO_LEVEL_AFTER),
            (true, true) => 0,
        };
        let mut rn = if first > 0 {
            self.bicgstab(a, b, x, tol * bn, first, false)
        } else {
            f64::INFINITY
        };
        if rn > tol * bn && two_level && self.iterations < max_iter {
            let (rp, ci) = (&self.row_ptr[..], &self.col_idx[..]);
            let c = self.coarse.as_mut().expect("two-level: aggregates set");
            if !c.ready {
                c.factorize(a, rp, ci)?;
            }
            let before = self.iterations;
            rn = self.bicgstab(a, b, x, tol * bn, max_iter - before, true);
            self.two_level_iterations = self.iterations - before;
        }
        self.residual = rn / bn;
        if rn <= tol * bn {
            return Ok(());
        }
        Err(format!(
            "BiCGSTAB/ILU(0) did not converge: relative residual {:.3e} after {} iterations \
             (tolerance {tol:e})",
            rn / bn,
            self.iterations
        ))
    }

    /// Right-preconditioned BiCGSTAB from `x` until ‖r‖ ≤ `atol` or `max_iter` more
    /// iterations (added to `self.iterations`) or a breakdown; returns ‖r‖ (of the recursion).
    fn bicgstab(
        &mut self,
        a: &[f64],
        b: &[f64],
        x: &mut [f64],
        atol: f64,
        max_iter: usize,
        two_level: bool,
    ) -> f64 {
        let (rp, ci) = (&self.row_ptr[..], &self.col_idx[..]);
        Self::matvec(a, rp, ci, x, &mut self.r);
        for (r, bi) in self.r.iter_mut().zip(b) {
            *r = bi - *r;
        }
        self.r0.copy_from_slice(&self.r);
        self.p.iter_mut().for_each(|v| *v = 0.0);
        self.v.iter_mut().for_each(|v| *v = 0.0);
        let (mut rho, mut alpha, mut omega) = (1.0f64, 1.0f64, 1.0f64);
        let mut rn = dot(&self.r, &self.r).sqrt();
        let mut it = 0;
        while it < max_iter {
            if rn <= atol {
                break;
            }
            it += 1;
            self.iterations += 1;
            let rho_new = dot(&self.r0, &self.r);
            if rho_new == 0.0 || omega == 0.0 {
                break;
            }
            let beta = (rho_new / rho) * (alpha / omega);
            rho = rho_new;
            for i in 0..self.n {
                self.p[i] = self.r[i] + beta * (self.p[i] - omega * self.v[i]);
            }
            self.y.copy_from_slice(&self.p);
            let c = if two_level {
                self.coarse.as_mut()
            } else {
                None
            };
            Self::apply(
                &self.ilu,
                &self.inv_diag,
                rp,
                ci,
                &self.diag,
                a,
                c,
                &mut self.y,
            );
            Self::matvec(a, rp, ci, &self.y, &mut self.v);
            let r0v = dot(&self.r0, &self.v);
            if r0v == 0.0 {
                break;
            }
            alpha = rho / r0v;
            for i in 0..self.n {
                self.s[i] = self.r[i] - alpha * self.v[i];
            }
            let sn = dot(&self.s, &self.s).sqrt();
            if sn <= atol {
                for i in 0..self.n {
                    x[i] += alpha * self.y[i];
                }
                self.r.copy_from_slice(&self.s);
                rn = sn;
                continue;
            }
            self.z.copy_from_slice(&self.s);
            let c = if two_level {
                self.coarse.as_mut()
            } else {
                None
            };
            Self::apply(
                &self.ilu,
                &self.inv_diag,
                rp,
                ci,
                &self.diag,
                a,
                c,
                &mut self.z,
            );
            Self::matvec(a, rp, ci, &self.z, &mut self.t);
            let tt = dot(&self.t, &self.t);
            omega = if tt > 0.0 {
                dot(&self.t, &self.s) / tt
            } else {
                0.0
            };
            for i in 0..self.n {
                x[i] += alpha * self.y[i] + omega * self.z[i];
                self.r[i] = self.s[i] - omega * self.t[i];
            }
            rn = dot(&self.r, &self.r).sqrt();
        }
        rn
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 2-D diffusion on an n × n grid with a small capacity c on the diagonal (a long heat
    /// step), 5-point stencil, as CSR with sorted columns; aggregates of 4 × 4 cells.
    fn diffusion(n: usize, c: f64) -> (Vec<usize>, Vec<usize>, Vec<f64>, Vec<usize>) {
        let (mut rp, mut ci, mut a) = (vec![0], Vec::new(), Vec::new());
        for j in 0..n {
            for i in 0..n {
                let mut row = vec![(i + n * j, 4.0 + c)];
                if i > 0 {
                    row.push((i - 1 + n * j, -1.0));
                }
                if i + 1 < n {
                    row.push((i + 1 + n * j, -1.0));
                }
                if j > 0 {
                    row.push((i + n * (j - 1), -1.0));
                }
                if j + 1 < n {
                    row.push((i + n * (j + 1), -1.0));
                }
                row.sort_by_key(|e| e.0);
                for (col, v) in row {
                    ci.push(col);
                    a.push(v);
                }
                rp.push(ci.len());
            }
        }
        let nb = n.div_ceil(4);
        let agg = (0..n * n)
            .map(|q| (q % n) / 4 + nb * ((q / n) / 4))
            .collect();
        (rp, ci, a, agg)
    }

    /// ILU(0)'s defining property: L U equals A on A's pattern (L unit lower, U upper, both on
    /// the pattern), to round-off (1e-14 of the largest entry); off the pattern L U has the fill
    /// that the full LU would keep, so the test is of an incomplete factorisation. On a
    /// non-symmetric 2-D matrix (the west and south couplings 1.3 times the east and north),
    /// 6 × 6 cells. A zero, NaN or infinite pivot is refused, and a factorisation after a
    /// refused one is that of a fresh solver bit for bit.
    #[test]
    fn ilu0_reproduces_the_matrix_on_its_pattern() {
        let m = 6;
        let (rp, ci, mut a, _) = diffusion(m, 1.0);
        let n = m * m;
        for i in 0..n {
            for q in rp[i]..rp[i + 1] {
                if ci[q] < i {
                    a[q] *= 1.3;
                }
            }
        }
        let mut k = Krylov::new(&rp, &ci).unwrap();
        k.factorize(&a).unwrap();
        let (mut l, mut u) = (vec![0.0; n * n], vec![0.0; n * n]);
        for i in 0..n {
            l[i * n + i] = 1.0;
            for q in rp[i]..rp[i + 1] {
                let j = ci[q];
                if j < i {
                    l[i * n + j] = k.ilu[q];
                } else {
                    u[i * n + j] = k.ilu[q];
                }
            }
        }
        let lu = |i: usize, j: usize| (0..n).map(|q| l[i * n + q] * u[q * n + j]).sum::<f64>();
        let mut fill = 0;
        for i in 0..n {
            let row = &ci[rp[i]..rp[i + 1]];
            for j in 0..n {
                match row.binary_search(&j) {
                    Ok(p) => {
                        let want = a[rp[i] + p];
                        assert!((lu(i, j) - want).abs() <= 1e-14 * 5.0, "({i}, {j})");
                    }
                    Err(_) if lu(i, j).abs() > 1e-3 => fill += 1,
                    Err(_) => {}
                }
            }
        }
        assert!(fill >= n, "{fill} fill entries dropped");
        // The preconditioner inverts L U: applied to L U y it gives y back (round-off of two
        // triangular solves of a 36-unknown, diagonally dominant factor: 1e-13).
        let y: Vec<f64> = (0..n).map(|i| 1.0 + (0.9 * i as f64).sin()).collect();
        let mut x: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|j| lu(i, j) * y[j]).sum())
            .collect();
        Krylov::precondition(&k.ilu, &k.inv_diag, &rp, &ci, &k.diag, &mut x);
        for i in 0..n {
            assert!((x[i] - y[i]).abs() < 1e-13, "row {i}: {} vs {}", x[i], y[i]);
        }
        let fresh = k.ilu.clone();
        // The first row's pivot is its diagonal; a NaN or infinite one makes the pivot so.
        for (row, bad) in [(0, 0.0), (n / 2, f64::NAN), (n - 1, f64::INFINITY)] {
            let mut b = a.clone();
            b[k.diag[row]] = bad;
            let e = k.factorize(&b).unwrap_err();
            assert!(e.contains(&format!("pivot {bad} at row {row}")), "{e}");
            k.factorize(&a).unwrap();
            assert_eq!(k.ilu, fresh);
        }
    }

    /// The coarse level is exact on its own space: for r = A R y (y one value per aggregate)
    /// the correction R A_c⁻¹ Rᵀ r is R y, which checks A_c's assembly and its LU (to round-off
    /// of a 64-unknown elimination, 1e-12).
    #[test]
    fn the_coarse_correction_is_exact_on_the_aggregates() {
        let n = 32;
        let (rp, ci, a, agg) = diffusion(n, 1e-2);
        let mut c = Coarse::new(agg.clone()).unwrap();
        c.factorize(&a, &rp, &ci).unwrap();
        let y: Vec<f64> = (0..c.nc).map(|g| 1.0 + (g as f64 * 0.7).sin()).collect();
        let ry: Vec<f64> = agg.iter().map(|&g| y[g]).collect();
        let mut r = vec![0.0; n * n];
        Krylov::matvec(&a, &rp, &ci, &ry, &mut r);
        c.correction(&r);
        for i in 0..n * n {
            assert!(
                (c.e[i] - ry[i]).abs() < 1e-12,
                "{i}: {} vs {}",
                c.e[i],
                ry[i]
            );
        }
    }

    /// A long step (capacity 1e-3 of the conduction): ILU(0) alone needs many iterations, the
    /// two-level form far fewer (measured 43 → 11; bounds: at most half, and at most 16, which
    /// a coarse correction subtracted instead of added exceeds: measured 20 with it), and a
    /// solve that switches after TWO_LEVEL_AFTER iterations in between (21: 12 + 9), all to the
    /// solution. The counts are those of BiCGSTAB's recurrences (van der Vorst 1992): ILU(0)
    /// alone at most 48 and the switched solve at most 24 (measured 43 and 21; the margin is
    /// for round-off in another build), which a wrong direction update exceeds (β with α·ω
    /// instead of α/ω: measured 110 and 28).
    #[test]
    fn the_two_level_preconditioner_cuts_the_iterations_of_a_long_step() {
        let n = 48;
        let (rp, ci, a, agg) = diffusion(n, 1e-3);
        let xs: Vec<f64> = (0..n * n)
            .map(|q| ((q % n) as f64 * 0.1).sin() + (q / n) as f64 * 0.01)
            .collect();
        let mut b = vec![0.0; n * n];
        Krylov::matvec(&a, &rp, &ci, &xs, &mut b);
        let mut k = Krylov::new(&rp, &ci).unwrap();
        k.set_aggregates(agg).unwrap();
        k.factorize(&a).unwrap();
        let mut run = |two_level: bool, long_step: bool, scale: f64| {
            k.two_level = two_level;
            let mut x = vec![0.0; n * n];
            let bs: Vec<f64> = b.iter().map(|v| v * scale).collect();
            k.solve(&a, &bs, &mut x, 1e-10, 400, long_step).unwrap();
            let err = x
                .iter()
                .zip(&xs)
                .map(|(p, q)| (p / scale - q).abs())
                .fold(0.0, f64::max);
            (k.iterations, k.two_level_iterations, err)
        };
        let (it_off, tl_off, e_off) = run(false, true, 1.0);
        let (it_on, tl_on, e_on) = run(true, true, 1.0);
        let (it_sw, tl_sw, e_sw) = run(true, false, 1.0);
        // The switch and the tolerance are relative to ‖b‖: b and x scaled by 1e-6 take the
        // same iterations.
        let (it_small, tl_small, e_small) = run(true, false, 1e-6);
        assert_eq!((it_small, tl_small), (it_sw, tl_sw));
        assert!(e_small < 1e-5, "{e_small}");
        eprintln!("iterations: ILU(0) {it_off}, two-level {it_on}, switched {it_sw} ({tl_sw})");
        assert_eq!((tl_off, tl_on), (0, it_on));
        assert!(2 * it_on <= it_off, "{it_on} against {it_off}");
        assert!(it_on <= 16, "{it_on}");
        assert!(it_off <= 48 && it_sw <= 24, "{it_off}, {it_sw}");
        assert_eq!(it_sw - tl_sw, TWO_LEVEL_AFTER);
        assert!(it_sw < it_off, "{it_sw} against {it_off}");
        // condition ~1e4 × tolerance 1e-10
        for e in [e_off, e_on, e_sw] {
            assert!(e < 1e-5, "{e}");
        }
    }

    /// A solve capped below convergence fails with what it reached: the same long step as
    /// above at 5 iterations (two-level from the first) and at 15 (ILU(0) alone for
    /// TWO_LEVEL_AFTER = 12, then 3 two-level ones): an error, the iterations at the cap, those
    /// after the switch counted apart, the relative residual left above the tolerance and
    /// below 1 (the iterations did reduce it) and the same in the message.
    #[test]
    fn a_solve_capped_below_convergence_fails_with_its_residual() {
        let n = 48;
        let (rp, ci, a, agg) = diffusion(n, 1e-3);
        let b: Vec<f64> = (0..n * n).map(|q| 1.0 + (q % 7) as f64).collect();
        let mut k = Krylov::new(&rp, &ci).unwrap();
        k.set_aggregates(agg).unwrap();
        k.factorize(&a).unwrap();
        k.two_level = true;
        // Capped within the ILU(0) phase (10 < TWO_LEVEL_AFTER): no two-level iteration is
        // left, so the coarse matrix is not factorised for it; without aggregates (ILU(0)
        // only) the same.
        let mut x = vec![0.0; n * n];
        assert!(k.solve(&a, &b, &mut x, 1e-10, 10, false).is_err());
        assert_eq!((k.iterations, k.two_level_iterations), (10, 0));
        assert!(!k.coarse.as_ref().unwrap().ready);
        let mut plain = Krylov::new(&rp, &ci).unwrap();
        plain.factorize(&a).unwrap();
        let mut x = vec![0.0; n * n];
        let e = plain.solve(&a, &b, &mut x, 1e-10, 10, false).unwrap_err();
        assert!(e.contains("after 10 iterations"), "{e}");
        for (cap, long_step, after_switch) in [(5, true, 5), (15, false, 3)] {
            let mut x = vec![0.0; n * n];
            let e = k.solve(&a, &b, &mut x, 1e-10, cap, long_step).unwrap_err();
            assert_eq!(
                (k.iterations, k.two_level_iterations),
                (cap, after_switch),
                "{e}"
            );
            assert!(k.residual > 1e-10 && k.residual < 1.0, "{}", k.residual);
            assert!(e.contains(&format!("after {cap} iterations")), "{e}");
            let mut r = vec![0.0; n * n];
            Krylov::matvec(&a, &rp, &ci, &x, &mut r);
            let (rr, bb) = r.iter().zip(&b).fold((0.0, 0.0), |(s, t), (ax, bq)| {
                (s + (bq - ax) * (bq - ax), t + bq * bq)
            });
            // The recursion's residual is that of the iterate, to the recursion's drift
            // (measured 1.8e-12 and 6.7e-11 relative at the two caps; bound 1e-9).
            let true_res = (rr / bb).sqrt();
            assert!(
                (true_res - k.residual).abs() <= 1e-9 * k.residual,
                "{true_res} against {}",
                k.residual
            );
        }
    }

    /// A breakdown ends the iteration with the iterate it has. On this 4 × 4 system (small
    /// integers, so every step is exact in binary arithmetic but for one round-off; its
    /// solution is (0, 1, 1, −½)) ILU(0) drops the fill at (2, 1), and the first iteration's
    /// t = A M⁻¹ s comes out orthogonal to s: ω = 0 exactly, while r̂₀·r is 2e-16 (round-off
    /// of 0), not 0. BiCGSTAB stops at the second iteration with the first one's iterate
    /// (−⅔, −⅓, ⅓, −⅙), whose residual (0, 0, −⅔, ⅔) is the one reported (√8/3 of
    /// ‖b‖ = √3); going on would divide by ω = 0 and fill the iterate with NaN. (Found by a
    /// search over small integer systems; the two-level phase is not set up, so the
    /// breakdown ends the solve.)
    #[test]
    fn a_breakdown_stops_with_the_iterate_it_has() {
        let rp = [0, 3, 5, 8, 10];
        let ci = [0, 1, 2, 0, 1, 0, 1, 2, 0, 3];
        let a = [2.0, -2.0, 2.0, -2.0, 1.0, 2.0, -2.0, 1.0, 2.0, 2.0];
        let b = [0.0, 1.0, -1.0, -1.0];
        let mut k = Krylov::new(&rp, &ci).unwrap();
        k.factorize(&a).unwrap();
        let mut x = [0.0; 4];
        let e = k.solve(&a, &b, &mut x, 1e-12, 50, false).unwrap_err();
        assert_eq!(k.iterations, 2, "{e}");
        assert!(e.contains("after 2 iterations"), "{e}");
        let expected = [-2.0 / 3.0, -1.0 / 3.0, 1.0 / 3.0, -1.0 / 6.0];
        for (xi, ei) in x.iter().zip(&expected) {
            assert!((xi - ei).abs() < 1e-15, "{x:?}");
        }
        let reported = (8.0f64 / 9.0).sqrt() / 3.0f64.sqrt();
        assert!((k.residual - reported).abs() < 1e-15, "{}", k.residual);
    }

    /// A coarse matrix without a positive pivot (here all zero: values that are not an
    /// M-matrix with a capacity) is refused, not factorised.
    #[test]
    fn a_coarse_matrix_without_a_positive_pivot_is_refused() {
        let (rp, ci, a, agg) = diffusion(8, 1.0);
        let mut c = Coarse::new(agg).unwrap();
        for bad in [0.0, -1.0, f64::NAN] {
            let v = vec![bad; a.len()];
            let e = c.factorize(&v, &rp, &ci).unwrap_err();
            assert!(e.contains("coarse pivot"), "{e}");
            assert!(!c.ready);
        }
        c.factorize(&a, &rp, &ci).unwrap();
        assert!(c.ready);
        // A zero pivot is refused by itself, not only through the NaN it would make later:
        // one aggregate, so the zero is the only pivot.
        let mut one = Coarse::new(vec![0; rp.len() - 1]).unwrap();
        let zeros = vec![0.0; a.len()];
        let e = one.factorize(&zeros, &rp, &ci).unwrap_err();
        assert!(e.contains("coarse pivot 0 at 0"), "{e}");
    }

    #[test]
    fn aggregates_must_cover_the_unknowns_and_have_no_gap() {
        let (rp, ci, _, agg) = diffusion(8, 1.0);
        let mut k = Krylov::new(&rp, &ci).unwrap();
        assert!(k
            .set_aggregates(agg[..63].to_vec())
            .unwrap_err()
            .contains("63 aggregate indices for 64"));
        // aggregate 0 renumbered past the last one (3 of 2 × 2): 0 is left empty
        let gap: Vec<usize> = agg.iter().map(|&g| if g == 0 { 4 } else { g }).collect();
        assert!(k
            .set_aggregates(gap)
            .unwrap_err()
            .contains("aggregate 0 has no unknowns"));
        k.set_aggregates(agg).unwrap();
    }

    /// 1-D upwind advection–diffusion (an M-matrix): the solve reaches its tolerance 1e-12 and
    /// reproduces the manufactured solution to 1e-9 (the condition number is ~1e3).
    /// A solver built with an order factorises and iterates P A Pᵀ and gives the caller's x in
    /// the caller's order: on an anisotropic 2D problem (couplings 1000 times stronger along
    /// j), numbered j fastest, the solution is within 1e-9 of the exact one (tolerance 1e-12
    /// of ‖b‖), with ILU(0) alone and with the two-level form from the first iteration, whose
    /// aggregates are permuted with the unknowns; an order that is not a permutation is
    /// refused. (What an order saves depends on the matrix: here nothing, as ILU(0) of a
    /// five-point stencil drops only products of a strong and a weak coupling; on the heat
    /// model's matrix see `the_radial_line_order_cuts_the_heat_solves_iterations`.)
    #[test]
    fn a_solver_with_an_order_solves_the_callers_system() {
        let n: usize = 24;
        let (mut rp, mut ci, mut a) = (vec![0], Vec::new(), Vec::new());
        for j in 0..n {
            for i in 0..n {
                let mut row = vec![(i + n * j, 2.0 + 2000.0 + 1e-2)];
                for (ok, col, v) in [
                    (i > 0, (i + n * j).wrapping_sub(1), -1.0),
                    (i + 1 < n, i + 1 + n * j, -1.0),
                    (j > 0, (i + n * j).wrapping_sub(n), -1000.0),
                    (j + 1 < n, i + n * (j + 1), -1000.0),
                ] {
                    if ok {
                        row.push((col, v));
                    }
                }
                row.sort_by_key(|e| e.0);
                for (col, v) in row {
                    ci.push(col);
                    a.push(v);
                }
                rp.push(ci.len());
            }
        }
        let order: Vec<usize> = (0..n * n).map(|q| q / n + n * (q % n)).collect();
        let xs: Vec<f64> = (0..n * n).map(|q| (q as f64 * 0.37).sin()).collect();
        let mut b = vec![0.0; n * n];
        Krylov::matvec(&a, &rp, &ci, &xs, &mut b);
        let agg: Vec<usize> = (0..n * n)
            .map(|q| (q % n) / 4 + 6 * ((q / n) / 4))
            .collect();
        for (s, two_level) in [(0, false), (1, false), (1, true)] {
            let mut k = if s == 0 {
                Krylov::new(&rp, &ci)
            } else {
                Krylov::with_order(&rp, &ci, &order)
            }
            .unwrap();
            k.set_aggregates(agg.clone()).unwrap();
            k.two_level = two_level;
            k.factorize(&a).unwrap();
            let mut x = vec![0.0; n * n];
            k.solve(&a, &b, &mut x, 1e-12, 500, two_level).unwrap();
            assert_eq!(k.two_level_iterations > 0, two_level);
            for q in 0..n * n {
                assert!((x[q] - xs[q]).abs() < 1e-9, "order {s}, unknown {q}");
            }
        }
        let mut k = Krylov::with_order(&rp, &ci, &order).unwrap();
        let agg: Vec<usize> = (0..n * n).map(|q| q % 3).collect();
        k.set_aggregates(agg.clone()).unwrap();
        let permuted = &k.coarse.as_ref().unwrap().agg;
        assert!((0..n * n).all(|j| permuted[j] == agg[order[j]]));
        assert_ne!(permuted, &agg);
        let mut bad = order.clone();
        bad[1] = bad[0];
        for o in [&order[1..], &bad[..]] {
            assert!(Krylov::with_order(&rp, &ci, o).is_err());
        }
        bad[1] = n * n;
        assert!(Krylov::with_order(&rp, &ci, &bad).is_err());
        // A refused pivot is reported at the caller's row (a NaN diagonal: the first pivot it
        // spoils is its own row's, as the rows before it in any order do not read it).
        let mut k = Krylov::with_order(&rp, &ci, &order).unwrap();
        let mut bad_a = a.clone();
        let row = 5 * n + 3;
        let q = (rp[row]..rp[row + 1]).find(|&q| ci[q] == row).unwrap();
        bad_a[q] = f64::NAN;
        let e = k.factorize(&bad_a).unwrap_err();
        assert!(e.contains(&format!("pivot NaN at row {row}")), "{e}");
    }

    #[test]
    fn advection_diffusion_converges() {
        let n = 200;
        let mut rp = vec![0];
        let mut ci = Vec::new();
        let mut a = Vec::new();
        for i in 0..n {
            if i > 0 {
                ci.push(i - 1);
                a.push(-3.0);
            }
            ci.push(i);
            a.push(4.0 + 1e-3);
            if i + 1 < n {
                ci.push(i + 1);
                a.push(-1.0);
            }
            rp.push(ci.len());
        }
        let mut k = Krylov::new(&rp, &ci).unwrap();
        k.factorize(&a).unwrap();
        let xs: Vec<f64> = (0..n).map(|i| (i as f64 * 0.05).sin()).collect();
        let mut b = vec![0.0; n];
        Krylov::matvec(&a, &rp, &ci, &xs, &mut b);
        let mut x = vec![0.0; n];
        k.solve(&a, &b, &mut x, 1e-12, 500, false).unwrap();
        for i in 0..n {
            assert!((x[i] - xs[i]).abs() < 1e-9, "{i}");
        }
    }
}
