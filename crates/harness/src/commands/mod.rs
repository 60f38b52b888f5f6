//! What the `loft` subcommands do. The binary parses its arguments into
//! these option structs and prints what they return; every failure is a
//! [`crate::HarnessError`] whose message is one line naming the cause.

mod compare;
mod csv_tools;
mod experiments;
mod indicator_tools;
mod listing;

pub use crate::generic::benchmark_problem;
pub use compare::{compare, CompareOptions};
pub use csv_tools::{crowding, format_value, nondominated, parse_number_list, rank};
pub use experiments::{
    fly, load_scenario, paper, snapshot, FlyOptions, PaperOptions, SnapshotOptions,
};
pub use indicator_tools::{hv, igd, problem_names, DistanceIndicator, MonteCarlo};
pub use listing::list;
