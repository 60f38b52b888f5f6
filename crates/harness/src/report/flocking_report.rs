//! The report of a flocking experiment: `runs.csv`, `runs.jsonl`,
//! `stats.csv`, `timing.csv`, `flights/<controller>-seed<k>.csv`,
//! `scenario.toml`, `summary.md`, `summary.tex` and the figures.

use plotters::style::RGBColor;

use crate::algorithms::Algorithm;
use crate::error::{HarnessError, Result};
use crate::flocking::{FlightRun, FlockingResults};
use crate::output::OutputFolder;
use crate::plots::{
    algorithm_color, cycle_color, render, BoxGroup, BoxPanel, Disc, Figure, MapPanel, Panel, Series,
};
use crate::report::comparison::{compare_metric, MetricComparison};
use crate::report::flight_metrics::{label, reading, statistic_value, PAPER_FIGURES};
use crate::report::records::{csv_number, json_number, CsvWriter};
use crate::report::tables::{
    format_number, latex_table, markdown_pairwise, markdown_table, median_iqr,
};
use crate::stats::{success_rate, summarize};

/// A per-flight predicate of the collision rows.
type FlightTest = fn(&FlightRun) -> bool;
/// Per-UAV series of one flight.
type UavSeries<'a> = &'a dyn Fn(&FlightRun, usize) -> Vec<(f64, f64)>;
/// A state component to plot.
type StateComponent = fn(&loft_flock::UavState) -> f64;

/// The metrics of the main table, in order.
pub const KEY_METRICS: &[&str] = &[
    "all_passed_time",
    "region_iv_entry_time",
    "final_progress_min",
    "speed_convergence_time",
    "yaw_convergence_time",
    "altitude_convergence_time",
    "altitude_rate_convergence_time",
    "min_obstacle_clearance",
    "min_inter_uav_distance",
    "cost3_violations",
    "cost4_violations",
    "formation_error_mean",
    "cost1_integral",
    "cost2_integral",
];

/// A collision on the real flight: a UAV touched an obstacle (surface
/// clearance `<= 0`) or two UAVs came closer than `R1_lim` (Cost4 = 1).
pub fn flight_collided(run: &FlightRun) -> bool {
    let m = &run.metrics;
    m.min_obstacle_clearance.is_some_and(|c| c <= 0.0) || m.cost4_violations > 0
}

/// A flight "succeeds" if every UAV passed every obstacle without a collision.
/// (Entering an obstacle's safety margin, clearance `<= R2_lim`, is counted
/// separately: it violates the hard constraint Cost3 but is not a collision.)
pub fn flight_succeeded(run: &FlightRun) -> bool {
    run.metrics.all_passed_time.is_some() && !flight_collided(run)
}

fn runs_of(results: &FlockingResults, a: Algorithm) -> Vec<&FlightRun> {
    results.runs.iter().filter(|r| r.algorithm == a).collect()
}

fn metric_names(results: &FlockingResults) -> Vec<&'static str> {
    results
        .runs
        .first()
        .map(|r| r.metrics.fields().iter().map(|f| f.0).collect())
        .unwrap_or_default()
}

fn samples(results: &FlockingResults, name: &str) -> Vec<(String, Vec<f64>)> {
    results
        .config
        .algorithms
        .iter()
        .map(|&a| {
            let values = runs_of(results, a)
                .iter()
                .filter_map(|r| r.metrics.fields().into_iter().find(|f| f.0 == name))
                .map(|(_, v)| statistic_value(name, v))
                .filter(|v| !v.is_nan())
                .collect();
            (a.name().to_string(), values)
        })
        .collect()
}

/// The comparison of every flight metric across the controllers (tests against hmpio).
///
/// # Errors
/// Statistics errors (none for well-formed results).
pub fn flocking_comparisons(
    results: &FlockingResults,
    names: &[&str],
) -> Result<Vec<MetricComparison>> {
    names
        .iter()
        .map(|&name| {
            compare_metric(
                name,
                reading(name).better,
                &samples(results, name),
                Algorithm::REFERENCE.name(),
            )
        })
        .collect()
}

