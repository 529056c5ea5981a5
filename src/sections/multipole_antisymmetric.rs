//! Sway and roll radiation of a mapped section (a Lewis form or any
//! close-fit conformal map, [`super::conformal`]) by antisymmetric
//! multipoles (Ursell 1949; Tasai 1961; Porter 1960; Vugts 1968): the
//! independent reference for the horizontal problem of docs/theory.md §11,
//! the antisymmetric counterpart of the heave multipoles
//! ([`super::multipole`], §4.10). Deep water only (K = ω²/g).
//!
//! # The problem
//!
//! Conventions of docs/theory.md §1: y to port, z up, z = 0 the calm
//! waterline, time e^{+iωt}, n the unit normal into the fluid. Per unit
//! velocity of sway (j = 2, index 0 here) and of roll about the origin
//! (j = 4, index 1; the origin is the centreplane at the waterline, roll
//! right-handed about +x):
//!
//! ```text
//! ∂φ₂/∂n = n_y,    ∂φ₄/∂n = n₄ = y n_z − z n_y     on the contour,
//! K φ − φ_z = 0 on z = 0,   outgoing waves,   ∇φ → 0 as z → −∞,
//! a_jk − i b_jk/ω = −ρ ∮ φ_k n_j dl   (both sides; a22 kg/m, a24 kg m/m, a44 kg m²/m).
//! ```
//!
//! Both n_y and n₄ are odd in y, so both potentials are odd in y
//! (antisymmetric): φ = 0 on the centreplane below the keel.
//!
//! # The potentials
//!
//! In the mapped plane ζ (fluid |ζ| > 1, Im ζ < 0),
//! Z = y + iz = M (ζ + Σ_j a_{2j−1} ζ^{−(2j−1)}); the reflection y → −y is
//! ζ → −ζ̄ (Z(−ζ̄) = −conj Z(ζ)), and the free surface is the real ζ axis
//! |ζ| > 1, where Z and Z′ are real. The potential is
//!
//! ```text
//! φ = c D(y, z) + Σ_{m=1}^{N} p_m Re F_m(ζ)              (c, p_m complex)
//! ```
//!
//! **The wave dipole D.** The horizontal derivative of the pulsating
//! source at the origin (`super::green`, docs/theory.md §4.2),
//! D = ∂G(P; 0)/∂y. For a source on z = 0 the Rankine part ln(r/r₂)
//! vanishes, and with PV∫₀^∞ e^{ku}/(k − K) dk = e^w E1(w) + iπ e^w for
//! u = z + iy, w = K u (y > 0), differentiating
//! G = −2 PV∫ e^{kz} cos ky/(k − K) dk + 2πi e^{Kz} cos Ky gives
//!
//! ```text
//! D = 2y/r² + 2K Im[e^w E1(w)] + 2πK e^{Kz} cos Ky − 2πiK e^{Kz} sin Ky     (y ≥ 0),
//! ```
//!
//! continued oddly to y < 0. As G satisfies K G − G_z = 0 on z = 0 for any
//! source point and depends on y − y_Q only, so does D = −∂G/∂y_Q. Near
//! the origin D ≈ 2 Re(1/Z) (a horizontal dipole, odd in y); far away
//! e^w E1(w) → 0 and D → 2πK sgn(y) e^{Kz} e^{−iK|y|}: outgoing waves, odd
//! in y, the only radiating term. For the gradient, D = Re Ω_r + i Re Ω_i
//! with (v = −iKZ = w̄ for y > 0, e^v E1(v) = conj[e^w E1(w)])
//!
//! ```text
//! Ω_r = 2/Z + 2iK e^v E1(v) + 2πK e^v,   Ω_r′ = −2/Z² − 2iK/Z + 2K² e^v E1(v) − 2πiK² e^v,
//! Ω_i = −2πiK e^v,                       Ω_i′ = −2πK² e^v,
//! ```
//!
//! and ∂/∂y − i ∂/∂z of Re Ω is Ω′ (d/dv [e^v E1(v)] = e^v E1(v) − 1/v).
//!
//! **The wave-free multipoles F_m** (the odd-order analogues of the heave
//! F_m):
//!
//! ```text
//! F_m = ζ^{−(2m+1)} + iKM [ ζ^{−2m}/(2m) − Σ_j (2j−1) a_{2j−1} ζ^{−(2m+2j)}/(2m+2j) ],   m ≥ 1,
//! F_m′(ζ) = −(2m+1) ζ^{−(2m+2)} − iK ζ^{−(2m+1)} Z′(ζ).
//! ```
//!
//! The bracket B_m is built so that B_m′ = −ζ^{−(2m+1)} Z′/M, i.e.
//! F_m = ζ^{−(2m+1)} − iK ∫_∞^ζ t^{−(2m+1)} Z′(t) dt (convergent for
//! m ≥ 1; m = 0 would be logarithmic — that term is D). *Antisymmetry:*
//! under ζ → −ζ̄ an odd power goes to minus the conjugate and i times an
//! even power (real coefficients) to minus the conjugate too, so
//! Re F_m(−ζ̄) = −Re F_m(ζ). *Free surface:* with φ = Re F,
//! φ_y − iφ_z = F′(ζ)/Z′(ζ), so on the real axis ζ = s, where Z′(s) and
//! B_m(s) are real, Re F_m = s^{−(2m+1)} and φ_z = −Im F_m′/Z′ =
//! K s^{−(2m+1)} = K φ: K φ − φ_z = 0 exactly. F_m decays as ζ^{−2m} and
//! radiates nothing. On the contour ζ = e^{iθ} the leading parts
//! cos((2m+1)θ) with D are complete on θ ∈ [−π/2, 0] for data odd about
//! the keel θ = −π/2 (where they all vanish).
//!
//! **Infinite frequency** (φ = 0 on z = 0): the limit of F_m/(iKM),
//! φ = Σ_{m≥1} p_m Re(i B_m) = −Σ p_m Im B_m, zero on the real axis (B_m
//! real there), odd in y, with the simple complex velocity
//! φ_y − iφ_z = i B_m′/Z′ = −i ζ^{−(2m+1)}/M. No dipole is needed (nothing
//! radiates). For the semicircle these are r^{−2m} sin 2mθ, and the exact
//! sway solution is φ₂ = Σ_{n even} 4/(π(n²−1)) r^{−n} sin nθ, so
//! a22(∞) = (8ρR²/π) Σ_{n even} n/(n²−1)² = 2ρR²/π = (4/π²)·ρπR²/2. The
//! tangential velocity is then logarithmically singular at the waterline
//! (p_m ~ 1/m): the series converges algebraically there (error ~N⁻²),
//! not exponentially.
//!
//! # Collocation, forces, far field
//!
//! The body conditions of both modes are imposed in the least-squares
//! sense at 4(N + 1) points θ_j = −π/2 (1 − (j + ½)/(4(N+1))) of the half
//! contour (one complex SVD, columns scaled to unit norm, relative
//! cutoff 1e-13; two right-hand sides). The coefficients follow from the
//! pressure integral −ρ∮φ_k n_j dl = −2ρ ∫_half φ_k n_j dl (the integrand
//! is even in y), with 8-point Gauss on max(200, 8N) θ-segments graded
//! quadratically towards the waterline. The far field is c_k D →
//! C_k sgn(y) e^{Kz} e^{−iK|y|}, C_k = 2πK c_k, so the radiated wave
//! amplitude per unit motion amplitude is |A_k| = K |C_k| = 2πK²|c_k| (one
//! side, equal on both), and Green's theorem between φ_k and φ̄_j over the
//! fluid gives the energy relation
//!
//! ```text
//! b_jk = ρ ω Re(C_k C̄_j) = ρ g² Re(A_k Ā_j)/ω³,
//! ```
//!
//! an independent damping (from c only) checked against the pressure's.
//!
//! Convergence: the body meets the free surface at a right angle (Z′(1)
//! real), and the corner conditions are incompatible (at infinite
//! frequency φ = 0 on the surface against ∂φ/∂n = n_y ≠ 0 on the body, a
//! logarithmic velocity; at finite frequency at second order, φ_yz from
//! the body ≠ K φ_y from the surface). The solution is therefore singular
//! at the waterline and the coefficients converge algebraically, as N⁻²
//! (measured in `tests/sections/multipole_sway.rs`: the differences fall
//! by ≈4 per doubling of N), not exponentially. The reference functions
//! ([`sway_roll_multipole_reference`]) remove that leading error by
//! Richardson extrapolation from N = 64 and 128, leaving ≈1e-6.
//!
//! The polygon a panel method should mesh for a comparison is
//! [`section_polygon`].

