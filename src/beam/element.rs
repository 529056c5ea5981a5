//! Two-node Timoshenko beam element with interdependent interpolation
//! (THEORY.md §2, "shape functions free of shear locking").
//!
//! Degrees of freedom (w₁, φ₁, w₂, φ₂): deflection w and bending rotation φ
//! at each node. With ξ = (x − x₁)/l, Φ = 12 EI / (kGA l²) and
//! μ = 1/(1 + Φ), the interpolation solves the homogeneous static Timoshenko
//! equations exactly for uniform properties (Friedman & Kosmatka 1993):
//!
//! ```text
//! w  = μ [ (2ξ³ − 3ξ² − Φξ + 1 + Φ) w₁ + l (ξ³ − (2 + Φ/2)ξ² + (1 + Φ/2)ξ) φ₁
//!        + (−2ξ³ + 3ξ² + Φξ) w₂     + l (ξ³ − (1 − Φ/2)ξ² − (Φ/2)ξ) φ₂ ]
//! φ  = μ [ (6/l)(ξ² − ξ) w₁ + (3ξ² − (4 + Φ)ξ + 1 + Φ) φ₁
//!        − (6/l)(ξ² − ξ) w₂ + (3ξ² − (2 − Φ)ξ) φ₂ ]
//! γ = w' − φ = (μΦ/l) [ −w₁ − (l/2) φ₁ + w₂ − (l/2) φ₂ ]   (constant)
//! ```
//!
//! As Φ → 0 this is the cubic Hermite (Euler–Bernoulli) element, and no
//! shear locking occurs for Φ → ∞ either. Stiffness
//! K = ∫ (EI φ'ᵀφ' + kGA γᵀγ) dx and consistent mass
//! M = ∫ (m NᵀN + I_y PᵀP) dx are integrated with 5-point Gauss–Legendre,
//! exact for the linear property variation inside an element (integrand
//! degree ≤ 7). Φ uses the element-mean EI and kGA.

use crate::ship::Structure;

/// 4×4 element matrix.
pub type Matrix4 = [[f64; 4]; 4];

/// Gauss–Legendre 5-point nodes on [0, 1] and weights (sum 1).
const GAUSS5: [(f64, f64); 5] = [
    (0.046_910_077_030_668_0, 0.118_463_442_528_094_5),
    (0.230_765_344_947_158_5, 0.239_314_335_249_683_2),
    (0.5, 0.284_444_444_444_444_4),
    (0.769_234_655_052_841_5, 0.239_314_335_249_683_2),
    (0.953_089_922_969_332_0, 0.118_463_442_528_094_5),
];

/// The interdependent interpolation of one element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShapeFunctions {
    /// Element length l, m.
    pub length: f64,
    /// Shear-flexibility parameter Φ = 12 EI/(kGA l²).
    pub phi: f64,
}

impl ShapeFunctions {
    /// Interpolation of w at ξ: w = N·u.
    pub fn deflection(&self, xi: f64) -> [f64; 4] {
        let (l, p) = (self.length, self.phi);
        let mu = 1.0 / (1.0 + p);
        let (x2, x3) = (xi * xi, xi * xi * xi);
        [
            mu * (2.0 * x3 - 3.0 * x2 - p * xi + 1.0 + p),
            mu * l * (x3 - (2.0 + 0.5 * p) * x2 + (1.0 + 0.5 * p) * xi),
            mu * (-2.0 * x3 + 3.0 * x2 + p * xi),
            mu * l * (x3 - (1.0 - 0.5 * p) * x2 - 0.5 * p * xi),
        ]
    }

    /// Interpolation of dw/dx at ξ.
    pub fn slope(&self, xi: f64) -> [f64; 4] {
        let (l, p) = (self.length, self.phi);
        let mu = 1.0 / (1.0 + p);
        let x2 = xi * xi;
        [
            mu / l * (6.0 * x2 - 6.0 * xi - p),
            mu * (3.0 * x2 - (4.0 + p) * xi + 1.0 + 0.5 * p),
            mu / l * (-6.0 * x2 + 6.0 * xi + p),
            mu * (3.0 * x2 - (2.0 - p) * xi - 0.5 * p),
        ]
    }

    /// Interpolation of the bending rotation φ (Θ) at ξ: φ = P·u.
    pub fn rotation(&self, xi: f64) -> [f64; 4] {
        let (l, p) = (self.length, self.phi);
        let mu = 1.0 / (1.0 + p);
        let q = xi * xi - xi;
        [
            6.0 * mu / l * q,
            mu * (3.0 * xi * xi - (4.0 + p) * xi + 1.0 + p),
            -6.0 * mu / l * q,
            mu * (3.0 * xi * xi - (2.0 - p) * xi),
        ]
    }

