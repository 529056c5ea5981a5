//! Sway and roll radiation of a symmetric section: the antisymmetric
//! close-fit source problem with an interior free-surface lid
//! (docs/theory.md §11, the horizontal problem; §4 for the symmetric one it
//! parallels), deep water.
//!
//! **Modes and signs** (docs/theory.md §1): y to port, z up, z = 0 the calm
//! waterline, time e^{+iωt}, n into the fluid. Sway (j = 2): n₂ = n_y;
//! roll (j = 4) about the origin (y, z) = (0, 0), the centreplane at the
//! waterline, right-handed about +x: n₄ = y n_z − z n_y. Both normal
//! velocities are odd in y, so the potentials are odd: φ(−y, z) = −φ(y, z).
//!
//! **Equations.** Sources σ_j on the starboard body and lid panels and
//! −σ_j on their centreplane mirrors j' (the antisymmetric images), for body
//! collocation points P_i and lid collocation points P_l (z = 0 inside):
//!
//! ```text
//! body:  π σ_i + Σ_j σ_j ∂/∂n_i ∫_j G(P_i, Q) − ∫_j' G(P_i, Q) ds = n_k,i
//! lid:   ∂/∂z Σ_j σ_j [∫_j G(P_l, Q) − ∫_j' G(P_l, Q) ds] = 0     (z → 0⁻)
//! ```
//!
//! with the deep-water pulsating source G = ln r + ln r₂ + R of the heave
//! problem (`super::green`), integrated by the same closed-form kernels
//! with the mirror halves weighted by −1 (`super::influence`'s `_signed`
//! rows: with weight +1 they are the heave rows bit for bit). Two
//! right-hand sides, k = 2 and k = 4, share one factorisation. At ω = ∞
//! (φ = 0 on z = 0) G = ln r − ln r₂, again with the antisymmetric mirror,
//! and no lid.
//!
//! **Why the lid also works here.** As for heave (`super::radiation`),
//! every source satisfies the free-surface and radiation conditions, so
//! the exterior field is the unique exterior solution whatever the lid
//! sources carry. Without a lid the discrete system fails where the
//! interior problem — Laplace inside the section, φ = 0 on the wetted
//! contour, K φ = φ_z on the interior waterplane — has an antisymmetric
//! eigenfunction: for a box of beam B and draft T,
//! φ = sin(nπ(y + B/2)/B) sinh(nπ(z + T)/B), which is odd in y for even
//! n, at K B/2 = (nπ/2) coth(nπT/B), n = 2, 4, … (the odd n are the heave
//! problem's). With the lid sources and φ_z = 0 on the lid a null field
//! would solve Laplace inside with φ = 0 on the contour and ∂φ/∂n = 0 on
//! the lid: only φ ≡ 0, whatever its symmetry. The half-lid condition is
//! the whole lid's: an odd φ has an odd φ_z, so φ_z = 0 on the starboard
//! half is φ_z = 0 on the port half too (on y = 0 both φ and φ_z vanish by
//! symmetry). So the same lid removes the antisymmetric irregular
//! frequencies (tests/sections/sway_roll.rs scans through n = 2 and 4).
//!
//! **Rank-one imaginary part.** Only the wave term 2πi e^{w̄} of R is
//! imaginary; over a panel j and its antisymmetric mirror
//!
//! ```text
//! Im [∫_j G − ∫_j' G] ds = 2π ∫_j e^{K(z+z_Q)} [cos K(y − y_Q) − cos K(y + y_Q)] ds
//!                        = 4π e^{Kz} sin(Ky) · u_j,   u_j = ∫_j e^{K z_Q} sin(K y_Q) ds
//! ```
//!
//! so the matrix is A_R + i c uᵀ with c_i = ∂/∂n [4π e^{Kz} sin Ky]
//! = 4πK e^{Kz}(n_y cos Ky + n_z sin Ky) on the body (4πK sin Ky on the
//! lid, z = 0), solved by one real LU and Sherman–Morrison
//! ([`crate::linalg::RankOneImaginaryLu`], as heave). The potential at the
//! body points is φ_i = Σ_j Re G_ij σ_j + i 4π e^{Kz_i} sin(Ky_i) Σ_j u_j σ_j.
//! A unit test checks the structure on the general complex rows to 1e-12.
//!
//! **Coefficients** of the whole section (both sides: φ_k n_j is even in
//! y for j, k ∈ {2, 4}, so twice the starboard half):
//! a_jk − i b_jk/ω = −ρ ∮ φ_k n_j dl (φ_k per unit velocity), midpoint
//! rule on the panels as heave. a₂₂ kg/m, a₂₄ = a₄₂ kg m/m, a₄₄ kg m²/m.
//!
//! **Far field.** For y → +∞ the wave term gives
//! φ_k → 2πi e^{Kz} e^{−iKy} C_k with C_k = Σ_j σ_j ∫_j e^{Kz_Q}
//! (e^{iKy_Q} − e^{−iKy_Q}) ds = 2i Σ_j σ_j u_j (and −C_k towards y → −∞).
//! A motion ξ_k e^{iωt} has potential iωξ_k φ_k and elevation
//! ζ = −(1/g) ∂Φ/∂t = K ξ_k φ_k on z = 0, so the radiated wave on the port
//! side (y → +∞) is A_k e^{i(ωt − Ky)} with A_k = 2πi K C_k = −4πK Σ σ_j u_j
//! per unit sway amplitude (m/m) or unit roll angle (m/rad); on the
//! starboard side −A_k e^{i(ωt + Ky)}. Energy: b_jk = ρ g² Re(A_j A_k*)/ω³
//! (both sides, the heave test's form).

