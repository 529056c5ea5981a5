//! Radiation memory of the generalized strip model at one speed
//! (docs/theory.md §10.1–10.2).
//!
//! The strip coefficients of §5.2 are, with the station values a(x, ω),
//! b(x, ω) and a(x, ∞),
//!
//! ```text
//! A(ω) = J∘[Ψ(a) + (U/ω²) Δ(b) + (U²/ω²) Ψ'(a)],   B(ω) = Ψ(b) − U Δ(a) + (U²/ω²) Ψ'(b)
//! ```
//!
//! (Ψ, Ψ', Δ the pair integrals of §5.2, J the 3-D factors of §5.6). Their
//! limit with a → a(∞), b → 0 is A^∞(ω) = A(∞) + (U²/ω²) S with
//! A(∞) = J∘Ψ(a∞), S = J∘Ψ'(a∞), and B(∞) = −U Δ(a∞): the added mass tends
//! to A(∞), but −ω² A^∞(ω) keeps the frequency-independent stiffness
//! C_U = −U² S. The Cummins equation therefore reads
//!
//! ```text
//! (a + A∞) ξ̈ + (B_s + B∞) ξ̇ + (K + C + C_U) ξ + ∫₀ᵗ 𝒦(t − τ) ξ̇(τ) dτ = E(t)
//! ```
//!
//! with the memory 𝒦 whose transform is
//!
//! ```text
//! 𝒦̂(ω) = ∫₀^∞ 𝒦(t) e^{−iωt} dt = [B(ω) − B∞] + iω [A(ω) − A^∞(ω)]
//! ```
//!
//! so that at every ω the time-domain impedance equals the frequency-domain
//! Z(ω) of §8.1 exactly. [`RadiationMemory`] samples 𝒦̂ on the solved
//! section frequencies and on a stated tail beyond them (§10.2): above the
//! highest solved frequency ω_c every station's b and a − a(∞) fall as
//! (ω_c/ω)^p, p the station's own log-log slope at ω_c clamped to
//! [`TAIL_EXPONENTS`] (continuous with a continuous slope there); below the
//! lowest, B − B∞ is taken linear to zero at ω = 0.
//!
//! [`Retardation`] is the cosine transform 𝒦(t) = (2/π) ∫₀^∞ [B(ω) − B∞]
//! cos ωt dω of those samples (exact for the piecewise-linear
//! interpolant, Filon's idea), and [`Retardation::rebuilt_added_mass`] the
//! Ogilvie (1964) relation A(ω) = A^∞(ω) − (1/ω) ∫₀^∞ 𝒦(t) sin ωt dt: its
//! difference from the computed A is the causality residual of the strip
//! coefficients ([`OgilvieResidual`]).

use crate::strip::coefficients::StripModel;
use nalgebra::DMatrix;
use num_complex::Complex64;
use rayon::prelude::*;

/// Ratio of successive tail frequencies above the highest solved one.
pub const TAIL_RATIO: f64 = 1.08;
/// The tail reaches this multiple of the highest solved frequency.
pub const TAIL_EXTENT: f64 = 100.0;

/// A(ω), B(ω), their infinite-frequency limits and the speed stiffness
/// of one speed, sampled for the memory.
#[derive(Debug, Clone)]
pub struct RadiationMemory {
    /// U, m/s.
    pub speed: f64,
    /// Sample frequencies ω_j, rad/s, increasing: the solved section
    /// frequencies, then the tail.
    pub omega: Vec<f64>,
    /// How many of the samples are solved section frequencies.
    pub solved: usize,
    /// A(ω_j), kg.
    pub added_mass: Vec<DMatrix<f64>>,
    /// B(ω_j), kg/s.
    pub damping: Vec<DMatrix<f64>>,
    /// A^∞(ω_j) = A(∞) + (U²/ω_j²) S, kg.
    pub added_mass_limit: Vec<DMatrix<f64>>,
    /// A(∞) = J∘Ψ(a∞), kg.
    pub added_mass_infinite: DMatrix<f64>,
    /// B(∞) = −U Δ(a∞), kg/s.
    pub damping_infinite: DMatrix<f64>,
    /// C_U = −U² J∘Ψ'(a∞), N/m.
    pub speed_restoring: DMatrix<f64>,
}

