//! `FirstOrderHold` (docs/theory.md §10.4) against a second, independent
//! method: classical fourth-order Runge–Kutta with 64 substeps per step on
//! the same piecewise-linear input, which converges as h⁴ to the exact
//! solution the hold claims to give at every step.

use nalgebra::{DMatrix, DVector};
use springing::time_domain::integrate::example::cummins_like;
use springing::time_domain::integrate::{FirstOrderHold, Stepping};

/// x' = F x + G u(t), u linear between samples `step` apart, by RK4 with
/// `substeps` per step; the state at every sample.
fn runge_kutta(
    f: &DMatrix<f64>,
    g: &DMatrix<f64>,
    u: &[Vec<f64>],
    step: f64,
    substeps: usize,
) -> Vec<DVector<f64>> {
    let n = f.nrows();
    let m = g.ncols();
    let mut x = DVector::zeros(n);
    let mut out = vec![x.clone()];
    let h = step / substeps as f64;
    for j in 0..u.len() - 1 {
        let input = |tau: f64| -> DVector<f64> {
            let s = tau / step;
            DVector::from_fn(m, |c, _| u[j][c] * (1.0 - s) + u[j + 1][c] * s)
        };
        let rate = |x: &DVector<f64>, tau: f64| f * x + g * input(tau);
        for i in 0..substeps {
            let tau = i as f64 * h;
            let k1 = rate(&x, tau);
            let k2 = rate(&(&x + &k1 * (h / 2.0)), tau + h / 2.0);
            let k3 = rate(&(&x + &k2 * (h / 2.0)), tau + h / 2.0);
            let k4 = rate(&(&x + &k3 * h), tau + h);
            x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        }
        out.push(x.clone());
    }
    out
}

/// A Cummins-like model (6 coordinates, 4 memory states each, 36 states)
/// driven by a random piecewise-linear force: the hold's outputs equal
/// RK4's (error ≈ (ω_max h/64)⁴ ≈ 1e-12) to 1e-9 of their largest value,
/// with the modal and the dense kernel alike.
#[test]
fn the_hold_is_exact_for_piecewise_linear_input() {
    let (f, g, h, d) = cummins_like(6, 4, 3, 4);
    let step = 0.05;
    let samples = 401;
    let mut seed = 7u64;
    let mut uniform = move || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let u: Vec<Vec<f64>> = (0..samples)
        .map(|_| (0..3).map(|_| uniform()).collect())
        .collect();
    let flat: Vec<f64> = u.iter().flatten().copied().collect();
    let reference = runge_kutta(&f, &g, &u, step, 64);
    let expected: Vec<f64> = reference
        .iter()
        .zip(&u)
        .flat_map(|(x, uj)| {
            (&h * x + &d * DVector::from_column_slice(uj))
                .iter()
                .copied()
                .collect::<Vec<_>>()
        })
        .collect();
    let largest = expected.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let hold = FirstOrderHold::new(&f, &g, step);
    assert_eq!(hold.stepping(), Stepping::Modal, "{:?}", hold.modal_check());
    for kernel in [Stepping::Dense, Stepping::Modal] {
        let mut y = vec![0.0; samples * h.nrows()];
        hold.run_with(kernel, &vec![0.0; f.nrows()], &flat, &h, &d, &mut y);
        let worst = y
            .iter()
            .zip(&expected)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(
            worst <= 1e-9 * largest,
            "{kernel:?}: {worst:e} of {largest:e}"
        );
    }
}

/// A damped oscillator under a cosine sampled 60 times a period: the
/// steady amplitude and phase of the exact transfer function
/// 1/(ω_n² − ω² + 2iζω_nω) within the first-order hold's own interpolation
/// error of the cosine, (ωh)²/12 = 9e-4 relative, and 0.01°.
#[test]
fn a_sampled_cosine_gives_the_oscillators_transfer_function() {
    let (wn, zeta, w) = (2.07_f64, 0.02, 2.0_f64);
    let h = 2.0 * std::f64::consts::PI / (60.0 * w);
    let f = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -wn * wn, -2.0 * zeta * wn]);
    let g = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
    let hold = FirstOrderHold::new(&f, &g, h);
    let samples = 60 * 400 + 1;
    let u: Vec<f64> = (0..samples).map(|j| (w * j as f64 * h).cos()).collect();
    let mut y = vec![0.0; samples];
    hold.run(
        &[0.0, 0.0],
        &u,
        &DMatrix::from_row_slice(1, 2, &[1.0, 0.0]),
        &DMatrix::zeros(1, 1),
        &mut y,
    );
    let fitted = springing::time_domain::analysis::harmonic_amplitude(&y, h, w, 20);
    let exact = num_complex::Complex64::new(wn * wn - w * w, 2.0 * zeta * wn * w).inv();
    let ratio = fitted.norm() / exact.norm();
    assert!(
        (ratio - 1.0).abs() < (w * h).powi(2) / 12.0 + 1e-5,
        "amplitude ratio {ratio}"
    );
    let phase = (fitted / exact).arg().to_degrees();
    assert!(phase.abs() < 0.01, "phase {phase}°");
}
