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

use super::depths;
use super::MAX_SECTION_FREQUENCY_PARAMETER;
use crate::beam::DryModes;
use crate::error::{Error, FieldError, TimeDomainError};
use crate::response::model::ResponseModel;
use crate::response::system::ModalStructure;
use crate::response::wet::WetMode;
use crate::seas::fatigue::{dirlik_damage_rate, narrow_band_damage_rate};
use crate::seas::rainflow::{miner_damage, rainflow};
use crate::seas::spectrum::{spreading, WaveSpectrum};
use crate::seas::statistics::{DirectionalSpectrum, ResponseSpectrum};
use crate::sections::hull::HullSections;
use crate::sections::solver::SectionSolver;
use crate::ship::{Condition, Ship};
use crate::strip::three_d::Form;
use crate::time_domain::analysis::{
    band_spectrum, band_spectrum_of_pseudo, decay_modes, harmonic_amplitude, series_statistics,
    DecayMode, SeriesStatistics,
};
use crate::time_domain::cummins::CumminsModel;
use crate::time_domain::fit::{fit_column, ColumnFit, FitOptions};
use crate::time_domain::forcing::{self, fast_length, Forcing, SplitMix64, WaveComponent};
use crate::time_domain::integrate::FirstOrderHold;
use crate::time_domain::memory::{OgilvieResidual, RadiationMemory, Retardation};
use crate::time_domain::outputs::Outputs;
use crate::water::Water;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use rayon::prelude::*;
use std::time::Instant;

/// Section frequencies of the memory grid.
pub const MEMORY_FREQUENCIES: usize = 96;
/// Samples per period of the highest wet mode (the largest time step).
pub const SAMPLES_PER_PERIOD: f64 = 16.0;
/// Wave frequencies per direction at which the excitation and the
/// frequency-domain response are solved for an irregular sea.
pub const WAVE_GRID: usize = 800;
/// Periods over which a regular wave's steady amplitude is fitted.
pub const HARMONIC_PERIODS: usize = 10;
/// Whole-record band width of the spectrum comparison, in Fourier lines.
pub const SPECTRUM_LINES_PER_BAND: f64 = 40.0;

/// What drives the simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Excitation {
    /// The file's sea state of this index (0-based), with its spectrum and spreading.
    SeaState(usize),
    /// A regular wave of wave frequency ω₀ (rad/s) and amplitude (m).
    Regular {
        /// ω₀, rad/s.
        omega_wave: f64,
        /// ζ_a, m.
        amplitude: f64,
    },
    /// A half-sine vertical force pulse at x (m from the AP), impulse (N s), duration (s).
    Impulse {
        /// x, m from the AP.
        x: f64,
        /// ∫F dt, N s (positive upward).
        impulse: f64,
        /// Pulse length, s.
        duration: f64,
    },
}

/// A simulation request.
#[derive(Debug, Clone, PartialEq)]
pub struct Request {
    /// The condition's index in the file (0-based).
    pub condition: usize,
    /// The forcing.
    pub excitation: Excitation,
    /// Record length, s (default: the sea state's duration; 600 s for a
    /// regular wave; 120 s for an impulse).
    pub duration: Option<f64>,
    /// Seed of the random phases.
    pub seed: u64,
    /// Rational-fit settings.
    pub fit: FitOptions,
}

/// The radiation memory, its fits and their checks.
#[derive(Debug, Clone)]
pub struct MemorySummary {
    /// The sampled memory.
    pub memory: RadiationMemory,
    /// 𝒦(t) of every pair.
    pub retardation: Retardation,
    /// Ogilvie's residual per pair.
    pub ogilvie: OgilvieResidual,
    /// max |𝒦̂_kl| over the fitted samples.
    pub kernel_scale: DMatrix<f64>,
    /// The fit of each column.
    pub fits: Vec<ColumnFit>,
    /// The highest fitted frequency, rad/s.
    pub fit_top: f64,
    /// Fit error per pair: max |𝒦̂_fit − 𝒦̂| over the pair's max |𝒦̂|.
    pub fit_error: DMatrix<f64>,
    /// The same over the largest max |𝒦̂| of the pair's row and column
    /// diagonal, √(max|𝒦̂_kk| max|𝒦̂_ll|): the error's weight in the system.
    pub fit_error_of_diagonal: DMatrix<f64>,
    /// Impulse response of the fit against 𝒦(t) from `impulse_from` on:
    /// max difference over max |𝒦_kl|.
    pub impulse_error: DMatrix<f64>,
    /// Start of that comparison, s: half a period of 1.5 × the highest wet
    /// frequency (before it, the fit's stand-in for the tail beyond the
    /// fitted band, a spike no retained mode feels).
    pub impulse_from: f64,
    /// min over the fitted samples of the smallest eigenvalue of the
    /// Hermitian part of 𝒦̂_fit, over max |𝒦̂|: ≥ 0 for a passive memory.
    pub passivity: f64,
    /// The largest real part of the eigenvalues of the Cummins system, 1/s.
    pub largest_real_part: f64,
    /// max over the solved frequencies of ‖Z_td − Z‖/‖Z‖ (Frobenius).
    pub impedance_error: f64,
}

