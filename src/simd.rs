//! Elementary functions over whole arrays, four lanes at a time
//! (`wide::f64x4`): the complex exponentials of the wave exponents
//! e^{kz + iky sin β} on a section contour and the incident-wave phases
//! e^{−ik(x − x_m) cos β} along the hull, which the strip-theory assembly
//! evaluates tens of thousands of times per frequency.
//!
//! e^{a + ib} = e^a (cos b + i sin b), with `wide`'s exp and sin_cos
//! (Cephes/VCL polynomials after range reduction, ≈ 1 ulp; the tests
//! below find ≤ 4e-16 relative against `num_complex` on the arguments
//! met here). Not `wide`'s ln: it is off by up to 1.6e-13 relative (near
//! ln 0.707, measured against `f64::ln`); [`ln_all`] is this module's own
//! (exponent split and the atanh series, ≈ 1 ulp).
//! Lanes beyond a multiple of four use the scalar functions.
//! [`weighted_sum`] is the real-weighted complex dot product of the
//! Haskind integrals and the generalized forces, with independent partial
//! sums.

use num_complex::Complex64;
use wide::{f64x4, CmpGt, CmpLt};

/// The real and imaginary parts of e^{a_i + i b_i} for four lanes.
#[inline]
pub fn exp4_parts(a: [f64; 4], b: [f64; 4]) -> ([f64; 4], [f64; 4]) {
    let e = Complex4 {
        re: f64x4::from(a),
        im: f64x4::from(b),
    }
    .exp();
    (e.re.to_array(), e.im.to_array())
}

/// e^{a_i} and the real and imaginary parts of e^{a_i + i b_i} for four
/// lanes: [`exp4_parts`] with the modulus it multiplies the cosine and
/// sine by (the same values, bit for bit).
#[inline]
pub fn exp4_modulus_parts(a: [f64; 4], b: [f64; 4]) -> ([f64; 4], [f64; 4], [f64; 4]) {
    let modulus = f64x4::from(a).exp();
    let (sin, cos) = f64x4::from(b).sin_cos();
    (
        modulus.to_array(),
        (modulus * cos).to_array(),
        (modulus * sin).to_array(),
    )
}

/// The mean of e^c over a segment on which c is linear,
/// (e^{c₁} − e^{c₀})/d with d = c₁ − c₀, from e₀ = e^{c₀} and e₁ = e^{c₁};
/// by the series e₀ (e^d − 1)/d = e₀ Σ dⁿ/(n+1)! when |d| < 0.01 (to d⁶:
/// 2e-19 truncation; the difference form then loses at most 1e-14).
pub fn exp_mean(d: Complex64, e0: Complex64, e1: Complex64) -> Complex64 {
    if d.norm_sqr() < 1e-4 {
        let series = 1.0
            + d * (0.5
                + d * (1.0 / 6.0
                    + d * (1.0 / 24.0 + d * (1.0 / 120.0 + d * (1.0 / 720.0 + d / 5040.0)))));
        e0 * series
    } else {
        (e1 - e0) * d.conj() * (1.0 / d.norm_sqr())
    }
}

/// e^{z_i} for every z_i of `z`, four lanes at a time (the remainder by
/// `num_complex`).
pub fn exp_all(z: &[Complex64]) -> Vec<Complex64> {
    let mut out = Vec::with_capacity(z.len());
    let mut chunks = z.chunks_exact(4);
    for c in &mut chunks {
        out.extend(
            Complex4::from_lanes([c[0], c[1], c[2], c[3]])
                .exp()
                .to_lanes(),
        );
    }
    out.extend(chunks.remainder().iter().map(|z| z.exp()));
    out
}

/// e^{iθ_i} for every θ_i of `theta`.
pub fn cis_all(theta: &[f64]) -> Vec<Complex64> {
    let mut out = Vec::with_capacity(theta.len());
    let mut chunks = theta.chunks_exact(4);
    for t in &mut chunks {
        let (sin, cos) = f64x4::from([t[0], t[1], t[2], t[3]]).sin_cos();
        out.extend(lanes(cos, sin));
    }
    out.extend(
        chunks
            .remainder()
            .iter()
            .map(|t| Complex64::from_polar(1.0, *t)),
    );
    out
}

