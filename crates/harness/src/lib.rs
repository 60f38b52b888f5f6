//! # loft-harness
//!
//! Experiments under equal evaluation budgets, statistics, reports and plots: the paper's three-way comparison.
#![warn(missing_docs)]
#![forbid(unsafe_code)]

mod algorithms;
pub mod commands;
mod error;
pub mod flocking;
mod fronts;
pub mod generic;
mod limits;
mod output;
pub mod plots;
mod point_tools;
mod points_csv;
pub mod report;
mod runner;
pub mod snapshot;
pub mod stats;

pub use algorithms::{Algorithm, EqualBudget};
pub use error::{error_chain, BoxedError, HarnessError, Result, StatsError};
pub use fronts::feasible_front;
pub use limits::available_memory;
pub use output::{
    check_folder_name, default_folder, install_interrupt_cleanup, remove_active_staging,
    OutputFolder, Overwrite, Replaced, MANIFEST_FILE,
};
pub use point_tools::{crowding_per_point, first_front_rows, front_numbers};
pub use points_csv::{parse_point_bytes, parse_points, read_points, PointSet};
pub use runner::{resolve_threads, run_indexed, RunOptions, MAX_THREADS_PER_CORE};
