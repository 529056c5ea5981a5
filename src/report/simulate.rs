//! `springing simulate`: timeseries.csv, simulation.json and the SVG plots
//! of one time-domain simulation (docs/theory.md §10).

use super::plots::PlotError;
use super::plots::{svg, Marker, Panel, Series, Style};
use super::run::{rounded, OutputFile};
use super::Provenance;
use crate::assessment::simulation::{Excitation, Simulation};
use crate::beam::ModeKind;
use crate::ship::Ship;
use nalgebra::DMatrix;
use num_complex::Complex64;
use serde_json::{json, Value};
use std::fmt::Write;

/// The excitation in words.
pub fn excitation_in_words(sim: &Simulation, ship: &Ship) -> String {
    match sim.excitation {
        Excitation::SeaState(s) => format!(
            "sea state {s} \"{}\" (seed {})",
            ship.sea_states[s].name, sim.seed
        ),
        Excitation::Regular {
            omega_wave,
            amplitude,
        } => format!("regular wave omega0 = {omega_wave} rad/s, amplitude {amplitude} m"),
        Excitation::Impulse {
            x,
            impulse,
            duration,
        } => format!(
            "half-sine vertical pulse at x = {x} m from AP, impulse {impulse:e} N s over {duration} s (+ upward)"
        ),
    }
}

fn condition_in_words(sim: &Simulation) -> String {
    let c = &sim.condition;
    match sim.water.depth.metres() {
        Some(h) => format!("{} kn, {}°, h = {h} m", c.speed_knots, c.heading_deg),
        None => format!("{} kn, {}°", c.speed_knots, c.heading_deg),
    }
}

/// timeseries.csv: `t`, `wave_elevation` and every output, one row per
/// `every`-th sample.
pub fn timeseries_csv(sim: &Simulation, ship: &Ship, every: usize) -> String {
    let every = every.max(1);
    let rows = sim.wave_elevation.len().div_ceil(every);
    let mut s = String::with_capacity(rows * (16 * (sim.series.len() + 2)) + 2048);
    s.push_str(&Provenance::of(ship).in_water(&sim.water).header());
    let _ = writeln!(
        s,
        "# springing simulate: condition {} ({}); {}; step {:.6} s (every {every}. sample written), start-up {:.1} s before t = 0",
        sim.condition_index,
        condition_in_words(sim),
        excitation_in_words(sim, ship),
        sim.step,
        sim.start_up
    );
    let mut units = vec!["s".to_string(), "m".to_string()];
    units.extend(sim.outputs.outputs.iter().map(|o| o.unit.to_string()));
    let _ = writeln!(
        s,
        "# units: {}; wave elevation at midship in the ship-fixed frame; bending moment and shear by mode displacement, hogging +",
        units.join(", ")
    );
    s.push_str("t,wave_elevation");
    for o in &sim.outputs.outputs {
        s.push(',');
        s.push_str(&o.name);
    }
    s.push('\n');
    for j in (0..sim.wave_elevation.len()).step_by(every) {
        let _ = write!(
            s,
            "{:.5},{:.6e}",
            j as f64 * sim.step,
            sim.wave_elevation[j]
        );
        for y in &sim.series {
            let _ = write!(s, ",{:.6e}", y[j]);
        }
        s.push('\n');
    }
    s
}

fn matrix(m: &DMatrix<f64>) -> Value {
    json!((0..m.nrows())
        .map(|k| (0..m.ncols()).map(|l| m[(k, l)]).collect::<Vec<_>>())
        .collect::<Vec<_>>())
}

