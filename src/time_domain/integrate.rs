//! Exact time stepping of the linear state-space model x' = F x + G u(t),
//! y = H x + D u, for an input that is linear between its samples (the
//! first-order hold; docs/theory.md §10 for the Cummins model it serves).
//!
//! Symbols: x ∈ ℝⁿ the state (generalized coordinates, their velocities,
//! radiation-memory states), u ∈ ℝᵐ the input (generalized forces), y ∈ ℝᵖ
//! the outputs; F (n × n), G (n × m), H (p × n), D (p × m) real; h the
//! step, t_j = j h, u_j = u(t_j), x_j = x(t_j).
//!
//! # The first-order hold
//!
//! On [t_j, t_j + h] the input is u(t_j + τ) = u_j + (u_{j+1} − u_j) τ/h.
//! Variation of constants gives, exactly,
//!
//! ```text
//! x_{j+1} = Φ x_j + Γ_a u_j + Γ_b (u_{j+1} − u_j) = Φ x_j + Γ₀ u_j + Γ₁ u_{j+1},
//! Φ  = e^{F h},
//! Γ_a = ∫₀ʰ e^{F σ} dσ G,          Γ_b = (1/h) ∫₀ʰ e^{F σ} (h − σ) dσ G,
//! Γ₀ = Γ_a − Γ_b,                  Γ₁ = Γ_b.
//! ```
//!
//! All three come from one exponential of the augmented matrix (Van Loan
//! 1978; the first-order-hold discretisation of Franklin, Powell & Workman,
//! *Digital Control of Dynamic Systems*, §6.3):
//!
//! ```text
//!     ⎡ F h  G h  0 ⎤   ⎡ Φ  Γ_a  Γ_b ⎤
//! exp ⎢ 0    0    I ⎥ = ⎢ 0  I    I   ⎥      (blocks n, m, m).
//!     ⎣ 0    0    0 ⎦   ⎣ 0  0    I   ⎦
//! ```
//!
//! (With M(s) = exp of s times the matrix, the (2,3) block is s I, and the
//! (1,3) block solves B₁₃' = F h B₁₃ + G h s, so B₁₃(1) = ∫₀¹ e^{F h (1−s)}
//! G h s ds = Γ_b after σ = h(1 − s); the (1,2) block is ∫₀¹ e^{F h (1−s)}
//! G h ds = Γ_a.) The exponential is nalgebra's `DMatrix::exp` (scaling and
//! squaring with Padé degrees 3 … 13 chosen by Al-Mohy & Higham 2009, after
//! scipy). The G block is scaled by a power of two α (exact) so that
//! ‖α G h‖₁ ≈ max(‖F h‖₁, 1) and the number of squarings is set by F h, not
//! by the units of G; Γ_a, Γ_b are the blocks divided by α. A test compares
//! it with a Taylor series with scaling and squaring of its own and with
//! the closed form of a damped oscillator: ≤ 1e-14 relative.
//!
//! # Stepping
//!
//! With the shifted state ξ_j = x_j − Γ₁ u_j the recursion takes one input
//! per step:
//!
//! ```text
//! ξ_{j+1} = Φ ξ_j + Ψ u_j,   Ψ = Φ Γ₁ + Γ₀,
//! y_j     = H ξ_j + D' u_j,  D' = D + H Γ₁,
//! ```
//!
//! so a step costs (n + p)(n + m) multiply-adds: one product of the matrix
//! [[Φ, Ψ], [H, D']] with [ξ_j; u_j] gives ξ_{j+1} and y_j together. Two
//! kernels run it, both sequential (the same bits whatever the thread
//! count) and chosen once in [`FirstOrderHold::new`]:
//!
//! - **dense**: that product, the matrix packed in row panels of 16 rows
//!   stored column by column (each column of a panel one contiguous run of
//!   16 values: two AVX-512 or four AVX2 registers of accumulators, an FMA
//!   per value, the panel data aligned to 64 bytes);
//! - **modal**: the real eigen-decomposition F W = W Λ (faer, sequential).
//!   A complex pair λ = a ± i b with eigenvectors p ± i q gives
//!   F [p q] = [p q] [[a, b], [−b, a]], so in the coordinates η = W⁻¹ ξ,
//!   ordered [η_P; η_Q; η_R] (pairs' p parts, their q parts, real
//!   eigenvalues), the step is diagonal:
//!
//!   ```text
//!   η_P' = α ∘ η_P + β ∘ η_Q + (W⁻¹Ψ u_j)_P,     α = e^{a h} cos b h,
//!   η_Q' = α ∘ η_Q − β ∘ η_P + (W⁻¹Ψ u_j)_Q,     β = e^{a h} sin b h,
//!   η_R' = e^{λ h} ∘ η_R + (W⁻¹Ψ u_j)_R,
//!   y_j  = (H W) η_j + D' u_j:
//!   ```
//!
//!   one complex multiplication per pair (η_P − i η_Q is the complex modal
//!   amplitude of λ; keeping one of each pair and taking 2 Re is the same
//!   thing in real arithmetic), (n + p) m + p n multiply-adds a step.
//!
//! The modal form is only as good as W is conditioned: with κ the 1-norm
//! condition number of W after scaling its rows and columns to unit size
//! (states' units removed), its error is of order ε κ. It is used when
//! κ ≤ [`MODAL_CONDITION_LIMIT`] and, over [`MODAL_TRIAL_STEPS`] steps from
//! a random state with zero input and from rest under random input, every
//! state component agrees with the dense stepping to
//! [`MODAL_TRIAL_TOLERANCE`] of its largest value; otherwise (a defective or
//! nearly defective F, a failed decomposition) `run` steps densely.
//! [`FirstOrderHold::modal_check`] reports the numbers.
//!
//! Measured on one core of the build machine (AMD EPYC, AVX-512, 2.6 GHz;
//! benches/time_domain.rs), 10 000 steps, m = 8, p = 20: see the timings
//! in `run`'s documentation.

