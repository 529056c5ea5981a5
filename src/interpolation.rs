//! Monotone piecewise-cubic Hermite interpolation (PCHIP; Fritsch &
//! Carlson 1980, with the Fritsch–Butland harmonic-mean slopes): C¹,
//! exact for linear data, and free of overshoot between samples, so that
//! interpolated added mass and damping keep the sign and the extrema of
//! the computed values.

/// A PCHIP interpolant through (x_i, y_i), x strictly increasing.
#[derive(Debug, Clone, PartialEq)]
pub struct Pchip {
    x: Vec<f64>,
    y: Vec<f64>,
    slope: Vec<f64>,
}

impl Pchip {
    /// Interpolant through at least one point (a single point gives a
    /// constant). `x` must be strictly increasing and as long as `y`.
    pub fn new(x: Vec<f64>, y: Vec<f64>) -> Pchip {
        let slope = pchip_slopes(&x, &y);
        Pchip { x, y, slope }
    }

    /// Value at `t`; outside the data the end values are held constant.
    pub fn at(&self, t: f64) -> f64 {
        self.evaluate(&HermiteWeights::new(&self.x, t))
    }

    /// The Hermite weights of `t` on this interpolant's knots.
    pub fn weights_at(&self, t: f64) -> HermiteWeights {
        HermiteWeights::new(&self.x, t)
    }

    /// Value from the Hermite weights of a point on this interpolant's
    /// knots (see [`HermiteWeights::new`]): lets many interpolants on the
    /// same knots share one interval search.
    pub fn evaluate(&self, h: &HermiteWeights) -> f64 {
        h.combine(&self.y, &self.slope)
    }
}

/// The Fritsch–Butland slopes of the PCHIP through (x_i, y_i).
pub fn pchip_slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let mut slope = vec![0.0; x.len()];
    pchip_slopes_into(x, y, &mut slope);
    slope
}

/// [`pchip_slopes`] into `slope` (as long as `x`), without allocating.
pub fn pchip_slopes_into(x: &[f64], y: &[f64], slope: &mut [f64]) {
    let n = x.len();
    slope.fill(0.0);
    if n < 2 {
        return;
    }
    let h = |i: usize| x[i + 1] - x[i];
    let d = |i: usize| (y[i + 1] - y[i]) / h(i);
    // Each secant once, carried from one interior knot to the next.
    let mut d0 = d(0);
    for (i, slope) in slope.iter_mut().enumerate().take(n - 1).skip(1) {
        let d1 = d(i);
        if d0 * d1 > 0.0 {
            let (w1, w2) = (2.0 * h(i) + h(i - 1), h(i) + 2.0 * h(i - 1));
            *slope = (w1 + w2) / (w1 / d0 + w2 / d1);
        }
        d0 = d1;
    }
    // One-sided three-point ends (two points: the chord).
    let (first, last) = if n > 2 { (1, n - 3) } else { (0, 0) };
    slope[0] = end_slope(h(0), h(first), d(0), d(first));
    slope[n - 1] = end_slope(h(n - 2), h(last), d(n - 2), d(last));
}

/// A point t in cell [x_i, x_{i+1}] of a knot grid and its cubic Hermite
/// weights: p(t) = w₀ y_i + w₁ s_i + w₂ y_{i+1} + w₃ s_{i+1} for any
/// values y and slopes s on those knots (held constant outside the grid).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HermiteWeights {
    /// Cell index i.
    pub cell: usize,
    /// w₀ … w₃.
    pub weights: [f64; 4],
}

impl HermiteWeights {
    /// The weights of `t` on the strictly increasing `knots` (at least one).
    pub fn new(knots: &[f64], t: f64) -> HermiteWeights {
        let n = knots.len();
        if n == 1 || t <= knots[0] {
            return HermiteWeights {
                cell: 0,
                weights: [1.0, 0.0, 0.0, 0.0],
            };
        }
        if t >= knots[n - 1] {
            return HermiteWeights {
                cell: n - 2,
                weights: [0.0, 0.0, 1.0, 0.0],
            };
        }
        let i = knots.partition_point(|&xi| xi <= t).clamp(1, n - 1) - 1;
        let h = knots[i + 1] - knots[i];
        let s = (t - knots[i]) / h;
        HermiteWeights {
            cell: i,
            weights: [
                (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s),
                h * s * (1.0 - s) * (1.0 - s),
                s * s * (3.0 - 2.0 * s),
                h * s * s * (s - 1.0),
            ],
        }
    }