/// Statistics of one output with its frequency-domain counterpart.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct OutputResult {
    /// Column name.
    pub name: String,
    /// Unit.
    pub unit: String,
    /// Of the simulated record.
    pub simulated: SeriesStatistics,
    /// Irregular sea: √ of the spectral m₀ of the frequency-domain
    /// solution (same model, mode-displacement loads).
    pub spectral_rms: Option<f64>,
    /// Irregular sea: the RMS the simulated components have in the
    /// frequency domain, √(Σ|H_j|² a_j²/2).
    pub process_rms: Option<f64>,
    /// Irregular sea: T_z = 2π √(m₀/m₂) of the frequency domain, s.
    pub spectral_zero_crossing_period: Option<f64>,
    /// Irregular sea: the spectral RMS with the assessment's form of the
    /// 3-D correction (J on A(ω), `springing run`).
    pub assessment_spectral_rms: Option<f64>,
}

/// A regular wave's steady response against the frequency-domain RAO.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct HarmonicResult {
    /// Column name.
    pub name: String,
    /// Simulated amplitude (last periods).
    pub simulated_amplitude: f64,
    /// Simulated phase, rad (relative to the wave crest at midship).
    pub simulated_phase: f64,
    /// ζ_a |H|.
    pub frequency_domain_amplitude: f64,
    /// arg H, rad.
    pub frequency_domain_phase: f64,
    /// ζ_a |H_ss| of the state-space model itself (fitted memory), the
    /// steady state the integration should reach exactly.
    pub state_space_amplitude: f64,
    /// Its phase, rad.
    pub state_space_phase: f64,
    /// ζ_a |H| with the assessment's form of the 3-D correction.
    pub assessment_amplitude: f64,
    /// Its phase, rad.
    pub assessment_phase: f64,
}

/// Fatigue at one location: rainflow on the simulated stress against the
/// spectral estimates of the same record length.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FatigueResult {
    /// Location.
    pub name: String,
    /// Cut used, m from the AP.
    pub x: f64,
    /// Rainflow-counted Miner damage of the record.
    pub rainflow_damage: f64,
    /// Irregular sea: Dirlik's damage for the record's duration.
    pub dirlik_damage: Option<f64>,
    /// Irregular sea: narrow-band damage for the record's duration.
    pub narrow_band_damage: Option<f64>,
    /// Number of rainflow cycles (half cycles count ½).
    pub cycles: f64,
}

/// The free decay of the 2-node coordinate after a pulse.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct DecayResult {
    /// The output analysed (`q_2`).
    pub output: String,
    /// The damped oscillation nearest the wet 2-node frequency.
    pub mode: DecayMode,
    /// The zero-speed wet 2-node frequency of the frequency domain, rad/s.
    pub wet_omega: f64,
    /// ζ = vᵀ(B_s + B(ω))v / (2ω vᵀ(a + A(ω))v) at the wet frequency with the
    /// wet shape v: structural plus hydrodynamic damping.
    pub expected_damping_ratio: f64,
    /// The record analysed starts here, s.
    pub from: f64,
}

/// A band-averaged spectrum of the simulated midship moment and the
/// frequency-domain one.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SpectrumComparison {
    /// Band centres |ω_e|, rad/s.
    pub omega: Vec<f64>,
    /// Simulated, (N m)² s/rad.
    pub simulated: Vec<f64>,
    /// Frequency domain, (N m)² s/rad.
    pub frequency_domain: Vec<f64>,
    /// Band width, rad/s.
    pub width: f64,
}

