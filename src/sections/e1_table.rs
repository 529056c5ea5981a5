//! Fast e^z E1(z) for the free-surface Green function, and the two
//! antiderivatives the closed-form panel integrals need
//! ([`super::influence`]): a Taylor expansion about the nearest node of a
//! precomputed grid.
//!
//! g(z) = e^z E1(z) satisfies g' = g − 1/z, so its Taylor coefficients
//! about a node w₀ follow from g(w₀) alone:
//!
//! ```text
//! g(w₀ + d) = Σ_n c_n dⁿ,   c₀ = g(w₀),   c_n = (c_{n−1} + (−1/w₀)ⁿ) / n
//! ```
//!
//! and the same coefficients integrate once and twice for F = g + ln z and
//! G = g + (1 + z) ln z − z ([`WaveTerms`]).
//!
//! On a square grid of spacing h = 0.125 covering the quadrant
//! Re z ≤ 0 ≤ Im z up to |Re z|, Im z = [`TABLE_EXTENT`] (where the Green
//! function needs it), |d| ≤ h/√2 = 0.088 and |w₀| ≥ 1.41 for
//! |z| ≥ [`TABLE_MIN`], so |d/w₀| ≤ 0.063 and about eight terms reach
//! 1e-12. Elsewhere (small |z|, large |z|, Re z > 0) the
//! series/continued-fraction/asymptotic evaluation of [`super::e1`] is
//! used, truncated at 1e-12.
//!
//! The grid (148 000 nodes of g, F, G and e^{w̄₀}, one 64-byte cache line
//! each: 9.5 MB, built in ≈ 40 ms) is an immutable memo of a pure
//! function, built once on first use ([`std::sync::OnceLock`]); results do
//! not depend on which thread builds it. Tests check the expansions
//! against the direct evaluation over the whole quadrant.

use super::e1::{e1_series_with_log, exp_e1_to, uses_series, EULER_GAMMA};
use num_complex::Complex64;
use std::sync::OnceLock;

/// Grid spacing.
const SPACING: f64 = 0.125;
/// Largest |Re z|, Im z covered by the grid.
pub const TABLE_EXTENT: f64 = 48.0;
/// Smallest |z| evaluated from the grid.
pub const TABLE_MIN: f64 = 1.5;
/// Truncation tolerance of the expansions.
const TOLERANCE: f64 = 1e-12;
/// 1/n for n = 0 … 21 (entry 0 unused).
const RECIPROCALS: [f64; 22] = {
    let mut r = [0.0; 22];
    let mut n = 1;
    while n < 22 {
        r[n] = 1.0 / n as f64;
        n += 1;
    }
    r
};

/// The values stored at one grid node w₀ (one 64-byte cache line).
#[derive(Debug, Clone, Copy)]
#[repr(align(64))]
struct Node {
    /// g(w₀) = e^{w₀} E1(w₀).
    g: Complex64,
    /// F(w₀) = g(w₀) + ln w₀.
    f_integral: Complex64,
    /// G(w₀) = g(w₀) + (1 + w₀) ln w₀ − w₀.
    g_integral: Complex64,
    /// e^{w̄₀}.
    wave: Complex64,
}

/// The grid w₀ = −j h + i·i h, row-major in j.
struct Table {
    nodes: usize,
    values: Vec<Node>,
}

impl Table {
    fn new() -> Table {
        let nodes = (TABLE_EXTENT / SPACING).round() as usize + 1;
        let mut values = Vec::with_capacity(nodes * nodes);
        for j in 0..nodes {
            for i in 0..nodes {
                let w = Complex64::new(-(j as f64) * SPACING, i as f64 * SPACING);
                values.push(if w.norm() < 1.0 {
                    // Never used (|z| ≥ TABLE_MIN picks nodes with |w₀| ≥ 1.41).
                    Node {
                        g: Complex64::new(0.0, 0.0),
                        f_integral: Complex64::new(0.0, 0.0),
                        g_integral: Complex64::new(0.0, 0.0),
                        wave: Complex64::new(0.0, 0.0),
                    }
                } else {
                    let direct = WaveTerms::direct(w, 1e-16);
                    Node {
                        g: direct.exp_e1,
                        f_integral: direct.f_integral,
                        g_integral: direct.g_integral,
                        wave: direct.wave,
                    }
                });
            }
        }
        Table { nodes, values }
    }

