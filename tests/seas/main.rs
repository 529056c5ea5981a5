//! Tests of the irregular-seas stage (`src/seas/`).

mod fatigue;
mod spectrum;
mod statistics;
