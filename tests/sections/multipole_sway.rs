//! Sway and roll radiation by antisymmetric multipoles
//! (`src/sections/multipole_antisymmetric.rs`), the exact reference for the
//! horizontal problem (docs/theory.md §11) that a panel method is compared
//! with at 1 % (a) and 2 % (b).
//!
//! References, each test stating its own tolerance:
//! - convergence in the number of multipoles N (the solutions converge as
//!   N⁻², the waterline singularity; the extrapolated reference
//!   `sway_roll_multipole_reference` from N = 64 and 128 is checked against
//!   the one from N = 32 and 64);
//! - closed forms for the semicircle: n₄ ≡ 0 (roll about the centre), the
//!   low-frequency limit a22 → ρπR²/2 (the double body, a circle, in
//!   unbounded fluid, half of ρπR²) and the infinite-frequency limit
//!   a22(∞) = 2ρR²/π (module doc: Σ_{n even} 4/(π(n²−1)) r⁻ⁿ sin nθ);
//! - the energy relation b = ρω Re(C_k C̄_j) against the pressure's b;
//! - Vugts' (1968) theoretical sway curves for the semicircle, digitised
//!   (tests/data/semicircle_sway_vugts1968.csv, with its provenance);
//! - reciprocity a24 = a42, b24 = b42 on Lewis forms near a rectangle.
//!
//! Measured (this file's eprintln output, release build, 2 cores): one solve
//! takes ≈4 ms at N = 32, ≈25 ms at N = 64, ≈0.12 s at N = 128.

use super::support::*;
use springing::sections::conformal::ConformalMap;
use springing::sections::lewis::LewisForm;
use springing::sections::multipole_antisymmetric::*;
use std::f64::consts::PI;

const TABLE: &str = include_str!("../data/semicircle_sway_vugts1968.csv");

/// ρπR²/2 for R = 1.
fn half_circle_mass() -> f64 {
    RHO * PI / 2.0
}

/// ω for a given K R (R = 1).
fn omega_kr(kr: f64) -> f64 {
    (kr * G).sqrt()
}

/// Relative difference of a and of b (b relative to |ωa − ib|, as the heave
/// comparisons: b itself vanishes at both ends of the range).
fn sway_differences(x: &MultipoleSwayRoll, y: &MultipoleSwayRoll, omega: f64) -> (f64, f64) {
    let scale = (omega * y.added_mass[SWAY][SWAY]).hypot(y.damping[SWAY][SWAY]);
    (
        (x.added_mass[SWAY][SWAY] - y.added_mass[SWAY][SWAY]).abs() / y.added_mass[SWAY][SWAY],
        (x.damping[SWAY][SWAY] - y.damping[SWAY][SWAY]).abs() / scale,
    )
}

/// The roll normal n₄ = y n_z − z n_y vanishes on a circle about its
/// centre, so every roll coefficient must vanish (to round-off: the
/// right-hand side is ≈1e-16 and so is the solution; tolerance 1e-10 of
/// ρR³, the scale of a24).
#[test]
fn semicircle_roll_about_its_centre_vanishes() {
    let (form, _) = semicircle();
    for kr in [0.1, 1.0, 5.0] {
        let c = sway_roll_multipole(&form, omega_kr(kr), &WATER, 32);
        for (j, k) in [(SWAY, ROLL), (ROLL, SWAY), (ROLL, ROLL)] {
            assert!(c.added_mass[j][k].abs() < 1e-10 * RHO, "KR {kr}: {c:?}");
            assert!(c.damping[j][k].abs() < 1e-10 * RHO, "KR {kr}: {c:?}");
        }
        assert!(c.wave_amplitude_ratio[ROLL] < 1e-12, "KR {kr}: {c:?}");
    }
    let c = sway_roll_multipole_infinite_frequency(&form, &WATER, 32);
    assert!(
        c.added_mass[ROLL][ROLL].abs() < 1e-10 * RHO
            && c.added_mass[SWAY][ROLL].abs() < 1e-10 * RHO
    );
}

