//! Elitist (μ + λ) survival: constrained fronts, then crowding distance
//! (Deb et al. 2002, spec §5.1; Seshadri's `replace_chromosome`, §5.5).

use loft_pareto::{ObjectiveMatrix, ParetoError, ParetoOrder, ParetoSorter, SortAlgorithm};

/// Survival's sorter and its result, reused from one generation to the
/// next: after [`select`](Self::select), the survivors (indices into the
/// merged population) best first, with the front rank and crowding distance
/// each had in the merged population (what the next mating selection uses,
/// as in Deb's and Seshadri's codes, \[LN6\]).
#[derive(Debug, Clone, Default)]
pub(crate) struct Survival {
    sorter: ParetoSorter,
    /// The merged population's order, ranks and crowding distances: the
    /// survivors are its first `kept` entries.
    order: ParetoOrder,
    kept: usize,
}

impl Survival {
    /// Survival sorting with `algorithm`.
    pub(crate) fn new(algorithm: SortAlgorithm) -> Self {
        Self {
            sorter: ParetoSorter::with_algorithm(algorithm),
            ..Self::default()
        }
    }

    /// Selects `min(keep, n)` survivors of the `n` points of `objectives`:
    /// the first `keep` of the Pareto sorting scheme's total order (constrained
    /// fronts ascending, paper crowding distance within the whole front
    /// descending, index ascending, \[A10\]). That is Deb's rule (whole fronts
    /// while they fit, the first front that does not fit cut by crowding
    /// distance, \[LN14\]), and it also fixes the order of the survivors, so
    /// that the next generation's rows do not depend on how a partition
    /// algorithm happens to leave them.
    pub(crate) fn select(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        violations: &[f64],
        keep: usize,
    ) -> Result<(), ParetoError> {
        self.kept = 0;
        self.sorter
            .order_into(objectives, Some(violations), &mut self.order)?;
        self.kept = keep.min(objectives.len());
        Ok(())
    }

    /// Survivors (indices into the merged population), best first.
    pub(crate) fn selected(&self) -> &[usize] {
        &self.order.order[..self.kept]
    }

    /// Front rank (0-based) of point `i` of the merged population.
    pub(crate) fn rank(&self, i: usize) -> usize {
        self.order.fronts.rank()[i]
    }

    /// Crowding distance of point `i` of the merged population (within its
    /// front).
    pub(crate) fn crowding(&self, i: usize) -> f64 {
        self.order.crowding[i]
    }

    /// Front rank of each survivor.
    #[cfg(test)]
    fn selected_rank(&self) -> Vec<usize> {
        self.selected().iter().map(|&s| self.rank(s)).collect()
    }

    /// Crowding distance of each survivor.
    #[cfg(test)]
    fn selected_crowding(&self) -> Vec<f64> {
        self.selected().iter().map(|&s| self.crowding(s)).collect()
    }
}

/// The elitist survival of NSGA-II as a pure function: the indices of the
/// `min(keep, n)` survivors of `n` points (objectives row-major with
/// `objectives` per row, total violations `>= 0`), front by front under Deb's
/// constrained domination, the last front cut by crowding distance
/// (descending, paper version), ties by index. The survivors are listed best
/// first in that order: front ascending, crowding distance descending, index
/// ascending (the Pareto sorting scheme's order).
///
/// # Errors
/// [`ParetoError`] for a ragged or non-finite objective matrix or bad violations.
///
/// ```
/// use loft_nsga2::survivors;
/// // Two fronts: {0, 1, 2, 3} and {4}. Keeping 3 cuts the first front by
/// // crowding: the extremes 0 and 3 are infinite, then the roomier interior point.
/// let f = [0.0, 1.0,  0.1, 0.9,  0.6, 0.3,  1.0, 0.0,  1.0, 1.0];
/// let mut kept = survivors(&f, 2, &[0.0; 5], 3)?;
/// kept.sort_unstable();
/// assert_eq!(kept, vec![0, 2, 3]);
/// // A feasible point survives before any infeasible one.
/// assert_eq!(survivors(&f, 2, &[0.1, 0.1, 0.1, 0.1, 0.0], 1)?, vec![4]);
/// # Ok::<(), loft_pareto::ParetoError>(())
/// ```
pub fn survivors(
    objective_values: &[f64],
    objectives: usize,
    violations: &[f64],
    keep: usize,
) -> Result<Vec<usize>, ParetoError> {
    let matrix = ObjectiveMatrix::new(objective_values, objectives)?;
    let mut survival = Survival::new(SortAlgorithm::Auto);
    survival.select(matrix, violations, keep)?;
    Ok(survival.selected().to_vec())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranks_and_crowding_come_from_the_merged_fronts() {
        let f = [0.0, 1.0, 0.1, 0.9, 0.6, 0.3, 1.0, 0.0, 1.0, 1.0, 2.0, 2.0];
        let m = ObjectiveMatrix::new(&f, 2).unwrap();
        let mut s = Survival::new(SortAlgorithm::Auto);
        s.select(m, &[0.0; 6], 5).unwrap();
        // Front 0 = {0, 1, 2, 3}: the extremes 0 and 3 (+inf, by index), then
        // point 2 (1.8), then point 1 (1.3); then front 1 = {4, 5} cut to 4.
        assert_eq!(s.selected(), &[0, 3, 2, 1, 4]);
        assert_eq!(s.selected_rank(), &[0, 0, 0, 0, 1]);
        let c = s.selected_crowding();
        assert!(c[0].is_infinite() && c[1].is_infinite() && c[4].is_infinite());
        // Interior point 2: (1.0 - 0.1)/1 + (0.9 - 0.0)/1 = 1.8.
        assert!((c[2] - 1.8).abs() < 1e-12, "{}", c[2]);
        // Interior point 1: (0.6 - 0.0)/1 + (1.0 - 0.3)/1 = 1.3.
        assert!((c[3] - 1.3).abs() < 1e-12, "{}", c[3]);
        // Reuse gives the same answer.
        s.select(m, &[0.0; 6], 2).unwrap();
        let mut kept = s.selected().to_vec();
        kept.sort_unstable();
        assert_eq!(kept, [0, 3]);
        assert_eq!(s.selected_rank(), &[0, 0]);
    }

    #[test]
    fn keep_beyond_the_population_keeps_everything() {
        let f = [0.0, 1.0, 1.0, 0.0];
        assert_eq!(survivors(&f, 2, &[0.0, 0.0], 7).unwrap(), vec![0, 1]);
    }

    #[test]
    fn infeasible_points_are_kept_by_violation() {
        let f = [0.0, 0.0, 1.0, 1.0, 2.0, 2.0];
        assert_eq!(survivors(&f, 2, &[0.3, 0.1, 0.2], 2).unwrap(), vec![1, 2]);
    }
}
