//! The coupled response of one ship in one operating condition over a
//! wave-frequency grid refined at the resonances (docs/theory.md §8).

use super::loads::{LoadSummation, SectionLoads};
use super::refinement::{peak_refinement, resonance_cluster, PEAK_WINDOW};
use super::system::ModalStructure;
use super::wet::WetMode;
use crate::beam::DryModes;
use crate::sections::hull::HullSections;
use crate::ship::{Condition, Hull, Ship};
use crate::strip::coefficients::StripModel;
use num_complex::Complex64;
use rayon::prelude::*;

/// The response at one wave frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyResponse {
    /// ω₀, rad/s.
    pub omega_wave: f64,
    /// ω_e, rad/s (signed, floored as in [`crate::strip::coefficients`]).
    pub omega_encounter: f64,
    /// True where |ω_e| was floored.
    pub encounter_floored: bool,
    /// ξ_r per unit wave amplitude.
    pub coordinates: Vec<Complex64>,
    /// Bending moment and shear at the cuts.
    pub loads: SectionLoads,
}

/// Everything needed to solve the coupled problem of one ship.
pub struct ResponseModel<'a> {
    /// The dry modes.
    pub modes: &'a DryModes,
    /// a, K, B_s.
    pub structure: ModalStructure,
    /// The strip-theory model (its quadrature has probes at the cuts).
    pub strip: StripModel<'a>,
    /// Bending moment and shear machinery.
    pub summation: LoadSummation,
    /// Wet modes at zero speed (for the refinement).
    pub wet: Vec<WetMode>,
}

/// The response of one condition.
#[derive(Debug, Clone, PartialEq)]
pub struct ConditionResponse {
    /// The condition.
    pub condition: Condition,
    /// Per wave frequency, ω₀ increasing.
    pub frequencies: Vec<FrequencyResponse>,
    /// Wave frequencies added by the refinement.
    pub refined: usize,
}