impl RadiationMemory {
    /// The memory of `strip` at speed `speed` (m/s) on its solved section
    /// frequencies and the tail of the module doc.
    pub fn new(strip: &StripModel, speed: f64) -> RadiationMemory {
        let solved_omega = strip.section_frequencies().to_vec();
        let top = solved_omega[solved_omega.len() - 1];
        let mut omega = solved_omega.clone();
        let mut w = top * TAIL_RATIO;
        while w <= TAIL_EXTENT * top {
            omega.push(w);
            w *= TAIL_RATIO;
        }
        let infinite = strip.station_added_mass_infinite();
        let zero = vec![0.0; infinite.len()];
        let tail = Tail::new(strip, &solved_omega, &infinite);
        let samples: Vec<_> = omega
            .par_iter()
            .map(|&w| {
                let (a, b) = if w <= top {
                    strip.station_values(w)
                } else {
                    tail.station_values(w)
                };
                let r = strip.radiation_of_stations(&a, &b, w, speed);
                let lim = strip.radiation_of_stations(&infinite, &zero, w, speed);
                (r.added_mass, r.damping, lim.added_mass)
            })
            .collect();
        // A^∞(ω) = P + Q/ω² from ω = 1 and ω = 2: P = (4 A₂ − A₁)/3 = A(∞),
        // Q = 4 (A₁ − A₂)/3 = U² S, so C_U = −Q = 4 (A₂ − A₁)/3.
        let one = strip.radiation_of_stations(&infinite, &zero, 1.0, speed);
        let two = strip.radiation_of_stations(&infinite, &zero, 2.0, speed);
        let added_mass_infinite = (&two.added_mass * 4.0 - &one.added_mass) / 3.0;
        let speed_restoring = (&two.added_mass - &one.added_mass) * (4.0 / 3.0);
        let mut added_mass = Vec::with_capacity(samples.len());
        let mut damping = Vec::with_capacity(samples.len());
        let mut added_mass_limit = Vec::with_capacity(samples.len());
        for (a, b, l) in samples {
            added_mass.push(a);
            damping.push(b);
            added_mass_limit.push(l);
        }
        RadiationMemory {
            speed,
            solved: solved_omega.len(),
            omega,
            added_mass,
            damping,
            added_mass_limit,
            added_mass_infinite,
            damping_infinite: one.damping,
            speed_restoring,
        }
    }

    /// Number of modes.
    pub fn modes(&self) -> usize {
        self.added_mass_infinite.nrows()
    }

    /// 𝒦̂_kl at every sample.
    pub fn kernel_of_pair(&self, k: usize, l: usize) -> Vec<Complex64> {
        (0..self.omega.len())
            .map(|j| {
                Complex64::new(
                    self.damping[j][(k, l)] - self.damping_infinite[(k, l)],
                    self.omega[j] * (self.added_mass[j][(k, l)] - self.added_mass_limit[j][(k, l)]),
                )
            })
            .collect()
    }

    /// The time grid of [`Retardation`]: steps of π/(10 ω_c) up to ten
    /// periods of the lowest sample frequency, between 60 s and 600 s.
    pub fn time_grid(&self) -> Vec<f64> {
        let top = self.omega[self.solved - 1];
        let dt = std::f64::consts::PI / (10.0 * top);
        let end = (20.0 * std::f64::consts::PI / self.omega[0]).clamp(60.0, 600.0);
        let n = (end / dt).ceil() as usize;
        (0..=n).map(|i| i as f64 * dt).collect()
    }
}

/// The tail of every station's a(ω) − a(∞) and b(ω) above the highest
/// solved frequency ω_c (docs/theory.md §10.2): v(ω) = v(ω_c) (ω_c/ω)^p with
/// p the station's own log-log slope between the last two solved
/// frequencies, clamped to [`TAIL_EXPONENTS`], so that the sampled
/// memory is continuous with a continuous slope at ω_c wherever the slope
/// lies in that range (a kink there is the one feature a rational fit
/// cannot follow, and its error would spread over the whole band).
struct Tail {
    top: f64,
    infinite: Vec<f64>,
    /// a(ω_c) − a(∞) and its exponent, per station.
    added_mass: Vec<(f64, f64)>,
    /// b(ω_c) and its exponent, per station.
    damping: Vec<(f64, f64)>,
}

/// The range of the tail exponents p: at least 1 so that 𝒦̂ → 0 and B is
/// integrable, at most 8 (faster than any 2-D section's decay).
pub const TAIL_EXPONENTS: (f64, f64) = (1.0, 8.0);

