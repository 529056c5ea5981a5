//! 3-D correction factor J_n on the added mass of flexible modes
//! (docs/theory.md §5.6, "optional … J_n (M 4-7; Kumai, Townsin)").
//!
//! Strip theory treats every section as part of an infinitely long
//! cylinder; near the ends and for short mode wavelengths the real flow
//! escapes around the ends and the added mass is smaller. The classical
//! correction scales the strip added mass of an n-node vibration mode by
//! J_n = (3-D kinetic energy of the water) / (2-D strip kinetic energy),
//! computed by Lewis (1929) for prolate ellipsoids.
//!
//! **Source.** Lewis, F. M. (1929), "The inertia of the water surrounding
//! a vibrating ship", Trans. SNAME 37, as tabulated in Tupper,
//! *Introduction to Naval Architecture* (5th ed.), Table 11.2 (J_2 and J_3
//! against L/B from 5 to 15), reproduced in [`LEWIS_J2`] and [`LEWIS_J3`].
//!
//! **Beyond the table** (a stated extrapolation, not a published value):
//! for n ≥ 4 nodes J_n follows J_n = c₀ + c₁/n fitted through J_2 and J_3 at
//! the same L/B (the 1/n form of Kumai's and Townsin's formulae); L/B
//! outside [5, 15] is clamped to the table's end (reported by
//! [`JFactor::clamped`]).
//!
//! **How it is applied.** On the flexible block only: A_kl ← √(J_k J_l) A_kl
//! for k, l ≥ 2 (the diagonal terms by J_n). The rigid modes and the
//! rigid–flexible couplings are left as strip theory gives them, so that
//! the rigid-hull limit (flexible coordinates → 0) is exactly the rigid
//! ship's strip theory. This keeps A symmetric at zero speed and the
//! reciprocity relations exact. Damping is not scaled.

use crate::beam::ModeKind;
use nalgebra::DMatrix;

/// L/B of the table columns.
pub const LEWIS_LENGTH_BEAM: [f64; 11] =
    [5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0];
/// J_2 (two-node) of Lewis's ellipsoids (Tupper Table 11.2).
pub const LEWIS_J2: [f64; 11] = [
    0.700, 0.752, 0.787, 0.818, 0.840, 0.858, 0.872, 0.887, 0.900, 0.910, 0.919,
];
/// J_3 (three-node) of Lewis's ellipsoids (Tupper Table 11.2).
pub const LEWIS_J3: [f64; 11] = [
    0.621, 0.675, 0.720, 0.758, 0.787, 0.811, 0.830, 0.845, 0.860, 0.872, 0.883,
];

/// J_n for one ship.
#[derive(Debug, Clone, PartialEq)]
pub struct JFactor {
    /// L/B used.
    pub length_beam: f64,
    /// True when L/B was outside the table and clamped.
    pub clamped: bool,
    j2: f64,
    j3: f64,
}

impl JFactor {
    /// Factors for a ship of length `length` and beam `beam`.
    pub fn new(length: f64, beam: f64) -> JFactor {
        let raw = length / beam;
        let (lo, hi) = (LEWIS_LENGTH_BEAM[0], LEWIS_LENGTH_BEAM[10]);
        let lb = if raw.is_finite() {
            raw.clamp(lo, hi)
        } else {
            hi
        };
        let i = ((lb - lo).floor() as usize).min(9);
        let t = lb - LEWIS_LENGTH_BEAM[i];
        let at = |table: &[f64; 11]| table[i] + t * (table[i + 1] - table[i]);
        JFactor {
            length_beam: raw,
            clamped: !(lo..=hi).contains(&raw),
            j2: at(&LEWIS_J2),
            j3: at(&LEWIS_J3),
        }
    }

    /// J_n for an n-node mode (n ≥ 2; n < 2 gives 1).
    pub fn nodes(&self, n: usize) -> f64 {
        match n {
            0 | 1 => 1.0,
            2 => self.j2,
            3 => self.j3,
            _ => {
                // J = c0 + c1/n through (2, J2), (3, J3).
                let c1 = 6.0 * (self.j2 - self.j3);
                let c0 = self.j2 - c1 / 2.0;
                c0 + c1 / n as f64
            }
        }
    }
}

/// The factor on A_kl: √(J_k J_l) when both modes are flexible, else 1
/// (`kinds[r]` is the kind of mode r).
pub fn pair_factor(kinds: &[ModeKind], factors: &[f64], k: usize, l: usize) -> f64 {
    if kinds[k].is_flexible() && kinds[l].is_flexible() {
        (factors[k] * factors[l]).sqrt()
    } else {
        1.0
    }
}

/// A_kl ← [`pair_factor`] · A_kl with `factors[r]` = J_r of mode r.
pub fn apply(added_mass: &mut DMatrix<f64>, kinds: &[ModeKind], factors: &[f64]) {
    for k in 0..added_mass.nrows() {
        for l in 0..added_mass.ncols() {
            added_mass[(k, l)] *= pair_factor(kinds, factors, k, l);
        }
    }
}

/// Where the 3-D factors enter the generalized added mass (docs/theory.md
/// §5.6, §10.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Form {
    /// On A(ω) at every frequency: A_J = J∘A_2D(ω) (the frequency domain's
    /// default). B is not corrected, so A_J and B are not a causal pair.
    #[default]
    AddedMass,
    /// On the infinite-frequency part only: A = A_2D(ω) − A_2D^∞(ω) +
    /// J∘A_2D^∞(ω), with A^∞(ω) = A(∞) + (U²/ω²) S the limit a → a(∞), b → 0.
    /// The frequency-dependent part keeps the 2-D strip values, which are
    /// causal with B (the time domain's form).
    InfiniteFrequency,
}

/// A_kl ← A_kl + ([`pair_factor`] − 1) · L_kl: the correction of the
/// [`Form::InfiniteFrequency`] form from the uncorrected limit `limit`.
pub fn apply_to_limit(
    added_mass: &mut DMatrix<f64>,
    limit: &DMatrix<f64>,
    kinds: &[ModeKind],
    factors: &[f64],
) {
    for k in 0..added_mass.nrows() {
        for l in 0..added_mass.ncols() {
            added_mass[(k, l)] += (pair_factor(kinds, factors, k, l) - 1.0) * limit[(k, l)];
        }
    }
}