impl<'a> ResponseModel<'a> {
    /// The model of `ship` (with its `hull`), dry modes `modes` and solved
    /// `sections`: cuts at every hull station, midship and the beam ends;
    /// the 3-D correction as the file says; wet modes of every mode.
    pub fn new(
        ship: &Ship,
        hull: &Hull,
        modes: &'a DryModes,
        sections: &'a HullSections,
    ) -> ResponseModel<'a> {
        Self::with_three_d_form(ship, hull, modes, sections, Default::default())
    }

    /// The same with the 3-D factors entering the added mass in `form`
    /// (the time domain's causal form, docs/theory.md §10.2).
    pub fn with_three_d_form(
        ship: &Ship,
        hull: &Hull,
        modes: &'a DryModes,
        sections: &'a HullSections,
        form: crate::strip::three_d::Form,
    ) -> ResponseModel<'a> {
        let nodes = modes.x();
        let mut cuts: Vec<f64> = hull.stations.iter().map(|s| s.x).collect();
        cuts.extend([0.5 * ship.length_pp, nodes[0], nodes[nodes.len() - 1]]);
        let mut summation = LoadSummation::new(modes, &ship.structure, &cuts);
        let factors = ship
            .analysis
            .three_d_correction
            .then(|| StripModel::hull_factors(modes, ship.length_pp, hull));
        let strip = StripModel::new(
            modes,
            hull,
            sections,
            &summation.cuts,
            factors,
            ship.length_pp,
            ship.water,
        )
        .with_three_d_form(form);
        let structure = ModalStructure::new(modes, &ship.structure.damping);
        summation.material_damping = modes
            .modes
            .iter()
            .map(|m| {
                if m.kind.is_rigid() || m.omega <= 0.0 {
                    0.0
                } else {
                    2.0 * structure.damping_ratio[m.index] / m.omega
                }
            })
            .collect();
        let wet = super::wet::wet_modes(modes, &structure, &strip, 0..modes.modes.len());
        ResponseModel {
            modes,
            structure,
            strip,
            summation,
            wet,
        }
    }

    /// Index of the cut nearest to `x`.
    pub fn cut_near(&self, x: f64) -> usize {
        let c = &self.summation.cuts;
        (0..c.len())
            .min_by(|&a, &b| (c[a] - x).abs().total_cmp(&(c[b] - x).abs()))
            .unwrap_or(0)
    }

    /// The response at wave frequency ω₀ (None if the system is singular).
    pub fn frequency(&self, condition: &Condition, omega_wave: f64) -> Option<FrequencyResponse> {
        let sectional = self.strip.sectional_loads(condition, omega_wave);
        let c = self.strip.generalized(&sectional);
        let xi = self.structure.solve(&c, &self.strip.restoring)?;
        // ΔF = ω² (A_J − A_2D) ξ, A_2D,kl = A_J,kl / pair factor.
        let kinds: Vec<_> = self.modes.modes.iter().map(|m| m.kind).collect();
        let j = &self.strip.added_mass_factors;
        let w2 = c.omega_encounter * c.omega_encounter;
        let n = xi.len();
        let correction: Vec<Complex64> = match self.strip.three_d_form() {
            crate::strip::three_d::Form::AddedMass => (0..n)
                .map(|k| {
                    (0..n)
                        .map(|l| {
                            let s = crate::strip::three_d::pair_factor(&kinds, j, k, l);
                            w2 * c.radiation.added_mass[(k, l)] * (1.0 - 1.0 / s) * xi[l]
                        })
                        .sum()
                })
                .collect(),
            crate::strip::three_d::Form::InfiniteFrequency => {
                let d = self
                    .strip
                    .added_mass_correction(c.omega_encounter, condition.speed);
                (0..n)
                    .map(|k| (0..n).map(|l| w2 * d[(k, l)] * xi[l]).sum())
                    .collect()
            }
        };
        let loads = self
            .summation
            .section_loads(&self.strip, &sectional, &xi, &correction);
        Some(FrequencyResponse {
            omega_wave,
            omega_encounter: c.omega_encounter,
            encounter_floored: c.encounter_floored,
            coordinates: xi,
            loads,
        })
    }

    /// Total damping ratio of flexible mode r near ω_r at speed U:
    /// (B_rr + B_s,rr) / (2 ω_r (a_rr + A_rr)).
    fn damping_ratio(&self, r: usize, omega: f64, speed: f64) -> f64 {
        let rad = self.strip.radiation(omega, speed);
        (rad.damping[(r, r)] + self.structure.structural_damping[r])
            / (2.0 * omega * (self.structure.generalized_mass[r] + rad.added_mass[(r, r)]))
    }

    /// The response of `condition` on the wave frequencies `base`, plus
    /// the refinement around every wet flexible resonance when `refine`.
    pub fn condition(&self, condition: Condition, base: &[f64], refine: bool) -> ConditionResponse {
        self.condition_refined(condition, base, if refine { usize::MAX } else { 0 })
    }

    /// The response of `condition` on the wave frequencies `base`, plus
    /// the refinement around the wet resonances of the `refined_modes`
    /// lowest flexible modes.
    pub fn condition_refined(
        &self,
        condition: Condition,
        base: &[f64],
        refined_modes: usize,
    ) -> ConditionResponse {
        let (lo, hi) = base
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &w| {
                (a.min(w), b.max(w))
            });
        let mut grid: Vec<f64> = base.to_vec();
        let mut widths = Vec::new();
        {
            for wet in self
                .wet
                .iter()
                .filter(|m| m.kind.flexible_rank().is_some_and(|f| f < refined_modes))
            {
                let zeta = self.damping_ratio(wet.index, wet.omega, condition.speed);
                for we in resonance_cluster(wet.omega, zeta) {
                    grid.extend(
                        self.strip
                            .water()
                            .wave_frequencies_for_encounter(we, condition.speed, condition.heading)
                            .into_iter()
                            .filter(|w| *w >= lo && *w <= hi),
                    );
                }
                widths.push((wet.index, wet.omega, 0.05 * zeta * wet.omega));
            }
        }
        sort_unique(&mut grid);
        let mut frequencies: Vec<FrequencyResponse> = grid
            .par_iter()
            .filter_map(|&w| self.frequency(&condition, w))
            .collect();
        // Bisect next to each sampled peak of the resonance until it is
        // resolved.
        for (r, omega_r, width) in widths {
            for _ in 0..12 {
                let omega_wave: Vec<f64> = frequencies.iter().map(|f| f.omega_wave).collect();
                let mut extra = Vec::new();
                for peak in resonant_maxima(&frequencies, r, omega_r) {
                    extra.extend(peak_refinement(&omega_wave, peak, width, |w| {
                        self.strip.encounter(&condition, w).0.omega_encounter
                    }));
                }
                if extra.is_empty() {
                    break;
                }
                let new: Vec<FrequencyResponse> = extra
                    .par_iter()
                    .filter_map(|&w| self.frequency(&condition, w))
                    .collect();
                frequencies.extend(new);
                frequencies.sort_by(|a, b| a.omega_wave.total_cmp(&b.omega_wave));
                frequencies.dedup_by(|a, b| a.omega_wave == b.omega_wave);
            }
        }
        let refined = frequencies.len().saturating_sub(base.len());
        ConditionResponse {
            condition,
            frequencies,
            refined,
        }
    }
}

