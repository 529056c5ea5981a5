//! Heave wave excitation of a section in beam seas at zero speed
//! (docs/theory.md §6), by direct diffraction and by the sectional Haskind
//! relation, plus the Froude–Krylov part.
//!
//! Incident wave of unit amplitude travelling to +y (β = 90°):
//! ζ = e^{i(ωt − ky)}, φ_I = (ig/ω) e^{kz} e^{−iky}, k = ω²/g. For the
//! vertical force on a symmetric section only the symmetric part
//! φ_I,s = (ig/ω) e^{kz} cos ky matters. With p = −ρ iω φ and n into the
//! fluid, the vertical force is f = iωρ ∮ φ n_z dl:
//!
//! ```text
//! f^FK = iωρ ∮ φ_I n_z dl          = ρ g F(x)            (see froude_krylov)
//! f^D  = iωρ ∮ φ_D n_z dl,   ∂φ_D/∂n = −∂φ_I/∂n          (direct)
//!      = −iωρ ∮ φ₃ ∂φ_I/∂n dl                              (Haskind)
//! ```
//!
//! The Haskind form follows from Green's theorem between φ_D and the heave
//! radiation potential φ₃ (∂φ₃/∂n = n_z), both outgoing and satisfying the
//! free-surface condition; it needs only φ₃ on the contour, which the
//! strip-theory stage reuses for every heading and speed.

use super::froude_krylov::froude_krylov_integral;
use super::geometry::{SectionMesh, SectionShape};
use super::panel::Panel;
use super::radiation::{Frequency, HeaveRadiation, SymmetricSolution};
use crate::error::SectionError;
use crate::simd::{exp4_modulus_parts, weighted_sum};
use crate::water::Water;
use num_complex::Complex64;

/// Sectional vertical wave forces per unit length and unit wave amplitude,
/// N/m per m, complex amplitudes for exp(+iωt).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamSeaHeaveExcitation {
    /// ρ g F(x).
    pub froude_krylov: Complex64,
    /// Diffraction force from the directly solved diffraction potential.
    pub diffraction_direct: Complex64,
    /// Diffraction force by the sectional Haskind relation.
    pub diffraction_haskind: Complex64,
}

/// ∂φ_I,s/∂n at a panel midpoint (symmetric incident potential
/// (ig/ω) f(z) cos ky, f the depth factor: e^{kz} in deep water).
fn incident_normal_velocity(panel: &Panel, omega: f64, water: &Water) -> Complex64 {
    let k = water.wave_number(omega);
    let [y, z] = panel.midpoint();
    let n = panel.normal();
    let (f, df) = (water.depth_factor(k, z), water.depth_factor_slope(k, z));
    Complex64::new(0.0, water.gravity / omega)
        * (-k * f * (k * y).sin() * n[0] + df * (k * y).cos() * n[1])
}

/// The sectional Haskind integral for heave:
/// I = ∮ φ₃ ∂/∂n [f(z) cos(k y sin β)] dl over both sides (f = e^{kz} in
/// deep water, cosh k(z + h)/cosh kh in depth h), with φ₃ the
/// heave radiation potential on the contour (midpoint rule on the panels;
/// the antisymmetric part of the incident wave does not excite heave of a
/// symmetric section). The sectional diffraction force is then
/// f^D = −iω_e ρ (ig/ω₀) e^{−ik(x − x_m) cos β} I (docs/theory.md §6, route 1).
pub fn haskind_integral(
    mesh: &SectionMesh,
    potential: &[Complex64],
    k: f64,
    sin_beta: f64,
    depth: Option<f64>,
) -> Complex64 {
    haskind_with_weights(&haskind_weights(mesh, k, sin_beta, depth), potential)
}

/// The panel weights 2 ∂/∂n[f(z) cos(k y sin β)] L of the Haskind
/// integral on `mesh` (reusable for every potential on the same mesh),
/// f(z) the incident wave's depth factor in water of depth `depth` (None:
/// deep, f = e^{kz}; [`incident_depth_weight`]).
pub fn haskind_weights(mesh: &SectionMesh, k: f64, sin_beta: f64, depth: Option<f64>) -> Vec<f64> {
    let mut out = Vec::new();
    haskind_weights_into(mesh, k, sin_beta, depth, &mut out);
    out
}

