//! Modified MPIO, basic MPIO and NSGA-II side by side on ZDT1 and the
//! constrained BNH and TNK: hypervolume of the final (feasible) first front
//! at 25,000 evaluations (schedules fitted to the budget, final population
//! 100; NSGA-II with its defaults, population 100) and at the paper's size
//! (Table 2: 780 evaluations, 20 final pigeons; NSGA-II `paper_equal_budget`).
//!
//! A random-search row (the non-dominated set of as many uniform samples)
//! puts the numbers in context.
//!
//! Run: `cargo run --release -p loft-tools --bin compare-25k [seeds]`
//! (default 11 seeds). The table is in `docs/dev/performance-history.md`.

use loft::core::{rng_from_seed, Budget, Evaluation, NoopObserver, Optimizer};
use loft::hmpio::{ModifiedMpio, ModifiedMpioParams};
use loft::indicators::{hypervolume, igd};
use loft::mpio::{BasicMpio, MpioParams};
use loft::nsga2::{Nsga2, Nsga2Params};
use loft::pareto::{constrained_non_dominated_sort, ObjectiveMatrix, SortAlgorithm};
use loft::problems::{BenchmarkProblem, Bnh, Tnk, Zdt1};

/// (hypervolume, IGD) of the feasible members of a first front given as
/// row-major objectives.
fn indicators(
    problem: &dyn BenchmarkProblem,
    front: &[f64],
) -> Result<(f64, f64), Box<dyn std::error::Error>> {
    let m = problem.objective_count();
    let hv = hypervolume(front, m, &problem.reference_point())?;
    let igd = if front.is_empty() {
        f64::INFINITY
    } else {
        igd(front, &problem.true_front(1000), m)?
    };
    Ok((hv, igd))
}

/// (hypervolume, IGD, re-creations) of one optimizer run.
fn run_once(
    optimizer: &dyn Optimizer,
    problem: &dyn BenchmarkProblem,
    budget: Budget,
    seed: u64,
) -> Result<(f64, f64, u64), Box<dyn std::error::Error>> {
    let out = optimizer.run(problem, budget, seed, &mut NoopObserver)?;
    let front = out.front();
    let feasible: Vec<f64> = (0..front.len())
        .filter(|&i| front.is_feasible(i))
        .flat_map(|i| front.objectives(i).to_vec())
        .collect();
    let (hv, igd) = indicators(problem, &feasible)?;
    Ok((hv, igd, out.evaluations.recreations))
}

/// The feasible non-dominated set of `evaluations` uniform samples.
fn random_search(
    problem: &dyn BenchmarkProblem,
    evaluations: u64,
    seed: u64,
) -> Result<(f64, f64, u64), Box<dyn std::error::Error>> {
    let mut rng = rng_from_seed(seed);
    let m = problem.objective_count();
    let mut x = vec![0.0; problem.dimension()];
    let mut e = Evaluation::for_problem(problem);
    let (mut objectives, mut violations) = (Vec::new(), Vec::new());
    for _ in 0..evaluations {
        problem.bounds().sample_into(&mut rng, &mut x);
        problem.evaluate(&x, &mut e)?;
        objectives.extend_from_slice(e.objectives());
        violations.push(e.violation());
    }
    let fronts = constrained_non_dominated_sort(
        ObjectiveMatrix::new(&objectives, m)?,
        &violations,
        SortAlgorithm::Auto,
    )?;
    let front: Vec<f64> = fronts
        .first()
        .iter()
        .filter(|&&i| violations[i] == 0.0)
        .flat_map(|&i| objectives[i * m..(i + 1) * m].to_vec())
        .collect();
    let (hv, igd) = indicators(problem, &front)?;
    Ok((hv, igd, 0))
}

