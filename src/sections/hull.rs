//! Sectional coefficients of a whole hull over a frequency grid: every
//! (station, frequency) pair is independent, so the sweep runs in parallel
//! (rayon); results do not depend on the thread count (each pair is
//! computed by the same sequential code).

use super::diffraction::{haskind_weights_into, haskind_weights_nested, haskind_with_weights};
use super::geometry::SectionShape;
use super::radiation::Frequency;
use super::solver::{MeshKey, RankineCache, SectionSolution, SectionSolver};
use crate::error::SectionError;
use crate::ship::Hull;
use crate::water::Water;
use num_complex::Complex64;
use rayon::prelude::*;

/// Heave coefficients of one station over the frequency grid.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct StationCoefficients {
    /// Position, m from the AP.
    pub x: f64,
    /// Waterline beam, m.
    pub beam: f64,
    /// Draft of the section, m.
    pub draft: f64,
    /// Immersed area, m².
    pub area: f64,
    /// a(ω), kg/m.
    pub added_mass: Vec<f64>,
    /// b(ω), kg/(m s).
    pub damping: Vec<f64>,
    /// |A_w|(ω) per unit heave amplitude, each side.
    pub wave_amplitude_ratio: Vec<f64>,
    /// a(∞), kg/m.
    pub added_mass_infinite: f64,
}

/// Reusable buffers of [`HullSections::haskind_window_into`]: the keys and
/// Haskind panel weights of the distinct meshes met in one window.
#[derive(Debug, Default)]
pub struct HaskindScratch {
    keys: Vec<MeshKey>,
    weights: Vec<Vec<f64>>,
}

/// Sectional coefficients of every station of a hull.
#[derive(Debug, Clone)]
pub struct HullSections {
    /// Frequencies ω, rad/s.
    pub omega: Vec<f64>,
    /// Per station, aft to forward.
    pub stations: Vec<StationCoefficients>,
    /// Radiation solutions per distinct section and finite frequency
    /// (None for sections without immersed area).
    solutions: Vec<Vec<Option<SectionSolution>>>,
    /// Distinct section of each station.
    shape_of: Vec<usize>,
    /// The water depth the sections were solved in (None: deep), m.
    depth: Option<f64>,
}

