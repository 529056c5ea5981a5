//! Stage 4 — the coupled hydroelastic response (docs/theory.md §8): rigid and
//! flexible modes solved together at every encounter frequency,
//!
//! ```text
//! [ −ω² (a + A(ω)) + i ω (B(ω) + B_s) + K + C ] ξ = E(ω),
//! ```
//!
//! the wet natural frequencies (roots of the frequency-dependent
//! undamped determinant), and the physical responses: motions, deflections,
//! accelerations, vertical bending moment and shear force by mode
//! displacement and by force summation.
//!
//! Pipeline position: takes the dry modes ([`crate::beam`]) and the
//! strip-theory model ([`crate::strip::coefficients::StripModel`]); the
//! seas stage ([`crate::seas`]) consumes its transfer functions.
//!
//! - [`system`]: the modal structure (a, K, B_s) and the coupled solve;
//! - [`wet`]: wet natural frequencies and mode shapes;
//! - [`loads`]: bending moment and shear by both routes;
//! - [`refinement`]: wave frequencies that resolve the resonance peaks;
//! - [`model`]: the whole-ship response model and one condition's response.

pub mod lateral;
pub mod loads;
pub mod model;
pub mod refinement;
pub mod system;
pub mod wet;

pub use model::ConditionResponse;
pub use system::ModalStructure;
pub use wet::WetMode;
