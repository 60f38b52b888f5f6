//! Hostile problems given to the optimizers through the library: each run
//! ends with a typed error naming what went wrong, never a panic.

use loft::core::{
    Bounds, Budget, Evaluation, EvaluationError, FnProblem, NoopObserver, OptimizeError, Optimizer,
    Problem, ProblemError,
};
use loft::hmpio::{ModifiedMpio, ModifiedMpioParams};
use loft::mpio::{BasicMpio, MpioParams};
use loft::nsga2::{Nsga2, Nsga2Params};

fn optimizers() -> Vec<(Box<dyn Optimizer>, Budget)> {
    vec![
        (
            Box::new(ModifiedMpio::new(ModifiedMpioParams::paper()).unwrap()),
            Budget::unlimited(),
        ),
        (
            Box::new(BasicMpio::new(MpioParams::paper()).unwrap()),
            Budget::unlimited(),
        ),
        (
            Box::new(Nsga2::new(Nsga2Params::paper_equal_budget()).unwrap()),
            Budget::evaluations(780),
        ),
    ]
}

#[test]
fn a_panicking_objective_is_a_typed_error_of_every_optimizer() {
    let problem = FnProblem::new("fragile", Bounds::unit(3).unwrap(), 2, |x, f| {
        assert!(x[0] < 0.9, "the model is undefined above 0.9");
        f[0] = x[0];
        f[1] = 1.0 - x[0] + x[1];
    })
    .unwrap();
    for (optimizer, budget) in optimizers() {
        match optimizer.run(&problem, budget, 11, &mut NoopObserver) {
            Err(OptimizeError::Evaluation(EvaluationError::Panicked {
                problem, message, ..
            })) => {
                assert_eq!(problem, "fragile");
                assert_eq!(message, "the model is undefined above 0.9");
            }
            other => panic!("{}: {other:?}", optimizer.name()),
        }
    }
}

/// Declares two objectives at first and three afterwards.
struct Shifty {
    bounds: Bounds,
    calls: std::sync::atomic::AtomicUsize,
}

impl Problem for Shifty {
    fn name(&self) -> &str {
        "shifty"
    }
    fn dimension(&self) -> usize {
        2
    }
    fn objective_count(&self) -> usize {
        let calls = self
            .calls
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        if calls < 2 {
            2
        } else {
            3
        }
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) -> Result<(), EvaluationError> {
        out.objectives_mut().fill(x[0]);
        Ok(())
    }
}

#[test]
fn a_problem_whose_shape_changes_is_a_typed_error_or_ignored_never_a_panic() {
    for (optimizer, budget) in optimizers() {
        let problem = Shifty {
            bounds: Bounds::unit(2).unwrap(),
            calls: Default::default(),
        };
        match optimizer.run(&problem, budget, 3, &mut NoopObserver) {
            Ok(out) => assert_eq!(out.population.objective_count(), 2),
            Err(OptimizeError::Evaluation(EvaluationError::Problem(
                ProblemError::ShapeChanged { .. },
            ))) => {}
            Err(e) => panic!("{}: {e:?}", optimizer.name()),
        }
    }
}

#[test]
fn bounds_whose_width_overflows_are_refused_before_any_optimizer_sees_them() {
    let e = Bounds::new(vec![-f64::MAX, 0.0], vec![f64::MAX, 1.0]).unwrap_err();
    assert!(
        matches!(e, ProblemError::BoundsTooWide { index: 0, .. }),
        "{e:?}"
    );
    assert!(e.to_string().contains("overflows"), "{e}");
}
