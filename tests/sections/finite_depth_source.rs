//! The finite-depth pulsating source (`src/sections/finite_depth.rs`,
//! docs/theory.md §4.13) against John's (1950) eigenfunction series, an
//! independent representation of the same function:
//!
//! ```text
//! G_h = i N₀ f(z) f(z_Q) e^{−ik₀|X|}
//!     − Σ_{n≥1} 4π cos k_n(z+h) cos k_n(z_Q+h) / (2k_n h + sin 2k_n h) e^{−k_n|X|},
//! k_n tan k_n h = −K,
//! ```
//!
//! which converges geometrically for X ≠ 0 (here summed until the terms
//! fall below 1e-17). The integral form is used by the solver; the series
//! only checks it.

use springing::sections::finite_depth::{DepthCorrection, Reach};
use springing::sections::kernels::pulsating_source;
use std::f64::consts::PI;

/// k_n h of the n-th evanescent mode (k tan kh = −K) by bisection on
/// ((n − ½)π, nπ).
fn evanescent(n: usize, kh_deep: f64) -> f64 {
    let (mut a, mut b) = ((n as f64 - 0.5) * PI, n as f64 * PI);
    let f = |x: f64| x * x.tan() + kh_deep;
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        // f rises from −∞ (just above (n−½)π) to Kh at nπ.
        if f(m) < 0.0 {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// John's series: value and gradient of G_h at p for a source at q.
fn john(k: f64, h: f64, p: [f64; 2], q: [f64; 2]) -> [num_complex::Complex64; 3] {
    use num_complex::Complex64 as C;
    let (ax, s) = ((p[0] - q[0]).abs(), (p[0] - q[0]).signum());
    let k0 = springing::water::dispersion::depth_wave_number(k * h) / h;
    // 4π cosh k₀(z+h) cosh k₀(z_Q+h)/(2k₀h + sinh 2k₀h) with e^{k₀h}
    // factored out of every hyperbolic function (no overflow in deep water).
    let x = k0 * h;
    let norm = 2.0 * PI / (4.0 * x * (-2.0 * x).exp() + 1.0 - (-4.0 * x).exp());
    let scaled = |z: f64, sign: f64| (k0 * z).exp() * (1.0 + sign * (-2.0 * k0 * (z + h)).exp());
    let (fz, dfz, fq) = (
        scaled(p[1], 1.0),
        k0 * scaled(p[1], -1.0),
        scaled(q[1], 1.0),
    );
    let wave = C::new(0.0, 1.0) * norm * fq * C::new(0.0, -k0 * ax).exp();
    let mut out = [wave * fz, wave * fz * C::new(0.0, -k0 * s), wave * dfz];
    for n in 1..100_000 {
        let kn = evanescent(n, k * h) / h;
        let a = -4.0 * PI / (2.0 * kn * h + (2.0 * kn * h).sin()) * (kn * (q[1] + h)).cos();
        let e = (-kn * ax).exp();
        let (c, sn) = ((kn * (p[1] + h)).cos(), (kn * (p[1] + h)).sin());
        out[0] += a * c * e;
        out[1] += -kn * s * a * c * e;
        out[2] += -kn * a * sn * e;
        if (kn * a * e).abs() < 1e-17 {
            break;
        }
    }
    out
}

/// G_h by the integral form: the deep-water source plus the correction.
fn integral(k: f64, h: f64, reach: Reach, p: [f64; 2], q: [f64; 2]) -> [num_complex::Complex64; 3] {
    use num_complex::Complex64 as C;
    let correction = DepthCorrection::new(Some(k), h, reach);
    let deep = pulsating_source(k, p, q);
    let re = correction.real_part(p, q);
    let im = correction.imaginary_part(p, q);
    [
        C::new(deep.value.re + re[0], im[0]),
        C::new(deep.d_dy.re + re[1], im[1]),
        C::new(deep.d_dz.re + re[2], im[2]),
    ]
}

/// Field and source points of a 35 m × 10 m section over its width and
/// depth, at horizontal separations from 1 m to 35 m.
fn pairs(h: f64) -> Vec<([f64; 2], [f64; 2])> {
    let mut out = Vec::new();
    for (yq, zq) in [(0.0_f64, -10.0), (17.5, -0.3), (8.0, -6.0), (17.5, 0.0)] {
        for (y, z) in [
            (1.0, -10.0),
            (-17.5, -2.0),
            (17.5, -0.01),
            (-6.0, -(h - 0.2).min(9.0)),
        ] {
            if (y - yq).abs() >= 1.0 {
                out.push(([y, z], [yq, zq]));
            }
        }
    }
    out
}

/// The integral form equals John's series to 1e-9 of the largest of |G|
/// and 1 (value) and of |∇G| (gradient), at h/T = 1.05 … 20 for a draft of
/// 10 m and K from 1e-3 to 2 /m (K T 0.01 … 20): 1e-9 leaves room for the
/// series' and the quadrature's rounding; measured 5.0e-11.
#[test]
fn integral_form_equals_johns_series() {
    let mut worst = 0.0_f64;
    for h in [10.5, 12.0, 15.0, 20.0, 40.0, 200.0] {
        let reach = Reach {
            horizontal: 35.0,
            vertical: 10.0,
        };
        for k in [1e-3, 0.02, 0.1, 0.3, 0.8, 2.0] {
            for (p, q) in pairs(h) {
                let (a, b) = (integral(k, h, reach, p, q), john(k, h, p, q));
                let value = (a[0] - b[0]).norm() / b[0].norm().max(1.0);
                let gradient = ((a[1] - b[1]).norm() + (a[2] - b[2]).norm())
                    / (b[1].norm() + b[2].norm()).max(1e-3);
                assert!(
                    value < 1e-9 && gradient < 1e-9,
                    "h {h} K {k} P {p:?} Q {q:?}: value {value:.2e} ({} vs {}), gradient {gradient:.2e}",
                    a[0],
                    b[0]
                );
                worst = worst.max(value).max(gradient);
            }
        }
    }
    eprintln!("finite-depth source against John's series: worst {worst:.2e}");
}

/// The boundary conditions, from the kernel's own gradient: on the bottom
/// ∂G/∂z = 0, on the free surface K G − ∂G/∂z = 0 (and G = 0 at ω = ∞),
/// to 1e-10 of the gradient's scale, at h/T 1.05 … 4 and K T 0.01 … 20.
#[test]
fn bottom_and_free_surface_conditions_hold() {
    let reach = Reach {
        horizontal: 35.0,
        vertical: 10.0,
    };
    let q = [6.0, -7.0];
    for h in [10.5, 15.0, 40.0] {
        for k in [None, Some(1e-3), Some(0.1), Some(0.8), Some(2.0)] {
            let correction = DepthCorrection::new(k, h, reach);
            let full = |p: [f64; 2]| {
                let re = correction.real_part(p, q);
                let deep = match k {
                    Some(k) => {
                        let g = pulsating_source(k, p, q);
                        [g.value.re, g.d_dy.re, g.d_dz.re]
                    }
                    None => {
                        // ω = ∞: ln r − ln r₂.
                        let (x, zd, zi) = (p[0] - q[0], p[1] - q[1], p[1] + q[1]);
                        let (rd, ri) = (x * x + zd * zd, x * x + zi * zi);
                        [0.5 * (rd / ri).ln(), x / rd - x / ri, zd / rd - zi / ri]
                    }
                };
                let im = correction.imaginary_part(p, q);
                [
                    num_complex::Complex64::new(deep[0] + re[0], im[0]),
                    num_complex::Complex64::new(deep[2] + re[2], im[2]),
                ]
            };
            for y in [-17.0, -3.0, 0.0, 6.5, 17.5] {
                let [_, dz] = full([y, -h]);
                assert!(dz.norm() < 1e-10, "h {h} K {k:?} y {y}: bottom {dz}");
                let [g, dz] = full([y, 0.0]);
                let residual = match k {
                    Some(k) => (k * g - dz).norm() / (k * g.norm() + dz.norm()),
                    None => g.norm() / dz.norm(),
                };
                assert!(
                    residual < 1e-10,
                    "h {h} K {k:?} y {y}: surface {residual:.2e}"
                );
            }
        }
    }
}

/// Deep-water limit: from h = 50 B to 5000 B the correction ln r_b + D and
/// the difference of the imaginary parts vanish, within 2e-3 of |G| at
/// h = 50 B and falling at least fivefold per decade of depth (measured:
/// like 1/h², 2.5e-4 → 2.3e-6 → 2.3e-8 at K B = 0.5), for K B 0.5 … 10
/// over the section's points.
#[test]
fn correction_vanishes_in_deep_water() {
    let beam = 35.0;
    let reach = Reach {
        horizontal: beam,
        vertical: 10.0,
    };
    for kb in [0.5, 2.0, 10.0] {
        let k = kb / beam;
        let mut previous = f64::INFINITY;
        for ratio in [50.0, 500.0, 5000.0] {
            let h = ratio * beam;
            let correction = DepthCorrection::new(Some(k), h, reach);
            let mut worst = 0.0_f64;
            for (p, q) in pairs(h) {
                let deep = pulsating_source(k, p, q).value;
                let re = correction.real_part(p, q)[0];
                let im = correction.imaginary_part(p, q)[0] - deep.im;
                worst = worst.max(re.hypot(im) / deep.norm());
            }
            eprintln!("K B {kb}, h/B {ratio}: |G_h − G_∞|/|G_∞| ≤ {worst:.2e}");
            assert!(worst < 2e-3, "K B {kb} h/B {ratio}: {worst:.2e}");
            assert!(
                worst < 0.2 * previous,
                "K B {kb} h/B {ratio}: {worst:.2e} vs {previous:.2e}"
            );
            previous = worst;
        }
    }
}