/// The weight q = e^{−2kh} of e^{−kz} in the incident wave's depth factor
/// f(z) = cosh k(z + h)/cosh kh = (e^{kz} + q e^{−kz})/(1 + q) (0 in deep
/// water).
pub fn incident_depth_weight(k: f64, depth: Option<f64>) -> f64 {
    depth.map_or(0.0, |h| (-2.0 * k * h).exp())
}

/// The bottom's part of the incident wave's depth factor in water of
/// depth h, f(z) = (e^{kz} + q e^{−kz})/(1 + q), q = e^{−2kh}: kept as
/// e^{−kh} so that the image term relative to the free-surface one,
/// r(z) = q e^{−2kz} = (e^{−kh}/e^{kz})², follows from e^{kz} without an
/// exponential of its own (e^{−k(z+h)} ≤ 1 in the fluid, no overflow).
#[derive(Debug, Clone, Copy)]
pub(crate) struct DepthImage {
    /// e^{−kh}.
    below_depth: f64,
    /// 1 + q.
    norm: f64,
}

impl DepthImage {
    /// The image of wave number `k` in water of depth `depth` (None in
    /// deep water, and where q = e^{−2kh} underflows to 0: the depth
    /// factor is then e^{kz} to the last bit, as [`incident_depth_weight`]
    /// has it).
    pub(crate) fn new(k: f64, depth: Option<f64>) -> Option<DepthImage> {
        let q = incident_depth_weight(k, depth);
        let h = depth?;
        (q > 0.0).then(|| DepthImage {
            below_depth: (-k * h).exp(),
            norm: 1.0 + q,
        })
    }

    /// 1 + q.
    pub(crate) fn norm(self) -> f64 {
        self.norm
    }

    /// e^{−k(z+h)} from the free-surface term's e^{kz} = `modulus`.
    pub(crate) fn root_ratio(self, modulus: f64) -> f64 {
        self.below_depth / modulus
    }
}

/// [`haskind_weights`] into `out` (cleared first): for f = e^{kz},
/// w = 2 Re[e^{kz + iky sin β}(k n_z + i k sin β n_y)] L at each midpoint
/// (L n = (Δz, −Δy)); in finite depth the same with e^{−kz} added with
/// weight q and the sum divided by 1 + q (`midpoint_weight`).
pub fn haskind_weights_into(
    mesh: &SectionMesh,
    k: f64,
    sin_beta: f64,
    depth: Option<f64>,
    out: &mut Vec<f64>,
) {
    out.clear();
    exponential_weights(mesh, k, sin_beta, DepthImage::new(k, depth), out);
}

/// The Haskind weight 2 ∂/∂n[f(z) cos(k y sin β)] L of one midpoint
/// from e = e^{kz + iky sin β} and the panel's (Δy, Δz): in deep water
/// 2k (−Δy Re e − sin β Δz Im e); in finite depth the image term
/// q e^{−kz + iky sin β} = r e (r = q e^{−2kz} = t², t = e^{−k(z+h)},
/// [`DepthImage::root_ratio`]) enters with the opposite sign of its
/// z-derivative: 2k [−Δy Re e (1 − r) − sin β Δz Im e (1 + r)]/(1 + q).
#[inline(always)]
fn midpoint_weight(
    k: f64,
    sin_beta: f64,
    e: Complex64,
    image: Option<(DepthImage, f64)>,
    dy: f64,
    dz: f64,
) -> f64 {
    match image {
        None => 2.0 * k * (e.re * -dy - e.im * sin_beta * dz),
        Some((image, t)) => {
            let r = t * t;
            2.0 * k * (e.re * -dy * (1.0 - r) - e.im * sin_beta * dz * (1.0 + r)) / image.norm()
        }
    }
}

