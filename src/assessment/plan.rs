//! The plan of a run, before anything is solved: the conditions, every
//! wave direction they need, the wave band, the encounter frequencies of
//! the section solves, and (once the wet modes are known) the
//! wave-frequency grid of every direction with the warnings about it
//! (docs/theory.md §4.11, §8.8).

use super::grid::{self, Resonance};
use super::{GridSource, MAX_SECTION_FREQUENCY_PARAMETER};
use crate::beam::DryModes;
use crate::response::wet::WetMode;
use crate::seas::spectrum::spreading;
use crate::ship::{Condition, Ship};
use crate::strip::coefficients::{encounter_frequency, min_encounter_frequency};

/// `count` encounter frequencies from `lo` to `hi`, ω_i = lo + (hi − lo)
/// (i/(count−1))². On the 1000-footer the midship RMS bending moments
/// differ from a 120-point uniform grid by 8e-5 with 32 points (the default)
/// and the wet 2-node frequency by 1.5e-6; a uniform grid needs ≈ 40 points
/// for the same accuracy and twice the high-frequency solves.
pub fn section_grid(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    (0..count)
        .map(|i| {
            let t = i as f64 / (count - 1) as f64;
            lo + (hi - lo) * t * t
        })
        .collect()
}

/// The conditions of a run and the wave directions they need.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The conditions reported (the file's, or 0 kn in head seas).
    pub conditions: Vec<Condition>,
    /// The number of each condition in the run's reports and messages
    /// (0, 1, … unless the run has several depths, [`super::depths`]).
    pub numbers: Vec<usize>,
    /// Every (speed, heading) solved: the conditions and the spreading
    /// directions of the sea states around them.
    pub directions: Vec<Condition>,
    /// The wave band [ω_lo, ω_hi], rad/s: the file's grid, or the default
    /// rule's spectra and wave lengths ([`grid::wave_band`]).
    pub band: (f64, f64),
}

/// The encounter frequencies of the section solves.
#[derive(Debug, Clone, PartialEq)]
pub struct SectionFrequencies {
    /// The grid, rad/s.
    pub omega: Vec<f64>,
    /// Its top, rad/s.
    pub top: f64,
    /// Whether the top was capped at [`MAX_SECTION_FREQUENCY_PARAMETER`].
    pub capped: bool,
}

/// The wave-frequency grid of every direction.
#[derive(Debug, Clone, PartialEq)]
pub struct WaveGrids {
    /// Per direction of the plan, ω₀ increasing, before refinement.
    pub omega: Vec<Vec<f64>>,
    /// The file's or the default rule.
    pub source: GridSource,
    /// Resonances not reached and sea states not covered.
    pub warnings: Vec<String>,
}

impl Plan {
    /// The plan of `ship` as its file says.
    pub fn of(ship: &Ship) -> Plan {
        let mut conditions = ship.conditions.clone();
        if let Some(route) = &ship.route {
            for c in route.conditions() {
                if find(&conditions, &c).is_none() {
                    conditions.push(c);
                }
            }
        }
        if conditions.is_empty() {
            conditions.push(Condition::from_knots_and_degrees(0.0, 180.0));
        }
        Self::for_conditions(ship, conditions)
    }

    /// The plan of `ship` for the conditions `conditions` (with the
    /// spreading directions of its sea states).
    pub fn for_conditions(ship: &Ship, conditions: Vec<Condition>) -> Plan {
        let spectral = match &ship.analysis.frequencies {
            Some(_) => None,
            None => grid::spectral_band(&ship.spectra()),
        };
        Self::in_spectral_band(ship, conditions, spectral)
    }

    /// [`Plan::for_conditions`] with the spectra's band `spectral` already
    /// known ([`grid::spectral_band`]; unused with the file's own grid).
    pub fn in_spectral_band(
        ship: &Ship,
        conditions: Vec<Condition>,
        spectral: Option<(f64, f64)>,
    ) -> Plan {
        let directions = directions_of(ship, &conditions);
        let band = match &ship.analysis.frequencies {
            Some(g) => (g.values()[0], g.values()[g.values().len() - 1]),
            None => grid::wave_band_with(spectral, ship.length_pp, &ship.water),
        };
        Plan {
            numbers: (0..conditions.len()).collect(),
            conditions,
            directions,
            band,
        }
    }

