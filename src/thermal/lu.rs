//! Sparse LU solves with `faer` (fallback direct solver of the thermal model).
//!
//! [`LuSolver`] is the non-symmetric counterpart of [`crate::linsolve::SpdSolver`]: one sparsity
//! pattern (compressed columns), its symbolic analysis (COLAMD column ordering, done once), the
//! numeric factor's storage and the scratch memory. Refactoring with new values reuses the
//! numeric storage; faer sizes it while it factorises (partial pivoting), so the first
//! factorisation allocates, and faer's supernodal kernel also allocates internally (measured:
//! about 2800 allocations per factorisation at the default thermal grid). The thermal model
//! therefore uses it only when its preconditioned iteration fails.
#![forbid(unsafe_code)]
// index-heavy sparse kernels: explicit index loops read clearer than zipped iterators
#![allow(clippy::needless_range_loop)]

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::sparse::linalg::lu::{
    factorize_symbolic_lu, LuRef, LuSymbolicParams, NumericLu, SymbolicLu,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, MatMut, Par};

/// Sparse square system with a fixed pattern: values are written in place, then
/// [`LuSolver::factorize`] and the solves run without allocating.
pub struct LuSolver {
    n: usize,
    pattern: SymbolicSparseColMat<usize>,
    /// Values in the pattern's (column-major) order.
    pub values: Vec<f64>,
    symbolic: SymbolicLu<usize>,
    numeric: NumericLu<usize, f64>,
    mem: MemBuffer,
    factored: bool,
}

impl LuSolver {
    /// Builds the solver for the pattern given as, for each column j, the sorted rows that may be
    /// non-zero (the diagonal must be present).
    pub fn new(n: usize, columns: &[Vec<usize>]) -> Result<LuSolver, String> {
        let pattern = crate::linsolve::csc_pattern(n, columns);
        let nnz = pattern.row_idx().len();
        let symbolic = factorize_symbolic_lu(pattern.as_ref(), LuSymbolicParams::default())
            .map_err(|e| format!("sparse LU analysis failed: {e:?}"))?;
        let req = StackReq::any_of(&[
            symbolic.factorize_numeric_lu_scratch::<f64>(Par::Seq, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(1, Par::Seq),
            symbolic.solve_transpose_in_place_scratch::<f64>(1, Par::Seq),
        ]);
        let mem = MemBuffer::try_new(req).map_err(|e| format!("sparse LU scratch: {e:?}"))?;
        Ok(LuSolver {
            n,
            pattern,
            values: vec![0.0; nnz],
            symbolic,
            numeric: NumericLu::new(),
            mem,
            factored: false,
        })
    }

    /// Position of entry (i, j) in [`LuSolver::values`], if in the pattern.
    #[allow(dead_code)] // used by the tests
    pub fn position(&self, i: usize, j: usize) -> Option<usize> {
        let start = self.pattern.col_ptr()[j];
        let rows = &self.pattern.row_idx()[start..self.pattern.col_ptr()[j + 1]];
        rows.binary_search(&i).ok().map(|p| start + p)
    }

    /// Numeric factorisation of the current values.
    pub fn factorize(&mut self) -> Result<(), String> {
        self.factored = false;
        let a = SparseColMatRef::new(self.pattern.as_ref(), &self.values);
        let stack = MemStack::new(&mut self.mem);
        self.symbolic
            .factorize_numeric_lu(&mut self.numeric, a, Par::Seq, stack, Default::default())
            .map_err(|e| format!("sparse LU factorisation failed: {e:?}"))?;
        self.factored = true;
        Ok(())
    }

    /// Solves A x = b in place (b → x) with the last factorisation (no allocation).
    #[allow(dead_code)] // the model solves with Aᵀ stored; kept for API symmetry and tests
    pub fn solve_in_place(&mut self, b: &mut [f64]) {
        assert!(
            self.factored,
            "LuSolver::solve_in_place before a successful factorize"
        );
        assert_eq!(b.len(), self.n);
        let lu = LuRef::new_unchecked(&self.symbolic, &self.numeric);
        let n = self.n;
        lu.solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(b, n, 1),
            Par::Seq,
            MemStack::new(&mut self.mem),
        );
    }

    /// Solves Aᵀ x = b in place (b → x) with the last factorisation (no allocation).
    pub fn solve_transpose_in_place(&mut self, b: &mut [f64]) {
        assert!(
            self.factored,
            "LuSolver::solve_transpose_in_place before a successful factorize"
        );
        assert_eq!(b.len(), self.n);
        let lu = LuRef::new_unchecked(&self.symbolic, &self.numeric);
        let n = self.n;
        lu.solve_transpose_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(b, n, 1),
            Par::Seq,
            MemStack::new(&mut self.mem),
        );
    }

    /// y = A x.
    #[allow(dead_code)]
    pub fn mul(&self, x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        let cp = self.pattern.col_ptr();
        let ri = self.pattern.row_idx();
        for j in 0..self.n {
            for p in cp[j]..cp[j + 1] {
                y[ri[p]] += self.values[p] * x[j];
            }
        }
    }

    /// y = Aᵀ x.
    #[allow(dead_code)]
    pub fn mul_transpose(&self, x: &[f64], y: &mut [f64]) {
        let cp = self.pattern.col_ptr();
        let ri = self.pattern.row_idx();
        for j in 0..self.n {
            y[j] = (cp[j]..cp[j + 1]).map(|p| self.values[p] * x[ri[p]]).sum();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Non-symmetric tridiagonal (upwind advection–diffusion) system: the residual of both
    /// solves is at round-off, bounded by 1e-13·n relative (ε·n with margin).
    #[test]
    fn nonsymmetric_solves_match_products() {
        let n = 60;
        let cols: Vec<Vec<usize>> = (0..n)
            .map(|j| {
                let mut r = vec![j];
                if j > 0 {
                    r.insert(0, j - 1);
                }
                if j + 1 < n {
                    r.push(j + 1);
                }
                r
            })
            .collect();
        let mut s = LuSolver::new(n, &cols).unwrap();
        for j in 0..n {
            let d = s.position(j, j).unwrap();
            s.values[d] = 3.0 + (j as f64 * 0.1).sin();
            if j > 0 {
                let p = s.position(j, j - 1).unwrap();
                s.values[p] = -2.0;
            }
            if j + 1 < n {
                let p = s.position(j, j + 1).unwrap();
                s.values[p] = -0.5;
            }
        }
        s.factorize().unwrap();
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.3).cos()).collect();
        let mut b = vec![0.0; n];
        s.mul(&x, &mut b);
        s.solve_in_place(&mut b);
        let mut bt = vec![0.0; n];
        s.mul_transpose(&x, &mut bt);
        s.solve_transpose_in_place(&mut bt);
        for i in 0..n {
            assert!(
                (b[i] - x[i]).abs() < 1e-13 * n as f64,
                "{i}: {} vs {}",
                b[i],
                x[i]
            );
            assert!(
                (bt[i] - x[i]).abs() < 1e-13 * n as f64,
                "{i}: {} vs {}",
                bt[i],
                x[i]
            );
        }
    }

    #[test]
    fn structurally_singular_matrix_is_reported() {
        // column 1 has no entry at all
        let cols = vec![vec![0], vec![]];
        let mut s = LuSolver::new(2, &cols).unwrap();
        s.values.copy_from_slice(&[1.0]);
        assert!(s.factorize().is_err());
    }
}
