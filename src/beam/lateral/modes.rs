//! Dry modes of the free–free lateral beam (docs/theory.md §11): rigid
//! sway, yaw and roll set exactly in the interpolation, flexible coupled
//! horizontal-bending/torsion modes from the banded eigen-solver above them,
//! their kinds, normalisation, generalized masses and modal loads.

use super::assembly::LateralBeam;
use super::element::{LateralElementVector, LateralShapeFunctions};
use super::loads::{loads_inside, nodal_loads, LateralLoads};
use super::properties::LateralProperties;
use crate::beam::banded::SymmetricBanded;
use crate::beam::eigen::BandedGeneralizedEigen;
use crate::error::BeamError;

/// Number of rigid lateral modes (sway, yaw, roll).
pub const RIGID_LATERAL_MODES: usize = 3;

/// Relative size below which a bow value counts as vanishing (normalisation
/// by the largest value instead, as the vertical modes, docs/theory.md §1.4).
const VANISHING_BOW_VALUE: f64 = 1e-6;

/// The role of a lateral mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LateralKind {
    /// Rigid sway, v = 1 m.
    Sway,
    /// Rigid yaw about x_G (bow to port positive).
    Yaw,
    /// Rigid roll, φ = 1 rad, about an axis through the centre of mass.
    Roll,
    /// Flexible, mostly horizontal bending.
    Horizontal {
        /// Sign changes of v (shear-centre lateral displacement) along the
        /// beam: 2 for the two-node mode.
        nodes: usize,
    },
    /// Flexible, mostly torsion.
    Torsional {
        /// Sign changes of φ along the beam: 1 for the first free–free mode.
        nodes: usize,
    },
}

impl LateralKind {
    /// "sway", "yaw", "roll", "horizontal" or "torsional".
    pub fn label(self) -> &'static str {
        match self {
            LateralKind::Sway => "sway",
            LateralKind::Yaw => "yaw",
            LateralKind::Roll => "roll",
            LateralKind::Horizontal { .. } => "horizontal",
            LateralKind::Torsional { .. } => "torsional",
        }
    }

    /// True for sway, yaw and roll.
    pub fn is_rigid(self) -> bool {
        matches!(
            self,
            LateralKind::Sway | LateralKind::Yaw | LateralKind::Roll
        )
    }

    /// True for the flexible modes.
    pub fn is_flexible(self) -> bool {
        !self.is_rigid()
    }
}

/// One lateral dry mode.
#[derive(Debug, Clone, PartialEq)]
pub struct LateralMode {
    /// Index r: 0 sway, 1 yaw, 2 roll, 3… flexible in increasing frequency.
    pub index: usize,
    /// Kind (rigid, horizontal or torsional, with its node count).
    pub kind: LateralKind,
    /// Dry natural circular frequency ω_r, rad/s (0 for rigid modes).
    pub natural_frequency: f64,
    /// Generalized mass a_rr = v_rᵀ M v_r, kg (kg m² for yaw and roll
    /// per rad², with their normalisation).
    pub generalized_mass: f64,
    /// Generalized stiffness k_rr = ω_r² a_rr.
    pub generalized_stiffness: f64,
    /// Share of the strain energy in horizontal bending,
    /// U_b/(U_b + U_t) (0 for rigid modes).
    pub bending_energy_fraction: f64,
    /// True when the bow value (v or φ) vanished and the largest nodal
    /// value was scaled to +1 instead.
    pub normalised_by_maximum: bool,
}

/// The lateral dry modes of one hull girder.
#[derive(Debug, Clone)]
pub struct LateralModes {
    beam: LateralBeam,
    modes: Vec<LateralMode>,
    vectors: Vec<Vec<f64>>,
    eigenvalues: Vec<f64>,
    node_loads: Vec<Vec<LateralLoads>>,
    total_mass: f64,
    x_g: f64,
    roll_axis_offset: f64,
    roll_axis_slope: f64,
    factorisations: usize,
}

