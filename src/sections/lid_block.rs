//! The lid–lid blocks of the influence matrix, wave part and logarithmic
//! part (docs/theory.md §4.3, irregular-frequency removal), from O(n) values
//! instead of O(n²).
//!
//! The lid of a mesh ([`super::geometry::SectionShape::mesh`]) is n equal
//! panels of width h from the centreplane to the waterline, its field
//! points the midpoints y_i = (i + ½)h. Source and field point both lie
//! on z = 0, where the regular part R depends on y − y_Q only, so the wave
//! integral over lid panel j seen from midpoint i is W(i − j), and over its
//! centreplane mirror [−(j+1)h, −jh] it is W(i + j + 1), with
//!
//! ```text
//! W(m) = ∫_{−mh}^{(1−m)h} R(y = h/2, y_Q; z = z_Q = 0) dy_Q,   m = 1 − n … 2n − 1
//! ```
//!
//! (value and both gradient components; every one is invariant under a
//! shift in y). The 3n − 1 integrals W(m) form one chain of panels seen
//! from y = h/2 and share its 3n vertex evaluations, against 2n(n + 1)
//! evaluations for the n lid rows of the general influence rows
//! ([`super::influence::wave_row_into`]); the lid–lid block is about a sixth
//! of the wave evaluations of a section solve.

use super::influence::{wave_argument, wave_half, wave_terms_of, Influence, PreparedPanel};
use super::panel::Panel;

/// W(m) of one lid at one wavenumber.
#[derive(Debug, Clone)]
pub struct LidWaveBlock {
    /// Lid panels n.
    panels: usize,
    /// W(m) for m = 1 − n … 2n − 1, at index m + n − 1.
    integrals: Vec<Influence>,
}

impl LidWaveBlock {
    /// The block of `lid` at wavenumber `k` > 0, or None when the lid is not
    /// n equal panels on z = 0 from y = 0 (to 1e-12 of its width), where
    /// the general rows apply.
    pub fn new(k: f64, lid: &[Panel]) -> Option<LidWaveBlock> {
        let (n, h) = equal_lid(lid)?;
        let p = [0.5 * h, 0.0];
        // The chain of W(2n − 1), …, W(1 − n): 3n vertices increasing
        // from −(2n − 1)h to n h; panel v runs from vertex v to v + 1,
        // i.e. m = 2n − 1 − v.
        let vertices: Vec<[f64; 2]> = (0..3 * n)
            .map(|v| [(v as f64 - (2 * n - 1) as f64) * h, 0.0])
            .collect();
        let arguments: Vec<_> = vertices.iter().map(|&q| wave_argument(k, p, q)).collect();
        let terms = wave_terms_of(&arguments);
        let two_ln_k = 2.0 * k.ln();
        let mut integrals: Vec<Influence> = (0..3 * n - 1)
            .map(|v| {
                let half = PreparedPanel::new(Panel {
                    a: vertices[v],
                    b: vertices[v + 1],
                });
                wave_half(k, two_ln_k, p, &half, &terms[v], &terms[v + 1], None)
            })
            .collect();
        integrals.reverse();
        Some(LidWaveBlock {
            panels: n,
            integrals,
        })
    }

    /// The wave part of lid panel `j` and its mirror seen from the midpoint
    /// of lid panel `i`.
    pub fn at(&self, i: usize, j: usize) -> Influence {
        let [direct, mirror] = block_indices(self.panels, i, j);
        self.integrals[direct].plus(self.integrals[mirror])
    }

    /// [`LidWaveBlock::at`] with the mirror's density `mirror` times the
    /// panel's (−1: the antisymmetric problem, docs/theory.md §11).
    pub fn at_signed(&self, i: usize, j: usize, mirror: f64) -> Influence {
        let [direct, image] = block_indices(self.panels, i, j);
        self.integrals[direct].plus(self.integrals[image].scaled(mirror))
    }
}

/// The lid–lid block of the logarithmic influence (ln r + ln r₂, finite
/// frequency), by the same structure as [`LidWaveBlock`]: with source and
/// field point on z = 0 a lid panel is its own image and η = 0, so the
/// part of segment [y_A, y_B] seen from y (u₀ = y_A − y, u₁ = y_B − y) is
/// twice
///
/// ```text
/// ∫ ln|y − y_Q| dy_Q = u₁ ln|u₁| − u₀ ln|u₀| − (u₁ − u₀),
/// ∂/∂y = ln|u₀| − ln|u₁|,   ∂/∂z = −α  (α = π on the panel itself, else 0)
/// ```
///
/// ([`super::influence`]'s panel formula with t = (1, 0), ν = (0, −1)).
#[derive(Debug, Clone)]
pub struct LidLogBlock {
    panels: usize,
    /// L(m) for m = 1 − n … 2n − 1, at index m + n − 1.
    integrals: Vec<[f64; 3]>,
}

impl LidLogBlock {
    /// The block of `lid` (None unless equal panels on z = 0 from y = 0,
    /// as [`LidWaveBlock::new`]).
    pub fn new(lid: &[Panel]) -> Option<LidLogBlock> {
        let (n, h) = equal_lid(lid)?;
        let integrals = (0..3 * n - 1)
            .map(|r| {
                let m = r as f64 - (n as f64 - 1.0);
                // Segment [−m h, (1 − m) h] seen from h/2.
                let (u0, u1) = ((-m - 0.5) * h, (0.5 - m) * h);
                let u_ln = |u: f64| if u == 0.0 { 0.0 } else { u * u.abs().ln() };
                let alpha = if r == n - 1 {
                    std::f64::consts::PI
                } else {
                    0.0
                };
                [
                    2.0 * (u_ln(u1) - u_ln(u0) - h),
                    2.0 * (u0.abs().ln() - u1.abs().ln()),
                    -2.0 * alpha,
                ]
            })
            .collect();
        Some(LidLogBlock {
            panels: n,
            integrals,
        })
    }