/// simulation.json.
pub fn simulation_json(sim: &Simulation, ship: &Ship) -> Value {
    let m = &sim.memory;
    let mem = &m.memory;
    let excitation = match sim.excitation {
        Excitation::SeaState(s) => json!({
            "kind": "sea_state", "sea_state": s, "name": ship.sea_states[s].name,
            "seed": sim.seed, "components": sim.components,
        }),
        Excitation::Regular {
            omega_wave,
            amplitude,
        } => json!({"kind": "regular", "omega_wave": omega_wave, "amplitude": amplitude}),
        Excitation::Impulse {
            x,
            impulse,
            duration,
        } => json!({"kind": "impulse", "x": x, "impulse": impulse, "duration": duration,
            "shape": "half sine, positive upward"}),
    };
    let modes = sim.outputs.mode_names();
    let body = json!({
        "command": "simulate",
        "condition": {
            "index": sim.condition_index,
            "speed_knots": sim.condition.speed_knots,
            "heading_deg": sim.condition.heading_deg,
            "water_depth": sim.water.depth.metres(),
        },
        "excitation": excitation,
        "settings": {
            "duration_s": sim.duration,
            "step_s": sim.step,
            "start_up_s": sim.start_up,
            "highest_wet_frequency_rad_s": sim.highest_wet_frequency,
            "samples_per_period_of_highest_wet_mode": 2.0 * std::f64::consts::PI / sim.highest_wet_frequency / sim.step,
            "integration": "exact for piecewise-linear forcing (first-order hold, matrix exponential; docs/theory.md §10.4)",
            "states": sim.states,
            "load_route": "mode displacement with material damping (docs/theory.md §8.4)",
            "three_d_correction": "causal form: the 3-D factors on the infinite-frequency added mass only (docs/theory.md §10.2); the frequency-domain values beside the simulated ones use the same form, the assessment_* values the assessment's form",
            "transient_residual": sim.transient_residual,
        },
        "memory": {
            "modes": modes,
            "solved_frequencies": {"count": mem.solved, "from_rad_s": mem.omega[0], "to_rad_s": mem.omega[mem.solved - 1]},
            "tail": "above the highest solved frequency omega_c every station's b and a - a(inf) fall as (omega_c/omega)^p, p its own log-log slope at omega_c clamped to [1, 8], to 100 omega_c; below the lowest, B - B(inf) linear to 0 at omega = 0 (docs/theory.md §10.2)",
            "fitted_up_to_rad_s": m.fit_top,
            "orders": m.fits.iter().map(|f| f.order).collect::<Vec<_>>(),
            "converged": m.fits.iter().map(|f| f.converged).collect::<Vec<_>>(),
            "fit_error_relative_to_pair_max": matrix(&m.fit_error),
            "fit_error_relative_to_diagonal": matrix(&m.fit_error_of_diagonal),
            "kernel_max_abs": matrix(&m.kernel_scale),
            "impulse_response_error_relative_to_pair_max": matrix(&m.impulse_error),
            "impulse_response_compared_from_s": m.impulse_from,
            "ogilvie_residual_kg": matrix(&m.ogilvie.absolute),
            "ogilvie_residual_relative": matrix(&m.ogilvie.relative),
            "passivity_min_eigenvalue_relative": m.passivity,
            "largest_real_part_of_system_eigenvalues": m.largest_real_part,
            "impedance_error_max_relative": m.impedance_error,
            "added_mass_infinite_kg": matrix(&mem.added_mass_infinite),
            "damping_infinite_kg_s": matrix(&mem.damping_infinite),
            "speed_restoring_N_m": matrix(&mem.speed_restoring),
        },
        "wet_modes_zero_speed": sim.wet_modes.iter().map(|w| json!({
            "mode": mode_name(w.kind), "omega_rad_s": w.omega, "frequency_hz": w.frequency_hz,
        })).collect::<Vec<_>>(),
        "statistics": sim.statistics,
        "fatigue": sim.fatigue,
        "regular_wave": sim.harmonics,
        "decay": sim.decay,
        "bending_moment_midship_spectrum": sim.spectrum,
        "timings_s": sim.timings,
        "warnings": sim.warnings,
    });
    rounded(Provenance::document(ship, body))
}

