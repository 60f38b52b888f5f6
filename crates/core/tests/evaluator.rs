//! The evaluator: every check, every count, every policy, through its two
//! entry points.

use loft_core::{
    total_violation, Bounds, Evaluation, EvaluationError, Evaluator, FnProblem,
    FnProblemWithConstraints, NonFinitePolicy, Problem, ProblemError,
};
use proptest::prelude::*;

#[test]
fn a_wrong_length_is_typed_and_not_counted() {
    let p = FnProblem::new("p", Bounds::unit(2).unwrap(), 1, |x, f| f[0] = x[0]).unwrap();
    let mut ev = Evaluator::new(&p).unwrap();
    let mut f = [0.0];
    assert_eq!(
        ev.evaluate(&[0.1], &mut f, &mut []),
        Err(EvaluationError::Problem(ProblemError::DimensionMismatch {
            expected: 2,
            got: 1
        }))
    );
    assert!(matches!(
        ev.evaluate(&[0.1, 0.2], &mut [0.0; 3], &mut []),
        Err(EvaluationError::Problem(ProblemError::ShapeChanged {
            what: "objective count",
            expected: 1,
            got: 3,
            ..
        }))
    ));
    assert!(matches!(
        ev.evaluate_recreation(&[0.1, 0.2], &mut f, &mut [0.0]),
        Err(EvaluationError::Problem(ProblemError::ShapeChanged {
            what: "constraint count",
            ..
        }))
    ));
    assert_eq!(ev.counts().total(), 0);
}

#[test]
fn the_budget_refuses_base_evaluations_only() {
    let p = FnProblem::new("p", Bounds::unit(1).unwrap(), 1, |x, f| f[0] = x[0]).unwrap();
    let mut ev = Evaluator::new(&p).unwrap().with_budget(Some(2));
    let mut f = [0.0];
    ev.evaluate(&[0.1], &mut f, &mut []).unwrap();
    assert_eq!(ev.remaining(), Some(1));
    ev.evaluate(&[0.2], &mut f, &mut []).unwrap();
    assert!(ev.is_exhausted());
    assert_eq!(
        ev.evaluate(&[0.3], &mut f, &mut []),
        Err(EvaluationError::BudgetExhausted { limit: 2 })
    );
    assert_eq!(f, [0.2], "a refused evaluation writes nothing");
    // Re-creations are never refused, and counted apart.
    ev.evaluate_recreation(&[0.4], &mut f, &mut []).unwrap();
    assert_eq!((ev.counts().base, ev.counts().recreations), (2, 1));
}

#[test]
fn non_finite_values_name_the_evaluation_and_the_place() {
    let p = FnProblemWithConstraints::new("c", Bounds::unit(1).unwrap(), 2, 2, |x, f, g| {
        f[0] = x[0];
        f[1] = if x[0] > 0.8 { f64::NAN } else { 0.0 };
        g[0] = -1.0;
        g[1] = if x[0] < 0.2 { f64::INFINITY } else { -1.0 };
    })
    .unwrap();
    let mut ev = Evaluator::new(&p).unwrap();
    let (mut f, mut g) = ([0.0; 2], [0.0; 2]);
    ev.evaluate(&[0.5], &mut f, &mut g).unwrap();
    match ev.evaluate(&[0.9], &mut f, &mut g) {
        Err(EvaluationError::NonFinite {
            evaluation: 2,
            what: "objective",
            index: 1,
            problem,
            ..
        }) => assert_eq!(problem, "c"),
        other => panic!("{other:?}"),
    }
    match ev.evaluate_recreation(&[0.1], &mut f, &mut g) {
        Err(EvaluationError::NonFinite {
            evaluation: 3,
            what: "constraint",
            index: 1,
            ..
        }) => {}
        other => panic!("{other:?}"),
    }
}

#[test]
fn mark_infeasible_makes_the_point_infeasible_with_or_without_constraints() {
    let unconstrained = FnProblem::new("u", Bounds::unit(1).unwrap(), 3, |_, f| {
        f[0] = 1.0;
        f[1] = f64::INFINITY;
        f[2] = 2.0;
    })
    .unwrap();
    let mut ev = Evaluator::new(&unconstrained)
        .unwrap()
        .with_policy(NonFinitePolicy::MarkInfeasible);
    let mut f = [0.0; 3];
    assert_eq!(ev.evaluate(&[0.0], &mut f, &mut []), Ok(f64::MAX));
    assert_eq!(f, [1.0, f64::MAX, 2.0]);
    let constrained =
        FnProblemWithConstraints::new("c", Bounds::unit(1).unwrap(), 1, 2, |_, f, g| {
            f[0] = 1.0;
            g[0] = f64::NAN;
            g[1] = -0.5;
        })
        .unwrap();
    let mut ev = Evaluator::new(&constrained)
        .unwrap()
        .with_policy(NonFinitePolicy::MarkInfeasible);
    let (mut f, mut g) = ([0.0], [0.0; 2]);
    assert_eq!(ev.evaluate(&[0.0], &mut f, &mut g), Ok(f64::MAX));
    assert_eq!(g, [f64::MAX, -0.5]);
}

#[test]
fn a_panic_in_the_problem_is_a_typed_error_and_the_evaluator_goes_on() {
    let p = FnProblem::new("fragile", Bounds::unit(1).unwrap(), 1, |x, f| {
        if x[0] > 0.5 {
            panic!("x = {} is out of my model's range", x[0]);
        }
        f[0] = x[0];
    })
    .unwrap();
    let mut ev = Evaluator::new(&p).unwrap();
    let mut f = [0.0];
    ev.evaluate(&[0.1], &mut f, &mut []).unwrap();
    assert_eq!(
        ev.evaluate(&[0.9], &mut f, &mut []),
        Err(EvaluationError::Panicked {
            problem: "fragile".into(),
            evaluation: 2,
            message: "x = 0.9 is out of my model's range".into(),
        })
    );
    ev.evaluate(&[0.2], &mut f, &mut []).unwrap();
    assert_eq!(ev.counts().base, 3);
}

proptest! {
    /// Every shape: values copied exactly, the violation summed as
    /// `total_violation` sums it, the count exact.
    #[test]
    fn values_and_violations_for_every_shape(
        m in 1usize..7,
        c in 0usize..5,
        values in proptest::collection::vec(-2.0f64..2.0, 11),
        calls in 1usize..5,
    ) {
        let v = values.clone();
        let p = FnProblemWithConstraints::new("p", Bounds::unit(1).unwrap(), m, c, move |x, f, g| {
            for (k, f) in f.iter_mut().enumerate() { *f = v[k] + x[0]; }
            for (k, g) in g.iter_mut().enumerate() { *g = v[6 + k] - x[0]; }
        }).unwrap();
        let mut ev = Evaluator::new(&p).unwrap();
        let (mut f, mut g) = (vec![0.0; m], vec![0.0; c]);
        for call in 0..calls {
            let x = [call as f64 / 10.0];
            let cv = ev.evaluate(&x, &mut f, &mut g).unwrap();
            let mut reference = Evaluation::for_problem(&p);
            p.evaluate(&x, &mut reference).unwrap();
            prop_assert_eq!(&f[..], reference.objectives());
            prop_assert_eq!(&g[..], reference.constraints());
            prop_assert_eq!(cv.to_bits(), total_violation(reference.constraints()).to_bits());
        }
        prop_assert_eq!(ev.counts().base, calls as u64);
    }
}