/// The convergence study. Tolerance: the extrapolated reference from
/// N = (64, 128) and from N = (32, 64) agree to 1e-5 (a relative, b
/// relative to |ωa − ib|), over K R 0.1 … 5; the raw 128-term solution is
/// within 3e-5 of the reference. Measured (K R = 1): a22 differences
/// between N = 16/32/64/128 of 3.2e-5, 8.4e-6, 2.2e-6 relative (the N⁻²
/// law, ratio ≈ 4), the two extrapolations 2.4e-7 apart.
#[test]
fn semicircle_sway_converges_in_the_number_of_terms() {
    let (form, _) = semicircle();
    let half = half_circle_mass();
    for kr in [0.1, 0.5, 1.0, 2.0, 5.0] {
        let omega = omega_kr(kr);
        let solves: Vec<(usize, MultipoleSwayRoll)> = [8, 16, 32, 64, 128]
            .iter()
            .map(|&n| (n, sway_roll_multipole(&form, omega, &WATER, n)))
            .collect();
        for (n, c) in &solves {
            eprintln!(
                "semicircle K R {kr}, N {n:3}: a22/(rho pi R^2/2) {:.9}  b22 sqrt(R/g)/(rho pi R^2/2) {:.9}  residual {:.1e}",
                c.added_mass[SWAY][SWAY] / half,
                c.damping[SWAY][SWAY] / half / G.sqrt(),
                c.residual
            );
        }
        let reference = sway_roll_multipole_reference(&form, omega, &WATER);
        // The extrapolation from one doubling lower.
        let (c32, c64) = (&solves[2].1, &solves[3].1);
        let lower = |x: f64, y: f64| y + (y - x) / 3.0;
        let mut check = *c64;
        check.added_mass[SWAY][SWAY] =
            lower(c32.added_mass[SWAY][SWAY], c64.added_mass[SWAY][SWAY]);
        check.damping[SWAY][SWAY] = lower(c32.damping[SWAY][SWAY], c64.damping[SWAY][SWAY]);
        let (da, db) = sway_differences(&check, &reference, omega);
        let (ra, rb) = sway_differences(&solves[4].1, &reference, omega);
        eprintln!(
            "semicircle K R {kr}: reference a22 {:.8} b22 {:.8}; extrapolations apart a {da:.1e} b {db:.1e}; N = 128 off by a {ra:.1e} b {rb:.1e}",
            reference.added_mass[SWAY][SWAY] / half,
            reference.damping[SWAY][SWAY] / half / G.sqrt(),
        );
        assert!(da < 1e-5 && db < 1e-5, "K R {kr}: {da} {db}");
        assert!(ra < 3e-5 && rb < 3e-5, "K R {kr}: {ra} {rb}");
    }
}