    /// The node nearest `z` (in the quadrant, inside the extent).
    fn nearest(&self, z: Complex64) -> (Complex64, &Node) {
        // Rounding of non-negative values as ⌊x + ½⌋ (a conversion, not a
        // libm call).
        let i = ((z.im / SPACING + 0.5) as usize).min(self.nodes - 1);
        let j = ((-z.re / SPACING + 0.5) as usize).min(self.nodes - 1);
        let w0 = Complex64::new(-(j as f64) * SPACING, i as f64 * SPACING);
        (w0, &self.values[j * self.nodes + i])
    }
}

fn table() -> &'static Table {
    static TABLE: OnceLock<Table> = OnceLock::new();
    TABLE.get_or_init(Table::new)
}

/// Whether `z` (with Im z ≥ 0) is evaluated from the grid.
fn on_grid(z: Complex64) -> bool {
    z.re <= 0.0
        && z.norm_sqr() >= TABLE_MIN * TABLE_MIN
        && -z.re <= TABLE_EXTENT
        && z.im <= TABLE_EXTENT
}

/// e^z E1(z) to ≈1e-12 relative (principal branch, limit from above on the
/// negative real axis), fast in the quadrant Re z ≤ 0 ≤ Im z.
pub fn exp_e1_fast(z: Complex64) -> Complex64 {
    if z.im < 0.0 {
        return exp_e1_fast(z.conj()).conj();
    }
    if !on_grid(z) {
        return exp_e1_to(z, TOLERANCE);
    }
    Expansion::about_nearest_node(z).g
}

/// The Taylor series of g = e^z E1(z) about the grid node w₀ nearest z
/// (z on the grid, Im z ≥ 0), with the sums that give its antiderivatives.
struct Expansion {
    node: &'static Node,
    /// d = z − w₀.
    d: Complex64,
    /// g(z) = Σ eₙ, eₙ = cₙ dⁿ.
    g: Complex64,
    /// Σ eₙ/(n+1).
    over_1: Complex64,
    /// Σ eₙ/((n+1)(n+2)).
    over_2: Complex64,
}

impl Expansion {
    fn about_nearest_node(z: Complex64) -> Expansion {
        let (w0, node) = table().nearest(z);
        let d = z - w0;
        // cₙ = (cₙ₋₁ + mⁿ)/n with m = −1/w₀, and the terms eₙ = cₙ dⁿ: the
        // coefficient, mⁿ and dⁿ recurrences are independent of each other
        // (short dependency chains), with constant reciprocals for 1/n.
        let m = -w0.conj() * (1.0 / w0.norm_sqr());
        let (mut c, mut m_n, mut d_n) =
            (node.g, Complex64::new(1.0, 0.0), Complex64::new(1.0, 0.0));
        let mut g = c;
        let mut over_1 = c;
        let mut over_2 = c * 0.5;
        for n in 1..RECIPROCALS.len() - 2 {
            m_n *= m;
            d_n *= d;
            c = (c + m_n) * RECIPROCALS[n];
            let term = c * d_n;
            g += term;
            over_1 += term * RECIPROCALS[n + 1];
            over_2 += term * (RECIPROCALS[n + 1] * RECIPROCALS[n + 2]);
            if term.norm_sqr() <= TOLERANCE * TOLERANCE * g.norm_sqr() {
                break;
            }
        }
        Expansion {
            node,
            d,
            g,
            over_1,
            over_2,
        }
    }
}

