//! Global stiffness K and consistent mass M of the free–free hull girder
//! (THEORY.md §2, "Finite elements"), banded in the ordering
//! (w₀, φ₀, w₁, φ₁, …); point masses lumped at their nodes.

use super::banded::SymmetricBanded;
use super::element::TimoshenkoElement;
use super::mesh::Mesh;
use crate::ship::Structure;

/// Half-bandwidth of the assembled matrices (two DOFs per node).
pub const BANDWIDTH: usize = 3;

/// The discretised beam: mesh, elements and global matrices.
#[derive(Debug, Clone)]
pub struct Beam {
    /// Node positions.
    pub mesh: Mesh,
    /// The elements, aft to forward.
    pub elements: Vec<TimoshenkoElement>,
    /// Global stiffness K.
    pub stiffness: SymmetricBanded,
    /// Global mass M (consistent distributed mass plus lumped point masses).
    pub mass: SymmetricBanded,
}

impl Beam {
    /// Discretises `structure` with about `elements` elements.
    pub fn new(structure: &Structure, elements: usize) -> Beam {
        let mesh = Mesh::new(structure, elements);
        let n = 2 * mesh.nodes().len();
        let mut stiffness = SymmetricBanded::zeros(n, BANDWIDTH);
        let mut mass = SymmetricBanded::zeros(n, BANDWIDTH);
        let elements: Vec<TimoshenkoElement> = (0..mesh.element_count())
            .map(|e| {
                let (x0, x1) = mesh.element(e);
                TimoshenkoElement::new(structure, x0, x1)
            })
            .collect();
        for (e, el) in elements.iter().enumerate() {
            for i in 0..4 {
                for j in 0..=i {
                    stiffness.add(2 * e + i, 2 * e + j, el.stiffness[i][j]);
                    mass.add(2 * e + i, 2 * e + j, el.mass[i][j]);
                }
            }
        }
        for p in &structure.point_masses {
            let node = mesh.nearest_node(p.x);
            mass.add(2 * node, 2 * node, p.mass);
            mass.add(2 * node + 1, 2 * node + 1, p.rotary_inertia);
        }
        Beam {
            mesh,
            elements,
            stiffness,
            mass,
        }
    }

    /// Number of degrees of freedom.
    pub fn dofs(&self) -> usize {
        self.stiffness.order()
    }

    /// The four element DOF values of global vector `v`.
    pub fn element_dofs(&self, e: usize, v: &[f64]) -> [f64; 4] {
        [v[2 * e], v[2 * e + 1], v[2 * e + 2], v[2 * e + 3]]
    }
}
