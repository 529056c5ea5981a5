//! Irregular seas (docs/theory.md §10.5, §10.7): 3-hour records of sea
//! state 0 (Hs 1.5 m, Tp 5 s) at 14 kn head seas, where the 2-node mode
//! springs.

use super::{column, simulate, AT_SPEED};
use springing::assessment::simulation::{Excitation, Simulation};

fn three_hours(seed: u64) -> Simulation {
    simulate(AT_SPEED, Excitation::SeaState(0), Some(10_800.0), seed)
}

/// Five seeds: the midship VBM's RMS within 3 % of the spectral value for
/// each (a 3-h record of a process this narrow-banded has only ≈ 150
/// independent cycles, so a few per cent is the statistical scatter:
/// measured −0.4, −0.8, +0.1, −1.0, −3.0 %) and within 1.5 % on average;
/// the Dirlik damage of the frequency domain lies within the five
/// rainflow damages' range and within two of their standard deviations of
/// their mean (measured: Dirlik 1.570e-4, rainflow 1.40–1.60e-4, mean
/// 1.502e-4, s = 0.08e-4).
#[test]
fn rms_and_rainflow_damage_agree_with_the_spectral_values() {
    let runs: Vec<Simulation> = (1..=5).map(three_hours).collect();
    let vbm = column(&runs[0], "bending_moment_midship");
    let mut deviations = Vec::new();
    for sim in &runs {
        let s = &sim.statistics[vbm];
        let spectral = s.spectral_rms.expect("an irregular sea has a spectral RMS");
        let d = s.simulated.rms / spectral - 1.0;
        assert!(d.abs() < 3e-2, "seed {}: RMS {:+.2} %", sim.seed, 100.0 * d);
        deviations.push(d);
    }
    let mean = deviations.iter().sum::<f64>() / 5.0;
    assert!(
        mean.abs() < 1.5e-2,
        "mean RMS deviation {:+.2} %",
        100.0 * mean
    );

    let damage: Vec<f64> = runs.iter().map(|s| s.fatigue[0].rainflow_damage).collect();
    let dirlik = runs[0].fatigue[0].dirlik_damage.expect("Dirlik");
    let mean = damage.iter().sum::<f64>() / 5.0;
    let spread = (damage.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / 4.0).sqrt();
    let (lo, hi) = damage
        .iter()
        .fold((f64::INFINITY, 0.0_f64), |(a, b), d| (a.min(*d), b.max(*d)));
    assert!(
        lo <= dirlik && dirlik <= hi,
        "Dirlik {dirlik:e} outside the seeds' {lo:e} … {hi:e}"
    );
    assert!(
        (mean - dirlik).abs() <= 2.0 * spread,
        "mean {mean:e}, s {spread:e}, Dirlik {dirlik:e}"
    );
}

/// The same seed gives the same record bit for bit, with one thread and
/// with four; another seed gives another record.
#[test]
fn a_seed_reproduces_its_record_bit_for_bit() {
    let pool = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a pool")
    };
    let one = pool(1).install(|| simulate(AT_SPEED, Excitation::SeaState(0), Some(1200.0), 42));
    let four = pool(4).install(|| simulate(AT_SPEED, Excitation::SeaState(0), Some(1200.0), 42));
    assert_eq!(one.series.len(), four.series.len());
    for (a, b) in one.series.iter().zip(&four.series) {
        assert!(a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits()));
    }
    assert!(one
        .wave_elevation
        .iter()
        .zip(&four.wave_elevation)
        .all(|(x, y)| x.to_bits() == y.to_bits()));
    let other = simulate(AT_SPEED, Excitation::SeaState(0), Some(1200.0), 43);
    assert_ne!(one.series[0], other.series[0]);
}
