//! The whole pipeline for one ship file (the job of `springing run`):
//! ship model → dry modes → sections → strip model → coupled response for
//! every condition (and spreading direction) → sea-state statistics and
//! fatigue. Pure data in, data out; the report stage renders it.
//!
//! Choices made here (all reported in the outputs):
//!
//! - **Wave frequencies.** Each solved direction has its own grid of wave
//!   frequencies: the file's `[analysis.frequencies]`, or else the default
//!   rule of [`grid`] (the sea states' spectra to a stated tail fraction
//!   and every requested wet resonance with margin). Resonances a file's
//!   grid cannot reach and sea states it misses are warnings.
//! - **Resources.** Before the heavy work the memory and output size are
//!   estimated from the counts ([`resources`]); above the limits the run
//!   stops with the estimate and the option that lifts the limit.
//! - **Section frequencies.** The sections are solved once, on
//!   `analysis.section_frequencies` encounter frequencies spanning every
//!   |ω_e| of every direction's wave band and every requested flexible
//!   resonance window (with the dry frequency, an upper bound of the wet
//!   one, × (1 + [`grid::RESONANCE_MARGIN`])), spaced
//!   quadratically ([`section_grid`]: dense where the coefficients change
//!   fastest, sparse at high frequency where the meshes are expensive and
//!   a(ω) → a(∞)), capped at ω²B/(2g) = [`MAX_SECTION_FREQUENCY_PARAMETER`]
//!   (beyond it the nearest computed value is used: a(ω) is within a few %
//!   of a(∞) there, b and the wave forces are negligible; a departure from
//!   a full solve, stated in the summary).
//! - **Springing band.** The springing share of a variance is the part at
//!   |ω_e| ≥ [`SPRINGING_BAND_START`] × the 2-node wet frequency (the
//!   resonant response of the flexible modes and everything above).
//! - **Route.** With `[[area]]` and `[[operating]]` every H_s–T_p cell in
//!   every operating condition that applies to it is evaluated on the
//!   transfer functions already solved for that (speed, heading)
//!   ([`route`]).
//! - **Bending moment route.** Force summation is the default (it converges
//!   with far fewer modes, see the tests); mode displacement is reported
//!   alongside.

pub mod checks;
pub mod depth_study;
pub mod grid;
pub mod plan;
pub mod resources;
pub mod route;
pub mod statistics;

pub use plan::{section_grid, Plan, SectionFrequencies, WaveGrids};
pub use statistics::{LocationFatigue, SeaStateResult};

use crate::beam::DryModes;
use crate::error::Error;
use crate::response::model::{ConditionResponse, ResponseModel};
use crate::response::wet::WetMode;
use crate::sections::hull::HullSections;
use crate::sections::solver::SectionSolver;
use crate::ship::Ship;
use rayon::prelude::*;
use std::time::Instant;

/// Largest ω²B_max/(2g) at which sections are solved.
pub const MAX_SECTION_FREQUENCY_PARAMETER: f64 = 40.0;
/// Start of the springing band relative to the 2-node wet frequency.
pub const SPRINGING_BAND_START: f64 = 0.75;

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
    /// The wet modes at the study's depths ([`depth_study`]).
    pub depth_study: f64,
}

/// Where a condition's wave-frequency grid came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum GridSource {
    /// The file's `[analysis.frequencies]`.
    File,
    /// The default rule of [`grid`].
    DefaultRule,
}

/// The wave-frequency grid of one condition before refinement.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct WaveGrid {
    /// Where it came from.
    pub source: GridSource,
    /// Lowest ω₀, rad/s.
    pub min: f64,
    /// Highest ω₀, rad/s.
    pub max: f64,
    /// Number of frequencies before the resonance refinement.
    pub count: usize,
}

impl WaveGrid {
    fn of(values: &[f64], source: GridSource) -> WaveGrid {
        WaveGrid {
            source,
            min: values.first().copied().unwrap_or(0.0),
            max: values.last().copied().unwrap_or(0.0),
            count: values.len(),
        }
    }
}

/// One condition: its response and its sea states.
#[derive(Debug, Clone, PartialEq)]
pub struct ConditionResult {
    /// The response in the mean wave direction.
    pub response: ConditionResponse,
    /// The wave-frequency grid of the mean direction, before refinement.
    pub wave_grid: WaveGrid,
    /// Per sea state.
    pub sea_states: Vec<SeaStateResult>,
}

