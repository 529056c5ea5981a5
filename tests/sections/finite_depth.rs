//! The close-fit solver in finite depth (docs/theory.md §4.13) against the
//! matched eigenfunction expansions (`src/sections/eigenfunction.rs`),
//! exact for rectangles at any depth and frequency, and against the
//! limits the issue names: deep water, the squeeze-flow added mass and
//! the energy relation with the finite-depth group velocity; and smooth
//! in frequency at h/T = 2.
//!
//! a is compared relative to a, b relative to |ωa − ib| as in
//! `rectangle.rs` (b itself vanishes at high frequency).

use super::support::*;
use springing::sections::eigenfunction::{rectangle_heave_finite_depth, DEFAULT_MODES};
use springing::sections::radiation::Frequency;
use springing::sections::solver::{SectionCoefficients, SectionSolver};
use springing::water::{dispersion, Depth};

fn heave(beam: f64, depth: f64, nd: f64) -> (f64, SectionCoefficients) {
    let omega = omega_for(nd, beam);
    let water = WATER.with_depth(Depth::Finite(depth));
    let c = SectionSolver::default()
        .heave(&rectangle(beam, 1.0), Frequency::Finite(omega), &water)
        .expect("solves");
    (omega, c)
}

/// Rectangles B/T 2 and 4 at h/T 1.2, 1.5, 2, 4 over ω²B/2g 0.02 … 8
/// (seven frequencies, geometric): a and b within the 1 %
/// (measured ≤ 1.93e-3 for a, ≤ 2.55e-3 for b, the largest at h/T 1.2
/// and the lowest frequency on B/T 4, where the 0.2 T gap under the keel
/// is three body panels high).
#[test]
fn rectangles_against_eigenfunction_expansions() {
    let mut worst = (0.0_f64, 0.0_f64);
    for beam in [2.0, 4.0] {
        for depth in [1.2, 1.5, 2.0, 4.0] {
            for i in 0..7 {
                let nd = 0.02 * 400f64.powf(i as f64 / 6.0);
                let (omega, c) = heave(beam, depth, nd);
                let e =
                    rectangle_heave_finite_depth(beam, 1.0, depth, omega, &WATER, DEFAULT_MODES)
                        .expect("valid rectangle");
                let scale = (omega * e.added_mass).hypot(e.damping);
                let (ea, eb) = (
                    (c.added_mass - e.added_mass).abs() / e.added_mass,
                    (c.damping - e.damping).abs() / scale,
                );
                assert!(
                    ea < 1e-2 && eb < 1e-2,
                    "B/T {beam} h/T {depth} ω²B/2g {nd:.3}: a {ea:.2e} b {eb:.2e}"
                );
                worst = (worst.0.max(ea), worst.1.max(eb));
            }
        }
    }
    eprintln!(
        "close-fit vs eigenfunction expansions in finite depth: a {:.2e}, b {:.2e}",
        worst.0, worst.1
    );
}

