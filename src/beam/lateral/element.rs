//! The two-node lateral element: locking-free Timoshenko horizontal bending
//! (the vertical beam's interpolation, docs/theory.md §2.3) plus Hermite-cubic
//! twist with the twist rate φ' as a nodal DOF (C¹, for warping); mass
//! coupled through the offset e = z_g − z_s of the mass centre above the
//! shear centre (docs/theory.md §11).
//!
//! Element DOFs, with ξ = (x − x₁)/l ∈ [0, 1]:
//! `u = (v₁, θ₁, φ₁, φ'₁, a₂, a₃, c₂, v₂, θ₂, φ₂, φ'₂)`, the bubbles a₂, a₃
//! (of v) and c₂ (of θ) internal to the element:
//!
//! ```text
//! v = (1−ξ) v₁ + ξ v₂ + 4ξ(1−ξ) a₂ + 8ξ(1−ξ)(1−2ξ) a₃            (cubic)
//! θ = (1−ξ) θ₁ + ξ θ₂ + 4ξ(1−ξ) c₂                               (quadratic)
//! φ = H₁ φ₁ + H₂ φ'₁ + H₃ φ₂ + H₄ φ'₂                              (Hermite cubic)
//! H₁ = 1 − 3ξ² + 2ξ³,  H₂ = l (ξ − 2ξ² + ξ³),  H₃ = 3ξ² − 2ξ³,  H₄ = l (ξ³ − ξ²)
//! ```
//!
//! Stiffness, split into its horizontal-bending and torsional parts (they
//! share no DOF):
//! K_b = ∫ (EI_z θ'ᵀθ' + kGA_y γᵀγ) dx, γ = v' − θ;
//! K_t = ∫ (GJ φ'ᵀφ' + EI_w φ''ᵀφ'') dx.
//! Consistent mass from T = ½∫ [m (v̇ − e φ̇)² + i_x φ̇² + I_z θ̇²] dx:
//! M = ∫ [m (N − e H)ᵀ(N − e H) + i_x HᵀH + I_z PᵀP] dx
//! with N, P, H the interpolation rows of v, θ, φ. All by 5-point
//! Gauss–Legendre, exact for the linear variation of the data inside an
//! element (the highest integrand, m e² H H, has degree 9).
//!
//! The shear-rigid cap of the vertical element ([`SHEAR_RIGID_RATIO`],
//! docs/theory.md §2.3) is applied to kGA_y in the same way.

use super::properties::LateralDistributions;
use crate::beam::element::{ShapeFunctions, SHEAR_RIGID_RATIO};
use crate::quadrature::GAUSS5;
use crate::ship::LinearPiece;

/// DOFs of one lateral element.
pub const LATERAL_ELEMENT_DOFS: usize = 11;

/// Element matrix.
pub type LateralElementMatrix = [[f64; LATERAL_ELEMENT_DOFS]; LATERAL_ELEMENT_DOFS];

/// Element vector.
pub type LateralElementVector = [f64; LATERAL_ELEMENT_DOFS];

/// Local index of each of the 7 DOFs of the vertical-beam interpolation
/// [`ShapeFunctions`] (w₁, φ₁, a₂, a₃, c₂, w₂, φ₂) in the lateral element.
const BENDING_DOFS: [usize; 7] = [0, 1, 4, 5, 6, 7, 8];

/// Local indices of the twist DOFs (φ₁, φ'₁, φ₂, φ'₂).
pub const TWIST_DOFS: [usize; 4] = [2, 3, 9, 10];

/// The interpolation of one lateral element of length l.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LateralShapeFunctions {
    /// Element length l, m.
    pub length: f64,
}

impl LateralShapeFunctions {
    fn bending_row(row: [f64; 7]) -> LateralElementVector {
        let mut out = [0.0; LATERAL_ELEMENT_DOFS];
        for (k, &i) in BENDING_DOFS.iter().enumerate() {
            out[i] = row[k];
        }
        out
    }

    fn twist_row(row: [f64; 4]) -> LateralElementVector {
        let mut out = [0.0; LATERAL_ELEMENT_DOFS];
        for (k, &i) in TWIST_DOFS.iter().enumerate() {
            out[i] = row[k];
        }
        out
    }

    fn vertical(&self) -> ShapeFunctions {
        ShapeFunctions {
            length: self.length,
        }
    }

    /// v = N·u at ξ (lateral displacement of the shear-centre axis).
    pub fn lateral(&self, xi: f64) -> LateralElementVector {
        Self::bending_row(self.vertical().deflection(xi))
    }