impl HullSections {
    /// Computes all stations at all `omega` (> 0) plus ω = ∞. `progress`
    /// is called with (done, total) as (distinct section, frequency) pairs
    /// complete.
    pub fn new(
        hull: &Hull,
        omega: &[f64],
        water: &Water,
        solver: &SectionSolver,
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> Result<HullSections, SectionError> {
        // Identical contours (e.g. a parallel middle body) are solved once.
        let (unique, shape_of) = distinct_contours(hull);
        let nf = omega.len() + 1;
        let total = unique.len() * nf;
        // One cache of logarithmic influences per distinct shape.
        let caches: Vec<RankineCache> = unique.iter().map(|_| RankineCache::default()).collect();
        let done = std::sync::atomic::AtomicUsize::new(0);
        let results: Vec<Result<Option<SectionSolution>, SectionError>> = (0..total)
            .into_par_iter()
            .map(|pair| {
                let (s, f) = (pair / nf, pair % nf);
                let contour = unique[s];
                let out = if contour.is_empty() {
                    Ok(None)
                } else {
                    let shape = SectionShape::new(contour.to_vec());
                    let frequency = if f < omega.len() {
                        Frequency::Finite(omega[f])
                    } else {
                        Frequency::Infinite
                    };
                    solver
                        .heave_solutions_cached(&shape, frequency, water, Some(&caches[s]))
                        .map(Some)
                };
                let d = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                progress(d, total);
                out
            })
            .collect();
        let results: Vec<Option<SectionSolution>> =
            results.into_iter().collect::<Result<_, _>>()?;
        let coefficient_rows: Vec<Vec<[f64; 3]>> = results
            .chunks(nf)
            .map(|row| {
                row.iter()
                    .map(|s| {
                        s.as_ref()
                            .map(|s| {
                                let c = s.coefficients();
                                [c.added_mass, c.damping, c.wave_amplitude_ratio]
                            })
                            .unwrap_or([0.0; 3])
                    })
                    .collect()
            })
            .collect();
        let mut stations = Vec::with_capacity(hull.stations.len());
        for (station, &s) in hull.stations.iter().zip(&shape_of) {
            let row = &coefficient_rows[s];
            let shape = SectionShape::new(station.contour.clone());
            stations.push(StationCoefficients {
                x: station.x,
                beam: station.beam(),
                draft: if station.contour.is_empty() {
                    0.0
                } else {
                    shape.draft()
                },
                area: station.area(),
                added_mass: row[..omega.len()].iter().map(|r| r[0]).collect(),
                damping: row[..omega.len()].iter().map(|r| r[1]).collect(),
                wave_amplitude_ratio: row[..omega.len()].iter().map(|r| r[2]).collect(),
                added_mass_infinite: row[omega.len()][0],
            });
        }
        let mut solutions: Vec<Vec<Option<SectionSolution>>> = Vec::with_capacity(unique.len());
        let mut rows = results.into_iter();
        for _ in 0..unique.len() {
            let mut row: Vec<Option<SectionSolution>> = rows.by_ref().take(nf).collect();
            row.truncate(omega.len()); // drop ω = ∞
            solutions.push(row);
        }
        Ok(HullSections {
            omega: omega.to_vec(),
            stations,
            solutions,
            shape_of,
            depth: water.depth.metres(),
        })
    }

    /// The water depth the sections were solved in, m (None: deep).
    pub fn depth(&self) -> Option<f64> {
        self.depth
    }

    /// The distinct section (index into the solved shapes) of `station`:
    /// stations with the same contour share their solutions.
    pub fn shape_of(&self, station: usize) -> usize {
        self.shape_of[station]
    }

    /// `f(station)` for every station, evaluated once per distinct section
    /// (on its first station) and shared by the stations with the same
    /// contour, e.g. along a parallel middle body.
    pub fn per_shape<T: Copy>(&self, mut f: impl FnMut(usize) -> T) -> Vec<T> {
        let mut by_shape: Vec<Option<T>> = vec![None; self.solutions.len()];
        self.shape_of
            .iter()
            .enumerate()
            .map(|(station, &shape)| *by_shape[shape].get_or_insert_with(|| f(station)))
            .collect()
    }

    /// [`HullSections::haskind`] at the grid frequencies `frequencies` of one
    /// station, computing the panel weights once per distinct mesh (meshes
    /// coincide across neighbouring frequencies except where the
    /// wave-resolution rule refines them).
    pub fn haskind_window(
        &self,
        station: usize,
        frequencies: std::ops::Range<usize>,
        k: f64,
        sin_beta: f64,
    ) -> Vec<Complex64> {
        let mut out = vec![Complex64::new(0.0, 0.0); frequencies.len()];
        let mut scratch = HaskindScratch::default();
        self.haskind_window_into(station, frequencies, k, sin_beta, &mut scratch, &mut out);
        out
    }

    /// [`HullSections::haskind_window`] into `out` (one value per
    /// frequency), with the panel-weight buffers of `scratch` (reused
    /// from call to call: a strip-theory sweep makes one call per station
    /// and wave frequency).
    pub fn haskind_window_into(
        &self,
        station: usize,
        frequencies: std::ops::Range<usize>,
        k: f64,
        sin_beta: f64,
        scratch: &mut HaskindScratch,
        out: &mut [Complex64],
    ) {
        let row = &self.solutions[self.shape_of[station]];
        // Weights per distinct mesh, identified by its key (the panel counts
        // alone are ambiguous between a coarse and a refined mesh).
        scratch.keys.clear();
        for (f, out) in frequencies.zip(out.iter_mut()) {
            let Some(s) = &row[f] else {
                *out = Complex64::new(0.0, 0.0);
                continue;
            };
            // Both meshes of a solution at once (two exponentials per
            // coarse panel instead of three).
            let fine_key = MeshKey::fine(s.request);
            if let (Some((_, coarse)), false) = (&s.coarse, scratch.keys.contains(&fine_key)) {
                let i = scratch.keys.len();
                while scratch.weights.len() < i + 2 {
                    scratch.weights.push(Vec::new());
                }
                let (fine, rest) = scratch.weights[i..].split_at_mut(1);
                haskind_weights_nested(coarse, k, sin_beta, self.depth, &mut rest[0], &mut fine[0]);
                scratch.keys.extend([fine_key, MeshKey::coarse(s.request)]);
            }
            *out = s.combine_keyed(|key, r, mesh| {
                let pos = match scratch.keys.iter().position(|m| *m == key) {
                    Some(i) => i,
                    None => {
                        let i = scratch.keys.len();
                        scratch.keys.push(key);
                        if scratch.weights.len() == i {
                            scratch.weights.push(Vec::new());
                        }
                        haskind_weights_into(
                            mesh,
                            k,
                            sin_beta,
                            self.depth,
                            &mut scratch.weights[i],
                        );
                        i
                    }
                };
                haskind_with_weights(&scratch.weights[pos], &r.potential)
            });
        }
    }

    /// The sectional Haskind integral I (see
    /// [`super::diffraction::haskind_integral`]) of station `station` at
    /// grid frequency `frequency_index`, for wavenumber `k` and sin β,
    /// Richardson-extrapolated like the coefficients; 0 without area.
    pub fn haskind(
        &self,
        station: usize,
        frequency_index: usize,
        k: f64,
        sin_beta: f64,
    ) -> Complex64 {
        self.haskind_window(station, frequency_index..frequency_index + 1, k, sin_beta)[0]
    }
}

/// The distinct contours of `hull`'s stations (a parallel middle body
/// shares one) and the index of each station's among them.
pub fn distinct_contours(hull: &Hull) -> (Vec<&[[f64; 2]]>, Vec<usize>) {
    let mut unique: Vec<&[[f64; 2]]> = Vec::new();
    let shape_of = hull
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
    (unique, shape_of)
}
