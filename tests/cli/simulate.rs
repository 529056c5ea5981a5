//! `springing simulate`: the files it writes and its refusals.

use super::{ship_path, springing};

fn out_dir(tag: &str) -> std::path::PathBuf {
    let out = std::env::temp_dir().join(format!("springing-sim-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    out
}

/// A short regular-wave run writes the CSV with the documented columns,
/// the JSON with the settings, orders, fit errors and Ogilvie residuals,
/// and the plots; progress goes to stderr.
#[test]
fn a_regular_wave_run_writes_its_files() {
    let out = out_dir("regular");
    let o = springing(&[
        "simulate",
        &ship_path("great-lakes-1000ft.toml"),
        "--condition",
        "12",
        "--regular",
        "1.128",
        "--amplitude",
        "0.5",
        "--duration",
        "120",
        "--out",
        &out.display().to_string(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stderr).contains("simulate: integrating"));
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).expect("timeseries.csv");
    let header = csv.lines().find(|l| !l.starts_with('#')).expect("a header");
    for name in [
        "t",
        "wave_elevation",
        "heave",
        "pitch",
        "q_2",
        "q_3",
        "bending_moment_midship",
        "shear_midship",
    ] {
        assert!(
            header
                .split(',')
                .any(|c| c.trim() == name || c.trim().starts_with(&format!("{name} "))),
            "{name} not in {header}"
        );
    }
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("simulation.json")).expect("simulation.json"),
    )
    .expect("valid JSON");
    let memory = &json["memory"];
    assert_eq!(memory["orders"].as_array().map(|a| a.len()), Some(8));
    assert_eq!(
        memory["ogilvie_residual_relative"]
            .as_array()
            .map(|a| a.len()),
        Some(8)
    );
    assert!(memory["fit_error_relative_to_pair_max"][2][2]
        .as_f64()
        .is_some());
    for svg in ["timeseries.svg", "retardation.svg", "memory_fit.svg"] {
        assert!(out.join(svg).exists(), "{svg}");
    }
    let _ = std::fs::remove_dir_all(&out);
}

/// A ship file without conditions is refused with the reason.
#[test]
fn a_file_without_conditions_is_refused() {
    let out = out_dir("none");
    let o = springing(&[
        "simulate",
        &ship_path("wigley.toml"),
        "--condition",
        "0",
        "--regular",
        "1",
        "--amplitude",
        "1",
        "--out",
        &out.display().to_string(),
    ]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("it has no [[condition]]"));
    assert!(!out.exists());
}

/// Bad arguments: a clear message naming the flag and the value, a
/// non-zero exit, nothing written.
#[test]
fn bad_arguments_are_refused_before_anything_is_written() {
    let ship = ship_path("great-lakes-1000ft.toml");
    for (args, needle) in [
        (
            vec!["--condition", "99", "--regular", "1", "--amplitude", "1"],
            "--condition = 99",
        ),
        (
            vec!["--condition", "0", "--impulse", "280,1e7"],
            "--impulse = 280,1e7",
        ),
        (
            vec!["--condition", "0", "--impulse", "9999,1e7,0.2"],
            "--impulse X",
        ),
        (
            vec!["--condition", "0", "--regular", "-1", "--amplitude", "1"],
            "--regular",
        ),
        (
            vec!["--condition", "0", "--sea-state", "40"],
            "--sea-state = 40",
        ),
        (
            vec!["--condition", "0", "--sea-state", "0", "--duration", "-5"],
            "--duration",
        ),
        (
            vec![
                "--condition",
                "0",
                "--impulse",
                "280,1e7,60",
                "--duration",
                "100",
            ],
            "--duration = 100",
        ),
        (
            vec![
                "--condition",
                "0",
                "--regular",
                "1",
                "--amplitude",
                "1",
                "--seed",
                "3",
            ],
            "--seed = 3",
        ),
        (
            vec!["--condition", "0", "--sea-state", "0", "--amplitude", "1"],
            "--amplitude = 1",
        ),
    ] {
        let out = out_dir("bad");
        let mut all = vec!["simulate", ship.as_str()];
        all.extend(args.iter().copied());
        let dir = out.display().to_string();
        all.extend(["--out", dir.as_str()]);
        let o = springing(&all);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{args:?} was accepted");
        assert!(stderr.contains(needle), "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
        assert!(!out.exists(), "{args:?} left {}", out.display());
    }
}
