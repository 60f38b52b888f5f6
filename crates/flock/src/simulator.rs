//! The distributed simulation loop of §4.6 (paper §5 Steps 1–14).
//!
//! Per control step `t = 0, ts, …` every UAV builds its decision problem from the
//! states at `t` (perception, neighbour set, one-step prediction), runs the optimizer
//! on it with its own seed `derive_seed(seed, &[step, uav])`, picks `w_i` by Eq. 24 and
//! moves over the period exactly as its prediction does. Synchronous by default (all
//! UAVs decide from the states at `t`, decisions in parallel with rayon, the result
//! independent of the thread count); the seed's sequential order is an option.

use loft_core::{
    derive_seed, Bounds, Budget, EvaluationCounts, NoopObserver, Optimizer, Population, Problem,
};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::angles::wrap_angle;
use crate::decision::DecisionProblem;
use crate::error::{FlockError, OutcomeDefect, StreamError};
use crate::flight::{Flight, StepRecord, StepSink};
use crate::limits::MAX_STORED_LOG_BYTES;
use crate::metrics::{FlightMetrics, MetricsAccumulator, UavMetrics};
use crate::model::UavState;
use crate::scenario::Scenario;
use crate::selection::{try_select, SelectionProblem};
use crate::settings::{UpdateOrder, WeightLayout};

/// Where a flight is, reported after every control step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightProgress {
    /// Control steps completed (1 after the first).
    pub completed: usize,
    /// Control steps in the flight.
    pub steps: usize,
    /// Simulated time reached (s).
    pub t: f64,
}

/// A streamed flight ([`fly_with_sink`](crate::fly_with_sink)): everything of a
/// [`Flight`] but its records (which went to the sink), with the metrics computed
/// as it flew.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FlightSummary {
    /// The scenario's name.
    pub scenario: String,
    /// The optimizer's name.
    pub optimizer: String,
    /// The flight's seed.
    pub seed: u64,
    /// The per-decision budget.
    pub budget: Budget,
    /// Sampling period `ts` (s).
    pub ts: f64,
    /// Number of UAVs.
    pub uavs: usize,
    /// Number of control steps.
    pub steps: usize,
    /// The layout of the records' weights.
    pub weight_layout: WeightLayout,
    /// States at `t = steps · ts`.
    pub final_states: Vec<UavState>,
    /// Evaluations of the whole flight.
    pub evaluations: EvaluationCounts,
    /// The flight metrics under the scenario flown (equal to
    /// [`Flight::metrics`] of the same flight).
    pub metrics: FlightMetrics,
    /// The per-UAV metrics (equal to [`Flight::uav_metrics`]).
    pub uav_metrics: Vec<UavMetrics>,
}

impl FlightSummary {
    /// The [`Flight`] of this summary with `records` (e.g. kept by the sink).
    pub fn into_flight(self, records: Vec<StepRecord>) -> Flight {
        Flight {
            scenario: self.scenario,
            optimizer: self.optimizer,
            seed: self.seed,
            budget: self.budget,
            ts: self.ts,
            uavs: self.uavs,
            steps: self.steps,
            weight_layout: self.weight_layout,
            records,
            final_states: self.final_states,
        }
    }
}

/// Flies `scenario` with `optimizer` deciding every UAV's weights at every step
/// within `budget` (per decision), reproducibly from `seed`, and keeps the whole step
/// log in the returned [`Flight`]. For a flight too large to keep (many UAVs, many
/// steps), [`fly_with_sink`] streams the log instead.
///
/// ```
/// use loft_core::Budget;
/// use loft_flock::{fly, ConstantWeights, Scenario};
/// let mut scenario = Scenario::paper();
/// scenario.simulation.t_max = 4.5; // 10 steps, to keep the example short
/// let flight = fly(&scenario, &ConstantWeights::new(), Budget::unlimited(), 1)?;
/// assert_eq!(flight.steps, 10);
/// assert_eq!(flight.records.len(), 10 * 5);
/// assert!(flight.final_states.iter().all(|s| s.x > 50.0));
/// # Ok::<(), loft_flock::FlockError>(())
/// ```
///
/// # Errors
/// [`FlockError::Scenario`] for an invalid scenario, [`FlockError::LogTooLarge`] if
/// the log would exceed [`MAX_STORED_LOG_BYTES`](crate::limits::MAX_STORED_LOG_BYTES),
/// [`FlockError::Optimizer`] when the optimizer fails (naming step and UAV, with the
/// optimizer's error as its source: e.g. a budget its schedule cannot honour),
/// [`FlockError::UnusableOutcome`] for an outcome that cannot be flown (a population
/// not of the decision problem's shape or inconsistent, a first-front index outside
/// it, chosen weights that are not finite or outside the decision bounds: an
/// outcome built by the executor has a valid shape and front, but a custom
/// [`Optimizer`] may return anything), [`FlockError::NonFiniteState`] if a state
/// becomes NaN.
pub fn fly(
    scenario: &Scenario,
    optimizer: &dyn Optimizer,
    budget: Budget,
    seed: u64,
) -> Result<Flight, FlockError> {
    fly_with_progress(scenario, optimizer, budget, seed, &mut |_| {})
}

