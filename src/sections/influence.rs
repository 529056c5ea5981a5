//! Influence coefficients of the close-fit source method (docs/theory.md §4.2):
//! the potential and gradient at a field point P of a unit source density
//! on a straight panel and on its centreplane mirror, ∫ G(P, Q) ds_Q, for
//! a whole row of source panels at once.
//!
//! G = ln r + ln r₂ + R ([`super::green`]) at finite frequency and
//! G = ln r − ln r₂ at ω = ∞. Every part is integrated in closed form from
//! values at the panel ends, so adjacent panels share their vertex
//! evaluations (one logarithm per vertex and one angle per panel for the
//! Rankine part; one e^w E1(w), one complex logarithm and one exponential
//! per vertex for the wave part).
//!
//! **Rankine part**, panel A→B of length L, local coordinates of P
//! ξ = (P−A)·t, η = (P−A)·ν, u₀ = −ξ, u₁ = L − ξ, r_A = |P−A|, r_B = |P−B|,
//! α = atan2(ηL, u₀u₁ + η²) the signed angle the panel subtends at P
//! (π on the panel itself, from the fluid side):
//!
//! ```text
//! ∫ ln r ds = u₁ ln r_B − u₀ ln r_A − L + η α,
//! ∂/∂ξ = ln r_A − ln r_B,   ∂/∂η = α
//! ```
//!
//! **Wave part**, R = 2 ln K − 2 Re[g(w)] + 2πi e^{w̄} with
//! g(w) = e^w E1(w) + ln w and w = K(z + z_Q + i s (y − y_Q)), s = sgn(y − y_Q).
//! On a panel that does not cross y_Q = y, w is linear in the arc length
//! (|dw/ds| = K), so with d/dw [e^w E1(w)] = e^w E1(w) − 1/w:
//!
//! ```text
//! ∫ g dw      = G(w) = e^w E1(w) + (1 + w) ln w − w
//! ∫ e^w E1 dw = F(w) = e^w E1(w) + ln w
//! ∫_A^B R ds = ℓ [2 ln K − 2 Re ΔG/Δw + 2πi Δe^{w̄}/Δw̄]
//! ∂R/∂z = −2K Re[e^w E1] + 2πiK e^{w̄},  ∂R/∂y = s (2K Im[e^w E1] + 2πK e^{w̄})
//! ```
//!
//! with ℓ/Δw = ds/dw = (t_z + i s t_y)/K for the unit tangent t of the
//! panel (no division needed). Both G and F tend to −γ as w → 0 (source
//! and field point on the free surface), so lid panels need no special
//! treatment. A panel that crosses
//! y_Q = y is split there. When the panel is short against the wave
//! (K L below [`SHORT_PANEL`]) the end differences would cancel, and the
//! panel is integrated by Gauss quadrature of R instead.
//!
//! Two kinds of rows: [`wave_row`] / [`influence_row`] give the complex
//! value and gradient (field points anywhere); the collocation rows of
//! the radiation matrix take only the real parts its equations use
//! ([`wave_matrix_row_into`]: the imaginary parts are a rank-one term,
//! [`super::radiation`]), four panels at a time from the panel-end terms
//! stored by component ([`super::wave_terms::TermColumns`]). In both,
//! e^{w̄} = e^{K(z + z_Q)} e^{−iK|y − y_Q|} is the product of a field-point
//! factor and a vertex factor e^{K(z_Q + i y_Q)} ([`VertexWaves`]).

use super::green::regular_part;
use super::panel::Panel;
use super::wave_terms::{TermColumns, WaveTerms};
use crate::quadrature::{GAUSS2, GAUSS4, GAUSS8};
use crate::simd::{atan2, exp_all, exp_mean, ln_all};
use num_complex::Complex64;
use wide::{f64x4, CmpEq, CmpLt};

/// K·L below which a panel's wave part is integrated by quadrature: the
/// closed form divides end differences by K L, losing ≈ 1e-12/(K L) of
/// the e^w E1 accuracy (≤ 1e-9 here; the test below finds < 1e-11 at
/// K L ≈ 1e-3 against a graded quadrature reference).
pub const SHORT_PANEL: f64 = 1e-3;

/// ∫ G over a source panel and its centreplane mirror: potential and
/// gradient at the field point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Influence {
    /// ∫ G ds.
    pub value: Complex64,
    /// ∂/∂y of it.
    pub d_dy: Complex64,
    /// ∂/∂z of it.
    pub d_dz: Complex64,
}

impl Influence {
    pub(super) const ZERO: Influence = Influence {
        value: Complex64::new(0.0, 0.0),
        d_dy: Complex64::new(0.0, 0.0),
        d_dz: Complex64::new(0.0, 0.0),
    };

    /// The sum of two influences.
    #[inline(always)]
    pub(super) fn plus(self, other: Influence) -> Influence {
        Influence {
            value: self.value + other.value,
            d_dy: self.d_dy + other.d_dy,
            d_dz: self.d_dz + other.d_dz,
        }
    }

    /// This influence times `factor` (the antisymmetric mirror's −1).
    #[inline(always)]
    pub(super) fn scaled(self, factor: f64) -> Influence {
        Influence {
            value: self.value * factor,
            d_dy: self.d_dy * factor,
            d_dz: self.d_dz * factor,
        }
    }

    pub(super) fn add_real(&mut self, [value, d_dy, d_dz]: [f64; 3]) {
        self.value += value;
        self.d_dy += d_dy;
        self.d_dz += d_dz;
    }
}

/// The full influence of every panel of `sources` (and its mirror) at
/// `p`: wave part at wavenumber `k` (None: ω = ∞) plus the logarithms;
/// `own` is the index of the panel whose midpoint `p` is, if any. At
/// finite frequency `logs` may give the logarithmic part of the row
/// already computed (`logarithmic_row`; see
/// [`super::radiation::RankineInfluence`]).
pub fn influence_row(
    k: Option<f64>,
    p: [f64; 2],
    sources: &[&Panel],
    own: Option<usize>,
    logs: Option<&[[f64; 3]]>,
) -> Vec<Influence> {
    let mut row = Vec::with_capacity(sources.len());
    let sources = SourceSet::new(sources);
    let scratch = &mut RowScratch::default();
    influence_row_into(k, p, &sources, own, logs, scratch, &mut row);
    row
}