use super::assembly::RowAssembly;
use super::geometry::{SectionMesh, SectionShape};
use super::influence::{logarithmic_row_signed_into, LogScratch, RowScratch, SourceSet};
use super::lid_block::LidLogBlock;
use super::panel::Panel;
use super::radiation::Frequency;
use super::solver::{MeshKey, MeshRequest, SectionSolver};
use crate::error::SectionError;
use crate::linalg::RankOneImaginaryLu;
use crate::simd::exp_mean;
use crate::water::Water;
use faer::Mat;
use num_complex::Complex64;

/// The source solution of a problem antisymmetric about y = 0 (mirror
/// density −σ) for several normal velocities on one factorisation.
#[derive(Debug, Clone)]
pub struct AntisymmetricSolution {
    /// K = ω²/g (None at infinite frequency).
    pub wavenumber: Option<f64>,
    /// Per right-hand side: source strengths, body panels then lid panels.
    pub sources: Vec<Vec<Complex64>>,
    /// Per right-hand side: φ at the body collocation points.
    pub potential: Vec<Vec<Complex64>>,
    /// u_j = ∫_j e^{Kz} sin(Ky) ds of every source panel (zero at ω = ∞).
    sine_moments: Vec<f64>,
}

impl AntisymmetricSolution {
    /// Solves with ∂φ/∂n = `normal_velocities[r][i]` at body collocation
    /// point i for each right-hand side r (and the lid condition on the
    /// lid, finite frequency only), deep water.
    ///
    /// Errors: [`SectionError::DeepWaterOnly`] in finite depth;
    /// [`SectionError::SingularSystem`] if the system cannot be solved; a
    /// right-hand side of the wrong length is a singular system too (no
    /// panic).
    pub fn new(
        mesh: &SectionMesh,
        frequency: Frequency,
        water: &Water,
        normal_velocities: &[Vec<Complex64>],
    ) -> Result<AntisymmetricSolution, SectionError> {
        Self::with_rankine(mesh, frequency, water, normal_velocities, None)
    }

