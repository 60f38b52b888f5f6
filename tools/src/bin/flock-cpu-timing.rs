//! CPU time (not wall time) of one decision-problem evaluation, read from
//! `/proc/thread-self/schedstat` (Linux): on a shared machine criterion's wall-clock
//! figures include the time other processes hold the core, this does not.
//!
//! `cargo run --release -p loft-tools --bin flock-cpu-timing`
use loft::core::{Budget, Evaluation, Problem};
use loft::flock::{fly, ConstantWeights, DecisionProblem, Integrator, Scenario};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let paper = Scenario::paper();
    // The swarm at t = 12 s: neighbours and two or three detected obstacles per UAV.
    let flight = fly(&paper, &ConstantWeights::new(), Budget::unlimited(), 0)?;
    let states = flight.states_at(24).ok_or("no step 24")?;
    for integrator in [Integrator::Rk4, Integrator::Euler] {
        let mut scenario = paper.clone();
        scenario.simulation.integrator = integrator;
        let problem = DecisionProblem::new(&scenario, &states, 0, 12.0)?;
        let mut out = Evaluation::for_problem(&problem);
        let n = 2_000_000u64;
        let mut w = [0.9, 0.3, 0.7, 0.5, 0.2];
        let mut checksum = 0.0;
        let (cpu0, wall0) = (loft_tools::thread_cpu_ns(), std::time::Instant::now());
        for i in 0..n {
            w[0] = (i % 100) as f64 / 100.0;
            problem.evaluate(&w, &mut out)?;
            checksum += out.objectives()[1];
        }
        let wall = wall0.elapsed().as_nanos() as f64 / n as f64;
        match (cpu0, loft_tools::thread_cpu_ns()) {
            (Some(a), Some(b)) => println!(
                "{integrator:?}, 10 sub-steps: {:.0} ns CPU, {wall:.0} ns wall per evaluation (checksum {checksum:.1})",
                (b - a) as f64 / n as f64
            ),
            _ => println!("{integrator:?}: {wall:.0} ns wall per evaluation (no schedstat)"),
        }
    }
    Ok(())
}