/// [`influence_row`] with the sources already prepared (once per mesh),
/// appended to `row`, with the working storage of `scratch` (reused from
/// row to row of a matrix: no allocation per row).
pub fn influence_row_into(
    k: Option<f64>,
    p: [f64; 2],
    sources: &SourceSet,
    own: Option<usize>,
    logs: Option<&[[f64; 3]]>,
    scratch: &mut RowScratch,
    row: &mut Vec<Influence>,
) {
    let start = row.len();
    match k {
        Some(k) => wave_row_into(k, p, sources, scratch, row),
        None => row.resize(start + sources.len(), Influence::ZERO),
    }
    let row = &mut row[start..];
    match logs.filter(|_| k.is_some()) {
        Some(logs) => add_logarithmic(row, logs),
        None => {
            let mut logs = std::mem::take(&mut scratch.log_row);
            logs.clear();
            logarithmic_row_into(k.is_some(), p, sources, own, &mut scratch.log, &mut logs);
            add_logarithmic(row, &logs);
            scratch.log_row = logs;
        }
    }
}

/// Adds the logarithmic parts `logs` (value, ∂/∂y, ∂/∂z) to `row`.
pub fn add_logarithmic(row: &mut [Influence], logs: &[[f64; 3]]) {
    for (out, logs) in row.iter_mut().zip(logs) {
        out.add_real(*logs);
    }
}

/// Working storage of the influence rows (vertex arguments, wave terms,
/// the logarithmic part), kept between rows.
#[derive(Debug, Clone, Default)]
pub struct RowScratch {
    arguments: Vec<Complex64>,
    terms: TermColumns,
    /// Halves (2 × panel + 0 for the panel, 1 for its mirror) split at the
    /// field point's vertical, in order.
    splits: Vec<usize>,
    /// The logarithmic rows' storage and one such row.
    pub log: LogScratch,
    log_row: Vec<[f64; 3]>,
}

/// The source panels of one mesh (body, then lid) as every influence row
/// needs them, prepared once per mesh: each panel and its centreplane
/// mirror with their lengths and unit tangents, and the distinct panel
/// ends (a panel starting where the previous one ended shares that
/// vertex) with each panel's [a, b] indices.
#[derive(Debug, Clone)]
pub struct SourceSet {
    pairs: Vec<[PreparedPanel; 2]>,
    /// Per panel: itself, its free-surface image, its mirror and the
    /// mirror's image (the four parts of the logarithmic influence), as
    /// four lanes.
    part_lanes: Vec<PartLanes>,
    vertices: Vec<[f64; 2]>,
    ends: Vec<[usize; 2]>,
    /// The pairs' geometry as columns, for four-lane loads.
    lanes: PairColumns,
}

/// Per panel, of each of the pair (0 the panel, 1 its centreplane mirror): y of its ends and
/// its unit tangent; and the panel's length.
#[derive(Debug, Clone)]
struct PairColumns {
    a_y: [Vec<f64>; 2],
    b_y: [Vec<f64>; 2],
    tangent_y: [Vec<f64>; 2],
    tangent_z: [Vec<f64>; 2],
    length: Vec<f64>,
}

impl PairColumns {
    fn new(pairs: &[[PreparedPanel; 2]]) -> PairColumns {
        let column = |h: usize, f: &dyn Fn(&PreparedPanel) -> f64| -> Vec<f64> {
            pairs.iter().map(|pair| f(&pair[h])).collect()
        };
        let both = |f: &dyn Fn(&PreparedPanel) -> f64| [column(0, f), column(1, f)];
        PairColumns {
            a_y: both(&|h| h.panel.a[0]),
            b_y: both(&|h| h.panel.b[0]),
            tangent_y: both(&|h| h.tangent[0]),
            tangent_z: both(&|h| h.tangent[1]),
            length: column(0, &|h| h.length),
        }
    }
}

/// The four parts of a panel's logarithmic influence (itself, its
/// free-surface image, its mirror, the mirror's image) as four lanes:
/// start points, unit tangents, lengths; and whether the panel is its own
/// image (a lid panel).
#[derive(Debug, Clone, Copy)]
struct PartLanes {
    a_y: f64x4,
    a_z: f64x4,
    t_y: f64x4,
    t_z: f64x4,
    length: f64x4,
    is_own_image: bool,
}

impl PartLanes {
    fn new(panel: &Panel) -> PartLanes {
        let mirror = panel.mirrored_in_centreplane();
        let image = panel.mirrored_in_free_surface();
        let parts = [*panel, image, mirror, mirror.mirrored_in_free_surface()];
        let lanes = |f: &dyn Fn(&Panel) -> f64| f64x4::from(parts.each_ref().map(f));
        PartLanes {
            a_y: lanes(&|p| p.a[0]),
            a_z: lanes(&|p| p.a[1]),
            t_y: lanes(&|p| p.tangent()[0]),
            t_z: lanes(&|p| p.tangent()[1]),
            length: lanes(&|p| p.length()),
            is_own_image: image == *panel,
        }
    }
}

/// A source panel with its length and unit tangent (one of the pair: the
/// panel or its centreplane mirror).
#[derive(Debug, Clone, Copy)]
pub(super) struct PreparedPanel {
    panel: Panel,
    length: f64,
    tangent: [f64; 2],
}

impl PreparedPanel {
    pub(super) fn new(panel: Panel) -> PreparedPanel {
        PreparedPanel {
            panel,
            length: panel.length(),
            tangent: panel.tangent(),
        }
    }
}

impl SourceSet {
    /// The prepared `sources`.
    pub fn new(sources: &[&Panel]) -> SourceSet {
        let mut vertices: Vec<[f64; 2]> = Vec::with_capacity(sources.len() + 2);
        let ends = sources
            .iter()
            .map(|panel| {
                let a = match vertices.last() {
                    Some(&last) if last == panel.a => vertices.len() - 1,
                    _ => {
                        vertices.push(panel.a);
                        vertices.len() - 1
                    }
                };
                vertices.push(panel.b);
                [a, vertices.len() - 1]
            })
            .collect();
        let part_lanes = sources.iter().map(|p| PartLanes::new(p)).collect();
        let pairs: Vec<[PreparedPanel; 2]> = sources
            .iter()
            .map(|p| {
                [
                    PreparedPanel::new(**p),
                    PreparedPanel::new(p.mirrored_in_centreplane()),
                ]
            })
            .collect();
        SourceSet {
            lanes: PairColumns::new(&pairs),
            pairs,
            part_lanes,
            vertices,
            ends,
        }
    }

    /// Number of source panels.
    pub fn len(&self) -> usize {
        self.pairs.len()
    }
}

/// ∫ (ln r ± ln r₂) over every source panel and its mirror seen from `p`
/// (value, ∂/∂y, ∂/∂z; the plus sign at finite frequency, the minus sign
/// at ω = ∞). Each panel has
/// four parts (itself, its free-surface image, and the same for its
/// centreplane mirror); the logarithms of the distances to all distinct
/// ends come first, then each panel's four parts as four lanes
/// ([`logarithmic_row_into`]). The tests' reference for the cached and
/// block forms.
#[cfg(test)]
pub fn logarithmic_row(
    finite: bool,
    p: [f64; 2],
    sources: &[&Panel],
    own: Option<usize>,
) -> Vec<[f64; 3]> {
    let mut row = Vec::with_capacity(sources.len());
    let sources = SourceSet::new(sources);
    logarithmic_row_into(
        finite,
        p,
        &sources,
        own,
        &mut LogScratch::default(),
        &mut row,
    );
    row
}

