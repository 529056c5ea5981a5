//! The horizontal plane and torsion in the `springing run` report
//! (docs/theory.md §11): the lateral modes and the roll in `summary.md`,
//! the `lateral` object of `results.json`, `lateral_rao_N.csv` and
//! `lateral_N.svg` per condition where the lateral problem was solved.

use super::plots::{cut_beyond, informative_end, svg, Marker, Panel, PlotError, Series};
use super::Provenance;
use crate::assessment::{Assessment, LateralSummary};
use crate::beam::lateral::{LateralKind, LateralModes};
use crate::response::lateral::LateralFrequencyResponse;
use num_complex::Complex64;
use serde_json::{json, Value};
use std::fmt::Write;

/// The motions and midship loads of one condition, per wave frequency.
pub struct LateralTransfer {
    /// ω₀, rad/s.
    pub omega_wave: Vec<f64>,
    /// ω_e, rad/s.
    pub omega_encounter: Vec<f64>,
    /// Lateral displacement of the waterline centre at midship, m/m.
    pub sway: Vec<Complex64>,
    /// Roll (twist) at midship, rad/m.
    pub roll: Vec<Complex64>,
    /// Yaw (horizontal rotation) at midship, rad/m.
    pub yaw: Vec<Complex64>,
    /// M_z, T, B_w at midship.
    pub loads: [Vec<Complex64>; 3],
}

/// Kind label with the node count of a lateral mode ("2-node horizontal").
pub fn kind_name(kind: LateralKind) -> String {
    match kind {
        LateralKind::Horizontal { nodes } => format!("{nodes}-node horizontal"),
        LateralKind::Torsional { nodes } => format!("{nodes}-node torsional"),
        k => k.label().to_string(),
    }
}

/// The node count of a flexible lateral mode (None for rigid modes).
pub fn nodes(kind: LateralKind) -> Option<usize> {
    match kind {
        LateralKind::Horizontal { nodes } | LateralKind::Torsional { nodes } => Some(nodes),
        _ => None,
    }
}

/// The lateral transfer functions of condition `i` (None without them).
pub fn transfer(a: &Assessment, i: usize) -> Option<LateralTransfer> {
    let lat = a.lateral.as_ref()?;
    let responses = a.conditions[i].lateral.as_ref()?;
    let modes = &lat.modes;
    let mid = 0.5 * a.ship.length_pp;
    let n = modes.modes().len();
    let at = |f: &dyn Fn(usize) -> f64| -> Vec<f64> { (0..n).map(f).collect() };
    let (sway_shape, roll_shape, yaw_shape) = (
        at(&|r| modes.lateral_displacement_at(r, mid, 0.0)),
        at(&|r| modes.twist_at(r, mid)),
        at(&|r| modes.bending_rotation_at(r, mid)),
    );
    let zero = Complex64::new(0.0, 0.0);
    let combine = |f: &Option<LateralFrequencyResponse>, shape: &[f64]| -> Complex64 {
        f.as_ref().map_or(zero, |f| {
            f.coordinates.iter().zip(shape).map(|(x, s)| x * s).sum()
        })
    };
    let load = |f: &Option<LateralFrequencyResponse>, k: usize| -> Complex64 {
        f.as_ref().map_or(zero, |f| {
            [&f.horizontal_moment, &f.torsional_moment, &f.bimoment][k][lat.midship_cut]
        })
    };
    let r = &a.conditions[i].response;
    Some(LateralTransfer {
        omega_wave: r.omega_wave(),
        omega_encounter: r.omega_encounter(),
        sway: responses.iter().map(|f| combine(f, &sway_shape)).collect(),
        roll: responses.iter().map(|f| combine(f, &roll_shape)).collect(),
        yaw: responses.iter().map(|f| combine(f, &yaw_shape)).collect(),
        loads: [0, 1, 2].map(|k| responses.iter().map(|f| load(f, k)).collect()),
    })
}

fn peak(values: &[Complex64], omega: &[f64]) -> (f64, f64) {
    values
        .iter()
        .zip(omega)
        .map(|(v, w)| (v.norm(), *w))
        .fold((0.0, f64::NAN), |a, b| if b.0 > a.0 { b } else { a })
}

