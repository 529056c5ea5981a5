//! `springing run`: the assessment report — `summary.md`, `results.json`,
//! CSV tables and SVG plots — rendered in memory from an
//! [`Assessment`], then written atomically by [`write_outputs`].

use super::plots::{
    cut_beyond, informative_end, svg, Band, Marker, Panel, PlotError, Series, Style,
};
use super::Provenance;
use crate::assessment::{Assessment, ConditionResult, SPRINGING_BAND_START};
use crate::response::refinement::PEAK_WINDOW;
use crate::response::ConditionResponse;
use crate::seas::spectrum::WaveSpectrum;
use num_complex::Complex64;
use serde_json::{json, Value};
use std::fmt::Write;
use std::path::Path;

/// One output file: name inside the output directory and its contents.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputFile {
    /// File name.
    pub name: String,
    /// Contents.
    pub contents: String,
}

fn complex(v: &[Complex64]) -> Value {
    json!(v.iter().map(|c| [c.re, c.im]).collect::<Vec<_>>())
}

/// "14 kn, 150°", with ", h = 19 m" for a condition in finite depth.
pub(crate) fn condition_label(c: &ConditionResult) -> String {
    let r = &c.response;
    match c.water_depth {
        Some(h) => format!(
            "{} kn, {}°, h = {h} m",
            r.condition.speed_knots, r.condition.heading_deg
        ),
        None => format!(
            "{} kn, {}°",
            r.condition.speed_knots, r.condition.heading_deg
        ),
    }
}

/// The 2-node wet frequency (zero speed) at the depth of condition `c`,
/// rad/s.
fn two_node_wet(a: &Assessment, c: &ConditionResult) -> Option<f64> {
    a.wet_at(c.water_depth)
        .iter()
        .find(|w| w.kind.is_two_node())
        .map(|w| w.omega)
}

fn wavelength_ratio(omega: f64, water: &crate::water::Water, length: f64) -> f64 {
    water.wavelength(omega) / length
}

/// The midship bending moment RAO by force summation (the default route).
fn midship_moment(a: &Assessment, r: &ConditionResponse) -> Vec<Complex64> {
    r.bending_moment(a.midship_cut, true)
}

/// The 2-node coordinate's largest RAO amplitude (|ξ₂|, ω_e, ω₀), over
/// all frequencies or, with `near` = Some(ω_wet), within ±[`PEAK_WINDOW`]
/// of the wet 2-node frequency in |ω_e| (the springing resonance).
pub fn two_node_peak(
    r: &ConditionResponse,
    modes: &crate::beam::DryModes,
    near: Option<f64>,
) -> Option<(f64, f64, f64)> {
    let two = modes.two_node()?;
    let f = r
        .frequencies
        .iter()
        .filter(|f| near.is_none_or(|w| (f.omega_encounter.abs() - w).abs() <= PEAK_WINDOW * w))
        .max_by(|x, y| {
            x.coordinates[two]
                .norm()
                .total_cmp(&y.coordinates[two].norm())
        })?;
    Some((f.coordinates[two].norm(), f.omega_encounter, f.omega_wave))
}

/// `v` with every number rounded to 7 significant digits (the engine's
/// accuracy is far below that; it keeps `results.json` small).
pub fn rounded(v: Value) -> Value {
    match v {
        Value::Number(n) => match n.as_f64() {
            Some(f) if n.is_f64() && f.is_finite() && f != 0.0 => {
                let r: f64 = format!("{f:.6e}").parse().unwrap_or(f);
                serde_json::Number::from_f64(r).map_or(Value::Number(n), Value::Number)
            }
            _ => Value::Number(n),
        },
        // The conditions (and their long per-frequency arrays) in parallel:
        // results.json holds about a million numbers.
        Value::Array(a) if a.len() >= 16 => {
            use rayon::prelude::*;
            Value::Array(a.into_par_iter().map(rounded).collect())
        }
        Value::Array(a) => Value::Array(a.into_iter().map(rounded).collect()),
        Value::Object(o) => Value::Object(o.into_iter().map(|(k, v)| (k, rounded(v))).collect()),
        other => other,
    }
}

