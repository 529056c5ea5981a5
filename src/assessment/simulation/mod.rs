//! `springing simulate`: one condition of a ship in the time domain
//! (docs/theory.md §10).
//!
//! The stages, in order: the condition's water (its own depth if it has
//! one); the dry modes; the sections on the memory grid (geometric from
//! ω = 0.5 √(g/L) to the section cap ω²B/2g = 40 of the run,
//! [`MEMORY_FREQUENCIES`] frequencies); the strip model and zero-speed wet
//! modes; the radiation memory at the condition's speed with its Ogilvie
//! residual; one rational fit per memory column; the Cummins model and its
//! stability; the forcing; the exact integration; the statistics against the
//! frequency-domain solution of the same model.

mod decay;
mod forced;
mod memory_fit;
mod request;
mod results;

use decay::decay_of_two_node;
use forced::Forced;
use memory_fit::{fit_memory, impedance_error};
pub use memory_fit::{MemorySummary, ACCEPTED_FIT_ERROR};
pub use request::{check, memory_fit_options, Excitation, Request};
pub use results::{
    DecayResult, FatigueResult, HarmonicResult, OutputResult, SimulationTimings, SpectrumComparison,
};

use super::depths;
use super::MAX_SECTION_FREQUENCY_PARAMETER;
use crate::beam::DryModes;
use crate::error::{Error, TimeDomainError};
use crate::response::model::ResponseModel;
use crate::response::wet::WetMode;
use crate::seas::fatigue::{dirlik_damage_rate, narrow_band_damage_rate};
use crate::seas::rainflow::{miner_damage, rainflow};
use crate::sections::hull::HullSections;
use crate::sections::solver::SectionSolver;
use crate::ship::{Condition, Ship};
use crate::strip::three_d::Form;
use crate::time_domain::analysis::{
    band_spectrum, band_spectrum_of_pseudo, harmonic_amplitude, series_statistics,
};
use crate::time_domain::cummins::CumminsModel;
use crate::time_domain::integrate::FirstOrderHold;
use crate::time_domain::memory::{OgilvieResidual, RadiationMemory, Retardation};
use crate::time_domain::outputs::Outputs;
use crate::water::Water;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use std::time::Instant;

/// Section frequencies of the memory grid.
pub const MEMORY_FREQUENCIES: usize = 96;
/// Samples per period of the highest wet mode (the largest time step).
pub const SAMPLES_PER_PERIOD: f64 = 16.0;
/// Wave frequencies per direction at which the excitation and the
/// frequency-domain response are solved for an irregular sea.
pub const WAVE_GRID: usize = 3200;
/// Periods over which a regular wave's steady amplitude is fitted.
pub const HARMONIC_PERIODS: usize = 10;
/// Whole-record band width of the spectrum comparison, in Fourier lines.
pub const SPECTRUM_LINES_PER_BAND: f64 = 40.0;
/// Relative impedance error of the state-space model above which a
/// warning is given.
pub const IMPEDANCE_WARNING: f64 = 1e-2;
/// Passivity (smallest Hermitian eigenvalue of the fitted 𝒦̂ over max |𝒦̂|)
/// below which a warning is given.
pub const PASSIVITY_WARNING: f64 = -5e-3;
/// What is left of the start-up transient (relative) above which a warning
/// is given.
pub const TRANSIENT_WARNING: f64 = 1e-3;

