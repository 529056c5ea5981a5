//! Dense real and complex linear systems A x = b by LU with partial
//! pivoting (P A = L U), on faer's blocked kernels, always sequential: the callers
//! already run in parallel over frequencies and sections, and a
//! sequential factorisation gives the same bits whatever the thread
//! count. (On the 50–150-unknown section systems it is several times
//! faster than nalgebra's unblocked LU; docs/performance.md.)

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::{factor, reconstruct, solve};
use faer::perm::PermRef;
use faer::traits::ComplexField;
use faer::{Conj, Mat, Par};
use num_complex::Complex64;

/// A matrix entry type the LU works on: f64 or Complex64.
pub trait Scalar: ComplexField + Copy {
    /// |x|.
    fn magnitude(&self) -> f64;
}

impl Scalar for f64 {
    fn magnitude(&self) -> f64 {
        self.abs()
    }
}

impl Scalar for Complex64 {
    fn magnitude(&self) -> f64 {
        self.norm()
    }
}

/// The LU factors of a square matrix.
#[derive(Debug, Clone)]
pub struct DenseLu<T> {
    /// L (unit lower, below the diagonal) and U, packed.
    factors: Mat<T>,
    forward: Vec<usize>,
    inverse: Vec<usize>,
}

/// The LU factors of a square complex matrix.
pub type ComplexLu = DenseLu<Complex64>;
/// The LU factors of a square real matrix.
pub type RealLu = DenseLu<f64>;

