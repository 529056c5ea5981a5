//! Tests of the lateral beam (`springing::beam::lateral`, docs/theory.md
//! §11): horizontal bending + Vlasov torsion with shear-centre mass
//! coupling, free–free. Each test names its reference: the exact transfer
//! matrix of [`super::lateral_reference`] (converged to ≈1e-9 or better, so
//! a difference is the finite-element error), the vertical Timoshenko
//! transfer matrix of [`super::reference`] (horizontal bending is the same
//! equation), closed forms, or an independent quadrature.

use super::lateral_reference::{natural_frequencies, Piece, Section, Subsystem};
use springing::beam::lateral::{LateralKind, LateralModes, LateralPointMass, LateralProperties};
use std::f64::consts::PI;

/// Shear-centre height of the test ships, m (an open section: below the keel).
const Z_S: f64 = -20.0;

/// Ship-like uniform section, L = 300 m: m = 2e5 kg/m, roll radius of
/// gyration 12 m, EI_z = 1e14 N m², kGA_y = 1.5e11 N, GJ = 1e12 N m²,
/// EI_w = 1e15 N m⁴, with offset `e` of the mass centre above the shear
/// centre. First torsion ≈ 2.0 rad/s, two-node horizontal ≈ 5.2 rad/s
/// (factor ≈ 2.6, so the coupling matters once e ≠ 0).
fn ship_section(e: f64, ei_w: f64) -> Section {
    Section {
        length: 300.0,
        m: 2.0e5,
        i_x: 2.0e5 * 144.0,
        i_z: 2.0e5 * 130.0,
        ei_z: 1.0e14,
        kga_y: 1.5e11,
        gj: 1.0e12,
        ei_w,
        e,
    }
}

/// Properties of uniform pieces (steps between them), shear centre at
/// `z_s` on every piece, mass centre at z_s + e.
fn properties(pieces: &[Section], z_s: f64) -> LateralProperties {
    let mut p = LateralProperties {
        x: vec![],
        mass_per_length: vec![],
        roll_inertia_per_length: vec![],
        yaw_rotary_inertia_per_length: vec![],
        horizontal_bending_stiffness: vec![],
        horizontal_shear_stiffness: vec![],
        torsional_stiffness: vec![],
        warping_stiffness: vec![],
        mass_centre_height: vec![],
        shear_centre_height: vec![],
        point_masses: vec![],
    };
    let mut x = 0.0;
    for s in pieces {
        for xe in [x, x + s.length] {
            p.x.push(xe);
            p.mass_per_length.push(s.m);
            p.roll_inertia_per_length.push(s.i_x);
            p.yaw_rotary_inertia_per_length.push(s.i_z);
            p.horizontal_bending_stiffness.push(s.ei_z);
            p.horizontal_shear_stiffness.push(s.kga_y);
            p.torsional_stiffness.push(s.gj);
            p.warping_stiffness.push(s.ei_w);
            p.mass_centre_height.push(z_s + s.e);
            p.shear_centre_height.push(z_s);
        }
        x += s.length;
    }
    p
}

fn solve(p: &LateralProperties, elements: usize, modes: usize) -> LateralModes {
    LateralModes::new(p, elements, modes).unwrap_or_else(|e| panic!("{e}"))
}

fn flexible(d: &LateralModes, keep: impl Fn(LateralKind) -> bool) -> Vec<f64> {
    d.modes()
        .iter()
        .filter(|m| m.kind.is_flexible() && keep(m.kind))
        .map(|m| m.natural_frequency)
        .collect()
}

fn max_relative_error(fe: &[f64], exact: &[f64]) -> f64 {
    assert!(exact.len() >= fe.len(), "{fe:?} vs {exact:?}");
    fe.iter()
        .zip(exact)
        .map(|(a, b)| ((a - b) / b).abs())
        .fold(0.0, f64::max)
}

fn is_horizontal(k: LateralKind) -> bool {
    matches!(k, LateralKind::Horizontal { .. })
}

fn is_torsional(k: LateralKind) -> bool {
    matches!(k, LateralKind::Torsional { .. })
}

