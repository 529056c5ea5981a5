//! The simulated quantities as linear functions of the generalized
//! coordinates and velocities (docs/theory.md §10.6):
//!
//! ```text
//! y(t) = Σ_r d_r ξ_r(t) + v_r ξ̇_r(t),     y(ω) = Σ_r (d_r + iω v_r) ξ_r(ω)
//! ```
//!
//! heave ξ₀; pitch θ = −ψ₁'(x_G) ξ₁ (bow down +); the flexible coordinates
//! q_r = ξ_r; bending moment and shear by mode displacement with material
//! damping, M(x) = Σ_r M_r(x) (ξ_r + κ_r ξ̇_r) (§8.4; the time domain has no
//! sectional forces for the force summation of §8.5); stress at a fatigue
//! location K M(x)/Z in MPa (§9.6). The signs are those of §1.5.

use crate::beam::DryModes;
use crate::response::loads::LoadSummation;
use crate::ship::Fatigue;
use nalgebra::DMatrix;
use num_complex::Complex64;

/// One simulated quantity.
#[derive(Debug, Clone, PartialEq)]
pub struct Output {
    /// Column name (`heave`, `pitch`, `q_2`, `bending_moment_midship`, …).
    pub name: String,
    /// Unit.
    pub unit: &'static str,
    /// d_r.
    pub displacement: Vec<f64>,
    /// v_r.
    pub velocity: Vec<f64>,
}

impl Output {
    /// y(ω) of the coordinates ξ(ω) at frequency ω.
    pub fn transfer(&self, omega: f64, xi: &[Complex64]) -> Complex64 {
        xi.iter()
            .zip(self.displacement.iter().zip(&self.velocity))
            .map(|(x, (d, v))| x * Complex64::new(*d, omega * v))
            .sum()
    }
}

/// A fatigue location's stress output and where it is.
#[derive(Debug, Clone, PartialEq)]
pub struct StressOutput {
    /// Location name.
    pub name: String,
    /// The cut used, m from the AP.
    pub x: f64,
    /// Index into the outputs.
    pub output: usize,
}

/// Every output of a simulation, in column order, and which are stresses.
#[derive(Debug, Clone, PartialEq)]
pub struct Outputs {
    /// The outputs.
    pub outputs: Vec<Output>,
    /// The index of the midship bending moment.
    pub bending_moment_midship: usize,
    /// The stress outputs of the fatigue locations.
    pub stresses: Vec<StressOutput>,
}

/// A column-name form of a location name: lower case, non-alphanumerics as `_`.
pub fn column_name(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect();
    while s.contains("__") {
        s = s.replace("__", "_");
    }
    s.trim_matches('_').to_string()
}

impl Outputs {
    /// The outputs of `modes` with the loads of `summation` at the cut
    /// nearest midship (`midship` m from the AP) and at each fatigue location.
    pub fn new(
        modes: &DryModes,
        summation: &LoadSummation,
        midship: f64,
        fatigue: Option<&Fatigue>,
    ) -> Outputs {
        let n = modes.modes.len();
        let unit = |r: usize| {
            let mut v = vec![0.0; n];
            v[r] = 1.0;
            v
        };
        let zero = vec![0.0; n];
        let mut outputs = vec![Output {
            name: "heave".into(),
            unit: "m",
            displacement: unit(modes.heave()),
            velocity: zero.clone(),
        }];
        let pitch = modes.pitch();
        let mut p = vec![0.0; n];
        p[pitch] = -modes.slope_at(pitch, modes.centre_of_gravity);
        outputs.push(Output {
            name: "pitch".into(),
            unit: "rad",
            displacement: p,
            velocity: zero.clone(),
        });
        for m in modes.flexible() {
            outputs.push(Output {
                name: format!("q_{}", m.index),
                unit: "m",
                displacement: unit(m.index),
                velocity: zero.clone(),
            });
        }
        let cut_near = |x: f64| {
            let c = &summation.cuts;
            (0..c.len())
                .min_by(|&a, &b| (c[a] - x).abs().total_cmp(&(c[b] - x).abs()))
                .unwrap_or(0)
        };
        let modal = |values: &[f64], scale: f64| -> (Vec<f64>, Vec<f64>) {
            (
                values.iter().map(|v| v * scale).collect(),
                values
                    .iter()
                    .zip(&summation.material_damping)
                    .map(|(v, k)| v * k * scale)
                    .collect(),
            )
        };
        // The bending moment and shear at cut `cut`, named by `place`.
        let loads = |cut: usize, place: &str| -> [Output; 2] {
            let (d, v) = modal(&summation.modal_moment[cut], 1.0);
            let (ds, vs) = modal(&summation.modal_shear[cut], 1.0);
            [
                Output {
                    name: format!("bending_moment_{place}"),
                    unit: "N m",
                    displacement: d,
                    velocity: v,
                },
                Output {
                    name: format!("shear_{place}"),
                    unit: "N",
                    displacement: ds,
                    velocity: vs,
                },
            ]
        };
        let mid = cut_near(midship);
        let bending_moment_midship = outputs.len();
        outputs.extend(loads(mid, "midship"));
        let mut stresses = Vec::new();
        if let Some(f) = fatigue {
            for loc in &f.locations {
                let cut = cut_near(loc.x);
                if cut != mid {
                    // The loads at the location's own cut.
                    outputs.extend(loads(cut, &column_name(&loc.name)));
                }
                let scale = f.stress_concentration / loc.section_modulus / 1e6;
                let (d, v) = modal(&summation.modal_moment[cut], scale);
                stresses.push(StressOutput {
                    name: loc.name.clone(),
                    x: summation.cuts[cut],
                    output: outputs.len(),
                });
                outputs.push(Output {
                    name: format!("stress_{}", column_name(&loc.name)),
                    unit: "MPa",
                    displacement: d,
                    velocity: v,
                });
            }
        }
        Outputs {
            outputs,
            bending_moment_midship,
            stresses,
        }
    }

    /// The names of the generalized coordinates in mode order: heave,
    /// pitch, q_2, q_3, …
    pub fn mode_names(&self) -> Vec<String> {
        self.outputs
            .iter()
            .filter(|o| o.name == "heave" || o.name == "pitch" || o.name.starts_with("q_"))
            .map(|o| o.name.clone())
            .collect()
    }

    /// The output matrix H (outputs × states) of a state [ξ, ξ̇, memory…]
    /// with `states` states.
    pub fn matrix(&self, states: usize) -> DMatrix<f64> {
        let n = self.outputs.first().map_or(0, |o| o.displacement.len());
        DMatrix::from_fn(self.outputs.len(), states, |i, j| {
            let o = &self.outputs[i];
            if j < n {
                o.displacement[j]
            } else if j < 2 * n {
                o.velocity[j - n]
            } else {
                0.0
            }
        })
    }
}
