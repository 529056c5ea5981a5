//! Tests of the coupled-response stage (`src/response/`).

mod limits;
mod loads;
mod refinement;
mod support;
mod wet;
