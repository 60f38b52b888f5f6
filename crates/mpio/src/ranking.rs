//! The "Pareto sorting scheme" of a round (spec §3.2, \[A10\]) in buffers that
//! are reused from round to round.

use loft_core::{EvaluationError, Problem};
use loft_pareto::{ObjectiveMatrix, ParetoError, ParetoRanking, ParetoSorter};

/// Ranks `N_0^i` (1-based), the rank order and the first front `S1` of the
/// current population, recomputed by [`Ranking::sort`] (or
/// [`Ranking::sort_tail`]) without allocating once the buffers have grown to
/// the population's size. Only these three are computed
/// ([`ParetoSorter::ranking_tail_into`]: no other fronts' lists, no crowding
/// vector), with the values `ParetoSorter::order_into` gives them (after
/// `sort_tail`, from its rank on).
#[derive(Debug, Clone, Default)]
pub struct Ranking {
    sorter: ParetoSorter,
    order: ParetoRanking,
}

impl Ranking {
    /// Sorts the `violations.len()` points of the row-major `objectives` by
    /// the Pareto sorting scheme: non-dominated sort (constrained domination
    /// when `constrained`), crowding distance (paper version) inside each
    /// front, then (front, crowding descending, index).
    ///
    /// # Errors
    /// [`EvaluationError::Failed`] if an objective value or a violation is
    /// not finite (impossible for values that came out of a
    /// `loft_core::Evaluator`, unless a violation sum overflows).
    pub fn sort(
        &mut self,
        problem: &dyn Problem,
        objectives: &[f64],
        violations: &[f64],
        constrained: bool,
    ) -> Result<(), EvaluationError> {
        self.sort_tail(problem, objectives, violations, constrained, 0)
    }

    /// [`Self::sort`] for a round that reads the ranks and the order only
    /// from rank `from + 1` on (`ParetoSorter::ranking_tail_into`): the
    /// first front, the fronts and every rank above `from` are exact; the
    /// pigeons of a front that ends at rank `from` or before hold that
    /// front's ranks in an unspecified order.
    ///
    /// # Errors
    /// As [`Self::sort`].
    pub fn sort_tail(
        &mut self,
        problem: &dyn Problem,
        objectives: &[f64],
        violations: &[f64],
        constrained: bool,
        from: usize,
    ) -> Result<(), EvaluationError> {
        let to_error = |e: ParetoError| EvaluationError::Failed {
            problem: problem.name().to_string(),
            message: format!("cannot rank the population: {e}"),
        };
        let matrix = ObjectiveMatrix::new(objectives, problem.objectives()).map_err(to_error)?;
        self.sorter
            .ranking_tail_into(
                matrix,
                constrained.then_some(violations),
                from,
                &mut self.order,
            )
            .map_err(to_error)
    }

    /// Rank `N_0^i` of every pigeon (1 = best).
    pub fn rank(&self) -> &[usize] {
        &self.order.rank
    }

    /// Pigeon indices by rank, best first (`order[r - 1]` has rank `r`).
    pub fn order(&self) -> &[usize] {
        &self.order.order
    }

    /// The first front `S1`, ascending pigeon indices.
    pub fn first_front(&self) -> &[usize] {
        &self.order.first_front
    }
}
