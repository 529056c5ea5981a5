//! Parsing (with field paths in messages) and validation of a ship file,
//! table by table: `[ship]` here, `[structure]` in [`structure`],
//! `[analysis]` and `[[condition]]` in [`analysis`], `[hull]` in
//! [`super::hull`], `[[sea_state]]` and `[fatigue]` in [`super::seas`];
//! then the checks across fields ([`super::plausibility`]) and the
//! equilibrium.

mod analysis;
mod horizontal;
mod structure;

pub(super) use analysis::speed_and_heading;

use super::file::{ShipFile, ShipTable};
use super::{Hull, PiecewiseLinear, Ship, Structure, DEFAULT_GRAVITY};
use crate::error::{FieldError, InputError};
use std::path::Path;

/// Largest element count accepted (memory and run time stay modest).
const MAX_ELEMENTS: usize = 20_000;

/// Parses TOML into the raw file structure; syntax, type, missing-field and
/// unknown-key errors come back with the line and the dotted field path.
pub(super) fn parse(text: &str, file: &Path) -> Result<ShipFile, InputError> {
    use super::messages;
    if messages::is_empty_document(text) {
        return Err(InputError::Empty {
            file: file.to_path_buf(),
        });
    }
    let line_of = |e: &toml::de::Error| {
        e.span()
            .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1)
            .unwrap_or(0)
    };
    let syntax = |e: &toml::de::Error, field: String, message: String| InputError::Syntax {
        file: file.to_path_buf(),
        line: line_of(e),
        field,
        message,
    };
    let de = toml::Deserializer::parse(text).map_err(|e| {
        let (field, message) = match (e.message().trim(), e.span()) {
            ("duplicate key", Some(span)) => messages::duplicate_key(text, span),
            (m, _) => ("(document)".into(), m.to_string()),
        };
        syntax(&e, field, message)
    })?;
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let mut field = if path == "." || path.is_empty() {
            String::new()
        } else {
            path
        };
        let raw = e.inner().message().trim().to_string();
        // "missing field `x`" names the table; name the field itself.
        if let Some(name) = raw
            .strip_prefix("missing field `")
            .and_then(|rest| rest.split('`').next())
        {
            field = if field.is_empty() {
                name.to_string()
            } else {
                format!("{field}.{name}")
            };
        }
        if field.is_empty() {
            field = "(document)".to_string();
        }
        let message = messages::wrong_type(&field, &raw)
            .or_else(|| messages::unknown_field(&raw))
            .unwrap_or(raw);
        syntax(e.inner(), field, message)
    })
}

/// Largest number of flexible modes accepted.
const MAX_FLEXIBLE_MODES: usize = 200;

/// Element count within [1, MAX_ELEMENTS].
pub(super) fn check_elements(elements: usize, field: &str) -> Result<(), FieldError> {
    if (1..=MAX_ELEMENTS).contains(&elements) {
        Ok(())
    } else {
        Err(FieldError::new(
            field,
            elements,
            format!("a number of elements from 1 to {MAX_ELEMENTS}"),
        ))
    }
}

/// Flexible-mode count within [1, MAX_FLEXIBLE_MODES].
pub(super) fn check_flexible_modes(modes: usize, field: &str) -> Result<(), FieldError> {
    if (1..=MAX_FLEXIBLE_MODES).contains(&modes) {
        Ok(())
    } else {
        Err(FieldError::new(
            field,
            modes,
            format!("a number of flexible modes from 1 to {MAX_FLEXIBLE_MODES}"),
        ))
    }
}

/// Collects independent problems, then fails once with all of them.
#[derive(Default)]
struct Problems(pub(super) Vec<FieldError>);

impl Problems {
    fn push(&mut self, field: impl Into<String>, value: impl std::fmt::Display, expected: &str) {
        self.0.push(FieldError::new(field, value, expected));
    }

