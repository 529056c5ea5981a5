//! Command-line behaviour (`src/main.rs`): exit codes, messages on stderr,
//! nothing on stdout on error, no panic; the JSON shape of `modes --json`.

use std::path::PathBuf;
use std::process::{Command, Output};

fn springing(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_springing"))
        .args(args)
        .output()
        .expect("run springing")
}

fn ship_path(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("ships")
        .join(name)
        .display()
        .to_string()
}

fn write_temp(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("springing-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write");
    p
}

#[test]
fn check_summarises_a_shipped_file() {
    let out = springing(&["check", &ship_path("box-barge.toml")]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("total mass") && text.contains("2.500000e6 kg") && text.contains("x_G"),
        "{text}"
    );
}

#[test]
fn modes_json_has_the_documented_shape() {
    let out = springing(&["modes", &ship_path("box-barge.toml"), "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    assert!(v["conventions"]
        .as_str()
        .is_some_and(|s| s.contains("hogging")));
    let n = v["x"].as_array().expect("x").len();
    let modes = v["modes"].as_array().expect("modes");
    assert_eq!(modes.len(), 2 + 6);
    for (r, m) in modes.iter().enumerate() {
        assert_eq!(m["index"], r);
        let kind = m["kind"].as_str().expect("kind");
        assert_eq!(
            kind,
            ["heave", "pitch"].get(r).copied().unwrap_or("flexible")
        );
        for key in ["omega", "frequency_hz", "generalized_mass"] {
            assert!(m[key].as_f64().is_some_and(f64::is_finite), "{key}");
        }
        for key in ["deflection", "rotation", "bending_moment", "shear_force"] {
            assert_eq!(m[key].as_array().expect(key).len(), n, "{key}");
        }
        // ψ = +1 at the forward end.
        let w = m["deflection"].as_array().expect("deflection");
        assert!((w[n - 1].as_f64().expect("number") - 1.0).abs() < 1e-12);
        assert_eq!(m["nodes"], if r < 2 { 0 } else { r });
    }
}

#[test]
fn every_kind_of_bad_input_fails_cleanly() {
    let good = std::fs::read_to_string(ship_path("box-barge.toml")).expect("read");
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "missing",
            good.replace("length_pp = 100.0\n", ""),
            "ship.length_pp",
        ),
        (
            "unknown",
            good.replace("gravity = 9.81", "gravty = 9.81"),
            "gravty",
        ),
        (
            "unequal",
            good.replace(
                "mass_per_length = [25000.0, 25000.0]",
                "mass_per_length = [25000.0]",
            ),
            "structure.mass_per_length",
        ),
        (
            "outside",
            good.replace("x = [0.0, 100.0]", "x = [0.0, 120.0]"),
            "structure.x[1]",
        ),
        (
            "decreasing",
            good.replace("x = [0.0, 100.0]", "x = [50.0, 10.0]"),
            "structure.x[1]",
        ),
        (
            "negative",
            good.replace(
                "rotary_inertia_per_length = [56250.0, 56250.0]",
                "rotary_inertia_per_length = [-1.0, 56250.0]",
            ),
            "structure.rotary_inertia_per_length[0]",
        ),
        (
            "zero EI",
            good.replace(
                "bending_stiffness = [2.0e11, 2.0e11]",
                "bending_stiffness = [2.0e11, 0.0]",
            ),
            "structure.bending_stiffness[1]",
        ),
        (
            "nan",
            good.replace(
                "shear_stiffness = [5.0e10, 5.0e10]",
                "shear_stiffness = [5.0e10, nan]",
            ),
            "structure.shear_stiffness[1]",
        ),
        ("empty", String::new(), "missing field `ship`"),
        (
            "not toml",
            "\u{0}\u{1} definitely not toml".into(),
            "bad.toml:1",
        ),
        (
            "too many modes",
            good.replace("elements = 100", "elements = 1")
                .replace("flexible_modes = 6", "flexible_modes = 9"),
            "flexible modes requested",
        ),
    ];
    for (name, text, needle) in cases {
        let path = write_temp("bad.toml", &text);
        let out = springing(&["modes", path.to_str().expect("path")]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{name}: {err}");
        assert!(out.stdout.is_empty(), "{name}: stdout not empty");
        assert!(err.contains(needle), "{name}: '{needle}' not in: {err}");
        assert!(!err.contains("panicked"), "{name}: panic: {err}");
        assert_eq!(
            err.lines().filter(|l| l.starts_with("error:")).count(),
            1,
            "{name}: {err}"
        );
    }
}

#[test]
fn unreadable_file_and_bad_overrides() {
    let out = springing(&["check", "/definitely/not/here.toml"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("/definitely/not/here.toml"));
    let out = springing(&["modes", &ship_path("box-barge.toml"), "--modes", "0"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--modes"));
}
