//! Wave-frequency grids that follow the physics (docs/theory.md §8.8).
//!
//! Where the ship file gives no `[analysis.frequencies]`, every solved
//! wave direction (a speed U and heading β) gets a grid of wave
//! frequencies ω₀ spanning
//!
//! - the **wave band**: every sea state's spectrum except a tail fraction
//!   [`DEFAULT_TAIL_FRACTION`] of its variance m₀ (half below, half above;
//!   [`WaveSpectrum::band`]), and the wave lengths λ = 2πg/ω₀² from
//!   [`LONGEST_WAVE`] L_pp down to [`SHORTEST_WAVE`] L_pp, so that the RAOs
//!   show their long- and short-wave limits;
//! - the **resonances**: every ω₀ at which the encounter frequency
//!   |ω_e(ω₀)| = |ω₀ − (ω₀²/g) U cos β| meets ω_r (1 ± [`RESONANCE_MARGIN`])
//!   or ω_r, for the wet flexible modes r that the file asks for
//!   (`analysis.resonant_modes`, default the 2- and 3-node), every root
//!   (a following sea can meet a resonance from two wave frequencies) down
//!   to waves of [`SHORTEST_RESONANT_WAVE`] L_pp — shorter roots only exist
//!   on the branch of waves whose phase speed is the ship's speed, at
//!   vanishing speed, and are reported instead of covered.
//!
//! The points are spaced geometrically, ω_{i+1}/ω_i = 1 +
//! [`RELATIVE_SPACING`] (≈ 5 points per JONSWAP peak width σ ω_p); the
//! resonance refinement of the response stage
//! ([`crate::response::refinement`]) then clusters points at each
//! resonance and bisects to its peak.
//!
//! Where the file does give a grid, [`resonance_gaps`] and
//! [`coverage_gaps`] name every resonance it cannot reach and every sea
//! state whose variance it misses by more than [`COVERAGE_WARNING`], with
//! the grid that would be needed.

use crate::seas::spectrum::WaveSpectrum;
use crate::ship::{Condition, SeaState};
use crate::water::Water;

/// Share of each sea state's wave variance that the default grid may leave
/// outside (half in each tail).
pub const DEFAULT_TAIL_FRACTION: f64 = 1e-3;
/// A grid of the file that leaves more than this share of a sea state's
/// wave variance outside is reported.
pub const COVERAGE_WARNING: f64 = 5e-3;
/// Relative half-width, in encounter frequency, of the window around each
/// resonance that the default grid covers.
pub const RESONANCE_MARGIN: f64 = 0.3;
/// Relative half-width of the window that a grid of the file must cover
/// around each resonance (the peak and its skirts; the half-power width of
/// a 1 % damped mode is ±1 %).
pub const RESONANCE_CHECK_MARGIN: f64 = 0.05;
/// Relative spacing of the default grid.
pub const RELATIVE_SPACING: f64 = 0.015;
/// Longest wave of the default grid, λ / L_pp.
pub const LONGEST_WAVE: f64 = 5.0;
/// Shortest wave of the default grid's wave band, λ / L_pp.
pub const SHORTEST_WAVE: f64 = 0.1;
/// Shortest wave at which a resonance is covered, λ / L_pp.
pub const SHORTEST_RESONANT_WAVE: f64 = 1.0 / 500.0;
/// Flexible modes whose resonances the default grid covers when the file
/// does not say (the 2- and 3-node).
pub const DEFAULT_RESONANT_MODES: usize = 2;

/// A wet flexible resonance to be covered.
#[derive(Debug, Clone, PartialEq)]
pub struct Resonance {
    /// Mode name (e.g. "2-node").
    pub name: String,
    /// Wet natural frequency ω_r, rad/s.
    pub omega: f64,
}