/// The summary section.
pub fn summary(s: &mut String, a: &Assessment) {
    let Some(lat) = &a.lateral else {
        return;
    };
    let _ = writeln!(s, "\n## Horizontal plane and torsion\n");
    let _ = writeln!(
        s,
        "Sway, yaw and roll with the girder's horizontal bending and torsion (docs/theory.md §11), solved beside the vertical problem on the same waves (decoupled for a port–starboard symmetric hull); in deep water only. Roll and sway are taken at the waterline centre, the loads by mode displacement.\n"
    );
    modes_table(s, lat);
    if let Some(roll) = &lat.roll {
        let _ = writeln!(
            s,
            "\n**Roll**: natural frequency {:.4} rad/s (period {:.2} s) from the rigid roll's restoring and inertia with A₄₄ at that frequency; viscous roll damping {:.1} % of critical (`analysis.roll_damping_ratio`, bilge keels and eddies beyond potential theory), potential-flow damping there {:.2} % of critical.",
            roll.natural_frequency,
            2.0 * std::f64::consts::PI / roll.natural_frequency,
            100.0 * roll.viscous_ratio,
            100.0 * roll.potential_ratio
        );
    }
    let _ = writeln!(
        s,
        "\n| # | condition | peak roll (deg/m) at ω₀ (rad/s) | peak sway (m/m) | peak midship M_z (MN m/m) | peak midship T (MN m/m) |\n|---|---|---|---|---|---|"
    );
    for i in 0..a.conditions.len() {
        let Some(t) = transfer(a, i) else {
            continue;
        };
        let (roll, w_roll) = peak(&t.roll, &t.omega_wave);
        let _ = writeln!(
            s,
            "| {i} | {} | {} | {:.3} | {:.2} | {:.2} |",
            super::run::condition_label(&a.conditions[i]),
            if roll > 0.0 {
                format!("{:.3} at {:.3}", roll.to_degrees(), w_roll)
            } else {
                "0 (no lateral wave force: sin β = 0)".to_string()
            },
            peak(&t.sway, &t.omega_wave).0,
            peak(&t.loads[0], &t.omega_wave).0 / 1e6,
            peak(&t.loads[1], &t.omega_wave).0 / 1e6,
        );
    }
    let _ = writeln!(
        s,
        "\nSway and yaw have no restoring (no rudder or autopilot is modelled): where the encounter frequency tends to zero (following and quartering seas at speed) their RAOs grow without bound, while the loads, which come from the flexible modes, stay finite."
    );
    let _ = writeln!(
        s,
        "\nThe fatigue locations with a transverse position add the horizontal bending and warping stresses to the vertical bending stress (docs/theory.md §11.8); their damage above is of that combined stress."
    );
}

fn modes_table(s: &mut String, lat: &LateralSummary) {
    let _ = writeln!(
        s,
        "| mode | dry (Hz) | wet, zero speed (Hz) | generalized mass (kg; kg m² for roll and torsional modes) | dry share of wet mode |\n|---|---|---|---|---|"
    );
    for (r, m) in lat.modes.modes().iter().enumerate() {
        let wet = lat.wet.iter().find(|w| w.index == r);
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.4e} | {} |",
            kind_name(m.kind),
            if m.kind.is_rigid() {
                "0 (rigid)".to_string()
            } else {
                format!("{:.4}", m.natural_frequency / (2.0 * std::f64::consts::PI))
            },
            wet.map_or("—".into(), |w| format!("{:.4}", w.frequency_hz)),
            m.generalized_mass,
            wet.map_or("—".into(), |w| format!("{:.3}", w.dry_share)),
        );
    }
}

/// The lateral dry modes as JSON (also `springing modes --json`).
pub fn dry_modes_json(modes: &LateralModes) -> Vec<Value> {
    modes
        .modes()
        .iter()
        .enumerate()
        .map(|(r, m)| {
            json!({"index": r, "kind": m.kind.label(), "nodes": nodes(m.kind),
                   "omega": m.natural_frequency,
                   "frequency_hz": m.natural_frequency / (2.0 * std::f64::consts::PI),
                   "generalized_mass": m.generalized_mass})
        })
        .collect()
}

/// The `lateral` object of results.json (None without the lateral problem).
pub fn results_json(a: &Assessment) -> Option<Value> {
    let lat = a.lateral.as_ref()?;
    let complex =
        |v: &[Complex64]| -> Value { json!(v.iter().map(|c| [c.re, c.im]).collect::<Vec<_>>()) };
    let conditions: Vec<Value> = (0..a.conditions.len())
        .map(|i| match transfer(a, i) {
            Some(t) => json!({
                "index": i,
                "solved": true,
                "omega_wave": t.omega_wave,
                "omega_encounter": t.omega_encounter,
                "sway_midship_waterline": complex(&t.sway),
                "roll_midship": complex(&t.roll),
                "yaw_midship": complex(&t.yaw),
                "horizontal_moment_midship": complex(&t.loads[0]),
                "torsional_moment_midship": complex(&t.loads[1]),
                "bimoment_midship": complex(&t.loads[2]),
            }),
            None => json!({"index": i, "solved": false}),
        })
        .collect();
    Some(json!({
        "dry_modes": dry_modes_json(&lat.modes),
        "wet_modes": lat.wet.iter().map(|w| json!({
            "index": w.index, "kind": w.kind.label(), "nodes": nodes(w.kind),
            "omega": w.omega, "frequency_hz": w.frequency_hz,
            "dry_share": w.dry_share, "converged": w.converged})).collect::<Vec<_>>(),
        "roll": lat.roll.map(|r| json!({
            "natural_frequency": r.natural_frequency,
            "viscous_damping_ratio": r.viscous_ratio,
            "potential_damping_ratio": r.potential_ratio,
            "viscous_damping": r.viscous_damping})),
        "cuts_x": lat.cuts,
        "units": {"sway": "m/m", "roll": "rad/m", "yaw": "rad/m",
                  "horizontal_moment": "N m/m", "torsional_moment": "N m/m", "bimoment": "N m^2/m"},
        "conditions": conditions,
    }))
}

