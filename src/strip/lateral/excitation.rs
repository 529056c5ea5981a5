//! Generalized lateral wave excitation (docs/theory.md §11.5).
//!
//! With f(x) = [f₂, f₄] the sectional sway force and roll moment about the
//! waterline centre per unit wave amplitude (incident phase included), the
//! Froude–Krylov part is E_k = ∫ u_kᵀ f^FK dx, and the diffraction part
//! with forward speed (the relative-motion form of §6.4 with vectors)
//!
//! ```text
//! E_k^D = ∫ [ u_k + (U/(iω_e)) u_k' ]ᵀ f^D dx
//! ```

use super::quadrature::LateralQuadrature;
use num_complex::Complex64;

/// ∫ [u_k + s u_k']ᵀ f dx for every mode (s = 0 for the Froude–Krylov
/// part, U/(iω_e) for the diffraction part), from f at the quadrature
/// points.
pub fn generalized_excitation(
    q: &LateralQuadrature,
    sectional: &[[Complex64; 2]],
    speed_factor: Complex64,
) -> Vec<Complex64> {
    let n = q.modes();
    let mut e = vec![Complex64::new(0.0, 0.0); n];
    for (i, &w) in q.weight.iter().enumerate() {
        if w == 0.0 {
            continue;
        }
        let f = sectional[i];
        for (k, ek) in e.iter_mut().enumerate() {
            let (u, du) = (q.shape[i][k], q.slope[i][k]);
            *ek +=
                w * ((u[0] + speed_factor * du[0]) * f[0] + (u[1] + speed_factor * du[1]) * f[1]);
        }
    }
    e
}

/// F_j = −∮ e^{kz} e^{−iky sin β} n_j dl for [sway, roll about the
/// waterline centre] of a half contour (keel to waterline, z from the
/// waterline; both sides), deep water, in closed form per straight segment
/// (docs/theory.md §11.2): with a = k sin β and w(s) = kz + iay linear on
/// the segment, only the odd part survives,
///
/// ```text
/// F₂ = 2i Σ Im ∫ e^{w} dz,   F₄ = 2i Σ Im ∫ e^{w} (−y dy − z dz),
/// ∫₀¹ e^{w₀+s Δw} ds = e^{w₀}(e^{Δw} − 1)/Δw,  ∫₀¹ s e^{w₀+s Δw} ds = e^{w₀}[e^{Δw}(Δw − 1) + 1]/Δw²
/// ```
///
/// (a four-term series where |Δw| < 1e-3). The force is ρ g F_j.
pub fn froude_krylov_segments(contour: &[[f64; 2]], k: f64, sin_beta: f64) -> [Complex64; 2] {
    let a = k * sin_beta;
    let (mut f2, mut f4) = (0.0, 0.0);
    for w in contour.windows(2) {
        let ([y0, z0], [y1, z1]) = (w[0], w[1]);
        let (dy, dz) = (y1 - y0, z1 - z0);
        let w0 = Complex64::new(k * z0, a * y0);
        let dw = Complex64::new(k * dz, a * dy);
        let e0 = w0.exp();
        let (i0, i1) = if dw.norm() < 1e-3 {
            (
                e0 * (1.0 + dw * (0.5 + dw * (1.0 / 6.0 + dw / 24.0))),
                e0 * (0.5 + dw * (1.0 / 3.0 + dw * (0.125 + dw / 30.0))),
            )
        } else {
            let ed = dw.exp();
            (
                e0 * (ed - 1.0) / dw,
                e0 * (ed * (dw - 1.0) + 1.0) / (dw * dw),
            )
        };
        f2 += (i0 * dz).im;
        f4 += (-(y0 * dy + z0 * dz) * i0 - (dy * dy + dz * dz) * i1).im;
    }
    [Complex64::new(0.0, 2.0 * f2), Complex64::new(0.0, 2.0 * f4)]
}
