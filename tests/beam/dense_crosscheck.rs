//! The banded Sturm-bisection eigen-solver against a dense one (faer:
//! Cholesky reduction M = L Lᵀ, then the self-adjoint eigenvalues of
//! L⁻¹ K L⁻ᵀ). Same matrices, different algorithm: agreement to 1e-9
//! relative (both are backward stable; the pencil's condition limits it).

use super::support::*;
use faer::{Mat, Side};

#[test]
fn banded_solver_matches_dense_generalized_eigenvalues() {
    let rows = vec![
        [0.0, 8_000.0, 3.0e4, 4.0e10, 1.0e9],
        [35.0, 30_000.0, 2.2e5, 2.0e11, 5.0e9],
        [100.0, 5_000.0, 1.0e4, 5.0e10, 1.0e9],
    ];
    let d = modes(&ship(&ship_toml(
        100.0,
        &rows,
        &[[62.0, 1.0e5, 1.0e5]],
        40,
        10,
    )));
    let (k, m) = (&d.beam.stiffness, &d.beam.mass);
    let n = k.order();
    let km = Mat::<f64>::from_fn(n, n, |i, j| k.get(i, j));
    let mm = Mat::<f64>::from_fn(n, n, |i, j| m.get(i, j));
    let llt = mm.llt(Side::Lower).expect("M positive definite");
    let l = llt.L();
    let mut x = km.clone();
    l.solve_lower_triangular_in_place(x.as_mut());
    let mut c = x.transpose().to_owned();
    l.solve_lower_triangular_in_place(c.as_mut());
    let sym = Mat::<f64>::from_fn(n, n, |i, j| 0.5 * (c[(i, j)] + c[(j, i)]));
    let dense = sym
        .self_adjoint_eigenvalues(Side::Lower)
        .expect("eigenvalues");
    let banded: Vec<f64> = d.modes.iter().skip(2).map(|m| m.omega * m.omega).collect();
    let err = max_relative_error(&banded, &dense[2..12]);
    eprintln!("banded vs dense eigenvalues (10 modes): max rel. difference {err:.2e}");
    assert!(err < 1e-9, "{err}");
    // The two rigid eigenvalues of the dense solve are ≈ 0.
    assert!(dense[0].abs() < 1e-8 * dense[2] && dense[1].abs() < 1e-8 * dense[2]);
}
