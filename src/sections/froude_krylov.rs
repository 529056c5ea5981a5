//! Sectional Froude–Krylov integral and the Smith-effect mean depth
//! (docs/theory.md §6.2):
//!
//! ```text
//! F(x) = −∮_C e^{kz} e^{−ik y sin β} n₃ dl = 2 ∫_{keel → waterline} e^{kz} cos(k y sin β) dy
//! ```
//!
//! (n into the fluid; on the starboard half n₃ dl = −dy, and the port half
//! is the mirror image, which turns e^{−iky sin β} into 2 cos). On each
//! straight segment of the contour kz + i k y sin β is linear, so the
//! integral is exact: Δy (e^{c₁} − e^{c₀})/(c₁ − c₀). A rectangle gives
//! F = 2 e^{−kT} sin(kB sin β/2)/(k sin β) → B e^{−kT} in head seas.
//!
//! Mean depth d̄: e^{−k d̄} B = F(β = 180°), so d̄ = −ln(F/B)/k, tending to
//! the mean draft A/B as k → 0.

use super::diffraction::DepthImage;
use super::geometry::SectionShape;
use crate::simd::{exp4_modulus_parts, exp_mean};
use num_complex::Complex64;

/// F(x) for wavenumber `k` and sin β (real: the section is symmetric) in
/// water of depth `depth` (None: deep): with the depth factor
/// f(z) = (e^{kz} + q e^{−kz})/(1 + q), q = e^{−2kh}, F is the deep-water
/// integral plus q times the same integral of e^{−kz}, over 1 + q (both
/// in one pass over the contour, `exponential_integral`).
pub fn froude_krylov_integral(
    shape: &SectionShape,
    k: f64,
    sin_beta: f64,
    depth: Option<f64>,
) -> f64 {
    match DepthImage::new(k, depth) {
        None => exponential_integral(shape, k, k * sin_beta, None),
        Some(image) => exponential_integral(shape, k, k * sin_beta, Some(image)) / image.norm(),
    }
}

/// 2 ∫_{keel → waterline} e^{a z} cos(b y) dy along the contour, plus,
/// with an `image` (a = k in depth h), the same integral of
/// q e^{−a z} cos(b y) (q = e^{−2kh}). The exponentials e^{c} of the
/// contour points four at a time ([`crate::simd::exp4_modulus_parts`]);
/// the image's q e^{−az + iby} = t² e^{az + iby}, t = e^{−k(z+h)} from the
/// modulus ([`DepthImage::root_ratio`]), so one complex exponential per
/// point in any depth. Each segment contributes
/// 2 Re[Δy (e^{c₁} − e^{c₀})/(c₁ − c₀)], by the series of
/// e^{c₀} (e^d − 1)/d when |d| = |c₁ − c₀| < 0.01 (to d⁶: 2e-19 truncation;
/// the difference form then loses at most 1e-14).
fn exponential_integral(shape: &SectionShape, a: f64, b: f64, image: Option<DepthImage>) -> f64 {
    let mut sum = 0.0;
    // The previous point: y, exponent c and e^c, and the image's
    // exponent and q e^{c'} (zero in deep water).
    let mut previous: Option<(f64, Complex64, Complex64, Complex64, Complex64)> = None;
    let zero = Complex64::new(0.0, 0.0);
    for chunk in shape.points().chunks(4) {
        let (mut az, mut by) = ([0.0; 4], [0.0; 4]);
        for (l, p) in chunk.iter().enumerate() {
            az[l] = a * p[1];
            by[l] = b * p[0];
        }
        let (modulus, re, im) = exp4_modulus_parts(az, by);
        for (l, p) in chunk.iter().enumerate() {
            let (c, e) = (Complex64::new(az[l], by[l]), Complex64::new(re[l], im[l]));
            let (c_image, e_image) = match image {
                Some(i) => {
                    let t = i.root_ratio(modulus[l]);
                    (Complex64::new(-az[l], by[l]), e * (t * t))
                }
                None => (zero, zero),
            };
            if let Some((y0, c0, e0, c0_image, e0_image)) = previous {
                let dy = p[0] - y0;
                if dy != 0.0 {
                    sum += 2.0 * (dy * exp_mean(c - c0, e0, e)).re;
                    if image.is_some() {
                        sum += 2.0 * (dy * exp_mean(c_image - c0_image, e0_image, e_image)).re;
                    }
                }
            }
            previous = Some((p[0], c, e, c_image, e_image));
        }
    }
    sum
}

