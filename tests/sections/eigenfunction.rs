//! The matched eigenfunction expansion for a rectangle in finite depth
//! (`src/sections/eigenfunction.rs`), the reference for finite-depth
//! section solvers: its evanescent roots, energy conservation, convergence
//! in the number of modes, and three limits — squeeze flow under a keel
//! near the bottom, long waves at low frequency, and deep water against
//! the multipole method on a close-fit map of the rectangle.

use super::support::*;
use springing::sections::conformal::ConformalMap;
use springing::sections::eigenfunction::{
    evanescent_roots, rectangle_heave_finite_depth, rectangle_heave_modes, EigenfunctionError,
    RectangleHeave, DEFAULT_MODES,
};
use springing::sections::multipole::heave_multipole;
use springing::water::dispersion::{group_velocity, wave_number};

/// B × 1 rectangle in depth h at ω²B/(2g) = `nd` with the default modes.
fn heave(beam: f64, depth: f64, nd: f64) -> RectangleHeave {
    rectangle_heave_finite_depth(beam, 1.0, depth, omega_for(nd, beam), &WATER, DEFAULT_MODES)
        .expect("valid inputs")
}

/// k_n h against 40-digit mpmath roots of x tan x = −y (x in
/// ((n−½)π, nπ)) for y from 1e-10 (x → nπ) to 1e8 (x → (n−½)π): the root
/// is found to rounding, so the tolerance is 4 ulp of x.
#[test]
#[allow(clippy::excessive_precision)] // the mpmath digits as printed
fn eigenfunction_evanescent_roots_to_rounding() {
    let table = [
        (
            1e-10,
            [
                3.1415926535579622498,
                21.991148575124005385,
                628.31853071795848854,
            ],
        ),
        (
            0.5,
            [
                2.9750863216882793777,
                21.968392531870298414,
                628.31773494240330274,
            ],
        ),
        (
            20.0,
            [
                1.653272428722496447,
                21.235708395890134794,
                628.28670886275720145,
            ],
        ),
        (
            1e8,
            [
                1.5707963425028600443,
                20.420352452537180575,
                626.74774065864115758,
            ],
        ),
    ];
    for (y, expected) in table {
        let roots = evanescent_roots(y, 200);
        for (n, x) in [1, 7, 200].into_iter().zip(expected) {
            let error = (roots[n - 1] - x).abs() / x;
            eprintln!(
                "y {y:e} n {n}: k_n h {:.17} relative error {error:.1e}",
                roots[n - 1]
            );
            assert!(error <= 4.0 * f64::EPSILON, "y {y} n {n}: {error:e}");
        }
    }
}

/// Damping from the pressure equals the radiated energy flux, both sides:
/// ½ b ω² |ξ|² = 2 · ½ ρ g |A_w|² c_g with c_g = (ω/2k₀)(1 + 2k₀h/sinh 2k₀h).
/// The Galerkin matching makes this exact for the truncated solution
/// (module doc), so the tolerance is 1e-8 (measured ≈1e-15).
#[test]
fn eigenfunction_damping_equals_radiated_flux() {
    let mut worst = 0.0_f64;
    for beam in [2.0, 4.0] {
        for depth in [1.05, 1.2, 2.0, 4.0] {
            for nd in [0.01, 0.1, 0.5, 1.0, 2.0, 5.0] {
                let r = heave(beam, depth, nd);
                let omega = omega_for(nd, beam);
                let cg = group_velocity(wave_number(omega, G, depth), G, depth);
                let flux = 2.0 * RHO * G * r.wave_amplitude_ratio.powi(2) * cg / omega.powi(2);
                worst = worst.max((flux / r.damping - 1.0).abs());
            }
        }
    }
    eprintln!("energy identity: worst relative error {worst:.1e}");
    assert!(worst < 1e-8, "{worst:e}");
}

