//! Tests of the beam stage (`src/beam`), against independent references:
//! closed-form Euler–Bernoulli roots, an exact transfer-matrix solution of
//! the Timoshenko equations, and a dense generalized eigen-solver (faer).

mod reference;
mod support;

mod convergence;
mod dense_crosscheck;
mod euler_bernoulli;
mod lateral;
mod lateral_reference;
mod modal_loads;
mod orthogonality;
mod point_mass;
mod timoshenko_exact;
