//! Sectional heave coefficients a(ω), b(ω), |A_w|(ω) and a(∞) with the
//! default numerics: close-fit sources with irregular-frequency removal on
//! a pair of nested meshes and Richardson extrapolation.
//!
//! Why extrapolate: flat constant-strength panels on a chord-approximated
//! curve converge at first order (each vertex is a weak corner); measured on
//! the semicircle the error is ≈ 0.33/N in a(∞). With nested meshes of N/2
//! and N panels, X = 2 X_N − X_{N/2} removes that leading term; the
//! extrapolated semicircle values agree with the multipole solution to
//! ≤ 3.6e-4 on a 64-chord polygon and ≤ 2.5e-3 on a 16-chord one, most of
//! it the chords' departure from the circle (tests/sections/multipole.rs).
//! a(ω) converges at first order at every frequency (observed 0.97–1.02
//! at ω²B/(2g) = 0.05 … 7, tests/sections/radiation.rs); b and |A_w| do
//! not follow one order above ω²B/(2g) ≈ 1 (a body and a lid error of
//! opposite sign), and their accuracy rests on the multipole comparisons.
//!
//! The body panels are graded towards the waterline
//! (`super::spacing`): the damping and the radiated wave at high
//! frequency depend on the top 1/K of the section
//! (tests/sections/high_frequency.rs).

use super::geometry::{SectionMesh, SectionShape};
use super::radiation::{Frequency, HeaveRadiation, RankineInfluence};
use super::spacing::WaterlineGrading;
use crate::error::SectionError;
use crate::water::Water;

/// Largest fine-mesh body panel count chosen by the wave-resolution rule.
pub const MAX_PANELS: usize = 256;

/// Numerical settings of the section solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionSolver {
    /// Body panels on the half contour of the fine mesh (even).
    pub panels: usize,
    /// Interior free-surface lid against irregular frequencies.
    pub irregular_frequency_removal: bool,
    /// Richardson extrapolation from the N/2 and N meshes.
    pub extrapolate: bool,
    /// Least number of fine-mesh panels per radiated wavelength 2π/K along
    /// the half girth; raises `panels` at high frequency.
    pub panels_per_wavelength: f64,
    /// Lid panel length as a multiple of the body panel length (on both
    /// meshes: the fine mesh halves both), > 0; the lid count is capped at
    /// [`MAX_PANELS`]. The lid only has to make
    /// the discrete system regular; its sources carry no exterior flow in
    /// the exact solution, so it may be coarser than the body.
    pub lid_panel_length: f64,
    /// Spacing of the body panels, graded towards the waterline
    /// (`super::spacing`; [`WaterlineGrading::NONE`] for equal panels).
    /// The requested counts above are those of equal panels; the grading
    /// adds some where the top of the section needs them.
    pub waterline_grading: WaterlineGrading,
    /// K T (K = ω²/g, T the section's draft) from which the body panels are
    /// graded in full (ω = ∞ is graded).
    pub grading_onset: f64,
    /// K T below which the body panels are equal, the wave decaying little
    /// over the draft; equal panels are accurate there (within 1 % of b on
    /// the two sections of tests/sections/high_frequency.rs) and the low
    /// frequencies are the costly ones of a sweep (the near-zero series of
    /// e^z E1). Between it and [`SectionSolver::grading_onset`] the grading
    /// strength rises as 3t² − 2t³ (t the position of K T in the ramp), so
    /// that the mesh, and with it every coefficient, varies continuously
    /// with frequency (a switch at one K T made b step by 0.5 %).
    pub grading_ramp_start: f64,
}

impl Default for SectionSolver {
    fn default() -> Self {
        Self {
            panels: 32,
            irregular_frequency_removal: true,
            extrapolate: true,
            panels_per_wavelength: 10.0,
            lid_panel_length: 1.5,
            waterline_grading: WaterlineGrading::DEFAULT,
            grading_onset: 1.0,
            grading_ramp_start: 0.5,
        }
    }
}

/// Heave coefficients of one section at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionCoefficients {
    /// a, kg/m.
    pub added_mass: f64,
    /// b, kg/(m s) (0 at ω = ∞).
    pub damping: f64,
    /// |A_w| per unit heave amplitude, each side.
    pub wave_amplitude_ratio: f64,
}

