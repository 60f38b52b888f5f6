//! Benchmark problems: the values of spec §8, analytic fronts, samplers,
//! random decisions never beyond the front, the registry.

use loft_core::seeding::rng_from_seed;
use loft_core::{Evaluation, Problem};
use loft_indicators::hypervolume;
use loft_problems::*;
use rand::Rng;

fn all_problems() -> Vec<Box<dyn BenchmarkProblem>> {
    let mut names = names();
    names.extend(
        [
            "dtlz1:2", "dtlz2:2", "dtlz7:2", "dtlz2:4", "dtlz7:4", "dtlz1:5",
        ]
        .map(String::from),
    );
    names.iter().map(|n| by_name(n).unwrap()).collect()
}

fn evaluate(p: &dyn Problem, x: &[f64]) -> Evaluation {
    let mut e = Evaluation::for_problem(p);
    p.evaluate(x, &mut e).unwrap();
    e
}

/// Every value of the table of spec §8 (given there to 6 significant digits).
#[test]
fn true_hypervolumes_match_the_spec_table() {
    let cases: &[(&str, &[f64], f64)] = &[
        ("zdt1", &[1.0, 1.0], 0.666667),
        ("zdt1", &[1.1, 1.1], 0.876667),
        ("zdt4", &[1.0, 1.0], 0.666667),
        ("zdt4", &[1.1, 1.1], 0.876667),
        ("zdt2", &[1.0, 1.0], 0.333333),
        ("zdt2", &[1.1, 1.1], 0.543333),
        ("zdt3", &[1.0, 1.0], 1.044426),
        ("zdt3", &[1.1, 1.1], 1.331763),
        ("zdt6", &[1.0, 1.0], 0.325955),
        ("zdt6", &[1.1, 1.1], 0.507878),
        ("dtlz1:3", &[1.1, 1.1, 1.1], 1.310167),
        ("dtlz1:3", &[1.0, 1.0, 1.0], 0.979167),
        ("dtlz1:3", &[0.55, 0.55, 0.55], 0.145542),
        ("dtlz2:3", &[1.1, 1.1, 1.1], 0.807401),
        ("dtlz3:3", &[1.1, 1.1, 1.1], 0.807401),
        ("dtlz4:3", &[1.1, 1.1, 1.1], 0.807401),
        ("dtlz2:3", &[1.0, 1.0, 1.0], 0.476401),
        ("dtlz7:3", &[1.0, 1.0, 6.0], 1.45767),
        ("dtlz7:3", &[1.0, 1.0, 7.0], 2.45767),
        ("dtlz7:3", &[1.1, 1.1, 6.6], 2.70189),
        ("dtlz7:2", &[1.0, 4.0], 0.728832),
        ("dtlz7:2", &[1.1, 4.4], 1.33813),
        ("dtlz1:2", &[1.1, 1.1], 1.085),
        ("dtlz2:2", &[1.1, 1.1], 0.424602),
    ];
    for &(name, r, expected) in cases {
        let p = by_name(name).unwrap();
        let hv = p.true_hypervolume_at(r).unwrap();
        // The spec's numeric DTLZ7 values are ±1e-5.
        let tolerance = if name.starts_with("dtlz7") {
            3e-5
        } else {
            1e-6
        };
        assert!(
            (hv - expected).abs() < tolerance,
            "{name} at {r:?}: {hv} vs {expected}"
        );
    }
}

#[test]
fn closed_forms_in_more_objectives() {
    // DTLZ2, M = 5, r = 1.1: 1.1^5 − (8π²/15)/32.
    let p = Dtlz2::new(5).unwrap();
    let expected = 1.1f64.powi(5) - 8.0 * std::f64::consts::PI.powi(2) / 15.0 / 32.0;
    assert!((p.true_hypervolume().unwrap() - expected).abs() < 1e-12);
    // DTLZ1, M = 4, r = 1: 1 − 0.5^4/4!.
    let p = Dtlz1::new(4).unwrap();
    assert!((p.true_hypervolume_at(&[1.0; 4]).unwrap() - (1.0 - 0.0625 / 24.0)).abs() < 1e-12);
    // DTLZ1 with a reference that cuts the simplex: r = (0.3, 0.3), M = 2:
    // the covered part of [0,0.3]² is above a + b = 0.5: a triangle of legs 0.1.
    let p = Dtlz1::new(2).unwrap();
    assert!((p.true_hypervolume_at(&[0.3, 0.3]).unwrap() - 0.005).abs() < 1e-12);
    // Unknown cases are None, not a guess.
    assert_eq!(
        Dtlz2::new(3).unwrap().true_hypervolume_at(&[0.9, 1.1, 1.1]),
        None
    );
    assert_eq!(Zdt1::new().true_hypervolume_at(&[1.0]), None);
}

