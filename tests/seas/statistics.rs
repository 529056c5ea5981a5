//! Spectral statistics against closed forms.

use springing::seas::statistics::{
    expected_maximum, DirectionalSpectrum, ResponseSpectrum, Statistics,
};

/// A single-degree-of-freedom oscillator H = 1/(ω_n² − ω² + 2iζω_nω) under
/// white noise S₀ (one-sided): m₀ = π S₀/(4ζω_n³), m₂ = π S₀/(4ζω_n), so
/// T_z = 2π/ω_n (Crandall & Mark 1963). The engine's trapezoidal moments on
/// a non-uniform grid (dense at the peak, as the refinement makes it) match
/// within 0.2 % (the truncation of the ω⁻⁴ tail at 40 ω_n is 1e-6).
#[test]
fn oscillator_variance_matches_the_closed_form() {
    let (wn, zeta, s0) = (2.0, 0.02, 0.7);
    let mut w: Vec<f64> = (1..4000).map(|i| 80.0 * i as f64 / 4000.0).collect();
    w.extend((0..400).map(|i| wn * (1.0 + 8.0 * zeta * (i as f64 / 199.5 - 1.0))));
    w.sort_by(f64::total_cmp);
    let h2 = |x: f64| 1.0 / ((wn * wn - x * x).powi(2) + (2.0 * zeta * wn * x).powi(2));
    let spectrum = ResponseSpectrum {
        directions: vec![DirectionalSpectrum {
            encounter: w.clone(),
            density: w.iter().map(|x| s0 * h2(*x)).collect(),
            omega_wave: w,
        }],
    };
    let st = spectrum.statistics(3600.0);
    let m0 = std::f64::consts::PI * s0 / (4.0 * zeta * wn.powi(3));
    let m2 = std::f64::consts::PI * s0 / (4.0 * zeta * wn);
    println!("m0 {:.6e} vs {m0:.6e}; m2 {:.6e} vs {m2:.6e}", st.m0, st.m2);
    assert!((st.m0 / m0 - 1.0).abs() < 2e-3);
    assert!((st.m2 / m2 - 1.0).abs() < 2e-3);
    assert!((st.zero_crossing_period * wn / (2.0 * std::f64::consts::PI) - 1.0).abs() < 2e-3);
}

/// The expected largest of N Rayleigh amplitudes against the exact
/// E[max] = ∫₀^∞ (1 − (1 − e^{−x²/2σ²})^N) dx by quadrature: the asymptotic
/// formula is within 1 % for N ≥ 100.
#[test]
fn expected_maximum_matches_the_exact_order_statistic() {
    let sigma = 2.0;
    for n in [100.0, 1000.0, 1e5] {
        let (k, top) = (200_000, 12.0 * sigma);
        let h = top / k as f64;
        let exact: f64 = (0..k)
            .map(|i| {
                let x = (i as f64 + 0.5) * h;
                let f = 1.0 - (-x * x / (2.0 * sigma * sigma)).exp();
                (1.0 - f.powf(n)) * h
            })
            .sum();
        let approx = expected_maximum(sigma, n);
        println!("N = {n}: {approx:.5} vs exact {exact:.5}");
        assert!((approx / exact - 1.0).abs() < 0.01, "N {n}");
    }
    let s = Statistics::from_moments([4.0, 1.0, 1.0, 1.0], 10.0);
    assert!((s.rms - 2.0).abs() < 1e-15 && (s.significant_amplitude - 4.0).abs() < 1e-15);
}