    /// The same, reusing the antisymmetric logarithmic influences
    /// `rankine` of `mesh` (finite frequency; ignored at ω = ∞, where the
    /// free-surface image changes sign, and if made for another mesh size).
    pub fn with_rankine(
        mesh: &SectionMesh,
        frequency: Frequency,
        water: &Water,
        normal_velocities: &[Vec<Complex64>],
        rankine: Option<&AntisymmetricRankine>,
    ) -> Result<AntisymmetricSolution, SectionError> {
        if let Some(depth) = water.depth.metres() {
            return Err(SectionError::DeepWaterOnly {
                problem: "sway/roll (antisymmetric) radiation and diffraction",
                depth,
            });
        }
        let (k, omega_value) = match frequency {
            Frequency::Finite(omega) => (Some(omega * omega / water.gravity), omega),
            Frequency::Infinite => (None, f64::INFINITY),
        };
        let lid: &[Panel] = if k.is_some() { &mesh.lid } else { &[] };
        let nb = mesh.body.len();
        let n = nb + lid.len();
        let singular = SectionError::SingularSystem {
            omega: omega_value,
            panels: nb,
        };
        if normal_velocities.iter().any(|r| r.len() != nb) {
            return Err(singular);
        }
        let cached = rankine
            .filter(|_| k.is_some())
            .map(|r| r.entries.as_slice());
        let assembly = RowAssembly::antisymmetric(&mesh.body, lid, k, cached);
        debug_assert_eq!(assembly.mirror(), -1.0);
        let sources: Vec<&Panel> = mesh.body.iter().chain(lid).collect();
        let sine_moments = match k {
            Some(k) => sine_moments(k, &sources),
            None => vec![0.0; n],
        };
        let mut matrix = Mat::<f64>::zeros(n, n);
        let mut row_factors = vec![0.0; n];
        let mut potential = vec![0.0; nb * n];
        let mut potential_factors = vec![0.0; nb];
        let mut scratch = RowScratch::default();
        let (mut gradient, mut value) = (Vec::with_capacity(n), Vec::with_capacity(n));
        let mut log_row = Vec::with_capacity(n);
        for (i, collocation) in sources.iter().enumerate() {
            let p = collocation.midpoint();
            let on_body = i < nb;
            let direction = if on_body {
                collocation.normal()
            } else {
                [0.0, 1.0]
            };
            gradient.clear();
            value.clear();
            let field = assembly.wave_part(
                i,
                p,
                direction,
                &mut scratch,
                &mut gradient,
                on_body.then_some(&mut value),
            );
            let logs = assembly.logarithmic_part(i, p, &mut scratch.log, &mut log_row);
            for (j, (g, log)) in gradient.iter().zip(logs).enumerate() {
                matrix[(i, j)] = g + direction[0] * log[1] + direction[1] * log[2];
            }
            if on_body {
                let row = &mut potential[i * n..(i + 1) * n];
                for ((out, v), log) in row.iter_mut().zip(&value).zip(logs) {
                    *out = v + log[0];
                }
            }
            if let (Some(k), Some(field)) = (k, field) {
                let four_pi = 4.0 * std::f64::consts::PI;
                // field = e^{K(z + iy)}: e^{Kz} cos Ky = re, e^{Kz} sin Ky = im.
                row_factors[i] = if on_body {
                    four_pi * k * (direction[0] * field.re + direction[1] * field.im)
                } else {
                    four_pi * k * field.im
                };
                if on_body {
                    potential_factors[i] = four_pi * field.im;
                }
            }
        }
        let lu = RankOneImaginaryLu::new(matrix, &row_factors, &sine_moments);
        let mut all_sources = Vec::with_capacity(normal_velocities.len());
        let mut all_potentials = Vec::with_capacity(normal_velocities.len());
        let mut rhs = vec![Complex64::new(0.0, 0.0); n];
        for velocity in normal_velocities {
            rhs[..nb].copy_from_slice(velocity);
            let sigma = lu.solve(&rhs).ok_or(singular.clone())?;
            let moment: Complex64 = sine_moments.iter().zip(&sigma).map(|(u, s)| u * s).sum();
            let phi: Vec<Complex64> = potential
                .chunks_exact(n)
                .zip(&potential_factors)
                .map(|(row, &factor)| {
                    let real: Complex64 = row.iter().zip(&sigma).map(|(g, s)| g * s).sum();
                    real + Complex64::new(0.0, factor) * moment
                })
                .collect();
            all_sources.push(sigma);
            all_potentials.push(phi);
        }
        Ok(AntisymmetricSolution {
            wavenumber: k,
            sources: all_sources,
            potential: all_potentials,
            sine_moments,
        })
    }

    /// C of right-hand side `r` in the far field φ → 2πi e^{Kz} e^{−iKy} C
    /// for y → +∞ (−C towards y → −∞): C = 2i Σ_j σ_j u_j (module doc);
    /// zero at ω = ∞.
    pub fn far_field(&self, r: usize) -> Complex64 {
        let sum: Complex64 = self.sources[r]
            .iter()
            .zip(&self.sine_moments)
            .map(|(s, u)| s * u)
            .sum();
        Complex64::new(0.0, 2.0) * sum
    }

