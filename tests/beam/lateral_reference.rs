//! Independent exact reference for the free–free lateral beam (horizontal
//! bending + Vlasov torsion, coupled through the mass offset e = z_g − z_s)
//! made of uniform pieces and point masses: the transfer-matrix method.
//! Nothing here uses the finite elements of `springing::beam::lateral`.
//!
//! **Derivation.** From the energies of docs/theory.md §11
//! (`src/beam/lateral/mod.rs`),
//!
//! ```text
//! U = ½∫ [EI_z θ'² + kGA_y (v' − θ)² + GJ φ'² + EI_w φ''²] dx
//! T = ½∫ [m (v̇ − e φ̇)² + i_x φ̇² + I_z θ̇²] dx,
//! ```
//!
//! Hamilton's principle gives, term by term (δv, δθ, δφ):
//!
//! ```text
//! m (v̈ − e φ̈) − (kGA_y (v' − θ))'                 = 0
//! I_z θ̈ − (EI_z θ')' − kGA_y (v' − θ)                = 0
//! −m e (v̈ − e φ̈) + i_x φ̈ − (GJ φ')' + (EI_w φ'')''  = 0
//! ```
//!
//! with the boundary terms [Q δv + M_b δθ + T δφ − B δφ'] where
//! Q = kGA_y (v' − θ), M_b = EI_z θ', T = GJ φ' − (EI_w φ'')' and
//! B = −EI_w φ''. At frequency ω (λ = ω², ∂²/∂t² → −λ) this is, on a
//! uniform piece, the constant-coefficient first-order system for the state
//! y = (v, θ, M_b, Q, φ, φ', B, T):
//!
//! ```text
//! v'  = θ + Q / kGA_y          φ'  = φ'
//! θ'  = M_b / EI_z             φ'' = −B / EI_w
//! M_b' = −Q − λ I_z θ          B'  = T − GJ φ'
//! Q'  = −λ m (v − e φ)         T'  = λ m e (v − e φ) − λ i_x φ
//! ```
//!
//! With EI_w = 0 (St Venant torsion) the warping pair drops out: the state
//! is (v, θ, M_b, Q, φ, T) with φ' = T/GJ. A point mass M_p at height offset
//! e_p above the shear centre, with roll and yaw inertias J_x, J_z about its
//! own centre, makes Q jump by −λ M_p (v − e_p φ), M_b by −λ J_z θ and T by
//! λ M_p e_p (v − e_p φ) − λ J_x φ.
//!
//! **Solution.** The transfer matrix of a uniform piece is exp(A h), here in
//! dimensionless variables (x by L, v by L, M_b and T by EI₀/L, Q by EI₀/L²,
//! φ' by 1/L, B by EI₀) by scaling and squaring (‖A h‖/2^s ≤ 1/4) with a
//! 30-term Taylor series (truncation far below 1e-16). Free ends: the force
//! rows (M_b, Q, B, T) vanish at both ends, so with the free kinematic
//! state (v, θ, φ, φ') at x = 0 the natural frequencies are the roots of the
//! 4×4 determinant (3×3 without warping) of the force rows of the total
//! transfer matrix against the kinematic columns. The roots are bracketed by
//! sign changes on a fine ω grid and bisected to the last bit (bracket
//! width ≈1e-16 relative). Checks of the reference itself: the closed-form
//! St Venant roots to 1e-12 and the free–free Euler–Bernoulli roots (also
//! as pure warping torsion) to 1e-8, the 8-digit table's accuracy (test
//! below); the bending block agrees with the vertical Timoshenko reference
//! of [`super::reference`] to 2e-14 (`lateral.rs`, test 1). When e = 0 the system is block-diagonal and [`Subsystem`]
//! selects the bending or the torsion block alone.

/// A piece of the beam, aft to forward.
#[derive(Clone, Copy, Debug)]
pub enum Piece {
    /// Uniform segment.
    Uniform(Section),
    /// Point mass (mass, e_p = height − z_s, J_x, J_z).
    Point {
        mass: f64,
        offset: f64,
        roll_inertia: f64,
        yaw_inertia: f64,
    },
}

