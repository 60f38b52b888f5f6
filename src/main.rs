//! The `loft` command line: parses the arguments, calls the harness, prints
//! what it returns. Every error is one line on stderr and exit code 2.
//!
//! `loft` with no arguments runs `loft paper`. See `docs/cli.md`.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};
use loft::harness::commands::{self, FlyOptions, PaperOptions, SnapshotOptions};
use loft::harness::generic::GenericConfig;
use loft::harness::snapshot::SnapshotConfig;
use loft::harness::{Algorithm, Overwrite, RunOptions};

/// Multi-objective pigeon-inspired optimization and UAV flocking among
/// obstacles (Qiu & Duan): the paper's comparison, experiments and tools.
#[derive(Parser, Debug)]
#[command(name = "loft", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// The paper's comparison: hmpio, mpio, nsga2 and the constant-weights
    /// baseline flying the paper scenario over many seeds (the default command).
    Paper(PaperArgs),
    /// One flight: writes the step log, the flight metrics and the figures.
    Fly(FlyArgs),
    /// Algorithms x benchmark problems x seeds under equal evaluation budgets.
    Compare(CompareArgs),
    /// Decision snapshots: every algorithm on the same frozen per-UAV decision problems.
    Snapshot(SnapshotArgs),
    /// Front number (1 = non-dominated) of every row of a CSV of objective vectors.
    Rank(FileArg),
    /// The rows of the first (non-dominated) front.
    Nondominated(FileArg),
    /// Crowding distance of every row within its front (`inf` at the extremes).
    Crowding(FileArg),
    /// Hypervolume of the rows (all objectives minimised).
    Hv(HvArgs),
    /// IGD (or IGD+) of the rows against a reference front.
    Igd(IgdArgs),
    /// The algorithms, problems, presets and scenarios.
    List,
}

#[derive(Args, Debug, Clone, Copy)]
struct RunArgs {
    /// Worker threads (default: one per core); results do not depend on it.
    #[arg(long)]
    threads: Option<usize>,
    /// No progress output.
    #[arg(long)]
    quiet: bool,
}

impl From<RunArgs> for RunOptions {
    fn from(a: RunArgs) -> Self {
        RunOptions {
            threads: a.threads,
            quiet: a.quiet,
        }
    }
}

/// `Parser` as well as `Args`: `loft` with no arguments parses an empty
/// `paper` command line, so its defaults live only in the attributes below.
#[derive(Parser, Debug)]
#[command(allow_negative_numbers = true)]
struct PaperArgs {
    /// Flights per controller.
    #[arg(long, default_value_t = 20)]
    seeds: usize,
    /// Output folder [default: out/paper, or out/<scenario name>].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Scenario file (TOML) [default: the embedded paper scenario].
    #[arg(long)]
    scenario: Option<PathBuf>,
    /// Perturb every initial position by N(0, SIGMA²) per seed (m).
    #[arg(
        long,
        value_name = "SIGMA",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    jitter: f64,
    /// Controllers, comma-separated.
    #[arg(long, default_value = "hmpio,mpio,nsga2,constant")]
    algorithms: String,
    /// Experiment seed.
    #[arg(long, default_value_t = 2024)]
    seed: u64,
    /// Replace the output folder even if it holds files loft did not write.
    #[arg(long)]
    force: bool,
    #[command(flatten)]
    run: RunArgs,
}

#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
struct FlyArgs {
    /// Controller: hmpio, mpio, nsga2 or constant.
    #[arg(long, default_value = "hmpio")]
    algorithm: String,
    /// The flight's seed.
    #[arg(long, default_value_t = 0, allow_negative_numbers = true)]
    seed: u64,
    /// Scenario file (TOML) [default: the embedded paper scenario].
    #[arg(long)]
    scenario: Option<PathBuf>,
    /// Output folder [default: out/fly-<algorithm>-<seed>].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Perturb every initial position by N(0, SIGMA²) (m), drawn from the seed.
    #[arg(
        long,
        value_name = "SIGMA",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    jitter: f64,
    /// Replace the output folder even if it holds files loft did not write.
    #[arg(long)]
    force: bool,
}

