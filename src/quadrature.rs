//! Gauss–Legendre rules on [0, 1] (nodes, weights summing to 1), shared by
//! the beam elements and the boundary-element panels.

/// 2-point rule, exact for polynomials of degree ≤ 3.
pub const GAUSS2: [(f64, f64); 2] = [
    (0.211_324_865_405_187_1, 0.5),
    (0.788_675_134_594_812_9, 0.5),
];

/// 4-point rule, exact for polynomials of degree ≤ 7.
pub const GAUSS4: [(f64, f64); 4] = [
    (0.069_431_844_202_973_7, 0.173_927_422_568_726_9),
    (0.330_009_478_207_571_9, 0.326_072_577_431_273_1),
    (0.669_990_521_792_428_1, 0.326_072_577_431_273_1),
    (0.930_568_155_797_026_3, 0.173_927_422_568_726_9),
];

/// 5-point rule, exact for polynomials of degree ≤ 9.
pub const GAUSS5: [(f64, f64); 5] = [
    (0.046_910_077_030_668, 0.118_463_442_528_094_5),
    (0.230_765_344_947_158_5, 0.239_314_335_249_683_2),
    (0.5, 0.284_444_444_444_444_4),
    (0.769_234_655_052_841_5, 0.239_314_335_249_683_2),
    (0.953_089_922_969_332, 0.118_463_442_528_094_5),
];

/// 8-point rule, exact for polynomials of degree ≤ 15.
pub const GAUSS8: [(f64, f64); 8] = [
    (0.019_855_071_751_231_9, 0.050_614_268_145_188_1),
    (0.101_666_761_293_186_6, 0.111_190_517_226_687_2),
    (0.237_233_795_041_835_5, 0.156_853_322_938_943_6),
    (0.408_282_678_752_175, 0.181_341_891_689_181),
    (0.591_717_321_247_825, 0.181_341_891_689_181),
    (0.762_766_204_958_164_5, 0.156_853_322_938_943_6),
    (0.898_333_238_706_813_4, 0.111_190_517_226_687_2),
    (0.980_144_928_248_768_1, 0.050_614_268_145_188_1),
];

/// The n-point Gauss–Legendre rule on [0, 1] (nodes ascending, weights
/// summing to 1), exact for polynomials of degree ≤ 2n − 1: Newton's
/// method on the Legendre polynomial P_n from Tricomi's estimate of each
/// root, to machine precision.
pub fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut rule = Vec::with_capacity(n);
    for i in 0..n {
        // The i-th root of P_n on [−1, 1], descending.
        let theta = std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5);
        let mut x = theta.cos();
        let mut derivative = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for m in 2..=n {
                let p2 = ((2 * m - 1) as f64 * x * p1 - (m - 1) as f64 * p0) / m as f64;
                (p0, p1) = (p1, p2);
            }
            let pn = if n == 0 { 1.0 } else { p1 };
            let pn_minus = if n == 0 { 0.0 } else { p0 };
            derivative = n as f64 * (x * pn - pn_minus) / (x * x - 1.0);
            let step = pn / derivative;
            x -= step;
            if step.abs() < 1e-16 {
                break;
            }
        }
        let weight = 2.0 / ((1.0 - x * x) * derivative * derivative);
        rule.push((0.5 * (1.0 - x), 0.5 * weight));
    }
    rule
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn computed_rules_integrate_their_degree_exactly_and_match_the_tables() {
        for n in [1, 2, 5, 8, 12, 16, 24] {
            let rule = gauss_legendre(n);
            for p in 0..2 * n {
                let sum: f64 = rule.iter().map(|(x, w)| w * x.powi(p as i32)).sum();
                assert!(
                    (sum - 1.0 / (p as f64 + 1.0)).abs() < 2e-15,
                    "n {n} degree {p}"
                );
            }
        }
        for ((x, w), (tx, tw)) in gauss_legendre(8).iter().zip(GAUSS8) {
            assert!((x - tx).abs() < 1e-15 && (w - tw).abs() < 1e-15);
        }
    }

    #[test]
    fn rules_integrate_their_degree_exactly() {
        for (rule, degree) in [
            (&GAUSS2[..], 3),
            (&GAUSS4[..], 7),
            (&GAUSS5[..], 9),
            (&GAUSS8[..], 15),
        ] {
            for p in 0..=degree {
                let sum: f64 = rule.iter().map(|(x, w)| w * x.powi(p)).sum();
                assert!((sum - 1.0 / (p as f64 + 1.0)).abs() < 1e-15, "degree {p}");
            }
        }
    }
}