/// The functions the closed-form panel integrals of the free-surface
/// Green function need at one point z ([`super::influence`]): g = e^z E1(z),
/// its antiderivative F = g + ln z (F' = g since g' = g − 1/z), F's
/// antiderivative G = g + (1 + z) ln z − z, and e^{z̄}.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveTerms {
    /// g(z) = e^z E1(z).
    pub exp_e1: Complex64,
    /// F(z) = e^z E1(z) + ln z (→ −γ as z → 0).
    pub f_integral: Complex64,
    /// G(z) = e^z E1(z) + (1 + z) ln z − z (→ −γ as z → 0).
    pub g_integral: Complex64,
    /// e^{z̄}.
    pub wave: Complex64,
}

impl WaveTerms {
    /// All four at `z` to ≈1e-12 relative: from the nearest grid node by
    /// one Taylor series (g(w₀ + d) = Σ cₙ dⁿ gives F = F(w₀) +
    /// Σ cₙ dⁿ⁺¹/(n+1) and G = G(w₀) + F(w₀) d + Σ cₙ dⁿ⁺²/((n+1)(n+2));
    /// e^{z̄} = e^{w̄₀} e^{d̄}), or directly off the grid. The terms shrink
    /// at least as fast as |d/w₀|ⁿ ≤ 0.063ⁿ.
    pub fn new(z: Complex64) -> WaveTerms {
        if z.im < 0.0 {
            return WaveTerms::new(z.conj()).conjugate();
        }
        if !on_grid(z) {
            return WaveTerms::direct(z, TOLERANCE);
        }
        let Expansion {
            node,
            d,
            g,
            over_1,
            over_2,
        } = Expansion::about_nearest_node(z);
        let f_integral = node.f_integral + over_1 * d;
        let g_integral = node.g_integral + node.f_integral * d + over_2 * d * d;
        // e^{d̄} = Σ d̄ⁿ/n! to n = 8 (|d| ≤ h/√2 = 0.088: the first omitted
        // term is below 1e-15), by Estrin's scheme (short dependency chain).
        let x = d.conj();
        let x2 = x * x;
        let x4 = x2 * x2;
        let one = Complex64::new(1.0, 0.0);
        let low = (one + x) + x2 * (0.5 + x * (1.0 / 6.0));
        let high = (1.0 / 24.0 + x * (1.0 / 120.0)) + x2 * (1.0 / 720.0 + x * (1.0 / 5040.0));
        let exp_d = low + x4 * (high + x4 * (1.0 / 40320.0));
        WaveTerms {
            exp_e1: g,
            f_integral,
            g_integral,
            wave: node.wave * exp_d,
        }
    }

    /// Direct evaluation (series / continued fraction / asymptotic
    /// expansion truncated at `tolerance`, and the elementary functions).
    pub fn direct(z: Complex64, tolerance: f64) -> WaveTerms {
        if z.norm_sqr() == 0.0 {
            let limit = Complex64::new(-EULER_GAMMA, 0.0);
            return WaveTerms {
                exp_e1: Complex64::new(f64::INFINITY, 0.0),
                f_integral: limit,
                g_integral: limit,
                wave: Complex64::new(1.0, 0.0),
            };
        }
        // Principal branch, Im ln z = +π on the negative real axis (from
        // above, also for a signed zero).
        let arg = if z.im == 0.0 && z.re < 0.0 {
            std::f64::consts::PI
        } else {
            z.im.atan2(z.re)
        };
        let ln_z = Complex64::new(0.5 * z.norm_sqr().ln(), arg);
        // One e^z serves g (by the series) and e^{z̄} = conj(e^z); one ln z
        // serves the series, F and G.
        let exp_z = z.exp();
        let g = if uses_series(z) {
            e1_series_with_log(z, ln_z, tolerance) * exp_z
        } else {
            exp_e1_to(z, tolerance)
        };
        let f_integral = g + ln_z;
        WaveTerms {
            exp_e1: g,
            f_integral,
            g_integral: f_integral + z * ln_z - z,
            wave: exp_z.conj(),
        }
    }