/// `runs.csv`: one row per flight with every metric (`inf` = never, empty = undefined)
/// and the success flag; no wall time, so it is identical for any thread count.
pub fn flocking_runs_csv(results: &FlockingResults) -> String {
    let names = metric_names(results);
    let mut columns = vec!["algorithm", "seed_index", "seed", "jitter"];
    columns.extend(names.iter().copied());
    columns.push("success");
    let mut w = CsvWriter::with_header(&columns);
    for r in &results.runs {
        let mut cells = vec![
            r.algorithm.name().to_string(),
            r.seed_index.to_string(),
            r.seed.to_string(),
            csv_number(results.config.jitter),
        ];
        cells.extend(
            r.metrics
                .fields()
                .into_iter()
                .map(|(name, v)| csv_number(statistic_value(name, v))),
        );
        cells.push(u8::from(flight_succeeded(r)).to_string());
        w.row(cells);
    }
    w.finish()
}

fn runs_jsonl(results: &FlockingResults) -> String {
    let mut out = String::new();
    for r in &results.runs {
        let mut object = serde_json::Map::new();
        object.insert("algorithm".into(), r.algorithm.name().into());
        object.insert("seed_index".into(), r.seed_index.into());
        object.insert("seed".into(), r.seed.into());
        object.insert("jitter".into(), json_number(results.config.jitter));
        for (name, v) in r.metrics.fields() {
            object.insert(name.into(), v.map_or(serde_json::Value::Null, json_number));
        }
        object.insert("success".into(), flight_succeeded(r).into());
        out.push_str(&serde_json::Value::Object(object).to_string());
        out.push('\n');
    }
    out
}

fn stats_csv(comparisons: &[MetricComparison]) -> String {
    let mut w = CsvWriter::with_header(&[
        "metric",
        "algorithm",
        "n",
        "never",
        "median",
        "q1",
        "q3",
        "iqr",
        "mean",
        "sd",
        "min",
        "max",
        "p_vs_hmpio",
        "p_holm",
        "a12",
    ]);
    for c in comparisons {
        for e in &c.entries {
            let s = &e.summary;
            let p = e.versus_reference;
            w.row([
                c.metric.clone(),
                e.algorithm.clone(),
                s.n.to_string(),
                s.infinite.to_string(),
                csv_number(s.median),
                csv_number(s.q1),
                csv_number(s.q3),
                csv_number(s.iqr),
                csv_number(s.mean),
                csv_number(s.sd),
                csv_number(s.min),
                csv_number(s.max),
                p.map_or(String::new(), |p| csv_number(p.p_value)),
                p.map_or(String::new(), |p| csv_number(p.p_holm)),
                p.map_or(String::new(), |p| csv_number(p.a12)),
            ]);
        }
    }
    w.finish()
}

fn timing_csv(results: &FlockingResults) -> String {
    let mut w = CsvWriter::with_header(&["algorithm", "seed_index", "wall_seconds"]);
    for r in &results.runs {
        w.row([
            r.algorithm.name().into(),
            r.seed_index.to_string(),
            format!("{:.6}", r.wall_seconds),
        ]);
    }
    w.finish()
}