/// Wall-clock seconds per stage.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct SimulationTimings {
    /// Dry modes, sections, strip model, wet modes.
    pub model: f64,
    /// Memory, retardation, Ogilvie residual.
    pub memory: f64,
    /// Rational fits, Cummins model, eigenvalues, discretisation.
    pub state_space: f64,
    /// Excitation and the frequency-domain reference.
    pub forcing: f64,
    /// Time stepping.
    pub integration: f64,
    /// Statistics, rainflow, spectra.
    pub analysis: f64,
    /// Everything.
    pub total: f64,
}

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

fn usage(field: &str, value: impl std::fmt::Display, expected: &str) -> Error {
    Error::Usage(FieldError::new(field, value, expected))
}

/// The request checked against `ship` (what [`Simulation::run`] refuses
/// first, so that a command line can refuse before it writes anything).
pub fn check(ship: &Ship, request: &Request) -> Result<(), Error> {
    if request.condition >= ship.conditions.len() {
        return Err(usage(
            "--condition",
            request.condition,
            &format!(
                "a condition number of the file, 0 … {} ({} conditions)",
                ship.conditions.len().saturating_sub(1),
                ship.conditions.len()
            ),
        ));
    }
    if let Some(d) = request.duration {
        if !(d.is_finite() && d > 0.0 && d <= 48.0 * 3600.0) {
            return Err(usage(
                "--duration",
                d,
                "a record length in seconds, > 0 and at most 48 h",
            ));
        }
    }
    match request.excitation {
        Excitation::SeaState(s) if s >= ship.sea_states.len() => Err(usage(
            "--sea-state",
            s,
            &format!(
                "a sea-state number of the file, 0 … {} ({} sea states)",
                ship.sea_states.len().saturating_sub(1),
                ship.sea_states.len()
            ),
        )),
        Excitation::Regular {
            omega_wave,
            amplitude,
        } => {
            if !(omega_wave.is_finite() && omega_wave > 0.0 && omega_wave < 20.0) {
                Err(usage(
                    "--regular",
                    omega_wave,
                    "a wave frequency ω₀ in rad/s, 0 < ω₀ < 20",
                ))
            } else if !(amplitude.is_finite() && amplitude > 0.0 && amplitude < 30.0) {
                Err(usage(
                    "--amplitude",
                    amplitude,
                    "a wave amplitude in metres, 0 < ζ_a < 30",
                ))
            } else {
                Ok(())
            }
        }
        Excitation::Impulse {
            x,
            impulse,
            duration,
        } => {
            let nodes = (ship.structure.start(), ship.structure.end());
            if !(x.is_finite() && x >= nodes.0 && x <= nodes.1) {
                Err(usage(
                    "--impulse X",
                    x,
                    &format!(
                        "a position on the girder, {:.2} … {:.2} m from the AP",
                        nodes.0, nodes.1
                    ),
                ))
            } else if !(impulse.is_finite() && impulse != 0.0) {
                Err(usage("--impulse N_S", impulse, "a non-zero impulse in N s"))
            } else if !(duration.is_finite() && duration > 0.0 && duration <= 60.0) {
                Err(usage(
                    "--impulse DURATION",
                    duration,
                    "a pulse length in seconds, 0 < τ ≤ 60",
                ))
            } else {
                Ok(())
            }
        }
        _ => Ok(()),
    }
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
        let eigen = f.complex_eigenvalues();
        let worst = eigen
            .iter()
            .copied()
            .max_by(|a, b| a.re.total_cmp(&b.re))
            .unwrap_or_default();
        let mut summary = summary;
        summary.largest_real_part = worst.re;
        summary.impedance_error = impedance_error(&cummins, &model, &summary.memory);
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
        if summary.passivity < -1e-3 {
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
        })
    }
}

/// The fits reach this multiple of max(2 ω_c, 1.5 × the highest wet frequency).
const FIT_EXTENT: f64 = 4.0;

/// Part of the wave variance whose loss (components at ω_e = 0 or above the
/// Nyquist frequency) is reported as a warning.
const DROPPED_VARIANCE_WARNING: f64 = 1e-4;

/// Largest fit error of any pair, relative to √(max|𝒦̂_kk| max|𝒦̂_ll|),
/// accepted without a warning.
pub const ACCEPTED_FIT_ERROR: f64 = 2e-2;

