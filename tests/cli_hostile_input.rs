//! Hostile input and hostile surroundings for the `loft` binary: every case
//! is a typed one-line error (exit 2) or the right answer, never a panic
//! (exit 101), an abort (134), a hang or a half-written output.

use std::fs::{self, File};
use std::path::Path;
use std::process::{Command, Stdio};

mod common;

use common::{assert_error, loft_with, Run};

fn loft(args: &[&str]) -> Run {
    loft_with(None, args, None)
}

fn loft_in(dir: &Path, args: &[&str]) -> Run {
    loft_with(Some(dir), args, None)
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    fs::write(&path, text).unwrap();
    path.display().to_string()
}

fn short_scenario(dir: &Path) -> String {
    write(
        dir,
        "short.toml",
        "name = \"short\"\n[simulation]\nt_max = 1.5\n",
    )
}

/// A 100,000-row CSV: its `rank` output is far larger than a pipe's buffer.
fn big_csv(dir: &Path) -> String {
    let text: String = (0..100_000)
        .map(|i| format!("{i},{}\n", 100_000 - i))
        .collect();
    write(dir, "big.csv", &text)
}

#[test]
fn a_closed_stdout_pipe_ends_quietly() {
    let dir = tempfile::tempdir().unwrap();
    let big = big_csv(dir.path());
    let mut child = Command::new(env!("CARGO_BIN_EXE_loft"))
        .args(["rank", &big])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // The reader goes away before anything is written, as `| head -0` would.
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[cfg(target_os = "linux")]
#[test]
fn a_full_stdout_is_an_error_and_a_full_or_closed_stderr_never_stops_a_run() {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_loft"))
        .arg("list")
        .stdout(File::create("/dev/full").unwrap())
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.starts_with("error: cannot write to stdout"),
        "{stderr}"
    );

    // Progress lines into a full stderr: the experiment completes.
    let scenario = short_scenario(dir.path());
    let paper = [
        "paper",
        "--seeds",
        "2",
        "--algorithms",
        "constant",
        "--scenario",
        &scenario,
    ];
    let status = Command::new(env!("CARGO_BIN_EXE_loft"))
        .args(paper)
        .args(["--out", "full"])
        .current_dir(dir.path())
        .stdout(Stdio::null())
        .stderr(File::create("/dev/full").unwrap())
        .status()
        .unwrap();
    assert_eq!(status.code(), Some(0));
    assert!(dir.path().join("full/summary.md").is_file());

    // ... and into a closed pipe.
    let mut child = Command::new(env!("CARGO_BIN_EXE_loft"))
        .args(paper)
        .args(["--out", "closed"])
        .current_dir(dir.path())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stderr.take());
    assert_eq!(child.wait().unwrap().code(), Some(0));
    assert!(dir.path().join("closed/summary.md").is_file());
}

#[test]
fn sizes_that_cannot_fit_in_memory_are_refused_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "f.csv", "0,1\n1,0\n");
    let max = "18446744073709551615";
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["igd", &f, "--problem", "zdt1", "--points", max],
            "invalid --points",
        ),
        (vec!["paper", "--seeds", max], "invalid --seeds"),
        (
            vec!["paper", "--seeds", "100000000"],
            "invalid --seeds `100000000`",
        ),
        (vec!["compare", "--seeds", max], "invalid --seeds"),
        (
            vec!["compare", "--front-points", max],
            "invalid --front-points",
        ),
        (
            vec!["compare", "--evaluations", max],
            "invalid --evaluations",
        ),
        (
            vec!["compare", "--problems", "dtlz2:100000"],
            "invalid --problems `dtlz2:100000`",
        ),
        (
            vec!["snapshot", "--reference-multiplier", max],
            "invalid --reference-multiplier",
        ),
        (
            vec!["snapshot", "--reference-multiplier", "1000000"],
            "between 1 and 10000",
        ),
    ];
    for (mut args, message) in cases {
        if args[0] != "igd" {
            args.push("--quiet");
        }
        let r = loft_in(dir.path(), &args);
        assert_error(&r, &[message]);
        assert!(!dir.path().join("out").exists(), "{args:?} wrote something");
    }
    // The check that decides is the cheap one: the column count comes before
    // a true front of 100,000 objectives is built.
    let r = loft_in(dir.path(), &["igd", &f, "--problem", "dtlz2:100000"]);
    assert_error(&r, &["--problem", "100000 objectives", "2 columns"]);
}

