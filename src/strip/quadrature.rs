//! Gauss–Legendre quadrature along the hull with the mode shapes ψ_r and
//! slopes ψ_r' = dψ_r/dx evaluated from the finite-element interpolation
//! (not by differencing sampled values).
//!
//! The integration intervals are bounded by every beam node and every
//! breakpoint of the sectional data inside the wetted extent, with 5 points
//! each: exact for polynomial integrands of degree ≤ 9 on each interval
//! (the mode shapes are cubic per element and the sectional data cubic
//! between stations (PCHIP), so ψ_k ψ_l a is integrated exactly).

use crate::beam::DryModes;
use crate::quadrature::GAUSS5;
use crate::simd::weighted_sum;
use num_complex::Complex64;

/// The boundaries of the integration intervals over [`start`, `end`] ∩
/// the beam (`nodes`): every node and breakpoint inside, sorted, without
/// repeats (within 1e-12 of the span).
pub fn integration_cuts(nodes: &[f64], start: f64, end: f64, breakpoints: &[f64]) -> Vec<f64> {
    let (lo, hi) = (start.max(nodes[0]), end.min(nodes[nodes.len() - 1]));
    let mut cuts: Vec<f64> = nodes
        .iter()
        .chain(breakpoints)
        .copied()
        .filter(|&x| x > lo && x < hi)
        .chain([lo, hi])
        .collect();
    cuts.sort_by(f64::total_cmp);
    cuts.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * (hi - lo).abs().max(1.0));
    cuts
}

/// Quadrature points, weights and mode values along the hull.
#[derive(Debug, Clone)]
pub struct HullQuadrature {
    /// Points x_q, m from the AP.
    pub x: Vec<f64>,
    /// Weights w_q, m.
    pub weight: Vec<f64>,
    /// ψ_r(x_q): `shape[q][r]`.
    pub shape: Vec<Vec<f64>>,
    /// ψ_r'(x_q): `slope[q][r]`.
    pub slope: Vec<Vec<f64>>,
    /// Number of zero-weight probe points at the end of the lists.
    pub probes: usize,
    /// w_q ψ_r(x_q) and w_q ψ_r'(x_q), mode-major (`[r][q]` flattened,
    /// quadrature points only): the generalized force of a load is then
    /// one contiguous dot product per mode.
    weighted: [Vec<f64>; 2],
}

impl HullQuadrature {
    /// Quadrature over [`start`, `end`] ∩ the beam, with extra interval
    /// boundaries at `breakpoints` (e.g. hull stations).
    pub fn new(modes: &DryModes, start: f64, end: f64, breakpoints: &[f64]) -> HullQuadrature {
        let cuts = integration_cuts(modes.x(), start, end, breakpoints);
        let n_modes = modes.modes.len();
        let mut q = HullQuadrature {
            x: Vec::new(),
            weight: Vec::new(),
            shape: Vec::new(),
            slope: Vec::new(),
            probes: 0,
            weighted: [Vec::new(), Vec::new()],
        };
        for w in cuts.windows(2) {
            let h = w[1] - w[0];
            if h <= 0.0 {
                continue;
            }
            for (t, wt) in GAUSS5 {
                let x = w[0] + t * h;
                q.x.push(x);
                q.weight.push(wt * h);
                q.shape
                    .push((0..n_modes).map(|r| modes.deflection_at(r, x)).collect());
                q.slope
                    .push((0..n_modes).map(|r| modes.slope_at(r, x)).collect());
            }
        }
        q.weighted = [&q.shape, &q.slope].map(|values| {
            (0..n_modes)
                .flat_map(|r| values.iter().zip(&q.weight).map(move |(v, w)| w * v[r]))
                .collect()
        });
        q
    }

    /// Appends zero-weight points ("probes") at `xs` inside the hull:
    /// they contribute nothing to any integral, but every sectional
    /// quantity evaluated on the quadrature is then also known there (the
    /// response stage needs loads at its cuts).
    pub fn add_probes(&mut self, modes: &DryModes, xs: &[f64]) {
        let (lo, hi) = match (self.x.first(), self.x.last()) {
            (Some(&a), Some(&b)) => (a, b),
            _ => return,
        };
        for &x in xs {
            let x = x.clamp(lo, hi);
            self.x.push(x);
            self.weight.push(0.0);
            let n = self.modes();
            self.shape
                .push((0..n).map(|r| modes.deflection_at(r, x)).collect());
            self.slope
                .push((0..n).map(|r| modes.slope_at(r, x)).collect());
            self.probes += 1;
        }
    }

    /// Index of the first probe point (they follow the quadrature points).
    pub fn first_probe(&self) -> usize {
        self.x.len() - self.probes
    }

    /// Generalized force of a distributed load written in the weak form of
    /// strip theory, F_k = ∫ (ψ_k P + ψ_k' R) dx, from P and R at the
    /// quadrature points (N/m and N; `r` None for R = 0). The physical load
    /// it stands for is the distributed force P − R' plus the end forces
    /// −R(x_A) and +R(x_F) (integration by parts);
    /// [`crate::response::loads`] sums it that way.
    pub fn generalized_force(&self, p: &[Complex64], r: Option<&[Complex64]>) -> Vec<Complex64> {
        let n = self.first_probe();
        let project = |weighted: &[f64], load: &[Complex64]| -> Vec<Complex64> {
            weighted
                .chunks_exact(n.max(1))
                .map(|w_psi| weighted_sum(w_psi, &load[..n]))
                .collect()
        };
        let mut f = project(&self.weighted[0], p);
        if let Some(r) = r {
            for (fk, rk) in f.iter_mut().zip(project(&self.weighted[1], r)) {
                *fk += rk;
            }
        }
        f.resize(self.modes(), Complex64::new(0.0, 0.0));
        f
    }

    /// Number of modes.
    pub fn modes(&self) -> usize {
        self.shape.first().map(Vec::len).unwrap_or(0)
    }
}
