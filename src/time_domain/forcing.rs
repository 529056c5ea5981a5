//! Generalized wave and pulse forces sampled in time (docs/theory.md §10.5).
//!
//! Every record is a sequence of samples E(t_j), t_j = j h, of the
//! generalized forces of all modes (and the wave elevation at midship in
//! the ship-fixed frame, where one exists), joined linearly between
//! samples by the integrator:
//!
//! - **regular wave**: E_k(t) = ζ_a Re{E_k(ω₀) e^{iω_e t}}, ζ(t) = ζ_a cos ω_e t
//!   (the signed, floored ω_e of §1.3, the wave crest at midship at t = 0);
//! - **irregular sea**: the sum over wave components c_j = a_j e^{iφ_j},
//!   a_j = √(2 S(ω₀ⱼ) w_d Δω₀), of Re{E_k(ω₀ⱼ) c_j e^{iω_e,j t}}. A component
//!   with ω_e < 0 is the conjugate one at |ω_e|; every component is placed on
//!   the nearest frequency of the discrete Fourier grid Δω = 2π/(N h) and
//!   the record is one inverse FFT per mode ([`periodic_record`]): it is
//!   periodic with period N h, so a start-up can be run on its end
//!   seamlessly. The shift of a component's frequency is at most Δω/2;
//! - **pulse**: a vertical force F(t) at x, E_k = ψ_k(x) F(t), a half sine
//!   of duration τ with impulse I, F = (π I/2τ) sin(π t/τ) for 0 ≤ t ≤ τ
//!   (positive upward, as a bow slam).

use num_complex::Complex64;
use rustfft::FftPlanner;

/// Generalized forces and the wave elevation at the samples t_j = j h.
#[derive(Debug, Clone, PartialEq)]
pub struct Forcing {
    /// h, s.
    pub step: f64,
    /// Number of modes n.
    pub modes: usize,
    /// E_k(t_j), N (for the mode normalisation ψ = 1 at the bow), row-major:
    /// sample j, mode k at `j * modes + k`.
    pub forces: Vec<f64>,
    /// ζ(t_j) at midship in the ship-fixed frame, m (zero for a pulse).
    pub wave_elevation: Vec<f64>,
}

impl Forcing {
    /// Number of samples.
    pub fn samples(&self) -> usize {
        self.wave_elevation.len()
    }
}

/// One wave component seen by the ship.
#[derive(Debug, Clone, PartialEq)]
pub struct WaveComponent {
    /// ω_e, rad/s (signed).
    pub omega_encounter: f64,
    /// c = a e^{iφ}, m.
    pub amplitude: Complex64,
    /// E_k(ω₀) per unit wave amplitude, N/m.
    pub excitation: Vec<Complex64>,
}

/// A regular wave of amplitude `amplitude` (m) at encounter frequency
/// `omega_encounter` with excitation `excitation` per unit amplitude, over
/// `samples` samples `step` apart.
pub fn regular(
    excitation: &[Complex64],
    omega_encounter: f64,
    amplitude: f64,
    step: f64,
    samples: usize,
) -> Forcing {
    let n = excitation.len();
    let mut forces = Vec::with_capacity(samples * n);
    let mut wave_elevation = Vec::with_capacity(samples);
    for j in 0..samples {
        let phase = Complex64::from_polar(amplitude, omega_encounter * j as f64 * step);
        forces.extend(excitation.iter().map(|e| (e * phase).re));
        wave_elevation.push(phase.re);
    }
    Forcing {
        step,
        modes: n,
        forces,
        wave_elevation,
    }
}

/// A half-sine pulse of impulse `impulse` (N s) and duration `duration`
/// (s) applied through the mode shapes `shape` = ψ_k(x) at its position,
/// starting at t = 0, over `samples` samples `step` apart.
pub fn pulse(shape: &[f64], impulse: f64, duration: f64, step: f64, samples: usize) -> Forcing {
    let n = shape.len();
    let peak = std::f64::consts::PI * impulse / (2.0 * duration);
    let mut forces = Vec::with_capacity(samples * n);
    for j in 0..samples {
        let t = j as f64 * step;
        let f = if t <= duration {
            peak * (std::f64::consts::PI * t / duration).sin()
        } else {
            0.0
        };
        forces.extend(shape.iter().map(|s| s * f));
    }
    Forcing {
        step,
        modes: n,
        forces,
        wave_elevation: vec![0.0; samples],
    }
}

