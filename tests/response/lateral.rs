//! The lateral problem of the shipped box barge (docs/theory.md §11): the
//! Froude–Krylov excitation of a box in oblique seas in closed form and its
//! long-wave limits, no lateral force in head seas, and the beam-sea roll
//! resonance at the natural roll frequency of the file's GM and inertia.

use super::support::box_barge;
use num_complex::Complex64;
use springing::assessment::lateral::{lateral_model, lateral_modes, lateral_sections};
use springing::beam::lateral::LateralKind;
use springing::beam::lateral::LateralModes;
use springing::response::lateral::LateralResponseModel;
use springing::sections::radiation::Frequency;
use springing::sections::solver::SectionSolver;
use springing::sections::sway_roll_hull::SwayRollHull;
use springing::ship::Ship;
use springing::strip::diffraction::Encounter;
use std::f64::consts::PI;

/// The barge (100 × 10 × 2.5 m, KG = T so the roll axis is the waterline
/// centre), its lateral modes and sections on `grid`.
fn barge(grid: &[f64]) -> (Ship, LateralModes, SwayRollHull) {
    let ship = box_barge(2, 1.0);
    let modes = lateral_modes(&ship)
        .expect("modes")
        .expect("horizontal data");
    let sections = lateral_sections(&ship, grid, &SectionSolver::default()).expect("sections");
    (ship, modes, sections)
}

fn model<'a>(
    ship: &Ship,
    modes: &'a LateralModes,
    sections: &'a SwayRollHull,
) -> LateralResponseModel<'a> {
    lateral_model(ship, modes, sections, &[50.0])
        .expect("model")
        .expect("positive roll restoring")
}

fn wave(ship: &Ship, omega: f64, heading: f64, speed: f64) -> Encounter {
    let k = omega * omega / ship.water.gravity;
    Encounter {
        omega_wave: omega,
        omega_encounter: omega - k * speed * heading.cos(),
        wavenumber: k,
        heading,
        speed,
        x_mid: 0.5 * ship.length_pp,
        depth: None,
    }
}

fn grid() -> Vec<f64> {
    (0..24).map(|i| 0.15 + 0.12 * i as f64).collect()
}

/// Rigid sway, yaw and roll of the box in oblique seas against the closed
/// form ρ g F_j ∫ u e^{−ik(x − x_m) cos β} dx with the rectangle's
/// F₂ = 2i sin(ab)(1 − e^{−kT})/k and F₄ (docs/theory.md §11.2, b = B/2,
/// a = k sin β). The barge's modes are exactly u = [1, 0], [(x − x_G)/50, 0]
/// and [0, 1] (KG = T and e = 0), the section data are constant along the
/// hull and the phase is integrated by Gauss points: 1e-9.
#[test]
fn froude_krylov_of_the_box_in_oblique_seas() {
    let (ship, modes, sections) = barge(&grid());
    let m = model(&ship, &modes, &sections);
    let kinds: Vec<LateralKind> = modes.modes().iter().map(|m| m.kind).collect();
    assert_eq!(
        &kinds[..3],
        &[LateralKind::Sway, LateralKind::Yaw, LateralKind::Roll]
    );
    let rho_g = ship.water.density * ship.water.gravity;
    let (l, b, t) = (100.0, 5.0, 2.5);
    for (omega, beta_deg) in [
        (0.4, 150.0),
        (0.9, 120.0),
        (1.3, 60.0),
        (2.0, 30.0),
        (0.7, 90.0),
    ] {
        let beta: f64 = f64::to_radians(beta_deg);
        let e = wave(&ship, omega, beta, 0.0);
        let (k, a) = (e.wavenumber, e.wavenumber * beta.sin());
        let i = Complex64::new(0.0, 1.0);
        let f2 = 2.0 * i * (a * b).sin() * (1.0 - (-k * t).exp()) / k;
        let f4 = 2.0
            * i
            * (-(-k * t).exp() * ((a * b).sin() / (a * a) - b * (a * b).cos() / a)
                - (a * b).sin() * ((-k * t).exp() * (t / k + 1.0 / (k * k)) - 1.0 / (k * k)));
        let kc = k * beta.cos();
        let c = 0.5 * l;
        let (mean, first) = if kc.abs() < 1e-12 {
            (l, Complex64::new(0.0, 0.0))
        } else {
            (
                2.0 * (kc * c).sin() / kc,
                -i * 2.0 * ((kc * c).sin() - kc * c * (kc * c).cos()) / (kc * kc),
            )
        };
        let want = [rho_g * f2 * mean, rho_g * f2 * first / c, rho_g * f4 * mean];
        let (fk, _) = m.strip.excitation(&e);
        let scale = want.iter().map(|w| w.norm()).fold(0.0, f64::max);
        for (j, w) in want.iter().enumerate() {
            // Relative to the wave's largest (yaw vanishes in beam seas).
            let err = (fk[j] - w).norm() / w.norm().max(1e-3 * scale);
            assert!(
                err < 1e-9,
                "mode {j}, omega {omega}, beta {beta_deg}: {} vs {w} ({err:e})",
                fk[j]
            );
        }
    }
}

