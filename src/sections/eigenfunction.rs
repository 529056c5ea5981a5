//! Heave radiation of a rectangular section in water of finite depth by
//! matched eigenfunction expansions (Yeung 1981; Sabuncu & Calisal 1981;
//! Drobyshevski 2004): the classical semi-analytic method for a
//! rectangle, written independently of the panel solvers as a second
//! method against which they are tested (docs/theory.md §4).
//!
//! Beam B = 2L, draft T, depth h > T, clearance d = h − T; z up, free
//! surface z = 0, bottom z = −h; time dependence e^{iωt}, K = ω²/g. The
//! potential of heave velocity V = iωξ is φ = V ψ, symmetric in y, so
//! only y ≥ 0 is solved:
//!
//! ```text
//! I  (0 ≤ y ≤ L, −h ≤ z ≤ −T):  ψ_z = 1 on z = −T, ψ_z = 0 on z = −h, ψ_y = 0 on y = 0
//!    ψ_I = ((z+h)² − y²)/(2d) + A_0 + Σ_{m≥1} A_m cos λ_m(z+h) cosh λ_m y / cosh λ_m L,  λ_m = mπ/d
//! II (y ≥ L, −h ≤ z ≤ 0):  ψ_z = K ψ on z = 0, ψ_z = 0 on z = −h, outgoing
//!    ψ_II = Σ_{n≥0} C_n Z_n(z) e^{−κ_n (y−L)},
//!    Z_0 = cosh k_0(z+h)/cosh k_0 h, κ_0 = i k_0,  k_0 tanh k_0 h = K,
//!    Z_n = cos k_n(z+h),              κ_n = k_n,    k_n tan k_n h = −K, k_n h ∈ ((n−½)π, nπ)
//! ```
//!
//! The first term of ψ_I is the particular solution carrying the body's
//! velocity through the gap; the Z_n are orthogonal on [−h, 0] with norms
//! N_n = ∫ Z_n². On y = L the normal velocity is matched over the whole
//! depth (ψ_II,y = ψ_I,y in the gap, 0 on the wall −T < z < 0), projected
//! on Z_n, and the potential over the gap, projected on cos λ_m(z+h):
//!
//! ```text
//! −κ_n N_n C_n = −(L/d) M_n0 + Σ_{m≥1} A_m t_m M_nm,           t_m = λ_m tanh λ_m L
//! d ε_m A_m + P_m = Σ_n C_n M_nm,                              ε_0 = 1, ε_m = ½
//! M_nm = ∫_{−h}^{−T} Z_n cos λ_m(z+h) dz,   P_m = ∫_{−h}^{−T} ((z+h)² − L²)/(2d) cos λ_m(z+h) dz
//!      = d²/6 − L²/2 (m = 0), (−1)^m/λ_m² (m ≥ 1)
//! M_0m = (−1)^m k_0 sinh k_0 d / ((k_0² + λ_m²) cosh k_0 h)
//! M_nm = (d/2) [sinc (k_n − λ_m) d + sinc (k_n + λ_m) d]   (n ≥ 1; finite as k_n → λ_m)
//! N_0 = h/(2 cosh² k_0 h) + tanh k_0 h/(2k_0),   N_n = h/2 + sin 2k_n h/(4k_n)
//! ```
//!
//! C_n is eliminated, leaving an M × M complex system for the A_m. With
//! N exterior modes the interior gets M = round(N d/h) ≥ 1, the same
//! shortest wavelength on both sides of the gap (Mittra's
//! relative-convergence rule). Because both projections are Galerkin on
//! the very functions of the expansions, the truncated solution conserves
//! energy exactly: the damping from the pressure equals the radiated flux
//! to rounding.
//!
//! The pressure p = −iωρ V ψ on the bottom gives the heave force
//! F = ω²ρ ξ I, I = ∫_{−L}^{L} ψ_I(y, −T) dy
//! = 2 [dL/2 − L³/(6d) + A_0 L + Σ_{m≥1} (−1)^m A_m tanh(λ_m L)/λ_m], and
//! with F = −(−ω²a + iωb) ξ: a = ρ Re I, b = −ωρ Im I. The wave on each
//! side is η = K ξ ψ(y, 0) → K ξ C_0 e^{−ik_0(y−L)}, so |A_w/ξ| = K |C_0|.
//!
//! The corner (L, −T) makes the velocity singular like r^{−1/3}; at a
//! fixed ratio M/N the truncation error then falls as N⁻², so
//! [`rectangle_heave_finite_depth`] solves with (N, M) and (2N, 2M) and
//! extrapolates, (4 X_{2N} − X_N)/3, for a, b and |A_w|² (which keeps the
//! flux identity exact). The resolution near the keel is h/N: the
//! [`DEFAULT_MODES`] are converged to a few 1e-6 for h ≤ 4T; deeper water
//! wants N ∝ h/T (500 at h = 100 T for ≈2e-5). Measured in
//! tests/sections/eigenfunction.rs.