/// Smith-effect mean depth d̄(k), m.
pub fn mean_depth(shape: &SectionShape, k: f64) -> f64 {
    let beam = shape.beam();
    if beam <= 0.0 {
        return 0.0;
    }
    if k * shape.draft() < 1e-8 {
        return shape.area() / beam;
    }
    -(froude_krylov_integral(shape, k, 0.0, None) / beam).ln() / k
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rectangle() -> SectionShape {
        SectionShape::new(vec![[0.0, -2.5], [5.0, -2.5], [5.0, 0.0]])
    }

    /// In depth h the rectangle's F is B cosh k(h − T)/cosh kh in head
    /// seas and 2 f(−T) sin(kB sin β/2)/(k sin β) obliquely: 1e-12, for
    /// k h from 0.025 (shallow) to 45.
    #[test]
    fn rectangle_in_finite_depth_has_the_closed_form() {
        for h in [2.6_f64, 3.5, 10.0] {
            for k in [0.01_f64, 0.3, 2.0, 4.5] {
                let f_keel = (k * (h - 2.5)).cosh() / (k * h).cosh();
                for s in [0.0, 0.5, 1.0] {
                    let f = froude_krylov_integral(&rectangle(), k, s, Some(h));
                    let exact = if s == 0.0 {
                        10.0 * f_keel
                    } else {
                        2.0 * f_keel * (5.0 * k * s).sin() / (k * s)
                    };
                    assert!(
                        (f - exact).abs() <= 1e-12 * 10.0,
                        "h {h} k {k} s {s}: {f} vs {exact}"
                    );
                }
            }
        }
    }

    #[test]
    fn rectangle_in_head_seas_is_b_exp_minus_kt() {
        for k in [1e-6, 0.01, 0.3, 2.0, 9.0] {
            let f = froude_krylov_integral(&rectangle(), k, 0.0, None);
            let exact = 10.0 * (-2.5 * k).exp();
            assert!((f - exact).abs() <= 1e-10 * exact, "k {k}: {f} vs {exact}");
        }
    }

    #[test]
    fn rectangle_in_oblique_seas_matches_the_closed_form() {
        for (k, s) in [(0.2, 1.0), (1.3, 0.5), (4.0, -0.7)] {
            let f = froude_krylov_integral(&rectangle(), k, s, None);
            let exact = 2.0 * (-2.5 * k).exp() * (5.0 * k * s).sin() / (k * s);
            assert!(
                (f - exact).abs() <= 1e-10 * exact.abs().max(1e-3),
                "{k} {s}: {f} vs {exact}"
            );
        }
    }

    #[test]
    fn curved_section_matches_fine_quadrature_and_mean_depth_limits() {
        let shape = SectionShape::new(
            (0..=40)
                .map(|i| {
                    let t = std::f64::consts::FRAC_PI_2 * i as f64 / 40.0;
                    [3.0 * t.sin(), -2.0 * t.cos()]
                })
                .collect(),
        );
        let (k, s) = (0.8, 0.6);
        // Midpoint rule on each segment with 2000 sub-steps.
        let mut q = 0.0;
        for w in shape.points().windows(2) {
            for j in 0..2000 {
                let t = (j as f64 + 0.5) / 2000.0;
                let (y, z) = (
                    w[0][0] + t * (w[1][0] - w[0][0]),
                    w[0][1] + t * (w[1][1] - w[0][1]),
                );
                q += 2.0 * (k * z).exp() * (k * s * y).cos() * (w[1][0] - w[0][0]) / 2000.0;
            }
        }
        let f = froude_krylov_integral(&shape, k, s, None);
        assert!((f - q).abs() < 1e-7 * q.abs(), "{f} vs {q}");
        // d̄ → A/B as k → 0 and lies between 0 and the draft.
        let d0 = mean_depth(&shape, 1e-9);
        assert!((d0 - shape.area() / shape.beam()).abs() < 1e-9);
        let d1 = mean_depth(&shape, 1.0);
        assert!(d1 > 0.0 && d1 < shape.draft());
    }
}
