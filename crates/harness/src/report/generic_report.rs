//! The report of a generic experiment: `runs.csv`, `runs.jsonl`,
//! `curves.csv`, `fronts.csv`, `timing.csv`, `summary.md`, `summary.tex`
//! and the figures (`fronts-<problem>.svg`, `curves-<problem>.svg`,
//! `indicators-<problem>.svg`).

use crate::algorithms::Algorithm;
use crate::error::Result;
use crate::generic::{FrontIndicators, GenericResults, GenericRun};
use crate::output::OutputFolder;
use crate::plots::{algorithm_color, render, BoxGroup, BoxPanel, Figure, Panel, Series};
use crate::report::comparison::{compare_metric, Better, MetricComparison};
use crate::report::records::{csv_number, csv_text, json_number, CsvWriter};
use crate::report::tables::{
    format_number, friedman_cells, latex_table, markdown_pairwise, markdown_table,
};
use crate::stats::{friedman, summarize};

fn indicator_direction(name: &str) -> Better {
    match name {
        "hv" => Better::Higher,
        "igd" | "igd_plus" | "gd" | "epsilon" => Better::Lower,
        _ => Better::Neither,
    }
}

fn indicator_label(name: &str) -> String {
    match name {
        "hv" => "HV".into(),
        "igd" => "IGD".into(),
        "igd_plus" => "IGD+".into(),
        "gd" => "GD".into(),
        "epsilon" => "ε+".into(),
        "spacing" => "spacing".into(),
        "front_size" => "front size".into(),
        other => other.into(),
    }
}

fn runs_of<'a>(results: &'a GenericResults, problem: &str, a: Algorithm) -> Vec<&'a GenericRun> {
    results
        .runs
        .iter()
        .filter(|r| r.problem == problem && r.algorithm == a)
        .collect()
}

/// Per problem, per indicator: the comparison across algorithms
/// (undefined values, NaN, are left out).
///
/// # Errors
/// Statistics errors (none for well-formed results).
pub fn generic_comparisons(
    results: &GenericResults,
) -> Result<Vec<(String, Vec<MetricComparison>)>> {
    let mut out = Vec::new();
    for p in &results.problems {
        let mut comparisons = Vec::new();
        for (k, name) in FrontIndicators::NAMES.iter().enumerate() {
            let samples: Vec<(String, Vec<f64>)> = results
                .config
                .algorithms
                .iter()
                .map(|&a| {
                    let values = runs_of(results, &p.name, a)
                        .iter()
                        .map(|r| r.indicators.values()[k])
                        .filter(|v| !v.is_nan())
                        .collect();
                    (a.name().to_string(), values)
                })
                .collect();
            comparisons.push(compare_metric(
                name,
                indicator_direction(name),
                &samples,
                Algorithm::REFERENCE.name(),
            )?);
        }
        out.push((p.name.clone(), comparisons));
    }
    Ok(out)
}

/// `runs.csv`: one row per run, every deterministic field (no wall time).
pub fn generic_runs_csv(results: &GenericResults) -> String {
    let mut columns = vec!["problem", "algorithm", "seed_index", "seed"];
    columns.extend(FrontIndicators::NAMES);
    columns.extend(["evaluations", "recreations", "iterations"]);
    let mut w = CsvWriter::with_header(&columns);
    for r in &results.runs {
        let mut cells = vec![
            csv_text(&r.problem),
            r.algorithm.name().to_string(),
            r.seed_index.to_string(),
            r.seed.to_string(),
        ];
        cells.extend(r.indicators.values().iter().map(|&v| csv_number(v)));
        cells.extend([
            r.evaluations.to_string(),
            r.recreations.to_string(),
            r.iterations.to_string(),
        ]);
        w.row(cells);
    }
    w.finish()
}

fn generic_runs_jsonl(results: &GenericResults) -> String {
    let mut out = String::new();
    for r in &results.runs {
        let mut object = serde_json::Map::new();
        object.insert("problem".into(), r.problem.clone().into());
        object.insert("algorithm".into(), r.algorithm.name().into());
        object.insert("seed_index".into(), r.seed_index.into());
        object.insert("seed".into(), r.seed.into());
        for (name, v) in FrontIndicators::NAMES.iter().zip(r.indicators.values()) {
            object.insert((*name).into(), json_number(v));
        }
        object.insert("evaluations".into(), r.evaluations.into());
        object.insert("recreations".into(), r.recreations.into());
        object.insert("iterations".into(), r.iterations.into());
        out.push_str(&serde_json::Value::Object(object).to_string());
        out.push('\n');
    }
    out
}

