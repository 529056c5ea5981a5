//! Convergence of the assessment with the number of encounter frequencies
//! on which the sections are solved (`analysis.section_frequencies`): the
//! sectional coefficients are interpolated (PCHIP) between them; and with
//! the section meshes.

use springing::assessment::Assessment;
use springing::report::run::two_node_peak;
use springing::sections::solver::SectionSolver;
use springing::ship::Ship;
use std::path::Path;

/// Box barge at 10 kn in head seas, one JONSWAP sea: the midship RMS
/// bending moment and the 2-node wet frequency with 12, 24, 32, 48 and 96
/// section frequencies (quadratic spacing, `assessment::section_grid`).
/// Differences to the 96-point result shrink, and the default (32) is
/// within 1e-3 (measured on the 1000-footer against a 120-point uniform
/// grid: 8e-5 at 32, see docs/performance.md).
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

/// The shipped 1000-footer with the default section meshes against meshes
/// four times finer (128 body panels requested, lid panels as long as the
/// body's): the resonant two-node peak of every condition (the springing
/// response; its excitation at ω²B/2g ≈ 7 is where the sections are
/// hardest) and the 2-node wet frequency. Measured: the 18 deep-water
/// conditions within 1.4 % (1.3 % in beam seas; the equal body panels of
/// earlier versions were 5.3 % off there), the route's 12 at Lake Erie's
/// 19 m within 2.6 % (8 kn, 45°, a small quartering-sea peak; the others
/// within 0.6 %), wet frequency 7.9e-5. Tolerance 3 %: the default mesh is
/// not the converged answer, and this bounds how far it is.
#[test]
fn springing_peaks_converge_with_the_section_meshes() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/great-lakes-1000ft.toml");
    let text = std::fs::read_to_string(&path).expect("shipped file");
    let ship = Ship::from_toml(&text, &path).expect("valid");
    let fine = SectionSolver {
        panels: 128,
        lid_panel_length: 1.0,
        ..SectionSolver::default()
    };
    let run = |solver: &SectionSolver| {
        Assessment::with_section_solver(&ship, solver, &|_, _, _| {}).expect("runs")
    };
    let (coarse, fine) = (run(&SectionSolver::default()), run(&fine));
    let wet = |a: &Assessment| a.wet.iter().find(|w| w.index == 2).expect("2-node").omega;
    let wet_gap = (wet(&coarse) / wet(&fine) - 1.0).abs();
    let mut worst = 0.0_f64;
    // Each condition's resonance at its own depth (the route's conditions
    // are solved again at Lake Erie's 19 m).
    let wet_at = |a: &Assessment, depth: Option<f64>| {
        a.wet_at(depth)
            .iter()
            .find(|w| w.index == 2)
            .expect("2-node")
            .omega
    };
    for (c, f) in coarse.conditions.iter().zip(&fine.conditions) {
        let peak = |a: &Assessment, r| {
            two_node_peak(r, &a.modes, Some(wet_at(a, c.water_depth))).map(|p| p.0)
        };
        if let (Some(pc), Some(pf)) = (peak(&coarse, &c.response), peak(&fine, &f.response)) {
            worst = worst.max((pc / pf - 1.0).abs());
        }
    }
    eprintln!("1000-footer, default vs 4x finer sections: springing peaks {worst:.2e}, wet 2-node frequency {wet_gap:.1e}");
    assert!(worst < 3e-2 && wet_gap < 1e-3, "{worst} {wet_gap}");
}