/// Test 1. e = 0: horizontal bending decouples and is the Timoshenko beam
/// of docs/theory.md §2.1 with (m, I_z, EI_z, kGA_y). Reference: the
/// vertical beam's exact transfer matrix ([`super::reference`]) and the
/// bending block of the lateral one (they must agree to 1e-10). First 4
/// flexible bending modes, 120 elements, relative 1e-4 (acceptance).
#[test]
fn uniform_horizontal_bending_matches_exact_timoshenko() {
    let s = ship_section(0.0, 1.0e15);
    let d = solve(&properties(&[s], Z_S), 120, 14);
    let fe = flexible(&d, is_horizontal);
    assert!(fe.len() >= 4, "{:?}", d.modes());
    let fe = &fe[..4];
    let vertical = super::reference::natural_frequencies(
        &[super::reference::Piece::Uniform {
            length: s.length,
            m: s.m,
            iy: s.i_z,
            ei: s.ei_z,
            kga: s.kga_y,
        }],
        0.3 * fe[0],
        1.02 * fe[3],
        20_000,
    );
    let lateral = natural_frequencies(
        &[Piece::Uniform(s)],
        Subsystem::Bending,
        0.3 * fe[0],
        1.02 * fe[3],
        20_000,
    );
    let self_check = max_relative_error(&lateral, &vertical);
    let err = max_relative_error(fe, &vertical);
    eprintln!(
        "horizontal bending (e = 0), 120 elements, 4 modes: max rel. error {err:.2e}; \
         lateral vs vertical reference {self_check:.2e}; exact {vertical:.6?}"
    );
    assert!(self_check < 1e-10, "{self_check}");
    assert!(err < 1e-4, "{err}");
    // The node counts of the bending modes: 2, 3, 4, 5.
    let nodes: Vec<usize> = d
        .modes()
        .iter()
        .filter_map(|m| match m.kind {
            LateralKind::Horizontal { nodes } => Some(nodes),
            _ => None,
        })
        .take(4)
        .collect();
    assert_eq!(nodes, vec![2, 3, 4, 5]);
}

/// Test 2a. St Venant torsion (EI_w = 0), e = 0: ω_n = (nπ/L) √(GJ/i_x)
/// (closed form), first 4 torsional modes, relative 1e-4, for the ship
/// section (120 elements) and a dimensionless one (L = GJ = i_x = 1, 40
/// elements). Node counts n = 1, 2, 3, 4.
#[test]
fn st_venant_torsion_matches_the_closed_form() {
    for (s, elements) in [
        (ship_section(0.0, 0.0), 120),
        (
            Section {
                i_z: 0.01,
                ei_z: 50.0,
                kga_y: 400.0,
                ..super::lateral_reference::section(1.0)
            },
            40,
        ),
    ] {
        let d = solve(&properties(&[s], 0.0), elements, 10);
        let fe = flexible(&d, is_torsional);
        let exact: Vec<f64> = (1..=4)
            .map(|n| n as f64 * PI / s.length * (s.gj / s.i_x).sqrt())
            .collect();
        let err = max_relative_error(&fe[..4], &exact);
        eprintln!(
            "St Venant torsion, L = {}, {elements} elements: max rel. error {err:.2e}",
            s.length
        );
        assert!(err < 1e-4, "{err}: {fe:?} vs {exact:?}");
        let nodes: Vec<usize> = d
            .modes()
            .iter()
            .filter_map(|m| match m.kind {
                LateralKind::Torsional { nodes } => Some(nodes),
                _ => None,
            })
            .take(4)
            .collect();
        assert_eq!(nodes, vec![1, 2, 3, 4]);
    }
}

