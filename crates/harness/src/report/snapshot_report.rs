//! The report of a decision-snapshot experiment: `runs.csv`, `problems.csv`,
//! `reference_fronts.csv`, `summary.md`, `summary.tex`, `fronts.svg`,
//! `indicators.svg`, and the reference flight's log.

use crate::algorithms::Algorithm;
use crate::error::{HarnessError, Result};
use crate::output::OutputFolder;
use crate::plots::{algorithm_color, render, BoxGroup, BoxPanel, Figure, Panel, Series};
use crate::report::comparison::{compare_metric, Better, Mark, MetricComparison};
use crate::report::records::{csv_number, CsvWriter};
use crate::report::tables::{
    format_number, friedman_cells, latex_table, markdown_pairwise, markdown_table,
};
use crate::snapshot::{SnapshotResults, SnapshotRun, NORMALISED_REFERENCE};
use crate::stats::{friedman, summarize};

/// The per-run scores the report compares: (name, label, direction, value).
const SCORES: &[(&str, &str, Better)] = &[
    ("hv", "normalised HV", Better::Higher),
    ("igd", "normalised IGD", Better::Lower),
    ("front_size", "feasible front size", Better::Neither),
    (
        "extent",
        "front extent along Cost1 (normalised)",
        Better::Higher,
    ),
    (
        "chosen_cost1",
        "Eq. 24 choice: Cost1 (normalised)",
        Better::Lower,
    ),
    (
        "chosen_cost2",
        "Eq. 24 choice: Cost2 (normalised)",
        Better::Lower,
    ),
];

fn score(run: &SnapshotRun, name: &str) -> f64 {
    match name {
        "hv" => run.hypervolume,
        "igd" => run.igd,
        "front_size" => run.front_size as f64,
        "extent" => run.extent,
        "chosen_cost1" => run.chosen_normalised[0],
        "chosen_cost2" => run.chosen_normalised[1],
        _ => f64::NAN,
    }
}

fn score_label(name: &str) -> String {
    SCORES
        .iter()
        .find(|s| s.0 == name)
        .map(|s| s.1.to_string())
        .unwrap_or_else(|| name.to_string())
}

fn runs_of(
    results: &SnapshotResults,
    q: usize,
    a: Algorithm,
) -> impl Iterator<Item = &SnapshotRun> {
    results
        .runs
        .iter()
        .filter(move |r| r.problem == q && r.algorithm == a)
}

/// Problems that have a reference front (something feasible was found).
fn usable(results: &SnapshotResults) -> Vec<usize> {
    results
        .problems
        .iter()
        .filter(|p| !p.reference_front.is_empty())
        .map(|p| p.index)
        .collect()
}

/// Per-problem medians of a score, per algorithm (NaN left out).
fn per_problem_medians(results: &SnapshotResults, name: &str) -> Vec<(Algorithm, Vec<f64>)> {
    let problems = usable(results);
    results
        .config
        .algorithms
        .iter()
        .map(|&a| {
            let medians = problems
                .iter()
                .filter_map(|&q| {
                    let v: Vec<f64> = runs_of(results, q, a)
                        .map(|r| score(r, name))
                        .filter(|v| !v.is_nan())
                        .collect();
                    summarize(&v).ok().map(|s| s.median)
                })
                .collect();
            (a, medians)
        })
        .collect()
}

/// The central table: per score, the distribution over problems of each
/// algorithm's per-problem median, tested against hmpio.
///
/// # Errors
/// Statistics errors.
pub fn snapshot_comparisons(results: &SnapshotResults) -> Result<Vec<MetricComparison>> {
    SCORES
        .iter()
        .map(|&(name, _, better)| {
            let samples: Vec<(String, Vec<f64>)> = per_problem_medians(results, name)
                .into_iter()
                .map(|(a, v)| (a.name().to_string(), v))
                .collect();
            compare_metric(name, better, &samples, Algorithm::REFERENCE.name())
        })
        .collect()
}

