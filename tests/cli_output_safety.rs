//! The output-folder guarantees of `loft` (docs/cli.md, "Output folders"),
//! through the built binary: a user's files are never deleted, names from
//! files and flags cannot point outside `out/`, concurrent writers of one
//! folder cannot both claim success, and interrupted runs leave nothing
//! behind (or, when killed outright, nothing the next run does not remove).

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

mod common;

use common::{assert_error, loft_with, Run};

fn loft_in(dir: &Path, args: &[&str]) -> Run {
    loft_with(Some(dir), args, None)
}

/// A scenario file: the paper scenario cut to 4 control steps, named `name`.
fn scenario(dir: &Path, file: &str, name: &str) -> String {
    let path = dir.join(file);
    fs::write(
        &path,
        format!("name = {name:?}\n[simulation]\nt_max = 1.5\n"),
    )
    .unwrap();
    path.display().to_string()
}

fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// A folder of the user's: `thesis.txt` and `sub/data.csv`.
fn users_folder(dir: &Path, name: &str) -> PathBuf {
    let d = dir.join(name);
    fs::create_dir_all(d.join("sub")).unwrap();
    fs::write(d.join("thesis.txt"), "x").unwrap();
    fs::write(d.join("sub/data.csv"), "y").unwrap();
    d
}

fn assert_users_folder_intact(d: &Path) {
    assert_eq!(fs::read_to_string(d.join("thesis.txt")).unwrap(), "x");
    assert_eq!(fs::read_to_string(d.join("sub/data.csv")).unwrap(), "y");
    assert_eq!(entries(d), ["sub", "thesis.txt"]);
}

#[test]
fn out_never_replaces_a_users_folder_without_force() {
    let dir = tempfile::tempdir().unwrap();
    let s = scenario(dir.path(), "s.toml", "short");
    let d = users_folder(dir.path(), "d");
    let r = loft_in(
        dir.path(),
        &[
            "fly",
            "--algorithm",
            "constant",
            "--scenario",
            &s,
            "--out",
            "d",
        ],
    );
    assert_error(
        &r,
        &["refusing to write d", "not a loft output folder", "--force"],
    );
    assert_users_folder_intact(&d);
    // The same for every command that writes a folder.
    for args in [
        vec![
            "paper",
            "--seeds",
            "1",
            "--algorithms",
            "constant",
            "--scenario",
            &s,
        ],
        vec![
            "compare",
            "--problems",
            "zdt1",
            "--algorithms",
            "nsga2",
            "--seeds",
            "1",
        ],
        vec![
            "snapshot",
            "--times",
            "2.5",
            "--repeats",
            "1",
            "--algorithms",
            "constant",
        ],
    ] {
        let mut args = args.clone();
        args.extend(["--out", "d", "--quiet"]);
        let r = loft_in(dir.path(), &args);
        assert_error(&r, &["refusing to write d"]);
        assert_users_folder_intact(&d);
    }
    // Nothing else was left beside it (no staging folder, no lock file).
    assert_eq!(entries(dir.path()), ["d", "s.toml"]);

    // --force replaces it, and says so.
    let r = loft_in(
        dir.path(),
        &[
            "fly",
            "--algorithm",
            "constant",
            "--scenario",
            &s,
            "--out",
            "d",
            "--force",
        ],
    );
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stdout.contains("--force"), "{}", r.stdout);
    assert!(d.join("flight.csv").is_file() && !d.join("thesis.txt").exists());
}

#[test]
fn a_loft_folder_is_replaced_by_the_next_run_but_not_once_the_user_added_a_file() {
    let dir = tempfile::tempdir().unwrap();
    let s = scenario(dir.path(), "s.toml", "short");
    let fly = [
        "fly",
        "--algorithm",
        "constant",
        "--scenario",
        &s,
        "--out",
        "f",
    ];
    let r = loft_in(dir.path(), &fly);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(dir.path().join("f/loft-manifest.json").is_file());
    let r = loft_in(dir.path(), &fly);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(
        r.stdout.contains("replaced the previous loft output"),
        "{}",
        r.stdout
    );

    fs::write(dir.path().join("f/my-notes.md"), "keep me").unwrap();
    let r = loft_in(dir.path(), &fly);
    assert_error(&r, &["my-notes.md", "which loft did not write"]);
    assert_eq!(
        fs::read_to_string(dir.path().join("f/my-notes.md")).unwrap(),
        "keep me"
    );
}

#[test]
fn names_from_scenario_files_and_flags_cannot_leave_out() {
    let dir = tempfile::tempdir().unwrap();
    // Another experiment's results, which no name may delete.
    let other = dir.path().join("out/other");
    fs::create_dir_all(&other).unwrap();
    fs::write(other.join("runs.csv"), "precious").unwrap();
    let outside = users_folder(dir.path(), "outside");
    let absolute = outside.display().to_string();
    for name in [
        "",
        "..",
        "../escape",
        "../outside",
        absolute.as_str(),
        "a/b",
        ".hidden",
    ] {
        let s = scenario(dir.path(), "bad.toml", name);
        let r = loft_in(
            dir.path(),
            &[
                "paper",
                "--seeds",
                "1",
                "--algorithms",
                "constant",
                "--scenario",
                &s,
                "--quiet",
            ],
        );
        assert_error(&r, &["invalid scenario field `name`", "--out"]);
    }
    for name in ["", "..", "../escape", "/tmp"] {
        let r = loft_in(
            dir.path(),
            &[
                "compare",
                "--problems",
                "zdt1",
                "--seeds",
                "1",
                "--name",
                name,
                "--quiet",
            ],
        );
        assert_error(&r, &["invalid --name"]);
    }
    assert_eq!(
        fs::read_to_string(other.join("runs.csv")).unwrap(),
        "precious"
    );
    assert_eq!(entries(&dir.path().join("out")), ["other"]);
    assert_users_folder_intact(&outside);
    assert!(!dir.path().join("escape").exists());
}

