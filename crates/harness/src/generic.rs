//! The generic experiment: algorithms × benchmark problems × seeds under
//! equal evaluation budgets, scored by quality indicators of the final
//! front, with indicator-versus-evaluations curves.
//!
//! Seeds: replicate `s` of every (problem, algorithm) pair runs with
//! `derive_seed(experiment_seed, &[s])`, the same seed for every algorithm
//! and problem (common random numbers), so results do not depend on the
//! order or number of algorithms, nor on the thread count.

use std::time::Instant;

use loft_core::{derive_seed, Control, IterationView, Observer};
use loft_problems::BenchmarkProblem;
use serde::{Deserialize, Serialize};

use crate::algorithms::{Algorithm, EqualBudget};
use crate::error::{HarnessError, Result};
use crate::fronts::feasible_front;
use crate::limits::{check_memory, matrix_bytes};
use crate::runner::{run_indexed, RunOptions};

/// Looks a benchmark problem up by name, as the CLI and the harness do.
///
/// # Errors
/// [`HarnessError::UnknownProblem`] with the registry's reason.
pub fn benchmark_problem(name: &str) -> Result<Box<dyn loft_problems::BenchmarkProblem>> {
    loft_problems::by_name(name).map_err(|e| HarnessError::UnknownProblem {
        name: name.into(),
        reason: e.to_string(),
    })
}

/// Configuration of a generic experiment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GenericConfig {
    /// Experiment name (the output folder's name).
    pub name: String,
    /// Benchmark problem names (`loft_problems::by_name`).
    pub problems: Vec<String>,
    /// Algorithms (not [`Algorithm::Constant`]).
    pub algorithms: Vec<Algorithm>,
    /// Replicates per (problem, algorithm).
    pub seeds: usize,
    /// Requested evaluations per run; the modified MPIO's schedule sized for
    /// it sets the actual equal budget ([`EqualBudget::for_evaluations`]).
    pub evaluations: u64,
    /// Final population of the MPIOs = NSGA-II's population.
    pub final_population: usize,
    /// The experiment seed.
    pub experiment_seed: u64,
    /// Points of the true-front sample for IGD, IGD+, GD, ε+.
    pub front_points: usize,
}

impl GenericConfig {
    /// Defaults: ZDT1 and DTLZ2 (3 objectives), hmpio, mpio, nsga2, 31 seeds,
    /// 25,000 evaluations, final population 100, seed 2024, 1,000 front points.
    pub fn new() -> Self {
        Self {
            name: "compare".into(),
            problems: vec!["zdt1".into(), "dtlz2".into()],
            algorithms: Algorithm::OPTIMIZERS.to_vec(),
            seeds: 31,
            evaluations: 25_000,
            final_population: 100,
            experiment_seed: 2024,
            front_points: 1000,
        }
    }
}

impl Default for GenericConfig {
    fn default() -> Self {
        Self::new()
    }
}

/// One point of an indicator-versus-evaluations curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CurvePoint {
    /// Base evaluations used so far.
    pub evaluations: u64,
    /// Hypervolume of the feasible non-dominated part of the population.
    pub hypervolume: f64,
    /// IGD of it against the true front (`+∞` if nothing is feasible).
    pub igd: f64,
}

/// The final indicators of a front (feasible non-dominated points only).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FrontIndicators {
    /// Hypervolume for the problem's reference point (0 for an empty front).
    pub hypervolume: f64,
    /// IGD (`+∞` for an empty front).
    pub igd: f64,
    /// IGD+ (`+∞` for an empty front).
    pub igd_plus: f64,
    /// GD (`+∞` for an empty front).
    pub gd: f64,
    /// Additive ε (`+∞` for an empty front).
    pub epsilon: f64,
    /// Schott spacing (NaN = undefined for fewer than 2 points).
    pub spacing: f64,
    /// Points of the front.
    pub front_size: usize,
}

impl FrontIndicators {
    /// The indicator names, in column order.
    pub const NAMES: [&'static str; 7] = [
        "hv",
        "igd",
        "igd_plus",
        "gd",
        "epsilon",
        "spacing",
        "front_size",
    ];

    /// The values in the order of [`Self::NAMES`].
    pub fn values(&self) -> [f64; 7] {
        [
            self.hypervolume,
            self.igd,
            self.igd_plus,
            self.gd,
            self.epsilon,
            self.spacing,
            self.front_size as f64,
        ]
    }
}