/// One simulated condition.
#[derive(Debug, Clone)]
pub struct Simulation {
    /// The condition.
    pub condition: Condition,
    /// Its index in the file (0-based).
    pub condition_index: usize,
    /// The forcing.
    pub excitation: Excitation,
    /// The water of the condition.
    pub water: Water,
    /// The seed.
    pub seed: u64,
    /// Record length, s.
    pub duration: f64,
    /// Time step h, s.
    pub step: f64,
    /// Start-up simulated before t = 0 on the periodic record (irregular seas), s.
    pub start_up: f64,
    /// Number of wave components (irregular seas).
    pub components: usize,
    /// The highest wet frequency, which set the step, rad/s.
    pub highest_wet_frequency: f64,
    /// Zero-speed wet modes of the time domain's model (3-D correction on
    /// the infinite-frequency added mass, §10.2).
    pub wet_modes: Vec<WetMode>,
    /// Zero-speed wet modes with the assessment's form of the correction.
    pub wet_modes_assessment: Vec<WetMode>,
    /// The outputs (columns).
    pub outputs: Outputs,
    /// ζ(t_j) at midship.
    pub wave_elevation: Vec<f64>,
    /// y_i(t_j): `series[i][j]`.
    pub series: Vec<Vec<f64>>,
    /// Statistics per output.
    pub statistics: Vec<OutputResult>,
    /// Fatigue per location.
    pub fatigue: Vec<FatigueResult>,
    /// Regular wave only.
    pub harmonics: Vec<HarmonicResult>,
    /// Impulse only.
    pub decay: Option<DecayResult>,
    /// Irregular sea only.
    pub spectrum: Option<SpectrumComparison>,
    /// Memory, fits and checks.
    pub memory: MemorySummary,
    /// States of the Cummins system.
    pub states: usize,
    /// Timings.
    pub timings: SimulationTimings,
    /// Warnings.
    pub warnings: Vec<String>,
    /// What is left of the start-up transient, relative: for a regular wave
    /// the change of every output's steady amplitude between the last two
    /// windows of [`HARMONIC_PERIODS`] periods; for a sea state the largest
    /// |y(T) − y(0)| of the periodic record over the output's RMS.
    pub transient_residual: Option<f64>,
}

/// The memory grid of `ship`: [`MEMORY_FREQUENCIES`] frequencies,
/// geometric from 0.5 √(g/L) to the section cap of the run.
pub fn memory_frequencies(ship: &Ship) -> Vec<f64> {
    let beam_max = ship.hull.as_ref().map_or(1.0, |h| {
        h.stations.iter().map(|s| s.beam()).fold(0.0_f64, f64::max)
    });
    let cap = ship
        .water
        .wave_frequency(2.0 * MAX_SECTION_FREQUENCY_PARAMETER / beam_max.max(1e-9));
    let lo = 0.5 * (ship.water.gravity / ship.length_pp).sqrt();
    let n = MEMORY_FREQUENCIES;
    (0..n)
        .map(|i| lo * (cap / lo).powf(i as f64 / (n - 1) as f64))
        .collect()
}

/// A condition in words for messages.
fn describe(c: &Condition) -> String {
    format!("{} kn, {}°", c.speed_knots, c.heading_deg)
}

