//! Convergence of the assessment with the number of encounter frequencies
//! on which the sections are solved (`analysis.section_frequencies`): the
//! sectional coefficients are interpolated (PCHIP) between them.

use springing::assessment::Assessment;
use springing::ship::Ship;
use std::path::Path;

/// Box barge at 10 kn in head seas, one JONSWAP sea: the midship RMS
/// bending moment and the 2-node wet frequency with 12, 24, 32, 48 and 96
/// section frequencies (quadratic spacing, `assessment::section_grid`).
/// Differences to the 96-point result shrink, and the default (32) is
/// within 1e-3 (measured on the 1000-footer against a 120-point uniform
/// grid: 8e-5 at 32, see README).
#[test]
fn results_converge_with_the_section_frequencies() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/box-barge.toml");
    let base = std::fs::read_to_string(&path).expect("shipped file");
    let run = |n: usize| {
        let text = base.replace(
            "flexible_modes = 6",
            &format!("flexible_modes = 4\nsection_frequencies = {n}"),
        ) + "\n[analysis.frequencies]\nmin = 0.1\nmax = 3.0\ncount = 80\n\n\
             [[condition]]\nspeed_knots = 10.0\nheading_deg = 180.0\n\n\
             [[sea_state]]\nname = \"s\"\nspectrum = \"jonswap\"\nsignificant_height = 2.0\npeak_period = 5.0\n";
        let ship = Ship::from_toml(&text, &path).expect("valid");
        let a = Assessment::new(&ship, &|_, _, _| {}).expect("runs");
        let rms = a.conditions[0].sea_states[0].bending_moment_midship.rms;
        let wet = a.wet.iter().find(|w| w.index == 2).unwrap().omega;
        (rms, wet)
    };
    let reference = run(96);
    let mut last = f64::INFINITY;
    for n in [12, 24, 32, 48] {
        let (rms, wet) = run(n);
        let e = ((rms - reference.0) / reference.0)
            .abs()
            .max(((wet - reference.1) / reference.1).abs());
        println!("{n} section frequencies: RMS {rms:.6e}, wet {wet:.6}: difference to 96 {e:.2e}");
        // Converged below 2e-5, the PCHIP interpolation error is noise.
        assert!(e <= last * 1.5 + 2e-5, "no convergence at {n}");
        last = e;
        if n == 32 {
            assert!(e < 1e-3, "default grid: {e}");
        }
    }
}