/// One run of a generic experiment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GenericRun {
    /// Problem name.
    pub problem: String,
    /// Algorithm.
    pub algorithm: Algorithm,
    /// Replicate index.
    pub seed_index: usize,
    /// The run's seed.
    pub seed: u64,
    /// Final indicators.
    pub indicators: FrontIndicators,
    /// Base evaluations used.
    pub evaluations: u64,
    /// Re-creation evaluations (not charged).
    pub recreations: u64,
    /// Iterations completed.
    pub iterations: u64,
    /// The final front (objectives, row-major).
    pub front: Vec<f64>,
    /// Indicator curve, one point per iteration.
    pub curve: Vec<CurvePoint>,
    /// Wall time of the run in seconds (never part of a deterministic result).
    #[serde(skip)]
    pub wall_seconds: f64,
}

/// A problem prepared for an experiment: its true-front sample and reference point.
pub struct PreparedProblem {
    /// Name as given.
    pub name: String,
    /// The problem.
    pub problem: Box<dyn BenchmarkProblem>,
    /// True-front sample, row-major.
    pub true_front: Vec<f64>,
    /// Hypervolume reference point.
    pub reference_point: Vec<f64>,
    /// Hypervolume of the true front, where known.
    pub true_hypervolume: Option<f64>,
}

impl PreparedProblem {
    /// Looks `name` up and samples its true front.
    ///
    /// # Errors
    /// [`HarnessError::UnknownProblem`]; [`HarnessError::InvalidOption`]
    /// naming `--front-points` if the sample would not fit in memory.
    pub fn new(name: &str, front_points: usize) -> Result<Self> {
        let problem = benchmark_problem(name)?;
        check_memory(
            "--front-points",
            &front_points.to_string(),
            &format!("the true-front sample of {}", problem.name()),
            true_front_bytes(front_points as u128, problem.objective_count() as u128),
        )?;
        Ok(Self::from_problem(problem, front_points))
    }

    /// `problem` with its true front sampled at `front_points` points (unchecked:
    /// see [`true_front_bytes`]).
    fn from_problem(problem: Box<dyn BenchmarkProblem>, front_points: usize) -> Self {
        let true_front = problem.true_front(front_points.max(1));
        let reference_point = problem.reference_point();
        let true_hypervolume = problem.true_hypervolume();
        Self {
            name: problem.name().to_string(),
            problem,
            true_front,
            reference_point,
            true_hypervolume,
        }
    }

    /// Number of objectives.
    pub fn objective_count(&self) -> usize {
        self.problem.objective_count()
    }
}

fn indicator_error(indicator: &str, e: loft_indicators::IndicatorError) -> HarnessError {
    HarnessError::Indicator {
        indicator: indicator.into(),
        source: e.into(),
    }
}

/// The exact hypervolume, or NaN (reported as undefined) when its cost
/// would exceed [`loft_indicators::HYPERVOLUME_WORK_LIMIT`]: it grows
/// exponentially with the objectives, and a many-objective comparison must
/// not stall on it.
fn bounded_hypervolume(
    front: &[f64],
    m: usize,
    reference: &[f64],
) -> std::result::Result<f64, loft_indicators::IndicatorError> {
    match loft_indicators::hypervolume_limited(
        front,
        m,
        reference,
        loft_indicators::HYPERVOLUME_WORK_LIMIT,
    ) {
        Err(loft_indicators::IndicatorError::TooCostly { .. }) => Ok(f64::NAN),
        other => other,
    }
}

/// The indicators of a front against a prepared problem.
///
/// # Errors
/// [`HarnessError::Indicator`] for inconsistent dimensions.
pub fn front_indicators(front: &[f64], problem: &PreparedProblem) -> Result<FrontIndicators> {
    let m = problem.objective_count();
    let z = &problem.true_front;
    if front.is_empty() {
        return Ok(FrontIndicators {
            hypervolume: 0.0,
            igd: f64::INFINITY,
            igd_plus: f64::INFINITY,
            gd: f64::INFINITY,
            epsilon: f64::INFINITY,
            spacing: f64::NAN,
            front_size: 0,
        });
    }
    let size = front.len() / m;
    Ok(FrontIndicators {
        hypervolume: bounded_hypervolume(front, m, &problem.reference_point)
            .map_err(|e| indicator_error("hv", e))?,
        igd: loft_indicators::igd(front, z, m).map_err(|e| indicator_error("igd", e))?,
        igd_plus: loft_indicators::igd_plus(front, z, m).map_err(|e| indicator_error("igd+", e))?,
        gd: loft_indicators::gd(front, z, m).map_err(|e| indicator_error("gd", e))?,
        epsilon: loft_indicators::additive_epsilon(front, z, m)
            .map_err(|e| indicator_error("epsilon", e))?,
        spacing: if size >= 2 {
            loft_indicators::spacing(front, m).map_err(|e| indicator_error("spacing", e))?
        } else {
            f64::NAN
        },
        front_size: size,
    })
}