/// At most `n` points of `y` (samples `step` apart from index `from` to
/// `to`): the minimum and maximum of each bucket, so that peaks survive.
fn thinned(y: &[f64], step: f64, from: usize, to: usize, n: usize) -> Vec<(f64, f64)> {
    let len = to.saturating_sub(from);
    let bucket = (2 * len / n.max(2)).max(1);
    let mut out = Vec::new();
    let mut i = from;
    while i < to {
        let end = (i + bucket).min(to);
        let (mut lo, mut hi) = (i, i);
        for j in i..end {
            if y[j] < y[lo] {
                lo = j;
            }
            if y[j] > y[hi] {
                hi = j;
            }
        }
        let (a, b) = if lo < hi { (lo, hi) } else { (hi, lo) };
        out.push((a as f64 * step, y[a]));
        if b != a {
            out.push((b as f64 * step, y[b]));
        }
        i = end;
    }
    out
}

/// timeseries.svg: wave elevation, heave and pitch, the 2-node coordinate
/// and the midship bending moment over the whole record, or, for records
/// longer than 600 s, over the 300 s around the largest |moment|.
fn timeseries_svg(sim: &Simulation) -> Result<String, PlotError> {
    let n = sim.wave_elevation.len();
    let bm = &sim.series[sim.outputs.bending_moment_midship];
    let (from, to) = if n as f64 * sim.step > 600.0 {
        let peak = (0..n)
            .max_by(|&a, &b| bm[a].abs().total_cmp(&bm[b].abs()))
            .unwrap_or(0);
        let half = (150.0 / sim.step) as usize;
        let from = peak.saturating_sub(half).min(n.saturating_sub(2 * half));
        (from, (from + 2 * half).min(n))
    } else {
        (0, n)
    };
    let window = if from > 0 || to < n {
        format!(
            " (t = {:.0}–{:.0} s)",
            from as f64 * sim.step,
            to as f64 * sim.step
        )
    } else {
        String::new()
    };
    let find = |name: &str| sim.outputs.outputs.iter().position(|o| o.name == name);
    let mut panels = vec![Panel {
        title: format!("Wave at midship, {}{window}", condition_in_words(sim)),
        x_label: "t (s)".into(),
        y_label: "zeta (m)".into(),
        series: vec![Series::new(
            "wave",
            thinned(&sim.wave_elevation, sim.step, from, to, 3000),
        )],
        ..Default::default()
    }];
    if let (Some(h), Some(p)) = (find("heave"), find("pitch")) {
        panels.push(Panel {
            title: "Heave and pitch".into(),
            x_label: "t (s)".into(),
            y_label: "heave (m), pitch (mrad)".into(),
            series: vec![
                Series::new(
                    "heave (m)",
                    thinned(&sim.series[h], sim.step, from, to, 3000),
                ),
                Series {
                    label: "pitch (mrad, bow down +)".into(),
                    points: thinned(&sim.series[p], sim.step, from, to, 3000)
                        .into_iter()
                        .map(|(t, v)| (t, 1e3 * v))
                        .collect(),
                    style: Style::Dashed,
                },
            ],
            ..Default::default()
        });
    }
    if let Some(q) = find("q_2") {
        panels.push(Panel {
            title: "2-node coordinate (bow deflection of the mode)".into(),
            x_label: "t (s)".into(),
            y_label: "q_2 (m)".into(),
            series: vec![Series::new(
                "q_2",
                thinned(&sim.series[q], sim.step, from, to, 3000),
            )],
            ..Default::default()
        });
    }
    panels.push(Panel {
        title: "Midship vertical bending moment (hogging +)".into(),
        x_label: "t (s)".into(),
        y_label: "M (MN m)".into(),
        series: vec![Series::new(
            "M midship",
            thinned(bm, sim.step, from, to, 3000)
                .into_iter()
                .map(|(t, v)| (t, v / 1e6))
                .collect(),
        )],
        ..Default::default()
    });
    svg(&panels, panels.len(), 1)
}

