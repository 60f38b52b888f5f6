//! The flocking experiment (the paper's comparison): controllers × seeds on
//! a scenario, every flight logged and measured (flocking.md §6).
//!
//! Replicate `s` flies with seed `derive_seed(experiment_seed, &[s])` for
//! every controller, and with `--jitter SIGMA` its initial positions are
//! perturbed by N(0, SIGMA²) per coordinate (x, y, h), drawn from the
//! stream `(run seed, JITTER_STREAM)`: the same start for every controller
//! of that replicate, so their differences are not differences of start.

use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::time::Instant;

use loft_core::{derive_seed, stream, Budget, Optimizer};
use loft_flock::{
    fly, fly_with_sink, ConstantWeights, CsvStepLog, Flight, FlightMetrics, FlightSummary,
    Scenario, StepRecord, StepSink, StreamError, UavState,
};
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};

use crate::algorithms::{Algorithm, EqualBudget};
use crate::error::{HarnessError, Result};
use crate::limits::check_memory;
use crate::output::OutputFolder;
use crate::runner::{run_indexed, RunOptions};

/// Stream index of the initial-position jitter.
pub const JITTER_STREAM: u64 = 0x6A69_7474_6572; // "jitter"

/// Configuration of a flocking experiment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FlockingConfig {
    /// Experiment name (the output folder's name).
    pub name: String,
    /// The scenario.
    pub scenario: Scenario,
    /// Where the scenario came from (for the report).
    pub scenario_source: String,
    /// Controllers to fly.
    pub algorithms: Vec<Algorithm>,
    /// Replicates per controller.
    pub seeds: usize,
    /// The experiment seed.
    pub experiment_seed: u64,
    /// Standard deviation (m) of the initial-position jitter (0 = the scenario's exact start).
    pub jitter: f64,
}

impl FlockingConfig {
    /// The paper comparison: the embedded paper scenario, the four
    /// controllers (hmpio, mpio, nsga2, constant), 20 seeds, seed 2024, no jitter.
    pub fn paper() -> Self {
        Self {
            name: "paper".into(),
            scenario: Scenario::paper(),
            scenario_source: "embedded paper scenario (Tables 1–2, §6 of the paper)".into(),
            algorithms: Algorithm::ALL.to_vec(),
            seeds: 20,
            experiment_seed: 2024,
            jitter: 0.0,
        }
    }
}

/// The controller of `algorithm` for flights under the equal budget, and
/// the per-decision budget to fly it with.
///
/// # Errors
/// As [`EqualBudget::optimizer`].
pub fn flight_controller(
    algorithm: Algorithm,
    budget: &EqualBudget,
) -> Result<(Box<dyn Optimizer>, Budget)> {
    match algorithm {
        Algorithm::Constant => Ok((Box::new(ConstantWeights::new()), Budget::unlimited())),
        other => budget.optimizer(other),
    }
}

/// The equal budget a scenario asks for (its `optimizer.preset`).
///
/// # Errors
/// [`HarnessError::Scenario`] for an unknown preset.
pub fn scenario_budget(scenario: &Scenario, source: &str) -> Result<EqualBudget> {
    match scenario.optimizer.preset.as_str() {
        "paper" => Ok(EqualBudget::paper()),
        other => Err(HarnessError::UnknownPreset {
            file: source.into(),
            preset: other.into(),
        }),
    }
}

