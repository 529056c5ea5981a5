//! The parts of the `springing run` report a class engineer signs: the
//! headline table, the assumptions table, the route's details
//! (docs/theory.md §9.11) and its two plots (damage over the H_s–T_p tables,
//! the long-term exceedance curve of the midship bending moment).

use super::heat_map::{self, HeatMap};
use super::plots::{svg, Panel, PlotError, Series, Style};
use crate::assessment::route::RouteResult;
use crate::assessment::{Assessment, GridSource, SPRINGING_BAND_START};
use crate::ship::SpectrumShape;
use std::fmt::Write;

fn mn(v: f64) -> String {
    let m = v / 1e6;
    if m.abs() >= 100.0 {
        format!("{m:.0} MN m")
    } else {
        format!("{m:.3} MN m")
    }
}

fn years(v: f64) -> String {
    if !v.is_finite() {
        "unlimited (no damage)".into()
    } else if v >= 1e4 {
        format!("{v:.2e} years")
    } else {
        format!("{v:.1} years")
    }
}

/// The largest springing-band RMS midship moment of the file's sea states
/// in the file's conditions (N m), with its condition and sea state (the
/// route's own conditions, at their areas' depths, have the route's row).
fn largest_sea_state_springing(a: &Assessment) -> Option<(f64, String)> {
    // A file without conditions or route reports 0 kn in head seas.
    let own = if a.ship.conditions.is_empty() && a.ship.route.is_none() {
        1
    } else {
        a.ship.conditions.len()
    };
    a.conditions
        .iter()
        .take(own)
        .enumerate()
        .flat_map(|(i, c)| {
            c.sea_states.iter().map(move |s| {
                let rms = s.bending_moment_midship.rms * s.springing_variance_fraction.sqrt();
                let k = &c.response.condition;
                let depth = c
                    .water_depth
                    .map_or(String::new(), |h| format!(", h = {h} m"));
                (
                    rms,
                    format!(
                        "condition {i}: {} kn, {}°{depth}; {}",
                        k.speed_knots, k.heading_deg, s.name
                    ),
                )
            })
        })
        .max_by(|x, y| x.0.total_cmp(&y.0))
}

/// "deep" or "19 m (h/T = 2.08)".
fn depth_in_words(depth: Option<f64>, a: &Assessment) -> String {
    match (depth, &a.ship.hull) {
        (None, _) => "deep".to_string(),
        (Some(h), Some(hull)) => format!("{h} m (h/T = {:.2})", h / hull.draft),
        (Some(h), None) => format!("{h} m"),
    }
}

/// "deep water" or "h = 19 m, h/T = 2.08" (for running text).
fn depth_words(depth: Option<f64>, a: &Assessment) -> String {
    match (depth, &a.ship.hull) {
        (None, _) => "deep water".to_string(),
        (Some(h), Some(hull)) => format!("h = {h} m, h/T = {:.2}", h / hull.draft),
        (Some(h), None) => format!("h = {h} m"),
    }
}

/// The run's water depths and what was solved at each: the conditions
/// (by number) and the route's areas.
fn water_depths_in_words(a: &Assessment) -> String {
    let depths = a.ship.depths();
    let how = "`water_depth` on a `[[condition]]` or `[[area]]`, or `--water-depth` for the rest of the file";
    if depths.len() == 1 {
        return match depths[0] {
            None => format!("deep water, every condition and area ({how} sets finite depths)"),
            Some(h) => format!(
                "{}, every condition and area (`--water-depth`)",
                depth_in_words(Some(h), a)
            ),
        };
    }
    let parts: Vec<String> = depths
        .iter()
        .map(|&d| {
            let numbers: Vec<usize> = a
                .conditions
                .iter()
                .enumerate()
                .filter(|(_, c)| c.water_depth == d)
                .map(|(i, _)| i)
                .collect();
            let areas: Vec<&str> = a
                .ship
                .route
                .iter()
                .flat_map(|r| r.areas.iter())
                .filter(|ar| a.ship.depth_of_area(ar) == d)
                .map(|ar| ar.name.as_str())
                .collect();
            let mut what = Vec::new();
            if !numbers.is_empty() {
                what.push(format!("conditions {}", ranges(&numbers)));
            }
            if !areas.is_empty() {
                what.push(format!("areas {}", areas.join(", ")));
            }
            let what = if what.is_empty() {
                "the run's wet modes only".to_string()
            } else {
                what.join("; ")
            };
            format!("{}: {what}", depth_in_words(d, a))
        })
        .collect();
    format!(
        "{} (each route area on the responses solved at its own depth)",
        parts.join(" · ")
    )
}

