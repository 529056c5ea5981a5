//! The lateral (horizontal-plane and torsional) response of one ship
//! (docs/theory.md §11.4–11.7): the lateral modal structure, the viscous
//! roll damping fixed at the natural roll frequency, the wet lateral
//! modes, and per wave frequency the coupled solve
//!
//! ```text
//! Z(ω) ξ = E,   Z = −ω² (a + A) + iω (B + B_v + B_s) + K + C
//! ```
//!
//! with the horizontal bending moment, torsional moment and bimoment at the
//! cuts by mode displacement.

use super::system::ModalStructure;
use super::wet::{wet_root, WetRoot};
use crate::beam::lateral::{LateralKind, LateralModes};
use crate::strip::diffraction::Encounter;
use crate::strip::lateral::model::LateralStripModel;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// Iterations of ω_φ² = C/(a + A(ω_φ)) (a contraction: A changes slowly).
const ROLL_FREQUENCY_ITERATIONS: usize = 50;

/// The natural roll frequency and the viscous roll damping fixed there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollDamping {
    /// ω_φ, rad/s, of the rigid roll mode alone at zero speed.
    pub natural_frequency: f64,
    /// ζ_φ of the file (fraction of critical, viscous part).
    pub viscous_ratio: f64,
    /// The potential-theory roll damping at ω_φ as a fraction of critical.
    pub potential_ratio: f64,
    /// B_v of the rigid roll, N m s.
    pub viscous_damping: f64,
}

/// One wet lateral mode (zero speed).
#[derive(Debug, Clone, PartialEq)]
pub struct LateralWetMode {
    /// The dry mode it continues.
    pub index: usize,
    /// That dry mode's kind.
    pub kind: LateralKind,
    /// ω, rad/s.
    pub omega: f64,
    /// Hz.
    pub frequency_hz: f64,
    /// Share of the dry mode in the wet mode's generalized mass.
    pub dry_share: f64,
    /// |h| within 1e-10 ω².
    pub converged: bool,
}

/// The lateral response at one wave frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct LateralFrequencyResponse {
    /// ω₀, rad/s.
    pub omega_wave: f64,
    /// ω_e, rad/s (signed, floored).
    pub omega_encounter: f64,
    /// ξ_r per unit wave amplitude (sway, yaw, roll, flexible).
    pub coordinates: Vec<Complex64>,
    /// M_z at the cuts, N m per m of wave amplitude (port side in tension +).
    pub horizontal_moment: Vec<Complex64>,
    /// T at the cuts, N m per m.
    pub torsional_moment: Vec<Complex64>,
    /// B_w at the cuts, N m² per m.
    pub bimoment: Vec<Complex64>,
}

/// Everything needed to solve the lateral problem of one ship.
pub struct LateralResponseModel<'a> {
    /// The lateral dry modes.
    pub modes: &'a LateralModes,
    /// a, K, B_s (diagonal).
    pub structure: ModalStructure,
    /// The lateral strip model.
    pub strip: LateralStripModel<'a>,
    /// B_v for every pair (frequency-independent), kg m²/s.
    pub viscous_roll: DMatrix<f64>,
    /// The roll frequency and damping.
    pub roll: RollDamping,
    /// The wet lateral modes.
    pub wet: Vec<LateralWetMode>,
    /// Cut positions, m from the AP.
    pub cuts: Vec<f64>,
    /// Modal loads [cut][mode]: [M_z, T, B_w].
    modal_loads: Vec<Vec<[f64; 3]>>,
}

