//! Gauss–Legendre rules on [0, 1] (nodes, weights summing to 1), shared by
//! the beam elements and the boundary-element panels.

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rules_integrate_their_degree_exactly() {
        for (rule, degree) in [(&GAUSS5[..], 9), (&GAUSS8[..], 15)] {
            for p in 0..=degree {
                let sum: f64 = rule.iter().map(|(x, w)| w * x.powi(p)).sum();
                assert!((sum - 1.0 / (p as f64 + 1.0)).abs() < 1e-15, "degree {p}");
            }
        }
    }
}