/// Deep-water limit. At h = 50 B every coefficient is within the issue's
/// 2e-3 of the deep-water solver's from ω²B/2g = 0.2 up to 8 (a Lewis
/// form and a rectangle). Below, the bottom is still felt at 50 B: at
/// ω²B/2g = 0.05 the Lewis form's a is 9.0e-3 above its deep value
/// (0.02: 1.6e-2), and the gap falls as the depth grows: 3.4e-4 at 200 B,
/// 1.2e-5 at 1000 B (asserted: monotone, below 2e-3 from 200 B). That the
/// gap is physical and not the kernel's: at 50 B and ω²B/2g = 0.05 the
/// rectangle B/T 2 agrees with the eigenfunction method (500 modes) to
/// 1e-3 while both are as far from deep water.
#[test]
fn coefficients_tend_to_deep_water_as_the_depth_grows() {
    let (_, lewis_shape) = lewis(3.5, 1.0, 0.9);
    let solver = SectionSolver::default();
    let gap =
        |shape: &springing::sections::geometry::SectionShape, beam: f64, ratio: f64, nd: f64| {
            let omega = omega_for(nd, beam);
            let water = WATER.with_depth(Depth::Finite(ratio * beam));
            let finite = solver
                .heave(shape, Frequency::Finite(omega), &water)
                .expect("solves");
            let deep = solver
                .heave(shape, Frequency::Finite(omega), &WATER)
                .expect("solves");
            let scale = (omega * deep.added_mass).hypot(deep.damping);
            ((finite.added_mass - deep.added_mass).abs() / deep.added_mass)
                .max((finite.damping - deep.damping).abs() / scale)
        };
    let mut worst = 0.0_f64;
    for (beam, shape) in [(3.5, &lewis_shape), (2.0, &rectangle(2.0, 1.0))] {
        for nd in [0.2, 1.0, 3.0, 8.0] {
            let g = gap(shape, beam, 50.0, nd);
            assert!(g < 2e-3, "B {beam} ω²B/2g {nd}: {g:.2e}");
            worst = worst.max(g);
        }
    }
    let low: Vec<f64> = [50.0, 200.0, 1000.0]
        .iter()
        .map(|&r| gap(&lewis_shape, 3.5, r, 0.05))
        .collect();
    eprintln!("h = 50 B against deep water from ω²B/2g 0.2: worst {worst:.2e}; at 0.05 and h/B 50, 200, 1000: {low:?}");
    assert!(
        low[0] > low[1] && low[1] > low[2] && low[1] < 2e-3,
        "{low:?}"
    );
    // The rectangle at 50 B, ω²B/2g = 0.05: the kernel against the
    // eigenfunction method, and both against deep water.
    let (beam, nd) = (2.0, 0.05);
    let (omega, c) = heave(beam, 50.0 * beam, nd);
    let e =
        rectangle_heave_finite_depth(beam, 1.0, 50.0 * beam, omega, &WATER, 500).expect("valid");
    let scale = (omega * e.added_mass).hypot(e.damping);
    let agreement = ((c.added_mass - e.added_mass).abs() / e.added_mass)
        .max((c.damping - e.damping).abs() / scale);
    eprintln!("rectangle at 50 B, ω²B/2g 0.05: close-fit vs eigenfunctions {agreement:.2e}, vs deep {:.2e}", gap(&rectangle(beam, 1.0), beam, 50.0, nd));
    assert!(agreement < 2e-3, "{agreement:.2e}");
}

/// Squeeze flow: as the keel clearance c = h − T closes, the low-frequency
/// heave added mass of a flat bottom grows like ρB³/(12c). The close-fit
/// solver follows the eigenfunction method down to c = 0.05 T (c/B 0.025
/// on B/T 2; within 1 %), and the ratio a/(ρB³/12c) falls towards 1 with
/// c/B (1.57, 1.29, 1.14, 1.05 at c/B 0.1 … 0.003 by the eigenfunction
/// method; the remainder is of order (c/B) ln(B/c)).
#[test]
fn added_mass_approaches_the_squeeze_flow_limit() {
    let beam: f64 = 2.0;
    let nd = 0.01;
    let squeeze = |c: f64| RHO * beam.powi(3) / (12.0 * c);
    let mut previous = f64::INFINITY;
    for clearance in [0.2, 0.1, 0.05] {
        let (omega, c) = heave(beam, 1.0 + clearance, nd);
        let e =
            rectangle_heave_finite_depth(beam, 1.0, 1.0 + clearance, omega, &WATER, DEFAULT_MODES)
                .expect("valid");
        let ratio = c.added_mass / squeeze(clearance);
        eprintln!(
            "c/B {:.3}: a/(ρB³/12c) close-fit {ratio:.4}, eigenfunctions {:.4}",
            clearance / beam,
            e.added_mass / squeeze(clearance)
        );
        assert!(
            (c.added_mass / e.added_mass - 1.0).abs() < 1e-2,
            "c {clearance}"
        );
        assert!(ratio < previous && ratio > 1.0, "c {clearance}: {ratio}");
        previous = ratio;
    }
    for (c_over_b, bound) in [(0.01, 1.15), (0.003, 1.06)] {
        let depth = 1.0 + c_over_b * beam;
        let omega = omega_for(nd, beam);
        let e = rectangle_heave_finite_depth(beam, 1.0, depth, omega, &WATER, 2 * DEFAULT_MODES)
            .expect("valid");
        let ratio = e.added_mass / squeeze(c_over_b * beam);
        assert!(ratio > 1.0 && ratio < bound, "c/B {c_over_b}: {ratio}");
    }
}

