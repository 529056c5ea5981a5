//! Froude–Krylov wave excitation of every mode (THEORY.md §6):
//!
//! ```text
//! E_k^FK = ρ g ζ_a ∫ ψ_k(x) e^{−ikx cos β} F(x) dx,
//! F(x) = −∮_C e^{kz} e^{−iky sin β} n₃ dl     (exact contour, per station)
//! ```
//!
//! for the incident wave ζ = ζ_a exp(i(ω_e t − k x' cos β − k y sin β)),
//! with x' = x − x_mid measured from midship (x_mid = L_pp/2): the phase
//! origin of the incident wave is midship (THEORY.md §1: the engine works
//! about midship), so that E_k → ρ g ∫ B ψ_k dx with an O((kL)²) error as
//! the waves get long.
//! F is computed exactly at each station and interpolated along the hull
//! (PCHIP); the phase factor is applied exactly at the quadrature points.

use super::quadrature::HullQuadrature;
use crate::interpolation::Pchip;
use crate::sections::froude_krylov::froude_krylov_integral;
use crate::sections::geometry::SectionShape;
use crate::ship::Hull;
use num_complex::Complex64;

/// E_k^FK per unit wave amplitude for wavenumber `k`, heading `beta`
/// (rad) and wave phase origin `x_mid` (m from the AP; midship), N per unit
/// modal coordinate.
pub fn froude_krylov_excitation(
    q: &HullQuadrature,
    hull: &Hull,
    k: f64,
    beta: f64,
    x_mid: f64,
    density: f64,
    gravity: f64,
) -> Vec<Complex64> {
    let xs: Vec<f64> = hull.stations.iter().map(|s| s.x).collect();
    let f: Vec<f64> = hull
        .stations
        .iter()
        .map(|s| {
            if s.contour.is_empty() {
                0.0
            } else {
                froude_krylov_integral(&SectionShape::new(s.contour.clone()), k, beta.sin())
            }
        })
        .collect();
    let profile = Pchip::new(xs, f);
    let n = q.modes();
    let mut e = vec![Complex64::new(0.0, 0.0); n];
    for (i, &x) in q.x.iter().enumerate() {
        let phase = Complex64::from_polar(1.0, -k * (x - x_mid) * beta.cos());
        let load = density * gravity * q.weight[i] * profile.at(x) * phase;
        for (r, er) in e.iter_mut().enumerate() {
            *er += load * q.shape[i][r];
        }
    }
    e
}
