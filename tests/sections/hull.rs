//! The hull sweep (`HullSections`) reuses work across frequencies: the
//! logarithmic influences of each mesh (`RankineCache`) and, in the strip
//! stage, the Haskind panel weights of each mesh. A mesh is identified by
//! its key (the requested counts and whether it is the refined one), not
//! by the counts of its panels: a coarse mesh of one frequency can
//! have the same counts as the refined mesh of another (here: the
//! 1000-footer's sections up to ω²B/2g = 40, where the wave-resolution
//! rule raises the panel count through a factor of 8). Reference: every
//! station and frequency solved independently, without any cache — equal
//! to 1e-12.

use springing::sections::diffraction::haskind_integral;
use springing::sections::geometry::SectionShape;
use springing::sections::hull::HullSections;
use springing::sections::radiation::Frequency;
use springing::sections::solver::SectionSolver;
use springing::ship::Ship;
use std::path::Path;

/// A shipped 1000-footer (`file` in ships/), its section grid up to
/// ω²B/2g = 40, and its sections solved by the cached hull sweep.
fn great_lakes(file: &str) -> (Ship, Vec<f64>, HullSections) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("ships")
        .join(file);
    let ship = Ship::from_file(&path).expect("shipped file");
    let grid = springing::assessment::section_grid(0.05, 4.95, 32);
    let sections = HullSections::new(
        ship.hull.as_ref().expect("hull"),
        &grid,
        &ship.water,
        &SectionSolver::default(),
        &|_, _| {},
    )
    .expect("solves");
    (ship, grid, sections)
}

#[test]
fn cached_hull_sweep_equals_independent_solves() {
    for file in ["great-lakes-1000ft-ballast.toml", "great-lakes-1000ft.toml"] {
        check_sweep(file);
    }
}

fn check_sweep(file: &str) {
    let (ship, grid, sections) = great_lakes(file);
    let hull = ship.hull.as_ref().expect("hull");
    let solver = SectionSolver::default();
    // The midship station and a bow station (different meshes).
    for s in [3, hull.stations.len() / 2] {
        let shape = SectionShape::new(hull.stations[s].contour.clone());
        for (f, &omega) in grid.iter().enumerate() {
            let alone = solver
                .heave(&shape, Frequency::Finite(omega), &ship.water)
                .expect("solves");
            let swept = &sections.stations[s];
            let scale = alone.added_mass.abs().max(1.0);
            assert!(
                (swept.added_mass[f] - alone.added_mass).abs() <= 1e-12 * scale,
                "{file} station {s}, ω = {omega}: a {} vs {}",
                swept.added_mass[f],
                alone.added_mass
            );
            assert!(
                (swept.damping[f] - alone.damping).abs() <= 1e-12 * scale * omega,
                "{file} station {s}, ω = {omega}: b {} vs {}",
                swept.damping[f],
                alone.damping
            );
        }
    }
}

#[test]
fn haskind_window_equals_the_integral_on_each_mesh() {
    let (ship, grid, sections) = great_lakes("great-lakes-1000ft-ballast.toml");
    let hull = ship.hull.as_ref().expect("hull");
    let solver = SectionSolver::default();
    let shape_of = |s: usize| SectionShape::new(hull.stations[s].contour.clone());
    for s in [3, hull.stations.len() / 2] {
        let shape = shape_of(s);
        let (k, sin_beta) = (0.5, 0.3);
        // The whole grid in one window: every mesh of the sweep meets in one cache.
        let window = sections.haskind_window(s, 0..grid.len(), k, sin_beta);
        for (f, &omega) in grid.iter().enumerate() {
            let solution = solver
                .heave_solutions(&shape, Frequency::Finite(omega), &ship.water)
                .expect("solves");
            let expected =
                solution.combine(|r, m| haskind_integral(m, &r.potential, k, sin_beta, None));
            assert!(
                (window[f] - expected).norm() <= 1e-10 * expected.norm().max(1e-30),
                "station {s}, ω = {omega}: {} vs {expected}",
                window[f]
            );
        }
    }
}