/// spectrum.svg: the simulated midship moment's band-averaged density
/// against the frequency domain's, with the wet-mode frequencies.
fn spectrum_svg(sim: &Simulation) -> Result<Option<String>, PlotError> {
    let Some(s) = &sim.spectrum else {
        return Ok(None);
    };
    let scale = 1e-12; // (MN m)²
                       // Up to where the frequency-domain density falls below 1e-6 of its
                       // peak, and past the 2-node wet frequency.
    let peak = s.frequency_domain.iter().copied().fold(0.0, f64::max);
    let two_node = sim
        .wet_modes
        .iter()
        .find(|w| w.kind.is_flexible())
        .map_or(0.0, |w| w.omega);
    let last = s
        .omega
        .iter()
        .zip(&s.frequency_domain)
        .filter(|(_, d)| **d >= 1e-6 * peak)
        .map(|(w, _)| *w)
        .fold(0.0, f64::max);
    let top = (1.15 * last).max(1.3 * two_node);
    let points = |v: &[f64]| -> Vec<(f64, f64)> {
        s.omega
            .iter()
            .zip(v)
            .filter(|(w, _)| **w <= top)
            .map(|(w, d)| (*w, d * scale))
            .collect()
    };
    let markers = sim
        .wet_modes
        .iter()
        .filter(|w| w.kind.is_flexible() && w.omega < top)
        .map(|w| Marker {
            x: w.omega,
            label: mode_name(w.kind),
        })
        .collect();
    let panel = Panel {
        title: format!(
            "Midship VBM spectrum, {:.0} s simulated (bands {:.3} rad/s)",
            sim.duration, s.width
        ),
        x_label: "|omega_e| (rad/s)".into(),
        y_label: "S_M ((MN m)^2 s/rad)".into(),
        series: vec![
            Series::new("time domain", points(&s.simulated)),
            Series {
                label: "frequency domain (same model, mode displacement)".into(),
                points: points(&s.frequency_domain),
                style: Style::Dashed,
            },
        ],
        log_y: true,
        markers,
        ..Default::default()
    };
    svg(&[panel], 1, 1).map(Some)
}

/// retardation.svg: 𝒦_kk(t) of every mode and the fit's impulse response.
fn retardation_svg(sim: &Simulation) -> Result<String, PlotError> {
    let m = &sim.memory;
    let r = &m.retardation;
    let names = sim.outputs.mode_names();
    let n = m.memory.modes();
    let end = 60.0_f64.min(r.time[r.time.len() - 1]);
    let peak_of = |k: usize, l: usize| r.kernel.iter().map(|v| v[(k, l)].abs()).fold(0.0, f64::max);
    // Every diagonal pair, then the four strongest couplings relative to
    // their diagonals.
    let mut pairs: Vec<(usize, usize)> = (0..n).map(|k| (k, k)).collect();
    let mut couplings: Vec<(f64, usize, usize)> = (0..n)
        .flat_map(|k| (k + 1..n).map(move |l| (k, l)))
        .map(|(k, l)| {
            (
                peak_of(k, l)
                    / (peak_of(k, k) * peak_of(l, l))
                        .sqrt()
                        .max(f64::MIN_POSITIVE),
                k,
                l,
            )
        })
        .collect();
    couplings.sort_by(|a, b| b.0.total_cmp(&a.0));
    pairs.extend(couplings.iter().take(4).map(|c| (c.1, c.2)));
    let name = |k: usize| names.get(k).map_or(String::new(), |s| s.clone());
    let panels: Vec<Panel> = pairs
        .iter()
        .map(|&(k, l)| {
            let peak = peak_of(k, l);
            let scale = if peak > 0.0 { 1.0 / peak } else { 1.0 };
            let exact = r
                .time
                .iter()
                .zip(&r.kernel)
                .filter(|(t, _)| **t <= end)
                .map(|(t, v)| (*t, v[(k, l)] * scale))
                .collect();
            let fitted = r
                .time
                .iter()
                .filter(|t| **t <= end && **t >= m.impulse_from)
                .step_by(4)
                .map(|t| (*t, m.fits[l].fit.impulse_response(k, *t) * scale))
                .collect();
            let names = if k == l {
                name(k)
            } else {
                format!("{} by {}", name(k), name(l))
            };
            Panel {
                title: format!("K({k},{l})(t) of {names}, max {peak:.3e} kg/s^2"),
                x_label: "t (s)".into(),
                y_label: "K / max |K|".into(),
                series: vec![
                    Series::new("cosine transform of B", exact),
                    Series {
                        label: format!(
                            "state-space fit (order {}), from t = {:.2} s",
                            m.fits[l].order, m.impulse_from
                        ),
                        points: fitted,
                        style: Style::Dashed,
                    },
                ],
                ..Default::default()
            }
        })
        .collect();
    let columns = 2;
    svg(&panels, panels.len().div_ceil(columns), columns)
}

