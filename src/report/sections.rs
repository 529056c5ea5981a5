//! `springing sections`: sectional added mass, damping and wave amplitude
//! ratio per station, as a table or as JSON.

use super::Provenance;
use crate::sections::hull::HullSections;
use crate::ship::Ship;
use serde_json::{json, Value};
use std::fmt::Write;

/// The JSON document of `springing sections --json`.
pub fn json(ship: &Ship, sections: &HullSections) -> Value {
    Provenance::document(
        ship,
        json!({
            "units": {"x": "m from AP", "omega": "rad/s", "beam": "m", "draft": "m", "area": "m2",
                      "added_mass": "kg/m", "damping": "kg/(m s)",
                      "wave_amplitude_ratio": "radiated wave amplitude per unit heave amplitude, each side",
                      "added_mass_infinite": "kg/m"},
            "definition": "heave force per unit length f = -(-omega^2 a + i omega b) zeta for motion zeta exp(i omega t)",
            "omega": sections.omega,
            "stations": sections.stations,
        }),
    )
}

/// The readable table of `springing sections`.
pub fn table(ship: &Ship, sections: &HullSections) -> String {
    let mut out = Provenance::of(ship).header();
    let _ = writeln!(
        out,
        "{} — {} stations, {} frequencies; a in kg/m, b in kg/(m s), A_w per unit heave amplitude",
        ship.name,
        sections.stations.len(),
        sections.omega.len()
    );
    for s in &sections.stations {
        let _ = writeln!(
            out,
            "\nx = {:.3} m  B = {:.3} m  T = {:.3} m  area = {:.3} m2  a(inf) = {:.6e}",
            s.x, s.beam, s.draft, s.area, s.added_mass_infinite
        );
        if s.area == 0.0 {
            let _ = writeln!(out, "  (no immersed area: all coefficients zero)");
            continue;
        }
        let _ = writeln!(
            out,
            "  {:>10}  {:>14}  {:>14}  {:>10}",
            "omega", "a", "b", "A_w"
        );
        for (i, w) in sections.omega.iter().enumerate() {
            let _ = writeln!(
                out,
                "  {:>10.4}  {:>14.6e}  {:>14.6e}  {:>10.5}",
                w, s.added_mass[i], s.damping[i], s.wave_amplitude_ratio[i]
            );
        }
    }
    out
}