    /// The radiated wave A on the port side (y → +∞, ζ → A e^{i(ωt − Ky)})
    /// per unit amplitude of the motion whose normal velocity right-hand
    /// side `r` is: A = 2πi K C (module doc); zero at ω = ∞.
    pub fn wave_amplitude(&self, r: usize) -> Complex64 {
        self.wavenumber.map_or(Complex64::new(0.0, 0.0), |k| {
            Complex64::new(0.0, 2.0 * std::f64::consts::PI * k) * self.far_field(r)
        })
    }
}

/// The frequency-independent part of the finite-frequency antisymmetric
/// influence matrix of one mesh: ∫ (ln r + ln r₂) over every source panel
/// (body, then lid) minus the same over its mirror, value, ∂/∂y, ∂/∂z
/// from every collocation point (the antisymmetric counterpart of
/// [`super::radiation::RankineInfluence`]; a quarter to a third of a
/// solve, computed once per mesh).
#[derive(Debug, Clone, PartialEq)]
pub struct AntisymmetricRankine {
    /// Row-major (collocation i, source j); on a lid row of equal lid
    /// panels the body sources' entries are zero (their ∂/∂z vanishes on
    /// z = 0, the only part a lid row uses).
    entries: Vec<[f64; 3]>,
}

impl AntisymmetricRankine {
    /// The antisymmetric logarithmic influences of `mesh` (body and lid).
    pub fn new(mesh: &SectionMesh) -> AntisymmetricRankine {
        let sources: Vec<&Panel> = mesh.body.iter().chain(&mesh.lid).collect();
        let source_set = SourceSet::new(&sources);
        let nb = mesh.body.len();
        let mut entries = Vec::with_capacity(sources.len() * sources.len());
        let mut scratch = LogScratch::default();
        let block = LidLogBlock::new(&mesh.lid);
        for (i, c) in sources.iter().enumerate() {
            match &block {
                Some(block) if i >= nb => {
                    entries.extend(std::iter::repeat_n([0.0; 3], nb));
                    block.extend_row_signed(i - nb, -1.0, &mut entries);
                }
                _ => logarithmic_row_signed_into(
                    true,
                    -1.0,
                    c.midpoint(),
                    &source_set,
                    Some(i),
                    &mut scratch,
                    &mut entries,
                ),
            }
        }
        AntisymmetricRankine { entries }
    }
}

/// The antisymmetric logarithmic influences of the meshes of one section
/// shape, shared by every frequency (and thread) using the same mesh,
/// keyed by [`MeshKey`] (as [`super::solver::RankineCache`]).
#[derive(Debug, Default)]
pub struct AntisymmetricRankineCache {
    entries: std::sync::Mutex<Vec<(MeshKey, std::sync::Arc<AntisymmetricRankine>)>>,
}

impl AntisymmetricRankineCache {
    fn lock(
        &self,
    ) -> std::sync::MutexGuard<'_, Vec<(MeshKey, std::sync::Arc<AntisymmetricRankine>)>> {
        // A poisoned lock only means another thread panicked mid-insert of
        // a complete entry; the list itself is always consistent.
        self.entries.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The influences of `mesh` (whose key is `key`), computed on first
    /// request.
    pub fn get(&self, key: MeshKey, mesh: &SectionMesh) -> std::sync::Arc<AntisymmetricRankine> {
        if let Some((_, r)) = self.lock().iter().find(|(k, _)| *k == key) {
            return r.clone();
        }
        // Computed outside the lock; a concurrent duplicate is identical.
        let r = std::sync::Arc::new(AntisymmetricRankine::new(mesh));
        let mut entries = self.lock();
        if let Some((_, existing)) = entries.iter().find(|(k, _)| *k == key) {
            return existing.clone();
        }
        entries.push((key, r.clone()));
        r
    }
}

/// u_j = ∫_j e^{Kz} sin(Ky) ds of every panel, exact: Im of
/// L (e^{w_b} − e^{w_a})/(w_b − w_a), w = K(z + iy)
/// ([`crate::simd::exp_mean`]). The columns of the rank-one imaginary part
/// and the far field (module doc).
pub fn sine_moments(k: f64, panels: &[&Panel]) -> Vec<f64> {
    panels
        .iter()
        .map(|panel| {
            let w = |q: [f64; 2]| Complex64::new(k * q[1], k * q[0]);
            let (wa, wb) = (w(panel.a), w(panel.b));
            (panel.length() * exp_mean(wb - wa, wa.exp(), wb.exp())).im
        })
        .collect()
}