/// Long waves: the sway force tends to ρ g A L times the wave slope's
/// i k sin β, and the roll moment to the hydrostatic roll restoring
/// ρ g ∫ (B³/12 + A z_B) dx times the slope of the water surface −i k sin β
/// (the body sees the inclined hydrostatic field); k T = 2.5e-4 here, so
/// 1e-3 covers the O(kT) terms.
#[test]
fn long_wave_limits_of_the_lateral_excitation() {
    let (ship, modes, sections) = barge(&grid());
    let m = model(&ship, &modes, &sections);
    let rho_g = ship.water.density * ship.water.gravity;
    let beta = 120f64.to_radians();
    let omega = (1e-4 * ship.water.gravity).sqrt();
    let e = wave(&ship, omega, beta, 0.0);
    let slope = Complex64::new(0.0, -e.wavenumber * beta.sin());
    let (fk, _) = m.strip.excitation(&e);
    let sway = fk[0] / (-slope * rho_g);
    let roll = fk[2] / (slope * rho_g);
    let (area, restoring) = (25.0 * 100.0, (1000.0 / 12.0 - 25.0 * 1.25) * 100.0);
    assert!(
        (sway.re / area - 1.0).abs() < 1e-3 && sway.im.abs() < 1e-3 * area,
        "{sway}"
    );
    assert!(
        (roll.re / restoring - 1.0).abs() < 1e-3 && roll.im.abs() < 1e-3 * restoring,
        "{roll}"
    );
    // And the model's hydrostatic roll restoring is that of GM:
    // ρ g ∇ GM = ρ g (∫ (B³/12 + A z_B) dx − ∇ z_G), z_G = 0.
    let c = m.strip.restoring[(2, 2)];
    assert!((c / (rho_g * restoring) - 1.0).abs() < 1e-9, "{c}");
}

/// Head seas: a port–starboard symmetric hull feels no lateral force
/// (the odd part of the wave vanishes), so every lateral excitation is
/// zero to rounding (the wave's sin β = sin π ≈ 1.2e-16): 1e-12 of the
/// same wave's excitation at 150°.
#[test]
fn head_seas_have_no_lateral_excitation() {
    let (ship, modes, sections) = barge(&grid());
    let m = model(&ship, &modes, &sections);
    for speed in [0.0, 5.0] {
        for omega in [0.5, 1.0, 1.8] {
            let head = wave(&ship, omega, PI, speed);
            let oblique = wave(&ship, omega, 150f64.to_radians(), speed);
            let (fk, d) = m.strip.excitation(&head);
            let (fk2, d2) = m.strip.excitation(&oblique);
            let scale = fk2.iter().chain(&d2).map(|v| v.norm()).fold(0.0, f64::max);
            let worst = fk.iter().chain(&d).map(|v| v.norm()).fold(0.0, f64::max);
            assert!(
                worst <= 1e-12 * scale,
                "omega {omega}, U {speed}: {worst:e} of {scale:e}"
            );
            let r = m.frequency(&head).expect("solves");
            assert!(r.coordinates.iter().all(|v| v.norm() == 0.0));
        }
    }
}

