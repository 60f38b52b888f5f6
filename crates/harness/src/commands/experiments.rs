//! `loft paper`, `loft fly`, `loft snapshot` (and `loft compare` in `compare.rs`).

use std::path::{Path, PathBuf};

use loft_flock::Scenario;

use crate::algorithms::Algorithm;
use crate::error::{HarnessError, Result};
use crate::flocking::{check_flocking, fly_once_into, FlockingConfig, FlockingResults};
use crate::output::{default_folder, replaced_note, OutputFolder, Overwrite};
use crate::report::{csv_number, statistic_value, CsvWriter};
use crate::report::{
    metric_label, write_flight_figures, write_flocking_report, write_snapshot_report,
};
use crate::runner::RunOptions;
use crate::snapshot::{check_snapshot, run_snapshot, SnapshotConfig};

/// Loads a scenario file, or the embedded paper scenario for `None`.
///
/// # Errors
/// [`HarnessError::Scenario`] naming the file, field and value.
pub fn load_scenario(path: Option<&Path>) -> Result<(Scenario, String)> {
    match path {
        None => Ok((
            Scenario::paper(),
            "embedded paper scenario (Tables 1–2, §6 of the paper)".into(),
        )),
        Some(p) => {
            let scenario = Scenario::from_path(p).map_err(|e| HarnessError::Scenario {
                file: p.display().to_string(),
                source: Box::new(e),
            })?;
            Ok((scenario, p.display().to_string()))
        }
    }
}

/// Options of `loft paper` (also `loft` with no arguments).
#[derive(Debug, Clone, PartialEq)]
pub struct PaperOptions {
    /// Replicates per controller (default 20).
    pub seeds: usize,
    /// Output folder (default `out/paper`, or `out/<scenario name>` for a scenario file).
    pub out: Option<PathBuf>,
    /// Scenario file (default: the embedded paper scenario).
    pub scenario: Option<PathBuf>,
    /// Initial-position jitter σ (m), default 0.
    pub jitter: f64,
    /// Controllers (default: hmpio, mpio, nsga2, constant).
    pub algorithms: Vec<Algorithm>,
    /// Experiment seed (default 2024).
    pub experiment_seed: u64,
    /// What may be replaced at the output folder (default: only loft's own output).
    pub overwrite: Overwrite,
    /// Threads and progress.
    pub run: RunOptions,
}

impl Default for PaperOptions {
    fn default() -> Self {
        let paper = FlockingConfig::paper();
        Self {
            seeds: paper.seeds,
            out: None,
            scenario: None,
            jitter: 0.0,
            algorithms: paper.algorithms,
            experiment_seed: paper.experiment_seed,
            overwrite: Overwrite::default(),
            run: RunOptions::default(),
        }
    }
}

/// `loft paper`: the comparison on a scenario; writes the output folder and
/// returns the summary tables to print.
///
/// # Errors
/// Scenario, option, flight and output errors (nothing is written on error).
pub fn paper(options: &PaperOptions) -> Result<String> {
    options.run.thread_count()?;
    let (scenario, source) = load_scenario(options.scenario.as_deref())?;
    let name = if options.scenario.is_some() {
        scenario.name.clone()
    } else {
        "paper".to_string()
    };
    let config = FlockingConfig {
        name: name.clone(),
        scenario,
        scenario_source: source,
        algorithms: options.algorithms.clone(),
        seeds: options.seeds,
        experiment_seed: options.experiment_seed,
        jitter: options.jitter,
    };
    check_flocking(&config)?;
    let target = match &options.out {
        Some(out) => out.clone(),
        None => default_folder("scenario field `name`", &name)?,
    };
    let folder = OutputFolder::begin(&target, options.overwrite)?;
    let results = crate::flocking::run_flocking(&config, options.run)?;
    let report_clock = std::time::Instant::now();
    let summary = write_flocking_report(&results, &folder)?;
    let (written, replaced) = folder.commit()?;
    Ok(format!(
        "{summary}\nWall time: flights {:.1} s, report {:.1} s.\nWrote {}/ (summary.md, runs.csv, figures, flight logs){}.\n",
        results.wall_seconds,
        report_clock.elapsed().as_secs_f64(),
        written.display(),
        replaced_note(replaced)
    ))
}

/// Options of `loft fly`.
#[derive(Debug, Clone, PartialEq)]
pub struct FlyOptions {
    /// Controller.
    pub algorithm: Algorithm,
    /// The flight's seed (used as is: `loft paper`'s `runs.csv` lists the
    /// seeds of its flights, so any of them can be replayed).
    pub seed: u64,
    /// Scenario file (default: the embedded paper scenario).
    pub scenario: Option<PathBuf>,
    /// Output folder (default `out/fly-<algorithm>-<seed>`).
    pub out: Option<PathBuf>,
    /// Initial-position jitter σ (m), drawn from the flight's seed.
    pub jitter: f64,
    /// What may be replaced at the output folder.
    pub overwrite: Overwrite,
}

