//! Horizontal bending and torsion of the hull girder: a free–free thin-walled
//! beam with Timoshenko horizontal bending, Vlasov (warping) torsion and
//! shear-centre coupling through the mass (docs/theory.md §11; the vertical
//! beam is §2, whose element, mesh, banded solver and eigen-solver are
//! reused). Self-contained: it takes [`LateralProperties`] and returns
//! [`LateralModes`]; nothing here reads the ship file or the hydrodynamics.
//!
//! # Kinematics and energies
//!
//! Axes of docs/theory.md §1.1 (x forward from the AP, y to port, z up,
//! z = 0 the calm waterline). Unknowns along x: v(x, t) the lateral (y)
//! displacement of the **shear-centre axis** (height z_s(x)), θ(x, t) the
//! horizontal bending rotation (positive about +z, bow to port; shear
//! strain γ = v' − θ), φ(x, t) the twist about the shear-centre axis
//! (right-handed about +x). A point of the section at height z moves
//! laterally by v − (z − z_s) φ. With the mass centre of a slice at z_g(x)
//! and e = z_g − z_s,
//!
//! ```text
//! U = ½ ∫ [ EI_z θ'² + kGA_y (v' − θ)² + GJ φ'² + EI_w φ''² ] dx
//! T = ½ ∫ [ m (v̇ − e φ̇)² + i_x φ̇² + I_z θ̇² ] dx
//!     + Σ_p ½ [ M_p (v̇ − e_p φ̇)² + J_x,p φ̇² + J_z,p θ̇² ]       (e_p = z_p − z_s(x_p))
//! ```
//!
//! with i_x the roll inertia per length about the slice's own mass centre
//! and I_z the rotary inertia of horizontal bending. Bending and torsion
//! decouple in U (v is the shear-centre displacement, the sectorial
//! coordinate is referred to the shear centre) and couple through T.
//! (With a varying z_s the terms in z_s' of an exact thin-walled theory are
//! not modelled; a step of z_s is a step of the axis with v continuous.)
//! The Euler–Lagrange equations, harmonic (e^{iωt}, λ = ω²), with
//! Q_y = kGA_y γ, M_z = −EI_z θ', T = GJ φ' − (EI_w φ'')', B_w = −EI_w φ'':
//!
//! ```text
//! Q_y' = −λ m (v − e φ)                    M_z' = Q_y + λ I_z θ
//! T'   = λ [ m e (v − e φ) − i_x φ ]       B_w' = T − GJ φ'
//! free ends:  M_z = Q_y = T = B_w = 0
//! ```
//!
//! # Element and assembly
//!
//! [`element`]: per element, the vertical beam's locking-free interpolation
//! for (v, θ) — v cubic, θ quadratic, three bubbles (docs/theory.md §2.3) —
//! and a Hermite cubic for φ with (φ, φ') at each node, so that φ'' is
//! square-integrable (warping). 11 DOFs; K = K_b + K_t and the consistent
//! mass by 5-point Gauss–Legendre, exact for linear data.
//! [`assembly`]: banded K and M, half-bandwidth 10 (11 with split nodes);
//! φ' shared between two elements only when both carry warping stiffness,
//! split otherwise (EI_w = 0 works, pure St Venant torsion: the twist is then
//! a C⁰ cubic and a step in GJ keeps the h⁶ eigenvalue convergence of a cubic).
//!
//! # Rigid modes
//!
//! Set exactly in the interpolation (zero bubbles), not computed:
//!
//! ```text
//! sway  s = (v = 1)
//! yaw   y = (v = x − x_G, θ = 1) / (x_F − x_G),  x_G = sᵀ M (v = x, θ = 1) / sᵀ M s
//! roll  r = (φ = 1) − [sᵀM(φ=1) / sᵀMs] s − [yᵀM(φ=1) / yᵀMy] y     (Gram–Schmidt)
//! ```
//!
//! Sway and yaw are M-orthogonal by the choice of x_G (θ = 0 in sway).
//! (φ = 1, v = 0) is a rotation about the shear-centre axis; the
//! Gram–Schmidt step adds v = ē + κ (x − x_G) and θ = κ, so the rigid roll
//! becomes a rotation of 1 rad about the axis through (x_G, z_s + ē) with
//! direction (1, 0, κ), where ē = ∫ m e dx / m_tot (point masses included)
//! — for constant z_s this axis passes through the centre of mass z_G —
//! and κ = ∫ m e (x − x_G) dx / ∫ [m (x − x_G)² + I_z] dx (the product of
//! inertia over the yaw inertia) removes the yaw–roll mass coupling
//! ([`LateralModes::roll_axis_offset`], [`LateralModes::roll_axis_slope`]).
//! All three have K v = 0 exactly.
//!
//! # Flexible modes, kinds and normalisation
//!
//! The lowest `flexible_modes` eigenpairs of K v = λ M v in the M-complement
//! of the rigid modes ([`crate::beam::eigen`]: Sturm bisection plus inverse
//! iteration). A mode is **horizontal** when its bending strain energy
//! ½∫(EI_z θ'² + kGA_y γ²) exceeds its torsional strain energy
//! ½∫(GJ φ'² + EI_w φ''²), else **torsional**. Its `nodes` is the number of
//! sign changes of the nodal values of v (shear-centre displacement, for a
//! horizontal mode) or φ (for a torsional mode), ignoring values below 1e-9
//! of the largest; for a coupled mode the other component is not counted.
//! A free–free two-node horizontal mode has 2, the first torsional mode 1.
//! Normalisation: v(x_F) = +1 m (horizontal) or φ(x_F) = +1 rad
//! (torsional); if that bow value is below 1e-6 of the largest nodal value
//! the largest is scaled to +1 and the mode flagged
//! (`normalised_by_maximum`), as the vertical modes (docs/theory.md §1.4).
//!
//! Generalized mass a_rr = v_rᵀ M v_r
//! = ∫ [m (v − e φ)² + i_x φ² + I_z θ²] dx + point masses, and
//! k_rr = ω_r² a_rr = v_rᵀ K v_r; all modes, rigid included, are M- and
//! K-orthogonal.
//!
//! # Modal loads
//!
//! [`loads`]: M_z (port side in tension +), Q_y, T and B_w from element
//! equilibrium f_e = (K_e − λ M_e) u_e at the element ends (as docs/theory.md
//! §2.7), node values the mean of the adjacent ends, and inside an element
//! by integration of the equilibrium equations above.

pub mod assembly;
pub mod element;
pub mod loads;
pub mod modes;
pub mod properties;

pub use assembly::LateralBeam;
pub use loads::LateralLoads;
pub use modes::{LateralKind, LateralMode, LateralModes};
pub use properties::{LateralPointMass, LateralProperties};
