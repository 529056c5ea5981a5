//! Wet natural frequencies and wet mode shapes (docs/theory.md §8.3, M §6).
//!
//! A wet mode r is a root ω of the undamped, frequency-dependent problem
//!
//! ```text
//! det[ −ω² (a + A(ω)) + K + C ] = 0
//! ```
//!
//! at zero speed (A symmetric). At a trial ω the symmetric generalized
//! eigenproblem (K + C) v = λ (a + A(ω)) v is reduced by the Cholesky
//! factor L of a + A(ω) to L⁻¹ (K + C) L⁻ᵀ y = λ y (nalgebra's symmetric
//! eigen-solver); the eigenvector dominated by dry mode r (largest
//! mass-weighted share) gives λ_r(ω), and the root of h(ω) = λ_r(ω) − ω² is
//! found by the secant method from ω = dry ω_r. The wet mode shape is
//! Σ_s ψ_s v_s, normalised to +1 at the bow like the dry modes.

use super::system::ModalStructure;
use crate::beam::{DryModes, ModeKind};
use crate::strip::coefficients::StripModel;
use nalgebra::DMatrix;

/// One wet mode.
#[derive(Debug, Clone, PartialEq)]
pub struct WetMode {
    /// The dry mode it continues (its index in the dry modes).
    pub index: usize,
    /// That dry mode's kind.
    pub kind: ModeKind,
    /// Wet natural circular frequency, rad/s.
    pub omega: f64,
    /// Hz.
    pub frequency_hz: f64,
    /// Modal coordinates v_s of the wet shape (v_r = 1 normalisation
    /// replaced by +1 at the bow, see `deflection`).
    pub coordinates: Vec<f64>,
    /// Σ_s ψ_s v_s at the beam nodes, +1 at the bow.
    pub deflection: Vec<f64>,
    /// Share Σ a_rr v_r² of the dominant dry mode in the wet mode's
    /// generalized mass (1 = uncoupled).
    pub dry_share: f64,
    /// Secant iterations used.
    pub iterations: usize,
    /// True when |h(ω)| reached the tolerance 1e-10 ω².
    pub converged: bool,
}

/// Eigenvalues and mass-normalised eigenvectors of (K + C) v = λ M v.
fn eigen(m: &DMatrix<f64>, k: &DMatrix<f64>) -> Option<(Vec<f64>, DMatrix<f64>)> {
    let sym = 0.5 * (m + m.transpose());
    let l = sym.cholesky()?.l();
    let linv = l.clone().try_inverse()?;
    let reduced = &linv * k * linv.transpose();
    let reduced = 0.5 * (&reduced + reduced.transpose());
    let e = reduced.symmetric_eigen();
    let v = linv.transpose() * e.eigenvectors;
    Some((e.eigenvalues.iter().copied().collect(), v))
}

/// λ_r(ω) and its eigenvector: the pair dominated by dry mode r, with the
/// generalized added mass A(ω) of `added_mass`.
fn dominant(
    structure: &ModalStructure,
    added_mass: &dyn Fn(f64) -> DMatrix<f64>,
    restoring: &DMatrix<f64>,
    r: usize,
    omega: f64,
) -> Option<(f64, Vec<f64>, f64)> {
    let n = structure.modes();
    let added = added_mass(omega);
    let m = DMatrix::from_fn(n, n, |i, j| {
        added[(i, j)]
            + if i == j {
                structure.generalized_mass[i]
            } else {
                0.0
            }
    });
    let k = DMatrix::from_fn(n, n, |i, j| {
        restoring[(i, j)] + if i == j { structure.stiffness[i] } else { 0.0 }
    });
    let (values, vectors) = eigen(&m, &k)?;
    let share = |c: usize| {
        let col = vectors.column(c);
        let total: f64 = (0..n)
            .map(|s| structure.generalized_mass[s] * col[s] * col[s])
            .sum();
        structure.generalized_mass[r] * col[r] * col[r] / total
    };
    let best = (0..n).max_by(|&a, &b| share(a).total_cmp(&share(b)))?;
    Some((
        values[best],
        vectors.column(best).iter().copied().collect(),
        share(best),
    ))
}