/// `loft fly`: one flight; writes `flight.csv` (the step log), `metrics.csv`,
/// `metrics.json` and the figures, and returns the metrics table.
///
/// # Errors
/// Scenario, flight and output errors.
pub fn fly(options: &FlyOptions) -> Result<String> {
    let (scenario, source) = load_scenario(options.scenario.as_deref())?;
    let config = FlockingConfig {
        name: format!("fly-{}-{}", options.algorithm, options.seed),
        scenario,
        scenario_source: source,
        algorithms: vec![options.algorithm],
        seeds: 1,
        experiment_seed: options.seed,
        jitter: options.jitter,
    };
    let budget = check_flocking(&config)?;
    let target = match &options.out {
        Some(out) => out.clone(),
        None => default_folder("fly folder name", &config.name)?,
    };
    let folder = OutputFolder::begin(&target, options.overwrite)?;
    let started = std::time::Instant::now();
    // The step log streams to disk: a large swarm's flight never has to
    // fit in memory (the figures are drawn only for flights small enough).
    let logged = fly_once_into(
        &folder,
        "flight.csv",
        &config.scenario,
        options.algorithm,
        &budget,
        0,
        options.seed,
        options.jitter,
    )?;
    let mut table = CsvWriter::with_header(&["metric", "value"]);
    let mut printed = format!(
        "{} on {} (seed {}), {}\n\n| metric | value |\n|---|---|\n",
        options.algorithm,
        config.scenario.name,
        options.seed,
        budget.rule()
    );
    for (name, value) in logged.metrics().fields() {
        let v = statistic_value(name, value);
        table.row([name.to_string(), csv_number(v)]);
        printed.push_str(&format!(
            "| {} | {} |\n",
            metric_label(name),
            crate::report::format_number(v)
        ));
    }
    folder.write("metrics.csv", table.finish())?;
    let json =
        serde_json::to_string_pretty(logged.metrics()).map_err(|e| HarnessError::Output {
            path: target.join("metrics.json").display().to_string(),
            source: e.into(),
        })?;
    folder.write("metrics.json", json)?;
    let figures = match logged.run {
        Some(run) => {
            let results = FlockingResults {
                config: config.clone(),
                budget,
                runs: vec![run],
                wall_seconds: started.elapsed().as_secs_f64(),
            };
            write_flight_figures(&results, &folder)?;
            "figures"
        }
        None => "no figures: the flight is too large to draw",
    };
    let (written, replaced) = folder.commit()?;
    printed.push_str(&format!(
        "\nWrote {}/ (flight.csv, metrics.csv, metrics.json, {figures}){}.\n",
        written.display(),
        replaced_note(replaced)
    ));
    Ok(printed)
}

/// Options of `loft snapshot`.
#[derive(Debug, Clone, PartialEq)]
pub struct SnapshotOptions {
    /// The experiment (times, repeats, algorithms, reference flight ...).
    pub config: SnapshotConfig,
    /// Scenario file (default: the embedded paper scenario).
    pub scenario: Option<PathBuf>,
    /// Output folder (default `out/snapshot`).
    pub out: Option<PathBuf>,
    /// What may be replaced at the output folder.
    pub overwrite: Overwrite,
    /// Threads and progress.
    pub run: RunOptions,
}

/// `loft snapshot`: the decision-snapshot experiment.
///
/// # Errors
/// Scenario, option, optimizer and output errors.
pub fn snapshot(options: &SnapshotOptions) -> Result<String> {
    options.run.thread_count()?;
    let (scenario, source) = load_scenario(options.scenario.as_deref())?;
    let config = SnapshotConfig {
        scenario,
        scenario_source: source,
        ..options.config.clone()
    };
    check_snapshot(&config)?;
    let target = match &options.out {
        Some(out) => out.clone(),
        None => default_folder("snapshot name", &config.name)?,
    };
    let folder = OutputFolder::begin(&target, options.overwrite)?;
    let results = run_snapshot(&config, options.run)?;
    let summary = write_snapshot_report(&results, &folder)?;
    let (written, replaced) = folder.commit()?;
    Ok(format!(
        "{summary}\nWrote {}/ (summary.md, runs.csv, fronts, figures){}.\n",
        written.display(),
        replaced_note(replaced)
    ))
}