    /// Checks `value` is finite and satisfies `ok`; records a problem if not.
    fn check(&mut self, field: &str, value: f64, ok: impl Fn(f64) -> bool, expected: &str) -> bool {
        if !value.is_finite() {
            self.push(field, value, "a finite number");
            false
        } else if !ok(value) {
            self.push(field, value, expected);
            false
        } else {
            true
        }
    }
}

/// Checks every table of `raw` (collecting every independent problem),
/// then the plausibility across fields and the equilibrium; the ship, or
/// every problem found, naming `file`.
pub(super) fn validate(raw: ShipFile, file: &Path) -> Result<Ship, InputError> {
    let mut p = Problems::default();
    let s = &raw.ship;
    let (length_ok, gravity) = ship_table(s, &mut p);
    let st = &raw.structure;
    let stations = structure::stations(st, s.length_pp, length_ok, &mut p);
    let values_ok = structure::distributions(st, &mut p);
    let point_masses = structure::point_masses(st, &stations, &mut p);
    let analysis = analysis::analysis(&raw.analysis, &mut p);
    let damping = structure::damping(st, analysis.flexible_modes, &mut p);
    let horizontal = horizontal::horizontal(st, &mut p);
    if stations.shape_ok && stations.valid && values_ok {
        structure::total_mass(st, &point_masses, &mut p);
    }
    let hull = raw
        .hull
        .as_ref()
        .and_then(|h| super::hull::validate(h, s.length_pp, &mut p.0));
    if let Some(h) = &hull {
        hull_on_girder(h, &stations, &mut p);
    }
    let conditions = analysis::conditions(&raw.condition, raw.hull.is_some(), &mut p);
    let sea_states = super::seas::sea_states(&raw.sea_state, gravity, &mut p.0);
    if !raw.sea_state.is_empty() && raw.hull.is_none() {
        p.push(
            "sea_state",
            "given",
            "a [hull] table: sea states need the hull geometry",
        );
    }
    let fatigue = raw.fatigue.as_ref().and_then(|f| {
        super::seas::fatigue(
            f,
            0.5 * s.length_pp,
            stations.span_or_everywhere(),
            &mut p.0,
        )
    });
    let route = super::route::route(
        &raw.area,
        &raw.operating,
        raw.fatigue.as_ref(),
        raw.analysis.long_term_probability,
        raw.hull.is_some(),
        gravity,
        &mut p.0,
    );
    // The depths of the conditions and areas against the hull.
    let (depth_errors, depth_warnings) =
        super::depth::check_file_depths(hull.as_ref(), &raw.condition, &raw.area);
    p.0.extend(depth_errors);
    if !p.0.is_empty() {
        return Err(InputError::Invalid {
            file: file.to_path_buf(),
            errors: p.0,
        });
    }

    let dist = |v: &Vec<f64>| PiecewiseLinear::new(st.x.clone(), v.clone());
    let ship = Ship {
        file: file.to_path_buf(),
        name: s.name.clone(),
        length_pp: s.length_pp,
        water: crate::water::Water::deep(s.water_density, gravity),
        structure: Structure {
            mass_per_length: dist(&st.mass_per_length),
            rotary_inertia_per_length: dist(&st.rotary_inertia_per_length),
            bending_stiffness: dist(&st.bending_stiffness),
            shear_stiffness: dist(&st.shear_stiffness),
            point_masses,
            damping,
            horizontal,
        },
        analysis,
        hull,
        conditions,
        sea_states,
        fatigue,
        route,
        warnings: Vec::new(),
    };
    let (errors, mut warnings) = super::plausibility::check(&ship);
    warnings.extend(depth_warnings);
    if !errors.is_empty() {
        return Err(InputError::Invalid {
            file: file.to_path_buf(),
            errors,
        });
    }
    check_equilibrium(&ship)?;
    check_metacentric_height(&ship)?;
    Ok(Ship { warnings, ..ship })
}

