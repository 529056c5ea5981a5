//! Sectional coefficients from computed hull sections
//! ([`crate::sections::hull::HullSections`]), interpolated smoothly:
//! PCHIP in frequency at each station, then PCHIP along the hull.
//!
//! Outside the computed frequency range the nearest computed value is
//! used (the grid should span the encounter frequencies of interest;
//! [`TabulatedSections::frequency_range`] tells which it does).

use super::sectional::SectionalCoefficients;
use crate::interpolation::{Pchip, PchipSampler};
use crate::sections::hull::HullSections;

/// Interpolated sectional data of one hull.
#[derive(Debug, Clone)]
pub struct TabulatedSections {
    x: Vec<f64>,
    added_mass: Vec<Pchip>,
    damping: Vec<Pchip>,
    breadth: Pchip,
    omega: (f64, f64),
}

impl TabulatedSections {
    /// Interpolants of `sections` (at least two stations and one frequency).
    pub fn new(sections: &HullSections) -> TabulatedSections {
        let omega = sections.omega.clone();
        let x: Vec<f64> = sections.stations.iter().map(|s| s.x).collect();
        TabulatedSections {
            added_mass: sections
                .stations
                .iter()
                .map(|s| Pchip::new(omega.clone(), s.added_mass.clone()))
                .collect(),
            damping: sections
                .stations
                .iter()
                .map(|s| Pchip::new(omega.clone(), s.damping.clone()))
                .collect(),
            breadth: Pchip::new(
                x.clone(),
                sections.stations.iter().map(|s| s.beam).collect(),
            ),
            omega: (omega[0], omega[omega.len() - 1]),
            x,
        }
    }

    /// Lowest and highest tabulated frequency, rad/s.
    pub fn frequency_range(&self) -> (f64, f64) {
        self.omega
    }

    /// Station positions x_s, m.
    pub fn stations(&self) -> &[f64] {
        &self.x
    }

    /// a(x_s, ω) and b(x_s, ω) at every station (PCHIP in frequency, one
    /// interval search shared by all stations; b ≥ 0).
    pub fn station_values(&self, omega: f64) -> (Vec<f64>, Vec<f64>) {
        let Some(first) = self.added_mass.first() else {
            return (Vec::new(), Vec::new());
        };
        let h = first.weights_at(omega);
        (
            self.added_mass.iter().map(|p| p.evaluate(&h)).collect(),
            self.damping
                .iter()
                .map(|p| p.evaluate(&h).max(0.0))
                .collect(),
        )
    }

    /// a(x, ω) and b(x, ω) ≥ 0 at the points of `sampler` (whose knots
    /// are the stations).
    pub fn sampled(&self, sampler: &PchipSampler, omega: f64) -> (Vec<f64>, Vec<f64>) {
        let (a, b) = self.station_values(omega);
        (
            sampler.sample(&a),
            sampler.sample(&b).into_iter().map(|v| v.max(0.0)).collect(),
        )
    }

    fn along_hull(&self, table: &[Pchip], x: f64, omega: f64) -> f64 {
        let values: Vec<f64> = table.iter().map(|p| p.at(omega)).collect();
        Pchip::new(self.x.clone(), values).at(x)
    }
}

impl SectionalCoefficients for TabulatedSections {
    fn added_mass(&self, x: f64, omega: f64) -> f64 {
        self.along_hull(&self.added_mass, x, omega)
    }
    fn damping(&self, x: f64, omega: f64) -> f64 {
        self.along_hull(&self.damping, x, omega).max(0.0)
    }
    fn breadth(&self, x: f64) -> f64 {
        self.breadth.at(x).max(0.0)
    }
    fn extent(&self) -> (f64, f64) {
        (self.x[0], self.x[self.x.len() - 1])
    }
    fn profile(&self, xs: &[f64], omega: f64) -> (Vec<f64>, Vec<f64>) {
        self.sampled(&PchipSampler::new(self.x.clone(), xs), omega)
    }
}
