//! Lateral strip theory (`strip::lateral`, docs/theory.md §11.3–11.5) on
//! analytic mode shapes and sectional matrices: reciprocity under speed
//! reversal, the Salvesen–Tuck–Faltinsen sway–yaw–roll reduction in closed
//! form, restoring and excitation integrals.

use super::support::moment;
use num_complex::Complex64;
use springing::strip::lateral::excitation::generalized_excitation;
use springing::strip::lateral::radiation::lateral_radiation;
use springing::strip::lateral::restoring::roll_restoring;
use springing::strip::lateral::{LateralQuadrature, LateralShapes, SwayRoll};

/// Rigid sway [1, 0], STF yaw [x − x0, 0], roll [0, 1] and two smooth
/// "flexible" shapes with both components, on [0, 100] m.
struct Shapes {
    nodes: Vec<f64>,
    x0: f64,
}

impl Shapes {
    fn new() -> Shapes {
        Shapes {
            nodes: (0..=20).map(|i| 5.0 * i as f64).collect(),
            x0: 48.0,
        }
    }
}

impl LateralShapes for Shapes {
    fn mode_count(&self) -> usize {
        5
    }
    fn nodes(&self) -> &[f64] {
        &self.nodes
    }
    fn components_at(&self, r: usize, x: f64) -> [f64; 2] {
        let t = x / 100.0;
        match r {
            0 => [1.0, 0.0],
            1 => [x - self.x0, 0.0],
            2 => [0.0, 1.0],
            3 => [(3.0 * t).sin(), 0.2 * (2.0 * t).cos()],
            _ => [t * t - 0.3, (5.0 * t).sin()],
        }
    }
    fn component_slopes_at(&self, r: usize, x: f64) -> [f64; 2] {
        let t = x / 100.0;
        let d = 0.01;
        match r {
            0 | 2 => [0.0, 0.0],
            1 => [1.0, 0.0],
            3 => [3.0 * d * (3.0 * t).cos(), -0.4 * d * (2.0 * t).sin()],
            _ => [2.0 * t * d, 5.0 * d * (5.0 * t).cos()],
        }
    }
}

/// Cubic sectional matrices (symmetric): a22, a24 = a42, a44 and b alike.
const A22: [f64; 4] = [1.2e4, 80.0, -0.9, 0.004];
const A24: [f64; 4] = [-3.0e4, 120.0, 0.5, -0.002];
const A44: [f64; 4] = [2.0e5, -600.0, 3.0, 0.01];
const B22: [f64; 4] = [3.0e3, 10.0, -0.1, 0.0005];
const B24: [f64; 4] = [-2.0e3, 5.0, 0.2, -0.001];
const B44: [f64; 4] = [1.5e4, 30.0, -0.3, 0.002];

fn eval(c: &[f64; 4], x: f64) -> f64 {
    c[0] + x * (c[1] + x * (c[2] + x * c[3]))
}

fn matrices(q: &LateralQuadrature) -> (Vec<SwayRoll>, Vec<SwayRoll>) {
    let of = |c22, c24, c44, x| -> SwayRoll {
        let off = eval(c24, x);
        [[eval(c22, x), off], [off, eval(c44, x)]]
    };
    (
        q.x.iter().map(|&x| of(&A22, &A24, &A44, x)).collect(),
        q.x.iter().map(|&x| of(&B22, &B24, &B44, x)).collect(),
    )
}

fn quadrature() -> (Shapes, LateralQuadrature) {
    let shapes = Shapes::new();
    let q = LateralQuadrature::new(&shapes, 0.0, 100.0, &[]);
    (shapes, q)
}