use faer::diag::Diag;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::evd::{self, ComputeEigenvectors};
use faer::{Mat, Par};
use nalgebra::linalg::balancing::{balance_parlett_reinsch, unbalance};
use nalgebra::DMatrix;

/// Largest condition number of the scaled eigenvector matrix for which the
/// modal stepping is tried (its error is of order 1e-16 times it).
pub const MODAL_CONDITION_LIMIT: f64 = 1e7;
/// Steps of each trial run comparing the modal with the dense stepping.
pub const MODAL_TRIAL_STEPS: usize = 256;
/// Largest difference, relative to each state component's largest value in
/// the trial, accepted between modal and dense stepping.
pub const MODAL_TRIAL_TOLERANCE: f64 = 1e-9;

/// Which kernel steps the system.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stepping {
    /// The (n + p) × (n + m) matrix-vector product each step.
    Dense,
    /// The diagonalised (modal) recursion.
    Modal,
}

/// What decided between the modal and the dense stepping.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModalCheck {
    /// κ₁ of the row- and column-scaled eigenvector matrix (∞ if the
    /// decomposition failed or W is singular).
    pub condition: f64,
    /// Largest relative difference modal − dense over the trials (NaN if
    /// not run because κ was too large).
    pub trial_difference: f64,
    /// Whether `run` uses the modal stepping.
    pub accepted: bool,
}

/// The diagonal (modal) form of the stepping.
#[derive(Debug, Clone)]
struct Modal {
    /// Complex pairs (n_P = n_Q).
    pairs: usize,
    /// α and β of each pair.
    alpha: Vec<f64>,
    beta: Vec<f64>,
    /// e^{λh} of the real eigenvalues.
    rho: Vec<f64>,
    /// W, columns [P Q R].
    w: DMatrix<f64>,
    /// S: 1 / the largest entry of each row of W (the states' natural units).
    row_scale: Vec<f64>,
    /// W⁻¹.
    w_inv: DMatrix<f64>,
    /// W⁻¹ Ψ.
    psi: DMatrix<f64>,
}

/// Exact stepping of x' = F x + G u for input linear between samples at a
/// fixed step (see the module documentation).
#[derive(Debug, Clone)]
pub struct FirstOrderHold {
    step: f64,
    phi: DMatrix<f64>,
    gamma0: DMatrix<f64>,
    gamma1: DMatrix<f64>,
    /// Ψ = Φ Γ₁ + Γ₀.
    psi: DMatrix<f64>,
    modal: Option<Modal>,
    check: ModalCheck,
}

