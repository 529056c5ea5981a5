//! The assembly of one close-fit system's rows (docs/theory.md §4.2): which
//! kernel gives each part of row i of the influence matrix.
//!
//! A row is the wave part (the regular remainder R of the Green function,
//! finite frequency only) plus the logarithmic part (ln r ± ln r₂). Each
//! has a general kernel and faster forms where the structure allows:
//!
//! | part | row | kernel |
//! |---|---|---|
//! | wave | lid row, lid of equal panels | the body sources by the general row kernel on the body alone; the lid sources from the O(n) lid–lid block ([`LidWaveBlock`]) |
//! | wave | any other row | the general row kernel over body and lid sources ([`wave_matrix_row_into`]) |
//! | wave | ω = ∞ | none (rigid lid: the logarithms are the whole kernel) |
//! | logarithms | any row, influences of the mesh cached | the cached row ([`super::radiation::RankineInfluence`]) |
//! | logarithms | lid row, lid of equal panels | zero for the body sources (their ∂/∂z vanishes on z = 0), the lid–lid block for the lid ([`LidLogBlock`]) |
//! | logarithms | any other row | the general closed-form row ([`logarithmic_row_into`]) |
//!
//! [`RowAssembly`] owns this choice, made once per system from the mesh,
//! the frequency and the cache; the solver asks it for each row's parts.

use super::influence::{
    logarithmic_row_into, logarithmic_row_signed_into, wave_matrix_row_into,
    wave_matrix_row_signed_into, LogScratch, RowScratch, SourceSet, VertexWaves,
};
use super::lid_block::{LidLogBlock, LidWaveBlock};
use super::panel::Panel;
use num_complex::Complex64;

/// The kernels of one system's rows (module doc).
pub(super) struct RowAssembly<'a> {
    /// Number of body panels (rows and sources 0 … nb − 1).
    body_panels: usize,
    /// Body then lid source panels, prepared.
    sources: SourceSet,
    /// The wave part, finite frequency only.
    waves: Option<WaveRows>,
    /// The logarithmic part.
    logarithms: LogarithmicRows<'a>,
    /// The centreplane mirror's source density over the panel's: 1 in the
    /// symmetric (heave) problem, −1 in the antisymmetric (sway, roll)
    /// one (docs/theory.md §11).
    mirror: f64,
}

/// The wave part at wavenumber K.
struct WaveRows {
    k: f64,
    vertex_waves: VertexWaves,
    /// The lid rows' split form (a lid of equal panels).
    lid: Option<LidWaveRows>,
}

/// The lid rows' wave part of a lid of equal panels: the body sources by
/// the general kernel on the body alone, the lid block for the lid.
struct LidWaveRows {
    block: LidWaveBlock,
    body: SourceSet,
    body_waves: VertexWaves,
}

/// Where the logarithmic part of a row comes from.
enum LogarithmicRows<'a> {
    /// The mesh's cached influences, row-major, (n × n) entries.
    Cached(&'a [[f64; 3]]),
    /// The lid rows from the lid–lid block, the body rows in general form
    /// (finite frequency, a lid of equal panels).
    LidBlock(LidLogBlock),
    /// Every row in general form; `finite`: ln r + ln r₂ (else ln r − ln r₂).
    General { finite: bool },
}

