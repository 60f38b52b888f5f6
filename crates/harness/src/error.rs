//! Typed errors of loft-harness. Every message is one line that names the
//! cause (file, row and column; option and value; algorithm and problem).
//! An error that wraps a lower one keeps it as its `source` and does not
//! repeat it in its own message: [`error_chain`] joins the chain into the one
//! line the command line prints.

use thiserror::Error;

/// A lower error of any kind, kept as a source.
pub type BoxedError = Box<dyn std::error::Error + Send + Sync + 'static>;

/// The error and its sources, joined by `": "`: the one line the command line
/// prints.
///
/// ```
/// use loft_harness::{error_chain, HarnessError};
/// let e = HarnessError::Read {
///     file: "p.csv".into(),
///     source: std::io::Error::new(std::io::ErrorKind::NotFound, "No such file"),
/// };
/// assert_eq!(error_chain(&e), "p.csv: cannot read: No such file");
/// ```
pub fn error_chain(error: &(dyn std::error::Error + 'static)) -> String {
    let mut line = error.to_string();
    let mut source = error.source();
    while let Some(e) = source {
        line.push_str(": ");
        line.push_str(&e.to_string());
        source = e.source();
    }
    line
}

/// Bad input to a statistics routine.
#[derive(Error, Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum StatsError {
    /// A sample (or the list of blocks) is empty.
    #[error("a sample must have at least one value")]
    EmptySample,
    /// A value is NaN.
    #[error("value {index} of the sample is NaN")]
    NaN {
        /// 0-based index of the value.
        index: usize,
    },
    /// Friedman's test needs two treatments or more.
    #[error("Friedman's test needs at least 2 treatments, got {treatments}")]
    TooFewTreatments {
        /// Treatments per block.
        treatments: usize,
    },
    /// The blocks of Friedman's test have different sizes.
    #[error("block {block} has {got} values but the first block has {expected}")]
    RaggedBlocks {
        /// 0-based block index.
        block: usize,
        /// Size of the first block.
        expected: usize,
        /// Size of this block.
        got: usize,
    },
}