    /// dv/dx at ξ.
    pub fn lateral_slope(&self, xi: f64) -> LateralElementVector {
        Self::bending_row(self.vertical().slope(xi))
    }

    /// θ = P·u at ξ (horizontal bending rotation).
    pub fn rotation(&self, xi: f64) -> LateralElementVector {
        Self::bending_row(self.vertical().rotation(xi))
    }

    /// dθ/dx at ξ.
    pub fn curvature(&self, xi: f64) -> LateralElementVector {
        Self::bending_row(self.vertical().curvature(xi))
    }

    /// γ = v' − θ at ξ.
    pub fn shear_strain(&self, xi: f64) -> LateralElementVector {
        Self::bending_row(self.vertical().shear_strain(xi))
    }

    /// φ = H·u at ξ.
    pub fn twist(&self, xi: f64) -> LateralElementVector {
        let (l, x2, x3) = (self.length, xi * xi, xi * xi * xi);
        Self::twist_row([
            1.0 - 3.0 * x2 + 2.0 * x3,
            l * (xi - 2.0 * x2 + x3),
            3.0 * x2 - 2.0 * x3,
            l * (x3 - x2),
        ])
    }

    /// φ' at ξ.
    pub fn twist_rate(&self, xi: f64) -> LateralElementVector {
        let (l, x2) = (self.length, xi * xi);
        Self::twist_row([
            (6.0 * x2 - 6.0 * xi) / l,
            1.0 - 4.0 * xi + 3.0 * x2,
            (6.0 * xi - 6.0 * x2) / l,
            3.0 * x2 - 2.0 * xi,
        ])
    }

    /// φ'' at ξ.
    pub fn twist_curvature(&self, xi: f64) -> LateralElementVector {
        let l = self.length;
        Self::twist_row([
            (12.0 * xi - 6.0) / (l * l),
            (6.0 * xi - 4.0) / l,
            (6.0 - 12.0 * xi) / (l * l),
            (6.0 * xi - 2.0) / l,
        ])
    }
}

/// The linear pieces of the data on one element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementData {
    /// m.
    pub mass_per_length: LinearPiece,
    /// i_x.
    pub roll_inertia_per_length: LinearPiece,
    /// I_z.
    pub yaw_rotary_inertia_per_length: LinearPiece,
    /// EI_z.
    pub horizontal_bending_stiffness: LinearPiece,
    /// kGA_y (before the shear-rigid cap).
    pub horizontal_shear_stiffness: LinearPiece,
    /// GJ.
    pub torsional_stiffness: LinearPiece,
    /// EI_w.
    pub warping_stiffness: LinearPiece,
    /// z_g.
    pub mass_centre_height: LinearPiece,
    /// z_s.
    pub shear_centre_height: LinearPiece,
}

impl ElementData {
    /// e(x) = z_g − z_s, the height of the mass centre above the shear centre.
    pub fn offset(&self, x: f64) -> f64 {
        self.mass_centre_height.at(x) - self.shear_centre_height.at(x)
    }
}

/// One lateral element: position, data, interpolation and matrices.
#[derive(Debug, Clone, PartialEq)]
pub struct LateralElement {
    /// Aft node position, m from the AP.
    pub x0: f64,
    /// Forward node position.
    pub x1: f64,
    /// Interpolation.
    pub shape: LateralShapeFunctions,
    /// The data on this element.
    pub data: ElementData,
    /// Factor applied to kGA_y by the shear-rigid cap (1 normally).
    pub shear_scale: f64,
    /// Horizontal-bending stiffness K_b.
    pub bending_stiffness: LateralElementMatrix,
    /// Torsional stiffness K_t (St Venant plus warping).
    pub torsional_stiffness: LateralElementMatrix,
    /// Consistent mass (distributed data only).
    pub mass: LateralElementMatrix,
}

