//! The one set of sign and unit conventions (docs/theory.md §1), printed in the
//! header of every output file.

/// Conventions of docs/theory.md §1, as printed in every output file.
pub const CONVENTIONS: &str = "SI units (m, kg, s, N, rad). Axes: x forward (bow at largest x), y to port, z up, \
z = 0 calm waterline; stations and node positions x are measured from the aft perpendicular (AP). \
Time dependence exp(+i omega t), physical value = Re{.}; omega is the encounter frequency unless named omega0. \
Heading beta = direction the waves travel from +x (180 deg head seas, 0 deg following); \
incident wave zeta = zeta_a exp(i(omega t - k (x - x_mid) cos beta - k y sin beta)), phase origin at midship x_mid = L_pp/2. \
Modes: r = 0 heave (psi = 1), r = 1 pitch about the centre of gravity (psi proportional to x - x_G), r >= 2 flexible \
(r = 2 two-noded); every mode normalized so psi = +1 at the forward end of the beam. \
Pitch angle positive bow down (= -dpsi/dx times the pitch coordinate). \
Vertical bending moment M = -EI dTheta/dx, positive in hogging. \
Shear force Q = kGA (dw/dx - Theta): positive when the hull forward of the section pushes the part aft of it upward (+z). \
Lateral modes (with [structure.horizontal]): r = 0 sway (+y, to port), r = 1 yaw about x_G (bow to port +), r = 2 roll \
(right-handed about +x: port side up), r >= 3 flexible horizontal (v = +1 at the forward end) or torsional (twist = +1 rad there); \
sway and roll of a section are taken at its waterline centre (y = 0, z = 0). \
Horizontal bending moment M_z = -EI_z dtheta/dx, positive with the port side in tension; torque T = GJ phi' - (EI_w phi'')'; \
bimoment B_w = -EI_w phi''.";

/// Engine version, printed in every output file.
pub const ENGINE_VERSION: &str = env!("CARGO_PKG_VERSION");
