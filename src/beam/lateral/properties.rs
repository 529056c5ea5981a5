//! The distributed and concentrated data of the horizontal-bending and
//! torsion beam (docs/theory.md §11), validated into piecewise-linear
//! distributions.
//!
//! Every distribution is piecewise linear between the stations `x`; a
//! station given twice is a step (first value the limit from aft, second
//! from forward), as [`crate::ship::PiecewiseLinear`] (docs/theory.md §2.2).
//! Heights are in the engine's z (up, z = 0 the calm waterline, §1.1).

use crate::error::{BeamError, FieldError};
use crate::ship::PiecewiseLinear;

/// A concentrated mass on the girder for the lateral problem.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LateralPointMass {
    /// Position, m from the AP (on the beam).
    pub x: f64,
    /// Mass, kg (≥ 0).
    pub mass: f64,
    /// Height of its centre of mass, m (engine z).
    pub height: f64,
    /// Roll moment of inertia about the x-parallel axis through its own
    /// centre of mass, kg m² (≥ 0).
    pub roll_inertia: f64,
    /// Yaw (rotary) moment of inertia about the z-parallel axis through its
    /// own centre of mass, kg m² (≥ 0).
    pub yaw_inertia: f64,
}

/// Sectional data of the lateral beam at the stations `x` (all lists of
/// the same length ≥ 2), SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct LateralProperties {
    /// Stations, m from the AP, non-decreasing, x₀ < x_last; a repeated
    /// station is a step.
    pub x: Vec<f64>,
    /// m(x), kg/m (> 0).
    pub mass_per_length: Vec<f64>,
    /// i_x(x), roll (polar) mass moment of inertia per length about the
    /// slice's own centre of mass, kg m (> 0).
    pub roll_inertia_per_length: Vec<f64>,
    /// I_z(x), rotary inertia per length for horizontal bending, kg m (≥ 0).
    pub yaw_rotary_inertia_per_length: Vec<f64>,
    /// EI_z(x), horizontal bending stiffness, N m² (> 0).
    pub horizontal_bending_stiffness: Vec<f64>,
    /// kGA_y(x), horizontal shear stiffness, N (> 0).
    pub horizontal_shear_stiffness: Vec<f64>,
    /// GJ(x), St Venant torsional stiffness, N m² (> 0).
    pub torsional_stiffness: Vec<f64>,
    /// EI_w(x), warping stiffness, N m⁴ (≥ 0; zero for pure St Venant
    /// torsion).
    pub warping_stiffness: Vec<f64>,
    /// z_g(x), height of the slice's centre of mass, m.
    pub mass_centre_height: Vec<f64>,
    /// z_s(x), height of the shear centre, m.
    pub shear_centre_height: Vec<f64>,
    /// Concentrated masses.
    pub point_masses: Vec<LateralPointMass>,
}

/// Validated [`LateralProperties`] as piecewise-linear distributions.
#[derive(Debug, Clone, PartialEq)]
pub struct LateralDistributions {
    /// m(x), kg/m.
    pub mass_per_length: PiecewiseLinear,
    /// i_x(x), kg m.
    pub roll_inertia_per_length: PiecewiseLinear,
    /// I_z(x), kg m.
    pub yaw_rotary_inertia_per_length: PiecewiseLinear,
    /// EI_z(x), N m².
    pub horizontal_bending_stiffness: PiecewiseLinear,
    /// kGA_y(x), N.
    pub horizontal_shear_stiffness: PiecewiseLinear,
    /// GJ(x), N m².
    pub torsional_stiffness: PiecewiseLinear,
    /// EI_w(x), N m⁴.
    pub warping_stiffness: PiecewiseLinear,
    /// z_g(x), m.
    pub mass_centre_height: PiecewiseLinear,
    /// z_s(x), m.
    pub shear_centre_height: PiecewiseLinear,
    /// Concentrated masses, as given.
    pub point_masses: Vec<LateralPointMass>,
}

/// What a distribution's values must satisfy.
#[derive(Clone, Copy)]
enum Sign {
    Positive,
    NonNegative,
    Any,
}

fn invalid(field: impl Into<String>, value: impl std::fmt::Display, expected: &str) -> BeamError {
    BeamError::InvalidProperties(FieldError::new(field, value, expected))
}