fn generic_curves_csv(results: &GenericResults) -> String {
    let mut w = CsvWriter::with_header(&[
        "problem",
        "algorithm",
        "seed_index",
        "evaluations",
        "hv",
        "igd",
    ]);
    for r in &results.runs {
        for c in &r.curve {
            w.row([
                csv_text(&r.problem),
                r.algorithm.name().to_string(),
                r.seed_index.to_string(),
                c.evaluations.to_string(),
                csv_number(c.hypervolume),
                csv_number(c.igd),
            ]);
        }
    }
    w.finish()
}

fn generic_fronts_csv(results: &GenericResults) -> String {
    let m_max = results
        .problems
        .iter()
        .map(|p| p.objective_count())
        .max()
        .unwrap_or(2);
    let mut columns = vec![
        "problem".to_string(),
        "algorithm".into(),
        "seed_index".into(),
    ];
    columns.extend((1..=m_max).map(|k| format!("f{k}")));
    let header: Vec<&str> = columns.iter().map(String::as_str).collect();
    let mut w = CsvWriter::with_header(&header);
    for r in &results.runs {
        let m = results
            .problems
            .iter()
            .find(|p| p.name == r.problem)
            .map(|p| p.objective_count())
            .unwrap_or(m_max);
        for point in r.front.chunks(m) {
            let mut cells = vec![
                csv_text(&r.problem),
                r.algorithm.name().into(),
                r.seed_index.to_string(),
            ];
            cells.extend(point.iter().map(|&v| csv_number(v)));
            cells.extend((m..m_max).map(|_| String::new()));
            w.row(cells);
        }
    }
    w.finish()
}

fn timing_csv(results: &GenericResults) -> String {
    let mut w = CsvWriter::with_header(&["problem", "algorithm", "seed_index", "wall_seconds"]);
    for r in &results.runs {
        w.row([
            csv_text(&r.problem),
            r.algorithm.name().into(),
            r.seed_index.to_string(),
            format!("{:.6}", r.wall_seconds),
        ]);
    }
    w.finish()
}

/// Friedman's test over problems for each indicator with a direction, on
/// the per-problem medians (lower rank = better).
fn friedman_section(
    results: &GenericResults,
    comparisons: &[(String, Vec<MetricComparison>)],
) -> String {
    let algorithms = &results.config.algorithms;
    if comparisons.len() < 2 || algorithms.len() < 2 {
        return "Friedman's test needs at least two problems and two algorithms; not computed.\n"
            .into();
    }
    let mut out = format!(
        "Blocks = the {} problems, treatments = the algorithms, values = per-problem medians \
         (oriented so that rank 1 is best).\n\n| indicator | χ² | df | p | mean rank: {} |\n|---|---|---|---|---|\n",
        comparisons.len(),
        algorithms.iter().map(|a| a.name()).collect::<Vec<_>>().join(" / ")
    );
    for (k, name) in FrontIndicators::NAMES.iter().enumerate() {
        let better = indicator_direction(name);
        if better == Better::Neither {
            continue;
        }
        let blocks: Vec<Vec<f64>> = comparisons
            .iter()
            .map(|(_, cs)| {
                algorithms
                    .iter()
                    .map(|a| {
                        let median = cs[k]
                            .entries
                            .iter()
                            .find(|e| e.algorithm == a.name())
                            .map(|e| e.summary.median)
                            .unwrap_or(f64::INFINITY);
                        if better == Better::Higher {
                            -median
                        } else {
                            median
                        }
                    })
                    .collect()
            })
            .collect();
        if let Ok(t) = friedman(&blocks) {
            out.push_str(&format!(
                "| {} | {} |\n",
                indicator_label(name),
                friedman_cells(&t, 3)
            ));
        }
    }
    out
}