/// The "paper beside ours" table.
pub fn paper_table(results: &FlockingResults) -> Result<String> {
    let algorithms = &results.config.algorithms;
    let mut header = String::from("| quantity |");
    let mut rule = String::from("|---|");
    for a in algorithms {
        match a {
            Algorithm::Hmpio | Algorithm::Mpio | Algorithm::Nsga2 => {
                header.push_str(&format!(" {a}: paper | {a}: ours |"));
                rule.push_str("---|---|");
            }
            _ => {
                header.push_str(&format!(" {a}: ours |"));
                rule.push_str("---|");
            }
        }
    }
    let mut out = format!("{header}\n{rule}\n");
    for (name, paper) in PAPER_FIGURES {
        let c = compare_metric(
            name,
            reading(name).better,
            &samples(results, name),
            Algorithm::REFERENCE.name(),
        )?;
        let mut row = format!("| {} |", label(name));
        for a in algorithms {
            let ours = c
                .entries
                .iter()
                .find(|e| e.algorithm == a.name())
                .map(|e| median_iqr(&e.summary))
                .unwrap_or_else(|| "–".into());
            let column = match a {
                Algorithm::Hmpio => Some(0),
                Algorithm::Mpio => Some(1),
                Algorithm::Nsga2 => Some(2),
                _ => None,
            };
            if let Some(k) = column {
                let published = paper[k].map(|v| v.text()).unwrap_or_else(|| "–".into());
                row.push_str(&format!(" {published} | {ours} |"));
            } else {
                row.push_str(&format!(" {ours} |"));
            }
        }
        out.push_str(&row);
        out.push('\n');
    }
    // Collisions: the paper reports none for the modified MPIO.
    let counts: [(&str, &str, FlightTest); 2] = [
        (
            "flights with a collision (obstacle touched or a pair closer than R1_lim)",
            "none",
            flight_collided,
        ),
        (
            "flights entering a safety margin (clearance ≤ R2_lim)",
            "–",
            |r: &FlightRun| r.metrics.cost3_violations > 0,
        ),
    ];
    for (title, hmpio_paper, test) in counts {
        let mut row = format!("| {title} |");
        for a in algorithms {
            let runs = runs_of(results, *a);
            let ours = format!("{}/{}", runs.iter().filter(|r| test(r)).count(), runs.len());
            match a {
                Algorithm::Hmpio => row.push_str(&format!(" {hmpio_paper} | {ours} |")),
                Algorithm::Mpio | Algorithm::Nsga2 => row.push_str(&format!(" – | {ours} |")),
                _ => row.push_str(&format!(" {ours} |")),
            }
        }
        out.push_str(&row);
        out.push('\n');
    }
    Ok(out)
}

fn success_table(results: &FlockingResults) -> String {
    let mut out = String::from(
        "| controller | success rate | flights | base evaluations / decision | re-creations / decision | decisions without a feasible candidate (median) | wall s / flight (median) |\n|---|---|---|---|---|---|---|\n",
    );
    for &a in &results.config.algorithms {
        let runs = runs_of(results, a);
        let flags: Vec<bool> = runs.iter().map(|r| flight_succeeded(r)).collect();
        let med = |f: &dyn Fn(&FlightRun) -> f64| {
            summarize(&runs.iter().map(|r| f(r)).collect::<Vec<_>>())
                .map(|s| format_number(s.median))
                .unwrap_or_else(|_| "–".into())
        };
        out.push_str(&format!(
            "| {a} | {:.0} % | {} | {} | {} | {} | {} |\n",
            100.0 * success_rate(&flags),
            runs.len(),
            med(&|r| r.metrics.evaluations_per_decision),
            med(&|r| r.metrics.recreations_per_decision),
            med(&|r| r.metrics.infeasible_decisions as f64),
            med(&|r| r.wall_seconds),
        ));
    }
    out
}

fn configuration(results: &FlockingResults) -> String {
    let c = &results.config;
    let s = &c.scenario;
    format!(
        "- scenario: {} ({}); {} UAVs, {} obstacles; ts = {} s, t_max = {} s ({} control steps), {:?} integration with sub-step {} s, {:?} updates\n\
         - controllers: {}\n\
         - seeds: {} per controller, flight seed = derive_seed({}, [s]) for s = 0..{} (the same seeds for every controller)\n\
         - initial-position jitter: σ = {} m{}\n\
         - significance: two-sided Mann-Whitney U against hmpio, Holm-corrected over the controllers of each row, α = 0.05; A12 = P(controller > hmpio)\n\
         - quantiles: definition 7 (linear interpolation, R's default); \"never\" counts as +∞\n\
         - software: loft {}\n",
        s.name,
        c.scenario_source,
        s.uavs.len(),
        s.obstacles.len(),
        s.simulation.ts,
        s.simulation.t_max,
        s.steps(),
        s.simulation.integrator,
        s.simulation.sub_step,
        s.simulation.update_order,
        c.algorithms.iter().map(|a| a.name()).collect::<Vec<_>>().join(", "),
        c.seeds,
        c.experiment_seed,
        c.seeds - 1,
        c.jitter,
        if c.jitter == 0.0 { " (the paper's exact start: seeds differ only in the optimizers' random draws)" } else { " on x, y and h of every UAV, the same start for every controller of a replicate" },
        env!("CARGO_PKG_VERSION"),
    )
}