use super::conformal::{ConformalMap, SectionMap};
use super::e1::exp_e1;
use super::geometry::SectionShape;
use crate::quadrature::GAUSS8;
use crate::water::Water;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use std::f64::consts::{FRAC_PI_2, PI};

/// Index of sway (j = 2) in the 2 × 2 arrays.
pub const SWAY: usize = 0;
/// Index of roll about the origin (j = 4) in the 2 × 2 arrays.
pub const ROLL: usize = 1;

/// Sway–roll coefficients of a mapped section by antisymmetric multipoles,
/// index [`SWAY`] = 0, [`ROLL`] = 1; `[j][k]` is the force (moment) j due
/// to motion k. Roll is about the origin (centreplane, waterline).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultipoleSwayRoll {
    /// a22 (kg/m), a24 = force per roll acceleration and a42 (kg m/m),
    /// a44 (kg m²/m).
    pub added_mass: [[f64; 2]; 2],
    /// b_jk from the pressure integral, same units per second.
    pub damping: [[f64; 2]; 2],
    /// b_jk from the radiated waves (energy relation), the check on
    /// `damping`.
    pub damping_far_field: [[f64; 2]; 2],
    /// Radiated wave amplitude on each side per unit motion amplitude:
    /// sway m/m, roll m/rad.
    pub wave_amplitude_ratio: [f64; 2],
    /// Root-mean-square residual of the body conditions, the larger of sway
    /// (n_y) and roll (n₄ / M), dimensionless.
    pub residual: f64,
}

