//! Statistics of simulated records (docs/theory.md §10.7): RMS, mean
//! zero up-crossing period, extremes; the complex amplitude of a
//! steady harmonic (least squares over whole periods); the frequency and
//! damping ratio of a free decay (the matrix-pencil method of Hua & Sarkar
//! 1990); band-averaged spectral densities.

use nalgebra::DMatrix;
use num_complex::Complex64;
use rustfft::FftPlanner;

/// Statistics of one record.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SeriesStatistics {
    /// Mean.
    pub mean: f64,
    /// RMS about the mean.
    pub rms: f64,
    /// Mean period between up-crossings of the mean, s (∞ without two).
    pub zero_crossing_period: f64,
    /// Largest value.
    pub maximum: f64,
    /// Smallest value.
    pub minimum: f64,
}

/// The statistics of `x` sampled `step` apart.
pub fn series_statistics(x: &[f64], step: f64) -> SeriesStatistics {
    let n = x.len().max(1) as f64;
    let mean = x.iter().sum::<f64>() / n;
    let rms = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt();
    let ups: Vec<usize> = x
        .windows(2)
        .enumerate()
        .filter(|(_, w)| w[0] < mean && w[1] >= mean)
        .map(|(i, _)| i)
        .collect();
    let zero_crossing_period = if ups.len() >= 2 {
        (ups[ups.len() - 1] - ups[0]) as f64 * step / (ups.len() - 1) as f64
    } else {
        f64::INFINITY
    };
    SeriesStatistics {
        mean,
        rms,
        zero_crossing_period,
        maximum: x.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        minimum: x.iter().copied().fold(f64::INFINITY, f64::min),
    }
}

/// The complex amplitude Y of y(t) ≈ c + Re{Y e^{iωt}} by least squares
/// over the last `periods` whole periods of `x` (samples `step` apart, t = j·step).
pub fn harmonic_amplitude(x: &[f64], step: f64, omega: f64, periods: usize) -> Complex64 {
    let w = omega.abs();
    let span = (periods as f64 * 2.0 * std::f64::consts::PI / w / step).round() as usize;
    let start = x.len().saturating_sub(span + 1);
    // Normal equations of [1, cos ωt, sin ωt].
    let mut a = DMatrix::<f64>::zeros(3, 3);
    let mut b = nalgebra::DVector::<f64>::zeros(3);
    for (j, v) in x.iter().enumerate().skip(start) {
        let t = j as f64 * step;
        let (s, c) = (omega * t).sin_cos();
        let row = [1.0, c, s];
        for p in 0..3 {
            b[p] += row[p] * v;
            for q in 0..3 {
                a[(p, q)] += row[p] * row[q];
            }
        }
    }
    match a.lu().solve(&b) {
        // c + a cos + b sin = c + Re{(a − ib) e^{iωt}}.
        Some(s) => Complex64::new(s[1], -s[2]),
        None => Complex64::new(f64::NAN, f64::NAN),
    }
}

/// A damped oscillation found in a free decay.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct DecayMode {
    /// Undamped natural frequency |s|, rad/s.
    pub omega: f64,
    /// Damped frequency Im s, rad/s.
    pub damped_omega: f64,
    /// Damping ratio −Re s/|s|.
    pub damping_ratio: f64,
    /// Share of the record's energy (the mode's |amplitude|² over the sum).
    pub share: f64,
}

/// The damped oscillations e^{s t} in the free decay `x` (samples `step`
/// apart) by the matrix pencil method: the Hankel matrix of the samples,
/// its singular values above `1e-9` of the largest (at most `max_modes`),
/// the eigenvalues z = e^{s h} of the reduced pencil; amplitudes by least
/// squares. Sorted by share, largest first; only oscillating pairs
/// (Im s > 0) are returned.
pub fn decay_modes(x: &[f64], step: f64, max_modes: usize) -> Vec<DecayMode> {
    let n = x.len();
    if n < 8 {
        return Vec::new();
    }
    let l = n / 3;
    let rows = n - l;
    let y = DMatrix::from_fn(rows, l + 1, |i, j| x[i + j]);
    let svd = y.svd(false, true);
    let Some(vt) = svd.v_t else {
        return Vec::new();
    };
    let s0 = svd.singular_values[0];
    let m = svd
        .singular_values
        .iter()
        .take_while(|s| **s > 1e-9 * s0)
        .count()
        .min(max_modes)
        .max(1);
    // V' (l+1 × m): the first m right singular vectors; V1 without its last
    // row, V2 without its first.
    let v = vt.rows(0, m).transpose();
    let v1 = v.rows(0, l).clone_owned();
    let v2 = v.rows(1, l).clone_owned();
    let Ok(pinv) = v1.pseudo_inverse(1e-14) else {
        return Vec::new();
    };
    let pencil = pinv * v2;
    let Some(z) = crate::linalg::eigenvalues_of(&pencil) else {
        return Vec::new();
    };
    // Amplitudes by least squares on the first samples.
    let used = n.min(4 * m + 50);
    let a = DMatrix::from_fn(used, z.len(), |i, j| z[j].powu(i as u32));
    let b = DMatrix::from_fn(used, 1, |i, _| Complex64::new(x[i], 0.0));
    let amplitude = a
        .clone()
        .svd(true, true)
        .solve(&b, 1e-14)
        .map(|s| s.column(0).iter().copied().collect::<Vec<_>>())
        .unwrap_or_else(|_| vec![Complex64::new(0.0, 0.0); z.len()]);
    let total: f64 = amplitude.iter().map(|a| a.norm_sqr()).sum();
    let mut modes: Vec<DecayMode> = z
        .iter()
        .zip(&amplitude)
        .filter_map(|(z, a)| {
            let s = z.ln() / step;
            (s.im > 0.0).then(|| DecayMode {
                omega: s.norm(),
                damped_omega: s.im,
                damping_ratio: -s.re / s.norm(),
                share: if total > 0.0 {
                    2.0 * a.norm_sqr() / total
                } else {
                    0.0
                },
            })
        })
        .collect();
    modes.sort_by(|a, b| b.share.total_cmp(&a.share));
    modes
}

