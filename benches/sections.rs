//! Section hydrodynamics: one heave solve of a box-like Great Lakes midship
//! section (Lewis B/T = 3.5, σ = 0.95, 16 contour points) at the springing
//! frequency ω²B/(2g) = 6, with the default settings (32 body panels
//! requested on the fine mesh, 16 on the coarse one, which the waterline
//! grading makes 44 and 22 on this 16-chord contour; lid; Richardson): cold (every
//! influence computed) and as in a hull sweep (the frequency-independent
//! logarithmic influences of the meshes cached); the same below the
//! grading onset (ω²B/(2g) = 1, equal body panels 32 + 16); the first in
//! water of depth h/T = 2; and its parts:
//! the Green function, one E1 evaluation, one dense solve.

use criterion::{criterion_group, criterion_main, Criterion};
use num_complex::Complex64;
use springing::linalg::{ComplexLu, RankOneImaginaryLu};
use springing::sections::e1::exp_e1;
use springing::sections::geometry::SectionShape;
use springing::sections::kernels::pulsating_source;
use springing::sections::kernels::WaveTerms;
use springing::sections::lewis::LewisForm;
use springing::sections::radiation::Frequency;
use springing::sections::solver::{RankineCache, SectionSolver};
use std::hint::black_box;

/// `name`: one cold solve of `shape` at `frequency` (every influence
/// computed); `name`_cached_logs: the same as in a hull sweep (the
/// logarithmic influences of the meshes cached, filled before timing).
fn cold_and_in_a_sweep(
    c: &mut Criterion,
    name: &str,
    solver: &SectionSolver,
    shape: &SectionShape,
    frequency: Frequency,
) {
    in_water(
        c,
        name,
        solver,
        shape,
        frequency,
        springing::water::Water::deep(1000.0, 9.81),
    );
}

/// [`cold_and_in_a_sweep`] in `water`.
fn in_water(
    c: &mut Criterion,
    name: &str,
    solver: &SectionSolver,
    shape: &SectionShape,
    frequency: Frequency,
    water: springing::water::Water,
) {
    c.bench_function(name, |b| {
        b.iter(|| {
            solver
                .heave(black_box(shape), frequency, &water)
                .expect("solves")
        })
    });
    let cache = RankineCache::default();
    solver
        .heave_solutions_cached(shape, frequency, &water, Some(&cache))
        .expect("solves");
    c.bench_function(&format!("{name}_cached_logs"), |b| {
        b.iter(|| {
            solver
                .heave_solutions_cached(black_box(shape), frequency, &water, Some(&cache))
                .expect("solves")
                .coefficients()
        })
    });
}