    /// Interpolation of the curvature dφ/dx at ξ.
    pub fn curvature(&self, xi: f64) -> [f64; 4] {
        let (l, p) = (self.length, self.phi);
        let mu = 1.0 / (1.0 + p);
        [
            6.0 * mu / (l * l) * (2.0 * xi - 1.0),
            mu / l * (6.0 * xi - 4.0 - p),
            -6.0 * mu / (l * l) * (2.0 * xi - 1.0),
            mu / l * (6.0 * xi - 2.0 + p),
        ]
    }

    /// Shear strain γ = w' − φ (constant along the element).
    pub fn shear_strain(&self) -> [f64; 4] {
        let (l, p) = (self.length, self.phi);
        let c = p / (1.0 + p) / l;
        [-c, -0.5 * c * l, c, -0.5 * c * l]
    }
}

/// One finite element: its position, interpolation and matrices.
#[derive(Debug, Clone, PartialEq)]
pub struct TimoshenkoElement {
    /// Aft node position, m from the AP.
    pub x0: f64,
    /// Forward node position.
    pub x1: f64,
    /// Interpolation.
    pub shape: ShapeFunctions,
    /// Stiffness matrix.
    pub stiffness: Matrix4,
    /// Consistent mass matrix (distributed mass and rotary inertia only).
    pub mass: Matrix4,
}

impl TimoshenkoElement {
    /// Element between `x0` and `x1`, which must lie inside one linear piece
    /// of every distribution of `structure`.
    pub fn new(structure: &Structure, x0: f64, x1: f64) -> Self {
        let l = x1 - x0;
        let ei = structure.bending_stiffness.piece_containing(x0, x1);
        let kga = structure.shear_stiffness.piece_containing(x0, x1);
        let m = structure.mass_per_length.piece_containing(x0, x1);
        let iy = structure.rotary_inertia_per_length.piece_containing(x0, x1);
        let xm = 0.5 * (x0 + x1);
        let shape = ShapeFunctions {
            length: l,
            phi: 12.0 * ei.at(xm) / (kga.at(xm) * l * l),
        };
        let gamma = shape.shear_strain();
        let mut stiffness = [[0.0; 4]; 4];
        let mut mass = [[0.0; 4]; 4];
        for (xi, wt) in GAUSS5 {
            let x = x0 + xi * l;
            let w = wt * l;
            let (n, p, dp) = (
                shape.deflection(xi),
                shape.rotation(xi),
                shape.curvature(xi),
            );
            let (ei_x, kga_x, m_x, iy_x) = (ei.at(x), kga.at(x), m.at(x), iy.at(x));
            for i in 0..4 {
                for j in 0..4 {
                    stiffness[i][j] += w * (ei_x * dp[i] * dp[j] + kga_x * gamma[i] * gamma[j]);
                    mass[i][j] += w * (m_x * n[i] * n[j] + iy_x * p[i] * p[j]);
                }
            }
        }
        Self {
            x0,
            x1,
            shape,
            stiffness,
            mass,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shape() -> ShapeFunctions {
        ShapeFunctions {
            length: 2.5,
            phi: 0.7,
        }
    }

    #[test]
    fn nodal_values_are_interpolated() {
        let s = shape();
        let (w0, w1, p0, p1) = (
            s.deflection(0.0),
            s.deflection(1.0),
            s.rotation(0.0),
            s.rotation(1.0),
        );
        for i in 0..4 {
            assert!((w0[i] - [1.0, 0.0, 0.0, 0.0][i]).abs() < 1e-14);
            assert!((w1[i] - [0.0, 0.0, 1.0, 0.0][i]).abs() < 1e-14);
            assert!((p0[i] - [0.0, 1.0, 0.0, 0.0][i]).abs() < 1e-14);
            assert!((p1[i] - [0.0, 0.0, 0.0, 1.0][i]).abs() < 1e-14);
        }
    }

    #[test]
    fn shear_strain_is_slope_minus_rotation_everywhere() {
        let s = shape();
        let g = s.shear_strain();
        for k in 0..=10 {
            let xi = k as f64 / 10.0;
            let (d, p) = (s.slope(xi), s.rotation(xi));
            for i in 0..4 {
                assert!((d[i] - p[i] - g[i]).abs() < 1e-13, "xi {xi} dof {i}");
            }
        }
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let s = shape();
        let h = 1e-6;
        for k in 1..10 {
            let xi = k as f64 / 10.0;
            let (wp, wm) = (s.deflection(xi + h), s.deflection(xi - h));
            let (pp, pm) = (s.rotation(xi + h), s.rotation(xi - h));
            let (d, c) = (s.slope(xi), s.curvature(xi));
            for i in 0..4 {
                let fd_w = (wp[i] - wm[i]) / (2.0 * h * s.length);
                let fd_p = (pp[i] - pm[i]) / (2.0 * h * s.length);
                assert!((fd_w - d[i]).abs() < 1e-7, "slope dof {i}");
                assert!((fd_p - c[i]).abs() < 1e-7, "curvature dof {i}");
            }
        }
    }
}
