//! Uniform Euler–Bernoulli limit (kGA → ∞, I_y = 0): free–free roots
//! β_n L = 4.7300408, 7.8532046, 10.9956078, 14.1371655, 17.2787597
//! (e.g. Blevins, "Formulas for natural frequency and mode shape", Table 8-1),
//! ω_n = (β_n L)² √(EI/(m L⁴)). Tolerance 1e-4 relative at the default
//! element count (100), the acceptance.

use super::support::*;
use springing::ship::DEFAULT_ELEMENTS;

#[test]
fn first_five_flexible_frequencies_match_the_closed_form() {
    let (l, m, ei) = (100.0, 25_000.0, 2.0e11);
    let s = ship(&ship_toml(
        l,
        &uniform(l, m, 0.0, ei, 1e22),
        &[],
        DEFAULT_ELEMENTS,
        5,
    ));
    let d = modes(&s);
    let scale = (ei / (m * l.powi(4))).sqrt();
    let exact: Vec<f64> = [
        4.730_040_8_f64,
        7.853_204_6,
        10.995_607_8,
        14.137_165_5,
        17.278_759_7,
    ]
    .iter()
    .map(|b| b * b * scale)
    .collect();
    let err = max_relative_error(&flexible_omegas(&d), &exact);
    eprintln!("Euler-Bernoulli, {DEFAULT_ELEMENTS} elements: max relative error {err:.2e}");
    // 1e-4 is the acceptance; β_n L is given to 8 digits (≈1e-8 in ω).
    assert!(err < 1e-4, "{err}");
    for (r, m) in d.modes.iter().enumerate().skip(2) {
        assert_eq!(m.nodes, r, "mode {r} should have {r} nodes");
    }
}