/// `results.json`. (One function on purpose: it is the document's schema,
/// key by key, read top to bottom against docs/ship-format.md's outputs.)
pub fn results_json(a: &Assessment) -> Value {
    let modes = &a.modes;
    let dry: Vec<Value> = modes
        .modes
        .iter()
        .map(|m| {
            json!({"name": m.name(), "omega": m.omega, "frequency_hz": m.frequency_hz,
                   "generalized_mass": m.generalized_mass,
                   "added_mass_factor": a.added_mass_factors[m.index]})
        })
        .collect();
    let wet = wet_modes_json(modes, &a.wet);
    use rayon::prelude::*;
    let conditions: Vec<Value> = a
        .conditions
        .par_iter()
        .map(|c| {
            let r = &c.response;
            let bow = modes.x()[modes.x().len() - 1];
            let stern = modes.x()[0];
            let mid = 0.5 * a.ship.length_pp;
            let sea: Vec<Value> = c
                .sea_states
                .iter()
                .map(|s| {
                    let fatigue = |f: fn(&crate::assessment::LocationFatigue) -> f64| {
                        s.fatigue.first().map(f)
                    };
                    json!({
                        "name": s.name,
                        "bending_moment_midship_rms": s.bending_moment_midship.rms,
                        "bending_moment_midship_significant": s.bending_moment_midship.significant_amplitude,
                        "bending_moment_midship_expected_max": s.bending_moment_midship.expected_maximum,
                        "bending_moment_midship_statistics": s.bending_moment_midship,
                        "springing_variance_fraction": s.springing_variance_fraction,
                        "bending_moment_rms_along_hull": s.bending_moment_rms_along_hull,
                        "bending_moment_midship_spectrum": s.bending_moment_midship_spectrum,
                        "heave": s.heave,
                        "bow_acceleration": s.bow_acceleration,
                        "wave_variance_coverage": s.wave_coverage,
                        "fatigue_damage_per_hour": {
                            "narrow_band": fatigue(|f| f.narrow_band),
                            "dirlik": fatigue(|f| f.dirlik),
                            "springing_share": fatigue(|f| f.springing_share),
                        },
                        "fatigue_locations": s.fatigue,
                    })
                })
                .collect();
            let we = r.omega_encounter();
            let accel = |x: f64| r.acceleration_at(modes, x);
            let water = a.water_at(c.water_depth);
            json!({
                "speed_knots": r.condition.speed_knots,
                "heading_deg": r.condition.heading_deg,
                "water_depth": c.water_depth,
                "wave_grid": c.wave_grid,
                "omega_wave": r.omega_wave(),
                "omega_encounter": we,
                "wavelength_over_length": r.omega_wave().iter().map(|w| wavelength_ratio(*w, &water, a.ship.length_pp)).collect::<Vec<_>>(),
                "encounter_floored": r.frequencies.iter().map(|f| f.encounter_floored).collect::<Vec<_>>(),
                "refined_frequencies": r.refined,
                "rao": {
                    "heave": complex(&r.coordinate(modes.heave())),
                    "pitch": complex(&r.pitch_angle(modes)),
                    "two_node": complex(&r.coordinate(modes.two_node().unwrap_or(modes.heave()))),
                    "coordinates": (0..modes.modes.len()).map(|k| complex(&r.coordinate(k))).collect::<Vec<_>>(),
                    "bending_moment_midship": complex(&midship_moment(a, r)),
                    "bending_moment_midship_mode_displacement": complex(&r.bending_moment(a.midship_cut, false)),
                    "shear_force_midship": complex(&r.shear_force(a.midship_cut, true)),
                    "displacement": {"bow": complex(&r.displacement_at(modes, bow, false)),
                                     "midship": complex(&r.displacement_at(modes, mid, false)),
                                     "stern": complex(&r.displacement_at(modes, stern, false))},
                    "deflection": {"bow": complex(&r.displacement_at(modes, bow, true)),
                                   "midship": complex(&r.displacement_at(modes, mid, true)),
                                   "stern": complex(&r.displacement_at(modes, stern, true))},
                    "acceleration": {"bow": complex(&accel(bow)), "midship": complex(&accel(mid)),
                                     "stern": complex(&accel(stern))},
                },
                "sea_states": sea,
            })
        })
        .collect();
    let mut doc = Provenance::document(
        &a.ship,
        json!({
            "units": {
                "omega": "rad/s", "heave": "m/m", "pitch": "rad/m (bow down +)",
                "coordinates": "per m wave amplitude (mode normalisation psi = +1 at the bow)",
                "bending_moment": "N m per m wave amplitude, hogging +",
                "shear_force": "N per m wave amplitude (forward part pushes aft part up: +)",
                "displacement": "m/m", "acceleration": "m/s2 per m",
                "statistics": "SI of the quantity; m0 in (unit)^2, periods in s",
                "fatigue_damage_per_hour": "Miner damage per hour",
                "bending_moment_midship_spectrum": "per direction: omega_wave (rad/s), encounter |omega_e| (rad/s), density (N m)^2 s/rad over omega_0 (pseudo-spectrum, direction weight included)"
            },
            "bending_moment_route": "force summation (mode displacement reported as *_mode_displacement)",
            "cuts_x": a.cuts,
            "midship_cut": a.midship_cut,
            "springing_band": format!("|omega_e| >= {SPRINGING_BAND_START} x the 2-node wet frequency"),
            "section_frequency_limit": a.section_frequency_limit.0,
            "dry_modes": dry,
            "wet_modes": wet,
            "wet_modes_by_depth": wet_modes_by_depth(a),
            "resource_estimate": a.estimate,
            "warnings": a.warnings,
            "conditions": conditions,
        }),
    );
    if let (Some(lateral), Some(map)) = (super::lateral::results_json(a), doc.as_object_mut()) {
        map.insert("lateral".into(), lateral);
    }
    if let (Some(r), Some(map)) = (&a.route, doc.as_object_mut()) {
        map.insert("route".into(), json!(r));
        if let Some(units) = map.get_mut("units").and_then(|u| u.as_object_mut()) {
            units.insert(
                "route".into(),
                json!("annual_damage: Miner damage per year; fatigue lives in years; long_term_vbm in N m (linear: hogging = sagging), curve [M (N m), Q(M), Q_wave_frequency_only(M)] per cycle; shares as fractions"),
            );
        }
    }
    doc
}

/// Values in millions (N m → MN m).
fn mega(v: Vec<f64>) -> Vec<f64> {
    v.into_iter().map(|x| x / 1e6).collect()
}

fn amp(v: &[Complex64]) -> Vec<f64> {
    v.iter().map(|c| c.norm()).collect()
}

/// The RAO table of one condition as CSV.
pub fn rao_csv(a: &Assessment, i: usize) -> String {
    let c = &a.conditions[i];
    let r = &c.response;
    let modes = &a.modes;
    let water = a.water_at(c.water_depth);
    let mut s = Provenance::of(&a.ship).in_water(&water).header();
    let _ = writeln!(
        s,
        "# condition {i}: {}; per unit wave amplitude; phases in degrees (exp(+i omega_e t)); bending moment hogging + (force summation / mode displacement)",
        condition_label(c)
    );
    s.push_str("omega_wave_rad_s,omega_encounter_rad_s,wavelength_over_length,heave_m_per_m,heave_phase_deg,pitch_rad_per_m,pitch_phase_deg,two_node_per_m,two_node_phase_deg,bm_midship_Nm_per_m,bm_midship_phase_deg,bm_midship_mode_displacement_Nm_per_m,shear_midship_N_per_m\n");
    let heave = r.coordinate(modes.heave());
    let pitch = r.pitch_angle(modes);
    let two = r.coordinate(modes.two_node().unwrap_or(modes.heave()));
    let bm = midship_moment(a, r);
    let bm_md = r.bending_moment(a.midship_cut, false);
    let q = r.shear_force(a.midship_cut, true);
    for (k, f) in r.frequencies.iter().enumerate() {
        let deg = |c: Complex64| c.arg().to_degrees();
        let _ = writeln!(
            s,
            "{:.6},{:.6},{:.6},{:.6e},{:.2},{:.6e},{:.2},{:.6e},{:.2},{:.6e},{:.2},{:.6e},{:.6e}",
            f.omega_wave,
            f.omega_encounter,
            wavelength_ratio(f.omega_wave, &water, a.ship.length_pp),
            heave[k].norm(),
            deg(heave[k]),
            pitch[k].norm(),
            deg(pitch[k]),
            two[k].norm(),
            deg(two[k]),
            bm[k].norm(),
            deg(bm[k]),
            bm_md[k].norm(),
            q[k].norm()
        );
    }
    s
}