impl FirstOrderHold {
    /// Φ, Γ₀, Γ₁ of the state-space model x' = F x + G u at the step `step`
    /// (seconds, or whatever unit F is per), and the modal form if it is
    /// well conditioned (the module documentation says when).
    ///
    /// # Panics
    ///
    /// If F is not square, G has not n rows or no column, an entry is not
    /// finite, or `step` is not a positive finite number.
    pub fn new(f: &DMatrix<f64>, g: &DMatrix<f64>, step: f64) -> FirstOrderHold {
        let n = f.nrows();
        assert!(n > 0 && f.ncols() == n, "F must be square and non-empty");
        assert!(
            g.nrows() == n && g.ncols() > 0,
            "G must have n rows and at least one column"
        );
        assert!(step.is_finite() && step > 0.0, "the step must be positive");
        assert!(
            f.iter().chain(g.iter()).all(|v| v.is_finite()),
            "F and G must be finite"
        );
        let (phi, gamma0, gamma1) = hold_matrices(f, g, step);
        let psi = &phi * &gamma1 + &gamma0;
        let mut hold = FirstOrderHold {
            step,
            phi,
            gamma0,
            gamma1,
            psi,
            modal: None,
            check: ModalCheck {
                condition: f64::INFINITY,
                trial_difference: f64::NAN,
                accepted: false,
            },
        };
        if let Some((modal, condition)) = modal_form(f, step, &hold.psi) {
            hold.check.condition = condition;
            if condition <= MODAL_CONDITION_LIMIT {
                hold.modal = Some(modal);
                let difference = hold.trial_difference();
                hold.check.trial_difference = difference;
                hold.check.accepted = difference <= MODAL_TRIAL_TOLERANCE;
                if !hold.check.accepted {
                    hold.modal = None;
                }
            }
        }
        hold
    }

    /// The step h.
    pub fn step(&self) -> f64 {
        self.step
    }

    /// Φ = e^{F h}.
    pub fn phi(&self) -> &DMatrix<f64> {
        &self.phi
    }

    /// Γ₀, the weight of u_j in x_{j+1}.
    pub fn gamma0(&self) -> &DMatrix<f64> {
        &self.gamma0
    }

    /// Γ₁, the weight of u_{j+1} in x_{j+1}.
    pub fn gamma1(&self) -> &DMatrix<f64> {
        &self.gamma1
    }

    /// The kernel [`FirstOrderHold::run`] uses.
    pub fn stepping(&self) -> Stepping {
        if self.modal.is_some() {
            Stepping::Modal
        } else {
            Stepping::Dense
        }
    }

    /// The numbers that chose the stepping.
    pub fn modal_check(&self) -> ModalCheck {
        self.check
    }

    /// Steps from `x0` over the inputs u_j (row j of the row-major
    /// (N + 1) × m `inputs`, j = 0 … N: N steps), writing y_j = H x_j + D u_j
    /// for j = 0 … N into row j of the row-major (N + 1) × p `outputs`;
    /// returns x_N. Uses [`FirstOrderHold::stepping`]; sequential and
    /// deterministic.
    ///
    /// Measured (one core, AMD EPYC with AVX-512 at 2.6 GHz, shared;
    /// benches/time_domain.rs), 10 000 steps with m = 8, p = 20:
    /// n = 112: modal 2.6 ms, dense 12.5 ms (nalgebra gemv for the same
    /// recursion 35 ms); n = 200: modal 4.3 ms, dense 34 ms (gemv 100 ms).
    /// The dense kernel is bound by the bandwidth from the L2 cache (the
    /// matrix is 127 kB at n = 112); the modal data fit in L1.
    ///
    /// # Panics
    ///
    /// If `x0` has not n values, `inputs` is empty or not a whole number of
    /// rows of m, `h` is not p × n, `d` not p × m, or `outputs` has not
    /// (N + 1) p values.
    pub fn run(
        &self,
        x0: &[f64],
        inputs: &[f64],
        h: &DMatrix<f64>,
        d: &DMatrix<f64>,
        outputs: &mut [f64],
    ) -> Vec<f64> {
        self.run_with(self.stepping(), x0, inputs, h, d, outputs)
    }

    /// [`FirstOrderHold::run`] with the kernel given (to compare them).
    ///
    /// # Panics
    ///
    /// As `run`, and if `stepping` is [`Stepping::Modal`] when the modal
    /// form was not accepted.
    pub fn run_with(
        &self,
        stepping: Stepping,
        x0: &[f64],
        inputs: &[f64],
        h: &DMatrix<f64>,
        d: &DMatrix<f64>,
        outputs: &mut [f64],
    ) -> Vec<f64> {
        let (n, m, p) = (self.phi.nrows(), self.gamma0.ncols(), h.nrows());
        assert_eq!(x0.len(), n, "x0 must have n values");
        assert!(
            !inputs.is_empty() && inputs.len() % m == 0,
            "inputs must be N + 1 ≥ 1 rows of m values"
        );
        assert!(h.ncols() == n, "H must be p × n");
        assert!(d.nrows() == p && d.ncols() == m, "D must be p × m");
        assert_eq!(
            outputs.len(),
            inputs.len() / m * p,
            "outputs must be (N + 1) × p"
        );
        match stepping {
            Stepping::Dense => self.run_dense(x0, inputs, h, d, outputs),
            Stepping::Modal => {
                let modal = self
                    .modal
                    .as_ref()
                    .expect("the modal form was not accepted");
                self.run_modal(modal, x0, inputs, h, d, outputs)
            }
        }
    }