/// The summary tables as printed on the terminal by `loft paper`.
///
/// # Errors
/// Statistics errors.
pub fn terminal_summary(results: &FlockingResults) -> Result<String> {
    let key = flocking_comparisons(results, KEY_METRICS)?;
    Ok(format!(
        "{}\n\nThe paper's figures (one run each) beside ours (median [IQR] over {} seeds):\n\n{}\n\
         Comparison (median [IQR]; + / − / ≈: significantly better / worse / no different than hmpio, Holm-corrected Mann-Whitney, α = 0.05):\n\n{}\n{}",
        results.budget.rule(),
        results.config.seeds,
        paper_table(results)?,
        markdown_table(&key, &label),
        success_table(results),
    ))
}

fn summary_markdown(results: &FlockingResults) -> Result<String> {
    let key = flocking_comparisons(results, KEY_METRICS)?;
    let all = flocking_comparisons(results, &metric_names(results))?;
    let c = &results.config;
    let mut s = format!("# loft: {} — flocking comparison\n\n", c.name);
    s.push_str(&configuration(results));
    s.push_str(&format!("\n## Budget\n\n{}\n\n", results.budget.rule()));
    s.push_str(&format!(
        "## The paper's figures beside ours\n\nThe paper reports one run of each algorithm; ours are median [IQR] over {} seeds. \
         \"never\" = the event did not happen within the flight (for k/n, in k of n flights).\n\n",
        c.seeds
    ));
    s.push_str(&paper_table(results)?);
    s.push_str(
        "\n## Comparison\n\nmedian [IQR] over the seeds, best median in **bold**; after a cell: `+` significantly better than \
         hmpio, `−` significantly worse, `≈` no significant difference (two-sided Mann-Whitney U, Holm-corrected over the \
         controllers of the row, α = 0.05). ↓ smaller is better, ↑ larger is better, no arrow: descriptive (route-dependent \
         event times and effort counters). Mean, sd, min and max are in `stats.csv`.\n\n",
    );
    s.push_str(&markdown_table(&key, &label));
    s.push_str("\n### Tests against hmpio (Holm-adjusted p, Vargha-Delaney A12 = P(controller > hmpio))\n\n");
    s.push_str(&markdown_pairwise(&key, &label));
    s.push_str("\n## Success, effort and wall time\n\nA flight succeeds if every UAV passes every obstacle without a collision (an obstacle touched, or two UAVs closer than R1_lim). Wall time is measured, never part of the deterministic results.\n\n");
    s.push_str(&success_table(results));
    s.push_str(&format!(
        "\nTotal wall time of the experiment: {:.1} s.\n",
        results.wall_seconds
    ));
    s.push_str("\n## All flight metrics\n\n");
    s.push_str(&markdown_table(&all, &label));
    s.push_str(
        "\n## Files\n\n- `runs.csv`, `runs.jsonl`: one row per flight, every metric (`inf` / `null` = never or undefined), `success`\n\
         - `stats.csv`: n, never, median, quartiles, mean, sd, min, max, p-values and A12 per metric and controller\n\
         - `flights/<controller>-seed<k>.csv`: the step logs (columns documented in `docs/cli.md` and `loft_flock::Flight::write_csv`)\n\
         - `timing.csv`: wall time per flight; `scenario.toml`: the scenario flown\n\
         - figures (replicate 0 of every controller): `trajectories.svg` (Fig. 4b/5a/5e), `detected.svg` (Fig. 4c/5b/5f), `altitude.svg` (Fig. 4d), \
         `speed.svg` (Fig. 4e/5c/5g), `yaw.svg` (Fig. 4f/5d/5h), `altitude-rate.svg` (Fig. 4g), `costs.svg` (Fig. 6); across seeds: `boxplots.svg`\n",
    );
    Ok(s)
}

