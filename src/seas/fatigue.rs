//! Fatigue damage from a stress spectrum (docs/theory.md §9.6): Palmgren–Miner
//! with an S–N curve N(S) = a S^{−m} (stress range S in MPa), optionally
//! bilinear with slope m₂ below the knee stress S_q = (a/N_q)^{1/m}.
//!
//! Damage rate D/T = ν ∫ p(S)/N(S) dS, with
//!
//! - **narrow band** (Rayleigh): ν = ν₀ = (1/2π)√(m₂/m₀) and, with
//!   Z = S/(2√m₀), p(Z) = Z e^{−Z²/2};
//! - **Dirlik** (1985, wide band): ν = ν_p = (1/2π)√(m₄/m₂) and
//!   p(Z) = (D₁/Q) e^{−Z/Q} + (D₂ Z/R²) e^{−Z²/(2R²)} + D₃ Z e^{−Z²/2} with
//!   x_m = (m₁/m₀)√(m₂/m₄), γ = m₂/√(m₀m₄), D₁ = 2(x_m − γ²)/(1 + γ²),
//!   R = (γ − x_m − D₁²)/(1 − γ − D₁ + D₁²), D₂ = (1 − γ − D₁ + D₁²)/(1 − R),
//!   D₃ = 1 − D₁ − D₂, Q = 1.25 (γ − D₃ − D₂R)/D₁.
//!
//! The integral is evaluated numerically (Gauss–Legendre on 150 intervals,
//! the knee on an interval boundary,
//! up to Z = max(14, 40Q, 14R)), so that the knee is handled exactly; a
//! test checks it against the closed forms of the single-slope curve.

use crate::quadrature::GAUSS8;
use crate::ship::SnCurve;

/// Cycles to failure at stress range `s` (MPa).
pub fn cycles_to_failure(curve: &SnCurve, s: f64) -> f64 {
    PreparedCurve::new(curve).cycles_to_failure(s)
}

/// An S–N curve with its constants evaluated once (a, the knee stress) and
/// integer slopes raised by repeated multiplication: the damage integrals
/// evaluate N(S) thousands of times per spectrum.
#[derive(Debug, Clone, Copy)]
struct PreparedCurve {
    a: f64,
    m: f64,
    /// (N_q, S_q, m₂) of the knee.
    knee: Option<(f64, f64, f64)>,
}

impl PreparedCurve {
    fn new(curve: &SnCurve) -> PreparedCurve {
        let a = 10f64.powf(curve.log_a);
        PreparedCurve {
            a,
            m: curve.m,
            knee: curve
                .knee_cycles
                .map(|nq| (nq, (a / nq).powf(1.0 / curve.m), curve.m_after_knee)),
        }
    }

    /// x^(−m), by powi for an integer slope.
    fn inverse_power(x: f64, m: f64) -> f64 {
        if m == m.round() && m.abs() <= 64.0 {
            x.powi(-(m as i32))
        } else {
            x.powf(-m)
        }
    }

    fn cycles_to_failure(&self, s: f64) -> f64 {
        if s <= 0.0 {
            return f64::INFINITY;
        }
        match self.knee {
            Some((nq, sq, m2)) if s < sq => nq * Self::inverse_power(s / sq, m2),
            _ => self.a * Self::inverse_power(s, self.m),
        }
    }
}

/// Dirlik's parameters (D₁, D₂, D₃, Q, R) from m₀, m₁, m₂, m₄.
pub fn dirlik_parameters(m: [f64; 4]) -> [f64; 5] {
    let [m0, m1, m2, m4] = m;
    let xm = m1 / m0 * (m2 / m4).sqrt();
    let g = m2 / (m0 * m4).sqrt();
    let d1 = 2.0 * (xm - g * g) / (1.0 + g * g);
    let r = (g - xm - d1 * d1) / (1.0 - g - d1 + d1 * d1);
    let d2 = (1.0 - g - d1 + d1 * d1) / (1.0 - r);
    let d3 = 1.0 - d1 - d2;
    let q = 1.25 * (g - d3 - d2 * r) / d1;
    [d1, d2, d3, q, r]
}

/// Gauss–Legendre intervals of the damage integrals.
const DAMAGE_INTERVALS: usize = 150;

/// ∫₀^{z_max} p(Z)/N(2√m₀ Z) dZ: 8-point Gauss–Legendre on
/// [`DAMAGE_INTERVALS`] intervals, with the knee of the S–N curve (where
/// 1/N has a kink) on an interval boundary, so that every interval's
/// integrand is smooth.
fn integrate(p: impl Fn(f64) -> f64, curve: &SnCurve, m0: f64, z_max: f64) -> f64 {
    integrate_on(p, curve, m0, z_max, DAMAGE_INTERVALS)
}

