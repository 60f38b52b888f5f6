//! Test problems shared by the integration tests (observers: loft-core's
//! `RecordingObserver`).
#![allow(dead_code)]

use std::sync::Mutex;

use loft_core::{
    Bounds, Evaluation, EvaluationError, FnProblem, FnProblemWithConstraints, Population, Problem,
};
use loft_pareto::{pareto_order, ObjectiveMatrix};

/// ZDT1 with `n` variables (Pareto set: x_2.. = 0; front f2 = 1 - sqrt(f1)).
pub fn zdt1(n: usize) -> impl Problem {
    FnProblem::new("zdt1", Bounds::unit(n).unwrap(), 2, move |x, f| {
        let g = 1.0 + 9.0 * x[1..].iter().sum::<f64>() / (n - 1) as f64;
        f[0] = x[0];
        f[1] = g * (1.0 - (x[0] / g).sqrt());
    })
    .unwrap()
}

/// Binh and Korn's constrained problem (BNH).
pub fn bnh() -> impl Problem {
    FnProblemWithConstraints::new(
        "bnh",
        Bounds::new(vec![0.0, 0.0], vec![5.0, 3.0]).unwrap(),
        2,
        2,
        |x, f, g| {
            f[0] = 4.0 * x[0] * x[0] + 4.0 * x[1] * x[1];
            f[1] = (x[0] - 5.0).powi(2) + (x[1] - 5.0).powi(2);
            g[0] = (x[0] - 5.0).powi(2) + x[1] * x[1] - 25.0;
            g[1] = 7.7 - (x[0] - 8.0).powi(2) - (x[1] + 3.0).powi(2);
        },
    )
    .unwrap()
}

/// Two objectives on [0,1]^2, feasible only where x0 >= threshold.
pub fn half_feasible(threshold: f64) -> impl Problem {
    FnProblemWithConstraints::new("half", Bounds::unit(2).unwrap(), 2, 1, move |x, f, g| {
        f[0] = x[0];
        f[1] = 1.0 - x[0] + x[1];
        g[0] = threshold - x[0];
    })
    .unwrap()
}

/// A problem that logs the violation of every evaluation, in order.
pub struct Logged<P> {
    pub inner: P,
    pub violations: Mutex<Vec<f64>>,
}

impl<P: Problem> Logged<P> {
    pub fn new(inner: P) -> Self {
        Self {
            inner,
            violations: Mutex::new(Vec::new()),
        }
    }
}

impl<P: Problem> Problem for Logged<P> {
    fn name(&self) -> &str {
        self.inner.name()
    }
    fn dimension(&self) -> usize {
        self.inner.dimension()
    }
    fn objective_count(&self) -> usize {
        self.inner.objective_count()
    }
    fn bounds(&self) -> &Bounds {
        self.inner.bounds()
    }
    fn constraint_count(&self) -> usize {
        self.inner.constraint_count()
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) -> Result<(), EvaluationError> {
        self.inner.evaluate(x, out)?;
        self.violations.lock().unwrap().push(out.violation());
        Ok(())
    }
}

/// Parses a log of violations as the engine's evaluation order implies:
/// `initial` base evaluations, then per pigeon one base evaluation followed by
/// re-creations while the last violation is positive, at most `limit`.
/// Returns (base, recreations).
pub fn parse_evaluation_log(log: &[f64], initial: usize, limit: usize) -> (u64, u64) {
    let mut base = initial as u64;
    let mut recreations = 0u64;
    let mut i = initial;
    while i < log.len() {
        base += 1;
        let mut cv = log[i];
        i += 1;
        let mut made = 0;
        while cv > 0.0 && made < limit && i < log.len() {
            cv = log[i];
            i += 1;
            made += 1;
            recreations += 1;
        }
    }
    (base, recreations)
}

/// For consecutive views, the index in the previous view of each pigeon of
/// the next one: the survivors (ranks <= n - N_d on the previous view's
/// Pareto sorting scheme) in index order.
pub fn survivors(previous: &Population, reduction: usize, constrained: bool) -> Vec<usize> {
    let order = pareto_order(
        ObjectiveMatrix::new(previous.objective_matrix(), previous.objective_count()).unwrap(),
        constrained.then_some(previous.violations()),
    )
    .unwrap();
    let n = previous.len();
    (0..n).filter(|&i| order.rank[i] <= n - reduction).collect()
}
