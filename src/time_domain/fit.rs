//! Rational approximation of sampled frequency responses by relaxed vector
//! fitting: several functions with one set of stable poles, and their real
//! state-space realisation (docs/theory.md §10.3).
//!
//! # The approximation
//!
//! M functions f_m(s), m = 1 … M, are known at s_j = iω_j, j = 1 … J,
//! ω_j > 0: here the radiation memory kernels of one column l of the
//! matrix, f_m = K̂_kl(ω) = B_kl(ω) − B_kl(∞) + iω[A_kl(ω) − A_kl(∞)] =
//! ∫₀^∞ K_kl(t) e^{−iωt} dt. They are approximated with common poles by
//! strictly proper rational functions
//!
//! ```text
//!     f̃_m(s) = Σ_n r_mn / (s − p_n),        Re p_n < 0,
//! ```
//!
//! the poles real or in complex-conjugate pairs and the residues of a pair
//! conjugate, so that f̃_m(−iω) = conj f̃_m(iω) and the impulse response
//!
//! ```text
//!     K̃_m(t) = Σ_n r_mn e^{p_n t}        (t ≥ 0; 0 for t < 0)
//! ```
//!
//! is real and decays. There is no constant or proportional term
//! (K̂ → 0 as ω → ∞). The order N is the number of real states: a real
//! pole counts 1, a pair 2.
//!
//! # The real basis
//!
//! A real pole a has the basis function φ(s) = 1/(s − a); a pair a, ā
//! (Im a > 0) has the two
//!
//! ```text
//!     φ′(s) = 1/(s − a) + 1/(s − ā),      φ″(s) = i/(s − a) − i/(s − ā),
//! ```
//!
//! so that x′φ′ + x″φ″ = r/(s − a) + r̄/(s − ā) with r = x′ + i x″. Every
//! combination Σ_k x_k φ_k with real x_k is a function with a real impulse
//! response, and each complex equation at s_j splits into its real and
//! imaginary parts: 2J real rows. In the same basis
//! Σ_k x_k φ_k(s) = xᵀ (sI − Λ)⁻¹ b with Λ block diagonal:
//!
//! ```text
//!     real a:       Λ = [a],                    b = [1];
//!     pair α + iβ:  Λ = [[α, β], [−β, α]],      b = [2, 0]ᵀ,
//! ```
//!
//! since for the pair (sI − Λ)⁻¹ b = 2 [s − α, −β]ᵀ / ((s − α)² + β²) =
//! [φ′(s), φ″(s)]ᵀ.
//!
//! # Pole relocation (relaxed vector fitting)
//!
//! The starting poles are N/2 pairs −α ω̃_k ± i ω̃_k, α = 0.01, ω̃_k
//! log-spaced over [ω_1, ω_J] (for an odd N of [`fit_order`], one real pole
//! −√(ω_1 ω_J) besides). With the current poles a_n a scaling function
//! σ(s) = d̃ + Σ_n c̃_n φ_n(s) and the products σ f_m ≈ Σ_n c_mn φ_n are
//! found by linear least squares from
//!
//! ```text
//!     Σ_n c_mn φ_n(s_j) − f_m(s_j) [d̃ + Σ_n c̃_n φ_n(s_j)] ≈ 0     (every m, j),
//! ```
//!
//! each row weighted by v_mj = w_j / max_j |f_m(s_j)|, so that every
//! function of a column counts alike (w_j the optional sample weights,
//! default 1). Instead of fixing d̃ = 1, the relaxation of Gustavsen (2006)
//! adds the row
//!
//! ```text
//!     Re Σ_j σ(s_j) = J,     weighted by ‖v f‖ / J (the norm over every m, j).
//! ```
//!
//! Since σ f_m has the poles a_n of σ, f_m = (σ f_m)/σ has the zeros of σ
//! as its poles; the zeros of d̃ + c̃ᵀ(sI − Λ)⁻¹ b are the eigenvalues of
//! the real matrix
//!
//! ```text
//!     H = Λ − b c̃ᵀ / d̃,
//! ```
//!
//! so they are real or conjugate pairs again and the count N is kept. An
//! eigenvalue with Re p > 0 is reflected, p → −p̄, and a real part that is
//! zero or nearly so is moved to −10⁻⁸ max(|p|, ω_1): no pole on or to the
//! right of the imaginary axis survives. If |d̃| < 10⁻¹⁸ or |d̃| > 10¹⁸
//! (σ's zeros would be lost at infinity), σ is solved again with d̃ fixed
//! at that bound, its sign kept (d̃ = 1 if it came out 0), as Gustavsen's
//! `vectfit3` does.
//!
//! The unknowns c_m of different functions are separate, which the "fast
//! VF" QR step uses: for each m the 2J × (2N + 1) block
//! [V_m Φ | −V_m F_m Φ_σ] (Φ the basis at the samples, Φ_σ = [Φ, 1], V_m
//! and F_m diagonal with v_mj and f_m(s_j)) is factored Q_m R_m with
//!
//! ```text
//!     R_m = [ R11  R12 ]      min over c_m of ‖V_m Φ c_m − V_m F_m Φ_σ (c̃, d̃)‖ = ‖R22 (c̃, d̃)‖,
//!           [  0   R22 ]
//! ```
//!
//! and the (N + 1)-row R22 of every function, stacked with the relaxation
//! row, is solved for (c̃, d̃) alone. The cost is O(M J N²) per iteration.
//!
//! # Residues, iterations and order
//!
//! With the poles fixed, the coefficients of each f_m solve
//! Σ_n x_mn φ_n(s_j) ≈ f_m(s_j) in the least-squares sense, rows weighted by
//! w_j; all functions share the matrix and are solved together, and a
//! pair's coefficients give its residue r = x′ + i x″. The residues are
//! fitted for the starting poles and after every relocation; the pole set
//! with the smallest worst error is kept (on exact rational data that is
//! the last; on non-rational data at a generous order the relocation can
//! wander), and the iterations stop early once the poles move less than
//! 10⁻¹⁰ of their modulus.
//!
//! The error of function m is e_m = max_j |f̃_m(s_j) − f_m(s_j)| / max_j
//! |f_m(s_j)|, the numerator over the samples of positive weight.
//! [`fit_column`] tries N = 2, 4, 6, … up to [`FitOptions::max_order`]
//! (and below the number of samples of positive weight) and returns the lowest order at which every e_m ≤ [`FitOptions::tolerance`];
//! if none does, the order with the smallest worst error, marked not
//! converged. A function with max_j |f_m| below [`FitOptions::negligible`]
//! times the column's largest is left out of the pole identification and
//! gets zero residues.
//!
//! Every least-squares solve scales the columns of its matrix to unit norm
//! and uses a thin SVD, dropping singular values below max(rows, cols) ε
//! s_max (the minimum-norm solution when two poles nearly coincide).
//!
//! # The realisation
//!
//! With the blocks Λ, b above, A = Λ, and the row of C of function m made
//! of r for a real pole and [Re r, Im r] for a pair, C(sI − A)⁻¹ b = f̃(s)
//! exactly, and C e^{At} b = K̃(t): for a pair
//! e^{Λt} b = 2 e^{αt} [cos βt, −sin βt]ᵀ, and
//! [Re r, Im r] · that = 2 Re(r e^{pt}). One input drives the states of the
//! whole column; each function is one output.
//!
//! # Numerical choices and limits
//!
//! - The eigenvalues of H are computed by faer's real Schur iteration
//!   (`evd_real`), sequential as in [`crate::linalg`] so that the result
//!   does not depend on the thread count. It reports non-convergence as a
//!   value, whereas nalgebra's `complex_eigenvalues` iterates without
//!   bound and unwraps (a hang or a panic on a degenerate H). Neither
//!   balances, so H is balanced first (diagonal similarity by powers of 2,
//!   Parlett & Reinsch 1969), which changes no eigenvalue. A degenerate
//!   relocation (H not finite, or no convergence) ends the iterations of
//!   that order, keeping the best pole set found so far.
//! - The fit is to the samples only: outside [ω_1, ω_J] the model follows
//!   its poles, and a relocated pole may lie far above ω_J (a fast, stiff
//!   state) or a real pole close to zero (a slow tail).
//! - Data that do not decay over the band (a constant, or a term growing
//!   like iω: the marks of a wrong B(∞) or A(∞)) are imitated by poles far
//!   above ω_J with large residues, r/(s − p) ≈ −r/p on the band: such a
//!   fit may meet the tolerance, but its realisation is stiff. The largest
//!   |p| against ω_J tells.
//! - Data that are not the transform of a causal, decaying K(t) (a pole to
//!   the right of the imaginary axis, or a non-causal component) cannot be
//!   represented with stable poles: the poles are still stable, but the
//!   error does not reach the tolerance; the errors and `converged` report
//!   it.
//!
//! # API
//!
//! [`fit_column`] (order selection) and [`fit_order`] (one order) take the
//! frequencies ω_j, rad/s, and one vector of samples f_m(iω_j) per function,
//! and return a [`ColumnFit`]: the [`RationalFit`] (poles, residues; its
//! [`RationalFit::evaluate`], [`RationalFit::impulse_response`] and
//! [`RationalFit::realisation`]) with the errors per function. Data they
//! cannot take (NaN, frequencies not positive and increasing, too few
//! samples for the order) give a [`FitError`].
//!
//! # References
//!
//! - Gustavsen, B. & Semlyen, A. (1999). Rational approximation of
//!   frequency domain responses by vector fitting. IEEE Trans. Power
//!   Delivery 14(3), 1052–1061.
//! - Gustavsen, B. (2006). Improving the pole relocating properties of
//!   vector fitting. IEEE Trans. Power Delivery 21(3), 1587–1592.
//! - Deschrijver, D., Mrozowski, M., Dhaene, T. & De Zutter, D. (2008).
//!   Macromodeling of multiport systems using a fast implementation of the
//!   vector fitting method. IEEE Microwave Wireless Compon. Lett. 18(6),
//!   383–385 (the QR step).
//! - Parlett, B. N. & Reinsch, C. (1969). Balancing a matrix for
//!   calculation of eigenvalues and eigenvectors. Numer. Math. 13, 293–304.

