//! The validation cases of `springing validate` (issue 6): each compares an
//! engine result with stored reference data (under `tests/data/`, embedded
//! at compile time, each file citing its source), an analytic solution, or
//! an independent second method of the engine, with a stated tolerance.
//! Pure data: the report stage ([`crate::report::validation`]) renders it;
//! `tests/validation` runs the same cases.
//!
//! Cases that need data this workplace could not retrieve (published 2-D
//! tables of semicircles and rectangles, Wigley-hull model experiments) are
//! listed as not run, with the reason, instead of being faked.

use crate::assessment::Assessment;
use crate::beam::DryModes;
use crate::error::Error;
use crate::sections::conformal::{ConformalMap, SectionMap};
use crate::sections::diffraction::beam_sea_heave_excitation;
use crate::sections::geometry::SectionShape;
use crate::sections::lewis::LewisForm;
use crate::sections::multipole::heave_multipole;
use crate::sections::radiation::Frequency;
use crate::sections::solver::SectionSolver;
use crate::ship::Ship;
use crate::water::Water;
use std::path::Path;

/// Free-free beam roots β_n L (Blevins 1979, Table 8-1).
const BEAM_ROOTS: &str = include_str!("../tests/data/free_free_beam_roots.csv");
/// Heave added mass of rectangles in unbounded fluid (DNV-RP-C205, Table A-1).
const RECTANGLE_ADDED_MASS: &str =
    include_str!("../tests/data/rectangle_added_mass_infinite_frequency.csv");
/// Vugts' (1968) measurements on a heaving semicircular cylinder.
const SEMICIRCLE_MEASURED: &str = include_str!("../tests/data/semicircle_heave_vugts1968.csv");
/// The measured springing frequency of the Stewart J. Cort.
const SPRINGING_MEASURED: &str = include_str!("../tests/data/springing_frequency_measured.csv");

/// One compared quantity.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// What is compared.
    pub quantity: String,
    /// Engine value.
    pub engine: f64,
    /// Reference value.
    pub reference: f64,
    /// Error measure (relative unless the case says otherwise).
    pub error: f64,
    /// Tolerance on `error`.
    pub tolerance: f64,
}

impl Row {
    /// Whether the row passes.
    pub fn pass(&self) -> bool {
        self.error.is_finite() && self.error <= self.tolerance
    }
}

/// The (x, y) points of a curve.
type Points = Vec<(f64, f64)>;

/// A curve of an overlay plot.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// Legend.
    pub label: String,
    /// Points.
    pub points: Points,
    /// What the curve is (how it is drawn).
    pub kind: CurveKind,
}

impl Curve {
    /// A curve computed by the engine.
    pub fn engine(label: &str, points: Points) -> Curve {
        Curve {
            label: label.into(),
            points,
            kind: CurveKind::Engine,
        }
    }

    /// A reference solution or table.
    pub fn reference(label: &str, points: Points) -> Curve {
        Curve {
            label: label.into(),
            points,
            kind: CurveKind::Reference,
        }
    }

    /// Measured points.
    pub fn measured(label: &str, points: Points) -> Curve {
        Curve {
            label: label.into(),
            points,
            kind: CurveKind::Measured,
        }
    }
}

/// What a curve of an overlay shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CurveKind {
    /// Computed by the engine (solid line).
    Engine,
    /// A reference solution or table (dashed line).
    Reference,
    /// Measurements (markers, unjoined).
    Measured,
}

/// An overlay plot: engine against reference.
#[derive(Debug, Clone, PartialEq)]
pub struct Overlay {
    /// Title.
    pub title: String,
    /// x label with unit.
    pub x_label: String,
    /// y label with unit.
    pub y_label: String,
    /// Curves.
    pub curves: Vec<Curve>,
}

/// One validation case.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// Short identifier (file names).
    pub id: String,
    /// Title.
    pub title: String,
    /// What is compared and how, in a sentence or two.
    pub what: String,
    /// Where the reference comes from.
    pub source: String,
    /// Why the tolerance is what it is.
    pub tolerance_reason: String,
    /// The comparisons.
    pub rows: Vec<Row>,
    /// Plots.
    pub overlays: Vec<Overlay>,
}

impl Case {
    /// Whether every row passes.
    pub fn pass(&self) -> bool {
        self.rows.iter().all(Row::pass)
    }
}

/// A case that could not be run here, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct Missing {
    /// Title.
    pub title: String,
    /// Why it is not run.
    pub reason: String,
}

/// Every case.
#[derive(Debug, Clone, PartialEq)]
pub struct Validation {
    /// Cases run.
    pub cases: Vec<Case>,
    /// Cases not run.
    pub missing: Vec<Missing>,
}

/// The `file` of errors about the built-in validation inputs.
const BUILT_IN: &str = "validation (built in)";

/// A shape or map of a validation case that could not be fitted.
fn not_a_map(file: impl Into<std::path::PathBuf>, what: &str, value: f64) -> crate::InputError {
    crate::InputError::Invalid {
        file: file.into(),
        errors: vec![crate::FieldError::new(what, value, "a valid conformal map")],
    }
}

