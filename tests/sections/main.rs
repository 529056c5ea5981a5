//! Tests of the section-hydrodynamics stage (`src/sections`).

mod e1;
mod radiation;
