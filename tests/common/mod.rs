//! Helpers shared by the command-line tests: running the `loft` binary and
//! checking its one-line errors.

use std::io::Write;
use std::path::Path;
use std::process::{Command, Stdio};

/// What one run of the binary produced.
pub struct Run {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
}

/// Runs `loft args` in `dir` (the current directory for `None`) with `stdin`
/// as its standard input (empty for `None`).
pub fn loft_with(dir: Option<&Path>, args: &[&str], stdin: Option<&str>) -> Run {
    let mut command = Command::new(env!("CARGO_BIN_EXE_loft"));
    command
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    if let Some(dir) = dir {
        command.current_dir(dir);
    }
    let mut child = command.spawn().expect("the loft binary runs");
    {
        let mut input = child.stdin.take().unwrap();
        if let Some(text) = stdin {
            input.write_all(text.as_bytes()).unwrap();
        }
    }
    let out = child.wait_with_output().unwrap();
    Run {
        code: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8(out.stdout).unwrap(),
        stderr: String::from_utf8(out.stderr).unwrap(),
    }
}

/// Asserts exit code 2, exactly one stderr line starting with `error: ` and
/// containing every piece, and nothing on stdout.
pub fn assert_error(run: &Run, pieces: &[&str]) {
    assert_eq!(run.code, 2, "stderr: {}", run.stderr);
    assert_eq!(
        run.stderr.lines().count(),
        1,
        "one line expected: {:?}",
        run.stderr
    );
    assert!(run.stderr.starts_with("error: "), "{}", run.stderr);
    for p in pieces {
        assert!(run.stderr.contains(p), "{:?} lacks {p:?}", run.stderr);
    }
    assert!(
        run.stdout.is_empty(),
        "nothing on stdout on error: {:?}",
        run.stdout
    );
}
