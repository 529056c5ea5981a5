//! Numerical edge cases (issue 7, item 3) and thread-count determinism
//! (item 4): every case runs the whole assessment and must give finite
//! results with the documented behaviour.

use springing::assessment::Assessment;
use springing::report::run::{results_json, rounded};
use springing::ship::Ship;
use std::path::Path;

fn barge(extra: &str, replace: &[(&str, &str)]) -> Ship {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/box-barge.toml");
    let mut text = std::fs::read_to_string(&path).expect("shipped file");
    text.push_str(
        "\n[analysis.frequencies]\nmin = 0.1\nmax = 3.0\ncount = 60\n\n\
         [[condition]]\nspeed_knots = 10.0\nheading_deg = 180.0\n\n\
         [[condition]]\nspeed_knots = 10.0\nheading_deg = 0.0\n\n\
         [[condition]]\nspeed_knots = 10.0\nheading_deg = 45.0\n\n\
         [[sea_state]]\nname = \"s\"\nspectrum = \"jonswap\"\nsignificant_height = 2.0\npeak_period = 6.0\n\n\
         [fatigue]\nsection_modulus = 1.5\n[fatigue.sn_curve]\nm = 3.0\nlog_a = 12.164\n",
    );
    text.push_str(extra);
    for (a, b) in replace {
        assert!(text.contains(a), "{a}");
        text = text.replace(a, b);
    }
    Ship::from_toml(&text, &path).expect("valid")
}

fn finite(v: &serde_json::Value) -> bool {
    match v {
        serde_json::Value::Number(n) => n.as_f64().is_some_and(f64::is_finite),
        serde_json::Value::Array(a) => a.iter().all(finite),
        serde_json::Value::Object(o) => o.values().all(finite),
        _ => true,
    }
}

fn run(ship: &Ship) -> Assessment {
    let a = Assessment::new(ship, &|_, _, _| {}).expect("runs");
    let json = results_json(&a);
    assert!(finite(&json), "non-finite output");
    for c in &a.conditions {
        for f in &c.response.frequencies {
            assert!(
                f.loads.closure < 1e-6,
                "closure {} at ω0 {}",
                f.loads.closure,
                f.omega_wave
            );
        }
    }
    a
}

/// 1 and 12 flexible modes; 10 and 200 stations; a very flexible hull
/// (EI, kGA / 1000) and a very stiff one (× 1e4); structural damping
/// ζ = 1e-4; very short waves (λ/L = 0.05, ω₀ = 3.5 rad/s); following and
/// quartering seas at speed (ω_e through zero and negative).
#[test]
fn edge_cases_give_finite_results() {
    let cases: Vec<(&str, Ship)> = vec![
        (
            "1 flexible mode",
            barge("", &[("flexible_modes = 6", "flexible_modes = 1")]),
        ),
        (
            "12 flexible modes",
            barge("", &[("flexible_modes = 6", "flexible_modes = 12")]),
        ),
        (
            "10 stations",
            barge("", &[("stations = 21", "stations = 10")]),
        ),
        (
            "200 stations",
            barge("", &[("stations = 21", "stations = 200")]),
        ),
        (
            "very flexible",
            barge(
                "",
                &[
                    ("[2.0e11, 2.0e11]", "[2.0e8, 2.0e8]"),
                    ("[5.0e10, 5.0e10]", "[5.0e7, 5.0e7]"),
                ],
            ),
        ),
        (
            "very stiff",
            barge(
                "",
                &[
                    ("[2.0e11, 2.0e11]", "[2.0e15, 2.0e15]"),
                    ("[5.0e10, 5.0e10]", "[5.0e14, 5.0e14]"),
                ],
            ),
        ),
        (
            "zeta 1e-4",
            barge(
                "",
                &[("modal_damping_ratio = 0.01", "modal_damping_ratio = 0.0001")],
            ),
        ),
        ("short waves", barge("", &[("max = 3.0\n", "max = 3.5\n")])),
    ];
    for (name, ship) in cases {
        let a = run(&ship);
        let wet2 = a
            .wet
            .iter()
            .find(|w| w.index == 2)
            .expect("2-node wet mode");
        println!(
            "{name}: wet 2-node {:.4} Hz, {} frequencies in the head-sea condition",
            wet2.frequency_hz,
            a.conditions[0].response.frequencies.len()
        );
        assert!(wet2.converged, "{name}: wet mode did not converge");
        let following = &a.conditions[1].response;
        assert!(
            following
                .frequencies
                .iter()
                .any(|f| f.omega_encounter < 0.0),
            "{name}"
        );
    }
}

/// Results are identical for 1 and 4 rayon threads (every sum is taken in
/// a fixed order; parallel maps are collected in order).
#[test]
fn results_do_not_depend_on_the_thread_count() {
    let ship = barge(
        "\n[[sea_state]]\nname = \"spread\"\nspectrum = \"ittc\"\nsignificant_height = 1.0\npeak_period = 7.0\nspreading_exponent = 2\n",
        &[],
    );
    let with = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool");
        pool.install(|| {
            let a = Assessment::new(&ship, &|_, _, _| {}).expect("runs");
            let mut v = rounded(results_json(&a));
            v.as_object_mut().expect("object").remove("timings_s");
            (
                serde_json::to_string(&v).expect("json"),
                a.conditions.clone(),
            )
        })
    };
    let (one, c1) = with(1);
    let (four, c4) = with(4);
    assert_eq!(c1, c4, "responses differ bitwise between 1 and 4 threads");
    assert_eq!(one, four);
}
