//! Generalized lateral radiation with forward speed (docs/theory.md §11.3).
//!
//! With the sectional complex mass matrix m̃(x, ω) = a + b/(iω) over sway
//! and roll about the waterline centre (2 × 2, symmetric at zero speed by
//! the sections' reciprocity) and the relative-motion operators
//! D^± u = iω u ± U u' applied to both components, the generalized force
//! in mode k due to unit motion of mode l is (§5.1 with vectors):
//!
//! ```text
//! F_kl = −∫ (D⁺u_k)ᵀ m̃ (D⁻u_l) dx = ω² A_kl − iω B_kl
//! A_kl = ∫ [ P_kl(a) + (U/ω²) Δ_kl(b) + (U²/ω²) S_kl(a) ] dx
//! B_kl = ∫ [ P_kl(b) − U Δ_kl(a) + (U²/ω²) S_kl(b) ] dx
//! P_kl(c) = u_kᵀ c u_l,  S_kl(c) = u_k'ᵀ c u_l',  Δ_kl(c) = u_kᵀ c u_l' − u_k'ᵀ c u_l
//! ```
//!
//! For symmetric c, Δ_lk = −Δ_kl, so A_kl(U) = A_lk(−U) and
//! B_kl(U) = B_lk(−U) exactly, and A, B are symmetric at U = 0. For rigid
//! sway (u = [1, 0]) and the STF yaw (u = [x, 0]) these are the
//! Salvesen–Tuck–Faltinsen sway–yaw coefficients without transom terms, the
//! exact analogue of heave–pitch with the sign of x (yaw bow to port
//! moves the bow towards +y).

use super::quadrature::LateralQuadrature;
use super::SwayRoll;
use crate::strip::radiation::GeneralizedRadiation;
use nalgebra::DMatrix;

/// A(ω_e) and B(ω_e) of every lateral mode pair from the sectional
/// matrices a(x_q), b(x_q) at the quadrature points (at |ω_e|), at
/// encounter frequency `omega` (any sign, |ω| > 0) and speed `speed`.
pub fn lateral_radiation(
    q: &LateralQuadrature,
    added: &[SwayRoll],
    damping: &[SwayRoll],
    omega: f64,
    speed: f64,
) -> GeneralizedRadiation {
    let n = q.modes();
    // [P, S, Δ] of a and of b, every ordered pair (k, l).
    let mut sum_a = vec![[0.0; 3]; n * n];
    let mut sum_b = vec![[0.0; 3]; n * n];
    for i in 0..q.x.len() {
        let w = q.weight[i];
        if w == 0.0 {
            continue;
        }
        let (u, du) = (&q.shape[i], &q.slope[i]);
        accumulate(&mut sum_a, w, &added[i], u, du);
        accumulate(&mut sum_b, w, &damping[i], u, du);
    }
    let (u2w2, uw2) = (speed * speed / (omega * omega), speed / (omega * omega));
    let mut a = DMatrix::zeros(n, n);
    let mut b = DMatrix::zeros(n, n);
    for k in 0..n {
        for l in 0..n {
            let ([pa, sa, da], [pb, sb, db]) = (sum_a[k * n + l], sum_b[k * n + l]);
            a[(k, l)] = pa + uw2 * db + u2w2 * sa;
            b[(k, l)] = pb - speed * da + u2w2 * sb;
        }
    }
    GeneralizedRadiation {
        added_mass: a,
        damping: b,
    }
}

/// uᵀ c v for 2-vectors.
pub(crate) fn form(c: &SwayRoll, u: [f64; 2], v: [f64; 2]) -> f64 {
    u[0] * (c[0][0] * v[0] + c[0][1] * v[1]) + u[1] * (c[1][0] * v[0] + c[1][1] * v[1])
}

fn accumulate(sums: &mut [[f64; 3]], w: f64, c: &SwayRoll, u: &[[f64; 2]], du: &[[f64; 2]]) {
    if c.iter().flatten().all(|&v| v == 0.0) {
        return;
    }
    let n = u.len();
    for k in 0..n {
        for l in 0..n {
            let s = &mut sums[k * n + l];
            s[0] += w * form(c, u[k], u[l]);
            s[1] += w * form(c, du[k], du[l]);
            s[2] += w * (form(c, u[k], du[l]) - form(c, du[k], u[l]));
        }
    }
}
