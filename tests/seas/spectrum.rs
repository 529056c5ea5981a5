//! Wave spectra against their closed forms.

use springing::seas::spectrum::{spreading, WaveSpectrum};
use springing::ship::ittc_peak_to_zero_crossing;

fn moment(s: &WaveSpectrum, n: i32) -> f64 {
    // Fine midpoint rule on [0.05 ω_p, 40 ω_p] (tails < 1e-9 of m0 for n ≤ 2).
    let (a, b, k) = (0.05 * s.peak_frequency, 40.0 * s.peak_frequency, 400_000);
    let h = (b - a) / k as f64;
    (0..k)
        .map(|i| {
            let w = a + (i as f64 + 0.5) * h;
            w.powi(n) * s.density(w) * h
        })
        .sum()
}

/// The Pierson–Moskowitz form has m₀ = H_s²/16 exactly and
/// T_p / T_z = ((5/4)π)^{1/4}; JONSWAP is normalised to the same m₀, and
/// its normalisation is within 2 % of DNV-RP-C205's 1 − 0.287 ln γ.
#[test]
fn spectra_have_the_stated_variance_and_periods() {
    let pm = WaveSpectrum::from_parameters(4.0, 2.0 * std::f64::consts::PI / 8.0, 1.0);
    let m0 = moment(&pm, 0);
    assert!((m0 / 1.0 - 1.0).abs() < 1e-5, "PM m0 {m0} (Hs²/16 = 1)");
    let tz = 2.0 * std::f64::consts::PI * (m0 / moment(&pm, 2)).sqrt();
    let ratio = 8.0 / tz;
    assert!(
        (ratio - ittc_peak_to_zero_crossing()).abs() < 1e-3,
        "Tp/Tz {ratio}"
    );
    for gamma in [1.5, 3.3, 7.0] {
        let j = WaveSpectrum::from_parameters(3.0, 0.9, gamma);
        let m0 = moment(&j, 0);
        assert!((m0 / (9.0 / 16.0) - 1.0).abs() < 1e-4, "γ {gamma}: m0 {m0}");
        let dnv = 1.0 - 0.287 * gamma.ln();
        let rel = (j.normalisation() - dnv).abs() / dnv;
        println!(
            "γ = {gamma}: normalisation {:.4} vs DNV {dnv:.4} ({rel:.2e})",
            j.normalisation()
        );
        assert!(rel < 0.02, "γ {gamma}: {rel}");
        // The peak is at ω_p.
        let w: Vec<f64> = (0..2000).map(|i| 0.5 + 0.0005 * i as f64).collect();
        let top = w
            .iter()
            .copied()
            .max_by(|a, b| j.density(*a).total_cmp(&j.density(*b)))
            .unwrap();
        assert!((top - 0.9).abs() < 1e-3, "γ {gamma}: peak at {top}");
    }
}

/// cos^{2s} spreading: weights sum to one, symmetric, long-crested at s = 0,
/// and for s = 1 the discrete weights approach (2/π) cos² θ Δθ.
#[test]
fn spreading_weights() {
    assert_eq!(spreading(0.0), vec![(0.0, 1.0)]);
    for s in [1.0, 2.0, 8.0] {
        let w = spreading(s);
        let total: f64 = w.iter().map(|x| x.1).sum();
        assert!((total - 1.0).abs() < 1e-12);
        for (a, b) in w.iter().zip(w.iter().rev()) {
            assert!((a.0 + b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12);
        }
    }
    let w = spreading(1.0);
    let dt = std::f64::consts::PI / 12.0;
    for (t, x) in w {
        let exact = 2.0 / std::f64::consts::PI * t.cos().powi(2) * dt;
        assert!((x - exact).abs() < 1e-12, "θ {t}: {x} vs {exact}");
    }
}