/// Working storage of the logarithmic rows, kept between rows.
#[derive(Debug, Clone, Default)]
pub struct LogScratch {
    squared: Vec<f64>,
    logs: Vec<f64>,
}

/// `logarithmic_row` with the sources already prepared, appended to
/// `row`, with the working storage of `scratch`: the squared distances from `p` to every distinct end, its
/// free-surface image, its mirror and the mirror's image, and their
/// logarithms four at a time ([`ln_all`], halved); then, per panel, its
/// four parts as four lanes: the local coordinates ξ, η of `p` from the
/// geometry prepared in [`SourceSet`], the subtended angles (one four-lane
/// atan2) and the closed-form integrals.
pub fn logarithmic_row_into(
    finite: bool,
    p: [f64; 2],
    sources: &SourceSet,
    own: Option<usize>,
    scratch: &mut LogScratch,
    row: &mut Vec<[f64; 3]>,
) {
    logarithmic_row_signed_into(finite, 1.0, p, sources, own, scratch, row);
}

/// [`logarithmic_row_into`] with the centreplane mirror's source density
/// `mirror` times the panel's: 1 for the symmetric (heave) problem, −1
/// for the antisymmetric (sway, roll) one (docs/theory.md §11; with 1 the
/// same arithmetic, bit for bit, as the symmetric row).
pub fn logarithmic_row_signed_into(
    finite: bool,
    mirror: f64,
    p: [f64; 2],
    sources: &SourceSet,
    own: Option<usize>,
    scratch: &mut LogScratch,
    row: &mut Vec<[f64; 3]>,
) {
    let sign = if finite { 1.0 } else { -1.0 };
    let LogScratch { squared, logs } = scratch;
    squared.clear();
    for q in &sources.vertices {
        let (dy, dy_mirror) = (p[0] - q[0], p[0] + q[0]);
        let (dz, dz_image) = (p[1] - q[1], p[1] + q[1]);
        squared.extend([
            dy * dy + dz * dz,
            dy * dy + dz_image * dz_image,
            dy_mirror * dy_mirror + dz * dz,
            dy_mirror * dy_mirror + dz_image * dz_image,
        ]);
    }
    logs.resize(squared.len(), 0.0);
    ln_all(squared, logs);
    // ln r = ½ ln r² of the four parts of a vertex, as lanes.
    let ln = |vertex: usize| {
        let l = &logs[4 * vertex..4 * vertex + 4];
        f64x4::from([l[0], l[1], l[2], l[3]]) * 0.5
    };
    // The parts that run from a to b (the panel and its image) are lanes
    // 0 and 1; a mirror runs from b' to a' (lanes 2 and 3).
    let forward = f64x4::from([-1.0, -1.0, 0.0, 0.0]).cmp_lt(f64x4::ZERO);
    let weights = f64x4::from([1.0, sign, mirror, mirror * sign]);
    let (py, pz) = (f64x4::splat(p[0]), f64x4::splat(p[1]));
    row.reserve(sources.len());
    // The four parts of a panel are the four lanes.
    for (j, (parts, &[a, b])) in sources.part_lanes.iter().zip(&sources.ends).enumerate() {
        let (dy, dz) = (py - parts.a_y, pz - parts.a_z);
        let (ty, tz, l) = (parts.t_y, parts.t_z, parts.length);
        let xi = dy * ty + dz * tz;
        let mut eta = dy * tz - dz * ty;
        if own == Some(j) {
            // The field point on its own panel, and on a lid panel's image
            // (a lid panel is its own image): η = +0, α = π from the fluid.
            let mut e = eta.to_array();
            e[0] = 0.0;
            if parts.is_own_image {
                e[1] = 0.0;
            }
            eta = f64x4::from(e);
        }
        let alpha = atan2(eta * l, eta * eta - xi * (l - xi));
        // End logarithms of the four parts.
        let (at_a, at_b) = (ln(a), ln(b));
        let (ln_a, ln_b) = (forward.blend(at_a, at_b), forward.blend(at_b, at_a));
        let (u0, u1) = (-xi, l - xi);
        // u ln r → 0 where r → 0 (only u = 0 can have r = 0).
        let zero = f64x4::ZERO;
        let u_ln = |u: f64x4, ln_r: f64x4| u.cmp_eq(zero).blend(zero, u * ln_r);
        let value = u_ln(u1, ln_b) - u_ln(u0, ln_a) - l + eta * alpha;
        let d_xi = ln_a - ln_b;
        // ν = (t_z, −t_y).
        let d_dy = d_xi * ty + alpha * tz;
        let d_dz = d_xi * tz - alpha * ty;
        row.push([
            (value * weights).reduce_add(),
            (d_dy * weights).reduce_add(),
            (d_dz * weights).reduce_add(),
        ]);
    }
}

/// e^{K(z + iy)} at `p`: the field-point factor of e^{w̄} (with the
/// vertex factors of [`VertexWaves`]) and of the rank-one row factors of
/// [`super::radiation`].
pub fn field_factor(k: f64, p: [f64; 2]) -> Complex64 {
    Complex64::from_polar((k * p[1]).exp(), k * p[0])
}

/// ∫ R over every source panel and its mirror seen from `p` (the
/// frequency-dependent part, wavenumber `k` > 0). The wave terms of all
/// distinct panel ends (consecutive panels share one) and of their mirror
/// images are evaluated first ([`WaveTerms::all_into`]). The tests'
/// reference for the row kernels.
#[cfg(test)]
pub fn wave_row(k: f64, p: [f64; 2], sources: &[&Panel]) -> Vec<Influence> {
    let mut row = Vec::with_capacity(sources.len());
    let sources = SourceSet::new(sources);
    wave_row_into(k, p, &sources, &mut RowScratch::default(), &mut row);
    row
}

/// [`wave_row`] with the sources already prepared, appended to `row`,
/// with the working storage of `scratch`.
pub fn wave_row_into(
    k: f64,
    p: [f64; 2],
    sources: &SourceSet,
    scratch: &mut RowScratch,
    row: &mut Vec<Influence>,
) {
    wave_row_signed_into(k, 1.0, p, sources, scratch, row);
}