use faer::diag::Diag;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::qr::no_pivoting::factor::{
    qr_in_place, qr_in_place_scratch, recommended_block_size,
};
use faer::linalg::svd::{svd, svd_scratch, ComputeSvdVectors};
use faer::{Mat, Par};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// Real part of a starting pair relative to its frequency: −α ω̃ ± i ω̃.
const START_DAMPING: f64 = 0.01;
/// The least |Re p| of a pole, relative to max(|p|, ω_1).
const MIN_DAMPING: f64 = 1e-8;
/// Bounds on σ's constant d̃ before it is fixed (Gustavsen's `vectfit3`).
const SIGMA_CONSTANT_MIN: f64 = 1e-18;
/// See `SIGMA_CONSTANT_MIN`.
const SIGMA_CONSTANT_MAX: f64 = 1e18;
/// Relative pole movement below which the relocation has settled.
const SETTLED: f64 = 1e-10;

/// Options of [`fit_column`] and [`fit_order`].
#[derive(Debug, Clone, PartialEq)]
pub struct FitOptions {
    /// The largest relative error max_j |f̃ − f| / max_j |f| accepted for
    /// every function (default 5e-3).
    pub tolerance: f64,
    /// The highest order (real state count) [`fit_column`] tries (default 24).
    pub max_order: usize,
    /// Pole relocations per order, fewer when the poles stop moving (default 12).
    pub iterations: usize,
    /// A function whose max_j |f| is below this fraction of the column's
    /// largest is negligible: zero residues (default 1e-9).
    pub negligible: f64,
    /// Weights w_j ≥ 0 of the samples, one per frequency; `None`: all 1. A
    /// sample of zero weight is ignored (also in the errors).
    pub weights: Option<Vec<f64>>,
}

impl Default for FitOptions {
    fn default() -> FitOptions {
        FitOptions {
            tolerance: 5e-3,
            max_order: 24,
            iterations: 12,
            negligible: 1e-9,
            weights: None,
        }
    }
}

/// Inputs the fit refuses, and the (rare) failure of an iterative kernel.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FitError {
    /// No function to fit.
    #[error("no function to fit")]
    NoFunctions,
    /// A function's sample count differs from the frequency count.
    #[error("function {function} has {found} samples for {expected} frequencies")]
    LengthMismatch {
        /// Index of the function.
        function: usize,
        /// Number of frequencies.
        expected: usize,
        /// Number of its samples.
        found: usize,
    },
    /// A frequency not finite, not positive, or not above the one before.
    #[error(
        "frequency {index} is {value} rad/s: frequencies must be finite, positive and increasing"
    )]
    BadFrequency {
        /// Index of the frequency.
        index: usize,
        /// Its value, rad/s.
        value: f64,
    },
    /// A sample that is NaN or infinite.
    #[error("sample {sample} of function {function} is not finite")]
    NonFinite {
        /// Index of the function.
        function: usize,
        /// Index of the sample.
        sample: usize,
    },
    /// Weights of the wrong length, negative or not finite.
    #[error("the weights must be one finite non-negative number per frequency")]
    BadWeights,
    /// Options out of range.
    #[error("invalid fit options: {0}")]
    BadOptions(&'static str),
    /// An order needs more samples (with positive weight) than given.
    #[error("order {order} needs more than {samples} samples with positive weight")]
    TooFewSamples {
        /// Samples with positive weight.
        samples: usize,
        /// The lowest order asked for.
        order: usize,
    },
    /// The SVD of a least-squares solve did not converge.
    #[error("the SVD of a least-squares solve did not converge")]
    NoConvergence,
}

/// Strictly proper rational functions with common poles:
/// f̃_m(s) = Σ_n r_mn/(s − p_n), a complex pole standing for itself and its
/// conjugate (with the conjugate residue).
#[derive(Debug, Clone, PartialEq)]
pub struct RationalFit {
    /// The poles, all with Re < 0: a complex pair listed once, with Im > 0;
    /// a real pole with Im == 0. In increasing modulus.
    pub poles: Vec<Complex64>,
    /// Residues, `[function][pole]`; the residue at a real pole is real,
    /// at a pair's listed pole p the residue r (r̄ at p̄).
    pub residues: Vec<Vec<Complex64>>,
}

/// The fit of one column: the functions' fit and how well it meets the data.
#[derive(Debug, Clone, PartialEq)]
pub struct ColumnFit {
    /// Poles and residues.
    pub fit: RationalFit,
    /// Per function, max_j |f̃ − f| / max_j |f| (the numerator over the
    /// samples of positive weight); for a negligible function
    /// (fitted by zero) max_j |f| over the column's largest max_j |f|.
    pub errors: Vec<f64>,
    /// Per function, whether it was negligible (zero residues).
    pub negligible: Vec<bool>,
    /// Whether every error is within the tolerance.
    pub converged: bool,
    /// The order: number of real states (a pair counts 2).
    pub order: usize,
}

/// The state-space model ẋ = a x + b u, y = c x of a [`RationalFit`]: one
/// input (the column's input), one output per function, a in real
/// block-diagonal form.
#[derive(Debug, Clone, PartialEq)]
pub struct Realisation {
    /// N × N: \[p\] per real pole, \[\[α, β\], \[−β, α\]\] per pair p = α + iβ.
    pub a: DMatrix<f64>,
    /// N: 1 per real pole, \[2, 0\] per pair.
    pub b: DVector<f64>,
    /// functions × N: r per real pole, \[Re r, Im r\] per pair.
    pub c: DMatrix<f64>,
}

impl RationalFit {
    /// The number of real states: 1 per real pole, 2 per pair.
    pub fn order(&self) -> usize {
        self.poles.iter().map(|&p| Pole::from(p).states()).sum()
    }

    /// f̃(s) of function `function` (panics if there is no such function).
    pub fn evaluate(&self, function: usize, s: Complex64) -> Complex64 {
        self.poles
            .iter()
            .zip(&self.residues[function])
            .map(|(&p, &r)| match Pole::from(p) {
                Pole::Real(a) => r.re / (s - a),
                Pole::Pair(a) => r / (s - a) + r.conj() / (s - a.conj()),
            })
            .sum()
    }

