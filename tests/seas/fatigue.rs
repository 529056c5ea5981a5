//! Fatigue damage: closed forms, the narrow-band limit of Dirlik, and
//! Dirlik against rainflow counting of a simulated bimodal process.

use springing::seas::fatigue::{
    cycles_to_failure, dirlik_damage_rate, dirlik_parameters, narrow_band_damage_rate,
};
use springing::seas::rainflow::{miner_damage, rainflow};
use springing::ship::SnCurve;

fn curve(m: f64) -> SnCurve {
    SnCurve {
        m,
        log_a: 12.164,
        knee_cycles: None,
        m_after_knee: m,
    }
}

/// Γ(1 + m/2) and Γ(1 + m) for the integer slopes used (exact values).
fn gamma_half(m: u32) -> f64 {
    match m {
        3 => 0.75 * std::f64::consts::PI.sqrt(), // Γ(5/2)
        4 => 2.0,                                // Γ(3)
        _ => unreachable!(),
    }
}

/// Narrow band, single slope: D/T = ν₀ (2√2 σ)^m Γ(1 + m/2) / a (e.g.
/// DNV-RP-C203 §F.12). Dirlik, single slope, closed form (Dirlik 1985):
/// D/T = ν_p (2√m₀)^m [D₁ Q^m Γ(1+m) + (√2)^m Γ(1+m/2)(D₂ |R|^m + D₃)] / a.
/// The engine integrates the densities numerically: ≤ 1e-6.
#[test]
fn damage_rates_match_the_closed_forms() {
    let (m0, m1, m2, m4): (f64, f64, f64, f64) = (100.0, 60.0, 40.0, 30.0);
    for m in [3u32, 4] {
        let c = curve(m as f64);
        let a = 10f64.powf(c.log_a);
        let nu0 = (m2 / m0).sqrt() / (2.0 * std::f64::consts::PI);
        let nb = nu0 * (2.0 * 2f64.sqrt() * m0.sqrt()).powi(m as i32) * gamma_half(m) / a;
        let got = narrow_band_damage_rate(&c, m0, m2);
        assert!((got / nb - 1.0).abs() < 1e-6, "m {m}: NB {got} vs {nb}");
        let [d1, d2, d3, q, r] = dirlik_parameters([m0, m1, m2, m4]);
        let fact = (1..=m).product::<u32>() as f64;
        let nup = (m4 / m2).sqrt() / (2.0 * std::f64::consts::PI);
        let dk = nup / a
            * (2.0 * m0.sqrt()).powi(m as i32)
            * (d1 * q.powi(m as i32) * fact
                + 2f64.sqrt().powi(m as i32) * gamma_half(m) * (d2 * r.abs().powi(m as i32) + d3));
        let got = dirlik_damage_rate(&c, [m0, m1, m2, m4]);
        println!("m = {m}: Dirlik {got:.6e} vs closed form {dk:.6e}, narrow band {nb:.6e}");
        assert!((got / dk - 1.0).abs() < 1e-6, "m {m}: Dirlik {got} vs {dk}");
    }
}

/// Moments of a narrow spectrum: a band of relative width 2 % around ω_c.
fn narrow(wc: f64) -> [f64; 4] {
    let (lo, hi, n) = (0.99 * wc, 1.01 * wc, 2000);
    let h = (hi - lo) / n as f64;
    let mut m = [0.0; 4];
    for i in 0..n {
        let w = lo + (i as f64 + 0.5) * h;
        for (k, p) in [0, 1, 2, 4].iter().enumerate() {
            m[k] += w.powi(*p) * h;
        }
    }
    m
}

/// For a narrow spectrum Dirlik reduces to the Rayleigh narrow-band
/// result: ≤ 5 % (issue acceptance), also with a knee in the S–N curve.
#[test]
fn dirlik_reduces_to_narrow_band_for_a_narrow_spectrum() {
    let m = narrow(2.0);
    let scale = 400.0 / m[0];
    let m = m.map(|v| v * scale);
    for c in [
        curve(3.0),
        SnCurve {
            m: 3.0,
            log_a: 12.164,
            knee_cycles: Some(1e7),
            m_after_knee: 5.0,
        },
    ] {
        let nb = narrow_band_damage_rate(&c, m[0], m[2]);
        let dk = dirlik_damage_rate(&c, m);
        println!("narrow: Dirlik/NB = {:.4}", dk / nb);
        assert!((dk / nb - 1.0).abs() < 0.05);
    }
}