fn summary_markdown(
    results: &GenericResults,
    comparisons: &[(String, Vec<MetricComparison>)],
) -> String {
    let c = &results.config;
    let mut s = format!("# loft compare: {}\n\n", c.name);
    s.push_str(&format!(
        "loft {} · experiment seed {} · {} seeds per (problem, algorithm): run seed = derive_seed({}, [s]) for s = 0..{}, \
         the same for every algorithm and problem (common random numbers).\n\n",
        env!("CARGO_PKG_VERSION"),
        c.experiment_seed,
        c.seeds,
        c.experiment_seed,
        c.seeds - 1
    ));
    s.push_str(&format!("## Budget\n\n{}\n\n", results.budget.rule()));
    s.push_str(&format!(
        "Requested evaluations: {}; the modified MPIO's schedule sized for it uses {} (the rest is less than one more round).\n\n",
        c.evaluations, results.budget.base_evaluations
    ));
    s.push_str("## How to read the tables\n\n");
    s.push_str(
        "Cells are median [IQR] over the seeds (quantile definition 7, as R's default); the best median is in **bold**. \
         The mark after a cell is the two-sided Mann-Whitney U test of that algorithm against hmpio, Holm-corrected over \
         the algorithms of that row: `+` significantly better than hmpio, `−` significantly worse, `≈` no significant \
         difference (α = 0.05). The pairwise table gives the Holm-adjusted p and the Vargha-Delaney A12 \
         (probability that a run of the algorithm has the larger value). ↑/↓: larger/smaller is better. \
         Indicators are computed on the feasible non-dominated points of the final population, against a \
         true-front sample of ",
    );
    s.push_str(&format!("{} points.\n\n", c.front_points));
    for ((name, cs), p) in comparisons.iter().zip(&results.problems) {
        s.push_str(&format!(
            "## {name} ({} objectives, HV reference point ({}){})\n\n",
            p.objective_count(),
            p.reference_point
                .iter()
                .map(|v| format_number(*v))
                .collect::<Vec<_>>()
                .join(", "),
            p.true_hypervolume
                .map(|h| format!(", HV of the true front {}", format_number(h)))
                .unwrap_or_default()
        ));
        s.push_str(&markdown_table(cs, &indicator_label));
        s.push('\n');
        s.push_str(&markdown_pairwise(cs, &indicator_label));
        s.push('\n');
    }
    s.push_str("## Friedman test over problems\n\n");
    s.push_str(&friedman_section(results, comparisons));
    s.push_str(
        "\n## Effort and wall time (wall time is not part of the deterministic results)\n\n",
    );
    s.push_str("| problem | algorithm | base evaluations (median) | re-creations (median) | iterations (median) | wall s/run (median) |\n|---|---|---|---|---|---|\n");
    for p in &results.problems {
        for &a in &c.algorithms {
            let runs = runs_of(results, &p.name, a);
            let med = |f: &dyn Fn(&GenericRun) -> f64| {
                summarize(&runs.iter().map(|r| f(r)).collect::<Vec<_>>())
                    .map(|s| format_number(s.median))
                    .unwrap_or_else(|_| "–".into())
            };
            s.push_str(&format!(
                "| {} | {} | {} | {} | {} | {} |\n",
                p.name,
                a.name(),
                med(&|r| r.evaluations as f64),
                med(&|r| r.recreations as f64),
                med(&|r| r.iterations as f64),
                med(&|r| r.wall_seconds)
            ));
        }
    }
    s.push_str(&format!(
        "\nTotal wall time: {:.1} s.\n\n",
        results.wall_seconds
    ));
    s.push_str(
        "## Files\n\n`runs.csv` / `runs.jsonl` (one row per run; `inf` / null = undefined for an empty front), `curves.csv` \
         (HV and IGD after every iteration), `fronts.csv` (every final front), `timing.csv`, `summary.tex`, \
         `fronts-<problem>.svg`, `curves-<problem>.svg`, `indicators-<problem>.svg`.\n",
    );
    s
}

/// Median curve over the seeds, iteration by iteration (evaluations of the first seed).
fn median_curve(
    runs: &[&GenericRun],
    value: &dyn Fn(&crate::generic::CurvePoint) -> f64,
) -> Vec<(f64, f64)> {
    let Some(first) = runs.first() else {
        return Vec::new();
    };
    (0..first.curve.len())
        .filter_map(|k| {
            let values: Vec<f64> = runs
                .iter()
                .filter_map(|r| r.curve.get(k))
                .map(value)
                .filter(|v| !v.is_nan())
                .collect();
            let s = summarize(&values).ok()?;
            Some((first.curve[k].evaluations as f64, s.median))
        })
        .collect()
}

