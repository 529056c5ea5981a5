//! The `[analysis]` table and the `[[condition]]` list.

use super::super::file::{AnalysisTable, ConditionTable};
use super::super::{
    Analysis, Condition, FrequencyGrid, DEFAULT_ELEMENTS, DEFAULT_EQUILIBRIUM_TOLERANCE,
    DEFAULT_FLEXIBLE_MODES, DEFAULT_ROLL_DAMPING_RATIO, DEFAULT_SECTION_FREQUENCIES,
};
use super::{check_elements, check_flexible_modes, Problems};
use crate::error::FieldError;

/// The analysis settings with their defaults, each checked: element and
/// mode counts, the wave-frequency grid (when given), the equilibrium
/// tolerance, the section frequency count and the resonant mode count.
pub(super) fn analysis(a: &AnalysisTable, p: &mut Problems) -> Analysis {
    let elements = a.elements.unwrap_or(DEFAULT_ELEMENTS);
    if let Err(e) = check_elements(elements, "analysis.elements") {
        p.0.push(e);
    }
    let flexible_modes = a.flexible_modes.unwrap_or(DEFAULT_FLEXIBLE_MODES);
    if let Err(e) = check_flexible_modes(flexible_modes, "analysis.flexible_modes") {
        p.0.push(e);
    }
    let frequencies = a.frequencies.as_ref().and_then(|f| {
        FrequencyGrid::new(
            f.min,
            f.max,
            f.count,
            [
                "analysis.frequencies.min",
                "analysis.frequencies.max",
                "analysis.frequencies.count",
            ],
        )
        .map_err(|e| p.0.push(e))
        .ok()
    });
    let equilibrium_tolerance = a
        .equilibrium_tolerance
        .unwrap_or(DEFAULT_EQUILIBRIUM_TOLERANCE);
    p.check(
        "analysis.equilibrium_tolerance",
        equilibrium_tolerance,
        |v| v > 0.0 && v < 1.0,
        "a fraction in (0, 1)",
    );
    let section_frequencies = a.section_frequencies.unwrap_or(DEFAULT_SECTION_FREQUENCIES);
    if !(8..=2000).contains(&section_frequencies) {
        p.push(
            "analysis.section_frequencies",
            section_frequencies,
            "a number of encounter frequencies from 8 to 2000",
        );
    }
    let resonant_modes = a
        .resonant_modes
        .unwrap_or(crate::assessment::grid::DEFAULT_RESONANT_MODES.min(flexible_modes.max(1)));
    if !(1..=flexible_modes).contains(&resonant_modes) {
        p.push(
            "analysis.resonant_modes",
            resonant_modes,
            &format!(
                "a number of flexible modes from 1 to analysis.flexible_modes = {flexible_modes}"
            ),
        );
    }
    let horizontal_modes = a.horizontal_modes.unwrap_or(DEFAULT_FLEXIBLE_MODES);
    if let Err(e) = check_flexible_modes(horizontal_modes, "analysis.horizontal_modes") {
        p.0.push(e);
    }
    let roll_damping_ratio = a.roll_damping_ratio.unwrap_or(DEFAULT_ROLL_DAMPING_RATIO);
    p.check(
        "analysis.roll_damping_ratio",
        roll_damping_ratio,
        |v| (0.0..=0.5).contains(&v),
        "a fraction of critical roll damping from 0 to 0.5 (bilge keels and eddies typically give 0.03-0.10; 5 % is 0.05)",
    );
    Analysis {
        elements,
        flexible_modes,
        frequencies,
        equilibrium_tolerance,
        three_d_correction: a.three_d_correction.unwrap_or(true),
        section_frequencies,
        refine_resonances: a.refine_resonances.unwrap_or(true),
        resonant_modes,
        horizontal_modes,
        roll_damping_ratio,
    }
}

/// The speed and heading of the table at `base` (a `[[condition]]` or an
/// `[[operating]]` entry): speed within ±100 kn, heading in [0°, 360°);
/// the condition, or `None` with the problems in `errors`.
pub(in crate::ship) fn speed_and_heading(
    base: &str,
    speed_knots: f64,
    heading_deg: f64,
    errors: &mut Vec<FieldError>,
) -> Option<Condition> {
    let mut ok = true;
    for (field, v, good, expected) in [
        ("speed_knots", speed_knots, speed_knots.abs() <= 100.0, "a speed within ±100 knots"),
        (
            "heading_deg",
            heading_deg,
            (0.0..360.0).contains(&heading_deg),
            "a heading in degrees from 0 (following seas) to below 360 (180 = head seas, 90 = beam seas from starboard)",
        ),
    ] {
        let expected = if v.is_finite() { expected } else { "a finite number" };
        if !(v.is_finite() && good) {
            errors.push(FieldError::new(format!("{base}.{field}"), v, expected));
            ok = false;
        }
    }
    ok.then(|| Condition::from_knots_and_degrees(speed_knots, heading_deg))
}

/// The conditions that pass their checks ([`speed_and_heading`]); each
/// needs the hull.
pub(super) fn conditions(
    tables: &[ConditionTable],
    has_hull: bool,
    p: &mut Problems,
) -> Vec<Condition> {
    let mut conditions = Vec::with_capacity(tables.len());
    for (i, c) in tables.iter().enumerate() {
        let condition = speed_and_heading(
            &format!("condition[{i}]"),
            c.speed_knots,
            c.heading_deg,
            &mut p.0,
        );
        if !has_hull {
            p.push(
                format!("condition[{i}]"),
                "given",
                "a [hull] table: conditions need the hull geometry",
            );
        }
        // The depth is checked against the hull with the route's
        // (ship::depth::check_file_depths).
        conditions.extend(condition.map(|k| k.at_depth(c.water_depth)));
    }
    conditions
}
