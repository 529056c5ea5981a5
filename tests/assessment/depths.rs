//! Several water depths in one file (docs/theory.md §4.13,
//! `src/assessment/depths.rs`): conditions and route areas with a
//! `water_depth` of their own are solved at it, the others in the run's
//! water, and the route assembles each area from the responses at its own
//! depth. Reference: the same file run whole at each depth (every depth
//! field removed, `Ship::at_depth` for the finite one). Every depth's plan
//! spans the whole file's spectra, and the file has the same headings at
//! both depths, so the default wave grids and the section frequencies
//! coincide with the reference runs'.

use super::route::{barge, sea_state};
use springing::assessment::Assessment;
use springing::ship::Ship;

/// Conditions: 6 kn at 180° (run's water), 150° at h = 5 m (h/T = 2),
/// 150° (run's water); route: "open" (a quarter of the time, run's water)
/// and "shallow" (h = 5 m), operating at 180° and 120°. With `depths` false
/// every `water_depth` is left out.
fn file(depths: bool) -> Ship {
    let depth = |h: f64| {
        if depths {
            format!("water_depth = {h}\n")
        } else {
            String::new()
        }
    };
    let extra = format!(
        "[[condition]]\nspeed_knots = 6.0\nheading_deg = 180.0\n\n\
         [[condition]]\nspeed_knots = 6.0\nheading_deg = 150.0\n{}\n\
         [[condition]]\nspeed_knots = 6.0\nheading_deg = 150.0\n\n{}\n\
         [[area]]\nname = \"open\"\nfraction_of_time = 0.25\nhs = [2.0]\ntp = [6.0]\nprobability = [[1.0]]\nspectrum = \"jonswap\"\n\n\
         [[area]]\nname = \"shallow\"\nfraction_of_time = 0.75\nhs = [1.0, 2.0]\ntp = [5.0]\nprobability = [[0.5], [0.5]]\nspectrum = \"jonswap\"\n{}\n\
         [[operating]]\nspeed_knots = 6.0\nheading_deg = 180.0\nprobability = 0.4\n\n\
         [[operating]]\nspeed_knots = 6.0\nheading_deg = 120.0\nprobability = 0.6\n",
        depth(5.0),
        sea_state(2.0, 6.0),
        depth(5.0)
    );
    barge(&extra, 1.0)
}

fn run(ship: &Ship) -> Assessment {
    Assessment::new(ship, &|_, _, _| {}).expect("runs")
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

/// The conditions are numbered the file's first, in its order, then the
/// route's per depth; each carries its depth; every result (sea-state
/// fatigue, wet modes, each area's annual damage) equals the whole-file
/// run at that depth to 1e-12 (the same numbers by another path through
/// the engine), and the shallow area's damage differs from what deep water
/// would give by far more (so the depth is not lost on the way).
#[test]
fn each_depth_is_solved_as_a_run_of_its_own() {
    let ship = file(true);
    assert_eq!(ship.depths(), vec![None, Some(5.0)]);
    let a = run(&ship);
    let deep = run(&file(false));
    let shallow = run(&file(false)
        .at_depth(Some(5.0), "water_depth")
        .expect("valid"));

    let listed: Vec<(f64, f64, Option<f64>)> = a
        .conditions
        .iter()
        .map(|c| {
            let k = &c.response.condition;
            (k.speed_knots, k.heading_deg, c.water_depth)
        })
        .collect();
    assert_eq!(
        listed,
        vec![
            (6.0, 180.0, None),
            (6.0, 150.0, Some(5.0)),
            (6.0, 150.0, None),
            (6.0, 120.0, None),
            (6.0, 180.0, Some(5.0)),
            (6.0, 120.0, Some(5.0)),
        ]
    );

    // The reference runs list 180°, 150°, 150°, 120° (the route's 120°
    // appended): the same condition in the same water.
    let reference = |depth: Option<f64>, heading: f64| {
        let r = if depth.is_some() { &shallow } else { &deep };
        r.conditions
            .iter()
            .find(|c| c.response.condition.heading_deg == heading)
            .expect("in the reference")
    };
    let mut worst: f64 = 0.0;
    for c in &a.conditions {
        let r = reference(c.water_depth, c.response.condition.heading_deg);
        let (x, y) = (&c.sea_states[0], &r.sea_states[0]);
        worst = worst
            .max(relative(
                x.bending_moment_midship.rms,
                y.bending_moment_midship.rms,
            ))
            .max(relative(x.fatigue[0].dirlik, y.fatigue[0].dirlik));
    }
    let two_node = |w: &[springing::response::wet::WetMode]| {
        w.iter()
            .find(|m| m.kind.is_two_node())
            .expect("2-node")
            .omega
    };
    assert_eq!(a.wet_at_file_depths.len(), 1);
    assert_eq!(a.wet_at_file_depths[0].water_depth, Some(5.0));
    worst = worst
        .max(relative(two_node(&a.wet), two_node(&deep.wet)))
        .max(relative(
            two_node(a.wet_at(Some(5.0))),
            two_node(&shallow.wet),
        ));

    let route = a.route.as_ref().expect("route");
    let (open, shallow_area) = (&route.areas[0], &route.areas[1]);
    assert_eq!(
        (open.water_depth, shallow_area.water_depth),
        (None, Some(5.0))
    );
    let from_deep = &deep.route.as_ref().expect("route").areas;
    let from_shallow = &shallow.route.as_ref().expect("route").areas;
    worst = worst
        .max(relative(
            open.annual_damage[0],
            from_deep[0].annual_damage[0],
        ))
        .max(relative(
            shallow_area.annual_damage[0],
            from_shallow[1].annual_damage[0],
        ));
    let total: f64 = route.areas.iter().map(|x| x.annual_damage[0]).sum();
    worst = worst.max(relative(route.annual_damage[0].dirlik, total));
    println!("largest departure from the whole-file runs: {worst:.2e}");
    assert!(worst < 1e-12, "{worst:e}");

    let change = shallow_area.annual_damage[0] / from_deep[1].annual_damage[0];
    println!("shallow area's damage at h = 5 m over deep water: {change:.3}");
    assert!((change - 1.0).abs() > 0.05, "{change}");
}

/// A file without a condition in the run's water still has the run's wet
/// modes (group 0 is solved for them) but reports only its own conditions.
#[test]
fn a_file_wholly_at_its_own_depth_reports_only_its_conditions() {
    let extra = format!(
        "[[condition]]\nspeed_knots = 0.0\nheading_deg = 180.0\nwater_depth = 5.0\n\n{}",
        sea_state(1.0, 5.0)
    );
    let ship = barge(&extra, 1.0);
    let a = run(&ship);
    assert_eq!(a.conditions.len(), 1);
    assert_eq!(a.conditions[0].water_depth, Some(5.0));
    assert!(a.wet.iter().any(|w| w.kind.is_two_node()));
    assert!(a.wet_at(Some(5.0)).iter().any(|w| w.kind.is_two_node()));
    let (deep, shallow) = (
        a.wet
            .iter()
            .find(|w| w.kind.is_two_node())
            .expect("2-node")
            .omega,
        a.wet_at(Some(5.0))
            .iter()
            .find(|w| w.kind.is_two_node())
            .expect("2-node")
            .omega,
    );
    assert!(shallow < deep, "{shallow} vs {deep}");
}
