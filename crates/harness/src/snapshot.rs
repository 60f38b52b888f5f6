//! The decision-snapshot experiment: the paper's central claim ("a better
//! Pareto front with a small population and few iterations") tested without
//! the chaos of the closed loop.
//!
//! 1. Fly a reference flight (default: hmpio, replicate 0 of the flocking
//!    experiment's seeds) and freeze the swarm at chosen decision times.
//! 2. Build every UAV's decision problem at each time (Cost1, Cost2 with the
//!    hard constraints Cost3, Cost4 as violation).
//! 3. Run every algorithm on each problem `repeats` times under the equal
//!    budget (repeat `r` of problem `q` uses `derive_seed(seed, &[q, r])` for
//!    every algorithm).
//! 4. Build a reference front per problem: the feasible non-dominated union
//!    of long runs (NSGA-II and the modified MPIO with `reference_multiplier`
//!    times the budget, two seeds each) and of every front of step 3.
//! 5. Score each front after normalising both objectives by the reference
//!    front's ideal and nadir points: hypervolume with reference point
//!    (1.1, 1.1), IGD against the normalised reference front; and the Eq. 24
//!    choice (the decision the UAV would actually fly), normalised the same way.

use std::time::Instant;

use loft_core::{derive_seed, Budget, NoopObserver, Optimizer, Problem};
use loft_flock::{select_decision, DecisionProblem, Flight, Scenario};
use loft_hmpio::{ModifiedMpio, ModifiedMpioParams};
use loft_nsga2::{Nsga2, Nsga2Params};
use serde::{Deserialize, Serialize};

use crate::algorithms::{Algorithm, EqualBudget};
use crate::error::{HarnessError, Result};
use crate::flocking::{checked_budget, flight_controller, fly_once, validate_scenario};
use crate::fronts::feasible_front;
use crate::limits::{check_memory, matrix_bytes};
use crate::runner::{run_indexed, RunOptions};

/// Stream index of the long reference runs.
pub const REFERENCE_STREAM: u64 = 0x7265_6600; // "ref"
/// Normalised hypervolume reference point coordinate.
pub const NORMALISED_REFERENCE: f64 = 1.1;

/// Configuration of a decision-snapshot experiment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SnapshotConfig {
    /// Experiment name.
    pub name: String,
    /// The scenario.
    pub scenario: Scenario,
    /// Where it came from.
    pub scenario_source: String,
    /// Controller of the reference flight.
    pub reference_algorithm: Algorithm,
    /// Replicate index of the reference flight (its seed is
    /// `derive_seed(experiment_seed, &[index])`, as in the flocking experiment).
    pub reference_seed_index: usize,
    /// Decision times (s) at which the swarm is frozen.
    pub times: Vec<f64>,
    /// Algorithms compared on the frozen problems.
    pub algorithms: Vec<Algorithm>,
    /// Runs per (problem, algorithm).
    pub repeats: usize,
    /// The experiment seed.
    pub experiment_seed: u64,
    /// Budget multiplier of the long reference runs.
    pub reference_multiplier: u64,
}

impl SnapshotConfig {
    /// Defaults: the paper scenario, reference flight hmpio replicate 0,
    /// times 2.5, 7.5, 12.5, 17.5, 22.5, 27.5 s (every UAV: 30 problems), the
    /// four controllers, 20 repeats, seed 2024, reference runs at 20× the budget.
    pub fn paper() -> Self {
        Self {
            name: "snapshot".into(),
            scenario: Scenario::paper(),
            scenario_source: "embedded paper scenario".into(),
            reference_algorithm: Algorithm::Hmpio,
            reference_seed_index: 0,
            times: vec![2.5, 7.5, 12.5, 17.5, 22.5, 27.5],
            algorithms: Algorithm::ALL.to_vec(),
            repeats: 20,
            experiment_seed: 2024,
            reference_multiplier: 20,
        }
    }
}

/// One frozen decision problem.
pub struct FrozenProblem {
    /// Index of the problem in the experiment.
    pub index: usize,
    /// Control step of the reference flight.
    pub step: usize,
    /// Time (s).
    pub t: f64,
    /// The deciding UAV.
    pub uav: usize,
    /// Obstacles it detects.
    pub detected: usize,
    /// Its neighbours.
    pub neighbours: usize,
    /// The problem.
    pub problem: DecisionProblem,
    /// Reference front (raw objectives, row-major; empty if nothing feasible was ever found).
    pub reference_front: Vec<f64>,
    /// Ideal point of the reference front.
    pub ideal: [f64; 2],
    /// Per-objective scale (nadir − ideal, 1 where that is 0).
    pub scale: [f64; 2],
}

