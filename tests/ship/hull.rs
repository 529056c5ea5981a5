//! `[hull]` geometry: parametric forms against closed forms, the waterline
//! cut, and one error per validation rule naming the station and its x.

use springing::error::InputError;
use springing::ship::Ship;
use std::path::Path;

const BASE: &str = r#"
[ship]
name = "hull test"
length_pp = 100.0
water_density = 1000.0

[structure]
x = [0.0, 100.0]
mass_per_length = [25000.0, 25000.0]
rotary_inertia_per_length = [1.0e5, 1.0e5]
bending_stiffness = [2e11, 2e11]
shear_stiffness = [5e10, 5e10]

[analysis]
# These tests are about geometry; the structure does not float on them.
equilibrium_tolerance = 0.99
"#;

fn parse(hull: &str) -> Result<Ship, InputError> {
    Ship::from_toml(&format!("{BASE}\n{hull}"), Path::new("hull.toml"))
}

fn assert_error(hull: &str, needles: &[&str]) {
    let msg = parse(hull).expect_err("must be rejected").to_string();
    for n in needles {
        assert!(msg.contains(n), "'{n}' not in: {msg}");
    }
}

const TWO_STATIONS: &str = r#"
[hull]
draft = 8.5
[[hull.station]]
x = 10.0
offsets = [[0.0, 0.0], [15.0, 0.0], [16.0, 1.0], [16.0, 12.0]]
[[hull.station]]
x = 90.0
offsets = [[0.0, 0.0], [15.0, 0.0], [16.0, 1.0], [16.0, 12.0]]
"#;

#[test]
fn box_form_has_exact_areas_and_displacement() {
    let s =
        parse("[hull]\nform = \"box\"\nbeam = 10.0\ndraft = 2.5\nstations = 11").expect("valid");
    let h = s.hull.expect("hull");
    assert_eq!(h.stations.len(), 11);
    for st in &h.stations {
        assert!((st.area() - 25.0).abs() < 1e-12 && (st.beam() - 10.0).abs() < 1e-12);
    }
    assert!((h.displacement_volume() - 2500.0).abs() < 1e-9);
}

#[test]
fn wigley_displacement_is_four_ninths_of_lbt() {
    let s = parse("[hull]\nform = \"wigley\"\nbeam = 10.0\ndraft = 6.25\nstations = 41")
        .expect("valid");
    let h = s.hull.expect("hull");
    let exact = 4.0 / 9.0 * 100.0 * 10.0 * 6.25;
    let v = h.displacement_volume();
    // Polygonal sections (24 points) and trapezoidal rule over 41 stations.
    assert!((v / exact - 1.0).abs() < 2e-3, "{v} vs {exact}");
    // End stations have zero breadth, hence zero area.
    assert_eq!(h.stations[0].area(), 0.0);
    assert!(h.stations[0].contour.is_empty());
}

#[test]
fn offsets_are_cut_at_the_waterline_in_engine_coordinates() {
    let h = parse(TWO_STATIONS).expect("valid").hull.expect("hull");
    let c = &h.stations[0].contour;
    assert_eq!(c[0], [0.0, -8.5]);
    assert_eq!(c[c.len() - 1], [16.0, 0.0]);
    // Area: 15 × 8.5 × 2 + the knuckle triangle 2 × ½ × 1 × 1 + 2 × 1 × 7.5.
    let area = 2.0 * (15.0 * 8.5 + 0.5 * 1.0 * 1.0 + 1.0 * 7.5);
    assert!(
        (h.stations[0].area() - area).abs() < 1e-12,
        "{}",
        h.stations[0].area()
    );
}

#[test]
fn each_station_rule_names_the_station_and_its_x() {
    let with = |offsets: &str| {
        TWO_STATIONS.replacen(
            "[[0.0, 0.0], [15.0, 0.0], [16.0, 1.0], [16.0, 12.0]]",
            offsets,
            1,
        )
    };
    assert_error(
        &with("[[0.0, 0.0], [-1.0, 2.0], [16.0, 12.0]]"),
        &["hull.station[0].offsets[1]", "x = 10", "y >= 0"],
    );
    assert_error(
        &with("[[0.0, 0.0], [15.0, 3.0], [16.0, 1.0], [16.0, 12.0]]"),
        &["hull.station[0].offsets[2]", "non-decreasing"],
    );
    assert_error(
        &with("[[2.0, 0.0], [15.0, 0.0], [16.0, 12.0]]"),
        &["hull.station[0].offsets[0]", "centreplane"],
    );
    assert_error(
        &with("[[0.0, 0.0], [15.0, 0.0], [16.0, 5.0]]"),
        &["hull.station[0].offsets[2]", "waterline"],
    );
    assert_error(
        &with("[[0.0, 0.0], [15.0, 0.0], [10.0, 0.0], [16.0, 12.0]]"),
        &["hull.station[0].offsets[2]", "fold back"],
    );
    assert_error(
        &with("[[0.0, 0.0], [15.0, nan], [16.0, 12.0]]"),
        &["hull.station[0].offsets[1]", "finite"],
    );
    assert_error(
        &with("[[0.0, 0.0]]"),
        &["hull.station[0].offsets", "at least two points"],
    );
}