/// Convergence in N: the raw truncation error falls as N⁻² when the
/// interior and exterior modes keep the ratio d/h (successive differences
/// shrink by ≈4: asserted in [3, 5]), which the default removes by
/// Richardson extrapolation from N and 2N; the default then changes by
/// less than 1e-5 (a relative to a, b relative to |ωa − ib|) when the
/// modes are doubled (measured ≤ 3.1e-6 at h/T 1.2, where round(N d/h)
/// makes M/N differ a little between N and 2N; ≤ 1.2e-8 at h/T 2, 4).
#[test]
fn eigenfunction_converged_in_modes() {
    for (beam, depth) in [(2.0, 1.2), (4.0, 2.0), (2.0, 4.0)] {
        let omega = omega_for(0.5, beam);
        let ratio = (depth - 1.0) / depth;
        let raw: Vec<f64> = [120, 240, 480]
            .iter()
            .map(|&n| {
                let m = (n as f64 * ratio).round() as usize;
                rectangle_heave_modes(beam, 1.0, depth, omega, &WATER, n, m).added_mass
            })
            .collect();
        let shrink = (raw[1] - raw[0]) / (raw[2] - raw[1]);
        let at = |modes| {
            rectangle_heave_finite_depth(beam, 1.0, depth, omega, &WATER, modes).expect("solves")
        };
        let (default, doubled) = (at(DEFAULT_MODES), at(2 * DEFAULT_MODES));
        let scale = (omega * doubled.added_mass).hypot(doubled.damping);
        let da = (default.added_mass / doubled.added_mass - 1.0).abs();
        let db = (default.damping - doubled.damping).abs() / scale;
        eprintln!(
            "B/T {beam} h/T {depth}: raw a(120, 240, 480)/(ρB) {:?}, differences shrink by \
             {shrink:.3}; default vs doubled modes: a {da:.1e} b {db:.1e}",
            raw.iter().map(|a| a / (RHO * beam)).collect::<Vec<_>>()
        );
        assert!((3.0..5.0).contains(&shrink), "{shrink}");
        assert!(da < 1e-5 && db < 1e-5, "{da:e} {db:e}");
    }
}

/// Squeeze flow: with clearance c = h − T ≪ B the gap flow is the 1-D
/// lubrication flow u = V y/c, whose pressure gives a → ρ B³/(12 c). The
/// remainder is the flow round the keel's corners into the open water,
/// a relative correction (c/B)(α ln(B/c) + β) (fitted from c/B = 0.01
/// and 0.003: α ≈ 3.7 ≈ 12/π, β ≈ −3.6),
/// so the ratio falls to 1 only slowly; asserted: decreasing, within
/// 1.5 (12/π)(c/B) ln(B/c) of 1, and within 15 % at c/B = 0.01. At
/// ω²B/2g = 0.01, B/T = 2.
#[test]
fn eigenfunction_squeeze_flow_limit() {
    let beam = 2.0;
    let mut last = f64::INFINITY;
    for c in [0.1, 0.03, 0.01, 0.003] {
        let r = heave(beam, 1.0 + c * beam, 0.01);
        let ratio = r.added_mass / (RHO * beam.powi(3) / (12.0 * c * beam));
        let bound = 1.5 * 12.0 / std::f64::consts::PI * c * (1.0 / c).ln();
        eprintln!("c/B {c}: a / (ρB³/12c) = {ratio:.5}");
        assert!(
            ratio < last && ratio > 1.0 && ratio - 1.0 < bound,
            "c/B {c}: {ratio}"
        );
        last = ratio;
    }
    assert!(last < 1.15);
}

/// Long waves: as ω → 0 the volume V B/2 pumped out of each side per unit
/// time leaves as a shallow-water wave of speed √(gh), so
/// |A_w/ξ| → ωB/(2√(gh)) and b → ρ B² √(g/h)/2 (with the flux identity).
/// The corrections are O((k₀h)², (k₀B)²) with k₀h = 1e-3 and k₀B ≤ 2e-3
/// here, so the tolerance is 1e-4 (measured ≤ 5e-7).
#[test]
fn eigenfunction_long_wave_limit() {
    for (beam, depth) in [(2.0, 1.2), (4.0, 2.0), (2.0, 4.0)] {
        let omega = 1e-3 * (G / depth).sqrt();
        let r = rectangle_heave_finite_depth(beam, 1.0, depth, omega, &WATER, DEFAULT_MODES)
            .expect("solves");
        let amplitude = r.wave_amplitude_ratio / (omega * beam / (2.0 * (G * depth).sqrt()));
        let damping = r.damping / (0.5 * RHO * beam * beam * (G / depth).sqrt());
        eprintln!(
            "B/T {beam} h/T {depth}: A_w/ξ {:+.1e}, b {:+.1e} from the long-wave limit",
            amplitude - 1.0,
            damping - 1.0
        );
        assert!((amplitude - 1.0).abs() < 1e-4 && (damping - 1.0).abs() < 1e-4);
    }
}

