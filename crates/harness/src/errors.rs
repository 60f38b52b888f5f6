//! Typed errors of loft-harness. Every message is one line that names the
//! cause (file, row and column; option and value; algorithm and problem), as
//! the command line prints it.

use thiserror::Error;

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
    #[error("{file}: cannot read: {message}")]
    Read {
        /// The file as given (`-` is stdin).
        file: String,
        /// The operating system's reason.
        message: String,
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
    #[error("scenario {file}: {message}")]
    Scenario {
        /// The file as given.
        file: String,
        /// The scenario's error (names field and value).
        message: String,
    },
    /// An optimizer that cannot be built or that failed on a problem.
    #[error("{algorithm} on {problem}: {message}")]
    Optimizer {
        /// The algorithm's name.
        algorithm: String,
        /// The problem's name.
        problem: String,
        /// What went wrong.
        message: String,
    },
    /// A flight that failed.
    #[error("flight of {algorithm} (seed {seed}): {message}")]
    Flight {
        /// The algorithm's name.
        algorithm: String,
        /// The flight's seed.
        seed: u64,
        /// What went wrong.
        message: String,
    },
    /// An indicator that cannot be computed on the given sets.
    #[error("{indicator}: {message}")]
    Indicator {
        /// The indicator's name.
        indicator: String,
        /// What went wrong.
        message: String,
    },
    /// An output folder or file that cannot be written.
    #[error("cannot write {path}: {message}")]
    Output {
        /// The path.
        path: String,
        /// The operating system's reason.
        message: String,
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
