//! Sway and roll coefficients of a whole hull over a frequency grid
//! (docs/theory.md §11.2): the antisymmetric counterpart of
//! [`super::hull::HullSections`]. Every distinct contour is solved once per
//! frequency (a parallel middle body shares its solutions), all pairs in
//! parallel (rayon; the results do not depend on the thread count), plus
//! ω = ∞. The contour potentials are kept for the Haskind excitation.

use super::antisymmetric::SwayRollSolution;
use super::antisymmetric_excitation::lateral_haskind_weights;
use super::geometry::SectionMesh;
use super::geometry::SectionShape;
use super::radiation::Frequency;
use super::solver::{MeshKey, SectionSolver};
use crate::error::SectionError;
use crate::ship::Hull;
use crate::water::Water;
use num_complex::Complex64;
use rayon::prelude::*;

/// A 2 × 2 matrix over (sway, roll about the waterline centre).
pub type SwayRoll = [[f64; 2]; 2];

/// The sway–roll coefficients of one station over the frequency grid.
#[derive(Debug, Clone, PartialEq)]
pub struct SwayRollStation {
    /// Position, m from the AP.
    pub x: f64,
    /// a_jk(ω) per grid frequency.
    pub added_mass: Vec<SwayRoll>,
    /// b_jk(ω) per grid frequency.
    pub damping: Vec<SwayRoll>,
    /// a_jk(∞).
    pub added_mass_infinite: SwayRoll,
}

/// Sway–roll coefficients and contour potentials of every station.
#[derive(Debug, Clone)]
pub struct SwayRollHull {
    /// Frequencies ω, rad/s.
    pub omega: Vec<f64>,
    /// Per station, aft to forward.
    pub stations: Vec<SwayRollStation>,
    /// Solutions per distinct section and finite frequency (None without
    /// immersed area).
    solutions: Vec<Vec<Option<SwayRollSolution>>>,
    shape_of: Vec<usize>,
}

impl SwayRollHull {
    /// Solves every distinct station of `hull` at every `omega` (> 0) and
    /// at ω = ∞, deep water only ([`SectionError::DeepWaterOnly`]
    /// otherwise).
    pub fn new(
        hull: &Hull,
        omega: &[f64],
        water: &Water,
        solver: &SectionSolver,
    ) -> Result<SwayRollHull, SectionError> {
        let mut unique: Vec<&[[f64; 2]]> = Vec::new();
        let shape_of: Vec<usize> = hull
            .stations
            .iter()
            .map(
                |st| match unique.iter().position(|u| *u == st.contour.as_slice()) {
                    Some(i) => i,
                    None => {
                        unique.push(&st.contour);
                        unique.len() - 1
                    }
                },
            )
            .collect();
        let nf = omega.len() + 1;
        let results: Vec<Result<Option<SwayRollSolution>, SectionError>> = (0..unique.len() * nf)
            .into_par_iter()
            .map(|pair| {
                let (s, f) = (pair / nf, pair % nf);
                if unique[s].is_empty() {
                    return Ok(None);
                }
                let shape = SectionShape::new(unique[s].to_vec());
                let frequency = if f < omega.len() {
                    Frequency::Finite(omega[f])
                } else {
                    Frequency::Infinite
                };
                solver
                    .sway_roll_solutions(&shape, frequency, water)
                    .map(Some)
            })
            .collect();
        let results: Vec<Option<SwayRollSolution>> =
            results.into_iter().collect::<Result<_, _>>()?;
        let zero = [[0.0; 2]; 2];
        let values: Vec<[SwayRoll; 2]> = results
            .iter()
            .map(|s| {
                s.as_ref().map_or([zero, zero], |s| {
                    let c = s.coefficients();
                    [c.added_mass.to_array(), c.damping.to_array()]
                })
            })
            .collect();
        let stations = hull
            .stations
            .iter()
            .zip(&shape_of)
            .map(|(station, &s)| {
                let row = &values[s * nf..(s + 1) * nf];
                SwayRollStation {
                    x: station.x,
                    added_mass: row[..omega.len()].iter().map(|v| v[0]).collect(),
                    damping: row[..omega.len()].iter().map(|v| v[1]).collect(),
                    added_mass_infinite: row[omega.len()][0],
                }
            })
            .collect();
        let mut rows = results.into_iter();
        let solutions = (0..unique.len())
            .map(|_| {
                let mut row: Vec<Option<SwayRollSolution>> = rows.by_ref().take(nf).collect();
                row.truncate(omega.len());
                row
            })
            .collect();
        Ok(SwayRollHull {
            omega: omega.to_vec(),
            stations,
            solutions,
            shape_of,
        })
    }

    /// The Haskind integrals [I₂, I₄] (docs/theory.md §11.2) of station
    /// `station` at grid frequency `frequency_index` for wavenumber `k` and
    /// sin β, Richardson-extrapolated like the coefficients; 0 without
    /// immersed area.
    pub fn haskind(
        &self,
        station: usize,
        frequency_index: usize,
        k: f64,
        sin_beta: f64,
    ) -> [Complex64; 2] {
        self.haskind_window(station, frequency_index..frequency_index + 1, k, sin_beta)[0]
    }

    /// [`SwayRollHull::haskind`] at the grid frequencies `frequencies`,
    /// with the panel weights computed once per distinct mesh (neighbouring
    /// frequencies mostly share their meshes) for both potentials.
    pub fn haskind_window(
        &self,
        station: usize,
        frequencies: std::ops::Range<usize>,
        k: f64,
        sin_beta: f64,
    ) -> Vec<[Complex64; 2]> {
        let row = &self.solutions[self.shape_of[station]];
        let mut weights: Vec<(MeshKey, Vec<f64>)> = Vec::new();
        let weights_of =
            |weights: &mut Vec<(MeshKey, Vec<f64>)>, key: MeshKey, mesh: &SectionMesh| -> usize {
                match weights.iter().position(|(m, _)| *m == key) {
                    Some(i) => i,
                    None => {
                        weights.push((key, lateral_haskind_weights(mesh, k, sin_beta)));
                        weights.len() - 1
                    }
                }
            };
        let integral = |w: &[f64], potential: &[Complex64]| -> Complex64 {
            let sum: Complex64 = w.iter().zip(potential).map(|(w, p)| p * w).sum();
            Complex64::new(0.0, -1.0) * sum
        };
        frequencies
            .map(|f| {
                let Some(s) = &row[f] else {
                    return [Complex64::new(0.0, 0.0); 2];
                };
                let fine = weights_of(&mut weights, MeshKey::fine(s.request), &s.fine.1);
                let coarse = s
                    .coarse
                    .as_ref()
                    .map(|(_, mesh)| weights_of(&mut weights, MeshKey::coarse(s.request), mesh));
                [0, 1].map(|j| {
                    let value = integral(&weights[fine].1, &s.fine.0.potential[j]);
                    match (&s.coarse, coarse) {
                        (Some((r, _)), Some(c)) => {
                            2.0 * value - integral(&weights[c].1, &r.potential[j])
                        }
                        _ => value,
                    }
                })
            })
            .collect()
    }

    /// The distinct section of `station` (stations with the same contour
    /// share their solutions).
    pub fn shape_of(&self, station: usize) -> usize {
        self.shape_of[station]
    }
}