/// `lateral_rao_N.csv`.
pub fn rao_csv(a: &Assessment, i: usize) -> Option<String> {
    let t = transfer(a, i)?;
    let c = &a.conditions[i];
    let mut s = Provenance::of(&a.ship)
        .in_water(&a.water_at(c.water_depth))
        .header();
    let _ = writeln!(
        s,
        "# condition {i}: {}; lateral problem (docs/theory.md §11) at midship per unit wave amplitude; phases in degrees (exp(+i omega_e t)); sway at the waterline centre",
        super::run::condition_label(c)
    );
    s.push_str("omega_wave_rad_s,omega_encounter_rad_s,sway_m_per_m,sway_phase_deg,roll_deg_per_m,roll_phase_deg,yaw_deg_per_m,yaw_phase_deg,horizontal_moment_Nm_per_m,horizontal_moment_phase_deg,torsional_moment_Nm_per_m,torsional_moment_phase_deg,bimoment_Nm2_per_m,bimoment_phase_deg\n");
    let deg = |c: Complex64| c.arg().to_degrees();
    for k in 0..t.omega_wave.len() {
        let _ = writeln!(
            s,
            "{:.6},{:.6},{:.6e},{:.2},{:.6e},{:.2},{:.6e},{:.2},{:.6e},{:.2},{:.6e},{:.2},{:.6e},{:.2}",
            t.omega_wave[k],
            t.omega_encounter[k],
            t.sway[k].norm(),
            deg(t.sway[k]),
            t.roll[k].norm().to_degrees(),
            deg(t.roll[k]),
            t.yaw[k].norm().to_degrees(),
            deg(t.yaw[k]),
            t.loads[0][k].norm(),
            deg(t.loads[0][k]),
            t.loads[1][k].norm(),
            deg(t.loads[1][k]),
            t.loads[2][k].norm(),
            deg(t.loads[2][k]),
        );
    }
    Some(s)
}

/// `lateral_N.svg`: roll, sway, and the midship horizontal bending and
/// torsional moments against ω₀, with the wet roll and lowest flexible
/// lateral frequencies marked where the encounter frequency does not fold.
pub fn plot(a: &Assessment, i: usize) -> Option<Result<String, PlotError>> {
    let t = transfer(a, i)?;
    let lat = a.lateral.as_ref()?;
    let label = super::run::condition_label(&a.conditions[i]);
    let folds = t.omega_encounter.windows(2).any(|w| w[1] <= w[0]);
    let x: Vec<f64> = if folds {
        t.omega_wave.clone()
    } else {
        t.omega_encounter.clone()
    };
    let x_label = if folds {
        "wave frequency ω₀ (rad/s); the encounter frequency folds"
    } else {
        "encounter frequency ω_e (rad/s)"
    };
    let markers: Vec<Marker> = if folds {
        Vec::new()
    } else {
        lat.wet
            .iter()
            .take(3)
            .map(|w| Marker {
                x: w.omega,
                label: format!("wet {}", kind_name(w.kind)),
            })
            .collect()
    };
    let pts = |v: Vec<f64>| -> Vec<(f64, f64)> { x.iter().copied().zip(v).collect() };
    let amp =
        |v: &[Complex64], scale: f64| -> Vec<f64> { v.iter().map(|c| c.norm() * scale).collect() };
    let panel = |title: &str, y: &str, series: Vec<Series>| {
        let end = informative_end(&series, 0.01).map_or(f64::INFINITY, |e| 1.1 * e);
        Panel {
            title: format!("{title}, {label}"),
            x_label: x_label.into(),
            y_label: y.into(),
            series: cut_beyond(series, end),
            markers: markers.clone(),
            ..Default::default()
        }
    };
    Some(svg(
        &[
            panel(
                "Roll RAO at midship",
                "|roll| (deg/m)",
                vec![Series::new(
                    "",
                    pts(amp(&t.roll, 180.0 / std::f64::consts::PI)),
                )],
            ),
            panel(
                "Sway RAO at midship (waterline)",
                "|sway| (m/m)",
                vec![Series::new("", pts(amp(&t.sway, 1.0)))],
            ),
            panel(
                "Midship horizontal bending moment RAO",
                "|M_z| (MN m per m)",
                vec![Series::new("", pts(amp(&t.loads[0], 1e-6)))],
            ),
            panel(
                "Midship torsional moment RAO",
                "|T| (MN m per m)",
                vec![Series::new("", pts(amp(&t.loads[1], 1e-6)))],
            ),
        ],
        2,
        2,
    ))
}