/// The scenario of replicate `seed` with its initial positions jittered.
///
/// # Errors
/// [`HarnessError::InvalidOption`] for a negative or non-finite sigma;
/// [`HarnessError::Scenario`] if the jittered start is invalid (e.g. a UAV
/// inside an obstacle envelope).
pub fn jittered_scenario(scenario: &Scenario, sigma: f64, seed: u64) -> Result<Scenario> {
    if !(sigma.is_finite() && sigma >= 0.0) {
        return Err(HarnessError::InvalidOption {
            option: "--jitter".into(),
            value: sigma.to_string(),
            reason: "must be a finite standard deviation >= 0 (m)".into(),
        });
    }
    if sigma == 0.0 {
        return Ok(scenario.clone());
    }
    let mut rng = stream(seed, &[JITTER_STREAM]);
    let mut jittered = scenario.clone();
    for uav in &mut jittered.uavs {
        let mut draw = || -> f64 {
            sigma * <StandardNormal as Distribution<f64>>::sample(&StandardNormal, &mut rng)
        };
        uav.x += draw();
        uav.y += draw();
        uav.h += draw();
    }
    validate_scenario(&jittered, &format!("jitter {sigma} m, seed {seed}"))?;
    Ok(jittered)
}

/// One flight of the experiment.
#[derive(Debug, Clone)]
pub struct FlightRun {
    /// Controller.
    pub algorithm: Algorithm,
    /// Replicate index.
    pub seed_index: usize,
    /// The flight's seed.
    pub seed: u64,
    /// Flight metrics (flocking.md §6).
    pub metrics: FlightMetrics,
    /// The full log.
    pub flight: Flight,
    /// The scenario flown (jittered start).
    pub scenario: Scenario,
    /// Wall time (s), never part of a deterministic result.
    pub wall_seconds: f64,
}

/// The results of a flocking experiment.
pub struct FlockingResults {
    /// The configuration.
    pub config: FlockingConfig,
    /// The equal budget.
    pub budget: EqualBudget,
    /// Every flight, ordered by controller then replicate.
    pub runs: Vec<FlightRun>,
    /// Wall time of the whole experiment (s).
    pub wall_seconds: f64,
}

/// Checks a configuration before anything is flown.
///
/// # Errors
/// [`HarnessError::InvalidOption`], [`HarnessError::Scenario`].
pub fn check_flocking(config: &FlockingConfig) -> Result<EqualBudget> {
    if config.seeds == 0 {
        return Err(HarnessError::InvalidOption {
            option: "--seeds".into(),
            value: "0".into(),
            reason: "at least one seed is needed".into(),
        });
    }
    if config.algorithms.is_empty() {
        return Err(HarnessError::InvalidOption {
            option: "--algorithms".into(),
            value: String::new(),
            reason: "name at least one algorithm".into(),
        });
    }
    validate_scenario(&config.scenario, &config.scenario_source)?;
    let flights = config.algorithms.len() as u128 * config.seeds as u128;
    check_memory(
        "--seeds",
        &config.seeds.to_string(),
        &format!("{flights} flights of {}", config.scenario.name),
        flights.saturating_mul(flight_bytes(&config.scenario)),
    )?;
    jittered_scenario(&config.scenario, config.jitter, 0)?;
    checked_budget(
        &config.scenario,
        &config.scenario_source,
        &config.algorithms,
    )
}

/// Rough bytes of one flight's results as an experiment keeps them: a step
/// record per UAV and control step with its weights and detected obstacles.
pub(crate) fn flight_bytes(scenario: &Scenario) -> u128 {
    let uavs = scenario.uavs.len() as u128;
    let records = (scenario.steps() as u128 + 1) * uavs;
    let per_record = std::mem::size_of::<loft_flock::StepRecord>() as u128
        + 8 * uavs
        + 8 * scenario.obstacles.len() as u128;
    records.saturating_mul(per_record)
}

/// [`Scenario::validate`] with the error naming where the scenario came from.
pub(crate) fn validate_scenario(scenario: &Scenario, source: &str) -> Result<()> {
    scenario.validate().map_err(|e| HarnessError::Scenario {
        file: source.into(),
        source: Box::new(e),
    })
}

/// The scenario's equal budget, checked to build the controller of every
/// one of `algorithms` (shared by the flocking and snapshot checks).
pub(crate) fn checked_budget(
    scenario: &Scenario,
    source: &str,
    algorithms: &[Algorithm],
) -> Result<EqualBudget> {
    let budget = scenario_budget(scenario, source)?;
    for &a in algorithms {
        flight_controller(a, &budget)?;
    }
    Ok(budget)
}