/// Test 2b. Vlasov torsion (EI_w = 1e15), e = 0: first 3 torsional modes vs
/// the torsion block of the exact transfer matrix, relative 1e-4, 120
/// elements; and warping raises every one of them above the St Venant
/// value (nπ/L)√(GJ/i_x).
#[test]
fn warping_torsion_matches_exact_and_stiffens() {
    let s = ship_section(0.0, 1.0e15);
    let d = solve(&properties(&[s], Z_S), 120, 10);
    let fe = flexible(&d, is_torsional);
    let exact = natural_frequencies(
        &[Piece::Uniform(s)],
        Subsystem::Torsion,
        0.3 * fe[0],
        1.02 * fe[2],
        20_000,
    );
    let err = max_relative_error(&fe[..3], &exact);
    eprintln!(
        "warping torsion, 120 elements, 3 modes: max rel. error {err:.2e}; exact {exact:.6?}"
    );
    assert!(err < 1e-4, "{err}");
    for (n, w) in exact.iter().take(3).enumerate() {
        let st_venant = (n + 1) as f64 * PI / s.length * (s.gj / s.i_x).sqrt();
        eprintln!(
            "  mode {}: warping raises ω by {:.2} %",
            n + 1,
            100.0 * (w / st_venant - 1.0)
        );
        assert!(*w > st_venant * 1.001, "{w} vs {st_venant}");
    }
}

/// Test 3. Offset shear centre, e = 8 m and e = 23 m (the latter: mass
/// centre 3 m above the waterline, shear centre 20 m below it), warping on: the first 6 flexible
/// modes vs the coupled exact transfer matrix, relative 1e-4, 120 elements.
/// Kinds: the lowest is torsional with 1 node, a horizontal 2-node mode is
/// present, and the coupling is real (some mode has between 5 % and 95 % of
/// its strain energy in bending) — asserted for e = 8 m; with e = 23 m all
/// of the first 6 modes store most of their strain energy in torsion
/// (twisting moves the offset mass centre sideways more cheaply than
/// bending), so they are all classified torsional, which is printed.
#[test]
fn coupled_modes_with_offset_shear_centre_match_exact() {
    for e in [8.0, 23.0] {
        let s = ship_section(e, 1.0e15);
        let d = solve(&properties(&[s], Z_S), 120, 6);
        let fe = flexible(&d, |_| true);
        let exact = natural_frequencies(
            &[Piece::Uniform(s)],
            Subsystem::Coupled,
            0.3 * fe[0],
            1.02 * fe[5],
            20_000,
        );
        let err = max_relative_error(&fe, &exact);
        let kinds: Vec<String> = d
            .modes()
            .iter()
            .skip(3)
            .map(|m| format!("{:?} ({:.2})", m.kind, m.bending_energy_fraction))
            .collect();
        eprintln!("coupled e = {e} m, 120 elements, 6 modes: max rel. error {err:.2e}; exact {exact:.5?}; kinds (bending energy fraction) {kinds:?}");
        assert!(err < 1e-4, "{err}");
        if e == 8.0 {
            let flex: Vec<_> = d.modes().iter().skip(3).collect();
            assert_eq!(flex[0].kind, LateralKind::Torsional { nodes: 1 });
            assert!(flex
                .iter()
                .any(|m| m.kind == LateralKind::Horizontal { nodes: 2 }));
            assert!(flex
                .iter()
                .any(|m| (0.05..0.95).contains(&m.bending_energy_fraction)));
        }
    }
}

/// Three pieces with steps in every property (e included): 30 %, 40 %, 30 %
/// of L = 300 m.
fn stepped_sections(ei_w: f64) -> Vec<Section> {
    let base = ship_section(0.0, ei_w);
    [(90.0, 0.8, 18.0), (120.0, 1.25, 25.0), (90.0, 0.6, 12.0)]
        .iter()
        .map(|&(length, f, e)| Section {
            length,
            m: base.m * f,
            i_x: base.i_x * f * 0.9,
            i_z: base.i_z * f,
            ei_z: base.ei_z * f * 1.1,
            kga_y: base.kga_y * f,
            gj: base.gj * f * f,
            ei_w: base.ei_w * f,
            e,
        })
        .collect()
}