    /// The logarithmic part of lid panel `j` and its mirror seen from the
    /// midpoint of lid panel `i`.
    pub fn at(&self, i: usize, j: usize) -> [f64; 3] {
        let [direct, mirror] = block_indices(self.panels, i, j);
        let (a, b) = (self.integrals[direct], self.integrals[mirror]);
        [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
    }

    /// Appends the lid sources' part of the row of lid field point `i`.
    pub fn extend_row(&self, i: usize, row: &mut Vec<[f64; 3]>) {
        row.extend((0..self.panels).map(|j| self.at(i, j)));
    }

    /// [`LidLogBlock::extend_row`] with the mirror's density `mirror` times
    /// the panel's (−1: the antisymmetric problem).
    pub fn extend_row_signed(&self, i: usize, mirror: f64, row: &mut Vec<[f64; 3]>) {
        row.extend((0..self.panels).map(|j| {
            let [direct, image] = block_indices(self.panels, i, j);
            let (a, b) = (self.integrals[direct], self.integrals[image]);
            [
                a[0] + mirror * b[0],
                a[1] + mirror * b[1],
                a[2] + mirror * b[2],
            ]
        }));
    }
}

/// Where lid panel `j` (m = i − j) and its mirror (m = i + j + 1) seen
/// from lid midpoint `i` are stored, at index m + n − 1 of n panels.
fn block_indices(n: usize, i: usize, j: usize) -> [usize; 2] {
    [i + n - 1 - j, i + j + n]
}

/// Panel count n and width h of a lid of n equal panels on z = 0 from
/// y = 0 (to 1e-12 of its width), else None.
fn equal_lid(lid: &[Panel]) -> Option<(usize, f64)> {
    let n = lid.len();
    let width = lid.last()?.b[0];
    let h = width / n as f64;
    let uniform = lid.iter().enumerate().all(|(j, panel)| {
        let close = |y: f64, at: usize| (y - at as f64 * h).abs() <= 1e-12 * width;
        close(panel.a[0], j) && close(panel.b[0], j + 1) && panel.a[1] == 0.0 && panel.b[1] == 0.0
    });
    (uniform && width > 0.0).then_some((n, h))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sections::geometry::SectionShape;
    use crate::sections::influence::wave_row;

    /// Each entry equals the general row's, on the lid of a real mesh
    /// and its refinement, from long to short waves: to 1e-12 in closed
    /// form; to 1e-9 (the quadrature's accuracy, `influence`) where the
    /// panels are short against the wave and integrated by Gauss rules,
    /// whose choice at a distance of exactly 4 panel lengths can fall
    /// either way with the last bit of the vertex positions.
    #[test]
    fn block_equals_the_general_rows() {
        let shape = SectionShape::new(vec![[0.0, -2.0], [2.5, -2.0], [3.0, -1.5], [3.0, 0.0]]);
        for mesh in [shape.mesh(12, 5), shape.mesh(12, 5).refined()] {
            let lid: Vec<&Panel> = mesh.lid.iter().collect();
            for k in [1e-4, 0.02, 0.7, 3.0, 12.0] {
                let short = k * mesh.lid[0].length() < crate::sections::influence::SHORT_PANEL;
                let tolerance = if short { 1e-9 } else { 1e-12 };
                let block = LidWaveBlock::new(k, &mesh.lid).expect("equal lid panels");
                for (i, panel) in mesh.lid.iter().enumerate() {
                    let row = wave_row(k, panel.midpoint(), &lid);
                    for (j, general) in row.iter().enumerate() {
                        let fast = block.at(i, j);
                        let scale = general.value.norm().max(general.d_dz.norm()).max(1.0);
                        for (a, b) in [
                            (fast.value, general.value),
                            (fast.d_dy, general.d_dy),
                            (fast.d_dz, general.d_dz),
                        ] {
                            assert!(
                                (a - b).norm() < tolerance * scale,
                                "k {k} i {i} j {j}: {a} vs {b}"
                            );
                        }
                    }
                }
            }
        }
    }

    /// The logarithmic block equals the general rows to 1e-13.
    #[test]
    fn log_block_equals_the_general_rows() {
        let shape = SectionShape::new(vec![[0.0, -2.0], [2.5, -2.0], [3.0, -1.5], [3.0, 0.0]]);
        for mesh in [shape.mesh(12, 5), shape.mesh(12, 5).refined()] {
            let lid: Vec<&Panel> = mesh.lid.iter().collect();
            let block = LidLogBlock::new(&mesh.lid).expect("equal lid panels");
            for (i, panel) in mesh.lid.iter().enumerate() {
                let row = crate::sections::influence::logarithmic_row(
                    true,
                    panel.midpoint(),
                    &lid,
                    Some(i),
                );
                for (j, general) in row.iter().enumerate() {
                    let fast = block.at(i, j);
                    for c in 0..3 {
                        assert!(
                            (fast[c] - general[c]).abs() < 1e-13 * general[c].abs().max(1.0),
                            "i {i} j {j} component {c}: {} vs {}",
                            fast[c],
                            general[c]
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn unequal_lids_are_left_to_the_general_rows() {
        let lid = [
            Panel {
                a: [0.0, 0.0],
                b: [1.0, 0.0],
            },
            Panel {
                a: [1.0, 0.0],
                b: [3.0, 0.0],
            },
        ];
        assert!(LidWaveBlock::new(1.0, &lid).is_none());
        assert!(LidLogBlock::new(&lid).is_none());
        assert!(LidWaveBlock::new(1.0, &[]).is_none());
    }
}
