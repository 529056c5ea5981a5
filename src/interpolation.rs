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
        let n = x.len();
        let mut slope = vec![0.0; n];
        if n >= 2 {
            let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
            let d: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
            for i in 1..n - 1 {
                if d[i - 1] * d[i] > 0.0 {
                    let (w1, w2) = (2.0 * h[i] + h[i - 1], h[i] + 2.0 * h[i - 1]);
                    slope[i] = (w1 + w2) / (w1 / d[i - 1] + w2 / d[i]);
                }
            }
            slope[0] = end_slope(
                h[0],
                h.get(1).copied().unwrap_or(h[0]),
                d[0],
                d.get(1).copied().unwrap_or(d[0]),
            );
            slope[n - 1] = end_slope(
                h[n - 2],
                if n > 2 { h[n - 3] } else { h[n - 2] },
                d[n - 2],
                if n > 2 { d[n - 3] } else { d[n - 2] },
            );
        }
        Pchip { x, y, slope }
    }

    /// Value at `t`; outside the data the end values are held constant.
    pub fn at(&self, t: f64) -> f64 {
        let n = self.x.len();
        if n == 1 || t <= self.x[0] {
            return self.y[0];
        }
        if t >= self.x[n - 1] {
            return self.y[n - 1];
        }
        let i = self.x.partition_point(|&xi| xi <= t).clamp(1, n - 1) - 1;
        let h = self.x[i + 1] - self.x[i];
        let s = (t - self.x[i]) / h;
        let (h00, h10) = (
            (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s),
            s * (1.0 - s) * (1.0 - s),
        );
        let (h01, h11) = (s * s * (3.0 - 2.0 * s), s * s * (s - 1.0));
        h00 * self.y[i]
            + h10 * h * self.slope[i]
            + h01 * self.y[i + 1]
            + h11 * h * self.slope[i + 1]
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
}