#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
struct CompareArgs {
    /// Benchmark problems, comma-separated (see `loft list`).
    #[arg(long, default_value = "zdt1,dtlz2")]
    problems: String,
    /// Algorithms, comma-separated.
    #[arg(long, default_value = "hmpio,mpio,nsga2")]
    algorithms: String,
    /// Runs per (problem, algorithm).
    #[arg(long, default_value_t = 31)]
    seeds: usize,
    /// Evaluation budget per run (the modified MPIO's schedule sized for it sets everyone's).
    #[arg(long, default_value_t = 25_000)]
    evaluations: u64,
    /// Final population of the MPIOs = NSGA-II's population.
    #[arg(long, default_value_t = 100)]
    population: usize,
    /// Points of the true-front sample for IGD, IGD+, GD, ε+.
    #[arg(long, default_value_t = 1000)]
    front_points: usize,
    /// Experiment seed.
    #[arg(long, default_value_t = 2024)]
    seed: u64,
    /// Experiment name [default: compare].
    #[arg(long, default_value = "compare")]
    name: String,
    /// Output folder [default: out/<name>].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Replace the output folder even if it holds files loft did not write.
    #[arg(long)]
    force: bool,
    #[command(flatten)]
    run: RunArgs,
}

#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
struct SnapshotArgs {
    /// Decision times (s) at which the reference flight is frozen, comma-separated.
    #[arg(
        long,
        default_value = "2.5,7.5,12.5,17.5,22.5,27.5",
        allow_hyphen_values = true
    )]
    times: String,
    /// Runs per (problem, algorithm).
    #[arg(long, default_value_t = 20)]
    repeats: usize,
    /// Algorithms, comma-separated.
    #[arg(long, default_value = "hmpio,mpio,nsga2,constant")]
    algorithms: String,
    /// Controller of the reference flight.
    #[arg(long, default_value = "hmpio")]
    reference: String,
    /// Budget multiplier of the long runs that build the reference fronts.
    #[arg(long, default_value_t = 20)]
    reference_multiplier: u64,
    /// Experiment seed (the reference flight is replicate 0 of `loft paper --seed SEED`).
    #[arg(long, default_value_t = 2024)]
    seed: u64,
    /// Scenario file (TOML) [default: the embedded paper scenario].
    #[arg(long)]
    scenario: Option<PathBuf>,
    /// Output folder [default: out/snapshot].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Replace the output folder even if it holds files loft did not write.
    #[arg(long)]
    force: bool,
    #[command(flatten)]
    run: RunArgs,
}

#[derive(Args, Debug)]
struct FileArg {
    /// CSV file of objective vectors, one point per row (`-` = stdin).
    file: String,
}

#[derive(Args, Debug)]
struct HvArgs {
    /// CSV file of objective vectors (`-` = stdin).
    file: String,
    /// Reference point, comma-separated (e.g. 1.1,1.1 or -1,-1).
    #[arg(long = "ref", value_name = "POINT", allow_hyphen_values = true)]
    reference: Option<String>,
    /// Use this benchmark problem's reference point instead.
    #[arg(long)]
    problem: Option<String>,
    /// Estimate by Monte-Carlo with this many samples (prints `value ± standard error`).
    #[arg(long, value_name = "SAMPLES")]
    monte_carlo: Option<u64>,
    /// Seed of the Monte-Carlo samples.
    #[arg(long, default_value_t = 0, requires = "monte_carlo")]
    seed: u64,
}

#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
struct IgdArgs {
    /// CSV file of objective vectors (`-` = stdin).
    file: String,
    /// Reference front (CSV).
    #[arg(long)]
    front: Option<String>,
    /// Use this benchmark problem's true front instead.
    #[arg(long)]
    problem: Option<String>,
    /// Points of the true-front sample with --problem.
    #[arg(long, default_value_t = 1000)]
    points: usize,
    /// Print IGD+ instead of IGD.
    #[arg(long)]
    plus: bool,
}

