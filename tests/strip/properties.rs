//! Property tests (proptest) on randomly generated valid hulls (issue 7):
//! finite coefficients, B positive semi-definite at zero speed, reciprocity
//! under speed reversal (1e-8; half the cases in finite depth, h/T 1.2 … 4:
//! the forward-speed terms do not depend on the depth, the sectional a and
//! b do), and Froude–Krylov exact for boxes, deep and in finite depth.

use proptest::prelude::*;
use springing::beam::DryModes;
use springing::sections::hull::HullSections;
use springing::sections::solver::SectionSolver;
use springing::ship::{Condition, Ship};
use springing::strip::coefficients::StripModel;
use springing::strip::excitation::froude_krylov_excitation;
use springing::strip::HullQuadrature;
use std::fmt::Write;
use std::path::Path;

/// A floating hull of rectangular sections with half-breadths `half`
/// (m) at equally spaced stations; mass ρ·2bT at the same stations, so it
/// is in equilibrium by construction.
fn hull_ship(length: f64, draft: f64, half: &[f64], ei: f64) -> Ship {
    let n = half.len();
    let xs: Vec<f64> = (0..n).map(|i| length * i as f64 / (n - 1) as f64).collect();
    let list = |f: &dyn Fn(usize) -> f64| {
        (0..n)
            .map(|i| format!("{:.9e}", f(i)))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut t = format!(
        "[ship]\nname = \"random\"\nlength_pp = {length}\nwater_density = 1000.0\n\n[structure]\n\
         x = [{}]\nmass_per_length = [{}]\nrotary_inertia_per_length = [{}]\n\
         bending_stiffness = [{}]\nshear_stiffness = [{}]\n\n\
         [analysis]\nelements = 30\nflexible_modes = 3\nequilibrium_tolerance = 0.05\n\n[hull]\ndraft = {draft}\n",
        list(&|i| xs[i]),
        list(&|i| 2000.0 * half[i] * draft),
        list(&|i| 2000.0 * half[i] * draft * 4.0),
        list(&|_| ei),
        list(&|_| ei / 5.0),
    );
    for (x, b) in xs.iter().zip(half) {
        let _ = write!(
            t,
            "\n[[hull.station]]\nx = {x}\noffsets = [[0.0, 0.0], [{b}, 0.0], [{b}, {}]]\n",
            draft * 1.5
        );
    }
    Ship::from_toml(&t, Path::new("random.toml")).expect("generated hull is valid")
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, .. ProptestConfig::default() })]

    #[test]
    fn random_hulls_have_finite_passive_reciprocal_coefficients(
        length in 60.0f64..200.0,
        draft in 2.0f64..8.0,
        half in proptest::collection::vec(1.0f64..8.0, 6..10),
        log_ei in 10.0f64..12.0,
        depth_ratio in prop_oneof![Just(None), (1.2f64..4.0).prop_map(Some)],
    ) {
        let ship = hull_ship(length, draft, &half, 10f64.powf(log_ei));
        let hull = ship.hull.as_ref().unwrap();
        let modes = DryModes::new(&ship.structure, &ship.analysis).unwrap();
        let depth = match depth_ratio {
            None => springing::water::Depth::Infinite,
            Some(r) => springing::water::Depth::Finite(r * hull.draft),
        };
        let water = springing::water::Water::deep(1000.0, 9.81).with_depth(depth);
        let grid: Vec<f64> = (0..6).map(|i| 0.2 + 0.4 * i as f64).collect();
        let sections = HullSections::new(hull, &grid, &water, &SectionSolver::default(), &|_, _| {}).unwrap();
        let model = StripModel::new(&modes, hull, &sections, &[], None, length, water);
        for w0 in [0.4, 1.0, 1.8] {
            for (u, beta) in [(0.0, 180.0), (5.0, 150.0), (5.0, 45.0)] {
                let c = model.frequency(&Condition::from_knots_and_degrees(u, beta), w0);
                let ok = c.radiation.added_mass.iter().chain(c.radiation.damping.iter()).all(|v| v.is_finite())
                    && c.froude_krylov.iter().chain(&c.diffraction).all(|v| v.re.is_finite() && v.im.is_finite());
                prop_assert!(ok, "non-finite at ω0 {w0}, U {u}, β {beta}");
            }
            // Zero speed: B symmetric positive semi-definite.
            let b = model.radiation(w0, 0.0).damping;
            let scale = b.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            let sym = 0.5 * (&b + b.transpose());
            let min = sym.symmetric_eigen().eigenvalues.min();
            prop_assert!(min >= -1e-9 * scale, "B not PSD: {min} (scale {scale})");
            // Reciprocity at equal ω_e: A_kl(U) = A_lk(−U), B likewise.
            let (p, m) = (model.radiation(w0, 4.0), model.radiation(w0, -4.0));
            let sa = p.added_mass.iter().fold(0.0_f64, |s, v| s.max(v.abs()));
            let sb = p.damping.iter().fold(0.0_f64, |s, v| s.max(v.abs()));
            prop_assert!((&p.added_mass - m.added_mass.transpose()).amax() <= 1e-8 * sa);
            prop_assert!((&p.damping - m.damping.transpose()).amax() <= 1e-8 * sb);
        }
    }

    /// Uniform box of random L, B, T in random waves, in deep water or in
    /// depth h (h/T 1.05 … 10): heave Froude–Krylov force
    /// ρ g f(−T) (2 sin(kB sinβ/2)/(k sinβ)) L sinc(kL cosβ/2), f(−T) = e^{−kT}
    /// deep and cosh k(h − T)/cosh kh with the finite-depth k (1e-8); it
    /// tends to ρ g B L as the waves get long, whatever the depth (within
    /// 1 % once k L < 0.1 and k T < 1e-3).
    #[test]
    fn froude_krylov_is_exact_for_random_boxes(
        length in 40.0f64..250.0,
        beam in 5.0f64..40.0,
        draft in 1.0f64..10.0,
        depth_ratio in prop_oneof![Just(None), (1.05f64..10.0).prop_map(Some)],
        w0 in 0.02f64..2.0,
        beta_deg in 0.0f64..180.0,
    ) {
        let ship = hull_ship(length, draft, &[0.5 * beam; 5], 1e11);
        let hull = ship.hull.as_ref().unwrap();
        let modes = DryModes::new(&ship.structure, &ship.analysis).unwrap();
        let xs: Vec<f64> = hull.stations.iter().map(|s| s.x).collect();
        let q = HullQuadrature::new(&modes, 0.0, length, &xs);
        let (water, h) = match depth_ratio {
            None => (springing::water::Water::deep(1000.0, 9.81), None),
            Some(r) => {
                let h = r * hull.draft;
                let water = springing::water::Water::deep(1000.0, 9.81)
                    .with_depth(springing::water::Depth::Finite(h));
                (water, Some(h))
            }
        };
        let (k, beta) = (water.wave_number(w0), beta_deg.to_radians());
        let e = froude_krylov_excitation(&q, hull, k, beta, 0.5 * length, &water)[0];
        let sinc = |u: f64| if u.abs() < 1e-12 { 1.0 } else { u.sin() / u };
        let across = beam * sinc(0.5 * k * beam * beta.sin());
        let keel = match h {
            None => (-k * hull.draft).exp(),
            Some(h) => (k * (h - hull.draft)).cosh() / (k * h).cosh(),
        };
        let exact = 1000.0 * 9.81 * keel * across * length * sinc(0.5 * k * length * beta.cos());
        let scale = 1000.0 * 9.81 * keel * beam * length;
        prop_assert!((e.re - exact).abs() <= 1e-8 * scale && e.im.abs() <= 1e-8 * scale,
            "{e} vs {exact}");
        if k * length < 0.1 && k * hull.draft < 1e-3 {
            prop_assert!((e.re / (1000.0 * 9.81 * beam * length) - 1.0).abs() < 1e-2, "long waves: {e}");
        }
    }
}