/// The normal velocities n₂ = n_y (sway) and n₄ = y n_z − z n_y (roll
/// about the origin) at the body collocation points of `mesh`.
pub fn sway_roll_normal_velocities(mesh: &SectionMesh) -> [Vec<Complex64>; 2] {
    let sway = mesh
        .body
        .iter()
        .map(|p| Complex64::new(p.normal()[0], 0.0))
        .collect();
    let roll = mesh
        .body
        .iter()
        .map(|p| Complex64::new(roll_normal(p), 0.0))
        .collect();
    [sway, roll]
}

/// n₄ = y n_z − z n_y at the midpoint of `panel`.
pub fn roll_normal(panel: &Panel) -> f64 {
    let ([y, z], [ny, nz]) = (panel.midpoint(), panel.normal());
    y * nz - z * ny
}

/// A 2 × 2 matrix of the sway–roll modes: entry (j, k), j, k ∈ {2, 4}.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SwayRollMatrix {
    /// (2, 2): sway force per unit sway.
    pub m22: f64,
    /// (2, 4): sway force per unit roll.
    pub m24: f64,
    /// (4, 2): roll moment per unit sway.
    pub m42: f64,
    /// (4, 4): roll moment per unit roll.
    pub m44: f64,
}

impl SwayRollMatrix {
    /// The matrix from entries indexed 0 = sway, 1 = roll.
    pub fn from_array(m: [[f64; 2]; 2]) -> SwayRollMatrix {
        SwayRollMatrix {
            m22: m[0][0],
            m24: m[0][1],
            m42: m[1][0],
            m44: m[1][1],
        }
    }

    /// Entries indexed 0 = sway, 1 = roll.
    pub fn to_array(self) -> [[f64; 2]; 2] {
        [[self.m22, self.m24], [self.m42, self.m44]]
    }
}

impl std::ops::Mul<f64> for SwayRollMatrix {
    type Output = SwayRollMatrix;
    fn mul(self, s: f64) -> SwayRollMatrix {
        SwayRollMatrix::from_array(self.to_array().map(|r| r.map(|x| x * s)))
    }
}

impl std::ops::Add for SwayRollMatrix {
    type Output = SwayRollMatrix;
    fn add(self, o: SwayRollMatrix) -> SwayRollMatrix {
        let (a, b) = (self.to_array(), o.to_array());
        SwayRollMatrix::from_array([0, 1].map(|j| [0, 1].map(|k| a[j][k] + b[j][k])))
    }
}

/// Sway and roll radiation of one section on one mesh (deep water).
#[derive(Debug, Clone)]
pub struct SwayRollRadiation {
    /// Frequency solved for.
    pub frequency: Frequency,
    /// Source strengths per mode [sway, roll]: body panels, then lid.
    pub sources: [Vec<Complex64>; 2],
    /// φ₂ (per unit sway velocity) and φ₄ (per unit roll angular
    /// velocity) at the body collocation points, starboard half.
    pub potential: [Vec<Complex64>; 2],
    /// a_jk: a22 kg/m, a24 = a42 kg m/m, a44 kg m²/m.
    pub added_mass: SwayRollMatrix,
    /// b_jk from the pressure integral (0 at ω = ∞), same units per s.
    pub damping: SwayRollMatrix,
    /// Port-side radiated wave A_k per unit sway amplitude (m/m) and per
    /// unit roll angle (m/rad), [sway, roll], complex, ζ → A e^{i(ωt − Ky)}
    /// for y → +∞ (−A e^{i(ωt + Ky)} for y → −∞); 0 at ω = ∞.
    pub wave_amplitude: [Complex64; 2],
}

impl SwayRollRadiation {
    /// Solves sway and roll on `mesh` (lid panels used at finite frequency
    /// only). Deep water only ([`SectionError::DeepWaterOnly`]).
    pub fn new(
        mesh: &SectionMesh,
        frequency: Frequency,
        water: &Water,
    ) -> Result<SwayRollRadiation, SectionError> {
        Self::with_rankine(mesh, frequency, water, None)
    }

