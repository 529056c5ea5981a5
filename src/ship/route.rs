//! The route of the ship file (`[[area]]`, `[[operating]]`, with
//! `[fatigue].design_life_years`, `[fatigue].time_at_sea_fraction` and
//! `analysis.long_term_probability`), validated: sea areas with their
//! H_s–T_p occurrence tables and the speeds and headings sailed in each
//! H_s class (docs/theory.md §9.11).

use super::file::{AreaTable, FatigueTable, OperatingTable, SpectrumKind};
use super::{Condition, SeaState, SpectrumShape};
use crate::error::FieldError;

/// Default probability per cycle of the long-term extremes.
pub const DEFAULT_LONG_TERM_PROBABILITY: f64 = 1e-8;
/// How far an occurrence table or the areas' time fractions may sum from 1.
pub const PROBABILITY_SUM_TOLERANCE: f64 = 1e-3;
/// Largest H_s/λ_p of an occupied class: the breaking limit 1/7.
pub const MAX_STEEPNESS: f64 = 1.0 / 7.0;
/// Hours in a year (365.25 days).
pub const HOURS_PER_YEAR: f64 = 8766.0;

/// One H_s–T_p class of an area's occurrence table.
#[derive(Debug, Clone, PartialEq)]
pub struct Cell {
    /// Probability of occurrence within the area.
    pub probability: f64,
    /// The class's sea state (H_s and T_p at the class centre, the area's
    /// spectrum and spreading; duration one hour).
    pub sea: SeaState,
}

/// One sea area of the route.
#[derive(Debug, Clone, PartialEq)]
pub struct Area {
    /// Name.
    pub name: String,
    /// Fraction of the time at sea spent here (the areas sum to 1).
    pub fraction_of_time: f64,
    /// H_s class centres, m.
    pub hs: Vec<f64>,
    /// T_p class centres, s.
    pub tp: Vec<f64>,
    /// The classes of non-zero probability, with their row and column.
    pub cells: Vec<(usize, usize, Cell)>,
    /// Water depth h, m, as given; None: the run's water
    /// ([`crate::ship::Ship::depth_of_area`]).
    pub water_depth: Option<f64>,
}

/// One entry of the operating profile.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Operating {
    /// Speed and heading.
    pub condition: Condition,
    /// Probability within every H_s class in [hs_min, hs_max).
    pub probability: f64,
    /// H_s range of the classes it applies to, m.
    pub hs_range: (f64, f64),
}

/// The route: areas, operating profile, time at sea and design life.
#[derive(Debug, Clone, PartialEq)]
pub struct Route {
    /// Sea areas.
    pub areas: Vec<Area>,
    /// Operating profile.
    pub operating: Vec<Operating>,
    /// Fraction of the calendar year at sea.
    pub time_at_sea_fraction: f64,
    /// Design life, years.
    pub design_life_years: f64,
    /// Probability per cycle of the long-term extremes.
    pub probability_per_cycle: f64,
}

impl Route {
    /// Hours at sea per year.
    pub fn hours_at_sea_per_year(&self) -> f64 {
        HOURS_PER_YEAR * self.time_at_sea_fraction
    }

    /// The operating entries (index, probability) that apply to H_s.
    pub fn operating_at(&self, hs: f64) -> impl Iterator<Item = (usize, f64)> + '_ {
        self.operating
            .iter()
            .enumerate()
            .filter(move |(_, o)| hs >= o.hs_range.0 && hs < o.hs_range.1)
            .map(|(i, o)| (i, o.probability))
    }

    /// Every cell's sea state (for the wave band and the spreading
    /// directions of the plan).
    pub fn sea_states(&self) -> impl Iterator<Item = &SeaState> {
        self.areas
            .iter()
            .flat_map(|a| a.cells.iter().map(|(_, _, c)| &c.sea))
    }

    /// Every distinct operating condition.
    pub fn conditions(&self) -> Vec<Condition> {
        let mut out: Vec<Condition> = Vec::new();
        for o in &self.operating {
            if !out.contains(&o.condition) {
                out.push(o.condition);
            }
        }
        out
    }
}

