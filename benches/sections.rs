//! Section hydrodynamics: one heave solve of a box-like Great Lakes midship
//! section (Lewis B/T = 3.5, σ = 0.95) at the springing frequency
//! ω²B/(2g) = 6, with the default settings (32 panels, lid, Richardson),
//! and its parts: the Green function and one E1 evaluation.

use criterion::{criterion_group, criterion_main, Criterion};
use num_complex::Complex64;
use springing::sections::coefficients::SectionSolver;
use springing::sections::e1::exp_e1;
use springing::sections::geometry::SectionShape;
use springing::sections::green::pulsating_source;
use springing::sections::lewis::LewisForm;
use springing::sections::radiation::Frequency;
use std::hint::black_box;

fn section(c: &mut Criterion) {
    let (g, rho, beam) = (9.81, 1000.0, 32.0);
    let form = LewisForm::fit(beam, beam / 3.5, 0.95).expect("Lewis form");
    let shape = SectionShape::new(form.contour(24));
    let omega = (6.0 * 2.0 * g / beam).sqrt();
    let solver = SectionSolver::default();
    c.bench_function("section_heave_default", |b| {
        b.iter(|| {
            solver
                .heave(black_box(&shape), Frequency::Finite(omega), g, rho)
                .expect("solves")
        })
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
}

criterion_group!(benches, section);
criterion_main!(benches);
