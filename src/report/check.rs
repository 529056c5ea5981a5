//! `springing check`: a summary of a validated ship file.

use crate::ship::{PiecewiseLinear, Ship};
use std::fmt::Write;

/// Summary text: principal data, total mass, x_G, extent and the range of
/// every distribution.
pub fn summary(ship: &Ship) -> String {
    let s = &ship.structure;
    let mut out = String::new();
    let _ = writeln!(out, "{}: OK", ship.file.display());
    let _ = writeln!(out, "ship                 {}", ship.name);
    let _ = writeln!(out, "length_pp            {:.3} m", ship.length_pp);
    let _ = writeln!(out, "water_density        {:.1} kg/m3", ship.water.density);
    let _ = writeln!(out, "gravity              {:.4} m/s2", ship.water.gravity);
    let _ = writeln!(
        out,
        "structure extent     {:.3} .. {:.3} m from AP ({:.3} m)",
        s.start(),
        s.end(),
        s.end() - s.start()
    );
    let _ = writeln!(
        out,
        "total mass           {:.6e} kg ({} point masses, {:.6e} kg)",
        s.total_mass(),
        s.point_masses.len(),
        s.point_masses.iter().map(|p| p.mass).sum::<f64>() + 0.0
    );
    let _ = writeln!(
        out,
        "x_G                  {:.4} m from AP",
        s.centre_of_gravity()
    );
    let rows: [(&str, &PiecewiseLinear, &str); 4] = [
        ("mass_per_length", &s.mass_per_length, "kg/m"),
        (
            "rotary_inertia_per_length",
            &s.rotary_inertia_per_length,
            "kg m",
        ),
        ("bending_stiffness", &s.bending_stiffness, "N m2"),
        ("shear_stiffness", &s.shear_stiffness, "N"),
    ];
    for (name, d, unit) in rows {
        let _ = writeln!(
            out,
            "{name:<26} min {:.6e}  max {:.6e} {unit}",
            d.min(),
            d.max()
        );
    }
    let _ = writeln!(
        out,
        "analysis             {} elements, {} flexible modes",
        ship.analysis.elements, ship.analysis.flexible_modes
    );
    if let (Some(h), Some(e)) = (&ship.hull, ship.equilibrium()) {
        let _ = writeln!(
            out,
            "hull                 {} stations, draft {:.3} m, displacement {:.6e} kg",
            h.stations.len(),
            h.draft,
            e.displacement
        );
        let _ = writeln!(
            out,
            "equilibrium          mass/displacement {:+.3} %, x_G - x_B = {:+.4} m ({:+.3} % of L_pp); tolerance {} ",
            100.0 * e.mass_imbalance,
            e.centre_of_gravity - e.centre_of_buoyancy,
            100.0 * e.trim_imbalance,
            ship.analysis.equilibrium_tolerance
        );
    }
    if let Some(b) = ship.balancing_mass() {
        if b.mass.abs() > 1e-6 * s.total_mass()
            || b.moment.abs() > 1e-6 * s.total_mass() * ship.length_pp
        {
            let _ = writeln!(out, "balance              {b}");
        }
    }
    if let Some(f) = ship.kumai_two_node_frequency() {
        let _ = writeln!(
            out,
            "Kumai (1968)         empirical wet 2-node frequency {f:.3} Hz (I = EI(L/2)/E with E = {:.3e} Pa of steel); `springing run` compares",
            crate::ship::STEEL_YOUNGS_MODULUS
        );
    }
    if let Some((gm, km, kg)) = ship.metacentric_height() {
        let _ = writeln!(
            out,
            "horizontal plane     GM = {gm:.3} m (KM {km:.3} m, KG {kg:.3} m above the baseline); {} flexible horizontal/torsional modes; viscous roll damping {:.1} % of critical (docs/theory.md §11)",
            ship.analysis.horizontal_modes,
            100.0 * ship.analysis.roll_damping_ratio
        );
    }
    let depth = |d: Option<f64>| match d {
        Some(h) => format!(", water depth {h} m"),
        None => String::new(),
    };
    for (i, c) in ship.conditions.iter().enumerate() {
        let _ = writeln!(
            out,
            "condition[{i}]         {} kn ({:.3} m/s), heading {} deg{}",
            c.speed_knots,
            c.speed,
            c.heading_deg,
            depth(c.water_depth)
        );
    }
    if let Some(r) = &ship.route {
        for (i, a) in r.areas.iter().enumerate() {
            let mean_hs: f64 = a
                .cells
                .iter()
                .map(|(_, _, c)| c.probability * c.sea.significant_height)
                .sum();
            let _ = writeln!(
                out,
                "area[{i}]              {}: {:.3} of the time at sea, {} of {} Hs-Tp classes occupied, mean Hs {mean_hs:.2} m{}",
                a.name,
                a.fraction_of_time,
                a.cells.len(),
                a.hs.len() * a.tp.len(),
                depth(a.water_depth)
            );
        }
        let _ = writeln!(
            out,
            "route                {} operating entries, {} speed/heading pairs; time at sea {} of the year ({:.0} h), design life {} years; extremes at {:.0e} per cycle",
            r.operating.len(),
            r.conditions().len(),
            r.time_at_sea_fraction,
            r.hours_at_sea_per_year(),
            r.design_life_years,
            r.probability_per_cycle
        );
    }
    let depths: Vec<String> = ship
        .depths()
        .iter()
        .map(|d| d.map_or("deep".to_string(), |h| format!("{h} m")))
        .collect();
    if depths.len() > 1 {
        let _ = writeln!(
            out,
            "water depths         {} (`springing run` solves each on its own)",
            depths.join(", ")
        );
    } else {
        let _ = writeln!(out, "water depth          {}", depths[0]);
    }
    for w in &ship.warnings {
        let _ = writeln!(out, "warning: {w}");
    }
    out
}
