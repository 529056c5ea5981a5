//! The route assessment (docs/theory.md §9.11): every H_s–T_p cell of
//! every area in every operating condition that applies to it, from the
//! transfer functions already solved for each (speed, heading); annual
//! fatigue damage and life at every location with and without the
//! springing band, and the long-term extreme midship bending moment.
//!
//! Weights: a short-term component (area a, cell c, operating entry o) has
//! w = f_a p_c p_o / Σ w (the areas' fractions of the time at sea, the
//! cell's occurrence, the entry's probability in that H_s class). The
//! annual damage is D = T_year Σ w d(a, c, o) with T_year the hours at sea
//! per year and d the damage per hour; the fatigue life is 1/D years. The
//! springing increase factor is D / D_wf, D_wf the damage of the response
//! limited to the wave-frequency band (|ω_e| below the springing band).

use super::statistics::{SeaStatistics, ShortTerm};
use crate::seas::long_term::{LongTermPeaks, ShortTermPeaks};
use crate::ship::{Route, Ship};
use rayon::prelude::*;

/// Number of cells listed as the largest contributors.
pub const TOP_CELLS: usize = 10;

/// Annual fatigue damage at one location.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct AnnualDamage {
    /// Location name.
    pub name: String,
    /// x, m from the AP.
    pub x: f64,
    /// Narrow-band damage per year.
    pub narrow_band: f64,
    /// Dirlik damage per year.
    pub dirlik: f64,
    /// Narrow-band damage per year, wave-frequency band only.
    pub narrow_band_wave_frequency_only: f64,
    /// Dirlik damage per year, wave-frequency band only.
    pub dirlik_wave_frequency_only: f64,
    /// Dirlik damage over the wave-frequency-only damage.
    pub springing_increase_factor: f64,
    /// 1 / Dirlik damage per year, years.
    pub fatigue_life_years: f64,
    /// Fatigue life, wave-frequency band only (Dirlik), years.
    pub fatigue_life_wave_frequency_only_years: f64,
}

/// Long-term extreme midship vertical bending moment (linear: hogging and
/// sagging alike), N m.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LongTermBendingMoment {
    /// Probability of exceedance per cycle.
    pub probability_per_cycle: f64,
    /// Hogging extreme at that probability.
    pub hogging: f64,
    /// Sagging extreme at that probability.
    pub sagging: f64,
    /// Hogging, wave-frequency band only.
    pub hogging_wave_frequency_only: f64,
    /// Sagging, wave-frequency band only.
    pub sagging_wave_frequency_only: f64,
    /// Mean zero-up-crossing rate over the route, Hz.
    pub mean_crossing_rate: f64,
    /// Cycles over the design life.
    pub design_life_cycles: f64,
    /// The most probable largest moment of the design life (Q = 1/N).
    pub design_life_extreme: f64,
    /// The same, wave-frequency band only.
    pub design_life_extreme_wave_frequency_only: f64,
    /// The exceedance curve: (M in N m, Q(M), Q_wf(M)).
    pub curve: Vec<[f64; 3]>,
}

/// One cell's share of the damage.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CellContribution {
    /// Area name.
    pub area: String,
    /// H_s, m.
    pub hs: f64,
    /// T_p, s.
    pub tp: f64,
    /// Share of the time at sea.
    pub time_share: f64,
    /// Share of the annual Dirlik damage at the critical location.
    pub damage_share: f64,
}

/// One operating entry's share.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct OperatingContribution {
    /// Speed, knots.
    pub speed_knots: f64,
    /// Heading, degrees.
    pub heading_deg: f64,
    /// Share of the time at sea.
    pub time_share: f64,
    /// Share of the annual Dirlik damage at the critical location.
    pub damage_share: f64,
}

/// One area's results.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct AreaResult {
    /// Name.
    pub name: String,
    /// Water depth h, m (None: deep water).
    pub water_depth: Option<f64>,
    /// Fraction of the time at sea.
    pub fraction_of_time: f64,
    /// H_s class centres, m.
    pub hs: Vec<f64>,
    /// T_p class centres, s.
    pub tp: Vec<f64>,
    /// Share of the annual Dirlik damage at the critical location.
    pub damage_share: f64,
    /// Per H_s row and T_p column: the share of that damage.
    pub cell_damage_share: Vec<Vec<f64>>,
    /// Annual Dirlik damage at every location from this area.
    pub annual_damage: Vec<f64>,
}