/// Sway–roll added mass of a mapped section at infinite frequency
/// (φ = 0 on z = 0), indices as [`MultipoleSwayRoll`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultipoleSwayRollInfinite {
    /// a_jk(∞): kg/m, kg m/m, kg m²/m.
    pub added_mass: [[f64; 2]; 2],
    /// Root-mean-square residual of the body conditions (as
    /// [`MultipoleSwayRoll::residual`]).
    pub residual: f64,
}

impl MultipoleSwayRoll {
    /// The same coefficients with roll taken about (0, `z_axis`) instead of
    /// the origin: n₄′ = n₄ + z_axis n_y, so φ₄′ = φ₄ + z_axis φ₂ and
    /// a24′ = a24 + z_axis a22, a44′ = a44 + z_axis (a24 + a42) + z_axis² a22
    /// (likewise b); the roll wave amplitude is recomputed from the
    /// far-field damping (|A₄′|² = ω³ b44′/(ρ g²) with the same phase
    /// relation).
    pub fn about_roll_axis(&self, z_axis: f64) -> MultipoleSwayRoll {
        let shift = |c: &[[f64; 2]; 2]| {
            let s = c[SWAY][SWAY];
            [
                [s, c[SWAY][ROLL] + z_axis * s],
                [
                    c[ROLL][SWAY] + z_axis * s,
                    c[ROLL][ROLL] + z_axis * (c[SWAY][ROLL] + c[ROLL][SWAY]) + z_axis * z_axis * s,
                ],
            ]
        };
        let far = shift(&self.damping_far_field);
        let ratio = if self.damping_far_field[SWAY][SWAY] > 0.0 {
            self.wave_amplitude_ratio[SWAY]
                * (far[ROLL][ROLL] / self.damping_far_field[SWAY][SWAY])
                    .max(0.0)
                    .sqrt()
        } else {
            0.0
        };
        MultipoleSwayRoll {
            added_mass: shift(&self.added_mass),
            damping: shift(&self.damping),
            damping_far_field: far,
            wave_amplitude_ratio: [self.wave_amplitude_ratio[SWAY], ratio],
            residual: self.residual,
        }
    }
}

