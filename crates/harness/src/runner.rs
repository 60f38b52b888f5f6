//! Running independent units of work in parallel, reproducibly, with progress.
//!
//! Every run is a pure function of its index (its seed is
//! `derive_seed(experiment_seed, &[run_index])`), runs execute on a rayon pool
//! and the results are collected **in index order**, so an experiment's
//! results are identical for any number of threads.

use std::io::IsTerminal;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use crate::error::{HarnessError, Result};

/// How to run an experiment: threads and progress display.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RunOptions {
    /// Worker threads (`None` = rayon's default, one per core).
    pub threads: Option<usize>,
    /// No progress output at all.
    pub quiet: bool,
}

impl RunOptions {
    /// Quiet runs on `threads` threads (tests use this).
    pub fn quiet_with_threads(threads: usize) -> Self {
        Self {
            threads: Some(threads),
            quiet: true,
        }
    }

    /// Progress on, `threads` threads (`None` = one per core).
    pub fn from_threads(threads: Option<usize>) -> Self {
        Self {
            threads,
            quiet: false,
        }
    }

    /// The number of worker threads these options ask for: `threads`, else
    /// `RAYON_NUM_THREADS`, else one per core. See [`resolve_threads`].
    ///
    /// # Errors
    /// As [`resolve_threads`].
    pub fn thread_count(&self) -> Result<usize> {
        resolve_threads(
            self.threads,
            std::env::var("RAYON_NUM_THREADS").ok().as_deref(),
        )
    }
}

/// Most worker threads an experiment may ask for, as a multiple of the cores:
/// results never depend on the thread count, and more threads than this only
/// add memory and scheduling cost.
pub const MAX_THREADS_PER_CORE: usize = 4;

fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// Resolves a thread count: `option` (the `--threads` flag) if given, else
/// the environment variable `RAYON_NUM_THREADS` (`env`), else one per core.
/// `RAYON_NUM_THREADS=0` means one per core, as rayon documents it.
///
/// # Errors
/// [`HarnessError::InvalidOption`] naming `--threads` or `RAYON_NUM_THREADS`
/// for 0 threads (the flag), a value that is not a whole number, or more than
/// [`MAX_THREADS_PER_CORE`] × the cores.
///
/// ```
/// use loft_harness::resolve_threads;
/// assert_eq!(resolve_threads(Some(2), Some("7"))?, 2);
/// assert_eq!(resolve_threads(None, Some("1"))?, 1);
/// assert!(resolve_threads(Some(0), None).is_err());
/// assert!(resolve_threads(None, Some("-3")).is_err());
/// assert!(resolve_threads(Some(100_000), None).is_err());
/// # Ok::<(), loft_harness::HarnessError>(())
/// ```
pub fn resolve_threads(option: Option<usize>, env: Option<&str>) -> Result<usize> {
    let cores = cores();
    let limit = MAX_THREADS_PER_CORE * cores;
    let invalid = |option: &str, value: String, reason: String| HarnessError::InvalidOption {
        option: option.into(),
        value,
        reason,
    };
    let too_many = |option: &str, n: usize| {
        invalid(
            option,
            n.to_string(),
            format!("at most {limit} threads ({MAX_THREADS_PER_CORE} per core, {cores} cores); results do not depend on the thread count"),
        )
    };
    if let Some(n) = option {
        return match n {
            0 => Err(invalid(
                "--threads",
                "0".into(),
                "at least one thread is needed".into(),
            )),
            n if n > limit => Err(too_many("--threads", n)),
            n => Ok(n),
        };
    }
    let Some(text) = env else {
        return Ok(cores);
    };
    let n: usize = text.trim().parse().map_err(|_| {
        invalid(
            "RAYON_NUM_THREADS",
            text.escape_default().to_string(),
            "a whole number of threads is needed (0 = one per core), or unset it".into(),
        )
    })?;
    match n {
        0 => Ok(cores),
        n if n > limit => Err(too_many("RAYON_NUM_THREADS", n)),
        n => Ok(n),
    }
}

/// Progress display: a bar on a terminal, at most ~10 plain lines on stderr
/// otherwise, nothing when quiet.
enum Progress {
    Silent,
    Bar(ProgressBar),
    Lines {
        label: String,
        total: usize,
        done: AtomicUsize,
        lock: Mutex<()>,
    },
}

