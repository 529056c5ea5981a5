//! Stage 2 — two-dimensional section hydrodynamics (docs/theory.md §4, §6).
//!
//! Pipeline position: takes the validated [`crate::ship::Hull`]
//! (independent of the beam stage); its outputs feed the strip-theory
//! stage.
//!
//! - [`e1`]: complex exponential integral e^z E1(z);
//! - `e1_table`: its fast evaluation from a grid of Taylor centres;
//! - `wave_terms`: e^z E1(z) and the two antiderivatives the panel
//!   integrals need, four points at a time;
//! - `green`: deep-water 2-D pulsating source and its regular part;
//! - [`finite_depth`]: the finite-depth source as the deep one plus the
//!   bottom's image and a smooth separable remainder;
//! - `panel`: straight panels and closed-form log integrals;
//! - `influence`: rows of panel influence coefficients in closed form;
//! - `spacing`: body panel spacing graded towards the waterline;
//! - [`geometry`]: section shapes, body and lid meshes;
//! - `lid_block`: the lid–lid block of the wave influences in O(n);
//! - `assembly`: which kernel gives each part of a row of the system;
//! - [`radiation`]: close-fit source solver (heave radiation, any
//!   symmetric normal velocity) with irregular-frequency removal;
//! - [`antisymmetric`]: the same for the antisymmetric problems (sway,
//!   roll and their coupling; any odd normal velocity), deep water;
//! - [`antisymmetric_excitation`]: sway/roll wave excitation — Froude–Krylov
//!   on the exact contour, Haskind, direct beam-sea diffraction;
//! - [`solver`]: default numerics (nested meshes + Richardson);
//! - [`lewis`], [`conformal`], [`multipole`]: Lewis forms, close-fit
//!   conformal maps (e.g. of rectangles) and the Ursell–Tasai multipole
//!   method on them, the independent second solver;
//! - [`multipole_antisymmetric`]: sway and roll by antisymmetric
//!   multipoles on the same maps (reference for the horizontal problem);
//! - [`eigenfunction`]: heave of a rectangle in finite depth by matched
//!   eigenfunction expansions (reference for finite-depth solvers);
//! - [`froude_krylov`]: F(x) on the exact contour and the Smith depth;
//! - [`diffraction`]: beam-sea diffraction, direct and by Haskind;
//! - [`hull`]: all stations × all frequencies in parallel;
//! - [`multipole_hull`]: all stations by multipoles on close-fit maps
//!   (`springing sections --method multipole`).

pub mod antisymmetric;
pub mod antisymmetric_excitation;
mod assembly;
pub mod conformal;
pub mod diffraction;
pub mod e1;
pub(crate) mod e1_table;
pub mod eigenfunction;
pub mod finite_depth;
pub mod froude_krylov;
pub mod geometry;
pub(crate) mod green;
pub mod hull;
pub(crate) mod influence;
pub mod lewis;
pub(crate) mod lid_block;
pub mod multipole;
pub mod multipole_antisymmetric;
pub mod multipole_hull;
pub(crate) mod panel;
pub mod radiation;
pub mod solver;
pub(crate) mod spacing;
pub mod sway_roll_hull;
pub(crate) mod wave_terms;

pub use panel::Panel;
pub use solver::{SectionCoefficients, SectionSolver};
pub use spacing::WaterlineGrading;

/// The inner kernels, public only for the benchmarks (`benches/sections.rs`)
/// to time them in isolation; not part of the library's interface and free
/// to change without notice.
#[doc(hidden)]
pub mod kernels {
    pub use super::e1_table::exp_e1_fast;
    pub use super::green::pulsating_source;
    pub use super::wave_terms::WaveTerms;
}
