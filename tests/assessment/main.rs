//! Tests of the pipeline composer (`src/assessment/`): the wave-frequency
//! grids that follow the physics, the resource estimate and the route.

mod depth;
mod depths;
mod grid;
mod resources;
mod route;