/// Flies one controller once.
///
/// # Errors
/// [`HarnessError::Flight`], [`HarnessError::Scenario`].
pub fn fly_once(
    scenario: &Scenario,
    algorithm: Algorithm,
    budget: &EqualBudget,
    seed_index: usize,
    seed: u64,
    jitter: f64,
) -> Result<FlightRun> {
    let scenario = jittered_scenario(scenario, jitter, seed)?;
    let (controller, decision_budget) = flight_controller(algorithm, budget)?;
    let clock = Instant::now();
    let flight = fly(&scenario, controller.as_ref(), decision_budget, seed).map_err(|source| {
        HarnessError::Flight {
            algorithm: algorithm.name().into(),
            seed,
            source: Box::new(source),
        }
    })?;
    let wall_seconds = clock.elapsed().as_secs_f64();
    let metrics = flight.metrics(&scenario);
    Ok(FlightRun {
        algorithm,
        seed_index,
        seed,
        metrics,
        flight,
        scenario,
        wall_seconds,
    })
}

/// A flight kept in memory by [`fly_once_logged`] (for the figures) has at most this
/// many UAVs ...
pub const KEPT_FLIGHT_MAX_UAVS: usize = 100;
/// ... and at most this many records (UAVs × steps); a larger flight's records only go
/// to its step log.
pub const KEPT_FLIGHT_MAX_RECORDS: usize = 100_000;

/// Whether [`fly_once_logged`] keeps the flight of `scenario` in memory.
pub fn keeps_flight(scenario: &Scenario) -> bool {
    let uavs = scenario.uavs.len();
    uavs <= KEPT_FLIGHT_MAX_UAVS && uavs.saturating_mul(scenario.steps()) <= KEPT_FLIGHT_MAX_RECORDS
}

/// A flight flown by [`fly_once_logged`]: its step log went to the writer.
#[derive(Debug, Clone)]
pub struct LoggedFlight {
    /// Everything of the flight but its records, with its metrics.
    pub summary: FlightSummary,
    /// The scenario flown (jittered start).
    pub scenario: Scenario,
    /// The whole flight, when it is small enough to keep ([`keeps_flight`]): what
    /// the figures are drawn from.
    pub run: Option<FlightRun>,
    /// Wall time of the flight and its log (s), never part of a deterministic result.
    pub wall_seconds: f64,
}

impl LoggedFlight {
    /// The flight metrics (flocking.md §6).
    pub fn metrics(&self) -> &FlightMetrics {
        &self.summary.metrics
    }
}

/// The CSV step log, and a copy of the records when the flight is kept.
struct LogAndKeep<W: Write> {
    log: CsvStepLog<W>,
    kept: Option<Vec<StepRecord>>,
}

impl<W: Write> StepSink for LogAndKeep<W> {
    fn step(&mut self, records: &[StepRecord]) -> io::Result<()> {
        self.log.step(records)?;
        if let Some(kept) = &mut self.kept {
            kept.extend_from_slice(records);
        }
        Ok(())
    }

    fn finish(&mut self, steps: usize, t: f64, final_states: &[UavState]) -> io::Result<()> {
        self.log.finish(steps, t, final_states)
    }
}

