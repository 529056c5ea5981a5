//! Plausibility checks across fields (issue [1/7] item 2): values that are
//! each valid but together cannot be meant are errors, unusual ones are
//! warnings; both name the fields and the likely cause. The three unit
//! mistakes of a new user are caught: a length in feet, a draft in feet,
//! a mass per length in t/m.

use springing::assessment::Assessment;
use springing::ship::Ship;
use std::path::Path;

/// The shipped box barge (L 100 m, B 10 m, T 2.5 m, 25 t/m), edited.
fn barge(edits: &[(&str, &str)]) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/box-barge.toml");
    let mut text = std::fs::read_to_string(path).expect("shipped file");
    for (a, b) in edits {
        assert!(text.contains(a), "{a}");
        text = text.replacen(a, b, 1);
    }
    text
}

/// The same barge with three offsets stations (a 10 m × 2.5 m box, sides
/// to 4 m) instead of the parametric form.
fn offsets_barge(edits: &[(&str, &str)]) -> String {
    let hull = "[hull]\ndraft = 2.5\n\
        [[hull.station]]\nx = 0.0\noffsets = [[0.0, 0.0], [5.0, 0.0], [5.0, 4.0]]\n\
        [[hull.station]]\nx = 50.0\noffsets = [[0.0, 0.0], [5.0, 0.0], [5.0, 4.0]]\n\
        [[hull.station]]\nx = 100.0\noffsets = [[0.0, 0.0], [5.0, 0.0], [5.0, 4.0]]\n";
    let text = barge(&[]);
    let cut = text.find("[hull]").expect("hull table");
    let mut text = format!("{}{hull}", &text[..cut]);
    for (a, b) in edits {
        assert!(text.contains(a), "{a}");
        text = text.replacen(a, b, 1);
    }
    text
}

fn error(text: &str) -> String {
    Ship::from_toml(text, Path::new("p.toml"))
        .expect_err("must be refused")
        .to_string()
}

fn warnings(text: &str) -> Vec<String> {
    Ship::from_toml(text, Path::new("p.toml"))
        .expect("accepted")
        .warnings
        .iter()
        .map(|w| w.to_string())
        .collect()
}

#[test]
fn a_length_in_feet_is_refused_with_the_conversion() {
    let msg = error(&offsets_barge(&[(
        "length_pp = 100.0",
        "length_pp = 328.0",
    )]));
    assert!(
        msg.contains("ship.length_pp = 328: the structure stations span 0.00 … 100.00 m, 30 % of length_pp; units? length_pp = 328 looks like feet (328 ft = 99.97 m)"),
        "{msg}"
    );
    // Not feet, but the girder covers 40 % of L_pp: still not meant.
    let msg = error(&offsets_barge(&[(
        "length_pp = 100.0",
        "length_pp = 250.0",
    )]));
    assert!(
        msg.contains("ship.length_pp = 250: the structure stations span 0.00 … 100.00 m, 40 % of length_pp: a hull girder and hull running (nearly) from the AP to the FP"),
        "{msg}"
    );
    // 83 %: unusual, a warning.
    let w = warnings(&offsets_barge(&[(
        "length_pp = 100.0",
        "length_pp = 120.0",
    )]));
    assert!(
        w.iter().any(|w| w.contains("ship.length_pp = 120: the structure stations span 0.00 … 100.00 m, 83 % of length_pp: usually they run from the AP to the FP")),
        "{w:?}"
    );
    // A structure in feet against a length in metres.
    let msg = error(&barge(&[("x = [0.0, 100.0]", "x = [0.0, 328.0]")]));
    assert!(
        msg.contains("structure.x[1] = 328: a station inside [0, length_pp = 100] m; units? structure.x = 328 looks like feet (328 ft = 99.97 m)"),
        "{msg}"
    );
}

#[test]
fn a_draft_in_feet_is_refused_with_the_conversion() {
    // Offsets: the draft is above every section.
    let msg = error(&offsets_barge(&[("draft = 2.5", "draft = 8.2")]));
    assert!(
        msg.contains("hull.draft = 8.2: a draft below the top of the sections: every station's offsets end below it (highest point z = 4 m); units? hull.draft = 8.2 looks like feet (8.2 ft = 2.50 m)"),
        "{msg}"
    );
    assert_eq!(
        msg.matches("\n  - ").count(),
        1,
        "one error, not one per station: {msg}"
    );
    // Parametric box: the displacement is 3.28 times the mass.
    let msg = error(&barge(&[("draft = 2.5", "draft = 8.2")]));
    assert!(
        msg.contains("(-69.512 %): mass equal to the displacement within analysis.equilibrium_tolerance = 0.01; units? the draft or the hull offsets look like feet (1 ft = 0.3048 m); to balance, add 5.7000e6 kg at x = 50.00 m"),
        "{msg}"
    );
}

#[test]
fn a_mass_per_length_in_tonnes_is_refused() {
    let msg = error(&barge(&[(
        "mass_per_length = [25000.0, 25000.0]",
        "mass_per_length = [25.0, 25.0]",
    )]));
    assert!(
        msg.contains("structure.mass_per_length = total mass 2.500000e3 kg against displacement rho*V = 2.500000e6 kg (-99.900 %)")
            && msg.contains("units? structure.mass_per_length looks like t/m (kg/m is 1000 times that)"),
        "{msg}"
    );
}

