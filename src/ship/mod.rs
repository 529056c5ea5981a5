//! Stage 1a — the ship model: reading and validating a ship file (TOML).
//!
//! The file format is documented field by field in `docs/ship-format.md`.
//! [`Ship::from_file`] reads a file, [`Ship::from_toml`] parses text; both
//! reject unknown keys, and every validation problem is reported with its
//! field path and offending value (several at once where independent).
//!
//! Depends on nothing else in the engine; every later stage takes a
//! validated [`Ship`].

pub mod depth;
mod distribution;
mod file;
mod frequencies;
mod horizontal;
mod hull;
mod messages;
mod plausibility;
mod route;
mod seas;
mod validate;

pub use distribution::{LinearPiece, PiecewiseLinear};
pub use frequencies::FrequencyGrid;
pub use horizontal::{HorizontalPointMass, HorizontalStructure};
pub use hull::{Hull, Station};
pub use plausibility::{Balance, FOOT, STEEL_YOUNGS_MODULUS};
pub use route::{Area, Cell, Operating, Route, DEFAULT_LONG_TERM_PROBABILITY, HOURS_PER_YEAR};
pub use seas::{
    ittc_peak_to_zero_crossing, Fatigue, FatigueLocation, LateralStressPoint, SeaState, SnCurve,
    SpectrumShape,
};

use crate::error::InputError;
use std::path::{Path, PathBuf};

/// Default number of beam finite elements.
pub const DEFAULT_ELEMENTS: usize = 100;
/// Default number of flexible dry modes.
pub const DEFAULT_FLEXIBLE_MODES: usize = 6;
/// Default gravitational acceleration, m/s².
pub const DEFAULT_GRAVITY: f64 = 9.81;
/// Default equilibrium tolerance (fraction).
pub const DEFAULT_EQUILIBRIUM_TOLERANCE: f64 = 0.01;
/// Default number of encounter frequencies of the section solves.
pub const DEFAULT_SECTION_FREQUENCIES: usize = 32;
/// Default viscous roll damping (fraction of critical of the rigid roll).
pub const DEFAULT_ROLL_DAMPING_RATIO: f64 = 0.05;
/// Largest structural damping ratio accepted (a fraction of critical).
pub const MAX_DAMPING_RATIO: f64 = 0.2;

/// A validated ship (SI units throughout, x from the AP).
#[derive(Debug, Clone)]
pub struct Ship {
    /// The file it came from (for messages and output headers).
    pub file: PathBuf,
    /// Ship name.
    pub name: String,
    /// Length between perpendiculars L_pp, m.
    pub length_pp: f64,
    /// The water: density ρ (kg/m³), gravity g (m/s²), depth (deep).
    pub water: crate::water::Water,
    /// Beam properties.
    pub structure: Structure,
    /// Discretisation settings.
    pub analysis: Analysis,
    /// Underwater hull geometry, if the file has `[hull]`.
    pub hull: Option<Hull>,
    /// Operating conditions.
    pub conditions: Vec<Condition>,
    /// Irregular sea states.
    pub sea_states: Vec<SeaState>,
    /// Fatigue data, if given.
    pub fatigue: Option<Fatigue>,
    /// The route (areas, operating profile), if given.
    pub route: Option<Route>,
    /// What is valid but unusual in the file (plausibility checks across
    /// fields), for stderr and the reports.
    pub warnings: Vec<crate::error::FieldError>,
}

/// One operating condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Condition {
    /// U, m/s (1 kn = 1852/3600 m/s).
    pub speed: f64,
    /// β, rad.
    pub heading: f64,
    /// Speed as given, knots.
    pub speed_knots: f64,
    /// Heading as given, degrees.
    pub heading_deg: f64,
    /// Water depth h as given, m; None: the run's water (deep unless
    /// `--water-depth` says otherwise, [`Ship::depth_of`]).
    pub water_depth: Option<f64>,
}

impl Condition {
    /// A condition from knots and degrees.
    pub fn from_knots_and_degrees(speed_knots: f64, heading_deg: f64) -> Condition {
        Condition {
            speed: speed_knots * KNOT,
            heading: heading_deg.to_radians(),
            speed_knots,
            heading_deg,
            water_depth: None,
        }
    }

    /// The same speed and heading in water of depth `water_depth` (m; None:
    /// the run's water).
    pub fn at_depth(self, water_depth: Option<f64>) -> Condition {
        Condition {
            water_depth,
            ..self
        }
    }
}

