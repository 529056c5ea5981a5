//! The free decay of the 2-node coordinate after a pulse (docs/theory.md
//! §10.7).

use crate::beam::DryModes;
use crate::response::model::ResponseModel;
use crate::time_domain::analysis::decay_modes;
use crate::time_domain::outputs::Outputs;

use super::*;

/// The decay of the 2-node coordinate after a pulse of length `tau`.
pub(super) fn decay_of_two_node(
    series: &[Vec<f64>],
    outputs: &Outputs,
    modes: &DryModes,
    model: &ResponseModel,
    step: f64,
    tau: f64,
    speed: f64,
) -> Option<DecayResult> {
    let r = modes.two_node()?;
    let name = format!("q_{r}");
    let i = outputs.outputs.iter().position(|o| o.name == name)?;
    let wet = model.wet.iter().find(|w| w.index == r)?;
    // From two pulse lengths on, about 40 samples per wet period, at most 1500 samples.
    let from = (2.0 * tau / step).ceil() as usize;
    let per_period = 2.0 * std::f64::consts::PI / wet.omega / step;
    let stride = ((per_period / 40.0).floor() as usize).max(1);
    let record: Vec<f64> = series[i]
        .get(from..)?
        .iter()
        .step_by(stride)
        .take(1500)
        .copied()
        .collect();
    let found = decay_modes(&record, step * stride as f64, 40);
    let mode = found.iter().copied().min_by(|a, b| {
        (a.omega - wet.omega)
            .abs()
            .total_cmp(&(b.omega - wet.omega).abs())
    })?;
    let rad = model.strip.radiation(wet.omega, speed);
    let s = &model.structure;
    let v = &wet.coordinates;
    let n = v.len();
    let (mut mass, mut damping) = (0.0, 0.0);
    for k in 0..n {
        for l in 0..n {
            let (m, d) = if k == l {
                (s.generalized_mass[k], s.structural_damping[k])
            } else {
                (0.0, 0.0)
            };
            mass += v[k] * v[l] * (m + rad.added_mass[(k, l)]);
            damping += v[k] * v[l] * (d + rad.damping[(k, l)]);
        }
    }
    Some(DecayResult {
        output: name,
        mode,
        wet_omega: wet.omega,
        expected_damping_ratio: damping / (2.0 * wet.omega * mass),
        from: from as f64 * step,
    })
}
