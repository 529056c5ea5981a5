//! Diffraction excitation (`src/strip/diffraction.rs`): the sectional
//! Haskind route against the strip sum of directly solved 2-D diffraction
//! forces (zero speed, beam seas, 1 %), and the STF pitch form with speed.

use num_complex::Complex64;
use springing::beam::DryModes;
use springing::interpolation::Pchip;
use springing::sections::diffraction::beam_sea_heave_excitation;
use springing::sections::geometry::SectionShape;
use springing::sections::hull::HullSections;
use springing::sections::radiation::Frequency;
use springing::sections::solver::SectionSolver;
use springing::ship::Ship;
use springing::strip::diffraction::{diffraction_excitation, sectional_diffraction, Encounter};
use springing::strip::HullQuadrature;
use std::path::Path;

fn shipped(name: &str) -> (Ship, DryModes) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("ships")
        .join(name);
    let ship = Ship::from_file(&path).expect("valid");
    let modes = DryModes::new(&ship.structure, &ship.analysis).expect("modes");
    (ship, modes)
}

/// Zero speed, beam seas (β = 90°), Wigley hull, at grid frequencies:
/// E_k^D (Haskind) against ∫ ψ_k f^D_direct dx with f^D_direct the
/// directly solved 2-D diffraction force at every station (Richardson on
/// the same meshes, PCHIP along the hull). Tolerance 1 % of
/// ∫ |ψ_k| |f^D| dx (acceptance).
#[test]
#[allow(clippy::needless_range_loop)]
fn haskind_route_equals_strip_sum_of_direct_diffraction() {
    let (ship, modes) = shipped("wigley.toml");
    let hull = ship.hull.as_ref().expect("hull");
    let water = ship.water;
    let g = water.gravity;
    let omega = vec![0.6, 0.9, 1.2];
    let solver = SectionSolver::default();
    let sections = HullSections::new(hull, &omega, &water, &solver, &|_, _| {}).expect("solves");
    let xs: Vec<f64> = hull.stations.iter().map(|s| s.x).collect();
    let q = HullQuadrature::new(&modes, xs[0], xs[xs.len() - 1], &xs);
    let mut worst = 0.0_f64;
    for &w in &omega {
        let k = w * w / g;
        let e = Encounter {
            omega_wave: w,
            omega_encounter: w,
            wavenumber: k,
            heading: std::f64::consts::FRAC_PI_2,
            speed: 0.0,
            x_mid: 50.0,
            depth: None,
        };
        let haskind = diffraction_excitation(&q, &sections, &e, &water);
        let direct_at_stations: Vec<Complex64> = hull
            .stations
            .iter()
            .map(|s| {
                if s.contour.is_empty() {
                    return Complex64::new(0.0, 0.0);
                }
                let shape = SectionShape::new(s.contour.clone());
                let f = Frequency::Finite(w);
                let coarse = solver.coarse_mesh(&shape, f, &water);
                let d = |m| {
                    beam_sea_heave_excitation(&shape, m, w, &water)
                        .expect("solves")
                        .diffraction_direct
                };
                2.0 * d(&coarse.refined()) - d(&coarse)
            })
            .collect();
        let re = Pchip::new(
            xs.clone(),
            direct_at_stations.iter().map(|v| v.re).collect(),
        );
        let im = Pchip::new(
            xs.clone(),
            direct_at_stations.iter().map(|v| v.im).collect(),
        );
        for r in 0..modes.modes.len() {
            let (mut direct, mut size) = (Complex64::new(0.0, 0.0), 0.0);
            for (i, &x) in q.x.iter().enumerate() {
                let f = Complex64::new(re.at(x), im.at(x));
                direct += q.weight[i] * q.shape[i][r] * f;
                size += q.weight[i] * q.shape[i][r].abs() * f.norm();
            }
            let err = (haskind[r] - direct).norm() / size;
            worst = worst.max(err);
            assert!(
                err < 1e-2,
                "omega {w} mode {r}: {} vs {direct} ({err:.2e})",
                haskind[r]
            );
        }
    }
    eprintln!("Wigley beam seas: Haskind vs direct strip sum, worst {worst:.2e} over 8 modes x 3 frequencies");
}

