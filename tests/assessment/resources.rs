//! The resource estimate stops a run that cannot finish, before computing.

use springing::assessment::resources::{Estimate, Limits};
use springing::assessment::Assessment;
use springing::ship::{FrequencyGrid, Ship};
use springing::Error;
use std::path::Path;

fn thousand_footer() -> Ship {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    Ship::from_file(&root.join("ships/great-lakes-1000ft.toml")).expect("shipped file")
}

/// A file of 100 000 wave frequencies is refused before any solve, with
/// the estimate and the option that lifts the limit; the shipped file is
/// far below the limits.
#[test]
fn a_huge_grid_stops_before_computing() {
    let mut ship = thousand_footer();
    let small = Estimate::of(&ship, 30);
    assert!(
        small.memory_bytes < 0.5e9 && small.output_bytes < 0.1e9,
        "{small:?}"
    );
    assert!(Limits::default().check(&small).is_ok());
    ship.analysis.frequencies = Some(FrequencyGrid::new(0.1, 4.0, 100_000, ["", "", ""]).unwrap());
    let started = std::time::Instant::now();
    let result = Assessment::new(&ship, &|_, _, _| {
        panic!("no progress: nothing may be solved")
    });
    match result {
        Err(e @ Error::TooLarge { .. }) => {
            let text = e.to_string();
            println!("{text} ({:.3} s)", started.elapsed().as_secs_f64());
            assert!(
                text.contains("GB of memory") && text.contains("--max-memory-gb"),
                "{text}"
            );
            // 18 in deep water and the route's 12 again at Lake Erie's depth.
            assert!(text.contains("30 wave directions"), "{text}");
        }
        Err(e) => panic!("wrong error: {e}"),
        Ok(_) => panic!("accepted a 100 000-frequency run"),
    }
}