/// Flies one controller once like [`fly_once`], streaming the step log to `log` as
/// it flies (`Flight::write_csv`'s format, byte for byte) instead of keeping it: the
/// memory of a large flight does not grow with its steps. The metrics are the same
/// as [`fly_once`]'s, bit for bit; the whole flight is kept as well only when it is
/// small ([`keeps_flight`]). `log_name` names the log in errors.
///
/// # Errors
/// [`HarnessError::Flight`], [`HarnessError::Scenario`], [`HarnessError::Output`]
/// when the log cannot be written (the flight stops there).
#[allow(clippy::too_many_arguments)]
pub fn fly_once_logged(
    scenario: &Scenario,
    algorithm: Algorithm,
    budget: &EqualBudget,
    seed_index: usize,
    seed: u64,
    jitter: f64,
    log: &mut dyn Write,
    log_name: &str,
) -> Result<LoggedFlight> {
    let scenario = jittered_scenario(scenario, jitter, seed)?;
    let (controller, decision_budget) = flight_controller(algorithm, budget)?;
    let output = |e: io::Error| HarnessError::Output {
        path: log_name.into(),
        source: e.into(),
    };
    let clock = Instant::now();
    let mut sink = LogAndKeep {
        log: CsvStepLog::for_scenario(log, &scenario).map_err(output)?,
        kept: keeps_flight(&scenario).then(Vec::new),
    };
    let summary = fly_with_sink(
        &scenario,
        controller.as_ref(),
        decision_budget,
        seed,
        &mut sink,
        &mut |_| {},
    )
    .map_err(|e| match e {
        StreamError::Sink { source, .. } => output(source),
        StreamError::Flight(source) => HarnessError::Flight {
            algorithm: algorithm.name().into(),
            seed,
            source: Box::new(source),
        },
        other => HarnessError::Output {
            path: log_name.into(),
            source: other.into(),
        },
    })?;
    let wall_seconds = clock.elapsed().as_secs_f64();
    let run = sink.kept.map(|records| FlightRun {
        algorithm,
        seed_index,
        seed,
        metrics: summary.metrics.clone(),
        flight: summary.clone().into_flight(records),
        scenario: scenario.clone(),
        wall_seconds,
    });
    Ok(LoggedFlight {
        summary,
        scenario,
        run,
        wall_seconds,
    })
}

/// [`fly_once_logged`] with the step log streamed to the file `relative` of `folder`
/// (buffered, flushed at the end): what `loft fly` writes as `flight.csv`.
///
/// # Errors
/// As [`fly_once_logged`]; [`HarnessError::Output`] naming the final path when the
/// file cannot be created or written.
#[allow(clippy::too_many_arguments)]
pub fn fly_once_into(
    folder: &OutputFolder,
    relative: &str,
    scenario: &Scenario,
    algorithm: Algorithm,
    budget: &EqualBudget,
    seed_index: usize,
    seed: u64,
    jitter: f64,
) -> Result<LoggedFlight> {
    let shown = folder.target().join(relative).display().to_string();
    let output = |e: io::Error| HarnessError::Output {
        path: shown.clone(),
        source: e.into(),
    };
    let file = File::create(folder.file(relative)?).map_err(output)?;
    let mut log = BufWriter::new(file);
    let logged = fly_once_logged(
        scenario, algorithm, budget, seed_index, seed, jitter, &mut log, &shown,
    )?;
    log.into_inner().map_err(|e| output(e.into_error()))?;
    Ok(logged)
}

