//! Shared section shapes and helpers.

use springing::sections::geometry::SectionShape;
use springing::sections::lewis::LewisForm;

pub const G: f64 = 9.81;
pub const RHO: f64 = 1000.0;
/// Fresh water, deep, under G.
pub const WATER: springing::water::Water = springing::water::Water {
    density: RHO,
    gravity: G,
    depth: springing::water::Depth::Infinite,
};

/// Semicircle of radius 1 as a 64-vertex polyline.
pub fn semicircle() -> (LewisForm, SectionShape) {
    lewis(2.0, 1.0, std::f64::consts::FRAC_PI_4)
}

/// Lewis form with its 64-vertex polyline.
pub fn lewis(beam: f64, draft: f64, sigma: f64) -> (LewisForm, SectionShape) {
    lewis_chords(beam, draft, sigma, 64)
}

/// Chords of the half contour that the default solver meshes with exactly
/// its default panel count: every chord end is a panel end, so a polyline
/// of more chords than half the default fine panels is meshed finer than
/// the default ([`SectionSolver::panels`] / 2 = 16 coarse, 32 fine).
///
/// [`SectionSolver::panels`]: springing::sections::solver::SectionSolver::panels
pub const DEFAULT_CHORDS: usize = 16;

/// Lewis form with its polyline of `chords` chords.
pub fn lewis_chords(beam: f64, draft: f64, sigma: f64, chords: usize) -> (LewisForm, SectionShape) {
    let f = LewisForm::fit(beam, draft, sigma).expect("valid Lewis form");
    (f, SectionShape::new(f.contour(chords)))
}

/// Rectangle of beam B and draft T.
pub fn rectangle(beam: f64, draft: f64) -> SectionShape {
    SectionShape::new(vec![[0.0, -draft], [0.5 * beam, -draft], [0.5 * beam, 0.0]])
}

/// ω for a given ω²B/(2g).
pub fn omega_for(nondimensional: f64, beam: f64) -> f64 {
    (nondimensional * 2.0 * G / beam).sqrt()
}

/// The largest departure of a and of b from the cubic through their four
/// neighbours, (−f₋₂ + 4f₋₁ + 4f₊₁ − f₊₂)/6, relative to the value, and
/// where (index into `c`): b only where it exceeds 1e-4 ωa (below, it is
/// the discretisation's noise floor). `omegas` are the frequencies of `c`.
pub fn cubic_departures(
    omegas: &[f64],
    c: &[springing::sections::SectionCoefficients],
) -> [(f64, usize); 2] {
    let mut worst = [(0.0_f64, 0_usize); 2];
    for i in 2..c.len().saturating_sub(2) {
        let floor = 1e-4 * omegas[i] * c[i].added_mass;
        let parts: [fn(&springing::sections::SectionCoefficients) -> f64; 2] =
            [|x| x.added_mass, |x| x.damping];
        for (k, get) in parts.iter().enumerate() {
            let f = |j: usize| get(&c[j]);
            if k == 1 && f(i) < floor {
                continue;
            }
            let cubic = (-f(i - 2) + 4.0 * f(i - 1) + 4.0 * f(i + 1) - f(i + 2)) / 6.0;
            let departure = (f(i) - cubic).abs() / f(i).abs();
            if departure > worst[k].0 {
                worst[k] = (departure, i);
            }
        }
    }
    worst
}