impl Tail {
    fn new(strip: &StripModel, solved: &[f64], infinite: &[f64]) -> Tail {
        let top = solved[solved.len() - 1];
        let (a_top, b_top) = strip.station_values(top);
        let exponents = |last: &[f64], previous: &[f64]| -> Vec<(f64, f64)> {
            let ln_ratio = if solved.len() >= 2 {
                (top / solved[solved.len() - 2]).ln()
            } else {
                0.0
            };
            last.iter()
                .zip(previous)
                .map(|(&v, &u)| {
                    let p = -(v / u).ln() / ln_ratio;
                    let p = if p.is_finite() { p } else { 2.0 };
                    (v, p.clamp(TAIL_EXPONENTS.0, TAIL_EXPONENTS.1))
                })
                .collect()
        };
        let (a_previous, b_previous) = match solved.len() {
            0 | 1 => (a_top.clone(), b_top.clone()),
            n => strip.station_values(solved[n - 2]),
        };
        let excess =
            |a: &[f64]| -> Vec<f64> { a.iter().zip(infinite).map(|(a, i)| a - i).collect() };
        Tail {
            top,
            infinite: infinite.to_vec(),
            added_mass: exponents(&excess(&a_top), &excess(&a_previous)),
            damping: exponents(&b_top, &b_previous),
        }
    }

    /// a(ω) and b(ω) of every station at ω > ω_c.
    fn station_values(&self, omega: f64) -> (Vec<f64>, Vec<f64>) {
        let ratio = self.top / omega;
        (
            self.infinite
                .iter()
                .zip(&self.added_mass)
                .map(|(i, (v, p))| i + v * ratio.powf(*p))
                .collect(),
            self.damping
                .iter()
                .map(|(v, p)| v * ratio.powf(*p))
                .collect(),
        )
    }
}

/// (sin θ)/θ.
fn sinc(theta: f64) -> f64 {
    if theta.abs() < 1e-4 {
        1.0 - theta * theta / 6.0
    } else {
        theta.sin() / theta
    }
}

/// (sin θ − θ cos θ)/θ².
fn filon_odd(theta: f64) -> f64 {
    if theta.abs() < 1e-2 {
        let t2 = theta * theta;
        theta * (1.0 / 3.0 - t2 / 30.0 + t2 * t2 / 840.0)
    } else {
        (theta.sin() - theta * theta.cos()) / (theta * theta)
    }
}

/// ∫ f(x) cos(x t) dx and ∫ f(x) sin(x t) dx over [x₀, x₁] for f linear
/// from f₀ to f₁, in a form without cancellation as (x₁ − x₀) t → 0: with
/// c the midpoint, h the width, θ = h t/2 and s the slope,
/// cos: f̄ h cos(ct) sinc θ − s sin(ct) (h²/2) g(θ),
/// sin: f̄ h sin(ct) sinc θ + s cos(ct) (h²/2) g(θ), g = (sin θ − θ cos θ)/θ².
fn linear_segment(x0: f64, x1: f64, f0: f64, f1: f64, t: f64) -> (f64, f64) {
    let h = x1 - x0;
    let c = 0.5 * (x0 + x1);
    let mean = 0.5 * (f0 + f1);
    let slope = (f1 - f0) / h;
    let theta = 0.5 * h * t;
    let (sc, cc) = (c * t).sin_cos();
    let even = mean * h * sinc(theta);
    let odd = slope * 0.5 * h * h * filon_odd(theta);
    (even * cc - odd * sc, even * sc + odd * cc)
}

/// The retardation functions 𝒦_kl(t) of a [`RadiationMemory`].
#[derive(Debug, Clone)]
pub struct Retardation {
    /// t, s, increasing from 0.
    pub time: Vec<f64>,
    /// 𝒦(t_i), kg/s².
    pub kernel: Vec<DMatrix<f64>>,
}

impl Retardation {
    /// 𝒦(t) = (2/π) ∫₀^∞ [B(ω) − B∞] cos ωt dω at the times `time`, the
    /// samples of `memory` joined linearly (and linearly to zero at ω = 0).
    pub fn new(memory: &RadiationMemory, time: &[f64]) -> Retardation {
        let n = memory.modes();
        let mut x = vec![0.0];
        x.extend_from_slice(&memory.omega);
        let values: Vec<DMatrix<f64>> = std::iter::once(DMatrix::zeros(n, n))
            .chain(memory.damping.iter().map(|b| b - &memory.damping_infinite))
            .collect();
        let kernel = time
            .par_iter()
            .map(|&t| {
                let mut k = DMatrix::zeros(n, n);
                for s in 0..x.len() - 1 {
                    // Each segment's weights on its two end values.
                    let (c0, _) = linear_segment(x[s], x[s + 1], 1.0, 0.0, t);
                    let (c1, _) = linear_segment(x[s], x[s + 1], 0.0, 1.0, t);
                    k += &values[s] * c0 + &values[s + 1] * c1;
                }
                k * std::f64::consts::FRAC_2_PI
            })
            .collect();
        Retardation {
            time: time.to_vec(),
            kernel,
        }
    }

