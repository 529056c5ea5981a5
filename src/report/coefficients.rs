//! `springing coefficients`: generalized radiation, restoring and
//! excitation of every mode pair for one condition.

use super::modes::mode_name;
use super::Provenance;
use crate::beam::DryModes;
use crate::ship::Ship;
use crate::strip::coefficients::ConditionCoefficients;
use nalgebra::DMatrix;
use num_complex::Complex64;
use serde_json::{json, Value};
use std::fmt::Write;

fn matrix(m: &DMatrix<f64>) -> Value {
    json!((0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect::<Vec<_>>())
        .collect::<Vec<_>>())
}

fn complex(v: &[Complex64]) -> Value {
    json!(v.iter().map(|c| [c.re, c.im]).collect::<Vec<_>>())
}

/// The JSON document of `springing coefficients --json`.
/// `factors` are the J_n applied to the added mass (1 = none).
pub fn json(ship: &Ship, modes: &DryModes, c: &ConditionCoefficients, factors: &[f64]) -> Value {
    let f = &c.frequencies;
    let total: Vec<Value> = f.iter().map(|x| complex(&x.excitation())).collect();
    Provenance::document(
        ship,
        json!({
            "speed_knots": c.condition.speed_knots,
            "heading_deg": c.condition.heading_deg,
            "units": {"omega": "rad/s", "added_mass": "kg (per unit modal coordinates)",
                      "damping": "kg/s", "restoring": "N/m", "excitation": "N per unit wave amplitude and modal coordinate",
                      "indexing": "[frequency][k][l] and [frequency][k]; complex values as [re, im]"},
            "modes": (0..modes.modes.len()).map(|r| mode_name(modes, r)).collect::<Vec<_>>(),
            "added_mass_factors": factors,
            "three_d_correction": "A_kl x sqrt(J_k J_l) for flexible k, l (Lewis 1929, Tupper Table 11.2); rigid modes and rigid-flexible couplings unscaled",
            "omega_wave": f.iter().map(|x| x.omega_wave).collect::<Vec<_>>(),
            "omega_encounter": f.iter().map(|x| x.omega_encounter).collect::<Vec<_>>(),
            "encounter_floored": f.iter().map(|x| x.encounter_floored).collect::<Vec<_>>(),
            "added_mass": f.iter().map(|x| matrix(&x.radiation.added_mass)).collect::<Vec<_>>(),
            "damping": f.iter().map(|x| matrix(&x.radiation.damping)).collect::<Vec<_>>(),
            "restoring": matrix(&c.restoring),
            "excitation": {
                "froude_krylov": f.iter().map(|x| complex(&x.froude_krylov)).collect::<Vec<_>>(),
                "diffraction": f.iter().map(|x| complex(&x.diffraction)).collect::<Vec<_>>(),
                "total": total,
            },
        }),
    )
}

/// A short readable table: diagonal terms and excitation magnitudes.
pub fn table(ship: &Ship, modes: &DryModes, c: &ConditionCoefficients) -> String {
    let mut out = Provenance::of(ship).header();
    let n = modes.modes.len();
    let _ = writeln!(
        out,
        "{} — U = {} kn, heading {} deg; diagonal A_kk (kg), B_kk (kg/s), |E_k| (N/m wave)",
        ship.name, c.condition.speed_knots, c.condition.heading_deg
    );
    let names: Vec<String> = (0..n).map(|r| mode_name(modes, r)).collect();
    let _ = writeln!(
        out,
        "C_kk: {}",
        (0..n)
            .map(|k| format!("{}={:.4e}", names[k], c.restoring[(k, k)]))
            .collect::<Vec<_>>()
            .join("  ")
    );
    for f in &c.frequencies {
        let _ = writeln!(
            out,
            "omega0 {:.4}  omega_e {:+.4}{}",
            f.omega_wave,
            f.omega_encounter,
            if f.encounter_floored {
                " (floored)"
            } else {
                ""
            }
        );
        for (k, name) in names.iter().enumerate() {
            let e = f.froude_krylov[k] + f.diffraction[k];
            let _ = writeln!(
                out,
                "  {:<8} A {:>12.5e}  B {:>12.5e}  |E| {:>12.5e}",
                name,
                f.radiation.added_mass[(k, k)],
                f.radiation.damping[(k, k)],
                e.norm()
            );
        }
    }
    out
}
