//! The indicator tools: `loft hv`, `loft igd`, and the benchmark-problem registry.

use crate::commands::csv_tools::{format_value, lines, parse_number_list};
use crate::error::{HarnessError, Result};
use crate::generic::{benchmark_problem, true_front_bytes};
use crate::limits::check_memory;
use crate::points_csv::{read_points, PointSet};

fn check_columns(points: &PointSet, file: &str, expected: usize, what: &str) -> Result<()> {
    if points.objectives != expected {
        return Err(HarnessError::InvalidOption {
            option: what.into(),
            value: format!(
                "with {expected} value{}",
                if expected == 1 { "" } else { "s" }
            ),
            reason: format!(
                "{file} has {} objective columns; give one value per column",
                points.objectives
            ),
        });
    }
    Ok(())
}

fn indicator_error(indicator: &str, e: loft_indicators::IndicatorError) -> HarnessError {
    HarnessError::Indicator {
        indicator: indicator.into(),
        source: e.into(),
    }
}

/// `loft hv FILE --ref R | --problem P [--monte-carlo SAMPLES --seed S]`:
/// the hypervolume of the rows (dominated rows and rows not better than the
/// reference point contribute nothing). With `--problem` the problem's
/// recommended reference point is used. The exact value is refused when its
/// cost would exceed [`loft_indicators::HYPERVOLUME_WORK_LIMIT`] (it grows
/// exponentially with the number of objectives); `estimate` gives a
/// Monte-Carlo estimate printed as `value ± standard error` instead.
///
/// # Errors
/// Reader errors; [`HarnessError::InvalidOption`] for a missing or
/// mismatched reference point; [`HarnessError::UnknownProblem`];
/// [`HarnessError::Indicator`] for a value that is too costly or not
/// representable.
pub fn hv(
    file: &str,
    reference: Option<&str>,
    problem: Option<&str>,
    estimate: Option<MonteCarlo>,
) -> Result<String> {
    let points = read_points(file)?;
    let reference = match (reference, problem) {
        (Some(text), None) => {
            let r = parse_number_list("--ref", text)?;
            check_columns(&points, file, r.len(), "--ref")?;
            r
        }
        (None, Some(name)) => {
            let p = benchmark_problem(name)?;
            check_problem_columns(&points, file, p.as_ref(), name)?;
            p.reference_point()
        }
        (Some(_), Some(_)) => {
            return Err(HarnessError::ConflictingOptions {
                first: "--ref".into(),
                second: "--problem".into(),
                reason: "give --ref POINT, or --problem NAME for its reference point".into(),
            })
        }
        (None, None) => {
            return Err(HarnessError::MissingOption {
                option: "--ref".into(),
                reason: "give a reference point (e.g. --ref 1.1,1.1) or --problem NAME".into(),
            })
        }
    };
    let value = match estimate {
        None => format_value(
            loft_indicators::hypervolume_limited(
                &points.values,
                points.objectives,
                &reference,
                loft_indicators::HYPERVOLUME_WORK_LIMIT,
            )
            .map_err(|e| match e {
                loft_indicators::IndicatorError::TooCostly {
                    objectives, points, ..
                } => HarnessError::HypervolumeTooCostly { points, objectives },
                e => indicator_error("hypervolume", e),
            })?,
        ),
        Some(MonteCarlo { samples, seed }) => {
            if !(1..=loft_indicators::MONTE_CARLO_MAX_SAMPLES).contains(&samples) {
                return Err(HarnessError::InvalidOption {
                    option: "--monte-carlo".into(),
                    value: samples.to_string(),
                    reason: format!(
                        "between 1 and {} samples",
                        loft_indicators::MONTE_CARLO_MAX_SAMPLES
                    ),
                });
            }
            let e = loft_indicators::hypervolume_monte_carlo(
                &points.values,
                points.objectives,
                &reference,
                samples,
                seed,
            )
            .map_err(|e| indicator_error("hypervolume (Monte-Carlo)", e))?;
            format!(
                "{} ± {}",
                format_value(e.value),
                format_value(e.standard_error)
            )
        }
    };
    Ok(lines(std::iter::once(value)))
}

