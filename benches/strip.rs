//! Assembly of all generalized coefficients (A, B, C, E^FK, E^D) for 6
//! modes, 200 wave frequencies and 40 stations, the sections already
//! solved (issue 4 benchmark); and the same in water of depth h/T = 2
//! (sections solved in that depth), where every wave frequency's
//! Froude–Krylov and Haskind integrals carry the bottom's image term.

use criterion::{criterion_group, criterion_main, Criterion};
use springing::beam::DryModes;
use springing::sections::hull::HullSections;
use springing::sections::solver::SectionSolver;
use springing::ship::{Condition, Ship};
use springing::strip::coefficients::{
    encounter_grid, min_encounter_frequency, ConditionCoefficients,
};
use springing::water::Depth;

fn assembly(c: &mut Criterion) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/wigley.toml");
    let text = std::fs::read_to_string(&path)
        .expect("shipped file")
        .replace("stations = 21", "stations = 40")
        .replace("flexible_modes = 6", "flexible_modes = 4");
    let ship = Ship::from_toml(&text, &path).expect("valid");
    let hull = ship.hull.as_ref().expect("hull");
    let modes = DryModes::new(&ship.structure, &ship.analysis).expect("modes");
    let condition = Condition::from_knots_and_degrees(12.0, 150.0);
    let omega: Vec<f64> = (0..200).map(|i| 0.2 + 1.8 * i as f64 / 199.0).collect();
    let floor = min_encounter_frequency(&ship.water, ship.length_pp);
    let shallow = ship.water.with_depth(Depth::Finite(2.0 * hull.draft));
    let mut group = c.benchmark_group("strip");
    group.sample_size(10);
    for (name, water) in [
        ("assembly_6modes_200freq_40stations", ship.water),
        (
            "assembly_6modes_200freq_40stations_depth_h_over_t_2",
            shallow,
        ),
    ] {
        let grid = encounter_grid(&[condition], &omega, &water, floor, 20);
        let sections =
            HullSections::new(hull, &grid, &water, &SectionSolver::default(), &|_, _| {})
                .expect("solves");
        group.bench_function(name, |b| {
            b.iter(|| {
                ConditionCoefficients::new(
                    &modes,
                    hull,
                    &sections,
                    condition,
                    &omega,
                    ship.length_pp,
                    water,
                )
            })
        });
    }
    group.finish();
}

criterion_group!(benches, assembly);
criterion_main!(benches);