/// One knot in m/s.
pub const KNOT: f64 = 1852.0 / 3600.0;

/// Mass against displacement and x_G against x_B (docs/theory.md §7).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Equilibrium {
    /// Structural mass (distributed + point), kg.
    pub mass: f64,
    /// ρ∇, kg (∇ by the trapezoidal rule over the stations).
    pub displacement: f64,
    /// x_G, m from the AP.
    pub centre_of_gravity: f64,
    /// x_B, m from the AP.
    pub centre_of_buoyancy: f64,
    /// (mass − ρ∇)/ρ∇.
    pub mass_imbalance: f64,
    /// (x_G − x_B)/L_pp.
    pub trim_imbalance: f64,
}

/// Hull-girder properties as a beam (docs/theory.md §2).
#[derive(Debug, Clone)]
pub struct Structure {
    /// m(x), kg/m.
    pub mass_per_length: PiecewiseLinear,
    /// I_y(x), rotary inertia per unit length, kg m.
    pub rotary_inertia_per_length: PiecewiseLinear,
    /// EI(x), N m².
    pub bending_stiffness: PiecewiseLinear,
    /// kGA(x), N.
    pub shear_stiffness: PiecewiseLinear,
    /// Concentrated masses, lumped at beam nodes.
    pub point_masses: Vec<PointMass>,
    /// Structural damping.
    pub damping: ModalDamping,
    /// Horizontal bending and torsion (`[structure.horizontal]`), if given.
    pub horizontal: Option<HorizontalStructure>,
}

/// A concentrated mass on the hull girder.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointMass {
    /// Position, m from the AP.
    pub x: f64,
    /// Mass, kg.
    pub mass: f64,
    /// Rotary inertia about y, kg m².
    pub rotary_inertia: f64,
}

/// Modal structural damping ratios ζ_r of the flexible modes (docs/theory.md §2,
/// "a modal damping ratio ζ_r per flexible mode").
#[derive(Debug, Clone, PartialEq)]
pub enum ModalDamping {
    /// The same ratio for every flexible mode.
    Uniform(f64),
    /// One ratio per flexible mode, two-node first.
    PerMode(Vec<f64>),
}

impl ModalDamping {
    /// ζ of flexible mode `flexible_index` (0 = two-node). Modes beyond a
    /// list take its last value.
    pub fn ratio(&self, flexible_index: usize) -> f64 {
        match self {
            ModalDamping::Uniform(z) => *z,
            ModalDamping::PerMode(v) => v.get(flexible_index).or(v.last()).copied().unwrap_or(0.0),
        }
    }
}

/// Discretisation settings.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// Number of beam finite elements requested.
    pub elements: usize,
    /// Number of flexible dry modes.
    pub flexible_modes: usize,
    /// Wave-frequency grid ω₀ of the hydrodynamic sweep, if given.
    pub frequencies: Option<FrequencyGrid>,
    /// Largest accepted equilibrium imbalance (fraction).
    pub equilibrium_tolerance: f64,
    /// Apply the 3-D correction J_n to flexible-mode added mass.
    pub three_d_correction: bool,
    /// Encounter frequencies on which the sections are solved.
    pub section_frequencies: usize,
    /// Refine the frequency grid around the wet resonances.
    pub refine_resonances: bool,
    /// Flexible modes (from the 2-node up) whose wet resonances the default
    /// wave-frequency grid covers and a grid of the file is checked for.
    pub resonant_modes: usize,
    /// Number of flexible horizontal/torsional dry modes.
    pub horizontal_modes: usize,
    /// Viscous roll damping, a fraction of critical of the rigid roll
    /// (docs/theory.md §11.4).
    pub roll_damping_ratio: f64,
}

impl Structure {
    /// Aft end of the beam, m from the AP.
    pub fn start(&self) -> f64 {
        self.mass_per_length.start()
    }

    /// Forward end of the beam, m from the AP.
    pub fn end(&self) -> f64 {
        self.mass_per_length.end()
    }

    /// Total mass ∫ m dx + Σ point masses, kg.
    pub fn total_mass(&self) -> f64 {
        self.mass_per_length.integral() + self.point_masses.iter().map(|p| p.mass).sum::<f64>()
    }

    /// Longitudinal centre of gravity x_G, m from the AP.
    pub fn centre_of_gravity(&self) -> f64 {
        let moment = self.mass_per_length.first_moment()
            + self.point_masses.iter().map(|p| p.mass * p.x).sum::<f64>();
        moment / self.total_mass()
    }
}

