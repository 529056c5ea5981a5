//! The hull girder's horizontal bending and torsion as validated from
//! `[structure.horizontal]` (docs/ship-format.md; docs/theory.md §11.1).
//! Heights are above the baseline, as in the file; the later stages refer
//! them to the waterline with the draft.

use super::PiecewiseLinear;

/// Horizontal-bending and torsional properties on the structure stations.
#[derive(Debug, Clone)]
pub struct HorizontalStructure {
    /// EI_z(x), N m².
    pub bending_stiffness: PiecewiseLinear,
    /// kGA_y(x), N.
    pub shear_stiffness: PiecewiseLinear,
    /// GJ(x), N m².
    pub torsional_stiffness: PiecewiseLinear,
    /// EI_w(x), N m⁴ (zero: St Venant torsion only).
    pub warping_stiffness: PiecewiseLinear,
    /// i_x(x), roll inertia per length about the slice's centre of mass,
    /// kg m.
    pub roll_inertia_per_length: PiecewiseLinear,
    /// I_z(x), rotary inertia per length of horizontal bending, kg m.
    pub rotary_inertia_per_length: PiecewiseLinear,
    /// z_g(x), centre of mass above the baseline, m.
    pub centre_of_mass_height: PiecewiseLinear,
    /// z_s(x), shear centre above the baseline, m.
    pub shear_centre_height: PiecewiseLinear,
    /// The point masses' heights and inertias, in the order of
    /// `Structure::point_masses`.
    pub point_masses: Vec<HorizontalPointMass>,
}

/// What the horizontal problem needs of a point mass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HorizontalPointMass {
    /// Height of its centre of mass above the baseline, m.
    pub height: f64,
    /// Roll inertia about its own centre of mass, kg m².
    pub roll_inertia: f64,
    /// Rotary inertia about the vertical axis, kg m².
    pub yaw_inertia: f64,
}