/// A Monte-Carlo hypervolume estimate instead of the exact value: `samples`
/// uniform points from the generator seeded with `seed`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MonteCarlo {
    /// Samples drawn.
    pub samples: u64,
    /// Seed of the samples.
    pub seed: u64,
}

/// Checks that the file has one column per objective of `problem` (given as
/// `name` to `--problem`), before anything of the problem is computed.
fn check_problem_columns(
    points: &PointSet,
    file: &str,
    problem: &dyn loft_problems::BenchmarkProblem,
    name: &str,
) -> Result<()> {
    let m = problem.objective_count();
    if points.objectives != m {
        return Err(HarnessError::InvalidOption {
            option: "--problem".into(),
            value: name.into(),
            reason: format!(
                "{} has {m} objective{}, but {file} has {} columns",
                problem.name(),
                if m == 1 { "" } else { "s" },
                points.objectives
            ),
        });
    }
    Ok(())
}

/// Which distance indicator `loft igd` prints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum DistanceIndicator {
    /// Inverted generational distance (default).
    #[default]
    Igd,
    /// IGD+ (Ishibuchi et al. 2015).
    IgdPlus,
}

/// `loft igd FILE --front REF.csv | --problem P [--points N] [--plus]`:
/// IGD (or IGD+) of the rows against a reference front, from a file or the
/// problem's true front sampled at `points` points.
///
/// # Errors
/// Reader errors for either file; [`HarnessError::InvalidOption`] if neither
/// or both of `--front`, `--problem` are given or the column counts differ;
/// [`HarnessError::UnknownProblem`].
pub fn igd(
    file: &str,
    front: Option<&str>,
    problem: Option<&str>,
    points_on_front: usize,
    indicator: DistanceIndicator,
) -> Result<String> {
    let points = read_points(file)?;
    let (reference, source) = match (front, problem) {
        (Some(path), None) => {
            let set = read_points(path)?;
            (set.values, set.objectives)
        }
        (None, Some(name)) => {
            if points_on_front == 0 {
                return Err(HarnessError::InvalidOption {
                    option: "--points".into(),
                    value: "0".into(),
                    reason: "the true front needs at least one point".into(),
                });
            }
            let p = benchmark_problem(name)?;
            check_problem_columns(&points, file, p.as_ref(), name)?;
            check_memory(
                "--points",
                &points_on_front.to_string(),
                &format!("the true-front sample of {}", p.name()),
                true_front_bytes(points_on_front as u128, p.objective_count() as u128),
            )?;
            (p.true_front(points_on_front), p.objective_count())
        }
        (Some(_), Some(_)) => {
            return Err(HarnessError::ConflictingOptions {
                first: "--front".into(),
                second: "--problem".into(),
                reason: "give --front REF.csv, or --problem NAME for its true front".into(),
            })
        }
        (None, None) => {
            return Err(HarnessError::MissingOption {
                option: "--front or --problem".into(),
                reason: "give exactly one of --front REF.csv or --problem NAME".into(),
            })
        }
    };
    check_columns(&points, file, source, "reference front")?;
    let value = match indicator {
        DistanceIndicator::Igd => loft_indicators::igd(&points.values, &reference, source)
            .map_err(|e| indicator_error("igd", e))?,
        DistanceIndicator::IgdPlus => loft_indicators::igd_plus(&points.values, &reference, source)
            .map_err(|e| indicator_error("igd+", e))?,
    };
    Ok(lines(std::iter::once(format_value(value))))
}

/// Every benchmark problem name with its description (for `loft list`).
pub fn problem_names() -> Vec<(String, String)> {
    loft_problems::catalogue()
        .iter()
        .map(|p| {
            (
                p.name.to_string(),
                format!("{} [objectives: {}]", p.description, p.objectives),
            )
        })
        .collect()
}
