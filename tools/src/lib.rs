//! # loft-tools
//!
//! The developers' measurement and report programs, one binary each (`cargo
//! run --release -p loft-tools --bin NAME`): instruction counts and CPU time
//! of optimizer calls, flights and hypervolumes, the memory of streamed step
//! logs, side-by-side tables. They print figures for `docs/performance.md`
//! and `docs/dev/`; they are not part of the library and check nothing (the
//! tests do). What they share lives here.
#![warn(missing_docs)]
#![forbid(unsafe_code)]

use loft::core::{Budget, Optimizer};
use loft::flock::ConstantWeights;
use loft::hmpio::{ModifiedMpio, ModifiedMpioParams};
use loft::mpio::{BasicMpio, MpioParams};
use loft::nsga2::{Nsga2, Nsga2Params};

/// The paper's four controllers with the equal budget of Table 2, as
/// `loft paper` flies them.
///
/// # Panics
/// Never: the presets are valid.
pub fn paper_controllers() -> Vec<(Box<dyn Optimizer>, Budget)> {
    vec![
        (
            Box::new(ModifiedMpio::new(ModifiedMpioParams::paper()).expect("Table 2")),
            Budget::unlimited(),
        ),
        (
            Box::new(BasicMpio::new(MpioParams::paper()).expect("Table 2")),
            Budget::unlimited(),
        ),
        (
            Box::new(Nsga2::new(Nsga2Params::paper_equal_budget()).expect("preset")),
            Budget::evaluations(780),
        ),
        (Box::new(ConstantWeights::new()), Budget::unlimited()),
    ]
}

/// CPU time of the calling thread in nanoseconds (`/proc/thread-self/schedstat`,
/// Linux), or `None` where it cannot be read.
pub fn thread_cpu_ns() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse().ok()
}

/// CPU time (user + system, all threads) of this process in seconds
/// (`/proc/self/stat`, Linux), or `None` where it cannot be read.
pub fn process_cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the parenthesised command name; utime and stime are fields 14 and 15.
    let rest = stat.rsplit_once(')')?.1;
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = fields.get(11)?.parse::<f64>().ok()? + fields.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0) // USER_HZ = 100 on Linux
}
