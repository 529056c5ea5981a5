//! Sway and roll radiation and excitation of symmetric sections
//! (`src/sections/antisymmetric.rs`, `antisymmetric_excitation.rs`;
//! docs/theory.md §11): exact limits of the semicircle, convergence,
//! energy, reciprocity, irregular-frequency removal by the lid, Haskind
//! against direct diffraction, Froude–Krylov against closed form.

use super::support::*;
use num_complex::Complex64;
use springing::error::SectionError;
use springing::sections::antisymmetric::{SwayRollRadiation, SwayRollSolution};
use springing::sections::antisymmetric_excitation::{
    beam_sea_lateral_excitation, lateral_froude_krylov_integrals,
};
use springing::sections::geometry::SectionShape;
use springing::sections::radiation::Frequency;
use springing::sections::solver::SectionSolver;
use springing::water::{Depth, Water};
use std::f64::consts::PI;

fn solver() -> SectionSolver {
    SectionSolver::default()
}

/// Semicircle of radius 1 as a polyline of `chords` chords.
fn semicircle_chords(chords: usize) -> SectionShape {
    lewis_chords(2.0, 1.0, std::f64::consts::FRAC_PI_4, chords).1
}

/// Roll about the centre of a semicircle moves no fluid: n₄ = y n_z − z n_y
/// vanishes on the circle, so a44, a24, a42, b44, b24 vanish; on the
/// polygon of 256 chords meshed by the default solver n₄ is of the order
/// of the panels' departure from the radial direction; measured
/// |a44|, |b44| ≤ 1.7e-8 ρR⁴ and |a24|, |b24| ≤ 3.3e-5 ρR³ (2e-5 of
/// a22 R): tolerance 1e-6 ρR⁴ and 1e-4 ρR³.
#[test]
fn semicircle_roll_about_its_centre_moves_no_fluid() {
    let shape = semicircle_chords(256);
    let mut worst = [0.0_f64; 2];
    for f in [0.1, 0.5, 1.0, 2.0, 4.0]
        .map(|nd| Frequency::Finite(omega_for(nd, 2.0)))
        .into_iter()
        .chain([Frequency::Infinite])
    {
        let c = solver().sway_roll(&shape, f, &WATER).expect("solves");
        let (a, b) = (c.added_mass, c.damping);
        worst[0] = worst[0].max(a.m44.abs().max(b.m44.abs() / 1.0) / RHO);
        worst[1] = worst[1].max(
            [a.m24, a.m42, b.m24, b.m42]
                .iter()
                .fold(0.0_f64, |m, x| m.max(x.abs()))
                / RHO,
        );
        assert!(c.added_mass.m22 > 0.0);
    }
    eprintln!(
        "semicircle roll about the centre: |a44|,|b44| <= {:.2e} rho R^4, |a24|,|b24| <= {:.2e} rho R^3",
        worst[0], worst[1]
    );
    assert!(worst[0] < 1e-6 && worst[1] < 1e-4, "{worst:?}");
}

/// a22(∞) of a semicircle of radius R, φ = 0 on z = 0: by the image
/// method the odd extension in z is the full circle with normal velocity
/// −U cos θ sgn(sin θ) (θ from +y), whose sine series
/// Σ_{n even} 4n/(π(n²−1)) sin nθ gives φ = R Σ b_n/n sin nθ on r = R and
/// a22(∞) = ρR² (π/2) Σ b_n²/n = (8/π) ρR² Σ_m 2m/(4m²−1)² = 2ρR²/π
/// (the sum telescopes to 1/4); 4/π² ≈ 0.405 of ρπR²/2, the high-frequency
/// limit of Vugts' (1968) sway curves of the circle. At ω → 0 the
/// antisymmetric source tends to the rigid-wall (double-body) kernel,
/// ln r + ln r₂ with the antisymmetric mirror (the wave part's constant
/// 2 ln K + 2γ + 2πi cancels between panel and mirror, the rest vanishes
/// with K r):
/// a22(0) = ρπR²/2, half the circle's in unbounded fluid.
///
/// Both against the default solver (Richardson) on polygons of 64 and 256
/// chords; tolerances: ω = ∞ 1e-3 (the polygon's area deficit is
/// 1.6e-3 at 64 chords, 1e-4 at 256; measured below); ω → 0 at
/// K R = 1e-4: the remainder is measured O(KR) (1.35e-2, 1.28e-3,
/// 1.20e-4 at K R = 1e-2, 1e-3, 1e-4 on 256 chords): tolerance 1e-3.
/// Measured at ω = ∞: −1.79e-4 (64 chords), −1.42e-5 (256).
#[test]
fn semicircle_sway_limits() {
    for chords in [64, 256] {
        let shape = semicircle_chords(chords);
        let inf = solver()
            .sway_roll(&shape, Frequency::Infinite, &WATER)
            .expect("solves")
            .added_mass
            .m22;
        let exact_inf = 2.0 * RHO / PI;
        let mut low = Vec::new();
        for kr in [1e-2, 1e-3, 1e-4] {
            let omega = (kr * G).sqrt();
            let c = solver()
                .sway_roll(&shape, Frequency::Finite(omega), &WATER)
                .expect("solves");
            low.push((kr, c.added_mass.m22 / (RHO * PI / 2.0) - 1.0, c.damping.m22));
        }
        let e_inf = inf / exact_inf - 1.0;
        eprintln!(
            "semicircle {chords} chords: a22(inf)/(2 rho R^2/pi) - 1 = {e_inf:.2e}; a22(KR)/(rho pi R^2/2) - 1: {low:?}"
        );
        assert!(e_inf.abs() < 1e-3, "{e_inf}");
        let (_, e0, _) = low[2];
        assert!(e0.abs() < 1e-3, "{e0}");
    }
}