/// The 2-node wet frequency against h/T (deep water as a dashed line).
fn wet_frequency_by_depth_plot(a: &Assessment) -> Result<String, PlotError> {
    let study = a.wet_by_depth.as_deref().unwrap_or(&[]);
    let mut series = Vec::new();
    let hz = |d: &crate::assessment::depth_study::DepthWetModes| {
        d.wet
            .iter()
            .find(|w| w.kind.is_two_node())
            .map(|w| w.frequency_hz)
    };
    let finite: Vec<(f64, f64)> = study
        .iter()
        .filter_map(|d| Some((d.depth_over_draft?, hz(d)?)))
        .collect();
    let deep = study.iter().find(|d| d.water_depth.is_none()).and_then(hz);
    if let (Some(deep), Some(first), Some(last)) = (deep, finite.first(), finite.last()) {
        series.push(Series {
            label: format!("2-node deep water {deep:.3} Hz"),
            points: vec![(first.0, deep), (last.0, deep)],
            style: Style::Dashed,
        });
    }
    series.push(Series::new("2-node wet", finite.clone()));
    series.push(Series {
        label: "depths computed".into(),
        points: finite,
        style: Style::Markers,
    });
    let file: Vec<(f64, f64)> = a
        .wet_at_file_depths
        .iter()
        .filter_map(|d| Some((d.depth_over_draft?, hz(d)?)))
        .collect();
    if !file.is_empty() {
        let depths: Vec<String> = a
            .wet_at_file_depths
            .iter()
            .filter_map(|d| d.water_depth.map(|h| format!("{h} m")))
            .collect();
        series.push(Series {
            label: format!("the file's depths ({}; the run's grid)", depths.join(", ")),
            points: file,
            style: Style::Markers,
        });
    }
    svg(
        &[Panel {
            title: "2-node wet natural frequency against the water depth (zero speed)".into(),
            x_label: "water depth over draft h/T".into(),
            y_label: "wet natural frequency (Hz)".into(),
            series,
            ..Default::default()
        }],
        1,
        1,
    )
}

fn modes_plot(a: &Assessment) -> Result<String, PlotError> {
    let x = a.modes.x();
    let dry = a
        .modes
        .flexible()
        .map(|m| {
            Series::new(
                m.name(),
                x.iter()
                    .copied()
                    .zip(m.deflection.iter().copied())
                    .collect(),
            )
        })
        .collect();
    let wet = a
        .wet
        .iter()
        .filter(|w| w.kind.is_flexible())
        .map(|w| {
            Series::new(
                format!(
                    "{} wet {:.3} Hz",
                    a.modes.modes[w.index].name(),
                    w.frequency_hz
                ),
                x.iter()
                    .copied()
                    .zip(w.deflection.iter().copied())
                    .collect(),
            )
        })
        .collect();
    svg(
        &[
            Panel {
                title: "Dry flexible mode shapes".into(),
                x_label: "x from AP (m)".into(),
                y_label: "deflection ψ (1 at bow)".into(),
                series: dry,
                ..Default::default()
            },
            Panel {
                title: "Wet mode shapes (zero speed)".into(),
                x_label: "x from AP (m)".into(),
                y_label: "deflection ψ (1 at bow)".into(),
                series: wet,
                ..Default::default()
            },
        ],
        1,
        2,
    )
}

fn sections_plot(a: &Assessment) -> Result<String, PlotError> {
    let s = &a.sections;
    let n = s.stations.len();
    let picks: Vec<usize> = {
        let mut v = vec![n / 4, n / 2, (3 * n) / 4];
        v.dedup();
        v
    };
    let line = |get: &dyn Fn(usize, usize) -> f64| -> Vec<Series> {
        picks
            .iter()
            .map(|&i| {
                Series::new(
                    format!("x = {:.1} m", s.stations[i].x),
                    s.omega
                        .iter()
                        .enumerate()
                        .map(|(k, w)| (*w, get(i, k)))
                        .collect(),
                )
            })
            .collect()
    };
    svg(
        &[
            Panel {
                title: "Sectional heave added mass".into(),
                x_label: "encounter frequency ω_e (rad/s)".into(),
                y_label: "a (kg/m)".into(),
                series: line(&|i, k| s.stations[i].added_mass[k]),
                ..Default::default()
            },
            Panel {
                title: "Sectional heave damping".into(),
                x_label: "encounter frequency ω_e (rad/s)".into(),
                y_label: "b (kg/(m s)), log scale".into(),
                series: line(&|i, k| s.stations[i].damping[k]),
                log_y: true,
                ..Default::default()
            },
        ],
        1,
        2,
    )
}

/// Markers at the wet 2- and 3-node frequencies (zero speed) at water
/// depth `depth`, rad/s.
fn wet_markers(a: &Assessment, depth: Option<f64>) -> Vec<Marker> {
    a.wet_at(depth)
        .iter()
        .filter(|w| w.kind.is_flexible())
        .take(2)
        .map(|w| Marker {
            x: w.omega,
            label: format!("wet {}", a.modes.modes[w.index].name()),
        })
        .collect()
}

