//! A uniform Timoshenko beam carrying point masses, against the exact
//! transfer-matrix solution with jump conditions (ΔQ = −ω² M_p w,
//! ΔM = −ω² J φ). Tolerance 1e-4 relative (acceptance).

use super::reference::{natural_frequencies, Piece};
use super::support::*;

fn segment(length: f64) -> Piece {
    Piece::Uniform {
        length,
        m: 25_000.0,
        iy: 25_000.0 * 4.0,
        ei: 2.0e11,
        kga: 1.0e10,
    }
}

#[test]
fn central_point_mass() {
    let (mp, j) = (0.3 * 25_000.0 * 100.0, 4.0e7);
    let rows = uniform(100.0, 25_000.0, 1.0e5, 2.0e11, 1.0e10);
    let d = modes(&ship(&ship_toml(100.0, &rows, &[[50.0, mp, j]], 100, 5)));
    let fe = flexible_omegas(&d);
    let pieces = [
        segment(50.0),
        Piece::Point {
            mass: mp,
            inertia: j,
        },
        segment(50.0),
    ];
    let exact = natural_frequencies(&pieces, 0.05 * fe[0], fe[4] * 1.01, 20_000);
    let err = max_relative_error(&fe, &exact);
    eprintln!("central point mass: max rel. error {err:.2e}");
    assert!(err < 1e-4, "{err}");
    // Symmetric modes (2, 4, 6-node) feel the mass, antisymmetric ones not:
    // the 3-node frequency equals the one of the bare beam with M_p ignored
    // only for J = 0, so here just check ordering is preserved.
    assert!(fe.windows(2).all(|w| w[0] < w[1]));
}

#[test]
fn off_centre_point_mass_between_stations() {
    let mp = 0.2 * 25_000.0 * 100.0;
    let rows = uniform(100.0, 25_000.0, 1.0e5, 2.0e11, 1.0e10);
    let d = modes(&ship(&ship_toml(100.0, &rows, &[[37.3, mp, 0.0]], 100, 5)));
    let fe = flexible_omegas(&d);
    let pieces = [
        segment(37.3),
        Piece::Point {
            mass: mp,
            inertia: 0.0,
        },
        segment(62.7),
    ];
    let exact = natural_frequencies(&pieces, 0.05 * fe[0], fe[4] * 1.01, 20_000);
    let err = max_relative_error(&fe, &exact);
    eprintln!("off-centre point mass: max rel. error {err:.2e}");
    assert!(err < 1e-4, "{err}");
    assert!(
        d.x().iter().any(|&x| (x - 37.3).abs() < 1e-9),
        "node at the point mass"
    );
}
