//! Dry modes of the free–free hull girder (docs/theory.md §2): rigid heave and
//! pitch about x_G (modes 0, 1) and flexible modes 2, 3, … with their
//! generalized masses a_rr = ∫ (m Z_r² + I_y Θ_r²) dx (M 2-34) and modal
//! loads M_r = −EI Θ_r' (hogging positive), Q_r = kGA Γ_r.
//!
//! Normalisation (docs/theory.md §1): ψ_r = +1 at the forward end of the beam.
//! The pitch shape is ψ₁ = (x − x_G)/(x_F − x_G). A flexible mode whose
//! forward-end deflection vanishes (< 1e-6 of its largest) is scaled to a
//! largest deflection of +1 instead, and flagged.
//!
//! Modal loads are recovered from element equilibrium: the nodal entries of
//! f_e = (K_e − ω² M_e) u_e are (−Q, −EIΘ') at the aft end and (+Q, +EIΘ')
//! at the forward end (virtual work; the internal entries vanish),
//! which is more accurate than differentiating the interpolation; values at
//! a node are the mean of the two adjacent element ends.

use super::assembly::Beam;
use super::eigen::BandedGeneralizedEigen;
use super::element::{ElementVector, ShapeFunctions, ELEMENT_DOFS};
use crate::error::BeamError;
use crate::ship::{Analysis, Structure};
use serde::Serialize;

/// The role of a mode: what every later stage asks of a mode instead of
/// its index (docs/theory.md §1.4). The vertical plane has rigid heave and
/// pitch and the flexible vertical bending modes; horizontal bending and
/// torsion will join here as kinds of their own.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeKind {
    /// Rigid heave (ψ = 1).
    Heave,
    /// Rigid pitch about x_G.
    Pitch,
    /// Flexible vertical bending, the `order`-node mode (2 = two-node).
    VerticalBending {
        /// Nominal number of nodes: 2 for the lowest flexible mode.
        order: usize,
    },
}

impl ModeKind {
    /// The kind of mode `r` of the vertical-plane set: 0 heave, 1 pitch,
    /// r ≥ 2 the r-node vertical bending mode.
    pub fn vertical(r: usize) -> ModeKind {
        match r {
            0 => ModeKind::Heave,
            1 => ModeKind::Pitch,
            order => ModeKind::VerticalBending { order },
        }
    }

    /// True for the rigid-body modes.
    pub fn is_rigid(self) -> bool {
        matches!(self, ModeKind::Heave | ModeKind::Pitch)
    }

    /// True for the flexible modes.
    pub fn is_flexible(self) -> bool {
        !self.is_rigid()
    }

    /// The rank among the flexible modes: 0 for the two-node (None for
    /// rigid modes). Per-flexible-mode inputs (damping ratios) and the
    /// requested resonances count by it.
    pub fn flexible_rank(self) -> Option<usize> {
        match self {
            ModeKind::VerticalBending { order } => Some(order - 2),
            _ => None,
        }
    }

    /// True for the two-node vertical mode (the springing mode).
    pub fn is_two_node(self) -> bool {
        self == ModeKind::VerticalBending { order: 2 }
    }

    /// "heave", "pitch" or "flexible" (the `kind` of the JSON outputs).
    pub fn label(self) -> &'static str {
        match self {
            ModeKind::Heave => "heave",
            ModeKind::Pitch => "pitch",
            ModeKind::VerticalBending { .. } => "flexible",
        }
    }
}

impl Serialize for ModeKind {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.label())
    }
}

/// One dry mode with its shapes at the mesh nodes.
#[derive(Debug, Clone, Serialize)]
pub struct DryMode {
    /// r: 0 heave, 1 pitch, 2 two-node, …
    pub index: usize,
    /// Rigid or flexible.
    pub kind: ModeKind,
    /// Number of zero crossings of the deflection (0 for rigid modes).
    pub nodes: usize,
    /// Dry natural circular frequency ω_r, rad/s.
    pub omega: f64,
    /// ω_r / 2π, Hz.
    pub frequency_hz: f64,
    /// Generalized mass a_rr, kg, for this normalisation.
    pub generalized_mass: f64,
    /// True when ω_r exceeds the lowest local shear cut-off √(kGA/I_y).
    pub above_shear_cutoff: bool,
    /// True when ψ(forward end) ≈ 0 and the largest deflection was scaled to 1.
    pub normalised_by_maximum: bool,
    /// Z_r = ψ_r at the nodes (dimensionless).
    pub deflection: Vec<f64>,
    /// Θ_r at the nodes, rad/m.
    pub rotation: Vec<f64>,
    /// M_r = −EI Θ_r' at the nodes, N m per unit modal coordinate (hogging +).
    pub bending_moment: Vec<f64>,
    /// Q_r = kGA Γ_r at the nodes, N per unit modal coordinate.
    pub shear_force: Vec<f64>,
}

