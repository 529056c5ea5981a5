//! Stage 5 — irregular seas (docs/theory.md §9): wave spectra, response
//! spectra over wave frequency, spectral statistics, expected extremes and
//! fatigue damage (narrow-band Rayleigh and Dirlik's wide-band method).
//!
//! Pipeline position: takes sea states of the ship model
//! ([`crate::ship::SeaState`]) and transfer functions of the response stage
//! ([`crate::response`]); the report stage prints the results.
//!
//! - [`spectrum`]: S_ζ(ω₀) (Pierson–Moskowitz, ITTC, JONSWAP) and cos^{2s}
//!   spreading;
//! - [`statistics`]: moments, RMS, significant values, T_z, bandwidth,
//!   expected maximum;
//! - [`fatigue`]: S–N curves and damage rates;
//! - [`long_term`]: the long-term peak distribution over many sea states;
//! - [`rainflow`]: rainflow counting of a time series (ASTM E1049) and
//!   Miner's damage of its cycles.

pub mod fatigue;
pub mod long_term;
pub mod rainflow;
pub mod spectrum;
pub mod statistics;