/// Smallest sample weight of the memory fits, relative to the largest.
const WEIGHT_FLOOR: f64 = 0.05;

/// The rational fits of every memory column on the samples up to
/// max(2 ω_c, 1.5 × the highest wet frequency), with their checks.
fn fit_memory(
    memory: RadiationMemory,
    retardation: Retardation,
    ogilvie: OgilvieResidual,
    highest_wet: f64,
    (structure, restoring): (&ModalStructure, &DMatrix<f64>),
    options: &FitOptions,
) -> Result<MemorySummary, Error> {
    let n = memory.modes();
    let top_solved = memory.omega[memory.solved - 1];
    let fit_top = FIT_EXTENT * (2.0 * top_solved).max(1.5 * highest_wet);
    let used: Vec<usize> = (0..memory.omega.len())
        .filter(|&j| memory.omega[j] <= fit_top)
        .collect();
    let omega: Vec<f64> = used.iter().map(|&j| memory.omega[j]).collect();
    let kernels: Vec<Vec<Vec<Complex64>>> = (0..n)
        .map(|l| {
            (0..n)
                .map(|k| {
                    let all = memory.kernel_of_pair(k, l);
                    used.iter().map(|&j| all[j]).collect()
                })
                .collect()
        })
        .collect();
    let fits: Vec<ColumnFit> = kernels
        .par_iter()
        .enumerate()
        .map(|(l, values)| {
            // Response-relative accuracy (§10.3): weights ω_j / |Z_ll(ω_j)|,
            // the size of the memory force iω 𝒦̂ against the impedance of
            // the column's own mode, normalised to 1 at most and floored
            // at WEIGHT_FLOOR.
            let sensitivity: Vec<f64> = used
                .iter()
                .map(|&j| {
                    let w = memory.omega[j];
                    let z = Complex64::new(
                        -w * w * (structure.generalized_mass[l] + memory.added_mass[j][(l, l)])
                            + structure.stiffness[l]
                            + restoring[(l, l)],
                        w * (structure.structural_damping[l] + memory.damping[j][(l, l)]),
                    );
                    w / z.norm().max(f64::MIN_POSITIVE)
                })
                .collect();
            let top = sensitivity.iter().copied().fold(0.0, f64::max);
            let options = FitOptions {
                weights: Some(
                    sensitivity
                        .iter()
                        .map(|v| (v / top).max(WEIGHT_FLOOR))
                        .collect(),
                ),
                ..options.clone()
            };
            fit_column(&omega, values, &options).map_err(|e| TimeDomainError::Fit {
                column: l,
                message: e.to_string(),
            })
        })
        .collect::<Result<_, _>>()?;
    let scale = DMatrix::from_fn(n, n, |k, l| {
        kernels[l][k].iter().map(|v| v.norm()).fold(0.0, f64::max)
    });
    let fit_error = DMatrix::from_fn(n, n, |k, l| {
        let worst = omega
            .iter()
            .zip(&kernels[l][k])
            .map(|(w, v)| (fits[l].fit.evaluate(k, Complex64::new(0.0, *w)) - v).norm())
            .fold(0.0, f64::max);
        worst / scale[(k, l)].max(f64::MIN_POSITIVE)
    });
    let fit_error_of_diagonal = DMatrix::from_fn(n, n, |k, l| {
        let worst = fit_error[(k, l)] * scale[(k, l)];
        worst
            / (scale[(k, k)] * scale[(l, l)])
                .sqrt()
                .max(f64::MIN_POSITIVE)
    });
    // The fits follow 𝒦̂ up to the fitted band only: content above it
    // (a fast pole standing for the tail beyond) makes a spike of width
    // ≈ 1/ω_top at t = 0 that no retained mode feels; K(t) is compared
    // from half a period of 1.5 × the highest wet frequency on.
    let impulse_start = std::f64::consts::PI / (1.5 * highest_wet);
    let impulse_error = DMatrix::from_fn(n, n, |k, l| {
        let exact: Vec<f64> = retardation.kernel.iter().map(|m| m[(k, l)]).collect();
        let peak = exact.iter().map(|v| v.abs()).fold(0.0, f64::max);
        let worst = retardation
            .time
            .iter()
            .zip(&exact)
            .filter(|(t, _)| **t >= impulse_start)
            .map(|(t, v)| (fits[l].fit.impulse_response(k, *t) - v).abs())
            .fold(0.0, f64::max);
        worst / peak.max(f64::MIN_POSITIVE)
    });
    let largest = scale.iter().copied().fold(0.0, f64::max);
    let passivity = omega
        .iter()
        .map(|&w| {
            let s = Complex64::new(0.0, w);
            let k = DMatrix::from_fn(n, n, |a, b| fits[b].fit.evaluate(a, s));
            let hermitian = (&k + k.adjoint()) * Complex64::new(0.5, 0.0);
            // Real symmetric embedding [[Re, −Im], [Im, Re]] of the Hermitian part.
            let r = DMatrix::from_fn(2 * n, 2 * n, |i, j| {
                let (ii, jj) = (i % n, j % n);
                let v = hermitian[(ii, jj)];
                match (i < n, j < n) {
                    (true, true) | (false, false) => v.re,
                    (true, false) => -v.im,
                    (false, true) => v.im,
                }
            });
            r.symmetric_eigenvalues()
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min)
        })
        .fold(f64::INFINITY, f64::min)
        / largest.max(f64::MIN_POSITIVE);
    Ok(MemorySummary {
        memory,
        retardation,
        ogilvie,
        kernel_scale: scale,
        fits,
        fit_top,
        fit_error,
        fit_error_of_diagonal,
        impulse_error,
        impulse_from: impulse_start,
        passivity,
        largest_real_part: 0.0,
        impedance_error: 0.0,
    })
}

