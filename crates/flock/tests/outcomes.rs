//! What an optimizer returns is checked before it is flown (issue 18, item 13): the
//! population's shape and consistency, the first-front indices, and the chosen
//! weights (finite, within the decision bounds), with errors naming the optimizer,
//! the step and the UAV. An outcome built by the executor has a valid shape and
//! front by construction; a custom `Optimizer` can return anything, and a custom
//! `Solver` can still hold weights that cannot be flown.

use std::sync::atomic::{AtomicUsize, Ordering};

use loft_core::{
    Budget, Context, Observer, OptimizeError, Optimizer, Outcome, Population, PopulationRef,
    Problem, Solver, Step,
};
use loft_flock::*;

/// Flies like [`ConstantWeights`] but tampers with UAV 3's outcome at step 2 (UAV 3's
/// problems are built once per step, steps in order).
struct Tampered {
    tamper: fn(Outcome) -> Outcome,
    calls: AtomicUsize,
}

impl Tampered {
    fn new(tamper: fn(Outcome) -> Outcome) -> Self {
        Self {
            tamper,
            calls: AtomicUsize::new(0),
        }
    }
}

impl Optimizer for Tampered {
    fn name(&self) -> &str {
        "tampered"
    }
    fn run(
        &self,
        problem: &dyn Problem,
        budget: Budget,
        seed: u64,
        observer: &mut dyn Observer,
    ) -> Result<Outcome, OptimizeError> {
        let outcome = ConstantWeights::new().run(problem, budget, seed, observer)?;
        if problem.name() == "uav3-decision" && self.calls.fetch_add(1, Ordering::SeqCst) == 2 {
            Ok((self.tamper)(outcome))
        } else {
            Ok(outcome)
        }
    }
}

/// The constant outcome with the chosen candidate's weights replaced.
fn with_weights(outcome: Outcome, w: impl Fn(usize) -> f64) -> Outcome {
    let p = &outcome.population;
    let x: Vec<f64> = (0..p.dimension()).map(w).collect();
    let mut population = Population::new(p.dimension(), p.objective_count(), p.constraint_count());
    population.push(&x, p.objectives(0), p.constraints(0), p.violation(0));
    Outcome {
        population,
        ..outcome
    }
}

/// The messages of an error and of its sources, outermost first, joined by `: `.
fn chain(e: &dyn std::error::Error) -> String {
    let mut shown = e.to_string();
    let mut source = e.source();
    while let Some(inner) = source {
        shown = format!("{shown}: {inner}");
        source = inner.source();
    }
    shown
}

/// The defect `fly` reports for the tampered outcome, and the error's chain.
fn defect(tamper: fn(Outcome) -> Outcome) -> (OutcomeDefect, String) {
    let mut scenario = Scenario::paper();
    scenario.simulation.t_max = 3.0;
    let optimizer = Tampered::new(tamper);
    match fly(&scenario, &optimizer, Budget::unlimited(), 0) {
        Err(e @ FlockError::UnusableOutcome { .. }) => {
            let shown = chain(&e);
            let FlockError::UnusableOutcome {
                optimizer,
                step,
                uav,
                reason,
            } = e
            else {
                unreachable!()
            };
            assert_eq!((optimizer.as_str(), step, uav), ("tampered", 2, 3));
            (reason, shown)
        }
        other => panic!("unexpected {other:?}"),
    }
}

#[test]
fn nan_weights_are_refused_not_flown_as_zero() {
    let (reason, shown) = defect(|o| with_weights(o, |j| if j == 1 { f64::NAN } else { 1.0 }));
    assert!(matches!(
        reason,
        OutcomeDefect::NonFiniteWeight { candidate: 0, component: 1, value } if value.is_nan()
    ));
    assert_eq!(
        shown,
        "optimizer `tampered` returned an unusable outcome at step 2 for UAV 3: \
         the chosen candidate 0 has a non-finite weight: component 1 = NaN"
    );
    let (reason, _) = defect(|o| with_weights(o, |_| f64::INFINITY));
    assert!(matches!(
        reason,
        OutcomeDefect::NonFiniteWeight { component: 0, .. }
    ));
}

#[test]
fn weights_outside_the_decision_bounds_are_refused() {
    let (reason, shown) = defect(|o| with_weights(o, |j| if j == 4 { 1e6 } else { 0.5 }));
    assert_eq!(
        reason,
        OutcomeDefect::WeightOutOfBounds {
            candidate: 0,
            component: 4,
            value: 1e6,
            lower: 0.0,
            upper: 1.0
        }
    );
    assert!(
        shown.ends_with("weight component 4 = 1000000 outside the decision bounds [0, 1]"),
        "{shown}"
    );
    let (reason, _) = defect(|o| with_weights(o, |_| -1e-300));
    assert!(matches!(
        reason,
        OutcomeDefect::WeightOutOfBounds { component: 0, .. }
    ));
    // The bounds themselves are fine.
    let mut scenario = Scenario::paper();
    scenario.simulation.t_max = 3.0;
    for value in [0.0, 1.0] {
        fly(
            &scenario,
            &ConstantWeights::with_value(value),
            Budget::unlimited(),
            0,
        )
        .unwrap();
    }
}