#[test]
fn thread_counts_are_bounded_and_checked_first() {
    let dir = tempfile::tempdir().unwrap();
    for args in [
        vec!["paper", "--threads", "100000"],
        vec!["compare", "--threads", "100000"],
        vec!["snapshot", "--threads", "0"],
        vec!["paper", "--threads", "0"],
    ] {
        let r = loft_in(dir.path(), &args);
        assert_error(&r, &["invalid --threads"]);
    }
    for value in ["100000", "abc", "-3"] {
        let out = Command::new(env!("CARGO_BIN_EXE_loft"))
            .args(["snapshot", "--quiet"])
            .env("RAYON_NUM_THREADS", value)
            .current_dir(dir.path())
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2));
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            stderr.starts_with("error: invalid RAYON_NUM_THREADS"),
            "{stderr}"
        );
    }
    assert!(!dir.path().join("out").exists());
}

#[test]
fn csv_input_with_byte_order_marks_other_separators_and_control_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let bom = write(dir.path(), "bom.csv", "\u{feff}0,1\n1,0\n");
    let r = loft(&["rank", &bom]);
    assert_eq!((r.code, r.stdout.as_str()), (0, "1\n1\n"), "{}", r.stderr);
    let semicolons = write(dir.path(), "semi.csv", "0;1\n");
    assert_error(
        &loft(&["rank", &semicolons]),
        &["semi.csv: row 1", "separated by `;`"],
    );
    let tabs = write(dir.path(), "tabs.csv", "0\t1\n1\t0\n");
    assert_error(&loft(&["rank", &tabs]), &["separated by tabs"]);
    let quoted = write(dir.path(), "quoted.csv", "\"f1\",\"f2\"\n\"0\",\"1\"\n");
    let r = loft(&["nondominated", &quoted]);
    assert_eq!(
        (r.code, r.stdout.as_str()),
        (0, "f1,f2\n\"0\",\"1\"\n"),
        "{}",
        r.stderr
    );
    let control = write(dir.path(), "ctl.csv", "0,1\n1,\u{1b}[2J\u{0}\n");
    let r = loft(&["rank", &control]);
    assert_error(&r, &["ctl.csv: row 2, column 2", "\\u{1b}[2J\\0"]);
    assert!(
        !r.stderr.trim_end().chars().any(|c| c.is_control()),
        "{:?}",
        r.stderr
    );
    fs::write(dir.path().join("latin1.csv"), b"0,1\n\xe9,0\n").unwrap();
    let latin1 = dir.path().join("latin1.csv").display().to_string();
    assert_error(&loft(&["rank", &latin1]), &["line 2 is not valid UTF-8"]);
}

#[test]
fn negative_numbers_after_a_space_are_values() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "neg.csv", "-2,-2\n");
    let r = loft(&["hv", &f, "--ref", "-1,-1"]);
    assert_eq!((r.code, r.stdout.as_str()), (0, "1\n"), "{}", r.stderr);
    // A negative count is a value of the right flag, refused by its type.
    assert_error(&loft(&["paper", "--seeds", "-1"]), &["'-1'", "--seeds"]);
    assert_error(
        &loft(&["compare", "--population", "-4"]),
        &["'-4'", "--population"],
    );
    assert_error(&loft(&["fly", "--jitter", "-2"]), &["--jitter"]);
}

#[test]
fn errors_name_the_option_that_is_wrong() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "f.csv", "0,1\n1,0\n");
    assert_error(
        &loft(&["compare", "--population", "0"]),
        &["invalid --population `0`"],
    );
    assert_error(
        &loft(&["compare", "--population", "3"]),
        &["invalid --population `3`", "even"],
    );
    assert_error(
        &loft(&["hv", &f, "--problem", "dtlz2"]),
        &["invalid --problem `dtlz2`", "3 objectives"],
    );
    assert_error(
        &loft(&["hv", &f, "--problem", "zdt1", "--ref", "1,1"]),
        &["--ref and --problem cannot be given together"],
    );
    assert_error(
        &loft(&["igd", &f, "--problem", "zdt1", "--front", &f]),
        &["--front and --problem cannot be given together"],
    );
    assert_error(
        &loft(&["compare", "--problems", "zdt1,ZDT1"]),
        &["same problem"],
    );
    assert_error(
        &loft(&["compare", "--algorithms", "nsga2,mpio,nsga2"]),
        &["named twice"],
    );
}