/// memory_fit.svg: 𝒦̂_kk(iω) of every mode, its real part B − B∞ and its
/// imaginary part ω(A − A∞), computed and fitted, up to 1.5 × the highest
/// wet frequency (the band the simulation resolves).
fn memory_fit_svg(sim: &Simulation) -> Result<String, PlotError> {
    let m = &sim.memory;
    let mem = &m.memory;
    let n = mem.modes();
    let highest_wet = sim.wet_modes.iter().map(|w| w.omega).fold(0.0, f64::max);
    let top = (1.5 * highest_wet).min(m.fit_top);
    let scale = 1e-6; // t/s
    let panels: Vec<Panel> = (0..n)
        .map(|k| {
            let data = mem.kernel_of_pair(k, k);
            let band: Vec<(f64, Complex64)> = mem
                .omega
                .iter()
                .zip(&data)
                .filter(|(w, _)| **w <= top)
                .map(|(w, v)| (*w, *v))
                .collect();
            let fitted: Vec<(f64, Complex64)> = (0..=200)
                .map(|i| {
                    let w = band[0].0 * (top / band[0].0).powf(i as f64 / 200.0);
                    (w, m.fits[k].fit.evaluate(k, Complex64::new(0.0, w)))
                })
                .collect();
            let part = |v: &[(f64, Complex64)], re: bool| -> Vec<(f64, f64)> {
                v.iter()
                    .map(|(w, z)| (*w, scale * if re { z.re } else { z.im }))
                    .collect()
            };
            Panel {
                title: format!(
                    "K({k},{k})(i omega): fit error {:.2e} of max |K|",
                    m.fit_error[(k, k)]
                ),
                x_label: "omega_e (rad/s)".into(),
                y_label: "K (t/s)".into(),
                series: vec![
                    Series {
                        label: "B - B(inf), strip theory".into(),
                        points: part(&band, true),
                        style: Style::Markers,
                    },
                    Series::new(
                        format!("real part of the fit, order {}", m.fits[k].order),
                        part(&fitted, true),
                    ),
                    Series {
                        label: "omega (A - A(inf)), strip theory".into(),
                        points: part(&band, false),
                        style: Style::Markers,
                    },
                    Series {
                        label: "imaginary part of the fit".into(),
                        points: part(&fitted, false),
                        style: Style::Dashed,
                    },
                ],
                ..Default::default()
            }
        })
        .collect();
    svg(&panels, n.div_ceil(2), 2)
}

/// Every file `springing simulate` can write.
pub const FILE_NAMES: &[&str] = &[
    "timeseries.csv",
    "simulation.json",
    "timeseries.svg",
    "retardation.svg",
    "memory_fit.svg",
    "spectrum.svg",
];