/// [`wave_row_into`] with the mirror's density `mirror` times the
/// panel's (1 symmetric, −1 antisymmetric; [`logarithmic_row_signed_into`]).
pub fn wave_row_signed_into(
    k: f64,
    mirror: f64,
    p: [f64; 2],
    sources: &SourceSet,
    scratch: &mut RowScratch,
    row: &mut Vec<Influence>,
) {
    let waves = VertexWaves::new(k, sources);
    let terms = VertexTerms::evaluate(k, p, sources, &waves, scratch);
    let two_ln_k = 2.0 * k.ln();
    row.extend((0..sources.len()).map(|j| terms.panel(sources, j, k, two_ln_k, p, mirror)));
}

/// [`influence_row`] with the mirror's density `mirror` times the panel's
/// (1 symmetric, −1 antisymmetric): the complex value and gradient of
/// every source panel and its mirror at `p`, general form (no cached
/// logarithms). The tests' reference for the antisymmetric rows.
#[cfg(test)]
pub fn influence_row_signed(
    k: Option<f64>,
    mirror: f64,
    p: [f64; 2],
    sources: &[&Panel],
    own: Option<usize>,
) -> Vec<Influence> {
    let sources = SourceSet::new(sources);
    let scratch = &mut RowScratch::default();
    let mut row = Vec::with_capacity(sources.len());
    match k {
        Some(k) => wave_row_signed_into(k, mirror, p, &sources, scratch, &mut row),
        None => row.resize(sources.len(), Influence::ZERO),
    }
    let mut logs = Vec::with_capacity(sources.len());
    logarithmic_row_signed_into(
        k.is_some(),
        mirror,
        p,
        &sources,
        own,
        &mut scratch.log,
        &mut logs,
    );
    add_logarithmic(&mut row, &logs);
    row
}

/// The real parts of [`wave_row_into`] that a collocation equation uses:
/// Re d·∇∫R ds, the derivative along the unit `direction` d (the normal
/// on the body, (0, 1) on the lid), appended to `gradient`, and, when
/// `value` is given, Re ∫R ds appended to it. (The imaginary parts are
/// the rank-one term of [`super::radiation`], computed apart.)
///
/// Four panels at a time where their ends are consecutive vertices, which
/// they are along the body and along the lid, and none is short against
/// the wave ([`SHORT_PANEL`]); the others, and the pairs crossing the
/// vertical of `p`, by the general closed form or quadrature of
/// [`wave_row`]. `waves` are the vertex factors of e^{w̄} of `sources`
/// at `k` ([`VertexWaves::new`]). Returns the field factor e^{K(z + iy)}
/// of `p` ([`field_factor`]), computed on the way, for the caller's
/// rank-one row factors.
#[allow(clippy::too_many_arguments)]
pub fn wave_matrix_row_into(
    k: f64,
    p: [f64; 2],
    direction: [f64; 2],
    sources: &SourceSet,
    waves: &VertexWaves,
    scratch: &mut RowScratch,
    gradient: &mut Vec<f64>,
    value: Option<&mut Vec<f64>>,
) -> Complex64 {
    wave_matrix_row_signed_into(
        k, 1.0, p, direction, sources, waves, scratch, gradient, value,
    )
}

/// [`wave_matrix_row_into`] with the mirror's density `mirror` times the
/// panel's (1 symmetric, −1 antisymmetric; with 1 the same arithmetic,
/// bit for bit: the mirror halves are multiplied by exactly 1).
#[allow(clippy::too_many_arguments)]
pub fn wave_matrix_row_signed_into(
    k: f64,
    mirror: f64,
    p: [f64; 2],
    direction: [f64; 2],
    sources: &SourceSet,
    waves: &VertexWaves,
    scratch: &mut RowScratch,
    gradient: &mut Vec<f64>,
    mut value: Option<&mut Vec<f64>>,
) -> Complex64 {
    let terms = VertexTerms::evaluate(k, p, sources, waves, scratch);
    let two_ln_k = 2.0 * k.ln();
    let inverse_k = 1.0 / k;
    let (start_g, start_v) = (gradient.len(), value.as_ref().map_or(0, |v| v.len()));
    let n = sources.len();
    // Four panels go as lanes when their ends are consecutive and none is
    // short against the wave.
    let short = SHORT_PANEL / k;
    let lengths = &sources.lanes.length;
    let mut j = 0;
    while j < n {
        let a = sources.ends[j][0];
        if j + 4 <= n
            && sources.ends[j + 3][0] == a + 3
            && lengths[j..j + 4].iter().all(|&l| l >= short)
        {
            let (g, v) = matrix_lanes(
                &terms, sources, j, a, p, direction, inverse_k, two_ln_k, mirror,
            );
            gradient.extend(g.to_array());
            if let Some(value) = value.as_deref_mut() {
                value.extend(v.to_array());
            }
            j += 4;
        } else {
            let (g, v) = matrix_panel(&terms, sources, j, k, two_ln_k, p, direction, mirror);
            gradient.push(g);
            if let Some(value) = value.as_deref_mut() {
                value.push(v);
            }
            j += 1;
        }
    }
    // The pairs that cross the vertical of p (the lanes took them as
    // plain segments), again as wave_half (split pairs are never short).
    for &id in terms.splits {
        let j = id / 2;
        let (g, v) = matrix_panel(&terms, sources, j, k, two_ln_k, p, direction, mirror);
        gradient[start_g + j] = g;
        if let Some(value) = value.as_deref_mut() {
            value[start_v + j] = v;
        }
    }
    terms.field
}

/// (Re d·∇∫R ds, Re ∫R ds) of panel `j` and its mirror as
/// [`wave_row_into`] has them ([`VertexTerms::panel`]).
#[allow(clippy::too_many_arguments)]
fn matrix_panel(
    terms: &VertexTerms,
    sources: &SourceSet,
    j: usize,
    k: f64,
    two_ln_k: f64,
    p: [f64; 2],
    direction: [f64; 2],
    mirror: f64,
) -> (f64, f64) {
    let inf = terms.panel(sources, j, k, two_ln_k, p, mirror);
    (
        direction[0] * inf.d_dy.re + direction[1] * inf.d_dz.re,
        inf.value.re,
    )
}