fn csv_rows(text: &str) -> Vec<Vec<String>> {
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .skip(1)
        .map(|l| l.split(',').map(|s| s.trim().to_string()).collect())
        .collect()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Free-free uniform beam (Euler–Bernoulli limit: kGA → ∞, I_y = 0).
fn beam_case() -> Result<Case, Error> {
    let text = "[ship]\nname = \"uniform beam\"\nlength_pp = 100.0\nwater_density = 1000.0\n\n\
        [structure]\nx = [0.0, 100.0]\nmass_per_length = [25000.0, 25000.0]\n\
        rotary_inertia_per_length = [0.0, 0.0]\nbending_stiffness = [2.0e11, 2.0e11]\n\
        shear_stiffness = [1.0e22, 1.0e22]\n\n[analysis]\nelements = 100\nflexible_modes = 5\n";
    let ship = Ship::from_toml(text, Path::new("uniform-beam (built in)"))?;
    let modes = DryModes::new(&ship.structure, &ship.analysis)?;
    let scale = (2.0e11_f64 / (25000.0 * 100f64.powi(4))).sqrt();
    let mut rows = Vec::new();
    let mut engine = Vec::new();
    let mut exact = Vec::new();
    for r in csv_rows(BEAM_ROOTS) {
        let (n, bl): (usize, f64) = (r[0].parse().unwrap_or(0), r[1].parse().unwrap_or(f64::NAN));
        let w = bl * bl * scale;
        let got = modes.modes[n + 1].omega;
        rows.push(Row {
            quantity: format!("ω of the {}-node mode, rad/s", n + 1),
            engine: got,
            reference: w,
            error: rel(got, w),
            tolerance: 1e-4,
        });
        engine.push(((n + 1) as f64, got));
        exact.push(((n + 1) as f64, w));
    }
    Ok(Case {
        id: "beam".into(),
        title: "Dry modes of a free-free uniform beam".into(),
        what: "Natural frequencies of a uniform free-free beam (L = 100 m, EI = 2e11 N m², m = 25 t/m, no shear deformation or rotary inertia), 100 Timoshenko elements, against the exact Euler–Bernoulli roots.".into(),
        source: "Blevins, Formulas for Natural Frequency and Mode Shape (1979), Table 8-1 (tests/data/free_free_beam_roots.csv).".into(),
        tolerance_reason: "1e-4: the element converges as h⁴; with 100 elements the discretisation error of the 6-node mode is ≈ 1e-6.".into(),
        rows,
        overlays: vec![Overlay {
            title: "Free-free beam frequencies".into(),
            x_label: "nodes of the mode (-)".into(),
            y_label: "omega (rad/s)".into(),
            curves: vec![
                Curve::engine("engine", engine),
                Curve::reference("Blevins (exact)", exact),
            ],
        }],
    })
}

/// Close-fit sections against the multipole solver and a(∞) = ρπR²/2:
/// two Lewis forms (the multipoles on the exact map) and two rectangles
/// (the multipoles on a 16-parameter close-fit map, Porter 1960's route).
fn section_cases() -> Result<Vec<Case>, Error> {
    let invalid = |what: &str, value: f64| not_a_map(BUILT_IN, what, value);
    let lewis_source = "No published table could be retrieved in this workplace (Frank 1967, Vugts 1968, Porter's values): the reference is the engine's independent Ursell–Tasai multipole solver (src/sections/multipole.rs, 32 multipoles, converged to 1e-5), a different method on the exact conformal map; a(∞) of the semicircle is analytic.";
    let rectangle_source = "Vugts' (1968) rectangle tables could not be retrieved here; the reference reproduces the method behind them (Porter 1960): Ursell–Tasai multipoles (48) on a 16-parameter close-fit conformal map of the rectangle (src/sections/conformal.rs), whose rounded corners stay within 0.15 % of B of the rectangle. The engine solves the true rectangle.";
    let mut cases = Vec::new();
    for (id, title, beam, sigma, range, tol_b) in [
        (
            "semicircle",
            "Semicircle: heave added mass and damping",
            2.0,
            std::f64::consts::FRAC_PI_4,
            (0.05, 3.0, 13),
            0.02,
        ),
        (
            "lewis-box",
            "Full Lewis form (B/T = 3.5, σ = 0.95): through the irregular frequencies",
            3.5,
            0.95,
            (0.02, 12.0, 25),
            0.01,
        ),
    ] {
        let form = LewisForm::fit(beam, 1.0, sigma).ok_or_else(|| invalid("lewis form", sigma))?;
        let shape = SectionShape::new(form.contour(64));
        let tolerances = (
            0.01,
            tol_b,
            "The issue's: 1 % on a, 2 % (semicircle) / 1 % on b; 0.5 % on a(∞).",
        );
        cases.push(section_case(
            (id, title, beam),
            &shape,
            (&form.conformal_map(), 32),
            range,
            tolerances,
            lewis_source,
        )?);
    }
    for (id, title, beam) in [
        (
            "rectangle-2",
            "Rectangle B/T = 2: heave added mass and damping",
            2.0,
        ),
        (
            "rectangle-4",
            "Rectangle B/T = 4: heave added mass and damping",
            4.0,
        ),
    ] {
        let contour = vec![[0.0, -1.0], [0.5 * beam, -1.0], [0.5 * beam, 0.0]];
        let map = ConformalMap::fit(&contour, 16).ok_or_else(|| invalid("rectangle B/T", beam))?;
        cases.push(section_case(
            (id, title, beam),
            &SectionShape::new(contour),
            (&map, 48),
            (0.05, 3.0, 13),
            (0.03, 0.03, "The issue's 3 % for rectangles; the map's corner rounding alone accounts for ≈ 1e-3 (tests/sections/rectangle.rs)."),
            rectangle_source,
        )?);
    }
    Ok(cases)
}

/// a(∞) of floating rectangles against the published coefficients of the
/// double-body rectangles in unbounded fluid (half the double body's added
/// mass: at ω = ∞ the free surface is a rigid lid with φ = 0).
fn rectangle_infinite_case() -> Result<Case, Error> {
    let solver = SectionSolver::default();
    let (mut rows, mut engine, mut table) = (Vec::new(), Vec::new(), Vec::new());
    for r in csv_rows(RECTANGLE_ADDED_MASS) {
        let a_over_b: f64 = r[0].parse().unwrap_or(f64::NAN);
        let published: f64 = r[1].parse().unwrap_or(f64::NAN);
        let beam = 2.0 * a_over_b; // draft 1 m
        let shape = SectionShape::new(vec![[0.0, -1.0], [0.5 * beam, -1.0], [0.5 * beam, 0.0]]);
        let a = solver
            .heave(&shape, Frequency::Infinite, &Water::deep(1000.0, 9.81))?
            .added_mass;
        let coefficient = a / (0.5 * 1000.0 * std::f64::consts::PI * (0.5 * beam).powi(2));
        rows.push(Row {
            quantity: format!("C_A = 2 a(∞)/(ρπ(B/2)²), a/b = B/(2T) = {a_over_b}"),
            engine: coefficient,
            reference: published,
            error: rel(coefficient, published),
            tolerance: 0.03,
        });
        engine.push((a_over_b.log10(), coefficient));
        table.push((a_over_b.log10(), published));
    }
    Ok(Case {
        id: "rectangle-infinite-frequency".into(),
        title: "Rectangles: infinite-frequency added mass against a published table".into(),
        what: "a(∞) of floating B × T rectangles (B/T from 20 to 0.2, the default panel count) as the coefficient C_A of the double-body rectangle 2a × 2b (a = B/2, b = T) in unbounded fluid.".into(),
        source: "DNV-RP-C205 (2010), Table A-1, after Patton (1965); also Brennen (1982), Table 1 (tests/data/rectangle_added_mass_infinite_frequency.csv).".into(),
        tolerance_reason: "The issue's 3 % for rectangles. The table has three figures (up to 0.4 % rounding); the tall rectangles (a/b ≤ 0.2, drafts of 2.5 to 5 beams, not ship sections) spread the default panels over a long girth.".into(),
        rows,
        overlays: vec![Overlay {
            title: "Rectangles: infinite-frequency heave added mass".into(),
            x_label: "log10 a/b = log10 B/(2T) (-)".into(),
            y_label: "C_A (-)".into(),
            curves: vec![
                Curve::engine("engine", engine),
                Curve::reference("DNV-RP-C205 Table A-1", table),
            ],
        }],
    })
}

/// The quantities of Vugts' table: its name, and the title and y label of
/// their plot.
const SEMICIRCLE_QUANTITIES: [(&str, &str, &str); 4] = [
    (
        "added_mass",
        "Semicircle heave added mass",
        "a/(ρπR²/2) (-)",
    ),
    (
        "damping",
        "Semicircle heave damping",
        "b/(ρπR²/2)·√(R/g) (-)",
    ),
    (
        "wave",
        "Semicircle radiated wave",
        "|A_w|/heave amplitude (-)",
    ),
    (
        "force",
        "Semicircle beam-sea heave exciting force",
        "|f|/(ρg·2R) per unit wave amplitude (-)",
    ),
];

/// The bands of K R where Vugts' measurements resolve each quantity (an
/// index of [`SEMICIRCLE_QUANTITIES`]), and the tolerance on
/// |engine/measured − 1| there (tests/sections/experiments.rs states why).
const SEMICIRCLE_BANDS: [(usize, f64, f64, f64); 5] = [
    (0, 0.18, 2.2, 0.08),
    (1, 0.25, 1.6, 0.07),
    (1, 1.6, 2.2, 0.15),
    (2, 0.3, 1.3, 0.12),
    (3, 0.15, 0.65, 0.06),
];

/// The default close-fit solver on a semicircle (64 chords) against model
/// experiments, with the multipoles drawn for the potential-theory curve.
fn semicircle_experiments_case() -> Result<Case, Error> {
    let (g, rho, radius) = (9.81, 1000.0, 1.0);
    let water = Water::deep(rho, g);
    let sigma = std::f64::consts::FRAC_PI_4;
    let form = LewisForm::fit(2.0 * radius, radius, sigma)
        .ok_or_else(|| not_a_map(BUILT_IN, "lewis form", sigma))?;
    let shape = SectionShape::new(form.contour(64));
    let solver = SectionSolver::default();
    let half_area = 0.5 * rho * std::f64::consts::PI * radius * radius;
    let restoring = rho * g * 2.0 * radius;
    let omega = |w_hat: f64| w_hat * (g / radius).sqrt();
    // [a/(ρπR²/2), b/(ρπR²/2) √(R/g), |A_w|, |f|/(ρgB)] from a, b, |A_w|, |f|.
    let scale = |a: f64, b: f64, wave: f64, force: f64| {
        [
            a / half_area,
            b / half_area * (radius / g).sqrt(),
            wave,
            force / restoring,
        ]
    };
    let engine = |w_hat: f64| -> Result<[f64; 4], Error> {
        let (w, f) = (omega(w_hat), Frequency::Finite(omega(w_hat)));
        let c = solver.heave(&shape, f, &water)?;
        let fine = solver.coarse_mesh(&shape, f, &water).refined();
        let e = beam_sea_heave_excitation(&shape, &fine, w, &water)?;
        let force = (e.froude_krylov + e.diffraction_direct).norm();
        Ok(scale(
            c.added_mass,
            c.damping,
            c.wave_amplitude_ratio,
            force,
        ))
    };
    // The multipoles; their force by the far-field Haskind relation
    // |f| = ρg|A_w|/k, exact for a symmetric section.
    let exact = |w_hat: f64| {
        let w = omega(w_hat);
        let m = heave_multipole(&form, w, &water, 32);
        let wave = (m.damping * w.powi(3) / (rho * g * g)).sqrt();
        scale(
            m.added_mass,
            m.damping,
            wave,
            rho * g * wave / water.wave_number(w),
        )
    };
    let measured: Vec<(usize, f64, f64)> = csv_rows(SEMICIRCLE_MEASURED)
        .iter()
        .filter_map(|r| {
            let q = SEMICIRCLE_QUANTITIES.iter().position(|q| q.0 == r[0])?;
            Some((q, r[1].parse().ok()?, r[2].parse().ok()?))
        })
        .collect();
    let mut rows = Vec::new();
    for (q, lo, hi, tolerance) in SEMICIRCLE_BANDS {
        let (mut worst, mut at) = (0.0_f64, (f64::NAN, f64::NAN, f64::NAN));
        for &(_, w_hat, value) in measured
            .iter()
            .filter(|(k, w, _)| *k == q && (lo..=hi).contains(&(w * w)))
        {
            let computed = engine(w_hat)?[q];
            if rel(computed, value) >= worst {
                (worst, at) = (rel(computed, value), (w_hat, computed, value));
            }
        }
        rows.push(Row {
            quantity: format!(
                "{}, worst of K R {lo}…{hi} (at ω√(R/g) = {:.3})",
                SEMICIRCLE_QUANTITIES[q].0, at.0
            ),
            engine: at.1,
            reference: at.2,
            error: worst,
            tolerance,
        });
    }
    let (mut computed, mut theory): ([Points; 4], [Points; 4]) = Default::default();
    for w_hat in (0..=40).map(|i| 0.1 + 1.4 * i as f64 / 40.0) {
        let (e, m) = (engine(w_hat)?, exact(w_hat));
        for q in 0..4 {
            computed[q].push((w_hat, e[q]));
            theory[q].push((w_hat, m[q]));
        }
    }
    let overlays = SEMICIRCLE_QUANTITIES
        .iter()
        .zip(computed.into_iter().zip(theory))
        .enumerate()
        .map(|(q, (&(_, title, y_label), (computed, theory)))| Overlay {
            title: title.into(),
            x_label: "ω√(R/g) (-)".into(),
            y_label: y_label.into(),
            curves: vec![
                Curve::engine("engine", computed),
                Curve::reference("multipoles", theory),
                Curve::measured(
                    "Vugts (1968), measured",
                    measured
                        .iter()
                        .filter(|m| m.0 == q)
                        .map(|m| (m.1, m.2))
                        .collect(),
                ),
            ],
        })
        .collect();
    Ok(Case {
        id: "semicircle-vugts-experiments".into(),
        title: "Semicircle: added mass, damping, radiated wave and exciting force against model experiments".into(),
        what: "The default close-fit solver on a 64-chord semicircle against Vugts' measured heave coefficients, radiated-wave amplitude and beam-sea heave exciting force (direct diffraction), worst point of each band of K R = ω²R/g where the experiment resolves the quantity; the exact potential solution (multipoles) is drawn too.".into(),
        source: "J. H. Vugts (1968), International Shipbuilding Progress 15 (167), 251–276, model experiments, as tabulated in R. Castro's public repository rodpcastro/rodpcastro.github.io (2025; the files are listed in tests/data/semicircle_heave_vugts1968.csv, with an independent read-back from his figures that agrees to 5.7e-5).".into(),
        tolerance_reason: "Experimental, not numerical: repeated runs differ by 3–4 %, and potential theory itself (the multipoles) deviates from the data by the same amounts (a runs up to 7 % above theory at high frequency, b 9–14 % above it beyond K R = 1.6, where it has fallen to a quarter to a third of its peak, the measured waves up to 11 % below it, and 22 % beyond K R = 1.3; the force's last two points, at K R = 0.94, 23–28 % below it, where the engine, its Haskind route and the multipoles agree on 0.41 ρgB: drawn, not judged). Outside the bands the data are dominated by what the experiment could not resolve (below K R = 0.18 the hydrodynamic force is a small difference from the hydrostatic one).".into(),
        rows,
        overlays,
    })
}

/// One section case: the close-fit solver on `shape` against multipoles
/// (`terms`) on `map`, at `count` values of ω²B/2g from `lo` to `hi`.
fn section_case(
    (id, title, beam): (&str, &str, f64),
    shape: &SectionShape,
    (map, terms): (&ConformalMap, usize),
    (lo, hi, n): (f64, f64, usize),
    (tol_a, tol_b, tolerance_reason): (f64, f64, &str),
    source: &str,
) -> Result<Case, Error> {
    let (g, rho) = (9.81, 1000.0);
    let water = Water::deep(rho, g);
    let solver = SectionSolver::default();
    let mut rows = Vec::new();
    let (mut ea, mut eb, mut ra, mut rb) = (vec![], vec![], vec![], vec![]);
    for i in 0..n {
        let nd: f64 = lo * (hi / lo).powf(i as f64 / (n - 1) as f64);
        let omega = (nd * 2.0 * g / beam).sqrt();
        let m = heave_multipole(map, omega, &water, terms);
        let c = solver.heave(shape, Frequency::Finite(omega), &water)?;
        let norm = 0.5 * rho * beam * beam / 4.0 * std::f64::consts::PI; // ρπ(B/2)²/2
        let scale = (omega * m.added_mass).hypot(m.damping);
        if i % 3 == 0 || i == n - 1 {
            rows.push(Row {
                quantity: format!("a/(ρπ(B/2)²/2) at ω²B/2g = {nd:.3}"),
                engine: c.added_mass / norm,
                reference: m.added_mass / norm,
                error: rel(c.added_mass, m.added_mass),
                tolerance: tol_a,
            });
            rows.push(Row {
                quantity: format!("b/(ρωπ(B/2)²/2) at ω²B/2g = {nd:.3}"),
                engine: c.damping / (norm * omega),
                reference: m.damping / (norm * omega),
                error: (c.damping - m.damping).abs() / scale,
                tolerance: tol_b,
            });
        }
        ea.push((nd, c.added_mass / norm));
        ra.push((nd, m.added_mass / norm));
        eb.push((nd, c.damping / (norm * omega)));
        rb.push((nd, m.damping / (norm * omega)));
    }
    if id == "semicircle" {
        let inf = solver.heave(shape, Frequency::Infinite, &water)?;
        let exact = 0.5 * rho * std::f64::consts::PI;
        rows.insert(
            0,
            Row {
                quantity: "a(∞)/(ρπR²/2)".into(),
                engine: inf.added_mass / exact,
                reference: 1.0,
                error: rel(inf.added_mass, exact),
                tolerance: 0.005,
            },
        );
    }
    let overlay = |title: &str, y: &str, e: Vec<(f64, f64)>, r: Vec<(f64, f64)>| Overlay {
        title: title.into(),
        x_label: "omega² B/(2g) (-)".into(),
        y_label: y.into(),
        curves: vec![
            Curve::engine("close-fit, lid (engine)", e),
            Curve::reference("multipoles (Ursell–Tasai)", r),
        ],
    };
    Ok(Case {
        id: id.into(),
        title: title.into(),
        what: format!("2-D heave added mass and damping of the engine's close-fit source method with the interior-lid irregular-frequency removal (default settings: 32 panels requested, graded towards the waterline from K T = 0.5 on, in full from K T = 1, Richardson), ω²B/(2g) from {lo} to {hi}; the damping error is measured against |ωa − ib| (b itself vanishes at both ends; b relative to itself at high frequency: tests/sections/high_frequency.rs)."),
        source: source.into(),
        tolerance_reason: tolerance_reason.into(),
        rows,
        overlays: vec![
            overlay(&format!("{title}: added mass"), "a / (rho pi (B/2)^2 / 2) (-)", ea, ra),
            overlay(&format!("{title}: damping"), "b / (rho omega pi (B/2)^2 / 2) (-)", eb, rb),
        ],
    })
}

/// Damping b and radiated wave |A_w|, each relative to itself, across the
/// springing range of the shipped 1000-footer: its largest station
/// through a 16-parameter close-fit conformal map, whose own contour
/// (64 chords) the close-fit solver gets, against 48 multipoles on the map
/// (tests/sections/high_frequency.rs checks the same at 3 and 6).
fn springing_range_case(root: &Path) -> Result<Case, Error> {
    let file = root.join("ships").join("great-lakes-1000ft.toml");
    let ship = Ship::from_file(&file)?;
    let hull = ship.hull_or_error()?;
    let invalid = |what: &str, value: f64| not_a_map(&file, what, value);
    let station = hull
        .stations
        .iter()
        .max_by(|a, b| a.area().total_cmp(&b.area()))
        .ok_or_else(|| invalid("hull.station", 0.0))?;
    let beam = station.beam();
    let map =
        ConformalMap::fit(&station.contour, 16).ok_or_else(|| invalid("station x", station.x))?;
    let shape = map.conformal_shape(64);
    let (water, g, rho) = (ship.water, ship.water.gravity, ship.water.density);
    let solver = SectionSolver::default();
    let (mut rows, mut ratio_b, mut ratio_a) = (Vec::new(), Vec::new(), Vec::new());
    for nd in [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0] {
        let omega = (nd * 2.0 * g / beam).sqrt();
        let m = heave_multipole(&map, omega, &water, 48);
        let c = solver.heave(&shape, Frequency::Finite(omega), &water)?;
        let a_w = (m.damping * omega.powi(3) / (rho * g * g)).sqrt();
        let tolerance = match nd {
            x if x <= 6.0 => 0.04,
            x if x <= 7.0 => 0.1,
            _ => 0.2,
        };
        rows.push(Row {
            quantity: format!("b (kg/(m s)) at ω²B/2g = {nd}"),
            engine: c.damping,
            reference: m.damping,
            error: rel(c.damping, m.damping),
            tolerance,
        });
        rows.push(Row {
            quantity: format!("|A_w| per unit heave at ω²B/2g = {nd}"),
            engine: c.wave_amplitude_ratio,
            reference: a_w,
            error: rel(c.wave_amplitude_ratio, a_w),
            tolerance,
        });
        ratio_b.push((nd, c.damping / m.damping));
        ratio_a.push((nd, c.wave_amplitude_ratio / a_w));
    }
    let one: Vec<(f64, f64)> = ratio_b.iter().map(|&(x, _)| (x, 1.0)).collect();
    Ok(Case {
        id: "springing-range".into(),
        title: format!(
            "Damping and radiated wave in the springing range (1000-footer, station x = {:.1} m)",
            station.x
        ),
        what: format!(
            "2-D heave damping b and radiated-wave amplitude |A_w| of the default close-fit solver, each relative to itself (not to |ωa − ib|), for the shipped 1000-footer's largest station (B = {beam:.2} m) at ω²B/(2g) from 1 to 8; the two-node springing resonance of this ship is near ω²B/(2g) = 7, and the Haskind relation ties |A_w| to the wave excitation."
        ),
        source: "The engine's independent Ursell–Tasai multipole solver (48 multipoles; b converged to 1e-5 against 64) on a 16-parameter close-fit conformal map of the station, whose own contour (64 chords) the close-fit solver gets, so both solve the same geometry; |A_w| of the reference from its b by the energy relation.".into(),
        tolerance_reason: "4 % up to ω²B/(2g) = 6, where b is a few thousandths of ωa: the accuracy the waterline grading reaches there (equal panels were 20 % off at 6). Above, b falls below 1e-3 ωa and the error grows; the tolerances of 10 % at 7 and 20 % at 8 record that accuracy, they are not a target.".into(),
        rows,
        overlays: vec![Overlay {
            title: "Springing range: engine / multipoles".into(),
            x_label: "omega² B/(2g) (-)".into(),
            y_label: "ratio (-)".into(),
            curves: vec![
                Curve::engine("b, close-fit / multipoles", ratio_b),
                Curve::engine("|A_w|, close-fit / multipoles", ratio_a),
                Curve::reference("1", one),
            ],
        }],
    })
}

/// The midship bending moment of condition 0 by mode displacement and by
/// force summation: the worst difference over λ/L 0.5–2, the difference at
/// the 2-node resonance (wet frequency `wet_hz`) and the overlay of both.
fn bending_moment_routes(a: &Assessment, ship: &Ship, wet_hz: f64) -> (Vec<Row>, Overlay) {
    let mut rows = Vec::new();
    let resp = &a.conditions[0].response;
    let mid = a.midship_cut;
    let wet_omega = 2.0 * std::f64::consts::PI * wet_hz;
    let band: Vec<_> = resp
        .frequencies
        .iter()
        .filter(|f| {
            let lambda = ship.water.wavelength(f.omega_wave) / ship.length_pp;
            (0.5..=2.0).contains(&lambda)
        })
        .collect();
    let scale = band
        .iter()
        .map(|f| f.loads.moment_summation[mid].norm())
        .fold(0.0, f64::max);
    let worst = band
        .iter()
        .map(|f| (f.loads.moment_modal[mid] - f.loads.moment_summation[mid]).norm() / scale)
        .fold(0.0, f64::max);
    rows.push(Row {
        quantity: "max |M_md − M_fs| / max |M_fs| at midship, λ/L 0.5–2".into(),
        engine: worst,
        reference: 0.0,
        error: worst,
        tolerance: 0.03,
    });
    let two = a.modes.two_node().unwrap_or(a.modes.heave());
    if let Some(f) = resp
        .frequencies
        .iter()
        .filter(|f| (f.omega_encounter - wet_omega).abs() <= 0.02 * wet_omega)
        .max_by(|x, y| {
            x.coordinates[two]
                .norm()
                .total_cmp(&y.coordinates[two].norm())
        })
    {
        let (md, fs) = (f.loads.moment_modal[mid], f.loads.moment_summation[mid]);
        rows.push(Row {
            quantity: format!(
                "|M_md − M_fs| / |M_fs| at the 2-node resonance (ω_e = {:.4} rad/s)",
                f.omega_encounter
            ),
            engine: md.norm(),
            reference: fs.norm(),
            error: (md - fs).norm() / fs.norm(),
            tolerance: 0.03,
        });
    }
    let pts = |modal: bool| -> Vec<(f64, f64)> {
        resp.frequencies
            .iter()
            .map(|f| {
                let m = if modal {
                    f.loads.moment_modal[mid]
                } else {
                    f.loads.moment_summation[mid]
                };
                (f.omega_encounter, m.norm() / 1e6)
            })
            .collect()
    };
    let overlay = Overlay {
        title: "1000-footer, 14 kn head seas: midship bending moment RAO".into(),
        x_label: "encounter frequency omega_e (rad/s)".into(),
        y_label: "|M| (MN m per m)".into(),
        curves: vec![
            Curve::engine("force summation", pts(false)),
            Curve::reference("mode displacement (6 flexible modes)", pts(true)),
        ],
    };
    (rows, overlay)
}

/// The 1000-footers: wet 2-node frequency against the measured 0.33 Hz,
/// and the two bending-moment routes.
fn great_lakes_cases(root: &Path) -> Result<Vec<Case>, Error> {
    let mut rows = Vec::new();
    let mut overlays = Vec::new();
    let mut moment_rows = Vec::new();
    for r in csv_rows(SPRINGING_MEASURED) {
        let stem = &r[0];
        let measured: f64 = r[1].parse().unwrap_or(f64::NAN);
        let tol: f64 = r[2].parse().unwrap_or(0.0);
        let file = root.join("ships").join(format!("{stem}.toml"));
        let mut ship = Ship::from_file(&file)?;
        ship.sea_states.clear();
        ship.route = None;
        ship.fatigue = None;
        // Head seas at 14 kn only (the sections are solved on the same
        // encounter grid as the full assessment: it spans the 14 kn head
        // sea and is capped at the same ω).
        ship.conditions
            .retain(|c| c.speed_knots == 14.0 && c.heading_deg == 180.0);
        let a = Assessment::new(&ship, &|_, _, _| {})?;
        let wet = a
            .wet
            .iter()
            .find(|w| w.kind.is_two_node())
            .map_or(f64::NAN, |w| w.frequency_hz);
        rows.push(Row {
            quantity: format!("2-node wet frequency, {stem}, Hz"),
            engine: wet,
            reference: measured,
            error: rel(wet, measured),
            tolerance: tol,
        });
        if stem == "great-lakes-1000ft" {
            let (rows, overlay) = bending_moment_routes(&a, &ship, wet);
            moment_rows.extend(rows);
            overlays.push(overlay);
        }
    }
    Ok(vec![
        Case {
            id: "springing-frequency".into(),
            title: "Springing frequency of the 1000-ft Great Lakes bulk carrier".into(),
            what: "2-node wet natural frequency (zero speed; root of the frequency-dependent determinant) of the shipped 1000-footer models, loaded and in heavy ballast, against the measured springing frequency of the Stewart J. Cort. EI is that of the plausible midship section documented in ships/README.md, not tuned.".into(),
            source: "H. Maeda, On the Theory of Coupled Ship Motions and Vibrations, University of Michigan report 232 (ABS / MARAD), 1980, introduction: the Cort's springing frequency is about 0.33 Hz (tests/data/springing_frequency_measured.csv).".into(),
            tolerance_reason: "5 % (issue 6): the models' hull, mass and stiffness are assumptions, not the ship's drawings.".into(),
            rows,
            overlays: Vec::new(),
        },
        Case {
            id: "bending-moment-routes".into(),
            title: "Bending moment: mode displacement against force summation (1000-footer)".into(),
            what: "Midship vertical bending moment RAO of the loaded 1000-footer at 14 kn in head seas by the two independent routes of docs/theory.md §8: the dry modal moments times the coordinates (6 flexible modes), and the net load summed from the stern.".into(),
            source: "Second method of the engine (same solution, independent recovery of the internal forces).".into(),
            tolerance_reason: "3 % (issue 5) with six flexible modes; over λ/L 0.5–2 relative to the largest moment of that range, at the resonance pointwise.".into(),
            rows: moment_rows,
            overlays,
        },
    ])
}

/// Semicircle sway (docs/theory.md §11.2): the close-fit panel method with
/// antisymmetric images and the interior lid, at the hull sweep's default
/// numerics, against the antisymmetric multipole solution on the exact map
/// (64/128 terms, extrapolated), a22 and b22 over ω²B/2g = 0.1 … 4.
fn sway_semicircle_case() -> Result<Case, Error> {
    let form = LewisForm::fit(2.0, 1.0, std::f64::consts::FRAC_PI_4)
        .ok_or_else(|| not_a_map(BUILT_IN, "semicircle", 1.0))?;
    let shape = crate::sections::multipole_antisymmetric::section_polygon(&form, 256);
    let water = Water::deep(1000.0, 9.81);
    let solver = SectionSolver::default();
    let scale = water.density * std::f64::consts::PI / 2.0; // ρπR²/2, R = 1
    let damping_scale = scale * (water.gravity).sqrt(); // ρπR²/2 · √(g/R)
    let mut rows = Vec::new();
    let (mut a_engine, mut a_exact, mut b_engine, mut b_exact) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let frequencies = [0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0];
    let exact: Vec<_> = frequencies
        .iter()
        .map(|&nd| {
            let omega = (nd * water.gravity).sqrt();
            crate::sections::multipole_antisymmetric::sway_roll_multipole_reference(
                &form, omega, &water,
            )
        })
        .collect();
    let peak_b = exact
        .iter()
        .map(|e| e.damping[0][0])
        .fold(0.0_f64, f64::max);
    for (&nd, e) in frequencies.iter().zip(&exact) {
        let omega = (nd * water.gravity).sqrt();
        let c = solver.sway_roll(&shape, Frequency::Finite(omega), &water)?;
        let (a, b) = (c.added_mass.m22, c.damping.m22);
        let (ae, be) = (e.added_mass[0][0], e.damping[0][0]);
        rows.push(Row {
            quantity: format!("a22/(ρπR²/2) at ω²B/2g = {nd}"),
            engine: a / scale,
            reference: ae / scale,
            error: rel(a, ae),
            tolerance: 0.01,
        });
        rows.push(Row {
            quantity: format!("b22/(ρπR²/2 √(g/R)) at ω²B/2g = {nd}"),
            engine: b / damping_scale,
            reference: be / damping_scale,
            error: (b - be).abs() / be.max(0.2 * peak_b),
            tolerance: 0.02,
        });
        a_engine.push((nd, a / scale));
        a_exact.push((nd, ae / scale));
        b_engine.push((nd, b / damping_scale));
        b_exact.push((nd, be / damping_scale));
    }
    Ok(Case {
        id: "sway-semicircle".into(),
        title: "Semicircle: sway added mass and damping (the antisymmetric problem)".into(),
        what: "Sway of a semicircle by the close-fit panel method with antisymmetric images and the interior lid (src/sections/antisymmetric.rs, the hull sweep's default meshes and Richardson step, on a 256-chord polygon) against the exact multipole solution.".into(),
        source: "The engine's independent antisymmetric multipole solver (src/sections/multipole_antisymmetric.rs: the wave dipole ∂G/∂y and odd wave-free multipoles on the exact map, 64 and 128 terms extrapolated, ≈1e-6), which itself lies within 0.45 of its tolerance of Vugts' (1968) theoretical sway curves (tests/sections/multipole_sway.rs).".into(),
        tolerance_reason: "The issue's: 1 % on a22, 2 % on b22 (relative to 20 % of its peak where b22 is small at low frequency).".into(),
        rows,
        overlays: vec![
            Overlay {
                title: "Semicircle sway added mass".into(),
                x_label: "ω²B/2g".into(),
                y_label: "a22/(ρπR²/2)".into(),
                curves: vec![
                    Curve::engine("close-fit panels with the lid", a_engine),
                    Curve::reference("multipoles (exact)", a_exact),
                ],
            },
            Overlay {
                title: "Semicircle sway damping".into(),
                x_label: "ω²B/2g".into(),
                y_label: "b22/(ρπR²/2 √(g/R))".into(),
                curves: vec![
                    Curve::engine("close-fit panels with the lid", b_engine),
                    Curve::reference("multipoles (exact)", b_exact),
                ],
            },
        ],
    })
}

/// Runs every case; `root` is the repository root (for `ships/`).
pub fn run(root: &Path) -> Result<Validation, Error> {
    let mut cases = vec![beam_case()?];
    cases.extend(section_cases()?);
    cases.push(sway_semicircle_case()?);
    cases.push(rectangle_infinite_case()?);
    cases.push(semicircle_experiments_case()?);
    cases.push(springing_range_case(root)?);
    cases.extend(great_lakes_cases(root)?);
    Ok(Validation {
        cases,
        missing: vec![
            Missing {
                title: "Rectangles B/T = 2 and 4 at finite frequency against the published table itself".into(),
                reason: "Vugts' (1968) and Porter's (1960) tabulated values could not be retrieved in this workplace; the rectangle cases above reproduce Porter's method (multipoles on a close-fit map) instead of quoting his numbers (at ω = ∞ a published table is compared: the rectangle-infinite-frequency case).".into(),
            },
            Missing {
                title: "Rigid heave and pitch RAOs of the Wigley hull against model experiments".into(),
                reason: "the experimental data (e.g. Journée 1992, Delft report 909) could not be retrieved; the Wigley hull is shipped and its RAOs are in reports/wigley/.".into(),
            },
        ],
    })
}