/// The largest springing RMS of the route's short-term components.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LargestSpringing {
    /// RMS midship bending moment in the springing band, N m.
    pub rms: f64,
    /// Where: area, H_s, T_p, speed and heading.
    pub area: String,
    /// H_s, m.
    pub hs: f64,
    /// T_p, s.
    pub tp: f64,
    /// Speed, knots.
    pub speed_knots: f64,
    /// Heading, degrees.
    pub heading_deg: f64,
}

/// The route assessment.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RouteResult {
    /// Per area.
    pub areas: Vec<AreaResult>,
    /// Per fatigue location.
    pub annual_damage: Vec<AnnualDamage>,
    /// Index of the location of shortest life (the damage shares refer to it).
    pub critical_location: usize,
    /// Long-term extreme midship bending moment.
    pub long_term_vbm: LongTermBendingMoment,
    /// The cells of largest damage share.
    pub top_cells: Vec<CellContribution>,
    /// Per operating entry.
    pub operating: Vec<OperatingContribution>,
    /// The largest springing RMS bending moment.
    pub largest_springing: Option<LargestSpringing>,
    /// Number of short-term components evaluated.
    pub components: usize,
    /// Hours at sea per year.
    pub hours_at_sea_per_year: f64,
}

/// One short-term component: (area, cell index within the area, operating
/// entry, weight) and its statistics.
struct Component {
    area: usize,
    cell: usize,
    operating: usize,
    weight: f64,
    short_term: ShortTerm,
}

/// The short-term components of some of a route's areas, each evaluated
/// on the statistics of its area's depth, with weights not yet normalized
/// over the route ([`assess`] does that once all depths are in).
pub struct Components(Vec<Component>);

impl Components {
    /// The components of the areas `areas` (indices into `route.areas`)
    /// on `statistics`, the sea-state statistics solved at those areas'
    /// depth (in parallel).
    pub fn of(route: &Route, areas: &[usize], statistics: &SeaStatistics) -> Components {
        let mut jobs = Vec::new();
        for &a in areas {
            let area = &route.areas[a];
            for (c, (r, _, cell)) in area.cells.iter().enumerate() {
                for (o, p) in route.operating_at(area.hs[*r]) {
                    let weight = area.fraction_of_time * cell.probability * p;
                    if weight > 0.0 {
                        jobs.push((a, c, o, weight));
                    }
                }
            }
        }
        Components(
            jobs.into_par_iter()
                .map(|(a, c, o, weight)| Component {
                    area: a,
                    cell: c,
                    operating: o,
                    weight,
                    short_term: statistics.short_term(
                        &route.operating[o].condition,
                        &route.areas[a].cells[c].2.sea,
                    ),
                })
                .collect(),
        )
    }

    /// The components of several depths together.
    pub fn join(parts: impl IntoIterator<Item = Components>) -> Components {
        Components(parts.into_iter().flat_map(|p| p.0).collect())
    }
}

/// The route assessment of `ship` (which must have a route) from the
/// components of all its areas.
pub fn assess(ship: &Ship, route: &Route, components: Components) -> RouteResult {
    let mut parts = components.0;
    parts.sort_by_key(|p| (p.area, p.cell, p.operating));
    let total: f64 = parts.iter().map(|p| p.weight).sum();
    for p in &mut parts {
        p.weight /= total;
    }
    let hours = route.hours_at_sea_per_year();
    let locations: Vec<(String, f64)> = ship
        .fatigue
        .as_ref()
        .map(|f| f.locations.iter().map(|l| (l.name.clone(), l.x)).collect())
        .unwrap_or_default();
    let annual_damage = annual_damage(&parts, hours, &locations);
    let shares = Shares::new(&annual_damage, hours);
    let areas = area_results(ship, route, &parts, &shares, locations.len());
    let top_cells = top_cells(route, &parts, &shares);
    let operating = operating_contributions(route, &parts, &shares);
    let largest_springing = largest_springing(route, &parts);
    let critical = shares.critical;
    RouteResult {
        areas,
        annual_damage,
        critical_location: critical,
        long_term_vbm: long_term_bending_moment(route, &parts),
        top_cells,
        operating,
        largest_springing,
        components: parts.len(),
        hours_at_sea_per_year: hours,
    }
}

