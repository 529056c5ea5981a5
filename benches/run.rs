//! The full `springing run` pipeline (issue 5 benchmark): 4 flexible
//! modes, 40 stations, 200 wave frequencies plus the resonance refinement,
//! 3 speeds × 5 headings, 4 sea states — sections, strip model, wet modes,
//! coupled responses, statistics and fatigue; and the rendering of every
//! output file. Three hulls: the box barge (one distinct section shape, so
//! the section stage is cheap) and the Great Lakes 1000- and 730-footers as
//! shipped (18 conditions, 6 flexible modes, the default wave-frequency
//! grid of each condition with its refinement; the 1000-footer's route
//! solves its 12 operating conditions again at Lake Erie's depth, 19 m),
//! the assessment and its rendering separately; and the 1000-footer wholly
//! at h/T = 2 (`--water-depth`, Lake Erie's own depth left out).

use criterion::{criterion_group, criterion_main, Criterion};
use springing::assessment::Assessment;
use springing::ship::Ship;
use std::fmt::Write;

fn barge_text() -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/box-barge.toml");
    let mut text = std::fs::read_to_string(path)
        .expect("shipped file")
        .replace("stations = 21", "stations = 40")
        .replace("flexible_modes = 6", "flexible_modes = 4");
    text.push_str("\n[analysis.frequencies]\nmin = 0.1\nmax = 3.0\ncount = 200\n");
    for speed in [0.0, 6.0, 12.0] {
        for heading in [180.0, 135.0, 90.0, 45.0, 0.0] {
            let _ = write!(
                text,
                "\n[[condition]]\nspeed_knots = {speed}\nheading_deg = {heading}\n"
            );
        }
    }
    for (hs, tp) in [(1.0, 5.0), (2.0, 6.5), (3.0, 8.0), (4.0, 9.5)] {
        let _ = write!(
            text,
            "\n[[sea_state]]\nname = \"Hs {hs}\"\nspectrum = \"jonswap\"\nsignificant_height = {hs}\npeak_period = {tp}\n"
        );
    }
    text.push_str(
        "\n[fatigue]\nsection_modulus = 1.5\n[fatigue.sn_curve]\nm = 3.0\nlog_a = 12.164\n",
    );
    text
}

fn full_run(c: &mut Criterion) {
    let path = std::path::Path::new("bench-barge.toml");
    let barge = Ship::from_toml(&barge_text(), path).expect("valid");
    let mut group = c.benchmark_group("run");
    group.sample_size(10);
    group.bench_function(
        "box barge, 4 modes, 40 stations, 15 conditions, 4 seas",
        |b| b.iter(|| Assessment::new(&barge, &|_, _, _| {}).expect("runs")),
    );
    let a = Assessment::new(&barge, &|_, _, _| {}).expect("runs");
    group.bench_function("render every output file (box barge)", |b| {
        b.iter(|| springing::report::run::outputs(&a).expect("renders"))
    });
    for stem in ["great-lakes-1000ft", "great-lakes-730ft"] {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("ships")
            .join(format!("{stem}.toml"));
        let ship = Ship::from_file(&path).expect("shipped file");
        group.bench_function(format!("{stem} as shipped"), |b| {
            b.iter(|| Assessment::new(&ship, &|_, _, _| {}).expect("runs"))
        });
        let a = Assessment::new(&ship, &|_, _, _| {}).expect("runs");
        group.bench_function(format!("render every output file ({stem})"), |b| {
            b.iter(|| springing::report::run::outputs(&a).expect("renders"))
        });
        if stem == "great-lakes-1000ft" {
            // The same file at h/T = 2 (Lake Erie's mean depth for this draft).
            let draft = ship.hull.as_ref().expect("hull").draft;
            let mut shallow = ship
                .clone()
                .at_depth(Some(2.0 * draft), "--water-depth")
                .expect("valid depth");
            // Lake Erie's own depth left out: the whole file at one depth.
            for area in shallow.route.iter_mut().flat_map(|r| r.areas.iter_mut()) {
                area.water_depth = None;
            }
            group.bench_function(format!("{stem} at h/T = 2"), |b| {
                b.iter(|| Assessment::new(&shallow, &|_, _, _| {}).expect("runs"))
            });
        }
    }
    group.finish();
}

criterion_group!(benches, full_run);
criterion_main!(benches);