/// 2 ∂/∂n[f(z) cos(k y sin β)] L at every body midpoint, appended to
/// `out`, four midpoints at a time ([`crate::simd::exp4_modulus_parts`]:
/// one complex exponential per midpoint in any depth).
fn exponential_weights(
    mesh: &SectionMesh,
    k: f64,
    sin_beta: f64,
    image: Option<DepthImage>,
    out: &mut Vec<f64>,
) {
    let b = k * sin_beta;
    for chunk in mesh.body.chunks(4) {
        let (mut az, mut by, mut dy, mut dz) = ([0.0; 4], [0.0; 4], [0.0; 4], [0.0; 4]);
        for (l, p) in chunk.iter().enumerate() {
            let m = p.midpoint();
            az[l] = k * m[1];
            by[l] = b * m[0];
            dy[l] = p.b[0] - p.a[0];
            dz[l] = p.b[1] - p.a[1];
        }
        let (modulus, re, im) = exp4_modulus_parts(az, by);
        for l in 0..chunk.len() {
            let image = image.map(|i| (i, i.root_ratio(modulus[l])));
            let e = Complex64::new(re[l], im[l]);
            out.push(midpoint_weight(k, sin_beta, e, image, dy[l], dz[l]));
        }
    }
}

/// [`haskind_weights_into`] of a coarse mesh (into `coarse_out`) and of
/// its refinement ([`SectionMesh::refined`]: every panel halved; into
/// `fine_out`) together. Along each coarse panel the first fine midpoint,
/// the coarse midpoint and the second fine midpoint are a quarter panel δ
/// apart, so e^{c} at all three follows from e^{c} at the first and the
/// step e^{c(δ)}: two exponentials per coarse panel instead of three, in
/// any depth (the image term's e^{−k(z+h)} follows from the moduli,
/// `DepthImage::root_ratio`).
pub fn haskind_weights_nested(
    coarse: &SectionMesh,
    k: f64,
    sin_beta: f64,
    depth: Option<f64>,
    coarse_out: &mut Vec<f64>,
    fine_out: &mut Vec<f64>,
) {
    coarse_out.clear();
    fine_out.clear();
    let image = DepthImage::new(k, depth);
    let b = k * sin_beta;
    for chunk in coarse.body.chunks(4) {
        let (mut first, mut first_i) = ([0.0; 4], [0.0; 4]);
        let (mut step, mut step_i) = ([0.0; 4], [0.0; 4]);
        for (l, p) in chunk.iter().enumerate() {
            let (dy, dz) = (p.b[0] - p.a[0], p.b[1] - p.a[1]);
            first[l] = k * (p.a[1] + 0.25 * dz);
            first_i[l] = b * (p.a[0] + 0.25 * dy);
            step[l] = k * 0.25 * dz;
            step_i[l] = b * 0.25 * dy;
        }
        let (e_mod, e_re, e_im) = exp4_modulus_parts(first, first_i);
        let (x_mod, x_re, x_im) = exp4_modulus_parts(step, step_i);
        for (l, p) in chunk.iter().enumerate() {
            let (dy, dz) = (p.b[0] - p.a[0], p.b[1] - p.a[1]);
            let x = Complex64::new(x_re[l], x_im[l]);
            let e1 = Complex64::new(e_re[l], e_im[l]);
            let middle = e1 * x;
            // e^{−k(z+h)} at the three points: from the first, stepping
            // by e^{−kδz} (unused in deep water).
            let (t1, t_step) = match image {
                Some(i) => (i.root_ratio(e_mod[l]), 1.0 / x_mod[l]),
                None => (0.0, 0.0),
            };
            let weight =
                |e, t: f64, dy, dz| midpoint_weight(k, sin_beta, e, image.map(|i| (i, t)), dy, dz);
            coarse_out.push(weight(middle, t1 * t_step, dy, dz));
            fine_out.push(weight(e1, t1, 0.5 * dy, 0.5 * dz));
            fine_out.push(weight(middle * x, t1 * t_step * t_step, 0.5 * dy, 0.5 * dz));
        }
    }
}

/// Σ φ₃ w over the body panels.
pub fn haskind_with_weights(weights: &[f64], potential: &[Complex64]) -> Complex64 {
    weighted_sum(weights, potential)
}