impl LateralElement {
    /// Element between `x0` and `x1`, which must lie inside one linear piece
    /// of every distribution.
    pub fn new(d: &LateralDistributions, x0: f64, x1: f64) -> Self {
        let l = x1 - x0;
        let data = ElementData {
            mass_per_length: d.mass_per_length.piece_containing(x0, x1),
            roll_inertia_per_length: d.roll_inertia_per_length.piece_containing(x0, x1),
            yaw_rotary_inertia_per_length: d.yaw_rotary_inertia_per_length.piece_containing(x0, x1),
            horizontal_bending_stiffness: d.horizontal_bending_stiffness.piece_containing(x0, x1),
            horizontal_shear_stiffness: d.horizontal_shear_stiffness.piece_containing(x0, x1),
            torsional_stiffness: d.torsional_stiffness.piece_containing(x0, x1),
            warping_stiffness: d.warping_stiffness.piece_containing(x0, x1),
            mass_centre_height: d.mass_centre_height.piece_containing(x0, x1),
            shear_centre_height: d.shear_centre_height.piece_containing(x0, x1),
        };
        let shape = LateralShapeFunctions { length: l };
        let xm = 0.5 * (x0 + x1);
        let shear_scale = (SHEAR_RIGID_RATIO * data.horizontal_bending_stiffness.at(xm)
            / (data.horizontal_shear_stiffness.at(xm) * l * l))
            .min(1.0);
        let zero = [[0.0; LATERAL_ELEMENT_DOFS]; LATERAL_ELEMENT_DOFS];
        let (mut kb, mut kt, mut mass) = (zero, zero, zero);
        for (xi, wt) in GAUSS5 {
            let x = x0 + xi * l;
            let w = wt * l;
            let (n, p, h) = (shape.lateral(xi), shape.rotation(xi), shape.twist(xi));
            let (dp, g) = (shape.curvature(xi), shape.shear_strain(xi));
            let (dh, ddh) = (shape.twist_rate(xi), shape.twist_curvature(xi));
            let ei = data.horizontal_bending_stiffness.at(x);
            let kga = shear_scale * data.horizontal_shear_stiffness.at(x);
            let gj = data.torsional_stiffness.at(x);
            let eiw = data.warping_stiffness.at(x);
            let m = data.mass_per_length.at(x);
            let ix = data.roll_inertia_per_length.at(x);
            let iz = data.yaw_rotary_inertia_per_length.at(x);
            let e = data.offset(x);
            // Row of the mass centre's lateral displacement v − e φ.
            let c: LateralElementVector = std::array::from_fn(|i| n[i] - e * h[i]);
            for i in 0..LATERAL_ELEMENT_DOFS {
                for j in 0..LATERAL_ELEMENT_DOFS {
                    kb[i][j] += w * (ei * dp[i] * dp[j] + kga * g[i] * g[j]);
                    kt[i][j] += w * (gj * dh[i] * dh[j] + eiw * ddh[i] * ddh[j]);
                    mass[i][j] += w * (m * c[i] * c[j] + ix * h[i] * h[j] + iz * p[i] * p[j]);
                }
            }
        }
        Self {
            x0,
            x1,
            shape,
            data,
            shear_scale,
            bending_stiffness: kb,
            torsional_stiffness: kt,
            mass,
        }
    }

    /// True when EI_w is not identically zero on this element (it then
    /// shares the twist rate φ' with a warping neighbour, `assembly.rs`).
    pub fn has_warping(&self) -> bool {
        self.data.warping_stiffness.v0 > 0.0 || self.data.warping_stiffness.v1 > 0.0
    }

    /// K_b + K_t.
    pub fn stiffness(&self) -> LateralElementMatrix {
        std::array::from_fn(|i| {
            std::array::from_fn(|j| self.bending_stiffness[i][j] + self.torsional_stiffness[i][j])
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn twist_derivatives_match_finite_differences_and_nodal_values() {
        let s = LateralShapeFunctions { length: 2.5 };
        let h = 1e-6;
        for k in 1..10 {
            let xi = k as f64 / 10.0;
            let (p, m) = (s.twist(xi + h), s.twist(xi - h));
            let (dp, dm) = (s.twist_rate(xi + h), s.twist_rate(xi - h));
            let (d, dd) = (s.twist_rate(xi), s.twist_curvature(xi));
            for i in 0..LATERAL_ELEMENT_DOFS {
                assert!(((p[i] - m[i]) / (2.0 * h * s.length) - d[i]).abs() < 1e-7);
                assert!(((dp[i] - dm[i]) / (2.0 * h * s.length) - dd[i]).abs() < 1e-6);
            }
        }
        let (t0, t1) = (s.twist(0.0), s.twist(1.0));
        let (r0, r1) = (s.twist_rate(0.0), s.twist_rate(1.0));
        for i in 0..LATERAL_ELEMENT_DOFS {
            assert!((t0[i] - f64::from(i == 2)).abs() < 1e-14);
            assert!((t1[i] - f64::from(i == 9)).abs() < 1e-14);
            assert!((r0[i] - f64::from(i == 3)).abs() < 1e-14);
            assert!((r1[i] - f64::from(i == 10)).abs() < 1e-14);
        }
    }
}
