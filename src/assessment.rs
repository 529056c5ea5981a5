//! The whole pipeline for one ship file (the job of `springing run`):
//! ship model → dry modes → sections → strip model → coupled response for
//! every condition (and spreading direction) → sea-state statistics and
//! fatigue. Pure data in, data out; the report stage renders it.
//!
//! Choices made here (all reported in the outputs):
//!
//! - **Section frequencies.** The sections are solved once, on
//!   `analysis.section_frequencies` encounter frequencies spanning every
//!   |ω_e| of every condition and the dry 2-node frequency (×1.05), spaced
//!   quadratically ([`section_grid`]: dense where the coefficients change
//!   fastest, sparse at high frequency where the meshes are expensive and
//!   a(ω) → a(∞)), capped at ω²B/(2g) = [`MAX_SECTION_FREQUENCY_PARAMETER`]
//!   (beyond it the nearest computed value is used: a(ω) is within a few %
//!   of a(∞) there, b and the wave forces are negligible; a departure from
//!   a full solve, stated in the summary).
//! - **Springing band.** The springing share of a variance is the part at
//!   |ω_e| ≥ [`SPRINGING_BAND_START`] × the 2-node wet frequency (the
//!   resonant response of the flexible modes and everything above).
//! - **Bending moment route.** Force summation is the default (it converges
//!   with far fewer modes, see the tests); mode displacement is reported
//!   alongside.

use crate::beam::DryModes;
use crate::error::Error;
use crate::response::condition::{ConditionResponse, ResponseModel};
use crate::response::wet::WetMode;
use crate::seas::fatigue::{dirlik_damage_rate, narrow_band_damage_rate};
use crate::seas::spectrum::{spreading, WaveSpectrum};
use crate::seas::statistics::{trapezoid, DirectionalSpectrum, ResponseSpectrum, Statistics};
use crate::sections::coefficients::SectionSolver;
use crate::sections::hull::HullSections;
use crate::ship::{Condition, FrequencyGrid, Ship};
use crate::strip::coefficients::{encounter_frequency, min_encounter_frequency};
use num_complex::Complex64;
use rayon::prelude::*;
use std::time::Instant;

/// Largest ω²B_max/(2g) at which sections are solved.
pub const MAX_SECTION_FREQUENCY_PARAMETER: f64 = 40.0;
/// Start of the springing band relative to the 2-node wet frequency.
pub const SPRINGING_BAND_START: f64 = 0.75;
/// Default wave-frequency grid when the file has none, rad/s.
pub const DEFAULT_WAVE_GRID: (f64, f64, usize) = (0.1, 3.0, 200);

/// `count` encounter frequencies from `lo` to `hi`, ω_i = lo + (hi − lo)
/// (i/(count−1))². On the 1000-footer the midship RMS bending moments
/// differ from a 120-point uniform grid by 8e-5 with 32 points (the default)
/// and the wet 2-node frequency by 1.5e-6; a uniform grid needs ≈ 40 points
/// for the same accuracy and twice the high-frequency solves.
pub fn section_grid(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    (0..count)
        .map(|i| {
            let t = i as f64 / (count - 1) as f64;
            lo + (hi - lo) * t * t
        })
        .collect()
}

/// Which part of the pipeline is running (for progress reports).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// Section solves (done, total).
    Sections,
    /// Condition/direction responses (done, total).
    Responses,
}

/// Wall-clock time of each stage, s.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct Timings {
    /// Dry modes.
    pub dry_modes: f64,
    /// Section hydrodynamics.
    pub sections: f64,
    /// Strip model and wet modes.
    pub strip_and_wet_modes: f64,
    /// Coupled responses of all conditions.
    pub responses: f64,
    /// Sea states and fatigue.
    pub statistics: f64,
}