impl<T: Scalar> DenseLu<T> {
    /// Factorises `matrix` (square).
    pub fn new(mut matrix: Mat<T>) -> DenseLu<T> {
        let n = matrix.nrows();
        assert_eq!(n, matrix.ncols(), "DenseLu needs a square matrix");
        let (mut forward, mut inverse) = (vec![0usize; n], vec![0usize; n]);
        let mut buffer = MemBuffer::new(factor::lu_in_place_scratch::<usize, T>(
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
        DenseLu {
            factors: matrix,
            forward,
            inverse,
        }
    }

    /// Smallest over largest |U_ii|: a cheap lower estimate of 1/cond(A)
    /// (0 for a singular matrix).
    pub fn pivot_ratio(&self) -> f64 {
        let n = self.factors.nrows();
        let (lo, hi) = (0..n)
            .map(|i| self.factors[(i, i)].magnitude())
            .fold((f64::INFINITY, 0.0_f64), |(lo, hi), u| {
                (lo.min(u), hi.max(u))
            });
        if hi > 0.0 && lo.is_finite() {
            lo / hi
        } else {
            0.0
        }
    }

    /// A = P⁻¹ L U again from the factors (faer's `reconstruct`).
    pub fn reconstruct(&self) -> Mat<T> {
        let n = self.factors.nrows();
        let mut out = Mat::<T>::zeros(n, n);
        let mut buffer =
            MemBuffer::new(reconstruct::reconstruct_scratch::<usize, T>(n, n, Par::Seq));
        reconstruct::reconstruct(
            out.as_mut(),
            self.factors.as_ref(),
            self.factors.as_ref(),
            PermRef::new_checked(&self.forward, &self.inverse, n),
            Par::Seq,
            MemStack::new(&mut buffer),
        );
        out
    }

    /// Solves A X = `rhs` for every column of `rhs` in place.
    pub fn solve_columns(&self, rhs: &mut Mat<T>) {
        let n = self.factors.nrows();
        assert_eq!(rhs.nrows(), n, "right-hand side length");
        let mut buffer = MemBuffer::new(solve::solve_in_place_scratch::<usize, T>(
            n,
            rhs.ncols(),
            Par::Seq,
        ));
        solve::solve_in_place_with_conj(
            self.factors.as_ref(),
            self.factors.as_ref(),
            PermRef::new_checked(&self.forward, &self.inverse, n),
            Conj::No,
            rhs.as_mut(),
            Par::Seq,
            MemStack::new(&mut buffer),
        );
    }

    /// x with A x = `rhs`; None when x is not finite (A singular to
    /// working precision).
    pub fn solve(&self, rhs: &[T]) -> Option<Vec<T>> {
        let mut x = Mat::<T>::from_fn(rhs.len(), 1, |i, _| rhs[i]);
        self.solve_columns(&mut x);
        let x: Vec<T> = (0..rhs.len()).map(|i| x[(i, 0)]).collect();
        x.iter().all(|v| v.magnitude().is_finite()).then_some(x)
    }
}

/// Below this [`DenseLu::pivot_ratio`] of the real part,
/// [`RankOneImaginaryLu`] factorises the complex matrix instead: the
/// Sherman–Morrison route loses about cond(A_R)·ε, which would reach
/// 1e-8 there.
pub const RANK_ONE_PIVOT_RATIO: f64 = 1e-8;

/// Solves (A_R + i c vᵀ) x = b, a real matrix with a rank-one imaginary
/// part (the free-surface source matrices of a symmetric section,
/// docs/theory.md §4.4: see [`crate::sections::radiation`]), by one real LU and
/// the Sherman–Morrison formula
///
/// ```text
/// A_R x₀ = b,  A_R y = c,   x = x₀ − i y (vᵀx₀)/(1 + i vᵀy)
/// ```
///
/// (1 + i vᵀy ≠ 0 since vᵀy is real): a real factorisation costs a
/// quarter of a complex one. A_R alone can be singular at isolated
/// frequencies where A is not; there (pivot ratio below
/// [`RANK_ONE_PIVOT_RATIO`]) the complex matrix is factorised instead.
#[derive(Debug, Clone)]
pub enum RankOneImaginaryLu {
    /// The real factors with y = A_R⁻¹ c and v.
    ShermanMorrison {
        real: RealLu,
        y: Vec<f64>,
        v: Vec<f64>,
    },
    /// The complex factors of A_R + i c vᵀ.
    Complex(ComplexLu),
}

impl RankOneImaginaryLu {
    /// Factorises A_R + i c vᵀ from `real` = A_R, `c` and `v`.
    pub fn new(real: Mat<f64>, c: &[f64], v: &[f64]) -> RankOneImaginaryLu {
        let n = real.nrows();
        assert!(c.len() == n && v.len() == n, "rank-one factor lengths");
        let lu = RealLu::new(real);
        if lu.pivot_ratio() >= RANK_ONE_PIVOT_RATIO {
            let mut y = Mat::<f64>::from_fn(n, 1, |i, _| c[i]);
            lu.solve_columns(&mut y);
            return RankOneImaginaryLu::ShermanMorrison {
                real: lu,
                y: (0..n).map(|i| y[(i, 0)]).collect(),
                v: v.to_vec(),
            };
        }
        // Rare: A_R from its factors rather than a copy kept on every solve.
        let real = lu.reconstruct();
        RankOneImaginaryLu::Complex(ComplexLu::new(Mat::from_fn(n, n, |i, j| {
            Complex64::new(real[(i, j)], c[i] * v[j])
        })))
    }

    /// Whether the Sherman–Morrison route is taken.
    pub fn is_rank_one(&self) -> bool {
        matches!(self, RankOneImaginaryLu::ShermanMorrison { .. })
    }

    /// x with (A_R + i c vᵀ) x = `rhs`; None when x is not finite.
    pub fn solve(&self, rhs: &[Complex64]) -> Option<Vec<Complex64>> {
        let (real, y, v) = match self {
            RankOneImaginaryLu::Complex(lu) => return lu.solve(rhs),
            RankOneImaginaryLu::ShermanMorrison { real, y, v } => (real, y, v),
        };
        let n = rhs.len();
        let mut x0 = Mat::<f64>::from_fn(n, 2, |i, c| if c == 0 { rhs[i].re } else { rhs[i].im });
        real.solve_columns(&mut x0);
        let vx0 = (0..n).fold(Complex64::new(0.0, 0.0), |acc, i| {
            acc + Complex64::new(x0[(i, 0)], x0[(i, 1)]) * v[i]
        });
        let vy: f64 = v.iter().zip(y).map(|(v, y)| v * y).sum();
        let alpha = vx0 / Complex64::new(1.0, vy);
        let i_alpha = Complex64::new(0.0, 1.0) * alpha;
        let x: Vec<Complex64> = (0..n)
            .map(|i| Complex64::new(x0[(i, 0)], x0[(i, 1)]) - i_alpha * y[i])
            .collect();
        x.iter()
            .all(|v| v.re.is_finite() && v.im.is_finite())
            .then_some(x)
    }
}

/// The eigenvalues (real parts, imaginary parts) of a real square matrix
/// by faer's real Schur iteration, sequential (the same bits whatever the
/// thread count); `None` if it does not converge. (nalgebra's
/// `complex_eigenvalues` iterates without a bound and without balancing.)
pub fn real_eigenvalues(h: faer::MatRef<'_, f64>) -> Option<(Vec<f64>, Vec<f64>)> {
    use faer::diag::Diag;
    use faer::linalg::evd::{evd_real, evd_scratch, ComputeEigenvectors};
    let n = h.nrows();
    let mut re = Diag::<f64>::zeros(n);
    let mut im = Diag::<f64>::zeros(n);
    let mut buffer = MemBuffer::new(evd_scratch::<f64>(
        n,
        ComputeEigenvectors::No,
        ComputeEigenvectors::No,
        Par::Seq,
        Default::default(),
    ));
    evd_real(
        h,
        re.as_mut(),
        im.as_mut(),
        None,
        None,
        Par::Seq,
        MemStack::new(&mut buffer),
        Default::default(),
    )
    .ok()?;
    let (re, im) = (re.column_vector(), im.column_vector());
    Some((
        (0..n).map(|i| re[i]).collect(),
        (0..n).map(|i| im[i]).collect(),
    ))
}

/// [`real_eigenvalues`] of a nalgebra matrix, as complex numbers.
pub fn eigenvalues_of(a: &nalgebra::DMatrix<f64>) -> Option<Vec<Complex64>> {
    let m = Mat::from_fn(a.nrows(), a.ncols(), |i, j| a[(i, j)]);
    let (re, im) = real_eigenvalues(m.as_ref())?;
    Some(
        re.into_iter()
            .zip(im)
            .map(|(r, i)| Complex64::new(r, i))
            .collect(),
    )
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
        let lu = ComplexLu::new(singular);
        assert!(lu.solve(&[Complex64::new(1.0, 0.0); 3]).is_none());
        assert_eq!(lu.pivot_ratio(), 0.0);
    }

    #[test]
    fn solves_a_real_system_with_several_right_hand_sides() {
        let n = 30;
        let a = |i: usize, j: usize| {
            ((i * 5 + j * 7) % 13) as f64 + if i == j { 25.0 } else { (i + j) as f64 * 0.1 }
        };
        let lu = RealLu::new(Mat::from_fn(n, n, a));
        let x_true = Mat::<f64>::from_fn(n, 3, |i, c| (i as f64 + 1.0) * (c as f64 - 1.2));
        let mut x =
            Mat::<f64>::from_fn(n, 3, |i, c| (0..n).map(|j| a(i, j) * x_true[(j, c)]).sum());
        lu.solve_columns(&mut x);
        for c in 0..3 {
            for i in 0..n {
                assert!((x[(i, c)] - x_true[(i, c)]).abs() < 1e-12 * (1.0 + x_true[(i, c)].abs()));
            }
        }
        assert!(lu.pivot_ratio() > 0.1 && lu.pivot_ratio() <= 1.0);
    }

    /// Against the complex LU of the assembled matrix, on a regular real
    /// part (Sherman–Morrison) and on a singular one (the fallback).
    #[test]
    fn rank_one_imaginary_part_matches_the_complex_solve() {
        let n = 25;
        let c: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).cos()).collect();
        let v: Vec<f64> = (0..n).map(|j| 1.0 + (j as f64 * 0.3).sin()).collect();
        let rhs: Vec<Complex64> = (0..n)
            .map(|i| Complex64::new(1.0 + i as f64, (i as f64).sqrt()))
            .collect();
        let regular =
            |i: usize, j: usize| ((i * 3 + j * 5) % 7) as f64 + if i == j { 9.0 } else { 0.0 };
        // Rank n − 1: the last row repeats the first.
        let singular = |i: usize, j: usize| regular(if i == n - 1 { 0 } else { i }, j);
        for (real, rank_one) in [
            (&regular as &dyn Fn(usize, usize) -> f64, true),
            (&singular, false),
        ] {
            let lu = RankOneImaginaryLu::new(Mat::from_fn(n, n, real), &c, &v);
            assert_eq!(lu.is_rank_one(), rank_one);
            let complex = Mat::from_fn(n, n, |i, j| Complex64::new(real(i, j), c[i] * v[j]));
            let x = lu.solve(&rhs).expect("A is regular");
            for i in 0..n {
                let ax: Complex64 = (0..n).map(|j| complex[(i, j)] * x[j]).sum();
                assert!(
                    (ax - rhs[i]).norm() < 1e-11 * rhs[i].norm(),
                    "{i}: {ax} vs {}",
                    rhs[i]
                );
            }
        }
    }

    /// A damped oscillator's companion matrix [[0, 1], [−ω², −2ζω]] and a
    /// real eigenvalue beside it: eigenvalues −ζω ± iω√(1 − ζ²) and −3.
    #[test]
    fn eigenvalues_of_a_damped_oscillator() {
        let (w, z) = (2.0_f64, 0.05);
        let a = nalgebra::DMatrix::from_row_slice(
            3,
            3,
            &[0.0, 1.0, 0.0, -w * w, -2.0 * z * w, 0.0, 0.0, 0.0, -3.0],
        );
        let mut e = super::eigenvalues_of(&a).expect("converges");
        e.sort_by(|p, q| p.im.total_cmp(&q.im));
        let d = w * (1.0 - z * z).sqrt();
        for (got, want) in e.iter().zip([(-z * w, -d), (-3.0, 0.0), (-z * w, d)]) {
            assert!(
                (got - Complex64::new(want.0, want.1)).norm() < 1e-13,
                "{got} vs {want:?}"
            );
        }
    }
}
