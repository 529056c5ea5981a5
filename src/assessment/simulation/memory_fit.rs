//! The rational fits of the radiation memory and their checks
//! (docs/theory.md §10.3–10.4).

use crate::error::{Error, TimeDomainError};
use crate::response::system::ModalStructure;
use crate::time_domain::cummins::CumminsModel;
use crate::time_domain::fit::{fit_column, ColumnFit, FitOptions};
use crate::time_domain::memory::{OgilvieResidual, RadiationMemory, Retardation};
use nalgebra::DMatrix;
use num_complex::Complex64;
use rayon::prelude::*;

/// The radiation memory, its fits and their checks.
#[derive(Debug, Clone)]
pub struct MemorySummary {
    /// The sampled memory.
    pub memory: RadiationMemory,
    /// 𝒦(t) of every pair.
    pub retardation: Retardation,
    /// Ogilvie's residual per pair.
    pub ogilvie: OgilvieResidual,
    /// max |𝒦̂_kl| over the fitted samples.
    pub kernel_scale: DMatrix<f64>,
    /// The fit of each column.
    pub fits: Vec<ColumnFit>,
    /// The highest fitted frequency, rad/s.
    pub fit_top: f64,
    /// Fit error per pair: max |𝒦̂_fit − 𝒦̂| over the pair's max |𝒦̂|.
    pub fit_error: DMatrix<f64>,
    /// The same over the largest max |𝒦̂| of the pair's row and column
    /// diagonal, √(max|𝒦̂_kk| max|𝒦̂_ll|): the error's weight in the system.
    pub fit_error_of_diagonal: DMatrix<f64>,
    /// Impulse response of the fit against 𝒦(t) from `impulse_from` on:
    /// max difference over max |𝒦_kl|.
    pub impulse_error: DMatrix<f64>,
    /// Start of that comparison, s: half a period of 1.5 × the highest wet
    /// frequency (before it, the fit's stand-in for the tail beyond the
    /// fitted band, a spike no retained mode feels).
    pub impulse_from: f64,
    /// min over the fitted samples of the smallest eigenvalue of the
    /// Hermitian part of 𝒦̂_fit, over max |𝒦̂|: ≥ 0 for a passive memory.
    pub passivity: f64,
    /// The largest real part of the eigenvalues of the Cummins system, 1/s.
    pub largest_real_part: f64,
    /// max over the solved frequencies of ‖Z_td − Z‖/‖Z‖ (Frobenius).
    pub impedance_error: f64,
}

/// The fits reach this multiple of max(2 ω_c, 1.5 × the highest wet frequency).
const FIT_EXTENT: f64 = 4.0;

/// Largest fit error of any pair, relative to √(max|𝒦̂_kk| max|𝒦̂_ll|),
/// accepted without a warning.
pub const ACCEPTED_FIT_ERROR: f64 = 2e-2;

/// Smallest sample weight of the memory fits, relative to the largest.
const WEIGHT_FLOOR: f64 = 0.05;