/// Fatigue at one location in one sea state.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LocationFatigue {
    /// Location name.
    pub name: String,
    /// x, m from the AP (the cut used).
    pub x: f64,
    /// RMS stress, MPa.
    pub stress_rms: f64,
    /// Narrow-band damage per hour.
    pub narrow_band: f64,
    /// Dirlik damage per hour.
    pub dirlik: f64,
    /// Dirlik damage per hour without the springing band.
    pub dirlik_without_springing: f64,
    /// 1 − (damage without springing band)/(damage) by Dirlik.
    pub springing_share: f64,
}

/// One sea state in one condition.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SeaStateResult {
    /// Sea-state name.
    pub name: String,
    /// Midship bending moment statistics (force summation), N m.
    pub bending_moment_midship: Statistics,
    /// Fraction of the midship bending-moment variance in the springing band.
    pub springing_variance_fraction: f64,
    /// RMS bending moment at every cut, N m.
    pub bending_moment_rms_along_hull: Vec<f64>,
    /// The midship bending-moment response (pseudo-)spectrum over ω₀, one
    /// component per wave direction (weights included), (N m)² s/rad.
    pub bending_moment_midship_spectrum: ResponseSpectrum,
    /// Heave (ξ₀) statistics, m.
    pub heave: Statistics,
    /// Vertical acceleration at the bow, m/s².
    pub bow_acceleration: Statistics,
    /// Fraction of the wave variance m₀ inside the wave-frequency grid.
    pub wave_coverage: f64,
    /// Fatigue at every location of `[fatigue]`.
    pub fatigue: Vec<LocationFatigue>,
}

/// One condition: its response and its sea states.
#[derive(Debug, Clone, PartialEq)]
pub struct ConditionResult {
    /// The response in the mean wave direction.
    pub response: ConditionResponse,
    /// Per sea state.
    pub sea_states: Vec<SeaStateResult>,
}

/// The complete assessment of one ship.
pub struct Assessment {
    /// The ship.
    pub ship: Ship,
    /// Dry modes.
    pub modes: DryModes,
    /// Section solutions.
    pub sections: HullSections,
    /// Wet modes (zero speed), every mode.
    pub wet: Vec<WetMode>,
    /// J_n per mode (1 if off).
    pub added_mass_factors: Vec<f64>,
    /// Cut positions of the bending moment and shear, m from the AP.
    pub cuts: Vec<f64>,
    /// Index of the midship cut.
    pub midship_cut: usize,
    /// Largest section frequency solved (rad/s) and whether it was capped.
    pub section_frequency_limit: (f64, bool),
    /// Per condition.
    pub conditions: Vec<ConditionResult>,
    /// Stage timings.
    pub timings: Timings,
    /// Warnings for stderr and the summary.
    pub warnings: Vec<String>,
}

/// Heave, bow acceleration and the bending moment at every cut of one
/// direction's response, per frequency.
type Transfer = (Vec<Complex64>, Vec<Complex64>, Vec<Vec<Complex64>>);

/// m₀ of `wave` between `lo` and `hi` (trapezoidal rule, 4000 intervals).
fn wave_variance(wave: &WaveSpectrum, lo: f64, hi: f64) -> f64 {
    let n = 4000;
    let omega: Vec<f64> = (0..=n)
        .map(|i| lo + (hi - lo) * i as f64 / n as f64)
        .collect();
    let density: Vec<f64> = omega.iter().map(|&w| wave.density(w)).collect();
    trapezoid(&omega, &density)
}

/// Transfer functions needed from one direction's response.
fn transfer(response: &ConditionResponse, modes: &DryModes, cuts: &[usize]) -> Transfer {
    let bow = modes.x()[modes.x().len() - 1];
    let heave = response.coordinate(0);
    let accel = response.acceleration_at(modes, bow);
    let moments = cuts
        .iter()
        .map(|&c| response.bending_moment(c, true))
        .collect();
    (heave, accel, moments)
}