/// Records HV and IGD of the feasible non-dominated part of the population
/// after every iteration.
struct CurveObserver<'a> {
    problem: &'a PreparedProblem,
    points: Vec<CurvePoint>,
}

impl Observer for CurveObserver<'_> {
    fn observe(&mut self, view: &IterationView<'_>) -> Control {
        let m = view.population.objective_count;
        // A population the front cannot be taken of (impossible for
        // evaluated values) is recorded as undefined, not as an empty front.
        let Ok(front) = feasible_front(
            view.population.objective_values,
            view.population.violations,
            m,
        ) else {
            self.points.push(CurvePoint {
                evaluations: view.evaluations.base,
                hypervolume: f64::NAN,
                igd: f64::NAN,
            });
            return Control::Continue;
        };
        let (hypervolume, igd) = if front.is_empty() {
            (0.0, f64::INFINITY)
        } else {
            (
                bounded_hypervolume(&front, m, &self.problem.reference_point).unwrap_or(f64::NAN),
                loft_indicators::igd(&front, &self.problem.true_front, m).unwrap_or(f64::NAN),
            )
        };
        self.points.push(CurvePoint {
            evaluations: view.evaluations.base,
            hypervolume,
            igd,
        });
        Control::Continue
    }
}

/// The results of a generic experiment.
pub struct GenericResults {
    /// The configuration.
    pub config: GenericConfig,
    /// The equal budget used.
    pub budget: EqualBudget,
    /// The problems (true fronts, reference points).
    pub problems: Vec<PreparedProblem>,
    /// Every run, ordered by problem, algorithm, replicate.
    pub runs: Vec<GenericRun>,
    /// Wall time of the whole experiment (s).
    pub wall_seconds: f64,
}

/// Checks a configuration and prepares its problems. Cheap checks come
/// first (counts, names, duplicates, the population), then the memory the
/// experiment would need (true-front samples, the working populations, the
/// results kept for the report), and only then are the true fronts sampled.
///
/// # Errors
/// [`HarnessError::InvalidOption`] naming the flag (no seeds, no problems, a
/// duplicate, the constant baseline, a population or budget that does not
/// fit, sizes beyond the available memory), [`HarnessError::UnknownProblem`].
pub fn prepare_generic(config: &GenericConfig) -> Result<(EqualBudget, Vec<PreparedProblem>)> {
    let invalid = |option: &str, value: String, reason: &str| HarnessError::InvalidOption {
        option: option.into(),
        value,
        reason: reason.into(),
    };
    if config.seeds == 0 {
        return Err(invalid(
            "--seeds",
            "0".into(),
            "at least one seed is needed",
        ));
    }
    if config.problems.is_empty() {
        return Err(invalid(
            "--problems",
            String::new(),
            "name at least one problem",
        ));
    }
    if config.front_points == 0 {
        return Err(invalid(
            "--front-points",
            "0".into(),
            "the true front needs at least one point",
        ));
    }
    if config.final_population == 0 {
        return Err(invalid(
            "--population",
            "0".into(),
            "at least one survivor is needed",
        ));
    }
    if config.algorithms.contains(&Algorithm::Nsga2) && !config.final_population.is_multiple_of(2) {
        return Err(invalid(
            "--population",
            config.final_population.to_string(),
            "NSGA-II pairs its parents, so its population (= the MPIOs' final population) must be even",
        ));
    }
    let problems = config
        .problems
        .iter()
        .map(|name| benchmark_problem(name))
        .collect::<Result<Vec<_>>>()?;
    for (i, p) in problems.iter().enumerate() {
        if let Some(j) = problems[..i].iter().position(|q| q.name() == p.name()) {
            return Err(invalid(
                "--problems",
                config.problems.join(","),
                &format!(
                    "`{}` and `{}` are the same problem ({}); name each problem once",
                    config.problems[j],
                    config.problems[i],
                    p.name()
                ),
            ));
        }
    }
    let budget = EqualBudget::for_evaluations(config.evaluations, config.final_population)?;
    for &a in &config.algorithms {
        budget.optimizer(a)?;
    }
    check_generic_memory(config, &budget, &problems)?;
    let problems = problems
        .into_iter()
        .map(|problem| PreparedProblem::from_problem(problem, config.front_points))
        .collect();
    Ok((budget, problems))
}

