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
pub mod depths;
pub mod grid;
pub mod lateral;
pub mod plan;
pub mod resources;
pub mod route;
pub mod simulation;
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
    /// Water depth h, m (None: deep water).
    pub water_depth: Option<f64>,
    /// The response in the mean wave direction.
    pub response: ConditionResponse,
    /// The lateral response in the mean wave direction, on the same wave
    /// frequencies (None without the lateral problem at this depth; an
    /// entry is None where the lateral system was singular).
    pub lateral: Option<Vec<Option<crate::response::lateral::LateralFrequencyResponse>>>,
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
    /// The wet modes (zero speed, every mode) at the file's other depths
    /// (its conditions' and areas' `water_depth`), in [`Ship::depths`]'
    /// order after the run's own.
    pub wet_at_file_depths: Vec<depth_study::DepthWetModes>,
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
    /// The horizontal plane and torsion (with `[structure.horizontal]`).
    pub lateral: Option<LateralSummary>,
    /// Stage timings (not part of the reports: they differ run to run).
    pub timings: Timings,
    /// Warnings for stderr and the summary.
    pub warnings: Vec<String>,
}

/// What a run reports of the lateral problem (docs/theory.md §11).
pub struct LateralSummary {
    /// The lateral dry modes.
    pub modes: crate::beam::lateral::LateralModes,
    /// The wet lateral modes at the run's own depth (empty when the lateral
    /// problem was not solved there).
    pub wet: Vec<crate::response::lateral::LateralWetMode>,
    /// The natural roll frequency and the roll damping.
    pub roll: Option<crate::response::lateral::RollDamping>,
    /// Cut positions of the lateral loads, m from the AP.
    pub cuts: Vec<f64>,
    /// Index of the midship cut.
    pub midship_cut: usize,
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
    /// The coefficients of `ship` in `condition` (long-crested), at the
    /// condition's own depth if it has one, else in the ship's water.
    pub fn new(
        ship: &Ship,
        condition: crate::ship::Condition,
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> Result<ConditionModel, Error> {
        // A condition with a depth of its own is solved at it.
        let at;
        let ship = if condition.water_depth.is_some() {
            at = depths::ship_in(ship, ship.depth_of(&condition));
            &at
        } else {
            ship
        };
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
    /// The zero-speed wet modes at water depth `depth` (m; None: deep
    /// water), one of the run's ([`Ship::depths`]): the run's own
    /// ([`Assessment::wet`]) or one of [`Assessment::wet_at_file_depths`];
    /// empty at any other depth.
    pub fn wet_at(&self, depth: Option<f64>) -> &[WetMode] {
        if depth == self.ship.water.depth.metres() {
            return &self.wet;
        }
        self.wet_at_file_depths
            .iter()
            .find(|d| d.water_depth == depth)
            .map_or(&[], |d| &d.wet[..])
    }

    /// The water of the run at depth `depth` (m; None: deep water): the
    /// run's density and gravity.
    pub fn water_at(&self, depth: Option<f64>) -> crate::water::Water {
        self.ship
            .water
            .with_depth(crate::water::Depth::from_metres(depth))
    }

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
        resources::Estimate::of(ship, depths::direction_count(ship))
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
        let estimate = resources::Estimate::of(ship, depths::direction_count(ship));
        options.limits.check(&estimate)?;
        let groups = depths::depth_groups(ship);

        let t = Instant::now();
        let modes = dry_modes(ship)?;
        let lateral_modes = lateral::lateral_modes(ship)?;
        timings.dry_modes = t.elapsed().as_secs_f64();
        let mut lateral_own: Option<LateralSolved> = None;

        let draft = ship.hull_or_error()?.draft;
        let mut own = None;
        let mut wet_at_file_depths = Vec::with_capacity(groups.len() - 1);
        let mut wet_by_depth = None;
        let mut numbered: Vec<(usize, ConditionResult)> = Vec::new();
        let mut parts = Vec::new();
        for (g, group) in groups.iter().enumerate() {
            let at = &group.ship;
            let t = Instant::now();
            let (sections, frequencies) =
                sections(at, &modes, &group.plan, &options.section_solver, &|d, n| {
                    progress(Stage::Sections, d, n)
                })?;
            timings.sections += t.elapsed().as_secs_f64();
            if frequencies.capped {
                push_once(&mut warnings, format!(
                    "sections{} solved up to ω = {:.3} rad/s (ω²B/2g = {MAX_SECTION_FREQUENCY_PARAMETER}); higher encounter frequencies use the values there",
                    depths::at_depth_words(&groups, g),
                    frequencies.top
                ));
            }

            let t = Instant::now();
            let model = response_model(at, &modes, &sections)?;
            timings.strip_and_wet_modes += t.elapsed().as_secs_f64();
            for w in checks::convergence_warnings(&modes, &model.wet) {
                push_once(
                    &mut warnings,
                    format!("{w}{}", depths::at_depth_words(&groups, g)),
                );
            }
            let grids = group
                .plan
                .wave_grids(at, &plan::resonances(at, &modes, &model.wet));
            for w in &grids.warnings {
                push_once(&mut warnings, w.clone());
            }

            if g == 0 {
                let t = Instant::now();
                wet_by_depth = match model.wet.iter().find(|w| w.kind.is_two_node()) {
                    Some(w2) => depth_study::wet_modes_by_depth(
                        at,
                        &modes,
                        w2.omega,
                        &options.section_solver,
                    )?,
                    None => None,
                };
                timings.depth_study = t.elapsed().as_secs_f64();
                // Kumai's estimate is a deep-water one: a finite-depth run
                // is compared through the study's deep-water wet modes.
                let deep_wet: &[WetMode] = if at.water.is_deep() {
                    &model.wet
                } else {
                    wet_by_depth
                        .iter()
                        .flatten()
                        .find(|d| d.water_depth.is_none())
                        .map_or(&[], |d| &d.wet[..])
                };
                warnings.extend(checks::kumai_warning(ship, deep_wet));
            }

            if group.reports() {
                let t = Instant::now();
                let responses = responses(at, &modes, &model, &group.plan, &grids, &|d, n| {
                    progress(Stage::Responses, d, n)
                });
                timings.responses += t.elapsed().as_secs_f64();

                // The lateral problem: deep water only (docs/theory.md §11.9).
                let mut lateral_responses = None;
                let mut lateral_cuts = Vec::new();
                if let Some(lm) = &lateral_modes {
                    if at.water.is_deep() {
                        let t = Instant::now();
                        let sway_roll = lateral::lateral_sections(
                            at,
                            &frequencies.omega,
                            &options.section_solver,
                        )?;
                        timings.sections += t.elapsed().as_secs_f64();
                        let t = Instant::now();
                        let cuts = lateral_cut_positions(&model);
                        let lateral_model = lateral::lateral_model(at, lm, &sway_roll, &cuts)?;
                        timings.strip_and_wet_modes += t.elapsed().as_secs_f64();
                        match lateral_model {
                            Some(lateral_model) => {
                                let t = Instant::now();
                                let solved =
                                    lateral::lateral_responses(&lateral_model, &model, &responses);
                                let singular = solved.iter().flatten().filter(|f| f.is_none()).count();
                                if singular > 0 {
                                    push_once(&mut warnings, format!(
                                        "the lateral system was singular at {singular} wave frequencies{}: the stresses there are vertical only",
                                        depths::at_depth_words(&groups, g)
                                    ));
                                }
                                lateral_responses = Some(solved);
                                timings.responses += t.elapsed().as_secs_f64();
                                lateral_cuts = ship
                                    .fatigue
                                    .as_ref()
                                    .map(|f| {
                                        f.locations
                                            .iter()
                                            .map(|l| lateral_model.cut_near(l.x))
                                            .collect()
                                    })
                                    .unwrap_or_default();
                                if g == 0 {
                                    let midship = lateral_model.cut_near(0.5 * ship.length_pp);
                                    lateral_own = Some(LateralSolved {
                                        wet: lateral_model.wet.clone(),
                                        roll: lateral_model.roll,
                                        cuts: cuts.clone(),
                                        midship_cut: midship,
                                    });
                                }
                            }
                            None => push_once(
                                &mut warnings,
                                "the rigid roll has no positive restoring (GM <= 0): the horizontal plane and torsion are not solved".to_string(),
                            ),
                        }
                    } else {
                        push_once(&mut warnings, format!(
                            "the horizontal plane and torsion are solved in deep water only: the stresses{} include vertical bending only (docs/theory.md §11.9)",
                            depths::at_depth_words(&groups, g)
                        ));
                    }
                }
                let lateral_stress =
                    lateral_responses
                        .as_ref()
                        .map(|r| statistics::LateralStress {
                            responses: r,
                            cuts: lateral_cuts.clone(),
                        });

                let t = Instant::now();
                let statistics = statistics::SeaStatistics::new(
                    at,
                    &modes,
                    &model,
                    &group.plan,
                    &responses,
                    lateral_stress.as_ref(),
                );
                let results: Vec<ConditionResult> = group
                    .plan
                    .conditions
                    .par_iter()
                    .map(|c| {
                        let main = group.plan.direction_of(c);
                        ConditionResult {
                            water_depth: group.water_depth,
                            response: responses[main].clone(),
                            lateral: lateral_responses.as_ref().map(|r| r[main].clone()),
                            wave_grid: WaveGrid::of(&grids.omega[main], grids.source),
                            sea_states: statistics.condition(c),
                        }
                    })
                    .collect();
                numbered.extend(group.plan.numbers.iter().copied().zip(results));
                if let Some(route) = &ship.route {
                    parts.push(route::Components::of(route, &group.areas, &statistics));
                }
                timings.statistics += t.elapsed().as_secs_f64();
            }
            // The run's own depth keeps its sections and model data for the
            // reports; the file's other depths their wet modes.
            if g == 0 {
                own = Some(Solved {
                    wet: model.wet.clone(),
                    added_mass_factors: model.strip.added_mass_factors.clone(),
                    cuts: model.summation.cuts.clone(),
                    midship_cut: model.cut_near(0.5 * ship.length_pp),
                    frequencies,
                    sections,
                });
            } else {
                wet_at_file_depths.push(depth_study::DepthWetModes::new(
                    group.water_depth,
                    draft,
                    model.wet.clone(),
                ));
            }
        }
        numbered.sort_by_key(|(n, _)| *n);
        let conditions = numbered.into_iter().map(|(_, c)| c).collect();
        let t = Instant::now();
        let route = ship
            .route
            .as_ref()
            .map(|r| route::assess(ship, r, route::Components::join(parts)));
        timings.statistics += t.elapsed().as_secs_f64();

        let own = own.expect("the run's own depth is group 0");
        let lateral = lateral_modes.map(|modes| match lateral_own {
            Some(s) => LateralSummary {
                modes,
                wet: s.wet,
                roll: Some(s.roll),
                cuts: s.cuts,
                midship_cut: s.midship_cut,
            },
            None => LateralSummary {
                modes,
                wet: Vec::new(),
                roll: None,
                cuts: Vec::new(),
                midship_cut: 0,
            },
        });
        Ok(Assessment {
            ship: ship.clone(),
            modes,
            sections: own.sections,
            wet: own.wet,
            wet_at_file_depths,
            wet_by_depth,
            added_mass_factors: own.added_mass_factors,
            cuts: own.cuts,
            midship_cut: own.midship_cut,
            section_frequency_limit: (own.frequencies.top, own.frequencies.capped),
            estimate,
            conditions,
            route,
            lateral,
            timings,
            warnings,
        })
    }
}

/// Where the lateral loads are evaluated: the vertical model's own cuts
/// (every hull station, midship and the beam ends), so that a fatigue
/// location combines the vertical and lateral moments of the same section
/// (the nearest cut, as the vertical statistics take it).
fn lateral_cut_positions(model: &ResponseModel) -> Vec<f64> {
    model.summation.cuts.clone()
}

/// What the run's own depth leaves of the lateral problem.
struct LateralSolved {
    wet: Vec<crate::response::lateral::LateralWetMode>,
    roll: crate::response::lateral::RollDamping,
    cuts: Vec<f64>,
    midship_cut: usize,
}

/// What one depth group leaves for the assessment.
struct Solved {
    sections: HullSections,
    frequencies: SectionFrequencies,
    wet: Vec<WetMode>,
    added_mass_factors: Vec<f64>,
    cuts: Vec<f64>,
    midship_cut: usize,
}

/// Adds `warning` unless it is already there (the depths' groups repeat
/// the ones that do not depend on the depth).
fn push_once(warnings: &mut Vec<String>, warning: String) {
    if !warnings.contains(&warning) {
        warnings.push(warning);
    }
}