/// max over the solved frequencies of ‖Z_td(ω) − Z(ω)‖/‖Z(ω)‖.
fn impedance_error(cummins: &CumminsModel, model: &ResponseModel, memory: &RadiationMemory) -> f64 {
    (0..memory.solved)
        .into_par_iter()
        .map(|j| {
            let w = memory.omega[j];
            let n = memory.modes();
            let s = &model.structure;
            let z = DMatrix::from_fn(n, n, |k, l| {
                let (m, d, st) = if k == l {
                    (
                        s.generalized_mass[k],
                        s.structural_damping[k],
                        s.stiffness[k],
                    )
                } else {
                    (0.0, 0.0, 0.0)
                };
                Complex64::new(
                    -w * w * (m + memory.added_mass[j][(k, l)])
                        + st
                        + model.strip.restoring[(k, l)],
                    w * (memory.damping[j][(k, l)] + d),
                )
            });
            (cummins.impedance(w) - &z).norm() / z.norm()
        })
        .reduce(|| 0.0, f64::max)
}

/// The frequency-domain reference of one output over an irregular sea.
#[derive(Debug, Clone)]
struct ReferenceOutput {
    spectrum: ResponseSpectrum,
    moments: [f64; 4],
    spectral_rms: f64,
    process_rms: f64,
    zero_crossing_period: f64,
    assessment_rms: f64,
}

/// The frequency-domain solution of an irregular sea on its wave grids.
#[derive(Debug, Clone)]
struct Reference {
    outputs: Vec<ReferenceOutput>,
    top_encounter: f64,
}

/// The forcing of a request and what the analysis needs of it.
/// The frequency-domain references of a regular wave.
struct RegularReference {
    /// ω_e, rad/s.
    omega_encounter: f64,
    /// ζ_a, m.
    amplitude: f64,
    /// E_k(ω₀) per unit amplitude.
    excitation: Vec<Complex64>,
    /// Every output's transfer function (the simulated model's form).
    transfer: Vec<Complex64>,
    /// The same with the assessment's form of the 3-D correction.
    assessment: Vec<Complex64>,
}

struct Forced {
    forcing: Forcing,
    /// Samples simulated before t = 0 (taken from the end of a periodic record).
    start_up_steps: usize,
    components: usize,
    reference: Option<Reference>,
    /// Regular wave: its frequency-domain references.
    harmonic: Option<RegularReference>,
    warnings: Vec<String>,
}