/// Sectional data of a uniform segment.
#[derive(Clone, Copy, Debug)]
pub struct Section {
    pub length: f64,
    pub m: f64,
    pub i_x: f64,
    pub i_z: f64,
    pub ei_z: f64,
    pub kga_y: f64,
    pub gj: f64,
    pub ei_w: f64,
    /// e = z_g − z_s.
    pub e: f64,
}

/// Which equations (the blocks decouple when e = 0 everywhere).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Subsystem {
    /// Coupled bending and torsion.
    Coupled,
    /// Horizontal bending alone (requires e = 0).
    Bending,
    /// Torsion alone (requires e = 0).
    Torsion,
}

type Mat = Vec<Vec<f64>>;

fn identity(n: usize) -> Mat {
    (0..n)
        .map(|i| (0..n).map(|j| f64::from(i == j)).collect())
        .collect()
}

fn mul(a: &Mat, b: &Mat) -> Mat {
    let n = a.len();
    let mut c = vec![vec![0.0; n]; n];
    for i in 0..n {
        for k in 0..n {
            if a[i][k] != 0.0 {
                for j in 0..n {
                    c[i][j] += a[i][k] * b[k][j];
                }
            }
        }
    }
    c
}

fn expm(a: &Mat) -> Mat {
    let n = a.len();
    let norm = a
        .iter()
        .map(|r| r.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    let mut s = 0;
    while norm / 2f64.powi(s) > 0.25 {
        s += 1;
    }
    let scale = 2f64.powi(-s);
    let b: Mat = a
        .iter()
        .map(|r| r.iter().map(|v| v * scale).collect())
        .collect();
    let mut result = identity(n);
    let mut term = identity(n);
    for k in 1..30 {
        term = mul(&term, &b);
        term.iter_mut().flatten().for_each(|v| *v /= k as f64);
        for i in 0..n {
            for j in 0..n {
                result[i][j] += term[i][j];
            }
        }
    }
    for _ in 0..s {
        result = mul(&result, &result);
    }
    result
}

/// Determinant by Gaussian elimination with partial pivoting.
fn determinant(mut a: Mat) -> f64 {
    let n = a.len();
    let mut det = 1.0;
    for c in 0..n {
        let p = (c..n)
            .max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))
            .unwrap();
        if a[p][c] == 0.0 {
            return 0.0;
        }
        if p != c {
            a.swap(p, c);
            det = -det;
        }
        det *= a[c][c];
        let pivot_row = a[c].clone();
        for row in a.iter_mut().skip(c + 1) {
            let f = row[c] / pivot_row[c];
            row.iter_mut()
                .zip(&pivot_row)
                .skip(c)
                .for_each(|(x, p)| *x -= f * p);
        }
    }
    det
}

/// The model: the full state's layout, its scales and the retained indices.
struct Model {
    warping: bool,
    l: f64,
    e0: f64,
    /// Retained state indices (into the full state of this warping kind).
    keep: Vec<usize>,
    /// Kinematic (free at x = 0) and force (zero at both ends) indices,
    /// positions within `keep`.
    kinematic: Vec<usize>,
    force: Vec<usize>,
}

// Full-state indices.
const V: usize = 0;
const TH: usize = 1;
const MB: usize = 2;
const Q: usize = 3;
const PHI: usize = 4;
// With warping: 5 = φ', 6 = B, 7 = T; without: 5 = T.

