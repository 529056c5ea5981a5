//! Stage 3 — strip theory: generalized radiation A_kl, B_kl with
//! forward-speed terms, restoring C_kl and wave excitation E_k for every
//! pair of modes, rigid and flexible alike (docs/theory.md §5–7).
//!
//! Pipeline position: takes the dry modes of [`crate::beam`] (shapes ψ_r
//! and slopes ψ_r' from the finite-element interpolation) and sectional
//! coefficients from [`crate::sections`] (or any [`SectionalCoefficients`],
//! e.g. an analytic distribution in tests).
//!
//! - [`quadrature`]: Gauss points along the hull with ψ_r, ψ_r' there;
//! - [`radiation`]: A_kl(ω_e, U), B_kl(ω_e, U);
//! - [`restoring`]: C_kl = ρ g ∫ B ψ_k ψ_l dx;
//! - [`sectional`]: the sectional-coefficient interface;
//! - [`tabulated`]: that interface over computed hull sections (PCHIP);
//! - [`excitation`]: Froude–Krylov excitation E_k^FK (diffraction follows).

pub mod coefficients;
pub mod diffraction;
pub mod excitation;
pub mod lateral;
pub mod quadrature;
pub mod radiation;
pub mod restoring;
pub mod sectional;
pub mod tabulated;
pub mod three_d;

pub use quadrature::HullQuadrature;
pub use sectional::SectionalCoefficients;
