//! Generalized radiation coefficients with forward speed (THEORY.md §5,
//! M 4-79 … 4-86). With m̃ = a + b/(iω), D⁺ψ = iωψ + Uψ', D⁻ψ = iωψ − Uψ':
//!
//! ```text
//! F_kl = −∫ (D⁺ψ_k)(D⁻ψ_l) m̃ dx = ω² A_kl − iω B_kl
//! A_kl = ∫ [ ψ_k ψ_l a + (U/ω²) Δ_kl b + (U²/ω²) ψ_k' ψ_l' a ] dx
//! B_kl = ∫ [ ψ_k ψ_l b − U Δ_kl a + (U²/ω²) ψ_k' ψ_l' b ] dx,   Δ_kl = ψ_k ψ_l' − ψ_k' ψ_l
//! ```
//!
//! Δ_kl = −Δ_lk gives the reciprocity A_kl(U) = A_lk(−U), B_kl(U) = B_lk(−U)
//! exactly, and symmetric A, B at U = 0. For heave (ψ = 1) and STF pitch
//! (ψ = −x) these are the Salvesen–Tuck–Faltinsen (1970) strip-theory
//! coefficients without transom terms.

use super::quadrature::HullQuadrature;
use super::sectional::SectionalCoefficients;
use nalgebra::DMatrix;

/// A(ω_e) and B(ω_e) for every mode pair.
#[derive(Debug, Clone, PartialEq)]
pub struct GeneralizedRadiation {
    /// A_kl, kg (for the mode normalisation of the dry modes).
    pub added_mass: DMatrix<f64>,
    /// B_kl, kg/s.
    pub damping: DMatrix<f64>,
}

impl GeneralizedRadiation {
    /// Coefficients at encounter frequency `omega` (any sign, |ω| > 0; A
    /// and B are even in ω, and the sections are evaluated at |ω|) and
    /// speed `speed` (m/s, any sign).
    pub fn new(
        q: &HullQuadrature,
        sections: &dyn SectionalCoefficients,
        omega: f64,
        speed: f64,
    ) -> GeneralizedRadiation {
        let (added, damping) = sections.profile(&q.x, omega.abs());
        GeneralizedRadiation::from_profile(q, &added, &damping, omega, speed)
    }

    /// The same from a(x_q) and b(x_q) already evaluated at the quadrature
    /// points (at |ω|).
    pub fn from_profile(
        q: &HullQuadrature,
        added: &[f64],
        damping: &[f64],
        omega: f64,
        speed: f64,
    ) -> GeneralizedRadiation {
        let n = q.modes();
        let (u, u2w2) = (speed, speed * speed / (omega * omega));
        let mut a = DMatrix::zeros(n, n);
        let mut b = DMatrix::zeros(n, n);
        // Symmetric parts (ψψ, ψ'ψ') and the antisymmetric Δ are summed on
        // the upper triangle and mirrored.
        for i in 0..q.x.len() {
            let (w, psi, dpsi) = (q.weight[i], &q.shape[i], &q.slope[i]);
            if w == 0.0 {
                continue;
            }
            let (am, dm) = (w * added[i], w * damping[i]);
            for k in 0..n {
                for l in k..n {
                    let pp = psi[k] * psi[l];
                    let delta = psi[k] * dpsi[l] - dpsi[k] * psi[l];
                    let dd = dpsi[k] * dpsi[l];
                    let sym_a = pp * am + u2w2 * dd * am;
                    let sym_b = pp * dm + u2w2 * dd * dm;
                    let anti_a = u / (omega * omega) * delta * dm;
                    let anti_b = -u * delta * am;
                    a[(k, l)] += sym_a + anti_a;
                    b[(k, l)] += sym_b + anti_b;
                    if l != k {
                        a[(l, k)] += sym_a - anti_a;
                        b[(l, k)] += sym_b - anti_b;
                    }
                }
            }
        }
        GeneralizedRadiation {
            added_mass: a,
            damping: b,
        }
    }
}
