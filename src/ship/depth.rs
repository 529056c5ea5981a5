//! The water depth of an assessment (docs/theory.md §4.13): the checks that
//! the linear finite-depth theory applies to the hull, and the ship at a
//! given depth.
//!
//! A depth at or below the draft leaves no water under the keel: an error
//! naming both. The 2-D theory treats the gap under the keel as potential
//! flow between two walls; below a keel clearance of
//! [`MINIMUM_CLEARANCE`] of the draft (squat, viscous and nonlinear effects
//! and the accuracy of the bottom's image on the panels of the gap) the
//! engine refuses; below [`WARNING_CLEARANCE`] it warns that the theory's
//! validity is stretched.

use super::file::{AreaTable, ConditionTable};
use super::{Area, Condition, Hull, Ship};
use crate::error::{FieldError, InputError};
use crate::water::Depth;

/// Smallest keel clearance (h − T)/T accepted.
pub const MINIMUM_CLEARANCE: f64 = 0.05;
/// Keel clearance (h − T)/T below which a warning is given.
pub const WARNING_CLEARANCE: f64 = 0.2;

/// The check of a water depth `depth` (m) given as `field` for a hull of
/// draft `draft` (m): Ok(None) when fine, Ok(Some(warning)) when the keel
/// clearance is below [`WARNING_CLEARANCE`] of the draft, Err when the
/// depth is not a positive finite number, not below the keel or the
/// clearance is below [`MINIMUM_CLEARANCE`].
pub fn check_water_depth(
    field: &str,
    depth: f64,
    draft: f64,
) -> Result<Option<FieldError>, FieldError> {
    if !(depth.is_finite() && depth > 0.0) {
        return Err(FieldError::new(
            field,
            depth,
            "a water depth in metres (positive; omit it for deep water)",
        ));
    }
    if depth <= draft {
        return Err(FieldError::new(
            field,
            depth,
            format!(
                "a depth greater than the draft {draft} m: no water under the keel at {depth} m"
            ),
        ));
    }
    let clearance = (depth - draft) / draft;
    if clearance < MINIMUM_CLEARANCE {
        return Err(FieldError::new(
            field,
            depth,
            format!(
                "a keel clearance of at least {:.0} % of the draft {draft} m (it is {:.1} %: below that the linear finite-depth theory does not hold)",
                100.0 * MINIMUM_CLEARANCE,
                100.0 * clearance
            ),
        ));
    }
    Ok((clearance < WARNING_CLEARANCE).then(|| {
        FieldError::new(
            field,
            depth,
            format!(
                "a keel clearance above {:.0} % of the draft for the linear theory to be reliable (it is {:.1} % of {draft} m: squat and viscous effects under the keel are not modelled)",
                100.0 * WARNING_CLEARANCE,
                100.0 * clearance
            ),
        )
    }))
}

impl Ship {
    /// This ship in water of depth `depth` (m, from `field`, e.g.
    /// `--water-depth`), checked against the hull's draft
    /// ([`check_water_depth`]; a clearance warning joins the ship's
    /// warnings). Deep water if `depth` is None.
    pub fn at_depth(mut self, depth: Option<f64>, field: &str) -> Result<Ship, InputError> {
        let Some(h) = depth else {
            self.water = self.water.with_depth(Depth::Infinite);
            return Ok(self);
        };
        let draft = keel_depth(self.hull_or_error()?);
        match check_water_depth(field, h, draft) {
            Ok(warning) => {
                self.warnings.extend(warning);
                self.water = self.water.with_depth(Depth::Finite(h));
                Ok(self)
            }
            Err(e) => Err(InputError::Invalid {
                file: self.file.clone(),
                errors: vec![e],
            }),
        }
    }
}

/// The depth of the hull's deepest point below the waterline, m: the
/// draft, or deeper where a station's contour reaches below it.
pub fn keel_depth(hull: &Hull) -> f64 {
    hull.stations
        .iter()
        .flat_map(|s| s.contour.iter().map(|p| -p[1]))
        .fold(hull.draft, f64::max)
}

/// The checks of every `water_depth` of a file's conditions and areas
/// against its validated hull ([`check_water_depth`]; without a valid hull
/// only that each is a positive number): the errors and the warnings, each
/// naming its field (`condition[i].water_depth`, `area[i].water_depth`).
pub(super) fn check_file_depths(
    hull: Option<&Hull>,
    conditions: &[ConditionTable],
    areas: &[AreaTable],
) -> (Vec<FieldError>, Vec<FieldError>) {
    let (mut errors, mut warnings) = (Vec::new(), Vec::new());
    let keel = hull.map_or(0.0, keel_depth);
    let conditions = conditions
        .iter()
        .enumerate()
        .filter_map(|(i, c)| Some((format!("condition[{i}].water_depth"), c.water_depth?)));
    let areas = areas
        .iter()
        .enumerate()
        .filter_map(|(i, a)| Some((format!("area[{i}].water_depth"), a.water_depth?)));
    for (field, h) in conditions.chain(areas) {
        match check_water_depth(&field, h, keel) {
            Ok(w) => warnings.extend(w),
            Err(e) => errors.push(e),
        }
    }
    (errors, warnings)
}

impl Ship {
    /// The water depth of condition `c`, m (None: deep water): its own,
    /// else the run's ([`Ship::water`], `--water-depth`).
    pub fn depth_of(&self, c: &Condition) -> Option<f64> {
        c.water_depth.or(self.water.depth.metres())
    }

    /// The water depth of route area `a`, m (None: deep water): its own,
    /// else the run's.
    pub fn depth_of_area(&self, a: &Area) -> Option<f64> {
        a.water_depth.or(self.water.depth.metres())
    }

    /// Every water depth the run solves, m (None: deep water), each once:
    /// the run's own first (its wet modes are the run's), then those of the
    /// conditions and of the route's areas in the file's order.
    pub fn depths(&self) -> Vec<Option<f64>> {
        let mut depths = vec![self.water.depth.metres()];
        let own = self.conditions.iter().map(|c| self.depth_of(c));
        let areas = self
            .route
            .iter()
            .flat_map(|r| r.areas.iter().map(|a| self.depth_of_area(a)));
        for d in own.chain(areas) {
            if !depths.contains(&d) {
                depths.push(d);
            }
        }
        depths
    }
}