impl FrozenProblem {
    /// One objective vector `(Cost1, Cost2)` in the reference front's
    /// normalisation: `(f - ideal) / scale` per objective.
    pub(crate) fn normalise_point(&self, f: &[f64]) -> [f64; 2] {
        [
            (f[0] - self.ideal[0]) / self.scale[0],
            (f[1] - self.ideal[1]) / self.scale[1],
        ]
    }

    fn normalise(&self, front: &[f64]) -> Vec<f64> {
        front
            .chunks(2)
            .flat_map(|f| self.normalise_point(f))
            .collect()
    }
}

/// One run on a frozen problem.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SnapshotRun {
    /// Problem index.
    pub problem: usize,
    /// Algorithm.
    pub algorithm: Algorithm,
    /// Repeat index.
    pub repeat: usize,
    /// Seed.
    pub seed: u64,
    /// The feasible non-dominated front found (raw objectives, row-major).
    pub front: Vec<f64>,
    /// Normalised hypervolume (0 if nothing feasible).
    pub hypervolume: f64,
    /// Normalised IGD (`+∞` if nothing feasible).
    pub igd: f64,
    /// Feasible front size.
    pub front_size: usize,
    /// Extent of the normalised front along Cost1 (max − min; 0 for one point or none):
    /// how much of the trade-off the front covers (the reference front's extent is 1).
    pub extent: f64,
    /// The Eq. 24 choice: (Cost1, Cost2), raw.
    pub chosen: [f64; 2],
    /// The choice, normalised like the fronts.
    pub chosen_normalised: [f64; 2],
    /// Whether Eq. 24 had no feasible candidate.
    pub fallback: bool,
    /// Base evaluations.
    pub evaluations: u64,
    /// Re-creation evaluations.
    pub recreations: u64,
}

/// Results of a decision-snapshot experiment.
pub struct SnapshotResults {
    /// Configuration.
    pub config: SnapshotConfig,
    /// Equal budget.
    pub budget: EqualBudget,
    /// The reference flight.
    pub reference_flight: Flight,
    /// The frozen problems.
    pub problems: Vec<FrozenProblem>,
    /// Every run, ordered by problem, algorithm, repeat.
    pub runs: Vec<SnapshotRun>,
    /// Evaluations of the reference runs per problem.
    pub reference_evaluations: u64,
    /// Wall time (s).
    pub wall_seconds: f64,
}

fn bad(option: &str, value: String, reason: &str) -> HarnessError {
    HarnessError::InvalidOption {
        option: option.into(),
        value,
        reason: reason.into(),
    }
}

struct RawRun {
    front: Vec<f64>,
    chosen: [f64; 2],
    fallback: bool,
    evaluations: u64,
    recreations: u64,
}

/// Largest `--reference-multiplier`: the long reference runs' cost grows
/// linearly with it, and beyond this the experiment takes days.
pub const MAX_REFERENCE_MULTIPLIER: u64 = 10_000;

/// Base evaluations of each long reference run: `reference_multiplier` × the
/// equal budget, checked to be representable and to give a modified-MPIO
/// schedule whose population fits in memory.
fn reference_evaluations(config: &SnapshotConfig, budget: &EqualBudget) -> Result<u64> {
    let value = config.reference_multiplier.to_string();
    let evaluations = budget
        .base_evaluations
        .checked_mul(config.reference_multiplier)
        .ok_or_else(|| {
            bad(
                "--reference-multiplier",
                value.clone(),
                &format!(
                    "{} × {} base evaluations does not fit in 64 bits",
                    config.reference_multiplier, budget.base_evaluations
                ),
            )
        })?;
    let schedule = ModifiedMpioParams::for_budget(evaluations, 100)
        .map_err(|e| bad("--reference-multiplier", value.clone(), &e.to_string()))?;
    let variables = config.scenario.uavs.len() as u128;
    check_memory(
        "--reference-multiplier",
        &value,
        &format!(
            "the long reference runs' population of {} pigeons",
            schedule.shared.population
        ),
        matrix_bytes(schedule.shared.population as u128, variables + 8, 4),
    )?;
    Ok(evaluations)
}

fn solve(
    optimizer: &dyn Optimizer,
    budget: Budget,
    problem: &DecisionProblem,
    seed: u64,
    algorithm: &str,
) -> Result<RawRun> {
    let outcome = optimizer
        .run(problem, budget, seed, &mut NoopObserver)
        .map_err(|source| HarnessError::Optimizer {
            algorithm: algorithm.into(),
            problem: problem.name().into(),
            source: Box::new(source),
        })?;
    let front = outcome.feasible_front().objective_matrix().to_vec();
    let choice = select_decision(&outcome.population, &outcome.first_front).ok_or_else(|| {
        HarnessError::NoChoice {
            algorithm: algorithm.into(),
            problem: problem.name().into(),
        }
    })?;
    let f = outcome.population.objectives(choice.index);
    Ok(RawRun {
        front,
        chosen: [f[0], f[1]],
        fallback: choice.fallback,
        evaluations: outcome.evaluations.base,
        recreations: outcome.evaluations.recreations,
    })
}

