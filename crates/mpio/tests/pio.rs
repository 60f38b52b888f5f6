//! The original PIO on single-objective test functions: the operators behave
//! as the literature says (monotone best-so-far, convergence on the sphere,
//! progress on low-dimensional Rastrigin) and the schedule counts are exact.

use loft_core::{Bounds, EvaluationError, FnProblem, OptimizeError, ProblemError};
use loft_mpio::{LandmarkSchedule, Pio, PioError, PioParams, RandomDraws};

fn sphere(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum()
}

fn rastrigin(x: &[f64]) -> f64 {
    10.0 * x.len() as f64
        + x.iter()
            .map(|v| v * v - 10.0 * (2.0 * std::f64::consts::PI * v).cos())
            .sum::<f64>()
}

#[test]
fn sphere_converges_and_best_so_far_is_monotone() {
    let pio = Pio::new(PioParams::default()).unwrap();
    // 2-D: PIO converges to the optimum.
    let bounds = Bounds::uniform(2, -5.12, 5.12).unwrap();
    for seed in 0..6 {
        let out = pio.minimize(sphere, bounds.clone(), seed).unwrap();
        assert!(out.history.windows(2).all(|w| w[1] <= w[0]));
        assert_eq!(out.history.len(), 201);
        assert_eq!(out.best_value, *out.history.last().unwrap());
        assert_eq!(sphere(&out.best_position), out.best_value);
        assert!(out.best_value < 1e-3, "seed {seed}: {}", out.best_value);
    }
    // 5-D: basic PIO contracts onto X_g within a few dozen iterations (the
    // premature convergence the improved-PIO literature reports), yet it
    // still improves the initial best by an order of magnitude or more.
    let bounds = Bounds::uniform(5, -5.12, 5.12).unwrap();
    let mut ratios: Vec<f64> = (0..9)
        .map(|seed| {
            let out = pio.minimize(sphere, bounds.clone(), seed).unwrap();
            assert!(out.history.windows(2).all(|w| w[1] <= w[0]));
            out.best_value / out.history[0]
        })
        .collect();
    ratios.sort_by(f64::total_cmp);
    assert!(ratios[4] < 0.1, "final / initial best: {ratios:?}");
}

#[test]
fn rastrigin_in_two_dimensions_improves() {
    let pio = Pio::new(PioParams::default()).unwrap();
    let bounds = Bounds::uniform(2, -5.12, 5.12).unwrap();
    let mut finals = Vec::new();
    for seed in 0..9 {
        let out = pio.minimize(rastrigin, bounds.clone(), seed).unwrap();
        assert!(out.history.windows(2).all(|w| w[1] <= w[0]));
        assert!(out.best_value < out.history[0]);
        finals.push(out.best_value);
    }
    finals.sort_by(f64::total_cmp);
    // The initial best of 30 random points has a median near 7; PIO reaches
    // the global basin for some seeds and the first rings (~1, ~2) for most.
    assert!(finals[0] < 1.0, "{finals:?}");
    assert!(finals[4] < 3.0, "median {finals:?}");
}

#[test]
fn evaluation_counts_follow_the_schedule() {
    // N = 30: 30 initial + 150 * 30 map-and-compass + landmark N_p = 15, 8, 4, 2, 1, 1, ...
    let pio = Pio::new(PioParams::default()).unwrap();
    let out = pio
        .minimize(sphere, Bounds::uniform(2, -1.0, 1.0).unwrap(), 1)
        .unwrap();
    assert_eq!(out.evaluations.base, 30 + 150 * 30 + 15 + 8 + 4 + 2 + 46);
    // Separate counts: Nc2_max = 10 landmark iterations after Nc1_max = 20.
    let separate = Pio::new(PioParams {
        map_compass_iterations: 20,
        landmark_iterations: 10,
        landmark_schedule: LandmarkSchedule::Separate,
        ..PioParams::default()
    })
    .unwrap();
    let out = separate
        .minimize(sphere, Bounds::uniform(2, -1.0, 1.0).unwrap(), 1)
        .unwrap();
    assert_eq!(out.history.len(), 31);
    assert_eq!(out.evaluations.base, 30 + 20 * 30 + 15 + 8 + 4 + 2 + 6);
    // Cumulative with Nc2_max < Nc1_max is an error.
    assert!(matches!(
        Pio::new(PioParams {
            map_compass_iterations: 20,
            landmark_iterations: 10,
            ..PioParams::default()
        }),
        Err(PioError::Iterations { .. })
    ));
}

#[test]
fn options_change_the_run_and_runs_are_deterministic() {
    let bounds = Bounds::uniform(3, -2.0, 3.0).unwrap();
    let base = Pio::new(PioParams::default()).unwrap();
    let a = base.minimize(sphere, bounds.clone(), 9).unwrap();
    assert_eq!(a, base.minimize(sphere, bounds.clone(), 9).unwrap());
    for variant in [
        PioParams {
            legacy_np_factor: true,
            ..PioParams::default()
        },
        PioParams {
            random_draws: RandomDraws::PerDimension,
            ..PioParams::default()
        },
    ] {
        let b = Pio::new(variant)
            .unwrap()
            .minimize(sphere, bounds.clone(), 9)
            .unwrap();
        assert_ne!(a.history, b.history);
        assert!(b.history.windows(2).all(|w| w[1] <= w[0]));
    }
}

#[test]
fn bad_inputs_are_typed_errors() {
    let pio = Pio::new(PioParams {
        map_compass_iterations: 2,
        landmark_iterations: 4,
        ..PioParams::default()
    })
    .unwrap();
    let negative = pio.minimize(|x: &[f64]| x[0] - 10.0, Bounds::unit(1).unwrap(), 1);
    match negative {
        Err(PioError::Run(OptimizeError::Problem(ProblemError::Unsupported {
            reason, ..
        }))) => {
            assert!(reason.contains("landmark weight"), "{reason}")
        }
        other => panic!("{other:?}"),
    }
    let nan = pio.minimize(|_: &[f64]| f64::NAN, Bounds::unit(1).unwrap(), 1);
    assert!(matches!(
        nan,
        Err(PioError::Run(OptimizeError::Evaluation(
            EvaluationError::NonFinite { .. }
        )))
    ));
    // Two objectives: PIO solves one.
    let pair = FnProblem::new("pair", Bounds::unit(1).unwrap(), 2, |x, f| {
        f[0] = x[0];
        f[1] = -x[0];
    })
    .unwrap();
    assert!(matches!(
        pio.minimize_problem(&pair, 1),
        Err(PioError::Run(OptimizeError::Problem(
            ProblemError::Unsupported { .. }
        )))
    ));
    assert!(matches!(
        Pio::new(PioParams {
            population: 0,
            ..PioParams::default()
        }),
        Err(PioError::EmptyPopulation)
    ));
    assert!(matches!(
        Pio::new(PioParams {
            weight_epsilon: 0.0,
            ..PioParams::default()
        }),
        Err(PioError::WeightEpsilon { .. })
    ));
}