fn run(command: Command) -> Result<String, loft::harness::HarnessError> {
    match command {
        Command::Paper(a) => commands::paper(&PaperOptions {
            seeds: a.seeds,
            out: a.out,
            scenario: a.scenario,
            jitter: a.jitter,
            algorithms: Algorithm::parse_list(&a.algorithms)?,
            experiment_seed: a.seed,
            overwrite: overwrite(a.force),
            run: a.run.into(),
        }),
        Command::Fly(a) => commands::fly(&FlyOptions {
            algorithm: Algorithm::parse(&a.algorithm)?,
            seed: a.seed,
            scenario: a.scenario,
            out: a.out,
            jitter: a.jitter,
            overwrite: overwrite(a.force),
        }),
        Command::Compare(a) => commands::compare(&commands::CompareOptions {
            config: GenericConfig {
                name: a.name,
                problems: a
                    .problems
                    .split(',')
                    .map(|s| s.trim().to_string())
                    .filter(|s| !s.is_empty())
                    .collect(),
                algorithms: Algorithm::parse_list(&a.algorithms)?,
                seeds: a.seeds,
                evaluations: a.evaluations,
                final_population: a.population,
                front_points: a.front_points,
                experiment_seed: a.seed,
            },
            out: a.out,
            overwrite: overwrite(a.force),
            run: a.run.into(),
        }),
        Command::Snapshot(a) => commands::snapshot(&SnapshotOptions {
            config: SnapshotConfig {
                times: commands::parse_number_list("--times", &a.times)?,
                repeats: a.repeats,
                algorithms: Algorithm::parse_list(&a.algorithms)?,
                reference_algorithm: Algorithm::parse(&a.reference)?,
                reference_multiplier: a.reference_multiplier,
                experiment_seed: a.seed,
                ..SnapshotConfig::paper()
            },
            scenario: a.scenario,
            out: a.out,
            overwrite: overwrite(a.force),
            run: a.run.into(),
        }),
        Command::Rank(f) => commands::rank(&f.file),
        Command::Nondominated(f) => commands::nondominated(&f.file),
        Command::Crowding(f) => commands::crowding(&f.file),
        Command::Hv(a) => commands::hv(
            &a.file,
            a.reference.as_deref(),
            a.problem.as_deref(),
            a.monte_carlo.map(|samples| commands::MonteCarlo {
                samples,
                seed: a.seed,
            }),
        ),
        Command::Igd(a) => commands::igd(
            &a.file,
            a.front.as_deref(),
            a.problem.as_deref(),
            a.points,
            if a.plus {
                commands::DistanceIndicator::IgdPlus
            } else {
                commands::DistanceIndicator::Igd
            },
        ),
        Command::List => Ok(commands::list()),
    }
}

fn overwrite(force: bool) -> Overwrite {
    if force {
        Overwrite::Force
    } else {
        Overwrite::LoftOnly
    }
}

impl Command {
    /// The `--threads` flag of the commands that have one.
    fn threads(&self) -> Option<usize> {
        match self {
            Command::Paper(a) => a.run.threads,
            Command::Compare(a) => a.run.threads,
            Command::Snapshot(a) => a.run.threads,
            _ => None,
        }
    }
}

/// One line on stderr. A failed write is ignored: there is nowhere left to
/// report it, and a message must never turn into a panic.
fn message(line: &str) {
    let _ = writeln!(std::io::stderr().lock(), "{line}");
}

/// Prints a command's output. A closed pipe (`loft rank big.csv | head -1`)
/// ends quietly, as with any Unix filter; any other failure is an error.
fn print_output(text: &str) -> ExitCode {
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            message(&format!("error: cannot write to stdout: {e}"));
            ExitCode::from(2)
        }
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                // Help and version go to stdout with exit code 0.
                return print_output(&e.render().to_string());
            }
            // One line: clap's first paragraph ("error: ..." and, for a
            // missing argument, the argument on the next line), joined,
            // without the usage and the tips.
            let rendered = e.render().to_string();
            let first_paragraph: Vec<&str> = rendered
                .lines()
                .skip_while(|l| l.trim().is_empty())
                .take_while(|l| !l.trim().is_empty())
                .map(str::trim)
                .collect();
            let line = if first_paragraph.is_empty() {
                "error: invalid arguments".to_string()
            } else {
                first_paragraph.join(" ")
            };
            message(&format!("{line} (see `loft --help`)"));
            return ExitCode::from(2);
        }
    };
    let command = cli.command.unwrap_or_else(|| {
        message(
            "loft: no command given, so running `loft paper` (the paper's comparison, a few minutes); `loft --help` lists the commands",
        );
        Command::Paper(PaperArgs::parse_from(["loft"]))
    });
    // Cheap checks before any work: the thread count (flag or
    // RAYON_NUM_THREADS) also sizes rayon's global pool, which flights use.
    let threads = match RunOptions::from_threads(command.threads()).thread_count() {
        Ok(n) => n,
        Err(e) => {
            message(&format!("error: {}", loft::harness::error_chain(&e)));
            return ExitCode::from(2);
        }
    };
    let _ = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build_global();
    if let Err(e) = loft::harness::install_interrupt_cleanup() {
        message(&format!(
            "loft: warning: {e}; an interrupted run may leave a staging folder"
        ));
    }
    match run(command) {
        Ok(text) => print_output(&text),
        Err(e) => {
            message(&format!("error: {}", loft::harness::error_chain(&e)));
            ExitCode::from(2)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bare_loft_is_paper_with_the_harness_defaults() {
        let a = PaperArgs::parse_from(["loft"]);
        let d = PaperOptions::default();
        assert_eq!(a.seeds, d.seeds);
        assert_eq!(a.seed, d.experiment_seed);
        assert_eq!(Algorithm::parse_list(&a.algorithms).unwrap(), d.algorithms);
        assert_eq!(a.jitter, d.jitter);
        assert_eq!((a.out, a.scenario), (None, None));
        assert_eq!(RunOptions::from(a.run), d.run);
    }
}
