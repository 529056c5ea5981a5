//! Plain close-fit heave radiation of a semicircle: two independent
//! computations of the damping, the pressure integral and the far-field
//! wave amplitude through the energy relation b = ρ g² |A_w|²/ω³
//! (THEORY.md §4), and their convergence with panel count.
//!
//! Measured: the mismatch is 4.3e-3 (40 panels), 2.2e-3 (80), 1.1e-3 (160):
//! first order, as expected for constant-strength flat panels with midpoint
//! collocation. Tolerance 5e-3 at 80 panels. Comparison with published
//! semicircle tables and irregular-frequency removal follow (issue 3).

use springing::sections::radiation::{heave_radiation, panels_from_points, HeaveCoefficients};

fn semicircle(radius: f64, n: usize) -> Vec<[f64; 2]> {
    (0..=n)
        .map(|i| {
            let t = std::f64::consts::FRAC_PI_2 * i as f64 / n as f64;
            [radius * t.sin(), -radius * t.cos()]
        })
        .collect()
}

const G: f64 = 9.81;
const RHO: f64 = 1000.0;

fn energy_mismatch(c: &HeaveCoefficients) -> f64 {
    let b_far = RHO * G * G * c.wave_amplitude_ratio.powi(2) / c.omega.powi(3);
    (c.damping - b_far).abs() / c.damping
}

#[test]
fn damping_from_pressure_equals_damping_from_radiated_energy() {
    let panels = panels_from_points(&semicircle(1.0, 80));
    for kr in [0.05, 0.2, 0.5, 1.0, 1.5, 2.0, 3.0] {
        let c = heave_radiation(&panels, (kr * G).sqrt(), G, RHO).expect("solvable");
        let e = energy_mismatch(&c);
        eprintln!("KR {kr}: a/(rho pi R^2/2) = {:.4}, b/(rho omega pi R^2/2) = {:.4}, energy mismatch {e:.2e}",
            c.added_mass / (RHO * std::f64::consts::FRAC_PI_2),
            c.damping / (RHO * std::f64::consts::FRAC_PI_2 * c.omega));
        assert!(c.added_mass > 0.0 && c.damping > 0.0, "KR {kr}");
        assert!(e < 5e-3, "KR {kr}: {e}");
    }
}

#[test]
fn energy_mismatch_converges_at_first_order() {
    let omega = G.sqrt(); // KR = 1
    let e: Vec<f64> = [40, 80, 160]
        .iter()
        .map(|&n| {
            let panels = panels_from_points(&semicircle(1.0, n));
            energy_mismatch(&heave_radiation(&panels, omega, G, RHO).expect("solvable"))
        })
        .collect();
    let orders: Vec<f64> = e.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    eprintln!("energy mismatch 40/80/160 panels: {e:?}, observed orders {orders:?}");
    assert!(
        orders.iter().all(|&p| (0.8..=1.3).contains(&p)),
        "{orders:?}"
    );
}
