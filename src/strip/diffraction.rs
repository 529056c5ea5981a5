//! Diffraction excitation of every mode by the sectional Haskind route
//! with the forward-speed operator (docs/theory.md §6, route 1; M 4-57, 4-91):
//!
//! ```text
//! f^D(x) = −iω_e ρ (ig/ω₀) e^{−ik(x − x_m) cos β} I(x; ω_e, k, β)
//!        = ρ g (ω_e/ω₀) e^{−ik(x − x_m) cos β} I
//! E_k^D  = ∫ [ ψ_k + (U/(iω_e)) ψ_k' ] f^D(x) dx
//! ```
//!
//! with I = ∮ φ₃(ω_e) ∂/∂n[e^{kz} cos(k y sin β)] dl the sectional Haskind
//! integral of the 2-D heave radiation potential at the encounter
//! frequency ([`crate::sections::diffraction::haskind_integral`]). The
//! sections are solved once per hull on an encounter-frequency grid; I is
//! evaluated for the condition's k and β at the grid frequencies next to
//! ω_e and interpolated (PCHIP on the 4 grid points that determine it, real
//! and imaginary parts), then along the hull. For pitch ψ = −x this is the
//! STF diffraction moment with its (x + U/(iω)) factor.

use super::excitation::{incident_phase, station_shapes};
use super::quadrature::HullQuadrature;
use crate::interpolation::{pchip_slopes_into, HermiteWeights, Pchip, PchipSampler};
use crate::sections::hull::{HaskindScratch, HullSections};
use crate::water::Water;
use num_complex::Complex64;

/// A wave condition seen by the ship.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Encounter {
    /// Wave (absolute) frequency ω₀, rad/s.
    pub omega_wave: f64,
    /// Encounter frequency ω_e, rad/s (any sign; |ω_e| > 0).
    pub omega_encounter: f64,
    /// Wavenumber k, rad/m.
    pub wavenumber: f64,
    /// Heading β, rad.
    pub heading: f64,
    /// Ship speed U, m/s.
    pub speed: f64,
    /// Phase origin of the wave (midship), m from the AP.
    pub x_mid: f64,
    /// Water depth h, m (None: deep).
    pub depth: Option<f64>,
}

impl Encounter {
    /// The incident-wave phase e^{−ik(x − x_m) cos β} at every point of `xs`.
    pub fn phase(&self, xs: &[f64]) -> Vec<Complex64> {
        incident_phase(self.wavenumber, self.heading, self.x_mid, xs)
    }
}

/// Sectional diffraction force f^D at each quadrature point, N/m per unit
/// wave amplitude.
pub fn sectional_diffraction(
    q: &HullQuadrature,
    sections: &HullSections,
    e: &Encounter,
    water: &Water,
) -> Vec<Complex64> {
    let xs: Vec<f64> = sections.stations.iter().map(|s| s.x).collect();
    let sampler = PchipSampler::new(xs, &q.x);
    sectional_diffraction_with_phase(&sampler, sections, e, &e.phase(&q.x), water)
}