/// Annual damage at every fatigue location (docs/theory.md §9.11).
fn annual_damage(
    parts: &[Component],
    hours: f64,
    locations: &[(String, f64)],
) -> Vec<AnnualDamage> {
    let annual = |pick: &dyn Fn(&ShortTerm, usize) -> f64, l: usize| -> f64 {
        hours
            * parts
                .iter()
                .map(|p| p.weight * pick(&p.short_term, l))
                .sum::<f64>()
    };
    locations
        .iter()
        .enumerate()
        .map(|(l, (name, x))| {
            let dirlik = annual(&|s, l| s.fatigue[l].dirlik, l);
            let wave = annual(&|s, l| s.fatigue[l].dirlik_wave_frequency, l);
            AnnualDamage {
                name: name.clone(),
                x: *x,
                narrow_band: annual(&|s, l| s.fatigue[l].narrow_band, l),
                dirlik,
                narrow_band_wave_frequency_only: annual(
                    &|s, l| s.fatigue[l].narrow_band_wave_frequency,
                    l,
                ),
                dirlik_wave_frequency_only: wave,
                springing_increase_factor: if wave > 0.0 { dirlik / wave } else { f64::NAN },
                fatigue_life_years: 1.0 / dirlik,
                fatigue_life_wave_frequency_only_years: 1.0 / wave,
            }
        })
        .collect()
}

/// Shares of the annual Dirlik damage at the location of shortest life.
struct Shares {
    critical: usize,
    critical_total: f64,
    hours: f64,
}

impl Shares {
    fn new(annual_damage: &[AnnualDamage], hours: f64) -> Shares {
        let critical = (0..annual_damage.len())
            .max_by(|&a, &b| annual_damage[a].dirlik.total_cmp(&annual_damage[b].dirlik))
            .unwrap_or(0);
        Shares {
            critical,
            critical_total: annual_damage.get(critical).map_or(0.0, |d| d.dirlik),
            hours,
        }
    }

    /// The component's annual damage at the critical location.
    fn damage_of(&self, p: &Component) -> f64 {
        p.short_term
            .fatigue
            .get(self.critical)
            .map_or(0.0, |f| p.weight * f.dirlik * self.hours)
    }

    /// `d` as a share of the critical location's annual damage.
    fn share(&self, d: f64) -> f64 {
        if self.critical_total > 0.0 {
            d / self.critical_total
        } else {
            0.0
        }
    }
}

/// Per area: its share of the damage, per cell and in all, and its
/// annual damage at every location.
fn area_results(
    ship: &Ship,
    route: &Route,
    parts: &[Component],
    shares: &Shares,
    locations: usize,
) -> Vec<AreaResult> {
    let (damage_of, share) = (
        |p: &Component| shares.damage_of(p),
        |d: f64| shares.share(d),
    );
    let hours = shares.hours;
    route
        .areas
        .iter()
        .enumerate()
        .map(|(a, area)| {
            let mut cells = vec![vec![0.0; area.tp.len()]; area.hs.len()];
            let mut per_location = vec![0.0; locations];
            for p in parts.iter().filter(|p| p.area == a) {
                let (r, c, _) = &area.cells[p.cell];
                cells[*r][*c] += share(damage_of(p));
                for (l, d) in per_location.iter_mut().enumerate() {
                    *d += hours * p.weight * p.short_term.fatigue[l].dirlik;
                }
            }
            AreaResult {
                name: area.name.clone(),
                water_depth: ship.depth_of_area(area),
                fraction_of_time: area.fraction_of_time,
                hs: area.hs.clone(),
                tp: area.tp.clone(),
                damage_share: cells.iter().flatten().sum(),
                cell_damage_share: cells,
                annual_damage: per_location,
            }
        })
        .collect()
}