/// The polygon of the section that a panel method should mesh to compare
/// with these multipoles: the map's image at `chords` + 1 points equally
/// spaced in θ, the starboard (y ≥ 0) half-contour ordered from the keel
/// (0, −T) up to the waterline point (B/2, 0) (keel snapped to y = 0,
/// waterline to z = 0; [`ConformalMap::conformal_shape`]). With this
/// ordering the normal into the fluid is (t_z, −t_y) for the unit tangent t
/// keel → waterline, as in the multipoles.
pub fn section_polygon(section: &impl SectionMap, chords: usize) -> SectionShape {
    section.conformal_map().conformal_shape(chords.max(1))
}

/// Sway and roll (about the origin) radiation with `terms` wave-free
/// multipoles plus the wave dipole at frequency `omega` (> 0, finite) in
/// deep water (`water.depth` is not used). `terms` = 32 gives ≈1e-5,
/// 128 ≈2e-6 (N⁻²); [`sway_roll_multipole_reference`] extrapolates.
///
/// For a Lewis form: `sway_roll_multipole(&LewisForm::fit(b, t, σ)?, ω,
/// &water, 64)`; for a close-fit map of any convex section (e.g. a
/// rectangle): `sway_roll_multipole(&ConformalMap::fit(&half_contour,
/// 10)?, ω, &water, 64)`.
pub fn sway_roll_multipole(
    section: &impl SectionMap,
    omega: f64,
    water: &Water,
    terms: usize,
) -> MultipoleSwayRoll {
    let form = section.conformal_map();
    let k = omega * omega / water.gravity;
    let basis = |theta: f64| finite_frequency_basis(&form, k, theta, terms);
    let solution = solve(&form, terms + 1, &basis);
    let forces = pressure_integrals(&form, terms, &solution.coefficients, &basis);
    let rho = water.density;
    let mut added_mass = [[0.0; 2]; 2];
    let mut damping = [[0.0; 2]; 2];
    let mut damping_far_field = [[0.0; 2]; 2];
    // C_k = 2πK c_k, c_k the dipole coefficient (first column).
    let far: [Complex64; 2] = [0, 1].map(|mode| 2.0 * PI * k * solution.coefficients[mode][0]);
    for j in 0..2 {
        for m in 0..2 {
            let f = -rho * forces[j][m];
            added_mass[j][m] = f.re;
            damping[j][m] = -omega * f.im;
            damping_far_field[j][m] = rho * omega * (far[m] * far[j].conj()).re;
        }
    }
    MultipoleSwayRoll {
        added_mass,
        damping,
        damping_far_field,
        wave_amplitude_ratio: far.map(|c| k * c.norm()),
        residual: solution.residual,
    }
}

/// The numbers of multipoles of the two solves combined by
/// [`sway_roll_multipole_reference`] and
/// [`sway_roll_multipole_infinite_frequency_reference`].
pub const REFERENCE_TERMS: [usize; 2] = [64, 128];

/// X(∞) ≈ X(2N) + (X(2N) − X(N))/3: the limit of a quantity converging as
/// N⁻² (the rate of the waterline singularity, module doc).
fn extrapolate(coarse: f64, fine: f64) -> f64 {
    fine + (fine - coarse) / 3.0
}

fn extrapolate_matrix(coarse: &[[f64; 2]; 2], fine: &[[f64; 2]; 2]) -> [[f64; 2]; 2] {
    let mut out = *fine;
    for j in 0..2 {
        for k in 0..2 {
            out[j][k] = extrapolate(coarse[j][k], fine[j][k]);
        }
    }
    out
}

