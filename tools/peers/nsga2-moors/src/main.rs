//! NSGA-II on ZDT1 (30 variables, population 100, 25,000 evaluations):
//! loft against moors 0.2.11, timed in one process, interleaved by seed, on
//! one thread. See README.md for what is measured and how the two
//! configurations differ.

mod moors_nsga2;
mod stats;

use std::process::ExitCode;
use std::time::Instant;

use loft::core::{EvaluationCounts, Outcome, Population, Problem, Termination};
use loft::indicators::hypervolume;
use loft::nsga2::{Nsga2, Nsga2Params};
use loft::prelude::{minimize, Budget};
use loft::problems::Zdt1;

use moors_nsga2::{Config, Crossover};
use stats::Summary;

/// Hypervolume reference point (both objectives of ZDT1's front lie in [0, 1]).
const REFERENCE: [f64; 2] = [1.1, 1.1];
/// Seed of the untimed warm-up run of each optimizer (outside the timed seeds).
const WARM_UP_SEED: u64 = 1_000_000;

const CONFIG: Config = Config {
    dimension: 30,
    population: 100,
    generations: 249,
    crossover_eta: 20.0,
    crossover_probability: 0.9,
    mutation_eta: 20.0,
    mutation_probability: 1.0 / 30.0,
};

/// The optimizers measured, in the order they run for each seed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Contender {
    Loft,
    Moors(Crossover),
}

impl Contender {
    const ALL: [Contender; 3] = [
        Contender::Loft,
        Contender::Moors(Crossover::Moors),
        Contender::Moors(Crossover::Deb),
    ];

    fn label(self) -> &'static str {
        match self {
            Contender::Loft => "loft NSGA-II (Deb flavour)",
            Contender::Moors(Crossover::Moors) => "moors 0.2.11 NSGA-II (its SBX)",
            Contender::Moors(Crossover::Deb) => "moors 0.2.11 NSGA-II (Deb's bounded SBX)",
        }
    }
}

/// One timed run.
#[derive(Debug, Clone, Copy)]
struct Measurement {
    seconds: f64,
    hypervolume: f64,
    /// Points passed to the objective function.
    evaluations: u64,
}

struct Args {
    seeds: u64,
    first_seed: u64,
    per_seed: bool,
}

fn parse_args() -> Result<Args, String> {
    let mut args = Args {
        seeds: 31,
        first_seed: 0,
        per_seed: false,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut number = |name: &str| -> Result<u64, String> {
            let value = it.next().ok_or(format!("{name} needs a value"))?;
            value
                .parse()
                .map_err(|e| format!("{name}: `{value}` is not a non-negative integer ({e})"))
        };
        match flag.as_str() {
            "--seeds" => args.seeds = number("--seeds")?,
            "--first-seed" => args.first_seed = number("--first-seed")?,
            "--per-seed" => args.per_seed = true,
            "-h" | "--help" => {
                println!("usage: nsga2-moors [--seeds N (31)] [--first-seed K (0)] [--per-seed]");
                std::process::exit(0);
            }
            other => return Err(format!("unknown argument `{other}` (try --help)")),
        }
    }
    if args.seeds == 0 {
        return Err("--seeds must be at least 1".into());
    }
    if args.first_seed.checked_add(args.seeds).is_none() {
        return Err("--first-seed + --seeds overflows u64".into());
    }
    Ok(args)
}

fn main() -> ExitCode {
    // Neither NSGA-II uses rayon (moors 0.2.11 does not depend on it; loft's
    // NSGA-II does not call it), but loft links it through loft-flock: pin any
    // pool that might be started to one thread. Set before anything runs.
    std::env::set_var("RAYON_NUM_THREADS", "1");
    let result = parse_args().and_then(|args| measure(&args));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}

fn measure(args: &Args) -> Result<(), String> {
    let problem = Zdt1::new();
    check_objectives_agree(&problem)?;

    for contender in Contender::ALL {
        run(contender, &problem, WARM_UP_SEED)?;
    }
    let seeds: Vec<u64> = (args.first_seed..args.first_seed + args.seeds).collect();
    let mut results: Vec<Vec<Measurement>> = vec![Vec::new(); Contender::ALL.len()];
    for &seed in &seeds {
        for (k, contender) in Contender::ALL.into_iter().enumerate() {
            results[k].push(run(contender, &problem, seed)?);
        }
    }
    let threads = process_threads();
    let reevaluation_ms = parent_reevaluation_ms();

    print_report(args, &seeds, &results, threads, reevaluation_ms);
    Ok(())
}