impl LateralProperties {
    /// Checks every list and point mass (the first problem found is
    /// returned) and builds the distributions.
    pub fn validate(&self) -> Result<LateralDistributions, BeamError> {
        let x = &self.x;
        if x.len() < 2 {
            return Err(invalid("x", x.len(), "at least two stations"));
        }
        for (i, &xi) in x.iter().enumerate() {
            if !xi.is_finite() {
                return Err(invalid(format!("x[{i}]"), xi, "a finite position"));
            }
            if i > 0 && xi < x[i - 1] {
                return Err(invalid(format!("x[{i}]"), xi, "stations non-decreasing"));
            }
            if i > 1 && xi == x[i - 1] && xi == x[i - 2] {
                return Err(invalid(
                    format!("x[{i}]"),
                    xi,
                    "a station at most twice (a step)",
                ));
            }
        }
        let (start, end) = (x[0], x[x.len() - 1]);
        if end <= start {
            return Err(invalid("x", end, "a last station beyond the first"));
        }
        let dist = |name: &str, v: &[f64], sign: Sign| -> Result<PiecewiseLinear, BeamError> {
            if v.len() != x.len() {
                return Err(invalid(
                    name,
                    format!("{} values", v.len()),
                    "one value per station",
                ));
            }
            for (i, &vi) in v.iter().enumerate() {
                let ok = vi.is_finite()
                    && match sign {
                        Sign::Positive => vi > 0.0,
                        Sign::NonNegative => vi >= 0.0,
                        Sign::Any => true,
                    };
                if !ok {
                    let expected = match sign {
                        Sign::Positive => "a finite positive value",
                        Sign::NonNegative => "a finite value ≥ 0",
                        Sign::Any => "a finite value",
                    };
                    return Err(invalid(format!("{name}[{i}]"), vi, expected));
                }
            }
            Ok(PiecewiseLinear::new(x.clone(), v.to_vec()))
        };
        let d = LateralDistributions {
            mass_per_length: dist("mass_per_length", &self.mass_per_length, Sign::Positive)?,
            roll_inertia_per_length: dist(
                "roll_inertia_per_length",
                &self.roll_inertia_per_length,
                Sign::Positive,
            )?,
            yaw_rotary_inertia_per_length: dist(
                "yaw_rotary_inertia_per_length",
                &self.yaw_rotary_inertia_per_length,
                Sign::NonNegative,
            )?,
            horizontal_bending_stiffness: dist(
                "horizontal_bending_stiffness",
                &self.horizontal_bending_stiffness,
                Sign::Positive,
            )?,
            horizontal_shear_stiffness: dist(
                "horizontal_shear_stiffness",
                &self.horizontal_shear_stiffness,
                Sign::Positive,
            )?,
            torsional_stiffness: dist(
                "torsional_stiffness",
                &self.torsional_stiffness,
                Sign::Positive,
            )?,
            warping_stiffness: dist(
                "warping_stiffness",
                &self.warping_stiffness,
                Sign::NonNegative,
            )?,
            mass_centre_height: dist("mass_centre_height", &self.mass_centre_height, Sign::Any)?,
            shear_centre_height: dist("shear_centre_height", &self.shear_centre_height, Sign::Any)?,
            point_masses: self.point_masses.clone(),
        };
        for (i, p) in self.point_masses.iter().enumerate() {
            let field = |f: &str| format!("point_masses[{i}].{f}");
            if !(p.x.is_finite() && p.x >= start && p.x <= end) {
                return Err(invalid(field("x"), p.x, "a position on the beam"));
            }
            if !p.height.is_finite() {
                return Err(invalid(field("height"), p.height, "a finite height"));
            }
            for (name, v) in [
                ("mass", p.mass),
                ("roll_inertia", p.roll_inertia),
                ("yaw_inertia", p.yaw_inertia),
            ] {
                if !(v.is_finite() && v >= 0.0) {
                    return Err(invalid(field(name), v, "a finite value ≥ 0"));
                }
            }
        }
        Ok(d)
    }

    /// A uniform beam of length `length` from x = 0 with the given sectional
    /// values (m, i_x, I_z, EI_z, kGA_y, GJ, EI_w, z_g, z_s) and no point
    /// masses.
    #[allow(clippy::too_many_arguments)]
    pub fn uniform(
        length: f64,
        mass_per_length: f64,
        roll_inertia_per_length: f64,
        yaw_rotary_inertia_per_length: f64,
        horizontal_bending_stiffness: f64,
        horizontal_shear_stiffness: f64,
        torsional_stiffness: f64,
        warping_stiffness: f64,
        mass_centre_height: f64,
        shear_centre_height: f64,
    ) -> Self {
        let two = |v: f64| vec![v, v];
        Self {
            x: vec![0.0, length],
            mass_per_length: two(mass_per_length),
            roll_inertia_per_length: two(roll_inertia_per_length),
            yaw_rotary_inertia_per_length: two(yaw_rotary_inertia_per_length),
            horizontal_bending_stiffness: two(horizontal_bending_stiffness),
            horizontal_shear_stiffness: two(horizontal_shear_stiffness),
            torsional_stiffness: two(torsional_stiffness),
            warping_stiffness: two(warping_stiffness),
            mass_centre_height: two(mass_centre_height),
            shear_centre_height: two(shear_centre_height),
            point_masses: Vec::new(),
        }
    }
}

impl LateralDistributions {
    /// Aft end of the beam, m from the AP.
    pub fn start(&self) -> f64 {
        self.mass_per_length.start()
    }

    /// Forward end of the beam, m from the AP.
    pub fn end(&self) -> f64 {
        self.mass_per_length.end()
    }

    /// Stations (shared by every distribution).
    pub fn stations(&self) -> &[f64] {
        self.mass_per_length.stations()
    }
}
