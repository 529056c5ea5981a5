//! Timoshenko beams with significant shear and rotary inertia, uniform and
//! stepped, against the exact transfer-matrix solution of [`super::reference`].
//! Tolerance 1e-4 relative (acceptance); the reference is converged to
//! ≈1e-12, so the difference is the finite-element error.

use super::reference::{natural_frequencies, Piece};
use super::support::*;

/// Uniform beam: L = 100 m, r_y = 3 m (I_y = m r²), Φ = 12 EI/(kGA L²) = 0.12.
pub fn shear_beam() -> (Rows, Vec<Piece>) {
    let (l, m, ei, kga) = (100.0, 25_000.0, 2.0e11, 2.0e9);
    let iy = m * 9.0;
    (
        uniform(l, m, iy, ei, kga),
        vec![Piece::Uniform {
            length: l,
            m,
            iy,
            ei,
            kga,
        }],
    )
}

/// Three uniform segments with steps in every property at x = 30 and 70 m.
pub fn stepped_beam() -> (Rows, Vec<Piece>) {
    let seg = [
        (30.0, 20_000.0, 1.2e5, 1.0e11, 3.0e9),
        (40.0, 32_000.0, 2.9e5, 2.5e11, 6.0e9),
        (30.0, 15_000.0, 0.6e5, 0.8e11, 2.0e9),
    ];
    let mut rows = Rows::new();
    let mut pieces = Vec::new();
    let mut x = 0.0;
    for (len, m, iy, ei, kga) in seg {
        rows.push([x, m, iy, ei, kga]);
        x += len;
        rows.push([x, m, iy, ei, kga]);
        pieces.push(Piece::Uniform {
            length: len,
            m,
            iy,
            ei,
            kga,
        });
    }
    (rows, pieces)
}

fn compare(rows: &Rows, pieces: &[Piece], elements: usize, count: usize) -> f64 {
    let d = modes(&ship(&ship_toml(100.0, rows, &[], elements, count)));
    let fe = flexible_omegas(&d);
    let top = fe[count - 1] * 1.02;
    let exact = natural_frequencies(pieces, 0.05 * fe[0], top, 20_000);
    max_relative_error(&fe, &exact)
}

#[test]
fn uniform_beam_with_shear_and_rotary_inertia() {
    let (rows, pieces) = shear_beam();
    let err = compare(&rows, &pieces, 100, 6);
    eprintln!("uniform Timoshenko (Phi = 0.12), 100 elements, 6 modes: max rel. error {err:.2e}");
    assert!(err < 1e-4, "{err}");
}

#[test]
fn stepped_non_uniform_beam() {
    let (rows, pieces) = stepped_beam();
    let err = compare(&rows, &pieces, 100, 6);
    eprintln!("stepped Timoshenko, 100 elements, 6 modes: max rel. error {err:.2e}");
    assert!(err < 1e-4, "{err}");
}

#[test]
fn second_spectrum_above_the_shear_cut_off_is_counted_honestly() {
    // Short, deep beam: ω_c = √(kGA/I_y) ≈ 365 rad/s lies between the first
    // flexible modes, so the second spectrum interleaves with the first.
    // Every exact root below the highest computed mode must appear once.
    let (l, m, iy, ei, kga) = (10.0, 1000.0, 2250.0, 1.0e9, 3.0e8);
    let rows = uniform(l, m, iy, ei, kga);
    let d = modes(&ship(&ship_toml(l, &rows, &[], 400, 12)));
    let fe = flexible_omegas(&d);
    let cutoff = (kga / iy).sqrt();
    let above = d.modes.iter().filter(|m| m.above_shear_cutoff).count();
    assert!(above >= 6, "expected modes above the cut-off, got {above}");
    let exact = natural_frequencies(
        &[Piece::Uniform {
            length: l,
            m,
            iy,
            ei,
            kga,
        }],
        0.05 * fe[0],
        0.5 * (fe[11] + fe[11].max(1.0) * 1.0005),
        200_000,
    );
    let err = max_relative_error(&fe, &exact);
    eprintln!("second spectrum: cut-off {cutoff:.1} rad/s, {above} modes above, 400 elements, max rel. error {err:.2e}");
    assert!(err < 1e-4, "{err}");
}