    /// The plan of one condition in long-crested waves (no spreading
    /// directions): what `springing coefficients` solves.
    pub fn single(ship: &Ship, condition: Condition) -> Plan {
        let mut plan = Self::for_conditions(ship, vec![condition]);
        plan.directions = vec![condition];
        plan
    }

    /// Index of the direction of `c` among the plan's directions.
    pub fn direction_of(&self, c: &Condition) -> usize {
        find(&self.directions, c).unwrap_or(0)
    }

    /// The encounter frequencies on which the sections are solved: spanning
    /// every |ω_e| of every direction over the wave band and every requested
    /// resonance window (bounded by the dry frequency), capped at
    /// [`MAX_SECTION_FREQUENCY_PARAMETER`].
    pub fn section_frequencies(&self, ship: &Ship, modes: &DryModes) -> SectionFrequencies {
        let floor = min_encounter_frequency(&ship.water, ship.length_pp);
        let beam_max = ship.hull.as_ref().map_or(0.0, |h| {
            h.stations.iter().map(|s| s.beam()).fold(0.0_f64, f64::max)
        });
        let cap = ship
            .water
            .wave_frequency(2.0 * MAX_SECTION_FREQUENCY_PARAMETER / beam_max.max(1e-9));
        let resonant = resonant_mode_count(ship, modes);
        let mut hi: f64 = modes
            .flexible()
            .take(resonant.max(1))
            .map(|m| (1.0 + grid::RESONANCE_MARGIN) * m.omega)
            .fold(0.0, f64::max);
        let mut lo = f64::INFINITY;
        let probe = grid::geometric_grid(self.band.0, self.band.1, grid::RELATIVE_SPACING);
        for d in &self.directions {
            for &w in &probe {
                let we = encounter_frequency(w, d.speed, d.heading, &ship.water, floor).abs();
                lo = lo.min(we);
                hi = hi.max(we);
            }
        }
        let capped = hi > cap;
        let hi = hi.min(cap).max(lo * 1.5 + floor);
        SectionFrequencies {
            omega: section_grid(lo, hi, ship.analysis.section_frequencies),
            top: hi,
            capped,
        }
    }

    /// The wave-frequency grid of every direction and the warnings about it.
    pub fn wave_grids(&self, ship: &Ship, resonances: &[Resonance]) -> WaveGrids {
        let (conditions, directions, band) = (&self.conditions, &self.directions, self.band);
        let mut warnings = Vec::new();
        if let Some(g) = &ship.analysis.frequencies {
            let values = g.values();
            let span = (values[0], values[values.len() - 1]);
            let text = format!(
                "the wave-frequency grid {:.3}…{:.3} rad/s of [analysis.frequencies]",
                span.0, span.1
            );
            for (&i, c) in self.numbers.iter().zip(conditions) {
                for gap in grid::resonance_gaps(span, c, resonances, ship.length_pp, &ship.water) {
                    let at: Vec<String> = gap.meets_at.iter().map(|w| format!("{w:.3}")).collect();
                    let meets = if at.is_empty() {
                        "is not met by any wave frequency".to_string()
                    } else {
                        format!("is met at ω₀ = {} rad/s", at.join(" and "))
                    };
                    warnings.push(format!(
                        "condition {i} ({}): the wet {} resonance (ω_e = {:.3} rad/s) {meets}, which {text} does not cover with ±{:.0} % margin; a grid from {:.3} to {:.3} rad/s would resolve it (or leave out [analysis.frequencies] for the default grid)",
                        label(c),
                        gap.mode,
                        gap.omega,
                        100.0 * grid::RESONANCE_CHECK_MARGIN,
                        gap.needed.0,
                        gap.needed.1
                    ));
                }
            }
            for gap in grid::coverage_gaps(&ship.spectra(), span) {
                warnings.push(format!(
                    "sea state \"{}\": {text} leaves {:.2} % of its wave variance outside (more than {} %); a grid from {:.3} to {:.3} rad/s would hold all but {} % of it",
                    gap.sea_state,
                    100.0 * gap.outside,
                    100.0 * grid::COVERAGE_WARNING,
                    gap.needed.0.min(span.0),
                    gap.needed.1.max(span.1),
                    100.0 * grid::DEFAULT_TAIL_FRACTION
                ));
            }
            return WaveGrids {
                omega: vec![values.to_vec(); directions.len()],
                source: GridSource::File,
                warnings,
            };
        }
        let mut grids = Vec::with_capacity(directions.len());
        for d in directions {
            let (values, uncovered) =
                grid::default_wave_grid(band, d, resonances, ship.length_pp, &ship.water);
            if let Some(j) = find(conditions, d).filter(|&j| j < self.numbers.len()) {
                let i = self.numbers[j];
                for (mode, at) in uncovered {
                    let at: Vec<String> = at.iter().map(|w| format!("{w:.2}")).collect();
                    warnings.push(format!(
                        "condition {i} ({}): the wet {mode} resonance is also met at ω₀ = {} rad/s, by waves shorter than L_pp/{:.0}; the grid does not reach them",
                        label(&conditions[j]),
                        at.join(", "),
                        1.0 / grid::SHORTEST_RESONANT_WAVE
                    ));
                }
            }
            grids.push(values);
        }
        WaveGrids {
            omega: grids,
            source: GridSource::DefaultRule,
            warnings,
        }
    }
}