/// The wave band [ω_lo, ω_hi] of the default grid (see the module doc).
pub fn wave_band(sea_states: &[SeaState], length: f64, water: &Water) -> (f64, f64) {
    wave_band_with(spectral_band(sea_states), length, water)
}

/// The band of the spectra alone: the union of every sea state's band
/// holding all but [`DEFAULT_TAIL_FRACTION`] of its variance (None without
/// sea states). It does not depend on the water depth (the spectra are
/// given in ω₀), so a run with several depths computes it once.
///
/// A band depends on the spectrum's shape (ω_p and γ), not on H_s (S_ζ is
/// H_s² times a function of ω/ω_p and γ), so it is found once per distinct
/// shape, on H_s = 1 m, in parallel: a route's scatter tables repeat a few
/// T_p classes over many H_s classes.
pub fn spectral_band(sea_states: &[SeaState]) -> Option<(f64, f64)> {
    use rayon::prelude::*;
    let mut shapes: Vec<WaveSpectrum> = Vec::new();
    for sea in sea_states {
        let mut s = WaveSpectrum::new(sea);
        s.significant_height = 1.0;
        if !shapes
            .iter()
            .any(|t| t.peak_frequency == s.peak_frequency && t.gamma == s.gamma)
        {
            shapes.push(s);
        }
    }
    shapes
        .par_iter()
        .map(|s| s.band(DEFAULT_TAIL_FRACTION))
        .reduce_with(|x, y| (x.0.min(y.0), x.1.max(y.1)))
}

/// The wave band of the default grid from the spectra's band `spectral`
/// ([`spectral_band`]) and the wavelengths from [`LONGEST_WAVE`] to
/// [`SHORTEST_WAVE`] × `length` in `water`.
pub fn wave_band_with(spectral: Option<(f64, f64)>, length: f64, water: &Water) -> (f64, f64) {
    let lo = water.frequency_of_wavelength(LONGEST_WAVE * length);
    let hi = water.frequency_of_wavelength(SHORTEST_WAVE * length);
    match spectral {
        Some((a, b)) => (lo.min(a), hi.max(b)),
        None => (lo, hi),
    }
}

/// Every ω₀ at which |ω_e| = ω_r (1 + δ) for δ ∈ {−margin, 0, +margin},
/// sorted; roots above `omega_cap` are dropped.
fn resonance_roots(
    condition: &Condition,
    omega: f64,
    margin: f64,
    water: &Water,
    omega_cap: f64,
) -> (Vec<f64>, Vec<f64>) {
    let mut kept = Vec::new();
    let mut dropped = Vec::new();
    for d in [-margin, 0.0, margin] {
        for w in water.wave_frequencies_for_encounter(
            omega * (1.0 + d),
            condition.speed,
            condition.heading,
        ) {
            if w <= omega_cap {
                kept.push(w);
            } else {
                dropped.push(w);
            }
        }
    }
    kept.sort_by(f64::total_cmp);
    dropped.sort_by(f64::total_cmp);
    (kept, dropped)
}

/// `lo`, `lo (1 + s)`, … up to `hi` (both ends included, spacing adjusted
/// to fit exactly).
pub fn geometric_grid(lo: f64, hi: f64, relative_spacing: f64) -> Vec<f64> {
    let steps = ((hi / lo).ln() / relative_spacing.ln_1p()).ceil().max(1.0) as usize;
    let ratio = (hi / lo).powf(1.0 / steps as f64);
    (0..=steps)
        .map(|i| {
            if i == steps {
                hi
            } else {
                lo * ratio.powi(i as i32)
            }
        })
        .collect()
}

