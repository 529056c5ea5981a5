//! Tests of the coupled-response stage (`src/response/`).

mod convergence;
mod edge;
mod lateral;
mod limits;
mod loads;
mod refinement;
mod support;
mod wet;
