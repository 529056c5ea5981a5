//! Damping and radiated wave at high frequency, relative to themselves:
//! the springing range of a Great Lakes carrier, ω²B/(2g) ≈ 6, where b is
//! a few thousandths of ω a. The other comparisons (multipole.rs) measure
//! b against |ωa − ib| as the tables do, which at this frequency
//! hides errors of several per cent in b itself — and in |A_w|, to which
//! the wave excitation is tied by the Haskind relation.
//!
//! The radiated wave comes from the top 1/K of the section (the potential
//! varies as e^{Kz}), where the body meets the free surface. Measured on
//! the full Lewis form (B/T 3.5, σ 0.95) as a 64-chord polygon (64 + 128
//! body panels), against 48 multipoles (converged in b to 4e-5 from 48 to
//! 64 terms), at ω²B/(2g) = 3 / 6:
//!
//! | body panels | b | \|A_w\| |
//! |---|---|---|
//! | equal (the default) | 6.9e-3 / 4.5e-2 | 5.0e-3 / 3.5e-2 |
//! | graded towards the waterline, p = 2 | 1.1e-3 / 1.2e-2 | 1.5e-3 / 1.3e-2 |
//!
//! and on the same form as a 16-chord polygon at the default panel count
//! +18 % / +12 % at 6 with equal panels, +5.2 % / +3.4 % graded (part of
//! which is the polygon's own departure from the curve). The grading
//! ([`SectionShape::mesh_graded`]) is an option, not yet the default: on
//! the benchmark's 16-chord section it adds a quarter of the panels
//! (every chord stays a panel, the top ones are split), ≈ 1.4× the time.
//!
//! [`SectionShape::mesh_graded`]: springing::sections::geometry::SectionShape::mesh_graded

use super::support::*;
use springing::sections::coefficients::SectionSolver;
use springing::sections::geometry::SectionShape;
use springing::sections::multipole::heave_multipole;
use springing::sections::radiation::Frequency;

/// Relative errors of b and |A_w| (from the multipoles' b by the energy
/// relation) of `solver` on the 64-chord full Lewis form at ω²B/(2g) = `nd`.
fn errors(solver: &SectionSolver, nd: f64) -> (f64, f64) {
    let (form, shape) = lewis(3.5, 1.0, 0.95);
    let omega = omega_for(nd, 3.5);
    let m = heave_multipole(&form, omega, G, RHO, 48);
    let c = solver
        .heave(&shape, Frequency::Finite(omega), G, RHO)
        .expect("solves");
    let a_w = (m.damping * omega.powi(3) / (RHO * G * G)).sqrt();
    (
        (c.damping / m.damping - 1.0).abs(),
        (c.wave_amplitude_ratio / a_w - 1.0).abs(),
    )
}

/// Grading the body panels towards the waterline (p = 2) brings b and
/// |A_w| at the springing frequency within 1.5 % (measured 1.2e-2,
/// 1.3e-2) and at least 2.5× closer than equal panels (measured 3.7×,
/// 2.7×); at ω²B/(2g) = 3 within 0.3 % (measured 1.1e-3, 1.5e-3).
/// The equal-panel errors are asserted below 6 % (measured 4.5e-2,
/// 3.5e-2) so that a change of the default shows here.
#[test]
fn waterline_grading_resolves_the_radiated_wave() {
    let equal = SectionSolver::default();
    let graded = SectionSolver {
        waterline_grading: 2.0,
        ..SectionSolver::default()
    };
    for nd in [3.0, 6.0] {
        let (eb, ea) = errors(&equal, nd);
        let (gb, ga) = errors(&graded, nd);
        eprintln!(
            "w^2B/2g = {nd}: equal panels b {eb:.2e} |A_w| {ea:.2e}; graded b {gb:.2e} |A_w| {ga:.2e}"
        );
        assert!(eb < 6e-2 && ea < 6e-2, "{nd}: {eb} {ea}");
        let tolerance = if nd < 4.0 { 3e-3 } else { 1.5e-2 };
        assert!(gb < tolerance && ga < tolerance, "{nd}: {gb} {ga}");
        assert!(gb < eb / 2.5 && ga < ea / 2.5, "{nd}");
    }
}

/// The graded mesh keeps every vertex as a panel end, equals the equal
/// mesh for p = 1, and on one straight segment has panels shrinking
/// towards the waterline with the last one S/n^p long.
#[test]
fn graded_mesh_geometry() {
    let shape = rectangle(2.0, 1.0);
    assert_eq!(shape.mesh_graded(16, 4, 1.0), shape.mesh(16, 4));
    let mesh = shape.mesh_graded(16, 4, 2.0);
    let ends: Vec<[f64; 2]> = mesh.body.iter().map(|p| p.b).collect();
    for vertex in &shape.points()[1..] {
        assert!(ends.contains(vertex), "{vertex:?}");
    }
    for w in mesh.body.windows(2) {
        assert_eq!(w[0].b, w[1].a);
    }
    let wall = SectionShape::new(vec![[0.0, -1.0], [0.0, -1.0 + 1e-12], [1.0, 0.0]]);
    let s = std::f64::consts::SQRT_2;
    let m = wall.mesh_graded(10, 0, 2.0);
    let lengths: Vec<f64> = m.body.iter().map(|p| p.length()).collect();
    assert!(
        lengths.windows(2).skip(1).all(|w| w[1] < w[0]),
        "{lengths:?}"
    );
    let last = *lengths.last().expect("panels");
    assert!((last / (s / 100.0) - 1.0).abs() < 1e-6, "{last}");
}