    /// The impulse response K̃(t) = Σ_n r_n e^{p_n t} of function `function`
    /// (a pair contributing 2 Re(r e^{pt})): for t ≥ 0 the value from the
    /// right, 0 for t < 0.
    pub fn impulse_response(&self, function: usize, t: f64) -> f64 {
        if t < 0.0 {
            return 0.0;
        }
        self.poles
            .iter()
            .zip(&self.residues[function])
            .map(|(&p, &r)| match Pole::from(p) {
                Pole::Real(a) => r.re * (a * t).exp(),
                Pole::Pair(a) => 2.0 * (r * (a * t).exp()).re,
            })
            .sum()
    }

    /// The real block-diagonal state-space model (module documentation):
    /// c (sI − a)⁻¹ b = f̃(s) and c e^{at} b = K̃(t) exactly.
    pub fn realisation(&self) -> Realisation {
        let poles: Vec<Pole> = self.poles.iter().map(|&p| Pole::from(p)).collect();
        let (a, b) = state_blocks(&poles);
        let mut c = DMatrix::zeros(self.residues.len(), a.nrows());
        for (m, residues) in self.residues.iter().enumerate() {
            let mut state = 0;
            for (pole, r) in poles.iter().zip(residues) {
                c[(m, state)] = r.re;
                if let Pole::Pair(_) = pole {
                    c[(m, state + 1)] = r.im;
                }
                state += pole.states();
            }
        }
        Realisation { a, b, c }
    }
}

/// Fits every function of `values` (`values[m][j]` = f_m(iω_j)) with common
/// stable poles at the lowest even order 2, 4, … ≤ `options.max_order`
/// that meets `options.tolerance` for every function; if none does, the
/// order with the smallest worst error, with `converged == false`.
pub fn fit_column(
    omega: &[f64],
    values: &[Vec<Complex64>],
    options: &FitOptions,
) -> Result<ColumnFit, FitError> {
    if options.max_order < 2 {
        return Err(FitError::BadOptions("max_order must be at least 2"));
    }
    let problem = Problem::new(omega, values, options)?;
    if problem.active.is_empty() {
        return Ok(problem.column(None, options.tolerance));
    }
    let highest = options.max_order.min(problem.samples.saturating_sub(1));
    if highest < 2 {
        return Err(FitError::TooFewSamples {
            samples: problem.samples,
            order: 2,
        });
    }
    let mut best: Option<Candidate> = None;
    for order in (2..=highest).step_by(2) {
        let candidate = problem.fit(order, options.iterations)?;
        if candidate.worst <= options.tolerance {
            return Ok(problem.column(Some(candidate), options.tolerance));
        }
        if best.as_ref().is_none_or(|b| candidate.worst < b.worst) {
            best = Some(candidate);
        }
    }
    Ok(problem.column(best, options.tolerance))
}

/// Fits every function of `values` with common stable poles at exactly
/// `order` real states (any order ≥ 1; an odd order starts with one real
/// pole). `options.max_order` is not used; `converged` says whether the
/// tolerance is met.
pub fn fit_order(
    omega: &[f64],
    values: &[Vec<Complex64>],
    order: usize,
    options: &FitOptions,
) -> Result<ColumnFit, FitError> {
    if order == 0 {
        return Err(FitError::BadOptions("the order must be at least 1"));
    }
    let problem = Problem::new(omega, values, options)?;
    if problem.active.is_empty() {
        return Ok(problem.column(None, options.tolerance));
    }
    if order >= problem.samples {
        return Err(FitError::TooFewSamples {
            samples: problem.samples,
            order,
        });
    }
    let candidate = problem.fit(order, options.iterations)?;
    Ok(problem.column(Some(candidate), options.tolerance))
}

/// A pole of the real form: a real pole, or a pair by one of its members
/// (the fit's own pole sets list the member with Im > 0).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Pole {
    Real(f64),
    Pair(Complex64),
}

/// A listed pole p stands for p and p̄ whatever the sign of Im p: the
/// formulas of a pair (basis, blocks, impulse response) hold for either.
impl From<Complex64> for Pole {
    fn from(p: Complex64) -> Pole {
        if p.im == 0.0 {
            Pole::Real(p.re)
        } else {
            Pole::Pair(p)
        }
    }
}

impl Pole {
    fn states(self) -> usize {
        match self {
            Pole::Real(_) => 1,
            Pole::Pair(_) => 2,
        }
    }

    fn value(self) -> Complex64 {
        match self {
            Pole::Real(a) => Complex64::new(a, 0.0),
            Pole::Pair(a) => a,
        }
    }
}

/// The validated data of one column.
struct Problem<'a> {
    s: Vec<Complex64>,
    weights: Vec<f64>,
    values: &'a [Vec<Complex64>],
    /// max_j |f_m(s_j)| per function.
    maxima: Vec<f64>,
    /// The functions that are not negligible.
    active: Vec<usize>,
    omega_min: f64,
    omega_max: f64,
    /// Samples with positive weight.
    samples: usize,
}

/// Poles and coefficients at one order, with the active functions' errors.
struct Candidate {
    poles: Vec<Pole>,
    /// `coefficients[a][k]`: active function a, basis function k.
    coefficients: Vec<Vec<f64>>,
    errors: Vec<f64>,
    worst: f64,
}