fn rao_plot(a: &Assessment, i: usize) -> Result<String, PlotError> {
    let c = &a.conditions[i];
    let r = &c.response;
    let we = r.omega_encounter();
    // Against ω_e where it grows with ω₀ (head and beam seas); against ω₀
    // where the encounter frequency folds (following and quartering seas
    // at speed), so that each wave frequency keeps its own point.
    let folds = we.windows(2).any(|w| w[1] <= w[0]);
    let x: Vec<f64> = if folds { r.omega_wave() } else { we.clone() };
    let pts = |v: Vec<f64>| -> Vec<(f64, f64)> { x.iter().copied().zip(v).collect() };
    let label = condition_label(c);
    let x_label = if folds {
        "wave frequency ω₀ (rad/s); the encounter frequency folds"
    } else {
        "encounter frequency ω_e (rad/s)"
    };
    // The axis ends where every response has fallen below 1 % of its
    // peak, beyond the springing resonance (the default grid runs on to
    // the spectra's far tails).
    let wet2 = two_node_wet(a, c).unwrap_or(0.0);
    let resonance = if folds { 0.0 } else { 1.3 * wet2 };
    // Against ω_e the wet 2- and 3-node frequencies are marked.
    let markers: Vec<Marker> = if folds {
        Vec::new()
    } else {
        wet_markers(a, c.water_depth)
    };
    let panel = |title: &str, y: &str, series: Vec<Series>| {
        let end = informative_end(&series, 0.01).map_or(f64::INFINITY, |e| 1.1 * e.max(resonance));
        Panel {
            title: format!("{title}, {label}"),
            x_label: x_label.into(),
            y_label: y.into(),
            series: cut_beyond(series, end),
            markers: markers.clone(),
            ..Default::default()
        }
    };
    let two = a.modes.two_node().unwrap_or(a.modes.heave());
    let mut bm_md = Series::new(
        "mode displacement",
        pts(mega(amp(&r.bending_moment(a.midship_cut, false)))),
    );
    bm_md.style = Style::Dashed;
    svg(
        &[
            panel(
                "Heave RAO",
                "|heave| (m/m)",
                vec![Series::new("", pts(amp(&r.coordinate(a.modes.heave()))))],
            ),
            panel(
                "Pitch RAO",
                "|pitch| (rad/m)",
                vec![Series::new("", pts(amp(&r.pitch_angle(&a.modes))))],
            ),
            panel(
                "2-node coordinate RAO",
                "|ξ₂| (m/m, ψ = 1 at bow)",
                vec![Series::new("", pts(amp(&r.coordinate(two))))],
            ),
            panel(
                "Midship bending moment RAO",
                "|M| (MN m per m)",
                vec![
                    Series::new("force summation", pts(mega(amp(&midship_moment(a, r))))),
                    bm_md,
                ],
            ),
        ],
        2,
        2,
    )
}

fn hull_moment_plot(a: &Assessment, i: usize) -> Result<String, PlotError> {
    let c = &a.conditions[i];
    let series = c
        .sea_states
        .iter()
        .map(|s| {
            Series::new(
                s.name.clone(),
                a.cuts
                    .iter()
                    .copied()
                    .zip(s.bending_moment_rms_along_hull.iter().map(|m| m / 1e6))
                    .collect(),
            )
        })
        .collect();
    svg(
        &[Panel {
            title: format!(
                "RMS vertical bending moment along the hull, {}",
                condition_label(c)
            ),
            x_label: "x from AP (m)".into(),
            y_label: "RMS bending moment (MN m)".into(),
            series,
            ..Default::default()
        }],
        1,
        1,
    )
}

/// A response pseudo-spectrum over ω₀ (`density` at `omega_wave`, the
/// encounter frequencies `encounter`) as a spectral density over |ω_e| on
/// `bins` equal bins up to `top`: the variance of each ω₀ interval is
/// spread evenly over the |ω_e| interval it maps to, so that the folding
/// of following seas adds its branches (the area is the variance).
fn encounter_density(
    omega_wave: &[f64],
    encounter: &[f64],
    density: &[f64],
    top: f64,
    bins: usize,
) -> Vec<(f64, f64)> {
    let width = top / bins as f64;
    let mut mass = vec![0.0; bins];
    for k in 0..omega_wave.len().saturating_sub(1) {
        let variance = 0.5 * (density[k] + density[k + 1]) * (omega_wave[k + 1] - omega_wave[k]);
        let (lo, hi) = {
            let (a, b) = (encounter[k].abs(), encounter[k + 1].abs());
            (a.min(b), a.max(b))
        };
        if variance.is_nan() || variance <= 0.0 || lo >= top {
            continue;
        }
        let (first, last) = ((lo / width) as usize, ((hi / width) as usize).min(bins - 1));
        if hi - lo < 1e-12 || first == last {
            mass[first.min(bins - 1)] += variance;
            continue;
        }
        for (j, m) in mass.iter_mut().enumerate().take(last + 1).skip(first) {
            let (a, b) = (j as f64 * width, (j + 1) as f64 * width);
            let overlap = b.min(hi) - a.max(lo);
            if overlap > 0.0 {
                *m += variance * overlap / (hi - lo);
            }
        }
    }
    mass.iter()
        .enumerate()
        .map(|(j, m)| ((j as f64 + 0.5) * width, m / width))
        .collect()
}

fn spectra_plot(a: &Assessment, i: usize) -> Result<String, PlotError> {
    let c = &a.conditions[i];
    let r = &c.response;
    let w = r.omega_wave();
    let we = r.omega_encounter();
    let bm = midship_moment(a, r);
    let wet2 = two_node_wet(a, c);
    let mut waves = Vec::new();
    let mut responses = Vec::new();
    for sea in &a.ship.sea_states {
        let s = WaveSpectrum::new(sea);
        waves.push(Series::new(
            sea.name.clone(),
            w.iter().map(|x| (*x, s.density(*x))).collect(),
        ));
        responses.push((
            sea.name.clone(),
            w.iter()
                .zip(&bm)
                .map(|(x, h)| h.norm_sqr() * s.density(*x) / 1e12)
                .collect::<Vec<f64>>(),
        ));
    }
    // The wave panel ends where the wave spectra fall below 1 % of their
    // peak density; the response panel past the springing resonance.
    let end = informative_end(&waves, 0.01).map_or(f64::INFINITY, |e| 1.1 * e);
    let waves = cut_beyond(waves, end);
    let top = we
        .iter()
        .zip(&w)
        .filter(|(_, x)| **x <= end)
        .map(|(e, _)| e.abs())
        .fold(1.5 * wet2.unwrap_or(0.0), f64::max);
    let responses: Vec<Series> = responses
        .into_iter()
        .map(|(name, density)| Series::new(name, encounter_density(&w, &we, &density, top, 300)))
        .collect();
    // On the logarithmic axis: up to where every spectrum is below 1e-4 of
    // its peak, and past the springing resonance.
    let response_end =
        informative_end(&responses, 1e-4).map_or(top, |e| (1.1 * e).max(1.3 * wet2.unwrap_or(0.0)));
    let responses = cut_beyond(responses, response_end);
    let markers = wet_markers(a, c.water_depth);
    svg(
        &[
            Panel {
                title: "Wave spectra".into(),
                x_label: "wave frequency ω₀ (rad/s)".into(),
                y_label: "S_ζ (m² s/rad)".into(),
                series: waves,
                ..Default::default()
            },
            Panel {
                title: format!(
                    "Midship bending moment spectra (long-crested), {}",
                    condition_label(c)
                ),
                x_label: "encounter frequency |ω_e| (rad/s)".into(),
                y_label: "S_M ((MN m)² s/rad), log scale".into(),
                series: responses,
                log_y: true,
                band: wet2.map(|w2| Band {
                    from: SPRINGING_BAND_START * w2,
                    to: f64::INFINITY,
                    label: format!("springing band (|ω_e| ≥ {SPRINGING_BAND_START} × wet 2-node)"),
                }),
                markers,
            },
        ],
        2,
        1,
    )
}