#[test]
fn a_second_writer_of_a_busy_folder_fails_and_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let s = scenario(dir.path(), "s.toml", "short");
    let target = dir.path().join("same");
    // This process holds the folder, as a running `loft` would.
    let holder =
        loft::harness::OutputFolder::begin(&target, loft::harness::Overwrite::LoftOnly).unwrap();
    let fly = [
        "fly",
        "--algorithm",
        "constant",
        "--scenario",
        &s,
        "--out",
        "same",
    ];
    let r = loft_in(dir.path(), &fly);
    assert_error(&r, &["same is being written by another loft process"]);
    holder.write("mine.txt", "first").unwrap();
    holder.commit().unwrap();
    // Once the first writer is done, the next one may replace its output.
    let r = loft_in(dir.path(), &fly);
    assert_eq!(r.code, 0, "{}", r.stderr);
}

#[test]
fn concurrent_writers_never_both_claim_a_folder_only_one_of_them_wrote() {
    let dir = tempfile::tempdir().unwrap();
    let s = scenario(dir.path(), "s.toml", "short");
    for _ in 0..8 {
        let spawn = || {
            Command::new(env!("CARGO_BIN_EXE_loft"))
                .args([
                    "fly",
                    "--algorithm",
                    "constant",
                    "--scenario",
                    &s,
                    "--out",
                    "same",
                ])
                .current_dir(dir.path())
                .stdout(Stdio::piped())
                .stderr(Stdio::piped())
                .spawn()
                .unwrap()
        };
        let (a, b) = (spawn(), spawn());
        let (a, b) = (a.wait_with_output().unwrap(), b.wait_with_output().unwrap());
        let mut successes = 0;
        for out in [&a, &b] {
            let stderr = String::from_utf8_lossy(&out.stderr);
            match out.status.code() {
                Some(0) => successes += 1,
                // The only acceptable failure: the other process held the folder.
                Some(2) => assert!(stderr.contains("being written by another"), "{stderr}"),
                other => panic!("exit {other:?}: {stderr}"),
            }
        }
        assert!(successes >= 1);
        // Whatever happened, the folder is one complete flight and nothing is left beside it.
        assert!(dir.path().join("same/flight.csv").is_file());
        assert!(dir.path().join("same/loft-manifest.json").is_file());
        assert_eq!(entries(dir.path()), ["s.toml", "same"]);
    }
}

/// Starts a long `loft paper` into `out/long` and waits until its staging
/// folder exists.
#[cfg(unix)]
fn start_long_run(dir: &Path) -> std::process::Child {
    let child = Command::new(env!("CARGO_BIN_EXE_loft"))
        .args([
            "paper",
            "--seeds",
            "200",
            "--threads",
            "1",
            "--quiet",
            "--out",
            "out/long",
        ])
        .current_dir(dir)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let staging = format!(".long.partial-{}", child.id());
    let deadline = Instant::now() + Duration::from_secs(60);
    while !dir.join("out").join(&staging).is_dir() {
        assert!(Instant::now() < deadline, "no staging folder appeared");
        std::thread::sleep(Duration::from_millis(20));
    }
    child
}

#[cfg(unix)]
fn signal(child: &std::process::Child, name: &str) {
    let ok = Command::new("kill")
        .args([&format!("-{name}"), &child.id().to_string()])
        .status()
        .unwrap()
        .success();
    assert!(ok, "kill -{name}");
}

#[cfg(unix)]
#[test]
fn sigint_and_sigterm_remove_the_staging_folder() {
    use std::os::unix::process::ExitStatusExt;
    for (name, number) in [("INT", 2), ("TERM", 15)] {
        let dir = tempfile::tempdir().unwrap();
        let mut child = start_long_run(dir.path());
        signal(&child, name);
        let status = child.wait().unwrap();
        assert_eq!(
            status.signal(),
            Some(number),
            "ends as the signal would: {status:?}"
        );
        assert!(
            entries(&dir.path().join("out")).is_empty(),
            "{:?}",
            entries(&dir.path().join("out"))
        );
    }
}

#[cfg(unix)]
#[test]
fn the_next_run_removes_what_a_killed_run_left() {
    let dir = tempfile::tempdir().unwrap();
    let mut child = start_long_run(dir.path());
    signal(&child, "KILL");
    child.wait().unwrap();
    let left = entries(&dir.path().join("out"));
    assert!(
        left.iter().any(|n| n.starts_with(".long.partial-")),
        "{left:?}"
    );
    // A staging folder of an older loft without a lock file, too.
    fs::create_dir(dir.path().join("out/.other.partial-4242")).unwrap();
    fs::write(
        dir.path().join("out/.other.partial-4242/flight.csv"),
        "trunc",
    )
    .unwrap();
    let s = scenario(dir.path(), "s.toml", "short");
    let r = loft_in(
        dir.path(),
        &[
            "fly",
            "--algorithm",
            "constant",
            "--scenario",
            &s,
            "--out",
            "out/next",
        ],
    );
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(entries(&dir.path().join("out")), ["next"]);
}
