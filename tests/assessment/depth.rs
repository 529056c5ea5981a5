//! The pipeline in finite depth (docs/theory.md §4.13): a whole file
//! assessed at one water depth (`Ship::at_depth`, `--water-depth`).

use springing::assessment::{dry_modes, response_model, sections, ConditionModel, Plan};
use springing::sections::solver::SectionSolver;
use springing::ship::{Condition, Ship};
use std::path::Path;

fn shipped(stem: &str) -> Ship {
    Ship::from_file(&Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("ships/{stem}.toml")))
        .expect("shipped ship")
}

/// A_kl or B_kl at encounter frequency `omega` (linear between grid points).
fn at(m: &ConditionModel, damping: bool, k: usize, omega: f64) -> f64 {
    let f = &m.coefficients.frequencies;
    let j = f
        .iter()
        .position(|x| x.omega_encounter > omega)
        .expect("inside the grid")
        - 1;
    let t = (omega - f[j].omega_encounter) / (f[j + 1].omega_encounter - f[j].omega_encounter);
    let value = |i: usize| {
        let r = &f[i].radiation;
        if damping {
            r.damping[(k, k)]
        } else {
            r.added_mass[(k, k)]
        }
    };
    (1.0 - t) * value(j) + t * value(j + 1)
}

/// The shipped box barge (100 × 10 × 2.5 m) at ω = 2 rad/s, zero speed,
/// head seas: the 2-node generalized added mass and the heave damping
/// against their deep-water values, by strip theory, against the ratios a
/// 3-D finite-depth panel code gives for the same barge (quoted in the
/// issue that asked for finite depth): A₂₂ 1.08, 1.55, 2.45 and B₀₀ 1.22,
/// 2.88, 4.70 at h/T = 4, 2, 1.5. Measured 1.088, 1.581, 2.505 and 1.258,
/// 2.841, 4.477; tolerance 6 %: strip theory has no 3-D end flow, which
/// matters more for damping (the radiated waves of a 10:1 barge).
#[test]
fn box_barge_ratios_follow_a_3d_panel_code() {
    let deep = shipped("box-barge");
    let condition = Condition::from_knots_and_degrees(0.0, 180.0);
    let model = |ship: &Ship| ConditionModel::new(ship, condition, &|_, _| {}).expect("runs");
    let base = model(&deep);
    let (a0, b0) = (at(&base, false, 2, 2.0), at(&base, true, 0, 2.0));
    for (ratio, added, damping) in [(4.0, 1.08, 1.22), (2.0, 1.55, 2.88), (1.5, 2.45, 4.70)] {
        let ship = deep
            .clone()
            .at_depth(Some(2.5 * ratio), "water_depth")
            .expect("valid depth");
        let m = model(&ship);
        let (a, b) = (at(&m, false, 2, 2.0) / a0, at(&m, true, 0, 2.0) / b0);
        eprintln!("h/T {ratio}: A22 × {a:.3} (3-D {added}), B00 × {b:.3} (3-D {damping})");
        assert!((a / added - 1.0).abs() < 0.06, "h/T {ratio}: A22 ratio {a}");
        assert!(
            (b / damping - 1.0).abs() < 0.06,
            "h/T {ratio}: B00 ratio {b}"
        );
    }
}

