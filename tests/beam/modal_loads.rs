//! Mode shapes, modal bending moments (hogging +) and shear forces against
//! the exact transfer-matrix mode, both normalised to ψ = +1 at the bow.
//! Tolerances, relative to the largest value of each quantity, at 100
//! elements: 1e-6 for deflection, bending moment and shear (measured
//! ≤ 2e-8 up to the 4-node mode; recovery from element equilibrium keeps
//! the loads as accurate as the shapes).

use super::reference::{mode, natural_frequencies};
use super::support::*;
use super::timoshenko_exact::stepped_beam;

#[test]
fn shapes_and_loads_match_the_exact_modes() {
    let (rows, pieces) = stepped_beam();
    let d = modes(&ship(&ship_toml(100.0, &rows, &[], 100, 3)));
    let exact_omegas = natural_frequencies(&pieces, 0.5, d.modes[4].omega * 1.01, 20_000);
    let xs = d.x().to_vec();
    for r in 2..5 {
        let exact = mode(&pieces, exact_omegas[r - 2], &xs);
        let fe = &d.modes[r];
        let max =
            |f: &dyn Fn(&[f64; 4]) -> f64| exact.iter().map(|s| f(s).abs()).fold(0.0, f64::max);
        let (wmax, mmax, qmax) = (max(&|s| s[0]), max(&|s| s[2]), max(&|s| s[3]));
        let mut ew = 0.0_f64;
        let mut em = 0.0_f64;
        let mut eq = 0.0_f64;
        for (i, s) in exact.iter().enumerate() {
            ew = ew.max((fe.deflection[i] - s[0]).abs() / wmax);
            em = em.max((fe.bending_moment[i] - s[2]).abs() / mmax);
            // At the steps the exact shear is continuous (no point mass).
            eq = eq.max((fe.shear_force[i] - s[3]).abs() / qmax);
        }
        eprintln!("mode {r}: deflection {ew:.2e}, bending moment {em:.2e}, shear {eq:.2e}");
        assert!(ew < 1e-6 && em < 1e-6 && eq < 1e-6, "mode {r}");
        // Free ends carry no load.
        let last = xs.len() - 1;
        assert!(
            fe.bending_moment[0].abs() < 1e-6 * mmax && fe.bending_moment[last].abs() < 1e-6 * mmax
        );
        assert!(fe.shear_force[0].abs() < 1e-6 * qmax && fe.shear_force[last].abs() < 1e-6 * qmax);
    }
}
