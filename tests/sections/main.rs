//! Tests of the section-hydrodynamics stage (`src/sections`).

mod support;

mod diffraction;
mod e1;
mod eigenfunction;
mod experiments;
mod finite_depth;
mod finite_depth_source;
mod high_frequency;
mod hull;
mod irregular;
mod lid;
mod multipole;
mod multipole_sway;
mod radiation;
mod rectangle;
mod sway_roll;
mod sway_roll_crosscheck;