    /// ξ₀ = x₀ − Γ₁ u₀.
    fn shifted(&self, x0: &[f64], u0: &[f64]) -> Vec<f64> {
        let g1u = &self.gamma1 * nalgebra::DVectorView::from_slice(u0, u0.len());
        x0.iter().zip(g1u.iter()).map(|(x, g)| x - g).collect()
    }

    /// x_N = ξ_N + Γ₁ u_N.
    fn unshifted(&self, xi: &[f64], u: &[f64]) -> Vec<f64> {
        let g1u = &self.gamma1 * nalgebra::DVectorView::from_slice(u, u.len());
        xi.iter().zip(g1u.iter()).map(|(x, g)| x + g).collect()
    }

    fn run_dense(
        &self,
        x0: &[f64],
        inputs: &[f64],
        h: &DMatrix<f64>,
        d: &DMatrix<f64>,
        outputs: &mut [f64],
    ) -> Vec<f64> {
        let (n, m, p) = (self.phi.nrows(), self.gamma0.ncols(), h.nrows());
        let d_shifted = d + h * &self.gamma1;
        // [[Φ, Ψ], [H, D']] applied to v = [ξ_j; u_j].
        let matrix = Panels::new(n + p, n + m, |i, k| match (i < n, k < n) {
            (true, true) => self.phi[(i, k)],
            (true, false) => self.psi[(i, k - n)],
            (false, true) => h[(i - n, k)],
            (false, false) => d_shifted[(i - n, k - n)],
        });
        let mut v = vec![0.0; n + m];
        v[..n].copy_from_slice(&self.shifted(x0, &inputs[..m]));
        let mut w = vec![0.0; matrix.padded_rows()];
        let steps = inputs.len() / m - 1;
        for j in 0..=steps {
            v[n..].copy_from_slice(&inputs[j * m..(j + 1) * m]);
            matrix.apply(&v, &mut w);
            outputs[j * p..(j + 1) * p].copy_from_slice(&w[n..n + p]);
            if j < steps {
                v[..n].copy_from_slice(&w[..n]);
            }
        }
        self.unshifted(&v[..n], &inputs[steps * m..])
    }

    fn run_modal(
        &self,
        modal: &Modal,
        x0: &[f64],
        inputs: &[f64],
        h: &DMatrix<f64>,
        d: &DMatrix<f64>,
        outputs: &mut [f64],
    ) -> Vec<f64> {
        let (n, m, p) = (self.phi.nrows(), self.gamma0.ncols(), h.nrows());
        let (np, nr) = (modal.pairs, n - 2 * modal.pairs);
        let c = h * &modal.w;
        let d_shifted = d + h * &self.gamma1;
        // [H W, D'] applied to v = [η_j; u_j]; W⁻¹Ψ applied to u_j.
        let output = Panels::new(p, n + m, |i, k| {
            if k < n {
                c[(i, k)]
            } else {
                d_shifted[(i, k - n)]
            }
        });
        let input = Panels::new(n, m, |i, k| modal.psi[(i, k)]);
        let xi0 = self.shifted(x0, &inputs[..m]);
        let eta0 = &modal.w_inv * nalgebra::DVector::from_column_slice(&xi0);
        let mut v = vec![0.0; n + m];
        v[..n].copy_from_slice(eta0.as_slice());
        let mut y = vec![0.0; output.padded_rows()];
        let mut t = vec![0.0; input.padded_rows()];
        let steps = inputs.len() / m - 1;
        for j in 0..=steps {
            let u = &inputs[j * m..(j + 1) * m];
            v[n..].copy_from_slice(u);
            output.apply(&v, &mut y);
            outputs[j * p..(j + 1) * p].copy_from_slice(&y[..p]);
            if j < steps {
                input.apply(u, &mut t);
                let (eta_p, rest) = v[..n].split_at_mut(np);
                let (eta_q, eta_r) = rest.split_at_mut(np);
                let (t_p, rest) = t[..n].split_at_mut(np);
                let (t_q, t_r) = rest.split_at_mut(np);
                modal_step(
                    (eta_p, eta_q, eta_r),
                    (t_p, t_q, t_r),
                    (&modal.alpha, &modal.beta, &modal.rho),
                );
                debug_assert_eq!(eta_r.len(), nr);
            }
        }
        let eta = nalgebra::DVector::from_column_slice(&v[..n]);
        let xi = &modal.w * eta;
        self.unshifted(xi.as_slice(), &inputs[steps * m..])
    }