/// (Re d·∇∫R ds, Re ∫R ds) of panels j … j + 3 and their mirrors, whose
/// ends are the consecutive vertices a … a + 4, as four lanes: each half
/// as [`wave_segment`] (real parts only), the end differences loaded from
/// the term columns four at a time. A half that crosses the vertical of
/// `p` is not a plain segment; the caller redoes those.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn matrix_lanes(
    terms: &VertexTerms,
    sources: &SourceSet,
    j: usize,
    a: usize,
    p: [f64; 2],
    direction: [f64; 2],
    inverse_k: f64,
    two_ln_k: f64,
    mirror: f64,
) -> (f64x4, f64x4) {
    let load = |column: &[f64], at: usize| -> f64x4 {
        let four: [f64; 4] = column[at..at + 4].try_into().expect("four lanes");
        f64x4::from(four)
    };
    let geometry = &sources.lanes;
    let py = f64x4::splat(p[0]);
    let columns = terms.columns;
    let mut gradient = f64x4::ZERO;
    let mut value = f64x4::ZERO;
    for (h, (from, to)) in [(a, a + 1), (terms.mirror + a + 1, terms.mirror + a)]
        .into_iter()
        .enumerate()
    {
        // vb − va of the half: the panel from vertex a to a + 1; the
        // mirror from the image of a + 1 to that of a.
        let difference = |c: &[Vec<f64>; 2]| {
            (
                load(&c[0], to) - load(&c[0], from),
                load(&c[1], to) - load(&c[1], from),
            )
        };
        let (dg_re, dg_im) = difference(&columns.g_integral);
        let (df_re, df_im) = difference(&columns.f_integral);
        let (de_re, de_im) = difference(&columns.wave);
        let (ty, tz, ell) = (
            load(&geometry.tangent_y[h], j),
            load(&geometry.tangent_z[h], j),
            load(&geometry.length, j),
        );
        // s = sgn(xa + xb) (−1 when negative), xa, xb = y − y_A, y − y_B.
        let x_sum = (py - load(&geometry.a_y[h], j)) + (py - load(&geometry.b_y[h], j));
        let s = x_sum
            .cmp_lt(f64x4::ZERO)
            .blend(f64x4::splat(-1.0), f64x4::ONE);
        let (c_re, c_im) = (tz, s * ty);
        let two_pi = 2.0 * std::f64::consts::PI;
        let int_g_re = (dg_re * c_re - dg_im * c_im) * inverse_k;
        let (f_re, f_im) = (df_re * c_re - df_im * c_im, df_re * c_im + df_im * c_re);
        let (e_re, e_im) = (
            (de_re * c_re + de_im * c_im) * two_pi,
            (de_im * c_re - de_re * c_im) * two_pi,
        );
        // The mirror half with its density factor (exactly 1 in the
        // symmetric problem).
        let weight = if h == 0 { 1.0 } else { mirror };
        value += (ell * two_ln_k - int_g_re * 2.0 - e_im * inverse_k) * weight;
        let d_dy = s * (f_im * 2.0 + e_re);
        let d_dz = -(f_re * 2.0) - e_im;
        gradient += (d_dy * direction[0] + d_dz * direction[1]) * weight;
    }
    (gradient, value)
}

/// The wave terms of one row's vertices, their mirror images and the
/// split points ([`VertexTerms::evaluate`]), as columns: vertex v at v,
/// its mirror image at `mirror` + v, split m at `split` + m.
struct VertexTerms<'a> {
    /// e^{K(z + iy)} at the field point ([`field_factor`]).
    field: Complex64,
    columns: &'a TermColumns,
    mirror: usize,
    split: usize,
    /// The split pairs (2 × panel + 0 for the panel, 1 for its mirror),
    /// increasing.
    splits: &'a [usize],
}

impl<'a> VertexTerms<'a> {
    /// The wave terms at every distinct vertex of `sources`, at its mirror
    /// image and at the points where pairs cross the vertical of `p`,
    /// all in one evaluation ([`WaveTerms::all_into`]) into `scratch`.
    fn evaluate(
        k: f64,
        p: [f64; 2],
        sources: &SourceSet,
        waves: &VertexWaves,
        scratch: &'a mut RowScratch,
    ) -> Self {
        let vertices = &sources.vertices;
        let direct = vertices.iter().map(|&q| wave_argument(k, p, q));
        let mirrored = vertices.iter().map(|&q| wave_argument(k, p, [-q[0], q[1]]));
        scratch.arguments.clear();
        scratch.arguments.extend(direct.chain(mirrored));
        scratch.splits.clear();
        for (j, pairs) in sources.pairs.iter().enumerate() {
            for (h, half) in pairs.iter().enumerate() {
                if let Some(c) = split_point(k, p, half) {
                    scratch.splits.push(2 * j + h);
                    scratch.arguments.push(wave_argument(k, p, c));
                }
            }
        }
        // Same length from row to row of a matrix: no refill.
        scratch.terms.resize(scratch.arguments.len());
        WaveTerms::all_into(&scratch.arguments, &mut scratch.terms);
        // e^{w̄} from the factors (the grid path leaves it out).
        let nv = vertices.len();
        let field = field_factor(k, p);
        let [re, im] = &mut scratch.terms.wave;
        let (re_direct, re_rest) = re.split_at_mut(nv);
        let (re_mirrored, re_split) = re_rest.split_at_mut(nv);
        let (im_direct, im_rest) = im.split_at_mut(nv);
        let (im_mirrored, im_split) = im_rest.split_at_mut(nv);
        for (v, (q, source)) in vertices.iter().zip(&waves.factors).enumerate() {
            let [direct, mirrored] = waves_at(field, p[0], q[0], *source);
            (re_direct[v], im_direct[v]) = (direct.re, direct.im);
            (re_mirrored[v], im_mirrored[v]) = (mirrored.re, mirrored.im);
        }
        for ((w, re), im) in scratch.arguments[2 * nv..]
            .iter()
            .zip(re_split.iter_mut())
            .zip(im_split.iter_mut())
        {
            let wave = split_wave(*w);
            (*re, *im) = (wave.re, wave.im);
        }
        VertexTerms {
            field,
            columns: &scratch.terms,
            mirror: vertices.len(),
            split: 2 * vertices.len(),
            splits: &scratch.splits,
        }
    }

    fn direct(&self, v: usize) -> WaveTerms {
        self.columns.get(v)
    }

    fn mirrored(&self, v: usize) -> WaveTerms {
        self.columns.get(self.mirror + v)
    }

    /// The terms at the split point of half `id` (2 × panel + 0 for the
    /// panel, 1 for its mirror), if it is split (a binary search: a row
    /// has a few splits).
    fn at_split(&self, id: usize) -> Option<WaveTerms> {
        let m = self.splits.binary_search(&id).ok()?;
        Some(self.columns.get(self.split + m))
    }

    /// ∫ R over panel `j` of `sources` and its mirror seen from `p`
    /// ([`wave_half`] of both pairs; the mirror image runs from the
    /// image of b to that of a).
    fn panel(
        &self,
        sources: &SourceSet,
        j: usize,
        k: f64,
        two_ln_k: f64,
        p: [f64; 2],
        mirror_density: f64,
    ) -> Influence {
        let [source, mirror] = &sources.pairs[j];
        let [a, b] = sources.ends[j];
        let half = |h: &PreparedPanel, va: WaveTerms, vb: WaveTerms, id: usize| {
            wave_half(k, two_ln_k, p, h, &va, &vb, self.at_split(id).as_ref())
        };
        let direct = half(source, self.direct(a), self.direct(b), 2 * j);
        let mirrored = half(mirror, self.mirrored(b), self.mirrored(a), 2 * j + 1);
        direct.plus(mirrored.scaled(mirror_density))
    }
}

