//! `springing modes`: dry modes as a table or as JSON.

use super::Provenance;
use crate::beam::lateral::LateralModes;
use crate::beam::DryModes;
use crate::ship::Ship;
use serde_json::{json, Value};
use std::fmt::Write;

/// Name of mode r as used in every output: "heave", "pitch", "2-node", …
pub fn mode_name(modes: &DryModes, r: usize) -> String {
    modes.modes[r].name()
}

/// The JSON document of `springing modes --json`; with `lateral` (the
/// horizontal/torsional dry modes of `[structure.horizontal]`) also a
/// `lateral_modes` list (kind "sway", "yaw", "roll", "horizontal" or
/// "torsional", node counts, frequencies, generalized masses, and the
/// shapes v, φ, θ at the beam nodes).
pub fn json(ship: &Ship, modes: &DryModes, lateral: Option<&LateralModes>) -> Value {
    let mut doc = Provenance::document(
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
    );
    if let (Some(lateral), Some(map)) = (lateral, doc.as_object_mut()) {
        let x = lateral.beam().mesh.nodes().to_vec();
        let shapes: Vec<Value> = super::lateral::dry_modes_json(lateral)
            .into_iter()
            .enumerate()
            .map(|(r, mut v)| {
                if let Value::Object(o) = &mut v {
                    let at = |f: &dyn Fn(f64) -> f64| x.iter().map(|&x| f(x)).collect::<Vec<_>>();
                    o.insert(
                        "name".into(),
                        json!(super::lateral::kind_name(lateral.modes()[r].kind)),
                    );
                    o.insert(
                        "lateral_displacement".into(),
                        json!(at(&|x| lateral.shear_centre_displacement_at(r, x))),
                    );
                    o.insert("twist".into(), json!(at(&|x| lateral.twist_at(r, x))));
                    o.insert(
                        "bending_rotation".into(),
                        json!(at(&|x| lateral.bending_rotation_at(r, x))),
                    );
                }
                v
            })
            .collect();
        map.insert(
            "lateral".into(),
            json!({
                "units": {"lateral_displacement": "m per unit modal coordinate (shear-centre axis, to port +)",
                          "twist": "rad per unit modal coordinate (right-handed about +x)",
                          "bending_rotation": "rad per unit modal coordinate (about +z)",
                          "generalized_mass": "kg (kg m2 per rad2 for roll and torsional modes)"},
                "x": x,
                "x_g": lateral.x_g(),
                "modes": shapes,
            }),
        );
    }
    doc
}

/// The readable table of the lateral dry modes (`springing modes`).
pub fn lateral_table(modes: &LateralModes) -> String {
    let mut out = String::from("\nhorizontal plane and torsion ([structure.horizontal]):\n");
    let _ = writeln!(
        out,
        "{:>3}  {:<20} {:>12}  {:>10}  {:>14}",
        "r", "mode", "omega rad/s", "f Hz", "a_rr"
    );
    for (r, m) in modes.modes().iter().enumerate() {
        let _ = writeln!(
            out,
            "{:>3}  {:<20} {:>12.6}  {:>10.6}  {:>14.6e}",
            r,
            super::lateral::kind_name(m.kind),
            m.natural_frequency,
            m.natural_frequency / std::f64::consts::TAU,
            m.generalized_mass
        );
    }
    out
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