fn figures(results: &GenericResults, folder: &OutputFolder) -> Result<()> {
    for p in &results.problems {
        let m = p.objective_count();
        let safe = p.name.replace([':', '/'], "-");
        // Fronts of seed 0 against the true front (first two objectives).
        let mut series = vec![Series {
            label: "true front".into(),
            points: p.true_front.chunks(m).map(|q| (q[0], q[1])).collect(),
            color: plotters::style::RGBColor(0, 0, 0),
        }];
        for &a in &results.config.algorithms {
            if let Some(r) = runs_of(results, &p.name, a)
                .into_iter()
                .find(|r| r.seed_index == 0)
            {
                series.push(Series {
                    label: a.name().into(),
                    points: r.front.chunks(m).map(|q| (q[0], q[1])).collect(),
                    color: algorithm_color(a.name()),
                });
            }
        }
        let fronts = Figure::Lines(vec![Panel {
            title: format!(
                "{}: final fronts of seed 0{}",
                p.name,
                if m > 2 { " (f1, f2 projection)" } else { "" }
            ),
            x_label: "f1".into(),
            y_label: "f2".into(),
            series,
            scatter: true,
            legend: true,
        }]);
        folder.write(
            &format!("fronts-{safe}.svg"),
            render("fronts", &p.name, &fronts, 1)?,
        )?;
        // Median HV and IGD versus evaluations.
        let mut hv = Vec::new();
        let mut igd = Vec::new();
        for &a in &results.config.algorithms {
            let runs = runs_of(results, &p.name, a);
            hv.push(Series {
                label: a.name().into(),
                points: median_curve(&runs, &|c| c.hypervolume),
                color: algorithm_color(a.name()),
            });
            igd.push(Series {
                label: a.name().into(),
                points: median_curve(&runs, &|c| c.igd),
                color: algorithm_color(a.name()),
            });
        }
        let curves = Figure::Lines(vec![
            Panel {
                title: "median HV".into(),
                x_label: "base evaluations".into(),
                y_label: "HV".into(),
                series: hv,
                scatter: false,
                legend: true,
            },
            Panel {
                title: "median IGD".into(),
                x_label: "base evaluations".into(),
                y_label: "IGD".into(),
                series: igd,
                scatter: false,
                legend: true,
            },
        ]);
        folder.write(
            &format!("curves-{safe}.svg"),
            render("curves", &p.name, &curves, 2)?,
        )?;
        // Box plots of the main indicators.
        let panels = ["hv", "igd", "igd_plus", "epsilon"]
            .iter()
            .map(|name| {
                let k = FrontIndicators::NAMES
                    .iter()
                    .position(|n| n == name)
                    .unwrap_or(0);
                BoxPanel {
                    title: indicator_label(name),
                    y_label: indicator_label(name),
                    groups: results
                        .config
                        .algorithms
                        .iter()
                        .map(|&a| BoxGroup {
                            label: a.name().into(),
                            values: runs_of(results, &p.name, a)
                                .iter()
                                .map(|r| r.indicators.values()[k])
                                .collect(),
                            color: algorithm_color(a.name()),
                        })
                        .collect(),
                }
            })
            .collect();
        folder.write(
            &format!("indicators-{safe}.svg"),
            render(
                "indicators",
                &format!("{}: indicators over seeds", p.name),
                &Figure::Boxes(panels),
                2,
            )?,
        )?;
    }
    Ok(())
}

/// Writes every output of a generic experiment into `folder` and returns
/// the summary's tables as printed on the terminal.
///
/// # Errors
/// [`crate::HarnessError::Output`].
pub fn write_generic_report(results: &GenericResults, folder: &OutputFolder) -> Result<String> {
    let comparisons = generic_comparisons(results)?;
    folder.write("runs.csv", generic_runs_csv(results))?;
    folder.write("runs.jsonl", generic_runs_jsonl(results))?;
    folder.write("curves.csv", generic_curves_csv(results))?;
    folder.write("fronts.csv", generic_fronts_csv(results))?;
    folder.write("timing.csv", timing_csv(results))?;
    let summary = summary_markdown(results, &comparisons);
    folder.write("summary.md", &summary)?;
    let mut tex = String::new();
    for (name, cs) in &comparisons {
        tex.push_str(&format!("% {name}\n"));
        tex.push_str(&latex_table(cs, &indicator_label));
    }
    folder.write("summary.tex", tex)?;
    figures(results, folder)?;
    let mut out = format!("{}\n\n", results.budget.rule());
    for (name, cs) in &comparisons {
        out.push_str(&format!(
            "{name}\n{}\n",
            markdown_table(cs, &indicator_label)
        ));
    }
    Ok(out)
}
