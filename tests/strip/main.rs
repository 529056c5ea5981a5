//! Tests of the strip-theory stage (`src/strip`).

mod convergence;
mod diffraction;
mod excitation;
mod lateral;
mod properties;
mod radiation;
mod restoring;
mod support;
mod tabulated;
mod three_d;