/// The memory checks of [`prepare_generic`], each blaming the flag whose
/// value drives it.
fn check_generic_memory(
    config: &GenericConfig,
    budget: &EqualBudget,
    problems: &[Box<dyn BenchmarkProblem>],
) -> Result<()> {
    let points = config.front_points as u128;
    for (name, p) in config.problems.iter().zip(problems) {
        let m = p.objective_count() as u128;
        let (option, value) = if m > points {
            ("--problems", name.clone())
        } else {
            ("--front-points", config.front_points.to_string())
        };
        check_memory(
            option,
            &value,
            &format!("the true-front sample of {}", p.name()),
            true_front_bytes(points, m),
        )?;
    }
    let widest = problems
        .iter()
        .map(|p| (p.dimension() + p.objective_count()) as u128)
        .max()
        .unwrap_or(0);
    let threads = RunOptions::default().thread_count().unwrap_or(1) as u128;
    let population = budget.mpio_population.max(2 * budget.final_population) as u128;
    check_memory(
        "--evaluations",
        &config.evaluations.to_string(),
        &format!(
            "{threads} working population(s) of {population} (the MPIO schedule sized for the budget)"
        ),
        threads.saturating_mul(matrix_bytes(population, widest + 4, 4)),
    )?;
    let runs = problems.len() as u128 * config.algorithms.len() as u128 * config.seeds as u128;
    let per_run = matrix_bytes(budget.final_population as u128, widest, 1)
        + 24 * budget.mpio_iterations.max(1) as u128
        + 512;
    check_memory(
        "--seeds",
        &config.seeds.to_string(),
        &format!("the results of {runs} runs"),
        runs.saturating_mul(per_run),
    )
}

/// Rough bytes of sampling a true front of `points` points in `m`
/// objectives (a sample of at least the `m` corners, and a working copy).
pub(crate) fn true_front_bytes(points: u128, m: u128) -> u128 {
    matrix_bytes(points.max(m), m, 2)
}

/// Runs a generic experiment.
///
/// # Errors
/// As [`prepare_generic`], and [`HarnessError::Optimizer`] for a failed run.
pub fn run_generic(config: &GenericConfig, options: RunOptions) -> Result<GenericResults> {
    let started = Instant::now();
    let (budget, problems) = prepare_generic(config)?;
    let jobs: Vec<(usize, Algorithm, usize)> = (0..problems.len())
        .flat_map(|p| {
            config
                .algorithms
                .iter()
                .flat_map(move |&a| (0..config.seeds).map(move |s| (p, a, s)))
        })
        .collect();
    let runs = run_indexed(&config.name, jobs.len(), options, |i| {
        let (p, algorithm, seed_index) = jobs[i];
        let problem = &problems[p];
        let seed = derive_seed(config.experiment_seed, &[seed_index as u64]);
        let (optimizer, run_budget) = budget.optimizer(algorithm)?;
        let mut observer = CurveObserver {
            problem,
            points: Vec::new(),
        };
        let clock = Instant::now();
        let problem_ref: &dyn loft_core::Problem = problem.problem.as_ref();
        let outcome = optimizer
            .run(problem_ref, run_budget, seed, &mut observer)
            .map_err(|source| HarnessError::Optimizer {
                algorithm: algorithm.name().into(),
                problem: problem.name.clone(),
                source: Box::new(source),
            })?;
        let wall_seconds = clock.elapsed().as_secs_f64();
        // The outcome's feasible first front (its non-dominated feasible members, in index order).
        let front = outcome.feasible_front().objective_matrix().to_vec();
        Ok(GenericRun {
            problem: problem.name.clone(),
            algorithm,
            seed_index,
            seed,
            indicators: front_indicators(&front, problem)?,
            evaluations: outcome.evaluations.base,
            recreations: outcome.evaluations.recreations,
            iterations: outcome.iterations,
            front,
            curve: observer.points,
            wall_seconds,
        })
    })?;
    Ok(GenericResults {
        config: config.clone(),
        budget,
        problems,
        runs,
        wall_seconds: started.elapsed().as_secs_f64(),
    })
}
