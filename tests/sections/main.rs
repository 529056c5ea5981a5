//! Tests of the section-hydrodynamics stage (`src/sections`).

mod support;

mod diffraction;
mod e1;
mod irregular;
mod multipole;
mod radiation;
