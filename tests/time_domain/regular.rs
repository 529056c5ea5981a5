//! Regular waves (docs/theory.md §10.5): after the start-up, the steady
//! amplitude and phase of heave, pitch, q_2 and the midship bending moment
//! against the frequency-domain RAO of the same model, at three wave
//! frequencies each at rest and at 14 kn, one of them at the 2-node
//! resonance. The acceptance is 1 % and 1°; the fits are weighted by the
//! response (§10.3), and the measured differences are below 0.1 % and 0.1°.
//! Against the state-space model's own steady response the only difference
//! is the hold's interpolation of the sampled cosine, (ω_e h)²/12 ≤ 2e-4.

use super::{column, simulate, AT_REST, AT_SPEED};
use springing::assessment::simulation::Excitation;
use springing::report::simulate::phase_difference;

fn check(condition: usize, omega_wave: f64) {
    let sim = simulate(
        condition,
        Excitation::Regular {
            omega_wave,
            amplitude: 1.0,
        },
        Some(600.0),
        1,
    );
    let transient = sim.transient_residual.expect("600 s hold two windows");
    assert!(
        transient < 1e-3,
        "ω₀ = {omega_wave}: steady state not reached, {transient:e}"
    );
    // The shipped laker has [structure.horizontal], which the time domain
    // says it does not simulate; nothing else may warn.
    assert!(
        sim.warnings
            .iter()
            .all(|w| w.starts_with("the time domain is vertical")),
        "{:?}",
        sim.warnings
    );
    for name in ["heave", "pitch", "q_2", "bending_moment_midship"] {
        let h = &sim.harmonics[column(&sim, name)];
        let amplitude = h.simulated_amplitude / h.frequency_domain_amplitude - 1.0;
        let phase = phase_difference(h.simulated_phase, h.frequency_domain_phase).to_degrees();
        assert!(
            amplitude.abs() < 1e-2 && phase.abs() < 1.0,
            "condition {condition}, ω₀ = {omega_wave}: {name} {:+.3} %, {phase:+.2}°",
            100.0 * amplitude
        );
        let own = h.simulated_amplitude / h.state_space_amplitude - 1.0;
        let own_phase = phase_difference(h.simulated_phase, h.state_space_phase).to_degrees();
        assert!(
            own.abs() < 2e-4 && own_phase.abs() < 0.01,
            "{name}: {own:e}, {own_phase}° against its own model"
        );
    }
}

/// At rest: below, at the rigid-body resonances (ω ≈ 0.70–0.74 rad/s)
/// and at the wet 2-node frequency 2.072 rad/s.
#[test]
fn at_rest_the_steady_response_is_the_rao() {
    for w in [0.5, 0.72, 2.072] {
        check(AT_REST, w);
    }
}

/// At 14 kn head seas: ω₀ = 1.128 rad/s meets the 2-node mode at
/// ω_e = ω₀ + ω₀² U/g ≈ 2.07 rad/s.
#[test]
fn at_speed_the_steady_response_is_the_rao() {
    for w in [0.5, 0.8, 1.128] {
        check(AT_SPEED, w);
    }
}

/// A second fatigue location (x = 0.7 L from the AP) adds its own moment,
/// shear and stress columns, and their steady amplitudes are the
/// frequency-domain RAOs there; the location's stress is its moment over
/// its section modulus (a different modulus from midship's).
#[test]
fn a_second_fatigue_location_has_its_own_loads() {
    let path =
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("ships/great-lakes-1000ft.toml");
    let text = std::fs::read_to_string(&path).expect("the shipped file");
    let extra = "\n[[fatigue.location]]\nname = \"hatch 12\"\nx = 213.4\nsection_modulus = 25.0\n";
    let at = text.find("[fatigue.sn_curve]").expect("an S-N curve");
    let text = format!(
        "{}{}{}",
        &text[..at],
        extra.trim_start(),
        &format!("\n{}", &text[at..])
    );
    let ship =
        springing::ship::Ship::from_toml(&text, &path).expect("valid with a second location");
    let request = springing::assessment::simulation::Request {
        condition: AT_SPEED,
        excitation: Excitation::Regular {
            omega_wave: 1.128,
            amplitude: 1.0,
        },
        duration: Some(600.0),
        seed: 1,
        fit: springing::assessment::simulation::memory_fit_options(),
    };
    let sim =
        springing::assessment::simulation::Simulation::run(&ship, &request, &|_| {}).expect("runs");
    let m = column(&sim, "bending_moment_hatch_12");
    let _ = column(&sim, "shear_hatch_12");
    let s = column(&sim, "stress_hatch_12");
    for i in [m, s] {
        let h = &sim.harmonics[i];
        let d = h.simulated_amplitude / h.frequency_domain_amplitude - 1.0;
        assert!(d.abs() < 1e-2, "{}: {:+.3} %", h.name, 100.0 * d);
    }
    let ratio = sim.harmonics[s].simulated_amplitude * 1e6 / sim.harmonics[m].simulated_amplitude;
    assert!(
        (ratio * 25.0 - 1.0).abs() < 1e-9,
        "stress / moment = {ratio:e} 1/m³"
    );
    assert_ne!(
        sim.series[m],
        sim.series[column(&sim, "bending_moment_midship")]
    );
}