/// The BNH front in closed form: pieces (t, t), t ∈ [0, 3] and (t, 3), t ∈ [3, 5];
/// `∫ f2 df1` of each is a cubic in t, so Simpson's rule on one interval is exact.
#[test]
fn bnh_hypervolume_equals_the_polynomial_integral() {
    let simpson = |f: &dyn Fn(f64) -> f64, a: f64, b: f64| {
        (b - a) / 6.0 * (f(a) + 4.0 * f(0.5 * (a + b)) + f(b))
    };
    let piece1 = simpson(&|t: f64| 2.0 * (t - 5.0).powi(2) * 16.0 * t, 0.0, 3.0);
    let piece2 = simpson(&|t: f64| ((t - 5.0).powi(2) + 4.0) * 8.0 * t, 3.0, 5.0);
    let r = [150.0, 55.0];
    let exact = r[0] * r[1] - (piece1 + piece2 + (r[0] - 136.0) * 4.0);
    let got = Bnh::new().true_hypervolume().unwrap();
    assert!((got - exact).abs() < 1e-6 * exact, "{got} vs {exact}");
}

/// The HV of a fine sample of the true front approaches the known value from
/// below (2-D: to 1e-4 with 100,000 points).
#[test]
fn sampled_fronts_reproduce_the_true_hypervolume() {
    for name in [
        "zdt1", "zdt2", "zdt3", "zdt4", "zdt6", "dtlz1:2", "dtlz2:2", "dtlz7:2", "bnh", "srn",
        "tnk", "osy",
    ] {
        let p = by_name(name).unwrap();
        let r = p.reference_point();
        let exact = p.true_hypervolume().unwrap();
        let sample = p.true_front(100_000);
        let hv = hypervolume(&sample, 2, &r).unwrap();
        let scale = r
            .iter()
            .zip(p.ideal_point())
            .map(|(a, b)| a - b)
            .product::<f64>();
        assert!(hv <= exact + 1e-9 * scale, "{name}: {hv} > {exact}");
        assert!((exact - hv) / scale < 1e-4, "{name}: {hv} vs {exact}");
    }
    // 3-D: a 5,000-point lattice is within 1e-2 and below.
    for name in ["dtlz1:3", "dtlz2:3", "dtlz7:3"] {
        let p = by_name(name).unwrap();
        let r = p.reference_point();
        let exact = p.true_hypervolume().unwrap();
        let hv = hypervolume(&p.true_front(5_000), 3, &r).unwrap();
        assert!(
            hv <= exact && (exact - hv) / exact < 2e-2,
            "{name}: {hv} vs {exact}"
        );
    }
}

#[test]
fn front_samples_are_non_dominated_and_sized() {
    for p in all_problems() {
        let m = p.objective_count();
        for n in [0usize, 1, 2, 37, 500] {
            let front = p.true_front(n);
            assert_eq!(front.len() % m, 0);
            let rows = front.len() / m;
            assert!(rows <= n, "{}: {rows} > {n}", p.name());
            if m == 2 || p.name().starts_with("dtlz7") {
                assert_eq!(rows, if m == 2 { n } else { rows }, "{}", p.name());
            }
            if n >= 37 {
                assert!(rows >= n / 4, "{}: only {rows} of {n}", p.name());
            }
            let pts: Vec<&[f64]> = front.chunks_exact(m).collect();
            for a in &pts {
                for b in &pts {
                    let dominates = a.iter().zip(*b).all(|(x, y)| x <= y)
                        && a.iter().zip(*b).any(|(x, y)| x < y);
                    assert!(!dominates, "{}: {a:?} dominates {b:?}", p.name());
                }
            }
        }
    }
}