/// Validates the route; `None` without `[[area]]` or with problems (in
/// `errors`).
pub(super) fn route(
    areas: &[AreaTable],
    operating: &[OperatingTable],
    fatigue: Option<&FatigueTable>,
    long_term_probability: Option<f64>,
    has_hull: bool,
    gravity: f64,
    errors: &mut Vec<FieldError>,
) -> Option<Route> {
    let start = errors.len();
    if areas.is_empty() {
        if !operating.is_empty() {
            errors.push(FieldError::new(
                "operating",
                format!("{} entries", operating.len()),
                "[[area]] tables as well: the operating profile belongs to a route",
            ));
        }
        return None;
    }
    if !has_hull {
        errors.push(FieldError::new(
            "area",
            "given",
            "a [hull] table: a route needs the hull geometry",
        ));
    }
    let validated: Vec<Area> = areas
        .iter()
        .enumerate()
        .filter_map(|(i, a)| area(i, a, gravity, errors))
        .collect();
    let total: f64 = areas.iter().map(|a| a.fraction_of_time).sum();
    if (total - 1.0).abs() > PROBABILITY_SUM_TOLERANCE {
        errors.push(FieldError::new(
            "area[].fraction_of_time",
            format!("sum {total}"),
            format!(
                "fractions of the time at sea summing to 1 (within {PROBABILITY_SUM_TOLERANCE})"
            ),
        ));
    }
    let profile = operating_profile(operating, &validated, errors);
    let (life, at_sea) = life_and_time_at_sea(fatigue, errors);
    let probability = long_term_probability.unwrap_or(DEFAULT_LONG_TERM_PROBABILITY);
    if !(probability > 0.0 && probability < 0.1) {
        errors.push(FieldError::new(
            "analysis.long_term_probability",
            probability,
            "a probability per cycle, 0 < q < 0.1 (e.g. 1e-8)",
        ));
    }
    (errors.len() == start).then_some(Route {
        areas: validated,
        operating: profile,
        time_at_sea_fraction: at_sea,
        design_life_years: life,
        probability_per_cycle: probability,
    })
}

/// `fatigue.design_life_years` and `fatigue.time_at_sea_fraction`, both
/// needed by a route.
fn life_and_time_at_sea(
    fatigue: Option<&FatigueTable>,
    errors: &mut Vec<FieldError>,
) -> (f64, f64) {
    let Some(f) = fatigue else {
        errors.push(FieldError::new(
            "fatigue",
            "missing",
            "a [fatigue] table with design_life_years and time_at_sea_fraction: a route's damage and lifetime extremes need them",
        ));
        return (f64::NAN, f64::NAN);
    };
    let mut field = |name: &str, v: Option<f64>, good: &dyn Fn(f64) -> bool, expected: &str| match v
    {
        Some(x) if x.is_finite() && good(x) => x,
        Some(x) => {
            errors.push(FieldError::new(format!("fatigue.{name}"), x, expected));
            f64::NAN
        }
        None => {
            errors.push(FieldError::new(
                format!("fatigue.{name}"),
                "missing",
                format!("{expected} (required with [[area]])"),
            ));
            f64::NAN
        }
    };
    let life = field(
        "design_life_years",
        f.design_life_years,
        &|v| v > 0.0 && v <= 200.0,
        "a design life in years, 0 < L <= 200",
    );
    let at_sea = field(
        "time_at_sea_fraction",
        f.time_at_sea_fraction,
        &|v| v > 0.0 && v <= 1.0,
        "the fraction of the calendar year at sea, 0 < f <= 1 (lakers lay up in winter: about 0.4-0.8)",
    );
    (life, at_sea)
}

/// The problems of one `[[area]]`, under its field path.
struct AreaProblems<'a> {
    base: String,
    errors: &'a mut Vec<FieldError>,
    /// g, m/s² (the file's), for the wavelengths of the steepness check.
    gravity: f64,
}

impl AreaProblems<'_> {
    fn push(&mut self, field: &str, value: String, expected: String) {
        self.errors.push(FieldError::new(
            format!("{}.{field}", self.base),
            value,
            expected,
        ));
    }
}

/// One `[[area]]`.
fn area(i: usize, a: &AreaTable, gravity: f64, errors: &mut Vec<FieldError>) -> Option<Area> {
    let start = errors.len();
    let mut p = AreaProblems {
        base: format!("area[{i}]"),
        errors,
        gravity,
    };
    area_classes(a, &mut p);
    let table = occurrences(a, &mut p);
    let (shape, spreading) = area_spectrum(a, &mut p);
    let (table, sum) = table?;
    if p.errors.len() > start {
        return None;
    }
    let mut cells = Vec::new();
    for (r, row) in table.iter().enumerate() {
        for (c, &v) in row.iter().enumerate() {
            if v > 0.0 {
                cells.push((
                    r,
                    c,
                    Cell {
                        probability: v / sum,
                        sea: SeaState {
                            name: format!("{}: Hs {} m, Tp {} s", a.name, a.hs[r], a.tp[c]),
                            shape,
                            significant_height: a.hs[r],
                            peak_period: a.tp[c],
                            spreading_exponent: spreading,
                            duration: 3600.0,
                        },
                    },
                ));
            }
        }
    }
    Some(Area {
        name: a.name.clone(),
        fraction_of_time: a.fraction_of_time,
        hs: a.hs.clone(),
        tp: a.tp.clone(),
        cells,
        water_depth: a.water_depth,
    })
}