fn spectrum_of(
    parts: &[(&ConditionResponse, f64, Vec<Complex64>)],
    wave: &WaveSpectrum,
) -> ResponseSpectrum {
    ResponseSpectrum {
        directions: parts
            .iter()
            .map(|(r, weight, h)| DirectionalSpectrum {
                omega_wave: r.omega_wave(),
                encounter: r.omega_encounter().iter().map(|w| w.abs()).collect(),
                density: r
                    .frequencies
                    .iter()
                    .zip(h)
                    .map(|(f, h)| weight * h.norm_sqr() * wave.density(f.omega_wave))
                    .collect(),
            })
            .collect(),
    }
}

impl Assessment {
    /// Runs the pipeline with the default section numerics.
    /// `progress(stage, done, total)` is called from worker threads.
    pub fn new(
        ship: &Ship,
        progress: &(dyn Fn(Stage, usize, usize) + Sync),
    ) -> Result<Assessment, Error> {
        Self::with_section_solver(ship, &SectionSolver::default(), progress)
    }

    /// [`Assessment::new`] with the section numerics `solver` (e.g. a
    /// finer mesh for a convergence study, tests/response/convergence.rs).
    pub fn with_section_solver(
        ship: &Ship,
        solver: &SectionSolver,
        progress: &(dyn Fn(Stage, usize, usize) + Sync),
    ) -> Result<Assessment, Error> {
        let hull = ship.hull_or_error()?;
        let mut timings = Timings::default();
        let mut warnings = Vec::new();
        if let Some(e) = ship.equilibrium() {
            if e.mass_imbalance.abs() > 0.005 || e.trim_imbalance.abs() > 0.005 {
                warnings.push(format!(
                    "equilibrium: mass {:+.2} % against displacement, x_G − x_B = {:+.2} % of L_pp (accepted below analysis.equilibrium_tolerance = {})",
                    100.0 * e.mass_imbalance,
                    100.0 * e.trim_imbalance,
                    ship.analysis.equilibrium_tolerance
                ));
            }
        }
        let t = Instant::now();
        let modes = DryModes::new(&ship.structure, &ship.analysis)?;
        timings.dry_modes = t.elapsed().as_secs_f64();

        let grid = match &ship.analysis.frequencies {
            Some(g) => g.clone(),
            None => FrequencyGrid::new(
                DEFAULT_WAVE_GRID.0,
                DEFAULT_WAVE_GRID.1,
                DEFAULT_WAVE_GRID.2,
                ["", "", ""],
            )
            .map_err(|e| crate::InputError::Invalid {
                file: ship.file.clone(),
                errors: vec![e],
            })?,
        };
        let base = grid.values().to_vec();
        let mut conditions = ship.conditions.clone();
        if conditions.is_empty() {
            conditions.push(Condition::from_knots_and_degrees(0.0, 180.0));
        }
        // Every (speed, heading) needed, spreading directions included.
        let mut directions: Vec<Condition> = Vec::new();
        let mut spreads: Vec<f64> = vec![0.0];
        for s in &ship.sea_states {
            if !spreads.contains(&s.spreading_exponent) {
                spreads.push(s.spreading_exponent);
            }
        }
        let find = |list: &Vec<Condition>, c: &Condition| {
            list.iter().position(|d| {
                d.speed == c.speed
                    && (d.heading - c.heading).rem_euclid(std::f64::consts::TAU) < 1e-12
            })
        };
        for c in &conditions {
            for &s in &spreads {
                for (theta, _) in spreading(s) {
                    let d = Condition::from_knots_and_degrees(
                        c.speed_knots,
                        c.heading_deg + theta.to_degrees(),
                    );
                    if find(&directions, &d).is_none() {
                        directions.push(d);
                    }
                }
            }
        }

        // Sections on an encounter grid covering every direction.
        let floor = min_encounter_frequency(ship.gravity, ship.length_pp);
        let beam_max = hull
            .stations
            .iter()
            .map(|s| s.beam())
            .fold(0.0_f64, f64::max);
        let cap =
            (MAX_SECTION_FREQUENCY_PARAMETER * 2.0 * ship.gravity / beam_max.max(1e-9)).sqrt();
        let mut lo = f64::INFINITY;
        let mut hi: f64 = modes.modes.get(2).map_or(0.0, |m| 1.05 * m.omega);
        for d in &directions {
            for &w in &base {
                let we = encounter_frequency(w, d.speed, d.heading, ship.gravity, floor).abs();
                lo = lo.min(we);
                hi = hi.max(we);
            }
        }
        let capped = hi > cap;
        let hi = hi.min(cap).max(lo * 1.5 + floor);
        let count = ship.analysis.section_frequencies;
        let section_grid = section_grid(lo, hi, count);
        if capped {
            warnings.push(format!(
                "sections solved up to ω = {hi:.3} rad/s (ω²B/2g = {MAX_SECTION_FREQUENCY_PARAMETER}); higher encounter frequencies use the values there"
            ));
        }
        let t = Instant::now();
        let sections = HullSections::new(
            hull,
            &section_grid,
            ship.gravity,
            ship.water_density,
            solver,
            &|done, total| progress(Stage::Sections, done, total),
        )?;
        timings.sections = t.elapsed().as_secs_f64();

        let t = Instant::now();
        let model = ResponseModel::new(ship, hull, &modes, &sections);
        timings.strip_and_wet_modes = t.elapsed().as_secs_f64();
        for w in &model.wet {
            if !w.converged {
                warnings.push(format!(
                    "wet mode {} did not converge in {} iterations",
                    modes.modes[w.index].name(),
                    w.iterations
                ));
            }
        }

        let t = Instant::now();
        let done = std::sync::atomic::AtomicUsize::new(0);
        let total = directions.len();
        let responses: Vec<ConditionResponse> = directions
            .par_iter()
            .map(|d| {
                let r = model.condition(*d, &base, ship.analysis.refine_resonances);
                let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                progress(Stage::Responses, n, total);
                r
            })
            .collect();
        timings.responses = t.elapsed().as_secs_f64();

        let t = Instant::now();
        let midship_cut = model.cut_near(0.5 * ship.length_pp);
        let fatigue_cuts: Vec<usize> = ship
            .fatigue
            .as_ref()
            .map(|f| f.locations.iter().map(|l| model.cut_near(l.x)).collect())
            .unwrap_or_default();
        let cut_list: Vec<usize> = (0..model.summation.cuts.len()).collect();
        let wet2 = model.wet.iter().find(|w| w.index == 2).map(|w| w.omega);
        let band = (
            SPRINGING_BAND_START * wet2.unwrap_or(f64::INFINITY),
            f64::INFINITY,
        );
        let (wmin, wmax) = (base[0], base[base.len() - 1]);
        // Transfer functions of every solved direction, and the share of
        // each sea state's variance inside the wave-frequency grid: both
        // independent of the condition and sea state that use them.
        let transfers: Vec<Transfer> = responses
            .iter()
            .map(|r| transfer(r, &modes, &cut_list))
            .collect();
        let coverage: Vec<f64> = ship
            .sea_states
            .iter()
            .map(|sea| {
                wave_variance(&WaveSpectrum::new(sea), wmin, wmax)
                    / (sea.significant_height.powi(2) / 16.0)
            })
            .collect();
        let mut results = Vec::with_capacity(conditions.len());
        for c in &conditions {
            let main = &responses[find(&directions, c).unwrap_or(0)];
            let mut sea_results = Vec::new();
            for (si, sea) in ship.sea_states.iter().enumerate() {
                let wave = WaveSpectrum::new(sea);
                // (index into `responses`, weight) of every wave direction.
                let dirs: Vec<(usize, f64)> = spreading(sea.spreading_exponent)
                    .into_iter()
                    .map(|(theta, w)| {
                        let d = Condition::from_knots_and_degrees(
                            c.speed_knots,
                            c.heading_deg + theta.to_degrees(),
                        );
                        (find(&directions, &d).unwrap_or(0), w)
                    })
                    .collect();
                let tf: Vec<&Transfer> = dirs.iter().map(|(d, _)| &transfers[*d]).collect();
                let part = |pick: &dyn Fn(usize) -> Vec<Complex64>| -> ResponseSpectrum {
                    let parts: Vec<(&ConditionResponse, f64, Vec<Complex64>)> = dirs
                        .iter()
                        .enumerate()
                        .map(|(j, (d, w))| (&responses[*d], *w, pick(j)))
                        .collect();
                    spectrum_of(&parts, &wave)
                };
                let vbm = part(&|j| tf[j].2[midship_cut].clone());
                let rms_along: Vec<f64> = cut_list
                    .iter()
                    .map(|&c| part(&|j| tf[j].2[c].clone()).moment(0).max(0.0).sqrt())
                    .collect();
                let m0 = vbm.moment(0);
                let springing = if m0 > 0.0 {
                    vbm.filtered(band, true).moment(0) / m0
                } else {
                    0.0
                };
                let fatigue = ship
                    .fatigue
                    .as_ref()
                    .map(|f| {
                        f.locations
                            .iter()
                            .enumerate()
                            .map(|(i, loc)| {
                                let s = part(&|j| tf[j].2[fatigue_cuts[i]].clone())
                                    .scaled(f.stress_concentration / loc.section_modulus / 1e6);
                                let m = s.moments();
                                let dirlik = dirlik_damage_rate(&f.sn_curve, m) * 3600.0;
                                let wave_only = s.filtered(band, false).moments();
                                let without = dirlik_damage_rate(&f.sn_curve, wave_only) * 3600.0;
                                LocationFatigue {
                                    name: loc.name.clone(),
                                    x: model.summation.cuts[fatigue_cuts[i]],
                                    stress_rms: m[0].sqrt(),
                                    narrow_band: narrow_band_damage_rate(&f.sn_curve, m[0], m[2])
                                        * 3600.0,
                                    dirlik,
                                    dirlik_without_springing: without,
                                    springing_share: if dirlik > 0.0 {
                                        (1.0 - without / dirlik).max(0.0)
                                    } else {
                                        0.0
                                    },
                                }
                            })
                            .collect()
                    })
                    .unwrap_or_default();
                sea_results.push(SeaStateResult {
                    name: sea.name.clone(),
                    bending_moment_midship: vbm.statistics(sea.duration),
                    springing_variance_fraction: springing,
                    bending_moment_rms_along_hull: rms_along,
                    bending_moment_midship_spectrum: vbm.clone(),
                    heave: part(&|j| tf[j].0.clone()).statistics(sea.duration),
                    bow_acceleration: part(&|j| tf[j].1.clone()).statistics(sea.duration),
                    wave_coverage: coverage[si],
                    fatigue,
                });
            }
            results.push(ConditionResult {
                response: main.clone(),
                sea_states: sea_results,
            });
        }
        timings.statistics = t.elapsed().as_secs_f64();
        for (c, r) in results.iter().enumerate() {
            for s in &r.sea_states {
                if s.wave_coverage < 0.97 {
                    warnings.push(format!(
                        "condition {c}, sea state \"{}\": the wave-frequency grid holds only {:.1} % of the wave variance; widen analysis.frequencies",
                        s.name,
                        100.0 * s.wave_coverage
                    ));
                }
            }
        }
        let cuts = model.summation.cuts.clone();
        let wet = model.wet.clone();
        let added_mass_factors = model.strip.added_mass_factors.clone();
        drop(model);
        Ok(Assessment {
            ship: ship.clone(),
            modes,
            sections,
            wet,
            added_mass_factors,
            cuts,
            midship_cut,
            section_frequency_limit: (hi, capped),
            conditions: results,
            timings,
            warnings,
        })
    }
}
