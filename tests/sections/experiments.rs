//! The close-fit solver against measurements: Vugts' (1968) heaving
//! semicircular cylinder (tests/data/semicircle_heave_vugts1968.csv, with
//! its provenance). Potential theory is not expected to meet experiments
//! to the 1 % of the solver checks: the model data scatter by 3–4 % between
//! repeated runs (two runs at K R = 0.38: 3.6 % apart in a, 3.4 % in b),
//! and outside the bands below they are dominated by what the experiment
//! could not resolve. The bands and tolerances are therefore those of the
//! experiment, stated per quantity:
//!
//! - a for K R ≥ 0.18. Below it the hydrodynamic force is a small
//!   difference between the measured force and the hydrostatic restoring
//!   force (ρ g B per metre of heave), and the data scatter by 50 %.
//! - b for 0.25 ≤ K R ≤ 1.6, and separately above 1.6 (to 2.2), where the
//!   measured damping runs 9–14 % above theory (b has fallen to a quarter to
//!   a third of its peak there, so any error of the measurement, or a
//!   viscous part of the damping, weighs three to four times as much).
//! - the radiated wave for 0.3 ≤ K R ≤ 1.3: above that the measured
//!   waves fall up to 22 % below theory, and the points scatter by 10 %
//!   from one frequency to the next.
//!
//! The same bands hold for the exact potential solution (the multipoles):
//! the test prints both, so a failure can be told apart from a change in
//! the reference.

use super::support::{semicircle, G, RHO};
use springing::sections::coefficients::SectionSolver;
use springing::sections::multipole::heave_multipole;
use springing::sections::radiation::Frequency;

const TABLE: &str = include_str!("../data/semicircle_heave_vugts1968.csv");

/// One measured value of the table.
struct Measurement {
    quantity: String,
    w_hat: f64,
    value: f64,
}

fn measurements() -> Vec<Measurement> {
    TABLE
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("quantity"))
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            assert_eq!(f.len(), 3, "bad line {l:?}");
            Measurement {
                quantity: f[0].to_string(),
                w_hat: f[1].parse().expect("w_hat"),
                value: f[2].parse().expect("value"),
            }
        })
        .collect()
}

/// Each quantity's band of K R and its tolerance on
/// |computed/measured − 1| (the module doc says why).
const BANDS: [(&str, (f64, f64), f64); 4] = [
    ("added_mass", (0.18, 2.2), 0.08),
    ("damping", (0.25, 1.6), 0.07),
    ("damping", (1.6, 2.2), 0.15),
    ("wave", (0.3, 1.3), 0.12),
];

#[test]
fn semicircle_against_vugts_experiments() {
    let (form, shape) = semicircle();
    let radius = 1.0;
    let solver = SectionSolver::default();
    let half_area = RHO * std::f64::consts::PI * radius * radius / 2.0;
    // The three normalised quantities of the table, from a, b and |A_w|.
    let normalised = |quantity: &str, a: f64, b: f64, wave: f64| match quantity {
        "added_mass" => a / half_area,
        "damping" => b / half_area * (radius / G).sqrt(),
        "wave" => wave,
        other => panic!("unknown quantity {other}"),
    };
    let data = measurements();
    assert_eq!(data.len(), 78, "the table has 26 points per quantity");
    for (quantity, band, tolerance) in BANDS {
        let (mut worst, mut square, mut count) = (0.0_f64, 0.0, 0);
        let mut worst_exact = 0.0_f64;
        for m in data.iter().filter(|m| m.quantity == quantity) {
            let kr = m.w_hat * m.w_hat;
            if kr < band.0 || kr > band.1 {
                continue;
            }
            let omega = m.w_hat * (G / radius).sqrt();
            let c = solver
                .heave(&shape, Frequency::Finite(omega), G, RHO)
                .expect("solves");
            let exact = heave_multipole(&form, omega, G, RHO, 32);
            let exact_wave = (exact.damping * omega.powi(3) / (RHO * G * G)).sqrt();
            let computed = normalised(quantity, c.added_mass, c.damping, c.wave_amplitude_ratio);
            let theory = normalised(quantity, exact.added_mass, exact.damping, exact_wave);
            let deviation = computed / m.value - 1.0;
            worst = worst.max(deviation.abs());
            worst_exact = worst_exact.max((theory / m.value - 1.0).abs());
            square += deviation * deviation;
            count += 1;
        }
        assert!(count >= 4, "{}: only {count} points", quantity);
        let rms = (square / count as f64).sqrt();
        eprintln!(
            "{} at K R {}…{}: {count} points, close-fit vs measured worst {worst:.2e}, rms {rms:.2e} (multipoles: worst {worst_exact:.2e})",
            quantity, band.0, band.1
        );
        assert!(
            worst <= tolerance,
            "{} at K R {:?}: {worst} > {}",
            quantity,
            band,
            tolerance
        );
    }
}