impl Ship {
    /// Every sea state the run evaluates: the file's `[[sea_state]]` and
    /// the route's H_s–T_p cells (what the wave band and the spreading
    /// directions must cover).
    pub fn spectra(&self) -> Vec<SeaState> {
        let mut all = self.sea_states.clone();
        if let Some(r) = &self.route {
            all.extend(r.sea_states().cloned());
        }
        all
    }

    /// Equilibrium of the structure on the hull, if there is a hull.
    pub fn equilibrium(&self) -> Option<Equilibrium> {
        let hull = self.hull.as_ref()?;
        let volume = hull.displacement_volume();
        let moment: f64 = hull
            .stations
            .windows(2)
            .map(|w| 0.5 * (w[0].x * w[0].area() + w[1].x * w[1].area()) * (w[1].x - w[0].x))
            .sum();
        let (mass, x_g) = (
            self.structure.total_mass(),
            self.structure.centre_of_gravity(),
        );
        let displacement = self.water.density * volume;
        let x_b = moment / volume;
        Some(Equilibrium {
            mass,
            displacement,
            centre_of_gravity: x_g,
            centre_of_buoyancy: x_b,
            mass_imbalance: (mass - displacement) / displacement,
            trim_imbalance: (x_g - x_b) / self.length_pp,
        })
    }

    /// The metacentric height GM of the rigid ship, m (docs/theory.md
    /// §11.4): KM − KG with the metacentre ∫ (B³/12 + A z_B) dx / ∇ above
    /// the waterline (trapezoidal over the hull stations) and the centre of
    /// mass of `[structure.horizontal]`'s heights (exact for the linear
    /// pieces) and the point masses; None without a hull or without
    /// `[structure.horizontal]`. Also (KM, KG) above the baseline.
    pub fn metacentric_height(&self) -> Option<(f64, f64, f64)> {
        let hull = self.hull.as_ref()?;
        let h = self.structure.horizontal.as_ref()?;
        let volume = hull.displacement_volume();
        if volume <= 0.0 {
            return None;
        }
        let km = hull.draft + hull.roll_restoring_moment() / volume;
        let moment: f64 = self
            .structure
            .mass_per_length
            .pieces()
            .zip(h.centre_of_mass_height.pieces())
            .map(|(m, z)| {
                let mid = 0.5 * (m.x0 + m.x1);
                (m.x1 - m.x0) / 6.0 * (m.v0 * z.v0 + 4.0 * m.at(mid) * z.at(mid) + m.v1 * z.v1)
            })
            .sum::<f64>()
            + self
                .structure
                .point_masses
                .iter()
                .zip(&h.point_masses)
                .map(|(p, q)| p.mass * q.height)
                .sum::<f64>();
        let kg = moment / self.structure.total_mass();
        Some((km - kg, km, kg))
    }

    /// The hull, or the error naming the missing `[hull]` table (every
    /// stage from the sections on needs it).
    pub fn hull_or_error(&self) -> Result<&Hull, InputError> {
        self.hull.as_ref().ok_or_else(|| InputError::Invalid {
            file: self.file.clone(),
            errors: vec![crate::error::FieldError::new(
                "hull",
                "missing",
                "a [hull] table (see docs/ship-format.md)",
            )],
        })
    }

    /// Reads and validates a ship file.
    pub fn from_file(path: &Path) -> Result<Ship, InputError> {
        let text = std::fs::read_to_string(path).map_err(|source| InputError::Read {
            file: path.to_path_buf(),
            source,
        })?;
        Ship::from_toml(&text, path)
    }

    /// Replaces the file's analysis settings by command-line values, checked
    /// with the same limits as the file's fields (the error names the
    /// option).
    pub fn override_analysis(
        &mut self,
        elements: Option<usize>,
        flexible_modes: Option<usize>,
    ) -> Result<(), crate::error::FieldError> {
        if let Some(e) = elements {
            validate::check_elements(e, "--elements")?;
            self.analysis.elements = e;
        }
        if let Some(m) = flexible_modes {
            validate::check_flexible_modes(m, "--modes")?;
            self.analysis.flexible_modes = m;
            self.analysis.resonant_modes = self.analysis.resonant_modes.min(m);
        }
        Ok(())
    }

    /// Parses and validates ship-file text; `file` names it in messages.
    pub fn from_toml(text: &str, file: &Path) -> Result<Ship, InputError> {
        let raw = validate::parse(text, file)?;
        validate::validate(raw, file)
    }
}