    /// A(ω) rebuilt from 𝒦 by Ogilvie's relation,
    /// A^∞(ω) − (1/ω) ∫₀^T 𝒦(t) sin ωt dt, with A^∞(ω) = A(∞) + (U²/ω²) S
    /// of `memory` (S = −C_U/U²).
    pub fn rebuilt_added_mass(&self, memory: &RadiationMemory, omega: f64) -> DMatrix<f64> {
        let n = memory.modes();
        let mut integral = DMatrix::zeros(n, n);
        for i in 0..self.time.len() - 1 {
            let (_, s0) = linear_segment(self.time[i], self.time[i + 1], 1.0, 0.0, omega);
            let (_, s1) = linear_segment(self.time[i], self.time[i + 1], 0.0, 1.0, omega);
            integral += &self.kernel[i] * s0 + &self.kernel[i + 1] * s1;
        }
        &memory.added_mass_infinite - &memory.speed_restoring / (omega * omega) - integral / omega
    }
}

/// max over the solved frequencies of |A_rebuilt − A| per mode pair.
#[derive(Debug, Clone)]
pub struct OgilvieResidual {
    /// kg.
    pub absolute: DMatrix<f64>,
    /// Over the pair's frequency-dependent range max_j |A(ω_j) − A^∞(ω_j)|
    /// (0 where that range is 0).
    pub relative: DMatrix<f64>,
}

impl OgilvieResidual {
    /// The residual of `retardation` against `memory` on its solved frequencies.
    pub fn new(memory: &RadiationMemory, retardation: &Retardation) -> OgilvieResidual {
        let n = memory.modes();
        let rebuilt: Vec<DMatrix<f64>> = (0..memory.solved)
            .into_par_iter()
            .map(|j| retardation.rebuilt_added_mass(memory, memory.omega[j]))
            .collect();
        let mut absolute = DMatrix::zeros(n, n);
        let mut range = DMatrix::<f64>::zeros(n, n);
        for (j, a) in rebuilt.iter().enumerate() {
            for k in 0..n {
                for l in 0..n {
                    let d = (a[(k, l)] - memory.added_mass[j][(k, l)]).abs();
                    absolute[(k, l)] = f64::max(absolute[(k, l)], d);
                    let v =
                        (memory.added_mass[j][(k, l)] - memory.added_mass_limit[j][(k, l)]).abs();
                    range[(k, l)] = f64::max(range[(k, l)], v);
                }
            }
        }
        let relative = DMatrix::from_fn(n, n, |k, l| {
            if range[(k, l)] > 0.0 {
                absolute[(k, l)] / range[(k, l)]
            } else {
                0.0
            }
        });
        OgilvieResidual { absolute, relative }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed-form segment integrals against Gauss–Legendre on the
    /// segment (1e-13: both are exact to rounding for a linear f).
    #[test]
    fn linear_segments_integrate_exactly() {
        let rule = crate::quadrature::gauss_legendre(40);
        for &(x0, x1, f0, f1, t) in &[
            (0.3, 0.9, 1.0, -2.0, 7.0),
            (1.0, 1.0001, 2.0, 3.0, 0.5),
            (0.0, 2.0, 0.0, 1.0, 1e-9),
            (2.0, 5.0, -1.0, 4.0, 30.0),
        ] {
            let (c, s) = linear_segment(x0, x1, f0, f1, t);
            let (mut rc, mut rs) = (0.0, 0.0);
            for &(xi, wi) in &rule {
                let x = x0 + (x1 - x0) * xi;
                let f = f0 + (f1 - f0) * xi;
                rc += (x1 - x0) * wi * f * (x * t).cos();
                rs += (x1 - x0) * wi * f * (x * t).sin();
            }
            let scale = (x1 - x0) * f0.abs().max(f1.abs());
            assert!((c - rc).abs() < 1e-13 * scale, "cos {c} {rc}");
            assert!((s - rs).abs() < 1e-13 * scale, "sin {s} {rs}");
        }
    }
}