/// Every output file of `sim`: the CSV (every `every`-th sample), the JSON
/// and the plots.
pub fn outputs(sim: &Simulation, ship: &Ship, every: usize) -> Result<Vec<OutputFile>, PlotError> {
    let mut files = vec![
        OutputFile {
            name: "timeseries.csv".into(),
            contents: timeseries_csv(sim, ship, every),
        },
        OutputFile {
            name: "simulation.json".into(),
            contents: serde_json::to_string_pretty(&simulation_json(sim, ship)).unwrap_or_default()
                + "\n",
        },
        OutputFile {
            name: "timeseries.svg".into(),
            contents: timeseries_svg(sim)?,
        },
        OutputFile {
            name: "retardation.svg".into(),
            contents: retardation_svg(sim)?,
        },
        OutputFile {
            name: "memory_fit.svg".into(),
            contents: memory_fit_svg(sim)?,
        },
    ];
    if let Some(s) = spectrum_svg(sim)? {
        files.push(OutputFile {
            name: "spectrum.svg".into(),
            contents: s,
        });
    }
    Ok(files)
}

/// One line per statistic for the terminal.
pub fn summary(sim: &Simulation) -> String {
    let mut s = String::new();
    for r in &sim.statistics {
        let _ = write!(
            s,
            "  {:<26} rms {:>11.4e} {:<4} max {:>11.4e} min {:>11.4e}",
            r.name, r.simulated.rms, r.unit, r.simulated.maximum, r.simulated.minimum
        );
        if let Some(fd) = r.spectral_rms {
            let _ = write!(
                s,
                "   frequency domain rms {fd:.4e} ({:+.2} %",
                100.0 * (r.simulated.rms / fd - 1.0)
            );
            if let Some(scatter) = r.rms_scatter {
                let _ = write!(
                    s,
                    "; a record this long scatters by ±{:.1} %",
                    100.0 * scatter
                );
            }
            s.push(')');
        }
        s.push('\n');
    }
    if !sim.harmonics.is_empty() {
        let _ = writeln!(
            s,
            "  steady amplitude and phase against the frequency domain (FD) and the state-space model's own response (SS):"
        );
    }
    for h in &sim.harmonics {
        let _ = writeln!(
            s,
            "  {:<26} amplitude {:.5e} (FD {:+.3} %, SS {:+.3} %), phase {:+8.2}° (FD {:+.2}°, SS {:+.2}°)",
            h.name,
            h.simulated_amplitude,
            100.0 * (h.simulated_amplitude / h.frequency_domain_amplitude - 1.0),
            100.0 * (h.simulated_amplitude / h.state_space_amplitude - 1.0),
            h.simulated_phase.to_degrees(),
            phase_difference(h.simulated_phase, h.frequency_domain_phase).to_degrees(),
            phase_difference(h.simulated_phase, h.state_space_phase).to_degrees(),
        );
    }
    for f in &sim.fatigue {
        let _ = write!(
            s,
            "  fatigue {}: rainflow damage {:.4e} over the record",
            f.name, f.rainflow_damage
        );
        if let Some(d) = f.dirlik_damage {
            let _ = write!(s, ", Dirlik {d:.4e}");
        }
        s.push('\n');
    }
    if let Some(d) = &sim.decay {
        let _ = writeln!(
            s,
            "  decay of {}: {:.5} rad/s (wet 2-node {:.5}, {:+.3} %), damping ratio {:.4} (expected {:.4})",
            d.output,
            d.mode.omega,
            d.wet_omega,
            100.0 * (d.mode.omega / d.wet_omega - 1.0),
            d.mode.damping_ratio,
            d.expected_damping_ratio
        );
    }
    s
}

/// a − b wrapped to (−π, π], rad.
pub fn phase_difference(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(2.0 * std::f64::consts::PI);
    if d > std::f64::consts::PI {
        d - 2.0 * std::f64::consts::PI
    } else {
        d
    }
}

/// "heave", "pitch" or "n-node".
fn mode_name(kind: ModeKind) -> String {
    match kind {
        ModeKind::VerticalBending { order } => format!("{order}-node"),
        other => other.label().to_string(),
    }
}
