//! The route assessment (docs/theory.md §9.11) against the short-term
//! statistics of the same sea states run as `[[sea_state]]` entries: annual
//! damage, the long-term extremes by an independent quadrature of the
//! mixture, and the springing increase factor's limits.

use springing::assessment::Assessment;
use springing::ship::{Operating, Ship, HOURS_PER_YEAR};
use std::path::Path;

/// The shipped box barge (100 × 10 × 2.5 m) with fatigue data, the
/// conditions and sea states given in `extra` and stiffness × `stiffen`.
pub fn barge(extra: &str, stiffen: f64) -> Ship {
    let text = format!(
        r#"
[ship]
name = "route barge"
length_pp = 100.0
water_density = 1000.0
gravity = 9.81

[structure]
x = [0.0, 100.0]
mass_per_length = [25000.0, 25000.0]
rotary_inertia_per_length = [56250.0, 56250.0]
bending_stiffness = [{ei:e}, {ei:e}]
shear_stiffness = [{ga:e}, {ga:e}]

[structure.damping]
modal_damping_ratio = 0.01

[analysis]
elements = 40
flexible_modes = 3
section_frequencies = 24

[hull]
form = "box"
beam = 10.0
draft = 2.5
stations = 21

[fatigue]
section_modulus = 2.0
design_life_years = 20.0
time_at_sea_fraction = 0.5

[fatigue.sn_curve]
m = 3.0
log_a = 12.164
knee_cycles = 1.0e7
m_after_knee = 5.0

{extra}
"#,
        ei = 2.0e11 * stiffen,
        ga = 5.0e10 * stiffen
    );
    Ship::from_toml(&text, Path::new("route-barge.toml")).expect("valid file")
}

pub fn sea_state(hs: f64, tp: f64) -> String {
    format!(
        "[[sea_state]]\nname = \"Hs {hs} Tp {tp}\"\nspectrum = \"jonswap\"\nsignificant_height = {hs}\npeak_period = {tp}\nduration_hours = 1.0\n"
    )
}

/// Acceptance: one area, one H_s–T_p cell of probability 1, one operating
/// condition. The annual damage is the damage rate of the same sea state
/// (run as a `[[sea_state]]` in the same condition) times the hours at sea
/// per year (to 1e-12: the same numbers summed once); the long-term extreme
/// at 1e-8 per cycle is σ √(2 ln 1e8) of that sea state's Rayleigh peaks
/// and the design-life extreme σ √(2 ln N), N = T_life / T_z (to 1e-6).
#[test]
fn one_cell_is_its_sea_state() {
    let extra = format!(
        "[[condition]]\nspeed_knots = 6.0\nheading_deg = 180.0\n\n{}\n\
         [[area]]\nname = \"one\"\nfraction_of_time = 1.0\nhs = [2.0]\ntp = [6.0]\nprobability = [[1.0]]\nspectrum = \"jonswap\"\n\n\
         [[operating]]\nspeed_knots = 6.0\nheading_deg = 180.0\nprobability = 1.0\n",
        sea_state(2.0, 6.0)
    );
    let ship = barge(&extra, 1.0);
    let a = Assessment::new(&ship, &|_, _, _| {}).expect("runs");
    let route = a.route.as_ref().expect("route");
    let sea = &a.conditions[0].sea_states[0];
    let hours = HOURS_PER_YEAR * 0.5;
    let d = &route.annual_damage[0];
    let rate = &sea.fatigue[0];
    for (engine, reference) in [
        (d.dirlik, rate.dirlik * hours),
        (d.narrow_band, rate.narrow_band * hours),
        (
            d.dirlik_wave_frequency_only,
            rate.dirlik_without_springing * hours,
        ),
    ] {
        println!("annual damage {engine:.9e} vs {reference:.9e}");
        assert!((engine / reference - 1.0).abs() < 1e-12);
    }
    assert!((d.fatigue_life_years * d.dirlik - 1.0).abs() < 1e-12);
    let sigma = sea.bending_moment_midship.rms;
    let v = &route.long_term_vbm;
    let expected = sigma * (2.0 * 1e8f64.ln()).sqrt();
    println!("1e-8 extreme {:.9e} vs {expected:.9e}", v.hogging);
    assert!((v.hogging / expected - 1.0).abs() < 1e-6);
    assert_eq!(v.hogging, v.sagging);
    let cycles = 20.0 * hours * 3600.0 / sea.bending_moment_midship.zero_crossing_period;
    assert!((v.design_life_cycles / cycles - 1.0).abs() < 1e-12);
    let life = sigma * (2.0 * cycles.ln()).sqrt();
    assert!((v.design_life_extreme / life - 1.0).abs() < 1e-6);
}