/// Anything that stops an experiment, a report or a command.
#[derive(Error, Debug)]
#[non_exhaustive]
pub enum HarnessError {
    /// A file (or stdin) that cannot be read.
    #[error("{file}: cannot read")]
    Read {
        /// The file as given (`<stdin>` for stdin).
        file: String,
        /// The operating system's reason.
        #[source]
        source: std::io::Error,
    },
    /// A file whose bytes are not UTF-8.
    #[error("{file}: cannot read: line {line} is not valid UTF-8")]
    NotUtf8 {
        /// The file as given.
        file: String,
        /// 1-based line of the first invalid byte.
        line: usize,
    },
    /// A cell of a CSV file that is not a finite number.
    #[error("{file}: row {row}, column {column}: {message}")]
    Cell {
        /// The file as given.
        file: String,
        /// 1-based line number in the file.
        row: usize,
        /// 1-based column.
        column: usize,
        /// What is wrong with the cell.
        message: String,
    },
    /// A CSV row with a different number of columns than the first row.
    #[error("{file}: row {row} has {got} columns but row {first_row} has {expected}")]
    RaggedRow {
        /// The file as given.
        file: String,
        /// 1-based line number of the offending row.
        row: usize,
        /// Its number of columns.
        got: usize,
        /// 1-based line number of the first data row.
        first_row: usize,
        /// The first data row's number of columns.
        expected: usize,
    },
    /// A CSV file without data rows.
    #[error("{file}: no data rows")]
    EmptyFile {
        /// The file as given.
        file: String,
    },
    /// An algorithm name the harness does not know.
    #[error("unknown algorithm `{name}` (known: {known})")]
    UnknownAlgorithm {
        /// The name given.
        name: String,
        /// The known names, comma-separated.
        known: String,
    },
    /// A problem name the registry does not know (or a malformed one).
    #[error("{reason}")]
    UnknownProblem {
        /// The name given.
        name: String,
        /// The registry's reason (it lists the known names).
        reason: String,
    },
    /// An option value that is malformed or impossible.
    #[error("invalid {option} `{value}`: {reason}")]
    InvalidOption {
        /// The option (e.g. `--ref`).
        option: String,
        /// The value given.
        value: String,
        /// Why it is rejected.
        reason: String,
    },
    /// Two options that exclude each other.
    #[error("{first} and {second} cannot be given together: {reason}")]
    ConflictingOptions {
        /// One option.
        first: String,
        /// The other.
        second: String,
        /// What to give instead.
        reason: String,
    },
    /// A required option that was not given.
    #[error("missing {option}: {reason}")]
    MissingOption {
        /// The option (e.g. `--ref`).
        option: String,
        /// What to give.
        reason: String,
    },
    /// A scenario file that cannot be used.
    #[error("scenario {file}")]
    Scenario {
        /// The file as given.
        file: String,
        /// The scenario's error (names field and value; boxed, as above).
        #[source]
        source: Box<loft_flock::ScenarioError>,
    },
    /// A scenario whose optimizer preset the harness does not know.
    #[error("scenario {file}: optimizer.preset = \"{preset}\" is unknown (known: paper)")]
    UnknownPreset {
        /// The file as given.
        file: String,
        /// The preset named.
        preset: String,
    },
    /// An optimizer whose parameters are rejected.
    #[error("cannot build {algorithm}")]
    Configuration {
        /// The algorithm's name.
        algorithm: String,
        /// The parameter error.
        #[source]
        source: BoxedError,
    },
    /// An optimizer run that failed on a problem.
    #[error("{algorithm} on {problem}")]
    Optimizer {
        /// The algorithm's name.
        algorithm: String,
        /// The problem's name.
        problem: String,
        /// What went wrong (boxed: it is large, and errors travel by value).
        #[source]
        source: Box<loft_core::OptimizeError>,
    },
    /// An outcome from which Eq. 24 cannot choose (no first front).
    #[error("{algorithm} on {problem}: Eq. 24 cannot choose from an empty first front")]
    NoChoice {
        /// The algorithm's name.
        algorithm: String,
        /// The problem's name.
        problem: String,
    },
    /// A flight that failed.
    #[error("flight of {algorithm} (seed {seed})")]
    Flight {
        /// The algorithm's name.
        algorithm: String,
        /// The flight's seed.
        seed: u64,
        /// What went wrong (boxed, as above).
        #[source]
        source: Box<loft_flock::FlockError>,
    },
    /// An indicator that cannot be computed on the given sets.
    #[error("{indicator}")]
    Indicator {
        /// The indicator's name.
        indicator: String,
        /// What went wrong (an indicator or Pareto-tools error).
        #[source]
        source: BoxedError,
    },
    /// An exact hypervolume whose cost grows beyond the work limit.
    #[error(
        "hypervolume: the exact value of {points} points in {objectives} objectives is too costly \
         (its work grows exponentially with the objectives); give --monte-carlo SAMPLES for an \
         estimate with its standard error"
    )]
    HypervolumeTooCostly {
        /// Points that enter the computation.
        points: usize,
        /// Objectives.
        objectives: usize,
    },
    /// An output folder or file that cannot be written.
    #[error("cannot write {path}")]
    Output {
        /// The path.
        path: String,
        /// The reason (the operating system's, or a plotting or serialisation error).
        #[source]
        source: BoxedError,
    },
    /// An output folder that loft will not replace (a user's files, a file,
    /// a symbolic link).
    #[error("refusing to write {path}: {reason}")]
    OutputRefused {
        /// The output folder.
        path: String,
        /// Why, and what to do instead.
        reason: String,
    },
    /// An output folder that another process is writing now.
    #[error("{path} is being written by another loft process; wait for it to finish or choose another --out")]
    OutputBusy {
        /// The output folder.
        path: String,
    },
    /// A name from a file or a flag that cannot name an output folder.
    #[error("invalid {what} `{value}` as an output folder name: {reason}")]
    InvalidName {
        /// Where the name came from (e.g. `--name`).
        what: String,
        /// The name, with control characters escaped.
        value: String,
        /// The rule it breaks.
        reason: String,
    },
    /// A statistics routine that rejected its input.
    #[error(transparent)]
    Stats(#[from] StatsError),
}

/// `Result` with [`HarnessError`].
pub type Result<T, E = HarnessError> = std::result::Result<T, E>;