/// A fraction as a signed percentage with three decimals; values that
/// round to zero print as 0.000 (no "−0.000").
fn percent(fraction: f64) -> String {
    let v = 100.0 * fraction;
    if v.abs() < 5e-4 {
        "0.000".into()
    } else {
        format!("{v:+.3}")
    }
}

fn sci(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else {
        format!("{v:.3e}")
    }
}

/// How the wave-frequency grids were chosen, for the summary.
fn grid_rule(a: &Assessment) -> String {
    use crate::assessment::{grid, GridSource};
    match a.conditions.first().map(|c| c.wave_grid.source) {
        Some(GridSource::File) => "the file's `[analysis.frequencies]`, the same for every condition".into(),
        _ => format!(
            "the default rule (every sea state's spectrum but {} % of its variance, waves from {} L_pp to {} L_pp, and ω_e within ±{:.0} % of the wet resonances of the {} lowest flexible modes; geometric spacing {} %), per condition as in the table above",
            100.0 * grid::DEFAULT_TAIL_FRACTION,
            grid::LONGEST_WAVE,
            grid::SHORTEST_WAVE,
            100.0 * grid::RESONANCE_MARGIN,
            a.ship.analysis.resonant_modes,
            100.0 * grid::RELATIVE_SPACING
        ),
    }
}

/// The stage timings as one line (stderr).
pub fn timings_line(t: &crate::assessment::Timings) -> String {
    format!(
        "timings: dry modes {:.3} s, sections {:.3} s, strip model and wet modes {:.3} s, wet modes by depth {:.3} s, responses {:.3} s, statistics {:.3} s",
        t.dry_modes, t.sections, t.strip_and_wet_modes, t.depth_study, t.responses, t.statistics
    )
}

/// `timings.json`: the stage timings and the whole run (s), kept out of
/// the other outputs so that they do not change from run to run.
pub fn timings_file(a: &Assessment, total: f64) -> OutputFile {
    let doc = Provenance::document(
        &a.ship,
        json!({"timings_s": a.timings, "total_s": total, "threads": rayon::current_num_threads()}),
    );
    OutputFile {
        name: "timings.json".into(),
        contents: format!("{doc:#}\n"),
    }
}

/// `summary.md`.
pub fn summary(a: &Assessment) -> String {
    let ship = &a.ship;
    let p = Provenance::of(ship);
    let mut s = String::new();
    let _ = writeln!(s, "# Springing assessment: {}\n", ship.name);
    let _ = writeln!(
        s,
        "Generated by springing {} from `{}` (SHA-256 `{}`).\n",
        p.engine_version, p.input_file, p.input_sha256
    );
    let _ = writeln!(s, "**Conventions.** {}\n", p.conventions);
    super::route::headline(&mut s, a);
    super::route::assumptions(&mut s, a);
    principal_data(&mut s, a);
    natural_frequencies(&mut s, a);
    super::lateral::summary(&mut s, a);
    peak_responses(&mut s, a);
    irregular_seas(&mut s, a);
    super::route::details(&mut s, a);
    rao_plots(&mut s, a);
    run_record(&mut s, a);
    s
}

/// The principal-data table: dimensions, masses, equilibrium, model size.
fn principal_data(s: &mut String, a: &Assessment) {
    let ship = &a.ship;
    let _ = writeln!(s, "## Principal data\n");
    let hull = ship.hull.as_ref();
    let beam = hull.map_or(0.0, |h| {
        h.stations.iter().map(|s| s.beam()).fold(0.0, f64::max)
    });
    let _ = writeln!(s, "| item | value |\n|---|---|");
    let _ = writeln!(s, "| L_pp | {:.2} m |", ship.length_pp);
    let _ = writeln!(s, "| largest waterline beam B | {:.2} m |", beam);
    if let Some(h) = hull {
        let _ = writeln!(s, "| draft T | {:.3} m |", h.draft);
        let _ = writeln!(
            s,
            "| displacement | {:.4e} kg |",
            ship.water.density * h.displacement_volume()
        );
        let _ = writeln!(s, "| stations | {} |", h.stations.len());
    }
    let _ = writeln!(s, "| water density | {} kg/m³ |", ship.water.density);
    let _ = writeln!(s, "| total mass | {:.4e} kg |", a.modes.total_mass);
    let _ = writeln!(s, "| x_G | {:.3} m from AP |", a.modes.centre_of_gravity);
    if let Some(e) = ship.equilibrium() {
        let _ = writeln!(
            s,
            "| equilibrium | mass − displacement {} %, x_G − x_B {} % of L_pp |",
            percent(e.mass_imbalance),
            percent(e.trim_imbalance)
        );
    }
    let _ = writeln!(
        s,
        "| beam elements / flexible modes | {} / {} |",
        ship.analysis.elements, ship.analysis.flexible_modes
    );
    let _ = writeln!(
        s,
        "| 3-D correction J_n | {} |",
        if ship.analysis.three_d_correction {
            "on (Lewis 1929 ellipsoid values, Tupper Table 11.2)"
        } else {
            "off"
        }
    );
}