use crate::water::{dispersion, Water};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use std::f64::consts::{FRAC_PI_2, PI};

/// Exterior modes N (the propagating one and N − 1 evanescent ones) of the
/// coarser of the two solutions extrapolated, by default.
pub const DEFAULT_MODES: usize = 200;

/// Heave coefficients of the rectangle per unit length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RectangleHeave {
    /// a(ω) of the whole section, kg/m.
    pub added_mass: f64,
    /// b(ω) of the whole section, kg/(m s).
    pub damping: f64,
    /// |A_w|/|ξ|: far-field wave amplitude on each side per unit heave.
    pub wave_amplitude_ratio: f64,
}

/// Inputs the method refuses.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum EigenfunctionError {
    /// Beam, draft, depth, ω, ρ or g not finite and positive.
    #[error("beam, draft, depth, frequency, density and gravity must be finite and positive")]
    NotPositive,
    /// The keel touches or is below the bottom.
    #[error("the depth {depth} m must exceed the draft {draft} m")]
    NoClearance {
        /// h, m.
        depth: f64,
        /// T, m.
        draft: f64,
    },
    /// Fewer than two exterior modes.
    #[error("at least two modes are needed, {0} given")]
    TooFewModes(usize),
}

/// k_n h, n = 1 … `count`, of the evanescent modes: the roots of
/// x tan x = −y, y = K h, in ((n−½)π, nπ). Writing x = nπ − u, u ∈ (0, π/2)
/// solves g(u) = (nπ − u) sin u − y cos u = 0, which has one root there
/// (g(0) = −y < 0 < g(π/2)), by Newton's method kept inside the bracket
/// (bisection when a step leaves it); u is resolved to relative rounding,
/// so x is exact to rounding both for y → 0 (u ≈ y/nπ) and y → ∞
/// (u ≈ π/2 − (n−½)π/y).
pub fn evanescent_roots(y: f64, count: usize) -> Vec<f64> {
    (1..=count)
        .map(|n| {
            let np = n as f64 * PI;
            let g = |u: f64| (np - u) * u.sin() - y * u.cos();
            let (mut lo, mut hi) = (0.0, FRAC_PI_2);
            let mut u = (y / np).atan();
            for _ in 0..200 {
                let gu = g(u);
                if gu == 0.0 {
                    break;
                }
                if gu < 0.0 {
                    lo = u;
                } else {
                    hi = u;
                }
                let slope = (y - 1.0) * u.sin() + (np - u) * u.cos();
                let mut next = u - gu / slope;
                if !(next > lo && next < hi) {
                    next = 0.5 * (lo + hi);
                }
                let done =
                    (next - u).abs() <= 2.0 * f64::EPSILON * u || hi - lo <= f64::EPSILON * hi;
                u = next;
                if done {
                    break;
                }
            }
            np - u
        })
        .collect()
}

/// sin x / x.
fn sinc(x: f64) -> f64 {
    if x == 0.0 {
        1.0
    } else {
        x.sin() / x
    }
}

/// Heave radiation of the rectangle B × T in depth h at frequency ω
/// (rad/s), extrapolated from `modes` and 2 × `modes` exterior modes (the
/// interior getting round(modes (h − T)/h) ≥ 1 and twice that); ρ and g
/// from `water`, whose depth is ignored. Errors: a non-finite or
/// non-positive input, h ≤ T, or fewer than two modes.
pub fn rectangle_heave_finite_depth(
    beam: f64,
    draft: f64,
    depth: f64,
    omega: f64,
    water: &Water,
    modes: usize,
) -> Result<RectangleHeave, EigenfunctionError> {
    let positive = |x: f64| x.is_finite() && x > 0.0;
    if ![beam, draft, depth, omega, water.density, water.gravity]
        .into_iter()
        .all(positive)
    {
        return Err(EigenfunctionError::NotPositive);
    }
    if depth <= draft {
        return Err(EigenfunctionError::NoClearance { depth, draft });
    }
    if modes < 2 {
        return Err(EigenfunctionError::TooFewModes(modes));
    }
    let interior = ((modes as f64 * (depth - draft) / depth).round() as usize).max(1);
    let coarse = solve(beam, draft, depth, omega, water, modes, interior);
    let fine = solve(beam, draft, depth, omega, water, 2 * modes, 2 * interior);
    let extrapolate = |c: f64, f: f64| (4.0 * f - c) / 3.0;
    Ok(RectangleHeave {
        added_mass: extrapolate(coarse.added_mass, fine.added_mass),
        damping: extrapolate(coarse.damping, fine.damping),
        wave_amplitude_ratio: extrapolate(
            coarse.wave_amplitude_ratio.powi(2),
            fine.wave_amplitude_ratio.powi(2),
        )
        .sqrt(),
    })
}