impl Progress {
    fn new(label: &str, total: usize, quiet: bool) -> Self {
        if quiet || total == 0 {
            return Self::Silent;
        }
        if std::io::stderr().is_terminal() {
            let bar = ProgressBar::new(total as u64);
            let style = ProgressStyle::with_template(
                "{prefix} [{elapsed_precise}] {wide_bar} {pos}/{len} (eta {eta})",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar());
            bar.set_style(style);
            bar.set_prefix(label.to_string());
            Self::Bar(bar)
        } else {
            progress_line(&format!("{label}: {total} runs"));
            Self::Lines {
                label: label.to_string(),
                total,
                done: AtomicUsize::new(0),
                lock: Mutex::new(()),
            }
        }
    }

    fn tick(&self) {
        match self {
            Self::Silent => {}
            Self::Bar(bar) => bar.inc(1),
            Self::Lines {
                label,
                total,
                done,
                lock,
            } => {
                let k = done.fetch_add(1, Ordering::SeqCst) + 1;
                let step = (*total).div_ceil(10).max(1);
                if k % step == 0 || k == *total {
                    let _guard = lock.lock();
                    progress_line(&format!("{label}: {k}/{total} runs done"));
                }
            }
        }
    }

    fn finish(&self) {
        if let Self::Bar(bar) = self {
            bar.finish_and_clear();
        }
    }
}

/// Writes one progress line on stderr. A failed write (a closed pipe, a full
/// disk) is ignored: progress must never stop an experiment.
fn progress_line(line: &str) {
    use std::io::Write;
    let _ = writeln!(std::io::stderr().lock(), "{line}");
}

/// Runs `work(i)` for `i in 0..count` in parallel and returns the results in
/// index order, or the error of the lowest failing index.
///
/// # Errors
/// The first (lowest-index) error of `work`, or [`HarnessError::InvalidOption`]
/// for a thread pool that cannot be built (e.g. `threads = 0`).
///
/// ```
/// use loft_harness::{run_indexed, RunOptions};
/// let squares = run_indexed("squares", 5, RunOptions::quiet_with_threads(2), |i| Ok(i * i))?;
/// assert_eq!(squares, vec![0, 1, 4, 9, 16]);
/// # Ok::<(), loft_harness::HarnessError>(())
/// ```
pub fn run_indexed<T, F>(label: &str, count: usize, options: RunOptions, work: F) -> Result<Vec<T>>
where
    T: Send,
    F: Fn(usize) -> Result<T> + Sync,
{
    let threads = options.thread_count()?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| HarnessError::InvalidOption {
            option: "--threads".into(),
            value: threads.to_string(),
            reason: format!("the thread pool cannot be built: {e}"),
        })?;
    let progress = Progress::new(label, count, options.quiet);
    let results: Vec<Result<T>> = pool.install(|| {
        (0..count)
            .into_par_iter()
            .map(|i| {
                let r = work(i);
                progress.tick();
                r
            })
            .collect()
    });
    progress.finish();
    results.into_iter().collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_are_in_index_order_and_errors_are_the_lowest_index() {
        let r = run_indexed("t", 50, RunOptions::quiet_with_threads(2), Ok).unwrap();
        assert_eq!(r, (0..50).collect::<Vec<_>>());
        let e = run_indexed("t", 10, RunOptions::quiet_with_threads(2), |i| {
            if i >= 3 {
                Err(HarnessError::EmptyFile {
                    file: i.to_string(),
                })
            } else {
                Ok(i)
            }
        })
        .unwrap_err();
        assert_eq!(e.to_string(), "3: no data rows");
        assert!(run_indexed("t", 1, RunOptions::quiet_with_threads(0), Ok).is_err());
    }

    #[test]
    fn thread_counts_are_bounded_and_the_environment_is_checked() {
        let cores = cores();
        let limit = MAX_THREADS_PER_CORE * cores;
        assert_eq!(resolve_threads(None, None).unwrap(), cores);
        assert_eq!(resolve_threads(Some(limit), Some("junk")).unwrap(), limit);
        assert_eq!(resolve_threads(None, Some("0")).unwrap(), cores);
        assert_eq!(resolve_threads(None, Some(" 2 ")).unwrap(), 2);
        for (option, env, names) in [
            (Some(0), None, "--threads"),
            (Some(limit + 1), None, "--threads"),
            (Some(100_000), None, "--threads"),
            (None, Some("abc"), "RAYON_NUM_THREADS"),
            (None, Some("-3"), "RAYON_NUM_THREADS"),
            (None, Some("100000"), "RAYON_NUM_THREADS"),
            (None, Some("99999999999999999999999"), "RAYON_NUM_THREADS"),
        ] {
            let e = resolve_threads(option, env).unwrap_err();
            assert!(
                e.to_string().starts_with(&format!("invalid {names} ")),
                "{e}"
            );
        }
    }
}