impl Simulation {
    /// Runs `request` on `ship`; `progress` receives one line per stage.
    pub fn run(
        ship: &Ship,
        request: &Request,
        progress: &(dyn Fn(&str) + Sync),
    ) -> Result<Simulation, Error> {
        check(ship, request)?;
        let start = Instant::now();
        let condition = ship.conditions[request.condition];
        let at = depths::ship_in(ship, ship.depth_of(&condition));
        let ship = &at;
        let hull = ship.hull_or_error()?;
        progress("dry modes and sections on the memory grid");
        let modes: DryModes = super::dry_modes(ship)?;
        let sections = HullSections::new(
            hull,
            &memory_frequencies(ship),
            &ship.water,
            &SectionSolver::default(),
            &|_, _| {},
        )?;
        // The time domain's causal form of the 3-D correction (§10.2), and
        // the assessment's form for the comparison.
        let model = ResponseModel::with_three_d_form(
            ship,
            hull,
            &modes,
            &sections,
            Form::InfiniteFrequency,
        );
        let assessed = ResponseModel::new(ship, hull, &modes, &sections);
        let mut warnings = Vec::new();
        if ship.structure.horizontal.is_some() {
            warnings.push(
                "the time domain is vertical: [structure.horizontal] is not simulated, and the stress columns are vertical bending only (springing run combines the lateral stresses, docs/theory.md §11.8)"
                    .to_string(),
            );
        }
        let mut timings = SimulationTimings {
            model: start.elapsed().as_secs_f64(),
            ..Default::default()
        };

        progress("radiation memory and Ogilvie's check");
        let t = Instant::now();
        let memory = RadiationMemory::new(&model.strip, condition.speed);
        let retardation = Retardation::new(&memory, &memory.time_grid());
        let ogilvie = OgilvieResidual::new(&memory, &retardation);
        timings.memory = t.elapsed().as_secs_f64();

        progress("rational fits and the state-space model");
        let t = Instant::now();
        let highest_wet = model.wet.iter().map(|w| w.omega).fold(0.0, f64::max);
        let summary = fit_memory(
            memory,
            retardation,
            ogilvie,
            highest_wet,
            (&model.structure, &model.strip.restoring),
            &request.fit,
        )?;
        let cummins = CumminsModel::new(
            &model.structure,
            &model.strip.restoring,
            &summary.memory,
            summary.fits.iter().map(|f| f.fit.realisation()).collect(),
        )?;
        let f = cummins.state_matrix();
        let g = cummins.input_matrix();
        let eigen = crate::linalg::eigenvalues_of(&f).ok_or(TimeDomainError::Eigenvalues)?;
        let worst = eigen
            .iter()
            .copied()
            .max_by(|a, b| a.re.total_cmp(&b.re))
            .unwrap_or_default();
        let mut summary = summary;
        summary.largest_real_part = worst.re;
        summary.impedance_error = impedance_error(
            &cummins,
            &model.structure,
            &model.strip.restoring,
            &summary.memory,
            (1.5 * highest_wet).max(summary.memory.omega[summary.memory.solved - 1]),
        );
        if worst.re > 0.0 {
            return Err(TimeDomainError::Unstable {
                condition: describe(&condition),
                real_part: worst.re,
                frequency: worst.im.abs(),
            }
            .into());
        }
        // The fits' stated accuracy (§10.3): every pair's error within
        // ACCEPTED_FIT_ERROR of its diagonals' largest |𝒦̂|.
        let n = summary.fit_error_of_diagonal.nrows();
        for l in 0..n {
            let worst = (0..n)
                .map(|k| summary.fit_error_of_diagonal[(k, l)])
                .fold(0.0, f64::max);
            if worst > ACCEPTED_FIT_ERROR {
                warnings.push(format!(
                    "the rational fit of the memory of mode {l} is off by {:.2e} of the diagonal's largest |K(iω)| (order {}), more than {ACCEPTED_FIT_ERROR:.0e} (docs/theory.md §10.3)",
                    worst,
                    summary.fits[l].order
                ));
            }
        }
        if summary.impedance_error > IMPEDANCE_WARNING {
            warnings.push(format!(
                "the state-space model's impedance differs from the frequency domain's by {:.2e} (relative, up to 1.5 × the highest wet frequency), more than {IMPEDANCE_WARNING:.0e} (docs/theory.md §10.4)",
                summary.impedance_error
            ));
        }
        if summary.passivity < PASSIVITY_WARNING {
            warnings.push(format!(
                "the fitted radiation memory is not passive: the Hermitian part of its transform has an eigenvalue {:.2e} of max |K(iω)| (docs/theory.md §10.4)",
                summary.passivity
            ));
        }
        let max_step = 2.0 * std::f64::consts::PI / (SAMPLES_PER_PERIOD * highest_wet);
        timings.state_space = t.elapsed().as_secs_f64();

        progress("forcing");
        let t = Instant::now();
        let outputs = Outputs::new(
            &modes,
            &model.summation,
            0.5 * ship.length_pp,
            ship.fatigue.as_ref(),
        );
        let forced = Forced::new(
            ship,
            [&model, &assessed],
            &condition,
            request,
            max_step,
            &outputs,
        )?;
        warnings.extend(forced.warnings.iter().cloned());
        timings.forcing = t.elapsed().as_secs_f64();

        progress(&format!(
            "integrating {} steps of {:.4} s ({} states)",
            forced.forcing.samples() - 1 + forced.start_up_steps,
            forced.forcing.step,
            cummins.states()
        ));
        let t = Instant::now();
        let hold = FirstOrderHold::new(&f, &g, forced.forcing.step);
        let h = outputs.matrix(cummins.states());
        let d = DMatrix::zeros(outputs.outputs.len(), cummins.modes());
        let p = outputs.outputs.len();
        let inputs = forced.inputs();
        let samples = inputs.len() / cummins.modes();
        let mut buffer = vec![0.0; samples * p];
        hold.run(&vec![0.0; cummins.states()], &inputs, &h, &d, &mut buffer);
        let skip = forced.start_up_steps;
        let records = forced.forcing.samples();
        let series: Vec<Vec<f64>> = (0..p)
            .map(|i| (skip..skip + records).map(|j| buffer[j * p + i]).collect())
            .collect();
        drop(buffer);
        timings.integration = t.elapsed().as_secs_f64();

        progress("statistics, rainflow, spectra");
        let t = Instant::now();
        let step = forced.forcing.step;
        let duration = (records - 1) as f64 * step;
        let statistics = outputs
            .outputs
            .iter()
            .enumerate()
            .map(|(i, o)| {
                let fd = forced.reference.as_ref().map(|r| &r.outputs[i]);
                OutputResult {
                    name: o.name.clone(),
                    unit: o.unit.to_string(),
                    simulated: series_statistics(&series[i], step),
                    spectral_rms: fd.map(|r| r.spectral_rms),
                    process_rms: fd.map(|r| r.process_rms),
                    spectral_zero_crossing_period: fd.map(|r| r.zero_crossing_period),
                    assessment_spectral_rms: fd.map(|r| r.assessment_rms),
                    rms_scatter: fd.map(|r| r.rms_scatter),
                }
            })
            .collect();
        let fatigue = match &ship.fatigue {
            None => Vec::new(),
            Some(fat) => outputs
                .stresses
                .iter()
                .map(|s| {
                    let cycles = rainflow(&series[s.output]);
                    let moments = forced
                        .reference
                        .as_ref()
                        .map(|r| r.outputs[s.output].moments);
                    FatigueResult {
                        name: s.name.clone(),
                        x: s.x,
                        rainflow_damage: miner_damage(&fat.sn_curve, &cycles),
                        dirlik_damage: moments
                            .map(|m| dirlik_damage_rate(&fat.sn_curve, m) * duration),
                        narrow_band_damage: moments
                            .map(|m| narrow_band_damage_rate(&fat.sn_curve, m[0], m[2]) * duration),
                        cycles: cycles.iter().map(|c| c.count).sum(),
                    }
                })
                .collect(),
        };
        // What is left of the start-up transient: for a regular wave the
        // change of the steady amplitude between the last two windows of
        // HARMONIC_PERIODS periods; for the periodic record of a sea state
        // the mismatch y(T) − y(0), which is zero in the steady state.
        let transient_residual = match (&forced.harmonic, forced.start_up_steps) {
            (Some(r), _) => {
                let span = (HARMONIC_PERIODS as f64 * 2.0 * std::f64::consts::PI
                    / r.omega_encounter.abs()
                    / step)
                    .round() as usize;
                (2 * span < records).then(|| {
                    series
                        .iter()
                        .map(|y| {
                            let last =
                                harmonic_amplitude(y, step, r.omega_encounter, HARMONIC_PERIODS);
                            let before = harmonic_amplitude(
                                &y[..y.len() - span],
                                step,
                                r.omega_encounter,
                                HARMONIC_PERIODS,
                            );
                            (last - before).norm() / last.norm().max(f64::MIN_POSITIVE)
                        })
                        .fold(0.0, f64::max)
                })
            }
            (None, s) if s > 0 => Some(
                series
                    .iter()
                    .zip(&statistics)
                    .map(|(y, st): (&Vec<f64>, &OutputResult)| {
                        (y[y.len() - 1] - y[0]).abs() / st.simulated.rms.max(f64::MIN_POSITIVE)
                    })
                    .fold(0.0, f64::max),
            ),
            _ => None,
        };
        if let Some(r) = transient_residual {
            if r > TRANSIENT_WARNING {
                warnings.push(format!(
                    "the start-up transient has not died out: the steady state is {:.1e} off (relative; docs/theory.md §10.5); give a longer --duration",
                    r
                ));
            }
        }
        let harmonics = forced
            .harmonic
            .as_ref()
            .map(|r| {
                // The state-space model's own steady response: its impedance
                // (fitted memory) solved at ω_e.
                let we = r.omega_encounter;
                let forces = DVector::from_iterator(
                    r.excitation.len(),
                    r.excitation.iter().map(|e| e * r.amplitude),
                );
                let own = cummins.impedance(we).lu().solve(&forces);
                outputs
                    .outputs
                    .iter()
                    .enumerate()
                    .map(|(i, o)| {
                        let y = harmonic_amplitude(&series[i], step, we, HARMONIC_PERIODS);
                        let fd = r.transfer[i] * r.amplitude;
                        let fa = r.assessment[i] * r.amplitude;
                        let fs = own
                            .as_ref()
                            .map(|x| o.transfer(we, x.as_slice()))
                            .unwrap_or(Complex64::new(f64::NAN, 0.0));
                        HarmonicResult {
                            state_space_amplitude: fs.norm(),
                            state_space_phase: fs.arg(),
                            assessment_amplitude: fa.norm(),
                            assessment_phase: fa.arg(),
                            name: o.name.clone(),
                            simulated_amplitude: y.norm(),
                            simulated_phase: y.arg(),
                            frequency_domain_amplitude: fd.norm(),
                            frequency_domain_phase: fd.arg(),
                        }
                    })
                    .collect()
            })
            .unwrap_or_default();
        let decay = match request.excitation {
            Excitation::Impulse { duration: tau, .. } => decay_of_two_node(
                &series,
                &outputs,
                &modes,
                &model,
                step,
                tau,
                condition.speed,
            ),
            _ => None,
        };
        let spectrum = forced.reference.as_ref().map(|r| {
            let i = outputs.bending_moment_midship;
            let width =
                SPECTRUM_LINES_PER_BAND * 2.0 * std::f64::consts::PI / (records as f64 * step);
            let top = r.top_encounter;
            let simulated = band_spectrum(&series[i], step, width, top);
            let frequency_domain = r.outputs[i]
                .spectrum
                .directions
                .iter()
                .map(|d| {
                    band_spectrum_of_pseudo(&d.omega_wave, &d.encounter, &d.density, width, top)
                })
                .fold(vec![0.0; simulated.omega.len()], |acc, v| {
                    acc.iter().zip(&v).map(|(a, b)| a + b).collect()
                });
            SpectrumComparison {
                omega: simulated.omega,
                simulated: simulated.density,
                frequency_domain,
                width,
            }
        });
        timings.analysis = t.elapsed().as_secs_f64();
        timings.total = start.elapsed().as_secs_f64();
        Ok(Simulation {
            condition,
            condition_index: request.condition,
            excitation: request.excitation,
            water: ship.water,
            seed: request.seed,
            duration,
            step,
            start_up: forced.start_up_steps as f64 * step,
            components: forced.components,
            highest_wet_frequency: highest_wet,
            wet_modes: model.wet.clone(),
            wet_modes_assessment: assessed.wet.clone(),
            states: cummins.states(),
            outputs,
            wave_elevation: forced.forcing.wave_elevation,
            series,
            statistics,
            fatigue,
            harmonics,
            decay,
            spectrum,
            memory: summary,
            timings,
            warnings,
            transient_residual,
        })
    }
}