/// Sorts and removes exact and near duplicates (relative 1e-12).
fn sort_unique(v: &mut Vec<f64>) {
    v.sort_by(f64::total_cmp);
    v.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * a.abs().max(1e-300));
}

/// Indices of the interior local maxima of |ξ_r| whose |ω_e| lies within
/// ±[`PEAK_WINDOW`] of the resonance `omega_r` and reach half the largest
/// |ξ_r| there, whatever the response elsewhere (the lobes of the
/// short-wave excitation inside the window stay below; the cluster
/// resolves a smaller peak of a second wave-frequency branch).
fn resonant_maxima(f: &[FrequencyResponse], r: usize, omega_r: f64) -> Vec<usize> {
    let inside =
        |x: &FrequencyResponse| (x.omega_encounter.abs() - omega_r).abs() <= PEAK_WINDOW * omega_r;
    let a: Vec<f64> = f.iter().map(|x| x.coordinates[r].norm()).collect();
    let top = f
        .iter()
        .zip(&a)
        .filter(|(x, _)| inside(x))
        .map(|(_, v)| *v)
        .fold(0.0_f64, f64::max);
    (1..a.len().saturating_sub(1))
        .filter(|&i| {
            inside(&f[i]) && a[i] >= a[i - 1] && a[i] >= a[i + 1] && a[i] >= 0.5 * top && top > 0.0
        })
        .collect()
}

impl ConditionResponse {
    /// ω₀ of every frequency.
    pub fn omega_wave(&self) -> Vec<f64> {
        self.frequencies.iter().map(|f| f.omega_wave).collect()
    }

    /// ω_e of every frequency.
    pub fn omega_encounter(&self) -> Vec<f64> {
        self.frequencies.iter().map(|f| f.omega_encounter).collect()
    }

    /// ξ_r at every frequency.
    pub fn coordinate(&self, r: usize) -> Vec<Complex64> {
        self.frequencies.iter().map(|f| f.coordinates[r]).collect()
    }

    /// Vertical displacement w(x) = Σ ψ_r(x) ξ_r (rigid + flexible), m per m.
    pub fn displacement_at(&self, modes: &DryModes, x: f64, flexible_only: bool) -> Vec<Complex64> {
        let psi: Vec<f64> = modes
            .modes
            .iter()
            .map(|m| {
                if flexible_only && m.kind.is_rigid() {
                    0.0
                } else {
                    modes.deflection_at(m.index, x)
                }
            })
            .collect();
        self.frequencies
            .iter()
            .map(|f| f.coordinates.iter().zip(&psi).map(|(c, p)| c * p).sum())
            .collect()
    }

    /// Vertical acceleration at `x`, −ω_e² w(x), m/s² per m wave amplitude.
    pub fn acceleration_at(&self, modes: &DryModes, x: f64) -> Vec<Complex64> {
        self.displacement_at(modes, x, false)
            .into_iter()
            .zip(&self.frequencies)
            .map(|(w, f)| -f.omega_encounter * f.omega_encounter * w)
            .collect()
    }

    /// Pitch angle, bow down positive (docs/theory.md §1.5): −(dψ₁/dx) ξ₁,
    /// rad per m.
    pub fn pitch_angle(&self, modes: &DryModes) -> Vec<Complex64> {
        let pitch = modes.pitch();
        let slope = modes.slope_at(pitch, modes.centre_of_gravity);
        self.frequencies
            .iter()
            .map(|f| -slope * f.coordinates[pitch])
            .collect()
    }

    /// Bending moment at cut `c` by force summation (default) or modes.
    pub fn bending_moment(&self, c: usize, summation: bool) -> Vec<Complex64> {
        self.at_cut(c, |l| {
            if summation {
                &l.moment_summation
            } else {
                &l.moment_modal
            }
        })
    }

    /// Shear force at cut `c`.
    pub fn shear_force(&self, c: usize, summation: bool) -> Vec<Complex64> {
        self.at_cut(c, |l| {
            if summation {
                &l.shear_summation
            } else {
                &l.shear_modal
            }
        })
    }

    fn at_cut(&self, c: usize, pick: impl Fn(&SectionLoads) -> &Vec<Complex64>) -> Vec<Complex64> {
        self.frequencies.iter().map(|f| pick(&f.loads)[c]).collect()
    }
}