/// Beam-sea heave excitation of `shape` on `mesh` at wave frequency `omega`.
pub fn beam_sea_heave_excitation(
    shape: &SectionShape,
    mesh: &SectionMesh,
    omega: f64,
    water: &Water,
) -> Result<BeamSeaHeaveExcitation, SectionError> {
    let k = water.wave_number(omega);
    let i_omega_rho = Complex64::new(0.0, omega * water.density);
    let direct = SymmetricSolution::new(mesh, Frequency::Finite(omega), water, |p| {
        -incident_normal_velocity(p, omega, water)
    })?;
    let diffraction_direct = 2.0
        * i_omega_rho
        * mesh
            .body
            .iter()
            .zip(&direct.potential)
            .map(|(p, phi)| phi * p.normal()[1] * p.length())
            .sum::<Complex64>();
    let radiation = HeaveRadiation::new(mesh, Frequency::Finite(omega), water)?;
    // −iωρ (ig/ω) I = ρ g I at zero speed.
    let diffraction_haskind = water.density
        * water.gravity
        * haskind_integral(mesh, &radiation.potential, k, 1.0, water.depth.metres());
    Ok(BeamSeaHeaveExcitation {
        froude_krylov: Complex64::new(
            water.density
                * water.gravity
                * froude_krylov_integral(shape, k, 1.0, water.depth.metres()),
            0.0,
        ),
        diffraction_direct,
        diffraction_haskind,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The nested evaluation on a mesh and its refinement against the
    /// weights of each mesh on its own, deep and in depth 3.6 m: 1e-12.
    #[test]
    fn nested_weights_equal_the_weights_of_each_mesh() {
        let shape = SectionShape::new(vec![[0.0, -3.0], [4.0, -3.0], [5.0, -2.0], [5.5, 0.0]]);
        let coarse = shape.mesh(15, 0);
        let fine = coarse.refined();
        for depth in [None, Some(3.6)] {
            for (k, sin_beta) in [(0.05, 0.0), (0.7, 0.5), (3.0, 1.0)] {
                let (mut c, mut f) = (Vec::new(), Vec::new());
                haskind_weights_nested(&coarse, k, sin_beta, depth, &mut c, &mut f);
                for (nested, mesh) in [(&c, &coarse), (&f, &fine)] {
                    let separate = haskind_weights(mesh, k, sin_beta, depth);
                    assert_eq!(nested.len(), separate.len());
                    for (a, b) in nested.iter().zip(&separate) {
                        assert!((a - b).abs() <= 1e-12 * 2.0 * k * 6.0, "{k}: {a} vs {b}");
                    }
                }
            }
        }
    }

    /// The weights against the direct formula
    /// 2 ∂/∂n[f(z) cos(k y sin β)] L at every midpoint, f = e^{kz} in deep
    /// water and cosh k(z + h)/cosh kh in depth h = 3.6 m: 1e-12.
    #[test]
    fn haskind_weights_equal_the_direct_formula() {
        let shape = SectionShape::new(vec![[0.0, -3.0], [4.0, -3.0], [5.0, -2.0], [5.5, 0.0]]);
        let mesh = shape.mesh(40, 0);
        for depth in [None, Some(3.6)] {
            for (k, sin_beta) in [(0.05, 0.0), (0.7, 0.5), (3.0, 1.0)] {
                let w = haskind_weights(&mesh, k, sin_beta, depth);
                for (p, w) in mesh.body.iter().zip(&w) {
                    let [y, z] = p.midpoint();
                    let n = p.normal();
                    let ks = k * sin_beta;
                    let (f, df) = match depth {
                        None => ((k * z).exp(), k * (k * z).exp()),
                        Some(h) => (
                            (k * (z + h)).cosh() / (k * h).cosh(),
                            k * (k * (z + h)).sinh() / (k * h).cosh(),
                        ),
                    };
                    let direct = 2.0
                        * (-f * ks * (ks * y).sin() * n[0] + df * (ks * y).cos() * n[1])
                        * p.length();
                    assert!(
                        (w - direct).abs() <= 1e-12 * (2.0 * k * p.length()),
                        "{k} {depth:?}: {w} vs {direct}"
                    );
                }
            }
        }
    }
}
