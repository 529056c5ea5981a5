//! Heave radiation of a symmetric section by the close-fit pulsating-source
//! method (Frank 1967; docs/theory.md §4.2), in deep water or in finite
//! depth (the source of `finite_depth`, docs/theory.md §4.13), with
//! irregular-frequency removal by an interior free-surface lid and
//! port–starboard symmetry (sources σ_j on the starboard panels and,
//! equal, on their mirror images).
//!
//! Equations, for body collocation points P_i (normal n into the fluid) and
//! lid collocation points P_l (z = 0 inside the section):
//!
//! ```text
//! body:  π σ_i + Σ_j σ_j ∂/∂n_i ∫_{j ∪ j'} G(P_i, Q) ds = n_z,i
//! lid:   ∂/∂z Σ_j σ_j ∫_{j ∪ j'} G(P_l, Q) ds = 0     (from below, z → 0⁻)
//! ```
//!
//! The sum runs over body and lid sources. Why the lid works: every source
//! satisfies the free-surface, radiation and depth conditions, so the
//! exterior field is the unique exterior solution whatever the lid sources
//! are. Without the lid, a source density whose exterior field vanishes
//! exists exactly when the interior problem (Laplace, φ = 0 on the wetted
//! contour by continuity, K φ = φ_z on the waterplane) has an eigenvalue:
//! the irregular frequencies (for a box, K B/2 = (nπ/2) coth(nπT/B), odd n
//! for the symmetric heave problem).
//! With lid sources and the interior rigid-lid condition φ_z = 0, such a
//! null field would solve Laplace with φ = 0 on the contour and ∂φ/∂n = 0
//! on the lid, which has only the trivial solution; so the discrete system
//! is regular at every frequency. (The tempting lid condition φ = 0 is
//! wrong for a source layer: its potential is continuous, so it would force
//! φ = 0 at the waterline point of the exterior field too.)
//!
//! G = ln r + ln r₂ + R (`super::green`): the logarithms and the
//! remainder R = 2 ln K − 2 Re[e^w E1(w) + ln w] + 2πi e^{w̄} are all
//! integrated in closed form from panel-end values (`super::influence`).
//! At infinite frequency (rigid lid, φ = 0 on z = 0) G = ln r − ln r₂,
//! integrated exactly; no irregular frequencies exist there.
//!
//! **The solve.** Only the wave term 2πi e^{w̄} of R is imaginary, and
//! over a source panel j and its mirror j' its imaginary part separates:
//!
//! ```text
//! Im ∫_{j ∪ j'} G(P, Q) ds = 2π ∫_j e^{K(z+z_Q)} [cos K(y−y_Q) + cos K(y+y_Q)] ds
//!                          = 4π e^{Kz} cos(Ky) · v_j,   v_j = ∫_j e^{K z_Q} cos(K y_Q) ds
//! ```
//!
//! so the influence matrix is A_R + i c vᵀ with A_R real and c_i the
//! normal (body) or vertical (lid) derivative of 4π e^{Kz} cos(Ky) at
//! P_i. It is solved by one real LU and the Sherman–Morrison formula
//! ([`crate::linalg::RankOneImaginaryLu`]: half the time of the complex
//! LU on the 48 unknowns of the benchmark section), and the same v_j give
//! the far field, C = 2 Σ σ_j v_j. A unit test checks the structure on
//! the assembled rows to 1e-12. The potential at the body points follows
//! the same way, φ_i = Σ_j Re G_ij σ_j + i c'_i Σ_j v_j σ_j with
//! c'_i = 4π e^{Kz} cos(Ky), so the rows are assembled from their real
//! parts only (`super::influence::wave_matrix_row_into`).
//!
//! **Finite depth.** The source is the deep one of the same K = ω²/g plus
//! the bottom's image and a smooth remainder, ln r_b + D, whose panel
//! integrals are added to the real rows (`add_depth_correction`); the
//! imaginary part is again rank one, 2N₀ f(z) cos(k₀y) v̂_j with the depth
//! factor f and the propagating factor N₀ (2π in deep water), so the same
//! solve applies. The lid needs no change: every source satisfies the
//! bottom condition too, and the interior problem does not see the bottom.
//!
//! Force for heave ζ e^{iωt}: the potential is iωζ φ, the pressure
//! ρω²ζφ, so a − i b/ω = −ρ ∮ φ n_z dl (docs/theory.md §4.1). The far field
//! φ → 2πi e^{Kz} e^{−iK|y|} C gives the radiated wave amplitude per unit
//! heave amplitude on each side, |A_w| = K |2π C|.