    /// Largest relative difference between the modal and the dense stepping
    /// over two trial runs of [`MODAL_TRIAL_STEPS`] steps, from a random
    /// state with zero input and from rest under a random input: the
    /// largest difference of the states relative to the largest state, both
    /// in the units S in which W's rows are of unit size (so that a state
    /// component is measured against the modes that make it up).
    fn trial_difference(&self) -> f64 {
        let (n, m) = (self.phi.nrows(), self.gamma0.ncols());
        let identity = DMatrix::identity(n, n);
        let zero = DMatrix::zeros(n, m);
        let mut random = SplitMix64(0x5EED_0F71_21A1);
        let rows = MODAL_TRIAL_STEPS + 1;
        let mut worst: f64 = 0.0;
        for trial in 0..2 {
            let (x0, inputs): (Vec<f64>, Vec<f64>) = if trial == 0 {
                let x0 = (0..n)
                    .map(|_| {
                        let v = random.uniform() - 0.5;
                        v.signum() * (0.5 + v.abs())
                    })
                    .collect();
                (x0, vec![0.0; rows * m])
            } else {
                let inputs = (0..rows * m)
                    .map(|_| 2.0 * random.uniform() - 1.0)
                    .collect();
                (vec![0.0; n], inputs)
            };
            let mut dense = vec![0.0; rows * n];
            let mut modal = vec![0.0; rows * n];
            self.run_with(Stepping::Dense, &x0, &inputs, &identity, &zero, &mut dense);
            self.run_with(Stepping::Modal, &x0, &inputs, &identity, &zero, &mut modal);
            let scale = &self.modal.as_ref().expect("modal form").row_scale;
            worst = nan_max(worst, relative_difference(&dense, &modal, scale));
        }
        worst
    }
}

/// The larger of a and b, NaN if either is.
fn nan_max(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.max(b)
    }
}

/// max_j ‖S (a_j − b_j)‖∞ / max_j ‖S a_j‖∞ over the rows j of a and b
/// (S = diag(`scale`)); 0 if both are zero, NaN if b has NaN.
fn relative_difference(reference: &[f64], other: &[f64], scale: &[f64]) -> f64 {
    let n = scale.len();
    let (mut size, mut difference) = (0.0f64, 0.0f64);
    for (r, o) in reference.chunks_exact(n).zip(other.chunks_exact(n)) {
        for ((&r, &o), &s) in r.iter().zip(o).zip(scale) {
            size = size.max((s * r).abs());
            difference = nan_max(difference, (s * (r - o)).abs());
        }
    }
    if difference == 0.0 {
        0.0
    } else {
        difference / size
    }
}

/// A small deterministic generator (SplitMix64) for the trial inputs.
struct SplitMix64(u64);

impl SplitMix64 {
    /// Uniform on [0, 1).
    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// One modal step in place: η ← E η + t (see the module documentation).
#[inline(always)]
fn modal_step(
    (eta_p, eta_q, eta_r): (&mut [f64], &mut [f64], &mut [f64]),
    (t_p, t_q, t_r): (&[f64], &[f64], &[f64]),
    (alpha, beta, rho): (&[f64], &[f64], &[f64]),
) {
    let pairs = eta_p.iter_mut().zip(eta_q.iter_mut());
    let weights = alpha.iter().zip(beta).zip(t_p.iter().zip(t_q));
    for ((p, q), ((&a, &b), (&tp, &tq))) in pairs.zip(weights) {
        let (p0, q0) = (*p, *q);
        *p = a.mul_add(p0, b.mul_add(q0, tp));
        *q = a.mul_add(q0, (-b).mul_add(p0, tq));
    }
    for ((r, &e), &t) in eta_r.iter_mut().zip(rho).zip(t_r) {
        *r = e.mul_add(*r, t);
    }
}

/// Φ, Γ₀, Γ₁ from the exponential of the augmented matrix.
fn hold_matrices(
    f: &DMatrix<f64>,
    g: &DMatrix<f64>,
    step: f64,
) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let (n, m) = (f.nrows(), g.ncols());
    let mut a = DMatrix::zeros(n + 2 * m, n + 2 * m);
    a.view_mut((0, 0), (n, n)).copy_from(&(f * step));
    a.view_mut((0, n), (n, m)).copy_from(&(g * step));
    for i in 0..m {
        a[(n + i, n + m + i)] = 1.0;
    }
    let balance = balance_parlett_reinsch(&mut a);
    let mut e = a.exp();
    unbalance(&mut e, &balance);
    let phi = e.view((0, 0), (n, n)).into_owned();
    let gamma_a = e.view((0, n), (n, m));
    let gamma_b = e.view((0, n + m), (n, m)).into_owned();
    (phi, gamma_a - &gamma_b, gamma_b)
}