/// Runs a flocking experiment.
///
/// # Errors
/// As [`check_flocking`] and [`fly_once`].
pub fn run_flocking(config: &FlockingConfig, options: RunOptions) -> Result<FlockingResults> {
    let started = Instant::now();
    let budget = check_flocking(config)?;
    let jobs: Vec<(Algorithm, usize)> = config
        .algorithms
        .iter()
        .flat_map(|&a| (0..config.seeds).map(move |s| (a, s)))
        .collect();
    let runs = run_indexed(&config.name, jobs.len(), options, |i| {
        let (algorithm, seed_index) = jobs[i];
        let seed = derive_seed(config.experiment_seed, &[seed_index as u64]);
        fly_once(
            &config.scenario,
            algorithm,
            &budget,
            seed_index,
            seed,
            config.jitter,
        )
    })?;
    Ok(FlockingResults {
        config: config.clone(),
        budget,
        runs,
        wall_seconds: started.elapsed().as_secs_f64(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn short(t_max: f64) -> Scenario {
        let mut scenario = Scenario::paper();
        scenario.simulation.t_max = t_max;
        scenario
    }

    #[test]
    fn a_logged_flight_is_the_stored_flight() {
        let scenario = short(5.0);
        let budget = EqualBudget::paper();
        for algorithm in [Algorithm::Constant, Algorithm::Nsga2] {
            let stored = fly_once(&scenario, algorithm, &budget, 0, 7, 0.0).unwrap();
            let mut log = Vec::new();
            let logged = fly_once_logged(
                &scenario,
                algorithm,
                &budget,
                0,
                7,
                0.0,
                &mut log,
                "flight.csv",
            )
            .unwrap();
            let mut csv = Vec::new();
            stored.flight.write_csv(&mut csv).unwrap();
            assert_eq!(log, csv);
            assert_eq!(logged.metrics(), &stored.metrics);
            let run = logged.run.expect("a small flight is kept");
            assert_eq!(run.flight, stored.flight);
            assert_eq!(run.metrics, stored.metrics);
        }
    }

    #[test]
    fn a_large_flight_is_only_logged() {
        let mut scenario = short(0.5);
        scenario.obstacles.clear();
        scenario.uavs = (0..KEPT_FLIGHT_MAX_UAVS + 1)
            .map(|k| UavState::new(30.0 * k as f64, 0.0, 50.0, 10.0, 0.0, 0.0))
            .collect();
        assert!(!keeps_flight(&scenario));
        assert!(keeps_flight(&short(49.5)));
        let mut log = Vec::new();
        let logged = fly_once_logged(
            &scenario,
            Algorithm::Constant,
            &EqualBudget::paper(),
            0,
            1,
            0.0,
            &mut log,
            "flight.csv",
        )
        .unwrap();
        assert!(logged.run.is_none());
        let text = String::from_utf8(log).unwrap();
        assert_eq!(text.lines().count(), 1 + 101 * 3);
        assert_eq!(logged.metrics().decisions, 101 * 2);
    }

    #[test]
    fn a_flight_streams_into_its_output_folder() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("f");
        let folder = OutputFolder::begin(&target, crate::output::Overwrite::LoftOnly).unwrap();
        let scenario = short(5.0);
        let budget = EqualBudget::paper();
        let logged = fly_once_into(
            &folder,
            "flight.csv",
            &scenario,
            Algorithm::Constant,
            &budget,
            0,
            3,
            0.0,
        )
        .unwrap();
        folder.commit().unwrap();
        let stored = fly_once(&scenario, Algorithm::Constant, &budget, 0, 3, 0.0).unwrap();
        let mut csv = Vec::new();
        stored.flight.write_csv(&mut csv).unwrap();
        assert_eq!(std::fs::read(target.join("flight.csv")).unwrap(), csv);
        assert_eq!(logged.metrics(), &stored.metrics);
    }

    /// A writer that refuses everything after `budget` bytes.
    struct Full {
        budget: usize,
    }

    impl Write for Full {
        fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
            if buf.len() > self.budget {
                return Err(io::Error::new(io::ErrorKind::StorageFull, "no space left"));
            }
            self.budget -= buf.len();
            Ok(buf.len())
        }
        fn flush(&mut self) -> io::Result<()> {
            Ok(())
        }
    }

    #[test]
    fn a_log_that_cannot_be_written_is_an_output_error() {
        for budget in [0, 5_000] {
            let e = fly_once_logged(
                &short(5.0),
                Algorithm::Constant,
                &EqualBudget::paper(),
                0,
                1,
                0.0,
                &mut Full { budget },
                "out/f/flight.csv",
            )
            .unwrap_err();
            assert!(
                matches!(e, HarnessError::Output { ref path, ref source }
                    if path == "out/f/flight.csv" && source.to_string() == "no space left"),
                "{e:?}"
            );
        }
    }
}