use super::assembly::{lid_logarithmic_row, RowAssembly};
use super::finite_depth::{bottom_images, CollocationPoint, DepthCorrection, Influences, Reach};
use super::geometry::SectionMesh;
use super::influence::{influence_row, logarithmic_row_into, LogScratch, RowScratch, SourceSet};
use super::lid_block::LidLogBlock;
use super::panel::Panel;
use crate::error::SectionError;
use crate::linalg::RankOneImaginaryLu;
use crate::simd::exp_mean;
use crate::water::Water;
use faer::Mat;
use num_complex::Complex64;

/// Frequency of a radiation problem.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Frequency {
    /// Finite ω, rad/s (> 0).
    Finite(f64),
    /// ω → ∞: rigid lid, φ = 0 on z = 0.
    Infinite,
}

/// Solution of one heave radiation problem on one mesh.
#[derive(Debug, Clone)]
pub struct HeaveRadiation {
    /// Frequency solved for.
    pub frequency: Frequency,
    /// Source strengths: body panels, then lid panels.
    pub sources: Vec<Complex64>,
    /// Radiation potential φ (per unit heave velocity) at the body
    /// collocation points.
    pub potential: Vec<Complex64>,
    /// a(ω), kg/m.
    pub added_mass: f64,
    /// b(ω) from the pressure integral, kg/(m s).
    pub damping: f64,
    /// |A_w| per unit heave amplitude, each side (far field; 0 at ω = ∞).
    pub wave_amplitude_ratio: f64,
}

impl HeaveRadiation {
    /// Solves on `mesh` (lid panels are used at finite frequency only).
    pub fn new(
        mesh: &SectionMesh,
        frequency: Frequency,
        water: &Water,
    ) -> Result<HeaveRadiation, SectionError> {
        Self::with_rankine(mesh, frequency, water, None)
    }

    /// The same, with the frequency-independent logarithmic influences of
    /// `mesh` already computed (`rankine`, finite frequency only).
    pub fn with_rankine(
        mesh: &SectionMesh,
        frequency: Frequency,
        water: &Water,
        rankine: Option<&RankineInfluence>,
    ) -> Result<HeaveRadiation, SectionError> {
        let solution = SymmetricSolution::with_rankine(
            mesh,
            frequency,
            water,
            |p| Complex64::new(p.normal()[1], 0.0),
            rankine,
        )?;
        let k = solution.wavenumber;
        let force: Complex64 = mesh
            .body
            .iter()
            .zip(&solution.potential)
            .map(|(p, f)| f * p.normal()[1] * p.length())
            .sum();
        let coefficient = -2.0 * water.density * force; // a − i b/ω (both sides)
        let (damping, wave_amplitude_ratio) = match (frequency, k) {
            (Frequency::Finite(omega), Some(_)) => {
                (-omega * coefficient.im, solution.wave_amplitude())
            }
            _ => (0.0, 0.0),
        };
        Ok(HeaveRadiation {
            frequency,
            sources: solution.sources,
            potential: solution.potential,
            added_mass: coefficient.re,
            damping,
            wave_amplitude_ratio,
        })
    }
}