/// The `[ship]` table: a name, a positive length, a plausible density and
/// gravity. Returns whether the length is valid, and the gravity.
fn ship_table(s: &ShipTable, p: &mut Problems) -> (bool, f64) {
    if s.name.trim().is_empty() {
        p.push("ship.name", "\"\"", "a non-empty name");
    }
    let length_ok = p.check(
        "ship.length_pp",
        s.length_pp,
        |v| v > 0.0,
        "a positive length in m",
    );
    p.check(
        "ship.water_density",
        s.water_density,
        |v| (500.0..=2000.0).contains(&v),
        "a density in kg/m3 between 500 and 2000 (fresh water 1000, sea water 1025)",
    );
    let gravity = s.gravity.unwrap_or(DEFAULT_GRAVITY);
    p.check(
        "ship.gravity",
        gravity,
        |v| (1.0..=30.0).contains(&v),
        "an acceleration in m/s2 between 1 and 30",
    );
    (length_ok, gravity)
}

/// The hull must lie on the girder: wetted stations outside the structure
/// would carry loads that no beam element receives.
fn hull_on_girder(hull: &Hull, stations: &structure::Stations, p: &mut Problems) {
    let (x0, x1) = stations.span;
    for (i, station) in hull.stations.iter().enumerate() {
        if station.area() > 0.0 && !stations.contains(station.x) {
            p.push(
                format!("hull.station[{i}].x"),
                station.x,
                &format!(
                    "a wetted station on the hull girder, inside the structure stations [{x0}, {x1}] m"
                ),
            );
        }
    }
}

/// docs/theory.md §7: ∫ m dx = ρ∇ and x_G = x_B within the file's tolerance.
fn check_equilibrium(ship: &Ship) -> Result<(), InputError> {
    let Some(e) = ship.equilibrium() else {
        return Ok(());
    };
    let tol = ship.analysis.equilibrium_tolerance;
    let mut errors = Vec::new();
    let balance = ship
        .balancing_mass()
        .map_or(String::new(), |b| format!("; {b}"));
    if e.mass_imbalance.abs() > tol {
        errors.push(FieldError::new(
            "structure.mass_per_length",
            format!(
                "total mass {:.6e} kg against displacement rho*V = {:.6e} kg ({:+.3} %)",
                e.mass,
                e.displacement,
                100.0 * e.mass_imbalance
            ),
            format!(
                "mass equal to the displacement within analysis.equilibrium_tolerance = {tol}{}{balance}",
                super::plausibility::equilibrium_hint(e.mass, e.displacement)
            ),
        ));
    }
    if e.trim_imbalance.abs() > tol {
        errors.push(FieldError::new(
            "structure.mass_per_length",
            format!(
                "x_G = {:.4} m against x_B = {:.4} m ({:+.3} % of L_pp)",
                e.centre_of_gravity,
                e.centre_of_buoyancy,
                100.0 * e.trim_imbalance
            ),
            format!("x_G = x_B within analysis.equilibrium_tolerance = {tol} of L_pp{balance}"),
        ));
    }
    if errors.is_empty() {
        Ok(())
    } else {
        Err(InputError::Invalid {
            file: ship.file.clone(),
            errors,
        })
    }
}

/// docs/theory.md §11.4: with `[structure.horizontal]` the rigid ship must
/// be stable in roll, GM > 0 (a linear roll response of a ship with
/// GM <= 0 has no meaning: it lolls or capsizes).
fn check_metacentric_height(ship: &Ship) -> Result<(), InputError> {
    let Some((gm, km, kg)) = ship.metacentric_height() else {
        return Ok(());
    };
    if gm > 0.0 {
        return Ok(());
    }
    Err(InputError::Invalid {
        file: ship.file.clone(),
        errors: vec![FieldError::new(
            "structure.horizontal.centre_of_mass_height",
            format!("KG = {kg:.3} m against KM = {km:.3} m (GM = {gm:.3} m)"),
            "a centre of mass below the metacentre (GM > 0) for the roll restoring; heights are above the baseline, in m",
        )],
    })
}