/// Test 4. Stepped coupled beam (steps in m, i_x, I_z, EI_z, kGA_y, GJ,
/// EI_w and e at x = 90 and 210 m), warping on: first 6 flexible modes vs
/// the coupled exact transfer matrix, relative 1e-4, 120 elements. Also
/// with EI_w = 0 (the twist-rate DOFs split at the steps, where φ' jumps
/// with GJ): vs the 6-state St Venant transfer matrix, 1e-4.
#[test]
fn stepped_coupled_beam_matches_exact() {
    for ei_w in [1.0e15, 0.0] {
        let sections = stepped_sections(ei_w);
        let d = solve(&properties(&sections, Z_S), 120, 6);
        let fe = flexible(&d, |_| true);
        let pieces: Vec<Piece> = sections.iter().map(|s| Piece::Uniform(*s)).collect();
        let exact = natural_frequencies(
            &pieces,
            Subsystem::Coupled,
            0.3 * fe[0],
            1.02 * fe[5],
            20_000,
        );
        let err = max_relative_error(&fe, &exact);
        eprintln!(
            "stepped coupled, EI_w = {ei_w:e}, 120 elements, 6 modes: max rel. error {err:.2e}"
        );
        assert!(err < 1e-4, "{err}: {fe:?} vs {exact:?}");
    }
}

/// Test 4b. A point mass (5 % of the hull mass, centre 12 m above the shear
/// centre, with roll and yaw inertias) on the uniform coupled beam: first 6
/// modes vs the transfer matrix with its jump conditions, 1e-4.
#[test]
fn point_mass_on_the_coupled_beam_matches_exact() {
    let s = ship_section(15.0, 1.0e15);
    let (xp, mp) = (200.0, 0.05 * s.m * s.length);
    let (jx, jz) = (mp * 64.0, mp * 100.0);
    let mut p = properties(&[s], Z_S);
    p.point_masses.push(LateralPointMass {
        x: xp,
        mass: mp,
        height: Z_S + 12.0,
        roll_inertia: jx,
        yaw_inertia: jz,
    });
    let d = solve(&p, 120, 6);
    let fe = flexible(&d, |_| true);
    let pieces = [
        Piece::Uniform(Section { length: xp, ..s }),
        Piece::Point {
            mass: mp,
            offset: 12.0,
            roll_inertia: jx,
            yaw_inertia: jz,
        },
        Piece::Uniform(Section {
            length: s.length - xp,
            ..s
        }),
    ];
    let exact = natural_frequencies(
        &pieces,
        Subsystem::Coupled,
        0.3 * fe[0],
        1.02 * fe[5],
        20_000,
    );
    let err = max_relative_error(&fe, &exact);
    eprintln!("point mass on coupled beam, 120 elements, 6 modes: max rel. error {err:.2e}");
    assert!(err < 1e-4, "{err}");
}

/// A tapered, stepped, coupled ship with a varying shear-centre height and
/// two point masses (one on a station, one between).
fn tapered_ship() -> LateralProperties {
    let x = vec![0.0, 40.0, 150.0, 150.0, 260.0, 300.0];
    let scale = [0.3, 1.0, 1.0, 0.9, 0.8, 0.2];
    let f = |v: f64| scale.iter().map(|s| s * v).collect::<Vec<_>>();
    LateralProperties {
        x,
        mass_per_length: f(2.0e5),
        roll_inertia_per_length: f(3.0e7),
        yaw_rotary_inertia_per_length: f(2.5e7),
        horizontal_bending_stiffness: f(1.0e14),
        horizontal_shear_stiffness: f(1.5e11),
        torsional_stiffness: f(1.0e12),
        warping_stiffness: f(1.0e15),
        mass_centre_height: vec![4.0, 2.0, 1.0, 3.0, 2.0, 6.0],
        shear_centre_height: vec![-10.0, -18.0, -20.0, -20.0, -17.0, -8.0],
        point_masses: vec![
            LateralPointMass {
                x: 150.0,
                mass: 2.0e6,
                height: 5.0,
                roll_inertia: 1.0e8,
                yaw_inertia: 3.0e8,
            },
            LateralPointMass {
                x: 77.7,
                mass: 1.0e6,
                height: 10.0,
                roll_inertia: 5.0e7,
                yaw_inertia: 0.0,
            },
        ],
    }
}