/// The matched solution with `exterior` Z_n and `interior` cos λ_m modes.
fn solve(
    beam: f64,
    draft: f64,
    h: f64,
    omega: f64,
    water: &Water,
    exterior: usize,
    interior: usize,
) -> RectangleHeave {
    let (l, d) = (0.5 * beam, h - draft);
    let big_k = omega * omega / water.gravity;
    let k0 = dispersion::depth_wave_number(big_k * h) / h;
    let k0h = k0 * h;
    // Norms of Z_0 = cosh k_0(z+h)/cosh k_0 h and of Z_n = cos k_n(z+h).
    let norm0 = 0.5 * h / k0h.cosh().powi(2) + 0.5 * k0h.tanh() / k0;
    let kn: Vec<f64> = evanescent_roots(big_k * h, exterior - 1)
        .into_iter()
        .map(|x| x / h)
        .collect();
    // sinh k_0 d / cosh k_0 h without overflow.
    let sinh_ratio = if k0h < 20.0 {
        (k0 * d).sinh() / k0h.cosh()
    } else {
        ((-k0 * draft).exp() - (-k0 * (d + h)).exp()) / (1.0 + (-2.0 * k0h).exp())
    };
    let lambda: Vec<f64> = (0..interior).map(|m| m as f64 * PI / d).collect();
    let sign = |m: usize| if m % 2 == 0 { 1.0 } else { -1.0 };
    // M_0m and the evanescent rows M_nm (n ≥ 1), with weights 1/(κ_n N_n).
    let m0: Vec<f64> = (0..interior)
        .map(|m| sign(m) * k0 * sinh_ratio / (k0 * k0 + lambda[m] * lambda[m]))
        .collect();
    let ev = DMatrix::from_fn(exterior - 1, interior, |n, m| {
        let (k, lm) = (kn[n], lambda[m]);
        0.5 * d * (sinc((k - lm) * d) + sinc((k + lm) * d))
    });
    let weights = DVector::from_iterator(
        exterior - 1,
        kn.iter()
            .map(|&k| 1.0 / (k * (0.5 * h + (2.0 * k * h).sin() / (4.0 * k)))),
    );
    let w0 = Complex64::new(0.0, -1.0 / (k0 * norm0));
    // G_mm' = Σ_n M_nm M_nm' / (κ_n N_n): real evanescent part + rank one.
    let scaled = DMatrix::from_fn(exterior - 1, interior, |n, m| weights[n] * ev[(n, m)]);
    let g_real = ev.transpose() * scaled;
    let g = |m: usize, mp: usize| g_real[(m, mp)] + w0 * m0[m] * m0[mp];
    let t: Vec<f64> = lambda.iter().map(|&lm| lm * (lm * l).tanh()).collect();
    let system = DMatrix::from_fn(interior, interior, |m, mp| {
        let diagonal = if m != mp {
            0.0
        } else if m == 0 {
            d
        } else {
            0.5 * d
        };
        g(m, mp) * t[mp] + diagonal
    });
    let rhs = DVector::from_fn(interior, |m, _| {
        let p = if m == 0 {
            d * d / 6.0 - 0.5 * l * l
        } else {
            sign(m) / (lambda[m] * lambda[m])
        };
        g(m, 0) * (l / d) - p
    });
    let a = system
        .lu()
        .solve(&rhs)
        .expect("the matching system is regular");
    let c0 = w0
        * (m0[0] * l / d
            - (1..interior)
                .map(|m| a[m] * t[m] * m0[m])
                .sum::<Complex64>());
    let integral = 2.0
        * (Complex64::from(0.5 * d * l - l.powi(3) / (6.0 * d))
            + a[0] * l
            + (1..interior)
                .map(|m| a[m] * sign(m) * (lambda[m] * l).tanh() / lambda[m])
                .sum::<Complex64>());
    RectangleHeave {
        added_mass: water.density * integral.re,
        damping: -omega * water.density * integral.im,
        wave_amplitude_ratio: big_k * c0.norm(),
    }
}

/// The solution with explicit interior and exterior mode counts, for the
/// convergence study.
#[doc(hidden)]
pub fn rectangle_heave_modes(
    beam: f64,
    draft: f64,
    depth: f64,
    omega: f64,
    water: &Water,
    exterior: usize,
    interior: usize,
) -> RectangleHeave {
    solve(beam, draft, depth, omega, water, exterior, interior)
}