    /// p(t) for knot values `y` and slopes `slope`.
    pub fn combine(&self, y: &[f64], slope: &[f64]) -> f64 {
        let (i, w) = (self.cell, &self.weights);
        if w[2] == 0.0 && w[3] == 0.0 {
            return w[0] * y[i] + w[1] * slope[i];
        }
        w[0] * y[i] + w[1] * slope[i] + w[2] * y[i + 1] + w[3] * slope[i + 1]
    }
}

/// PCHIP interpolation from fixed knots to fixed points: the interval
/// search and the Hermite weights of every point are done once, so that
/// each new set of knot values costs its slopes (O(knots)) and four
/// multiply-adds per point.
#[derive(Debug, Clone, PartialEq)]
pub struct PchipSampler {
    knots: Vec<f64>,
    points: Vec<HermiteWeights>,
}

impl PchipSampler {
    /// Sampler from `knots` (strictly increasing, at least one) to `points`.
    pub fn new(knots: Vec<f64>, points: &[f64]) -> PchipSampler {
        let points = points
            .iter()
            .map(|&t| HermiteWeights::new(&knots, t))
            .collect();
        PchipSampler { knots, points }
    }

    /// The knots.
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    /// The Hermite weights of every point.
    pub fn points(&self) -> &[HermiteWeights] {
        &self.points
    }

    /// The PCHIP through (knots, `values`) at every point, with the slopes
    /// it used.
    pub fn sample_with_slopes(&self, values: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let slope = pchip_slopes(&self.knots, values);
        let sampled = self
            .points
            .iter()
            .map(|h| h.combine(values, &slope))
            .collect();
        (sampled, slope)
    }

    /// The PCHIP through (knots, `values`) at every point.
    pub fn sample(&self, values: &[f64]) -> Vec<f64> {
        self.sample_with_slopes(values).0
    }
}

/// One-sided three-point end slope, limited to keep monotonicity.
fn end_slope(h0: f64, h1: f64, d0: f64, d1: f64) -> f64 {
    let s = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if s * d0 <= 0.0 {
        0.0
    } else if d0 * d1 <= 0.0 && s.abs() > 3.0 * d0.abs() {
        3.0 * d0
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_for_linear_data_and_through_the_samples() {
        let x = vec![0.0, 0.5, 2.0, 3.0, 7.0];
        let p = Pchip::new(x.clone(), x.iter().map(|v| 3.0 - 2.0 * v).collect());
        for t in [0.0, 0.2, 1.3, 2.9, 5.5, 7.0] {
            assert!((p.at(t) - (3.0 - 2.0 * t)).abs() < 1e-13);
        }
        let q = Pchip::new(x.clone(), vec![1.0, 4.0, -2.0, 0.5, 9.0]);
        for (xi, yi) in x.iter().zip([1.0, 4.0, -2.0, 0.5, 9.0]) {
            assert!((q.at(*xi) - yi).abs() < 1e-13);
        }
    }

    #[test]
    fn no_overshoot_on_monotone_data() {
        let x: Vec<f64> = (0..6).map(f64::from).collect();
        let y = vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
        let p = Pchip::new(x, y);
        for k in 0..=500 {
            let v = p.at(k as f64 / 100.0);
            assert!((-1e-15..=1.0 + 1e-15).contains(&v), "{v}");
        }
    }

    #[test]
    fn sampler_and_shared_weights_equal_direct_evaluation() {
        let x = vec![0.0, 0.5, 2.0, 3.0, 7.0];
        let y = vec![1.0, 4.0, -2.0, 0.5, 9.0];
        let p = Pchip::new(x.clone(), y.clone());
        let points: Vec<f64> = (0..=90).map(|k| -1.0 + k as f64 * 0.1).collect();
        let sampled = PchipSampler::new(x.clone(), &points).sample(&y);
        for (t, v) in points.iter().zip(&sampled) {
            // The direct Hermite form, independent of HermiteWeights.
            let direct = if *t <= 0.0 {
                1.0
            } else if *t >= 7.0 {
                9.0
            } else {
                let i = x.iter().rposition(|&xi| xi <= *t).unwrap().min(3);
                let (h, s) = (x[i + 1] - x[i], (t - x[i]) / (x[i + 1] - x[i]));
                let sl = pchip_slopes(&x, &y);
                (2.0 * s.powi(3) - 3.0 * s * s + 1.0) * y[i]
                    + (s.powi(3) - 2.0 * s * s + s) * h * sl[i]
                    + (-2.0 * s.powi(3) + 3.0 * s * s) * y[i + 1]
                    + (s.powi(3) - s * s) * h * sl[i + 1]
            };
            assert!((v - direct).abs() < 1e-13, "{t}: {v} vs {direct}");
            assert!((p.at(*t) - v).abs() < 1e-15);
        }
    }
}