impl DryMode {
    /// "heave", "pitch", or "n-node" (the nominal node count of the kind:
    /// the lowest flexible mode is the 2-node mode).
    pub fn name(&self) -> String {
        match self.kind {
            ModeKind::Heave => "heave".into(),
            ModeKind::Pitch => "pitch".into(),
            ModeKind::VerticalBending { order } => format!("{order}-node"),
        }
    }
}

/// The dry modes of one hull girder.
#[derive(Debug, Clone)]
pub struct DryModes {
    /// The discretised beam (for interpolation of the shapes at any x).
    pub beam: Beam,
    /// Modes 0 (heave), 1 (pitch), 2… (flexible).
    pub modes: Vec<DryMode>,
    /// Global DOF vectors of each mode, in the same normalisation.
    pub vectors: Vec<Vec<f64>>,
    /// Total mass from the assembled mass matrix, kg.
    pub total_mass: f64,
    /// Centre of gravity x_G, m from the AP.
    pub centre_of_gravity: f64,
    /// Lowest local shear cut-off √(kGA/I_y), rad/s (None if I_y ≡ 0).
    pub shear_cutoff: Option<f64>,
    /// Factorisations of K − σM used by the eigen-solver.
    pub factorisations: usize,
}

impl DryModes {
    /// Solves the free–free dry-mode problem with the settings of `analysis`.
    pub fn new(structure: &Structure, analysis: &Analysis) -> Result<DryModes, BeamError> {
        let beam = Beam::new(structure, analysis.elements);
        let n = beam.dofs();
        let available = n.saturating_sub(2);
        if analysis.flexible_modes > available {
            return Err(BeamError::TooManyModes {
                requested: analysis.flexible_modes,
                elements: beam.mesh.element_count(),
                available,
            });
        }
        let (k, m) = (&beam.stiffness, &beam.mass);
        let nodes = beam.mesh.nodes();
        let (x_aft, x_fwd) = (nodes[0], nodes[nodes.len() - 1]);

        // Rigid modes, exact in the element interpolation.
        let heave = beam.nodal_vector(|_| 1.0, |_| 0.0);
        let raw_pitch = beam.nodal_vector(|x| x, |_| 1.0);
        let total_mass = m.bilinear(&heave, &heave);
        let x_g = m.bilinear(&heave, &raw_pitch) / total_mass;
        let arm = if x_fwd - x_g > 1e-9 * (x_fwd - x_aft) {
            x_fwd - x_g
        } else {
            1.0
        };
        let pitch = beam.nodal_vector(|x| (x - x_g) / arm, |_| 1.0 / arm);
        let null: Vec<Vec<f64>> = [&heave, &pitch]
            .iter()
            .map(|v| {
                let s = m.bilinear(v, v).sqrt();
                v.iter().map(|t| t / s).collect()
            })
            .collect();

        let eig = BandedGeneralizedEigen::new(k, m, &null, analysis.flexible_modes)?;
        let shear_cutoff = shear_cutoff(structure);

        let mut vectors = vec![heave, pitch];
        let mut modes = Vec::with_capacity(2 + analysis.flexible_modes);
        let mut flags = vec![false, false];
        for v in &eig.eigenvectors {
            let w = beam.nodal_deflections(v);
            let w_end = w[w.len() - 1];
            let w_max = w
                .iter()
                .copied()
                .fold(0.0_f64, |a, b| if b.abs() > a.abs() { b } else { a });
            let by_max = w_end.abs() < 1e-6 * w_max.abs();
            let s = if by_max { w_max } else { w_end };
            vectors.push(v.iter().map(|t| t / s).collect());
            flags.push(by_max);
        }
        for (r, v) in vectors.iter().enumerate() {
            let kind = ModeKind::vertical(r);
            // The rigid modes come first, then the eigenpairs in order.
            let lambda = kind
                .flexible_rank()
                .map_or(0.0, |f| eig.eigenvalues[f].max(0.0));
            let omega = lambda.sqrt();
            let (bending_moment, shear_force) = modal_loads(&beam, v, lambda);
            let deflection = beam.nodal_deflections(v);
            modes.push(DryMode {
                index: r,
                kind,
                nodes: if kind.is_rigid() {
                    0
                } else {
                    zero_crossings(&deflection)
                },
                omega,
                frequency_hz: omega / (2.0 * std::f64::consts::PI),
                generalized_mass: m.bilinear(v, v),
                above_shear_cutoff: shear_cutoff.is_some_and(|c| omega > c),
                normalised_by_maximum: flags[r],
                rotation: beam.nodal_rotations(v),
                deflection,
                bending_moment,
                shear_force,
            });
        }
        Ok(DryModes {
            beam,
            modes,
            vectors,
            total_mass,
            centre_of_gravity: x_g,
            shear_cutoff,
            factorisations: eig.factorisations,
        })
    }