/// Checks a decision-snapshot configuration before anything is flown: the
/// counts, the times, the scenario, the budget and the long reference runs.
/// Returns the equal budget and the decision steps of `times`.
///
/// # Errors
/// [`HarnessError::InvalidOption`] (no times, a time that is not a decision
/// time of the flight, no repeats, a multiplier out of range), scenario and
/// optimizer-configuration errors.
pub fn check_snapshot(config: &SnapshotConfig) -> Result<(EqualBudget, Vec<usize>)> {
    if config.repeats == 0 {
        return Err(bad(
            "--repeats",
            "0".into(),
            "at least one repeat is needed",
        ));
    }
    if config.times.is_empty() {
        return Err(bad(
            "--times",
            String::new(),
            "name at least one decision time",
        ));
    }
    if config.reference_multiplier == 0 || config.reference_multiplier > MAX_REFERENCE_MULTIPLIER {
        return Err(bad(
            "--reference-multiplier",
            config.reference_multiplier.to_string(),
            &format!(
                "must be between 1 and {MAX_REFERENCE_MULTIPLIER} (each of the 4 long runs per \
                 problem costs the multiplier × the equal budget: at the limit, {:.1} million \
                 evaluations per run for the paper's budget of 780, hours in all)",
                (MAX_REFERENCE_MULTIPLIER * 780) as f64 / 1e6
            ),
        ));
    }
    if config.algorithms.is_empty() {
        return Err(bad(
            "--algorithms",
            String::new(),
            "name at least one algorithm",
        ));
    }
    validate_scenario(&config.scenario, &config.scenario_source)?;
    let budget = checked_budget(
        &config.scenario,
        &config.scenario_source,
        &config.algorithms,
    )?;
    reference_evaluations(config, &budget)?;
    let ts = config.scenario.simulation.ts;
    let steps = config.scenario.steps();
    let mut decision_steps = Vec::new();
    for &t in &config.times {
        let step = (t / ts).round();
        if !(t.is_finite() && t >= 0.0) || (step * ts - t).abs() > 1e-9 || step as usize >= steps {
            return Err(bad(
                "--times",
                t.to_string(),
                &format!(
                    "must be a decision time k·ts (ts = {ts} s) below {} s",
                    steps as f64 * ts
                ),
            ));
        }
        decision_steps.push(step as usize);
    }
    Ok((budget, decision_steps))
}