/// Dry and wet natural frequencies and the springing frequency.
fn natural_frequencies(s: &mut String, a: &Assessment) {
    let _ = writeln!(s, "\n## Natural frequencies\n");
    // With several depths the table is the run's own (the others are in
    // the depth table below and in results.json's wet_modes_by_depth).
    if !a.wet_at_file_depths.is_empty() {
        let _ = writeln!(
            s,
            "Wet modes in {} (the run's own water; the file's other depths below).\n",
            a.ship
                .water
                .depth
                .metres()
                .map_or("deep water".to_string(), |h| format!("water {h} m deep"))
        );
    }
    let _ = writeln!(s, "| mode | dry (Hz) | wet, zero speed (Hz) | wet (rad/s) | J_n | dry share of wet mode |\n|---|---|---|---|---|---|");
    for m in &a.modes.modes {
        let wet = a.wet.iter().find(|w| w.index == m.index);
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {:.3} | {} |",
            m.name(),
            if m.kind.is_rigid() {
                "0 (rigid)".to_string()
            } else {
                format!("{:.4}", m.frequency_hz)
            },
            wet.map_or("—".into(), |w| format!("{:.4}", w.frequency_hz)),
            wet.map_or("—".into(), |w| format!("{:.4}", w.omega)),
            a.added_mass_factors[m.index],
            wet.map_or("—".into(), |w| format!("{:.3}", w.dry_share)),
        );
    }
    if let Some(w2) = a.wet.iter().find(|w| w.kind.is_two_node()) {
        let _ = writeln!(
            s,
            "\n**Springing frequency** (2-node wet, zero speed): **{:.4} Hz** ({:.4} rad/s, period {:.2} s).",
            w2.frequency_hz,
            w2.omega,
            1.0 / w2.frequency_hz
        );
    }
    let _ = writeln!(
        s,
        "\n![mode shapes](modes.svg)\n\n![sections](sections.svg)\n"
    );
    wet_frequencies_by_depth(s, a);
}

/// The table of the 2-node wet frequency against the water depth.
fn wet_frequencies_by_depth(s: &mut String, a: &Assessment) {
    let Some(study) = &a.wet_by_depth else {
        return;
    };
    use crate::assessment::depth_study::{DEPTH_RATIOS, STUDY_FREQUENCIES};
    let _ = writeln!(
        s,
        "### The 2-node wet frequency against the water depth\n\nZero speed, the whole hull at each depth (docs/theory.md §4.13); sections on {STUDY_FREQUENCIES} frequencies around the 2-node resonance per depth (the table above uses the run's full grid{}).\n",
        match a.ship.water.depth.metres() {
            None => " in deep water".to_string(),
            Some(h) => format!(" at h = {h} m"),
        }
    );
    let _ = writeln!(
        s,
        "| h/T | h (m) | 2-node wet (Hz) | change from deep water | sections |\n|---|---|---|---|---|"
    );
    let deep = study
        .iter()
        .find(|d| d.water_depth.is_none())
        .and_then(|d| d.wet.iter().find(|w| w.kind.is_flexible()))
        .map(|w| w.frequency_hz);
    // The study's depths and the file's own (on the run's grid), shallow
    // to deep.
    let mut rows: Vec<(&crate::assessment::depth_study::DepthWetModes, &str)> = study
        .iter()
        .map(|d| (d, "study"))
        .chain(
            a.wet_at_file_depths
                .iter()
                .map(|d| (d, "the run's grid (a depth of the file)")),
        )
        .collect();
    rows.sort_by(|x, y| {
        let r = |d: &crate::assessment::depth_study::DepthWetModes| {
            d.depth_over_draft.unwrap_or(f64::INFINITY)
        };
        r(x.0).total_cmp(&r(y.0))
    });
    for (d, grid) in rows {
        let two = d.wet.iter().find(|w| w.kind.is_flexible());
        let change = match (deep, two) {
            (Some(deep), Some(w)) => format!("{:+.1} %", 100.0 * (w.frequency_hz / deep - 1.0)),
            _ => "—".to_string(),
        };
        let _ = writeln!(
            s,
            "| {} | {} | {} | {change} | {grid} |",
            d.depth_over_draft
                .map_or("∞ (deep)".to_string(), |r| format!(
                    "{}",
                    (r * 1000.0).round() / 1000.0
                )),
            d.water_depth.map_or("—".to_string(), |h| format!("{h:.2}")),
            two.map_or("—".to_string(), |w| format!("{:.4}", w.frequency_hz)),
        );
    }
    let _ = writeln!(
        s,
        "\nh/T from {} to {}: keel clearances from {:.0} % of the draft.\n\n![wet frequencies against depth](wet_frequency_by_depth.svg)\n",
        DEPTH_RATIOS[0],
        DEPTH_RATIOS[DEPTH_RATIOS.len() - 1],
        100.0 * (DEPTH_RATIOS[0] - 1.0)
    );
}

/// The wet modes as results.json lists them (`wet_modes`).
fn wet_modes_json(
    modes: &crate::beam::DryModes,
    wet: &[crate::response::wet::WetMode],
) -> Vec<Value> {
    wet.iter()
        .map(|w| {
            json!({"name": modes.modes[w.index].name(), "omega": w.omega,
                   "frequency_hz": w.frequency_hz, "dry_share": w.dry_share,
                   "converged": w.converged, "coordinates": w.coordinates})
        })
        .collect()
}

/// `wet_modes_by_depth` of results.json: the run's own depth (the wet modes
/// as in `wet_modes`), the other depths of the file's conditions and areas
/// (every wet mode), then every depth of the study (rigid and 2-node).
fn wet_modes_by_depth(a: &Assessment) -> Value {
    let entry = |w: &[crate::response::wet::WetMode]| wet_modes_json(&a.modes, w);
    let draft = a.ship.hull.as_ref().map(|h| h.draft);
    let own = a.ship.water.depth.metres();
    let mut list = vec![json!({
        "water_depth": own,
        "depth_over_draft": own.zip(draft).map(|(h, t)| h / t),
        "sections": "the run's section grid",
        "modes": entry(&a.wet),
    })];
    for d in &a.wet_at_file_depths {
        list.push(json!({
            "water_depth": d.water_depth,
            "depth_over_draft": d.depth_over_draft,
            "sections": "the run's section grid at this depth (a depth of the file's conditions or areas)",
            "modes": entry(&d.wet),
        }));
    }
    for d in a.wet_by_depth.iter().flatten() {
        list.push(json!({
            "water_depth": d.water_depth,
            "depth_over_draft": d.depth_over_draft,
            "sections": "the depth study's grid around the 2-node resonance",
            "modes": entry(&d.wet),
        }));
    }
    Value::Array(list)
}

