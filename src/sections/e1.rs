//! The complex exponential integral, exponentially scaled: e^z E1(z).
//!
//! E1(z) = ∫_z^∞ e^{−t}/t dt with the principal branch (cut along the
//! negative real axis). The free-surface Green function needs it in the
//! left half-plane, where E1 itself overflows but e^z E1(z) ~ 1/z stays
//! tame, hence the scaling. On the cut the value is the limit **from
//! above**, E1(−x + i0) = −Ei(x) − iπ; for Im z < 0 the reflection
//! E1(z̄) = conj E1(z) is used.
//!
//! Regions (Im z ≥ 0), each used where it is accurate to ≈1e-15:
//! - |z| ≥ 40: asymptotic series e^z E1(z) ~ Σ (−1)ⁿ n!/z^{n+1}, truncated
//!   at its smallest term (≤ e^{−40}; valid for |arg z| < 3π/2, so also on
//!   the cut, where the omitted −iπe^z is below 1e-17 of the value);
//! - |z| < 2, or near the negative real axis (|z| + Re z ≤ 6): the power
//!   series E1(z) = −γ − ln z − Σ_{n≥1} (−z)ⁿ/(n·n!) (A&S 5.1.11), whose
//!   terms there hardly cancel;
//! - elsewhere: the continued fraction
//!   e^z E1(z) = 1/(z + 1 − 1²/(z + 3 − 2²/(z + 5 − …))) (A&S 5.1.22,
//!   even contraction), evaluated by the modified Lentz method.
//!
//! Tested against a 40-digit mpmath table (`tests/data/exp_e1_mpmath.csv`)
//! and Abramowitz & Stegun Table 5.1.

use num_complex::Complex64;

/// Euler–Mascheroni constant γ.
pub const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// Relative truncation tolerance of [`exp_e1`] (full double precision).
pub const FULL_PRECISION: f64 = 1e-17;

/// e^z E1(z), principal branch, limit from above on the negative real axis.
pub fn exp_e1(z: Complex64) -> Complex64 {
    exp_e1_to(z, FULL_PRECISION)
}

/// e^z E1(z) with the series, continued fraction and asymptotic expansion
/// truncated at relative size `tolerance` (the free-surface Green function
/// uses 1e-12: its panel integrals are accurate to ≈1e-8 anyway, and the
/// shorter expansions save a third of the section-solve time).
pub fn exp_e1_to(z: Complex64, tolerance: f64) -> Complex64 {
    if z.im < 0.0 {
        return exp_e1_to(z.conj(), tolerance).conj();
    }
    let tol2 = tolerance * tolerance;
    let r = z.norm();
    if r == 0.0 {
        return Complex64::new(f64::INFINITY, 0.0);
    }
    if r >= 40.0 {
        asymptotic(z, tol2)
    } else if uses_series(z) {
        e1_series_with_log(z, ln_from_above(z), tolerance) * z.exp()
    } else {
        continued_fraction(z, tol2)
    }
}

/// Whether [`exp_e1_to`] evaluates `z` (Im z ≥ 0, z ≠ 0) by the power
/// series E1 = −γ − ln z − Σ (−z)ⁿ/(n n!).
pub fn uses_series(z: Complex64) -> bool {
    let r = z.norm();
    r < 40.0 && (r < 2.0 || r + z.re <= 6.0)
}

/// E1(z) by the power series with ln z given (`log`, branch chosen by the
/// caller), truncated at relative size `tolerance`.
pub fn e1_series_with_log(z: Complex64, log: Complex64, tolerance: f64) -> Complex64 {
    -EULER_GAMMA - log - series_sum(z, tolerance * tolerance)
}

/// E1(z) itself (overflows for Re z ≪ 0; prefer [`exp_e1`]).
pub fn e1(z: Complex64) -> Complex64 {
    exp_e1(z) * (-z).exp()
}

/// ln z with the branch from above on the cut: Im ln z = π there.
fn ln_from_above(z: Complex64) -> Complex64 {
    let mut log = z.ln();
    if z.im == 0.0 && z.re < 0.0 {
        log.im = std::f64::consts::PI;
    }
    log
}

/// Σ_{n≥1} (−z)ⁿ/(n n!) to relative size √`tol2`.
fn series_sum(z: Complex64, tol2: f64) -> Complex64 {
    let mut sum = Complex64::new(0.0, 0.0);
    let mut power = Complex64::new(1.0, 0.0); // (−z)ⁿ/n!
    for n in 1..200 {
        let inv_n = 1.0 / n as f64;
        power *= -z * inv_n;
        let term = power * inv_n;
        sum += term;
        if term.norm_sqr() <= tol2 * sum.norm_sqr() {
            break;
        }
    }
    sum
}

fn continued_fraction(z: Complex64, tol2: f64) -> Complex64 {
    // Modified Lentz for b0 + a1/(b1 + a2/(b2 + …)) with b_n = z + 2n + 1,
    // a_n = −n², giving 1/(e^z E1) = z + 1 − 1/(z + 3 − 4/(…)).
    let tiny = Complex64::new(1e-300, 0.0);
    let nonzero = |v: Complex64| if v.norm_sqr() == 0.0 { tiny } else { v };
    let mut f = nonzero(z + 1.0);
    let mut c = f;
    let mut d = Complex64::new(0.0, 0.0);
    for n in 1..20_000 {
        let a = -((n * n) as f64);
        let b = z + (2 * n + 1) as f64;
        d = nonzero(b + a * d).inv();
        c = nonzero(b + a / c);
        let delta = c * d;
        f *= delta;
        if (delta - 1.0).norm_sqr() < tol2.max(1e-32) {
            break;
        }
    }
    f.inv()
}

fn asymptotic(z: Complex64, tol2: f64) -> Complex64 {
    let inv = z.inv();
    let mut term = inv;
    let mut sum = term;
    let mut last = term.norm_sqr();
    for n in 1..60 {
        let next = -term * (n as f64) * inv;
        let size = next.norm_sqr();
        if size > last {
            break;
        }
        term = next;
        last = size;
        sum += term;
        if size < tol2 * sum.norm_sqr() {
            break;
        }
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn abramowitz_stegun_table_5_1() {
        // A&S Table 5.1: E1(0.5) = 0.5597735948, E1(1) = 0.2193839344,
        // E1(2) = 0.04890051071 (10 significant digits).
        for (x, v) in [
            (0.5, 0.559_773_594_8),
            (1.0, 0.219_383_934_4),
            (2.0, 0.048_900_510_71),
        ] {
            let got = e1(Complex64::new(x, 0.0));
            assert!(
                (got.re - v).abs() < 1e-9 * v && got.im.abs() < 1e-15,
                "{x}: {got}"
            );
        }
    }
}