impl<'a> Problem<'a> {
    fn new(
        omega: &[f64],
        values: &'a [Vec<Complex64>],
        options: &FitOptions,
    ) -> Result<Problem<'a>, FitError> {
        validate_options(options)?;
        if values.is_empty() {
            return Err(FitError::NoFunctions);
        }
        validate_frequencies(omega)?;
        let count = omega.len();
        if count == 0 {
            return Err(FitError::TooFewSamples {
                samples: 0,
                order: 1,
            });
        }
        for (function, f) in values.iter().enumerate() {
            if f.len() != count {
                return Err(FitError::LengthMismatch {
                    function,
                    expected: count,
                    found: f.len(),
                });
            }
            if let Some(sample) = f
                .iter()
                .position(|v| !(v.re.is_finite() && v.im.is_finite()))
            {
                return Err(FitError::NonFinite { function, sample });
            }
        }
        let weights = match &options.weights {
            None => vec![1.0; count],
            Some(w) if w.len() == count && w.iter().all(|x| x.is_finite() && *x >= 0.0) => {
                w.clone()
            }
            Some(_) => return Err(FitError::BadWeights),
        };
        let maxima: Vec<f64> = values
            .iter()
            .map(|f| f.iter().map(|v| v.norm()).fold(0.0, f64::max))
            .collect();
        let largest = maxima.iter().copied().fold(0.0, f64::max);
        let active = (0..values.len())
            .filter(|&m| maxima[m] > 0.0 && maxima[m] >= options.negligible * largest)
            .collect();
        Ok(Problem {
            s: omega.iter().map(|&w| Complex64::new(0.0, w)).collect(),
            samples: weights.iter().filter(|&&w| w > 0.0).count(),
            weights,
            values,
            maxima,
            active,
            omega_min: omega[0],
            omega_max: omega[count - 1],
        })
    }

    /// Relocates the poles from the starting set `iterations` times (or
    /// until they settle) and keeps the set with the smallest worst error.
    fn fit(&self, order: usize, iterations: usize) -> Result<Candidate, FitError> {
        let mut poles = starting_poles(order, self.omega_min, self.omega_max);
        let mut best: Option<Candidate> = None;
        let mut settled = false;
        for iteration in 0..=iterations {
            let phi = basis(&poles, &self.s);
            let candidate = self.residues(poles.clone(), &phi)?;
            if best.as_ref().is_none_or(|b| candidate.worst < b.worst) {
                best = Some(candidate);
            }
            if settled || iteration == iterations {
                break;
            }
            let Some(relocated) = self.relocate(&poles, &phi)? else {
                break; // σ degenerate: keep the best so far
            };
            settled = movement(&poles, &relocated) < SETTLED;
            poles = relocated;
        }
        Ok(best.expect("at least one iteration"))
    }

    /// The coefficients of every active function with the poles fixed.
    fn residues(&self, poles: Vec<Pole>, phi: &DMatrix<Complex64>) -> Result<Candidate, FitError> {
        let (count, n) = phi.shape();
        let matrix = Mat::from_fn(2 * count, n, |i, k| {
            part(phi[(i % count, k)] * self.weights[i % count], i < count)
        });
        let rhs = Mat::from_fn(2 * count, self.active.len(), |i, a| {
            part(
                self.values[self.active[a]][i % count] * self.weights[i % count],
                i < count,
            )
        });
        let x = least_squares(matrix, &rhs)?;
        let coefficients: Vec<Vec<f64>> = (0..self.active.len())
            .map(|a| (0..n).map(|k| x[(k, a)]).collect())
            .collect();
        let errors: Vec<f64> = self
            .active
            .iter()
            .zip(&coefficients)
            .map(|(&m, x)| relative_error(phi, x, &self.values[m], &self.weights, self.maxima[m]))
            .collect();
        let worst = errors.iter().copied().fold(0.0, f64::max);
        Ok(Candidate {
            poles,
            coefficients,
            errors,
            worst,
        })
    }

    /// One relaxed vector-fitting step: the zeros of σ, stabilised; `None`
    /// if σ is degenerate (H not finite, or its eigenvalues not found).
    fn relocate(
        &self,
        poles: &[Pole],
        phi: &DMatrix<Complex64>,
    ) -> Result<Option<Vec<Pole>>, FitError> {
        let (c, d) = match self.sigma(phi, None)? {
            (c, d) if (SIGMA_CONSTANT_MIN..=SIGMA_CONSTANT_MAX).contains(&d.abs()) => (c, d),
            (_, d) => {
                let fixed = if d == 0.0 || !d.is_finite() {
                    1.0
                } else {
                    d.signum() * d.abs().clamp(SIGMA_CONSTANT_MIN, SIGMA_CONSTANT_MAX)
                };
                self.sigma(phi, Some(fixed))?
            }
        };
        let (lambda, b) = state_blocks(poles);
        let n = lambda.nrows();
        let mut h = Mat::from_fn(n, n, |i, k| lambda[(i, k)] - b[i] * c[k] / d);
        if !(0..n).all(|k| h.col(k).iter().all(|x| x.is_finite())) {
            return Ok(None);
        }
        balance(&mut h);
        let Some((re, im)) = eigenvalues(&h) else {
            return Ok(None);
        };
        let relocated = stable_poles(&re, &im, self.omega_min);
        Ok(relocated
            .iter()
            .all(|p| p.value().is_finite())
            .then_some(relocated))
    }

    /// σ's coefficients (c̃, d̃): relaxed (`fixed == None`) or with d̃ fixed.
    fn sigma(
        &self,
        phi: &DMatrix<Complex64>,
        fixed: Option<f64>,
    ) -> Result<(Vec<f64>, f64), FitError> {
        let (count, n) = phi.shape();
        let unknowns = if fixed.is_some() { n } else { n + 1 };
        let relaxation = usize::from(fixed.is_none());
        let rows = self.active.len() * unknowns + relaxation;
        let mut stacked = Mat::<f64>::zeros(rows, unknowns);
        let mut rhs = Mat::<f64>::zeros(rows, 1);
        let mut norm = 0.0;
        for (a, &m) in self.active.iter().enumerate() {
            let scale = 1.0 / self.maxima[m];
            let f = &self.values[m];
            norm += (0..count)
                .map(|j| (f[j] * self.weights[j] * scale).norm_sqr())
                .sum::<f64>();
            let r = reduced_rows(phi, &self.weights, f, scale, fixed);
            for i in 0..unknowns {
                for k in 0..unknowns {
                    stacked[(a * unknowns + i, k)] = r[(i, k)];
                }
                if fixed.is_some() {
                    rhs[(a * unknowns + i, 0)] = r[(i, unknowns)];
                }
            }
        }
        if fixed.is_none() {
            // Re Σ_j σ(s_j) = J, weighted by ‖v f‖ / J.
            let scale = norm.sqrt() / count as f64;
            for k in 0..n {
                stacked[(rows - 1, k)] = scale * (0..count).map(|j| phi[(j, k)].re).sum::<f64>();
            }
            stacked[(rows - 1, n)] = scale * count as f64;
            rhs[(rows - 1, 0)] = scale * count as f64;
        }
        let x = least_squares(stacked, &rhs)?;
        let c = (0..n).map(|k| x[(k, 0)]).collect();
        Ok((c, fixed.unwrap_or(x[(n, 0)])))
    }

    /// The column's result from the candidate of the active functions
    /// (`None`: every function negligible, order 0).
    fn column(&self, candidate: Option<Candidate>, tolerance: f64) -> ColumnFit {
        let functions = self.values.len();
        let largest = self.maxima.iter().copied().fold(0.0, f64::max);
        let mut errors: Vec<f64> = self
            .maxima
            .iter()
            .map(|&m| if largest > 0.0 { m / largest } else { 0.0 })
            .collect();
        let mut negligible = vec![true; functions];
        let candidate = candidate.unwrap_or(Candidate {
            poles: Vec::new(),
            coefficients: vec![Vec::new(); self.active.len()],
            errors: vec![0.0; self.active.len()],
            worst: 0.0,
        });
        for (a, &m) in self.active.iter().enumerate() {
            errors[m] = candidate.errors[a];
            negligible[m] = false;
        }
        let converged = errors
            .iter()
            .zip(&negligible)
            .all(|(&e, &zero)| zero || e <= tolerance);
        ColumnFit {
            order: candidate.poles.iter().map(|p| p.states()).sum(),
            fit: rational_fit(&candidate, &self.active, functions),
            errors,
            negligible,
            converged,
        }
    }
}

/// The poles in increasing modulus and the residues of every function
/// (zero for those not in `active`) from a candidate's basis coefficients.
fn rational_fit(candidate: &Candidate, active: &[usize], functions: usize) -> RationalFit {
    let poles = &candidate.poles;
    // (pole, its first basis column), sorted.
    let mut slots: Vec<(Pole, usize)> = poles
        .iter()
        .scan(0, |column, &pole| {
            let first = *column;
            *column += pole.states();
            Some((pole, first))
        })
        .collect();
    slots.sort_by(|a, b| compare_poles(a.0.value(), b.0.value()));
    let mut residues = vec![vec![Complex64::new(0.0, 0.0); poles.len()]; functions];
    for (&m, x) in active.iter().zip(&candidate.coefficients) {
        for (slot, &(pole, k)) in slots.iter().enumerate() {
            residues[m][slot] = match pole {
                Pole::Real(_) => Complex64::new(x[k], 0.0),
                Pole::Pair(_) => Complex64::new(x[k], x[k + 1]),
            };
        }
    }
    RationalFit {
        poles: slots.iter().map(|(pole, _)| pole.value()).collect(),
        residues,
    }
}

fn validate_options(options: &FitOptions) -> Result<(), FitError> {
    if !(options.tolerance.is_finite() && options.tolerance > 0.0) {
        return Err(FitError::BadOptions(
            "the tolerance must be finite and positive",
        ));
    }
    if !(options.negligible.is_finite() && options.negligible >= 0.0) {
        return Err(FitError::BadOptions(
            "negligible must be finite and non-negative",
        ));
    }
    Ok(())
}

fn validate_frequencies(omega: &[f64]) -> Result<(), FitError> {
    let mut previous = 0.0;
    for (index, &value) in omega.iter().enumerate() {
        if !(value.is_finite() && value > previous) {
            return Err(FitError::BadFrequency { index, value });
        }
        previous = value;
    }
    Ok(())
}

/// N/2 pairs −α ω̃ ± i ω̃ with ω̃ log-spaced over [ω_min, ω_max]; for an odd
/// N one real pole −√(ω_min ω_max) besides.
fn starting_poles(order: usize, omega_min: f64, omega_max: f64) -> Vec<Pole> {
    let pairs = order / 2;
    let ratio = omega_max / omega_min;
    let mut poles: Vec<Pole> = (0..pairs)
        .map(|k| {
            let fraction = if pairs == 1 {
                0.5
            } else {
                k as f64 / (pairs - 1) as f64
            };
            let w = omega_min * ratio.powf(fraction);
            Pole::Pair(Complex64::new(-START_DAMPING * w, w))
        })
        .collect();
    if order % 2 == 1 {
        poles.push(Pole::Real(-(omega_min * omega_max).sqrt()));
    }
    poles
}

