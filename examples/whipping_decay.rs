//! The library's time domain in a few lines: a short vertical force pulse
//! at the bow of a shipped ship (a stand-in for a slam), the whipping
//! decay of the 2-node coordinate and the midship bending moment, against
//! the frequency domain's wet 2-node frequency and damping
//! (docs/theory.md §10.5, §10.7).
//!
//! ```sh
//! cargo run --release --example whipping_decay [ships/great-lakes-1000ft.toml] [condition]
//! ```

use springing::assessment::simulation::{memory_fit_options, Excitation, Request, Simulation};
use springing::ship::Ship;
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args
        .next()
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("ships/great-lakes-1000ft.toml"));
    let condition: usize = args.next().map(|s| s.parse()).transpose()?.unwrap_or(0);
    let ship = Ship::from_file(&path)?;
    // 5e6 N s over 0.3 s at 95 % of the girder's length from its aft end.
    let (start, end) = (ship.structure.start(), ship.structure.end());
    let request = Request {
        condition,
        excitation: Excitation::Impulse {
            x: start + 0.95 * (end - start),
            impulse: 5e6,
            duration: 0.3,
        },
        duration: Some(120.0),
        seed: 1,
        fit: memory_fit_options(),
    };
    let sim = Simulation::run(&ship, &request, &|stage| eprintln!("  {stage}"))?;
    for w in &sim.warnings {
        eprintln!("warning: {w}");
    }
    let vbm = sim
        .outputs
        .outputs
        .iter()
        .position(|o| o.name == "bending_moment_midship")
        .expect("a midship moment");
    let peak = sim.series[vbm].iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    println!(
        "{}: {} states, step {:.4} s, {:.2} s in all",
        ship.name, sim.states, sim.step, sim.timings.total
    );
    println!("largest midship bending moment {:.1} MN m", peak * 1e-6);
    if let Some(d) = &sim.decay {
        println!(
            "decay of {}: {:.4} rad/s ({:.4} Hz) against the wet 2-node {:.4} rad/s; damping ratio {:.4} against {:.4} (structural + hydrodynamic)",
            d.output,
            d.mode.omega,
            d.mode.omega / (2.0 * std::f64::consts::PI),
            d.wet_omega,
            d.mode.damping_ratio,
            d.expected_damping_ratio
        );
    }
    Ok(())
}
