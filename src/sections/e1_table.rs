//! Fast e^z E1(z) for the free-surface Green function: a Taylor expansion
//! about the nearest node of a precomputed grid.
//!
//! g(z) = e^z E1(z) satisfies g' = g − 1/z, so its Taylor coefficients
//! about a node w₀ follow from g(w₀) alone:
//!
//! ```text
//! g(w₀ + d) = Σ_n c_n dⁿ,   c₀ = g(w₀),   c_n = (c_{n−1} + (−1/w₀)ⁿ) / n
//! ```
//!
//! On a square grid of spacing h = 0.125 covering the quadrant
//! Re z ≤ 0 ≤ Im z up to |Re z|, Im z = [`TABLE_EXTENT`] (where the Green
//! function needs it), |d| ≤ h/√2 = 0.088 and |w₀| ≥ 1.41 for
//! |z| ≥ [`TABLE_MIN`], so |d/w₀| ≤ 0.063 and about eight terms reach 1e-12. Elsewhere (small |z|, large
//! |z|, Re z > 0) the series/continued-fraction/asymptotic evaluation of
//! [`super::e1`] is used, truncated at 1e-12.
//!
//! The grid (148 000 values, 2.4 MB, built in ≈ 40 ms) is an immutable
//! memo of a pure function, built once on first use ([`std::sync::OnceLock`]);
//! results do not depend on which thread builds it. A test checks the
//! expansion against [`super::e1::exp_e1`] over the whole quadrant.

use super::e1::exp_e1_to;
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

/// Values g(w₀) on the grid w₀ = −j h + i·i h.
struct Table {
    nodes: usize,
    values: Vec<Complex64>,
}

impl Table {
    fn new() -> Table {
        let nodes = (TABLE_EXTENT / SPACING).round() as usize + 1;
        let mut values = Vec::with_capacity(nodes * nodes);
        for j in 0..nodes {
            for i in 0..nodes {
                let w = Complex64::new(-(j as f64) * SPACING, i as f64 * SPACING);
                values.push(if w.norm() < 1.0 {
                    Complex64::new(0.0, 0.0) // never used
                } else {
                    exp_e1_to(w, 1e-16)
                });
            }
        }
        Table { nodes, values }
    }
}

fn table() -> &'static Table {
    static TABLE: OnceLock<Table> = OnceLock::new();
    TABLE.get_or_init(Table::new)
}

/// e^z E1(z) to ≈1e-12 relative (principal branch, limit from above on the
/// negative real axis), fast in the quadrant Re z ≤ 0 ≤ Im z.
pub fn exp_e1_fast(z: Complex64) -> Complex64 {
    if z.im < 0.0 {
        return exp_e1_fast(z.conj()).conj();
    }
    if z.re > 0.0
        || z.norm_sqr() < TABLE_MIN * TABLE_MIN
        || -z.re > TABLE_EXTENT
        || z.im > TABLE_EXTENT
    {
        return exp_e1_to(z, TOLERANCE);
    }
    let t = table();
    let i = (z.im / SPACING).round() as usize;
    let j = (-z.re / SPACING).round() as usize;
    let (i, j) = (i.min(t.nodes - 1), j.min(t.nodes - 1));
    let w0 = Complex64::new(-(j as f64) * SPACING, i as f64 * SPACING);
    let d = z - w0;
    let minus_inv = -w0.inv();
    let mut c = t.values[j * t.nodes + i];
    let mut sum = c;
    let (mut power_inv, mut power_d) = (Complex64::new(1.0, 0.0), Complex64::new(1.0, 0.0));
    for n in 1..20 {
        power_inv *= minus_inv;
        power_d *= d;
        c = (c + power_inv) / n as f64;
        let term = c * power_d;
        sum += term;
        if term.norm_sqr() <= TOLERANCE * TOLERANCE * sum.norm_sqr() {
            break;
        }
    }
    sum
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
}