/// A_kl(U) = A_lk(−U), B_kl(U) = B_lk(−U) for every pair (Maeda 1980 sect.
/// 4-3 for the vertical pairs; the lateral formula keeps Δ antisymmetric):
/// exact in the formula, so 1e-8 of the largest entry is round-off with a
/// wide margin.
#[test]
fn reciprocity_under_speed_reversal() {
    let (_, q) = quadrature();
    let (a, b) = matrices(&q);
    for (omega, speed) in [(0.4, 7.2), (1.3, -3.0), (2.5, 10.0)] {
        let plus = lateral_radiation(&q, &a, &b, omega, speed);
        let minus = lateral_radiation(&q, &a, &b, omega, -speed);
        for (p, m) in [
            (&plus.added_mass, &minus.added_mass),
            (&plus.damping, &minus.damping),
        ] {
            let scale = p.iter().fold(0.0_f64, |s, v| s.max(v.abs()));
            let worst = (0..5)
                .flat_map(|k| (0..5).map(move |l| (k, l)))
                .map(|(k, l)| (p[(k, l)] - m[(l, k)]).abs())
                .fold(0.0, f64::max);
            assert!(worst <= 1e-8 * scale, "{worst:e} of {scale:e}");
        }
        let zero = lateral_radiation(&q, &a, &b, omega, 0.0);
        let asym = (&zero.added_mass - zero.added_mass.transpose()).amax();
        assert!(asym <= 1e-12 * zero.added_mass.amax());
    }
}

/// Sway, yaw and roll against the Salvesen–Tuck–Faltinsen (1970) strip
/// formulas without transom terms, in closed form for cubic sectional data
/// (ξ = x − x0; the superscript 0 marks zero-speed values):
/// A26 = ∫ξa22 + (U/ω²)B22⁰, A62 = ∫ξa22 − (U/ω²)B22⁰, B26 = ∫ξb22 − U A22⁰,
/// A66 = ∫ξ²a22 + (U²/ω²)A22⁰, A46 = ∫ξa24 + (U/ω²)B24⁰, A44 = ∫a44.
/// Gauss 5-point quadrature is exact for these polynomials: 1e-10.
#[test]
fn sway_yaw_roll_reduce_to_stf() {
    let (s, q) = quadrature();
    let (a, b) = matrices(&q);
    let (omega, u) = (0.9, 6.0);
    let r = lateral_radiation(&q, &a, &b, omega, u);
    let int = |c: &[f64; 4], n: i32| -> f64 {
        // ∫ ξ^n c(x) dx with ξ = x − x0 (n ≤ 2).
        let x0 = s.x0;
        match n {
            0 => moment(c, 0, 0.0, 100.0),
            1 => moment(c, 1, 0.0, 100.0) - x0 * moment(c, 0, 0.0, 100.0),
            _ => {
                moment(c, 2, 0.0, 100.0) - 2.0 * x0 * moment(c, 1, 0.0, 100.0)
                    + x0 * x0 * moment(c, 0, 0.0, 100.0)
            }
        }
    };
    let w2 = omega * omega;
    let cases = [
        (r.added_mass[(0, 0)], int(&A22, 0)),
        (r.damping[(0, 0)], int(&B22, 0)),
        (r.added_mass[(0, 1)], int(&A22, 1) + u / w2 * int(&B22, 0)),
        (r.added_mass[(1, 0)], int(&A22, 1) - u / w2 * int(&B22, 0)),
        (r.damping[(0, 1)], int(&B22, 1) - u * int(&A22, 0)),
        (r.damping[(1, 0)], int(&B22, 1) + u * int(&A22, 0)),
        (
            r.added_mass[(1, 1)],
            int(&A22, 2) + u * u / w2 * int(&A22, 0),
        ),
        (r.damping[(1, 1)], int(&B22, 2) + u * u / w2 * int(&B22, 0)),
        (r.added_mass[(2, 2)], int(&A44, 0)),
        (r.added_mass[(0, 2)], int(&A24, 0)),
        (r.damping[(0, 2)], int(&B24, 0)),
        (r.added_mass[(2, 1)], int(&A24, 1) + u / w2 * int(&B24, 0)),
        (r.added_mass[(1, 2)], int(&A24, 1) - u / w2 * int(&B24, 0)),
        (r.damping[(2, 1)], int(&B24, 1) - u * int(&A24, 0)),
    ];
    for (i, (got, want)) in cases.iter().enumerate() {
        assert!(
            (got - want).abs() <= 1e-10 * want.abs().max(1.0),
            "case {i}: {got} vs {want}"
        );
    }
}

