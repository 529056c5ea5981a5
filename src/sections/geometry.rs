//! Section geometry: the starboard half-contour of a symmetric section,
//! from the keel on the centreplane (y = 0) up to the waterline (z = 0),
//! and its panelisation into body panels and interior free-surface ("lid")
//! panels for irregular-frequency removal (THEORY.md §4).

use super::panel::Panel;

/// A symmetric section below the waterline, in engine coordinates
/// (y to port, z up, z = 0 the calm waterline).
#[derive(Debug, Clone, PartialEq)]
pub struct SectionShape {
    /// Half-contour vertices [y, z], keel (y = 0) to waterline (z = 0),
    /// y ≥ 0 and z non-decreasing.
    points: Vec<[f64; 2]>,
}

/// The panels of a section for one discretisation.
#[derive(Debug, Clone, PartialEq)]
pub struct SectionMesh {
    /// Body panels, keel to waterline (normal into the fluid).
    pub body: Vec<Panel>,
    /// Lid panels on z = 0 from the centreplane to the waterline point
    /// (empty when irregular-frequency removal is off).
    pub lid: Vec<Panel>,
}

impl SectionShape {
    /// A shape from validated vertices (keel to waterline).
    pub fn new(points: Vec<[f64; 2]>) -> Self {
        Self { points }
    }

    /// Half-contour vertices.
    pub fn points(&self) -> &[[f64; 2]] {
        &self.points
    }

    /// Waterline beam B.
    pub fn beam(&self) -> f64 {
        2.0 * self.points[self.points.len() - 1][0]
    }

    /// Draft T (depth of the lowest point).
    pub fn draft(&self) -> f64 {
        -self.points.iter().map(|p| p[1]).fold(0.0, f64::min)
    }

    /// Sectional area below the waterline (both sides), m².
    pub fn area(&self) -> f64 {
        // Shoelace over the half contour closed along z = 0 and y = 0.
        let mut twice = 0.0;
        let pts = &self.points;
        for w in pts.windows(2) {
            twice += w[0][0] * w[1][1] - w[1][0] * w[0][1];
        }
        // Closing edges (waterline point → origin → keel) contribute
        // y·z terms that vanish because y = 0 or z = 0 there.
        twice.abs()
    }

    /// Contour length of the half section.
    pub fn half_girth(&self) -> f64 {
        self.points
            .windows(2)
            .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
            .sum()
    }

    /// Panels: about `n` on the body, distributed by length with every
    /// vertex a panel end (each segment gets at least one panel), and
    /// `lid` equal panels on the interior waterline (0 for none).
    pub fn mesh(&self, n: usize, lid: usize) -> SectionMesh {
        self.mesh_graded(n, lid, 1.0)
    }

    /// Panels graded towards the waterline: about `n` on the body, equal
    /// steps in u = 1 − (1 − s/S)^{1/p} (s the arc length from the keel, S
    /// the half girth, p = `grading` ≥ 1; p = 1 is [`SectionShape::mesh`]),
    /// so that a panel at arc length s is about p (1 − s/S)^{(p−1)/p} S/n
    /// long and the last one at the waterline S/n^p. Every vertex stays a
    /// panel end: a segment gets max(1, round(n Δu)) panels, equal in u.
    /// Why: the radiated wave, and with it the damping and the wave
    /// excitation, comes from the top 1/K of the section, where the
    /// potential varies as e^{Kz}; at ω²B/(2g) ≈ 6 equal panels leave
    /// only a few of them there (tests/sections/high_frequency.rs).
    pub fn mesh_graded(&self, n: usize, lid: usize, grading: f64) -> SectionMesh {
        let lengths: Vec<f64> = self
            .points
            .windows(2)
            .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
            .collect();
        let total: f64 = lengths.iter().sum();
        let p = if grading.is_finite() {
            grading.max(1.0)
        } else {
            1.0
        };
        let u_of = |s: f64| 1.0 - (1.0 - (s / total).clamp(0.0, 1.0)).powf(1.0 / p);
        let s_of = |u: f64| total * (1.0 - (1.0 - u).powf(p));
        let mut body = Vec::new();
        let mut s_a = 0.0;
        for (w, &len) in self.points.windows(2).zip(&lengths) {
            if len <= 0.0 {
                continue;
            }
            let panel = Panel { a: w[0], b: w[1] };
            if p == 1.0 {
                let k = ((n as f64 * len / total).round() as usize).max(1);
                body.extend(split(panel, k));
            } else {
                let (u_a, u_b) = (u_of(s_a), u_of(s_a + len));
                let k = ((n as f64 * (u_b - u_a)).round() as usize).max(1);
                let at = |j: usize| (s_of(u_a + (u_b - u_a) * j as f64 / k as f64) - s_a) / len;
                body.extend((0..k).map(|j| Panel {
                    a: if j == 0 { panel.a } else { panel.point(at(j)) },
                    b: if j + 1 == k {
                        panel.b
                    } else {
                        panel.point(at(j + 1))
                    },
                }));
            }
            s_a += len;
        }
        let half_beam = 0.5 * self.beam();
        let lid = if lid > 0 && half_beam > 0.0 {
            split(
                Panel {
                    a: [0.0, 0.0],
                    b: [half_beam, 0.0],
                },
                lid,
            )
        } else {
            Vec::new()
        };
        SectionMesh { body, lid }
    }
}

impl SectionMesh {
    /// Every panel split in two at its midpoint (the nested fine mesh of a
    /// Richardson pair).
    pub fn refined(&self) -> SectionMesh {
        let halve = |v: &[Panel]| v.iter().flat_map(|p| split(*p, 2)).collect();
        SectionMesh {
            body: halve(&self.body),
            lid: halve(&self.lid),
        }
    }
}

fn split(p: Panel, k: usize) -> Vec<Panel> {
    (0..k)
        .map(|i| Panel {
            a: p.point(i as f64 / k as f64),
            b: if i + 1 == k {
                p.b
            } else {
                p.point((i + 1) as f64 / k as f64)
            },
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn box_properties_and_mesh() {
        let s = SectionShape::new(vec![[0.0, -2.0], [3.0, -2.0], [3.0, 0.0]]);
        assert_eq!((s.beam(), s.draft()), (6.0, 2.0));
        assert!((s.area() - 12.0).abs() < 1e-12);
        let m = s.mesh(10, 3);
        assert_eq!(m.body.len(), 10);
        assert_eq!(m.lid.len(), 3);
        let total: f64 = m.body.iter().map(|p| p.length()).sum();
        assert!((total - 5.0).abs() < 1e-12);
        assert_eq!(m.refined().body.len(), 20);
    }
}