/// Convergence of sway a22, b22 of the semicircle with the panel count
/// (equal panels, a lid of equal panels, no extrapolation; polygon of
/// 512 chords so that the chords are not the error): the differences
/// between successive doublings fall by about 2 (first order, as heave,
/// docs/theory.md §4.8), and the Richardson value 2X_N − X_{N/2} of the
/// two finest meshes agrees with the next finer plain value.
#[test]
fn semicircle_sway_converges_with_panels() {
    let shape = semicircle_chords(512);
    for nd in [0.2, 1.0, 2.0] {
        let omega = omega_for(nd, 2.0);
        let values: Vec<(usize, f64, f64)> = [16, 32, 64, 128, 256]
            .iter()
            .map(|&n| {
                let r =
                    SwayRollRadiation::new(&shape.mesh(n, n / 2), Frequency::Finite(omega), &WATER)
                        .expect("solves");
                (n, r.added_mass.m22, r.damping.m22)
            })
            .collect();
        let ratios: Vec<(f64, f64)> = values
            .windows(3)
            .map(|w| {
                (
                    (w[1].1 - w[0].1) / (w[2].1 - w[1].1),
                    (w[1].2 - w[0].2) / (w[2].2 - w[1].2),
                )
            })
            .collect();
        let last = values.len() - 1;
        let richardson = 2.0 * values[last - 1].1 - values[last - 2].1;
        let gap = (richardson - values[last].1).abs() / values[last].1;
        eprintln!(
            "semicircle sway w^2B/2g = {nd}: (N, a22, b22) {values:?}; difference ratios {ratios:?}; Richardson(64,128) vs 256: {gap:.2e}"
        );
        // a22 at first order: ratio ≈ 2.
        for (ra, _) in &ratios[1..] {
            assert!((1.6..2.6).contains(ra), "nd {nd}: {ratios:?}");
        }
        assert!(gap < 2e-3, "nd {nd}: {gap}");
        // b22 converges: successive differences fall.
        let db: Vec<f64> = values.windows(2).map(|w| (w[1].2 - w[0].2).abs()).collect();
        assert!(db[db.len() - 1] < 0.6 * db[1], "nd {nd}: {db:?}");
    }
}

fn shapes() -> Vec<(&'static str, SectionShape, f64)> {
    vec![
        ("semicircle", semicircle().1, 2.0),
        ("rectangle B/T=2", rectangle(2.0, 1.0), 2.0),
        ("rectangle B/T=4", rectangle(4.0, 1.0), 4.0),
        ("Lewis B/T=3.5 sigma=0.95", lewis(3.5, 1.0, 0.95).1, 3.5),
        ("Lewis B/T=2 sigma=0.9", lewis(2.0, 1.0, 0.9).1, 2.0),
    ]
}