/// C_kl = ∫ c44 φ_k φ_l: rigid roll gets ∫ c44 dx, sway and yaw nothing
/// (no hydrostatic sway restoring); exact for a cubic c44 (1e-12).
#[test]
fn roll_restoring_integrals() {
    let (_, q) = quadrature();
    let c44: Vec<f64> = q.x.iter().map(|&x| eval(&A44, x)).collect();
    let c = roll_restoring(&q, &c44);
    let want = moment(&A44, 0, 0.0, 100.0);
    assert!((c[(2, 2)] - want).abs() <= 1e-12 * want);
    for k in 0..2 {
        for l in 0..5 {
            assert_eq!(c[(k, l)], 0.0);
        }
    }
    assert!((&c - c.transpose()).amax() <= 1e-12 * want);
}

/// E_k = ∫ [u_k + s u_k']ᵀ f dx for a uniform sectional sway force f₂ and
/// roll moment f₄: sway ∫f₂, yaw ∫ξ f₂ + s L f₂, roll ∫f₄ (exact).
#[test]
fn excitation_integrals() {
    let (s, q) = quadrature();
    let f = [Complex64::new(2.0, -1.0), Complex64::new(-0.5, 3.0)];
    let forces = vec![f; q.x.len()];
    let speed_factor = Complex64::new(0.0, -4.0);
    let e = generalized_excitation(&q, &forces, speed_factor);
    let l = 100.0;
    let xi = 0.5 * l * l - s.x0 * l;
    let close = |a: Complex64, b: Complex64| (a - b).norm() <= 1e-10 * b.norm();
    assert!(close(e[0], f[0] * l));
    assert!(close(e[1], f[0] * xi + speed_factor * f[0] * l));
    assert!(close(e[2], f[1] * l));
}

/// The Hermite-basis tensors (`strip::lateral::basis`, the route the model
/// uses) give the direct formula's A and B on the PCHIP-sampled sectional
/// data: the same sums regrouped, 1e-10 of the largest entry.
#[test]
fn hermite_basis_equals_the_direct_formula() {
    use springing::interpolation::{pchip_slopes, PchipSampler};
    use springing::strip::lateral::basis::LateralRadiationBasis;
    let (_, q) = quadrature();
    let knots: Vec<f64> = (0..=12).map(|i| 100.0 * i as f64 / 12.0).collect();
    let sampler = PchipSampler::new(knots.clone(), &q.x);
    let basis = LateralRadiationBasis::new(&q, &sampler);
    let at_knots = |c: &[f64; 4]| -> Vec<f64> {
        // A bump so that PCHIP is not exact: c(x) (1 + 0.3 sin(x/9)).
        knots
            .iter()
            .map(|&x| eval(c, x) * (1.0 + 0.3 * (x / 9.0).sin()))
            .collect()
    };
    let entries = |c: [&[f64; 4]; 3]| c.map(&at_knots);
    let (a, b) = (entries([&A22, &A24, &A44]), entries([&B22, &B24, &B44]));
    let slopes = |v: &[Vec<f64>; 3]| [0, 1, 2].map(|e| pchip_slopes(&knots, &v[e]));
    let (sa, sb) = (slopes(&a), slopes(&b));
    let sampled = |v: &[Vec<f64>; 3]| -> Vec<SwayRoll> {
        let s = [0, 1, 2].map(|e| sampler.sample(&v[e]));
        (0..q.x.len())
            .map(|i| [[s[0][i], s[1][i]], [s[1][i], s[2][i]]])
            .collect()
    };
    let (qa, qb) = (sampled(&a), sampled(&b));
    for (omega, speed) in [(0.6, 4.0), (1.9, -7.0)] {
        let direct = lateral_radiation(&q, &qa, &qb, omega, speed);
        let fast = basis.radiation(
            [0, 1, 2].map(|e| (a[e].as_slice(), sa[e].as_slice())),
            [0, 1, 2].map(|e| (b[e].as_slice(), sb[e].as_slice())),
            omega,
            speed,
        );
        for (x, y) in [
            (&fast.added_mass, &direct.added_mass),
            (&fast.damping, &direct.damping),
        ] {
            let worst = (x - y).amax();
            assert!(worst <= 1e-10 * y.amax(), "{worst:e} of {:e}", y.amax());
        }
    }
}
