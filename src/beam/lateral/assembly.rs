//! Global stiffness K and consistent mass M of the free–free lateral beam
//! (docs/theory.md §11), banded; point masses lumped at their nodes.
//!
//! Global ordering, aft to forward: node i carries v, θ, φ and the twist
//! rate φ' (one slot, or two when split, below), then the three bubbles of
//! element i follow, then node i + 1. Element e thus occupies a contiguous
//! block of 11 (or 12) DOFs and the half-bandwidth is 10 (11 with split
//! nodes); [`crate::beam::banded`] and [`crate::beam::eigen`] work on any
//! band.
//!
//! **Warping continuity.** The twist rate φ' (the warping amplitude of
//! Vlasov theory) is shared by two elements at their common node when both
//! carry warping stiffness. Where EI_w ≡ 0 on an element (pure St Venant
//! torsion), nothing requires φ' to be continuous: the exact torque
//! T = GJ φ' is, so φ' jumps where GJ does. The node then gets one φ' slot
//! per adjacent element (split), and the element's φ' DOFs act as internal
//! Hermite DOFs — for EI_w ≡ 0 everywhere the twist is a C⁰ cubic. With a
//! shared φ' a step of GJ under EI_w = 0 would be forced smooth and the
//! frequencies would converge only as h. The problem stays well posed in
//! both cases: K_t = ∫ GJ φ'ᵀφ' is positive definite on the complement of
//! rigid roll (φ' ≡ 0 ⇒ φ constant) since GJ > 0, and M is positive definite
//! since m, i_x > 0; no singularity needs care.
//!
//! Point mass M_p at x_p with centre height z_p, roll inertia J_x and yaw
//! inertia J_z (about its own centre), lumped at its node with
//! e_p = z_p − z_s(x_p) (z_s the limit from forward at a step):
//! ```text
//! M[v,v] += M_p,  M[v,φ] −= M_p e_p,  M[φ,φ] += M_p e_p² + J_x,  M[θ,θ] += J_z
//! ```
//! (the kinetic energy ½ M_p (v̇ − e_p φ̇)² + ½ J_x φ̇² + ½ J_z θ̇²).

use super::element::{LateralElement, LateralElementVector, LATERAL_ELEMENT_DOFS};
use super::properties::LateralDistributions;
use crate::beam::banded::SymmetricBanded;
use crate::beam::mesh::Mesh;
use crate::ship::{ModalDamping, PointMass, Structure};

/// Global indices of the DOFs of one node.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NodeDofs {
    /// Lateral displacement v of the shear-centre axis.
    pub lateral: usize,
    /// Horizontal bending rotation θ.
    pub rotation: usize,
    /// Twist φ.
    pub twist: usize,
    /// Twist rate φ' as seen by the element aft of the node.
    pub twist_rate_aft: usize,
    /// Twist rate φ' as seen by the element forward of the node (equal to
    /// `twist_rate_aft` unless the node is split).
    pub twist_rate_forward: usize,
}

/// The discretised lateral beam: mesh, elements, DOF map, K and M.
#[derive(Debug, Clone)]
pub struct LateralBeam {
    /// Node positions.
    pub mesh: Mesh,
    /// The elements, aft to forward.
    pub elements: Vec<LateralElement>,
    /// DOFs of each node.
    pub nodes: Vec<NodeDofs>,
    /// Global index of each local DOF of each element.
    pub element_map: Vec<[usize; LATERAL_ELEMENT_DOFS]>,
    /// Global stiffness K = K_b + K_t.
    pub stiffness: SymmetricBanded,
    /// Global mass M (consistent distributed mass plus lumped point masses).
    pub mass: SymmetricBanded,
}

