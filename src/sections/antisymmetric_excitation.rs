//! Sectional sway force and roll moment of an oblique incident wave, deep
//! water, zero speed at the section (docs/theory.md §11; the heave
//! counterparts are [`super::froude_krylov`] and [`super::diffraction`],
//! §6.2–6.3): Froude–Krylov on the exact contour, the Haskind integrals of
//! the sway and roll potentials, and a direct beam-sea diffraction solve.
//!
//! Incident wave of unit amplitude at the section (the x phase
//! e^{−ikx cos β} is strip theory's): ζ = e^{i(ωt − k y sin β)},
//! φ_I = (ig/ω) e^{kz} e^{−iky sin β}, k = ω²/g. Its even part
//! e^{kz} cos(k y sin β) drives heave; its odd part
//! −i e^{kz} sin(k y sin β) drives sway (n₂ = n_y) and roll about the
//! origin (n₄ = y n_z − z n_y). With p = −iωρφ and n into the fluid the
//! force (moment) on the section is f_j = iωρ ∮ φ n_j dl:
//!
//! ```text
//! f_j^FK = iωρ ∮ φ_I n_j dl = ρ g F_j,   F_j = −∮ e^{kz} e^{−iky sin β} n_j dl
//!                                            = 2i ∫_half e^{kz} sin(k y sin β) n_j dl
//! f_j^D  = iωρ ∮ φ_D n_j dl,   ∂φ_D/∂n = −∂φ_I/∂n                        (direct)
//!        = −iωρ ∮ φ_j ∂φ_I/∂n dl = −iωρ (ig/ω) I_j = ρ g I_j             (Haskind)
//! I_j    = ∮ φ_j ∂/∂n[e^{kz} e^{−iky sin β}] dl = −i Σ_half φ_j w,
//!     w  = 2 ∂/∂n[e^{kz} sin(k y sin β)] L
//! ```
//!
//! (only the odd part of the incident wave survives against the odd φ_j;
//! the factor 2 is the port half, where both factors change sign). I_j is
//! the heave code's Haskind integral with φ₃ replaced by φ_j
//! ([`super::diffraction::haskind_integral`]), so strip theory's
//! forward-speed form f^D = −iω_e ρ (ig/ω₀) e^{−ik(x − x_m) cos β} I
//! applies unchanged. On the starboard half (keel → waterline) with
//! L n = (Δz, −Δy): n₂ dl = dz, n₄ dl = −y dy − z dz. A rectangle of
//! half beam b, draft T, with a = k sin β:
//!
//! ```text
//! F₂ = 2i sin(ab) (1 − e^{−kT})/k
//! F₄ = 2i [−e^{−kT} (sin ab/a² − b cos ab/a) − sin(ab) (e^{−kT}(T/k + 1/k²) − 1/k²)]
//! ```
//!
//! (tests/sections/sway_roll.rs checks the contour integral against them).

use super::antisymmetric::{roll_normal, AntisymmetricSolution, SwayRollRadiation};
use super::geometry::{SectionMesh, SectionShape};
use super::panel::Panel;
use super::radiation::Frequency;
use crate::error::SectionError;
use crate::quadrature::GAUSS8;
use crate::water::Water;
use num_complex::Complex64;

/// F_j = −∮ e^{kz} e^{−iky sin β} n_j dl for [sway, roll] on the exact
/// (polyline) contour of `shape`, per unit wave amplitude (the force is
/// ρ g F_j, N/m and N m/m): 2i ∫_half e^{kz} sin(k y sin β) n_j dl, each
/// contour segment by 8-point Gauss–Legendre on pieces of at most 0.5/k
/// (and at most an eighth of the segment): the integrand is entire, so the
/// rule's error is far below rounding (< 1e-15 relative).
pub fn lateral_froude_krylov_integrals(
    shape: &SectionShape,
    k: f64,
    sin_beta: f64,
) -> [Complex64; 2] {
    let a = k * sin_beta;
    let mut sums = [0.0; 2];
    for pair in shape.points().windows(2) {
        let (p0, p1) = (pair[0], pair[1]);
        let (dy, dz) = (p1[0] - p0[0], p1[1] - p0[1]);
        let length = dy.hypot(dz);
        if length == 0.0 {
            continue;
        }
        let pieces = ((k.max(a.abs()) * length / 0.5).ceil() as usize).max(8);
        for m in 0..pieces {
            for &(t, w) in &GAUSS8 {
                let s = (m as f64 + t) / pieces as f64;
                let (y, z) = (p0[0] + s * dy, p0[1] + s * dz);
                let f = (k * z).exp() * (a * y).sin() * w / pieces as f64;
                // n₂ dl = dz, n₄ dl = −y dy − z dz (per unit parameter).
                sums[0] += f * dz;
                sums[1] += f * (-y * dy - z * dz);
            }
        }
    }
    sums.map(|s| Complex64::new(0.0, 2.0 * s))
}

