//! The time domain (docs/theory.md §10): the Cummins equation for the rigid
//! and flexible modes with forward speed, its radiation memory as a state-space
//! model, exact integration for piecewise-linear forcing, and simulated
//! irregular seas, regular waves and transient (whipping) pulses.

pub mod analysis;
pub mod cummins;
pub mod fit;
pub mod forcing;
pub mod integrate;
pub mod memory;
pub mod outputs;