/// A population whose row-major parts disagree (`Population::from_parts` refuses
/// them, but its serde form is not checked): refused before a row is read.
#[test]
fn inconsistent_populations_cannot_reach_the_flight() {
    // A population's parts are checked wherever it is built (`from_parts`,
    // `push`, deserialization), so a custom optimizer cannot hand `fly` a
    // ragged one; the flight's own check of the parts is a second line.
    for json in [
        r#"{"dimension":5,"objective_count":2,"constraint_count":1,
            "decisions":[1.0,1.0],"objective_values":[0.0,0.0],
            "constraint_values":[0.0],"violations":[0.0]}"#,
        r#"{"dimension":5,"objective_count":2,"constraint_count":1,
            "decisions":[1,1,1,1,1,1,1,1,1,1],"objective_values":[0.0,0.0,0.0],
            "constraint_values":[0.0,0.0],"violations":[0.0,0.0]}"#,
        r#"{"dimension":5,"objective_count":2,"constraint_count":1,
            "decisions":[1,1,1,1,1],"objective_values":[0.0,0.0],
            "constraint_values":[],"violations":[0.0]}"#,
    ] {
        let e = serde_json::from_str::<Population>(json).unwrap_err();
        assert!(e.to_string().contains("do not make"), "{e}");
    }
}

#[test]
fn wrong_shapes_and_front_indices_are_refused() {
    let (reason, _) = defect(|o| {
        let mut population = Population::new(4, 2, 1);
        population.push(&[1.0; 4], &[0.0, 0.0], &[0.0], 0.0);
        Outcome { population, ..o }
    });
    assert_eq!(
        reason,
        OutcomeDefect::Dimension {
            expected: 5,
            got: 4
        }
    );
    let (reason, shown) = defect(|o| {
        let mut population = Population::new(5, 3, 1);
        population.push(&[1.0; 5], &[0.0, 0.0, 0.0], &[0.0], 0.0);
        Outcome { population, ..o }
    });
    assert_eq!(
        reason,
        OutcomeDefect::ObjectiveCount {
            expected: 2,
            got: 3
        }
    );
    assert!(shown.contains("3 objectives"), "{shown}");
    // A population without the constraint values (only its violations).
    let (reason, _) = defect(|o| {
        let mut population = Population::new(5, 2, 0);
        population.push(&[1.0; 5], &[0.0, 0.0], &[], 0.0);
        Outcome { population, ..o }
    });
    assert_eq!(
        reason,
        OutcomeDefect::ConstraintCount {
            expected: 1,
            got: 0
        }
    );
    let (reason, _) = defect(|o| Outcome {
        population: Population::new(5, 2, 1),
        first_front: vec![],
        ..o
    });
    assert_eq!(reason, OutcomeDefect::EmptyPopulation);
}

/// A first-front index beyond the population (which an outcome from the executor
/// never has, as it computes the front) is refused, not read out of bounds.
#[test]
fn front_indices_outside_the_population_are_refused() {
    let (reason, shown) = defect(|o| Outcome {
        first_front: vec![0, 7],
        ..o
    });
    assert_eq!(reason, OutcomeDefect::FrontIndex { index: 7, len: 1 });
    assert_eq!(
        shown,
        "optimizer `tampered` returned an unusable outcome at step 2 for UAV 3: \
         first-front index 7 is outside the population of 1"
    );
    let (reason, _) = defect(|o| Outcome {
        first_front: vec![usize::MAX],
        ..o
    });
    assert!(matches!(
        reason,
        OutcomeDefect::FrontIndex {
            index: usize::MAX,
            ..
        }
    ));
}

/// A solver run by the executor: its outcome's shape and front are valid by
/// construction, but nothing checks its decision vectors (an evaluator accepts
/// a NaN decision whose objective values are finite), so the weights are still
/// checked before they are flown.
struct NanWeights;

impl Solver for NanWeights {
    type State = Population;
    fn name(&self) -> &str {
        "nan-weights"
    }
    fn init(&self, ctx: &mut Context<'_>) -> Result<Population, OptimizeError> {
        let p = ctx.problem();
        let w = vec![0.5; p.dimension()];
        let (mut f, mut g) = ([0.0; 2], [0.0; 1]);
        let violation = ctx.evaluator.evaluate(&w, &mut f, &mut g)?;
        // The values of `w`, finite, stored with a NaN in place of its first weight.
        let mut x = w;
        x[0] = f64::NAN;
        let mut population = Population::new(p.dimension(), 2, 1);
        population.push(&x, &f, &g, violation);
        Ok(population)
    }
    fn step(&self, _: &mut Population, _: &mut Context<'_>) -> Result<Step, OptimizeError> {
        Ok(Step::Finished)
    }
    fn population<'s>(&self, population: &'s Population) -> PopulationRef<'s> {
        PopulationRef::of(population)
    }
}

#[test]
fn a_solver_holding_a_nan_weight_is_refused() {
    let mut scenario = Scenario::paper();
    scenario.simulation.t_max = 0.0;
    match fly(&scenario, &NanWeights, Budget::evaluations(1), 0) {
        Err(FlockError::UnusableOutcome {
            optimizer,
            step: 0,
            uav: 0,
            reason:
                OutcomeDefect::NonFiniteWeight {
                    candidate: 0,
                    component: 0,
                    value,
                },
        }) => {
            assert_eq!(optimizer, "nan-weights");
            assert!(value.is_nan());
        }
        other => panic!("unexpected {other:?}"),
    }
}

/// The checks see only what the optimizer returned; an unmodified outcome flies as
/// before (same flight as the constant weights).
#[test]
fn untampered_outcomes_fly_unchanged() {
    let mut scenario = Scenario::paper();
    scenario.simulation.t_max = 3.0;
    let identity = Tampered::new(|o| o);
    let a = fly(&scenario, &identity, Budget::unlimited(), 0).unwrap();
    let b = fly(&scenario, &ConstantWeights::new(), Budget::unlimited(), 0).unwrap();
    assert_eq!(a.records, b.records);
    assert_eq!(a.final_states, b.final_states);
}
