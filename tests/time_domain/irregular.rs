//! Irregular seas (docs/theory.md §10.5, §10.7): 3-hour records of sea
//! state 0 (Hs 1.5 m, Tp 5 s) at 14 kn head seas, where the 2-node mode
//! springs.

use super::{column, simulate, AT_SPEED};
use springing::assessment::simulation::{Excitation, Simulation};

fn three_hours(seed: u64) -> Simulation {
    simulate(AT_SPEED, Excitation::SeaState(0), Some(10_800.0), seed)
}

/// Five seeds: the midship VBM's RMS within 3 % of the spectral value for
/// each and within 1.5 % on average (measured −0.19, −0.63, +0.26, −0.82,
/// −2.75 %: the components outnumber the record's Fourier lines, several
/// share a line and interfere, so the record's RMS scatters about the
/// process RMS Σ a²|H|²/2 by the seed); the components' own RMS, which
/// does not depend on the phases, within 0.5 % of the spectral value (the
/// discretisation of the spectrum into components; measured −0.16 %); the
/// Dirlik damage of the frequency domain within the five rainflow damages'
/// range and within two of their standard deviations of their mean
/// (measured: Dirlik 1.571e-4, rainflow 1.41–1.61e-4, mean 1.514e-4,
/// s = 0.08e-4).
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
        // The Gaussian scatter of a 3-h record's RMS (≈ 4.3 % here, the
        // 2-node band being narrow) bounds the deviation at 3σ as well.
        let scatter = s.rms_scatter.expect("an irregular sea has a scatter");
        assert!(
            d.abs() < 3.0 * scatter,
            "seed {}: {d:e} against 1σ {scatter:e}",
            sim.seed
        );
        let process = s.process_rms.expect("an irregular sea has a process RMS") / spectral - 1.0;
        assert!(
            process.abs() < 5e-3,
            "components' RMS {:+.2} % of the spectral",
            100.0 * process
        );
        let transient = sim.transient_residual.expect("a periodic record");
        assert!(
            transient < 1e-3,
            "seed {}: start-up transient {transient:e}",
            sim.seed
        );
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
