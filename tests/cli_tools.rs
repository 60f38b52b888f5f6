//! The CSV tools of the `loft` command line: success paths and every error
//! path (one line on stderr naming file, row and column; exit code 2).

mod common;

use common::{assert_error, loft_with, Run};

fn loft(args: &[&str], stdin: Option<&str>) -> Run {
    loft_with(None, args, stdin)
}

fn write(dir: &tempfile::TempDir, name: &str, text: &str) -> String {
    let path = dir.path().join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

/// The crowding test vector of the spec (algorithms.md §10) plus a dominated pair.
const POINTS: &str = "f1,f2\n0,1\n0.2,0.7\n0.5,0.4\n0.6,0.35\n1,0\n2,2\n3,1.5\n";

#[test]
fn rank_nondominated_and_crowding() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(&dir, "p.csv", POINTS);
    let r = loft(&["rank", &file], None);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(r.stdout, "1\n1\n1\n1\n1\n2\n2\n");
    let r = loft(&["nondominated", &file], None);
    assert_eq!(r.stdout, "f1,f2\n0,1\n0.2,0.7\n0.5,0.4\n0.6,0.35\n1,0\n");
    let r = loft(&["crowding", &file], None);
    let values: Vec<&str> = r.stdout.lines().collect();
    assert_eq!(values.len(), 7);
    assert_eq!(
        (values[0], values[4], values[5], values[6]),
        ("inf", "inf", "inf", "inf")
    );
    for (text, want) in values[1..4].iter().zip([1.1, 0.75, 0.9]) {
        assert!(
            (text.parse::<f64>().unwrap() - want).abs() < 1e-12,
            "{text}"
        );
    }
    // Standard input, no header, three objectives.
    let r = loft(&["rank", "-"], Some("1,2,3\n3,2,1\n4,4,4\n"));
    assert_eq!(r.stdout, "1\n1\n2\n");
}

#[test]
fn hv_and_igd() {
    let dir = tempfile::tempdir().unwrap();
    // algorithms.md §10: HV of {(0,1),(0.5,0.5),(1,0)} with r = (2,2) is 3.25.
    let front = write(&dir, "z.csv", "0,1\n0.5,0.5\n1,0\n");
    let r = loft(&["hv", &front, "--ref", "2,2"], None);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!((r.stdout.trim().parse::<f64>().unwrap() - 3.25).abs() < 1e-12);
    // A = {(0.1,0.9),(0.6,0.6)} against Z: IGD = 0.3346509892, IGD+ = 0.2804737854.
    let a = write(&dir, "a.csv", "0.1,0.9\n0.6,0.6\n");
    let r = loft(&["igd", &a, "--front", &front], None);
    assert!(
        (r.stdout.trim().parse::<f64>().unwrap() - 0.334_650_989_2).abs() < 1e-9,
        "{}",
        r.stdout
    );
    let r = loft(&["igd", &a, "--front", &front, "--plus"], None);
    assert!((r.stdout.trim().parse::<f64>().unwrap() - 0.280_473_785_4).abs() < 1e-9);
    // The true front of ZDT1 from the registry: a point on it has IGD near 0 only
    // if it is the whole front, so compare against a far point instead.
    let r = loft(&["igd", &a, "--problem", "zdt1", "--points", "101"], None);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let igd: f64 = r.stdout.trim().parse().unwrap();
    assert!(igd > 0.0 && igd < 1.0);
    let r = loft(&["hv", &a, "--problem", "zdt1"], None);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stdout.trim().parse::<f64>().unwrap() > 0.0);
}

#[test]
fn malformed_files_name_file_row_and_column() {
    let dir = tempfile::tempdir().unwrap();
    let ragged = write(&dir, "ragged.csv", "0,1\n1\n");
    assert_error(
        &loft(&["rank", &ragged], None),
        &["ragged.csv", "row 2", "1 columns", "row 1 has 2"],
    );
    let text = write(&dir, "text.csv", "f1,f2\n0,1\n0,abc\n");
    assert_error(
        &loft(&["crowding", &text], None),
        &["text.csv", "row 3, column 2", "`abc` is not a number"],
    );
    let nan = write(&dir, "nan.csv", "0,1\nNaN,1\n");
    assert_error(
        &loft(&["nondominated", &nan], None),
        &["nan.csv", "row 2, column 1", "not finite"],
    );
    let inf = write(&dir, "inf.csv", "0,inf\n");
    assert_error(
        &loft(&["hv", &inf, "--ref", "1,1"], None),
        &["inf.csv", "row 1, column 2", "not finite"],
    );
    let empty = write(&dir, "empty.csv", "");
    assert_error(
        &loft(&["rank", &empty], None),
        &["empty.csv", "no data rows"],
    );
    let header_only = write(&dir, "header.csv", "f1,f2\n");
    assert_error(
        &loft(&["rank", &header_only], None),
        &["header.csv", "no data rows"],
    );
    let missing = dir.path().join("missing.csv").display().to_string();
    assert_error(
        &loft(&["rank", &missing], None),
        &["missing.csv", "cannot read"],
    );
    assert_error(
        &loft(&["rank", "-"], Some("1,2\n3\n")),
        &["<stdin>", "row 2"],
    );
}

#[test]
fn bad_options_of_the_indicator_tools() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(&dir, "p.csv", "0,1\n1,0\n");
    assert_error(&loft(&["hv", &file], None), &["missing --ref"]);
    assert_error(
        &loft(&["hv", &file, "--ref", "1.1,x"], None),
        &["--ref", "item 2 (`x`) is not a finite number"],
    );
    assert_error(
        &loft(&["hv", &file, "--ref", "1,1,1"], None),
        &["--ref", "with 3 values", "p.csv has 2 objective columns"],
    );
    assert_error(
        &loft(&["hv", &file, "--problem", "zdt9"], None),
        &["zdt9", "zdt1"],
    );
    assert_error(
        &loft(&["igd", &file], None),
        &["missing --front or --problem"],
    );
    assert_error(
        &loft(&["igd", &file, "--problem", "dtlz2:3"], None),
        &[
            "invalid --problem `dtlz2:3`",
            "3 objectives",
            "p.csv has 2 columns",
        ],
    );
    assert_error(
        &loft(&["igd", &file, "--problem", "zdt1", "--points", "0"], None),
        &["--points"],
    );
    let missing = dir.path().join("nofront.csv").display().to_string();
    assert_error(
        &loft(&["igd", &file, "--front", &missing], None),
        &["nofront.csv", "cannot read"],
    );
}

#[test]
fn bad_flags_and_the_listing() {
    assert_error(
        &loft(&["bogus"], None),
        &["unrecognized subcommand 'bogus'"],
    );
    assert_error(&loft(&["rank"], None), &["required"]);
    assert_error(
        &loft(&["paper", "--seeds", "x"], None),
        &["--seeds", "invalid"],
    );
    assert_error(&loft(&["paper", "--nope"], None), &["--nope"]);
    let r = loft(&["list"], None);
    assert_eq!(r.code, 0);
    for name in [
        "hmpio", "mpio", "nsga2", "constant", "zdt1", "dtlz2", "osy", "paper",
    ] {
        assert!(r.stdout.contains(name), "list lacks {name}");
    }
    let r = loft(&["--help"], None);
    assert_eq!(r.code, 0);
    assert!(r.stdout.contains("paper") && r.stdout.contains("snapshot"));
    let r = loft(&["--version"], None);
    assert_eq!(r.code, 0);
    assert!(r.stdout.starts_with("loft "));
}