/// The real basis φ_k(s_j) (module documentation), samples × states.
fn basis(poles: &[Pole], s: &[Complex64]) -> DMatrix<Complex64> {
    let states = poles.iter().map(|p| p.states()).sum();
    let mut phi = DMatrix::zeros(s.len(), states);
    let mut k = 0;
    for pole in poles {
        for (j, &sj) in s.iter().enumerate() {
            match *pole {
                Pole::Real(a) => phi[(j, k)] = 1.0 / (sj - a),
                Pole::Pair(a) => {
                    // With q = (s − a)(s − ā)/2: φ′ = (s − α)/q, φ″ = −β/q,
                    // free of the cancellation of 1/(s − a) − 1/(s − ā)
                    // when β is small.
                    let q = 0.5 * (sj - a) * (sj - a.conj());
                    phi[(j, k)] = (sj - a.re) / q;
                    phi[(j, k + 1)] = -a.im / q;
                }
            }
        }
        k += pole.states();
    }
    phi
}

/// Λ and b of the real form: \[a\], 1 per real pole; \[\[α, β\], \[−β, α\]\], \[2, 0\] per pair.
fn state_blocks(poles: &[Pole]) -> (DMatrix<f64>, DVector<f64>) {
    let states = poles.iter().map(|p| p.states()).sum();
    let mut lambda = DMatrix::zeros(states, states);
    let mut b = DVector::zeros(states);
    let mut k = 0;
    for pole in poles {
        match *pole {
            Pole::Real(a) => {
                lambda[(k, k)] = a;
                b[k] = 1.0;
            }
            Pole::Pair(a) => {
                lambda[(k, k)] = a.re;
                lambda[(k, k + 1)] = a.im;
                lambda[(k + 1, k)] = -a.im;
                lambda[(k + 1, k + 1)] = a.re;
                b[k] = 2.0;
            }
        }
        k += pole.states();
    }
    (lambda, b)
}

/// The real part (row i < J) or imaginary part (row J + i) of a complex entry.
fn part(z: Complex64, real: bool) -> f64 {
    if real {
        z.re
    } else {
        z.im
    }
}

/// max_j |Σ_k x_k φ_k(s_j) − f(s_j)| / `maximum`, over the samples of
/// positive weight.
fn relative_error(
    phi: &DMatrix<Complex64>,
    x: &[f64],
    f: &[Complex64],
    weights: &[f64],
    maximum: f64,
) -> f64 {
    (0..phi.nrows())
        .filter(|&j| weights[j] > 0.0)
        .map(|j| {
            let fit: Complex64 = x.iter().enumerate().map(|(k, &xk)| phi[(j, k)] * xk).sum();
            (fit - f[j]).norm()
        })
        .fold(0.0, f64::max)
        / maximum
}

/// The fast-VF step for one function: the rows of R for σ's unknowns of the
/// QR factors of [V Φ | −V F Φ_σ] (relaxed; Φ_σ = [Φ, 1]) or of
/// [V Φ | −V F Φ | d̃ V f] (d̃ fixed, the last column the right-hand side).
fn reduced_rows(
    phi: &DMatrix<Complex64>,
    weights: &[f64],
    f: &[Complex64],
    scale: f64,
    fixed: Option<f64>,
) -> Mat<f64> {
    let (count, n) = phi.shape();
    let unknowns = if fixed.is_some() { n } else { n + 1 };
    let columns = 2 * n + 1;
    let mut block = Mat::<f64>::zeros(2 * count, columns);
    for j in 0..count {
        let v = weights[j] * scale;
        let g = f[j] * v;
        let mut set = |k: usize, z: Complex64| {
            block[(j, k)] = z.re;
            block[(count + j, k)] = z.im;
        };
        for k in 0..n {
            let p = phi[(j, k)];
            set(k, p * v);
            set(n + k, -g * p);
        }
        set(2 * n, fixed.map_or(-g, |d| g * d));
    }
    upper_triangle(&mut block);
    Mat::from_fn(unknowns, columns - n, |i, k| {
        if k >= i {
            block[(n + i, n + k)]
        } else {
            0.0
        }
    })
}

/// Householder QR in place (sequential): R in the upper triangle.
fn upper_triangle(a: &mut Mat<f64>) {
    let (rows, cols) = a.shape();
    let block_size = recommended_block_size::<f64>(rows, cols);
    let mut householder = Mat::<f64>::zeros(block_size, rows.min(cols));
    let mut buffer = MemBuffer::new(qr_in_place_scratch::<f64>(
        rows,
        cols,
        block_size,
        Par::Seq,
        Default::default(),
    ));
    qr_in_place(
        a.as_mut(),
        householder.as_mut(),
        Par::Seq,
        MemStack::new(&mut buffer),
        Default::default(),
    );
}

/// The minimum-norm least-squares solution of `matrix` x ≈ `rhs`: columns
/// scaled to unit norm, thin SVD, singular values below max(rows, cols) ε
/// s_max dropped.
fn least_squares(mut matrix: Mat<f64>, rhs: &Mat<f64>) -> Result<Mat<f64>, FitError> {
    let (rows, cols) = matrix.shape();
    let scales: Vec<f64> = (0..cols)
        .map(|k| {
            let norm = matrix.col(k).norm_l2();
            if norm > 0.0 {
                1.0 / norm
            } else {
                1.0
            }
        })
        .collect();
    for (k, &scale) in scales.iter().enumerate() {
        for i in 0..rows {
            matrix[(i, k)] *= scale;
        }
    }
    let size = rows.min(cols);
    let mut sigma = Diag::<f64>::zeros(size);
    let mut u = Mat::<f64>::zeros(rows, size);
    let mut v = Mat::<f64>::zeros(cols, size);
    let mut buffer = MemBuffer::new(svd_scratch::<f64>(
        rows,
        cols,
        ComputeSvdVectors::Thin,
        ComputeSvdVectors::Thin,
        Par::Seq,
        Default::default(),
    ));
    svd(
        matrix.as_ref(),
        sigma.as_mut(),
        Some(u.as_mut()),
        Some(v.as_mut()),
        Par::Seq,
        MemStack::new(&mut buffer),
        Default::default(),
    )
    .map_err(|_| FitError::NoConvergence)?;
    let sigma = sigma.column_vector();
    let largest = (0..size).map(|i| sigma[i]).fold(0.0, f64::max);
    let cutoff = largest * f64::EPSILON * rows.max(cols) as f64;
    let mut x = Mat::<f64>::zeros(cols, rhs.ncols());
    for i in (0..size).filter(|&i| sigma[i] > cutoff) {
        for c in 0..rhs.ncols() {
            let projection: f64 =
                (0..rows).map(|j| u[(j, i)] * rhs[(j, c)]).sum::<f64>() / sigma[i];
            for k in 0..cols {
                x[(k, c)] += v[(k, i)] * projection;
            }
        }
    }
    for (k, &scale) in scales.iter().enumerate() {
        for c in 0..rhs.ncols() {
            x[(k, c)] *= scale;
        }
    }
    Ok(x)
}

/// Balances `h` in place by a diagonal similarity D⁻¹ h D with powers of 2
/// (Parlett & Reinsch 1969): eigenvalues unchanged, rows and columns of
/// comparable norm.
fn balance(h: &mut Mat<f64>) {
    const RADIX: f64 = 2.0;
    let n = h.nrows();
    for _sweep in 0..100 {
        let mut done = true;
        for i in 0..n {
            let (mut c, mut r) = (0.0, 0.0);
            for j in (0..n).filter(|&j| j != i) {
                c += h[(j, i)].abs();
                r += h[(i, j)].abs();
            }
            if c == 0.0 || r == 0.0 || !(c + r).is_finite() {
                continue;
            }
            let total = c + r;
            let mut f = 1.0;
            while c < r / RADIX {
                f *= RADIX;
                c *= RADIX * RADIX;
            }
            while c > r * RADIX {
                f /= RADIX;
                c /= RADIX * RADIX;
            }
            if (c + r) / f < 0.95 * total {
                done = false;
                for j in 0..n {
                    h[(i, j)] /= f;
                    h[(j, i)] *= f;
                }
            }
        }
        if done {
            break;
        }
    }
}

/// The eigenvalues (real parts, imaginary parts) of a real matrix
/// ([`crate::linalg::real_eigenvalues`]).
fn eigenvalues(h: &Mat<f64>) -> Option<(Vec<f64>, Vec<f64>)> {
    crate::linalg::real_eigenvalues(h.as_ref())
}