/// The factors e^{K(z_Q + i y_Q)} of every distinct vertex of a source
/// set at wavenumber K: e^{w̄} of vertex Q seen from P, with
/// w = K(z + z_Q + i|y − y_Q|), is the product of a field-point factor
/// and this one, so a row needs one complex product per
/// vertex for it instead of an exponential.
#[derive(Debug, Clone)]
pub struct VertexWaves {
    factors: Vec<Complex64>,
}

impl VertexWaves {
    /// The factors of `sources`' vertices at `k`.
    pub fn new(k: f64, sources: &SourceSet) -> VertexWaves {
        let exponents: Vec<Complex64> = sources
            .vertices
            .iter()
            .map(|q| Complex64::new(k * q[1], k * q[0]))
            .collect();
        VertexWaves {
            factors: exp_all(&exponents),
        }
    }

    /// v_j = ∫_j e^{Kz} cos(Ky) ds of every source panel j of `sources`
    /// (the set these factors were made for, at the same `k`), exact: Re of
    /// L (e^{w_b} − e^{w_a})/(w_b − w_a) with w = K(z + iy) from the end
    /// factors ([`crate::simd::exp_mean`]).
    pub fn panel_moments(&self, k: f64, sources: &SourceSet) -> Vec<f64> {
        sources
            .ends
            .iter()
            .zip(&sources.pairs)
            .map(|(&[a, b], [half, _])| {
                let w = |q: [f64; 2]| Complex64::new(k * q[1], k * q[0]);
                let d = w(sources.vertices[b]) - w(sources.vertices[a]);
                (half.length * exp_mean(d, self.factors[a], self.factors[b])).re
            })
            .collect()
    }
}

/// e^{w̄} of a vertex at y_Q (factor `source` = e^{K(z_Q + i y_Q)}) and
/// of its mirror image at −y_Q, seen from a field point at y (factor
/// `field` = e^{K(z + i y)}): with E = e^{K(z + z_Q)},
/// e^{w̄} = E e^{−iK|y − y_Q|} = conj(field) · source for y ≥ y_Q, else
/// field · conj(source); the mirror's is E e^{−iK|y + y_Q|}, conj(field ·
/// source) for y + y_Q ≥ 0. (Branch-free: the two products share their
/// four real products.)
#[inline(always)]
fn waves_at(field: Complex64, y: f64, y_q: f64, source: Complex64) -> [Complex64; 2] {
    let (a, b) = (field.re * source.re, field.im * source.im);
    let (c, d) = (field.re * source.im, field.im * source.re);
    let direct_sign = if y >= y_q { 1.0 } else { -1.0 };
    let mirror_sign = if y + y_q >= 0.0 { -1.0 } else { 1.0 };
    [
        Complex64::new(a + b, direct_sign * (c - d)),
        Complex64::new(a - b, mirror_sign * (c + d)),
    ]
}

/// e^{w̄} at a split point ([`split_point`]): there y_Q = y up to
/// rounding, so Im w is zero or a few ulps of K y and e^{w̄} is
/// e^{Re w} (1 − i Im w) to far below the rounding (the general
/// exponential otherwise).
fn split_wave(w: Complex64) -> Complex64 {
    if w.im.abs() < 1e-8 {
        let e = w.re.exp();
        Complex64::new(e * (1.0 - 0.5 * w.im * w.im), -e * w.im)
    } else {
        w.conj().exp()
    }
}

/// The wave terms at every argument of `arguments` ([`WaveTerms::all_into`]).
pub(super) fn wave_terms_of(arguments: &[Complex64]) -> Vec<WaveTerms> {
    let mut terms = vec![WaveTerms::ZERO; arguments.len()];
    WaveTerms::all_into(arguments, &mut terms[..]);
    terms
}

/// w = K(z + z_Q + i|y − y_Q|) of vertex `q` seen from `p`.
pub(super) fn wave_argument(k: f64, p: [f64; 2], q: [f64; 2]) -> Complex64 {
    Complex64::new(k * (p[1] + q[1]), k * (p[0] - q[0]).abs())
}

/// The wave-part antiderivatives at vertex `q` seen from `p`, at
/// w = K(z + z_Q + i|y − y_Q|).
fn wave_terms(k: f64, p: [f64; 2], q: [f64; 2]) -> WaveTerms {
    WaveTerms::new(wave_argument(k, p, q))
}

/// ∫ R over one panel (`half`) seen from `p`: in closed form from the end
/// values `va`, `vb` (and, for a panel crossing the field point's
/// vertical, the value `split` at the crossing, [`split_point`], if
/// already evaluated), or by quadrature when the panel is short against
/// the wave ([`SHORT_PANEL`]).
#[inline(always)]
pub(super) fn wave_half(
    k: f64,
    two_ln_k: f64,
    p: [f64; 2],
    half: &PreparedPanel,
    va: &WaveTerms,
    vb: &WaveTerms,
    split: Option<&WaveTerms>,
) -> Influence {
    let (xa, xb) = (p[0] - half.panel.a[0], p[0] - half.panel.b[0]);
    if k * half.length < SHORT_PANEL || xa * xb < 0.0 {
        wave_half_special(k, two_ln_k, p, half, va, vb, split)
    } else {
        let s = if xa + xb < 0.0 { -1.0 } else { 1.0 };
        wave_segment(k, two_ln_k, half.tangent, half.length, va, vb, s)
    }
}

/// Where `half` crosses the vertical of `p` (when it is integrated in
/// closed form: not short against the wave, [`SHORT_PANEL`]).
#[inline(always)]
fn split_point(k: f64, p: [f64; 2], half: &PreparedPanel) -> Option<[f64; 2]> {
    let (xa, xb) = (p[0] - half.panel.a[0], p[0] - half.panel.b[0]);
    (xa * xb < 0.0 && k * half.length >= SHORT_PANEL).then(|| half.panel.point(xa / (xa - xb)))
}

/// [`wave_half`] of a panel short against the wave (quadrature) or
/// crossing the field point's vertical (split there).
#[inline(never)]
fn wave_half_special(
    k: f64,
    two_ln_k: f64,
    p: [f64; 2],
    half: &PreparedPanel,
    va: &WaveTerms,
    vb: &WaveTerms,
    split: Option<&WaveTerms>,
) -> Influence {
    let Some(c) = split_point(k, p, half) else {
        return wave_panel_quadrature(k, p, &half.panel);
    };
    let vc = split.copied().unwrap_or_else(|| wave_terms(k, p, c));
    // The panel crosses y_Q = y: split there.
    let (panel, l, t) = (&half.panel, half.length, half.tangent);
    let (xa, xb) = (p[0] - panel.a[0], p[0] - panel.b[0]);
    let u = xa / (xa - xb);
    let mut out = Influence::ZERO;
    for (ell, v0, v1, x) in [(u * l, va, &vc, xa), ((1.0 - u) * l, &vc, vb, xb)] {
        if ell > 1e-12 * l {
            out = out.plus(wave_segment(k, two_ln_k, t, ell, v0, v1, x.signum()));
        }
    }
    out
}