#[test]
fn unusual_proportions_and_astern_running_are_warnings() {
    let w = warnings(&barge(&[(
        "[hull]",
        "[[condition]]\nspeed_knots = -5.0\nheading_deg = 180.0\n\n[hull]",
    )]));
    assert!(
        w.iter().any(|w| w == "condition[0].speed_knots = -5: a negative speed is astern running (the ship moves stern first, toward −x), as docs/ship-format.md documents; the results are for that"),
        "{w:?}"
    );
    // B/T = 10 / 0.9 = 11: a warning naming the ratio (the mass is
    // scaled so that the file stays in equilibrium).
    let w = warnings(&barge(&[
        ("draft = 2.5", "draft = 0.9"),
        (
            "mass_per_length = [25000.0, 25000.0]",
            "mass_per_length = [9000.0, 9000.0]",
        ),
    ]));
    assert!(
        w.iter().any(|w| w
            .contains("hull.draft = 0.9: B/T = 11.11 (waterline beam 10.00 m): ships have 1.5–6")),
        "{w:?}"
    );
    assert!(warnings(&barge(&[])).is_empty());
}

/// `check` and the equilibrium error give the point mass that balances a
/// file: adding it makes mass = ρ∇ and x_G = x_B exactly.
#[test]
fn the_balancing_mass_balances() {
    // 10 % heavier aft half: accepted with tolerance 0.5, then balanced.
    let text = barge(&[
        (
            "mass_per_length = [25000.0, 25000.0]",
            "mass_per_length = [27000.0, 20000.0]",
        ),
        (
            "flexible_modes = 6",
            "flexible_modes = 6\nequilibrium_tolerance = 0.5",
        ),
    ]);
    let ship = Ship::from_toml(&text, Path::new("p.toml")).expect("accepted");
    let b = ship.balancing_mass().expect("hull");
    let x = b.x.expect("on the girder");
    let e = ship.equilibrium().expect("hull");
    let mass = e.mass + b.mass;
    let xg = (e.mass * e.centre_of_gravity + b.mass * x) / mass;
    assert!((mass / e.displacement - 1.0).abs() < 1e-12);
    assert!((xg - e.centre_of_buoyancy).abs() < 1e-9 * ship.length_pp);
    assert!(
        b.to_string()
            .starts_with("to balance, add 1.5000e5 kg at x = "),
        "{b}"
    );
}

/// Kumai's empirical 2-node frequency (Kumai 1968, as used in ship
/// vibration practice): for the shipped 1000-footer it is within 20 % of
/// the engine's wet 2-node frequency (0.28 against 0.33 Hz); a shear
/// stiffness 10 000 times too small (kN/10) puts the engine far from it, and the run
/// says so.
#[test]
fn a_two_node_frequency_far_from_kumai_is_reported() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let ship = Ship::from_file(&root.join("ships/great-lakes-1000ft.toml")).expect("shipped");
    let kumai = ship.kumai_two_node_frequency().expect("hull");
    assert!((kumai - 0.28).abs() < 0.01, "Kumai {kumai}");
    let text = barge(&[(
        "shear_stiffness = [5.0e10, 5.0e10]",
        "shear_stiffness = [5.0e6, 5.0e6]",
    )]);
    let ship = Ship::from_toml(&text, Path::new("p.toml")).expect("valid");
    let a = Assessment::new(&ship, &|_, _, _| {}).expect("runs");
    let w: Vec<&String> = a.warnings.iter().filter(|w| w.contains("Kumai")).collect();
    assert_eq!(w.len(), 1, "{:?}", a.warnings);
    assert!(
        w[0].contains("× Kumai's empirical estimate")
            && w[0].contains("check the units of structure.bending_stiffness (N m²)"),
        "{}",
        w[0]
    );
}

/// A condition's or an area's `water_depth` leaving a keel clearance below
/// 20 % of the draft is accepted with a warning on the theory's validity
/// that names the field (docs/theory.md §4.13); the clearance is measured
/// from the hull's deepest point. 2.8 m under a 2.5 m draft: 12 %.
#[test]
fn a_shallow_keel_clearance_is_a_warning() {
    let text = format!(
        "{}\n[[condition]]\nspeed_knots = 0.0\nheading_deg = 180.0\nwater_depth = 2.8\n\n[[condition]]\nspeed_knots = 0.0\nheading_deg = 180.0\nwater_depth = 5.0\n",
        barge(&[])
    );
    let w = warnings(&text);
    let shallow: Vec<&String> = w.iter().filter(|m| m.contains("water_depth")).collect();
    assert_eq!(shallow.len(), 1, "{w:?}");
    assert!(
        shallow[0].contains("condition[0].water_depth")
            && shallow[0].contains("keel clearance above 20 %")
            && shallow[0].contains("it is 12.0 %"),
        "{}",
        shallow[0]
    );
}