fn per_uav_panels(results: &FlockingResults, y_label: &str, value: UavSeries<'_>) -> Figure {
    Figure::Lines(
        results
            .config
            .algorithms
            .iter()
            .filter_map(|&a| runs_of(results, a).into_iter().find(|r| r.seed_index == 0))
            .map(|r| Panel {
                title: format!("{} (seed 0)", r.algorithm),
                x_label: "t (s)".into(),
                y_label: y_label.into(),
                series: (0..r.flight.uavs)
                    .map(|uav| Series {
                        label: format!("UAV {}", uav + 1),
                        points: value(r, uav),
                        color: cycle_color(uav),
                    })
                    .collect(),
                scatter: false,
                legend: true,
            })
            .collect(),
    )
}

fn state_series(r: &FlightRun, uav: usize, f: fn(&loft_flock::UavState) -> f64) -> Vec<(f64, f64)> {
    r.flight
        .trajectory(uav)
        .iter()
        .enumerate()
        .map(|(k, s)| (r.flight.time(k), f(s)))
        .collect()
}

/// Writes the flight figures (replicate 0 of every controller) into `folder`.
///
/// # Errors
/// [`HarnessError::Output`].
pub fn write_flight_figures(results: &FlockingResults, folder: &OutputFolder) -> Result<()> {
    let columns = 2;
    // Top-down trajectories with obstacles and envelopes.
    let maps: Vec<MapPanel> = results
        .config
        .algorithms
        .iter()
        .filter_map(|&a| runs_of(results, a).into_iter().find(|r| r.seed_index == 0))
        .map(|r| {
            let r2 = r.scenario.avoidance.r2_lim;
            let mut discs = Vec::new();
            for o in &r.scenario.obstacles {
                discs.push(Disc {
                    x: o.x,
                    y: o.y,
                    radius: o.radius,
                    filled: true,
                });
                discs.push(Disc {
                    x: o.x,
                    y: o.y,
                    radius: o.envelope_radius(r2),
                    filled: false,
                });
            }
            MapPanel {
                title: format!("{} (seed 0)", r.algorithm),
                discs,
                paths: (0..r.flight.uavs)
                    .map(|uav| Series {
                        label: format!("UAV {}", uav + 1),
                        points: r
                            .flight
                            .trajectory(uav)
                            .iter()
                            .map(|s| (s.x, s.y))
                            .collect(),
                        color: cycle_color(uav),
                    })
                    .collect(),
            }
        })
        .collect();
    let title = "Top-down trajectories, obstacles (filled) and envelopes R_o + R2_lim (paper Fig. 4b, 5a, 5e)";
    folder.write(
        "trajectories.svg",
        render("trajectories", title, &Figure::Maps(maps), columns)?,
    )?;
    let detected = per_uav_panels(results, "|A_o|", &|r, uav| {
        (0..r.flight.steps)
            .filter_map(|k| r.flight.record(k, uav))
            .map(|rec| (rec.t, rec.detected as f64))
            .collect()
    });
    folder.write(
        "detected.svg",
        render(
            "detected",
            "Obstacles detected (paper Fig. 4c, 5b, 5f)",
            &detected,
            columns,
        )?,
    )?;
    let plots: [(&str, &str, &str, StateComponent); 4] = [
        ("altitude.svg", "Altitude (paper Fig. 4d)", "h (m)", |s| s.h),
        (
            "speed.svg",
            "Horizontal airspeed (paper Fig. 4e, 5c, 5g)",
            "V (m/s)",
            |s| s.v,
        ),
        ("yaw.svg", "Yaw (paper Fig. 4f, 5d, 5h)", "ψ (rad)", |s| {
            s.psi
        }),
        (
            "altitude-rate.svg",
            "Altitude rate (paper Fig. 4g)",
            "λ (m/s)",
            |s| s.lambda,
        ),
    ];
    for (file, title, y_label, f) in plots {
        let figure = per_uav_panels(results, y_label, &|r, uav| state_series(r, uav, f));
        folder.write(file, render(file, title, &figure, columns)?)?;
    }
    // Fig. 6: summed costs, one series per controller.
    let mut cost1 = Vec::new();
    let mut cost2 = Vec::new();
    for &a in &results.config.algorithms {
        if let Some(r) = runs_of(results, a).into_iter().find(|r| r.seed_index == 0) {
            let sums = r.flight.cost_sums();
            let color: RGBColor = algorithm_color(a.name());
            cost1.push(Series {
                label: a.name().into(),
                points: sums.iter().map(|c| (c.t, c.cost1)).collect(),
                color,
            });
            cost2.push(Series {
                label: a.name().into(),
                points: sums.iter().map(|c| (c.t, c.cost2)).collect(),
                color,
            });
        }
    }
    let costs = Figure::Lines(vec![
        Panel {
            title: "Σ_i Cost1_i (seed 0)".into(),
            x_label: "t (s)".into(),
            y_label: "Σ Cost1".into(),
            series: cost1,
            scatter: false,
            legend: true,
        },
        Panel {
            title: "Σ_i Cost2_i (seed 0)".into(),
            x_label: "t (s)".into(),
            y_label: "Σ Cost2".into(),
            series: cost2,
            scatter: false,
            legend: true,
        },
    ]);
    folder.write(
        "costs.svg",
        render("costs", "Summed objectives (paper Fig. 6)", &costs, 2)?,
    )?;
    // Box plots across seeds.
    let panels: Vec<BoxPanel> = [
        "all_passed_time",
        "region_iv_entry_time",
        "speed_convergence_time",
        "yaw_convergence_time",
        "min_obstacle_clearance",
        "min_inter_uav_distance",
        "formation_error_mean",
        "cost1_integral",
        "cost2_integral",
    ]
    .iter()
    .map(|&name| BoxPanel {
        title: label(name),
        y_label: label(name),
        groups: samples_with_never(results, name)
            .into_iter()
            .map(|(a, values)| BoxGroup {
                color: algorithm_color(&a),
                label: a,
                values,
            })
            .collect(),
    })
    .collect();
    folder.write(
        "boxplots.svg",
        render(
            "boxplots",
            &format!("Flight metrics over {} seeds", results.config.seeds),
            &Figure::Boxes(panels),
            3,
        )?,
    )?;
    Ok(())
}