    fn conjugate(self) -> WaveTerms {
        WaveTerms {
            exp_e1: self.exp_e1.conj(),
            f_integral: self.f_integral.conj(),
            g_integral: self.g_integral.conj(),
            wave: self.wave.conj(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sections::e1::exp_e1;

    /// Over the whole quadrant (and across the region boundaries) the fast
    /// evaluation agrees with the full-precision one to 2e-12 of |g|.
    #[test]
    fn agrees_with_full_precision_everywhere() {
        let mut worst: f64 = 0.0;
        for a in 0..=240 {
            for b in 0..=240 {
                let z = Complex64::new(-0.2 * a as f64 - 0.013, 0.2 * b as f64 + 0.007);
                let (fast, full) = (exp_e1_fast(z), exp_e1(z));
                worst = worst.max((fast - full).norm() / full.norm());
            }
        }
        assert!(worst < 2e-12, "{worst}");
        // Outside the table and in the other half-planes too.
        for z in [
            Complex64::new(3.0, 1.0),
            Complex64::new(-60.0, 5.0),
            Complex64::new(-1.0, -4.0),
        ] {
            assert!((exp_e1_fast(z) - exp_e1(z)).norm() < 2e-12 * exp_e1(z).norm());
        }
    }

    /// The grid evaluation of all four terms against the direct one, over
    /// the quadrant and across the grid boundary (|z| = 1.5).
    #[test]
    fn wave_terms_agree_with_direct_evaluation() {
        let mut worst: f64 = 0.0;
        for a in 0..=120 {
            for b in 0..=120 {
                let z = Complex64::new(-0.4 * a as f64 - 0.031, 0.4 * b as f64 + 0.017);
                let (fast, full) = (WaveTerms::new(z), WaveTerms::direct(z, 1e-17));
                for (u, v) in [
                    (fast.exp_e1, full.exp_e1),
                    (fast.f_integral, full.f_integral),
                    (fast.g_integral, full.g_integral),
                    (fast.wave, full.wave),
                ] {
                    worst = worst.max((u - v).norm() / v.norm());
                }
            }
        }
        assert!(worst < 2e-12, "{worst}");
        // F and G are the antiderivatives: central differences, on the grid
        // and in the directly evaluated disc (series path).
        for z in [
            Complex64::new(-3.3, 2.2),
            Complex64::new(-0.4, 0.3),
            Complex64::new(0.2, 0.9),
        ] {
            let h = 1e-5;
            let at = |dz: f64| WaveTerms::new(z + dz);
            let df = (at(h).f_integral - at(-h).f_integral) / (2.0 * h);
            let dg = (at(h).g_integral - at(-h).g_integral) / (2.0 * h);
            assert!(
                (df - at(0.0).exp_e1).norm() < 1e-6 && (dg - at(0.0).f_integral).norm() < 1e-6,
                "{z}"
            );
        }
        // The direct path (shared ln z and e^z) against the independent
        // full-precision e^z E1(z) (checked against a 40-digit table) and
        // e^{z̄}.
        for z in [
            Complex64::new(-0.3, 0.1),
            Complex64::new(-1.7, 0.4),
            Complex64::new(-4.0, 1.0),
            Complex64::new(-9.0, 3.0),
            Complex64::new(-2.0, 0.0),
            Complex64::new(-0.5, -0.7),
        ] {
            let d = WaveTerms::direct(z, 1e-17);
            assert!(
                (d.exp_e1 - exp_e1(z)).norm() < 1e-13 * exp_e1(z).norm(),
                "{z}"
            );
            assert!(
                (d.wave - z.conj().exp()).norm() < 1e-15 * z.conj().exp().norm(),
                "{z}"
            );
        }
        // Limits at 0 and the conjugate half-plane.
        let zero = WaveTerms::new(Complex64::new(0.0, 0.0));
        assert!((zero.f_integral.re + EULER_GAMMA).abs() < 1e-15);
        let below = WaveTerms::new(Complex64::new(-2.0, -5.0));
        let above = WaveTerms::new(Complex64::new(-2.0, 5.0));
        assert!((below.g_integral - above.g_integral.conj()).norm() < 1e-14);
    }
}
