//! Clean failure everywhere (issue [1/7] items 3–5): a closed stdout ends
//! quietly, a run that cannot finish or cannot be written stops before
//! computing, command-line mistakes are reported as such, parser messages
//! are in words, and progress reads in a log.

use super::{ship_path, springing, write_temp};
use std::io::Read;
use std::process::{Command, Stdio};

/// `springing modes FILE --json | head -c 100`: the reader stops after 100
/// bytes; the writer ends quietly (no panic, no error, exit 0).
#[test]
fn a_closed_stdout_ends_quietly() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_springing"))
        .args(["modes", &ship_path("great-lakes-1000ft.toml"), "--json"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    let mut first = [0u8; 100];
    child
        .stdout
        .take()
        .expect("stdout")
        .read_exact(&mut first)
        .expect("100 bytes");
    // The pipe's read end is closed here (dropped above).
    let out = child.wait_with_output().expect("wait");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert!(err.is_empty(), "{err}");
    assert_eq!(out.status.code(), Some(0), "{err}");
    assert!(String::from_utf8_lossy(&first).starts_with('{'));
}

/// A 100 000-frequency file is refused at once with the estimate and the
/// option that lifts the limit, and writes nothing.
#[test]
fn a_run_that_cannot_finish_stops_before_computing() {
    let text = std::fs::read_to_string(ship_path("great-lakes-1000ft.toml")).expect("read");
    let text = text.replacen(
        "[hull]",
        "[analysis.frequencies]\nmin = 0.1\nmax = 4.0\ncount = 100000\n\n[hull]",
        1,
    );
    let ship = write_temp("huge.toml", &text);
    let dir = std::env::temp_dir().join(format!("springing-huge-{}", std::process::id()));
    let started = std::time::Instant::now();
    let out = springing(&[
        "run",
        &ship.display().to_string(),
        "--out",
        &dir.display().to_string(),
    ]);
    let seconds = started.elapsed().as_secs_f64();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("error: the run would need about")
            && err.contains("GB of memory (30 wave directions × ≈ 100240 wave frequencies), above the limit of 2 GB")
            && err.contains("raise the limit with --max-memory-gb"),
        "{err}"
    );
    assert!(
        !err.contains("section solves"),
        "computed before refusing: {err}"
    );
    assert!(!dir.exists(), "output written");
    println!("refused in {seconds:.2} s: {err}");
}

/// `--out` that cannot be written fails before computing, naming it.
#[test]
fn an_unwritable_output_directory_fails_before_computing() {
    let out = springing(&["run", &ship_path("box-barge.toml"), "--out", "/proc/nope"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("error: cannot write /proc/nope"), "{err}");
    assert!(
        !err.contains("section solves") && !err.contains("panicked"),
        "{err}"
    );
}

/// Mistakes on the command line are reported as command-line errors, not
/// as an invalid ship file.
#[test]
fn command_line_mistakes_are_command_line_errors() {
    let barge = ship_path("box-barge.toml");
    for (args, expected) in [
        (
            vec!["sections", &barge, "--count", "1"],
            "error: command line: --count = 1: a count from 2 to 100000",
        ),
        (
            vec!["modes", &barge, "--modes", "0"],
            "error: command line: --modes = 0: a number of flexible modes from 1 to 200",
        ),
        (
            vec!["modes", &barge, "--elements", "0"],
            "error: command line: --elements = 0: a number of elements from 1 to 20000",
        ),
        (
            vec!["coefficients", &barge, "--heading-deg", "400"],
            "error: command line: --heading-deg = 400: a heading in degrees from 0",
        ),
        (
            vec!["coefficients", &barge, "--speed-knots", "nan"],
            "error: command line: --speed-knots = NaN: a finite number",
        ),
        (
            vec!["sections", &barge, "--water-depth", "2"],
            "error: command line: --water-depth = 2: a depth greater than the draft 2.5 m: no water under the keel at 2 m",
        ),
        (
            vec!["coefficients", &barge, "--water-depth", "2.55"],
            "error: command line: --water-depth = 2.55: a keel clearance of at least 5 % of the draft 2.5 m (it is 2.0 %",
        ),
        (
            vec!["run", &barge, "--water-depth", "-3", "--out", "/nonexistent/never-written"],
            "error: command line: --water-depth = -3: a water depth in metres (positive; omit it for deep water)",
        ),
        (
            vec!["sections", &barge, "--water-depth", "5", "--method", "multipole"],
            "error: command line: --method = multipole: the close-fit method in finite depth",
        ),
    ] {
        let out = springing(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.contains(expected), "{args:?}: {err}");
        assert!(!err.contains("invalid ship file"), "{args:?}: {err}");
    }
    // Unknown options and bad values: clap's usage error, exit 2.
    let out = springing(&["run", &barge, "--max-memory-gb=-1"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("is not a positive number"));
}

/// Parser messages in words: the duplicated key and its table, a wrong type
/// as what was expected with its unit, keywords case-insensitive or with
/// the nearest name.
#[test]
fn parser_messages_are_in_words() {
    let text = std::fs::read_to_string(ship_path("great-lakes-1000ft.toml")).expect("read");
    let cases = [
        (
            text.replacen("length_pp = 301.3", "length_pp = 301.3\nlength_pp = 301.3", 1),
            ":12: ship.length_pp: duplicate key `length_pp` in [ship] (first given on line 11): each key may be given once",
        ),
        (
            text.replacen("heading_deg = 180.0", "heading_deg = \"head\"", 1),
            "condition[0].heading_deg: expected a number of degrees, found the text \"head\"",
        ),
        (
            text.replacen("elements = 120", "elements = 12.5", 1),
            "analysis.elements: expected a whole number, found the number `12.5`",
        ),
        (
            text.replacen("spectrum = \"jonswap\"", "spectrum = \"jonswapp\"", 1),
            "sea_state[0].spectrum: unknown spectrum \"jonswapp\": did you mean \"jonswap\"? (one of \"jonswap\", \"ittc\", \"pierson-moskowitz\")",
        ),
        (
            text.replacen("length_pp = 301.3", "lenght_pp = 301.3", 1),
            "did you mean `length_pp`?",
        ),
    ];
    for (file, expected) in cases {
        let path = write_temp("words.toml", &file);
        let out = springing(&["check", &path.display().to_string()]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{err}");
        assert!(err.contains(expected), "{expected}\nnot in: {err}");
    }
    // Case does not matter for keywords.
    let upper = text.replacen("spectrum = \"jonswap\"", "spectrum = \"JONSWAP\"", 1);
    let path = write_temp("upper.toml", &upper);
    assert!(springing(&["check", &path.display().to_string()])
        .status
        .success());
}

/// When stderr is a log (not a terminal), progress comes one line per
/// update, without carriage returns.
#[test]
fn progress_reads_in_a_log() {
    let dir = std::env::temp_dir().join(format!("springing-log-{}", std::process::id()));
    let out = springing(&[
        "run",
        &ship_path("box-barge.toml"),
        "--out",
        &dir.display().to_string(),
    ]);
    assert!(out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains('\r'), "{err:?}");
    let lines: Vec<&str> = err
        .lines()
        .filter(|l| l.starts_with("section solves: "))
        .collect();
    assert!(lines.len() >= 3 && lines.len() <= 12, "{err}");
    assert!(lines.last().is_some_and(|l| {
        let (done, total) = l["section solves: ".len()..].split_once('/').expect("n/m");
        done == total
    }));
    let _ = std::fs::remove_dir_all(dir);
}