/// A one-sided spectral density averaged over bands of |ω|.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct BandSpectrum {
    /// Band centres, rad/s.
    pub omega: Vec<f64>,
    /// Density, unit² s/rad.
    pub density: Vec<f64>,
}

/// The bands [i·w, (i+1)·w) of width `width` up to `top`.
fn band_count(width: f64, top: f64) -> usize {
    (top / width).ceil().max(1.0) as usize
}

/// The periodogram of `x` (mean removed; samples `step` apart) averaged
/// over bands of |ω| of width `width` up to `top` rad/s: the variance in
/// each band over its width.
pub fn band_spectrum(x: &[f64], step: f64, width: f64, top: f64) -> BandSpectrum {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n.max(1) as f64;
    let mut buf: Vec<Complex64> = x.iter().map(|v| Complex64::new(v - mean, 0.0)).collect();
    FftPlanner::<f64>::new()
        .plan_fft_forward(n)
        .process(&mut buf);
    let bands = band_count(width, top);
    let mut variance = vec![0.0; bands];
    let resolution = 2.0 * std::f64::consts::PI / (n as f64 * step);
    let nn = (n as f64) * (n as f64);
    for (b, v) in buf.iter().enumerate().take(n / 2 + 1).skip(1) {
        let w = b as f64 * resolution;
        let i = (w / width) as usize;
        if i >= bands {
            break;
        }
        // One-sided: |X_b|² (2/N²) is the variance of the line (N/2 alone).
        let factor = if 2 * b == n { 1.0 } else { 2.0 };
        variance[i] += factor * v.norm_sqr() / nn;
    }
    BandSpectrum {
        omega: (0..bands).map(|i| (i as f64 + 0.5) * width).collect(),
        density: variance.iter().map(|v| v / width).collect(),
    }
}

/// A pseudo-spectrum over ω₀ (`omega_wave`, its |ω_e| `encounter` and
/// density per unit ω₀, trapezoidal pieces) as a density over |ω_e| averaged
/// over the same bands as [`band_spectrum`].
pub fn band_spectrum_of_pseudo(
    omega_wave: &[f64],
    encounter: &[f64],
    density: &[f64],
    width: f64,
    top: f64,
) -> Vec<f64> {
    let bands = band_count(width, top);
    let mut variance = vec![0.0; bands];
    for i in 0..omega_wave.len().saturating_sub(1) {
        let piece = 0.5 * (density[i] + density[i + 1]) * (omega_wave[i + 1] - omega_wave[i]);
        let w = 0.5 * (encounter[i] + encounter[i + 1]);
        let b = (w / width) as usize;
        if b < bands {
            variance[b] += piece;
        }
    }
    variance.iter().map(|v| v / width).collect()
}

/// The standard deviation, relative, of the RMS of a record of length
/// `duration` (s) of a Gaussian process with the pseudo-spectra `spectra`
/// (each: ω₀, |ω_e|, density per unit ω₀): with independent Gaussian
/// amplitudes on the record's Fourier lines of width Δω = 2π/T, line j
/// carries an exponentially distributed variance of mean p_j, so
/// std(σ̂²)/σ² = √(Σ p_j²)/Σ p_j and the RMS's is half of it. The p_j come
/// from bands of [`SCATTER_LINES_PER_BAND`] lines, p_j = P_band / L.
pub fn rms_scatter(spectra: &[(&[f64], &[f64], &[f64])], duration: f64, top: f64) -> f64 {
    let lines = SCATTER_LINES_PER_BAND as f64;
    let width = lines * 2.0 * std::f64::consts::PI / duration;
    let mut bands = vec![0.0; band_count(width, top)];
    for (omega_wave, encounter, density) in spectra {
        for (b, v) in band_spectrum_of_pseudo(omega_wave, encounter, density, width, top)
            .iter()
            .enumerate()
        {
            bands[b] += v * width;
        }
    }
    let total: f64 = bands.iter().sum();
    let squares: f64 = bands.iter().map(|p| p * p / lines).sum();
    if total > 0.0 {
        0.5 * squares.sqrt() / total
    } else {
        0.0
    }
}