/// "0–17, 19" from condition numbers in increasing order.
fn ranges(n: &[usize]) -> String {
    let mut out: Vec<String> = Vec::new();
    let mut i = 0;
    while i < n.len() {
        let mut j = i;
        while j + 1 < n.len() && n[j + 1] == n[j] + 1 {
            j += 1;
        }
        out.push(if j > i {
            format!("{}–{}", n[i], n[j])
        } else {
            n[i].to_string()
        });
        i = j + 1;
    }
    out.join(", ")
}

/// The headline table: what the assessment concludes.
pub fn headline(s: &mut String, a: &Assessment) {
    let _ = writeln!(s, "## Headline\n");
    let _ = writeln!(s, "| quantity | value |\n|---|---|");
    if let Some(w) = a.wet.iter().find(|w| w.kind.is_two_node()) {
        let _ = writeln!(
            s,
            "| wet 2-node frequency (zero speed{}) | {:.4} Hz ({:.3} rad/s, period {:.2} s) |",
            if a.wet_at_file_depths.is_empty() {
                String::new()
            } else {
                format!(", {}", depth_words(a.ship.water.depth.metres(), a))
            },
            w.frequency_hz,
            w.omega,
            1.0 / w.frequency_hz
        );
    }
    for d in &a.wet_at_file_depths {
        if let Some(w) = d.wet.iter().find(|w| w.kind.is_two_node()) {
            let _ = writeln!(
                s,
                "| wet 2-node frequency (zero speed, {}) | {:.4} Hz ({:.3} rad/s, period {:.2} s) |",
                depth_words(d.water_depth, a),
                w.frequency_hz,
                w.omega,
                1.0 / w.frequency_hz
            );
        }
    }
    match &a.route {
        Some(r) => route_headline(s, a, r),
        None => {
            let _ = writeln!(
                s,
                "| fatigue life, long-term extremes | — (the file has no route: `[[area]]`, `[[operating]]`) |"
            );
        }
    }
    if let Some((rms, at)) = largest_sea_state_springing(a) {
        let _ = writeln!(
            s,
            "| largest springing RMS midship moment, the file's sea states and conditions | {:.1} MN m ({at}) |",
            rms / 1e6
        );
    }
    let _ = writeln!(s);
}