/// ZDT: x_i = 0 (i >= 2) puts f2 on the analytic curve; DTLZ: x_M = 0.5 (DTLZ7: 0).
#[test]
fn pareto_optimal_decisions_evaluate_onto_the_front() {
    let mut rng = rng_from_seed(3);
    for _ in 0..200 {
        let t: f64 = rng.random();
        for (p, curve) in [
            (
                Box::new(Zdt1::new()) as Box<dyn BenchmarkProblem>,
                (|f: f64| 1.0 - f.sqrt()) as fn(f64) -> f64,
            ),
            (Box::new(Zdt2::new()), |f| 1.0 - f * f),
            (Box::new(Zdt3::new()), |f| {
                1.0 - f.sqrt() - f * (10.0 * std::f64::consts::PI * f).sin()
            }),
            (Box::new(Zdt4::new()), |f| 1.0 - f.sqrt()),
            (Box::new(Zdt6::new()), |f| 1.0 - f * f),
        ] {
            let mut x = vec![0.0; p.dimension()];
            x[0] = t;
            let f = evaluate(p.as_ref(), &x);
            let (f1, f2) = (f.objectives()[0], f.objectives()[1]);
            assert!((f2 - curve(f1)).abs() < 1e-12, "{}: {f1}, {f2}", p.name());
        }
        for m in 2..=5 {
            for p in [
                Box::new(Dtlz1::new(m).unwrap()) as Box<dyn BenchmarkProblem>,
                Box::new(Dtlz2::new(m).unwrap()),
                Box::new(Dtlz3::new(m).unwrap()),
                Box::new(Dtlz4::new(m).unwrap()),
                Box::new(Dtlz7::new(m).unwrap()),
            ] {
                let is7 = p.name().starts_with("dtlz7");
                let x: Vec<f64> = (0..p.dimension())
                    .map(|i| {
                        if i < m - 1 {
                            rng.random()
                        } else if is7 {
                            0.0
                        } else {
                            0.5
                        }
                    })
                    .collect();
                let f = evaluate(p.as_ref(), &x).objectives().to_vec();
                let residual = match &p.name()[..5] {
                    "dtlz1" => f.iter().sum::<f64>() - 0.5,
                    "dtlz7" => {
                        let phi: f64 = f[..m - 1]
                            .iter()
                            .map(|v| v * (1.0 + (3.0 * std::f64::consts::PI * v).sin()))
                            .sum();
                        f[m - 1] - (2.0 * m as f64 - phi)
                    }
                    _ => f.iter().map(|v| v * v).sum::<f64>() - 1.0,
                };
                assert!(residual.abs() < 1e-12, "{}: {f:?}", p.name());
            }
        }
    }
}

/// Random decisions never evaluate beyond the front: the analytic bounds, and
/// no (feasible) random point dominates a point of the true front sample.
#[test]
fn random_decisions_never_beat_the_front() {
    let mut rng = rng_from_seed(11);
    for p in all_problems() {
        let m = p.objective_count();
        let front = p.true_front(400);
        let scale: Vec<f64> = p
            .nadir_point()
            .iter()
            .zip(p.ideal_point())
            .map(|(a, b)| (a - b).abs().max(1e-9))
            .collect();
        let mut x = vec![0.0; p.dimension()];
        let mut feasible = 0;
        for _ in 0..20_000 {
            p.bounds().sample_into(&mut rng, &mut x);
            let e = evaluate(p.as_ref(), &x);
            if !e.is_feasible() {
                continue;
            }
            feasible += 1;
            let f = e.objectives();
            for z in front.chunks_exact(m) {
                let beats = f
                    .iter()
                    .zip(z)
                    .zip(&scale)
                    .all(|((a, b), s)| a < &(b - 1e-9 * s));
                assert!(
                    !beats,
                    "{}: random {f:?} dominates front point {z:?}",
                    p.name()
                );
            }
            let name = p.name();
            let bound_ok = match name {
                "zdt1" | "zdt4" => f[1] >= 1.0 - f[0].sqrt() - 1e-12,
                "zdt2" | "zdt6" => f[1] >= 1.0 - f[0] * f[0] - 1e-12,
                "zdt3" => {
                    f[1] >= 1.0
                        - f[0].sqrt()
                        - f[0] * (10.0 * std::f64::consts::PI * f[0]).sin()
                        - 1e-12
                }
                _ if name.starts_with("dtlz1") => f.iter().sum::<f64>() >= 0.5 - 1e-12,
                _ if name.starts_with("dtlz7") => true,
                _ if name.starts_with("dtlz") => {
                    f.iter().map(|v| v * v).sum::<f64>() >= 1.0 - 1e-12
                }
                _ => true,
            };
            assert!(bound_ok, "{name}: {f:?}");
        }
        assert!(
            feasible > 100,
            "{}: only {feasible} feasible samples",
            p.name()
        );
    }
}

