//! All generalized coefficients of one ship in one condition over a
//! wave-frequency grid: A_kl(ω_e), B_kl(ω_e), C_kl and E_k(ω₀) split into
//! Froude–Krylov and diffraction (docs/theory.md §5–7).
//!
//! Encounter frequency (docs/theory.md §1): ω_e = ω₀ − k U cos β, with
//! k = ω₀²/g in deep water and the root of ω₀² = g k tanh kh in depth h
//! (the model's [`Water`]). In following and quartering seas ω_e can vanish or turn
//! negative. The engine keeps the sign of ω_e (all complex amplitudes are
//! for exp(+iω_e t)); A and B are even in ω_e and use the sections at
//! |ω_e|; the diffraction integral at ω_e < 0 is the conjugate of the one
//! at |ω_e|; |ω_e| is floored at [`min_encounter_frequency`] so that the
//! U/ω_e terms stay finite (the strip-theory speed terms are not valid as
//! ω_e → 0 in any case, and such points are flagged in the output).
//!
//! [`StripModel`] holds everything that does not depend on the frequency
//! (quadrature, sectional interpolants, station contours, C_kl, the 3-D
//! correction factors); [`StripModel::sectional_loads`] gives the sectional
//! quantities of one frequency at the quadrature points, from which both
//! the generalized coefficients and the force-summation loads of the
//! response stage are formed.

use super::diffraction::{sectional_diffraction_with_phase, speed_moment, Encounter};
use super::excitation::{froude_krylov_sectional, station_integral, station_shapes};
use super::quadrature::HullQuadrature;
use super::radiation::{GeneralizedRadiation, RadiationBasis};
use super::restoring::restoring;
use super::sectional::SectionalCoefficients;
use super::tabulated::TabulatedSections;
use super::three_d;
use crate::beam::{DryModes, ModeKind};
use crate::interpolation::{pchip_slopes, PchipSampler};
use crate::sections::geometry::SectionShape;
use crate::sections::hull::HullSections;
use crate::ship::{Condition, Hull};
use crate::water::Water;
use nalgebra::DMatrix;
use num_complex::Complex64;

/// Smallest |ω_e| used, rad/s: 1e-3 √(g/L).
pub fn min_encounter_frequency(water: &Water, length: f64) -> f64 {
    1e-3 * (water.gravity / length).sqrt()
}

/// ω_e = ω₀ − k(ω₀) U cos β (k of `water`), with |ω_e| floored (sign kept, + at 0).
pub fn encounter_frequency(
    omega_wave: f64,
    speed: f64,
    heading: f64,
    water: &Water,
    floor: f64,
) -> f64 {
    floored_encounter(water.encounter_frequency(omega_wave, speed, heading), floor)
}

/// ω_e with |ω_e| floored at `floor` (sign kept, + at 0).
fn floored_encounter(w: f64, floor: f64) -> f64 {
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
    /// A_kl(ω_e), B_kl(ω_e) (A with the 3-D correction when the model
    /// has one).
    pub radiation: GeneralizedRadiation,
    /// E_k^FK per unit wave amplitude.
    pub froude_krylov: Vec<Complex64>,
    /// E_k^D per unit wave amplitude.
    pub diffraction: Vec<Complex64>,
}

