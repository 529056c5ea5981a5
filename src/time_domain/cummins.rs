//! The Cummins equation of all modes as one linear state-space system
//! (docs/theory.md §10.1, §10.3).
//!
//! ```text
//! M ξ̈ + D ξ̇ + K̃ ξ + μ = E(t),    M = a + A∞,  D = B_s + B∞,  K̃ = K + C + C_U
//! μ_k = Σ_l c_kl · x_l,           x_l' = a_l x_l + b_l ξ̇_l
//! ```
//!
//! where the memory states x_l of column l realise the rational fits of
//! 𝒦̂_kl (all k) with the column's common poles
//! ([`crate::time_domain::fit::Realisation`]). With the state
//! z = [ξ, ξ̇, x_0, x_1, …] the system is z' = F z + G E(t),
//!
//! ```text
//! F = [[0, I, 0], [−M⁻¹K̃, −M⁻¹D, −M⁻¹C_μ], [0, B_μ, A_μ]],   G = [0; M⁻¹; 0]
//! ```
//!
//! and its impedance at frequency ω, −ω²M + iωD + K̃ + iω 𝒦̂_fit(ω),
//! equals the frequency-domain Z(ω) of §8.1 wherever the fit equals 𝒦̂
//! ([`CumminsModel::impedance`]).

use super::fit::Realisation;
use super::memory::RadiationMemory;
use crate::error::TimeDomainError;
use crate::response::system::ModalStructure;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// The Cummins equation of one condition with its memory realised.
#[derive(Debug, Clone)]
pub struct CumminsModel {
    /// M = a + A(∞), kg.
    pub mass: DMatrix<f64>,
    /// D = B_s + B(∞), kg/s.
    pub damping: DMatrix<f64>,
    /// K̃ = K + C + C_U, N/m.
    pub stiffness: DMatrix<f64>,
    /// The memory realisation of every column l (input ξ̇_l, outputs μ_k).
    pub memory: Vec<Realisation>,
    inverse_mass: DMatrix<f64>,
}

impl CumminsModel {
    /// The model of `structure` (a, K, B_s) with restoring `restoring` (C),
    /// the infinite-frequency limits and speed stiffness of `memory`, and
    /// one realisation per column of the memory.
    pub fn new(
        structure: &ModalStructure,
        restoring: &DMatrix<f64>,
        memory: &RadiationMemory,
        realisations: Vec<Realisation>,
    ) -> Result<CumminsModel, TimeDomainError> {
        let n = structure.modes();
        let mass = DMatrix::from_diagonal(&DVector::from_vec(structure.generalized_mass.clone()))
            + &memory.added_mass_infinite;
        let damping =
            DMatrix::from_diagonal(&DVector::from_vec(structure.structural_damping.clone()))
                + &memory.damping_infinite;
        let stiffness = DMatrix::from_diagonal(&DVector::from_vec(structure.stiffness.clone()))
            + restoring
            + &memory.speed_restoring;
        let inverse_mass = mass
            .clone()
            .lu()
            .try_inverse()
            .ok_or(TimeDomainError::SingularMass)?;
        debug_assert_eq!(realisations.len(), n);
        Ok(CumminsModel {
            mass,
            damping,
            stiffness,
            memory: realisations,
            inverse_mass,
        })
    }

    /// Number of modes n.
    pub fn modes(&self) -> usize {
        self.mass.nrows()
    }

    /// Number of memory states.
    pub fn memory_states(&self) -> usize {
        self.memory.iter().map(|r| r.a.nrows()).sum()
    }

    /// Number of states 2n + memory states.
    pub fn states(&self) -> usize {
        2 * self.modes() + self.memory_states()
    }

    /// F of the module doc.
    pub fn state_matrix(&self) -> DMatrix<f64> {
        let n = self.modes();
        let ns = self.states();
        let mut f = DMatrix::zeros(ns, ns);
        for i in 0..n {
            f[(i, n + i)] = 1.0;
        }
        let mk = -&self.inverse_mass * &self.stiffness;
        let md = -&self.inverse_mass * &self.damping;
        f.view_mut((n, 0), (n, n)).copy_from(&mk);
        f.view_mut((n, n), (n, n)).copy_from(&md);
        let mut offset = 2 * n;
        for (l, r) in self.memory.iter().enumerate() {
            let order = r.a.nrows();
            if order == 0 {
                continue;
            }
            f.view_mut((offset, offset), (order, order)).copy_from(&r.a);
            for i in 0..order {
                f[(offset + i, n + l)] = r.b[i];
            }
            let coupling = -&self.inverse_mass * &r.c;
            f.view_mut((n, offset), (n, order)).copy_from(&coupling);
            offset += order;
        }
        f
    }

    /// G of the module doc.
    pub fn input_matrix(&self) -> DMatrix<f64> {
        let n = self.modes();
        let mut g = DMatrix::zeros(self.states(), n);
        g.view_mut((n, 0), (n, n)).copy_from(&self.inverse_mass);
        g
    }

    /// 𝒦̂ of the realised memory at frequency ω (rad/s).
    pub fn fitted_kernel(&self, omega: f64) -> DMatrix<Complex64> {
        let n = self.modes();
        let mut k = DMatrix::zeros(n, n);
        let s = Complex64::new(0.0, omega);
        for (l, r) in self.memory.iter().enumerate() {
            let order = r.a.nrows();
            if order == 0 {
                continue;
            }
            // (sI − a)⁻¹ b, by LU of the small complex block.
            let m = DMatrix::from_fn(order, order, |i, j| {
                let d = if i == j { s } else { Complex64::new(0.0, 0.0) };
                d - r.a[(i, j)]
            });
            let b = DVector::from_fn(order, |i, _| Complex64::new(r.b[i], 0.0));
            let Some(x) = m.lu().solve(&b) else {
                continue;
            };
            for kk in 0..n {
                k[(kk, l)] = (0..order).map(|i| x[i] * r.c[(kk, i)]).sum();
            }
        }
        k
    }

    /// The impedance of the time-domain model at frequency ω,
    /// −ω²M + iωD + K̃ + iω 𝒦̂_fit(ω).
    pub fn impedance(&self, omega: f64) -> DMatrix<Complex64> {
        let iw = Complex64::new(0.0, omega);
        let kernel = self.fitted_kernel(omega);
        let n = self.modes();
        DMatrix::from_fn(n, n, |k, l| {
            Complex64::new(
                -omega * omega * self.mass[(k, l)] + self.stiffness[(k, l)],
                omega * self.damping[(k, l)],
            ) + iw * kernel[(k, l)]
        })
    }
}
