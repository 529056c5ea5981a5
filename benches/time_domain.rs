//! The time domain (docs/theory.md §10). `simulate`: a 3-hour irregular sea
//! (sea state 0, Hs 1.5 m, Tp 5 s) for the shipped 1000-footer at 14 kn in
//! head seas, the whole of `Simulation::run` (sections on the memory grid,
//! memory, fits, state space, forcing, ≈ 630 000 steps, statistics and
//! rainflow); its integration alone is the `integrate` stage of the
//! timings. Then the kernels on a synthetic model:
//! time stepping of a Cummins-type state-space model (first-order hold):
//! `FirstOrderHold::run` over 10 000 steps with m = 8 inputs and p = 20
//! outputs at n = 112 and n = 200 states, by the modal and the dense kernel,
//! against the same recursion with nalgebra's gemv; and the construction
//! (augmented exponential, eigen-decomposition, trial runs).

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use nalgebra::{DMatrix, DVector};
use springing::assessment::simulation::{memory_fit_options, Excitation, Request, Simulation};
use springing::ship::Ship;
use springing::time_domain::integrate::example::cummins_like;
use springing::time_domain::integrate::{FirstOrderHold, Stepping};

const STEPS: usize = 10_000;
const STEP: f64 = 0.015;

/// (modes, memory order): n = modes (2 + order).
const SIZES: [(usize, usize); 2] = [(14, 6), (20, 8)];

/// Inputs: a few sinusoids per channel, sampled.
fn inputs(m: usize) -> Vec<f64> {
    (0..=STEPS)
        .flat_map(|j| {
            let t = j as f64 * STEP;
            (0..m).map(move |c| (0.7 * t + c as f64).sin() + 0.3 * (3.1 * t + 2.0 * c as f64).cos())
        })
        .collect()
}

/// x_{j+1} = Φ x_j + Γ₀ u_j + Γ₁ u_{j+1}, y_j = H x_j + D u_j with nalgebra's gemv.
fn run_gemv(
    hold: &FirstOrderHold,
    u: &[f64],
    h: &DMatrix<f64>,
    d: &DMatrix<f64>,
    y: &mut [f64],
) -> DVector<f64> {
    let (n, m, p) = (hold.phi().nrows(), hold.gamma0().ncols(), h.nrows());
    let mut x = DVector::zeros(n);
    let mut next = DVector::zeros(n);
    let mut out = DVector::zeros(p);
    for j in 0..=STEPS {
        let uj = DVector::from_column_slice(&u[j * m..(j + 1) * m]);
        out.gemv(1.0, h, &x, 0.0);
        out.gemv(1.0, d, &uj, 1.0);
        y[j * p..(j + 1) * p].copy_from_slice(out.as_slice());
        if j < STEPS {
            let un = DVector::from_column_slice(&u[(j + 1) * m..(j + 2) * m]);
            next.gemv(1.0, hold.phi(), &x, 0.0);
            next.gemv(1.0, hold.gamma0(), &uj, 1.0);
            next.gemv(1.0, hold.gamma1(), &un, 1.0);
            std::mem::swap(&mut x, &mut next);
        }
    }
    x
}

fn stepping(c: &mut Criterion) {
    let mut group = c.benchmark_group("time_domain_10000_steps");
    for (modes, order) in SIZES {
        let (f, g, h, d) = cummins_like(modes, order, 8, 20);
        let n = f.nrows();
        let hold = FirstOrderHold::new(&f, &g, STEP);
        assert_eq!(hold.stepping(), Stepping::Modal, "{:?}", hold.modal_check());
        let u = inputs(8);
        let x0 = vec![0.0; n];
        let mut y = vec![0.0; (STEPS + 1) * 20];
        for kernel in [Stepping::Modal, Stepping::Dense] {
            let name = format!("{kernel:?}").to_lowercase();
            group.bench_with_input(BenchmarkId::new(name, n), &kernel, |b, &k| {
                b.iter(|| hold.run_with(k, &x0, &u, &h, &d, &mut y))
            });
        }
        group.bench_with_input(BenchmarkId::new("nalgebra_gemv", n), &n, |b, _| {
            b.iter(|| run_gemv(&hold, &u, &h, &d, &mut y))
        });
    }
    group.finish();
    let mut group = c.benchmark_group("time_domain_new");
    group.sample_size(10);
    for (modes, order) in SIZES {
        let (f, g, _, _) = cummins_like(modes, order, 8, 20);
        group.bench_with_input(
            BenchmarkId::from_parameter(f.nrows()),
            &(f, g),
            |b, (f, g)| b.iter(|| FirstOrderHold::new(f, g, STEP)),
        );
    }
    group.finish();
}

fn three_hour_sea(c: &mut Criterion) {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/great-lakes-1000ft.toml");
    let ship = Ship::from_file(&path).expect("the shipped ship");
    let request = Request {
        condition: 12,
        excitation: Excitation::SeaState(0),
        duration: Some(10_800.0),
        seed: 1,
        fit: memory_fit_options(),
    };
    let mut group = c.benchmark_group("simulate");
    group.sample_size(10);
    group.bench_function("great_lakes_1000ft_3h_sea", |b| {
        b.iter(|| Simulation::run(&ship, &request, &|_| {}).expect("runs"))
    });
    group.finish();
}

criterion_group!(benches, three_hour_sea, stepping);
criterion_main!(benches);
