//! The lateral radiation integrals of every mode pair against the cubic
//! Hermite basis of the sectional data along the hull (the lateral
//! [`crate::strip::radiation::RadiationBasis`], docs/theory.md §5.5, §11.3).
//!
//! Each of the three sectional entries c ∈ {c22, c24 = c42, c44} is a PCHIP
//! along the hull, c(x) = Σ_s y_s h_s(x) + s_s χ_s(x). The pair integrals of
//! [`super::radiation`] are linear in c, so with the tensors
//! T[e, β]_kl = [∫ h_β P^e_kl, ∫ h_β S^e_kl, ∫ h_β Δ^e_kl] of each entry e
//! (P^{22} = η_k η_l, P^{24} = η_k φ_l + φ_k η_l, P^{44} = φ_k φ_l, and
//! likewise for S and Δ), integrated once with the hull quadrature, each
//! frequency costs 3 entries × 2 stations × pairs multiply-adds per
//! integral. The result equals [`super::radiation::lateral_radiation`] on
//! the PCHIP-sampled data to rounding (a test checks it).

use super::quadrature::LateralQuadrature;
use crate::interpolation::PchipSampler;
use crate::strip::radiation::GeneralizedRadiation;
use nalgebra::DMatrix;

/// Station values and PCHIP slopes of one sectional entry along the hull.
pub type StationData<'a> = (&'a [f64], &'a [f64]);

/// The tensors of every entry, basis function and ordered mode pair.
#[derive(Debug, Clone)]
pub struct LateralRadiationBasis {
    modes: usize,
    basis: usize,
    /// [entry][β][k n + l] → [P, S, Δ].
    integrals: Vec<[f64; 3]>,
}

impl LateralRadiationBasis {
    /// The tensors for quadrature `q`, whose points `sampler` maps from the
    /// station knots.
    pub fn new(q: &LateralQuadrature, sampler: &PchipSampler) -> LateralRadiationBasis {
        let n = q.modes();
        let pairs = n * n;
        let basis = 2 * sampler.knots().len();
        let mut integrals = vec![[0.0; 3]; 3 * basis * pairs];
        for (i, h) in sampler.points().iter().enumerate() {
            let w = q.weight[i];
            if w == 0.0 {
                continue;
            }
            let (u, du) = (&q.shape[i], &q.slope[i]);
            let functions = [2 * h.cell, 2 * h.cell + 1, 2 * h.cell + 2, 2 * h.cell + 3];
            for (&beta, &hw) in functions.iter().zip(&h.weights) {
                if hw == 0.0 {
                    continue;
                }
                let c = w * hw;
                for k in 0..n {
                    for l in k..n {
                        let terms = pair_terms(u[k], u[l], du[k], du[l]);
                        for (e, t) in terms.iter().enumerate() {
                            let slot = &mut integrals[(e * basis + beta) * pairs + k * n + l];
                            for (s, v) in slot.iter_mut().zip(t) {
                                *s += c * v;
                            }
                        }
                    }
                }
            }
        }
        LateralRadiationBasis {
            modes: n,
            basis,
            integrals,
        }
    }

    /// A(ω) and B(ω) at encounter frequency `omega` and speed `speed` from
    /// the station values and slopes of the entries [c22, c24, c44] of a
    /// (`added`) and of b (`damping`).
    pub fn radiation(
        &self,
        added: [StationData; 3],
        damping: [StationData; 3],
        omega: f64,
        speed: f64,
    ) -> GeneralizedRadiation {
        let n = self.modes;
        let pairs = n * n;
        let mut sum_a = vec![[0.0; 3]; pairs];
        let mut sum_b = vec![[0.0; 3]; pairs];
        let coefficient = |(values, slopes): StationData, beta: usize| {
            if beta % 2 == 0 {
                values[beta / 2]
            } else {
                slopes[beta / 2]
            }
        };
        for e in 0..3 {
            for beta in 0..self.basis {
                let (ca, cb) = (coefficient(added[e], beta), coefficient(damping[e], beta));
                if ca == 0.0 && cb == 0.0 {
                    continue;
                }
                let row = &self.integrals[(e * self.basis + beta) * pairs..][..pairs];
                for k in 0..n {
                    let range = k * n + k..(k + 1) * n;
                    for ((sa, sb), t) in sum_a[range.clone()]
                        .iter_mut()
                        .zip(&mut sum_b[range.clone()])
                        .zip(&row[range])
                    {
                        for c in 0..3 {
                            sa[c] += ca * t[c];
                            sb[c] += cb * t[c];
                        }
                    }
                }
            }
        }
        let (u2w2, uw2) = (speed * speed / (omega * omega), speed / (omega * omega));
        let mut a = DMatrix::zeros(n, n);
        let mut b = DMatrix::zeros(n, n);
        // Upper triangle accumulated; P and S are symmetric, Δ antisymmetric.
        for k in 0..n {
            for l in k..n {
                let ([pa, sa, da], [pb, sb, db]) = (sum_a[k * n + l], sum_b[k * n + l]);
                a[(k, l)] = pa + uw2 * db + u2w2 * sa;
                b[(k, l)] = pb - speed * da + u2w2 * sb;
                a[(l, k)] = pa - uw2 * db + u2w2 * sa;
                b[(l, k)] = pb + speed * da + u2w2 * sb;
            }
        }
        GeneralizedRadiation {
            added_mass: a,
            damping: b,
        }
    }
}

/// [P, S, Δ] of the pair (k, l) for the entries 22, 24 (both off-diagonal
/// places) and 44, from u = [η, φ] and u'.
fn pair_terms(uk: [f64; 2], ul: [f64; 2], dk: [f64; 2], dl: [f64; 2]) -> [[f64; 3]; 3] {
    let term = |i: usize, j: usize| -> [f64; 3] {
        [uk[i] * ul[j], dk[i] * dl[j], uk[i] * dl[j] - dk[i] * ul[j]]
    };
    let (t00, t01, t10, t11) = (term(0, 0), term(0, 1), term(1, 0), term(1, 1));
    [
        t00,
        [t01[0] + t10[0], t01[1] + t10[1], t01[2] + t10[2]],
        t11,
    ]
}
