//! Last stage — human- and machine-readable outputs. Every output states
//! the engine version, the input file and its SHA-256, and the conventions
//! of docs/theory.md §1 ([`crate::conventions::CONVENTIONS`]).

pub mod check;
pub mod coefficients;
pub mod heat_map;
pub mod lateral;
pub mod modes;
pub mod plots;
pub mod route;
pub mod run;
pub mod sections;
pub mod simulate;
pub mod validation;

use crate::conventions::{CONVENTIONS, ENGINE_VERSION};
use crate::ship::Ship;
use sha2::{Digest, Sha256};

/// Provenance of an output: engine version, input file and its hash.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Provenance {
    /// Engine version.
    pub engine_version: String,
    /// Input file as given.
    pub input_file: String,
    /// SHA-256 of the input file's bytes (hex), or "" if it cannot be read.
    pub input_sha256: String,
    /// Conventions text.
    pub conventions: String,
    /// Water depth h, m (None: deep water).
    pub water_depth: Option<f64>,
    /// The water in words: density, gravity and depth.
    pub water: String,
}

impl Provenance {
    /// Provenance of outputs computed from `ship`.
    pub fn of(ship: &Ship) -> Provenance {
        let input_sha256 = std::fs::read(&ship.file)
            .map(|bytes| {
                Sha256::digest(bytes)
                    .iter()
                    .map(|b| format!("{b:02x}"))
                    .collect()
            })
            .unwrap_or_default();
        Provenance {
            engine_version: ENGINE_VERSION.to_string(),
            input_file: ship.file.display().to_string(),
            input_sha256,
            conventions: CONVENTIONS.to_string(),
            water_depth: ship.water.depth.metres(),
            water: water_of_run(ship),
        }
    }

    /// The same provenance for an output computed in `water` alone (one
    /// condition of a run with several depths).
    pub fn in_water(self, water: &crate::water::Water) -> Provenance {
        Provenance {
            water_depth: water.depth.metres(),
            water: water_in_words(water),
            ..self
        }
    }

    /// A JSON output document: the provenance keys (`conventions`,
    /// `engine_version`, `input_file`, `input_sha256`, `ship`,
    /// `water_depth`: m, null in deep water) followed by
    /// the keys of `body` (an object).
    pub fn document(ship: &Ship, body: serde_json::Value) -> serde_json::Value {
        let p = Provenance::of(ship);
        let mut doc = serde_json::json!({
            "conventions": p.conventions,
            "engine_version": p.engine_version,
            "input_file": p.input_file,
            "input_sha256": p.input_sha256,
            "ship": ship.name,
            "water_depth": p.water_depth,
        });
        if let (Some(d), serde_json::Value::Object(b)) = (doc.as_object_mut(), body) {
            d.extend(b);
        }
        doc
    }

    /// The provenance as `# `-prefixed header lines for text outputs.
    pub fn header(&self) -> String {
        format!(
            "# springing {} — input {} (sha256 {})\n# Conventions: {}\n# Water: {}\n",
            self.engine_version, self.input_file, self.input_sha256, self.conventions, self.water
        )
    }
}

/// The water of a run in words: [`water_in_words`] of the run's own water,
/// and, when conditions or areas have depths of their own, those depths
/// ("…, deep water; conditions and route areas with their own depth: 19 m").
pub fn water_of_run(ship: &Ship) -> String {
    let own = water_in_words(&ship.water);
    let others: Vec<String> = ship
        .depths()
        .iter()
        .skip(1)
        .map(|d| d.map_or("deep water".to_string(), |h| format!("{h} m")))
        .collect();
    if others.is_empty() {
        own
    } else {
        format!(
            "{own}; conditions and route areas with their own depth: {}",
            others.join(", ")
        )
    }
}

/// "density 1000 kg/m3, gravity 9.81 m/s2, deep water" or "…, depth 19 m".
pub fn water_in_words(water: &crate::water::Water) -> String {
    let depth = match water.depth.metres() {
        None => "deep water".to_string(),
        Some(h) => format!("water depth {h} m"),
    };
    format!(
        "density {} kg/m3, gravity {} m/s2, {depth}",
        water.density, water.gravity
    )
}
