//! The radiation memory (docs/theory.md §10.1–10.3): the cosine transform
//! and Ogilvie's relation against a kernel known in closed form, and the
//! 1000-footer's memory, fits and causality residuals at rest and at speed.

use super::{simulate, AT_REST, AT_SPEED};
use nalgebra::DMatrix;
use num_complex::Complex64;
use springing::assessment::simulation::{Excitation, ACCEPTED_FIT_ERROR};
use springing::time_domain::memory::{OgilvieResidual, RadiationMemory, Retardation};

/// 𝒦(t) = e^{−αt} (cos βt − (α/β) sin βt), whose transform is
/// 𝒦̂(ω) = iω/((α + iω)² + β²): B − B∞ = 2αω²/|·|² vanishes at ω = 0 as a
/// radiation damping does, and falls as 2α/ω² at high frequency.
const ALPHA: f64 = 0.4;
const BETA: f64 = 1.3;

fn kernel_transform(omega: f64) -> Complex64 {
    let s = Complex64::new(ALPHA, omega);
    Complex64::new(0.0, omega) / (s * s + BETA * BETA)
}

fn kernel(t: f64) -> f64 {
    (-ALPHA * t).exp() * ((BETA * t).cos() - ALPHA / BETA * (BETA * t).sin())
}

/// A one-mode memory with B − B∞ = Re 𝒦̂ and A − A∞ = Im 𝒦̂/ω on 800
/// frequencies from 0.005 to 1000 rad/s (A∞ = 1, no speed).
fn closed_form_memory() -> RadiationMemory {
    let omega: Vec<f64> = (0..800)
        .map(|i| 0.005 * (1000.0_f64 / 0.005).powf(i as f64 / 799.0))
        .collect();
    let one = |v: f64| DMatrix::from_element(1, 1, v);
    RadiationMemory {
        speed: 0.0,
        solved: omega.len(),
        added_mass: omega
            .iter()
            .map(|w| one(1.0 + kernel_transform(*w).im / w))
            .collect(),
        damping: omega.iter().map(|w| one(kernel_transform(*w).re)).collect(),
        added_mass_limit: omega.iter().map(|_| one(1.0)).collect(),
        omega,
        added_mass_infinite: one(1.0),
        damping_infinite: one(0.0),
        speed_restoring: one(0.0),
    }
}

/// The transform of the sampled B gives 𝒦(t) within 1e-3 of 𝒦(0) = 1
/// over 0–40 s: the piecewise-linear (Filon) integration is exact for the
/// interpolant, so what remains is the interpolation error and the B
/// beyond 1000 rad/s left out, (2/π) 2α/1000 = 5e-4.
#[test]
fn the_cosine_transform_recovers_a_known_kernel() {
    let memory = closed_form_memory();
    let time: Vec<f64> = (0..=4000).map(|i| i as f64 * 0.01).collect();
    let r = Retardation::new(&memory, &time);
    let worst = time
        .iter()
        .zip(&r.kernel)
        .map(|(t, k)| (k[(0, 0)] - kernel(*t)).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-3, "largest error {worst:e}");
}

/// Ogilvie's relation rebuilds A(ω) from that kernel within 1 % of the
/// largest |A − A∞| (the kernel's truncation at 40 s is e^{−16} ≈ 1e-7).
#[test]
fn ogilvie_rebuilds_the_added_mass_of_a_causal_kernel() {
    let memory = closed_form_memory();
    let time: Vec<f64> = (0..=4000).map(|i| i as f64 * 0.01).collect();
    let r = Retardation::new(&memory, &time);
    let residual = OgilvieResidual::new(&memory, &r);
    assert!(
        residual.relative[(0, 0)] < 1e-2,
        "{:e}",
        residual.relative[(0, 0)]
    );
}

/// The 1000-footer at rest and at 14 kn: every pair's fit within 2 % of
/// its diagonals' largest |𝒦̂| (the acceptance of §10.3), the diagonal
/// pairs within 2 % of their own largest, the fitted memory passive to
/// 2e-3 of max |𝒦̂| (measured −1.0e-3 and −0.7e-3), the Cummins system
/// stable, and the state-space model's impedance within 1e-3 of the
/// frequency domain's up to 1.5 × the highest wet frequency (measured
/// 3–4e-4). Ogilvie's residual is reported for every pair; at rest it is
/// the causality of the strip coefficients themselves (measured 2.4–2.7 %
/// on the diagonal, from the 2-D sections' logarithmic low-frequency added
/// mass that the linear-to-zero extension below the lowest frequency
/// cannot follow), held here to 4 % on the diagonal. At speed the
/// residual of the flexible pairs is of order 1 (measured 0.5–1.0): B(ω) −
/// B∞ grows as U²/ω² towards ω = 0 (§10.2), which no causal kernel with a
/// finite transform reproduces, and the rebuilt A is dominated by the
/// extension below the lowest frequency; the heave pair, whose speed terms
/// are small, stays at 2.7 % (held to 4 %).
#[test]
fn the_ships_memory_is_fitted_passive_and_nearly_causal() {
    for condition in [AT_REST, AT_SPEED] {
        let sim = simulate(
            condition,
            Excitation::Regular {
                omega_wave: 0.8,
                amplitude: 1.0,
            },
            Some(120.0),
            1,
        );
        let m = &sim.memory;
        let n = m.memory.modes();
        assert_eq!(n, 8, "2 rigid and 6 flexible modes");
        for k in 0..n {
            assert!(
                m.fit_error[(k, k)] <= 2e-2,
                "condition {condition}: pair ({k},{k}) {:e}",
                m.fit_error[(k, k)]
            );
            for l in 0..n {
                assert!(
                    m.fit_error_of_diagonal[(k, l)] <= ACCEPTED_FIT_ERROR,
                    "condition {condition}: ({k},{l})"
                );
                assert!(m.ogilvie.relative[(k, l)].is_finite());
            }
        }
        assert!(
            m.passivity > -2e-3,
            "condition {condition}: passivity {:e}",
            m.passivity
        );
        assert!(m.largest_real_part < 0.0, "condition {condition}: unstable");
        assert!(
            m.impedance_error < 1e-3,
            "condition {condition}: impedance {:e}",
            m.impedance_error
        );
        let causal = if condition == AT_REST { n } else { 1 };
        for k in 0..causal {
            assert!(
                m.ogilvie.relative[(k, k)] < 4e-2,
                "condition {condition}: Ogilvie ({k},{k}) {:e}",
                m.ogilvie.relative[(k, k)]
            );
        }
    }
}
