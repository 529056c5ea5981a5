//! All generalized coefficients of one ship in one condition over a
//! wave-frequency grid: A_kl(ω_e), B_kl(ω_e), C_kl and E_k(ω₀) split into
//! Froude–Krylov and diffraction (THEORY.md §5–7).
//!
//! Encounter frequency (THEORY.md §1, deep water): ω_e = ω₀ − k U cos β,
//! k = ω₀²/g. In following and quartering seas ω_e can vanish or turn
//! negative. The engine keeps the sign of ω_e (all complex amplitudes are
//! for exp(+iω_e t)); A and B are even in ω_e and use the sections at
//! |ω_e|; the diffraction integral at ω_e < 0 is the conjugate of the one
//! at |ω_e|; |ω_e| is floored at [`min_encounter_frequency`] so that the
//! U/ω_e terms stay finite (the strip-theory speed terms are not valid as
//! ω_e → 0 in any case, and such points are flagged in the output).

use super::diffraction::{diffraction_excitation, Encounter};
use super::excitation::froude_krylov_excitation;
use super::quadrature::HullQuadrature;
use super::radiation::GeneralizedRadiation;
use super::restoring::restoring;
use super::tabulated::TabulatedSections;
use crate::beam::DryModes;
use crate::sections::hull::HullSections;
use crate::ship::{Condition, Hull};
use nalgebra::DMatrix;
use num_complex::Complex64;

/// Smallest |ω_e| used, rad/s: 1e-3 √(g/L).
pub fn min_encounter_frequency(gravity: f64, length: f64) -> f64 {
    1e-3 * (gravity / length).sqrt()
}

/// ω_e = ω₀ − (ω₀²/g) U cos β, with |ω_e| floored (sign kept, + at 0).
pub fn encounter_frequency(
    omega_wave: f64,
    speed: f64,
    heading: f64,
    gravity: f64,
    floor: f64,
) -> f64 {
    let w = omega_wave - omega_wave * omega_wave / gravity * speed * heading.cos();
    if w.abs() >= floor {
        w
    } else if w < 0.0 {
        -floor
    } else {
        floor
    }
}

/// Coefficients at one wave frequency.
#[derive(Debug, Clone)]
pub struct FrequencyCoefficients {
    /// ω₀, rad/s.
    pub omega_wave: f64,
    /// ω_e, rad/s (signed, floored).
    pub omega_encounter: f64,
    /// True where |ω₀ − k U cos β| was below the floor.
    pub encounter_floored: bool,
    /// A_kl(ω_e), B_kl(ω_e).
    pub radiation: GeneralizedRadiation,
    /// E_k^FK per unit wave amplitude.
    pub froude_krylov: Vec<Complex64>,
    /// E_k^D per unit wave amplitude.
    pub diffraction: Vec<Complex64>,
}

/// Everything for one condition.
#[derive(Debug, Clone)]
pub struct ConditionCoefficients {
    /// The condition.
    pub condition: Condition,
    /// C_kl.
    pub restoring: DMatrix<f64>,
    /// Per wave frequency.
    pub frequencies: Vec<FrequencyCoefficients>,
}

/// The encounter-frequency grid on which the sections are solved for a
/// set of conditions and wave frequencies: `count` points spanning every
/// |ω_e| needed.
pub fn encounter_grid(
    conditions: &[Condition],
    omega_wave: &[f64],
    gravity: f64,
    floor: f64,
    count: usize,
) -> Vec<f64> {
    let mut lo = f64::INFINITY;
    let mut hi: f64 = 0.0;
    for c in conditions {
        for &w in omega_wave {
            let we = encounter_frequency(w, c.speed, c.heading, gravity, floor).abs();
            lo = lo.min(we);
            hi = hi.max(we);
        }
    }
    if hi.partial_cmp(&lo) != Some(std::cmp::Ordering::Greater) {
        hi = lo * 1.5 + floor;
    }
    let count = count.max(2);
    (0..count)
        .map(|i| lo + (hi - lo) * i as f64 / (count - 1) as f64)
        .collect()
}

impl ConditionCoefficients {
    /// Assembles all coefficients for `condition` at the wave frequencies
    /// `omega_wave`, from sections solved on an encounter grid covering them.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        modes: &DryModes,
        hull: &Hull,
        sections: &HullSections,
        condition: Condition,
        omega_wave: &[f64],
        length_pp: f64,
        density: f64,
        gravity: f64,
    ) -> ConditionCoefficients {
        let table = TabulatedSections::new(sections);
        let xs: Vec<f64> = hull.stations.iter().map(|s| s.x).collect();
        let q = HullQuadrature::new(modes, xs[0], xs[xs.len() - 1], &xs);
        let floor = min_encounter_frequency(gravity, length_pp);
        let frequencies = omega_wave
            .iter()
            .map(|&w0| {
                let k = w0 * w0 / gravity;
                let raw = w0 - k * condition.speed * condition.heading.cos();
                let we =
                    encounter_frequency(w0, condition.speed, condition.heading, gravity, floor);
                let e = Encounter {
                    omega_wave: w0,
                    omega_encounter: we,
                    wavenumber: k,
                    heading: condition.heading,
                    speed: condition.speed,
                    x_mid: 0.5 * length_pp,
                };
                FrequencyCoefficients {
                    omega_wave: w0,
                    omega_encounter: we,
                    encounter_floored: raw.abs() < floor,
                    radiation: GeneralizedRadiation::new(&q, &table, we, condition.speed),
                    froude_krylov: froude_krylov_excitation(
                        &q,
                        hull,
                        k,
                        condition.heading,
                        0.5 * length_pp,
                        density,
                        gravity,
                    ),
                    diffraction: diffraction_excitation(&q, sections, &e, density, gravity),
                }
            })
            .collect();
        ConditionCoefficients {
            condition,
            restoring: restoring(&q, &table, density, gravity),
            frequencies,
        }
    }
}