impl<'a> LateralResponseModel<'a> {
    /// The model of `modes` and `strip` with the structural damping ratio
    /// `structural_ratio` in every flexible lateral mode, viscous roll
    /// damping `roll_ratio` (fraction of critical), loads at `cuts`; None
    /// when the modes have no rigid roll or the roll restoring is not
    /// positive (docs/theory.md §11.4).
    pub fn new(
        modes: &'a LateralModes,
        strip: LateralStripModel<'a>,
        structural_ratio: f64,
        roll_ratio: f64,
        cuts: &[f64],
    ) -> Option<LateralResponseModel<'a>> {
        let list = modes.modes();
        let mass: Vec<f64> = list.iter().map(|m| m.generalized_mass).collect();
        let omega: Vec<f64> = list.iter().map(|m| m.natural_frequency).collect();
        let ratio: Vec<f64> = list
            .iter()
            .map(|m| {
                if m.kind.is_flexible() {
                    structural_ratio
                } else {
                    0.0
                }
            })
            .collect();
        let structure = ModalStructure::from_diagonal(&mass, &omega, &ratio);
        let r = list.iter().position(|m| m.kind == LateralKind::Roll)?;
        let c = strip.restoring[(r, r)];
        if c <= 0.0 || !c.is_finite() {
            return None;
        }
        // ω_φ² = C/(a + A(ω_φ)) by fixed-point iteration from the dry value.
        let mut w = (c / mass[r]).sqrt();
        for _ in 0..ROLL_FREQUENCY_ITERATIONS {
            let a = strip.radiation(w, 0.0).added_mass[(r, r)];
            let next = (c / (mass[r] + a)).sqrt();
            let done = (next - w).abs() <= 1e-12 * w;
            w = next;
            if done {
                break;
            }
        }
        let rad = strip.radiation(w, 0.0);
        let inertia = mass[r] + rad.added_mass[(r, r)];
        let critical = 2.0 * (c * inertia).sqrt();
        let target = roll_ratio * critical;
        let shape = strip.roll_damping_shape[(r, r)];
        let kappa = if shape > 0.0 { target / shape } else { 0.0 };
        let viscous_roll = &strip.roll_damping_shape * kappa;
        let roll = RollDamping {
            natural_frequency: w,
            viscous_ratio: roll_ratio,
            potential_ratio: rad.damping[(r, r)] / critical,
            viscous_damping: viscous_roll[(r, r)],
        };
        let modal_loads = cuts
            .iter()
            .map(|&x| {
                (0..list.len())
                    .map(|m| {
                        let l = modes.modal_loads_at(m, x);
                        [l.horizontal_moment, l.torsional_moment, l.bimoment]
                    })
                    .collect()
            })
            .collect();
        let mut model = LateralResponseModel {
            modes,
            structure,
            strip,
            viscous_roll,
            roll,
            wet: Vec::new(),
            cuts: cuts.to_vec(),
            modal_loads,
        };
        model.wet = model.wet_modes();
        Some(model)
    }

    /// The wet modes of every lateral mode with a restoring (roll) or
    /// stiffness (flexible), at zero speed (docs/theory.md §8.3's secant).
    fn wet_modes(&self) -> Vec<LateralWetMode> {
        let added_mass = |w: f64| self.strip.radiation(w, 0.0).added_mass;
        self.modes
            .modes()
            .iter()
            .enumerate()
            .filter(|(_, m)| m.kind == LateralKind::Roll || m.kind.is_flexible())
            .filter_map(|(r, m)| {
                let start = if m.kind.is_flexible() {
                    m.natural_frequency
                } else {
                    self.roll.natural_frequency
                };
                let WetRoot {
                    omega,
                    dry_share,
                    converged,
                    ..
                } = wet_root(
                    &self.structure,
                    &added_mass,
                    &self.strip.restoring,
                    r,
                    start,
                )?;
                Some(LateralWetMode {
                    index: r,
                    kind: m.kind,
                    omega,
                    frequency_hz: omega / (2.0 * std::f64::consts::PI),
                    dry_share,
                    converged,
                })
            })
            .collect()
    }

    /// The response to the wave `e` (its ω_e floored as the vertical
    /// problem's), or None if Z is singular there.
    pub fn frequency(&self, e: &Encounter) -> Option<LateralFrequencyResponse> {
        let w = e.omega_encounter;
        let cuts = self.cuts.len();
        if e.heading.sin().abs() < 1e-12 {
            // Head and following seas: the odd part of the wave, and so every
            // lateral force and response, vanishes (docs/theory.md §11.5).
            let zero = Complex64::new(0.0, 0.0);
            return Some(LateralFrequencyResponse {
                omega_wave: e.omega_wave,
                omega_encounter: w,
                coordinates: vec![zero; self.structure.modes()],
                horizontal_moment: vec![zero; cuts],
                torsional_moment: vec![zero; cuts],
                bimoment: vec![zero; cuts],
            });
        }
        let rad = self.strip.radiation(w, e.speed);
        let damping = &rad.damping + &self.viscous_roll;
        let z = self
            .structure
            .impedance_at(w, &rad.added_mass, &damping, &self.strip.restoring);
        let (fk, diffraction) = self.strip.excitation(e);
        let excitation =
            DVector::from_iterator(fk.len(), fk.iter().zip(&diffraction).map(|(a, b)| a + b));
        let xi: Vec<Complex64> = z.lu().solve(&excitation)?.iter().copied().collect();
        if !xi.iter().all(|v| v.re.is_finite() && v.im.is_finite()) {
            return None;
        }
        let load = |c: usize, kind: usize| -> Complex64 {
            self.modal_loads[c]
                .iter()
                .zip(&xi)
                .map(|(l, x)| x * l[kind])
                .sum()
        };
        Some(LateralFrequencyResponse {
            omega_wave: e.omega_wave,
            omega_encounter: w,
            horizontal_moment: (0..cuts).map(|c| load(c, 0)).collect(),
            torsional_moment: (0..cuts).map(|c| load(c, 1)).collect(),
            bimoment: (0..cuts).map(|c| load(c, 2)).collect(),
            coordinates: xi,
        })
    }

    /// Index of the cut nearest to `x`.
    pub fn cut_near(&self, x: f64) -> usize {
        self.cuts
            .iter()
            .enumerate()
            .min_by(|a, b| (a.1 - x).abs().total_cmp(&(b.1 - x).abs()))
            .map_or(0, |(i, _)| i)
    }
}