/// ω → 0: the free surface becomes a rigid wall (φ_z = 0), the problem the
/// double body (a circle) in sway in unbounded fluid, a22 → ρπR²/2, b → 0.
/// Tolerance: a22 within 2e-4 at K R = 1e-4 and 3e-5 at 1e-5 (the
/// approach is linear in K R: measured 1.27e-4 and 1.27e-5).
/// ω → ∞: a22(∞) = 2ρR²/π (closed form, module doc) by the infinite-
/// frequency solution, to 2e-6 extrapolated (1.1e-5 at N = 128, the N⁻²
/// truncation of the exact series); and the finite-frequency a22 tends to
/// it: the gap shrinks as 1/(K R) (measured 0.21, 1.9e-2, 2.0e-3 at K R =
/// 10, 100, 1000) and is below 1 % at K R = 1e3.
#[test]
fn semicircle_sway_limits() {
    let (form, _) = semicircle();
    let half = half_circle_mass();
    for (kr, tol) in [(1e-4, 2e-4), (1e-5, 3e-5)] {
        let c = sway_roll_multipole(&form, omega_kr(kr), &WATER, 32);
        let e = (c.added_mass[SWAY][SWAY] / half - 1.0).abs();
        eprintln!(
            "K R {kr:e}: a22/(rho pi R^2/2) − 1 = {e:.2e}, b22 {:.2e}",
            c.damping[SWAY][SWAY]
        );
        assert!(e < tol, "{kr}: {e}");
        assert!(c.damping[SWAY][SWAY] < 1e-6 * omega_kr(kr) * c.added_mass[SWAY][SWAY]);
    }
    let exact = 2.0 * RHO / PI;
    let infinite = sway_roll_multipole_infinite_frequency_reference(&form, &WATER);
    let raw = sway_roll_multipole_infinite_frequency(&form, &WATER, 128);
    let e_ref = (infinite.added_mass[SWAY][SWAY] / exact - 1.0).abs();
    let e_raw = (raw.added_mass[SWAY][SWAY] / exact - 1.0).abs();
    eprintln!("a22(inf): extrapolated off by {e_ref:.1e}, N = 128 by {e_raw:.1e}");
    assert!(e_ref < 2e-6 && e_raw < 2e-5, "{e_ref} {e_raw}");
    let mut previous = f64::INFINITY;
    for kr in [10.0, 100.0, 1000.0] {
        let c = sway_roll_multipole(&form, omega_kr(kr), &WATER, 64);
        let gap = (c.added_mass[SWAY][SWAY] / exact - 1.0).abs();
        eprintln!("K R {kr}: a22/a22(inf) − 1 = {gap:.2e}");
        assert!(gap < previous, "{kr}: {gap}");
        previous = gap;
    }
    assert!(previous < 1e-2, "{previous}");
}

/// The energy relation: damping from the radiated waves against the
/// pressure's, relative to |ωa − ib|. Tolerance 1e-5 for the reference
/// values (measured ≤ 2.4e-7 up to K R = 5).
#[test]
fn semicircle_sway_energy_relation() {
    let (form, _) = semicircle();
    for kr in [0.05, 0.3, 1.0, 2.0, 5.0] {
        let omega = omega_kr(kr);
        let c = sway_roll_multipole_reference(&form, omega, &WATER);
        let scale = (omega * c.added_mass[SWAY][SWAY]).hypot(c.damping[SWAY][SWAY]);
        let e = (c.damping[SWAY][SWAY] - c.damping_far_field[SWAY][SWAY]).abs() / scale;
        eprintln!("K R {kr}: energy relation off by {e:.1e}");
        assert!(e < 1e-5, "{kr}: {e}");
        // And |A|² = ω³ b/(ρ g²).
        let wave = (c.damping_far_field[SWAY][SWAY] * omega.powi(3) / (RHO * G * G)).sqrt();
        assert!((wave / c.wave_amplitude_ratio[SWAY] - 1.0).abs() < 1e-5);
    }
}

/// Vugts' (1968) theoretical curves (digitised): tolerance the reading
/// accuracy of a printed figure, 0.015 (a, b) or 0.02 (wave) in the
/// table's normalised units, plus 0.01 in ω√(R/g) times the local slope.
/// Measured: the worst points use 0.45 (a), 0.26 (b) and 0.30 (wave) of
/// it, 32 multipoles (converged to 1e-5, far below the reading error).
#[test]
fn semicircle_sway_against_vugts_theory() {
    let (form, _) = semicircle();
    let half = half_circle_mass();
    let value = |quantity: &str, w_hat: f64| -> f64 {
        let c = sway_roll_multipole(&form, w_hat * G.sqrt(), &WATER, 32);
        match quantity {
            "added_mass" => c.added_mass[SWAY][SWAY] / half,
            "damping" => c.damping[SWAY][SWAY] / half / G.sqrt(),
            _ => c.wave_amplitude_ratio[SWAY],
        }
    };
    let mut worst: Vec<(String, f64, f64)> = Vec::new();
    for line in TABLE
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("quantity"))
    {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 3, "bad line {line:?}");
        let (quantity, w_hat, read): (&str, f64, f64) = (
            f[0],
            f[1].parse().expect("w_hat"),
            f[2].parse().expect("value"),
        );
        if w_hat < 0.1 {
            continue; // the ω → 0 end, checked in closed form above
        }
        let computed = value(quantity, w_hat);
        let slope = (value(quantity, w_hat + 0.005) - value(quantity, w_hat - 0.005)) / 0.01;
        let reading = if quantity == "wave" { 0.02 } else { 0.015 };
        let tolerance = reading + 0.01 * slope.abs();
        let excess = (computed - read).abs() / tolerance;
        match worst.iter_mut().find(|w| w.0 == quantity) {
            Some(w) if w.2 >= excess => {}
            Some(w) => *w = (quantity.to_string(), w_hat, excess),
            None => worst.push((quantity.to_string(), w_hat, excess)),
        }
        assert!(
            excess <= 1.0,
            "{quantity} at w_hat {w_hat}: computed {computed}, Vugts {read}, tolerance {tolerance}"
        );
    }
    for (q, w, e) in worst {
        eprintln!("Vugts sway {q}: worst at w_hat {w} uses {e:.2} of the tolerance");
    }
}

