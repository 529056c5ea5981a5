//! The modal structure and the coupled frequency-domain solve
//! (docs/theory.md §3, §8).
//!
//! With the dry modes normalised as in [`crate::beam`], the structural
//! matrices are diagonal: a = diag(a_rr), K = diag(ω_r² a_rr) and the
//! modal structural damping B_s = diag(2 ζ_r ω_r a_rr) (ζ_r from the ship
//! file, zero for the rigid modes). At each encounter frequency ω the
//! complex system
//!
//! ```text
//! Z(ω) ξ = E,   Z = −ω² (a + A) + i ω (B + B_s) + K + C
//! ```
//!
//! is solved by LU with partial pivoting (nalgebra), all modes together.

use crate::beam::DryModes;
use crate::ship::ModalDamping;
use crate::strip::coefficients::FrequencyCoefficients;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// Diagonal structural matrices of the modal model.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalStructure {
    /// a_rr, kg.
    pub generalized_mass: Vec<f64>,
    /// K_rr = ω_r² a_rr, N/m.
    pub stiffness: Vec<f64>,
    /// B_s,rr = 2 ζ_r ω_r a_rr, kg/s.
    pub structural_damping: Vec<f64>,
    /// ζ_r.
    pub damping_ratio: Vec<f64>,
}

impl ModalStructure {
    /// From the dry modes and the modal damping ratios of the flexible modes.
    pub fn new(modes: &DryModes, damping: &ModalDamping) -> ModalStructure {
        let mut s = ModalStructure {
            generalized_mass: Vec::new(),
            stiffness: Vec::new(),
            structural_damping: Vec::new(),
            damping_ratio: Vec::new(),
        };
        for m in &modes.modes {
            let zeta = m.kind.flexible_rank().map_or(0.0, |f| damping.ratio(f));
            s.generalized_mass.push(m.generalized_mass);
            s.stiffness.push(m.omega * m.omega * m.generalized_mass);
            s.structural_damping
                .push(2.0 * zeta * m.omega * m.generalized_mass);
            s.damping_ratio.push(zeta);
        }
        s
    }

    /// From generalized masses a_rr, dry frequencies ω_r and damping
    /// ratios ζ_r given mode by mode (the lateral modes, docs/theory.md
    /// §11.6).
    pub fn from_diagonal(generalized_mass: &[f64], omega: &[f64], ratio: &[f64]) -> ModalStructure {
        ModalStructure {
            generalized_mass: generalized_mass.to_vec(),
            stiffness: generalized_mass
                .iter()
                .zip(omega)
                .map(|(a, w)| w * w * a)
                .collect(),
            structural_damping: generalized_mass
                .iter()
                .zip(omega)
                .zip(ratio)
                .map(|((a, w), z)| 2.0 * z * w * a)
                .collect(),
            damping_ratio: ratio.to_vec(),
        }
    }

    /// Number of modes.
    pub fn modes(&self) -> usize {
        self.generalized_mass.len()
    }

    /// Z(ω) of the coupled system at encounter frequency ω with A, B of
    /// `c` and restoring `restoring`.
    pub fn impedance(
        &self,
        c: &FrequencyCoefficients,
        restoring: &DMatrix<f64>,
    ) -> DMatrix<Complex64> {
        self.impedance_at(
            c.omega_encounter,
            &c.radiation.added_mass,
            &c.radiation.damping,
            restoring,
        )
    }

    /// Z(ω) = −ω²(a + A) + iω(B_s + B) + K + C for given A, B and C at
    /// encounter frequency ω (docs/theory.md §8.1).
    pub fn impedance_at(
        &self,
        omega: f64,
        added_mass: &DMatrix<f64>,
        damping: &DMatrix<f64>,
        restoring: &DMatrix<f64>,
    ) -> DMatrix<Complex64> {
        let n = self.modes();
        let w = omega;
        let (a, b) = (added_mass, damping);
        DMatrix::from_fn(n, n, |k, l| {
            let (mass, damp, stiff) = if k == l {
                (
                    self.generalized_mass[k],
                    self.structural_damping[k],
                    self.stiffness[k],
                )
            } else {
                (0.0, 0.0, 0.0)
            };
            Complex64::new(
                -w * w * (mass + a[(k, l)]) + stiff + restoring[(k, l)],
                w * (b[(k, l)] + damp),
            )
        })
    }

    /// ξ: the generalized-coordinate RAOs per unit wave amplitude (m per m
    /// for the normalisation ψ_r = 1 at the bow), or `None` if Z is
    /// singular.
    pub fn solve(
        &self,
        c: &FrequencyCoefficients,
        restoring: &DMatrix<f64>,
    ) -> Option<Vec<Complex64>> {
        let z = self.impedance(c, restoring);
        let e = DVector::from_vec(c.excitation());
        let xi = z.lu().solve(&e)?;
        let out: Vec<Complex64> = xi.iter().copied().collect();
        out.iter()
            .all(|v| v.re.is_finite() && v.im.is_finite())
            .then_some(out)
    }
}