impl Forced {
    fn new(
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
                let e: Vec<Complex64> = c
                    .froude_krylov
                    .iter()
                    .zip(&c.diffraction)
                    .map(|(a, b)| a + b)
                    .collect();
                let solve = |m: &ResponseModel| {
                    let c = m.strip.frequency(condition, omega_wave);
                    let xi = m
                        .structure
                        .solve(&c, &m.strip.restoring)
                        .unwrap_or_else(|| vec![Complex64::new(f64::NAN, 0.0); e.len()]);
                    outputs
                        .outputs
                        .iter()
                        .map(|o| o.transfer(c.omega_encounter, &xi))
                        .collect::<Vec<_>>()
                };
                let we = c.omega_encounter;
                let transfer = solve(model);
                let assessment = solve(assessed);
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
                let duration = request.duration.unwrap_or(120.0);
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
    fn inputs(&self) -> Vec<f64> {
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
) -> Vec<(f64, Vec<Complex64>, Vec<Complex64>, Vec<Complex64>)> {
    grid.par_iter()
        .map(|&w| {
            let a = assessed.strip.frequency(condition, w);
            let xa = assessed
                .structure
                .solve(&a, &assessed.strip.restoring)
                .unwrap_or_else(|| vec![Complex64::new(0.0, 0.0); a.froude_krylov.len()]);
            let c = model.strip.frequency(condition, w);
            let e: Vec<Complex64> = c
                .froude_krylov
                .iter()
                .zip(&c.diffraction)
                .map(|(a, b)| a + b)
                .collect();
            let xi = model
                .structure
                .solve(&c, &model.strip.restoring)
                .unwrap_or_else(|| vec![Complex64::new(0.0, 0.0); e.len()]);
            (c.omega_encounter, e, xi, xa)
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
    let (lo, hi) = wave.band(super::grid::DEFAULT_TAIL_FRACTION * 1e-2);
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
        let solution = direction_solution(model, assessed, &d, &grid);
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
                ReferenceOutput {
                    spectrum,
                    moments,
                    spectral_rms: stats.rms,
                    process_rms: process.sqrt(),
                    zero_crossing_period: stats.zero_crossing_period,
                    assessment_rms: assessment.max(0.0).sqrt(),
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

/// The decay of the 2-node coordinate after a pulse of length `tau`.
fn decay_of_two_node(
    series: &[Vec<f64>],
    outputs: &Outputs,
    modes: &DryModes,
    model: &ResponseModel,
    step: f64,
    tau: f64,
    speed: f64,
) -> Option<DecayResult> {
    let r = modes.two_node()?;
    let name = format!("q_{r}");
    let i = outputs.outputs.iter().position(|o| o.name == name)?;
    let wet = model.wet.iter().find(|w| w.index == r)?;
    // From two pulse lengths on, about 40 samples per wet period, at most 1500 samples.
    let from = (2.0 * tau / step).ceil() as usize;
    let per_period = 2.0 * std::f64::consts::PI / wet.omega / step;
    let stride = ((per_period / 40.0).floor() as usize).max(1);
    let record: Vec<f64> = series[i][from..]
        .iter()
        .step_by(stride)
        .take(1500)
        .copied()
        .collect();
    let found = decay_modes(&record, step * stride as f64, 40);
    let mode = found.iter().copied().min_by(|a, b| {
        (a.omega - wet.omega)
            .abs()
            .total_cmp(&(b.omega - wet.omega).abs())
    })?;
    let rad = model.strip.radiation(wet.omega, speed);
    let s = &model.structure;
    let v = &wet.coordinates;
    let n = v.len();
    let (mut mass, mut damping) = (0.0, 0.0);
    for k in 0..n {
        for l in 0..n {
            let (m, d) = if k == l {
                (s.generalized_mass[k], s.structural_damping[k])
            } else {
                (0.0, 0.0)
            };
            mass += v[k] * v[l] * (m + rad.added_mass[(k, l)]);
            damping += v[k] * v[l] * (d + rad.damping[(k, l)]);
        }
    }
    Some(DecayResult {
        output: name,
        mode,
        wet_omega: wet.omega,
        expected_damping_ratio: damping / (2.0 * wet.omega * mass),
        from: from as f64 * step,
    })
}

/// The memory fits' settings of the `simulate` command: the orders stop
/// at the first whose every function is within 1.5 % of its largest value
/// (docs/theory.md §10.3 asks 2 %), at most order 24. The fits are weighted
/// by the response (§10.3), so the responses are far closer than that: the
/// regular-wave tests find 0.1 % and 0.1°.
pub fn memory_fit_options() -> FitOptions {
    FitOptions {
        tolerance: 1.5e-2,
        ..FitOptions::default()
    }
}