/// Wins, ties and losses of hmpio against each algorithm over the problems:
/// per problem, the Mann-Whitney test of the repeats (Holm over the
/// algorithms of that problem).
fn win_tie_loss(
    results: &SnapshotResults,
    name: &str,
    better: Better,
) -> Result<Vec<(Algorithm, [usize; 3])>> {
    let others: Vec<Algorithm> = results
        .config
        .algorithms
        .iter()
        .copied()
        .filter(|&a| a != Algorithm::REFERENCE)
        .collect();
    let mut counts = vec![[0usize; 3]; others.len()];
    if !results.config.algorithms.contains(&Algorithm::REFERENCE) {
        return Ok(others.into_iter().zip(counts).collect());
    }
    for q in usable(results) {
        let samples: Vec<(String, Vec<f64>)> = results
            .config
            .algorithms
            .iter()
            .map(|&a| {
                (
                    a.name().to_string(),
                    runs_of(results, q, a)
                        .map(|r| score(r, name))
                        .filter(|v| !v.is_nan())
                        .collect(),
                )
            })
            .collect();
        let c = compare_metric(name, better, &samples, Algorithm::REFERENCE.name())?;
        for (k, a) in others.iter().enumerate() {
            // The mark is the other algorithm's against hmpio: its "worse" is hmpio's win.
            match c
                .entries
                .iter()
                .find(|e| e.algorithm == a.name())
                .and_then(|e| e.versus_reference)
                .and_then(|p| p.mark)
            {
                Some(Mark::Worse) => counts[k][0] += 1,
                Some(Mark::Same) => counts[k][1] += 1,
                Some(Mark::Better) => counts[k][2] += 1,
                _ => {}
            }
        }
    }
    Ok(others.into_iter().zip(counts).collect())
}

fn friedman_line(results: &SnapshotResults, name: &str, better: Better) -> String {
    let problems = usable(results);
    let algorithms = &results.config.algorithms;
    if problems.len() < 2 || algorithms.len() < 2 {
        return format!("| {} | – | – | – | – |\n", score_label(name));
    }
    let blocks: Vec<Vec<f64>> = problems
        .iter()
        .map(|&q| {
            algorithms
                .iter()
                .map(|&a| {
                    let v: Vec<f64> = runs_of(results, q, a)
                        .map(|r| score(r, name))
                        .filter(|v| !v.is_nan())
                        .collect();
                    let m = summarize(&v).map(|s| s.median).unwrap_or(f64::INFINITY);
                    if better == Better::Higher {
                        -m
                    } else {
                        m
                    }
                })
                .collect()
        })
        .collect();
    match friedman(&blocks) {
        Ok(t) => format!("| {} | {} |\n", score_label(name), friedman_cells(&t, 2)),
        Err(_) => format!("| {} | – | – | – | – |\n", score_label(name)),
    }
}

fn runs_csv(results: &SnapshotResults) -> String {
    let mut w = CsvWriter::with_header(&[
        "problem",
        "t",
        "uav",
        "algorithm",
        "repeat",
        "seed",
        "hv",
        "igd",
        "front_size",
        "extent",
        "chosen_cost1",
        "chosen_cost2",
        "chosen_cost1_normalised",
        "chosen_cost2_normalised",
        "fallback",
        "evaluations",
        "recreations",
    ]);
    for r in &results.runs {
        let p = &results.problems[r.problem];
        w.row([
            r.problem.to_string(),
            csv_number(p.t),
            p.uav.to_string(),
            r.algorithm.name().into(),
            r.repeat.to_string(),
            r.seed.to_string(),
            csv_number(r.hypervolume),
            csv_number(r.igd),
            r.front_size.to_string(),
            csv_number(r.extent),
            csv_number(r.chosen[0]),
            csv_number(r.chosen[1]),
            csv_number(r.chosen_normalised[0]),
            csv_number(r.chosen_normalised[1]),
            u8::from(r.fallback).to_string(),
            r.evaluations.to_string(),
            r.recreations.to_string(),
        ]);
    }
    w.finish()
}

fn problems_csv(results: &SnapshotResults) -> String {
    let mut w = CsvWriter::with_header(&[
        "problem",
        "step",
        "t",
        "uav",
        "n_detected",
        "neighbours",
        "reference_front_size",
        "ideal_cost1",
        "ideal_cost2",
        "scale_cost1",
        "scale_cost2",
    ]);
    for p in &results.problems {
        w.row([
            p.index.to_string(),
            p.step.to_string(),
            csv_number(p.t),
            p.uav.to_string(),
            p.detected.to_string(),
            p.neighbours.to_string(),
            (p.reference_front.len() / 2).to_string(),
            csv_number(p.ideal[0]),
            csv_number(p.ideal[1]),
            csv_number(p.scale[0]),
            csv_number(p.scale[1]),
        ]);
    }
    w.finish()
}

fn reference_csv(results: &SnapshotResults) -> String {
    let mut w = CsvWriter::with_header(&["problem", "cost1", "cost2"]);
    for p in &results.problems {
        for q in p.reference_front.chunks(2) {
            w.row([p.index.to_string(), csv_number(q[0]), csv_number(q[1])]);
        }
    }
    w.finish()
}

