//! The water the ship floats in (docs/theory.md §1.3): density ρ, gravity
//! g and depth h, and everything that follows from them — the dispersion
//! relation k(ω), the wavelength, the depth factor of the incident
//! potential, the encounter frequency and its inversion.
//!
//! In deep water (h = ∞) ω² = g k, the depth factor cosh k(z + h)/cosh kh
//! is e^{kz}, and the encounter frequency ω_e = ω₀ − k(ω₀) U cos β is
//! quadratic in ω₀. In water of finite depth ω² = g k tanh kh, solved in
//! [`dispersion`]. Every stage computes wave numbers here and nowhere
//! else, so that the depth is one field of one type.

pub mod dispersion;

/// The depth of the water.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Depth {
    /// Infinitely deep.
    Infinite,
    /// Finite depth h, m (> 0).
    Finite(f64),
}

impl Depth {
    /// The depth of h metres, deep water if None (the inverse of
    /// [`Depth::metres`]).
    pub fn from_metres(h: Option<f64>) -> Depth {
        h.map_or(Depth::Infinite, Depth::Finite)
    }

    /// h in metres, None in deep water.
    pub fn metres(&self) -> Option<f64> {
        match self {
            Depth::Infinite => None,
            Depth::Finite(h) => Some(*h),
        }
    }
}

/// Density, gravity and depth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Water {
    /// ρ, kg/m³.
    pub density: f64,
    /// g, m/s².
    pub gravity: f64,
    /// h.
    pub depth: Depth,
}

impl Water {
    /// Infinitely deep water of density `density` (kg/m³) under gravity
    /// `gravity` (m/s²).
    pub fn deep(density: f64, gravity: f64) -> Water {
        Water {
            density,
            gravity,
            depth: Depth::Infinite,
        }
    }

    /// Water of depth `depth` (m; infinite for deep water).
    pub fn with_depth(self, depth: Depth) -> Water {
        Water { depth, ..self }
    }

    /// True for infinitely deep water.
    pub fn is_deep(&self) -> bool {
        matches!(self.depth, Depth::Infinite)
    }

    /// The wave number k of a wave of circular frequency ω (rad/s), 1/m:
    /// the root of ω² = g k tanh kh (ω² = g k in deep water).
    pub fn wave_number(&self, omega: f64) -> f64 {
        match self.depth {
            Depth::Infinite => omega * omega / self.gravity,
            Depth::Finite(h) => dispersion::wave_number(omega, self.gravity, h),
        }
    }

    /// The circular frequency of a wave of wave number k, rad/s.
    pub fn wave_frequency(&self, wave_number: f64) -> f64 {
        match self.depth {
            Depth::Infinite => (self.gravity * wave_number).sqrt(),
            Depth::Finite(h) => dispersion::wave_frequency(wave_number, self.gravity, h),
        }
    }

    /// λ = 2π/k of the wave of frequency ω, m.
    pub fn wavelength(&self, omega: f64) -> f64 {
        2.0 * std::f64::consts::PI / self.wave_number(omega)
    }

    /// The frequency of the wave of length λ, rad/s.
    pub fn frequency_of_wavelength(&self, wavelength: f64) -> f64 {
        self.wave_frequency(2.0 * std::f64::consts::PI / wavelength)
    }

    /// The incident potential's depth factor at z ≤ 0 for wave number k:
    /// cosh k(z + h)/cosh kh, e^{kz} in deep water.
    pub fn depth_factor(&self, wave_number: f64, z: f64) -> f64 {
        match self.depth {
            Depth::Infinite => (wave_number * z).exp(),
            Depth::Finite(h) => dispersion::depth_factor(wave_number, z, h),
        }
    }

    /// Its slope ∂/∂z at z ≤ 0: k sinh k(z + h)/cosh kh, k e^{kz} in deep
    /// water.
    pub fn depth_factor_slope(&self, wave_number: f64, z: f64) -> f64 {
        match self.depth {
            Depth::Infinite => wave_number * (wave_number * z).exp(),
            Depth::Finite(h) => dispersion::depth_factor_slope(wave_number, z, h),
        }
    }

    /// ω_e = ω₀ − k(ω₀) U cos β, unfloored (rad/s).
    pub fn encounter_frequency(&self, omega_wave: f64, speed: f64, heading: f64) -> f64 {
        omega_wave - self.wave_number(omega_wave) * speed * heading.cos()
    }

    /// Every wave frequency ω₀ > 0 with |ω_e(ω₀)| = `omega_encounter`
    /// (> 0), sorted: in deep water the positive roots of
    /// c ω₀² − ω₀ ± ω_e = 0, c = U cos β / g; in finite depth by
    /// [`dispersion::wave_frequencies_for_encounter`].
    pub fn wave_frequencies_for_encounter(
        &self,
        omega_encounter: f64,
        speed: f64,
        heading: f64,
    ) -> Vec<f64> {
        if let Depth::Finite(h) = self.depth {
            return dispersion::wave_frequencies_for_encounter(
                omega_encounter,
                speed * heading.cos(),
                self.gravity,
                h,
            );
        }
        let c = speed * heading.cos() / self.gravity;
        let mut roots = Vec::new();
        if c.abs() < 1e-14 {
            roots.push(omega_encounter);
        } else {
            for target in [omega_encounter, -omega_encounter] {
                let disc = 1.0 - 4.0 * c * target;
                if disc < 0.0 {
                    continue;
                }
                let s = disc.sqrt();
                for root in [(1.0 - s) / (2.0 * c), (1.0 + s) / (2.0 * c)] {
                    if root.is_finite() && root > 0.0 {
                        roots.push(root);
                    }
                }
            }
        }
        roots.sort_by(f64::total_cmp);
        roots.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * a.abs().max(1.0));
        roots
    }
}
