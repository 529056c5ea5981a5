//! `springing modes`: dry modes as a table or as JSON.

use super::Provenance;
use crate::beam::DryModes;
use crate::ship::Ship;
use serde_json::{json, Value};
use std::fmt::Write;

/// Name of mode r as used in every output: "heave", "pitch", "2-node", …
pub fn mode_name(modes: &DryModes, r: usize) -> String {
    modes.modes[r].name()
}

/// The JSON document of `springing modes --json`.
pub fn json(ship: &Ship, modes: &DryModes) -> Value {
    Provenance::document(
        ship,
        json!({
            "units": {"x": "m from AP", "omega": "rad/s", "frequency_hz": "Hz",
                      "generalized_mass": "kg", "deflection": "1", "rotation": "rad/m",
                      "bending_moment": "N m per unit modal coordinate (hogging +)",
                      "shear_force": "N per unit modal coordinate"},
            "elements": modes.beam.mesh.element_count(),
            "total_mass": modes.total_mass,
            "centre_of_gravity": modes.centre_of_gravity,
            "shear_cutoff_omega": modes.shear_cutoff,
            "x": modes.x(),
            "modes": modes.modes.iter().map(|m| {
                let mut v = serde_json::to_value(m).unwrap_or(Value::Null);
                if let Value::Object(o) = &mut v {
                    o.insert("name".into(), Value::String(mode_name(modes, m.index)));
                }
                v
            }).collect::<Vec<_>>(),
        }),
    )
}

/// The readable table of `springing modes`.
pub fn table(ship: &Ship, modes: &DryModes) -> String {
    let mut out = Provenance::of(ship).header();
    let _ = writeln!(
        out,
        "{} — {} elements, total mass {:.6e} kg, x_G = {:.3} m from AP",
        ship.name,
        modes.beam.mesh.element_count(),
        modes.total_mass,
        modes.centre_of_gravity
    );
    if let Some(c) = modes.shear_cutoff {
        let _ = writeln!(
            out,
            "lowest shear cut-off sqrt(kGA/I_y) = {c:.4} rad/s ({:.4} Hz)",
            c / std::f64::consts::TAU
        );
    }
    let _ = writeln!(
        out,
        "{:>3}  {:<9} {:>5}  {:>12}  {:>10}  {:>14}",
        "r", "mode", "nodes", "omega rad/s", "f Hz", "a_rr kg"
    );
    for m in &modes.modes {
        let _ = writeln!(
            out,
            "{:>3}  {:<9} {:>5}  {:>12.6}  {:>10.6}  {:>14.6e}{}",
            m.index,
            mode_name(modes, m.index),
            m.nodes,
            m.omega,
            m.frequency_hz,
            m.generalized_mass,
            if m.above_shear_cutoff {
                "  (above shear cut-off)"
            } else {
                ""
            }
        );
    }
    out
}
