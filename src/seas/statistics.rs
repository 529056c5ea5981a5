//! Response spectra and their statistics (THEORY.md §9).
//!
//! The response spectrum is kept over the wave frequency (the
//! "pseudo-spectrum": no Jacobian dω₀/dω_e, which is singular in following
//! seas): S_R(ω₀) = Σ_j w_j |H_j(ω₀)|² S_ζ(ω₀) over the spreading
//! directions j, and the moments are m_n = ∫ |ω_e|^n S_R dω₀ (trapezoidal
//! rule on the refined, non-uniform grid). From them:
//!
//! - σ = √m₀, significant amplitude 2√m₀, significant double amplitude 4√m₀;
//! - T_z = 2π √(m₀/m₂), T_c = 2π √(m₂/m₄) (mean period of maxima);
//! - spectral bandwidth ε = √(1 − m₂²/(m₀ m₄)), irregularity γ = m₂/√(m₀m₄);
//! - expected largest amplitude in a duration T (Rayleigh maxima, N = T/T_z
//!   cycles; Cartwright & Longuet-Higgins 1956, narrow-band limit):
//!   E[max] = σ (√(2 ln N) + γ_E / √(2 ln N)), γ_E = 0.5772….

/// Euler–Mascheroni constant.
pub const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// A response (pseudo-)spectrum on wave frequencies.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseSpectrum {
    /// ω₀, rad/s, increasing.
    pub omega_wave: Vec<f64>,
    /// |ω_e| at each ω₀ for each direction: `encounter[j][i]`.
    pub encounter: Vec<Vec<f64>>,
    /// w_j |H_j|² S_ζ at each ω₀ for each direction: `density[j][i]`.
    pub density: Vec<Vec<f64>>,
}

/// Spectral statistics of one response.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Statistics {
    /// m₀.
    pub m0: f64,
    /// m₁ (rad/s).
    pub m1: f64,
    /// m₂ (rad/s)².
    pub m2: f64,
    /// m₄ (rad/s)⁴.
    pub m4: f64,
    /// σ = √m₀.
    pub rms: f64,
    /// 2√m₀ (significant amplitude).
    pub significant_amplitude: f64,
    /// T_z, s.
    pub zero_crossing_period: f64,
    /// ε.
    pub bandwidth: f64,
    /// Expected largest amplitude in the duration.
    pub expected_maximum: f64,
    /// Number of cycles T/T_z in the duration.
    pub cycles: f64,
}

/// ∫ y dx by the trapezoidal rule.
pub fn trapezoid(x: &[f64], y: &[f64]) -> f64 {
    x.windows(2)
        .zip(y.windows(2))
        .map(|(x, y)| 0.5 * (y[0] + y[1]) * (x[1] - x[0]))
        .sum()
}

impl ResponseSpectrum {
    /// m_n = Σ_j ∫ |ω_e|^n S_R,j dω₀, restricted to |ω_e| in `band` if given.
    pub fn moment(&self, n: i32, band: Option<(f64, f64)>) -> f64 {
        self.encounter
            .iter()
            .zip(&self.density)
            .map(|(we, s)| {
                let y: Vec<f64> = we
                    .iter()
                    .zip(s)
                    .map(|(w, s)| {
                        let inside = band.is_none_or(|(a, b)| *w >= a && *w <= b);
                        if inside {
                            w.powi(n) * s
                        } else {
                            0.0
                        }
                    })
                    .collect();
                trapezoid(&self.omega_wave, &y)
            })
            .sum()
    }

    /// The same spectrum scaled by a constant factor c² (a response c·H).
    pub fn scaled(&self, c: f64) -> ResponseSpectrum {
        ResponseSpectrum {
            omega_wave: self.omega_wave.clone(),
            encounter: self.encounter.clone(),
            density: self
                .density
                .iter()
                .map(|d| d.iter().map(|v| v * c * c).collect())
                .collect(),
        }
    }

    /// The spectrum with the encounter band `band` removed (or kept only).
    pub fn filtered(&self, band: (f64, f64), keep_inside: bool) -> ResponseSpectrum {
        ResponseSpectrum {
            omega_wave: self.omega_wave.clone(),
            encounter: self.encounter.clone(),
            density: self
                .encounter
                .iter()
                .zip(&self.density)
                .map(|(we, d)| {
                    we.iter()
                        .zip(d)
                        .map(|(w, v)| {
                            let inside = *w >= band.0 && *w <= band.1;
                            if inside == keep_inside {
                                *v
                            } else {
                                0.0
                            }
                        })
                        .collect()
                })
                .collect(),
        }
    }

    /// Statistics for a duration `duration` (s).
    pub fn statistics(&self, duration: f64) -> Statistics {
        Statistics::from_moments(
            [
                self.moment(0, None),
                self.moment(1, None),
                self.moment(2, None),
                self.moment(4, None),
            ],
            duration,
        )
    }
}

impl Statistics {
    /// From m₀, m₁, m₂, m₄ and a duration (s).
    pub fn from_moments(m: [f64; 4], duration: f64) -> Statistics {
        let [m0, m1, m2, m4] = m;
        let rms = m0.max(0.0).sqrt();
        let tz = if m2 > 0.0 {
            2.0 * std::f64::consts::PI * (m0 / m2).sqrt()
        } else {
            f64::INFINITY
        };
        let bandwidth = if m0 > 0.0 && m4 > 0.0 {
            (1.0 - m2 * m2 / (m0 * m4)).max(0.0).sqrt()
        } else {
            0.0
        };
        let cycles = if tz.is_finite() { duration / tz } else { 0.0 };
        let expected_maximum = expected_maximum(rms, cycles);
        Statistics {
            m0,
            m1,
            m2,
            m4,
            rms,
            significant_amplitude: 2.0 * rms,
            zero_crossing_period: tz,
            bandwidth,
            expected_maximum,
            cycles,
        }
    }
}

/// E[max] of N Rayleigh amplitudes with RMS σ of the process:
/// σ (√(2 ln N) + γ_E/√(2 ln N)) for N > e, else the mean Rayleigh amplitude
/// σ √(π/2).
pub fn expected_maximum(rms: f64, cycles: f64) -> f64 {
    if cycles > std::f64::consts::E {
        let l = (2.0 * cycles.ln()).sqrt();
        rms * (l + EULER_GAMMA / l)
    } else {
        rms * (0.5 * std::f64::consts::PI).sqrt()
    }
}