/// Runs a decision-snapshot experiment.
///
/// # Errors
/// As [`check_snapshot`], and flight and optimizer errors.
pub fn run_snapshot(config: &SnapshotConfig, options: RunOptions) -> Result<SnapshotResults> {
    let started = Instant::now();
    let (budget, decision_steps) = check_snapshot(config)?;
    // 1. The reference flight.
    let flight_seed = derive_seed(
        config.experiment_seed,
        &[config.reference_seed_index as u64],
    );
    let reference = fly_once(
        &config.scenario,
        config.reference_algorithm,
        &budget,
        config.reference_seed_index,
        flight_seed,
        0.0,
    )?;
    let flight = reference.flight;
    // 2. Frozen problems.
    let mut problems = Vec::new();
    for &step in &decision_steps {
        let snapshot = flight
            .snapshot(step)
            .map_err(|source| HarnessError::Flight {
                algorithm: config.reference_algorithm.name().into(),
                seed: flight_seed,
                source: Box::new(source),
            })?;
        for uav in 0..snapshot.states.len() {
            let problem = snapshot
                .decision_problem(&config.scenario, uav)
                .map_err(|source| HarnessError::Flight {
                    algorithm: config.reference_algorithm.name().into(),
                    seed: flight_seed,
                    source: Box::new(source),
                })?;
            let record = flight.record(step, uav);
            problems.push(FrozenProblem {
                index: problems.len(),
                step,
                t: snapshot.t,
                uav,
                detected: record.map_or(0, |r| r.detected),
                neighbours: problem.neighbours().len(),
                problem,
                reference_front: Vec::new(),
                ideal: [0.0; 2],
                scale: [1.0; 2],
            });
        }
    }
    // 3. Every algorithm on every problem.
    let jobs: Vec<(usize, Algorithm, usize)> = (0..problems.len())
        .flat_map(|q| {
            config
                .algorithms
                .iter()
                .flat_map(move |&a| (0..config.repeats).map(move |r| (q, a, r)))
        })
        .collect();
    let raw = run_indexed(&config.name, jobs.len(), options, |i| {
        let (q, algorithm, repeat) = jobs[i];
        let seed = derive_seed(config.experiment_seed, &[q as u64, repeat as u64]);
        let (optimizer, run_budget) = flight_controller(algorithm, &budget)?;
        solve(
            optimizer.as_ref(),
            run_budget,
            &problems[q].problem,
            seed,
            algorithm.name(),
        )
    })?;
    // 4. Long reference runs: NSGA-II and the modified MPIO, two seeds each.
    let reference_evaluations = reference_evaluations(config, &budget)?;
    let long_nsga2 = Nsga2::new(Nsga2Params::new().population(100)).map_err(|e| {
        HarnessError::Configuration {
            algorithm: "nsga2 (reference)".into(),
            source: e.into(),
        }
    })?;
    let long_hmpio_params = ModifiedMpioParams::for_budget(reference_evaluations, 100)
        .or_else(|_| ModifiedMpioParams::for_budget(reference_evaluations, 20))
        .map_err(|e| HarnessError::Configuration {
            algorithm: "hmpio (reference)".into(),
            source: e.into(),
        })?;
    let long_hmpio =
        ModifiedMpio::new(long_hmpio_params).map_err(|e| HarnessError::Configuration {
            algorithm: "hmpio (reference)".into(),
            source: e.into(),
        })?;
    let long_runs = run_indexed(
        &format!("{} (reference fronts)", config.name),
        problems.len() * 4,
        options,
        |i| {
            let (q, k) = (i / 4, i % 4);
            let seed = derive_seed(
                config.experiment_seed,
                &[REFERENCE_STREAM, q as u64, k as u64],
            );
            let (optimizer, run_budget): (&dyn Optimizer, Budget) = if k < 2 {
                (&long_nsga2, Budget::evaluations(reference_evaluations))
            } else {
                (&long_hmpio, Budget::unlimited())
            };
            solve(
                optimizer,
                run_budget,
                &problems[q].problem,
                seed,
                "reference",
            )
            .map(|r| r.front)
        },
    )?;
    // 5. Reference fronts, normalisation, scores.
    let per_problem = config.algorithms.len() * config.repeats;
    for (q, p) in problems.iter_mut().enumerate() {
        let mut union: Vec<f64> = long_runs[q * 4..q * 4 + 4].concat();
        for r in &raw[q * per_problem..(q + 1) * per_problem] {
            union.extend_from_slice(&r.front);
        }
        let zeros = vec![0.0; union.len() / 2];
        p.reference_front =
            feasible_front(&union, &zeros, 2).map_err(|e| HarnessError::Indicator {
                indicator: "reference front".into(),
                source: e.into(),
            })?;
        if !p.reference_front.is_empty() {
            for k in 0..2 {
                let values = p.reference_front.iter().skip(k).step_by(2);
                let lo = values.clone().copied().fold(f64::INFINITY, f64::min);
                let hi = values.copied().fold(f64::NEG_INFINITY, f64::max);
                p.ideal[k] = lo;
                p.scale[k] = if hi - lo > 1e-12 * lo.abs().max(1.0) {
                    hi - lo
                } else {
                    1.0
                };
            }
        }
    }
    let mut runs = Vec::with_capacity(raw.len());
    for ((q, algorithm, repeat), r) in jobs.iter().copied().zip(raw) {
        let p = &problems[q];
        let normalised = p.normalise(&r.front);
        let reference = p.normalise(&p.reference_front);
        let (hypervolume, igd) = if normalised.is_empty() || reference.is_empty() {
            (0.0, f64::INFINITY)
        } else {
            let hv = loft_indicators::hypervolume(&normalised, 2, &[NORMALISED_REFERENCE; 2])
                .map_err(|e| HarnessError::Indicator {
                    indicator: "hv".into(),
                    source: e.into(),
                })?;
            let igd = loft_indicators::igd(&normalised, &reference, 2).map_err(|e| {
                HarnessError::Indicator {
                    indicator: "igd".into(),
                    source: e.into(),
                }
            })?;
            (hv, igd)
        };
        let chosen_normalised = p.normalise_point(&r.chosen);
        let extent = if normalised.len() >= 4 {
            let c1 = normalised.iter().step_by(2);
            c1.clone().copied().fold(f64::NEG_INFINITY, f64::max)
                - c1.copied().fold(f64::INFINITY, f64::min)
        } else {
            0.0
        };
        runs.push(SnapshotRun {
            extent,
            problem: q,
            algorithm,
            repeat,
            seed: derive_seed(config.experiment_seed, &[q as u64, repeat as u64]),
            front_size: r.front.len() / 2,
            front: r.front,
            hypervolume,
            igd,
            chosen: r.chosen,
            chosen_normalised,
            fallback: r.fallback,
            evaluations: r.evaluations,
            recreations: r.recreations,
        });
    }
    Ok(SnapshotResults {
        config: config.clone(),
        budget,
        reference_flight: flight,
        problems,
        runs,
        reference_evaluations,
        wall_seconds: started.elapsed().as_secs_f64(),
    })
}
