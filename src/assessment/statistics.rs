//! Sea-state statistics of every condition: response pseudo-spectra over
//! the wave frequency, their moments in the encounter frequency, extremes,
//! the springing share, and fatigue at every location (docs/theory.md §9).

use super::grid;
use super::plan::Plan;
use super::SPRINGING_BAND_START;
use crate::beam::DryModes;
use crate::response::lateral::LateralFrequencyResponse;
use crate::response::model::{ConditionResponse, ResponseModel};
use crate::seas::fatigue::{dirlik_damage_rate, narrow_band_damage_rate};
use crate::seas::spectrum::{spreading, WaveSpectrum};
use crate::seas::statistics::{DirectionalSpectrum, ResponseSpectrum, Statistics};
use crate::ship::{Condition, Fatigue, SeaState, Ship};
use num_complex::Complex64;

/// Fatigue at one location in one sea state.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LocationFatigue {
    /// Location name.
    pub name: String,
    /// x, m from the AP (the cut used).
    pub x: f64,
    /// RMS stress, MPa.
    pub stress_rms: f64,
    /// Narrow-band damage per hour.
    pub narrow_band: f64,
    /// Dirlik damage per hour.
    pub dirlik: f64,
    /// Dirlik damage per hour without the springing band.
    pub dirlik_without_springing: f64,
    /// Narrow-band damage per hour without the springing band.
    #[serde(skip)]
    pub narrow_band_without_springing: f64,
    /// 1 − (damage without springing band)/(damage) by Dirlik.
    pub springing_share: f64,
}

/// One sea state in one condition.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SeaStateResult {
    /// Sea-state name.
    pub name: String,
    /// Midship bending moment statistics (force summation), N m.
    pub bending_moment_midship: Statistics,
    /// Fraction of the midship bending-moment variance in the springing band.
    pub springing_variance_fraction: f64,
    /// RMS bending moment at every cut, N m.
    pub bending_moment_rms_along_hull: Vec<f64>,
    /// The midship bending-moment response (pseudo-)spectrum over ω₀, one
    /// component per wave direction (weights included), (N m)² s/rad.
    pub bending_moment_midship_spectrum: ResponseSpectrum,
    /// Heave (ξ₀) statistics, m.
    pub heave: Statistics,
    /// Vertical acceleration at the bow, m/s².
    pub bow_acceleration: Statistics,
    /// Fraction of the wave variance m₀ inside the wave-frequency grid
    /// (the smallest over the sea state's wave directions).
    pub wave_coverage: f64,
    /// Fatigue at every location of `[fatigue]`.
    pub fatigue: Vec<LocationFatigue>,
}

/// Damage rates per hour at one location, with and without the springing
/// band (the response limited to |ω_e| below it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DamageRates {
    /// Narrow-band damage per hour.
    pub narrow_band: f64,
    /// Dirlik damage per hour.
    pub dirlik: f64,
    /// Narrow-band damage per hour, wave-frequency band only.
    pub narrow_band_wave_frequency: f64,
    /// Dirlik damage per hour, wave-frequency band only.
    pub dirlik_wave_frequency: f64,
}

/// What a route needs of one sea state in one condition.
#[derive(Debug, Clone, PartialEq)]
pub struct ShortTerm {
    /// Spectral moments m₀, m₁, m₂, m₄ (in |ω_e|) of the midship bending
    /// moment, (N m)² (rad/s)ⁿ.
    pub bending_moment: [f64; 4],
    /// The same without the springing band.
    pub bending_moment_wave_frequency: [f64; 4],
    /// Damage rates at every fatigue location.
    pub fatigue: Vec<DamageRates>,
}

/// Heave, bow acceleration, the bending moment at every cut of one
/// direction's response and the stress moment at every fatigue location,
/// per frequency.
struct Transfer {
    heave: Vec<Complex64>,
    bow_acceleration: Vec<Complex64>,
    bending_moment: Vec<Vec<Complex64>>,
    /// Per fatigue location, Z σ/K: the vertical bending moment plus, with
    /// the lateral problem, Z [sgn(y) M_z/Z_h + B_w ω/I_w]
    /// (docs/theory.md §11.8), N m.
    stress_moment: Vec<Vec<Complex64>>,
}

/// The lateral responses a run adds to the stresses: per direction, per
/// wave frequency (None where the lateral system was singular), and the
/// lateral model's cut of every fatigue location.
pub struct LateralStress<'a> {
    /// Per direction (as the vertical responses), per wave frequency.
    pub responses: &'a [Vec<Option<LateralFrequencyResponse>>],
    /// The lateral cut of every `[fatigue]` location.
    pub cuts: Vec<usize>,
}