impl Model {
    fn new(pieces: &[Piece], subsystem: Subsystem) -> Model {
        let sections: Vec<&Section> = pieces
            .iter()
            .filter_map(|p| match p {
                Piece::Uniform(s) => Some(s),
                Piece::Point { .. } => None,
            })
            .collect();
        let warping = sections[0].ei_w > 0.0;
        assert!(
            sections.iter().all(|s| (s.ei_w > 0.0) == warping),
            "the reference needs warping on all pieces or on none"
        );
        if subsystem != Subsystem::Coupled {
            assert!(
                sections.iter().all(|s| s.e == 0.0)
                    && pieces.iter().all(|p| match p {
                        Piece::Point { offset, .. } => *offset == 0.0,
                        _ => true,
                    }),
                "a subsystem needs e = 0"
            );
        }
        let l = sections.iter().map(|s| s.length).sum();
        let e0 = sections[0].ei_z;
        let full: Vec<usize> = (0..if warping { 8 } else { 6 }).collect();
        let torsion: Vec<usize> = full[4..].to_vec();
        let keep = match subsystem {
            Subsystem::Coupled => full,
            Subsystem::Bending => vec![V, TH, MB, Q],
            Subsystem::Torsion => torsion,
        };
        let kin_full: Vec<usize> = if warping {
            vec![V, TH, PHI, 5]
        } else {
            vec![V, TH, PHI]
        };
        let force_full: Vec<usize> = if warping {
            vec![MB, Q, 6, 7]
        } else {
            vec![MB, Q, 5]
        };
        let pos = |list: &[usize]| -> Vec<usize> {
            list.iter()
                .filter_map(|i| keep.iter().position(|k| k == i))
                .collect()
        };
        Model {
            warping,
            l,
            e0,
            kinematic: pos(&kin_full),
            force: pos(&force_full),
            keep,
        }
    }

    /// Scale of each full-state component (y = D ŷ).
    fn scales(&self) -> Vec<f64> {
        let (l, e0) = (self.l, self.e0);
        if self.warping {
            vec![l, 1.0, e0 / l, e0 / (l * l), 1.0, 1.0 / l, e0, e0 / l]
        } else {
            vec![l, 1.0, e0 / l, e0 / (l * l), 1.0, e0 / l]
        }
    }

    /// dy/dx = A y of a uniform piece at λ (full state, SI).
    fn system(&self, s: &Section, lambda: f64) -> Mat {
        let n = if self.warping { 8 } else { 6 };
        let t = n - 1;
        let mut a = vec![vec![0.0; n]; n];
        a[V][TH] = 1.0;
        a[V][Q] = 1.0 / s.kga_y;
        a[TH][MB] = 1.0 / s.ei_z;
        a[MB][Q] = -1.0;
        a[MB][TH] = -lambda * s.i_z;
        a[Q][V] = -lambda * s.m;
        a[Q][PHI] = lambda * s.m * s.e;
        a[t][V] = lambda * s.m * s.e;
        a[t][PHI] = -lambda * (s.m * s.e * s.e + s.i_x);
        if self.warping {
            a[PHI][5] = 1.0;
            a[5][6] = -1.0 / s.ei_w;
            a[6][7] = 1.0;
            a[6][5] = -s.gj;
        } else {
            a[PHI][5] = 1.0 / s.gj;
        }
        a
    }

    /// Jump matrix of a point mass (full state).
    fn point(&self, mass: f64, e: f64, jx: f64, jz: f64, lambda: f64) -> Mat {
        let n = if self.warping { 8 } else { 6 };
        let t = n - 1;
        let mut p = identity(n);
        p[Q][V] -= lambda * mass;
        p[Q][PHI] += lambda * mass * e;
        p[MB][TH] -= lambda * jz;
        p[t][V] += lambda * mass * e;
        p[t][PHI] -= lambda * (mass * e * e + jx);
        p
    }

    /// Restriction to the retained states, made dimensionless.
    fn reduce(&self, a: &Mat, per_length: bool) -> Mat {
        let d = self.scales();
        let f = if per_length { self.l } else { 1.0 };
        self.keep
            .iter()
            .map(|&i| {
                self.keep
                    .iter()
                    .map(|&j| f * a[i][j] * d[j] / d[i])
                    .collect()
            })
            .collect()
    }

    fn total(&self, pieces: &[Piece], omega: f64) -> Mat {
        let lambda = omega * omega;
        let mut t = identity(self.keep.len());
        for p in pieces {
            let step = match *p {
                Piece::Uniform(s) => {
                    let mut a = self.reduce(&self.system(&s, lambda), true);
                    let h = s.length / self.l;
                    a.iter_mut().flatten().for_each(|v| *v *= h);
                    expm(&a)
                }
                Piece::Point {
                    mass,
                    offset,
                    roll_inertia,
                    yaw_inertia,
                } => self.reduce(
                    &self.point(mass, offset, roll_inertia, yaw_inertia, lambda),
                    false,
                ),
            };
            t = mul(&step, &t);
        }
        t
    }