/// Energy: the damping from the pressure equals the radiated power,
/// b = 2ρg A_w² c_g/ω² (two sides, finite-depth group velocity), within the
/// issue's 0.5 % (measured in the message), for a Lewis form and a
/// rectangle at h/T 1.2 … 4.
#[test]
fn damping_equals_the_radiated_energy_flux() {
    let (_, lewis_shape) = lewis(3.5, 1.0, 0.9);
    let mut worst = 0.0_f64;
    for (beam, shape) in [(3.5, lewis_shape), (4.0, rectangle(4.0, 1.0))] {
        for depth in [1.2, 2.0, 4.0] {
            let water = WATER.with_depth(Depth::Finite(depth));
            for nd in [0.05, 0.3, 1.0, 2.5] {
                let omega = omega_for(nd, beam);
                let c = SectionSolver::default()
                    .heave(&shape, Frequency::Finite(omega), &water)
                    .expect("solves");
                let k0 = dispersion::wave_number(omega, G, depth);
                let cg = dispersion::group_velocity(k0, G, depth);
                let flux = 2.0 * RHO * G * c.wave_amplitude_ratio.powi(2) * cg / (omega * omega);
                let gap = (flux - c.damping).abs() / c.damping;
                assert!(gap < 5e-3, "B {beam} h {depth} ω²B/2g {nd}: {gap:.2e}");
                worst = worst.max(gap);
            }
        }
    }
    eprintln!("energy relation in finite depth: worst {worst:.2e}");
}

/// Smooth in frequency at h/T = 2 (the box, B/T 3.5, ω²B/2g
/// 0.3 … 12): no coefficient departs from the cubic through its four
/// neighbours by more than 1e-3 of itself (b where it exceeds 1e-4 ωa, as
/// in `high_frequency.rs`); 300 frequencies, half the deep-water test's
/// (each solve costs more in finite depth).
#[test]
fn coefficients_are_smooth_in_frequency_at_finite_depth() {
    let beam = 3.5;
    let shape = rectangle(beam, 1.0);
    let water = WATER.with_depth(Depth::Finite(2.0));
    let n = 300;
    let omegas: Vec<f64> = (0..n)
        .map(|i| omega_for(0.3 + (12.0 - 0.3) * i as f64 / (n - 1) as f64, beam))
        .collect();
    let solver = SectionSolver::default();
    let c: Vec<SectionCoefficients> = omegas
        .iter()
        .map(|w| {
            solver
                .heave(&shape, Frequency::Finite(*w), &water)
                .expect("solves")
        })
        .collect();
    let worst = cubic_departures(&omegas, &c).map(|(departure, _)| departure);
    eprintln!(
        "h/T = 2: largest departure from the neighbours' cubic a {:.2e} b {:.2e}",
        worst[0], worst[1]
    );
    assert!(worst[0] < 1e-3 && worst[1] < 1e-3, "{worst:?}");
}