/// Rigid pitch with speed: E_1^D = (1/arm) ∫ (x − x_G + U/(iω_e)) f^D dx,
/// the STF diffraction moment (pitch ψ₅ = −(x − x_G), E_1 = −E_5/arm).
/// Same f^D on both sides, so 1e-10 relative (rounding only).
#[test]
fn rigid_pitch_diffraction_has_the_stf_speed_factor() {
    let (ship, modes) = shipped("box-barge.toml");
    let hull = ship.hull.as_ref().expect("hull");
    let water = ship.water;
    let g = water.gravity;
    let omega: Vec<f64> = (0..12).map(|i| 0.4 + 0.2 * i as f64).collect();
    let sections = HullSections::new(hull, &omega, &water, &SectionSolver::default(), &|_, _| {})
        .expect("solves");
    let q = HullQuadrature::new(&modes, 0.0, 100.0, &[]);
    let (w0, u, beta) = (0.9_f64, 5.0, 150.0_f64.to_radians());
    let k = w0 * w0 / g;
    let e = Encounter {
        omega_wave: w0,
        omega_encounter: w0 - k * u * beta.cos(),
        wavenumber: k,
        heading: beta,
        speed: u,
        x_mid: 50.0,
        depth: None,
    };
    let engine = diffraction_excitation(&q, &sections, &e, &water);
    let f = sectional_diffraction(&q, &sections, &e, &water);
    let (xg, arm) = (
        modes.centre_of_gravity,
        modes.x()[modes.x().len() - 1] - modes.centre_of_gravity,
    );
    let stf: Complex64 =
        q.x.iter()
            .zip(&q.weight)
            .zip(&f)
            .map(|((x, w), fd)| w * (x - xg + u / (Complex64::i() * e.omega_encounter)) * fd)
            .sum::<Complex64>()
            / arm;
    assert!(
        (engine[1] - stf).norm() <= 1e-10 * stf.norm(),
        "{} vs {stf}",
        engine[1]
    );
    // Heave is ∫ f^D (no speed factor: ψ₀' = 0).
    let heave: Complex64 = q.weight.iter().zip(&f).map(|(w, fd)| w * fd).sum();
    assert!((engine[0] - heave).norm() <= 1e-10 * heave.norm());
}

/// Route 2 (relative motion with the Smith mean depth) approaches route 1
/// (sectional Haskind) as the waves get long (zero speed, beam seas,
/// heave of the Wigley hull): the relative gap must fall monotonically
/// with ω and be below 5 % at the longest waves.
#[test]
fn relative_motion_route_approaches_haskind_in_long_waves() {
    use springing::strip::diffraction::relative_motion_diffraction_excitation;
    use springing::strip::tabulated::TabulatedSections;
    let (ship, modes) = shipped("wigley.toml");
    let hull = ship.hull.as_ref().expect("hull");
    let water = ship.water;
    let g = water.gravity;
    let omega = vec![0.2, 0.4, 0.8, 1.2];
    let sections = HullSections::new(hull, &omega, &water, &SectionSolver::default(), &|_, _| {})
        .expect("solves");
    let table = TabulatedSections::new(&sections);
    let xs: Vec<f64> = hull.stations.iter().map(|s| s.x).collect();
    let q = HullQuadrature::new(&modes, xs[0], xs[xs.len() - 1], &xs);
    let gaps: Vec<f64> = omega
        .iter()
        .map(|&w| {
            let e = Encounter {
                omega_wave: w,
                omega_encounter: w,
                wavenumber: w * w / g,
                heading: std::f64::consts::FRAC_PI_2,
                speed: 0.0,
                x_mid: 50.0,
                depth: None,
            };
            let r1 = diffraction_excitation(&q, &sections, &e, &water)[0];
            let r2 = relative_motion_diffraction_excitation(&q, hull, &table, &e)[0];
            (r1 - r2).norm() / r1.norm()
        })
        .collect();
    eprintln!("route 2 vs route 1 (heave), omega {omega:?}: relative gap {gaps:?}");
    assert!(gaps.windows(2).all(|w| w[0] < w[1]), "{gaps:?}");
    assert!(gaps[0] < 0.05, "{gaps:?}");
}