/// The largest 2-node response per condition, resonant and overall.
fn peak_responses(s: &mut String, a: &Assessment) {
    let ship = &a.ship;
    let _ = writeln!(s, "## Peak 2-node response per condition\n");
    let _ = writeln!(s, "Largest 2-node coordinate amplitude ξ₂ (m per m wave amplitude; ψ₂ = 1 at the bow) near the springing resonance (encounter frequency within ±20 % of the 2-node wet frequency) and over all frequencies (usually the quasi-static wave-frequency response). \"not reached\": no wave frequency of the grid meets the resonance in that condition (e.g. following seas at speed).\n");
    let _ = writeln!(s, "| # | condition | resonant peak ξ₂ (m/m) | at ω_e (rad/s) | at ω₀ (rad/s) | λ/L | overall peak ξ₂ (m/m) | at ω_e (rad/s) | wave grid ω₀ (rad/s) | frequencies (refined) | outputs |\n|---|---|---|---|---|---|---|---|---|---|---|");
    for (i, c) in a.conditions.iter().enumerate() {
        let r = &c.response;
        let wet2 = two_node_wet(a, c);
        let resonant = match wet2.and_then(|w| two_node_peak(r, &a.modes, Some(w))) {
            Some((pk, we, w0)) => format!(
                "{} | {we:.4} | {w0:.4} | {:.3}",
                sci(pk),
                wavelength_ratio(w0, &a.water_at(c.water_depth), ship.length_pp)
            ),
            None => "not reached | — | — | —".to_string(),
        };
        let (gk, gwe, _) = two_node_peak(r, &a.modes, None).unwrap_or((0.0, f64::NAN, f64::NAN));
        let mut links = format!("[RAO plot](rao_{i}.svg), [RAO table](rao_{i}.csv)");
        if !ship.sea_states.is_empty() {
            let _ = write!(
                links,
                ", [M(x)](bending_moment_{i}.svg), [spectra](spectra_{i}.svg)"
            );
        }
        let _ = writeln!(
            s,
            "| {i} | {} | {resonant} | {} | {:.4} | {:.3} … {:.3} | {} ({}) | {links} |",
            condition_label(c),
            sci(gk),
            gwe,
            c.wave_grid.min,
            c.wave_grid.max,
            r.frequencies.len(),
            r.refined
        );
    }
}

/// Sea-state statistics of the midship bending moment and the fatigue damage.
fn irregular_seas(s: &mut String, a: &Assessment) {
    let ship = &a.ship;
    if !ship.sea_states.is_empty() {
        let _ = writeln!(s, "\n## Irregular seas: midship vertical bending moment\n");
        let _ = writeln!(s, "Force summation; springing share = variance at |omega_e| ≥ {SPRINGING_BAND_START} × the 2-node wet frequency; expected maximum over the sea state's duration (Rayleigh).\n");
        let _ = writeln!(s, "| # | condition | sea state | RMS (MN m) | expected max (MN m) | Tz (s) | bandwidth | springing share | RMS heave (m) | RMS bow accel. (m/s²) |\n|---|---|---|---|---|---|---|---|---|---|");
        for (i, c) in a.conditions.iter().enumerate() {
            for ss in &c.sea_states {
                let m = &ss.bending_moment_midship;
                let _ = writeln!(
                    s,
                    "| {i} | {} | {} | {:.2} | {:.2} | {:.2} | {:.3} | {:.1} % | {:.3} | {:.3} |",
                    condition_label(c),
                    ss.name,
                    m.rms / 1e6,
                    m.expected_maximum / 1e6,
                    m.zero_crossing_period,
                    m.bandwidth,
                    100.0 * ss.springing_variance_fraction,
                    ss.heave.rms,
                    ss.bow_acceleration.rms
                );
            }
        }
        if ship.fatigue.is_some() {
            let _ = writeln!(s, "\n## Fatigue (damage per hour)\n");
            let _ = writeln!(s, "| # | condition | sea state | location | RMS stress (MPa) | narrow band | Dirlik | springing share (Dirlik) |\n|---|---|---|---|---|---|---|---|");
            for (i, c) in a.conditions.iter().enumerate() {
                for ss in &c.sea_states {
                    for f in &ss.fatigue {
                        let _ = writeln!(
                            s,
                            "| {i} | {} | {} | {} (x = {:.1} m) | {:.2} | {} | {} | {:.1} % |",
                            condition_label(c),
                            ss.name,
                            f.name,
                            f.x,
                            f.stress_rms,
                            sci(f.narrow_band),
                            sci(f.dirlik),
                            100.0 * f.springing_share
                        );
                    }
                }
            }
        }
    }
}

/// One RAO plot per condition.
fn rao_plots(s: &mut String, a: &Assessment) {
    let _ = writeln!(s, "\n## RAO plots\n");
    for (i, c) in a.conditions.iter().enumerate() {
        let _ = writeln!(
            s,
            "### Condition {i}: {}\n\n![RAOs, condition {i}](rao_{i}.svg)\n",
            condition_label(c)
        );
        if super::lateral::transfer(a, i).is_some() {
            let _ = writeln!(
                s,
                "![horizontal plane and torsion, condition {i}](lateral_{i}.svg)\n"
            );
        }
    }
}

/// The section grid, the wave grids and the warnings of the run.
fn run_record(s: &mut String, a: &Assessment) {
    let _ = writeln!(s, "\n## Run\n");
    let _ = writeln!(
        s,
        "Sections solved on {} encounter frequencies up to ω_e = {:.3} rad/s. Wave-frequency grids: {}. Stage timings are printed on stderr and written to `timings.json` beside this file (not part of the committed report: they differ from run to run).\n",
        a.sections.omega.len(),
        a.section_frequency_limit.0,
        grid_rule(a)
    );
    if a.warnings.is_empty() {
        let _ = writeln!(s, "No warnings.");
    } else {
        let _ = writeln!(s, "Warnings:\n");
        for w in &a.warnings {
            let _ = writeln!(s, "- {w}");
        }
    }
}