impl LateralModes {
    /// Solves the free–free lateral dry-mode problem of `properties` with
    /// about `elements` elements for `flexible_modes` flexible modes.
    pub fn new(
        properties: &LateralProperties,
        elements: usize,
        flexible_modes: usize,
    ) -> Result<Self, BeamError> {
        let d = properties.validate()?;
        let beam = LateralBeam::new(&d, elements);
        let available = beam.dofs().saturating_sub(RIGID_LATERAL_MODES);
        if flexible_modes > available {
            return Err(BeamError::TooManyModes {
                requested: flexible_modes,
                elements: beam.mesh.element_count(),
                available,
            });
        }
        let (k, m) = (&beam.stiffness, &beam.mass);
        let nodes = beam.mesh.nodes();
        let (x_aft, x_fwd) = (nodes[0], nodes[nodes.len() - 1]);

        // Rigid modes, exact in the interpolation (module doc of `lateral`).
        let sway = beam.nodal_vector(|_| 1.0, |_| 0.0, |_| 0.0, |_| 0.0);
        let raw_yaw = beam.nodal_vector(|x| x, |_| 1.0, |_| 0.0, |_| 0.0);
        let total_mass = m.bilinear(&sway, &sway);
        let x_g = m.bilinear(&sway, &raw_yaw) / total_mass;
        let arm = if x_fwd - x_g > 1e-9 * (x_fwd - x_aft) {
            x_fwd - x_g
        } else {
            1.0
        };
        let yaw = beam.nodal_vector(|x| (x - x_g) / arm, |_| 1.0 / arm, |_| 0.0, |_| 0.0);
        let mut roll = beam.nodal_vector(|_| 0.0, |_| 0.0, |_| 1.0, |_| 0.0);
        // Gram–Schmidt in the order sway, yaw, roll (sway ⊥ yaw already).
        for b in [&sway, &yaw] {
            let c = m.bilinear(b, &roll) / m.bilinear(b, b);
            roll.iter_mut().zip(b).for_each(|(r, s)| *r -= c * s);
        }
        let roll_axis_slope = roll[beam.nodes[0].rotation];
        let roll_axis_offset = roll[beam.nodes[0].lateral] - roll_axis_slope * (x_aft - x_g);
        let null: Vec<Vec<f64>> = [&sway, &yaw, &roll]
            .iter()
            .map(|v| {
                let s = m.bilinear(v, v).sqrt();
                v.iter().map(|t| t / s).collect()
            })
            .collect();

        let eig = BandedGeneralizedEigen::new(k, m, &null, flexible_modes)?;

        let mut vectors = vec![sway, yaw, roll];
        let mut kinds = vec![LateralKind::Sway, LateralKind::Yaw, LateralKind::Roll];
        let mut fractions = vec![0.0; RIGID_LATERAL_MODES];
        let mut flags = vec![false; RIGID_LATERAL_MODES];
        let mut eigenvalues = vec![0.0; RIGID_LATERAL_MODES];
        for (v, &lambda) in eig.eigenvectors.iter().zip(&eig.eigenvalues) {
            let (ub, ut) = beam.strain_energies(v);
            let horizontal = ub > ut;
            let shape = if horizontal {
                beam.nodal_lateral(v)
            } else {
                beam.nodal_twist(v)
            };
            let end = shape[shape.len() - 1];
            let largest =
                shape
                    .iter()
                    .copied()
                    .fold(0.0_f64, |a, b| if b.abs() > a.abs() { b } else { a });
            let by_max = end.abs() < VANISHING_BOW_VALUE * largest.abs();
            let s = if by_max { largest } else { end };
            let nodes = crate::beam::modes::zero_crossings(&shape);
            kinds.push(if horizontal {
                LateralKind::Horizontal { nodes }
            } else {
                LateralKind::Torsional { nodes }
            });
            vectors.push(v.iter().map(|t| t / s).collect());
            fractions.push(if ub + ut > 0.0 { ub / (ub + ut) } else { 0.0 });
            flags.push(by_max);
            eigenvalues.push(lambda.max(0.0));
        }
        let modes = (0..vectors.len())
            .map(|r| {
                let a = m.bilinear(&vectors[r], &vectors[r]);
                LateralMode {
                    index: r,
                    kind: kinds[r],
                    natural_frequency: eigenvalues[r].sqrt(),
                    generalized_mass: a,
                    generalized_stiffness: eigenvalues[r] * a,
                    bending_energy_fraction: fractions[r],
                    normalised_by_maximum: flags[r],
                }
            })
            .collect();
        let node_loads = vectors
            .iter()
            .zip(&eigenvalues)
            .map(|(v, &lambda)| nodal_loads(&beam, v, lambda))
            .collect();
        Ok(Self {
            beam,
            modes,
            vectors,
            eigenvalues,
            node_loads,
            total_mass,
            x_g,
            roll_axis_offset,
            roll_axis_slope,
            factorisations: eig.factorisations,
        })
    }

    /// The modes: 0 sway, 1 yaw, 2 roll, then the flexible modes.
    pub fn modes(&self) -> &[LateralMode] {
        &self.modes
    }

    /// The discretised beam (mesh, elements, DOF map).
    pub fn beam(&self) -> &LateralBeam {
        &self.beam
    }

    /// Assembled global stiffness K.
    pub fn stiffness_matrix(&self) -> &SymmetricBanded {
        &self.beam.stiffness
    }

    /// Assembled global mass M.
    pub fn mass_matrix(&self) -> &SymmetricBanded {
        &self.beam.mass
    }

    /// Global DOF vectors of the modes, in their normalisation.
    pub fn vectors(&self) -> &[Vec<f64>] {
        &self.vectors
    }

    /// v_rᵀ M v_s.
    pub fn mass_product(&self, r: usize, s: usize) -> f64 {
        self.beam.mass.bilinear(&self.vectors[r], &self.vectors[s])
    }