/// The default grid of one direction, and the resonances it could not
/// cover (name, ω₀ of the uncovered roots).
pub fn default_wave_grid(
    band: (f64, f64),
    condition: &Condition,
    resonances: &[Resonance],
    length: f64,
    water: &Water,
) -> (Vec<f64>, Vec<(String, Vec<f64>)>) {
    let cap = water.frequency_of_wavelength(SHORTEST_RESONANT_WAVE * length);
    let (mut lo, mut hi) = band;
    let mut uncovered = Vec::new();
    for r in resonances {
        let (kept, dropped) = resonance_roots(condition, r.omega, RESONANCE_MARGIN, water, cap);
        if let (Some(a), Some(b)) = (kept.first(), kept.last()) {
            lo = lo.min(*a);
            hi = hi.max(*b);
        }
        if !dropped.is_empty() {
            uncovered.push((r.name.clone(), dropped));
        }
    }
    (geometric_grid(lo, hi, RELATIVE_SPACING), uncovered)
}

/// A resonance that a grid of the file cannot resolve.
#[derive(Debug, Clone, PartialEq)]
pub struct ResonanceGap {
    /// Mode name.
    pub mode: String,
    /// Wet natural frequency, rad/s.
    pub omega: f64,
    /// Every ω₀ that meets ω_e = ω_r (rad/s).
    pub meets_at: Vec<f64>,
    /// The grid that would resolve it: (ω₀ min, ω₀ max), rad/s.
    pub needed: (f64, f64),
}

/// The resonances of `resonances` whose window ω_r (1 ±
/// [`RESONANCE_CHECK_MARGIN`]) is not inside the grid [lo, hi] in
/// condition `condition` (roots beyond waves of [`SHORTEST_RESONANT_WAVE`]
/// L_pp are not asked for).
pub fn resonance_gaps(
    grid: (f64, f64),
    condition: &Condition,
    resonances: &[Resonance],
    length: f64,
    water: &Water,
) -> Vec<ResonanceGap> {
    let cap = water.frequency_of_wavelength(SHORTEST_RESONANT_WAVE * length);
    let mut gaps = Vec::new();
    for r in resonances {
        let (window, _) = resonance_roots(condition, r.omega, RESONANCE_CHECK_MARGIN, water, cap);
        if window.iter().all(|w| *w >= grid.0 && *w <= grid.1) {
            continue;
        }
        let meets_at: Vec<f64> = water
            .wave_frequencies_for_encounter(r.omega, condition.speed, condition.heading)
            .into_iter()
            .filter(|w| *w <= cap)
            .collect();
        let (wide, _) = resonance_roots(condition, r.omega, RESONANCE_MARGIN, water, cap);
        let needed = wide.iter().fold(grid, |(a, b), w| (a.min(*w), b.max(*w)));
        gaps.push(ResonanceGap {
            mode: r.name.clone(),
            omega: r.omega,
            meets_at,
            needed,
        });
    }
    gaps
}

/// A sea state whose variance a grid of the file misses.
#[derive(Debug, Clone, PartialEq)]
pub struct CoverageGap {
    /// Sea-state name.
    pub sea_state: String,
    /// Share of m₀ outside the grid.
    pub outside: f64,
    /// The band holding all but [`DEFAULT_TAIL_FRACTION`] of it, rad/s.
    pub needed: (f64, f64),
}

/// Share of the wave variance of `sea` outside [lo, hi].
pub fn variance_outside(sea: &SeaState, grid: (f64, f64)) -> f64 {
    let s = WaveSpectrum::new(sea);
    (1.0 - s.variance_between(grid.0, grid.1) / s.variance()).max(0.0)
}

/// The sea states of which the grid [lo, hi] leaves more than
/// [`COVERAGE_WARNING`] of the variance outside.
pub fn coverage_gaps(sea_states: &[SeaState], grid: (f64, f64)) -> Vec<CoverageGap> {
    sea_states
        .iter()
        .filter_map(|sea| {
            let outside = variance_outside(sea, grid);
            (outside > COVERAGE_WARNING).then(|| CoverageGap {
                sea_state: sea.name.clone(),
                outside,
                needed: WaveSpectrum::new(sea).band(DEFAULT_TAIL_FRACTION),
            })
        })
        .collect()
}