/// [`sectional_diffraction`] with the incident phase at the quadrature
/// points already computed (shared with the Froude–Krylov force) and the
/// PCHIP `sampler` from the stations to the quadrature points.
pub fn sectional_diffraction_with_phase(
    sampler: &PchipSampler,
    sections: &HullSections,
    e: &Encounter,
    phase: &[Complex64],
    water: &Water,
) -> Vec<Complex64> {
    let sin_beta = e.heading.sin();
    let grid = &sections.omega;
    // Sections are solved at |ω_e|; at negative ω_e the contour potential
    // (and so I) is the complex conjugate of the one at |ω_e|.
    let w_abs = e.omega_encounter.abs();
    // PCHIP on the cell [j − 1, j] uses the slopes at its ends, which
    // depend only on their neighbours: the 4 points j − 2 … j + 1 give the
    // same value as the whole grid (also at the grid ends, where the
    // one-sided end slope uses the first three points).
    let j = grid.partition_point(|&w| w < w_abs);
    let lo = j.saturating_sub(2);
    let hi = (lo + 4).min(grid.len());
    let lo = hi.saturating_sub(4);
    let window = &grid[lo..hi];
    let sign = if e.omega_encounter < 0.0 { -1.0 } else { 1.0 };
    let n = window.len();
    let at = HermiteWeights::new(window, w_abs);
    let mut scratch = HaskindScratch::default();
    let integrals = sections.per_shape(|s| {
        // At most four values: fixed buffers, no allocation per station.
        let mut values = [Complex64::new(0.0, 0.0); 4];
        sections.haskind_window_into(
            s,
            lo..hi,
            e.wavenumber,
            sin_beta,
            &mut scratch,
            &mut values[..n],
        );
        let part = |f: fn(&Complex64) -> f64| {
            let (mut y, mut slope) = ([0.0; 4], [0.0; 4]);
            for (y, v) in y.iter_mut().zip(&values[..n]) {
                *y = f(v);
            }
            pchip_slopes_into(window, &y[..n], &mut slope[..n]);
            at.combine(&y[..n], &slope[..n])
        };
        (part(|v| v.re), sign * part(|v| v.im))
    });
    let (re, im): (Vec<f64>, Vec<f64>) = integrals.into_iter().unzip();
    let (re, im) = (sampler.sample(&re), sampler.sample(&im));
    let factor = water.density * water.gravity * e.omega_encounter / e.omega_wave;
    re.iter()
        .zip(&im)
        .zip(phase)
        .map(|((&r, &i), phase)| factor * phase * Complex64::new(r, i))
        .collect()
}

/// E_k^D for every mode, N per unit modal coordinate and wave amplitude.
pub fn diffraction_excitation(
    q: &HullQuadrature,
    sections: &HullSections,
    e: &Encounter,
    water: &Water,
) -> Vec<Complex64> {
    let f = sectional_diffraction(q, sections, e, water);
    q.generalized_force(&f, Some(&speed_moment(&f, e)))
}

/// R = (U/(iω_e)) f^D: the ψ' weight of the diffraction load in the weak
/// form E_k = ∫ (ψ_k f^D + ψ_k' R) dx.
pub fn speed_moment(f: &[Complex64], e: &Encounter) -> Vec<Complex64> {
    let speed_term = Complex64::new(0.0, -e.speed / e.omega_encounter); // U/(iω_e)
    f.iter().map(|v| speed_term * v).collect()
}

/// Sectional diffraction force by the relative-motion route with the
/// Smith mean depth (docs/theory.md §6, route 2; M 4-91):
/// f^D = (iω_e)(iω₀) e^{−k d̄} e^{−ik(x − x_m) cos β} m̃(x),
/// m̃ = a + b/(iω_e), e^{−k d̄} = F(x; k, β = 180°)/B(x). It approaches
/// route 1 as the waves get long (both tend to −ω² m̃ at zero speed).
pub fn relative_motion_sectional_diffraction(
    q: &HullQuadrature,
    hull: &crate::ship::Hull,
    table: &dyn super::sectional::SectionalCoefficients,
    e: &Encounter,
) -> Vec<Complex64> {
    use crate::sections::froude_krylov::froude_krylov_integral;
    let xs: Vec<f64> = hull.stations.iter().map(|s| s.x).collect();
    let attenuation: Vec<f64> = station_shapes(hull)
        .iter()
        .zip(&hull.stations)
        .map(|(shape, s)| match shape {
            Some(shape) if s.beam() > 0.0 => {
                froude_krylov_integral(shape, e.wavenumber, 0.0, e.depth) / s.beam()
            }
            _ => 0.0,
        })
        .collect();
    let attenuation = Pchip::new(xs, attenuation);
    let we = e.omega_encounter;
    let (a, b) = table.profile(&q.x, we.abs());
    let phase = e.phase(&q.x);
    q.x.iter()
        .enumerate()
        .map(|(i, &x)| {
            let m = Complex64::new(a[i], -b[i] / we); // a + b/(iω_e)
            -we * e.omega_wave * attenuation.at(x) * phase[i] * m
        })
        .collect()
}

/// E_k^D by route 2 (see [`relative_motion_sectional_diffraction`]).
pub fn relative_motion_diffraction_excitation(
    q: &HullQuadrature,
    hull: &crate::ship::Hull,
    table: &dyn super::sectional::SectionalCoefficients,
    e: &Encounter,
) -> Vec<Complex64> {
    let f = relative_motion_sectional_diffraction(q, hull, table, e);
    q.generalized_force(&f, Some(&speed_moment(&f, e)))
}