/// The panel weights w = 2 ∂/∂n[e^{kz} sin(k y sin β)] L of the lateral
/// Haskind integral on `mesh` (reusable for every potential on it):
/// 2 k e^{kz} (sin β cos(k y sin β) n_y + sin(k y sin β) n_z) L at each
/// midpoint.
pub fn lateral_haskind_weights(mesh: &SectionMesh, k: f64, sin_beta: f64) -> Vec<f64> {
    let a = k * sin_beta;
    mesh.body
        .iter()
        .map(|p| {
            let ([y, z], [ny, nz]) = (p.midpoint(), p.normal());
            let e = (k * z).exp();
            2.0 * k * e * (sin_beta * (a * y).cos() * ny + (a * y).sin() * nz) * p.length()
        })
        .collect()
}

/// I_j = ∮ φ_j ∂/∂n[e^{kz} e^{−iky sin β}] dl = −i Σ φ_j w with the
/// [`lateral_haskind_weights`] w and φ_j the sway or roll potential at
/// the body midpoints of `mesh` ([`SwayRollRadiation::potential`]). The
/// sectional force (moment) is ρ g I_j at zero speed (module doc).
pub fn lateral_haskind_integral(
    mesh: &SectionMesh,
    potential: &[Complex64],
    k: f64,
    sin_beta: f64,
) -> Complex64 {
    let weights = lateral_haskind_weights(mesh, k, sin_beta);
    let sum: Complex64 = weights.iter().zip(potential).map(|(w, p)| p * w).sum();
    Complex64::new(0.0, -1.0) * sum
}

/// Sectional sway force (N/m) and roll moment (N m/m) per unit wave
/// amplitude in beam seas (β = 90°), complex amplitudes for e^{+iωt},
/// [sway, roll].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamSeaLateralExcitation {
    /// ρ g F_j (Froude–Krylov, exact contour).
    pub froude_krylov: [Complex64; 2],
    /// Diffraction from the directly solved antisymmetric scattering
    /// potential.
    pub diffraction_direct: [Complex64; 2],
    /// Diffraction by the Haskind relation, ρ g I_j.
    pub diffraction_haskind: [Complex64; 2],
}

/// ∂φ_I,odd/∂n at a panel midpoint, beam seas: φ_I,odd = (g/ω) e^{kz} sin ky.
fn odd_incident_normal_velocity(panel: &Panel, omega: f64, k: f64, gravity: f64) -> Complex64 {
    let ([y, z], [ny, nz]) = (panel.midpoint(), panel.normal());
    let e = (k * z).exp();
    Complex64::new(
        gravity / omega * k * e * ((k * y).cos() * ny + (k * y).sin() * nz),
        0.0,
    )
}

/// Beam-sea sway and roll excitation of `shape` on `mesh` at wave
/// frequency `omega` (deep water): Froude–Krylov, direct diffraction
/// (∂φ_D/∂n = −∂φ_I,odd/∂n solved by [`AntisymmetricSolution`]) and
/// Haskind (the radiation potentials of [`SwayRollRadiation`]).
pub fn beam_sea_lateral_excitation(
    shape: &SectionShape,
    mesh: &SectionMesh,
    omega: f64,
    water: &Water,
) -> Result<BeamSeaLateralExcitation, SectionError> {
    let k = water.wave_number(omega);
    let frequency = Frequency::Finite(omega);
    let rhs: Vec<Complex64> = mesh
        .body
        .iter()
        .map(|p| -odd_incident_normal_velocity(p, omega, k, water.gravity))
        .collect();
    let direct = AntisymmetricSolution::new(mesh, frequency, water, &[rhs])?;
    let i_omega_rho = Complex64::new(0.0, omega * water.density);
    let diffraction_direct = [0, 1].map(|j| {
        2.0 * i_omega_rho
            * mesh
                .body
                .iter()
                .zip(&direct.potential[0])
                .map(|(p, phi)| {
                    let n = [p.normal()[0], roll_normal(p)][j];
                    phi * n * p.length()
                })
                .sum::<Complex64>()
    });
    let radiation = SwayRollRadiation::new(mesh, frequency, water)?;
    let rho_g = water.density * water.gravity;
    let diffraction_haskind =
        [0, 1].map(|j| rho_g * lateral_haskind_integral(mesh, &radiation.potential[j], k, 1.0));
    let froude_krylov = lateral_froude_krylov_integrals(shape, k, 1.0).map(|f| rho_g * f);
    Ok(BeamSeaLateralExcitation {
        froude_krylov,
        diffraction_direct,
        diffraction_haskind,
    })
}
