//! `loft compare`: the generic experiment.

use std::path::PathBuf;

use crate::error::Result;
use crate::generic::{prepare_generic, run_generic, GenericConfig};
use crate::output::{default_folder, replaced_note, OutputFolder, Overwrite};
use crate::report::write_generic_report;
use crate::runner::RunOptions;

/// Options of `loft compare` (defaults: [`GenericConfig::new`], `out/<name>`,
/// [`RunOptions::default`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CompareOptions {
    /// The experiment (its name also names the default output folder).
    pub config: GenericConfig,
    /// Output folder (default `out/<name>`).
    pub out: Option<PathBuf>,
    /// What may be replaced at the output folder.
    pub overwrite: Overwrite,
    /// Threads and progress.
    pub run: RunOptions,
}

/// `loft compare`: runs the experiment, writes its folder, returns the tables.
///
/// # Errors
/// Option, problem, optimizer and output errors (nothing written on error).
pub fn compare(options: &CompareOptions) -> Result<String> {
    options.run.thread_count()?;
    let config = &options.config;
    prepare_generic(config)?;
    let target = match &options.out {
        Some(out) => out.clone(),
        None => default_folder("--name", &config.name)?,
    };
    let folder = OutputFolder::begin(&target, options.overwrite)?;
    let results = run_generic(config, options.run)?;
    let summary = write_generic_report(&results, &folder)?;
    let (written, replaced) = folder.commit()?;
    Ok(format!(
        "{summary}\nWrote {}/ (summary.md, runs.csv, curves.csv, fronts, figures){}.\n",
        written.display(),
        replaced_note(replaced)
    ))
}