/// The source solution of a problem symmetric about y = 0 with a given
/// normal velocity ∂φ/∂n on the body.
#[derive(Debug, Clone)]
pub struct SymmetricSolution {
    /// K = ω²/g (None at infinite frequency).
    pub wavenumber: Option<f64>,
    /// Source strengths: body panels, then lid panels.
    pub sources: Vec<Complex64>,
    /// φ at the body collocation points.
    pub potential: Vec<Complex64>,
    /// The panel moments v_j of [`wave_moments`] (zero at ω = ∞); in
    /// finite depth v̂_j of [`DepthCorrection::wave_moments`].
    wave_moments: Vec<f64>,
    /// N₀ of the far field φ → i N₀ f(z) e^{−ik₀|y|} C (2π in deep
    /// water), C of [`SymmetricSolution::far_field`].
    propagating_factor: f64,
}

impl SymmetricSolution {
    /// Solves with ∂φ/∂n = `normal_velocity(panel)` at each body
    /// collocation point (and the lid condition on the lid).
    pub fn new(
        mesh: &SectionMesh,
        frequency: Frequency,
        water: &Water,
        normal_velocity: impl Fn(&Panel) -> Complex64,
    ) -> Result<SymmetricSolution, SectionError> {
        Self::with_rankine(mesh, frequency, water, normal_velocity, None)
    }

    /// The same, reusing the logarithmic influences `rankine` of `mesh`
    /// (ignored at infinite frequency, where the image sign differs).
    pub fn with_rankine(
        mesh: &SectionMesh,
        frequency: Frequency,
        water: &Water,
        normal_velocity: impl Fn(&Panel) -> Complex64,
        rankine: Option<&RankineInfluence>,
    ) -> Result<SymmetricSolution, SectionError> {
        // K = ω²/g, the deep-water source's wave number (also in finite
        // depth, where the correction adds the bottom: `finite_depth`).
        let k = match frequency {
            Frequency::Finite(omega) => Some(omega * omega / water.gravity),
            Frequency::Infinite => None,
        };
        let lid: &[Panel] = if k.is_some() { &mesh.lid } else { &[] };
        let nb = mesh.body.len();
        let n = nb + lid.len();
        let depth = water.depth.metres().map(|h| {
            let sources: Vec<&Panel> = mesh.body.iter().chain(lid).collect();
            DepthCorrection::new(k, h, Reach::of_panels(&sources))
        });
        let assembly = RowAssembly::new(&mesh.body, lid, k, rankine.map(|r| r.entries.as_slice()));
        let mut matrix = Mat::<f64>::zeros(n, n);
        let mut row_factors = vec![0.0; n];
        // Re G_ij at the body collocation points (Im G_ij = c'_i v_j, the
        // rank-one part: [`potential_factor`]).
        let mut potential = vec![0.0; nb * n];
        let mut potential_factors = vec![0.0; nb];
        let mut rhs = vec![Complex64::new(0.0, 0.0); n];
        let column_factors = assembly.column_factors();
        let mut scratch = RowScratch::default();
        let (mut gradient, mut value) = (Vec::with_capacity(n), Vec::with_capacity(n));
        let mut log_row = Vec::with_capacity(n);
        for (i, collocation) in mesh.body.iter().chain(lid).enumerate() {
            let p = collocation.midpoint();
            let on_body = i < nb;
            // Body rows: the normal derivative and the potential; lid
            // rows: ∂/∂z.
            let direction = if on_body {
                collocation.normal()
            } else {
                [0.0, 1.0]
            };
            if on_body {
                rhs[i] = normal_velocity(collocation);
            }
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
                row_factors[i] = wave_row_factor(k, field, on_body.then_some(direction));
                if on_body {
                    potential_factors[i] = potential_factor(field);
                }
            }
        }
        let mut column_factors = column_factors;
        let mut propagating_factor = 2.0 * std::f64::consts::PI;
        if let Some(correction) = &depth {
            add_depth_correction(
                correction,
                mesh,
                lid,
                &mut matrix,
                &mut potential,
                [
                    &mut row_factors,
                    &mut potential_factors,
                    &mut column_factors,
                ],
                rankine.and_then(|r| r.bottom.as_ref()),
            );
            propagating_factor = correction.propagating_factor();
        }
        let omega_value = match frequency {
            Frequency::Finite(w) => w,
            Frequency::Infinite => f64::INFINITY,
        };
        let sigma = RankOneImaginaryLu::new(matrix, &row_factors, &column_factors)
            .solve(&rhs)
            .ok_or(SectionError::SingularSystem {
                omega: omega_value,
                panels: nb,
            })?;
        // φ_i = Σ_j Re G_ij σ_j + i c'_i Σ_j v_j σ_j.
        let moment: Complex64 = column_factors.iter().zip(&sigma).map(|(v, s)| v * s).sum();
        let phi: Vec<Complex64> = potential
            .chunks_exact(n)
            .zip(&potential_factors)
            .map(|(row, &factor)| {
                let real: Complex64 = row.iter().zip(&sigma).map(|(g, s)| g * s).sum();
                real + Complex64::new(0.0, factor) * moment
            })
            .collect();
        Ok(SymmetricSolution {
            wavenumber: k,
            sources: sigma,
            potential: phi,
            wave_moments: column_factors,
            propagating_factor,
        })
    }

    /// |A_w| of the radiated wave on each side per unit amplitude of the
    /// motion whose normal velocity was solved for: K N₀ |C| (N₀ = 2π in
    /// deep water; [`DepthCorrection::propagating_factor`]); 0 at ω = ∞.
    pub fn wave_amplitude(&self) -> f64 {
        self.wavenumber.map_or(0.0, |k| {
            k * self.propagating_factor * self.far_field().norm()
        })
    }

    /// C of the far field φ → 2πi e^{Kz} e^{−iK|y|} C (finite frequency):
    /// C = Σ_j σ_j ∫_{j ∪ j'} e^{K(z + iy)} ds = 2 Σ_j σ_j v_j with the
    /// panel moments v_j of [`wave_moments`] (the mirror's integral is the
    /// conjugate of the panel's); zero at ω = ∞.
    pub fn far_field(&self) -> Complex64 {
        2.0 * self
            .sources
            .iter()
            .zip(&self.wave_moments)
            .map(|(s, v)| s * v)
            .sum::<Complex64>()
    }
}