impl LateralBeam {
    /// Discretises `d` with about `elements` elements (element boundaries
    /// at every station and point mass, [`Mesh`], docs/theory.md §2.2).
    pub fn new(d: &LateralDistributions, elements: usize) -> LateralBeam {
        // The vertical mesh rule needs only the stations and the point-mass
        // positions; a structure carrying those is built for it.
        let stations = d.mass_per_length.clone();
        let outline = Structure {
            mass_per_length: stations.clone(),
            rotary_inertia_per_length: stations.clone(),
            bending_stiffness: stations.clone(),
            shear_stiffness: stations,
            point_masses: d
                .point_masses
                .iter()
                .map(|p| PointMass {
                    x: p.x,
                    mass: p.mass,
                    rotary_inertia: p.yaw_inertia,
                })
                .collect(),
            damping: ModalDamping::Uniform(0.0),
            horizontal: None,
        };
        let mesh = Mesh::new(&outline, elements.max(1));
        let ne = mesh.element_count();
        let elements: Vec<LateralElement> = (0..ne)
            .map(|e| {
                let (x0, x1) = mesh.element(e);
                LateralElement::new(d, x0, x1)
            })
            .collect();

        let mut nodes = Vec::with_capacity(ne + 1);
        let mut next = 0;
        for i in 0..=ne {
            let split =
                i > 0 && i < ne && !(elements[i - 1].has_warping() && elements[i].has_warping());
            let dofs = NodeDofs {
                lateral: next,
                rotation: next + 1,
                twist: next + 2,
                twist_rate_aft: next + 3,
                twist_rate_forward: next + 3 + usize::from(split),
            };
            nodes.push(dofs);
            next = dofs.twist_rate_forward + 1 + if i < ne { 3 } else { 0 };
        }
        let element_map: Vec<[usize; LATERAL_ELEMENT_DOFS]> = (0..ne)
            .map(|e| {
                let (a, b) = (nodes[e], nodes[e + 1]);
                let bubble = a.twist_rate_forward + 1;
                [
                    a.lateral,
                    a.rotation,
                    a.twist,
                    a.twist_rate_forward,
                    bubble,
                    bubble + 1,
                    bubble + 2,
                    b.lateral,
                    b.rotation,
                    b.twist,
                    b.twist_rate_aft,
                ]
            })
            .collect();
        let bandwidth = element_map
            .iter()
            .map(|m| m.iter().max().unwrap_or(&0) - m.iter().min().unwrap_or(&0))
            .max()
            .unwrap_or(0);
        let mut stiffness = SymmetricBanded::zeros(next, bandwidth);
        let mut mass = SymmetricBanded::zeros(next, bandwidth);
        for (el, map) in elements.iter().zip(&element_map) {
            let k = el.stiffness();
            for i in 0..LATERAL_ELEMENT_DOFS {
                for j in 0..=i {
                    stiffness.add(map[i], map[j], k[i][j]);
                    mass.add(map[i], map[j], el.mass[i][j]);
                }
            }
        }
        for p in &d.point_masses {
            let n = nodes[mesh.nearest_node(p.x)];
            let e_p = p.height - d.shear_centre_height.value_at(p.x);
            mass.add(n.lateral, n.lateral, p.mass);
            mass.add(n.lateral, n.twist, -p.mass * e_p);
            mass.add(n.twist, n.twist, p.mass * e_p * e_p + p.roll_inertia);
            mass.add(n.rotation, n.rotation, p.yaw_inertia);
        }
        LateralBeam {
            mesh,
            elements,
            nodes,
            element_map,
            stiffness,
            mass,
        }
    }

    /// Number of degrees of freedom.
    pub fn dofs(&self) -> usize {
        self.stiffness.order()
    }

    /// A global vector with v, θ, φ, φ' = the given functions at every node
    /// and zero bubbles: it interpolates exactly any v linear, θ linear and
    /// φ cubic per element (used for the rigid modes: v linear, θ and φ
    /// constant, φ' = 0).
    pub fn nodal_vector(
        &self,
        lateral: impl Fn(f64) -> f64,
        rotation: impl Fn(f64) -> f64,
        twist: impl Fn(f64) -> f64,
        twist_rate: impl Fn(f64) -> f64,
    ) -> Vec<f64> {
        let mut v = vec![0.0; self.dofs()];
        for (n, &x) in self.nodes.iter().zip(self.mesh.nodes()) {
            v[n.lateral] = lateral(x);
            v[n.rotation] = rotation(x);
            v[n.twist] = twist(x);
            v[n.twist_rate_aft] = twist_rate(x);
            v[n.twist_rate_forward] = twist_rate(x);
        }
        v
    }

    /// Lateral displacements v at the nodes of global vector `u`.
    pub fn nodal_lateral(&self, u: &[f64]) -> Vec<f64> {
        self.nodes.iter().map(|n| u[n.lateral]).collect()
    }

    /// Twists φ at the nodes of global vector `u`.
    pub fn nodal_twist(&self, u: &[f64]) -> Vec<f64> {
        self.nodes.iter().map(|n| u[n.twist]).collect()
    }

    /// The element DOF values of global vector `u`.
    pub fn element_dofs(&self, e: usize, u: &[f64]) -> LateralElementVector {
        let map = &self.element_map[e];
        std::array::from_fn(|i| u[map[i]])
    }

    /// The strain energies (bending, torsion) ½ uᵀK_b u and ½ uᵀK_t u of
    /// global vector `u`.
    pub fn strain_energies(&self, u: &[f64]) -> (f64, f64) {
        let quad = |k: &[[f64; LATERAL_ELEMENT_DOFS]; LATERAL_ELEMENT_DOFS],
                    a: &LateralElementVector| {
            let mut s = 0.0;
            for i in 0..LATERAL_ELEMENT_DOFS {
                for j in 0..LATERAL_ELEMENT_DOFS {
                    s += a[i] * k[i][j] * a[j];
                }
            }
            0.5 * s
        };
        let mut energies = (0.0, 0.0);
        for (e, el) in self.elements.iter().enumerate() {
            let a = self.element_dofs(e, u);
            energies.0 += quad(&el.bending_stiffness, &a);
            energies.1 += quad(&el.torsional_stiffness, &a);
        }
        energies
    }
}
