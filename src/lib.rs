//! # springing
//!
//! Hydroelastic springing analysis of ships: the hull as a Timoshenko beam,
//! its dry modes, and (in later stages) strip-theory hydrodynamics for every
//! mode pair with forward speed, the coupled rigid + flexible response,
//! irregular-sea statistics and fatigue.
//!
//! The pipeline, in dependency order (each module uses only those above it;
//! see `ARCHITECTURE.md`):
//!
//! 1. [`ship`] — ship file (TOML) → validated [`ship::Ship`];
//! 2. [`beam`] — Timoshenko finite elements → [`beam::DryModes`];
//! 3. [`sections`] — 2-D section hydrodynamics (in progress: E1, the
//!    free-surface Green function, plain close-fit heave radiation);
//! 4. [`report`] — tables, JSON (and later CSV, SVG, `summary.md`).
//!
//! Conventions (THEORY.md §1) are in [`conventions`] and printed in every
//! output file.

pub mod assessment;
pub mod beam;
pub mod conventions;
pub mod error;
pub mod interpolation;
pub mod linalg;
pub mod quadrature;
pub mod report;
pub mod response;
pub mod seas;
pub mod sections;
pub mod ship;
pub mod strip;
pub mod validation;

pub use error::{BeamError, Error, FieldError, InputError, SectionError};