/// ∫ R ds over a straight segment of length `ell` and unit tangent `t` on
/// one side (`s`) of the field point, between end values `v0`, `v1`.
/// Along it dw/ds = K (t_z − i s t_y), so ds/dw = (t_z + i s t_y)/K: the
/// end differences need no division.
#[inline(always)]
fn wave_segment(
    k: f64,
    two_ln_k: f64,
    t: [f64; 2],
    ell: f64,
    v0: &WaveTerms,
    v1: &WaveTerms,
    s: f64,
) -> Influence {
    // ds/dw = (t_z + i s t_y)/K; the factors 2 and 2π folded in (products
    // only: no division per segment).
    let (c_re, c_im) = (t[1], s * t[0]);
    let inverse_k = 1.0 / k;
    let two_pi = 2.0 * std::f64::consts::PI;
    let (dg, df, de) = (
        v1.g_integral - v0.g_integral,
        v1.f_integral - v0.f_integral,
        v1.wave - v0.wave,
    );
    // Re ∫ g ds = Re (ΔG ds/dw) (w is linear in s along the segment).
    let int_g_re = (dg.re * c_re - dg.im * c_im) * inverse_k;
    // K ∫ F ds (both parts) and 2πK ∫ e^{w̄} ds (ds/dw̄ the conjugate): the
    // K of ∂R/∂y, ∂R/∂z cancels the 1/K of ds/dw.
    let (f_re, f_im) = (df.re * c_re - df.im * c_im, df.re * c_im + df.im * c_re);
    let (e_re, e_im) = (
        two_pi * (de.re * c_re + de.im * c_im),
        two_pi * (de.im * c_re - de.re * c_im),
    );
    Influence {
        // 2 ln K ℓ − 2 Re ∫G + 2πi ∫ e^{w̄}.
        value: Complex64::new(
            two_ln_k * ell - 2.0 * int_g_re - e_im * inverse_k,
            e_re * inverse_k,
        ),
        d_dy: Complex64::new(s * (2.0 * f_im + e_re), s * e_im),
        d_dz: Complex64::new(-2.0 * f_re - e_im, e_re),
    }
}

/// ∫ R over one panel by Gauss quadrature (short panels).
fn wave_panel_quadrature(k: f64, p: [f64; 2], panel: &Panel) -> Influence {
    let l = panel.length();
    let mut out = Influence::ZERO;
    for &(t, wt) in gauss_rule(k, p, panel) {
        let r = regular_part(k, p, panel.point(t));
        out.value += wt * l * r.value;
        out.d_dy += wt * l * r.d_dy;
        out.d_dz += wt * l * r.d_dz;
    }
    out
}

