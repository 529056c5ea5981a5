//! Froude–Krylov wave excitation of every mode (docs/theory.md §6):
//!
//! ```text
//! E_k^FK = ρ g ζ_a ∫ ψ_k(x) e^{−ikx cos β} F(x) dx,
//! F(x) = −∮_C f(z) e^{−iky sin β} n₃ dl     (exact contour, per station)
//! ```
//!
//! for the incident wave ζ = ζ_a exp(i(ω_e t − k x' cos β − k y sin β)),
//! f(z) the depth factor (e^{kz} in deep water, cosh k(z+h)/cosh kh in
//! depth h), with x' = x − x_mid measured from midship (x_mid = L_pp/2): the phase
//! origin of the incident wave is midship (docs/theory.md §1.3; positions
//! stay measured from the AP), so that E_k → ρ g ∫ B ψ_k dx as the waves
//! get long (the error is of first order in k: a real −ρ g k ∫ ψ_k A dx and
//! an imaginary phase term; only the phase part's effect on |E| is of
//! second order, docs/theory.md §6.2).
//! F is computed exactly at each station and interpolated along the hull
//! (PCHIP); the phase factor is applied exactly at the quadrature points.

use super::quadrature::HullQuadrature;
use crate::interpolation::PchipSampler;
use crate::sections::froude_krylov::froude_krylov_integral;
use crate::sections::geometry::SectionShape;
use crate::ship::Hull;
use crate::simd::cis_all;
use crate::water::Water;
use num_complex::Complex64;

/// The incident-wave phase e^{−ik(x − x_mid) cos β} at every point of
/// `xs` (docs/theory.md §6; midship phase origin, see the module doc).
pub fn incident_phase(k: f64, beta: f64, x_mid: f64, xs: &[f64]) -> Vec<Complex64> {
    let kc = k * beta.cos();
    let theta: Vec<f64> = xs.iter().map(|&x| -kc * (x - x_mid)).collect();
    cis_all(&theta)
}

/// Sectional Froude–Krylov force ρ g F(x) e^{−ik(x − x_mid) cos β} at
/// the quadrature points, N/m per unit wave amplitude, from F at the
/// stations `f_stations` (interpolated along the hull with PCHIP by
/// `sampler`, stations → quadrature points) and the incident phase at the
/// quadrature points ([`incident_phase`]).
pub fn froude_krylov_sectional(
    sampler: &PchipSampler,
    f_stations: &[f64],
    phase: &[Complex64],
    water: &Water,
) -> Vec<Complex64> {
    sampler
        .sample(f_stations)
        .iter()
        .zip(phase)
        .map(|(f, phase)| water.density * water.gravity * f * phase)
        .collect()
}

/// F(x) of every station for wavenumber `k` and heading `beta` in water
/// of depth `depth` (None: deep).
pub fn station_integrals(
    shapes: &[Option<SectionShape>],
    k: f64,
    beta: f64,
    depth: Option<f64>,
) -> Vec<f64> {
    shapes
        .iter()
        .map(|s| station_integral(s.as_ref(), k, beta, depth))
        .collect()
}

/// F(x) of one station (0 without immersed contour).
pub fn station_integral(
    shape: Option<&SectionShape>,
    k: f64,
    beta: f64,
    depth: Option<f64>,
) -> f64 {
    shape.map_or(0.0, |s| froude_krylov_integral(s, k, beta.sin(), depth))
}

/// The contour of every station as a [`SectionShape`] (None when empty).
pub fn station_shapes(hull: &Hull) -> Vec<Option<SectionShape>> {
    hull.stations
        .iter()
        .map(|s| (!s.contour.is_empty()).then(|| SectionShape::new(s.contour.clone())))
        .collect()
}

/// E_k^FK per unit wave amplitude for wavenumber `k`, heading `beta`
/// (rad) and wave phase origin `x_mid` (m from the AP; midship), N per unit
/// modal coordinate.
pub fn froude_krylov_excitation(
    q: &HullQuadrature,
    hull: &Hull,
    k: f64,
    beta: f64,
    x_mid: f64,
    water: &Water,
) -> Vec<Complex64> {
    let xs: Vec<f64> = hull.stations.iter().map(|s| s.x).collect();
    let f = station_integrals(&station_shapes(hull), k, beta, water.depth.metres());
    let phase = incident_phase(k, beta, x_mid, &q.x);
    let sampler = PchipSampler::new(xs, &q.x);
    let p = froude_krylov_sectional(&sampler, &f, &phase, water);
    q.generalized_force(&p, None)
}
