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
//! 2. [`beam`] — Timoshenko finite elements → [`beam::DryModes`].
//!
//! Conventions (THEORY.md §1) are in [`conventions`] and printed in every
//! output file.

pub mod beam;
pub mod conventions;
pub mod error;
pub mod report;
pub mod sections;
pub mod ship;

pub use error::{BeamError, Error, FieldError, InputError};