/// Bending moment and shear at every cut and frequency of condition `i`,
/// by both routes (amplitude and phase), as CSV (`--all-stations`).
pub fn loads_csv(a: &Assessment, i: usize) -> String {
    let c = &a.conditions[i];
    let r = &c.response;
    let water = a.water_at(c.water_depth);
    let mut s = Provenance::of(&a.ship).in_water(&water).header();
    let _ = writeln!(
        s,
        "# condition {i}: {}; per unit wave amplitude; M hogging +, N m; Q (forward part pushes aft part up +), N; phases in degrees; fs = force summation (default), md = mode displacement",
        condition_label(c)
    );
    s.push_str("omega_wave_rad_s,omega_encounter_rad_s,x_m,M_fs,M_fs_phase_deg,M_md,M_md_phase_deg,Q_fs,Q_fs_phase_deg,Q_md,Q_md_phase_deg\n");
    for f in &r.frequencies {
        let l = &f.loads;
        for (c, x) in a.cuts.iter().enumerate() {
            let cols = [
                l.moment_summation[c],
                l.moment_modal[c],
                l.shear_summation[c],
                l.shear_modal[c],
            ];
            let _ = write!(s, "{:.6},{:.6},{:.4}", f.omega_wave, f.omega_encounter, x);
            for v in cols {
                let _ = write!(s, ",{:.6e},{:.2}", v.norm(), v.arg().to_degrees());
            }
            s.push('\n');
        }
    }
    s
}

/// Every output file of the assessment, rendered in memory; with
/// `all_stations`, also the loads at every station ([`loads_csv`]).
pub fn outputs_with(a: &Assessment, all_stations: bool) -> Result<Vec<OutputFile>, PlotError> {
    let mut out = outputs(a)?;
    if all_stations {
        for i in 0..a.conditions.len() {
            out.push(OutputFile {
                name: format!("loads_{i}.csv"),
                contents: loads_csv(a, i),
            });
        }
    }
    Ok(out)
}

/// Every output file of the assessment, rendered in memory.
pub fn outputs(a: &Assessment) -> Result<Vec<OutputFile>, PlotError> {
    use rayon::prelude::*;
    let file = |name: String, contents: String| OutputFile { name, contents };
    // Every file is rendered independently (in parallel, same bytes).
    type Render<'a> = Box<dyn Fn() -> Result<OutputFile, PlotError> + Send + Sync + 'a>;
    let mut jobs: Vec<Render> = vec![
        Box::new(|| Ok(file("summary.md".into(), summary(a)))),
        Box::new(|| {
            Ok(file(
                "results.json".into(),
                format!("{}\n", rounded(results_json(a))),
            ))
        }),
        Box::new(|| Ok(file("modes.svg".into(), modes_plot(a)?))),
        Box::new(|| Ok(file("sections.svg".into(), sections_plot(a)?))),
        Box::new(|| {
            Ok(file(
                "wet_frequency_by_depth.svg".into(),
                wet_frequency_by_depth_plot(a)?,
            ))
        }),
    ];
    for i in 0..a.conditions.len() {
        jobs.push(Box::new(move || {
            Ok(file(format!("rao_{i}.csv"), rao_csv(a, i)))
        }));
        jobs.push(Box::new(move || {
            Ok(file(format!("rao_{i}.svg"), rao_plot(a, i)?))
        }));
        if !a.ship.sea_states.is_empty() {
            jobs.push(Box::new(move || {
                Ok(file(
                    format!("bending_moment_{i}.svg"),
                    hull_moment_plot(a, i)?,
                ))
            }));
            jobs.push(Box::new(move || {
                Ok(file(format!("spectra_{i}.svg"), spectra_plot(a, i)?))
            }));
        }
    }
    for i in 0..a.conditions.len() {
        if super::lateral::transfer(a, i).is_none() {
            continue;
        }
        jobs.push(Box::new(move || {
            Ok(file(
                format!("lateral_rao_{i}.csv"),
                super::lateral::rao_csv(a, i).unwrap_or_default(),
            ))
        }));
        jobs.push(Box::new(move || {
            Ok(file(
                format!("lateral_{i}.svg"),
                super::lateral::plot(a, i).unwrap_or_else(|| Ok(String::new()))?,
            ))
        }));
    }
    if let Some(r) = &a.route {
        jobs.push(Box::new(move || {
            Ok(file(
                "route_damage.svg".into(),
                super::route::damage_map(r)?,
            ))
        }));
        jobs.push(Box::new(move || {
            Ok(file(
                "route_operating.svg".into(),
                super::route::operating_plot(r)?,
            ))
        }));
        jobs.push(Box::new(move || {
            Ok(file(
                "long_term_vbm.svg".into(),
                super::route::exceedance_plot(r)?,
            ))
        }));
    }
    jobs.par_iter().map(|job| job()).collect()
}

/// Writes `files` into `dir` (created if needed): each file goes to a
/// temporary name in the same directory and is renamed into place, so an
/// interrupted run leaves either the old or the new file, never half of
/// one. On failure the temporary files are removed.
pub fn write_outputs(dir: &Path, files: &[OutputFile]) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    let pid = std::process::id();
    let mut temporary = Vec::new();
    let result = (|| {
        for f in files {
            let tmp = dir.join(format!(".{}.{pid}.tmp", f.name));
            std::fs::write(&tmp, &f.contents)?;
            temporary.push((tmp, dir.join(&f.name)));
        }
        for (tmp, target) in &temporary {
            std::fs::rename(tmp, target)?;
        }
        Ok(())
    })();
    if result.is_err() {
        for (tmp, _) in &temporary {
            let _ = std::fs::remove_file(tmp);
        }
    }
    result
}

#[cfg(test)]
mod tests {
    use super::encounter_density;

    /// The binned density over |ω_e| keeps the variance (its area equals the
    /// trapezoidal integral over ω₀ to rounding) also where the encounter
    /// frequency folds, as in following seas at speed.
    #[test]
    fn the_encounter_density_keeps_the_variance() {
        let w: Vec<f64> = (1..=400).map(|i| 0.01 * i as f64).collect();
        // ω_e = ω − ω² U/g with U/g = 0.4: rises to 0.625 at ω = 1.25, then folds.
        let we: Vec<f64> = w.iter().map(|x| x - 0.4 * x * x).collect();
        let s: Vec<f64> = w
            .iter()
            .map(|x| (-(x - 1.0) * (x - 1.0) / 0.1).exp())
            .collect();
        let variance: f64 = (0..w.len() - 1)
            .map(|k| 0.5 * (s[k] + s[k + 1]) * (w[k + 1] - w[k]))
            .sum();
        let top = we.iter().map(|x| x.abs()).fold(0.0, f64::max) * 1.01;
        let binned = encounter_density(&w, &we, &s, top, 300);
        let area: f64 = binned.iter().map(|p| p.1).sum::<f64>() * top / 300.0;
        assert!(
            (area / variance - 1.0).abs() < 1e-12,
            "{area} vs {variance}"
        );
    }
}