/// As [`fly`], calling `progress` (on the calling thread) after every control step.
///
/// # Errors
/// As [`fly`].
pub fn fly_with_progress(
    scenario: &Scenario,
    optimizer: &dyn Optimizer,
    budget: Budget,
    seed: u64,
    progress: &mut dyn FnMut(FlightProgress),
) -> Result<Flight, FlockError> {
    scenario.validate()?;
    check_stored_size(scenario)?;
    let n = scenario.uavs.len();
    let steps = scenario.steps();
    let mut records = Vec::with_capacity(steps * n);
    let final_states = run_steps(
        scenario,
        optimizer,
        budget,
        seed,
        &mut |_, step_records| {
            records.extend(step_records);
            Ok::<(), FlockError>(())
        },
        progress,
    )?;
    Ok(Flight {
        scenario: scenario.name.clone(),
        optimizer: optimizer.name().to_string(),
        seed,
        budget,
        ts: scenario.simulation.ts,
        uavs: n,
        steps,
        weight_layout: scenario.simulation.weight_layout,
        records,
        final_states,
    })
}

/// As [`fly_with_progress`], but the step log goes to `sink` one control step at a
/// time instead of being kept, and the metrics are computed as the flight goes
/// ([`MetricsAccumulator`]): memory does not grow with the number of steps. The
/// flight is the same as [`fly`]'s, bit for bit, and so are the records the sink
/// receives and the metrics.
///
/// ```
/// use loft_core::Budget;
/// use loft_flock::{fly, fly_with_sink, RandomSearch, Scenario, StepRecord};
/// let mut scenario = Scenario::paper();
/// scenario.simulation.t_max = 3.0;
/// let optimizer = RandomSearch::new(40);
/// let mut fallbacks = 0;
/// let mut sink = |records: &[StepRecord]| {
///     fallbacks += records.iter().filter(|r| r.fallback).count();
///     Ok(())
/// };
/// let summary = fly_with_sink(&scenario, &optimizer, Budget::evaluations(40), 5, &mut sink, &mut |_| {})?;
/// let flight = fly(&scenario, &optimizer, Budget::evaluations(40), 5)?;
/// assert_eq!(summary.final_states, flight.final_states);
/// assert_eq!(summary.metrics, flight.metrics(&scenario));
/// assert_eq!(fallbacks as u64, summary.metrics.infeasible_decisions);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// [`StreamError::Flight`] as [`fly`] (but never `LogTooLarge`),
/// [`StreamError::Sink`] when the sink fails (the flight stops there).
pub fn fly_with_sink(
    scenario: &Scenario,
    optimizer: &dyn Optimizer,
    budget: Budget,
    seed: u64,
    sink: &mut dyn StepSink,
    progress: &mut dyn FnMut(FlightProgress),
) -> Result<FlightSummary, StreamError> {
    scenario.validate().map_err(FlockError::from)?;
    let n = scenario.uavs.len();
    let steps = scenario.steps();
    let ts = scenario.simulation.ts;
    let mut accumulator = MetricsAccumulator::new(scenario);
    let mut evaluations = EvaluationCounts::default();
    let final_states = run_steps::<StreamError>(
        scenario,
        optimizer,
        budget,
        seed,
        &mut |step, records| {
            sink.step(&records).map_err(|source| StreamError::Sink {
                step,
                steps,
                source,
            })?;
            for r in &records {
                evaluations.base += r.evaluations;
                evaluations.recreations += r.recreations;
            }
            accumulator.push_step(&records);
            Ok(())
        },
        progress,
    )?;
    sink.finish(steps, steps as f64 * ts, &final_states)
        .map_err(|source| StreamError::Sink {
            step: steps,
            steps,
            source,
        })?;
    let (metrics, uav_metrics) = accumulator.finish(&final_states);
    Ok(FlightSummary {
        scenario: scenario.name.clone(),
        optimizer: optimizer.name().to_string(),
        seed,
        budget,
        ts,
        uavs: n,
        steps,
        weight_layout: scenario.simulation.weight_layout,
        final_states,
        evaluations,
        metrics,
        uav_metrics,
    })
}