impl Transfer {
    fn new(
        response: &ConditionResponse,
        modes: &DryModes,
        cuts: usize,
        fatigue: Option<(&Fatigue, &[usize])>,
        lateral: Option<(&[Option<LateralFrequencyResponse>], &[usize])>,
    ) -> Transfer {
        let bow = modes.x()[modes.x().len() - 1];
        let bending_moment: Vec<Vec<Complex64>> = (0..cuts)
            .map(|c| response.bending_moment(c, true))
            .collect();
        let stress_moment = fatigue.map_or_else(Vec::new, |(f, fatigue_cuts)| {
            f.locations
                .iter()
                .zip(fatigue_cuts)
                .enumerate()
                .map(|(i, (loc, &cut))| {
                    let vertical = bending_moment[cut].clone();
                    match (loc.lateral, lateral) {
                        (Some(point), Some((responses, lateral_cuts))) => {
                            let c = lateral_cuts[i];
                            // A point on the centreplane (y = 0) has no
                            // horizontal bending stress.
                            let side = if point.y == 0.0 {
                                0.0
                            } else {
                                point.y.signum()
                            };
                            let horizontal = point
                                .horizontal_section_modulus
                                .map_or(0.0, |z_h| side * loc.section_modulus / z_h);
                            let warping = loc.section_modulus * point.warping_factor;
                            vertical
                                .iter()
                                .zip(responses)
                                .map(|(m, l)| {
                                    l.as_ref().map_or(*m, |l| {
                                        m + horizontal * l.horizontal_moment[c]
                                            + warping * l.bimoment[c]
                                    })
                                })
                                .collect()
                        }
                        _ => vertical,
                    }
                })
                .collect()
        });
        Transfer {
            heave: response.coordinate(modes.heave()),
            bow_acceleration: response.acceleration_at(modes, bow),
            bending_moment,
            stress_moment,
        }
    }
}

/// One wave direction of a sea state, ready for its response spectra:
/// ω₀, |ω_e|, the direction's weight times S_ζ(ω₀) (evaluated once for
/// every response of the sea state).
struct WaveDirection {
    omega_wave: Vec<f64>,
    encounter: Vec<f64>,
    weighted_density: Vec<f64>,
}

impl WaveDirection {
    fn new(response: &ConditionResponse, weight: f64, wave: &WaveSpectrum) -> WaveDirection {
        WaveDirection {
            omega_wave: response.omega_wave(),
            encounter: response.omega_encounter().iter().map(|w| w.abs()).collect(),
            weighted_density: response
                .frequencies
                .iter()
                .map(|f| weight * wave.density(f.omega_wave))
                .collect(),
        }
    }

    /// The directional response spectrum of the transfer function `h`.
    fn response(&self, h: &[Complex64]) -> DirectionalSpectrum {
        DirectionalSpectrum {
            omega_wave: self.omega_wave.clone(),
            encounter: self.encounter.clone(),
            density: self
                .weighted_density
                .iter()
                .zip(h)
                .map(|(s, h)| s * h.norm_sqr())
                .collect(),
        }
    }
}

/// Everything the sea-state statistics of a condition need.
pub struct SeaStatistics<'a> {
    ship: &'a Ship,
    responses: &'a [ConditionResponse],
    plan: &'a Plan,
    transfers: Vec<Transfer>,
    midship_cut: usize,
    fatigue_cuts: Vec<usize>,
    cut_x: Vec<f64>,
    /// The springing band in |ω_e|.
    band: (f64, f64),
}