/// Gauss rule for the regular part over `panel` seen from `p`: R is
/// smooth except near the image point (where its gradient is
/// logarithmically singular) and oscillates on the scale 1/K.
fn gauss_rule(k: f64, p: [f64; 2], panel: &Panel) -> &'static [(f64, f64)] {
    let l = panel.length();
    let m = panel.midpoint();
    // Distance to the panel's free-surface image (R's singular point).
    let d = (p[0] - m[0]).hypot(p[1] + m[1]);
    if d > 4.0 * l && k * l < 0.5 {
        &GAUSS2
    } else if d > 1.5 * l && k * l < 1.0 {
        &GAUSS4
    } else {
        &GAUSS8
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: ∫ R by 8-point Gauss on 2 × 256 pieces graded as (i/n)⁴
    /// towards the point of the panel nearest the image of P (R's only
    /// singular point, where its gradient is logarithmic).
    fn wave_reference(k: f64, p: [f64; 2], panel: &Panel) -> Influence {
        let n = 256;
        let mut out = Influence::ZERO;
        for half in [*panel, panel.mirrored_in_centreplane()] {
            let (l, t) = (half.length(), half.tangent());
            let image = [p[0] - half.a[0], -p[1] - half.a[1]];
            let nearest = ((image[0] * t[0] + image[1] * t[1]) / l).clamp(0.0, 1.0);
            for (from, to) in [(nearest, 0.0), (nearest, 1.0)] {
                for i in 0..n {
                    let s0 = from + (to - from) * (i as f64 / n as f64).powi(4);
                    let s1 = from + (to - from) * ((i + 1) as f64 / n as f64).powi(4);
                    let piece = Panel {
                        a: half.point(s0),
                        b: half.point(s1),
                    };
                    let lp = piece.length();
                    for &(u, wt) in &GAUSS8 {
                        let r = regular_part(k, p, piece.point(u));
                        out.value += wt * lp * r.value;
                        out.d_dy += wt * lp * r.d_dy;
                        out.d_dz += wt * lp * r.d_dz;
                    }
                }
            }
        }
        out
    }

    fn close(a: Influence, b: Influence, tol: f64) -> bool {
        let scale = a
            .value
            .norm()
            .max(a.d_dy.norm())
            .max(a.d_dz.norm())
            .max(1.0);
        (a.value - b.value).norm() < tol * scale
            && (a.d_dy - b.d_dy).norm() < tol * scale
            && (a.d_dz - b.d_dz).norm() < tol * scale
    }

    #[test]
    fn wave_part_closed_form_matches_fine_quadrature() {
        // Body, lid and crossing panels, near and far, short and long
        // against the wave; field points on the body, on the lid.
        let panels = [
            Panel {
                a: [0.0, -2.0],
                b: [1.0, -2.0],
            },
            Panel {
                a: [3.0, -1.0],
                b: [3.0, 0.0],
            },
            Panel {
                a: [2.0, -1.5],
                b: [3.0, -1.0],
            },
            Panel {
                a: [0.0, 0.0],
                b: [0.5, 0.0],
            },
            Panel {
                a: [2.5, 0.0],
                b: [3.0, 0.0],
            },
        ];
        let points = [
            [0.5, -2.0],
            [3.0, -0.5],
            [0.25, 0.0],
            [2.9, -0.05],
            [1.7, -1.2],
        ];
        for k in [0.0015, 0.005, 0.05, 0.4, 2.0, 9.0] {
            for p in points {
                for panel in &panels {
                    if k * panel.length() < SHORT_PANEL {
                        continue;
                    }
                    let row = wave_row(k, p, &[panel]);
                    let reference = wave_reference(k, p, panel);
                    assert!(
                        close(row[0], reference, 1e-9),
                        "k {k}, p {p:?}, {panel:?}: {:?} vs {reference:?}",
                        row[0]
                    );
                }
            }
        }
    }

    /// The matrix rows ([`wave_matrix_row_into`]: four panels at a time,
    /// the vertex waves from their factors, the split pairs redone) are
    /// the real parts of the general rows ([`wave_row`]) to 1e-12 of the
    /// row's largest entry: Lewis form B/T 3.5, σ 0.95, graded body and a
    /// lid, body rows along the normal and lid rows along z, from K B/2 =
    /// 1e-4 (every panel short against the wave: all by the general path)
    /// through values where only the small top panels are short, to 12,
    /// with field points whose vertical crosses panels.
    #[test]
    fn matrix_rows_are_the_real_parts_of_the_general_rows() {
        use crate::sections::geometry::SectionShape;
        use crate::sections::lewis::LewisForm;
        use crate::sections::spacing::WaterlineGrading;
        let form = LewisForm::fit(3.5, 1.0, 0.95).expect("Lewis form");
        let mesh =
            SectionShape::new(form.contour(16)).mesh_graded(22, 8, WaterlineGrading::DEFAULT);
        let panels: Vec<&Panel> = mesh.body.iter().chain(&mesh.lid).collect();
        let sources = SourceSet::new(&panels);
        let nb = mesh.body.len();
        let (mut split_rows, mut mixed) = (0, false);
        for kb2 in [1e-4, 0.05, 1.0, 6.0, 12.0] {
            let k = kb2 / 1.75;
            let waves = VertexWaves::new(k, &sources);
            // Some panels short against the wave and some not: lanes and
            // single panels in the same rows.
            let short = panels
                .iter()
                .filter(|q| k * q.length() < SHORT_PANEL)
                .count();
            mixed |= short > 0 && short < panels.len();
            for (i, c) in panels.iter().enumerate() {
                let p = c.midpoint();
                let direction = if i < nb { c.normal() } else { [0.0, 1.0] };
                let general = wave_row(k, p, &panels);
                let (mut gradient, mut value) = (Vec::new(), Vec::new());
                let mut scratch = RowScratch::default();
                wave_matrix_row_into(
                    k,
                    p,
                    direction,
                    &sources,
                    &waves,
                    &mut scratch,
                    &mut gradient,
                    Some(&mut value),
                );
                split_rows += usize::from(!scratch.splits.is_empty());
                let scale = general
                    .iter()
                    .map(|e| e.value.norm().max(e.d_dy.norm()).max(e.d_dz.norm()))
                    .fold(1.0, f64::max);
                for (j, e) in general.iter().enumerate() {
                    let expected = direction[0] * e.d_dy.re + direction[1] * e.d_dz.re;
                    assert!(
                        (gradient[j] - expected).abs() <= 1e-12 * scale,
                        "K B/2 {kb2}, row {i}, panel {j}: {} vs {expected}",
                        gradient[j]
                    );
                    assert!(
                        (value[j] - e.value.re).abs() <= 1e-12 * scale,
                        "K B/2 {kb2}, row {i}, panel {j}: {} vs {}",
                        value[j],
                        e.value.re
                    );
                }
            }
        }
        assert!(split_rows > 0 && mixed);
    }

    /// Three joined panels: a bottom, a bilge, a side.
    fn chain() -> [Panel; 3] {
        [
            Panel {
                a: [0.0, -2.0],
                b: [1.5, -2.0],
            },
            Panel {
                a: [1.5, -2.0],
                b: [3.0, -1.0],
            },
            Panel {
                a: [3.0, -1.0],
                b: [3.0, 0.0],
            },
        ]
    }

    /// e^{w̄} of every vertex and of its mirror image from the factors
    /// ([`VertexWaves`], [`waves_at`]) against the exponential of the
    /// argument itself, and the panel moments from the factors against
    /// [`super::super::radiation::wave_moments`]: 1e-14 relative (a few
    /// roundings of products of exponentials).
    #[test]
    fn vertex_waves_factor_the_wave_term() {
        let chain = chain();
        let panels: Vec<&Panel> = chain.iter().collect();
        let sources = SourceSet::new(&panels);
        for k in [0.01, 0.7, 4.0] {
            let waves = VertexWaves::new(k, &sources);
            for p in [
                [0.7, -0.3],
                [2.0, 0.0],
                [3.0, -0.5],
                [1.5, -2.0],
                [-0.4, -1.0],
            ] {
                let field = Complex64::from_polar((k * p[1]).exp(), k * p[0]);
                for (q, source) in sources.vertices.iter().zip(&waves.factors) {
                    let [direct, mirrored] = waves_at(field, p[0], q[0], *source);
                    for (got, image) in [(direct, *q), (mirrored, [-q[0], q[1]])] {
                        let exact = wave_argument(k, p, image).conj().exp();
                        assert!(
                            (got - exact).norm() <= 1e-14 * exact.norm(),
                            "k {k}, {p:?}, {image:?}: {got} vs {exact}"
                        );
                    }
                }
            }
            let moments = waves.panel_moments(k, &sources);
            let reference = crate::sections::radiation::wave_moments(k, &panels);
            for (m, r) in moments.iter().zip(&reference) {
                assert!((m - r).abs() <= 1e-14 * r.abs().max(1e-300), "{m} vs {r}");
            }
        }
    }

    #[test]
    fn logarithmic_row_matches_the_per_panel_closed_form() {
        let chain = chain();
        let sources: Vec<&Panel> = chain.iter().collect();
        for (own, p) in [
            (Some(1), chain[1].midpoint()),
            (None, [0.7, -0.3]),
            (None, [2.0, 0.0]),
        ] {
            for finite in [true, false] {
                let row = logarithmic_row(finite, p, &sources, own);
                let sign = if finite { 1.0 } else { -1.0 };
                for (j, panel) in chain.iter().enumerate() {
                    let mut expected = [0.0; 3];
                    for (h, half) in [*panel, panel.mirrored_in_centreplane()].iter().enumerate() {
                        let d = half.log_integral(p, h == 0 && own == Some(j));
                        let r = half.mirrored_in_free_surface().log_integral(p, false);
                        expected[0] += d.value + sign * r.value;
                        expected[1] += d.d_dy + sign * r.d_dy;
                        expected[2] += d.d_dz + sign * r.d_dz;
                    }
                    for c in 0..3 {
                        assert!(
                            (row[j][c] - expected[c]).abs() < 1e-13 * expected[c].abs().max(1.0),
                            "{p:?} panel {j} component {c}: {} vs {}",
                            row[j][c],
                            expected[c]
                        );
                    }
                }
            }
        }
    }
}
