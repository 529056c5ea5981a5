//! The water depths of one run (docs/theory.md §4.13): a file may assess
//! its ship at several depths — each `[[condition]]` and each route
//! `[[area]]` at its own `water_depth`, the others in the run's water
//! (deep, or `--water-depth`). Sections, strip model, wet modes, responses
//! and sea-state statistics depend on the depth, so the run is split into
//! one [`DepthGroup`] per distinct depth ([`Ship::depths`]), each solved as
//! a run of its own on the same dry modes; the reports join them again.
//!
//! A group holds the ship in its water with only its conditions and its
//! areas, and the plan of those: the file's conditions at that depth and,
//! where one of its areas is on the route, every operating condition of
//! the route (an area is evaluated on transfer functions solved at its own
//! depth, never on another depth's). The run's own depth is always group
//! 0, even when no condition uses it: its wet modes are the run's.
//!
//! The reported conditions are numbered across the groups: the file's
//! `[[condition]]` in the file's order first, then the route's operating
//! conditions of each group, group by group.

use super::grid;
use super::plan::{self, Plan};
use crate::ship::{Condition, Route, Ship};
use crate::water::Depth;

/// One water depth of a run and what is solved at it.
#[derive(Debug, Clone)]
pub struct DepthGroup {
    /// h, m (None: deep water).
    pub water_depth: Option<f64>,
    /// The ship in this water, with only this depth's conditions and
    /// route areas (`route` None without any).
    pub ship: Ship,
    /// The plan of those conditions (and the route's operating conditions
    /// if the group has areas), its `numbers` those of its conditions among
    /// the run's reported ones; with no condition, the plan of 0 kn in head
    /// seas, whose band and resonances the sections still span, with no
    /// number: no response is solved ([`DepthGroup::reports`] is false).
    pub plan: Plan,
    /// Indices of the file's route areas at this depth.
    pub areas: Vec<usize>,
}

impl DepthGroup {
    /// True if the group has conditions to solve and report.
    pub fn reports(&self) -> bool {
        !self.plan.numbers.is_empty()
    }
}

/// `ship` in water of depth `depth` (m; None: deep), its depth already
/// checked against the hull (validation or `Ship::at_depth`).
pub fn ship_in(ship: &Ship, depth: Option<f64>) -> Ship {
    let mut at = ship.clone();
    at.water = at.water.with_depth(Depth::from_metres(depth));
    at
}

/// The depth groups of `ship`, the run's own depth first; every reported
/// condition carries its group's depth in `water_depth`. Every group's plan
/// spans the whole file's spectral band (computed once: the spectra do not
/// depend on the depth), with the wavelength limits in its own water.
pub fn depth_groups(ship: &Ship) -> Vec<DepthGroup> {
    let spectral = match &ship.analysis.frequencies {
        Some(_) => None,
        None => grid::spectral_band(&ship.spectra()),
    };
    let depths = ship.depths();
    let mut groups: Vec<DepthGroup> = split(ship, &depths)
        .into_iter()
        .map(|(at, conditions, reported, areas)| {
            let water_depth = at.water.depth.metres();
            let mut plan = Plan::in_spectral_band(&at, conditions, spectral);
            plan.numbers.truncate(reported);
            DepthGroup {
                water_depth,
                ship: at,
                plan,
                areas,
            }
        })
        .collect();
    number(ship, &depths, &mut groups);
    groups
}

/// Every wave direction the depth groups of `ship` solve (what the
/// resource estimate counts), without planning their frequencies.
pub fn direction_count(ship: &Ship) -> usize {
    split(ship, &ship.depths())
        .iter()
        .filter(|(_, _, reported, _)| *reported > 0)
        .map(|(at, conditions, _, _)| plan::directions_of(at, conditions).len())
        .sum()
}

/// Per depth of `depths`: the ship in that water with its conditions and
/// route areas, the conditions to plan (0 kn in head seas if none), how
/// many of them are reported, and the indices of its route areas.
fn split(ship: &Ship, depths: &[Option<f64>]) -> Vec<(Ship, Vec<Condition>, usize, Vec<usize>)> {
    let route_areas = |d: Option<f64>| -> Vec<usize> {
        ship.route.as_ref().map_or(Vec::new(), |r| {
            (0..r.areas.len())
                .filter(|&a| ship.depth_of_area(&r.areas[a]) == d)
                .collect()
        })
    };
    depths
        .iter()
        .map(|&d| {
            let mut at = ship_in(ship, d);
            at.conditions = ship
                .conditions
                .iter()
                .filter(|c| ship.depth_of(c) == d)
                .map(|c| c.at_depth(d))
                .collect();
            let areas = route_areas(d);
            at.route = ship.route.as_ref().and_then(|r| restricted(r, &areas));
            let mut conditions = at.conditions.clone();
            if let Some(r) = &at.route {
                for c in r.conditions() {
                    if !conditions.iter().any(|k| plan::same_direction(k, &c)) {
                        conditions.push(c.at_depth(d));
                    }
                }
            }
            // A file without conditions or route reports 0 kn in head
            // seas, as with one depth.
            let alone = depths.len() == 1 && conditions.is_empty();
            let reported = if alone { 1 } else { conditions.len() };
            if conditions.is_empty() {
                conditions.push(Condition::from_knots_and_degrees(0.0, 180.0).at_depth(d));
            }
            (at, conditions, reported, areas)
        })
        .collect()
}

/// Numbers the groups' conditions: the file's `[[condition]]` keep their
/// index in the file (group g's j-th own condition is the j-th of that
/// depth in the file), then each group's route conditions follow, group by
/// group.
fn number(ship: &Ship, depths: &[Option<f64>], groups: &mut [DepthGroup]) {
    let mut taken = vec![0; groups.len()];
    for (i, c) in ship.conditions.iter().enumerate() {
        let g = depths
            .iter()
            .position(|&d| d == ship.depth_of(c))
            .expect("every condition's depth is one of the run's");
        groups[g].plan.numbers[taken[g]] = i;
        taken[g] += 1;
    }
    let mut next = ship.conditions.len();
    for (g, group) in groups.iter_mut().enumerate() {
        for n in group.plan.numbers.iter_mut().skip(taken[g]) {
            *n = next;
            next += 1;
        }
    }
}

/// `route` with only the areas `areas` (None if there are none).
fn restricted(route: &Route, areas: &[usize]) -> Option<Route> {
    (!areas.is_empty()).then(|| Route {
        areas: areas.iter().map(|&a| route.areas[a].clone()).collect(),
        ..route.clone()
    })
}

/// " at h = 19 m" (or " in deep water") for messages about group `g`
/// when the run has several depths; "" with one.
pub fn at_depth_words(groups: &[DepthGroup], g: usize) -> String {
    if groups.len() < 2 {
        return String::new();
    }
    match groups[g].water_depth {
        Some(h) => format!(" at h = {h} m"),
        None => " in deep water".to_string(),
    }
}