/// Damping from the pressure integral against the radiated energy,
/// b_jk = ρ g² Re(A_j A_k*)/ω³ (both sides; the heave test's form,
/// tests/sections/radiation.rs), both Richardson-extrapolated as the solver
/// reports them (the far-field product of the extrapolated A). Sway b22
/// where b22 ≥ 0.05 ω a22 and roll b44 where b44 ≥ 0.05 ω a44
/// (below, b is a remainder of the discretisation noise): tolerance 1 %;
/// the coupling b24 relative to √(b22 b44): 1 %.
#[test]
fn damping_equals_the_radiated_energy() {
    for (name, shape, beam) in shapes() {
        let mut worst = [0.0_f64; 3];
        for nd in [0.05, 0.1, 0.3, 0.6, 1.0, 1.5, 2.0, 3.0, 4.0] {
            let omega = omega_for(nd, beam);
            let s: SwayRollSolution = solver()
                .sway_roll_solutions(&shape, Frequency::Finite(omega), &WATER)
                .expect("solves");
            let c = s.coefficients();
            let amp = [0, 1].map(|k| s.combine(|r, _| Cplx(r.wave_amplitude[k])).0);
            let scale = RHO * G * G / omega.powi(3);
            let far = [
                scale * amp[0].norm_sqr(),
                scale * (amp[0] * amp[1].conj()).re,
                scale * amp[1].norm_sqr(),
            ];
            let (b, am) = (c.damping, c.added_mass);
            if b.m22 >= 0.05 * omega * am.m22 {
                worst[0] = worst[0].max((b.m22 - far[0]).abs() / b.m22);
            }
            if b.m44 >= 0.05 * omega * am.m44.abs() && b.m44 > 1e-9 {
                worst[2] = worst[2].max((b.m44 - far[2]).abs() / b.m44);
                let cross = (b.m22 * b.m44).sqrt();
                worst[1] = worst[1].max((0.5 * (b.m24 + b.m42) - far[1]).abs() / cross);
            }
        }
        eprintln!(
            "{name}: energy relation worst mismatch b22 {:.2e}, b24 {:.2e} (of sqrt(b22 b44)), b44 {:.2e}",
            worst[0], worst[1], worst[2]
        );
        assert!(worst.iter().all(|&w| w < 1e-2), "{name}: {worst:?}");
    }
}

/// A complex number that the Richardson combination can weight.
#[derive(Clone, Copy)]
struct Cplx(Complex64);
impl std::ops::Mul<f64> for Cplx {
    type Output = Cplx;
    fn mul(self, s: f64) -> Cplx {
        Cplx(self.0 * s)
    }
}
impl std::ops::Add for Cplx {
    type Output = Cplx;
    fn add(self, o: Cplx) -> Cplx {
        Cplx(self.0 + o.0)
    }
}

/// Reciprocity a24 = a42, b24 = b42 (Green's second identity between φ₂
/// and φ₄, both outgoing) on two rectangles and a Lewis form over a
/// frequency sweep (and ω = ∞), a relative to √(a22 a44) and b relative
/// to √(|ωa22 − ib22| |ωa44 − ib44|) (the impedance scale of the heave
/// tests; b44 itself vanishes at some frequencies). The discrete system is not symmetric,
/// so the two routes differ by the discretisation, largest at the box
/// corners: with the default solver (32 fine panels) the rectangles reach
/// a few 1e-3, and the gap falls with refinement; tolerance 1e-3 from 128
/// fine panels on (and 1e-2 with the default), measured below.
#[test]
fn sway_roll_coupling_is_reciprocal() {
    for (name, shape, beam) in [
        ("rectangle B/T=2", rectangle(2.0, 1.0), 2.0),
        ("rectangle B/T=4", rectangle(4.0, 1.0), 4.0),
        ("Lewis B/T=3.5 sigma=0.95", lewis(3.5, 1.0, 0.95).1, 3.5),
    ] {
        let mut report = Vec::new();
        for panels in [32, 64, 128] {
            let s = SectionSolver {
                panels,
                ..SectionSolver::default()
            };
            let mut worst = [0.0_f64; 2];
            for nd in [0.05, 0.2, 0.5, 1.0, 2.0, 4.0] {
                let omega = omega_for(nd, beam);
                for f in [Frequency::Finite(omega), Frequency::Infinite] {
                    let c = s.sway_roll(&shape, f, &WATER).expect("solves");
                    let (a, b) = (c.added_mass, c.damping);
                    let scale_a = (a.m22 * a.m44).sqrt();
                    worst[0] = worst[0].max((a.m24 - a.m42).abs() / scale_a);
                    if let Frequency::Finite(w) = f {
                        let z = |a: f64, b: f64| (w * a).hypot(b);
                        let scale_b = (z(a.m22, b.m22) * z(a.m44, b.m44)).sqrt();
                        worst[1] = worst[1].max((b.m24 - b.m42).abs() / scale_b);
                    }
                }
            }
            report.push((panels, worst));
        }
        eprintln!(
            "{name}: reciprocity (SectionSolver::panels, |a24 - a42|/sqrt(a22 a44), |b24 - b42|/sqrt(|Z22 Z44|)): {}",
            report
                .iter()
                .map(|(n, w)| format!("{n}: {:.2e}, {:.2e}", w[0], w[1]))
                .collect::<Vec<_>>()
                .join("; ")
        );
        let default = report[0].1;
        let finest = report[2].1;
        assert!(default[0] < 1e-2 && default[1] < 1e-2, "{name}: {report:?}");
        assert!(finest[0] < 1e-3 && finest[1] < 1e-3, "{name}: {report:?}");
    }
}