/// [`integrate`] on `intervals` intervals.
fn integrate_on(
    p: impl Fn(f64) -> f64,
    curve: &SnCurve,
    m0: f64,
    z_max: f64,
    intervals: usize,
) -> f64 {
    let scale = 2.0 * m0.sqrt();
    let curve = PreparedCurve::new(curve);
    let knee = curve
        .knee
        .map(|(_, sq, _)| sq / scale)
        .filter(|&z| z > 0.0 && z < z_max);
    let pieces: Vec<(f64, f64, usize)> = match knee {
        Some(z) => {
            let below = ((intervals as f64 * z / z_max).round() as usize).clamp(1, intervals - 1);
            vec![(0.0, z, below), (z, z_max, intervals - below)]
        }
        None => vec![(0.0, z_max, intervals)],
    };
    let mut sum = 0.0;
    for (a, b, n) in pieces {
        let h = (b - a) / n as f64;
        for i in 0..n {
            for (t, w) in GAUSS8 {
                let z = a + (i as f64 + t) * h;
                sum += w * h * p(z) / curve.cycles_to_failure(scale * z);
            }
        }
    }
    sum
}

/// Narrow-band (Rayleigh) damage per second of a stress process with
/// moments m₀, m₂ (MPa², rad/s).
pub fn narrow_band_damage_rate(curve: &SnCurve, m0: f64, m2: f64) -> f64 {
    if m0 <= 0.0 || m2 <= 0.0 {
        return 0.0;
    }
    let nu0 = (m2 / m0).sqrt() / (2.0 * std::f64::consts::PI);
    nu0 * integrate(|z| z * (-0.5 * z * z).exp(), curve, m0, 14.0)
}

/// Dirlik damage per second from m₀, m₁, m₂, m₄ (MPa², rad/s). Falls back
/// to the narrow-band result when the process is narrow to rounding
/// (γ > 1 − 1e-9), where Dirlik's coefficients are 0/0.
pub fn dirlik_damage_rate(curve: &SnCurve, m: [f64; 4]) -> f64 {
    let [m0, _, m2, m4] = m;
    if m0 <= 0.0 || m2 <= 0.0 || m4 <= 0.0 {
        return 0.0;
    }
    let g = m2 / (m0 * m4).sqrt();
    if g > 1.0 - 1e-9 {
        return narrow_band_damage_rate(curve, m0, m2);
    }
    let [d1, d2, d3, q, r] = dirlik_parameters(m);
    let nu_p = (m4 / m2).sqrt() / (2.0 * std::f64::consts::PI);
    let p = |z: f64| {
        let mut v = d3 * z * (-0.5 * z * z).exp();
        if d1 > 0.0 && q > 0.0 {
            v += d1 / q * (-z / q).exp();
        }
        if r.abs() > 0.0 {
            v += d2 * z / (r * r) * (-z * z / (2.0 * r * r)).exp();
        }
        v
    };
    let z_max = 14.0_f64.max(40.0 * q.abs()).max(14.0 * r.abs());
    nu_p * integrate(p, curve, m0, z_max)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The damage integral with the knee on an interval boundary is
    /// converged at [`DAMAGE_INTERVALS`]: against 16 times as many
    /// intervals, 1e-10 relative, for a knee below, near and above the
    /// bulk of the Rayleigh density and for Dirlik's wide-band density.
    #[test]
    fn damage_integral_is_converged() {
        let curve = SnCurve {
            m: 3.0,
            log_a: 12.164,
            knee_cycles: Some(1e7),
            m_after_knee: 5.0,
        };
        let rayleigh = |z: f64| z * (-0.5 * z * z).exp();
        let dirlik = |z: f64| {
            0.3 * z * (-0.5 * z * z).exp()
                + 0.5 / 0.4 * (-z / 0.4).exp()
                + 0.2 * z / 0.49 * (-z * z / 0.98).exp()
        };
        for m0 in [1.0, 100.0, 1e4] {
            for p in [&rayleigh as &dyn Fn(f64) -> f64, &dirlik] {
                let coarse = integrate_on(p, &curve, m0, 16.0, DAMAGE_INTERVALS);
                let fine = integrate_on(p, &curve, m0, 16.0, 16 * DAMAGE_INTERVALS);
                assert!(
                    (coarse - fine).abs() <= 1e-10 * fine,
                    "m0 {m0}: {coarse} vs {fine}"
                );
            }
        }
    }
}