/// The exact-reference values: [`sway_roll_multipole`] with 64 and 128
/// multipoles ([`REFERENCE_TERMS`]) extrapolated to infinitely many by
/// the N⁻² law the solutions follow (≈1e-6 relative for the semicircle
/// and the Lewis forms of the tests; about 0.15 s). `residual` is that
/// of the 128-term solve.
pub fn sway_roll_multipole_reference(
    section: &impl SectionMap,
    omega: f64,
    water: &Water,
) -> MultipoleSwayRoll {
    let [n_coarse, n_fine] = REFERENCE_TERMS;
    let coarse = sway_roll_multipole(section, omega, water, n_coarse);
    let fine = sway_roll_multipole(section, omega, water, n_fine);
    MultipoleSwayRoll {
        added_mass: extrapolate_matrix(&coarse.added_mass, &fine.added_mass),
        damping: extrapolate_matrix(&coarse.damping, &fine.damping),
        damping_far_field: extrapolate_matrix(&coarse.damping_far_field, &fine.damping_far_field),
        wave_amplitude_ratio: [0, 1]
            .map(|k| extrapolate(coarse.wave_amplitude_ratio[k], fine.wave_amplitude_ratio[k])),
        residual: fine.residual,
    }
}

/// [`sway_roll_multipole_infinite_frequency`] with 64 and 128 multipoles
/// extrapolated by the N⁻² law (the semicircle's exact 2ρR²/π to 1e-6).
pub fn sway_roll_multipole_infinite_frequency_reference(
    section: &impl SectionMap,
    water: &Water,
) -> MultipoleSwayRollInfinite {
    let [n_coarse, n_fine] = REFERENCE_TERMS;
    let coarse = sway_roll_multipole_infinite_frequency(section, water, n_coarse);
    let fine = sway_roll_multipole_infinite_frequency(section, water, n_fine);
    MultipoleSwayRollInfinite {
        added_mass: extrapolate_matrix(&coarse.added_mass, &fine.added_mass),
        residual: fine.residual,
    }
}

/// Sway and roll (about the origin) added mass at infinite frequency
/// (φ = 0 on z = 0) with `terms` multipoles.
pub fn sway_roll_multipole_infinite_frequency(
    section: &impl SectionMap,
    water: &Water,
    terms: usize,
) -> MultipoleSwayRollInfinite {
    let form = section.conformal_map();
    let basis = |theta: f64| infinite_frequency_basis(&form, theta, terms);
    let solution = solve(&form, terms, &basis);
    let forces = pressure_integrals(&form, terms, &solution.coefficients, &basis);
    let mut added_mass = [[0.0; 2]; 2];
    for j in 0..2 {
        for m in 0..2 {
            added_mass[j][m] = -water.density * forces[j][m].re;
        }
    }
    MultipoleSwayRollInfinite {
        added_mass,
        residual: solution.residual,
    }
}

/// One basis function at a contour point: value and [∂/∂y, ∂/∂z].
#[derive(Debug, Clone, Copy)]
struct BasisValue {
    value: Complex64,
    gradient: [Complex64; 2],
}

/// The least-squares coefficients of both modes and the residual.
struct Solution {
    /// [mode][basis function].
    coefficients: [Vec<Complex64>; 2],
    residual: f64,
}

/// Contour point, unit normal into the fluid and dl/dθ at θ.
fn point_normal_metric(form: &ConformalMap, theta: f64) -> ([f64; 2], [f64; 2], f64) {
    let zeta = Complex64::from_polar(1.0, theta);
    let z = form.map(zeta);
    // Tangent dZ/dθ = i ζ Z′(ζ), keel → waterline as θ increases.
    let t = Complex64::i() * zeta * form.derivative(zeta);
    let metric = t.norm();
    let t = t / metric;
    ([z.re, z.im], [t.im, -t.re], metric)
}

/// The body data [n_y, n₄] at a point with normal `n`.
fn normal_velocities(p: [f64; 2], n: [f64; 2]) -> [f64; 2] {
    [n[0], p[0] * n[1] - p[1] * n[0]]
}