impl<'a> RowAssembly<'a> {
    /// The assembly of the system on `body` and `lid` panels at wavenumber
    /// `k` (None: ω = ∞, where `lid` must be empty), reusing the mesh's
    /// logarithmic influences `cached` (finite frequency; ignored unless
    /// they have n × n entries).
    pub(super) fn new(
        body: &[Panel],
        lid: &[Panel],
        k: Option<f64>,
        cached: Option<&'a [[f64; 3]]>,
    ) -> RowAssembly<'a> {
        let panels: Vec<&Panel> = body.iter().chain(lid).collect();
        let n = panels.len();
        let sources = SourceSet::new(&panels);
        let waves = k.map(|k| WaveRows {
            k,
            vertex_waves: VertexWaves::new(k, &sources),
            lid: LidWaveBlock::new(k, lid).map(|block| {
                let body = SourceSet::new(&panels[..body.len()]);
                LidWaveRows {
                    block,
                    body_waves: VertexWaves::new(k, &body),
                    body,
                }
            }),
        });
        let logarithms = match (k, cached) {
            (Some(_), Some(entries)) if entries.len() == n * n => LogarithmicRows::Cached(entries),
            (Some(_), _) => LidLogBlock::new(lid).map_or(
                LogarithmicRows::General { finite: true },
                LogarithmicRows::LidBlock,
            ),
            (None, _) => LogarithmicRows::General { finite: false },
        };
        RowAssembly {
            body_panels: body.len(),
            sources,
            waves,
            logarithms,
            mirror: 1.0,
        }
    }

    /// The assembly of the antisymmetric system (mirror density −σ: sway
    /// and roll, docs/theory.md §11) on `body` and `lid` at `k`, reusing
    /// the mesh's antisymmetric logarithmic influences `cached` (finite
    /// frequency; they must be the antisymmetric ones,
    /// `super::antisymmetric::AntisymmetricRankine`). The same kernels with
    /// the mirror halves weighted by −1; the lid rows' body logarithms
    /// still vanish (∂/∂z of ln r + ln r₂ is zero on z = 0 for each half,
    /// [`lid_logarithmic_row`]).
    pub(super) fn antisymmetric(
        body: &[Panel],
        lid: &[Panel],
        k: Option<f64>,
        cached: Option<&'a [[f64; 3]]>,
    ) -> RowAssembly<'a> {
        RowAssembly {
            mirror: -1.0,
            ..RowAssembly::new(body, lid, k, cached)
        }
    }

    /// The mirror's density factor of this system (1 or −1).
    pub(super) fn mirror(&self) -> f64 {
        self.mirror
    }

    /// The panel moments v_j of every source (the columns of the rank-one
    /// imaginary part; zero at ω = ∞).
    pub(super) fn column_factors(&self) -> Vec<f64> {
        match &self.waves {
            Some(w) => w.vertex_waves.panel_moments(w.k, &self.sources),
            None => vec![0.0; self.sources.len()],
        }
    }

    /// Appends the real wave part of row `i` (collocation point `p`,
    /// derivative along `direction`) to `gradient`, and on a body row its
    /// value to `value`; returns the field factor e^{K(z + iy)} of `p`
    /// (None at ω = ∞, where zeros are appended).
    pub(super) fn wave_part(
        &self,
        i: usize,
        p: [f64; 2],
        direction: [f64; 2],
        scratch: &mut RowScratch,
        gradient: &mut Vec<f64>,
        value: Option<&mut Vec<f64>>,
    ) -> Option<Complex64> {
        let n = self.sources.len();
        let Some(waves) = &self.waves else {
            gradient.resize(gradient.len() + n, 0.0);
            if let Some(value) = value {
                value.resize(value.len() + n, 0.0);
            }
            return None;
        };
        let on_body = i < self.body_panels;
        if self.mirror != 1.0 {
            return Some(self.signed_wave_part(waves, i, p, direction, scratch, gradient, value));
        }
        match &waves.lid {
            Some(lid) if !on_body => {
                let field = wave_matrix_row_into(
                    waves.k,
                    p,
                    direction,
                    &lid.body,
                    &lid.body_waves,
                    scratch,
                    gradient,
                    None,
                );
                let row = i - self.body_panels;
                gradient.extend((0..n - self.body_panels).map(|j| lid.block.at(row, j).d_dz.re));
                Some(field)
            }
            _ => Some(wave_matrix_row_into(
                waves.k,
                p,
                direction,
                &self.sources,
                &waves.vertex_waves,
                scratch,
                gradient,
                value,
            )),
        }
    }

    /// [`RowAssembly::wave_part`] of the antisymmetric system.
    #[allow(clippy::too_many_arguments)]
    fn signed_wave_part(
        &self,
        waves: &WaveRows,
        i: usize,
        p: [f64; 2],
        direction: [f64; 2],
        scratch: &mut RowScratch,
        gradient: &mut Vec<f64>,
        value: Option<&mut Vec<f64>>,
    ) -> Complex64 {
        let n = self.sources.len();
        let mirror = self.mirror;
        match &waves.lid {
            Some(lid) if i >= self.body_panels => {
                let field = wave_matrix_row_signed_into(
                    waves.k,
                    mirror,
                    p,
                    direction,
                    &lid.body,
                    &lid.body_waves,
                    scratch,
                    gradient,
                    None,
                );
                let row = i - self.body_panels;
                gradient.extend(
                    (0..n - self.body_panels).map(|j| lid.block.at_signed(row, j, mirror).d_dz.re),
                );
                field
            }
            _ => wave_matrix_row_signed_into(
                waves.k,
                mirror,
                p,
                direction,
                &self.sources,
                &waves.vertex_waves,
                scratch,
                gradient,
                value,
            ),
        }
    }

    /// The logarithmic part of row `i` (collocation point `p`): value,
    /// ∂/∂y, ∂/∂z of every source, from the cache or computed into `row`.
    pub(super) fn logarithmic_part<'b>(
        &'b self,
        i: usize,
        p: [f64; 2],
        scratch: &mut LogScratch,
        row: &'b mut Vec<[f64; 3]>,
    ) -> &'b [[f64; 3]] {
        let n = self.sources.len();
        row.clear();
        if self.mirror != 1.0 {
            let mirror = self.mirror;
            match &self.logarithms {
                LogarithmicRows::Cached(entries) => return &entries[i * n..(i + 1) * n],
                LogarithmicRows::LidBlock(block) if i >= self.body_panels => {
                    row.extend(std::iter::repeat_n([0.0; 3], self.body_panels));
                    block.extend_row_signed(i - self.body_panels, mirror, row);
                }
                LogarithmicRows::LidBlock(_) => logarithmic_row_signed_into(
                    true,
                    mirror,
                    p,
                    &self.sources,
                    Some(i),
                    scratch,
                    row,
                ),
                LogarithmicRows::General { finite } => logarithmic_row_signed_into(
                    *finite,
                    mirror,
                    p,
                    &self.sources,
                    Some(i),
                    scratch,
                    row,
                ),
            }
            return row;
        }
        match &self.logarithms {
            LogarithmicRows::Cached(entries) => return &entries[i * n..(i + 1) * n],
            LogarithmicRows::LidBlock(block) if i >= self.body_panels => {
                lid_logarithmic_row(self.body_panels, block, i - self.body_panels, row)
            }
            LogarithmicRows::LidBlock(_) => {
                logarithmic_row_into(true, p, &self.sources, Some(i), scratch, row)
            }
            LogarithmicRows::General { finite } => {
                logarithmic_row_into(*finite, p, &self.sources, Some(i), scratch, row)
            }
        }
        row
    }
}

/// The logarithmic row (finite frequency) of the midpoint of lid panel
/// `i`, appended to `row`: the lid sources by the lid–lid block; the body
/// sources contribute nothing the lid equation uses. The lid equation
/// takes ∂/∂z only, and on z = 0 the distances to a source point and to
/// its free-surface image are equal, r = r₂, so
///
/// ```text
/// ∂/∂z (ln r + ln r₂) = (z − z_Q)/r² + (z + z_Q)/r₂² = 0   at z = 0
/// ```
///
/// for every source point off the lid: the body sources' ∂/∂z is exactly
/// zero and is stored as such, with their value and ∂/∂y (not used by
/// the lid rows, not computed) also set to zero. A unit test of
/// [`super::radiation`] checks the zero against the general closed-form
/// row. Skipping them saves a quarter of a mesh's logarithmic influences.
pub(super) fn lid_logarithmic_row(
    body_panels: usize,
    block: &LidLogBlock,
    i: usize,
    row: &mut Vec<[f64; 3]>,
) {
    row.extend(std::iter::repeat_n([0.0; 3], body_panels));
    block.extend_row(i, row);
}
