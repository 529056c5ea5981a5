//! `springing validate`'s cases (src/validation.rs) all pass, and the
//! committed `reports/validation/` is what the code produces now.

use springing::report::validation::outputs;
use springing::validation::run;
use std::path::Path;

#[test]
fn every_validation_case_passes_and_the_committed_report_is_current() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let v = run(root).expect("runs");
    for c in &v.cases {
        for r in &c.rows {
            println!(
                "{}: {} — engine {:.6e}, reference {:.6e}, error {:.2e} (tol {:.1e})",
                c.id, r.quantity, r.engine, r.reference, r.error, r.tolerance
            );
        }
        assert!(c.pass(), "case {} fails", c.id);
        assert!(!c.source.is_empty() && !c.tolerance_reason.is_empty());
    }
    let files = outputs(&v).expect("renders");
    let md = &files[0];
    assert_eq!(md.name, "validation.md");
    for f in &files[1..] {
        assert!(
            md.contents.contains(&format!("({})", f.name)),
            "{} not linked",
            f.name
        );
        roxmltree::Document::parse(&f.contents).unwrap_or_else(|e| panic!("{}: {e}", f.name));
    }
    let committed = std::fs::read_to_string(root.join("reports/validation/validation.md"))
        .expect("committed validation.md");
    assert!(
        committed == md.contents,
        "reports/validation/validation.md is out of date: regenerate with `cargo run --release -- validate`"
    );
}
