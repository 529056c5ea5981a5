//! Heave radiation of a symmetric section in deep water by the close-fit
//! pulsating-source method (Frank 1967; THEORY.md §4), port–starboard
//! symmetry exploited: sources σ_j on the N starboard panels and, equal,
//! on their mirror images.
//!
//! Body condition at each collocation point P_i (normal n into the fluid):
//! π σ_i + Σ_j σ_j ∂/∂n_i ∫_{j ∪ j'} G(P_i, Q) ds = n_z,i, with
//! G = ln r + ln r₂ + R (see [`super::green`]): the two logarithms are
//! integrated in closed form ([`super::panel`]) and the smooth remainder
//! R = 2 ln K − 2 Re[e^w E1(w) + ln w] + 2πi e^{w̄} by Gauss–Legendre.
//!
//! Force for heave ζ e^{iωt}: the potential is iωζ φ, the pressure
//! ρω²ζ φ, so a − i b/ω = −ρ ∮ φ n_z dl (THEORY §4 definition
//! f = −(−ω² a + iω b) ζ). The far field φ → 2πi e^{Kz} e^{−iK|y|} C gives
//! the radiated wave amplitude per unit heave amplitude |A_w| = K |2π C|.
//!
//! This is the *plain* method: it fails near the irregular frequencies of
//! the interior problem (their removal is the next step of issue 3).

use super::green::pulsating_source;
use super::panel::Panel;
use crate::error::SectionError;
use crate::quadrature::GAUSS8;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// Sectional heave coefficients at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeaveCoefficients {
    /// Frequency ω, rad/s.
    pub omega: f64,
    /// a(ω), kg/m.
    pub added_mass: f64,
    /// b(ω) from the pressure integral, kg/(m s).
    pub damping: f64,
    /// |A_w| per unit heave amplitude, each side (far field).
    pub wave_amplitude_ratio: f64,
}

/// Starboard half-contour panels from keel (y = 0) to waterline (z = 0).
pub fn panels_from_points(points: &[[f64; 2]]) -> Vec<Panel> {
    points
        .windows(2)
        .map(|w| Panel { a: w[0], b: w[1] })
        .collect()
}

/// Solves the heave radiation problem at frequency `omega`.
pub fn heave_radiation(
    panels: &[Panel],
    omega: f64,
    gravity: f64,
    density: f64,
) -> Result<HeaveCoefficients, SectionError> {
    let n = panels.len();
    let k = omega * omega / gravity;
    let mut matrix = DMatrix::<Complex64>::zeros(n, n);
    let mut potential = DMatrix::<Complex64>::zeros(n, n);
    let rhs = DVector::<Complex64>::from_iterator(
        n,
        panels.iter().map(|p| Complex64::new(p.normal()[1], 0.0)),
    );
    for (i, pi) in panels.iter().enumerate() {
        let p = pi.midpoint();
        let nrm = pi.normal();
        for (j, pj) in panels.iter().enumerate() {
            let mut value = Complex64::new(0.0, 0.0);
            let mut dn = Complex64::new(0.0, 0.0);
            for (source, own) in [(*pj, i == j), (pj.mirrored_in_centreplane(), false)] {
                for log_panel in [source, source.mirrored_in_free_surface()] {
                    let li = log_panel.log_integral(p, own && log_panel == source);
                    value += li.value;
                    dn += li.d_dy * nrm[0] + li.d_dz * nrm[1];
                }
                let l = source.length();
                for (s, wt) in GAUSS8 {
                    let q = source.point(s);
                    let (rv, ry, rz) = remainder(k, p, q);
                    value += wt * l * rv;
                    dn += wt * l * (ry * nrm[0] + rz * nrm[1]);
                }
            }
            matrix[(i, j)] = dn;
            potential[(i, j)] = value;
        }
    }
    let sigma = matrix
        .lu()
        .solve(&rhs)
        .filter(|s| s.iter().all(|v| v.re.is_finite() && v.im.is_finite()))
        .ok_or(SectionError::SingularSystem { omega, panels: n })?;
    let phi = &potential * &sigma;
    let mut force = Complex64::new(0.0, 0.0);
    for (i, p) in panels.iter().enumerate() {
        force += phi[i] * p.normal()[1] * p.length();
    }
    let coefficient = -2.0 * density * force; // a − i b/ω
    let mut far = Complex64::new(0.0, 0.0);
    for (j, pj) in panels.iter().enumerate() {
        for source in [*pj, pj.mirrored_in_centreplane()] {
            for (s, wt) in GAUSS8 {
                let q = source.point(s);
                far += sigma[j] * wt * source.length() * Complex64::new(k * q[1], k * q[0]).exp();
            }
        }
    }
    Ok(HeaveCoefficients {
        omega,
        added_mass: coefficient.re,
        damping: -omega * coefficient.im,
        wave_amplitude_ratio: k * 2.0 * std::f64::consts::PI * far.norm(),
    })
}

/// R = G − ln r − ln r₂ and its P-gradient.
fn remainder(k: f64, p: [f64; 2], q: [f64; 2]) -> (Complex64, Complex64, Complex64) {
    let g = pulsating_source(k, p, q);
    let (x, zd, zi) = (p[0] - q[0], p[1] - q[1], p[1] + q[1]);
    let (r2d, r2i) = (x * x + zd * zd, x * x + zi * zi);
    let logs = 0.5 * (r2d.ln() + r2i.ln());
    (
        g.value - logs,
        g.d_dy - (x / r2d + x / r2i),
        g.d_dz - (zd / r2d + zi / r2i),
    )
}