/// The poles from the eigenvalues of a real matrix: a pair by its member
/// with Im > 0, the real part reflected into the left half-plane and at
/// least `MIN_DAMPING` max(|p|, ω_min) from the imaginary axis.
fn stable_poles(re: &[f64], im: &[f64], omega_min: f64) -> Vec<Pole> {
    let stable = |re: f64, modulus: f64| -re.abs().max(MIN_DAMPING * modulus.max(omega_min));
    re.iter()
        .zip(im)
        .filter(|(_, &im)| im >= 0.0)
        .map(|(&re, &im)| {
            if im == 0.0 {
                Pole::Real(stable(re, re.abs()))
            } else {
                Pole::Pair(Complex64::new(stable(re, re.hypot(im)), im))
            }
        })
        .collect()
}

/// The largest movement |p_new − p_old| / |p_old| of the poles, matched in
/// order of `compare_poles`; infinite if the real/complex split changed.
fn movement(old: &[Pole], new: &[Pole]) -> f64 {
    let sorted = |poles: &[Pole]| {
        let mut values: Vec<(usize, Complex64)> =
            poles.iter().map(|p| (p.states(), p.value())).collect();
        values.sort_by(|a, b| a.0.cmp(&b.0).then(compare_poles(a.1, b.1)));
        values
    };
    let (old, new) = (sorted(old), sorted(new));
    if old.len() != new.len() || old.iter().zip(&new).any(|(a, b)| a.0 != b.0) {
        return f64::INFINITY;
    }
    old.iter()
        .zip(&new)
        .map(|(a, b)| (a.1 - b.1).norm() / a.1.norm())
        .fold(0.0, f64::max)
}