/// v_j = ∫_j e^{Kz} cos(Ky) ds of every source panel (equal for its
/// mirror), exact: Re of L (e^{w_b} − e^{w_a})/(w_b − w_a) with
/// w = K(z + iy) ([`crate::simd::exp_mean`]). The columns of the
/// rank-one imaginary part of the influence matrix (module doc) and the
/// far-field amplitude.
pub fn wave_moments(k: f64, sources: &[&Panel]) -> Vec<f64> {
    sources
        .iter()
        .map(|panel| {
            let w = |q: [f64; 2]| Complex64::new(k * q[1], k * q[0]);
            let (wa, wb) = (w(panel.a), w(panel.b));
            (panel.length() * exp_mean(wb - wa, wa.exp(), wb.exp())).re
        })
        .collect()
}

/// Adds the finite-depth part of the source (ln r_b + Re D, `finite_depth`)
/// to the real influences — `matrix` (the body rows' normal derivatives,
/// the lid rows' ∂/∂z) and `potential` (the body rows' values) — and
/// replaces the rank-one imaginary part by the finite-depth one:
/// Im ∫_{j ∪ j'} G_h ds = 2N₀ f(z) cos(k₀y) v̂_j, so `factors` become
/// [row c_i, potential c'_i, column v̂_j] with c_i = 2N₀ ∂/∂n[f(z) cos k₀y]
/// (∂/∂z on the lid) and c'_i = 2N₀ f(z) cos k₀y.
fn add_depth_correction(
    correction: &DepthCorrection,
    mesh: &SectionMesh,
    lid: &[Panel],
    matrix: &mut Mat<f64>,
    potential: &mut [f64],
    factors: [&mut Vec<f64>; 3],
    bottom: Option<&(f64, Influences)>,
) {
    let nb = mesh.body.len();
    let sources: Vec<&Panel> = mesh.body.iter().chain(lid).collect();
    let n = sources.len();
    let rows = collocation_points(mesh, lid);
    let cached = bottom
        .filter(|(h, _)| *h == correction.depth())
        .map(|(_, b)| b);
    let influence = correction.influences(&rows, &sources, cached);
    for i in 0..n {
        for j in 0..n {
            matrix[(i, j)] += influence.derivative[(i, j)];
        }
    }
    for i in 0..nb {
        for j in 0..n {
            potential[i * n + j] += influence.value[(i, j)];
        }
    }
    let [row_factors, potential_factors, column_factors] = factors;
    *column_factors = correction.wave_moments(&sources);
    let (n0, k0) = (
        correction.propagating_factor(),
        correction.wave_number().unwrap_or(0.0),
    );
    for (i, row) in rows.iter().enumerate() {
        let (p, [ny, nz]) = (row.point, row.direction);
        let [f, df] = correction.depth_factor(p[1]);
        let (c, s) = ((k0 * p[0]).cos(), (k0 * p[0]).sin());
        row_factors[i] = 2.0 * n0 * (nz * df * c - ny * f * k0 * s);
        if i < nb {
            potential_factors[i] = 2.0 * n0 * f * c;
        }
    }
}

