//! The wet modes against the water depth (docs/theory.md §4.13): the
//! zero-speed 2-node wet natural frequency of the file's ship at keel
//! clearances from h/T = [`DEPTH_RATIOS`]`[0]` to deep water, for the
//! report's table and plot and `wet_modes_by_depth` in results.json.
//!
//! Each depth needs its own section solutions. Only the added mass near
//! the 2-node resonance matters to its wet frequency, so the sections are
//! solved on [`STUDY_FREQUENCIES`] encounter frequencies spaced
//! geometrically from [`LOWEST_RATIO`] × the run's 2-node wet frequency
//! (shallow water lowers it: to 0.56–0.65 × at h/T = 1.2 on the shipped
//! hulls) to [`HIGHEST_RATIO`] × the highest it can be — the run's own if
//! the run is in deep water, else the dry one — capped at the run's
//! section cap (ω²B/2g = 40), not on the run's whole grid: the 2-node wet
//! frequency agrees with the full grid's to 1e-3 (tests/assessment/
//! depth.rs). A wet frequency that falls outside that range is not
//! reported (its added mass would be extrapolated), nor is a depth the
//! hull's deepest point does not clear by the minimum of `ship::depth`.
//! Higher modes are not reported (the 3-node resonance would need sections
//! up to ω²B/2g ≈ 50, whose meshes cost most of a run). A hull whose
//! 2-node resonance lies beyond the cap (a very stiff one) gets no study.

use super::Error;
use crate::beam::DryModes;
use crate::response::model::ResponseModel;
use crate::response::wet::WetMode;
use crate::sections::hull::HullSections;
use crate::sections::solver::SectionSolver;
use crate::ship::Ship;
use rayon::prelude::*;

/// Keel clearances h/T of the study (deep water is added).
pub const DEPTH_RATIOS: [f64; 5] = [1.2, 1.5, 2.0, 3.0, 4.0];
/// Section frequencies per depth.
pub const STUDY_FREQUENCIES: usize = 4;
/// Lowest section frequency over the run's 2-node wet frequency.
pub const LOWEST_RATIO: f64 = 0.45;
/// Highest section frequency over the deep-water 2-node wet frequency
/// (or the dry one when the run is in finite depth).
pub const HIGHEST_RATIO: f64 = 1.1;
/// Flexible modes reported (the 2-node).
pub const REPORTED_FLEXIBLE_MODES: usize = 1;

/// The wet modes at one depth.
#[derive(Debug, Clone)]
pub struct DepthWetModes {
    /// h, m (None: deep water).
    pub water_depth: Option<f64>,
    /// h/T (None: deep water).
    pub depth_over_draft: Option<f64>,
    /// Rigid and 2-node wet modes.
    pub wet: Vec<WetMode>,
}

impl DepthWetModes {
    /// The wet modes `wet` at depth `water_depth` (m; None: deep water) of
    /// a hull of draft `draft` (m).
    pub fn new(water_depth: Option<f64>, draft: f64, wet: Vec<WetMode>) -> DepthWetModes {
        DepthWetModes {
            water_depth,
            depth_over_draft: water_depth.map(|h| h / draft),
            wet,
        }
    }
}

/// The study for `ship` (with a hull and a 2-node mode among `modes`), from its 2-node wet frequency
/// `two_node_wet` (rad/s) in the run: None without flexible modes.
pub fn wet_modes_by_depth(
    ship: &Ship,
    modes: &DryModes,
    two_node_wet: f64,
    solver: &SectionSolver,
) -> Result<Option<Vec<DepthWetModes>>, Error> {
    let n = modes.modes.len();
    if n < 3 {
        return Ok(None);
    }
    let hull = ship.hull_or_error()?;
    // The dry 2-node frequency bounds the wet one at every depth from above;
    // no section is solved beyond the run's cap (ω²B/2g = 40), and a hull
    // whose 2-node resonance lies beyond it gets no study.
    let beam = hull.stations.iter().map(|s| s.beam()).fold(0.0, f64::max);
    let cap = (2.0 * ship.water.gravity * super::MAX_SECTION_FREQUENCY_PARAMETER / beam).sqrt();
    // In deep water the run's own wet frequency is the highest of all
    // depths; from a finite-depth run the dry one bounds it.
    let highest = if ship.water.is_deep() {
        two_node_wet
    } else {
        modes.modes[2].omega.max(two_node_wet)
    };
    let (lo, hi) = (
        LOWEST_RATIO * two_node_wet,
        (HIGHEST_RATIO * highest).min(cap),
    );
    if hi.partial_cmp(&lo) != Some(std::cmp::Ordering::Greater) {
        return Ok(None);
    }
    let omega: Vec<f64> = (0..STUDY_FREQUENCIES)
        .map(|i| lo * (hi / lo).powf(i as f64 / (STUDY_FREQUENCIES - 1) as f64))
        .collect();
    let draft = hull.draft;
    let depths: Vec<Option<f64>> = DEPTH_RATIOS
        .iter()
        .map(|r| Some(r * draft))
        .chain([None])
        .collect();
    let studies: Result<Vec<Option<DepthWetModes>>, Error> = depths
        .par_iter()
        .map(|&depth| {
            // A depth the hull's deepest point does not clear by the
            // minimum is left out of the study, not the run.
            let Ok(at) = ship.clone().at_depth(depth, "water_depth") else {
                return Ok(None);
            };
            let sections = HullSections::new(hull, &omega, &at.water, solver, &|_, _| {})?;
            let model = ResponseModel::new(&at, hull, modes, &sections);
            let mut wet = model.wet;
            wet.truncate(2 + REPORTED_FLEXIBLE_MODES);
            // A 2-node wet frequency outside the study's section range
            // would rest on extrapolated added mass: not reported.
            let resolved = wet.get(2).is_some_and(|w| (lo..=hi).contains(&w.omega));
            if !resolved {
                wet.truncate(2);
            }
            Ok(Some(DepthWetModes::new(depth, draft, wet)))
        })
        .collect();
    studies.map(|s| Some(s.into_iter().flatten().collect()))
}