fn run(contender: Contender, problem: &Zdt1, seed: u64) -> Result<Measurement, String> {
    match contender {
        Contender::Loft => run_loft(problem, seed),
        Contender::Moors(crossover) => run_moors(crossover, seed),
    }
}

fn loft_budget() -> u64 {
    (CONFIG.population * (CONFIG.generations + 1)) as u64
}

fn run_loft(problem: &Zdt1, seed: u64) -> Result<Measurement, String> {
    let params = Nsga2Params::new()
        .population(CONFIG.population)
        .crossover_eta(CONFIG.crossover_eta)
        .mutation_eta(CONFIG.mutation_eta)
        .crossover_probability(CONFIG.crossover_probability)
        .mutation_probability(None); // 1/n = 1/30
    let start = Instant::now();
    let nsga2 = Nsga2::new(params).map_err(|e| format!("loft parameters: {e}"))?;
    let outcome = minimize(problem, &nsga2, Budget::evaluations(loft_budget()), seed)
        .map_err(|e| format!("loft run (seed {seed}): {e}"))?;
    let seconds = start.elapsed().as_secs_f64();
    if outcome.evaluations.base != loft_budget() || outcome.population.len() != CONFIG.population {
        return Err(format!(
            "loft run (seed {seed}): {} evaluations, population {}",
            outcome.evaluations.base,
            outcome.population.len()
        ));
    }
    Ok(Measurement {
        seconds,
        hypervolume: front_hypervolume(&outcome)?,
        evaluations: outcome.evaluations.base + outcome.evaluations.recreations,
    })
}

fn run_moors(crossover: Crossover, seed: u64) -> Result<Measurement, String> {
    let start = Instant::now();
    let result = moors_nsga2::run(&CONFIG, crossover, seed)?;
    let seconds = start.elapsed().as_secs_f64();
    let size = result.objectives.len() / 2;
    // moors evaluates the initial population, then parents and offspring
    // together every generation.
    let expected = (CONFIG.population + CONFIG.generations * 2 * CONFIG.population) as u64;
    if size != CONFIG.population || result.fitness_rows != expected {
        return Err(format!(
            "moors run (seed {seed}): population {size}, {} fitness rows (expected {expected})",
            result.fitness_rows
        ));
    }
    // loft's constrained first front, computed by the code that computes it
    // for loft's own outcome, so both hypervolumes are of the same set.
    let population = Population::from_parts(
        CONFIG.dimension,
        2,
        0,
        result.decisions,
        result.objectives,
        Vec::new(),
        vec![0.0; size],
    )
    .map_err(|e| format!("moors population: {e}"))?;
    let outcome = Outcome::from_population(
        population,
        EvaluationCounts::default(),
        CONFIG.generations as u64,
        Termination::ScheduleComplete,
    )
    .map_err(|e| format!("moors population: {e}"))?;
    Ok(Measurement {
        seconds,
        hypervolume: front_hypervolume(&outcome)?,
        evaluations: result.fitness_rows,
    })
}

/// Hypervolume of the non-dominated feasible members of the final population.
fn front_hypervolume(outcome: &Outcome) -> Result<f64, String> {
    let front = outcome.feasible_front();
    hypervolume(front.objective_matrix(), 2, &REFERENCE).map_err(|e| format!("hypervolume: {e}"))
}

/// The batch ZDT1 given to moors must be loft's ZDT1: checked bit for bit on
/// random points and the corners of the box.
fn check_objectives_agree(problem: &Zdt1) -> Result<(), String> {
    use loft::core::{rng_from_seed, Evaluation};
    use loft::rand::Rng;
    let n = CONFIG.dimension;
    let mut rng = rng_from_seed(7);
    let mut rows: Vec<f64> = (0..200 * n).map(|_| rng.random::<f64>()).collect();
    rows.extend(std::iter::repeat_n(0.0, n));
    rows.extend(std::iter::repeat_n(1.0, n));
    let genes = ndarray::Array2::from_shape_vec((rows.len() / n, n), rows)
        .map_err(|e| format!("test points: {e}"))?;
    let batch = moors_nsga2::zdt1_rows(&genes);
    let mut evaluation = Evaluation::for_problem(problem);
    for (i, x) in genes.outer_iter().enumerate() {
        let x = x.to_vec();
        problem
            .evaluate(&x, &mut evaluation)
            .map_err(|e| format!("loft ZDT1: {e}"))?;
        let ours = [batch[[i, 0]], batch[[i, 1]]];
        if evaluation.objectives() != ours {
            return Err(format!(
                "batch ZDT1 differs from loft's at row {i}: {ours:?} vs {:?}",
                evaluation.objectives()
            ));
        }
    }
    Ok(())
}

