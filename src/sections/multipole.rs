//! Heave radiation of a mapped section (a Lewis form, or any close-fit
//! conformal map, [`super::conformal`]) by multipole expansion (Ursell
//! 1949; Tasai 1959; Porter 1960 for multi-parameter maps), the
//! independent second method of docs/theory.md §4.10.
//!
//! In the mapped plane ζ (fluid: |ζ| > 1, Im ζ < 0) the potential is
//!
//! ```text
//! φ = A G₀(P) + Σ_{m=1}^{N} p_m Re F_m(ζ),
//! F_m = ζ^{−2m} + iKM [ ζ^{1−2m}/(2m−1) − Σ_j (2j−1) a_{2j−1} ζ^{−(2j−1)−2m}/(2m+2j−1) ]
//! ```
//!
//! for Z = M (ζ + Σ_j a_{2j−1} ζ^{−(2j−1)}) (the Lewis form: a₁, a₃).
//!
//! G₀ is the pulsating source at the origin (`super::green`), which
//! carries the radiated waves. Each F_m is analytic, decays at infinity and
//! satisfies the free-surface condition K φ − φ_z = 0 exactly: on the real
//! ζ axis Z' is real, Re F_m = ρ^{−2m} and ∂/∂η Re F_m = −K Z'(ρ) ρ^{−2m}.
//! The body condition ∂φ/∂n = n_z is imposed in the least-squares sense at
//! 4(N+1) points on the contour; a and b follow from the same pressure
//! integral as the close-fit method. Convergence in N is algebraic, not
//! exponential: the body meets the free surface at a right angle, where
//! the solution is singular (on the semicircle 16 and 32 terms agree to
//! 1e-4 in a and 5e-4 in b, tests/sections/multipole.rs; the antisymmetric
//! multipoles converge as N⁻², [`super::multipole_antisymmetric`]).

use super::conformal::{ConformalMap, SectionMap};
use super::green::pulsating_source;
use crate::quadrature::GAUSS8;
use crate::water::Water;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// Heave coefficients of a mapped section by multipoles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultipoleHeave {
    /// a(ω), kg/m.
    pub added_mass: f64,
    /// b(ω), kg/(m s).
    pub damping: f64,
    /// Root-mean-square residual of the body condition (dimensionless).
    pub residual: f64,
}

/// Solves with `terms` multipoles at frequency `omega`.
pub fn heave_multipole(
    section: &impl SectionMap,
    omega: f64,
    water: &Water,
    terms: usize,
) -> MultipoleHeave {
    let form = &section.conformal_map();
    let k = water.wave_number(omega);
    let unknowns = terms + 1;
    let points = 4 * unknowns;
    // Collocation at θ_j = −π/2 (1 − (j + ½)/points), keel to waterline.
    let thetas: Vec<f64> = (0..points)
        .map(|j| -std::f64::consts::FRAC_PI_2 * (1.0 - (j as f64 + 0.5) / points as f64))
        .collect();
    let mut a = DMatrix::<Complex64>::zeros(points, unknowns);
    let mut rhs = DVector::<Complex64>::zeros(points);
    for (row, &theta) in thetas.iter().enumerate() {
        let (p, normal) = point_and_normal(form, theta);
        rhs[row] = Complex64::new(normal[1], 0.0);
        let basis = basis_gradients(form, k, theta, p, terms);
        for (col, g) in basis.iter().enumerate() {
            a[(row, col)] = g[0] * normal[0] + g[1] * normal[1];
        }
    }
    // Least squares by SVD (robust to the near-dependence of high terms).
    let svd = a.clone().svd(true, true);
    let coefficients = svd
        .solve(&rhs, 1e-13)
        .unwrap_or_else(|_| DVector::zeros(unknowns));
    let residual = ((&a * &coefficients - &rhs).norm_squared() / points as f64).sqrt();

    // Pressure integral −ρ ∮ φ n_z dl over both sides, Gauss on θ panels.
    let mut force = Complex64::new(0.0, 0.0);
    let segments = 200;
    let h = std::f64::consts::FRAC_PI_2 / segments as f64;
    for s in 0..segments {
        for (t, w) in GAUSS8 {
            let theta = -std::f64::consts::FRAC_PI_2 + (s as f64 + t) * h;
            let zeta = Complex64::from_polar(1.0, theta);
            let (p, normal) = point_and_normal(form, theta);
            let ds = (form.derivative(zeta) * Complex64::i() * zeta).norm() * h * w;
            let phi: Complex64 = basis_values(form, k, theta, p, terms)
                .iter()
                .zip(coefficients.iter())
                .map(|(b, c)| b * c)
                .sum();
            force += phi * normal[1] * ds;
        }
    }
    let coefficient = -2.0 * water.density * force;
    MultipoleHeave {
        added_mass: coefficient.re,
        damping: -omega * coefficient.im,
        residual,
    }
}

/// Contour point and unit normal (into the fluid) at θ.
fn point_and_normal(form: &ConformalMap, theta: f64) -> ([f64; 2], [f64; 2]) {
    let zeta = Complex64::from_polar(1.0, theta);
    let z = form.map(zeta);
    // Tangent dZ/dθ = i ζ Z'(ζ), pointing keel → waterline as θ increases.
    let t = Complex64::i() * zeta * form.derivative(zeta);
    let t = t / t.norm();
    ([z.re, z.im], [t.im, -t.re])
}

fn multipole(form: &ConformalMap, k: f64, m: usize, zeta: Complex64) -> (Complex64, Complex64) {
    let n = 2 * m as i32;
    let c = Complex64::i() * k * form.scale;
    let mut f = zeta.powi(1 - n) / (n - 1) as f64;
    let mut df = -zeta.powi(-n);
    for (j, a) in form.coefficients.iter().enumerate() {
        let odd = (2 * j + 1) as i32; // 2j − 1 for j from 1
        f -= odd as f64 * a * zeta.powi(-odd - n) / (n + odd) as f64;
        df += odd as f64 * a * zeta.powi(-odd - 1 - n);
    }
    (
        zeta.powi(-n) + c * f,
        -(n as f64) * zeta.powi(-n - 1) + c * df,
    )
}

/// Values of the basis functions (source, then `terms` multipoles) at θ.
fn basis_values(
    form: &ConformalMap,
    k: f64,
    theta: f64,
    p: [f64; 2],
    terms: usize,
) -> Vec<Complex64> {
    let zeta = Complex64::from_polar(1.0, theta);
    std::iter::once(pulsating_source(k, p, [0.0, 0.0]).value)
        .chain((1..=terms).map(|m| Complex64::new(multipole(form, k, m, zeta).0.re, 0.0)))
        .collect()
}

/// Gradients [∂/∂y, ∂/∂z] of the basis functions at θ: for φ = Re F(ζ),
/// φ_y − i φ_z = dF/dZ = F'(ζ)/Z'(ζ).
fn basis_gradients(
    form: &ConformalMap,
    k: f64,
    theta: f64,
    p: [f64; 2],
    terms: usize,
) -> Vec<[Complex64; 2]> {
    let zeta = Complex64::from_polar(1.0, theta);
    let source = pulsating_source(k, p, [0.0, 0.0]);
    let dz_dzeta = form.derivative(zeta);
    std::iter::once([source.d_dy, source.d_dz])
        .chain((1..=terms).map(|m| {
            let d = multipole(form, k, m, zeta).1 / dz_dzeta;
            [Complex64::new(d.re, 0.0), Complex64::new(-d.im, 0.0)]
        }))
        .collect()
}