/// The antisymmetric irregular frequencies of a box, K B/2 =
/// (nπ/2) coth(nπT/B) for even n (module doc of `antisymmetric`).
fn antisymmetric_irregular(beam: f64, draft: f64, n: usize) -> f64 {
    let x = n as f64 * PI * draft / beam;
    0.5 * n as f64 * PI / x.tanh()
}

/// Largest second difference of a22, a44, b22 on a fine grid of K B/2
/// through the first two antisymmetric irregular frequencies, relative to
/// the largest value of each on the grid.
fn roughness(shape: &SectionShape, beam: f64, draft: f64, lid: bool) -> [f64; 3] {
    let s = SectionSolver {
        irregular_frequency_removal: lid,
        ..SectionSolver::default()
    };
    let mut worst = [0.0_f64; 3];
    for n in [2, 4] {
        let centre = antisymmetric_irregular(beam, draft, n);
        let values: Vec<[f64; 3]> = (-12..=12)
            .map(|i| {
                let kb2 = centre * (1.0 + 0.002 * i as f64 + 1e-4);
                let omega = (2.0 * kb2 / beam * G).sqrt();
                let c = s
                    .sway_roll(shape, Frequency::Finite(omega), &WATER)
                    .expect("solves");
                [c.added_mass.m22, c.added_mass.m44, c.damping.m22]
            })
            .collect();
        for q in 0..3 {
            let size = values.iter().map(|v| v[q].abs()).fold(0.0, f64::max);
            for w in values.windows(3) {
                let d2 = (w[0][q] - 2.0 * w[1][q] + w[2][q]).abs() / size;
                worst[q] = worst[q].max(d2);
            }
        }
    }
    worst
}

/// No irregular-frequency spikes with the lid: K B/2 scanned in steps of
/// 0.2 % through n = 2 and 4 on rectangles B/T 2, 3.5 and 4. Without the
/// lid the second differences of a22, a44 or b22 jump at least to 1e-2 of
/// the values (the spike); with the lid they stay below 1e-3 (a smooth
/// function on this grid has second differences ~1e-5; the bound leaves
/// room for the mesh's frequency-dependent panel counts).
#[test]
fn lid_removes_the_antisymmetric_irregular_frequencies() {
    for (beam, draft) in [(2.0, 1.0), (3.5, 1.0), (4.0, 1.0)] {
        let shape = rectangle(beam, draft);
        let without = roughness(&shape, beam, draft, false);
        let with = roughness(&shape, beam, draft, true);
        eprintln!(
            "rectangle B/T {}: KB/2 = {:.4}, {:.4}; second differences (a22, a44, b22) without lid {without:?}, with lid {with:?}",
            beam / draft,
            antisymmetric_irregular(beam, draft, 2),
            antisymmetric_irregular(beam, draft, 4)
        );
        assert!(
            without.iter().cloned().fold(0.0, f64::max) > 1e-2,
            "{without:?}"
        );
        assert!(with.iter().all(|&w| w < 1e-3), "{with:?}");
    }
}