fn route_headline(s: &mut String, a: &Assessment, r: &RouteResult) {
    let life = a
        .ship
        .route
        .as_ref()
        .map_or(f64::NAN, |r| r.design_life_years);
    for d in &r.annual_damage {
        let _ = writeln!(
            s,
            "| {} (x = {:.1} m): fatigue life (Dirlik) / wave-frequency band only | {} / {} (design life {life} years, design fatigue factor 1: {}) |",
            d.name,
            d.x,
            years(d.fatigue_life_years),
            years(d.fatigue_life_wave_frequency_only_years),
            if d.dirlik.is_finite() && d.dirlik * life <= 1.0 { "met" } else { "**not met**" }
        );
        let _ = writeln!(
            s,
            "| {}: springing increase factor (damage / wave-frequency damage) | **{:.2}** |",
            d.name, d.springing_increase_factor
        );
    }
    let v = &r.long_term_vbm;
    let _ = writeln!(
        s,
        "| long-term extreme wave-induced midship VBM (no still-water moment, no whipping), {:.0e} per cycle (hogging = sagging, linear) | **{}** (wave-frequency band only: {}) |",
        v.probability_per_cycle,
        mn(v.hogging),
        mn(v.hogging_wave_frequency_only)
    );
    let _ = writeln!(
        s,
        "| most probable largest wave-induced midship VBM over the design life ({:.2e} cycles) | {} (wave-frequency band only, over its own cycles: {}) |",
        v.design_life_cycles,
        mn(v.design_life_extreme),
        mn(v.design_life_extreme_wave_frequency_only)
    );
    if let Some(l) = &r.largest_springing {
        let _ = writeln!(
            s,
            "| largest springing RMS midship moment on the route | {:.1} MN m ({}, Hs {} m, Tp {} s, {} kn, {}°) |",
            l.rms / 1e6,
            l.area,
            l.hs,
            l.tp,
            l.speed_knots,
            l.heading_deg
        );
    }
}

fn spectrum_name(shape: SpectrumShape) -> String {
    match shape {
        SpectrumShape::PiersonMoskowitz => "Pierson–Moskowitz".into(),
        SpectrumShape::Ittc => "ITTC (two-parameter)".into(),
        SpectrumShape::Jonswap { gamma } => format!("JONSWAP γ = {gamma}"),
    }
}

/// The assumptions table: everything the numbers rest on.
pub fn assumptions(s: &mut String, a: &Assessment) {
    let ship = &a.ship;
    let _ = writeln!(s, "## Assumptions\n");
    let _ = writeln!(s, "| item | value |\n|---|---|");
    let zetas: Vec<String> = (0..ship.analysis.flexible_modes)
        .map(|i| format!("{}", ship.structure.damping.ratio(i)))
        .collect();
    let _ = writeln!(
        s,
        "| structural damping ζ (2-node first), from the ship file | {} |",
        zetas.join(", ")
    );
    let mut seas: Vec<String> = ship
        .sea_states
        .iter()
        .map(|x| {
            format!(
                "{}: {}, s = {}, {} h",
                x.name,
                spectrum_name(x.shape),
                x.spreading_exponent,
                x.duration / 3600.0
            )
        })
        .collect();
    if let Some(r) = &ship.route {
        for area in &r.areas {
            if let Some((_, _, c)) = area.cells.first() {
                seas.push(format!(
                    "route, {}: {}, s = {}, {} classes",
                    area.name,
                    spectrum_name(c.sea.shape),
                    c.sea.spreading_exponent,
                    area.cells.len()
                ));
            }
        }
    }
    let _ = writeln!(
        s,
        "| wave spectra, spreading (cos^2s), durations | {} |",
        if seas.is_empty() {
            "none".into()
        } else {
            seas.join("; ")
        }
    );
    if let Some(f) = &ship.fatigue {
        let z: Vec<String> = f
            .locations
            .iter()
            .map(|l| format!("{} Z = {} m³", l.name, l.section_modulus))
            .collect();
        let _ = writeln!(s, "| section moduli | {} |", z.join(", "));
        let _ = writeln!(
            s,
            "| stress concentration factor | {} |",
            f.stress_concentration
        );
        let sn = &f.sn_curve;
        let knee = sn.knee_cycles.map_or("no knee".to_string(), |n| {
            format!("knee at {n:.1e} cycles, m = {} below", sn.m_after_knee)
        });
        let _ = writeln!(
            s,
            "| S–N curve | N = 10^{} S^−{} (S in MPa), {knee}; damage by Miner's sum, narrow band and Dirlik |",
            sn.log_a, sn.m
        );
    }
    if let Some(r) = &ship.route {
        let _ = writeln!(
            s,
            "| time at sea, design life | {} of the year ({:.0} h), {} years |",
            r.time_at_sea_fraction,
            r.hours_at_sea_per_year(),
            r.design_life_years
        );
        let _ = writeln!(
            s,
            "| long-term distribution | mixture of the Rayleigh level-crossing distributions of every cell × operating entry, weighted by time × zero-crossing rate; {:.0e} per cycle; no design fatigue factor (1), no still-water moment |",
            r.probability_per_cycle
        );
    }
    let _ = writeln!(
        s,
        "| springing band | \\|ω_e\\| ≥ {SPRINGING_BAND_START} × the 2-node wet frequency; \"wave-frequency only\" drops it |"
    );
    let depth = water_depths_in_words(a);
    let _ = writeln!(s, "| water depth | {depth} |");
    let _ = writeln!(
        s,
        "| theory | linear strip theory with forward speed for every mode pair, frequency domain, even keel at the file's draft; no slamming, whipping or nonlinear springing |"
    );
    let _ = writeln!(
        s,
        "| 3-D correction J_n | {} |",
        if ship.analysis.three_d_correction {
            "on (flexible added mass)"
        } else {
            "off"
        }
    );
    let grid = match a.conditions.first().map(|c| c.wave_grid.source) {
        Some(GridSource::File) => "the file's `[analysis.frequencies]`".to_string(),
        _ => "default rule (spectra and wet resonances; see Run)".to_string(),
    };
    let _ = writeln!(
        s,
        "| frequency grid | {grid}; sections on {} encounter frequencies |\n",
        a.sections.omega.len()
    );
}

