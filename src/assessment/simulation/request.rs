//! What `springing simulate` is asked (docs/theory.md §10.5) and the checks
//! it makes before anything runs.

use crate::error::{Error, FieldError};
use crate::ship::Ship;
use crate::time_domain::fit::FitOptions;

/// What drives the simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Excitation {
    /// The file's sea state of this index (0-based), with its spectrum and spreading.
    SeaState(usize),
    /// A regular wave of wave frequency ω₀ (rad/s) and amplitude (m).
    Regular {
        /// ω₀, rad/s.
        omega_wave: f64,
        /// ζ_a, m.
        amplitude: f64,
    },
    /// A half-sine vertical force pulse at x (m from the AP), impulse (N s), duration (s).
    Impulse {
        /// x, m from the AP.
        x: f64,
        /// ∫F dt, N s (positive upward).
        impulse: f64,
        /// Pulse length, s.
        duration: f64,
    },
}

/// A simulation request.
#[derive(Debug, Clone, PartialEq)]
pub struct Request {
    /// The condition's index in the file (0-based).
    pub condition: usize,
    /// The forcing.
    pub excitation: Excitation,
    /// Record length, s (default: the sea state's duration; 600 s for a
    /// regular wave; 120 s for an impulse).
    pub duration: Option<f64>,
    /// Seed of the random phases.
    pub seed: u64,
    /// Rational-fit settings.
    pub fit: FitOptions,
}

fn usage(field: &str, value: impl std::fmt::Display, expected: &str) -> Error {
    Error::Usage(FieldError::new(field, value, expected))
}

/// The request checked against `ship` (what [`super::Simulation::run`] refuses
/// first, so that a command line can refuse before it writes anything).
pub fn check(ship: &Ship, request: &Request) -> Result<(), Error> {
    if ship.conditions.is_empty() {
        return Err(usage(
            "--condition",
            request.condition,
            "a condition of the file, but it has no [[condition]] (speed_knots, heading_deg; docs/ship-format.md)",
        ));
    }
    if request.condition >= ship.conditions.len() {
        return Err(usage(
            "--condition",
            request.condition,
            &format!(
                "a condition number of the file, 0 … {} ({} conditions)",
                ship.conditions.len() - 1,
                ship.conditions.len()
            ),
        ));
    }
    if let Some(d) = request.duration {
        if !(d.is_finite() && d > 0.0 && d <= MAX_DURATION) {
            return Err(usage(
                "--duration",
                d,
                "a record length in seconds, > 0 and at most 48 h",
            ));
        }
    }
    if let (None, Excitation::SeaState(s)) = (request.duration, request.excitation) {
        if let Some(sea) = ship.sea_states.get(s) {
            if sea.duration > MAX_DURATION {
                return Err(usage(
                    "--duration",
                    format!("{} s (the sea state's duration_hours)", sea.duration),
                    "at most 48 h: give a shorter --duration",
                ));
            }
        }
    }
    match request.excitation {
        Excitation::SeaState(s) if s >= ship.sea_states.len() => Err(usage(
            "--sea-state",
            s,
            &format!(
                "a sea-state number of the file, 0 … {} ({} sea states)",
                ship.sea_states.len().saturating_sub(1),
                ship.sea_states.len()
            ),
        )),
        Excitation::Regular {
            omega_wave,
            amplitude,
        } => {
            if !(omega_wave.is_finite() && omega_wave > 0.0 && omega_wave < 20.0) {
                Err(usage(
                    "--regular",
                    omega_wave,
                    "a wave frequency ω₀ in rad/s, 0 < ω₀ < 20",
                ))
            } else if !(amplitude.is_finite() && amplitude > 0.0 && amplitude < 30.0) {
                Err(usage(
                    "--amplitude",
                    amplitude,
                    "a wave amplitude in metres, 0 < ζ_a < 30",
                ))
            } else {
                Ok(())
            }
        }
        Excitation::Impulse {
            x,
            impulse,
            duration,
        } => {
            let nodes = (ship.structure.start(), ship.structure.end());
            if !(x.is_finite() && x >= nodes.0 && x <= nodes.1) {
                Err(usage(
                    "--impulse X",
                    x,
                    &format!(
                        "a position on the girder, {:.2} … {:.2} m from the AP",
                        nodes.0, nodes.1
                    ),
                ))
            } else if !(impulse.is_finite() && impulse != 0.0) {
                Err(usage("--impulse N_S", impulse, "a non-zero impulse in N s"))
            } else if !(duration.is_finite() && duration > 0.0 && duration <= 60.0) {
                Err(usage(
                    "--impulse DURATION",
                    duration,
                    "a pulse length in seconds, 0 < τ ≤ 60",
                ))
            } else if request.duration.unwrap_or(DEFAULT_IMPULSE_RECORD)
                < 2.0 * duration + MIN_DECAY_RECORD
            {
                Err(usage(
                    "--duration",
                    request.duration.unwrap_or(DEFAULT_IMPULSE_RECORD),
                    &format!(
                        "at least twice the pulse plus {MIN_DECAY_RECORD} s of free decay ({:.0} s)",
                        2.0 * duration + MIN_DECAY_RECORD
                    ),
                ))
            } else {
                Ok(())
            }
        }
        _ => Ok(()),
    }
}

/// The longest record, s.
pub const MAX_DURATION: f64 = 48.0 * 3600.0;
/// The record of a pulse unless `--duration` says otherwise, s.
pub const DEFAULT_IMPULSE_RECORD: f64 = 120.0;
/// Free decay a pulse's record must hold after twice the pulse, s (about
/// 40 periods of a 2-node mode near 0.3 Hz).
pub const MIN_DECAY_RECORD: f64 = 30.0;

/// The memory fits' settings of the `simulate` command: the orders stop
/// at the first whose every function is within 1.5 % of its largest value
/// (docs/theory.md §10.3 asks 2 %), at most order 24. The fits are weighted
/// by the response (§10.3), so the responses are far closer than that: the
/// regular-wave tests find 0.1 % and 0.1°.
pub fn memory_fit_options() -> FitOptions {
    FitOptions {
        tolerance: 1.5e-2,
        ..FitOptions::default()
    }
}
