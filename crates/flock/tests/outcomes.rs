//! What an optimizer returns is checked before it is flown (issue 18, item 13): the
//! population's shape and consistency, and the chosen weights (finite, within the
//! decision bounds), with errors naming the optimizer, the step and the UAV.

use std::sync::atomic::{AtomicUsize, Ordering};

use loft_core::{Budget, Observer, OptimizeError, Optimizer, Outcome, Population, Problem};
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
    let mut population = Population::new(p.dimension(), p.objective_count());
    population.push(&x, p.objectives(0), p.violation(0));
    Outcome {
        population,
        ..outcome
    }
}

fn defect(tamper: fn(Outcome) -> Outcome) -> (OutcomeDefect, String) {
    let mut scenario = Scenario::paper();
    scenario.simulation.t_max = 3.0;
    let optimizer = Tampered::new(tamper);
    match fly(&scenario, &optimizer, Budget::unlimited(), 0) {
        Err(e @ FlockError::UnusableOutcome { .. }) => {
            let shown = e.to_string();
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

/// A population whose row-major parts disagree (as `Population::from_parts` builds
/// from ragged vectors in a release build; here through its serde form, which is
/// not checked either): refused before a row is read.
#[test]
fn inconsistent_populations_are_refused() {
    let (reason, shown) = defect(|o| {
        let json = r#"{"dimension":5,"objectives":2,"decisions":[1.0,1.0],
                       "objective_values":[0.0,0.0],"violations":[0.0]}"#;
        let population: Population = serde_json::from_str(json).unwrap();
        Outcome { population, ..o }
    });
    assert_eq!(
        reason,
        OutcomeDefect::Inconsistent {
            candidates: 1,
            decisions: 2,
            dimension: 5,
            objective_values: 2,
            objectives: 2
        }
    );
    assert!(shown.contains("inconsistent population"), "{shown}");
    let (reason, _) = defect(|o| {
        let json = r#"{"dimension":5,"objectives":2,"decisions":[1,1,1,1,1,1,1,1,1,1],
                       "objective_values":[0.0,0.0,0.0],"violations":[0.0,0.0]}"#;
        let population: Population = serde_json::from_str(json).unwrap();
        Outcome { population, ..o }
    });
    assert!(matches!(
        reason,
        OutcomeDefect::Inconsistent {
            objective_values: 3,
            ..
        }
    ));
}

#[test]
fn wrong_shapes_and_front_indices_are_refused() {
    let (reason, _) = defect(|o| {
        let mut population = Population::new(4, 2);
        population.push(&[1.0; 4], &[0.0, 0.0], 0.0);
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
        let mut population = Population::new(5, 3);
        population.push(&[1.0; 5], &[0.0, 0.0, 0.0], 0.0);
        Outcome { population, ..o }
    });
    assert_eq!(
        reason,
        OutcomeDefect::Objectives {
            expected: 2,
            got: 3
        }
    );
    assert!(shown.contains("3 objectives"), "{shown}");
    let (reason, _) = defect(|o| Outcome {
        first_front: vec![0, 7],
        ..o
    });
    assert_eq!(reason, OutcomeDefect::FrontIndex { index: 7, len: 1 });
    let (reason, _) = defect(|o| Outcome {
        population: Population::new(5, 2),
        first_front: vec![],
        ..o
    });
    assert_eq!(reason, OutcomeDefect::EmptyPopulation);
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