/// The requested wet resonances (`analysis.resonant_modes` flexible modes
/// from the 2-node up) of `wet`.
pub fn resonances(ship: &Ship, modes: &DryModes, wet: &[WetMode]) -> Vec<Resonance> {
    wet.iter()
        .filter(|w| {
            w.kind
                .flexible_rank()
                .is_some_and(|f| f < resonant_mode_count(ship, modes))
        })
        .map(|w| Resonance {
            name: modes.modes[w.index].name(),
            omega: w.omega,
        })
        .collect()
}

/// Every wave direction `conditions` need in `ship`'s sea states: each
/// condition's, and the spreading directions around it.
pub fn directions_of(ship: &Ship, conditions: &[Condition]) -> Vec<Condition> {
    let mut spreads: Vec<f64> = vec![0.0];
    for s in &ship.spectra() {
        if !spreads.contains(&s.spreading_exponent) {
            spreads.push(s.spreading_exponent);
        }
    }
    let mut directions: Vec<Condition> = Vec::new();
    for c in conditions {
        for &s in &spreads {
            for (theta, _) in spreading(s) {
                let d = Condition::from_knots_and_degrees(
                    c.speed_knots,
                    c.heading_deg + theta.to_degrees(),
                );
                if find(&directions, &d).is_none() {
                    directions.push(d);
                }
            }
        }
    }
    directions
}

/// True if `a` and `b` are the same wave direction: the same speed and the
/// same heading mod 2π (their depths are not compared: a plan is solved at
/// one depth).
pub fn same_direction(a: &Condition, b: &Condition) -> bool {
    a.speed == b.speed && (a.heading - b.heading).rem_euclid(std::f64::consts::TAU) < 1e-12
}

/// Index of the direction `c` in `list` ([`same_direction`]).
fn find(list: &[Condition], c: &Condition) -> Option<usize> {
    list.iter().position(|d| same_direction(d, c))
}

/// Number of flexible modes whose resonances the grid must cover.
pub fn resonant_mode_count(ship: &Ship, modes: &DryModes) -> usize {
    ship.analysis.resonant_modes.min(modes.flexible().count())
}

/// "0 kn, 180°" for messages, with ", h = 19 m" in finite depth.
fn label(c: &Condition) -> String {
    match c.water_depth {
        Some(h) => format!("{} kn, {}°, h = {h} m", c.speed_knots, c.heading_deg),
        None => format!("{} kn, {}°", c.speed_knots, c.heading_deg),
    }
}