/// The collocation points of the finite-depth rows: every body midpoint
/// (normal derivative and value), every lid midpoint (∂/∂z).
fn collocation_points(mesh: &SectionMesh, lid: &[Panel]) -> Vec<CollocationPoint> {
    let nb = mesh.body.len();
    mesh.body
        .iter()
        .chain(lid)
        .enumerate()
        .map(|(i, p)| CollocationPoint {
            point: p.midpoint(),
            direction: if i < nb { p.normal() } else { [0.0, 1.0] },
            value: i < nb,
        })
        .collect()
}

/// c_i of the rank-one imaginary part c vᵀ of the influence matrix at a
/// collocation point with `field` = e^{K(z + iy)}
/// ([`super::influence::field_factor`]):
/// with Im ∫_{j ∪ j'} G ds = 4π e^{Kz} cos(Ky) v_j (module doc),
/// c_i = ∂/∂n of 4π e^{Kz} cos(Ky) on the body (unit `normal` into the
/// fluid), ∂/∂z on the lid (`normal` None, z = 0).
fn wave_row_factor(k: f64, field: Complex64, normal: Option<[f64; 2]>) -> f64 {
    let four_pi_k = 4.0 * std::f64::consts::PI * k;
    match normal {
        Some([n_y, n_z]) => four_pi_k * (n_z * field.re - n_y * field.im),
        None => four_pi_k * field.re,
    }
}

/// c'_i = 4π e^{Kz} cos(Ky) at a collocation point with `field` =
/// e^{K(z + iy)}: Im ∫_{j ∪ j'} G(p, Q) ds = c'_i v_j (module doc).
fn potential_factor(field: Complex64) -> f64 {
    4.0 * std::f64::consts::PI * field.re
}