/// The weights are f_a p_c p_o: two areas (a quarter and three quarters of
/// the time), each one cell, and two headings with probabilities 0.4 and
/// 0.6; the annual damage is the hours at sea times Σ f_a p_o d(a, o) of the
/// four sea-state runs (to 1e-12).
#[test]
fn weights_are_area_times_cell_times_operating() {
    let extra = format!(
        "[[condition]]\nspeed_knots = 6.0\nheading_deg = 180.0\n\n[[condition]]\nspeed_knots = 6.0\nheading_deg = 150.0\n\n{}{}\n\
         [[area]]\nname = \"quarter\"\nfraction_of_time = 0.25\nhs = [2.0]\ntp = [6.0]\nprobability = [[1.0]]\nspectrum = \"jonswap\"\n\n\
         [[area]]\nname = \"rest\"\nfraction_of_time = 0.75\nhs = [1.0]\ntp = [5.0]\nprobability = [[1.0]]\nspectrum = \"jonswap\"\n\n\
         [[operating]]\nspeed_knots = 6.0\nheading_deg = 180.0\nprobability = 0.4\n\n\
         [[operating]]\nspeed_knots = 6.0\nheading_deg = 150.0\nprobability = 0.6\n",
        sea_state(2.0, 6.0),
        sea_state(1.0, 5.0)
    );
    let ship = barge(&extra, 1.0);
    let a = Assessment::new(&ship, &|_, _, _| {}).expect("runs");
    let d =
        |condition: usize, sea: usize| a.conditions[condition].sea_states[sea].fatigue[0].dirlik;
    let expected = HOURS_PER_YEAR
        * 0.5
        * (0.25 * (0.4 * d(0, 0) + 0.6 * d(1, 0)) + 0.75 * (0.4 * d(0, 1) + 0.6 * d(1, 1)));
    let route = a.route.as_ref().expect("route");
    println!(
        "annual damage {:.9e} vs {expected:.9e}",
        route.annual_damage[0].dirlik
    );
    assert!((route.annual_damage[0].dirlik / expected - 1.0).abs() < 1e-12);
    let shares: f64 = route.areas.iter().map(|x| x.damage_share).sum();
    assert!((shares - 1.0).abs() < 1e-12);
}