/// The route's details: annual damage, long-term moments, areas, the
/// largest cells and the operating profile.
pub fn details(s: &mut String, a: &Assessment) {
    let Some(r) = &a.route else {
        return;
    };
    let _ = writeln!(s, "## Route: fatigue and long-term loads\n");
    let _ = writeln!(
        s,
        "{} short-term components (H_s–T_p cell × operating entry), {:.0} hours at sea per year. Shares refer to the Dirlik damage at **{}**, the location of shortest life.\n",
        r.components,
        r.hours_at_sea_per_year,
        r.annual_damage.get(r.critical_location).map_or("—", |d| d.name.as_str())
    );
    let _ = writeln!(s, "| location | x (m) | damage/year narrow band | Dirlik | Dirlik, wave-frequency only | springing increase factor | fatigue life |\n|---|---|---|---|---|---|---|");
    for d in &r.annual_damage {
        let _ = writeln!(
            s,
            "| {} | {:.1} | {:.3e} | {:.3e} | {:.3e} | {:.2} | {} |",
            d.name,
            d.x,
            d.narrow_band,
            d.dirlik,
            d.dirlik_wave_frequency_only,
            d.springing_increase_factor,
            years(d.fatigue_life_years)
        );
    }
    let _ = writeln!(
        s,
        "\n| area | water depth | fraction of time at sea | share of damage |\n|---|---|---|---|"
    );
    for ar in &r.areas {
        let _ = writeln!(
            s,
            "| {} | {} | {:.3} | {:.1} % |",
            ar.name,
            depth_in_words(ar.water_depth, a),
            ar.fraction_of_time,
            100.0 * ar.damage_share
        );
    }
    let _ = writeln!(s, "\n![damage over the Hs-Tp tables](route_damage.svg)\n");
    let _ = writeln!(s, "Largest contributions:\n\n| area | Hs (m) | Tp (s) | share of time | share of damage |\n|---|---|---|---|---|");
    for c in &r.top_cells {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.2} % | {:.1} % |",
            c.area,
            c.hs,
            c.tp,
            100.0 * c.time_share,
            100.0 * c.damage_share
        );
    }
    let _ = writeln!(s, "\nBy speed and heading:\n\n![damage by heading and speed](route_operating.svg)\n\n| speed (kn) | heading (°) | Hs classes (m) | share of time | share of damage |\n|---|---|---|---|---|");
    let entries = a
        .ship
        .route
        .as_ref()
        .map_or(&[][..], |x| x.operating.as_slice());
    for (o, entry) in r.operating.iter().zip(entries) {
        let (lo, hi) = entry.hs_range;
        let range = if hi.is_finite() {
            format!("{lo} … < {hi}")
        } else {
            format!("≥ {lo}")
        };
        let _ = writeln!(
            s,
            "| {} | {} | {range} | {:.1} % | {:.1} % |",
            o.speed_knots,
            o.heading_deg,
            (100.0 * o.time_share).abs(),
            (100.0 * o.damage_share).abs()
        );
    }
    let v = &r.long_term_vbm;
    let _ = writeln!(
        s,
        "\nLong-term midship VBM (mean zero-crossing rate {:.3} Hz): {} at {:.0e} per cycle, {} wave-frequency band only.\n\n![long-term exceedance](long_term_vbm.svg)\n",
        v.mean_crossing_rate,
        mn(v.hogging),
        v.probability_per_cycle,
        mn(v.hogging_wave_frequency_only)
    );
}