/// Settings of a run that are not in the ship file.
#[derive(Debug, Clone, Default)]
pub struct Options {
    /// The section numerics.
    pub section_solver: SectionSolver,
    /// Memory and output limits.
    pub limits: resources::Limits,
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
    /// The rigid and 2-node wet modes from h/T = 1.2 to deep water
    /// ([`depth_study`]; None without a 2-node mode).
    pub wet_by_depth: Option<Vec<depth_study::DepthWetModes>>,
    /// J_n per mode (1 if off).
    pub added_mass_factors: Vec<f64>,
    /// Cut positions of the bending moment and shear, m from the AP.
    pub cuts: Vec<f64>,
    /// Index of the midship cut.
    pub midship_cut: usize,
    /// Largest section frequency solved (rad/s) and whether it was capped.
    pub section_frequency_limit: (f64, bool),
    /// The resources estimated before the run.
    pub estimate: resources::Estimate,
    /// Per condition.
    pub conditions: Vec<ConditionResult>,
    /// The route assessment, if the file has a route.
    pub route: Option<route::RouteResult>,
    /// Stage timings (not part of the reports: they differ run to run).
    pub timings: Timings,
    /// Warnings for stderr and the summary.
    pub warnings: Vec<String>,
}

/// Stage 1b: the dry modes of the hull girder.
pub fn dry_modes(ship: &Ship) -> Result<DryModes, Error> {
    Ok(DryModes::new(&ship.structure, &ship.analysis)?)
}

/// Stage 2: the sections of `ship`'s hull on the encounter frequencies of
/// `plan` (with the warning when they are capped).
pub fn sections(
    ship: &Ship,
    modes: &DryModes,
    plan: &Plan,
    solver: &SectionSolver,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<(HullSections, SectionFrequencies), Error> {
    let frequencies = plan.section_frequencies(ship, modes);
    let sections = HullSections::new(
        ship.hull_or_error()?,
        &frequencies.omega,
        &ship.water,
        solver,
        progress,
    )?;
    Ok((sections, frequencies))
}

/// Stages 3–4 set up: the strip model, the structure and the wet modes of
/// `ship` (with its hull) on the solved `sections`.
pub fn response_model<'a>(
    ship: &Ship,
    modes: &'a DryModes,
    sections: &'a HullSections,
) -> Result<ResponseModel<'a>, Error> {
    Ok(ResponseModel::new(
        ship,
        ship.hull_or_error()?,
        modes,
        sections,
    ))
}