/// Deep water: at h = 50 B (k₀h ≥ 50, e^{−2k₀h} nil) the coefficients
/// approach the deep-water multipole solution on a 16-parameter close-fit
/// map of the rectangle (tests/sections/rectangle.rs), which rounds the
/// corners by ≈1e-3 in a and b; the bottom's near-field influence fades
/// slowly with h (a at ω²B/2g = 2: 7.6e-3 at h = 5B, 2.5e-3 at 10B,
/// 9.8e-4 at 50B). Tolerance 1 % (a relative to a, b to |ωa − ib|;
/// measured ≤ 1.2e-3). 500 modes: the resolution near the keel is h/N.
#[test]
fn eigenfunction_deep_water_limit() {
    let beam = 2.0;
    let map = ConformalMap::fit(&[[0.0, -1.0], [0.5 * beam, -1.0], [0.5 * beam, 0.0]], 16)
        .expect("a one-to-one map");
    for nd in [0.5, 1.0, 2.0] {
        let omega = omega_for(nd, beam);
        let deep = heave_multipole(&map, omega, &WATER, 48);
        let r = rectangle_heave_finite_depth(beam, 1.0, 50.0 * beam, omega, &WATER, 500)
            .expect("solves");
        let scale = (omega * deep.added_mass).hypot(deep.damping);
        let da = r.added_mass / deep.added_mass - 1.0;
        let db = (r.damping - deep.damping) / scale;
        eprintln!("ω²B/2g {nd}: h = 50 B vs deep multipoles: a {da:+.2e} b {db:+.2e}");
        assert!(da.abs() < 1e-2 && db.abs() < 1e-2, "{da} {db}");
    }
}

/// Invalid inputs are refused, not solved.
#[test]
fn eigenfunction_refuses_invalid_inputs() {
    let solve = |draft: f64, depth: f64, omega: f64, modes| {
        rectangle_heave_finite_depth(2.0, draft, depth, omega, &WATER, modes)
    };
    assert_eq!(
        solve(1.0, 1.0, 1.0, 10),
        Err(EigenfunctionError::NoClearance {
            depth: 1.0,
            draft: 1.0
        })
    );
    assert_eq!(
        solve(1.0, 2.0, 0.0, 10),
        Err(EigenfunctionError::NotPositive)
    );
    assert_eq!(
        solve(f64::NAN, 2.0, 1.0, 10),
        Err(EigenfunctionError::NotPositive)
    );
    assert_eq!(
        solve(1.0, 2.0, 1.0, 1),
        Err(EigenfunctionError::TooFewModes(1))
    );
}

/// The reference table for the finite-depth panel solver: a/(ρBT) and
/// b/(ρBTω) for B/T 2, 4 at h/T 1.2 … 4 (printed; a > 0, b > 0 asserted).
#[test]
fn eigenfunction_reference_table() {
    for beam in [2.0, 4.0] {
        for depth in [1.2, 1.5, 2.0, 4.0] {
            let mut row = format!("B/T {beam} h/T {depth}:");
            for nd in [0.1, 0.5, 1.0, 2.0] {
                let r = heave(beam, depth, nd);
                let (a, b) = (
                    r.added_mass / (RHO * beam),
                    r.damping / (RHO * beam * omega_for(nd, beam)),
                );
                row += &format!("  {nd}: a {a:.5} b {b:.5}");
                assert!(a > 0.0 && b > 0.0);
            }
            eprintln!("{row}");
        }
    }
}