/// S–N curve: continuous at the knee, flatter slope below it.
#[test]
fn sn_curve_is_continuous_at_the_knee() {
    let c = SnCurve {
        m: 3.0,
        log_a: 12.164,
        knee_cycles: Some(1e7),
        m_after_knee: 5.0,
    };
    let sq = (10f64.powf(12.164) / 1e7).powf(1.0 / 3.0);
    let below = cycles_to_failure(&c, sq * (1.0 - 1e-12));
    let above = cycles_to_failure(&c, sq * (1.0 + 1e-12));
    assert!((below / above - 1.0).abs() < 1e-9 && (above / 1e7 - 1.0).abs() < 1e-9);
    assert!(cycles_to_failure(&c, sq / 2.0) / 1e7 - 32.0 < 1e-9);
}

/// A deterministic pseudo-random generator (SplitMix64) for the simulation.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Dirlik against rainflow counting of a simulated Gaussian process with a
/// bimodal (wave + springing-like) spectrum — the second, independent
/// method Dirlik's formula was fitted to (Dirlik 1985). No published
/// numerical bimodal example could be retrieved here; the simulation is
/// the reference. 1200 random-phase components, 3.6e5 samples (≈ 23 000
/// cycles of the high-frequency band): the rainflow damage has a sampling
/// scatter of a few %; tolerance 12 %. The narrow-band result
/// overestimates it (the known conservatism for bimodal spectra).
#[test]
fn dirlik_matches_rainflow_counting_for_a_bimodal_spectrum() {
    let c = curve(3.0);
    // Two bands: waves at 0.8 rad/s (variance 60 MPa²), springing at 4 rad/s
    // (variance 40 MPa²), each of relative width ±10 %.
    let bands = [(0.8, 60.0), (4.0, 40.0)];
    let mut comps = Vec::new();
    let mut rng = Rng(12345);
    let n_per = 600;
    for (wc, var) in bands {
        let (lo, hi) = (0.9 * wc, 1.1 * wc);
        let dw = (hi - lo) / n_per as f64;
        for i in 0..n_per {
            let w = lo + (i as f64 + 0.5) * dw;
            let s = var / (hi - lo); // flat density
            comps.push((
                w,
                (2.0 * s * dw).sqrt(),
                2.0 * std::f64::consts::PI * rng.next(),
            ));
        }
    }
    let mut m = [0.0; 4];
    for (w, a, _) in &comps {
        for (k, p) in [0, 1, 2, 4].iter().enumerate() {
            m[k] += 0.5 * a * a * w.powi(*p);
        }
    }
    let dt = 0.1;
    let samples = 360_000;
    let x: Vec<f64> = (0..samples)
        .map(|i| {
            let t = i as f64 * dt;
            comps.iter().map(|(w, a, p)| a * (w * t + p).cos()).sum()
        })
        .collect();
    let duration = samples as f64 * dt;
    // Rainflow counting (ASTM E1049, residue as half cycles) and Miner's sum.
    let rf = miner_damage(&c, &rainflow(&x)) / duration;
    let dk = dirlik_damage_rate(&c, m);
    let nb = narrow_band_damage_rate(&c, m[0], m[2]);
    println!(
        "bimodal: rainflow {rf:.4e}, Dirlik {dk:.4e} ({:+.1} %), narrow band {nb:.4e} ({:+.1} %)",
        100.0 * (dk / rf - 1.0),
        100.0 * (nb / rf - 1.0)
    );
    assert!((dk / rf - 1.0).abs() < 0.12, "Dirlik/rainflow {}", dk / rf);
    assert!(nb > rf, "narrow band should be conservative");
}