/// Beam-sea heave excitation in finite depth, each route Richardson-
/// extrapolated from the default coarse and fine meshes as the solver's
/// coefficients are (weights 2 and −1): the diffraction force by the
/// direct solution (∂φ_D/∂n = −∂φ_I/∂n with the incident wave's
/// cosh k₀(z+h)/cosh k₀h) and by the Haskind relation (the radiation
/// potential against the same incident wave) agree within the 1 %
/// of the exciting force X; the Haskind–Newman relation with the
/// finite-depth group velocity, |X|² = 2ρg c_g b, holds within 1 %; and X
/// tends to ρgB as the waves get long (k₀B = 0.01: 1 %). Lewis form and
/// rectangle at h/T 1.2 … 4 (measured in the message; on one mesh alone
/// the routes differ by up to 2 % at h/T 1.2, as in deep water by 1.6 %).
#[test]
fn diffraction_direct_haskind_and_haskind_newman_in_finite_depth() {
    use springing::sections::diffraction::{beam_sea_heave_excitation, BeamSeaHeaveExcitation};
    let (_, lewis_shape) = lewis(3.5, 1.0, 0.9);
    let solver = SectionSolver::default();
    let extrapolated = |shape: &springing::sections::geometry::SectionShape,
                        omega: f64,
                        water: &springing::water::Water| {
        let coarse = solver.coarse_mesh(shape, Frequency::Finite(omega), water);
        let fine = coarse.refined();
        let c = beam_sea_heave_excitation(shape, &coarse, omega, water).expect("solves");
        let f = beam_sea_heave_excitation(shape, &fine, omega, water).expect("solves");
        BeamSeaHeaveExcitation {
            froude_krylov: f.froude_krylov,
            diffraction_direct: 2.0 * f.diffraction_direct - c.diffraction_direct,
            diffraction_haskind: 2.0 * f.diffraction_haskind - c.diffraction_haskind,
        }
    };
    let (mut worst_routes, mut worst_newman) = (0.0_f64, 0.0_f64);
    for (beam, shape) in [(3.5, lewis_shape), (4.0, rectangle(4.0, 1.0))] {
        for depth in [1.2, 2.0, 4.0] {
            let water = WATER.with_depth(Depth::Finite(depth));
            for nd in [0.05, 0.3, 1.0, 2.5] {
                let omega = omega_for(nd, beam);
                let e = extrapolated(&shape, omega, &water);
                let total = e.froude_krylov + e.diffraction_haskind;
                let routes = (e.diffraction_direct - e.diffraction_haskind).norm() / total.norm();
                let b = solver
                    .heave(&shape, Frequency::Finite(omega), &water)
                    .expect("solves")
                    .damping;
                let cg =
                    dispersion::group_velocity(dispersion::wave_number(omega, G, depth), G, depth);
                let newman = (total.norm_sqr() / (2.0 * RHO * G * cg * b) - 1.0).abs();
                assert!(
                    routes < 1e-2,
                    "B {beam} h {depth} ω²B/2g {nd}: routes {routes:.2e}"
                );
                assert!(
                    newman < 1e-2,
                    "B {beam} h {depth} ω²B/2g {nd}: Haskind–Newman {newman:.2e}"
                );
                worst_routes = worst_routes.max(routes);
                worst_newman = worst_newman.max(newman);
            }
            let omega = dispersion::wave_frequency(0.01 / beam, G, depth);
            let e = extrapolated(&shape, omega, &water);
            let long = (e.froude_krylov + e.diffraction_haskind).norm() / (RHO * G * beam);
            assert!(
                (long - 1.0).abs() < 1e-2,
                "B {beam} h {depth}: long waves {long}"
            );
        }
    }
    eprintln!("finite depth: diffraction direct vs Haskind {worst_routes:.2e} of X; Haskind–Newman {worst_newman:.2e}");
}

/// In finite depth the field of the solved sources reproduces the body
/// condition ∂φ/∂n = n_z just off every collocation point and the
/// potential there (1e-6, the offset's), satisfies the bottom condition
/// ∂φ/∂z = 0 (1e-9 of the body velocity) and radiates the wave the
/// solution reports: far away |φ| at z = 0 is A_w/K (1e-6).
#[test]
fn field_satisfies_the_body_and_bottom_conditions_in_finite_depth() {
    use springing::sections::radiation::HeaveRadiation;
    let shape = lewis(3.5, 1.0, 0.95).1;
    let mesh = shape.mesh(24, 8);
    let depth = 1.5;
    let water = WATER.with_depth(Depth::Finite(depth));
    let omega = omega_for(1.0, 3.5);
    let r = HeaveRadiation::new(&mesh, Frequency::Finite(omega), &water).expect("solves");
    for (p, phi) in mesh.body.iter().zip(&r.potential) {
        let (c, n) = (p.midpoint(), p.normal());
        let f = r.field_at(&mesh, &water, [c[0] + 1e-9 * n[0], c[1] + 1e-9 * n[1]]);
        let vn = f[1] * n[0] + f[2] * n[1];
        assert!((vn.re - n[1]).abs() < 1e-6 && vn.im.abs() < 1e-6, "{vn}");
        assert!((f[0] - phi).norm() < 1e-6 * phi.norm(), "{} vs {phi}", f[0]);
    }
    for y in [0.0, 1.0, 3.0, 10.0] {
        let f = r.field_at(&mesh, &water, [y, -depth]);
        assert!(f[2].norm() < 1e-9, "bottom at y {y}: {}", f[2]);
    }
    let k = omega * omega / G;
    let far = r.field_at(&mesh, &water, [400.0, 0.0])[0].norm();
    assert!(
        (far * k / r.wave_amplitude_ratio - 1.0).abs() < 1e-6,
        "{far} vs {}",
        r.wave_amplitude_ratio / k
    );
}
