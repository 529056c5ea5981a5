//! Damping and radiated wave at high frequency, relative to themselves.
//! The springing range of a Great Lakes carrier is ω²B/(2g) ≈ 6–7, where
//! b is a few thousandths of ω a or less. The comparisons of multipole.rs
//! measure b against |ωa − ib|, which at those frequencies would hide
//! errors of tens of per cent in b itself — and in |A_w|, to which the
//! wave excitation is tied by the Haskind relation.
//!
//! The radiated wave is formed in the top 1/K of the section; the default
//! body panels are graded towards the waterline for it
//! ([`springing::sections::WaterlineGrading`]). Checked against the independent
//! multipole solution (48 terms, b converged to ≤ 1e-5 against 64) on two
//! sections given as polygons fine enough that the polygon's own
//! departure from the curve does not dominate:
//! - the full Lewis form B/T 3.5, σ 0.95, 64 chords;
//! - the 1000-footer's midship section (B 32 m, T 9.14 m, bilge radius
//!   1.5 m) through a 16-parameter close-fit conformal map (largest
//!   distance to the offsets 9 mm), whose own contour, 64 chords, is
//!   given to the close-fit solver.
//!
//! Measured (b / |A_w|, relative):
//!
//! | section, ω²B/(2g) | equal panels | graded (default) |
//! |---|---|---|
//! | Lewis / midship map, just below the grading ramp K T = 0.5 | see the test's output | (equal panels there) |
//! | Lewis, 3 | 6.9e-3 / 5.0e-3 | 4.7e-4 / 3.1e-4 |
//! | Lewis, 6 | 4.5e-2 / 3.5e-2 | 1.7e-3 / 5.1e-3 |
//! | midship map, 3 | 1.5e-2 / 1.1e-2 | 1.4e-3 / 6.0e-4 |
//! | midship map, 6 | 2.0e-1 / 1.6e-1 | 1.4e-2 / 2.7e-2 |
//! | midship map, 8 | 1.1 / 0.73 | 0.13 / 0.16 |
//!
//! Tolerances: 5e-3 at ω²B/(2g) = 3 (half the 1 %); 4e-2 at 6 —
//! the 1 % holds there relative to |ωa − ib| (multipole.rs) but
//! not relative to b itself; at 8 the errors are of order 15 % and not
//! asserted. On the same midship map as a 16-chord polygon (the default
//! panel count) the graded errors at 6 are 4.2e-2 / 3.5e-2 against
//! 0.76 / 0.49 with equal panels, part of it the polygon's geometry.

use super::support::*;
use springing::sections::conformal::ConformalMap;
use springing::sections::geometry::SectionShape;
use springing::sections::multipole::{heave_multipole, MultipoleHeave};
use springing::sections::radiation::Frequency;
use springing::sections::solver::{SectionCoefficients, SectionSolver};
use springing::sections::WaterlineGrading;

/// Relative errors of b and of |A_w| (from the multipoles' b by the
/// energy relation) of `c` against `m` at `omega`.
fn errors(c: SectionCoefficients, m: MultipoleHeave, omega: f64) -> (f64, f64) {
    let a_w = (m.damping * omega.powi(3) / (RHO * G * G)).sqrt();
    (
        (c.damping / m.damping - 1.0).abs(),
        (c.wave_amplitude_ratio / a_w - 1.0).abs(),
    )
}

/// The 1000-footer's midship offsets (ships/great-lakes-1000ft.toml),
/// cut at the 9.14 m draft, in section coordinates.
fn midship_contour() -> Vec<[f64; 2]> {
    let draft = 9.14;
    [
        [0.0, 0.0],
        [14.5, 0.0],
        [14.8882, 0.0511],
        [15.25, 0.201],
        [15.5607, 0.4393],
        [15.799, 0.75],
        [15.9489, 1.1118],
        [16.0, 1.5],
        [16.0, draft],
    ]
    .iter()
    .map(|p| [p[0], p[1] - draft])
    .collect()
}

/// A section: name, shape, beam, and its multipole solution at ω.
type Case = (
    &'static str,
    SectionShape,
    f64,
    Box<dyn Fn(f64) -> MultipoleHeave>,
);

#[test]
fn graded_panels_resolve_the_radiated_wave() {
    let (lewis_form, lewis_shape) = lewis(3.5, 1.0, 0.95);
    let map = ConformalMap::fit(&midship_contour(), 16).expect("a one-to-one map");
    let (rms, largest) = map.distance_to(&midship_contour(), 200);
    assert!(largest < 0.01, "map {rms} {largest}");
    let cases: [Case; 2] = [
        (
            "Lewis B/T 3.5 sigma 0.95",
            lewis_shape,
            3.5,
            Box::new(move |w| heave_multipole(&lewis_form, w, &WATER, 48)),
        ),
        (
            "midship map",
            map.conformal_shape(64),
            32.0,
            Box::new(move |w| heave_multipole(&map, w, &WATER, 48)),
        ),
    ];
    let graded = SectionSolver::default();
    let equal = SectionSolver {
        waterline_grading: WaterlineGrading::NONE,
        ..SectionSolver::default()
    };
    for (name, shape, beam, reference) in &cases {
        // Just below the start of the grading ramp the default panels are
        // equal: they must still be within the 1 % of b itself.
        let omega = (0.999 * graded.grading_ramp_start * G / shape.draft()).sqrt();
        let f = Frequency::Finite(omega);
        assert!(!graded.mesh_request(shape, f, &WATER).graded());
        let (eb, ea) = errors(
            graded.heave(shape, f, &WATER).expect("solves"),
            reference(omega),
            omega,
        );
        eprintln!("{name}, just below the grading ramp: b {eb:.2e} |A_w| {ea:.2e}");
        assert!(eb < 1e-2 && ea < 1e-2, "{name}: {eb} {ea}");
        for (nd, tolerance) in [(3.0, 5e-3), (6.0, 4e-2)] {
            let omega = omega_for(nd, *beam);
            let m = reference(omega);
            let f = Frequency::Finite(omega);
            let solve = |s: &SectionSolver| s.heave(shape, f, &WATER).expect("solves");
            let (gb, ga) = errors(solve(&graded), m, omega);
            let (eb, ea) = errors(solve(&equal), m, omega);
            eprintln!(
                "{name}, w^2B/2g = {nd}: graded b {gb:.2e} |A_w| {ga:.2e}; equal panels b {eb:.2e} |A_w| {ea:.2e}"
            );
            assert!(gb < tolerance && ga < tolerance, "{name} {nd}: {gb} {ga}");
            assert!(gb < eb && ga < ea, "{name} {nd}");
        }
    }
}

