//! The forcing of a request and its frequency-domain references: regular
//! waves, pulses and the periodic record of an irregular sea
//! (docs/theory.md §10.5).

use crate::error::{Error, TimeDomainError};
use crate::response::model::ResponseModel;
use crate::seas::spectrum::{spreading, WaveSpectrum};
use crate::seas::statistics::{DirectionalSpectrum, ResponseSpectrum};
use crate::ship::{Condition, Ship};
use crate::strip::coefficients::FrequencyCoefficients;
use crate::time_domain::analysis::rms_scatter;
use crate::time_domain::forcing::{self, fast_length, Forcing, SplitMix64, WaveComponent};
use crate::time_domain::outputs::Outputs;
use num_complex::Complex64;
use rayon::prelude::*;

use super::*;

/// Part of the wave variance whose loss (components at ω_e = 0 or above the
/// Nyquist frequency) is reported as a warning.
const DROPPED_VARIANCE_WARNING: f64 = 1e-4;

/// The frequency-domain reference of one output over an irregular sea.
#[derive(Debug, Clone)]
pub(super) struct ReferenceOutput {
    pub(super) spectrum: ResponseSpectrum,
    pub(super) moments: [f64; 4],
    pub(super) spectral_rms: f64,
    pub(super) process_rms: f64,
    pub(super) zero_crossing_period: f64,
    pub(super) assessment_rms: f64,
    /// 1σ of the RMS of a Gaussian sea's record of this length, relative.
    pub(super) rms_scatter: f64,
}

/// The frequency-domain solution of an irregular sea on its wave grids.
#[derive(Debug, Clone)]
pub(super) struct Reference {
    pub(super) outputs: Vec<ReferenceOutput>,
    pub(super) top_encounter: f64,
}

/// The frequency-domain references of a regular wave.
pub(super) struct RegularReference {
    /// ω_e, rad/s.
    pub(super) omega_encounter: f64,
    /// ζ_a, m.
    pub(super) amplitude: f64,
    /// E_k(ω₀) per unit amplitude.
    pub(super) excitation: Vec<Complex64>,
    /// Every output's transfer function (the simulated model's form).
    pub(super) transfer: Vec<Complex64>,
    /// The same with the assessment's form of the 3-D correction.
    pub(super) assessment: Vec<Complex64>,
}

/// The forcing of a request and what the analysis needs of it.
pub(super) struct Forced {
    pub(super) forcing: Forcing,
    /// Samples simulated before t = 0 (taken from the end of a periodic record).
    pub(super) start_up_steps: usize,
    pub(super) components: usize,
    pub(super) reference: Option<Reference>,
    /// Regular wave: its frequency-domain references.
    pub(super) harmonic: Option<RegularReference>,
    pub(super) warnings: Vec<String>,
}

impl Forced {
    pub(super) fn new(
        ship: &Ship,
        [model, assessed]: [&ResponseModel; 2],
        condition: &Condition,
        request: &Request,
        max_step: f64,
        outputs: &Outputs,
    ) -> Result<Forced, Error> {
        let modes = model.modes;
        let steps_for = |duration: f64, step: f64| (duration / step).ceil().max(1.0) as usize;
        match request.excitation {
            Excitation::Regular {
                omega_wave,
                amplitude,
            } => {
                let duration = request.duration.unwrap_or(600.0);
                let steps = steps_for(duration, max_step);
                let step = duration / steps as f64;
                let c = model.strip.frequency(condition, omega_wave);
                let e = c.excitation();
                // Every output's transfer function of model `m` with its
                // coefficients `c` at ω₀.
                let solve = |m: &ResponseModel, c: &FrequencyCoefficients| {
                    let xi = m
                        .structure
                        .solve(c, &m.strip.restoring)
                        .ok_or(TimeDomainError::SingularImpedance { omega_wave })?;
                    Ok::<_, TimeDomainError>(
                        outputs
                            .outputs
                            .iter()
                            .map(|o| o.transfer(c.omega_encounter, &xi))
                            .collect::<Vec<_>>(),
                    )
                };
                let we = c.omega_encounter;
                let transfer = solve(model, &c)?;
                let assessment = solve(assessed, &assessed.strip.frequency(condition, omega_wave))?;
                let mut warnings = Vec::new();
                let periods = duration * we.abs() / (2.0 * std::f64::consts::PI);
                if periods < 2.0 * HARMONIC_PERIODS as f64 {
                    warnings.push(format!(
                        "the record holds {periods:.1} encounter periods; the steady amplitude is fitted over the last {HARMONIC_PERIODS}, so the start-up transient may not have died out"
                    ));
                }
                if c.encounter_floored {
                    warnings.push("the encounter frequency of this wave is floored (|ω_e| ≈ 0); strip theory is not valid there (docs/theory.md §5.4)".into());
                }
                Ok(Forced {
                    forcing: forcing::regular(&e, we, amplitude, step, steps + 1),
                    start_up_steps: 0,
                    components: 1,
                    reference: None,
                    harmonic: Some(RegularReference {
                        omega_encounter: we,
                        amplitude,
                        excitation: e,
                        transfer,
                        assessment,
                    }),
                    warnings,
                })
            }
            Excitation::Impulse {
                x,
                impulse,
                duration: tau,
            } => {
                let duration = request
                    .duration
                    .unwrap_or(super::request::DEFAULT_IMPULSE_RECORD);
                let step = max_step.min(tau / 16.0);
                let steps = steps_for(duration, step);
                let step = duration / steps as f64;
                let shape: Vec<f64> = (0..modes.modes.len())
                    .map(|r| modes.deflection_at(r, x))
                    .collect();
                Ok(Forced {
                    forcing: forcing::pulse(&shape, impulse, tau, step, steps + 1),
                    start_up_steps: 0,
                    components: 0,
                    reference: None,
                    harmonic: None,
                    warnings: Vec::new(),
                })
            }
            Excitation::SeaState(s) => irregular(
                ship,
                [model, assessed],
                condition,
                s,
                request,
                max_step,
                outputs,
            ),
        }
    }