/// Solves the body conditions of both modes by least squares.
fn solve(form: &ConformalMap, unknowns: usize, basis: &dyn Fn(f64) -> Vec<BasisValue>) -> Solution {
    let points = 4 * (unknowns + 1);
    let mut a = DMatrix::<Complex64>::zeros(points, unknowns);
    let mut rhs = DMatrix::<Complex64>::zeros(points, 2);
    for row in 0..points {
        let theta = -FRAC_PI_2 * (1.0 - (row as f64 + 0.5) / points as f64);
        let (p, n, _) = point_normal_metric(form, theta);
        let data = normal_velocities(p, n);
        rhs[(row, 0)] = Complex64::new(data[0], 0.0);
        rhs[(row, 1)] = Complex64::new(data[1], 0.0);
        for (col, b) in basis(theta).iter().enumerate() {
            a[(row, col)] = b.gradient[0] * n[0] + b.gradient[1] * n[1];
        }
    }
    if unknowns == 0 {
        // No functions (infinite frequency with zero terms): φ = 0, and
        // the residual is the data's own size.
        let residual = [(0, 1.0), (1, form.scale.abs().max(f64::MIN_POSITIVE))]
            .iter()
            .map(|&(mode, scale)| (rhs.column(mode).norm_squared() / points as f64).sqrt() / scale)
            .fold(0.0, f64::max);
        return Solution {
            coefficients: [Vec::new(), Vec::new()],
            residual,
        };
    }
    // Columns scaled to unit norm so the SVD cutoff is relative to each
    // function's own size (the dipole grows like K, the multipoles do not).
    let scales: Vec<f64> = (0..unknowns)
        .map(|c| {
            let s = a.column(c).norm();
            if s > 0.0 && s.is_finite() {
                1.0 / s
            } else {
                1.0
            }
        })
        .collect();
    let mut scaled = a.clone();
    for (c, s) in scales.iter().enumerate() {
        scaled.column_mut(c).scale_mut(*s);
    }
    let svd = scaled.svd(true, true);
    let x = svd
        .solve(&rhs, 1e-13)
        .unwrap_or_else(|_| DMatrix::zeros(unknowns, 2));
    let coefficients = [0, 1].map(|mode| {
        (0..unknowns)
            .map(|c| x[(c, mode)] * scales[c])
            .collect::<Vec<_>>()
    });
    let mut residual: f64 = 0.0;
    for (mode, scale) in [(0, 1.0), (1, form.scale.abs().max(f64::MIN_POSITIVE))] {
        let c = DVector::from_column_slice(&coefficients[mode]);
        let r = &a * &c - rhs.column(mode);
        residual = residual.max((r.norm_squared() / points as f64).sqrt() / scale);
    }
    Solution {
        coefficients,
        residual,
    }
}

/// ∮ φ_k n_j dl over both sides, [j][k], by Gauss on θ-segments graded
/// towards the waterline.
fn pressure_integrals(
    form: &ConformalMap,
    terms: usize,
    coefficients: &[Vec<Complex64>; 2],
    basis: &dyn Fn(f64) -> Vec<BasisValue>,
) -> [[Complex64; 2]; 2] {
    let segments = (8 * terms).max(200);
    let mut sum = [[Complex64::new(0.0, 0.0); 2]; 2];
    // θ = −π/2 (1 − u)², u ∈ [0, 1]: segments shrink towards θ = 0.
    for s in 0..segments {
        for (t, w) in GAUSS8 {
            let u = (s as f64 + t) / segments as f64;
            let theta = -FRAC_PI_2 * (1.0 - u) * (1.0 - u);
            let dtheta_du = PI * (1.0 - u);
            let (p, n, metric) = point_normal_metric(form, theta);
            let dl = metric * dtheta_du * w / segments as f64;
            let data = normal_velocities(p, n);
            let values = basis(theta);
            for (mode, c) in coefficients.iter().enumerate() {
                let phi: Complex64 = values.iter().zip(c).map(|(b, c)| b.value * c).sum();
                for (j, n_j) in data.iter().enumerate() {
                    sum[j][mode] += phi * n_j * dl;
                }
            }
        }
    }
    sum.map(|row| row.map(|v| 2.0 * v))
}