/// A root of λ_r(ω) − ω² (module doc) by the secant method from `start`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct WetRoot {
    /// ω, rad/s.
    pub omega: f64,
    /// The eigenvector there (modal coordinates, unnormalised).
    pub coordinates: Vec<f64>,
    /// Share of dry mode r in the wet mode's generalized mass.
    pub dry_share: f64,
    /// Secant iterations.
    pub iterations: usize,
    /// |h| within 1e-10 ω².
    pub converged: bool,
}

/// The wet root continuing dry mode `r` from `start` (rad/s) for the
/// structure `structure`, added mass `added_mass(ω)` and restoring.
pub(crate) fn wet_root(
    structure: &ModalStructure,
    added_mass: &dyn Fn(f64) -> DMatrix<f64>,
    restoring: &DMatrix<f64>,
    r: usize,
    start: f64,
) -> Option<WetRoot> {
    let h = |w: f64| dominant(structure, added_mass, restoring, r, w).map(|(l, _, _)| l - w * w);
    let (mut w0, mut w1) = (start, start * 0.98);
    let (Some(mut h0), Some(mut h1)) = (h(w0), h(w1)) else {
        return None;
    };
    let mut iterations = 0;
    let mut converged = false;
    while iterations < 60 {
        iterations += 1;
        if h1.abs() <= 1e-10 * w1 * w1 {
            converged = true;
            break;
        }
        let slope = (h1 - h0) / (w1 - w0);
        let mut next = if slope.is_finite() && slope != 0.0 {
            w1 - h1 / slope
        } else {
            (w1 * w1 + h1).max(0.0).sqrt()
        };
        if !(next.is_finite() && next > 0.0) {
            next = (w1 * w1 + h1).max(1e-12).sqrt();
        }
        let Some(hn) = h(next) else { break };
        (w0, h0, w1, h1) = (w1, h1, next, hn);
    }
    let (_, coordinates, dry_share) = dominant(structure, added_mass, restoring, r, w1)?;
    Some(WetRoot {
        omega: w1,
        coordinates,
        dry_share,
        iterations,
        converged,
    })
}

/// Wet modes continuing the dry modes `indices` (e.g. 2.. for the flexible
/// ones), at zero speed.
pub fn wet_modes(
    modes: &DryModes,
    structure: &ModalStructure,
    model: &StripModel,
    indices: impl IntoIterator<Item = usize>,
) -> Vec<WetMode> {
    let restoring = &model.restoring;
    let mut out = Vec::new();
    for r in indices {
        let start = if modes.modes[r].kind.is_rigid() {
            let mass = structure.generalized_mass[r];
            (restoring[(r, r)] / (2.0 * mass)).sqrt().max(1e-3)
        } else {
            modes.modes[r].omega
        };
        let added_mass = |w: f64| model.radiation(w, 0.0).added_mass;
        let Some(WetRoot {
            omega: w1,
            coordinates: v,
            dry_share: share,
            iterations,
            converged,
        }) = wet_root(structure, &added_mass, restoring, r, start)
        else {
            continue;
        };
        let nodes = modes.x().len();
        let mut deflection = vec![0.0; nodes];
        for (s, vs) in v.iter().enumerate() {
            for (d, psi) in deflection.iter_mut().zip(&modes.modes[s].deflection) {
                *d += vs * psi;
            }
        }
        let bow = deflection[nodes - 1];
        let big = deflection
            .iter()
            .fold(0.0_f64, |a, b| if b.abs() > a.abs() { *b } else { a });
        let scale = if bow.abs() > 1e-6 * big.abs() {
            bow
        } else {
            big
        };
        out.push(WetMode {
            index: r,
            kind: modes.modes[r].kind,
            omega: w1,
            frequency_hz: w1 / (2.0 * std::f64::consts::PI),
            coordinates: v.iter().map(|x| x / scale).collect(),
            deflection: deflection.iter().map(|x| x / scale).collect(),
            dry_share: share,
            iterations,
            converged,
        });
    }
    out
}