#[test]
fn true_front_decisions_of_constrained_problems_are_feasible_and_tight() {
    // The front's extreme points match the analytic corners.
    let bnh = Bnh::new();
    assert_eq!(bnh.ideal_point(), vec![0.0, 4.0]);
    assert_eq!(bnh.nadir_point(), vec![136.0, 50.0]);
    let srn = Srn::new();
    assert!(
        (srn.ideal_point()[0] - 10.1).abs() < 1e-6,
        "{:?}",
        srn.ideal_point()
    );
    let osy = Osy::new();
    assert_eq!(osy.ideal_point()[0], -274.0);
    assert!((osy.ideal_point()[1] - 4.0).abs() < 1e-6);
    assert_eq!(osy.nadir_point()[1], 76.0);
}

#[test]
fn registry_round_trips_and_errors_are_typed() {
    for name in names() {
        let p = by_name(&name).unwrap();
        assert!(p.name().starts_with(&name), "{name} -> {}", p.name());
        assert_eq!(by_name(p.name()).unwrap().name(), p.name());
        assert!(!p.description().is_empty());
        assert_eq!(p.reference_point().len(), p.objective_count());
        assert!(p.true_hypervolume().is_some(), "{name}");
    }
    assert_eq!(catalogue().len(), names().len());
    assert_eq!(
        by_name(" DTLZ7 ").unwrap().objective_count(),
        DEFAULT_DTLZ_OBJECTIVES
    );
    assert_eq!(by_name("dtlz1:6").unwrap().dimension(), 10);
    assert_eq!(by_name("dtlz7:2").unwrap().dimension(), 21);
    match by_name("zdt5") {
        Err(ProblemsError::UnknownProblem { name, valid }) => {
            assert_eq!(name, "zdt5");
            assert!(valid.contains("zdt1") && valid.contains("osy") && valid.contains(":M"));
        }
        other => panic!("{:?}", other.map(|p| p.name().to_string())),
    }
    assert!(matches!(
        by_name("zdt1:3"),
        Err(ProblemsError::FixedObjectives { .. })
    ));
    assert!(by_name("zdt1:2").is_ok());
    assert!(matches!(
        by_name("dtlz2:x"),
        Err(ProblemsError::BadObjectiveSuffix { .. })
    ));
    assert!(matches!(
        by_name("dtlz2:1"),
        Err(ProblemsError::TooFewObjectives { objectives: 1, .. })
    ));
    assert!(matches!(
        Zdt1::with_dimension(1),
        Err(ProblemsError::TooFewVariables { .. })
    ));
    assert!(matches!(
        Dtlz2::with_distance_variables(3, 0),
        Err(ProblemsError::TooFewVariables { .. })
    ));
}

#[test]
fn wrong_decision_length_is_an_error_not_a_panic() {
    for p in all_problems() {
        let mut e = Evaluation::for_problem(p.as_ref());
        assert!(
            p.evaluate(&[0.5], &mut e).is_err() || p.dimension() == 1,
            "{}",
            p.name()
        );
        let too_long = vec![0.5; p.dimension() + 1];
        assert!(p.evaluate(&too_long, &mut e).is_err(), "{}", p.name());
    }
}

/// Completeness: every feasible random point of a 2-objective problem is
/// weakly dominated by the dense true front (up to the sample's resolution),
/// so no part of the front is missing (e.g. SRN's pieces on its active
/// constraints, which the textbook Pareto set omits).
#[test]
fn the_true_front_dominates_every_feasible_random_point() {
    let mut rng = rng_from_seed(21);
    for p in all_problems().into_iter().filter(|p| p.objective_count() == 2) {
        let front = p.true_front(20_000);
        let pts: Vec<[f64; 2]> = front.chunks_exact(2).map(|r| [r[0], r[1]]).collect();
        // pts is sorted by f1 ascending (f2 descending) for every 2-D sampler.
        assert!(pts.windows(2).all(|w| w[0][0] <= w[1][0]), "{}", p.name());
        let range: Vec<f64> = p
            .nadir_point()
            .iter()
            .zip(p.ideal_point())
            .map(|(a, b)| a - b)
            .collect();
        let tol = [1e-3 * range[0], 1e-3 * range[1]];
        let mut x = vec![0.0; p.dimension()];
        for _ in 0..20_000 {
            p.bounds().sample_into(&mut rng, &mut x);
            let e = evaluate(p.as_ref(), &x);
            if !e.is_feasible() {
                continue;
            }
            let y = e.objectives();
            let i = pts.partition_point(|z| z[0] <= y[0] + tol[0]);
            assert!(
                i > 0,
                "{}: {y:?} has smaller f1 than the whole front",
                p.name()
            );
            let z = pts[i - 1];
            assert!(
                z[1] <= y[1] + tol[1],
                "{}: {y:?} not dominated by the front (nearest {z:?})",
                p.name()
            );
        }
    }
}