/// What moors' re-evaluation of the parents costs per run: `generations`
/// calls of the batch ZDT1 on `population` rows (median of 11 repetitions,
/// in ms). Only the objective function; moors' copies around it are not counted.
fn parent_reevaluation_ms() -> f64 {
    use loft::core::rng_from_seed;
    use loft::rand::Rng;
    let (rows, n) = (CONFIG.population, CONFIG.dimension);
    let mut rng = rng_from_seed(11);
    let genes = ndarray::Array2::from_shape_fn((rows, n), |_| rng.random::<f64>());
    let times: Vec<f64> = (0..11)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..CONFIG.generations {
                std::hint::black_box(moors_nsga2::zdt1_rows(std::hint::black_box(&genes)));
            }
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    Summary::of(&times).median
}

/// Threads of this process (Linux), to show the runs were single-threaded.
fn process_threads() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("Threads:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

fn print_report(
    args: &Args,
    seeds: &[u64],
    results: &[Vec<Measurement>],
    threads: Option<u64>,
    reevaluation_ms: f64,
) {
    let threads = threads.map_or("unknown".to_string(), |t| t.to_string());
    println!(
        "## NSGA-II on ZDT1 (n = {}, population {}, {} evaluations): loft vs moors 0.2.11\n",
        CONFIG.dimension,
        CONFIG.population,
        loft_budget()
    );
    println!(
        "{} seeds ({}..={}), interleaved per seed in the order below, one untimed warm-up run \
         each; one thread (threads in the process after the runs: {threads}). Wall time per \
         run includes building the optimizer. HV: reference point ({}, {}) on the non-dominated \
         feasible members of the final population (true front: {:.6}).\n",
        seeds.len(),
        seeds[0],
        seeds[seeds.len() - 1],
        REFERENCE[0],
        REFERENCE[1],
        REFERENCE[0] * REFERENCE[1] - 1.0 / 3.0
    );
    println!(
        "| optimizer | wall ms, median | min | max | HV median | HV IQR | points evaluated per run |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|");
    for (contender, runs) in Contender::ALL.iter().zip(results) {
        let time = Summary::of(&runs.iter().map(|m| m.seconds * 1e3).collect::<Vec<_>>());
        let hv = Summary::of(&runs.iter().map(|m| m.hypervolume).collect::<Vec<_>>());
        let evaluations = runs[0].evaluations;
        println!(
            "| {} | {:.2} | {:.2} | {:.2} | {:.6} | {:.6} | {} |",
            contender.label(),
            time.median,
            time.min,
            time.max,
            hv.median,
            hv.iqr(),
            evaluations
        );
    }
    println!();
    println!(
        "| same-seed ratio | median | min | max | seeds where loft's HV is higher | HV rank-sum p |"
    );
    println!("|---|---:|---:|---:|---:|---:|");
    let loft = &results[0];
    for (contender, runs) in Contender::ALL.iter().zip(results).skip(1) {
        let ratios: Vec<f64> = runs
            .iter()
            .zip(loft)
            .map(|(m, l)| m.seconds / l.seconds)
            .collect();
        let ratio = Summary::of(&ratios);
        let loft_higher = runs
            .iter()
            .zip(loft)
            .filter(|(m, l)| l.hypervolume > m.hypervolume)
            .count();
        let hv = |ms: &[Measurement]| ms.iter().map(|m| m.hypervolume).collect::<Vec<_>>();
        let p = stats::rank_sum_p(&hv(runs), &hv(loft));
        println!(
            "| {} / loft | {:.2} | {:.2} | {:.2} | {loft_higher} of {} | {p:.3} |",
            contender.label(),
            ratio.median,
            ratio.min,
            ratio.max,
            runs.len()
        );
    }
    println!();
    println!(
        "moors evaluates parents and offspring together every generation ({} extra \
         objective-function rows per run, which it cannot skip); ZDT1 on those rows alone \
         takes {reevaluation_ms:.2} ms per run here.",
        CONFIG.generations * CONFIG.population
    );
    if args.per_seed {
        println!();
        print!("| seed |");
        for contender in Contender::ALL {
            print!(" {} ms | HV |", contender.label());
        }
        println!();
        println!("|---:|{}", "---:|---:|".repeat(Contender::ALL.len()));
        for (i, seed) in seeds.iter().enumerate() {
            print!("| {seed} |");
            for runs in results {
                print!(
                    " {:.2} | {:.6} |",
                    runs[i].seconds * 1e3,
                    runs[i].hypervolume
                );
            }
            println!();
        }
    }
}