/// Acceptance: a 2 × 2 table with a speed that falls with H_s. Reference: the same four sea states run as
/// `[[sea_state]]` entries in the two conditions; weights f_a p_c p_o by
/// hand; the long-term level at 1e-8 from the mixture of their Rayleigh
/// densities integrated by Simpson's rule and bisected on that integral
/// (independent of the engine's closed-form sum). Tolerance 1e-6: the
/// bisection and quadrature errors are below 1e-9.
#[test]
fn a_two_by_two_table_is_the_weighted_mixture() {
    let (hs, tp) = ([1.0, 2.5], [5.0, 7.0]);
    let p = [[0.4, 0.25], [0.2, 0.15]];
    let mut extra = String::from(
        "[[condition]]\nspeed_knots = 6.0\nheading_deg = 180.0\n\n[[condition]]\nspeed_knots = 3.0\nheading_deg = 150.0\n\n",
    );
    for h in hs {
        for t in tp {
            extra += &sea_state(h, t);
        }
    }
    extra += "\n[[area]]\nname = \"table\"\nfraction_of_time = 1.0\nhs = [1.0, 2.5]\ntp = [5.0, 7.0]\ncounts = [[40.0, 25.0], [20.0, 15.0]]\nspectrum = \"jonswap\"\n\n\
              [[operating]]\nspeed_knots = 6.0\nheading_deg = 180.0\nprobability = 1.0\nhs_max = 2.0\n\n\
              [[operating]]\nspeed_knots = 3.0\nheading_deg = 150.0\nprobability = 1.0\nhs_min = 2.0\n";
    let ship = barge(&extra, 1.0);
    let a = Assessment::new(&ship, &|_, _, _| {}).expect("runs");
    let route = a.route.as_ref().expect("route");
    // (weight, σ, ν, Dirlik rate) of each cell: H_s 1 in condition 0, 2.5 in 1.
    let mut parts = Vec::new();
    for (r, _) in hs.iter().enumerate() {
        for (c, _) in tp.iter().enumerate() {
            let sea = &a.conditions[r].sea_states[2 * r + c];
            let st = &sea.bending_moment_midship;
            parts.push((
                p[r][c],
                st.rms,
                1.0 / st.zero_crossing_period,
                sea.fatigue[0].dirlik,
            ));
        }
    }
    let hours = HOURS_PER_YEAR * 0.5;
    let damage: f64 = hours * parts.iter().map(|x| x.0 * x.3).sum::<f64>();
    let d = &route.annual_damage[0];
    println!("annual damage {:.9e} vs {damage:.9e}", d.dirlik);
    assert!((d.dirlik / damage - 1.0).abs() < 1e-12);

    let rate: f64 = parts.iter().map(|x| x.0 * x.2).sum();
    let density = |m: f64| -> f64 {
        parts
            .iter()
            .map(|&(w, s, nu, _)| w * nu * m / (s * s) * (-0.5 * (m / s).powi(2)).exp())
            .sum::<f64>()
            / rate
    };
    let top = parts.iter().map(|x| x.1).fold(0.0, f64::max);
    let exceedance = |m: f64| -> f64 {
        let (a, b, n) = (m, m + 14.0 * top, 20_000);
        let h = (b - a) / n as f64;
        let inner: f64 = (1..n)
            .map(|i| density(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 })
            .sum();
        (density(a) + density(b) + inner) * h / 3.0
    };
    let (mut lo, mut hi) = (0.0, 10.0 * top);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if exceedance(mid) > 1e-8 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let reference = 0.5 * (lo + hi);
    let v = &route.long_term_vbm;
    println!(
        "1e-8 extreme {:.9e} vs quadrature {reference:.9e}",
        v.hogging
    );
    assert!((v.hogging / reference - 1.0).abs() < 1e-6);
    assert_eq!(route.components, 4);
    let shares: f64 = route.top_cells.iter().map(|c| c.damage_share).sum();
    assert!(
        (shares - 1.0).abs() < 1e-12,
        "four cells hold all the damage"
    );
}

/// Acceptance: the springing increase factor is 1 for a hull made very
/// stiff (EI and kGA × 1e4: the 2-node frequency moves far above every
/// encounter frequency of the lake seas, so no damage is left in the
/// springing band; to 1e-6) and above 1 for the shipped 1000-footer in head
/// seas at its service speed (its 2-node resonance lies in the lake seas'
/// encounter band).
#[test]
fn the_springing_increase_factor_is_one_for_a_rigid_hull_and_above_one_for_the_laker() {
    let extra = "[[area]]\nname = \"lake\"\nfraction_of_time = 1.0\nhs = [1.0, 2.0]\ntp = [4.0, 6.0]\nprobability = [[0.5, 0.2], [0.1, 0.2]]\nspectrum = \"jonswap\"\n\n\
                 [[operating]]\nspeed_knots = 8.0\nheading_deg = 180.0\nprobability = 1.0\n";
    let stiff = barge(extra, 1e4);
    let a = Assessment::new(&stiff, &|_, _, _| {}).expect("runs");
    let f = a.route.as_ref().expect("route").annual_damage[0].springing_increase_factor;
    println!("very stiff barge: factor {f}");
    assert!((f - 1.0).abs() < 1e-6);

    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut laker = Ship::from_file(&root.join("ships/great-lakes-1000ft.toml")).expect("shipped");
    let route = laker.route.as_mut().expect("the shipped laker has a route");
    route.operating = vec![Operating {
        condition: springing::ship::Condition::from_knots_and_degrees(14.0, 180.0),
        probability: 1.0,
        hs_range: (0.0, f64::INFINITY),
    }];
    laker
        .conditions
        .retain(|c| c.speed_knots == 14.0 && c.heading_deg == 180.0);
    laker.sea_states.clear();
    let a = Assessment::new(&laker, &|_, _, _| {}).expect("runs");
    let f = a.route.as_ref().expect("route").annual_damage[0].springing_increase_factor;
    println!("1000-footer, 14 kn head seas: factor {f}");
    // Lake seas hardly load a 300 m hull below the springing band: the
    // factor is far above 1 (measured 1564).
    assert!(f > 10.0);
}