/// Beam-sea sway force and roll moment: direct diffraction
/// (∂φ_D/∂n = −∂φ_I/∂n) against the Haskind relation on the same fine
/// mesh, 1 % of the total |f^FK + f^D| where it is not a cancellation
/// remainder (≥ 0.05 ρgB for sway, ≥ 0.05 ρgBT for roll), and 2e-3 ρgB
/// (ρgBT) everywhere; and the far-field Haskind relation
/// |f^FK + f^D| = ρ g |A_j|/k (the exciting force of a symmetric section
/// from its radiated wave), Richardson-extrapolated, up to ω²B/(2g) = 2
/// (as the heave test, tests/sections/diffraction.rs), 2 %: measured
/// ≤ 3.2e-3 for sway, but the roll moment of the wide box (B/T 4) is a
/// partial cancellation of bottom and side pressures and its corner error
/// reaches 1.09e-2 (B/T 2: 7.4e-3; smooth sections ≤ 6e-4). Direct vs
/// Haskind measured ≤ 2.1e-3 (sway), ≤ 9.3e-3 (roll, B/T 4 box).
#[test]
fn direct_diffraction_equals_haskind() {
    for (name, shape, beam) in shapes() {
        let mut worst = [0.0_f64; 4];
        for nd in [0.05, 0.3, 1.0, 2.0, 4.0] {
            let omega = omega_for(nd, beam);
            let k = omega * omega / G;
            let f = Frequency::Finite(omega);
            let coarse = solver().coarse_mesh(&shape, f, &WATER);
            let fine = coarse.refined();
            let e = beam_sea_lateral_excitation(&shape, &fine, omega, &WATER).expect("solves");
            let ec = beam_sea_lateral_excitation(&shape, &coarse, omega, &WATER).expect("solves");
            let c = solver().sway_roll(&shape, f, &WATER).expect("solves");
            for j in 0..2 {
                // ρgB for the force, ρgBT (T = 1 m here) for the moment.
                let scale = RHO * G * beam;
                let total = e.froude_krylov[j] + e.diffraction_direct[j];
                let gap = (e.diffraction_direct[j] - e.diffraction_haskind[j]).norm();
                assert!(gap < 2e-3 * scale, "{name} nd {nd} mode {j}: {gap}");
                if total.norm() >= 0.05 * scale {
                    worst[j] = worst[j].max(gap / total.norm());
                }
                let total_ext = 2.0 * total - (ec.froude_krylov[j] + ec.diffraction_direct[j]);
                let far = RHO * G * c.wave_amplitude_ratio[j] / k;
                if nd <= 2.0 && total_ext.norm() >= 0.05 * scale {
                    worst[2 + j] =
                        worst[2 + j].max((total_ext.norm() - far).abs() / total_ext.norm());
                }
            }
        }
        eprintln!(
            "{name}: direct vs Haskind sway {:.2e}, roll {:.2e}; far-field Haskind sway {:.2e}, roll {:.2e}",
            worst[0], worst[1], worst[2], worst[3]
        );
        assert!(worst[0] < 1e-2 && worst[1] < 1e-2, "{name}: {worst:?}");
        assert!(worst[2] < 2e-2 && worst[3] < 2e-2, "{name}: {worst:?}");
    }
}

/// Froude–Krylov sway force and roll moment of a rectangle in oblique seas
/// against the closed form of `antisymmetric_excitation` (module doc):
/// 1e-6 relative to ρ g B (B²) (the quadrature is exact to rounding;
/// measured ≤ 1e-14).
#[test]
fn froude_krylov_of_a_rectangle_in_oblique_seas() {
    let mut worst = 0.0_f64;
    for (beam, draft) in [(2.0, 1.0), (4.0, 1.0), (20.0, 8.0)] {
        let shape = rectangle(beam, draft);
        let b = 0.5 * beam;
        for k in [0.01, 0.3, 1.0, 4.0] {
            for beta_deg in [10.0_f64, 45.0, 90.0, 135.0] {
                let s = beta_deg.to_radians().sin();
                let a = k * s;
                let et = (-k * draft).exp();
                let f2 = 2.0 * (a * b).sin() * (1.0 - et) / k;
                let f4 = 2.0
                    * (-et * ((a * b).sin() / (a * a) - b * (a * b).cos() / a)
                        - (a * b).sin() * (et * (draft / k + 1.0 / (k * k)) - 1.0 / (k * k)));
                let got = lateral_froude_krylov_integrals(&shape, k, s);
                let e2 = (got[0] - Complex64::new(0.0, f2)).norm() / beam;
                let e4 = (got[1] - Complex64::new(0.0, f4)).norm() / (beam * beam);
                worst = worst.max(e2).max(e4);
            }
        }
    }
    eprintln!("rectangle Froude-Krylov sway/roll vs closed form: worst {worst:.2e} (of B, B^2)");
    assert!(worst < 1e-6, "{worst}");
}

/// Finite depth is not implemented for the antisymmetric problems: a typed
/// error, not a deep-water answer.
#[test]
fn finite_depth_is_refused() {
    let water = Water {
        depth: Depth::Finite(5.0),
        ..WATER
    };
    let e = solver().sway_roll(&rectangle(2.0, 1.0), Frequency::Finite(2.0), &water);
    assert!(
        matches!(e, Err(SectionError::DeepWaterOnly { .. })),
        "{e:?}"
    );
}