    /// v_rᵀ K v_s.
    pub fn stiffness_product(&self, r: usize, s: usize) -> f64 {
        self.beam
            .stiffness
            .bilinear(&self.vectors[r], &self.vectors[s])
    }

    /// Total mass from the assembled M (distributed plus point masses), kg.
    pub fn total_mass(&self) -> f64 {
        self.total_mass
    }

    /// Centre of gravity x_G from the assembled M, m from the AP.
    pub fn x_g(&self) -> f64 {
        self.x_g
    }

    /// ē: the rigid-roll axis passes at height z_s(x) + ē + κ (x − x_G)
    /// (the mass-weighted mean of e = z_g − z_s, point masses included).
    pub fn roll_axis_offset(&self) -> f64 {
        self.roll_axis_offset
    }

    /// κ: the rigid roll carries a yaw of κ rad per rad of roll (the roll
    /// axis has direction (1, 0, κ)), which makes it M-orthogonal to yaw.
    pub fn roll_axis_slope(&self) -> f64 {
        self.roll_axis_slope
    }

    /// Factorisations of K − σM used by the eigen-solver.
    pub fn factorisations(&self) -> usize {
        self.factorisations
    }

    /// v_r − (z − z_s(x)) φ_r: the y-displacement of the point at height z
    /// of the section at x.
    pub fn lateral_displacement_at(&self, r: usize, x: f64, z: f64) -> f64 {
        let (e, xi, a) = self.element_state(r, x);
        let el = &self.beam.elements[e];
        let x = el.x0 + xi * (el.x1 - el.x0);
        let zs = el.data.shear_centre_height.at(x);
        dot(&el.shape.lateral(xi), &a) - (z - zs) * dot(&el.shape.twist(xi), &a)
    }

    /// d/dx of [`Self::lateral_displacement_at`]: v' − (z − z_s) φ' + z_s' φ.
    pub fn lateral_slope_at(&self, r: usize, x: f64, z: f64) -> f64 {
        let (e, xi, a) = self.element_state(r, x);
        let el = &self.beam.elements[e];
        let x = el.x0 + xi * (el.x1 - el.x0);
        let zs = &el.data.shear_centre_height;
        let dzs = (zs.v1 - zs.v0) / (zs.x1 - zs.x0);
        dot(&el.shape.lateral_slope(xi), &a) - (z - zs.at(x)) * dot(&el.shape.twist_rate(xi), &a)
            + dzs * dot(&el.shape.twist(xi), &a)
    }

    /// v_r(x), the lateral displacement of the shear-centre axis.
    pub fn shear_centre_displacement_at(&self, r: usize, x: f64) -> f64 {
        self.interpolate(r, x, |s, xi| s.lateral(xi))
    }

    /// φ_r(x), rad.
    pub fn twist_at(&self, r: usize, x: f64) -> f64 {
        self.interpolate(r, x, |s, xi| s.twist(xi))
    }

    /// φ_r'(x), rad/m.
    pub fn twist_rate_at(&self, r: usize, x: f64) -> f64 {
        self.interpolate(r, x, |s, xi| s.twist_rate(xi))
    }

    /// θ_r(x), the horizontal bending rotation, rad.
    pub fn bending_rotation_at(&self, r: usize, x: f64) -> f64 {
        self.interpolate(r, x, |s, xi| s.rotation(xi))
    }

    /// The modal loads of mode r at x (`loads.rs`: node means at nodes,
    /// integrated equilibrium inside elements). Zero for rigid modes.
    pub fn modal_loads_at(&self, r: usize, x: f64) -> LateralLoads {
        let (e, xi, a) = self.element_state(r, x);
        let loads = &self.node_loads[r];
        if xi <= 0.0 {
            return loads[e];
        }
        if xi >= 1.0 {
            return loads[e + 1];
        }
        let el = &self.beam.elements[e];
        loads_inside(
            el,
            &a,
            self.eigenvalues[r],
            loads[e],
            loads[e + 1],
            el.x0 + xi * (el.x1 - el.x0),
        )
    }

    /// The modal loads of mode r at every mesh node.
    pub fn nodal_loads(&self, r: usize) -> &[LateralLoads] {
        &self.node_loads[r]
    }

    fn element_state(&self, r: usize, x: f64) -> (usize, f64, LateralElementVector) {
        let (e, xi) = self.beam.mesh.locate(x);
        (e, xi, self.beam.element_dofs(e, &self.vectors[r]))
    }

    fn interpolate(
        &self,
        r: usize,
        x: f64,
        f: impl Fn(&LateralShapeFunctions, f64) -> LateralElementVector,
    ) -> f64 {
        let (e, xi, a) = self.element_state(r, x);
        dot(&f(&self.beam.elements[e].shape, xi), &a)
    }
}

fn dot(n: &LateralElementVector, a: &LateralElementVector) -> f64 {
    n.iter().zip(a).map(|(p, q)| p * q).sum()
}
