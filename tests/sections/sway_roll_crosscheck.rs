//! The two independent antisymmetric solvers against each other
//! (docs/theory.md §11.2): the close-fit panel method with the interior lid
//! (`SectionSolver::sway_roll`, its default numerics as the hull sweep
//! uses them) against the multipole reference on the same conformal map
//! (`multipole_antisymmetric::sway_roll_multipole_reference`, N = 64/128
//! extrapolated, ≈1e-6).

use super::support::*;
use springing::sections::conformal::{ConformalMap, SectionMap};
use springing::sections::lewis::LewisForm;
use springing::sections::multipole_antisymmetric::{
    section_polygon, sway_roll_multipole_reference,
};
use springing::sections::radiation::Frequency;
use springing::sections::solver::SectionSolver;

/// Semicircle, sway: a22 and b22 against the exact multipole solution over
/// ω²B/2g = 0.1 … 4 (b22 relative to 20 % of its peak where it is small at
/// low frequency). The acceptance is 1 % and 2 %; measured 4.3e-4 and
/// 8.8e-5, so the test holds 2e-3 (the panel method's Richardson step
/// leaves ≈1e-3 on smooth sections, §4.8) to catch a regression.
#[test]
fn semicircle_sway_against_the_multipole_solution() {
    let semicircle = LewisForm::fit(2.0, 1.0, std::f64::consts::FRAC_PI_4).expect("semicircle");
    let shape = section_polygon(&semicircle, 256);
    let solver = SectionSolver::default();
    let (mut worst_a, mut worst_b) = (0.0_f64, 0.0_f64);
    let cases: Vec<(f64, f64, f64)> = [0.1, 0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0]
        .iter()
        .map(|&nd| {
            let omega = omega_for(nd, 2.0);
            let panel = solver
                .sway_roll(&shape, Frequency::Finite(omega), &WATER)
                .expect("solves");
            let exact = sway_roll_multipole_reference(&semicircle, omega, &WATER);
            (
                panel.added_mass.m22 / exact.added_mass[0][0] - 1.0,
                panel.damping.m22,
                exact.damping[0][0],
            )
        })
        .collect();
    let peak = cases.iter().map(|c| c.2).fold(0.0_f64, f64::max);
    for (ea, b, exact_b) in &cases {
        worst_a = worst_a.max(ea.abs());
        worst_b = worst_b.max((b - exact_b).abs() / exact_b.max(0.2 * peak));
    }
    eprintln!("semicircle sway: worst a22 {worst_a:.2e}, worst b22 {worst_b:.2e}");
    assert!(worst_a < 2e-3, "a22 {worst_a}");
    assert!(worst_b < 2e-3, "b22 {worst_b}");
}

/// Rectangles B/T = 2 and 4 (close-fit maps of 10 parameters, so both
/// methods see the same rounded-corner section) and a laker-like Lewis form
/// B/T = 3.5, σ = 0.97: every entry of the 2 × 2 added mass and damping
/// within 2e-3 of the entry's scale (√(a_jj a_kk) over the frequencies;
/// measured 1.0–4.0e-4): the panel method's Richardson step leaves ≈1e-3
/// on smooth sections, and the mapped rectangles' rounded corners are
/// resolved by both.
#[test]
fn rectangles_and_a_laker_section_against_multipoles() {
    let solver = SectionSolver::default();
    let rectangle = |b: f64, t: f64| {
        ConformalMap::fit(&[[0.0, -t], [b / 2.0, -t], [b / 2.0, 0.0]], 10).expect("map")
    };
    let sections: Vec<(&str, ConformalMap, f64)> = vec![
        ("rectangle B/T 2", rectangle(2.0, 1.0), 2.0),
        ("rectangle B/T 4", rectangle(4.0, 1.0), 4.0),
        (
            "Lewis B/T 3.5 sigma 0.97",
            LewisForm::fit(3.5, 1.0, 0.97)
                .expect("Lewis form")
                .conformal_map(),
            3.5,
        ),
    ];
    for (name, map, beam) in sections {
        let shape = section_polygon(&map, 256);
        let rows: Vec<_> = [0.1, 0.5, 1.0, 2.0, 3.0]
            .iter()
            .map(|&nd| {
                let omega = omega_for(nd, beam);
                let panel = solver
                    .sway_roll(&shape, Frequency::Finite(omega), &WATER)
                    .expect("solves");
                let exact = sway_roll_multipole_reference(&map, omega, &WATER);
                (panel, exact)
            })
            .collect();
        for (what, of_panel, of_exact) in [
            (
                "added mass",
                Box::new(
                    |p: &springing::sections::antisymmetric::SwayRollCoefficients| {
                        p.added_mass.to_array()
                    },
                ) as Box<dyn Fn(&_) -> [[f64; 2]; 2]>,
                Box::new(
                    |e: &springing::sections::multipole_antisymmetric::MultipoleSwayRoll| {
                        e.added_mass
                    },
                ) as Box<dyn Fn(&_) -> [[f64; 2]; 2]>,
            ),
            (
                "damping",
                Box::new(
                    |p: &springing::sections::antisymmetric::SwayRollCoefficients| {
                        p.damping.to_array()
                    },
                ),
                Box::new(
                    |e: &springing::sections::multipole_antisymmetric::MultipoleSwayRoll| e.damping,
                ),
            ),
        ] {
            let scale = |j: usize| {
                rows.iter()
                    .map(|(_, e)| of_exact(e)[j][j].abs())
                    .fold(0.0_f64, f64::max)
            };
            let mut worst = 0.0_f64;
            for (p, e) in &rows {
                let (p, e) = (of_panel(p), of_exact(e));
                for j in 0..2 {
                    for k in 0..2 {
                        let s = (scale(j) * scale(k)).sqrt();
                        worst = worst.max((p[j][k] - e[j][k]).abs() / s);
                    }
                }
            }
            eprintln!("{name}: {what} worst {worst:.2e} of the entry scale");
            assert!(worst < 2e-3, "{name}: {what} {worst}");
        }
    }
}