/// The 2-node wet frequency of the shipped 1000-footer falls monotonically
/// as the water gets shallower (the added mass grows): h/T = ∞, 4, 2, 1.5, 1.2
/// (the figures are in the README: 0.3298, 0.3205, 0.2920, 0.2616, 0.2137 Hz).
/// Its zero-speed wet modes on the sections of the file's plan, as
/// `springing run` computes them; and the report's depth study, on its
/// four section frequencies around the resonance, agrees with them to
/// 1e-3 (measured ≤ 4e-4).
#[test]
fn wet_two_node_frequency_falls_as_the_water_gets_shallower() {
    let deep = shipped("great-lakes-1000ft");
    let draft = deep.hull.as_ref().expect("hull").draft;
    let deep_modes = dry_modes(&deep).expect("modes");
    let study = springing::assessment::depth_study::wet_modes_by_depth(
        &deep,
        &deep_modes,
        2.0 * std::f64::consts::PI * 0.3298,
        &SectionSolver::default(),
    )
    .expect("study")
    .expect("a 2-node mode");
    let mut previous = f64::INFINITY;
    for ratio in [None, Some(4.0), Some(2.0), Some(1.5), Some(1.2)] {
        let ship = deep
            .clone()
            .at_depth(ratio.map(|r| r * draft), "water_depth")
            .expect("valid depth");
        let plan = Plan::of(&ship);
        let modes = dry_modes(&ship).expect("modes");
        let (solved, _) = sections(&ship, &modes, &plan, &SectionSolver::default(), &|_, _| {})
            .expect("sections");
        let model = response_model(&ship, &modes, &solved).expect("model");
        let two_node = model.wet[2].frequency_hz;
        eprintln!("h/T {ratio:?}: wet 2-node {two_node:.4} Hz");
        assert!(two_node < previous, "h/T {ratio:?}: {two_node} Hz");
        previous = two_node;
        let studied = study
            .iter()
            .find(|d| match (d.depth_over_draft, ratio) {
                (Some(a), Some(b)) => (a - b).abs() < 1e-12,
                (None, None) => true,
                _ => false,
            })
            .and_then(|d| d.wet.get(2))
            .expect("the study has this depth")
            .frequency_hz;
        assert!(
            (studied / two_node - 1.0).abs() < 1e-3,
            "h/T {ratio:?}: study {studied} vs {two_node}"
        );
    }
}

/// Beck & Tuck (1972): to first order, heave and pitch in long head waves
/// do not depend on the water depth at a fixed wavelength (the motions
/// follow the wave slope, which is set by k alone). The shipped
/// 1000-footer at zero speed in head seas, deep and at h/T = 2, at the same
/// wave numbers: heave and pitch/k agree within 1 % for λ/L ≥ 4 (measured
/// ≤ 3.3e-3 at 4, 6 and 10), while at λ/L = 1 the depth shows (heave 8 %,
/// pitch 1.4 % apart: the test has teeth).
#[test]
fn long_wave_heave_and_pitch_do_not_depend_on_depth_at_a_fixed_wavelength() {
    let deep = shipped("great-lakes-1000ft");
    let draft = deep.hull.as_ref().expect("hull").draft;
    let shallow = deep
        .clone()
        .at_depth(Some(2.0 * draft), "water_depth")
        .expect("valid");
    let length = deep.length_pp;
    let ratios = [1.0, 4.0, 6.0, 10.0];
    let ks: Vec<f64> = ratios
        .iter()
        .map(|r| 2.0 * std::f64::consts::PI / (r * length))
        .collect();
    let motions = |ship: &Ship| -> Vec<(f64, f64)> {
        let plan = Plan::of(ship);
        let modes = dry_modes(ship).expect("modes");
        let (solved, _) =
            sections(ship, &modes, &plan, &SectionSolver::default(), &|_, _| {}).expect("sections");
        let model = response_model(ship, &modes, &solved).expect("model");
        let omega: Vec<f64> = ks.iter().map(|&k| ship.water.wave_frequency(k)).collect();
        let r = model.condition(Condition::from_knots_and_degrees(0.0, 180.0), &omega, false);
        let (heave, pitch) = (r.coordinate(modes.heave()), r.pitch_angle(&modes));
        let solved = r.omega_wave();
        ks.iter()
            .zip(&omega)
            .map(|(k, w)| {
                let i = solved
                    .iter()
                    .position(|x| (x - w).abs() <= 1e-12 * w)
                    .expect("solved at the requested frequency");
                (heave[i].norm(), pitch[i].norm() / k)
            })
            .collect()
    };
    let (a, b) = (motions(&deep), motions(&shallow));
    for (i, ratio) in ratios.iter().enumerate() {
        let (dh, dp) = ((a[i].0 / b[i].0 - 1.0).abs(), (a[i].1 / b[i].1 - 1.0).abs());
        eprintln!(
            "λ/L {ratio}: heave {:.4} vs {:.4} ({dh:.1e}), pitch/k {:.4} vs {:.4} ({dp:.1e})",
            a[i].0, b[i].0, a[i].1, b[i].1
        );
        if *ratio >= 4.0 {
            assert!(
                dh < 1e-2 && dp < 1e-2,
                "λ/L {ratio}: heave {dh:.2e}, pitch {dp:.2e}"
            );
        } else {
            assert!(
                dh.max(dp) > 1e-2,
                "λ/L {ratio}: the depth should show ({dh:.2e}, {dp:.2e})"
            );
        }
    }
}