/// The graded mesh keeps every vertex as a panel end, equals the equal
/// mesh with [`WaterlineGrading::NONE`], and on one straight segment has
/// panels shrinking towards the waterline, the last one S/n^p long.
#[test]
fn graded_mesh_geometry() {
    let shape = rectangle(2.0, 1.0);
    assert_eq!(
        shape.mesh_graded(16, 4, WaterlineGrading::NONE),
        shape.mesh(16, 4)
    );
    let mesh = shape.mesh_graded(16, 4, WaterlineGrading::DEFAULT);
    let ends: Vec<[f64; 2]> = mesh.body.iter().map(|p| p.b).collect();
    for vertex in &shape.points()[1..] {
        assert!(ends.contains(vertex), "{vertex:?}");
    }
    for w in mesh.body.windows(2) {
        assert_eq!(w[0].b, w[1].a);
    }
    // One segment from the keel to the waterline, √2 long.
    let wall = SectionShape::new(vec![[0.0, -1.0], [1.0, 0.0]]);
    let m = wall.mesh_graded(10, 0, WaterlineGrading::DEFAULT);
    let lengths: Vec<f64> = m.body.iter().map(|p| p.length()).collect();
    let graded = lengths
        .windows(2)
        .skip_while(|w| w[1] >= w[0] * (1.0 - 1e-9));
    assert!(graded.clone().count() > 3, "{lengths:?}");
    assert!(graded.clone().all(|w| w[1] < w[0]), "{lengths:?}");
    // k panels at equal steps N(1)/k of the count: the last one is
    // S (N(1)/k)^p long (module doc of spacing).
    let grading = WaterlineGrading::DEFAULT;
    let k = lengths.len() as f64;
    assert_eq!(k, (10.0 * grading.count(1.0)).round());
    let last = *lengths.last().expect("panels");
    let expected = std::f64::consts::SQRT_2 * (10.0 * grading.count(1.0) / k / 10.0).powi(3);
    assert!((last / expected - 1.0).abs() < 1e-6, "{last} vs {expected}");
}

/// Every coefficient is a smooth function of frequency: the grading rises
/// continuously over K T ∈ [`SectionSolver::grading_ramp_start`],
/// [`SectionSolver::grading_onset`]] instead of switching on. On a box
/// B/T = 3.5 at 600 frequencies over ω²B/(2g) 0.3 … 12, a and b are
/// compared with the cubic through their two neighbours on each side
/// ((−f₋₂ + 4f₋₁ + 4f₊₁ − f₊₂)/6, exact to O(h⁴) for a smooth curve): no
/// point departs by more than 1e-3 of itself. (The mean of the two
/// neighbours alone, the measure, also flags the smooth curvature
/// of a at the low end, 1.3e-3 at ω²B/2g = 0.32; b is judged where it is
/// above 1e-4 ω a, its accuracy floor: beyond ω²B/2g ≈ 10.5 on this box it
/// is within 1e-7 of ω a and rounds to 0.) The same measure catches the
/// former switch at K T = 1 (ramp of zero width), which it must fail.
///
/// [`SectionSolver::grading_onset`]: springing::sections::solver::SectionSolver::grading_onset
/// [`SectionSolver::grading_ramp_start`]: springing::sections::solver::SectionSolver::grading_ramp_start
#[test]
fn coefficients_are_smooth_in_frequency() {
    let (beam, shape) = (3.5, rectangle(3.5, 1.0));
    let n = 600;
    let omegas: Vec<f64> = (0..n)
        .map(|i| omega_for(0.3 + (12.0 - 0.3) * i as f64 / (n - 1) as f64, beam))
        .collect();
    let worst = |solver: &SectionSolver| -> [(f64, f64); 2] {
        let c: Vec<SectionCoefficients> = omegas
            .iter()
            .map(|w| {
                solver
                    .heave(&shape, Frequency::Finite(*w), &WATER)
                    .expect("solves")
            })
            .collect();
        cubic_departures(&omegas, &c)
            .map(|(departure, i)| (departure, omegas[i] * omegas[i] * beam / (2.0 * G)))
    };
    let ramp = worst(&SectionSolver::default());
    let switch = worst(&SectionSolver {
        grading_ramp_start: 1.0,
        ..SectionSolver::default()
    });
    eprintln!(
        "largest departure from the neighbours' cubic: ramp a {:.2e} at w^2B/2g = {:.3}, b {:.2e} at {:.3}; switch at K T = 1: b {:.2e} at {:.3}",
        ramp[0].0, ramp[0].1, ramp[1].0, ramp[1].1, switch[1].0, switch[1].1
    );
    assert!(ramp[0].0 < 1e-3 && ramp[1].0 < 1e-3, "{ramp:?}");
    assert!(
        switch[1].0 > 1e-3,
        "the measure must see the former switch: {switch:?}"
    );
}