/// The name, time fraction and class centres of an area (its depth is
/// checked against the hull, `ship::depth::check_file_depths`).
fn area_classes(a: &AreaTable, p: &mut AreaProblems) {
    if a.name.trim().is_empty() {
        p.push("name", "\"\"".into(), "a non-empty name".into());
    }
    if !(a.fraction_of_time.is_finite() && (0.0..=1.0).contains(&a.fraction_of_time)) {
        p.push(
            "fraction_of_time",
            a.fraction_of_time.to_string(),
            "a fraction of the time at sea from 0 to 1".into(),
        );
    }
    let increasing = |v: &[f64], lo: f64, hi: f64| {
        !v.is_empty()
            && v.iter().all(|x| x.is_finite() && *x > lo && *x <= hi)
            && v.windows(2).all(|w| w[1] > w[0])
    };
    if !increasing(&a.hs, 0.0, 30.0) {
        p.push(
            "hs",
            format!("{:?}", a.hs),
            "H_s class centres in m, increasing, 0 < Hs <= 30".into(),
        );
    }
    if !increasing(&a.tp, 0.5, 40.0) {
        p.push(
            "tp",
            format!("{:?}", a.tp),
            "T_p class centres in s, increasing, 0.5 < Tp <= 40".into(),
        );
    }
}

/// The occurrence table (probability or counts) with its sum, checked
/// against the classes and the breaking steepness.
fn occurrences<'t>(a: &'t AreaTable, p: &mut AreaProblems) -> Option<(&'t Vec<Vec<f64>>, f64)> {
    let (name, table) = match (&a.probability, &a.counts) {
        (Some(p), None) => ("probability", p),
        (None, Some(c)) => ("counts", c),
        (Some(_), Some(_)) => {
            p.push(
                "counts",
                "given".into(),
                "either probability or counts, not both".into(),
            );
            return None;
        }
        (None, None) => {
            p.push(
                "probability",
                "missing".into(),
                "an occurrence table (probability or counts), one row per hs class".into(),
            );
            return None;
        }
    };
    if table.len() != a.hs.len() || table.iter().any(|r| r.len() != a.tp.len()) {
        p.push(
            name,
            format!(
                "{} rows of {:?} values",
                table.len(),
                table.iter().map(|r| r.len()).collect::<Vec<_>>()
            ),
            format!(
                "{} rows (one per hs class) of {} values (one per tp class)",
                a.hs.len(),
                a.tp.len()
            ),
        );
        return None;
    }
    if table
        .iter()
        .flatten()
        .any(|v| !(v.is_finite() && *v >= 0.0))
    {
        p.push(
            name,
            "negative or non-finite entries".into(),
            "entries >= 0".into(),
        );
        return None;
    }
    let sum: f64 = table.iter().flatten().sum();
    if name == "probability" && (sum - 1.0).abs() > PROBABILITY_SUM_TOLERANCE {
        p.push(
            name,
            format!("sum {sum}"),
            format!("probabilities summing to 1 (within {PROBABILITY_SUM_TOLERANCE}); give counts to have them normalised"),
        );
    }
    if sum <= 0.0 {
        p.push(
            name,
            "all zero".into(),
            "at least one class of non-zero occurrence".into(),
        );
    }
    if !sum.is_finite() {
        p.push(
            name,
            format!("sum {sum}"),
            "occurrences with a finite sum".into(),
        );
    }
    // A sea steeper than the breaking limit is a mistake in the table
    // (units, or rows and columns swapped): H/λ = 1/7 in deep water
    // (λ_p = g T_p²/2π), Miche's tanh(k h)/7 in an area of depth h (λ_p
    // from ω² = g k tanh kh, shorter).
    for (r, row) in table.iter().enumerate() {
        for (c, &v) in row.iter().enumerate() {
            let (hs, tp) = (a.hs[r], a.tp[c]);
            let depth = a.water_depth.filter(|h| h.is_finite() && *h > 0.0);
            let (steepness, limit) = match depth {
                None => (
                    hs / (p.gravity / std::f64::consts::TAU * tp * tp),
                    MAX_STEEPNESS,
                ),
                Some(h) => {
                    let k = crate::water::dispersion::wave_number(
                        std::f64::consts::TAU / tp,
                        p.gravity,
                        h,
                    );
                    (
                        hs * k / std::f64::consts::TAU,
                        MAX_STEEPNESS * (k * h).tanh(),
                    )
                }
            };
            if v > 0.0 && steepness > limit {
                let expected = match depth {
                    None => "seas below the breaking steepness Hs/λp = 1/7 (λp = g Tp²/2π); rows are hs classes, columns tp classes".to_string(),
                    Some(h) => format!("seas below the breaking steepness Hs/λp = tanh(kh)/7 = {limit:.3} at the area's depth {h} m (Miche; λp from ω² = g k tanh kh); rows are hs classes, columns tp classes"),
                };
                p.push(
                    name,
                    format!("Hs {hs} m with Tp {tp} s (Hs/λp = {steepness:.3})"),
                    expected,
                );
                return None;
            }
        }
    }
    Some((table, sum))
}