impl FrequencyCoefficients {
    /// E_k = E_k^FK + E_k^D per unit wave amplitude (docs/theory.md §6).
    pub fn excitation(&self) -> Vec<Complex64> {
        self.froude_krylov
            .iter()
            .zip(&self.diffraction)
            .map(|(f, d)| f + d)
            .collect()
    }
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
    water: &Water,
    floor: f64,
    count: usize,
) -> Vec<f64> {
    let mut lo = f64::INFINITY;
    let mut hi: f64 = 0.0;
    for c in conditions {
        for &w in omega_wave {
            let we = encounter_frequency(w, c.speed, c.heading, water, floor).abs();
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

/// Sectional quantities of one frequency at the quadrature points.
#[derive(Debug, Clone)]
pub struct SectionalLoads {
    /// The wave seen by the ship.
    pub encounter: Encounter,
    /// True where |ω_e| was floored.
    pub encounter_floored: bool,
    /// a(x_q, |ω_e|), kg/m (2-D strip values, no 3-D correction).
    pub added_mass: Vec<f64>,
    /// b(x_q, |ω_e|), kg/(m s).
    pub damping: Vec<f64>,
    /// Sectional Froude–Krylov force ρ g F e^{−ik(x−x_m) cos β}, N/m.
    pub froude_krylov: Vec<Complex64>,
    /// Sectional diffraction force f^D, N/m (its speed term is
    /// [`speed_moment`]).
    pub diffraction: Vec<Complex64>,
}

/// The frequency-independent part of the strip-theory model of one ship.
pub struct StripModel<'a> {
    /// Quadrature along the hull with the mode shapes.
    pub quadrature: HullQuadrature,
    /// Waterline breadth B(x_q), m.
    pub breadth: Vec<f64>,
    /// C_kl.
    pub restoring: DMatrix<f64>,
    /// J of every mode (1 for rigid modes, and for all when the correction
    /// is off).
    pub added_mass_factors: Vec<f64>,
    sections: &'a HullSections,
    table: TabulatedSections,
    /// PCHIP from the stations to the quadrature points.
    sampler: PchipSampler,
    radiation_basis: RadiationBasis,
    shapes: Vec<Option<SectionShape>>,
    length_pp: f64,
    water: Water,
    /// The kind of every mode.
    kinds: Vec<ModeKind>,
    /// Where the 3-D factors enter A.
    three_d_form: three_d::Form,
}

impl<'a> StripModel<'a> {
    /// The model of `hull` with dry modes `modes` and solved `sections`;
    /// the quadrature breaks at every station and at `cuts` (where the
    /// response stage sums forces); `added_mass_factors` are the J_n of
    /// every mode (see [`three_d`]; `None` = no correction).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        modes: &DryModes,
        hull: &Hull,
        sections: &'a HullSections,
        cuts: &[f64],
        added_mass_factors: Option<Vec<f64>>,
        length_pp: f64,
        water: Water,
    ) -> StripModel<'a> {
        debug_assert_eq!(
            sections.depth(),
            water.depth.metres(),
            "the sections were solved in another water depth than the model's"
        );
        let table = TabulatedSections::new(sections);
        let station_x: Vec<f64> = hull.stations.iter().map(|s| s.x).collect();
        let mut breaks = station_x.clone();
        breaks.extend_from_slice(cuts);
        let mut quadrature =
            HullQuadrature::new(modes, station_x[0], station_x[station_x.len() - 1], &breaks);
        quadrature.add_probes(modes, cuts);
        let breadth = quadrature.x.iter().map(|&x| table.breadth(x)).collect();
        let sampler = PchipSampler::new(station_x.clone(), &quadrature.x);
        StripModel {
            radiation_basis: RadiationBasis::new(&quadrature, &sampler),
            sampler,
            restoring: restoring(&quadrature, &table, &water),
            breadth,
            added_mass_factors: added_mass_factors.unwrap_or_else(|| vec![1.0; modes.modes.len()]),
            quadrature,
            sections,
            shapes: station_shapes(hull),
            table,
            length_pp,
            water,
            kinds: modes.modes.iter().map(|m| m.kind).collect(),
            three_d_form: three_d::Form::AddedMass,
        }
    }

    /// The same model with the 3-D factors entering A in `form`.
    pub fn with_three_d_form(mut self, form: three_d::Form) -> StripModel<'a> {
        self.three_d_form = form;
        self
    }

    /// Where the 3-D factors enter A.
    pub fn three_d_form(&self) -> three_d::Form {
        self.three_d_form
    }

    /// A_used − A_2D at encounter frequency ω_e and speed U: the
    /// generalized added mass the 3-D factors add (zero without them).
    pub fn added_mass_correction(&self, omega_encounter: f64, speed: f64) -> DMatrix<f64> {
        let (a, b) = self.table.station_values(omega_encounter.abs());
        let plain = self.uncorrected(&a, &b, omega_encounter, speed).added_mass;
        self.radiation_of_stations(&a, &b, omega_encounter, speed)
            .added_mass
            - plain
    }

    /// A and B from station values without the 3-D correction.
    fn uncorrected(
        &self,
        added_mass: &[f64],
        damping: &[f64],
        omega_encounter: f64,
        speed: f64,
    ) -> GeneralizedRadiation {
        let knots = self.sampler.knots();
        let (sa, sb) = (
            pchip_slopes(knots, added_mass),
            pchip_slopes(knots, damping),
        );
        self.radiation_basis
            .radiation((added_mass, &sa), (damping, &sb), omega_encounter, speed)
    }

    /// J_n of every mode of `modes` for a ship of length `length` with
    /// `hull` (L/B with the largest waterline beam).
    pub fn hull_factors(modes: &DryModes, length: f64, hull: &Hull) -> Vec<f64> {
        let beam = hull
            .stations
            .iter()
            .map(|s| s.beam())
            .fold(0.0_f64, f64::max);
        Self::lewis_factors(modes, length, beam)
    }

    /// J_n of every mode of `modes` by [`three_d::JFactor`] for a ship of
    /// length `length` and largest waterline beam `beam`.
    pub fn lewis_factors(modes: &DryModes, length: f64, beam: f64) -> Vec<f64> {
        let j = three_d::JFactor::new(length, beam);
        modes
            .modes
            .iter()
            .map(|m| {
                if m.kind.is_rigid() {
                    1.0
                } else {
                    j.nodes(m.nodes.max(2))
                }
            })
            .collect()
    }

    /// Midship, m from the AP (the phase origin of the waves).
    pub fn midship(&self) -> f64 {
        0.5 * self.length_pp
    }

    /// The water: ρ, g and the dispersion relation.
    pub fn water(&self) -> &Water {
        &self.water
    }

    /// The wave seen by the ship in `condition` at wave frequency ω₀ (its
    /// wave number solved once, for k and for ω_e = ω₀ − k U cos β).
    pub fn encounter(&self, condition: &Condition, omega_wave: f64) -> (Encounter, bool) {
        let floor = min_encounter_frequency(&self.water, self.length_pp);
        let k = self.water.wave_number(omega_wave);
        // As Water::encounter_frequency, with this k.
        let raw = omega_wave - k * condition.speed * condition.heading.cos();
        let we = floored_encounter(raw, floor);
        (
            Encounter {
                omega_wave,
                omega_encounter: we,
                wavenumber: k,
                heading: condition.heading,
                speed: condition.speed,
                x_mid: self.midship(),
                depth: self.water.depth.metres(),
            },
            raw.abs() < floor,
        )
    }

    /// Sectional quantities at wave frequency ω₀ in `condition`.
    pub fn sectional_loads(&self, condition: &Condition, omega_wave: f64) -> SectionalLoads {
        let (e, floored) = self.encounter(condition, omega_wave);
        let (added_mass, damping) = self.table.sampled(&self.sampler, e.omega_encounter.abs());
        let (froude_krylov, diffraction) = self.wave_forces(&e);
        SectionalLoads {
            froude_krylov,
            diffraction,
            added_mass,
            damping,
            encounter: e,
            encounter_floored: floored,
        }
    }

    /// The sectional Froude–Krylov and diffraction forces of the wave `e`
    /// at the quadrature points, N/m per unit wave amplitude.
    fn wave_forces(&self, e: &Encounter) -> (Vec<Complex64>, Vec<Complex64>) {
        let f = self.station_froude_krylov(e.wavenumber, e.heading);
        // One incident phase per quadrature point for both wave forces.
        let phase = e.phase(&self.quadrature.x);
        (
            froude_krylov_sectional(&self.sampler, &f, &phase, &self.water),
            sectional_diffraction_with_phase(&self.sampler, self.sections, e, &phase, &self.water),
        )
    }

    /// F(x_s) of every station for wavenumber `k` and heading `beta`,
    /// each distinct contour integrated once (stations sharing a contour,
    /// e.g. a parallel middle body, share F).
    fn station_froude_krylov(&self, k: f64, beta: f64) -> Vec<f64> {
        self.sections.per_shape(|s| {
            station_integral(self.shapes[s].as_ref(), k, beta, self.water.depth.metres())
        })
    }

    /// Generalized coefficients from the sectional quantities.
    pub fn generalized(&self, loads: &SectionalLoads) -> FrequencyCoefficients {
        self.generalized_from_forces(
            &loads.encounter,
            loads.encounter_floored,
            &loads.froude_krylov,
            &loads.diffraction,
        )
    }

    /// Generalized coefficients of the wave `e` from its sectional
    /// Froude–Krylov and diffraction forces (A and B from the station data
    /// directly, see [`StripModel::radiation`]).
    fn generalized_from_forces(
        &self,
        e: &Encounter,
        floored: bool,
        froude_krylov: &[Complex64],
        diffraction: &[Complex64],
    ) -> FrequencyCoefficients {
        let q = &self.quadrature;
        FrequencyCoefficients {
            omega_wave: e.omega_wave,
            omega_encounter: e.omega_encounter,
            encounter_floored: floored,
            radiation: self.radiation(e.omega_encounter, e.speed),
            froude_krylov: q.generalized_force(froude_krylov, None),
            diffraction: q.generalized_force(diffraction, Some(&speed_moment(diffraction, e))),
        }
    }

    /// A and B at encounter frequency ω_e and speed U (3-D correction
    /// applied), without the excitation: from the station values of a and
    /// b through the Hermite basis ([`RadiationBasis`]).
    pub fn radiation(&self, omega_encounter: f64, speed: f64) -> GeneralizedRadiation {
        let (a, b) = self.table.station_values(omega_encounter.abs());
        self.radiation_of_stations(&a, &b, omega_encounter, speed)
    }

    /// A and B at encounter frequency ω_e and speed U (3-D correction
    /// applied) from given station values a(x_s), b(x_s) — e.g. a(∞) and
    /// b = 0 for the infinite-frequency limits of the time domain
    /// (docs/theory.md §10.1), or values extended beyond the solved range.
    pub fn radiation_of_stations(
        &self,
        added_mass: &[f64],
        damping: &[f64],
        omega_encounter: f64,
        speed: f64,
    ) -> GeneralizedRadiation {
        let mut r = self.uncorrected(added_mass, damping, omega_encounter, speed);
        match self.three_d_form {
            three_d::Form::AddedMass => {
                three_d::apply(&mut r.added_mass, &self.kinds, &self.added_mass_factors)
            }
            three_d::Form::InfiniteFrequency => {
                let infinite = self.station_added_mass_infinite();
                let zero = vec![0.0; infinite.len()];
                let limit = self.uncorrected(&infinite, &zero, omega_encounter, speed);
                three_d::apply_to_limit(
                    &mut r.added_mass,
                    &limit.added_mass,
                    &self.kinds,
                    &self.added_mass_factors,
                );
            }
        }
        r
    }

    /// a(x_s, ω) and b(x_s, ω) at every hull station at frequency `omega`
    /// (PCHIP in frequency; the end values outside the solved range).
    pub fn station_values(&self, omega: f64) -> (Vec<f64>, Vec<f64>) {
        self.table.station_values(omega)
    }

    /// a(x_s, ∞) at every hull station, kg/m.
    pub fn station_added_mass_infinite(&self) -> Vec<f64> {
        self.sections
            .stations
            .iter()
            .map(|s| s.added_mass_infinite)
            .collect()
    }

    /// The frequencies at which the sections were solved, rad/s, increasing.
    pub fn section_frequencies(&self) -> &[f64] {
        &self.sections.omega
    }

    /// Coefficients at wave frequency ω₀ in `condition` (without the
    /// sectional a and b at the quadrature points, which only the
    /// force summation of the response stage needs).
    pub fn frequency(&self, condition: &Condition, omega_wave: f64) -> FrequencyCoefficients {
        let (e, floored) = self.encounter(condition, omega_wave);
        let (froude_krylov, diffraction) = self.wave_forces(&e);
        self.generalized_from_forces(&e, floored, &froude_krylov, &diffraction)
    }

    /// All coefficients of `condition` at the wave frequencies `omega_wave`.
    pub fn condition(&self, condition: Condition, omega_wave: &[f64]) -> ConditionCoefficients {
        ConditionCoefficients {
            condition,
            restoring: self.restoring.clone(),
            frequencies: omega_wave
                .iter()
                .map(|&w| self.frequency(&condition, w))
                .collect(),
        }
    }
}

impl ConditionCoefficients {
    /// Assembles all coefficients for `condition` at the wave frequencies
    /// `omega_wave`, from sections solved on an encounter grid covering
    /// them (plain strip theory, no 3-D correction; see [`StripModel`] for
    /// the general case).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        modes: &DryModes,
        hull: &Hull,
        sections: &HullSections,
        condition: Condition,
        omega_wave: &[f64],
        length_pp: f64,
        water: Water,
    ) -> ConditionCoefficients {
        StripModel::new(modes, hull, sections, &[], None, length_pp, water)
            .condition(condition, omega_wave)
    }
}
