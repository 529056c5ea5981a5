//! Stage 2 — two-dimensional section hydrodynamics (THEORY.md §4, §6).
//!
//! Pipeline position: after [`crate::beam`] (independent of it), before the
//! strip-theory stage. Built so far: the special function and the Green
//! function on which the close-fit boundary-element solver rests.
//!
//! - [`e1`]: complex exponential integral e^z E1(z);
//! - [`green`]: deep-water 2-D pulsating source.

pub mod coefficients;
pub mod diffraction;
pub mod e1;
pub mod froude_krylov;
pub mod geometry;
pub mod green;
pub mod lewis;
pub mod multipole;
pub mod panel;
pub mod radiation;
