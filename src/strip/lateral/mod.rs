//! Strip theory of the horizontal plane and torsion (docs/theory.md §11.3):
//! generalized radiation A_kl, B_kl with the forward-speed terms, roll
//! restoring C_kl and wave excitation E_k for every pair of the lateral
//! modes (rigid sway, yaw, roll and the coupled horizontal-bending /
//! torsional flexible modes).
//!
//! A lateral mode moves each section by a lateral displacement of its
//! waterline centre, η_k(x) (y, to port), and a roll (twist) φ_k(x) about
//! the x axis through that point; the two components are written
//! u_k = [η_k, φ_k] (docs/theory.md §11.1). The sections' hydrodynamics are
//! the 2 × 2 matrices of sway and roll about the same point (j = 2, 4;
//! `sections::antisymmetric`), so every formula of the vertical strip
//! theory (§5, §6, §7) holds with products of scalars replaced by
//! u_kᵀ c u_l.
//!
//! - [`quadrature`]: Gauss points along the hull with u_k, u_k' there, from
//!   any [`LateralShapes`];
//! - [`radiation`]: A_kl(ω_e, U), B_kl(ω_e, U);
//! - [`restoring`]: C_kl = ∫ c₄₄(x) φ_k φ_l dx with c₄₄ from the hull and
//!   the mass distribution;
//! - [`excitation`]: E_k from sectional sway forces and roll moments.

pub mod basis;
pub mod excitation;
pub mod model;
pub mod quadrature;
pub mod radiation;
pub mod restoring;

pub use quadrature::{LateralQuadrature, LateralShapes};

/// A 2 × 2 sectional matrix over (sway, roll about the waterline centre):
/// `[[c22, c24], [c42, c44]]` (docs/theory.md §11.2).
pub use crate::sections::sway_roll_hull::SwayRoll;