/// ln x_i for every x_i of `x` into `out` (same length), four lanes at a
/// time: x = 2^e m with m ∈ [1/√2, √2), ln x = e ln 2 + 2 atanh s,
/// s = (m − 1)/(m + 1), |s| ≤ 0.172, the series 2s Σ s^{2k}/(2k+1) to
/// k = 11 (truncation s²¹/23 < 2e-18 relative) by Horner, and ln 2 split
/// in a 32-bit head and a tail (e ln2_hi is exact). A chunk with a zero,
/// negative, subnormal or non-finite value uses `f64::ln` for all four
/// (e.g. ln 0 = −∞). Tested against `f64::ln` to 2.5e-16 of
/// max(|ln x|, 1).
pub fn ln_all(x: &[f64], out: &mut [f64]) {
    const LN2_HI: f64 = 6.931_471_803_691_238e-1;
    const LN2_LO: f64 = 1.908_214_929_270_587_7e-10;
    let n = x.len().min(out.len());
    let (xc, oc) = (x[..n].chunks_exact(4), out[..n].chunks_exact_mut(4));
    for (x, out) in xc.zip(oc) {
        let bits = [x[0], x[1], x[2], x[3]].map(f64::to_bits);
        // Positive and normal: exponent field 1 ..= 2046 and sign bit 0.
        if !bits.iter().all(|b| (b >> 52).wrapping_sub(1) < 2046) {
            for (o, v) in out.iter_mut().zip(x) {
                *o = v.ln();
            }
            continue;
        }
        // x = 2^e m, m ∈ [1, 2), taken to [1/√2, √2) by lanes (no branch).
        let m = f64x4::from(
            bits.map(|b| f64::from_bits((b & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000)),
        );
        let e = f64x4::from(bits.map(|b| ((b >> 52) as i64 - 1023) as f64));
        let high = m.cmp_gt(f64x4::splat(std::f64::consts::SQRT_2));
        let (m, e) = (high.blend(m * 0.5, m), high.blend(e + 1.0, e));
        let s = (m - 1.0) / (m + 1.0);
        let s2 = s * s;
        let mut series = f64x4::splat(1.0 / 23.0);
        for k in (0..11).rev() {
            series = series.mul_add(s2, f64x4::splat(1.0 / (2 * k + 1) as f64));
        }
        let ln = e * LN2_HI + (e * LN2_LO + (s + s) * series);
        out.copy_from_slice(&ln.to_array());
    }
    let tail = n - n % 4;
    for (o, v) in out[tail..n].iter_mut().zip(&x[tail..n]) {
        *o = v.ln();
    }
}

/// atan2(y, x) of four lanes of finite arguments, as `f64::atan2`
/// (including signed zeros; atan2(±0, ±0) = ±0 or ±π) to ≈ 1 ulp: the
/// octant reduction t = min/max(|x|, |y|) ≤ 1 and, above tan(π/8),
/// z = (t − 1)/(t + 1) in one division, then the Cephes rational
/// atan z = z + z³ P(z²)/Q(z²) on |z| ≤ tan(π/8). `wide`'s atan2 computes
/// the same rational after three divisions (its third range, t > 2.414,
/// cannot occur after the octant swap); this one saves a division per
/// lane (timings in docs/performance.md).
/// Tested against `f64::atan2` to 4.5e-16 (two ulp of π/2).
#[inline]
pub fn atan2(y: f64x4, x: f64x4) -> f64x4 {
    const P: [f64; 5] = [
        -8.750_608_600_031_904e-1,
        -1.615_753_718_733_365e1,
        -7.500_855_792_314_705e1,
        -1.228_866_684_490_136e2,
        -6.485_021_904_942_026e1,
    ];
    const Q: [f64; 5] = [
        2.485_846_490_142_306e1,
        1.650_270_098_316_988e2,
        4.328_810_604_912_903e2,
        4.853_903_996_359_137e2,
        1.945_506_571_482_614e2,
    ];
    // π/4 to more than double precision: its rounding error, halved as in
    // Cephes (the π/2 − r step below restores the other half).
    const PI_4_TAIL: f64 = 0.5 * 6.123_233_995_736_766e-17;
    let (ax, ay) = (x.abs(), y.abs());
    let swap = ay.cmp_gt(ax);
    let (small, large) = (swap.blend(ax, ay), swap.blend(ay, ax));
    let upper = small.cmp_gt(large * (std::f64::consts::SQRT_2 - 1.0));
    let numerator = upper.blend(small - large, small);
    // large = 0 only at x = y = 0, where z = 0.
    let denominator = upper.blend(
        small + large,
        large.cmp_gt(f64x4::ZERO).blend(large, f64x4::ONE),
    );
    let z = numerator / denominator;
    let zz = z * z;
    let p = P[1..]
        .iter()
        .fold(f64x4::splat(P[0]), |a, &c| a.mul_add(zz, f64x4::splat(c)));
    let q = Q[1..]
        .iter()
        .fold(zz + Q[0], |a, &c| a.mul_add(zz, f64x4::splat(c)));
    let mut r = (p / q).mul_add(z * zz, z)
        + upper.blend(
            f64x4::splat(std::f64::consts::FRAC_PI_4 + PI_4_TAIL),
            f64x4::ZERO,
        );
    r = swap.blend(f64x4::FRAC_PI_2 - r, r);
    // x < 0 (or −0): the supplementary angle; the sign of y last.
    r = f64x4::ONE
        .flip_signs(x)
        .cmp_lt(f64x4::ZERO)
        .blend(f64x4::PI - r, r);
    r.flip_signs(y)
}

/// Σ w_i z_i of real weights and complex values (the shorter length),
/// summed in four interleaved partial sums: independent additions that
/// the processor overlaps (a single running sum is one long dependency
/// chain). The rounding differs from a sequential sum by O(ε Σ|w z|).
pub fn weighted_sum(w: &[f64], z: &[Complex64]) -> Complex64 {
    let n = w.len().min(z.len());
    let (w, z) = (&w[..n], &z[..n]);
    let mut re = [0.0; 4];
    let mut im = [0.0; 4];
    let (wc, zc) = (w.chunks_exact(4), z.chunks_exact(4));
    let (wr, zr) = (wc.remainder(), zc.remainder());
    for (w, z) in wc.zip(zc) {
        for l in 0..4 {
            re[l] += w[l] * z[l].re;
            im[l] += w[l] * z[l].im;
        }
    }
    for (l, (w, z)) in wr.iter().zip(zr).enumerate() {
        re[l] += w * z.re;
        im[l] += w * z.im;
    }
    Complex64::new(
        (re[0] + re[1]) + (re[2] + re[3]),
        (im[0] + im[1]) + (im[2] + im[3]),
    )
}

/// Four complex numbers in structure-of-arrays form, for arithmetic on
/// all four lanes at once.
#[derive(Debug, Clone, Copy)]
pub struct Complex4 {
    /// Real parts.
    pub re: f64x4,
    /// Imaginary parts.
    pub im: f64x4,
}

impl Complex4 {
    /// The same value in every lane.
    #[inline]
    pub fn splat(z: Complex64) -> Complex4 {
        Complex4 {
            re: f64x4::splat(z.re),
            im: f64x4::splat(z.im),
        }
    }

    /// From four values.
    #[inline]
    pub fn from_lanes(z: [Complex64; 4]) -> Complex4 {
        Complex4 {
            re: f64x4::from([z[0].re, z[1].re, z[2].re, z[3].re]),
            im: f64x4::from([z[0].im, z[1].im, z[2].im, z[3].im]),
        }
    }

    /// The four values.
    #[inline]
    pub fn to_lanes(self) -> [Complex64; 4] {
        lanes(self.re, self.im)
    }

    /// |z|² of every lane.
    #[inline]
    pub fn norm_sqr(self) -> f64x4 {
        self.re * self.re + self.im * self.im
    }

    /// e^z of every lane: e^{Re z} (cos Im z + i sin Im z).
    #[inline]
    pub fn exp(self) -> Complex4 {
        let modulus = self.re.exp();
        let (sin, cos) = self.im.sin_cos();
        Complex4 {
            re: modulus * cos,
            im: modulus * sin,
        }
    }

    /// The complex conjugates.
    #[inline]
    pub fn conj(self) -> Complex4 {
        Complex4 {
            re: self.re,
            im: -self.im,
        }
    }
}

impl Complex4 {
    /// self × m + a, with fused multiply–adds.
    #[inline(always)]
    pub fn mul_add(self, m: Complex4, a: Complex4) -> Complex4 {
        Complex4 {
            re: self.re.mul_add(m.re, (-self.im).mul_add(m.im, a.re)),
            im: self.re.mul_add(m.im, self.im.mul_add(m.re, a.im)),
        }
    }

    /// self × s + a for a real s, with fused multiply–adds.
    #[inline(always)]
    pub fn scale_add(self, s: f64, a: Complex4) -> Complex4 {
        let s = f64x4::splat(s);
        Complex4 {
            re: self.re.mul_add(s, a.re),
            im: self.im.mul_add(s, a.im),
        }
    }
}

impl std::ops::Add for Complex4 {
    type Output = Complex4;
    #[inline]
    fn add(self, o: Complex4) -> Complex4 {
        Complex4 {
            re: self.re + o.re,
            im: self.im + o.im,
        }
    }
}

impl std::ops::Sub for Complex4 {
    type Output = Complex4;
    #[inline]
    fn sub(self, o: Complex4) -> Complex4 {
        Complex4 {
            re: self.re - o.re,
            im: self.im - o.im,
        }
    }
}

impl std::ops::Neg for Complex4 {
    type Output = Complex4;
    #[inline]
    fn neg(self) -> Complex4 {
        Complex4 {
            re: -self.re,
            im: -self.im,
        }
    }
}

impl std::ops::Mul for Complex4 {
    type Output = Complex4;
    #[inline]
    fn mul(self, o: Complex4) -> Complex4 {
        // Fused multiply–adds where the processor has them (one rounding
        // fewer, and a shorter dependency chain).
        Complex4 {
            re: self.re.mul_sub(o.re, self.im * o.im),
            im: self.re.mul_add(o.im, self.im * o.re),
        }
    }
}

impl std::ops::Mul<f64> for Complex4 {
    type Output = Complex4;
    #[inline]
    fn mul(self, s: f64) -> Complex4 {
        Complex4 {
            re: self.re * s,
            im: self.im * s,
        }
    }
}

#[inline]
fn lanes(re: f64x4, im: f64x4) -> [Complex64; 4] {
    let (re, im) = (re.to_array(), im.to_array());
    [
        Complex64::new(re[0], im[0]),
        Complex64::new(re[1], im[1]),
        Complex64::new(re[2], im[2]),
        Complex64::new(re[3], im[3]),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The four-lane atan2 against `f64::atan2`: every quadrant, both
    /// sides of the octant swap |y| = |x| and of the reduction threshold
    /// |y| = tan(π/8)|x|, signed zeros, and magnitudes far apart.
    #[test]
    fn atan2_agrees_with_libm() {
        let mut points: Vec<(f64, f64)> = (0..20_000)
            .map(|i| {
                let angle = -3.2 + 6.4 * i as f64 / 20_000.0;
                let r = 10f64.powi((i % 13) - 6);
                (r * angle.sin(), r * angle.cos())
            })
            .collect();
        let t = std::f64::consts::SQRT_2 - 1.0;
        for s in [1.0, -1.0] {
            for c in [1.0, -1.0] {
                for k in [
                    t,
                    t * (1.0 + 1e-15),
                    t * (1.0 - 1e-15),
                    1.0,
                    1.0 + 1e-15,
                    1e-300,
                ] {
                    points.push((s * k, c));
                    points.push((s, c * k));
                }
            }
        }
        for (y, x) in [
            (0.0, 0.0),
            (-0.0, 0.0),
            (0.0, -0.0),
            (-0.0, -0.0),
            (0.0, -2.0),
            (-0.0, -2.0),
            (3.0, 0.0),
            (-3.0, -0.0),
            (1e-300, 1e300),
            (1e300, -1e-300),
        ] {
            points.push((y, x));
        }
        let mut worst: f64 = 0.0;
        for chunk in points.chunks_exact(4) {
            let y = f64x4::from([chunk[0].0, chunk[1].0, chunk[2].0, chunk[3].0]);
            let x = f64x4::from([chunk[0].1, chunk[1].1, chunk[2].1, chunk[3].1]);
            for (&(y, x), a) in chunk.iter().zip(atan2(y, x).to_array()) {
                let exact = y.atan2(x);
                assert_eq!(a.is_sign_negative(), exact.is_sign_negative(), "{y} {x}");
                worst = worst.max((a - exact).abs());
            }
        }
        eprintln!("atan2: worst error {worst:.2e}");
        assert!(worst <= 4.5e-16, "{worst}");
    }

    #[test]
    fn ln_all_agrees_with_libm() {
        // Across the mantissa range (both sides of √2 and 1), tiny and huge
        // exponents, and the scalar fallbacks (zero, subnormal, a tail).
        let mut x: Vec<f64> = (0..4000)
            .map(|i| {
                let t = i as f64 / 4000.0;
                (0.5 + 1.5 * t) * 2f64.powi((i % 41) - 20)
            })
            .collect();
        x.extend([
            1.0,
            2.0,
            std::f64::consts::FRAC_1_SQRT_2,
            1e-300,
            1e300,
            0.0,
            5e-324,
            3.0,
            -0.0,
            f64::INFINITY,
        ]);
        x.push(std::f64::consts::SQRT_2);
        let mut out = vec![0.0; x.len()];
        ln_all(&x, &mut out);
        let mut worst: f64 = 0.0;
        for (v, l) in x.iter().zip(&out) {
            let exact = v.ln();
            if exact.is_finite() {
                worst = worst.max((l - exact).abs() / exact.abs().max(1.0));
            } else {
                assert_eq!(*l, exact);
            }
        }
        eprintln!("ln_all: worst error {worst:.2e} of max(|ln x|, 1)");
        assert!(worst <= 2.5e-16, "{worst}");
    }

    /// `wide`'s four-lane atan2, which the logarithmic influence rows use
    /// for the subtended angles (α = π on a panel itself from η = +0).
    #[test]
    fn atan2_agrees_with_the_scalar_function() {
        // All quadrants, the axes and signed zeros.
        let values = [-3.0, -1.0, -0.0, 0.0, 1e-300, 0.5, 2.0, 1e8];
        let (mut y, mut x) = (Vec::new(), Vec::new());
        for a in values {
            for b in values {
                y.push(a);
                x.push(b);
            }
        }
        let lanes = |v: &[f64]| f64x4::from([v[0], v[1], v[2], v[3]]);
        let angles: Vec<f64> = y
            .chunks_exact(4)
            .zip(x.chunks_exact(4))
            .flat_map(|(y, x)| atan2(lanes(y), lanes(x)).to_array())
            .collect();
        assert_eq!(angles.len(), y.len());
        for ((angle, y), x) in angles.iter().zip(&y).zip(&x) {
            let exact = y.atan2(*x);
            assert!(
                (angle - exact).abs() <= 4e-16 * exact.abs(),
                "{y} {x}: {angle} vs {exact}"
            );
            // (The sign of a zero angle may differ; ±π may not.)
            if exact != 0.0 {
                assert_eq!(
                    angle.is_sign_negative(),
                    exact.is_sign_negative(),
                    "{y} {x}"
                );
            }
        }
    }

    #[test]
    fn weighted_sum_equals_the_sequential_sum() {
        for n in [0, 1, 3, 4, 7, 33] {
            let w: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin()).collect();
            let z: Vec<Complex64> = (0..n)
                .map(|i| Complex64::new(i as f64, 1.0 - 0.5 * i as f64))
                .collect();
            let sequential: Complex64 = w.iter().zip(&z).map(|(w, z)| z * *w).sum();
            assert!((weighted_sum(&w, &z) - sequential).norm() <= 1e-13 * (1.0 + n as f64));
        }
    }

    /// Against `num_complex` (libm) over the arguments of the wave
    /// exponents: Re from −800 (underflow to 0) to 0, |Im| up to 400; and
    /// a length that leaves a scalar remainder.
    #[test]
    fn agree_with_the_scalar_functions() {
        let z: Vec<Complex64> = (0..4003)
            .map(|i| {
                let t = i as f64 / 4002.0;
                Complex64::new(-800.0 * t * t, 400.0 * (2.0 * t - 1.0) * (7.0 * t).cos())
            })
            .collect();
        for z in &z {
            let ([re, ..], [im, ..]) = exp4_parts([z.re, 0.0, -1.0, 2.0], [z.im, 1.0, 0.0, 0.5]);
            let (e, exact) = (Complex64::new(re, im), z.exp());
            assert!(
                (e - exact).norm() <= 4e-16 * exact.norm() + 1e-300,
                "{z}: {e} vs {exact}"
            );
        }
        // All four lanes, and the scalar remainder of cis_all.
        let (re, im) = exp4_parts([0.0, -1.0, -2.0, -3.0], [4.0, 5.0, 6.0, 7.0]);
        for l in 0..4 {
            let exact = Complex64::new(-(l as f64), 4.0 + l as f64).exp();
            assert!((Complex64::new(re[l], im[l]) - exact).norm() <= 4e-16 * exact.norm());
        }
        let theta: Vec<f64> = z.iter().map(|z| z.im).collect();
        for (c, t) in cis_all(&theta).iter().zip(&theta) {
            assert!((c - Complex64::from_polar(1.0, *t)).norm() <= 4e-16, "{t}");
        }
        // exp_all: four-lane chunks and the scalar remainder (4003 = 4 × 1000 + 3).
        for (e, z) in exp_all(&z).iter().zip(&z) {
            let exact = z.exp();
            assert!((e - exact).norm() <= 4e-16 * exact.norm() + 1e-300, "{z}");
        }
    }

    /// The modulus form gives exp4_parts' parts bit for bit and e^a.
    #[test]
    fn modulus_parts_are_exp4_parts_with_the_modulus() {
        let (a, b) = ([-700.0, -3.5, 0.0, 20.0], [1e3, -2.0, 0.7, 0.0]);
        let (m, re, im) = exp4_modulus_parts(a, b);
        assert_eq!((re, im), exp4_parts(a, b));
        for l in 0..4 {
            assert!((m[l] - a[l].exp()).abs() <= 2.5e-16 * a[l].exp(), "{l}");
        }
    }

    /// The fused complex products against `num_complex`, to a few ulps
    /// (one rounding fewer per component).
    #[test]
    fn fused_products_agree_with_num_complex() {
        let lanes = |k: f64| {
            Complex4::from_lanes(std::array::from_fn(|l| {
                Complex64::new((k + l as f64).sin() * 3.0, (2.0 * k - l as f64).cos())
            }))
        };
        let (a, b, c) = (lanes(0.3), lanes(1.7), lanes(-2.2));
        let (ab, fused, scaled) = (a * b, a.mul_add(b, c), a.scale_add(-0.7, c));
        let (a, b, c) = (a.to_lanes(), b.to_lanes(), c.to_lanes());
        for l in 0..4 {
            let scale = (a[l].norm() * b[l].norm()).max(c[l].norm());
            assert!((ab.to_lanes()[l] - a[l] * b[l]).norm() <= 4e-16 * scale);
            assert!((fused.to_lanes()[l] - (a[l] * b[l] + c[l])).norm() <= 6e-16 * scale);
            assert!((scaled.to_lanes()[l] - (a[l] * -0.7 + c[l])).norm() <= 4e-16 * scale);
        }
    }
}
