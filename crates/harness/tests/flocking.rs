//! The flocking experiment end to end on a short scenario: determinism
//! across thread counts, the report's files, tables and figures.

mod common;

use common::{check_markdown_tables, parse_csv, short_scenario, well_formed_elements};
use loft_harness::flocking::{run_flocking, FlockingConfig};
use loft_harness::report::{flocking_runs_csv, write_flocking_report};
use loft_harness::{Algorithm, OutputFolder, RunOptions};

fn config(seeds: usize, jitter: f64) -> FlockingConfig {
    FlockingConfig {
        name: "tiny".into(),
        scenario: short_scenario(6),
        scenario_source: "test".into(),
        seeds,
        jitter,
        ..FlockingConfig::paper()
    }
}

#[test]
fn runs_csv_is_identical_for_one_and_two_threads() {
    let c = config(2, 0.5);
    let one = run_flocking(&c, RunOptions::quiet_with_threads(1)).unwrap();
    let two = run_flocking(&c, RunOptions::quiet_with_threads(2)).unwrap();
    let (a, b) = (flocking_runs_csv(&one), flocking_runs_csv(&two));
    assert_eq!(a, b);
    // The flights themselves are identical, not only their metrics.
    for (x, y) in one.runs.iter().zip(&two.runs) {
        assert_eq!(x.flight, y.flight);
    }
    // Replicates differ (different seeds and jitter), and every controller of a
    // replicate starts from the same jittered positions.
    assert_ne!(one.runs[0].seed, one.runs[1].seed);
    let hmpio0 = &one.runs[0].scenario.uavs;
    let constant0 = &one
        .runs
        .iter()
        .find(|r| r.algorithm == Algorithm::Constant)
        .unwrap()
        .scenario
        .uavs;
    assert_eq!(hmpio0, constant0);
    assert_ne!(hmpio0, &short_scenario(6).uavs);
}

#[test]
fn the_report_has_every_file_table_and_figure() {
    let results = run_flocking(&config(2, 0.0), RunOptions::quiet_with_threads(2)).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("tiny");
    let folder = OutputFolder::begin(&target, loft_harness::Overwrite::LoftOnly).unwrap();
    let printed = write_flocking_report(&results, &folder).unwrap();
    folder.commit().unwrap();
    assert!(printed.contains("Equal budgets (Eq. 27)"));

    let runs = std::fs::read_to_string(target.join("runs.csv")).unwrap();
    let (header, rows) = parse_csv(&runs);
    assert_eq!(rows.len(), 4 * 2);
    for column in [
        "algorithm",
        "seed",
        "all_passed_time",
        "speed_convergence_time",
        "success",
    ] {
        assert!(
            header.iter().any(|h| h == column),
            "runs.csv lacks {column}"
        );
    }
    let jsonl = std::fs::read_to_string(target.join("runs.jsonl")).unwrap();
    assert_eq!(jsonl.lines().count(), 8);
    for line in jsonl.lines() {
        let v: serde_json::Value = serde_json::from_str(line).unwrap();
        assert!(v.get("cost1_integral").is_some());
    }
    let (_, stats) = parse_csv(&std::fs::read_to_string(target.join("stats.csv")).unwrap());
    assert!(!stats.is_empty());
    for a in ["hmpio", "mpio", "nsga2", "constant"] {
        for k in 0..2 {
            let log = std::fs::read_to_string(target.join(format!("flights/{a}-seed{k:02}.csv")))
                .unwrap();
            // 6 steps + the final state, 5 UAVs, plus the header.
            assert_eq!(log.lines().count(), 1 + 7 * 5, "{a} seed {k}");
        }
    }
    let summary = std::fs::read_to_string(target.join("summary.md")).unwrap();
    assert!(check_markdown_tables(&summary) >= 4);
    assert!(
        summary.contains("≈ 27") && summary.contains("≈ 14.5"),
        "paper figures missing"
    );
    assert!(summary.contains("Equal budgets (Eq. 27)"));
    assert!(summary.contains("derive_seed(2024, [s])"));
    let tex = std::fs::read_to_string(target.join("summary.tex")).unwrap();
    assert!(tex.contains("\\begin{tabular}") && tex.contains("\\end{tabular}"));
    assert!(loft_flock::Scenario::from_path(&target.join("scenario.toml")).is_ok());

    for (file, expected) in [
        (
            "trajectories.svg",
            vec!["hmpio (seed 0)", "constant (seed 0)", "UAV 1", "UAV 5"],
        ),
        ("detected.svg", vec!["mpio (seed 0)", "|A_o|"]),
        ("altitude.svg", vec!["h (m)"]),
        ("speed.svg", vec!["V (m/s)"]),
        ("yaw.svg", vec!["ψ (rad)"]),
        ("altitude-rate.svg", vec!["λ (m/s)"]),
        (
            "costs.svg",
            vec!["Σ Cost1", "Σ Cost2", "hmpio", "nsga2", "constant"],
        ),
        ("boxplots.svg", vec!["all obstacles passed (s)", "hmpio"]),
    ] {
        let svg = std::fs::read_to_string(target.join(file)).unwrap();
        let elements = well_formed_elements(&svg).unwrap_or_else(|e| panic!("{file}: {e}"));
        assert_eq!(elements.first().map(String::as_str), Some("svg"), "{file}");
        for text in expected {
            assert!(svg.contains(text), "{file} lacks {text}");
        }
    }
    // One path per UAV and controller in the trajectories (polylines), and the
    // six obstacles drawn as polygons in every panel.
    let svg = std::fs::read_to_string(target.join("trajectories.svg")).unwrap();
    let elements = well_formed_elements(&svg).unwrap();
    assert!(elements.iter().filter(|e| *e == "polyline").count() >= 4 * 5);
    assert!(elements.iter().filter(|e| *e == "polygon").count() >= 4 * 6);
}

#[test]
fn bad_configurations_fail_before_flying() {
    let mut c = config(0, 0.0);
    let e = run_flocking(&c, RunOptions::quiet_with_threads(1))
        .err()
        .unwrap();
    assert_eq!(
        e.to_string(),
        "invalid --seeds `0`: at least one seed is needed"
    );
    c.seeds = 1;
    c.jitter = -1.0;
    let e = run_flocking(&c, RunOptions::quiet_with_threads(1))
        .err()
        .unwrap();
    assert!(e.to_string().starts_with("invalid --jitter `-1`"), "{e}");
    c.jitter = 0.0;
    c.scenario.optimizer.preset = "fast".into();
    let e = run_flocking(&c, RunOptions::quiet_with_threads(1))
        .err()
        .unwrap();
    assert!(
        e.to_string()
            .contains("optimizer.preset = \"fast\" is unknown"),
        "{e}"
    );
}