impl HeaveRadiation {
    /// Potential φ and its gradient (∂/∂y, ∂/∂z) at any fluid point `p`
    /// from the solved sources on `mesh` (the mesh this was solved on).
    ///
    /// In finite depth the deep-water source's real part is completed by
    /// the correction ln r_b + Re D and its imaginary part replaced by
    /// N₀ f(z) f(z_Q) cos k₀X (`finite_depth`).
    pub fn field_at(&self, mesh: &SectionMesh, water: &Water, p: [f64; 2]) -> [Complex64; 3] {
        let k = match self.frequency {
            Frequency::Finite(omega) => Some(omega * omega / water.gravity),
            Frequency::Infinite => None,
        };
        let lid: &[Panel] = if k.is_some() { &mesh.lid } else { &[] };
        let sources: Vec<&Panel> = mesh.body.iter().chain(lid.iter()).collect();
        let mut out = [Complex64::new(0.0, 0.0); 3];
        let row = influence_row(k, p, &sources, None, None);
        let Some(h) = water.depth.metres() else {
            for (s, inf) in self.sources.iter().zip(row) {
                out[0] += s * inf.value;
                out[1] += s * inf.d_dy;
                out[2] += s * inf.d_dz;
            }
            return out;
        };
        let correction = DepthCorrection::new(k, h, Reach::of_panels(&sources).including(p));
        let rows = [[1.0, 0.0], [0.0, 1.0]].map(|direction| CollocationPoint {
            point: p,
            direction,
            value: direction[0] == 1.0,
        });
        let influence = correction.influences(&rows, &sources, None);
        let real = |r: usize, j: usize| match r {
            0 => influence.value[(0, j)],
            _ => influence.derivative[(r - 1, j)],
        };
        let moments = correction.wave_moments(&sources);
        let (n0, k0) = (
            correction.propagating_factor(),
            correction.wave_number().unwrap_or(0.0),
        );
        let [f, df] = correction.depth_factor(p[1]);
        let (c, sn) = ((k0 * p[0]).cos(), (k0 * p[0]).sin());
        let imaginary = [2.0 * n0 * f * c, -2.0 * n0 * f * k0 * sn, 2.0 * n0 * df * c];
        for (j, (s, inf)) in self.sources.iter().zip(row).enumerate() {
            let deep = [inf.value.re, inf.d_dy.re, inf.d_dz.re];
            for (r, o) in out.iter_mut().enumerate() {
                *o += s * Complex64::new(deep[r] + real(r, j), imaginary[r] * moments[j]);
            }
        }
        out
    }
}

/// The frequency-independent part of the finite-frequency influence
/// matrix of one mesh, ∫ (ln r + ln r₂) over every source panel (body,
/// then lid) and its mirror seen from every collocation point: computed
/// once per mesh and reused at every frequency that uses the same mesh
/// (a quarter to a third of a solve).
#[derive(Debug, Clone, PartialEq)]
pub struct RankineInfluence {
    /// Row-major (collocation i, source j): value, ∂/∂y, ∂/∂z (on a lid
    /// row of equal lid panels, zero for the body sources:
    /// [`lid_logarithmic_row`]).
    entries: Vec<[f64; 3]>,
    /// In finite depth h: h and the bottom images' logarithms of the same
    /// rows ([`bottom_images`]).
    bottom: Option<(f64, Influences)>,
}

impl RankineInfluence {
    /// The logarithmic influences of `mesh` (body and lid panels).
    pub fn new(mesh: &SectionMesh) -> RankineInfluence {
        let sources: Vec<&Panel> = mesh.body.iter().chain(mesh.lid.iter()).collect();
        let source_set = SourceSet::new(&sources);
        let nb = mesh.body.len();
        let mut entries = Vec::with_capacity(sources.len() * sources.len());
        let mut scratch = LogScratch::default();
        let block = LidLogBlock::new(&mesh.lid);
        for (i, c) in sources.iter().enumerate() {
            let p = c.midpoint();
            match &block {
                Some(block) if i >= nb => lid_logarithmic_row(nb, block, i - nb, &mut entries),
                // Body rows, and every row of a lid of unequal panels.
                _ => {
                    logarithmic_row_into(true, p, &source_set, Some(i), &mut scratch, &mut entries)
                }
            }
        }
        RankineInfluence {
            entries,
            bottom: None,
        }
    }