/// Fourier lines per band of [`rms_scatter`].
pub const SCATTER_LINES_PER_BAND: usize = 8;

#[cfg(test)]
mod tests {
    use super::*;

    /// A flat spectrum over 800 Fourier lines: 1/(2√800) of the RMS.
    #[test]
    fn the_rms_scatter_of_a_flat_band() {
        let duration = 1000.0;
        let line = 2.0 * std::f64::consts::PI / duration;
        let (lo, hi) = (1.0, 1.0 + 800.0 * line);
        let w: Vec<f64> = (0..=4000)
            .map(|i| lo + (hi - lo) * i as f64 / 4000.0)
            .collect();
        let density = vec![1.0; w.len()];
        let s = rms_scatter(&[(&w, &w, &density)], duration, 7.0);
        let expected = 0.5 / 800.0_f64.sqrt();
        assert!((s / expected - 1.0).abs() < 2e-2, "{s} vs {expected}");
    }

    /// Two damped oscillations and a slow exponential: the pencil finds
    /// both frequencies and damping ratios to 1e-8 (noise-free data).
    #[test]
    fn the_matrix_pencil_finds_damped_oscillations() {
        let h = 0.05;
        let x: Vec<f64> = (0..800)
            .map(|j| {
                let t = j as f64 * h;
                let m = |w: f64, z: f64, a: f64, p: f64| {
                    let wd = w * (1.0 - z * z).sqrt();
                    a * (-z * w * t).exp() * (wd * t + p).cos()
                };
                m(2.0, 0.02, 1.0, 0.3) + m(5.0, 0.05, 0.3, 1.0) + 0.2 * (-0.1 * t).exp()
            })
            .collect();
        let modes = decay_modes(&x, h, 20);
        let near = |w: f64| {
            *modes
                .iter()
                .min_by(|a, b| (a.omega - w).abs().total_cmp(&(b.omega - w).abs()))
                .unwrap()
        };
        let (a, b) = (near(2.0), near(5.0));
        assert!((a.omega - 2.0).abs() < 1e-8 && (a.damping_ratio - 0.02).abs() < 1e-8);
        assert!((b.omega - 5.0).abs() < 1e-8 && (b.damping_ratio - 0.05).abs() < 1e-8);
        assert!(modes[0].omega == a.omega, "largest share first");
    }

    /// The harmonic fit returns the amplitude and phase of a sinusoid on
    /// an offset to 1e-12, and the statistics of a sine are exact: RMS
    /// A/√2, period 2π/ω to one sample.
    #[test]
    fn harmonic_amplitude_and_statistics_of_a_sine() {
        let (h, w) = (0.01, 1.3);
        let y = Complex64::from_polar(2.5, -0.8);
        let x: Vec<f64> = (0..20000)
            .map(|j| 0.4 + (y * Complex64::from_polar(1.0, w * j as f64 * h)).re)
            .collect();
        let got = harmonic_amplitude(&x, h, w, 10);
        assert!((got - y).norm() < 1e-12, "{got}");
        let s = series_statistics(
            &x[..(2.0 * std::f64::consts::PI * 20.0 / w / h) as usize],
            h,
        );
        assert!((s.rms / (2.5 / 2f64.sqrt()) - 1.0).abs() < 1e-3);
        assert!((s.zero_crossing_period - 2.0 * std::f64::consts::PI / w).abs() < h);
    }

    /// White-ish noise's band spectrum integrates to its variance (Parseval,
    /// 1e-12) when the bands cover the Nyquist range.
    #[test]
    fn band_spectra_keep_the_variance() {
        let mut g = crate::time_domain::forcing::SplitMix64::new(3);
        let x: Vec<f64> = (0..4096).map(|_| g.next_uniform() - 0.5).collect();
        let h = 0.1;
        let s = band_spectrum(&x, h, 0.05, std::f64::consts::PI / h + 0.05);
        let total: f64 = s.density.iter().sum::<f64>() * 0.05;
        let stats = series_statistics(&x, h);
        assert!((total / stats.rms.powi(2) - 1.0).abs() < 1e-12, "{total}");
    }
}
