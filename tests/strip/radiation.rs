//! Generalized radiation (`src/strip/radiation.rs`): reduction to the
//! Salvesen–Tuck–Faltinsen coefficients, reciprocity, and zero-speed
//! symmetry and passivity.

use super::support::*;
use springing::strip::radiation::GeneralizedRadiation;
use springing::strip::HullQuadrature;

/// STF (1970) heave–pitch coefficients without transom terms, with pitch
/// η5 positive bow down about x_G (ψ₅ = −(x − x_G)), x̃ = x − x_G:
/// A33 = ∫a, B33 = ∫b, A35 = −∫x̃a − (U/ω²)B33, B35 = −∫x̃b + U A33,
/// A53 = −∫x̃a + (U/ω²)B33, B53 = −∫x̃b − U A33,
/// A55 = ∫x̃²a + (U²/ω²)A33, B55 = ∫x̃²b + (U²/ω²)B33.
/// The engine's pitch mode is ψ₁ = (x − x_G)/(x_F − x_G) = −ψ₅/arm, so
/// A01 = −A35/arm, A10 = −A53/arm, A11 = A55/arm². Integrals in closed
/// form; tolerance 1e-10 relative (rounding only).
#[test]
fn rigid_modes_reduce_to_salvesen_tuck_faltinsen() {
    let modes = beam(2);
    let s = asymmetric();
    let q = HullQuadrature::new(&modes, s.x0, s.x1, &[]);
    let xg = modes.centre_of_gravity;
    let arm = modes.x()[modes.x().len() - 1] - xg;
    // Shift the polynomial integrals to moments about x_G.
    let m = |c: &[f64; 4], n: i32| match n {
        0 => moment(c, 0, s.x0, s.x1),
        1 => moment(c, 1, s.x0, s.x1) - xg * moment(c, 0, s.x0, s.x1),
        _ => {
            moment(c, 2, s.x0, s.x1) - 2.0 * xg * moment(c, 1, s.x0, s.x1)
                + xg * xg * moment(c, 0, s.x0, s.x1)
        }
    };
    for (omega, u) in [(0.7, 0.0), (0.7, 7.2), (1.9, -4.0)] {
        let r = GeneralizedRadiation::new(&q, &s, omega, u);
        let (a33, b33) = (m(&s.a, 0), m(&s.b, 0));
        let w2 = omega * omega;
        let stf_a = [
            [a33, -(-m(&s.a, 1) - u / w2 * b33) / arm],
            [
                -(-m(&s.a, 1) + u / w2 * b33) / arm,
                (m(&s.a, 2) + u * u / w2 * a33) / (arm * arm),
            ],
        ];
        let stf_b = [
            [b33, -(-m(&s.b, 1) + u * a33) / arm],
            [
                -(-m(&s.b, 1) - u * a33) / arm,
                (m(&s.b, 2) + u * u / w2 * b33) / (arm * arm),
            ],
        ];
        for k in 0..2 {
            for l in 0..2 {
                let (ea, eb) = (r.added_mass[(k, l)], r.damping[(k, l)]);
                let scale_a = stf_a[0][0].abs().max(stf_a[1][1].abs() * arm * arm);
                let scale_b = stf_b[0][0].abs().max(stf_b[1][1].abs() * arm * arm);
                assert!(
                    (ea - stf_a[k][l]).abs() <= 1e-10 * scale_a,
                    "A{k}{l} at U={u}: {ea} vs {}",
                    stf_a[k][l]
                );
                assert!(
                    (eb - stf_b[k][l]).abs() <= 1e-10 * scale_b,
                    "B{k}{l} at U={u}: {eb} vs {}",
                    stf_b[k][l]
                );
            }
        }
    }
}

/// A_kl(U) = A_lk(−U), B_kl(U) = B_lk(−U) for every pair of six modes
/// (rigid + four flexible) of a fore–aft asymmetric ship: 1e-12 relative
/// (the identity is exact in the discrete sum).
#[test]
fn reciprocity_under_speed_reversal_for_every_mode_pair() {
    let modes = beam(4);
    let s = asymmetric();
    let q = HullQuadrature::new(&modes, s.x0, s.x1, &[]);
    let (plus, minus) = (
        GeneralizedRadiation::new(&q, &s, 1.3, 6.0),
        GeneralizedRadiation::new(&q, &s, 1.3, -6.0),
    );
    let scale = plus.added_mass.amax().max(plus.damping.amax());
    let ea = (&plus.added_mass - minus.added_mass.transpose()).amax();
    let eb = (&plus.damping - minus.damping.transpose()).amax();
    assert!(ea <= 1e-12 * scale && eb <= 1e-12 * scale, "{ea} {eb}");
    // Forward speed really couples the modes asymmetrically.
    assert!((&plus.damping - plus.damping.transpose()).amax() > 1e-3 * scale);
}

/// At U = 0, A and B are symmetric and B is positive semi-definite
/// (b ≥ 0 everywhere): smallest eigenvalue ≥ −1e-12 of the largest.
#[test]
fn zero_speed_coefficients_are_symmetric_and_passive() {
    let modes = beam(4);
    let s = asymmetric();
    let q = HullQuadrature::new(&modes, s.x0, s.x1, &[]);
    let r = GeneralizedRadiation::new(&q, &s, 0.9, 0.0);
    let scale = r.damping.amax();
    assert!((&r.added_mass - r.added_mass.transpose()).amax() <= 1e-12 * r.added_mass.amax());
    assert!((&r.damping - r.damping.transpose()).amax() <= 1e-12 * scale);
    let eig = nalgebra::SymmetricEigen::new(r.damping.clone());
    let (min, max) = (eig.eigenvalues.min(), eig.eigenvalues.max());
    assert!(min >= -1e-12 * max, "{min} {max}");
}
