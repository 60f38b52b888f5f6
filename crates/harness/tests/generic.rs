//! The generic experiment on small budgets: equal budgets, curves,
//! indicators, determinism across thread counts, and the report.

mod common;

use common::{check_markdown_tables, parse_csv, well_formed_elements};
use loft_harness::generic::{run_generic, GenericConfig};
use loft_harness::report::{generic_runs_csv, write_generic_report};
use loft_harness::{Algorithm, OutputFolder, RunOptions};

fn config() -> GenericConfig {
    GenericConfig {
        name: "small".into(),
        problems: vec!["zdt1".into(), "bnh".into()],
        algorithms: Algorithm::OPTIMIZERS.to_vec(),
        seeds: 3,
        evaluations: 1500,
        final_population: 20,
        experiment_seed: 7,
        front_points: 200,
    }
}

#[test]
fn equal_budgets_curves_and_determinism() {
    let c = config();
    let one = run_generic(&c, RunOptions::quiet_with_threads(1)).unwrap();
    let two = run_generic(&c, RunOptions::quiet_with_threads(2)).unwrap();
    assert_eq!(generic_runs_csv(&one), generic_runs_csv(&two));
    assert_eq!(one.runs.len(), 2 * 3 * 3);
    let budget = one.budget.base_evaluations;
    assert!(budget <= 1500 && budget > 1000, "{budget}");
    for r in &one.runs {
        // NSGA-II stops at the budget; the MPIOs' schedule is the budget.
        assert!(
            r.evaluations <= budget,
            "{} used {}",
            r.algorithm,
            r.evaluations
        );
        assert!(
            r.evaluations + 20 > budget,
            "{} used only {}",
            r.algorithm,
            r.evaluations
        );
        assert!(!r.curve.is_empty());
        assert!(r
            .curve
            .windows(2)
            .all(|w| w[0].evaluations < w[1].evaluations));
        assert_eq!(r.curve.last().unwrap().evaluations, r.evaluations);
        let p = one.problems.iter().find(|p| p.name == r.problem).unwrap();
        if let Some(true_hv) = p.true_hypervolume {
            assert!(
                r.indicators.hypervolume <= true_hv + 1e-6,
                "HV above the true front's"
            );
        }
        assert!(r.indicators.igd_plus <= r.indicators.igd + 1e-12);
        assert_eq!(r.indicators.front_size * 2, r.front.len());
    }
    // Common random numbers: replicate s has the same seed for every algorithm and problem.
    let seeds: Vec<u64> = one
        .runs
        .iter()
        .filter(|r| r.seed_index == 1)
        .map(|r| r.seed)
        .collect();
    assert!(seeds.windows(2).all(|w| w[0] == w[1]));
}

#[test]
fn the_generic_report_is_complete() {
    let results = run_generic(&config(), RunOptions::quiet_with_threads(2)).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("small");
    let folder = OutputFolder::begin(&target, loft_harness::Overwrite::LoftOnly).unwrap();
    let printed = write_generic_report(&results, &folder).unwrap();
    folder.commit().unwrap();
    assert!(printed.contains("Equal budgets (Eq. 27)"));
    let (header, rows) = parse_csv(&std::fs::read_to_string(target.join("runs.csv")).unwrap());
    assert_eq!(rows.len(), 18);
    assert!(
        !header.iter().any(|h| h.contains("wall")),
        "wall time is not deterministic"
    );
    let (_, curves) = parse_csv(&std::fs::read_to_string(target.join("curves.csv")).unwrap());
    assert_eq!(
        curves.len(),
        results.runs.iter().map(|r| r.curve.len()).sum::<usize>()
    );
    let summary = std::fs::read_to_string(target.join("summary.md")).unwrap();
    assert!(check_markdown_tables(&summary) >= 5);
    assert!(
        summary.contains("## zdt1") && summary.contains("## bnh") && summary.contains("Friedman")
    );
    for (file, series) in [
        (
            "fronts-zdt1.svg",
            vec!["true front", "hmpio", "mpio", "nsga2"],
        ),
        (
            "curves-zdt1.svg",
            vec!["median HV", "median IGD", "base evaluations"],
        ),
        ("indicators-bnh.svg", vec!["HV", "IGD+", "ε+"]),
    ] {
        let svg = std::fs::read_to_string(target.join(file)).unwrap();
        well_formed_elements(&svg).unwrap_or_else(|e| panic!("{file}: {e}"));
        for s in series {
            assert!(svg.contains(s), "{file} lacks {s}");
        }
    }
}

#[test]
fn impossible_configurations_are_errors() {
    let mut c = config();
    c.algorithms = vec![Algorithm::Constant];
    assert!(run_generic(&c, RunOptions::quiet_with_threads(1)).is_err());
    let mut c = config();
    c.problems = vec!["zdt1:3".into()];
    let e = run_generic(&c, RunOptions::quiet_with_threads(1))
        .err()
        .unwrap();
    assert!(e.to_string().contains("zdt1"), "{e}");
    let mut c = config();
    c.evaluations = 5;
    assert!(run_generic(&c, RunOptions::quiet_with_threads(1)).is_err());
}