/// The cells of largest damage share.
fn top_cells(route: &Route, parts: &[Component], shares: &Shares) -> Vec<CellContribution> {
    let (damage_of, share) = (
        |p: &Component| shares.damage_of(p),
        |d: f64| shares.share(d),
    );
    let mut top_cells: Vec<CellContribution> = Vec::new();
    for (a, area) in route.areas.iter().enumerate() {
        for (c, (r, k, _)) in area.cells.iter().enumerate() {
            let of_cell: Vec<&Component> = parts
                .iter()
                .filter(|p| p.area == a && p.cell == c)
                .collect();
            top_cells.push(CellContribution {
                area: area.name.clone(),
                hs: area.hs[*r],
                tp: area.tp[*k],
                time_share: of_cell.iter().map(|p| p.weight).sum(),
                damage_share: share(of_cell.iter().map(|p| damage_of(p)).sum()),
            });
        }
    }
    top_cells.sort_by(|x, y| y.damage_share.total_cmp(&x.damage_share));
    top_cells.truncate(TOP_CELLS);
    top_cells
}

/// Per operating entry: its share of the time and of the damage.
fn operating_contributions(
    route: &Route,
    parts: &[Component],
    shares: &Shares,
) -> Vec<OperatingContribution> {
    let (damage_of, share) = (
        |p: &Component| shares.damage_of(p),
        |d: f64| shares.share(d),
    );
    route
        .operating
        .iter()
        .enumerate()
        .map(|(o, entry)| {
            let of_entry: Vec<&Component> = parts.iter().filter(|p| p.operating == o).collect();
            OperatingContribution {
                speed_knots: entry.condition.speed_knots,
                heading_deg: entry.condition.heading_deg,
                time_share: of_entry.iter().map(|p| p.weight).sum(),
                damage_share: share(of_entry.iter().map(|p| damage_of(p)).sum()),
            }
        })
        .collect()
}

/// The component of largest springing-band RMS midship moment.
fn largest_springing(route: &Route, parts: &[Component]) -> Option<LargestSpringing> {
    parts
        .iter()
        .map(|p| {
            let m = &p.short_term;
            (
                (m.bending_moment[0] - m.bending_moment_wave_frequency[0])
                    .max(0.0)
                    .sqrt(),
                p,
            )
        })
        .max_by(|x, y| x.0.total_cmp(&y.0))
        .map(|(rms, p)| {
            let area = &route.areas[p.area];
            let (r, c, _) = &area.cells[p.cell];
            let cond = route.operating[p.operating].condition;
            LargestSpringing {
                rms,
                area: area.name.clone(),
                hs: area.hs[*r],
                tp: area.tp[*c],
                speed_knots: cond.speed_knots,
                heading_deg: cond.heading_deg,
            }
        })
}

/// The long-term midship bending moment of the components.
fn long_term_bending_moment(route: &Route, parts: &[Component]) -> LongTermBendingMoment {
    let mixture = |wave_only: bool| {
        LongTermPeaks::new(
            parts
                .iter()
                .filter_map(|p| {
                    let m = if wave_only {
                        &p.short_term.bending_moment_wave_frequency
                    } else {
                        &p.short_term.bending_moment
                    };
                    ShortTermPeaks::from_moments(p.weight, m[0], m[2])
                })
                .collect(),
        )
    };
    let (all, wave) = (mixture(false), mixture(true));
    let q = route.probability_per_cycle;
    // The weights sum to 1 over all the time at sea, so Σ w ν is the mean
    // crossing rate ν̄ (components without response count with ν = 0).
    let rate = all.weighted_crossing_rate();
    let seconds = route.design_life_years * route.hours_at_sea_per_year() * 3600.0;
    let cycles = rate * seconds;
    // Each process over the design life with its own number of cycles (the
    // wave-frequency response alone crosses zero less often).
    let life = |m: &LongTermPeaks| {
        let n = m.weighted_crossing_rate() * seconds;
        if n > 1.0 {
            m.level(1.0 / n)
        } else {
            0.0
        }
    };
    let (hog, hog_wave) = (all.level(q), wave.level(q));
    let top = 1.25 * all.level(q.min(1e-9));
    let curve = (0..=80)
        .map(|i| {
            let m = top * i as f64 / 80.0;
            [m, all.exceedance(m), wave.exceedance(m)]
        })
        .collect();
    LongTermBendingMoment {
        probability_per_cycle: q,
        hogging: hog,
        sagging: hog,
        hogging_wave_frequency_only: hog_wave,
        sagging_wave_frequency_only: hog_wave,
        mean_crossing_rate: rate,
        design_life_cycles: cycles,
        design_life_extreme: life(&all),
        design_life_extreme_wave_frequency_only: life(&wave),
        curve,
    }
}