/// Refuses a flight whose kept log would exceed `MAX_STORED_LOG_BYTES` (a lower
/// estimate: the records and the weights they must hold).
fn check_stored_size(scenario: &Scenario) -> Result<(), FlockError> {
    let (steps, uavs) = (scenario.steps(), scenario.uavs.len());
    let weights = match scenario.simulation.weight_layout {
        WeightLayout::Paper => uavs,
        WeightLayout::Compact => 1,
    };
    let per_record =
        (std::mem::size_of::<StepRecord>() + weights * std::mem::size_of::<f64>()) as u64;
    let estimated_bytes = (steps as u64)
        .saturating_mul(uavs as u64)
        .saturating_mul(per_record);
    if estimated_bytes > MAX_STORED_LOG_BYTES {
        return Err(FlockError::LogTooLarge {
            steps,
            uavs,
            estimated_bytes,
            max_bytes: MAX_STORED_LOG_BYTES,
        });
    }
    Ok(())
}

/// The control loop of a validated scenario: hands every step's records (in UAV
/// order) to `on_step` and returns the final states.
fn run_steps<E: From<FlockError>>(
    scenario: &Scenario,
    optimizer: &dyn Optimizer,
    budget: Budget,
    seed: u64,
    on_step: &mut dyn FnMut(usize, Vec<StepRecord>) -> Result<(), E>,
    progress: &mut dyn FnMut(FlightProgress),
) -> Result<Vec<UavState>, E> {
    let n = scenario.uavs.len();
    let steps = scenario.steps();
    let ts = scenario.simulation.ts;
    let mut states: Vec<UavState> = scenario
        .uavs
        .iter()
        .map(|s| UavState {
            psi: wrap_angle(s.psi),
            ..*s
        })
        .collect();
    for step in 0..steps {
        let t = step as f64 * ts;
        let decided: Vec<(StepRecord, UavState)> = match scenario.simulation.update_order {
            UpdateOrder::Synchronous => {
                let results: Vec<Result<(StepRecord, UavState), FlockError>> = (0..n)
                    .into_par_iter()
                    .map(|uav| decide(scenario, &states, uav, step, t, optimizer, budget, seed))
                    .collect();
                // In UAV order, so the reported error does not depend on scheduling.
                results.into_iter().collect::<Result<_, _>>()?
            }
            UpdateOrder::Sequential => {
                let mut current = states.clone();
                let mut out = Vec::with_capacity(n);
                for uav in 0..n {
                    let (record, next) =
                        decide(scenario, &current, uav, step, t, optimizer, budget, seed)?;
                    current[uav] = next;
                    out.push((record, next));
                }
                out
            }
        };
        let mut records = Vec::with_capacity(n);
        for (uav, (record, next)) in decided.into_iter().enumerate() {
            records.push(record);
            states[uav] = next;
        }
        on_step(step, records)?;
        progress(FlightProgress {
            completed: step + 1,
            steps,
            t: (step + 1) as f64 * ts,
        });
    }
    Ok(states)
}

