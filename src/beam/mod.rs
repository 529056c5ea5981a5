//! Stage 1b — the hull as a free–free Timoshenko beam (docs/theory.md §2):
//! finite elements, dry modes, generalized masses and modal loads.
//!
//! Pipeline position: takes a validated [`crate::ship::Structure`]; its
//! [`DryModes`] feed the strip-theory stage (mode shapes ψ_r and slopes ψ_r'
//! at any x from the finite-element interpolation).
//!
//! - [`element`]: locking-free two-node element, consistent mass;
//! - [`mesh`]: element boundaries at every station and point mass;
//! - [`assembly`]: banded global K and M;
//! - [`banded`]: banded LDLᵀ with Sturm count;
//! - [`eigen`]: bisection plus inverse iteration for K v = ω² M v;
//! - [`modes`]: rigid + flexible modes, normalisation, loads.

pub mod assembly;
pub mod banded;
pub mod eigen;
pub mod element;
pub mod lateral;
pub mod mesh;
pub mod modes;

pub use assembly::Beam;
pub use mesh::Mesh;
pub use modes::{DryMode, DryModes, ModeKind};