    /// The inputs of the integrator: the start-up (the periodic record's
    /// end), the record, row-major.
    pub(super) fn inputs(&self) -> Vec<f64> {
        let n = self.forcing.modes;
        let samples = self.forcing.samples();
        let mut out = Vec::with_capacity((samples + self.start_up_steps) * n);
        if self.start_up_steps > 0 {
            // Periodic: sample j of the start-up is sample (N − S + j) mod N.
            let period = samples - 1;
            for j in 0..self.start_up_steps {
                let i = (period * 8 - self.start_up_steps + j) % period;
                out.extend_from_slice(&self.forcing.forces[i * n..(i + 1) * n]);
            }
        }
        out.extend_from_slice(&self.forcing.forces);
        out
    }
}

/// ω_e, E and ξ of `condition` on `grid`, and ξ of the `assessed` model.
#[allow(clippy::type_complexity)]
fn direction_solution(
    model: &ResponseModel,
    assessed: &ResponseModel,
    condition: &Condition,
    grid: &[f64],
) -> Result<Vec<(f64, Vec<Complex64>, Vec<Complex64>, Vec<Complex64>)>, TimeDomainError> {
    grid.par_iter()
        .map(|&w| {
            let singular = || TimeDomainError::SingularImpedance { omega_wave: w };
            let a = assessed.strip.frequency(condition, w);
            let xa = assessed
                .structure
                .solve(&a, &assessed.strip.restoring)
                .ok_or_else(singular)?;
            let c = model.strip.frequency(condition, w);
            let e = c.excitation();
            let xi = model
                .structure
                .solve(&c, &model.strip.restoring)
                .ok_or_else(singular)?;
            Ok((c.omega_encounter, e, xi, xa))
        })
        .collect()
}

/// Linear interpolation of complex samples `v` at `x` on increasing `grid`.
fn interpolate(grid: &[f64], v: &[Complex64], x: f64) -> Complex64 {
    let i = grid.partition_point(|g| *g <= x).clamp(1, grid.len() - 1);
    let t = (x - grid[i - 1]) / (grid[i] - grid[i - 1]);
    v[i - 1] * (1.0 - t) + v[i] * t
}