fn quartiles(mut v: Vec<f64>) -> (f64, f64, f64) {
    v.sort_by(f64::total_cmp);
    let at = |q: f64| {
        let pos = q * (v.len() - 1) as f64;
        let (lo, hi) = (pos.floor() as usize, pos.ceil() as usize);
        v[lo] + (v[hi] - v[lo]) * (pos - lo as f64)
    };
    (at(0.25), at(0.5), at(0.75))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let seeds: u64 = std::env::args()
        .nth(1)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(11);
    let problems: Vec<(&str, Box<dyn BenchmarkProblem>)> = vec![
        ("zdt1 (n = 30)", Box::new(Zdt1::new())),
        ("bnh", Box::new(Bnh::new())),
        ("tnk", Box::new(Tnk::new())),
    ];
    type Entry = (&'static str, Box<dyn Optimizer>, Budget);
    let settings: Vec<(&str, Vec<Entry>)> = vec![
        (
            "25,000 evaluations",
            vec![
                (
                    "hmpio",
                    Box::new(ModifiedMpio::new(ModifiedMpioParams::for_budget(
                        25_000, 100,
                    )?)?),
                    Budget::evaluations(25_000),
                ),
                (
                    "mpio",
                    Box::new(BasicMpio::new(MpioParams::for_budget(25_000, 100)?)?),
                    Budget::evaluations(25_000),
                ),
                (
                    "nsga2",
                    Box::new(Nsga2::new(Nsga2Params::new())?),
                    Budget::evaluations(25_000),
                ),
            ],
        ),
        (
            "paper size (780 evaluations)",
            vec![
                (
                    "hmpio",
                    Box::new(ModifiedMpio::new(ModifiedMpioParams::paper())?),
                    Budget::unlimited(),
                ),
                (
                    "mpio",
                    Box::new(BasicMpio::new(MpioParams::paper())?),
                    Budget::unlimited(),
                ),
                (
                    "nsga2",
                    Box::new(Nsga2::new(Nsga2Params::paper_equal_budget())?),
                    Budget::evaluations(780),
                ),
            ],
        ),
    ];
    println!("final feasible first front, {seeds} seeds: median [q1, q3]");
    for (label, optimizers) in &settings {
        let evaluations = optimizers[2].2.max_evaluations.unwrap_or(780);
        println!("\n{label}");
        println!("| problem (reference) | indicator | hmpio | mpio | nsga2 | random search |");
        println!("|---|---|---|---|---|---|");
        for (name, problem) in &problems {
            let mut columns = Vec::new();
            for (_, optimizer, budget) in optimizers {
                let runs: Vec<_> = (0..seeds)
                    .map(|seed| run_once(optimizer.as_ref(), problem.as_ref(), *budget, seed))
                    .collect::<Result<_, _>>()?;
                columns.push(runs);
            }
            let random: Vec<_> = (0..seeds)
                .map(|seed| random_search(problem.as_ref(), evaluations, seed))
                .collect::<Result<_, _>>()?;
            columns.push(random);
            let reference = problem.reference_point();
            let reference = reference
                .iter()
                .map(|r| format!("{r}"))
                .collect::<Vec<_>>()
                .join(", ");
            let true_hv = problem
                .true_hypervolume()
                .map_or("-".to_string(), |h| format!("{h:.4}"));
            let cell = |values: Vec<f64>| {
                let (q1, q2, q3) = quartiles(values);
                format!("{q2:.4} [{q1:.4}, {q3:.4}]")
            };
            let hv: Vec<String> = columns
                .iter()
                .map(|c| cell(c.iter().map(|r| r.0).collect()))
                .collect();
            let igd: Vec<String> = columns
                .iter()
                .map(|c| cell(c.iter().map(|r| r.1).collect()))
                .collect();
            let recreations: Vec<String> = columns
                .iter()
                .map(|c| format!("{}", c.iter().map(|r| r.2).sum::<u64>() / seeds))
                .collect();
            println!(
                "| {name} ({reference}) | HV (true {true_hv}) | {} |",
                hv.join(" | ")
            );
            println!("| | IGD | {} |", igd.join(" | "));
            if recreations.iter().any(|r| r != "0") {
                println!("| | re-creations per run | {} |", recreations.join(" | "));
            }
        }
    }
    Ok(())
}