fn per_problem_table(results: &SnapshotResults) -> String {
    let algorithms = &results.config.algorithms;
    let mut out = format!(
        "| problem | t (s) | UAV | detected | {} |\n|---|---|---|---|{}\n",
        algorithms
            .iter()
            .map(|a| a.name())
            .collect::<Vec<_>>()
            .join(" | "),
        "---|".repeat(algorithms.len())
    );
    for p in &results.problems {
        let medians: Vec<f64> = algorithms
            .iter()
            .map(|&a| {
                let v: Vec<f64> = runs_of(results, p.index, a)
                    .map(|r| r.hypervolume)
                    .collect();
                summarize(&v).map(|s| s.median).unwrap_or(f64::NAN)
            })
            .collect();
        let best = medians
            .iter()
            .copied()
            .filter(|v| !v.is_nan())
            .fold(f64::NEG_INFINITY, f64::max);
        let cells: Vec<String> = medians
            .iter()
            .map(|&m| {
                let text = format_number(m);
                if m == best && !p.reference_front.is_empty() {
                    format!("**{text}**")
                } else {
                    text
                }
            })
            .collect();
        out.push_str(&format!(
            "| {} | {} | {} | {} | {} |\n",
            p.index,
            format_number(p.t),
            p.uav + 1,
            p.detected,
            cells.join(" | ")
        ));
    }
    out
}

fn summary_markdown(results: &SnapshotResults) -> Result<String> {
    let c = &results.config;
    let comparisons = snapshot_comparisons(results)?;
    let usable = usable(results);
    let mut s = format!(
        "# loft snapshot: {} — the paper's central claim on frozen decision problems\n\n",
        c.name
    );
    s.push_str(&format!(
        "- scenario: {} ({}); reference flight: {} with seed derive_seed({}, [{}])\n\
         - frozen at t = {} s: {} decision problems (every UAV at every time), {} with a feasible reference front\n\
         - every algorithm solves each problem {} times (repeat r of problem q: seed derive_seed({}, [q, r]), the same for every algorithm)\n\
         - reference front per problem: the feasible non-dominated union of every front found here and of four long runs \
           (NSGA-II with population 100 and the modified MPIO sized for {} base evaluations, {}× the budget; two seeds each)\n\
         - scores: both objectives normalised by the reference front's ideal and nadir points; hypervolume with reference point \
           ({r}, {r}); IGD against the normalised reference front; the Eq. 24 choice (the weights the UAV would fly), normalised the same way\n\
         - software: loft {}\n\n",
        c.scenario.name,
        c.scenario_source,
        c.reference_algorithm,
        c.experiment_seed,
        c.reference_seed_index,
        c.times.iter().map(|t| format_number(*t)).collect::<Vec<_>>().join(", "),
        results.problems.len(),
        usable.len(),
        c.repeats,
        c.experiment_seed,
        results.reference_evaluations,
        c.reference_multiplier,
        env!("CARGO_PKG_VERSION"),
        r = NORMALISED_REFERENCE,
    ));
    s.push_str(&format!("## Budget\n\n{}\n\n", results.budget.rule()));
    s.push_str(
        "## The central claim\n\nOver the problems: median [IQR] of each algorithm's per-problem median; marks: `+` / `−` / `≈` = \
         significantly better / worse / no different than hmpio (two-sided Mann-Whitney U over the problems, Holm-corrected, α = 0.05).\n\n",
    );
    s.push_str(&markdown_table(&comparisons, &score_label));
    s.push('\n');
    s.push_str(&markdown_pairwise(&comparisons, &score_label));
    s.push_str(&format!(
        "\n### Friedman test over the problems (blocks = problems, values = per-problem medians, rank 1 = best)\n\n| score | χ² | df | p | mean rank: {} |\n|---|---|---|---|---|\n",
        c.algorithms.iter().map(|a| a.name()).collect::<Vec<_>>().join(" / ")
    ));
    for &(name, _, better) in SCORES {
        if better != Better::Neither {
            s.push_str(&friedman_line(results, name, better));
        }
    }
    s.push_str("\n### Problem by problem: hmpio's wins / ties / losses (per-problem Mann-Whitney over the repeats, Holm-corrected)\n\n| score | ");
    let others: Vec<&Algorithm> = c
        .algorithms
        .iter()
        .filter(|&&a| a != Algorithm::REFERENCE)
        .collect();
    s.push_str(
        &others
            .iter()
            .map(|a| format!("hmpio vs {a}"))
            .collect::<Vec<_>>()
            .join(" | "),
    );
    s.push_str(&format!(" |\n|---|{}\n", "---|".repeat(others.len())));
    for &(name, _, better) in SCORES {
        if better == Better::Neither {
            continue;
        }
        let wtl = win_tie_loss(results, name, better)?;
        s.push_str(&format!(
            "| {} | {} |\n",
            score_label(name),
            wtl.iter()
                .map(|(_, [w, t, l])| format!("{w} / {t} / {l}"))
                .collect::<Vec<_>>()
                .join(" | ")
        ));
    }
    s.push_str("\n## Median normalised HV per problem\n\n");
    s.push_str(&per_problem_table(results));
    s.push_str(&format!(
        "\nTotal wall time: {:.1} s (not part of the deterministic results).\n",
        results.wall_seconds
    ));
    s.push_str(
        "\n## Files\n\n`runs.csv` (one row per run), `problems.csv` (the frozen problems and their normalisation), \
         `reference_fronts.csv`, `reference-flight.csv` (the step log of the reference flight), `summary.tex`, \
         `fronts.svg` (normalised fronts of repeat 0 on up to six problems), `indicators.svg` (per-problem medians).\n",
    );
    Ok(s)
}