/// max_k Σ_i |a_ik|.
fn one_norm(a: &DMatrix<f64>) -> f64 {
    a.column_iter()
        .map(|c| c.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// The modal form of the stepping and κ, or None if the decomposition
/// fails, its pairs are not exact conjugates, or W is singular.
fn modal_form(f: &DMatrix<f64>, step: f64, psi: &DMatrix<f64>) -> Option<(Modal, f64)> {
    let n = f.nrows();
    let mut balanced = f.clone();
    let balance = balance_parlett_reinsch(&mut balanced);
    let a = Mat::from_fn(n, n, |i, j| balanced[(i, j)]);
    let mut re = Diag::<f64>::zeros(n);
    let mut im = Diag::<f64>::zeros(n);
    let mut u = Mat::<f64>::zeros(n, n);
    let par = Par::Seq;
    let mut buffer = MemBuffer::new(evd::evd_scratch::<f64>(
        n,
        ComputeEigenvectors::No,
        ComputeEigenvectors::Yes,
        par,
        Default::default(),
    ));
    evd::evd_real(
        a.as_ref(),
        re.as_mut(),
        im.as_mut(),
        None,
        Some(u.as_mut()),
        par,
        MemStack::new(&mut buffer),
        Default::default(),
    )
    .ok()?;
    let (re, im) = (re.column_vector(), im.column_vector());
    // Real eigenvalues alone, pairs as (j, j + 1) with eigenvectors
    // U[:, j] ± i U[:, j + 1] (LAPACK's convention, kept by faer).
    let (mut pairs, mut reals) = (Vec::new(), Vec::new());
    let mut j = 0;
    while j < n {
        if im[j] == 0.0 {
            reals.push(j);
            j += 1;
        } else if j + 1 < n && im[j + 1] == -im[j] && re[j + 1] == re[j] {
            pairs.push(j);
            j += 2;
        } else {
            return None;
        }
    }
    let np = pairs.len();
    for j in 0..n {
        for i in 0..n {
            u[(i, j)] *= balance[i];
        }
    }
    let mut w = DMatrix::zeros(n, n);
    let (mut alpha, mut beta, mut rho) = (Vec::new(), Vec::new(), Vec::new());
    for (k, &j) in pairs.iter().enumerate() {
        let norm = (0..n)
            .map(|i| u[(i, j)].powi(2) + u[(i, j + 1)].powi(2))
            .sum::<f64>()
            .sqrt();
        for i in 0..n {
            w[(i, k)] = u[(i, j)] / norm;
            w[(i, np + k)] = u[(i, j + 1)] / norm;
        }
        let decay = (re[j] * step).exp();
        let (sin, cos) = (im[j] * step).sin_cos();
        alpha.push(decay * cos);
        beta.push(decay * sin);
    }
    for (k, &j) in reals.iter().enumerate() {
        let norm = (0..n).map(|i| u[(i, j)].powi(2)).sum::<f64>().sqrt();
        for i in 0..n {
            w[(i, 2 * np + k)] = u[(i, j)] / norm;
        }
        rho.push((re[j] * step).exp());
    }
    // Ŵ = S W D with rows (S) then columns (D) scaled to unit size; κ₁(Ŵ);
    // W⁻¹ = D Ŵ⁻¹ S.
    let row_scale: Vec<f64> = w
        .row_iter()
        .map(|r| 1.0 / r.iter().fold(0.0f64, |a, v| a.max(v.abs())))
        .collect();
    let mut scaled = DMatrix::from_fn(n, n, |i, k| row_scale[i] * w[(i, k)]);
    let column_scale: Vec<f64> = scaled
        .column_iter()
        .map(|c| 1.0 / c.iter().map(|v| v.abs()).sum::<f64>())
        .collect();
    for (k, mut c) in scaled.column_iter_mut().enumerate() {
        c *= column_scale[k];
    }
    if !scaled.iter().all(|v| v.is_finite()) {
        return None;
    }
    let inverse = scaled.clone().lu().try_inverse()?;
    let condition = one_norm(&scaled) * one_norm(&inverse);
    let w_inv = DMatrix::from_fn(n, n, |k, i| {
        column_scale[k] * inverse[(k, i)] * row_scale[i]
    });
    let psi = &w_inv * psi;
    let modal = Modal {
        pairs: np,
        alpha,
        beta,
        rho,
        w,
        row_scale,
        w_inv,
        psi,
    };
    Some((
        modal,
        if condition.is_nan() {
            f64::INFINITY
        } else {
            condition
        },
    ))
}

/// Rows of panel data: the first `PANEL` rows of the matrix, column by
/// column, then the next, the last panel `TAIL` rows high if fewer remain
/// (zero rows pad it).
const PANEL: usize = 16;
const TAIL: usize = 8;
const SETS_PANEL: usize = 2;
const SETS_TAIL: usize = 4;

/// A matrix packed for [`Panels::apply`].
struct Panels {
    rows: usize,
    cols: usize,
    /// Storage; the panels start at `start`, 64-byte aligned.
    data: Vec<f64>,
    start: usize,
}

impl Panels {
    fn new(rows: usize, cols: usize, entry: impl Fn(usize, usize) -> f64) -> Panels {
        let padded = rows.div_ceil(TAIL) * TAIL;
        let mut data = vec![0.0; padded * cols + 8];
        let start = data.as_ptr().align_offset(64).min(7);
        let mut offset = start;
        let mut r0 = 0;
        while r0 < rows {
            let height = panel_height(rows - r0);
            for k in 0..cols {
                for r in 0..height.min(rows - r0) {
                    data[offset + k * height + r] = entry(r0 + r, k);
                }
            }
            offset += height * cols;
            r0 += height;
        }
        Panels {
            rows,
            cols,
            data,
            start,
        }
    }

    /// Rows of the result of `apply` (rows rounded up to `TAIL`).
    fn padded_rows(&self) -> usize {
        self.rows.div_ceil(TAIL) * TAIL
    }

    /// out = A v (`out` of `padded_rows`, the padding zero).
    fn apply(&self, v: &[f64], out: &mut [f64]) {
        debug_assert_eq!(v.len(), self.cols);
        let mut offset = self.start;
        let mut r0 = 0;
        while r0 < self.rows {
            let height = panel_height(self.rows - r0);
            let panel = &self.data[offset..offset + height * self.cols];
            match height {
                PANEL => panel_product::<PANEL, SETS_PANEL>(panel, v, &mut out[r0..r0 + PANEL]),
                _ => panel_product::<TAIL, SETS_TAIL>(panel, v, &mut out[r0..r0 + TAIL]),
            }
            offset += height * self.cols;
            r0 += height;
        }
    }
}

/// The height of the next panel with `remaining` rows left.
fn panel_height(remaining: usize) -> usize {
    if remaining > TAIL {
        PANEL
    } else {
        TAIL
    }
}

/// out = Σ_k v_k column_k of one panel of R rows (columns contiguous),
/// the columns dealt in turn to S sets of accumulators (S R / 8 independent
/// chains of FMAs), which are summed at the end.
#[inline(always)]
fn panel_product<const R: usize, const S: usize>(panel: &[f64], v: &[f64], out: &mut [f64]) {
    let mut acc = [[0.0f64; R]; S];
    let mut blocks = panel.chunks_exact(R * S);
    let mut values = v.chunks_exact(S);
    for (block, vs) in (&mut blocks).zip(&mut values) {
        for (s, set) in acc.iter_mut().enumerate() {
            let column: &[f64; R] = block[s * R..(s + 1) * R].try_into().expect("a column");
            let vk = vs[s];
            for r in 0..R {
                set[r] = column[r].mul_add(vk, set[r]);
            }
        }
    }
    for (column, &vk) in blocks.remainder().chunks_exact(R).zip(values.remainder()) {
        let column: &[f64; R] = column.try_into().expect("a column");
        for r in 0..R {
            acc[0][r] = column[r].mul_add(vk, acc[0][r]);
        }
    }
    for r in 0..R {
        out[r] = acc.iter().fold(0.0, |sum, set| sum + set[r]);
    }
}

/// A synthetic Cummins-type model for the tests and benchmarks (not a
/// ship): `modes` mass-normalised generalized coordinates q (two rigid
/// ones at 0.6 and 0.75 rad/s, flexible ones from 3 rad/s up as
/// 3 (k − 1)^1.2), 1–3 % damping, an added-mass coupling M = I + 0.05 S,
/// and `memory_order` radiation-memory states per coordinate (2 × 2 blocks
/// [[σ, ν], [−ν, σ]], σ < 0, fed by l_kᵀ q̇ and acting on l_k with
/// l_k = e_k + 0.3 e_{k+1}: passive, so the model is stable).
/// x = [q; q̇; z], n = modes (2 + memory_order); input c is a force on
/// coordinate c mod modes; outputs are random combinations of q (moments
/// at cuts) and, the last two, the accelerations of coordinates 2 and 3
/// (so D ≠ 0).
#[doc(hidden)]
pub mod example {
    use super::SplitMix64;
    use nalgebra::DMatrix;

    /// (F, G, H, D), deterministic.
    pub fn cummins_like(
        modes: usize,
        memory_order: usize,
        inputs: usize,
        outputs: usize,
    ) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
        assert!(modes >= 4 && memory_order % 2 == 0 && outputs >= 2);
        let mut random = SplitMix64(2024);
        let k = modes;
        let r = memory_order;
        let n = k * (2 + r);
        let omega: Vec<f64> = (0..k)
            .map(|i| match i {
                0 => 0.6,
                1 => 0.75,
                _ => 3.0 * ((i - 1) as f64).powf(1.2),
            })
            .collect();
        let coupling = DMatrix::from_fn(k, k, |_, _| random.uniform() - 0.5);
        let mass = DMatrix::identity(k, k) + (&coupling + coupling.transpose()) * 0.025;
        let mass_inv = mass.try_inverse().expect("M is positive definite");
        let mut f = DMatrix::zeros(n, n);
        let mut force = DMatrix::zeros(k, n); // M q̈ = force · x + S u
        for i in 0..k {
            f[(i, k + i)] = 1.0;
            let zeta = 0.01 + 0.02 * random.uniform();
            force[(i, i)] = -omega[i] * omega[i];
            force[(i, k + i)] = -2.0 * zeta * omega[i];
        }
        #[allow(clippy::needless_range_loop)] // i also picks the neighbour i + 1
        for i in 0..k {
            let speed = omega[i].min(5.0);
            let l = [(i, 1.0), ((i + 1) % k, if i + 1 < k { 0.3 } else { 0.0 })];
            let gain = 0.2 * omega[i].min(5.0);
            for b in 0..r / 2 {
                let z = 2 * k + i * r + 2 * b;
                let sigma = -(0.3 + 1.5 * random.uniform()) * speed;
                let nu = (0.3 + 2.0 * random.uniform()) * speed;
                f[(z, z)] = sigma;
                f[(z, z + 1)] = nu;
                f[(z + 1, z)] = -nu;
                f[(z + 1, z + 1)] = sigma;
                for &(c, weight) in &l {
                    f[(z, k + c)] += weight; // ż = A z + b lᵀ q̇, b = e₁
                    force[(c, z)] -= gain * weight; // −γ l bᵀ z
                }
            }
        }
        let accelerations = &mass_inv * &force;
        f.view_mut((k, 0), (k, n)).copy_from(&accelerations);
        let mut spread = DMatrix::zeros(k, inputs);
        for c in 0..inputs {
            spread[(c % k, c)] = 1.0;
            spread[((c + 1) % k, c)] += 0.2 * (random.uniform() - 0.5);
        }
        let mut g = DMatrix::zeros(n, inputs);
        g.view_mut((k, 0), (k, inputs))
            .copy_from(&(&mass_inv * spread));
        let mut h = DMatrix::zeros(outputs, n);
        let mut d = DMatrix::zeros(outputs, inputs);
        for o in 0..outputs - 2 {
            for i in 0..k {
                h[(o, i)] = (random.uniform() - 0.5) * omega[i].powi(2) / (1.0 + i as f64);
            }
        }
        for (o, coordinate) in [(outputs - 2, 2), (outputs - 1, 3)] {
            for c in 0..n {
                h[(o, c)] = f[(k + coordinate, c)];
            }
            for c in 0..inputs {
                d[(o, c)] = g[(k + coordinate, c)];
            }
        }
        (f, g, h, d)
    }
}