/// Lewis forms near a rectangle (B/T 2 and 4, σ 0.9 and 0.95 where the
/// form exists): reciprocity a24 = a42, b24 = b42 to 1e-5 of √(a22 a44)
/// (√(b22 b44)) — the convergence level of the extrapolated reference —,
/// the roll coefficients about the origin non-zero, and the energy
/// relation for the whole 2 × 2 damping matrix to 1e-5 (entry jk relative
/// to √(|ωa_jj − ib_jj| |ωa_kk − ib_kk|)).
#[test]
fn lewis_forms_reciprocity_and_roll() {
    for (beam, sigma) in [(2.0, 0.9), (2.0, 0.95), (4.0, 0.9), (4.0, 0.95)] {
        let Some(form) = LewisForm::fit(beam, 1.0, sigma) else {
            eprintln!("B/T {beam} sigma {sigma}: no one-to-one Lewis form");
            continue;
        };
        for nd in [0.1, 0.5, 1.0, 2.0] {
            let omega = omega_for(nd, beam);
            let t = std::time::Instant::now();
            let c = sway_roll_multipole_reference(&form, omega, &WATER);
            let elapsed = t.elapsed().as_secs_f64();
            let (a, b) = (c.added_mass, c.damping);
            let a_scale = (a[SWAY][SWAY] * a[ROLL][ROLL]).abs().sqrt();
            let b_scale = (b[SWAY][SWAY] * b[ROLL][ROLL]).abs().sqrt();
            let ra = (a[SWAY][ROLL] - a[ROLL][SWAY]).abs() / a_scale;
            let rb = (b[SWAY][ROLL] - b[ROLL][SWAY]).abs() / b_scale;
            // Entry jk relative to √(|ωa_jj − ib_jj| |ωa_kk − ib_kk|).
            let size = [SWAY, ROLL].map(|j| (omega * a[j][j]).hypot(b[j][j]));
            let mut energy: f64 = 0.0;
            for j in [SWAY, ROLL] {
                for k in [SWAY, ROLL] {
                    let e =
                        (b[j][k] - c.damping_far_field[j][k]).abs() / (size[j] * size[k]).sqrt();
                    energy = energy.max(e);
                }
            }
            eprintln!(
                "Lewis B/T {beam} sigma {sigma} w^2B/2g {nd}: a22 {:.6e} a24 {:.6e} a42 {:.6e} a44 {:.6e} b22 {:.6e} b24 {:.6e} b44 {:.6e}; reciprocity a {ra:.1e} b {rb:.1e}; energy {energy:.1e}; residual {:.1e}; {elapsed:.3} s",
                a[SWAY][SWAY], a[SWAY][ROLL], a[ROLL][SWAY], a[ROLL][ROLL],
                b[SWAY][SWAY], b[SWAY][ROLL], b[ROLL][ROLL], c.residual
            );
            assert!(
                ra < 1e-5 && rb < 1e-5,
                "B/T {beam} sigma {sigma} {nd}: {ra} {rb}"
            );
            assert!(energy < 1e-5, "B/T {beam} sigma {sigma} {nd}: {energy}");
            assert!(a[ROLL][ROLL] > 0.0 && b[ROLL][ROLL] > 0.0);
            assert!(a[SWAY][ROLL].abs() > 1e-3 * a_scale && b[SWAY][ROLL].abs() > 1e-3 * b_scale);
        }
        let infinite = sway_roll_multipole_infinite_frequency_reference(&form, &WATER);
        let a = infinite.added_mass;
        let r = (a[SWAY][ROLL] - a[ROLL][SWAY]).abs() / (a[SWAY][SWAY] * a[ROLL][ROLL]).sqrt();
        eprintln!(
            "Lewis B/T {beam} sigma {sigma} at infinite frequency: a {a:?}, reciprocity {r:.1e}"
        );
        assert!(r < 1e-5, "{r}");
    }
}