    /// The same, reusing the antisymmetric logarithmic influences of
    /// `mesh` (`rankine`, finite frequency only).
    pub fn with_rankine(
        mesh: &SectionMesh,
        frequency: Frequency,
        water: &Water,
        rankine: Option<&AntisymmetricRankine>,
    ) -> Result<SwayRollRadiation, SectionError> {
        let [sway, roll] = sway_roll_normal_velocities(mesh);
        let solution =
            AntisymmetricSolution::with_rankine(mesh, frequency, water, &[sway, roll], rankine)?;
        // −2ρ Σ φ_k n_j L (both sides), a − i b/ω.
        let normals: Vec<[f64; 2]> = mesh
            .body
            .iter()
            .map(|p| [p.normal()[0] * p.length(), roll_normal(p) * p.length()])
            .collect();
        let mut coefficient = [[Complex64::new(0.0, 0.0); 2]; 2];
        for (j, row) in coefficient.iter_mut().enumerate() {
            for (k, c) in row.iter_mut().enumerate() {
                let integral: Complex64 = solution.potential[k]
                    .iter()
                    .zip(&normals)
                    .map(|(phi, n)| phi * n[j])
                    .sum();
                *c = -2.0 * water.density * integral;
            }
        }
        let omega = match frequency {
            Frequency::Finite(omega) => Some(omega),
            Frequency::Infinite => None,
        };
        let added_mass = SwayRollMatrix::from_array(coefficient.map(|r| r.map(|c| c.re)));
        let damping = SwayRollMatrix::from_array(
            coefficient.map(|r| r.map(|c| omega.map_or(0.0, |w| -w * c.im))),
        );
        let wave_amplitude = [solution.wave_amplitude(0), solution.wave_amplitude(1)];
        let mut sources = solution.sources.into_iter();
        let mut potential = solution.potential.into_iter();
        let mut next = || -> Result<[Vec<Complex64>; 2], SectionError> {
            match (sources.next(), potential.next()) {
                (Some(s), Some(p)) => Ok([s, p]),
                _ => Err(SectionError::SingularSystem {
                    omega: omega.unwrap_or(f64::INFINITY),
                    panels: mesh.body.len(),
                }),
            }
        };
        let [sway_sources, sway_potential] = next()?;
        let [roll_sources, roll_potential] = next()?;
        Ok(SwayRollRadiation {
            frequency,
            sources: [sway_sources, roll_sources],
            potential: [sway_potential, roll_potential],
            added_mass,
            damping,
            wave_amplitude,
        })
    }

    /// Damping from the far field, b_jk = ρ g² Re(A_j A_k*)/ω³ (both sides;
    /// 0 at ω = ∞): the energy check of [`SwayRollRadiation::damping`].
    pub fn far_field_damping(&self, water: &Water) -> SwayRollMatrix {
        let Frequency::Finite(omega) = self.frequency else {
            return SwayRollMatrix::default();
        };
        let a = self.wave_amplitude;
        let scale = water.density * water.gravity * water.gravity / omega.powi(3);
        SwayRollMatrix::from_array([0, 1].map(|j| [0, 1].map(|k| scale * (a[j] * a[k].conj()).re)))
    }
}

/// Sway–roll coefficients of one section at one frequency (Richardson
/// extrapolated by [`SectionSolver::sway_roll`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SwayRollCoefficients {
    /// a_jk (a22 kg/m, a24 = a42 kg m/m, a44 kg m²/m).
    pub added_mass: SwayRollMatrix,
    /// b_jk (the same per s; 0 at ω = ∞).
    pub damping: SwayRollMatrix,
    /// |A_k| of the radiated wave, each side, per unit sway amplitude and
    /// per unit roll angle, [sway, roll].
    pub wave_amplitude_ratio: [f64; 2],
}

/// The sway–roll solutions of one section at one frequency on the
/// Richardson pair of meshes of [`SectionSolver::mesh_request`].
#[derive(Debug, Clone)]
pub struct SwayRollSolution {
    /// Fine mesh and its solution.
    pub fine: (SwayRollRadiation, SectionMesh),
    /// Coarse mesh and its solution (None without extrapolation).
    pub coarse: Option<(SwayRollRadiation, SectionMesh)>,
    /// The request that built both meshes (the heave problem's).
    pub request: MeshRequest,
}

impl SwayRollSolution {
    /// Σ w X(mesh) with the Richardson weights 2 (fine) and −1 (coarse),
    /// or X(fine) without extrapolation (as
    /// [`super::solver::SectionSolution::combine`]).
    pub fn combine<T>(&self, mut f: impl FnMut(&SwayRollRadiation, &SectionMesh) -> T) -> T
    where
        T: std::ops::Mul<f64, Output = T> + std::ops::Add<Output = T>,
    {
        let fine = f(&self.fine.0, &self.fine.1);
        match &self.coarse {
            Some((r, m)) => fine * 2.0 + f(r, m) * -1.0,
            None => fine,
        }
    }

