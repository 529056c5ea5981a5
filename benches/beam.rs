//! Dry-mode solve (assembly + Sturm bisection + inverse iteration) for
//! 100, 200 and 400 elements, 10 flexible modes, on the shipped box barge.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use springing::beam::DryModes;
use springing::ship::{Analysis, Ship};
use std::path::Path;

fn dry_modes(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/box-barge.toml");
    let ship = Ship::from_file(&path).expect("shipped file is valid");
    let mut group = c.benchmark_group("dry_modes_10");
    for elements in [100usize, 200, 400] {
        let analysis = Analysis {
            elements,
            flexible_modes: 10,
            ..ship.analysis.clone()
        };
        group.bench_with_input(BenchmarkId::from_parameter(elements), &analysis, |b, a| {
            b.iter(|| DryModes::new(&ship.structure, a).expect("solves"))
        });
    }
    group.finish();
}

criterion_group!(benches, dry_modes);
criterion_main!(benches);
