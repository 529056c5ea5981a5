//! Sway and roll coefficients of a whole hull over a frequency grid
//! (docs/theory.md §11.2): the antisymmetric counterpart of
//! [`super::hull::HullSections`]. Every distinct contour is solved once per
//! frequency (a parallel middle body shares its solutions), all pairs in
//! parallel (rayon; the results do not depend on the thread count), plus
//! ω = ∞. The contour potentials are kept for the Haskind excitation.

use super::antisymmetric::{AntisymmetricRankineCache, SwayRollSolution};
use super::antisymmetric_excitation::lateral_haskind_weights;
use super::geometry::SectionMesh;
use super::geometry::SectionShape;
use super::hull::distinct_contours;
use super::radiation::Frequency;
use super::solver::{MeshKey, SectionSolver};
use crate::error::SectionError;
use crate::ship::Hull;
use crate::simd::{exp4_modulus_parts, weighted_sum};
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
        let (unique, shape_of) = distinct_contours(hull);
        let nf = omega.len() + 1;
        // One cache of logarithmic influences per distinct shape.
        let caches: Vec<AntisymmetricRankineCache> = unique
            .iter()
            .map(|_| AntisymmetricRankineCache::default())
            .collect();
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
                    .sway_roll_solutions_cached(&shape, frequency, water, Some(&caches[s]))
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
    /// `station` at the grid frequencies `frequencies` for wavenumber `k`
    /// and sin β, Richardson-extrapolated like the coefficients (0 without
    /// immersed area), with the panel weights computed once per distinct
    /// mesh (neighbouring frequencies mostly share their meshes) for both
    /// potentials.
    pub fn haskind_window(
        &self,
        station: usize,
        frequencies: std::ops::Range<usize>,
        k: f64,
        sin_beta: f64,
    ) -> Vec<[Complex64; 2]> {
        let row = &self.solutions[self.shape_of[station]];
        // Weights per distinct mesh, both meshes of a Richardson pair at
        // once (two exponentials per coarse panel instead of three).
        let mut keys: Vec<MeshKey> = Vec::new();
        let mut weights: Vec<Vec<f64>> = Vec::new();
        let integral = |w: &[f64], potential: &[Complex64]| -> Complex64 {
            Complex64::new(0.0, -1.0) * weighted_sum(w, potential)
        };
        frequencies
            .map(|f| {
                let Some(s) = &row[f] else {
                    return [Complex64::new(0.0, 0.0); 2];
                };
                let fine_key = MeshKey::fine(s.request);
                if !keys.contains(&fine_key) {
                    match &s.coarse {
                        Some((_, coarse)) => {
                            let (mut c, mut fi) = (Vec::new(), Vec::new());
                            lateral_weights_nested(coarse, k, sin_beta, &mut c, &mut fi);
                            keys.extend([fine_key, MeshKey::coarse(s.request)]);
                            weights.extend([fi, c]);
                        }
                        None => {
                            keys.push(fine_key);
                            weights.push(lateral_haskind_weights(&s.fine.1, k, sin_beta));
                        }
                    }
                }
                let position = |key: MeshKey| keys.iter().position(|m| *m == key);
                let fine = position(fine_key).unwrap_or(0);
                [0, 1].map(|j| {
                    let value = integral(&weights[fine], &s.fine.0.potential[j]);
                    match (&s.coarse, position(MeshKey::coarse(s.request))) {
                        (Some((r, _)), Some(c)) => {
                            2.0 * value - integral(&weights[c], &r.potential[j])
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

/// The lateral Haskind integral at −ω from the one at ω: the radiation
/// potentials at a negative encounter frequency are the complex conjugates
/// of those at |ω| (docs/theory.md §5.4), and I = −i Σ φ w with real
/// weights, so I(−ω) = −i conj(Σ φ w) = −conj(I(ω)) (the heave integral
/// Σ φ₃ w has no −i and is simply conjugated, §6.4).
pub fn negative_frequency_haskind(value: Complex64) -> Complex64 {
    -value.conj()
}

/// [`lateral_haskind_weights`] of a coarse mesh (into `coarse_out`) and of
/// its refinement (every panel halved, into `fine_out`) together, deep
/// water: w = 2k (sin β Re e Δz − Im e Δy) with e = e^{kz + iky sin β} at
/// the midpoints (L n = (Δz, −Δy)); along a coarse panel the two fine
/// midpoints and the coarse one are a quarter panel apart, so e follows
/// from e at the first and the step (as the heave weights,
/// [`super::diffraction::haskind_weights_nested`]).
fn lateral_weights_nested(
    coarse: &SectionMesh,
    k: f64,
    sin_beta: f64,
    coarse_out: &mut Vec<f64>,
    fine_out: &mut Vec<f64>,
) {
    let b = k * sin_beta;
    let weight = |e: Complex64, dy: f64, dz: f64| 2.0 * k * (sin_beta * e.re * dz - e.im * dy);
    for chunk in coarse.body.chunks(4) {
        let (mut first, mut first_i) = ([0.0; 4], [0.0; 4]);
        let (mut step, mut step_i) = ([0.0; 4], [0.0; 4]);
        for (l, p) in chunk.iter().enumerate() {
            let (dy, dz) = (p.b[0] - p.a[0], p.b[1] - p.a[1]);
            first[l] = k * (p.a[1] + 0.25 * dz);
            first_i[l] = b * (p.a[0] + 0.25 * dy);
            step[l] = k * 0.25 * dz;
            step_i[l] = b * 0.25 * dy;
        }
        let (_, e_re, e_im) = exp4_modulus_parts(first, first_i);
        let (_, x_re, x_im) = exp4_modulus_parts(step, step_i);
        for (l, p) in chunk.iter().enumerate() {
            let (dy, dz) = (p.b[0] - p.a[0], p.b[1] - p.a[1]);
            let x = Complex64::new(x_re[l], x_im[l]);
            let e1 = Complex64::new(e_re[l], e_im[l]);
            let middle = e1 * x;
            coarse_out.push(weight(middle, dy, dz));
            fine_out.push(weight(e1, 0.5 * dy, 0.5 * dz));
            fine_out.push(weight(middle * x, 0.5 * dy, 0.5 * dz));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sections::lewis::LewisForm;

    /// [`negative_frequency_haskind`] is the integral of the conjugated
    /// potentials (1e-14 of |I|).
    #[test]
    fn negative_frequency_conjugates_the_potentials() {
        use crate::sections::antisymmetric::SwayRollRadiation;
        use crate::sections::antisymmetric_excitation::lateral_haskind_integral;
        use crate::sections::radiation::Frequency;
        let f = LewisForm::fit(3.5, 1.0, 0.95).expect("Lewis form");
        let mesh = SectionShape::new(f.contour(64)).mesh(24, 10);
        let water = Water::deep(1000.0, 9.81);
        let r = SwayRollRadiation::new(&mesh, Frequency::Finite(1.7), &water).expect("solves");
        for j in 0..2 {
            let conj: Vec<Complex64> = r.potential[j].iter().map(|p| p.conj()).collect();
            let direct = lateral_haskind_integral(&mesh, &conj, 0.4, 0.7);
            let value = lateral_haskind_integral(&mesh, &r.potential[j], 0.4, 0.7);
            let mapped = negative_frequency_haskind(value);
            assert!(
                (direct - mapped).norm() <= 1e-14 * value.norm(),
                "{direct} vs {mapped}"
            );
        }
    }

    /// The nested weights equal the direct ones on both meshes (1e-12 of
    /// the largest: the step products round differently).
    #[test]
    fn nested_weights_equal_the_direct_ones() {
        let f = LewisForm::fit(3.5, 1.0, 0.95).expect("Lewis form");
        let coarse = SectionShape::new(f.contour(64)).mesh(21, 8);
        let fine = coarse.refined();
        for (k, sin_beta) in [(0.3, 0.5), (2.0, -0.9), (5.0, 1.0)] {
            let (mut c, mut fi) = (Vec::new(), Vec::new());
            lateral_weights_nested(&coarse, k, sin_beta, &mut c, &mut fi);
            for (nested, direct) in [
                (c, lateral_haskind_weights(&coarse, k, sin_beta)),
                (fi, lateral_haskind_weights(&fine, k, sin_beta)),
            ] {
                let scale = direct.iter().fold(0.0_f64, |a, b| a.max(b.abs()));
                assert_eq!(nested.len(), direct.len());
                for (a, b) in nested.iter().zip(&direct) {
                    assert!((a - b).abs() <= 1e-12 * scale, "{a} vs {b}");
                }
            }
        }
    }
}