fn section(c: &mut Criterion) {
    let (g, beam) = (9.81, 32.0);
    let form = LewisForm::fit(beam, beam / 3.5, 0.95).expect("Lewis form");
    let shape = SectionShape::new(form.contour(16));
    let omega = (6.0 * 2.0 * g / beam).sqrt();
    let solver = SectionSolver::default();
    let frequency = Frequency::Finite(omega);
    cold_and_in_a_sweep(c, "section_heave_default", &solver, &shape, frequency);
    // Below the grading (K T < 0.5: equal body panels, 32 + 16), at
    // ω²B/(2g) = 0.8 (K T = 0.46), cold and in a sweep.
    let low = Frequency::Finite((0.8 * 2.0 * g / beam).sqrt());
    cold_and_in_a_sweep(
        c,
        "section_heave_default_below_grading",
        &solver,
        &shape,
        low,
    );
    // Finite depth h/T = 2 (the draft B/3.5), at ω²B/(2g) = 6.
    let shallow = springing::water::Water::deep(1000.0, g)
        .with_depth(springing::water::Depth::Finite(2.0 * beam / 3.5));
    in_water(
        c,
        "section_heave_depth_h_over_t_2",
        &solver,
        &shape,
        frequency,
        shallow,
    );
    // The dense solve alone, on the fine mesh's unknowns (60).
    let water = springing::water::Water::deep(1000.0, g);
    let mesh = solver.coarse_mesh(&shape, frequency, &water).refined();
    let n = mesh.body.len() + mesh.lid.len();
    let matrix = faer::Mat::<Complex64>::from_fn(n, n, |i, j| {
        Complex64::new(
            if i == j { 3.0 } else { 0.0 } + 1.0 / (1.0 + (i + 2 * j) as f64),
            0.1,
        )
    });
    let rhs = vec![Complex64::new(1.0, 0.0); n];
    c.bench_function(&format!("dense_complex_lu_{n}"), |b| {
        b.iter(|| ComplexLu::new(black_box(matrix.clone())).solve(&rhs))
    });
    // What the section solve factorises instead (radiation.rs: a real
    // matrix with a rank-one imaginary part).
    let real = faer::Mat::<f64>::from_fn(n, n, |i, j| matrix[(i, j)].re);
    let (row, column) = (vec![0.1; n], vec![1.0; n]);
    c.bench_function(&format!("real_plus_rank_one_lu_{n}"), |b| {
        b.iter(|| RankOneImaginaryLu::new(black_box(real.clone()), &row, &column).solve(&rhs))
    });
    let k = omega * omega / g;
    c.bench_function("pulsating_source", |b| {
        b.iter(|| {
            pulsating_source(
                black_box(k),
                black_box([3.0, -2.0]),
                black_box([10.0, -7.0]),
            )
        })
    });
    c.bench_function("exp_e1", |b| {
        b.iter(|| exp_e1(black_box(Complex64::new(-5.0, 8.0))))
    });
    // On a grid node (one term) and at a cell corner (the most terms).
    c.bench_function("exp_e1_fast", |b| {
        b.iter(|| springing::sections::kernels::exp_e1_fast(black_box(Complex64::new(-5.0, 8.0))))
    });
    // The four closed-form panel-integral terms at 64 points spread over
    // the part of the quadrant the section solver visits (per point).
    let points: Vec<Complex64> = (0..64)
        .map(|i| {
            let t = i as f64 / 63.0;
            Complex64::new(
                -0.3 - 11.0 * t * t,
                0.2 + 13.0 * (1.0 - t).powi(3) + 2.0 * t,
            )
        })
        .collect();
    // As the panel integrals evaluate them (eight at a time on the grid).
    let mut terms = vec![WaveTerms::ZERO; points.len()];
    c.bench_function("wave_terms_64_points", |b| {
        b.iter(|| {
            WaveTerms::all_into(black_box(&points), &mut terms[..]);
            terms.iter().map(|t| t.g_integral).sum::<Complex64>()
        })
    });
    c.bench_function("exp_e1_fast_cell_corner", |b| {
        b.iter(|| {
            springing::sections::kernels::exp_e1_fast(black_box(Complex64::new(-1.0625, 1.0625)))
        })
    });
}

/// Whole hull, the case: 40 stations × 200 frequencies, rayon
/// over all pairs (plus ω = ∞ per station). The stations are 40 distinct
/// Lewis sections (16 contour points each) of a 1000-ft Great Lakes
/// carrier's proportions, L = 305 m, B = 32 m, T = 9.14 m, beam and
/// fullness falling towards the ends, none identical (the solver solves
/// identical contours once, which would flatter the figure); the
/// frequencies are the shipped 1000-footer's grid, ω = 0.15 … 3.5 rad/s
/// (up to ω²B/2g = 20, where the wave-resolution rule raises the panel
/// count).
fn whole_hull(c: &mut Criterion) {
    let (length, beam, draft) = (305.0, 32.0, 9.14);
    let stations: Vec<springing::ship::Station> = (0..40)
        .map(|i| {
            let x = length * (i as f64 + 0.5) / 40.0;
            let end = (2.0 * x / length - 1.0).abs(); // 0 midship, 1 at the ends
            let b = beam * (1.0 - end.powi(6)).sqrt().max(0.15);
            let sigma = 0.95 - 0.25 * end.powi(3);
            let form = LewisForm::fit(b, draft, sigma)
                .or_else(|| LewisForm::fit(b, draft, std::f64::consts::FRAC_PI_4))
                .expect("Lewis form");
            springing::ship::Station {
                x,
                contour: form.contour(16),
            }
        })
        .collect();
    let hull = springing::ship::Hull { draft, stations };
    let omega: Vec<f64> = (0..200).map(|i| 0.15 + 3.35 * i as f64 / 199.0).collect();
    let solver = SectionSolver::default();
    let mut group = c.benchmark_group("whole_hull");
    group.sample_size(10);
    group.bench_function("lewis_40x200", |b| {
        b.iter(|| {
            springing::sections::hull::HullSections::new(
                &hull,
                &omega,
                &springing::water::Water::deep(1025.0, 9.81),
                &solver,
                &|_, _| {},
            )
            .expect("solves")
        })
    });
    let shallow = springing::water::Water::deep(1025.0, 9.81)
        .with_depth(springing::water::Depth::Finite(2.0 * draft));
    group.bench_function("lewis_40x200_depth_h_over_t_2", |b| {
        b.iter(|| {
            springing::sections::hull::HullSections::new(
                &hull,
                &omega,
                &shallow,
                &solver,
                &|_, _| {},
            )
            .expect("solves")
        })
    });
    group.finish();
}

criterion_group!(benches, section, whole_hull);
criterion_main!(benches);