    /// The extrapolated coefficients; b22, b44 and |A| clamped ≥ 0 (energy
    /// conservation, as the heave coefficients).
    pub fn coefficients(&self) -> SwayRollCoefficients {
        let mut damping = self.combine(|r, _| r.damping);
        damping.m22 = damping.m22.max(0.0);
        damping.m44 = damping.m44.max(0.0);
        let sway = self.combine(|r, _| r.wave_amplitude[0].norm());
        let roll = self.combine(|r, _| r.wave_amplitude[1].norm());
        SwayRollCoefficients {
            added_mass: self.combine(|r, _| r.added_mass),
            damping,
            wave_amplitude_ratio: [sway.max(0.0), roll.max(0.0)],
        }
    }
}

impl SectionSolver {
    /// Sway–roll coefficients of `shape` at `frequency` with the heave
    /// problem's numerics (the same nested meshes, lid and Richardson
    /// step; docs/theory.md §4.8, §11). Deep water only.
    pub fn sway_roll(
        &self,
        shape: &SectionShape,
        frequency: Frequency,
        water: &Water,
    ) -> Result<SwayRollCoefficients, SectionError> {
        Ok(self
            .sway_roll_solutions(shape, frequency, water)?
            .coefficients())
    }

    /// The sway–roll solutions on the coarse and fine meshes (kept for the
    /// contour potentials of the Haskind excitation).
    pub fn sway_roll_solutions(
        &self,
        shape: &SectionShape,
        frequency: Frequency,
        water: &Water,
    ) -> Result<SwayRollSolution, SectionError> {
        self.sway_roll_solutions_cached(shape, frequency, water, None)
    }