    /// Index of the first mode of kind `kind`.
    pub fn index_of(&self, kind: ModeKind) -> Option<usize> {
        self.modes.iter().position(|m| m.kind == kind)
    }

    /// Index of the heave mode (always present, first).
    pub fn heave(&self) -> usize {
        self.index_of(ModeKind::Heave).unwrap_or(0)
    }

    /// Index of the pitch mode (always present, second).
    pub fn pitch(&self) -> usize {
        self.index_of(ModeKind::Pitch).unwrap_or(1)
    }

    /// Index of the two-node mode, if any flexible mode was computed.
    pub fn two_node(&self) -> Option<usize> {
        self.modes.iter().position(|m| m.kind.is_two_node())
    }

    /// The flexible modes.
    pub fn flexible(&self) -> impl Iterator<Item = &DryMode> + '_ {
        self.modes.iter().filter(|m| m.kind.is_flexible())
    }

    /// Node positions, m from the AP.
    pub fn x(&self) -> &[f64] {
        self.beam.mesh.nodes()
    }

    /// ψ_r(x) from the finite-element interpolation.
    pub fn deflection_at(&self, r: usize, x: f64) -> f64 {
        self.interpolate(r, x, |s, xi| s.deflection(xi))
    }

    /// dψ_r/dx at x from the finite-element interpolation (includes shear).
    pub fn slope_at(&self, r: usize, x: f64) -> f64 {
        self.interpolate(r, x, |s, xi| s.slope(xi))
    }

    /// Θ_r(x), the bending rotation, from the interpolation.
    pub fn rotation_at(&self, r: usize, x: f64) -> f64 {
        self.interpolate(r, x, |s, xi| s.rotation(xi))
    }

    fn interpolate(
        &self,
        r: usize,
        x: f64,
        f: impl Fn(&ShapeFunctions, f64) -> ElementVector,
    ) -> f64 {
        let (e, xi) = self.beam.mesh.locate(x);
        let u = self.beam.element_dofs(e, &self.vectors[r]);
        let n = f(&self.beam.elements[e].shape, xi);
        n.iter().zip(&u).map(|(a, b)| a * b).sum()
    }
}

/// Bending moment (hogging +) and shear at the nodes from element equilibrium.
fn modal_loads(beam: &Beam, v: &[f64], lambda: f64) -> (Vec<f64>, Vec<f64>) {
    let nn = beam.mesh.nodes().len();
    let mut moment = vec![0.0; nn];
    let mut shear = vec![0.0; nn];
    let mut weight = vec![0.0; nn];
    for (e, el) in beam.elements.iter().enumerate() {
        let u = beam.element_dofs(e, v);
        let f: Vec<f64> = (0..ELEMENT_DOFS)
            .map(|i| {
                (0..ELEMENT_DOFS)
                    .map(|j| (el.stiffness[i][j] - lambda * el.mass[i][j]) * u[j])
                    .sum()
            })
            .collect();
        // Aft end: Q = −f[w₁], EIΘ' = −f[φ₁], so M_hog = +f[φ₁];
        // forward end: Q = f[w₂], M_hog = −f[φ₂].
        shear[e] += -f[0];
        moment[e] += f[1];
        shear[e + 1] += f[5];
        moment[e + 1] += -f[6];
        weight[e] += 1.0;
        weight[e + 1] += 1.0;
    }
    for i in 0..nn {
        moment[i] /= weight[i];
        shear[i] /= weight[i];
    }
    (moment, shear)
}

/// Sign changes of nodal values (a deflection, a twist), ignoring values
/// below 1e-9 of the largest; the lateral modes count their nodes with it.
pub(super) fn zero_crossings(w: &[f64]) -> usize {
    let big = w.iter().fold(0.0_f64, |a, b| a.max(b.abs()));
    let mut last = 0.0;
    let mut count = 0;
    for &v in w {
        if v.abs() <= 1e-9 * big {
            continue;
        }
        if last != 0.0 && (v > 0.0) != (last > 0.0) {
            count += 1;
        }
        last = v;
    }
    count
}

/// min over stations with I_y > 0 of √(kGA/I_y).
fn shear_cutoff(s: &Structure) -> Option<f64> {
    let kga = s.shear_stiffness.values();
    s.rotary_inertia_per_length
        .values()
        .iter()
        .zip(kga)
        .filter(|(i, _)| **i > 0.0)
        .map(|(i, k)| (k / i).sqrt())
        .reduce(f64::min)
}