/// The periodic record of `components` over `samples` samples `step`
/// apart (period `samples · step`): each component on the nearest Fourier
/// frequency (components at 0 or at or above the Nyquist frequency are
/// dropped and counted in [`Dropped`]), one inverse FFT per mode and one
/// for the wave elevation.
pub fn periodic_record(
    components: &[WaveComponent],
    modes: usize,
    step: f64,
    samples: usize,
) -> (Forcing, Dropped) {
    let resolution = 2.0 * std::f64::consts::PI / (samples as f64 * step);
    let zero = Complex64::new(0.0, 0.0);
    // Row 0: the wave elevation; rows 1..=n: the modes.
    let mut spectra = vec![vec![zero; samples]; modes + 1];
    let mut dropped = Dropped::default();
    for c in components {
        let bin = (c.omega_encounter.abs() / resolution).round() as usize;
        dropped.total_variance += 0.5 * c.amplitude.norm_sqr();
        if bin == 0 || 2 * bin >= samples {
            dropped.count += 1;
            dropped.variance += 0.5 * c.amplitude.norm_sqr();
            continue;
        }
        let conjugate = c.omega_encounter < 0.0;
        let fold = |v: Complex64| if conjugate { v.conj() } else { v };
        spectra[0][bin] += fold(c.amplitude);
        for (k, e) in c.excitation.iter().enumerate() {
            spectra[k + 1][bin] += fold(e * c.amplitude);
        }
    }
    let mut planner = FftPlanner::<f64>::new();
    let fft = planner.plan_fft_inverse(samples);
    for s in &mut spectra {
        // Σ_b X_b e^{+2πi b j/N}: the inverse transform without scaling.
        fft.process(s);
    }
    let mut forces = Vec::with_capacity(samples * modes);
    for j in 0..samples {
        forces.extend(spectra[1..].iter().map(|s| s[j].re));
    }
    (
        Forcing {
            step,
            modes,
            forces,
            wave_elevation: spectra[0].iter().map(|v| v.re).collect(),
        },
        dropped,
    )
}

/// The wave components a periodic record could not hold.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Dropped {
    /// How many fell on ω_e = 0 or at or above the Nyquist frequency.
    pub count: usize,
    /// Their wave variance Σ ζ_a²/2, m².
    pub variance: f64,
    /// The variance of every component, m².
    pub total_variance: f64,
}

/// The smallest N ≥ `n` whose prime factors are 2, 3 and 5 (a fast FFT length).
pub fn fast_length(n: usize) -> usize {
    let mut m = n.max(1);
    loop {
        let mut r = m;
        for p in [2, 3, 5] {
            while r % p == 0 {
                r /= p;
            }
        }
        if r == 1 {
            return m;
        }
        m += 1;
    }
}

/// SplitMix64 (Steele, Lea & Flood 2014): a small, fast generator whose
/// stream is fixed by its seed, for reproducible random phases.
#[derive(Debug, Clone)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// The generator of `seed`.
    pub fn new(seed: u64) -> SplitMix64 {
        SplitMix64(seed)
    }

    /// The next value, uniform on [0, 1) with 53 random bits.
    pub fn next_uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A component on a Fourier frequency is reproduced exactly by the
    /// FFT record (1e-12 of its amplitude), and its conjugate twin at −ω_e
    /// gives the same record with the conjugate amplitude.
    #[test]
    fn the_periodic_record_is_the_sum_of_its_components() {
        let (n, h) = (1000, 0.05);
        let dw = 2.0 * std::f64::consts::PI / (n as f64 * h);
        let c = WaveComponent {
            omega_encounter: 37.0 * dw,
            amplitude: Complex64::from_polar(1.5, 0.7),
            excitation: vec![Complex64::new(2.0, -1.0), Complex64::new(0.0, 3.0)],
        };
        let (f, dropped) = periodic_record(std::slice::from_ref(&c), 2, h, n);
        assert_eq!(dropped.count, 0);
        let r = regular(&c.excitation, c.omega_encounter, 1.0, h, n);
        for j in 0..n {
            let z = c.amplitude * Complex64::from_polar(1.0, c.omega_encounter * j as f64 * h);
            assert!((f.wave_elevation[j] - z.re).abs() < 1e-12 * 1.5);
            for k in 0..2 {
                let want = (c.excitation[k] * z).re;
                assert!((f.forces[2 * j + k] - want).abs() < 1e-11, "{j} {k}");
            }
        }
        assert_eq!(r.samples(), n);
        let twin = WaveComponent {
            omega_encounter: -c.omega_encounter,
            amplitude: c.amplitude.conj(),
            excitation: c.excitation.iter().map(|e| e.conj()).collect(),
        };
        let (g, _) = periodic_record(&[twin], 2, h, n);
        for (a, b) in f.forces.iter().zip(&g.forces) {
            assert!((a - b).abs() < 1e-11);
        }
    }

    /// The pulse's samples integrate (trapezoidal rule, which the
    /// piecewise-linear forcing integrates exactly) to its impulse within
    /// the rule's O(h²) error for 40 samples per pulse (1e-3).
    #[test]
    fn the_pulse_carries_its_impulse() {
        let (impulse, tau, h) = (2.0e6, 0.4, 0.01);
        let f = pulse(&[1.0, 0.5], impulse, tau, h, 100);
        let total: f64 = f.forces.chunks(2).map(|r| r[0]).sum::<f64>() * h;
        assert!((total / impulse - 1.0).abs() < 1e-3, "{}", total / impulse);
        assert!(f.forces.chunks(2).all(|r| (r[1] - 0.5 * r[0]).abs() < 1e-9));
    }

    #[test]
    fn fast_lengths_have_small_factors() {
        assert_eq!(fast_length(7), 8);
        assert_eq!(fast_length(1001), 1024);
        assert_eq!(fast_length(589_000), 589_824);
        let mut g = SplitMix64::new(7);
        let u: Vec<f64> = (0..1000).map(|_| g.next_uniform()).collect();
        assert!(u.iter().all(|v| (0.0..1.0).contains(v)));
        let mean = u.iter().sum::<f64>() / 1000.0;
        assert!((mean - 0.5).abs() < 0.05);
    }
}
