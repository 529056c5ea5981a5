//! The ship file as written (TOML), before validation. Field names here are
//! the file format documented in `docs/ship-format.md`; unknown keys are
//! rejected (`deny_unknown_fields`) so that typos cannot be silently ignored.

use serde::Deserialize;

/// The whole ship file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShipFile {
    /// `[ship]`: principal data.
    pub ship: ShipTable,
    /// `[structure]`: beam property distributions.
    pub structure: StructureTable,
    /// `[analysis]`: discretisation settings (optional).
    #[serde(default)]
    pub analysis: AnalysisTable,
    /// `[hull]`: underwater geometry (optional; needed from the section
    /// stage on).
    pub hull: Option<HullTable>,
    /// `[[condition]]`: operating conditions (optional).
    #[serde(default)]
    pub condition: Vec<ConditionTable>,
    /// `[[sea_state]]`: irregular seas (optional).
    #[serde(default)]
    pub sea_state: Vec<SeaStateTable>,
    /// `[fatigue]`: S-N data and section moduli (optional).
    pub fatigue: Option<FatigueTable>,
    /// `[[area]]`: the route's sea areas with their Hs–Tp tables (optional).
    #[serde(default)]
    pub area: Vec<AreaTable>,
    /// `[[operating]]`: the route's speeds and headings (with `[[area]]`).
    #[serde(default)]
    pub operating: Vec<OperatingTable>,
}

/// `[[area]]`: one sea area of the route.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AreaTable {
    /// Name.
    pub name: String,
    /// Fraction of the time at sea spent in the area.
    pub fraction_of_time: f64,
    /// H_s class centres, m.
    pub hs: Vec<f64>,
    /// T_p class centres, s.
    pub tp: Vec<f64>,
    /// Occurrence probabilities, one row per H_s class, one column per T_p
    /// class (or `counts`).
    pub probability: Option<Vec<Vec<f64>>>,
    /// Occurrence counts, normalised (instead of `probability`).
    pub counts: Option<Vec<Vec<f64>>>,
    /// Spectrum family (ittc or jonswap).
    pub spectrum: SpectrumKind,
    /// γ (jonswap only; default 3.3).
    pub gamma: Option<f64>,
    /// s of cos^{2s} spreading (default 0, long-crested).
    pub spreading_exponent: Option<f64>,
    /// Water depth h of the area, m (absent: the run's water).
    pub water_depth: Option<f64>,
}

/// `[[operating]]`: one speed and heading of the route's operating profile.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OperatingTable {
    /// Speed, knots.
    pub speed_knots: f64,
    /// Heading, degrees (180 = head seas).
    pub heading_deg: f64,
    /// Probability within every H_s class the entry applies to.
    pub probability: f64,
    /// Lowest H_s of the classes it applies to, m (default 0).
    pub hs_min: Option<f64>,
    /// H_s the classes it applies to stay below, m (default no limit).
    pub hs_max: Option<f64>,
}

/// Spectrum family names of `sea_state[].spectrum` (case-insensitive;
/// `_` or a space for `-`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpectrumKind {
    /// One-parameter Pierson–Moskowitz.
    PiersonMoskowitz,
    /// Two-parameter ITTC / Bretschneider.
    Ittc,
    /// JONSWAP.
    Jonswap,
}

/// `[[sea_state]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeaStateTable {
    /// Name.
    pub name: String,
    /// Spectrum family.
    pub spectrum: SpectrumKind,
    /// H_s, m.
    pub significant_height: f64,
    /// T_p, s.
    pub peak_period: Option<f64>,
    /// T_z, s (ittc only).
    pub zero_crossing_period: Option<f64>,
    /// γ (jonswap only; default 3.3).
    pub gamma: Option<f64>,
    /// s of cos^{2s} spreading (default 0, long-crested).
    pub spreading_exponent: Option<f64>,
    /// Duration for extremes, hours (default 3).
    pub duration_hours: Option<f64>,
}

/// `[fatigue]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FatigueTable {
    /// Section modulus at midship, m³.
    pub section_modulus: f64,
    /// Stress concentration factor (default 1).
    pub stress_concentration: Option<f64>,
    /// `[fatigue.sn_curve]`.
    pub sn_curve: SnCurveTable,
    /// `[[fatigue.location]]`: further places.
    #[serde(default)]
    pub location: Vec<FatigueLocationTable>,
    /// Design life, years (needed with `[[area]]`).
    pub design_life_years: Option<f64>,
    /// Fraction of the calendar year at sea (needed with `[[area]]`).
    pub time_at_sea_fraction: Option<f64>,
}