/// Samples with "never" kept as `+∞` (the box plot counts them in the label).
fn samples_with_never(results: &FlockingResults, name: &str) -> Vec<(String, Vec<f64>)> {
    samples(results, name)
}

/// Writes a flight's step log straight into its file (buffered), not through a copy
/// of the whole CSV in memory.
fn write_step_log(
    folder: &OutputFolder,
    relative: &str,
    flight: &loft_flock::Flight,
) -> Result<()> {
    let output = |e: std::io::Error| HarnessError::Output {
        path: folder.target().join(relative).display().to_string(),
        source: e.into(),
    };
    let file = std::fs::File::create(folder.file(relative)?).map_err(output)?;
    let mut out = std::io::BufWriter::new(file);
    flight.write_csv(&mut out).map_err(output)?;
    out.into_inner().map_err(|e| output(e.into_error()))?;
    Ok(())
}

/// Writes every output of a flocking experiment into `folder`; returns the
/// terminal summary.
///
/// # Errors
/// [`HarnessError::Output`].
pub fn write_flocking_report(results: &FlockingResults, folder: &OutputFolder) -> Result<String> {
    folder.write("runs.csv", flocking_runs_csv(results))?;
    folder.write("runs.jsonl", runs_jsonl(results))?;
    let all = flocking_comparisons(results, &metric_names(results))?;
    folder.write("stats.csv", stats_csv(&all))?;
    folder.write("timing.csv", timing_csv(results))?;
    let toml = results
        .config
        .scenario
        .to_toml_string()
        .map_err(|e| HarnessError::Output {
            path: folder.target().join("scenario.toml").display().to_string(),
            source: e.into(),
        })?;
    folder.write("scenario.toml", toml)?;
    for r in &results.runs {
        write_step_log(
            folder,
            &format!("flights/{}-seed{:02}.csv", r.algorithm, r.seed_index),
            &r.flight,
        )?;
    }
    folder.write("summary.md", summary_markdown(results)?)?;
    let key = flocking_comparisons(results, KEY_METRICS)?;
    folder.write("summary.tex", latex_table(&key, &label))?;
    write_flight_figures(results, folder)?;
    terminal_summary(results)
}
