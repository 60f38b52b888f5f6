//! Extracting the feasible non-dominated front of a population.

use loft_pareto::{non_dominated_sort, ObjectiveMatrix, ParetoError, SortAlgorithm};

/// The feasible non-dominated rows of `(objectives, violations)`, row-major.
///
/// Rows are returned in their original order; an empty result if nothing is feasible.
///
/// ```
/// let f = loft_harness::feasible_front(&[0.0, 1.0, 1.0, 0.0, 2.0, 2.0, -1.0, -1.0], &[0.0, 0.0, 0.0, 0.5], 2)?;
/// assert_eq!(f, vec![0.0, 1.0, 1.0, 0.0]);
/// assert!(loft_harness::feasible_front(&[f64::NAN, 0.0], &[0.0], 2).is_err());
/// # Ok::<(), loft_pareto::ParetoError>(())
/// ```
///
/// # Errors
/// [`ParetoError`] for a non-finite objective value or a matrix whose
/// length is not a multiple of `m` (never for values from an evaluator).
pub fn feasible_front(
    objective_values: &[f64],
    violations: &[f64],
    m: usize,
) -> Result<Vec<f64>, ParetoError> {
    let feasible: Vec<f64> = violations
        .iter()
        .enumerate()
        .filter(|(_, &v)| v == 0.0)
        .flat_map(|(i, _)| objective_values[i * m..(i + 1) * m].iter().copied())
        .collect();
    let view = ObjectiveMatrix::new(&feasible, m)?;
    if view.is_empty() {
        return Ok(Vec::new());
    }
    let fronts = non_dominated_sort(view, SortAlgorithm::Auto);
    let mut first = fronts.first().to_vec();
    first.sort_unstable();
    Ok(first
        .iter()
        .flat_map(|&i| view.row(i).iter().copied())
        .collect())
}