/// `[fatigue.sn_curve]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SnCurveTable {
    /// Slope m.
    pub m: f64,
    /// log10 a, S in MPa.
    pub log_a: f64,
    /// Cycles at the knee.
    pub knee_cycles: Option<f64>,
    /// Slope below the knee (default m + 2).
    pub m_after_knee: Option<f64>,
}

/// `[[fatigue.location]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FatigueLocationTable {
    /// Name.
    pub name: String,
    /// x, m from the AP.
    pub x: f64,
    /// Section modulus, m³.
    pub section_modulus: f64,
    /// Transverse position y of the point, m (to port +; default 0).
    pub y: Option<f64>,
    /// Horizontal section modulus I_z/|y| at the point, m³.
    pub horizontal_section_modulus: Option<f64>,
    /// Sectorial coordinate ω of the point (about the shear centre), m².
    pub sectorial_coordinate: Option<f64>,
    /// Warping constant I_w of the section, m⁶.
    pub warping_constant: Option<f64>,
}

/// `[[condition]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConditionTable {
    /// Ship speed, knots (negative: sailing astern).
    pub speed_knots: f64,
    /// Wave heading β, degrees (180 head seas).
    pub heading_deg: f64,
    /// Water depth h of the condition, m (absent: the run's water).
    pub water_depth: Option<f64>,
}

/// `[analysis.frequencies]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrequencyTable {
    /// Lowest wave frequency ω₀, rad/s.
    pub min: f64,
    /// Highest wave frequency ω₀, rad/s.
    pub max: f64,
    /// Number of frequencies.
    pub count: usize,
}

/// How the hull stations are given (case-insensitive).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HullForm {
    /// `[[hull.station]]` offsets.
    #[default]
    Offsets,
    /// Rectangular sections of `beam`, `stations` equally spaced.
    Box,
    /// Wigley hull y = B/2 (1 − (2ξ)²)(1 − (z/T)²).
    Wigley,
}

/// `[hull]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HullTable {
    /// Even-keel draft T, m above the baseline.
    pub draft: f64,
    /// "offsets" (default), "box" or "wigley".
    #[serde(default)]
    pub form: HullForm,
    /// Beam B, m (parametric forms).
    pub beam: Option<f64>,
    /// Number of stations (parametric forms).
    pub stations: Option<usize>,
    /// `[[hull.station]]` (offsets form).
    #[serde(default)]
    pub station: Vec<StationTable>,
}

/// `[[hull.station]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StationTable {
    /// Position, m from the AP.
    pub x: f64,
    /// Half-breadth points [y, z] from the keel upward; z from the
    /// baseline, m.
    pub offsets: Vec<[f64; 2]>,
}

/// `[ship]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShipTable {
    /// Ship name.
    pub name: String,
    /// Length between perpendiculars L_pp, m.
    pub length_pp: f64,
    /// Water density ρ, kg/m³.
    pub water_density: f64,
    /// Gravitational acceleration g, m/s² (default 9.81).
    pub gravity: Option<f64>,
}

/// `[structure]`: piecewise-linear distributions between stations.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StructureTable {
    /// Stations, m from the AP, non-decreasing; a repeated x is a step.
    pub x: Vec<f64>,
    /// m(x), kg/m.
    pub mass_per_length: Vec<f64>,
    /// I_y(x), kg m.
    pub rotary_inertia_per_length: Vec<f64>,
    /// EI(x), N m².
    pub bending_stiffness: Vec<f64>,
    /// kGA(x), N.
    pub shear_stiffness: Vec<f64>,
    /// `[[structure.point_mass]]`.
    #[serde(default)]
    pub point_mass: Vec<PointMassTable>,
    /// `[structure.damping]`.
    #[serde(default)]
    pub damping: DampingTable,
    /// `[structure.horizontal]`: horizontal bending and torsion (optional).
    pub horizontal: Option<HorizontalTable>,
}