/// The area's spectrum shape and spreading exponent, checked as a sea
/// state's ([`super::seas::spectrum_shape`]); the one-parameter
/// Pierson–Moskowitz spectrum is refused (a table gives T_p).
fn area_spectrum(a: &AreaTable, p: &mut AreaProblems) -> (SpectrumShape, f64) {
    if a.spectrum == SpectrumKind::PiersonMoskowitz {
        p.push(
            "spectrum",
            "\"pierson-moskowitz\"".into(),
            "\"ittc\" or \"jonswap\": a scatter diagram gives H_s and T_p, the one-parameter spectrum takes T_p from H_s".into(),
        );
    }
    let mut c = super::seas::Fields {
        base: p.base.clone(),
        errors: &mut *p.errors,
    };
    let shape =
        super::seas::spectrum_shape(a.spectrum, a.gamma, &mut c).unwrap_or(SpectrumShape::Ittc);
    let spreading = a.spreading_exponent.unwrap_or(0.0);
    c.check_spreading(spreading);
    (shape, spreading)
}

/// The `[[operating]]` entries; every H_s class of every area must be
/// covered by entries whose probabilities sum to 1.
fn operating_profile(
    tables: &[OperatingTable],
    areas: &[Area],
    errors: &mut Vec<FieldError>,
) -> Vec<Operating> {
    if tables.is_empty() {
        errors.push(FieldError::new(
            "operating",
            "missing",
            "[[operating]] entries (speed_knots, heading_deg, probability): the speeds and headings of the route",
        ));
        return Vec::new();
    }
    let start = errors.len();
    let mut out = Vec::with_capacity(tables.len());
    for (i, o) in tables.iter().enumerate() {
        let field = |name: &str| format!("operating[{i}].{name}");
        let condition = super::validate::speed_and_heading(
            &format!("operating[{i}]"),
            o.speed_knots,
            o.heading_deg,
            errors,
        );
        let mut ok = condition.is_some();
        let mut check = |name: &str, v: f64, good: bool, expected: &str| {
            if !(v.is_finite() && good) {
                errors.push(FieldError::new(field(name), v, expected));
                ok = false;
            }
        };
        check(
            "probability",
            o.probability,
            (0.0..=1.0).contains(&o.probability),
            "a probability from 0 to 1",
        );
        let lo = o.hs_min.unwrap_or(0.0);
        let hi = o.hs_max.unwrap_or(f64::INFINITY);
        check(
            "hs_min",
            lo,
            lo >= 0.0,
            "a significant wave height in m, >= 0",
        );
        if hi.is_nan() || hi <= lo {
            errors.push(FieldError::new(
                field("hs_max"),
                hi,
                format!("above hs_min = {lo}"),
            ));
            ok = false;
        }
        if let (true, Some(condition)) = (ok, condition) {
            out.push(Operating {
                condition,
                probability: o.probability,
                hs_range: (lo, hi),
            });
        }
    }
    if errors.len() > start {
        return out;
    }
    for (i, a) in areas.iter().enumerate() {
        for &hs in &a.hs {
            let sum: f64 = out
                .iter()
                .filter(|o| hs >= o.hs_range.0 && hs < o.hs_range.1)
                .map(|o| o.probability)
                .sum();
            if (sum - 1.0).abs() > PROBABILITY_SUM_TOLERANCE {
                errors.push(FieldError::new(
                    "operating[].probability",
                    format!("sum {sum} at Hs = {hs} m of area[{i}]"),
                    format!("probabilities summing to 1 in every Hs class (within {PROBABILITY_SUM_TOLERANCE}) over the entries whose [hs_min, hs_max) holds it"),
                ));
                return out;
            }
        }
    }
    out
}