impl SectionSolver {
    /// Lid panels of the coarse mesh: panels of about
    /// [`SectionSolver::lid_panel_length`] body panel lengths (at least 2);
    /// 0 without removal or at ω = ∞. The lid count follows the body count
    /// (so that both errors fall together under the Richardson step: a lid
    /// held at a fixed coarse count spoils it, measured on the far-field
    /// Haskind check 0.4 % → 1.8 %). Measured against equal lid and body
    /// panels over ω²B/(2g) ∈ [0.02, 12] (tests/sections/lid.rs): the
    /// default 1.5 body panel lengths change a and b by ≤ 6.95e-5 of
    /// |ωa − ib| on three Lewis forms and ≤ 2.59e-4 on two rectangles with
    /// a fifth fewer wave-term evaluations and a smaller system (timings in
    /// docs/performance.md); 2.5 lengths would change them by up to 8.61e-4.
    /// Relative to b itself in the springing range the lid matters more:
    /// with 2.0 lengths b at ω²B/2g = 6 moves
    /// from 1.73e-3 to 6.41e-3 of the multipole value on the Lewis form
    /// B/T 3.5 and from 1.40e-2 to 4.20e-2 on the 1000-footer's midship
    /// map (tests/sections/high_frequency.rs, whose 4e-2 it then fails).
    pub fn coarse_lid_panels(
        &self,
        shape: &SectionShape,
        frequency: Frequency,
        water: &Water,
    ) -> usize {
        match frequency {
            Frequency::Finite(_) if self.irregular_frequency_removal => {
                let body = self.coarse_panels(shape, frequency, water) as f64;
                let per_side = 0.5 * shape.beam() / (shape.half_girth() * self.lid_panel_length);
                ((body * per_side).round().min(MAX_PANELS as f64) as usize).max(2)
            }
            _ => 0,
        }
    }

    /// Body panels of the coarse mesh (half those of the fine mesh): the
    /// requested count, raised so that the fine mesh resolves the radiated
    /// wave, up to [`MAX_PANELS`] (at ω = ∞ the requested count). Above
    /// K·(half girth) ≈ 2π·MAX_PANELS/panels_per_wavelength the waves are
    /// shorter than the mesh resolves; a(ω) is then within a few per cent of
    /// a(∞) and b is small, and the results stay finite but lose accuracy.
    pub fn coarse_panels(
        &self,
        shape: &SectionShape,
        frequency: Frequency,
        water: &Water,
    ) -> usize {
        let wave = match frequency {
            Frequency::Finite(omega) => {
                let k = water.wave_number(omega);
                (self.panels_per_wavelength * shape.half_girth() * k / (2.0 * std::f64::consts::PI))
                    .ceil()
            }
            Frequency::Infinite => 0.0,
        };
        ((self.panels as f64).max(wave).min(MAX_PANELS as f64) as usize / 2).max(1)
    }

    /// What the mesh pair at `frequency` is built from: the coarse body
    /// and lid panel counts ([`SectionSolver::coarse_panels`],
    /// [`SectionSolver::coarse_lid_panels`]) and whether the body panels
    /// are graded ([`SectionSolver::grading_onset`]).
    pub fn mesh_request(
        &self,
        shape: &SectionShape,
        frequency: Frequency,
        water: &Water,
    ) -> MeshRequest {
        let strength = match frequency {
            Frequency::Finite(omega) => {
                self.grading_strength(water.wave_number(omega) * shape.draft())
            }
            Frequency::Infinite => 1.0,
        };
        let grading = if self.waterline_grading.is_uniform() {
            0
        } else {
            (strength * GRADING_UNIT as f64).round() as u32
        };
        MeshRequest {
            body: self.coarse_panels(shape, frequency, water),
            lid: self.coarse_lid_panels(shape, frequency, water),
            grading,
        }
    }

    /// The grading strength at K T = `kt`: 0 below
    /// [`SectionSolver::grading_ramp_start`], 1 from
    /// [`SectionSolver::grading_onset`] on, 3t² − 2t³ between.
    pub fn grading_strength(&self, kt: f64) -> f64 {
        let (lo, hi) = (self.grading_ramp_start, self.grading_onset);
        if kt >= hi {
            1.0
        } else if kt <= lo || hi <= lo {
            0.0
        } else {
            let t = (kt - lo) / (hi - lo);
            t * t * (3.0 - 2.0 * t)
        }
    }

