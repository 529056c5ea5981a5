//! Modal loads of the lateral beam per unit modal coordinate (docs/theory.md
//! §11), recovered from element equilibrium as for the vertical beam
//! (docs/theory.md §2.7), and at any x inside an element by integrating the
//! equilibrium equations from both element ends.
//!
//! Definitions and signs (the section at x; "the forward part" is the hull
//! forward of it):
//!
//! | load | definition | positive when |
//! |---|---|---|
//! | horizontal bending moment | M_z = −EI_z θ' | the port side is in tension (the lateral analogue of hogging) |
//! | horizontal shear force | Q_y = kGA_y (v' − θ) | the forward part pushes the aft part towards +y (port) |
//! | torsional moment | T = GJ φ' − (EI_w φ'')' | the forward part twists the aft part right-handed about +x |
//! | bimoment | B_w = −EI_w φ'' | (the Vlasov sign; N m²) |
//!
//! **Element equilibrium.** For element e with DOFs u_e and mode eigenvalue
//! λ = ω², virtual work gives f_e = (K_e − λ M_e) u_e with end entries
//!
//! ```text
//! aft end:      f[v₁] = −Q_y,  f[θ₁] = +M_z,  f[φ₁] = −T,  f[φ'₁] = +B_w
//! forward end:  f[v₂] = +Q_y,  f[θ₂] = −M_z,  f[φ₂] = +T,  f[φ'₂] = −B_w
//! ```
//!
//! (boundary terms [Q_y δv + EI_z θ' δθ + T δφ − B_w δφ'] of the energy);
//! a node takes the mean of its adjacent element ends.
//!
//! **Inside an element** the harmonic equilibrium equations
//!
//! ```text
//! Q_y' = −λ m (v − e φ),            M_z' = Q_y + λ I_z θ,
//! T'   = λ [ m e (v − e φ) − i_x φ ], B_w' = T − GJ φ'
//! ```
//!
//! are integrated with the interpolated mode (5-point Gauss on the
//! sub-interval; the double integrals as ∫ (x − t) g(t) dt) from the aft
//! node value and, separately, back from the forward node value; the two
//! are blended with weights (1 − ξ, ξ) so that the loads are continuous and
//! equal the node means at the nodes.

use super::assembly::LateralBeam;
use super::element::{LateralElement, LateralElementVector, LATERAL_ELEMENT_DOFS};
use crate::quadrature::GAUSS5;

/// The four modal loads at a section, per unit modal coordinate.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LateralLoads {
    /// M_z = −EI_z θ', N m (port side in tension +).
    pub horizontal_moment: f64,
    /// Q_y = kGA_y (v' − θ), N.
    pub horizontal_shear: f64,
    /// T = GJ φ' − (EI_w φ'')', N m (St Venant plus warping torque).
    pub torsional_moment: f64,
    /// B_w = −EI_w φ'', N m².
    pub bimoment: f64,
}

impl LateralLoads {
    fn combine(a: Self, wa: f64, b: Self, wb: f64) -> Self {
        Self {
            horizontal_moment: wa * a.horizontal_moment + wb * b.horizontal_moment,
            horizontal_shear: wa * a.horizontal_shear + wb * b.horizontal_shear,
            torsional_moment: wa * a.torsional_moment + wb * b.torsional_moment,
            bimoment: wa * a.bimoment + wb * b.bimoment,
        }
    }
}

/// The modal loads at every node of `beam` for global vector `u` of a mode
/// with eigenvalue `lambda` (mean of the adjacent element ends).
pub fn nodal_loads(beam: &LateralBeam, u: &[f64], lambda: f64) -> Vec<LateralLoads> {
    let nn = beam.mesh.nodes().len();
    let mut sum = vec![LateralLoads::default(); nn];
    let mut weight = vec![0.0; nn];
    for (e, el) in beam.elements.iter().enumerate() {
        let a = beam.element_dofs(e, u);
        let k = el.stiffness();
        let f: LateralElementVector = std::array::from_fn(|i| {
            (0..LATERAL_ELEMENT_DOFS)
                .map(|j| (k[i][j] - lambda * el.mass[i][j]) * a[j])
                .sum()
        });
        let aft = LateralLoads {
            horizontal_moment: f[1],
            horizontal_shear: -f[0],
            torsional_moment: -f[2],
            bimoment: f[3],
        };
        let forward = LateralLoads {
            horizontal_moment: -f[8],
            horizontal_shear: f[7],
            torsional_moment: f[9],
            bimoment: -f[10],
        };
        sum[e] = LateralLoads::combine(sum[e], 1.0, aft, 1.0);
        sum[e + 1] = LateralLoads::combine(sum[e + 1], 1.0, forward, 1.0);
        weight[e] += 1.0;
        weight[e + 1] += 1.0;
    }
    sum.iter()
        .zip(&weight)
        .map(|(s, w)| LateralLoads::combine(*s, 1.0 / w, *s, 0.0))
        .collect()
}