impl<'a> SeaStatistics<'a> {
    /// The statistics of `responses` (one per direction of `plan`) of
    /// `model`'s ship.
    pub fn new(
        ship: &'a Ship,
        modes: &DryModes,
        model: &ResponseModel,
        plan: &'a Plan,
        responses: &'a [ConditionResponse],
        lateral: Option<&LateralStress>,
    ) -> SeaStatistics<'a> {
        let wet2 = model
            .wet
            .iter()
            .find(|w| w.kind.is_two_node())
            .map(|w| w.omega);
        let fatigue_cuts: Vec<usize> = ship
            .fatigue
            .as_ref()
            .map(|f| f.locations.iter().map(|l| model.cut_near(l.x)).collect())
            .unwrap_or_default();
        SeaStatistics {
            ship,
            responses,
            plan,
            transfers: responses
                .iter()
                .enumerate()
                .map(|(d, r)| {
                    Transfer::new(
                        r,
                        modes,
                        model.summation.cuts.len(),
                        ship.fatigue.as_ref().map(|f| (f, fatigue_cuts.as_slice())),
                        lateral.map(|l| (l.responses[d].as_slice(), l.cuts.as_slice())),
                    )
                })
                .collect(),
            midship_cut: model.cut_near(0.5 * ship.length_pp),
            fatigue_cuts,
            cut_x: model.summation.cuts.clone(),
            band: (
                SPRINGING_BAND_START * wet2.unwrap_or(f64::INFINITY),
                f64::INFINITY,
            ),
        }
    }

    /// Every sea state of the file in condition `c`.
    pub fn condition(&self, c: &Condition) -> Vec<SeaStateResult> {
        self.ship
            .sea_states
            .iter()
            .map(|sea| self.sea_state(c, sea))
            .collect()
    }

    /// (index into the responses, the direction's spectrum) of every wave
    /// direction of `sea` around condition `c`.
    fn wave_directions(&self, c: &Condition, sea: &SeaState) -> Vec<(usize, WaveDirection)> {
        let wave = WaveSpectrum::new(sea);
        spreading(sea.spreading_exponent)
            .into_iter()
            .map(|(theta, w)| {
                let d = Condition::from_knots_and_degrees(
                    c.speed_knots,
                    c.heading_deg + theta.to_degrees(),
                );
                let d = self.plan.direction_of(&d);
                (d, WaveDirection::new(&self.responses[d], w, &wave))
            })
            .collect()
    }

    /// The response spectrum of the transfer function `pick` over `waves`.
    fn spectrum(
        &self,
        waves: &[(usize, WaveDirection)],
        pick: &dyn Fn(&Transfer) -> &[Complex64],
    ) -> ResponseSpectrum {
        ResponseSpectrum {
            directions: waves
                .iter()
                .map(|(d, w)| w.response(pick(&self.transfers[*d])))
                .collect(),
        }
    }

    /// The short-term statistics a route needs of `sea` in condition `c`:
    /// midship bending-moment moments with and without the springing band
    /// and the damage rates at every fatigue location (docs/theory.md §9.11).
    pub fn short_term(&self, c: &Condition, sea: &SeaState) -> ShortTerm {
        let waves = self.wave_directions(c, sea);
        let moment =
            |cut: usize| self.spectrum(&waves, &move |t: &Transfer| &t.bending_moment[cut]);
        let vbm = moment(self.midship_cut);
        ShortTerm {
            bending_moment: vbm.moments(),
            bending_moment_wave_frequency: vbm.filtered(self.band, false).moments(),
            fatigue: self
                .fatigue(&|l: usize| {
                    self.spectrum(&waves, &move |t: &Transfer| &t.stress_moment[l])
                })
                .into_iter()
                .map(|f| DamageRates {
                    narrow_band: f.narrow_band,
                    dirlik: f.dirlik,
                    narrow_band_wave_frequency: f.narrow_band_without_springing,
                    dirlik_wave_frequency: f.dirlik_without_springing,
                })
                .collect(),
        }
    }

    fn sea_state(&self, c: &Condition, sea: &SeaState) -> SeaStateResult {
        let waves = self.wave_directions(c, sea);
        let dirs: Vec<usize> = waves.iter().map(|(d, _)| *d).collect();
        let part = |pick: &dyn Fn(&Transfer) -> &[Complex64]| self.spectrum(&waves, pick);
        let moment = |cut: usize| part(&move |t: &Transfer| &t.bending_moment[cut]);
        let vbm = moment(self.midship_cut);
        let rms_along: Vec<f64> = (0..self.cut_x.len())
            .map(|cut| moment(cut).moment(0).max(0.0).sqrt())
            .collect();
        let m0 = vbm.moment(0);
        let springing = if m0 > 0.0 {
            vbm.filtered(self.band, true).moment(0) / m0
        } else {
            0.0
        };
        let coverage = dirs
            .iter()
            .map(|d| {
                let w = self.responses[*d].omega_wave();
                1.0 - grid::variance_outside(sea, (w[0], w[w.len() - 1]))
            })
            .fold(1.0, f64::min);
        SeaStateResult {
            name: sea.name.clone(),
            bending_moment_midship: vbm.statistics(sea.duration),
            springing_variance_fraction: springing,
            bending_moment_rms_along_hull: rms_along,
            bending_moment_midship_spectrum: vbm.clone(),
            heave: part(&|t: &Transfer| &t.heave).statistics(sea.duration),
            bow_acceleration: part(&|t: &Transfer| &t.bow_acceleration).statistics(sea.duration),
            wave_coverage: coverage,
            fatigue: self.fatigue(&|l: usize| part(&move |t: &Transfer| &t.stress_moment[l])),
        }
    }

    /// Fatigue at every location of `[fatigue]` from the spectra of its
    /// stress moment Z σ/K, `moment(location)`.
    fn fatigue(&self, moment: &dyn Fn(usize) -> ResponseSpectrum) -> Vec<LocationFatigue> {
        let Some(f) = &self.ship.fatigue else {
            return Vec::new();
        };
        f.locations
            .iter()
            .zip(&self.fatigue_cuts)
            .enumerate()
            .map(|(l, (loc, &cut))| {
                let s = moment(l).scaled(f.stress_concentration / loc.section_modulus / 1e6);
                let m = s.moments();
                let dirlik = dirlik_damage_rate(&f.sn_curve, m) * 3600.0;
                let wave_only = s.filtered(self.band, false).moments();
                let without = dirlik_damage_rate(&f.sn_curve, wave_only) * 3600.0;
                LocationFatigue {
                    name: loc.name.clone(),
                    x: self.cut_x[cut],
                    stress_rms: m[0].sqrt(),
                    narrow_band: narrow_band_damage_rate(&f.sn_curve, m[0], m[2]) * 3600.0,
                    dirlik,
                    dirlik_without_springing: without,
                    narrow_band_without_springing: narrow_band_damage_rate(
                        &f.sn_curve,
                        wave_only[0],
                        wave_only[2],
                    ) * 3600.0,
                    springing_share: if dirlik > 0.0 {
                        (1.0 - without / dirlik).max(0.0)
                    } else {
                        0.0
                    },
                }
            })
            .collect()
    }
}