/// The wave dipole D = ∂G(P; 0)/∂y (module doc) and its gradient at
/// `p` = [y, z] (z ≤ 0, not the origin), wavenumber `k`.
fn wave_dipole(k: f64, p: [f64; 2]) -> BasisValue {
    // Evaluated on y ≥ 0 and continued oddly: D(−y, z) = −D(y, z), so
    // ∂D/∂y is even and ∂D/∂z odd.
    let sign = if p[0] < 0.0 { -1.0 } else { 1.0 };
    let (y, z) = (p[0].abs(), p[1]);
    let zc = Complex64::new(y, z);
    let r2 = y * y + z * z;
    let w = Complex64::new(k * z, k * y);
    let e = exp_e1(w);
    let ew = w.exp();
    let (cos, sin) = ((k * y).cos(), (k * y).sin());
    let decay = (k * z).exp();
    let real = 2.0 * y / r2 + 2.0 * k * e.im + 2.0 * PI * k * decay * cos;
    let imaginary = -2.0 * PI * k * decay * sin;
    let i = Complex64::i();
    // v = −iKZ = w̄: e^v E1(v) = conj(e^w E1(w)), e^v = conj(e^w).
    let (ev, exp_v) = (e.conj(), ew.conj());
    let d_real =
        -2.0 / (zc * zc) - 2.0 * i * k / zc + 2.0 * k * k * ev - 2.0 * PI * i * k * k * exp_v;
    let d_imaginary = -2.0 * PI * k * k * exp_v;
    let dy = Complex64::new(d_real.re, d_imaginary.re);
    let dz = Complex64::new(-d_real.im, -d_imaginary.im);
    BasisValue {
        value: sign * Complex64::new(real, imaginary),
        gradient: [dy, sign * dz],
    }
}

/// B_m(ζ) = ζ^{−2m}/(2m) − Σ_j (2j−1) a_{2j−1} ζ^{−(2m+2j)}/(2m+2j).
fn free_surface_bracket(form: &ConformalMap, m: usize, zeta: Complex64) -> Complex64 {
    let n = 2 * m as i32;
    let mut b = zeta.powi(-n) / n as f64;
    for (j, a) in form.coefficients.iter().enumerate() {
        let odd = (2 * j + 1) as i32; // 2j − 1 for j from 1
        b -= odd as f64 * a * zeta.powi(-n - odd - 1) / (n + odd + 1) as f64;
    }
    b
}

/// The dipole, then Re F_m, m = 1 … `terms`, at θ.
fn finite_frequency_basis(
    form: &ConformalMap,
    k: f64,
    theta: f64,
    terms: usize,
) -> Vec<BasisValue> {
    let zeta = Complex64::from_polar(1.0, theta);
    let z = form.map(zeta);
    let dz_dzeta = form.derivative(zeta);
    let ikm = Complex64::new(0.0, k * form.scale);
    let mut out = Vec::with_capacity(terms + 1);
    out.push(wave_dipole(k, [z.re, z.im]));
    for m in 1..=terms {
        let odd = (2 * m + 1) as i32;
        let f = zeta.powi(-odd) + ikm * free_surface_bracket(form, m, zeta);
        let velocity = -(odd as f64) * zeta.powi(-odd - 1) / dz_dzeta
            - Complex64::new(0.0, k) * zeta.powi(-odd);
        out.push(BasisValue {
            value: Complex64::new(f.re, 0.0),
            gradient: [
                Complex64::new(velocity.re, 0.0),
                Complex64::new(-velocity.im, 0.0),
            ],
        });
    }
    out
}

