//! `[[sea_state]]` and `[fatigue]`: every rule names its field and value.

use springing::ship::{Ship, SpectrumShape};
use std::path::Path;

fn barge() -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/box-barge.toml"))
        .expect("shipped file")
}

const SEA: &str = r#"
[[sea_state]]
name = "storm"
spectrum = "jonswap"
significant_height = 4.0
peak_period = 8.0
gamma = 3.3
spreading_exponent = 2
duration_hours = 3.0

[[sea_state]]
name = "swell"
spectrum = "ittc"
significant_height = 2.0
zero_crossing_period = 7.0

[[sea_state]]
name = "developed"
spectrum = "pierson-moskowitz"
significant_height = 3.0

[fatigue]
section_modulus = 1.5
[fatigue.sn_curve]
m = 3.0
log_a = 12.164
knee_cycles = 1.0e7
[[fatigue.location]]
name = "quarter"
x = 25.0
section_modulus = 1.2
"#;

fn parse(text: &str) -> Result<Ship, springing::error::InputError> {
    Ship::from_toml(text, Path::new("sea.toml"))
}

#[test]
fn sea_states_and_fatigue_are_read_in_si_units() {
    let s = parse(&(barge() + SEA)).expect("valid");
    assert_eq!(s.sea_states.len(), 3);
    let storm = &s.sea_states[0];
    assert_eq!(storm.shape, SpectrumShape::Jonswap { gamma: 3.3 });
    assert_eq!(
        (storm.peak_period, storm.duration, storm.spreading_exponent),
        (8.0, 10800.0, 2.0)
    );
    // ITTC from T_z: T_p = 1.4077 T_z.
    assert!((s.sea_states[1].peak_period / 7.0 - 1.407_715_8).abs() < 1e-6);
    // One-parameter PM: ω_p = 0.4012 √(g/H_s) (α = 0.0081).
    let wp = 2.0 * std::f64::consts::PI / s.sea_states[2].peak_period;
    assert!(
        (wp / (9.81f64 / 3.0).sqrt() - 0.401_248).abs() < 1e-5,
        "{wp}"
    );
    let f = s.fatigue.expect("fatigue");
    assert_eq!(f.locations.len(), 2);
    assert_eq!(
        (f.locations[0].name.as_str(), f.locations[0].x),
        ("midship", 50.0)
    );
    assert_eq!(f.sn_curve.m_after_knee, 5.0);
}

#[test]
fn bad_sea_states_and_fatigue_data_name_the_field() {
    let good = barge() + SEA;
    let cases = [
        (
            "significant_height = 4.0",
            "significant_height = -1.0",
            "sea_state[0].significant_height",
            "-1",
        ),
        (
            "peak_period = 8.0",
            "peak_period = 0.1",
            "sea_state[0].peak_period",
            "0.1",
        ),
        ("gamma = 3.3", "gamma = 0.5", "sea_state[0].gamma", "0.5"),
        (
            "spreading_exponent = 2",
            "spreading_exponent = -2",
            "sea_state[0].spreading_exponent",
            "-2",
        ),
        (
            "duration_hours = 3.0",
            "duration_hours = 0.0",
            "sea_state[0].duration_hours",
            "0",
        ),
        (
            "significant_height = 3.0",
            "significant_height = 3.0\npeak_period = 9.0",
            "sea_state[2].peak_period",
            "9",
        ),
        (
            "zero_crossing_period = 7.0",
            "zero_crossing_period = 7.0\npeak_period = 9.0",
            "sea_state[1].zero_crossing_period",
            "7",
        ),
        (
            "zero_crossing_period = 7.0",
            "zero_crossing_period = 7.0\ngamma = 2.0",
            "sea_state[1].gamma",
            "2",
        ),
        (
            "section_modulus = 1.5",
            "section_modulus = 0.0",
            "fatigue.section_modulus",
            "0",
        ),
        ("m = 3.0", "m = -3.0", "fatigue.sn_curve.m", "-3"),
        (
            "knee_cycles = 1.0e7",
            "knee_cycles = 0.5",
            "fatigue.sn_curve.knee_cycles",
            "0.5",
        ),
        ("x = 25.0", "x = 250.0", "fatigue.location[0].x", "250"),
        (
            "section_modulus = 1.2",
            "section_modulus = -1.2",
            "fatigue.location[0].section_modulus",
            "-1.2",
        ),
    ];
    for (from, to, field, value) in cases {
        let text = good.replacen(from, to, 1);
        assert_ne!(text, good, "{from} not found");
        let msg = parse(&text).expect_err(field).to_string();
        assert!(
            msg.contains("sea.toml") && msg.contains(field) && msg.contains(value),
            "{field}: {msg}"
        );
    }
    // Unknown keys and unknown spectrum names are errors with the path.
    for (from, to, field) in [
        ("gamma = 3.3", "gama = 3.3", "gama"),
        (
            "spectrum = \"ittc\"",
            "spectrum = \"bretschneider\"",
            "sea_state[1].spectrum",
        ),
        ("log_a = 12.164", "log_a = 12.164\nslope2 = 5.0", "slope2"),
    ] {
        let msg = parse(&good.replacen(from, to, 1))
            .expect_err(field)
            .to_string();
        assert!(msg.contains(field), "{field}: {msg}");
    }
    // Sea states need a hull.
    let no_hull = barge();
    let cut = no_hull.find("[hull]").unwrap();
    let text = no_hull[..cut].to_string() + SEA;
    let msg = parse(&text).expect_err("no hull").to_string();
    assert!(msg.contains("sea_state") && msg.contains("[hull]"), "{msg}");
}
