//! The decision-snapshot experiment on a short scenario.

mod common;

use common::{check_markdown_tables, parse_csv, short_scenario, well_formed_elements};
use loft_harness::report::write_snapshot_report;
use loft_harness::snapshot::{run_snapshot, SnapshotConfig, NORMALISED_REFERENCE};
use loft_harness::{Algorithm, OutputFolder, RunOptions};

fn config() -> SnapshotConfig {
    SnapshotConfig {
        scenario: short_scenario(6),
        times: vec![1.0, 2.0],
        repeats: 3,
        reference_multiplier: 2,
        ..SnapshotConfig::paper()
    }
}

#[test]
fn every_algorithm_solves_the_same_frozen_problems_and_scores_are_consistent() {
    let c = config();
    let results = run_snapshot(&c, RunOptions::quiet_with_threads(2)).unwrap();
    assert_eq!(results.problems.len(), 2 * 5);
    assert_eq!(results.runs.len(), 2 * 5 * 4 * 3);
    let max_hv = NORMALISED_REFERENCE * NORMALISED_REFERENCE;
    for r in &results.runs {
        assert!((0.0..=max_hv).contains(&r.hypervolume), "{}", r.hypervolume);
        let p = &results.problems[r.problem];
        if r.front_size > 0 {
            // Every front lies in the reference front's dominated region or on it:
            // the normalised ideal point is (0, 0), so IGD is finite and >= 0.
            assert!(r.igd.is_finite() && r.igd >= 0.0);
            assert!(!p.reference_front.is_empty());
        }
        if r.algorithm == Algorithm::Constant {
            assert!(r.front_size <= 1);
            assert_eq!(r.evaluations, 1);
        } else {
            assert_eq!(r.evaluations, 780, "{}", r.algorithm);
        }
    }
    // The same repeat of the same problem has the same seed for every algorithm.
    let seeds: Vec<u64> = results
        .runs
        .iter()
        .filter(|r| r.problem == 3 && r.repeat == 1)
        .map(|r| r.seed)
        .collect();
    assert!(seeds.windows(2).all(|w| w[0] == w[1]));
    // Deterministic for any thread count.
    let again = run_snapshot(&c, RunOptions::quiet_with_threads(1)).unwrap();
    assert_eq!(again.runs, results.runs);

    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("snap");
    let folder = OutputFolder::begin(&target, loft_harness::Overwrite::LoftOnly).unwrap();
    write_snapshot_report(&results, &folder).unwrap();
    folder.commit().unwrap();
    let (_, rows) = parse_csv(&std::fs::read_to_string(target.join("runs.csv")).unwrap());
    assert_eq!(rows.len(), results.runs.len());
    let (_, problems) = parse_csv(&std::fs::read_to_string(target.join("problems.csv")).unwrap());
    assert_eq!(problems.len(), 10);
    let summary = std::fs::read_to_string(target.join("summary.md")).unwrap();
    assert!(check_markdown_tables(&summary) >= 4);
    assert!(summary.contains("normalised HV"));
    for file in ["fronts.svg", "indicators.svg"] {
        let svg = std::fs::read_to_string(target.join(file)).unwrap();
        well_formed_elements(&svg).unwrap_or_else(|e| panic!("{file}: {e}"));
        assert!(svg.contains("hmpio") && svg.contains("constant"));
    }
}

#[test]
fn times_must_be_decision_times() {
    let mut c = config();
    c.times = vec![1.25];
    let e = run_snapshot(&c, RunOptions::quiet_with_threads(1))
        .err()
        .unwrap();
    assert!(e.to_string().starts_with("invalid --times `1.25`"), "{e}");
    c.times = vec![100.0];
    assert!(run_snapshot(&c, RunOptions::quiet_with_threads(1)).is_err());
    c.times = vec![1.0];
    c.repeats = 0;
    assert!(run_snapshot(&c, RunOptions::quiet_with_threads(1)).is_err());
}
