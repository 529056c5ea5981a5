//! e^z E1(z) against a 40-digit table computed with mpmath 1.3.0
//! (`tests/data/exp_e1_mpmath.csv`, 154 points: |z| from 1e-6 to 400,
//! arg z from 0 to π, including the cut approached from above and every
//! region boundary of the implementation). Tolerance 1e-13 relative:
//! double precision leaves ≈1e-15; the series near the cut loses up to
//! ~e^{|z|+Re z}·ε, bounded by the region limits.

use num_complex::Complex64;
use springing::sections::e1::exp_e1;

#[test]
fn matches_the_high_precision_table() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/exp_e1_mpmath.csv");
    let text = std::fs::read_to_string(path).expect("table");
    let mut worst = (0.0_f64, Complex64::new(0.0, 0.0));
    let mut count = 0;
    for line in text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("re_z"))
    {
        let v: Vec<f64> = line
            .split(',')
            .map(|t| t.parse().expect("number"))
            .collect();
        let z = Complex64::new(v[0], v[1]);
        let reference = Complex64::new(v[2], v[3]);
        let err = (exp_e1(z) - reference).norm() / reference.norm();
        if err > worst.0 {
            worst = (err, z);
        }
        count += 1;
    }
    eprintln!(
        "exp_e1: {count} points, worst relative error {:.2e} at z = {}",
        worst.0, worst.1
    );
    assert_eq!(count, 154);
    assert!(worst.0 < 1e-13, "worst {:.3e} at {}", worst.0, worst.1);
}

#[test]
fn reflection_below_the_real_axis() {
    let z = Complex64::new(-3.0, -2.0);
    assert_eq!(exp_e1(z), exp_e1(z.conj()).conj());
}