/// Test 5. All modes (rigid included) of the tapered ship are M- and
/// K-orthogonal: |v_rᵀ M v_s| / √(a_rr a_ss) < 1e-9 and
/// |v_rᵀ K v_s| / (ω_max² √(a_rr a_ss)) < 1e-9 (inverse iteration converges
/// to 1e-13 in direction; 1e-9 leaves margin); the rigid modes have
/// ‖K v‖ ≤ 1e-12 ‖K‖‖v‖ (round-off) and Rayleigh quotients below
/// (1e-6 ω_first)²; the sway generalized mass is the total mass (exact
/// integral of m plus the point masses, 1e-12), k_rr = ω_r² a_rr, and the
/// generalized masses equal an independent Simpson quadrature of
/// ∫ [m (v − eφ)² + i_x φ² + I_z θ²] dx + point masses (1e-8).
#[test]
#[allow(clippy::needless_range_loop)]
fn all_modes_are_mass_and_stiffness_orthogonal() {
    let p = tapered_ship();
    let d = solve(&p, 150, 8);
    let n = d.modes().len();
    let a: Vec<f64> = (0..n).map(|r| d.mass_product(r, r)).collect();
    let w_max2 = d.modes()[n - 1].natural_frequency.powi(2);
    let (mut worst_m, mut worst_k) = (0.0_f64, 0.0_f64);
    for r in 0..n {
        for s in 0..n {
            if r != s {
                let norm = (a[r] * a[s]).sqrt();
                worst_m = worst_m.max((d.mass_product(r, s) / norm).abs());
                worst_k = worst_k.max((d.stiffness_product(r, s) / (norm * w_max2)).abs());
            }
        }
        let m = &d.modes()[r];
        assert!(
            (m.generalized_stiffness - m.natural_frequency.powi(2) * a[r]).abs()
                <= 1e-9 * m.generalized_stiffness.abs().max(1e-300)
        );
        if r >= 3 {
            let rayleigh = d.stiffness_product(r, r) / a[r];
            assert!((rayleigh.sqrt() / m.natural_frequency - 1.0).abs() < 1e-9);
        }
    }
    let k = d.stiffness_matrix();
    let k_norm = (0..k.order())
        .map(|i| k.get(i, i).abs())
        .fold(0.0, f64::max);
    for r in 0..3 {
        let v = &d.vectors()[r];
        let kv = k.mul_vec(v);
        let size = v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let res = kv.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        // vᵀKv against the sum of the magnitudes of its terms (round-off
        // scale): the rigid modes store no strain energy.
        let mut magnitude = 0.0;
        for i in 0..k.order() {
            for j in i.saturating_sub(k.bandwidth())..(i + k.bandwidth() + 1).min(k.order()) {
                magnitude += (v[i] * k.get(i, j) * v[j]).abs();
            }
        }
        let energy = d.stiffness_product(r, r).abs() / magnitude;
        eprintln!(
            "rigid mode {r}: max |K v| / (max K_ii max |v|) = {:.2e}, |vᵀKv| / Σ|v_i K_ij v_j| = {energy:.2e}",
            res / (k_norm * size)
        );
        assert!(res <= 1e-12 * k_norm * size, "rigid mode {r}");
        assert!(energy < 1e-12, "rigid mode {r}");
    }
    eprintln!("lateral orthogonality: worst mass {worst_m:.2e}, worst stiffness {worst_k:.2e}");
    assert!(worst_m < 1e-9 && worst_k < 1e-9);

    // Sway generalized mass = total mass (exact integral of linear m).
    let mut total: f64 =
        p.x.windows(2)
            .zip(p.mass_per_length.windows(2))
            .map(|(x, m)| 0.5 * (m[0] + m[1]) * (x[1] - x[0]))
            .sum();
    total += p.point_masses.iter().map(|q| q.mass).sum::<f64>();
    let rel = (d.modes()[0].generalized_mass - total).abs() / total;
    eprintln!("sway generalized mass vs total mass: {rel:.2e}");
    assert!(rel < 1e-12);
    assert!((d.total_mass() - total).abs() < 1e-12 * total);

    // Independent quadrature of the generalized masses.
    let lin = |xs: &[f64], vs: &[f64], x: f64, from_fwd: bool| -> f64 {
        for i in 0..xs.len() - 1 {
            let inside = if from_fwd {
                xs[i] <= x && x < xs[i + 1]
            } else {
                xs[i] < x && x <= xs[i + 1]
            };
            if inside {
                return vs[i] + (vs[i + 1] - vs[i]) * (x - xs[i]) / (xs[i + 1] - xs[i]);
            }
        }
        vs[vs.len() - 1]
    };
    for r in 0..n {
        let mut sum = 0.0;
        for w in p.x.windows(2) {
            if w[1] <= w[0] {
                continue;
            }
            let (x0, x1) = (w[0], w[1]);
            let intervals = 6000;
            let h = (x1 - x0) / intervals as f64;
            let xm = 0.5 * (x0 + x1);
            // Data of this piece: evaluate at the interior point's piece.
            let at = |v: &[f64], x: f64| lin(&p.x, v, x.clamp(x0 + 1e-9, x1 - 1e-9), x < xm);
            let mut piece = 0.0;
            for i in 0..=intervals {
                let x = x0 + i as f64 * h;
                let wgt = if i == 0 || i == intervals {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                let e = at(&p.mass_centre_height, x) - at(&p.shear_centre_height, x);
                let c = d.shear_centre_displacement_at(r, x) - e * d.twist_at(r, x);
                let (phi, th) = (d.twist_at(r, x), d.bending_rotation_at(r, x));
                piece += wgt
                    * (at(&p.mass_per_length, x) * c * c
                        + at(&p.roll_inertia_per_length, x) * phi * phi
                        + at(&p.yaw_rotary_inertia_per_length, x) * th * th);
            }
            sum += piece * h / 3.0;
        }
        for q in &p.point_masses {
            let zs = lin(&p.x, &p.shear_centre_height, q.x, true);
            let phi = d.twist_at(r, q.x);
            let c = d.shear_centre_displacement_at(r, q.x) - (q.height - zs) * phi;
            let th = d.bending_rotation_at(r, q.x);
            sum += q.mass * c * c + q.roll_inertia * phi * phi + q.yaw_inertia * th * th;
        }
        let rel = (sum - a[r]).abs() / a[r];
        assert!(rel < 1e-8, "mode {r}: quadrature {sum} vs {}", a[r]);
    }
}

/// Test 5b. The rigid modes are what the module doc says: sway v = 1, yaw
/// v = (x − x_G)/(x_F − x_G) with θ constant, roll φ = 1 about the axis at
/// z_s + ē + κ(x − x_G) with ē = ∫ m e / m_tot (here z_s constant, so the
/// axis passes through the centre of mass z_G; 1e-10) — the lateral
/// displacement of a point on that axis vanishes.
#[test]
fn rigid_roll_is_about_an_axis_through_the_centre_of_mass() {
    let sections = stepped_sections(1.0e15);
    let d = solve(&properties(&sections, Z_S), 60, 2);
    let (mut me, mut m) = (0.0, 0.0);
    for s in &sections {
        me += s.m * s.length * s.e;
        m += s.m * s.length;
    }
    let z_g = Z_S + me / m;
    let rel = (Z_S + d.roll_axis_offset() - z_g).abs() / z_g.abs();
    eprintln!(
        "roll axis height {:.6} m vs centre of mass {z_g:.6} m; κ = {:.3e}",
        Z_S + d.roll_axis_offset(),
        d.roll_axis_slope()
    );
    assert!(rel < 1e-10, "{rel}");
    for x in [0.0, 45.0, 150.0, 299.0] {
        let z_axis = Z_S + d.roll_axis_offset() + d.roll_axis_slope() * (x - d.x_g());
        assert!(d.lateral_displacement_at(2, x, z_axis).abs() < 1e-10);
        assert!((d.twist_at(2, x) - 1.0).abs() < 1e-14);
        assert!((d.shear_centre_displacement_at(0, x) - 1.0).abs() < 1e-14);
    }
    assert!((d.shear_centre_displacement_at(1, 300.0) - 1.0).abs() < 1e-12);
    assert_eq!(
        d.modes()[..3]
            .iter()
            .map(|m| m.kind.label())
            .collect::<Vec<_>>(),
        vec!["sway", "yaw", "roll"]
    );
}

/// Test 6. Modal loads of the coupled stepped ship with a point mass.
/// (a) Free ends: |M_z|, |Q_y|, |T|, |B_w| at both ends below 1e-6 of the
/// largest nodal value of each (element equilibrium leaves only the
/// eigen-solver's residual, measured ≈1e-11). (b) Equilibrium at cuts (a
/// node and two points inside elements): Q_y(x) = −ω² ∫ m (v − eφ) dx,
/// T(x) = ω² ∫ [m e (v − eφ) − i_x φ] dx, M_z(x) = ∫ (Q_y + ω² I_z θ) dx
/// from the aft end (point masses aft of the cut included), by composite
/// Simpson on the interpolated mode, relative to the largest nodal value
/// 1e-3 (acceptance; measured ≈1e-9). (c) Normalisation: v(x_F) = 1 for
/// horizontal, φ(x_F) = 1 for torsional modes.
#[test]
fn modal_loads_vanish_at_free_ends_and_satisfy_equilibrium() {
    let sections = stepped_sections(1.0e15);
    let mut p = properties(&sections, Z_S);
    let point = LateralPointMass {
        x: 120.0,
        mass: 3.0e6,
        height: Z_S + 15.0,
        roll_inertia: 2.0e8,
        yaw_inertia: 4.0e8,
    };
    p.point_masses.push(point);
    let d = solve(&p, 120, 6);
    let nodes = d.beam().mesh.nodes().to_vec();
    let last = nodes.len() - 1;
    let mut worst_end = 0.0_f64;
    let mut worst_eq = 0.0_f64;
    for r in 3..d.modes().len() {
        let mode = &d.modes()[r];
        let loads = d.nodal_loads(r);
        let big = |f: &dyn Fn(&springing::beam::lateral::LateralLoads) -> f64| {
            loads.iter().map(|l| f(l).abs()).fold(0.0, f64::max)
        };
        let getters: [&dyn Fn(&springing::beam::lateral::LateralLoads) -> f64; 4] = [
            &|l| l.horizontal_moment,
            &|l| l.horizontal_shear,
            &|l| l.torsional_moment,
            &|l| l.bimoment,
        ];
        for g in getters {
            let scale = big(g);
            for end in [0, last] {
                worst_end = worst_end.max(g(&loads[end]).abs() / scale);
            }
        }
        // Normalisation.
        match mode.kind {
            LateralKind::Horizontal { .. } => {
                assert!((d.shear_centre_displacement_at(r, 300.0) - 1.0).abs() < 1e-12)
            }
            LateralKind::Torsional { .. } => assert!((d.twist_at(r, 300.0) - 1.0).abs() < 1e-12),
            _ => unreachable!(),
        }
        // Equilibrium at cuts.
        let lambda = mode.natural_frequency.powi(2);
        let data = |x: f64| {
            let s = if x < 90.0 {
                &sections[0]
            } else if x < 210.0 {
                &sections[1]
            } else {
                &sections[2]
            };
            *s
        };
        for cut in [
            nodes[40],
            0.5 * (nodes[70] + nodes[71]),
            nodes[100] + 0.3 * (nodes[101] - nodes[100]),
        ] {
            let (mut q, mut t, mut mz) = (0.0, 0.0, 0.0);
            // Simpson on each step-free interval [a, b] aft of the cut.
            let mut breaks = vec![0.0, 90.0, 210.0, cut];
            breaks.retain(|&b| b <= cut);
            breaks.sort_by(f64::total_cmp);
            for w in breaks.windows(2) {
                let (a, b) = (w[0], w[1]);
                let n = 4000;
                let h = (b - a) / n as f64;
                for i in 0..=n {
                    let x = (a + i as f64 * h).clamp(a + 1e-9, b - 1e-9);
                    let wt = h / 3.0
                        * if i == 0 || i == n {
                            1.0
                        } else if i % 2 == 1 {
                            4.0
                        } else {
                            2.0
                        };
                    let s = data(x);
                    let phi = d.twist_at(r, x);
                    let c = d.shear_centre_displacement_at(r, x) - s.e * phi;
                    let th = d.bending_rotation_at(r, x);
                    q += -wt * lambda * s.m * c;
                    t += wt * lambda * (s.m * s.e * c - s.i_x * phi);
                    // M_z(cut) = ∫ (Q_y + λ I_z θ) = λ ∫ [I_z θ − (cut − x) m c].
                    mz += wt * lambda * (s.i_z * th - (cut - x) * s.m * c);
                }
            }
            if point.x < cut {
                let e_p = point.height - Z_S;
                let phi = d.twist_at(r, point.x);
                let c = d.shear_centre_displacement_at(r, point.x) - e_p * phi;
                q += -lambda * point.mass * c;
                t += lambda * (point.mass * e_p * c - point.roll_inertia * phi);
                mz += lambda
                    * (point.yaw_inertia * d.bending_rotation_at(r, point.x)
                        - (cut - point.x) * point.mass * c);
            }
            let l = d.modal_loads_at(r, cut);
            for (fe, ex, g) in [
                (l.horizontal_shear, q, getters[1]),
                (l.torsional_moment, t, getters[2]),
                (l.horizontal_moment, mz, getters[0]),
            ] {
                worst_eq = worst_eq.max((fe - ex).abs() / big(g));
            }
        }
    }
    eprintln!("lateral modal loads: free ends ≤ {worst_end:.2e}, equilibrium at cuts ≤ {worst_eq:.2e} (relative to the largest value)");
    assert!(worst_end < 1e-6, "{worst_end}");
    assert!(worst_eq < 1e-3, "{worst_eq}");
}

/// Test 7. Convergence against the coupled exact transfer matrix (uniform
/// ship section, e = 23 m): the error of each of the first 3 flexible modes
/// falls monotonically with 8, 16, 32, 64 elements, with an observed
/// order ≥ 3 (h⁴ expected for the cubic Hermite twist and the locking-free
/// bending element) while above 1e-10.
#[test]
#[allow(clippy::needless_range_loop)]
fn coupled_frequencies_converge_with_elements() {
    let s = ship_section(23.0, 1.0e15);
    let p = properties(&[s], Z_S);
    let reference = solve(&p, 64, 3);
    let top = reference.modes()[5].natural_frequency;
    let exact = natural_frequencies(
        &[Piece::Uniform(s)],
        Subsystem::Coupled,
        0.3 * reference.modes()[3].natural_frequency,
        1.05 * top,
        20_000,
    );
    let counts = [8usize, 16, 32, 64];
    let errors: Vec<Vec<f64>> = counts
        .iter()
        .map(|&n| {
            let fe = flexible(&solve(&p, n, 3), |_| true);
            (0..3)
                .map(|k| ((fe[k] - exact[k]) / exact[k]).abs())
                .collect()
        })
        .collect();
    for k in 0..3 {
        let mut line = format!("coupled mode {}: errors", k + 1);
        for (i, n) in counts.iter().enumerate() {
            line += &format!(" {n}:{:.2e}", errors[i][k]);
        }
        line += "; orders";
        for i in 1..counts.len() {
            let order = (errors[i - 1][k] / errors[i][k]).log2();
            line += &format!(" {order:.2}");
            if errors[i][k] > 1e-10 {
                assert!(errors[i][k] < errors[i - 1][k], "mode {k} not decreasing");
                assert!(order >= 3.0, "mode {k}: order {order}");
            }
        }
        eprintln!("{line}");
    }
}

/// Invalid input is refused with the field named, not a panic.
#[test]
fn invalid_properties_are_refused() {
    let mut p = properties(&[ship_section(0.0, 0.0)], Z_S);
    p.torsional_stiffness[1] = 0.0;
    let err = LateralModes::new(&p, 20, 2).unwrap_err().to_string();
    assert!(err.contains("torsional_stiffness[1]"), "{err}");
    let p = properties(&[ship_section(0.0, 0.0)], Z_S);
    assert!(LateralModes::new(&p, 2, 1000).is_err());
}