    /// The coarse mesh of `request` (the fine one is its
    /// [`SectionMesh::refined`]).
    pub fn mesh_of(&self, shape: &SectionShape, request: MeshRequest) -> SectionMesh {
        let grading = if request.graded() {
            self.waterline_grading
                .with_strength(request.grading as f64 / GRADING_UNIT as f64)
        } else {
            WaterlineGrading::NONE
        };
        shape.mesh_graded(request.body, request.lid, grading)
    }

    /// The coarse mesh of the Richardson pair at `frequency`.
    pub fn coarse_mesh(
        &self,
        shape: &SectionShape,
        frequency: Frequency,
        water: &Water,
    ) -> SectionMesh {
        self.mesh_of(shape, self.mesh_request(shape, frequency, water))
    }

    /// Heave coefficients of `shape` at `frequency`.
    pub fn heave(
        &self,
        shape: &SectionShape,
        frequency: Frequency,
        water: &Water,
    ) -> Result<SectionCoefficients, SectionError> {
        Ok(self
            .heave_solutions(shape, frequency, water)?
            .coefficients())
    }

    /// The radiation solutions on the coarse and fine meshes (kept for
    /// quantities that need the contour potential, e.g. the Haskind
    /// excitation), from which [`SectionSolution::coefficients`] follow.
    pub fn heave_solutions(
        &self,
        shape: &SectionShape,
        frequency: Frequency,
        water: &Water,
    ) -> Result<SectionSolution, SectionError> {
        self.heave_solutions_cached(shape, frequency, water, None)
    }

    /// [`SectionSolver::heave_solutions`] reusing the logarithmic
    /// influences of meshes already met for the same shape (`cache`).
    pub fn heave_solutions_cached(
        &self,
        shape: &SectionShape,
        frequency: Frequency,
        water: &Water,
        cache: Option<&RankineCache>,
    ) -> Result<SectionSolution, SectionError> {
        let request = self.mesh_request(shape, frequency, water);
        let coarse_mesh = self.mesh_of(shape, request);
        let fine_mesh = coarse_mesh.refined();
        let finite = matches!(frequency, Frequency::Finite(_));
        let logs = |key: MeshKey, mesh: &SectionMesh| {
            cache
                .filter(|_| finite)
                .map(|c| c.get(key, mesh, water.depth.metres()))
        };
        let fine_logs = logs(MeshKey::fine(request), &fine_mesh);
        let fine =
            HeaveRadiation::with_rankine(&fine_mesh, frequency, water, fine_logs.as_deref())?;
        let coarse = if self.extrapolate {
            let coarse_logs = logs(MeshKey::coarse(request), &coarse_mesh);
            Some((
                HeaveRadiation::with_rankine(
                    &coarse_mesh,
                    frequency,
                    water,
                    coarse_logs.as_deref(),
                )?,
                coarse_mesh,
            ))
        } else {
            None
        };
        Ok(SectionSolution {
            fine: (fine, fine_mesh),
            coarse,
            request,
        })
    }
}

/// What a Richardson pair of meshes of one shape is built from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MeshRequest {
    /// Coarse body panels requested (before any grading adds some).
    pub body: usize,
    /// Coarse lid panels.
    pub lid: usize,
    /// Strength of the grading towards the waterline
    /// ([`SectionSolver::waterline_grading`],
    /// [`SectionSolver::grading_strength`]) in units of 1/[`GRADING_UNIT`]
    /// (an integer, so that a mesh has a key; 0 = equal panels).
    pub grading: u32,
}

/// The unit of [`MeshRequest::grading`]: full strength.
pub const GRADING_UNIT: u32 = 1 << 20;

impl MeshRequest {
    /// Whether the body panels are graded at all.
    pub fn graded(&self) -> bool {
        self.grading > 0
    }
}

/// What fixes a mesh of a given shape (and solver): its request and
/// whether it is the refined (fine) mesh of the pair.
/// (The panel counts of the built mesh alone are ambiguous: the coarse
/// mesh of one frequency can have the counts of the refined mesh of
/// another; tests/sections/hull.rs.)
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MeshKey {
    /// The request that built the pair.
    pub request: MeshRequest,
    /// The refined mesh of the pair.
    pub refined: bool,
}

