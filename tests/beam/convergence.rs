//! Convergence of the finite-element frequencies with element count, against
//! the exact transfer-matrix solution. The interdependent-interpolation
//! element with consistent mass converges as h⁴ in frequency (as the cubic
//! Hermite element does); the observed order must lie in [3.5, 4.5].

use super::reference::natural_frequencies;
use super::support::*;
use super::timoshenko_exact::shear_beam;

#[test]
#[allow(clippy::needless_range_loop)]
fn frequency_error_falls_as_h_to_the_fourth() {
    let (rows, pieces) = shear_beam();
    let counts = [6usize, 12, 24, 48];
    let exact = natural_frequencies(&pieces, 0.5, 60.0, 20_000);
    let mut errors: Vec<Vec<f64>> = Vec::new();
    for &n in &counts {
        let d = modes(&ship(&ship_toml(100.0, &rows, &[], n, 3)));
        let fe = flexible_omegas(&d);
        errors.push(
            (0..3)
                .map(|k| ((fe[k] - exact[k]) / exact[k]).abs())
                .collect(),
        );
    }
    for k in 0..3 {
        let mut line = format!("mode {}: errors", k + 2);
        for (i, n) in counts.iter().enumerate() {
            line += &format!(" {n}:{:.2e}", errors[i][k]);
        }
        line += "; observed orders";
        for i in 1..counts.len() {
            let order = (errors[i - 1][k] / errors[i][k]).log2();
            line += &format!(" {order:.2}");
            if errors[i][k] > 1e-11 {
                assert!((3.5..=4.5).contains(&order), "mode {} order {order}", k + 2);
            }
        }
        eprintln!("{line}");
    }
}