/// The rational fits of every memory column on the samples up to
/// max(2 ω_c, 1.5 × the highest wet frequency), with their checks.
pub(super) fn fit_memory(
    memory: RadiationMemory,
    retardation: Retardation,
    ogilvie: OgilvieResidual,
    highest_wet: f64,
    (structure, restoring): (&ModalStructure, &DMatrix<f64>),
    options: &FitOptions,
) -> Result<MemorySummary, Error> {
    let n = memory.modes();
    let top_solved = memory.omega[memory.solved - 1];
    let fit_top = FIT_EXTENT * (2.0 * top_solved).max(1.5 * highest_wet);
    let used: Vec<usize> = (0..memory.omega.len())
        .filter(|&j| memory.omega[j] <= fit_top)
        .collect();
    let omega: Vec<f64> = used.iter().map(|&j| memory.omega[j]).collect();
    let kernels: Vec<Vec<Vec<Complex64>>> = (0..n)
        .map(|l| {
            (0..n)
                .map(|k| {
                    let all = memory.kernel_of_pair(k, l);
                    used.iter().map(|&j| all[j]).collect()
                })
                .collect()
        })
        .collect();
    let fits: Vec<ColumnFit> = kernels
        .par_iter()
        .enumerate()
        .map(|(l, values)| {
            // Response-relative accuracy (§10.3): weights ω_j / |Z_ll(ω_j)|,
            // the size of the memory force iω 𝒦̂ against the impedance of
            // the column's own mode, normalised to 1 at most and floored
            // at WEIGHT_FLOOR.
            let sensitivity: Vec<f64> = used
                .iter()
                .map(|&j| {
                    let w = memory.omega[j];
                    let z = structure.impedance_at(
                        w,
                        &memory.added_mass[j],
                        &memory.damping[j],
                        restoring,
                    );
                    w / z[(l, l)].norm().max(f64::MIN_POSITIVE)
                })
                .collect();
            let top = sensitivity.iter().copied().fold(0.0, f64::max);
            let options = FitOptions {
                weights: Some(
                    sensitivity
                        .iter()
                        .map(|v| (v / top).max(WEIGHT_FLOOR))
                        .collect(),
                ),
                ..options.clone()
            };
            fit_column(&omega, values, &options).map_err(|e| TimeDomainError::Fit {
                column: l,
                message: e.to_string(),
            })
        })
        .collect::<Result<_, _>>()?;
    let scale = DMatrix::from_fn(n, n, |k, l| {
        kernels[l][k].iter().map(|v| v.norm()).fold(0.0, f64::max)
    });
    let fit_error = DMatrix::from_fn(n, n, |k, l| {
        let worst = omega
            .iter()
            .zip(&kernels[l][k])
            .map(|(w, v)| (fits[l].fit.evaluate(k, Complex64::new(0.0, *w)) - v).norm())
            .fold(0.0, f64::max);
        worst / scale[(k, l)].max(f64::MIN_POSITIVE)
    });
    let fit_error_of_diagonal = DMatrix::from_fn(n, n, |k, l| {
        let worst = fit_error[(k, l)] * scale[(k, l)];
        worst
            / (scale[(k, k)] * scale[(l, l)])
                .sqrt()
                .max(f64::MIN_POSITIVE)
    });
    // The fits follow 𝒦̂ up to the fitted band only: content above it
    // (a fast pole standing for the tail beyond) makes a spike of width
    // ≈ 1/ω_top at t = 0 that no retained mode feels; K(t) is compared
    // from half a period of 1.5 × the highest wet frequency on.
    let impulse_start = std::f64::consts::PI / (1.5 * highest_wet);
    let impulse_error = DMatrix::from_fn(n, n, |k, l| {
        let exact: Vec<f64> = retardation.kernel.iter().map(|m| m[(k, l)]).collect();
        let peak = exact.iter().map(|v| v.abs()).fold(0.0, f64::max);
        let worst = retardation
            .time
            .iter()
            .zip(&exact)
            .filter(|(t, _)| **t >= impulse_start)
            .map(|(t, v)| (fits[l].fit.impulse_response(k, *t) - v).abs())
            .fold(0.0, f64::max);
        worst / peak.max(f64::MIN_POSITIVE)
    });
    let largest = scale.iter().copied().fold(0.0, f64::max);
    let passivity = omega
        .iter()
        .map(|&w| {
            let s = Complex64::new(0.0, w);
            let k = DMatrix::from_fn(n, n, |a, b| fits[b].fit.evaluate(a, s));
            let hermitian = (&k + k.adjoint()) * Complex64::new(0.5, 0.0);
            // Real symmetric embedding [[Re, −Im], [Im, Re]] of the Hermitian part.
            let r = DMatrix::from_fn(2 * n, 2 * n, |i, j| {
                let (ii, jj) = (i % n, j % n);
                let v = hermitian[(ii, jj)];
                match (i < n, j < n) {
                    (true, true) | (false, false) => v.re,
                    (true, false) => -v.im,
                    (false, true) => v.im,
                }
            });
            r.symmetric_eigenvalues()
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min)
        })
        .fold(f64::INFINITY, f64::min)
        / largest.max(f64::MIN_POSITIVE);
    Ok(MemorySummary {
        memory,
        retardation,
        ogilvie,
        kernel_scale: scale,
        fits,
        fit_top,
        fit_error,
        fit_error_of_diagonal,
        impulse_error,
        impulse_from: impulse_start,
        passivity,
        largest_real_part: 0.0,
        impedance_error: 0.0,
    })
}

/// max over the memory samples up to `top` (rad/s) of
/// ‖Z_td(ω) − Z(ω)‖/‖Z(ω)‖ (Frobenius): the state-space model's impedance
/// against the frequency domain's, through the band the simulation
/// resolves (the solved sections and the tail above them).
pub(super) fn impedance_error(
    cummins: &CumminsModel,
    structure: &ModalStructure,
    restoring: &DMatrix<f64>,
    memory: &RadiationMemory,
    top: f64,
) -> f64 {
    (0..memory.omega.len())
        .into_par_iter()
        .filter(|&j| memory.omega[j] <= top)
        .map(|j| {
            let w = memory.omega[j];
            let z = structure.impedance_at(w, &memory.added_mass[j], &memory.damping[j], restoring);
            (cummins.impedance(w) - &z).norm() / z.norm()
        })
        .reduce(|| 0.0, f64::max)
}