/// Re(i B_m), m = 1 … `terms`, at θ (infinite frequency).
fn infinite_frequency_basis(form: &ConformalMap, theta: f64, terms: usize) -> Vec<BasisValue> {
    let zeta = Complex64::from_polar(1.0, theta);
    (1..=terms)
        .map(|m| {
            let value = -free_surface_bracket(form, m, zeta).im;
            // φ_y − iφ_z = −i ζ^{−(2m+1)}/M.
            let velocity = -Complex64::i() * zeta.powi(-(2 * m as i32 + 1)) / form.scale;
            BasisValue {
                value: Complex64::new(value, 0.0),
                gradient: [
                    Complex64::new(velocity.re, 0.0),
                    Complex64::new(-velocity.im, 0.0),
                ],
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::super::green::pulsating_source;
    use super::super::lewis::LewisForm;
    use super::*;

    const K: f64 = 0.7;

    #[test]
    fn dipole_is_the_horizontal_derivative_of_the_source() {
        for p in [[1.3, -0.2], [0.4, -2.2], [4.0, -0.05], [-0.9, -1.6]] {
            let d = wave_dipole(K, p);
            let g = pulsating_source(K, p, [0.0, 0.0]);
            assert!((d.value - g.d_dy).norm() < 1e-11 * d.value.norm(), "{p:?}");
        }
    }

    #[test]
    fn dipole_gradient_laplace_and_free_surface() {
        let h = 1e-5;
        for p in [
            [1.3, -0.2],
            [0.4, -2.2],
            [4.0, -0.05],
            [-0.9, -1.6],
            [0.01, -1.0],
        ] {
            let f = |dy: f64, dz: f64| wave_dipole(K, [p[0] + dy, p[1] + dz]).value;
            let d = wave_dipole(K, p);
            let fy = (f(h, 0.0) - f(-h, 0.0)) / (2.0 * h);
            let fz = (f(0.0, h) - f(0.0, -h)) / (2.0 * h);
            let scale = d.gradient[0].norm() + d.gradient[1].norm();
            assert!((fy - d.gradient[0]).norm() < 1e-6 * scale, "{p:?} y");
            assert!((fz - d.gradient[1]).norm() < 1e-6 * scale, "{p:?} z");
            let h2 = 1e-3;
            let lap = (f(h2, 0.0) + f(-h2, 0.0) + f(0.0, h2) + f(0.0, -h2) - 4.0 * f(0.0, 0.0))
                / (h2 * h2);
            assert!(lap.norm() < 1e-4 * d.value.norm().max(1.0), "{p:?}: {lap}");
        }
        for y in [-3.0, -0.5, 0.7, 2.0, 9.0] {
            let d = wave_dipole(K, [y, 0.0]);
            let residual = (K * d.value - d.gradient[1]).norm();
            assert!(
                residual < 1e-11 * d.value.norm().max(1.0),
                "{y}: {residual}"
            );
        }
    }

    #[test]
    fn multipoles_satisfy_the_free_surface_condition() {
        let form = LewisForm::fit(3.0, 1.0, 0.9)
            .expect("Lewis form")
            .conformal_map();
        let h = 1e-6;
        for s in [1.05, 1.7, 4.0, -2.5] {
            // On the real ζ axis outside the circle: z = 0.
            let zeta = Complex64::new(s, 0.0);
            let z = form.map(zeta);
            assert!(z.im.abs() < 1e-12);
            for m in 1..=4 {
                let f = |zeta: Complex64| {
                    zeta.powi(-(2 * m as i32 + 1))
                        + Complex64::new(0.0, K * form.scale) * free_surface_bracket(&form, m, zeta)
                };
                // φ_z via a step in ζ that moves Z straight down: dZ = −i h.
                let dzeta = Complex64::new(0.0, -h) / form.derivative(zeta);
                let phi_z = -(f(zeta + dzeta).re - f(zeta - dzeta).re) / (2.0 * h);
                let residual = K * f(zeta).re - phi_z;
                assert!(residual.abs() < 1e-6, "m {m} s {s}: {residual}");
                // Antisymmetry: Re F(−ζ̄) = −Re F(ζ) off the axis.
                let q = Complex64::new(0.6 * s, -1.1);
                assert!((f(-q.conj()).re + f(q).re).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn zero_terms_do_not_panic() {
        let water = Water::deep(1000.0, 9.81);
        let form = LewisForm::fit(3.0, 1.0, 0.9).expect("Lewis form");
        let c = sway_roll_multipole_infinite_frequency(&form, &water, 0);
        assert_eq!(c.added_mass, [[0.0; 2]; 2]);
        assert!(c.residual > 0.1, "{c:?}");
        let c = sway_roll_multipole(&form, 1.0, &water, 0);
        assert!(c.added_mass[SWAY][SWAY].is_finite() && c.residual.is_finite());
    }
}
