//! Tests of the time domain (`src/time_domain/`, composed by
//! `src/assessment/simulation.rs`): exact stepping against an independent
//! integrator, the memory transform against a kernel known in closed form,
//! and the simulated 1000-footer against its own frequency-domain solution
//! (regular waves, irregular seas, impulse decay; docs/theory.md §10).

mod impulse;
mod integrate;
mod irregular;
mod memory;
mod regular;

use springing::assessment::simulation::{memory_fit_options, Excitation, Request, Simulation};
use springing::ship::Ship;
use std::path::PathBuf;

/// The shipped 1000-footer.
fn great_lakes() -> Ship {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("ships/great-lakes-1000ft.toml");
    Ship::from_file(&path).expect("the shipped ship reads")
}

/// Condition 0 of the shipped file: loaded, 0 kn, head seas.
const AT_REST: usize = 0;
/// Condition 12: loaded, 14 kn, head seas.
const AT_SPEED: usize = 12;

/// Simulates `excitation` in `condition` of the 1000-footer.
fn simulate(
    condition: usize,
    excitation: Excitation,
    duration: Option<f64>,
    seed: u64,
) -> Simulation {
    let request = Request {
        condition,
        excitation,
        duration,
        seed,
        fit: memory_fit_options(),
    };
    Simulation::run(&great_lakes(), &request, &|_| {}).expect("the simulation runs")
}

/// The output column `name` of `sim`.
fn column(sim: &Simulation, name: &str) -> usize {
    sim.outputs
        .outputs
        .iter()
        .position(|o| o.name == name)
        .unwrap_or_else(|| panic!("no output {name}"))
}
