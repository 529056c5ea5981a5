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
    /// if the group has areas); with no condition, the plan of 0 kn in head
    /// seas, whose band and resonances the sections still span, but no
    /// response is solved ([`DepthGroup::reports`] is empty).
    pub plan: Plan,
    /// The number of each of the plan's conditions among the run's
    /// reported conditions (empty if the group reports none).
    pub numbers: Vec<usize>,
    /// Indices of the file's route areas at this depth.
    pub areas: Vec<usize>,
}

impl DepthGroup {
    /// True if the group has conditions to solve and report.
    pub fn reports(&self) -> bool {
        !self.numbers.is_empty()
    }
}

/// `ship` in water of depth `depth` (m; None: deep), its depth already
/// checked against the hull (validation or `Ship::at_depth`).
pub fn ship_in(ship: &Ship, depth: Option<f64>) -> Ship {
    let mut at = ship.clone();
    at.water = at
        .water
        .with_depth(depth.map_or(Depth::Infinite, Depth::Finite));
    at
}

/// The depth groups of `ship`, the run's own depth first; every reported
/// condition carries its group's depth in `water_depth`.
pub fn depth_groups(ship: &Ship) -> Vec<DepthGroup> {
    let depths = ship.depths();
    let route_areas = |d: Option<f64>| -> Vec<usize> {
        ship.route.as_ref().map_or(Vec::new(), |r| {
            (0..r.areas.len())
                .filter(|&a| ship.depth_of_area(&r.areas[a]) == d)
                .collect()
        })
    };
    let mut groups: Vec<DepthGroup> = depths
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
            let reported = conditions.len();
            let alone = depths.len() == 1 && conditions.is_empty();
            if conditions.is_empty() {
                conditions.push(Condition::from_knots_and_degrees(0.0, 180.0).at_depth(d));
            }
            let plan = Plan::for_conditions(&at, conditions);
            DepthGroup {
                water_depth: d,
                ship: at,
                plan,
                // A file without conditions or route reports 0 kn in head
                // seas, as with one depth.
                numbers: vec![0; if alone { 1 } else { reported }],
                areas,
            }
        })
        .collect();
    number(ship, &depths, &mut groups);
    for g in &mut groups {
        g.plan.numbers = g.numbers.clone();
    }
    groups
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
        groups[g].numbers[taken[g]] = i;
        taken[g] += 1;
    }
    let mut next = ship.conditions.len();
    for (g, group) in groups.iter_mut().enumerate() {
        for n in group.numbers.iter_mut().skip(taken[g]) {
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