/// The damage share over every area's H_s–T_p table.
pub fn damage_map(r: &RouteResult) -> Result<String, PlotError> {
    let maps: Vec<HeatMap> = r
        .areas
        .iter()
        .map(|a| HeatMap {
            title: format!("{}: % of damage", a.name),
            x_label: "peak period Tp (s)".into(),
            y_label: "significant height Hs (m)".into(),
            columns: a.tp.clone(),
            rows: a.hs.clone(),
            values: a.cell_damage_share.clone(),
        })
        .collect();
    heat_map::svg(&maps)
}

/// The long-term exceedance curve, with and without the springing band.
pub fn exceedance_plot(r: &RouteResult) -> Result<String, PlotError> {
    let v = &r.long_term_vbm;
    let curve = |k: usize| -> Vec<(f64, f64)> {
        v.curve
            .iter()
            .filter(|p| p[k] > 0.0)
            .map(|p| (p[0] / 1e6, p[k].log10()))
            .filter(|p| p.1 >= -12.0)
            .collect()
    };
    let level = v.probability_per_cycle.log10();
    svg(
        &[Panel {
            title: "Long-term midship vertical bending moment".into(),
            x_label: "midship VBM amplitude M (MN m)".into(),
            y_label: "log₁₀ Q(M), probability of exceedance per cycle".into(),
            series: vec![
                Series::new("with springing", curve(1)),
                Series {
                    label: "wave-frequency band only".into(),
                    points: curve(2),
                    style: Style::Dashed,
                },
                Series {
                    label: format!("{:.0e} per cycle", v.probability_per_cycle),
                    points: vec![
                        (0.0, level),
                        (v.curve.last().map_or(0.0, |p| p[0] / 1e6), level),
                    ],
                    style: Style::Dashed,
                },
            ],
            ..Default::default()
        }],
        1,
        1,
    )
}

/// The damage share by heading, one line per speed.
pub fn operating_plot(r: &RouteResult) -> Result<String, PlotError> {
    let mut speeds: Vec<f64> = Vec::new();
    for o in &r.operating {
        if !speeds.contains(&o.speed_knots) {
            speeds.push(o.speed_knots);
        }
    }
    let series = speeds
        .iter()
        .map(|&u| {
            let mut points: Vec<(f64, f64)> = r
                .operating
                .iter()
                .filter(|o| o.speed_knots == u)
                .map(|o| (o.heading_deg, 100.0 * o.damage_share))
                .collect();
            points.sort_by(|a, b| a.0.total_cmp(&b.0));
            Series::new(format!("{u} kn"), points)
        })
        .collect();
    svg(
        &[Panel {
            title: "Share of the fatigue damage by heading and speed".into(),
            x_label: "heading β (°, 180 = head seas)".into(),
            y_label: "share of the annual damage (%)".into(),
            series,
            ..Default::default()
        }],
        1,
        1,
    )
}