/// The loads at `x` inside element `el` (DOFs `a`) from those at its aft
/// and forward nodes (module doc, "Inside an element").
pub fn loads_inside(
    el: &LateralElement,
    a: &LateralElementVector,
    lambda: f64,
    aft: LateralLoads,
    forward: LateralLoads,
    x: f64,
) -> LateralLoads {
    let (x0, x1) = (el.x0, el.x1);
    let xi = ((x - x0) / (x1 - x0)).clamp(0.0, 1.0);
    let dot = |n: LateralElementVector| -> f64 { n.iter().zip(a).map(|(p, q)| p * q).sum() };
    // Line loads at t: g = m (v − eφ) (lateral inertia per λ),
    // h = m e (v − eφ) − i_x φ (torsional inertia per λ), I_z θ, GJ φ'.
    let loads_at = |t: f64| {
        let s = (t - x0) / (x1 - x0);
        let (v, th) = (dot(el.shape.lateral(s)), dot(el.shape.rotation(s)));
        let (phi, dphi) = (dot(el.shape.twist(s)), dot(el.shape.twist_rate(s)));
        let d = &el.data;
        let e = d.offset(t);
        let c = v - e * phi;
        let g = d.mass_per_length.at(t) * c;
        let h = d.mass_per_length.at(t) * e * c - d.roll_inertia_per_length.at(t) * phi;
        let iz_th = d.yaw_rotary_inertia_per_length.at(t) * th;
        (g, h, iz_th, d.torsional_stiffness.at(t) * dphi)
    };
    // From the aft node over [x0, x].
    let mut from_aft = aft;
    let len = x - x0;
    if len > 0.0 {
        let (mut q, mut mz, mut t, mut b) = (0.0, 0.0, 0.0, 0.0);
        for (s, w) in GAUSS5 {
            let tt = x0 + s * len;
            let (g, h, iz_th, gj_dphi) = loads_at(tt);
            let wl = w * len;
            q += wl * g;
            mz += wl * (iz_th - (x - tt) * g);
            t += wl * h;
            b += wl * ((x - tt) * h * lambda - gj_dphi);
        }
        from_aft = LateralLoads {
            horizontal_shear: aft.horizontal_shear - lambda * q,
            horizontal_moment: aft.horizontal_moment + aft.horizontal_shear * len + lambda * mz,
            torsional_moment: aft.torsional_moment + lambda * t,
            bimoment: aft.bimoment + aft.torsional_moment * len + b,
        };
    }
    // Back from the forward node over [x, x1].
    let mut from_forward = forward;
    let len = x1 - x;
    if len > 0.0 {
        let (mut q, mut mz, mut t, mut b) = (0.0, 0.0, 0.0, 0.0);
        for (s, w) in GAUSS5 {
            let tt = x + s * len;
            let (g, h, iz_th, gj_dphi) = loads_at(tt);
            let wl = w * len;
            q += wl * g;
            mz += wl * (iz_th + (tt - x) * g);
            t += wl * h;
            b += wl * ((tt - x) * h * lambda + gj_dphi);
        }
        from_forward = LateralLoads {
            horizontal_shear: forward.horizontal_shear + lambda * q,
            horizontal_moment: forward.horizontal_moment
                - forward.horizontal_shear * len
                - lambda * mz,
            torsional_moment: forward.torsional_moment - lambda * t,
            bimoment: forward.bimoment - forward.torsional_moment * len + b,
        };
    }
    LateralLoads::combine(from_aft, 1.0 - xi, from_forward, xi)
}