/// Beam seas at rest: the roll RAO peaks at the natural roll frequency of
/// the file's GM and inertia. The reference is independent of the lateral
/// strip model: GM = KB + BM − KG = T/2 + B²/(12T) − KG by hand,
/// C = ρ g ∇ GM, I = ∫ i_x dx, and the rectangle's own sway–roll
/// coefficients from the section solver; with sway free (no restoring)
/// ω_φ² = C / (I + A₄₄ − A₂₄²/(M + A₂₂)) at ω_φ (fixed point). The wet
/// roll mode matches it within 1e-4 (measured 1e-5: the flexible modes
/// barely couple); the RAO peak on a 0.2 % grid within 1 % (measured
/// −0.6 %: the peak moves with the excitation's own frequency dependence
/// and the damping, 5 % + potential).
#[test]
fn beam_sea_roll_resonance_at_the_natural_roll_frequency() {
    let (ship, modes, sections) = barge(&grid());
    let m = model(&ship, &modes, &sections);
    let (rho, g) = (ship.water.density, ship.water.gravity);
    let (l, beam, t, kg) = (100.0, 10.0, 2.5, 2.5);
    let volume = l * beam * t;
    let gm = t / 2.0 + beam * beam / (12.0 * t) - kg;
    let c = rho * g * volume * gm;
    let inertia = 306250.0 * l;
    let mass = 25000.0 * l;
    let rectangle = springing::sections::geometry::SectionShape::new(vec![
        [0.0, -t],
        [0.5 * beam, -t],
        [0.5 * beam, 0.0],
    ]);
    let solver = SectionSolver::default();
    let mut w = (c / inertia).sqrt();
    for _ in 0..40 {
        let s = solver
            .sway_roll(&rectangle, Frequency::Finite(w), &ship.water)
            .expect("solves");
        let a = s.added_mass;
        let effective = inertia + l * a.m44 - (l * a.m24).powi(2) / (mass + l * a.m22);
        w = (c / effective).sqrt();
    }
    let wet = m
        .wet
        .iter()
        .find(|x| x.kind == LateralKind::Roll)
        .expect("wet roll");
    eprintln!(
        "roll: GM {gm:.4} m, reference {w:.5} rad/s, wet roll {:.5}, model's uncoupled {:.5}",
        wet.omega, m.roll.natural_frequency
    );
    assert!(
        (wet.omega / w - 1.0).abs() < 1e-4,
        "wet roll {} vs {w}",
        wet.omega
    );
    let (peak, at) = (0..400)
        .map(|i| 0.6 * w + 0.002 * w * i as f64)
        .map(|omega| {
            let r = m
                .frequency(&wave(&ship, omega, 0.5 * PI, 0.0))
                .expect("solves");
            (r.coordinates[2].norm(), omega)
        })
        .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a });
    eprintln!(
        "beam-sea roll RAO peak {:.3} deg/m at {at:.5} rad/s",
        peak.to_degrees()
    );
    assert!((at / w - 1.0).abs() < 0.01, "peak at {at} vs {w}");
}

/// The shipped barge's lateral strip model (the Hermite-basis route of
/// the solved sections): A_kl(U) = A_lk(−U), B_kl(U) = B_lk(−U) for every
/// pair of the 9 lateral modes, and symmetric A, B at rest; exact in the
/// formula, 1e-8 of the largest entry allows round-off.
#[test]
fn reciprocity_of_the_barge_under_speed_reversal() {
    let (ship, modes, sections) = barge(&grid());
    let m = model(&ship, &modes, &sections);
    for (omega, speed) in [(0.5, 5.0), (1.4, -3.0), (2.6, 8.0)] {
        let plus = m.strip.radiation(omega, speed);
        let minus = m.strip.radiation(omega, -speed);
        for (p, q) in [
            (&plus.added_mass, &minus.added_mass),
            (&plus.damping, &minus.damping),
        ] {
            let worst = (p - q.transpose()).amax();
            assert!(worst <= 1e-8 * p.amax(), "{worst:e} of {:e}", p.amax());
        }
        let rest = m.strip.radiation(omega, 0.0);
        let asym = (&rest.added_mass - rest.added_mass.transpose()).amax();
        assert!(asym <= 1e-12 * rest.added_mass.amax(), "{asym:e}");
    }
}