/// A rectangle-like close-fit map (10 parameters fitted to the box B/T = 2)
/// solves the same way; its polygon for a panel method is
/// `section_polygon` (keel → waterline, y ≥ 0). Checks: reciprocity and
/// energy relation to 1e-4 (the sharper map converges more slowly,
/// printed), roll coefficients about the origin and about the keel
/// related by `about_roll_axis`.
#[test]
fn rectangle_like_map_and_roll_axis_shift() {
    let rectangle = [[0.0, -1.0], [1.0, -1.0], [1.0, 0.0]];
    let map = ConformalMap::fit(&rectangle, 10).expect("fits");
    let polygon = section_polygon(&map, 64);
    let points = polygon.points();
    assert_eq!(points.len(), 65);
    assert!(points[0][0] == 0.0 && points[64][1] == 0.0 && points[0][1] < -0.9);
    let omega = omega_for(1.0, 2.0);
    for n in [32, 64, 128] {
        let c = sway_roll_multipole(&map, omega, &WATER, n);
        eprintln!(
            "rectangle-like map, N {n}: a22 {:.6e} a24 {:.6e} a42 {:.6e} a44 {:.6e} b22 {:.6e} residual {:.1e}",
            c.added_mass[SWAY][SWAY], c.added_mass[SWAY][ROLL], c.added_mass[ROLL][SWAY],
            c.added_mass[ROLL][ROLL], c.damping[SWAY][SWAY], c.residual
        );
    }
    let c = sway_roll_multipole_reference(&map, omega, &WATER);
    let (a, b) = (c.added_mass, c.damping);
    let ra = (a[SWAY][ROLL] - a[ROLL][SWAY]).abs() / (a[SWAY][SWAY] * a[ROLL][ROLL]).sqrt();
    let rb = (b[SWAY][ROLL] - b[ROLL][SWAY]).abs() / (b[SWAY][SWAY] * b[ROLL][ROLL]).sqrt();
    let scale = (omega * a[SWAY][SWAY]).hypot(b[SWAY][SWAY]);
    let energy = (b[SWAY][SWAY] - c.damping_far_field[SWAY][SWAY]).abs() / scale;
    eprintln!("rectangle-like map: reciprocity a {ra:.1e} b {rb:.1e}, energy {energy:.1e}");
    assert!(
        ra < 1e-4 && rb < 1e-4 && energy < 1e-4,
        "{ra} {rb} {energy}"
    );
    // Roll about the keel (0, −T): n₄′ = n₄ − T n_y.
    let keel = c.about_roll_axis(-1.0);
    let a44 = a[ROLL][ROLL] - (a[SWAY][ROLL] + a[ROLL][SWAY]) + a[SWAY][SWAY];
    assert!((keel.added_mass[ROLL][ROLL] - a44).abs() < 1e-12 * a44.abs());
    assert!((keel.added_mass[SWAY][ROLL] - (a[SWAY][ROLL] - a[SWAY][SWAY])).abs() < 1e-9 * RHO);
}