    fn boundary_determinant(&self, pieces: &[Piece], omega: f64) -> f64 {
        let t = self.total(pieces, omega);
        let block: Mat = self
            .force
            .iter()
            .map(|&i| self.kinematic.iter().map(|&j| t[i][j]).collect())
            .collect();
        determinant(block)
    }
}

/// All natural frequencies in (omega_min, omega_max), by a scan of `points`
/// samples and bisection.
pub fn natural_frequencies(
    pieces: &[Piece],
    subsystem: Subsystem,
    omega_min: f64,
    omega_max: f64,
    points: usize,
) -> Vec<f64> {
    let model = Model::new(pieces, subsystem);
    let det = |w: f64| model.boundary_determinant(pieces, w);
    let mut roots = Vec::new();
    let step = (omega_max - omega_min) / points as f64;
    let mut a = omega_min;
    let mut da = det(a);
    for i in 1..=points {
        let b = omega_min + step * i as f64;
        let db = det(b);
        if da == 0.0 || (da > 0.0) != (db > 0.0) {
            let (mut lo, mut hi, mut dlo) = (a, b, da);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                let dm = det(mid);
                if (dm > 0.0) == (dlo > 0.0) {
                    lo = mid;
                    dlo = dm;
                } else {
                    hi = mid;
                }
            }
            roots.push(0.5 * (lo + hi));
        }
        a = b;
        da = db;
    }
    roots
}

/// A uniform section with e = 0.
pub fn section(length: f64) -> Section {
    Section {
        length,
        m: 1.0,
        i_x: 1.0,
        i_z: 0.0,
        ei_z: 1.0,
        kga_y: 1.0,
        gj: 1.0,
        ei_w: 0.0,
        e: 0.0,
    }
}

#[test]
fn the_reference_reproduces_closed_forms() {
    // Torsion without warping, dimensionless: ω_n = nπ/L √(GJ/i_x).
    let s = Section {
        gj: 2.0,
        i_x: 0.5,
        ..section(1.0)
    };
    let roots = natural_frequencies(&[Piece::Uniform(s)], Subsystem::Torsion, 0.1, 40.0, 4000);
    for (n, r) in roots.iter().enumerate() {
        let exact = (n + 1) as f64 * std::f64::consts::PI * 2.0;
        assert!(((r - exact) / exact).abs() < 1e-12, "{r} vs {exact}");
    }
    assert_eq!(roots.len(), 6);
    // Euler–Bernoulli bending (kGA → ∞): β_n L = 4.7300408, 7.8532046.
    let b = Section {
        kga_y: 1e12,
        ..section(1.0)
    };
    let roots = natural_frequencies(&[Piece::Uniform(b)], Subsystem::Bending, 1.0, 70.0, 4000);
    for (r, bl) in roots.iter().zip([4.730_040_745_f64, 7.853_204_624]) {
        let exact = bl * bl;
        assert!(((r - exact) / exact).abs() < 1e-8, "{r} vs {exact}");
    }
    // Pure warping torsion (GJ → 0) has the free–free beam roots too:
    // i_x ω² = EI_w β⁴.
    let w = Section {
        gj: 1e-12,
        ei_w: 1.0,
        ..section(1.0)
    };
    let roots = natural_frequencies(&[Piece::Uniform(w)], Subsystem::Torsion, 1.0, 70.0, 4000);
    // The first root of the warping problem is rigid-like only if GJ = 0;
    // with GJ = 1e-12 the lowest root is ≈ √(1e-12 · 12/L²)… below 1.0.
    for (r, bl) in roots.iter().zip([4.730_040_745_f64, 7.853_204_624]) {
        let exact = bl * bl;
        assert!(((r - exact) / exact).abs() < 1e-8, "{r} vs {exact}");
    }
}