#[test]
fn station_positions_and_counts_are_checked() {
    assert_error(
        &TWO_STATIONS.replace("x = 90.0", "x = 5.0"),
        &["hull.station[1].x", "strictly increasing"],
    );
    assert_error(
        &TWO_STATIONS.replace("x = 90.0", "x = 130.0"),
        &["hull.station[1].x", "130"],
    );
    let one =
        "[hull]\ndraft = 8.5\n[[hull.station]]\nx = 10.0\noffsets = [[0.0, 0.0], [16.0, 12.0]]";
    assert_error(one, &["hull.station", "at least two stations"]);
    let dry = TWO_STATIONS.replace("draft = 8.5", "draft = 0.0");
    assert_error(&dry, &["hull.draft"]);
    let flat = "[hull]\ndraft = 2.0\n[[hull.station]]\nx = 10.0\noffsets = [[0.0, 0.0], [0.0, 12.0]]\n[[hull.station]]\nx = 20.0\noffsets = [[0.0, 0.0], [0.0, 12.0]]";
    assert_error(flat, &["non-zero immersed area"]);
}

#[test]
fn parametric_form_settings_are_checked() {
    assert_error(
        "[hull]\nform = \"box\"\ndraft = 2.0",
        &["hull.beam", "missing"],
    );
    assert_error(
        "[hull]\nform = \"boxy\"\ndraft = 2.0",
        &["hull.form", "boxy"],
    );
    assert_error(
        "[hull]\nform = \"box\"\nbeam = 10.0\ndraft = 2.0\nstations = 1",
        &["hull.stations"],
    );
    assert_error(
        &TWO_STATIONS.replace("draft = 8.5", "draft = 8.5\nbeam = 3.0"),
        &["hull.beam", "only with form"],
    );
    assert_error(&format!("{TWO_STATIONS}\nextra = 1"), &["extra"]);
}

#[test]
fn equilibrium_is_checked_against_the_file_tolerance() {
    let strict = |hull: &str, tol: f64| {
        let text = format!("{BASE}\n{hull}").replace(
            "equilibrium_tolerance = 0.99",
            &format!("equilibrium_tolerance = {tol}"),
        );
        Ship::from_toml(&text, Path::new("eq.toml"))
    };
    // 25 000 kg/m on a 10 m × 2.5 m box in fresh water: exact balance.
    let balanced = "[hull]\nform = \"box\"\nbeam = 10.0\ndraft = 2.5\nstations = 11";
    let e = strict(balanced, 1e-9)
        .expect("balanced")
        .equilibrium()
        .expect("hull");
    assert!(e.mass_imbalance.abs() < 1e-12 && e.trim_imbalance.abs() < 1e-12);
    // 2 % too deep: rejected at 1 %, accepted at 3 %, message names both numbers.
    let deep = balanced.replace("draft = 2.5", "draft = 2.55");
    let msg = strict(&deep, 0.01).expect_err("imbalanced").to_string();
    assert!(
        msg.contains("structure.mass_per_length")
            && msg.contains("displacement")
            && msg.contains("-1.961 %"),
        "{msg}"
    );
    assert!(strict(&deep, 0.03).is_ok());
}

#[test]
fn conditions_and_frequency_grid_are_validated() {
    let hull = "[hull]\nform = \"box\"\nbeam = 10.0\ndraft = 2.5";
    let ok = parse(&format!(
        "{hull}\n[[condition]]\nspeed_knots = 12.0\nheading_deg = 180.0"
    ))
    .expect("valid");
    let c = ok.conditions[0];
    assert!(
        (c.speed - 12.0 * 1852.0 / 3600.0).abs() < 1e-12
            && (c.heading - std::f64::consts::PI).abs() < 1e-15
    );
    assert_error(
        &format!("{hull}\n[[condition]]\nspeed_knots = nan\nheading_deg = 0.0"),
        &["condition[0].speed_knots", "NaN"],
    );
    assert_error(
        &format!("{hull}\n[[condition]]\nspeed_knots = 1.0\nheading_deg = inf"),
        &["condition[0].heading_deg", "inf"],
    );
    assert_error(
        "[[condition]]\nspeed_knots = 1.0\nheading_deg = 0.0",
        &["condition[0]", "[hull]"],
    );
    let grid = |t: &str| {
        BASE.replace(
            "[analysis]",
            &format!("[analysis.frequencies]\n{t}\n\n[analysis]"),
        )
    };
    let msg = Ship::from_toml(
        &grid("min = 2.0\nmax = 1.0\ncount = 10"),
        Path::new("f.toml"),
    )
    .unwrap_err()
    .to_string();
    assert!(msg.contains("analysis.frequencies.max"), "{msg}");
    let msg = Ship::from_toml(
        &grid("min = 0.1\nmax = 1.0\ncount = 1"),
        Path::new("f.toml"),
    )
    .unwrap_err()
    .to_string();
    assert!(msg.contains("analysis.frequencies.count"), "{msg}");
    let ok = Ship::from_toml(
        &grid("min = 0.1\nmax = 3.0\ncount = 30"),
        Path::new("f.toml"),
    )
    .expect("valid");
    assert_eq!(ok.analysis.frequencies.expect("grid").values().len(), 30);
}

/// Wetted stations outside the structure are an error naming the station
/// (their loads would reach no beam element).
#[test]
fn the_hull_must_lie_on_the_girder() {
    let text = r#"
[ship]
name = "short girder"
length_pp = 100.0
water_density = 1000.0

[structure]
x = [10.0, 100.0]
mass_per_length = [25000.0, 25000.0]
rotary_inertia_per_length = [1e5, 1e5]
bending_stiffness = [2e11, 2e11]
shear_stiffness = [5e10, 5e10]

[analysis]
equilibrium_tolerance = 0.5

[hull]
form = "box"
beam = 10.0
draft = 2.5
stations = 11
"#;
    let msg = springing::ship::Ship::from_toml(text, std::path::Path::new("girder.toml"))
        .expect_err("hull off the girder")
        .to_string();
    assert!(
        msg.contains("hull.station[0].x") && msg.contains("[10, 100]"),
        "{msg}"
    );
}
