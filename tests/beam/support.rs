//! Builders of test ships (through the real TOML parser) and helpers.

use springing::beam::DryModes;
use springing::ship::Ship;
use std::path::Path;

/// Distribution rows for a ship file: (x, m, I_y, EI, kGA) per station.
pub type Rows = Vec<[f64; 5]>;

/// A ship file with the given stations, point masses (x, mass, J) and settings.
pub fn ship_toml(
    length: f64,
    rows: &Rows,
    points: &[[f64; 3]],
    elements: usize,
    modes: usize,
) -> String {
    let col = |k: usize| {
        rows.iter()
            .map(|r| format!("{:e}", r[k]))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut s = format!(
        "[ship]\nname = \"test beam\"\nlength_pp = {length:e}\nwater_density = 1000.0\n\n\
         [structure]\nx = [{}]\nmass_per_length = [{}]\nrotary_inertia_per_length = [{}]\n\
         bending_stiffness = [{}]\nshear_stiffness = [{}]\n",
        col(0),
        col(1),
        col(2),
        col(3),
        col(4)
    );
    for p in points {
        s += &format!(
            "\n[[structure.point_mass]]\nx = {:e}\nmass = {:e}\nrotary_inertia = {:e}\n",
            p[0], p[1], p[2]
        );
    }
    s += &format!("\n[analysis]\nelements = {elements}\nflexible_modes = {modes}\n");
    s
}

/// Parses and validates, panicking with the message on failure (tests only).
pub fn ship(text: &str) -> Ship {
    Ship::from_toml(text, Path::new("test.toml")).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

/// Dry modes of a ship.
pub fn modes(ship: &Ship) -> DryModes {
    DryModes::new(&ship.structure, &ship.analysis).unwrap_or_else(|e| panic!("{e}"))
}

/// Uniform beam rows.
pub fn uniform(length: f64, m: f64, iy: f64, ei: f64, kga: f64) -> Rows {
    vec![[0.0, m, iy, ei, kga], [length, m, iy, ei, kga]]
}

/// Flexible-mode frequencies of the dry modes.
pub fn flexible_omegas(d: &DryModes) -> Vec<f64> {
    d.modes.iter().skip(2).map(|m| m.omega).collect()
}

/// Largest relative difference between two lists (equal length asserted).
pub fn max_relative_error(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
    a.iter()
        .zip(b)
        .map(|(x, y)| ((x - y) / y).abs())
        .fold(0.0, f64::max)
}