    /// [`RankineInfluence::new`] with, in water of finite `depth` (m), the
    /// bottom images' logarithms too.
    pub fn with_depth(mesh: &SectionMesh, depth: Option<f64>) -> RankineInfluence {
        let mut r = RankineInfluence::new(mesh);
        r.bottom = depth.map(|h| {
            let sources: Vec<&Panel> = mesh.body.iter().chain(&mesh.lid).collect();
            (
                h,
                bottom_images(h, &collocation_points(mesh, &mesh.lid), &sources),
            )
        });
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sections::geometry::SectionShape;
    use crate::sections::influence::field_factor;
    use crate::sections::influence::Influence;
    use crate::sections::lewis::LewisForm;

    /// The body sources' logarithmic ∂/∂z vanishes at every lid
    /// collocation point ([`lid_logarithmic_row`] stores it as zero):
    /// against the general closed-form row, to 1e-13 (∂/∂z of ∫ ln r ds is
    /// dimensionless, a subtended angle plus a log-ratio: its terms are of
    /// order one, so this is their rounding), while the same row's ∂/∂y
    /// does not vanish.
    #[test]
    fn body_logarithms_have_no_vertical_derivative_on_the_lid() {
        let form = LewisForm::fit(3.5, 1.0, 0.95).expect("Lewis form");
        let mesh = SectionShape::new(form.contour(32)).mesh(24, 8);
        let body: Vec<&Panel> = mesh.body.iter().collect();
        for lid in &mesh.lid {
            let row =
                crate::sections::influence::logarithmic_row(true, lid.midpoint(), &body, None);
            let d_dy = row.iter().map(|e| e[1].abs()).fold(0.0, f64::max);
            assert!(d_dy > 1e-3, "{d_dy}");
            for e in &row {
                assert!(e[2].abs() < 1e-13, "{}", e[2]);
            }
        }
    }

    /// The imaginary part of every influence entry is c_i v_j (the
    /// rank-one structure the solve relies on): Lewis form B/T 3.5,
    /// σ 0.95, body and lid rows, K B/2 from 0.05 to 12, against the
    /// general closed-form rows of [`super::super::influence`]; 1e-12 of
    /// the row's largest entry (rounding of the end differences).
    #[test]
    fn imaginary_part_of_the_influence_matrix_is_rank_one() {
        let form = LewisForm::fit(3.5, 1.0, 0.95).expect("Lewis form");
        let mesh = SectionShape::new(form.contour(32)).mesh(24, 8);
        let sources: Vec<&Panel> = mesh.body.iter().chain(&mesh.lid).collect();
        let nb = mesh.body.len();
        for kb2 in [0.05, 1.0, 2.2, 6.0, 12.0] {
            let k = kb2 / 1.75;
            let v = wave_moments(k, &sources);
            for (i, c) in sources.iter().enumerate() {
                let (p, normal) = (c.midpoint(), c.normal());
                let on_body = i < nb;
                let row = influence_row(Some(k), p, &sources, Some(i), None);
                let entry = |inf: &Influence| {
                    if on_body {
                        inf.d_dy * normal[0] + inf.d_dz * normal[1]
                    } else {
                        inf.d_dz
                    }
                };
                let scale = row.iter().map(|inf| entry(inf).norm()).fold(0.0, f64::max);
                let factor = wave_row_factor(k, field_factor(k, p), on_body.then_some(normal));
                let potential = 4.0 * std::f64::consts::PI * (k * p[1]).exp() * (k * p[0]).cos();
                for (j, inf) in row.iter().enumerate() {
                    let gap = (entry(inf).im - factor * v[j]).abs();
                    assert!(
                        gap < 1e-12 * scale,
                        "KB/2 {kb2}, row {i}, column {j}: {gap}"
                    );
                    let gap = (inf.value.im - potential * v[j]).abs();
                    assert!(gap < 1e-12 * scale.max(1.0), "value {i} {j}: {gap}");
                }
            }
        }
    }
}