fn figures(results: &SnapshotResults, folder: &OutputFolder) -> Result<()> {
    let usable = usable(results);
    // Up to six problems spread over the list.
    let picks: Vec<usize> = if usable.len() <= 6 {
        usable.clone()
    } else {
        (0..6).map(|k| usable[k * (usable.len() - 1) / 5]).collect()
    };
    let panels: Vec<Panel> = picks
        .iter()
        .map(|&q| {
            let p = &results.problems[q];
            let normalised_points = |front: &[f64]| -> Vec<(f64, f64)> {
                front
                    .chunks(2)
                    .map(|f| {
                        let [a, b] = p.normalise_point(f);
                        (a, b)
                    })
                    .collect()
            };
            let mut series = vec![Series {
                label: "reference".into(),
                points: normalised_points(&p.reference_front),
                color: plotters::style::RGBColor(0, 0, 0),
            }];
            for &a in &results.config.algorithms {
                if let Some(r) = runs_of(results, q, a).find(|r| r.repeat == 0) {
                    series.push(Series {
                        label: a.name().into(),
                        points: normalised_points(&r.front),
                        color: algorithm_color(a.name()),
                    });
                }
            }
            Panel {
                title: format!("t = {} s, UAV {}", format_number(p.t), p.uav + 1),
                x_label: "Cost1 (normalised)".into(),
                y_label: "Cost2 (normalised)".into(),
                series,
                scatter: true,
                legend: true,
            }
        })
        .collect();
    folder.write(
        "fronts.svg",
        render(
            "fronts",
            "Fronts on frozen decision problems (repeat 0)",
            &Figure::Lines(panels),
            3,
        )?,
    )?;
    let boxes: Vec<BoxPanel> = ["hv", "igd", "chosen_cost2"]
        .iter()
        .map(|&name| BoxPanel {
            title: format!("{} (per-problem medians)", score_label(name)),
            y_label: score_label(name),
            groups: per_problem_medians(results, name)
                .into_iter()
                .map(|(a, values)| BoxGroup {
                    label: a.name().into(),
                    values,
                    color: algorithm_color(a.name()),
                })
                .collect(),
        })
        .collect();
    folder.write(
        "indicators.svg",
        render(
            "indicators",
            "Decision snapshots: scores over problems",
            &Figure::Boxes(boxes),
            3,
        )?,
    )?;
    Ok(())
}

/// Writes every output of a snapshot experiment; returns the terminal summary.
///
/// # Errors
/// [`HarnessError::Output`].
pub fn write_snapshot_report(results: &SnapshotResults, folder: &OutputFolder) -> Result<String> {
    folder.write("runs.csv", runs_csv(results))?;
    folder.write("problems.csv", problems_csv(results))?;
    folder.write("reference_fronts.csv", reference_csv(results))?;
    let mut csv = Vec::new();
    results
        .reference_flight
        .write_csv(&mut csv)
        .map_err(|e| HarnessError::Output {
            path: folder
                .target()
                .join("reference-flight.csv")
                .display()
                .to_string(),
            source: e.into(),
        })?;
    folder.write("reference-flight.csv", csv)?;
    let summary = summary_markdown(results)?;
    folder.write("summary.md", &summary)?;
    let comparisons = snapshot_comparisons(results)?;
    folder.write("summary.tex", latex_table(&comparisons, &score_label))?;
    figures(results, folder)?;
    Ok(format!(
        "{}\n\n{}",
        results.budget.rule(),
        markdown_table(&comparisons, &score_label)
    ))
}
