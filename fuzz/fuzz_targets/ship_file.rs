//! Fuzz target: arbitrary bytes as a ship file. Parsing and validation must
//! never panic (errors are fine); a file that validates with a small mesh
//! also goes through the dry-mode solver, which must not panic either.
//!
//! Run (needs a nightly toolchain and cargo-fuzz):
//!
//! ```sh
//! cargo install cargo-fuzz
//! mkdir -p fuzz/corpus/ship_file && cp ships/*.toml fuzz/corpus/ship_file/
//! cargo +nightly fuzz run ship_file fuzz/corpus/ship_file -- -max_total_time=1800
//! ```
#![no_main]

use libfuzzer_sys::fuzz_target;
use springing::beam::DryModes;
use springing::ship::Ship;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Ok(ship) = Ship::from_toml(&text, Path::new("fuzz.toml")) {
        let _ = ship.equilibrium();
        if ship.analysis.elements <= 60 && ship.analysis.flexible_modes <= 8 {
            let _ = DryModes::new(&ship.structure, &ship.analysis);
        }
    }
});
