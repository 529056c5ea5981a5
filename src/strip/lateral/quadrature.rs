//! Gauss–Legendre quadrature along the hull with the two components of
//! every lateral mode, u_k = [η_k, φ_k] (lateral displacement of the
//! section's waterline centre and roll), and their slopes u_k' = du_k/dx,
//! from the finite-element interpolation of the mode (docs/theory.md §11.3).
//!
//! The intervals are bounded by every beam node and every breakpoint
//! (hull stations, load cuts) inside the wetted extent, 5 points each, as
//! the vertical [`crate::strip::HullQuadrature`].

use crate::quadrature::GAUSS5;
use crate::strip::quadrature::integration_cuts;

/// What lateral strip theory needs of a set of modes.
pub trait LateralShapes {
    /// Number of modes.
    fn mode_count(&self) -> usize;
    /// Beam nodes, m from the AP (the integration breaks there).
    fn nodes(&self) -> &[f64];
    /// [η_r(x), φ_r(x)]: lateral displacement of the waterline centre (m
    /// per unit ξ_r) and roll (rad per unit ξ_r) of mode r at x.
    fn components_at(&self, r: usize, x: f64) -> [f64; 2];
    /// [η_r'(x), φ_r'(x)].
    fn component_slopes_at(&self, r: usize, x: f64) -> [f64; 2];
}

/// Quadrature points, weights and the two mode components along the hull.
#[derive(Debug, Clone)]
pub struct LateralQuadrature {
    /// Points x_q, m from the AP.
    pub x: Vec<f64>,
    /// Weights w_q, m (zero for probes).
    pub weight: Vec<f64>,
    /// u_r(x_q) = [η, φ]: `shape[q][r]`.
    pub shape: Vec<Vec<[f64; 2]>>,
    /// u_r'(x_q): `slope[q][r]`.
    pub slope: Vec<Vec<[f64; 2]>>,
    /// Number of zero-weight probe points at the end of the lists.
    pub probes: usize,
}

impl LateralQuadrature {
    /// Quadrature over [`start`, `end`] ∩ the beam with extra interval
    /// boundaries at `breakpoints`.
    pub fn new(
        modes: &dyn LateralShapes,
        start: f64,
        end: f64,
        breakpoints: &[f64],
    ) -> LateralQuadrature {
        let cuts = integration_cuts(modes.nodes(), start, end, breakpoints);
        let mut q = LateralQuadrature {
            x: Vec::new(),
            weight: Vec::new(),
            shape: Vec::new(),
            slope: Vec::new(),
            probes: 0,
        };
        for w in cuts.windows(2) {
            let h = w[1] - w[0];
            if h <= 0.0 {
                continue;
            }
            for (t, wt) in GAUSS5 {
                q.push(modes, w[0] + t * h, wt * h);
            }
        }
        q
    }

    /// Appends zero-weight probe points at `xs` (clamped to the hull): they
    /// add nothing to any integral, but sectional quantities are then
    /// known there.
    pub fn add_probes(&mut self, modes: &dyn LateralShapes, xs: &[f64]) {
        let (lo, hi) = match (self.x.first(), self.x.last()) {
            (Some(&a), Some(&b)) => (a, b),
            _ => return,
        };
        for &x in xs {
            self.push(modes, x.clamp(lo, hi), 0.0);
            self.probes += 1;
        }
    }

    fn push(&mut self, modes: &dyn LateralShapes, x: f64, weight: f64) {
        let n = modes.mode_count();
        self.x.push(x);
        self.weight.push(weight);
        self.shape
            .push((0..n).map(|r| modes.components_at(r, x)).collect());
        self.slope
            .push((0..n).map(|r| modes.component_slopes_at(r, x)).collect());
    }

    /// Number of modes.
    pub fn modes(&self) -> usize {
        self.shape.first().map(Vec::len).unwrap_or(0)
    }
}
