//! Dense complex linear systems A x = b by LU with partial pivoting
//! (P A = L U), on faer's blocked kernels, always sequential: the callers
//! already run in parallel over frequencies and sections, and a
//! sequential factorisation gives the same bits whatever the thread
//! count. (On the 50–150-unknown section systems it is ≈ 3× faster than
//! nalgebra's unblocked LU.)

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::perm::PermRef;
use faer::{Conj, Mat, Par};
use num_complex::Complex64;

/// The LU factors of a square complex matrix.
#[derive(Debug, Clone)]
pub struct ComplexLu {
    /// L (unit lower, below the diagonal) and U, packed.
    factors: Mat<Complex64>,
    forward: Vec<usize>,
    inverse: Vec<usize>,
}

impl ComplexLu {
    /// Factorises `matrix` (square).
    pub fn new(mut matrix: Mat<Complex64>) -> ComplexLu {
        let n = matrix.nrows();
        assert_eq!(n, matrix.ncols(), "ComplexLu needs a square matrix");
        let (mut forward, mut inverse) = (vec![0usize; n], vec![0usize; n]);
        let mut buffer = MemBuffer::new(factor::lu_in_place_scratch::<usize, Complex64>(
            n,
            n,
            Par::Seq,
            Default::default(),
        ));
        factor::lu_in_place(
            matrix.as_mut(),
            &mut forward,
            &mut inverse,
            Par::Seq,
            MemStack::new(&mut buffer),
            Default::default(),
        );
        ComplexLu {
            factors: matrix,
            forward,
            inverse,
        }
    }

    /// x with A x = `rhs`; None when x is not finite (A singular to
    /// working precision).
    pub fn solve(&self, rhs: &[Complex64]) -> Option<Vec<Complex64>> {
        let n = self.factors.nrows();
        assert_eq!(rhs.len(), n, "right-hand side length");
        let mut x = Mat::<Complex64>::from_fn(n, 1, |i, _| rhs[i]);
        let mut buffer = MemBuffer::new(solve::solve_in_place_scratch::<usize, Complex64>(
            n,
            1,
            Par::Seq,
        ));
        solve::solve_in_place_with_conj(
            self.factors.as_ref(),
            self.factors.as_ref(),
            PermRef::new_checked(&self.forward, &self.inverse, n),
            Conj::No,
            x.as_mut(),
            Par::Seq,
            MemStack::new(&mut buffer),
        );
        let x: Vec<Complex64> = (0..n).map(|i| x[(i, 0)]).collect();
        x.iter()
            .all(|v| v.re.is_finite() && v.im.is_finite())
            .then_some(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_complex_system_and_reports_singular_ones() {
        let n = 40;
        let a = |i: usize, j: usize| {
            Complex64::new(
                ((i * 7 + j * 3) % 11) as f64 + if i == j { 20.0 } else { 0.0 },
                (i as f64 - 2.0 * j as f64).sin(),
            )
        };
        let x_true: Vec<Complex64> = (0..n)
            .map(|i| Complex64::new(i as f64, 1.0 - i as f64))
            .collect();
        let b: Vec<Complex64> = (0..n)
            .map(|i| (0..n).map(|j| a(i, j) * x_true[j]).sum())
            .collect();
        let x = ComplexLu::new(Mat::from_fn(n, n, a))
            .solve(&b)
            .expect("regular");
        for (u, v) in x.iter().zip(&x_true) {
            assert!((u - v).norm() < 1e-11 * (1.0 + v.norm()));
        }
        let singular = Mat::<Complex64>::from_fn(3, 3, |i, _| Complex64::new(i as f64, 0.0));
        assert!(ComplexLu::new(singular)
            .solve(&[Complex64::new(1.0, 0.0); 3])
            .is_none());
    }
}