/// Stage 4: the response of every direction of `plan` on its wave grid,
/// refined at the requested resonances (in parallel).
pub fn responses(
    ship: &Ship,
    modes: &DryModes,
    model: &ResponseModel,
    plan: &Plan,
    grids: &WaveGrids,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Vec<ConditionResponse> {
    let refined = if ship.analysis.refine_resonances {
        plan::resonant_mode_count(ship, modes)
    } else {
        0
    };
    let done = std::sync::atomic::AtomicUsize::new(0);
    let total = plan.directions.len();
    plan.directions
        .par_iter()
        .zip(&grids.omega)
        .map(|(d, g)| {
            let r = model.condition_refined(*d, g, refined);
            progress(
                done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1,
                total,
            );
            r
        })
        .collect()
}

/// The generalized coefficients of one condition (`springing
/// coefficients`): the same stages as [`Assessment`] — dry modes, sections
/// on the plan's encounter frequencies, the strip model and wet modes, the
/// condition's wave grid — then A, B, C and E on that grid.
pub struct ConditionModel {
    /// Dry modes.
    pub modes: DryModes,
    /// A_kl, B_kl, C_kl, E_k per wave frequency.
    pub coefficients: crate::strip::coefficients::ConditionCoefficients,
    /// J_n per mode (1 if off).
    pub added_mass_factors: Vec<f64>,
    /// The wave-frequency grid.
    pub wave_grid: WaveGrid,
    /// Warnings (grid, sections, wet modes).
    pub warnings: Vec<String>,
}

impl ConditionModel {
    /// The coefficients of `ship` in `condition` (long-crested).
    pub fn new(
        ship: &Ship,
        condition: crate::ship::Condition,
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> Result<ConditionModel, Error> {
        let plan = Plan::single(ship, condition);
        let modes = dry_modes(ship)?;
        let (sections, _) = sections(ship, &modes, &plan, &SectionSolver::default(), progress)?;
        let model = response_model(ship, &modes, &sections)?;
        let grids = plan.wave_grids(ship, &plan::resonances(ship, &modes, &model.wet));
        let coefficients = model.strip.condition(condition, &grids.omega[0]);
        let added_mass_factors = model.strip.added_mass_factors.clone();
        let wave_grid = WaveGrid::of(&grids.omega[0], grids.source);
        drop(model);
        Ok(ConditionModel {
            modes,
            coefficients,
            added_mass_factors,
            wave_grid,
            warnings: grids.warnings,
        })
    }
}

impl Assessment {
    /// Runs the pipeline with the default section numerics and limits.
    /// `progress(stage, done, total)` is called from worker threads.
    pub fn new(
        ship: &Ship,
        progress: &(dyn Fn(Stage, usize, usize) + Sync),
    ) -> Result<Assessment, Error> {
        Self::with_options(ship, &Options::default(), progress)
    }

    /// [`Assessment::new`] with the section numerics `solver` (e.g. a
    /// finer mesh for a convergence study, tests/response/convergence.rs).
    pub fn with_section_solver(
        ship: &Ship,
        solver: &SectionSolver,
        progress: &(dyn Fn(Stage, usize, usize) + Sync),
    ) -> Result<Assessment, Error> {
        let options = Options {
            section_solver: *solver,
            ..Options::default()
        };
        Self::with_options(ship, &options, progress)
    }

    /// The resources a run of `ship` is expected to need (what
    /// [`Assessment::with_options`] checks against its limits first).
    pub fn estimate(ship: &Ship) -> resources::Estimate {
        resources::Estimate::of(ship, Plan::of(ship).directions.len())
    }

    /// [`Assessment::new`] with explicit [`Options`]: the stages in order,
    /// each timed.
    pub fn with_options(
        ship: &Ship,
        options: &Options,
        progress: &(dyn Fn(Stage, usize, usize) + Sync),
    ) -> Result<Assessment, Error> {
        let mut timings = Timings::default();
        let mut warnings: Vec<String> = ship.warnings.iter().map(|w| w.to_string()).collect();
        warnings.extend(checks::equilibrium_warning(ship));
        let plan = Plan::of(ship);
        let estimate = resources::Estimate::of(ship, plan.directions.len());
        options.limits.check(&estimate)?;

        let t = Instant::now();
        let modes = dry_modes(ship)?;
        timings.dry_modes = t.elapsed().as_secs_f64();

        let t = Instant::now();
        let (sections, solved) =
            sections(ship, &modes, &plan, &options.section_solver, &|d, n| {
                progress(Stage::Sections, d, n)
            })?;
        timings.sections = t.elapsed().as_secs_f64();
        if solved.capped {
            warnings.push(format!(
                "sections solved up to ω = {:.3} rad/s (ω²B/2g = {MAX_SECTION_FREQUENCY_PARAMETER}); higher encounter frequencies use the values there",
                solved.top
            ));
        }

        let t = Instant::now();
        let model = response_model(ship, &modes, &sections)?;
        timings.strip_and_wet_modes = t.elapsed().as_secs_f64();
        warnings.extend(checks::convergence_warnings(&modes, &model.wet));
        let grids = plan.wave_grids(ship, &plan::resonances(ship, &modes, &model.wet));
        warnings.extend(grids.warnings.iter().cloned());

        let t = Instant::now();
        let wet_by_depth = match model.wet.iter().find(|w| w.kind.is_two_node()) {
            Some(w2) => {
                depth_study::wet_modes_by_depth(ship, &modes, w2.omega, &options.section_solver)?
            }
            None => None,
        };
        timings.depth_study = t.elapsed().as_secs_f64();
        // Kumai's estimate is a deep-water one: a finite-depth run is
        // compared through the study's deep-water wet modes.
        let deep_wet: &[WetMode] = if ship.water.is_deep() {
            &model.wet
        } else {
            wet_by_depth
                .iter()
                .flatten()
                .find(|d| d.water_depth.is_none())
                .map_or(&[], |d| &d.wet[..])
        };
        warnings.extend(checks::kumai_warning(ship, deep_wet));

        let t = Instant::now();
        let responses = responses(ship, &modes, &model, &plan, &grids, &|d, n| {
            progress(Stage::Responses, d, n)
        });
        timings.responses = t.elapsed().as_secs_f64();

        let t = Instant::now();
        let statistics = statistics::SeaStatistics::new(ship, &modes, &model, &plan, &responses);
        let conditions: Vec<ConditionResult> = plan
            .conditions
            .par_iter()
            .map(|c| {
                let main = plan.direction_of(c);
                ConditionResult {
                    response: responses[main].clone(),
                    wave_grid: WaveGrid::of(&grids.omega[main], grids.source),
                    sea_states: statistics.condition(c),
                }
            })
            .collect();
        let route = ship
            .route
            .as_ref()
            .map(|r| route::assess(ship, r, &statistics));
        timings.statistics = t.elapsed().as_secs_f64();
        let (cuts, wet) = (model.summation.cuts.clone(), model.wet.clone());
        let added_mass_factors = model.strip.added_mass_factors.clone();
        let midship_cut = model.cut_near(0.5 * ship.length_pp);
        drop(model);
        Ok(Assessment {
            ship: ship.clone(),
            modes,
            sections,
            wet,
            wet_by_depth,
            added_mass_factors,
            cuts,
            midship_cut,
            section_frequency_limit: (solved.top, solved.capped),
            estimate,
            conditions,
            route,
            timings,
            warnings,
        })
    }
}