/// The forcing and frequency-domain reference of sea state `s`.
fn irregular(
    ship: &Ship,
    [model, assessed]: [&ResponseModel; 2],
    condition: &Condition,
    s: usize,
    request: &Request,
    max_step: f64,
    outputs: &Outputs,
) -> Result<Forced, Error> {
    let sea = &ship.sea_states[s];
    let duration = request.duration.unwrap_or(sea.duration);
    let samples = fast_length((duration / max_step).ceil() as usize);
    let step = duration / samples as f64;
    let resolution = 2.0 * std::f64::consts::PI / duration;
    let wave = WaveSpectrum::new(sea);
    let (lo, hi) = wave.band(crate::assessment::grid::DEFAULT_TAIL_FRACTION * 1e-2);
    let grid: Vec<f64> = (0..WAVE_GRID)
        .map(|i| lo * (hi / lo).powf(i as f64 / (WAVE_GRID - 1) as f64))
        .collect();
    let n = model.modes.modes.len();
    let mut rng = SplitMix64::new(request.seed);
    let mut components = Vec::new();
    let p = outputs.outputs.len();
    let mut spectra: Vec<Vec<DirectionalSpectrum>> = vec![Vec::new(); p];
    let mut assessment = vec![0.0; p];
    let mut process = vec![0.0; p];
    let mut top_encounter: f64 = 0.0;
    for (theta, weight) in spreading(sea.spreading_exponent) {
        let d = Condition::from_knots_and_degrees(
            condition.speed_knots,
            condition.heading_deg + theta.to_degrees(),
        );
        let solution = direction_solution(model, assessed, &d, &grid)?;
        let encounter: Vec<f64> = solution.iter().map(|s| s.0.abs()).collect();
        top_encounter = encounter.iter().copied().fold(top_encounter, f64::max);
        let density: Vec<f64> = grid.iter().map(|w| weight * wave.density(*w)).collect();
        for (i, o) in outputs.outputs.iter().enumerate() {
            spectra[i].push(DirectionalSpectrum {
                omega_wave: grid.clone(),
                encounter: encounter.clone(),
                density: solution
                    .iter()
                    .zip(&density)
                    .map(|((we, _, xi, _), s)| s * o.transfer(*we, xi).norm_sqr())
                    .collect(),
            });
            let alternative = DirectionalSpectrum {
                omega_wave: grid.clone(),
                encounter: encounter.clone(),
                density: solution
                    .iter()
                    .zip(&density)
                    .map(|((we, _, _, xa), s)| s * o.transfer(*we, xa).norm_sqr())
                    .collect(),
            };
            assessment[i] += ResponseSpectrum {
                directions: vec![alternative],
            }
            .moment(0);
        }
        // Components: as many as Fourier lines across the direction's
        // encounter band (at least two per line of the wave band).
        let (e_lo, e_hi) = encounter
            .iter()
            .fold((f64::INFINITY, 0.0_f64), |(a, b), w| (a.min(*w), b.max(*w)));
        let count = (((e_hi - e_lo) / resolution).ceil() as usize)
            .max(((hi - lo) / resolution * 2.0).ceil() as usize)
            .clamp(64, 200_000);
        let dw = (hi - lo) / count as f64;
        let e_of: Vec<Vec<Complex64>> = (0..n)
            .map(|k| solution.iter().map(|s| s.1[k]).collect())
            .collect();
        let xi_of: Vec<Vec<Complex64>> = (0..n)
            .map(|k| solution.iter().map(|s| s.2[k]).collect())
            .collect();
        for j in 0..count {
            let w0 = lo + (j as f64 + 0.5) * dw;
            let a = (2.0 * weight * wave.density(w0) * dw).sqrt();
            let phase = 2.0 * std::f64::consts::PI * rng.next_uniform();
            let (e, _) = model.strip.encounter(&d, w0);
            let we = e.omega_encounter;
            let excitation: Vec<Complex64> =
                (0..n).map(|k| interpolate(&grid, &e_of[k], w0)).collect();
            let xi: Vec<Complex64> = (0..n).map(|k| interpolate(&grid, &xi_of[k], w0)).collect();
            for (i, o) in outputs.outputs.iter().enumerate() {
                process[i] += 0.5 * a * a * o.transfer(we, &xi).norm_sqr();
            }
            components.push(WaveComponent {
                omega_encounter: we,
                amplitude: Complex64::from_polar(a, phase),
                excitation,
            });
        }
    }
    let (forcing, dropped) = forcing::periodic_record(&components, n, step, samples);
    let mut warnings = Vec::new();
    // Components beyond the Nyquist frequency are the spectrum's far tail
    // (its band reaches 1e-7 of the peak density); say so only when they
    // carry a noticeable part of the wave variance.
    let lost = dropped.variance / dropped.total_variance.max(f64::MIN_POSITIVE);
    if lost > DROPPED_VARIANCE_WARNING {
        warnings.push(format!(
            "{} of {} wave components ({:.2} % of the wave variance) fell on ω_e = 0 or above the Nyquist frequency and were left out",
            dropped.count,
            components.len(),
            100.0 * lost
        ));
    }
    // The record is periodic; close it with its first sample.
    let mut forcing = forcing;
    let first = forcing.forces[..n].to_vec();
    forcing.forces.extend_from_slice(&first);
    let z0 = forcing.wave_elevation[0];
    forcing.wave_elevation.push(z0);
    let reference = Reference {
        outputs: spectra
            .into_iter()
            .zip(process.iter().zip(&assessment))
            .map(|(directions, (&process, &assessment))| {
                let spectrum = ResponseSpectrum { directions };
                let moments = spectrum.moments();
                let stats = crate::seas::statistics::Statistics::from_moments(moments, duration);
                let scatter = rms_scatter(
                    &spectrum
                        .directions
                        .iter()
                        .map(|d| (&d.omega_wave[..], &d.encounter[..], &d.density[..]))
                        .collect::<Vec<_>>(),
                    duration,
                    top_encounter,
                );
                ReferenceOutput {
                    spectrum,
                    moments,
                    spectral_rms: stats.rms,
                    process_rms: process.sqrt(),
                    zero_crossing_period: stats.zero_crossing_period,
                    assessment_rms: assessment.max(0.0).sqrt(),
                    rms_scatter: scatter,
                }
            })
            .collect(),
        top_encounter,
    };
    let start_up = ((600.0_f64).min(duration) / step).round() as usize;
    Ok(Forced {
        forcing,
        start_up_steps: start_up,
        components: components.len(),
        reference: Some(reference),
        harmonic: None,
        warnings,
    })
}