/// One decision of UAV `uav` at step `step`, and its state at `t + ts`.
#[allow(clippy::too_many_arguments)]
fn decide(
    scenario: &Scenario,
    states: &[UavState],
    uav: usize,
    step: usize,
    t: f64,
    optimizer: &dyn Optimizer,
    budget: Budget,
    seed: u64,
) -> Result<(StepRecord, UavState), FlockError> {
    let problem = DecisionProblem::build(scenario, states, uav, t)?;
    let decision_seed = derive_seed(seed, &[step as u64, uav as u64]);
    let outcome = optimizer
        .run(&problem, budget, decision_seed, &mut NoopObserver)
        .map_err(|source| FlockError::Optimizer {
            optimizer: optimizer.name().to_string(),
            step,
            uav,
            source: Box::new(source),
        })?;
    let unusable = |reason: OutcomeDefect| FlockError::UnusableOutcome {
        optimizer: optimizer.name().to_string(),
        step,
        uav,
        reason,
    };
    let population = &outcome.population;
    check_population(population, &problem).map_err(unusable)?;
    let selection = try_select(population, &outcome.first_front).map_err(|p| {
        unusable(match p {
            SelectionProblem::Empty => OutcomeDefect::EmptyPopulation,
            SelectionProblem::TooFewObjectives(got) => {
                OutcomeDefect::ObjectiveCount { expected: 2, got }
            }
            SelectionProblem::FrontIndex(index) => OutcomeDefect::FrontIndex {
                index,
                len: population.len(),
            },
        })
    })?;
    let w = population.decision(selection.index);
    check_weights(selection.index, w, problem.bounds()).map_err(unusable)?;
    // The real motion is the chosen candidate's prediction (the extra evaluation is
    // not charged to the optimizer's budget).
    let prediction = problem.predict(w)?;
    if !prediction.state.is_finite() {
        return Err(FlockError::NonFiniteState {
            uav,
            state: format!("{:?}", prediction.state),
        });
    }
    let perception = problem.perception();
    let record = StepRecord {
        step,
        t,
        uav,
        state: states[uav],
        detected: perception.detected.len(),
        detected_obstacles: perception.detected.clone(),
        nearest_obstacle: perception.nearest,
        theta_m: perception.theta_m,
        aim: perception.aim,
        neighbours: problem.neighbours().len(),
        neighbour_ids: problem.neighbours().to_vec(),
        weight_layout: problem.layout(),
        // The decision vector as flown: in the paper's layout `n` components (what
        // `paper_weights` gives), in the compact one `1 + |N_i|`.
        weights: w.to_vec(),
        cost1: prediction.costs.cost1,
        cost2: prediction.costs.cost2,
        cost3: prediction.costs.cost3,
        cost4: prediction.costs.cost4,
        cv: prediction.costs.cv,
        evaluations: outcome.evaluations.base,
        recreations: outcome.evaluations.recreations,
        front_size: outcome.first_front.len(),
        fallback: selection.fallback,
    };
    Ok((record, prediction.state))
}

/// The population has the problem's shape (dimension, objective and constraint
/// counts) and row-major parts of consistent lengths. An outcome built by the
/// executor always has; a custom [`Optimizer`] may return anything (a
/// deserialized `Population` is not checked, for one), and a misaligned row
/// would fly the wrong weights.
fn check_population(
    population: &Population,
    problem: &DecisionProblem,
) -> Result<(), OutcomeDefect> {
    let (expected, got) = (problem.dimension(), population.dimension());
    if expected != got {
        return Err(OutcomeDefect::Dimension { expected, got });
    }
    let (expected, got) = (problem.objective_count(), population.objective_count());
    if expected != got {
        return Err(OutcomeDefect::ObjectiveCount { expected, got });
    }
    let (expected, got) = (problem.constraint_count(), population.constraint_count());
    if expected != got {
        return Err(OutcomeDefect::ConstraintCount { expected, got });
    }
    let candidates = population.len();
    for (part, len, width) in [
        (
            "decisions",
            population.decision_matrix().len(),
            population.dimension(),
        ),
        (
            "objective values",
            population.objective_matrix().len(),
            population.objective_count(),
        ),
        (
            "constraint values",
            population.constraint_matrix().len(),
            population.constraint_count(),
        ),
    ] {
        if candidates.checked_mul(width) != Some(len) {
            return Err(OutcomeDefect::Inconsistent {
                part,
                len,
                candidates,
                width,
            });
        }
    }
    Ok(())
}

/// The chosen weights are a point of the decision space: finite, within the bounds.
fn check_weights(candidate: usize, w: &[f64], bounds: &Bounds) -> Result<(), OutcomeDefect> {
    for (component, (&value, (&lower, &upper))) in w
        .iter()
        .zip(bounds.lower().iter().zip(bounds.upper()))
        .enumerate()
    {
        if !value.is_finite() {
            return Err(OutcomeDefect::NonFiniteWeight {
                candidate,
                component,
                value,
            });
        }
        if !(lower..=upper).contains(&value) {
            return Err(OutcomeDefect::WeightOutOfBounds {
                candidate,
                component,
                value,
                lower,
                upper,
            });
        }
    }
    Ok(())
}