#[test]
fn huge_values_print_in_exponent_notation() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "huge.csv", "1e300,0\n0,1e300\n");
    let r = loft(&["crowding", &f]);
    assert_eq!(r.stdout, "inf\ninf\n");
    // HV = 3e-200 exactly: 2e-100 × 2e-100 minus the 1e-100 × 1e-100 corner.
    let tiny = write(dir.path(), "tiny.csv", "0,1e-100\n1e-100,0\n");
    let r = loft(&["hv", &tiny, "--ref", "2e-100,2e-100"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let value: f64 = r.stdout.trim().parse().unwrap();
    assert!((value - 3e-200).abs() < 1e-212, "{}", r.stdout);
    assert!(
        r.stdout.len() < 30 && r.stdout.contains("e-"),
        "{}",
        r.stdout
    );
}

#[test]
fn exact_hypervolume_is_bounded_and_monte_carlo_is_an_explicit_option() {
    let dir = tempfile::tempdir().unwrap();
    // 100 points in 15 objectives: the exact value would take far beyond a minute.
    let rows: String = (0..100)
        .map(|i| {
            (0..15)
                .map(|k| format!("{}", ((i * 7 + k * 13) % 97) as f64 / 97.0))
                .collect::<Vec<_>>()
                .join(",")
                + "\n"
        })
        .collect();
    let f = write(dir.path(), "h15.csv", &rows);
    let reference = vec!["1.1"; 15].join(",");
    let started = std::time::Instant::now();
    let r = loft(&["hv", &f, "--ref", &reference]);
    assert_error(&r, &["too costly", "--monte-carlo"]);
    assert!(started.elapsed().as_secs() < 10, "refused at once");
    let r = loft(&[
        "hv",
        &f,
        "--ref",
        &reference,
        "--monte-carlo",
        "20000",
        "--seed",
        "5",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let again = loft(&[
        "hv",
        &f,
        "--ref",
        &reference,
        "--monte-carlo",
        "20000",
        "--seed",
        "5",
    ]);
    assert_eq!(r.stdout, again.stdout, "a function of the seed");
    let (value, error) = r.stdout.trim().split_once(" ± ").unwrap();
    let (value, error): (f64, f64) = (value.parse().unwrap(), error.parse().unwrap());
    assert!(value > 0.0 && error > 0.0 && error < value, "{}", r.stdout);
    // On a small set the estimate agrees with the exact value (3.25, algorithms.md §10).
    let small = write(dir.path(), "z.csv", "0,1\n0.5,0.5\n1,0\n");
    let r = loft(&["hv", &small, "--ref", "2,2", "--monte-carlo", "200000"]);
    let (value, error) = r.stdout.trim().split_once(" ± ").unwrap();
    let (value, error): (f64, f64) = (value.parse().unwrap(), error.parse().unwrap());
    assert!((value - 3.25).abs() < 5.0 * error, "{value} ± {error}");
    assert_error(
        &loft(&["hv", &small, "--ref", "2,2", "--monte-carlo", "0"]),
        &["invalid --monte-carlo `0`"],
    );
    assert_error(
        &loft(&["hv", &small, "--ref", "2,2", "--seed", "3"]),
        &["required arguments were not provided: --monte-carlo"],
    );
}

#[test]
fn toml_errors_are_one_line_naming_file_line_column_and_cause() {
    let dir = tempfile::tempdir().unwrap();
    let s = write(
        dir.path(),
        "bad.toml",
        "name = \"x\"\n[simulation]\nfoo = 1\n",
    );
    let r = loft_in(dir.path(), &["fly", "--scenario", &s]);
    assert_error(&r, &["bad.toml: line 3, column 1: unknown field `foo`"]);
}