/// `[structure.horizontal]`: the girder's horizontal bending and torsion on
/// the structure stations (docs/ship-format.md).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HorizontalTable {
    /// EI_z(x), N m².
    pub bending_stiffness: Vec<f64>,
    /// kGA_y(x), N.
    pub shear_stiffness: Vec<f64>,
    /// GJ(x), N m².
    pub torsional_stiffness: Vec<f64>,
    /// EI_w(x), N m⁴ (default 0: St Venant torsion only).
    pub warping_stiffness: Option<Vec<f64>>,
    /// i_x(x) about the slice's centre of mass, kg m.
    pub roll_inertia_per_length: Vec<f64>,
    /// I_z(x), kg m (default: the vertical rotary inertia I_y).
    pub rotary_inertia_per_length: Option<Vec<f64>>,
    /// z_g above the baseline, m: one value or one per station.
    pub centre_of_mass_height: ScalarOrList,
    /// z_s above the baseline, m: one value or one per station.
    pub shear_centre_height: ScalarOrList,
}

/// `[[structure.point_mass]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointMassTable {
    /// Position, m from the AP.
    pub x: f64,
    /// Mass, kg.
    pub mass: f64,
    /// Rotary inertia about the y axis, kg m² (default 0).
    #[serde(default)]
    pub rotary_inertia: f64,
    /// Height of its centre of mass above the baseline, m (default: the
    /// girder's `centre_of_mass_height` there; horizontal problem only).
    pub height: Option<f64>,
    /// Roll inertia about its own centre of mass, kg m² (default 0).
    #[serde(default)]
    pub roll_inertia: f64,
    /// Rotary inertia about the vertical axis, kg m² (default:
    /// `rotary_inertia`).
    pub yaw_inertia: Option<f64>,
}

/// `[structure.damping]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DampingTable {
    /// ζ_r: one value for all flexible modes, or one per flexible mode.
    pub modal_damping_ratio: Option<ScalarOrList>,
}

/// A number or a list of numbers.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum ScalarOrList {
    /// One value for all.
    One(f64),
    /// One value each.
    Many(Vec<f64>),
}

/// `[analysis]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AnalysisTable {
    /// Number of beam finite elements (default 100).
    pub elements: Option<usize>,
    /// Number of flexible dry modes (default 6).
    pub flexible_modes: Option<usize>,
    /// Wave-frequency grid for the hydrodynamic sweep.
    pub frequencies: Option<FrequencyTable>,
    /// Largest accepted relative imbalance of mass against displacement and
    /// of x_G against x_B (as a fraction of L_pp); default 0.01.
    pub equilibrium_tolerance: Option<f64>,
    /// Apply the 3-D correction J_n to the flexible-mode added mass
    /// (default true).
    pub three_d_correction: Option<bool>,
    /// Number of encounter frequencies on which the sections are solved
    /// (default 32).
    pub section_frequencies: Option<usize>,
    /// Refine the frequency grid around the wet resonances (default true).
    pub refine_resonances: Option<bool>,
    /// Flexible modes whose wet resonances the default grid covers
    /// (default 2: the 2- and 3-node).
    pub resonant_modes: Option<usize>,
    /// Probability per cycle of the long-term extremes (default 1e-8).
    pub long_term_probability: Option<f64>,
    /// Flexible horizontal/torsional dry modes (default 6).
    pub horizontal_modes: Option<usize>,
    /// Viscous roll damping as a fraction of critical of the rigid roll
    /// (default 0.05).
    pub roll_damping_ratio: Option<f64>,
}

/// A keyword field read as a string and matched by
/// [`super::messages::keyword`].
fn keyword<'de, D: serde::Deserializer<'de>, T: Copy>(
    d: D,
    choices: &[(&str, T)],
    what: &str,
) -> Result<T, D::Error> {
    let given = String::deserialize(d)?;
    super::messages::keyword(&given, choices, what).map_err(serde::de::Error::custom)
}

impl<'de> Deserialize<'de> for SpectrumKind {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        keyword(
            d,
            &[
                ("jonswap", SpectrumKind::Jonswap),
                ("ittc", SpectrumKind::Ittc),
                ("pierson-moskowitz", SpectrumKind::PiersonMoskowitz),
            ],
            "spectrum",
        )
    }
}

impl<'de> Deserialize<'de> for HullForm {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        keyword(
            d,
            &[
                ("offsets", HullForm::Offsets),
                ("box", HullForm::Box),
                ("wigley", HullForm::Wigley),
            ],
            "hull form",
        )
    }
}