impl MeshKey {
    /// The fine mesh of `request`.
    pub fn fine(request: MeshRequest) -> MeshKey {
        MeshKey {
            request,
            refined: true,
        }
    }

    /// The coarse mesh of `request`.
    pub fn coarse(request: MeshRequest) -> MeshKey {
        MeshKey {
            request,
            refined: false,
        }
    }
}

/// The logarithmic influence matrices of the meshes of one section shape,
/// shared by every frequency (and thread) that uses the same mesh,
/// identified by its [`MeshKey`].
#[derive(Debug, Default)]
pub struct RankineCache {
    entries: std::sync::Mutex<Vec<CacheEntry>>,
}

/// A mesh key and the influences of that mesh.
type CacheEntry = (MeshKey, std::sync::Arc<RankineInfluence>);

impl RankineCache {
    fn lock(&self) -> std::sync::MutexGuard<'_, Vec<CacheEntry>> {
        // A poisoned lock only means another thread panicked mid-insert of
        // a complete entry; the list itself is always consistent.
        self.entries.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The influences of `mesh` (whose key is `key`), computed on first
    /// request.
    /// In finite depth (`depth`, m) the bottom images' logarithms are
    /// cached with them (a cache serves one depth).
    pub fn get(
        &self,
        key: MeshKey,
        mesh: &SectionMesh,
        depth: Option<f64>,
    ) -> std::sync::Arc<RankineInfluence> {
        if let Some((_, r)) = self.lock().iter().find(|(k, _)| *k == key) {
            return r.clone();
        }
        // Computed outside the lock; a concurrent duplicate is identical.
        let r = std::sync::Arc::new(RankineInfluence::with_depth(mesh, depth));
        let mut entries = self.lock();
        if let Some((_, existing)) = entries.iter().find(|(k, _)| *k == key) {
            return existing.clone();
        }
        entries.push((key, r.clone()));
        r
    }
}

/// Radiation solutions of one section at one frequency.
#[derive(Debug, Clone)]
pub struct SectionSolution {
    /// Fine mesh and its solution.
    pub fine: (HeaveRadiation, SectionMesh),
    /// Coarse mesh and its solution (None without extrapolation).
    pub coarse: Option<(HeaveRadiation, SectionMesh)>,
    /// The request that built both meshes (see [`MeshKey`]).
    pub request: MeshRequest,
}

impl SectionSolution {
    /// Extrapolates any quantity X computed from a mesh (with its key) and
    /// its solution: Σ w X(mesh) with the Richardson weights 2 on the fine
    /// and −1 on the coarse mesh (1 on the fine one without extrapolation).
    pub fn combine_keyed<T>(
        &self,
        mut f: impl FnMut(MeshKey, &HeaveRadiation, &SectionMesh) -> T,
    ) -> T
    where
        T: std::ops::Mul<f64, Output = T> + std::ops::Add<Output = T>,
    {
        let (fine_radiation, fine_mesh) = &self.fine;
        let fine = f(MeshKey::fine(self.request), fine_radiation, fine_mesh);
        match &self.coarse {
            Some((r, m)) => fine * 2.0 + f(MeshKey::coarse(self.request), r, m) * -1.0,
            None => fine,
        }
    }

    /// [`SectionSolution::combine_keyed`] for quantities that do not need
    /// the mesh key.
    pub fn combine<T>(&self, mut f: impl FnMut(&HeaveRadiation, &SectionMesh) -> T) -> T
    where
        T: std::ops::Mul<f64, Output = T> + std::ops::Add<Output = T>,
    {
        self.combine_keyed(|_, r, m| f(r, m))
    }

    /// a, b (clamped ≥ 0: b ≥ 0 is energy conservation; where b is below
    /// the discretisation noise, |b| ~ 1e-5 ω a in short waves, the
    /// extrapolation can dip below zero and zero is the better estimate)
    /// and |A_w|.
    pub fn coefficients(&self) -> SectionCoefficients {
        SectionCoefficients {
            added_mass: self.combine(|r, _| r.added_mass),
            damping: self.combine(|r, _| r.damping).max(0.0),
            wave_amplitude_ratio: self.combine(|r, _| r.wave_amplitude_ratio).max(0.0),
        }
    }
}