    /// [`SectionSolver::sway_roll_solutions`] reusing the antisymmetric
    /// logarithmic influences of meshes already met for the same shape
    /// (`cache`; one cache per shape, as [`super::solver::RankineCache`]).
    pub fn sway_roll_solutions_cached(
        &self,
        shape: &SectionShape,
        frequency: Frequency,
        water: &Water,
        cache: Option<&AntisymmetricRankineCache>,
    ) -> Result<SwayRollSolution, SectionError> {
        let request = self.mesh_request(shape, frequency, water);
        let coarse_mesh = self.mesh_of(shape, request);
        let fine_mesh = coarse_mesh.refined();
        let finite = matches!(frequency, Frequency::Finite(_));
        let logs =
            |key: MeshKey, mesh: &SectionMesh| cache.filter(|_| finite).map(|c| c.get(key, mesh));
        let fine_logs = logs(MeshKey::fine(request), &fine_mesh);
        let fine =
            SwayRollRadiation::with_rankine(&fine_mesh, frequency, water, fine_logs.as_deref())?;
        let coarse = if self.extrapolate {
            let coarse_logs = logs(MeshKey::coarse(request), &coarse_mesh);
            Some((
                SwayRollRadiation::with_rankine(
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
        Ok(SwayRollSolution {
            fine: (fine, fine_mesh),
            coarse,
            request,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sections::geometry::SectionShape;
    use crate::sections::influence::{field_factor, influence_row_signed, Influence};
    use crate::sections::lewis::LewisForm;

    /// The imaginary part of every antisymmetric influence entry is c_i u_j
    /// (the rank-one structure of the module doc): Lewis form B/T 3.5,
    /// σ 0.95, body and lid rows, K B/2 from 0.05 to 12, on the general
    /// complex rows with mirror weight −1; 1e-12 of the row's largest
    /// entry (rounding of the end differences, as the heave test).
    #[test]
    fn imaginary_part_of_the_antisymmetric_matrix_is_rank_one() {
        let form = LewisForm::fit(3.5, 1.0, 0.95).expect("Lewis form");
        let mesh = SectionShape::new(form.contour(32)).mesh(24, 8);
        let sources: Vec<&Panel> = mesh.body.iter().chain(&mesh.lid).collect();
        let nb = mesh.body.len();
        for kb2 in [0.05, 1.0, 2.2, 6.0, 12.0] {
            let k = kb2 / 1.75;
            let u = sine_moments(k, &sources);
            for (i, c) in sources.iter().enumerate() {
                let (p, normal) = (c.midpoint(), c.normal());
                let on_body = i < nb;
                let row = influence_row_signed(Some(k), -1.0, p, &sources, Some(i));
                let entry = |inf: &Influence| {
                    if on_body {
                        inf.d_dy * normal[0] + inf.d_dz * normal[1]
                    } else {
                        inf.d_dz
                    }
                };
                let scale = row.iter().map(|inf| entry(inf).norm()).fold(0.0, f64::max);
                let field = field_factor(k, p);
                let four_pi = 4.0 * std::f64::consts::PI;
                let factor = if on_body {
                    four_pi * k * (normal[0] * field.re + normal[1] * field.im)
                } else {
                    four_pi * k * field.im
                };
                for (j, inf) in row.iter().enumerate() {
                    let gap = (entry(inf).im - factor * u[j]).abs();
                    assert!(gap < 1e-12 * scale, "KB/2 {kb2}, row {i}, col {j}: {gap}");
                    let gap = (inf.value.im - four_pi * field.im * u[j]).abs();
                    assert!(gap < 1e-12 * scale.max(1.0), "value {i} {j}: {gap}");
                }
            }
        }
    }

    /// The cached antisymmetric logarithms give the same solution, bit for
    /// bit, as the rows computed in each solve.
    #[test]
    fn cached_logarithms_give_the_same_solution() {
        let form = LewisForm::fit(3.5, 1.0, 0.95).expect("Lewis form");
        let mesh = SectionShape::new(form.contour(32)).mesh(24, 8);
        let water = Water::deep(1000.0, 9.81);
        let rankine = AntisymmetricRankine::new(&mesh);
        for f in [Frequency::Finite(1.3), Frequency::Infinite] {
            let plain = SwayRollRadiation::new(&mesh, f, &water).expect("solves");
            let cached =
                SwayRollRadiation::with_rankine(&mesh, f, &water, Some(&rankine)).expect("solves");
            assert_eq!(plain.added_mass, cached.added_mass);
            assert_eq!(plain.damping, cached.damping);
            assert_eq!(plain.potential, cached.potential);
        }
    }

    /// The assembled real matrix rows (fast kernels, lid blocks) equal the
    /// real parts of the general signed rows to 1e-12 of the row scale:
    /// the solver's potential against Σ_j G_ij σ_j from the general rows.
    #[test]
    fn solved_potential_matches_the_general_rows() {
        let form = LewisForm::fit(3.5, 1.0, 0.95).expect("Lewis form");
        let mesh = SectionShape::new(form.contour(32)).mesh(24, 8);
        let water = Water::deep(1000.0, 9.81);
        for omega in [0.5, 2.0, 4.0] {
            let r =
                SwayRollRadiation::new(&mesh, Frequency::Finite(omega), &water).expect("solves");
            let k = omega * omega / water.gravity;
            let sources: Vec<&Panel> = mesh.body.iter().chain(&mesh.lid).collect();
            for (i, c) in mesh.body.iter().enumerate() {
                let row = influence_row_signed(Some(k), -1.0, c.midpoint(), &sources, Some(i));
                for mode in 0..2 {
                    let phi: Complex64 = row
                        .iter()
                        .zip(&r.sources[mode])
                        .map(|(g, s)| g.value * s)
                        .sum();
                    let dphi: Complex64 = row
                        .iter()
                        .zip(&r.sources[mode])
                        .map(|(g, s)| (g.d_dy * c.normal()[0] + g.d_dz * c.normal()[1]) * s)
                        .sum();
                    let n = [c.normal()[0], roll_normal(c)][mode];
                    let scale = r.potential[mode]
                        .iter()
                        .map(|p| p.norm())
                        .fold(0.0, f64::max);
                    assert!((phi - r.potential[mode][i]).norm() < 1e-10 * scale);
                    assert!((dphi - n).norm() < 1e-10, "{dphi} vs {n}");
                }
            }
            for (l, c) in mesh.lid.iter().enumerate() {
                let i = mesh.body.len() + l;
                let row = influence_row_signed(Some(k), -1.0, c.midpoint(), &sources, Some(i));
                for mode in 0..2 {
                    let dz: Complex64 = row
                        .iter()
                        .zip(&r.sources[mode])
                        .map(|(g, s)| g.d_dz * s)
                        .sum();
                    assert!(dz.norm() < 1e-10, "lid {l}: {dz}");
                }
            }
        }
    }
}
