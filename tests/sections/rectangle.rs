//! Rectangles (B/T = 2 and 4) against an independent method: Ursell–Tasai
//! multipoles on a 16-parameter close-fit conformal map of the rectangle
//! (`src/sections/conformal.rs`), the route by which Porter (1960)
//! computed the rectangle values that Vugts (1968) tabulated and compared
//! with his experiments. The tables themselves could not be retrieved in
//! this workspace; the method that produced them is reproduced instead.
//!
//! Two comparisons over ω²B/(2g) ∈ [0.05, 3]:
//! - on the map's own contour (the same geometry for both methods, a
//!   128-point polygon for the close-fit solver): the two solvers agree to
//!   the 1 % (measured ≤ 1.93e-4);
//! - on the true rectangle (close-fit) against the map (multipoles): the
//!   issue's 3 % (measured ≤ 9.12e-4 at B/T 2, 1.32e-3 at B/T 4), the
//!   remainder being the map's rounded corners: at B/T 2 it falls from
//!   1.38e-2 with 4 map parameters to 2.95e-3 with 8 and 9.12e-4 with 16
//!   (second test).
//!
//! a is compared relative to a, b relative to |ωa − ib| as in
//! `multipole.rs` (b itself vanishes at high frequency).

use super::support::*;
use springing::sections::coefficients::{SectionCoefficients, SectionSolver};
use springing::sections::conformal::ConformalMap;
use springing::sections::multipole::{heave_multipole, MultipoleHeave};
use springing::sections::radiation::Frequency;

/// ω²B/(2g) from 0.05 to 3, nine points, geometric.
fn range() -> Vec<f64> {
    (0..=8).map(|i| 0.05 * 60f64.powf(i as f64 / 8.0)).collect()
}

fn rectangle_contour(beam: f64) -> Vec<[f64; 2]> {
    vec![[0.0, -1.0], [0.5 * beam, -1.0], [0.5 * beam, 0.0]]
}

/// Relative errors (a, b) of `c` against the multipole solution `m`.
fn errors(c: SectionCoefficients, m: MultipoleHeave, omega: f64) -> (f64, f64) {
    let scale = (omega * m.added_mass).hypot(m.damping);
    (
        (c.added_mass - m.added_mass).abs() / m.added_mass,
        (c.damping - m.damping).abs() / scale,
    )
}

/// Worst (a, b) errors over the range of the close-fit solver on the
/// rectangle and on the map's contour, against multipoles on the map of
/// `terms` parameters.
fn worst(beam: f64, terms: usize) -> [(f64, f64); 2] {
    let contour = rectangle_contour(beam);
    let map = ConformalMap::fit(&contour, terms).expect("a one-to-one map");
    let (rectangle, mapped) = (rectangle(beam, 1.0), map.conformal_shape(128));
    let solver = SectionSolver::default();
    let mut worst = [(0.0_f64, 0.0_f64); 2];
    for nd in range() {
        let omega = omega_for(nd, beam);
        let m = heave_multipole(&map, omega, G, RHO, 48);
        for (w, shape) in worst.iter_mut().zip([&rectangle, &mapped]) {
            let c = solver
                .heave(shape, Frequency::Finite(omega), G, RHO)
                .expect("solves");
            let (ea, eb) = errors(c, m, omega);
            *w = (w.0.max(ea), w.1.max(eb));
        }
    }
    worst
}

#[test]
fn rectangles_against_multipoles_on_close_fit_maps() {
    for beam in [2.0, 4.0] {
        let [rect, mapped] = worst(beam, 16);
        eprintln!(
            "rectangle B/T {beam}: vs multipoles on the 16-parameter map a {:.2e} b {:.2e}; \
             on the map's own contour a {:.2e} b {:.2e}",
            rect.0, rect.1, mapped.0, mapped.1
        );
        assert!(mapped.0 < 1e-2 && mapped.1 < 1e-2, "B/T {beam}: {mapped:?}");
        assert!(rect.0 < 3e-2 && rect.1 < 3e-2, "B/T {beam}: {rect:?}");
    }
}

/// The rectangle–map difference is the map's corner rounding: it shrinks
/// as the map gains parameters, while the two solvers keep agreeing on the
/// map's own contour.
#[test]
fn rectangle_gap_closes_with_map_parameters() {
    let gaps: Vec<f64> = [4, 8, 16]
        .iter()
        .map(|&terms| {
            let [rect, _] = worst(2.0, terms);
            rect.0.max(rect.1)
        })
        .collect();
    eprintln!("rectangle B/T 2: gap with 4 / 8 / 16 map parameters {gaps:?}");
    assert!(
        gaps[1] < 0.5 * gaps[0] && gaps[2] < 0.5 * gaps[1],
        "{gaps:?}"
    );
}
