//! Generalized lateral restoring (docs/theory.md §11.4): the roll
//! restoring of every slice about its waterline centre,
//!
//! ```text
//! c₄₄(x) = ρ g [ B(x)³/12 + A(x) z_B(x) ] − m(x) g z_g(x)
//! C_kl   = ∫ c₄₄(x) φ_k(x) φ_l(x) dx
//! ```
//!
//! (z up from the waterline: z_B < 0 the centre of the immersed area,
//! z_g the slice's centre of mass; over the hull ∫ c₄₄ dx = ρ g ∇ GM for a
//! ship in equilibrium, ρ∇ = Σ m). Sway and yaw have no hydrostatic
//! restoring. The terms in η that the local imbalance m g − ρ g A would add
//! vanish for the rigid modes of a ship in equilibrium and are omitted
//! (their flexible-mode part is balanced by the static shear, §11.9).

use super::quadrature::LateralQuadrature;
use nalgebra::DMatrix;

/// C_kl, from c₄₄ at the quadrature points (N m/m per rad).
pub fn roll_restoring(q: &LateralQuadrature, c44: &[f64]) -> DMatrix<f64> {
    let n = q.modes();
    let mut c = DMatrix::zeros(n, n);
    for (i, &w) in q.weight.iter().enumerate() {
        let f = w * c44[i];
        if f == 0.0 {
            continue;
        }
        for k in 0..n {
            for l in 0..n {
                c[(k, l)] += f * q.shape[i][k][1] * q.shape[i][l][1];
            }
        }
    }
    c
}