/// Poles in increasing modulus, then imaginary part, then real part.
fn compare_poles(a: Complex64, b: Complex64) -> std::cmp::Ordering {
    a.norm()
        .total_cmp(&b.norm())
        .then(a.im.total_cmp(&b.im))
        .then(a.re.total_cmp(&b.re))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn exponents(values: &[f64]) -> String {
        let shown: Vec<String> = values.iter().map(|v| format!("{v:.1e}")).collect();
        shown.join(", ")
    }

    fn c(re: f64, im: f64) -> Complex64 {
        Complex64::new(re, im)
    }

    /// `count` frequencies log-spaced over [low, high].
    fn log_grid(low: f64, high: f64, count: usize) -> Vec<f64> {
        (0..count)
            .map(|j| low * (high / low).powf(j as f64 / (count - 1) as f64))
            .collect()
    }

    fn sample(fit: &RationalFit, omega: &[f64]) -> Vec<Vec<Complex64>> {
        (0..fit.residues.len())
            .map(|m| omega.iter().map(|&w| fit.evaluate(m, c(0.0, w))).collect())
            .collect()
    }

    /// Index of the pole of `fit` nearest to `p`.
    fn nearest(fit: &RationalFit, p: Complex64) -> usize {
        (0..fit.poles.len())
            .min_by(|&i, &k| {
                (fit.poles[i] - p)
                    .norm()
                    .total_cmp(&(fit.poles[k] - p).norm())
            })
            .unwrap()
    }

    /// Largest relative pole and residue errors of `fit` against `exact`,
    /// every exact pole matched to its nearest fitted pole.
    fn recovery(fit: &RationalFit, exact: &RationalFit) -> (f64, f64) {
        let (mut pole, mut residue) = (0.0f64, 0.0f64);
        for (n, &p) in exact.poles.iter().enumerate() {
            let k = nearest(fit, p);
            pole = pole.max((fit.poles[k] - p).norm() / p.norm());
            for m in 0..exact.residues.len() {
                let r = exact.residues[m][n];
                residue = residue.max((fit.residues[m][k] - r).norm() / r.norm());
            }
        }
        (pole, residue)
    }

    fn largest_pole(fit: &RationalFit) -> f64 {
        fit.poles.iter().map(|p| p.norm()).fold(0.0, f64::max)
    }

    fn stable(fit: &RationalFit) -> bool {
        fit.poles.iter().all(|p| p.re < 0.0 && p.im >= 0.0)
    }

    /// Three pairs and a real pole, one function.
    fn seven_states() -> RationalFit {
        RationalFit {
            poles: vec![c(-0.08, 0.6), c(-0.9, 0.0), c(-0.25, 2.1), c(-1.2, 7.5)],
            residues: vec![vec![c(0.5, 0.2), c(0.8, 0.0), c(-1.1, 0.7), c(3.0, -1.5)]],
        }
    }

    /// ∫₀^200 K(t) e^{−iωt} dt by 20-point Gauss–Legendre on intervals of
    /// 0.25 s (ω Δt ≤ 5: the rule's error is far below 1e-14).
    fn transform(kernel: impl Fn(f64) -> f64, omega: &[f64]) -> Vec<Complex64> {
        let rule = crate::quadrature::gauss_legendre(20);
        let (width, intervals) = (0.25, 800);
        let nodes: Vec<(f64, f64)> = (0..intervals)
            .flat_map(|i| {
                rule.iter()
                    .map(move |&(x, w)| ((i as f64 + x) * width, w * width))
            })
            .map(|(t, w)| (t, w * kernel(t)))
            .collect();
        omega
            .iter()
            .map(|&w| nodes.iter().map(|&(t, wk)| wk * c(0.0, -w * t).exp()).sum())
            .collect()
    }

    /// Test 1. Exact rational data of order 7 (3 pairs + 1 real pole), 200
    /// samples over [0.05, 20] rad/s, fitted at order 7: the poles and
    /// residues are recovered to 1e-8 relative and the samples to 1e-10 of
    /// max |f| (the data are exact, so only rounding limits either; 1e-8
    /// leaves room for the conditioning of the pole-residue map).
    #[test]
    fn recovers_a_known_rational_function() {
        let exact = seven_states();
        let omega = log_grid(0.05, 20.0, 200);
        let values = sample(&exact, &omega);
        let options = FitOptions {
            tolerance: 1e-10,
            ..FitOptions::default()
        };
        let result = fit_order(&omega, &values, 7, &options).unwrap();
        let (pole, residue) = recovery(&result.fit, &exact);
        println!(
            "order 7: pole error {pole:.1e}, residue error {residue:.1e}, fit error {:.1e}",
            result.errors[0]
        );
        assert_eq!(result.order, 7);
        assert!(result.converged && result.errors[0] <= 1e-10);
        assert!(pole <= 1e-8 && residue <= 1e-8, "{pole:e} {residue:e}");
        assert!(stable(&result.fit));

        // Order selection tries even orders: 8, with the seven poles among its
        // eight (the extra one with a negligible residue).
        let column = fit_column(&omega, &values, &options).unwrap();
        let (pole, residue) = recovery(&column.fit, &exact);
        println!(
            "fit_column: order {}, error {:.1e}, pole error {pole:.1e}, residue error {residue:.1e}",
            column.order, column.errors[0]
        );
        assert_eq!(column.order, 8);
        assert!(column.converged && stable(&column.fit));
    }

    /// Test 2. Three functions sharing three pairs, fitted together by
    /// `fit_column` at tolerance 1e-10: order 6, every pole and residue to
    /// 1e-8 relative (exact data, as test 1).
    #[test]
    fn recovers_common_poles_of_several_functions() {
        let exact = RationalFit {
            poles: vec![c(-0.15, 0.8), c(-0.4, 2.5), c(-2.0, 9.0)],
            residues: vec![
                vec![c(1.0, 0.3), c(-0.5, 0.9), c(2.0, 0.0)],
                vec![c(-0.2, 0.1), c(0.7, -0.4), c(-3.0, 1.0)],
                vec![c(0.05, -0.02), c(0.01, 0.03), c(0.4, 0.2)],
            ],
        };
        let omega = log_grid(0.05, 20.0, 200);
        let values = sample(&exact, &omega);
        let options = FitOptions {
            tolerance: 1e-10,
            ..FitOptions::default()
        };
        let result = fit_column(&omega, &values, &options).unwrap();
        let (pole, residue) = recovery(&result.fit, &exact);
        println!(
            "order {}: errors {}, pole error {pole:.1e}, residue error {residue:.1e}",
            result.order,
            exponents(&result.errors)
        );
        assert_eq!(result.order, 6);
        assert!(result.converged);
        assert!(pole <= 1e-8 && residue <= 1e-8, "{pole:e} {residue:e}");
    }

    /// The largest differences, over every function, between the
    /// realisation's c (iωI − a)⁻¹ b and `evaluate` (relative to max |f̃| on
    /// `omega`), and between c e^{at} b and `impulse_response` (relative to
    /// max |K̃| on `times`).
    fn realisation_errors(fit: &RationalFit, omega: &[f64], times: &[f64]) -> (f64, f64) {
        let realisation = fit.realisation();
        let n = realisation.a.nrows();
        let a = realisation.a.map(|x| c(x, 0.0));
        let b = realisation.b.map(|x| c(x, 0.0));
        let cc = realisation.c.map(|x| c(x, 0.0));
        let exponentials: Vec<DMatrix<f64>> =
            times.iter().map(|&t| (&realisation.a * t).exp()).collect();
        let (mut frequency, mut impulse) = (0.0f64, 0.0f64);
        for m in 0..fit.residues.len() {
            let exact: Vec<Complex64> = omega.iter().map(|&w| fit.evaluate(m, c(0.0, w))).collect();
            let largest = exact.iter().map(|z| z.norm()).fold(0.0, f64::max);
            for (&w, &e) in omega.iter().zip(&exact) {
                let shifted = DMatrix::<Complex64>::identity(n, n) * c(0.0, w) - &a;
                let x = shifted.lu().solve(&b).unwrap();
                frequency = frequency.max(((cc.row(m) * x)[0] - e).norm() / largest);
            }
            let exact: Vec<f64> = times.iter().map(|&t| fit.impulse_response(m, t)).collect();
            let largest = exact.iter().map(|h| h.abs()).fold(0.0, f64::max);
            for (exponential, &e) in exponentials.iter().zip(&exact) {
                let h = (realisation.c.row(m) * exponential * &realisation.b)[0];
                impulse = impulse.max((h - e).abs() / largest);
            }
        }
        (frequency, impulse)
    }

    /// Test 3. The realisation's frequency response c (iωI − a)⁻¹ b equals
    /// `evaluate` to 1e-12 of max |f| (one complex LU of a 7 × 7 matrix:
    /// rounding only), and c e^{at} b (nalgebra's Padé `exp`) equals
    /// `impulse_response` to 1e-10 of max |K̃| over t ≤ 40 s; a pair listed
    /// by its member with Im < 0 (and its residue there) is the same model.
    #[test]
    fn realisation_reproduces_the_fit() {
        let mut fit = seven_states();
        fit.residues
            .push(vec![c(-0.3, 0.0), c(0.0, 0.0), c(0.2, 0.6), c(-0.1, -0.4)]);
        let realisation = fit.realisation();
        assert_eq!(realisation.a.nrows(), 7);
        assert_eq!(realisation.c.shape(), (2, 7));
        let omega = log_grid(0.01, 100.0, 300);
        let times: Vec<f64> = (0..=400).map(|i| 0.1 * i as f64).collect();
        let (frequency, impulse) = realisation_errors(&fit, &omega, &times);
        println!("frequency response {frequency:.1e}, impulse response {impulse:.1e}");
        assert!(frequency <= 1e-12, "{frequency:e}");
        assert!(impulse <= 1e-10, "{impulse:e}");
        assert_eq!(fit.impulse_response(0, -1.0), 0.0);

        let mirrored = RationalFit {
            poles: fit.poles.iter().map(|p| p.conj()).collect(),
            residues: fit
                .residues
                .iter()
                .map(|r| r.iter().map(|r| r.conj()).collect())
                .collect(),
        };
        let (frequency, impulse) = realisation_errors(&mirrored, &omega, &times);
        assert!(frequency <= 1e-12 && impulse <= 1e-10);
        for (m, w) in [(0, 0.3), (1, 2.0)] {
            let s = c(0.0, w);
            assert!((mirrored.evaluate(m, s) - fit.evaluate(m, s)).norm() <= 1e-14);
            let t = w;
            assert!((mirrored.impulse_response(m, t) - fit.impulse_response(m, t)).abs() <= 1e-14);
        }
        assert_eq!(mirrored.order(), 7);
    }

    /// Test 4. A causal kernel that is not rational, K(t) = e^{−0.3t}
    /// cos(1.2t)/(1 + t), its transform by quadrature (checked on the
    /// rational e^{−0.3t} cos 1.2t to 1e-12), 150 samples over [0.05, 20]
    /// rad/s, fitted at tolerance 2e-3: converged, stable. The impulse
    /// response is compared with K(t) for information only: a
    /// frequency-domain error bound on a band does not bound it.
    #[test]
    fn fits_a_non_rational_causal_kernel() {
        let omega = log_grid(0.05, 20.0, 150);
        let check = transform(|t| (-0.3 * t).exp() * (1.2 * t).cos(), &omega);
        let quadrature = omega
            .iter()
            .zip(&check)
            .map(|(&w, &q)| {
                let s = c(0.3, w);
                (q - s / (s * s + 1.44)).norm()
            })
            .fold(0.0, f64::max);
        assert!(quadrature <= 1e-12, "quadrature {quadrature:e}");

        let kernel = |t: f64| (-0.3 * t).exp() * (1.2 * t).cos() / (1.0 + t);
        let values = vec![transform(kernel, &omega)];
        let options = FitOptions {
            tolerance: 2e-3,
            ..FitOptions::default()
        };
        let result = fit_column(&omega, &values, &options).unwrap();
        let deviation = (0..=600)
            .map(|i| {
                let t = 0.05 * i as f64;
                (result.fit.impulse_response(0, t) - kernel(t)).abs()
            })
            .fold(0.0, f64::max);
        println!(
            "order {}, error {:.2e}, max |K̃ − K| over t ≤ 30 s {deviation:.2e} (max K = 1), poles {:.3?}",
            result.order, result.errors[0], result.fit.poles
        );
        assert!(result.converged && result.errors[0] <= 2e-3);
        assert!(stable(&result.fit));
        // The realisation of a fitted model, as test 3.
        let times: Vec<f64> = (0..=300).map(|i| 0.1 * i as f64).collect();
        let (frequency, impulse) = realisation_errors(&result.fit, &omega, &times);
        println!("realisation: frequency response {frequency:.1e}, impulse response {impulse:.1e}");
        assert!(
            frequency <= 1e-12 && impulse <= 1e-10,
            "{frequency:e} {impulse:e}"
        );
    }

    /// Test 5. Data of order 4 at tolerance 1e-8: the lowest order meeting
    /// it is 4 (order 2 misses by far), not higher.
    #[test]
    fn order_selection_returns_the_lowest_order() {
        let exact = RationalFit {
            poles: vec![c(-0.2, 1.0), c(-0.6, 4.0)],
            residues: vec![vec![c(1.0, -0.5), c(0.8, 0.4)]],
        };
        let omega = log_grid(0.05, 20.0, 150);
        let values = sample(&exact, &omega);
        let options = FitOptions {
            tolerance: 1e-8,
            ..FitOptions::default()
        };
        let result = fit_column(&omega, &values, &options).unwrap();
        let two = fit_order(&omega, &values, 2, &options).unwrap();
        println!(
            "order {}, error {:.1e}; order 2: {:.1e}",
            result.order, result.errors[0], two.errors[0]
        );
        assert_eq!(result.order, 4);
        assert!(result.converged && result.errors[0] <= 1e-8);
        assert!(!two.converged && two.errors[0] > 1e-2);
    }

    /// Test 6. Data with a pole in the right half-plane (no causal stable
    /// kernel has them): every fitted pole is still stable, at every order
    /// tried. Stability is asserted, not accuracy.
    #[test]
    fn unstable_data_give_stable_poles() {
        let unstable = RationalFit {
            poles: vec![c(0.15, 1.0), c(-0.3, 3.0)],
            residues: vec![vec![c(1.0, 0.2), c(0.5, -0.5)]],
        };
        let omega = log_grid(0.05, 20.0, 150);
        let values = sample(&unstable, &omega);
        let result = fit_column(&omega, &values, &FitOptions::default()).unwrap();
        println!(
            "order {}, error {:.2e}, converged {}, poles {:.3?}",
            result.order, result.errors[0], result.converged, result.fit.poles
        );
        assert!(stable(&result.fit));
        for order in 1..=12 {
            let fit = fit_order(&omega, &values, order, &FitOptions::default()).unwrap();
            assert!(stable(&fit.fit), "order {order}: {:?}", fit.fit.poles);
        }
        // A pole on the imaginary axis is moved off it as well.
        let marginal = RationalFit {
            poles: vec![c(0.0, 2.0), c(-0.5, 0.5)],
            residues: vec![vec![c(1.0, 0.0), c(0.3, 0.1)]],
        };
        let values = sample(&marginal, &omega);
        let result = fit_column(&omega, &values, &FitOptions::default()).unwrap();
        assert!(stable(&result.fit), "{:?}", result.fit.poles);
    }

    /// Test 7. Bad data are errors, not panics; a function that is
    /// identically zero is negligible with zero residues; a column of zeros
    /// has order 0.
    #[test]
    fn bad_data_and_zero_functions() {
        let omega = log_grid(0.05, 20.0, 100);
        let exact = RationalFit {
            poles: vec![c(-0.2, 1.0), c(-0.6, 4.0)],
            residues: vec![vec![c(1.0, -0.5), c(0.8, 0.4)]],
        };
        let single = sample(&exact, &omega);
        let good = single[0].clone();
        let options = FitOptions::default();

        let mut nan = good.clone();
        nan[17] = c(f64::NAN, 0.0);
        assert_eq!(
            fit_column(&omega, &[good.clone(), nan], &options),
            Err(FitError::NonFinite {
                function: 1,
                sample: 17
            })
        );
        let mut backwards = omega.clone();
        backwards.swap(3, 4);
        assert!(matches!(
            fit_column(&backwards, &single, &options),
            Err(FitError::BadFrequency { index: 4, .. })
        ));
        let mut nan_frequency = omega.clone();
        nan_frequency[0] = f64::NAN;
        assert!(matches!(
            fit_column(&nan_frequency, &single, &options),
            Err(FitError::BadFrequency { index: 0, .. })
        ));
        assert!(matches!(
            fit_column(&omega[..50], &single, &options),
            Err(FitError::LengthMismatch { function: 0, .. })
        ));
        assert_eq!(
            fit_column(&omega, &[], &options),
            Err(FitError::NoFunctions)
        );
        assert!(matches!(
            fit_column(&omega[..2], &[good[..2].to_vec()], &options),
            Err(FitError::TooFewSamples { .. })
        ));
        let bad_weights = FitOptions {
            weights: Some(vec![1.0; 3]),
            ..FitOptions::default()
        };
        assert_eq!(
            fit_column(&omega, &single, &bad_weights),
            Err(FitError::BadWeights)
        );
        let bad_tolerance = FitOptions {
            tolerance: f64::NAN,
            ..FitOptions::default()
        };
        assert!(matches!(
            fit_column(&omega, &single, &bad_tolerance),
            Err(FitError::BadOptions(_))
        ));

        let zero = vec![c(0.0, 0.0); omega.len()];
        let result = fit_column(&omega, &[good.clone(), zero.clone()], &options).unwrap();
        assert_eq!(result.negligible, vec![false, true]);
        assert!(result.converged);
        assert!(result.fit.residues[1].iter().all(|r| *r == c(0.0, 0.0)));
        assert_eq!(result.errors[1], 0.0);
        assert_eq!(
            result
                .fit
                .realisation()
                .c
                .row(1)
                .iter()
                .filter(|x| **x != 0.0)
                .count(),
            0
        );

        let empty = fit_column(&omega, &[zero.clone(), zero], &options).unwrap();
        assert_eq!((empty.order, empty.converged), (0, true));
        assert_eq!(empty.fit.realisation().a.nrows(), 0);
        assert_eq!(empty.fit.evaluate(1, c(0.0, 1.0)), c(0.0, 0.0));
    }

    /// Data no strictly proper stable model represents (a constant, iω,
    /// random phases, noise, extreme magnitudes, the fewest samples, a wide
    /// band) never panic and give finite stable poles and finite residues.
    #[test]
    fn awkward_data_give_finite_stable_fits() {
        let omega = log_grid(0.05, 20.0, 120);
        // A small linear congruential generator: reproducible "random" data.
        let mut seed = 12345u64;
        let mut random = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let smooth = sample(&seven_states(), &omega).remove(0);
        let cases: Vec<(&str, Vec<f64>, Vec<Complex64>)> = vec![
            ("constant", omega.clone(), vec![c(1.0, 0.0); omega.len()]),
            (
                "i omega",
                omega.clone(),
                omega.iter().map(|&w| c(0.0, w)).collect(),
            ),
            (
                "random",
                omega.clone(),
                omega.iter().map(|_| c(random(), random())).collect(),
            ),
            (
                "noisy",
                omega.clone(),
                smooth
                    .iter()
                    .map(|&f| f + c(random(), random()) * 1e-2)
                    .collect(),
            ),
            (
                "tiny",
                omega.clone(),
                smooth.iter().map(|&f| f * 1e-200).collect(),
            ),
            (
                "huge",
                omega.clone(),
                smooth.iter().map(|&f| f * 1e200).collect(),
            ),
            ("three samples", omega[..3].to_vec(), smooth[..3].to_vec()),
            (
                "wide band",
                log_grid(1e-3, 1e3, 200),
                log_grid(1e-3, 1e3, 200)
                    .iter()
                    .map(|&w| seven_states().evaluate(0, c(0.0, w)))
                    .collect(),
            ),
        ];
        for (name, omega, values) in cases {
            let result = fit_column(&omega, &[values], &FitOptions::default()).unwrap();
            let finite = result.fit.poles.iter().all(|p| p.is_finite())
                && result.fit.residues[0].iter().all(|r| r.is_finite());
            println!(
                "{name}: order {}, error {:.2e}, converged {}, largest |p| {:.1e}",
                result.order,
                result.errors[0],
                result.converged,
                largest_pole(&result.fit)
            );
            assert!(finite && stable(&result.fit), "{name}: {:?}", result.fit);
        }
    }

    /// Sample weights: a weight vector of ones gives the same fit as none;
    /// zero weights on half the samples leave a fit of exact data exact.
    #[test]
    fn sample_weights() {
        let exact = RationalFit {
            poles: vec![c(-0.2, 1.0), c(-0.6, 4.0)],
            residues: vec![vec![c(1.0, -0.5), c(0.8, 0.4)]],
        };
        let omega = log_grid(0.05, 20.0, 80);
        let values = sample(&exact, &omega);
        let plain = fit_column(&omega, &values, &FitOptions::default()).unwrap();
        let ones = FitOptions {
            weights: Some(vec![1.0; 80]),
            ..FitOptions::default()
        };
        assert_eq!(fit_column(&omega, &values, &ones).unwrap(), plain);
        let half = FitOptions {
            weights: Some((0..80).map(|j| (j % 2) as f64).collect()),
            tolerance: 1e-9,
            ..FitOptions::default()
        };
        let result = fit_column(&omega, &values, &half).unwrap();
        assert_eq!(result.order, 4);
        assert!(result.errors[0] <= 1e-9, "{:e}", result.errors[0]);
    }

    /// Eight different non-rational kernels at 150 frequencies share one
    /// set of poles: the default tolerance (5e-3 of each function's
    /// largest value) is reached, and asking for 1e-12 returns the best
    /// order tried, stable, not worse than the default's. (The time this
    /// takes is in benches/time_domain.rs through the ship's fits.)
    #[test]
    fn a_column_of_eight_non_rational_kernels() {
        let omega = log_grid(0.05, 20.0, 150);
        let values: Vec<Vec<Complex64>> = (0..8)
            .map(|m| {
                let (decay, frequency) = (0.2 + 0.05 * m as f64, 0.8 + 0.15 * m as f64);
                let scale = if m % 3 == 0 { 1.0 } else { 0.1 * m as f64 };
                transform(
                    move |t| scale * (-decay * t).exp() * (frequency * t).cos() / (1.0 + t),
                    &omega,
                )
            })
            .collect();
        let options = FitOptions::default();
        let result = fit_column(&omega, &values, &options).unwrap();
        let worst = result.errors.iter().copied().fold(0.0, f64::max);
        assert!(
            result.converged && worst <= options.tolerance,
            "order {}, {worst:e}",
            result.order
        );
        assert!(stable(&result.fit));
        let every = FitOptions {
            tolerance: 1e-12,
            ..FitOptions::default()
        };
        let best = fit_column(&omega, &values, &every).unwrap();
        assert!(!best.converged);
        assert!(best.errors.iter().copied().fold(0.0, f64::max) <= worst);
        assert!(stable(&best.fit));
    }
}
