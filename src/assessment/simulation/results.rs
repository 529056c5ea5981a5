//! The results of a simulation besides the series: statistics, harmonics,
//! fatigue, decay, spectra, timings (docs/theory.md §10.7).

use crate::time_domain::analysis::{DecayMode, SeriesStatistics};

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
    /// Irregular sea: one standard deviation, relative, of the RMS of a
    /// record of this length of a Gaussian sea with the frequency-domain
    /// spectrum (docs/theory.md §10.7): the scatter to expect of
    /// `simulated.rms` about `spectral_rms`.
    pub rms_scatter: Option<f64>,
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
