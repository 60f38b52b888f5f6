//! The paper-size optimizer call in a loop, for instruction counts
//! (`valgrind --tool=callgrind`), heap-allocation counts (`valgrind
//! --tool=memcheck`: difference of the "total heap usage" of 1 and 2 calls)
//! and CPU time (of the calling thread, from `/proc/thread-self/schedstat`,
//! Linux only). The criterion benches `benches/optimizers.rs` and
//! `benches/nsga2.rs` are the reference wall-clock measurements; this is their
//! load-independent companion. Prints a checksum of every outcome (the bit
//! patterns of the final populations) so that two builds can be checked to
//! give identical results.
//!
//! `cargo run --release -p loft-tools --bin paper-call -- <hmpio|mpio|nsga2> [calls]`
//!
//! The problem is ZDT1 with 5 variables as a closure, as in the benches;
//! hmpio and mpio run Table 2 (`paper`, 780 base evaluations), NSGA-II
//! `paper_equal_budget` stopped at 780 evaluations; call `i` uses seed `i`.

use loft::core::{Bounds, Budget, FnProblem, NoopObserver, Optimizer, Outcome, Problem};
use loft::hmpio::{ModifiedMpio, ModifiedMpioParams};
use loft::mpio::{BasicMpio, MpioParams};
use loft::nsga2::{Nsga2, Nsga2Params};

/// ZDT1 with `n` variables (as in the benches).
fn zdt1(n: usize) -> impl Problem {
    FnProblem::new("zdt1", Bounds::unit(n).expect("n >= 1"), 2, move |x, f| {
        let g = 1.0 + 9.0 * x[1..].iter().sum::<f64>() / (n - 1) as f64;
        f[0] = x[0];
        f[1] = g * (1.0 - (x[0] / g).sqrt());
    })
    .expect("two objectives")
}

/// FNV-1a over the bit patterns of an outcome.
fn checksum(hash: &mut u64, outcome: &Outcome) {
    let p = &outcome.population;
    let words = p
        .decision_matrix()
        .iter()
        .chain(p.objective_matrix())
        .chain(p.violations())
        .map(|v| v.to_bits())
        .chain(outcome.first_front.iter().map(|&i| i as u64))
        .chain([
            outcome.evaluations.base,
            outcome.evaluations.recreations,
            outcome.iterations,
        ]);
    for w in words {
        *hash = (*hash ^ w).wrapping_mul(0x100_0000_01b3);
    }
}

fn main() {
    let mut args = std::env::args().skip(1);
    let which = args.next().unwrap_or_else(|| "hmpio".into());
    let calls: u64 = args.next().map_or(1000, |s| s.parse().expect("a count"));
    let (optimizer, budget): (Box<dyn Optimizer>, Budget) = match which.as_str() {
        "hmpio" => (
            Box::new(ModifiedMpio::new(ModifiedMpioParams::paper()).expect("Table 2")),
            Budget::unlimited(),
        ),
        "mpio" => (
            Box::new(BasicMpio::new(MpioParams::paper()).expect("Table 2")),
            Budget::unlimited(),
        ),
        "nsga2" => (
            Box::new(Nsga2::new(Nsga2Params::paper_equal_budget()).expect("preset")),
            Budget::evaluations(780),
        ),
        other => panic!("unknown optimizer {other}: hmpio, mpio or nsga2"),
    };
    let problem = zdt1(5);
    let mut hash = 0xcbf2_9ce4_8422_2325u64;
    let start = loft_tools::thread_cpu_ns();
    for seed in 0..calls {
        let outcome = optimizer
            .run(&problem, budget, seed, &mut NoopObserver)
            .expect("the run succeeds");
        checksum(&mut hash, &outcome);
    }
    let per_call = match (start, loft_tools::thread_cpu_ns()) {
        (Some(a), Some(b)) => format!("{:.1} µs CPU per call", (b - a) as f64 / calls as f64 / 1e3),
        _ => "CPU time unavailable".into(),
    };
    println!("{which}: {calls} calls, {per_call}, checksum {hash:016x}");
}
